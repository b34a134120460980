//! Synthetic bench: campaigns made from a known bilinear model plus one effect (or none) plus realistic
//! accelerometer noise, channel bias and digitizing, written as the raw accelerometer pair with a
//! pre-trigger window (the CSV contract), with the truth alongside.
//!
//! Recipe per test `i`: seat pulse from the seed paper's Table 1 row `i mod 9` (reconstructed shape of
//! [`crate::paper::pulse`]); true relative motion from [`crate::residual::augmented::AugmentedModel`] (or the
//! out-of-library pan resonance); occupant channel = seat + `cg_disp''`; measurement effects applied to
//! the occupant channel after the trigger (a zero shift, a drift, a gain, a delay); each channel gets a
//! constant bias (present in the pre-trigger window, so mean removal takes it out), white noise
//! `sigma` and rounding to the LSB.
//!
//! Realistic magnitudes (`scale = 1`), per test values drawn in `[0.7, 1.3]` x nominal with a random
//! sign for the signed measurement effects: `accel_bias` 0.02 g; `bias_drift` 0.1 g/s; `time_offset`
//! 0.5 ms delay; `gain_error` 0.5 %; `stiffening` beta 0.5; `hysteresis` h 1.0; `quadratic_damping`
//! q 30 /m; `coulomb_friction` 0.3 g; `viscoelastic` k_m 0.5, tau 10 ms; `second_mode` mass ratio 0.25,
//! 12 Hz, zeta 0.1 (a torso mode above the 8 Hz cushion mode); `separation` 1 g preload; `belt_slack` kb 3, slack 0.25 in. Out of library:
//! `pan_resonance`, a seat-pan mode (30 Hz, zeta 0.1) between the seat accelerometer and the cushion:
//! the cushion base moves by `p`, `p'' + 2 z w p' + w^2 p = -A`, the occupant is driven by `A + p''`,
//! and the measured relative displacement includes `p`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::io::testdata::TestRecord;
use crate::lumped::exact::Oscillator;
use crate::lumped::model::{DampingMode, LumpedModel, Spring};
use crate::residual::augmented::{AugmentedModel, PhysParams};
use crate::residual::effects::Effect;
use crate::units::{G, INCH, LBF_PER_IN, LB_MASS};
use crate::{Error, Result};

/// Name of the out-of-library effect of the bench.
pub const OUT_OF_LIBRARY: &str = "pan_resonance";

/// Synthetic campaign settings.
#[derive(Debug, Clone, Serialize)]
pub struct SynthConfig {
    /// Number of tests.
    pub n_tests: usize,
    /// Sample rate \[Hz\].
    pub rate_hz: f64,
    /// Pre-trigger window \[s\].
    pub t_pre_s: f64,
    /// Record end \[s\].
    pub t_end_s: f64,
    /// Occupant weight \[lbf\].
    pub weight_lb: f64,
    /// Injected effect: an [`Effect`] name, [`OUT_OF_LIBRARY`], or None (clean).
    pub effect: Option<String>,
    /// Magnitude multiplier of the effect (1 = realistic).
    pub scale: f64,
    /// White noise per channel \[g\].
    pub sigma_g: f64,
    /// Digitizer LSB \[g\].
    pub lsb_g: f64,
    /// Constant channel bias (nominal, random sign) \[g\].
    pub channel_bias_g: f64,
    /// RNG seed.
    pub seed: u64,
    /// Write digitized C.G. displacement records (`cg_disp` with this white digitizing noise \[m\],
    /// seat channel as for a raw pair) instead of the raw accelerometer pair. None: raw pair.
    pub cg_disp_sigma_m: Option<f64>,
}

impl Default for SynthConfig {
    fn default() -> Self {
        SynthConfig {
            n_tests: 9,
            rate_hz: 10_000.0,
            t_pre_s: 0.1,
            t_end_s: 0.3,
            weight_lb: 145.0,
            effect: None,
            scale: 1.0,
            sigma_g: 0.05,
            lsb_g: 0.005,
            channel_bias_g: 0.1,
            seed: 1,
            cg_disp_sigma_m: None,
        }
    }
}

