//! The seat's prescribed motion from the scenario's pulse (the seat's card C table or parametric
//! pulse, a CSV, stationary or a tower pulse), its rail axis, and the grid the pulse is reported on.

use nalgebra::Vector3;

use crate::io::testdata::read_pulse_from_trigger;
use crate::model::body::Seat;
use crate::model::seat_motion::LinearFrame;
use crate::model::seat_motion::SeatMotion;
use crate::spec::pulse::Pulse;
use crate::spec::pulse::{MotionReferenceSpec, TableInterpolationSpec};
use crate::spec::scenario::{CardCReading, PulseChoice, ScenarioSpec};
use crate::{Error, Result};

/// The seat's prescribed motion in the engine frame (the seat frame at t = 0, moving at the
/// seat's initial ground velocity), the rail axis (seat frame) and the 1e-4 s grid the pulse is
/// reported on. A card C table is read as the scenario's `card_c` says: ATB's motion-reference flag
/// (the ACES II deck: 0, the ground frame's axes, turned into the engine frame by the seat's initial
/// attitude) or the seat's own axes.
pub(super) fn seat_motion(
    spec: &ScenarioSpec,
    seat: &Seat,
    notes: &mut Vec<String>,
) -> Result<(SeatMotion, Vector3<f64>, Vec<f64>)> {
    let r_seat = seat.initial_pose.orientation;
    let up_inertial = r_seat.inverse() * Vector3::new(0.0, 0.0, -1.0);
    let rail_axis = match &seat.pulse {
        Pulse::Parametric(_) => up_inertial,
        Pulse::Table(_) => Vector3::new(0.0, 0.0, -1.0),
    };
    let dt_p = 1e-4;
    // pulse_scale: the linear accelerations only (the seat's angular accelerations are kept)
    let k = spec.pulse_scale;
    if k != 1.0 {
        notes.push(format!(
            "pulse_scale {k}: the pulse's linear accelerations x {k} (angular accelerations kept)"
        ));
    }
    let n = (spec.duration_s / dt_p).round() as usize;
    let grid: Vec<f64> = (0..=n).map(|i| i as f64 * dt_p).collect();
    let along = |t: Vec<f64>, a: Vec<Vector3<f64>>| {
        let n = t.len();
        SeatMotion::new(t, a, vec![Vector3::zeros(); n])
    };
    // a pulse scaled past the bounds of a seat pulse is refused naming the factor that took it there
    let scaled = |e: Error| match e {
        Error::Invalid { .. } if k != 1.0 && e.to_string().contains("MAX_SEAT_ACCEL_G") => {
            Error::input("pulse_scale", format!("factor {k} takes the pulse beyond a seat pulse: {e}"))
        }
        e => e,
    };
    let motion = match &spec.pulse {
        PulseChoice::Seat => match &seat.pulse {
            Pulse::Table(tp) => {
                let (frame, lin) = match (spec.card_c, tp.motion_reference) {
                    (CardCReading::Deck, MotionReferenceSpec::Inertial) => (
                        LinearFrame::Engine,
                        tp.accel_mps2.iter().map(|a| r_seat.inverse() * a * k).collect(),
                    ),
                    (CardCReading::Deck, MotionReferenceSpec::Vehicle) | (CardCReading::SeatAxes, _) => {
                        (LinearFrame::Seat, tp.accel_mps2.iter().map(|a| a * k).collect())
                    }
                };
                let angular = if spec.seat_rotation {
                    tp.angular_accel_rad_s2.clone()
                } else {
                    if tp.angular_accel_rad_s2.iter().any(|w| w.norm() > 0.0) {
                        notes.push("seat rotation switched off (seat_rotation = false): the table's angular accelerations are not applied".into());
                    }
                    vec![Vector3::zeros(); tp.t_s.len()]
                };
                let m = SeatMotion::in_frame(tp.t_s.clone(), lin, angular, frame).map_err(scaled)?;
                match tp.interpolation {
                    TableInterpolationSpec::Linear => m,
                    TableInterpolationSpec::QuadraticPairs => m.with_quadratic_pairs()?,
                }
            }
            Pulse::Parametric(pp) => {
                along(grid.clone(), grid.iter().map(|&x| up_inertial * pp.accel_mps2(x) * k).collect())
                    .map_err(scaled)?
            }
        },
        PulseChoice::Csv(path) => {
            let r = read_pulse_from_trigger(std::path::Path::new(path))?;
            if r.time_s[0] >= spec.duration_s {
                return Err(Error::input(
                    path.clone(),
                    format!(
                        "the pulse's first sample at or after the trigger is at {} s, after the run ends (duration_s = {} s)",
                        r.time_s[0], spec.duration_s
                    ),
                ));
            }
            along(r.time_s.clone(), r.seat_accel_mps2.iter().map(|a| rail_axis * *a * k).collect())
                .map_err(scaled)
                .map_err(|e| Error::input(path.clone(), e.to_string()))?
        }
        PulseChoice::Stationary => along(vec![0.0, spec.duration_s], vec![Vector3::zeros(); 2])?,
        PulseChoice::Tower(st) => {
            let p = st.pulse("pulse.Tower")?;
            let (t, a) = p.sample(dt_p, spec.duration_s);
            along(t, a.iter().map(|a| rail_axis * *a * k).collect()).map_err(scaled)?
        }
    };
    Ok((motion, rail_axis, grid))
}
