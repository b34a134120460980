//! Interpolation in sampled tables, shared by the pulse, the seat motion, the force laws and the
//! studies (one home for it, below the model).

use nalgebra::Vector3;

/// ATB's option-2 interpolation of samples `vs` at equally spaced times `ts` (an odd number, >= 3):
/// the parabola through samples `2k`, `2k + 1`, `2k + 2` on `[ts[2k], ts[2k + 2]]`; held at the end
/// values outside. (With fewer than 3 samples, linear.)
pub fn quadratic_pairs(ts: &[f64], vs: &[Vector3<f64>], t: f64) -> Vector3<f64> {
    let n = ts.len().min(vs.len());
    if n < 3 {
        return interpolate_vec3(ts, vs, t);
    }
    if t <= ts[0] {
        return vs[0];
    }
    if t >= ts[n - 1] {
        return vs[n - 1];
    }
    let h = (ts[n - 1] - ts[0]) / (n - 1) as f64;
    let k = (((t - ts[0]) / (2.0 * h)).floor() as usize).min((n - 1) / 2 - 1);
    let c = 2 * k + 1;
    let x = (t - ts[c]) / h;
    vs[c - 1] * (0.5 * x * (x - 1.0)) - vs[c] * ((x - 1.0) * (x + 1.0)) + vs[c + 1] * (0.5 * x * (x + 1.0))
}

/// Index `i` and weight `w` such that `x` lies between `xs[i]` and `xs[i + 1]` at fraction `w`;
/// clamped to the ends. `xs` must be non-decreasing and non-empty.
pub fn bracket(xs: &[f64], x: f64) -> (usize, f64) {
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

/// Linear interpolation of vectors `vs` at times `ts` (non-decreasing), held at the end values outside.
pub fn interpolate_vec3(ts: &[f64], vs: &[Vector3<f64>], t: f64) -> Vector3<f64> {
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
