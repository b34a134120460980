//! Issue 12 item 5, acceptance 5: `egress compare` fits only inside its window, and gives the
//! overlay and the table on the tower pulse and on ACES II.

use egress::outputs::simulate::simulate;
use egress::outputs::simulation::Simulation;
use egress::spec::scenario::{PulseChoice, ScenarioSpec};
use egress::studies::compare::{compare, compare_curves, FitWindow};

/// GEBOD 50th in the tower seat on a Table 1-style tower pulse (the `simulate --help` example).
fn tower_run() -> Simulation {
    let mut spec = ScenarioSpec::default_for("gebod-50m", "tower");
    spec.pulse = PulseChoice::Tower(egress::paper::pulse::TowerStats {
        peak_g: 15.5,
        max_vel_ft_per_s: 45.5,
        t_max_vel_s: 0.170,
        t_thrust_end_s: 0.169,
    });
    spec.allow_unsettled = true;
    simulate(&spec, "tower").unwrap()
}

#[test]
fn fit_window_parses_and_refuses_nonsense() {
    assert_eq!(FitWindow::parse("0.25").unwrap(), FitWindow { start_s: 0.0, end_s: 0.25 });
    assert_eq!(FitWindow::parse("0,0.25").unwrap(), FitWindow { start_s: 0.0, end_s: 0.25 });
    assert!(FitWindow::parse("all").unwrap().end_s.is_infinite());
    for bad in ["0.1,0.25", "x", "-1", "0,1,2", "inf"] {
        let e = FitWindow::parse(bad).unwrap_err();
        assert!(e.to_string().contains("--fit-window"), "{bad}: {e}");
        assert_eq!(e.exit_code(), 2, "{bad}");
    }
    let w = FitWindow { start_s: 0.0, end_s: 0.2 };
    let t: Vec<f64> = (0..=10).map(|i| i as f64 * 0.05).collect();
    assert_eq!(w.range(&t), 0..5);
}

#[test]
fn the_fit_sees_only_the_window_and_leaves_the_separation_out() {
    let s = tower_run();
    let c = compare(&s, None).unwrap();
    // default window: the later of thrust end and the time of max velocity (0.170 s) + 20 ms
    assert!((c.window.end_s - 0.190).abs() < 1e-12, "{:?}", c.window);
    let inside = s.record.time_s.iter().filter(|&&t| t <= 0.190 + 1e-12).count();
    assert_eq!(c.window_samples, inside);
    assert_eq!(c.linear.n_samples, inside);
    assert_eq!(c.bilinear.n_samples, inside);
    // the oracle: replace every sample after the window by nonsense; the fits do not change by a bit
    let mut junk = s.cg_disp_m.clone();
    for (d, t) in junk.iter_mut().zip(&s.record.time_s) {
        if *t > c.window.end_s {
            *d = 0.3 * (t * 97.0).sin();
        }
    }
    let c2 =
        compare_curves("junk", &s.record.time_s, &s.seat_accel_mps2, &junk, c.mass_kg, c.window).unwrap();
    assert_eq!(c.linear.params, c2.linear.params);
    assert_eq!(c.bilinear.params, c2.bilinear.params);
    // the whole run, separation included, fits something else, and worse inside the window
    let all = compare(&s, Some(FitWindow::parse("all").unwrap())).unwrap();
    let k = |c: &egress::studies::compare::Comparison| c.linear.params["k_N_per_m"];
    eprintln!(
        "linear k: window {:.0} lb/in, whole run {:.0} lb/in; bilinear k1: window {:.0}, whole run {:.0} lb/in",
        k(&c) / egress::units::LBF_PER_IN,
        k(&all) / egress::units::LBF_PER_IN,
        c.bilinear.params["k1_N_per_m"] / egress::units::LBF_PER_IN,
        all.bilinear.params["k1_N_per_m"] / egress::units::LBF_PER_IN
    );
    assert!((k(&c) / k(&all) - 1.0).abs() > 0.2, "{} vs {}", k(&c), k(&all));
    let in_window = |cmp: &egress::studies::compare::Comparison, model: &str| {
        let w = c.window.range(&cmp.time_s);
        let i = cmp.errors.iter().position(|e| e.model == model).unwrap();
        let r: f64 = cmp.curves_m[i][w.clone()]
            .iter()
            .zip(&cmp.multibody_m[w.clone()])
            .map(|(a, b)| (a - b).powi(2))
            .sum();
        (r / w.len() as f64).sqrt()
    };
    for m in ["fitted linear", "fitted bilinear"] {
        assert!(in_window(&c, m) < in_window(&all, m), "{m}: {} vs {}", in_window(&c, m), in_window(&all, m));
        // and the table's number is that RMS
        let e = c.errors.iter().find(|e| e.model == m).unwrap();
        assert!((e.rms_window_mm - in_window(&c, m) * 1e3).abs() < 1e-9);
    }
    // the table holds the fits and Table 2's four human rows, linear and bilinear
    assert_eq!(c.errors.len(), 2 + 8);
    assert!(c.markdown().contains("Table 2 sim-F18ECQK bilinear"));
}

#[test]
fn compare_command_writes_overlay_and_table_on_aces2() {
    let dir = std::env::temp_dir().join(format!("egress-compare-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["compare", "--set", "duration_s=0.3", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["overlay.png", "residuals.png", "errors.csv", "errors.md", "compare.json", "run/cg.csv"] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    let csv = std::fs::read_to_string(dir.join("errors.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 10);
    assert!(csv.starts_with("model,k1[lb/in]"));
    let _ = std::fs::remove_dir_all(&dir);
}
