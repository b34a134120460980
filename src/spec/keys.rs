//! The `--set` keys: one registry (name, value kind and unit, meaning, how it changes the scenario)
//! from which [`ScenarioSpec::set`](crate::spec::scenario::ScenarioSpec::set), the `--set` part of the CLI help and
//! the README's table are all produced (`tests/seat_schema.rs` checks the README table is
//! [`markdown_table`]'s output).

use crate::spec::choice::JointMethod;
use crate::spec::scenario::{
    CardCReading, ContactPoint, JointNeutral, PlaneEdges, PulseChoice, ScenarioSpec,
};
use crate::units::INCH;
use crate::{Error, Result};

/// What a key's value is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A finite number in the unit given (`-` for a pure number).
    Number(&'static str),
    /// `true` or `false`.
    Flag,
    /// One of the listed words.
    Choice(&'static [&'static str]),
    /// A whole number >= 1.
    Count,
}

/// A key's value, parsed by its [`Kind`] (which it keeps: an accessor of another kind is an error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Value {
    /// The kind it was parsed by.
    kind: Kind,
    /// [`Kind::Number`]: the number (in the key's unit); otherwise 0.
    number: f64,
    /// [`Kind::Choice`]: the index of the word in the list; [`Kind::Count`]: the count; otherwise 0.
    whole: usize,
    /// [`Kind::Flag`]: the flag; otherwise `false`.
    flag: bool,
}

impl Value {
    fn of(kind: Kind) -> Value {
        Value { kind, number: 0.0, whole: 0, flag: false }
    }
    fn wrong(&self, want: &str) -> Error {
        Error::input("--set", format!("internal: key registry applies a {want} to {self:?}"))
    }
    /// The number.
    pub fn num(&self) -> Result<f64> {
        match self.kind {
            Kind::Number(_) => Ok(self.number),
            _ => Err(self.wrong("number")),
        }
    }
    /// The flag.
    pub fn flag(&self) -> Result<bool> {
        match self.kind {
            Kind::Flag => Ok(self.flag),
            _ => Err(self.wrong("flag")),
        }
    }
    /// The element of `options` the chosen word names (`options` in the order of the key's words).
    pub fn pick<T: Clone>(&self, options: &[T]) -> Result<T> {
        match self.kind {
            Kind::Choice(_) if self.whole < options.len() => Ok(options[self.whole].clone()),
            _ => Err(self.wrong("choice")),
        }
    }
    /// The count.
    pub fn count(&self) -> Result<usize> {
        match self.kind {
            Kind::Count => Ok(self.whole),
            _ => Err(self.wrong("count")),
        }
    }
}

/// How a key changes a scenario: `(scenario, value, the part of the key matched by `<...>`)`.
pub type Apply = fn(&mut ScenarioSpec, Value, &str) -> Result<()>;

/// One `--set` key.
#[derive(Clone, Copy)]
pub struct Key {
    /// The key; a `<WORD>` part matches any non-empty text (e.g. `pitch.<SEGMENT>_deg`).
    pub name: &'static str,
    /// Its value.
    pub kind: Kind,
    /// What it does (one sentence or two).
    pub doc: &'static str,
    /// A value to show in examples and to test the key with.
    pub example: &'static str,
    /// Applies it.
    pub apply: Apply,
}

impl std::fmt::Debug for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Key").field("name", &self.name).field("kind", &self.kind).finish()
    }
}

