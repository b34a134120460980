//! Fitting the lumped model to measured or simulated C.G. curves, one test or a campaign of tests
//! sharing one parameter set (as the paper's Table 2 uses one set per dummy weight).
//!
//! Strategy: the linear model starts from a coarse grid over natural frequency and damping ratio,
//! refined by bounded Levenberg-Marquardt. The bilinear model's bottoming distance is a threshold
//! parameter whose SSE surface has local minima: it is profiled on a grid (k1, k2, zeta refitted at each
//! Dbot), and the best grid point is refined with all four parameters free. Uncertainties come from the
//! central-difference Jacobian at the solution, `cov = s^2 (J^T J)^-1`, `s^2 = SSE/(N - p)`, with
//! Student-t 95 % intervals; they assume independent residuals of equal variance (white measurement
//! noise), which double-integrated accelerometer noise is not (see the residual loop for that case).

pub mod lm;
pub mod problem;
pub mod report;

use std::collections::BTreeMap;

use nalgebra::DMatrix;
use statrs::distribution::{ContinuousCDF, StudentsT};

use crate::lumped::model::DampingMode;
pub use crate::lumped::model::ModelKind;
use crate::units::{INCH, LBF_PER_IN, LB_MASS};
use crate::{Error, Result};
use lm::{jacobian, minimize, sse, LmOptions, Problem};
pub use problem::{FitSeries, LumpedProblem};
pub use report::{Estimate, FitReport, TestError};

/// Search box and options of a fit.
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    /// Damping interpretation for the bilinear phases.
    pub damping: DampingMode,
    /// Stiffness bounds [N/m].
    pub k_bounds: (f64, f64),
    /// Damping-ratio bounds [-].
    pub zeta_bounds: (f64, f64),
    /// Bottoming-distance bounds as fractions of the largest measured compression.
    pub dbot_fraction_bounds: (f64, f64),
    /// Number of grid points of the bottoming-distance profile.
    pub dbot_grid: usize,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            damping: DampingMode::RatioEachPhase,
            // 5.7 to 57,000 lb/in
            k_bounds: (1.0e3, 1.0e7),
            zeta_bounds: (0.0, 3.0),
            dbot_fraction_bounds: (0.05, 0.98),
            dbot_grid: 12,
        }
    }
}

const K_SCALE: f64 = 1.0e5;
/// Largest sample count per test in the coarse searches.
const COARSE_SAMPLES: usize = 750;
/// Largest sample interval in the coarse searches [s].
const COARSE_DT: f64 = 1.0e-3;

fn solve_free(
    prob: &LumpedProblem,
    p0: &[f64],
    lo: &[f64],
    hi: &[f64],
    scale: &[f64],
    iters: usize,
) -> lm::LmResult {
    let opts = LmOptions { max_iters: iters, ..LmOptions::default() };
    minimize(prob, p0, lo, hi, scale, &opts)
}

/// Fit the linear model. Returns `[k, zeta]` and the solver result.
fn fit_linear_params(prob: &mut LumpedProblem, o: &FitOptions) -> Result<lm::LmResult> {
    prob.fixed = vec![None, None];
    let m = prob.mass_kg;
    let mut best = (f64::INFINITY, [0.0, 0.0]);
    let mut r = vec![0.0; prob.n_residuals()];
    // coarse grid: natural frequency 15..250 rad/s (log), zeta 0.05..2
    for i in 0..14 {
        let w = 15.0 * (250.0f64 / 15.0).powf(i as f64 / 13.0);
        let k = (w * w * m).clamp(o.k_bounds.0, o.k_bounds.1);
        for &z in &[0.05f64, 0.15, 0.3, 0.5, 0.75, 1.0, 1.4, 2.0] {
            let z = z.clamp(o.zeta_bounds.0, o.zeta_bounds.1);
            if prob.check_resolution(&[k, z]).is_err() {
                continue;
            }
            prob.residuals(&[k, z], &mut r);
            let f = sse(&r);
            if f < best.0 {
                best = (f, [k, z]);
            }
        }
    }
    if !best.0.is_finite() {
        return Err(Error::input(
            "fit",
            "no starting point: the sampling is too coarse for any stiffness in the search range",
        ));
    }
    let res = solve_free(
        prob,
        &best.1,
        &[o.k_bounds.0, o.zeta_bounds.0],
        &[o.k_bounds.1, o.zeta_bounds.1],
        &[K_SCALE, 0.1],
        200,
    );
    Ok(res)
}

