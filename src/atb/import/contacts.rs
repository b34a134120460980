//! Cards F.1 (plane contacts) and F.3 (segment contacts), and their force laws (F1-F4) and friction.

use super::fields::{count, id, refuse};
use super::reader::{Reader, Seg};
use crate::atb::deck::Card;
use crate::atb::origin::{self as o, Place};
use crate::spec::choice::PlaneOwner;
use crate::spec::seat::{LawSpec, PlaneContactSpec, SegmentContactSpec, UnitSpec};
use crate::Result;

impl Reader<'_> {
    /// The force law of an F.1.b / F.3.b card, F1..F4 in fields `i..i+4`: negative F2-F4 select
    /// the rate-dependent form (their absolute values are the functions).
    pub(super) fn law(&mut self, c: &Card, i: usize) -> Result<LawSpec> {
        let f: Vec<i64> = (0..4).map(|k| c.int(i + k, ["F1", "F2", "F3", "F4"][k])).collect::<Result<_>>()?;
        if f[0] <= 0 {
            return Err(c.error(i, "F1", format!("{}: a force-deflection function is required", f[0])));
        }
        let u = |k: usize| f[k].unsigned_abs() as u32;
        let opt = |k: usize| (f[k] != 0).then(|| u(k));
        self.role(c, i, u(0), UnitSpec::In, UnitSpec::Lb, "force-deflection function")?;
        if f[1..].iter().all(|x| *x >= 0) {
            for (k, y, role) in [
                (1, UnitSpec::Lb, "spike function"),
                (2, UnitSpec::Dimensionless, "R function"),
                (3, UnitSpec::Dimensionless, "G function"),
            ] {
                self.role(c, i + k, u(k), UnitSpec::In, y, role)?;
            }
            return Ok(LawSpec::Classic { force: u(0), spike: opt(1), r: opt(2), g: opt(3) });
        }
        if f[1] >= 0 || f[2] >= 0 || f[3] > 0 {
            return Err(refuse(
                c,
                i + 1,
                "F2",
                format!(
                    "F2, F3, F4 = {}, {}, {}: a law mixing the classic and rate-dependent forms",
                    f[1], f[2], f[3]
                ),
            ));
        }
        self.role(c, i + 1, u(1), UnitSpec::In, UnitSpec::Lb, "rate-dependent F2")?;
        self.role(c, i + 2, u(2), UnitSpec::InPerS, UnitSpec::Dimensionless, "rate-dependent F3")?;
        self.role(c, i + 3, u(3), UnitSpec::InPerS, UnitSpec::Lb, "rate-dependent F4")?;
        Ok(LawSpec::RateDependent { f1: u(0), f2: u(1), f3: u(2), f4: opt(3) })
    }

    /// The friction field `i`: 0 = none.
    pub(super) fn friction(&mut self, c: &Card, i: usize) -> Result<Option<u32>> {
        let f = id(c, i, "friction")?;
        self.role(c, i, f, UnitSpec::In, UnitSpec::Dimensionless, "friction function")?;
        Ok((f != 0).then_some(f))
    }

    pub(super) fn read_plane_contacts(&mut self, npl: usize) -> Result<Vec<PlaneContactSpec>> {
        let a = self.cur.values("F.1.a", npl)?;
        let n = (0..npl).map(|i| count(&a, i, "contacts on the plane")).sum::<Result<usize>>()?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let c = self.cur.card("F.1.b")?;
            let plane = id(&c, 0, "plane")?;
            let pseg = count(&c, 1, "plane segment")?;
            self.use_segment(&c, 1, pseg)?;
            let owner = match self.kind(pseg) {
                Seg::Seat => PlaneOwner::Seat,
                Seg::Aircraft => PlaneOwner::Aircraft,
                Seg::Ground => PlaneOwner::Ground,
                _ => {
                    return Err(refuse(
                        &c,
                        1,
                        "plane segment",
                        format!("segment {pseg}: a plane fixed in a body segment"),
                    ))
                }
            };
            self.own(&c, 1, plane, owner)?;
            let k = count(&c, 2, "contact segment")?;
            let segment = self.body_name(&c, 2, k)?;
            let label = format!("contact of {segment} with plane {plane}");
            let (path, place) = (format!("plane_contacts[{}].", out.len()), Place::of(&c));
            self.seat_origins.add(&path, &place, &label, o::F1B);
            self.seat_origins.add(path, &place, label, o::CONTACT_LAW);
            out.push(PlaneContactSpec {
                plane,
                segment,
                ellipsoid: self.ellipsoid(&c, 3, k)?,
                law: self.law(&c, 4)?,
                friction: self.friction(&c, 8)?,
                edge_test: c.int(9, "edge test")? as i32,
            });
        }
        Ok(out)
    }

    pub(super) fn read_segment_contacts(&mut self) -> Result<Vec<SegmentContactSpec>> {
        let nseg = self.body.segments.len();
        let a = self.cur.values("F.3.a", nseg)?;
        let n = (0..nseg).map(|i| count(&a, i, "contacts of the segment")).sum::<Result<usize>>()?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let c = self.cur.card("F.3.b")?;
            let (ka, kb) = (count(&c, 0, "segment A")?, count(&c, 2, "segment B")?);
            let contact = SegmentContactSpec {
                segment_a: self.body_name(&c, 0, ka)?,
                ellipsoid_a: self.ellipsoid(&c, 1, ka)?,
                segment_b: self.body_name(&c, 2, kb)?,
                ellipsoid_b: self.ellipsoid(&c, 3, kb)?,
                law: self.law(&c, 4)?,
                friction: self.friction(&c, 8)?,
            };
            let label = format!("contact of {} with {}", contact.segment_a, contact.segment_b);
            let (path, place) = (format!("segment_contacts[{}].", out.len()), Place::of(&c));
            self.seat_origins.add(&path, &place, &label, o::F3B);
            self.seat_origins.add(path, &place, label, o::CONTACT_LAW);
            out.push(contact);
        }
        Ok(out)
    }
}
