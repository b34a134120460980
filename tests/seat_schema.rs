//! Issue 12 items 4 and 7, acceptance 4: the `--set` key registry (one definition, the README's
//! table rendered from it), the seat schema's plane roles, `seat check`'s function use, the
//! first-class seat parameters and a seat with a 5 deg steeper back that runs.

use egress::forces::contact::ContactState;
use egress::model::load::builtin_seat;
use egress::model::role::plane_roles;
use egress::model::seat_params::seat_geometry;
use egress::model::seat_report::seat_report;
use egress::outputs::simulate::simulate;
use egress::scenario::build::build;
use egress::spec::choice::PlaneRole;
use egress::spec::keys::{markdown_table, KEYS};
use egress::spec::scenario::ScenarioSpec;
use egress::units::{INCH, LBF};

fn aces2() -> ScenarioSpec {
    ScenarioSpec::default_for("gebod-50m", "aces2")
}

#[test]
fn readme_key_table_is_the_registry() {
    let readme = std::fs::read_to_string("README.md").unwrap();
    let table = markdown_table();
    assert!(
        readme.contains(&table),
        "README.md's --set table differs from the registry; paste this:\n{table}"
    );
    // every key once
    let mut names: Vec<&str> = KEYS.iter().map(|k| k.name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), KEYS.len(), "a key is defined twice");
}

