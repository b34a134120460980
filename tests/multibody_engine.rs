//! The multibody engine against independent oracles: the exact lumped solver (one body on a linear
//! cushion), energy conservation (elastic chain), bitwise determinism (serial and rayon), divergence
//! reporting, and the two joint methods against each other.
//!
//! Run the timing measurement with
//! `cargo test --release --test multibody_engine -- --ignored --nocapture per_step`.

use egress::engine::record::Record;
use egress::engine::run::{run, Settings};
use egress::forces::belt::BeltLaw;
use egress::forces::contact::{ForceLaw, Friction};
use egress::forces::ellipsoid::ContactPlane;
use egress::forces::joint::{AngularSpring, ElasticLaw, JointDamping, ResistanceLaw};
use egress::lumped::model::{DampingMode, LumpedModel, Spring};
use egress::lumped::solver::simulate;
use egress::model::assembly::desc::{
    AssemblyDesc, BeltDesc, BeltPointDesc, BodyDesc, ContactEllipsoid, EdgeRule, EllipsoidContactDesc,
    JointDesc, PlaneContactDesc, SeatAnchor, SeatDesc, SeatPlane,
};
use egress::model::assembly::Assembly;
use egress::model::ground::GroundFrame;
use egress::model::seat_motion::{LinearFrame, SeatMotion};
use egress::spec::choice::JointMethod;
use egress::spec::choice::PlaneOwner;
use egress::Error;
use nalgebra::{Unit, UnitQuaternion, Vector3};
use rayon::prelude::*;

const G: f64 = 9.80665;
const UP: Vector3<f64> = Vector3::new(0.0, 0.0, -1.0);

// ---------------------------------------------------------------- builders

/// A body with one solid-ellipsoid contact shape at its C.G. (inertia of that solid ellipsoid),
/// body axes parallel to the seat's.
fn body(name: &str, mass: f64, position: Vector3<f64>, semi: Vector3<f64>) -> BodyDesc {
    let s2 = semi.component_mul(&semi);
    BodyDesc {
        name: name.into(),
        mass,
        principal_inertia: Vector3::new(s2.y + s2.z, s2.x + s2.z, s2.x + s2.y) * (mass / 5.0),
        principal_axes: UnitQuaternion::identity(),
        position,
        orientation: UnitQuaternion::identity(),
        ellipsoids: vec![ContactEllipsoid {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            semi_axes: semi,
        }],
    }
}

/// A joint at seat-frame point `at` between bodies placed as in `bodies` (identity orientations).
fn joint(
    bodies: &[BodyDesc],
    name: &str,
    parent: &str,
    child: &str,
    at: Vector3<f64>,
    pin_axis: Option<Unit<Vector3<f64>>>,
    r: Option<ResistanceLaw>,
) -> JointDesc {
    let pos = |n: &str| bodies.iter().find(|b| b.name == n).unwrap().position;
    JointDesc {
        name: name.into(),
        parent: parent.into(),
        child: child.into(),
        point_in_parent: at - pos(parent),
        point_in_child: at - pos(child),
        frame_in_parent: UnitQuaternion::identity(),
        frame_in_child: None,
        pin_axis,
        resistance: r,
    }
}

fn ball(k: f64, c: f64) -> ResistanceLaw {
    let s = AngularSpring::linear(k).unwrap();
    ResistanceLaw {
        kind: ElasticLaw::Ball { flexure: s, torsion: s },
        damping: JointDamping::new(c, 0.0, 1.0).unwrap(),
    }
}

fn pin_y(k: f64, c: f64) -> (Option<Unit<Vector3<f64>>>, Option<ResistanceLaw>) {
    let axis = Vector3::y_axis();
    let r = ResistanceLaw {
        kind: ElasticLaw::Pin { axis, spring: AngularSpring::linear(k).unwrap() },
        damping: JointDamping::new(c, 0.0, 1.0).unwrap(),
    };
    (Some(axis), Some(r))
}

fn plane(name: &str, point: Vector3<f64>, normal: Vector3<f64>) -> SeatPlane {
    SeatPlane {
        name: name.into(),
        plane: ContactPlane::infinite(point, normal).unwrap(),
        frame: PlaneOwner::Seat,
    }
}

/// Seat pan: the plane z = 0, occupant above it (normal -z, ATB z down).
fn pan() -> SeatPlane {
    plane("pan", Vector3::zeros(), UP)
}

fn contact(plane: &str, body: &str, law: ForceLaw, mu: f64) -> PlaneContactDesc {
    PlaneContactDesc {
        plane: plane.into(),
        body: body.into(),
        ellipsoid: 0,
        law,
        friction: Friction::atb(mu).unwrap(),
        rho: 0.0,
        edges: EdgeRule::Point,
    }
}

fn desc(
    name: &str,
    bodies: Vec<BodyDesc>,
    joints: Vec<JointDesc>,
    planes: Vec<SeatPlane>,
    contacts: Vec<PlaneContactDesc>,
    motion: SeatMotion,
) -> AssemblyDesc {
    AssemblyDesc {
        name: name.into(),
        bodies,
        joints,
        seat: SeatDesc { planes, anchors: vec![] },
        plane_contacts: contacts,
        ellipsoid_contacts: vec![],
        belts: vec![],
        motion,
        gravity: Vector3::new(0.0, 0.0, G),
        ground: GroundFrame::default(),
        wind_pressures: vec![],
        wind: vec![],
        hold_joints: false,
    }
}

/// Seat acceleration samples every `h` from 0 to `t_end` (upward = -z in the seat frame).
fn samples(h: f64, t_end: f64, a: impl Fn(f64) -> f64) -> (Vec<f64>, Vec<f64>) {
    let n = (t_end / h).round() as usize;
    let t: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
    let acc = t.iter().map(|&t| a(t)).collect();
    (t, acc)
}

fn half_sine(peak_g: f64, width: f64) -> impl Fn(f64) -> f64 {
    move |t| if t < width { peak_g * G * (std::f64::consts::PI * t / width).sin() } else { 0.0 }
}

