//! Scenario -> multibody assembly: the validated ATB occupant and seat (`body`) converted into the
//! engine's SI description (`multibody::AssemblyDesc`), with the what-if options applied.
//!
//! Frames. The engine's inertial frame is the seat frame at t = 0 (ATB axes: x forward, y right,
//! z down; origin at the seat reference point, which is also the seat segment's C.G. in ATB's
//! convention). The aircraft moves at constant velocity, so aircraft-fixed planes (floor, rudder
//! pedals) are fixed in that inertial frame; their deck coordinates (aircraft frame) are transformed
//! with the seat's initial pose. Gravity is `R_seat^T (0, 0, g)`: the ACES II seat is pitched 13 deg.
//!
//! Modelling notes (also in the run summary): ATB E.7 joint-torque functions (the ACES II shoulders)
//! are ball joints' flexure tables ([`crate::forces::joint_function`]). Belt points stay fixed in their
//! segments (friction and locks at the points are modelled; with `belt_lift_off` points on an
//! ellipsoid lift off and return as in ATB's HBPLAY; ATB's sliding of points over the body
//! surface is not modelled). Plane-contact forces act at ATB's point of application (`contact_point`,
//! default the deck's rho; the settle uses the deepest point) over the plane's section clipped to its
//! parallelogram where the deck's edge test asks for it (`plane_edges`).

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use std::collections::BTreeMap;

use crate::engine::engine::Settings;
use crate::engine::world::JointMethod;
use crate::forces::belt::{Belt, BeltSurface, PointFriction};
use crate::forces::contact::{ForceLaw, Friction};
use crate::forces::ellipsoid::Plane;
use crate::forces::function::ForceFunction;
use crate::forces::joint::{AngularSpring, JointDamping, JointKind, JointResistance};
use crate::io::testdata::read_pulse_from_trigger;
use crate::model::assembly::{
    Assembly, AssemblyDesc, BeltDesc, BeltPointDesc, BodyDesc, ContactEllipsoid, EdgeRule,
    EllipsoidContactDesc, JointDesc, JointType, PlaneContactDesc, SeatAnchor, SeatDesc, SeatPlane,
};
use crate::model::assembly::{WindBlockerDesc, WindDesc, WindMethod, WindPressureDesc};
use crate::model::body::{
    BeltPointFriction, ContactLaw as BodyLaw, Form, Function, JointKind as BodyJointKind, PlaneOwner,
    Spring as BodySpring,
};
use crate::model::body::{EjectionConfig, Occupant, Posture, Seat};
use crate::model::body::{Wind, WindLaw};
use crate::model::ground::{GroundFrame, PlaneFrame};
use crate::model::load::{builtin_occupant, builtin_seat, load_occupant, load_seat};
use crate::model::pulse::Pulse;
use crate::model::role::PlaneRole;
use crate::model::seat_motion::LinearFrame;
use crate::model::seat_motion::SeatMotion;
use crate::spec::pulse::{MotionReferenceSpec, TableInterpolationSpec};
use crate::spec::scenario::{
    CardCReading, ContactPoint, JointNeutral, Method, PlaneEdges, PulseChoice, ScenarioSpec,
};
use crate::units::G;
use crate::{Error, Result};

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

fn force_function(f: &Function, y_scale: f64) -> Result<ForceFunction> {
    let ff = match &f.form {
        Form::Constant(c) => ForceFunction::constant(*c)?,
        Form::Polynomial { coefficients, x_min, x_max } => {
            if coefficients.len() > 6 {
                // the caller names the seat and the function
                return Err(Error::invalid(
                    "force function",
                    "coefficients",
                    format!("degree {} polynomial: degree > 5 is not supported", coefficients.len() - 1),
                ));
            }
            let mut c = [0.0; 6];
            c[..coefficients.len()].copy_from_slice(coefficients);
            ForceFunction::polynomial(c, *x_min, *x_max)?
        }
        Form::Table(points) => ForceFunction::table(points)?,
    };
    if y_scale == 1.0 {
        Ok(ff)
    } else {
        ff.rescaled(1.0, y_scale)
    }
}