/// Fewest samples per free parameter a fit accepts: with fewer, the parameters end on their bounds
/// carrying no information (a 3-sample file fitted "perfectly").
const MIN_SAMPLES_PER_PARAM: usize = 5;

/// Refuse a fit the data cannot determine before running it: no motion at all, or too few samples.
fn refuse_degenerate(tests: &[FitSeries], kind: ModelKind) -> Result<()> {
    let p = match kind {
        ModelKind::Linear => 2,
        ModelKind::Bilinear => 4,
    };
    let n: usize = tests.iter().map(|t| t.time_s.len()).sum();
    if n < MIN_SAMPLES_PER_PARAM * p {
        return Err(Error::Unidentifiable(format!(
            "{n} samples for {p} parameters of the {} model; a fit needs at least {}",
            kind.name(),
            MIN_SAMPLES_PER_PARAM * p
        )));
    }
    let moves = |v: &[f64]| v.iter().any(|x| *x != 0.0);
    if !tests.iter().any(|t| moves(&t.cg_disp_m)) {
        return Err(Error::Unidentifiable(
            "the C.G. displacement is zero in every sample: no motion to fit".into(),
        ));
    }
    if !tests.iter().any(|t| moves(&t.seat_accel_mps2)) {
        return Err(Error::Unidentifiable(
            "the seat acceleration is zero in every sample: nothing drives the model".into(),
        ));
    }
    Ok(())
}

/// Fit the lumped `kind` model to `tests` (one test or a campaign sharing one parameter set) for an
/// occupant of mass `mass_kg`.
pub fn fit(tests: &[FitSeries], mass_kg: f64, kind: ModelKind, o: &FitOptions) -> Result<FitReport> {
    if !(mass_kg.is_finite() && mass_kg > 0.0) {
        return Err(Error::invalid("fit", "mass", format!("occupant mass must be > 0, got {mass_kg} kg")));
    }
    refuse_degenerate(tests, kind)?;
    // Coarse searches (linear start, bottoming profile) run on decimated copies with at most
    // COARSE_SAMPLES samples and intervals <= COARSE_DT; the final refinement uses every sample.
    let coarse: Vec<FitSeries> = tests
        .iter()
        .map(|t| {
            let dt = crate::lumped::solver::max_dt(&t.time_s);
            let by_count = t.time_s.len().div_ceil(COARSE_SAMPLES);
            let by_dt = ((COARSE_DT / dt).floor() as usize).max(1);
            t.decimated(by_count.min(by_dt).max(1))
        })
        .collect();
    let mut lin_prob = LumpedProblem::new(&coarse, mass_kg, ModelKind::Linear, o.damping)?;
    let lin_coarse = fit_linear_params(&mut lin_prob, o)?;
    let mut prob = LumpedProblem::new(tests, mass_kg, kind, o.damping)?;
    let mut coarse_prob = LumpedProblem::new(&coarse, mass_kg, kind, o.damping)?;
    let mut notes = Vec::new();
    let mut profile = Vec::new();
    let (full, result) = match kind {
        ModelKind::Linear => {
            prob.fixed = vec![None, None];
            let res = solve_free(
                &prob,
                &lin_coarse.p,
                &[o.k_bounds.0, o.zeta_bounds.0],
                &[o.k_bounds.1, o.zeta_bounds.1],
                &[K_SCALE, 0.1],
                200,
            );
            (res.p.clone(), res)
        }
        ModelKind::Bilinear => {
            let dmax = tests.iter().map(|t| t.max_compression()).fold(0.0, f64::max);
            if dmax <= 0.0 {
                return Err(Error::input(
                    "fit",
                    "the data never compresses (cg_disp never negative): bottoming cannot be fitted",
                ));
            }
            let (klin, zlin) = (lin_coarse.p[0], lin_coarse.p[1]);
            let dlo = o.dbot_fraction_bounds.0 * dmax;
            let dhi = o.dbot_fraction_bounds.1 * dmax;
            let lo3 = [o.k_bounds.0, o.k_bounds.0, o.zeta_bounds.0];
            let hi3 = [o.k_bounds.1, o.k_bounds.1, o.zeta_bounds.1];
            let mut best: Option<(f64, Vec<f64>)> = None;
            let n = o.dbot_grid.max(2);
            for i in 0..n {
                let d = dlo + (dhi - dlo) * i as f64 / (n - 1) as f64;
                coarse_prob.fixed = vec![None, None, Some(d), None];
                // start: k1 softer than the linear fit, k2 stiffer, so both phases are explored
                let mut cand: Option<lm::LmResult> = None;
                for (a, b) in [(1.0, 1.0), (0.6, 2.0)] {
                    let p0 = [klin * a, klin * b, zlin];
                    if coarse_prob.check_resolution(&[p0[0], p0[1], d, p0[2]]).is_err() {
                        continue;
                    }
                    let r = solve_free(&coarse_prob, &p0, &lo3, &hi3, &[K_SCALE, K_SCALE, 0.1], 40);
                    if cand.as_ref().is_none_or(|c| r.sse < c.sse) {
                        cand = Some(r);
                    }
                }
                let Some(c) = cand else { continue };
                profile.push((d, c.sse));
                if best.as_ref().is_none_or(|b| c.sse < b.0) {
                    best = Some((c.sse, vec![c.p[0], c.p[1], d, c.p[2]]));
                }
            }
            let (_, start) =
                best.ok_or_else(|| Error::input("fit", "bottoming profile found no valid starting point"))?;
            prob.fixed = vec![None; 4];
            let lo = [o.k_bounds.0, o.k_bounds.0, dlo, o.zeta_bounds.0];
            let hi = [o.k_bounds.1, o.k_bounds.1, dmax, o.zeta_bounds.1];
            let res = solve_free(&prob, &start, &lo, &hi, &[K_SCALE, K_SCALE, 0.01, 0.1], 200);
            (res.p.clone(), res)
        }
    };
    prob.fixed = vec![None; full.len()];
    prob.check_resolution(&full)?;
    build_report(&prob, &full, &result, profile, &mut notes, o)
}

