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

/// A variant or field name, read as an identifier (RON reads a `String` only from a quoted string):
/// for the specs whose enum form is read by hand.
pub struct Ident(pub String);

impl<'de> serde::Deserialize<'de> for Ident {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Ident;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an identifier")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> std::result::Result<Ident, E> {
                Ok(Ident(v.to_string()))
            }
        }
        d.deserialize_identifier(V)
    }
}
