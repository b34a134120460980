//! The scenario file (RON) and its command-line overrides: which occupant in which seat on which
//! pulse, how to integrate, and what-if options.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use crate::paper::pulse::TowerStats;
use crate::spec::choice::JointMethod;
use crate::{Error, Result};

/// Where the seat pulse comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub enum PulseChoice {
    /// The seat file's own pulse (ACES II: the deck's card C table; tower: its parametric pulse).
    #[default]
    Seat,
    /// A pulse CSV in the CSV contract (`time[s]`, `seat_accel[g]`), acting along the seat's rail axis.
    Csv(String),
    /// A tower pulse reconstructed from Table 1-style statistics (see `paper::pulse`), along the rail axis.
    Tower(TowerStats),
    /// No pulse: the seat stays at rest (settle and energy checks).
    Stationary,
}

/// What the joint springs take as their neutral (zero-torque) position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum JointNeutral {
    /// ATB semantics: the posture where the parent's and child's joint frames of the occupant file
    /// coincide (default).
    #[default]
    Deck,
    /// The initial seated posture (for occupant files whose joint-axis angles are estimates).
    Posture,
}

/// How the linear columns of a seat file's card C table are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum CardCReading {
    /// As ATB reads them: in the frame the table's motion-reference flag names (the ACES II deck: 0,
    /// the ground frame, ATB's inertial frame; ATB's VEHPOS).
    #[default]
    Deck,
    /// egress's older reading: along the seat's own moving axes, whatever the flag says.
    SeatAxes,
}

/// Where a plane contact's force acts on the ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum ContactPoint {
    /// At the deepest point (ATB's rho = 0) for every plane contact.
    Deepest,
    /// As ATB's PLELP: rho from the contact's friction function (E.2 D4; 1 in the ACES II deck: the
    /// centroid of the cross-section). The default. (The 1 g settle always uses the deepest point.)
    #[default]
    Deck,
}

/// How a plane contact treats the edges of the plane's parallelogram.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum PlaneEdges {
    /// As ATB: the allocation's edge-test field (card F.1) chooses. Positive: the plane's section of
    /// the ellipsoid clipped to the parallelogram, the penetration read below its centroid (PLEDG;
    /// all but the feet on the floor in the ACES II deck); 0: the point test; -1, -2: no edge test (the
    /// feet). The default.
    #[default]
    Deck,
    /// The point test for every contact: the full force while the point of application projects
    /// inside the parallelogram, none once it leaves (egress's rule before ATB's edge tests were read).
    Point,
}

