//! Lumped Dynamic C.G. model parameters: the RON spec (US or SI units at the edge) and its
//! validation into the immutable model in SI ([`crate::lumped::model`]).
//!
//! The seed paper (D'Aulerio, NADC; Figure 10/11) models the occupant C.G. relative to the seat as a
//! mass on a spring-damper: `d'' + 2 c w0 d' + w0^2 d = A(t)`, `w0^2 = k/m`, with `d` the compression
//! (C.G. toward the seat pan) and `A` the seat acceleration. Bilinear: slope `k1` up to the bottoming
//! distance `Dbot`, slope `k2` beyond. `k` is identifiable only together with the mass, so every
//! parameter set carries the occupant weight or mass.

use serde::{Deserialize, Serialize};
use std::path::Path;

use crate::lumped::model::{Bottoming, DampingMode, LumpedModel, ModelKind, Spring};
use crate::lumped::spring_spec::SpringSpec;
use crate::units::{INCH, LBF_PER_IN, LB_MASS};
use crate::{Error, Result};

/// A lumped parameter file (RON), e.g. `validation/table2/tower-145lb.ron`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedSpec {
    /// Free-text name of the parameter set.
    #[serde(default)]
    pub name: String,
    /// Where the values come from.
    #[serde(default)]
    pub source: String,
    /// Occupant weight \[lbf\] (give this or `mass_kg`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight_lb: Option<f64>,
    /// Occupant mass \[kg\] (give this or `weight_lb`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// The spring.
    pub spring: SpringSpec,
    /// Damping as a fraction of critical damping [-].
    pub damping_ratio: f64,
    /// How the damping ratio applies to the bilinear phases (default `RatioEachPhase`).
    #[serde(default)]
    pub damping: DampingMode,
}

/// The SI value of whichever of `field_a` (in its unit, times `scale_a`) and `field_b` (SI) is given,
/// that field's name, and the value as written there.
fn one_of(
    src: &str,
    field_a: &str,
    a: Option<f64>,
    field_b: &str,
    b: Option<f64>,
    scale_a: f64,
) -> Result<(f64, String, f64)> {
    match (a, b) {
        (Some(v), None) => Ok((v * scale_a, field_a.to_string(), v)),
        (None, Some(v)) => Ok((v, field_b.to_string(), v)),
        (Some(_), Some(_)) => {
            Err(Error::invalid(src, field_a, format!("give either `{field_a}` or `{field_b}`, not both")))
        }
        (None, None) => {
            Err(Error::invalid(src, field_b, format!("missing: give `{field_a}` or `{field_b}`")))
        }
    }
}

/// `si` if finite and > 0, else an error quoting `written` (the value as the file gives it) in the
/// unit `field` names.
fn positive(src: &str, field: &str, si: f64, written: f64) -> Result<f64> {
    if si.is_finite() && si > 0.0 {
        Ok(si)
    } else {
        let v = crate::units::as_written(field, written);
        Err(Error::invalid(src, field, format!("must be a finite number > 0, got {v}")))
    }
}

