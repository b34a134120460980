//! Value types shared by the occupant and seat specs.

/// A 3-vector as written in RON: `(x, y, z)`.
pub type V3 = [f64; 3];
