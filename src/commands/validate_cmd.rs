//! `egress validate-multibody`: the multibody validation report (convergence, lumped fits of the
//! multibody C.G. beside the paper's Table 2, Hybrid III vs Table 1).

use std::path::PathBuf;

use crate::progress::Progress;
use crate::studies::validation::{markdown, run_with_progress as validate};
use crate::Result;

/// Arguments of `egress validate-multibody`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  egress validate-multibody --out validation/multibody/results")]
pub struct ValidateArgs {
    /// Output folder.
    #[arg(long, default_value = "out/validate-multibody")]
    pub out: PathBuf,
}

/// Run the command.
pub fn run(a: &ValidateArgs) -> Result<()> {
    // on stderr: a bar on a terminal, plain lines otherwise
    let progress = Progress::stderr("egress validate-multibody", 0);
    let out = crate::io::write::RunDir::begin(&a.out)?;
    let rep = validate(Some(out.path()), &progress)?;
    out.commit()?;
    progress.finish();
    print!("{}", markdown(&rep));
    println!("\nwrote {}", a.out.display());
    Ok(())
}
