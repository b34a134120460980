//! The campaign: prepared tests (reduced record, GLS grid, whitener, measurement regressors), the
//! augmented-model least-squares problem with per-test measurement coefficients eliminated by variable
//! projection, its GLS refit, and the held-out evaluation.

use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

use crate::fit::lm::{jacobian, minimize, LmOptions, Problem};
use crate::lumped::model::ModelKind;
use crate::lumped::model::Phases;
use crate::lumped::model::{DampingMode, LumpedModel, Spring};
use crate::residual::augmented::{AugmentedModel, PhysParams};
use crate::residual::effects::Effect;
use crate::residual::noise::{NoiseParams, SeatResponse, Trajectory, Whitener};
use crate::residual::select::layout::{BlockOwner, ParamLayout};
use crate::{Error, Result};

/// Seat-noise kernel of the noise model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum SeatKernel {
    /// Baseline oscillator, first (pre-bottoming) phase only (the original model).
    FirstPhase,
    /// Declared model linearised along its trajectory (bilinear phases, damping step at `Dbot`).
    Trajectory,
}

/// One test prepared for the loop (samples from t = 0 on).
#[derive(Debug, Clone)]
pub struct Prepared {
    /// Test name.
    pub name: String,
    /// Times \[s\], full rate, from t = 0.
    pub t: Vec<f64>,
    /// Seat acceleration [m/s^2], full rate.
    pub a: Vec<f64>,
    /// Measured cg_disp \[m\], full rate.
    pub d: Vec<f64>,
    /// Grid sample indices (into `t`), increasing, excluding 0.
    pub grid: Vec<usize>,
    /// Noise parameters.
    pub noise: NoiseParams,
    /// GLS whitener on the grid (set by [`Prepared::set_whitener`]).
    pub w: Option<Whitener>,
    /// Measurement regressors at full rate: `t^2/2`, `t^3/6`, occupant velocity `V_s + d'` and
    /// occupant displacement `X_s + d` (the delay and the gain act on the occupant channel; `d'` and `d`
    /// are the measured ones).
    pub phi: [Vec<f64>; 4],
    /// Grid rows in the early (training) part of the record.
    pub m_early: usize,
}

/// Cumulative trapezoid integral of `y(t)` from 0.
pub(crate) fn cumtrapz(t: &[f64], y: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(y.len());
    let mut acc = 0.0;
    out.push(0.0);
    for i in 1..y.len() {
        acc += 0.5 * (y[i - 1] + y[i]) * (t[i] - t[i - 1]);
        out.push(acc);
    }
    out
}

/// Regressor index of a measurement effect in [`Prepared::phi`].
/// The measurement effects' regressors at the samples `t` [s] for seat acceleration `a` [m/s^2] and
/// relative displacement `d` [m]: `t^2/2`, `t^3/6`, occupant velocity `int A + d'` (central
/// differences) and occupant displacement `int int A + d` (trapezoid integrals from `t[0]`), in the
/// order of [`phi_index`].
pub(crate) fn measurement_regressors(t: &[f64], a: &[f64], d: &[f64]) -> [Vec<f64>; 4] {
    let n = t.len();
    let vs = cumtrapz(t, a);
    let xs = cumtrapz(t, &vs);
    let dv: Vec<f64> = (0..n)
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(n - 1));
            (d[hi] - d[lo]) / (t[hi] - t[lo])
        })
        .collect();
    let vs: Vec<f64> = vs.iter().zip(&dv).map(|(a, b)| a + b).collect();
    let xs: Vec<f64> = xs.iter().zip(d).map(|(a, b)| a + b).collect();
    [t.iter().map(|x| x * x / 2.0).collect(), t.iter().map(|x| x * x * x / 6.0).collect(), vs, xs]
}

/// Index of a measurement effect's regressor in [`measurement_regressors`].
pub(crate) fn phi_index(e: Effect) -> usize {
    match e {
        Effect::AccelBias => 0,
        Effect::BiasDrift => 1,
        Effect::TimeOffset => 2,
        Effect::GainError => 3,
        _ => unreachable!("not a measurement effect"),
    }
}

