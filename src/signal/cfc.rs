//! SAE J211-1 (Annex A) channel-frequency-class (CFC) low-pass filter.
//!
//! The filter is J211's digital 2-pole Butterworth-type section, run forward and then backward over
//! the record, which gives a zero-phase 4-pole response. With sample interval `T`:
//!
//! ```text
//! wd = 2 pi CFC 2.0775            (design angular frequency [rad/s])
//! wa = sin(wd T/2) / cos(wd T/2)
//! a0 = wa^2 / (1 + sqrt2 wa + wa^2),  a1 = 2 a0,  a2 = a0
//! b1 = -2 (wa^2 - 1) / (1 + sqrt2 wa + wa^2)
//! b2 = (-1 + sqrt2 wa - wa^2) / (1 + sqrt2 wa + wa^2)
//! y[i] = a0 x[i] + a1 x[i-1] + a2 x[i-2] + b1 y[i-1] + b2 y[i-2]
//! ```
//!
//! End handling follows the reference implementation `crashmetrics.signals.cfc_filter` (PyPI
//! crashmetrics 0.6.0, MIT) with its default padding, so both give the same numbers
//! (`validation/cfc/README.md`):
//! - each end is padded with [`PAD_S`] (10 ms) of samples, `n_pad = min(n - 1, round(0.010 / T))`
//!   (round half to even), by odd reflection about the end sample: `x[-k] = 2 x[0] - x[k]` and
//!   `x[n-1+k] = 2 x[n-1] - x[n-1-k]`, which keeps the end value and slope continuous;
//! - each pass starts from steady state at its first input sample (all four delay taps set to it);
//! - the padding is cut off the result, which has the input's length and unit.
//!
//! Hand-written: no crate implements SAE J211.

use crate::{Error, Result};
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2};

/// J211 factor between the channel frequency class and the design frequency of the 2-pole stage.
const J211_FREQUENCY_FACTOR: f64 = 2.0775;

/// Length of the odd-reflection padding added at each end before filtering \[s\].
pub const PAD_S: f64 = 0.010;

/// Pseudo-file name used in the errors of [`cfc_filter`].
const SOURCE: &str = "cfc_filter";

/// An SAE J211 channel frequency class. The class number equals the upper passband edge F_H in Hz.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Cfc {
    /// CFC 60: F_H = 60 Hz, F_N (nominal -3 dB) = 100 Hz. Whole-body/seat displacement channels.
    Cfc60,
    /// CFC 180: F_H = 180 Hz, F_N = 300 Hz.
    Cfc180,
    /// CFC 600: F_H = 600 Hz, F_N = 1000 Hz.
    Cfc600,
    /// CFC 1000: F_H = 1000 Hz, F_N = 1650 Hz. Head acceleration.
    Cfc1000,
}

impl Cfc {
    /// The class with number `n` (60, 180, 600 or 1000); any other number is an input error.
    pub fn from_class(n: u32) -> Result<Cfc> {
        match n {
            60 => Ok(Cfc::Cfc60),
            180 => Ok(Cfc::Cfc180),
            600 => Ok(Cfc::Cfc600),
            1000 => Ok(Cfc::Cfc1000),
            _ => Err(Error::input(
                "cfc",
                format!("unknown channel frequency class {n}; expected 60, 180, 600 or 1000"),
            )),
        }
    }

    /// The class number (60, 180, 600 or 1000), equal to the upper passband edge F_H \[Hz\].
    pub fn class(self) -> u32 {
        match self {
            Cfc::Cfc60 => 60,
            Cfc::Cfc180 => 180,
            Cfc::Cfc600 => 600,
            Cfc::Cfc1000 => 1000,
        }
    }

    /// Upper passband edge F_H \[Hz\] (= the class number); J211's corridor there is +0.5/-1 dB.
    pub fn passband_hz(self) -> f64 {
        f64::from(self.class())
    }

    /// Nominal cutoff F_N \[Hz\] (= 1.65 x class, e.g. 1650 Hz for CFC 1000): the J211 corner near
    /// which the response is about -3 dB; J211's corridor there is +0.5/-4 dB.
    pub fn cutoff_hz(self) -> f64 {
        // 60 -> 100, 180 -> 300, 600 -> 1000, 1000 -> 1650 (J211 Table 1).
        1.65 * self.passband_hz()
    }

    /// Design frequency of the 2-pole digital stage, wd / (2 pi) = 2.0775 x class \[Hz\].
    pub fn design_hz(self) -> f64 {
        J211_FREQUENCY_FACTOR * self.passband_hz()
    }
}

/// J211 coefficients `(a0, a1, a2, b1, b2)` of one 2-pole pass.
#[derive(Debug, Clone, Copy)]
struct Section {
    a0: f64,
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
}

