//! One sweep run reduced to its row of `summary.csv`: the settle verdict, the peaks users compare
//! across a study, and the linear and bilinear lumped models fitted to the run's C.G. curve over the
//! fit window. Numbers are written in Rust's shortest round-trip form, so a row is the same bytes
//! whenever the run is the same bits.

use nalgebra::Vector3;

use crate::fit::problem::FitSeries;
use crate::fit::report::FitReport;
use crate::fit::{fit, FitOptions};
use crate::lumped::model::ModelKind;
use crate::outputs::simulate::peak;
use crate::outputs::simulation::Simulation;
use crate::studies::compare::FitWindow;
use crate::sweep::design::Run;
use crate::{Error, Result};

/// The `settle` column's words: settled to rest, settled without reaching rest (`--allow-unsettled`),
/// no settle (`settle_s = 0`).
pub const SETTLE_VERDICTS: [&str; 3] = ["at_rest", "not_at_rest", "no_settle"];
/// The metrics of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    /// `at_rest`, `not_at_rest` (allowed with `allow_unsettled`) or `no_settle`.
    pub settle: &'static str,
    /// Settle time spent \[s\].
    pub settle_s: f64,
    /// Largest C.G. compression toward the pan along the rail \[m\], and its time \[s\].
    pub peak_cg_compression_m: f64,
    /// See `peak_cg_compression_m`.
    pub time_of_peak_s: f64,
    /// Largest seat-pan normal force (sum over the pan planes) \[N\].
    pub peak_pan_force_n: f64,
    /// Largest belt tension (any belt, any span) \[N\].
    pub peak_belt_tension_n: f64,
    /// Lumbar compression and tension peaks (CFC 600) \[N\].
    pub lumbar_compression_n: f64,
    /// See `lumbar_compression_n`.
    pub lumbar_tension_n: f64,
    /// Upper-neck tension and compression peaks (CFC 600) \[N\].
    pub neck_tension_n: f64,
    /// See `neck_tension_n`.
    pub neck_compression_n: f64,
    /// Upper-neck Nij [-].
    pub nij: f64,
    /// Peak head acceleration (CFC 1000, a - g) \[g\].
    pub head_accel_g: f64,
    /// HIC15 [-].
    pub hic15: f64,
    /// DRI of the pulse [-].
    pub dri: f64,
    /// End of the fit window \[s\] (it starts at the pulse start).
    pub fit_end_s: f64,
    /// Linear fit: stiffness \[N/m\], damping ratio [-], RMS error \[m\].
    pub linear: [f64; 3],
    /// Bilinear fit: k1, k2 \[N/m\], bottoming distance \[m\], damping ratio [-], RMS error \[m\].
    pub bilinear: [f64; 5],
    /// Whether the linear and the bilinear fit are identifiable (`fit::FitReport::identifiable`): a
    /// fit whose parameters the window's curve cannot determine (a parameter at its bound with no
    /// information, the bottoming distance at the largest compression) is `false`, its numbers only
    /// where the search stopped.
    pub identifiable: [bool; 2],
}

/// The columns after the run's inputs, units in brackets.
pub const METRIC_COLUMNS: &[&str] = &[
    "status",
    "settle",
    "settle_s[s]",
    "peak_cg_compression[mm]",
    "time_of_peak[s]",
    "peak_pan_force[N]",
    "peak_belt_tension[N]",
    "lumbar_compression[N]",
    "lumbar_tension[N]",
    "neck_tension[N]",
    "neck_compression[N]",
    "nij[-]",
    "head_accel[g]",
    "hic15[-]",
    "dri[-]",
    "fit_end[s]",
    "linear_k[N/m]",
    "linear_zeta[-]",
    "linear_rms[mm]",
    "linear_identifiable",
    "bilinear_k1[N/m]",
    "bilinear_k2[N/m]",
    "bilinear_dbot[mm]",
    "bilinear_zeta[-]",
    "bilinear_rms[mm]",
    "bilinear_identifiable",
];

/// The header row of `summary.csv` for input `keys`.
pub fn header(keys: &[String]) -> String {
    let mut cols: Vec<String> = vec!["id".into()];
    cols.extend(keys.iter().cloned());
    cols.extend(METRIC_COLUMNS.iter().map(|c| c.to_string()));
    csv_line(&cols)
}

