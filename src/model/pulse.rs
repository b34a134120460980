//! Prescribed seat motion: tabulated (ATB card C) or parametric catapult + rocket.

use nalgebra::Vector3;

use crate::numerics::interp::{interpolate, interpolate_vec3, quadratic_pairs};
use crate::spec::pulse::TableInterpolationSpec;

/// A tabulated seat acceleration (ATB card C).
///
/// Default frame: the motion-reference frame its source states (card C: ground axes, or the seat's own).
#[derive(Debug, Clone)]
pub struct TablePulse {
    /// Sample times \[s\], finite, strictly increasing.
    pub t_s: Vec<f64>,
    /// Linear acceleration of the seat-frame origin [m/s^2] in the frame `motion_reference` names
    /// (ATB axes x forward, y right, z down: an upward ejection has a negative z). Converted from
    /// the deck's deceleration in g by `a = -G d` (ATB's VEHPOS).
    pub accel_mps2: Vec<Vector3<f64>>,
    /// Angular acceleration about the seat's own axes [rad/s^2] (ATB's VEHPOS: deg/s^2 in the
    /// vehicle's local axes).
    pub angular_accel_rad_s2: Vec<Vector3<f64>>,
    /// Frame of `accel_mps2`.
    pub motion_reference: crate::spec::pulse::MotionReferenceSpec,
    /// Interpolation between samples.
    pub interpolation: TableInterpolationSpec,
}

impl TablePulse {
    fn sample(&self, vs: &[Vector3<f64>], t_s: f64) -> Vector3<f64> {
        match self.interpolation {
            TableInterpolationSpec::Linear => interpolate_vec3(&self.t_s, vs, t_s),
            TableInterpolationSpec::QuadraticPairs => quadratic_pairs(&self.t_s, vs, t_s),
        }
    }

    /// Linear acceleration [m/s^2] at `t_s`, interpolated between samples as `interpolation` says,
    /// held at the first/last sample outside.
    pub fn accel_mps2(&self, t_s: f64) -> Vector3<f64> {
        self.sample(&self.accel_mps2, t_s)
    }

    /// Angular acceleration [rad/s^2] at `t_s`, interpolated as [`Self::accel_mps2`].
    pub fn angular_accel_rad_s2(&self, t_s: f64) -> Vector3<f64> {
        self.sample(&self.angular_accel_rad_s2, t_s)
    }
}

/// Parametric catapult + rocket acceleration, upward along the ground frame's vertical, in SI.
/// Zero before `start_s`; linear rise to `peak_mps2` over `onset_s`; held `peak_hold_s`; linear fall to
/// `sustain_mps2` over `transition_s`; held until `thrust_end_s`; linear fall to zero over `tail_s`; zero after.
///
/// Default frame: the tower's vertical (up along the rail), ground frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ParametricPulse {
    /// Ignition \[s\].
    pub start_s: f64,
    /// Rise time \[s\].
    pub onset_s: f64,
    /// Peak acceleration [m/s^2], > 0.
    pub peak_mps2: f64,
    /// Time at the peak \[s\].
    pub peak_hold_s: f64,
    /// Fall time from the peak to the sustain level \[s\].
    pub transition_s: f64,
    /// Sustained acceleration [m/s^2], >= 0.
    pub sustain_mps2: f64,
    /// End of thrust \[s\], >= start + onset + hold + transition.
    pub thrust_end_s: f64,
    /// Fall time to zero after thrust end \[s\].
    pub tail_s: f64,
}

impl ParametricPulse {
    /// Corner points (t \[s\], a [m/s^2]) of the piecewise-linear shape.
    pub fn corners(&self) -> [(f64, f64); 6] {
        let t1 = self.start_s + self.onset_s;
        let t2 = t1 + self.peak_hold_s;
        let t3 = t2 + self.transition_s;
        [
            (self.start_s, 0.0),
            (t1, self.peak_mps2),
            (t2, self.peak_mps2),
            (t3, self.sustain_mps2),
            (self.thrust_end_s, self.sustain_mps2),
            (self.thrust_end_s + self.tail_s, 0.0),
        ]
    }

    /// Upward acceleration [m/s^2] at `t_s`.
    pub fn accel_mps2(&self, t_s: f64) -> f64 {
        let c = self.corners();
        if t_s <= c[0].0 || t_s >= c[5].0 {
            return 0.0;
        }
        interpolate(&c, t_s)
    }

    /// Total velocity change [m/s] (exact integral of the shape); the maximum seat velocity from rest.
    pub fn delta_v_mps(&self) -> f64 {
        self.corners().windows(2).map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0)).sum()
    }
}
