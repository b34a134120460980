//! Convergence and method agreement of the whole-body C.G. (issue 3, item 2): the same settled
//! scenario run at dt and dt/2 with the default (impulse) joints, and against the exact reference
//! (multibody joints at dt/4). Every run starts from the same settled state (see [`mod@crate::scenario::settle`]).
//! Measured on the 3-D C.G. path in the seat frame (displacement from t = 0), as the ATB comparison
//! does (`crate::atb::compare`): on a turning seat in the airstream the C.G. moves more across the
//! seat than along its rail.

use nalgebra::Vector3;
use serde::Serialize;

use crate::engine::run::run;
use crate::scenario::build::build;
use crate::scenario::settle::settle;
use crate::spec::choice::JointMethod;
use crate::spec::scenario::ScenarioSpec;
use crate::Result;

/// One run of the study.
#[derive(Debug, Clone, Serialize)]
pub struct ConvergenceRun {
    /// Label.
    pub label: String,
    /// Joint method.
    pub method: String,
    /// Time step \[s\].
    pub dt_s: f64,
    /// Largest 3-D C.G. excursion from its t = 0 position, seat frame \[m\].
    pub peak_m: f64,
    /// Wall time of the pulse run \[s\].
    pub wall_s: f64,
    /// Wall time per step \[s\].
    pub wall_per_step_s: f64,
}

/// A comparison of two runs.
#[derive(Debug, Clone, Serialize)]
pub struct ConvergencePair {
    /// What is compared.
    pub label: String,
    /// Relative change of the peak 3-D C.G. excursion [-].
    pub peak_change: f64,
    /// RMS of the 3-D difference of the C.G. paths over the run, as a fraction of the peak excursion [-].
    pub rms_of_peak: f64,
}

/// The study.
#[derive(Debug, Clone, Serialize)]
pub struct Convergence {
    /// Occupant and seat.
    pub case: String,
    /// The runs.
    pub runs: Vec<ConvergenceRun>,
    /// dt vs dt/2 (impulse), and impulse at dt vs multibody at dt/4.
    pub comparisons: Vec<ConvergencePair>,
}

/// Times [s], C.G. displacement from t = 0 (seat frame) [m], wall time [s], steps.
type Curve = (Vec<f64>, Vec<Vector3<f64>>, f64, usize);

fn curve(
    spec: &ScenarioSpec,
    settled: &crate::scenario::build::Scenario,
    method: JointMethod,
    dt: f64,
) -> Result<Curve> {
    let mut settings = settled.settings;
    settings.method = method;
    settings.dt = dt;
    settings.duration_s = spec.duration_s;
    settings.record_bodies = false;
    let t0 = std::time::Instant::now();
    let r = run(&settled.assembly, &settings)?;
    let wall = t0.elapsed().as_secs_f64();
    let d = r.cg_m.iter().map(|c| c - r.cg_m[0]).collect();
    Ok((r.time_s.clone(), d, wall, r.len() - 1))
}

/// Linear interpolation of `(t, d)` at `x`, held at the ends.
fn at(t: &[f64], d: &[Vector3<f64>], x: f64) -> Vector3<f64> {
    let (i, w) = crate::numerics::interp::bracket(t, x);
    d[i] + (d[i + 1] - d[i]) * w
}

fn excursion(c: &Curve) -> f64 {
    c.1.iter().fold(0.0f64, |m, x| m.max(x.norm()))
}

fn compare(label: &str, a: &Curve, b: &Curve) -> ConvergencePair {
    let (pa, pb) = (excursion(a), excursion(b));
    let n = a.0.len();
    let ss: f64 = a.0.iter().zip(&a.1).map(|(&t, d)| (d - at(&b.0, &b.1, t)).norm_squared()).sum();
    ConvergencePair {
        label: label.into(),
        peak_change: (pa - pb).abs() / pb,
        rms_of_peak: (ss / n as f64).sqrt() / pb,
    }
}

/// Run the study for `spec` (its `dt_s` is the default step being checked).
pub fn convergence(spec: &ScenarioSpec) -> Result<Convergence> {
    let sc = build(spec, "convergence")?;
    let (settled, st) = settle(&sc, spec.settle_max_s)?;
    st.require_rest(spec.allow_unsettled)?;
    let dt = spec.dt_s;
    let runs_def = [
        ("default", JointMethod::Impulse, dt),
        ("half step", JointMethod::Impulse, dt / 2.0),
        ("exact reference", JointMethod::Multibody, dt / 4.0),
    ];
    let mut curves = Vec::new();
    let mut runs = Vec::new();
    for (label, m, h) in runs_def {
        let c = curve(spec, &settled, m, h)?;
        runs.push(ConvergenceRun {
            label: label.into(),
            method: format!("{m:?}"),
            dt_s: h,
            peak_m: excursion(&c),
            wall_s: c.2,
            wall_per_step_s: c.2 / c.3 as f64,
        });
        curves.push(c);
    }
    let comparisons = vec![
        compare("impulse dt vs dt/2", &curves[0], &curves[1]),
        compare("impulse dt vs multibody dt/4", &curves[0], &curves[2]),
    ];
    Ok(Convergence { case: format!("{} in {}", spec.occupant, spec.seat), runs, comparisons })
}
