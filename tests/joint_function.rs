//! ATB joint-torque functions (cards E.7) against closed forms: the ejection deck's function 8 at and
//! between its nodes (hand-computed bilinear values), the dead-band fill, the azimuth wrap-around,
//! the restoring, equal-and-opposite direction of the torque, and bad input naming its field; the
//! polynomial rows (negative NTHETA) and functions on pin joints of the human sled deck.

use std::f64::consts::PI;

use egress::forces::joint::{AngularSpring, ElasticLaw, JointDamping, JointMotion, ResistanceLaw};
use egress::forces::joint_function::{FlexureFunction, FlexurePolynomials, FlexureTable};
use egress::model::load::{builtin_occupant, load_occupant_str};
use egress::units::{DEG, LBF_IN};
use egress::Error;
use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

/// ejection.lin lines 468-475 (function 8): per row (phi = -180 + 45 i deg) the dead-band edge
/// theta0 [deg] and the torque [lb in] at theta = 45, 90, 135, 180 deg.
const DECK: [(f64, [f64; 4]); 8] = [
    (10.0, [15.0, 55.0, 100.0, 1000.0]),
    (15.0, [10.0, 45.0, 90.0, 1000.0]),
    (20.0, [7.0, 35.0, 80.0, 1000.0]),
    (30.0, [3.0, 25.0, 70.0, 1000.0]),
    (75.0, [0.0, 15.0, 60.0, 1000.0]),
    (30.0, [3.0, 25.0, 70.0, 1000.0]),
    (20.0, [7.0, 35.0, 80.0, 1000.0]),
    (15.0, [10.0, 45.0, 90.0, 1000.0]),
];

/// The deck's function 8 built directly in SI.
fn deck_table() -> FlexureTable {
    let theta0: Vec<f64> = DECK.iter().map(|r| r.0 * DEG).collect();
    let torque: Vec<Vec<f64>> = DECK.iter().map(|r| r.1.iter().map(|v| v * LBF_IN).collect()).collect();
    FlexureTable::atb(&theta0, &torque).unwrap()
}

/// `F(theta_deg, phi_deg)` in lb in.
fn f_lb_in(t: &FlexureTable, theta_deg: f64, phi_deg: f64) -> f64 {
    t.magnitude(theta_deg * DEG, phi_deg * DEG) / LBF_IN
}

fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} vs {b} (tol {tol})");
}

// ---------- the table: nodes, between nodes, dead band, wrap-around

#[test]
fn grid_nodes_give_the_deck_values() {
    let t = deck_table();
    assert_eq!((t.n_theta(), t.n_phi()), (5, 8));
    for (i, (_, row)) in DECK.iter().enumerate() {
        let phi = -180.0 + 45.0 * i as f64;
        close(t.phi_node(i), phi * DEG, 1e-14);
        for (k, v) in row.iter().enumerate() {
            let theta = 45.0 * (k + 1) as f64;
            close(t.theta_node(k + 1), theta * DEG, 1e-14);
            if !(i == 4 && k == 0) {
                // (phi 0, theta 45) lies in that row's dead band
                close(f_lb_in(&t, theta, phi), *v, 1e-9);
            }
        }
    }
    assert_eq!(t.node(8, 0), None);
    assert_eq!(t.node(0, 5), None);
}

#[test]
fn between_nodes_the_value_is_bilinear() {
    let t = deck_table();
    // within one row (phi = -90): halfway between 7 (45 deg) and 35 (90 deg)
    close(f_lb_in(&t, 67.5, -90.0), 21.0, 1e-9);
    // halfway in both: rows -90 (21) and -45 ((3 + 25) / 2 = 14)
    close(f_lb_in(&t, 67.5, -67.5), 17.5, 1e-9);
    // theta 100, phi -80: fractions 10/45 in both; rows -90: 35 + 10 = 45, -45: 25 + 10 = 35;
    // 45 + (10/45) (35 - 45) = 45 - 20/9
    close(f_lb_in(&t, 100.0, -80.0), 45.0 - 20.0 / 9.0, 1e-9);
    // the last interval reaches theta = 180 exactly
    close(f_lb_in(&t, 180.0, 10.0), 1000.0, 1e-9);
    close(f_lb_in(&t, 157.5, -90.0), (80.0 + 1000.0) / 2.0, 1e-9);
}

