//! The validation context: the file name and the helpers that build its errors, pick a value given
//! in deck units or SI (converting to SI), and check finiteness, signs and rotations.

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::spec::common::V3;
use crate::units::DEG;
use crate::{Error, Result};

/// Something a unit factor can scale and whose finiteness can be checked.
pub(super) trait Scalable: Copy {
    fn scaled(self, k: f64) -> Self;
    fn finite(&self) -> bool;
}

impl Scalable for f64 {
    fn scaled(self, k: f64) -> Self {
        self * k
    }
    fn finite(&self) -> bool {
        self.is_finite()
    }
}

impl Scalable for V3 {
    fn scaled(self, k: f64) -> Self {
        self.map(|x| x * k)
    }
    fn finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

impl Scalable for [V3; 3] {
    fn scaled(self, k: f64) -> Self {
        self.map(|v| v.scaled(k))
    }
    fn finite(&self) -> bool {
        self.iter().all(Scalable::finite)
    }
}

/// A value picked from a deck-unit / SI pair: the SI value, the field it came from and the value as
/// written there (in the field's unit, for messages).
pub(super) struct Picked<T> {
    pub(super) si: T,
    pub(super) field: String,
    pub(super) written: T,
}

impl Picked<f64> {
    /// The value as the user wrote it, with its field's unit (`-1000 lb/in`).
    pub(super) fn as_written(&self) -> String {
        crate::units::as_written(&self.field, self.written)
    }
}

impl Picked<V3> {
    /// Component `i` as the user wrote it, with its field's unit.
    pub(super) fn component_as_written(&self, i: usize) -> String {
        crate::units::as_written(&self.field, self.written[i])
    }

    /// An error naming the field (in `ctx`'s file) when a component's magnitude exceeds `max` (SI),
    /// quoting the value as written and the `limits` constant `bound` with its reason `why`.
    pub(super) fn within(&self, ctx: &Ctx, max: f64, unit: &str, bound: &str, why: &str) -> Result<()> {
        match (0..3).find(|&i| !(self.si[i].abs() <= max)) {
            Some(i) => Err(ctx.err(
                &self.field,
                format!("{} is beyond {max} {unit} (limits::{bound}): {why}", self.component_as_written(i)),
            )),
            None => Ok(()),
        }
    }
}

/// Validation context: the file name and helpers that build errors for it.
pub(super) struct Ctx<'a> {
    pub(super) file: &'a str,
}

impl Ctx<'_> {
    pub(super) fn err(&self, field: impl Into<String>, msg: impl Into<String>) -> Error {
        Error::invalid(self.file, field, msg)
    }

    /// Exactly one of `(us_name, us)` (deck units, multiplied by `k`) and `(si_name, si)` must be given, finite.
    pub(super) fn pick<T: Scalable>(
        &self,
        path: &str,
        us: (&str, Option<T>),
        k: f64,
        si: (&str, Option<T>),
    ) -> Result<Picked<T>> {
        let (field, value, written) =
            match (us.1, si.1) {
                (Some(v), None) => (us.0, v.scaled(k), v),
                (None, Some(v)) => (si.0, v, v),
                (Some(_), Some(_)) => {
                    return Err(self
                        .err(format!("{path}{}", us.0), format!("give `{}` or `{}`, not both", us.0, si.0)))
                }
                (None, None) => {
                    return Err(self
                        .err(format!("{path}{}", si.0), format!("missing: give `{}` or `{}`", us.0, si.0)))
                }
            };
        let field = format!("{path}{field}");
        if !value.finite() {
            return Err(self.err(field, "must be finite"));
        }
        Ok(Picked { si: value, field, written })
    }

    /// Like [`Self::pick`] with a default of zero when neither is given.
    pub(super) fn pick_or_zero(
        &self,
        path: &str,
        us: (&str, Option<f64>),
        k: f64,
        si: (&str, Option<f64>),
    ) -> Result<Picked<f64>> {
        if us.1.is_none() && si.1.is_none() {
            return Ok(Picked { si: 0.0, field: format!("{path}{}", si.0), written: 0.0 });
        }
        self.pick(path, us, k, si)
    }

    pub(super) fn non_negative(&self, p: Picked<f64>) -> Result<f64> {
        if p.si < 0.0 {
            return Err(self.err(&p.field, format!("must be >= 0, got {}", p.as_written())));
        }
        Ok(p.si)
    }

    pub(super) fn finite(&self, field: impl Into<String>, v: &[f64]) -> Result<()> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(self.err(field, "must be finite"))
        }
    }

    pub(super) fn rotation(&self, field: &str, ypr_deg: V3) -> Result<Rotation3<f64>> {
        self.finite(field, &ypr_deg)?;
        let r = Rotation3::from_euler_angles(ypr_deg[2] * DEG, ypr_deg[1] * DEG, ypr_deg[0] * DEG);
        let m = r.matrix();
        if (m.transpose() * m - Matrix3::identity()).norm() > 1e-9 || m.determinant() < 0.0 {
            return Err(self.err(field, "does not give an orthonormal right-handed rotation"));
        }
        Ok(r)
    }
}

pub(super) fn vec3(v: V3) -> Vector3<f64> {
    Vector3::from(v)
}
