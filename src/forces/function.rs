//! ATB force-deflection functions (E.1-E.4 cards; the solver's `EVALFD`).
//!
//! A [`ForceFunction`] maps an abscissa `x` (a deflection \[m\], a strain [-], a deflection rate [m/s],
//! ... depending on where it is used) to an ordinate `y` (a force \[N\], or a dimensionless factor such
//! as R, G or a rate multiplier). Three forms, as in ATB:
//!
//! * **constant**: `y = c` everywhere (ATB D1 = 0);
//! * **polynomial**: `y = c0 + c1 x + ... + c5 x^5` on `[x_min, x_max]` (ATB D1 > 0, valid for
//!   D0 < D < |D1|), held at its end values outside that range;
//! * **table**: points `(x_i, y_i)` with strictly ascending `x`, linear interpolation between them,
//!   held at the end values outside the table (ATB D1 < 0).
//!
//! "Held at its last value beyond its range" is the ATB rule (NOTES §2, confirmed in `EVALFD_TABLE`,
//! which returns the last ordinate past the last abscissa).
//!
//! Two ways to evaluate:
//! * [`ForceFunction::eval`]: the plain function of `x` on the whole real line (used for functions of a
//!   rate, which may be negative, and for R/G factors);
//! * [`ForceFunction::of_deflection`]: a force-deflection function, 0 for `x <= 0`. For a table whose
//!   first abscissa is positive, the force rises linearly from the origin `(0, 0)` to the first point
//!   instead of jumping to the first ordinate (egress's choice: ATB's `EVALFD_TABLE` extrapolates the
//!   first segment below the first point, which can go negative). Polynomials are evaluated at
//!   `max(x_min, 0) ..= x_max` and held outside.
//!
//! Evaluation never allocates; the only allocation is the table built once by [`ForceFunction::table`].

use crate::spec::seat::Form;
use crate::{Error, Result};

const SRC: &str = "force function";

/// An ATB function `y(x)` in the engine: [`Form`] with six coefficients and a table of two boxed
/// columns; see the module documentation for the forms and units. Build one with
/// [`ForceFunction::constant`], [`ForceFunction::polynomial`] or [`ForceFunction::table`], which
/// check that every value is finite, the validity range is not empty and a table has at least two
/// points with `x` strictly ascending.
pub type ForceFunction = Form<[f64; 6], XyTable>;

/// A piecewise-linear table: at least two points, `x` strictly ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct XyTable {
    /// Abscissae (unit of `x`), strictly ascending.
    pub x: Box<[f64]>,
    /// Ordinates (unit of `y`).
    pub y: Box<[f64]>,
}

impl ForceFunction {
    /// A constant function. Errors if `value` is not finite.
    pub fn constant(value: f64) -> Result<Self> {
        if !value.is_finite() {
            return Err(Error::invalid(SRC, "constant", format!("value {value} is not finite")));
        }
        Ok(ForceFunction::Constant(value))
    }

