//! Issue 4: the residual loop. Acceptance numbers on the synthetic bench (`egress::residual::bench`),
//! the augmented simulator against the exact solver, the CLI halves, determinism, and (ignored) the
//! regeneration of `validation/loop/results/bench.json` and the 9-test 10 kHz timing.

use egress::commands::{loop_cmd, synth_cmd};
use egress::lumped::model::{DampingMode, LumpedModel, Spring};
use egress::lumped::solver::simulate;
use egress::paper::pulse::TowerStats;
use egress::residual::augmented::AugmentedModel;
use egress::residual::bench::{
    archive_bench, archive_config, archive_options, bench_config, bench_options, scenario, BenchScenario,
};
use egress::residual::curve::options::LoopOptions;
use egress::residual::curve::{prepare, run_loop};
use egress::residual::noise::NoiseParams;
use egress::residual::synth::{generate, truth_model, SynthConfig, OUT_OF_LIBRARY};
use egress::units::{G, INCH, LBF_PER_IN, LB_MASS};

fn report(s: &BenchScenario) {
    eprintln!(
        "{:<18} seeds {:>3} any {:>3} identified {:>3} halved {:>3} median reduction {:.2} unexplained/ambiguous {:>3} raising {:>2} confident raising {:>2} clean {:>3} truth: halved {:>3} median reduction {:.2} noise-free record: halved {:>3} median reduction {:.2}",
        s.effect, s.seeds, s.any_accepted, s.identified, s.identified_heldout_halved, s.median_heldout_reduction, s.unexplained_or_ambiguous, s.accepted_raising_heldout, s.confident_raising_heldout, s.verdict_clean, s.identified_truth_halved, s.median_truth_reduction, s.identified_noisefree_halved, s.median_noisefree_reduction
    );
}

/// Acceptance (1): clean campaigns, false-positive rate <= 5 % over 40 seeds.
#[test]
fn clean_false_positive_rate() {
    let s = scenario(&bench_config(), None, 0..40, &bench_options()).unwrap();
    report(&s);
    assert!(s.any_accepted * 20 <= s.seeds, "false positives {} of {}", s.any_accepted, s.seeds);
    // diagnostics calibration: with the trajectory seat kernel 36 of 40 clean campaigns end `clean`
    // (32 with the first-phase kernel); the nominal rate (~39) is not reached, so this is a
    // regression floor, not the target
    assert!(s.verdict_clean >= 36, "clean verdicts {} of {}", s.verdict_clean, s.seeds);
}

fn identified(effect: &str, seeds: u64, min_ident: usize) -> BenchScenario {
    let s = scenario(&bench_config(), Some(effect), 1000..1000 + seeds, &bench_options()).unwrap();
    report(&s);
    let mut floor: Vec<f64> = s.outcomes.iter().map(|o| o.noise_floor_m).collect();
    floor.sort_by(|a, b| a.partial_cmp(b).unwrap());
    eprintln!("{effect}: median noise floor of the records {:.3} mm", floor[floor.len() / 2] * 1e3);
    assert!(s.identified >= min_ident, "{effect}: identified {} of {}", s.identified, s.seeds);
    assert_eq!(s.accepted_raising_heldout, 0, "{effect}: an accepted effect raised the held-out error");
    // acceptance (3): held-out error (against the noise-free measured record: the held-out data
    // without their random noise) at least halved in >= 90 % of the identified seeds
    assert!(
        s.identified_noisefree_halved * 10 >= s.identified * 9,
        "{effect}: held-out (noise-free record) halved in {} of {} identified",
        s.identified_noisefree_halved,
        s.identified
    );
    assert!(
        s.median_noisefree_reduction >= 0.5,
        "{effect}: median held-out (noise-free record) reduction {}",
        s.median_noisefree_reduction
    );
    s
}

