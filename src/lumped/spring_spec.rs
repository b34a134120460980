//! The lumped spring as a parameter file writes it: `Linear(k_lb_per_in: 1000.0)` or
//! `Bilinear(k1_lb_per_in: 1000.0, k2_lb_per_in: 2000.0, dbot_in: 0.75)`, each quantity in exactly
//! one unit (lbf/in or N/m, in or m).
//!
//! The kind is [`ModelKind`], the one enum of that choice (the fit's `--model`, the model's
//! [`Spring::kind`](crate::lumped::model::Spring::kind)), and the fields are all optional, so the
//! spec is a struct. Its RON form is an enum's, which serde derives only for an enum: the
//! (de)serializer is written here by hand. It reads exactly what the derived one read (the same
//! variant and field names, unknown fields refused, each field once) and writes the same text.

use serde::de::{self, EnumAccess, MapAccess, VariantAccess, Visitor};
use serde::ser::SerializeStructVariant;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::io::ron::Ident;
use crate::lumped::model::ModelKind;

/// Spring of the lumped model as written in a parameter file: its kind and its values, exactly one
/// unit of each quantity the kind has (the validation checks that).
#[derive(Debug, Clone, PartialEq)]
pub struct SpringSpec {
    /// Linear or bilinear.
    pub kind: ModelKind,
    /// Linear: stiffness [lbf/in].
    pub k_lb_per_in: Option<f64>,
    /// Linear: stiffness [N/m] (file field `k_N_per_m`).
    pub k_n_per_m: Option<f64>,
    /// Bilinear: stiffness before bottoming [lbf/in].
    pub k1_lb_per_in: Option<f64>,
    /// Bilinear: stiffness before bottoming [N/m] (file field `k1_N_per_m`).
    pub k1_n_per_m: Option<f64>,
    /// Bilinear: stiffness after bottoming [lbf/in].
    pub k2_lb_per_in: Option<f64>,
    /// Bilinear: stiffness after bottoming [N/m] (file field `k2_N_per_m`).
    pub k2_n_per_m: Option<f64>,
    /// Bilinear: bottoming distance, compression from the pre-pulse position \[in\].
    pub dbot_in: Option<f64>,
    /// Bilinear: bottoming distance, compression from the pre-pulse position \[m\].
    pub dbot_m: Option<f64>,
}

const VARIANTS: &[&str] = &["Linear", "Bilinear"];
const LINEAR: &[&str] = &["k_lb_per_in", "k_N_per_m"];
const BILINEAR: &[&str] = &["k1_lb_per_in", "k1_N_per_m", "k2_lb_per_in", "k2_N_per_m", "dbot_in", "dbot_m"];

impl SpringSpec {
    /// A spec of `kind` with no values.
    pub fn empty(kind: ModelKind) -> SpringSpec {
        SpringSpec {
            kind,
            k_lb_per_in: None,
            k_n_per_m: None,
            k1_lb_per_in: None,
            k1_n_per_m: None,
            k2_lb_per_in: None,
            k2_n_per_m: None,
            dbot_in: None,
            dbot_m: None,
        }
    }

    /// The file fields of `kind`, in the order they are written.
    pub fn fields(kind: ModelKind) -> &'static [&'static str] {
        match kind {
            ModelKind::Linear => LINEAR,
            ModelKind::Bilinear => BILINEAR,
        }
    }

    /// The value of file field `name` (any kind's), `None` for a name no kind has.
    fn slot(&mut self, name: &str) -> Option<&mut Option<f64>> {
        Some(match name {
            "k_lb_per_in" => &mut self.k_lb_per_in,
            "k_N_per_m" => &mut self.k_n_per_m,
            "k1_lb_per_in" => &mut self.k1_lb_per_in,
            "k1_N_per_m" => &mut self.k1_n_per_m,
            "k2_lb_per_in" => &mut self.k2_lb_per_in,
            "k2_N_per_m" => &mut self.k2_n_per_m,
            "dbot_in" => &mut self.dbot_in,
            "dbot_m" => &mut self.dbot_m,
            _ => return None,
        })
    }

    /// The file fields given, of any kind, with their values, in the order they are written.
    pub fn given(&self) -> Vec<(&'static str, f64)> {
        let values = [
            self.k_lb_per_in,
            self.k_n_per_m,
            self.k1_lb_per_in,
            self.k1_n_per_m,
            self.k2_lb_per_in,
            self.k2_n_per_m,
            self.dbot_in,
            self.dbot_m,
        ];
        LINEAR.iter().chain(BILINEAR).zip(values).filter_map(|(&f, v)| v.map(|v| (f, v))).collect()
    }
}

impl Serialize for SpringSpec {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (index, name) = match self.kind {
            ModelKind::Linear => (0, VARIANTS[0]),
            ModelKind::Bilinear => (1, VARIANTS[1]),
        };
        let given = self.given();
        let mut v = s.serialize_struct_variant("SpringSpec", index, name, given.len())?;
        for (field, value) in given {
            v.serialize_field(field, &Some(value))?;
        }
        v.end()
    }
}

impl<'de> Deserialize<'de> for SpringSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_enum("SpringSpec", VARIANTS, KindVisitor)
    }
}

struct KindVisitor;

impl<'de> Visitor<'de> for KindVisitor {
    type Value = SpringSpec;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("enum SpringSpec")
    }
    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> std::result::Result<SpringSpec, A::Error> {
        let (Ident(name), variant) = data.variant()?;
        let kind = match name.as_str() {
            "Linear" => ModelKind::Linear,
            "Bilinear" => ModelKind::Bilinear,
            other => return Err(de::Error::unknown_variant(other, VARIANTS)),
        };
        variant.struct_variant(SpringSpec::fields(kind), FieldsVisitor(kind))
    }
}

struct FieldsVisitor(ModelKind);

impl<'de> Visitor<'de> for FieldsVisitor {
    type Value = SpringSpec;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self.0 {
            ModelKind::Linear => "struct variant SpringSpec::Linear",
            ModelKind::Bilinear => "struct variant SpringSpec::Bilinear",
        })
    }
    fn visit_map<M: MapAccess<'de>>(self, mut map: M) -> std::result::Result<SpringSpec, M::Error> {
        let fields = SpringSpec::fields(self.0);
        let mut spec = SpringSpec::empty(self.0);
        while let Some(Ident(key)) = map.next_key()? {
            let Some(&field) = fields.iter().find(|f| **f == key) else {
                return Err(de::Error::unknown_field(&key, fields));
            };
            let slot = spec.slot(field).expect("every kind's fields have a slot");
            if slot.is_some() {
                return Err(de::Error::duplicate_field(field));
            }
            *slot = map.next_value::<Option<f64>>()?;
        }
        Ok(spec)
    }
}
