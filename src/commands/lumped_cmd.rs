//! `egress lumped`: simulate a lumped parameter file on a pulse.

use std::path::PathBuf;

use crate::commands::pulse_input::PulseArgs;
use crate::io::testdata::cg_csv;
use crate::io::write::{check_output_file, write_atomic, write_json};
use crate::lumped::dri;
use crate::lumped::model::LumpedModel;
use crate::lumped::solver::simulate;
use crate::plot::{check_plot_path, draw, Chart, Line};
use crate::units::{G, INCH};
use crate::Result;

/// Arguments of `egress lumped`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example:\n  egress lumped validation/paper/table2/tower-145lb-bilinear.ron --tower 15.5,45.5,0.170,0.169 --csv out/cg.csv --plot out/cg.png"
)]
pub struct LumpedArgs {
    /// Lumped parameter file (RON).
    pub params: PathBuf,
    #[command(flatten)]
    pub pulse: PulseArgs,
    /// Write the C.G. displacement in the CSV contract here.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write a JSON summary here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write a plot (PNG or SVG) here.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Summary of a lumped run.
#[derive(Debug, serde::Serialize)]
struct LumpedSummary {
    /// Parameter file.
    pub params: String,
    /// Pulse name.
    pub pulse: String,
    /// Largest compression (= -min cg_disp) \[m\].
    pub peak_compression_m: f64,
    /// Its time \[s\].
    pub time_of_peak_s: f64,
    /// Largest rebound above the initial position \[m\].
    pub peak_rebound_m: f64,
    /// DRI of the pulse.
    pub dri: f64,
}

/// Run the command.
pub fn run(a: &LumpedArgs) -> Result<()> {
    // every output path checked before the run, so a bad one leaves no other output behind
    for (flag, p) in [("--csv", &a.csv), ("--json", &a.json)] {
        if let Some(p) = p {
            check_output_file(flag, p, &[])?;
        }
    }
    if let Some(p) = &a.plot {
        check_plot_path(p)?;
    }
    let model = LumpedModel::load(&a.params)?;
    let (name, t, acc) = a.pulse.load()?;
    let r = simulate(&name, &model, &t, &acc)?;
    let (imin, dmin) =
        r.cg_disp_m.iter().enumerate().fold((0, 0.0), |b, (i, &d)| if d < b.1 { (i, d) } else { b });
    let s = LumpedSummary {
        params: a.params.display().to_string(),
        pulse: name.clone(),
        peak_compression_m: -dmin,
        time_of_peak_s: t[imin],
        peak_rebound_m: r.cg_disp_m.iter().fold(0.0f64, |m, &d| m.max(d)),
        dri: dri(&name, &t, &acc)?.dri,
    };
    println!("lumped model {} on pulse {}", s.params, s.pulse);
    println!(
        "  peak compression  {:>9.3} mm  {:>7.3} in  at {:.4} s",
        s.peak_compression_m * 1e3,
        s.peak_compression_m / INCH,
        s.time_of_peak_s
    );
    println!("  peak rebound      {:>9.3} mm  {:>7.3} in", s.peak_rebound_m * 1e3, s.peak_rebound_m / INCH);
    println!("  DRI of the pulse  {:>9.2}", s.dri);
    if let Some(p) = &a.csv {
        write_atomic(p, cg_csv(&t, &acc, &r.cg_disp_m, &[]).as_bytes())?;
    }
    if let Some(p) = &a.json {
        write_json(p, &s)?;
    }
    if let Some(p) = &a.plot {
        draw(
            p,
            &[
                Chart {
                    title: format!("Seat pulse {name}"),
                    x_label: "time [s]".into(),
                    y_label: "seat acceleration [g]".into(),
                    lines: vec![Line::new("seat", t.clone(), acc.iter().map(|x| x / G).collect(), 0)],
                },
                Chart {
                    title: "Occupant C.G. relative to the seat".into(),
                    x_label: "time [s]".into(),
                    y_label: "C.G. displacement [in]".into(),
                    lines: vec![Line::new(
                        "model",
                        t.clone(),
                        r.cg_disp_m.iter().map(|x| x / INCH).collect(),
                        1,
                    )],
                },
            ],
            900,
            380,
        )?;
    }
    Ok(())
}
