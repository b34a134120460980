//! Augmented lumped simulator: the declared linear/bilinear model plus any physical effects of
//! [`crate::residual::effects`], integrated by classical RK4 at the sample rate (first-order-hold input, as the
//! exact solver assumes), with `n_sub` equal sub-steps per sample so that `h_sub * w_max <= 0.1`.
//!
//! Equations (compression `x` = -cg_disp, `v = x'`, `A` seat acceleration, `w1`, `w2b` the two
//! spring phases, `c(x)` the phase damping of [`crate::lumped::model::DampingMode`]):
//!
//! ```text
//! F   = s(x) + c(x) v + w1^2 beta x^3/d_ref^2 + w1^2 h min(0, x - x_max) + w1^2 k_m z + q v|v|
//! F   = max(F, -p)                      (separation)
//! x'' = A - F - mu_c tanh(v/v_eps) + w1^2 kb (-x - s0)+ + mu (w2^2 y + 2 z2 w2 y')
//! y'' = A - x'' - w2^2 y - 2 z2 w2 y'    (second mode)      z' = v - z/tau_r (Maxwell)
//! cg_disp = -(x + mu/(1+mu) y)
//! ```
//!
//! With no effect the result agrees with the exact solver [`crate::lumped::solver::simulate`] to the tolerance
//! checked in `tests/residual_loop.rs` (the bilinear kink is not located, so the error is O(h^2) per
//! crossing rather than round-off).

use crate::lumped::model::Phases;
use crate::lumped::model::{Bottoming, DampingMode, LumpedModel, Spring};
use crate::lumped::solver::simulate_into as simulate_exact;
use crate::residual::effects::{Effect, COULOMB_VEPS, STIFFENING_DREF_M};

/// Shared physical effect parameters (None = absent).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhysParams {
    /// Stiffening `beta`.
    pub stiffening: Option<f64>,
    /// Hysteresis `h`.
    pub hysteresis: Option<f64>,
    /// Quadratic damping `q` [1/m].
    pub quadratic: Option<f64>,
    /// Coulomb friction `mu` [m/s^2].
    pub coulomb: Option<f64>,
    /// Maxwell arm `(k_m, tau_r [s])`.
    pub viscoelastic: Option<(f64, f64)>,
    /// Second mode `(mass ratio, w2 [rad/s], zeta2)`.
    pub second_mode: Option<(f64, f64, f64)>,
    /// Separation preload `p` [m/s^2].
    pub separation: Option<f64>,
    /// Belt `(kb, slack s0 [m])`.
    pub belt: Option<(f64, f64)>,
    /// Bottoming of a linear spring `(dk, dbot [m])`: `k2 = k (1 + dk)` beyond `dbot` (ignored for a
    /// bilinear base, which has its own kink).
    pub bottoming: Option<(f64, f64)>,
}

impl PhysParams {
    /// Set the parameters of physical effect `e` from `q` (order of [`Effect::param_names`]);
    /// measurement effects are ignored (they do not enter the dynamics).
    pub fn set(&mut self, e: Effect, q: &[f64]) {
        match e {
            Effect::Stiffening => self.stiffening = Some(q[0]),
            Effect::Hysteresis => self.hysteresis = Some(q[0]),
            Effect::QuadraticDamping => self.quadratic = Some(q[0]),
            Effect::CoulombFriction => self.coulomb = Some(q[0]),
            Effect::Viscoelastic => self.viscoelastic = Some((q[0], q[1])),
            Effect::SecondMode => self.second_mode = Some((q[0], q[1], q[2])),
            Effect::Separation => self.separation = Some(q[0]),
            Effect::BeltSlack => self.belt = Some((q[0], q[1])),
            Effect::Bottoming => self.bottoming = Some((q[0], q[1])),
            Effect::AccelBias | Effect::BiasDrift | Effect::TimeOffset | Effect::GainError => {}
        }
    }
}

/// The augmented model: declared lumped model + physical effects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AugmentedModel {
    /// The declared lumped model.
    pub base: LumpedModel,
    /// The physical effects.
    pub phys: PhysParams,
}

