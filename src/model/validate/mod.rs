//! Spec -> validated model: unit choice, conversion to SI, physical and structural checks.
//!
//! Every failure is an [`crate::Error::Invalid`] naming the file, the dotted field path as written in
//! the file (e.g. `segments[3].weight_lb`) and what is wrong.
//!
//! The two entry points, [`occupant()`] and [`seat()`], are here: they index names and ids, check the
//! references between the parts and call the files that validate each part: `ctx` (the validation
//! context: unit picking, finiteness, rotations, error building), `segment` (a rigid segment and its
//! contact ellipsoid, for the occupant and the seat), `occupant` (joints and their springs, the joint
//! tree, the posture), `torque_functions` (joint-torque functions, cards E.7), `functions` (seat
//! functions, cards E.1-E.4, and the function-id lookup of contacts and belts), `seat` (seat-side
//! segment names, contact planes), `harness`, `pulse`, `wind`.

mod ctx;
mod functions;
mod harness;
mod occupant;
mod pulse;
mod seat;
mod segment;
mod torque_functions;
mod wind;

use std::collections::HashMap;

use crate::model::body::{ExtraEllipsoid, Occupant, PlaneContact, Seat, SeatPose, SegmentContact};
use crate::spec::occupant::{EllipsoidSpec, OccupantSpec};
use crate::spec::seat::SeatSpec;
use crate::units::INCH;
use crate::Result;

use ctx::{vec3, Ctx};
use functions::{function, Funcs};
use harness::harness;
use occupant::{index_names, joint, posture, tree_order};
use pulse::pulse;
use seat::{plane, seat_segment};
use segment::{ellipsoid, segment, ROOT};
use torque_functions::torque_function;
use wind::wind;

/// Validates an occupant spec read from `file`.
pub fn occupant(file: &str, spec: &OccupantSpec) -> Result<Occupant> {
    let ctx = Ctx { file };
    if spec.segments.len() > crate::limits::MAX_SEGMENTS {
        let (n, max) = (spec.segments.len(), crate::limits::MAX_SEGMENTS);
        return Err(ctx.err("segments", format!("{n} segments; at most {max} (limits::MAX_SEGMENTS)")));
    }
    let seg = index_names(&ctx, "segments", spec.segments.iter().map(|s| s.name.as_str()))?;
    let root = *seg.get(ROOT).ok_or_else(|| ctx.err("segments", format!("no root segment `{ROOT}`")))?;
    let segments = spec
        .segments
        .iter()
        .enumerate()
        .map(|(i, s)| segment(&ctx, &format!("segments[{i}]."), s))
        .collect::<Result<Vec<_>>>()?;
    let mut torque_ids = HashMap::new();
    let mut torque_functions = Vec::with_capacity(spec.torque_functions.len());
    for (i, t) in spec.torque_functions.iter().enumerate() {
        let path = format!("torque_functions[{i}].");
        if torque_ids.insert(t.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate id {}", t.id)));
        }
        torque_functions.push(torque_function(&ctx, &path, t)?);
    }
    index_names(&ctx, "joints", spec.joints.iter().map(|j| j.name.as_str()))?;
    let joints = spec
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| joint(&ctx, i, j, &seg, &torque_ids))
        .collect::<Result<Vec<_>>>()?;
    let joint_order = tree_order(&ctx, &segments, &joints, root)?;
    let posture = posture(&ctx, &spec.posture, &seg, segments.len())?;
    Ok(Occupant {
        name: spec.name.clone(),
        source: spec.source.clone(),
        segments,
        joints,
        root,
        joint_order,
        torque_functions,
        posture,
        spring_neutral: spec.spring_neutral.unwrap_or(crate::spec::occupant::SpringNeutral::JointFrames),
    })
}

