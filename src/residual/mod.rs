//! Closing the loop on measured C.G. displacement: residual -> missing effect -> augmented model ->
//! error before and after (issue 4). See `validation/loop/README.md` for the method, the effect table
//! and the measured acceptance numbers.
//!
//! Layout: shared pieces at this level (effects, augmented simulator, noise model, gates,
//! diagnostics, synthetic bench), the one forward-selection driver and parameter layout in
//! [`select`], and each loop in its own folder: [`curve`] (measured curves, GLS) and [`tower`]
//! (Table 1 turn statistics), each implementing [`select::driver::SelectionProblem`].

pub mod augmented;
pub mod bench;
pub mod curve;
mod diagnose;
pub mod effects;
pub mod gates;
pub mod noise;
pub mod select;
pub mod synth;
pub mod tower;

pub use curve::campaign::SeatKernel;
pub use curve::{prepare, run_loop, LoopOptions, LoopReport};
pub use effects::Effect;
pub use select::Verdict;
