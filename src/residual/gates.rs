//! Acceptance gates of a candidate effect, all in GLS-whitened units except the held-out gate.
//!
//! 1. **Significance**: likelihood ratio `LR = n ln(RSS_w0 / RSS_w1)` against chi2(q), `q` the added
//!    degrees of freedom (per-test blocks: `n_tests`; physical effects: their parameter count, threshold
//!    parameters included, which is conservative for Davies-type nuisances), required at `alpha / K`
//!    (Bonferroni over the `K` candidates of the round). The `n ln` form reduces to the known-variance
//!    `Delta RSS_w` when the noise model is right (`RSS_w / n ~ 1`) and is conservative when it is not.
//! 2. **BIC**: `Delta BIC_w = n ln(RSS_w1/RSS_w0) + q ln n < -margin`, margin 0 (BIC prefers the
//!    augmented model). Measured on the bench (`validation/loop/README.md`): a margin of 10 (the
//!    research note's proposal) bought no false-positive protection (clean 0/40 with either) and cost
//!    power on per-test blocks, where it was the binding gate (accel_bias 33/40 identified with 10,
//!    39/40 with 0; the missed seeds had LR p-values of 1e-4 to 5e-7).
//! 3. **Wald**: `|theta / se| > 3` for the amplitude parameter of a shared physical effect (whitened
//!    Gauss-Newton covariance); not applied to per-test blocks (the LR is their joint test) nor to
//!    `separation`, whose null is at an infinite preload.
//! 4. **Held-out**: the plain (unweighted) displacement RMS on held-out data must fall: leave one test
//!    out for campaigns (per-test coefficients of the held-out test fitted on its first half and
//!    extrapolated), the late part of the record for a single test.
//!
//! Ambiguity: when the best passing candidate and another passing one are within `Delta BIC < 10` and
//! their changes of the whitened residual have a cosine above [`AMBIGUITY_COSINE`], both are reported as
//! `ambiguous` and the loop stops.

use serde::Serialize;

use crate::residual::diagnose::chi2_sf;

/// Gate settings.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct GateConfig {
    /// Family-wise significance level of a round (split over the candidates).
    pub alpha: f64,
    /// Required whitened BIC improvement.
    pub bic_margin: f64,
    /// Required Wald |t| of a physical amplitude.
    pub wald_t: f64,
    /// BIC window of the ambiguity rule.
    pub ambiguity_dbic: f64,
}

impl Default for GateConfig {
    fn default() -> Self {
        GateConfig { alpha: 0.05, bic_margin: 0.0, wald_t: 3.0, ambiguity_dbic: 10.0 }
    }
}

/// Cosine above which two candidates explain "the same" residual.
pub const AMBIGUITY_COSINE: f64 = 0.9;

/// The significance numbers of one refit.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Significance {
    /// Likelihood-ratio statistic.
    pub lr: f64,
    /// Added degrees of freedom.
    pub df: usize,
    /// p-value of the LR.
    pub p_value: f64,
    /// Threshold `alpha / K`.
    pub p_threshold: f64,
    /// Whitened BIC change (negative = better).
    pub delta_bic: f64,
}

/// Compute the significance numbers.
pub fn significance(rss0: f64, rss1: f64, n: usize, df: usize, k: usize, cfg: &GateConfig) -> Significance {
    let nf = n as f64;
    let lr = nf * (rss0 / rss1.max(1e-300)).ln();
    Significance {
        lr,
        df,
        p_value: if lr > 0.0 { chi2_sf(lr, df as f64) } else { 1.0 },
        p_threshold: cfg.alpha / k.max(1) as f64,
        delta_bic: -lr + df as f64 * nf.ln(),
    }
}

/// A gate a candidate can fail (JSON `failed_gate`: the snake-case name).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Gate {
    /// The likelihood ratio is not significant at `alpha / K`.
    Significance,
    /// The BIC does not improve by the margin.
    Bic,
    /// The physical amplitude's Wald |t| is too small.
    Wald,
    /// The held-out error did not fall.
    Heldout,
    /// Passed the other gates but was not held-out evaluated (budget or ambiguity window).
    HeldoutNotEvaluated,
}

impl Gate {
    /// The JSON name.
    pub fn as_str(self) -> &'static str {
        match self {
            Gate::Significance => "significance",
            Gate::Bic => "bic",
            Gate::Wald => "wald",
            Gate::Heldout => "heldout",
            Gate::HeldoutNotEvaluated => "heldout_not_evaluated",
        }
    }
}

impl std::fmt::Display for Gate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which gate a candidate failed first (`None`: passed every gate).
pub fn first_failed(
    s: &Significance,
    wald_t: Option<f64>,
    heldout: Option<(f64, f64)>,
    cfg: &GateConfig,
) -> Option<Gate> {
    if !(s.p_value < s.p_threshold) {
        return Some(Gate::Significance);
    }
    if !(s.delta_bic < -cfg.bic_margin) {
        return Some(Gate::Bic);
    }
    if let Some(t) = wald_t {
        if !(t.abs() > cfg.wald_t) {
            return Some(Gate::Wald);
        }
    }
    match heldout {
        Some((before, after)) if after < before => None,
        Some(_) => Some(Gate::Heldout),
        None => Some(Gate::HeldoutNotEvaluated),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gates_serialize_to_their_names() {
        for g in [Gate::Significance, Gate::Bic, Gate::Wald, Gate::Heldout, Gate::HeldoutNotEvaluated] {
            assert_eq!(serde_json::to_string(&g).unwrap(), format!("\"{}\"", g.as_str()));
        }
    }
}
