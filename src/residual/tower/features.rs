//! A row's predicted curve and its turn features.

use crate::residual::augmented::AugmentedModel;
use crate::residual::curve::campaign::{measurement_regressors, phi_index};
use crate::residual::effects::Effect;
use crate::residual::tower::data::TowerRow;
use crate::signal::turns::turns;

/// The predicted curve `cg_disp` \[m\] of a row: the model's response plus its measurement terms (the
/// curve loop's regressors, `measurement_regressors`, of the model's own response).
pub fn curve(row: &TowerRow, model: &AugmentedModel, coefs: &[(Effect, f64)]) -> Vec<f64> {
    let mut d = vec![0.0; row.t.len()];
    model.simulate_into(&row.t, &row.a, &mut d, None);
    if coefs.is_empty() {
        return d;
    }
    let phi = measurement_regressors(&row.t, &row.a, &d);
    for &(e, c) in coefs {
        for (x, ph) in d.iter_mut().zip(&phi[phi_index(e)]) {
            *x += c * ph;
        }
    }
    d
}

/// Turn features of a curve (order of [`FEATURES`](crate::residual::tower::data::FEATURES)), refined by a parabola through the three samples
/// at each minimum. No first turn: the deepest point; no second turn: the first turn.
pub fn features(t: &[f64], d: &[f64]) -> [f64; 4] {
    let (first, second) = turns(t, d);
    let index = |ts: f64| t.partition_point(|&x| x < ts).min(t.len() - 1);
    let deepest = (0..d.len())
        .min_by(|&a, &b| d[a].partial_cmp(&d[b]).unwrap_or(std::cmp::Ordering::Equal))
        .unwrap_or(0);
    let i1 = first.map_or(deepest, |x| index(x.t_s));
    let i2 = second.map_or(i1, |x| index(x.t_s));
    let refine = |i: usize| -> (f64, f64) {
        if i == 0 || i + 1 >= d.len() {
            return (t[i], d[i]);
        }
        let (a, b, c) = (d[i - 1], d[i], d[i + 1]);
        let den = a - 2.0 * b + c;
        if den <= 0.0 {
            return (t[i], b);
        }
        let delta = (0.5 * (a - c) / den).clamp(-1.0, 1.0);
        (t[i] + delta * (t[i + 1] - t[i]), b - 0.25 * (a - c) * delta)
    };
    let (t1, d1) = refine(i1);
    let (t2, d2) = refine(i2);
    [t1, d1, t2, d2]
}
