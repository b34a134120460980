//! SAE J211 CFC filter: against the independent crashmetrics 0.6.0 fixture
//! (`validation/cfc/README.md`), DC gain, J211 corridor at the corner frequencies, and bad input.

use egress::signal::cfc::{cfc_filter, Cfc};
use std::f64::consts::PI;

const CLASSES: [Cfc; 4] = [Cfc::Cfc60, Cfc::Cfc180, Cfc::Cfc600, Cfc::Cfc1000];

/// Fixture columns: time, input, cfc60, cfc180, cfc600, cfc1000 (one Vec per column).
fn fixture() -> Vec<Vec<f64>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/cfc_crashmetrics.csv");
    let mut rdr = csv::Reader::from_path(path).expect("open fixture");
    let header: Vec<String> = rdr.headers().unwrap().iter().map(str::to_owned).collect();
    assert_eq!(header, ["time[s]", "input", "cfc60", "cfc180", "cfc600", "cfc1000"]);
    let mut cols = vec![Vec::new(); header.len()];
    for rec in rdr.records() {
        for (col, field) in cols.iter_mut().zip(rec.unwrap().iter()) {
            col.push(field.parse::<f64>().unwrap());
        }
    }
    cols
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn matches_crashmetrics_at_all_classes() {
    let cols = fixture();
    let (t, x) = (&cols[0], &cols[1]);
    assert_eq!(t.len(), 3001);
    // Same sample interval as the reference derives from the time column.
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let peak = max_abs(x);
    for (cfc, reference) in CLASSES.iter().zip(&cols[2..]) {
        let y = cfc_filter(x, dt, *cfc).unwrap();
        assert_eq!(y.len(), reference.len());
        let err = y.iter().zip(reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        eprintln!("CFC {}: max |egress - crashmetrics| = {err:.3e} (peak |x| = {peak:.3})", cfc.class());
        assert!(err <= 1e-6 * peak, "CFC {}: max abs error {err} > 1e-6 x peak {peak}", cfc.class());
    }
}

#[test]
fn dc_signal_passes_unchanged() {
    let x = vec![-3.25; 2000];
    for cfc in CLASSES {
        let y = cfc_filter(&x, 1e-4, cfc).unwrap();
        let err = y.iter().map(|v| (v + 3.25).abs()).fold(0.0, f64::max);
        assert!(err <= 1e-12, "CFC {}: DC error {err}", cfc.class());
    }
}

/// Steady-state gain [dB] and phase [rad] at `f_hz`: filter a 1 s sine at 50 kHz and least-squares
/// fit the sine and cosine components at `f_hz` over the middle half of the record.
fn response(cfc: Cfc, f_hz: f64) -> (f64, f64) {
    let dt = 2e-5;
    let n = 50_000;
    let w = 2.0 * PI * f_hz;
    let x: Vec<f64> = (0..n).map(|i| (w * i as f64 * dt).sin()).collect();
    let y = cfc_filter(&x, dt, cfc).unwrap();
    let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (i, yi) in y.iter().enumerate().take(3 * n / 4).skip(n / 4) {
        let (s, c) = (w * i as f64 * dt).sin_cos();
        ss += s * s;
        sc += s * c;
        cc += c * c;
        ys += yi * s;
        yc += yi * c;
    }
    let det = ss * cc - sc * sc;
    let (a, b) = ((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
    (20.0 * (a * a + b * b).sqrt().log10(), b.atan2(a))
}

/// J211-1 Figure 1 corridor (as recalled, see validation/cfc/README.md): +0.5/-1 dB at F_H
/// (= class number) and +0.5/-4 dB at F_N (`cutoff_hz`, 1.65 x class).
#[test]
fn response_within_j211_corridor_at_corners() {
    for cfc in CLASSES {
        let (at_fh, phase_fh) = response(cfc, cfc.passband_hz());
        let (at_fn, phase_fn) = response(cfc, cfc.cutoff_hz());
        eprintln!("CFC {}: {at_fh:.3} dB at F_H, {at_fn:.3} dB at F_N", cfc.class());
        assert!((-1.0..=0.5).contains(&at_fh), "CFC {}: {at_fh} dB at F_H", cfc.class());
        assert!((-4.0..=0.5).contains(&at_fn), "CFC {}: {at_fn} dB at F_N", cfc.class());
        assert!(at_fn < at_fh, "CFC {}: response must fall from F_H to F_N", cfc.class());
        // Forward-backward filtering is zero phase.
        assert!(
            phase_fh.abs() < 1e-6 && phase_fn.abs() < 1e-6,
            "CFC {}: phase {phase_fh}, {phase_fn}",
            cfc.class()
        );
    }
}

#[test]
fn class_numbers_round_trip() {
    for cfc in CLASSES {
        assert_eq!(Cfc::from_class(cfc.class()).unwrap(), cfc);
    }
    assert!(Cfc::from_class(100).is_err());
    assert_eq!(Cfc::Cfc1000.cutoff_hz(), 1650.0);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let ok = vec![1.0; 100];
    assert!(cfc_filter(&[], 1e-4, Cfc::Cfc60).is_err(), "empty");
    assert!(cfc_filter(&[1.0, 2.0], 1e-4, Cfc::Cfc60).is_err(), "too short");
    let mut nan = ok.clone();
    nan[7] = f64::NAN;
    assert!(cfc_filter(&nan, 1e-4, Cfc::Cfc60).is_err(), "NaN sample");
    let mut inf = ok.clone();
    inf[0] = f64::INFINITY;
    assert!(cfc_filter(&inf, 1e-4, Cfc::Cfc60).is_err(), "infinite sample");
    for dt in [0.0, -1e-4, f64::NAN, f64::INFINITY] {
        assert!(cfc_filter(&ok, dt, Cfc::Cfc60).is_err(), "dt = {dt}");
    }
    // CFC 1000 needs fs > 4.155 kHz: 4 kHz fails, 4.2 kHz passes.
    assert!(cfc_filter(&ok, 1.0 / 4000.0, Cfc::Cfc1000).is_err(), "fs too low");
    assert!(cfc_filter(&ok, 1.0 / 4200.0, Cfc::Cfc1000).is_ok(), "fs just high enough");
    // Exactly at the limit wd T / 2 = pi/2.
    assert!(cfc_filter(&ok, 1.0 / (2.0 * 2.0775 * 60.0), Cfc::Cfc60).is_err(), "fs at the limit");
}
