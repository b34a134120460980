//! The curve loop's report: error summaries before and after, held-out summary, parameters with
//! intervals, candidate records.

use serde::Serialize;

use crate::lumped::model::ModelKind;
use crate::residual::curve::campaign::{
    plain_residual, std_errors, GlsProblem, HeldOut, Prepared, SpecFit, Use,
};
use crate::residual::diagnose::{diagnose, Diagnostics};
use crate::residual::effects::Effect;
use crate::residual::noise::NoiseParams;
use crate::residual::select::verdict::Verdict;

/// A named parameter with its 95 % interval.
#[derive(Debug, Clone, Serialize)]
pub struct ParamEstimate {
    /// Name (test-qualified for per-test coefficients).
    pub name: String,
    /// Value (SI).
    pub value: f64,
    /// 95 % interval.
    pub ci95: [f64; 2],
}

/// One candidate's evaluation in one round: the driver's record (the curve loop keeps no detail).
pub type Candidate = crate::residual::select::driver::Evaluation<()>;

/// Errors of one test.
#[derive(Debug, Clone, Serialize)]
pub struct TestErrors {
    /// Test name.
    pub name: String,
    /// Baseline plain RMS \[m\].
    pub before_rms_m: f64,
    /// Baseline peak |error| \[m\].
    pub before_peak_m: f64,
    /// Final plain RMS \[m\].
    pub after_rms_m: f64,
    /// Final peak |error| \[m\].
    pub after_peak_m: f64,
}

/// Plain error summary of a model.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ErrorSummary {
    /// Pooled RMS \[m\].
    pub rms_error_m: f64,
    /// Largest |error| \[m\].
    pub peak_error_m: f64,
    /// Whitened RSS.
    pub whitened_rss: f64,
    /// Residual diagnostics.
    pub diagnostics: Diagnostics,
}

/// Held-out summary.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct HeldOutSummary {
    /// Baseline held-out RMS \[m\].
    pub before_m: f64,
    /// Final held-out RMS \[m\].
    pub after_m: f64,
    /// Baseline held-out peak \[m\].
    pub before_peak_m: f64,
    /// Final held-out peak \[m\].
    pub after_peak_m: f64,
    /// How the held-out data were chosen.
    pub method: &'static str,
    /// Noise floor \[m\]: the RMS the noise model predicts for the random noise alone in the records
    /// (root of the mean covariance diagonal over the tests' grids). A held-out error near it is as
    /// low as the data can show (about 1 mm for the synthetic bench's 0.05 g per sample at 2 kHz).
    pub noise_floor_m: f64,
}

/// The loop's result.
#[derive(Debug, Clone, Serialize)]
pub struct LoopReport {
    /// `clean`, `explained`, `ambiguous` or `unexplained`.
    pub verdict: Verdict,
    /// Confidently accepted effects, in order.
    pub accepted: Vec<Effect>,
    /// Ambiguous pair (best first), when the loop stopped on one.
    pub ambiguous: Vec<Effect>,
    /// Parameters of the final model with 95 % intervals.
    pub parameters: Vec<ParamEstimate>,
    /// Baseline errors.
    pub baseline: ErrorSummary,
    /// Final-model errors (the ambiguous best member included, provisionally).
    #[serde(rename = "final")]
    pub final_: ErrorSummary,
    /// Held-out errors.
    pub heldout: HeldOutSummary,
    /// Per-test errors.
    pub tests: Vec<TestErrors>,
    /// Every candidate evaluation.
    pub candidates: Vec<Candidate>,
    /// Noise model per test.
    pub noise: Vec<NoiseParams>,
    /// Declared model.
    pub model: ModelKind,
    /// Notes.
    pub notes: Vec<String>,
    /// What predicted each held-out test, baseline and final (models, parameters, measurement
    /// coefficients; for comparisons with the truth of a synthetic campaign).
    #[serde(skip)]
    pub heldout_detail: [HeldOut; 2],
    /// Plot data: per test `(t, baseline residual, final residual)` on the grid [s, m, m].
    #[serde(skip)]
    pub residual_curves: Vec<(String, Vec<f64>, Vec<f64>, Vec<f64>)>,
}

pub(super) fn dmax_of(tests: &[Prepared]) -> f64 {
    tests.iter().map(|t| t.d.iter().fold(0.0f64, |m, &d| m.max(-d))).fold(0.0, f64::max)
}

pub(super) fn full_uses(tests: &[Prepared]) -> Vec<Use<'_>> {
    tests.iter().map(|t| Use { test: t, rows: t.grid.len() }).collect()
}

pub(super) fn summary(tests: &[Prepared], fit: &SpecFit) -> (ErrorSummary, Vec<(f64, f64)>, Vec<Vec<f64>>) {
    let uses = full_uses(tests);
    let prob = GlsProblem::new(uses.clone(), &fit.spec);
    let e = prob.per_test(&fit.p);
    let coefs = prob.coefficients(&fit.p);
    let u: Vec<Vec<f64>> = tests.iter().map(|t| t.grid.iter().map(|&g| t.a[g]).collect()).collect();
    let diag = diagnose(&e, &u);
    let rss: f64 = e.iter().flatten().map(|x| x * x).sum();
    let (mut ss, mut n, mut pk) = (0.0, 0usize, 0.0f64);
    let mut per = Vec::new();
    let mut curves = Vec::new();
    for (t, c) in tests.iter().zip(&coefs) {
        let r = plain_residual(t, &fit.spec, &fit.p, c);
        let s: f64 = r.iter().map(|x| x * x).sum();
        let p = r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        ss += s;
        n += r.len();
        pk = pk.max(p);
        per.push(((s / r.len() as f64).sqrt(), p));
        curves.push(t.grid.iter().map(|&g| r[g]).collect());
    }
    (
        ErrorSummary {
            rms_error_m: (ss / n as f64).sqrt(),
            peak_error_m: pk,
            whitened_rss: rss,
            diagnostics: diag,
        },
        per,
        curves,
    )
}

pub(super) fn parameters(tests: &[Prepared], fit: &SpecFit) -> Vec<ParamEstimate> {
    let uses = full_uses(tests);
    let se = std_errors(&uses, fit);
    let mut names: Vec<String> = match fit.spec.kind {
        ModelKind::Linear => vec!["k_N_per_m".into(), "damping_ratio".into()],
        ModelKind::Bilinear => {
            vec!["k1_N_per_m".into(), "k2_N_per_m".into(), "dbot_m".into(), "damping_ratio".into()]
        }
    };
    for e in fit.spec.physical() {
        for p in e.param_names() {
            names.push(format!("{}.{}", e.name(), p));
        }
    }
    let mut out: Vec<ParamEstimate> = names
        .into_iter()
        .zip(fit.p.iter().zip(&se))
        .map(|(name, (&v, &s))| ParamEstimate { name, value: v, ci95: [v - 1.96 * s, v + 1.96 * s] })
        .collect();
    let meas = fit.spec.measurement();
    let coefs = GlsProblem::new(uses, &fit.spec).coefficients(&fit.p);
    for (t, c) in tests.iter().zip(coefs) {
        for (e, (v, s)) in meas.iter().zip(c) {
            out.push(ParamEstimate {
                name: format!("{}.{}[{}]", e.name(), e.param_names()[0], t.name),
                value: v,
                ci95: [v - 1.96 * s, v + 1.96 * s],
            });
        }
    }
    out
}
