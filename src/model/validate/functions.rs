//! The seat's functions of one variable (ATB cards E.1-E.4: constant, polynomial, table) with their
//! units converted to SI, and the function-id lookup that contacts (their force laws) and belts use.

use std::collections::HashMap;

use super::ctx::Ctx;
use crate::forces::function::ForceFunction;
use crate::model::body::{Function, Quantity};
use crate::spec::seat::{ContactLaw, FormSpec, FunctionSpec, LawSpec, UnitSpec};
use crate::units::{INCH, LBF};
use crate::Result;

fn quantity(u: UnitSpec) -> (Quantity, f64) {
    match u {
        UnitSpec::In => (Quantity::Length, INCH),
        UnitSpec::M => (Quantity::Length, 1.0),
        UnitSpec::Lb => (Quantity::Force, LBF),
        UnitSpec::N => (Quantity::Force, 1.0),
        UnitSpec::InPerS => (Quantity::Speed, INCH),
        UnitSpec::MPerS => (Quantity::Speed, 1.0),
        UnitSpec::Strain => (Quantity::Strain, 1.0),
        UnitSpec::Dimensionless => (Quantity::Dimensionless, 1.0),
    }
}

pub(super) fn function(ctx: &Ctx, i: usize, f: &FunctionSpec) -> Result<Function> {
    let path = format!("functions[{i}].form");
    let (x, sx) = quantity(f.x_unit);
    let (y, sy) = quantity(f.y_unit);
    let form = match &f.form {
        FormSpec::Constant(c) => {
            ctx.finite(&path, &[*c])?;
            ForceFunction::constant(c * sy).map_err(|e| ctx.err(&path, e.to_string()))?
        }
        FormSpec::Polynomial { coefficients, x_min, x_max } => {
            ctx.finite(&path, coefficients)?;
            ctx.finite(&path, &[*x_min, *x_max])?;
            if coefficients.is_empty() || coefficients.len() > 6 {
                return Err(ctx.err(&path, format!("1 to 6 coefficients, got {}", coefficients.len())));
            }
            if x_min >= x_max {
                return Err(ctx.err(&path, format!("x_min {x_min} must be < x_max {x_max}")));
            }
            let mut c = [0.0; 6];
            for (k, a) in coefficients.iter().enumerate() {
                c[k] = a * sy / sx.powi(k as i32);
            }
            ForceFunction::polynomial(c, x_min * sx, x_max * sx).map_err(|e| ctx.err(&path, e.to_string()))?
        }
        FormSpec::Table(points) => {
            if points.len() < 2 {
                return Err(ctx.err(
                    &path,
                    format!(
                        "function {} `{}`: a table needs at least 2 points, got {}",
                        f.id,
                        f.name,
                        points.len()
                    ),
                ));
            }
            for (k, w) in points.windows(2).enumerate() {
                if w[1].0 <= w[0].0 {
                    return Err(ctx.err(
                        &path,
                        format!("x must increase strictly: point {} x = {} after {}", k + 1, w[1].0, w[0].0),
                    ));
                }
            }
            ctx.finite(&path, &points.iter().flat_map(|p| [p.0, p.1]).collect::<Vec<_>>())?;
            let si: Vec<(f64, f64)> = points.iter().map(|(a, b)| (a * sx, b * sy)).collect();
            ForceFunction::table(&si).map_err(|e| ctx.err(&path, e.to_string()))?
        }
    };
    ctx.finite(format!("functions[{i}].d4"), &[f.d4])?;
    Ok(Function { id: f.id, name: f.name.clone(), x, y, form, d4: f.d4 })
}

/// Function-id lookup for a seat.
pub(super) struct Funcs<'a> {
    pub(super) ctx: &'a Ctx<'a>,
    pub(super) ids: HashMap<u32, usize>,
}

impl Funcs<'_> {
    pub(super) fn get(&self, field: &str, id: u32) -> Result<usize> {
        self.ids.get(&id).copied().ok_or_else(|| self.ctx.err(field, format!("no function with id {id}")))
    }
    pub(super) fn opt(&self, field: &str, id: Option<u32>) -> Result<Option<usize>> {
        id.map(|id| self.get(field, id)).transpose()
    }
    pub(super) fn law(&self, path: &str, l: &LawSpec) -> Result<ContactLaw<usize>> {
        let f = |name: &str| format!("{path}law.{name}");
        Ok(match l {
            LawSpec::Classic { force, spike, r, g } => ContactLaw::Classic {
                force: self.get(&f("force"), *force)?,
                spike: self.opt(&f("spike"), *spike)?,
                r: self.opt(&f("r"), *r)?,
                g: self.opt(&f("g"), *g)?,
            },
            LawSpec::RateDependent { f1, f2, f3, f4 } => ContactLaw::RateDependent {
                f1: self.get(&f("f1"), *f1)?,
                f2: self.get(&f("f2"), *f2)?,
                f3: self.get(&f("f3"), *f3)?,
                f4: self.opt(&f("f4"), *f4)?,
            },
        })
    }
}