fn settings(method: JointMethod, dt: f64, settle_s: f64, duration_s: f64) -> Settings {
    Settings { dt, method, settle_s, duration_s, ..Settings::default() }
}

// ---------------------------------------------------------------- acceptance A

const M: f64 = 80.0;
/// Van Toen et al. 2012 buttocks stiffness [N/m] (NOTES §2).
const K: f64 = 180.5e3;
const ZETA: f64 = 0.5;
const R: f64 = 0.15;

/// 15 g trapezoid: up in 50 ms, held to 150 ms, down to 0 at 650 ms. The slow ramp-down keeps the
/// cushion loaded (no lift-off, which the linear lumped oracle cannot represent): the test checks
/// that the oracle's cushion force stays positive.
fn trapezoid(t: f64) -> f64 {
    let g15 = 15.0 * G;
    if t < 0.05 {
        g15 * t / 0.05
    } else if t < 0.15 {
        g15
    } else if t < 0.65 {
        g15 * (0.65 - t) / 0.5
    } else {
        0.0
    }
}

fn one_body(k: f64, dt_pulse: f64, t_end: f64) -> (Assembly, Vec<f64>, Vec<f64>) {
    let c = 2.0 * ZETA * (k * M).sqrt();
    let (t, a) = samples(dt_pulse, t_end, trapezoid);
    let motion = SeatMotion::along(UP, t.clone(), &a).unwrap();
    // Start at the static deflection m g / k, so the settle only removes round-off.
    let d_static = M * G / k;
    let b = body("occupant", M, Vector3::new(0.0, 0.0, -(R - d_static)), Vector3::repeat(R));
    let d = desc(
        "one body",
        vec![b],
        vec![],
        vec![pan()],
        vec![contact("pan", "occupant", ForceLaw::linear(k, c).unwrap(), 0.0)],
        motion,
    );
    (Assembly::new(d).unwrap(), t, a)
}

#[test]
fn acceptance_a_one_body_matches_lumped_linear_model() {
    let t_end = 0.8;
    let (asm, t, a) = one_body(K, 1e-4, t_end);
    let lumped = simulate(
        "A",
        &LumpedModel::new("A", M, Spring::linear(K), ZETA, DampingMode::RatioEachPhase).unwrap(),
        &t,
        &a,
    )
    .unwrap();
    // The linear oracle holds only while the cushion pushes: check F = k (d_s + x) + c x' > 0.
    let c = 2.0 * ZETA * (K * M).sqrt();
    let f_min = lumped
        .cg_disp_m
        .iter()
        .zip(&lumped.cg_vel_m_per_s)
        .map(|(x, v)| K * (M * G / K - x) - c * v)
        .fold(f64::INFINITY, f64::min);
    assert!(f_min > 0.0, "oracle invalid: the lumped cushion force goes negative ({f_min} N)");
    let peak = lumped.cg_disp_m.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    // dt 5e-5, recorded every 2 steps, shows the first-order convergence of the integrator.
    for (method, dt, every) in
        [(JointMethod::Impulse, 1e-4, 1), (JointMethod::Multibody, 1e-4, 1), (JointMethod::Impulse, 5e-5, 2)]
    {
        let rec = run(&asm, &Settings { record_every: every, ..settings(method, dt, 0.2, t_end) }).unwrap();
        assert_eq!(rec.len(), t.len());
        let z0 = rec.cg_m[0].z;
        let err = rec
            .cg_m
            .iter()
            .zip(&lumped.cg_disp_m)
            .zip(rec.time_s.iter().zip(&t))
            .map(|((x, l), (tr, tl))| {
                assert!((tr - tl).abs() < 1e-12);
                ((x.z - z0) - (-l)).abs()
            })
            .fold(0.0, f64::max);
        println!(
            "acceptance A ({method:?}, dt {dt:e}): peak {:.4} mm, max |diff| {:.4} mm = {:.4} % of peak",
            peak * 1e3,
            err * 1e3,
            100.0 * err / peak
        );
        assert!(err / peak < 0.005, "{method:?}: {:.3} % of peak", 100.0 * err / peak);
    }
}

// ---------------------------------------------------------------- chains

/// A chain standing on the pan: an ellipsoidal "pelvis" root plus `links` rods leaning forward by
/// `lean` rad, ball joints (the second one a pin about y) with springs `k` [N m/rad] and viscous
/// damping `c`; cushion law `law`, friction `mu`; the root starts `drop` [m] above the pan.
#[allow(clippy::too_many_arguments)]
fn chain(
    links: usize,
    lean: f64,
    k: f64,
    c: f64,
    law: ForceLaw,
    mu: f64,
    motion: SeatMotion,
    drop: f64,
) -> Assembly {
    let (semi0, m0) = (Vector3::new(0.15, 0.15, 0.08), 20.0);
    let mut bodies = vec![body("b0", m0, Vector3::new(0.0, 0.0, -semi0.z - drop), semi0)];
    let dir = Vector3::new(lean.sin(), 0.0, -lean.cos());
    let len = 0.2;
    let mut top = bodies[0].position + Vector3::new(0.0, 0.0, -semi0.z);
    let mut tops = vec![];
    for i in 1..=links {
        let centre = top + dir * (len / 2.0);
        let mass = 10.0 / i as f64;
        // A rod-like ellipsoid along `dir` would need rotated axes; use a round-section one along z
        // with the body rotated so that its z axis lies along `dir`.
        let mut b = body(&format!("b{i}"), mass, centre, Vector3::new(0.04, 0.04, len / 2.0));
        b.orientation = UnitQuaternion::rotation_between(&Vector3::new(0.0, 0.0, -1.0), &dir).unwrap();
        bodies.push(b);
        tops.push(top);
        top += dir * len;
    }
    let mut joints = vec![];
    for i in 1..=links {
        let (pin_axis, r) = if i == 2 { pin_y(k, c) } else { (None, Some(ball(k, c))) };
        let at = tops[i - 1];
        let (p, ch) = (&bodies[i - 1], &bodies[i]);
        joints.push(JointDesc {
            name: format!("j{i}"),
            parent: p.name.clone(),
            child: ch.name.clone(),
            point_in_parent: p.orientation.inverse() * (at - p.position),
            point_in_child: ch.orientation.inverse() * (at - ch.position),
            frame_in_parent: UnitQuaternion::identity(),
            frame_in_child: None,
            pin_axis,
            resistance: r,
        });
    }
    Assembly::new(desc("chain", bodies, joints, vec![pan()], vec![contact("pan", "b0", law, mu)], motion))
        .unwrap()
}

