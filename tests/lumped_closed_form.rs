//! Acceptance (issue 2, item 2): the lumped solution matches closed forms to 1e-9 relative.
//! The oracles below are textbook formulas written out independently of the solver (which uses a
//! matrix exponential with affine forcing).

use egress::lumped::model::{DampingMode, LumpedModel, Spring};
use egress::lumped::solver::simulate;
use egress::units::G;

/// Free + constant-forcing response of x'' + 2 z w x' + w^2 x = f from (x0, v0), closed form per
/// damping regime.
fn analytic_const(w: f64, z: f64, x0: f64, v0: f64, f: f64, t: f64) -> (f64, f64) {
    let xs = f / (w * w);
    let y0 = x0 - xs;
    if z < 1.0 {
        let wd = w * (1.0 - z * z).sqrt();
        let a = y0;
        let b = (v0 + z * w * y0) / wd;
        let e = (-z * w * t).exp();
        let (s, c) = (wd * t).sin_cos();
        let x = xs + e * (a * c + b * s);
        let v = e * (-z * w * (a * c + b * s) + (-a * wd * s + b * wd * c));
        (x, v)
    } else if z == 1.0 {
        let a = y0;
        let b = v0 + w * y0;
        let e = (-w * t).exp();
        (xs + (a + b * t) * e, (b - w * (a + b * t)) * e)
    } else {
        let q = w * (z * z - 1.0).sqrt();
        let r1 = -z * w + q;
        let r2 = -z * w - q;
        let c1 = (v0 - r2 * y0) / (r1 - r2);
        let c2 = y0 - c1;
        (xs + c1 * (r1 * t).exp() + c2 * (r2 * t).exp(), c1 * r1 * (r1 * t).exp() + c2 * r2 * (r2 * t).exp())
    }
}

fn grid(t_end: f64, h: f64) -> Vec<f64> {
    let n = (t_end / h).round() as usize;
    (0..=n).map(|i| i as f64 * h).collect()
}

fn max_rel_err(num: &[f64], exact: &[f64]) -> f64 {
    let peak = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    num.iter().zip(exact).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())) / peak
}

fn linear(mass: f64, w: f64, z: f64) -> LumpedModel {
    LumpedModel::new("test", mass, Spring::linear(w * w * mass), z, DampingMode::RatioEachPhase).unwrap()
}

#[test]
fn linear_step_all_damping_regimes() {
    for &z in &[0.0, 0.3, 0.95, 1.0, 1.6] {
        let (w, a0) = (50.0, 15.0 * G);
        let t = grid(0.4, 1e-4);
        let a = vec![a0; t.len()];
        let r = simulate("step", &linear(80.0, w, z), &t, &a).unwrap();
        // cg_disp = -compression
        let exact: Vec<f64> = t.iter().map(|&ti| -analytic_const(w, z, 0.0, 0.0, a0, ti).0).collect();
        let e = max_rel_err(&r.cg_disp_m, &exact);
        eprintln!("linear step zeta {z}: max rel err {e:e}");
        assert!(e < 1e-9, "zeta {z}: rel err {e:e}");
    }
}

#[test]
fn linear_ramp() {
    let (w, z, rate) = (45.0, 0.3, 200.0 * G); // 200 g/s onset
    let t = grid(0.2, 1e-4);
    let a: Vec<f64> = t.iter().map(|&ti| rate * ti).collect();
    let r = simulate("ramp", &linear(70.0, w, z), &t, &a).unwrap();
    // Particular x_p = R t / w^2 - 2 z R / w^3; homogeneous from x(0) = 0, v(0) = 0.
    let xp0 = -2.0 * z * rate / (w * w * w);
    let vp0 = rate / (w * w);
    let exact: Vec<f64> = t
        .iter()
        .map(|&ti| {
            let (yh, _) = analytic_const(w, z, -xp0, -vp0, 0.0, ti);
            -(rate * ti / (w * w) + xp0 + yh)
        })
        .collect();
    let e = max_rel_err(&r.cg_disp_m, &exact);
    assert!(e < 1e-9, "rel err {e:e}");
}

#[test]
fn linear_half_sine() {
    // Smooth input: the first-order hold error (~h^2 A''/12) must fall below 1e-9; at h = 1e-6 it is ~1e-10.
    let (w, z, a0, dur) = (52.9, 0.224, 15.0 * G, 0.1);
    let om = std::f64::consts::PI / dur;
    let t = grid(dur, 1e-6);
    let a: Vec<f64> = t.iter().map(|&ti| a0 * (om * ti).sin()).collect();
    let r = simulate("half-sine", &linear(80.0, w, z), &t, &a).unwrap();
    let amp = a0 / ((w * w - om * om).powi(2) + (2.0 * z * w * om).powi(2)).sqrt();
    let phi = (2.0 * z * w * om).atan2(w * w - om * om);
    let exact: Vec<f64> = t
        .iter()
        .map(|&ti| {
            let xp = amp * (om * ti - phi).sin();
            let (yh, _) = analytic_const(w, z, amp * phi.sin(), -amp * om * phi.cos(), 0.0, ti);
            -(xp + yh)
        })
        .collect();
    let e = max_rel_err(&r.cg_disp_m, &exact);
    assert!(e < 1e-9, "rel err {e:e}");
}

