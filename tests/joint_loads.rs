//! Joint loads from a recorded run (`scenario::loads`) against closed forms: a body balanced on top of
//! another through a ball joint, the lower body on a linear damped cushion. At rest in a seat under a
//! steady upward acceleration `a`, the joint carries the upper body's inertial weight `m_up (g + a)` in
//! compression, no shear and no flexion moment; the upper body's acceleration equals the seat's and its
//! accelerometer reads the specific force `a - g`, `g + a` toward its head. With the upper body's C.G.
//! forward of the joint, statics gives the flexion moment `m_up g` x the lever arm.

use egress::engine::run::{run, Settings};
use egress::forces::contact::{ForceLaw, Friction};
use egress::forces::ellipsoid::ContactPlane;
use egress::forces::joint::{AngularSpring, ElasticLaw, JointDamping, ResistanceLaw};
use egress::model::assembly::desc::{
    AssemblyDesc, BodyDesc, ContactEllipsoid, EdgeRule, JointDesc, PlaneContactDesc, SeatDesc, SeatPlane,
};
use egress::model::assembly::Assembly;
use egress::model::ground::GroundFrame;
use egress::model::seat_motion::SeatMotion;
use egress::outputs::loads::{accelerometer, body_accel, joint_load};
use egress::spec::choice::JointMethod;
use egress::spec::choice::PlaneOwner;
use nalgebra::{UnitQuaternion, Vector3};

const G: f64 = 9.80665;

fn body(name: &str, mass: f64, z: f64, semi: f64) -> BodyDesc {
    BodyDesc {
        name: name.into(),
        mass,
        principal_inertia: Vector3::repeat(0.4 * mass * semi * semi),
        principal_axes: UnitQuaternion::identity(),
        position: Vector3::new(0.0, 0.0, z),
        orientation: UnitQuaternion::identity(),
        ellipsoids: vec![ContactEllipsoid {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            semi_axes: Vector3::repeat(semi),
        }],
    }
}

/// The lower body `low` on a linear damped pan at z = 0 with `up` on top through a ball joint at
/// 0.15 m above `low`'s C.G. (`child_point`: the joint in `up`'s frame) with a linear spring `k`
/// [N m/rad] and damping `damping` [N m s/rad], the seat moving with `motion`, 1 g along +z.
fn two_bodies(
    low: BodyDesc,
    up: BodyDesc,
    child_point: Vector3<f64>,
    k: f64,
    damping: f64,
    motion: SeatMotion,
) -> Assembly {
    let spring = AngularSpring::linear(k).unwrap();
    let joint = JointDesc {
        name: "J".into(),
        parent: "low".into(),
        child: "up".into(),
        point_in_parent: Vector3::new(0.0, 0.0, -0.15),
        point_in_child: child_point,
        frame_in_parent: UnitQuaternion::identity(),
        frame_in_child: None,
        pin_axis: None,
        resistance: Some(ResistanceLaw {
            kind: ElasticLaw::Ball { flexure: spring, torsion: spring },
            damping: JointDamping::new(damping, 0.0, 1.0).unwrap(),
        }),
    };
    let desc = AssemblyDesc {
        name: "two bodies".into(),
        bodies: vec![low, up],
        joints: vec![joint],
        seat: SeatDesc {
            planes: vec![SeatPlane {
                name: "pan".into(),
                plane: ContactPlane::infinite(Vector3::zeros(), Vector3::new(0.0, 0.0, -1.0)).unwrap(),
                frame: PlaneOwner::Seat,
            }],
            anchors: vec![],
        },
        plane_contacts: vec![PlaneContactDesc {
            plane: "pan".into(),
            body: "low".into(),
            ellipsoid: 0,
            law: ForceLaw::linear(4.0e5, 6000.0).unwrap(),
            friction: Friction::atb(0.5).unwrap(),
            rho: 0.0,
            edges: EdgeRule::Point,
        }],
        ellipsoid_contacts: vec![],
        belts: vec![],
        motion,
        gravity: Vector3::new(0.0, 0.0, G),
        ground: GroundFrame::default(),
        wind_pressures: vec![],
        wind: vec![],
        hold_joints: false,
    };
    Assembly::new(desc).unwrap()
}