/// Largest `|E(t) - E(0)|` [J], relative to `|E(0)|` (which depends on the potential's zero, here
/// the inertial origin) and to the largest kinetic energy of the run (reference-free).
fn energy_drift(rec: &Record) -> (f64, f64, f64) {
    let e0 = rec.energy_j[0];
    let dev = rec.energy_j.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
    let ke_max = rec.kinetic_energy_j.iter().cloned().fold(0.0, f64::max);
    (dev, dev / e0.abs(), dev / ke_max)
}

#[test]
fn energy_is_conserved_without_dissipation() {
    // Elastic cushion (no damping, no friction), undamped joint springs, no pulse, no settle; the
    // 5-body chain starts 5 mm above the pan, leaning 15 deg, so it drops, bounces and sways.
    let law = ForceLaw::linear(1e5, 0.0).unwrap();
    let asm = chain(4, 15f64.to_radians(), 200.0, 0.0, law, 0.0, SeatMotion::stationary(), 0.005);
    for (method, dt) in [(JointMethod::Impulse, 1e-4), (JointMethod::Multibody, 1e-4)] {
        let rec = run(&asm, &Settings { settle_damping: 0.0, ..settings(method, dt, 0.0, 0.5) }).unwrap();
        let (dev, rel_e0, rel_ke) = energy_drift(&rec);
        let ke_max = rec.kinetic_energy_j.iter().cloned().fold(0.0, f64::max);
        let t_max = rec.joint_torque_nm.iter().flatten().map(|t| t.norm()).fold(0.0, f64::max);
        println!(
            "energy ({method:?}, dt {dt:e}, 0.5 s): E0 {:.3} J, max |E - E0| {:.3e} J = {:.4} % of E0 = {:.4} % of max KE ({:.3} J); max joint torque {:.1} N m",
            rec.energy_j[0],
            dev,
            100.0 * rel_e0,
            100.0 * rel_ke,
            ke_max,
            t_max
        );
        assert!(ke_max > 1.0 && t_max > 1.0, "the chain must actually move and bend");
        assert!(
            rel_e0 < 0.005 && rel_ke < 0.005,
            "{method:?}: drift {:.3} % of E0, {:.3} % of max KE",
            100.0 * rel_e0,
            100.0 * rel_ke
        );
    }
}

#[test]
fn joint_methods_agree_on_a_five_link_chain() {
    let (t, a) = samples(1e-4, 0.3, half_sine(10.0, 0.1));
    let motion = SeatMotion::along(UP, t, &a).unwrap();
    let law = ForceLaw::linear(1e5, 2000.0).unwrap();
    let asm = chain(4, 10f64.to_radians(), 300.0, 2.0, law, 0.5, motion, 0.0);
    assert_eq!(asm.desc().bodies.len(), 5);
    let imp = run(&asm, &settings(JointMethod::Impulse, 1e-4, 0.2, 0.3)).unwrap();
    let mb = run(&asm, &Settings { record_every: 4, ..settings(JointMethod::Multibody, 2.5e-5, 0.2, 0.3) })
        .unwrap();
    assert_eq!(imp.len(), mb.len());
    let (mut sq, mut peak) = (0.0, 0.0f64);
    for i in 0..imp.len() {
        assert!((imp.time_s[i] - mb.time_s[i]).abs() < 1e-12);
        sq += (imp.cg_m[i] - mb.cg_m[i]).norm_squared();
        peak = peak.max((mb.cg_m[i] - mb.cg_m[0]).norm());
    }
    let rms = (sq / imp.len() as f64).sqrt();
    let gap = |r: &Record| r.max_joint_gap_m.iter().cloned().fold(0.0, f64::max);
    println!(
        "joint gaps: impulse {:.2e} m, multibody {:.2e} m (largest over joints and time)",
        gap(&imp),
        gap(&mb)
    );
    assert!(gap(&mb) < 1e-9 && gap(&imp) < 1e-4);
    println!(
        "joint methods: RMS C.G. difference {:.4} mm = {:.4} % of the peak C.G. excursion {:.2} mm",
        rms * 1e3,
        100.0 * rms / peak,
        peak * 1e3
    );
    assert!(rms / peak < 0.01);
}

// ---------------------------------------------------------------- determinism, divergence

#[test]
fn runs_are_bitwise_deterministic_serial_and_parallel() {
    let asm = occupant16();
    let s = settings(JointMethod::Impulse, 1e-4, 0.02, 0.03);
    for method in [JointMethod::Impulse, JointMethod::Multibody] {
        let s = Settings { method, ..s };
        let a = run(&asm, &s).unwrap().fingerprint();
        let b = run(&asm, &s).unwrap().fingerprint();
        assert_eq!(a, b, "{method:?}: serial runs differ");
        let par: Vec<Vec<u64>> =
            (0..2).into_par_iter().map(|_| run(&asm, &s).unwrap().fingerprint()).collect();
        assert!(par.iter().all(|p| *p == a), "{method:?}: parallel runs differ");
    }
}

#[test]
fn an_unstable_setup_reports_divergence() {
    // A leaning two-link chain whose joint springs (1e7 N m/rad on rods of ~0.03 kg m^2 about the
    // joint) oscillate at w ~ 2e4 rad/s: at dt = 1e-3, w dt >> 2, beyond the explicit spring's
    // stability limit, so the swing grows until |w| > 1000 rad/s.
    let law = ForceLaw::linear(1e5, 2000.0).unwrap();
    let asm = chain(2, 0.2, 1e7, 0.0, law, 0.5, SeatMotion::stationary(), 0.0);
    for method in [JointMethod::Impulse, JointMethod::Multibody] {
        match run(&asm, &settings(method, 1e-3, 0.1, 0.3)) {
            Err(Error::Diverged { time_s, location, msg }) => {
                println!("{method:?}: diverged at {time_s} s in {location}: {msg}");
                assert!(location.starts_with('b') && time_s < 0.3);
            }
            Err(e) => panic!("{method:?}: expected divergence, got {e}"),
            Ok(_) => panic!("{method:?}: expected divergence, the run completed"),
        }
    }
}

