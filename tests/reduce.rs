//! Figure 1 data reduction against closed-form oracles.
//!
//! Test signal: seat acceleration s(t) = a smooth 0.3 s pulse; occupant = s(t) + A sin(w t) for t >= 0
//! (both 0 before the trigger). The exact relative displacement is
//! d(t) = A t / w - A sin(w t) / w^2. With step h the trapezoid rule applied twice gives (module
//! docs of `egress::signal::reduce`) |d_h(t) - d(t)| <= h^2 (A w t + A w^2 t^2 / 2) / 12 (second order).

use egress::signal::cfc::Cfc;
use egress::signal::reduce::{reduce, ReduceOptions, Reduced};
use std::f64::consts::PI;

const A: f64 = 20.0; // relative acceleration amplitude [m/s^2]
const W: f64 = 2.0 * PI * 8.0; // its angular frequency [rad/s]
const T_PRE: f64 = 0.02; // pre-trigger window [s]
const T_END: f64 = 0.3; // record end [s]

/// Seat acceleration [m/s^2]: 15 g haversine pulse over 0..0.3 s, 0 before the trigger.
fn seat(t: f64) -> f64 {
    if t < 0.0 {
        0.0
    } else {
        15.0 * 9.80665 * 0.5 * (1.0 - (2.0 * PI * t / T_END).cos())
    }
}

fn rel(t: f64) -> f64 {
    if t < 0.0 {
        0.0
    } else {
        A * (W * t).sin()
    }
}

fn exact_disp(t: f64) -> f64 {
    A * t / W - A * (W * t).sin() / (W * W)
}

fn trapezoid_bound(h: f64, t: f64) -> f64 {
    h * h * (A * W * t + A * W * W * t * t / 2.0) / 12.0
}

/// (time, seat, occupant) at step `h`, with biases added to the whole of each channel.
fn record(h: f64, seat_bias: f64, occ_bias: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n_pre = (T_PRE / h).round() as i64;
    let n_post = (T_END / h).round() as i64;
    let t: Vec<f64> = (-n_pre..=n_post).map(|i| i as f64 * h).collect();
    let s = t.iter().map(|&t| seat(t) + seat_bias).collect();
    let o = t.iter().map(|&t| seat(t) + rel(t) + occ_bias).collect();
    (t, s, o)
}

