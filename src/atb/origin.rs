//! Where each field of an imported occupant or seat came from. The importer checks what it makes
//! with the validation `simulate` applies when it loads the files ([`crate::model::validate`]); what
//! that validation refuses names a field of the spec (`segments[0].weight_lb`), which [`Origins`]
//! turns into the deck line, the card and the card's field that gave the value
//! (`ejection.lin:8: card B.2.a field 2 (segment LT weight = -34.77): ...`).
//!
//! An origin covers the spec fields under a dotted path (`segments[0].`) and comes with a table of
//! [`Field`]s saying which card fields each of them was read from; the longest matching path wins,
//! so a joint's `resistance.flexure.` (card B.4.a) overrides the joint's own card B.3.a.

use crate::atb::deck::{field_message, Card};
use crate::{Error, Result};

/// A card as read, kept for errors: its file, name, line and fields.
#[derive(Debug, Clone)]
pub struct Place {
    file: String,
    card: String,
    line: Option<usize>,
    /// Each field's line and text as written; empty for a fixed-column card (a GEBOD `.ain` file),
    /// whose fields are not numbered.
    fields: Vec<(usize, String)>,
}

impl Place {
    /// A card of a list-directed deck.
    pub fn of(c: &Card) -> Place {
        Place { file: c.file().to_string(), card: c.card.clone(), line: Some(c.line), fields: c.written() }
    }

    /// A fixed-column card (a GEBOD body file's), at `line` when known.
    pub fn fixed(file: &str, card: &str, line: Option<usize>) -> Place {
        Place { file: file.to_string(), card: card.to_string(), line, fields: Vec::new() }
    }

    /// An input error about `fields` (0-based; empty: the card as a whole), which hold `what`.
    fn error(&self, fields: std::ops::Range<usize>, what: &str, msg: &str) -> Error {
        let end = fields.end.min(self.fields.len());
        let (line, text) = if fields.start < end {
            let values: Vec<&str> = self.fields[fields.start..end].iter().map(|(_, t)| t.as_str()).collect();
            (
                Some(self.fields[fields.start].0),
                field_message(&self.card, fields.start..end, &format!("{what} = {}", values.join(" ")), msg),
            )
        } else {
            (self.line, format!("card {} ({what}): {msg}", self.card))
        };
        match line {
            Some(l) => Error::input_at(&self.file, l, text),
            None => Error::input(&self.file, text),
        }
    }
}

/// Spec fields below an origin's path, and the card fields they were read from.
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// The start of the spec field's path below the origin's (`weight_lb`, `ellipsoid.semi_axes_in`,
    /// `` for every field).
    pub key: &'static str,
    /// First card field, 0-based.
    pub first: usize,
    /// Number of card fields (a vector's 3; [`REST`]: to the card's end; 0: the card as a whole).
    /// An element `[k]` of a spec vector names card field `first + k`.
    pub count: usize,
    /// What the fields hold.
    pub what: &'static str,
}

/// [`Field::count`] of fields that run to the card's end (a table row's values).
pub const REST: usize = usize::MAX / 2;

/// Shorthand for a [`Field`].
pub const fn field(key: &'static str, first: usize, count: usize, what: &'static str) -> Field {
    Field { key, first, count, what }
}

/// One origin: the spec fields under `path` came from `place`, which gives `label`'s values. Several
/// origins may share a path (tables that more than one card uses).
#[derive(Debug, Clone)]
struct Origin {
    path: String,
    place: Place,
    label: String,
    table: &'static [Field],
    /// Added to the table's field numbers (torsion on a B.4.a card, the k-th pair of an F.7.c card).
    offset: usize,
}

/// The origins of one spec's fields (the occupant's or the seat's).
#[derive(Debug, Clone, Default)]
pub struct Origins(Vec<Origin>);

/// The index `k` of a leading `...[k]` in `rest`, when `rest` names a vector's element.
fn element(rest: &str) -> Option<usize> {
    let open = rest.find('[')?;
    let close = open + rest[open..].find(']')?;
    rest[open + 1..close].parse().ok()
}

impl Origins {
    /// The spec fields under `path` (e.g. `segments[0].`) came from `place`, which gives the values
    /// of `label` (e.g. `segment LT`); `table` says from which of its fields.
    pub fn add(
        &mut self,
        path: impl Into<String>,
        place: &Place,
        label: impl Into<String>,
        table: &'static [Field],
    ) {
        self.add_shifted(path, place, label, table, 0);
    }

    /// [`Self::add`] with the table's field numbers shifted by `offset`.
    pub fn add_shifted(
        &mut self,
        path: impl Into<String>,
        place: &Place,
        label: impl Into<String>,
        table: &'static [Field],
        offset: usize,
    ) {
        self.0.push(Origin { path: path.into(), place: place.clone(), label: label.into(), table, offset });
    }