/// The truth of a synthetic campaign.
#[derive(Debug, Clone, Serialize)]
pub struct Truth {
    /// Settings.
    pub config: SynthConfig,
    /// True declared model.
    pub model: LumpedModel,
    /// Injected effect name (`none` when clean).
    pub effect: String,
    /// Shared parameters of a physical effect (order of [`Effect::param_names`]).
    pub params: Vec<f64>,
    /// Per-test values of a measurement effect (SI: m/s^2, m/s^3, s delay, gain).
    pub per_test: Vec<f64>,
    /// Noise-free truth per test from t = 0: times \[s\], seat acceleration [m/s^2], relative C.G.
    /// displacement \[m\] (measurement effects not applied; the pan displacement included for the
    /// out-of-library effect).
    #[serde(skip)]
    pub curves: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>,
}

/// The true declared model: bilinear, 145 lb, k1 = 1000 lb/in, k2 = 2000 lb/in, Dbot = 0.75 in,
/// zeta = 0.3 (seed paper Table 2, tower rows, with the 212 lb row's Dbot).
pub fn truth_model(weight_lb: f64) -> LumpedModel {
    LumpedModel {
        mass_kg: weight_lb * LB_MASS,
        spring: Spring::bilinear(1000.0 * LBF_PER_IN, 2000.0 * LBF_PER_IN, 0.75 * INCH),
        damping_ratio: 0.3,
        damping: DampingMode::RatioEachPhase,
    }
}

fn physical_params(e: Effect, scale: f64, w1: f64) -> (PhysParams, Vec<f64>) {
    let mut p = PhysParams::default();
    let v = match e {
        Effect::Stiffening => vec![0.5 * scale],
        Effect::Hysteresis => vec![0.3 * scale],
        Effect::QuadraticDamping => vec![30.0 * scale],
        Effect::CoulombFriction => vec![0.3 * G * scale],
        Effect::Viscoelastic => vec![0.5 * scale, 0.01],
        Effect::SecondMode => vec![0.25 * scale, 2.0 * std::f64::consts::PI * 12.0, 0.1],
        Effect::Separation => vec![G / scale.max(1e-6)],
        Effect::BeltSlack => vec![3.0 * scale, 0.25 * INCH],
        // the truth model's own kink (k2 = 2 k1 beyond Dbot = 0.75 in) is what a linear baseline
        // misses: nothing is added to the dynamics
        Effect::Bottoming => return (p, vec![1.0, 0.75 * INCH]),
        _ => vec![],
    };
    p.set(e, &v);
    let _ = w1;
    (p, v)
}

fn interp(t: &[f64], y: &[f64], x: f64) -> f64 {
    if x <= t[0] {
        return y[0];
    }
    let i = t.partition_point(|&v| v <= x).min(t.len() - 1).max(1);
    let f = (x - t[i - 1]) / (t[i] - t[i - 1]);
    y[i - 1] + f * (y[i] - y[i - 1])
}

/// Check a number of the command line: finite and inside `[lo, hi]` (`lo_open`: `> lo`).
pub fn check_flag(flag: &str, v: f64, lo: f64, lo_open: bool, hi: f64) -> Result<()> {
    let low_ok = if lo_open { v > lo } else { v >= lo };
    if !v.is_finite() || !low_ok || v > hi {
        let low = if lo_open { format!("> {lo}") } else { format!(">= {lo}") };
        return Err(Error::invalid(
            "command line",
            flag,
            format!("must be a finite number {low} and <= {hi}, got {v}"),
        ));
    }
    Ok(())
}

impl SynthConfig {
    /// Check every number (the errors name the `egress synth` flag).
    pub fn validate(&self) -> Result<()> {
        if self.n_tests == 0 || self.n_tests > 1000 {
            return Err(Error::invalid(
                "command line",
                "--tests",
                format!("need 1 to 1000 tests, got {}", self.n_tests),
            ));
        }
        check_flag("--rate-hz", self.rate_hz, 500.0, false, 1e6)?;
        check_flag("--t-pre-s", self.t_pre_s, 0.0, false, 10.0)?;
        check_flag("--t-end-s", self.t_end_s, 0.05, false, 10.0)?;
        check_flag("--weight-lb", self.weight_lb, 0.0, true, 2000.0)?;
        check_flag("--scale", self.scale, 0.0, true, 100.0)?;
        check_flag("--sigma-g", self.sigma_g, 0.0, false, 10.0)?;
        check_flag("--lsb-g", self.lsb_g, 0.0, false, 10.0)?;
        check_flag("--channel-bias-g", self.channel_bias_g, 0.0, false, 10.0)?;
        // the whole campaign is held in memory: bound its samples before anything is allocated
        let span_s = (self.t_pre_s + self.t_end_s) * self.n_tests as f64;
        crate::limits::check(span_s, 1.0 / self.rate_hz, crate::limits::MAX_SAMPLES, "samples").map_err(
            |m| Error::invalid("command line", "--tests x (--t-pre-s + --t-end-s) x --rate-hz", m),
        )?;
        if let Some(s) = self.cg_disp_sigma_m {
            check_flag("--cg-disp-sigma-m", s, 0.0, false, 0.1)?;
            if self.effect.as_deref().and_then(Effect::from_name).is_some_and(Effect::is_measurement) {
                return Err(Error::invalid(
                    "command line",
                    "--effect",
                    "a digitized displacement record has no occupant accelerometer: the measurement effects (accel_bias, bias_drift, time_offset, gain_error) do not apply with --cg-disp-sigma-m",
                ));
            }
        }
        Ok(())
    }
}

