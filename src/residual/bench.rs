//! Monte-Carlo acceptance bench: run the loop on synthetic campaigns over many seeds and aggregate
//! the acceptance numbers of issue 4 (one documented command regenerates them; `tests/residual_loop.rs`
//! checks them). Each seed has its own ChaCha RNG stream; seeds run in parallel under rayon and the
//! aggregation is order-independent, so the numbers are deterministic.

use rayon::prelude::*;
use serde::Serialize;

use crate::lumped::model::ModelKind;
use crate::residual::augmented::AugmentedModel;
use crate::residual::curve::campaign::Prepared;
use crate::residual::curve::options::LoopOptions;
use crate::residual::curve::{prepare, run_loop};
use crate::residual::effects::Effect;
use crate::residual::synth::{generate, SynthConfig, OUT_OF_LIBRARY};
use crate::signal::reduce::{reduce, ReduceOptions};
use crate::units::LB_MASS;
use crate::Result;

/// Outcome of one seed.
#[derive(Debug, Clone, Serialize)]
pub struct SeedOutcome {
    /// Seed.
    pub seed: u64,
    /// Verdict.
    pub verdict: &'static str,
    /// Accepted effects.
    pub accepted: Vec<&'static str>,
    /// Ambiguous pair.
    pub ambiguous: Vec<&'static str>,
    /// Held-out RMS before / after \[m\].
    pub heldout_before_m: f64,
    /// Held-out RMS after \[m\].
    pub heldout_after_m: f64,
    /// Held-out model error against the noise-free truth curve, before / after \[m\]: RMS over the
    /// held-out tests of (model that predicted the test, driven by the noise-free seat pulse) minus
    /// (noise-free relative displacement).
    pub truth_heldout_m: [f64; 2],
    /// Held-out error against the noise-free measured record, before / after \[m\]: the loop's own
    /// held-out predictions (model fitted without the test, measurement coefficients fitted on the
    /// test's first half) driven by the noise-free seat pulse, against the same campaign generated
    /// with zero noise, zero channel bias and no digitizing (the injected effect and its per-test
    /// values are identical: same RNG stream), reduced at 10x the rate. This is the held-out error
    /// with the irreducible noise of the held-out record taken out; measurement artefacts are part of it.
    pub noisefree_heldout_m: [f64; 2],
    /// Noise floor of the records predicted by the noise model \[m\] (see `HeldOutSummary`).
    pub noise_floor_m: f64,
    /// Baseline diagnostics (Ljung-Box p, independence p, whitened RSS per residual).
    pub baseline_diag: [f64; 3],
}

fn truth_rms(models: &[AugmentedModel], curves: &[(Vec<f64>, Vec<f64>, Vec<f64>)]) -> f64 {
    let (mut ss, mut n) = (0.0, 0usize);
    for (m, (t, a, d)) in models.iter().zip(curves) {
        let sim = m.simulate(t, a).cg_disp_m;
        ss += sim.iter().zip(d).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
        n += d.len();
    }
    (ss / n.max(1) as f64).sqrt()
}

/// Oversampling of the noise-free reference records.
const REFERENCE_OVERSAMPLING: usize = 10;

/// The campaign of `cfg` generated again without noise, channel bias or digitizing (same RNG stream,
/// so the same injected effect and per-test values), at [`REFERENCE_OVERSAMPLING`] times the sample
/// rate, reduced like the data and decimated back to the data's samples: the held-out records as a
/// noise-free reduction would give them (the trapezoid double integration of the data's own rate
/// adds up to ~1 mm at the bilinear model's damping steps, an artefact of the data reduction that no
/// library model represents; oversampling takes it out of the reference). `noisy` supplies the grid
/// and noise parameters (unused by plain residuals).
fn noise_free_records(cfg: &SynthConfig, noisy: &[Prepared], o: &LoopOptions) -> Result<Vec<Prepared>> {
    let k = REFERENCE_OVERSAMPLING;
    let quiet = SynthConfig {
        sigma_g: 0.0,
        lsb_g: 0.0,
        channel_bias_g: 0.0,
        rate_hz: cfg.rate_hz * k as f64,
        ..cfg.clone()
    };
    let (recs, _) = generate(&quiet)?;
    recs.iter()
        .zip(noisy)
        .map(|(rec, p)| {
            let occ = rec.occupant_accel_mps2.as_deref().unwrap_or(&[]);
            let red = reduce(
                &rec.name,
                &rec.time_s,
                &rec.seat_accel_mps2,
                occ,
                &ReduceOptions { remove_pretrigger_mean: cfg.t_pre_s > 0.0, cfc: None },
            )?;
            let pick = |v: &[f64]| v.iter().step_by(k).copied().collect::<Vec<f64>>();
            let t: Vec<f64> = p.t.clone();
            let (a, d) = (pick(&red.seat_accel_mps2), pick(&red.cg_disp_m));
            if a.len() != t.len() {
                return Err(crate::Error::invalid(
                    "bench",
                    "reference",
                    format!("decimated reference has {} samples, the data {}", a.len(), t.len()),
                ));
            }
            Prepared::new(&rec.name, t, a, d, p.noise, o.grid_points, o.split)
        })
        .collect()
}

