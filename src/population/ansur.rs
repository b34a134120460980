//! ANSUR II (2012) stature and weight by sex: the percentile table and summary statistics copied
//! into `occupants/population/` (sources in the files' headers).

use crate::population::sex::Sex;
use crate::units::{INCH, LB_MASS};
use crate::{Error, Result};

const PERCENTILES: &str = include_str!("../../occupants/population/ansur2_percentiles.csv");
const SUMMARY: &str = include_str!("../../occupants/population/ansur2_summary.csv");
const PERCENTILES_FILE: &str = "occupants/population/ansur2_percentiles.csv";
const SUMMARY_FILE: &str = "occupants/population/ansur2_summary.csv";

fn rows(file: &str, text: &str) -> Result<Vec<csv::StringRecord>> {
    let mut r = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    r.records().map(|rec| rec.map_err(|e| Error::input(file, format!("CSV: {e}")))).collect()
}

fn num(file: &str, rec: &csv::StringRecord, i: usize) -> Result<f64> {
    rec.get(i)
        .and_then(|s| s.trim().parse::<f64>().ok())
        .ok_or_else(|| Error::input(file, format!("column {} of row {:?} is not a number", i + 1, rec)))
}

/// The table for `sex`: (percentile, stature \[mm\], weight \[kg\]), ascending.
fn table(sex: Sex) -> Result<Vec<(f64, f64, f64)>> {
    let mut t = Vec::new();
    for rec in rows(PERCENTILES_FILE, PERCENTILES)? {
        if rec.get(0) == Some(sex.name()) {
            t.push((
                num(PERCENTILES_FILE, &rec, 1)?,
                num(PERCENTILES_FILE, &rec, 2)?,
                num(PERCENTILES_FILE, &rec, 3)?,
            ));
        }
    }
    Ok(t)
}

/// ANSUR II stature \[in\] and weight \[lb\] at percentile `p` of each (1 <= p <= 99; linear between the
/// table's whole percentiles). `field` names the input in the error.
pub fn percentile(sex: Sex, p: f64, field: &str) -> Result<(f64, f64)> {
    let t = table(sex)?;
    let (lo, hi) = (t[0].0, t[t.len() - 1].0);
    if !(p.is_finite() && (lo..=hi).contains(&p)) {
        return Err(Error::input(field, format!("percentile {p} is outside {lo}-{hi} (the ANSUR II table)")));
    }
    let i = t.iter().rposition(|r| r.0 <= p).unwrap_or(0).min(t.len() - 2);
    let (a, b) = (t[i], t[i + 1]);
    let f = (p - a.0) / (b.0 - a.0);
    let stature_mm = a.1 + f * (b.1 - a.1);
    let weight_kg = a.2 + f * (b.2 - a.2);
    Ok((stature_mm * 1e-3 / INCH, weight_kg / LB_MASS))
}

/// ANSUR II standard deviations of stature \[in\] and weight \[lb\] for `sex`.
pub fn standard_deviations(sex: Sex) -> Result<(f64, f64)> {
    for rec in rows(SUMMARY_FILE, SUMMARY)? {
        if rec.get(0) == Some(sex.name()) {
            return Ok((num(SUMMARY_FILE, &rec, 3)? * 1e-3 / INCH, num(SUMMARY_FILE, &rec, 5)? / LB_MASS));
        }
    }
    Err(Error::input(SUMMARY_FILE, format!("no row for {}", sex.name())))
}
