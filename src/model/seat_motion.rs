//! Prescribed seat motion: a sampled 6-DoF acceleration history integrated to the seat's pose.
//!
//! Frames (see ARCHITECTURE.md): the **engine frame** is the seat frame at the pulse start
//! (t = 0), moving at the seat's initial velocity relative to the ground ([`crate::model::ground::GroundFrame`]).
//! It is Galilean (no acceleration, no rotation), so rapier integrates the bodies in it, gravity is
//! constant in it, and an aircraft flying at the seat's initial velocity is at rest in it.
//!
//! The seat's accelerations are taken **piecewise linear** between samples (first-order hold, as
//! in [`crate::lumped`]; or ATB's option-2 parabolas over pairs of intervals,
//! [`SeatMotion::with_quadratic_pairs`]) and **zero outside** `[time_s[0], time_s[last]]`:
//! * before the first sample (the settle phase) the seat is at rest at the engine frame's origin,
//!   its axes aligned with it;
//! * from the first sample it moves from that pose with its initial angular velocity
//!   ([`SeatMotion::with_initial_omega`]) and zero velocity in the engine frame;
//! * after the last sample it coasts (constant velocity and angular velocity).
//!
//! The linear samples are given in one of two frames ([`LinearFrame`]): the engine frame
//! (ATB card C with the motion-reference flag 0: the deck's ground axes, turned into the engine
//! frame by the caller) or the seat's own moving axes (flag 1; also egress's older "along the rail"
//! reading). The angular samples are in the seat's own axes (ATB card C angular columns).
//!
//! **Integration.** Position and velocity are polynomial in each interval when the linear samples
//! are in the engine frame, but the attitude driven by a body-axes angular acceleration has no closed form
//! once the axis turns. The state (position, velocity, attitude quaternion, body rate) is therefore
//! integrated by the classical 4th-order Runge-Kutta method on a fixed grid that subdivides every
//! sample interval into steps of at most [`MAX_STEP_S`], and stored at every grid point; `state(t)`
//! takes one RK4 step from the grid point before `t`. The accelerations are smooth inside a grid
//! step (grid points include every sample), so the error is RK4's: for the ACES II deck (|w| < 10
//! rad/s, |dw/dt| < 300 rad/s^2) below 1e-12 rad and 1e-12 m, at round-off level. Position and
//! velocity of an engine-frame linear history are exact (RK4 integrates a cubic exactly).
//! Hand-written because no crate offers a prescribed-trajectory integrator with exact knot
//! alignment and constant-time lookups.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::limits::{MAX_SEAT_ACCEL_G, MAX_SEAT_GRID_POINTS};
use crate::units::G;
use crate::{Error, Result};

const SRC: &str = "seat motion";

/// Largest integration step of the seat trajectory \[s\].
pub const MAX_STEP_S: f64 = 1e-4;

/// The frame a seat motion's linear accelerations are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearFrame {
    /// The engine frame (ATB card C motion reference 0, the ground frame's axes; turned into the
    /// engine frame by the caller).
    #[default]
    Engine,
    /// The seat's own moving axes (ATB motion reference 1; egress's older rail-axis reading).
    Seat,
}

/// The seat's state at one instant. Every vector is in the engine frame unless its name
/// says `_seat` (seat axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatState {
    /// Position of the seat-frame origin, engine frame \[m\].
    pub position: Vector3<f64>,
    /// Rotation from the seat frame to the engine frame.
    pub rotation: UnitQuaternion<f64>,
    /// Velocity of the seat-frame origin, engine frame [m/s].
    pub velocity: Vector3<f64>,
    /// Angular velocity of the seat, engine frame [rad/s].
    pub omega: Vector3<f64>,
    /// Acceleration of the seat-frame origin, engine frame [m/s^2].
    pub acceleration: Vector3<f64>,
    /// Angular acceleration of the seat, engine frame [rad/s^2].
    pub alpha: Vector3<f64>,
}

impl SeatState {
    /// The seat at rest at the engine frame's origin.
    pub fn at_rest() -> Self {
        let z = Vector3::zeros();
        Self {
            position: z,
            rotation: UnitQuaternion::identity(),
            velocity: z,
            omega: z,
            acceleration: z,
            alpha: z,
        }
    }

    /// Acceleration of the seat-frame origin in seat axes [m/s^2].
    #[inline]
    pub fn acceleration_seat(&self) -> Vector3<f64> {
        self.rotation.inverse_transform_vector(&self.acceleration)
    }

    /// Seat-frame coordinates \[m\] of the engine-frame point `x` \[m\].
    #[inline]
    pub fn to_seat(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.rotation.inverse_transform_vector(&(x - self.position))
    }

