//! A subject's anthropometry (sex, stature, weight and their source) and the population names that
//! give one (`female-5`, `male:245lb:74in`).

use crate::population::ansur;
use crate::population::sex::Sex;
use crate::units::{INCH, LB_MASS};
use crate::{Error, Result};

/// A subject: sex, stature and weight, and where the numbers came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Anthropometry {
    /// Sex.
    pub sex: Sex,
    /// Standing height \[in\].
    pub stature_in: f64,
    /// Body weight \[lbf\] under standard gravity (numerically the mass in lb).
    pub weight_lb: f64,
    /// How the size was given, e.g. "ANSUR II 5th percentile" or "given".
    pub origin: String,
}

impl Anthropometry {
    /// A subject of given size; refuses sizes outside GEBOD's input range for the sex (the range its
    /// regressions are published for). `field` names the input in the error.
    pub fn new(sex: Sex, weight_lb: f64, stature_in: f64, origin: &str, field: &str) -> Result<Self> {
        let ((w_lo, w_hi), (s_lo, s_hi)) = sex.gebod_range();
        if !(weight_lb.is_finite() && (w_lo..=w_hi).contains(&weight_lb)) {
            return Err(Error::input(
                field,
                format!(
                    "weight {weight_lb} lb is outside GEBOD's adult {} range {w_lo}-{w_hi} lb",
                    sex.name()
                ),
            ));
        }
        if !(stature_in.is_finite() && (s_lo..=s_hi).contains(&stature_in)) {
            return Err(Error::input(
                field,
                format!(
                    "stature {stature_in} in is outside GEBOD's adult {} range {s_lo}-{s_hi} in",
                    sex.name()
                ),
            ));
        }
        Ok(Anthropometry { sex, stature_in, weight_lb, origin: origin.into() })
    }

    /// The subject at ANSUR II percentile `p` (1-99) of stature and of weight, each on its own.
    pub fn percentile(sex: Sex, p: f64, field: &str) -> Result<Self> {
        let (stature_in, weight_lb) = ansur::percentile(sex, p, field)?;
        Anthropometry::new(sex, weight_lb, stature_in, &format!("ANSUR II {} percentile", ordinal(p)), field)
    }

    /// A short label: `female 60.0 in 113.1 lb (ANSUR II 5th percentile)`.
    pub fn label(&self) -> String {
        format!("{} {:.1} in {:.1} lb ({})", self.sex.name(), self.stature_in, self.weight_lb, self.origin)
    }
}

fn ordinal(p: f64) -> String {
    if p.fract() != 0.0 {
        return format!("{p}th");
    }
    let n = p as i64;
    let suffix = match (n % 10, n % 100) {
        (1, r) if r != 11 => "st",
        (2, r) if r != 12 => "nd",
        (3, r) if r != 13 => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

fn number(field: &str, s: &str, what: &str) -> Result<f64> {
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| Error::input(field, format!("{what} `{s}` is not a number")))
}

/// The subject an occupant name denotes, if it is a population name: `None` when `name` has neither
/// form (`<sex>-<percentile>`, `<sex>:<weight><lb|kg>:<stature><in|cm>`), so that built-in names and
/// file paths pass through; `Some(Err)` when it has the form but a bad value.
pub fn parse_name(name: &str) -> Option<Result<Anthropometry>> {
    let field = "--occupant";
    let (sex_s, rest, explicit) = if let Some((s, r)) = name.split_once(':') {
        (s, r, true)
    } else if let Some((s, r)) = name.split_once('-') {
        (s, r, false)
    } else {
        return None;
    };
    let sex = match sex_s {
        "female" => Sex::Female,
        "male" => Sex::Male,
        _ => return None,
    };
    if !explicit {
        if rest.is_empty() || !rest.chars().all(|c| c.is_ascii_digit() || c == '.') {
            return None;
        }
        return Some(
            number(field, rest, "percentile").and_then(|p| Anthropometry::percentile(sex, p, field)),
        );
    }
    let Some((w, s)) = rest.split_once(':') else {
        return Some(Err(Error::input(
            field,
            format!("`{name}`: expected <sex>:<weight><lb|kg>:<stature><in|cm>, e.g. male:245lb:74in"),
        )));
    };
    let weight_lb = if let Some(v) = w.strip_suffix("lb") {
        number(field, v, "weight")
    } else if let Some(v) = w.strip_suffix("kg") {
        number(field, v, "weight").map(|kg| kg / LB_MASS)
    } else {
        Err(Error::input(field, format!("`{name}`: weight `{w}` needs a unit, lb or kg")))
    };
    let stature_in = if let Some(v) = s.strip_suffix("in") {
        number(field, v, "stature")
    } else if let Some(v) = s.strip_suffix("cm") {
        number(field, v, "stature").map(|cm| cm * 0.01 / INCH)
    } else {
        Err(Error::input(field, format!("`{name}`: stature `{s}` needs a unit, in or cm")))
    };
    Some(weight_lb.and_then(|w| stature_in.and_then(|s| Anthropometry::new(sex, w, s, "given", field))))
}
