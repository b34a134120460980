//! ATB contact force laws (`FRCDFL`, `DEF_NEW_QUADRATIC`, `DEF_NEW_CUBIC`, `FUNC_RATE_DEP`, `PLSEGF`)
//! and Coulomb friction.
//!
//! A [`ForceLaw`] turns a deflection `D` (a contact penetration \[m\], or a belt strain [-]) and its
//! rate `D'` (unit of `D` per s) into a force magnitude \[N\], **never negative** (contacts push,
//! belts pull; neither sticks). Its loading history lives in a [`ContactState`] that the caller keeps
//! per contact and passes to [`ForceLaw::step`] once per time step.
//!
//! ## Loading / unloading with R and G (ATB classic form; read in `DEF_NEW_QUADRATIC`/`DEF_NEW_CUBIC`)
//! * **Loading** beyond the largest deflection reached so far, `Dmax`: `F = F1(D)`, plus the optional
//!   inertial spike `F2(D)` on first loading only; the spike ends when `D` passes the end of `F2`'s
//!   range (ATB `DINER`) or when the contact first unloads (egress's simplification).
//! * At each new `Dmax`: permanent set `DG = G(Dmax) Dmax` (ATB: `D0 + G (Dmax - D0)` with the
//!   function's lower bound `D0`, here 0) and returned-energy ratio `R = R(Dmax)`. The **unloading
//!   curve** is `F = A1 x + A2 x^2`, `x = D - DG`, through `(Dmax, F(Dmax))` (spike included) with area
//!   `R * E(Dmax)`, where `E(Dmax)` is the area under `F1` from 0 to `Dmax` (spike excluded). So
//!   unloading returns `R` times the loading energy and dissipates `(1 - R)` of it. `F = 0` for
//!   `D <= DG`. `R = 1` unloads elastically along `F1`.
//! * ATB forces `A1 >= 0` and `A2 >= 0`, so the area is only honoured when
//!   `F(Dmax) (Dmax - DG) / 3 <= R E <= F(Dmax) (Dmax - DG) / 2`; below that range the unloading
//!   curve is the steepest admissible parabola `A1 = 0`, above it the straight line `A2 = 0`.
//!   [`ContactState::unloading_energy`] reports the energy the current curve actually returns.
//! * **Reloading** from the lowest point reached after unloading, `D_low`: ATB's cubic from
//!   `(max(D_low, DG), quadratic value and slope)` to `(Dmax, F(Dmax), F1'(Dmax))`, replaced by a
//!   straight line when the cubic would dip below zero. Past `Dmax` the loading curve takes over.
//! * **Reversal during reloading** at `D_r < Dmax`: a new unloading quadratic from the same `DG`
//!   through `(D_r, cubic(D_r))` with area `R(Dmax)` times the area under the path (old quadratic
//!   from `DG` to the cubic's start, then the cubic to `D_r`). ATB rebuilds this quadratic at every
//!   integration step while reloading, multiplying by `R` each time, which makes it depend on the
//!   step size; egress applies `R` once per reversal.
//!
//! ## Rate-dependent form (ATB `FUNC_RATE_DEP`, used when the F2-F4 numbers are negative)
//! `F = F1(D) + F2(D) F3(D') + F4(D')`, no hysteresis (`R = 1`, `G = 0`), clipped at 0. `F1` and `F2`
//! are force-deflection functions ([`ForceFunction::of_deflection`]); `F3` (dimensionless) and `F4`
//! (force) are functions of the rate on the whole real line ([`ForceFunction::eval`]); a missing one
//! counts as 0. The rate `D'` is the caller's (ATB takes a finite difference of successive
//! penetrations).
//!
//! ## Friction (ATB `PLSEGF`)
//! [`Friction::force`]: `F_t = -mu |F_n| v_t / |v_t|`, with `mu` ramped linearly from 0 at zero
//! sliding speed to its full value at `full_speed` (ATB: 2 in/s = 0.0508 m/s), constant above.

use nalgebra::Vector3;

use crate::forces::function::ForceFunction;
use crate::units::INCH;
use crate::{Error, Result};

