//! ATB joint resistance torques (cards B.4 / B.5), computed from the true relative rotation.
//!
//! ## Frames and angles
//! Each joint has a frame fixed in the parent (`parent`, world orientation of the parent's joint
//! frame) and one fixed in the child (`child`). They coincide in the neutral posture (the initial
//! posture goes into the joint frames). The relative rotation `q = parent^-1 child` (child relative
//! to parent, expressed in the parent joint frame) is decomposed swing-twist about the joint z axis,
//! which should be laid along the child segment:
//! * **flexure** `theta` in `[0, pi]`: the angle between the parent's z axis and the child's z axis
//!   (ATB's flexure angle; the bending direction is ATB's azimuth). `theta = 2 atan2(sqrt(x^2+y^2),
//!   sqrt(w^2+z^2))` for `q = (w, x, y, z)`;
//! * **azimuth** `phi` in `[-pi, pi]`: `atan2(y, x)` of the child's z axis in the parent joint frame,
//!   `phi = atan2(y z - w x, x z + w y)` (0 where the bending direction is undefined, `theta = 0, pi`);
//!   only ATB joint-torque functions use it;
//! * **torsion** `psi` in `[-pi, pi]`: the twist about the child's z axis, `psi = 2 atan2(z, w)`.
//! * **pin** joints use one angle, the twist of `q` about the pin axis `a` (parent joint frame),
//!   `2 atan2(v . a, w)`.
//!
//! These angles do not depend on the path taken (unlike integrated spherical-joint coordinates).
//! The torque of an angular spring `T(angle)` is applied along the **exact gradient** of the angle
//! with respect to a small rotation of the child (`grad theta` = bending axis, unit vector along
//! `z_parent x z_child`; `grad psi = (w^2 a + w (v x a) + (v.a) v) / (w^2 + (v.a)^2)`), so the
//! springs are conservative: `torque = -T(theta) grad theta - T(psi) grad psi`.
//!
//! ## Spring law ([`AngularSpring`])
//! For an angle `phi` (flexure, torsion or pin), with `u = |phi|` and `e = u - phi_stop`:
//! `T = sign(phi) [c1 u + c2 u^2 + c3 u^3 + (e > 0) f_unload (k1 e + k2 e^2 + k3 e^3)]`, restoring.
//! `f_unload = 1` while loading (`|phi|` growing or still) and `1 - epsilon` while unloading
//! (`|phi|` shrinking), so a fraction `epsilon` (the energy-dissipation coefficient) of the
//! stop's loading energy is dissipated on each excursion past the stop.
//!
//! **Reading of the ATB card B.4** ([`AngularSpring::from_atb`]): the linear coefficient acts at all
//! angles; the quadratic and cubic coefficients act on the angle past the joint stop. This was NOT
//! read in the ATB solver (the source at hand did not show the torque routine); it is inferred from
//! the data: GEBOD's lumbar card "0 / 10 / 0 / 0.70 / 20 deg" read as a quadratic from zero would
//! resist 4000 lbf in (450 N m) at the 20 deg stop, and Hybrid II hips "7.5 / 75 / 75 / 0 / 77" would
//! give 4.4e5 lbf in at the stop: neither is a human or dummy joint. The SI constructor
//! [`AngularSpring::new`] takes both polynomials, so either reading can be built. A negative first
//! flexure value (ATB "use joint-torque function N", cards E.7) replaces the whole flexure card by a
//! table of the flexure angle and azimuth: [`ElasticLaw::BallTable`] with a
//! [`FlexureFunction`] (module [`crate::forces::joint_function`]; its
//! torque is not conservative and stores no energy); on a pin joint, [`ElasticLaw::PinTable`]. [`AngularSpring::from_atb`] refuses such a value.
//!
//! ## Damping ([`JointDamping`], card B.5)
//! Viscous `-c_v w_rel` and Coulomb `-T_c min(|w_rel| / w_full, 1) w_rel / |w_rel|` (linear ramp to
//! the full-friction angular velocity `w_full`, ATB's B.5 field, 30 deg/s in the GEBOD decks; the
//! ramp removes the discontinuity at zero velocity). `w_rel = w_child - w_parent`; for a pin joint only
//! its component along the pin axis.
//!
//! ## Output
//! [`ResistanceLaw::torque`] returns the torque **on the child, in world frame** [N m]; apply the
//! opposite torque to the parent.

