//! Random pulse spans and sample rates driven through the size bounds of `src/limits.rs` (issue 23):
//! whatever the span and the rate, nothing panics or aborts; a pulse is either accepted, and then
//! what it allocates is within the bound, or refused with an input error (exit 2) naming the bound.
//! The spans run from 0.1 ms to 11 days and the rates from 10 Hz to 10 MHz, so that both sides of
//! every bound are drawn. A pulse whose row count is too large to write in a test keeps its first
//! rows at its rate and its last row at its span (a record with a gap), which asks the seat-motion
//! grid for the same span.

use std::cell::Cell;
use std::path::PathBuf;
use std::process::Command;

use egress::io::testdata::parse_pulse_csv;
use egress::limits::{count, csv_rows, MAX_SAMPLES, MAX_SEAT_GRID_POINTS};
use egress::model::seat_motion::{check_grid, SeatMotion, MAX_STEP_S};
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// Rows written for a drawn pulse: all of them up to this many, else this many at the rate plus the
/// last one at the span.
const MAX_WRITTEN_ROWS: usize = 2000;

/// Accepted pulses with more grid points than this are not integrated by the in-process property
/// (their count is checked); the `simulate` property integrates such pulses whole.
const INTEGRATED_POINTS: f64 = 100_000.0;

/// The CSV text of a pulse over `span_s` sampled at `rate_hz` (see the module documentation), and the
/// number of rows it has.
fn pulse_csv(span_s: f64, rate_hz: f64) -> (String, usize) {
    let n_true = (span_s * rate_hz).floor() + 1.0;
    let mut times: Vec<f64> =
        (0..(n_true.min(MAX_WRITTEN_ROWS as f64) as usize)).map(|i| i as f64 / rate_hz).collect();
    if times.last().is_some_and(|&t| t < span_s) {
        times.push(span_s);
    }
    if times.len() < 2 {
        times = vec![0.0, span_s];
    }
    let mut text = String::from("time[s],seat_accel[g]\n");
    for (i, t) in times.iter().enumerate() {
        text.push_str(&format!("{t:e},{}\n", if i % 2 == 1 { 10.0 } else { 0.0 }));
    }
    (text, times.len())
}

/// The seat-motion grid points `time_s` asks for, counted here independently of the library: each
/// interval cut into steps of at most [`MAX_STEP_S`], plus the first sample.
fn grid_points(time_s: &[f64]) -> f64 {
    1.0 + time_s.windows(2).map(|w| ((w[1] - w[0]) / MAX_STEP_S).ceil().max(1.0)).sum::<f64>()
}

fn runner(cases: u32) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[23; 32]))
}

/// Spans 1e-4 s to 1e6 s and rates 10 Hz to 1e7 Hz, uniform in their logarithms.
fn span_and_rate() -> impl Strategy<Value = (f64, f64)> {
    (-4.0f64..6.0, 1.0f64..7.0).prop_map(|(s, r)| (10f64.powf(s), 10f64.powf(r)))
}