/// ATB's full-friction sliding speed, 2 in/s [m/s].
const ATB_FULL_FRICTION_SPEED: f64 = 2.0 * INCH;

/// A contact (or belt) force law; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub enum ForceLaw {
    /// Loading along `loading`, unloading with returned-energy ratio `r` and permanent set `g`.
    Hysteretic {
        /// `F1(D)`: loading force \[N\] versus deflection (unit of `D`).
        loading: ForceFunction,
        /// `F2(D)`: inertial spike \[N\] added on first loading, or `None`.
        spike: Option<ForceFunction>,
        /// `R(Dmax)`: fraction of the loading energy returned on unloading, values in `(0, 1]`.
        r: ForceFunction,
        /// `G(Dmax)`: permanent set as a fraction of `Dmax`, values in `[0, 1)`.
        g: ForceFunction,
    },
    /// `F1(D) + F2(D) F3(D') + F4(D')`.
    RateDependent {
        /// `F1(D)` \[N\].
        f1: ForceFunction,
        /// `F2(D)` \[N\], multiplied by `F3`.
        f2: Option<ForceFunction>,
        /// `F3(D')`, dimensionless.
        f3: Option<ForceFunction>,
        /// `F4(D')` \[N\].
        f4: Option<ForceFunction>,
    },
}

fn check_range(f: &ForceFunction, field: &str, lo: f64, lo_open: bool, hi: f64, hi_open: bool) -> Result<()> {
    let (vmin, vmax) = f.value_bounds();
    let lo_bad = if lo_open { vmin <= lo } else { vmin < lo };
    let hi_bad = if hi_open { vmax >= hi } else { vmax > hi };
    if lo_bad || hi_bad {
        let (lb, hb) = (if lo_open { '(' } else { '[' }, if hi_open { ')' } else { ']' });
        return Err(Error::invalid(
            "contact law",
            field,
            format!("values [{vmin}, {vmax}] must lie in {lb}{lo}, {hi}{hb}"),
        ));
    }
    Ok(())
}

fn check_nonneg(f: &ForceFunction, field: &str) -> Result<()> {
    let (vmin, vmax) = f.value_bounds();
    // Polynomial fits may dip slightly below zero near the origin (Hybrid III pelvis flesh has a
    // constant term of -0.76 lbf against 128 lbf at its end); the force is clipped at 0, so tolerate
    // dips of up to 5 % of the largest value. Tables and constants must not go negative at all.
    let tolerance = match f {
        ForceFunction::Polynomial { .. } => 0.05 * vmax.max(0.0),
        _ => 0.0,
    };
    if vmin < -tolerance {
        return Err(Error::invalid(
            "contact law",
            field,
            format!("force function goes negative ({vmin}; largest value {vmax}): negative stiffness"),
        ));
    }
    Ok(())
}

impl ForceLaw {
    /// Classic ATB law with constant `R` and `G`. Errors for a negative loading function, `r`
    /// outside `(0, 1]` or `g` outside `[0, 1)`.
    pub fn hysteretic(loading: ForceFunction, r: f64, g: f64) -> Result<Self> {
        Self::hysteretic_fn(loading, None, ForceFunction::constant(r)?, ForceFunction::constant(g)?)
    }

    /// Classic ATB law with `R(Dmax)`, `G(Dmax)` functions and an optional inertial spike. Same
    /// validation as [`hysteretic`](Self::hysteretic), applied to every value the functions take.
    pub fn hysteretic_fn(
        loading: ForceFunction,
        spike: Option<ForceFunction>,
        r: ForceFunction,
        g: ForceFunction,
    ) -> Result<Self> {
        check_nonneg(&loading, "loading")?;
        if let Some(s) = &spike {
            check_nonneg(s, "spike")?;
        }
        check_range(&r, "r", 0.0, true, 1.0, false)?;
        check_range(&g, "g", 0.0, false, 1.0, true)?;
        Ok(ForceLaw::Hysteretic { loading, spike, r, g })
    }

