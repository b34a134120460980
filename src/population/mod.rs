//! The occupant population: ATB/GEBOD-style 15-segment occupants built from anthropometry.
//!
//! Pipeline: a sex and a stature and weight ([`Anthropometry`], given directly or as an ANSUR II
//! percentile, [`ansur`]) -> GEBOD's regressions of every segment and joint number on stature and
//! weight ([`regression`], fitted to GEBOD's own output bodies copied into `occupants/population/`)
//! -> an occupant file in the schema of `occupants/gebod-50m.ron` ([`generate()`]).
//!
//! Names accepted wherever an occupant is named (`simulate --occupant`, scenario files):
//! `female-5`, `male-50`, `male-95` (any percentile 1-99: `<sex>-<p>`), and explicit sizes
//! `<sex>:<weight><lb|kg>:<stature><in|cm>`, e.g. `male:245lb:74in`, `female:47kg:152cm`.

pub mod ansur;
mod anthropometry;
pub mod generate;
pub mod regression;
mod sex;

pub use anthropometry::{parse_name, Anthropometry};
pub use generate::{generate, occupant, to_ron};
pub use sex::Sex;
