//! The seat file's ATB functions and laws as the engine's: force-deflection functions (scaled),
//! loading/unloading and rate-dependent contact laws, Coulomb friction, and joint springs.

use crate::forces::contact::{ForceLaw, Friction};
use crate::forces::function::ForceFunction;
use crate::forces::joint::AngularSpring;
use crate::model::body::{Function, JointSpring as BodySpring, Seat};
use crate::spec::seat::ContactLaw;
use crate::{Error, Result};

fn force_function(f: &Function, y_scale: f64) -> Result<ForceFunction> {
    if y_scale == 1.0 {
        Ok(f.form.clone())
    } else {
        f.form.rescaled(1.0, y_scale)
    }
}

/// Function `i` of the seat (`seat_src` its name or file) scaled by `y_scale`; an error names the
/// file and the function.
pub(super) fn seat_function(seat: &Seat, seat_src: &str, i: usize, y_scale: f64) -> Result<ForceFunction> {
    let f = &seat.functions[i];
    force_function(f, y_scale)
        .map_err(|e| Error::invalid(seat_src, format!("functions: id {} `{}`", f.id, f.name), e.to_string()))
}

pub(super) fn law(seat: &Seat, seat_src: &str, l: &ContactLaw<usize>, scale: f64) -> Result<ForceLaw> {
    let f = |i: usize, s: f64| seat_function(seat, seat_src, i, s);
    match l {
        ContactLaw::Classic { force, spike, r, g } => ForceLaw::hysteretic_fn(
            f(*force, scale)?,
            spike.map(|i| f(i, scale)).transpose()?,
            r.map(|i| f(i, 1.0)).transpose()?.unwrap_or(ForceFunction::constant(1.0)?),
            g.map(|i| f(i, 1.0)).transpose()?.unwrap_or(ForceFunction::constant(0.0)?),
        ),
        ContactLaw::RateDependent { f1, f2, f3, f4 } => ForceLaw::rate_dependent(
            f(*f1, scale)?,
            Some(f(*f2, scale)?),
            Some(f(*f3, 1.0)?),
            f4.map(|i| f(i, scale)).transpose()?,
        ),
    }
}

pub(super) fn friction(seat: &Seat, fr: Option<usize>) -> Result<Friction> {
    let mu = fr.map_or(0.0, |i| seat.functions[i].form.eval(0.0));
    if let (Some(i), Err(m)) =
        (fr, crate::limits::magnitude(mu, crate::limits::MAX_FRICTION, "", "MAX_FRICTION"))
    {
        let id = seat.functions[i].id;
        return Err(crate::Error::input("friction", format!("function {id}'s coefficient {m}")));
    }
    Friction::atb(mu)
}

pub(super) fn spring(s: &BodySpring) -> Result<AngularSpring> {
    AngularSpring::new(
        [s.linear_n_m_per_rad, 0.0, 0.0],
        s.stop_rad,
        [0.0, s.quadratic_n_m_per_rad2, s.cubic_n_m_per_rad3],
        s.energy_dissipation,
    )
}
