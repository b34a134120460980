//! The deck reader ([`Reader`]: what the cards after C refer to) and what those cards share: what a
//! segment number is ([`Seg`]; the first moving vehicle a force uses is the seat), the ellipsoid a
//! force names (a segment's own or a D.5 one), the units each function's uses imply, and the frame
//! each plane is fixed in.

use std::collections::BTreeMap;

use super::fields::{id, refuse};
use super::segments::BodyPlaces;
use super::vehicles::{Motion, Vehicle};
use crate::atb::body::Body;
use crate::atb::deck::{Card, Cursor};
use crate::atb::origin::Origins;
use crate::spec::choice::PlaneOwner;
use crate::spec::seat::UnitSpec;
use crate::Result;

/// What a segment number is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Seg {
    /// An occupant segment: its body segment number.
    Occupant(usize),
    Seat,
    Aircraft,
    Ground,
    /// A vehicle no force uses (ATB's camera platform), or no segment at all.
    Other,
}

/// The deck as it is read: what the later cards refer to.
pub(super) struct Reader<'a> {
    pub(super) file: String,
    pub(super) body: Body,
    /// The cards of `body`.
    pub(super) places: BodyPlaces,
    /// Where the occupant's and the seat's fields come from.
    pub(super) occupant_origins: Origins,
    pub(super) seat_origins: Origins,
    pub(super) vehicles: Vec<Vehicle>,
    /// The ground's segment number.
    pub(super) ground: usize,
    /// Vehicle index of the seat, decided by the first force that uses a moving vehicle.
    pub(super) seat: Option<usize>,
    /// D.5 ellipsoid ids.
    pub(super) extra_ids: Vec<u32>,
    /// The segment each D.5 ellipsoid is used with, and the line of the first use.
    pub(super) extra_uses: BTreeMap<u32, (usize, usize)>,
    /// The units each function's uses imply, and the first use.
    pub(super) roles: BTreeMap<u32, (UnitSpec, UnitSpec, String)>,
    /// The frame each plane is fixed in, and the line that says so.
    pub(super) owners: BTreeMap<u32, (PlaneOwner, usize)>,
    pub(super) cur: Cursor<'a>,
}

impl<'a> Reader<'a> {
    pub(super) fn kind(&self, k: usize) -> Seg {
        if k == self.ground {
            return Seg::Ground;
        }
        match self.vehicles.iter().position(|v| v.segment == k) {
            Some(v) if self.seat == Some(v) => Seg::Seat,
            Some(v) if matches!(self.vehicles[v].motion, Motion::Constant { .. }) => Seg::Aircraft,
            Some(_) => Seg::Other,
            None if (1..=self.body.segments.len()).contains(&k) => Seg::Occupant(k),
            None => Seg::Other,
        }
    }

    /// A force uses segment `k`: if it is a moving vehicle, it is the seat (there can be one).
    pub(super) fn use_segment(&mut self, c: &Card, i: usize, k: usize) -> Result<()> {
        let Some(v) = self.vehicles.iter().position(|v| v.segment == k) else { return Ok(()) };
        if matches!(self.vehicles[v].motion, Motion::Constant { .. }) {
            return Ok(());
        }
        match self.seat {
            None => self.seat = Some(v),
            Some(s) if s != v => {
                return Err(refuse(
                    c,
                    i,
                    "segment",
                    format!(
                        "segment {k} (\"{}\"): a second moving vehicle beside the seat \"{}\"",
                        self.vehicles[v].title, self.vehicles[s].title
                    ),
                ))
            }
            Some(_) => {}
        }
        Ok(())
    }

    pub(super) fn seat_name(&self) -> String {
        let k = self.seat.map(|s| self.vehicles[s].segment).unwrap_or(0);
        self.body.segments.get(k.wrapping_sub(1)).map(|s| s.name.clone()).unwrap_or_else(|| "SEAT".into())
    }

    /// Segment `k` (field `i` of `c`) where a contact, belt or the wind needs a body: an occupant
    /// segment or the seat.
    pub(super) fn body_name(&mut self, c: &Card, i: usize, k: usize) -> Result<String> {
        self.use_segment(c, i, k)?;
        match self.kind(k) {
            Seg::Occupant(k) => Ok(self.body.segments[k - 1].name.clone()),
            Seg::Seat => Ok(self.seat_name()),
            Seg::Aircraft => Err(refuse(
                c,
                i,
                "segment",
                format!("segment {k}: a contact, belt or wind on the constant-velocity vehicle"),
            )),
            Seg::Ground => Err(refuse(c, i, "segment", format!("segment {k}: the ground as a contact body"))),
            Seg::Other => {
                Err(c.error(i, "segment", format!("segment {k} is not a body segment or a vehicle")))
            }
        }
    }

    /// The ellipsoid field `i` of a force on segment `k`: the segment's own (`None`) or a D.5 one.
    /// An id equal to the segment's number names its own ellipsoid unless a D.5 card redefines it.
    pub(super) fn ellipsoid(&mut self, c: &Card, i: usize, k: usize) -> Result<Option<u32>> {
        let e = id(c, i, "ellipsoid")?;
        if e == 0 || (e as usize == k && !self.extra_ids.contains(&e)) {
            return Ok(None);
        }
        if !self.extra_ids.contains(&e) {
            return Err(c.error(
                i,
                "ellipsoid",
                format!("ellipsoid {e} is neither segment {k}'s own nor a D.5 ellipsoid"),
            ));
        }
        match self.extra_uses.get(&e) {
            Some(&(k0, line)) if k0 != k => Err(c.error(
                i,
                "ellipsoid",
                format!("ellipsoid {e} is used with segment {k} here and with segment {k0} on line {line}"),
            )),
            Some(_) => Ok(Some(e)),
            None => {
                self.extra_uses.insert(e, (k, c.line));
                Ok(Some(e))
            }
        }
    }

    /// Function `f` (field `i`) is used as `role`, whose argument and value have units `x`, `y`.
    pub(super) fn role(
        &mut self,
        c: &Card,
        i: usize,
        f: u32,
        x: UnitSpec,
        y: UnitSpec,
        role: &str,
    ) -> Result<()> {
        if f == 0 {
            return Ok(());
        }
        match self.roles.get(&f) {
            Some((x0, y0, first)) if (*x0, *y0) != (x, y) => Err(c.error(i, role, format!("function {f} is used here as {role} ({x:?} -> {y:?}) and as {first} ({x0:?} -> {y0:?}): one function, two units"))),
            Some(_) => Ok(()),
            None => {
                self.roles.insert(f, (x, y, format!("{role} on line {}", c.line)));
                Ok(())
            }
        }
    }

    /// Plane `p` is fixed in `owner` (field `i` of `c` says so).
    pub(super) fn own(&mut self, c: &Card, i: usize, p: u32, owner: PlaneOwner) -> Result<()> {
        match self.owners.get(&p) {
            Some(&(o, line)) if o != owner => Err(c.error(
                i,
                "plane segment",
                format!("plane {p} is fixed in {owner:?} here and in {o:?} on line {line}"),
            )),
            Some(_) => Ok(()),
            None => {
                self.owners.insert(p, (owner, c.line));
                Ok(())
            }
        }
    }
}
