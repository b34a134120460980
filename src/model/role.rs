//! What each seat plane is for: its role (cushion, back, head pad, side, floor, ...), given in the
//! seat file (`role: Some(Back)` on a plane) or derived from the plane's owner and geometry.
//!
//! ATB decks name planes only by a free title, so a transcribed deck (`seats/aces2.ron`, which must
//! stay equal to the import of ATB's deck) carries no roles; egress derives them. The rules, in the
//! seat frame (x forward, y right, z down; aircraft and ground planes turned into it by the seat's
//! initial attitude), with `n` the plane's unit normal (its contact side):
//!
//! 1. `|n.y| > 0.7`: [`PlaneRole::Side`].
//! 2. `n.z < -0.7` (facing up): [`PlaneRole::Cushion`] for a seat plane, [`PlaneRole::Floor`] for an
//!    aircraft or ground plane (floor, rudder pedals: what the feet stand on).
//! 3. `n.x > 0.7` (facing forward), seat planes: [`PlaneRole::Front`] when the plane reaches more
//!    than 1 in below the seat reference point (a calf panel under the pan's front edge);
//!    [`PlaneRole::HeadPad`] when all of it lies more than 20 in above the seat reference point;
//!    otherwise [`PlaneRole::Back`].
//! 4. Anything else: [`PlaneRole::Other`] (canopy, firewall, rails).
//!
//! On the ACES II deck the rules give the roles its titles name ("SEAT." cushion, "BACK PANEL"
//! back, "HEAD PAD" head pad, "SEAT FRONT PANEL" front, the "SIDE" planes sides, "FLOOR" and
//! "RUDDER PEDALS" floor); `tests/seat_schema.rs` checks that. A role given in the file wins.

use nalgebra::Vector3;

use crate::model::body::{Plane, Seat};
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::PlaneRole;
use crate::units::INCH;

/// A plane's role and whether the seat file gave it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RoleOf {
    /// The role.
    pub role: PlaneRole,
    /// True when the file gave it (`role:`), false when derived by the rules above.
    pub given: bool,
}

/// The plane's unit normal and corners in the seat frame at t = 0.
pub fn in_seat_frame(seat: &Seat, p: &Plane) -> (Vector3<f64>, [Vector3<f64>; 4]) {
    let r = seat.initial_pose.orientation;
    let (o, a, b) = (p.origin_m, p.edge_a_m, p.edge_b_m);
    let corners = [o, o + a, o + a + b, o + b];
    match p.owner {
        PlaneOwner::Seat => (p.normal.into_inner(), corners),
        PlaneOwner::Aircraft | PlaneOwner::Ground => {
            let x0 = seat.initial_pose.position_m;
            (r.inverse() * p.normal.into_inner(), corners.map(|c| r.inverse() * (c - x0)))
        }
    }
}

/// The role the rules derive for plane `p` of `seat`.
fn derived_role(seat: &Seat, p: &Plane) -> PlaneRole {
    let (n, corners) = in_seat_frame(seat, p);
    let on_seat = p.owner == PlaneOwner::Seat;
    let lowest = corners.iter().map(|c| c.z).fold(f64::NEG_INFINITY, f64::max);
    if n.y.abs() > 0.7 {
        PlaneRole::Side
    } else if n.z < -0.7 {
        if on_seat {
            PlaneRole::Cushion
        } else {
            PlaneRole::Floor
        }
    } else if n.x > 0.7 && on_seat {
        if lowest > 1.0 * INCH {
            PlaneRole::Front
        } else if lowest < -20.0 * INCH {
            PlaneRole::HeadPad
        } else {
            PlaneRole::Back
        }
    } else {
        PlaneRole::Other
    }
}

/// Every plane's role, in the seat's plane order.
pub fn plane_roles(seat: &Seat) -> Vec<RoleOf> {
    seat.planes
        .iter()
        .map(|p| match p.role {
            Some(role) => RoleOf { role, given: true },
            None => RoleOf { role: derived_role(seat, p), given: false },
        })
        .collect()
}