    /// A polynomial `c0 + c1 x + ... + c5 x^5` valid on `[x_min, x_max]`. Errors if a coefficient is
    /// not finite or if `x_max <= x_min`.
    pub fn polynomial(coeffs: [f64; 6], x_min: f64, x_max: f64) -> Result<Self> {
        if let Some(k) = coeffs.iter().position(|c| !c.is_finite()) {
            return Err(Error::invalid(SRC, format!("polynomial.c{k}"), "coefficient is not finite"));
        }
        if !(x_min.is_finite() && x_max.is_finite() && x_max > x_min) {
            return Err(Error::invalid(
                SRC,
                "polynomial.x_max",
                format!("validity range [{x_min}, {x_max}] is empty or not finite"),
            ));
        }
        Ok(ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max })
    }

    /// A table of `(x, y)` points. Errors unless there are at least two points, every value is finite
    /// and `x` is strictly ascending.
    pub fn table(points: &[(f64, f64)]) -> Result<Self> {
        if points.len() < 2 {
            return Err(Error::invalid(
                SRC,
                "table",
                format!("needs at least 2 points, got {}", points.len()),
            ));
        }
        for (i, &(x, y)) in points.iter().enumerate() {
            if !(x.is_finite() && y.is_finite()) {
                return Err(Error::invalid(
                    SRC,
                    format!("table[{i}]"),
                    format!("point ({x}, {y}) is not finite"),
                ));
            }
            if i > 0 && x <= points[i - 1].0 {
                return Err(Error::invalid(
                    SRC,
                    format!("table[{i}].x"),
                    format!("abscissa {x} is not greater than the previous one {}", points[i - 1].0),
                ));
            }
        }
        Ok(ForceFunction::Table(XyTable {
            x: points.iter().map(|p| p.0).collect(),
            y: points.iter().map(|p| p.1).collect(),
        }))
    }

    /// The same function with its abscissa expressed in `x_unit` and ordinate in `y_unit` converted to
    /// the base unit: a function given in (in, lbf) becomes one in (m, N) with
    /// `rescaled(units::INCH, units::LBF)`; a force-strain function in lbf uses `rescaled(1.0, units::LBF)`.
    /// Errors unless both units are finite and positive.
    pub fn rescaled(&self, x_unit: f64, y_unit: f64) -> Result<Self> {
        if !(x_unit.is_finite() && x_unit > 0.0 && y_unit.is_finite() && y_unit > 0.0) {
            return Err(Error::invalid(
                SRC,
                "units",
                format!("units must be positive, got x {x_unit}, y {y_unit}"),
            ));
        }
        Ok(match self {
            ForceFunction::Constant(v) => ForceFunction::Constant(v * y_unit),
            ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max } => {
                let mut c = *coeffs;
                for (k, ck) in c.iter_mut().enumerate() {
                    *ck *= y_unit / x_unit.powi(k as i32);
                }
                ForceFunction::Polynomial { coefficients: c, x_min: x_min * x_unit, x_max: x_max * x_unit }
            }
            ForceFunction::Table(XyTable { x, y }) => ForceFunction::Table(XyTable {
                x: x.iter().map(|v| v * x_unit).collect(),
                y: y.iter().map(|v| v * y_unit).collect(),
            }),
        })
    }

    /// Upper end of the defined range (unit of `x`): the last abscissa of a table, `x_max` of a
    /// polynomial, `+inf` for a constant. ATB uses it as the range of an inertial spike.
    pub fn x_end(&self) -> f64 {
        match self {
            ForceFunction::Constant(_) => f64::INFINITY,
            ForceFunction::Polynomial { x_max, .. } => *x_max,
            ForceFunction::Table(XyTable { x, .. }) => x[x.len() - 1],
        }
    }

    /// Smallest and largest ordinate the function can take (unit of `y`). Exact for constants and
    /// tables; for polynomials taken from the end values and the interior stationary points.
    pub fn value_bounds(&self) -> (f64, f64) {
        match self {
            ForceFunction::Constant(v) => (*v, *v),
            ForceFunction::Table(XyTable { y, .. }) => {
                y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)))
            }
            ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max } => {
                // Dense sampling is enough for a degree-5 polynomial used as a validity check.
                let n = 512;
                (0..=n).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), i| {
                    let x = x_min + (x_max - x_min) * i as f64 / n as f64;
                    let v = poly(coeffs, x);
                    (lo.min(v), hi.max(v))
                })
            }
        }
    }

    /// The function at `x`, held at its end values outside its range (unit of `y`).
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        match self {
            ForceFunction::Constant(v) => *v,
            ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max } => {
                poly(coeffs, x.clamp(*x_min, *x_max))
            }
            ForceFunction::Table(XyTable { x: xs, y: ys }) => {
                let n = xs.len();
                if x <= xs[0] {
                    return ys[0];
                }
                if x >= xs[n - 1] {
                    return ys[n - 1];
                }
                let i = segment(xs, x);
                let t = (x - xs[i]) / (xs[i + 1] - xs[i]);
                ys[i] + t * (ys[i + 1] - ys[i])
            }
        }
    }

    /// The function used as a force-deflection function at deflection `d`: 0 for `d <= 0`, otherwise
    /// [`eval`](Self::eval), except that a table starting at a positive abscissa is joined linearly to
    /// the origin and a polynomial is held at `max(x_min, 0)` below it (unit of `y`).
    #[inline]
    pub fn of_deflection(&self, d: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        match self {
            ForceFunction::Table(XyTable { x, y }) if d < x[0] => y[0] * d / x[0],
            _ => self.eval(d),
        }
    }

    /// Slope `d y / d x` of [`of_deflection`](Self::of_deflection) at `d > 0`, taken from the left at
    /// table breakpoints (as ATB's table derivative does); 0 where the function is held.
    pub fn slope_of_deflection(&self, d: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        match self {
            ForceFunction::Constant(_) => 0.0,
            ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max } => {
                if d <= x_min.max(0.0) || d > *x_max {
                    0.0
                } else {
                    (1..6).rev().fold(0.0, |acc, k| acc * d + k as f64 * coeffs[k])
                }
            }
            ForceFunction::Table(XyTable { x, y }) => {
                let n = x.len();
                if d <= x[0] {
                    y[0] / x[0]
                } else if d > x[n - 1] {
                    0.0
                } else {
                    // Segment with x[i] < d <= x[i+1].
                    let i = segment(x, d).min(n - 2);
                    let i = if d == x[i] && i > 0 { i - 1 } else { i };
                    (y[i + 1] - y[i]) / (x[i + 1] - x[i])
                }
            }
        }
    }

    /// Integral of [`of_deflection`](Self::of_deflection) from 0 to `d` (unit of `y` times unit of
    /// `x`; for a force-deflection function in (m, N), the loading energy \[J\]). 0 for `d <= 0`.
    pub fn energy(&self, d: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        match self {
            ForceFunction::Constant(v) => v * d,
            ForceFunction::Polynomial { coefficients: coeffs, x_min, x_max } => {
                let lo = x_min.max(0.0);
                let below = poly(coeffs, lo) * d.min(lo);
                let hi = d.min(*x_max);
                let inside =
                    if hi > lo { poly_integral(coeffs, hi) - poly_integral(coeffs, lo) } else { 0.0 };
                let above = if d > *x_max { poly(coeffs, *x_max) * (d - x_max) } else { 0.0 };
                below + inside + above
            }
            ForceFunction::Table(XyTable { x, y }) => {
                let n = x.len();
                if d <= x[0] {
                    return 0.5 * y[0] * d * d / x[0];
                }
                let mut e = if x[0] > 0.0 { 0.5 * y[0] * x[0] } else { 0.0 };
                let lerp = |i: usize, v: f64| y[i] + (v - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i]);
                for i in 0..n - 1 {
                    // Only the part of the segment right of the origin counts.
                    let a = x[i].max(0.0);
                    if x[i + 1] <= 0.0 {
                        continue;
                    }
                    if d <= a {
                        break;
                    }
                    let b = d.min(x[i + 1]);
                    e += 0.5 * (lerp(i, a) + lerp(i, b)) * (b - a);
                }
                if d > x[n - 1] {
                    e += y[n - 1] * (d - x[n - 1]);
                }
                e
            }
        }
    }
}

/// Index `i` of the table segment `[x[i], x[i+1]]` holding `v` (`x[0] < v < x[n-1]`), by bisection.
#[inline]
fn segment(x: &[f64], v: f64) -> usize {
    // partition_point gives the first index with x > v; the segment starts one before it.
    x.partition_point(|&xi| xi <= v).saturating_sub(1).min(x.len() - 2)
}

#[inline]
fn poly(c: &[f64; 6], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

#[inline]
fn poly_integral(c: &[f64; 6], x: f64) -> f64 {
    (0..6).rev().fold(0.0, |acc, k| acc * x + c[k] / (k as f64 + 1.0)) * x
}