/// Function `i` of the seat (`seat_src` its name or file) scaled by `y_scale`; an error names the
/// file and the function.
fn seat_function(seat: &Seat, seat_src: &str, i: usize, y_scale: f64) -> Result<ForceFunction> {
    let f = &seat.functions[i];
    force_function(f, y_scale)
        .map_err(|e| Error::invalid(seat_src, format!("functions: id {} `{}`", f.id, f.name), e.to_string()))
}

fn law(seat: &Seat, seat_src: &str, l: &BodyLaw, scale: f64) -> Result<ForceLaw> {
    let f = |i: usize, s: f64| seat_function(seat, seat_src, i, s);
    match l {
        BodyLaw::Classic { force, spike, r, g } => ForceLaw::hysteretic_fn(
            f(*force, scale)?,
            spike.map(|i| f(i, scale)).transpose()?,
            r.map(|i| f(i, 1.0)).transpose()?.unwrap_or(ForceFunction::constant(1.0)?),
            g.map(|i| f(i, 1.0)).transpose()?.unwrap_or(ForceFunction::constant(0.0)?),
        ),
        BodyLaw::RateDependent { f1, f2, f3, f4 } => ForceLaw::rate_dependent(
            f(*f1, scale)?,
            Some(f(*f2, scale)?),
            Some(f(*f3, 1.0)?),
            f4.map(|i| f(i, scale)).transpose()?,
        ),
    }
}

fn friction(seat: &Seat, fr: Option<usize>) -> Result<Friction> {
    Friction::atb(fr.map_or(0.0, |i| seat.functions[i].form.eval(0.0)))
}

fn spring(s: &BodySpring) -> Result<AngularSpring> {
    AngularSpring::new(
        [s.linear_n_m_per_rad, 0.0, 0.0],
        s.stop_rad,
        [0.0, s.quadratic_n_m_per_rad2, s.cubic_n_m_per_rad3],
        s.energy_dissipation,
    )
}

fn quat(r: &Rotation3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(r)
}

/// Apply the extra pitches to a posture: each named segment and its distal segments turn about the
/// seat's y axis.
fn pitched(
    occ: &Occupant,
    posture: &Posture,
    pitch_deg: &BTreeMap<String, f64>,
    src: &str,
) -> Result<Posture> {
    let mut p = posture.clone();
    for (seg, deg) in pitch_deg {
        let i = occ.segment_index(seg).ok_or_else(|| {
            Error::invalid(src, format!("pitch_deg.{seg}"), format!("no segment `{seg}` in {}", occ.name))
        })?;
        let r = Rotation3::from_axis_angle(&Vector3::y_axis(), deg.to_radians());
        let mut stack = vec![i];
        while let Some(b) = stack.pop() {
            p.orientations[b] = r * p.orientations[b];
            stack.extend(occ.joints.iter().filter(|j| j.parent == b).map(|j| j.child));
        }
        if i == occ.root {
            return Err(Error::invalid(
                src,
                format!("pitch_deg.{seg}"),
                "the root segment cannot be pitched (move the whole posture instead)",
            ));
        }
    }
    Ok(p)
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
    let posture = pitched(occ, &occ.posture, &spec.pitch_deg, src)?;
    let (bodies, ell_index) = bodies(occ, seat, &posture);
    let mut joints = joints(spec, occ, &mut notes)?;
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
        notes,
    })
}

/// Turn each pin joint's child frame by the smallest rotation that lays its pin axis on the
/// parent's in the initial posture (`align_pin_axes`: ATB reads cards G as given and a deck may
/// leave a pin-jointed segment off its parent's pin axis; the rapier pin needs them aligned). The
/// posture is kept; a note names each joint turned and by how much.
fn align_pin_axes(bodies: &[BodyDesc], joints: &mut [JointDesc], notes: &mut Vec<String>) {
    let orientation = |name: &str| bodies.iter().find(|b| b.name == name).map(|b| b.orientation);
    for jd in joints.iter_mut() {
        let (JointType::Pin { axis }, Some(given)) = (jd.kind, jd.frame_in_child) else { continue };
        let (Some(op), Some(oc)) = (orientation(&jd.parent), orientation(&jd.child)) else { continue };
        let ap = op * jd.frame_in_parent * axis.into_inner();
        let ac = oc * given * axis.into_inner();
        let angle = ap.angle(&ac);
        if angle > 1e-12 {
            let turn = UnitQuaternion::rotation_between(&ac, &ap).unwrap_or_else(UnitQuaternion::identity);
            jd.frame_in_child = Some(oc.inverse() * turn * oc * given);
            notes.push(format!("pin joint {}: its axis in the child lay {:.3} deg off the parent's in the initial posture; the child's joint frame is turned onto it (align_pin_axes)", jd.name, angle.to_degrees()));
        }
    }
}

