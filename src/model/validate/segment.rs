//! A rigid segment (ATB card B.2: mass, principal moments and axes) and its contact ellipsoid, for
//! the occupant's segments and the seat's body.

use nalgebra::{Matrix3, Rotation3};

use super::ctx::{vec3, Ctx};
use crate::limits::{MAX_SEGMENT_MASS_KG, MAX_SEGMENT_MOMENT_KG_M2, MAX_SEGMENT_OFFSET_M, MAX_SEMI_AXIS_M};
use crate::model::body::{Ellipsoid, Segment};
use crate::spec::occupant::{EllipsoidSpec, SegmentSpec};
use crate::units::{INCH, LBF_IN, LB_MASS};
use crate::Result;

/// The 15 segment names of the standard ATB human; seat files may refer to these and to the seat itself.
pub const ATB_SEGMENTS: [&str; 15] =
    ["LT", "CT", "UT", "N", "H", "RUL", "RLL", "RF", "LUL", "LLL", "LF", "RUA", "RLA", "LUA", "LLA"];

/// Name of the root segment.
pub const ROOT: &str = "LT";

/// lbf s^2 in -> kg m^2 (the same number as lbf in -> N m).
const LB_IN_S2: f64 = LBF_IN;

pub(super) fn ellipsoid(
    ctx: &Ctx,
    path: &str,
    e: &EllipsoidSpec,
    orientation: Rotation3<f64>,
) -> Result<Ellipsoid> {
    let axes = ctx.pick(path, ("semi_axes_in", e.semi_axes_in), INCH, ("semi_axes_m", e.semi_axes_m))?;
    if let Some(i) = (0..3).find(|&i| axes.si[i] <= 0.0) {
        return Err(
            ctx.err(&axes.field, format!("semi-axes must be > 0, got {}", axes.component_as_written(i)))
        );
    }
    if let Some(i) = (0..3).find(|&i| axes.si[i] > MAX_SEMI_AXIS_M) {
        return Err(ctx.err(
            &axes.field,
            format!(
                "semi-axis {} is beyond {MAX_SEMI_AXIS_M} m (limits::MAX_SEMI_AXIS_M): no body part or seat part is that large",
                axes.component_as_written(i)
            ),
        ));
    }
    let centre = ctx.pick(path, ("centre_in", e.centre_in), INCH, ("centre_m", e.centre_m))?;
    centre.within(
        ctx,
        MAX_SEGMENT_OFFSET_M,
        "m",
        "MAX_SEGMENT_OFFSET_M",
        "no ellipsoid of a segment lies that far from its C.G.",
    )?;
    Ok(Ellipsoid { semi_axes_m: vec3(axes.si), centre_m: vec3(centre.si), orientation })
}

pub(super) fn segment(ctx: &Ctx, path: &str, s: &SegmentSpec) -> Result<Segment> {
    let mass = ctx.pick(path, ("weight_lb", s.weight_lb), LB_MASS, ("mass_kg", s.mass_kg))?;
    if mass.si <= 0.0 {
        return Err(ctx.err(&mass.field, format!("mass must be > 0, got {}", mass.as_written())));
    }
    if mass.si > MAX_SEGMENT_MASS_KG {
        return Err(ctx.err(
            &mass.field,
            format!(
                "{} ({:.4e} kg) is beyond {MAX_SEGMENT_MASS_KG} kg (limits::MAX_SEGMENT_MASS_KG): no segment of a person or a seat weighs that",
                mass.as_written(),
                mass.si
            ),
        ));
    }
    let moments = ctx.pick(
        path,
        ("principal_moments_lb_in_s2", s.principal_moments_lb_in_s2),
        LB_IN_S2,
        ("principal_moments_kg_m2", s.principal_moments_kg_m2),
    )?;
    let i = moments.si;
    moments.within(
        ctx,
        MAX_SEGMENT_MOMENT_KG_M2,
        "kg m^2",
        "MAX_SEGMENT_MOMENT_KG_M2",
        "no segment of a person or a seat is that hard to turn",
    )?;
    if let Some(k) = (0..3).find(|&k| i[k] <= 0.0) {
        return Err(ctx.err(
            &moments.field,
            format!("principal moments must be > 0, got {}", moments.component_as_written(k)),
        ));
    }
    for k in 0..3 {
        let (a, b, c) = (i[k], i[(k + 1) % 3], i[(k + 2) % 3]);
        if a > (b + c) * (1.0 + 1e-12) {
            return Err(ctx.err(
                moments.field,
                format!(
                    "triangle inequality violated: I{} = {a:.6e} > I{} + I{} = {:.6e} kg m^2 \
                     (no rigid body has one principal moment above the sum of the other two)",
                    k + 1,
                    (k + 1) % 3 + 1,
                    (k + 2) % 3 + 1,
                    b + c
                ),
            ));
        }
    }
    let axes = ctx
        .rotation(&format!("{path}principal_axes_yaw_pitch_roll_deg"), s.principal_axes_yaw_pitch_roll_deg)?;
    let tensor = axes.matrix() * Matrix3::from_diagonal(&vec3(i)) * axes.matrix().transpose();
    Ok(Segment {
        name: s.name.clone(),
        mass_kg: mass.si,
        principal_moments_kg_m2: vec3(i),
        principal_axes: axes,
        inertia_kg_m2: tensor,
        ellipsoid: ellipsoid(ctx, &format!("{path}ellipsoid."), &s.ellipsoid, Rotation3::identity())?,
    })
}