#[test]
fn dead_band_is_a_line_through_zero_at_theta0() {
    let t = deck_table();
    // filled nodes: row -180 (theta0 10, first node beyond: 15 at 45): 15 (0 - 10) / 35;
    // row 0 (theta0 75, first beyond: 15 at 90): (theta - 75) at 0 and 45
    close(t.node(0, 0).unwrap() / LBF_IN, -15.0 * 10.0 / 35.0, 1e-9);
    close(t.node(4, 0).unwrap() / LBF_IN, -75.0, 1e-9);
    close(t.node(4, 1).unwrap() / LBF_IN, -30.0, 1e-9);
    close(t.node(4, 2).unwrap() / LBF_IN, 15.0, 1e-12);
    // inside a row the torque is 0 up to theta0, then the line 15 (theta - 75) / 15
    for theta in [0.0, 20.0, 45.0, 60.0, 74.9] {
        close(f_lb_in(&t, theta, 0.0), 0.0, 0.0);
    }
    close(f_lb_in(&t, 80.0, 0.0), 5.0, 1e-9);
    close(f_lb_in(&t, 89.0, 0.0), 14.0, 1e-9);
    // row -180: 0 to 10 deg, then 15 (theta - 10) / 35
    close(f_lb_in(&t, 5.0, -180.0), 0.0, 0.0);
    close(f_lb_in(&t, 30.0, -180.0), 15.0 * 20.0 / 35.0, 1e-9);
    // the clipping follows the azimuth interpolation: theta 60, phi -40 (1/9 of the way from row -45
    // to row 0): rows 3 + (15/45) 22 = 31/3 and -30 + 15 = -15 -> (31/3)(8/9) - 15/9 = 203/27 (not
    // (31/3)(8/9) as clipping the rows first would give)
    close(f_lb_in(&t, 60.0, -40.0), 203.0 / 27.0, 1e-9);
    // and where the mix is negative, 0: theta 45, halfway between 3 and -30
    close(f_lb_in(&t, 45.0, -22.5), 0.0, 0.0);
}

#[test]
fn azimuth_wraps_around_at_plus_minus_180() {
    let t = deck_table();
    // +180 is row 0 (-180)
    close(f_lb_in(&t, 90.0, 180.0), 55.0, 1e-9);
    close(f_lb_in(&t, 90.0, -180.0), 55.0, 1e-9);
    // +170: 35/45 of the way from row 135 (45) to row -180 (55)
    close(f_lb_in(&t, 90.0, 170.0), 45.0 + 70.0 / 9.0, 1e-9);
    // periodic: phi and phi +- 360 give the same value; continuous across 180
    for phi in [-170.0, -10.0, 100.0, 179.0] {
        close(f_lb_in(&t, 70.0, phi), f_lb_in(&t, 70.0, phi + 360.0), 1e-9);
        close(f_lb_in(&t, 70.0, phi), f_lb_in(&t, 70.0, phi - 360.0), 1e-9);
    }
    close(f_lb_in(&t, 70.0, 180.0 - 1e-9), f_lb_in(&t, 70.0, -180.0 + 1e-9), 1e-6);
}

#[test]
fn a_single_row_and_two_angles_is_a_line_in_theta_only() {
    let t = FlexureTable::from_nodes(&[vec![0.0, 50.0]]).unwrap();
    for phi in [-3.0, 0.0, 2.0] {
        close(t.magnitude(PI / 4.0, phi), 12.5, 1e-12);
    }
}

// ---------- direction: restoring, equal and opposite

fn no_damping() -> JointDamping {
    JointDamping::new(0.0, 0.0, 1.0).unwrap()
}

fn tabulated(table: FlexureTable, torsion: AngularSpring) -> ResistanceLaw {
    ResistanceLaw {
        kind: ElasticLaw::BallTable { flexure: FlexureFunction::Table(table), torsion },
        damping: no_damping(),
    }
}

/// Child joint frame bent by `theta` towards azimuth `phi` (rotation about `(-sin phi, cos phi, 0)`,
/// which takes z to `(sin theta cos phi, sin theta sin phi, cos theta)`), then twisted by `psi` about
/// its own z, all relative to `parent`.
fn bent(parent: UnitQuaternion<f64>, theta: f64, phi: f64, psi: f64) -> UnitQuaternion<f64> {
    let b = Unit::new_normalize(Vector3::new(-phi.sin(), phi.cos(), 0.0));
    parent
        * UnitQuaternion::from_axis_angle(&b, theta)
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi)
}

