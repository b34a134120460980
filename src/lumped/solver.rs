//! Exact solution of the lumped model for a sampled seat acceleration.
//!
//! Input model: the seat acceleration is linear between samples (first-order hold). Over each sample
//! interval the linear and each phase of the bilinear model are linear ODEs with affine forcing, solved
//! in closed form ([`crate::lumped::exact`]); the kink at `Dbot` is located inside the interval by bracketing the
//! closed-form trajectory (to ~1e-18 s) and the solution restarts from the crossing in the other phase.
//! The result is exact for piecewise-linear inputs up to round-off: there is no integrator truncation.
//!
//! Assumption, checked: at most one velocity reversal per sample interval, which holds when
//! `h * w_max <= 1` (h the largest sample interval, w_max the largest phase frequency); coarser sampling is
//! rejected with an error.

use crate::lumped::exact::{Oscillator, Transition};
use crate::lumped::model::{LumpedModel, Phases};
use crate::{Error, Result};

/// Time history of the lumped model's response at the input sample times.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Sample times \[s\] (copied from the input).
    pub time_s: Vec<f64>,
    /// Occupant C.G. position relative to the seat minus its t = 0 value \[m\], along the seat's direction
    /// of motion: negative toward the seat pan (the CSV contract's `cg_disp`; = -compression).
    pub cg_disp_m: Vec<f64>,
    /// Rate of `cg_disp` [m/s], same axis and sign.
    pub cg_vel_m_per_s: Vec<f64>,
}

/// Mutable stepping state: compression `x` [m], its rate `v` [m/s], and the phase.
struct Stepper {
    ph: Phases,
    x: f64,
    v: f64,
    bottomed: bool,
    cache_h: f64,
    cache: [Transition; 2],
}

const ROOT_ITERS: usize = 80;

/// Root of `f` in `[a, b]`, where `f(t) = (value, derivative)` changes sign between `a` and `b` (the sign
/// at `a` may be 0, meaning "this side"): Newton steps kept inside a shrinking bracket, bisection when a
/// step leaves it. Returns the end of the final bracket on `b`'s side, so the state there is on the far
/// side of the root (to ~1e-18 s).
fn find_root(a: f64, b: f64, f: impl Fn(f64) -> (f64, f64)) -> f64 {
    let (fb, _) = f(b);
    let far_positive = fb > 0.0;
    let is_far = |v: f64| if far_positive { v > 0.0 } else { v < 0.0 };
    let (mut lo, mut hi) = (a, b);
    let mut t = 0.5 * (lo + hi);
    for _ in 0..ROOT_ITERS {
        let (ft, dft) = f(t);
        if is_far(ft) {
            hi = t;
        } else {
            lo = t;
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1e-300) {
            break;
        }
        let step = ft / dft;
        if dft != 0.0 && step.abs() <= 4.0 * f64::EPSILON * hi.abs().max(1e-300) {
            // Newton has converged: step just past the root onto the far side and stop there.
            let c = t - step + 8.0 * f64::EPSILON * hi.abs().max(1e-300);
            if c > lo && c <= hi && is_far(f(c).0) {
                return c;
            }
        }
        let newton = t - step;
        t = if dft != 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        if t <= lo || t >= hi {
            t = 0.5 * (lo + hi);
        }
    }
    hi
}
const MAX_CROSSINGS_PER_INTERVAL: usize = 6;

impl Stepper {
    fn new(ph: Phases) -> Self {
        let id = Transition { e: [[1.0, 0.0], [0.0, 1.0]] };
        Stepper { ph, x: 0.0, v: 0.0, bottomed: false, cache_h: f64::NAN, cache: [id, id] }
    }

    #[inline]
    fn phase(&self) -> (Oscillator, f64) {
        if self.bottomed {
            self.ph.p2.expect("bottomed implies bilinear")
        } else {
            (self.ph.p1, 0.0)
        }
    }

