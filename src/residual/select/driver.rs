//! The one forward-selection driver of the residual loops. A loop states its problem through
//! [`SelectionProblem`] (how to refit the current model with one more effect, what that refit's
//! significance and Wald numbers are, its held-out error, the residual whose change says what a
//! candidate explains); the driver owns the rounds, the candidates, the gates, acceptance and
//! termination (the way argmin separates problem, solver, state and termination):
//!
//! 1. each round (at most `k_max`): the problem's hook ([`SelectionProblem::begin_round`]), then
//!    every library effect not yet in the model is refit (in parallel);
//! 2. candidates are taken best-first by Delta BIC through the gates
//!    ([`crate::residual::gates::first_failed`]); the held-out gate (the expensive one) runs on those
//!    that pass the others, all of them ([`HeldoutBudget::Every`]) or best-first up to a budget and,
//!    once one has passed, only for rivals inside the ambiguity window ([`HeldoutBudget::BestFirst`]);
//! 3. the best passing candidate is adopted; when another passing one lies within the ambiguity
//!    window and their changes of the residual have a cosine above
//!    [`crate::residual::gates::AMBIGUITY_COSINE`], both are reported ambiguous and the loop stops;
//! 4. the loop stops at `k_max`, when no effect is left, or when no candidate passes.

use rayon::prelude::*;

use crate::progress::Progress;
use crate::residual::effects::Effect;
use crate::residual::gates::{first_failed, Gate, GateConfig, Significance, AMBIGUITY_COSINE};
use crate::Result;

/// One candidate's refit of the current model plus one effect.
#[derive(Debug, Clone)]
pub struct Refit<F, D> {
    /// The added effect.
    pub effect: Effect,
    /// The refit model.
    pub fit: F,
    /// Its significance numbers against the current model.
    pub significance: Significance,
    /// Wald |t| of its amplitude (None: the gate does not apply).
    pub wald_t: Option<f64>,
    /// What the loop reports of the refit beside the gates (e.g. its parameters).
    pub detail: D,
}

/// A loop's model-selection problem.
pub trait SelectionProblem: Sync {
    /// A fitted model.
    type Fit: Clone + Send + Sync;
    /// What the loop records of each candidate's refit beside the gate numbers.
    type Detail: Clone + Send;

    /// Effects offered in a round with `current` the current model (those not yet in it).
    fn candidates(&self, current: &Self::Fit) -> Vec<Effect>;

    /// Called at the start of each round (1-based) before the candidates are refit; may replace the
    /// current model (e.g. after rebuilding the noise model). Returns a note for the report.
    fn begin_round(&mut self, _round: usize, _current: &mut Self::Fit) -> Result<Option<String>> {
        Ok(None)
    }

    /// Refit `current` plus `effect`; `k` is the number of candidates of the round (Bonferroni).
    fn refit(&self, current: &Self::Fit, effect: Effect, k: usize) -> Refit<Self::Fit, Self::Detail>;

    /// Held-out error `(before, after)` of a candidate that passed the other gates (called
    /// sequentially, best-first).
    fn heldout(&mut self, current: &Self::Fit, candidate: &Refit<Self::Fit, Self::Detail>) -> (f64, f64);

    /// The residual vector of a fit whose change says what a candidate explains (ambiguity rule).
    fn residual(&self, fit: &Self::Fit) -> Vec<f64>;

    /// Called when the candidate of `effect` becomes the current model (accepted, or the provisional
    /// best of an ambiguous pair).
    fn adopt(&mut self, _effect: Effect) {}

    /// The note of an ambiguous stop in round `round`: `best` and `rival`, their Delta BIC difference
    /// and the cosine of their residual changes.
    fn ambiguity_note(&self, round: usize, best: Effect, rival: Effect, dbic: f64, cosine: f64) -> String;
}

/// Which candidates get the held-out evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeldoutBudget {
    /// Every candidate that passes the other gates.
    Every,
    /// Best-first, at most `max` per round, and once one has passed only rivals inside the
    /// ambiguity window.
    BestFirst {
        /// Most held-out evaluations per round.
        max: usize,
    },
}

/// The order in which a round's evaluations are recorded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RecordOrder {
    /// Best Delta BIC first.
    Bic,
    /// Library order.
    Library,
}

/// Driver settings.
#[derive(Debug, Clone)]
pub struct DriverOptions {
    /// Most accepted effects (rounds).
    pub k_max: usize,
    /// Gate settings.
    pub gates: GateConfig,
    /// Held-out evaluation policy.
    pub heldout: HeldoutBudget,
    /// Record order.
    pub order: RecordOrder,
    /// Where each refitted candidate is reported (stderr only; nothing the loop returns depends on it).
    pub progress: Progress,
}

