//! egress: what an ejection seat does to the person in it.
//!
//! See `ARCHITECTURE.md` for the layout: input specs (serde, mirroring RON/CSV files) -> validated
//! immutable models in SI -> mutable simulation state -> ordered stages per step -> recorded outputs.

pub mod error;
pub mod io;
pub mod limits;
pub mod numerics;
pub mod plot;
pub mod progress;
pub mod signal;
pub mod units;

pub mod fit;
pub mod lumped;
pub mod paper;

pub mod engine;
pub mod forces;
pub mod model;
pub mod outputs;
pub mod population;
pub mod scenario;
pub mod spec;

pub mod atb;
pub mod commands;
pub mod residual;
pub mod studies;
pub mod sweep;

pub use error::{Error, Result};
