//! `egress simulate`: the multibody occupant in a seat on a pulse (default: GEBOD 50th male in the
//! ACES II seat on its deck pulse).

use std::path::PathBuf;

use crate::commands::fit_cmd::print_table;
use crate::commands::scenario_args::{FitWindowArg, RunArgs};
use crate::fit::problem::FitSeries;
use crate::fit::{fit, FitOptions};
use crate::io::write::{write_json, RunDir};
use crate::lumped::model::ModelKind;
use crate::outputs::simulate::simulate;
use crate::outputs::write::write_outputs;
use crate::studies::compare::FitWindow;
use crate::units::INCH;
use crate::{Error, Result};

/// The help's examples and the `--set` keys (from the key registry).
fn after_help() -> String {
    format!(
        "{}{}",
        "Examples:\n  egress simulate\n  egress simulate --occupant atb-95m --seat tower --tower 15.5,45.5,0.170,0.169 --fit bilinear\n  egress simulate --set belt_slack_in=1.0 --set cushion_scale=0.5 --out out/whatif\n  egress simulate --scenario examples/scenario.ron\n  egress simulate --atb validation/atb/decks/ejection.lin --out out/ejection\n  egress simulate --set posture.head_gap_in=2 --out out/head-forward\n  egress simulate --posture deck --occupant atb-95m\n\n",
        crate::spec::keys::help_text()
    )
}

/// Arguments of `egress simulate`.
#[derive(clap::Args, Debug)]
#[command(after_help = after_help())]
pub struct SimulateArgs {
    /// The scenario, deck or flags to run.
    #[command(flatten)]
    pub run: RunArgs,
    /// Output folder.
    #[arg(long, default_value = "out/simulate")]
    pub out: PathBuf,
    /// Fit the lumped model to the resulting C.G. displacement (over `--fit-window`).
    #[arg(long, value_enum)]
    pub fit: Option<ModelKind>,
    /// The window of `--fit`.
    #[command(flatten)]
    pub window: FitWindowArg,
    /// Print the summary as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Run the command.
pub fn run(a: &SimulateArgs) -> Result<()> {
    if a.window.fit_window.is_some() && a.fit.is_none() {
        return Err(Error::input("--fit-window", "applies to `--fit`, which is not given"));
    }
    let window = a.window.parsed()?;
    let out = RunDir::begin(&a.out)?;
    let (spec, src) = a.run.spec_into(out.path())?;
    let mut s = simulate(&spec, &src)?;
    s.summary.provenance = Some(a.run.provenance(&spec)?);
    write_outputs(out.path(), &s)?;
    let fitted = match a.fit {
        Some(model) => {
            let window = window.unwrap_or_else(|| FitWindow::default_for(&s.scenario));
            let w = window.range(&s.record.time_s);
            let series = FitSeries::from_samples(
                "multibody",
                &s.record.time_s[w.clone()],
                &s.seat_accel_mps2[w.clone()],
                &s.cg_disp_m[w.clone()],
            )?;
            let kind = model;
            let rep = fit(&[series], s.summary.occupant_mass_kg, kind, &FitOptions::default())?;
            write_json(&out.path().join(format!("fit_{}.json", kind.name())), &rep)?;
            let said = format!(
                "  fit window {:.4}-{:.4} s ({} samples)",
                window.start_s,
                s.record.time_s[w.end.max(1) - 1],
                w.len()
            );
            Some((rep, said))
        }
        None => None,
    };
    out.commit()?;
    let m = &s.summary;
    if a.json {
        println!("{}", serde_json::to_string_pretty(m).map_err(|e| Error::Numerical(e.to_string()))?);
    } else {
        println!(
            "{} in {}: {} segments, {} joints, {:.1} kg, dt {:e} s, {}",
            m.occupant, m.seat, m.segments, m.joints, m.occupant_mass_kg, m.dt_s, m.method
        );
        println!("  settle: {}", m.settle.verdict);
        if let Some(st) = &m.settle.stats {
            println!(
                "  support {:.1} N vs weight {:.1} N (error {:.2} %, floor share {:.1} %)",
                st.support_n,
                st.weight_n,
                st.support_error * 100.0,
                st.floor_share * 100.0
            );
        }
        let j = &m.injury;
        println!(
            "  peak C.G. compression {:.1} mm ({:.2} in) at {:.4} s",
            m.peak_cg_compression_m * 1e3,
            m.peak_cg_compression_m / INCH,
            m.time_of_peak_s
        );
        let dr = &j.multi_axis_dri;
        println!(
            "  pulse DRI {:.1}; multi-axis DRI x {:.1}/{:.1}, y {:.1}/{:.1}, z {:.1}/{:.1} (max/min), Brinkley beta (low risk) {:.2} at {:.4} s",
            j.dri.dri, dr.dr_max[0], dr.dr_min[0], dr.dr_max[1], dr.dr_min[1], dr.dr_max[2], dr.dr_min[2], dr.beta_low, dr.time_of_beta_s
        );
        let lc = &j.lumbar_check;
        println!(
            "  lumbar (CFC 600): compression {:.0} N at {:.4} s vs {:.0} N (14 CFR 25.562): {}; tension {:.0} N; flexion {:.0} N m, extension {:.0} N m",
            lc.peak_compression_n.value,
            lc.peak_compression_n.time_s,
            lc.limit_n,
            if lc.pass { "pass" } else { "FAIL" },
            j.lumbar.tension_n.value,
            j.lumbar.flexion_nm.value,
            j.lumbar.extension_nm.value
        );
        println!(
            "  upper neck (CFC 600): tension {:.0} N at {:.4} s, compression {:.0} N, shear {:.0} N; Nij {:.2} ({} at {:.4} s)",
            j.neck.tension_n.value, j.neck.tension_n.time_s, j.neck.compression_n.value, j.neck.shear_n.value, j.nij.nij, j.nij.mode, j.nij.time_s
        );
        println!(
            "  head (CFC 1000, accelerometer a - g): peak {:.1} g at {:.4} s, HIC15 {:.0} ({:.4}-{:.4} s)",
            j.peak_head_accel_g.value, j.peak_head_accel_g.time_s, j.hic15.hic, j.hic15.t1_s, j.hic15.t2_s
        );
        for b in &m.peak_belt_tension {
            println!(
                "  peak belt tension {}: end 1 {:.0} N, end 2 {:.0} N, largest span {:.0} N",
                b.belt, b.end1_n, b.end2_n, b.max_span_n
            );
        }
        println!(
            "  {} steps: settle {:.2} s wall, pulse {:.3} s wall",
            m.steps, m.settle_wall_s, m.pulse_wall_s
        );
        for n in &m.notes {
            println!("  note: {n}");
        }
        println!("  wrote {}", a.out.display());
    }
    if let (Some((rep, said)), false) = (&fitted, a.json) {
        println!("{said}");
        print_table(rep);
    }
    // the run and its files stand; the fit asked for does not (exit 1, as `egress fit`)
    match fitted {
        Some((rep, _)) if !rep.identifiable => Err(Error::Unidentifiable(rep.identifiability)),
        _ => Ok(()),
    }
}
