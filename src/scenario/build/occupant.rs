//! The occupant as engine bodies and joints: extra pitches on the posture, the bodies (root first)
//! with the seat file's extra ellipsoids, the joints with their resistance, and the alignment of pin
//! axes.

use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use std::collections::BTreeMap;

use super::laws::spring;
use crate::forces::joint::{AngularSpring, ElasticLaw, JointDamping, ResistanceLaw};
use crate::model::assembly::desc::{BodyDesc, ContactEllipsoid, JointDesc};
use crate::model::body::{Occupant, Posture, Seat};
use crate::spec::choice::JointKind;
use crate::spec::scenario::{JointNeutral, ScenarioSpec};
use crate::{Error, Result};

/// A rotation matrix as the engine's unit quaternion.
pub(super) fn quat(r: &Rotation3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(r)
}

/// Apply the extra pitches to a posture: each named segment and its distal segments turn about the
/// seat's y axis.
pub(super) fn pitched(
    occ: &Occupant,
    posture: &Posture,
    pitch_deg: &BTreeMap<String, f64>,
    src: &str,
) -> Result<Posture> {
    let mut p = posture.clone();
    for (seg, deg) in pitch_deg {
        let i = occ.segment_index(seg).ok_or_else(|| {
            Error::invalid(src, format!("pitch_deg.{seg}"), format!("no segment `{seg}` in {}", occ.name))
        })?;
        let r = Rotation3::from_axis_angle(&Vector3::y_axis(), deg.to_radians());
        let mut stack = vec![i];
        while let Some(b) = stack.pop() {
            p.orientations[b] = r * p.orientations[b];
            stack.extend(occ.joints.iter().filter(|j| j.parent == b).map(|j| j.child));
        }
        if i == occ.root {
            return Err(Error::invalid(
                src,
                format!("pitch_deg.{seg}"),
                "the root segment cannot be pitched (move the whole posture instead)",
            ));
        }
    }
    Ok(p)
}

/// Turn each pin joint's child frame by the smallest rotation that lays its pin axis on the
/// parent's in the initial posture (`align_pin_axes`: ATB reads cards G as given and a deck may
/// leave a pin-jointed segment off its parent's pin axis; the rapier pin needs them aligned). The
/// posture is kept; a note names each joint turned and by how much.
pub(super) fn align_pin_axes(bodies: &[BodyDesc], joints: &mut [JointDesc], notes: &mut Vec<String>) {
    let orientation = |name: &str| bodies.iter().find(|b| b.name == name).map(|b| b.orientation);
    for jd in joints.iter_mut() {
        let (Some(axis), Some(given)) = (jd.pin_axis, jd.frame_in_child) else { continue };
        let (Some(op), Some(oc)) = (orientation(&jd.parent), orientation(&jd.child)) else { continue };
        let ap = op * jd.frame_in_parent * axis.into_inner();
        let ac = oc * given * axis.into_inner();
        let angle = ap.angle(&ac);
        if angle > 1e-12 {
            let turn = UnitQuaternion::rotation_between(&ac, &ap).unwrap_or_else(UnitQuaternion::identity);
            jd.frame_in_child = Some(oc.inverse() * turn * oc * given);
            notes.push(format!("pin joint {}: its axis in the child lay {:.3} deg off the parent's in the initial posture; the child's joint frame is turned onto it (align_pin_axes)", jd.name, angle.to_degrees()));
        }
    }
}

/// Extra ellipsoid index (into the seat's `extra_ellipsoids`) -> (body name, index in its ellipsoids).
pub(super) type EllipsoidIndex = BTreeMap<usize, (String, usize)>;

