//! Scenario -> multibody assembly: the validated ATB occupant and seat (`body`) converted into the
//! engine's SI description (`multibody::AssemblyDesc`), with the what-if options applied.
//!
//! Frames. The engine frame is the seat frame at t = 0 (ATB axes: x forward, y right,
//! z down; origin at the seat reference point, which is also the seat segment's C.G. in ATB's
//! convention). The aircraft moves at constant velocity, so aircraft-fixed planes (floor, rudder
//! pedals) are fixed in the engine frame; their deck coordinates (aircraft frame) are transformed
//! with the seat's initial pose. Gravity is `R_seat^T (0, 0, g)`: the ACES II seat is pitched 13 deg.
//!
//! Modelling notes (also in the run summary): ATB E.7 joint-torque functions (the ACES II shoulders)
//! are ball joints' flexure tables ([`crate::forces::joint_function`]). Belt points stay fixed in their
//! segments (friction and locks at the points are modelled; with `belt_lift_off` points on an
//! ellipsoid lift off and return as in ATB's HBPLAY; ATB's sliding of points over the body
//! surface is not modelled). Plane-contact forces act at ATB's point of application (`contact_point`,
//! default the deck's rho; the settle uses the deepest point) over the plane's section clipped to its
//! parallelogram where the deck's edge test asks for it (`plane_edges`).
//!
//! Files: this one holds [`Scenario`], [`build`] and [`build_from`] and the engine settings; the
//! parts of the description are built in `occupant` (the posture's extra pitches, the bodies with
//! their ellipsoids, the joints, pin-axis alignment), `contacts` (seat planes and contact
//! allocations), `laws` (seat functions and laws as engine force functions, contact laws, friction
//! and joint springs), `harness` (seat anchors and belts, the pretension's slack), `motion` (the
//! seat's prescribed motion from the pulse) and `windblast` (wind laws and allocations).

mod contacts;
mod harness;
mod laws;
mod motion;
mod occupant;
mod position;
mod windblast;

use nalgebra::Vector3;

use crate::engine::run::Settings;
use crate::model::assembly::desc::{AssemblyDesc, EdgeRule, SeatDesc};
use crate::model::assembly::Assembly;
use crate::model::body::{EjectionConfig, Occupant, Seat};
use crate::model::ground::GroundFrame;
use crate::model::load::{builtin_occupant, builtin_seat, load_occupant, load_positioning, load_seat};
use crate::spec::scenario::{PlaneEdges, ScenarioSpec, DEFAULT_POSTURE};
use crate::units::G;
use crate::Result;
use contacts::{contacts, seat_planes};
use harness::harness;
use motion::seat_motion;
use occupant::{align_pin_axes, bodies, joints, pitched, quat};
use position::{seat_occupant, with_angles, SeatingOverrides};
use windblast::windblast;

/// A built scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The spec it was built from.
    pub spec: ScenarioSpec,
    /// The occupant and seat data.
    pub config: EjectionConfig,
    /// The validated assembly.
    pub assembly: Assembly,
    /// Engine settings.
    pub settings: Settings,
    /// Unit vector of the seat's direction of motion on its rail ("up"), seat frame: the axis of the
    /// CSV contract's `seat_accel` and `cg_disp`.
    pub rail_axis: Vector3<f64>,
    /// Seat mass \[kg\]; its C.G. is the seat-frame origin (ATB segment convention).
    pub seat_mass_kg: f64,
    /// Pulse samples: time \[s\] and seat acceleration along `rail_axis` [m/s^2].
    pub pulse_time_s: Vec<f64>,
    /// See `pulse_time_s`.
    pub pulse_accel_mps2: Vec<f64>,
    /// Indices into the assembly's seat planes of the cushion (seat-pan) planes: those whose role is
    /// `Cushion` (`body::role`); `cushion_scale` acts on their contacts.
    pub cushion_planes: Vec<usize>,
    /// Lock every joint during the 1 g settle (the posture's `hold_during_settle`): the occupant
    /// settles as one rigid body in its positioned posture.
    pub hold_during_settle: bool,
    /// Modelling simplifications that apply to this scenario.
    pub notes: Vec<String>,
}

/// A built-in occupant by name, or an occupant file.
pub(crate) fn load_occ(name: &str) -> Result<Occupant> {
    // a population name (`female-5`, `male:245lb:74in`) builds a GEBOD-method occupant
    if !std::path::Path::new(name).exists() {
        if let Some(subject) = crate::population::parse_name(name) {
            return crate::population::generate::occupant(&subject?);
        }
    }
    match builtin_occupant(name) {
        Ok(o) => Ok(o),
        Err(_) if std::path::Path::new(name).exists() => load_occupant(std::path::Path::new(name)),
        Err(e) => Err(e),
    }
}

/// A built-in seat by name, or a seat file.
pub(crate) fn load_st(name: &str) -> Result<Seat> {
    match builtin_seat(name) {
        Ok(s) => Ok(s),
        Err(_) if std::path::Path::new(name).exists() => load_seat(std::path::Path::new(name)),
        Err(e) => Err(e),
    }
}