/// Validates a seat spec read from `file`.
pub fn seat(file: &str, spec: &SeatSpec) -> Result<Seat> {
    let ctx = Ctx { file };
    let body = segment(&ctx, "body.", &spec.body)?;
    let seat_name = body.name.as_str();
    let ip = &spec.initial_pose;
    let pos =
        ctx.pick("initial_pose.", ("position_in", ip.position_in), INCH, ("position_m", ip.position_m))?;
    let vel = ctx.pick(
        "initial_pose.",
        ("velocity_in_s", ip.velocity_in_s),
        INCH,
        ("velocity_m_s", ip.velocity_m_s),
    )?;
    let initial_pose = SeatPose {
        position_m: vec3(pos.si),
        orientation: ctx.rotation("initial_pose.yaw_pitch_roll_deg", ip.yaw_pitch_roll_deg)?,
        velocity_m_s: vec3(vel.si),
    };

    let planes =
        spec.planes.iter().enumerate().map(|(i, p)| plane(&ctx, i, p)).collect::<Result<Vec<_>>>()?;
    let mut plane_ids = HashMap::new();
    for (i, p) in planes.iter().enumerate() {
        if plane_ids.insert(p.id, i).is_some() {
            return Err(ctx.err(format!("planes[{i}].id"), format!("duplicate plane id {}", p.id)));
        }
    }

    let mut extra_ellipsoids = Vec::with_capacity(spec.extra_ellipsoids.len());
    let mut ellipsoid_ids = HashMap::new();
    for (i, e) in spec.extra_ellipsoids.iter().enumerate() {
        let path = format!("extra_ellipsoids[{i}].");
        if ellipsoid_ids.insert(e.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate ellipsoid id {}", e.id)));
        }
        let shape = EllipsoidSpec {
            semi_axes_in: e.semi_axes_in,
            semi_axes_m: e.semi_axes_m,
            centre_in: e.centre_in,
            centre_m: e.centre_m,
        };
        let orientation = ctx.rotation(&format!("{path}yaw_pitch_roll_deg"), e.yaw_pitch_roll_deg)?;
        extra_ellipsoids.push(ExtraEllipsoid {
            id: e.id,
            segment: seat_segment(&ctx, &format!("{path}segment"), &e.segment, seat_name)?,
            ellipsoid: ellipsoid(&ctx, &path, &shape, orientation)?,
        });
    }
    // An extra ellipsoid named by a contact must exist and belong to the contacting segment.
    let ellipsoid_ref = |field: String, id: Option<u32>, segment: &str| -> Result<Option<usize>> {
        let Some(id) = id else { return Ok(None) };
        let k = *ellipsoid_ids
            .get(&id)
            .ok_or_else(|| ctx.err(&field, format!("no extra ellipsoid with id {id}")))?;
        if extra_ellipsoids[k].segment != segment {
            return Err(ctx.err(
                field,
                format!("ellipsoid {id} belongs to `{}`, not `{segment}`", extra_ellipsoids[k].segment),
            ));
        }
        Ok(Some(k))
    };

    let functions =
        spec.functions.iter().enumerate().map(|(i, f)| function(&ctx, i, f)).collect::<Result<Vec<_>>>()?;
    let mut ids = HashMap::new();
    for (i, f) in functions.iter().enumerate() {
        if ids.insert(f.id, i).is_some() {
            return Err(ctx.err(format!("functions[{i}].id"), format!("duplicate function id {}", f.id)));
        }
    }
    let funcs = Funcs { ctx: &ctx, ids };

    let mut plane_contacts = Vec::with_capacity(spec.plane_contacts.len());
    for (i, c) in spec.plane_contacts.iter().enumerate() {
        let path = format!("plane_contacts[{i}].");
        if c.edge_test < -2 {
            return Err(ctx.err(format!("{path}edge_test"), format!("{}: not modelled (modelled: positive = the section clipped to the plane, ATB PLEDG; 0 = the point test; -1, -2 = no edge test)", c.edge_test)));
        }
        plane_contacts.push(PlaneContact {
            plane: *plane_ids
                .get(&c.plane)
                .ok_or_else(|| ctx.err(format!("{path}plane"), format!("no plane with id {}", c.plane)))?,
            segment: seat_segment(&ctx, &format!("{path}segment"), &c.segment, seat_name)?,
            ellipsoid: ellipsoid_ref(format!("{path}ellipsoid"), c.ellipsoid, &c.segment)?,
            law: funcs.law(&path, &c.law)?,
            friction: funcs.opt(&format!("{path}friction"), c.friction)?,
            edge_test: c.edge_test,
        });
    }
    let mut segment_contacts = Vec::with_capacity(spec.segment_contacts.len());
    for (i, c) in spec.segment_contacts.iter().enumerate() {
        let path = format!("segment_contacts[{i}].");
        segment_contacts.push(SegmentContact {
            segment_a: seat_segment(&ctx, &format!("{path}segment_a"), &c.segment_a, seat_name)?,
            ellipsoid_a: ellipsoid_ref(format!("{path}ellipsoid_a"), c.ellipsoid_a, &c.segment_a)?,
            segment_b: seat_segment(&ctx, &format!("{path}segment_b"), &c.segment_b, seat_name)?,
            ellipsoid_b: ellipsoid_ref(format!("{path}ellipsoid_b"), c.ellipsoid_b, &c.segment_b)?,
            law: funcs.law(&path, &c.law)?,
            friction: funcs.opt(&format!("{path}friction"), c.friction)?,
        });
    }
    let harness =
        spec.harness.as_ref().map(|h| harness(&ctx, h, &funcs, &functions, seat_name)).transpose()?;
    let pulse = pulse(&ctx, &spec.pulse)?;
    let wind =
        spec.wind.as_ref().map(|w| wind(&ctx, w, seat_name, &plane_ids, &ellipsoid_ref)).transpose()?;
    Ok(Seat {
        name: spec.name.clone(),
        source: spec.source.clone(),
        body,
        initial_pose,
        planes,
        extra_ellipsoids,
        functions,
        plane_contacts,
        segment_contacts,
        harness,
        pulse,
        wind,
    })
}
