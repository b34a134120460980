//! Lumped against multibody in one step (`egress compare`): the multibody occupant's C.G. curve,
//! linear and bilinear lumped models fitted to it over a fit window, the fitted models and the
//! paper's Table 2 human rows simulated on the same pulse, and their errors against the multibody
//! curve inside the window and over the whole run.
//!
//! **The fit window** starts at the pulse start (t = 0: the lumped model starts at rest there) and
//! ends, by default, 20 ms after the thrust end: after burnout the multibody occupant leaves the
//! cushion (separation), which neither lumped model represents, and the paper's human fits cover the
//! thrust. The thrust end is the tower pulse's (Table 1 statistics: the later of thrust end and the
//! time of maximum velocity), the seat file's parametric `thrust_end_s`, and for a tabulated or CSV
//! pulse the last sample whose rail acceleration is at least 10 % of the pulse's peak (the ACES II
//! deck's rocket burns through its whole 0.5 s run, so the window is the whole run). Only samples
//! with `start <= t <= end` enter the fit.

use serde::Serialize;

use crate::fit::problem::FitSeries;
use crate::fit::report::FitReport;
use crate::fit::{fit, FitOptions};
use crate::lumped::model::ModelKind;
use crate::lumped::model::{Bottoming, LumpedModel, Spring};
use crate::lumped::solver::simulate as lumped_simulate;
use crate::outputs::simulation::Simulation;
use crate::paper::data::table2;
use crate::scenario::build::Scenario;
use crate::spec::pulse::Pulse;
use crate::spec::scenario::PulseChoice;
use crate::units::{INCH, LBF_PER_IN};
use crate::{Error, Result};

/// Time after the thrust end that the default fit window still covers \[s\].
const AFTER_THRUST_S: f64 = 0.020;

/// The part of a run a lumped fit sees \[s\] (pulse time: t = 0 at the pulse start).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FitWindow {
    /// Start \[s\] (the pulse start, 0).
    pub start_s: f64,
    /// End \[s\].
    pub end_s: f64,
}

impl FitWindow {
    /// Parse `--fit-window`: `END` or `0,END` \[s\], or `all` (the whole run). A start other than 0 is
    /// refused: the lumped model starts at rest at the pulse start.
    pub fn parse(text: &str) -> Result<FitWindow> {
        let bad = |m: String| Error::input("--fit-window", m);
        let t = text.trim();
        if t == "all" {
            return Ok(FitWindow { start_s: 0.0, end_s: f64::INFINITY });
        }
        let nums: Vec<f64> = t
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .map_err(|_| bad(format!("`{x}` is not a number (use END, 0,END or all)")))
            })
            .collect::<Result<_>>()?;
        let (start, end) = match nums[..] {
            [e] => (0.0, e),
            [s, e] => (s, e),
            _ => return Err(bad(format!("`{t}`: use END, 0,END or all (seconds)"))),
        };
        if start != 0.0 {
            return Err(bad(format!(
                "start {start} s: the window starts at the pulse start, 0 (the lumped model starts at rest there)"
            )));
        }
        if !(end.is_finite() && end > 0.0) {
            return Err(bad(format!("end {end} s must be a finite time > 0")));
        }
        Ok(FitWindow { start_s: start, end_s: end })
    }

    /// The default window of a built scenario: pulse start to thrust end + 20 ms.
    pub fn default_for(sc: &Scenario) -> FitWindow {
        FitWindow { start_s: 0.0, end_s: thrust_end_s(sc) + AFTER_THRUST_S }
    }

    /// Indices of the samples of `time_s` inside the window.
    pub fn range(&self, time_s: &[f64]) -> std::ops::Range<usize> {
        let a = time_s.iter().position(|&t| t >= self.start_s).unwrap_or(time_s.len());
        let b = time_s.iter().rposition(|&t| t <= self.end_s).map_or(a, |i| i + 1);
        a..b.max(a)
    }
}

/// The thrust end of a scenario's pulse \[s\] (see the module doc).
pub fn thrust_end_s(sc: &Scenario) -> f64 {
    match (&sc.spec.pulse, &sc.config.seat.pulse) {
        (PulseChoice::Tower(st), _) => st.t_thrust_end_s.max(st.t_max_vel_s),
        (PulseChoice::Seat, Pulse::Parametric(p)) => p.thrust_end_s,
        _ => {
            let a = &sc.pulse_accel_mps2;
            let peak = a.iter().fold(0.0f64, |m, x| m.max(*x));
            a.iter().rposition(|&x| x >= 0.1 * peak && peak > 0.0).map_or(0.0, |i| sc.pulse_time_s[i])
        }
    }
}

