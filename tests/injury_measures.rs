//! Issue 8, item 5: the injury measures against independent closed forms. HIC of a constant, a short
//! rectangle and a half-sine pulse; Nij of known loads in each quadrant; the multi-axis (Brinkley) DRI:
//! along z it is the DRI, and a step along each axis overshoots by the damped oscillator's closed form;
//! the lumbar check of 14 CFR 25.562(c)(7).

use egress::lumped::dri;
use egress::lumped::dri::Dri;
use egress::lumped::dri::{multi_axis_dri, BRINKLEY};
use egress::outputs::injury::{
    hic, nij, Injury, HIC15_WINDOW_S, LUMBAR_COMPRESSION_LIMIT_N, NIJ_HYBRID3_50M,
};
use egress::outputs::loadcell::LoadCell;
use nalgebra::Vector3;
use std::f64::consts::PI;

const G: f64 = 9.80665;

fn grid(dt: f64, t_end: f64) -> Vec<f64> {
    (0..=(t_end / dt).round() as usize).map(|i| i as f64 * dt).collect()
}

#[test]
fn hic_of_a_constant_is_the_window_times_a_to_the_2_5() {
    // a constant 60 g for 40 ms: every 15 ms window has mean 60 g, HIC15 = 0.015 * 60^2.5
    let t = grid(1e-4, 0.04);
    let a = vec![60.0; t.len()];
    let h = hic("c", &t, &a, HIC15_WINDOW_S).unwrap();
    let expect = 0.015 * 60f64.powf(2.5);
    assert!((h.hic - expect).abs() < 1e-9 * expect, "{} vs {expect}", h.hic);
    assert!((h.t2_s - h.t1_s - 0.015).abs() < 1e-9);
}

#[test]
fn hic_of_a_short_rectangle_is_its_duration_times_a_to_the_2_5() {
    // a 6 ms plateau of 100 g (samples 1000..=1600 at 10 us): inside it HIC = w a^2.5 grows with w, and
    // any wider window only lowers it (w (a T / w)^2.5 falls with w; the one-sample edges add less
    // area than width), so HIC15 = T a^2.5 over exactly the plateau
    let dt = 1e-5;
    let t = grid(dt, 0.03);
    let a: Vec<f64> = (0..t.len()).map(|i| if (1000..=1600).contains(&i) { 100.0 } else { 0.0 }).collect();
    let h = hic("r", &t, &a, HIC15_WINDOW_S).unwrap();
    let w = t[1600] - t[1000];
    let expect = w * 100f64.powf(2.5);
    assert!((h.hic - expect).abs() < 1e-9 * expect, "{} vs {expect}", h.hic);
    assert_eq!((h.t1_s, h.t2_s), (t[1000], t[1600]));
}

/// Half-sine `A sin(pi t / T)`: over the centred window of width `w = alpha T` the mean is
/// `2 A sin(pi alpha / 2) / (pi alpha)`; `HIC(alpha) = alpha T mean^2.5` is largest where
/// `tan(theta) = 5 theta / 3`, `theta = pi alpha / 2` (d ln HIC / d alpha = 0). Solved here by bisection.
#[test]
fn hic_of_a_half_sine_matches_its_closed_form_optimum() {
    let f = |th: f64| th.tan() - 5.0 * th / 3.0;
    let (mut lo, mut hi) = (0.5, 1.5); // f < 0 at 0.5, f > 0 at 1.5
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if f(m) < 0.0 {
            lo = m
        } else {
            hi = m
        }
    }
    let theta = 0.5 * (lo + hi);
    let alpha = 2.0 * theta / PI;
    let (amp, tp) = (80.0, 0.012); // alpha T = 8.05 ms < 15 ms: the window cap is not active
    let expect = alpha * tp * (2.0 * amp * theta.sin() / (PI * alpha)).powf(2.5);
    let dt = 2e-6;
    let t = grid(dt, 0.013);
    let a: Vec<f64> =
        t.iter().map(|&x| if x <= tp { amp * (PI * x / tp).sin().max(0.0) } else { 0.0 }).collect();
    let h = hic("hs", &t, &a, HIC15_WINDOW_S).unwrap();
    eprintln!(
        "alpha {alpha:.6}: HIC {:.6} vs {expect:.6}, window {:.6} s vs {:.6} s",
        h.hic,
        h.t2_s - h.t1_s,
        alpha * tp
    );
    // trapezoid error 2.5 (pi dt / T)^2 / 12 ~ 6e-8 and the window ends' quantisation is second order
    // at the optimum, (dt / w)^2 ~ 6e-8
    assert!((h.hic - expect).abs() < 1e-6 * expect, "{} vs {expect}", h.hic);
    // HIC is flat at its optimum: the sampled argmax may sit a few samples off
    assert!((h.t2_s - h.t1_s - alpha * tp).abs() < 5.0 * dt);
    assert!(((h.t1_s + h.t2_s) / 2.0 - tp / 2.0).abs() < 5.0 * dt, "window not centred");
}

