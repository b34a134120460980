//! `egress atb compare` measures against closed forms: a channel offset by a constant c has an RMS
//! difference of exactly |c|; a C.G. path offset by a constant is the same path (displacements from
//! the first sample); a run sampled on other times is interpolated onto the reference's.

use std::path::PathBuf;
use std::process::{Command, Output};

use egress::atb::compare::{compare, Table};

/// CSV text of a table: `time[s]` and the named columns.
fn csv(t: &[f64], cols: &[(&str, Vec<f64>)]) -> String {
    let mut text = std::iter::once("time[s]".to_string())
        .chain(cols.iter().map(|c| c.0.to_string()))
        .collect::<Vec<_>>()
        .join(",");
    text.push('\n');
    for (i, ti) in t.iter().enumerate() {
        text.push_str(&format!("{ti:e}"));
        for c in cols {
            text.push_str(&format!(",{:e}", c.1[i]));
        }
        text.push('\n');
    }
    text
}

fn table(name: &str, t: &[f64], cols: &[(&str, Vec<f64>)]) -> Table {
    Table::parse(name, &csv(t, cols)).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("egress-atb-compare-{}-{name}", std::process::id()))
}

/// `egress atb compare RUN REFERENCE --out OUT` on two CSV texts written to files.
fn atb_compare(tag: &str, run: &str, reference: &str) -> (Output, PathBuf, PathBuf) {
    let (r, f, out) =
        (tmp(&format!("{tag}-run.csv")), tmp(&format!("{tag}-ref.csv")), tmp(&format!("{tag}-out")));
    std::fs::write(&r, run).unwrap();
    std::fs::write(&f, reference).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["atb", "compare", r.to_str().unwrap(), f.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    (o, f, out)
}

#[test]
fn offsets_and_resampling_have_closed_form_measures() {
    let t: Vec<f64> = (0..=400).map(|i| i as f64 * 1e-3).collect();
    let f = |x: f64| 1000.0 * (10.0 * x).sin().abs();
    let cg = |x: f64| [0.05 * (8.0 * x).sin(), 0.01 * x, -0.02 * (5.0 * x).cos()];
    let reference = table(
        "ref",
        &t,
        &[
            ("joint_force:P[N]", t.iter().map(|&x| f(x)).collect()),
            ("cg_x[m]", t.iter().map(|&x| cg(x)[0]).collect()),
            ("cg_y[m]", t.iter().map(|&x| cg(x)[1]).collect()),
            ("cg_z[m]", t.iter().map(|&x| cg(x)[2]).collect()),
            ("only_in_reference[N]", vec![1.0; t.len()]),
        ],
    );
    // the run: the force 25 N higher, the C.G. shifted by a constant, sampled every 0.25 ms (the
    // reference's functions are piecewise smooth, so linear interpolation error is below 1e-3 N)
    let tr: Vec<f64> = (0..=1600).map(|i| i as f64 * 2.5e-4).collect();
    let run = table(
        "run",
        &tr,
        &[
            ("joint_force:P[N]", tr.iter().map(|&x| f(x) + 25.0).collect()),
            ("cg_x[m]", tr.iter().map(|&x| cg(x)[0] + 0.3).collect()),
            ("cg_y[m]", tr.iter().map(|&x| cg(x)[1] - 0.1).collect()),
            ("cg_z[m]", tr.iter().map(|&x| cg(x)[2] + 0.2).collect()),
        ],
    );
    let c = compare(&run, &reference).unwrap();
    let p = &c.channels[0];
    let peak = t.iter().map(|&x| f(x)).fold(0.0, f64::max);
    assert!((p.rms_pct_of_peak.unwrap() - 100.0 * 25.0 / peak).abs() < 1e-3, "{:?}", p.rms_pct_of_peak);
    assert!((p.peak_diff_pct.unwrap() - 100.0 * 25.0 / peak).abs() < 1e-2, "{:?}", p.peak_diff_pct);
    let g = c.cg_path.as_ref().unwrap();
    assert!(g.rms_m < 1e-6, "constant offset is not a path difference: {}", g.rms_m);
    assert_eq!(c.missing_in_run, vec!["only_in_reference[N]".to_string()]);
    // itself: zero everywhere
    let z = compare(&reference, &reference).unwrap();
    assert!(z.channels.iter().all(|d| d.rms_pct_of_peak == Some(0.0)) && z.cg_path.unwrap().rms_m == 0.0);
}

#[test]
fn bad_tables_are_errors_naming_the_line() {
    let e = Table::parse("bad.csv", "time[s],x[m]\n0,1\n0,2\n").unwrap_err().to_string();
    assert!(e.contains("bad.csv") && e.contains("line 3"), "{e}");
    let e = Table::parse("bad.csv", "x[m]\n1\n2\n").unwrap_err().to_string();
    assert!(e.contains("time[s]"), "{e}");
    let e = Table::parse("bad.csv", "time[s],x[m]\n0,1\n0.1,abc\n").unwrap_err().to_string();
    assert!(e.contains("line 3") && e.contains("x[m]"), "{e}");
}

/// A percentage of a base that is 0 has no value: compare.md says `n/a` and why, never NaN, and
/// compare.json has null. The reference here is all zero but for the channels that are defined
/// (the tester's zeros.csv); the lap belt's end 2 is zero on both sides (the README example's row).
#[test]
fn percentages_of_a_zero_base_are_na_with_the_reason() {
    let t: Vec<f64> = (0..=300).map(|i| i as f64 * 1e-3).collect();
    let zeros = vec![0.0; t.len()];
    let moving: Vec<f64> = t.iter().map(|&x| 0.1 * x).collect();
    let force: Vec<f64> = t.iter().map(|&x| 1000.0 * x).collect();
    let run = csv(
        &t,
        &[
            ("cg_x[m]", moving.clone()),
            ("cg_y[m]", zeros.clone()),
            ("cg_z[m]", moving),
            ("joint_force:P[N]", force.clone()),
            ("belt_force:lap belt:end2[N]", zeros.clone()),
            ("joint_force:W[N]", force.clone()),
        ],
    );
    let reference = csv(
        &t,
        &[
            ("cg_x[m]", zeros.clone()),
            ("cg_y[m]", zeros.clone()),
            ("cg_z[m]", zeros.clone()),
            ("joint_force:P[N]", zeros.clone()),
            ("belt_force:lap belt:end2[N]", zeros),
            ("joint_force:W[N]", force),
        ],
    );
    let (o, _, out) = atb_compare("zero-base", &run, &reference);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(!md.to_lowercase().contains("nan"), "{md}");
    let row = |name: &str| {
        md.lines()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap_or_else(|| panic!("no row {name}: {md}"))
    };
    assert!(
        row("belt_force:lap belt:end2[N]").ends_with("| n/a (both peaks 0) | n/a (both 0 throughout) |"),
        "{md}"
    );
    assert!(
        row("joint_force:P[N]").ends_with("| n/a (reference peak 0) | n/a (reference 0 throughout) |"),
        "{md}"
    );
    assert!(
        row("joint_force:W[N]").ends_with("| +0.0 % | 0.0 % |"),
        "the defined row keeps its numbers: {md}"
    );
    let cg = md.lines().find(|l| l.starts_with("Whole-body C.G.")).unwrap();
    assert!(
        cg.contains("= **n/a (reference excursion 0)** of ATB's peak excursion 0.0 mm (n/a (reference excursion 0) over the first 0.2 s)"),
        "{cg}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    let ch = |name: &str| {
        json["channels"].as_array().unwrap().iter().find(|c| c["channel"] == name).unwrap().clone()
    };
    for name in ["belt_force:lap belt:end2[N]", "joint_force:P[N]"] {
        assert!(
            ch(name)["peak_diff_pct"].is_null() && ch(name)["rms_pct_of_peak"].is_null(),
            "{name}: {json}"
        );
    }
    assert_eq!(ch("joint_force:W[N]")["peak_diff_pct"].as_f64(), Some(0.0));
    assert!(
        json["cg_path"]["rms_pct"].is_null() && json["cg_path"]["rms_pct_first_0_2_s"].is_null(),
        "{json}"
    );
    assert!(json["cg_path"]["rms_m"].as_f64().unwrap() > 0.0, "the run's C.G. moves: {json}");
}

/// A reference with no channel in common with the run is an input error naming the reference and
/// some of the run's channels, and nothing is written.
#[test]
fn a_reference_with_no_channel_in_common_exits_2() {
    let t: Vec<f64> = (0..=10).map(|i| i as f64 * 1e-3).collect();
    let run = csv(&t, &[("joint_force:P[N]", t.clone()), ("plane_normal_force:1[N]", t.clone())]);
    let reference = csv(&t, &[("foo[N]", t.clone())]);
    let (o, f, out) = atb_compare("no-common", &run, &reference);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for needle in [f.to_str().unwrap(), "no channel", "joint_force:P[N]", "plane_normal_force:1[N]"] {
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
    assert!(!out.exists(), "nothing is written");
    // the library says the same
    let e = compare(
        &table("run", &t, &[("joint_force:P[N]", t.clone())]),
        &table("ref.csv", &t, &[("foo[N]", t.clone())]),
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("ref.csv: ") && e.exit_code() == 2, "{e}");
}

/// Coarse samplings: a run with no sample inside the common window has its peak from its values
/// interpolated at the reference's times (not a placeholder); a reference with no sample inside the
/// window is an input error naming it.
#[test]
fn coarse_samplings_give_interpolated_peaks_or_an_error() {
    let line = |t: &[f64]| t.iter().map(|&x| 10.0 * x).collect::<Vec<f64>>();
    let (tr, tf) = ([0.0, 1.0], [0.2, 0.5, 0.8]);
    let c = compare(
        &table("run", &tr, &[("v[N]", line(&tr))]),
        &table("ref", &tf, &[("v[N]", line(&tf).iter().map(|v| v + 1.0).collect())]),
    )
    .unwrap();
    let d = &c.channels[0];
    assert!((d.run_peak.0 - 8.0).abs() < 1e-12 && d.run_peak.1 == 0.8, "{:?}", d.run_peak);
    assert!((d.rms_diff - 1.0).abs() < 1e-12, "{}", d.rms_diff);
    let e = compare(
        &table("run", &[0.2, 0.3], &[("v[N]", vec![1.0, 2.0])]),
        &table("coarse.csv", &[0.0, 1.0], &[("v[N]", vec![1.0, 2.0])]),
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("coarse.csv: no sample in the time window"), "{e}");
}