    /// Rate-dependent law. Errors if `f1` goes negative.
    pub fn rate_dependent(
        f1: ForceFunction,
        f2: Option<ForceFunction>,
        f3: Option<ForceFunction>,
        f4: Option<ForceFunction>,
    ) -> Result<Self> {
        check_nonneg(&f1, "f1")?;
        Ok(ForceLaw::RateDependent { f1, f2, f3, f4 })
    }

    /// Linear spring and linear damper, `F = max(k D + c D', 0)` (rate-dependent form with `F1 = k D`
    /// and `F4 = c D'`), with `k` [N per unit of `D`] and `c` [N s per unit of `D`]. The spring term
    /// holds beyond `D = 1e3` and the damping term beyond `|D'| = 1e6` (unit of `D` per s), far outside
    /// any physical contact. Errors for negative or non-finite `k` or `c`.
    pub fn linear(k: f64, c: f64) -> Result<Self> {
        for (name, v) in [("k", k), ("c", c)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::invalid(
                    "contact law",
                    name,
                    format!("coefficient {v} must be finite and >= 0"),
                ));
            }
        }
        let f1 = ForceFunction::polynomial([0.0, k, 0.0, 0.0, 0.0, 0.0], 0.0, 1e3)?;
        let f4 = (c > 0.0)
            .then(|| ForceFunction::polynomial([0.0, c, 0.0, 0.0, 0.0, 0.0], -1e6, 1e6))
            .transpose()?;
        Self::rate_dependent(f1, None, None, f4)
    }

    /// Advance the history to deflection `d` (unit of `D`; values below 0 count as 0) and return the
    /// force magnitude \[N\] at `(d, d_rate)` (`d_rate` in unit of `D` per s, used only by the
    /// rate-dependent form). Call once per accepted time step per contact. Never negative; no
    /// allocation.
    #[inline]
    pub fn step(&self, state: &mut ContactState, d: f64, d_rate: f64) -> f64 {
        match self {
            ForceLaw::RateDependent { f1, f2, f3, f4 } => {
                state.d_prev = d.max(0.0);
                if d <= 0.0 {
                    return 0.0;
                }
                let mut f = f1.of_deflection(d);
                if let (Some(f2), Some(f3)) = (f2, f3) {
                    f += f2.of_deflection(d) * f3.eval(d_rate);
                }
                if let Some(f4) = f4 {
                    f += f4.eval(d_rate);
                }
                f.max(0.0)
            }
            ForceLaw::Hysteretic { loading, spike, r, g } => {
                let d = d.max(0.0);
                self.commit(state, d, loading, spike.as_ref(), r, g);
                state.force(d, loading, spike.as_ref()).max(0.0)
            }
        }
    }

    /// The force magnitude \[N\] that [`step`](Self::step) would return at `(d, d_rate)` (same
    /// units), without advancing `state`: bit for bit `self.step(&mut state.clone(), d, d_rate)`.
    /// One trial; a root find that tries many deflections from one history prepares it once with
    /// [`trial_from`](Self::trial_from) and calls [`trial_force`](Self::trial_force). Never negative.
    pub fn trial(&self, state: &ContactState, d: f64, d_rate: f64) -> f64 {
        self.trial_force(&self.trial_from(state), d, d_rate)
    }

    /// Prepare trials from the history `state`: what a step would build from it that does not
    /// depend on the deflection it steps to (the unloading curve if it unloads, the reloading cubic
    /// if it reloads), built once with the step's own code.
    pub fn trial_from(&self, state: &ContactState) -> Trial {
        let (mut down, mut up) = (*state, *state);
        if let ForceLaw::Hysteretic { loading, spike, .. } = self {
            down.begin_unloading();
            up.begin_reloading(loading, spike.as_ref());
        }
        Trial { at: *state, down, up }
    }

    /// The force magnitude \[N\] that [`step`](Self::step) would return at `(d, d_rate)` (same units)
    /// from the history `trial` was prepared from, bit for bit, without advancing it. On the loading
    /// envelope (past `Dmax`) it skips what the step would build for later steps (the new unloading
    /// curve: `R`, `G` and the loading energy) and evaluates only the envelope the force is read
    /// from; below `Dmax` it reads the prepared curves. Never negative.
    #[inline]
    pub fn trial_force(&self, trial: &Trial, d: f64, d_rate: f64) -> f64 {
        let ForceLaw::Hysteretic { loading, spike, .. } = self else {
            let mut h = trial.at;
            return self.step(&mut h, d, d_rate);
        };
        let spike = spike.as_ref();
        let d = d.max(0.0);
        let at = &trial.at;
        // the branches of `commit`, in its order; `force` reads neither `d_prev` nor `r_max`
        let after = if d == at.d_prev {
            at
        } else if d >= at.d_max {
            // `commit`'s loading branch sets `d_max = d` and ends the spike past its range; `force`
            // then reads the envelope at `d` (0 for `d <= 0`) with that spike flag
            if d <= 0.0 {
                return 0.0;
            }
            let spike_active = at.spike_active && !spike.is_some_and(|f| d >= f.x_end());
            let f = loading.of_deflection(d);
            let f = match spike {
                Some(sp) if spike_active => f + sp.of_deflection(d),
                _ => f,
            };
            return f.max(0.0);
        } else if d < at.d_prev {
            &trial.down
        } else {
            &trial.up
        };
        after.force(d, loading, spike).max(0.0)
    }

    fn commit(
        &self,
        s: &mut ContactState,
        d: f64,
        loading: &ForceFunction,
        spike: Option<&ForceFunction>,
        r: &ForceFunction,
        g: &ForceFunction,
    ) {
        if d == s.d_prev {
            return;
        }
        if d >= s.d_max {
            // On the loading envelope: new maximum, new unloading quadratic.
            s.d_max = d;
            if s.spike_active && spike.is_some_and(|f| d >= f.x_end()) {
                s.spike_active = false;
            }
            let rv = r.eval(d).clamp(f64::MIN_POSITIVE, 1.0);
            s.r_max = rv;
            s.elastic = rv >= 1.0;
            s.reload = None;
            if !s.elastic {
                s.dg = g.eval(d).clamp(0.0, 1.0) * d;
                let top_force = s.envelope(d, loading, spike);
                s.set_quadratic(d, top_force, rv * loading.energy(d));
            }
        } else if d < s.d_prev {
            s.begin_unloading();
        } else {
            s.begin_reloading(loading, spike);
        }
        s.d_prev = d;
    }
}