use nalgebra::{Matrix3, Unit, UnitQuaternion, Vector3};

use crate::forces::joint_function::FlexureFunction;
use crate::units::{DEG, LBF_IN};
use crate::{Error, Result};

const SRC: &str = "joint";

/// A one-angle spring with joint stop and stop energy dissipation; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngularSpring {
    /// `[c1, c2, c3]`: spring coefficients from zero angle [N m/rad, N m/rad^2, N m/rad^3].
    pub spring: [f64; 3],
    /// Joint stop angle `phi_stop` \[rad\], `>= 0`.
    pub stop_angle: f64,
    /// `[k1, k2, k3]`: stop coefficients on the angle past the stop [N m/rad, N m/rad^2, N m/rad^3].
    pub stop: [f64; 3],
    /// Energy-dissipation coefficient `epsilon` in `[0, 1]`: fraction of the stop's loading energy
    /// dissipated (the stop torque is multiplied by `1 - epsilon` while unloading).
    pub dissipation: f64,
}

fn cubic_abs(c: &[f64; 3], u: f64) -> f64 {
    u * (c[0] + u * (c[1] + u * c[2]))
}

impl AngularSpring {
    /// A spring from SI coefficients. Errors for non-finite values, a negative stop angle, a
    /// dissipation coefficient outside `[0, 1]`, or coefficients that make the spring or the stop
    /// torque negative anywhere in `[0, pi]` (e.g. a negative linear stiffness).
    pub fn new(spring: [f64; 3], stop_angle: f64, stop: [f64; 3], dissipation: f64) -> Result<Self> {
        for (name, c) in [("spring", &spring), ("stop", &stop)] {
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(SRC, format!("{name}[{k}]"), "coefficient is not finite"));
            }
            if c[0] < 0.0 {
                return Err(Error::invalid(
                    SRC,
                    format!("{name}[0]"),
                    format!("negative stiffness {} N m/rad", c[0]),
                ));
            }
            // Restoring everywhere on [0, pi]: sample the polynomial.
            if let Some(i) = (1..=180).find(|i| cubic_abs(c, *i as f64 * DEG) < 0.0) {
                return Err(Error::invalid(SRC, name, format!("torque becomes negative at {i} deg")));
            }
        }
        if !(stop_angle.is_finite() && stop_angle >= 0.0) {
            return Err(Error::invalid(
                SRC,
                "stop_angle",
                format!("stop angle {stop_angle} rad must be >= 0"),
            ));
        }
        if !(0.0..=1.0).contains(&dissipation) {
            return Err(Error::invalid(
                SRC,
                "dissipation",
                format!("dissipation {dissipation} must lie in [0, 1]"),
            ));
        }
        Ok(Self { spring, stop_angle, stop, dissipation })
    }

    /// A linear spring `T = k phi` [N m/rad], no stop.
    pub fn linear(k: f64) -> Result<Self> {
        Self::new([k, 0.0, 0.0], f64::MAX, [0.0; 3], 0.0)
    }

    /// From an ATB B.4 card in its own units: `linear` [lbf in/deg], `quadratic` [lbf in/deg^2] and
    /// `cubic` [lbf in/deg^3] (the last two acting past the stop; see the module documentation),
    /// `dissipation` [-] and `stop_deg` \[deg\]. Errors for a negative `linear` (an E.7 function
    /// reference: build an [`ElasticLaw::BallTable`] instead) and as [`new`](Self::new).
    pub fn from_atb(
        linear: f64,
        quadratic: f64,
        cubic: f64,
        dissipation: f64,
        stop_deg: f64,
    ) -> Result<Self> {
        if linear < 0.0 {
            return Err(Error::invalid(
                SRC,
                "linear",
                format!(
                    "negative value {linear} selects ATB joint-torque function {} (cards E.7), a table, not a spring: use a tabulated flexure (ElasticLaw::BallTable)",
                    -linear
                ),
            ));
        }
        Self::new(
            [linear * LBF_IN / DEG, 0.0, 0.0],
            stop_deg * DEG,
            [0.0, quadratic * LBF_IN / (DEG * DEG), cubic * LBF_IN / (DEG * DEG * DEG)],
            dissipation,
        )
    }

    /// Restoring torque magnitude with the sign of `angle` [N m] at `angle` \[rad\] moving at `rate`
    /// [rad/s] (sign of `rate` relative to `angle` tells loading from unloading). The torque on the
    /// child is `-torque(angle, rate)` along the angle's gradient.
    #[inline]
    pub fn torque(&self, angle: f64, rate: f64) -> f64 {
        let u = angle.abs();
        let mut t = cubic_abs(&self.spring, u);
        let e = u - self.stop_angle;
        if e > 0.0 {
            let unloading = angle * rate < 0.0;
            let f = if unloading { 1.0 - self.dissipation } else { 1.0 };
            t += f * cubic_abs(&self.stop, e);
        }
        t.copysign(angle)
    }
}