    /// Engine-frame coordinates \[m\] of the seat-frame point `x_seat` \[m\].
    #[inline]
    pub fn to_inertial(&self, x_seat: &Vector3<f64>) -> Vector3<f64> {
        self.position + self.rotation * x_seat
    }

    /// Engine-frame velocity [m/s] of the seat's material point at engine-frame position `x` \[m\].
    #[inline]
    pub fn velocity_at(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.velocity + self.omega.cross(&(x - self.position))
    }

    /// Engine-frame acceleration [m/s^2] of the seat's material point at engine-frame position `x`.
    #[inline]
    pub fn acceleration_at(&self, x: &Vector3<f64>) -> Vector3<f64> {
        let r = x - self.position;
        self.acceleration + self.alpha.cross(&r) + self.omega.cross(&self.omega.cross(&r))
    }
}

/// Integration state at a grid point: position, velocity (engine frame), attitude (seat ->
/// engine frame) and body rate (seat axes).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Knot {
    t: f64,
    p: Vector3<f64>,
    v: Vector3<f64>,
    q: Quaternion<f64>,
    w_seat: Vector3<f64>,
}

/// The points of the grid [`SeatMotion`] integrates `time_s` \[s\] on (each interval cut into steps of at
/// most [`MAX_STEP_S`], plus the first sample), counted before anything is allocated, and refused with
/// the span, the count and the bound when above [`MAX_SEAT_GRID_POINTS`].
pub fn check_grid(time_s: &[f64]) -> std::result::Result<usize, String> {
    let points = 1.0 + time_s.windows(2).map(|w| ((w[1] - w[0]) / MAX_STEP_S).ceil().max(1.0)).sum::<f64>();
    if points.is_finite() && points <= MAX_SEAT_GRID_POINTS as f64 {
        return Ok(points as usize);
    }
    let (t0, t1) = (time_s.first().copied().unwrap_or(0.0), time_s.last().copied().unwrap_or(0.0));
    Err(format!(
        "{} samples from {t0} s to {t1} s ask for {points:.3e} points of the {MAX_STEP_S} s seat-motion grid; \
         egress allows at most {MAX_SEAT_GRID_POINTS} (limits::MAX_SEAT_GRID_POINTS, 200 s of pulse): a span \
         this long is usually milliseconds written under `time[s]`",
        time_s.len()
    ))
}

/// A prescribed seat acceleration history; see the module documentation.
///
/// Default frame: the engine frame (linear) and the seat axes (angular), as the module documentation says.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatMotion {
    time_s: Vec<f64>,
    linear: Vec<Vector3<f64>>,
    angular_seat: Vec<Vector3<f64>>,
    frame: LinearFrame,
    omega0_seat: Vector3<f64>,
    /// ATB's option-2 interpolation ([`crate::numerics::interp::quadratic_pairs`]) instead of linear.
    quadratic: bool,
    grid: Vec<Knot>,
}

impl SeatMotion {
    /// A seat that never moves.
    pub fn stationary() -> Self {
        Self::new(vec![0.0, 1.0], vec![Vector3::zeros(); 2], vec![Vector3::zeros(); 2]).expect("valid")
    }

    /// From samples: `time_s` \[s\] strictly increasing, first sample `>= 0` (t = 0 is the pulse
    /// start; the settle phase runs before it); `linear` acceleration of the seat-frame origin in the
    /// engine frame [m/s^2] (ATB axes: an upward ejection is along `-z`); `angular_seat` the
    /// seat's angular acceleration in its own axes [rad/s^2]. Errors name the offending sample.
    pub fn new(time_s: Vec<f64>, linear: Vec<Vector3<f64>>, angular_seat: Vec<Vector3<f64>>) -> Result<Self> {
        Self::in_frame(time_s, linear, angular_seat, LinearFrame::Engine)
    }

