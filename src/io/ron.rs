//! RON input shared by every parameter file: the implicit-`Some` extension (optional fields are written
//! bare), unknown fields rejected by the specs' `deny_unknown_fields`, and errors carrying file, line and
//! column.

use serde::de::DeserializeOwned;
use std::path::Path;

use ron::extensions::Extensions;

use crate::{Error, Result};

/// Parse RON `text`; `name` names the file in errors.
pub fn parse_ron<T: DeserializeOwned>(name: &str, text: &str) -> Result<T> {
    ron::Options::default()
        .with_default_extension(Extensions::IMPLICIT_SOME)
        .from_str(text)
        .map_err(|e| Error::ron(Path::new(name), &e))
}
