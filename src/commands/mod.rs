//! Library halves of the CLI commands (the binary is a thin clap dispatcher).

pub mod loop_cmd;
pub mod synth_cmd;
