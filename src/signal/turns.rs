//! The "turns" of a C.G. displacement curve as the paper reads them (Figure 1): the first turn is where
//! the C.G.'s initial travel toward the seat pan stops (first local minimum of `cg_disp` deeper than 10 %
//! of the largest compression); the second turn
//! is where the final return begins: the last local minimum before the curve's last upward crossing of a
//! quarter of the first-turn displacement (a rebound that dips back below that level is not the return). Both are operational definitions of a visual reading, documented in
//! `validation/paper/README.md`.

/// A turn: time \[s\] and C.G. displacement \[m\] (negative toward the pan).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Turn {
    /// Time of the turn \[s\].
    pub t_s: f64,
    /// Displacement at the turn \[m\].
    pub d_m: f64,
}

/// First and second turns of `d` sampled at `t`; `None` where the curve has no such turn.
pub fn turns(t: &[f64], d: &[f64]) -> (Option<Turn>, Option<Turn>) {
    // a turn is a local minimum deeper than 10 % of the largest compression (ignores start-up wiggles)
    let dmin = d.iter().copied().fold(0.0, f64::min);
    let is_min = |i: usize| d[i] < 0.1 * dmin && d[i] <= d[i - 1] && d[i] < d[i + 1];
    let n = d.len();
    let Some(i1) = (1..n.saturating_sub(1)).find(|&i| is_min(i)) else { return (None, None) };
    let first = Turn { t_s: t[i1], d_m: d[i1] };
    let level = 0.25 * d[i1];
    let ret = (i1 + 1..n).rev().find(|&i| d[i] > level && d[i - 1] <= level);
    let Some(ir) = ret else { return (Some(first), None) };
    let i2 = (i1..ir).rev().find(|&i| i >= 1 && is_min(i)).unwrap_or(i1);
    (Some(first), Some(Turn { t_s: t[i2], d_m: d[i2] }))
}
