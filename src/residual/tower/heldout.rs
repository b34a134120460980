//! Held-out errors of a tower fit (leave one row out).

use serde::Serialize;

use crate::residual::tower::data::TowerRow;
use crate::residual::tower::features::{curve, features};
use crate::residual::tower::fit::fit_free;
use crate::residual::tower::spec::TowerFit;

/// Held-out errors of a fit: RMS of the held-out displacement features \[m\] and times \[s\].
#[derive(Debug, Clone, Copy, Serialize)]
pub struct HeldOutFeatures {
    /// RMS of the held-out displacement features \[m\].
    pub disp_rms_m: f64,
    /// RMS of the held-out time features \[s\].
    pub time_rms_s: f64,
}

/// Held-out errors: leave one row out (shared parameters refit on the others, 20 LM iterations from
/// the full fit); with per-row coefficients in `fit` or `second_only`, the held-out row's coefficients
/// are fitted on its first turn and only its second turn is scored.
pub(super) fn heldout(
    rows: &[TowerRow],
    fit: &TowerFit,
    sigma: [f64; 4],
    second_only: bool,
    w1: f64,
) -> HeldOutFeatures {
    let n = rows.len();
    let layout = fit.spec.layout(n);
    let ns = layout.n_shared();
    let nm = fit.spec.measurement().len();
    let (mut sd, mut nd, mut st, mut nt) = (0.0, 0usize, 0.0, 0usize);
    for i in 0..n {
        let others: Vec<(usize, [bool; 4])> = (0..n).filter(|&j| j != i).map(|j| (j, [true; 4])).collect();
        // shared parameters and the other rows' coefficients, without row i
        let free: Vec<usize> = (0..fit.p.len()).filter(|&j| layout.row_of(j) != Some(i)).collect();
        // (with no shared parameter the other rows' coefficients cannot affect row i)
        let (mut p, _) = if free.is_empty() || ns == 0 {
            (fit.p.clone(), 0.0)
        } else {
            fit_free(rows, &fit.spec, sigma, others, std::slice::from_ref(&fit.p), free, w1)
        };
        if nm > 0 {
            let own = layout.row_slots(i);
            for &j in &own {
                p[j] = 0.0;
            }
            p = fit_free(rows, &fit.spec, sigma, vec![(i, [true, true, false, false])], &[p], own, w1).0;
        }
        let (m, c) = fit.spec.model_of(&rows[i], i, n, &p);
        let f = features(&rows[i].t, &curve(&rows[i], &m, &c));
        for j in 0..4 {
            if (second_only || nm > 0) && j < 2 {
                continue;
            }
            let e = f[j] - rows[i].obs[j];
            if j % 2 == 1 {
                sd += e * e;
                nd += 1;
            } else {
                st += e * e;
                nt += 1;
            }
        }
    }
    HeldOutFeatures { disp_rms_m: (sd / nd.max(1) as f64).sqrt(), time_rms_s: (st / nt.max(1) as f64).sqrt() }
}
