//! The lumped-model fit as a least-squares problem (the problem half of the problem/solver split):
//! residual = model C.G. displacement - measured C.G. displacement, stacked over every test of a
//! campaign, all tests sharing one parameter set.

use crate::fit::lm::Problem;
use crate::lumped::model::ModelKind;
use crate::lumped::model::Phases;
use crate::lumped::model::{DampingMode, LumpedModel, Spring};
use crate::lumped::solver::{check_input, check_resolution, simulate_into};
use crate::{Error, Result};

/// One test prepared for fitting: samples from t = 0 on, in SI.
#[derive(Debug, Clone)]
pub struct FitSeries {
    /// Test name (for reports).
    pub name: String,
    /// Sample times \[s\], strictly increasing, starting at the pulse start.
    pub time_s: Vec<f64>,
    /// Seat acceleration [m/s^2], positive along the seat's direction of motion.
    pub seat_accel_mps2: Vec<f64>,
    /// Measured C.G. displacement relative to the seat \[m\], negative toward the pan.
    pub cg_disp_m: Vec<f64>,
}

impl FitSeries {
    /// Build from a time base that may include a pre-trigger window (t < 0): keeps t >= 0 and
    /// re-zeroes the displacement at the first kept sample.
    pub fn from_samples(
        name: &str,
        time_s: &[f64],
        seat_accel_mps2: &[f64],
        cg_disp_m: &[f64],
    ) -> Result<FitSeries> {
        check_input(name, time_s, seat_accel_mps2)?;
        check_input(name, time_s, cg_disp_m)?;
        let i0 = time_s
            .iter()
            .position(|&t| t >= 0.0)
            .ok_or_else(|| Error::input(name, "no samples at t >= 0"))?;
        if time_s.len() - i0 < 3 {
            return Err(Error::input(name, "need at least 3 samples at t >= 0 to fit"));
        }
        let d0 = cg_disp_m[i0];
        Ok(FitSeries {
            name: name.to_string(),
            time_s: time_s[i0..].to_vec(),
            seat_accel_mps2: seat_accel_mps2[i0..].to_vec(),
            cg_disp_m: cg_disp_m[i0..].iter().map(|d| d - d0).collect(),
        })
    }

    /// Every `step`-th sample (always keeping the first), for cheap coarse searches. Both the seat
    /// acceleration and the data are subsampled; the lumped solver's first-order hold then sees a coarser
    /// approximation of the same pulse, good enough to locate the basin of the optimum.
    pub fn decimated(&self, step: usize) -> FitSeries {
        let pick = |v: &[f64]| v.iter().step_by(step.max(1)).copied().collect::<Vec<f64>>();
        FitSeries {
            name: self.name.clone(),
            time_s: pick(&self.time_s),
            seat_accel_mps2: pick(&self.seat_accel_mps2),
            cg_disp_m: pick(&self.cg_disp_m),
        }
    }

    /// Largest compression seen in the data \[m\] (= -min cg_disp).
    pub fn max_compression(&self) -> f64 {
        self.cg_disp_m.iter().fold(0.0f64, |m, &d| m.max(-d))
    }
}

/// The campaign residual problem. Some parameters may be held fixed (`fixed[j] = Some(v)`), which is
/// how the bottoming distance is profiled.
pub struct LumpedProblem<'a> {
    /// The tests (all share the parameters).
    pub tests: &'a [FitSeries],
    /// Occupant mass \[kg\].
    pub mass_kg: f64,
    /// Model kind.
    pub kind: ModelKind,
    /// Damping interpretation for the bilinear phases.
    pub damping: DampingMode,
    /// Fixed values per full parameter index (None = free).
    pub fixed: Vec<Option<f64>>,
    n_res: usize,
}

impl<'a> LumpedProblem<'a> {
    /// Build the problem after checking every test's sampling.
    pub fn new(tests: &'a [FitSeries], mass_kg: f64, kind: ModelKind, damping: DampingMode) -> Result<Self> {
        if tests.is_empty() {
            return Err(Error::input("fit", "no tests given"));
        }
        for t in tests {
            check_input(&t.name, &t.time_s, &t.seat_accel_mps2)?;
            check_input(&t.name, &t.time_s, &t.cg_disp_m)?;
        }
        let n_full = match kind {
            ModelKind::Linear => 2,
            ModelKind::Bilinear => 4,
        };
        let n_res = tests.iter().map(|t| t.time_s.len()).sum();
        Ok(LumpedProblem { tests, mass_kg, kind, damping, fixed: vec![None; n_full], n_res })
    }

    /// Full parameter vector from the free ones.
    pub fn full(&self, free: &[f64]) -> Vec<f64> {
        let mut it = free.iter();
        self.fixed.iter().map(|f| f.unwrap_or_else(|| *it.next().expect("free parameter count"))).collect()
    }

    /// The model for a full parameter vector (unvalidated: the fitter keeps parameters in bounds).
    pub fn model(&self, full: &[f64]) -> LumpedModel {
        let spring = match self.kind {
            ModelKind::Linear => Spring::linear(full[0]),
            ModelKind::Bilinear => Spring::bilinear(full[0], full[1], full[2]),
        };
        let zeta = full[full.len() - 1];
        LumpedModel { mass_kg: self.mass_kg, spring, damping_ratio: zeta, damping: self.damping }
    }

    /// Check the sampling resolves the model at these (largest) stiffnesses.
    pub fn check_resolution(&self, full: &[f64]) -> Result<()> {
        let ph = Phases::of(&self.model(full));
        for t in self.tests {
            check_resolution(&t.name, &ph, &t.time_s)?;
        }
        Ok(())
    }

    /// Model C.G. displacement of every test, stacked \[m\].
    pub fn predict(&self, full: &[f64], out: &mut [f64]) {
        let ph = Phases::of(&self.model(full));
        let mut off = 0;
        for t in self.tests {
            let n = t.time_s.len();
            simulate_into(&ph, &t.time_s, &t.seat_accel_mps2, &mut out[off..off + n], None);
            off += n;
        }
    }

    /// Measured displacement, stacked \[m\].
    pub fn data(&self) -> Vec<f64> {
        self.tests.iter().flat_map(|t| t.cg_disp_m.iter().copied()).collect()
    }
}

impl Problem for LumpedProblem<'_> {
    fn n_params(&self) -> usize {
        self.fixed.iter().filter(|f| f.is_none()).count()
    }
    fn n_residuals(&self) -> usize {
        self.n_res
    }
    fn residuals(&self, p: &[f64], out: &mut [f64]) {
        let full = self.full(p);
        self.predict(&full, out);
        let mut off = 0;
        for t in self.tests {
            for (o, d) in out[off..off + t.cg_disp_m.len()].iter_mut().zip(&t.cg_disp_m) {
                *o -= d;
            }
            off += t.cg_disp_m.len();
        }
    }
}