#[test]
fn every_key_applies_its_example_and_changes_the_scenario() {
    for k in KEYS {
        let name = k.name.replace("<SEGMENT>", "H");
        let mut s = aces2();
        s.set(&format!("{name}={}", k.example)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_ne!(s, aces2(), "{name}={} left the scenario unchanged", k.example);
        // and a bad value is refused naming the key
        let e = aces2().set(&format!("{name}=?")).unwrap_err().to_string();
        assert!(e.contains(&name), "{name}: {e}");
    }
    let e = aces2().set("no_such_key=1").unwrap_err().to_string();
    assert!(e.contains("unknown key") && e.contains("back_angle_deg"), "{e}");
    let mut s = aces2();
    s.set("belt_slack_in=2").unwrap();
    assert_eq!(s.belt_slack_m, Some(2.0 * INCH));
    s.set("pitch.H_deg=10").unwrap();
    assert_eq!(s.pitch_deg.get("H"), Some(&10.0));
}

#[test]
fn aces2_roles_are_what_the_deck_titles_say() {
    let seat = builtin_seat("aces2").unwrap();
    let roles = plane_roles(&seat);
    for (p, r) in seat.planes.iter().zip(&roles) {
        let t = p.name.to_uppercase();
        let want = if t.starts_with("SEAT.") {
            PlaneRole::Cushion
        } else if t.starts_with("BACK PANEL") {
            PlaneRole::Back
        } else if t.starts_with("HEAD PAD") {
            PlaneRole::HeadPad
        } else if t.contains("SIDE") {
            PlaneRole::Side
        } else if t.starts_with("SEAT FRONT") {
            PlaneRole::Front
        } else if t.starts_with("FLOOR") || t.starts_with("RUDDER") {
            PlaneRole::Floor
        } else {
            PlaneRole::Other
        };
        assert_eq!(r.role, want, "plane {} \"{}\"", p.id, p.name);
        assert!(!r.given, "aces2.ron gives no roles (it must stay equal to ATB's deck)");
    }
    // the titles also give the angles: "BACK PANEL. 13 DEGR", "SEAT. 6 DEGREE OFF H"
    let g = seat_geometry(&seat, "aces2").unwrap();
    assert!((g.back_angle_deg - 13.0).abs() < 0.05, "back {}", g.back_angle_deg);
    assert!((g.pan_angle_deg - 6.0).abs() < 0.05, "pan {}", g.pan_angle_deg);
    // the hinge is the seat reference point (the back plane x = 0 meets the pan through the origin)
    assert!(g.hinge_m.norm() < 1e-9, "hinge {:?}", g.hinge_m);
}

#[test]
fn a_role_given_in_the_file_wins() {
    let text = std::fs::read_to_string("seats/tower.ron").unwrap().replacen(
        "owner: Seat, points_in: ((0.0, 9.0, -40.0)",
        "owner: Seat, role: Some(Other), points_in: ((0.0, 9.0, -40.0)",
        1,
    );
    let seat = egress::model::load::load_seat_str("tower-edited", &text).unwrap();
    let r = plane_roles(&seat);
    assert_eq!((r[1].role, r[1].given), (PlaneRole::Other, true));
    // with no back plane left the back angle cannot be set: a clear error, not a guess
    let e = seat_geometry(&seat, "tower-edited").unwrap_err().to_string();
    assert!(e.contains("tower-edited") && e.contains("Back"), "{e}");
}

#[test]
fn seat_check_lists_the_function_use_of_aces2() {
    let seat = builtin_seat("aces2").unwrap();
    let rep = seat_report(&seat, "aces2");
    // card F.1.B lines 478-480: the pan (plane 1) contacts LT, RUL, LUL with F1 = 13
    let pan: Vec<_> = rep.contacts.iter().filter(|c| c.plane == 1).collect();
    assert_eq!(pan.len(), 3);
    assert!(pan.iter().all(|c| c.role == "cushion" && c.force_function.starts_with("13 \"STIFF SURFACES\"")));
    // "SEAT CUSHION" (function 1) is used by no contact
    let f1 = rep.functions.iter().find(|f| f.id == 1).unwrap();
    assert_eq!(f1.name, "SEAT CUSHION");
    assert!(f1.used_by.is_empty());
    assert!(rep.findings.iter().any(|f| f.contains("\"SEAT CUSHION\" is used by no contact")));
    // function 13 on planes 1, 2, 3, 4, 8, 9, 11 (F.1.B lines 478-498): the pan and six others
    let f13 = rep.functions.iter().find(|f| f.id == 13).unwrap();
    assert_eq!(f13.planes, vec![1, 2, 3, 4, 8, 9, 11]);
    assert!(rep.findings.iter().any(|f| f.contains("shared with 6 other planes")), "{:?}", rep.findings);
    // the markdown names every contact
    assert_eq!(rep.markdown().matches("| rate-dependent |").count(), seat.plane_contacts.len());
}

#[test]
fn a_5_deg_steeper_back_turns_the_back_about_y_and_runs() {
    let base = build(&aces2(), "base").unwrap();
    let mut spec = aces2();
    spec.set("back_angle_deg=8").unwrap();
    let steep = build(&spec, "steeper").unwrap();
    let normal = |sc: &egress::scenario::build::Scenario, name: &str| {
        sc.assembly
            .desc()
            .seat
            .planes
            .iter()
            .find(|p| p.name.starts_with(name))
            .unwrap()
            .plane
            .normal
            .into_inner()
    };
    for plane in ["2 ", "4 ", "14 "] {
        let (n0, n1) = (normal(&base, plane), normal(&steep, plane));
        let angle = n0.angle(&n1).to_degrees();
        assert!((angle - 5.0).abs() < 1e-9, "plane {plane}: turned {angle} deg");
        // about the seat's y axis, and steeper: the back's normal tips down (top forward)
        let axis = n0.cross(&n1).normalize();
        assert!((axis.y.abs() - 1.0).abs() < 1e-12, "plane {plane}: axis {axis:?}");
        assert!(n1.z > 0.0 && axis.y < 0.0, "plane {plane}: {n1:?}");
    }
    // the pan, floor and sides do not move
    for plane in ["1 ", "3 ", "8 "] {
        assert_eq!(normal(&base, plane), normal(&steep, plane), "plane {plane}");
    }
    let g = seat_geometry(&steep.config.seat, "steeper").unwrap();
    assert!((g.back_angle_deg - 8.0).abs() < 1e-9, "{}", g.back_angle_deg);
    // it runs: the settle reaches rest within 12 s (RLA creeps at 6.7 mm/s after 6 s) and the pulse
    // runs to the end
    spec.settle_max_s = 12.0;
    spec.duration_s = 0.2;
    let s = simulate(&spec, "steeper").unwrap();
    assert!(s.settle.reached_rest, "{}", s.settle.verdict);
    assert!(s.cg_disp_m.iter().all(|d| d.is_finite()));
    assert!((s.record.time_s.last().unwrap() - 0.2).abs() < 1e-9);
}

#[test]
fn pan_angle_pulse_scale_anchors_and_belts_are_first_class() {
    let base = build(&aces2(), "base").unwrap();
    let mut spec = aces2();
    for kv in [
        "pan_angle_deg=10",
        "pulse_scale=2",
        "anchor_dz_m=-0.02",
        "anchor_dy_m=0.01",
        "belt_pretension_n=200",
    ] {
        spec.set(kv).unwrap();
    }
    let sc = build(&spec, "what-if").unwrap();
    let g = seat_geometry(&sc.config.seat, "what-if").unwrap();
    assert!((g.pan_angle_deg - 10.0).abs() < 1e-9, "{}", g.pan_angle_deg);
    // the pulse's linear accelerations double (the seat's rail acceleration is linear in them)
    for (a, b) in base.pulse_accel_mps2.iter().zip(&sc.pulse_accel_mps2) {
        assert!((b - 2.0 * a).abs() <= 1e-12 * a.abs().max(1.0), "{a} -> {b}");
    }
    // anchors: 2 cm up, 1 cm outward (sign of y kept)
    let (a0, a1) = (&base.assembly.desc().seat.anchors, &sc.assembly.desc().seat.anchors);
    for (x, y) in a0.iter().zip(a1) {
        let d = y.point - x.point;
        assert!(
            (d.z + 0.02).abs() < 1e-12 && (d.y - 0.01 * x.point.y.signum()).abs() < 1e-12,
            "{}: {d:?}",
            x.name
        );
    }
    // pretension: the initial strain -slack/(L + slack) times the belt law (ATB "RESTRAINT
    // BELT", 25000 lbf per unit strain, seats/aces2.ron function 10) gives 200 N
    for b in &sc.assembly.desc().belts {
        let l: f64 = b.belt.span_lengths_m().iter().sum();
        let r: f64 = b.belt.initial_state().reference_m().iter().sum();
        let t = 25000.0 * LBF * (l / r - 1.0);
        assert!((t - 200.0).abs() < 1e-6, "{}: {t} N", b.name);
    }
    // the belt stiffness scale doubles the law
    let mut stiff = aces2();
    stiff.set("belt_stiffness_scale=2").unwrap();
    let st = build(&stiff, "stiff").unwrap();
    for e in [0.001, 0.01, 0.05] {
        let force = |sc: &egress::scenario::build::Scenario| {
            sc.assembly.desc().belts[0].belt.law.step(&mut ContactState::default(), e, 0.0)
        };
        // 25000 lbf per unit strain, doubled
        assert!((force(&st) - 2.0 * 25000.0 * LBF * e).abs() < 1e-9 * force(&st), "strain {e}");
        assert!((force(&base) - 25000.0 * LBF * e).abs() < 1e-9 * force(&base), "strain {e}");
    }
}

/// `seat check` refuses what `simulate` refuses, naming the seat file, the contact or belt and the
/// function (before: check passed these seats with exit 0, and simulate's message named neither the
/// file nor the contact).
#[test]
fn seat_check_refuses_what_a_run_refuses_naming_file_and_contact() {
    let dir = std::env::temp_dir().join(format!("egress-seat-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tower = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/seats/tower.ron")).unwrap();
    // A one-point table is refused when the file is validated, naming the function (it cannot be a
    // force function); a negative friction constant when the contact using it is built, naming it.
    let cases = [
        (
            "Table([(0.0, 0.0), (1.0, 60.0), (2.0, 200.0), (3.0, 800.0), (4.0, 2000.0)])",
            "Table([(0.0, 0.0)])",
            ["functions[0].form", "`SEAT CUSHION`"],
        ),
        ("form: Constant(0.5), d4: 1.0", "form: Constant(-0.5), d4: 1.0", ["plane_contacts LT", "friction"]),
    ];
    for (k, (from, to, needles)) in cases.iter().enumerate() {
        assert!(tower.contains(from), "seats/tower.ron changed: update this test");
        let file = dir.join(format!("bad{k}.ron"));
        std::fs::write(&file, tower.replacen(from, to, 1)).unwrap();
        for cmd in [
            &["seat", "check", file.to_str().unwrap()][..],
            &["simulate", "--seat", file.to_str().unwrap(), "--out", dir.join("r").to_str().unwrap()],
        ] {
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_egress")).args(cmd).output().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{cmd:?}: {err}");
            for n in [file.to_str().unwrap(), needles[0], needles[1]] {
                assert!(err.contains(n), "{cmd:?}: `{n}` missing in {err}");
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