/// A scenario (`--scenario FILE.ron`, or built from the command line).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// Occupant: a built-in name (`gebod-50m`, `atb-95m`, `hybrid3-50m`) or a RON file path.
    pub occupant: String,
    /// Seat: a built-in name (`aces2`, `tower`) or a RON file path.
    pub seat: String,
    /// The pulse.
    #[serde(default)]
    pub pulse: PulseChoice,
    /// Time step \[s\].
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Simulated time after the pulse start \[s\].
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    /// Settle time under 1 g before the pulse \[s\] (the first chunk; see `settle_max_s`); 0 skips the
    /// settle (the run starts from the initial posture at rest and the summary says "no settle").
    #[serde(default = "default_settle")]
    pub settle_s: f64,
    /// Longest settle \[s\]: the settle continues in 0.25 s chunks until the occupant is at rest
    /// (C.G. speed < 0.5 mm/s, every body < 5 mm/s) or this much time is spent.
    #[serde(default = "default_settle_max")]
    pub settle_max_s: f64,
    /// Run the pulse even when the settle ends at `settle_max_s` without reaching rest (the summary
    /// notes then carry a warning); by default that is an error (exit code 1).
    #[serde(default)]
    pub allow_unsettled: bool,
    /// Extra damping rate during the settle only [1/s] (switched off at t = 0).
    #[serde(default = "default_settle_damping")]
    pub settle_damping_per_s: f64,
    /// Joint method.
    #[serde(default)]
    pub method: JointMethod,
    /// How the occupant is seated: a built-in posture (`ejection`, `deck`) or a posture file
    /// (`spec::positioning`); `None`: `ejection` ([`DEFAULT_POSTURE`]).
    #[serde(default)]
    pub posture: Option<String>,
    /// Override of the posture's clearance between the back segments and the back \[m\] (the pelvis
    /// this much forward on the cushion), >= 0.
    #[serde(default)]
    pub posture_back_gap_m: Option<f64>,
    /// Override of the posture's torso lean \[deg\] (positive: top rearward).
    #[serde(default)]
    pub posture_torso_lean_deg: Option<f64>,
    /// Override of the posture's head clearance from the head pad \[m\] (head forward of the pad), >= 0.
    #[serde(default)]
    pub posture_head_gap_m: Option<f64>,
    /// Neutral posture of the joint springs; `None`: the posture's, else the occupant file's.
    #[serde(default)]
    pub joint_neutral: Option<JointNeutral>,
    /// Override every belt's initial slack \[m\] (negative = pretension); `None` keeps the seat file's.
    #[serde(default)]
    pub belt_slack_m: Option<f64>,
    /// Every belt's initial tension \[N\], >= 0: the slack is set so that the belt's force-strain
    /// law gives it at t = 0 (replaces `belt_slack_m` and the seat file's slack); `None` keeps those.
    #[serde(default)]
    pub belt_pretension_n: Option<f64>,
    /// Factor on every belt's force-strain function (belt stiffness what-if), > 0.
    #[serde(default = "one")]
    pub belt_stiffness_scale: f64,
    /// Offset of every seat-fixed belt anchor, seat frame \[m\]: x forward, y outward from the centre
    /// line (the sign follows each anchor's side; anchors on the centre line keep y), z down.
    #[serde(default)]
    pub anchor_offset_m: [f64; 3],
    /// Scale factor on the force functions of the contacts on the cushion (seat-pan) planes, > 0.
    #[serde(default = "one")]
    pub cushion_scale: f64,
    /// The back's recline from the aircraft vertical \[deg\] (positive: top rearward); `None` keeps the
    /// seat file's. The back and head-pad planes turn about the seat's y axis through the back-pan hinge
    /// (see `body::seat_params`).
    #[serde(default)]
    pub back_angle_deg: Option<f64>,
    /// The pan's angle from the aircraft horizontal \[deg\] (positive: front edge up); `None` keeps the
    /// seat file's. The cushion planes turn about the seat's y axis through the back-pan hinge.
    #[serde(default)]
    pub pan_angle_deg: Option<f64>,
    /// Factor on the pulse's linear accelerations (the seat's angular accelerations are kept), > 0.
    #[serde(default = "one")]
    pub pulse_scale: f64,
    /// Segment-segment (ellipsoid-ellipsoid) contacts on or off.
    #[serde(default = "yes")]
    pub segment_contacts: bool,
    /// Extra initial pitch of a segment about the seat's lateral (y) axis \[deg\], applied to the named
    /// segment and everything distal to it (e.g. `{"H": 10}` tips the head 10 deg back, see ATB pitch sign).
    #[serde(default)]
    pub pitch_deg: BTreeMap<String, f64>,
    /// How card C's linear columns are read.
    #[serde(default)]
    pub card_c: CardCReading,
    /// Apply the seat table's angular accelerations (the seat turns); `false` keeps the seat's
    /// initial attitude (ATB's `norotation` variant).
    #[serde(default = "yes")]
    pub seat_rotation: bool,
    /// Apply the seat file's windblast (ATB's `nowind` variant: `false`).
    #[serde(default = "yes")]
    pub wind: bool,
    /// Recompute the wind load every this many steps, holding it in between (>= 1; 1 = every step,
    /// the default). 5 (0.5 ms at dt = 1e-4 s, half ATB's largest step on the ACES II deck) changes
    /// the deck's C.G. path over the catapult phase by 0.1 % of its excursion and runs 1.8x faster.
    #[serde(default = "one_step")]
    pub wind_every_steps: usize,
    /// Tolerance of the wind grid's geometry refresh \[m\], `>= 0`: a grid allocation's loaded cells
    /// and centre of pressure are held until the blockers, the wind plane or the wind direction have
    /// shifted by more than this relative to its ellipsoid (`forces/wind_refresh.rs`); the pressure is
    /// applied every step. 0 (the default) refreshes every step, exactly. Written only when set.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub wind_refresh_m: f64,
    /// Where plane-contact forces act.
    #[serde(default)]
    pub contact_point: ContactPoint,
    /// Let harness points on an ellipsoid lift off and return as ATB's HBPLAY (off by default: with it
    /// the GEBOD 50th's settle in the tower seat does not reach rest, its shoulder-strap points lifting
    /// off and returning on the chest at 26 mm/s after 6 s; ATB decks run without a settle).
    #[serde(default)]
    pub belt_lift_off: bool,
    /// How plane contacts treat the planes' edges.
    #[serde(default)]
    pub plane_edges: PlaneEdges,
    /// Turn a pin joint's child frame onto the parent's pin axis where the initial posture leaves
    /// them apart (ATB decks may; off by default: a hand-written occupant with misaligned pins is an
    /// error). `egress simulate --atb` turns it on.
    #[serde(default)]
    pub align_pin_axes: bool,
}