fn run(h: f64, opts: ReduceOptions) -> Reduced {
    let (t, s, o) = record(h, 0.0, 0.0);
    reduce("test.csv", &t, &s, &o, &opts).unwrap()
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn max_error_vs_exact(r: &Reduced) -> f64 {
    let exact: Vec<f64> = r.time_s.iter().map(|&t| exact_disp(t)).collect();
    max_abs_diff(&r.cg_disp_m, &exact)
}

#[test]
fn output_covers_t_ge_0_and_starts_at_rest() {
    let h = 1e-3;
    let r = run(h, ReduceOptions::default());
    assert_eq!(r.pretrigger_samples, 20);
    assert_eq!(r.time_s.len(), 301);
    assert_eq!(r.time_s[0], 0.0);
    assert_eq!(r.cg_disp_m[0], 0.0);
    assert!(r.pretrigger_mean_seat_mps2.is_none() && r.pretrigger_mean_occupant_mps2.is_none());
    for (i, &t) in r.time_s.iter().enumerate() {
        assert!((r.seat_accel_mps2[i] - seat(t)).abs() <= 1e-12 * 150.0);
        assert!((r.rel_accel_mps2[i] - rel(t)).abs() <= 1e-12 * 150.0);
    }
    // Sign: a relative acceleration toward the seat pan (negative) gives a negative displacement.
    let (t, s, _) = record(h, 0.0, 0.0);
    let o: Vec<f64> = t.iter().zip(&s).map(|(&t, s)| s - if t >= 0.0 { 9.80665 } else { 0.0 }).collect();
    let down = reduce("test.csv", &t, &s, &o, &ReduceOptions::default()).unwrap();
    assert!(down.cg_disp_m[1..].iter().all(|&d| d < 0.0));
}

#[test]
fn displacement_within_trapezoid_bound() {
    for h in [1e-3, 1e-4] {
        let r = run(h, ReduceOptions::default());
        for (&t, &d) in r.time_s.iter().zip(&r.cg_disp_m) {
            let err = (d - exact_disp(t)).abs();
            assert!(
                err <= trapezoid_bound(h, t) + 1e-14,
                "h = {h}, t = {t}: error {err} > bound {}",
                trapezoid_bound(h, t)
            );
        }
    }
}

#[test]
fn halving_the_step_cuts_the_error_about_4x() {
    let e1 = max_error_vs_exact(&run(1e-3, ReduceOptions::default()));
    let e2 = max_error_vs_exact(&run(5e-4, ReduceOptions::default()));
    let ratio = e1 / e2;
    eprintln!("max error {e1:.3e} at h = 1 ms, {e2:.3e} at h = 0.5 ms, ratio {ratio:.3}");
    assert!((3.6..=4.4).contains(&ratio), "ratio {ratio}");
}

#[test]
fn pretrigger_mean_removal_cancels_constant_bias() {
    let h = 1e-4;
    let (bs, bo) = (0.37 * 9.80665, -1.9);
    let clean = run(h, ReduceOptions::default());
    let (t, s, o) = record(h, bs, bo);
    let opts = ReduceOptions { remove_pretrigger_mean: true, cfc: None };
    let r = reduce("test.csv", &t, &s, &o, &opts).unwrap();
    let (ms, mo) = (r.pretrigger_mean_seat_mps2.unwrap(), r.pretrigger_mean_occupant_mps2.unwrap());
    assert!((ms - bs).abs() <= 1e-12 * bs.abs(), "seat mean {ms} vs bias {bs}");
    assert!((mo - bo).abs() <= 1e-12 * bo.abs(), "occupant mean {mo} vs bias {bo}");
    let peak = clean.cg_disp_m.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let diff = max_abs_diff(&r.cg_disp_m, &clean.cg_disp_m);
    assert!(diff <= 1e-12 * peak, "biased-and-removed differs from clean by {diff} (peak {peak})");

    // Without removal the bias difference integrates to (bo - bs) t^2 / 2 (trapezoid is exact on it).
    let kept = reduce("test.csv", &t, &s, &o, &ReduceOptions::default()).unwrap();
    for ((&t, &dk), &dc) in r.time_s.iter().zip(&kept.cg_disp_m).zip(&clean.cg_disp_m) {
        let parabola = (bo - bs) * t * t / 2.0;
        assert!((dk - dc - parabola).abs() <= 1e-12 * (parabola.abs() + peak), "t = {t}");
    }
}

#[test]
fn filtered_reduction_keeps_a_slow_signal() {
    // 8 Hz is deep in the CFC 60 passband: gain deficit 1/(1 + (8/124.65)^4) ~ 2e-5, zero phase.
    let h = 1e-4;
    let (t, s, o) = record(h, 0.0, 0.0);
    let opts = ReduceOptions { remove_pretrigger_mean: false, cfc: Some(Cfc::Cfc60) };
    let r = reduce("test.csv", &t, &s, &o, &opts).unwrap();
    let peak = r.time_s.iter().fold(0.0_f64, |m, &t| m.max(exact_disp(t).abs()));
    let err = max_error_vs_exact(&r);
    eprintln!("CFC 60 reduction: max error {err:.3e} m, peak {peak:.3e} m");
    // Bound: 1e-4 of the peak, 5x the gain deficit plus room for the rounded kink at t = 0
    // (measured 7e-6 relative).
    assert!(err <= 1e-4 * peak, "error {err} vs peak {peak}");
    // The filter acts: the seat channel's kink at t = 0 is rounded off (filtered seat != raw seat).
    assert!(max_abs_diff(&r.seat_accel_mps2, &s[t.len() - r.time_s.len()..]) > 1e-6);
}

#[test]
fn bad_input_is_an_error() {
    let (t, s, o) = record(1e-3, 0.0, 0.0);
    let none = ReduceOptions::default();
    let mean = ReduceOptions { remove_pretrigger_mean: true, cfc: None };
    let filt = ReduceOptions { remove_pretrigger_mean: false, cfc: Some(Cfc::Cfc60) };

    assert!(reduce("f.csv", &t, &s[1..], &o, &none).is_err(), "length mismatch");
    assert!(reduce("f.csv", &t, &s, &o[1..], &none).is_err(), "length mismatch");
    let n = t.len();
    assert!(reduce("f.csv", &t[..21], &s[..21], &o[..21], &none).is_err(), "one sample at t >= 0");
    assert!(reduce("f.csv", &t[..20], &s[..20], &o[..20], &none).is_err(), "no sample at t >= 0");
    assert!(reduce("f.csv", &[], &[], &[], &none).is_err(), "empty");
    for k in 0..3 {
        let mut ch = [t.clone(), s.clone(), o.clone()];
        ch[k][n / 2] = f64::NAN;
        assert!(reduce("f.csv", &ch[0], &ch[1], &ch[2], &none).is_err(), "NaN in channel {k}");
    }
    let mut back = t.clone();
    back.swap(40, 41);
    assert!(reduce("f.csv", &back, &s, &o, &none).is_err(), "time not increasing");
    assert!(
        reduce("f.csv", &t[20..], &s[20..], &o[20..], &mean).is_err(),
        "mean removal without pre-trigger"
    );

    // 1e-5 relative jitter on one step: fine unfiltered, rejected for filtering (tolerance 1e-6).
    let mut jitter = t.clone();
    jitter[100] += 1e-5 * 1e-3;
    assert!(reduce("f.csv", &t, &s, &o, &filt).is_ok(), "uniform record filters");
    assert!(reduce("f.csv", &jitter, &s, &o, &none).is_ok(), "jitter without filter");
    let e = reduce("f.csv", &jitter, &s, &o, &filt).unwrap_err();
    assert!(e.to_string().contains("f.csv"), "error names the source: {e}");
    // 1 kHz sampling is too slow for CFC 1000 (needs > 4.155 kHz).
    let too_slow = ReduceOptions { remove_pretrigger_mean: false, cfc: Some(Cfc::Cfc1000) };
    let e = reduce("f.csv", &t, &s, &o, &too_slow).unwrap_err();
    assert!(
        e.to_string().starts_with("f.csv") && e.to_string().contains("too low"),
        "sample rate too low: {e}"
    );
}