impl Key {
    /// The `<WORD>` part of `key` when `key` is this key, `Some("")` for a key without one.
    pub fn matches<'k>(&self, key: &'k str) -> Option<&'k str> {
        match (self.name.find('<'), self.name.find('>')) {
            (Some(a), Some(b)) if a < b => {
                let (pre, post) = (&self.name[..a], &self.name[b + 1..]);
                key.strip_prefix(pre).and_then(|r| r.strip_suffix(post)).filter(|w| !w.is_empty())
            }
            _ => (self.name == key).then_some(""),
        }
    }

    /// The value kind as written in the help and README (`number [s]`, `true or false`, ...).
    pub fn kind_text(&self) -> String {
        match self.kind {
            Kind::Number("-") => "number".into(),
            Kind::Number(u) => format!("number [{u}]"),
            Kind::Flag => "true or false".into(),
            Kind::Choice(words) => words.join(" or "),
            Kind::Count => "whole number >= 1".into(),
        }
    }

    /// Parse `v` by the key's kind.
    pub fn parse(&self, key: &str, v: &str) -> Result<Value> {
        let bad = |m: String| Error::input("--set", m);
        match self.kind {
            Kind::Number(_) => {
                let x: f64 = v.parse().map_err(|_| bad(format!("{key}: `{v}` is not a number")))?;
                if x.is_finite() {
                    Ok(Value { number: x, ..Value::of(self.kind) })
                } else {
                    Err(bad(format!("{key}: `{v}` is not finite")))
                }
            }
            Kind::Flag => v
                .parse()
                .map(|flag| Value { flag, ..Value::of(self.kind) })
                .map_err(|_| bad(format!("{key}: `{v}` (use true or false)"))),
            Kind::Choice(words) => words
                .iter()
                .position(|w| *w == v)
                .map(|whole| Value { whole, ..Value::of(self.kind) })
                .ok_or_else(|| {
                    let hint =
                        if self.name == "pulse" { "; CSV and tower pulses have their own flags" } else { "" };
                    bad(format!("{key}: `{v}` (use {}{hint})", words.join(" or ")))
                }),
            Kind::Count => v
                .parse()
                .ok()
                .filter(|n| *n >= 1)
                .map(|whole| Value { whole, ..Value::of(self.kind) })
                .ok_or_else(|| bad(format!("{key}: `{v}` (a whole number >= 1)"))),
        }
    }
}

