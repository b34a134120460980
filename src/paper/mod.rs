//! The seed paper's data: Table 1 and Table 2 (`data`), the Table 1 tower pulse reconstruction (`pulse`).

pub mod data;
pub mod pulse;