    /// `checked` (the validation of the `what` imported from `deck`) with a refused field named by
    /// its deck line, card and field; a field with no known origin is named as the spec's.
    pub fn check<T>(&self, deck: &str, what: &str, checked: Result<T>) -> Result<T> {
        match checked {
            Ok(v) => Ok(v),
            Err(Error::Invalid { field, msg, .. }) => Err(self.locate(deck, what, &field, &msg)),
            Err(e) => Err(e),
        }
    }

    fn locate(&self, deck: &str, what: &str, path: &str, msg: &str) -> Error {
        let spec_field = format!("the imported {what}'s field `{path}`");
        let Some(longest) = self.0.iter().filter(|o| path.starts_with(&o.path)).map(|o| o.path.len()).max()
        else {
            return Error::input(deck, format!("{spec_field}: {msg}"));
        };
        // the origins of the item (several tables may share its path), the longest key among theirs
        let item: Vec<&Origin> =
            self.0.iter().filter(|o| o.path.len() == longest && path.starts_with(&o.path)).collect();
        let rest = &path[longest..];
        let found = item
            .iter()
            .flat_map(|o| o.table.iter().filter(|f| rest.starts_with(f.key)).map(move |f| (*o, f)))
            .max_by_key(|(_, f)| f.key.len());
        let Some((o, f)) = found else {
            return item[0].place.error(0..0, &item[0].label, &format!("{msg} ({spec_field})"));
        };
        let first = o.offset + f.first;
        let fields = match element(&rest[f.key.len()..]) {
            Some(k) if f.count > 1 && k < f.count => first + k..first + k + 1,
            _ => first..first + f.count,
        };
        o.place.error(fields, &format!("{} {}", o.label, f.what), msg)
    }
}

/// Card B.2.a: a segment (its `SegmentSpec`).
pub const B2A: &[Field] = &[
    field("name", 0, 1, "name"),
    field("weight_lb", 1, 1, "weight"),
    field("principal_moments_lb_in_s2", 2, 3, "principal moments Ixx, Iyy, Izz"),
    field("ellipsoid.semi_axes_in", 5, 3, "ellipsoid semi-axes"),
    field("ellipsoid.centre_in", 8, 3, "ellipsoid centre"),
];

/// The first segment's card B.2.a as the origin of the root segment (`segments`: egress's root is
/// `LT`).
pub const B2A_ROOT: &[Field] = &[field("", 0, 1, "name")];

/// Card B.1 as the origin of the joints' tree (`joints`).
pub const B1_JOINTS: &[Field] = &[field("", 1, 1, "joints")];

/// Card B.3.a: a joint.
pub const B3A: &[Field] = &[
    field("name", 0, 1, "name"),
    field("parent", 1, 1, "Seg JNT"),
    field("kind", 2, 1, "joint type"),
    field("location_in_parent_in", 3, 3, "location in Seg JNT"),
    field("location_in_child_in", 6, 3, "location in Seg J+1"),
];

/// Card B.4.a: a joint's flexure spring (its torsion: the same, shifted by 5).
pub const B4A: &[Field] = &[
    field("torque_function", 0, 1, "linear (a joint-torque function)"),
    field("linear_lb_in_per_deg", 0, 1, "linear"),
    field("quadratic_lb_in_per_deg2", 1, 1, "quadratic"),
    field("cubic_lb_in_per_deg3", 2, 1, "cubic"),
    field("energy_dissipation", 3, 1, "energy dissipation"),
    field("stop_deg", 4, 1, "stop"),
];

/// Card B.5.a: a joint's viscous and Coulomb friction.
pub const B5A: &[Field] = &[
    field("viscous_lb_in_s_per_deg", 0, 1, "viscous"),
    field("coulomb_lb_in", 1, 1, "Coulomb"),
    field("coulomb_full_speed_deg_s", 2, 1, "Coulomb full-friction angular velocity"),
];

/// Cards E.7.a-d: a joint-torque function's id, D values, sizes and one row.
pub const E7A: &[Field] = &[field("", 0, 1, "function id")];
/// See [`E7A`].
pub const E7B: &[Field] = &[field("", 0, 5, "D0..D4")];
/// See [`E7A`].
pub const E7C: &[Field] =
    &[field("n_theta", 0, 1, "NTHETA"), field("n_phi", 1, 1, "NPHI"), field("rows", 1, 1, "NPHI")];
/// See [`E7A`].
pub const E7D: &[Field] = &[
    field("dead_band", 0, 1, "theta0"),
    field("torque", 1, REST, "torque"),
    field("polynomial", 1, REST, "coefficient"),
    field("phi_deg", 0, 0, "azimuth"),
];