/// One lumped model's error against the multibody curve.
#[derive(Debug, Clone, Serialize)]
pub struct ModelError {
    /// `fitted linear`, `fitted bilinear`, `Table 2 sim-F18ECQK bilinear`, ...
    pub model: String,
    /// Linear k or bilinear k1 [lb/in].
    pub k1_lb_per_in: f64,
    /// Bilinear k2 [lb/in] (None for a linear model).
    pub k2_lb_per_in: Option<f64>,
    /// Bilinear bottoming distance \[in\].
    pub dbot_in: Option<f64>,
    /// Damping ratio [-].
    pub damping_ratio: f64,
    /// The model's weight \[lb\] (Table 2 rows: the subject's; fits: the occupant's).
    pub weight_lb: f64,
    /// RMS of (model - multibody) inside the fit window \[mm\].
    pub rms_window_mm: f64,
    /// Largest |model - multibody| inside the window \[mm\].
    pub peak_error_window_mm: f64,
    /// RMS over the whole run \[mm\].
    pub rms_run_mm: f64,
    /// The model's peak compression over the whole run \[mm\].
    pub peak_compression_mm: f64,
}

/// The comparison (what `compare.json` holds, without the curves).
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// What was run.
    pub label: String,
    /// The fit window.
    pub window: FitWindow,
    /// Samples inside the window (what the fits saw).
    pub window_samples: usize,
    /// The multibody occupant's mass \[kg\].
    pub mass_kg: f64,
    /// The multibody run's peak compression \[mm\] (whole run).
    pub multibody_peak_compression_mm: f64,
    /// The linear fit.
    pub linear: FitReport,
    /// The bilinear fit.
    pub bilinear: FitReport,
    /// Errors of the fitted models and of Table 2's human rows, fitted models first.
    pub errors: Vec<ModelError>,
    /// Time base \[s\] of the curves below.
    #[serde(skip)]
    pub time_s: Vec<f64>,
    /// The multibody `cg_disp` \[m\].
    #[serde(skip)]
    pub multibody_m: Vec<f64>,
    /// Each model's `cg_disp` \[m\] over the whole run, in the order of `errors`.
    #[serde(skip)]
    pub curves_m: Vec<Vec<f64>>,
}

fn error_row(
    model: String,
    m: &LumpedModel,
    curve: &[f64],
    mb: &[f64],
    w: std::ops::Range<usize>,
) -> ModelError {
    let rms = |r: std::ops::Range<usize>| {
        let n = r.len().max(1) as f64;
        (curve[r.clone()].iter().zip(&mb[r]).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / n).sqrt()
    };
    let (k1, k2, dbot) = match m.spring {
        Spring { k1: k, bottoming: None } => (k, None, None),
        Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
            (k1, Some(k2 / LBF_PER_IN), Some(dbot / INCH))
        }
    };
    ModelError {
        model,
        k1_lb_per_in: k1 / LBF_PER_IN,
        k2_lb_per_in: k2,
        dbot_in: dbot,
        damping_ratio: m.damping_ratio,
        weight_lb: m.mass_kg / crate::units::LB_MASS,
        rms_window_mm: rms(w.clone()) * 1e3,
        peak_error_window_mm: curve[w.clone()]
            .iter()
            .zip(&mb[w])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            * 1e3,
        rms_run_mm: rms(0..mb.len()) * 1e3,
        peak_compression_mm: -curve.iter().copied().fold(0.0, f64::min) * 1e3,
    }
}