#[test]
fn invalid_trees_are_rejected() {
    let b = |n: &str, z: f64| body(n, 1.0, Vector3::new(0.0, 0.0, z), Vector3::repeat(0.05));
    let bodies = vec![b("a", 0.0), b("b", -0.1), b("c", -0.2)];
    let j = |p: &str, c: &str, z: f64| {
        joint(&bodies, &format!("{p}{c}"), p, c, Vector3::new(0.0, 0.0, z), None, None)
    };
    let cases = [
        (vec![j("a", "b", -0.05), JointDesc { child: "x".into(), ..j("b", "c", -0.15) }], "no body named"),
        (vec![j("a", "b", -0.05), j("a", "b", -0.05)], "already has parent"),
        (vec![j("a", "b", -0.05), j("c", "b", -0.15)], "already has parent"),
        (vec![j("b", "c", -0.15), j("c", "b", -0.15)], "not connected"),
        (vec![j("a", "b", -0.05)], "not connected"),
        (vec![j("b", "a", -0.05)], "root"),
    ];
    for (joints, want) in cases {
        let d = desc("tree", bodies.clone(), joints, vec![], vec![], SeatMotion::stationary());
        let err = Assembly::new(d).unwrap_err();
        assert!(
            matches!(err, Error::Invalid { .. }) && err.to_string().contains(want),
            "{err} (wanted `{want}`)"
        );
    }
    let mut gap = joint(&bodies, "ab", "a", "b", Vector3::new(0.0, 0.0, -0.05), None, None);
    gap.point_in_child.x += 1e-3;
    let d = desc("tree", bodies[..2].to_vec(), vec![gap], vec![], vec![], SeatMotion::stationary());
    assert!(Assembly::new(d).unwrap_err().to_string().contains("apart"));
}

#[test]
fn seat_motion_integrates_piecewise_linear_acceleration_exactly() {
    // a = 2 t on [0, 1], then 0: v = t^2, x = t^3 / 3; after: v = 1, x = 1/3 + (t - 1).
    let m = SeatMotion::along(Vector3::x(), vec![0.0, 0.5, 1.0], &[0.0, 1.0, 2.0]).unwrap();
    for t in [-0.1, 0.0, 0.25, 0.5, 0.8, 1.0, 1.5] {
        let s = m.state(t);
        let (v, x) = if t <= 0.0 {
            (0.0, 0.0)
        } else if t < 1.0 {
            (t * t, t * t * t / 3.0)
        } else {
            (1.0, 1.0 / 3.0 + t - 1.0)
        };
        assert!((s.velocity.x - v).abs() < 1e-15 && (s.position.x - x).abs() < 1e-15, "t {t}: {s:?}");
    }
    assert!(SeatMotion::new(
        vec![0.0, 1.0],
        vec![Vector3::zeros(); 2],
        vec![Vector3::new(f64::NAN, 0.0, 0.0), Vector3::zeros()]
    )
    .is_err());
}

#[test]
fn seat_motion_with_quadratic_pairs_integrates_atbs_option_2_parabolas_exactly() {
    // Samples of a = 1 - (t - 1)^2 at t = 0, 0.5, 1, 1.5, 2 (two pairs of intervals): the parabola
    // through each triple is a itself, so v = t - (t - 1)^3 / 3 - 1/3 and x = t^2/2 - (t - 1)^4/12 - t/3 + 1/12.
    let a = |t: f64| 1.0 - (t - 1.0) * (t - 1.0);
    let ts = vec![0.0, 0.5, 1.0, 1.5, 2.0];
    let samples: Vec<f64> = ts.iter().map(|&t| a(t)).collect();
    let m = SeatMotion::along(Vector3::x(), ts.clone(), &samples).unwrap().with_quadratic_pairs().unwrap();
    for t in [0.0, 0.2, 0.5, 0.9, 1.0, 1.3, 1.75, 2.0] {
        let s = m.state(t);
        let (v, x) = (
            t - (t - 1.0).powi(3) / 3.0 - 1.0 / 3.0,
            t * t / 2.0 - (t - 1.0).powi(4) / 12.0 - t / 3.0 + 1.0 / 12.0,
        );
        assert!((s.acceleration.x - a(t)).abs() < 1e-12, "t {t}: a {} vs {}", s.acceleration.x, a(t));
        assert!(
            (s.velocity.x - v).abs() < 1e-12 && (s.position.x - x).abs() < 1e-12,
            "t {t}: {s:?} vs v {v}, x {x}"
        );
    }
    // a different parabola in each pair: the pieces meet at the shared sample
    let m = SeatMotion::along(Vector3::x(), ts.clone(), &[0.0, 4.0, 0.0, 1.0, 0.0])
        .unwrap()
        .with_quadratic_pairs()
        .unwrap();
    assert!(
        (m.state(0.5).acceleration.x - 4.0).abs() < 1e-12
            && (m.state(0.25).acceleration.x - 3.0).abs() < 1e-12
    );
    assert!((m.state(1.25).acceleration.x - 0.75).abs() < 1e-12);
    // an even number of samples or uneven spacing is refused
    assert!(SeatMotion::along(Vector3::x(), vec![0.0, 1.0, 2.0, 3.0], &[0.0; 4])
        .unwrap()
        .with_quadratic_pairs()
        .is_err());
    assert!(SeatMotion::along(Vector3::x(), vec![0.0, 1.0, 3.0], &[0.0; 3])
        .unwrap()
        .with_quadratic_pairs()
        .is_err());
}

