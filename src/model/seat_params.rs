//! A seat's first-class geometric parameters, read from and written into its planes and anchors:
//! the back angle, the pan angle and the belt-anchor offsets (the scenario's `back_angle_deg`,
//! `pan_angle_deg`, `anchor_offset_m`).
//!
//! - **Back angle** \[deg\]: the recline of the back from the aircraft vertical (the ground frame's z
//!   axis at t = 0), positive with the top rearward: `atan2(-n_z, n_x)` of the back plane's normal
//!   `n` in the aircraft frame. ACES II: 13.0 (the seat pitched 13 deg, the back square to the seat
//!   frame; the deck's plane title says "BACK PANEL. 13 DEGR").
//! - **Pan angle** \[deg\]: the cushion plane's angle from the aircraft horizontal, positive with the
//!   front edge up: `atan2(-n_x, -n_z)` of its normal. ACES II: 6.0 ("SEAT. 6 DEGREE OFF H").
//! - The **back** is the first plane with role [`PlaneRole::Back`], the **pan** the first with role
//!   [`PlaneRole::Cushion`] (see [`crate::model::role`]).
//! - Setting an angle turns planes about the seat's y axis through the **hinge**: the point on the
//!   centre line (y = 0) where the back and pan planes meet (ACES II: the seat reference point).
//!   The back angle turns every back and head-pad plane, the pan angle every cushion plane, by the
//!   difference between the wanted angle and the file's. A positive turn about +y tips x toward -z
//!   (ATB's pitch sign): it reclines a back and raises a pan's front. Belt anchors, the seat's
//!   ellipsoids and the occupant's posture are not moved (a steeper back starts the settle with
//!   the torso against it).
//! - **Anchor offsets** \[m\], seat frame: every belt point on the seat moves by `(dx, ±dy, dz)`,
//!   `dy` outward from the centre line (its sign follows the anchor's side; an anchor on the line
//!   keeps its y).

use nalgebra::{Matrix2, Rotation3, Vector2, Vector3};

use crate::model::body::{Plane, Seat};
use crate::model::role::plane_roles;
use crate::spec::choice::PlaneRole;
use crate::{Error, Result};

/// The seat's back and pan as first-class parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatGeometry {
    /// Index of the back plane in `seat.planes`.
    pub back: usize,
    /// Index of the pan (cushion) plane.
    pub pan: usize,
    /// Back angle \[deg\] (see the module doc).
    pub back_angle_deg: f64,
    /// Pan angle \[deg\].
    pub pan_angle_deg: f64,
    /// The hinge, seat frame \[m\] (y = 0).
    pub hinge_m: Vector3<f64>,
}

/// The plane's normal in the aircraft (ground at t = 0) frame.
fn normal_aircraft(seat: &Seat, p: &Plane) -> Vector3<f64> {
    let (n, _) = crate::model::role::in_seat_frame(seat, p);
    seat.initial_pose.orientation * n
}

/// The back, the pan, their angles and hinge; an error naming `src` when the seat has no back or no
/// cushion plane, or the two are parallel in the x-z plane.
pub fn seat_geometry(seat: &Seat, src: &str) -> Result<SeatGeometry> {
    let roles = plane_roles(seat);
    let first = |r: PlaneRole| roles.iter().position(|x| x.role == r);
    let back = first(PlaneRole::Back).ok_or_else(|| {
        Error::invalid(src, "planes", "no plane has the role Back (give one `role: Some(Back)`)")
    })?;
    let pan = first(PlaneRole::Cushion).ok_or_else(|| {
        Error::invalid(src, "planes", "no plane has the role Cushion (give one `role: Some(Cushion)`)")
    })?;
    let nb = normal_aircraft(seat, &seat.planes[back]);
    let np = normal_aircraft(seat, &seat.planes[pan]);
    // the hinge: both planes' equations n . x = n . p0 at y = 0, seat frame
    let (bn, bo) = crate::model::role::in_seat_frame(seat, &seat.planes[back]);
    let (pn, po) = crate::model::role::in_seat_frame(seat, &seat.planes[pan]);
    let m = Matrix2::new(bn.x, bn.z, pn.x, pn.z);
    let rhs = Vector2::new(bn.dot(&bo[0]), pn.dot(&po[0]));
    let xz = m.try_inverse().map(|inv| inv * rhs).filter(|v| v.iter().all(|c| c.is_finite())).ok_or_else(
        || Error::invalid(src, "planes", "the back and pan planes do not meet on the centre line (parallel)"),
    )?;
    Ok(SeatGeometry {
        back,
        pan,
        back_angle_deg: (-nb.z).atan2(nb.x).to_degrees(),
        pan_angle_deg: (-np.x).atan2(-np.z).to_degrees(),
        hinge_m: Vector3::new(xz.x, 0.0, xz.y),
    })
}

