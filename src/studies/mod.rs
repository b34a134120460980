//! Studies built on runs and fits: lumped vs multibody (`compare`), convergence, the multibody validation
//! (`validation`) and the seed-paper reproduction (`reproduce`).

pub mod compare;
pub mod convergence;
pub mod reproduce;
pub mod validation;