impl Prepared {
    /// Prepare from a reduced record at t >= 0. `grid_points` sets the GLS grid size, `split` the
    /// early fraction of the record used by the held-out gate.
    pub fn new(
        name: &str,
        t: Vec<f64>,
        a: Vec<f64>,
        d: Vec<f64>,
        noise: NoiseParams,
        grid_points: usize,
        split: f64,
    ) -> Result<Prepared> {
        let n = t.len();
        if n < 20 {
            return Err(Error::input(name, format!("need at least 20 samples at t >= 0, got {n}")));
        }
        let step = ((n - 1) as f64 / grid_points.max(10) as f64).ceil().max(1.0) as usize;
        let grid: Vec<usize> = (1..n).filter(|i| i % step == 0).collect();
        let t_end = t[n - 1];
        let m_early = grid.iter().filter(|&&i| t[i] <= split * t_end).count();
        let phi = measurement_regressors(&t, &a, &d);
        Ok(Prepared { name: name.into(), t, a, d, grid, noise, w: None, phi, m_early })
    }

    /// Build the whitener. `kernel` picks the seat-noise response: the first phase of `model`
    /// (time-invariant), or `model` linearised along its response to this test's seat channel.
    /// `discrete`: kernels with the exact weights of the per-sample double trapezoid integration (else
    /// midpoint quadrature of the continuous kernels at half the grid spacing).
    pub fn set_whitener(&mut self, model: &AugmentedModel, kernel: SeatKernel, discrete: bool) -> Result<()> {
        let tg: Vec<f64> = self.grid.iter().map(|&i| self.t[i]).collect();
        let trajectory = match kernel {
            SeatKernel::FirstPhase => None,
            SeatKernel::Trajectory => {
                let x = model.simulate(&self.t, &self.a).cg_disp_m.iter().map(|d| -d).collect();
                Some(Trajectory { model: model.effective_base(), t: self.t.clone(), x })
            }
        };
        let seat = SeatResponse { first_phase: Phases::of(&model.base).p1, trajectory };
        self.w = Some(Whitener::build(&self.noise, &tg, &seat, discrete)?);
        Ok(())
    }

    fn wh(&self) -> &Whitener {
        self.w.as_ref().expect("whitener set before fitting")
    }

    /// Whitened regressors of `effects` on the first `rows` grid points (columns).
    fn whitened_regressors(&self, effects: &[Effect], rows: usize) -> DMatrix<f64> {
        let mut b = DMatrix::zeros(rows, effects.len());
        let mut col = vec![0.0; rows];
        let mut out = vec![0.0; rows];
        for (j, e) in effects.iter().enumerate() {
            let phi = &self.phi[phi_index(*e)];
            for (r, &g) in self.grid[..rows].iter().enumerate() {
                col[r] = phi[g];
            }
            self.wh().whiten(&col, rows, &mut out);
            b.set_column(j, &DVector::from_column_slice(&out));
        }
        b
    }
}

/// A model structure: declared model + effects (physical ones in the LM, measurement ones projected).
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// Declared model.
    pub kind: ModelKind,
    /// Bilinear damping interpretation.
    pub damping: DampingMode,
    /// Occupant mass \[kg\].
    pub mass_kg: f64,
    /// Effects in the model, in library order.
    pub effects: Vec<Effect>,
}

impl Spec {
    /// Number of declared-model parameters.
    pub fn n_base(&self) -> usize {
        match self.kind {
            ModelKind::Linear => 2,
            ModelKind::Bilinear => 4,
        }
    }

    /// Physical effects in the model.
    pub fn physical(&self) -> Vec<Effect> {
        self.effects.iter().copied().filter(|e| !e.is_measurement()).collect()
    }

    /// Measurement effects in the model.
    pub fn measurement(&self) -> Vec<Effect> {
        self.effects.iter().copied().filter(|e| e.is_measurement()).collect()
    }

