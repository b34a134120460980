//! Cards B: the body (B.1), its segments (B.2), joints (B.3), joint springs (B.4) and joint
//! viscosity (B.5), B.6; and the cards each was read from ([`BodyPlaces`]).

use super::fields::{count, refuse};
use crate::atb::body::{Body, JointCards, SegmentCards};
use crate::atb::deck::Cursor;
use crate::atb::origin::Place;
use crate::Result;

/// The cards a body was read from: B.1, each segment's B.2.a, each joint's B.3.a, B.4.a and B.5.a.
pub(super) struct BodyPlaces {
    pub(super) b1: Place,
    pub(super) segments: Vec<Place>,
    pub(super) joints: Vec<[Place; 3]>,
}

impl BodyPlaces {
    /// The cards of a GEBOD body file (fixed columns; the B.5 lines are not kept).
    pub(super) fn fixed(body: &Body) -> BodyPlaces {
        let f = |card: &str, line: usize| Place::fixed(&body.file, card, Some(line));
        BodyPlaces {
            b1: f("B.1", 1),
            segments: body.segments.iter().map(|s| f("B.2", s.line)).collect(),
            joints: body
                .joints
                .iter()
                .map(|j| [f("B.3", j.line), f("B.4", j.spring_line), Place::fixed(&body.file, "B.5", None)])
                .collect(),
        }
    }
}

/// Cards B: the body and the cards it was read from.
pub(super) fn read_b(cur: &mut Cursor) -> Result<(Body, BodyPlaces)> {
    let b1 = cur.card("B.1")?;
    let (nseg, njnt) = (count(&b1, 0, "segments")?, count(&b1, 1, "joints")?);
    if b1.len() > 3 && b1.int(3, "flexible bodies")? != 0 {
        return Err(refuse(&b1, 3, "flexible bodies", "flexible segments"));
    }
    let mut body = Body {
        file: cur.file().to_string(),
        name: b1.text(2, "body name")?.trim().to_string(),
        segments: Vec::new(),
        joints: Vec::new(),
    };
    let mut places = BodyPlaces { b1: Place::of(&b1), segments: Vec::new(), joints: Vec::new() };
    for _ in 0..nseg {
        let c = cur.card("B.2.a")?;
        places.segments.push(Place::of(&c));
        let axes_ypr = if c.int(11, "define rotation")? != 0 {
            cur.card("B.2.b")?.v3(0, "principal yaw, pitch, roll")?
        } else {
            [0.0; 3]
        };
        body.segments.push(SegmentCards {
            line: c.line,
            name: c.text(0, "name")?,
            weight_lb: c.f64(1, "weight")?,
            moments: c.v3(2, "Ixx, Iyy, Izz")?,
            semi_axes: c.v3(5, "ellipsoid semi-axes")?,
            centre: c.v3(8, "ellipsoid centre")?,
            axes_ypr,
        });
    }
    for _ in 0..njnt {
        let a = cur.card("B.3.a")?;
        if a.int(9, "IEULER")? != 0 {
            return Err(refuse(&a, 9, "IEULER", "Euler joints"));
        }
        a.zero(10, "tension lock force", "joint locks")?;
        a.zero(11, "compression lock force", "joint locks")?;
        let b = cur.card("B.3.b")?;
        // B.3.a for now in all three: the joint's B.4.a and B.5.a cards come after every B.3
        places.joints.push([Place::of(&a), Place::of(&a), Place::of(&a)]);
        for (i, what) in [(6, "precession centre"), (7, "nutation centre"), (8, "spin centre")] {
            b.zero(i, what, "Euler-joint centres")?;
        }
        for i in 9..15 {
            if b.int(i, "rotation order")? != [3, 2, 1][(i - 9) % 3] {
                return Err(refuse(
                    &b,
                    i,
                    "rotation order",
                    "a joint-axis rotation order other than 3 2 1 (yaw, pitch, roll)",
                ));
            }
        }
        body.joints.push(JointCards {
            line: a.line,
            name: a.text(0, "name")?,
            parent: count(&a, 1, "Seg JNT")?,
            kind: a.int(2, "joint type")?,
            in_parent: a.v3(3, "location in Seg JNT")?,
            in_child: a.v3(6, "location in Seg J+1")?,
            parent_ypr: b.v3(0, "rotations in Seg JNT")?,
            child_ypr: b.v3(3, "rotations in Seg J+1")?,
            spring: [0.0; 10],
            spring_line: 0,
            viscous: [0.0; 3],
        });
    }
    for j in 0..njnt {
        let c = cur.card("B.4.a")?;
        body.joints[j].spring = c.f64s(0, 10, "joint spring")?.try_into().expect("10 values");
        body.joints[j].spring_line = c.line;
        places.joints[j][1] = Place::of(&c);
    }
    for j in 0..njnt {
        let c = cur.card("B.5.a")?;
        for (i, what) in [
            (3, "max lock torque"),
            (4, "min unlock torque"),
            (5, "min unlock angular velocity"),
            (6, "restitution"),
        ] {
            c.zero(i, what, "joint locks")?;
        }
        body.joints[j].viscous = c.v3(0, "viscous, Coulomb, Coulomb angular velocity")?;
        places.joints[j][2] = Place::of(&c);
    }
    for _ in 0..nseg {
        cur.card("B.6")?;
    }
    Ok((body, places))
}