/// Aggregated numbers of one scenario.
#[derive(Debug, Clone, Serialize)]
pub struct BenchScenario {
    /// Injected effect (`none`, an effect name or the out-of-library name).
    pub effect: String,
    /// Seeds run.
    pub seeds: usize,
    /// Seeds where any effect was accepted or reported ambiguous.
    pub any_accepted: usize,
    /// Seeds where the true effect was identified (first accepted, or a member of the ambiguous pair
    /// for the measurement effects).
    pub identified: usize,
    /// Identified seeds whose held-out RMS fell by at least 50 %.
    pub identified_heldout_halved: usize,
    /// Median relative held-out reduction over identified seeds.
    pub median_heldout_reduction: f64,
    /// Seeds with verdict `unexplained` or `ambiguous`.
    pub unexplained_or_ambiguous: usize,
    /// Seeds where an accepted effect left the held-out error higher than the baseline's.
    pub accepted_raising_heldout: usize,
    /// Seeds ending `explained` (a confident acceptance) with a held-out error above the baseline's.
    pub confident_raising_heldout: usize,
    /// Seeds with verdict `clean`.
    pub verdict_clean: usize,
    /// Identified seeds whose held-out error against the noise-free truth fell by at least 50 %.
    pub identified_truth_halved: usize,
    /// Median relative reduction of the held-out error against the truth over identified seeds.
    pub median_truth_reduction: f64,
    /// Identified seeds whose held-out error against the noise-free measured record fell by >= 50 %.
    pub identified_noisefree_halved: usize,
    /// Median relative reduction of the held-out error against the noise-free measured record over
    /// identified seeds.
    pub median_noisefree_reduction: f64,
    /// Per-seed outcomes.
    pub outcomes: Vec<SeedOutcome>,
}

