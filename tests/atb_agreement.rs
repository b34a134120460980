//! egress on ATB's ACES II deck against ATB V.3's own run of it (validation/atb/reference/, with its
//! source): the deck's 0.5 s as written and without wind, compared with `egress atb compare`.
//! The C.G. path and the P, W, HP and seat-pan peaks are held to issue 9's targets (5 % and 10 %);
//! the other bounds sit just above today's measured agreement (validation/atb/README.md), so the
//! tests fail if the agreement regresses.

use std::path::PathBuf;
use std::process::Command;

fn egress(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    assert!(out.status.success(), "egress {args:?}: {}", String::from_utf8_lossy(&out.stderr));
}

/// egress on the deck (`extra` options, `duration` [s]) compared with ATB's run of `variant`.
fn run_and_compare(variant: &str, duration: &str, extra: &[&str]) -> serde_json::Value {
    // one folder per run: the tests run in parallel, and two may run the same variant
    let tag: String =
        extra.join("_").chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    let dir =
        std::env::temp_dir().join(format!("egress-atb-{variant}-{duration}-{tag}-{}", std::process::id()));
    let run = dir.join("run");
    let mut args = vec![
        "simulate",
        "--occupant",
        "atb-95m",
        "--seat",
        "aces2",
        "--posture",
        "deck",
        "--no-settle",
        "--duration",
        duration,
        "--out",
        run.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    egress(&args);
    let reference =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("validation/atb/reference/{variant}.csv"));
    let cmp = dir.join("cmp");
    egress(&[
        "atb",
        "compare",
        run.to_str().unwrap(),
        reference.to_str().unwrap(),
        "--out",
        cmp.to_str().unwrap(),
    ]);
    let v = serde_json::from_str(&std::fs::read_to_string(cmp.join("compare.json")).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    v
}

fn channel<'a>(c: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    c["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["channel"] == name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

fn pct(c: &serde_json::Value, name: &str) -> f64 {
    channel(c, name)["peak_diff_pct"].as_f64().unwrap()
}

/// ATB's contact and harness rules: the deck's point of application and edge test (egress's
/// defaults) and belt points lifting off (HBPLAY).
const AS_ATB: [&str; 2] = ["--set", "belt_lift_off=true"];

#[test]
fn aces2_deck_as_written_follows_atb_over_the_whole_deck() {
    let c = run_and_compare("base", "0.5", &AS_ATB);
    let cg = c["cg_path"]["rms_pct"].as_f64().unwrap();
    let (p, w, hp, pan) = (
        pct(&c, "joint_force:P[N]"),
        pct(&c, "joint_force:W[N]"),
        pct(&c, "joint_force:HP[N]"),
        pct(&c, "plane_normal_force:1[N]"),
    );
    eprintln!("base, 0.5 s: C.G. path {cg:.1} %, peaks P {p:+.1} %, W {w:+.1} %, HP {hp:+.1} %, seat pan {pan:+.1} %");
    // measured: 4.9 %, -4.2 %, -5.7 %, -5.4 %, -0.6 % (before ATB's edge test: 22.8 %, -27 %, -30 %, +3 %, -16 %)
    assert!(cg <= 5.0, "C.G. path RMS {cg} % of ATB's excursion (issue 9: <= 5 %)");
    for (name, v) in [("P", p), ("W", w), ("HP", hp), ("seat pan", pan)] {
        assert!(v.abs() <= 10.0, "{name} peak {v:+.1} % (issue 9: within 10 %)");
    }
}

#[test]
fn aces2_deck_without_wind_follows_atbs_nowind_variant() {
    let c = run_and_compare("nowind", "0.5", &[&AS_ATB[..], &["--set", "wind=false"]].concat());
    let cg = c["cg_path"]["rms_pct"].as_f64().unwrap();
    let pan = pct(&c, "plane_normal_force:1[N]");
    eprintln!("nowind, 0.5 s: C.G. path {cg:.1} %, seat pan {pan:+.1} %");
    // measured: 3.9 %, -5.6 % (before ATB's edge test: 8.7 %, +43 %)
    assert!(cg <= 4.5 && pan.abs() <= 10.0, "C.G. path {cg} %, seat pan {pan} %");
}

#[test]
fn aces2_deck_with_deepest_point_contacts_stays_close_to_atb() {
    // a controlled experiment kept as a test: every plane force at the surface below the section's
    // centroid (rho = 0) instead of the deck's rho = 1 moves the C.G. path by a few % only
    let c = run_and_compare("base", "0.5", &[&AS_ATB[..], &["--set", "contact_point=deepest"]].concat());
    let cg = c["cg_path"]["rms_pct"].as_f64().unwrap();
    eprintln!("base, deepest point, 0.5 s: C.G. path {cg:.1} %");
    // measured: 5.5 %
    assert!(cg <= 6.5, "C.G. path {cg} %");
}

#[test]
fn history_reports_the_seat_attitude_atb_reports() {
    // ATB V.3's seat (segment 16) at 0.5 s of the deck: yaw, pitch, roll 9.924, 6.824, 72.439 deg
    // (the reference dump; the same numbers as tests/multibody_engine.rs's seat trajectory check)
    let dir = std::env::temp_dir().join(format!("egress-atb-attitude-{}", std::process::id()));
    egress(&[
        "simulate",
        "--occupant",
        "atb-95m",
        "--seat",
        "aces2",
        "--posture",
        "deck",
        "--no-settle",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    let col = |name: &str| {
        last[header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"))]
    };
    assert!((col("time[s]") - 0.5).abs() < 1e-12);
    for (name, atb) in [("seat_yaw[deg]", 9.924), ("seat_pitch[deg]", 6.824), ("seat_roll[deg]", 72.439)] {
        assert!((col(name) - atb).abs() < 0.01, "{name}: {} vs ATB {atb}", col(name));
    }
    let _ = std::fs::remove_dir_all(&dir);
}