#[test]
fn seat_attitude_from_constant_angular_acceleration_matches_closed_form() {
    // alpha = 3 rad/s^2 about seat y from rest: the axis stays fixed, angle = alpha t^2 / 2, rate = alpha t.
    let alpha = 3.0;
    let m =
        SeatMotion::new(vec![0.0, 1.0], vec![Vector3::zeros(); 2], vec![Vector3::new(0.0, alpha, 0.0); 2])
            .unwrap();
    for t in [0.0, 0.123, 0.5, 0.999, 1.0] {
        let s = m.state(t);
        let exact = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), alpha * t * t / 2.0);
        assert!(s.rotation.angle_to(&exact) < 1e-12, "t {t}: {} rad off", s.rotation.angle_to(&exact));
        assert!(
            (s.omega - Vector3::new(0.0, alpha * t, 0.0)).norm() < 1e-12 && (s.alpha.y - alpha).abs() < 1e-12
        );
    }
    // after the table the seat coasts at the final rate about the same axis
    let s = m.state(1.5);
    let exact = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), alpha / 2.0 + alpha * 0.5);
    assert!(s.rotation.angle_to(&exact) < 1e-12 && s.alpha == Vector3::zeros());
}

#[test]
fn seat_frame_thrust_on_a_spinning_seat_matches_closed_form() {
    // Seat spinning at w about z with a constant thrust a along its own x axis (LinearFrame::Seat):
    // v = a / w (sin wt, 1 - cos wt, 0), x = a / w^2 (1 - cos wt, wt - sin wt, 0) in the engine frame.
    let (w, a) = (4.0, 20.0);
    let m = SeatMotion::in_frame(
        vec![0.0, 2.0],
        vec![Vector3::new(a, 0.0, 0.0); 2],
        vec![Vector3::zeros(); 2],
        LinearFrame::Seat,
    )
    .unwrap()
    .with_initial_omega(Vector3::new(0.0, 0.0, w))
    .unwrap();
    for t in [0.05, 0.7, 1.3, 2.0] {
        let s = m.state(t);
        let (c, sn) = ((w * t).cos(), (w * t).sin());
        let v = Vector3::new(sn, 1.0 - c, 0.0) * (a / w);
        let x = Vector3::new(1.0 - c, w * t - sn, 0.0) * (a / (w * w));
        assert!(
            (s.velocity - v).norm() < 1e-10 * a && (s.position - x).norm() < 1e-10 * a,
            "t {t}: {:?} vs {v:?}, {:?} vs {x:?}",
            s.velocity,
            s.position
        );
        assert!((s.acceleration - Vector3::new(c, sn, 0.0) * a).norm() < 1e-9 * a);
        // seat-frame round trip of a point
        let p = Vector3::new(0.3, -0.2, 0.7);
        assert!((s.to_seat(&s.to_inertial(&p)) - p).norm() < 1e-15);
    }
}

// ---------------------------------------------------------------- 16-body occupant

