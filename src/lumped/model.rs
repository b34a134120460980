//! The validated, immutable lumped Dynamic C.G. model in SI (the seed paper's Figure 10/11), and its
//! two linear phases precomputed for the exact solver. Built from a parameter file by
//! [`crate::lumped::params`].
//!
//! `d'' + 2 c w0 d' + w0^2 d = A(t)`, `w0^2 = k/m`, with `d` the compression (C.G. toward the seat
//! pan) and `A` the seat acceleration; bilinear: `k1` up to `Dbot`, `k2` beyond.

use serde::{Deserialize, Serialize};

use crate::lumped::exact::Oscillator;

/// How the damping ratio applies to the two phases of the bilinear spring.
///
/// The paper says only that "the same damping coefficient was used for both phases", and its Table 2
/// gives one `c` as a fraction of critical damping. egress's default, [`DampingMode::RatioEachPhase`],
/// reads that as the same *fraction of critical* in each phase (physical damping `b_i = 2 c sqrt(k_i m)`
/// changes at `Dbot`). [`DampingMode::OneCoefficient`] keeps one physical coefficient
/// `b = 2 c sqrt(k1 m)` for both phases. For the linear model both are identical.
/// Also the `--damping` value on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, clap::ValueEnum)]
pub enum DampingMode {
    /// The damping ratio is a fraction of critical damping of each phase (default).
    #[default]
    #[value(help = "c is the fraction of critical damping of each phase (default)")]
    RatioEachPhase,
    /// One physical damping coefficient `b = 2 c sqrt(k1 m)` [N s/m] for both phases.
    #[value(help = "One physical damping coefficient b = 2 c sqrt(k1 m) for both phases")]
    OneCoefficient,
}

impl DampingMode {
    /// Name used in files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            DampingMode::RatioEachPhase => "RatioEachPhase",
            DampingMode::OneCoefficient => "OneCoefficient",
        }
    }
}

/// Which lumped model is fitted (also the `--model` / `--fit` value on the command line).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// Parameters `[k, zeta]`.
    #[value(help = "Linear spring-damper (k, c)")]
    Linear,
    /// Parameters `[k1, k2, dbot, zeta]`.
    #[value(help = "Bilinear bottoming spring (k1, k2, Dbot, c)")]
    Bilinear,
}

impl ModelKind {
    /// Name in files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Linear => "linear",
            ModelKind::Bilinear => "bilinear",
        }
    }
}

/// Validated spring law in SI: stiffness `k1` [N/m], and for the bilinear spring `k2` [N/m] beyond a
/// bottoming compression `dbot` \[m\]. Which of the two it is, is [`Spring::kind`]: one enum,
/// [`ModelKind`], makes that choice everywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spring {
    /// Stiffness before bottoming (the linear spring's only stiffness) [N/m], > 0.
    pub k1: f64,
    /// The bilinear spring's bottomed phase; `None`: linear.
    pub bottoming: Option<Bottoming>,
}

/// The bottomed phase of a bilinear spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bottoming {
    /// Stiffness after bottoming [N/m], > 0.
    pub k2: f64,
    /// Bottoming distance \[m\], compression from the pre-pulse (t = 0) position, > 0.
    pub dbot: f64,
}

impl Spring {
    /// A linear spring of stiffness `k` [N/m].
    pub const fn linear(k: f64) -> Spring {
        Spring { k1: k, bottoming: None }
    }
    /// A bilinear spring: `k1` [N/m] up to a compression `dbot` \[m\], `k2` [N/m] beyond.
    pub const fn bilinear(k1: f64, k2: f64, dbot: f64) -> Spring {
        Spring { k1, bottoming: Some(Bottoming { k2, dbot }) }
    }
    /// Linear or bilinear.
    pub fn kind(&self) -> ModelKind {
        match self.bottoming {
            None => ModelKind::Linear,
            Some(_) => ModelKind::Bilinear,
        }
    }
}

/// Written as `{"Linear": {"k": ..}}` or `{"Bilinear": {"k1": .., "k2": .., "dbot": ..}}` (the form the
/// reports have always had). By hand, because serde derives that form only for an enum.
impl Serialize for Spring {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStructVariant;
        match self.bottoming {
            None => {
                let mut v = s.serialize_struct_variant("Spring", 0, "Linear", 1)?;
                v.serialize_field("k", &self.k1)?;
                v.end()
            }
            Some(Bottoming { k2, dbot }) => {
                let mut v = s.serialize_struct_variant("Spring", 1, "Bilinear", 3)?;
                v.serialize_field("k1", &self.k1)?;
                v.serialize_field("k2", &k2)?;
                v.serialize_field("dbot", &dbot)?;
                v.end()
            }
        }
    }
}

/// The validated, immutable lumped model in SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LumpedModel {
    /// Occupant mass \[kg\], > 0.
    pub mass_kg: f64,
    /// The spring.
    pub spring: Spring,
    /// Damping ratio, a fraction of critical damping [-], >= 0.
    pub damping_ratio: f64,
    /// How the damping ratio applies to the bilinear phases.
    pub damping: DampingMode,
}

/// The two linear phases of a model, precomputed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Phases {
    /// Pre-bottoming phase (or the only phase of the linear model).
    pub p1: Oscillator,
    /// Bottomed phase, with its constant forcing offset `(w2_2 - w2_1) dbot` [m/s^2].
    pub p2: Option<(Oscillator, f64)>,
    /// Bottoming compression [m] (infinite for the linear model).
    pub dbot: f64,
}

impl Phases {
    pub(crate) fn of(model: &LumpedModel) -> Phases {
        let m = model.mass_kg;
        let z = model.damping_ratio;
        match model.spring {
            Spring { k1: k, bottoming: None } => {
                let w2 = k / m;
                Phases { p1: Oscillator { c: 2.0 * z * w2.sqrt(), w2 }, p2: None, dbot: f64::INFINITY }
            }
            Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                let w21 = k1 / m;
                let w22 = k2 / m;
                let c1 = 2.0 * z * w21.sqrt();
                let c2 = match model.damping {
                    DampingMode::RatioEachPhase => 2.0 * z * w22.sqrt(),
                    DampingMode::OneCoefficient => c1,
                };
                Phases {
                    p1: Oscillator { c: c1, w2: w21 },
                    p2: Some((Oscillator { c: c2, w2: w22 }, (w22 - w21) * dbot)),
                    dbot,
                }
            }
        }
    }

    /// Largest phase natural frequency [rad/s].
    pub(crate) fn w_max(&self) -> f64 {
        let w = self.p1.w2.sqrt();
        self.p2.map_or(w, |(p, _)| w.max(p.w2.sqrt()))
    }
}