/// What a step from one history would build whatever deflection it steps to, prepared once for many
/// trial deflections ([`ForceLaw::trial_from`], [`ForceLaw::trial_force`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trial {
    /// The history itself.
    at: ContactState,
    /// The history after a step below its last deflection (unloading).
    down: ContactState,
    /// The history after a step above its last deflection but below `Dmax` (reloading).
    up: ContactState,
}

impl Default for Trial {
    fn default() -> Self {
        let s = ContactState::default();
        Self { at: s, down: s, up: s }
    }
}

/// The loading history of one contact or belt, carried between time steps. Start with
/// [`ContactState::default`] (never loaded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    d_prev: f64,
    d_max: f64,
    spike_active: bool,
    elastic: bool,
    r_max: f64,
    dg: f64,
    a1: f64,
    a2: f64,
    top: f64,
    reload: Option<Cubic>,
}

impl Default for ContactState {
    fn default() -> Self {
        Self {
            d_prev: 0.0,
            d_max: 0.0,
            spike_active: true,
            elastic: true,
            r_max: 1.0,
            dg: 0.0,
            a1: 0.0,
            a2: 0.0,
            top: 0.0,
            reload: None,
        }
    }
}

impl ContactState {
    /// Largest deflection reached so far (unit of `D`).
    pub fn max_deflection(&self) -> f64 {
        self.d_max
    }

    /// Current permanent set `DG` (unit of `D`): the unloading curve reaches zero force there. 0 when
    /// unloading is elastic.
    pub fn permanent_set(&self) -> f64 {
        if self.elastic {
            0.0
        } else {
            self.dg
        }
    }

