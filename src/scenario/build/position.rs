//! The seating procedure (`--posture`, a [`PositioningSpec`]): the occupant's posture built as a seat
//! test seats a manikin, before the settle.
//!
//! 1. The posture file's segment angles replace the occupant file's (seat frame); the scenario's
//!    extra pitches (`pitch.<SEGMENT>_deg`) follow.
//! 2. Torso lean: the root and every segment not distal to a hip (a joint from the root to a `pan`
//!    segment) turn about the seat's y axis through the root's C.G.
//! 3. Placement: the whole body moves, alternately along the back plane's and the cushion plane's
//!    normals, until the nearest `back` ellipsoid is `back_gap_m` clear of the back and the nearest
//!    `pan` ellipsoid touches the cushion (alternating projections onto two non-parallel planes,
//!    converged to 1e-9 m).
//! 4. Reach, in the posture's order: each segment turned about its pivot joint until it is `gap_m`
//!    clear of the nearest plane of its role (the smallest turn that gives it): the thighs onto the
//!    cushion about the hips, the head onto the head pad about the lower neck, the feet onto the
//!    floor about the knees. A required reach that cannot be made within `max_turn_deg` is refused;
//!    another is left at its closest, with a note (a short occupant's feet hang).
//!
//! Only plane contacts the seat allocates count: a segment is placed against a plane of a role only
//! where the seat gives it a contact with that plane. Distances are those of the segment's own
//! ellipsoid to the unbounded plane (the ellipsoid's support along the normal): `d = n.(c - o) -
//! sqrt(sum_k (a_k (R^T n)_k)^2)`, positive when clear.
//!
//! Hand-written: no crate positions a multibody occupant against seat planes.

use nalgebra::{Rotation3, UnitQuaternion, Vector3};

use crate::forces::ellipsoid::{ellipsoid_ellipsoid, ContactPlane, PosedEllipsoid};
use crate::model::body::{Occupant, Posture, Seat};
use crate::model::role::{in_seat_frame, plane_roles};
use crate::spec::choice::PlaneRole;
use crate::spec::positioning::{Onto, PositioningSpec, ReachSpec};
use crate::{Error, Result};

/// Convergence of the placement and of the reach root finds \[m\].
const PLACE_TOL_M: f64 = 1e-9;
/// Step of the scan for the smallest turn that reaches a plane \[deg\].
const SCAN_STEP_DEG: f64 = 0.25;

/// One allocated (plane, segment) pair of a role: the plane's unit normal and a point on it, seat
/// frame \[m\].
#[derive(Debug, Clone, Copy)]
struct Face {
    normal: Vector3<f64>,
    point: Vector3<f64>,
    plane: usize,
}

/// The planes of `role` that the seat gives a contact with `segment`'s own ellipsoid.
fn faces(seat: &Seat, role: PlaneRole, segment: &str) -> Vec<Face> {
    let roles = plane_roles(seat);
    seat.plane_contacts
        .iter()
        .filter(|c| c.segment == segment && c.ellipsoid.is_none() && roles[c.plane].role == role)
        .map(|c| {
            let (normal, corners) = in_seat_frame(seat, &seat.planes[c.plane]);
            Face { normal, point: corners[0], plane: c.plane }
        })
        .collect()
}

/// Segment `i`'s own ellipsoid in `posture` (`pos`: the segment C.G.s of `posture`), seat frame.
fn posed(occ: &Occupant, posture: &Posture, pos: &[Vector3<f64>], i: usize) -> PosedEllipsoid {
    let e = &occ.segments[i].ellipsoid;
    PosedEllipsoid {
        centre: pos[i] + posture.orientations[i] * e.centre_m,
        rotation: UnitQuaternion::from_rotation_matrix(&(posture.orientations[i] * e.orientation)),
        semi_axes: e.semi_axes_m,
    }
}

