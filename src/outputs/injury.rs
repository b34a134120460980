//! Injury measures of a run, each from its SAE J211-filtered channel: HIC15 (head, CFC 1000), Nij and the
//! peak axial loads of the upper neck (CFC 600), the peak lumbar compression against the 14 CFR 25.562
//! limit (CFC 600); the pulse's DRI and multi-axis (Brinkley) DRI come from `lumped::dri`.

use nalgebra::Vector3;
use serde::Serialize;

use crate::lumped::dri::{Dri, MultiAxisDri};
use crate::outputs::loadcell::LoadCell;
use crate::units::G;
use crate::{Error, Result};

/// HIC window of HIC15 \[s\] (FMVSS 208 S6.2: the largest window is 15 ms).
pub const HIC15_WINDOW_S: f64 = 0.015;

/// Largest lumbar compression allowed \[N\]: 14 CFR 25.562(c)(7), "the maximum compressive load measured
/// between the pelvis and the lumbar column of the ATD must not exceed 1,500 pounds" (6672 N).
pub const LUMBAR_COMPRESSION_LIMIT_N: f64 = 6672.0;

/// Nij critical intercepts (FMVSS 208, 49 CFR 571.208 S6.6(a), Table: Hybrid III 50th percentile male,
/// in-position): axial force \[N\] and flexion/extension moment [N m] at which each term reaches 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NijIntercepts {
    /// Tension intercept Fzc \[N\].
    pub tension_n: f64,
    /// Compression intercept Fzc \[N\] (a magnitude).
    pub compression_n: f64,
    /// Flexion intercept Myc [N m].
    pub flexion_nm: f64,
    /// Extension intercept Myc [N m] (a magnitude).
    pub extension_nm: f64,
}

/// FMVSS 208 intercepts for the Hybrid III 50th percentile male: 6806 N tension, 6160 N compression,
/// 310 N m flexion, 135 N m extension.
pub const NIJ_HYBRID3_50M: NijIntercepts =
    NijIntercepts { tension_n: 6806.0, compression_n: 6160.0, flexion_nm: 310.0, extension_nm: 135.0 };

/// Head Injury Criterion over windows no longer than a given width.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hic {
    /// `max over t1 < t2, t2 - t1 <= window of (t2 - t1) [mean a over (t1, t2) in g]^2.5` [-].
    pub hic: f64,
    /// Start of the maximising window \[s\].
    pub t1_s: f64,
    /// End of the maximising window \[s\].
    pub t2_s: f64,
}

/// HIC of the resultant head acceleration `accel_g` [g, >= 0] sampled at `time_s` \[s\] over windows of
/// at most `window_s` \[s\]: the mean over a window is the trapezoidal integral over its width, every pair
/// of samples no more than `window_s` apart is a candidate window. `src` names the input in errors.
pub fn hic(src: &str, time_s: &[f64], accel_g: &[f64], window_s: f64) -> Result<Hic> {
    if time_s.len() != accel_g.len() || time_s.len() < 2 {
        return Err(Error::input(
            src,
            format!(
                "HIC needs >= 2 samples of time and acceleration, got {} and {}",
                time_s.len(),
                accel_g.len()
            ),
        ));
    }
    if !(window_s.is_finite() && window_s > 0.0) {
        return Err(Error::input(src, format!("HIC window must be > 0 s, got {window_s}")));
    }
    for (i, (&t, &a)) in time_s.iter().zip(accel_g).enumerate() {
        if !(t.is_finite() && a.is_finite() && a >= 0.0) || (i > 0 && t <= time_s[i - 1]) {
            return Err(Error::input(src, format!("HIC sample {i}: time {t} s, resultant {a} g (times must increase, resultants be finite and >= 0)")));
        }
    }
    let mut integral = vec![0.0; time_s.len()];
    for i in 1..time_s.len() {
        integral[i] = integral[i - 1] + 0.5 * (accel_g[i] + accel_g[i - 1]) * (time_s[i] - time_s[i - 1]);
    }
    let tol = 1e-9 * window_s;
    let mut best = Hic { hic: 0.0, t1_s: time_s[0], t2_s: time_s[0] };
    for i in 0..time_s.len() {
        for j in i + 1..time_s.len() {
            let w = time_s[j] - time_s[i];
            if w > window_s + tol {
                break;
            }
            let h = w * ((integral[j] - integral[i]) / w).powf(2.5);
            if h > best.hic {
                best = Hic { hic: h, t1_s: time_s[i], t2_s: time_s[j] };
            }
        }
    }
    Ok(best)
}

/// Neck injury criterion `Nij = Fz / Fzc + My / Myc`, each intercept chosen by the load's sign.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Nij {
    /// Largest Nij over the record [-] (FMVSS 208 S6.6(a): must not exceed 1.0).
    pub nij: f64,
    /// Its mode: `NTE`, `NTF`, `NCE` or `NCF` (tension/compression, extension/flexion).
    pub mode: String,
    /// Its time \[s\].
    pub time_s: f64,
    /// Largest value of each mode, in the order NTE, NTF, NCE, NCF [-] (0 when it never occurs).
    pub by_mode: [f64; 4],
    /// The intercepts used.
    pub intercepts: NijIntercepts,
}

