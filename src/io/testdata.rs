//! Test-data CSV input and output (a data contract other tools read; keep it stable).
//!
//! One header row; every column name carries its unit in brackets. Columns: `time[s]` (or `[ms]`),
//! `seat_accel[g]` (or `[m/s^2]`, `[ft/s^2]`), and either `occupant_accel[...]` (the raw pair, same unit
//! choices) or `cg_disp[in]` (or `[mm]`, `[m]`). Extra columns are ignored; time must be strictly
//! increasing. Signs: accelerations positive along the seat's direction of motion on its rail (up for
//! +Gz); `cg_disp` is the occupant C.G. position relative to the seat minus its value at t = 0, negative
//! toward the seat pan.

use std::path::Path;

use crate::limits::MAX_SEAT_ACCEL_G;
use crate::units::{FOOT, G, INCH};
use crate::{Error, Result};

/// One test record, in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct TestRecord {
    /// Name of the record (file stem), used in reports.
    pub name: String,
    /// Sample times \[s\], strictly increasing. May start before 0 (pre-trigger window).
    pub time_s: Vec<f64>,
    /// Seat acceleration [m/s^2], positive along the seat's direction of motion.
    pub seat_accel_mps2: Vec<f64>,
    /// Occupant accelerometer [m/s^2], same axis and sign, when the file has the raw pair.
    pub occupant_accel_mps2: Option<Vec<f64>>,
    /// Occupant C.G. displacement relative to the seat \[m\], negative toward the pan, when given.
    pub cg_disp_m: Option<Vec<f64>>,
}

fn accel_scale(unit: &str) -> Option<f64> {
    match unit {
        "g" | "G" => Some(G),
        "m/s^2" | "m/s2" => Some(1.0),
        "ft/s^2" | "ft/s2" => Some(FOOT),
        _ => None,
    }
}

fn disp_scale(unit: &str) -> Option<f64> {
    match unit {
        "in" => Some(INCH),
        "mm" => Some(1e-3),
        "m" => Some(1.0),
        _ => None,
    }
}

fn time_scale(unit: &str) -> Option<f64> {
    match unit {
        "s" => Some(1.0),
        "ms" => Some(1e-3),
        _ => None,
    }
}

/// Split `name[unit]` into its parts.
fn split_header(h: &str) -> Option<(&str, &str)> {
    let h = h.trim();
    let open = h.find('[')?;
    let unit = h[open + 1..].strip_suffix(']')?;
    Some((h[..open].trim(), unit.trim()))
}

struct Col {
    index: usize,
    scale: f64,
    /// The unit as the header writes it, for messages that quote a value as written.
    unit: String,
}

fn find_col(
    src: &str,
    headers: &csv::StringRecord,
    name: &str,
    scale_of: fn(&str) -> Option<f64>,
    units: &str,
) -> Result<Option<Col>> {
    for (i, h) in headers.iter().enumerate() {
        if let Some((n, u)) = split_header(h) {
            if n == name {
                let scale = scale_of(u).ok_or_else(|| {
                    Error::input_at(
                        src,
                        1,
                        format!("column `{h}`: unknown unit `{u}` (expected one of {units})"),
                    )
                })?;
                return Ok(Some(Col { index: i, scale, unit: u.to_string() }));
            }
        } else if h.trim() == name {
            return Err(Error::input_at(
                src,
                1,
                format!("column `{name}` has no unit: write it as `{name}[unit]` with unit one of {units}"),
            ));
        }
    }
    Ok(None)
}

/// Parse CSV text; `src` names the file in errors. A response column (`occupant_accel` or `cg_disp`)
/// is required.
pub fn parse_csv(src: &str, name: &str, text: &str) -> Result<TestRecord> {
    parse(src, name, text, true)
}

/// Parse a pulse CSV: `time` and `seat_accel` are required, response columns optional.
pub fn parse_pulse_csv(src: &str, name: &str, text: &str) -> Result<TestRecord> {
    parse(src, name, text, false)
}