/// Build the scenario; `src` names it in errors.
pub fn build(spec: &ScenarioSpec, src: &str) -> Result<Scenario> {
    // the spec's own values first, before its files are read
    spec.validate(src)?;
    build_checked(spec, src, load_occ(&spec.occupant)?, load_st(&spec.seat)?)
}

/// [`build`] with the occupant and the seat already loaded (an ATB import checks its files with it
/// before writing them); errors about the seat name `spec.seat`.
pub fn build_from(spec: &ScenarioSpec, src: &str, occ: Occupant, seat: Seat) -> Result<Scenario> {
    spec.validate(src)?;
    build_checked(spec, src, occ, seat)
}

/// [`build_from`] with `spec` already validated.
fn build_checked(spec: &ScenarioSpec, src: &str, occ: Occupant, mut seat: Seat) -> Result<Scenario> {
    let mut notes = crate::model::seat_params::apply(
        &mut seat,
        spec.back_angle_deg,
        spec.pan_angle_deg,
        spec.anchor_offset_m,
        &spec.seat,
    )?;
    let config = EjectionConfig::new(occ, seat)?;
    let (occ, seat) = (&config.occupant, &config.seat);
    let (positioning, posture_src) = load_positioning(spec.posture.as_deref().unwrap_or(DEFAULT_POSTURE))?;
    let angled = with_angles(occ, &positioning, &posture_src)?;
    let over = SeatingOverrides {
        back_gap_m: spec.posture_back_gap_m,
        torso_lean_deg: spec.posture_torso_lean_deg,
        head_gap_m: spec.posture_head_gap_m,
    };
    let positioned = seat_occupant(
        occ,
        seat,
        pitched(occ, &angled, &spec.pitch_deg, src)?,
        &positioning,
        over,
        &posture_src,
    )?;
    notes.extend(positioned.notes);
    let posture = positioned.posture;
    let (bodies, ell_index) = bodies(occ, seat, &posture);
    let mut joints = joints(spec, occ, positioning.joint_neutral, &mut notes)?;
    if spec.align_pin_axes {
        align_pin_axes(&bodies, &mut joints, &mut notes);
    }
    let (planes, pan) = seat_planes(seat, src)?;
    let (plane_contacts, ellipsoid_contacts) = contacts(spec, seat, &planes, &pan, &ell_index)?;
    let count = |rule: EdgeRule| plane_contacts.iter().filter(|c| c.edges == rule).count();
    notes.push(format!(
        "plane contacts at their edges: {} over the plane's section clipped to its parallelogram, penetration below the clipped section's centroid (ATB's edge test, PLEDG), {} by the point test (force while the point of application projects inside), {} unbounded (plane_edges = {})",
        count(EdgeRule::Section),
        count(EdgeRule::Point),
        count(EdgeRule::Unbounded),
        match spec.plane_edges {
            PlaneEdges::Deck => "deck",
            PlaneEdges::Point => "point",
        }
    ));
    let (anchors, belts) = harness(spec, occ, seat, &posture, src, &mut notes)?;
    let (motion, rail_axis, grid) = seat_motion(spec, seat, &mut notes)?;
    let (wind_pressures, wind) = match (&seat.wind, spec.wind) {
        (Some(w), true) => windblast(seat, w, &planes, &ell_index)?,
        (Some(_), false) => {
            notes.push("windblast switched off (wind = false)".into());
            (Vec::new(), Vec::new())
        }
        (None, _) => (Vec::new(), Vec::new()),
    };
    let pulse_accel = grid.iter().map(|&x| motion.state(x).acceleration_seat().dot(&rail_axis)).collect();
    let r_seat = seat.initial_pose.orientation;
    let desc = AssemblyDesc {
        name: format!("{} in {}", occ.name, seat.name),
        bodies,
        joints,
        seat: SeatDesc { planes, anchors },
        plane_contacts,
        ellipsoid_contacts,
        belts,
        motion,
        gravity: r_seat.inverse() * Vector3::new(0.0, 0.0, G),
        ground: GroundFrame {
            to_ground: quat(&r_seat),
            velocity: r_seat.inverse() * seat.initial_pose.velocity_m_s,
        },
        wind_pressures,
        wind,
        hold_joints: false,
    };
    Ok(Scenario {
        spec: spec.clone(),
        seat_mass_kg: seat.body.mass_kg,
        config: config.clone(),
        assembly: Assembly::new(desc)?,
        settings: settings(spec),
        rail_axis,
        pulse_time_s: grid,
        pulse_accel_mps2: pulse_accel,
        cushion_planes: pan,
        hold_during_settle: positioning.hold_during_settle,
        notes,
    })
}

/// Engine settings from the scenario.
fn settings(spec: &ScenarioSpec) -> Settings {
    Settings {
        dt: spec.dt_s,
        method: spec.method,
        settle_s: spec.settle_s,
        settle_damping: spec.settle_damping_per_s,
        duration_s: spec.duration_s,
        record_every: 1,
        pgs_iterations: 4,
        wind_every: spec.wind_every_steps,
        wind_refresh_m: spec.wind_refresh_m,
        record_bodies: true,
    }
}
