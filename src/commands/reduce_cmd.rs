//! `egress reduce`: accelerometer pair -> C.G. displacement CSV (paper Figure 1).

use std::path::PathBuf;

use crate::io::testdata::{cg_csv, read_csv};
use crate::io::write::{check_output_file, write_atomic};
use crate::plot::{check_plot_path, draw, Chart, Line};
use crate::signal::cfc::Cfc;
use crate::signal::reduce::{reduce, ReduceOptions};
use crate::units::INCH;
use crate::{Error, Result};

/// Data-reduction options shared by commands that read raw accelerometer pairs.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ReduceFlags {
    /// Subtract each channel's pre-trigger (t < 0) mean before integrating.
    #[arg(long)]
    pub remove_pretrigger_mean: bool,
    /// SAE J211 channel frequency class filter applied to both channels (60, 180, 600 or 1000).
    #[arg(long, value_name = "CLASS")]
    pub cfc: Option<u32>,
}

impl ReduceFlags {
    /// The first of these flags given, if any (for refusing them on input they do not apply to).
    pub fn given(&self) -> Option<&'static str> {
        if self.remove_pretrigger_mean {
            Some("--remove-pretrigger-mean")
        } else if self.cfc.is_some() {
            Some("--cfc")
        } else {
            None
        }
    }

    /// The library options.
    pub fn options(&self) -> Result<ReduceOptions> {
        let cfc = match self.cfc {
            Some(c) => Some(Cfc::from_class(c).map_err(|_| {
                Error::input("--cfc", format!("unknown class {c}: use 60, 180, 600 or 1000"))
            })?),
            None => None,
        };
        Ok(ReduceOptions { remove_pretrigger_mean: self.remove_pretrigger_mean, cfc })
    }
}

/// Arguments of `egress reduce`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example:\n  egress reduce raw.csv --remove-pretrigger-mean --cfc 60 --out cg.csv --plot cg.png"
)]
pub struct ReduceArgs {
    /// Test CSV with `time[s]`, `seat_accel[g]` and `occupant_accel[g]`.
    pub input: PathBuf,
    #[command(flatten)]
    pub flags: ReduceFlags,
    /// Output CSV (CSV contract, `cg_disp[m]`).
    #[arg(long)]
    pub out: PathBuf,
    /// Plot (PNG or SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Run the command.
pub fn run(a: &ReduceArgs) -> Result<()> {
    check_output_file("--out", &a.out, &[])?;
    if let Some(p) = &a.plot {
        check_plot_path(p)?;
    }
    let rec = read_csv(&a.input)?;
    let src = a.input.display().to_string();
    let occ = rec.occupant_accel_mps2.as_ref().ok_or_else(|| {
        Error::input_at(
            &src,
            1,
            "missing column `occupant_accel[...]`: reduce needs the raw accelerometer pair",
        )
    })?;
    let r = reduce(&src, &rec.time_s, &rec.seat_accel_mps2, occ, &a.flags.options()?)?;
    write_atomic(&a.out, cg_csv(&r.time_s, &r.seat_accel_mps2, &r.cg_disp_m, &[]).as_bytes())?;
    let peak = r.cg_disp_m.iter().fold(0.0f64, |m, &d| m.max(-d));
    println!(
        "{src}: {} samples from t = 0, {} pre-trigger; peak compression {:.2} mm ({:.3} in); wrote {}",
        r.time_s.len(),
        r.pretrigger_samples,
        peak * 1e3,
        peak / INCH,
        a.out.display()
    );
    if let (Some(s), Some(o)) = (r.pretrigger_mean_seat_mps2, r.pretrigger_mean_occupant_mps2) {
        println!("  removed pre-trigger means: seat {s:.4} m/s^2, occupant {o:.4} m/s^2");
    }
    if let Some(p) = &a.plot {
        draw(
            p,
            &[Chart {
                title: format!("{}: reduced C.G. displacement", rec.name),
                x_label: "time [s]".into(),
                y_label: "C.G. displacement [in]".into(),
                lines: vec![Line::new(
                    "double integral",
                    r.time_s.clone(),
                    r.cg_disp_m.iter().map(|x| x / INCH).collect(),
                    0,
                )],
            }],
            900,
            450,
        )?;
    }
    Ok(())
}
