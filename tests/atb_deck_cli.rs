//! `egress atb import` and `egress simulate --atb` from the command line (issue 9, build items 1-2):
//! a deck runs as ATB runs it, and a card egress does not model exits 2 naming the line, card, field.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const DECKS: &str = "validation/atb/decks";

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("egress-atb-cli-{}-{name}", std::process::id()))
}

fn egress(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap()
}

fn ok(args: &[&str]) {
    let out = egress(args);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
}

/// Data rows of a CSV (the header names belts, which the deck only numbers).
fn rows(p: &Path) -> Vec<String> {
    std::fs::read_to_string(p).unwrap().lines().skip(1).map(String::from).collect()
}

/// `simulate --atb ejection.lin` is the hand-transcribed ACES II run started from cards G without a
/// settle, with ATB's belt lift-off: the same numbers, step for step.
#[test]
fn simulate_atb_runs_the_deck_as_the_hand_files_with_no_settle() {
    let (a, b) = (tmp("deck"), tmp("hand"));
    let deck = format!("{DECKS}/ejection.lin");
    ok(&["simulate", "--atb", &deck, "--duration", "0.01", "--out", a.to_str().unwrap()]);
    ok(&[
        "simulate",
        "--occupant",
        "atb-95m",
        "--seat",
        "aces2",
        "--posture",
        "deck",
        "--no-settle",
        "--set",
        "belt_lift_off=true",
        "--duration",
        "0.01",
        "--out",
        b.to_str().unwrap(),
    ]);
    for f in ["history.csv", "atb_channels.csv"] {
        let (x, y) = (rows(&a.join(f)), rows(&b.join(f)));
        assert_eq!(x.len(), 101, "{f}: 0.01 s at 1e-4 s");
        assert!(x == y, "{f}: the deck's run differs from the hand files' run");
    }
    let summary = std::fs::read_to_string(a.join("summary.json")).unwrap();
    assert!(summary.contains("no settle"), "{summary}");
    // Without --duration the run lasts the deck's A.4 end time (250 outputs x 0.002 s).
    let sc = std::fs::read_to_string(a.join("deck/scenario.ron")).unwrap();
    assert!(
        sc.contains("duration_s: 0.5,")
            && sc.contains("settle_s: 0.0,")
            && sc.contains("belt_lift_off: true,"),
        "{sc}"
    );
}

/// Exit 2 and one stderr line holding every needle; that line.
fn refused(args: &[&str], needles: &[&str]) -> String {
    let out = egress(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "`{err}` lacks `{n}`");
    }
    err.to_string()
}

/// The lines of ejection.lin.
fn ejection_lines() -> Vec<String> {
    std::fs::read_to_string(format!("{DECKS}/ejection.lin")).unwrap().lines().map(String::from).collect()
}

/// ejection.lin with line `line` (1-based) replaced by `text`, written to a temporary `name`.
fn ejection_with(line: usize, text: &str, name: &str) -> PathBuf {
    let mut l = ejection_lines();
    l[line - 1] = text.to_string();
    let p = tmp(name);
    std::fs::write(&p, l.join("\n")).unwrap();
    p
}

