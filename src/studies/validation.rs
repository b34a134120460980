//! The multibody validation report (issue 3, items 2, 6, 7): convergence table; the 50th and 95th
//! male in the ACES II seat and on tower pulses, their C.G. displacement fitted with the lumped models
//! and set beside the paper's Table 2 human rows; the Hybrid III on Table 1's tower pulses beside
//! Table 1's turns. No physical parameter is tuned to match the paper.

use std::path::Path;

use rayon::prelude::*;
use serde::Serialize;

use crate::fit::problem::FitSeries;
use crate::fit::{fit, FitOptions};
use crate::io::write::{write_atomic, write_json};
use crate::lumped::model::ModelKind;
use crate::outputs::simulate::simulate;
use crate::paper::data::table1;
use crate::plot::{draw, Chart, Line};
use crate::progress::Progress;
use crate::signal::turns::{turns, Turn};
use crate::spec::scenario::{PulseChoice, ScenarioSpec};
use crate::studies::compare::FitWindow;
use crate::studies::convergence::{convergence, Convergence};
use crate::units::{INCH, LBF_PER_IN, LB_MASS};
use crate::Result;

/// One fitted multibody run.
#[derive(Debug, Clone, Serialize)]
pub struct FittedRun {
    /// Occupant.
    pub occupant: String,
    /// Seat and pulse.
    pub pulse: String,
    /// Occupant weight \[lb\].
    pub weight_lb: f64,
    /// Peak C.G. compression \[in\].
    pub peak_in: f64,
    /// End of the fitted window \[s\] (tower pulses: thrust end + 20 ms; deck pulse: the whole run).
    pub fit_end_s: f64,
    /// Linear fit: k [lb/in], c [-], RMS error \[in\].
    pub linear: (f64, f64, f64),
    /// Bilinear fit: k1, k2 [lb/in], Dbot \[in\], c [-], RMS error \[in\].
    pub bilinear: (f64, f64, f64, f64, f64),
    /// Whether the linear and the bilinear fit are identifiable (`fit::FitReport::identifiable`).
    pub identifiable: [bool; 2],
    /// The settle's verdict (the validation runs go on when it did not reach rest).
    pub settle: String,
}

impl FittedRun {
    /// The tables' mark after the stiffness of fit `model` (0 linear, 1 bilinear) that the data do
    /// not determine.
    pub fn mark(&self, model: usize) -> &'static str {
        if self.identifiable[model] {
            ""
        } else {
            " (not identifiable)"
        }
    }
}

/// Hybrid III on one Table 1 pulse.
#[derive(Debug, Clone, Serialize)]
pub struct TurnRow {
    /// Table 1 test.
    pub test: String,
    /// Table 1 first turn (t \[s\], d \[in\]).
    pub table_first: (f64, f64),
    /// Table 1 second turn.
    pub table_second: (f64, f64),
    /// Model first turn.
    pub model_first: Option<(f64, f64)>,
    /// Model second turn.
    pub model_second: Option<(f64, f64)>,
    /// The settle's verdict.
    pub settle: String,
}

/// The report.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Item 2.
    pub convergence: Convergence,
    /// Item 6, fits.
    pub fits: Vec<FittedRun>,
    /// Item 6, Hybrid III turns.
    pub hybrid3_turns: Vec<TurnRow>,
}

/// `spec` run even if its settle does not reach rest: in the tower seat no occupant does within the
/// default 6 s (C.G. still creeping at 0.8-1.5 mm/s), nor the Hybrid III in the ACES II seat; the rows
/// carry the settle's verdict instead.
fn simulate_allowing_unsettled(
    spec: &ScenarioSpec,
    label: &str,
) -> Result<crate::outputs::simulation::Simulation> {
    let mut s = spec.clone();
    s.allow_unsettled = true;
    simulate(&s, label)
}