/// The occupant's bodies in `posture` (root first), with the seat file's extra ellipsoids attached.
pub(super) fn bodies(occ: &Occupant, seat: &Seat, posture: &Posture) -> (Vec<BodyDesc>, EllipsoidIndex) {
    let pos = occ.segment_positions_m(posture);
    // root first
    let mut order = vec![occ.root];
    order.extend((0..occ.segments.len()).filter(|&i| i != occ.root));
    let mut ell_index = EllipsoidIndex::new();
    let mut bodies = Vec::new();
    for &i in &order {
        let s = &occ.segments[i];
        let mut ellipsoids = vec![ContactEllipsoid {
            centre: s.ellipsoid.centre_m,
            rotation: quat(&s.ellipsoid.orientation),
            semi_axes: s.ellipsoid.semi_axes_m,
        }];
        for (k, x) in seat.extra_ellipsoids.iter().enumerate().filter(|(_, x)| x.segment == s.name) {
            ell_index.insert(k, (s.name.clone(), ellipsoids.len()));
            ellipsoids.push(ContactEllipsoid {
                centre: x.ellipsoid.centre_m,
                rotation: quat(&x.ellipsoid.orientation),
                semi_axes: x.ellipsoid.semi_axes_m,
            });
        }
        bodies.push(BodyDesc {
            name: s.name.clone(),
            mass: s.mass_kg,
            principal_inertia: s.principal_moments_kg_m2,
            principal_axes: quat(&s.principal_axes),
            position: pos[i],
            orientation: quat(&posture.orientations[i]),
            ellipsoids,
        });
    }
    (bodies, ell_index)
}

/// The occupant's joints with their resistance (spring cards or E.7 tables); a note names the E.7 joints.
/// The springs' neutral: the scenario's `joint_neutral`, else the posture's (`posture_neutral`), else
/// the occupant file's.
pub(super) fn joints(
    spec: &ScenarioSpec,
    occ: &Occupant,
    posture_neutral: Option<JointNeutral>,
    notes: &mut Vec<String>,
) -> Result<Vec<JointDesc>> {
    let neutral = spec.joint_neutral.or(posture_neutral).unwrap_or(match occ.spring_neutral {
        crate::spec::occupant::SpringNeutral::JointFrames => JointNeutral::Deck,
        crate::spec::occupant::SpringNeutral::InitialPosture => JointNeutral::Posture,
    });
    let mut joints = Vec::new();
    let mut e7 = Vec::new();
    for j in &occ.joints {
        let r = &j.resistance;
        let damping = JointDamping::new(
            r.viscous_n_m_s_per_rad,
            r.coulomb_n_m,
            if r.coulomb_full_speed_rad_s > 0.0 { r.coulomb_full_speed_rad_s } else { 1.0 },
        )?;
        let refused = |what: &str| {
            Error::invalid(
                &occ.name,
                format!("joint {}", j.name),
                format!("joint-torque functions on {what} are not supported"),
            )
        };
        if r.torsion.as_ref().is_some_and(|t| t.torque_function.is_some()) {
            return Err(refused("torsion"));
        }
        let (pin_axis, res_kind) = match &j.kind {
            JointKind::Ball => {
                let torsion = match &r.torsion {
                    Some(t) => spring(t)?,
                    None => AngularSpring::new([0.0; 3], f64::MAX, [0.0; 3], 0.0)?,
                };
                let kind = match r.flexure.torque_function {
                    Some(k) => {
                        e7.push(format!("{} (function {})", j.name, occ.torque_functions[k].id));
                        ElasticLaw::BallTable { flexure: occ.torque_functions[k].table.clone(), torsion }
                    }
                    None => ElasticLaw::Ball { flexure: spring(&r.flexure)?, torsion },
                };
                (None, kind)
            }
            JointKind::Pin => {
                let kind = match r.flexure.torque_function {
                    Some(k) => {
                        e7.push(format!("{} (function {}, pin)", j.name, occ.torque_functions[k].id));
                        ElasticLaw::PinTable {
                            axis: Vector3::y_axis(),
                            flexure: occ.torque_functions[k].table.clone(),
                        }
                    }
                    None => ElasticLaw::Pin { axis: Vector3::y_axis(), spring: spring(&r.flexure)? },
                };
                (Some(Vector3::y_axis()), kind)
            }
        };
        joints.push(JointDesc {
            name: j.name.clone(),
            parent: occ.segments[j.parent].name.clone(),
            child: occ.segments[j.child].name.clone(),
            point_in_parent: j.location_in_parent_m,
            point_in_child: j.location_in_child_m,
            frame_in_parent: quat(&j.frame_in_parent),
            frame_in_child: match neutral {
                JointNeutral::Deck => Some(quat(&j.frame_in_child)),
                JointNeutral::Posture => None,
            },
            pin_axis,
            resistance: Some(ResistanceLaw { kind: res_kind, damping }),
        });
    }
    if !e7.is_empty() {
        notes.push(format!(
            "flexure of joints {} from ATB E.7 joint-torque functions (tables of flexure angle and azimuth): not conservative, so the energy record stores no elastic energy for them",
            e7.join(", ")
        ));
    }

    Ok(joints)
}
