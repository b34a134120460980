//! Fits of a tower spec on the weighted feature residuals (bounded LM), their predictions and the
//! Wald |t| of a physical amplitude.

use nalgebra::DMatrix;

use crate::fit::lm::{jacobian, minimize, LmOptions, Problem};
use crate::residual::effects::Effect;
use crate::residual::select::layout::BlockOwner;
use crate::residual::tower::data::TowerRow;
use crate::residual::tower::features::{curve, features};
use crate::residual::tower::spec::{TowerFit, TowerSpec};

/// Weighted feature residuals of a spec over the rows `use_rows`, each with a mask of its features.
struct FeatureProblem<'a> {
    rows: &'a [TowerRow],
    spec: &'a TowerSpec,
    sigma: [f64; 4],
    uses: Vec<(usize, [bool; 4])>,
    /// Parameter vector the free parameters are inserted into (`free[j]` = its index).
    full: Vec<f64>,
    free: Vec<usize>,
}

impl<'a> FeatureProblem<'a> {
    /// Every row and feature of `fit`, with the parameters `free` free.
    fn all_rows(rows: &'a [TowerRow], fit: &'a TowerFit, sigma: [f64; 4], free: Vec<usize>) -> Self {
        FeatureProblem { rows, spec: &fit.spec, sigma, uses: all_uses(rows.len()), full: fit.p.clone(), free }
    }

    fn expand(&self, q: &[f64]) -> Vec<f64> {
        let mut p = self.full.clone();
        for (&j, &v) in self.free.iter().zip(q) {
            p[j] = v;
        }
        p
    }
}

impl Problem for FeatureProblem<'_> {
    fn n_params(&self) -> usize {
        self.free.len()
    }
    fn n_residuals(&self) -> usize {
        self.uses.iter().map(|(_, m)| m.iter().filter(|&&b| b).count()).sum()
    }
    fn residuals(&self, q: &[f64], out: &mut [f64]) {
        let p = self.expand(q);
        let n_rows = self.rows.len();
        let mut k = 0;
        for &(i, mask) in &self.uses {
            let row = &self.rows[i];
            let (m, c) = self.spec.model_of(row, i, n_rows, &p);
            let f = features(&row.t, &curve(row, &m, &c));
            for j in 0..4 {
                if mask[j] {
                    out[k] = (f[j] - row.obs[j]) / self.sigma[j];
                    k += 1;
                }
            }
        }
    }
}

/// Fit the free parameters `free` of `spec` on `uses`, from each of `starts` (full vectors; several
/// starts get 8 LM iterations each, the best is refined).
pub(super) fn fit_free(
    rows: &[TowerRow],
    spec: &TowerSpec,
    sigma: [f64; 4],
    uses: Vec<(usize, [bool; 4])>,
    starts: &[Vec<f64>],
    free: Vec<usize>,
    w1: f64,
) -> (Vec<f64>, f64) {
    let (lo, hi, sc) = spec.bounds(rows.len(), w1, dmax_of(rows));
    let sel = |v: &[f64]| free.iter().map(|&j| v[j]).collect::<Vec<f64>>();
    let (flo, fhi, fsc) = (sel(&lo), sel(&hi), sel(&sc));
    let opts = |n| LmOptions { max_iters: n, ftol: 1e-10, xtol: 1e-8 };
    let mut best: Option<(Vec<f64>, f64)> = None;
    for s in starts {
        let prob =
            FeatureProblem { rows, spec, sigma, uses: uses.clone(), full: s.clone(), free: free.clone() };
        let r = minimize(&prob, &sel(s), &flo, &fhi, &fsc, &opts(if starts.len() > 1 { 8 } else { 60 }));
        if best.as_ref().is_none_or(|b| r.sse < b.1) {
            best = Some((prob.expand(&r.p), r.sse));
        }
    }
    let (p, sse) = best.expect("at least one start");
    if starts.len() == 1 || free.is_empty() {
        return (p, sse);
    }
    let q0 = sel(&p);
    let prob = FeatureProblem { rows, spec, sigma, uses, full: p.clone(), free };
    let r = minimize(&prob, &q0, &flo, &fhi, &fsc, &opts(60));
    if r.sse < sse {
        (prob.expand(&r.p), r.sse)
    } else {
        (p, sse)
    }
}

/// The largest compression of Table 1's first turns \[m\] (the bottoming distance's upper bound).
pub(super) fn dmax_of(rows: &[TowerRow]) -> f64 {
    rows.iter().fold(0.0f64, |m, r| m.max(-r.obs[1]))
}

pub(super) fn all_uses(n: usize) -> Vec<(usize, [bool; 4])> {
    (0..n).map(|i| (i, [true; 4])).collect()
}

