//! Issue 3, item 7 and issue 8, item 5: 0.5 s of the default ACES II run (GEBOD 50th male, impulse
//! joints, dt = 1e-4 s, the seat turning, windblast and harness friction on) from the settled state,
//! one core. Target < 0.1 s; the
//! peer (MuJoCo 4.0.1) runs side by side in `bench/peer/run.sh`. The settle (done once per scenario,
//! reused by every run) is benchmarked separately, and so is ATB's own ACES II deck (the ATB 95th, no
//! settle) beside ATB V.3's time. Results: `validation/benchmarks.md`, `validation/atb/README.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use egress::engine::run::run;
use egress::engine::world::World;
use egress::scenario::build::build;
use egress::scenario::settle::settle;
use egress::spec::scenario::ScenarioSpec;

fn benches(c: &mut Criterion) {
    let spec = ScenarioSpec::default_for("gebod-50m", "aces2");
    let sc = build(&spec, "bench").unwrap();
    let (settled, _) = settle(&sc, spec.settle_max_s).unwrap();
    let mut s = settled.settings;
    s.record_bodies = false;
    let mut g = c.benchmark_group("multibody");
    g.sample_size(10);
    g.bench_function("aces2_gebod50m_0.5s_dt1e-4_impulse", |b| {
        b.iter(|| run(&settled.assembly, &s).unwrap())
    });
    // the same run with the wind load recomputed every 5 steps (0.5 ms) and held in between
    let mut sw = s;
    sw.wind_every = 5;
    g.bench_function("aces2_gebod50m_0.5s_dt1e-4_impulse_wind_every5", |b| {
        b.iter(|| run(&settled.assembly, &sw).unwrap())
    });
    // the breakdown of the first figure (bench/peer/run.sh reports it): the same run without the
    // windblast, and rapier's own step alone (the same bodies and joints, no egress force stage)
    let mut calm = spec.clone();
    calm.wind = false;
    let (calm, _) = settle(&build(&calm, "bench").unwrap(), spec.settle_max_s).unwrap();
    let mut sc_calm = calm.settings;
    sc_calm.record_bodies = false;
    g.bench_function("aces2_gebod50m_0.5s_dt1e-4_impulse_no_wind", |b| {
        b.iter(|| run(&calm.assembly, &sc_calm).unwrap())
    });
    let steps = (s.duration_s / s.dt).round() as usize;
    g.bench_function("rapier_step_only_gebod50m_5000_steps", |b| {
        b.iter(|| {
            let mut w = World::new(&settled.assembly, s.method, s.dt, s.pgs_iterations);
            for _ in 0..steps {
                w.step();
            }
            w
        })
    });
    let mut sm = s;
    sm.method = egress::spec::choice::JointMethod::Multibody;
    sm.duration_s = 0.05;
    g.bench_function("aces2_gebod50m_0.05s_dt1e-4_multibody", |b| {
        b.iter(|| run(&settled.assembly, &sm).unwrap())
    });
    g.bench_function("settle_gebod50m_aces2", |b| b.iter(|| settle(&sc, spec.settle_max_s).unwrap()));
    // issue 9, acceptance 3: ATB's ACES II deck as ATB runs it (its 95th male from the deck's initial
    // posture, no settle, ATB's contact and harness rules, wind every step), the deck's 0.5 s; ATB
    // V.3 took 1.2 s wall on this machine (validation/atb/README.md)
    let mut atb = ScenarioSpec::default_for("atb-95m", "aces2");
    atb.settle_s = 0.0;
    atb.belt_lift_off = true;
    let deck = build(&atb, "bench").unwrap();
    let mut sa = deck.settings;
    sa.record_bodies = false;
    g.bench_function("atb_deck_aces2_atb95m_0.5s_no_settle", |b| {
        b.iter(|| run(&deck.assembly, &sa).unwrap())
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
