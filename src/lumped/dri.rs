//! Dynamic Response Index (MIL-S-9479A; Stech & Payne 1969), computed with the same exact solver as
//! the lumped model: `x'' + 2 z w x' + w^2 x = A(t)`, w = 52.9 rad/s, z = 0.224, `DRI = w^2 x_max / g`;
//! and its multi-axis form, the Brinkley dynamic response model (one such oscillator along each seat axis,
//! combined into the criterion beta).
//!
//! Brinkley model sources (Brinkley & Shaffer 1971, "Dynamic simulation techniques for the design of
//! escape systems", AMRL-TR-71-29; Brinkley et al. 1990, "Development of acceleration exposure limits
//! for advanced escape systems", AGARD-CP-472; used by NASA-STD-3001 Vol. 2 section 6.5 and
//! NASA/TM-2013-217380, "Application of the Brinkley dynamic response criterion to spacecraft transient
//! dynamic events"). Natural frequencies and damping ratios: x 62.8 rad/s, 0.2; y 58.0 rad/s, 0.09; z
//! 52.9 rad/s, 0.224 (z is the DRI's). Low-risk limits (restrained occupant): DRx +35 / -28, DRy
//! +14 / -14, DRz +15.2 / -13.4. These values were checked against two independent public
//! tabulations found with the project's search tool (both citing Brinkley 1985 / NASA-STD-3001); the
//! primary documents were not available, so the limits are secondary-source values.

use nalgebra::Vector3;
use serde::Serialize;

use crate::lumped::exact::Oscillator;
use crate::lumped::model::Phases;
use crate::lumped::solver::{check_input, check_resolution, simulate_into};
use crate::units::G;
use crate::Result;

/// DRI natural frequency [rad/s] (MIL-S-9479A).
pub const DRI_OMEGA: f64 = 52.9;
/// DRI damping ratio [-] (MIL-S-9479A).
pub const DRI_ZETA: f64 = 0.224;

/// Result of a DRI evaluation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Dri {
    /// Dynamic Response Index [-], `w^2 x_max / g` with `x_max` the largest spinal compression.
    pub dri: f64,
    /// Largest compression of the DRI spring \[m\] (positive = compression, i.e. toward the seat pan).
    pub max_compression_m: f64,
    /// Time of the largest compression \[s\].
    pub time_of_max_s: f64,
}

/// Displacement [m] of the oscillator (`omega` [rad/s], `zeta` [-]) driven by `accel_mps2` [m/s^2]
/// at `time_s` [s], from rest; negative = compression (the mass lags toward the base).
fn response(src: &str, time_s: &[f64], accel_mps2: &[f64], omega: f64, zeta: f64) -> Result<Vec<f64>> {
    check_input(src, time_s, accel_mps2)?;
    let ph =
        Phases { p1: Oscillator { c: 2.0 * zeta * omega, w2: omega * omega }, p2: None, dbot: f64::INFINITY };
    check_resolution(src, &ph, time_s)?;
    let mut d = vec![0.0; time_s.len()];
    simulate_into(&ph, time_s, accel_mps2, &mut d, None);
    Ok(d)
}

/// DRI of the seat acceleration `accel_mps2` [m/s^2, positive along the spine, head-ward seat motion]
/// sampled at `time_s` \[s\], starting from rest.
pub fn dri(src: &str, time_s: &[f64], accel_mps2: &[f64]) -> Result<Dri> {
    let d = response(src, time_s, accel_mps2, DRI_OMEGA, DRI_ZETA)?;
    let w2 = DRI_OMEGA * DRI_OMEGA;
    let (imax, xmax) =
        d.iter().enumerate().fold((0, 0.0), |(bi, bx), (i, &x)| if -x > bx { (i, -x) } else { (bi, bx) });
    Ok(Dri { dri: w2 * xmax / G, max_compression_m: xmax, time_of_max_s: time_s[imax] })
}

