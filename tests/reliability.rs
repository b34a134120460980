//! Issue 10's contract, the fast cases of `validation/reliability/run.sh` kept in CI: sizes computed
//! from user input are refused before allocation, a folder or a non-UTF-8 file as input and an
//! unwritable output path exit 2 naming the user's path (never a temporary one), a fit the data cannot
//! determine exits 1, and a failed run leaves no output and no temporary behind.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("egress-reliability-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run egress in `cwd`; returns (exit code, stderr).
fn egress(cwd: &Path, args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).current_dir(cwd).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.contains(".egress-"))
        .collect()
}

#[test]
fn sizes_from_user_input_are_refused_before_allocation() {
    let d = scratch("sizes");
    for args in [
        &["simulate", "--set", "duration_s=1e6", "--out", "o"][..],
        &["simulate", "--set", "settle_max_s=1e9", "--out", "o"],
        &["dri", "--tower", "15.5,45.5,0.170,0.169", "--duration", "1e4"],
    ] {
        let (rc, err) = egress(&d, args);
        assert_eq!(rc, 2, "{args:?}: {err}");
        assert!(err.contains("at most"), "{args:?}: {err}");
        assert!(!d.join("o").exists());
    }
}

#[test]
fn a_folder_or_a_non_utf8_file_as_input_exits_2_naming_it() {
    let d = scratch("inputs");
    std::fs::create_dir_all(d.join("folder")).unwrap();
    std::fs::write(d.join("latin1.csv"), b"time[s],seat_accel[g],cg_disp[m]\n0,0,0\n# caf\xe9\n").unwrap();
    let (rc, err) = egress(&d, &["fit", "folder", "--weight-lb", "145"]);
    assert_eq!((rc, err.trim()), (2, "egress: folder: is a folder, not a file"));
    let (rc, err) = egress(&d, &["fit", "latin1.csv", "--weight-lb", "145"]);
    assert_eq!(rc, 2, "{err}");
    assert!(err.contains("latin1.csv:3: not UTF-8"), "{err}");
    let (rc, err) = egress(&d, &["simulate", "--occupant", "folder", "--out", "o"]);
    assert_eq!(rc, 2, "{err}");
    assert!(!d.join("o").exists());
}

#[test]
fn output_failures_exit_2_naming_the_users_path_and_leave_nothing() {
    let d = scratch("outputs");
    std::fs::write(d.join("afile"), "x").unwrap();
    let (rc, err) = egress(&d, &["simulate", "--no-settle", "--duration", "0.01", "--out", "afile"]);
    assert_eq!(rc, 2, "{err}");
    assert!(err.contains("afile: exists and is not a folder"), "{err}");
    let (rc, err) = egress(&d, &["simulate", "--no-settle", "--duration", "0.01", "--out", "/proc/egress-x"]);
    assert_eq!(rc, 2, "{err}");
    assert!(err.contains("/proc/egress-x") && !err.contains(".egress-"), "{err}");
    std::fs::create_dir_all(d.join("mine")).unwrap();
    std::fs::write(d.join("mine/notes.txt"), "keep").unwrap();
    // `compare` writes its folder the same way (before: straight into any folder, partly on failure)
    for cmd in ["simulate", "compare"] {
        let (rc, err) = egress(&d, &[cmd, "--no-settle", "--duration", "0.01", "--out", "mine"]);
        assert_eq!(rc, 2, "{cmd}: {err}");
        assert!(err.contains("did not write"), "{cmd}: {err}");
        assert_eq!(std::fs::read_to_string(d.join("mine/notes.txt")).unwrap(), "keep");
        assert_eq!(std::fs::read_dir(d.join("mine")).unwrap().count(), 1, "{cmd} wrote into mine/");
    }
    assert!(temporaries(&d).is_empty(), "{:?}", temporaries(&d));
}

#[test]
fn a_run_into_an_earlier_runs_folder_replaces_it_whole() {
    let d = scratch("replace");
    // 10 ms do not determine a lumped fit: the run's files stand, with the fit's report, and the
    // command exits 1 for the fit asked for (as `egress fit`)
    let (rc, err) =
        egress(&d, &["simulate", "--no-settle", "--duration", "0.01", "--fit", "linear", "--out", "r"]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("fit not identifiable"), "{err}");
    assert!(d.join("r/fit_linear.json").exists() && d.join("r/.egress-run").exists());
    let (rc, err) = egress(&d, &["simulate", "--no-settle", "--duration", "0.02", "--out", "r"]);
    assert_eq!(rc, 0, "{err}");
    assert!(!d.join("r/fit_linear.json").exists(), "a file of the earlier run survived");
    let summary = std::fs::read_to_string(d.join("r/summary.json")).unwrap();
    assert!(summary.contains("\"steps\": 200"), "{summary}");
    assert!(temporaries(&d).is_empty());
}

