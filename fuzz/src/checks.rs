//! One check per fuzz target. Each feeds the bytes to a parser the way a user's file goes through
//! it (parse, then validate) and panics when the input contract breaks:
//! - a parser panics, overflows or never returns (libFuzzer reports it; proptest sees the panic);
//! - an error's message does not name the input (the file name given, or `--set` and the key);
//! - an accepted input yields a model that breaks its documented invariants (a non-finite or
//!   non-positive value where the model promises one, indices out of range, time not increasing).
//!
//! Each returns how many of its parse-and-validate stages accepted the input (the harness checks
//! that the project's own files reach the accepting paths).
//!
//! Used by the cargo-fuzz targets in `fuzz/fuzz_targets/` and, through `#[path]`, by
//! `tests/fuzz_harness.rs`, so both run exactly the same code. Bytes that are not UTF-8 are read
//! lossily (a file that is not UTF-8 never reaches these parsers: the path readers refuse it first).

use std::borrow::Cow;

use egress::atb::deck::Deck;
use egress::atb::gebod;
use egress::atb::import::import;
use egress::io::testdata::{parse_csv, parse_pulse_csv, TestRecord};
use egress::lumped::model::{Bottoming, LumpedModel, Spring};
use egress::model::body::{Ellipsoid, Occupant, Seat, Segment};
use egress::model::load::{load_occupant_str, load_seat_str};
use egress::model::validate;
use egress::spec::scenario::ScenarioSpec;
use egress::Error;

/// The file name the CSV parsers are given.
pub const CSV_FILE: &str = "fuzz-input.csv";
/// The file name the occupant parser is given.
pub const OCCUPANT_FILE: &str = "fuzz-occupant.ron";
/// The file name the seat parser is given.
pub const SEAT_FILE: &str = "fuzz-seat.ron";
/// The file name the lumped parser is given.
pub const LUMPED_FILE: &str = "fuzz-lumped.ron";
/// The name `ScenarioSpec::validate` is given after the `--set` overrides.
pub const SET_SCENARIO: &str = "fuzz-scenario";
/// The file name the ATB deck reader is given.
pub const DECK_FILE: &str = "fuzz-deck.lin";
/// The file name the GEBOD body reader is given.
pub const BODY_FILE: &str = "fuzz-body.ain";
/// Most `--set` overrides read from one input (one a line).
pub const MAX_SET_LINES: usize = 64;

fn text(data: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// [`assert_names`], then 0 (no stage accepted).
fn rejected(e: &Error, what: &str) -> usize {
    assert_names(e, what);
    0
}

/// The message of `e` names `what` and says something beyond it.
pub fn assert_names(e: &Error, what: &str) {
    let m = e.to_string();
    assert!(m.contains(what), "the error does not name `{what}`: {m}");
    assert!(m.len() > what.len() + 2, "the error names `{what}` but says nothing more: {m}");
}

fn finite(what: &str, xs: impl IntoIterator<Item = f64>) {
    for x in xs {
        assert!(x.is_finite(), "{what}: non-finite value {x} accepted");
    }
}

fn positive(what: &str, x: f64) {
    assert!(x.is_finite() && x > 0.0, "{what}: {x} accepted where > 0 is promised");
}

/// The CSV test-data reader: the response-required and the pulse variant on the same text.
pub fn csv(data: &[u8]) -> usize {
    let text = text(data);
    let with_response = parse_csv(CSV_FILE, "fuzz-input", &text);
    let pulse = parse_pulse_csv(CSV_FILE, "fuzz-input", &text);
    let mut accepted = 0;
    for (need_response, r) in [(true, with_response), (false, pulse)] {
        match r {
            Ok(rec) => {
                check_record(&rec, need_response);
                accepted += 1;
            }
            Err(e) => assert_names(&e, CSV_FILE),
        }
    }
    accepted
}

fn check_record(rec: &TestRecord, need_response: bool) {
    let n = rec.time_s.len();
    assert!(n >= 2, "a record of {n} samples accepted");
    finite("time", rec.time_s.iter().copied());
    assert!(rec.time_s.windows(2).all(|w| w[1] > w[0]), "time not strictly increasing");
    assert_eq!(rec.seat_accel_mps2.len(), n);
    finite("seat_accel", rec.seat_accel_mps2.iter().copied());
    if need_response {
        assert!(rec.occupant_accel_mps2.is_some() || rec.cg_disp_m.is_some(), "no response column");
    }
    for col in [&rec.occupant_accel_mps2, &rec.cg_disp_m].into_iter().flatten() {
        assert_eq!(col.len(), n);
        finite("response", col.iter().copied());
    }
}

/// The RON occupant parser and validator.
pub fn occupant(data: &[u8]) -> usize {
    match load_occupant_str(OCCUPANT_FILE, &text(data)) {
        Ok(o) => {
            check_occupant(&o);
            1
        }
        Err(e) => rejected(&e, OCCUPANT_FILE),
    }
}

/// The RON seat parser and validator.
pub fn seat(data: &[u8]) -> usize {
    match load_seat_str(SEAT_FILE, &text(data)) {
        Ok(s) => {
            check_seat(&s);
            1
        }
        Err(e) => rejected(&e, SEAT_FILE),
    }
}

fn check_ellipsoid(what: &str, e: &Ellipsoid) {
    for a in e.semi_axes_m.iter() {
        positive(what, *a);
    }
    finite(what, e.centre_m.iter().copied());
    finite(what, e.orientation.matrix().iter().copied());
}

fn check_segment(s: &Segment) {
    positive(&s.name, s.mass_kg);
    for m in s.principal_moments_kg_m2.iter() {
        positive(&s.name, *m);
    }
    finite(&s.name, s.inertia_kg_m2.iter().copied());
    finite(&s.name, s.principal_axes.matrix().iter().copied());
    check_ellipsoid(&s.name, &s.ellipsoid);
}

fn check_occupant(o: &Occupant) {
    let n = o.segments.len();
    assert!(n > 0 && o.root < n, "root {} of {n} segments", o.root);
    o.segments.iter().for_each(check_segment);
    for j in &o.joints {
        assert!(j.parent < n && j.child < n, "joint {} out of range", j.name);
        finite(&j.name, j.location_in_parent_m.iter().chain(j.location_in_child_m.iter()).copied());
    }
    let mut order = o.joint_order.clone();
    order.sort_unstable();
    assert!(order.iter().copied().eq(0..o.joints.len()), "joint_order is not a permutation");
    assert_eq!(o.posture.orientations.len(), n);
    finite("posture", o.cg_in_seat_frame(&o.posture).iter().copied());
}

fn check_seat(s: &Seat) {
    check_segment(&s.body);
    finite(
        "initial pose",
        s.initial_pose.position_m.iter().chain(s.initial_pose.velocity_m_s.iter()).copied(),
    );
    for p in &s.planes {
        finite(&p.name, p.origin_m.iter().chain(p.edge_a_m.iter()).chain(p.edge_b_m.iter()).copied());
        assert!((p.normal.norm() - 1.0).abs() < 1e-9, "plane {}: normal not a unit vector", p.name);
    }
    for e in &s.extra_ellipsoids {
        check_ellipsoid(&e.segment, &e.ellipsoid);
    }
}

/// The RON lumped-parameter parser and validator.
pub fn lumped(data: &[u8]) -> usize {
    match LumpedModel::from_ron_str(LUMPED_FILE, &text(data)) {
        Ok(m) => {
            positive("mass_kg", m.mass_kg);
            match m.spring {
                Spring { k1: k, bottoming: None } => positive("k", k),
                Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                    positive("k1", k1);
                    positive("k2", k2);
                    positive("dbot", dbot);
                }
            }
            assert!(m.damping_ratio.is_finite() && m.damping_ratio >= 0.0);
            positive("omega1", m.omega1());
            1
        }
        Err(e) => rejected(&e, LUMPED_FILE),
    }
}

