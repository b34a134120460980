//! `egress seat`: a seat file as a user writes it. `check` validates it and tables which function
//! each contact uses (with each plane's role); `plot` draws its planes, belt paths and the settled
//! occupant's ellipsoids in side and front view.

use std::path::PathBuf;

use crate::commands::scenario_args::{OccupantArg, OverrideArgs};
use crate::io::write::{check_output_file, write_atomic};
use crate::model::seat_report::seat_report;
use crate::outputs::seat_plot::{draw_seat, picture};
use crate::plot::check_plot_path;
use crate::scenario::build::build;
use crate::scenario::settle::settle;
use crate::spec::scenario::ScenarioSpec;
use crate::{Error, Result};

/// Arguments of `egress seat`.
#[derive(clap::Args, Debug)]
pub struct SeatArgs {
    #[command(subcommand)]
    pub command: SeatCommand,
}

/// `egress seat` subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum SeatCommand {
    /// Validate a seat file and table its planes (with their roles), contacts and function use.
    Check(CheckArgs),
    /// Draw a seat: side and front views of its planes, belt paths and the settled occupant.
    Plot(PlotArgs),
}

/// Arguments of `egress seat check`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress seat check seats/aces2.ron\n  egress seat check tower --json\n  egress seat check my_seat.ron --occupant atb-95m --out my_seat_check.md"
)]
pub struct CheckArgs {
    /// Seat: a built-in name (aces2, tower) or a RON file.
    pub seat: String,
    /// The occupant whose segment names the contacts must use.
    #[command(flatten)]
    pub occupant: OccupantArg,
    /// Print the report as JSON instead of markdown.
    #[arg(long)]
    pub json: bool,
    /// Also write the markdown report to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Arguments of `egress seat plot`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress seat plot seats/aces2.ron --out seat.png\n  egress seat plot aces2 --set back_angle_deg=8 --out steeper.png\n  egress seat plot tower --occupant atb-95m --no-settle --out tower.svg"
)]
pub struct PlotArgs {
    /// Seat: a built-in name (aces2, tower) or a RON file.
    pub seat: String,
    /// The occupant drawn in it.
    #[command(flatten)]
    pub occupant: OccupantArg,
    /// Its settle (`--no-settle`: the initial posture) and `--set` overrides (e.g. `back_angle_deg=8`).
    #[command(flatten)]
    pub overrides: OverrideArgs,
    /// Output picture (`.png` or `.svg`).
    #[arg(long, default_value = "seat.png")]
    pub out: PathBuf,
}

/// Run `egress seat`.
pub fn run(a: &SeatArgs) -> Result<()> {
    match &a.command {
        SeatCommand::Check(c) => check(c),
        SeatCommand::Plot(p) => plot(p),
    }
}

fn check(a: &CheckArgs) -> Result<()> {
    // what `simulate` builds from it (force laws, friction, belts, motion), so that a seat this
    // check passes is one a run accepts; no settle
    if let Some(p) = &a.out {
        check_output_file("--out", p, &[])?;
    }
    let sc = build(
        &ScenarioSpec {
            posture: Some("deck".into()),
            ..ScenarioSpec::default_for(a.occupant.name(), &a.seat)
        },
        &a.seat,
    )?;
    let rep = seat_report(&sc.config.seat, &a.seat);
    let md = rep.markdown();
    if let Some(p) = &a.out {
        write_atomic(p, md.as_bytes())?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rep).map_err(|e| Error::Numerical(e.to_string()))?);
    } else {
        print!("{md}");
    }
    Ok(())
}

fn plot(a: &PlotArgs) -> Result<()> {
    check_plot_path(&a.out)?;
    let mut spec = ScenarioSpec::default_for(a.occupant.name(), &a.seat);
    a.overrides.apply(&mut spec)?;
    a.overrides.refuse_without_settle(&spec)?;
    let sc0 = build(&spec, &a.seat)?;
    let (sc, st) = settle(&sc0, spec.settle_max_s)?;
    st.require_rest(spec.allow_unsettled)?;
    let settled = st.verdict.split(':').next().unwrap_or_default();
    let title = format!("{} with {} ({settled})", sc.config.seat.name, sc.config.occupant.name);
    draw_seat(&a.out, &picture(&sc), &title)?;
    println!("wrote {}", a.out.display());
    Ok(())
}
