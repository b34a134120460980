//! Data reduction of the seed paper's Figure 1: seat and occupant accelerometer channels -> relative
//! C.G. displacement of the occupant with respect to the seat, by subtraction and double integration.
//!
//! Data contract (other tools rely on it):
//! - accelerations in m/s^2, positive along the seat's direction of motion on its rail (up for +Gz);
//! - `cg_disp_m` = occupant C.G. position relative to the seat minus its value at t = 0, i.e. the
//!   double integral of (occupant - seat) from the first sample with t >= 0; negative when the C.G.
//!   moves toward the seat pan;
//! - samples with t < 0 form the pre-trigger window; returned series cover t >= 0 only.
//!
//! Order of operations: (1) optional pre-trigger mean removal per channel, over the whole record;
//! (2) optional CFC filter per channel, over the whole record; (3) subtraction; (4) trapezoid-rule
//! integration to velocity and then to displacement, starting at rest at the first sample with t >= 0.
//! Each trapezoid pass is second-order accurate: for a smooth relative acceleration r(t) and step h,
//! |velocity error| <= t h^2 max|r''| / 12 and |displacement error| <= h^2 (t max|r'| + t^2 max|r''| / 2) / 12.
//!
//! Hand-written: no crate implements the J211 filter or this reduction.

use crate::signal::cfc::{cfc_filter, Cfc};
use crate::{Error, Result};

/// Relative tolerance on the sample interval when a filter is requested: every step must be within
/// `1e-6 * dt` of the mean step `dt = (t_last - t_first) / (n - 1)`.
pub const UNIFORM_DT_REL_TOL: f64 = 1e-6;

/// Options of [`reduce`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ReduceOptions {
    /// Subtract each channel's mean over the pre-trigger window (t < 0) from that channel over the
    /// whole record, to remove accelerometer zero bias. Requires at least one sample with t < 0.
    pub remove_pretrigger_mean: bool,
    /// SAE J211 filter applied to each channel over the whole record (after mean removal, before
    /// subtraction). Requires uniform sampling (see [`UNIFORM_DT_REL_TOL`]). `None`: no filter.
    pub cfc: Option<Cfc>,
}

/// Result of [`reduce`]: series at the samples with t >= 0, all the same length.
#[derive(Debug, Clone, PartialEq)]
pub struct Reduced {
    /// Sample times \[s\], t >= 0 (the input's times from the first non-negative one on).
    pub time_s: Vec<f64>,
    /// Seat acceleration after mean removal and filtering [m/s^2], positive along the seat's
    /// direction of motion on its rail.
    pub seat_accel_mps2: Vec<f64>,
    /// Occupant minus seat acceleration after mean removal and filtering [m/s^2], same axis and sign.
    pub rel_accel_mps2: Vec<f64>,
    /// Occupant C.G. position relative to the seat minus its value at the first t >= 0 sample \[m\],
    /// same axis; negative when the C.G. moves toward the seat pan.
    pub cg_disp_m: Vec<f64>,
    /// Pre-trigger mean of the seat channel that was subtracted [m/s^2]; `None` when mean removal
    /// was not requested.
    pub pretrigger_mean_seat_mps2: Option<f64>,
    /// Pre-trigger mean of the occupant channel that was subtracted [m/s^2]; `None` when mean
    /// removal was not requested.
    pub pretrigger_mean_occupant_mps2: Option<f64>,
    /// Number of input samples with t < 0 (the pre-trigger window), whether or not they were used.
    pub pretrigger_samples: usize,
}

