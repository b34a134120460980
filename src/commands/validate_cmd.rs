//! `egress validate-multibody`: the multibody validation report (convergence, lumped fits of the
//! multibody C.G. beside the paper's Table 2, Hybrid III vs Table 1).

use std::path::PathBuf;

use crate::studies::validation::{markdown, run as validate};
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
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_message("running the multibody validation cases (about a minute)");
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let out = crate::io::write::RunDir::begin(&a.out)?;
    let rep = validate(Some(out.path()))?;
    out.commit()?;
    bar.finish_and_clear();
    print!("{}", markdown(&rep));
    println!("\nwrote {}", a.out.display());
    Ok(())
}