fn build_report(
    prob: &LumpedProblem,
    full: &[f64],
    result: &lm::LmResult,
    profile: Vec<(f64, f64)>,
    notes: &mut Vec<String>,
    o: &FitOptions,
) -> Result<FitReport> {
    let n = prob.n_residuals();
    let p = full.len();
    let mut r = vec![0.0; n];
    prob.residuals(full, &mut r);
    let sse_v = sse(&r);
    let data = prob.data();
    let mean = data.iter().sum::<f64>() / n as f64;
    let sst: f64 = data.iter().map(|d| (d - mean).powi(2)).sum();
    let dof = n.saturating_sub(p).max(1);
    let s2 = sse_v / dof as f64;
    // covariance from the central-difference Jacobian at the solution
    let h: Vec<f64> = full.iter().map(|v| 1e-5 * v.abs().max(1e-6)).collect();
    let jac: DMatrix<f64> = jacobian(prob, full, &r, &h, true);
    let jtj = jac.transpose() * &jac;
    let cov = jtj.clone().try_inverse().map(|inv| inv * s2);
    if cov.is_none() {
        notes.push(
            "J^T J is singular: some parameters are not identifiable from these data; intervals are infinite"
                .into(),
        );
    }
    let mut unidentified: Vec<String> = Vec::new();
    if cov.is_none() {
        unidentified.push("the normal matrix J^T J is singular".into());
    }
    let t975 = StudentsT::new(0.0, 1.0, dof as f64).map(|d| d.inverse_cdf(0.975)).unwrap_or(1.959964);
    let (names, paper): (Vec<&str>, Vec<(&str, f64)>) = match prob.kind {
        ModelKind::Linear => {
            (vec!["k_N_per_m", "damping_ratio"], vec![("k_lb_per_in", LBF_PER_IN), ("damping_ratio", 1.0)])
        }
        ModelKind::Bilinear => (
            vec!["k1_N_per_m", "k2_N_per_m", "dbot_m", "damping_ratio"],
            vec![
                ("k1_lb_per_in", LBF_PER_IN),
                ("k2_lb_per_in", LBF_PER_IN),
                ("dbot_in", INCH),
                ("damping_ratio", 1.0),
            ],
        ),
    };
    let dmax = prob.tests.iter().map(|t| t.max_compression()).fold(0.0, f64::max);
    let (lo, hi): (Vec<f64>, Vec<f64>) = match prob.kind {
        ModelKind::Linear => (vec![o.k_bounds.0, o.zeta_bounds.0], vec![o.k_bounds.1, o.zeta_bounds.1]),
        ModelKind::Bilinear => (
            vec![o.k_bounds.0, o.k_bounds.0, o.dbot_fraction_bounds.0 * dmax, o.zeta_bounds.0],
            vec![o.k_bounds.1, o.k_bounds.1, dmax, o.zeta_bounds.1],
        ),
    };
    // the bottoming distance at the largest measured compression: k2 is not identifiable (below)
    let dbot_at_dmax = prob.kind == ModelKind::Bilinear && full[2] >= 0.999 * dmax;
    let mut estimates = Vec::new();
    let mut params = BTreeMap::new();
    let mut params_paper = BTreeMap::new();
    for j in 0..p {
        let se = cov.as_ref().map_or(f64::INFINITY, |c| c[(j, j)].max(0.0).sqrt());
        let v = full[j];
        let ci = [v - t975 * se, v + t975 * se];
        let (pn, ps) = paper[j];
        let at_bound = (v - lo[j]).abs() <= 1e-9 * lo[j].abs().max(1e-12)
            || (hi[j] - v).abs() <= 1e-9 * hi[j].abs().max(1e-12);
        if !(se.is_finite() && 2.0 * t975 * se < hi[j] - lo[j]) && cov.is_some() {
            unidentified.push(format!(
                "{} has no information (95 % interval {:.3e} .. {:.3e} is wider than its search range {:.3e} .. {:.3e})",
                names[j], ci[0], ci[1], lo[j], hi[j]
            ));
        }
        if at_bound {
            notes.push(format!(
                "{} = {v:e} sits on a bound of the search box; its interval is not reliable",
                names[j]
            ));
            // a spring parameter on its bound is set by the box, not by the data (e.g. the stiffest
            // spring allowed when the C.G. does not compress as a spring driven by the seat would);
            // the damping ratio (the last parameter of both models) may rest on 0 legitimately, and
            // a bottoming distance at the largest compression has its own reason below
            let spring_param = j + 1 < p;
            if spring_param && !(j == 2 && dbot_at_dmax) {
                unidentified.push(format!(
                    "{} = {v:.4e} sits on a bound of its search range {:.3e} .. {:.3e}: the box sets it, not the data",
                    names[j], lo[j], hi[j]
                ));
            }
        }
        params.insert(names[j].to_string(), v);
        params_paper.insert(pn.to_string(), v / ps);
        estimates.push(Estimate {
            name: names[j].into(),
            value: v,
            std_error: se,
            ci95: ci,
            paper_name: pn.into(),
            paper_value: v / ps,
            paper_ci95: [ci[0] / ps, ci[1] / ps],
            at_bound,
        });
    }
    if dbot_at_dmax {
        notes.push("the bottoming distance is at the largest measured compression: k2 is not identifiable (the data never bottom out)".into());
        unidentified.push("k2 is not identifiable: the bottoming distance sits at the largest compression (the data never bottom out; fit the linear model)".into());
    }
    let mut pred = vec![0.0; n];
    prob.predict(full, &mut pred);
    let mut tests = Vec::new();
    let mut curves = Vec::new();
    let mut off = 0;
    for t in prob.tests {
        let m = t.time_s.len();
        let e = &r[off..off + m];
        tests.push(TestError {
            name: t.name.clone(),
            n_samples: m,
            rms_error_m: (sse(e) / m as f64).sqrt(),
            peak_error_m: e.iter().fold(0.0f64, |a, x| a.max(x.abs())),
            max_compression_m: t.max_compression(),
        });
        curves.push(pred[off..off + m].to_vec());
        off += m;
    }
    Ok(FitReport {
        model: prob.kind,
        damping: prob.damping.name().into(),
        mass_kg: prob.mass_kg,
        weight_lb: prob.mass_kg / LB_MASS,
        params,
        params_paper_units: params_paper,
        estimates,
        rms_error_m: (sse_v / n as f64).sqrt(),
        peak_error_m: r.iter().fold(0.0f64, |a, x| a.max(x.abs())),
        r_squared: if sst > 0.0 { 1.0 - sse_v / sst } else { f64::NAN },
        residual_sd_m: s2.sqrt(),
        n_samples: n,
        n_params: p,
        tests,
        iterations: result.iterations,
        converged: result.converged,
        dbot_profile: profile,
        identifiable: unidentified.is_empty(),
        identifiability: unidentified.join("; "),
        notes: std::mem::take(notes),
        fitted: prob.model(full),
        curves,
    })
}
