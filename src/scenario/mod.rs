//! A multibody scenario: occupant + seat + pulse + initial posture + options, built into an engine
//! assembly, settled under 1 g, run, and reduced to the outputs users read (C.G. histories, load cells,
//! SAE J211-filtered channels, injury measures, summary, plots).

pub mod atb_channels;
pub mod build;
pub mod channels;
pub mod compare;
pub mod convergence;
pub mod injury;
pub mod keys;
pub mod loadcell;
pub mod loads;
pub mod provenance;
pub mod seat_plot;
pub mod settle;
pub mod simulate;
pub mod spec;
pub mod validation;

pub use build::{build, Scenario};
pub use settle::{settle, settle_key, settle_with, Relaxation, SettleReport, SettleStats, Settled};
pub use simulate::{simulate, simulate_settled, Simulation, Summary};
pub use spec::{JointNeutral, Method, PulseChoice, ScenarioSpec, DEFAULT_OCCUPANT, DEFAULT_SEAT};