impl Section {
    /// Coefficients for `cfc` at sample interval `dt_s`; `Err` when the sample rate is too low
    /// (wd T / 2 >= pi/2, where wa would be infinite or negative).
    fn new(cfc: Cfc, dt_s: f64) -> Result<Section> {
        let half_angle = PI * cfc.design_hz() * dt_s; // wd T / 2
        let wa = half_angle.sin() / half_angle.cos();
        if half_angle >= FRAC_PI_2 || !wa.is_finite() || wa <= 0.0 {
            return Err(Error::input(
                SOURCE,
                format!(
                    "sample rate {:.6} Hz is too low for CFC {}: J211 needs it above 2 x 2.0775 x CFC = {:.6} Hz",
                    1.0 / dt_s,
                    cfc.class(),
                    2.0 * cfc.design_hz()
                ),
            ));
        }
        let den = 1.0 + SQRT_2 * wa + wa * wa;
        let a0 = wa * wa / den;
        Ok(Section {
            a0,
            a1: 2.0 * a0,
            a2: a0,
            b1: -2.0 * (wa * wa - 1.0) / den,
            b2: (-1.0 + SQRT_2 * wa - wa * wa) / den,
        })
    }

    /// One causal pass over `x` in place, starting from steady state at `x[0]`.
    fn run(&self, x: &mut [f64]) {
        let Some(&first) = x.first() else { return };
        let (mut x1, mut x2, mut y1, mut y2) = (first, first, first, first);
        for v in x.iter_mut() {
            let xi = *v;
            let yi = self.a0 * xi + self.a1 * x1 + self.a2 * x2 + self.b1 * y1 + self.b2 * y2;
            *v = yi;
            (x2, x1) = (x1, xi);
            (y2, y1) = (y1, yi);
        }
    }
}

/// `Ok` when samples every `dt_s` seconds are fast enough for class `cfc` (`1/dt_s > 4.155 x CFC`, the
/// limit [`cfc_filter`] enforces); otherwise the same input error [`cfc_filter`] would return.
pub fn check_sample_rate(dt_s: f64, cfc: Cfc) -> Result<()> {
    Section::new(cfc, dt_s).map(|_| ())
}

/// Number of padding samples at each end for a record of `n` samples at interval `dt_s`.
fn pad_len(n: usize, dt_s: f64) -> usize {
    // Same operation order as the reference (0.010 s x sample rate), so ties round identically.
    let want = (PAD_S * (1.0 / dt_s)).round_ties_even();
    // `want` is finite and >= 0 here (dt_s > 0 and finite was checked by the caller).
    if want >= (n - 1) as f64 {
        n - 1
    } else {
        want as usize
    }
}

/// `x` with `p` samples of odd reflection (about the end samples) added at each end.
fn pad_odd(x: &[f64], p: usize) -> Vec<f64> {
    let n = x.len();
    let (first, last) = (x[0], x[n - 1]);
    let mut out = Vec::with_capacity(n + 2 * p);
    out.extend((1..=p).rev().map(|k| 2.0 * first - x[k]));
    out.extend_from_slice(x);
    out.extend((1..=p).map(|k| 2.0 * last - x[n - 1 - k]));
    out
}

/// Zero-phase SAE J211 CFC filter of `x` sampled every `dt_s` seconds (uniform sampling assumed).
///
/// Returns a series of the same length and unit as `x` (any unit; the filter has unit DC gain).
/// End handling: 10 ms odd-reflection padding and steady-state start of each pass, as in the module
/// docs. Errors (never panics): fewer than 3 samples, a non-finite sample, `dt_s` not finite or
/// `<= 0`, or a sample rate `1/dt_s` too low for the class (J211 wants it well above the cutoff; the
/// hard limit enforced is `pi * 2.0775 * CFC * dt_s < pi/2`, i.e. `1/dt_s > 4.155 * CFC`, beyond
/// which the bilinear-transformed prewarp `wa` is no longer finite and positive).
pub fn cfc_filter(x: &[f64], dt_s: f64, cfc: Cfc) -> Result<Vec<f64>> {
    if x.len() < 3 {
        return Err(Error::input(SOURCE, format!("need at least 3 samples to filter, got {}", x.len())));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(SOURCE, format!("x[{i}]"), format!("sample is not finite ({})", x[i])));
    }
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(Error::invalid(
            SOURCE,
            "dt_s",
            format!("sample interval must be finite and > 0 s, got {dt_s}"),
        ));
    }
    let section = Section::new(cfc, dt_s)?;
    let p = pad_len(x.len(), dt_s);
    let mut y = pad_odd(x, p);
    section.run(&mut y);
    y.reverse();
    section.run(&mut y);
    y.reverse();
    Ok(y[p..y.len() - p].to_vec())
}