/// Viscous and Coulomb joint damping (card B.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDamping {
    /// Viscous coefficient `c_v` [N m s/rad], `>= 0`.
    pub viscous: f64,
    /// Coulomb friction torque `T_c` [N m], `>= 0`.
    pub coulomb: f64,
    /// Relative angular speed at which the full Coulomb torque is reached [rad/s], `> 0`.
    pub full_rate: f64,
}

impl JointDamping {
    /// SI damping. Errors for negative coefficients or a non-positive `full_rate`.
    pub fn new(viscous: f64, coulomb: f64, full_rate: f64) -> Result<Self> {
        if !(viscous.is_finite() && viscous >= 0.0) {
            return Err(Error::invalid(
                SRC,
                "viscous",
                format!("viscous coefficient {viscous} N m s/rad must be >= 0"),
            ));
        }
        if !(coulomb.is_finite() && coulomb >= 0.0) {
            return Err(Error::invalid(SRC, "coulomb", format!("Coulomb torque {coulomb} N m must be >= 0")));
        }
        if !(full_rate.is_finite() && full_rate > 0.0) {
            return Err(Error::invalid(
                SRC,
                "full_rate",
                format!("full-friction rate {full_rate} rad/s must be > 0"),
            ));
        }
        Ok(Self { viscous, coulomb, full_rate })
    }

    /// From ATB B.5 units: `viscous` [lbf in s/deg], `coulomb` [lbf in], `full_rate_deg_s` [deg/s].
    pub fn from_atb(viscous: f64, coulomb: f64, full_rate_deg_s: f64) -> Result<Self> {
        Self::new(viscous * LBF_IN / DEG, coulomb * LBF_IN, full_rate_deg_s * DEG)
    }

    /// Damping torque on the child [N m] for relative angular velocity `w_rel` [rad/s] (same frame).
    #[inline]
    pub fn torque(&self, w_rel: &Vector3<f64>) -> Vector3<f64> {
        let speed = w_rel.norm();
        let mut t = -self.viscous * w_rel;
        if speed > 0.0 {
            t -= (self.coulomb * (speed / self.full_rate).min(1.0) / speed) * w_rel;
        }
        t
    }
}

