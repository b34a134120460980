//! The effect library: every candidate the loop can add to the declared lumped model.
//!
//! Names are the JSON vocabulary. Two families:
//!
//! * **Measurement effects** (per test, output-additive, linear in one coefficient per test). They are
//!   eliminated by variable projection: for given physical parameters the per-test coefficient is the
//!   GLS solution, so they add `n_tests` degrees of freedom and no nonlinear parameter.
//!   Sign convention: the model prediction of `cg_disp` becomes `sim + c_i * phi(t)`.
//!   - `accel_bias`: `phi = t^2/2` (a zero shift of the relative channel after the trigger, so the
//!     pre-trigger mean does not remove it); `c` in m/s^2.
//!   - `bias_drift`: `phi = t^3/6` (a bias growing linearly from the trigger); `c` in m/s^3.
//!   - `time_offset`: `phi = V_occ(t) = int A + d'` (first-order effect of a delay `tau` of the
//!     occupant channel: `a_occ(t - tau) ~ a_occ - tau a_occ'`); `c = -tau` in s.
//!   - `gain_error`: `phi = X_occ(t) = int int A + d` (sensitivity error `g` of the occupant channel:
//!     `(1+g) a_occ - a_seat = rel + g a_occ`); `c = g`.
//! * **Physical effects** (shared by the campaign, enter the dynamics; see
//!   [`crate::residual::augmented`] for the equations). Parameters, in the order of [`Effect::param_names`]:
//!   - `stiffening` `[beta]`: spring `+ w1^2 beta x^3 / d_ref^2`, `d_ref` = 1 in.
//!   - `hysteresis` `[h]`: unloading from the running maximum `x_max` with stiffness `w1^2 (1+h)`:
//!     `+ w1^2 h (x - x_max)` when `x < x_max`, 0 while loading.
//!   - `quadratic_damping` `[q]` (1/m): `+ q v |v|`.
//!   - `coulomb_friction` `[mu]` (m/s^2): `+ mu tanh(v / 0.01 m/s)`.
//!   - `viscoelastic` `[k_m, tau_r]`: Maxwell arm `+ w1^2 k_m z`, `z' = v - z / tau_r`.
//!   - `second_mode` `[mu, w2, zeta2]`: a second mass (ratio `mu`) on the occupant mass,
//!     `y'' = A - x'' - w2^2 y - 2 zeta2 w2 y'`, reaction `mu (w2^2 y + 2 zeta2 w2 y')` on the first mass;
//!     the C.G. moves by `x + mu/(1+mu) y`.
//!   - `separation` `[p]` (m/s^2, the static preload per unit mass, 1 g for gravity): the cushion
//!     cannot pull: its force per unit mass is `max(F, -p)`.
//!   - `belt_slack` `[kb, s0]`: a tension-only restraint `+ w1^2 kb (-x - s0)+` on the rebound side.
//!   - `bottoming` `[dk, dbot]` (linear baseline only): the seed paper's bilinear kink, the spring
//!     stiffens from `k` to `k2 = k (1 + dk)` beyond the bottoming distance `dbot` (m), with the damping
//!     of the declared damping mode in the bottomed phase (the linear model plus `bottoming` is the
//!     bilinear model: the curve loop refits `k` with it; the tower loop, whose declared parameters
//!     stay at Table 2, frees the first-phase stiffness with it, `tower::DeclaredRefit`).
//!
//! `x` is compression (toward the pan, = -cg_disp), `v = x'`, `w1` the first-phase natural frequency.

use serde::Serialize;

/// One candidate effect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Effect {
    /// Zero shift of the relative channel after the trigger (`t^2/2`).
    AccelBias,
    /// Bias growing from the trigger (`t^3/6`).
    BiasDrift,
    /// Channel time offset (`V_s`).
    TimeOffset,
    /// Channel gain / sensitivity error (`X_s`).
    GainError,
    /// Progressive (cubic) stiffening.
    Stiffening,
    /// Energy loss on unloading.
    Hysteresis,
    /// Velocity-squared damping.
    QuadraticDamping,
    /// Smoothed Coulomb friction.
    CoulombFriction,
    /// Maxwell (standard linear solid) arm.
    Viscoelastic,
    /// Second (2-DOF) mode.
    SecondMode,
    /// Occupant leaving the cushion (no cushion tension below the preload).
    Separation,
    /// Tension-only belt with slack.
    BeltSlack,
    /// Bilinear kink of a linear spring (second stiffness beyond a bottoming distance).
    Bottoming,
}

