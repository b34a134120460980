//! Elastic energies of the conservative parts of the force laws, for the energy balance.
//!
//! Only position-dependent parts store energy: the loading function `F1` of a contact or belt law
//! (exactly the stored energy when the law is elastic: rate-dependent with `F1` only, or hysteretic
//! with `R = 1`), and the angular springs of joints (exactly the stored energy while the stop
//! dissipation `epsilon` is 0). Dissipative laws make the balance an upper bound, not a constant.
//! ATB joint-torque functions (tabulated flexure, [`crate::forces::joint_function`]) are not
//! conservative and store nothing here: with them the balance is neither constant nor a bound.

use crate::forces::contact::ForceLaw;
use crate::forces::joint::{AngularSpring, ElasticLaw, JointTorque, ResistanceLaw};

/// Area under the law's loading function from 0 to deflection `d` [J, or N times unit of `d`].
#[inline]
pub fn law_energy(law: &ForceLaw, d: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    match law {
        ForceLaw::RateDependent { f1, .. } => f1.energy(d),
        ForceLaw::Hysteretic { loading, .. } => loading.energy(d),
    }
}

#[inline]
fn poly_energy(c: &[f64; 3], u: f64) -> f64 {
    u * u * (c[0] / 2.0 + u * (c[1] / 3.0 + u * c[2] / 4.0))
}

/// Energy \[J\] stored in an angular spring at `angle` \[rad\] (loading branch of the stop).
#[inline]
fn spring_energy(s: &AngularSpring, angle: f64) -> f64 {
    let u = angle.abs();
    let e = u - s.stop_angle;
    poly_energy(&s.spring, u) + if e > 0.0 { poly_energy(&s.stop, e) } else { 0.0 }
}

/// Energy \[J\] stored in a joint's springs at the angles reported in `t`.
#[inline]
pub fn joint_energy(r: &ResistanceLaw, t: &JointTorque) -> f64 {
    match &r.kind {
        ElasticLaw::Ball { flexure, torsion } => {
            spring_energy(flexure, t.flexure) + spring_energy(torsion, t.torsion)
        }
        // the tabulated flexure has no potential (not a gradient field): left out
        ElasticLaw::BallTable { torsion, .. } => spring_energy(torsion, t.torsion),
        ElasticLaw::PinTable { .. } => 0.0,
        ElasticLaw::Pin { spring, .. } => spring_energy(spring, t.flexure),
    }
}
