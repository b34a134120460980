//! Seat-side segment references (the ATB human's segments or the seat itself) and the seat's contact
//! planes (ATB card D.2).

use super::ctx::{vec3, Ctx, Picked};
use crate::model::body::Plane;
use crate::model::validate::segment::ATB_SEGMENTS;
use crate::spec::seat::PlaneSpec;
use crate::units::INCH;
use crate::Result;

/// Checks a seat-side segment reference: one of the ATB human segments or the seat itself.
pub(super) fn seat_segment(ctx: &Ctx, field: &str, name: &str, seat: &str) -> Result<String> {
    if name == seat || ATB_SEGMENTS.contains(&name) {
        Ok(name.to_string())
    } else {
        Err(ctx.err(
            field,
            format!("unknown segment `{name}` (expected `{seat}` or one of {})", ATB_SEGMENTS.join(", ")),
        ))
    }
}

pub(super) fn plane(ctx: &Ctx, i: usize, p: &PlaneSpec) -> Result<Plane> {
    let pts =
        ctx.pick(&format!("planes[{i}]."), ("points_in", p.points_in), INCH, ("points_m", p.points_m))?;
    for k in 0..3 {
        let v = Picked { si: pts.si[k], field: format!("{}[{k}]", pts.field), written: pts.written[k] };
        v.within(
            ctx,
            crate::limits::MAX_PLANE_POINT_M,
            "m",
            "MAX_PLANE_POINT_M",
            "no plane an occupant can touch lies that far from the seat",
        )?;
    }
    let [p1, p2, p3] = pts.si.map(vec3);
    let (a, b) = (p2 - p1, p3 - p1);
    let n = a.cross(&b);
    if n.norm() <= 1e-12 * (a.norm() * b.norm()).max(f64::MIN_POSITIVE) {
        return Err(ctx.err(pts.field, "the three points are collinear: no plane"));
    }
    let owner = p.owner;
    Ok(Plane {
        id: p.id,
        name: p.name.clone(),
        owner,
        origin_m: p1,
        edge_a_m: a,
        edge_b_m: b,
        normal: nalgebra::Unit::new_normalize(n),
        role: p.role,
    })
}