/// The `--set` parser: each line one override, applied in order to the default scenario, then the
/// scenario's validation.
pub fn set(data: &[u8]) -> usize {
    let text = text(data);
    let mut spec = ScenarioSpec::default_for("gebod-50m", "aces2");
    let mut accepted = 0;
    for kv in text.split('\n').take(MAX_SET_LINES) {
        match spec.set(kv) {
            Ok(()) => accepted += 1,
            Err(e) => {
                assert_names(&e, "--set");
                if let Some((k, _)) = kv.split_once('=') {
                    assert_names(&e, k.trim());
                }
            }
        }
    }
    match spec.validate(SET_SCENARIO) {
        Ok(()) => {
            assert!(spec.dt_s > 0.0 && spec.dt_s <= 1e-3, "dt_s = {} accepted", spec.dt_s);
            positive("duration_s", spec.duration_s);
            assert!(spec.settle_s >= 0.0 && spec.settle_max_s >= spec.settle_s);
            finite("settle_max_s", [spec.settle_max_s]);
            positive("cushion_scale", spec.cushion_scale);
            assert!(spec.pitch_deg.values().all(|d| d.abs() <= 90.0));
            assert!(spec.wind_every_steps >= 1);
            accepted + 1
        }
        Err(e) => accepted + rejected(&e, SET_SCENARIO),
    }
}

/// The ATB readers on the same text: the GEBOD body file (`.ain`), and the deck (`.lin`) imported
/// and its occupant and seat validated, as `egress atb import` and `simulate --atb` take them.
pub fn atb(data: &[u8]) -> usize {
    let text = text(data);
    let body = match gebod::parse(BODY_FILE, &text) {
        Ok(_) => 1,
        Err(e) => rejected(&e, BODY_FILE),
    };
    let deck = match Deck::parse(DECK_FILE, &text).and_then(|d| import(&d, None)) {
        Ok(imported) => {
            finite("end time", [imported.run.end_time_s()]);
            let occupant = match validate::occupant(DECK_FILE, &imported.occupant) {
                Ok(o) => {
                    check_occupant(&o);
                    1
                }
                Err(e) => rejected(&e, DECK_FILE),
            };
            let seat = match validate::seat(DECK_FILE, &imported.seat) {
                Ok(s) => {
                    check_seat(&s);
                    1
                }
                Err(e) => rejected(&e, DECK_FILE),
            };
            1 + occupant + seat
        }
        Err(e) => rejected(&e, DECK_FILE),
    };
    body + deck
}
