//! `egress atb`: ATB interoperability. `import` turns an ATB deck into egress's occupant, seat and
//! scenario files; `compare` lays a run beside a reference run (e.g. ATB V.3's own run of the same
//! deck), channel by channel.

use std::path::PathBuf;

use crate::atb::compare::{compare, Table};
use crate::atb::import::import_deck;
use crate::io::temp_name::user_path;
use crate::io::write::{write_atomic, write_json, RunDir};
use crate::plot::{draw_grid, Chart, Line};
use crate::Result;

/// Arguments of `egress atb`.
#[derive(clap::Args, Debug)]
pub struct AtbArgs {
    #[command(subcommand)]
    pub command: AtbCommand,
}

/// `egress atb` subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum AtbCommand {
    /// Import an ATB deck (`.lin`): write `occupant.ron`, `seat.ron` and `scenario.ron`.
    Import(ImportArgs),
    /// Compare a run with a reference run: RMS difference as % of peak, peaks, overlays.
    Compare(AtbCompareArgs),
}

/// Arguments of `egress atb import`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress atb import validation/atb/decks/ejection.lin --out out/ejection\n  egress atb import validation/atb/decks/ejection.lin --body validation/atb/decks/gebod-50m.ain --out out/gebod\n  egress simulate --scenario out/ejection/scenario.ron --out out/ejection-run\n\nA card or field value egress does not model, or a value the occupant or seat validation refuses (the\nchecks `simulate` makes when it loads the files: a weight or principal moment <= 0, a negative joint\nstop, ...), exits 2 naming the deck line, the card and the field, and writes nothing\n(validation/atb/cards.md tables what is read)."
)]
pub struct ImportArgs {
    /// The deck (list-directed `.lin`).
    pub deck: PathBuf,
    /// A GEBOD body file (`.ain`) in place of the deck's occupant segments and joints.
    #[arg(long)]
    pub body: Option<PathBuf>,
    /// Output folder for `occupant.ron`, `seat.ron`, `scenario.ron`.
    #[arg(long)]
    pub out: PathBuf,
}

/// Arguments of `egress atb compare`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress simulate --occupant atb-95m --seat aces2 --no-settle --out out/aces2\n  egress atb compare out/aces2 validation/atb/reference/base.csv --out out/aces2-vs-atb"
)]
pub struct AtbCompareArgs {
    /// The run: a `simulate` output folder (its `atb_channels.csv`) or a CSV with `time[s]`.
    pub run: PathBuf,
    /// The reference: a folder with `atb_channels.csv` or a CSV with the same column names.
    pub reference: PathBuf,
    /// Output folder for `compare.md`, `compare.json` and `compare.png`.
    #[arg(long, default_value = "out/atb-compare")]
    pub out: PathBuf,
    /// Label of the run in the report.
    #[arg(long, default_value = "egress")]
    pub run_label: String,
    /// Label of the reference in the report.
    #[arg(long, default_value = "ATB")]
    pub reference_label: String,
}

/// Run the command.
pub fn run(a: &AtbArgs) -> Result<()> {
    match &a.command {
        AtbCommand::Import(i) => run_import(i),
        AtbCommand::Compare(c) => run_compare(c),
    }
}

fn run_import(a: &ImportArgs) -> Result<()> {
    let imported = import_deck(&a.deck, a.body.as_deref())?;
    let out = RunDir::begin(&a.out)?;
    let w = imported.write(out.path(), &a.deck.display().to_string())?;
    out.commit()?;
    let (o, s) = (&imported.occupant, &imported.seat);
    println!(
        "{}: occupant \"{}\" ({} segments, {} joints), seat \"{}\" ({} planes, {} functions, {} plane and {} segment contacts, {} belts, {} wind allocations); run to {} s",
        a.deck.display(),
        o.name,
        o.segments.len(),
        o.joints.len(),
        s.name,
        s.planes.len(),
        s.functions.len(),
        s.plane_contacts.len(),
        s.segment_contacts.len(),
        s.harness.as_ref().map_or(0, |h| h.belts.len()),
        s.wind.as_ref().map_or(0, |w| w.allocations.len()),
        imported.run.end_time_s()
    );
    println!("wrote {}, {}, {}", user_path(&w.occupant), user_path(&w.seat), user_path(&w.scenario));
    Ok(())
}

fn run_compare(a: &AtbCompareArgs) -> Result<()> {
    let run = Table::read(&a.run)?;
    let reference = Table::read(&a.reference)?;
    let cmp = compare(&run, &reference)?;
    let out = RunDir::begin(&a.out)?;
    let md = cmp.markdown(&a.run_label, &a.reference_label);
    write_atomic(&out.path().join("compare.md"), md.as_bytes())?;
    write_json(&out.path().join("compare.json"), &cmp)?;
    let mut charts = Vec::new();
    let overlay = |name: &str, title: String, y: &str, scale: f64, rel0: bool| -> Option<Chart> {
        let side = |t: &Table, c: usize| {
            let v = t.column(name)?;
            let v0 = if rel0 { v[0] } else { 0.0 };
            Some(Line::new(
                if c == 0 { a.reference_label.clone() } else { a.run_label.clone() },
                t.time().to_vec(),
                v.iter().map(|x| (x - v0) * scale).collect(),
                c,
            ))
        };
        Some(Chart {
            title,
            x_label: "time [s]".into(),
            y_label: y.into(),
            lines: vec![side(&reference, 0)?, side(&run, 1)?],
        })
    };
    for axis in ["x", "y", "z"] {
        charts.extend(overlay(
            &format!("cg_{axis}[m]"),
            format!("whole-body C.G. {axis}, seat frame, from t0"),
            "[mm]",
            1e3,
            true,
        ));
    }
    for c in &cmp.channels {
        charts.extend(overlay(&c.channel, c.channel.clone(), "", 1.0, false));
    }
    if !charts.is_empty() {
        // a grid, three panels a row, rather than one column of dozens
        draw_grid(&out.path().join("compare.png"), &charts, 3, 600, 260)?;
    }
    out.commit()?;
    print!("{md}");
    println!("wrote {}", a.out.display());
    Ok(())
}