    /// This spec plus `e`.
    pub fn with(&self, e: Effect) -> Spec {
        let mut s = self.clone();
        if !s.effects.contains(&e) {
            s.effects.push(e);
            s.effects.sort();
        }
        s
    }

    /// Where each block of the LM vector lives: declared model, then the physical effects in library
    /// order (measurement effects are projected, not in the vector).
    pub fn layout(&self) -> ParamLayout {
        ParamLayout::new(self.n_base(), &self.effects, None)
    }

    /// Offset of effect `e`'s parameters in the LM vector.
    pub fn offset(&self, e: Effect) -> Option<usize> {
        self.layout().effect(e).map(|r| r.start)
    }

    /// LM parameter count.
    pub fn n_params(&self) -> usize {
        self.layout().len()
    }

    /// First-phase natural frequency [rad/s] at `p`.
    pub fn w1(&self, p: &[f64]) -> f64 {
        (p[0] / self.mass_kg).sqrt()
    }

    /// Bounds and scales of the LM parameters; `dmax` the largest measured compression, `w1` the
    /// baseline natural frequency.
    pub fn bounds(&self, dmax: f64, w1: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut lo, mut hi, mut sc) = match self.kind {
            ModelKind::Linear => (vec![1e3, 0.0], vec![1e7, 3.0], vec![1e5, 0.1]),
            ModelKind::Bilinear => {
                (vec![1e3, 1e3, 0.05 * dmax, 0.0], vec![1e7, 1e7, dmax, 3.0], vec![1e5, 1e5, 0.01, 0.1])
            }
        };
        for e in self.physical() {
            for (b, s) in e.bounds(w1, dmax).into_iter().zip(e.scales(w1)) {
                lo.push(b.0);
                hi.push(b.1);
                sc.push(s);
            }
        }
        (lo, hi, sc)
    }

    /// The augmented model at LM parameters `p`.
    pub fn model(&self, p: &[f64]) -> AugmentedModel {
        let (spring, z) = match self.kind {
            ModelKind::Linear => (Spring::linear(p[0]), p[1]),
            ModelKind::Bilinear => (Spring::bilinear(p[0], p[1], p[2]), p[3]),
        };
        let base = LumpedModel { mass_kg: self.mass_kg, spring, damping_ratio: z, damping: self.damping };
        let mut phys = PhysParams::default();
        for b in self.layout().blocks() {
            if let BlockOwner::Effect(e) = b.owner {
                phys.set(e, &p[b.range()]);
            }
        }
        AugmentedModel { base, phys }
    }
}

/// One test of a problem with the number of its grid rows used.
#[derive(Clone, Copy)]
pub struct Use<'a> {
    /// The test.
    pub test: &'a Prepared,
    /// Leading grid rows used.
    pub rows: usize,
}

/// The GLS least-squares problem of a spec over some tests.
pub struct GlsProblem<'a> {
    uses: Vec<Use<'a>>,
    spec: &'a Spec,
    /// Orthonormal basis of the whitened measurement regressors per test (None: no measurement effect).
    q: Vec<Option<DMatrix<f64>>>,
    n: usize,
}

impl<'a> GlsProblem<'a> {
    /// Build.
    pub fn new(uses: Vec<Use<'a>>, spec: &'a Spec) -> Self {
        let meas = spec.measurement();
        let q = uses
            .iter()
            .map(|u| {
                if meas.is_empty() {
                    None
                } else {
                    Some(u.test.whitened_regressors(&meas, u.rows).qr().q())
                }
            })
            .collect();
        let n = uses.iter().map(|u| u.rows).sum();
        GlsProblem { uses, spec, q, n }
    }

    /// Whitened residual of test `k` before projection, `out[..rows]`.
    fn whitened_raw(&self, model: &AugmentedModel, k: usize, out: &mut [f64]) {
        let u = self.uses[k];
        let t = u.test;
        let last = t.grid[u.rows - 1] + 1;
        let mut sim = vec![0.0; last];
        model.simulate_into(&t.t[..last], &t.a[..last], &mut sim, None);
        let r: Vec<f64> = t.grid[..u.rows].iter().map(|&g| sim[g] - t.d[g]).collect();
        t.wh().whiten(&r, u.rows, out);
    }