/// A seated 16-body tree (pelvis, lumbar, centre and upper torso, neck, head, two legs of three,
/// two arms of two): 15 joints, 20 contacts (pan, back, floor, body pairs), lap belt and two
/// shoulder straps. Geometry is plausible, not anthropometric.
fn occupant16() -> Assembly {
    let v = Vector3::new;
    let mut bodies = vec![
        body("LT", 12.0, v(0.15, 0.0, -0.099), v(0.12, 0.17, 0.10)),
        body("L", 6.0, v(0.14, 0.0, -0.25), v(0.09, 0.14, 0.06)),
        body("CT", 8.0, v(0.13, 0.0, -0.36), v(0.09, 0.15, 0.06)),
        body("UT", 18.0, v(0.13, 0.0, -0.50), v(0.11, 0.18, 0.09)),
        body("N", 1.2, v(0.13, 0.0, -0.63), v(0.05, 0.05, 0.04)),
        body("H", 4.5, v(0.14, 0.0, -0.76), v(0.10, 0.08, 0.11)),
    ];
    for (side, y) in [("R", 0.1), ("L", -0.1)] {
        bodies.push(body(&format!("UL{side}"), 9.0, v(0.36, y, -0.08), v(0.21, 0.075, 0.075)));
        bodies.push(body(&format!("LL{side}"), 3.5, v(0.57, y, 0.15), v(0.055, 0.055, 0.20)));
        bodies.push(body(&format!("F{side}"), 1.0, v(0.62, y, 0.41), v(0.12, 0.05, 0.04)));
    }
    for (side, y) in [("R", 0.24), ("L", -0.24)] {
        bodies.push(body(&format!("UA{side}"), 2.0, v(0.13, y, -0.42), v(0.05, 0.05, 0.14)));
        bodies.push(body(&format!("LA{side}"), 1.8, v(0.28, y, -0.28), v(0.15, 0.045, 0.045)));
    }
    let (spine, limb) = (ball(60.0, 2.0), ball(20.0, 1.0));
    let mut joints = vec![];
    let chain =
        [("LT", "L", -0.19), ("L", "CT", -0.31), ("CT", "UT", -0.42), ("UT", "N", -0.59), ("N", "H", -0.67)];
    for (p, c, z) in chain {
        joints.push(joint(&bodies, &format!("{p}-{c}"), p, c, v(0.135, 0.0, z), None, Some(spine.clone())));
    }
    for (side, y, ya) in [("R", 0.1, 0.24), ("L", -0.1, -0.24)] {
        let n = |s: &str| format!("{s}{side}");
        let (knee, knee_r) = pin_y(10.0, 0.5);
        joints.push(joint(&bodies, &n("hip"), "LT", &n("UL"), v(0.15, y, -0.08), None, Some(limb.clone())));
        joints.push(joint(&bodies, &n("knee"), &n("UL"), &n("LL"), v(0.57, y, -0.08), knee, knee_r));
        joints.push(joint(
            &bodies,
            &n("ankle"),
            &n("LL"),
            &n("F"),
            v(0.57, y, 0.37),
            None,
            Some(limb.clone()),
        ));
        let (elbow, elbow_r) = pin_y(10.0, 0.5);
        joints.push(joint(
            &bodies,
            &n("shoulder"),
            "UT",
            &n("UA"),
            v(0.13, ya, -0.56),
            None,
            Some(limb.clone()),
        ));
        joints.push(joint(&bodies, &n("elbow"), &n("UA"), &n("LA"), v(0.13, ya, -0.28), elbow, elbow_r));
    }
    let planes =
        vec![pan(), plane("back", v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0)), plane("floor", v(0.0, 0.0, 0.45), UP)];
    let soft = || ForceLaw::linear(5e4, 500.0).unwrap();
    let mut contacts = vec![contact("pan", "LT", ForceLaw::linear(1.8e5, 3000.0).unwrap(), 0.5)];
    for (p, b) in [
        ("pan", "ULR"),
        ("pan", "ULL"),
        ("pan", "LAR"),
        ("pan", "LAL"),
        ("back", "LT"),
        ("back", "L"),
        ("back", "CT"),
        ("back", "UT"),
        ("back", "N"),
        ("back", "H"),
        ("floor", "FR"),
        ("floor", "FL"),
        ("floor", "LLR"),
        ("floor", "LLL"),
    ] {
        contacts.push(contact(p, b, soft(), 0.5));
    }
    let pair = |a: &str, b: &str| EllipsoidContactDesc {
        body_a: a.into(),
        ellipsoid_a: 0,
        body_b: b.into(),
        ellipsoid_b: 0,
        law: ForceLaw::linear(2e4, 200.0).unwrap(),
        friction: Friction::atb(0.3).unwrap(),
    };
    let pairs =
        vec![pair("UT", "H"), pair("ULR", "LAR"), pair("ULL", "LAL"), pair("UT", "UAR"), pair("UT", "UAL")];
    let anchors = vec![
        SeatAnchor { name: "lap R".into(), point: v(0.2, 0.25, -0.02) },
        SeatAnchor { name: "lap L".into(), point: v(0.2, -0.25, -0.02) },
        SeatAnchor { name: "shoulder".into(), point: v(-0.05, 0.0, -0.68) },
    ];
    let (t, a) = samples(1e-4, 0.2, half_sine(15.0, 0.1));
    let motion = SeatMotion::along(UP, t, &a).unwrap();
    let pos = |n: &str| bodies.iter().find(|b| b.name == n).unwrap().position;
    let seat_pt = |n: &str| anchors.iter().find(|a| a.name == n).unwrap().point;
    let belt = |name: &str, pts: Vec<BeltPointDesc>| {
        let xs: Vec<Vector3<f64>> = pts
            .iter()
            .map(|p| match p {
                BeltPointDesc::Seat(a) => seat_pt(a),
                BeltPointDesc::Body(b, x) => pos(b) + x,
            })
            .collect();
        let law = ForceLaw::linear(25000.0 * 4.4482216152605, 0.0).unwrap();
        BeltDesc {
            name: name.into(),
            points: pts,
            belt: BeltLaw::free_sliding(law, BeltLaw::span_lengths(&xs), 0.0).unwrap(),
        }
    };
    let (s, bp) = (
        |a: &str| BeltPointDesc::Seat(a.into()),
        |b: &str, x: Vector3<f64>| BeltPointDesc::Body(b.into(), x),
    );
    let belts = vec![
        belt("lap", vec![s("lap R"), bp("LT", v(0.1, 0.12, 0.0)), bp("LT", v(0.1, -0.12, 0.0)), s("lap L")]),
        belt(
            "strap R",
            vec![
                s("shoulder"),
                bp("UT", v(0.0, 0.09, -0.09)),
                bp("UT", v(0.1, 0.06, 0.0)),
                bp("LT", v(0.1, 0.04, 0.0)),
            ],
        ),
        belt(
            "strap L",
            vec![
                s("shoulder"),
                bp("UT", v(0.0, -0.09, -0.09)),
                bp("UT", v(0.1, -0.06, 0.0)),
                bp("LT", v(0.1, -0.04, 0.0)),
            ],
        ),
    ];
    let _ = &mut bodies;
    Assembly::new(AssemblyDesc {
        name: "occupant16".into(),
        bodies,
        joints,
        seat: SeatDesc { planes, anchors },
        plane_contacts: contacts,
        ellipsoid_contacts: pairs,
        belts,
        motion,
        gravity: Vector3::new(0.0, 0.0, G),
        ground: GroundFrame::default(),
        wind_pressures: vec![],
        wind: vec![],
        hold_joints: false,
    })
    .unwrap()
}

#[test]
fn occupant16_runs_through_a_pulse() {
    let asm = occupant16();
    let d = asm.desc();
    assert_eq!(
        (d.bodies.len(), d.joints.len(), d.plane_contacts.len() + d.ellipsoid_contacts.len(), d.belts.len()),
        (16, 15, 20, 3)
    );
    let rec = run(&asm, &settings(JointMethod::Impulse, 1e-4, 0.3, 0.2)).unwrap();
    let dz = rec.cg_m.iter().map(|x| x.z - rec.cg_m[0].z).fold(0.0, f64::max);
    let pan_peak = rec.plane_force_n[0].iter().map(|f| -f.z).fold(0.0, f64::max);
    let lap_peak = rec.belt_tension_n[0].iter().cloned().fold(0.0, f64::max);
    let gap = rec.max_joint_gap_m.iter().cloned().fold(0.0, f64::max);
    println!("occupant16: C.G. down {:.1} mm, pan force peak {:.0} N, lap belt peak {:.0} N, impulse joint gap up to {gap:.2e} m", dz * 1e3, pan_peak, lap_peak);
    assert!(dz > 0.0 && pan_peak > asm.total_mass() * G);
}

#[test]
#[ignore]
fn per_step_time_occupant16() {
    let asm = occupant16();
    for method in [JointMethod::Impulse, JointMethod::Multibody] {
        let s = settings(method, 1e-4, 0.1, 0.2);
        let steps = ((s.settle_s + s.duration_s) / s.dt).round() + 1.0;
        let t0 = std::time::Instant::now();
        run(&asm, &s).unwrap();
        let us = t0.elapsed().as_secs_f64() / steps * 1e6;
        println!("per step ({method:?}, 16 bodies, 15 joints, 20 contacts, 3 belts, dt 1e-4): {us:.1} us");
    }
}

