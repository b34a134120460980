//! The loop on the seed paper's tower tests (issue 4, acceptance 5): the paper prints no curves, only
//! Table 1's statistics of each test (times and C.G. displacements of the first and second turns, and
//! the pulse statistics). So the data of this loop are the four turn features of each Table 1 row, the
//! seat pulses are the reconstruction of [`crate::paper::pulse`], and the declared model is the
//! bilinear model with Table 2's dummy parameters (the row's Table 2 group; `unknown_group` for rows
//! not in Table 2).
//!
//! Steps, mirroring the curve loop ([`crate::residual::curve`]) at the level of features:
//! 1. **Baseline**: predict every row's features (turns of [`crate::signal::turns`], refined to sub-sample
//!    by a parabola through the three samples at the minimum); residual `model - Table 1`.
//! 2. **Noise model**: one scale per feature kind from the baseline residuals, `1.4826 MAD` around
//!    their median (the test-to-test scatter of the miss; the systematic part, the median, is what an
//!    effect must explain), floored at Table 1's printed resolution (1 ms, 0.01 in) / sqrt(12). Held
//!    fixed for every candidate, like the GLS noise model of the curve loop.
//! 3. **Where it misses**: per feature, the mean residual and its `t = mean / (s / sqrt(n))`; per row,
//!    the features beyond 3 scales.
//! 4. **Candidates**: each library effect added to the current model and refit (bounded LM on the
//!    weighted feature residuals, the effect's multi-starts; the declared parameters stay at Table 2):
//!    physical effects share their parameters over the rows, measurement effects have one coefficient
//!    per row. Also reported, not a candidate: the declared parameters refit (shared factors on k1,
//!    k2, Dbot, zeta), which says whether the bilinear form with other numbers would do.
//! 5. **Gates** ([`crate::residual::gates::first_failed`]): `Delta chi2 = chi2_0 - chi2_1` against chi2(q) at
//!    `alpha / K`; `Delta BIC = -Delta chi2 + q ln n < -10` (a margin of 10, stricter than the curve
//!    loop's 0: the noise scales come from the same 9 rows); Wald |t| > 3 on a physical amplitude;
//!    held-out displacement RMS must fall: leave one row out for shared parameters; for a model with
//!    per-row coefficients, each held-out row's coefficients are fitted on its first turn and its
//!    second-turn displacement is the held-out datum (before and after on the same features, and
//!    below the baseline's on them too).
//! 6. **Ambiguity** and **verdict** as in the curve loop; the final check asks whether a systematic
//!    miss remains: per feature, the mean residual against its own row-to-row scatter (Student t,
//!    Bonferroni over the 4 features, alpha = 0.01; `unexplained` when it fails). The weighted chi2
//!    against chi2(n - p) is reported beside it, not used: its noise scales come from 9 rows.
//!
//! Steps 4 to 6 are the shared driver [`crate::residual::select::driver::forward_select`] (every candidate
//! passing the other gates gets the held-out evaluation; candidates recorded in library order) over
//! this loop's `SelectionProblem` (`problem.rs`). Files: `data.rs` (Table 1 rows, options),
//! `spec.rs` (model and parameter layout), `features.rs` (curve and turn features), `fit.rs`
//! (feature fits, predictions, Wald), `heldout.rs`, `problem.rs`, `report.rs`, `onset.rs`.

mod data;
mod errors;
mod features;
mod fit;
mod heldout;
mod onset;
mod problem;
mod report;
mod spec;

pub use data::{rows, rows_with_onset, TowerOptions, TowerRow, FEATURES};
pub use errors::TowerErrors;
pub use features::{curve, features};
pub use fit::predictions;
pub use heldout::HeldOutFeatures;
pub use onset::{onset_reference, OnsetReference};
pub use report::{
    FeatureMiss, TowerCandidate, TowerHeldOutSummary, TowerParams, TowerReport, TowerRowReport,
};
pub use spec::{DeclaredRefit, TowerFit, TowerSpec};

use data::RESOLUTION;
use errors::errors;
use fit::{fit_spec, weighted_residuals};
use heldout::heldout;
use problem::TowerProblem;
use report::median;

use crate::residual::select::driver::{forward_select, DriverOptions, HeldoutBudget, RecordOrder};
use crate::residual::select::verdict::Verdict;
use crate::{Error, Result};

