//! The curve loop as a [`SelectionProblem`]: GLS refits of the current spec plus one effect on every
//! prepared test, the whitened likelihood-ratio significance, the Wald |t| from the whitened
//! Gauss-Newton covariance, the held-out error of [`heldout`], the whitened residual, and the
//! seat-noise kernel that follows the current model between rounds.

use crate::residual::augmented::AugmentedModel;
use crate::residual::curve::campaign::{
    fit_spec, fit_spec_with, heldout, std_errors, GlsProblem, HeldOut, Prepared, SeatKernel, Spec, SpecFit,
};
use crate::residual::curve::options::LoopOptions;
use crate::residual::curve::summary::full_uses;
use crate::residual::effects::Effect;
use crate::residual::gates::significance;
use crate::residual::select::driver::{Refit, SelectionProblem};
use crate::Result;

/// The state of the curve loop between rounds.
pub(super) struct CurveProblem<'o> {
    /// The prepared tests (their whiteners follow the current model).
    pub tests: Vec<Prepared>,
    /// Options.
    pub o: &'o LoopOptions,
    /// Largest measured compression \[m\].
    pub dmax: f64,
    /// Baseline first-phase natural frequency [rad/s].
    pub w1: f64,
    /// Declared-model parameters the noise model was built with.
    pub wp: Vec<f64>,
    /// Held-out error of the current model.
    pub current_ho: HeldOut,
    /// Held-out errors of this round's evaluated candidates.
    round_ho: Vec<(Effect, HeldOut)>,
    /// The model the whiteners were last built from (a rebuild that does not hold is undone with it).
    whitener: AugmentedModel,
}

impl<'o> CurveProblem<'o> {
    pub fn new(
        tests: Vec<Prepared>,
        o: &'o LoopOptions,
        dmax: f64,
        w1: f64,
        wp: Vec<f64>,
        ho: HeldOut,
        whitener: AugmentedModel,
    ) -> Self {
        CurveProblem { tests, o, dmax, w1, wp, current_ho: ho, round_ho: Vec::new(), whitener }
    }
}