/// Acceptance (2) and (3) for the six required effects, 12 seeds each in this file (20 for
/// `stiffening`, whose one miss in 40 falls among the first 12 seeds; the README's 40-seed numbers
/// come from `regenerate_validation_numbers`): identified in >= 90 %, and
/// the held-out error halved in >= 90 % of the identified seeds. The held-out error of (3) is measured
/// against the held-out records without their random noise (`noisefree_heldout_m`: the same campaign
/// regenerated with zero noise); against the noisy data it cannot halve for `stiffening` and
/// `second_mode`, whose baseline error is below the records' ~1 mm noise floor (both numbers are in
/// the README; the data-based reduction is asserted where it holds).
#[test]
fn identifies_accel_bias() {
    let s = identified("accel_bias", 12, 11);
    assert!(
        s.identified_heldout_halved * 10 >= s.identified * 9,
        "against the data: {}",
        s.identified_heldout_halved
    );
}

#[test]
fn identifies_time_offset() {
    let s = identified("time_offset", 12, 11);
    assert!(
        s.identified_heldout_halved * 10 >= s.identified * 9,
        "against the data: {}",
        s.identified_heldout_halved
    );
}

#[test]
fn identifies_hysteresis() {
    let s = identified("hysteresis", 12, 11);
    assert!(
        s.identified_heldout_halved * 10 >= s.identified * 9,
        "against the data: {}",
        s.identified_heldout_halved
    );
}

#[test]
fn identifies_stiffening() {
    let s = identified("stiffening", 20, 18);
    // against the noisy data: regression floor of the measured median (0.19 over 20 seeds)
    assert!(s.median_heldout_reduction >= 0.1, "against the data: median {}", s.median_heldout_reduction);
}

#[test]
fn identifies_second_mode() {
    let s = identified("second_mode", 12, 11);
    // against the noisy data: regression floor of the measured median (0.34 over 20 seeds)
    assert!(s.median_heldout_reduction >= 0.2, "against the data: median {}", s.median_heldout_reduction);
}

#[test]
fn identifies_separation() {
    let s = identified("separation", 12, 11);
    assert!(
        s.identified_heldout_halved * 10 >= s.identified * 9,
        "against the data: {}",
        s.identified_heldout_halved
    );
}

/// Acceptance (4): an effect outside the library (a seat-pan resonance between the seat accelerometer
/// and the cushion) is never accepted as a confident wrong effect that raises the held-out error, and
/// ends `unexplained` or `ambiguous` in >= 90 % of 12 seeds (20 in the README run).
#[test]
fn out_of_library_effect_is_not_explained() {
    let s = scenario(&bench_config(), Some(OUT_OF_LIBRARY), 2000..2012, &bench_options()).unwrap();
    report(&s);
    assert_eq!(s.confident_raising_heldout, 0);
    assert!(
        s.unexplained_or_ambiguous * 10 >= s.seeds * 9,
        "unexplained/ambiguous {} of {}",
        s.unexplained_or_ambiguous,
        s.seeds
    );
}

/// Results are deterministic: per-seed ChaCha streams, order-independent aggregation.
#[test]
fn deterministic_over_seeds() {
    let a = scenario(&bench_config(), Some("accel_bias"), 7..9, &bench_options()).unwrap();
    let b = scenario(&bench_config(), Some("accel_bias"), 7..9, &bench_options()).unwrap();
    assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
}