fn motion(parent: UnitQuaternion<f64>, child: UnitQuaternion<f64>) -> JointMotion {
    JointMotion { parent, child, omega_parent: Vector3::zeros(), omega_child: Vector3::zeros() }
}

fn flexure_angle(m: &JointMotion) -> f64 {
    (m.parent * Vector3::z()).dot(&(m.child * Vector3::z())).clamp(-1.0, 1.0).acos()
}

#[test]
fn torque_is_f_along_minus_the_bending_axis_whatever_the_twist() {
    let j = tabulated(deck_table(), AngularSpring::linear(0.0).unwrap());
    let parent = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1);
    for (theta_deg, phi_deg, psi_deg) in [
        (100.0, -80.0, 0.0),
        (100.0, -80.0, 37.0),
        (67.5, -67.5, -120.0),
        (90.0, 170.0, 10.0),
        (30.0, -180.0, 5.0),
    ] {
        let (theta, phi) = (theta_deg * DEG, phi_deg * DEG);
        let m = motion(parent, bent(parent, theta, phi, psi_deg * DEG));
        let t = j.torque(&m);
        close(t.flexure, theta, 1e-12);
        close((t.azimuth - phi + PI).rem_euclid(2.0 * PI) - PI, 0.0, 1e-12);
        // bending axis (-sin phi, cos phi, 0) in the parent joint frame, to world
        let b = parent * Vector3::new(-phi.sin(), phi.cos(), 0.0);
        let f = deck_table().magnitude(theta, phi);
        assert!(f > 0.0);
        assert!(
            (t.torque_on_child + f * b).norm() <= 1e-9 * f,
            "{theta_deg} {phi_deg} {psi_deg}: {:?} vs {:?}",
            t.torque_on_child,
            -f * b
        );
    }
}

#[test]
fn torque_on_child_and_its_opposite_on_the_parent_both_reduce_the_flexure() {
    let j = tabulated(deck_table(), AngularSpring::linear(0.0).unwrap());
    let parent = UnitQuaternion::from_euler_angles(-0.2, 0.4, 0.9);
    let child = bent(parent, 110.0 * DEG, 20.0 * DEG, 0.4);
    let m = motion(parent, child);
    let tau = j.torque(&m).torque_on_child;
    let theta = flexure_angle(&m);
    let eps = 1e-4;
    // turn the child a little about its torque, the parent about the opposite torque
    let turn = |v: Vector3<f64>| UnitQuaternion::from_scaled_axis(v.normalize() * eps);
    let child_moved = motion(parent, turn(tau) * child);
    let parent_moved = motion(turn(-tau) * parent, child);
    for (who, mm) in [("child", child_moved), ("parent", parent_moved)] {
        let dtheta = flexure_angle(&mm) - theta;
        // first order: d theta = -eps (the torque is along minus the gradient of theta, a unit vector)
        close(dtheta, -eps, 1e-7);
        assert!(dtheta < 0.0, "{who}: theta grows by {dtheta}");
    }
}

#[test]
fn no_flexure_torque_where_the_bending_axis_is_undefined() {
    let j = tabulated(deck_table(), AngularSpring::linear(0.0).unwrap());
    let p = UnitQuaternion::identity();
    // exactly straight, and exactly folded back (a half turn about x: q = (0, 1, 0, 0))
    let folded = UnitQuaternion::from_quaternion(Quaternion::new(0.0, 1.0, 0.0, 0.0));
    for (theta, child) in [(0.0, bent(p, 0.0, 0.3, 0.0)), (PI, folded)] {
        let t = j.torque(&motion(p, child));
        close(t.flexure, theta, 0.0);
        assert_eq!(t.torque_on_child, Vector3::zeros(), "theta {theta}");
        assert_eq!(t.azimuth, 0.0);
    }
    // just short of the fold the axis is defined again and the full F(180 deg) = 1000 lb in acts
    let t = j.torque(&motion(p, bent(p, PI - 1e-9, 0.3, 0.0)));
    close(t.torque_on_child.norm() / LBF_IN, 1000.0, 1e-5);
}