/// Starting vectors of `spec` from the current fit `cur` (its shared values kept, the new effect's
/// multi-starts inserted, coefficients from `cur` or 0). A first-phase stiffness factor new to the
/// model starts at 0.5, 0.7 and 1 (Table 2's bilinear `k1` is 0.67 to 1 of its linear `k`), times
/// each of the effect's starts; `bottoming`'s stiffness jump `dk` is then restated about that `k1`,
/// so that each start keeps the effect's own second stiffness `k2`.
pub(super) fn starts_for(
    spec: &TowerSpec,
    cur: &TowerFit,
    n_rows: usize,
    w1: f64,
    dmax: f64,
) -> Vec<Vec<f64>> {
    let new: Vec<Effect> = spec.effects.iter().copied().filter(|e| !cur.spec.effects.contains(e)).collect();
    let new_starts: Vec<Vec<f64>> = match new.first() {
        Some(e) if !e.is_measurement() => e.starts(w1, dmax),
        _ => vec![vec![]],
    };
    let frees_k1 = spec.frees_first_stiffness(&cur.spec);
    let declared_starts: Vec<Vec<f64>> = if frees_k1 {
        [0.5, 0.7, 1.0].iter().map(|&f| vec![f]).collect()
    } else {
        vec![vec![1.0; spec.refit_declared.n_factors()]]
    };
    // bottoming with the first-phase stiffness free: from a mild kink to a stop (the features are
    // turn times and depths, whose chi2 is rugged in the jump)
    let new_starts: Vec<Vec<f64>> = if frees_k1 {
        new_starts
            .iter()
            .flat_map(|ns| [ns[0], 4.0 * ns[0] + 3.0, 15.0 * ns[0] + 14.0].map(|dk| vec![dk, ns[1]]))
            .collect()
    } else {
        new_starts
    };
    let (layout, cur_layout) = (spec.layout(n_rows), cur.spec.layout(n_rows));
    declared_starts
        .iter()
        .flat_map(|ds| new_starts.iter().map(move |ns| (ds, ns)))
        .map(|(ds, ns)| {
            // every block: the current fit's values when it has the block, else the declared
            // factors' start, the new effect's start (physical) or zero coefficients (measurement)
            layout.carry(&cur_layout, &cur.p, |b| match b.owner {
                BlockOwner::Declared => ds.clone(),
                BlockOwner::Effect(_) if b.per_row => vec![0.0; b.len],
                BlockOwner::Effect(Effect::Bottoming) if frees_k1 => {
                    // k2 / k = (1 + dk) f_k1 held at the effect's start
                    vec![(1.0 + ns[0]) / ds[0] - 1.0, ns[1]]
                }
                BlockOwner::Effect(_) => ns.clone(),
            })
        })
        .collect()
}

pub(super) fn fit_spec(
    rows: &[TowerRow],
    spec: &TowerSpec,
    sigma: [f64; 4],
    cur: &TowerFit,
    w1: f64,
) -> TowerFit {
    let n = rows.len();
    let starts = starts_for(spec, cur, n, w1, dmax_of(rows));
    let free: Vec<usize> = (0..spec.n_params(n)).collect();
    let (p, chi2) = fit_free(rows, spec, sigma, all_uses(n), &starts, free, w1);
    TowerFit { spec: spec.clone(), p, chi2 }
}

/// Weighted residuals (all rows and features) of a fit.
pub(super) fn weighted_residuals(rows: &[TowerRow], fit: &TowerFit, sigma: [f64; 4]) -> Vec<f64> {
    let prob = FeatureProblem::all_rows(rows, fit, sigma, vec![]);
    let mut r = vec![0.0; prob.n_residuals()];
    prob.residuals(&[], &mut r);
    r
}

/// Predicted features of every row.
pub fn predictions(rows: &[TowerRow], fit: &TowerFit) -> Vec<[f64; 4]> {
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            let (m, c) = fit.spec.model_of(r, i, rows.len(), &fit.p);
            features(&r.t, &curve(r, &m, &c))
        })
        .collect()
}

/// The refit's parameters of effect `e`: its shared physical parameters, or its per-row coefficients.
pub(super) fn coefficients(f: &TowerFit, e: Effect, n: usize) -> Vec<f64> {
    f.spec.layout(n).effect(e).map_or(vec![], |r| f.p[r].to_vec())
}

/// Wald |t| of the amplitude (first parameter) of physical effect `e` in `f`: Gauss-Newton covariance
/// of the weighted residuals (sigma known), central differences.
pub(super) fn wald_t(rows: &[TowerRow], f: &TowerFit, e: Effect, sigma: [f64; 4]) -> f64 {
    let layout = f.spec.layout(rows.len());
    let free: Vec<usize> = (0..layout.n_shared()).collect();
    let prob = FeatureProblem::all_rows(rows, f, sigma, free.clone());
    let q: Vec<f64> = free.iter().map(|&j| f.p[j]).collect();
    let mut r = vec![0.0; prob.n_residuals()];
    prob.residuals(&q, &mut r);
    let h: Vec<f64> = q.iter().map(|v| 1e-3 * v.abs().max(1e-3)).collect();
    let j: DMatrix<f64> = jacobian(&prob, &q, &r, &h, true);
    let Some(cov) = (j.transpose() * &j).try_inverse() else { return 0.0 };
    let Some(k) = layout.effect(e).map(|r| r.start) else { return 0.0 };
    let se = cov[(k, k)].max(0.0).sqrt();
    if se > 0.0 {
        f.p[k] / se
    } else {
        0.0
    }
}
