//! The wind: cards E.6 (its pressure functions) and F.7 (the segments it acts on, their wind planes
//! and blocking segments).

use super::fields::{count, id, refuse};
use super::reader::Reader;
use crate::atb::origin::{self as o, Place};
use crate::spec::choice::{PlaneOwner, WindMethod};
use crate::spec::seat::{
    PressureTableSpec, VelocityPressureSpec, WindAllocationSpec, WindBlockerSpec, WindLawSpec,
    WindPressureSpec,
};
use crate::Result;

impl Reader<'_> {
    pub(super) fn read_wind_functions(&mut self, n: usize) -> Result<Vec<WindPressureSpec>> {
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let a = self.cur.card("E.6.a")?;
            let b = self.cur.card("E.6.b")?;
            let path = format!("wind.pressures[{i}].");
            let label = format!("wind function {}", id(&a, 0, "function id")?);
            self.seat_origins.add(format!("{path}id"), &Place::of(&a), &label, o::E6A);
            self.seat_origins.add(&path, &Place::of(&b), &label, o::E6B);
            let reference = count(&b, 4, "reference segment")?;
            if reference != 0 && reference != self.ground {
                return Err(refuse(
                    &b,
                    4,
                    "reference segment",
                    format!(
                        "air moving with segment {reference} (the reference must be the ground, {} or 0)",
                        self.ground
                    ),
                ));
            }
            let law = if b.f64(0, "specific heats")? != 0.0 {
                WindLawSpec::Velocity(VelocityPressureSpec {
                    specific_heat_ratio: b.f64(0, "specific heats")?,
                    sound_speed_in_s: Some(b.f64(1, "sound speed")?),
                    sound_speed_m_s: None,
                    pressure_psi: Some(b.f64(2, "absolute pressure")?),
                    pressure_pa: None,
                    velocity_segment: self.body_name(&b, 3, count(&b, 3, "velocity segment")?)?,
                })
            } else {
                let c = self.cur.card("E.6.c")?;
                let n = count(&c, 0, "number of time points")?;
                let t = self.cur.values("E.6.d", 4 * n)?;
                self.seat_origins.add(format!("{path}rows_s_psi"), &Place::of(&c), &label, o::E6C);
                for k in 0..n {
                    let row = format!("{path}rows_s_psi[{k}]");
                    self.seat_origins.add_shifted(
                        row,
                        &Place::of(&t),
                        format!("{label} row {}", k + 1),
                        o::E6D,
                        4 * k,
                    );
                }
                let rows = (0..n)
                    .map(|k| {
                        Ok([
                            t.f64(4 * k, "time")?,
                            t.f64(4 * k + 1, "px")?,
                            t.f64(4 * k + 2, "py")?,
                            t.f64(4 * k + 3, "pz")?,
                        ])
                    })
                    .collect::<Result<Vec<_>>>()?;
                WindLawSpec::Table(PressureTableSpec { rows_s_psi: Some(rows), rows_s_pa: None })
            };
            out.push(WindPressureSpec { id: id(&a, 0, "function id")?, name: a.text(1, "title")?, law });
        }
        Ok(out)
    }

    pub(super) fn read_wind_allocations(&mut self) -> Result<Vec<WindAllocationSpec>> {
        let nseg = self.body.segments.len();
        let a = self.cur.values("F.7.a", nseg)?;
        let n = (0..nseg)
            .map(|i| a.int(i, "wind on the segment").map(|v| usize::from(v != 0)))
            .sum::<Result<usize>>()?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let b = self.cur.card("F.7.b")?;
            let signed = b.int(0, "contact segment")?;
            let k = signed.unsigned_abs() as usize;
            let pseg = count(&b, 2, "wind plane segment")?;
            if pseg != self.ground {
                return Err(refuse(
                    &b,
                    2,
                    "wind plane segment",
                    format!("segment {pseg}: a wind plane not fixed in the ground ({})", self.ground),
                ));
            }
            let plane = id(&b, 3, "wind plane")?;
            self.own(&b, 2, plane, PlaneOwner::Ground)?;
            b.zero(5, "drag coefficient function", "a drag-coefficient function (not imported)")?;
            let nblock = count(&b, 6, "blocking")?;
            let path = format!("wind.allocations[{}].", out.len());
            let mut blockers = Vec::with_capacity(nblock);
            if nblock > 0 {
                let c = self.cur.values("F.7.c", 2 * nblock)?;
                for j in 0..nblock {
                    let s = count(&c, 2 * j, "blocking segment")?;
                    let blocker = format!("{path}blockers[{j}].");
                    let label = format!("wind on segment {k} blocker {}", j + 1);
                    self.seat_origins.add_shifted(blocker, &Place::of(&c), label, o::F7C, 2 * j);
                    blockers.push(WindBlockerSpec {
                        segment: self.body_name(&c, 2 * j, s)?,
                        ellipsoid: self.ellipsoid(&c, 2 * j + 1, s)?,
                    });
                }
            }
            let segment = self.body_name(&b, 0, k)?;
            self.seat_origins.add(&path, &Place::of(&b), format!("wind on {segment}"), o::F7B);
            out.push(WindAllocationSpec {
                segment,
                ellipsoid: self.ellipsoid(&b, 1, k)?,
                method: if signed < 0 { WindMethod::Grid } else { WindMethod::EntireArea },
                plane,
                pressure: id(&b, 4, "wind function")?,
                drag: None,
                blockers,
            });
        }
        Ok(out)
    }
}
