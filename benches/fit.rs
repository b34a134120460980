//! Issue 2, item 7: a bilinear fit of one 0.3 s test at 10 kHz (target < 20 ms) and of a 9-test campaign
//! (target < 200 ms), one core. Results are recorded in `validation/benchmarks.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use egress::fit::problem::FitSeries;
use egress::fit::{fit, FitOptions};
use egress::lumped::model::ModelKind;
use egress::lumped::model::{DampingMode, LumpedModel, Spring};
use egress::lumped::solver::simulate;
use egress::paper::pulse::TowerStats;
use egress::units::{INCH, LBF_PER_IN, LB_MASS};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

/// The nine Table 1 rows whose OCR is legible.
const ROWS: [(f64, f64, f64, f64); 9] = [
    (17.50, 41.27, 0.181, 0.171),
    (15.80, 39.58, 0.186, 0.184),
    (16.00, 39.30, 0.177, 0.173),
    (14.40, 48.00, 0.190, 0.187),
    (16.40, 50.00, 0.220, 0.185),
    (10.16, 30.91, 0.193, 0.237),
    (13.20, 36.34, 0.149, 0.182),
    (15.50, 45.50, 0.170, 0.169),
    (19.40, 37.72, 0.154, 0.172),
];

fn campaign(n: usize) -> (LumpedModel, Vec<FitSeries>) {
    let model = LumpedModel::new(
        "bench",
        145.0 * LB_MASS,
        Spring::bilinear(1000.0 * LBF_PER_IN, 2000.0 * LBF_PER_IN, 0.75 * INCH),
        0.3,
        DampingMode::RatioEachPhase,
    )
    .unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let noise = Normal::new(0.0, 0.25e-3).unwrap();
    let tests = ROWS[..n]
        .iter()
        .enumerate()
        .map(|(i, &(p, v, tv, te))| {
            let (t, a) = TowerStats { peak_g: p, max_vel_ft_per_s: v, t_max_vel_s: tv, t_thrust_end_s: te }
                .pulse("b")
                .unwrap()
                .sample(1e-4, 0.3);
            let r = simulate("b", &model, &t, &a).unwrap();
            let d = r.cg_disp_m.iter().map(|x| x + noise.sample(&mut rng)).collect();
            FitSeries { name: format!("t{i}"), time_s: t, seat_accel_mps2: a, cg_disp_m: d }
        })
        .collect();
    (model, tests)
}

fn benches(c: &mut Criterion) {
    let (model, one) = campaign(1);
    let (_, nine) = campaign(9);
    let mut g = c.benchmark_group("lumped");
    g.sample_size(20);
    g.bench_function("simulate_bilinear_0.3s_10kHz", |b| {
        b.iter(|| simulate("b", &model, &one[0].time_s, &one[0].seat_accel_mps2).unwrap())
    });
    g.bench_function("fit_bilinear_1_test_0.3s_10kHz", |b| {
        b.iter(|| fit(&one, model.mass_kg, ModelKind::Bilinear, &FitOptions::default()).unwrap())
    });
    g.bench_function("fit_bilinear_9_test_campaign", |b| {
        b.iter(|| fit(&nine, model.mass_kg, ModelKind::Bilinear, &FitOptions::default()).unwrap())
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
