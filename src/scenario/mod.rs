//! A scenario: occupant + seat + pulse + options -> the engine's model (`build`), the 1 g settle
//! (`settle`) and a run's provenance (`provenance`).

pub mod build;
pub mod provenance;
pub mod settle;