#[test]
fn random_spans_and_rates_are_accepted_within_the_bounds_or_refused_naming_them() {
    let accepted = Cell::new(0);
    let refused = Cell::new(0);
    runner(400)
        .run(&span_and_rate(), |(span, rate)| {
            let (text, rows) = pulse_csv(span, rate);
            let rec = parse_pulse_csv("pulse.csv", "pulse", &text)
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(rec.time_s.len(), rows);
            let want = grid_points(&rec.time_s);
            if (INTEGRATED_POINTS..=MAX_SEAT_GRID_POINTS as f64).contains(&want) {
                // accepted, and too long to integrate here in a debug build: the count alone
                accepted.set(accepted.get() + 1);
                prop_assert_eq!(check_grid(&rec.time_s), Ok(want as usize));
                return Ok(());
            }
            let motion =
                SeatMotion::along(Vector3::new(0.0, 0.0, -1.0), rec.time_s.clone(), &rec.seat_accel_mps2);
            match motion {
                Ok(m) => {
                    accepted.set(accepted.get() + 1);
                    prop_assert!(want <= MAX_SEAT_GRID_POINTS as f64, "accepted {want} grid points");
                    prop_assert_eq!(check_grid(&rec.time_s), Ok(want as usize));
                    prop_assert_eq!(m.time_s().len(), rows);
                }
                Err(e) => {
                    refused.set(refused.get() + 1);
                    prop_assert!(want > MAX_SEAT_GRID_POINTS as f64, "refused {want} grid points: {e}");
                    prop_assert_eq!(e.exit_code(), 2);
                    let msg = e.to_string();
                    prop_assert!(msg.contains("MAX_SEAT_GRID_POINTS") && msg.contains("time_s"), "{}", msg);
                }
            }
            // the same span and rate as a tower pulse's --duration and --dt (`lumped`, `dri`)
            match count("--duration", span, 1.0 / rate, MAX_SAMPLES, "samples") {
                Ok(n) => prop_assert!(n <= MAX_SAMPLES, "{n} samples accepted"),
                Err(e) => {
                    prop_assert!(
                        span * rate > MAX_SAMPLES as f64 * (1.0 - 1e-12),
                        "{span} s x {rate} Hz refused: {e}"
                    );
                    prop_assert_eq!(e.exit_code(), 2);
                    prop_assert!(e.to_string().contains(&format!("at most {MAX_SAMPLES}")), "{}", e);
                }
            }
            Ok(())
        })
        .unwrap();
    // both sides of the bound were drawn
    let (accepted, refused) = (accepted.get(), refused.get());
    assert!(accepted > 50 && refused > 50, "accepted {accepted}, refused {refused}");
}

#[test]
fn a_csv_with_more_rows_than_the_bound_is_refused_before_its_rows_are_parsed() {
    let mut text = String::from("time[s],seat_accel[g]\n");
    text.push_str(&"0,0\n".repeat(MAX_SAMPLES + 1));
    let e = csv_rows("big.csv", &text).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    let msg = e.to_string();
    assert!(
        msg.starts_with("big.csv:") && msg.contains("10000001 rows") && msg.contains("MAX_SAMPLES"),
        "{msg}"
    );
    // the parser refuses it the same way, before the (non-increasing) times are looked at
    let e = parse_pulse_csv("big.csv", "big", &text).unwrap_err();
    assert!(e.to_string().contains("MAX_SAMPLES"), "{e}");
}

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pulse_bounds").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn simulate_on_random_spans_and_rates_exits_0_or_2_and_never_aborts() {
    let d = dir("simulate");
    let seen = Cell::new([false; 2]);
    // few cases: an accepted one integrates up to 200 s of seat motion in a debug build
    runner(10)
        .run(&span_and_rate(), |(span, rate)| {
            let (text, _) = pulse_csv(span, rate);
            let csv = d.join("pulse.csv");
            std::fs::write(&csv, text).unwrap();
            let out = d.join("run");
            let _ = std::fs::remove_dir_all(&out);
            let o = Command::new(env!("CARGO_BIN_EXE_egress"))
                .args(["simulate", "--no-settle", "--duration", "0.001", "--pulse"])
                .arg(&csv)
                .arg("--out")
                .arg(&out)
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            // a signal (an abort on a failed allocation, a kill) has no exit code
            prop_assert!(o.status.code().is_some(), "killed by a signal: {}", err);
            prop_assert!(!err.contains("panicked"), "{}", err);
            let refused = grid_points(
                &parse_pulse_csv("p", "p", &std::fs::read_to_string(&csv).unwrap()).unwrap().time_s,
            ) > MAX_SEAT_GRID_POINTS as f64;
            if refused {
                prop_assert_eq!(o.status.code(), Some(2), "{}", err);
                prop_assert!(err.contains("pulse.csv") && err.contains("MAX_SEAT_GRID_POINTS"), "{}", err);
                prop_assert!(!out.exists(), "a refused run left {}", out.display());
            } else {
                prop_assert_eq!(o.status.code(), Some(0), "{}", err);
            }
            let mut both = seen.get();
            both[usize::from(refused)] = true;
            seen.set(both);
            Ok(())
        })
        .unwrap();
    assert_eq!(seen.get(), [true, true], "both an accepted and a refused pulse were drawn");
}
