//! The curve loop: reduce -> noise model -> baseline (OLS start, GLS refit) -> diagnose -> screen and refit
//! each candidate -> gates -> accept the best passing one -> repeat -> verdict.
//!
//! Screening: the change of the whitened residual produced by each candidate's full refit, scored as
//! a likelihood ratio, orders the candidates; every candidate of the library is refit (K = 12 is cheap),
//! because a linearised score misses effects the baseline absorbs (Coulomb friction in the research
//! prototype). Held-out evaluation (the expensive gate) runs on the significant candidates only,
//! best-first, at most [`LoopOptions::max_heldout`] per round.
//!
//! Files: `options.rs` (settings), `prepare.rs` (records -> reduced tests + noise models),
//! `campaign.rs` (specs, GLS problem, fits, held-out error), `problem.rs` (the loop as a
//! [`SelectionProblem`](crate::residual::select::driver::SelectionProblem) for the shared driver
//! [`forward_select`]), `summary.rs` (the report's types), `report.rs` (table and plots).

pub mod campaign;
pub mod options;
pub mod prepare;
mod problem;
pub mod report;
mod summary;

pub use options::LoopOptions;
pub use prepare::prepare;
pub use summary::{Candidate, ErrorSummary, HeldOutSummary, LoopReport, ParamEstimate, TestErrors};

use campaign::{fit_spec, heldout, Prepared, SeatKernel, Spec};
use problem::{kernel_moved, CurveProblem};
use summary::{dmax_of, full_uses, parameters, summary};

use crate::fit::problem::FitSeries;
use crate::fit::{fit, FitOptions};
use crate::lumped::model::{Bottoming, Spring};
use crate::residual::augmented::AugmentedModel;
use crate::residual::select::driver::{forward_select, DriverOptions, HeldoutBudget, RecordOrder};
use crate::residual::select::verdict::Verdict;
use crate::{Error, Result};

/// Run the loop on prepared tests (whiteners are built here).
pub fn run_loop(mut tests: Vec<Prepared>, mass_kg: f64, o: &LoopOptions) -> Result<LoopReport> {
    if !(mass_kg.is_finite() && mass_kg > 0.0) {
        return Err(Error::invalid("loop", "--mass-kg", format!("occupant mass must be > 0, got {mass_kg}")));
    }
    // 1. OLS start from the existing fitter (coarse grid + LM), then the noise model's oscillator.
    let series: Vec<FitSeries> = tests
        .iter()
        .map(|t| FitSeries {
            name: t.name.clone(),
            time_s: t.t.clone(),
            seat_accel_mps2: t.a.clone(),
            cg_disp_m: t.d.clone(),
        })
        .collect();
    let ols = fit(&series, mass_kg, o.kind, &FitOptions { damping: o.damping, ..FitOptions::default() })?;
    let m = ols.fitted;
    let start: Vec<f64> = match m.spring {
        Spring { k1: k, bottoming: None } => vec![k, m.damping_ratio],
        Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => vec![k1, k2, dbot, m.damping_ratio],
    };
    let w1 = m.omega1();
    let mut whitener = AugmentedModel::plain(m);
    for t in tests.iter_mut() {
        t.set_whitener(&whitener, o.seat_kernel, o.discrete_kernels)?;
    }
    let dmax = dmax_of(&tests);
    // declared-model parameters the noise model was built with
    let mut wp = start.clone();
    let uses = full_uses(&tests);
    let base_spec = Spec { kind: o.kind, damping: o.damping, mass_kg, effects: vec![] };
    let mut baseline = fit_spec(&uses, &base_spec, &[start], dmax, w1, 200);
    drop(uses);
    // the trajectory kernel follows the GLS baseline (one rebuild and refit)
    if o.seat_kernel == SeatKernel::Trajectory && kernel_moved(o.seat_kernel, &base_spec, &baseline.p, &wp) {
        wp = baseline.p.clone();
        whitener = base_spec.model(&baseline.p);
        for t in tests.iter_mut() {
            t.set_whitener(&whitener, o.seat_kernel, o.discrete_kernels)?;
        }
        baseline = fit_spec(&full_uses(&tests), &base_spec, &[baseline.p.clone()], dmax, w1, 100);
    }
    let base_ho = heldout(&tests, &base_spec, &baseline.p, dmax, w1);
    let mut problem = CurveProblem::new(tests, o, dmax, w1, wp, base_ho.clone(), whitener);
    let driver = DriverOptions {
        k_max: o.k_max,
        gates: o.gates,
        heldout: HeldoutBudget::BestFirst { max: o.max_heldout },
        order: RecordOrder::Bic,
        progress: o.progress.clone(),
    };
    let sel = forward_select(&mut problem, baseline.clone(), &driver)?;
    let (tests, current, current_ho) = (problem.tests, sel.current, problem.current_ho);
    let (accepted, ambiguous, mut notes) = (sel.accepted, sel.ambiguous, sel.notes);
    let candidates: Vec<Candidate> = sel.evaluations;
    // report
    let (b_sum, b_per, b_curves) = summary(&tests, &baseline);
    let (f_sum, f_per, f_curves) = summary(&tests, &current);
    let verdict = Verdict::decide(
        !ambiguous.is_empty(),
        !accepted.is_empty(),
        b_sum.diagnostics.passes(),
        f_sum.diagnostics.passes(),
    );
    if verdict == Verdict::Unexplained && !accepted.is_empty() {
        notes.push("effects were accepted but the final whitened residual still fails whiteness/independence: residual structure not explained by the library".into());
    }
    let parameters = parameters(&tests, &current);
    let tests = &tests;
    let test_errs = tests
        .iter()
        .zip(b_per.iter().zip(&f_per))
        .map(|(t, (b, f))| TestErrors {
            name: t.name.clone(),
            before_rms_m: b.0,
            before_peak_m: b.1,
            after_rms_m: f.0,
            after_peak_m: f.1,
        })
        .collect();
    let residual_curves = tests
        .iter()
        .zip(b_curves.into_iter().zip(f_curves))
        .map(|(t, (b, f))| (t.name.clone(), t.grid.iter().map(|&g| t.t[g]).collect(), b, f))
        .collect();
    Ok(LoopReport {
        verdict,
        accepted,
        ambiguous,
        parameters,
        baseline: b_sum,
        final_: f_sum,
        heldout: HeldOutSummary {
            before_m: base_ho.rms_m,
            after_m: current_ho.rms_m,
            before_peak_m: base_ho.peak_m,
            after_peak_m: current_ho.peak_m,
            noise_floor_m: (tests
                .iter()
                .filter_map(|t| t.w.as_ref().map(|w| w.mean_variance()))
                .sum::<f64>()
                / tests.len().max(1) as f64)
                .sqrt(),
            method: if tests.len() > 1 {
                "leave-one-test-out; per-test coefficients fitted on the first half of the held-out test"
            } else {
                "late half of the record"
            },
        },
        tests: test_errs,
        candidates,
        noise: tests.iter().map(|t| t.noise).collect(),
        model: o.kind,
        notes,
        residual_curves,
        heldout_detail: [base_ho, current_ho],
    })
}