#[test]
fn balanced_body_loads_its_joint_with_its_inertial_weight() {
    let (m_low, m_up, r) = (30.0, 12.0, 0.1);
    // low body sphere of radius r resting on z = 0 (z down: above the pan is negative z)
    let low = body("low", m_low, -r + 0.005, r);
    let up = body("up", m_up, -r + 0.005 - 0.3, r);
    let a_up = 5.0 * G;
    // seat accelerates up (-z): ramp to 5 g over 50 ms, then held
    let t: Vec<f64> = (0..=100).map(|i| i as f64 * 0.01).collect();
    let acc: Vec<Vector3<f64>> =
        t.iter().map(|&x| Vector3::new(0.0, 0.0, -a_up * (x / 0.05).min(1.0))).collect();
    let motion = SeatMotion::new(t.clone(), acc, vec![Vector3::zeros(); t.len()]).unwrap();
    let a = two_bodies(low, up, Vector3::new(0.0, 0.0, 0.15), 2000.0, 20.0, motion);
    for method in [JointMethod::Impulse, JointMethod::Multibody] {
        let s = Settings {
            dt: 1e-4,
            method,
            settle_s: 0.5,
            duration_s: 0.8,
            record_bodies: true,
            ..Settings::default()
        };
        let rec = run(&a, &s).unwrap();
        let l = joint_load(&a, &rec, "J").unwrap();
        let acc_up = body_accel(&a, &rec, "up").unwrap();
        let reading = accelerometer(&a, &rec, "up").unwrap();
        let n0 = rec.len() - 1001; // the last 0.1 s, after the ramp and the transient
        let win = n0..rec.len() - 1;
        let mean = |v: &[f64]| v[win.clone()].iter().sum::<f64>() / win.len() as f64;
        let expect = m_up * (G + a_up);
        let comp = mean(&l.compression_n());
        eprintln!(
            "{method:?}: compression {comp:.3} N vs {expect:.3} N; shear {:.3e} N; flexion {:.3e} N m",
            mean(&l.shear_n()),
            mean(&l.flexion_nm())
        );
        assert!((comp - expect).abs() < 1e-3 * expect, "{method:?}: compression {comp} vs {expect}");
        assert!(mean(&l.tension_n()) == 0.0);
        assert!(mean(&l.shear_n()) < 1e-3 * expect && mean(&l.flexion_nm()).abs() < 1e-3);
        let az = win.clone().map(|i| acc_up[i].z).sum::<f64>() / win.len() as f64;
        assert!((az + a_up).abs() < 1e-3 * a_up, "upper body acceleration {az} vs seat {}", -a_up);
        // the accelerometer reads a - g: (g + a) toward the head (-z of the upright body)
        let rz = win.clone().map(|i| reading[i].z).sum::<f64>() / win.len() as f64;
        let rxy = win.clone().map(|i| reading[i].xy().norm()).sum::<f64>() / win.len() as f64;
        assert!(
            (rz + G + a_up).abs() < 1e-3 * (G + a_up) && rxy < 1e-3 * G,
            "reading z {rz} vs {}",
            -(G + a_up)
        );
        // at rest before the pulse the joint carries m_up g in compression and the accelerometer reads 1 g up
        assert!((l.compression_n()[0] - m_up * G).abs() < 1e-3 * m_up * G, "{}", l.compression_n()[0]);
        assert!((reading[0].z + G).abs() < 1e-3 * G, "{}", reading[0].z);
    }
}

/// The upper body's C.G. lies `d` forward of the joint (as the head's lies forward of the condyles): at
/// rest under 1 g the joint holds it with a flexion moment (SAE J211 My > 0) equal to its weight times the
/// horizontal lever arm from the joint point to its C.G. (statics, taken from the recorded pose), and
/// with a compression equal to its weight resolved on its own z axis.
#[test]
fn forward_cg_loads_the_joint_in_flexion() {
    let (m_low, m_up, d) = (30.0, 6.0, 0.05);
    // a flat lower body (bottom radius of curvature a^2/c = 1.8 m) rests stably on the pan
    let mut low = body("low", m_low, -0.05 + 0.002, 0.1);
    low.ellipsoids[0].semi_axes = Vector3::new(0.3, 0.3, 0.05);
    let mut up = body("up", m_up, -0.05 + 0.002 - 0.3, 0.1);
    up.position.x = d;
    let motion =
        SeatMotion::new(vec![0.0, 1.0], vec![Vector3::zeros(); 2], vec![Vector3::zeros(); 2]).unwrap();
    let a = two_bodies(low, up, Vector3::new(-d, 0.0, 0.15), 2.0e4, 50.0, motion);
    let s = Settings {
        dt: 1e-4,
        method: JointMethod::Impulse,
        settle_s: 1.0,
        settle_damping: 20.0,
        duration_s: 0.2,
        record_bodies: true,
        ..Settings::default()
    };
    let rec = run(&a, &s).unwrap();
    let l = joint_load(&a, &rec, "J").unwrap();
    let n = rec.len() - 2;
    let (kl, ku) = (rec.bodies[0][n], rec.bodies[1][n]);
    let xj = kl.position + kl.rotation * Vector3::new(0.0, 0.0, -0.15);
    let lever = ku.position.x - xj.x; // forward of the joint, inertial (gravity is +z)
    let expect_my = m_up * G * lever;
    let z_child = ku.rotation * Vector3::z();
    let expect_comp = m_up * G * z_child.z;
    let (my, comp) = (l.flexion_nm()[n], l.compression_n()[n]);
    eprintln!("lever {lever:.5} m: flexion {my:.5} N m vs {expect_my:.5}; compression {comp:.4} N vs {expect_comp:.4}; C.G. speed {:.2e}", rec.cg_vel_m_s[n].norm());
    assert!(lever > 0.9 * d, "the upper body tipped: lever {lever}");
    assert!((my - expect_my).abs() < 1e-3 * expect_my, "flexion {my} vs {expect_my}");
    assert!((comp - expect_comp).abs() < 1e-3 * expect_comp, "compression {comp} vs {expect_comp}");
}
