//! Prescribed seat motion: tabulated (ATB card C) or parametric catapult + rocket.

use nalgebra::Vector3;

/// Prescribed seat acceleration.
#[derive(Debug, Clone)]
pub enum Pulse {
    /// A table, linear interpolation.
    Table(TablePulse),
    /// A parametric catapult + rocket pulse along the inertial vertical.
    Parametric(ParametricPulse),
}

/// A tabulated seat acceleration in the seat frame.
#[derive(Debug, Clone)]
pub struct TablePulse {
    /// Sample times [s], finite, strictly increasing.
    pub t_s: Vec<f64>,
    /// Linear acceleration of the seat-frame origin along the seat axes [m/s^2] (x forward, y right, z down:
    /// an upward ejection has a negative z). Converted from the deck's deceleration in g by `a = -G d`.
    pub accel_mps2: Vec<Vector3<f64>>,
    /// Angular acceleration about the seat axes [rad/s^2], deck sign kept (not verified).
    pub angular_accel_rad_s2: Vec<Vector3<f64>>,
}

impl TablePulse {
    /// Linear acceleration [m/s^2] at `t_s`, linear between samples, held at the first/last sample outside.
    pub fn accel_mps2(&self, t_s: f64) -> Vector3<f64> {
        sample(&self.t_s, &self.accel_mps2, t_s)
    }

    /// Angular acceleration [rad/s^2] at `t_s`, interpolated as [`Self::accel_mps2`].
    pub fn angular_accel_rad_s2(&self, t_s: f64) -> Vector3<f64> {
        sample(&self.t_s, &self.angular_accel_rad_s2, t_s)
    }

    /// How far the table's angular accelerations would turn the seat over `[0, t_end_s]` if they were
    /// applied. The engine does not apply them (its seat translates only), so this says how long a run
    /// stays within a small seat rotation. Seat at rest at t = 0; the acceleration is zero outside the
    /// table, as in the engine's seat motion. The body-frame rate is integrated by the trapezoid rule
    /// and the attitude by exact rotation increments (`q <- q exp(w h)`), with h = 1e-4 s.
    pub fn unapplied_rotation(&self, t_end_s: f64) -> SeatRotationEstimate {
        let h = 1e-4;
        let n = (t_end_s.max(0.0) / h).ceil() as usize;
        let (t0, t1) = (self.t_s.first().copied().unwrap_or(0.0), self.t_s.last().copied().unwrap_or(0.0));
        let alpha = |t: f64| if t < t0 || t > t1 { Vector3::zeros() } else { self.angular_accel_rad_s2(t) };
        let mut q = nalgebra::UnitQuaternion::identity();
        let mut w = Vector3::zeros();
        let mut out = SeatRotationEstimate { max_deg: 0.0, at_end_deg: 0.0, first_5deg_s: None };
        for k in 0..n {
            let (ta, tb) = (k as f64 * h, ((k + 1) as f64 * h).min(t_end_s));
            let dt = tb - ta;
            let w_new = w + (alpha(ta) + alpha(tb)) * (0.5 * dt);
            q *= nalgebra::UnitQuaternion::from_scaled_axis((w + w_new) * (0.5 * dt));
            w = w_new;
            let deg = q.angle().to_degrees();
            out.max_deg = out.max_deg.max(deg);
            if deg > 5.0 && out.first_5deg_s.is_none() {
                out.first_5deg_s = Some(tb);
            }
            out.at_end_deg = deg;
        }
        out
    }
}

/// The seat rotation a table's (unapplied) angular accelerations imply; see
/// [`TablePulse::unapplied_rotation`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatRotationEstimate {
    /// Largest rotation angle from the t = 0 attitude over the window [deg].
    pub max_deg: f64,
    /// Rotation angle at the end of the window [deg].
    pub at_end_deg: f64,
    /// First time the angle exceeds 5 deg [s], if it does.
    pub first_5deg_s: Option<f64>,
}