/// Run `seeds` campaigns of `base` with the effect `effect` (None: clean).
pub fn scenario(
    base: &SynthConfig,
    effect: Option<&str>,
    seeds: std::ops::Range<u64>,
    o: &LoopOptions,
) -> Result<BenchScenario> {
    let outcomes: Vec<SeedOutcome> = seeds
        .into_par_iter()
        .map(|seed| {
            let cfg = SynthConfig { effect: effect.map(String::from), seed, ..base.clone() };
            let (recs, truth) = generate(&cfg)?;
            let tests = prepare(&recs, o)?;
            let clean = noise_free_records(&cfg, &tests, o)?;
            let r = run_loop(tests, cfg.weight_lb * LB_MASS, o)?;
            Ok(SeedOutcome {
                seed,
                verdict: r.verdict.as_str(),
                accepted: r.accepted.iter().map(|e| e.name()).collect(),
                ambiguous: r.ambiguous.iter().map(|e| e.name()).collect(),
                heldout_before_m: r.heldout.before_m,
                heldout_after_m: r.heldout.after_m,
                noise_floor_m: r.heldout.noise_floor_m,
                truth_heldout_m: [
                    truth_rms(&r.heldout_detail[0].models, &truth.curves),
                    truth_rms(&r.heldout_detail[1].models, &truth.curves),
                ],
                noisefree_heldout_m: [
                    r.heldout_detail[0].rms_against(&clean),
                    r.heldout_detail[1].rms_against(&clean),
                ],
                baseline_diag: [
                    r.baseline.diagnostics.ljung_box_p,
                    r.baseline.diagnostics.independence_p,
                    r.baseline.diagnostics.whitened_rss_per_n,
                ],
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let name = effect.unwrap_or("none").to_string();
    let truth = Effect::from_name(&name);
    let is_identified = |s: &SeedOutcome| match truth {
        Some(e) => {
            s.accepted.first() == Some(&e.name())
                || (e.is_measurement() && s.accepted.is_empty() && s.ambiguous.contains(&e.name()))
        }
        None => false,
    };
    let median_reduction = |f: &dyn Fn(&SeedOutcome) -> [f64; 2]| {
        let mut v: Vec<f64> =
            outcomes.iter().filter(|s| is_identified(s)).map(|s| 1.0 - f(s)[1] / f(s)[0]).collect();
        v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
        v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
    };
    let count = |f: &dyn Fn(&SeedOutcome) -> bool| outcomes.iter().filter(|s| f(s)).count();
    Ok(BenchScenario {
        effect: name,
        seeds: outcomes.len(),
        any_accepted: count(&|s| !s.accepted.is_empty() || !s.ambiguous.is_empty()),
        identified: count(&|s| is_identified(s)),
        identified_heldout_halved: count(&|s| {
            is_identified(s) && s.heldout_after_m <= 0.5 * s.heldout_before_m
        }),
        median_heldout_reduction: median_reduction(&|s| [s.heldout_before_m, s.heldout_after_m]),
        unexplained_or_ambiguous: count(&|s| s.verdict == "unexplained" || s.verdict == "ambiguous"),
        accepted_raising_heldout: count(&|s| {
            !s.accepted.is_empty() && s.heldout_after_m > s.heldout_before_m
        }),
        confident_raising_heldout: count(&|s| {
            s.verdict == "explained" && s.heldout_after_m > s.heldout_before_m
        }),
        verdict_clean: count(&|s| s.verdict == "clean"),
        identified_truth_halved: count(&|s| {
            is_identified(s) && s.truth_heldout_m[1] <= 0.5 * s.truth_heldout_m[0]
        }),
        median_truth_reduction: median_reduction(&|s| s.truth_heldout_m),
        identified_noisefree_halved: count(&|s| {
            is_identified(s) && s.noisefree_heldout_m[1] <= 0.5 * s.noisefree_heldout_m[0]
        }),
        median_noisefree_reduction: median_reduction(&|s| s.noisefree_heldout_m),
        outcomes,
    })
}

/// The campaign of the acceptance bench: 4 tests at 2 kHz (0.1 s pre-trigger, 0.3 s record), the
/// realistic magnitudes of [`crate::residual::synth`].
pub fn bench_config() -> SynthConfig {
    SynthConfig { n_tests: 4, rate_hz: 2000.0, ..SynthConfig::default() }
}

/// Loop options of the acceptance bench.
pub fn bench_options() -> LoopOptions {
    LoopOptions { grid_points: 150, ..LoopOptions::default() }
}

/// Every scenario of the acceptance bench: clean (`clean_seeds`), each library effect and the
/// out-of-library effect (`effect_seeds`).
pub fn full_bench(clean_seeds: u64, effect_seeds: u64) -> Result<Vec<BenchScenario>> {
    let base = bench_config();
    let o = bench_options();
    let mut out = vec![scenario(&base, None, 0..clean_seeds, &o)?];
    for e in Effect::library(o.kind) {
        out.push(scenario(&base, Some(e.name()), 1000..1000 + effect_seeds, &o)?);
    }
    out.push(scenario(&base, Some(OUT_OF_LIBRARY), 2000..2000 + effect_seeds, &o)?);
    Ok(out)
}

/// The campaign of the archive bench (issue 11): records as archives hold them, starting at the
/// trigger (no pre-trigger window, so no channel bias: the channels were zeroed before the record),
/// 0.03 g white noise and 0.01 g quantisation on both channels; 4 tests at 2 kHz, 0.3 s.
pub fn archive_config() -> SynthConfig {
    SynthConfig {
        n_tests: 4,
        rate_hz: 2000.0,
        t_pre_s: 0.0,
        channel_bias_g: 0.0,
        sigma_g: 0.03,
        lsb_g: 0.01,
        ..SynthConfig::default()
    }
}

/// Effects of the archive bench's identification table (issue 11, acceptance 1). `bottoming` runs
/// with a linear baseline on the bilinear truth; the others with the bilinear baseline.
pub const ARCHIVE_EFFECTS: [&str; 7] =
    ["accel_bias", "time_offset", "hysteresis", "stiffening", "second_mode", "separation", "bottoming"];

/// Loop options of a scenario of the archive bench: the bench options, with a linear baseline for
/// `bottoming`; no noise flag (the noise is estimated from the records).
pub fn archive_options(effect: Option<&str>) -> LoopOptions {
    let kind = if effect == Some(Effect::Bottoming.name()) { ModelKind::Linear } else { ModelKind::Bilinear };
    LoopOptions { kind, ..bench_options() }
}

/// Every scenario of the archive bench: clean (`clean_seeds`, seeds 0..) and each of
/// [`ARCHIVE_EFFECTS`] (`effect_seeds`, seeds 1000..).
pub fn archive_bench(clean_seeds: u64, effect_seeds: u64) -> Result<Vec<BenchScenario>> {
    let base = archive_config();
    let mut out = vec![scenario(&base, None, 0..clean_seeds, &archive_options(None))?];
    for e in ARCHIVE_EFFECTS {
        out.push(scenario(&base, Some(e), 1000..1000 + effect_seeds, &archive_options(Some(e)))?);
    }
    Ok(out)
}