/// The elastic part of a joint.
#[derive(Debug, Clone, PartialEq)]
pub enum ElasticLaw {
    /// Ball-and-socket: flexure and torsion springs.
    Ball {
        /// Spring on the flexure angle.
        flexure: AngularSpring,
        /// Spring on the torsion angle.
        torsion: AngularSpring,
    },
    /// Ball-and-socket whose flexure torque is an ATB joint-torque function (cards E.7) of the
    /// flexure angle and its azimuth, see [`crate::forces::joint_function`]; torsion is a spring.
    BallTable {
        /// Flexure torque magnitude `F(theta, phi)` [N m].
        flexure: FlexureFunction,
        /// Spring on the torsion angle.
        torsion: AngularSpring,
    },
    /// Pin: one spring on the angle about `axis`.
    Pin {
        /// Pin axis, unit vector in the parent joint frame.
        axis: Unit<Vector3<f64>>,
        /// Spring on the pin angle.
        spring: AngularSpring,
    },
    /// Pin whose torque is an ATB joint-torque function (cards E.7) evaluated as ATB does for a pin
    /// ([`FlexureFunction::pin_magnitude`]); restoring, about `axis`; not conservative.
    PinTable {
        /// Pin axis, unit vector in the parent joint frame.
        axis: Unit<Vector3<f64>>,
        /// The function.
        flexure: FlexureFunction,
    },
}

/// A joint's resistance: springs, stops and damping.
#[derive(Debug, Clone, PartialEq)]
pub struct ResistanceLaw {
    /// Springs and stops.
    pub kind: ElasticLaw,
    /// Viscous and Coulomb damping.
    pub damping: JointDamping,
}

/// Poses and velocities of the two joint frames, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointMotion {
    /// Orientation of the parent's joint frame in world.
    pub parent: UnitQuaternion<f64>,
    /// Orientation of the child's joint frame in world.
    pub child: UnitQuaternion<f64>,
    /// Parent angular velocity, world frame [rad/s].
    pub omega_parent: Vector3<f64>,
    /// Child angular velocity, world frame [rad/s].
    pub omega_child: Vector3<f64>,
}

/// Joint torque and the angles it came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointTorque {
    /// Torque on the child, world frame [N m]; the parent gets `-torque_on_child`.
    pub torque_on_child: Vector3<f64>,
    /// Flexure angle \[rad\] in `[0, pi]` (ball joints), or the pin angle \[rad\] in `[-pi, pi]`.
    pub flexure: f64,
    /// Azimuth of the flexure \[rad\] in `[-pi, pi]` (ball joints; 0 for pins and where undefined).
    pub azimuth: f64,
    /// Torsion angle \[rad\] in `[-pi, pi]` (ball joints; 0 for pins).
    pub torsion: f64,
}

/// Twist angle of `q` (with `q.w >= 0`) about unit axis `a` and its gradient with respect to a small
/// rotation applied on the left (in the frame `q` maps into).
#[inline]
fn twist(w: f64, v: &Vector3<f64>, a: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let p = v.dot(a);
    let den = w * w + p * p;
    if den < 1e-24 {
        // Half-turn about an axis perpendicular to `a`: twist undefined; no torsion torque.
        return (0.0, Vector3::zeros());
    }
    (2.0 * p.atan2(w), (w * w * a + w * v.cross(a) + p * v) / den)
}

impl ResistanceLaw {
    /// Resistance torque for the given joint-frame motion; see the module documentation. No
    /// allocation.
    pub fn torque(&self, m: &JointMotion) -> JointTorque {
        self.torque_with(m, |d, w| d.torque(w))
    }

    /// As [`torque`](Self::torque), with the viscous part taken implicitly: backward Euler on the
    /// pair's relative rotation, `(1 + c dt K) tau_v = -c w_rel`, where `k_inv` = `I_parent^-1 +
    /// I_child^-1` expressed in the parent joint frame [1/(kg m^2)] and `dt` \[s\] the step. Explicit
    /// viscous torques are unstable once `c dt / I > 2` (the light ATB neck between two damped joints
    /// reaches it at dt = 1e-4 s); the implicit form is stable for any step and tends to
    /// [`torque`](Self::torque) as `c dt K -> 0`. The Coulomb part stays explicit (it is bounded).
    pub fn torque_implicit(&self, m: &JointMotion, k_inv: &Matrix3<f64>, dt: f64) -> JointTorque {
        let c = self.damping.viscous;
        let a = Matrix3::identity() + k_inv * (c * dt);
        let lu = a.lu();
        self.torque_with(m, |d, w| {
            let viscous = lu.solve(&(-c * w)).unwrap_or(-c * w);
            let coulomb = JointDamping { viscous: 0.0, ..*d }.torque(w);
            viscous + coulomb
        })
    }