/// `spec` simulated (settle verdict kept, see `simulate_allowing_unsettled`) and its C.G. displacement
/// fitted with the linear and bilinear lumped models over the tower fit window; also the record's
/// time \[s\] and C.G. displacement \[m\].
pub fn fitted(spec: &ScenarioSpec, label: &str) -> Result<(FittedRun, Vec<f64>, Vec<f64>)> {
    let s = simulate_allowing_unsettled(spec, label)?;
    let m = s.summary.occupant_mass_kg;
    // the default fit window of `egress compare` (tower pulses: thrust end + 20 ms; the deck pulse:
    // the whole run): after burnout the occupant leaves the cushion, which neither lumped model has
    let n = FitWindow::default_for(&s.scenario).range(&s.record.time_s).end;
    let series =
        [FitSeries::from_samples(label, &s.record.time_s[..n], &s.seat_accel_mps2[..n], &s.cg_disp_m[..n])?];
    let l = fit(&series, m, ModelKind::Linear, &FitOptions::default())?;
    let b = fit(&series, m, ModelKind::Bilinear, &FitOptions::default())?;
    let p = |r: &crate::fit::report::FitReport, k: &str| r.params[k];
    Ok((
        FittedRun {
            occupant: spec.occupant.clone(),
            pulse: label.into(),
            weight_lb: m / LB_MASS,
            peak_in: s.summary.peak_cg_compression_m / INCH,
            fit_end_s: s.record.time_s[n - 1],
            linear: (p(&l, "k_N_per_m") / LBF_PER_IN, p(&l, "damping_ratio"), l.rms_error_m / INCH),
            bilinear: (
                p(&b, "k1_N_per_m") / LBF_PER_IN,
                p(&b, "k2_N_per_m") / LBF_PER_IN,
                p(&b, "dbot_m") / INCH,
                p(&b, "damping_ratio"),
                b.rms_error_m / INCH,
            ),
            identifiable: [l.identifiable, b.identifiable],
            settle: s.settle.verdict.clone(),
        },
        s.record.time_s.clone(),
        s.cg_disp_m.clone(),
    ))
}

/// Run everything; write into `out` when given.
pub fn run(out: Option<&Path>) -> Result<Report> {
    run_with_progress(out, &Progress::none())
}

/// [`run`], reporting each finished case to `progress` (whose total it sets: the convergence study,
/// the fitted cases, the Hybrid III tower runs).
pub fn run_with_progress(out: Option<&Path>, progress: &Progress) -> Result<Report> {
    let rows = table1()?;
    progress.add_total(1);
    progress.set_message("convergence (dt, dt/2, multibody dt/4)");
    let conv = convergence(&ScenarioSpec::default_for("gebod-50m", "aces2"))?;
    progress.inc(1);
    progress.set_message("lumped fits of the multibody C.G., Hybrid III on Table 1 pulses");
    let towers: Vec<_> =
        rows.iter().filter(|r| ["5842", "5843", "5850"].contains(&r.test.as_str())).cloned().collect();
    let mut cases: Vec<(ScenarioSpec, String)> = Vec::new();
    for occ in ["gebod-50m", "atb-95m"] {
        cases.push((ScenarioSpec::default_for(occ, "aces2"), "ACES II deck pulse".into()));
        for r in &towers {
            let mut s = ScenarioSpec::default_for(occ, "tower");
            s.pulse = PulseChoice::Tower(r.stats);
            s.duration_s = 0.4;
            cases.push((s, format!("tower, Table 1 test {} pulse", r.test)));
        }
    }
    progress.add_total((cases.len() + rows.len()) as u64);
    let fits: Vec<(FittedRun, Vec<f64>, Vec<f64>)> = cases
        .par_iter()
        .map(|(s, l)| {
            let f = fitted(s, l);
            progress.inc(1);
            f
        })
        .collect::<Result<_>>()?;
    let h3: Vec<(TurnRow, Vec<f64>, Vec<f64>)> = rows
        .par_iter()
        .map(|r| {
            let mut s = ScenarioSpec::default_for("hybrid3-50m", "tower");
            s.pulse = PulseChoice::Tower(r.stats);
            s.duration_s = 0.4;
            let sim = simulate_allowing_unsettled(&s, &r.test);
            progress.inc(1);
            let sim = sim?;
            let (f, sec) = turns(&sim.record.time_s, &sim.cg_disp_m);
            let tr = |t: Option<Turn>| t.map(|t| (t.t_s, t.d_m / INCH));
            Ok((
                TurnRow {
                    test: r.test.clone(),
                    table_first: (r.t_first_s, r.d_first_m / INCH),
                    table_second: (r.t_second_s, r.d_second_m / INCH),
                    model_first: tr(f),
                    model_second: tr(sec),
                    settle: sim.settle.verdict.clone(),
                },
                sim.record.time_s.clone(),
                sim.cg_disp_m.clone(),
            ))
        })
        .collect::<Result<_>>()?;
    let rep = Report {
        convergence: conv,
        fits: fits.iter().map(|f| f.0.clone()).collect(),
        hybrid3_turns: h3.iter().map(|h| h.0.clone()).collect(),
    };
    if let Some(dir) = out {
        write_json(&dir.join("validation.json"), &rep)?;
        write_atomic(&dir.join("validation.md"), markdown(&rep).as_bytes())?;
        let mut l1 = Vec::new();
        for (i, (f, t, d)) in fits.iter().enumerate() {
            l1.push(Line::new(
                format!("{} {}", f.occupant, f.pulse),
                t.clone(),
                d.iter().map(|x| x / INCH).collect(),
                i,
            ));
        }
        let mut l2 = Vec::new();
        for (i, (h, t, d)) in h3.iter().enumerate() {
            l2.push(Line::new(h.test.clone(), t.clone(), d.iter().map(|x| x / INCH).collect(), i));
        }
        l2.push(Line::points(
            "Table 1 turns",
            h3.iter().flat_map(|h| [h.0.table_first.0, h.0.table_second.0]).collect(),
            h3.iter().flat_map(|h| [h.0.table_first.1, h.0.table_second.1]).collect(),
            7,
        ));
        draw(
            &dir.join("multibody_cg.png"),
            &[
                Chart {
                    title: "Multibody whole-body C.G. displacement along the rail".into(),
                    x_label: "time [s]".into(),
                    y_label: "cg_disp [in]".into(),
                    lines: l1,
                },
                Chart {
                    title: "Hybrid III 50th in the tower seat on Table 1 pulses".into(),
                    x_label: "time [s]".into(),
                    y_label: "cg_disp [in]".into(),
                    lines: l2,
                },
            ],
            1000,
            460,
        )?;
    }
    Ok(rep)
}

