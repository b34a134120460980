//! A tower-loop model (declared model, optional shared factors, effects) and its parameter layout.

use serde::Serialize;

use crate::lumped::model::{Bottoming, Spring};
use crate::residual::augmented::{AugmentedModel, PhysParams};
use crate::residual::effects::Effect;
use crate::residual::select::layout::{BlockOwner, ParamLayout};
use crate::residual::tower::data::TowerRow;

/// Which declared (Table 2) parameters a tower model refits, as shared multiplicative factors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DeclaredRefit {
    /// None: Table 2's values (every candidate of the loop).
    Fixed,
    /// The first-phase stiffness only (`k`, or `k1` of a bilinear set): with `bottoming` on a linear
    /// set, the spring becomes the paper's bilinear spring with all three of its parameters (`k1`,
    /// `k2`, `Dbot`) free and the damping ratio kept, as Table 2's linear and bilinear rows share it.
    FirstStiffness,
    /// All four: `k1`, `k2`, `Dbot`, `zeta` (the reference refit, not a candidate).
    All,
}

impl DeclaredRefit {
    /// Number of factors in the parameter vector.
    pub fn n_factors(self) -> usize {
        match self {
            DeclaredRefit::Fixed => 0,
            DeclaredRefit::FirstStiffness => 1,
            DeclaredRefit::All => 4,
        }
    }
}

/// A model of the tower loop: declared model (optionally with shared factors on its parameters) plus
/// effects. Parameter vector: the declared factors of [`DeclaredRefit`] (`[k1]` or `[k1, k2, Dbot,
/// zeta]`), the physical effects' parameters in library order, then one coefficient per row for each
/// measurement effect.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TowerSpec {
    /// Effects in the model, library order.
    pub effects: Vec<Effect>,
    /// Which declared parameters are refit (shared multiplicative factors).
    pub refit_declared: DeclaredRefit,
}

impl TowerSpec {
    pub(super) fn measurement(&self) -> Vec<Effect> {
        self.effects.iter().copied().filter(|e| e.is_measurement()).collect()
    }
    /// The spec of the current model `self` plus effect `e` (a candidate of the loop): `bottoming`
    /// also frees the first-phase stiffness ([`DeclaredRefit::FirstStiffness`]).
    pub fn with(&self, e: Effect) -> TowerSpec {
        let mut effects = self.effects.clone();
        effects.push(e);
        effects.sort();
        let refit_declared = match (e, self.refit_declared) {
            (Effect::Bottoming, DeclaredRefit::Fixed) => DeclaredRefit::FirstStiffness,
            (_, r) => r,
        };
        TowerSpec { effects, refit_declared }
    }

    /// True when `self` refits the first-phase stiffness and `current` (the model it extends) does
    /// not: the candidate `bottoming` on a linear set ([`Self::with`]).
    pub fn frees_first_stiffness(&self, current: &TowerSpec) -> bool {
        self.refit_declared == DeclaredRefit::FirstStiffness && current.refit_declared == DeclaredRefit::Fixed
    }

    /// Where each block of the parameter vector lives for `n_rows` rows: the declared factors (of
    /// `refit_declared`), the physical effects' shared parameters, then each measurement effect's
    /// per-row coefficients.
    pub fn layout(&self, n_rows: usize) -> ParamLayout {
        ParamLayout::new(self.refit_declared.n_factors(), &self.effects, Some(n_rows))
    }

    /// Number of parameters for `n_rows` rows.
    pub fn n_params(&self, n_rows: usize) -> usize {
        self.layout(n_rows).len()
    }
    /// Bounds, scales and a start (shared part from `shared_start`, coefficients 0).
    pub(super) fn bounds(&self, n_rows: usize, w1: f64, dmax: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut lo, mut hi, mut sc) = (vec![], vec![], vec![]);
        for b in self.layout(n_rows).blocks() {
            match b.owner {
                BlockOwner::Declared => {
                    lo.extend(std::iter::repeat_n(0.2, b.len));
                    hi.extend(std::iter::repeat_n(5.0, b.len));
                    sc.extend(std::iter::repeat_n(0.1, b.len));
                }
                BlockOwner::Effect(e) if b.per_row => {
                    let (bound, s) = coef_bound(e);
                    lo.extend(std::iter::repeat_n(-bound, b.len));
                    hi.extend(std::iter::repeat_n(bound, b.len));
                    sc.extend(std::iter::repeat_n(s, b.len));
                }
                BlockOwner::Effect(e) => {
                    for ((l, h), s) in e.bounds(w1, dmax).into_iter().zip(e.scales(w1)) {
                        lo.push(l);
                        hi.push(h);
                        sc.push(s);
                    }
                }
            }
        }
        (lo, hi, sc)
    }
    /// The model of row `row` (index `i` of `n_rows`) at `p`, and its measurement coefficients.
    pub fn model_of(
        &self,
        row: &TowerRow,
        i: usize,
        n_rows: usize,
        p: &[f64],
    ) -> (AugmentedModel, Vec<(Effect, f64)>) {
        let layout = self.layout(n_rows);
        let mut base = row.model;
        let f = &p[layout.declared()];
        // factors not in the vector stay 1
        let factor = |j: usize| f.get(j).copied().unwrap_or(1.0);
        if !f.is_empty() {
            match base.spring {
                Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                    base.spring = Spring::bilinear(k1 * factor(0), k2 * factor(1), dbot * factor(2))
                }
                // a linear set has one stiffness: the k2 and Dbot factors do not enter
                Spring { k1: k, bottoming: None } => base.spring = Spring::linear(k * factor(0)),
            }
            base.damping_ratio *= factor(3);
        }
        let mut phys = PhysParams::default();
        let mut coefs = Vec::new();
        for b in layout.blocks() {
            match b.owner {
                BlockOwner::Effect(e) if b.per_row => coefs.push((e, p[b.start + i])),
                BlockOwner::Effect(e) => phys.set(e, &p[b.range()]),
                BlockOwner::Declared => {}
            }
        }
        (AugmentedModel { base, phys }, coefs)
    }
}

/// Bound and scale of a measurement coefficient (SI): bias 5 g, drift 100 g/s, delay 50 ms, gain 50 %.
pub(super) fn coef_bound(e: Effect) -> (f64, f64) {
    match e {
        Effect::AccelBias => (50.0, 1.0),
        Effect::BiasDrift => (1000.0, 10.0),
        Effect::TimeOffset => (0.05, 1e-3),
        _ => (0.5, 0.01),
    }
}

/// A fitted tower spec.
#[derive(Debug, Clone, Serialize)]
pub struct TowerFit {
    /// The spec.
    pub spec: TowerSpec,
    /// Parameters (layout of [`TowerSpec`]).
    pub p: Vec<f64>,
    /// Weighted chi2 over all rows and features.
    pub chi2: f64,
}

impl TowerFit {
    /// The declared model alone (Table 2 parameters, no effect, nothing to fit).
    pub(super) fn declared() -> Self {
        TowerFit {
            spec: TowerSpec { effects: vec![], refit_declared: DeclaredRefit::Fixed },
            p: vec![],
            chi2: f64::NAN,
        }
    }
}
