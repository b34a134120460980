//! Reproduction of the seed paper (D'Aulerio, NADC): Table 1 tower statistics, Table 2 parameter sets,
//! reconstructed pulses, turn detection and the comparison report.

pub mod data;
pub mod pulse;
pub mod reproduce;
pub mod turns;
