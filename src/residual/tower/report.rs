//! The tower loop's report: candidate records, where the baseline misses, error summaries.

use serde::Serialize;

use crate::residual::select::driver::Evaluation;
use crate::residual::select::verdict::Verdict;
use crate::residual::tower::data::TowerOptions;
use crate::residual::tower::errors::TowerErrors;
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
