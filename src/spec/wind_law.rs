//! The seat file's form of a wind pressure law (ATB card E.6): `Velocity(specific_heat_ratio: 1.4,
//! sound_speed_in_s: 13404.0, pressure_psi: 14.696, velocity_segment: "SEAT")` or
//! `Table(rows_s_psi: [..])`.
//!
//! [`WindLaw`] is one enum for the file and the model, generic over its two parts; serde derives
//! the file's struct-variant form only for an enum whose variants hold the fields themselves, so the
//! file form is read and written here by hand. Reading hands each variant's fields to its part's
//! derived reader (unknown fields refused); writing gives the fields in their declared order, as the
//! derived writer did.

use serde::de::{self, value::MapAccessDeserializer, EnumAccess, MapAccess, VariantAccess, Visitor};
use serde::ser::SerializeStructVariant;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::io::ron::Ident;
use crate::spec::seat::{PressureTableSpec, VelocityPressureSpec, WindLaw, WindLawSpec};

const VARIANTS: &[&str] = &["Velocity", "Table"];
const VELOCITY: &[&str] = &[
    "specific_heat_ratio",
    "sound_speed_in_s",
    "sound_speed_m_s",
    "pressure_psi",
    "pressure_pa",
    "velocity_segment",
];
const TABLE: &[&str] = &["rows_s_psi", "rows_s_pa"];

impl Serialize for WindLawSpec {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            WindLaw::Velocity(v) => {
                let mut w = s.serialize_struct_variant("WindLawSpec", 0, VARIANTS[0], VELOCITY.len())?;
                w.serialize_field(VELOCITY[0], &v.specific_heat_ratio)?;
                w.serialize_field(VELOCITY[1], &v.sound_speed_in_s)?;
                w.serialize_field(VELOCITY[2], &v.sound_speed_m_s)?;
                w.serialize_field(VELOCITY[3], &v.pressure_psi)?;
                w.serialize_field(VELOCITY[4], &v.pressure_pa)?;
                w.serialize_field(VELOCITY[5], &v.velocity_segment)?;
                w.end()
            }
            WindLaw::Table(t) => {
                let mut w = s.serialize_struct_variant("WindLawSpec", 1, VARIANTS[1], TABLE.len())?;
                w.serialize_field(TABLE[0], &t.rows_s_psi)?;
                w.serialize_field(TABLE[1], &t.rows_s_pa)?;
                w.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for WindLawSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_enum("WindLawSpec", VARIANTS, LawVisitor)
    }
}

struct LawVisitor;

impl<'de> Visitor<'de> for LawVisitor {
    type Value = WindLawSpec;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("enum WindLawSpec")
    }
    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> std::result::Result<WindLawSpec, A::Error> {
        let (Ident(name), variant) = data.variant()?;
        match name.as_str() {
            "Velocity" => {
                variant.struct_variant(VELOCITY, Part::<VelocityPressureSpec>::new()).map(WindLaw::Velocity)
            }
            "Table" => variant.struct_variant(TABLE, Part::<PressureTableSpec>::new()).map(WindLaw::Table),
            other => Err(de::Error::unknown_variant(other, VARIANTS)),
        }
    }
}

/// Reads one variant's fields into its part `T` with `T`'s derived reader.
struct Part<T>(std::marker::PhantomData<T>);

impl<T> Part<T> {
    fn new() -> Self {
        Part(std::marker::PhantomData)
    }
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for Part<T> {
    type Value = T;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("the fields of a wind pressure law")
    }
    fn visit_map<M: MapAccess<'de>>(self, map: M) -> std::result::Result<T, M::Error> {
        T::deserialize(MapAccessDeserializer::new(map))
    }
}
