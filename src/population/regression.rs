//! GEBOD's regressions of the body numbers on stature and weight, recovered from GEBOD's own output.
//!
//! GEBOD (AL/CF-TR-1994-0051) predicts each adult human's body from stature S and weight W by
//! regression. Its coefficients are inside the GEBOD program, not in a readable file; its output bodies
//! are public (`occupants/population/gebod_*.csv`). In the eight female outputs every contact-ellipsoid
//! semi-axis and centre and every joint location is an exact linear function `a + b S + c W` (residuals
//! below 1e-5 in, leave-one-out), and the segment weights and most moments nearly so; this module fits
//! that form by least squares.
//!
//! * **Female**: the fit to the eight female outputs (62-68 in, 105-180 lb).
//! * **Male**: only two male outputs exist (66 in 170 lb; the 50th percentile, 173.55 lb at
//!   [`GEBOD_50M_STATURE_IN`]). They fix each number's change along the line through them; the
//!   gradient across that line is taken from the female fit (ESTIMATE): the male gradient is the female
//!   one changed as little as possible, measured in ANSUR II male standard deviations, to pass through
//!   both male outputs.
//!
//! A number is keyed by item (`seg:LT`, `joint:RK`; right side only) and field index (segments:
//! weight, Ixx, Iyy, Izz, semi-axes x y z, centre x y z; joints: parent x y z, child x y z).

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};

use crate::population::ansur;
use crate::population::sex::Sex;
use crate::{Error, Result};

const SEGMENTS: &str = include_str!("../../occupants/population/gebod_segments.csv");
const JOINTS: &str = include_str!("../../occupants/population/gebod_joints.csv");
const SEGMENTS_FILE: &str = "occupants/population/gebod_segments.csv";
const JOINTS_FILE: &str = "occupants/population/gebod_joints.csv";

/// Stature of GEBOD's "50TH PERCENTILE ADULT MALE" \[in\], which its deck does not print. ESTIMATE
/// (UNVERIFIED): the mean stature of the 1967 USAF flying-personnel survey, 175.5 cm, whose mean weight
/// (78.7 kg = 173.5 lb) is the deck's 173.55 lb; GEBOD's percentiles are taken to be that survey's.
pub const GEBOD_50M_STATURE_IN: f64 = 69.1;

/// Number of fields of a segment row and of a joint row.
pub const SEGMENT_FIELDS: usize = 10;
/// See [`SEGMENT_FIELDS`].
const JOINT_FIELDS: usize = 6;

/// One GEBOD output body.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Row label in the CSV files (e.g. `F2479`).
    pub body: String,
    /// Sex.
    pub sex: Sex,
    /// Stature \[in\].
    pub stature_in: f64,
    /// Weight \[lb\].
    pub weight_lb: f64,
    /// Numbers by key (`seg:LT`, `joint:P`), in deck units (lb, lb s^2 in, in).
    pub values: BTreeMap<String, Vec<f64>>,
}

fn read(file: &str, text: &str, kind: &str, n: usize, out: &mut BTreeMap<String, Sample>) -> Result<()> {
    let mut r = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| Error::input(file, format!("CSV: {e}")))?;
        let bad = |what: &str| Error::input(file, format!("data row {}: {what}", i + 1));
        let f = |j: usize| -> Result<f64> {
            rec.get(j)
                .and_then(|s| s.trim().parse::<f64>().ok())
                .ok_or_else(|| bad(&format!("column {} is not a number", j + 1)))
        };
        let body = rec.get(0).ok_or_else(|| bad("no body"))?.to_string();
        let sex = Sex::parse(file, rec.get(1).unwrap_or(""))?;
        let stature_in = match rec.get(2).map(str::trim) {
            Some("") | None => GEBOD_50M_STATURE_IN,
            Some(_) => f(2)?,
        };
        let weight_lb = f(3)?;
        let item = rec.get(4).ok_or_else(|| bad("no item"))?;
        let vals = (0..n).map(|j| f(5 + j)).collect::<Result<Vec<_>>>()?;
        let s = out.entry(body.clone()).or_insert_with(|| Sample {
            body,
            sex,
            stature_in,
            weight_lb,
            values: BTreeMap::new(),
        });
        s.values.insert(format!("{kind}:{item}"), vals);
    }
    Ok(())
}

/// The GEBOD output bodies of `occupants/population/`.
pub fn samples() -> Result<Vec<Sample>> {
    let mut m = BTreeMap::new();
    read(SEGMENTS_FILE, SEGMENTS, "seg", SEGMENT_FIELDS, &mut m)?;
    read(JOINTS_FILE, JOINTS, "joint", JOINT_FIELDS, &mut m)?;
    Ok(m.into_values().collect())
}