#[test]
fn torsion_spring_and_damping_still_act_on_a_tabulated_joint() {
    // zero table: only the torsion spring (k psi about z) and the viscous damping remain
    let zero = FlexureTable::from_nodes(&[vec![0.0, 0.0]]).unwrap();
    let k = 7.0;
    let mut j = tabulated(zero, AngularSpring::linear(k).unwrap());
    let p = UnitQuaternion::identity();
    let psi = 0.3;
    let t = j.torque(&motion(p, bent(p, 0.0, 0.0, psi)));
    assert!((t.torque_on_child - Vector3::new(0.0, 0.0, -k * psi)).norm() < 1e-12, "{:?}", t.torque_on_child);
    j.damping = JointDamping::new(2.0, 0.0, 1.0).unwrap();
    let mut m = motion(p, p);
    m.omega_child = Vector3::new(1.0, -2.0, 0.5);
    assert!((j.torque(&m).torque_on_child + 2.0 * m.omega_child).norm() < 1e-12);
}

// ---------- the built-in occupant and bad input

#[test]
fn atb_95m_shoulders_use_function_8_in_si() {
    let o = builtin_occupant("atb-95m").unwrap();
    for name in ["RS", "LS"] {
        let jt = o.joints.iter().find(|j| j.name == name).unwrap();
        let f = &jt.resistance.flexure;
        let k = f.torque_function.unwrap();
        // ATB discards the rest of the flexure card
        assert_eq!(
            (f.linear_n_m_per_rad, f.quadratic_n_m_per_rad2, f.stop_rad, f.energy_dissipation),
            (0.0, 0.0, 0.0, 0.0)
        );
        assert_eq!(o.torque_functions[k].table, FlexureFunction::Table(deck_table()));
        // torsion keeps its card: 25 lb in / deg
        let t = jt.resistance.torsion.as_ref().unwrap();
        close(t.linear_n_m_per_rad, 25.0 * LBF_IN / DEG, 1e-9);
    }
}

fn field_of(e: &Error) -> String {
    match e {
        Error::Invalid { field, .. } => field.clone(),
        other => panic!("expected Error::Invalid, got {other}"),
    }
}

/// An edit of the built-in atb-95m file: `from` replaced by `to` must fail at `field`, the message
/// holding `needle`.
struct BadEdit {
    from: &'static str,
    to: &'static str,
    field: &'static str,
    needle: &'static str,
}

fn assert_edits_invalid(edits: &[BadEdit]) {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/occupants/atb-95m.ron")).unwrap();
    for BadEdit { from, to, field, needle } in edits {
        let bad = text.replacen(from, to, 1);
        assert!(bad != text, "`{from}` is in the file");
        let e = load_occupant_str("bad.ron", &bad).unwrap_err();
        assert_eq!(field_of(&e), *field, "{e}");
        assert!(e.to_string().contains(needle) && e.to_string().starts_with("bad.ron"), "{e}");
    }
}

const ROW_2: &str = "(phi_deg: -90.0, dead_band_deg: 20.0, torque_lb_in: [7.0, 35.0, 80.0, 1000.0]),";
const ROW_2_TORQUE: &str = "[7.0, 35.0, 80.0, 1000.0]";
const ROW_4_TORQUE: &str = "[0.0, 15.0, 60.0, 1000.0]";
const RS_FLEXURE: &str = "flexure: (torque_function: 8)";

#[test]
fn row_counts_other_than_n_phi_and_n_theta_are_rejected() {
    assert_edits_invalid(&[
        BadEdit {
            from: ROW_2,
            to: "",
            field: "torque_functions[0].rows",
            needle: "7 rows, expected n_phi = 8",
        },
        BadEdit {
            from: "n_phi: 8,",
            to: "n_phi: 9,",
            field: "torque_functions[0].rows",
            needle: "8 rows, expected n_phi = 9",
        },
        BadEdit {
            from: ROW_2_TORQUE,
            to: "[7.0, 35.0, 80.0]",
            field: "torque_functions[0].rows[2].torque_lb_in",
            needle: "expected n_theta - 1 = 4",
        },
        BadEdit {
            from: "n_theta: 5,",
            to: "n_theta: 4,",
            field: "torque_functions[0].rows[0].torque_lb_in",
            needle: "expected n_theta - 1 = 3 (theta = 60, 120, 180 deg)",
        },
    ]);
}

#[test]
fn non_finite_values_are_rejected() {
    assert_edits_invalid(&[
        BadEdit {
            from: ROW_2_TORQUE,
            to: "[7.0, NaN, 80.0, 1000.0]",
            field: "torque_functions[0].rows[2].torque_lb_in[1]",
            needle: "finite",
        },
        BadEdit {
            from: "dead_band_deg: 20.0",
            to: "dead_band_deg: inf",
            field: "torque_functions[0].rows[2].dead_band_deg",
            needle: "finite",
        },
    ]);
}