/// Clearance of segment `i`'s own ellipsoid from face `f` in `posture` \[m\] (negative: penetration).
fn clearance(occ: &Occupant, posture: &Posture, pos: &[Vector3<f64>], i: usize, f: &Face) -> f64 {
    let e = posed(occ, posture, pos, i);
    f.normal.dot(&(e.centre - f.point)) - e.extent(&f.normal)
}

/// Whether segment `i`'s deepest point towards face `f` projects inside the plane's parallelogram
/// (`corners`: origin, origin + a, origin + a + b, origin + b).
fn deepest_inside(
    occ: &Occupant,
    posture: &Posture,
    pos: &[Vector3<f64>],
    i: usize,
    f: &Face,
    corners: &[Vector3<f64>; 4],
) -> bool {
    let deepest = posed(occ, posture, pos, i).support(&-f.normal);
    ContactPlane::parallelogram(corners[0], corners[1], corners[3])
        .map_or(true, |p| p.contains_projection(&deepest))
}

/// The nearest of `pairs` (segment index, face) in `posture`: its clearance \[m\] and the pair.
fn nearest(occ: &Occupant, posture: &Posture, pairs: &[(usize, Face)]) -> (f64, usize) {
    let pos = occ.segment_positions_m(posture);
    pairs
        .iter()
        .enumerate()
        .map(|(k, (i, f))| (clearance(occ, posture, &pos, *i, f), k))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
}

/// What the procedure did, for the run's notes.
pub(super) struct Positioned {
    /// The positioned posture.
    pub posture: Posture,
    /// One line per step.
    pub notes: Vec<String>,
}

/// The scenario's overrides of the posture file's seating values (`posture.*` keys).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct SeatingOverrides {
    /// `back_gap_m` \[m\].
    pub back_gap_m: Option<f64>,
    /// `torso_lean_deg` \[deg\].
    pub torso_lean_deg: Option<f64>,
    /// The head's `gap_m` \[m\].
    pub head_gap_m: Option<f64>,
}

/// The posture's segment angles on the occupant's posture (step 1, before the extra pitches).
pub(super) fn with_angles(occ: &Occupant, p: &PositioningSpec, file: &str) -> Result<Posture> {
    let mut posture = occ.posture.clone();
    for (k, o) in p.segment_angles.iter().enumerate() {
        let field = format!("segment_angles[{k}]");
        let i = occ.segment_index(&o.segment).ok_or_else(|| {
            Error::invalid(
                file,
                format!("{field}.segment"),
                format!("no segment `{}` in {}", o.segment, occ.name),
            )
        })?;
        let [yaw, pitch, roll] = o.yaw_pitch_roll_deg;
        if ![yaw, pitch, roll].iter().all(|v| v.is_finite() && v.abs() <= 360.0) {
            return Err(Error::invalid(
                file,
                format!("{field}.yaw_pitch_roll_deg"),
                "each angle must be finite and within +-360 deg",
            ));
        }
        posture.orientations[i] =
            Rotation3::from_euler_angles(roll.to_radians(), pitch.to_radians(), yaw.to_radians());
    }
    Ok(posture)
}

/// Segment indices of `names`, or an error naming `field`.
fn indices(occ: &Occupant, names: &[String], file: &str, field: &str) -> Result<Vec<usize>> {
    names
        .iter()
        .enumerate()
        .map(|(k, n)| {
            occ.segment_index(n).ok_or_else(|| {
                Error::invalid(file, format!("{field}[{k}]"), format!("no segment `{n}` in {}", occ.name))
            })
        })
        .collect()
}

/// Segment `i` and every segment distal to it.
fn subtree(occ: &Occupant, i: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut stack = vec![i];
    while let Some(b) = stack.pop() {
        out.push(b);
        stack.extend(occ.joints.iter().filter(|j| j.parent == b).map(|j| j.child));
    }
    out
}

/// Turn `segments` of `posture` by `deg` about the seat's y axis (their positions follow from the
/// root through the joints).
fn turn(posture: &mut Posture, segments: &[usize], deg: f64) {
    let r = Rotation3::from_axis_angle(&Vector3::y_axis(), deg.to_radians());
    for &b in segments {
        posture.orientations[b] = r * posture.orientations[b];
    }
}

