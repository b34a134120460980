//! Acceptance (issue 2, item 6): bad input gets a one-line error naming the file, line or field, and
//! exit code 2; none panics.

use std::path::PathBuf;
use std::process::Command;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("egress-cli-errors-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(name: &str, text: &str) -> PathBuf {
    let p = dir().join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Run egress; assert exit code 2 and a single stderr line containing every `needles` entry.
fn expect_bad(args: &[&str], needles: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "args {args:?}: stderr {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line expected: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr `{err}` lacks `{n}`");
    }
}

const GOOD_ROWS: &str = "0,0,0\n0.001,1,-0.0001\n0.002,2,-0.0004\n0.003,3,-0.0009\n";

#[test]
fn empty_file() {
    let p = write("empty.csv", "");
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb", "145"], &["empty.csv", "empty file"]);
}

#[test]
fn missing_column() {
    let p = write("nocol.csv", &format!("time[s],cg_disp[in],other[x]\n{GOOD_ROWS}"));
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb", "145"], &["nocol.csv:1", "seat_accel"]);
}

#[test]
fn unknown_unit() {
    let p = write("unit.csv", &format!("time[s],seat_accel[furlong/s^2],cg_disp[in]\n{GOOD_ROWS}"));
    expect_bad(
        &["fit", p.to_str().unwrap(), "--weight-lb", "145"],
        &["unit.csv:1", "unknown unit", "furlong"],
    );
}

#[test]
fn nan_value() {
    let p = write("nan.csv", "time[s],seat_accel[g],cg_disp[in]\n0,0,0\n0.001,NaN,0\n0.002,1,0\n");
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb", "145"], &["nan.csv:3", "seat_accel"]);
}

#[test]
fn time_not_increasing() {
    let p = write("time.csv", "time[ms],seat_accel[g],cg_disp[in]\n0,0,0\n1,1,0\n1,2,0\n");
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb", "145"], &["time.csv:4", "strictly increase"]);
}

#[test]
fn negative_weight() {
    let p = write("ok.csv", &format!("time[s],seat_accel[g],cg_disp[in]\n{GOOD_ROWS}"));
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb=-145"], &["--weight-lb", "> 0"]);
}

#[test]
fn negative_stiffness() {
    let p = write("negk.ron", "(weight_lb: 145, spring: Linear(k_lb_per_in: -1500), damping_ratio: 0.3)");
    expect_bad(
        &["lumped", p.to_str().unwrap(), "--tower", "15.5,45.5,0.170,0.169"],
        &["negk.ron", "spring.k_lb_per_in", "> 0"],
    );
}

#[test]
fn malformed_parameter_file() {
    let p = write(
        "bad.ron",
        "(\n  weight_lb: 145,\n  spring: Linear(k_lb_per_in: 1500\n  damping_ratio: 0.3,\n)",
    );
    expect_bad(&["lumped", p.to_str().unwrap(), "--tower", "15.5,45.5,0.170,0.169"], &["bad.ron:4:"]);
}

#[test]
fn unknown_field() {
    let p = write("field.ron", "(\n  weight_lb: 145,\n  spring: Linear(k_lb_per_in: 1500),\n  damping_ratio: 0.3,\n  dampnig: RatioEachPhase,\n)");
    expect_bad(
        &["lumped", p.to_str().unwrap(), "--tower", "15.5,45.5,0.170,0.169"],
        &["field.ron:5:", "dampnig"],
    );
}

#[test]
fn missing_file_and_bad_flag() {
    expect_bad(&["fit", "/nonexistent/x.csv", "--weight-lb", "145"], &["/nonexistent/x.csv"]);
    let p = write("ok2.csv", &format!("time[s],seat_accel[g],occupant_accel[g]\n{GOOD_ROWS}"));
    expect_bad(&["fit", p.to_str().unwrap(), "--weight-lb", "145", "--cfc", "90"], &["--cfc", "90"]);
}