/// Parametric catapult + rocket acceleration, upward along the inertial vertical, in SI.
/// Zero before `start_s`; linear rise to `peak_mps2` over `onset_s`; held `peak_hold_s`; linear fall to
/// `sustain_mps2` over `transition_s`; held until `thrust_end_s`; linear fall to zero over `tail_s`; zero after.
#[derive(Debug, Clone, PartialEq)]
pub struct ParametricPulse {
    /// Ignition [s].
    pub start_s: f64,
    /// Rise time [s].
    pub onset_s: f64,
    /// Peak acceleration [m/s^2], > 0.
    pub peak_mps2: f64,
    /// Time at the peak [s].
    pub peak_hold_s: f64,
    /// Fall time from the peak to the sustain level [s].
    pub transition_s: f64,
    /// Sustained acceleration [m/s^2], >= 0.
    pub sustain_mps2: f64,
    /// End of thrust [s], >= start + onset + hold + transition.
    pub thrust_end_s: f64,
    /// Fall time to zero after thrust end [s].
    pub tail_s: f64,
}

impl ParametricPulse {
    /// Corner points (t [s], a [m/s^2]) of the piecewise-linear shape.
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

/// Index `i` and weight `w` such that `x` lies between `xs[i]` and `xs[i + 1]` at fraction `w`;
/// clamped to the ends. `xs` must be non-decreasing and non-empty.
fn bracket(xs: &[f64], x: f64) -> (usize, f64) {
    let n = xs.len();
    if n < 2 || x <= xs[0] {
        return (0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 2, 1.0);
    }
    let i = xs.partition_point(|&v| v <= x).saturating_sub(1).min(n - 2);
    let dx = xs[i + 1] - xs[i];
    (i, if dx > 0.0 { (x - xs[i]) / dx } else { 0.0 })
}

fn sample(ts: &[f64], vs: &[Vector3<f64>], t: f64) -> Vector3<f64> {
    if vs.len() < 2 {
        return vs.first().copied().unwrap_or_else(Vector3::zeros);
    }
    let (i, w) = bracket(ts, t);
    vs[i] * (1.0 - w) + vs[i + 1] * w
}

/// Linear interpolation in `(x, y)` points (x non-decreasing), held at the end values outside.
pub fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    match points {
        [] => 0.0,
        [(_, y)] => *y,
        _ => {
            let n = points.len();
            if x <= points[0].0 {
                return points[0].1;
            }
            if x >= points[n - 1].0 {
                return points[n - 1].1;
            }
            let i = points.partition_point(|p| p.0 <= x).saturating_sub(1).min(n - 2);
            let dx = points[i + 1].0 - points[i].0;
            let w = if dx > 0.0 { (x - points[i].0) / dx } else { 0.0 };
            points[i].1 * (1.0 - w) + points[i + 1].1 * w
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Constant angular acceleration about one axis from t = 0: angle = alpha t^2 / 2 (closed form);
    /// 5 deg is first exceeded at sqrt(2 * 5 deg / alpha).
    #[test]
    fn unapplied_rotation_matches_closed_form() {
        let alpha = 2.0; // rad/s^2 about y
        let p = TablePulse { t_s: vec![0.0, 1.0], accel_mps2: vec![Vector3::zeros(); 2], angular_accel_rad_s2: vec![Vector3::new(0.0, alpha, 0.0); 2] };
        let r = p.unapplied_rotation(0.5);
        let exact = (0.5 * alpha * 0.25f64).to_degrees();
        assert!((r.at_end_deg - exact).abs() < 1e-9 * exact, "{} vs {exact}", r.at_end_deg);
        assert!((r.max_deg - exact).abs() < 1e-9 * exact);
        let t5 = (2.0 * 5f64.to_radians() / alpha).sqrt();
        assert!((r.first_5deg_s.unwrap() - t5).abs() <= 1e-4, "{:?} vs {t5}", r.first_5deg_s);
    }
}
