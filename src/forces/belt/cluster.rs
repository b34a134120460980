//! The tension solve of one cluster (spans joined by slipping points, total material fixed): a
//! span's reference length for a tension, the cluster's monotone root, and the Illinois root finder.

use super::{BeltLaw, BeltState};

/// The strain [-] at which a span's tension is tested for a zero target: a tension there means the
/// span is taut at its reference length.
const TINY_STRAIN: f64 = 1e-14;

/// The first upper strain [-] of a span's reference-length search: twice the span's strain at the
/// last step `strain` [-], at least 1e-4.
fn first_upper_strain(strain: f64) -> f64 {
    (2.0 * strain).max(1e-4)
}

impl BeltLaw {
    /// Tension [N] of span `k` at strain `e` [-], from the span's history at the step's start (the
    /// history is not advanced; `st.trial[k]`, prepared from it) and this step's strain rate.
    fn tension_of_strain(&self, st: &BeltState, k: usize, e: f64) -> f64 {
        self.law.trial_force(&st.trial[k], e, st.rate[k])
    }

    /// The reference length [m] at which span `k` carries tension `target` [N] (`>= 0`; history at
    /// the step's start): `L_k / (1 + e)` with `e` the smallest strain whose tension exceeds `target`
    /// (for `target = 0`, the strain where the tension starts to rise). The law's tension rises with
    /// strain, so this is a root bracketed between 0 and a growing upper strain (Illinois: regula
    /// falsi kept two-sided, bisection where the tension is flat); 0 for a span of zero length, and
    /// the span's length over 1e4 when the law never reaches `target`.
    fn reference_for(&self, st: &BeltState, k: usize, target: f64) -> f64 {
        let l = st.length[k];
        if l == 0.0 {
            return 0.0;
        }
        let g = |e: f64| self.tension_of_strain(st, k, e) - target;
        // the tensions at the strains every search of this span tries first, found once a step
        let [t_zero, t_tiny, t_first] = st.bracket_n[k];
        if target == 0.0 && t_tiny - target > 0.0 {
            return l / (1.0 + TINY_STRAIN);
        }
        let (mut lo, mut glo) = (0.0, (t_zero - target).min(0.0));
        let mut hi = first_upper_strain(st.strain[k]);
        let mut ghi = t_first - target;
        while ghi <= 0.0 {
            (lo, glo) = (hi, ghi);
            hi *= 4.0;
            if hi > 1e4 {
                return l / (1.0 + hi);
            }
            ghi = g(hi);
        }
        let ftol = if target > 0.0 { 1e-15 * target } else { -1.0 };
        let e = match illinois(g, (lo, glo), (hi, ghi), ftol) {
            Ok(root) => root,
            Err((_, hi)) if target == 0.0 => hi,
            Err((lo, hi)) => 0.5 * (lo + hi),
        };
        l / (1.0 + e)
    }

    /// Fill `st.bracket_n` for spans `a..b`: each span's tension at strain 0, at [`TINY_STRAIN`] and at
    /// its first upper strain ([`first_upper_strain`]), the strains every
    /// [`reference_for`](Self::reference_for) of the span tries first whatever its target (the
    /// history and the rate are the step's, so these do not change within it).
    pub(super) fn bracket_tensions(&self, st: &mut BeltState, a: usize, b: usize) {
        for k in a..b {
            let first = first_upper_strain(st.strain[k]);
            st.bracket_n[k] = [
                self.tension_of_strain(st, k, 0.0),
                self.tension_of_strain(st, k, TINY_STRAIN),
                self.tension_of_strain(st, k, first),
            ];
        }
    }

