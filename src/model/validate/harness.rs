//! The harness (ATB cards F.8): belts, their points and how belt material passes them.

use super::ctx::{vec3, Ctx};
use super::functions::Funcs;
use super::seat::seat_segment;
use crate::forces::belt::PointFriction;
use crate::model::body::{Belt, BeltPoint, Function, Harness};
use crate::spec::seat::{BeltPointFrictionSpec, BeltSurfaceSpec, HarnessSpec};
use crate::units::INCH;
use crate::Result;

pub(super) fn harness(
    ctx: &Ctx,
    h: &HarnessSpec,
    funcs: &Funcs,
    functions: &[Function],
    seat: &str,
) -> Result<Harness> {
    if !(h.strain_tolerance.is_finite() && h.strain_tolerance > 0.0) {
        return Err(ctx.err("harness.strain_tolerance", format!("must be > 0, got {}", h.strain_tolerance)));
    }
    let mut belts = Vec::with_capacity(h.belts.len());
    for (b, belt) in h.belts.iter().enumerate() {
        let path = format!("harness.belts[{b}].");
        if belt.points.len() < 2 {
            return Err(ctx.err(
                format!("{path}points"),
                format!("a belt needs at least 2 points, got {}", belt.points.len()),
            ));
        }
        let slack = ctx.pick_or_zero(
            &path,
            ("initial_slack_in", belt.initial_slack_in),
            INCH,
            ("initial_slack_m", belt.initial_slack_m),
        )?;
        if slack.si > crate::limits::MAX_BELT_SLACK_M {
            let max = crate::limits::MAX_BELT_SLACK_M;
            return Err(ctx.err(
                &slack.field,
                format!(
                    "{} is beyond {max} m of slack (limits::MAX_BELT_SLACK_M): such a belt restrains nothing",
                    slack.as_written()
                ),
            ));
        }
        let mut points = Vec::with_capacity(belt.points.len());
        for (k, p) in belt.points.iter().enumerate() {
            let pp = format!("{path}points[{k}].");
            let loc = ctx.pick(&pp, ("location_in", p.location_in), INCH, ("location_m", p.location_m))?;
            let end = k == 0 || k + 1 == belt.points.len();
            let (friction, friction_function) = match p.friction {
                BeltPointFrictionSpec::Locked => (PointFriction::Locked, None),
                BeltPointFrictionSpec::Function(id) if end => {
                    return Err(ctx.err(format!("{pp}friction"), format!("a belt end is always locked (no belt material passes an anchor or buckle end); write `Locked`, not `Function({id})`")));
                }
                BeltPointFrictionSpec::Function(id) => {
                    let function = funcs.get(&format!("{pp}friction"), id)?;
                    let mu_along = functions[function].d4;
                    if !(mu_along.is_finite() && (0.0..=crate::limits::MAX_FRICTION).contains(&mu_along)) {
                        return Err(ctx.err(
                            format!("{pp}friction"),
                            format!("friction function {id}: its along-belt coefficient (E.2 D4, `d4`) is {mu_along}; it must be finite, >= 0 and <= {} (limits::MAX_FRICTION)", crate::limits::MAX_FRICTION),
                        ));
                    }
                    (PointFriction::Coulomb { mu: mu_along }, Some(function))
                }
            };
            let segment = seat_segment(ctx, &format!("{pp}segment"), &p.segment, seat)?;
            let on_ellipsoid = p.surface == BeltSurfaceSpec::Ellipsoid;
            if on_ellipsoid && segment == seat {
                return Err(
                    ctx.err(format!("{pp}surface"), "a point on the seat is a bare anchor: write `Point`")
                );
            }
            points.push(BeltPoint {
                segment,
                friction,
                friction_function,
                on_ellipsoid,
                location_m: vec3(loc.si),
            });
        }
        belts.push(Belt {
            name: belt.name.clone(),
            force_strain: funcs.get(&format!("{path}force_strain"), belt.force_strain)?,
            r: funcs.opt(&format!("{path}r"), belt.r)?,
            g: funcs.opt(&format!("{path}g"), belt.g)?,
            initial_slack_m: slack.si,
            points,
        });
    }
    Ok(Harness { max_iterations: h.max_iterations, strain_tolerance: h.strain_tolerance, belts })
}
