//! Shared numerics below the model: interpolation (`interp`).

pub mod interp;
