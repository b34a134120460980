//! The friction balance of one section per step: the closed form where every interior point is
//! frictionless, otherwise the active set over sticking and slipping points.

use super::{BeltLaw, BeltState, Mode, PointFriction, Section};

/// Tolerance on every friction condition, relative to the largest tension in the section.
const TOL_REL: f64 = 1e-10;
/// Absolute floor of that tolerance [N].
const TOL_ABS_N: f64 = 1e-9;

impl BeltLaw {
    /// A frictionless section: equal strain `(sum L - sum B) / sum B` in every span, reference
    /// lengths shared in proportion to the span lengths (when the section has any length).
    pub(super) fn closed_form(&self, st: &mut BeltState, si: usize, sec: &Section, length_rates: &[f64]) {
        let (a, b) = (sec.first, sec.end);
        let total = st.section_total_m[si];
        let length: f64 = st.length[a..b].iter().sum();
        let e = (length - total) / total;
        let rate = if e > 0.0 { length_rates[a..b].iter().sum::<f64>() / total } else { 0.0 };
        for k in a..b {
            if length > 0.0 {
                st.reference_m[k] = st.length[k] * (total / length);
            }
            st.strain[k] = e;
            st.tension_n[k] = self.law.step(&mut st.history[k], e, rate);
        }
    }

    /// Solve the friction balance of a section with friction (see the module documentation) by an
    /// active set over the points: given which points stick and which slip (and which way), the
    /// spans between sticking points form clusters solved exactly by
    /// [`solve_cluster`](Self::solve_cluster); then a slipping point whose slip came out the wrong
    /// way sticks, and a sticking point whose friction limit is exceeded slips. Repeat until nothing
    /// changes (all changes at once at first; one at a time, the worst first, if that does not settle).
    /// Leaves the new reference lengths in `st.reference_m` and the span tensions in `st.t_try`.
    pub(super) fn balance(&self, st: &mut BeltState, sec: &Section) {
        let (a, b) = (sec.first, sec.end);
        for k in a..b {
            st.trial[k] = self.law.trial_from(&st.history[k]);
        }
        self.bracket_tensions(st, a, b);
        for j in a + 1..b {
            let mu = match self.friction[j] {
                PointFriction::Coulomb { mu } => mu,
                PointFriction::Locked => unreachable!("sections end at locked points"),
            };
            let cos = st.dir[j - 1].dot(&st.dir[j]).clamp(-1.0, 1.0);
            let straight = st.length[j - 1] == 0.0 || st.length[j] == 0.0;
            let (c, s) =
                if straight { (1.0, 0.0) } else { (((1.0 + cos) / 2.0).sqrt(), ((1.0 - cos) / 2.0).sqrt()) };
            st.p[j] = c - mu * s;
            st.q[j] = c + mu * s;
        }
        let n = b - a;
        let mut converged = false;
        for iteration in 0..6 * n + 20 {
            let one_at_a_time = iteration >= 2 * n + 5;
            let mut c0 = a;
            for j in a + 1..=b {
                if j == b || st.mode[j] == Mode::Stick {
                    st.pi[c0] = 1.0;
                    for k in c0 + 1..j {
                        st.pi[k] = st.pi[k - 1]
                            * if st.mode[k] == Mode::Forward { st.q[k] / st.p[k] } else { st.p[k] / st.q[k] };
                    }
                    self.solve_cluster(st, c0, j);
                    c0 = j;
                }
            }
            let tol = (TOL_REL * st.t_try[a..b].iter().fold(0.0f64, |x, &t| x.max(t))).max(TOL_ABS_N);
            let (mut y, mut worst, mut worst_j) = (0.0, 0.0, None);
            for j in a + 1..b {
                y += st.reference_m[j - 1] - st.b_try[j - 1];
                let (t0, t1) = (st.t_try[j - 1], st.t_try[j]);
                let inside_slack = st.slack[j - 1] && st.slack[j];
                let (new, excess) = match st.mode[j] {
                    Mode::Forward if y < 0.0 && !inside_slack => (Mode::Stick, f64::INFINITY),
                    Mode::Back if y > 0.0 && !inside_slack => (Mode::Stick, f64::INFINITY),
                    Mode::Stick if st.p[j] * t1 - st.q[j] * t0 > tol => {
                        (Mode::Forward, st.p[j] * t1 - st.q[j] * t0)
                    }
                    Mode::Stick if st.p[j] * t0 - st.q[j] * t1 > tol => {
                        (Mode::Back, st.p[j] * t0 - st.q[j] * t1)
                    }
                    m => (m, 0.0),
                };
                if new != st.mode[j] {
                    if one_at_a_time {
                        if excess > worst {
                            (worst, worst_j) = (excess, Some((j, new)));
                        }
                    } else {
                        st.mode[j] = new;
                        worst_j = Some((j, new));
                    }
                }
            }
            match worst_j {
                None => {
                    converged = true;
                    break;
                }
                Some((j, new)) if one_at_a_time => st.mode[j] = new,
                Some(_) => {}
            }
        }
        if !converged {
            st.unconverged_steps += 1;
        }
        st.reference_m[a..b].copy_from_slice(&st.b_try[a..b]);
    }
}