    /// Solve one cluster, spans `c0 .. c1` joined by slipping points with tension ratios
    /// `T_k = tau pi_k` (`pi` in `st.pi`), its total reference length `S` fixed (its end points
    /// stick or are locked): the first span's tension `tau` with `sum_k B_k(tau pi_k) = S`, `B_k(T)`
    /// from [`reference_for`](Self::reference_for), falling in `tau`. If even `tau -> 0` needs no more
    /// than `S` (the cluster is slack) every span is set just slack or left as it was: spans that
    /// would be taut get the length where tension starts, taken from the slack ones in proportion
    /// to their spare length. Leaves `b_try`, `t_try` and the slack flags.
    pub(super) fn solve_cluster(&self, st: &mut BeltState, c0: usize, c1: usize) {
        let total: f64 = st.reference_m[c0..c1].iter().sum();
        if c1 - c0 == 1 {
            st.b_try[c0] = st.reference_m[c0];
            st.t_try[c0] = self.tension_of_strain(st, c0, st.length[c0] / st.b_try[c0] - 1.0);
            st.slack[c0] = false;
            return;
        }
        let mut g0 = 0.0;
        for k in c0..c1 {
            st.b_try[k] = self.reference_for(st, k, 0.0);
            g0 += st.b_try[k];
        }
        if total >= g0 {
            let need: f64 = (c0..c1).map(|k| (st.b_try[k] - st.reference_m[k]).max(0.0)).sum();
            let spare: f64 = (c0..c1).map(|k| (st.reference_m[k] - st.b_try[k]).max(0.0)).sum();
            for k in c0..c1 {
                let (b0, bz) = (st.reference_m[k], st.b_try[k]);
                st.b_try[k] = if b0 < bz {
                    bz
                } else if spare > 0.0 {
                    b0 - need * (b0 - bz) / spare
                } else {
                    b0
                };
                st.slack[k] = true;
            }
        } else {
            let sum_at = |st: &BeltState, tau: f64| {
                (c0..c1).map(|k| self.reference_for(st, k, tau * st.pi[k])).sum::<f64>() - total
            };
            let (mut lo, mut glo) = (0.0, g0 - total);
            let mut hi = (c0..c1)
                .map(|k| self.tension_of_strain(st, k, st.length[k] / st.reference_m[k] - 1.0) / st.pi[k])
                .fold(0.0, f64::max)
                .max(1.0);
            let mut ghi = sum_at(st, hi);
            while ghi > 0.0 && hi < 1e300 {
                (lo, glo) = (hi, ghi);
                hi *= 4.0;
                ghi = sum_at(st, hi);
            }
            let tau = match illinois(|tau| -sum_at(st, tau), (lo, -glo), (hi, -ghi), 1e-16 * total) {
                Ok(root) => root,
                Err((lo, hi)) => 0.5 * (lo + hi),
            };
            for k in c0..c1 {
                st.b_try[k] = self.reference_for(st, k, tau * st.pi[k]);
                st.slack[k] = false;
            }
            // the cluster's material is conserved exactly: round-off goes to its last span
            let drift = st.b_try[c0..c1].iter().sum::<f64>() - total;
            st.b_try[c1 - 1] -= drift;
        }
        for k in c0..c1 {
            st.t_try[k] = self.tension_of_strain(st, k, st.length[k] / st.b_try[k] - 1.0);
        }
    }
}

/// Root of a nondecreasing `f` in `(lo, hi)` from the bracket `(lo, f(lo) <= 0)`, `(hi, f(hi) >= 0)`:
/// Illinois (regula falsi, halving the value at an end kept twice in a row) while `f(lo) < 0`,
/// bisection while `f` is still 0 at `lo`. `Ok(x)` once `|f(x)| <= ftol`; otherwise `Err` with the
/// bracket shrunk to round-off (`f <= 0` at its low end, `f > 0` at its high end).
fn illinois(
    f: impl Fn(f64) -> f64,
    (mut lo, mut flo): (f64, f64),
    (mut hi, mut fhi): (f64, f64),
    ftol: f64,
) -> std::result::Result<f64, (f64, f64)> {
    let mut side = 0;
    for _ in 0..200 {
        let falsi = (lo * fhi - hi * flo) / (fhi - flo);
        let x = if flo < 0.0 && falsi > lo && falsi < hi { falsi } else { 0.5 * (lo + hi) };
        if x <= lo || x >= hi {
            break;
        }
        let fx = f(x);
        if fx.abs() <= ftol {
            return Ok(x);
        }
        if fx > 0.0 {
            (hi, fhi) = (x, fx);
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        } else {
            (lo, flo) = (x, fx);
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    Err((lo, hi))
}