/// Compare lumped models with a multibody C.G. curve (`time_s` from the pulse start, the seat's
/// rail acceleration [m/s^2], `cg_disp_m` \[m\], negative toward the pan; `mass_kg` the occupant's):
/// fits over `window` only, then every model simulated over the whole run. The sweep calls this
/// with each run's curves.
pub fn compare_curves(
    label: &str,
    time_s: &[f64],
    seat_accel_mps2: &[f64],
    cg_disp_m: &[f64],
    mass_kg: f64,
    window: FitWindow,
) -> Result<Comparison> {
    let w = window.range(time_s);
    if w.len() < 3 {
        return Err(Error::input(
            "--fit-window",
            format!(
                "{:.4}-{:.4} s holds {} samples of the run (need >= 3)",
                window.start_s,
                window.end_s,
                w.len()
            ),
        ));
    }
    let series = [FitSeries::from_samples(
        label,
        &time_s[w.clone()],
        &seat_accel_mps2[w.clone()],
        &cg_disp_m[w.clone()],
    )?];
    let linear = fit(&series, mass_kg, ModelKind::Linear, &FitOptions::default())?;
    let bilinear = fit(&series, mass_kg, ModelKind::Bilinear, &FitOptions::default())?;
    let mut models: Vec<(String, LumpedModel)> =
        vec![("fitted linear".into(), linear.fitted), ("fitted bilinear".into(), bilinear.fitted)];
    for c in table2()?.into_iter().filter(|c| c.human) {
        models.push((format!("Table 2 {} linear", c.id), c.linear));
        models.push((format!("Table 2 {} bilinear", c.id), c.bilinear));
    }
    let mut errors = Vec::new();
    let mut curves = Vec::new();
    for (name, m) in &models {
        let r = lumped_simulate(label, m, time_s, seat_accel_mps2)?;
        errors.push(error_row(name.clone(), m, &r.cg_disp_m, cg_disp_m, w.clone()));
        curves.push(r.cg_disp_m);
    }
    Ok(Comparison {
        label: label.into(),
        window,
        window_samples: w.len(),
        mass_kg,
        multibody_peak_compression_mm: -cg_disp_m.iter().copied().fold(0.0, f64::min) * 1e3,
        linear,
        bilinear,
        errors,
        time_s: time_s.to_vec(),
        multibody_m: cg_disp_m.to_vec(),
        curves_m: curves,
    })
}

/// Compare a multibody run's C.G. curve with the lumped models; `window` `None`: the scenario's
/// default window ([`FitWindow::default_for`]).
pub fn compare(sim: &Simulation, window: Option<FitWindow>) -> Result<Comparison> {
    let w = window.unwrap_or_else(|| FitWindow::default_for(&sim.scenario));
    let label = format!("{} in {}", sim.summary.occupant, sim.summary.seat);
    compare_curves(
        &label,
        &sim.record.time_s,
        &sim.seat_accel_mps2,
        &sim.cg_disp_m,
        sim.summary.occupant_mass_kg,
        w,
    )
}

/// A table row: the model's name, then its numbers in the table's column order, each with
/// `digits[i]` decimals (`-` for none), or in full (empty for none) when `digits` is `None`.
fn cells(e: &ModelError, digits: Option<[usize; 9]>) -> Vec<String> {
    let v = [
        Some(e.k1_lb_per_in),
        e.k2_lb_per_in,
        e.dbot_in,
        Some(e.damping_ratio),
        Some(e.weight_lb),
        Some(e.rms_window_mm),
        Some(e.peak_error_window_mm),
        Some(e.rms_run_mm),
        Some(e.peak_compression_mm),
    ];
    std::iter::once(e.model.clone())
        .chain(v.iter().enumerate().map(|(i, x)| match (x, digits) {
            (Some(x), Some(d)) => format!("{x:.*}", d[i]),
            (Some(x), None) => format!("{x}"),
            (None, Some(_)) => "-".into(),
            (None, None) => String::new(),
        }))
        .collect()
}

impl Comparison {
    /// The error table as markdown.
    pub fn markdown(&self) -> String {
        let mut s = format!(
            "# Lumped vs multibody: {}\n\nFit window {:.3}-{:.3} s ({} samples); multibody peak compression {:.1} mm; occupant {:.1} kg.\n\n| model | k or k1 [lb/in] | k2 [lb/in] | Dbot [in] | damping ratio | weight [lb] | RMS in window [mm] | peak error in window [mm] | RMS whole run [mm] | peak compression [mm] |\n|---|---|---|---|---|---|---|---|---|---|\n",
            self.label,
            self.window.start_s,
            self.window.end_s.min(self.time_s.last().copied().unwrap_or(0.0)),
            self.window_samples,
            self.multibody_peak_compression_mm,
            self.mass_kg
        );
        for e in &self.errors {
            s.push_str(&format!("| {} |\n", cells(e, Some([0, 0, 2, 3, 0, 2, 2, 2, 1])).join(" | ")));
        }
        // a fit the data do not determine says so under the table, with the fitter's reason
        for (name, f) in [("linear", &self.linear), ("bilinear", &self.bilinear)] {
            if !f.identifiable {
                s.push_str(&format!(
                    "\nThe fitted {name} model is not identifiable: {}.\n",
                    f.identifiability
                ));
            }
        }
        s
    }

    /// The error table as CSV (unit-bearing headers).
    pub fn csv(&self) -> String {
        let mut s = String::from("model,k1[lb/in],k2[lb/in],dbot[in],damping_ratio[-],weight[lb],rms_window[mm],peak_error_window[mm],rms_run[mm],peak_compression[mm]\n");
        for e in &self.errors {
            s.push_str(&cells(e, None).join(","));
            s.push('\n');
        }
        s
    }
}