#[test]
fn inconsistent_dead_bands_are_rejected() {
    assert_edits_invalid(&[
        // no node beyond theta0; a negative theta0
        BadEdit {
            from: "dead_band_deg: 20.0",
            to: "dead_band_deg: 180.0",
            field: "torque_functions[0].rows[2].dead_band_deg",
            needle: "no table node beyond",
        },
        BadEdit {
            from: "dead_band_deg: 20.0",
            to: "dead_band_deg: -5.0",
            field: "torque_functions[0].rows[2].dead_band_deg",
            needle: ">= 0",
        },
        // a positive value inside the band (theta0 75 covers 45 deg); the first node beyond must be > 0
        BadEdit {
            from: ROW_4_TORQUE,
            to: "[2.0, 15.0, 60.0, 1000.0]",
            field: "torque_functions[0].rows[4].torque_lb_in[0]",
            needle: "inside the dead band",
        },
        BadEdit {
            from: ROW_4_TORQUE,
            to: "[0.0, 0.0, 60.0, 1000.0]",
            field: "torque_functions[0].rows[4].torque_lb_in[1]",
            needle: "must be > 0",
        },
    ]);
}

#[test]
fn misplaced_rows_and_unsupported_e7_options_are_rejected() {
    assert_edits_invalid(&[
        BadEdit { from: "phi_deg: -90.0", to: "phi_deg: -80.0", field: "torque_functions[0].rows[2].phi_deg", needle: "azimuth -90 deg" },
        // a negative NTHETA reads each row as theta0 and polynomial coefficients, not torque values
        BadEdit { from: "n_theta: 5,", to: "n_theta: -3,", field: "torque_functions[0].rows[0].torque_lb_in", needle: "polynomial row" },
        BadEdit { from: "n_theta: 5,", to: "n_theta: -1,", field: "torque_functions[0].n_theta", needle: "NTHETA <= -2" },
        BadEdit { from: "d: (0.0, 0.0, 0.0, 0.0, 0.0)", to: "d: (0.0, 0.0, 0.0, 0.0, 16.0)", field: "torque_functions[0].d", needle: "not supported" },
        BadEdit { from: RS_FLEXURE, to: "flexure: (torque_function: 9)", field: "joints[10].resistance.flexure.torque_function", needle: "no torque function with id 9" },
        BadEdit {
            from: RS_FLEXURE,
            to: "flexure: (torque_function: 8, stop_deg: 122.5)",
            field: "joints[10].resistance.flexure.stop_deg",
            needle: "replaces the whole flexure card",
        },
        BadEdit {
            from: "linear_lb_in_per_deg: 25.0,\n                    quadratic_lb_in_per_deg2: 609.23,",
            to: "linear_lb_in_per_deg: 25.0, torque_function: 8,\n                    quadratic_lb_in_per_deg2: 609.23,",
            field: "joints[10].resistance.torsion.torque_function",
            needle: "on torsion are not supported",
        },
    ]);
}

#[test]
fn si_constructor_names_the_offending_row() {
    let bad = |r: Result<FlexureTable, Error>, field: &str| assert_eq!(field_of(&r.unwrap_err()), field);
    bad(FlexureTable::atb(&[0.0, 0.0], &[vec![1.0, 2.0]]), "rows");
    bad(FlexureTable::atb(&[0.0, 0.0], &[vec![1.0, 2.0], vec![1.0]]), "rows[1].torque");
    bad(FlexureTable::atb(&[0.0], &[vec![1.0, f64::NAN]]), "rows[0].torque[1]");
    bad(FlexureTable::from_nodes(&[]), "rows");
    bad(FlexureTable::from_nodes(&[vec![1.0]]), "rows[0]");
    bad(FlexureTable::from_nodes(&[vec![1.0, 2.0], vec![f64::INFINITY, 0.0]]), "rows[1][0]");
}

// ---------- polynomial rows (NTHETA < 0) and pin joints: human.lin

/// human.lin lines 281-282 (function 8, RIGHT ELBOW JOINT, NTHETA -5, NPHI 2): theta0 [deg] and
/// c1..c4 [lb in / rad^n] at phi = -180 and 0 deg.
const ELBOW: [(f64, [f64; 4]); 2] =
    [(30.0, [90.307, 271.48, 218.8, 45.722]), (34.0, [60.391, 131.69, 19.235, -44.791])];