/// Extra ellipsoid index (into the seat's `extra_ellipsoids`) -> (body name, index in its ellipsoids).
type EllipsoidIndex = BTreeMap<usize, (String, usize)>;

/// The occupant's bodies in `posture` (root first), with the seat file's extra ellipsoids attached.
fn bodies(occ: &Occupant, seat: &Seat, posture: &Posture) -> (Vec<BodyDesc>, EllipsoidIndex) {
    let pos = occ.segment_positions_m(posture);
    // root first
    let mut order = vec![occ.root];
    order.extend((0..occ.segments.len()).filter(|&i| i != occ.root));
    let mut ell_index = EllipsoidIndex::new();
    let mut bodies = Vec::new();
    for &i in &order {
        let s = &occ.segments[i];
        let mut ellipsoids = vec![ContactEllipsoid {
            centre: s.ellipsoid.centre_m,
            rotation: quat(&s.ellipsoid.orientation),
            semi_axes: s.ellipsoid.semi_axes_m,
        }];
        for (k, x) in seat.extra_ellipsoids.iter().enumerate().filter(|(_, x)| x.segment == s.name) {
            ell_index.insert(k, (s.name.clone(), ellipsoids.len()));
            ellipsoids.push(ContactEllipsoid {
                centre: x.ellipsoid.centre_m,
                rotation: quat(&x.ellipsoid.orientation),
                semi_axes: x.ellipsoid.semi_axes_m,
            });
        }
        bodies.push(BodyDesc {
            name: s.name.clone(),
            mass: s.mass_kg,
            principal_inertia: s.principal_moments_kg_m2,
            principal_axes: quat(&s.principal_axes),
            position: pos[i],
            orientation: quat(&posture.orientations[i]),
            ellipsoids,
        });
    }
    (bodies, ell_index)
}

/// The occupant's joints with their resistance (spring cards or E.7 tables); a note names the E.7 joints.
fn joints(spec: &ScenarioSpec, occ: &Occupant, notes: &mut Vec<String>) -> Result<Vec<JointDesc>> {
    let neutral = spec.joint_neutral.unwrap_or(match occ.spring_neutral {
        crate::spec::occupant::SpringNeutral::JointFrames => JointNeutral::Deck,
        crate::spec::occupant::SpringNeutral::InitialPosture => JointNeutral::Posture,
    });
    let mut joints = Vec::new();
    let mut e7 = Vec::new();
    for j in &occ.joints {
        let r = &j.resistance;
        let damping = JointDamping::new(
            r.viscous_n_m_s_per_rad,
            r.coulomb_n_m,
            if r.coulomb_full_speed_rad_s > 0.0 { r.coulomb_full_speed_rad_s } else { 1.0 },
        )?;
        let refused = |what: &str| {
            Error::invalid(
                &occ.name,
                format!("joint {}", j.name),
                format!("joint-torque functions on {what} are not supported"),
            )
        };
        if r.torsion.as_ref().is_some_and(|t| t.torque_function.is_some()) {
            return Err(refused("torsion"));
        }
        let (kind, res_kind) = match &j.kind {
            BodyJointKind::Ball => {
                let torsion = match &r.torsion {
                    Some(t) => spring(t)?,
                    None => AngularSpring::new([0.0; 3], f64::MAX, [0.0; 3], 0.0)?,
                };
                let kind = match r.flexure.torque_function {
                    Some(k) => {
                        e7.push(format!("{} (function {})", j.name, occ.torque_functions[k].id));
                        JointKind::BallTable { flexure: occ.torque_functions[k].table.clone(), torsion }
                    }
                    None => JointKind::Ball { flexure: spring(&r.flexure)?, torsion },
                };
                (JointType::Ball, kind)
            }
            BodyJointKind::Pin { .. } => {
                let kind = match r.flexure.torque_function {
                    Some(k) => {
                        e7.push(format!("{} (function {}, pin)", j.name, occ.torque_functions[k].id));
                        JointKind::PinTable {
                            axis: Vector3::y_axis(),
                            flexure: occ.torque_functions[k].table.clone(),
                        }
                    }
                    None => JointKind::Pin { axis: Vector3::y_axis(), spring: spring(&r.flexure)? },
                };
                (JointType::Pin { axis: Vector3::y_axis() }, kind)
            }
        };
        joints.push(JointDesc {
            name: j.name.clone(),
            parent: occ.segments[j.parent].name.clone(),
            child: occ.segments[j.child].name.clone(),
            point_in_parent: j.location_in_parent_m,
            point_in_child: j.location_in_child_m,
            frame_in_parent: quat(&j.frame_in_parent),
            frame_in_child: match neutral {
                JointNeutral::Deck => Some(quat(&j.frame_in_child)),
                JointNeutral::Posture => None,
            },
            kind,
            resistance: Some(JointResistance { kind: res_kind, damping }),
        });
    }
    if !e7.is_empty() {
        notes.push(format!(
            "flexure of joints {} from ATB E.7 joint-torque functions (tables of flexure angle and azimuth): not conservative, so the energy record stores no elastic energy for them",
            e7.join(", ")
        ));
    }

    Ok(joints)
}