#[test]
fn good_input_succeeds() {
    // the same machinery accepts valid input: a Table 2 file on a tower pulse
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args([
            "lumped",
            concat!(env!("CARGO_MANIFEST_DIR"), "/validation/paper/table2/tower-145lb-bilinear.ron"),
            "--tower",
            "15.5,45.5,0.170,0.169",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn tower_loop_unknown_dummy_set() {
    expect_bad(
        &["tower-loop", "--unknown-group", "300lb", "--out", dir().join("tower").to_str().unwrap()],
        &["--unknown-group", "300lb", "145lb or 212lb"],
    );
}

/// Issue 8, item 6: a settle that cannot reach rest within its cap is a failure (exit 1) with one line
/// naming the criterion, the value reached and the time; `--allow-unsettled` goes on with the warning
/// in the summary notes.
#[test]
fn unsettled_occupant_fails_the_run() {
    let out_dir = dir().join("unsettled");
    let args = [
        "simulate",
        "--set",
        "settle_s=0.05",
        "--set",
        "settle_max_s=0.05",
        "--duration",
        "0.01",
        "--out",
        out_dir.to_str().unwrap(),
    ];
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "stderr {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line expected: {err}");
    for n in [
        "settle did not reach rest",
        "whole-body C.G. speed",
        "mm/s > 0.50 mm/s",
        "after 0.05 s",
        "--allow-unsettled",
    ] {
        assert!(err.contains(n), "stderr `{err}` lacks `{n}`");
    }
    assert!(!out_dir.join("summary.json").exists(), "a failed run wrote outputs");
    let mut allowed = args.to_vec();
    allowed.insert(1, "--allow-unsettled");
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(&allowed).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["settle"]["reached_rest"], false);
    assert!(
        s["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("WARNING: the settle did not reach rest")),
        "{}",
        s["notes"]
    );
}

/// `--no-settle` (settle_s = 0): the run starts from the initial posture and the summary says so.
#[test]
fn no_settle_runs_from_the_initial_posture() {
    let out_dir = dir().join("nosettle");
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["simulate", "--no-settle", "--duration", "0.01", "--out", out_dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["settle"]["ran"], false);
    assert_eq!(s["settle"]["settle_s"], 0.0);
    assert!(s["settle"]["verdict"].as_str().unwrap().starts_with("no settle"));
    assert!(s["notes"].as_array().unwrap().iter().any(|n| n.as_str().unwrap().starts_with("no settle")));
    assert!(String::from_utf8_lossy(&out.stdout).contains("settle: no settle"));
}

/// A record too coarse for the J211 filters is bad input naming `dt_s` (exit 2, before any settle).
#[test]
fn step_too_coarse_for_cfc_1000() {
    expect_bad(
        &["simulate", "--dt", "5e-4", "--out", dir().join("coarse").to_str().unwrap()],
        &["dt_s", "CFC 1000", "head acceleration", "2.407e-4"],
    );
    expect_bad(
        &["simulate", "--set", "settle_max_s=0.5", "--out", dir().join("cap").to_str().unwrap()],
        &["settle_max_s", "settle_s"],
    );
}

/// The ACES II seat file with one edit, written beside the other bad inputs.
fn aces2_with(name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/seats/aces2.ron")).unwrap();
    assert!(text.contains(from), "aces2.ron no longer has `{from}`");
    write(name, &text.replacen(from, to, 1))
}

#[test]
fn unsupported_card_options_exit_2_naming_card_and_field() {
    // card C.2.a motion reference 2 (relative to a reference segment) is not supported
    let p = aces2_with("ref_segment.ron", "motion_reference: Inertial", "motion_reference: Segment");
    expect_bad(
        &["simulate", "--seat", p.to_str().unwrap(), "--no-settle", "--duration", "0.01"],
        &["ref_segment.ron", "Segment"],
    );
    // a wind allocation naming a plane the seat does not have (card F.7.b field 4)
    let p = aces2_with("wind_plane.ron", "method: Grid, plane: 6,", "method: Grid, plane: 99,");
    expect_bad(
        &["simulate", "--seat", p.to_str().unwrap(), "--no-settle", "--duration", "0.01"],
        &["wind_plane.ron", "wind.allocations[0].plane", "99"],
    );
    // blockers on the entire-area method (ATB refuses them too)
    let p = aces2_with("wind_area.ron", "method: Grid, plane: 6,", "method: EntireArea, plane: 6,");
    expect_bad(
        &["simulate", "--seat", p.to_str().unwrap(), "--no-settle", "--duration", "0.01"],
        &["wind_area.ron", "wind.allocations[0].blockers"],
    );
    // a non-positive speed of sound in the E.6 velocity law
    let p = aces2_with("wind_c.ron", "sound_speed_in_s: Some(13404.0)", "sound_speed_in_s: Some(-1.0)");
    expect_bad(
        &["simulate", "--seat", p.to_str().unwrap(), "--no-settle", "--duration", "0.01"],
        &["wind_c.ron", "sound_speed_in_s"],
    );
    // a card F.1 edge-test option egress does not model
    let p =
        aces2_with("edge.ron", "friction: Some(14), edge_test: -1)", "friction: Some(14), edge_test: -3)");
    expect_bad(
        &["simulate", "--seat", p.to_str().unwrap(), "--no-settle", "--duration", "0.01"],
        &["edge.ron", "edge_test", "-3"],
    );
}

/// Two settings of one quantity are refused before anything runs, naming both and how each was given
/// (before: the later one silently won, and a sweep's rows were labelled with values they did not run).
#[test]
fn contradictory_settings_exit_2_naming_both() {
    let out = dir().join("contradictory");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &[&str]); 7] = [
        (&["simulate", "--no-settle", "--set", "settle_s=1"], &["settle_s", "--no-settle", "--set"]),
        (
            &["simulate", "--set", "belt_pretension_n=500", "--set", "belt_slack_in=1"],
            &["belt_pretension_n", "belt_slack_in", "same quantity"],
        ),
        (&["simulate", "--tower", "15,45,0.17,0.17", "--set", "pulse=none"], &["pulse", "--tower"]),
        (&["simulate", "--fit-window", "0.1"], &["--fit-window", "--fit"]),
        (
            &["sweep", "--vary", "belt_slack_in=0,1", "--set", "belt_pretension_n=500"],
            &["belt_pretension_n", "belt_slack_in", "--vary"],
        ),
        (
            &["sweep", "--vary", "belt_slack_in=0,1", "--vary", "belt_slack_m=0,0.02"],
            &["belt_slack_in", "belt_slack_m"],
        ),
        (&["sweep", "--vary", "cushion_scale=1,2", "--set", "cushion_scale=3"], &["cushion_scale", "twice"]),
    ];
    for (args, needles) in cases {
        expect_bad(&[args, &["--out", o]].concat(), needles);
    }
    assert!(!out.exists(), "a refused run wrote {}", out.display());
}

