//! ATB joint-torque functions (card E.7): a ball joint's flexure torque tabulated over the flexure
//! angle and its azimuth.
//!
//! ## Angles (ATB's VISPR)
//! With `z_p` and `z_c` the z axes of the parent's and the child's joint frames:
//! * flexure `theta` in `[0, pi]`: the angle between `z_p` and `z_c`;
//! * azimuth `phi` in `[-pi, pi]`: `atan2(y, x)` of `z_c` in the parent joint frame (the direction
//!   the child is bent towards; 0 when `z_c` is along `+-z_p`, where it is undefined).
//!
//! ## Grid
//! `n_theta >= 2` columns at `theta_j = j pi / (n_theta - 1)`, `j = 0 .. n_theta - 1`, and `n_phi >= 1`
//! rows at `phi_i = -pi + 2 pi i / n_phi`; the table is periodic in `phi` (the row after the last
//! is row 0, at `phi = +pi = -pi`).
//!
//! ## Value (ATB's FNTERP)
//! `F(theta, phi)` [N m]: linear in `theta` within the two rows that bracket `phi`, then linear in
//! `phi` between them; a negative result is set to 0. The clipping comes after the interpolation
//! in `phi`, so between two rows with different dead bands the negative band values of one row
//! lower the other row's torque, as in ATB.
//!
//! ## Dead band (ATB's E.7 input routine)
//! The deck writes each row's first value as `theta0`, the edge of a dead band, instead of the torque
//! at `theta = 0` ([`FlexureTable::atb`]). For `theta0 > 0` every node at or below `theta0` is
//! replaced by the straight line through zero at `theta0` and through the first node beyond it:
//! negative values, so that within the row the interpolated torque is `<= 0` (clipped to 0) up to
//! `theta0` and rises linearly from zero after it. A node closer to `theta0` than `1e-6` of the node
//! spacing counts as on it. The deck's values at the replaced nodes (other than the first) must be
//! `<= 0` and the first node beyond `theta0` must be `> 0` (ATB stops otherwise: "inconsistent value of
//! THETA0"). `theta0 = 0` means no dead band and a zero torque at `theta = 0`.
//!
//! ## Polynomial rows (ATB's negative NTHETA)
//! [`FlexurePolynomials`]: each row `i` holds an edge `theta0_i` and coefficients `c_1 .. c_N`
//! (`N = -NTHETA - 1`); in the row `G_i(theta) = sum_n c_n (theta - theta0_i)^n` for `theta >=
//! theta0_i` (angles in rad), 0 below; then linear in `phi` between the two bracketing rows and
//! clipped at 0, as for the tables (ATB's FNTERP).
//!
//! ## Pin joints (ATB's VISPR)
//! ATB evaluates a pin joint's function as a ball joint's flexure: `theta` is the angle between the
//! z axes, `|alpha|` for a rotation `alpha` about the pin (y) axis, and the azimuth is 0 for `alpha >
//! 0` (the child's z axis towards the parent's +x) and `+-pi` for `alpha < 0`.
//!
//! ## Direction and sign (ATB's VISPR)
//! The torque on the child is `-F(theta, phi) b`, with `b` the unit vector along `z_p x z_c` (the
//! bending axis, the gradient of `theta` with respect to a small rotation of the child): it reduces
//! `theta`. The parent gets `+F b`, which also reduces `theta`. At `theta = 0` or `pi` the axis is
//! undefined and the torque is zero (as in ATB). The torque has no rate dependence, hysteresis or
//! joint-stop event; viscous and Coulomb damping (card B.5) and the torsion spring still apply.
//!
//! ## Not conservative
//! A potential `V(theta, phi)` whose torque acts along `b` only would need `dV/dtheta = F` and
//! `dV/dphi = 0` (a `phi` derivative would give a torque component about the azimuthal direction),
//! so `F` could not depend on `phi`. A table whose rows differ is therefore not a gradient field: it
//! does net work round a closed loop of bending directions (bend at one azimuth, swing to another,
//! return at a smaller angle). No elastic energy is stored for it; the energy balance
//! ([`crate::engine::energy`]) leaves it out.

