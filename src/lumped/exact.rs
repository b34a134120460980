//! Exact propagation of the damped linear oscillator
//! `x'' + c x' + w2 x = u0 + u1 tau` over an interval, for any damping (under-, critically or
//! over-damped), with the forcing affine in the local time `tau`.
//!
//! Hand-written because no crate offers the closed-form 2x2 matrix exponential with affine forcing
//! that makes the lumped solution exact for a piecewise-linear (first-order hold) input; a generic ODE
//! crate would add truncation error and cost.

/// One linear regime of the oscillator: `x'' + c x' + w2 x = forcing`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    /// Damping per unit mass `b/m` [1/s] (= 2 zeta w0).
    pub c: f64,
    /// Stiffness per unit mass `k/m` [1/s^2] (= w0^2), must be > 0.
    pub w2: f64,
}

/// The 2x2 state-transition matrix `exp(M tau)` of `M = [[0, 1], [-w2, -c]]`, row-major.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Elements `[[e00, e01], [e10, e11]]`.
    pub e: [[f64; 2]; 2],
}

/// `cosh(sqrt(x))` and `sinh(sqrt(x))/sqrt(x)` for any real `x` (for x < 0 these are `cos(sqrt(-x))`
/// and `sin(sqrt(-x))/sqrt(-x)`); a power series near 0 keeps full precision through critical damping.
fn ch_sh(x: f64) -> (f64, f64) {
    if x.abs() < 1e-2 {
        // Taylor series: sum x^n/(2n)! and sum x^n/(2n+1)!; 8 terms reach < 1e-30 for |x| < 1e-2.
        let mut c = 0.0;
        let mut s = 0.0;
        let mut term_c = 1.0; // x^n/(2n)!
        let mut term_s = 1.0; // x^n/(2n+1)!
        for n in 0..8 {
            c += term_c;
            s += term_s;
            let nn = n as f64;
            term_c *= x / ((2.0 * nn + 1.0) * (2.0 * nn + 2.0));
            term_s *= x / ((2.0 * nn + 2.0) * (2.0 * nn + 3.0));
        }
        (c, s)
    } else if x > 0.0 {
        let r = x.sqrt();
        (r.cosh(), r.sinh() / r)
    } else {
        let r = (-x).sqrt();
        (r.cos(), r.sin() / r)
    }
}

impl Oscillator {
    /// `exp(M tau)`, exact for every damping level.
    pub fn transition(&self, tau: f64) -> Transition {
        // exp(M t) = e^{s t} [ C I + S (M - s I) ], s = -c/2, q^2 = c^2/4 - w2,
        // C = cosh(q t), S = sinh(q t)/q (trigonometric when q^2 < 0).
        let s = -0.5 * self.c;
        let q2 = 0.25 * self.c * self.c - self.w2;
        let (ch, sh_over) = ch_sh(q2 * tau * tau);
        let sh = sh_over * tau;
        let ex = (s * tau).exp();
        Transition {
            e: [
                [ex * (ch + sh * 0.5 * self.c), ex * sh],
                [ex * (-self.w2 * sh), ex * (ch - sh * 0.5 * self.c)],
            ],
        }
    }

    /// Particular solution `x_p(tau) = alpha + beta tau` of `x'' + c x' + w2 x = u0 + u1 tau`.
    #[inline]
    pub fn particular(&self, u0: f64, u1: f64) -> (f64, f64) {
        let inv = 1.0 / self.w2;
        let beta = u1 * inv;
        let alpha = (u0 - self.c * beta) * inv;
        (alpha, beta)
    }

    /// State `(x, v)` at local time `tau` from `(x0, v0)` at 0 under forcing `u0 + u1 tau`,
    /// using a precomputed `tr = self.transition(tau)`.
    #[inline]
    pub fn advance(&self, tr: &Transition, tau: f64, x0: f64, v0: f64, u0: f64, u1: f64) -> (f64, f64) {
        let (alpha, beta) = self.particular(u0, u1);
        let y0 = x0 - alpha;
        let y1 = v0 - beta;
        let e = &tr.e;
        (e[0][0] * y0 + e[0][1] * y1 + alpha + beta * tau, e[1][0] * y0 + e[1][1] * y1 + beta)
    }

    /// State at local time `tau` (computes the transition matrix).
    pub fn state_at(&self, tau: f64, x0: f64, v0: f64, u0: f64, u1: f64) -> (f64, f64) {
        let tr = self.transition(tau);
        self.advance(&tr, tau, x0, v0, u0, u1)
    }
}