/// Reduce one test: seat and occupant acceleration [m/s^2] sampled at `time_s` \[s\] -> [`Reduced`].
///
/// `source` names the data (a file name) in error messages. Errors: unequal lengths, a non-finite
/// value, times not strictly increasing, fewer than 2 samples at t >= 0, mean removal requested with
/// no sample at t < 0, non-uniform sampling (relative tolerance [`UNIFORM_DT_REL_TOL`] on dt) when a
/// filter is requested, and the filter's own errors (e.g. a sample rate too low for the class).
pub fn reduce(
    source: &str,
    time_s: &[f64],
    seat_accel_mps2: &[f64],
    occupant_accel_mps2: &[f64],
    opts: &ReduceOptions,
) -> Result<Reduced> {
    let n = time_s.len();
    if seat_accel_mps2.len() != n || occupant_accel_mps2.len() != n {
        return Err(Error::input(
            source,
            format!(
                "channel lengths differ: time {n}, seat {}, occupant {}",
                seat_accel_mps2.len(),
                occupant_accel_mps2.len()
            ),
        ));
    }
    check_finite(source, "time_s", time_s)?;
    check_finite(source, "seat_accel_mps2", seat_accel_mps2)?;
    check_finite(source, "occupant_accel_mps2", occupant_accel_mps2)?;
    if let Some(i) = time_s.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::invalid(
            source,
            format!("time_s[{}]", i + 1),
            format!("times must be strictly increasing ({} after {})", time_s[i + 1], time_s[i]),
        ));
    }
    let i0 = time_s.partition_point(|&t| t < 0.0);
    if n - i0 < 2 {
        return Err(Error::input(source, format!("need at least 2 samples at t >= 0 s, got {}", n - i0)));
    }

    let mut seat = seat_accel_mps2.to_vec();
    let mut occ = occupant_accel_mps2.to_vec();
    let (mean_seat, mean_occ) = if opts.remove_pretrigger_mean {
        if i0 == 0 {
            return Err(Error::input(
                source,
                "pre-trigger mean removal needs samples at t < 0 s, found none",
            ));
        }
        (Some(subtract_mean_of_prefix(&mut seat, i0)), Some(subtract_mean_of_prefix(&mut occ, i0)))
    } else {
        (None, None)
    };

    if let Some(cfc) = opts.cfc {
        let dt = uniform_dt(source, time_s)?;
        // Re-home the filter's errors on `source` so that they name the data file.
        let filter = |x: &[f64], channel: &str| {
            cfc_filter(x, dt, cfc).map_err(|e| Error::input(source, format!("{channel} channel: {e}")))
        };
        seat = filter(&seat, "seat")?;
        occ = filter(&occ, "occupant")?;
    }

    let time = &time_s[i0..];
    let rel: Vec<f64> = occ[i0..].iter().zip(&seat[i0..]).map(|(o, s)| o - s).collect();
    let vel = cumulative_trapezoid(time, &rel);
    let disp = cumulative_trapezoid(time, &vel);
    Ok(Reduced {
        time_s: time.to_vec(),
        seat_accel_mps2: seat.split_off(i0),
        rel_accel_mps2: rel,
        cg_disp_m: disp,
        pretrigger_mean_seat_mps2: mean_seat,
        pretrigger_mean_occupant_mps2: mean_occ,
        pretrigger_samples: i0,
    })
}

/// `Err` naming the first non-finite element of `values` (`field[i]`).
fn check_finite(source: &str, field: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(Error::invalid(
            source,
            format!("{field}[{i}]"),
            format!("value is not finite ({})", values[i]),
        )),
        None => Ok(()),
    }
}

/// Subtract the mean of `x[..k]` (k > 0) from every element of `x`; returns that mean.
fn subtract_mean_of_prefix(x: &mut [f64], k: usize) -> f64 {
    let mean = x[..k].iter().sum::<f64>() / k as f64;
    x.iter_mut().for_each(|v| *v -= mean);
    mean
}

/// Mean sample interval of strictly increasing `t` (n >= 2), or `Err` when a step differs from it
/// by more than [`UNIFORM_DT_REL_TOL`] relative.
fn uniform_dt(source: &str, t: &[f64]) -> Result<f64> {
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    match t.windows(2).position(|w| ((w[1] - w[0]) - dt).abs() > UNIFORM_DT_REL_TOL * dt) {
        Some(i) => Err(Error::invalid(
            source,
            format!("time_s[{}]", i + 1),
            format!(
                "CFC filtering needs uniform sampling: step {} s differs from the mean step {dt} s by more than {UNIFORM_DT_REL_TOL} relative",
                t[i + 1] - t[i]
            ),
        )),
        None => Ok(dt),
    }
}

/// Cumulative trapezoid integral of `y` over `t`, starting at 0 at `t[0]` (second-order accurate).
fn cumulative_trapezoid(t: &[f64], y: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(y.len());
    let mut acc = 0.0;
    out.push(acc);
    for i in 1..y.len() {
        acc += 0.5 * (y[i - 1] + y[i]) * (t[i] - t[i - 1]);
        out.push(acc);
    }
    out
}