fn parse(src: &str, name: &str, text: &str, need_response: bool) -> Result<TestRecord> {
    if text.trim().is_empty() {
        return Err(Error::input(src, "empty file"));
    }
    crate::limits::csv_rows(src, text)?;
    let mut rdr =
        csv::ReaderBuilder::new().has_headers(true).trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = rdr.headers().map_err(|e| Error::input_at(src, 1, format!("bad header: {e}")))?.clone();
    const ACC: &str = "g, m/s^2, ft/s^2";
    let time = find_col(src, &headers, "time", time_scale, "s, ms")?
        .ok_or_else(|| Error::input_at(src, 1, "missing column `time[s]` (or `time[ms]`)"))?;
    let seat = find_col(src, &headers, "seat_accel", accel_scale, ACC)?.ok_or_else(|| {
        Error::input_at(src, 1, "missing column `seat_accel[g]` (or `[m/s^2]`, `[ft/s^2]`)")
    })?;
    let occ = find_col(src, &headers, "occupant_accel", accel_scale, ACC)?;
    let disp = find_col(src, &headers, "cg_disp", disp_scale, "in, mm, m")?;
    if need_response && occ.is_none() && disp.is_none() {
        return Err(Error::input_at(
            src,
            1,
            "missing column: need `occupant_accel[g]` (raw pair) or `cg_disp[in]`",
        ));
    }
    let mut t = Vec::new();
    let mut sa = Vec::new();
    let mut oa = Vec::new();
    let mut cd = Vec::new();
    for (row, rec) in rdr.records().enumerate() {
        let line = row + 2;
        let rec = rec.map_err(|e| Error::input_at(src, line, format!("{e}")))?;
        let get = |c: &Col, what: &str| -> Result<f64> {
            let field = rec
                .get(c.index)
                .ok_or_else(|| Error::input_at(src, line, format!("missing field `{what}`")))?;
            let v: f64 = field
                .parse()
                .map_err(|_| Error::input_at(src, line, format!("`{what}`: `{field}` is not a number")))?;
            if !v.is_finite() {
                return Err(Error::input_at(src, line, format!("`{what}`: non-finite value `{field}`")));
            }
            let si = v * c.scale;
            if !si.is_finite() {
                return Err(Error::input_at(
                    src,
                    line,
                    format!("`{what}`: `{field}` is out of range (overflows when converted to SI)"),
                ));
            }
            Ok(si)
        };
        let ti = get(&time, "time")?;
        if let Some(&prev) = t.last() {
            if ti <= prev {
                return Err(Error::input_at(
                    src,
                    line,
                    format!(
                        "time {ti} s is not after the previous sample {prev} s (time must strictly increase)"
                    ),
                ));
            }
        }
        t.push(ti);
        let a = get(&seat, "seat_accel")?;
        if a.abs() > MAX_SEAT_ACCEL_G * G {
            let written = rec.get(seat.index).unwrap_or_default();
            return Err(Error::input_at(
                src,
                line,
                format!(
                    "`seat_accel`: {written} {} is beyond the {MAX_SEAT_ACCEL_G} g of any seat pulse (limits::MAX_SEAT_ACCEL_G)",
                    seat.unit
                ),
            ));
        }
        sa.push(a);
        if let Some(c) = &occ {
            oa.push(get(c, "occupant_accel")?);
        }
        if let Some(c) = &disp {
            cd.push(get(c, "cg_disp")?);
        }
    }
    if t.len() < 2 {
        return Err(Error::input(src, format!("need at least 2 data rows, found {}", t.len())));
    }
    Ok(TestRecord {
        name: name.to_string(),
        time_s: t,
        seat_accel_mps2: sa,
        occupant_accel_mps2: occ.map(|_| oa),
        cg_disp_m: disp.map(|_| cd),
    })
}

/// Read a test CSV file (a response column required).
pub fn read_csv(path: &Path) -> Result<TestRecord> {
    read(path, true)
}

/// Read a pulse CSV file (`time` and `seat_accel` required).
fn read_pulse_csv(path: &Path) -> Result<TestRecord> {
    read(path, false)
}

/// Read a pulse CSV file from its trigger on: the samples of a pre-trigger window (t < 0), which the
/// CSV contract allows, are dropped, since a pulse drives the seat from t = 0.
pub fn read_pulse_from_trigger(path: &Path) -> Result<TestRecord> {
    let mut r = read_pulse_csv(path)?;
    let i0 = r
        .time_s
        .iter()
        .position(|&t| t >= 0.0)
        .ok_or_else(|| Error::input(path.display().to_string(), "no samples at t >= 0 (the trigger)"))?;
    r.time_s.drain(..i0);
    r.seat_accel_mps2.drain(..i0);
    for v in [&mut r.occupant_accel_mps2, &mut r.cg_disp_m].into_iter().flatten() {
        v.drain(..i0);
    }
    if r.time_s.len() < 2 {
        return Err(Error::input(path.display().to_string(), "fewer than 2 samples at t >= 0 (the trigger)"));
    }
    Ok(r)
}

fn read(path: &Path, need_response: bool) -> Result<TestRecord> {
    let text = crate::io::input::read_text(path)?;
    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    parse(&path.display().to_string(), &name, &text, need_response)
}

/// CSV text of a C.G. displacement record in the contract, SI columns
/// `time[s],seat_accel[m/s^2],cg_disp[m]` plus any extra named columns (`name[unit]`, values in SI).
pub fn cg_csv(
    time_s: &[f64],
    seat_accel_mps2: &[f64],
    cg_disp_m: &[f64],
    extra: &[(&str, &[f64])],
) -> String {
    let mut s = String::from("time[s],seat_accel[m/s^2],cg_disp[m]");
    for (h, _) in extra {
        s.push(',');
        s.push_str(h);
    }
    s.push('\n');
    for i in 0..time_s.len() {
        s.push_str(&format!("{:e},{:e},{:e}", time_s[i], seat_accel_mps2[i], cg_disp_m[i]));
        for (_, v) in extra {
            s.push_str(&format!(",{:e}", v[i]));
        }
        s.push('\n');
    }
    s
}
