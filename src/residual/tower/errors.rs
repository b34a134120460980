//! The error summary of a tower fit over the Table 1 rows (displacement and time RMS, chi2, the
//! systematic-bias test), shared by the report and the onset reference.

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, StudentsT};

use crate::residual::diagnose::chi2_sf;
use crate::residual::tower::data::TowerRow;
use crate::residual::tower::fit::predictions;
use crate::residual::tower::spec::TowerFit;

/// Error summary of a model over the rows.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TowerErrors {
    /// RMS of the displacement features (first- and second-turn C.G. displacement, model - Table 1)
    /// \[m\]; JSON `rms_error_m` like the curve loop's.
    #[serde(rename = "rms_error_m")]
    pub disp_rms_m: f64,
    /// RMS of the time features \[s\].
    pub time_rms_s: f64,
    /// Weighted chi2.
    pub chi2: f64,
    /// p-value of chi2 against chi2(n - p) (with noise scales estimated from 9 rows, indicative only).
    pub chi2_p: f64,
    /// Systematic-miss check: per feature, Student t (n - 1) of the mean residual against its own
    /// scatter; the smallest two-sided p-value times 4 (Bonferroni), capped at 1. Below 0.01: a
    /// systematic miss remains (the verdict's check; it needs no noise scale).
    pub systematic_p: f64,
}

pub(super) fn errors(rows: &[TowerRow], fit: &TowerFit, sigma: [f64; 4]) -> TowerErrors {
    let pred = predictions(rows, fit);
    let (mut sd, mut st) = (0.0, 0.0);
    for (r, f) in rows.iter().zip(&pred) {
        sd += (f[1] - r.obs[1]).powi(2) + (f[3] - r.obs[3]).powi(2);
        st += (f[0] - r.obs[0]).powi(2) + (f[2] - r.obs[2]).powi(2);
    }
    let n = 4 * rows.len();
    let dof = n.saturating_sub(fit.p.len()).max(1);
    let chi2: f64 = rows
        .iter()
        .zip(&pred)
        .flat_map(|(r, f)| (0..4).map(move |j| (f[j] - r.obs[j]) / sigma[j]))
        .map(|x| x * x)
        .sum();
    let nr = rows.len() as f64;
    let student = StudentsT::new(0.0, 1.0, nr - 1.0).ok();
    let systematic_p = (0..4)
        .map(|j| {
            let r: Vec<f64> = rows.iter().zip(&pred).map(|(row, f)| f[j] - row.obs[j]).collect();
            let mean = r.iter().sum::<f64>() / nr;
            let sd = (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (nr - 1.0)).sqrt();
            let t = mean / (sd / nr.sqrt()).max(1e-300);
            student.as_ref().map_or(f64::NAN, |d| 2.0 * d.sf(t.abs()))
        })
        .fold(1.0f64, f64::min);
    TowerErrors {
        disp_rms_m: (sd / (2 * rows.len()) as f64).sqrt(),
        time_rms_s: (st / (2 * rows.len()) as f64).sqrt(),
        chi2,
        chi2_p: chi2_sf(chi2, dof as f64),
        systematic_p: (4.0 * systematic_p).min(1.0),
    }
}