    /// Energy the current unloading curve returns from its top down to the permanent set [J, or N
    /// times unit of `D`]; `None` when unloading is elastic (along the loading curve).
    pub fn unloading_energy(&self) -> Option<f64> {
        (!self.elastic).then(|| self.quad_area(self.top))
    }

    /// What `commit` does on a step below `d_prev` (unloading), none of which depends on the new
    /// deflection: the spike ends, and a reversal while reloading at `d_prev` gets a new quadratic
    /// through the cubic's point there.
    fn begin_unloading(&mut self) {
        self.spike_active = false;
        if let Some(c) = self.reload.take() {
            let top = self.d_prev;
            let path = self.quad_area(c.x1) + c.area(top);
            self.set_quadratic(top, c.eval(top), self.r_max * path);
        }
    }

    /// What `commit` does on a step above `d_prev` but below `Dmax` (reloading), none of which
    /// depends on the new deflection: unless unloading is elastic or a reload is under way,
    /// reloading starts from `d_prev` (the lowest point since unloading began), along ATB's cubic
    /// back to the envelope at `Dmax`.
    fn begin_reloading(&mut self, loading: &ForceFunction, spike: Option<&ForceFunction>) {
        if self.elastic || self.reload.is_some() {
            return;
        }
        self.spike_active = false;
        let x1 = self.d_prev.max(self.dg);
        let y2 = self.envelope(self.d_max, loading, spike);
        self.reload = Some(Cubic::blend(
            x1,
            self.quad(x1),
            self.quad_slope(x1),
            self.d_max,
            y2,
            loading.slope_of_deflection(self.d_max),
        ));
    }

    fn envelope(&self, d: f64, loading: &ForceFunction, spike: Option<&ForceFunction>) -> f64 {
        let f = loading.of_deflection(d);
        match spike {
            Some(sp) if self.spike_active => f + sp.of_deflection(d),
            _ => f,
        }
    }

    /// ATB's unloading quadratic through `(top, y_top)` from `dg`, with area `area` under it, with
    /// `A1, A2 >= 0` enforced as in `DEF_NEW_QUADRATIC`.
    fn set_quadratic(&mut self, top: f64, y_top: f64, area: f64) {
        self.top = top;
        let dx = top - self.dg;
        if dx.is_nan() || dx <= 0.0 || y_top <= 0.0 {
            self.a1 = 0.0;
            self.a2 = 0.0;
            return;
        }
        let mut a1 = (2.0 / dx * (3.0 * area / dx - y_top)).max(0.0);
        let mut a2 = (y_top / dx - a1) / dx;
        if a2 < 0.0 {
            a1 = y_top / dx;
            a2 = 0.0;
        }
        self.a1 = a1;
        self.a2 = a2;
    }

    #[inline]
    fn quad(&self, d: f64) -> f64 {
        let x = (d - self.dg).max(0.0);
        x * (self.a1 + self.a2 * x)
    }

    #[inline]
    fn quad_slope(&self, d: f64) -> f64 {
        let x = (d - self.dg).max(0.0);
        self.a1 + 2.0 * self.a2 * x
    }

    #[inline]
    fn quad_area(&self, d: f64) -> f64 {
        let x = (d - self.dg).max(0.0);
        x * x * (self.a1 / 2.0 + self.a2 * x / 3.0)
    }

    #[inline]
    fn force(&self, d: f64, loading: &ForceFunction, spike: Option<&ForceFunction>) -> f64 {
        if d <= 0.0 {
            0.0
        } else if d >= self.d_max {
            self.envelope(d, loading, spike)
        } else if self.elastic {
            loading.of_deflection(d)
        } else {
            match &self.reload {
                Some(c) if d >= c.x1 => c.eval(d),
                _ => self.quad(d),
            }
        }
    }
}

/// Reloading cubic `y = a0 + a1 t + a2 t^2 + a3 t^3`, `t = D - x1`, on `[x1, x2]`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cubic {
    x1: f64,
    a: [f64; 4],
}

