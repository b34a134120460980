//! What a run produces: joint loads and load cells, raw and filtered channels, injury measures, ATB-term
//! channels, the simulate driver (`simulate`) and the seat picture (`seat_plot`).

pub mod atb_channels;
pub(crate) mod channels;
pub mod injury;
pub mod loadcell;
pub mod loads;
pub mod seat_plot;
pub mod simulate;
pub mod simulation;
pub mod start_state;
pub mod write;
