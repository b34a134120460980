//! Lift-off and return of belt points (ATB `HBPLAY`): which points are in play at a step, the
//! reference lengths at the first step, and the merged spans between in-play points.

use nalgebra::Vector3;

use super::{BeltLaw, BeltState};

impl BeltLaw {
    /// Decide which points are in play this step (`st.play`): ATB's stack walk (module
    /// documentation). Without normals every point is in play.
    pub(super) fn update_play(
        &self,
        st: &mut BeltState,
        points: &[Vector3<f64>],
        normals: &[Option<Vector3<f64>>],
    ) {
        st.play.iter_mut().for_each(|p| *p = true);
        if normals.is_empty() || !self.lifts.iter().any(|&l| l) {
            return;
        }
        st.stack.clear();
        st.stack.push(0);
        for k in 1..points.len() {
            while st.stack.len() >= 2 {
                let (prev, top) = (st.stack[st.stack.len() - 2], st.stack[st.stack.len() - 1]);
                let Some(n) = normals[top].filter(|_| self.lifts[top]) else { break };
                let (Some(u_in), Some(u_out)) = (
                    (points[top] - points[prev]).try_normalize(0.0),
                    (points[k] - points[top]).try_normalize(0.0),
                ) else {
                    break;
                };
                if n.dot(&(u_out - u_in)) >= 0.0 {
                    st.stack.pop();
                } else {
                    break;
                }
            }
            st.stack.push(k);
        }
        st.play.iter_mut().for_each(|p| *p = false);
        for &i in &st.stack {
            st.play[i] = true;
        }
    }

    /// At the first step, when points are already out of play and the reference lengths come from
    /// the t = 0 geometry: as ATB's first `HBPLAY`, the belt's material is the length of the in-play
    /// polyline (each merged span its straight length), scaled by `1 + slack / sum` of those lengths,
    /// shared inside a merged span as the spans it replaces were. The sections' totals follow.
    pub(super) fn initial_reference_in_play(&self, st: &mut BeltState, points: &[Vector3<f64>]) {
        let n = points.len();
        let mut chords = 0.0;
        let mut a = 0;
        for c in 1..n {
            if st.play[c] {
                chords += (points[c] - points[a]).norm();
                a = c;
            }
        }
        let scale = 1.0 + self.slack / chords;
        let mut a = 0;
        for c in 1..n {
            if st.play[c] {
                let target = (points[c] - points[a]).norm() * scale;
                let old: f64 = st.reference_m[a..c].iter().sum();
                for k in a..c {
                    st.reference_m[k] *= target / old;
                }
                a = c;
            }
        }
        st.in_play.copy_from_slice(&st.play);
        for (total, sec) in st.section_total_m.iter_mut().zip(&self.sections) {
            *total = st.reference_m[sec.first..sec.end].iter().sum();
        }
    }

    /// With some points out of play: re-share the reference length of every span a point returned
    /// into (in proportion to the new spans' lengths, keeping the proportions inside each new span),
    /// then place the points as the spans see them (`st.eff`: out-of-play points on the straight line
    /// between their in-play neighbours, at their fraction of the merged reference length) and share
    /// each merged span's length rate among its sub-spans (`st.eff_rate`).
    pub(super) fn merge_spans(&self, st: &mut BeltState, points: &[Vector3<f64>], length_rates: &[f64]) {
        let n = points.len();
        // spans of last step's in-play list that now contain a returned point
        let mut a = 0;
        for c in 1..n {
            if !st.in_play[c] {
                continue;
            }
            if (a + 1..c).any(|j| st.play[j]) {
                let total: f64 = st.reference_m[a..c].iter().sum();
                let mut chord = 0.0;
                let mut s0 = a;
                for j in a + 1..=c {
                    if st.play[j] {
                        chord += (points[j] - points[s0]).norm();
                        s0 = j;
                    }
                }
                if chord > 0.0 {
                    let mut s0 = a;
                    for j in a + 1..=c {
                        if st.play[j] {
                            let share = total * (points[j] - points[s0]).norm() / chord;
                            let old: f64 = st.reference_m[s0..j].iter().sum();
                            for k in s0..j {
                                st.reference_m[k] = if old > 0.0 {
                                    st.reference_m[k] * share / old
                                } else {
                                    share / (j - s0) as f64
                                };
                            }
                            s0 = j;
                        }
                    }
                }
            }
            a = c;
        }
        let mut a = 0;
        st.eff[0] = points[0];
        for c in 1..n {
            if !st.play[c] {
                continue;
            }
            st.eff[c] = points[c];
            let total: f64 = st.reference_m[a..c].iter().sum();
            let rate: f64 = length_rates[a..c].iter().sum();
            let mut before = 0.0;
            for k in a..c {
                if k > a {
                    st.eff[k] = points[a] + (before / total) * (points[c] - points[a]);
                }
                before += st.reference_m[k];
                st.eff_rate[k] = rate * st.reference_m[k] / total;
            }
            a = c;
        }
    }
}