use std::f64::consts::{PI, TAU};

use crate::{Error, Result};

const SRC: &str = "joint-torque function";

/// A node closer to a dead-band edge than this fraction of the node spacing counts as on the edge.
const ON_EDGE: f64 = 1e-6;

/// A flexure torque table `F(theta, phi)` with its nodes already in their final (dead-band filled)
/// form; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexureTable {
    n_theta: usize,
    n_phi: usize,
    /// Node values [N m], row (azimuth) major: `nodes[i * n_theta + j] = F(theta_j, phi_i)`.
    nodes: Vec<f64>,
}

impl FlexureTable {
    /// From node values: `rows[i][j]` = `F(theta_j, phi_i)` [N m] (any sign: negative values form a
    /// dead band). Errors for no rows, fewer than 2 values per row, rows of different lengths or
    /// non-finite values; the field named is `rows[i]` or `rows[i][j]`.
    pub fn from_nodes(rows: &[Vec<f64>]) -> Result<Self> {
        let Some(first) = rows.first() else {
            return Err(Error::invalid(SRC, "rows", "no rows: at least one azimuth is needed"));
        };
        let n_theta = first.len();
        if n_theta < 2 {
            return Err(Error::invalid(
                SRC,
                "rows[0]",
                format!("{n_theta} value(s): at least 2 flexure angles (0 and 180 deg) are needed"),
            ));
        }
        for (i, r) in rows.iter().enumerate() {
            if r.len() != n_theta {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}]"),
                    format!("{} values, expected {n_theta} like row 0", r.len()),
                ));
            }
            if let Some(j) = r.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}][{j}]"),
                    format!("value {} is not finite", r[j]),
                ));
            }
        }
        Ok(Self { n_theta, n_phi: rows.len(), nodes: rows.concat() })
    }

    /// ATB's E.7 reading of a table: row `i` (azimuth `phi_i`) has its dead-band edge
    /// `dead_band_rad[i]` (`theta0` \[rad\], 0 = none) and `torque_n_m[i]`, the torque [N m] at
    /// `theta_1 .. theta_{n-1}` (the deck row without its first value). Nodes at or below `theta0`
    /// are replaced as the module documentation says. Errors (field `rows[i]`,
    /// `rows[i].dead_band` or `rows[i].torque[k]`, `k` indexing `torque_n_m[i]`): row counts that
    /// differ, a row length that differs from row 0, non-finite values, `theta0 < 0` or with no node
    /// beyond it, a non-positive value at the first node beyond `theta0`, a positive value at a node
    /// inside the dead band.
    pub fn atb(dead_band_rad: &[f64], torque_n_m: &[Vec<f64>]) -> Result<Self> {
        if dead_band_rad.len() != torque_n_m.len() {
            return Err(Error::invalid(
                SRC,
                "rows",
                format!(
                    "{} dead-band edges for {} torque rows: one each per azimuth",
                    dead_band_rad.len(),
                    torque_n_m.len()
                ),
            ));
        }
        let mut rows = Vec::with_capacity(torque_n_m.len());
        for (i, (&theta0, torque)) in dead_band_rad.iter().zip(torque_n_m).enumerate() {
            if torque.len() != torque_n_m[0].len() {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}].torque"),
                    format!("{} values, expected {} like row 0", torque.len(), torque_n_m[0].len()),
                ));
            }
            if let Some(k) = torque.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}].torque[{k}]"),
                    format!("value {} is not finite", torque[k]),
                ));
            }
            let mut row = Vec::with_capacity(torque.len() + 1);
            row.push(0.0);
            row.extend_from_slice(torque);
            fill_dead_band(&mut row, theta0)
                .map_err(|(field, msg)| Error::invalid(SRC, format!("rows[{i}]{field}"), msg))?;
            rows.push(row);
        }
        Self::from_nodes(&rows)
    }

    /// Number of flexure angles (columns), `>= 2`.
    pub fn n_theta(&self) -> usize {
        self.n_theta
    }

    /// Number of azimuths (rows), `>= 1`.
    pub fn n_phi(&self) -> usize {
        self.n_phi
    }

    /// Flexure angle of column `j` \[rad\]: `j pi / (n_theta - 1)`.
    pub fn theta_node(&self, j: usize) -> f64 {
        j as f64 * PI / (self.n_theta - 1) as f64
    }

    /// Azimuth of row `i` \[rad\]: `-pi + 2 pi i / n_phi`.
    pub fn phi_node(&self, i: usize) -> f64 {
        -PI + i as f64 * TAU / self.n_phi as f64
    }

    /// Node value `F(theta_j, phi_i)` [N m] as used by the interpolation (after the dead-band fill);
    /// `None` outside the table.
    pub fn node(&self, i: usize, j: usize) -> Option<f64> {
        (i < self.n_phi && j < self.n_theta).then(|| self.nodes[i * self.n_theta + j])
    }

    /// Torque magnitude `F(theta, phi) >= 0` [N m] at flexure `theta` \[rad\] (clamped to `[0, pi]`) and
    /// azimuth `phi` \[rad\] (any value: the table is periodic in `phi`). No allocation.
    #[inline]
    pub fn magnitude(&self, theta: f64, phi: f64) -> f64 {
        let x = theta.clamp(0.0, PI) / PI * (self.n_theta - 1) as f64;
        let j = (x.floor() as usize).min(self.n_theta - 2);
        let rt = x - j as f64;
        let (i0, i1, rp) = bracket_phi(phi, self.n_phi);
        let in_row = |i: usize| {
            let r = &self.nodes[i * self.n_theta + j..];
            (1.0 - rt) * r[0] + rt * r[1]
        };
        ((1.0 - rp) * in_row(i0) + rp * in_row(i1)).max(0.0)
    }
}