/// The seat file's planes in their frames (seat planes in the seat frame; aircraft and ground planes,
/// given in the aircraft frame, turned into the engine frame at t = 0) and the indices of the seat pans
/// (the planes whose role is `Cushion`, see `body::role`).
fn seat_planes(seat: &Seat, src: &str) -> Result<(Vec<SeatPlane>, Vec<usize>)> {
    let r_seat = seat.initial_pose.orientation;
    let p_seat = seat.initial_pose.position_m;
    let to_seat = |x: &Vector3<f64>| r_seat.inverse() * (x - p_seat);
    let mut planes = Vec::new();
    let roles = crate::model::role::plane_roles(seat);
    let mut pan = Vec::new();
    for (k, p) in seat.planes.iter().enumerate() {
        let frame = match p.owner {
            PlaneOwner::Seat => PlaneFrame::Seat,
            PlaneOwner::Aircraft => PlaneFrame::Aircraft,
            PlaneOwner::Ground => PlaneFrame::Ground,
        };
        // aircraft and ground planes are given in the aircraft frame, which is the ground frame at t = 0
        let (p1, p2, p3) = if frame == PlaneFrame::Seat {
            (p.origin_m, p.origin_m + p.edge_a_m, p.origin_m + p.edge_b_m)
        } else {
            (to_seat(&p.origin_m), to_seat(&(p.origin_m + p.edge_a_m)), to_seat(&(p.origin_m + p.edge_b_m)))
        };
        let plane = Plane::parallelogram(p1, p2, p3)
            .map_err(|e| Error::invalid(src, format!("seat plane {}", p.id), e.to_string()))?;
        let sp = SeatPlane { name: format!("{} {}", p.id, p.name.trim()), plane, frame };
        if roles[k].role == PlaneRole::Cushion {
            pan.push(k);
        }
        planes.push(sp);
    }
    Ok((planes, pan))
}

