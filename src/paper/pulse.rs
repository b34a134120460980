//! Tower pulses reconstructed from the seed paper's Table 1 statistics (peak seat acceleration, max seat
//! velocity and its time, thrust end). The paper prints no acceleration traces, so the shape is a
//! documented choice (see `validation/paper/README.md`):
//!
//! piecewise linear in acceleration (kinematic seat acceleration, positive up, gravity excluded):
//! 1. catapult rise `0 -> P` at an onset rate of 250 g/s (ESTIMATE: puts the peak at 40-80 ms, so the
//!    model's first turn lands near Table 1's 70-120 ms);
//! 2. decay `P -> S` over 20 ms (ESTIMATE: catapult-to-rocket transition);
//! 3. rocket sustain `S` until `t_f = min(thrust_end, t_vmax - 10 ms)`;
//! 4. tail-off `S -> 0` at `t_vmax` (Table 1: the time of max seat velocity is when the acceleration
//!    crosses zero);
//! 5. `0 -> -1 g` by `max(thrust_end, t_vmax + 10 ms)`, then -1 g (free flight on the rail after thrust).
//!
//! The sustain level `S` is solved so that the velocity reached at `t_vmax` equals Table 1's max seat
//! velocity; the shape is rejected when no `0 <= S <= P` satisfies it.

use serde::{Deserialize, Serialize};

use crate::units::{FOOT, G};
use crate::{Error, Result};

/// Catapult onset rate [g/s] (ESTIMATE, see module docs).
pub const ONSET_G_PER_S: f64 = 250.0;
/// Duration of the catapult-to-rocket decay \[s\] (ESTIMATE).
const DECAY_S: f64 = 0.020;
/// Shortest tail-off / free-flight transition \[s\] (ESTIMATE).
const TAIL_S: f64 = 0.010;

/// Table 1 statistics of one tower test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TowerStats {
    /// Peak seat acceleration \[g\].
    pub peak_g: f64,
    /// Maximum seat velocity [ft/s].
    pub max_vel_ft_per_s: f64,
    /// Time of maximum seat velocity \[s\].
    pub t_max_vel_s: f64,
    /// Time of thrust end \[s\].
    pub t_thrust_end_s: f64,
}

/// A piecewise-linear pulse: breakpoints `(t [s], a [m/s^2])`, held at the last value afterwards.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PiecewisePulse {
    /// Breakpoints `(time [s], seat acceleration [m/s^2], positive up)`, time strictly increasing.
    pub points: Vec<(f64, f64)>,
    /// Rocket sustain level \[g\] solved from the max-velocity constraint.
    pub sustain_g: f64,
}

impl PiecewisePulse {
    /// Acceleration [m/s^2] at time `t` \[s\]: linear between the breakpoints, held at the end values
    /// (the first breakpoint is `(0, 0)`, so the pulse is 0 before it).
    pub fn accel_mps2(&self, t: f64) -> f64 {
        crate::numerics::interp::interpolate(&self.points, t)
    }

    /// Sample on `0, dt, 2 dt, ...` up to `t_end` \[s\]: `(time [s], accel [m/s^2])`.
    pub fn sample(&self, dt: f64, t_end: f64) -> (Vec<f64>, Vec<f64>) {
        let n = (t_end / dt).round() as usize;
        let t: Vec<f64> = (0..=n).map(|i| i as f64 * dt).collect();
        let a = t.iter().map(|&ti| self.accel_mps2(ti)).collect();
        (t, a)
    }
}

impl TowerStats {
    /// Build the reconstructed pulse; `src` names the test in errors.
    pub fn pulse(&self, src: &str) -> Result<PiecewisePulse> {
        self.pulse_with_onset(src, ONSET_G_PER_S)
    }

    /// The reconstructed pulse with a catapult onset rate `onset_g_per_s` [g/s] instead of
    /// [`ONSET_G_PER_S`] (for studies of the shape's one free estimate).
    pub fn pulse_with_onset(&self, src: &str, onset_g_per_s: f64) -> Result<PiecewisePulse> {
        if !(onset_g_per_s.is_finite() && onset_g_per_s > 0.0) {
            return Err(Error::invalid(src, "onset_g_per_s", format!("must be > 0, got {onset_g_per_s}")));
        }
        let TowerStats { peak_g: p, max_vel_ft_per_s: v, t_max_vel_s: tv, t_thrust_end_s: te } = *self;
        for (f, x) in [("peak_g", p), ("max_vel_ft_per_s", v), ("t_max_vel_s", tv), ("t_thrust_end_s", te)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(Error::invalid(src, f, format!("must be > 0, got {x}")));
            }
        }
        crate::limits::magnitude(p, crate::limits::MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G")
            .map_err(|m| Error::invalid(src, "peak_g", m))?;
        let tr = p / onset_g_per_s;
        let td = tr + DECAY_S;
        let tf = te.min(tv - TAIL_S);
        if tf <= td {
            return Err(Error::invalid(src, "t_max_vel_s", format!("pulse too short for the shape: sustain would end at {tf:.3} s before the catapult decay ends at {td:.3} s")));
        }
        // velocity at tv [g s] = P tr/2 + (P+S) DECAY/2 + S (tf - td) + S (tv - tf)/2
        let target = v * FOOT / G;
        let s = (target - p * tr / 2.0 - p * DECAY_S / 2.0) / (DECAY_S / 2.0 + (tf - td) + (tv - tf) / 2.0);
        if !(0.0..=p).contains(&s) {
            return Err(Error::invalid(
                src,
                "max_vel_ft_per_s",
                format!("no sustain level in [0, peak] reaches {v} ft/s at {tv} s (needs {s:.2} g)"),
            ));
        }
        let tg = te.max(tv + TAIL_S);
        let points = vec![(0.0, 0.0), (tr, p * G), (td, s * G), (tf, s * G), (tv, 0.0), (tg, -G)];
        Ok(PiecewisePulse { points, sustain_g: s })
    }
}
