//! Cards D: D.1.a (the counts), D.2 (planes), D.5 (ellipsoids), D.7; and the rest of the deck in
//! its order: cards E, F, then G with the occupant and seat specs.

use super::fields::{count, id, refuse};
use super::reader::Reader;
use crate::atb::body::Body;
use crate::atb::origin::{self as o, Place};
use crate::spec::occupant::OccupantSpec;
use crate::spec::seat::{SeatSpec, WindSpec};
use crate::{Error, Result};

impl Reader<'_> {
    pub(super) fn read_rest(&mut self, replacement: Option<&Body>) -> Result<(OccupantSpec, SeatSpec)> {
        // D
        let d1 = self.cur.card("D.1.a")?;
        for (i, what, why) in [
            (1, "NBLT", "belts on cards D.3 (egress reads harness belts, F.8)"),
            (2, "NBAG", "airbags"),
            (4, "NQ", "constraints"),
            (5, "NSD", "spring-dampers"),
            (8, "NJNTFOLD", "joint folding"),
            (9, "NFORCE", "applied forces"),
            (10, "NWATER", "water"),
            (11, "NEXTCD", "actuators"),
        ] {
            d1.zero(i, what, why)?;
        }
        let (npl, nelp, nharness, nwind) = (
            count(&d1, 0, "NPL")?,
            count(&d1, 3, "NELP")?,
            count(&d1, 6, "NHRNSS")?,
            count(&d1, 7, "NWINDF")?,
        );
        if nharness > 1 {
            return Err(refuse(&d1, 6, "NHRNSS", format!("{nharness} harnesses (egress reads one)")));
        }
        let mut planes = Vec::with_capacity(npl);
        for i in 0..npl {
            let a = self.cur.card("D.2.a")?;
            let points = [
                self.cur.card("D.2.b")?.v3(0, "point 1")?,
                self.cur.card("D.2.c")?.v3(0, "point 2")?,
                self.cur.card("D.2.d")?.v3(0, "point 3")?,
            ];
            let (plane, title) = (id(&a, 0, "plane id")?, a.text(1, "title")?);
            self.seat_origins.add(
                format!("planes[{i}]."),
                &Place::of(&a),
                format!("plane {plane} \"{title}\""),
                o::D2A,
            );
            planes.push((plane, title, points));
        }
        let mut extras = Vec::with_capacity(nelp);
        for _ in 0..nelp {
            let c = self.cur.card("D.5")?;
            for i in 10..13 {
                c.zero(i, "ellipsoid power", "hyperellipsoids")?;
            }
            let e = id(&c, 0, "ellipsoid id")?;
            self.extra_ids.push(e);
            extras.push((
                e,
                c.v3(1, "semi-axes")?,
                c.v3(4, "centre")?,
                c.v3(7, "yaw, pitch, roll")?,
                Place::of(&c),
            ));
        }
        let nseg = self.body.segments.len();
        let d7 = self.cur.values("D.7", nseg)?;
        for i in 0..nseg {
            d7.zero(i, "symmetry option", "symmetry options")?;
        }

        // E
        let functions = self.read_functions()?;
        let pressures = self.read_wind_functions(nwind)?;
        let torque_functions = self.read_torque_functions()?;

        // F
        let plane_contacts = self.read_plane_contacts(npl)?;
        let segment_contacts = self.read_segment_contacts()?;
        let njnt = self.body.joints.len();
        let f4 = self.cur.values("F.4.a", njnt)?;
        for i in 0..njnt {
            f4.zero(i, "IGLOB", "global joint forces (F.4.b)")?;
        }
        let wind = if nwind > 0 {
            Some(WindSpec { pressures, allocations: self.read_wind_allocations()? })
        } else {
            None
        };
        let harness = if nharness > 0 { Some(self.read_harness()?) } else { None };

        let seat = self.seat.ok_or_else(|| {
            Error::input(
                &self.file,
                "no vehicle carries a contact plane, a belt or the wind: the deck has no seat",
            )
        })?;
        let occupant = self.read_occupant(replacement, torque_functions, seat)?;
        let seat =
            self.seat_spec(seat, planes, extras, functions, plane_contacts, segment_contacts, harness, wind)?;
        Ok((occupant, seat))
    }
}