/// Sizes a sweep would allocate or spawn are bounded first: `--jobs` 1..=1024, a design of at most
/// a million runs (before: `--jobs 100000` panicked and hung, a 1e8-sample hypercube took 12 GB).
#[test]
fn sweep_sizes_are_bounded_before_anything_is_allocated() {
    let out = dir().join("sized");
    let o = out.to_str().unwrap();
    for jobs in ["0", "100000"] {
        let r = Command::new(env!("CARGO_BIN_EXE_egress"))
            .args(["sweep", "--vary", "cushion_scale=1", "--jobs", jobs, "--out", o])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "--jobs {jobs}: {err}");
        assert!(err.contains("--jobs") && err.contains("1..=1024"), "{err}");
    }
    let plan = write(
        "huge_plan.ron",
        r#"(factors: [], hypercube: Some((seed: 7, samples: 100000000, ranges: [(key: "cushion_scale", min: 0.5, max: 1.5)])))"#,
    );
    expect_bad(
        &["sweep", "--plan", plan.to_str().unwrap(), "--out", o],
        &["100000000 runs", "at most 1000000"],
    );
    assert!(!out.exists());
}

/// A scale factor past 1000 is refused, quoted as written (before: `cushion_scale=1e300` ran and wrote
/// `inf` joint forces with exit 0).
#[test]
fn absurd_scale_factors_exit_2() {
    let o = dir().join("scaled");
    for key in ["cushion_scale", "belt_stiffness_scale", "pulse_scale"] {
        let kv = format!("{key}=1e300");
        expect_bad(&["simulate", "--set", &kv, "--out", o.to_str().unwrap()], &[key, "1e300", "(0, 1000]"]);
    }
}

/// A missing occupant or seat file is named as a missing file (before: "no built-in occupant"); a
/// run shorter than two steps is an input error naming `duration_s` (before: exit 1, "joint loads need
/// >= 2 samples").
#[test]
fn missing_files_and_too_short_runs_name_what_is_wrong() {
    let o = dir().join("short");
    let o = o.to_str().unwrap();
    let missing = dir().join("nope.ron");
    let m = missing.to_str().unwrap();
    expect_bad(&["simulate", "--occupant", m, "--out", o], &[m, "occupant file not found"]);
    expect_bad(&["simulate", "--seat", m, "--out", o], &[m, "seat file not found"]);
    expect_bad(&["simulate", "--set", "duration_s=1e-6", "--out", o], &["duration_s", "1e-6 s", "two steps"]);
}
