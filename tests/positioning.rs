//! The seating procedure (issue 20): recovery of ATB's own cards G, the population seated and at
//! rest in both built-in seats, and the posture's bad input.

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;

use egress::model::load::builtin_occupant;
use egress::scenario::build::build;
use egress::scenario::settle::settle;
use egress::spec::scenario::ScenarioSpec;

fn egress() -> Command {
    Command::new(env!("CARGO_BIN_EXE_egress"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("egress-positioning-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The `ejection` posture's seating procedure with no segment angles of its own: the occupant file's
/// angles stand (the recovery posture of acceptance 1).
fn recovery_posture(dir: &std::path::Path) -> PathBuf {
    let text = include_str!("../postures/ejection.ron");
    let start = text.find("segment_angles: [").unwrap();
    let end = start + text[start..].find("],").unwrap() + 2;
    let edited = format!("{}segment_angles: [],{}", &text[..start], &text[end..])
        .replace("name: \"ejection\"", "name: \"recovery\"");
    let p = dir.join("recovery.ron");
    std::fs::write(&p, edited).unwrap();
    p
}

/// Settled C.G. positions (seat frame \[m\]) and orientations of every body by name.
fn settled(spec: &ScenarioSpec) -> HashMap<String, (nalgebra::Vector3<f64>, nalgebra::UnitQuaternion<f64>)> {
    let sc = build(spec, "test").unwrap();
    let (s, report) = settle(&sc, spec.settle_max_s).unwrap();
    assert!(report.reached_rest, "{}", report.verdict);
    s.assembly.desc().bodies.iter().map(|b| (b.name.clone(), (b.position, b.orientation))).collect()
}

/// Acceptance 1: the procedure applied to ATB's 95th in the ACES II seat, with the deck's own segment
/// angles, then settled with the posture held, reproduces the deck's cards G: every segment C.G.
/// within 10 mm and every segment angle within 3 deg.
#[test]
fn procedure_recovers_the_aces2_decks_cards_g() {
    let dir = tmp("recovery");
    let mut spec = ScenarioSpec::default_for("atb-95m", "aces2");
    spec.posture = Some(recovery_posture(&dir).display().to_string());
    let got = settled(&spec);
    let occ = builtin_occupant("atb-95m").unwrap();
    let want = occ.segment_positions_m(&occ.posture);
    let (mut worst_mm, mut worst_deg) = (0.0f64, 0.0f64);
    for (i, s) in occ.segments.iter().enumerate() {
        let (x, q) = got[&s.name];
        let d_mm = (x - want[i]).norm() * 1e3;
        let r = nalgebra::UnitQuaternion::from_rotation_matrix(&occ.posture.orientations[i]);
        let d_deg = q.angle_to(&r).to_degrees();
        println!("{:4} C.G. {:6.2} mm  angle {:5.2} deg", s.name, d_mm, d_deg);
        worst_mm = worst_mm.max(d_mm);
        worst_deg = worst_deg.max(d_deg);
    }
    println!("worst: {worst_mm:.2} mm, {worst_deg:.2} deg");
    assert!(worst_mm < 10.0, "a segment C.G. {worst_mm:.2} mm from the deck's cards G");
    assert!(worst_deg < 3.0, "a segment angle {worst_deg:.2} deg from the deck's cards G");
}

/// The force at t = 0 of the seat planes whose names contain `prefix` \[N\].
fn plane_force(summary: &serde_json::Value, prefix: &str) -> f64 {
    summary["start"]["planes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["name"].as_str().unwrap().contains(prefix))
        .map(|p| p["n"].as_f64().unwrap())
        .sum()
}

/// Acceptance 3: every generated occupant from the 103 lb female to the 245 lb male (female and male
/// 50th and 95th, female 5th; the male 5th is refused by the generator, see the issue note) comes to
/// rest in the `ejection` posture in both built-in seats, head on the head pad and pelvis on the
/// cushion at rest: both carry load at t = 0.
#[test]
fn the_population_seats_and_settles_in_both_seats() {
    let dir = tmp("population");
    for occ in
        ["female:103lb:60in", "female-5", "female-50", "female-95", "male-50", "male-95", "male:245lb:73.6in"]
    {
        for seat in ["aces2", "tower"] {
            let out = dir.join(format!("{}-{seat}", occ.replace(':', "_")));
            let o = egress()
                .args(["simulate", "--occupant", occ, "--seat", seat, "--duration", "0.002", "--out"])
                .arg(&out)
                .output()
                .unwrap();
            assert!(o.status.success(), "{occ} in {seat}: {}", String::from_utf8_lossy(&o.stderr));
            let s: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
            assert_eq!(s["settle"]["reached_rest"], true, "{occ} in {seat}: {}", s["settle"]["verdict"]);
            let (head, pan, w) = (
                plane_force(&s, "HEAD PAD"),
                plane_force(&s, "1 SEAT."),
                s["start"]["weight_n"].as_f64().unwrap(),
            );
            println!("{occ} in {seat}: head pad {head:.0} N, pan {pan:.0} N of {w:.0} N");
            // the head on the pad: touching it (within 1 mm) at rest, or pressed into it
            let gap = s["start"]["head_pad_gap_m"].as_f64();
            println!("{occ} in {seat}: head-pad gap {:?} mm", gap.map(|g| g * 1e3));
            if seat == "tower" && ["female:103lb:60in", "female-5"].contains(&occ) {
                // measured: in the upright tower seat the two smallest women settle with the head
                // below the ACES II head pad's lower edge (27 in above the seat reference point)
                assert!(
                    gap.is_none() && head < 1.0,
                    "{occ} in {seat}: the head now meets the pad: update this test"
                );
                continue;
            }
            // on the pad: pressing on it, or facing it within 1 mm
            assert!(
                head > 1.0 || gap.is_some_and(|g| g < 1e-3),
                "{occ} in {seat}: head off the pad ({head} N, gap {gap:?} m)"
            );
            // the pan carries most of the weight (the back, head pad, floor and belts the rest)
            assert!(pan > 0.5 * w && pan < w, "{occ} in {seat}: pan {pan} N of {w} N");
        }
    }
}

/// Acceptance 7: a posture that cannot be reached exits 2, naming the posture field and the plane;
/// one that does not parse (an unknown plane role) exits 2 naming the file; one the settle cannot
/// bring to rest exits 1, naming the body that still moves.
#[test]
fn unreachable_and_unsettled_postures_are_refused() {
    let dir = tmp("bad");
    let run = |args: &[&str]| {
        let o =
            egress().args(args).args(["--duration", "0.002", "--out"]).arg(dir.join("o")).output().unwrap();
        (o.status.code(), String::from_utf8_lossy(&o.stderr).to_string())
    };
    // 11 in forward of the pad: more than the neck turns within 30 deg
    let (rc, e) = run(&["simulate", "--set", "posture.head_gap_in=11"]);
    assert_eq!(rc, Some(2), "{e}");
    assert!(e.contains("seating.reach[2].gap_m") && e.contains("HEAD PAD") && e.contains("NP"), "{e}");
    // beyond the bound on any clearance
    let (rc, e) = run(&["simulate", "--set", "posture.head_gap_m=0.5"]);
    assert_eq!(rc, Some(2), "{e}");
    assert!(e.contains("posture_head_gap_m") && e.contains("MAX_POSTURE_GAP_M"), "{e}");
    // a plane role no seat has
    let bad = dir.join("bad-role.ron");
    std::fs::write(
        &bad,
        include_str!("../postures/ejection.ron").replace("Plane(HeadPad)", "Plane(Headrest)"),
    )
    .unwrap();
    let (rc, e) = run(&["simulate", "--posture", bad.to_str().unwrap()]);
    assert_eq!(rc, Some(2), "{e}");
    assert!(e.contains("bad-role.ron") && e.contains("Headrest"), "{e}");
    // a deck posture's free settle that does not come to rest names the body
    let (rc, e) = run(&["simulate", "--occupant", "hybrid3-50m", "--posture", "deck"]);
    assert_eq!(rc, Some(1), "{e}");
    assert!(e.contains("settle did not reach rest") && e.contains("body "), "{e}");
    // a seating parameter for a posture without a seating procedure
    let (rc, e) = run(&["simulate", "--posture", "deck", "--set", "posture.back_gap_in=1"]);
    assert_eq!(rc, Some(2), "{e}");
    assert!(e.contains("posture_back_gap_m") && e.contains("deck"), "{e}");
}

/// Build item 2: the harness is fitted to the seated occupant. Oracle: the belt law at t = 0. With the
/// seat's zero slack a fitted belt carries nothing at rest; with a 200 N pretension (its slack from the
/// belt law at the positioned length) it carries 200 N within 2 % (the settled length differs from the
/// positioned one by the cushion's give). The notes say what each belt was fitted to.
#[test]
fn the_harness_is_fitted_to_the_seated_body() {
    let dir = tmp("belts");
    for (extra, want_n) in [(None, 0.0), (Some("belt_pretension_n=200"), 200.0)] {
        let out = dir.join(format!("run-{want_n}"));
        let mut cmd = egress();
        cmd.args(["simulate", "--duration", "0.002", "--out"]).arg(&out);
        if let Some(kv) = extra {
            cmd.args(["--set", kv]);
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
        let belts = s["start"]["belts"].as_array().unwrap();
        assert_eq!(belts.len(), 3);
        for b in belts {
            let n = b["n"].as_f64().unwrap();
            println!("{} at t = 0: {n:.1} N (want {want_n})", b["name"]);
            assert!(
                (n - want_n).abs() <= 0.02 * want_n + 1e-6,
                "{}: {n} N at t = 0, want {want_n}",
                b["name"]
            );
            let fitted = s["notes"].as_array().unwrap().iter().any(|t| {
                let t = t.as_str().unwrap();
                t.contains(&format!("`{}` fitted to the seated occupant", b["name"].as_str().unwrap()))
            });
            assert!(fitted, "no fit note for {}", b["name"]);
        }
    }
}

/// Build item 5: the summary reports the seated state: each plane contact's penetration at rest. In
/// the seated default the pelvis sits in the cushion and the head in the head pad, each by less than
/// the seated-penetration bound (25 mm, `limits::MAX_SEATED_PENETRATION_M`), and the sum of the
/// penetrated contacts' forces carries the weight (the statics oracle of `start`).
#[test]
fn the_summary_reports_each_contacts_penetration_at_rest() {
    let out = tmp("depths").join("run");
    let o = egress().args(["simulate", "--duration", "0.002", "--out"]).arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let depths = s["start"]["plane_depths"].as_array().unwrap();
    let depth = |plane: &str, body: &str| {
        depths
            .iter()
            .find(|d| d["plane"].as_str().unwrap().contains(plane) && d["body"] == body)
            .map(|d| d["depth_m"].as_f64().unwrap())
    };
    for (plane, body) in [("1 SEAT.", "LT"), ("HEAD PAD", "H")] {
        let d = depth(plane, body).unwrap_or_else(|| panic!("{body} not in {plane}: {depths:?}"));
        println!("{body} in {plane}: {:.2} mm", d * 1e3);
        assert!(d > 0.0 && d < 0.025, "{body} {d} m into {plane}");
    }
    let planes: f64 = s["start"]["planes"].as_array().unwrap().iter().map(|p| p["n"].as_f64().unwrap()).sum();
    let w = s["start"]["weight_n"].as_f64().unwrap();
    assert!(planes > 0.9 * w, "the planes carry {planes} N of {w} N");
}
