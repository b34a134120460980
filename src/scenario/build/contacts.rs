//! The seat's contact planes in the engine frame (and which are the cushion) and the plane-segment
//! and segment-segment contact allocations.

use nalgebra::Vector3;

use super::laws::{friction, law};
use super::occupant::EllipsoidIndex;
use crate::forces::ellipsoid::ContactPlane;
use crate::model::assembly::desc::{EdgeRule, EllipsoidContactDesc, PlaneContactDesc, SeatPlane};
use crate::model::body::Seat;
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::PlaneRole;
use crate::spec::scenario::{ContactPoint, PlaneEdges, ScenarioSpec};
use crate::{Error, Result};

/// The seat file's planes in their frames (seat planes in the seat frame; aircraft and ground planes,
/// given in the aircraft frame, turned into the engine frame at t = 0) and the indices of the seat pans
/// (the planes whose role is `Cushion`, see `body::role`).
pub(super) fn seat_planes(seat: &Seat, src: &str) -> Result<(Vec<SeatPlane>, Vec<usize>)> {
    let r_seat = seat.initial_pose.orientation;
    let p_seat = seat.initial_pose.position_m;
    let to_seat = |x: &Vector3<f64>| r_seat.inverse() * (x - p_seat);
    let mut planes = Vec::new();
    let roles = crate::model::role::plane_roles(seat);
    let mut pan = Vec::new();
    for (k, p) in seat.planes.iter().enumerate() {
        let frame = p.owner;
        // aircraft and ground planes are given in the aircraft frame, which is the ground frame at t = 0
        let (p1, p2, p3) = if frame == PlaneOwner::Seat {
            (p.origin_m, p.origin_m + p.edge_a_m, p.origin_m + p.edge_b_m)
        } else {
            (to_seat(&p.origin_m), to_seat(&(p.origin_m + p.edge_a_m)), to_seat(&(p.origin_m + p.edge_b_m)))
        };
        let plane = ContactPlane::parallelogram(p1, p2, p3)
            .map_err(|e| Error::invalid(src, format!("seat plane {}", p.id), e.to_string()))?;
        let sp = SeatPlane { name: format!("{} {}", p.id, p.name.trim()), plane, frame };
        if roles[k].role == PlaneRole::Cushion {
            pan.push(k);
        }
        planes.push(sp);
    }
    Ok((planes, pan))
}

/// Plane-segment and segment-segment contact allocations (the cushion scale on the pans).
pub(super) fn contacts(
    spec: &ScenarioSpec,
    seat: &Seat,
    planes: &[SeatPlane],
    pan: &[usize],
    ell_index: &EllipsoidIndex,
) -> Result<(Vec<PlaneContactDesc>, Vec<EllipsoidContactDesc>)> {
    // errors name the seat file and the contact (the contacts are the seat's)
    let seat_src = spec.seat.as_str();
    let own = |seg: &str, extra: Option<usize>| -> Result<usize> {
        match extra {
            None => Ok(0),
            Some(k) => ell_index.get(&k).filter(|(b, _)| b == seg).map(|(_, i)| *i).ok_or_else(|| {
                Error::invalid(seat_src, "contacts", format!("extra ellipsoid {k} does not belong to {seg}"))
            }),
        }
    };
    let in_contact = |e: Error, list: &str, a: &str, b: &str| match e {
        Error::Invalid { source_name, field, msg } if source_name == seat_src => {
            Error::invalid(seat_src, format!("{list} {a} / {b}, {field}"), msg)
        }
        e => Error::invalid(seat_src, format!("{list} {a} / {b}"), e.to_string()),
    };
    let mut plane_contacts = Vec::new();
    for c in &seat.plane_contacts {
        let scale = if pan.contains(&c.plane) { spec.cushion_scale } else { 1.0 };
        plane_contacts.push(PlaneContactDesc {
            plane: planes[c.plane].name.clone(),
            body: c.segment.clone(),
            ellipsoid: own(&c.segment, c.ellipsoid)?,
            law: law(seat, seat_src, &c.law, scale)
                .map_err(|e| in_contact(e, "plane_contacts", &c.segment, &planes[c.plane].name))?,
            friction: friction(seat, c.friction)
                .map_err(|e| in_contact(e, "plane_contacts", &c.segment, &planes[c.plane].name))?,
            rho: match spec.contact_point {
                // ATB's PLELP: the point of application from the friction function's fifth value (E.2 D4)
                ContactPoint::Deck => c.friction.map_or(0.0, |i| seat.functions[i].d4.clamp(0.0, 1.0)),
                ContactPoint::Deepest => 0.0,
            },
            edges: match spec.plane_edges {
                // ATB's PLELP: a positive edge-test field (card F.1) calls PLEDG, 0 tests the point
                // of application against the edges, -1 and -2 skip the edge test (the ACES II feet
                // on the floor)
                PlaneEdges::Deck if c.edge_test > 0 => EdgeRule::Section,
                PlaneEdges::Deck if c.edge_test < 0 => EdgeRule::Unbounded,
                _ => EdgeRule::Point,
            },
        });
    }
    let mut ellipsoid_contacts = Vec::new();
    if spec.segment_contacts {
        for c in &seat.segment_contacts {
            ellipsoid_contacts.push(EllipsoidContactDesc {
                body_a: c.segment_a.clone(),
                ellipsoid_a: own(&c.segment_a, c.ellipsoid_a)?,
                body_b: c.segment_b.clone(),
                ellipsoid_b: own(&c.segment_b, c.ellipsoid_b)?,
                law: law(seat, seat_src, &c.law, 1.0)
                    .map_err(|e| in_contact(e, "segment_contacts", &c.segment_a, &c.segment_b))?,
                friction: friction(seat, c.friction)
                    .map_err(|e| in_contact(e, "segment_contacts", &c.segment_a, &c.segment_b))?,
            });
        }
    }
    Ok((plane_contacts, ellipsoid_contacts))
}