#[test]
fn hic_rejects_bad_input() {
    assert!(hic("x", &[0.0, 1.0], &[1.0], 0.015).is_err());
    assert!(hic("x", &[0.0, 0.0], &[1.0, 1.0], 0.015).is_err());
    assert!(hic("x", &[0.0, 1.0], &[-1.0, 1.0], 0.015).is_err());
    let e = hic("x", &[0.0, 1.0], &[f64::NAN, 1.0], 0.015).unwrap_err();
    assert_eq!(e.exit_code(), 2, "{e}");
}

#[test]
fn nij_of_known_loads_in_each_quadrant() {
    let c = NIJ_HYBRID3_50M;
    assert_eq!((c.tension_n, c.compression_n, c.flexion_nm, c.extension_nm), (6806.0, 6160.0, 310.0, 135.0));
    // half of each intercept: Nij = 0.5 + 0.5 = 1 in its mode; the four samples, one per quadrant,
    // scaled 0.4, 0.6, 0.8, 1.0 so each mode's maximum is known
    let t = [0.0, 1.0, 2.0, 3.0];
    let fz = [0.4 * 3403.0, 0.6 * 3403.0, -0.8 * 3080.0, -3080.0];
    let my = [-0.4 * 67.5, 0.6 * 155.0, -0.8 * 67.5, 1.0 * 155.0];
    let n = nij(&t, &fz, &my, &c);
    let want = [0.4, 0.6, 0.8, 1.0]; // NTE, NTF, NCE, NCF
    for (k, (got, w)) in n.by_mode.iter().zip(want).enumerate() {
        assert!((got - w).abs() < 1e-12, "mode {k}: {got} vs {w}");
    }
    assert!((n.nij - 1.0).abs() < 1e-12 && n.mode == "NCF" && n.time_s == 3.0, "{n:?}");
    // pure tension at the intercept: 1, NTF by the >= 0 convention for a zero moment
    let p = nij(&[0.0], &[6806.0], &[0.0], &c);
    assert!((p.nij - 1.0).abs() < 1e-12 && p.mode == "NTF");
}

/// The z axis of the Brinkley model is the DRI's oscillator: on the same pulse DRz equals the DRI.
#[test]
fn multi_axis_dri_along_z_is_the_dri() {
    let t = grid(1e-4, 0.3);
    // a 20 g, 0.15 s haversine head-ward pulse (seat z points down: a_z = -A)
    let a: Vec<f64> =
        t.iter().map(|&x| if x < 0.15 { 20.0 * G * (PI * x / 0.15).sin().powi(2) } else { 0.0 }).collect();
    let seat: Vec<Vector3<f64>> = a.iter().map(|&v| Vector3::new(0.0, 0.0, -v)).collect();
    let m = multi_axis_dri("z", &t, &seat).unwrap();
    let d = dri("z", &t, &a).unwrap();
    assert_eq!(m.dr_max[2], d.dri, "DRz {} vs DRI {}", m.dr_max[2], d.dri);
    assert_eq!((m.dr_max[0], m.dr_max[1], m.dr_min[0], m.dr_min[1]), (0.0, 0.0, 0.0, 0.0));
    // beta with only z: the larger of the positive and negative excursions over their limits
    let expect = (m.dr_max[2] / 15.2).max(m.dr_min[2] / -13.4);
    assert!((m.beta_low - expect).abs() < 1e-12, "{} vs {expect}", m.beta_low);
}

