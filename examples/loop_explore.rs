use egress::residual::synth::{generate, SynthConfig};
use egress::residual::{prepare, run_loop, LoopOptions};
use egress::units::LB_MASS;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let effect = args.get(1).cloned().filter(|s| s != "none");
    let seeds: u64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(3);
    let n_tests: usize = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(4);
    let rate: f64 = args.get(4).map(|s| s.parse().unwrap()).unwrap_or(2000.0);
    for seed in 0..seeds {
        let cfg = SynthConfig { n_tests, rate_hz: rate, effect: effect.clone(), seed, ..SynthConfig::default() };
        let (recs, _truth) = generate(&cfg).unwrap();
        let o = LoopOptions { grid_points: 150, ..LoopOptions::default() };
        let t0 = std::time::Instant::now();
        let tests = prepare(&recs, &o).unwrap();
        let r = run_loop(tests, 145.0 * LB_MASS, &o).unwrap();
        println!("seed {seed}: {} acc {:?} amb {:?} rms {:.2}->{:.2} mm ho {:.2}->{:.2} mm LB {:.3} ind {:.3} rssw/n {:.2} -> LB {:.3} ind {:.3} rssw/n {:.2} [{:.2}s]",
          r.verdict, r.accepted.iter().map(|e| e.name()).collect::<Vec<_>>(), r.ambiguous.iter().map(|e| e.name()).collect::<Vec<_>>(),
          r.baseline.rms_error_m*1e3, r.final_.rms_error_m*1e3, r.heldout.before_m*1e3, r.heldout.after_m*1e3,
          r.baseline.diagnostics.ljung_box_p, r.baseline.diagnostics.independence_p, r.baseline.diagnostics.whitened_rss_per_n,
          r.final_.diagnostics.ljung_box_p, r.final_.diagnostics.independence_p, r.final_.diagnostics.whitened_rss_per_n, t0.elapsed().as_secs_f64());
        if args.get(5).is_some() {
            for c in r.candidates.iter().filter(|c| c.round == 1) {
                println!("   {:18} dBIC {:9.1} p {:.2e} wald {:?} ho {:?} fail {:?}", c.effect.name(), c.significance.delta_bic, c.significance.p_value, c.wald_t.map(|x| (x*10.0).round()/10.0), c.heldout_m.map(|(a,b)| ((a*1e6).round()/1e3,(b*1e6).round()/1e3)), c.failed_gate);
            }
        }
    }
}