impl SelectionProblem for CurveProblem<'_> {
    type Fit = SpecFit;
    type Detail = ();

    fn candidates(&self, current: &SpecFit) -> Vec<Effect> {
        self.o
            .library
            .iter()
            .copied()
            .filter(|e| e.applies_to(self.o.kind) && !current.spec.effects.contains(e))
            .collect()
    }

    /// The seat-noise kernel follows the current model (its first phase, or its trajectory): rebuild
    /// the whiteners when a declared-model parameter moved by more than 2 %, and refit the current
    /// model under them (candidates of a round are always compared under one noise model). A rebuild
    /// whose refit predicts the held-out tests worse than the model as accepted is undone: the
    /// accepted model and its noise model stand, so the reported model's held-out error never exceeds
    /// the accepted one's.
    fn begin_round(&mut self, round: usize, current: &mut SpecFit) -> Result<Option<String>> {
        self.round_ho.clear();
        if round == 1 || !kernel_moved(self.o.seat_kernel, &current.spec, &current.p, &self.wp) {
            return Ok(None);
        }
        let o = self.o;
        let nb = current.spec.layout().declared().end;
        let model = current.spec.model(&current.p);
        for t in self.tests.iter_mut() {
            t.set_whitener(&model, o.seat_kernel, o.discrete_kernels)?;
        }
        let refit = fit_spec(
            &full_uses(&self.tests),
            &current.spec,
            std::slice::from_ref(&current.p),
            self.dmax,
            self.w1,
            100,
        );
        let refit_ho = heldout(&self.tests, &refit.spec, &refit.p, self.dmax, self.w1);
        if refit_ho.rms_m > self.current_ho.rms_m {
            for t in self.tests.iter_mut() {
                t.set_whitener(&self.whitener, o.seat_kernel, o.discrete_kernels)?;
            }
            return Ok(Some(format!(
                "round {round}: noise model rebuilt for w1 = {:.1} rad/s and the model refitted under it, held-out RMS {:.3} -> {:.3} mm: rebuild undone",
                current.spec.w1(&current.p),
                self.current_ho.rms_m * 1e3,
                refit_ho.rms_m * 1e3
            )));
        }
        self.wp = current.p[..nb].to_vec();
        self.whitener = model;
        *current = refit;
        self.current_ho = refit_ho;
        Ok(Some(format!(
            "round {round}: noise model rebuilt for w1 = {:.1} rad/s, zeta = {:.3}",
            current.spec.w1(&self.wp),
            self.wp[nb - 1]
        )))
    }

    fn refit(&self, current: &SpecFit, e: Effect, k: usize) -> Refit<SpecFit, ()> {
        let (o, dmax, w1) = (self.o, self.dmax, self.w1);
        let uses = full_uses(&self.tests);
        let spec = current.spec.with(e);
        let (from, to) = (current.spec.layout(), spec.layout());
        // the current values kept, the new effect's multi-starts inserted
        let starts: Vec<Vec<f64>> =
            e.starts(w1, dmax).into_iter().map(|s| to.carry(&from, &current.p, |_| s.clone())).collect();
        let f = fit_spec_with(&uses, &spec, &starts, dmax, w1, 40, 1);
        let df = if e.is_measurement() { self.tests.len() } else { e.param_names().len() };
        let s = significance(current.rss_w, f.rss_w, current.n, df, k, &o.gates);
        let wald = if e.is_measurement() || e == Effect::Separation || !(s.p_value < s.p_threshold) {
            None
        } else {
            let se = std_errors(&uses, &f);
            let off = to.effect(e).expect("physical effect in the layout").start;
            Some(f.p[off] / se[off])
        };
        Refit { effect: e, fit: f, significance: s, wald_t: wald, detail: () }
    }

    fn heldout(&mut self, _current: &SpecFit, c: &Refit<SpecFit, ()>) -> (f64, f64) {
        let h = heldout(&self.tests, &c.fit.spec, &c.fit.p, self.dmax, self.w1);
        let r = (self.current_ho.rms_m, h.rms_m);
        self.round_ho.push((c.effect, h));
        r
    }

    fn residual(&self, fit: &SpecFit) -> Vec<f64> {
        GlsProblem::new(full_uses(&self.tests), &fit.spec).per_test(&fit.p).concat()
    }

    fn adopt(&mut self, effect: Effect) {
        let i = self.round_ho.iter().position(|(e, _)| *e == effect);
        self.current_ho = self.round_ho.swap_remove(i.expect("a passing candidate was held-out evaluated")).1;
    }

    fn ambiguity_note(&self, _round: usize, best: Effect, rival: Effect, dbic: f64, cosine: f64) -> String {
        format!(
            "{} and {} explain the residual equally (Delta BIC {:.1}, cosine {:.3}); the final errors include {} provisionally",
            best.name(),
            rival.name(),
            dbic,
            cosine,
            best.name()
        )
    }
}

/// True when the noise model built at declared-model parameters `wp` is stale at `p`: the first
/// phase's `w1` or `zeta` moved by more than 2 % (first-phase kernel), or any declared-model parameter
/// did (trajectory kernel; zeta relative to max(zeta, 0.05)).
pub(super) fn kernel_moved(kernel: SeatKernel, spec: &Spec, p: &[f64], wp: &[f64]) -> bool {
    let nb = spec.n_base();
    let rel = |a: f64, b: f64, floor: f64| (a - b).abs() > 0.02 * b.abs().max(floor);
    match kernel {
        SeatKernel::FirstPhase => rel(spec.w1(p), spec.w1(wp), 0.0) || rel(p[nb - 1], wp[nb - 1], 0.05),
        SeatKernel::Trajectory => (0..nb).any(|j| rel(p[j], wp[j], if j == nb - 1 { 0.05 } else { 0.0 })),
    }
}
