//! An ATB deck -> egress's occupant, seat and run specs, by the rules the hand transcriptions
//! (`seats/aces2.ron`, `occupants/atb-95m.ron`) follow; `validation/atb/cards.md` tables them card by
//! card. A card or field value egress does not model is refused ([`crate::Error::Input`], exit 2)
//! with the deck line, the card and the field. What it makes is then checked as `simulate` checks
//! the files when it loads them ([`crate::model::validate`]); a value that check refuses is reported
//! at its deck line, card and field too ([`crate::atb::origin`]), and nothing is written.
//!
//! Segment numbers follow ATB: body segments 1..NSEG (B.2), then the vehicles' new segments (C.2.a
//! driven segment NVEH + 1, or 0 for the primary vehicle, which ends card group C), then the ground
//! (NVEH + 1 after the last vehicle). The seat is the one vehicle with a prescribed motion that the
//! contacts, belts or wind use; a used vehicle at constant velocity is the aircraft (planes fixed in
//! it are `Aircraft` planes); the wind plane's segment must be the ground.
//!
//! The reader goes card group by card group, one file each: `header.rs` (cards A), `segments.rs`
//! (B), `vehicles.rs` (C), `planes.rs` (D, and the order of cards D-G), `functions.rs` (E.1-E.4),
//! `wind.rs` (E.6, F.7), `torque.rs` (E.7), `contacts.rs` (F.1, F.3), `harness.rs` (F.8),
//! `posture.rs` (G and the occupant spec), `seat.rs` (the seat spec); `reader.rs` holds the reader's
//! state and what the cards after C share (segment numbers, ellipsoids, function units, plane
//! owners).

mod contacts;
mod fields;
mod functions;
mod harness;
mod header;
mod planes;
mod posture;
mod reader;
mod seat;
mod segments;
mod torque;
mod vehicles;
mod wind;

use std::collections::BTreeMap;

use crate::atb::body::Body;
use crate::atb::deck::Deck;
use crate::atb::origin::Origins;
use crate::model::validate;
use crate::spec::occupant::OccupantSpec;
use crate::spec::seat::SeatSpec;
use crate::Result;
use header::{read_a, RunControl};
use reader::Reader;
use segments::read_b;
use vehicles::read_c;

/// What a deck makes: the occupant, the seat, and how ATB runs it.
#[derive(Debug, Clone)]
pub struct Imported {
    /// Card A.1.b, the deck's title.
    pub title: String,
    /// The occupant (body segments other than the seat's, their joints, E.7 functions, posture).
    pub occupant: OccupantSpec,
    /// The seat: its segment, motion, planes, ellipsoids, functions, contacts, harness, wind.
    pub seat: SeatSpec,
    /// Card A.4.
    pub run: RunControl,
    /// Whether a GEBOD body replaced the deck's occupant (its cards G were not written for it).
    pub body_replaced: bool,
}

/// Read a `.lin` deck into specs. `body` (a GEBOD `.ain` body) replaces the deck occupant's segments
/// and joints; its segments must carry the deck occupant's names in the deck's order.
pub fn import(deck: &Deck, body: Option<&Body>) -> Result<Imported> {
    let mut cur = deck.cursor();
    let (title, run) = read_a(&mut cur)?;
    let (deck_body, places) = read_b(&mut cur)?;
    let nseg = deck_body.segments.len();
    let (vehicles, ground) = read_c(&mut cur, nseg)?;
    let mut r = Reader {
        file: deck.file.clone(),
        body: deck_body,
        places,
        occupant_origins: Origins::default(),
        seat_origins: Origins::default(),
        vehicles,
        ground,
        seat: None,
        extra_ids: Vec::new(),
        extra_uses: BTreeMap::new(),
        roles: BTreeMap::new(),
        owners: BTreeMap::new(),
        cur,
    };
    let (occupant, seat) = r.read_rest(body)?;
    // what `simulate` checks when it loads the files, reported at the cards the values came from
    let occ = r.occupant_origins.check(&r.file, "occupant", validate::occupant(&r.file, &occupant))?;
    let st = r.seat_origins.check(&r.file, "seat", validate::seat(&r.file, &seat))?;
    let imported = Imported { title, occupant, seat, run, body_replaced: body.is_some() };
    // and what it builds from them (force laws, friction, belts, motion): errors name the deck and
    // the contact, belt or function (the built model keeps no card lines)
    let deck = std::path::Path::new(&r.file);
    crate::scenario::build::build_from(&imported.scenario(deck, deck), &r.file, occ, st)?;
    Ok(imported)
}

/// Read the deck at `deck` and, when given, the GEBOD body file at `body`, and import them.
pub fn import_deck(deck: &std::path::Path, body: Option<&std::path::Path>) -> Result<Imported> {
    let body = body.map(crate::atb::gebod::read).transpose()?;
    import(&Deck::read(deck)?, body.as_ref())
}