fn opt(v: Option<(f64, f64)>) -> (String, String) {
    v.map_or(("-".into(), "-".into()), |(t, d)| (format!("{t:.3}"), format!("{d:.2}")))
}

/// The report as Markdown tables (`validation.md`).
pub fn markdown(r: &Report) -> String {
    let mut s = String::from("## Convergence (GEBOD 50th, ACES II, 0.5 s)\n\n| run | method | dt [s] | peak [mm] | wall per step [us] |\n|---|---|---|---|---|\n");
    for x in &r.convergence.runs {
        s.push_str(&format!(
            "| {} | {} | {:e} | {:.2} | {:.1} |\n",
            x.label,
            x.method,
            x.dt_s,
            x.peak_m * 1e3,
            x.wall_per_step_s * 1e6
        ));
    }
    s.push_str("\n| comparison | peak change | RMS difference / peak |\n|---|---|---|\n");
    for c in &r.convergence.comparisons {
        s.push_str(&format!(
            "| {} | {:.3} % | {:.3} % |\n",
            c.label,
            c.peak_change * 100.0,
            c.rms_of_peak * 100.0
        ));
    }
    s.push_str("\n## Lumped fits of the multibody C.G. (egress fit), beside the paper's Table 2 human rows\n\n| occupant | pulse | weight [lb] | peak [in] | fit to [s] | linear k [lb/in] | linear c | RMS [in] | k1 [lb/in] | k2 [lb/in] | Dbot [in] | c | RMS [in] | settle |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for f in &r.fits {
        s.push_str(&format!(
            "| {} | {} | {:.1} | {:.2} | {:.3} | {:.0}{} | {:.2} | {:.3} | {:.0}{} | {:.0} | {:.2} | {:.2} | {:.3} | {} |\n",
            f.occupant, f.pulse, f.weight_lb, f.peak_in, f.fit_end_s, f.linear.0, f.mark(0), f.linear.1, f.linear.2, f.bilinear.0, f.mark(1), f.bilinear.1, f.bilinear.2, f.bilinear.3, f.bilinear.4, f.settle
        ));
    }
    s.push_str("| paper: sim F18ECQK | Calspan Simulator | 175 | - | - | 1000 | 0.95 | - | 1000 | 1150 | 1.25 | 0.95 | - | - |\n| paper: sim AV8BEWL | Calspan Simulator | 225 | - | - | 1150 | 0.75 | - | 1000 | 1250 | 1.00 | 0.95 | - | - |\n| paper: sim F14KDJF | Calspan Simulator | 225 | - | - | 1000 | 0.95 | - | 750 | 1000 | 1.00 | 0.95 | - | - |\n| paper: sim A4KPAQD | Calspan Simulator | 225 | - | - | 1000 | 0.95 | - | 750 | 1000 | 0.75 | 0.95 | - | - |\n");
    s.push_str("\n## Hybrid III 50th on Table 1 tower pulses vs Table 1 (dummies)\n\n| test | t1 table [s] | t1 model [s] | d1 table [in] | d1 model [in] | t2 table [s] | t2 model [s] | d2 table [in] | d2 model [in] | settle |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for h in &r.hybrid3_turns {
        let (t1, d1) = opt(h.model_first);
        let (t2, d2) = opt(h.model_second);
        s.push_str(&format!(
            "| {} | {:.3} | {} | {:.2} | {} | {:.3} | {} | {:.2} | {} | {} |\n",
            h.test,
            h.table_first.0,
            t1,
            h.table_first.1,
            d1,
            h.table_second.0,
            t2,
            h.table_second.1,
            d2,
            h.settle
        ));
    }
    s
}
