//! `egress compare`: the multibody occupant against lumped models on the same pulse. Runs the
//! multibody scenario, fits linear and bilinear lumped models over the fit window, simulates them and
//! the paper's Table 2 human rows, and writes the overlay, the residuals and the error table.

use crate::commands::scenario_args::{FitWindowArg, RunArgs};
use crate::io::write::{write_atomic, write_json, RunDir};
use crate::outputs::simulate::simulate;
use crate::plot::{draw, Chart, Line};
use crate::studies::compare::{compare, Comparison};
use crate::units::INCH;
use crate::Result;

/// Arguments of `egress compare`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress compare --seat tower --allow-unsettled --out out/compare-tower\n  egress compare --out out/compare-aces2\n  egress compare --atb validation/atb/decks/ejection.lin --out out/compare-deck\n  egress compare --seat tower --tower 15.5,45.5,0.170,0.169 --fit-window 0.25 --allow-unsettled\n\nWrites overlay.png (multibody, fitted and Table 2 curves, the window's end marked), residuals.png\n(model - multibody), errors.csv, errors.md, compare.json (fits with uncertainties, errors), and the\nrun's own outputs in run/. Every `egress simulate` option applies (--set keys: `egress simulate --help`)."
)]
pub struct CompareArgs {
    /// The run: the scenario, deck and flags of `egress simulate` (its own files go to `--out`/run).
    #[command(flatten)]
    pub run: RunArgs,
    /// The window both lumped models are fitted over.
    #[command(flatten)]
    pub window: FitWindowArg,
    /// Output folder.
    #[arg(long, default_value = "out/compare")]
    pub out: std::path::PathBuf,
}

/// The overlay and residual plots of a comparison.
pub fn plots(dir: &std::path::Path, c: &Comparison) -> Result<()> {
    let t = &c.time_s;
    let inch = |v: &[f64]| v.iter().map(|x| x / INCH).collect::<Vec<f64>>();
    let (lo, hi) = c.multibody_m.iter().fold((0.0f64, 0.0f64), |(a, b), x| (a.min(*x), b.max(*x)));
    let end = c.window.end_s.min(t.last().copied().unwrap_or(0.0));
    let marker =
        Line::new(format!("fit window end {end:.3} s"), vec![end, end], vec![lo / INCH, hi / INCH], 7);
    let mut overlay = vec![Line::new("multibody", t.clone(), inch(&c.multibody_m), 0)];
    let mut resid = Vec::new();
    for (i, (e, curve)) in c.errors.iter().zip(&c.curves_m).enumerate() {
        // the fitted models and the Table 2 bilinear rows (the paper's preferred model)
        if i < 2 || e.model.ends_with("bilinear") {
            let color = overlay.len();
            overlay.push(Line::new(e.model.clone(), t.clone(), inch(curve), color));
        }
        if i < 2 {
            let r: Vec<f64> = curve.iter().zip(&c.multibody_m).map(|(a, b)| (a - b) * 1e3).collect();
            resid.push(Line::new(format!("{} - multibody", e.model), t.clone(), r, i + 1));
        }
    }
    overlay.push(marker);
    draw(
        &dir.join("overlay.png"),
        &[Chart {
            title: format!("{}: C.G. displacement, multibody vs lumped", c.label),
            x_label: "time [s]".into(),
            y_label: "cg_disp [in]".into(),
            lines: overlay,
        }],
        1100,
        560,
    )?;
    let (rlo, rhi) =
        resid.iter().flat_map(|l| l.y.iter()).fold((0.0f64, 0.0f64), |(a, b), x| (a.min(*x), b.max(*x)));
    resid.push(Line::new(format!("fit window end {end:.3} s"), vec![end, end], vec![rlo, rhi], 7));
    draw(
        &dir.join("residuals.png"),
        &[Chart {
            title: "Residuals of the fitted lumped models (model - multibody)".into(),
            x_label: "time [s]".into(),
            y_label: "residual [mm]".into(),
            lines: resid,
        }],
        1100,
        420,
    )
}

/// Run the command.
pub fn run(a: &CompareArgs) -> Result<()> {
    let window = a.window.parsed()?;
    let out = RunDir::begin(&a.out)?;
    let (spec, src) = a.run.spec_into(out.path())?;
    let mut s = simulate(&spec, &src)?;
    s.summary.provenance = Some(a.run.provenance(&spec)?);
    let c = compare(&s, window)?;
    let dir = out.path();
    crate::outputs::write::write_outputs(&dir.join("run"), &s)?;
    write_json(&dir.join("compare.json"), &c)?;
    write_atomic(&dir.join("errors.csv"), c.csv().as_bytes())?;
    let md = c.markdown();
    write_atomic(&dir.join("errors.md"), md.as_bytes())?;
    plots(dir, &c)?;
    out.commit()?;
    print!("{md}");
    println!("\nwrote {}", a.out.display());
    Ok(())
}
