//! `egress merge`: join the shards of a sweep into the `summary.csv` one unsharded run writes.

use std::path::PathBuf;

use crate::sweep::merge::merge;
use crate::Result;

/// Arguments of `egress merge`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example:\n  egress merge out/sweep-1 out/sweep-2 out/sweep-3 out/sweep-4 --out out/sweep"
)]
pub struct MergeArgs {
    /// The shards' output folders (each with its `summary.csv`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output folder for the merged `summary.csv` and `summary.png`: a new or empty folder, or one an
    /// earlier merge wrote (replaced whole), not one holding the shards.
    #[arg(long)]
    pub out: PathBuf,
}

/// Run the command.
pub fn run(a: &MergeArgs) -> Result<()> {
    let m = merge(&a.dirs, &a.out)?;
    println!(
        "merge: {} runs from {} folders, {} failed; wrote {}",
        m.runs,
        a.dirs.len(),
        m.failed,
        a.out.join("summary.csv").display()
    );
    crate::sweep::row_check::failures(m.failed, m.runs)
}
