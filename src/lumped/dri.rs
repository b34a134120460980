//! Dynamic Response Index (MIL-S-9479A; Stech & Payne 1969), computed with the same exact solver as
//! the lumped model: `x'' + 2 z w x' + w^2 x = A(t)`, w = 52.9 rad/s, z = 0.224, `DRI = w^2 x_max / g`.

use super::exact::Oscillator;
use super::solver::{check_input, check_resolution, simulate_into, Phases};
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
    /// Largest compression of the DRI spring [m] (positive = compression, i.e. toward the seat pan).
    pub max_compression_m: f64,
    /// Time of the largest compression [s].
    pub time_of_max_s: f64,
}

/// DRI of the seat acceleration `accel_mps2` [m/s^2, positive along the spine, head-ward seat motion]
/// sampled at `time_s` [s], starting from rest.
pub fn dri(src: &str, time_s: &[f64], accel_mps2: &[f64]) -> Result<Dri> {
    check_input(src, time_s, accel_mps2)?;
    let w2 = DRI_OMEGA * DRI_OMEGA;
    let ph = Phases { p1: Oscillator { c: 2.0 * DRI_ZETA * DRI_OMEGA, w2 }, p2: None, dbot: f64::INFINITY };
    check_resolution(src, &ph, time_s)?;
    let mut d = vec![0.0; time_s.len()];
    simulate_into(&ph, time_s, accel_mps2, &mut d, None);
    let (imax, xmax) = d.iter().enumerate().fold((0, 0.0), |(bi, bx), (i, &x)| if -x > bx { (i, -x) } else { (bi, bx) });
    Ok(Dri { dri: w2 * xmax / G, max_compression_m: xmax, time_of_max_s: time_s[imax] })
}
