//! Cards E.1-E.4: the deck's functions (E.1 id and title, E.2 D0-D4, E.3 polynomial coefficients,
//! E.4 tables).

use super::fields::{count, id};
use super::reader::Reader;
use crate::atb::origin::{self as o, Place};
use crate::spec::seat::FormSpec;
use crate::Result;

/// A deck function as read (cards E.1-E.4).
pub(super) struct RawFunction {
    pub(super) id: u32,
    pub(super) name: String,
    pub(super) form: FormSpec,
    pub(super) d4: f64,
}

impl Reader<'_> {
    pub(super) fn read_functions(&mut self) -> Result<Vec<RawFunction>> {
        let mut out: Vec<RawFunction> = Vec::new();
        loop {
            let e1 = self.cur.card("E.1")?;
            let id = id(&e1, 0, "function id")?;
            if id == 999 {
                return Ok(out);
            }
            if out.iter().any(|f| f.id == id) {
                return Err(e1.error(0, "function id", format!("function {id} is defined twice")));
            }
            let e2 = self.cur.card("E.2")?;
            let d = e2.f64s(0, 5, "D0..D4")?;
            e2.zero(3, "D3", "a function option")?;
            let (e2_place, name) = (Place::of(&e2), e1.text(1, "title")?);
            let (form, form_place, form_fields) = if d[1] == 0.0 {
                (FormSpec::Constant(d[2]), e2_place.clone(), o::E2_CONSTANT)
            } else if d[1] > 0.0 {
                e2.zero(2, "D2", "a function option")?;
                let form = FormSpec::Polynomial {
                    coefficients: self.cur.card("E.3")?.f64s(0, 6, "coefficients")?,
                    x_min: d[0],
                    x_max: d[1],
                };
                (form, e2_place.clone(), o::E2_RANGE)
            } else {
                e2.zero(2, "D2", "a function option")?;
                let e4a = self.cur.card("E.4.a")?;
                let n = count(&e4a, 0, "number of points")?;
                let p = self.cur.values("E.4.b", 2 * n)?;
                let points = (0..n)
                    .map(|k| Ok((p.f64(2 * k, "x")?, p.f64(2 * k + 1, "y")?)))
                    .collect::<Result<_>>()?;
                let (place, fields) =
                    if n == 0 { (Place::of(&e4a), o::E4A) } else { (Place::of(&p), o::E4B) };
                (FormSpec::Table(points), place, fields)
            };
            let (path, label) = (format!("functions[{}]", out.len()), format!("function {id} \"{name}\""));
            let origins = &mut self.seat_origins;
            origins.add(format!("{path}."), &Place::of(&e1), &label, o::E1);
            origins.add(format!("{path}.d4"), &e2_place, &label, o::E2_D4);
            origins.add(format!("{path}.form"), &form_place, &label, form_fields);
            out.push(RawFunction { id, name, form, d4: d[4] });
        }
    }
}
