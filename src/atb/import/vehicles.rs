//! Cards C: the vehicles (C.1 title, C.2.a motion, C.2.b spline data, C.3 option-2 decelerations,
//! C.5 initial conditions and acceleration rows) and the ground's segment number.

use super::fields::{count, refuse};
use crate::atb::deck::Cursor;
use crate::atb::origin::Place;
use crate::spec::common::V3;
use crate::spec::pulse::{MotionReferenceSpec, TableInterpolationSpec};
use crate::units::DEG;
use crate::Result;

/// One vehicle (cards C.1-C.5).
#[derive(Debug, Clone)]
pub(super) struct Vehicle {
    pub(super) title: String,
    /// Deck line of its C.2.a card.
    pub(super) line: usize,
    /// Its C.2.a card.
    pub(super) c2a: Place,
    /// The segment it drives.
    pub(super) segment: usize,
    pub(super) motion: Motion,
}

#[derive(Debug, Clone)]
pub(super) enum Motion {
    /// Option 4: initial position, attitude and velocity, then acceleration rows.
    Table {
        position_in: V3,
        ypr_deg: V3,
        velocity_in_s: V3,
        rows: Vec<[f64; 7]>,
        reference: MotionReferenceSpec,
        interpolation: TableInterpolationSpec,
    },
    /// Option 2 with every deceleration 0: constant velocity `VIPS` along the C.2.a direction.
    Constant { velocity_in_s: V3 },
}

impl Motion {
    pub(super) fn initial_velocity_in_s(&self) -> V3 {
        match self {
            Motion::Table { velocity_in_s, .. } | Motion::Constant { velocity_in_s } => *velocity_in_s,
        }
    }
}

/// Cards C: the vehicles in deck order, and the ground's segment number.
pub(super) fn read_c(cur: &mut Cursor, nseg: usize) -> Result<(Vec<Vehicle>, usize)> {
    let mut vehicles = Vec::new();
    let mut nveh = nseg;
    loop {
        let title =
            cur.card("C.1")?.text(0, "vehicle title")?.split_whitespace().collect::<Vec<_>>().join(" ");
        let a = cur.card("C.2.a")?;
        let natab = a.int(8, "interpolated points")?;
        let (at0, adt) = (a.f64(9, "start time")?, a.f64(10, "interval")?);
        let reference = match a.int(11, "motion reference")? {
            0 => MotionReferenceSpec::Inertial,
            1 => MotionReferenceSpec::Vehicle,
            v => {
                return Err(refuse(
                    &a,
                    11,
                    "motion reference",
                    format!("{v}: a vehicle moving relative to a segment"),
                ))
            }
        };
        a.zero(12, "reference segment", "a vehicle moving relative to a segment")?;
        let driven = count(&a, 13, "vehicle segment")?;
        let segment = if driven == 0 || driven > nveh {
            nveh += 1;
            nveh
        } else {
            driven
        };
        let motion = if natab < 0 {
            let b = cur.card("C.2.b")?;
            let (ltype, npts) = (b.int(0, "spline data type")?, count(&b, 2, "number of data points")?);
            if ltype != 3 {
                return Err(refuse(
                    &b,
                    0,
                    "spline data type",
                    format!("{ltype}: only acceleration tables (3) are read"),
                ));
            }
            if npts as i64 != -natab {
                return Err(refuse(
                    &a,
                    8,
                    "interpolated points",
                    format!(
                        "{} grid points for {npts} data points: ATB resamples the spline onto its grid",
                        -natab
                    ),
                ));
            }
            let ic = [cur.values("C.5", 7)?, cur.values("C.5", 7)?];
            for c in &ic {
                if c.f64(0, "time")? != 0.0 {
                    return Err(c.error(0, "time", "the two initial-condition rows must be at t = 0"));
                }
            }
            for i in 4..7 {
                ic[1].zero(i, "initial angular velocity", "a vehicle turning at t = 0")?;
            }
            let mut rows = Vec::with_capacity(npts);
            for j in 0..npts {
                let c = cur.values("C.5", 7)?;
                let row: [f64; 7] = c.f64s(0, 7, "row")?.try_into().expect("7 values");
                let grid = at0 + j as f64 * adt;
                if (row[0] - grid).abs() > 1e-9 * adt.abs().max(1.0) {
                    return Err(refuse(
                        &c,
                        0,
                        "time",
                        format!(
                            "{} s is off the C.2.a grid ({grid} s): ATB resamples the spline onto its grid",
                            row[0]
                        ),
                    ));
                }
                rows.push(row);
            }
            Motion::Table {
                position_in: ic[0].v3(1, "initial position")?,
                ypr_deg: ic[0].v3(4, "initial attitude")?,
                velocity_in_s: ic[1].v3(1, "initial velocity")?,
                rows,
                reference,
                interpolation: TableInterpolationSpec::Linear,
            }
        } else if natab > 0 {
            // Option 2: NATAB decelerations [g] along the C.2.a direction at AT0 + j ADT, from X0 at
            // VIPS along that direction; all zero: constant velocity.
            let t = cur.values("C.3", natab as usize)?;
            let d = t.f64s(0, natab as usize, "deceleration")?;
            // the direction of the deceleration (ATB's VINO12): yaw and pitch of the x axis
            let ang = a.v3(0, "direction yaw, pitch, roll")?;
            let (y, p) = (ang[0] * DEG, ang[1] * DEG);
            let dir = nalgebra::Vector3::new(y.cos() * p.cos(), y.sin() * p.cos(), p.sin());
            let v = dir * a.f64(3, "initial velocity")?;
            let velocity_in_s = [v.x, v.y, v.z];
            if d.iter().all(|x| *x == 0.0) {
                Motion::Constant { velocity_in_s }
            } else {
                if ang != [0.0; 3] {
                    return Err(refuse(&a, 0, "direction yaw, pitch, roll", "a unidirectional deceleration (option 2) along another direction than the vehicle's x axis"));
                }
                if natab % 2 == 0 {
                    return Err(refuse(&a, 8, "interpolated points", format!("{natab}: an even number of option-2 values (ATB interpolates them by pairs of intervals)")));
                }
                let rows = d
                    .iter()
                    .enumerate()
                    .map(|(j, x)| [at0 + j as f64 * adt, x * dir.x, x * dir.y, x * dir.z, 0.0, 0.0, 0.0])
                    .collect();
                Motion::Table {
                    position_in: a.v3(5, "vehicle origin")?,
                    ypr_deg: [0.0; 3],
                    velocity_in_s,
                    rows,
                    reference,
                    interpolation: TableInterpolationSpec::QuadraticPairs,
                }
            }
        } else {
            return Err(refuse(&a, 8, "interpolated points", "0: a half-sine pulse (vehicle option 1)"));
        };
        vehicles.push(Vehicle { title, line: a.line, c2a: Place::of(&a), segment, motion });
        if driven == 0 {
            return Ok((vehicles, nveh + 1));
        }
    }
}
