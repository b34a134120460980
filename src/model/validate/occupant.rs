//! The occupant's joints (ATB cards B.3-B.5: location, frames, springs, viscous and Coulomb
//! resistance), the check that they form a tree rooted at `LT` with its breadth-first order, the
//! initial posture, and the name index (duplicates refused) of its segments and joints.

use std::collections::{HashMap, HashSet, VecDeque};

use nalgebra::{Rotation3, Vector3};

use super::ctx::{vec3, Ctx};
use crate::model::body::{Joint, JointResistance, JointSpring, Posture, Segment};
use crate::model::validate::segment::ROOT;
use crate::spec::choice::JointKind;
use crate::spec::occupant::{JointResistanceSpec, JointSpec, JointSpringSpec, PostureFrameSpec, PostureSpec};
use crate::units::{DEG, INCH, LBF_IN};
use crate::Result;

/// A joint spring card. `function_refused`: why this card may not name a joint-torque function
/// (`None`: it may, a ball joint's flexure).
fn spring(
    ctx: &Ctx,
    path: &str,
    s: &JointSpringSpec,
    torque_ids: &HashMap<u32, usize>,
    function_refused: Option<&str>,
) -> Result<JointSpring> {
    if let Some(id) = s.torque_function {
        let field = format!("{path}torque_function");
        if let Some(why) = function_refused {
            return Err(ctx.err(field, format!("joint-torque function {id}: {why}")));
        }
        let k = *torque_ids
            .get(&id)
            .ok_or_else(|| ctx.err(&field, format!("no torque function with id {id}")))?;
        let given = [
            ("linear_lb_in_per_deg", s.linear_lb_in_per_deg),
            ("quadratic_lb_in_per_deg2", s.quadratic_lb_in_per_deg2),
            ("cubic_lb_in_per_deg3", s.cubic_lb_in_per_deg3),
            ("linear_n_m_per_rad", s.linear_n_m_per_rad),
            ("quadratic_n_m_per_rad2", s.quadratic_n_m_per_rad2),
            ("cubic_n_m_per_rad3", s.cubic_n_m_per_rad3),
            ("energy_dissipation", s.energy_dissipation),
            ("stop_deg", s.stop_deg),
            ("stop_rad", s.stop_rad),
        ];
        if let Some((name, _)) = given.iter().find(|(_, v)| v.is_some()) {
            return Err(ctx.err(
                format!("{path}{name}"),
                format!("the card names joint-torque function {id}, which replaces the whole flexure card (ATB discards its other values): remove `{name}`"),
            ));
        }
        return Ok(JointSpring {
            linear_n_m_per_rad: 0.0,
            quadratic_n_m_per_rad2: 0.0,
            cubic_n_m_per_rad3: 0.0,
            energy_dissipation: 0.0,
            stop_rad: 0.0,
            torque_function: Some(k),
        });
    }
    let lin = ctx.pick_or_zero(
        path,
        ("linear_lb_in_per_deg", s.linear_lb_in_per_deg),
        LBF_IN / DEG,
        ("linear_n_m_per_rad", s.linear_n_m_per_rad),
    )?;
    let quad = ctx.pick_or_zero(
        path,
        ("quadratic_lb_in_per_deg2", s.quadratic_lb_in_per_deg2),
        LBF_IN / (DEG * DEG),
        ("quadratic_n_m_per_rad2", s.quadratic_n_m_per_rad2),
    )?;
    let cub = ctx.pick_or_zero(
        path,
        ("cubic_lb_in_per_deg3", s.cubic_lb_in_per_deg3),
        LBF_IN / (DEG * DEG * DEG),
        ("cubic_n_m_per_rad3", s.cubic_n_m_per_rad3),
    )?;
    let stop = ctx.pick(path, ("stop_deg", s.stop_deg), DEG, ("stop_rad", s.stop_rad))?;
    let ed = s
        .energy_dissipation
        .ok_or_else(|| ctx.err(format!("{path}energy_dissipation"), "missing: give `energy_dissipation`"))?;
    if !(0.0..=1.0).contains(&ed) {
        return Err(ctx.err(format!("{path}energy_dissipation"), format!("must be in [0, 1], got {ed}")));
    }
    Ok(JointSpring {
        linear_n_m_per_rad: lin.si,
        quadratic_n_m_per_rad2: quad.si,
        cubic_n_m_per_rad3: cub.si,
        energy_dissipation: ed,
        stop_rad: ctx.non_negative(stop)?,
        torque_function: None,
    })
}