/// One candidate's evaluation in one round, as both loops' reports record it (`curve::Candidate`,
/// `tower::TowerCandidate`): the loop's detail is serialized flattened in place (the curve loop's
/// `()` adds no field; the tower loop's adds `params`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Evaluation<D> {
    /// The effect.
    pub effect: Effect,
    /// Round (1-based).
    pub round: usize,
    /// Significance numbers.
    pub significance: Significance,
    /// Wald |t| of the amplitude.
    pub wald_t: Option<f64>,
    /// Held-out error before / after when evaluated.
    pub heldout_m: Option<(f64, f64)>,
    /// The loop's detail of the refit.
    #[serde(flatten)]
    pub detail: D,
    /// First failed gate (None: passed).
    pub failed_gate: Option<Gate>,
}

/// The outcome of forward selection.
#[derive(Debug, Clone)]
pub struct Selection<F, D> {
    /// The final model (the ambiguous pair's best included, provisionally).
    pub current: F,
    /// Confidently accepted effects, in order.
    pub accepted: Vec<Effect>,
    /// The ambiguous pair (best first) when the loop stopped on one.
    pub ambiguous: Vec<Effect>,
    /// Every evaluation.
    pub evaluations: Vec<Evaluation<D>>,
    /// Notes of the rounds (the problem's and the ambiguity note).
    pub notes: Vec<String>,
}

/// Cosine of two vectors (0 for a zero vector).
pub fn cosine(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    ab / (aa * bb).sqrt().max(1e-300)
}

/// Forward selection from `start` over `problem`.
pub fn forward_select<P: SelectionProblem>(
    problem: &mut P,
    start: P::Fit,
    o: &DriverOptions,
) -> Result<Selection<P::Fit, P::Detail>> {
    let g = &o.gates;
    let mut current = start;
    let mut accepted = Vec::new();
    let mut ambiguous = Vec::new();
    let mut evaluations = Vec::new();
    let mut notes = Vec::new();
    for round in 1..=o.k_max {
        if let Some(n) = problem.begin_round(round, &mut current)? {
            notes.push(n);
        }
        let cands = problem.candidates(&current);
        if cands.is_empty() {
            break;
        }
        let k = cands.len();
        o.progress.add_total(k as u64);
        o.progress.set_message(format!("round {round}: {k} candidates"));
        let refits: Vec<Refit<P::Fit, P::Detail>> = {
            let p: &P = problem;
            let cur = &current;
            cands
                .par_iter()
                .map(|&e| {
                    let r = p.refit(cur, e, k);
                    o.progress.inc(1);
                    r
                })
                .collect()
        };
        let dbic = |i: usize| refits[i].significance.delta_bic;
        let mut order: Vec<usize> = (0..k).collect();
        order.sort_by(|&a, &b| dbic(a).partial_cmp(&dbic(b)).unwrap_or(std::cmp::Ordering::Equal));
        let mut passing: Vec<usize> = Vec::new();
        let mut heldout: Vec<Option<(f64, f64)>> = vec![None; k];
        let mut failed: Vec<Option<Gate>> = vec![None; k];
        let mut evaluated = 0;
        for &i in &order {
            let r = &refits[i];
            let pre = first_failed(&r.significance, r.wald_t, Some((1.0, 0.0)), g);
            let allowed = match o.heldout {
                HeldoutBudget::Every => true,
                HeldoutBudget::BestFirst { max } => {
                    evaluated < max && passing.first().is_none_or(|&b| dbic(i) - dbic(b) < g.ambiguity_dbic)
                }
            };
            if pre.is_none() && allowed {
                evaluated += 1;
                heldout[i] = Some(problem.heldout(&current, r));
            }
            failed[i] =
                if pre.is_some() { pre } else { first_failed(&r.significance, r.wald_t, heldout[i], g) };
            if failed[i].is_none() {
                passing.push(i);
            }
        }
        let record: Vec<usize> = match o.order {
            RecordOrder::Bic => order.clone(),
            RecordOrder::Library => (0..k).collect(),
        };
        evaluations.extend(record.into_iter().map(|i| Evaluation {
            effect: refits[i].effect,
            round,
            significance: refits[i].significance,
            wald_t: refits[i].wald_t,
            heldout_m: heldout[i],
            failed_gate: failed[i],
            detail: refits[i].detail.clone(),
        }));
        let Some(&best) = passing.first() else { break };
        // what each candidate explains: the change of the residual from the current model's
        let r0 = problem.residual(&current);
        let change = |i: usize| -> Vec<f64> {
            problem.residual(&refits[i].fit).iter().zip(&r0).map(|(a, b)| a - b).collect()
        };
        let c_best = change(best);
        let rival = passing.iter().skip(1).copied().find_map(|j| {
            if dbic(j) - dbic(best) < g.ambiguity_dbic {
                let c = cosine(&c_best, &change(j));
                (c.abs() > AMBIGUITY_COSINE).then_some((j, c))
            } else {
                None
            }
        });
        let e = refits[best].effect;
        current = refits[best].fit.clone();
        problem.adopt(e);
        if let Some((j, c)) = rival {
            ambiguous = vec![e, refits[j].effect];
            notes.push(problem.ambiguity_note(round, e, refits[j].effect, dbic(j) - dbic(best), c));
            break;
        }
        accepted.push(e);
    }
    Ok(Selection { current, accepted, ambiguous, evaluations, notes })
}
