//! Acceptance (issue 2, item 5): the paper reproduction. Independent checks of the reconstructed pulses
//! against Table 1's statistics, and regression checks of the reported comparison.

use egress::paper::data::{table1, table2};
use egress::studies::reproduce::run;
use egress::units::{FOOT, G};

#[test]
fn reconstructed_pulses_honour_table1_statistics() {
    for row in table1().unwrap() {
        let p = row.stats.pulse(&row.test).unwrap();
        // peak acceleration
        let peak = p.points.iter().map(|q| q.1).fold(f64::MIN, f64::max);
        assert!((peak / G - row.stats.peak_g).abs() < 1e-12, "{}: peak", row.test);
        // velocity at t_max_vel: exact trapezoid integral of the piecewise-linear pulse
        let tv = row.stats.t_max_vel_s;
        let mut v = 0.0;
        for w in p.points.windows(2) {
            let (t0, a0) = w[0];
            let (t1, a1) = w[1];
            if t0 >= tv {
                break;
            }
            let te = t1.min(tv);
            let ae = a0 + (a1 - a0) * (te - t0) / (t1 - t0);
            v += 0.5 * (a0 + ae) * (te - t0);
        }
        assert!(
            (v / FOOT - row.stats.max_vel_ft_per_s).abs() < 1e-9,
            "{}: velocity {} ft/s",
            row.test,
            v / FOOT
        );
        // the acceleration crosses zero at t_max_vel (max velocity) and is negative after
        assert!(
            p.accel_mps2(tv).abs() < 1e-9 && p.accel_mps2(tv + 1e-3) < 0.0 && p.accel_mps2(tv - 1e-3) > 0.0
        );
    }
}

#[test]
fn table2_files_hold_the_paper_values() {
    let cases = table2().unwrap();
    assert_eq!(cases.len(), 6);
    let c = &cases[0];
    assert_eq!(c.id, "tower-145lb");
    assert!((c.bilinear.mass_kg - 145.0 * 0.45359237).abs() < 1e-12);
    assert_eq!(cases.iter().filter(|c| c.human).count(), 4);
}

#[test]
fn reproduction_rows_and_reported_agreement() {
    let rep = run(None, false).unwrap();
    assert_eq!(rep.rows.len(), 18, "9 legible Table 1 rows x 2 dummy sets");
    assert_eq!(rep.summary.matched_rows, 3, "5842, 5843 (145 lb) and 5850 (212 lb)");
    // What agrees (measured 2026-12-12: 3.2 ms mean): first-turn times within 10 ms on matched rows.
    assert!(rep.summary.mean_abs_err_t_first_s < 0.010, "{}", rep.summary.mean_abs_err_t_first_s);
    // What does not: the model compresses more than Table 1 at the first turn on these pulses.
    assert!(rep.rows.iter().filter(|r| r.matched).all(|r| r.model_first.unwrap().d_m < r.table.d_first_m));
    for r in &rep.rows {
        assert!(r.model_first.is_some() && r.model_second.is_some(), "{} {}: turns found", r.test, r.params);
    }
}

#[test]
fn humans_are_more_linear_and_less_oscillatory_than_dummies() {
    // The paper: human C.G. curves are "much more linear", not trapezoidal, and far more damped.
    let rep = run(None, false).unwrap();
    let (h, d): (Vec<_>, Vec<_>) = rep.shapes.iter().partition(|s| s.human);
    let max_h = h.iter().map(|s| s.linear_vs_bilinear).fold(0.0, f64::max);
    let min_d = d.iter().map(|s| s.linear_vs_bilinear).fold(f64::MAX, f64::min);
    assert!(max_h < min_d, "humans {max_h} vs dummies {min_d}");
    let max_ho = h.iter().map(|s| s.rebound_overshoot).fold(0.0, f64::max);
    let min_do = d.iter().map(|s| s.rebound_overshoot).fold(f64::MAX, f64::min);
    assert!(max_ho < min_do, "overshoot humans {max_ho} vs dummies {min_do}");
}
