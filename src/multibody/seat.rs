//! Prescribed seat motion: a sampled 6-DoF acceleration history integrated exactly.
//!
//! The seat is not a rapier body. Its pose and velocity at any time come from its acceleration,
//! taken as **piecewise linear** between samples (first-order hold, as in [`crate::lumped`]) and
//! **zero outside** `[time_s[0], time_s[last]]`: before the first sample the seat is at rest at the
//! origin of the inertial frame with its axes aligned with it; after the last it coasts at constant
//! velocity. Velocity and position are the exact integrals (quadratic and cubic in each interval),
//! precomputed at the knots, so evaluation costs one binary search and a polynomial.
//!
//! Angular acceleration is part of the type (6-DoF) but must be zero for now: [`SeatMotion::new`]
//! rejects a rotating seat, so the seat frame stays parallel to the inertial frame and the seat
//! acceleration given "in the seat frame" is also its inertial acceleration.

use nalgebra::Vector3;

use crate::{Error, Result};

const SRC: &str = "seat motion";

/// The seat's translational state at one instant, inertial frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatState {
    /// Position of the seat-frame origin, inertial frame [m].
    pub position: Vector3<f64>,
    /// Velocity of the seat, inertial frame [m/s].
    pub velocity: Vector3<f64>,
    /// Acceleration of the seat, inertial frame [m/s^2].
    pub acceleration: Vector3<f64>,
}

impl SeatState {
    /// Seat-frame coordinates [m] of the inertial point `x` (the seat does not rotate).
    #[inline]
    pub fn to_seat(&self, x: &Vector3<f64>) -> Vector3<f64> {
        x - self.position
    }

    /// Inertial coordinates [m] of the seat-frame point `x`.
    #[inline]
    pub fn to_inertial(&self, x: &Vector3<f64>) -> Vector3<f64> {
        x + self.position
    }
}

/// A prescribed seat acceleration history; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatMotion {
    time_s: Vec<f64>,
    linear: Vec<Vector3<f64>>,
    angular: Vec<Vector3<f64>>,
    /// Velocity [m/s] and position [m] at each knot.
    knots: Vec<(Vector3<f64>, Vector3<f64>)>,
}

impl SeatMotion {
    /// A seat that never moves.
    pub fn stationary() -> Self {
        Self::new(vec![0.0, 1.0], vec![Vector3::zeros(); 2], vec![Vector3::zeros(); 2]).expect("valid")
    }

    /// From samples: `time_s` [s] strictly increasing, first sample `>= 0` (t = 0 is the pulse
    /// start; the settle phase runs before it); `linear` seat acceleration in the seat frame [m/s^2]
    /// (ATB axes: an upward ejection is along `-z`); `angular` seat angular acceleration in the seat
    /// frame [rad/s^2], which must be zero (rotating seats are not supported yet). Errors name the
    /// offending sample.
    pub fn new(time_s: Vec<f64>, linear: Vec<Vector3<f64>>, angular: Vec<Vector3<f64>>) -> Result<Self> {
        let n = time_s.len();
        if n < 2 || linear.len() != n || angular.len() != n {
            return Err(Error::invalid(
                SRC,
                "time_s",
                format!("need >= 2 samples and equal lengths (time {n}, linear {}, angular {})", linear.len(), angular.len()),
            ));
        }
        for i in 0..n {
            let t = time_s[i];
            if !t.is_finite() || (i == 0 && t < 0.0) || (i > 0 && t <= time_s[i - 1]) {
                return Err(Error::invalid(SRC, format!("time_s[{i}]"), format!("time {t} s must be finite, >= 0 and increasing")));
            }
            if !linear[i].iter().all(|v| v.is_finite()) {
                return Err(Error::invalid(SRC, format!("linear[{i}]"), "acceleration is not finite"));
            }
            if angular[i] != Vector3::zeros() {
                return Err(Error::invalid(SRC, format!("angular[{i}]"), "seat rotation is not supported yet: angular acceleration must be zero"));
            }
        }
        let mut knots = Vec::with_capacity(n);
        knots.push((Vector3::zeros(), Vector3::zeros()));
        for i in 0..n - 1 {
            let (v, x) = knots[i];
            let h = time_s[i + 1] - time_s[i];
            knots.push(advance(v, x, linear[i], linear[i + 1], h, h));
        }
        Ok(Self { time_s, linear, angular, knots })
    }

    /// A sampled history along one seat-frame direction: `accel[i]` [m/s^2] times the unit vector
    /// `dir`, zero angular acceleration.
    pub fn along(dir: Vector3<f64>, time_s: Vec<f64>, accel: &[f64]) -> Result<Self> {
        let lin = accel.iter().map(|a| *a * dir).collect();
        let n = time_s.len();
        Self::new(time_s, lin, vec![Vector3::zeros(); n])
    }

    /// Sample times [s].
    pub fn time_s(&self) -> &[f64] {
        &self.time_s
    }

    /// Sampled linear acceleration, seat frame [m/s^2].
    pub fn linear(&self) -> &[Vector3<f64>] {
        &self.linear
    }

    /// Sampled angular acceleration, seat frame [rad/s^2] (zero).
    pub fn angular(&self) -> &[Vector3<f64>] {
        &self.angular
    }

    /// Exact seat state at time `t` [s] (any `t`, also negative: the settle phase).
    pub fn state(&self, t: f64) -> SeatState {
        let n = self.time_s.len();
        if t <= self.time_s[0] {
            return SeatState { position: Vector3::zeros(), velocity: Vector3::zeros(), acceleration: Vector3::zeros() };
        }
        if t >= self.time_s[n - 1] {
            let (v, x) = self.knots[n - 1];
            return SeatState { position: x + v * (t - self.time_s[n - 1]), velocity: v, acceleration: Vector3::zeros() };
        }
        let i = self.time_s.partition_point(|s| *s <= t) - 1;
        let (v, x) = self.knots[i];
        let (h, tau) = (self.time_s[i + 1] - self.time_s[i], t - self.time_s[i]);
        let (a0, a1) = (self.linear[i], self.linear[i + 1]);
        let (vt, xt) = advance(v, x, a0, a1, h, tau);
        SeatState { position: xt, velocity: vt, acceleration: a0 + (a1 - a0) * (tau / h) }
    }
}

/// Velocity and position after `tau` into an interval of length `h` whose acceleration goes
/// linearly from `a0` to `a1`, starting from `(v, x)`.
#[inline]
fn advance(
    v: Vector3<f64>,
    x: Vector3<f64>,
    a0: Vector3<f64>,
    a1: Vector3<f64>,
    h: f64,
    tau: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let jerk = (a1 - a0) / h;
    let vt = v + a0 * tau + jerk * (tau * tau / 2.0);
    let xt = x + v * tau + a0 * (tau * tau / 2.0) + jerk * (tau * tau * tau / 6.0);
    (vt, xt)
}
