//! `egress synth`: synthetic campaigns with a known effect (or the acceptance bench).

use std::path::PathBuf;

use crate::residual::bench::full_bench;
use crate::residual::synth::{generate, record_csv, SynthConfig};
use crate::Result;

/// Arguments of `egress synth`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress synth --out campaign --effect hysteresis --tests 9 --rate-hz 10000 --seed 3\n  egress synth --bench --out validation/loop/results   # the acceptance numbers (minutes)\n\n  egress synth --out archive --t-pre-s 0 --sigma-g 0.03 --lsb-g 0.01   # records start at trigger\n  egress synth --out digitized --t-pre-s 0 --cg-disp-sigma-m 1e-4         # digitized cg_disp curves\n\nWrites test01.csv ... (time[s], seat_accel[g], occupant_accel[g], by default with a 0.1 s pre-trigger\nwindow; with --cg-disp-sigma-m time[s], seat_accel[m/s^2], cg_disp[m]) and truth.json. --effect:\nnone, an effect of the library, or pan_resonance (outside the library)."
)]
pub struct SynthArgs {
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Injected effect (`none`, a library effect, or `pan_resonance`).
    #[arg(long, conflicts_with = "bench", default_value = "none")]
    pub effect: String,
    /// Number of tests.
    #[arg(long, conflicts_with = "bench", default_value_t = 9)]
    pub tests: usize,
    /// Sample rate \[Hz\].
    #[arg(long, conflicts_with = "bench", default_value_t = 10_000.0, allow_hyphen_values = true)]
    pub rate_hz: f64,
    /// RNG seed.
    #[arg(long, conflicts_with = "bench", default_value_t = 1)]
    pub seed: u64,
    /// Effect magnitude multiplier (1 = the documented realistic magnitude).
    #[arg(long, conflicts_with = "bench", default_value_t = 1.0, allow_hyphen_values = true)]
    pub scale: f64,
    /// White noise per accelerometer channel \[g\].
    #[arg(long, conflicts_with = "bench", default_value_t = 0.05, allow_hyphen_values = true)]
    pub sigma_g: f64,
    /// Digitizer step (quantisation) of both accelerometer channels \[g\] (0: none).
    #[arg(long, conflicts_with = "bench", default_value_t = 0.005, allow_hyphen_values = true)]
    pub lsb_g: f64,
    /// Pre-trigger window \[s\] (0: the records start at the trigger).
    #[arg(long, conflicts_with = "bench", default_value_t = 0.1, allow_hyphen_values = true)]
    pub t_pre_s: f64,
    /// Record length after the trigger \[s\].
    #[arg(long, conflicts_with = "bench", default_value_t = 0.3, allow_hyphen_values = true)]
    pub t_end_s: f64,
    /// Constant bias of each channel (nominal, random sign, x[0.5, 1.5]) \[g\]. Default 0.1 with a
    /// pre-trigger window (its mean removes it), 0 without (records starting at the trigger come from
    /// channels zeroed before it; a residual zero shift is the `accel_bias` effect).
    #[arg(long, conflicts_with = "bench", allow_hyphen_values = true)]
    pub channel_bias_g: Option<f64>,
    /// Write digitized C.G. displacement curves (`cg_disp[m]`) with this white digitizing noise \[m\]
    /// instead of the raw accelerometer pair.
    #[arg(long, conflicts_with = "bench", allow_hyphen_values = true)]
    pub cg_disp_sigma_m: Option<f64>,
    /// Occupant weight \[lbf\].
    #[arg(long, conflicts_with = "bench", default_value_t = 145.0, allow_hyphen_values = true)]
    pub weight_lb: f64,
    /// Run the acceptance bench instead and write `bench.json` into --out.
    #[arg(long)]
    pub bench: bool,
    /// Clean seeds of the bench.
    #[arg(long, requires = "bench", default_value_t = 40)]
    pub clean_seeds: u64,
    /// Seeds per effect of the bench.
    #[arg(long, requires = "bench", default_value_t = 40)]
    pub effect_seeds: u64,
}

/// Run `egress synth`.
pub fn run(args: &SynthArgs) -> Result<()> {
    if args.bench {
        if args.clean_seeds == 0 || args.effect_seeds == 0 {
            return Err(crate::Error::invalid(
                "command line",
                "--clean-seeds/--effect-seeds",
                "need at least one seed each",
            ));
        }
        let scenarios = full_bench(args.clean_seeds, args.effect_seeds)?;
        for s in &scenarios {
            println!(
                "{:<18} seeds {:>3}  any accepted {:>3}  identified {:>3}  held-out halved {:>3}  median held-out reduction {:>5.2}  unexplained/ambiguous {:>3}",
                s.effect, s.seeds, s.any_accepted, s.identified, s.identified_heldout_halved, s.median_heldout_reduction, s.unexplained_or_ambiguous
            );
        }
        let out = crate::io::write::RunDir::begin(&args.out)?;
        crate::io::write::write_json(&out.path().join("bench.json"), &scenarios)?;
        return out.commit();
    }
    let cfg = SynthConfig {
        n_tests: args.tests,
        rate_hz: args.rate_hz,
        effect: if args.effect == "none" { None } else { Some(args.effect.clone()) },
        scale: args.scale,
        sigma_g: args.sigma_g,
        lsb_g: args.lsb_g,
        t_pre_s: args.t_pre_s,
        t_end_s: args.t_end_s,
        channel_bias_g: args.channel_bias_g.unwrap_or(if args.t_pre_s > 0.0 { 0.1 } else { 0.0 }),
        cg_disp_sigma_m: args.cg_disp_sigma_m,
        weight_lb: args.weight_lb,
        seed: args.seed,
    };
    cfg.validate()?;
    let (records, truth) = generate(&cfg)?;
    let out = crate::io::write::RunDir::begin(&args.out)?;
    for r in &records {
        crate::io::write::write_atomic(
            &out.path().join(format!("{}.csv", r.name)),
            record_csv(r).as_bytes(),
        )?;
    }
    crate::io::write::write_json(&out.path().join("truth.json"), &truth)?;
    out.commit()?;
    println!("wrote {} tests and truth.json to {}", records.len(), args.out.display());
    Ok(())
}
