//! The input specs: serde mirrors of the RON files (occupant and seat in `body`, the scenario in
//! `scenario`) and the `--set` key registry that writes into them (`keys`). Nothing here is in SI
//! unless its field name says so; `model` converts.

pub mod body;
pub mod choice;
pub mod keys;
pub mod scenario;
