//! The tower loop's report: candidate records, where the baseline misses, error summaries.

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, StudentsT};

use crate::residual::diagnose::chi2_sf;
use crate::residual::select::driver::Evaluation;
use crate::residual::select::verdict::Verdict;
use crate::residual::tower::data::{TowerOptions, TowerRow};
use crate::residual::tower::fit::predictions;
use crate::residual::tower::onset::OnsetReference;
use crate::residual::tower::spec::TowerFit;

/// The tower loop's detail of a candidate's refit (serialized in place in [`TowerCandidate`]).
#[derive(Debug, Clone, Serialize)]
pub struct TowerParams {
    /// Parameters of the refit (shared physical parameters; per-row coefficients for measurement effects;
    /// `bottoming` on a linear set: the first-phase stiffness factor, then `dk` and `dbot` \[m\]).
    pub params: Vec<f64>,
}

/// One candidate of the tower loop in one round: the driver's evaluation with the refit's parameters.
pub type TowerCandidate = Evaluation<TowerParams>;

/// Where the baseline misses: one feature.
#[derive(Debug, Clone, Serialize)]
pub struct FeatureMiss {
    /// Feature name.
    pub feature: &'static str,
    /// Mean residual `model - Table 1` (SI).
    pub mean: f64,
    /// Mean over its standard error.
    pub t: f64,
    /// Noise scale of the feature (SI).
    pub sigma: f64,
    /// Rows whose residual exceeds 3 noise scales from the median.
    pub outlier_rows: Vec<String>,
}

/// Per-row features.
#[derive(Debug, Clone, Serialize)]
pub struct TowerRowReport {
    /// Test number.
    pub test: String,
    /// Table 2 group of the declared model.
    pub group: String,
    /// Table 1 features.
    pub table1: [f64; 4],
    /// Baseline prediction.
    pub baseline: [f64; 4],
    /// Final prediction.
    #[serde(rename = "final")]
    pub final_: [f64; 4],
}

/// Error summary of a model over the rows.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TowerErrors {
    /// RMS of the displacement features (first- and second-turn C.G. displacement, model - Table 1)
    /// \[m\]; JSON `rms_error_m` like the curve loop's.
    #[serde(rename = "rms_error_m")]
    pub disp_rms_m: f64,
    /// RMS of the time features \[s\].
    pub time_rms_s: f64,
    /// Weighted chi2.
    pub chi2: f64,
    /// p-value of chi2 against chi2(n - p) (with noise scales estimated from 9 rows, indicative only).
    pub chi2_p: f64,
    /// Systematic-miss check: per feature, Student t (n - 1) of the mean residual against its own
    /// scatter; the smallest two-sided p-value times 4 (Bonferroni), capped at 1. Below 0.01: a
    /// systematic miss remains (the verdict's check; it needs no noise scale).
    pub systematic_p: f64,
}

/// The tower-loop report.
#[derive(Debug, Clone, Serialize)]
pub struct TowerReport {
    /// `clean`, `explained`, `ambiguous` or `unexplained`.
    pub verdict: Verdict,
    /// Accepted effects in order.
    pub accepted: Vec<&'static str>,
    /// Ambiguous pair, when the loop stopped on one.
    pub ambiguous: Vec<&'static str>,
    /// Noise scale per feature (SI).
    pub sigma: [f64; 4],
    /// Where the baseline misses.
    pub misses: Vec<FeatureMiss>,
    /// Baseline errors.
    pub baseline: TowerErrors,
    /// Final errors.
    #[serde(rename = "final")]
    pub final_: TowerErrors,
    /// Held-out displacement RMS before / after \[m\] (scored on the final model's held-out features).
    pub heldout: TowerHeldOutSummary,
    /// Final fit.
    pub final_fit: TowerFit,
    /// Reference: the declared parameters refit on Table 1 (shared factors on k1, k2, Dbot, zeta),
    /// no effect; its errors and factors.
    pub declared_refit: (TowerErrors, Vec<f64>),
    /// Reference outside the library: the pulse reconstruction's catapult onset rate refit.
    pub onset_reference: OnsetReference,
    /// Every candidate evaluation.
    pub candidates: Vec<TowerCandidate>,
    /// Per-row features.
    pub rows: Vec<TowerRowReport>,
    /// Options.
    pub options: TowerOptions,
    /// Notes.
    pub notes: Vec<String>,
}

/// Held-out summary.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TowerHeldOutSummary {
    /// Baseline held-out displacement RMS \[m\] (JSON `heldout.before_m` like the curve loop's).
    pub before_m: f64,
    /// Final held-out displacement RMS \[m\].
    pub after_m: f64,
    /// Baseline held-out time RMS \[s\].
    pub before_time_s: f64,
    /// Final held-out time RMS \[s\].
    pub after_time_s: f64,
}

pub(super) fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

pub(super) fn errors(rows: &[TowerRow], fit: &TowerFit, sigma: [f64; 4]) -> TowerErrors {
    let pred = predictions(rows, fit);
    let (mut sd, mut st) = (0.0, 0.0);
    for (r, f) in rows.iter().zip(&pred) {
        sd += (f[1] - r.obs[1]).powi(2) + (f[3] - r.obs[3]).powi(2);
        st += (f[0] - r.obs[0]).powi(2) + (f[2] - r.obs[2]).powi(2);
    }
    let n = 4 * rows.len();
    let dof = n.saturating_sub(fit.p.len()).max(1);
    let chi2: f64 = rows
        .iter()
        .zip(&pred)
        .flat_map(|(r, f)| (0..4).map(move |j| (f[j] - r.obs[j]) / sigma[j]))
        .map(|x| x * x)
        .sum();
    let nr = rows.len() as f64;
    let student = StudentsT::new(0.0, 1.0, nr - 1.0).ok();
    let systematic_p = (0..4)
        .map(|j| {
            let r: Vec<f64> = rows.iter().zip(&pred).map(|(row, f)| f[j] - row.obs[j]).collect();
            let mean = r.iter().sum::<f64>() / nr;
            let sd = (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (nr - 1.0)).sqrt();
            let t = mean / (sd / nr.sqrt()).max(1e-300);
            student.as_ref().map_or(f64::NAN, |d| 2.0 * d.sf(t.abs()))
        })
        .fold(1.0f64, f64::min);
    TowerErrors {
        disp_rms_m: (sd / (2 * rows.len()) as f64).sqrt(),
        time_rms_s: (st / (2 * rows.len()) as f64).sqrt(),
        chi2,
        chi2_p: chi2_sf(chi2, dof as f64),
        systematic_p: (4.0 * systematic_p).min(1.0),
    }
}
