//! `egress fit`: fit the linear or bilinear lumped model to one test or a campaign.

use std::path::{Path, PathBuf};

use crate::commands::reduce_cmd::ReduceFlags;
use crate::fit::problem::FitSeries;
use crate::fit::report::FitReport;
use crate::fit::{fit, FitOptions};
use crate::io::input::refuse_same_file_twice;
use crate::io::testdata::{cg_csv, read_csv};
use crate::io::write::{check_output_dir, check_output_file, write_atomic, write_json, RunDir};
use crate::lumped::model::DampingMode;
use crate::lumped::model::ModelKind;
use crate::plot::{check_plot_path, draw, Chart, Line};
use crate::signal::reduce::reduce;
use crate::units::{INCH, LB_MASS};
use crate::{Error, Result};

/// Occupant mass from the command line.
#[derive(clap::Args, Debug, Clone)]
#[group(required = true, multiple = false)]
pub struct MassArgs {
    /// Occupant weight \[lb\].
    #[arg(long)]
    pub weight_lb: Option<f64>,
    /// Occupant mass \[kg\].
    #[arg(long)]
    pub mass_kg: Option<f64>,
}

impl MassArgs {
    /// Mass \[kg\], validated.
    pub fn mass_kg(&self) -> Result<f64> {
        let (m, flag) = match (self.weight_lb, self.mass_kg) {
            (Some(w), _) => (w * LB_MASS, "--weight-lb"),
            (_, Some(m)) => (m, "--mass-kg"),
            _ => return Err(Error::input("--weight-lb", "give --weight-lb or --mass-kg")),
        };
        if !(m.is_finite() && m > 0.0) {
            return Err(Error::input(flag, "must be a finite number > 0"));
        }
        Ok(m)
    }
}

