//! The seat's prescribed motion: a table (ATB card C rows) or a parametric catapult + rocket pulse,
//! checked and converted to SI.

use nalgebra::Vector3;

use super::ctx::Ctx;
use crate::limits::{magnitude, MAX_SAMPLES, MAX_SEAT_ACCEL_G};
use crate::model::pulse::{ParametricPulse, TablePulse};
use crate::model::seat_motion::check_grid;
use crate::spec::pulse::{Pulse, PulseSpec, TableInterpolationSpec};
use crate::units::{DEG, G};
use crate::Result;

pub(super) fn pulse(ctx: &Ctx, p: &PulseSpec) -> Result<Pulse<TablePulse, ParametricPulse>> {
    match p {
        PulseSpec::Table(t) => {
            let rows = &t.rows_s_g_deg_s2;
            if rows.len() < 2 {
                return Err(
                    ctx.err("pulse.rows_s_g_deg_s2", format!("need at least 2 rows, got {}", rows.len()))
                );
            }
            for (k, r) in rows.iter().enumerate() {
                ctx.finite(format!("pulse.rows_s_g_deg_s2[{k}]"), r)?;
                if k > 0 && r[0] <= rows[k - 1][0] {
                    return Err(ctx.err(
                        format!("pulse.rows_s_g_deg_s2[{k}]"),
                        format!("time must increase strictly: t = {} s after {} s", r[0], rows[k - 1][0]),
                    ));
                }
            }
            if rows.len() > MAX_SAMPLES {
                let n = rows.len();
                return Err(ctx.err(
                    "pulse.rows_s_g_deg_s2",
                    format!("{n} rows; at most {MAX_SAMPLES} (limits::MAX_SAMPLES)"),
                ));
            }
            for (k, r) in rows.iter().enumerate() {
                let g = (r[1] * r[1] + r[2] * r[2] + r[3] * r[3]).sqrt();
                magnitude(g, MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G").map_err(|m| {
                    ctx.err(format!("pulse.rows_s_g_deg_s2[{k}]"), format!("acceleration {m}"))
                })?;
            }
            let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
            check_grid(&times).map_err(|m| ctx.err("pulse.rows_s_g_deg_s2", m))?;
            if t.interpolation == TableInterpolationSpec::QuadraticPairs {
                if rows.len() % 2 == 0 {
                    return Err(ctx.err(
                        "pulse.interpolation",
                        format!(
                            "QuadraticPairs needs an odd number of rows (pairs of intervals), got {}",
                            rows.len()
                        ),
                    ));
                }
                let h = (rows[rows.len() - 1][0] - rows[0][0]) / (rows.len() - 1) as f64;
                if let Some(k) =
                    (1..rows.len()).find(|&k| ((rows[k][0] - rows[k - 1][0]) - h).abs() > 1e-9 * h)
                {
                    return Err(ctx.err(
                        format!("pulse.rows_s_g_deg_s2[{k}]"),
                        format!(
                            "QuadraticPairs needs equally spaced rows ({h} s); t = {} s after {} s",
                            rows[k][0],
                            rows[k - 1][0]
                        ),
                    ));
                }
            }
            Ok(Pulse::Table(TablePulse {
                interpolation: t.interpolation,
                t_s: rows.iter().map(|r| r[0]).collect(),
                accel_mps2: rows.iter().map(|r| -G * Vector3::new(r[1], r[2], r[3])).collect(),
                angular_accel_rad_s2: rows.iter().map(|r| DEG * Vector3::new(r[4], r[5], r[6])).collect(),
                motion_reference: t.motion_reference,
            }))
        }
        PulseSpec::Parametric(q) => {
            let named = [
                ("start_s", q.start_s),
                ("onset_s", q.onset_s),
                ("peak_g", q.peak_g),
                ("peak_hold_s", q.peak_hold_s),
                ("transition_s", q.transition_s),
                ("sustain_g", q.sustain_g),
                ("thrust_end_s", q.thrust_end_s),
                ("tail_s", q.tail_s),
            ];
            for (name, v) in named {
                if !v.is_finite() || v < 0.0 {
                    return Err(ctx.err(format!("pulse.{name}"), format!("must be finite and >= 0, got {v}")));
                }
            }
            for (name, v) in [("peak_g", q.peak_g), ("sustain_g", q.sustain_g)] {
                magnitude(v, MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G")
                    .map_err(|m| ctx.err(format!("pulse.{name}"), m))?;
            }
            if q.peak_g <= 0.0 {
                return Err(ctx.err("pulse.peak_g", format!("must be > 0, got {}", q.peak_g)));
            }
            let shaped = q.start_s + q.onset_s + q.peak_hold_s + q.transition_s;
            if q.thrust_end_s < shaped {
                return Err(ctx.err(
                    "pulse.thrust_end_s",
                    format!(
                        "must be >= start + onset + hold + transition = {shaped} s, got {}",
                        q.thrust_end_s
                    ),
                ));
            }
            Ok(Pulse::Parametric(ParametricPulse {
                start_s: q.start_s,
                onset_s: q.onset_s,
                peak_mps2: q.peak_g * G,
                peak_hold_s: q.peak_hold_s,
                transition_s: q.transition_s,
                sustain_mps2: q.sustain_g * G,
                thrust_end_s: q.thrust_end_s,
                tail_s: q.tail_s,
            }))
        }
    }
}
