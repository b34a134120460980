//! `egress dri`: Dynamic Response Index of a seat pulse.

use crate::commands::pulse_input::PulseArgs;
use crate::lumped::dri;
use crate::Result;

/// Arguments of `egress dri`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress dri --pulse test.csv\n  egress dri --tower 15.5,45.5,0.170,0.169 --json"
)]
pub struct DriArgs {
    #[command(flatten)]
    pub pulse: PulseArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Run the command.
pub fn run(a: &DriArgs) -> Result<()> {
    let (name, t, acc) = a.pulse.load()?;
    let d = dri(&name, &t, &acc)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&d).map_err(|e| crate::Error::Numerical(e.to_string()))?);
    } else {
        println!("pulse {name}: DRI {:.2} (max spinal compression {:.2} mm at {:.4} s; w = 52.9 rad/s, zeta = 0.224)", d.dri, d.max_compression_m * 1e3, d.time_of_max_s);
    }
    Ok(())
}
