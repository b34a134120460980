//! The ground frame (still air) seen from the engine frame, and the frames contact planes are
//! fixed in.
//!
//! The engine frame is the seat frame at t = 0 moving at the seat's initial ground velocity
//! (see [`crate::model::seat_motion`]). Relative to it the ground translates at minus that velocity; the aircraft,
//! flying at the seat's initial velocity (the ATB decks' case: the seat starts with the aircraft's
//! speed), is at rest.

use nalgebra::{UnitQuaternion, Vector3};

use crate::model::seat_motion::SeatState;
use crate::spec::choice::PlaneOwner;

/// The engine frame relative to the ground frame.
///
/// Default frame: the engine frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundFrame {
    /// Rotation from engine-frame axes to ground-frame axes (the seat's initial attitude).
    pub to_ground: UnitQuaternion<f64>,
    /// Velocity of the engine frame relative to the ground, engine-frame axes [m/s].
    pub velocity: Vector3<f64>,
}

impl Default for GroundFrame {
    /// A ground at rest in the engine frame, axes aligned.
    fn default() -> Self {
        Self { to_ground: UnitQuaternion::identity(), velocity: Vector3::zeros() }
    }
}

impl GroundFrame {
    /// Engine-frame position \[m\] at time `t` \[s\] of the ground point that was at `x0` [m,
    /// engine frame] at t = 0.
    #[inline]
    pub fn point(&self, x0: &Vector3<f64>, t: f64) -> Vector3<f64> {
        x0 - self.velocity * t
    }

    /// Velocity [m/s] relative to the ground (still air), ground axes, of a point moving at `v` [m/s]
    /// in the engine frame.
    #[inline]
    pub fn air_velocity_ground(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.to_ground * (v + self.velocity)
    }
}

impl PlaneOwner {
    /// Engine-frame position \[m\] at time `t` \[s\] of the frame's point `x` (given as described on
    /// the variant), with the seat at `seat`.
    #[inline]
    pub fn point(self, x: &Vector3<f64>, t: f64, seat: &SeatState, ground: &GroundFrame) -> Vector3<f64> {
        match self {
            PlaneOwner::Seat => seat.to_inertial(x),
            PlaneOwner::Aircraft => *x,
            PlaneOwner::Ground => ground.point(x, t),
        }
    }

    /// Engine-frame velocity [m/s] of the frame's material point now at engine-frame `x`.
    #[inline]
    pub fn velocity_at(self, x: &Vector3<f64>, seat: &SeatState, ground: &GroundFrame) -> Vector3<f64> {
        match self {
            PlaneOwner::Seat => seat.velocity_at(x),
            PlaneOwner::Aircraft => Vector3::zeros(),
            PlaneOwner::Ground => -ground.velocity,
        }
    }

    /// Rotation from the frame's axes to engine-frame axes.
    #[inline]
    pub fn rotation(self, seat: &SeatState) -> UnitQuaternion<f64> {
        match self {
            PlaneOwner::Seat => seat.rotation,
            PlaneOwner::Aircraft | PlaneOwner::Ground => UnitQuaternion::identity(),
        }
    }
}