/// Piecewise closed form for the bilinear step: chain the constant-forcing solution of each phase,
/// locating each crossing of Dbot by scanning and bisecting the analytic trajectory.
fn bilinear_step_exact(
    m: f64,
    k1: f64,
    k2: f64,
    dbot: f64,
    z: f64,
    mode: DampingMode,
    a0: f64,
    t: &[f64],
) -> (Vec<f64>, usize) {
    let w1 = (k1 / m).sqrt();
    let w2 = (k2 / m).sqrt();
    // equivalent damping ratio of phase 2 for the chosen damping mode
    let z2 = match mode {
        DampingMode::RatioEachPhase => z,
        DampingMode::OneCoefficient => z * w1 / w2,
    };
    let phase = |bott: bool| if bott { (w2, z2, a0 + (k2 - k1) / m * dbot) } else { (w1, z, a0) };
    let mut out = Vec::with_capacity(t.len());
    let (mut t0, mut x0, mut v0, mut bott) = (0.0, 0.0, 0.0, false);
    let mut crossings = 0;
    let mut j = 0;
    while j < t.len() {
        let (w, zz, f) = phase(bott);
        let side = |x: f64| if bott { x < dbot } else { x > dbot };
        // find the next crossing after t0 by scanning at 1e-5 s and bisecting
        let mut tc = f64::INFINITY;
        let mut s = 1e-5;
        while t0 + s <= t[t.len() - 1] + 1e-5 {
            if side(analytic_const(w, zz, x0, v0, f, s).0) {
                let (mut lo, mut hi) = (s - 1e-5, s);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if side(analytic_const(w, zz, x0, v0, f, mid).0) {
                        hi = mid
                    } else {
                        lo = mid
                    }
                }
                tc = t0 + hi;
                break;
            }
            s += 1e-5;
        }
        while j < t.len() && t[j] <= tc {
            out.push(-analytic_const(w, zz, x0, v0, f, t[j] - t0).0);
            j += 1;
        }
        if tc.is_finite() {
            let (_, vc) = analytic_const(w, zz, x0, v0, f, tc - t0);
            t0 = tc;
            x0 = dbot;
            v0 = vc;
            bott = !bott;
            crossings += 1;
        }
    }
    (out, crossings)
}

#[test]
fn bilinear_step_with_known_crossings() {
    let m = 145.0 * egress::units::LB_MASS;
    let (k1, k2, dbot) =
        (1000.0 * egress::units::LBF_PER_IN, 2000.0 * egress::units::LBF_PER_IN, 0.6 * egress::units::INCH);
    for mode in [DampingMode::RatioEachPhase, DampingMode::OneCoefficient] {
        let z = 0.3;
        // phase-2 equilibrium just past Dbot (0.626 in), so the response oscillates across the kink
        let a0 = 4.5 * G;
        let t = grid(0.3, 1e-4);
        let a = vec![a0; t.len()];
        let model = LumpedModel::new("bilinear", m, Spring::bilinear(k1, k2, dbot), z, mode).unwrap();
        let r = simulate("bilinear step", &model, &t, &a).unwrap();
        let (exact, crossings) = bilinear_step_exact(m, k1, k2, dbot, z, mode, a0, &t);
        assert!(crossings >= 3, "test must exercise several crossings, got {crossings}");
        let e = max_rel_err(&r.cg_disp_m, &exact);
        eprintln!("bilinear {mode:?}: {crossings} crossings, max rel err {e:e}");
        assert!(e < 1e-9, "{mode:?}: rel err {e:e} over {crossings} crossings");
    }
}

#[test]
fn bilinear_reduces_to_linear_below_dbot_and_when_k2_equals_k1() {
    let m = 80.0;
    let k = 180.5e3;
    let t = grid(0.3, 1e-4);
    let a = vec![12.0 * G; t.len()];
    let lin = simulate("l", &linear(m, (k / m).sqrt(), 0.4), &t, &a).unwrap();
    let bil =
        LumpedModel::new("b", m, Spring::bilinear(k, k, 0.005), 0.4, DampingMode::OneCoefficient).unwrap();
    let b = simulate("b", &bil, &t, &a).unwrap();
    assert!(max_rel_err(&b.cg_disp_m, &lin.cg_disp_m) < 1e-12);
}

#[test]
fn dri_of_a_step_matches_closed_form() {
    // Step of A0: x_max = A0/w^2 (1 + exp(-z pi / sqrt(1 - z^2))), so DRI = A0/g (1 + overshoot).
    let t = grid(0.2, 1e-5);
    let a = vec![10.0 * G; t.len()];
    let d = egress::lumped::dri("step", &t, &a).unwrap();
    let z = egress::lumped::dri::DRI_ZETA;
    let expect = 10.0 * (1.0 + (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp());
    assert!((d.dri - expect).abs() / expect < 1e-7, "DRI {} vs {}", d.dri, expect);
    let wd = egress::lumped::dri::DRI_OMEGA * (1.0 - z * z).sqrt();
    assert!((d.time_of_max_s - std::f64::consts::PI / wd).abs() < 1e-5);
}