/// One CSV line (quoted where needed), with its newline.
fn csv_line(cells: &[String]) -> String {
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    // writing to memory cannot fail
    let _ = w.write_record(cells);
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// The row of `run`: its metrics, or the error that stopped it (status `error: ...`, metrics empty).
pub fn row(run: &Run, outcome: &std::result::Result<Metrics, String>) -> String {
    let mut cells: Vec<String> = vec![run.name()];
    cells.extend(run.values.iter().map(|(_, v)| v.clone()));
    match outcome {
        Ok(m) => {
            cells.push("ok".into());
            cells.push(m.settle.into());
            let nums = [
                m.settle_s,
                m.peak_cg_compression_m * 1e3,
                m.time_of_peak_s,
                m.peak_pan_force_n,
                m.peak_belt_tension_n,
                m.lumbar_compression_n,
                m.lumbar_tension_n,
                m.neck_tension_n,
                m.neck_compression_n,
                m.nij,
                m.head_accel_g,
                m.hic15,
                m.dri,
                m.fit_end_s,
                m.linear[0],
                m.linear[1],
                m.linear[2] * 1e3,
            ];
            cells.extend(nums.iter().map(|x| format!("{x}")));
            cells.push(m.identifiable[0].to_string());
            let nums =
                [m.bilinear[0], m.bilinear[1], m.bilinear[2] * 1e3, m.bilinear[3], m.bilinear[4] * 1e3];
            cells.extend(nums.iter().map(|x| format!("{x}")));
            cells.push(m.identifiable[1].to_string());
        }
        Err(e) => {
            cells.push(format!("error: {}", e.replace('\n', " ")));
            cells.extend(std::iter::repeat_n(String::new(), METRIC_COLUMNS.len() - 1));
        }
    }
    csv_line(&cells)
}

fn param(rep: &FitReport, name: &str) -> Result<f64> {
    rep.params.get(name).copied().ok_or_else(|| Error::Numerical(format!("fit report has no `{name}`")))
}

/// The metrics of simulation `s`.
pub fn metrics(s: &Simulation) -> Result<Metrics> {
    let m = &s.summary;
    let r = &s.record;
    let j = &m.injury;
    let planes = &s.scenario.assembly.desc().seat.planes;
    let pan = &s.scenario.cushion_planes;
    let pan_force: Vec<f64> = (0..r.len())
        .map(|i| {
            pan.iter()
                .map(|&k| {
                    let n: Vector3<f64> = planes[k].plane.normal.into_inner();
                    r.plane_force_n[k][i].dot(&n)
                })
                .sum()
        })
        .collect();
    // the fit window of `compare` and `simulate --fit`: pulse start to thrust end + 20 ms
    let w = FitWindow::default_for(&s.scenario).range(&r.time_s);
    let end = r.time_s[w.end.max(1) - 1];
    let series = FitSeries::from_samples(
        "multibody",
        &r.time_s[w.clone()],
        &s.seat_accel_mps2[w.clone()],
        &s.cg_disp_m[w],
    )?;
    let o = FitOptions::default();
    let lin = fit(std::slice::from_ref(&series), m.occupant_mass_kg, ModelKind::Linear, &o)?;
    let bil = fit(&[series], m.occupant_mass_kg, ModelKind::Bilinear, &o)?;
    Ok(Metrics {
        settle: SETTLE_VERDICTS[match (m.settle.ran, m.settle.reached_rest) {
            (true, true) => 0,
            (true, false) => 1,
            (false, _) => 2,
        }],
        settle_s: m.settle.settle_s,
        peak_cg_compression_m: m.peak_cg_compression_m,
        time_of_peak_s: m.time_of_peak_s,
        peak_pan_force_n: peak(&pan_force),
        peak_belt_tension_n: m.peak_belt_tension.iter().map(|b| b.max_span_n).fold(0.0, f64::max),
        lumbar_compression_n: j.lumbar_check.peak_compression_n.value,
        lumbar_tension_n: j.lumbar.tension_n.value,
        neck_tension_n: j.neck.tension_n.value,
        neck_compression_n: j.neck.compression_n.value,
        nij: j.nij.nij,
        head_accel_g: j.peak_head_accel_g.value,
        hic15: j.hic15.hic,
        dri: j.dri.dri,
        fit_end_s: end,
        linear: [param(&lin, "k_N_per_m")?, param(&lin, "damping_ratio")?, lin.rms_error_m],
        bilinear: [
            param(&bil, "k1_N_per_m")?,
            param(&bil, "k2_N_per_m")?,
            param(&bil, "dbot_m")?,
            param(&bil, "damping_ratio")?,
            bil.rms_error_m,
        ],
        identifiable: [lin.identifiable, bil.identifiable],
    })
}
