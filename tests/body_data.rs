//! Occupant and seat data: the built-in RON files against independent numbers, and bad input rejected cleanly.

use egress::forces::belt::PointFriction;
use egress::model::body::EjectionConfig;
use egress::model::body::Quantity;
use egress::model::load::{
    builtin_occupant, builtin_seat, load_occupant, load_occupant_str, load_seat_str, BUILTIN_OCCUPANTS,
    BUILTIN_SEATS,
};
use egress::spec::choice::JointKind;
use egress::spec::choice::PlaneOwner;
use egress::spec::pulse::Pulse;
use egress::spec::seat::ContactLaw;
use egress::units::{DEG, FOOT, G, INCH, LBF, LBF_IN, LB_MASS};
use egress::Error;

fn weight_lb(mass_kg: f64) -> f64 {
    mass_kg / LB_MASS
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Built-in occupant `name` weighs `expected_lb` within `tol_lb`.
fn assert_total_lb(name: &str, expected_lb: f64, tol_lb: f64) {
    let w = weight_lb(builtin_occupant(name).unwrap().total_mass_kg());
    assert!(close(w, expected_lb, tol_lb), "{name}: total {w} lb, expected {expected_lb}");
}

// ---------- masses and counts against NOTES.md §2 / ANTHROPOMETRY.md §1.3, §2

#[test]
fn gebod_50m_total_weight_is_173_6_lb() {
    assert_total_lb("gebod-50m", 173.6, 0.1);
}

#[test]
fn gebod_50m_segment_weights_match_notes() {
    // NOTES.md §2: LT 24.87, CT 5.10, UT 52.87, N 2.26, H 9.29, UL 21.03, LL 8.23, F 2.06, UA 4.21, LA 4.05 lb.
    let expected = [
        ("LT", 24.87),
        ("CT", 5.10),
        ("UT", 52.87),
        ("N", 2.26),
        ("H", 9.29),
        ("RUL", 21.03),
        ("RLL", 8.23),
        ("RF", 2.06),
        ("LUL", 21.03),
        ("LLL", 8.23),
        ("LF", 2.06),
        ("RUA", 4.21),
        ("RLA", 4.05),
        ("LUA", 4.21),
        ("LLA", 4.05),
    ];
    let o = builtin_occupant("gebod-50m").unwrap();
    assert_eq!(o.segments.len(), expected.len());
    for (name, w) in expected {
        let s = &o.segments[o.segment_index(name).unwrap()];
        assert!(close(weight_lb(s.mass_kg), w, 1e-9), "{name}: {} lb, expected {w}", weight_lb(s.mass_kg));
    }
}

#[test]
fn gebod_50m_lt_inertia_converts_to_si() {
    // Deck LT Ixx 0.9202 lb s^2 in; 1 lb s^2 in = 0.112985 kg m^2 (ANTHROPOMETRY.md preamble) -> 0.10397 kg m^2.
    let o = builtin_occupant("gebod-50m").unwrap();
    let lt = &o.segments[0];
    assert!(close(lt.principal_moments_kg_m2.x, 0.9202 * 0.112985, 1e-5), "{}", lt.principal_moments_kg_m2.x);
    assert!(
        close(lt.inertia_kg_m2[(0, 0)], lt.principal_moments_kg_m2.x, 1e-12),
        "LT principal axes = segment axes"
    );
}

#[test]
fn atb_95m_total_weight_is_208_8_lb() {
    assert_total_lb("atb-95m", 208.8, 0.05);
}

#[test]
fn hybrid3_50m_total_weight_is_167_9_lb() {
    // ANTHROPOMETRY.md §2.4: 167.9 lb (GEBOD sitting HIII, hands lumped into the forearms keep the total).
    assert_total_lb("hybrid3-50m", 167.9, 0.05);
}

#[test]
fn aces2_seat_weight_is_154_25_lb() {
    let s = builtin_seat("aces2").unwrap();
    assert!(close(weight_lb(s.body.mass_kg), 154.25, 1e-9));
}

#[test]
fn every_occupant_has_15_segments_and_14_joints() {
    for name in BUILTIN_OCCUPANTS {
        let o = builtin_occupant(name).unwrap();
        assert_eq!((o.segments.len(), o.joints.len()), (15, 14), "{name}");
        assert_eq!(o.segments[o.root].name, "LT", "{name}");
    }
}

#[test]
fn ejection_configuration_has_16_segments_and_15_joints() {
    for occ in BUILTIN_OCCUPANTS {
        for seat in BUILTIN_SEATS {
            let c = EjectionConfig::new(builtin_occupant(occ).unwrap(), builtin_seat(seat).unwrap()).unwrap();
            assert_eq!((c.segment_count(), c.joint_count()), (16, 15), "{occ} in {seat}");
        }
    }
}

#[test]
fn every_builtin_loads_and_validates() {
    for name in BUILTIN_OCCUPANTS {
        builtin_occupant(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    for name in BUILTIN_SEATS {
        builtin_seat(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn occupant_files_on_disk_match_builtins() {
    let o = load_occupant(concat!(env!("CARGO_MANIFEST_DIR"), "/occupants/gebod-50m.ron")).unwrap();
    assert_eq!(o.total_mass_kg(), builtin_occupant("gebod-50m").unwrap().total_mass_kg());
}

#[test]
fn unknown_builtin_is_an_input_error() {
    assert!(matches!(builtin_occupant("nobody"), Err(Error::Input { .. })));
    assert!(matches!(builtin_seat("nothing"), Err(Error::Input { .. })));
}

// ---------- decoded deck values against hand computation

#[test]
fn knee_is_a_pin_about_the_lateral_axis() {
    let o = builtin_occupant("gebod-50m").unwrap();
    let rk = o.joints.iter().find(|j| j.name == "RK").unwrap();
    assert_eq!(rk.kind, JointKind::Pin, "RK");
    assert!((rk.pin_axis_in_parent().into_inner() - nalgebra::Vector3::y()).norm() < 1e-12);
    // GEBOD B.4 knee: quadratic 1.8 in lb / deg^2 -> 1.8 * LBF_IN / DEG^2 N m / rad^2; stop 60 deg.
    let f = &rk.resistance.flexure;
    assert!(close(f.quadratic_n_m_per_rad2, 1.8 * LBF_IN / (DEG * DEG), 1e-9));
    assert!(close(f.stop_rad, 60.0 * DEG, 1e-12));
    assert!(rk.resistance.torsion.is_none());
}

#[test]
fn atb_95m_shoulders_name_joint_torque_function_8() {
    let o = builtin_occupant("atb-95m").unwrap();
    let rs = o.joints.iter().find(|j| j.name == "RS").unwrap();
    let k = rs.resistance.flexure.torque_function.unwrap();
    assert_eq!(o.torque_functions[k].id, 8);
    let egress::forces::joint_function::FlexureFunction::Table(t) = &o.torque_functions[k].table else {
        panic!("function 8 is a table")
    };
    assert_eq!((t.n_theta(), t.n_phi()), (5, 8));
}

#[test]
fn atb_95m_pelvis_sits_on_the_aces2_cushion_and_back() {
    // Hand computation: G.2 LT at (14.381, 0, -13.91) in, seat origin (10, 0, -10) in pitched 13 deg:
    // seat-frame x = 4.381 cos13 + 3.91 sin13 = 5.149 in, z = 4.381 sin13 - 3.91 cos13 = -2.824 in.
    let o = builtin_occupant("atb-95m").unwrap();
    let p = o.posture.root_position_m / INCH;
    assert!(close(p.x, 5.149, 0.002) && close(p.y, 0.0, 1e-12) && close(p.z, -2.824, 0.002), "{p:?}");
    // LT pitch 12.9 deg inertial -> -0.1 deg in the 13 deg seat frame.
    let (_, pitch, _) = o.posture.orientations[0].euler_angles();
    assert!(close(pitch / DEG, -0.1, 1e-9));
}

#[test]
fn aces2_seat_pan_normal_points_up_at_7_deg() {
    // ANTHROPOMETRY.md §4.1: the seat-pan points give 7.0 deg (atan(2.207 / 17.98) = 7.00 deg) in the seat frame.
    let s = builtin_seat("aces2").unwrap();
    let pan = s.planes.iter().find(|p| p.id == 1).unwrap();
    assert_eq!(pan.owner, PlaneOwner::Seat);
    let tilt = (-pan.normal.z).acos() / DEG;
    assert!(
        pan.normal.z < 0.0 && close(tilt, (2.207f64 / 17.98).atan() / DEG, 1e-9) && close(tilt, 7.0, 0.01)
    );
    let back = s.planes.iter().find(|p| p.id == 2).unwrap();
    assert!((back.normal.into_inner() - nalgebra::Vector3::x()).norm() < 1e-12, "back normal faces forward");
    assert_eq!(s.planes.iter().find(|p| p.id == 3).unwrap().owner, PlaneOwner::Aircraft);
}

#[test]
fn aces2_functions_decode() {
    let s = builtin_seat("aces2").unwrap();
    let f = |id: u32| s.functions.iter().find(|f| f.id == id).unwrap();
    // "RESTRAINT BELT": F = 25000 x strain lb.
    let belt = f(10);
    assert_eq!((belt.x, belt.y), (Quantity::Strain, Quantity::Force));
    assert!(close(belt.form.eval(0.1), 2500.0 * LBF, 1e-6));
    // "SEAT CUSHION": 2 in -> 200 lb; held at 2000 lb beyond 4 in.
    let cushion = f(1);
    assert!(close(cushion.form.eval(2.0 * INCH), 200.0 * LBF, 1e-9));
    assert!(close(cushion.form.eval(1.5 * INCH), 130.0 * LBF, 1e-9));
    assert!(close(cushion.form.eval(9.0 * INCH), 2000.0 * LBF, 1e-9));
    // "BELT FRICTION" (18): 0.99 along, 0.2 across.
    assert!(close(f(18).form.eval(0.0), 0.99, 1e-12) && close(f(18).d4, 0.2, 1e-12));
    // Seat-pan contact of LT: rate dependent, STIFF SURFACES + C=900 x RATE OF DEFLEC. (card F.1.B line 478).
    let c = &s.plane_contacts[0];
    assert_eq!(c.segment, "LT");
    match c.law {
        ContactLaw::RateDependent { f1, f2, f3, f4 } => {
            assert_eq!((s.functions[f1].id, s.functions[f2].id, s.functions[f3].id, f4), (13, 20, 21, None))
        }
        ref l => panic!("{l:?}"),
    }
    assert_eq!((s.plane_contacts.len(), s.segment_contacts.len()), (31, 25));
}

#[test]
fn aces2_harness_is_three_belts_of_9_18_18_points() {
    let s = builtin_seat("aces2").unwrap();
    let h = s.harness.as_ref().unwrap();
    let n: Vec<usize> = h.belts.iter().map(|b| b.points.len()).collect();
    assert_eq!(n, [9, 18, 18]);
    let anchor = &h.belts[0].points[0];
    assert!(anchor.segment == "SEAT" && anchor.friction == PointFriction::Locked);
    assert!((anchor.location_m / INCH - nalgebra::Vector3::new(2.9906, -8.0, 0.3825)).norm() < 1e-9);
    assert!(close(s.functions[h.belts[1].force_strain].form.eval(0.01), 250.0 * LBF, 1e-6));
}

#[test]
fn aces2_pulse_table_has_91_rows_upward_positive_deck_z() {
    let s = builtin_seat("aces2").unwrap();
    let Pulse::Table(t) = &s.pulse else { panic!("table expected") };
    assert_eq!(t.t_s.len(), 91);
    assert!(close(t.t_s[90], 0.9, 1e-12));
    // Deck row t = 0.10: z 8.6669998 g deceleration -> seat accelerates upward (-z in the seat frame).
    assert!(close(t.accel_mps2(0.10).z, -8.6669998 * G, 1e-9));
    // Midway between t = 0.10 (8.667) and 0.11 (9.040): linear interpolation.
    assert!(close(t.accel_mps2(0.105).z, -0.5 * (8.6669998 + 9.04) * G, 1e-9));
    assert!(close(t.accel_mps2(5.0).z, -(-5.5209999) * G, 1e-9), "held at the last row");
}

#[test]
fn tower_pulse_matches_table1_test_4467() {
    // D'Aulerio Table 1, test 4467: peak 15.8 g, thrust end 0.184 s, max seat velocity 39.58 ft/s.
    let s = builtin_seat("tower").unwrap();
    let Pulse::Parametric(p) = &s.pulse else { panic!("parametric expected") };
    assert!(close(p.accel_mps2(0.065) / G, 15.8, 1e-9));
    assert!(close(p.thrust_end_s, 0.184, 1e-12));
    let v_fts = p.delta_v_mps() / FOOT;
    assert!(close(v_fts, 39.58, 0.05 * 39.58), "max velocity {v_fts} ft/s");
    // Independent: the exact integral of the trapezoidal shape against a fine Riemann sum.
    let dt = 1e-6;
    let sum: f64 = (0..300_000).map(|k| p.accel_mps2((k as f64 + 0.5) * dt) * dt).sum();
    assert!(close(sum, p.delta_v_mps(), 1e-6));
    assert_eq!(p.accel_mps2(-0.01), 0.0);
    assert_eq!(p.accel_mps2(0.2), 0.0);
}

fn tower_with_pulse(peak_g: f64, thrust_end_s: f64) -> Result<egress::model::body::Seat, Error> {
    let text = include_str!("../seats/tower.ron")
        .replace("peak_g: 15.8,", &format!("peak_g: {peak_g:?},"))
        .replace("thrust_end_s: 0.184,", &format!("thrust_end_s: {thrust_end_s:?},"));
    load_seat_str("tower-variant", &text)
}

#[test]
fn parametric_pulse_covers_table1_range() {
    // Table 1: peak 10-20 g, thrust end 0.16-0.24 s.
    for peak in [10.0, 20.0] {
        for end in [0.16, 0.24] {
            let s = tower_with_pulse(peak, end).unwrap();
            let Pulse::Parametric(p) = &s.pulse else { unreachable!() };
            assert!(close(p.peak_mps2 / G, peak, 1e-12) && close(p.thrust_end_s, end, 1e-12));
        }
    }
    // Thrust ending before the peak phase is over is rejected.
    assert!(
        matches!(tower_with_pulse(15.0, 0.05), Err(Error::Invalid { ref field, .. }) if field == "pulse.thrust_end_s")
    );
}

// ---------- whole-body C.G.

const TWO: &str = r#"(
    name: "two-link",
    source: "test",
    segments: [
        (name: "LT", mass_kg: 1.0, principal_moments_kg_m2: (0.1, 0.1, 0.1),
         ellipsoid: (semi_axes_m: (0.1, 0.1, 0.1), centre_m: (0.0, 0.0, 0.0))),
        (name: "CT", mass_kg: 3.0, principal_moments_kg_m2: (0.1, 0.1, 0.1),
         ellipsoid: (semi_axes_m: (0.1, 0.1, 0.1), centre_m: (0.0, 0.0, 0.0))),
    ],
    joints: [
        (name: "P", parent: "LT", child: "CT", kind: Ball,
         location_in_parent_m: (0.0, 0.0, -1.0), location_in_child_m: (0.0, 0.0, 1.0),
         resistance: (flexure: (energy_dissipation: 0.7, stop_deg: 20.0), torsion: None,
                      viscous_n_m_s_per_rad: 0.1, coulomb_full_speed_rad_s: 0.5)),
    ],
    posture: (frame: Seat, root_position_m: (0.0, 0.0, 0.0), orientations: [
        (segment: "LT", yaw_pitch_roll_deg: (0.0, 0.0, 0.0)),
        (segment: "CT", yaw_pitch_roll_deg: (0.0, CT_PITCH, 0.0)),
    ]),
)"#;

fn two(pitch_deg: f64) -> String {
    TWO.replace("CT_PITCH", &format!("{pitch_deg:?}"))
}

#[test]
fn cg_of_a_two_link_chain_by_hand() {
    // CT C.G. = LT + (0,0,-1) - R_ct (0,0,1): upright (0,0,-2) -> C.G. (0,0,-1.5);
    // CT pitched 90 deg (z -> +x): CT at (-1,0,-1) -> C.G. 3/4 (-1,0,-1).
    let o = load_occupant_str("two", &two(0.0)).unwrap();
    assert!((o.cg_in_seat_frame(&o.posture) - nalgebra::Vector3::new(0.0, 0.0, -1.5)).norm() < 1e-12);
    let o = load_occupant_str("two", &two(90.0)).unwrap();
    assert!((o.cg_in_seat_frame(&o.posture) - nalgebra::Vector3::new(-0.75, 0.0, -0.75)).norm() < 1e-12);
}

#[test]
fn seated_cg_of_the_builtins_lies_above_the_pan_in_front_of_the_back() {
    for name in BUILTIN_OCCUPANTS {
        let o = builtin_occupant(name).unwrap();
        let cg = o.cg_in_seat_frame(&o.posture) / INCH;
        println!(
            "{name}: total {:.2} lb, seated C.G. in seat frame ({:.2}, {:.2}, {:.2}) in",
            weight_lb(o.total_mass_kg()),
            cg.x,
            cg.y,
            cg.z
        );
        assert!(cg.x > 0.0 && cg.x < 18.0, "{name}: x {}", cg.x);
        assert!(cg.y.abs() < 1e-9, "{name}: symmetric, y {}", cg.y);
        assert!(cg.z < 0.0 && cg.z > -20.0, "{name}: z {}", cg.z);
    }
}

// ---------- bad input: each is an error, never a panic

fn field_of(e: &Error) -> String {
    match e {
        Error::Invalid { field, .. } => field.clone(),
        other => panic!("expected Error::Invalid, got {other}"),
    }
}

/// Editing `from` into `to` in the built-in seat file `original` must make validation fail at a field starting
/// with `field`.
fn assert_seat_edit_invalid(original: &str, from: &str, to: &str, field: &str) {
    let bad = original.replacen(from, to, 1);
    assert!(bad != original, "`{from}` is in the file");
    let e = load_seat_str("bad-seat.ron", &bad).unwrap_err();
    assert!(field_of(&e).starts_with(field), "{e}");
}

/// The occupant `text` must fail validation at `field` with a message containing `needle`.
fn assert_occupant_invalid(text: &str, field: &str, needle: &str) {
    let e = load_occupant_str("bad.ron", text).unwrap_err();
    assert_eq!(field_of(&e), field, "{e}");
    assert!(e.to_string().contains(needle), "{e}");
}

#[test]
fn ron_syntax_error_gives_line_and_column() {
    let bad = two(0.0).replace("name: \"two-link\",", "name: \"two-link\"\n    source \"test\",");
    match load_occupant_str("bad.ron", &bad) {
        Err(Error::Input { file, line: Some(l), column: Some(c), .. }) => {
            assert_eq!(file, "bad.ron");
            assert_eq!(l, 3, "line of `source`");
            assert!(c >= 1);
        }
        other => panic!("expected a positioned input error, got {other:?}"),
    }
}

#[test]
fn unknown_field_is_rejected_with_its_position() {
    let bad = two(0.0).replace("mass_kg: 3.0,", "mass_kg: 3.0, colour: 1,");
    let e = load_occupant_str("bad.ron", &bad).unwrap_err();
    assert!(matches!(e, Error::Input { line: Some(7), .. }), "{e}");
    assert!(e.to_string().contains("colour"), "{e}");
}

#[test]
fn negative_mass_is_rejected() {
    assert_occupant_invalid(&two(0.0).replace("mass_kg: 3.0", "mass_kg: -2.0"), "segments[1].mass_kg", "> 0");
}

#[test]
fn mass_and_weight_together_are_rejected() {
    let text = two(0.0).replace("mass_kg: 3.0", "mass_kg: 3.0, weight_lb: 6.6");
    assert_occupant_invalid(&text, "segments[1].weight_lb", "not both");
}

#[test]
fn inertia_violating_the_triangle_inequality_is_rejected() {
    let bad = two(0.0).replacen(
        "principal_moments_kg_m2: (0.1, 0.1, 0.1)",
        "principal_moments_kg_m2: (0.5, 0.1, 0.1)",
        1,
    );
    assert_occupant_invalid(&bad, "segments[0].principal_moments_kg_m2", "triangle");
}

#[test]
fn joint_naming_a_missing_segment_is_rejected() {
    assert_occupant_invalid(&two(0.0).replace("child: \"CT\"", "child: \"XX\""), "joints[0].child", "XX");
}

#[test]
fn joint_cycle_is_rejected() {
    // LT, CT, UT with joints CT -> UT and UT -> CT: each non-root has one parent, but LT reaches neither.
    let three = two(0.0)
        .replace(
            "    ],\n    joints: [",
            "        (name: \"UT\", mass_kg: 1.0, principal_moments_kg_m2: (0.1, 0.1, 0.1),\n         ellipsoid: (semi_axes_m: (0.1, 0.1, 0.1), centre_m: (0.0, 0.0, 0.0))),\n    ],\n    joints: [",
        )
        .replace("parent: \"LT\", child: \"CT\"", "parent: \"UT\", child: \"CT\"")
        .replace("        (segment: \"CT\"", "        (segment: \"UT\", yaw_pitch_roll_deg: (0.0, 0.0, 0.0)),\n        (segment: \"CT\"");
    let with_back = three.replace(
        "    ],\n    posture:",
        "        (name: \"W\", parent: \"CT\", child: \"UT\", kind: Ball,\n         location_in_parent_m: (0.0, 0.0, -1.0), location_in_child_m: (0.0, 0.0, 1.0),\n         resistance: (flexure: (energy_dissipation: 0.7, stop_deg: 20.0), torsion: None,\n                      viscous_n_m_s_per_rad: 0.1, coulomb_full_speed_rad_s: 0.5)),\n    ],\n    posture:",
    );
    assert_occupant_invalid(&with_back, "joints", "cycle");
}

#[test]
fn segment_without_a_joint_is_rejected() {
    let bad = two(0.0).replace("parent: \"LT\", child: \"CT\"", "parent: \"CT\", child: \"LT\"");
    assert_occupant_invalid(&bad, "joints[0].child", "root");
}

#[test]
fn non_increasing_pulse_table_is_rejected() {
    let text = include_str!("../seats/aces2.ron");
    assert_seat_edit_invalid(text, "(0.02, 0.77999997,", "(0.01, 0.77999997,", "pulse.rows_s_g_deg_s2[2]");
    let e = load_seat_str("bad-seat.ron", &text.replacen("(0.02, 0.77999997,", "(0.01, 0.77999997,", 1))
        .unwrap_err();
    assert!(e.to_string().contains("increase strictly"), "{e}");
}

#[test]
fn seat_contact_naming_a_missing_function_is_rejected() {
    let text = include_str!("../seats/tower.ron");
    assert_seat_edit_invalid(
        text,
        "law: Classic(force: 1,",
        "law: Classic(force: 99,",
        "plane_contacts[0].law.force",
    );
}

#[test]
fn belt_point_on_an_unknown_segment_is_rejected() {
    let text = include_str!("../seats/tower.ron");
    assert_seat_edit_invalid(
        text,
        "(segment: \"LT\", surface: Ellipsoid, friction: Function(16)",
        "(segment: \"PELVIS\", surface: Ellipsoid, friction: Function(16)",
        "harness.belts[0].points[",
    );
}

#[test]
fn seat_naming_a_segment_the_occupant_lacks_is_rejected() {
    // The two-link test occupant has LT and CT only; the ACES II harness runs over UT.
    let o = load_occupant_str("two", &two(0.0)).unwrap();
    let e = EjectionConfig::new(o, builtin_seat("aces2").unwrap()).unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }) && e.to_string().contains("does not have"), "{e}");
}

#[test]
fn zero_ellipsoid_semi_axis_is_rejected() {
    let bad = two(0.0).replacen("semi_axes_m: (0.1, 0.1, 0.1)", "semi_axes_m: (0.1, 0.0, 0.1)", 1);
    assert_occupant_invalid(&bad, "segments[0].ellipsoid.semi_axes_m", "> 0");
}

#[test]
fn collinear_plane_points_are_rejected() {
    let text = include_str!("../seats/tower.ron");
    assert_seat_edit_invalid(text, "(17.98, 8.0, 2.207)", "(0.0, 4.0, 0.0)", "planes[0].points_in");
}

#[test]
fn contact_ellipsoid_of_another_segment_is_rejected() {
    // Ellipsoid 20 is the deck's second CT ellipsoid (card D.5 line 360); giving it to LT is an error.
    let text = include_str!("../seats/aces2.ron");
    let from = "(segment_a: \"CT\", ellipsoid_a: Some(20),";
    assert_seat_edit_invalid(text, from, "(segment_a: \"LT\", ellipsoid_a: Some(20),", "segment_contacts[");
}