/// Reference displacement of the stiffening term \[m\] (1 in).
pub const STIFFENING_DREF_M: f64 = 0.0254;
/// Velocity scale of the smoothed Coulomb friction [m/s].
pub const COULOMB_VEPS: f64 = 0.01;

impl Effect {
    /// Every effect of the library, measurement effects first.
    pub const ALL: [Effect; 13] = [
        Effect::AccelBias,
        Effect::BiasDrift,
        Effect::TimeOffset,
        Effect::GainError,
        Effect::Stiffening,
        Effect::Hysteresis,
        Effect::QuadraticDamping,
        Effect::CoulombFriction,
        Effect::Viscoelastic,
        Effect::SecondMode,
        Effect::Separation,
        Effect::BeltSlack,
        Effect::Bottoming,
    ];

    /// The library for a declared model of kind `kind`: every effect, `bottoming` only for a linear
    /// baseline (a bilinear model has its kink already).
    pub fn library(kind: crate::lumped::model::ModelKind) -> Vec<Effect> {
        Effect::ALL.iter().copied().filter(|e| e.applies_to(kind)).collect()
    }

    /// True when the effect is a candidate for a declared model of kind `kind`.
    pub fn applies_to(self, kind: crate::lumped::model::ModelKind) -> bool {
        self != Effect::Bottoming || kind == crate::lumped::model::ModelKind::Linear
    }