    /// As [`Self::new`], with the linear samples given in `frame`.
    pub fn in_frame(
        time_s: Vec<f64>,
        linear: Vec<Vector3<f64>>,
        angular_seat: Vec<Vector3<f64>>,
        frame: LinearFrame,
    ) -> Result<Self> {
        let n = time_s.len();
        if n < 2 || linear.len() != n || angular_seat.len() != n {
            return Err(Error::invalid(
                SRC,
                "time_s",
                format!(
                    "need >= 2 samples and equal lengths (time {n}, linear {}, angular {})",
                    linear.len(),
                    angular_seat.len()
                ),
            ));
        }
        for i in 0..n {
            let t = time_s[i];
            if !t.is_finite() || (i == 0 && t < 0.0) || (i > 0 && t <= time_s[i - 1]) {
                return Err(Error::invalid(
                    SRC,
                    format!("time_s[{i}]"),
                    format!("time {t} s must be finite, >= 0 and increasing"),
                ));
            }
            if !linear[i].iter().all(|v| v.is_finite()) {
                return Err(Error::invalid(SRC, format!("linear[{i}]"), "acceleration is not finite"));
            }
            if !angular_seat[i].iter().all(|v| v.is_finite()) {
                return Err(Error::invalid(
                    SRC,
                    format!("angular[{i}]"),
                    "angular acceleration is not finite",
                ));
            }
        }
        if let Some(k) = (0..n).find(|&i| linear[i].norm() > MAX_SEAT_ACCEL_G * G) {
            return Err(Error::invalid(
                SRC,
                format!("linear[{k}]"),
                format!(
                    "{:.1} g at t = {} s is no seat pulse (limits::MAX_SEAT_ACCEL_G = {MAX_SEAT_ACCEL_G} g)",
                    linear[k].norm() / G,
                    time_s[k]
                ),
            ));
        }
        check_grid(&time_s).map_err(|msg| Error::invalid(SRC, "time_s", msg))?;
        let mut m = Self {
            time_s,
            linear,
            angular_seat,
            frame,
            omega0_seat: Vector3::zeros(),
            quadratic: false,
            grid: Vec::new(),
        };
        m.integrate();
        Ok(m)
    }

    /// A sampled history along one direction: `accel[i]` [m/s^2] times the unit vector `dir`
    /// (engine frame), zero angular acceleration.
    pub fn along(dir: Vector3<f64>, time_s: Vec<f64>, accel: &[f64]) -> Result<Self> {
        let lin = accel.iter().map(|a| *a * dir).collect();
        let n = time_s.len();
        Self::new(time_s, lin, vec![Vector3::zeros(); n])
    }

    /// The same motion with the seat turning at `omega0_seat` [rad/s, seat axes] at the first sample.
    pub fn with_initial_omega(mut self, omega0_seat: Vector3<f64>) -> Result<Self> {
        if !omega0_seat.iter().all(|v| v.is_finite()) {
            return Err(Error::invalid(SRC, "initial_omega", "initial angular velocity is not finite"));
        }
        self.omega0_seat = omega0_seat;
        self.integrate();
        Ok(self)
    }

    /// The same motion with the samples interpolated as ATB's vehicle option 2: parabolas over
    /// pairs of intervals ([`crate::numerics::interp::quadratic_pairs`]). Errors unless the samples are
    /// equally spaced and odd in number. RK4 integrates the quadratic pieces exactly.
    pub fn with_quadratic_pairs(mut self) -> Result<Self> {
        let n = self.time_s.len();
        let h = (self.time_s[n - 1] - self.time_s[0]) / (n - 1) as f64;
        if n % 2 == 0 || self.time_s.windows(2).any(|w| ((w[1] - w[0]) - h).abs() > 1e-9 * h) {
            return Err(Error::invalid(
                SRC,
                "time_s",
                format!("quadratic pairs need an odd number of equally spaced samples, got {n}"),
            ));
        }
        self.quadratic = true;
        self.integrate();
        Ok(self)
    }

    /// Sample times \[s\].
    pub fn time_s(&self) -> &[f64] {
        &self.time_s
    }

    /// Sampled linear acceleration [m/s^2], in [`Self::frame`].
    pub fn linear(&self) -> &[Vector3<f64>] {
        &self.linear
    }

    /// Sampled angular acceleration, seat axes [rad/s^2].
    pub fn angular(&self) -> &[Vector3<f64>] {
        &self.angular_seat
    }

    /// The frame of the linear samples.
    pub fn frame(&self) -> LinearFrame {
        self.frame
    }

    /// Whether the seat ever turns (non-zero angular acceleration or initial rate).
    pub fn rotates(&self) -> bool {
        self.omega0_seat != Vector3::zeros() || self.angular_seat.iter().any(|w| *w != Vector3::zeros())
    }

    /// Linear and angular samples interpolated at `t` [s] (zero outside the samples).
    fn inputs(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let n = self.time_s.len();
        if t < self.time_s[0] || t > self.time_s[n - 1] {
            return (Vector3::zeros(), Vector3::zeros());
        }
        if self.quadratic {
            let q = |v: &[Vector3<f64>]| crate::numerics::interp::quadratic_pairs(&self.time_s, v, t);
            return (q(&self.linear), q(&self.angular_seat));
        }
        let (i, u) = crate::numerics::interp::bracket(&self.time_s, t);
        let lerp = |v: &[Vector3<f64>]| v[i] + (v[i + 1] - v[i]) * u;
        (lerp(&self.linear), lerp(&self.angular_seat))
    }

