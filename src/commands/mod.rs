//! CLI commands as library functions: each file holds one command's clap arguments and its `run`.
//! The binary (`src/main.rs`) only parses and dispatches.

pub mod atb_cmd;
pub mod compare_cmd;
pub mod dri_cmd;
pub mod fit_cmd;
pub mod loop_cmd;
pub mod lumped_cmd;
pub mod merge_cmd;
pub mod occupant_cmd;
pub mod paper_cmd;
mod pulse_input;
pub mod reduce_cmd;
mod scenario_args;
pub mod seat_cmd;
pub mod simulate_cmd;
pub mod sweep_cmd;
pub mod synth_cmd;
pub mod tower_cmd;
pub mod validate_cmd;