/// Output of [`AugmentedModel::simulate`] at the input samples.
#[derive(Debug, Clone, Default)]
pub struct AugResponse {
    /// `cg_disp` \[m\] (negative toward the pan).
    pub cg_disp_m: Vec<f64>,
    /// `cg_disp''` [m/s^2] (occupant minus seat acceleration).
    pub cg_accel_mps2: Vec<f64>,
}

#[derive(Clone, Copy)]
struct Coef {
    w21: f64,
    w22: f64,
    c1: f64,
    c2: f64,
    dbot: f64,
}

impl AugmentedModel {
    /// The model with no physical effect.
    pub fn plain(base: LumpedModel) -> Self {
        AugmentedModel { base, phys: PhysParams::default() }
    }

    /// The declared model with a linear spring's `bottoming` folded in (a bilinear spring): the phases
    /// of the model's spring, for the noise model's trajectory kernel.
    pub fn effective_base(&self) -> LumpedModel {
        match (self.base.spring, self.phys.bottoming) {
            (Spring { k1: k, bottoming: None }, Some((dk, dbot))) => {
                LumpedModel { spring: Spring::bilinear(k, k * (1.0 + dk), dbot), ..self.base }
            }
            _ => self.base,
        }
    }

    fn coef(&self) -> Coef {
        let m = self.base.mass_kg;
        let z = self.base.damping_ratio;
        match self.effective_base().spring {
            Spring { k1: k, bottoming: None } => {
                let w2 = k / m;
                Coef {
                    w21: w2,
                    w22: w2,
                    c1: 2.0 * z * w2.sqrt(),
                    c2: 2.0 * z * w2.sqrt(),
                    dbot: f64::INFINITY,
                }
            }
            Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                let (w21, w22) = (k1 / m, k2 / m);
                let c1 = 2.0 * z * w21.sqrt();
                let c2 = match self.base.damping {
                    DampingMode::RatioEachPhase => 2.0 * z * w22.sqrt(),
                    DampingMode::OneCoefficient => c1,
                };
                Coef { w21, w22, c1, c2, dbot }
            }
        }
    }

    /// Sub-steps per sample interval `h`: `h_sub * w <= 0.1` for every natural frequency `w` of the
    /// model (accuracy of the oscillation) and `h_sub * r <= 0.5` for the first-order rates `r`
    /// (Coulomb slope `mu / v_eps`, Maxwell `1 / tau_r`: stability and accuracy of the fast decay).
    pub fn substeps(&self, h: f64) -> usize {
        let c = self.coef();
        let mut w2 = c.w22.max(c.w21);
        let p = &self.phys;
        if let Some(b) = p.stiffening {
            // tangent stiffness at 60 mm of compression (beyond any seat cushion's travel)
            w2 *= 1.0 + 3.0 * b.abs() * (0.06 / STIFFENING_DREF_M).powi(2);
        }
        if let Some(hy) = p.hysteresis {
            w2 += c.w21 * hy;
        }
        if let Some((k, _)) = p.viscoelastic {
            w2 += c.w21 * k;
        }
        if let Some((kb, _)) = p.belt {
            w2 = w2.max(c.w21 * kb);
        }
        let mut w = w2.sqrt();
        if let Some((mu, w2m, _)) = p.second_mode {
            w = w.max(w2m * (1.0 + mu).sqrt());
        }
        let mut rate = c.c1.max(c.c2);
        if let Some(mu) = p.coulomb {
            rate = rate.max(mu / COULOMB_VEPS);
        }
        if let Some((_, tau)) = p.viscoelastic {
            rate = rate.max(1.0 / tau);
        }
        ((h * w / 0.1).max(h * rate / 0.5).ceil() as usize).max(1)
    }

    /// Cushion force per unit mass (spring, damping, stiffening, hysteresis, Maxwell arm, quadratic
    /// damping) on the given spring branch.
    #[inline]
    fn cushion(&self, c: &Coef, s: &[f64; 5], xmax: f64, bottomed: bool) -> f64 {
        let (x, v) = (s[0], s[1]);
        let p = &self.phys;
        let mut f =
            if bottomed { c.w21 * c.dbot + c.w22 * (x - c.dbot) + c.c2 * v } else { c.w21 * x + c.c1 * v };
        if let Some(b) = p.stiffening {
            let r = x / STIFFENING_DREF_M;
            f += c.w21 * b * x * r * r;
        }
        if let Some(h) = p.hysteresis {
            f += c.w21 * h * (x - xmax.max(x));
        }
        if let Some((k, _)) = p.viscoelastic {
            f += c.w21 * k * s[2];
        }
        if let Some(q) = p.quadratic {
            f += q * v * v.abs();
        }
        f
    }

    /// Switching functions of the non-smooth branches: bottoming `x - dbot`, separation `F + p`,
    /// belt `-x - s0`. Their signs give the branch bits (see [`mode_of`]).
    #[inline]
    fn switches(&self, c: &Coef, s: &[f64; 5], xmax: f64) -> [f64; 3] {
        let p = &self.phys;
        let g0 = s[0] - c.dbot;
        let g1 = p.separation.map_or(1.0, |pre| self.cushion(c, s, xmax, g0 > 0.0) + pre);
        let g2 = p.belt.map_or(-1.0, |(_, s0)| -s[0] - s0);
        [g0, g1, g2]
    }

    /// Derivative of `s = [x, v, z, y, yv]` on the branches `mode` (bit 0 bottomed, bit 1 separated,
    /// bit 2 belt engaged), running maximum `xmax`, input `a`.
    #[inline]
    fn rhs(&self, c: &Coef, s: &[f64; 5], xmax: f64, a: f64, mode: u8) -> [f64; 5] {
        let (x, v) = (s[0], s[1]);
        let p = &self.phys;
        let mut f = self.cushion(c, s, xmax, mode & 1 != 0);
        if let Some(pre) = p.separation {
            if mode & 2 != 0 {
                f = -pre;
            }
        }
        let mut dz = 0.0;
        if let Some((_, tau)) = p.viscoelastic {
            dz = v - s[2] / tau;
        }
        if let Some(mu) = p.coulomb {
            f += mu * (v / COULOMB_VEPS).tanh();
        }
        if let Some((kb, s0)) = p.belt {
            if mode & 4 != 0 {
                f -= c.w21 * kb * (-x - s0);
            }
        }
        let mut xa = a - f;
        let mut ya = 0.0;
        if let Some((mu, w2, z2)) = p.second_mode {
            let fy = w2 * w2 * s[3] + 2.0 * z2 * w2 * s[4];
            xa += mu * fy;
            ya = a - xa - fy;
        }
        [v, xa, dz, s[4], ya]
    }

    /// Simulate at the sample times `t` \[s\] (uniform or not) with seat acceleration `a` [m/s^2]; the
    /// occupant is at rest at `t[0]`.
    pub fn simulate(&self, t: &[f64], a: &[f64]) -> AugResponse {
        let mut out = AugResponse { cg_disp_m: vec![0.0; t.len()], cg_accel_mps2: vec![0.0; t.len()] };
        self.simulate_into(t, a, &mut out.cg_disp_m, Some(&mut out.cg_accel_mps2));
        out
    }

    /// As [`AugmentedModel::simulate`], writing `cg_disp` into `disp` (and `cg_disp''` into `acc`).
    pub fn simulate_into(&self, t: &[f64], a: &[f64], disp: &mut [f64], mut acc: Option<&mut [f64]>) {
        if acc.is_none()
            && self.phys == PhysParams::default()
            && crate::lumped::solver::check_resolution("", &Phases::of(&self.base), t).is_ok()
        {
            // no physical effect: the exact (kink-locating) solver of the declared model
            simulate_exact(&Phases::of(&self.base), t, a, disp, None);
            return;
        }
        let c = self.coef();
        let mut s = [0.0f64; 5];
        let mut xmax = 0.0f64;
        let ratio = self.phys.second_mode.map_or(0.0, |(mu, _, _)| mu / (1.0 + mu));
        disp[0] = 0.0;
        let out_acc = |d: &[f64; 5]| -(d[1] + ratio * d[4]);
        if let Some(ac) = acc.as_deref_mut() {
            let d = self.rhs(&c, &s, xmax, a[0], mode_of(&self.switches(&c, &s, xmax)));
            ac[0] = out_acc(&d);
        }
        let mut last_h = f64::NAN;
        let mut nsub = 1usize;
        for i in 0..t.len() - 1 {
            let h = t[i + 1] - t[i];
            if h != last_h {
                last_h = h;
                nsub = self.substeps(h);
            }
            let hs = h / nsub as f64;
            let slope = (a[i + 1] - a[i]) / h;
            for k in 0..nsub {
                let a0 = a[i] + slope * (k as f64 * hs);
                let g0 = self.switches(&c, &s, xmax);
                let m0 = mode_of(&g0);
                let (s1, x1) = self.rk4(&c, s, xmax, a0, slope, hs, m0);
                let g1 = self.switches(&c, &s1, x1);
                if mode_of(&g1) == m0 {
                    s = s1;
                    xmax = x1;
                } else {
                    // a branch switch inside the sub-step: locate the first crossing by linear
                    // interpolation of its switching function, step to it on the old branch and finish
                    // on the new one (keeps the result smooth in the parameters)
                    let mut theta = 1.0f64;
                    let mut bit = 0u8;
                    for k in 0..3 {
                        if (g0[k] > 0.0) != (g1[k] > 0.0) {
                            let th = (g0[k] / (g0[k] - g1[k])).clamp(0.0, 1.0);
                            if th <= theta {
                                theta = th;
                                bit = 1 << k;
                            }
                        }
                    }
                    let (sm, xm) = self.rk4(&c, s, xmax, a0, slope, theta * hs, m0);
                    let (se, xe) =
                        self.rk4(&c, sm, xm, a0 + slope * theta * hs, slope, (1.0 - theta) * hs, m0 ^ bit);
                    s = se;
                    xmax = xe;
                }
            }
            disp[i + 1] = -(s[0] + ratio * s[3]);
            if let Some(ac) = acc.as_deref_mut() {
                let d = self.rhs(&c, &s, xmax, a[i + 1], mode_of(&self.switches(&c, &s, xmax)));
                ac[i + 1] = out_acc(&d);
            }
        }
    }
}

