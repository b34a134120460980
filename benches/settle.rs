//! Issue 12, item 2: the 1 g settle of the default scenario (GEBOD 50th male, ACES II), target
//! <= 100 ms: a damped relaxation at 5e-4 s and the exact check at the run's 1e-4 s step
//! (`scenario::settle`). The same settle at the run's step throughout, as before issue 12 (1e-4 s,
//! 20 1/s damping, 1 s first chunk), beside it for comparison. Results: `bench/sweep/results.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use egress::scenario::build::build;
use egress::scenario::settle::{settle_with, Relaxation};
use egress::spec::scenario::ScenarioSpec;

fn benches(c: &mut Criterion) {
    let spec = ScenarioSpec::default_for("gebod-50m", "aces2");
    let sc = build(&spec, "bench").unwrap();
    let mut g = c.benchmark_group("settle");
    g.sample_size(10);
    g.bench_function("settle_gebod50m_aces2", |b| {
        b.iter(|| settle_with(&sc, spec.settle_max_s, Relaxation::of(&sc)).unwrap())
    });
    let mut old = sc.clone();
    old.settings.settle_s = 1.0;
    g.bench_function("settle_gebod50m_aces2_at_run_step_damping20", |b| {
        b.iter(|| {
            settle_with(&old, spec.settle_max_s, Relaxation { dt_s: 1e-4, damping_per_s: 20.0 }).unwrap()
        })
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