impl Cubic {
    /// Hermite cubic from `(x1, y1, y1p)` to `(x2, y2, y2p)`; a straight line instead when the cubic
    /// would have a negative minimum inside (ATB `DEF_NEW_CUBIC`).
    fn blend(x1: f64, y1: f64, y1p: f64, x2: f64, y2: f64, y2p: f64) -> Self {
        let dx = x2 - x1;
        if dx.is_nan() || dx <= 0.0 {
            return Self { x1, a: [y1, 0.0, 0.0, 0.0] };
        }
        let r13 = (y2 - y1 - y1p * dx) / (dx * dx);
        let r23 = (y2p - y1p) / dx;
        let a = [y1, y1p, 3.0 * r13 - r23, (r23 - 2.0 * r13) / dx];
        let c = Self { x1, a };
        // Interior stationary points: a1 + 2 a2 t + 3 a3 t^2 = 0.
        let (b, qa) = (2.0 * a[2], 3.0 * a[3]);
        let mut dips = false;
        let mut check = |t: f64| {
            if t > 0.0 && t < dx && c.eval(x1 + t) < 0.0 {
                dips = true;
            }
        };
        if qa.abs() > 0.0 {
            let disc = b * b - 4.0 * qa * a[1];
            if disc >= 0.0 {
                let sq = disc.sqrt();
                check((-b + sq) / (2.0 * qa));
                check((-b - sq) / (2.0 * qa));
            }
        } else if b != 0.0 {
            check(-a[1] / b);
        }
        if dips {
            Self { x1, a: [y1, (y2 - y1) / dx, 0.0, 0.0] }
        } else {
            c
        }
    }

    #[inline]
    fn eval(&self, d: f64) -> f64 {
        let t = d - self.x1;
        self.a[0] + t * (self.a[1] + t * (self.a[2] + t * self.a[3]))
    }

    /// Area under the cubic from `x1` to `d`.
    #[inline]
    fn area(&self, d: f64) -> f64 {
        let t = d - self.x1;
        t * (self.a[0] + t * (self.a[1] / 2.0 + t * (self.a[2] / 3.0 + t * self.a[3] / 4.0)))
    }
}

/// Coulomb friction with ATB's low-speed ramp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Full friction coefficient `mu` [-], `>= 0`.
    pub mu: f64,
    /// Sliding speed at which the full coefficient is reached [m/s], `> 0`.
    pub full_speed: f64,
}

impl Friction {
    /// Friction with coefficient `mu` reached at `full_speed` [m/s]. Errors for negative `mu` or a
    /// non-positive `full_speed`.
    pub fn new(mu: f64, full_speed: f64) -> Result<Self> {
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(Error::invalid("friction", "mu", format!("friction coefficient {mu} must be >= 0")));
        }
        if !(full_speed.is_finite() && full_speed > 0.0) {
            return Err(Error::invalid(
                "friction",
                "full_speed",
                format!("full-friction speed {full_speed} m/s must be > 0"),
            ));
        }
        Ok(Self { mu, full_speed })
    }

    /// ATB friction: coefficient `mu`, full at 2 in/s.
    pub fn atb(mu: f64) -> Result<Self> {
        Self::new(mu, ATB_FULL_FRICTION_SPEED)
    }

    /// Effective coefficient at sliding speed `speed` [m/s]: `mu min(speed / full_speed, 1)`.
    #[inline]
    pub fn coefficient(&self, speed: f64) -> f64 {
        self.mu * (speed.abs() / self.full_speed).min(1.0)
    }

    /// Friction force \[N\] on the body whose contact point slides with tangential velocity `v_t`
    /// relative to the other surface [m/s] (any frame; the result is in the same frame), under a
    /// normal force of magnitude `|normal_force|` \[N\]: directed against `v_t`. Zero at `v_t = 0`.
    #[inline]
    pub fn force(&self, normal_force: f64, v_t: &Vector3<f64>) -> Vector3<f64> {
        let speed = v_t.norm();
        if speed == 0.0 {
            return Vector3::zeros();
        }
        // mu * min(speed/vf, 1) * |Fn| * (-v/speed); for speed < vf this is -mu |Fn| v / vf.
        -(self.coefficient(speed) * normal_force.abs() / speed) * v_t
    }
}
