//! An ATB deck -> egress's occupant, seat and run specs, by the rules the hand transcriptions
//! (`seats/aces2.ron`, `occupants/atb-95m.ron`) follow; `validation/atb/cards.md` tables them card by
//! card. A card or field value egress does not model is refused ([`crate::Error::Input`], exit 2)
//! with the deck line, the card and the field. What it makes is then checked as `simulate` checks
//! the files when it loads them ([`crate::model::validate`]); a value that check refuses is reported
//! at its deck line, card and field too ([`crate::atb::origin`]), and nothing is written.
//!
//! Segment numbers follow ATB: body segments 1..NSEG (B.2), then the vehicles' new segments (C.2.a
//! driven segment NVEH + 1, or 0 for the primary vehicle, which ends card group C), then the ground
//! (NVEH + 1 after the last vehicle). The seat is the one vehicle with a prescribed motion that the
//! contacts, belts or wind use; a used vehicle at constant velocity is the aircraft (planes fixed in
//! it are `Aircraft` planes); the wind plane's segment must be the ground.

use std::collections::BTreeMap;

use nalgebra::Rotation3;

use crate::atb::body::{Body, JointCards, SegmentCards};
use crate::atb::deck::{Card, Cursor, Deck};
use crate::atb::origin::{self as o, Origins, Place};
use crate::model::validate;
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::WindMethod;
use crate::spec::common::V3;
use crate::spec::occupant::{
    OccupantSpec, OrientationSpec, PostureFrameSpec, PostureSpec, TorqueFunctionSpec, TorqueRowSpec,
};
use crate::spec::pulse::{MotionReferenceSpec, PulseSpec, TableInterpolationSpec, TablePulseSpec};
use crate::spec::seat::{
    BeltPointFrictionSpec, BeltPointSpec, BeltSpec, BeltSurfaceSpec, ExtraEllipsoidSpec, FormSpec,
    FunctionSpec, HarnessSpec, LawSpec, PlaneContactSpec, PlaneSpec, PoseSpec, SeatSpec, SegmentContactSpec,
    UnitSpec, WindAllocationSpec, WindBlockerSpec, WindLawSpec, WindPressureSpec, WindSpec,
};
use crate::units::DEG;
use crate::{Error, Result};

/// What a deck makes: the occupant, the seat, and how ATB runs it.
#[derive(Debug, Clone)]
pub struct Imported {
    /// Card A.1.b, the deck's title.
    pub title: String,
    /// The occupant (body segments other than the seat's, their joints, E.7 functions, posture).
    pub occupant: OccupantSpec,
    /// The seat: its segment, motion, planes, ellipsoids, functions, contacts, harness, wind.
    pub seat: SeatSpec,
    /// Card A.4.
    pub run: RunControl,
}

/// Card A.4: how long ATB runs the deck and how often it prints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunControl {
    /// Output interval \[s\].
    pub output_interval_s: f64,
    /// Number of outputs; the run ends at `outputs x output_interval_s`.
    pub outputs: u32,
}

impl RunControl {
    /// The deck's end time \[s\].
    pub fn end_time_s(&self) -> f64 {
        self.outputs as f64 * self.output_interval_s
    }
}

fn refuse(c: &Card, i: usize, what: &str, msg: impl std::fmt::Display) -> Error {
    c.error(i, what, format!("{msg} (egress does not model it)"))
}

/// Largest count or id a card may give (ATB's own arrays are far smaller).
const MAX_COUNT: i64 = 100_000;

/// A whole-number field that must be a non-negative count or id (at most [`MAX_COUNT`]).
fn count(c: &Card, i: usize, what: &str) -> Result<usize> {
    let n = c.int(i, what)?;
    if !(0..=MAX_COUNT).contains(&n) {
        return Err(c.error(i, what, format!("{n} must be in 0..={MAX_COUNT}")));
    }
    Ok(n as usize)
}

fn id(c: &Card, i: usize, what: &str) -> Result<u32> {
    Ok(count(c, i, what)? as u32)
}

/// One vehicle (cards C.1-C.5).
#[derive(Debug, Clone)]
struct Vehicle {
    title: String,
    /// Deck line of its C.2.a card.
    line: usize,
    /// Its C.2.a card.
    c2a: Place,
    /// The segment it drives.
    segment: usize,
    motion: Motion,
}

#[derive(Debug, Clone)]
enum Motion {
    /// Option 4: initial position, attitude and velocity, then acceleration rows.
    Table {
        position_in: V3,
        ypr_deg: V3,
        velocity_in_s: V3,
        rows: Vec<[f64; 7]>,
        reference: MotionReferenceSpec,
        interpolation: TableInterpolationSpec,
    },
    /// Option 2 with every deceleration 0: constant velocity `VIPS` along the C.2.a direction.
    Constant { velocity_in_s: V3 },
}

