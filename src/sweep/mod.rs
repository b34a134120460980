//! Sweeps (`egress sweep`, `egress merge`): a design of `--set` values (`design`), run in parallel
//! with one settle per pre-pulse configuration (`runner`), each run reduced to a row of
//! `summary.csv` (`summary`), shards joined into the same file as one unsharded run (`merge`), and its picture (`plot`).

pub mod design;
pub mod merge;
mod plot;
pub mod row_check;
pub mod runner;
pub mod summary;