/// Branch bits from switching-function values: bit 0 bottomed (`g0 > 0`), bit 1 separated
/// (`g1 < 0`), bit 2 belt engaged (`g2 > 0`).
#[inline]
fn mode_of(g: &[f64; 3]) -> u8 {
    (g[0] > 0.0) as u8 | (((g[1] < 0.0) as u8) << 1) | (((g[2] > 0.0) as u8) << 2)
}

impl AugmentedModel {
    /// One RK4 step of length `hs` from `s` with input `a0 + slope tau`; returns the state and the
    /// updated running maximum of `x`.
    #[inline]
    fn rk4(
        &self,
        c: &Coef,
        s: [f64; 5],
        xmax: f64,
        a0: f64,
        slope: f64,
        hs: f64,
        mode: u8,
    ) -> ([f64; 5], f64) {
        let am = a0 + slope * 0.5 * hs;
        let a1 = a0 + slope * hs;
        let k1 = self.rhs(c, &s, xmax, a0, mode);
        let s2 = add(&s, &k1, 0.5 * hs);
        let k2 = self.rhs(c, &s2, xmax, am, mode);
        let s3 = add(&s, &k2, 0.5 * hs);
        let k3 = self.rhs(c, &s3, xmax, am, mode);
        let s4 = add(&s, &k3, hs);
        let k4 = self.rhs(c, &s4, xmax, a1, mode);
        let mut out = s;
        for j in 0..5 {
            out[j] += hs / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        (out, xmax.max(out[0]))
    }
}

#[inline]
fn add(s: &[f64; 5], k: &[f64; 5], h: f64) -> [f64; 5] {
    [s[0] + h * k[0], s[1] + h * k[1], s[2] + h * k[2], s[3] + h * k[3], s[4] + h * k[4]]
}