/// Run the tower loop on `rows`.
pub fn run_tower_loop(rows: &[TowerRow], o: &TowerOptions) -> Result<TowerReport> {
    let n = rows.len();
    if n < 3 {
        return Err(Error::invalid("tower-loop", "rows", format!("need at least 3 Table 1 rows, got {n}")));
    }
    let w1 = rows[0].model.omega1();
    let baseline = TowerFit::declared();
    let pred0 = predictions(rows, &baseline);
    // noise model: robust scatter of the baseline miss per feature
    let mut sigma = [0.0; 4];
    let mut misses = Vec::new();
    for j in 0..4 {
        let r: Vec<f64> = rows.iter().zip(&pred0).map(|(row, f)| f[j] - row.obs[j]).collect();
        let med = median(&mut r.clone());
        let mut dev: Vec<f64> = r.iter().map(|x| (x - med).abs()).collect();
        sigma[j] = (1.4826 * median(&mut dev)).max(RESOLUTION[j] / 12f64.sqrt());
        let mean = r.iter().sum::<f64>() / n as f64;
        let sd = (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        let outlier_rows = rows
            .iter()
            .zip(&r)
            .filter(|(_, x)| (**x - med).abs() > 3.0 * sigma[j])
            .map(|(row, _)| row.test.clone())
            .collect();
        misses.push(FeatureMiss {
            feature: FEATURES[j],
            mean,
            t: mean / (sd / (n as f64).sqrt()).max(1e-300),
            sigma: sigma[j],
            outlier_rows,
        });
    }
    let baseline =
        TowerFit { chi2: weighted_residuals(rows, &baseline, sigma).iter().map(|x| x * x).sum(), ..baseline };
    let mut notes = vec![
        "data: Table 1 turn statistics (no curves are printed in the paper); pulses reconstructed from Table 1 (crate::paper::pulse)".to_string(),
        format!("rows not named in Table 2 use the {} dummy set", o.unknown_group),
    ];
    let mut problem = TowerProblem {
        rows,
        o,
        sigma,
        w1,
        baseline: baseline.clone(),
        base_ho: [None, None],
        cur_ho: [None, None],
    };
    let driver = DriverOptions {
        k_max: o.k_max,
        gates: o.gates,
        heldout: HeldoutBudget::Every,
        order: RecordOrder::Library,
        progress: o.progress.clone(),
    };
    let sel = forward_select(&mut problem, baseline.clone(), &driver)?;
    let mut base_ho = problem.base_ho;
    let current = sel.current;
    let (accepted, ambiguous) = (sel.accepted, sel.ambiguous);
    notes.extend(sel.notes);
    let candidates: Vec<TowerCandidate> = sel.evaluations;
    let b_err = errors(rows, &baseline, sigma);
    let f_err = errors(rows, &current, sigma);
    let second_only = !current.spec.measurement().is_empty();
    let hb = *base_ho[second_only as usize]
        .get_or_insert_with(|| heldout(rows, &baseline, sigma, second_only, w1));
    let ha = heldout(rows, &current, sigma, second_only, w1);
    if second_only {
        notes.push("held-out summary scored on the second-turn features (the final model has per-row coefficients, fitted on each held-out row's first turn)".into());
    }
    let refit_spec = TowerSpec { effects: vec![], refit_declared: DeclaredRefit::All };
    let refit = fit_spec(rows, &refit_spec, sigma, &baseline, w1);
    let refit_err = errors(rows, &refit, sigma);
    let obs: Vec<[f64; 4]> = rows.iter().map(|r| r.obs).collect();
    let onset_reference = onset_reference(o, sigma, &obs)?;
    let verdict = Verdict::decide(
        !ambiguous.is_empty(),
        !accepted.is_empty(),
        !(b_err.systematic_p < 0.01),
        !(f_err.systematic_p < 0.01),
    );
    let pf = predictions(rows, &current);
    Ok(TowerReport {
        verdict,
        accepted: accepted.iter().map(|e| e.name()).collect(),
        ambiguous: ambiguous.iter().map(|e| e.name()).collect(),
        sigma,
        misses,
        baseline: b_err,
        final_: f_err,
        heldout: TowerHeldOutSummary {
            before_m: hb.disp_rms_m,
            after_m: ha.disp_rms_m,
            before_time_s: hb.time_rms_s,
            after_time_s: ha.time_rms_s,
        },
        final_fit: current,
        declared_refit: (refit_err, refit.p),
        onset_reference,
        candidates,
        rows: rows
            .iter()
            .zip(pred0.iter().zip(&pf))
            .map(|(r, (b, f))| TowerRowReport {
                test: r.test.clone(),
                group: r.group.clone(),
                table1: r.obs,
                baseline: *b,
                final_: *f,
            })
            .collect(),
        options: o.clone(),
        notes,
    })
}
