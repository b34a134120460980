//! Reading occupant and seat RON files, from disk or from the copies built into the binary.

use std::path::Path;

use crate::model::body::{Occupant, Seat};
use crate::model::validate;
use crate::{Error, Result};

/// Names of the built-in occupants (files `occupants/<name>.ron`).
pub const BUILTIN_OCCUPANTS: &[&str] = &["gebod-50m", "atb-95m", "hybrid3-50m"];
/// Names of the built-in seats (files `seats/<name>.ron`).
pub const BUILTIN_SEATS: &[&str] = &["aces2", "tower"];
/// Names of the built-in postures (files `postures/<name>.ron`); the first is the default.
pub const BUILTIN_POSTURES: &[&str] = &["ejection", "deck"];

/// The text of built-in posture `name` (`postures/<name>.ron`, compiled in), if there is one.
pub fn builtin_posture_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "ejection" => include_str!("../../postures/ejection.ron"),
        "deck" => include_str!("../../postures/deck.ron"),
        _ => return None,
    })
}

/// A posture by built-in name or file path, parsed (its names are checked against the occupant
/// when the procedure runs), with the name errors should use.
pub fn load_positioning(name: &str) -> Result<(crate::spec::positioning::PositioningSpec, String)> {
    if let Some(text) = builtin_posture_text(name) {
        let src = format!("postures/{name}.ron (built-in)");
        return Ok((parse(&src, text)?, src));
    }
    if Path::new(name).exists() {
        return Ok((parse(name, &read(Path::new(name))?)?, name.to_string()));
    }
    Err(unknown("posture", name, BUILTIN_POSTURES))
}

/// The text of built-in occupant `name` (`occupants/<name>.ron`, compiled in), if there is one.
pub fn builtin_occupant_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "gebod-50m" => include_str!("../../occupants/gebod-50m.ron"),
        "atb-95m" => include_str!("../../occupants/atb-95m.ron"),
        "hybrid3-50m" => include_str!("../../occupants/hybrid3-50m.ron"),
        _ => return None,
    })
}

/// The text of built-in seat `name` (`seats/<name>.ron`, compiled in), if there is one.
pub fn builtin_seat_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "aces2" => include_str!("../../seats/aces2.ron"),
        "tower" => include_str!("../../seats/tower.ron"),
        _ => return None,
    })
}

use crate::io::ron::parse_ron as parse;

fn read(path: &Path) -> Result<String> {
    crate::io::input::read_text(path)
}

/// Parses and validates occupant RON `text`; `name` is used in error messages.
pub fn load_occupant_str(name: &str, text: &str) -> Result<Occupant> {
    validate::occupant(name, &parse(name, text)?)
}

/// Parses and validates seat RON `text`; `name` is used in error messages.
pub fn load_seat_str(name: &str, text: &str) -> Result<Seat> {
    validate::seat(name, &parse(name, text)?)
}

/// Loads and validates an occupant file.
pub fn load_occupant(path: impl AsRef<Path>) -> Result<Occupant> {
    let path = path.as_ref();
    load_occupant_str(&path.display().to_string(), &read(path)?)
}

/// Loads and validates a seat file.
pub fn load_seat(path: impl AsRef<Path>) -> Result<Seat> {
    let path = path.as_ref();
    load_seat_str(&path.display().to_string(), &read(path)?)
}

fn unknown(kind: &str, name: &str, known: &[&str]) -> Error {
    // a name written as a path is a file that is not there, not a mistyped built-in
    if name.contains(std::path::MAIN_SEPARATOR) || name.contains('/') || name.ends_with(".ron") {
        return Error::input(
            name,
            format!("{kind} file not found (nor a built-in {kind}: {})", known.join(", ")),
        );
    }
    Error::input(format!("--{kind}"), format!("no built-in {kind} `{name}`; built-in: {}", known.join(", ")))
}

/// A built-in occupant by name (see [`BUILTIN_OCCUPANTS`]); needs no file on disk.
pub fn builtin_occupant(name: &str) -> Result<Occupant> {
    let text = builtin_occupant_text(name).ok_or_else(|| unknown("occupant", name, BUILTIN_OCCUPANTS))?;
    load_occupant_str(&format!("occupants/{name}.ron (built-in)"), text)
}

/// A built-in seat by name (see [`BUILTIN_SEATS`]); needs no file on disk.
pub fn builtin_seat(name: &str) -> Result<Seat> {
    let text = builtin_seat_text(name).ok_or_else(|| unknown("seat", name, BUILTIN_SEATS))?;
    load_seat_str(&format!("seats/{name}.ron (built-in)"), text)
}
