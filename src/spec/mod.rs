//! The input specs: serde mirrors of the RON files (the occupant in `occupant`, the seat in `seat`,
//! its prescribed motion in `pulse`, the value types they share in `common`, the choices the model keeps as
//! written in `choice`, the scenario in `scenario`) and the `--set` key registry that writes into them (`keys`). Nothing here is in SI
//! unless its field name says so; `model` converts.
//!
//! Every struct of the occupant and seat files (`occupant`, `seat`, `pulse`) rejects unknown fields.
//! Field names carry their unit. Where a quantity may be given in the ATB deck units (in, lb,
//! lb s^2 in, deg, in lb / deg^J) or in SI, both fields exist and exactly one must be given (e.g.
//! `weight_lb` or `mass_kg`); [`crate::model::validate`] enforces that and converts to SI. Frames and sign conventions are those
//! of the validated model, documented in [`crate::model`].

pub mod choice;
pub mod common;
pub mod keys;
pub mod occupant;
pub mod positioning;
pub mod pulse;
pub mod scenario;
pub mod seat;
pub mod wind_law;
