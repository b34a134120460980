//! Cards G: G.1.a, G.2 (the root segment's position), G.3.a (each segment's orientation); and the
//! occupant spec (the body's segments and joints other than the seat, the E.7 functions its joints
//! use, the posture).

use std::collections::BTreeMap;

use nalgebra::Rotation3;

use super::fields::{count, refuse};
use super::reader::{Reader, Seg};
use super::segments::BodyPlaces;
use super::torque::RawTorqueFunction;
use super::vehicles::Motion;
use crate::atb::body::Body;
use crate::atb::deck::Card;
use crate::atb::origin::{self as o, Place};
use crate::spec::common::V3;
use crate::spec::occupant::{
    OccupantSpec, OrientationSpec, PostureFrameSpec, PostureSpec, TorqueFunctionSpec,
};
use crate::units::DEG;
use crate::{Error, Result};

/// A G.3.a card's reference segment (field 10): 0 for the ground (0 or the ground's number), or a
/// segment number; negative (angles about the joint axes) is refused.
fn g3_reference(c: &Card, ground: usize) -> Result<usize> {
    match c.int(9, "reference segment")? {
        m if m < 0 => Err(refuse(c, 9, "reference segment", format!("{m}: angles about the joint axes"))),
        m if m as usize == ground => Ok(0),
        m => Ok(m as usize),
    }
}

/// A G.3.a card's rotation order: fields 7-9, `0 ...` meaning the default 1 2 3; a negative first
/// field (orientation from projections, cards G.3.b) is refused.
fn g3_order(c: &Card) -> Result<[i64; 3]> {
    let first = c.int(6, "rotation order")?;
    if first < 0 {
        return Err(refuse(
            c,
            6,
            "rotation order",
            format!("{first}: an orientation from projections (cards G.3.b)"),
        ));
    }
    if first == 0 {
        return Ok([1, 2, 3]);
    }
    let order = [first, c.int(7, "rotation order")?, c.int(8, "rotation order")?];
    for (k, a) in order.iter().enumerate() {
        if !(1..=3).contains(a) {
            return Err(c.error(6 + k, "rotation order", format!("{a}: an axis is 1, 2 or 3")));
        }
    }
    Ok(order)
}

/// A G.3.a card's rotation (active, in its reference's axes). Fields 1-3 are the angles about z, y
/// and x; the rotation-order fields say in which order the three turns are made (ATB's DRCYPR: the
/// angle goes with its axis, not with its place in the order); angular velocities must be 0.
fn g3_orientation(c: &Card) -> Result<Rotation3<f64>> {
    let a = c.v3(0, "rotations")?;
    for i in 3..6 {
        c.zero(i, "angular velocity", "an initial angular velocity relative to the vehicle")?;
    }
    let mut r = Rotation3::identity();
    for axis in g3_order(c)? {
        let (unit, angle) = match axis {
            1 => (nalgebra::Vector3::x_axis(), a[2]),
            2 => (nalgebra::Vector3::y_axis(), a[1]),
            _ => (nalgebra::Vector3::z_axis(), a[0]),
        };
        r *= Rotation3::from_axis_angle(&unit, angle * DEG);
    }
    Ok(r)
}

/// Yaw, pitch, roll [deg] of a G.3.a card's rotation `r`, exact where the card gives them: in the
/// order 3 2 1, or with at most one angle non-zero, they are the card's z, y, x angles as written.
fn ypr_of(c: &Card, r: &Rotation3<f64>) -> Result<V3> {
    let a = c.v3(0, "rotations")?;
    if g3_order(c)? == [3, 2, 1] || a.iter().filter(|x| **x != 0.0).count() <= 1 {
        return Ok(a);
    }
    let (roll, pitch, yaw) = r.euler_angles();
    Ok([yaw / DEG, pitch / DEG, roll / DEG])
}