    /// Time derivative of the integration state at `t`: (v, a, dq/dt, dw_seat/dt).
    fn rate(&self, t: f64, k: &Knot) -> (Vector3<f64>, Vector3<f64>, Quaternion<f64>, Vector3<f64>) {
        let (lin, alpha_seat) = self.inputs(t);
        let a = match self.frame {
            LinearFrame::Engine => lin,
            LinearFrame::Seat => UnitQuaternion::new_normalize(k.q) * lin,
        };
        let dq = k.q * Quaternion::from_imag(k.w_seat) * 0.5;
        (k.v, a, dq, alpha_seat)
    }

    /// One RK4 step of length `h` from `k` (the accelerations smooth over it).
    fn rk4(&self, k: &Knot, h: f64) -> Knot {
        let add = |k: &Knot, d: &(Vector3<f64>, Vector3<f64>, Quaternion<f64>, Vector3<f64>), s: f64| Knot {
            t: k.t + s,
            p: k.p + d.0 * s,
            v: k.v + d.1 * s,
            q: k.q + d.2 * s,
            w_seat: k.w_seat + d.3 * s,
        };
        let d1 = self.rate(k.t, k);
        let d2 = self.rate(k.t + h / 2.0, &add(k, &d1, h / 2.0));
        let d3 = self.rate(k.t + h / 2.0, &add(k, &d2, h / 2.0));
        let d4 = self.rate(k.t + h, &add(k, &d3, h));
        let w = h / 6.0;
        let q = k.q + (d1.2 + d2.2 * 2.0 + d3.2 * 2.0 + d4.2) * w;
        Knot {
            t: k.t + h,
            p: k.p + (d1.0 + d2.0 * 2.0 + d3.0 * 2.0 + d4.0) * w,
            v: k.v + (d1.1 + d2.1 * 2.0 + d3.1 * 2.0 + d4.1) * w,
            q: q / q.norm(),
            w_seat: k.w_seat + (d1.3 + d2.3 * 2.0 + d3.3 * 2.0 + d4.3) * w,
        }
    }

    /// Fill the grid from the first sample to the last.
    fn integrate(&mut self) {
        let mut k = Knot {
            t: self.time_s[0],
            p: Vector3::zeros(),
            v: Vector3::zeros(),
            q: Quaternion::identity(),
            w_seat: self.omega0_seat,
        };
        self.grid.clear();
        self.grid.push(k);
        for i in 0..self.time_s.len() - 1 {
            let (t0, t1) = (self.time_s[i], self.time_s[i + 1]);
            let m = ((t1 - t0) / MAX_STEP_S).ceil().max(1.0) as usize;
            for j in 1..=m {
                // grid times from the interval ends (no accumulated round-off), last one exactly t1
                let tj = if j == m { t1 } else { t0 + (t1 - t0) * (j as f64 / m as f64) };
                k = self.rk4(&k, tj - k.t);
                k.t = tj;
                self.grid.push(k);
            }
        }
    }

    /// The seat state at time `t` \[s\] (any `t`, also negative: the settle phase).
    pub fn state(&self, t: f64) -> SeatState {
        if t < self.time_s[0] {
            return SeatState::at_rest();
        }
        let last = self.grid[self.grid.len() - 1];
        let k = if t >= last.t {
            // coasting: constant velocity and body rate; the attitude turns about the fixed rate axis
            let tau = t - last.t;
            let q =
                UnitQuaternion::new_normalize(last.q) * UnitQuaternion::from_scaled_axis(last.w_seat * tau);
            Knot { t, p: last.p + last.v * tau, v: last.v, q: q.into_inner(), w_seat: last.w_seat }
        } else {
            let i = self.grid.partition_point(|g| g.t <= t) - 1;
            let g = &self.grid[i];
            if t == g.t {
                *g
            } else {
                self.rk4(g, t - g.t)
            }
        };
        let rotation = UnitQuaternion::new_normalize(k.q);
        let (lin, alpha_seat) = self.inputs(t);
        let acceleration = match self.frame {
            LinearFrame::Engine => lin,
            LinearFrame::Seat => rotation * lin,
        };
        SeatState {
            position: k.p,
            rotation,
            velocity: k.v,
            omega: rotation * k.w_seat,
            acceleration,
            alpha: rotation * alpha_seat,
        }
    }
}