/// The largest time step a run accepts (exclusive), 2.407e-4 s: every run records the head
/// accelerometer (`outputs::channels`, CFC 1000), and the SAE J211 filter's two-pole stage is designed
/// at 2.0775 x CFC, which must lie below the Nyquist frequency (`signal::cfc::check_sample_rate`).
/// The contact stiffnesses alone would allow 1e-3 s.
pub fn max_dt_s() -> f64 {
    1.0 / (2.0 * crate::signal::cfc::Cfc::Cfc1000.design_hz())
}

fn default_dt() -> f64 {
    1e-4
}
fn default_duration() -> f64 {
    0.5
}
fn default_settle() -> f64 {
    1.2
}
fn default_settle_max() -> f64 {
    6.0
}
fn default_settle_damping() -> f64 {
    5.0
}
fn one() -> f64 {
    1.0
}
fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn one_step() -> usize {
    1
}
fn yes() -> bool {
    true
}

/// Largest factor `cushion_scale`, `belt_stiffness_scale` and `pulse_scale` accept [-].
const MAX_SCALE: f64 = 1000.0;

/// The default occupant (a built-in name): GEBOD 50th percentile male.
pub const DEFAULT_OCCUPANT: &str = "gebod-50m";
/// The default posture (a built-in name): the trained ejection posture, seated by the procedure.
pub const DEFAULT_POSTURE: &str = "ejection";
/// The default seat (a built-in name): ACES II on its deck pulse.
pub const DEFAULT_SEAT: &str = "aces2";

impl ScenarioSpec {
    /// The default run: GEBOD 50th male in the ACES II seat on its deck pulse.
    pub fn default_for(occupant: &str, seat: &str) -> Self {
        ScenarioSpec {
            occupant: occupant.into(),
            seat: seat.into(),
            pulse: PulseChoice::Seat,
            dt_s: default_dt(),
            duration_s: default_duration(),
            settle_s: default_settle(),
            settle_max_s: default_settle_max(),
            allow_unsettled: false,
            settle_damping_per_s: default_settle_damping(),
            method: JointMethod::Impulse,
            posture: None,
            posture_back_gap_m: None,
            posture_torso_lean_deg: None,
            posture_head_gap_m: None,
            joint_neutral: None,
            belt_slack_m: None,
            belt_pretension_n: None,
            belt_stiffness_scale: 1.0,
            anchor_offset_m: [0.0; 3],
            cushion_scale: 1.0,
            back_angle_deg: None,
            pan_angle_deg: None,
            pulse_scale: 1.0,
            segment_contacts: true,
            pitch_deg: BTreeMap::new(),
            card_c: CardCReading::Deck,
            seat_rotation: true,
            wind: true,
            wind_every_steps: 1,
            wind_refresh_m: 0.0,
            contact_point: ContactPoint::Deck,
            belt_lift_off: false,
            plane_edges: PlaneEdges::Deck,
            align_pin_axes: false,
        }
    }