/// A step of `A` held from t = 0 (exact for the first-order-hold solver): the oscillator overshoots to
/// `x_max = (A / w^2) (1 + exp(-zeta pi / sqrt(1 - zeta^2)))` at `t = pi / (w sqrt(1 - zeta^2))`, so
/// `DR_max = (A / g) (1 + exp(...))`, for each axis with its own w and zeta.
#[test]
fn step_on_each_axis_overshoots_by_the_closed_form() {
    let dt = 1e-5;
    let t = grid(dt, 0.2);
    let amp = 10.0 * G;
    for (k, ax) in BRINKLEY.iter().enumerate() {
        let mut v = Vector3::zeros();
        v[k] = if k == 2 { -amp } else { amp }; // z input is the head-ward component -a_z
        let m = multi_axis_dri(ax.axis, &t, &vec![v; t.len()]).unwrap();
        let zd = (1.0 - ax.zeta * ax.zeta).sqrt();
        let expect = amp / G * (1.0 + (-ax.zeta * PI / zd).exp());
        // sampled maximum misses the continuous peak by O((w dt)^2 / 2) relative
        let tol = (ax.omega * dt).powi(2);
        assert!((m.dr_max[k] - expect).abs() < tol * expect, "DR{}: {} vs {expect}", ax.axis, m.dr_max[k]);
        let lim = ax.low_limit_pos;
        assert!(
            (m.beta_low - m.dr_max[k] / lim).abs() < 1e-12,
            "beta {} vs {}",
            m.beta_low,
            m.dr_max[k] / lim
        );
        assert!((m.time_of_beta_s - PI / (ax.omega * zd)).abs() < dt, "peak time {}", m.time_of_beta_s);
    }
}

#[test]
fn lumbar_check_flags_compression_above_6672_n() {
    let t = grid(1e-4, 0.05);
    let head = vec![Vector3::new(0.0, 0.0, -G); t.len()];
    let zero = Dri { dri: 0.0, max_compression_m: 0.0, time_of_max_s: 0.0 };
    let md = multi_axis_dri("m", &t, &vec![Vector3::zeros(); t.len()]).unwrap();
    for (load, pass) in [(6000.0, true), (LUMBAR_COMPRESSION_LIMIT_N, true), (7000.0, false)] {
        // compression = the joint pushing the torso headward: Fz < 0 in the child's axes
        let cell = LoadCell {
            force_n: vec![Vector3::new(0.0, 0.0, -load); t.len()],
            moment_nm: vec![Vector3::zeros(); t.len()],
        };
        let j = Injury::new(&t, &head, &cell, &cell, zero, md.clone()).unwrap();
        assert_eq!(j.lumbar_check.pass, pass, "{load} N");
        assert_eq!(j.lumbar_check.peak_compression_n.value, load);
        assert_eq!(j.lumbar.tension_n.value, 0.0);
        // the head at rest reads 1 g: HIC15 of a constant 1 g
        assert!((j.hic15.hic - 0.015).abs() < 1e-9 && (j.peak_head_accel_g.value - 1.0).abs() < 1e-12);
        // the neck in pure compression at `load`: Nij = load / 6160 (NCF, zero moment counts as flexion)
        assert!((j.nij.nij - load / 6160.0).abs() < 1e-12 && j.nij.mode == "NCF");
    }
}