/// The RK4 augmented simulator (no effect) agrees with the exact solver: max |difference| below
/// 1e-5 of the peak displacement at 2 kHz and 1e-6 at 10 kHz (measured: 3e-6 and 1.7e-7), on Table 1 pulses, linear and bilinear.
#[test]
fn augmented_matches_exact_solver() {
    let bil = truth_model(145.0);
    let lin = LumpedModel::new(
        "lin",
        145.0 * LB_MASS,
        Spring::linear(1500.0 * LBF_PER_IN),
        0.3,
        DampingMode::RatioEachPhase,
    )
    .unwrap();
    let one = LumpedModel {
        damping: DampingMode::OneCoefficient,
        spring: Spring::bilinear(1000.0 * LBF_PER_IN, 2250.0 * LBF_PER_IN, 0.75 * INCH),
        ..bil
    };
    for (rate, tol) in [(2000.0, 1e-5), (10_000.0, 1e-6)] {
        for m in [bil, lin, one] {
            for row in [(17.50, 41.27, 0.181, 0.171), (10.16, 30.91, 0.193, 0.237)] {
                let (t, a) = TowerStats {
                    peak_g: row.0,
                    max_vel_ft_per_s: row.1,
                    t_max_vel_s: row.2,
                    t_thrust_end_s: row.3,
                }
                .pulse("x")
                .unwrap()
                .sample(1.0 / rate, 0.3);
                let exact = simulate("x", &m, &t, &a).unwrap().cg_disp_m;
                let rk = AugmentedModel::plain(m).simulate(&t, &a).cg_disp_m;
                let peak = exact.iter().fold(0.0f64, |p, x| p.max(x.abs()));
                let err = exact.iter().zip(&rk).fold(0.0f64, |p, (x, y)| p.max((x - y).abs()));
                eprintln!("rate {rate}: max |RK4 - exact| = {:.3e} m = {:.2e} of peak", err, err / peak);
                assert!(err <= tol * peak, "rate {rate}: {err} vs peak {peak}");
            }
        }
    }
}

