//! Acceptance (issue 2, item 3): the fitter recovers known parameters from synthetic noisy data; the
//! true values lie inside the reported 95 % intervals in at least 90 % of seeds, for linear and bilinear
//! fits, single test and campaign. Noise: white Gaussian displacement noise (digitizing error), the case
//! the Jacobian intervals are built for.

use egress::fit::problem::FitSeries;
use egress::fit::{fit, FitOptions};
use egress::lumped::model::ModelKind;
use egress::lumped::model::{DampingMode, LumpedModel, Spring};
use egress::lumped::solver::simulate;
use egress::paper::pulse::TowerStats;
use egress::units::{INCH, LBF_PER_IN, LB_MASS};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

const SEEDS: u64 = 100;
const NOISE_M: f64 = 0.25e-3;

fn pulses() -> Vec<(Vec<f64>, Vec<f64>)> {
    // Table 1 rows 5842, 5843, 5850 (peak g, max vel ft/s, t max vel s, thrust end s); 0.3 s at 10 kHz
    [(13.2, 36.34, 0.149, 0.182), (15.5, 45.5, 0.170, 0.169), (19.4, 37.72, 0.154, 0.172)]
        .iter()
        .map(|&(p, v, tv, te)| {
            TowerStats { peak_g: p, max_vel_ft_per_s: v, t_max_vel_s: tv, t_thrust_end_s: te }
                .pulse("t")
                .unwrap()
                .sample(1e-4, 0.3)
        })
        .collect()
}

fn synth(model: &LumpedModel, pulses: &[(Vec<f64>, Vec<f64>)], rng: &mut ChaCha8Rng) -> Vec<FitSeries> {
    let noise = Normal::new(0.0, NOISE_M).unwrap();
    pulses
        .iter()
        .enumerate()
        .map(|(i, (t, a))| {
            let r = simulate("synth", model, t, a).unwrap();
            let mut d: Vec<f64> = r.cg_disp_m.iter().map(|x| x + noise.sample(rng)).collect();
            d[0] = 0.0;
            FitSeries {
                name: format!("test{i}"),
                time_s: t.clone(),
                seat_accel_mps2: a.clone(),
                cg_disp_m: d,
            }
        })
        .collect()
}

fn coverage(kind: ModelKind, truth: &LumpedModel, truth_vec: &[f64], campaign: bool) {
    let all = pulses();
    let used: Vec<_> = if campaign { all } else { vec![all[1].clone()] };
    let mut hits = vec![0u32; truth_vec.len()];
    let mut worst_rel = vec![0.0f64; truth_vec.len()];
    for seed in 0..SEEDS {
        let mut rng = ChaCha8Rng::seed_from_u64(1000 + seed);
        let tests = synth(truth, &used, &mut rng);
        let rep = fit(&tests, truth.mass_kg, kind, &FitOptions::default()).unwrap();
        for (j, e) in rep.estimates.iter().enumerate() {
            if e.ci95[0] <= truth_vec[j] && truth_vec[j] <= e.ci95[1] {
                hits[j] += 1;
            }
            worst_rel[j] = worst_rel[j].max(((e.value - truth_vec[j]) / truth_vec[j]).abs());
        }
    }
    eprintln!(
        "{kind:?} campaign={campaign}: coverage {hits:?} of {SEEDS}, worst relative error {worst_rel:?}"
    );
    for (j, h) in hits.iter().enumerate() {
        assert!(
            *h as f64 >= 0.9 * SEEDS as f64,
            "{kind:?} campaign={campaign}: parameter {j} covered in {h}/{SEEDS} seeds"
        );
    }
}

fn linear_truth() -> (LumpedModel, Vec<f64>) {
    let k = 1500.0 * LBF_PER_IN;
    let m = LumpedModel::new("truth", 145.0 * LB_MASS, Spring::linear(k), 0.3, DampingMode::RatioEachPhase)
        .unwrap();
    (m, vec![k, 0.3])
}

fn bilinear_truth() -> (LumpedModel, Vec<f64>) {
    let (k1, k2, d) = (1000.0 * LBF_PER_IN, 2000.0 * LBF_PER_IN, 0.75 * INCH);
    let m = LumpedModel::new(
        "truth",
        145.0 * LB_MASS,
        Spring::bilinear(k1, k2, d),
        0.3,
        DampingMode::RatioEachPhase,
    )
    .unwrap();
    (m, vec![k1, k2, d, 0.3])
}

#[test]
fn linear_single_test_intervals_cover_truth() {
    let (m, v) = linear_truth();
    coverage(ModelKind::Linear, &m, &v, false);
}

#[test]
fn linear_campaign_intervals_cover_truth() {
    let (m, v) = linear_truth();
    coverage(ModelKind::Linear, &m, &v, true);
}

#[test]
fn bilinear_single_test_intervals_cover_truth() {
    let (m, v) = bilinear_truth();
    coverage(ModelKind::Bilinear, &m, &v, false);
}

#[test]
fn bilinear_campaign_intervals_cover_truth() {
    let (m, v) = bilinear_truth();
    coverage(ModelKind::Bilinear, &m, &v, true);
}