impl LumpedModel {
    /// Build and validate a model directly from SI values; `src` names the origin in errors.
    pub fn new(
        src: &str,
        mass_kg: f64,
        spring: Spring,
        damping_ratio: f64,
        damping: DampingMode,
    ) -> Result<Self> {
        positive(src, "mass_kg", mass_kg, mass_kg)?;
        match spring {
            Spring { k1: k, bottoming: None } => {
                positive(src, "k_N_per_m", k, k)?;
            }
            Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                positive(src, "k1_N_per_m", k1, k1)?;
                positive(src, "k2_N_per_m", k2, k2)?;
                positive(src, "dbot_m", dbot, dbot)?;
            }
        }
        if !(damping_ratio.is_finite() && damping_ratio >= 0.0) {
            return Err(Error::invalid(
                src,
                "damping_ratio",
                format!("must be a finite number >= 0, got {damping_ratio}"),
            ));
        }
        let model = LumpedModel { mass_kg, spring, damping_ratio, damping };
        // Finite, positive values can still overflow or underflow the solver's coefficients (a mass
        // of 1e-320 kg makes k/m infinite): check the coefficients the solver will use.
        let ph = crate::lumped::model::Phases::of(&model);
        let phases = std::iter::once((ph.p1, 0.0)).chain(ph.p2);
        for (i, (osc, offset)) in phases.enumerate() {
            let k = if i == 0 { "k1_N_per_m" } else { "k2_N_per_m" };
            let field = if matches!(spring, Spring { bottoming: None, .. }) { "k_N_per_m" } else { k };
            if !(osc.w2.is_finite() && osc.w2 > 0.0) {
                return Err(Error::invalid(
                    src,
                    field,
                    format!(
                        "stiffness / mass = {:e} 1/s^2 is out of range with mass {mass_kg:e} kg (must be finite and > 0)",
                        osc.w2
                    ),
                ));
            }
            if !osc.c.is_finite() {
                return Err(Error::invalid(
                    src,
                    "damping_ratio",
                    format!(
                        "{damping_ratio:e} gives a damping rate 2 c w0 = {:e} 1/s (must be finite)",
                        osc.c
                    ),
                ));
            }
            if !offset.is_finite() {
                return Err(Error::invalid(
                    src,
                    "dbot_m",
                    format!("the bottomed phase's offset (k2 - k1) dbot / m = {offset:e} m/s^2 overflows"),
                ));
            }
        }
        Ok(model)
    }

    /// Validate a parsed spec; `src` names the file in errors.
    pub fn from_spec(src: &str, spec: &LumpedSpec) -> Result<Self> {
        let (mass, mfield, mw) = one_of(src, "weight_lb", spec.weight_lb, "mass_kg", spec.mass_kg, LB_MASS)?;
        positive(src, &mfield, mass, mw)?;
        let s = &spec.spring;
        let own = SpringSpec::fields(s.kind);
        if let Some((field, _)) = s.given().into_iter().find(|(f, _)| !own.contains(f)) {
            return Err(Error::invalid(
                src,
                format!("spring.{field}"),
                format!("not a field of a {} spring (its fields: {})", s.kind.name(), own.join(", ")),
            ));
        }
        let spring = match s.kind {
            ModelKind::Linear => {
                let (k, f, kw) = one_of(
                    src,
                    "spring.k_lb_per_in",
                    s.k_lb_per_in,
                    "spring.k_N_per_m",
                    s.k_n_per_m,
                    LBF_PER_IN,
                )?;
                Spring::linear(positive(src, &f, k, kw)?)
            }
            ModelKind::Bilinear => {
                let (k1, f1, w1) = one_of(
                    src,
                    "spring.k1_lb_per_in",
                    s.k1_lb_per_in,
                    "spring.k1_N_per_m",
                    s.k1_n_per_m,
                    LBF_PER_IN,
                )?;
                let (k2, f2, w2) = one_of(
                    src,
                    "spring.k2_lb_per_in",
                    s.k2_lb_per_in,
                    "spring.k2_N_per_m",
                    s.k2_n_per_m,
                    LBF_PER_IN,
                )?;
                let (d, f3, w3) = one_of(src, "spring.dbot_in", s.dbot_in, "spring.dbot_m", s.dbot_m, INCH)?;
                Spring::bilinear(
                    positive(src, &f1, k1, w1)?,
                    positive(src, &f2, k2, w2)?,
                    positive(src, &f3, d, w3)?,
                )
            }
        };
        LumpedModel::new(src, mass, spring, spec.damping_ratio, spec.damping)
    }

    /// Parse and validate RON text; `src` names the file in errors (with line and column).
    pub fn from_ron_str(src: &str, text: &str) -> Result<Self> {
        let spec: LumpedSpec = crate::io::ron::parse_ron(src, text)?;
        LumpedModel::from_spec(src, &spec)
    }

    /// Load and validate a RON parameter file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = crate::io::input::read_text(path)?;
        LumpedModel::from_ron_str(&path.display().to_string(), &text)
    }

    /// The spec (SI fields) of this model, for writing a parameter file.
    pub fn to_spec(&self, name: &str, source: &str) -> LumpedSpec {
        let spring = match self.spring {
            Spring { k1: k, bottoming: None } => {
                SpringSpec { k_n_per_m: Some(k), ..SpringSpec::empty(ModelKind::Linear) }
            }
            Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => SpringSpec {
                k1_n_per_m: Some(k1),
                k2_n_per_m: Some(k2),
                dbot_m: Some(dbot),
                ..SpringSpec::empty(ModelKind::Bilinear)
            },
        };
        LumpedSpec {
            name: name.into(),
            source: source.into(),
            weight_lb: None,
            mass_kg: Some(self.mass_kg),
            spring,
            damping_ratio: self.damping_ratio,
            damping: self.damping,
        }
    }

    /// Natural frequency of the first (pre-bottoming) phase [rad/s].
    pub fn omega1(&self) -> f64 {
        match self.spring {
            Spring { k1: k, bottoming: None } => (k / self.mass_kg).sqrt(),
            Spring { k1, bottoming: Some(_) } => (k1 / self.mass_kg).sqrt(),
        }
    }
}