    /// Per-test whitened (projected) residuals at `p`.
    pub fn per_test(&self, p: &[f64]) -> Vec<Vec<f64>> {
        let mut all = vec![0.0; self.n];
        self.residuals(p, &mut all);
        let mut off = 0;
        self.uses
            .iter()
            .map(|u| {
                let v = all[off..off + u.rows].to_vec();
                off += u.rows;
                v
            })
            .collect()
    }

    /// GLS coefficients `(value, std error)` of the measurement effects of each test at `p`.
    pub fn coefficients(&self, p: &[f64]) -> Vec<Vec<(f64, f64)>> {
        let meas = self.spec.measurement();
        let model = self.spec.model(p);
        self.uses
            .iter()
            .enumerate()
            .map(|(k, u)| {
                if meas.is_empty() {
                    return vec![];
                }
                let mut e = vec![0.0; u.rows];
                self.whitened_raw(&model, k, &mut e);
                let b = u.test.whitened_regressors(&meas, u.rows);
                solve_coefs(&b, &e)
            })
            .collect()
    }
}

/// Least-squares `c` minimising `|e + B c|`, with standard errors `sqrt(diag((B^T B)^-1) s^2)`.
fn solve_coefs(b: &DMatrix<f64>, e: &[f64]) -> Vec<(f64, f64)> {
    let bt = b.transpose();
    let btb = &bt * b;
    let rhs = -(&bt * DVector::from_column_slice(e));
    let Some(inv) = btb.clone().try_inverse() else { return vec![(0.0, f64::INFINITY); b.ncols()] };
    let c = &inv * rhs;
    let res = DVector::from_column_slice(e) + b * &c;
    let dof = (e.len().saturating_sub(b.ncols())).max(1) as f64;
    let s2 = res.norm_squared() / dof;
    (0..b.ncols()).map(|j| (c[j], (inv[(j, j)] * s2).max(0.0).sqrt())).collect()
}

impl Problem for GlsProblem<'_> {
    fn n_params(&self) -> usize {
        self.spec.n_params()
    }
    fn n_residuals(&self) -> usize {
        self.n
    }
    fn residuals(&self, p: &[f64], out: &mut [f64]) {
        let model = self.spec.model(p);
        let mut off = 0;
        for k in 0..self.uses.len() {
            let rows = self.uses[k].rows;
            let o = &mut out[off..off + rows];
            self.whitened_raw(&model, k, o);
            if let Some(q) = &self.q[k] {
                let e = DVector::from_column_slice(o);
                let proj = q * (q.transpose() * &e);
                for (x, pj) in o.iter_mut().zip(proj.iter()) {
                    *x -= pj;
                }
            }
            if o.iter().any(|v| !v.is_finite()) {
                o.iter_mut().for_each(|v| *v = 1e150);
            }
            off += rows;
        }
    }
}

/// A GLS fit of a spec.
#[derive(Debug, Clone)]
pub struct SpecFit {
    /// The spec.
    pub spec: Spec,
    /// LM parameters.
    pub p: Vec<f64>,
    /// Whitened RSS.
    pub rss_w: f64,
    /// Whitened residual count.
    pub n: usize,
}