    /// Check the numeric options; `src` names the scenario in errors.
    pub fn validate(&self, src: &str) -> Result<()> {
        let pos = |f: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(src, f, format!("must be > 0, got {}", crate::units::readable(v))))
            }
        };
        let nonneg = |f: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(src, f, format!("must be >= 0, got {}", crate::units::readable(v))))
            }
        };
        pos("dt_s", self.dt_s)?;
        pos("duration_s", self.duration_s)?;
        nonneg("settle_s", self.settle_s)?;
        nonneg("settle_max_s", self.settle_max_s)?;
        if self.settle_max_s < self.settle_s {
            return Err(Error::invalid(
                src,
                "settle_max_s",
                format!("{} s is shorter than settle_s = {} s", self.settle_max_s, self.settle_s),
            ));
        }
        nonneg("settle_damping_per_s", self.settle_damping_per_s)?;
        // a factor beyond MAX_SCALE is no what-if but an other seat (write its functions instead); past
        // about 1e8 the run diverges, past 1e300 the loads overflow
        for (f, v) in [
            ("cushion_scale", self.cushion_scale),
            ("belt_stiffness_scale", self.belt_stiffness_scale),
            ("pulse_scale", self.pulse_scale),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= MAX_SCALE) {
                return Err(Error::invalid(
                    src,
                    f,
                    format!("factor {} must lie in (0, {MAX_SCALE}]", crate::units::readable(v)),
                ));
            }
        }
        if let Some(t) = self.belt_pretension_n {
            nonneg("belt_pretension_n", t)?;
        }
        if let Some(sl) = self.belt_slack_m.filter(|&sl| sl > crate::limits::MAX_BELT_SLACK_M) {
            let why = format!(
                "{} m is beyond {} m of slack (limits::MAX_BELT_SLACK_M): such a belt restrains nothing",
                crate::units::readable(sl),
                crate::limits::MAX_BELT_SLACK_M
            );
            return Err(Error::invalid(src, "belt_slack_m", why));
        }
        for (f, d) in ["anchor_dx_m", "anchor_dy_m", "anchor_dz_m"].iter().zip(self.anchor_offset_m) {
            crate::limits::magnitude(d, crate::limits::MAX_ANCHOR_MOVE_M, "m", "MAX_ANCHOR_MOVE_M")
                .map_err(|m| Error::invalid(src, *f, format!("{m}: the anchor would be off the seat")))?;
        }
        for (f, a) in [("back_angle_deg", self.back_angle_deg), ("pan_angle_deg", self.pan_angle_deg)] {
            if let Some(a) = a.filter(|a| !(a.is_finite() && a.abs() < 60.0)) {
                return Err(Error::invalid(src, f, format!("{a} deg must lie in (-60, 60)")));
            }
        }
        if self.duration_s < 2.0 * self.dt_s {
            return Err(Error::invalid(
                src,
                "duration_s",
                format!(
                    "{} s is shorter than two steps of {} s (a run needs at least three samples)",
                    crate::units::readable(self.duration_s),
                    self.dt_s
                ),
            ));
        }
        if self.wind_every_steps == 0 {
            return Err(Error::invalid(src, "wind_every_steps", "must be >= 1"));
        }
        if !(self.wind_refresh_m.is_finite() && self.wind_refresh_m >= 0.0) {
            let why = format!("{} m must be finite and >= 0", self.wind_refresh_m);
            return Err(Error::invalid(src, "wind_refresh_m", why));
        }
        use crate::limits::{check, MAX_SETTLE_STEPS, MAX_STEPS};
        check(self.duration_s, self.dt_s, MAX_STEPS, "steps")
            .map_err(|m| Error::invalid(src, "duration_s", m))?;
        check(self.settle_max_s, self.dt_s, MAX_SETTLE_STEPS, "settle steps")
            .map_err(|m| Error::invalid(src, "settle_max_s", m))?;
        if !(self.dt_s < max_dt_s()) {
            return Err(Error::invalid(
                src,
                "dt_s",
                format!(
                    "{} s is too coarse: every run records the head acceleration, whose SAE J211 CFC 1000 \
                     filter needs a sample rate above 2 x 2.0775 x 1000 Hz = {:.0} Hz (use dt_s < {:.3e} s)",
                    self.dt_s,
                    1.0 / max_dt_s(),
                    max_dt_s()
                ),
            ));
        }
        let max_gap = crate::limits::MAX_POSTURE_GAP_M;
        for (f, g) in
            [("posture_back_gap_m", self.posture_back_gap_m), ("posture_head_gap_m", self.posture_head_gap_m)]
        {
            if let Some(g) = g.filter(|g| !(g.is_finite() && (0.0..=max_gap).contains(g))) {
                let why = format!(
                    "{} m: a clearance must lie in [0, {max_gap} m] (limits::MAX_POSTURE_GAP_M)",
                    crate::units::readable(g)
                );
                return Err(Error::invalid(src, f, why));
            }
        }
        if let Some(a) = self.posture_torso_lean_deg.filter(|a| !(a.is_finite() && a.abs() <= 45.0)) {
            return Err(Error::invalid(
                src,
                "posture_torso_lean_deg",
                format!("{a} deg must lie in [-45, 45]"),
            ));
        }
        for (seg, d) in &self.pitch_deg {
            if !(d.is_finite() && d.abs() <= 90.0) {
                return Err(Error::invalid(
                    src,
                    format!("pitch_deg.{seg}"),
                    format!("{d} deg must lie in [-90, 90]"),
                ));
            }
        }
        Ok(())
    }
}
