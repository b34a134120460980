//! The tower loop as a selection problem for the shared driver.

use crate::residual::diagnose::chi2_sf;
use crate::residual::effects::Effect;
use crate::residual::gates::Significance;
use crate::residual::select::driver::{Refit, SelectionProblem};
use crate::residual::tower::data::{TowerOptions, TowerRow};
use crate::residual::tower::fit::{coefficients, fit_spec, wald_t, weighted_residuals};
use crate::residual::tower::heldout::{heldout, HeldOutFeatures};
use crate::residual::tower::report::TowerParams;
use crate::residual::tower::spec::TowerFit;
use crate::Result;

/// The tower loop as a [`SelectionProblem`]: refits of the current spec plus one effect on the
/// weighted feature residuals (noise scales `sigma` fixed), `Delta chi2` significance, the Wald |t|
/// of [`wald_t`], and the held-out displacement error of [`heldout`] against the smaller of the
/// current model's and the baseline's on the same features.
pub(super) struct TowerProblem<'a> {
    pub(super) rows: &'a [TowerRow],
    pub(super) o: &'a TowerOptions,
    pub(super) sigma: [f64; 4],
    pub(super) w1: f64,
    pub(super) baseline: TowerFit,
    /// Held-out errors of the baseline per scoring (all features, second turn only), computed once.
    pub(super) base_ho: [Option<HeldOutFeatures>; 2],
    /// Held-out displacement RMS of the current model per scoring, computed once per round.
    pub(super) cur_ho: [Option<f64>; 2],
}

impl SelectionProblem for TowerProblem<'_> {
    type Fit = TowerFit;
    /// The refit's parameters of the effect (shared physical parameters, or per-row coefficients).
    type Detail = TowerParams;

    fn candidates(&self, current: &TowerFit) -> Vec<Effect> {
        self.o
            .library
            .iter()
            .copied()
            .filter(|e| e.applies_to(self.o.baseline) && !current.spec.effects.contains(e))
            .collect()
    }

    fn begin_round(&mut self, _round: usize, _current: &mut TowerFit) -> Result<Option<String>> {
        self.cur_ho = [None, None];
        Ok(None)
    }

    fn refit(&self, current: &TowerFit, e: Effect, k: usize) -> Refit<TowerFit, TowerParams> {
        let (rows, sigma) = (self.rows, self.sigma);
        let n = rows.len();
        let spec = current.spec.with(e);
        let f = fit_spec(rows, &spec, sigma, current, self.w1);
        // the parameters the candidate adds (a measurement effect: one per row; bottoming: its two
        // and the first-phase stiffness)
        let q = spec.n_params(n) - current.spec.n_params(n);
        let d = current.chi2 - f.chi2;
        let sig = Significance {
            lr: d,
            df: q,
            p_value: if d > 0.0 { chi2_sf(d, q as f64) } else { 1.0 },
            p_threshold: self.o.gates.alpha / k as f64,
            delta_bic: -d + q as f64 * ((4 * n) as f64).ln(),
        };
        let wald = (!e.is_measurement() && e != Effect::Separation).then(|| wald_t(rows, &f, e, sigma));
        // with the first-phase stiffness newly freed (bottoming), its factor leads the parameters
        let mut params: Vec<f64> = if spec.frees_first_stiffness(&current.spec) {
            f.p[f.spec.layout(n).declared()].to_vec()
        } else {
            vec![]
        };
        params.extend(coefficients(&f, e, n));
        Refit { effect: e, fit: f, significance: sig, wald_t: wald, detail: TowerParams { params } }
    }

    fn heldout(&mut self, current: &TowerFit, c: &Refit<TowerFit, TowerParams>) -> (f64, f64) {
        let (rows, sigma, w1) = (self.rows, self.sigma, self.w1);
        let second_only = c.effect.is_measurement() || !current.spec.measurement().is_empty();
        // the held-out features depend on the model (second turn only with per-row coefficients), so
        // "before" is the smaller of the current model's and the baseline's on the same features: an
        // effect never leaves the held-out error above where the loop started
        let so = second_only as usize;
        let baseline = &self.baseline;
        let b0 = self.base_ho[so]
            .get_or_insert_with(|| heldout(rows, baseline, sigma, second_only, w1))
            .disp_rms_m;
        let before = *self.cur_ho[so]
            .get_or_insert_with(|| heldout(rows, current, sigma, second_only, w1).disp_rms_m.min(b0));
        let after = heldout(rows, &c.fit, sigma, second_only, w1).disp_rms_m;
        (before, after)
    }

    fn residual(&self, fit: &TowerFit) -> Vec<f64> {
        weighted_residuals(self.rows, fit, self.sigma)
    }

    fn ambiguity_note(&self, round: usize, best: Effect, rival: Effect, _dbic: f64, _cosine: f64) -> String {
        format!(
            "round {round}: {} and {} explain the miss equally (Delta BIC within {}); the final numbers include {} provisionally",
            best.name(),
            rival.name(),
            self.o.gates.ambiguity_dbic,
            best.name()
        )
    }
}