/// Arguments of `egress fit`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress fit test1.csv --model bilinear --weight-lb 145 --plot fit.png\n  egress fit t1.csv t2.csv t3.csv --model linear --mass-kg 80 --json > fit.json\n\nSeveral files are one campaign: one parameter set shared by all tests."
)]
pub struct FitArgs {
    /// Test CSV files (CSV contract: `cg_disp[...]`, or the raw pair `occupant_accel[...]`).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Model to fit.
    #[arg(long, value_enum, default_value_t = ModelKind::Bilinear)]
    pub model: ModelKind,
    #[command(flatten)]
    pub mass: MassArgs,
    /// How the damping ratio applies to the bilinear phases (default ratio-each-phase; bilinear only).
    #[arg(long, value_enum)]
    pub damping: Option<DampingMode>,
    #[command(flatten)]
    pub reduce: ReduceFlags,
    /// Print the report as one JSON object on stdout (no table).
    #[arg(long)]
    pub json: bool,
    /// Write the JSON report to this file.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Write the fitted parameters as a lumped parameter file (RON).
    #[arg(long)]
    pub params_out: Option<PathBuf>,
    /// Write measured and fitted curves (CSV, one file per test) into this folder.
    #[arg(long)]
    pub curves: Option<PathBuf>,
    /// Plot data, fit and residual (PNG or SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// `--curves` writes one `<name>.csv` per test: two inputs of one name (`a/t1.csv`, `b/t1.csv`) would
/// overwrite each other, so they are refused.
fn refuse_duplicate_names(files: &[PathBuf], series: &[FitSeries]) -> Result<()> {
    for (i, s) in series.iter().enumerate() {
        if let Some(j) = series[..i].iter().position(|o| o.name == s.name) {
            return Err(Error::input(
                "--curves",
                format!(
                    "{} and {} both give the curve file name `{}.csv`; rename one of them",
                    files[j].display(),
                    files[i].display(),
                    s.name
                ),
            ));
        }
    }
    Ok(())
}

/// Read one test file into a fit series, reducing a raw pair when needed.
fn load_series(path: &Path, flags: &ReduceFlags) -> Result<FitSeries> {
    let rec = read_csv(path)?;
    let src = path.display().to_string();
    if let (Some(flag), Some(_)) = (flags.given(), &rec.cg_disp_m) {
        return Err(Error::input(
            flag,
            format!("applies to a raw accelerometer pair, and {src} gives a C.G. curve (`cg_disp`), fitted as it is"),
        ));
    }
    if let Some(d) = &rec.cg_disp_m {
        return FitSeries::from_samples(&rec.name, &rec.time_s, &rec.seat_accel_mps2, d)
            .map_err(|e| relabel(e, &src));
    }
    let occ = rec.occupant_accel_mps2.as_ref().expect("reader guarantees a response column");
    let r = reduce(&src, &rec.time_s, &rec.seat_accel_mps2, occ, &flags.options()?)?;
    FitSeries::from_samples(&rec.name, &r.time_s, &r.seat_accel_mps2, &r.cg_disp_m)
        .map_err(|e| relabel(e, &src))
}

fn relabel(e: Error, src: &str) -> Error {
    match e {
        Error::Input { line, column, msg, .. } => Error::Input { file: src.to_string(), line, column, msg },
        other => other,
    }
}

/// Print the human-readable table.
pub fn print_table(r: &FitReport) {
    println!(
        "{} fit, {} test(s), {} samples, occupant {:.1} lb ({:.2} kg), damping {}",
        r.model.name(),
        r.tests.len(),
        r.n_samples,
        r.weight_lb,
        r.mass_kg,
        r.damping
    );
    println!(
        "  {:<14} {:>14} {:>24}   {:<14} {:>10} {:>22}",
        "parameter", "value (SI)", "95 % interval (SI)", "paper unit", "value", "95 % interval"
    );
    for e in &r.estimates {
        println!(
            "  {:<14} {:>14.5e} [{:>10.4e}, {:>10.4e}]   {:<14} {:>10.4} [{:>9.4}, {:>9.4}]{}",
            e.name,
            e.value,
            e.ci95[0],
            e.ci95[1],
            e.paper_name,
            e.paper_value,
            e.paper_ci95[0],
            e.paper_ci95[1],
            if e.at_bound { "  (at bound)" } else { "" }
        );
    }
    println!(
        "  RMS error {:.3} mm ({:.4} in), peak error {:.3} mm, R^2 {:.5}",
        r.rms_error_m * 1e3,
        r.rms_error_m / INCH,
        r.peak_error_m * 1e3,
        r.r_squared
    );
    for t in &r.tests {
        println!(
            "    {:<24} RMS {:>8.3} mm  peak {:>8.3} mm  max compression {:>7.2} mm",
            t.name,
            t.rms_error_m * 1e3,
            t.peak_error_m * 1e3,
            t.max_compression_m * 1e3
        );
    }
    for n in &r.notes {
        println!("  note: {n}");
    }
    if !r.identifiable {
        println!("  NOT IDENTIFIABLE: {}", r.identifiability);
    }
}

/// Run the command.
pub fn run(a: &FitArgs) -> Result<()> {
    let mass = a.mass.mass_kg()?;
    refuse_same_file_twice(&a.files)?;
    for (flag, p) in [("--report", &a.report), ("--params-out", &a.params_out)] {
        if let Some(p) = p {
            check_output_file(flag, p, &[])?;
        }
    }
    if let Some(p) = &a.plot {
        check_plot_path(p)?;
    }
    if let Some(d) = &a.curves {
        check_output_dir(d)?;
    }
    let series = a.files.iter().map(|p| load_series(p, &a.reduce)).collect::<Result<Vec<_>>>()?;
    if a.curves.is_some() {
        refuse_duplicate_names(&a.files, &series)?;
    }
    if let (Some(_), ModelKind::Linear) = (a.damping, a.model) {
        return Err(Error::input(
            "--damping",
            "applies to the bilinear model's two phases, not to --model linear",
        ));
    }
    let (kind, damping) = (a.model, a.damping.unwrap_or(DampingMode::RatioEachPhase));
    let rep = fit(&series, mass, kind, &FitOptions { damping, ..FitOptions::default() })?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rep).map_err(|e| Error::Numerical(e.to_string()))?);
    } else {
        print_table(&rep);
    }
    if let Some(p) = &a.report {
        write_json(p, &rep)?;
    }
    if !rep.identifiable {
        // the report (if asked for) carries the verdict; no parameter file or curves for such a fit
        return Err(Error::Unidentifiable(rep.identifiability.clone()));
    }
    if let Some(p) = &a.params_out {
        let names: Vec<String> = series.iter().map(|s| s.name.clone()).collect();
        let spec = rep.fitted.to_spec(
            &format!("egress {} fit", rep.model.name()),
            &format!("egress fit of {}", names.join(", ")),
        );
        let text = ron::ser::to_string_pretty(
            &spec,
            ron::ser::PrettyConfig::default().extensions(ron::extensions::Extensions::IMPLICIT_SOME),
        )
        .map_err(|e| Error::Numerical(e.to_string()))?;
        write_atomic(p, text.as_bytes())?;
    }
    if let Some(target) = &a.curves {
        let out = RunDir::begin(target)?;
        let dir = out.path();
        for (s, c) in series.iter().zip(&rep.curves) {
            let resid: Vec<f64> = c.iter().zip(&s.cg_disp_m).map(|(m, d)| m - d).collect();
            let text = cg_csv(
                &s.time_s,
                &s.seat_accel_mps2,
                &s.cg_disp_m,
                &[("cg_disp_fit[m]", c), ("residual[m]", &resid)],
            );
            write_atomic(&dir.join(format!("{}.csv", s.name)), text.as_bytes())?;
        }
        out.commit()?;
    }
    if let Some(p) = &a.plot {
        let mut fitl = Vec::new();
        let mut resl = Vec::new();
        for (i, (s, c)) in series.iter().zip(&rep.curves).enumerate() {
            fitl.push(Line::new(
                format!("{} data", s.name),
                s.time_s.clone(),
                s.cg_disp_m.iter().map(|x| x * 1e3).collect(),
                2 * i,
            ));
            fitl.push(Line::new(
                format!("{} fit", s.name),
                s.time_s.clone(),
                c.iter().map(|x| x * 1e3).collect(),
                2 * i + 1,
            ));
            resl.push(Line::new(
                s.name.clone(),
                s.time_s.clone(),
                c.iter().zip(&s.cg_disp_m).map(|(m, d)| (m - d) * 1e3).collect(),
                i,
            ));
        }
        draw(
            p,
            &[
                Chart {
                    title: format!("{} fit: C.G. displacement", rep.model.name()),
                    x_label: "time [s]".into(),
                    y_label: "C.G. displacement [mm]".into(),
                    lines: fitl,
                },
                Chart {
                    title: "Residual (fit - data)".into(),
                    x_label: "time [s]".into(),
                    y_label: "residual [mm]".into(),
                    lines: resl,
                },
            ],
            1000,
            420,
        )?;
    }
    Ok(())
}