/// Fit `spec` on `uses` from the best of `starts`, bounded LM. With several starts each gets a short
/// LM run (8 iterations: parameters that exist only under the alternative make the surface
/// multi-modal) and the best is refined; `restarts` extra LM runs follow while the whitened RSS still
/// improves by more than 1e-6 relative.
pub fn fit_spec_with(
    uses: &[Use],
    spec: &Spec,
    starts: &[Vec<f64>],
    dmax: f64,
    w1: f64,
    iters: usize,
    restarts: usize,
) -> SpecFit {
    let prob = GlsProblem::new(uses.to_vec(), spec);
    let (lo, hi, sc) = spec.bounds(dmax, w1);
    let opts = |n: usize| LmOptions { max_iters: n, ..LmOptions::default() };
    let mut best: Option<crate::fit::lm::LmResult> = None;
    for s in starts {
        let s: Vec<f64> = s.iter().enumerate().map(|(j, v)| v.clamp(lo[j], hi[j])).collect();
        let r = if starts.len() > 1 {
            minimize(&prob, &s, &lo, &hi, &sc, &opts(8))
        } else {
            minimize(&prob, &s, &lo, &hi, &sc, &opts(iters))
        };
        if best.as_ref().is_none_or(|b| r.sse < b.sse) {
            best = Some(r);
        }
    }
    let mut res = best.expect("at least one start");
    if starts.len() > 1 {
        res = minimize(&prob, &res.p, &lo, &hi, &sc, &opts(iters));
    }
    // a nested candidate must not win merely because its fit ran longer than the model it is
    // compared with: restart (fresh damping and Jacobian) while the RSS still improves
    for _ in 0..restarts {
        let again = minimize(&prob, &res.p, &lo, &hi, &sc, &opts(iters));
        let gain = (res.sse - again.sse) / res.sse.max(1e-300);
        if again.sse < res.sse {
            res = again;
        }
        if gain < 1e-6 {
            break;
        }
    }
    SpecFit { spec: spec.clone(), p: res.p, rss_w: res.sse, n: prob.n_residuals() }
}

/// [`fit_spec_with`] with up to 3 restarts.
pub fn fit_spec(uses: &[Use], spec: &Spec, starts: &[Vec<f64>], dmax: f64, w1: f64, iters: usize) -> SpecFit {
    fit_spec_with(uses, spec, starts, dmax, w1, iters, 3)
}

/// Whitened Gauss-Newton standard errors of the LM parameters at `fit` (central differences).
pub fn std_errors(uses: &[Use], fit: &SpecFit) -> Vec<f64> {
    let prob = GlsProblem::new(uses.to_vec(), &fit.spec);
    let mut r = vec![0.0; prob.n_residuals()];
    prob.residuals(&fit.p, &mut r);
    let h: Vec<f64> = fit.p.iter().map(|v| 1e-5 * v.abs().max(1e-4)).collect();
    let j = jacobian(&prob, &fit.p, &r, &h, true);
    let s2 = fit.rss_w / (fit.n.saturating_sub(fit.p.len())).max(1) as f64;
    match (j.transpose() * &j).try_inverse() {
        Some(inv) => (0..fit.p.len()).map(|k| (inv[(k, k)] * s2).max(0.0).sqrt()).collect(),
        None => vec![f64::INFINITY; fit.p.len()],
    }
}

/// Plain (unweighted) residual `model - data` of a test at full rate, measurement coefficients applied.
pub fn plain_residual(test: &Prepared, spec: &Spec, p: &[f64], coefs: &[(f64, f64)]) -> Vec<f64> {
    let sim = spec.model(p).simulate(&test.t, &test.a).cg_disp_m;
    let mut r: Vec<f64> = sim.iter().zip(&test.d).map(|(s, d)| s - d).collect();
    for (e, (c, _)) in spec.measurement().iter().zip(coefs) {
        for (x, ph) in r.iter_mut().zip(&test.phi[phi_index(*e)]) {
            *x += c * ph;
        }
    }
    r
}

/// Held-out plain errors of a spec.
#[derive(Debug, Clone, serde::Serialize)]
pub struct HeldOut {
    /// Pooled RMS \[m\].
    pub rms_m: f64,
    /// Largest |error| \[m\].
    pub peak_m: f64,
    /// The model that predicted each held-out test (fitted without it, or on the early part).
    #[serde(skip)]
    pub models: Vec<AugmentedModel>,
    /// The spec that was held out.
    #[serde(skip)]
    pub spec: Option<Spec>,
    /// Per held-out test: the LM parameters that predicted it and its measurement coefficients
    /// `(value, standard error)` fitted on its early rows (empty without measurement effects).
    #[serde(skip)]
    pub fits: Vec<(Vec<f64>, Vec<(f64, f64)>)>,
}

