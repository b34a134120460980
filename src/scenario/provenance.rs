//! Provenance of a run: the egress version, every input file with its SHA-256 hash, every `--set`
//! value and the pulse source, so that a `summary.json` or `summary.csv` can be traced back to what
//! made it. Built-in occupants and seats are hashed from the text compiled into the binary (the
//! repository's `occupants/` and `seats/` files of that version).

use serde::Serialize;
use sha2::{Digest, Sha256};
use std::path::Path;

use crate::model::load::{builtin_occupant_text, builtin_seat_text};
use crate::spec::scenario::{PulseChoice, ScenarioSpec};
use crate::{Error, Result};

/// SHA-256 of `bytes`, lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// One input file of a run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct InputFile {
    /// What the file is to the run: `scenario`, `occupant`, `seat`, `pulse`, `atb_deck`, `atb_body`.
    pub role: String,
    /// Its path as given (built-ins: `occupants/<name>.ron (built-in)`).
    pub path: String,
    /// SHA-256 of its bytes, lower-case hex.
    pub sha256: String,
}

/// Where a run came from.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Provenance {
    /// The egress version (`Cargo.toml`).
    pub egress_version: String,
    /// The input files with their hashes, in a fixed order (scenario, ATB deck and body, occupant,
    /// seat, pulse).
    pub inputs: Vec<InputFile>,
    /// Every `--set key=value`, in the order applied.
    pub set: Vec<String>,
    /// The pulse: the seat file's own, a CSV file, a tower pulse from statistics, or none.
    pub pulse_source: String,
}

/// The hash of file `path` as an input of `role`.
fn input_file(role: &str, path: &Path) -> Result<InputFile> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    // a file egress wrote into a run's staging folder (an ATB deck's imported occupant) is named
    // by where it ends up, not by the temporary folder
    Ok(InputFile {
        role: role.into(),
        path: crate::io::temp_name::user_path(path),
        sha256: sha256_hex(&bytes),
    })
}

/// The occupant or seat `name` (a built-in name or a file path) as an input of `role`.
fn body_input(role: &str, name: &str, builtin: Option<&'static str>, dir: &str) -> Result<InputFile> {
    match builtin {
        Some(text) => Ok(InputFile {
            role: role.into(),
            path: format!("{dir}/{name}.ron (built-in)"),
            sha256: sha256_hex(text.as_bytes()),
        }),
        None => match crate::population::parse_name(name) {
            // a population name (`female-5`, `male:245lb:74in`): the occupant file it generates
            Some(subject) if !Path::new(name).exists() => {
                let subject = subject?;
                let spec = crate::population::generate(&subject)?;
                let text = crate::population::generate::to_ron(&subject, &spec)?;
                Ok(InputFile {
                    role: role.into(),
                    path: format!("{name} (generated: GEBOD method, egress {})", env!("CARGO_PKG_VERSION")),
                    sha256: sha256_hex(text.as_bytes()),
                })
            }
            _ => input_file(role, Path::new(name)),
        },
    }
}

impl Provenance {
    /// The provenance of `spec`, read from `files` (the scenario file, ATB deck, ... as `(role,
    /// path)`, hashed first) and `set` (the `--set` values applied).
    pub fn of<P: AsRef<Path>>(
        spec: &ScenarioSpec,
        files: &[(&str, P)],
        set: &[String],
    ) -> Result<Provenance> {
        let mut inputs =
            files.iter().map(|(role, p)| input_file(role, p.as_ref())).collect::<Result<Vec<_>>>()?;
        inputs.push(body_input(
            "occupant",
            &spec.occupant,
            builtin_occupant_text(&spec.occupant),
            "occupants",
        )?);
        inputs.push(body_input("seat", &spec.seat, builtin_seat_text(&spec.seat), "seats")?);
        let pulse_source = match &spec.pulse {
            PulseChoice::Seat => {
                format!("the seat file's own pulse ({})", inputs.last().map_or("", |f| &f.path))
            }
            PulseChoice::Csv(p) => {
                inputs.push(input_file("pulse", Path::new(p))?);
                format!("pulse CSV {p}")
            }
            PulseChoice::Tower(t) => format!(
                "tower pulse from statistics: peak {} g, max velocity {} ft/s at {} s, thrust end {} s",
                t.peak_g, t.max_vel_ft_per_s, t.t_max_vel_s, t.t_thrust_end_s
            ),
            PulseChoice::Stationary => "none (stationary seat)".into(),
        };
        Ok(Provenance {
            egress_version: env!("CARGO_PKG_VERSION").into(),
            inputs,
            set: set.to_vec(),
            pulse_source,
        })
    }
}
