//! [`Assembly::new`]: an [`AssemblyDesc`]'s names resolved to indices and its checks (masses and
//! inertias, the joint tree, joint points and resistances, contact, belt and wind references).

use std::collections::HashMap;

use nalgebra::Vector3;

use crate::forces::joint::ElasticLaw;
use crate::model::assembly::desc::WindBlockerDesc;
use crate::model::assembly::desc::{AssemblyDesc, BeltPointDesc, BodyDesc, JointDesc};
use crate::model::assembly::{Assembly, ResolvedBeltPoint, ResolvedJoint, ResolvedWind, JOINT_GAP_TOL};
use crate::model::body::{PressureTable, VelocityPressure};
use crate::spec::choice::WindMethod;
use crate::spec::seat::WindLaw;
use crate::{Error, Result};

fn index_of<'a>(names: impl Iterator<Item = &'a str>) -> HashMap<&'a str, usize> {
    names.enumerate().map(|(i, n)| (n, i)).collect()
}

fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl Assembly {
    /// Validate `desc`: positive masses and inertias, unique names, every reference resolves, the
    /// joints form one tree rooted at `bodies[0]` (one parent per body, no cycles, all bodies
    /// connected), joint points coincide initially, joint resistances match their joint kinds,
    /// contact ellipsoid indices exist, belts have at least two points. Errors with
    /// [`Error::invalid`] naming the field.
    pub fn new(desc: AssemblyDesc) -> Result<Self> {
        let src = desc.name.clone();
        let bad = |field: String, msg: String| Error::invalid(&src, field, msg);
        if desc.bodies.is_empty() {
            return Err(bad("bodies".into(), "an assembly needs at least one body".into()));
        }
        if !finite3(&desc.gravity) {
            return Err(bad("gravity".into(), "gravity is not finite".into()));
        }
        let body_ix = index_of(desc.bodies.iter().map(|b| b.name.as_str()));
        if body_ix.len() != desc.bodies.len() {
            return Err(bad("bodies".into(), "body names must be unique".into()));
        }
        for (i, b) in desc.bodies.iter().enumerate() {
            validate_body(b).map_err(|m| bad(format!("bodies[{i}]"), format!("{}: {m}", b.name)))?;
        }
        let body = |field: String, name: &str| {
            body_ix.get(name).copied().ok_or_else(|| bad(field, format!("no body named `{name}`")))
        };

        let mut parent_of: Vec<Option<usize>> = vec![None; desc.bodies.len()];
        let mut joints = Vec::with_capacity(desc.joints.len());
        for (j, jd) in desc.joints.iter().enumerate() {
            let f = |s: &str| format!("joints[{j}].{s}");
            let p = body(f("parent"), &jd.parent)?;
            let c = body(f("child"), &jd.child)?;
            if p == c {
                return Err(bad(
                    f("child"),
                    format!("joint `{}` connects `{}` to itself", jd.name, jd.child),
                ));
            }
            if c == 0 {
                return Err(bad(f("child"), format!("the root body `{}` cannot be a child", jd.child)));
            }
            if let Some(other) = parent_of[c] {
                return Err(bad(
                    f("child"),
                    format!(
                        "body `{}` already has parent `{}`: one parent each",
                        jd.child, desc.bodies[other].name
                    ),
                ));
            }
            parent_of[c] = Some(p);
            let (bp, bc) = (&desc.bodies[p], &desc.bodies[c]);
            let xp = bp.position + bp.orientation * jd.point_in_parent;
            let xc = bc.position + bc.orientation * jd.point_in_child;
            let gap = (xp - xc).norm();
            if gap.is_nan() || gap > JOINT_GAP_TOL {
                return Err(bad(
                    f("point_in_child"),
                    format!("joint `{}` points are {gap:.3e} m apart in the initial posture", jd.name),
                ));
            }
            validate_resistance(jd).map_err(|m| bad(f("resistance"), m))?;
            let derived = bc.orientation.inverse() * bp.orientation * jd.frame_in_parent;
            let frame_in_child = match jd.frame_in_child {
                None => derived,
                Some(given) => {
                    if let Some(axis) = jd.pin_axis {
                        // both hinge axes in the seat frame
                        let ap = bp.orientation * jd.frame_in_parent * axis.into_inner();
                        let ac = bc.orientation * given * axis.into_inner();
                        let mis = ap.cross(&ac).norm();
                        if !(mis <= 1e-4) {
                            return Err(bad(f("frame_in_child"), format!("joint `{}`: the pin axes of parent and child differ by {:.3e} rad in the initial posture", jd.name, mis.asin())));
                        }
                    }
                    given
                }
            };
            joints.push(ResolvedJoint { parent: p, child: c, frame_in_child });
        }
        let joint_order = tree_order(&joints, desc.bodies.len()).map_err(|b| {
            bad(
                "joints".into(),
                format!(
                    "body `{}` is not connected to the root `{}` (cycle or missing joint)",
                    desc.bodies[b].name, desc.bodies[0].name
                ),
            )
        })?;

        let plane_ix = index_of(desc.seat.planes.iter().map(|p| p.name.as_str()));
        let anchor_ix = index_of(desc.seat.anchors.iter().map(|a| a.name.as_str()));
        let ellipsoid = |field: String, b: usize, e: usize| {
            if e < desc.bodies[b].ellipsoids.len() {
                Ok(())
            } else {
                Err(bad(field, format!("body `{}` has no ellipsoid {e}", desc.bodies[b].name)))
            }
        };
        let mut plane_contacts = Vec::with_capacity(desc.plane_contacts.len());
        for (k, pc) in desc.plane_contacts.iter().enumerate() {
            let f = |s: &str| format!("plane_contacts[{k}].{s}");
            let p = plane_ix
                .get(pc.plane.as_str())
                .copied()
                .ok_or_else(|| bad(f("plane"), format!("no seat plane `{}`", pc.plane)))?;
            let b = body(f("body"), &pc.body)?;
            ellipsoid(f("ellipsoid"), b, pc.ellipsoid)?;
            if !(0.0..=1.0).contains(&pc.rho) {
                return Err(bad(f("rho"), format!("rho {} must lie in [0, 1]", pc.rho)));
            }
            plane_contacts.push((p, b));
        }
        let mut ellipsoid_contacts = Vec::with_capacity(desc.ellipsoid_contacts.len());
        for (k, ec) in desc.ellipsoid_contacts.iter().enumerate() {
            let f = |s: &str| format!("ellipsoid_contacts[{k}].{s}");
            let a = body(f("body_a"), &ec.body_a)?;
            let b = body(f("body_b"), &ec.body_b)?;
            ellipsoid(f("ellipsoid_a"), a, ec.ellipsoid_a)?;
            ellipsoid(f("ellipsoid_b"), b, ec.ellipsoid_b)?;
            if a == b {
                return Err(bad(f("body_b"), "an ellipsoid contact needs two different bodies".into()));
            }
            ellipsoid_contacts.push((a, b));
        }
        let mut belt_points = Vec::with_capacity(desc.belts.len());
        for (k, bd) in desc.belts.iter().enumerate() {
            if bd.points.len() < 2 {
                return Err(bad(
                    format!("belts[{k}].points"),
                    format!("belt `{}` needs at least 2 points", bd.name),
                ));
            }
            let pts = bd
                .points
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let field = format!("belts[{k}].points[{i}]");
                    match p {
                        BeltPointDesc::Seat(a) => anchor_ix
                            .get(a.as_str())
                            .map(|&ai| ResolvedBeltPoint::Seat(desc.seat.anchors[ai].point))
                            .ok_or_else(|| bad(field, format!("no seat anchor `{a}`"))),
                        BeltPointDesc::Body(b, x) if finite3(x) => {
                            Ok(ResolvedBeltPoint::Body(body(field, b)?, *x))
                        }
                        BeltPointDesc::Body(..) => Err(bad(field, "point is not finite".into())),
                    }
                })
                .collect::<Result<Vec<_>>>()?;
            belt_points.push(pts);
        }
        let mut wind_sources = Vec::with_capacity(desc.wind_pressures.len());
        for (k, p) in desc.wind_pressures.iter().enumerate() {
            wind_sources.push(match p {
                WindLaw::Velocity(VelocityPressure { density_kg_m3, source }) => {
                    if !(density_kg_m3.is_finite() && *density_kg_m3 > 0.0) {
                        return Err(bad(
                            format!("wind_pressures[{k}].density_kg_m3"),
                            format!("{density_kg_m3} must be > 0"),
                        ));
                    }
                    source.as_deref().map(|b| body(format!("wind_pressures[{k}].source"), b)).transpose()?
                }
                WindLaw::Table(PressureTable { time_s, pressure_ground_pa }) => {
                    if time_s.is_empty()
                        || time_s.len() != pressure_ground_pa.len()
                        || time_s.windows(2).any(|w| !(w[1] > w[0]))
                        || !pressure_ground_pa.iter().all(finite3)
                    {
                        return Err(bad(
                            format!("wind_pressures[{k}]"),
                            "need matching rows, increasing times and finite pressures".into(),
                        ));
                    }
                    None
                }
            });
        }
        let mut wind = Vec::with_capacity(desc.wind.len());
        for (k, w) in desc.wind.iter().enumerate() {
            let f = |s: &str| format!("wind[{k}].{s}");
            let b = body(f("body"), &w.body)?;
            ellipsoid(f("ellipsoid"), b, w.ellipsoid)?;
            if w.pressure >= desc.wind_pressures.len() {
                return Err(bad(f("pressure"), format!("no wind pressure {}", w.pressure)));
            }
            if w.method == WindMethod::EntireArea && !w.blockers.is_empty() {
                return Err(bad(f("blockers"), "blockers need the grid method".into()));
            }
            if w.blockers.len() > crate::forces::wind::MAX_BLOCKERS {
                return Err(bad(
                    f("blockers"),
                    format!(
                        "{} blockers: at most {} (ATB's limit)",
                        w.blockers.len(),
                        crate::forces::wind::MAX_BLOCKERS
                    ),
                ));
            }
            let mut body_blockers = Vec::new();
            for (i, bl) in w.blockers.iter().enumerate() {
                if let WindBlockerDesc::Body(name, e) = bl {
                    let bb = body(f(&format!("blockers[{i}]")), name)?;
                    ellipsoid(f(&format!("blockers[{i}]")), bb, *e)?;
                    body_blockers.push((bb, *e));
                }
            }
            wind.push(ResolvedWind { body: b, body_blockers });
        }
        if !(finite3(&desc.ground.velocity)) {
            return Err(bad("ground.velocity".into(), "not finite".into()));
        }
        Ok(Self {
            desc,
            joints,
            joint_order,
            plane_contacts,
            ellipsoid_contacts,
            belt_points,
            wind,
            wind_sources,
        })
    }
}