/// Turn seat plane `p` by `r` about `hinge` (seat frame).
fn turn(p: &mut Plane, r: &Rotation3<f64>, hinge: &Vector3<f64>) {
    p.origin_m = hinge + r * (p.origin_m - hinge);
    p.edge_a_m = r * p.edge_a_m;
    p.edge_b_m = r * p.edge_b_m;
    p.normal = nalgebra::Unit::new_normalize(r * p.normal.into_inner());
}

/// Set the back angle and/or the pan angle \[deg\] (`None` keeps the file's) and move the anchors by
/// `anchor_offset_m`; notes say what changed. Only seat-owned planes turn.
pub fn apply(
    seat: &mut Seat,
    back_angle_deg: Option<f64>,
    pan_angle_deg: Option<f64>,
    anchor_offset_m: [f64; 3],
    src: &str,
) -> Result<Vec<String>> {
    let mut notes = Vec::new();
    if back_angle_deg.is_some() || pan_angle_deg.is_some() {
        let g = seat_geometry(seat, src)?;
        let roles = plane_roles(seat);
        let owned: Vec<bool> =
            seat.planes.iter().map(|p| p.owner == crate::spec::choice::PlaneOwner::Seat).collect();
        for (want, have, which, name) in [
            (back_angle_deg, g.back_angle_deg, &[PlaneRole::Back, PlaneRole::HeadPad][..], "back angle"),
            (pan_angle_deg, g.pan_angle_deg, &[PlaneRole::Cushion][..], "pan angle"),
        ] {
            let Some(want) = want else { continue };
            let delta = (want - have).to_radians();
            let r = Rotation3::from_axis_angle(&Vector3::y_axis(), delta);
            let turned: Vec<usize> =
                (0..seat.planes.len()).filter(|&k| which.contains(&roles[k].role) && owned[k]).collect();
            for &k in &turned {
                turn(&mut seat.planes[k], &r, &g.hinge_m);
            }
            let ids: Vec<String> = turned.iter().map(|&k| seat.planes[k].id.to_string()).collect();
            notes.push(format!(
                "{name} {want:.2} deg (the seat file's {have:.2} deg): planes {} turned {:+.2} deg about the seat's y axis through the hinge ({:.1}, 0, {:.1}) mm",
                ids.join(", "),
                delta.to_degrees(),
                g.hinge_m.x * 1e3,
                g.hinge_m.z * 1e3
            ));
        }
    }
    if anchor_offset_m != [0.0; 3] {
        let [dx, dy, dz] = anchor_offset_m;
        let mut n = 0;
        if let Some(h) = &mut seat.harness {
            for b in &mut h.belts {
                for p in b.points.iter_mut().filter(|p| p.segment == seat.body.name) {
                    let side = if p.location_m.y > 0.0 {
                        1.0
                    } else if p.location_m.y < 0.0 {
                        -1.0
                    } else {
                        0.0
                    };
                    p.location_m += Vector3::new(dx, side * dy, dz);
                    n += 1;
                }
            }
        }
        notes.push(format!(
            "{n} seat belt anchors moved by ({:.1}, +-{:.1} outward, {:.1}) mm (seat frame)",
            dx * 1e3,
            dy * 1e3,
            dz * 1e3
        ));
    }
    Ok(notes)
}