/// Generate a campaign and its truth.
pub fn generate(cfg: &SynthConfig) -> Result<(Vec<TestRecord>, Truth)> {
    cfg.validate()?;
    let effect = match cfg.effect.as_deref() {
        None | Some("none") => None,
        Some(OUT_OF_LIBRARY) => Some(None),
        Some(name) => Some(Some(
            Effect::from_name(name)
                .ok_or_else(|| Error::invalid("synth", "--effect", format!("unknown effect `{name}`")))?,
        )),
    };
    let model = truth_model(cfg.weight_lb);
    let w1 = model.omega1();
    // two streams of the seed: the per-test effect values (independent of the sample rate and of the
    // noise, so a campaign regenerated at another rate or without noise carries the same effect) and
    // the channel biases and noise
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    let mut vals = ChaCha8Rng::seed_from_u64(cfg.seed);
    vals.set_stream(1);
    let (phys, params) = match effect {
        Some(Some(e)) if !e.is_measurement() => physical_params(e, cfg.scale, w1),
        _ => (PhysParams::default(), vec![]),
    };
    let aug = AugmentedModel { base: model, phys };
    let dt = 1.0 / cfg.rate_hz;
    let noise =
        Normal::new(0.0, cfg.sigma_g * G).map_err(|e| Error::invalid("synth", "--sigma-g", e.to_string()))?;
    let n_pre = (cfg.t_pre_s / dt).round() as usize;
    let mut records = Vec::new();
    let mut per_test = Vec::new();
    let mut curves = Vec::new();
    let table1 = crate::paper::data::table1()?;
    for i in 0..cfg.n_tests {
        let (t, a) = table1[i % table1.len()].stats.pulse("synth")?.sample(dt, cfg.t_end_s);
        let (drive, pan) = if effect == Some(None) {
            let osc = Oscillator {
                c: 2.0 * 0.1 * 2.0 * std::f64::consts::PI * 30.0,
                w2: (2.0 * std::f64::consts::PI * 30.0f64).powi(2),
            };
            let tr = osc.transition(dt);
            let (mut x, mut xv) = (0.0, 0.0);
            let mut pd = vec![0.0; t.len()];
            let mut pa = vec![0.0; t.len()];
            pa[0] = -a[0];
            for k in 0..t.len() - 1 {
                let (nx, nv) = osc.advance(&tr, dt, x, xv, -a[k], -(a[k + 1] - a[k]) / dt);
                x = nx;
                xv = nv;
                pd[k + 1] = x;
                pa[k + 1] = -a[k + 1] - osc.c * xv - osc.w2 * x;
            }
            let drive: Vec<f64> = a.iter().zip(&pa).map(|(x, y)| x + y).collect();
            (drive, Some((pd, pa)))
        } else {
            (a.clone(), None)
        };
        let resp = aug.simulate(&t, &drive);
        let mut rel_acc = resp.cg_accel_mps2.clone();
        if let Some((_, pa)) = &pan {
            for (r, p) in rel_acc.iter_mut().zip(pa) {
                *r += p;
            }
        }
        let mut occ: Vec<f64> = a.iter().zip(&rel_acc).map(|(x, y)| x + y).collect();
        let u = vals.gen_range(0.7..1.3);
        let sign = if vals.gen_bool(0.5) { 1.0 } else { -1.0 };
        match effect {
            Some(Some(Effect::AccelBias)) => {
                let b = sign * u * 0.02 * G * cfg.scale;
                occ.iter_mut().for_each(|x| *x += b);
                per_test.push(b);
            }
            Some(Some(Effect::BiasDrift)) => {
                let b = sign * u * 0.1 * G * cfg.scale;
                occ.iter_mut().zip(&t).for_each(|(x, ti)| *x += b * ti);
                per_test.push(b);
            }
            Some(Some(Effect::GainError)) => {
                let g = sign * u * 0.005 * cfg.scale;
                occ.iter_mut().for_each(|x| *x *= 1.0 + g);
                per_test.push(g);
            }
            Some(Some(Effect::TimeOffset)) => {
                let tau = u * 0.5e-3 * cfg.scale;
                let orig = occ.clone();
                occ = t.iter().map(|&ti| if ti < tau { 0.0 } else { interp(&t, &orig, ti - tau) }).collect();
                per_test.push(tau);
            }
            _ => {}
        }
        // full record with the pre-trigger window
        let mut time = Vec::with_capacity(n_pre + t.len());
        let mut seat = Vec::with_capacity(n_pre + t.len());
        let mut occf = Vec::with_capacity(n_pre + t.len());
        for k in (1..=n_pre).rev() {
            time.push(-(k as f64) * dt);
            seat.push(0.0);
            occf.push(0.0);
        }
        time.extend_from_slice(&t);
        seat.extend_from_slice(&a);
        occf.extend_from_slice(&occ);
        let lsb = cfg.lsb_g * G;
        let quantise = |y: f64| if lsb > 0.0 { (y / lsb).round() * lsb } else { y };
        let channel = |x: &mut Vec<f64>, rng: &mut ChaCha8Rng| {
            let bias =
                if rng.gen_bool(0.5) { 1.0 } else { -1.0 } * cfg.channel_bias_g * G * rng.gen_range(0.5..1.5);
            for v in x.iter_mut() {
                *v = quantise(*v + bias + noise.sample(rng));
            }
        };
        channel(&mut seat, &mut rng);
        let mut d_true = resp.cg_disp_m.clone();
        if let Some((pd, _)) = &pan {
            for (d, p) in d_true.iter_mut().zip(pd) {
                *d += p;
            }
        }
        let name = format!("test{:02}", i + 1);
        if let Some(sd) = cfg.cg_disp_sigma_m {
            // a digitized curve: the relative displacement with white digitizing noise, from t = 0
            let digit = Normal::new(0.0, sd)
                .map_err(|e| Error::invalid("synth", "--cg-disp-sigma-m", e.to_string()))?;
            let d: Vec<f64> = d_true.iter().map(|x| x + digit.sample(&mut rng)).collect();
            records.push(TestRecord {
                name,
                time_s: t.clone(),
                seat_accel_mps2: seat[n_pre..].to_vec(),
                occupant_accel_mps2: None,
                cg_disp_m: Some(d),
            });
        } else {
            channel(&mut occf, &mut rng);
            records.push(TestRecord {
                name,
                time_s: time,
                seat_accel_mps2: seat,
                occupant_accel_mps2: Some(occf),
                cg_disp_m: None,
            });
        }
        curves.push((t.clone(), a.clone(), d_true));
    }
    let name = match effect {
        None => "none".to_string(),
        Some(None) => OUT_OF_LIBRARY.to_string(),
        Some(Some(e)) => e.name().to_string(),
    };
    Ok((records, Truth { config: cfg.clone(), model, effect: name, params, per_test, curves }))
}

/// CSV text of a record in the contract: a raw pair as `time[s],seat_accel[g],occupant_accel[g]`, a
/// digitized curve as `time[s],seat_accel[m/s^2],cg_disp[m]`.
pub fn record_csv(rec: &TestRecord) -> String {
    match &rec.cg_disp_m {
        Some(d) => crate::io::testdata::cg_csv(&rec.time_s, &rec.seat_accel_mps2, d, &[]),
        None => raw_pair_csv(rec),
    }
}

/// CSV text of a raw-pair record in the contract: `time[s],seat_accel[g],occupant_accel[g]`.
fn raw_pair_csv(rec: &TestRecord) -> String {
    let mut s = String::from("time[s],seat_accel[g],occupant_accel[g]\n");
    let occ = rec.occupant_accel_mps2.as_deref().unwrap_or(&[]);
    for i in 0..rec.time_s.len() {
        s.push_str(&format!(
            "{:.7e},{:.6e},{:.6e}\n",
            rec.time_s[i],
            rec.seat_accel_mps2[i] / G,
            occ.get(i).copied().unwrap_or(0.0) / G
        ));
    }
    s
}