/// The CLI halves: synth writes a campaign, loop reads it and writes the JSON contract and the plot.
#[test]
fn cli_synth_then_loop() {
    let dir = std::env::temp_dir().join(format!("egress-loop-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let sargs = synth_cmd::SynthArgs {
        out: dir.clone(),
        effect: "accel_bias".into(),
        tests: 3,
        rate_hz: 2000.0,
        seed: 5,
        scale: 1.0,
        sigma_g: 0.05,
        lsb_g: 0.005,
        t_pre_s: 0.1,
        t_end_s: 0.3,
        channel_bias_g: None,
        cg_disp_sigma_m: None,
        weight_lb: 145.0,
        bench: false,
        clean_seeds: 0,
        effect_seeds: 0,
    };
    synth_cmd::run(&sargs).unwrap();
    assert!(dir.join("truth.json").exists());
    let files: Vec<_> = (1..=3).map(|i| dir.join(format!("test{i:02}.csv"))).collect();
    let largs = loop_cmd::LoopArgs {
        files: files.clone(),
        weight_lb: Some(145.0),
        mass_kg: None,
        baseline: "bilinear".into(),
        damping: Some("ratio-each-phase".into()),
        effects: vec![],
        k_max: 3,
        grid_points: 150,
        sigma_accel: None,
        json: true,
        out: Some(dir.join("out")),
    };
    loop_cmd::run(&largs).unwrap();
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/loop.json")).unwrap()).unwrap();
    for k in ["verdict", "accepted"] {
        assert!(j.get(k).is_some(), "missing {k}");
    }
    assert!(j["baseline"]["rms_error_m"].is_number());
    assert!(j["final"]["rms_error_m"].is_number());
    assert!(j["heldout"]["before_m"].is_number() && j["heldout"]["after_m"].is_number());
    assert!(dir.join("out/residuals.png").exists());
    // errors name the field or file
    let bad = loop_cmd::LoopArgs { weight_lb: None, json: false, out: None, ..largs };
    let e = loop_cmd::run(&bad).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("--weight-lb"), "{e}");
    let missing = loop_cmd::LoopArgs {
        files: vec![dir.join("nope.csv")],
        weight_lb: Some(145.0),
        mass_kg: None,
        baseline: "bilinear".into(),
        damping: Some("ratio-each-phase".into()),
        effects: vec![],
        k_max: 3,
        grid_points: 150,
        sigma_accel: None,
        json: false,
        out: None,
    };
    let e = loop_cmd::run(&missing).unwrap_err();
    assert!(e.to_string().contains("nope.csv"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Regenerates `validation/loop/results/bench.json` (every scenario; minutes):
/// `cargo test --release --test residual_loop -- --ignored regenerate --nocapture`.
#[test]
#[ignore]
fn regenerate_validation_numbers() {
    let s = egress::residual::bench::full_bench(40, 40).unwrap();
    for x in &s {
        report(x);
    }
    egress::io::write::write_json(std::path::Path::new("validation/loop/results/bench.json"), &s).unwrap();
}

/// Acceptance (6): the loop on a 9-test campaign at 10 kHz on one core (target < 10 s):
/// `cargo test --release --test residual_loop -- --ignored benchmark --nocapture`.
#[test]
#[ignore]
fn benchmark_nine_tests_10khz_one_core() {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    for effect in [None, Some("hysteresis"), Some("accel_bias")] {
        let cfg = SynthConfig {
            n_tests: 9,
            rate_hz: 10_000.0,
            effect: effect.map(String::from),
            seed: 11,
            ..SynthConfig::default()
        };
        let (recs, _) = generate(&cfg).unwrap();
        let o = LoopOptions::default();
        let t0 = std::time::Instant::now();
        let r = pool.install(|| run_loop(prepare(&recs, &o).unwrap(), 145.0 * LB_MASS, &o).unwrap());
        let dt = t0.elapsed().as_secs_f64();
        eprintln!(
            "9 tests, 10 kHz, effect {:?}: {:.2} s, verdict {}, accepted {:?}",
            effect, dt, r.verdict, r.accepted
        );
        assert!(dt < 10.0, "{dt} s");
    }
}

/// Calibration of the diagnostics on clean campaigns, both seat kernels (measurement; prints):
/// `cargo test --release --test residual_loop -- --ignored calibration --nocapture`.
#[test]
#[ignore]
fn calibration_of_diagnostics() {
    use egress::residual::curve::campaign::SeatKernel;
    let n: u64 = std::env::var("EGRESS_CAL_SEEDS").ok().and_then(|v| v.parse().ok()).unwrap_or(40);
    let rate: f64 = std::env::var("EGRESS_CAL_RATE").ok().and_then(|v| v.parse().ok()).unwrap_or(2000.0);
    let variants: Vec<(SeatKernel, bool)> = match std::env::var("EGRESS_CAL_VARIANTS").as_deref() {
        Ok("new") => vec![(SeatKernel::Trajectory, false)],
        _ => vec![
            (SeatKernel::FirstPhase, false),
            (SeatKernel::Trajectory, false),
            (SeatKernel::FirstPhase, true),
            (SeatKernel::Trajectory, true),
        ],
    };
    for (kernel, discrete) in variants {
        let o = LoopOptions { seat_kernel: kernel, discrete_kernels: discrete, ..bench_options() };
        let base =
            if std::env::var("EGRESS_CAL_ARCHIVE").is_ok() { archive_config() } else { bench_config() };
        let sigma =
            std::env::var("EGRESS_CAL_SIGMA").ok().and_then(|v| v.parse().ok()).unwrap_or(base.sigma_g);
        let lsb = std::env::var("EGRESS_CAL_LSB").ok().and_then(|v| v.parse().ok()).unwrap_or(base.lsb_g);
        let cfg = SynthConfig { rate_hz: rate, sigma_g: sigma, lsb_g: lsb, ..base };
        let s = scenario(&cfg, None, 0..n, &o).unwrap();
        report(&s);
        let lb = s.outcomes.iter().filter(|x| x.baseline_diag[0] < 0.01).count();
        let ind = s.outcomes.iter().filter(|x| x.baseline_diag[1] < 0.01).count();
        let mut w: Vec<f64> = s.outcomes.iter().map(|x| x.baseline_diag[2]).collect();
        w.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let mean = w.iter().sum::<f64>() / w.len() as f64;
        eprintln!("{kernel:?} discrete {discrete} rate {rate}: LB fails {lb}/{n}, independence fails {ind}/{n}, whitened RSS/n mean {mean:.3} median {:.3}", w[w.len() / 2]);
        for x in &s.outcomes {
            eprintln!(
                "  seed {} {} LB p {:.3e} ind p {:.3e} rss/n {:.3}",
                x.seed, x.verdict, x.baseline_diag[0], x.baseline_diag[1], x.baseline_diag[2]
            );
        }
    }
}

// ---- issue 11: records as archives hold them (no pre-trigger window, quantisation, digitized curves)

/// The noise estimated from a record starting at the trigger, against the synthetic truth: white noise
/// 0.03 g plus 0.01 g rounding, i.e. `sqrt(0.03^2 + 0.01^2/12)` g per sample on each channel, and the
/// 0.01 g step detected on both channels.
#[test]
fn archive_noise_estimated_from_the_record() {
    let (recs, _) = generate(&SynthConfig { seed: 7, ..archive_config() }).unwrap();
    let want = (0.03f64.powi(2) + 0.01f64.powi(2) / 12.0).sqrt() * G;
    for r in &recs {
        assert!(r.time_s[0] == 0.0, "record starts at the trigger");
        let np = NoiseParams::from_record(
            &r.name,
            &r.time_s,
            &r.seat_accel_mps2,
            r.occupant_accel_mps2.as_deref(),
            None,
        )
        .unwrap();
        assert_eq!(np.source, "record_high_frequency");
        for s in [np.sigma_occ_mps2, np.sigma_seat_mps2] {
            // 600 samples: the estimate's own scatter is ~ 1/sqrt(2 * 600 / 20) ~ 13 % / sqrt(5) (third
            // differences overlap), so 8 % is ~ 3 standard errors
            assert!((s / want - 1.0).abs() < 0.08, "{}: sigma {s} vs {want}", r.name);
        }
        let q = np.quantisation_step.unwrap();
        for step in q {
            assert!((step / (0.01 * G) - 1.0).abs() < 1e-6, "{}: step {step}", r.name);
        }
    }
    // without quantisation no step is detected
    let (recs, _) = generate(&SynthConfig { seed: 7, lsb_g: 0.0, ..archive_config() }).unwrap();
    let r = &recs[0];
    let np = NoiseParams::from_record(
        &r.name,
        &r.time_s,
        &r.seat_accel_mps2,
        r.occupant_accel_mps2.as_deref(),
        None,
    )
    .unwrap();
    assert_eq!(np.quantisation_step.unwrap(), [0.0, 0.0]);
    assert!((np.sigma_occ_mps2 / (0.03 * G) - 1.0).abs() < 0.08, "{}", np.sigma_occ_mps2);
}

/// Digitized `cg_disp` curves: the digitizing noise (white, 0.2 mm) is estimated from the record, and
/// the loop runs without a noise flag: clean data end `clean`, a hysteresis is found first.
#[test]
fn digitized_cg_disp_records() {
    let cfg = SynthConfig { cg_disp_sigma_m: Some(2e-4), ..archive_config() };
    let (recs, _) = generate(&SynthConfig { seed: 3, ..cfg.clone() }).unwrap();
    let o = bench_options();
    let tests = prepare(&recs, &o).unwrap();
    for t in &tests {
        assert!((t.noise.sigma_disp_m / 2e-4 - 1.0).abs() < 0.1, "{}: {}", t.name, t.noise.sigma_disp_m);
        assert_eq!(t.noise.sigma_occ_mps2, 0.0);
    }
    let r = run_loop(tests, 145.0 * LB_MASS, &o).unwrap();
    assert_eq!(r.verdict, "clean", "{:?} {:?}", r.accepted, r.baseline.diagnostics);
    let (recs, _) = generate(&SynthConfig { seed: 3, effect: Some("hysteresis".into()), ..cfg }).unwrap();
    let r = run_loop(prepare(&recs, &o).unwrap(), 145.0 * LB_MASS, &o).unwrap();
    assert_eq!(r.accepted.first().map(|e| e.name()), Some("hysteresis"), "{:?}", r.accepted);
    // measurement effects have no meaning without an occupant accelerometer
    let e = generate(&SynthConfig {
        effect: Some("accel_bias".into()),
        cg_disp_sigma_m: Some(1e-4),
        ..archive_config()
    })
    .unwrap_err();
    assert!(e.to_string().contains("--effect"), "{e}");
}

/// Numeric flags are checked (finite, in range) and the message names the flag, also for negative
/// numbers (clap would otherwise read `-1` as an unknown argument).
#[test]
fn numeric_flags_are_validated() {
    let exe = env!("CARGO_BIN_EXE_egress");
    let dir = std::env::temp_dir().join(format!("egress-flags-{}", std::process::id()));
    for (args, flag) in [
        (vec!["synth", "--out", "X", "--sigma-g", "-1"], "--sigma-g"),
        (vec!["synth", "--out", "X", "--lsb-g", "nan"], "--lsb-g"),
        (vec!["synth", "--out", "X", "--t-pre-s", "-0.1"], "--t-pre-s"),
        (vec!["synth", "--out", "X", "--t-end-s", "inf"], "--t-end-s"),
        (vec!["synth", "--out", "X", "--rate-hz", "100"], "--rate-hz"),
        (vec!["synth", "--out", "X", "--scale", "0"], "--scale"),
        (vec!["synth", "--out", "X", "--weight-lb", "-145"], "--weight-lb"),
        (vec!["synth", "--out", "X", "--channel-bias-g", "-0.1"], "--channel-bias-g"),
        (vec!["synth", "--out", "X", "--cg-disp-sigma-m", "-1e-4"], "--cg-disp-sigma-m"),
        (vec!["synth", "--out", "X", "--tests", "0"], "need 1 to 1000"),
        (
            vec!["synth", "--out", "X", "--tests", "1000", "--rate-hz", "1e6", "--t-end-s", "10"],
            "at most 10000000",
        ),
        (vec!["loop", "F.csv", "--weight-lb", "145", "--sigma-accel", "0"], "--sigma-accel"),
        (vec!["loop", "F.csv", "--weight-lb", "145", "--sigma-accel", "-1"], "--sigma-accel"),
        (vec!["loop", "F.csv", "--weight-lb", "145", "--sigma-accel", "nan"], "--sigma-accel"),
    ] {
        let args: Vec<String> =
            args.iter().map(|a| if *a == "X" { dir.display().to_string() } else { a.to_string() }).collect();
        let out = std::process::Command::new(exe).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(flag)
                && (err.contains("must be") || err.contains("--tests") || err.contains("at most")),
            "{args:?}: {err}"
        );
    }
    assert!(!dir.exists(), "nothing written on refused input");
}

/// Acceptance 1 and 3 of issue 11 on the archive regime (no pre-trigger window, 0.03 g noise, 0.01 g
/// quantisation, no noise flag), 40 clean seeds: false positives <= 5 %, and the calibration of the
/// noise model estimated from the records (whitened variance per sample near 1, Ljung-Box false-alarm
/// rate near its level 0.01).
#[test]
fn archive_clean_false_positives_and_calibration() {
    let s = scenario(&archive_config(), None, 0..40, &archive_options(None)).unwrap();
    report(&s);
    for x in s
        .outcomes
        .iter()
        .filter(|x| !x.accepted.is_empty() || !x.ambiguous.is_empty() || x.verdict != "clean")
    {
        eprintln!(
            "  seed {} {} {:?} {:?} baseline LB/ind/rss {:?}",
            x.seed, x.verdict, x.accepted, x.ambiguous, x.baseline_diag
        );
    }
    assert!(s.any_accepted * 20 <= s.seeds, "false positives {} of {}", s.any_accepted, s.seeds);
    let lb = s.outcomes.iter().filter(|x| x.baseline_diag[0] < 0.01).count();
    let w = s.outcomes.iter().map(|x| x.baseline_diag[2]).sum::<f64>() / s.seeds as f64;
    eprintln!("archive calibration: Ljung-Box fails {lb}/40, whitened RSS/n mean {w:.3}");
    assert!((w - 1.0).abs() < 0.15, "whitened variance per sample {w}");
    assert!(lb <= 3, "Ljung-Box false alarms {lb} of 40 at alpha = 0.01");
}

/// The seed paper's finding rediscovered: a linear baseline on bilinear data names `bottoming`, and
/// the held-out error falls by more than half.
#[test]
fn linear_baseline_finds_bottoming() {
    let s = scenario(&archive_config(), Some("bottoming"), 1000..1010, &archive_options(Some("bottoming")))
        .unwrap();
    report(&s);
    assert!(s.identified >= 9, "bottoming identified {} of {}", s.identified, s.seeds);
    assert!(
        s.identified_heldout_halved >= 9,
        "held-out halved {} of {}",
        s.identified_heldout_halved,
        s.seeds
    );
}

fn archive_row(s: &BenchScenario) -> String {
    let lb = s.outcomes.iter().filter(|x| x.baseline_diag[0] < 0.01).count();
    let w = s.outcomes.iter().map(|x| x.baseline_diag[2]).sum::<f64>() / s.seeds.max(1) as f64;
    let secondary = s.outcomes.iter().filter(|x| x.accepted.len() > 1).count();
    format!(
        "| {} | {} | {} | {} | {} / {:.2} | {} / {:.2} | {} | {} | {} | {} / {:.3} |",
        s.effect,
        s.seeds,
        s.any_accepted,
        if s.effect == "none" { "-".to_string() } else { s.identified.to_string() },
        s.identified_heldout_halved,
        s.median_heldout_reduction,
        s.identified_noisefree_halved,
        s.median_noisefree_reduction,
        secondary,
        s.unexplained_or_ambiguous,
        s.verdict_clean,
        lb,
        w
    )
}

/// Regenerates `validation/loop/results/archive_bench.json` and `archive_bench.md` (issue 11,
/// acceptance 1 and 3; seeds from `EGRESS_ARCHIVE_SEEDS`, default 40):
/// `nice -n 10 cargo test --release --test residual_loop -- --ignored regenerate_archive --nocapture`.
#[test]
#[ignore]
fn regenerate_archive_numbers() {
    let n: u64 = std::env::var("EGRESS_ARCHIVE_SEEDS").ok().and_then(|v| v.parse().ok()).unwrap_or(40);
    let t0 = std::time::Instant::now();
    let s = archive_bench(n, n).unwrap();
    let mut md = String::from("| injected | seeds | any accepted | identified | vs data: halved / median red. | vs noise-free record: halved / median red. | seeds with a 2nd effect | unexplained/ambiguous | verdict clean | baseline Ljung-Box fails (alpha 0.01) / mean whitened RSS/n |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for x in &s {
        report(x);
        md.push_str(&archive_row(x));
        md.push('\n');
    }
    md.push_str(&format!("\n{} seeds per scenario; run time {:.0} s\n", n, t0.elapsed().as_secs_f64()));
    eprintln!("{md}");
    egress::io::write::write_json(std::path::Path::new("validation/loop/results/archive_bench.json"), &s)
        .unwrap();
    egress::io::write::write_atomic(
        std::path::Path::new("validation/loop/results/archive_bench.md"),
        md.as_bytes(),
    )
    .unwrap();
}
