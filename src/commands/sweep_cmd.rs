//! `egress sweep`: many `simulate` runs over a design of `--set` values, in parallel, one row each
//! in `summary.csv`.

use std::path::PathBuf;

use crate::commands::scenario_args::{RunArgs, ScenarioArgs};
use crate::scenario::provenance::Provenance;
use crate::sweep::design::{parse_vary, read_plan, Design, Shard};
use crate::sweep::runner::{run_sweep, Sweep};
use crate::sweep::summary::header;
use crate::{Error, Result};

/// Arguments of `egress sweep`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress sweep --vary belt_slack_in=0,0.5,1,1.5 --vary cushion_scale=0.6,0.8,1,1.2,1.4 --vary pulse_scale=0.8,0.9,1,1.1,1.2 --out out/sweep\n  egress sweep --plan examples/plan.ron --shard 2/4 --out out/sweep-2   (then: egress merge out/sweep-1 out/sweep-2 out/sweep-3 out/sweep-4 --out out/sweep)\n\nPlan file (RON): (factors: [(key: \"belt_slack_in\", values: [\"0\", \"1\"])], hypercube: Some((seed: 7, samples: 20, ranges: [(key: \"cushion_scale\", min: 0.5, max: 1.5)])))\nEvery --set key of `egress simulate` can vary."
)]
pub struct SweepArgs {
    /// Scenario file (RON); flags below override it.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Occupant, seat, pulse and run options (those of `egress simulate`).
    #[command(flatten)]
    pub base: ScenarioArgs,
    /// A factor of the full factorial: `--vary KEY=V1,V2,...` (repeatable; the first varies slowest).
    #[arg(long, value_name = "KEY=V1,V2,...")]
    pub vary: Vec<String>,
    /// Plan file (RON): more factor lists and a seeded Latin hypercube.
    #[arg(long)]
    pub plan: Option<PathBuf>,
    /// Worker threads, 1 to 1024 (default: one per core). The results do not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=crate::limits::MAX_JOBS))]
    pub jobs: Option<u64>,
    /// Run only shard I of N (`I/N`, contiguous blocks of runs); join the shards with `egress merge`.
    #[arg(long)]
    pub shard: Option<String>,
    /// Also write each run's `simulate` outputs to `OUT/runs/<id>/`.
    #[arg(long)]
    pub runs: bool,
    /// Output folder (`summary.csv`, `header.txt`, `rows/`, `runs/`); a folder holding part of the
    /// same sweep is resumed.
    #[arg(long)]
    pub out: PathBuf,
}

impl SweepArgs {
    /// The base scenario's arguments: the scenario file and the flags.
    fn run_args(&self) -> RunArgs {
        RunArgs { scenario: self.scenario.clone(), atb: None, body: None, base: self.base.clone() }
    }
}

/// The header of `summary.csv`: the provenance of the sweep (version, input files with SHA-256,
/// every `--set` value, each varied key's values, the plan, the pulse source, the run count) as
/// `# ` lines, then the column names.
fn sweep_header(prov: &Provenance, vary: &[String], design: &Design) -> String {
    let mut h = format!("# egress sweep summary\n# egress_version: {}\n", prov.egress_version);
    for f in &prov.inputs {
        h.push_str(&format!("# input: {} {} sha256={}\n", f.role, f.path, f.sha256));
    }
    for s in &prov.set {
        h.push_str(&format!("# set: {s}\n"));
    }
    for v in vary {
        h.push_str(&format!("# vary: {v}\n"));
    }
    h.push_str(&format!("# pulse_source: {}\n# runs: {}\n", prov.pulse_source, design.runs.len()));
    h.push_str(&header(&design.keys));
    h
}

/// Run the command.
pub fn run(a: &SweepArgs) -> Result<()> {
    // no deck, so nothing is imported into the output folder
    let (base, src) = a.run_args().spec_into(&a.out)?;
    let mut factors = a.vary.iter().map(|v| parse_vary(v)).collect::<Result<Vec<_>>>()?;
    let plan = a.plan.as_deref().map(read_plan).transpose()?.unwrap_or_default();
    factors.extend(plan.factors.iter().cloned());
    let design = Design::new(&factors, plan.hypercube.as_ref())?;
    // a varied key given again (or a key of the same quantity) would silently override the design,
    // or be overridden by it: every row would be labelled with a value it did not run
    let mut given = a.base.given();
    given.extend(design.keys.iter().map(|k| ("--vary/plan", k.as_str())));
    crate::spec::keys::check_distinct(&given)?;
    let mut files: Vec<(&'static str, PathBuf)> = Vec::new();
    if let Some(p) = &a.scenario {
        files.push(("scenario", p.clone()));
    }
    if let Some(p) = &a.plan {
        files.push(("plan", p.clone()));
    }
    let prov = Provenance::of(&base, &files, &a.base.overrides.set)?;
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?.unwrap_or(Shard::ALL);
    let sw = Sweep {
        base,
        src,
        header: sweep_header(&prov, &a.vary, &design),
        design,
        shard,
        out: a.out.clone(),
        write_runs: a.runs,
        set: a.base.overrides.set.clone(),
        files,
    };
    // on stderr: a bar on a terminal, plain lines otherwise (a Slurm log)
    let progress = true;
    let outcome = match a.jobs {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n as usize)
            .build()
            .map_err(|e| Error::Numerical(format!("thread pool: {e}")))?
            .install(|| run_sweep(&sw, progress))?,
        None => run_sweep(&sw, progress)?,
    };
    println!(
        "sweep: {} runs in shard {}/{} ({} done before, {} settles), {} failed; wrote {}",
        outcome.runs,
        shard.index,
        shard.count,
        outcome.skipped,
        outcome.settles,
        outcome.failed,
        a.out.join("summary.csv").display()
    );
    crate::sweep::row_check::failures(outcome.failed, outcome.runs)
}
