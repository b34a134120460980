//! The occupant's joint-torque functions (ATB cards E.7): tabulated or polynomial rows over the
//! flexure angle, one per azimuth, converted to SI.

use super::ctx::Ctx;
use crate::forces::joint_function::{FlexureFunction, FlexurePolynomials, FlexureTable};
use crate::model::body::TorqueFunction;
use crate::spec::occupant::TorqueFunctionSpec;
use crate::units::{DEG, LBF_IN};
use crate::{Error, Result};

/// A joint-torque function (cards E.7) -> its SI table (dead bands filled in, as ATB reads the deck).
pub(super) fn torque_function(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<TorqueFunction> {
    if t.d.iter().any(|d| *d != 0.0) {
        return Err(ctx.err(
            format!("{path}d"),
            format!("{:?}: card E.7.b values other than 0 are not supported (ATB V.3 reads and ignores them; their meaning is undefined)", t.d),
        ));
    }
    if t.n_theta < 0 {
        return polynomial_torque_function(ctx, path, t);
    }
    if t.n_theta < 2 {
        return Err(ctx.err(
            format!("{path}n_theta"),
            format!("{}: at least 2 flexure angles (0 and 180 deg) are needed", t.n_theta),
        ));
    }
    torque_rows(ctx, path, t)?;
    let n_theta = t.n_theta as usize;
    let mut dead_band = Vec::with_capacity(t.n_phi);
    let mut torque = Vec::with_capacity(t.n_phi);
    let mut names = Vec::with_capacity(t.n_phi);
    for (i, r) in t.rows.iter().enumerate() {
        let row = format!("{path}rows[{i}].");
        if r.polynomial_lb_in_per_rad_n.is_some() || r.polynomial_n_m_per_rad_n.is_some() {
            return Err(ctx.err(
                format!("{row}polynomial_lb_in_per_rad_n"),
                "a tabulated row (NTHETA > 0) has no polynomial coefficients",
            ));
        }
        let theta0 =
            ctx.pick(&row, ("dead_band_deg", r.dead_band_deg), DEG, ("dead_band_rad", r.dead_band_rad))?;
        let (values, torque_field) =
            pick_row(ctx, &row, ("torque_lb_in", &r.torque_lb_in), ("torque_n_m", &r.torque_n_m))?;
        if values.len() != n_theta - 1 {
            let angles: Vec<String> =
                (1..n_theta).map(|j| format!("{}", 180.0 * j as f64 / (n_theta - 1) as f64)).collect();
            return Err(ctx.err(
                format!("{row}{torque_field}"),
                format!(
                    "{} values, expected n_theta - 1 = {} (theta = {} deg)",
                    values.len(),
                    n_theta - 1,
                    angles.join(", ")
                ),
            ));
        }
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(ctx.err(format!("{row}{torque_field}[{k}]"), "must be finite"));
        }
        dead_band.push(theta0.si);
        torque.push(values);
        names.push((theta0.field, format!("{row}{torque_field}")));
    }
    // the table's own checks (dead-band consistency) name `rows[i].dead_band` / `rows[i].torque[k]`
    let table = FlexureTable::atb(&dead_band, &torque).map_err(|e| match e {
        Error::Invalid { field, msg, .. } => {
            let named = names.iter().enumerate().find_map(|(i, (d, q))| {
                let rest = field.strip_prefix(&format!("rows[{i}]."))?;
                Some(match rest.strip_prefix("torque") {
                    Some(index) => format!("{q}{index}"),
                    None => d.clone(),
                })
            });
            ctx.err(
                named.unwrap_or_else(|| format!("{path}{field}")),
                format!("{msg} (values converted to SI)"),
            )
        }
        e => e,
    })?;
    Ok(TorqueFunction { id: t.id, name: t.name.clone(), table: FlexureFunction::Table(table) })
}

