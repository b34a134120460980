//! An imported deck as egress's files: `occupant.ron`, `seat.ron` and `scenario.ron` (the deck run
//! as ATB runs it: from cards G, to the A.4 end time, no settle), each written whole or not at all.

use std::path::{Path, PathBuf};

use ron::extensions::Extensions;
use ron::ser::PrettyConfig;
use serde::Serialize;

use crate::atb::import::Imported;
use crate::io::write::write_atomic;
use crate::spec::scenario::ScenarioSpec;
use crate::{Error, Result};

/// The paths the files were written to.
#[derive(Debug, Clone)]
pub struct Written {
    /// `occupant.ron`.
    pub occupant: PathBuf,
    /// `seat.ron`.
    pub seat: PathBuf,
    /// `scenario.ron`.
    pub scenario: PathBuf,
}

fn to_ron<T: Serialize>(header: &str, value: &T) -> Result<String> {
    let cfg = PrettyConfig::new().extensions(Extensions::IMPLICIT_SOME).struct_names(false);
    let body =
        ron::ser::to_string_pretty(value, cfg).map_err(|e| Error::Numerical(format!("RON encoding: {e}")))?;
    Ok(format!("{header}\n{body}\n"))
}

impl Imported {
    /// The scenario of the deck's own run: this occupant in this seat on the seat's card C motion,
    /// from the deck's initial posture (posture `deck`, no settle), to the deck's end time, with
    /// ATB's harness lift-off (HBPLAY), pin joints aligned to their parents' axes where cards G leave
    /// them apart. With a GEBOD body in place of the deck's occupant the cards G were not written
    /// for it: the body is seated by the default posture (`ejection`) and settled.
    pub fn scenario(&self, occupant: &Path, seat: &Path) -> ScenarioSpec {
        let mut s = ScenarioSpec::default_for(&occupant.display().to_string(), &seat.display().to_string());
        s.duration_s = self.run.end_time_s();
        if !self.body_replaced {
            s.posture = Some("deck".into());
            s.settle_s = 0.0;
        }
        s.align_pin_axes = true;
        s.belt_lift_off = true;
        s
    }

    /// Write the three files into `dir` (created if needed); `deck` names the source in their headers.
    pub fn write(&self, dir: &Path, deck: &str) -> Result<Written> {
        let w = Written {
            occupant: dir.join("occupant.ron"),
            seat: dir.join("seat.ron"),
            scenario: dir.join("scenario.ron"),
        };
        let header = |what: &str| {
            format!("// {what} imported by `egress atb import` from the ATB deck {deck} (\"{}\"). Deck units: in, lb, s, deg.", self.title)
        };
        // the scenario names its two sibling files relative to itself, as a scenario file's paths
        // are read, so the folder works from anywhere and wherever it is moved
        let scenario = self.scenario(Path::new("occupant.ron"), Path::new("seat.ron"));
        let texts = [
            (&w.occupant, to_ron(&header("Occupant"), &self.occupant)?),
            (&w.seat, to_ron(&header("Seat"), &self.seat)?),
            (&w.scenario, to_ron(&format!("{}\n// Run as ATB runs the deck: from cards G (no settle) to the A.4 end time, {} x {} s.", header("Scenario"), self.run.outputs, self.run.output_interval_s), &scenario)?),
        ];
        for (path, text) in &texts {
            write_atomic(path, text.as_bytes())?;
        }
        Ok(w)
    }
}