/// ATB polynomial rows, see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexurePolynomials {
    /// Row edges `theta0_i` [rad].
    theta0: Vec<f64>,
    /// Row coefficients `c_1 .. c_N` [N m / rad^n].
    coefficients: Vec<Vec<f64>>,
}

impl FlexurePolynomials {
    /// From `theta0_rad[i]` and `coefficients_n_m[i]` (`c_1 .. c_N`, N m / rad^n) per azimuth row.
    /// Errors (field `rows[i]...`) for no rows, counts that differ, rows without a coefficient or of
    /// another length than row 0, non-finite values, a negative `theta0`.
    pub fn new(theta0_rad: &[f64], coefficients_n_m: &[Vec<f64>]) -> Result<Self> {
        if theta0_rad.is_empty() || theta0_rad.len() != coefficients_n_m.len() {
            return Err(Error::invalid(
                SRC,
                "rows",
                format!(
                    "{} edges for {} coefficient rows: one each per azimuth, at least one",
                    theta0_rad.len(),
                    coefficients_n_m.len()
                ),
            ));
        }
        for (i, (t0, c)) in theta0_rad.iter().zip(coefficients_n_m).enumerate() {
            if !(t0.is_finite() && *t0 >= 0.0) {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}].dead_band"),
                    format!("edge {} deg must be finite and >= 0", t0.to_degrees()),
                ));
            }
            if c.is_empty() || c.len() != coefficients_n_m[0].len() {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}].polynomial"),
                    format!(
                        "{} coefficients, expected {} like row 0 (at least 1)",
                        c.len(),
                        coefficients_n_m[0].len()
                    ),
                ));
            }
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    SRC,
                    format!("rows[{i}].polynomial[{k}]"),
                    format!("value {} is not finite", c[k]),
                ));
            }
        }
        Ok(Self { theta0: theta0_rad.to_vec(), coefficients: coefficients_n_m.to_vec() })
    }

    fn row(&self, i: usize, theta: f64) -> f64 {
        let x = theta - self.theta0[i];
        if x < 0.0 {
            return 0.0;
        }
        self.coefficients[i].iter().rev().fold(0.0, |g, c| x * (c + g))
    }

    /// Torque magnitude `F(theta, phi) >= 0` [N m]; as [`FlexureTable::magnitude`].
    #[inline]
    pub fn magnitude(&self, theta: f64, phi: f64) -> f64 {
        let n_phi = self.theta0.len();
        let (i0, i1, rp) = bracket_phi(phi, n_phi);
        let theta = theta.clamp(0.0, PI);
        ((1.0 - rp) * self.row(i0, theta) + rp * self.row(i1, theta)).max(0.0)
    }
}