/// Nij of the upper-neck axial force `fz_n` \[N, > 0 tension\] and flexion moment `my_nm` \[N m, > 0
/// flexion\] at `time_s` \[s\] with intercepts `c`.
pub fn nij(time_s: &[f64], fz_n: &[f64], my_nm: &[f64], c: &NijIntercepts) -> Nij {
    const MODES: [&str; 4] = ["NTE", "NTF", "NCE", "NCF"];
    let mut out = Nij {
        nij: 0.0,
        mode: MODES[0].into(),
        time_s: time_s.first().copied().unwrap_or(0.0),
        by_mode: [0.0; 4],
        intercepts: *c,
    };
    for ((&t, &f), &m) in time_s.iter().zip(fz_n).zip(my_nm) {
        let (fc, k_f) = if f >= 0.0 { (c.tension_n, 0) } else { (c.compression_n, 2) };
        let (mc, k_m) = if m >= 0.0 { (c.flexion_nm, 1) } else { (c.extension_nm, 0) };
        let v = f.abs() / fc + m.abs() / mc;
        let k = k_f + k_m;
        out.by_mode[k] = out.by_mode[k].max(v);
        if v > out.nij {
            out.nij = v;
            out.mode = MODES[k].into();
            out.time_s = t;
        }
    }
    out
}

/// A peak value and its time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// The largest value, at least 0 (unit of the channel).
    pub value: f64,
    /// Its time \[s\] (the first sample when the channel never exceeds 0).
    pub time_s: f64,
}

/// Largest value of `v` (at least 0) and its time in `time_s`.
fn peak_at(time_s: &[f64], v: &[f64]) -> Peak {
    let mut p = Peak { value: 0.0, time_s: time_s.first().copied().unwrap_or(0.0) };
    for (&t, &x) in time_s.iter().zip(v) {
        if x > p.value {
            p = Peak { value: x, time_s: t };
        }
    }
    p
}

/// Peak loads of one load cell (its filtered channels) [N, N m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellPeaks {
    /// Peak axial compression \[N\].
    pub compression_n: Peak,
    /// Peak axial tension \[N\].
    pub tension_n: Peak,
    /// Peak shear magnitude \[N\].
    pub shear_n: Peak,
    /// Peak flexion moment [N m].
    pub flexion_nm: Peak,
    /// Peak extension moment (magnitude of the most negative My) [N m].
    pub extension_nm: Peak,
}

impl CellPeaks {
    /// The peaks of `cell` over `time_s`.
    pub fn of(time_s: &[f64], cell: &LoadCell) -> CellPeaks {
        let ext: Vec<f64> = cell.flexion_nm().iter().map(|m| -m).collect();
        CellPeaks {
            compression_n: peak_at(time_s, &cell.compression_n()),
            tension_n: peak_at(time_s, &cell.tension_n()),
            shear_n: peak_at(time_s, &cell.shear_n()),
            flexion_nm: peak_at(time_s, &cell.flexion_nm()),
            extension_nm: peak_at(time_s, &ext),
        }
    }
}

/// The lumbar check of 14 CFR 25.562(c)(7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LumbarCheck {
    /// Peak lumbar compression (CFC 600) \[N\].
    pub peak_compression_n: Peak,
    /// The limit \[N\] ([`LUMBAR_COMPRESSION_LIMIT_N`]).
    pub limit_n: f64,
    /// Whether the peak compression is at or below the limit.
    pub pass: bool,
}

/// The injury measures of a run (`summary.json` `injury`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Injury {
    /// Which filtered channels the measures use.
    pub channels: String,
    /// DRI of the pulse along the rail (MIL-S-9479A), over the simulated window.
    pub dri: Dri,
    /// Multi-axis DRI (Brinkley model) of the seat acceleration, low-risk criterion beta.
    pub multi_axis_dri: MultiAxisDri,
    /// HIC15 of the head resultant specific force (CFC 1000) in g.
    pub hic15: Hic,
    /// Peak head resultant specific force (CFC 1000) \[g\].
    pub peak_head_accel_g: Peak,
    /// Upper-neck Nij (CFC 600, moment about the HP joint, i.e. the head-neck pivot).
    pub nij: Nij,
    /// Upper-neck peak loads (CFC 600).
    pub neck: CellPeaks,
    /// Lumbar peak loads (CFC 600).
    pub lumbar: CellPeaks,
    /// Lumbar compression against 14 CFR 25.562(c)(7).
    pub lumbar_check: LumbarCheck,
}

impl Injury {
    /// The measures from the filtered channels: head specific force in head axes `head_cfc1000_mps2`
    /// [m/s^2], upper-neck and lumbar load cells (CFC 600), and the pulse's DRI and multi-axis DRI.
    pub fn new(
        time_s: &[f64],
        head_cfc1000_mps2: &[Vector3<f64>],
        neck_cfc600: &LoadCell,
        lumbar_cfc600: &LoadCell,
        dri: Dri,
        multi_axis_dri: MultiAxisDri,
    ) -> Result<Injury> {
        let head_g: Vec<f64> = head_cfc1000_mps2.iter().map(|a| a.norm() / G).collect();
        let lumbar = CellPeaks::of(time_s, lumbar_cfc600);
        Ok(Injury {
            channels:
                "head acceleration CFC 1000; upper neck and lumbar forces and moments CFC 600 (SAE J211-1)"
                    .into(),
            dri,
            multi_axis_dri,
            hic15: hic("head acceleration (CFC 1000)", time_s, &head_g, HIC15_WINDOW_S)?,
            peak_head_accel_g: peak_at(time_s, &head_g),
            nij: nij(time_s, &neck_cfc600.axial_n(), &neck_cfc600.flexion_nm(), &NIJ_HYBRID3_50M),
            neck: CellPeaks::of(time_s, neck_cfc600),
            lumbar,
            lumbar_check: LumbarCheck {
                peak_compression_n: lumbar.compression_n,
                limit_n: LUMBAR_COMPRESSION_LIMIT_N,
                pass: lumbar.compression_n.value <= LUMBAR_COMPRESSION_LIMIT_N,
            },
        })
    }
}