fn resistance(
    ctx: &Ctx,
    path: &str,
    r: &JointResistanceSpec,
    kind: JointKind,
    torque_ids: &HashMap<u32, usize>,
) -> Result<JointResistance> {
    let flexure_refused = match kind {
        JointKind::Ball => None,
        JointKind::Pin => None,
    };
    let flexure = spring(ctx, &format!("{path}flexure."), &r.flexure, torque_ids, flexure_refused)?;
    let torsion_refused =
        Some("joint-torque functions on torsion are not supported (ball joints' flexure only)");
    let torsion = match &r.torsion {
        Some(t) => Some(spring(ctx, &format!("{path}torsion."), t, torque_ids, torsion_refused)?),
        None => None,
    };
    let viscous = ctx.pick(
        path,
        ("viscous_lb_in_s_per_deg", r.viscous_lb_in_s_per_deg),
        LBF_IN / DEG,
        ("viscous_n_m_s_per_rad", r.viscous_n_m_s_per_rad),
    )?;
    let coulomb =
        ctx.pick_or_zero(path, ("coulomb_lb_in", r.coulomb_lb_in), LBF_IN, ("coulomb_n_m", r.coulomb_n_m))?;
    let speed = ctx.pick(
        path,
        ("coulomb_full_speed_deg_s", r.coulomb_full_speed_deg_s),
        DEG,
        ("coulomb_full_speed_rad_s", r.coulomb_full_speed_rad_s),
    )?;
    if speed.si <= 0.0 {
        return Err(ctx.err(&speed.field, format!("must be > 0, got {}", speed.as_written())));
    }
    Ok(JointResistance {
        flexure,
        torsion,
        viscous_n_m_s_per_rad: ctx.non_negative(viscous)?,
        coulomb_n_m: ctx.non_negative(coulomb)?,
        coulomb_full_speed_rad_s: speed.si,
    })
}

/// Index of every name, rejecting duplicates; `what` is the list's field name.
pub(super) fn index_names<'a>(
    ctx: &Ctx,
    what: &str,
    names: impl Iterator<Item = &'a str>,
) -> Result<HashMap<&'a str, usize>> {
    let mut map = HashMap::new();
    for (i, n) in names.enumerate() {
        if map.insert(n, i).is_some() {
            return Err(ctx.err(format!("{what}[{i}].name"), format!("duplicate name `{n}`")));
        }
    }
    Ok(map)
}

pub(super) fn joint(
    ctx: &Ctx,
    i: usize,
    j: &JointSpec,
    seg: &HashMap<&str, usize>,
    torque_ids: &HashMap<u32, usize>,
) -> Result<Joint> {
    let path = format!("joints[{i}].");
    let find = |field: &str, name: &str| {
        seg.get(name).copied().ok_or_else(|| {
            ctx.err(
                format!("{path}{field}"),
                format!("joint `{}` names segment `{name}`, which does not exist", j.name),
            )
        })
    };
    let parent = find("parent", &j.parent)?;
    let child = find("child", &j.child)?;
    if parent == child {
        return Err(ctx.err(
            format!("{path}child"),
            format!("joint `{}` joins segment `{}` to itself", j.name, j.child),
        ));
    }
    let lp = ctx.pick(
        &path,
        ("location_in_parent_in", j.location_in_parent_in),
        INCH,
        ("location_in_parent_m", j.location_in_parent_m),
    )?;
    let lc = ctx.pick(
        &path,
        ("location_in_child_in", j.location_in_child_in),
        INCH,
        ("location_in_child_m", j.location_in_child_m),
    )?;
    for l in [&lp, &lc] {
        l.within(
            ctx,
            crate::limits::MAX_SEGMENT_OFFSET_M,
            "m",
            "MAX_SEGMENT_OFFSET_M",
            "a joint that far from a segment's C.G. is on no part of it",
        )?;
    }
    let fp =
        ctx.rotation(&format!("{path}parent_frame_yaw_pitch_roll_deg"), j.parent_frame_yaw_pitch_roll_deg)?;
    let fc =
        ctx.rotation(&format!("{path}child_frame_yaw_pitch_roll_deg"), j.child_frame_yaw_pitch_roll_deg)?;
    let kind = j.kind;
    Ok(Joint {
        name: j.name.clone(),
        parent,
        child,
        kind,
        location_in_parent_m: vec3(lp.si),
        location_in_child_m: vec3(lc.si),
        frame_in_parent: fp,
        frame_in_child: fc,
        resistance: resistance(ctx, &format!("{path}resistance."), &j.resistance, j.kind, torque_ids)?,
    })
}

