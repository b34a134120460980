//! Reference outside the library: the pulse reconstruction's catapult onset rate refit.

use serde::Serialize;

use crate::residual::tower::data::{rows_with_onset, TowerOptions, TowerRow};
use crate::residual::tower::errors::{errors, TowerErrors};
use crate::residual::tower::fit::predictions;
use crate::residual::tower::spec::TowerFit;
use crate::{Error, Result};

/// Reference outside the library: the pulse reconstruction's one free estimate, the catapult onset
/// rate, refit (declared model at Table 2, no effect): a log grid of onset rates, the best by chi2
/// under the loop's noise scales; held-out: each row predicted at the onset rate best for the others.
#[derive(Debug, Clone, Serialize)]
pub struct OnsetReference {
    /// Best onset rate [g/s] over all rows.
    pub onset_g_per_s: f64,
    /// Errors at that onset rate.
    pub errors: TowerErrors,
    /// Held-out displacement RMS \[m\] (all four features scored; leave one row out).
    pub heldout_disp_rms_m: f64,
    /// Per-row chi2 on the grid: `(onset [g/s], chi2 per row)`.
    pub grid: Vec<(f64, Vec<f64>)>,
}

/// Scan the catapult onset rate (100 to 3000 g/s, 30 log steps, those with a shape for every row)
/// with the noise scales `sigma`, against the observed features `obs` (one per Table 1 row, in order).
pub fn onset_reference(o: &TowerOptions, sigma: [f64; 4], obs: &[[f64; 4]]) -> Result<OnsetReference> {
    let with_obs = |mut rs: Vec<TowerRow>| -> Option<Vec<TowerRow>> {
        if rs.len() != obs.len() {
            return None;
        }
        for (r, f) in rs.iter_mut().zip(obs) {
            r.obs = *f;
        }
        Some(rs)
    };
    use rayon::prelude::*;
    let declared = TowerFit::declared();
    let grid: Vec<(f64, Vec<f64>, Vec<[f64; 4]>)> = (0..30)
        .into_par_iter()
        .filter_map(|k| {
            let onset = 100.0 * 30f64.powf(k as f64 / 29.0);
            // onset rates for which some row's shape does not exist are skipped
            let rs = with_obs(rows_with_onset(o, onset).ok()?)?;
            let pred = predictions(&rs, &declared);
            let chi: Vec<f64> = rs
                .iter()
                .zip(&pred)
                .map(|(r, p)| (0..4).map(|j| ((p[j] - r.obs[j]) / sigma[j]).powi(2)).sum())
                .collect();
            Some((onset, chi, pred))
        })
        .collect();
    if grid.is_empty() {
        return Err(Error::invalid(
            "tower-loop",
            "onset_g_per_s",
            "no onset rate in 100..3000 g/s gives a pulse shape for every row",
        ));
    }
    let total = |g: &(f64, Vec<f64>, Vec<[f64; 4]>), skip: Option<usize>| {
        g.1.iter().enumerate().filter(|(i, _)| Some(*i) != skip).map(|(_, c)| c).sum::<f64>()
    };
    let argmin = |skip: Option<usize>| {
        (0..grid.len())
            .min_by(|&a, &b| {
                total(&grid[a], skip).partial_cmp(&total(&grid[b], skip)).unwrap_or(std::cmp::Ordering::Equal)
            })
            .unwrap_or(0)
    };
    let best = argmin(None);
    let rs = with_obs(rows_with_onset(o, grid[best].0)?)
        .ok_or_else(|| Error::invalid("tower-loop", "rows", "row count changed"))?;
    let errors = errors(&rs, &declared, sigma);
    let (mut sd, mut nd) = (0.0, 0usize);
    for (i, f) in obs.iter().enumerate() {
        let g = &grid[argmin(Some(i))];
        for j in [1, 3] {
            sd += (g.2[i][j] - f[j]).powi(2);
            nd += 1;
        }
    }
    Ok(OnsetReference {
        onset_g_per_s: grid[best].0,
        errors,
        heldout_disp_rms_m: (sd / nd as f64).sqrt(),
        grid: grid.into_iter().map(|g| (g.0, g.1)).collect(),
    })
}