impl Reader<'_> {
    /// Cards G and the occupant spec.
    pub(super) fn read_occupant(
        &mut self,
        replacement: Option<&Body>,
        torque_functions: Vec<RawTorqueFunction>,
        seat: usize,
    ) -> Result<OccupantSpec> {
        let g1 = self.cur.card("G.1.a")?;
        if g1.int(0, "I1")? == 15 {
            return Err(refuse(&g1, 0, "I1", "15: ATB's initial equilibrium (EQUILB); egress settles under 1 g instead (--set settle_s=...)"));
        }
        g1.zero(1, "velocity data source", "initial velocities from another source")?;
        let nseg = self.body.segments.len();
        let seat_seg = self.vehicles[seat].segment;
        let occupant_segs: Vec<usize> =
            (1..=nseg).filter(|&k| matches!(self.kind(k), Seg::Occupant(_))).collect();
        // One G.2 card per tree: segment 1's and one per joint that starts a new tree.
        let roots = 1 + self.body.joints.iter().filter(|j| j.parent == 0).count();
        let mut g2 = Vec::with_capacity(roots);
        for _ in 0..roots {
            g2.push(self.cur.card("G.2")?);
        }
        let g3: Vec<Card> = (0..nseg).map(|_| self.cur.card("G.3.a")).collect::<Result<_>>()?;
        let root = &g2[0];
        for i in 3..6 {
            root.zero(i, "velocity", "an initial velocity relative to the vehicle")?;
        }
        let primary = self.vehicles.last().expect("a vehicle ends cards C");
        if primary.motion.initial_velocity_in_s() != self.vehicles[seat].motion.initial_velocity_in_s() {
            return Err(refuse(root, 6, "SegID - velocity based on", format!("the occupant starts at the velocity of \"{}\", which differs from the seat's initial velocity", primary.title)));
        }
        let seat_pose = match &self.vehicles[seat].motion {
            Motion::Table { position_in, ypr_deg, .. } => (*position_in, *ypr_deg),
            Motion::Constant { .. } => ([0.0; 3], [0.0; 3]),
        };
        let frame = match count(root, 7, "SegID - position given in")? {
            0 => PostureFrameSpec::Inertial {
                seat_origin_in: seat_pose.0,
                seat_yaw_pitch_roll_deg: seat_pose.1,
            },
            k => {
                return Err(refuse(
                    root,
                    7,
                    "SegID - position given in",
                    format!("positions given in segment {k} (egress reads them in the inertial frame, 0)"),
                ))
            }
        };
        let ground = self.ground;
        // Orientations: relative to the frame, or (field 10) to another occupant segment's.
        let mut abs: BTreeMap<usize, Rotation3<f64>> = BTreeMap::new();
        let mut pending: Vec<usize> = occupant_segs.clone();
        while !pending.is_empty() {
            let before = pending.len();
            let mut rest = Vec::new();
            for &k in &pending {
                let c = &g3[k - 1];
                let r = g3_orientation(c)?;
                match g3_reference(c, ground)? {
                    0 => {
                        abs.insert(k, r);
                    }
                    m if occupant_segs.contains(&m) => match abs.get(&m) {
                        Some(rm) => {
                            let rm = *rm;
                            abs.insert(k, rm * r);
                        }
                        None => rest.push(k),
                    },
                    m => return Err(refuse(c, 9, "reference segment", format!("{m}: an orientation relative to a segment other than an occupant segment (negative: about the joint axes)"))),
                }
            }
            if rest.len() == before {
                return Err(g3[rest[0] - 1].error(
                    9,
                    "reference segment",
                    "the reference segments form a loop",
                ));
            }
            pending = rest;
        }
        let mut orientations = Vec::with_capacity(occupant_segs.len());
        for &k in &occupant_segs {
            let c = &g3[k - 1];
            let (path, label) = (
                format!("posture.orientations[{}].", orientations.len()),
                format!("segment {}", self.body.segments[k - 1].name),
            );
            self.occupant_origins.add(path, &Place::of(c), label, o::G3A);
            let ypr = if g3_reference(c, ground)? == 0 {
                ypr_of(c, &abs[&k])?
            } else {
                pitch_sum(&g3, k, &abs[&k], ground)?
            };
            orientations.push(OrientationSpec {
                segment: self.body.segments[k - 1].name.clone(),
                yaw_pitch_roll_deg: ypr,
            });
        }
        self.occupant_origins.add("posture.root_position_in", &Place::of(root), "the root segment", o::G2);
        let posture = PostureSpec {
            frame,
            root_position_in: Some(root.v3(0, "position")?),
            root_position_m: None,
            orientations,
        };

        let body = replacement.unwrap_or(&self.body);
        let deck_names: Vec<&str> =
            occupant_segs.iter().map(|&k| self.body.segments[k - 1].name.as_str()).collect();
        let body_names: Vec<&str> = body.segments.iter().map(|s| s.name.as_str()).collect();
        if replacement.is_some() && body_names != deck_names {
            return Err(Error::input(
                &body.file,
                format!(
                    "its segments {body_names:?} are not the deck occupant's {deck_names:?} ({})",
                    self.file
                ),
            ));
        }
        let mut segments = Vec::new();
        let mut joints = Vec::new();
        let seat_in_body = if replacement.is_some() { usize::MAX } else { seat_seg };
        let fixed;
        let places = match replacement {
            Some(b) => {
                fixed = BodyPlaces::fixed(b);
                &fixed
            }
            None => &self.places,
        };
        let origins = &mut self.occupant_origins;
        origins.add("joints", &places.b1, "the body", o::B1_JOINTS);
        for (k, s) in body.segments.iter().enumerate() {
            if k + 1 != seat_in_body {
                if segments.is_empty() {
                    origins.add("segments", &places.segments[k], "the first segment", o::B2A_ROOT);
                }
                origins.add(
                    format!("segments[{}].", segments.len()),
                    &places.segments[k],
                    format!("segment {}", s.name),
                    o::B2A,
                );
                segments.push(s.spec());
            }
        }
        for (j, c) in body.joints.iter().enumerate() {
            if j + 2 == seat_in_body {
                if c.parent != 0 {
                    return Err(Error::input_at(&body.file, c.line, format!("card B.3 joint {}: the seat (segment {seat_seg}) jointed to segment {} is not supported (egress does not model it)", c.name, c.parent)));
                }
                continue;
            }
            if c.parent == 0 {
                return Err(Error::input_at(&body.file, c.line, format!("card B.3 joint {} field 2 (Seg JNT): 0 starts a second body, which egress does not model", c.name)));
            }
            let (path, label) = (format!("joints[{}].", joints.len()), format!("joint {}", c.name));
            let [b3, b4, b5] = &places.joints[j];
            origins.add(&path, b3, &label, o::B3A);
            origins.add(format!("{path}resistance."), b5, &label, o::B5A);
            origins.add(format!("{path}resistance.flexure."), b4, format!("{label} flexure"), o::B4A);
            origins.add_shifted(
                format!("{path}resistance.torsion."),
                b4,
                format!("{label} torsion"),
                o::B4A,
                5,
            );
            joints.push(body.joint_spec(j)?);
        }
        let used: Vec<u32> = joints.iter().filter_map(|j| j.resistance.flexure.torque_function).collect();
        let torque_functions: Vec<RawTorqueFunction> =
            torque_functions.into_iter().filter(|f| used.contains(&f.spec.id)).collect();
        if let Some(missing) = used.iter().find(|u| !torque_functions.iter().any(|f| f.spec.id == **u)) {
            return Err(Error::input(&body.file, format!("a joint's flexure names joint-torque function {missing}, which the deck ({}) does not define (cards E.7)", self.file)));
        }
        for (t, f) in torque_functions.iter().enumerate() {
            let (path, label) =
                (format!("torque_functions[{t}]."), format!("joint-torque function {}", f.spec.id));
            let [a, b, c] = &f.cards;
            origins.add(format!("{path}id"), a, &label, o::E7A);
            origins.add(format!("{path}d"), b, &label, o::E7B);
            origins.add(&path, c, &label, o::E7C);
            for (r, row) in f.rows.iter().enumerate() {
                origins.add(format!("{path}rows[{r}]."), row, format!("{label} row {}", r + 1), o::E7D);
            }
        }
        let torque_functions: Vec<TorqueFunctionSpec> =
            torque_functions.into_iter().map(|f| f.spec).collect();
        let source = match replacement {
            Some(b) => format!("{}: cards B.2-B.5; {}: cards E.7, G.2, G.3.a", b.file, self.file),
            None => format!("{}: cards B.2-B.5, E.7, G.2, G.3.a", self.file),
        };
        let mut notes = vec![format!(
            "Imported by `egress atb import` from {source}; see validation/atb/cards.md for the rules."
        )];
        if replacement.is_some() {
            notes.push(format!("Posture: the deck's ({}) cards G, written for its own occupant.", self.file));
        }
        Ok(OccupantSpec {
            name: body.name.clone(),
            source,
            notes,
            segments,
            joints,
            torque_functions,
            posture,
            spring_neutral: None,
        })
    }
}