/// One axis of the Brinkley dynamic response model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrinkleyAxis {
    /// Axis name (`x`, `y`, `z`).
    pub axis: &'static str,
    /// Natural frequency [rad/s].
    pub omega: f64,
    /// Damping ratio [-].
    pub zeta: f64,
    /// Low-risk limit for positive DR [-].
    pub low_limit_pos: f64,
    /// Low-risk limit for negative DR [-] (a negative number).
    pub low_limit_neg: f64,
}

/// The Brinkley model's axes, x, y, z (sources in the module docs).
pub const BRINKLEY: [BrinkleyAxis; 3] = [
    BrinkleyAxis { axis: "x", omega: 62.8, zeta: 0.2, low_limit_pos: 35.0, low_limit_neg: -28.0 },
    BrinkleyAxis { axis: "y", omega: 58.0, zeta: 0.09, low_limit_pos: 14.0, low_limit_neg: -14.0 },
    BrinkleyAxis { axis: "z", omega: DRI_OMEGA, zeta: DRI_ZETA, low_limit_pos: 15.2, low_limit_neg: -13.4 },
];

/// Multi-axis dynamic response (Brinkley model) of a seat acceleration history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiAxisDri {
    /// Largest DR along x, y, z over the window [-] (x > 0: eyeballs in, the seat accelerating forward;
    /// y > 0: the seat accelerating to the right; z > 0: spinal compression, the seat accelerating
    /// headward). Each is >= 0 (0 when that sign never occurs).
    pub dr_max: [f64; 3],
    /// Most negative DR along x, y, z over the window [-], each <= 0.
    pub dr_min: [f64; 3],
    /// Brinkley criterion against the low-risk limits, the largest over time of
    /// `beta(t) = sqrt(sum_i (DR_i(t) / DR_i,lim)^2)` with the limit of DR_i(t)'s sign [-]; <= 1 is low risk.
    pub beta_low: f64,
    /// Time of `beta_low` \[s\].
    pub time_of_beta_s: f64,
}

/// Brinkley multi-axis dynamic response of the seat acceleration `accel_seat_mps2` [m/s^2] given in the
/// seat's ATB axes (x forward, y right, z **down**; gravity not included, as for the DRI) at `time_s`
/// \[s\], from rest. The z input is the head-ward component `-a_z`, so that DRz equals the DRI of the
/// head-ward acceleration.
pub fn multi_axis_dri(src: &str, time_s: &[f64], accel_seat_mps2: &[Vector3<f64>]) -> Result<MultiAxisDri> {
    let sign = [1.0, 1.0, -1.0];
    let mut dr: Vec<Vec<f64>> = Vec::with_capacity(3);
    for (k, ax) in BRINKLEY.iter().enumerate() {
        let a: Vec<f64> = accel_seat_mps2.iter().map(|v| sign[k] * v[k]).collect();
        let w2 = ax.omega * ax.omega;
        dr.push(
            response(&format!("{src} (DR{})", ax.axis), time_s, &a, ax.omega, ax.zeta)?
                .iter()
                .map(|&x| w2 * -x / G)
                .collect(),
        );
    }
    let mut out =
        MultiAxisDri { dr_max: [0.0; 3], dr_min: [0.0; 3], beta_low: 0.0, time_of_beta_s: time_s[0] };
    for (n, &t) in time_s.iter().enumerate() {
        let mut b2 = 0.0;
        for (k, ax) in BRINKLEY.iter().enumerate() {
            let v = dr[k][n];
            out.dr_max[k] = out.dr_max[k].max(v);
            out.dr_min[k] = out.dr_min[k].min(v);
            let lim = if v >= 0.0 { ax.low_limit_pos } else { ax.low_limit_neg };
            b2 += (v / lim).powi(2);
        }
        if b2.sqrt() > out.beta_low {
            out.beta_low = b2.sqrt();
            out.time_of_beta_s = t;
        }
    }
    Ok(out)
}