/// Plane-segment and segment-segment contact allocations (the cushion scale on the pans).
fn contacts(
    spec: &ScenarioSpec,
    seat: &Seat,
    planes: &[SeatPlane],
    pan: &[usize],
    ell_index: &EllipsoidIndex,
) -> Result<(Vec<PlaneContactDesc>, Vec<EllipsoidContactDesc>)> {
    // errors name the seat file and the contact (the contacts are the seat's)
    let seat_src = spec.seat.as_str();
    let own = |seg: &str, extra: Option<usize>| -> Result<usize> {
        match extra {
            None => Ok(0),
            Some(k) => ell_index.get(&k).filter(|(b, _)| b == seg).map(|(_, i)| *i).ok_or_else(|| {
                Error::invalid(seat_src, "contacts", format!("extra ellipsoid {k} does not belong to {seg}"))
            }),
        }
    };
    let in_contact = |e: Error, list: &str, a: &str, b: &str| match e {
        Error::Invalid { source_name, field, msg } if source_name == seat_src => {
            Error::invalid(seat_src, format!("{list} {a} / {b}, {field}"), msg)
        }
        e => Error::invalid(seat_src, format!("{list} {a} / {b}"), e.to_string()),
    };
    let mut plane_contacts = Vec::new();
    for c in &seat.plane_contacts {
        let scale = if pan.contains(&c.plane) { spec.cushion_scale } else { 1.0 };
        plane_contacts.push(PlaneContactDesc {
            plane: planes[c.plane].name.clone(),
            body: c.segment.clone(),
            ellipsoid: own(&c.segment, c.ellipsoid)?,
            law: law(seat, seat_src, &c.law, scale)
                .map_err(|e| in_contact(e, "plane_contacts", &c.segment, &planes[c.plane].name))?,
            friction: friction(seat, c.friction)
                .map_err(|e| in_contact(e, "plane_contacts", &c.segment, &planes[c.plane].name))?,
            rho: match spec.contact_point {
                // ATB's PLELP: the point of application from the friction function's fifth value (E.2 D4)
                ContactPoint::Deck => c.friction.map_or(0.0, |i| seat.functions[i].d4.clamp(0.0, 1.0)),
                ContactPoint::Deepest => 0.0,
            },
            edges: match spec.plane_edges {
                // ATB's PLELP: a positive edge-test field (card F.1) calls PLEDG, 0 tests the point
                // of application against the edges, -1 and -2 skip the edge test (the ACES II feet
                // on the floor)
                PlaneEdges::Deck if c.edge_test > 0 => EdgeRule::Section,
                PlaneEdges::Deck if c.edge_test < 0 => EdgeRule::Unbounded,
                _ => EdgeRule::Point,
            },
        });
    }
    let mut ellipsoid_contacts = Vec::new();
    if spec.segment_contacts {
        for c in &seat.segment_contacts {
            ellipsoid_contacts.push(EllipsoidContactDesc {
                body_a: c.segment_a.clone(),
                ellipsoid_a: own(&c.segment_a, c.ellipsoid_a)?,
                body_b: c.segment_b.clone(),
                ellipsoid_b: own(&c.segment_b, c.ellipsoid_b)?,
                law: law(seat, seat_src, &c.law, 1.0)
                    .map_err(|e| in_contact(e, "segment_contacts", &c.segment_a, &c.segment_b))?,
                friction: friction(seat, c.friction)
                    .map_err(|e| in_contact(e, "segment_contacts", &c.segment_a, &c.segment_b))?,
            });
        }
    }
    Ok((plane_contacts, ellipsoid_contacts))
}

