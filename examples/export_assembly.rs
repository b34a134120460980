//! Print the settled default assembly (GEBOD 50th male in the ACES II seat) as JSON on stdout, for the
//! peer benchmark in `bench/peer/` (which rebuilds it as a MuJoCo model).
//!
//! `cargo run --release --example export_assembly > bench/peer/assembly.json`
//!
//! Frames are egress's (ATB: x forward, y right, z down; every body frame at its C.G.). Quaternions are
//! written `[w, x, y, z]` (MuJoCo's order); vectors as `[x, y, z]`; SI units.

use egress::forces::contact::ForceLaw;
use egress::forces::joint::ElasticLaw;
use egress::model::assembly::desc::BeltPointDesc;
use egress::scenario::build::build;
use egress::scenario::settle::settle;
use egress::spec::scenario::ScenarioSpec;
use nalgebra::{UnitQuaternion, Vector3};
use serde_json::{json, Value};

fn v3(v: &Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

fn q(q: &UnitQuaternion<f64>) -> Value {
    json!([q.w, q.i, q.j, q.k])
}

/// Secant tension [N] of a belt law at `strain` (loading branch / static term), for a linear stand-in.
fn belt_tension_at(law: &ForceLaw, strain: f64) -> f64 {
    match law {
        ForceLaw::Hysteretic { loading, .. } => loading.eval(strain),
        ForceLaw::RateDependent { f1, .. } => f1.eval(strain),
    }
}

fn main() {
    let spec = ScenarioSpec::default_for("gebod-50m", "aces2");
    let sc = build(&spec, "export_assembly").expect("build");
    let (settled, _) = settle(&sc, spec.settle_max_s).expect("settle");
    let d = settled.assembly.desc();

    let bodies: Vec<Value> = d
        .bodies
        .iter()
        .map(|b| {
            json!({
                "name": b.name,
                "mass": b.mass,
                "principal_inertia": v3(&b.principal_inertia),
                "principal_axes": q(&b.principal_axes),
                "position": v3(&b.position),
                "orientation": q(&b.orientation),
                "ellipsoids": b.ellipsoids.iter().map(|e| json!({
                    "centre": v3(&e.centre),
                    "rotation": q(&e.rotation),
                    "semi_axes": v3(&e.semi_axes),
                })).collect::<Vec<_>>(),
            })
        })
        .collect();

    let joints: Vec<Value> = d
        .joints
        .iter()
        .map(|j| {
            let kind = match j.pin_axis {
                None => json!({"type": "Ball"}),
                Some(axis) => json!({"type": "Pin", "axis": v3(&axis.into_inner())}),
            };
            json!({
                "name": j.name,
                "parent": j.parent,
                "child": j.child,
                "point_in_parent": v3(&j.point_in_parent),
                "point_in_child": v3(&j.point_in_child),
                "frame_in_parent": q(&j.frame_in_parent),
                "kind": kind,
                // Linear terms of the joint resistance (the cubic terms, the stops and Coulomb damping
                // are not exported): spring c1 [N m/rad] (ball: flexure; torsion separately) and
                // viscous damping [N m s/rad]. An ATB E.7 flexure (ball or pin) has no linear term: null.
                "resistance": j.resistance.as_ref().map(|r| {
                    let (c1, torsion_c1) = match &r.kind {
                        ElasticLaw::Ball { flexure, torsion } => (Some(flexure.spring[0]), Some(torsion.spring[0])),
                        ElasticLaw::BallTable { torsion, .. } => (None, Some(torsion.spring[0])),
                        ElasticLaw::Pin { spring, .. } => (Some(spring.spring[0]), None),
                        ElasticLaw::PinTable { .. } => (None, None),
                    };
                    json!({"spring_c1": c1, "torsion_c1": torsion_c1, "viscous": r.damping.viscous,
                           "coulomb": r.damping.coulomb})
                }),
            })
        })
        .collect();

    let planes: Vec<Value> = d
        .seat
        .planes
        .iter()
        .map(|p| {
            let extent = p.plane.extent.as_ref().map(
                |r| json!({ "corner": v3(&r.corner), "edge_a": v3(&r.edge_a), "edge_b": v3(&r.edge_b) }),
            );
            json!({
                "name": p.name,
                "point": v3(&p.plane.point),
                "normal": v3(&p.plane.normal.into_inner()),
                "frame": format!("{:?}", p.frame),
                "extent": extent,
            })
        })
        .collect();

    let anchors: Vec<Value> =
        d.seat.anchors.iter().map(|a| json!({"name": a.name, "point": v3(&a.point)})).collect();

    let belts: Vec<Value> = d
        .belts
        .iter()
        .map(|b| {
            let points: Vec<Value> = b
                .points
                .iter()
                .map(|p| match p {
                    BeltPointDesc::Seat(name) => {
                        let a = d.seat.anchors.iter().find(|a| &a.name == name).expect("anchor resolves");
                        json!({"seat_anchor": name, "point": v3(&a.point)})
                    }
                    BeltPointDesc::Body(body, pt) => json!({"body": body, "point": v3(pt)}),
                })
                .collect();
            let strain = 0.05;
            let tension = belt_tension_at(&b.belt.law, strain);
            json!({
                "name": b.name,
                "points": points,
                "reference_length": b.belt.reference_length(),
                "slack": b.belt.slack,
                // Secant stiffness of the loading law at 5 % strain [N/m], for a linear stand-in.
                "secant_stiffness_n_per_m_at_5pct": tension / (strain * b.belt.reference_length()),
            })
        })
        .collect();

    let plane_contacts: Vec<Value> = d
        .plane_contacts
        .iter()
        .map(|c| json!({"plane": c.plane, "body": c.body, "ellipsoid": c.ellipsoid, "mu": c.friction.mu}))
        .collect();
    let ellipsoid_contacts: Vec<Value> = d
        .ellipsoid_contacts
        .iter()
        .map(|c| {
            json!({"body_a": c.body_a, "ellipsoid_a": c.ellipsoid_a, "body_b": c.body_b,
                   "ellipsoid_b": c.ellipsoid_b, "mu": c.friction.mu})
        })
        .collect();

    let motion = &d.motion;
    let out = json!({
        "name": d.name,
        "occupant": spec.occupant,
        "seat": spec.seat,
        "frame": "ATB seat frame: x forward, y right, z down; quaternions [w, x, y, z]; SI units",
        "dt_s": settled.settings.dt,
        "duration_s": settled.settings.duration_s,
        "gravity": v3(&d.gravity),
        "bodies": bodies,
        "joints": joints,
        "seat_planes": planes,
        "seat_anchors": anchors,
        "belts": belts,
        "plane_contacts": plane_contacts,
        "ellipsoid_contacts": ellipsoid_contacts,
        "seat_motion": {
            "time_s": motion.time_s(),
            "linear_accel": motion.linear().iter().map(v3).collect::<Vec<_>>(),
        },
    });
    println!("{}", serde_json::to_string_pretty(&out).expect("json"));
}
