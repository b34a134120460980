//! Cards E.7: the joint-torque functions (E.7.a id and title, E.7.b, E.7.c NTHETA and NPHI, the
//! E.7.d rows).

use super::fields::{count, id};
use super::reader::Reader;
use crate::atb::origin::Place;
use crate::spec::occupant::{TorqueFunctionSpec, TorqueRowSpec};
use crate::Result;

/// A joint-torque function (cards E.7) and its cards: E.7.a, E.7.b, E.7.c and the E.7.d rows.
pub(super) struct RawTorqueFunction {
    pub(super) spec: TorqueFunctionSpec,
    pub(super) cards: [Place; 3],
    pub(super) rows: Vec<Place>,
}

impl Reader<'_> {
    pub(super) fn read_torque_functions(&mut self) -> Result<Vec<RawTorqueFunction>> {
        let mut out = Vec::new();
        if self.cur.peek_tag().is_some_and(|t| !t.to_ascii_lowercase().starts_with("e.7")) {
            return Ok(out);
        }
        loop {
            let a = self.cur.card("E.7.a")?;
            let id = id(&a, 0, "function id")?;
            if id == 999 {
                return Ok(out);
            }
            let b = self.cur.card("E.7.b")?;
            for i in 0..5 {
                b.zero(i, "D0..D4", "values ATB V.3 reads as a blank card")?;
            }
            let c = self.cur.card("E.7.c")?;
            let n_theta = c.int(0, "NTHETA")?;
            if !(2..=50).contains(&n_theta.abs()) {
                return Err(c.error(
                    0,
                    "NTHETA",
                    format!("{n_theta}: its magnitude must be 2 to 50 (ATB's limits)"),
                ));
            }
            let n_phi = count(&c, 1, "NPHI")?;
            if n_phi == 0 {
                return Err(c.error(1, "NPHI", "must be >= 1"));
            }
            let n = n_theta.unsigned_abs() as usize;
            let mut rows = Vec::with_capacity(n_phi);
            let mut row_places = Vec::with_capacity(n_phi);
            for i in 0..n_phi {
                let r = self.cur.values("E.7.d", n)?;
                row_places.push(Place::of(&r));
                let (theta0, rest) = (
                    Some(r.f64(0, "theta0")?),
                    Some(r.f64s(1, n - 1, if n_theta > 0 { "torque" } else { "coefficient" })?),
                );
                let (torque_lb_in, polynomial_lb_in_per_rad_n) =
                    if n_theta > 0 { (rest, None) } else { (None, rest) };
                rows.push(TorqueRowSpec {
                    phi_deg: -180.0 + 360.0 * i as f64 / n_phi as f64,
                    dead_band_deg: theta0,
                    dead_band_rad: None,
                    torque_lb_in,
                    torque_n_m: None,
                    polynomial_lb_in_per_rad_n,
                    polynomial_n_m_per_rad_n: None,
                });
            }
            let spec = TorqueFunctionSpec {
                id,
                name: a.text(1, "title")?,
                d: [0.0; 5],
                n_theta: n_theta as i32,
                n_phi,
                rows,
            };
            out.push(RawTorqueFunction {
                spec,
                cards: [Place::of(&a), Place::of(&b), Place::of(&c)],
                rows: row_places,
            });
        }
    }
}