    fn torque_with(
        &self,
        m: &JointMotion,
        damp: impl Fn(&JointDamping, &Vector3<f64>) -> Vector3<f64>,
    ) -> JointTorque {
        let mut q = (m.parent.inverse() * m.child).into_inner();
        if q.w < 0.0 {
            q = -q;
        }
        let (w, v) = (q.w, q.vector().into_owned());
        let w_rel = m.parent.inverse_transform_vector(&(m.omega_child - m.omega_parent));
        let (tau, flexure, azimuth, torsion, w_damped) = match &self.kind {
            ElasticLaw::Ball { flexure, torsion } => {
                let (tau, theta, phi, psi) =
                    ball(w, &v, &w_rel, torsion, |theta, _, rate| flexure.torque(theta, rate));
                (tau, theta, phi, psi, w_rel)
            }
            ElasticLaw::BallTable { flexure, torsion } => {
                let (tau, theta, phi, psi) =
                    ball(w, &v, &w_rel, torsion, |theta, phi, _| flexure.magnitude(theta, phi));
                (tau, theta, phi, psi, w_rel)
            }
            ElasticLaw::Pin { axis, spring } => {
                let (alpha, grad) = twist(w, &v, axis);
                let tau = -spring.torque(alpha, grad.dot(&w_rel)) * grad;
                (tau, alpha, 0.0, 0.0, axis.dot(&w_rel) * axis.into_inner())
            }
            ElasticLaw::PinTable { axis, flexure } => {
                let (alpha, grad) = twist(w, &v, axis);
                let tau = -alpha.signum() * flexure.pin_magnitude(alpha) * grad;
                (tau, alpha, 0.0, 0.0, axis.dot(&w_rel) * axis.into_inner())
            }
        };
        let tau = tau + damp(&self.damping, &w_damped);
        JointTorque { torque_on_child: m.parent.transform_vector(&tau), flexure, azimuth, torsion }
    }
}

/// Elastic torque of a ball joint on the child, parent joint frame [N m], for the relative rotation
/// `q = (w, v)` (`w >= 0`) and relative angular velocity `w_rel` (parent joint frame): torsion spring
/// along the gradient of the twist, flexure magnitude `flexure(theta, phi, theta rate)` [N m] along
/// minus the bending axis (unit `z_parent x z_child`). Returns the torque, `theta`, `phi` and `psi`
/// [rad]; no flexure torque where the bending axis is undefined (`theta = 0` or `pi`).
#[inline]
fn ball(
    w: f64,
    v: &Vector3<f64>,
    w_rel: &Vector3<f64>,
    torsion: &AngularSpring,
    flexure: impl Fn(f64, f64, f64) -> f64,
) -> (Vector3<f64>, f64, f64, f64) {
    let (psi, grad_psi) = twist(w, v, &Vector3::z());
    let (s, n) = ((v.x * v.x + v.y * v.y).sqrt(), (w * w + v.z * v.z).sqrt());
    let theta = 2.0 * s.atan2(n);
    let mut tau = -torsion.torque(psi, grad_psi.dot(w_rel)) * grad_psi;
    let mut phi = 0.0;
    if s * n > 1e-300 {
        // z_child = (2 (x z + w y), 2 (y z - w x), 1 - 2 (x^2 + y^2)); axis = z x z_child / |..|
        let axis = Vector3::new(w * v.x - v.y * v.z, w * v.y + v.x * v.z, 0.0) / (s * n);
        // z_child's horizontal part is (axis.y, -axis.x) sin(theta): its azimuth
        phi = (-axis.x).atan2(axis.y);
        tau -= flexure(theta, phi, axis.dot(w_rel)) * axis;
    }
    (tau, theta, phi, psi)
}