    /// JSON / CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Effect::AccelBias => "accel_bias",
            Effect::BiasDrift => "bias_drift",
            Effect::TimeOffset => "time_offset",
            Effect::GainError => "gain_error",
            Effect::Stiffening => "stiffening",
            Effect::Hysteresis => "hysteresis",
            Effect::QuadraticDamping => "quadratic_damping",
            Effect::CoulombFriction => "coulomb_friction",
            Effect::Viscoelastic => "viscoelastic",
            Effect::SecondMode => "second_mode",
            Effect::Separation => "separation",
            Effect::BeltSlack => "belt_slack",
            Effect::Bottoming => "bottoming",
        }
    }

    /// Parse a name of [`Effect::name`].
    pub fn from_name(s: &str) -> Option<Effect> {
        Effect::ALL.iter().copied().find(|e| e.name() == s)
    }

    /// True for per-test, output-additive measurement effects.
    pub fn is_measurement(self) -> bool {
        matches!(self, Effect::AccelBias | Effect::BiasDrift | Effect::TimeOffset | Effect::GainError)
    }

    /// Names (with units) of the shared nonlinear parameters of a physical effect; the per-test
    /// coefficient name for a measurement effect.
    pub fn param_names(self) -> &'static [&'static str] {
        match self {
            Effect::AccelBias => &["bias_mps2"],
            Effect::BiasDrift => &["drift_mps3"],
            Effect::TimeOffset => &["minus_delay_s"],
            Effect::GainError => &["gain"],
            Effect::Stiffening => &["beta"],
            Effect::Hysteresis => &["h"],
            Effect::QuadraticDamping => &["q_per_m"],
            Effect::CoulombFriction => &["mu_mps2"],
            Effect::Viscoelastic => &["k_m", "tau_r_s"],
            Effect::SecondMode => &["mass_ratio", "omega2_rad_s", "zeta2"],
            Effect::Separation => &["preload_mps2"],
            Effect::BeltSlack => &["kb", "slack_m"],
            Effect::Bottoming => &["dk_over_k", "dbot_m"],
        }
    }

    /// Bounds `(lo, hi)` of each physical parameter; `w1` is the baseline first-phase natural
    /// frequency, `dmax` \[m\] the largest measured compression.
    pub fn bounds(self, w1: f64, dmax: f64) -> Vec<(f64, f64)> {
        match self {
            Effect::Stiffening => vec![(-0.5, 20.0)],
            Effect::Hysteresis => vec![(0.0, 20.0)],
            Effect::QuadraticDamping => vec![(0.0, 2000.0)],
            Effect::CoulombFriction => vec![(0.0, 50.0)],
            Effect::Viscoelastic => vec![(0.0, 10.0), (2e-3, 0.5)],
            Effect::SecondMode => vec![(0.0, 3.0), (1.2 * w1, 10.0 * w1), (0.01, 1.5)],
            Effect::Separation => vec![(0.0, 100.0)],
            Effect::BeltSlack => vec![(0.0, 50.0), (0.0, 0.1)],
            Effect::Bottoming => vec![(0.0, 20.0), (0.05 * dmax, dmax)],
            _ => vec![],
        }
    }

    /// Typical magnitude of each physical parameter (LM scaling).
    pub fn scales(self, w1: f64) -> Vec<f64> {
        match self {
            Effect::Stiffening | Effect::Hysteresis => vec![0.1],
            Effect::QuadraticDamping => vec![10.0],
            Effect::CoulombFriction => vec![1.0],
            Effect::Viscoelastic => vec![0.1, 0.01],
            Effect::SecondMode => vec![0.1, w1, 0.1],
            Effect::Separation => vec![1.0],
            Effect::BeltSlack => vec![1.0, 0.005],
            Effect::Bottoming => vec![0.1, 0.001],
            _ => vec![],
        }
    }

    /// Starting points of the refit (several for parameters that exist only under the alternative:
    /// Davies' problem; the best start by whitened RSS is refined).
    pub fn starts(self, w1: f64, dmax: f64) -> Vec<Vec<f64>> {
        match self {
            Effect::Stiffening => [0.05, 0.3, 1.0, 3.0].iter().map(|&b| vec![b]).collect(),
            Effect::Hysteresis => [0.1, 0.5, 1.5, 4.0].iter().map(|&h| vec![h]).collect(),
            Effect::QuadraticDamping => [2.0, 10.0, 50.0].iter().map(|&q| vec![q]).collect(),
            Effect::CoulombFriction => [0.3, 1.0, 3.0].iter().map(|&m| vec![m]).collect(),
            Effect::Viscoelastic => [0.003, 0.01, 0.03, 0.1].iter().map(|&t| vec![0.1, t]).collect(),
            Effect::SecondMode => [1.6, 2.5, 4.0, 7.0].iter().map(|&r| vec![0.05, r * w1, 0.15]).collect(),
            Effect::Separation => [2.0, 5.0, 10.0, 20.0, 100.0].iter().map(|&p| vec![p]).collect(),
            Effect::BeltSlack => [0.0, 0.003, 0.008, 0.02].iter().map(|&s| vec![0.5, s]).collect(),
            Effect::Bottoming => [0.3, 0.5, 0.7, 0.9].iter().map(|&f| vec![1.0, f * dmax]).collect(),
            _ => vec![vec![]],
        }
    }

    /// Residual signature (for the report and the README table).
    pub fn signature(self) -> &'static str {
        match self {
            Effect::AccelBias => "parabola t^2/2 from the trigger, unrelated to A",
            Effect::BiasDrift => "cubic t^3/6 growth",
            Effect::TimeOffset => "follows occupant velocity: ramps during thrust, flat after",
            Effect::GainError => "follows occupant displacement (metres of travel)",
            Effect::Stiffening => "odd error peaking at maximum compression",
            Effect::Hysteresis => "small on loading, grows after peak compression; wrong rebound",
            Effect::QuadraticDamping => "weak; damping that grows with velocity amplitude",
            Effect::CoulombFriction => "kinks at velocity reversals, dead band near rest",
            Effect::Viscoelastic => "rate-dependent stiffness/damping; onset-rate dependence",
            Effect::SecondMode => "oscillation at a frequency absent from the model",
            Effect::Separation => "parabola-like segment in the rebound (model pulls the occupant back)",
            Effect::BeltSlack => "clipped rebound beyond the slack",
            Effect::Bottoming => {
                "linear spring too soft deep in the stroke, too stiff early: peak and period wrong"
            }
        }
    }
}