/// Cards G.2 (the root's position) and G.3.a (a segment's orientation).
pub const G2: &[Field] = &[field("", 0, 3, "position")];
/// See [`G2`].
pub const G3A: &[Field] = &[field("", 0, 3, "rotations")];

/// Card C.2.a as the origin of the seat's motion table.
pub const C2A: &[Field] = &[
    field("rows_s_g_deg_s2", 8, 1, "interpolated points"),
    field("rows_s_g_deg_s2[", 10, 1, "interval (the rows' times)"),
    field("interpolation", 8, 1, "interpolated points"),
];

/// Card D.2.a: a plane (its points: cards D.2.b-d).
pub const D2A: &[Field] =
    &[field("id", 0, 1, "plane id"), field("points_in", 0, 0, "points, cards D.2.b-D.2.d")];

/// Card D.5: an extra ellipsoid.
pub const D5: &[Field] = &[
    field("id", 0, 1, "ellipsoid id"),
    field("semi_axes_in", 1, 3, "semi-axes"),
    field("centre_in", 4, 3, "centre"),
    field("yaw_pitch_roll_deg", 7, 3, "yaw, pitch, roll"),
];

/// Cards E.1-E.4: a function's id, D values, and its form's card (E.2 for a constant or a
/// polynomial's range, E.4.a for a table with no point, E.4.b for a table's points).
pub const E1: &[Field] = &[field("id", 0, 1, "function id"), field("name", 1, 1, "title")];
/// See [`E1`].
pub const E2_D4: &[Field] = &[field("", 4, 1, "D4")];
/// See [`E1`].
pub const E2_CONSTANT: &[Field] = &[field("", 2, 1, "D2 (the constant)")];
/// See [`E1`].
pub const E2_RANGE: &[Field] = &[field("", 0, 2, "D0, D1 (x from, to)")];
/// See [`E1`].
pub const E4A: &[Field] = &[field("", 0, 1, "number of points")];
/// See [`E1`].
pub const E4B: &[Field] = &[field("", 0, 0, "points")];

/// Cards F.1.b and F.3.b: a contact's force law F1-F4 and friction (fields 5-9 of both).
pub const CONTACT_LAW: &[Field] = &[
    field("law.force", 4, 1, "F1"),
    field("law.f1", 4, 1, "F1"),
    field("law.spike", 5, 1, "F2"),
    field("law.f2", 5, 1, "F2"),
    field("law.r", 6, 1, "F3"),
    field("law.f3", 6, 1, "F3"),
    field("law.g", 7, 1, "F4"),
    field("law.f4", 7, 1, "F4"),
    field("friction", 8, 1, "friction"),
];

/// Card F.1.b: a plane contact (with [`CONTACT_LAW`]).
pub const F1B: &[Field] = &[
    field("plane", 0, 1, "plane"),
    field("segment", 2, 1, "contact segment"),
    field("ellipsoid", 3, 1, "ellipsoid"),
    field("edge_test", 9, 1, "edge test"),
];

/// Card F.3.b: a segment contact (with [`CONTACT_LAW`]).
pub const F3B: &[Field] = &[
    field("segment_a", 0, 1, "segment A"),
    field("ellipsoid_a", 1, 1, "ellipsoid A"),
    field("segment_b", 2, 1, "segment B"),
    field("ellipsoid_b", 3, 1, "ellipsoid B"),
];

/// Cards F.8.a-d: the harness, a belt's points count (F.8.b, shifted to the belt), a belt, a point.
pub const F8A: &[Field] = &[
    field("max_iterations", 5, 1, "max iterations"),
    field("strain_tolerance", 6, 1, "max strain convergence"),
];
/// See [`F8A`].
pub const F8B: &[Field] = &[field("", 0, 1, "points per belt")];
/// See [`F8A`].
pub const F8C: &[Field] = &[
    field("force_strain", 0, 1, "F1"),
    field("r", 2, 1, "F3"),
    field("g", 3, 1, "F4"),
    field("initial_slack_in", 5, 1, "initial slack"),
];
/// See [`F8A`].
pub const F8D1: &[Field] = &[
    field("segment", 0, 1, "segment"),
    field("surface", 1, 1, "ellipsoid"),
    field("friction", 8, 1, "friction"),
    field("location_in", 9, 3, "location"),
];

/// Cards E.6.a-d: a wind function's id, its velocity law, its table's size and a row (shifted to it).
pub const E6A: &[Field] = &[field("", 0, 1, "function id")];
/// See [`E6A`].
pub const E6B: &[Field] = &[
    field("specific_heat_ratio", 0, 1, "specific heats"),
    field("sound_speed_in_s", 1, 1, "sound speed"),
    field("pressure_psi", 2, 1, "absolute pressure"),
    field("velocity_segment", 3, 1, "velocity segment"),
];
/// See [`E6A`].
pub const E6C: &[Field] = &[field("", 0, 1, "number of time points")];
/// See [`E6A`].
pub const E6D: &[Field] = &[field("", 0, 1, "time")];