    /// Advance over one sample interval of length `h` with forcing `u0 + u1 tau` [m/s^2].
    fn step(&mut self, h: f64, u0: f64, u1: f64) {
        // Sample intervals of a uniform grid differ in the last bits; reuse the transition matrix when the
        // interval agrees to 1e-12 relative (the induced error is ~1e-12 w h, far below round-off growth).
        if (h - self.cache_h).abs() > 1e-12 * h || self.cache_h.is_nan() {
            self.cache_h = h;
            self.cache[0] = self.ph.p1.transition(h);
            if let Some((p2, _)) = self.ph.p2 {
                self.cache[1] = p2.transition(h);
            }
        }
        let mut tau0 = 0.0;
        for _ in 0..=MAX_CROSSINGS_PER_INTERVAL {
            let (osc, off) = self.phase();
            let rem = h - tau0;
            let uu0 = u0 + u1 * tau0 + off;
            let (x1, v1) = if tau0 == 0.0 {
                osc.advance(&self.cache[self.bottomed as usize], rem, self.x, self.v, uu0, u1)
            } else {
                osc.state_at(rem, self.x, self.v, uu0, u1)
            };
            if self.ph.p2.is_none() {
                self.x = x1;
                self.v = v1;
                return;
            }
            let dbot = self.ph.dbot;
            // `other(x)`: x lies strictly in the other phase's region.
            let other = |x: f64, bottomed: bool| if bottomed { x < dbot } else { x > dbot };
            let mut hi = None;
            if other(x1, self.bottomed) {
                hi = Some(rem);
            } else if (self.v > 0.0 && v1 < 0.0) || (self.v < 0.0 && v1 > 0.0) {
                // One velocity reversal inside: is the extremum on the other side of Dbot?
                let (x0, v0) = (self.x, self.v);
                let b = find_root(0.0, rem, |m| {
                    let (xm, vm) = osc.state_at(m, x0, v0, uu0, u1);
                    // v' = u - c v - w2 x
                    (vm, uu0 + u1 * m - osc.c * vm - osc.w2 * xm)
                });
                let (xm, _) = osc.state_at(b, self.x, self.v, uu0, u1);
                if other(xm, self.bottomed) {
                    hi = Some(b);
                }
            }
            let Some(hi) = hi else {
                self.x = x1;
                self.v = v1;
                return;
            };
            // Locate the crossing in (0, hi]: x(tau) - dbot changes sign there.
            let (x0, v0) = (self.x, self.v);
            let b = find_root(0.0, hi, |m| {
                let (xm, vm) = osc.state_at(m, x0, v0, uu0, u1);
                (xm - dbot, vm)
            });
            let (_, vc) = osc.state_at(b, self.x, self.v, uu0, u1);
            self.x = dbot;
            self.v = vc;
            self.bottomed = !self.bottomed;
            tau0 += b;
            if tau0 >= h {
                return;
            }
        }
        // Pathological chatter at Dbot (grazing with near-zero velocity): accept the last phase's result.
        let (osc, off) = self.phase();
        let rem = h - tau0;
        let (x1, v1) = osc.state_at(rem, self.x, self.v, u0 + u1 * tau0 + off, u1);
        self.x = x1;
        self.v = v1;
    }
}

/// Check a sampled input: equal lengths, at least 2 samples, finite values, strictly increasing time.
pub fn check_input(src: &str, time_s: &[f64], accel: &[f64]) -> Result<()> {
    if time_s.len() != accel.len() {
        return Err(Error::input(
            src,
            format!("time has {} samples but acceleration has {}", time_s.len(), accel.len()),
        ));
    }
    if time_s.len() < 2 {
        return Err(Error::input(src, "need at least 2 samples"));
    }
    for (i, (&t, &a)) in time_s.iter().zip(accel).enumerate() {
        if !t.is_finite() || !a.is_finite() {
            return Err(Error::input(src, format!("sample {i}: non-finite value (t = {t}, a = {a})")));
        }
        if i > 0 && t <= time_s[i - 1] {
            return Err(Error::input(
                src,
                format!("sample {i}: time {t} s is not after {} s", time_s[i - 1]),
            ));
        }
    }
    Ok(())
}

/// Largest sample interval [s].
pub(crate) fn max_dt(time_s: &[f64]) -> f64 {
    time_s.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max)
}

/// Fill `out` with `cg_disp` [m] (negative toward the pan) at each sample; the input is assumed checked.
/// State at `time_s[0]` is rest at the pre-pulse position.
pub(crate) fn simulate_into(
    ph: &Phases,
    time_s: &[f64],
    accel: &[f64],
    out: &mut [f64],
    vel: Option<&mut [f64]>,
) {
    let mut st = Stepper::new(*ph);
    out[0] = 0.0;
    let mut vel = vel;
    if let Some(v) = vel.as_deref_mut() {
        v[0] = 0.0;
    }
    let mut last_h = f64::NAN;
    let mut inv_h = 0.0;
    for i in 0..time_s.len() - 1 {
        let h = time_s[i + 1] - time_s[i];
        if h != last_h {
            last_h = h;
            inv_h = 1.0 / h;
        }
        let u1 = (accel[i + 1] - accel[i]) * inv_h;
        st.step(h, accel[i], u1);
        out[i + 1] = -st.x;
        if let Some(v) = vel.as_deref_mut() {
            v[i + 1] = -st.v;
        }
    }
}

/// Check that the sampling resolves the model (`h * w_max <= 1`).
pub(crate) fn check_resolution(src: &str, ph: &Phases, time_s: &[f64]) -> Result<()> {
    let h = max_dt(time_s);
    let w = ph.w_max();
    if h * w > 1.0 {
        return Err(Error::input(
            src,
            format!("sampling too coarse for the model: largest interval {h:.3e} s x natural frequency {w:.1} rad/s = {:.2} > 1; resample finer", h * w),
        ));
    }
    Ok(())
}

/// Simulate `model` driven by the seat acceleration `accel_mps2` [m/s^2, positive along the seat's
/// direction of motion] sampled at `time_s` \[s\]. The occupant is at rest at `time_s[0]`.
/// `src` names the input in error messages.
pub fn simulate(src: &str, model: &LumpedModel, time_s: &[f64], accel_mps2: &[f64]) -> Result<Response> {
    check_input(src, time_s, accel_mps2)?;
    let ph = Phases::of(model);
    check_resolution(src, &ph, time_s)?;
    let mut d = vec![0.0; time_s.len()];
    let mut v = vec![0.0; time_s.len()];
    simulate_into(&ph, time_s, accel_mps2, &mut d, Some(&mut v));
    if let Some(i) = d.iter().position(|x| !x.is_finite()) {
        return Err(Error::Diverged {
            time_s: time_s[i],
            location: "lumped C.G.".into(),
            msg: "non-finite displacement".into(),
        });
    }
    Ok(Response { time_s: time_s.to_vec(), cg_disp_m: d, cg_vel_m_per_s: v })
}
