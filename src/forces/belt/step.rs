//! One step of a belt: span lengths and directions, each section's solve, the forces on the points,
//! and the commit of the in-play points for the next step.

use nalgebra::Vector3;

use super::{BeltLaw, BeltState, BeltTensions};

impl BeltLaw {
    /// One step: balance friction at the points (moving reference length between spans), advance
    /// every span's history and compute the forces. `points` are the belt points in order (world
    /// frame \[m\]); `length_rates[k]` is `dL_k/dt` [m/s], used only by a rate-dependent law. Writes
    /// into `forces[i]` the belt's force on the body carrying `points[i]` (world frame \[N\]) and
    /// returns the end and largest tensions. Coincident neighbouring points contribute no direction.
    ///
    /// # Panics
    /// If the slice lengths do not match the belt (a programming error, not an input error).
    pub fn step(
        &self,
        st: &mut BeltState,
        points: &[Vector3<f64>],
        length_rates: &[f64],
        forces: &mut [Vector3<f64>],
    ) -> BeltTensions {
        self.step_on_surfaces(st, points, &[], length_rates, forces)
    }

    /// [`step`](Self::step) with `normals[i]` the outward surface normal at point `i` (world frame,
    /// any positive length; `None` where the point is not on a surface), so that points that may
    /// lift off ([`lifts`](Self::lifts)) leave and rejoin the belt (module documentation). An empty
    /// `normals` keeps every point in play. Points out of play receive no force.
    ///
    /// # Panics
    /// If the slice lengths do not match the belt.
    pub fn step_on_surfaces(
        &self,
        st: &mut BeltState,
        points: &[Vector3<f64>],
        normals: &[Option<Vector3<f64>>],
        length_rates: &[f64],
        forces: &mut [Vector3<f64>],
    ) -> BeltTensions {
        let m = self.span_count();
        assert!(
            points.len() == m + 1 && forces.len() == m + 1 && length_rates.len() == m,
            "one point and force slot per belt point, one rate per span"
        );
        assert!(normals.is_empty() || normals.len() == m + 1, "no normals, or one per point");
        self.update_play(st, points, normals);
        if !st.started {
            st.started = true;
            if !self.carried_reference && st.play.iter().any(|&p| !p) {
                self.initial_reference_in_play(st, points);
            }
        }
        let all_in_play = st.play.iter().all(|&p| p);
        if !all_in_play || st.play != st.in_play {
            self.merge_spans(st, points, length_rates);
        }
        let (eff, eff_rate) = (std::mem::take(&mut st.eff), std::mem::take(&mut st.eff_rate));
        let (points, length_rates) =
            if all_in_play { (points, length_rates) } else { (&eff[..], &eff_rate[..]) };
        for k in 0..m {
            let d = points[k + 1] - points[k];
            st.length[k] = d.norm();
            st.dir[k] = d.try_normalize(0.0).unwrap_or_else(Vector3::zeros);
        }
        for (si, sec) in self.sections.iter().enumerate() {
            if sec.frictionless {
                self.closed_form(st, si, sec, length_rates);
            } else {
                for k in sec.first..sec.end {
                    st.rate[k] = length_rates[k] / st.reference_m[k];
                }
                self.balance(st, sec);
                for k in sec.first..sec.end {
                    let e = st.length[k] / st.reference_m[k] - 1.0;
                    st.strain[k] = e;
                    st.tension_n[k] = self.law.step(&mut st.history[k], e, st.rate[k]);
                }
            }
        }
        forces.iter_mut().for_each(|f| *f = Vector3::zeros());
        for k in 0..m {
            if st.length[k] > 0.0 {
                let f = st.tension_n[k] * st.dir[k];
                forces[k] += f;
                forces[k + 1] -= f;
            }
        }
        // a point out of play carries no force: the equal, collinear tensions of its two sub-spans
        // cancel there up to the balance's tolerance, and that remainder is dropped
        for (f, &p) in forces.iter_mut().zip(&st.play) {
            if !p {
                *f = Vector3::zeros();
            }
        }
        std::mem::swap(&mut st.in_play, &mut st.play);
        (st.eff, st.eff_rate) = (eff, eff_rate);
        BeltTensions {
            end1: st.tension_n[0],
            end2: st.tension_n[m - 1],
            max: st.tension_n.iter().fold(0.0, |a, &t| a.max(t)),
        }
    }
}