/// Apply the seating procedure of `p` (steps 2-4) to `posture` in `seat`. `file` names the posture
/// file in errors.
pub(super) fn seat_occupant(
    occ: &Occupant,
    seat: &Seat,
    mut posture: Posture,
    p: &PositioningSpec,
    over: SeatingOverrides,
    file: &str,
) -> Result<Positioned> {
    let mut notes = Vec::new();
    let Some(s) = &p.seating else {
        for (key, given) in [
            ("posture_back_gap_m", over.back_gap_m.is_some()),
            ("posture_torso_lean_deg", over.torso_lean_deg.is_some()),
            ("posture_head_gap_m", over.head_gap_m.is_some()),
        ] {
            if given {
                return Err(Error::invalid(
                    file,
                    "seating",
                    format!(
                        "{key} is a parameter of the seating procedure, and posture `{}` has none",
                        p.name
                    ),
                ));
            }
        }
        notes.push(format!(
            "posture `{}`: the occupant file's root position and angles (no seating procedure)",
            p.name
        ));
        return Ok(Positioned { posture, notes });
    };
    let back_gap = over.back_gap_m.unwrap_or(s.back_gap_m);
    let lean = over.torso_lean_deg.unwrap_or(s.torso_lean_deg);
    let check_gap = |field: &str, v: f64| -> Result<()> {
        if !(v.is_finite() && (0.0..=crate::limits::MAX_POSTURE_GAP_M).contains(&v)) {
            return Err(Error::invalid(
                file,
                field,
                format!("{v} m: a clearance must lie in [0, {} m]", crate::limits::MAX_POSTURE_GAP_M),
            ));
        }
        Ok(())
    };
    check_gap("seating.back_gap_m", back_gap)?;
    if !(lean.is_finite() && lean.abs() <= 45.0) {
        return Err(Error::invalid(
            file,
            "seating.torso_lean_deg",
            format!("{lean} deg: must lie within +-45 deg"),
        ));
    }
    // 2. torso lean
    let back = indices(occ, &s.back, file, "seating.back")?;
    let pan = indices(occ, &s.pan, file, "seating.pan")?;
    if lean != 0.0 {
        let mut legs = Vec::new();
        for r in s.reach.iter().filter(|r| r.onto == Onto::Plane(PlaneRole::Cushion)) {
            if let Some(j) = occ.joints.iter().find(|j| j.name == r.pivot_joint) {
                legs.extend(subtree(occ, j.child));
            }
        }
        let torso: Vec<usize> = (0..occ.segments.len()).filter(|i| !legs.contains(i)).collect();
        let before = occ.segment_positions_m(&posture)[occ.root];
        turn(&mut posture, &torso, lean);
        posture.root_position_m = before;
        notes.push(format!("torso leaned {lean:+.1} deg about the seat's y axis"));
    }
    // 3. placement against the back and on the cushion
    let pairs = |role: PlaneRole, segs: &[usize], field: &str| -> Result<Vec<(usize, Face)>> {
        let v: Vec<(usize, Face)> = segs
            .iter()
            .flat_map(|&i| faces(seat, role, &occ.segments[i].name).into_iter().map(move |f| (i, f)))
            .collect();
        if v.is_empty() {
            return Err(Error::invalid(
                file,
                field,
                format!(
                    "{} has no {} plane in contact with {}",
                    seat.name,
                    role.label(),
                    segs.iter().map(|&i| occ.segments[i].name.as_str()).collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        Ok(v)
    };
    let back_pairs = pairs(PlaneRole::Back, &back, "seating.back")?;
    let pan_pairs = pairs(PlaneRole::Cushion, &pan, "seating.pan")?;
    let mut converged = false;
    for _ in 0..200 {
        let (db, kb) = nearest(occ, &posture, &back_pairs);
        posture.root_position_m += back_pairs[kb].1.normal * (back_gap - db);
        let (dp, kp) = nearest(occ, &posture, &pan_pairs);
        posture.root_position_m += pan_pairs[kp].1.normal * (0.0 - dp);
        let (db, _) = nearest(occ, &posture, &back_pairs);
        if (db - back_gap).abs() < PLACE_TOL_M && dp.abs() < PLACE_TOL_M {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(Error::invalid(file, "seating", format!("the back and cushion placement did not converge in {}: are its back and cushion planes parallel?", seat.name)));
    }
    let (_, kb) = nearest(occ, &posture, &back_pairs);
    let (_, kp) = nearest(occ, &posture, &pan_pairs);
    notes.push(format!(
        "seated by posture `{}`: {} against the back (plane {} `{}`, clearance {:.1} mm), {} on the cushion (plane {} `{}`); root C.G. at ({:.1}, {:.1}, {:.1}) mm, seat frame",
        p.name,
        occ.segments[back_pairs[kb].0].name,
        seat.planes[back_pairs[kb].1.plane].id,
        seat.planes[back_pairs[kb].1.plane].name.trim(),
        back_gap * 1e3,
        occ.segments[pan_pairs[kp].0].name,
        seat.planes[pan_pairs[kp].1.plane].id,
        seat.planes[pan_pairs[kp].1.plane].name.trim(),
        posture.root_position_m.x * 1e3,
        posture.root_position_m.y * 1e3,
        posture.root_position_m.z * 1e3
    ));
    // 4. reach: the thighs onto the cushion, the head onto the head pad, the feet onto the floor
    if over.head_gap_m.is_some() && !s.reach.iter().any(|r| r.onto == Onto::Plane(PlaneRole::HeadPad)) {
        return Err(Error::invalid(
            file,
            "seating.reach",
            format!(
                "posture_head_gap_m is given, and posture `{}` places nothing against the head pad",
                p.name
            ),
        ));
    }
    for (k, r) in s.reach.iter().enumerate() {
        let field = format!("seating.reach[{k}]");
        let gap = match over.head_gap_m {
            Some(g) if r.onto == Onto::Plane(PlaneRole::HeadPad) => g,
            _ => r.gap_m,
        };
        check_gap(&format!("{field}.gap_m"), gap)?;
        let r = ReachSpec { gap_m: gap, ..r.clone() };
        reach(occ, seat, &mut posture, &r, file, &field, &mut notes)?;
    }
    // 5. no segment left through a plane it is in contact with: its deepest point within the
    // plane's parallelogram, and the contact's loading function not zero (the ACES II deck's
    // "CONSTANT, F=0.0" allocations, side and front panels, push with nothing)
    let pos = occ.segment_positions_m(&posture);
    for c in seat.plane_contacts.iter().filter(|c| c.ellipsoid.is_none()) {
        let Some(i) = occ.segment_index(&c.segment) else { continue };
        let loading = match &c.law {
            crate::spec::seat::ContactLaw::Classic { force, .. } => *force,
            crate::spec::seat::ContactLaw::RateDependent { f1, .. } => *f1,
        };
        let f = &seat.functions[loading].form;
        if [0.01, 0.025, 0.05].iter().all(|&x| f.eval(x) == 0.0) {
            continue;
        }
        let (normal, corners) = in_seat_frame(seat, &seat.planes[c.plane]);
        let face = Face { normal, point: corners[0], plane: c.plane };
        let d = clearance(occ, &posture, &pos, i, &face);
        if d < -crate::limits::MAX_SEATED_PENETRATION_M
            && deepest_inside(occ, &posture, &pos, i, &face, &corners)
        {
            let pl = &seat.planes[c.plane];
            return Err(Error::invalid(
                file,
                "seating",
                format!(
                    "the seated posture leaves {} {:.1} mm through plane {} `{}` (more than {:.0} mm): the seat does not fit this posture (change its angles, torso_lean_deg or back_gap_m)",
                    c.segment,
                    -d * 1e3,
                    pl.id,
                    pl.name.trim(),
                    crate::limits::MAX_SEATED_PENETRATION_M * 1e3
                ),
            ));
        }
    }
    Ok(Positioned { posture, notes })
}

/// Turn `r.pivot_joint` so that `r.segment` is `r.gap_m` clear of what it goes onto (the nearest
/// plane of a role, or another segment's ellipsoid: touching), by the smallest turn within
/// `r.max_turn_deg`. A seat with no such contact for the segment: a note, nothing turned.
/// Unreachable: an error when `r.required`, else the turn that brings the segment closest (for a
/// plane), or none (for a segment), with a note.
fn reach(
    occ: &Occupant,
    seat: &Seat,
    posture: &mut Posture,
    r: &ReachSpec,
    file: &str,
    field: &str,
    notes: &mut Vec<String>,
) -> Result<()> {
    let i = occ.segment_index(&r.segment).ok_or_else(|| {
        Error::invalid(
            file,
            format!("{field}.segment"),
            format!("no segment `{}` in {}", r.segment, occ.name),
        )
    })?;
    let j = occ.joints.iter().position(|j| j.name == r.pivot_joint).ok_or_else(|| {
        Error::invalid(
            file,
            format!("{field}.pivot_joint"),
            format!("no joint `{}` in {}", r.pivot_joint, occ.name),
        )
    })?;
    let moved = subtree(occ, occ.joints[j].child);
    if !moved.contains(&i) {
        return Err(Error::invalid(
            file,
            format!("{field}.pivot_joint"),
            format!("turning joint `{}` does not move segment `{}`", r.pivot_joint, r.segment),
        ));
    }
    if !(r.max_turn_deg.is_finite() && r.max_turn_deg > 0.0 && r.max_turn_deg <= 90.0) {
        return Err(Error::invalid(
            file,
            format!("{field}.max_turn_deg"),
            format!("{} deg: must lie in (0, 90]", r.max_turn_deg),
        ));
    }
    let turned = |deg: f64| {
        let mut q = posture.clone();
        turn(&mut q, &moved, deg);
        q
    };
    // f(turn): the clearance minus the gap wanted (a plane), or +1 apart / -depth overlapping (a
    // segment: only its sign and zero are used); `what(turn)` names the target
    let (f, what): (Box<dyn Fn(f64) -> f64 + '_>, Box<dyn Fn(f64) -> String + '_>) = match &r.onto {
        Onto::Plane(role) => {
            let fs: Vec<(usize, Face)> = faces(seat, *role, &r.segment).into_iter().map(|f| (i, f)).collect();
            if fs.is_empty() {
                notes.push(format!(
                    "{} has no {} plane in contact with {}: {} not placed",
                    seat.name,
                    role.label(),
                    r.segment,
                    r.segment
                ));
                return Ok(());
            }
            let fs2 = fs.clone();
            (
                Box::new(move |deg| nearest(occ, &turned(deg), &fs).0 - r.gap_m),
                Box::new(move |deg| {
                    let (_, k) = nearest(occ, &turned(deg), &fs2);
                    let p = &seat.planes[fs2[k].1.plane];
                    format!("the {} (plane {} `{}`)", role.label(), p.id, p.name.trim())
                }),
            )
        }
        Onto::Segment(other) => {
            let t = occ.segment_index(other).ok_or_else(|| {
                Error::invalid(file, format!("{field}.onto"), format!("no segment `{other}` in {}", occ.name))
            })?;
            if moved.contains(&t) {
                return Err(Error::invalid(
                    file,
                    format!("{field}.onto"),
                    format!("turning joint `{}` moves `{other}` too", r.pivot_joint),
                ));
            }
            if r.gap_m != 0.0 {
                return Err(Error::invalid(
                    file,
                    format!("{field}.gap_m"),
                    "a segment is placed touching another: the gap must be 0",
                ));
            }
            let allocated = seat.segment_contacts.iter().any(|c| {
                c.ellipsoid_a.is_none()
                    && c.ellipsoid_b.is_none()
                    && ((c.segment_a == r.segment && &c.segment_b == other)
                        || (&c.segment_a == other && c.segment_b == r.segment))
            });
            if !allocated {
                notes.push(format!(
                    "{} has no segment contact between {} and {other}: {} not placed",
                    seat.name, r.segment, r.segment
                ));
                return Ok(());
            }
            (
                Box::new(move |deg| {
                    let q = turned(deg);
                    let pos = occ.segment_positions_m(&q);
                    match ellipsoid_ellipsoid(&posed(occ, &q, &pos, i), &posed(occ, &q, &pos, t)) {
                        Some(p) if p.depth > 0.0 => -p.depth,
                        _ => 1.0,
                    }
                }),
                Box::new(move |_| format!("segment {other}")),
            )
        }
    };
    // the smallest turn with a sign change of f, scanning outward from 0 in both directions
    let f0 = f(0.0);
    let mut bracket = None;
    let steps = (r.max_turn_deg / SCAN_STEP_DEG).ceil() as usize;
    let (mut closest, mut closest_deg) = (f0.abs(), 0.0);
    'scan: for s in 1..=steps {
        for sign in [1.0, -1.0] {
            let (a, b) = (
                sign * ((s - 1) as f64) * SCAN_STEP_DEG,
                sign * ((s as f64) * SCAN_STEP_DEG).min(r.max_turn_deg),
            );
            let (fa, fb) = (f(a), f(b));
            if fb.abs() < closest {
                (closest, closest_deg) = (fb.abs(), b);
            }
            if fa == 0.0 || fa.signum() != fb.signum() {
                bracket = Some((a, b, fa));
                break 'scan;
            }
        }
    }
    let to_plane = matches!(r.onto, Onto::Plane(_));
    if !to_plane {
        closest_deg = 0.0;
    }
    let deg = match bracket {
        Some((mut a, mut b, mut fa)) => {
            // bisection to the tolerance (f is continuous in the turn for a plane; for a segment its
            // sign changes once where the two ellipsoids touch)
            while (b - a).abs() > 1e-9 {
                let m = 0.5 * (a + b);
                let fm = f(m);
                if fm == 0.0 {
                    (a, b) = (m, m);
                } else if fm.signum() == fa.signum() {
                    (a, fa) = (m, fm);
                } else {
                    b = m;
                }
            }
            // a segment ends on the touching side that does not overlap
            if to_plane {
                0.5 * (a + b)
            } else if fa > 0.0 {
                a
            } else {
                b
            }
        }
        None if r.required => {
            return Err(Error::invalid(
                file,
                format!("{field}.gap_m"),
                format!(
                    "{} cannot be brought {:.1} mm from {} by turning joint {} within +-{} deg{}",
                    r.segment,
                    r.gap_m * 1e3,
                    what(closest_deg),
                    r.pivot_joint,
                    r.max_turn_deg,
                    if to_plane {
                        format!(": the nearest it comes is {:.1} mm off that gap", closest * 1e3)
                    } else {
                        String::new()
                    }
                ),
            ))
        }
        None => {
            notes.push(format!(
                "{} does not reach {} by turning joint {} within +-{} deg: left at a turn of {:+.2} deg{}",
                r.segment,
                what(closest_deg),
                r.pivot_joint,
                r.max_turn_deg,
                closest_deg,
                if to_plane {
                    format!(", {:.1} mm from it", (closest + r.gap_m) * 1e3)
                } else {
                    String::new()
                }
            ));
            closest_deg
        }
    };
    if bracket.is_some() {
        notes.push(format!(
            "{} placed {:.1} mm from {} by turning joint {} {:+.2} deg",
            r.segment,
            r.gap_m * 1e3,
            what(deg),
            r.pivot_joint,
            deg
        ));
    }
    drop((f, what));
    turn(posture, &moved, deg);
    Ok(())
}
