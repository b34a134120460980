//! Cards A: A.1 (date and title), A.3 (units and gravity: inches, pounds, seconds, standard gravity
//! along +z), A.4 (run control), A.5.

use super::fields::{id, refuse};
use crate::atb::deck::Cursor;
use crate::Result;

/// Card A.4: how long ATB runs the deck and how often it prints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunControl {
    /// Output interval \[s\].
    pub output_interval_s: f64,
    /// Number of outputs; the run ends at `outputs x output_interval_s`.
    pub outputs: u32,
}

impl RunControl {
    /// The deck's end time \[s\].
    pub fn end_time_s(&self) -> f64 {
        self.outputs as f64 * self.output_interval_s
    }
}

/// Cards A: the title and the run control.
pub(super) fn read_a(cur: &mut Cursor) -> Result<(String, RunControl)> {
    cur.card("A.1.a")?.text(0, "date")?;
    let title = cur.card("A.1.b")?.text(0, "title")?.trim().to_string();
    cur.card("A.1.c")?.text(0, "title")?;
    let a3 = cur.card("A.3")?;
    for (i, (what, unit)) in [("unit of length", "IN."), ("unit of force", "LB."), ("unit of time", "SEC.")]
        .into_iter()
        .enumerate()
    {
        let u = a3.text(i, what)?;
        if u.trim().to_ascii_uppercase() != unit {
            return Err(refuse(&a3, i, what, format!("\"{u}\": only decks in {unit} are read")));
        }
    }
    let g = a3.v3(3, "gravity")?;
    let g_mag = if a3.f64(6, "G")? != 0.0 { a3.f64(6, "G")? } else { g[2] };
    let g_in = crate::units::G / crate::units::INCH;
    if g[0] != 0.0 || g[1] != 0.0 || (g_mag - g_in).abs() > 1e-5 * g_in {
        return Err(refuse(&a3, 3, "gravity", format!("({}, {}, {}) in/s^2 with G {}: egress applies standard gravity ({g_in:.7} in/s^2, to 1e-5) along +z", g[0], g[1], g[2], a3.f64(6, "G")?)));
    }
    let a4 = cur.card("A.4")?;
    let run = RunControl {
        outputs: id(&a4, 1, "number of outputs")?,
        output_interval_s: a4.f64(2, "output interval")?,
    };
    if !(run.output_interval_s > 0.0) || run.outputs == 0 {
        return Err(a4.error(
            2,
            "output interval",
            "a run needs a positive output interval and at least one output",
        ));
    }
    cur.card("A.5")?;
    Ok((title, run))
}