#[allow(dead_code)]
fn unit(v: Vector3<f64>) -> Unit<Vector3<f64>> {
    Unit::new_normalize(v)
}

// ---------------------------------------------------------------- friction and belts

#[test]
fn sliding_on_an_inclined_pan_follows_coulomb_friction() {
    // Gravity tilted by 30 deg in the seat's x-z plane (a reclined pan). A sphere sliding with
    // mu = 0.1 keeps slipping (slip acceleration g (sin - 3.5 mu cos) > 0 for a solid sphere), so its
    // C.G. accelerates at exactly g (sin(th) - mu cos(th)) once past the friction ramp-in speed.
    let (th, mu) = (30f64.to_radians(), 0.1);
    let (k, m) = (1.8e5, 80.0);
    let b = body("ball", m, Vector3::new(0.0, 0.0, -(R - m * G * th.cos() / k)), Vector3::repeat(R));
    let law = ForceLaw::linear(k, 2.0 * (k * m).sqrt()).unwrap();
    let mut d = desc(
        "incline",
        vec![b],
        vec![],
        vec![pan()],
        vec![contact("pan", "ball", law, mu)],
        SeatMotion::stationary(),
    );
    d.gravity = G * Vector3::new(th.sin(), 0.0, th.cos());
    let rec = run(
        &Assembly::new(d).unwrap(),
        &Settings { settle_damping: 0.0, ..settings(JointMethod::Impulse, 1e-4, 0.0, 0.3) },
    )
    .unwrap();
    let (i1, i2) = (1000, 3000);
    let a = (rec.cg_vel_m_s[i2].x - rec.cg_vel_m_s[i1].x) / (rec.time_s[i2] - rec.time_s[i1]);
    let want = G * (th.sin() - mu * th.cos());
    let f = rec.plane_force_n[0][i2];
    println!(
        "incline: a {a:.6} m/s^2 (want {want:.6}), pan force {f:?} N (want x {:.3}, z {:.3})",
        -mu * m * G * th.cos(),
        -m * G * th.cos()
    );
    assert!((a / want - 1.0).abs() < 1e-3);
    assert!(
        (f.x / (-mu * m * G * th.cos()) - 1.0).abs() < 1e-3 && (f.z / (-m * G * th.cos()) - 1.0).abs() < 1e-3
    );
}

#[test]
fn a_body_hanging_in_a_v_belt_carries_its_weight() {
    // A 10 kg sphere hangs from a belt routed anchor - body point - anchor. Settled, the tension is
    // m g / (2 cos a), a the angle of each belt half to the vertical; then the seat accelerates
    // upward at 5 g (ramped in over 0.2 s) and the tension rises to 6 m g / (2 cos a).
    let (m, r) = (10.0, 0.1);
    let b = body("load", m, Vector3::zeros(), Vector3::repeat(r));
    let anchors = vec![
        SeatAnchor { name: "R".into(), point: Vector3::new(0.0, 0.3, -0.5) },
        SeatAnchor { name: "L".into(), point: Vector3::new(0.0, -0.3, -0.5) },
    ];
    let top = Vector3::new(0.0, 0.0, -r);
    let l0 = 2.0 * (anchors[0].point - top).norm();
    let law = ForceLaw::linear(1e5, 0.0).unwrap();
    let points = vec![
        BeltPointDesc::Seat("R".into()),
        BeltPointDesc::Body("load".into(), top),
        BeltPointDesc::Seat("L".into()),
    ];
    let (t, a) = samples(1e-3, 0.6, |t| 5.0 * G * (t / 0.2).min(1.0));
    let mut d = desc("hang", vec![b], vec![], vec![], vec![], SeatMotion::along(UP, t, &a).unwrap());
    d.seat.anchors = anchors;
    d.belts = vec![BeltDesc {
        name: "v".into(),
        points,
        belt: BeltLaw::free_sliding(law, vec![l0 / 2.0; 2], 0.0).unwrap(),
    }];
    let rec = run(&Assembly::new(d).unwrap(), &settings(JointMethod::Impulse, 1e-4, 1.0, 0.6)).unwrap();
    let tension = |i: usize| {
        let p = rec.cg_m[i] + top;
        let half = Vector3::new(0.0, 0.3, -0.5) - p;
        m * G / (2.0 * (-half.z / half.norm()))
    };
    let t0 = rec.belt_tension_n[0][0];
    println!("v belt: settled tension {t0:.4} N (want {:.4})", tension(0));
    assert!((t0 / tension(0) - 1.0).abs() < 1e-4);
    let n = rec.len();
    let hold: Vec<usize> = (n - 2000..n).collect();
    let mean = hold.iter().map(|&i| rec.belt_tension_n[0][i]).sum::<f64>() / hold.len() as f64;
    let want = 6.0 * hold.iter().map(|&i| tension(i)).sum::<f64>() / hold.len() as f64;
    println!("v belt: mean tension at 5 g {mean:.2} N (want {want:.2})");
    assert!((mean / want - 1.0).abs() < 0.01);
}

// ---------------------------------------------------------------- a turning seat