/// A row's values in lbf in (converted to SI) or SI: exactly one given; returns them and the field.
fn pick_row<'a>(
    ctx: &Ctx,
    row: &str,
    us: (&'a str, &Option<Vec<f64>>),
    si: (&'a str, &Option<Vec<f64>>),
) -> Result<(Vec<f64>, &'a str)> {
    match (us.1, si.1) {
        (Some(v), None) => Ok((v.iter().map(|x| x * LBF_IN).collect(), us.0)),
        (None, Some(v)) => Ok((v.clone(), si.0)),
        (Some(_), Some(_)) => {
            Err(ctx.err(format!("{row}{}", us.0), format!("give `{}` or `{}`, not both", us.0, si.0)))
        }
        (None, None) => {
            Err(ctx.err(format!("{row}{}", si.0), format!("missing: give `{}` or `{}`", us.0, si.0)))
        }
    }
}

/// Rows and azimuths of a torque function: as many rows as `n_phi`, each at its azimuth.
fn torque_rows(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<()> {
    if t.n_phi == 0 {
        return Err(ctx.err(format!("{path}n_phi"), "0: at least 1 azimuth is needed"));
    }
    if t.rows.len() != t.n_phi {
        return Err(ctx.err(
            format!("{path}rows"),
            format!("{} rows, expected n_phi = {} (one per azimuth)", t.rows.len(), t.n_phi),
        ));
    }
    for (i, r) in t.rows.iter().enumerate() {
        let phi = -180.0 + 360.0 * i as f64 / t.n_phi as f64;
        if !((r.phi_deg - phi).abs() <= 1e-9) {
            return Err(ctx.err(
                format!("{path}rows[{i}].phi_deg"),
                format!("{} deg, but row {i} of {} lies at azimuth {phi} deg", r.phi_deg, t.n_phi),
            ));
        }
    }
    Ok(())
}

/// A joint-torque function with polynomial rows (NTHETA <= -2).
fn polynomial_torque_function(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<TorqueFunction> {
    if t.n_theta > -2 {
        return Err(ctx.err(
            format!("{path}n_theta"),
            format!("{}: polynomial rows need NTHETA <= -2 (at least one coefficient)", t.n_theta),
        ));
    }
    torque_rows(ctx, path, t)?;
    let n = (-t.n_theta - 1) as usize;
    let (mut theta0, mut coefficients) = (Vec::with_capacity(t.n_phi), Vec::with_capacity(t.n_phi));
    for (i, r) in t.rows.iter().enumerate() {
        let row = format!("{path}rows[{i}].");
        if r.torque_lb_in.is_some() || r.torque_n_m.is_some() {
            return Err(ctx.err(
                format!("{row}torque_lb_in"),
                "a polynomial row (NTHETA < 0) has no torque values: give `polynomial_lb_in_per_rad_n`",
            ));
        }
        let t0 =
            ctx.pick(&row, ("dead_band_deg", r.dead_band_deg), DEG, ("dead_band_rad", r.dead_band_rad))?;
        let (c, field) = pick_row(
            ctx,
            &row,
            ("polynomial_lb_in_per_rad_n", &r.polynomial_lb_in_per_rad_n),
            ("polynomial_n_m_per_rad_n", &r.polynomial_n_m_per_rad_n),
        )?;
        if c.len() != n {
            return Err(ctx.err(
                format!("{row}{field}"),
                format!("{} coefficients, expected -NTHETA - 1 = {n}", c.len()),
            ));
        }
        theta0.push(t0.si);
        coefficients.push(c);
    }
    let table = FlexurePolynomials::new(&theta0, &coefficients).map_err(|e| match e {
        Error::Invalid { field, msg, .. } => {
            ctx.err(format!("{path}{field}"), format!("{msg} (values converted to SI)"))
        }
        e => e,
    })?;
    Ok(TorqueFunction { id: t.id, name: t.name.clone(), table: FlexureFunction::Polynomials(table) })
}
