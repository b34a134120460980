//! The seed paper's lumped Dynamic C.G. model: linear and bilinear (bottoming) spring-damper driven by
//! the seat acceleration, solved exactly for sampled inputs, and the DRI (single- and multi-axis) from the
//! same solver.

pub mod dri;
pub mod exact;
pub mod model;
pub mod params;
pub mod solver;
pub mod spring_spec;

pub use dri::{dri, multi_axis_dri, Dri, MultiAxisDri};
pub use model::{DampingMode, LumpedModel, Spring};
pub use params::LumpedSpec;
pub use solver::{simulate, Response};
pub use spring_spec::SpringSpec;