fn validate_body(b: &BodyDesc) -> std::result::Result<(), String> {
    if !(b.mass.is_finite() && b.mass > 0.0) {
        return Err(format!("mass {} kg must be > 0", b.mass));
    }
    let i = b.principal_inertia;
    if !(finite3(&i) && i.iter().all(|v| *v > 0.0)) {
        return Err(format!("principal inertia {i:?} kg m^2 must be > 0"));
    }
    // Physical inertia tensors satisfy the triangle inequality (small relative slack for round-off).
    let tol = 1e-9 * i.sum();
    if i.x + i.y < i.z - tol || i.y + i.z < i.x - tol || i.z + i.x < i.y - tol {
        return Err(format!("principal inertia {i:?} kg m^2 violates the triangle inequality"));
    }
    if !finite3(&b.position) {
        return Err("initial position is not finite".into());
    }
    for (k, e) in b.ellipsoids.iter().enumerate() {
        if !(finite3(&e.centre) && finite3(&e.semi_axes) && e.semi_axes.iter().all(|s| *s > 0.0)) {
            return Err(format!("ellipsoids[{k}]: centre must be finite and semi-axes > 0"));
        }
    }
    Ok(())
}

fn validate_resistance(jd: &JointDesc) -> std::result::Result<(), String> {
    match (&jd.pin_axis, jd.resistance.as_ref().map(|r| &r.kind)) {
        (_, None) | (None, Some(ElasticLaw::Ball { .. } | ElasticLaw::BallTable { .. })) => Ok(()),
        (Some(axis), Some(ElasticLaw::Pin { axis: ra, .. } | ElasticLaw::PinTable { axis: ra, .. }))
            if (axis.into_inner() - ra.into_inner()).norm() < 1e-9 =>
        {
            Ok(())
        }
        (Some(_), Some(ElasticLaw::Pin { .. } | ElasticLaw::PinTable { .. })) => {
            Err(format!("joint `{}`: resistance pin axis differs from the joint's axis", jd.name))
        }
        _ => Err(format!("joint `{}`: resistance kind does not match the joint kind", jd.name)),
    }
}

/// Joint indices breadth-first from body 0, or the index of a body not reached.
fn tree_order(joints: &[ResolvedJoint], n_bodies: usize) -> std::result::Result<Vec<usize>, usize> {
    let mut reached = vec![false; n_bodies];
    reached[0] = true;
    let mut order = Vec::with_capacity(joints.len());
    let mut frontier = vec![0usize];
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for &b in &frontier {
            for (j, jt) in joints.iter().enumerate() {
                if jt.parent == b && !reached[jt.child] {
                    reached[jt.child] = true;
                    order.push(j);
                    next.push(jt.child);
                }
            }
        }
        frontier = next;
    }
    match reached.iter().position(|r| !r) {
        Some(b) => Err(b),
        None => Ok(order),
    }
}