/// Cards F.7.b (a wind allocation) and F.7.c (a blocker pair, shifted to it).
pub const F7B: &[Field] = &[
    field("segment", 0, 1, "contact segment"),
    field("ellipsoid", 1, 1, "ellipsoid"),
    field("plane", 3, 1, "wind plane"),
    field("pressure", 4, 1, "wind function"),
    field("drag", 5, 1, "drag coefficient function"),
    field("blockers", 6, 1, "blocking"),
];
/// See [`F7B`].
pub const F7C: &[Field] =
    &[field("segment", 0, 1, "blocking segment"), field("ellipsoid", 1, 1, "blocking ellipsoid")];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atb::deck::Deck;

    /// What `o` makes of a validation error on spec field `field`.
    fn located(o: &Origins, field: &str) -> String {
        o.check("deck.lin", "occupant", Err::<(), _>(Error::invalid("ignored", field, "bad")))
            .unwrap_err()
            .to_string()
    }

    const ROW: &[Field] = &[field("torque", 1, REST, "torque")];

    #[test]
    fn the_longest_path_and_key_win_and_an_element_narrows_to_its_field() {
        let d =
            Deck::parse("d.lin", "1 2 3 4 5 6 7 8 9 10 Card B.4.a\n 7 8 9\n 10 -11 12 Card B.5.a\n").unwrap();
        let mut c = d.cursor();
        let (b4, b5) = (Place::of(&c.card("B.4.a").unwrap()), Place::of(&c.values("B.5.a", 6).unwrap()));
        let mut o = Origins::default();
        o.add("joints[0].resistance.", &b5, "joint P", B5A);
        o.add("joints[0].resistance.flexure.", &b4, "joint P flexure", B4A);
        o.add_shifted("joints[0].resistance.torsion.", &b4, "joint P torsion", B4A, 5);
        o.add("joints[0].row.", &b5, "row", ROW);
        let e = |f: &str| located(&o, f);
        assert_eq!(
            e("joints[0].resistance.flexure.stop_deg"),
            "d.lin:1: card B.4.a field 5 (joint P flexure stop = 5): bad"
        );
        assert_eq!(
            e("joints[0].resistance.torsion.stop_deg"),
            "d.lin:1: card B.4.a field 10 (joint P torsion stop = 10): bad"
        );
        assert_eq!(
            e("joints[0].resistance.coulomb_lb_in"),
            "d.lin:2: card B.5.a field 2 (joint P Coulomb = 8): bad"
        );
        // a row's element k is field first + k, on its own line; the whole row without an index
        assert_eq!(e("joints[0].row.torque_lb_in[3]"), "d.lin:3: card B.5.a field 5 (row torque = -11): bad");
        assert_eq!(
            e("joints[0].row.torque_lb_in"),
            "d.lin:2: card B.5.a fields 2-6 (row torque = 8 9 10 -11 12): bad"
        );
        // a field the table does not name: the card, with the spec's field; no origin: the deck
        assert_eq!(
            e("joints[0].resistance.flexure.other"),
            "d.lin:1: card B.4.a (joint P flexure): bad (the imported occupant's field `joints[0].resistance.flexure.other`)"
        );
        assert_eq!(e("joints[1].name"), "deck.lin: the imported occupant's field `joints[1].name`: bad");
        // `joints[1` is not a prefix match for `joints[10`
        o.add("joints[1].", &b4, "joint W", B3A);
        assert_eq!(
            located(&o, "joints[10].name"),
            "deck.lin: the imported occupant's field `joints[10].name`: bad"
        );
        // other errors pass through, success is success
        assert!(o.check("deck.lin", "occupant", Ok(())).is_ok());
        let io = o.check::<()>("deck.lin", "occupant", Err(Error::Numerical("x".into()))).unwrap_err();
        assert!(matches!(io, Error::Numerical(_)));
    }

    #[test]
    fn a_fixed_column_card_is_named_without_field_numbers() {
        let mut o = Origins::default();
        o.add("segments[0].", &Place::fixed("b.ain", "B.2", Some(2)), "segment LT", B2A);
        o.add("joints[0].resistance.", &Place::fixed("b.ain", "B.5", None), "joint P", B5A);
        let e = |f: &str| located(&o, f);
        assert_eq!(e("segments[0].weight_lb"), "b.ain:2: card B.2 (segment LT weight): bad");
        assert_eq!(
            e("joints[0].resistance.viscous_lb_in_s_per_deg"),
            "b.ain: card B.5 (joint P viscous): bad"
        );
    }
}
