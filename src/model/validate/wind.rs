//! Windblast (ATB cards E.6 and F.7): pressure functions (velocity or table mode) and the segments
//! they load, with their planes, drag and blockers.

use std::collections::HashMap;

use nalgebra::Vector3;

use super::ctx::Ctx;
use super::seat::seat_segment;
use crate::model::body::{PressureTable, VelocityPressure, Wind, WindAllocation, WindPressure};
use crate::spec::choice::WindMethod;
use crate::spec::seat::{PressureTableSpec, VelocityPressureSpec, WindLaw, WindSpec};
use crate::units::{INCH, LBF};
use crate::Result;

/// Time rows: at least one, finite, strictly increasing times.
fn time_rows<const N: usize>(ctx: &Ctx, field: &str, rows: &[[f64; N]]) -> Result<()> {
    if rows.is_empty() {
        return Err(ctx.err(field, "need at least one row"));
    }
    for (k, r) in rows.iter().enumerate() {
        ctx.finite(format!("{field}[{k}]"), r)?;
        if k > 0 && r[0] <= rows[k - 1][0] {
            return Err(ctx.err(
                format!("{field}[{k}]"),
                format!("time must increase strictly: t = {} s after {} s", r[0], rows[k - 1][0]),
            ));
        }
    }
    Ok(())
}

pub(super) fn wind(
    ctx: &Ctx,
    w: &WindSpec,
    seat: &str,
    plane_ids: &HashMap<u32, usize>,
    ellipsoid_ref: &dyn Fn(String, Option<u32>, &str) -> Result<Option<usize>>,
) -> Result<Wind> {
    let mut ids = HashMap::new();
    let mut pressures = Vec::with_capacity(w.pressures.len());
    for (i, p) in w.pressures.iter().enumerate() {
        let path = format!("wind.pressures[{i}].");
        if ids.insert(p.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate wind function id {}", p.id)));
        }
        let law = match &p.law {
            WindLaw::Velocity(VelocityPressureSpec {
                specific_heat_ratio,
                sound_speed_in_s,
                sound_speed_m_s,
                pressure_psi,
                pressure_pa,
                velocity_segment,
            }) => {
                let c = ctx.pick(
                    &path,
                    ("sound_speed_in_s", *sound_speed_in_s),
                    INCH,
                    ("sound_speed_m_s", *sound_speed_m_s),
                )?;
                let pa = ctx.pick(
                    &path,
                    ("pressure_psi", *pressure_psi),
                    LBF / (INCH * INCH),
                    ("pressure_pa", *pressure_pa),
                )?;
                for (f, v) in [
                    ("specific_heat_ratio", *specific_heat_ratio),
                    (c.field.as_str(), c.si),
                    (pa.field.as_str(), pa.si),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(ctx.err(format!("{path}{f}"), format!("must be > 0, got {v}")));
                    }
                }
                let source = seat_segment(ctx, &format!("{path}velocity_segment"), velocity_segment, seat)?;
                WindLaw::Velocity(VelocityPressure {
                    density_kg_m3: specific_heat_ratio * pa.si / (c.si * c.si),
                    source: (source != seat).then_some(source),
                })
            }
            WindLaw::Table(PressureTableSpec { rows_s_psi, rows_s_pa }) => {
                let (rows, k, f) = match (rows_s_psi, rows_s_pa) {
                    (Some(r), None) => (r, LBF / (INCH * INCH), "rows_s_psi"),
                    (None, Some(r)) => (r, 1.0, "rows_s_pa"),
                    _ => {
                        return Err(ctx.err(format!("{path}law"), "give exactly one of rows_s_psi, rows_s_pa"))
                    }
                };
                time_rows(ctx, &format!("{path}{f}"), rows)?;
                WindLaw::Table(PressureTable {
                    time_s: rows.iter().map(|r| r[0]).collect(),
                    pressure_ground_pa: rows.iter().map(|r| k * Vector3::new(r[1], r[2], r[3])).collect(),
                })
            }
        };
        pressures.push(WindPressure { id: p.id, name: p.name.clone(), law });
    }
    let mut allocations = Vec::with_capacity(w.allocations.len());
    for (i, a) in w.allocations.iter().enumerate() {
        let path = format!("wind.allocations[{i}].");
        let segment = seat_segment(ctx, &format!("{path}segment"), &a.segment, seat)?;
        if segment == seat {
            return Err(ctx.err(
                format!("{path}segment"),
                "the seat's motion is prescribed: wind on it has no effect (remove this allocation)",
            ));
        }
        let grid = a.method == WindMethod::Grid;
        if !grid && !a.blockers.is_empty() {
            return Err(ctx.err(
                format!("{path}blockers"),
                "blockers need the grid method (ATB: blocking with the entire-area method is refused)",
            ));
        }
        if let Some(d) = &a.drag {
            let rows: Vec<[f64; 2]> = d.iter().map(|(t, c)| [*t, *c]).collect();
            time_rows(ctx, &format!("{path}drag"), &rows)?;
            if let Some(k) = d.iter().position(|(_, c)| *c < 0.0) {
                return Err(
                    ctx.err(format!("{path}drag[{k}]"), format!("drag coefficient {} must be >= 0", d[k].1))
                );
            }
        }
        let mut blockers = Vec::with_capacity(a.blockers.len());
        for (k, b) in a.blockers.iter().enumerate() {
            let bp = format!("{path}blockers[{k}].");
            let s = seat_segment(ctx, &format!("{bp}segment"), &b.segment, seat)?;
            let e = ellipsoid_ref(format!("{bp}ellipsoid"), b.ellipsoid, &s)?;
            blockers.push((s, e));
        }
        allocations.push(WindAllocation {
            ellipsoid: ellipsoid_ref(format!("{path}ellipsoid"), a.ellipsoid, &segment)?,
            segment,
            grid,
            plane: *plane_ids
                .get(&a.plane)
                .ok_or_else(|| ctx.err(format!("{path}plane"), format!("no plane with id {}", a.plane)))?,
            pressure: *ids.get(&a.pressure).ok_or_else(|| {
                ctx.err(format!("{path}pressure"), format!("no wind function with id {}", a.pressure))
            })?,
            drag: a.drag.clone(),
            blockers,
        });
    }
    Ok(Wind { pressures, allocations })
}