#[test]
fn a_body_held_on_a_spinning_seat_reads_m_w2_r_in_its_contact() {
    // No gravity. The seat spins at w about its z axis from t = 0; a sphere of mass m sits against
    // a seat wall at radius r + R (normal toward the axis), starting at rest relative to the seat
    // at its equilibrium penetration m w^2 r / k. Once the start-up ripple of the (critically
    // damped) contact has died out, the wall carries the centripetal force m w^2 r and the body
    // keeps its seat-frame position. The residual is the integrator's (velocities half a step
    // behind the exact seat): measured 3.5e-7 at w = 1 rad/s, 2.1e-6 at 2, 7.6e-6 at 3 (dt 1e-4 s).
    let (m, w, r, k) = (2.0, 1.0, 0.4, 2.0e6);
    let f_c = m * w * w * r;
    let b = body("ball", m, Vector3::new(r, 0.0, 0.0), Vector3::repeat(R));
    let wall = plane("wall", Vector3::new(r + R - f_c / k, 0.0, 0.0), -Vector3::x());
    let motion = SeatMotion::new(vec![0.0, 1.0], vec![Vector3::zeros(); 2], vec![Vector3::zeros(); 2])
        .unwrap()
        .with_initial_omega(Vector3::new(0.0, 0.0, w))
        .unwrap();
    let mut d = desc(
        "spin",
        vec![b],
        vec![],
        vec![wall],
        vec![contact("wall", "ball", ForceLaw::linear(k, 2.0 * (k * m).sqrt()).unwrap(), 0.0)],
        motion,
    );
    d.gravity = Vector3::zeros();
    let rec = run(
        &Assembly::new(d).unwrap(),
        &Settings { settle_damping: 0.0, ..settings(JointMethod::Impulse, 1e-4, 0.0, 0.5) },
    )
    .unwrap();
    let steady = rec.time_s.iter().position(|t| *t >= 0.1).unwrap();
    let worst =
        rec.plane_force_n[0][steady..].iter().map(|f| (f.norm() / f_c - 1.0).abs()).fold(0.0, f64::max);
    let drift = rec.cg_m[steady..].iter().map(|c| (c - Vector3::new(r, 0.0, 0.0)).norm()).fold(0.0, f64::max);
    println!("spinning seat: contact force within {worst:.2e} of m w^2 r = {f_c} N; seat-frame drift {drift:.2e} m");
    assert!(worst <= 1e-6, "{worst:e}");
}

#[test]
fn points_welded_to_the_turning_aces2_seat_keep_their_seat_frame_cg() {
    // The ACES II deck's seat motion (inertial thrust, body-axes angular accelerations): 16 points
    // welded to the seat, moved by the seat pose at t, keep their mass-weighted seat-frame C.G.;
    // the seat's velocity and angular velocity agree with central differences of its pose.
    use egress::spec::pulse::Pulse;
    let seat = egress::model::load::builtin_seat("aces2").unwrap();
    let Pulse::Table(tp) = &seat.pulse else { panic!("aces2 has a table pulse") };
    let m = SeatMotion::in_frame(
        tp.t_s.clone(),
        tp.accel_mps2.clone(),
        tp.angular_accel_rad_s2.clone(),
        LinearFrame::Engine,
    )
    .unwrap();
    let pts: Vec<(f64, Vector3<f64>)> = (0..16)
        .map(|i| {
            (1.0 + i as f64, Vector3::new(0.02 * i as f64, 0.1 * ((i % 3) as f64 - 1.0), -0.05 * i as f64))
        })
        .collect();
    let mass: f64 = pts.iter().map(|p| p.0).sum();
    let cg_seat = pts.iter().map(|(w, p)| p * *w).sum::<Vector3<f64>>() / mass;
    let h = 1e-5;
    let mut worst_cg: f64 = 0.0;
    let mut worst_v: f64 = 0.0;
    for k in 1..=500 {
        let t = k as f64 * 1e-3;
        let s = m.state(t);
        let cg = pts.iter().map(|(w, p)| s.to_inertial(p) * *w).sum::<Vector3<f64>>() / mass;
        worst_cg = worst_cg.max((s.to_seat(&cg) - cg_seat).norm());
        let (a, b) = (m.state(t - h), m.state(t + h));
        let p = pts[15].1;
        let v_fd = (b.to_inertial(&p) - a.to_inertial(&p)) / (2.0 * h);
        worst_v = worst_v.max((v_fd - s.velocity_at(&s.to_inertial(&p))).norm());
    }
    println!("welded points: seat-frame C.G. within {worst_cg:.2e} m; point velocity vs central difference within {worst_v:.2e} m/s");
    assert!(worst_cg <= 1e-9, "{worst_cg:e}");
    assert!(worst_v <= 1e-6, "{worst_v:e}");
    // by 0.5 s the seat has turned far: the check covers large attitudes
    assert!(m.state(0.5).rotation.angle() > 1.0);
}

#[test]
fn aces2_seat_trajectory_matches_atbs_run_of_the_deck() {
    // ATB V.3's run of ejection.lin (reference dump of segment 16, the seat, read and checked in
    // validation/atb/): seat C.G. in the ground frame [m] and attitude (yaw, pitch, roll) [deg].
    use egress::spec::pulse::Pulse;
    let seat = egress::model::load::builtin_seat("aces2").unwrap();
    let Pulse::Table(tp) = &seat.pulse else { panic!("aces2 has a table pulse") };
    let r0 = UnitQuaternion::from_rotation_matrix(&seat.initial_pose.orientation);
    let lin = tp.accel_mps2.iter().map(|a| r0.inverse_transform_vector(a)).collect();
    let m = SeatMotion::in_frame(tp.t_s.clone(), lin, tp.angular_accel_rad_s2.clone(), LinearFrame::Engine)
        .unwrap();
    let atb = [
        (0.1, [22.72536, 0.00462, -0.47059], None),
        (0.2, [45.17807, 0.02486, -1.43966], None),
        (0.3, [67.31464, 0.00976, -3.21946], None),
        (0.5, [110.18710, -0.63813, -9.29572], Some([9.924, 6.824, 72.439])),
    ];
    for (t, x_m, ypr) in atb {
        let s = m.state(t);
        let x = seat.initial_pose.position_m + seat.initial_pose.velocity_m_s * t + r0 * s.position;
        let err = (x - Vector3::from(x_m)).norm();
        assert!(err < 5e-5, "t {t}: seat C.G. {:?} m vs ATB {x_m:?} ({err:.2e} m)", x);
        if let Some([yaw, pitch, roll]) = ypr {
            let (r, p, y) = (r0 * s.rotation).euler_angles();
            let d =
                [(y.to_degrees() - yaw).abs(), (p.to_degrees() - pitch).abs(), (r.to_degrees() - roll).abs()];
            assert!(
                d.iter().all(|e| *e < 0.01),
                "t {t}: yaw/pitch/roll {:.3} {:.3} {:.3} vs ATB {yaw} {pitch} {roll}",
                y.to_degrees(),
                p.to_degrees(),
                r.to_degrees()
            );
        }
    }
}
