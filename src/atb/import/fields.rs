//! The field readers every card group shares: a count or id in range, and the refusal of what egress
//! does not model.

use crate::atb::deck::Card;
use crate::{Error, Result};

pub(super) fn refuse(c: &Card, i: usize, what: &str, msg: impl std::fmt::Display) -> Error {
    c.error(i, what, format!("{msg} (egress does not model it)"))
}

/// Largest count or id a card may give (ATB's own arrays are far smaller).
const MAX_COUNT: i64 = 100_000;

/// A whole-number field that must be a non-negative count or id (at most [`MAX_COUNT`]).
pub(super) fn count(c: &Card, i: usize, what: &str) -> Result<usize> {
    let n = c.int(i, what)?;
    if !(0..=MAX_COUNT).contains(&n) {
        return Err(c.error(i, what, format!("{n} must be in 0..={MAX_COUNT}")));
    }
    Ok(n as usize)
}

pub(super) fn id(c: &Card, i: usize, what: &str) -> Result<u32> {
    Ok(count(c, i, what)? as u32)
}