/// One number as `a + b S + c W` (S \[in\], W \[lb\]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    /// Intercept.
    pub a: f64,
    /// Per inch of stature.
    pub b: f64,
    /// Per pound of weight.
    pub c: f64,
}

impl Linear {
    /// The value at stature `s` \[in\] and weight `w` \[lb\].
    pub fn at(&self, s: f64, w: f64) -> f64 {
        self.a + self.b * s + self.c * w
    }
}

/// Every body number as a linear function of stature and weight.
#[derive(Debug, Clone, PartialEq)]
pub struct Regression {
    /// Sex.
    pub sex: Sex,
    /// By key, one [`Linear`] per field.
    pub numbers: BTreeMap<String, Vec<Linear>>,
}

impl Regression {
    /// Least-squares fit to `samples` (at least three of independent stature and weight per number).
    pub fn fit(sex: Sex, samples: &[&Sample]) -> Result<Regression> {
        let mut numbers = BTreeMap::new();
        let keys: std::collections::BTreeSet<&String> =
            samples.iter().flat_map(|s| s.values.keys()).collect();
        for key in keys {
            let have: Vec<&&Sample> = samples.iter().filter(|s| s.values.contains_key(key)).collect();
            let n = have[0].values[key].len();
            let mut xtx = Matrix3::<f64>::zeros();
            for s in &have {
                let x = Vector3::new(1.0, s.stature_in, s.weight_lb);
                xtx += x * x.transpose();
            }
            let inv = xtx.try_inverse().filter(|_| have.len() >= 3).ok_or_else(|| {
                Error::Numerical(format!(
                    "GEBOD regression of `{key}`: {} bodies do not fix a, b, c",
                    have.len()
                ))
            })?;
            let fields = (0..n)
                .map(|k| {
                    let mut xty = Vector3::zeros();
                    for s in &have {
                        xty += Vector3::new(1.0, s.stature_in, s.weight_lb) * s.values[key][k];
                    }
                    let c = inv * xty;
                    Linear { a: c[0], b: c[1], c: c[2] }
                })
                .collect();
            numbers.insert(key.clone(), fields);
        }
        Ok(Regression { sex, numbers })
    }

    /// The male regression: through `anchor`, with the gradient of `female` changed as little as
    /// possible in ANSUR II male standard deviations to pass through `second` too (`None`: the female
    /// gradient unchanged, for leave-one-out checks).
    pub fn male(anchor: &Sample, second: Option<&Sample>, female: &Regression) -> Result<Regression> {
        let (sd_s, sd_w) = ansur::standard_deviations(Sex::Male)?;
        let mut numbers = BTreeMap::new();
        for (key, va) in &anchor.values {
            let f = female
                .numbers
                .get(key)
                .ok_or_else(|| Error::Numerical(format!("no female regression of `{key}`")))?;
            let fields = va
                .iter()
                .enumerate()
                .map(|(k, &pa)| {
                    let (mut b, mut c) = (f[k].b, f[k].c);
                    if let Some(s2) = second {
                        let (ds, dw) = (s2.stature_in - anchor.stature_in, s2.weight_lb - anchor.weight_lb);
                        let r = s2.values[key][k] - pa - (b * ds + c * dw);
                        let (us, uw) = (ds / sd_s, dw / sd_w);
                        let n2 = us * us + uw * uw;
                        b += r * us / n2 / sd_s;
                        c += r * uw / n2 / sd_w;
                    }
                    Linear { a: pa - b * anchor.stature_in - c * anchor.weight_lb, b, c }
                })
                .collect();
            numbers.insert(key.clone(), fields);
        }
        Ok(Regression { sex: Sex::Male, numbers })
    }

    /// GEBOD's regression for `sex` from all the bodies of `occupants/population/`.
    pub fn builtin(sex: Sex) -> Result<Regression> {
        let all = samples()?;
        let of = |sx: Sex| all.iter().filter(|s| s.sex == sx).collect::<Vec<_>>();
        let female = Regression::fit(Sex::Female, &of(Sex::Female))?;
        match sex {
            Sex::Female => Ok(female),
            Sex::Male => {
                let find = |b: &str| {
                    all.iter()
                        .find(|s| s.body == b)
                        .ok_or_else(|| Error::input(SEGMENTS_FILE, format!("no body {b}")))
                };
                Regression::male(find("M2496")?, Some(find("M50")?), &female)
            }
        }
    }

    /// Every number at stature `s` \[in\] and weight `w` \[lb\].
    pub fn at(&self, s: f64, w: f64) -> BTreeMap<String, Vec<f64>> {
        self.numbers.iter().map(|(k, v)| (k.clone(), v.iter().map(|l| l.at(s, w)).collect())).collect()
    }
}