/// A G.3.a orientation relative to another segment's: exact sums of pitches when both turn about
/// the y axis only (the decks' case), the composed rotation otherwise.
fn pitch_sum(g3: &[Card], k: usize, r: &Rotation3<f64>, ground: usize) -> Result<V3> {
    let mut pitch = 0.0;
    let mut m = k;
    loop {
        let c = &g3[m - 1];
        let ypr = ypr_of(c, &g3_orientation(c)?)?;
        if ypr[0] != 0.0 || ypr[2] != 0.0 {
            let (roll, p, yaw) = r.euler_angles();
            return Ok([yaw / DEG, p / DEG, roll / DEG]);
        }
        pitch += ypr[1];
        match g3_reference(c, ground)? {
            0 => return Ok([0.0, pitch, 0.0]),
            next => m = next,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atb::deck::Deck;

    fn g3(line: &str) -> (Rotation3<f64>, V3) {
        let d = Deck::parse("g3.lin", line).unwrap();
        let c = d.cursor().card("G.3.a").unwrap();
        let r = g3_orientation(&c).unwrap();
        (r, ypr_of(&c, &r).unwrap())
    }

    #[test]
    fn g3_angles_go_with_their_axes_in_the_order_given() {
        let (ax, ay, az) = (30.0 * DEG, 20.0 * DEG, 10.0 * DEG);
        let rot = |v: nalgebra::Unit<nalgebra::Vector3<f64>>, a: f64| Rotation3::from_axis_angle(&v, a);
        let (x, y, z) =
            (nalgebra::Vector3::x_axis(), nalgebra::Vector3::y_axis(), nalgebra::Vector3::z_axis());
        // fields: about z, y, x; order 3 2 1 is yaw, pitch, roll as written
        let (r, ypr) = g3("10 20 30 0 0 0 3 2 1 0 Card G.3.a");
        assert_eq!(ypr, [10.0, 20.0, 30.0]);
        assert!((r.matrix() - (rot(z, az) * rot(y, ay) * rot(x, ax)).matrix()).norm() < 1e-15);
        // order 1 2 3: x first (its angle is the third field), then y, then z
        let (r, ypr) = g3("10 20 30 0 0 0 1 2 3 0 Card G.3.a");
        assert!((r.matrix() - (rot(x, ax) * rot(y, ay) * rot(z, az)).matrix()).norm() < 1e-15);
        assert!((ypr_rotation_of(ypr).matrix() - r.matrix()).norm() < 1e-12, "{ypr:?}");
        // first order field 0: the default 1 2 3; one angle: written as it is
        assert_eq!(g3("0 12.9 0 0 0 0 0 0 0 0 Card G.3.a").1, [0.0, 12.9, 0.0]);
        assert_eq!(g3("0 0 7 0 0 0 1 2 3 0 Card G.3.a").1, [0.0, 0.0, 7.0]);
    }

    fn ypr_rotation_of(ypr: V3) -> Rotation3<f64> {
        Rotation3::from_euler_angles(ypr[2] * DEG, ypr[1] * DEG, ypr[0] * DEG)
    }
}
