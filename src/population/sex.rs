//! The sex of a GEBOD adult human, and GEBOD's accepted size range for each.

use crate::{Error, Result};

/// Sex of a GEBOD adult human (GEBOD has separate female and male regressions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Sex {
    /// GEBOD subject type 2, "adult human female".
    Female,
    /// GEBOD subject type 3, "adult human male".
    Male,
}

impl Sex {
    /// `female` or `male`.
    pub fn name(self) -> &'static str {
        match self {
            Sex::Female => "female",
            Sex::Male => "male",
        }
    }

    /// Parses `female` or `male`; `field` names the input in the error.
    pub fn parse(field: &str, s: &str) -> Result<Sex> {
        match s {
            "female" => Ok(Sex::Female),
            "male" => Ok(Sex::Male),
            _ => Err(Error::input(field, format!("sex must be `female` or `male`, got `{s}`"))),
        }
    }

    /// GEBOD's accepted input range for this subject type: weight \[lb\] and stature \[in\], each
    /// `(low, high)`. Source: the GEBOD V.2 input form's range table (`GebodForm.cs`, repository
    /// bcn-services/bcns-client-technology-associates-atb, `app/Atb.App/GebodForm.cs`).
    pub fn gebod_range(self) -> ((f64, f64), (f64, f64)) {
        match self {
            Sex::Female => ((85.0, 200.0), (56.93, 72.05)),
            Sex::Male => ((118.0, 264.0), (62.17, 77.64)),
        }
    }
}