/// Every `--set` key, in the order the help lists them.
pub static KEYS: &[Key] = &[
    Key {
        name: "dt_s",
        kind: Kind::Number("s"),
        doc: "time step (< 2.407e-4 s: the head accelerometer's SAE J211 CFC 1000 filter needs a sample rate above 4155 Hz)",
        example: "5e-5",
        apply: |s, v, _| {
            s.dt_s = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "duration_s",
        kind: Kind::Number("s"),
        doc: "simulated time after the pulse start",
        example: "0.3",
        apply: |s, v, _| {
            s.duration_s = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "settle_s",
        kind: Kind::Number("s"),
        doc: "first settle chunk under 1 g before the pulse; 0 skips the settle",
        example: "0.5",
        apply: |s, v, _| {
            s.settle_s = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "settle_max_s",
        kind: Kind::Number("s"),
        doc: "longest settle: 0.5 s chunks until the occupant is at rest or this much time is spent",
        example: "8",
        apply: |s, v, _| {
            s.settle_max_s = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "allow_unsettled",
        kind: Kind::Flag,
        doc: "run the pulse even if the settle does not reach rest (a warning in the summary notes)",
        example: "true",
        apply: |s, v, _| {
            s.allow_unsettled = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "settle_damping_per_s",
        kind: Kind::Number("1/s"),
        doc: "extra damping rate during the settle only",
        example: "10",
        apply: |s, v, _| {
            s.settle_damping_per_s = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "method",
        kind: Kind::Choice(&["impulse", "multibody"]),
        doc: "joint method: rapier impulse joints (default) or reduced-coordinate multibody joints (~10x slower)",
        example: "multibody",
        apply: |s, v, _| {
            s.method = v.pick(&[JointMethod::Impulse, JointMethod::Multibody])?;
            Ok(())
        },
    },
    Key {
        name: "posture",
        kind: Kind::Choice(&["ejection", "deck"]),
        doc: "how the occupant is seated (`postures/*.ron`): `ejection` seats it against the back, cushion, head pad and floor and holds its angles while it settles; `deck` keeps the occupant file's own posture (a posture file: `--posture FILE`)",
        example: "deck",
        apply: |s, v, _| {
            s.posture = Some(v.pick(&["ejection".to_string(), "deck".to_string()])?);
            Ok(())
        },
    },
    Key {
        name: "posture.back_gap_m",
        kind: Kind::Number("m"),
        doc: "the posture's clearance between the torso and the seat back (the pelvis this far forward on the cushion), >= 0",
        example: "0.02",
        apply: |s, v, _| {
            s.posture_back_gap_m = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "posture.back_gap_in",
        kind: Kind::Number("in"),
        doc: "as `posture.back_gap_m`, in inches",
        example: "1",
        apply: |s, v, _| {
            s.posture_back_gap_m = Some(v.num()? * INCH);
            Ok(())
        },
    },
    Key {
        name: "posture.head_gap_m",
        kind: Kind::Number("m"),
        doc: "the posture's clearance between the head and the head pad (head forward of the pad), >= 0",
        example: "0.05",
        apply: |s, v, _| {
            s.posture_head_gap_m = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "posture.head_gap_in",
        kind: Kind::Number("in"),
        doc: "as `posture.head_gap_m`, in inches",
        example: "2",
        apply: |s, v, _| {
            s.posture_head_gap_m = Some(v.num()? * INCH);
            Ok(())
        },
    },
    Key {
        name: "posture.torso_lean_deg",
        kind: Kind::Number("deg"),
        doc: "the posture's extra torso pitch about the seat's y axis before seating (positive: top rearward), within +-45",
        example: "-5",
        apply: |s, v, _| {
            s.posture_torso_lean_deg = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "joint_neutral",
        kind: Kind::Choice(&["deck", "posture"]),
        doc: "zero-torque posture of the joint springs: the occupant file's joint frames (ATB) or the initial (positioned) posture; default: the posture's (`ejection`: the initial posture)",
        example: "posture",
        apply: |s, v, _| {
            s.joint_neutral = Some(v.pick(&[JointNeutral::Deck, JointNeutral::Posture])?);
            Ok(())
        },
    },
    Key {
        name: "belt_slack_m",
        kind: Kind::Number("m"),
        doc: "every belt's initial slack (negative = pretension by length); replaces the seat file's",
        example: "0.01",
        apply: |s, v, _| {
            s.belt_slack_m = Some(v.num()?);
            s.belt_pretension_n = None;
            Ok(())
        },
    },
    Key {
        name: "belt_slack_in",
        kind: Kind::Number("in"),
        doc: "as `belt_slack_m`, in inches",
        example: "0.5",
        apply: |s, v, _| {
            let max_in = crate::limits::MAX_BELT_SLACK_M / INCH;
            if v.num()? > max_in {
                let x = crate::units::readable(v.num()?);
                let why = format!("belt_slack_in: {x} in is beyond {max_in:.1} in of slack (limits::MAX_BELT_SLACK_M = 1 m): such a belt restrains nothing");
                return Err(Error::input("--set", why));
            }
            s.belt_slack_m = Some(v.num()? * INCH);
            s.belt_pretension_n = None;
            Ok(())
        },
    },
    Key {
        name: "belt_pretension_n",
        kind: Kind::Number("N"),
        doc: "every belt's initial tension (>= 0): its slack set so that the belt law gives this tension at t = 0 (replaces `belt_slack_*`)",
        example: "200",
        apply: |s, v, _| {
            s.belt_pretension_n = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "belt_stiffness_scale",
        kind: Kind::Number("-"),
        doc: "factor (0 < factor <= 1000) on every belt's force-strain function",
        example: "1.5",
        apply: |s, v, _| {
            s.belt_stiffness_scale = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "anchor_dx_m",
        kind: Kind::Number("m"),
        doc: "moves every seat-fixed belt anchor along the seat's x axis (forward)",
        example: "0.02",
        apply: |s, v, _| {
            s.anchor_offset_m[0] = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "anchor_dy_m",
        kind: Kind::Number("m"),
        doc: "moves every seat-fixed belt anchor outward from the centre line (away from y = 0; anchors on it stay)",
        example: "0.01",
        apply: |s, v, _| {
            s.anchor_offset_m[1] = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "anchor_dz_m",
        kind: Kind::Number("m"),
        doc: "moves every seat-fixed belt anchor along the seat's z axis (down)",
        example: "-0.02",
        apply: |s, v, _| {
            s.anchor_offset_m[2] = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "cushion_scale",
        kind: Kind::Number("-"),
        doc: "factor (0 < factor <= 1000) on the force functions of the contacts on the cushion (seat-pan) planes",
        example: "0.5",
        apply: |s, v, _| {
            s.cushion_scale = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "back_angle_deg",
        kind: Kind::Number("deg"),
        doc: "the back's recline from the aircraft vertical (ACES II: 13): back and head-pad planes turned about the seat's y axis through the back-pan hinge",
        example: "8",
        apply: |s, v, _| {
            s.back_angle_deg = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "pan_angle_deg",
        kind: Kind::Number("deg"),
        doc: "the pan's angle from the aircraft horizontal, front edge up (ACES II: 6): cushion planes turned about the seat's y axis through the back-pan hinge",
        example: "10",
        apply: |s, v, _| {
            s.pan_angle_deg = Some(v.num()?);
            Ok(())
        },
    },
    Key {
        name: "pulse_scale",
        kind: Kind::Number("-"),
        doc: "factor (0 < factor <= 1000) on the pulse's linear accelerations (the seat's angular accelerations are kept)",
        example: "1.2",
        apply: |s, v, _| {
            s.pulse_scale = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "segment_contacts",
        kind: Kind::Flag,
        doc: "segment-segment (ellipsoid-ellipsoid) contacts on or off",
        example: "false",
        apply: |s, v, _| {
            s.segment_contacts = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "pulse",
        kind: Kind::Choice(&["seat", "none"]),
        doc: "the seat file's own pulse, or none (the seat at rest)",
        example: "none",
        apply: |s, v, _| {
            s.pulse = v.pick(&[PulseChoice::Seat, PulseChoice::Stationary])?;
            Ok(())
        },
    },
    Key {
        name: "card_c",
        kind: Kind::Choice(&["deck", "seat_axes"]),
        doc: "card C's linear columns in the frame the deck's motion-reference flag names (ATB), or along the seat's moving axes",
        example: "seat_axes",
        apply: |s, v, _| {
            s.card_c = v.pick(&[CardCReading::Deck, CardCReading::SeatAxes])?;
            Ok(())
        },
    },
    Key {
        name: "seat_rotation",
        kind: Kind::Flag,
        doc: "apply the seat table's angular accelerations (false: ATB's `norotation` variant)",
        example: "false",
        apply: |s, v, _| {
            s.seat_rotation = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "wind",
        kind: Kind::Flag,
        doc: "apply the seat file's windblast (false: ATB's `nowind` variant)",
        example: "false",
        apply: |s, v, _| {
            s.wind = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "wind_every_steps",
        kind: Kind::Count,
        doc: "recompute the whole wind load (geometry and pressure) every this many steps, holding it in between; `wind_refresh_m` holds the geometry only, refreshed on motion",
        example: "5",
        apply: |s, v, _| {
            s.wind_every_steps = v.count()?;
            Ok(())
        },
    },
    Key {
        name: "wind_refresh_m",
        kind: Kind::Number("m"),
        doc: "refresh a wind grid's blocking, exposed area and centre of pressure only when its blockers, wind plane or wind direction have shifted by more than this relative to its ellipsoid (the pressure still every step; 0, the default: every step)",
        example: "0.002",
        apply: |s, v, _| {
            s.wind_refresh_m = v.num()?;
            Ok(())
        },
    },
    Key {
        name: "contact_point",
        kind: Kind::Choice(&["deepest", "deck"]),
        doc: "where plane-contact forces act: the deepest point, or ATB's point of application from the friction function (default)",
        example: "deepest",
        apply: |s, v, _| {
            s.contact_point = v.pick(&[ContactPoint::Deepest, ContactPoint::Deck])?;
            Ok(())
        },
    },
    Key {
        name: "belt_lift_off",
        kind: Kind::Flag,
        doc: "harness points on an ellipsoid lift off and return (ATB's HBPLAY)",
        example: "true",
        apply: |s, v, _| {
            s.belt_lift_off = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "plane_edges",
        kind: Kind::Choice(&["deck", "point"]),
        doc: "plane-contact edges as the deck's edge test says (ATB), or the point test for every contact",
        example: "point",
        apply: |s, v, _| {
            s.plane_edges = v.pick(&[PlaneEdges::Deck, PlaneEdges::Point])?;
            Ok(())
        },
    },
    Key {
        name: "align_pin_axes",
        kind: Kind::Flag,
        doc: "turn a pin joint's child frame onto the parent's pin axis where the posture leaves them apart",
        example: "true",
        apply: |s, v, _| {
            s.align_pin_axes = v.flag()?;
            Ok(())
        },
    },
    Key {
        name: "pitch.<SEGMENT>_deg",
        kind: Kind::Number("deg"),
        doc: "extra initial pitch of a segment and everything distal to it about the seat's y axis (within +-90); applied before the seating procedure, which then turns the head onto the head pad about the lower neck; the `ejection` posture holds it through the settle",
        example: "10",
        apply: |s, v, seg| {
            s.pitch_deg.insert(seg.to_string(), v.num()?);
            Ok(())
        },
    },
];

/// The key `k` names, and its `<...>` part.
pub fn find(k: &str) -> Option<(&'static Key, &str)> {
    KEYS.iter().find_map(|key| key.matches(k).map(|w| (key, w)))
}

/// Apply one `key=value` to `spec`.
pub fn apply(spec: &mut ScenarioSpec, kv: &str) -> Result<()> {
    let (k, v) =
        kv.split_once('=').ok_or_else(|| Error::input("--set", format!("`{kv}`: expected key=value")))?;
    let (k, v) = (k.trim(), v.trim());
    let (key, word) = find(k).ok_or_else(|| {
        let names: Vec<&str> = KEYS.iter().map(|k| k.name).collect();
        Error::input("--set", format!("unknown key `{k}` (known: {})", names.join(", ")))
    })?;
    (key.apply)(spec, key.parse(k, v)?, word)
}

/// Keys that set one quantity: a run names at most one key of a group (the belts' slack is set by
/// length, in either unit, or by the tension it gives).
const SAME_QUANTITY: &[&[&str]] = &[
    &["belt_slack_m", "belt_slack_in", "belt_pretension_n"],
    &["posture.back_gap_m", "posture.back_gap_in"],
    &["posture.head_gap_m", "posture.head_gap_in"],
];

/// The key of `key=value` as written (trimmed; the whole text when there is no `=`).
pub fn key_of(kv: &str) -> &str {
    kv.split_once('=').map_or(kv, |(k, _)| k).trim()
}

/// Refuse a run whose settings name one quantity twice: `given` pairs how each setting was given
/// (`--set`, `--vary`, a flag such as `--no-settle`) with the key it sets. The same key twice, or two
/// keys of one group (the belts' slack, by length or by tension), is an input error naming both; otherwise one of them would
/// silently replace the other (and a sweep's rows would be labelled with a value they did not use).
pub fn check_distinct(given: &[(&str, &str)]) -> Result<()> {
    let quantity = |k: &str| SAME_QUANTITY.iter().position(|g| g.contains(&k));
    for (i, (how_b, b)) in given.iter().enumerate() {
        for (how_a, a) in &given[..i] {
            let msg = if a == b {
                format!("`{a}` is given twice, by {how_a} and by {how_b}: give it once")
            } else if quantity(a).is_some_and(|q| quantity(b) == Some(q)) {
                format!("`{a}` ({how_a}) and `{b}` ({how_b}) set the same quantity: give one")
            } else {
                continue;
            };
            return Err(Error::input(*how_b, msg));
        }
    }
    Ok(())
}

/// The `--set` keys as the CLI help lists them: one line per key.
pub fn help_text() -> String {
    let mut s = String::from("--set keys:\n");
    for k in KEYS {
        s.push_str(&format!("  {} ({}): {}\n", k.name, k.kind_text(), k.doc));
    }
    s
}

/// The `--set` keys as the README's markdown table.
pub fn markdown_table() -> String {
    let mut s = String::from("| key | value | what it does |\n|---|---|---|\n");
    for k in KEYS {
        s.push_str(&format!("| `{}` | {} | {} |\n", k.name, k.kind_text(), k.doc));
    }
    s
}

impl ScenarioSpec {
    /// Apply one `key=value` override (`--set`): the keys, their values and meanings are the
    /// registry [`KEYS`] (`egress simulate --help` and the README list them from it).
    pub fn set(&mut self, kv: &str) -> Result<()> {
        apply(self, kv)
    }
}