/// The two azimuth rows bracketing `phi` (periodic) and the weight of the second.
#[inline]
fn bracket_phi(phi: f64, n_phi: usize) -> (usize, usize, f64) {
    let u = (phi + PI) / TAU * n_phi as f64;
    let lo = u.floor();
    let i0 = (lo as i64).rem_euclid(n_phi as i64) as usize;
    (i0, (i0 + 1) % n_phi, u - lo)
}

/// A joint-torque function: a table or polynomial rows.
#[derive(Debug, Clone, PartialEq)]
pub enum FlexureFunction {
    /// Tabulated rows (NTHETA > 0).
    Table(FlexureTable),
    /// Polynomial rows (NTHETA < 0).
    Polynomials(FlexurePolynomials),
}

impl FlexureFunction {
    /// Torque magnitude `F(theta, phi) >= 0` [N m].
    #[inline]
    pub fn magnitude(&self, theta: f64, phi: f64) -> f64 {
        match self {
            FlexureFunction::Table(t) => t.magnitude(theta, phi),
            FlexureFunction::Polynomials(p) => p.magnitude(theta, phi),
        }
    }

    /// The torque magnitude for a pin joint at angle `alpha` \[rad\] about its axis (see the module
    /// documentation): `F(|alpha|, 0)` for `alpha >= 0`, `F(|alpha|, -pi)` below.
    #[inline]
    pub fn pin_magnitude(&self, alpha: f64) -> f64 {
        self.magnitude(alpha.abs(), if alpha >= 0.0 { 0.0 } else { -PI })
    }
}

/// Replace the nodes of `row` (node 0 at `theta = 0`, spacing `pi / (len - 1)`) at or below
/// `theta0` [rad] by the line through zero at `theta0` and the first node beyond it. Errors as
/// `(field suffix, message)`.
fn fill_dead_band(row: &mut [f64], theta0: f64) -> std::result::Result<(), (String, String)> {
    let deg = theta0.to_degrees();
    if !(theta0.is_finite() && theta0 >= 0.0) {
        return Err((".dead_band".into(), format!("dead-band edge {deg} deg must be finite and >= 0")));
    }
    if theta0 == 0.0 || row.len() < 2 {
        return Ok(());
    }
    let step = PI / (row.len() - 1) as f64;
    // first node strictly beyond the edge
    let beyond = (theta0 / step + ON_EDGE).floor() as usize + 1;
    if beyond >= row.len() {
        return Err((
            ".dead_band".into(),
            format!("dead-band edge {deg} deg leaves no table node beyond it (the last is at 180 deg)"),
        ));
    }
    let f_beyond = row[beyond];
    if f_beyond <= 0.0 {
        return Err((
            format!(".torque[{}]", beyond - 1),
            format!(
                "{f_beyond} N m at {:.4} deg, the first node beyond the dead-band edge {deg} deg, must be > 0",
                (beyond as f64 * step).to_degrees()
            ),
        ));
    }
    let slope = f_beyond / (beyond as f64 * step - theta0);
    for (j, v) in row.iter_mut().enumerate().take(beyond) {
        if j > 0 && *v > 0.0 {
            return Err((
                format!(".torque[{}]", j - 1),
                format!(
                    "{v} N m at {:.4} deg lies inside the dead band (up to {deg} deg), where the deck must hold 0 (or a negative value)",
                    (j as f64 * step).to_degrees()
                ),
            ));
        }
        *v = slope * (j as f64 * step - theta0);
    }
    Ok(())
}