impl Motion {
    fn initial_velocity_in_s(&self) -> V3 {
        match self {
            Motion::Table { velocity_in_s, .. } | Motion::Constant { velocity_in_s } => *velocity_in_s,
        }
    }
}

/// What a segment number is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Seg {
    /// An occupant segment: its body segment number.
    Occupant(usize),
    Seat,
    Aircraft,
    Ground,
    /// A vehicle no force uses (ATB's camera platform), or no segment at all.
    Other,
}

/// A deck function as read (cards E.1-E.4).
struct RawFunction {
    id: u32,
    name: String,
    form: FormSpec,
    d4: f64,
}

/// The cards a body was read from: B.1, each segment's B.2.a, each joint's B.3.a, B.4.a and B.5.a.
struct BodyPlaces {
    b1: Place,
    segments: Vec<Place>,
    joints: Vec<[Place; 3]>,
}

impl BodyPlaces {
    /// The cards of a GEBOD body file (fixed columns; the B.5 lines are not kept).
    fn fixed(body: &Body) -> BodyPlaces {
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

/// A joint-torque function (cards E.7) and its cards: E.7.a, E.7.b, E.7.c and the E.7.d rows.
struct TorqueFunction {
    spec: TorqueFunctionSpec,
    cards: [Place; 3],
    rows: Vec<Place>,
}

/// The deck as it is read: what the later cards refer to.
struct Reader<'a> {
    file: String,
    body: Body,
    /// The cards of `body`.
    places: BodyPlaces,
    /// Where the occupant's and the seat's fields come from.
    occupant_origins: Origins,
    seat_origins: Origins,
    vehicles: Vec<Vehicle>,
    /// The ground's segment number.
    ground: usize,
    /// Vehicle index of the seat, decided by the first force that uses a moving vehicle.
    seat: Option<usize>,
    /// D.5 ellipsoid ids.
    extra_ids: Vec<u32>,
    /// The segment each D.5 ellipsoid is used with, and the line of the first use.
    extra_uses: BTreeMap<u32, (usize, usize)>,
    /// The units each function's uses imply, and the first use.
    roles: BTreeMap<u32, (UnitSpec, UnitSpec, String)>,
    /// The frame each plane is fixed in, and the line that says so.
    owners: BTreeMap<u32, (PlaneOwner, usize)>,
    cur: Cursor<'a>,
}

/// Read a `.lin` deck into specs. `body` (a GEBOD `.ain` body) replaces the deck occupant's segments
/// and joints; its segments must carry the deck occupant's names in the deck's order.
pub fn import(deck: &Deck, body: Option<&Body>) -> Result<Imported> {
    let mut cur = deck.cursor();
    let (title, run, deck_body, places) = read_ab(&mut cur)?;
    let nseg = deck_body.segments.len();
    let (vehicles, ground) = read_c(&mut cur, nseg)?;
    let mut r = Reader {
        file: deck.file.clone(),
        body: deck_body,
        places,
        occupant_origins: Origins::default(),
        seat_origins: Origins::default(),
        vehicles,
        ground,
        seat: None,
        extra_ids: Vec::new(),
        extra_uses: BTreeMap::new(),
        roles: BTreeMap::new(),
        owners: BTreeMap::new(),
        cur,
    };
    let (occupant, seat) = r.read_rest(body)?;
    // what `simulate` checks when it loads the files, reported at the cards the values came from
    let occ = r.occupant_origins.check(&r.file, "occupant", validate::occupant(&r.file, &occupant))?;
    let st = r.seat_origins.check(&r.file, "seat", validate::seat(&r.file, &seat))?;
    let imported = Imported { title, occupant, seat, run };
    // and what it builds from them (force laws, friction, belts, motion): errors name the deck and
    // the contact, belt or function (the built model keeps no card lines)
    let deck = std::path::Path::new(&r.file);
    crate::scenario::build::build_from(&imported.scenario(deck, deck), &r.file, occ, st)?;
    Ok(imported)
}

/// Read the deck at `deck` and, when given, the GEBOD body file at `body`, and import them.
pub fn import_deck(deck: &std::path::Path, body: Option<&std::path::Path>) -> Result<Imported> {
    let body = body.map(crate::atb::gebod::read).transpose()?;
    import(&Deck::read(deck)?, body.as_ref())
}

/// Cards A and B.
fn read_ab(cur: &mut Cursor) -> Result<(String, RunControl, Body, BodyPlaces)> {
    cur.card("A.1.a")?.text(0, "date")?;
    let title = cur.card("A.1.b")?.text(0, "title")?.trim().to_string();
    cur.card("A.1.c")?.text(0, "title")?;
    let a3 = cur.card("A.3")?;
    for (i, (what, unit)) in [("unit of length", "IN."), ("unit of force", "LB."), ("unit of time", "SEC.")]
        .into_iter()
        .enumerate()
    {
        let u = a3.text(i, what)?;
        if u.trim().to_ascii_uppercase() != unit {
            return Err(refuse(&a3, i, what, format!("\"{u}\": only decks in {unit} are read")));
        }
    }
    let g = a3.v3(3, "gravity")?;
    let g_mag = if a3.f64(6, "G")? != 0.0 { a3.f64(6, "G")? } else { g[2] };
    let g_in = crate::units::G / crate::units::INCH;
    if g[0] != 0.0 || g[1] != 0.0 || (g_mag - g_in).abs() > 1e-5 * g_in {
        return Err(refuse(&a3, 3, "gravity", format!("({}, {}, {}) in/s^2 with G {}: egress applies standard gravity ({g_in:.7} in/s^2, to 1e-5) along +z", g[0], g[1], g[2], a3.f64(6, "G")?)));
    }
    let a4 = cur.card("A.4")?;
    let run = RunControl {
        outputs: id(&a4, 1, "number of outputs")?,
        output_interval_s: a4.f64(2, "output interval")?,
    };
    if !(run.output_interval_s > 0.0) || run.outputs == 0 {
        return Err(a4.error(
            2,
            "output interval",
            "a run needs a positive output interval and at least one output",
        ));
    }
    cur.card("A.5")?;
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
    Ok((title, run, body, places))
}

/// Cards C: the vehicles in deck order, and the ground's segment number.
fn read_c(cur: &mut Cursor, nseg: usize) -> Result<(Vec<Vehicle>, usize)> {
    let mut vehicles = Vec::new();
    let mut nveh = nseg;
    loop {
        let title =
            cur.card("C.1")?.text(0, "vehicle title")?.split_whitespace().collect::<Vec<_>>().join(" ");
        let a = cur.card("C.2.a")?;
        let natab = a.int(8, "interpolated points")?;
        let (at0, adt) = (a.f64(9, "start time")?, a.f64(10, "interval")?);
        let reference = match a.int(11, "motion reference")? {
            0 => MotionReferenceSpec::Inertial,
            1 => MotionReferenceSpec::Vehicle,
            v => {
                return Err(refuse(
                    &a,
                    11,
                    "motion reference",
                    format!("{v}: a vehicle moving relative to a segment"),
                ))
            }
        };
        a.zero(12, "reference segment", "a vehicle moving relative to a segment")?;
        let driven = count(&a, 13, "vehicle segment")?;
        let segment = if driven == 0 || driven > nveh {
            nveh += 1;
            nveh
        } else {
            driven
        };
        let motion = if natab < 0 {
            let b = cur.card("C.2.b")?;
            let (ltype, npts) = (b.int(0, "spline data type")?, count(&b, 2, "number of data points")?);
            if ltype != 3 {
                return Err(refuse(
                    &b,
                    0,
                    "spline data type",
                    format!("{ltype}: only acceleration tables (3) are read"),
                ));
            }
            if npts as i64 != -natab {
                return Err(refuse(
                    &a,
                    8,
                    "interpolated points",
                    format!(
                        "{} grid points for {npts} data points: ATB resamples the spline onto its grid",
                        -natab
                    ),
                ));
            }
            let ic = [cur.values("C.5", 7)?, cur.values("C.5", 7)?];
            for c in &ic {
                if c.f64(0, "time")? != 0.0 {
                    return Err(c.error(0, "time", "the two initial-condition rows must be at t = 0"));
                }
            }
            for i in 4..7 {
                ic[1].zero(i, "initial angular velocity", "a vehicle turning at t = 0")?;
            }
            let mut rows = Vec::with_capacity(npts);
            for j in 0..npts {
                let c = cur.values("C.5", 7)?;
                let row: [f64; 7] = c.f64s(0, 7, "row")?.try_into().expect("7 values");
                let grid = at0 + j as f64 * adt;
                if (row[0] - grid).abs() > 1e-9 * adt.abs().max(1.0) {
                    return Err(refuse(
                        &c,
                        0,
                        "time",
                        format!(
                            "{} s is off the C.2.a grid ({grid} s): ATB resamples the spline onto its grid",
                            row[0]
                        ),
                    ));
                }
                rows.push(row);
            }
            Motion::Table {
                position_in: ic[0].v3(1, "initial position")?,
                ypr_deg: ic[0].v3(4, "initial attitude")?,
                velocity_in_s: ic[1].v3(1, "initial velocity")?,
                rows,
                reference,
                interpolation: TableInterpolationSpec::Linear,
            }
        } else if natab > 0 {
            // Option 2: NATAB decelerations [g] along the C.2.a direction at AT0 + j ADT, from X0 at
            // VIPS along that direction; all zero: constant velocity.
            let t = cur.values("C.3", natab as usize)?;
            let d = t.f64s(0, natab as usize, "deceleration")?;
            // the direction of the deceleration (ATB's VINO12): yaw and pitch of the x axis
            let ang = a.v3(0, "direction yaw, pitch, roll")?;
            let (y, p) = (ang[0] * DEG, ang[1] * DEG);
            let dir = nalgebra::Vector3::new(y.cos() * p.cos(), y.sin() * p.cos(), p.sin());
            let v = dir * a.f64(3, "initial velocity")?;
            let velocity_in_s = [v.x, v.y, v.z];
            if d.iter().all(|x| *x == 0.0) {
                Motion::Constant { velocity_in_s }
            } else {
                if ang != [0.0; 3] {
                    return Err(refuse(&a, 0, "direction yaw, pitch, roll", "a unidirectional deceleration (option 2) along another direction than the vehicle's x axis"));
                }
                if natab % 2 == 0 {
                    return Err(refuse(&a, 8, "interpolated points", format!("{natab}: an even number of option-2 values (ATB interpolates them by pairs of intervals)")));
                }
                let rows = d
                    .iter()
                    .enumerate()
                    .map(|(j, x)| [at0 + j as f64 * adt, x * dir.x, x * dir.y, x * dir.z, 0.0, 0.0, 0.0])
                    .collect();
                Motion::Table {
                    position_in: a.v3(5, "vehicle origin")?,
                    ypr_deg: [0.0; 3],
                    velocity_in_s,
                    rows,
                    reference,
                    interpolation: TableInterpolationSpec::QuadraticPairs,
                }
            }
        } else {
            return Err(refuse(&a, 8, "interpolated points", "0: a half-sine pulse (vehicle option 1)"));
        };
        vehicles.push(Vehicle { title, line: a.line, c2a: Place::of(&a), segment, motion });
        if driven == 0 {
            return Ok((vehicles, nveh + 1));
        }
    }
}

impl<'a> Reader<'a> {
    fn kind(&self, k: usize) -> Seg {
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
    fn use_segment(&mut self, c: &Card, i: usize, k: usize) -> Result<()> {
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

    fn seat_name(&self) -> String {
        let k = self.seat.map(|s| self.vehicles[s].segment).unwrap_or(0);
        self.body.segments.get(k.wrapping_sub(1)).map(|s| s.name.clone()).unwrap_or_else(|| "SEAT".into())
    }

    /// Segment `k` (field `i` of `c`) where a contact, belt or the wind needs a body: an occupant
    /// segment or the seat.
    fn body_name(&mut self, c: &Card, i: usize, k: usize) -> Result<String> {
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
    fn ellipsoid(&mut self, c: &Card, i: usize, k: usize) -> Result<Option<u32>> {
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
    fn role(&mut self, c: &Card, i: usize, f: u32, x: UnitSpec, y: UnitSpec, role: &str) -> Result<()> {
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
    fn own(&mut self, c: &Card, i: usize, p: u32, owner: PlaneOwner) -> Result<()> {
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

    /// The force law of an F.1.b / F.3.b card, F1..F4 in fields `i..i+4`: negative F2-F4 select
    /// the rate-dependent form (their absolute values are the functions).
    fn law(&mut self, c: &Card, i: usize) -> Result<LawSpec> {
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
    fn friction(&mut self, c: &Card, i: usize) -> Result<Option<u32>> {
        let f = id(c, i, "friction")?;
        self.role(c, i, f, UnitSpec::In, UnitSpec::Dimensionless, "friction function")?;
        Ok((f != 0).then_some(f))
    }

    fn read_rest(&mut self, replacement: Option<&Body>) -> Result<(OccupantSpec, SeatSpec)> {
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

    fn read_functions(&mut self) -> Result<Vec<RawFunction>> {
        let mut out: Vec<RawFunction> = Vec::new();
        loop {
            let e1 = self.cur.card("E.1")?;
            let id = id(&e1, 0, "function id")?;
            if id == 999 {
                return Ok(out);
            }
            if out.iter().any(|f| f.id == id) {
                return Err(e1.error(0, "function id", format!("function {id} is defined twice")));
            }
            let e2 = self.cur.card("E.2")?;
            let d = e2.f64s(0, 5, "D0..D4")?;
            e2.zero(3, "D3", "a function option")?;
            let (e2_place, name) = (Place::of(&e2), e1.text(1, "title")?);
            let (form, form_place, form_fields) = if d[1] == 0.0 {
                (FormSpec::Constant(d[2]), e2_place.clone(), o::E2_CONSTANT)
            } else if d[1] > 0.0 {
                e2.zero(2, "D2", "a function option")?;
                let form = FormSpec::Polynomial {
                    coefficients: self.cur.card("E.3")?.f64s(0, 6, "coefficients")?,
                    x_min: d[0],
                    x_max: d[1],
                };
                (form, e2_place.clone(), o::E2_RANGE)
            } else {
                e2.zero(2, "D2", "a function option")?;
                let e4a = self.cur.card("E.4.a")?;
                let n = count(&e4a, 0, "number of points")?;
                let p = self.cur.values("E.4.b", 2 * n)?;
                let points = (0..n)
                    .map(|k| Ok((p.f64(2 * k, "x")?, p.f64(2 * k + 1, "y")?)))
                    .collect::<Result<_>>()?;
                let (place, fields) =
                    if n == 0 { (Place::of(&e4a), o::E4A) } else { (Place::of(&p), o::E4B) };
                (FormSpec::Table(points), place, fields)
            };
            let (path, label) = (format!("functions[{}]", out.len()), format!("function {id} \"{name}\""));
            let origins = &mut self.seat_origins;
            origins.add(format!("{path}."), &Place::of(&e1), &label, o::E1);
            origins.add(format!("{path}.d4"), &e2_place, &label, o::E2_D4);
            origins.add(format!("{path}.form"), &form_place, &label, form_fields);
            out.push(RawFunction { id, name, form, d4: d[4] });
        }
    }

    fn read_wind_functions(&mut self, n: usize) -> Result<Vec<WindPressureSpec>> {
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let a = self.cur.card("E.6.a")?;
            let b = self.cur.card("E.6.b")?;
            let path = format!("wind.pressures[{i}].");
            let label = format!("wind function {}", id(&a, 0, "function id")?);
            self.seat_origins.add(format!("{path}id"), &Place::of(&a), &label, o::E6A);
            self.seat_origins.add(&path, &Place::of(&b), &label, o::E6B);
            let reference = count(&b, 4, "reference segment")?;
            if reference != 0 && reference != self.ground {
                return Err(refuse(
                    &b,
                    4,
                    "reference segment",
                    format!(
                        "air moving with segment {reference} (the reference must be the ground, {} or 0)",
                        self.ground
                    ),
                ));
            }
            let law = if b.f64(0, "specific heats")? != 0.0 {
                WindLawSpec::Velocity {
                    specific_heat_ratio: b.f64(0, "specific heats")?,
                    sound_speed_in_s: Some(b.f64(1, "sound speed")?),
                    sound_speed_m_s: None,
                    pressure_psi: Some(b.f64(2, "absolute pressure")?),
                    pressure_pa: None,
                    velocity_segment: self.body_name(&b, 3, count(&b, 3, "velocity segment")?)?,
                }
            } else {
                let c = self.cur.card("E.6.c")?;
                let n = count(&c, 0, "number of time points")?;
                let t = self.cur.values("E.6.d", 4 * n)?;
                self.seat_origins.add(format!("{path}rows_s_psi"), &Place::of(&c), &label, o::E6C);
                for k in 0..n {
                    let row = format!("{path}rows_s_psi[{k}]");
                    self.seat_origins.add_shifted(
                        row,
                        &Place::of(&t),
                        format!("{label} row {}", k + 1),
                        o::E6D,
                        4 * k,
                    );
                }
                let rows = (0..n)
                    .map(|k| {
                        Ok([
                            t.f64(4 * k, "time")?,
                            t.f64(4 * k + 1, "px")?,
                            t.f64(4 * k + 2, "py")?,
                            t.f64(4 * k + 3, "pz")?,
                        ])
                    })
                    .collect::<Result<Vec<_>>>()?;
                WindLawSpec::Table { rows_s_psi: Some(rows), rows_s_pa: None }
            };
            out.push(WindPressureSpec { id: id(&a, 0, "function id")?, name: a.text(1, "title")?, law });
        }
        Ok(out)
    }

    fn read_torque_functions(&mut self) -> Result<Vec<TorqueFunction>> {
        let mut out = Vec::new();
        if self.cur.peek_tag().is_some_and(|t| !t.to_ascii_lowercase().starts_with("e.7")) {
            return Ok(out);
        }
        loop {
            let a = self.cur.card("E.7.a")?;
            let id = id(&a, 0, "function id")?;
            if id == 999 {
                return Ok(out);
            }
            let b = self.cur.card("E.7.b")?;
            for i in 0..5 {
                b.zero(i, "D0..D4", "values ATB V.3 reads as a blank card")?;
            }
            let c = self.cur.card("E.7.c")?;
            let n_theta = c.int(0, "NTHETA")?;
            if !(2..=50).contains(&n_theta.abs()) {
                return Err(c.error(
                    0,
                    "NTHETA",
                    format!("{n_theta}: its magnitude must be 2 to 50 (ATB's limits)"),
                ));
            }
            let n_phi = count(&c, 1, "NPHI")?;
            if n_phi == 0 {
                return Err(c.error(1, "NPHI", "must be >= 1"));
            }
            let n = n_theta.unsigned_abs() as usize;
            let mut rows = Vec::with_capacity(n_phi);
            let mut row_places = Vec::with_capacity(n_phi);
            for i in 0..n_phi {
                let r = self.cur.values("E.7.d", n)?;
                row_places.push(Place::of(&r));
                let (theta0, rest) = (
                    Some(r.f64(0, "theta0")?),
                    Some(r.f64s(1, n - 1, if n_theta > 0 { "torque" } else { "coefficient" })?),
                );
                let (torque_lb_in, polynomial_lb_in_per_rad_n) =
                    if n_theta > 0 { (rest, None) } else { (None, rest) };
                rows.push(TorqueRowSpec {
                    phi_deg: -180.0 + 360.0 * i as f64 / n_phi as f64,
                    dead_band_deg: theta0,
                    dead_band_rad: None,
                    torque_lb_in,
                    torque_n_m: None,
                    polynomial_lb_in_per_rad_n,
                    polynomial_n_m_per_rad_n: None,
                });
            }
            let spec = TorqueFunctionSpec {
                id,
                name: a.text(1, "title")?,
                d: [0.0; 5],
                n_theta: n_theta as i32,
                n_phi,
                rows,
            };
            out.push(TorqueFunction {
                spec,
                cards: [Place::of(&a), Place::of(&b), Place::of(&c)],
                rows: row_places,
            });
        }
    }

    fn read_plane_contacts(&mut self, npl: usize) -> Result<Vec<PlaneContactSpec>> {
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

    fn read_segment_contacts(&mut self) -> Result<Vec<SegmentContactSpec>> {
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

    fn read_wind_allocations(&mut self) -> Result<Vec<WindAllocationSpec>> {
        let nseg = self.body.segments.len();
        let a = self.cur.values("F.7.a", nseg)?;
        let n = (0..nseg)
            .map(|i| a.int(i, "wind on the segment").map(|v| usize::from(v != 0)))
            .sum::<Result<usize>>()?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let b = self.cur.card("F.7.b")?;
            let signed = b.int(0, "contact segment")?;
            let k = signed.unsigned_abs() as usize;
            let pseg = count(&b, 2, "wind plane segment")?;
            if pseg != self.ground {
                return Err(refuse(
                    &b,
                    2,
                    "wind plane segment",
                    format!("segment {pseg}: a wind plane not fixed in the ground ({})", self.ground),
                ));
            }
            let plane = id(&b, 3, "wind plane")?;
            self.own(&b, 2, plane, PlaneOwner::Ground)?;
            b.zero(5, "drag coefficient function", "a drag-coefficient function (not imported)")?;
            let nblock = count(&b, 6, "blocking")?;
            let path = format!("wind.allocations[{}].", out.len());
            let mut blockers = Vec::with_capacity(nblock);
            if nblock > 0 {
                let c = self.cur.values("F.7.c", 2 * nblock)?;
                for j in 0..nblock {
                    let s = count(&c, 2 * j, "blocking segment")?;
                    let blocker = format!("{path}blockers[{j}].");
                    let label = format!("wind on segment {k} blocker {}", j + 1);
                    self.seat_origins.add_shifted(blocker, &Place::of(&c), label, o::F7C, 2 * j);
                    blockers.push(WindBlockerSpec {
                        segment: self.body_name(&c, 2 * j, s)?,
                        ellipsoid: self.ellipsoid(&c, 2 * j + 1, s)?,
                    });
                }
            }
            let segment = self.body_name(&b, 0, k)?;
            self.seat_origins.add(&path, &Place::of(&b), format!("wind on {segment}"), o::F7B);
            out.push(WindAllocationSpec {
                segment,
                ellipsoid: self.ellipsoid(&b, 1, k)?,
                method: if signed < 0 { WindMethod::Grid } else { WindMethod::EntireArea },
                plane,
                pressure: id(&b, 4, "wind function")?,
                drag: None,
                blockers,
            });
        }
        Ok(out)
    }

    fn read_harness(&mut self) -> Result<HarnessSpec> {
        let a = self.cur.card("F.8.a")?;
        self.seat_origins.add("harness.", &Place::of(&a), "harness", o::F8A);
        for i in 1..5 {
            a.zero(i, "belts in harness", "more than one harness")?;
        }
        let nbelts = count(&a, 0, "belts in harness")?;
        let max_iterations = match id(&a, 5, "max iterations")? {
            0 => 10,
            n => n,
        };
        let strain_tolerance = match a.f64(6, "max strain convergence")? {
            0.0 => 0.01,
            e => e,
        };
        let b = self.cur.values("F.8.b", nbelts)?;
        let npts = (0..nbelts).map(|i| count(&b, i, "points per belt")).collect::<Result<Vec<_>>>()?;
        let mut belts = Vec::with_capacity(nbelts);
        for (n, &np) in npts.iter().enumerate() {
            let c = self.cur.card("F.8.c")?;
            let (path, label) = (format!("harness.belts[{n}]."), format!("belt {}", n + 1));
            self.seat_origins.add(&path, &Place::of(&c), &label, o::F8C);
            self.seat_origins.add_shifted(format!("{path}points"), &Place::of(&b), &label, o::F8B, n);
            let f: Vec<u32> =
                (0..4).map(|i| id(&c, i, ["F1", "F2", "F3", "F4"][i])).collect::<Result<_>>()?;
            c.zero(1, "F2", "a rate-dependent belt")?;
            self.role(&c, 0, f[0], UnitSpec::Strain, UnitSpec::Lb, "belt force-strain function")?;
            self.role(&c, 2, f[2], UnitSpec::Strain, UnitSpec::Dimensionless, "belt R function")?;
            self.role(&c, 3, f[3], UnitSpec::Strain, UnitSpec::Dimensionless, "belt G function")?;
            let mut points = Vec::with_capacity(np);
            for p in 0..np {
                let (point, place) = self.read_belt_point(p == 0 || p + 1 == np)?;
                self.seat_origins.add(
                    format!("{path}points[{p}]."),
                    &place,
                    format!("{label} point {}", p + 1),
                    o::F8D1,
                );
                points.push(point);
            }
            belts.push(BeltSpec {
                name: format!("belt {}", n + 1),
                force_strain: f[0],
                r: (f[2] != 0).then_some(f[2]),
                g: (f[3] != 0).then_some(f[3]),
                initial_slack_in: Some(c.f64(5, "initial slack")?),
                initial_slack_m: None,
                points,
            });
        }
        Ok(HarnessSpec { max_iterations, strain_tolerance, belts })
    }

    /// Cards F.8.d.1/2: segment, ellipsoid (0: a bare point; the segment's own number: on its
    /// ellipsoid), preferred-direction and delta-R flags, F1-F4 (the point's own contact: must be 0),
    /// friction (0: locked; N: function N), location; then offset and preferred direction.
    fn read_belt_point(&mut self, end: bool) -> Result<(BeltPointSpec, Place)> {
        let c = self.cur.card("F.8.d.1")?;
        let d2 = self.cur.card("F.8.d.2")?;
        let k = count(&c, 0, "segment")?;
        if k > 100 {
            return Err(refuse(&c, 0, "segment", format!("{k}: a tie point")));
        }
        for (i, what) in [(4, "F1"), (5, "F2"), (6, "F3"), (7, "F4")] {
            c.zero(i, what, "a belt point's own contact with its ellipsoid")?;
        }
        if !end && c.int(3, "delta R")? != 0 {
            return Err(refuse(&c, 3, "delta R", "an interior belt point that moves over its ellipsoid"));
        }
        let f = c.int(8, "friction")?;
        let friction = match f {
            0 => BeltPointFrictionSpec::Locked,
            f if f > 0 => {
                self.role(&c, 8, f as u32, UnitSpec::In, UnitSpec::Dimensionless, "belt friction function")?;
                BeltPointFrictionSpec::Function(f as u32)
            }
            f => return Err(refuse(&c, 8, "friction", format!("{f}: a point that never lifts off (KEEP)"))),
        };
        let e = count(&c, 1, "ellipsoid")?;
        let mut location = c.v3(9, "location")?;
        let surface = if e == 0 {
            let offset = d2.v3(0, "offset")?;
            for (l, o) in location.iter_mut().zip(offset) {
                *l += o;
            }
            BeltSurfaceSpec::Point
        } else if e == k {
            BeltSurfaceSpec::Ellipsoid
        } else {
            return Err(refuse(
                &c,
                1,
                "ellipsoid",
                format!("{e}: a belt point on another ellipsoid than segment {k}'s own"),
            ));
        };
        let point = BeltPointSpec {
            segment: self.body_name(&c, 0, k)?,
            surface,
            friction,
            location_in: Some(location),
            location_m: None,
        };
        Ok((point, Place::of(&c)))
    }
}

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
    fn read_occupant(
        &mut self,
        replacement: Option<&Body>,
        torque_functions: Vec<TorqueFunction>,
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
        let torque_functions: Vec<TorqueFunction> =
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

impl Reader<'_> {
    /// The seat spec from what was read.
    #[allow(clippy::too_many_arguments)]
    fn seat_spec(
        &mut self,
        seat: usize,
        planes: Vec<(u32, String, [V3; 3])>,
        extras: Vec<(u32, V3, V3, V3, Place)>,
        functions: Vec<RawFunction>,
        plane_contacts: Vec<PlaneContactSpec>,
        segment_contacts: Vec<SegmentContactSpec>,
        harness: Option<HarnessSpec>,
        wind: Option<WindSpec>,
    ) -> Result<SeatSpec> {
        let v = &self.vehicles[seat];
        let Motion::Table { position_in, ypr_deg, velocity_in_s, rows, reference, interpolation } = &v.motion
        else {
            return Err(Error::input_at(
                &self.file,
                v.line,
                format!("card C.2.a: the seat \"{}\" has no prescribed motion table", v.title),
            ));
        };
        let mut notes = vec![format!(
            "Imported by `egress atb import` from {}; see validation/atb/cards.md for the rules.",
            self.file
        )];
        self.seat_origins.add("pulse.", &v.c2a, format!("vehicle \"{}\"", v.title), o::C2A);
        let body = match self.body.segments.get(v.segment.wrapping_sub(1)) {
            Some(s) => {
                let place = &self.places.segments[v.segment - 1];
                self.seat_origins.add("body.", place, format!("seat segment {}", s.name), o::B2A);
                s.spec()
            }
            None => {
                notes.push("The seat vehicle has no body segment (B.2): placeholder mass properties; its motion is prescribed, so they act on nothing.".into());
                SegmentCards {
                    line: v.line,
                    name: "SEAT".into(),
                    weight_lb: 1.0,
                    moments: [1.0; 3],
                    semi_axes: [1.0; 3],
                    centre: [0.0; 3],
                    axes_ypr: [0.0; 3],
                }
                .spec()
            }
        };
        for u in self.vehicles.iter().filter(|u| !matches!(self.kind(u.segment), Seg::Seat | Seg::Aircraft)) {
            notes.push(format!(
                "Vehicle \"{}\" (card C.2.a line {}, segment {}): no force uses it; not carried.",
                u.title, u.line, u.segment
            ));
        }
        let planes = planes
            .into_iter()
            .map(|(id, name, points)| {
                let owner = self.owners.get(&id).map(|o| o.0).unwrap_or_else(|| {
                    notes.push(format!(
                        "Plane {id} \"{name}\": no allocation uses it; fixed in the aircraft by rule."
                    ));
                    PlaneOwner::Aircraft
                });
                PlaneSpec { id, name, owner, points_in: Some(points), points_m: None, role: None }
            })
            .collect();
        let mut extra_ellipsoids = Vec::with_capacity(extras.len());
        for (id, semi, centre, ypr, place) in extras {
            let k = match self.extra_uses.get(&id) {
                Some(&(k, _)) => k,
                None if (1..=self.body.segments.len()).contains(&(id as usize)) => id as usize,
                None => {
                    notes
                        .push(format!("Ellipsoid {id} (card D.5): no contact or wind uses it; not carried."));
                    continue;
                }
            };
            let segment = match self.kind(k) {
                Seg::Occupant(k) => self.body.segments[k - 1].name.clone(),
                Seg::Seat => self.seat_name(),
                _ => {
                    return Err(Error::input(
                        &self.file,
                        format!("card D.5 ellipsoid {id}: segment {k} is not a body segment or the seat"),
                    ))
                }
            };
            let path = format!("extra_ellipsoids[{}].", extra_ellipsoids.len());
            self.seat_origins.add(path, &place, format!("ellipsoid {id}"), o::D5);
            extra_ellipsoids.push(ExtraEllipsoidSpec {
                id,
                segment,
                semi_axes_in: Some(semi),
                semi_axes_m: None,
                centre_in: Some(centre),
                centre_m: None,
                yaw_pitch_roll_deg: ypr,
            });
        }
        let functions = functions
            .into_iter()
            .map(|f| {
                let (x_unit, y_unit) = match (self.roles.get(&f.id), &f.form) {
                    (Some((x, y, _)), _) => (*x, *y),
                    (None, FormSpec::Constant(_)) => (UnitSpec::In, UnitSpec::Dimensionless),
                    (None, _) => (UnitSpec::In, UnitSpec::Lb),
                };
                FunctionSpec { id: f.id, name: f.name, x_unit, y_unit, form: f.form, d4: f.d4 }
            })
            .collect();
        Ok(SeatSpec {
            name: v.title.clone(),
            source: format!("{}: cards B.2, C, D.2, D.5, E.1-E.6, F.1, F.3, F.7, F.8", self.file),
            notes,
            body,
            initial_pose: PoseSpec {
                position_in: Some(*position_in),
                position_m: None,
                yaw_pitch_roll_deg: *ypr_deg,
                velocity_in_s: Some(*velocity_in_s),
                velocity_m_s: None,
            },
            planes,
            extra_ellipsoids,
            functions,
            plane_contacts,
            segment_contacts,
            harness,
            pulse: PulseSpec::Table(TablePulseSpec {
                rows_s_g_deg_s2: rows.clone(),
                motion_reference: *reference,
                interpolation: *interpolation,
            }),
            wind,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