/// The harness: seat anchors and belts (reference lengths from the posture).
fn harness(
    spec: &ScenarioSpec,
    occ: &Occupant,
    seat: &Seat,
    posture: &Posture,
    src: &str,
    notes: &mut Vec<String>,
) -> Result<(Vec<SeatAnchor>, Vec<BeltDesc>)> {
    let pos = occ.segment_positions_m(posture);
    let mut anchors = Vec::new();
    let mut belts = Vec::new();
    if let Some(h) = &seat.harness {
        for b in &h.belts {
            let mut pts = Vec::new();
            let mut xs = Vec::new();
            let mut surfaces = Vec::new();
            for (i, p) in b.points.iter().enumerate() {
                if p.segment == seat.body.name {
                    let name = format!("{}#{i}", b.name);
                    anchors.push(SeatAnchor { name: name.clone(), point: p.location_m });
                    pts.push(BeltPointDesc::Seat(name));
                    xs.push(p.location_m);
                    surfaces.push(None);
                } else {
                    let si = occ.segment_index(&p.segment).ok_or_else(|| {
                        Error::invalid(
                            &spec.seat,
                            format!("belt {}", b.name),
                            format!("no segment `{}`", p.segment),
                        )
                    })?;
                    let x = p.in_segment_m(&occ.segments[si].ellipsoid).ok_or_else(|| {
                        Error::invalid(&spec.seat, format!("belt {} point {i}", b.name), format!("location at the centre of {}'s ellipsoid: no radial projection onto its surface", p.segment))
                    })?;
                    let e = &occ.segments[si].ellipsoid;
                    surfaces.push(p.on_ellipsoid.then(|| {
                        let o = e.orientation.matrix();
                        BeltSurface {
                            centre_m: e.centre_m,
                            form: o
                                * Matrix3::from_diagonal(&e.semi_axes_m.map(|a| 1.0 / (a * a)))
                                * o.transpose(),
                        }
                    }));
                    pts.push(BeltPointDesc::Body(p.segment.clone(), x));
                    xs.push(pos[si] + posture.orientations[si] * x);
                }
            }
            let friction = b
                .points
                .iter()
                .map(|p| match p.friction {
                    BeltPointFriction::Locked => PointFriction::Locked,
                    BeltPointFriction::Coulomb { mu_along, .. } => PointFriction::Coulomb { mu: mu_along },
                })
                .collect();
            let f = |i: usize| seat_function(seat, &spec.seat, i, 1.0);
            let stretch = seat_function(seat, &spec.seat, b.force_strain, spec.belt_stiffness_scale)?;
            let spans = Belt::span_lengths(&xs);
            let slack = match spec.belt_pretension_n {
                Some(t) => pretension_slack(&stretch, t, spans.iter().sum())
                    .map_err(|e| Error::invalid(src, format!("belt {}", b.name), e))?,
                None => spec.belt_slack_m.unwrap_or(b.initial_slack_m),
            };
            let bl = ForceLaw::hysteretic_fn(
                stretch,
                None,
                b.r.map(f).transpose()?.unwrap_or(ForceFunction::constant(1.0)?),
                b.g.map(f).transpose()?.unwrap_or(ForceFunction::constant(0.0)?),
            )
            .map_err(|e| Error::invalid(&spec.seat, format!("belt {} law", b.name), e.to_string()))?;
            let length: f64 = spans.iter().sum();
            if !(slack.is_finite() && slack > -length) {
                let (from, field) = match (spec.belt_pretension_n, spec.belt_slack_m) {
                    (Some(_), _) => {
                        (src.to_string(), "belt_pretension_n (--set belt_pretension_n)".to_string())
                    }
                    (None, Some(_)) => {
                        (src.to_string(), "belt_slack_m (--set belt_slack_m / belt_slack_in)".to_string())
                    }
                    (None, None) => (spec.seat.clone(), format!("harness belt `{}` initial_slack_m", b.name)),
                };
                return Err(Error::invalid(
                    from,
                    field,
                    format!(
                        "slack {slack} m must be finite and > -{length:.4} m (minus the length of belt `{}` in the initial posture)",
                        b.name
                    ),
                ));
            }
            let belt = Belt::new(bl, spans, slack, friction)
                .and_then(|belt| if spec.belt_lift_off { belt.with_surfaces(surfaces) } else { Ok(belt) })
                .map_err(|e| Error::invalid(&spec.seat, format!("belt {}", b.name), e.to_string()))?;
            belts.push(BeltDesc { name: b.name.clone(), points: pts, belt });
        }
        notes.push(if spec.belt_lift_off {
            "harness belts: per-span strain and tension, Coulomb stick/slip of belt material at the routing points (locked where the deck's friction function is 0); interior points with friction on an ellipsoid lift off where the belt stops bending into the surface and return when it bends into it again (ATB HBPLAY; the returning point is not relocated); the points stay fixed in their segments (ATB's across-belt sliding over the ellipsoid surface is not modelled)"
                .into()
        } else {
            "harness belts: per-span strain and tension, Coulomb stick/slip of belt material at the routing points (locked where the deck's friction function is 0); the points stay fixed in their segments and in play (ATB's lift-off, HBPLAY, is off: belt_lift_off = false; across-belt sliding over the surface is not modelled)"
                .into()
        }
        );
    }

    Ok((anchors, belts))
}