/// A deck asking for what egress does not model: the line, the card and the field are named.
#[test]
fn unsupported_cards_exit_2_naming_line_card_and_field() {
    let lines = ejection_lines();
    let with = ejection_with;
    assert!(
        lines[294].ends_with("Card D.1.a")
            && lines[6].ends_with("Card B.1")
            && lines[7].contains("34.7700000")
    );
    // D.1.a (line 295): one airbag in field 3.
    let airbag = with(295, "16 0 1 4 0 0 1 1 0 0 0 0 Card D.1.a", "airbag.lin");
    let out = tmp("airbag-out");
    refused(
        &["atb", "import", airbag.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &["airbag.lin:295", "card D.1.a field 3 (NBAG)", "airbags"],
    );
    assert!(!out.join("seat.ron").exists(), "nothing is written for a refused deck");
    // B.1 (line 7): a flexible segment.
    let flex = with(7, "16 15 \"95TH PERCENTILE MALE\" 1 Card B.1", "flex.lin");
    refused(
        &["simulate", "--atb", flex.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &["flex.lin:7", "card B.1 field 4 (flexible bodies)"],
    );
    // A field that is not a number.
    let bad_line = lines[7].replacen("34.7700000", "34.77x", 1);
    assert_ne!(bad_line, lines[7]);
    let bad = with(8, &bad_line, "bad.lin");
    refused(
        &["atb", "import", bad.to_str().unwrap(), "--out", out.to_str().unwrap()],
        &["bad.lin:8", "card B.2.a field 2 (weight)", "`34.77x` is not a number"],
    );
}

/// A deck whose values egress reads but its occupant or seat validation (what `simulate` checks when
/// it loads the files) refuses: `atb import` exits 2 naming the deck line, the card and the field,
/// writes nothing, and `simulate --atb` says the same (not a staging file of its run).
#[test]
fn values_the_validation_refuses_exit_2_at_import_naming_line_card_and_field() {
    let lines = ejection_lines();
    assert!(
        lines[7].starts_with(" \"LT\"")
            && lines[8].starts_with(" \"CT\"")
            && lines[22].starts_with(" \"SEAT\"")
            && lines[53].ends_with("Card B.4.a")
            && lines[68].ends_with("Card B.5.a")
            && lines[466].ends_with("Card E.7.c")
            && lines[477].ends_with("Card F.1.b")
    );
    // (line, what the line becomes, file name, what stderr says)
    let changed = |line: usize, from: &str, to: &str| {
        let l = lines[line - 1].replacen(from, to, 1);
        assert_ne!(l, lines[line - 1], "line {line} has no `{from}`");
        l
    };
    let cases = [
        (8, changed(8, "34.7700000", "-34.7700000"), "w_neg.lin", vec!["w_neg.lin:8: card B.2.a field 2 (segment LT weight = -34.7700000)", "mass must be > 0"]),
        (8, changed(8, "34.7700000", "0.0"), "w_zero.lin", vec!["w_zero.lin:8: card B.2.a field 2 (segment LT weight = 0.0)", "mass must be > 0"]),
        (9, changed(9, "0.2300000", "0.0000000"), "i_zero.lin", vec!["i_zero.lin:9: card B.2.a fields 3-5 (segment CT principal moments Ixx, Iyy, Izz = 0.4160000 0.0000000 0.5860000)", "principal moments must be > 0"]),
        (9, changed(9, "4.8090000", "-4.8090000"), "axis_neg.lin", vec!["axis_neg.lin:9: card B.2.a fields 6-8 (segment CT ellipsoid semi-axes = -4.8090000 6.6730000 4.1450000)", "semi-axes must be > 0"]),
        (23, changed(23, "154.2500000", "-154.2500000"), "seat_neg.lin", vec!["seat_neg.lin:23: card B.2.a field 2 (seat segment SEAT weight = -154.2500000)", "mass must be > 0"]),
        (54, changed(54, "5.00000000000", "-5.00000000000"), "stop_neg.lin", vec!["stop_neg.lin:54: card B.4.a field 5 (joint P flexure stop = -5.00000000000)", "must be >= 0"]),
        (69, changed(69, "2.6200000", "-2.6200000"), "visc_neg.lin", vec!["visc_neg.lin:69: card B.5.a field 1 (joint P viscous = -2.6200000)", "must be >= 0"]),
        (468, changed(468, "0.1500000000E+02", "-0.1500000000E+02"), "torque_neg.lin", vec!["torque_neg.lin:468: card E.7.d field 2 (joint-torque function 8 row 1 torque = -0.1500000000E+02)"]),
        (478, changed(478, "   14    1    0 Card", "   14   -3    0 Card"), "edge.lin", vec!["edge.lin:478: card F.1.b field 10 (contact of LT with plane 1 edge test = -3)", "not modelled"]),
    ];
    for (line, text, name, needles) in &cases {
        let deck = ejection_with(*line, text, name);
        let out = tmp(&format!("{name}-out"));
        refused(&["atb", "import", deck.to_str().unwrap(), "--out", out.to_str().unwrap()], needles);
        assert!(!out.exists(), "{name}: nothing is written for a refused deck");
    }
    // `simulate --atb`: the same error, not one about a file in its run's staging folder
    let deck = ejection_with(cases[0].0, &cases[0].1, "w_neg.lin");
    let out = tmp("w_neg-run");
    let err =
        refused(&["simulate", "--atb", deck.to_str().unwrap(), "--out", out.to_str().unwrap()], &cases[0].3);
    assert!(!err.contains(".egress-") && !err.contains("occupant.ron"), "{err}");
    assert!(!out.exists());
    // what the import builds from the files (here the friction coefficient of function 14, card E.2
    // line 419): refused at import and by `simulate --atb`, naming the deck and the contact, not a
    // file in the run's staging folder (before: import exit 0, simulate named `.../.X.egress-N.run/deck/seat.ron`)
    assert!(lines[418].ends_with("Card E.2") && lines[417].contains("FRICTION FUNC."));
    let deck = ejection_with(419, &changed(419, "0.5000000000E+00", "-0.5000000000E+00"), "mu_neg.lin");
    let needles = ["mu_neg.lin", "plane_contacts LT", "friction coefficient -0.5"];
    let out = tmp("mu_neg-out");
    refused(&["atb", "import", deck.to_str().unwrap(), "--out", out.to_str().unwrap()], &needles);
    let err =
        refused(&["simulate", "--atb", deck.to_str().unwrap(), "--out", out.to_str().unwrap()], &needles);
    assert!(!err.contains(".egress-") && !err.contains("seat.ron"), "{err}");
    assert!(!out.exists());
}

/// Columns of a CSV by name.
fn columns(p: &Path) -> std::collections::BTreeMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols: std::collections::BTreeMap<String, Vec<f64>> =
        names.iter().map(|n| (n.clone(), Vec::new())).collect();
    for l in lines {
        for (n, v) in names.iter().zip(l.split(',')) {
            cols.get_mut(n).unwrap().push(v.parse().unwrap());
        }
    }
    cols
}

/// The human volunteer sled deck imports and runs (0.02 s of its 0.3 s), stays finite, and its
/// plane and belt forces are what a hand estimate gives.
///
/// Hand estimate. Belts at t = 0: the deck pretensions them (F.8.c slack -0.2 in on the lap belt,
/// -0.1 in on the others), so the tension is F(0.2 in / L0) with F the belt's force-strain function
/// (lap belt, E.4 table 29: 4000 lb at strain 0.25, linear from 0: 16000 lb per unit strain; the
/// straps and belt 4, E.3 polynomial 31: 2500 lb per unit strain) and L0 the belt's length at t = 0.
/// L0 lies between the anchor-to-anchor distance and about 2.5 times it: lap belt anchors 16 in
/// apart (F.8.d.1 lines 336/352, y = -8 and 8 in) give 16-40 in, so 80-200 lb (356-890 N); the
/// shoulder straps run from the seat back at z = -32 in over the shoulders to the buckle, 20-60 in:
/// 4.2-12.5 lb (18-56 N); belt 4 (seat to buckle, about 8 in) 5-20 in: 12.5-50 lb (56-222 N).
/// Planes over the first 0.02 s (the sled decelerates by less than 0.12 g): the occupant (167 lb,
/// 743 N) sits on the cushion, floor and back, pulled down by the lap belt, so the plane forces add
/// up to between 0.5 and 2.5 times his weight.
#[test]
fn human_lin_imports_and_runs() {
    let out = tmp("human");
    ok(&[
        "simulate",
        "--atb",
        &format!("{DECKS}/human.lin"),
        "--duration",
        "0.02",
        "--out",
        out.to_str().unwrap(),
    ]);
    let hist = columns(&out.join("history.csv"));
    for (name, v) in &hist {
        assert!(v.iter().all(|x| x.is_finite()), "{name} is not finite");
    }
    let atb = columns(&out.join("atb_channels.csv"));
    let (time, n) = (&atb["time[s]"], atb["time[s]"].len());
    assert_eq!(n, 201, "0.02 s at 1e-4 s");
    let lbf = 4.4482216152605;
    for (belt, lo_lb, hi_lb) in
        [("belt 1", 80.0, 200.0), ("belt 2", 4.2, 12.5), ("belt 3", 4.2, 12.5), ("belt 4", 12.5, 50.0)]
    {
        let t0 = atb[&format!("belt_force:{belt}:end1[N]")][0];
        assert!(
            (lo_lb * lbf..=hi_lb * lbf).contains(&t0),
            "{belt}: {t0:.1} N at t = 0, hand estimate {lo_lb}-{hi_lb} lb"
        );
    }
    let weight_n = 167.0 * lbf;
    let planes: Vec<&Vec<f64>> =
        atb.iter().filter(|(k, _)| k.starts_with("plane_normal_force:")).map(|(_, v)| v).collect();
    assert!(!planes.is_empty());
    for i in (0..n).filter(|&i| time[i] >= 0.01) {
        let total: f64 = planes.iter().map(|v| v[i]).sum();
        assert!(
            (0.5 * weight_n..=2.5 * weight_n).contains(&total),
            "plane forces {total:.0} N at {} s vs weight {weight_n:.0} N",
            time[i]
        );
    }
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(
        summary.contains("align_pin_axes"),
        "the deck's knees and elbows are off their pin axes: the summary says how that was handled"
    );
}

/// `--body` puts a GEBOD body in the deck's place; a body whose segments are not the deck
/// occupant's is refused, naming the body file.
#[test]
fn import_with_a_gebod_body_and_a_body_that_does_not_fit() {
    let out = tmp("gebod");
    let (deck, body) = (format!("{DECKS}/ejection.lin"), format!("{DECKS}/gebod-50m.ain"));
    ok(&["atb", "import", &deck, "--body", &body, "--out", out.to_str().unwrap()]);
    let occ = std::fs::read_to_string(out.join("occupant.ron")).unwrap();
    assert!(
        occ.contains("weight_lb: 24.87,"),
        "the GEBOD pelvis (gebod-50m.ain line 2), not the deck's 34.77 lb"
    );
    let text = std::fs::read_to_string(&body).unwrap();
    let renamed = tmp("renamed.ain");
    std::fs::write(&renamed, text.replacen(" LT  1", " XT  1", 1)).unwrap();
    refused(
        &[
            "atb",
            "import",
            &deck,
            "--body",
            renamed.to_str().unwrap(),
            "--out",
            tmp("renamed-out").to_str().unwrap(),
        ],
        &["renamed.ain", "XT", "not the deck occupant's"],
    );
}

/// An imported scenario names its occupant and seat relative to itself, and a scenario file's
/// relative paths are read relative to the file: the folder runs from anywhere, moved or not, and
/// gives the run `simulate --atb` gives.
#[test]
fn an_imported_scenario_runs_from_any_folder() {
    let d = tmp("relative");
    let _ = std::fs::remove_dir_all(&d);
    let deck = format!("{}/{DECKS}/ejection.lin", env!("CARGO_MANIFEST_DIR"));
    ok(&["atb", "import", &deck, "--out", d.join("imported").to_str().unwrap()]);
    let sc = std::fs::read_to_string(d.join("imported/scenario.ron")).unwrap();
    assert!(sc.contains("occupant: \"occupant.ron\"") && sc.contains("seat: \"seat.ron\""), "{sc}");
    // moved, and run from another folder
    std::fs::rename(d.join("imported"), d.join("moved")).unwrap();
    let elsewhere = std::env::temp_dir();
    let run = |args: &[&str]| {
        let out =
            Command::new(env!("CARGO_BIN_EXE_egress")).current_dir(&elsewhere).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    };
    let a = d.join("from-scenario");
    let b = d.join("from-deck");
    let scenario = d.join("moved/scenario.ron");
    run(&[
        "simulate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--duration",
        "0.005",
        "--out",
        a.to_str().unwrap(),
    ]);
    run(&["simulate", "--atb", &deck, "--duration", "0.005", "--out", b.to_str().unwrap()]);
    assert!(
        rows(&a.join("history.csv")) == rows(&b.join("history.csv")),
        "the scenario's run differs from the deck's"
    );
}
