use egress::residual::bench::{bench_config, bench_options, scenario};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seeds: u64 = args[2].parse().unwrap();
    let eff = if args[1] == "none" { None } else { Some(args[1].as_str()) };
    let t0 = std::time::Instant::now();
    let s = scenario(&bench_config(), eff, 1000..1000 + seeds, &bench_options()).unwrap();
    println!("{:18} seeds {} any {} ident {} halved {} medred {:.2} unexpl/amb {} raise {} clean {} [{:.1}s]", s.effect, s.seeds, s.any_accepted, s.identified, s.identified_heldout_halved, s.median_heldout_reduction, s.unexplained_or_ambiguous, s.accepted_raising_heldout, s.verdict_clean, t0.elapsed().as_secs_f64());
    for o in s.outcomes.iter().filter(|o| o.accepted.first().map_or(true, |a| *a != s.effect)) { println!("   {:?}", o); }
}