/// The slack \[m\] (negative: a pretension) that gives a belt of t = 0 length `length_m` and
/// force-strain function `law` the tension `tension_n` \[N\] at t = 0: the strain `e` with
/// `law(e) = T` (bisection; the law rises with strain), then `slack = -e L / (1 + e)` (the belt's
/// initial strain is `-slack / (L + slack)`, `forces::belt`).
fn pretension_slack(law: &ForceFunction, tension_n: f64, length_m: f64) -> std::result::Result<f64, String> {
    if tension_n <= 0.0 {
        return Ok(0.0);
    }
    let hi_end = if law.x_end().is_finite() { law.x_end() } else { 1.0 };
    if law.of_deflection(hi_end) < tension_n {
        return Err(format!(
            "pretension {tension_n:.0} N exceeds the belt law's {:.0} N at strain {hi_end}",
            law.of_deflection(hi_end)
        ));
    }
    let (mut lo, mut hi) = (0.0, hi_end);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if law.of_deflection(mid) < tension_n {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let e = 0.5 * (lo + hi);
    Ok(-e * length_m / (1.0 + e))
}

/// Engine settings from the scenario.
fn settings(spec: &ScenarioSpec) -> Settings {
    Settings {
        dt: spec.dt_s,
        method: match spec.method {
            Method::Impulse => JointMethod::Impulse,
            Method::Multibody => JointMethod::Multibody,
        },
        settle_s: spec.settle_s,
        settle_damping: spec.settle_damping_per_s,
        duration_s: spec.duration_s,
        record_every: 1,
        pgs_iterations: 4,
        wind_every: spec.wind_every_steps,
        record_bodies: true,
    }
}

/// The seat's prescribed motion in the engine-inertial frame (the seat frame at t = 0, moving at the
/// seat's initial ground velocity), the rail axis (seat frame) and the 1e-4 s grid the pulse is
/// reported on. A card C table is read as the scenario's `card_c` says: ATB's motion-reference flag
/// (the ACES II deck: 0, inertial ground axes, turned into the engine frame by the seat's initial
/// attitude) or the seat's own axes.
fn seat_motion(
    spec: &ScenarioSpec,
    seat: &Seat,
    notes: &mut Vec<String>,
) -> Result<(SeatMotion, Vector3<f64>, Vec<f64>)> {
    let r_seat = seat.initial_pose.orientation;
    let up_inertial = r_seat.inverse() * Vector3::new(0.0, 0.0, -1.0);
    let rail_axis = match &seat.pulse {
        Pulse::Parametric(_) => up_inertial,
        Pulse::Table(_) => Vector3::new(0.0, 0.0, -1.0),
    };
    let dt_p = 1e-4;
    // pulse_scale: the linear accelerations only (the seat's angular accelerations are kept)
    let k = spec.pulse_scale;
    if k != 1.0 {
        notes.push(format!(
            "pulse_scale {k}: the pulse's linear accelerations x {k} (angular accelerations kept)"
        ));
    }
    let n = (spec.duration_s / dt_p).round() as usize;
    let grid: Vec<f64> = (0..=n).map(|i| i as f64 * dt_p).collect();
    let along = |t: Vec<f64>, a: Vec<Vector3<f64>>| {
        let n = t.len();
        SeatMotion::new(t, a, vec![Vector3::zeros(); n])
    };
    let motion = match &spec.pulse {
        PulseChoice::Seat => match &seat.pulse {
            Pulse::Table(tp) => {
                let (frame, lin) = match (spec.card_c, tp.motion_reference) {
                    (CardCReading::Deck, MotionReferenceSpec::Inertial) => (
                        LinearFrame::Inertial,
                        tp.accel_mps2.iter().map(|a| r_seat.inverse() * a * k).collect(),
                    ),
                    (CardCReading::Deck, MotionReferenceSpec::Vehicle) | (CardCReading::SeatAxes, _) => {
                        (LinearFrame::Seat, tp.accel_mps2.iter().map(|a| a * k).collect())
                    }
                };
                let angular = if spec.seat_rotation {
                    tp.angular_accel_rad_s2.clone()
                } else {
                    if tp.angular_accel_rad_s2.iter().any(|w| w.norm() > 0.0) {
                        notes.push("seat rotation switched off (seat_rotation = false): the table's angular accelerations are not applied".into());
                    }
                    vec![Vector3::zeros(); tp.t_s.len()]
                };
                let m = SeatMotion::in_frame(tp.t_s.clone(), lin, angular, frame)?;
                match tp.interpolation {
                    TableInterpolationSpec::Linear => m,
                    TableInterpolationSpec::QuadraticPairs => m.with_quadratic_pairs()?,
                }
            }
            Pulse::Parametric(pp) => {
                along(grid.clone(), grid.iter().map(|&x| up_inertial * pp.accel_mps2(x) * k).collect())?
            }
        },
        PulseChoice::Csv(path) => {
            let r = read_pulse_from_trigger(std::path::Path::new(path))?;
            if r.time_s[0] >= spec.duration_s {
                return Err(Error::input(
                    path.clone(),
                    format!(
                        "the pulse's first sample at or after the trigger is at {} s, after the run ends (duration_s = {} s)",
                        r.time_s[0], spec.duration_s
                    ),
                ));
            }
            along(r.time_s.clone(), r.seat_accel_mps2.iter().map(|a| rail_axis * *a * k).collect())
                .map_err(|e| Error::input(path.clone(), e.to_string()))?
        }
        PulseChoice::Stationary => along(vec![0.0, spec.duration_s], vec![Vector3::zeros(); 2])?,
        PulseChoice::Tower(st) => {
            let p = st.pulse("pulse.Tower")?;
            let (t, a) = p.sample(dt_p, spec.duration_s);
            along(t, a.iter().map(|a| rail_axis * *a * k).collect())?
        }
    };
    Ok((motion, rail_axis, grid))
}

/// The seat file's windblast (ATB cards E.6, F.7) as engine wind laws and allocations. `planes` are
/// the seat planes as built; `ell_index` maps an extra ellipsoid to its body and index.
fn windblast(
    seat: &Seat,
    w: &Wind,
    planes: &[SeatPlane],
    ell_index: &BTreeMap<usize, (String, usize)>,
) -> Result<(Vec<WindPressureDesc>, Vec<WindDesc>)> {
    let pressures = w
        .pressures
        .iter()
        .map(|p| match &p.law {
            WindLaw::Velocity { density_kg_m3, velocity_segment } => WindPressureDesc::Velocity {
                density_kg_m3: *density_kg_m3,
                source: (velocity_segment != &seat.body.name).then(|| velocity_segment.clone()),
            },
            WindLaw::Table { time_s, pressure_pa } => {
                WindPressureDesc::Table { time_s: time_s.clone(), pressure_ground_pa: pressure_pa.clone() }
            }
        })
        .collect();
    let own = |extra: Option<usize>| extra.and_then(|k| ell_index.get(&k)).map_or(0, |(_, i)| *i);
    let seat_ellipsoid = |extra: Option<usize>| {
        let e = extra.map_or(&seat.body.ellipsoid, |k| &seat.extra_ellipsoids[k].ellipsoid);
        ContactEllipsoid { centre: e.centre_m, rotation: quat(&e.orientation), semi_axes: e.semi_axes_m }
    };
    let allocations = w
        .allocations
        .iter()
        .map(|a| WindDesc {
            body: a.segment.clone(),
            ellipsoid: own(a.ellipsoid),
            method: if a.grid { WindMethod::Grid } else { WindMethod::EntireArea },
            plane: planes[a.plane].plane,
            plane_frame: planes[a.plane].frame,
            pressure: a.pressure,
            drag: a.drag.clone(),
            blockers: a
                .blockers
                .iter()
                .map(|(s, e)| {
                    if s == &seat.body.name {
                        WindBlockerDesc::Seat(seat_ellipsoid(*e))
                    } else {
                        WindBlockerDesc::Body(s.clone(), own(*e))
                    }
                })
                .collect(),
        })
        .collect();
    Ok((pressures, allocations))
}