#[test]
fn fits_the_data_cannot_determine_exit_1_with_the_reason() {
    let d = scratch("fits");
    let zeros: String = std::iter::once("time[s],seat_accel[g],cg_disp[m]\n".to_string())
        .chain((0..500).map(|i| format!("{},0,0\n", i as f64 * 1e-4)))
        .collect();
    std::fs::write(d.join("zeros.csv"), zeros).unwrap();
    std::fs::write(
        d.join("three.csv"),
        "time[s],seat_accel[g],cg_disp[m]\n0,0,0\n0.001,5,-0.0001\n0.002,10,-0.0004\n",
    )
    .unwrap();
    let (rc, err) = egress(&d, &["fit", "zeros.csv", "--weight-lb", "145", "--params-out", "p.ron"]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("not identifiable") && err.contains("no motion"), "{err}");
    assert!(!d.join("p.ron").exists());
    let (rc, err) = egress(&d, &["fit", "three.csv", "--model", "linear", "--weight-lb", "145"]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("3 samples for 2 parameters"), "{err}");
    // known truth outside the search box: a spring 3x stiffer than the fitter's largest k (1e7 N/m),
    // noise-free; the best fit sits on the bound with a narrow interval, and the box sets it, not the
    // data (the ACES II run along its rail, whose C.G. moves away from the pan, ends there too; before
    // session 7 such a fit was reported identifiable)
    use egress::lumped::model::{DampingMode, LumpedModel, Spring};
    use egress::lumped::solver::simulate;
    let mass_kg = 145.0 * egress::units::LB_MASS;
    let stiff = LumpedModel {
        mass_kg,
        spring: Spring::linear(3e7),
        damping_ratio: 0.2,
        damping: DampingMode::RatioEachPhase,
    };
    let time_s: Vec<f64> = (0..2000).map(|i| i as f64 * 1e-4).collect();
    let accel: Vec<f64> = time_s.iter().map(|t| 98.0665 * (std::f64::consts::PI * t / 0.2).sin()).collect();
    let r = simulate("stiff", &stiff, &time_s, &accel).unwrap();
    let csv: String = std::iter::once("time[s],seat_accel[g],cg_disp[m]\n".to_string())
        .chain(
            time_s
                .iter()
                .zip(&accel)
                .zip(&r.cg_disp_m)
                .map(|((t, a), x)| format!("{t},{},{x}\n", a / 9.80665)),
        )
        .collect();
    std::fs::write(d.join("stiff.csv"), csv).unwrap();
    let (rc, err) =
        egress(&d, &["fit", "stiff.csv", "--model", "linear", "--weight-lb", "145", "--params-out", "a.ron"]);
    assert_eq!(rc, 1, "{err}");
    assert!(
        err.contains("not identifiable") && err.contains("k_N_per_m = 1.0000e7 sits on a bound"),
        "{err}"
    );
    assert!(!err.contains("has no information"), "the interval alone would not have caught it: {err}");
    assert!(!d.join("a.ron").exists());
}

#[test]
fn a_pulse_with_a_pre_trigger_window_is_accepted_and_one_after_the_run_is_refused() {
    let d = scratch("pulse");
    let pre: String = std::iter::once("time[s],seat_accel[g]\n".to_string())
        .chain((-100..=300).map(|i| {
            let t = i as f64 * 1e-4;
            let a =
                if (0.0..=0.02).contains(&t) { 10.0 * (std::f64::consts::PI * t / 0.02).sin() } else { 0.0 };
            format!("{t},{a}\n")
        }))
        .collect();
    std::fs::write(d.join("pre.csv"), pre).unwrap();
    std::fs::write(d.join("late.csv"), "time[s],seat_accel[g]\n0.5,0\n0.6,10\n").unwrap();
    let (rc, err) =
        egress(&d, &["simulate", "--pulse", "pre.csv", "--no-settle", "--duration", "0.02", "--out", "o"]);
    assert_eq!(rc, 0, "{err}");
    let (rc, err) =
        egress(&d, &["simulate", "--pulse", "late.csv", "--no-settle", "--duration", "0.02", "--out", "o2"]);
    assert_eq!(rc, 2, "{err}");
    assert!(err.contains("late.csv") && err.contains("after the run ends"), "{err}");
}

/// A force law that overflows gives no `inf` in any output: the run stops with exit 1 naming the
/// channel and the time, and writes nothing (before: exit 0, `inf` joint forces in `atb_channels.csv`
/// and `support inf N` in the summary).
#[test]
fn an_overflowing_force_law_writes_nothing_and_exits_1() {
    let d = scratch("overflow");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let seat = std::fs::read_to_string(root.join("seats/tower.ron")).unwrap();
    let cushion = "(1.0, 60.0), (2.0, 200.0)";
    assert!(seat.contains(cushion), "seats/tower.ron's cushion table changed: update this test");
    std::fs::write(d.join("huge.ron"), seat.replace(cushion, "(1.0, 1e300), (2.0, 1e301)")).unwrap();
    // the held settle meets the overflow first: the run stops there, naming the body and the time
    let (rc, err) = egress(&d, &["simulate", "--seat", "huge.ron", "--set", "duration_s=0.02", "--out", "r"]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("inf") && err.contains("diverged at t = -"), "{err}");
    assert!(!d.join("r").exists() && temporaries(&d).is_empty(), "{:?}", temporaries(&d));
    // without the settle the pulse run's output channels carry it
    let (rc, err) = egress(
        &d,
        &["simulate", "--seat", "huge.ron", "--no-settle", "--set", "duration_s=0.02", "--out", "r"],
    );
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("inf") && err.contains("nothing written"), "{err}");
    assert!(!d.join("r").exists() && temporaries(&d).is_empty(), "{:?}", temporaries(&d));
}