impl HeldOut {
    /// Pooled RMS \[m\] of the held-out predictions against other records of the same tests (same
    /// times, e.g. the noise-free measured record of a synthetic campaign): `model(p_i)` driven by
    /// `records[i].a` plus the held-out measurement coefficients times `records[i]`'s regressors,
    /// minus `records[i].d`. The late part only for a single test, as in [`heldout`].
    pub fn rms_against(&self, records: &[Prepared]) -> f64 {
        let Some(spec) = &self.spec else { return f64::NAN };
        let (mut ss, mut n) = (0.0, 0usize);
        for (rec, (p, coefs)) in records.iter().zip(&self.fits) {
            let r = plain_residual(rec, spec, p, coefs);
            let t_split = if records.len() == 1 {
                rec.grid.get(rec.m_early.max(1) - 1).map_or(0.0, |&g| rec.t[g])
            } else {
                f64::NEG_INFINITY
            };
            for (x, &t) in r.iter().zip(&rec.t) {
                if t > t_split {
                    ss += x * x;
                    n += 1;
                }
            }
        }
        (ss / n.max(1) as f64).sqrt()
    }
}

/// Held-out error of `spec` (fitted at `fit_p` on every test): leave one test out (campaigns), with the
/// held-out test's measurement coefficients fitted on its early rows; the late part of the record for a
/// single test.
pub fn heldout(tests: &[Prepared], spec: &Spec, fit_p: &[f64], dmax: f64, w1: f64) -> HeldOut {
    let meas = spec.measurement();
    type Part = (f64, usize, f64, AugmentedModel, Vec<f64>, Vec<(f64, f64)>);
    let eval = |test: &Prepared, p: &[f64], only_late: bool| -> Part {
        let coefs = if meas.is_empty() {
            vec![]
        } else {
            let u = [Use { test, rows: test.m_early }];
            GlsProblem::new(u.to_vec(), spec).coefficients(p).remove(0)
        };
        let r = plain_residual(test, spec, p, &coefs);
        let t_split = test.grid.get(test.m_early.max(1) - 1).map_or(0.0, |&g| test.t[g]);
        let (mut ss, mut n, mut pk) = (0.0, 0usize, 0.0f64);
        for (i, x) in r.iter().enumerate() {
            if only_late && test.t[i] <= t_split {
                continue;
            }
            ss += x * x;
            n += 1;
            pk = pk.max(x.abs());
        }
        (ss, n, pk, spec.model(p), p.to_vec(), coefs)
    };
    let parts: Vec<Part> = if tests.len() == 1 {
        let u = [Use { test: &tests[0], rows: tests[0].m_early }];
        let f = fit_spec_with(&u, spec, &[fit_p.to_vec()], dmax, w1, 40, 0);
        vec![eval(&tests[0], &f.p, true)]
    } else {
        (0..tests.len())
            .into_par_iter()
            .map(|i| {
                let uses: Vec<Use> = tests
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(_, t)| Use { test: t, rows: t.grid.len() })
                    .collect();
                let f = fit_spec_with(&uses, spec, &[fit_p.to_vec()], dmax, w1, 20, 0);
                eval(&tests[i], &f.p, false)
            })
            .collect()
    };
    let ss: f64 = parts.iter().map(|x| x.0).sum();
    let n: usize = parts.iter().map(|x| x.1).sum();
    HeldOut {
        rms_m: (ss / n.max(1) as f64).sqrt(),
        peak_m: parts.iter().fold(0.0, |a, x| a.max(x.2)),
        models: parts.iter().map(|x| x.3).collect(),
        spec: Some(spec.clone()),
        fits: parts.into_iter().map(|x| (x.4, x.5)).collect(),
    }
}