fn elbow() -> FlexureFunction {
    let theta0: Vec<f64> = ELBOW.iter().map(|r| r.0 * DEG).collect();
    let c: Vec<Vec<f64>> = ELBOW.iter().map(|r| r.1.iter().map(|v| v * LBF_IN).collect()).collect();
    FlexureFunction::Polynomials(FlexurePolynomials::new(&theta0, &c).unwrap())
}

/// The polynomial of row `i` by hand [lb in] at `theta_deg`.
fn elbow_row_lb_in(i: usize, theta_deg: f64) -> f64 {
    let x = (theta_deg - ELBOW[i].0) * DEG;
    if x < 0.0 {
        return 0.0;
    }
    ELBOW[i].1.iter().enumerate().map(|(n, c)| c * x.powi(n as i32 + 1)).sum::<f64>().max(0.0)
}

#[test]
fn polynomial_rows_are_sums_of_powers_of_theta_minus_theta0() {
    let f = elbow();
    for theta in [0.0, 29.9, 30.0, 31.0, 45.0, 90.0, 150.0] {
        close(f.magnitude(theta * DEG, -PI) / LBF_IN, elbow_row_lb_in(0, theta), 1e-9);
        close(f.magnitude(theta * DEG, 0.0) / LBF_IN, elbow_row_lb_in(1, theta), 1e-9);
    }
    // below theta0 nothing; at 60 deg in row 0: x = 30 deg = 0.5236 rad
    assert_eq!(f.magnitude(29.0 * DEG, -PI), 0.0);
    let x = 30.0 * DEG;
    close(
        f.magnitude(60.0 * DEG, -PI) / LBF_IN,
        90.307 * x + 271.48 * x * x + 218.8 * x.powi(3) + 45.722 * x.powi(4),
        1e-9,
    );
    // halfway in phi (-90 deg): the mean of the two rows
    let mean = 0.5 * (elbow_row_lb_in(0, 80.0) + elbow_row_lb_in(1, 80.0));
    close(f.magnitude(80.0 * DEG, -PI / 2.0) / LBF_IN, mean, 1e-9);
}

#[test]
fn a_pin_joint_function_restores_with_the_row_of_its_bending_side() {
    let j = ResistanceLaw {
        kind: ElasticLaw::PinTable { axis: Vector3::y_axis(), flexure: elbow() },
        damping: no_damping(),
    };
    let parent = UnitQuaternion::from_euler_angles(0.2, -0.4, 0.9);
    for alpha_deg in [70.0_f64, -70.0, 100.0, -20.0] {
        let child = parent * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), alpha_deg * DEG);
        let t = j.torque(&motion(parent, child));
        // ATB: flexure theta = |alpha|, azimuth 0 (z_child towards +x) for alpha > 0, -180 below
        let want = elbow_row_lb_in(if alpha_deg > 0.0 { 1 } else { 0 }, alpha_deg.abs()) * LBF_IN;
        let axis_world = parent * Vector3::y();
        close(t.torque_on_child.dot(&axis_world), -alpha_deg.signum() * want, 1e-9);
        close((t.torque_on_child - t.torque_on_child.dot(&axis_world) * axis_world).norm(), 0.0, 1e-9);
        close(t.flexure, alpha_deg * DEG, 1e-12);
    }
}

#[test]
fn human_lin_shoulder_polynomials_read_in_si() {
    let deck = egress::atb::deck::Deck::read(std::path::Path::new("validation/atb/decks/human.lin")).unwrap();
    let imported = egress::atb::import::import(&deck, None).unwrap();
    let text = ron::ser::to_string(&imported.occupant).unwrap();
    let occ = load_occupant_str("human occupant", &text).unwrap();
    let rs = occ.torque_functions.iter().find(|f| f.id == 1).expect("function 1, RIGHT SHOULDER JOINT");
    // line 221: row phi = -180: theta0 60.071 deg, c = 233.65, 212.39, 12.037 lb in / rad^n
    let x = 0.5;
    let want = (233.65 * x + 212.39 * x * x + 12.037 * x * x * x) * LBF_IN;
    close(rs.table.magnitude(60.071 * DEG + x, -PI), want, 1e-9);
    assert_eq!(rs.table.magnitude(60.0 * DEG, -PI), 0.0);
}