/// Checks that the joints form a tree rooted at `root` (one parent per non-root segment, none for the root,
/// no cycles, all reachable) and returns the joints in breadth-first order.
pub(super) fn tree_order(
    ctx: &Ctx,
    segments: &[Segment],
    joints: &[Joint],
    root: usize,
) -> Result<Vec<usize>> {
    let n = segments.len();
    let mut parent_joint: Vec<Option<usize>> = vec![None; n];
    for (i, j) in joints.iter().enumerate() {
        if j.child == root {
            return Err(ctx.err(
                format!("joints[{i}].child"),
                format!("`{ROOT}` is the root and cannot be a child (joint `{}`)", j.name),
            ));
        }
        if let Some(k) = parent_joint[j.child] {
            return Err(ctx.err(
                format!("joints[{i}].child"),
                format!(
                    "segment `{}` already has a parent through joint `{}`",
                    segments[j.child].name, joints[k].name
                ),
            ));
        }
        parent_joint[j.child] = Some(i);
    }
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, j) in joints.iter().enumerate() {
        children[j.parent].push(i);
    }
    let mut order = Vec::with_capacity(joints.len());
    let mut seen = vec![false; n];
    seen[root] = true;
    let mut queue = VecDeque::from([root]);
    while let Some(s) = queue.pop_front() {
        for &j in &children[s] {
            order.push(j);
            seen[joints[j].child] = true;
            queue.push_back(joints[j].child);
        }
    }
    if let Some(lost) = seen.iter().position(|s| !s) {
        // Follow parents from the unreachable segment: either a cycle or a segment with no parent.
        let mut chain = vec![lost];
        let mut visited = HashSet::from([lost]);
        let mut s = lost;
        while let Some(j) = parent_joint[s] {
            s = joints[j].parent;
            chain.push(s);
            if !visited.insert(s) {
                let names: Vec<&str> = chain.iter().map(|&k| segments[k].name.as_str()).collect();
                return Err(ctx.err("joints", format!("joints form a cycle: {}", names.join(" <- "))));
            }
        }
        return Err(ctx.err(
            "joints",
            format!("segment `{}` is not connected to the root `{ROOT}` by joints", segments[s].name),
        ));
    }
    Ok(order)
}

pub(super) fn posture(ctx: &Ctx, p: &PostureSpec, seg: &HashMap<&str, usize>, n: usize) -> Result<Posture> {
    let root = ctx.pick(
        "posture.",
        ("root_position_in", p.root_position_in),
        INCH,
        ("root_position_m", p.root_position_m),
    )?;
    let (origin, frame) = match &p.frame {
        PostureFrameSpec::Seat => (Vector3::zeros(), Rotation3::identity()),
        PostureFrameSpec::Inertial { seat_origin_in, seat_yaw_pitch_roll_deg } => {
            ctx.finite("posture.frame.seat_origin_in", seat_origin_in)?;
            (
                vec3(*seat_origin_in) * INCH,
                ctx.rotation("posture.frame.seat_yaw_pitch_roll_deg", *seat_yaw_pitch_roll_deg)?,
            )
        }
    };
    let mut orientations: Vec<Option<Rotation3<f64>>> = vec![None; n];
    for (i, o) in p.orientations.iter().enumerate() {
        let field = format!("posture.orientations[{i}].segment");
        let k = *seg
            .get(o.segment.as_str())
            .ok_or_else(|| ctx.err(&field, format!("no segment named `{}`", o.segment)))?;
        if orientations[k].is_some() {
            return Err(ctx.err(field, format!("segment `{}` given twice", o.segment)));
        }
        let r =
            ctx.rotation(&format!("posture.orientations[{i}].yaw_pitch_roll_deg"), o.yaw_pitch_roll_deg)?;
        orientations[k] = Some(frame.inverse() * r);
    }
    let orientations = orientations
        .into_iter()
        .enumerate()
        .map(|(k, o)| {
            o.ok_or_else(|| ctx.err("posture.orientations", format!("no orientation for segment {k}")))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Posture { root_position_m: frame.inverse() * (vec3(root.si) - origin), orientations })
}
