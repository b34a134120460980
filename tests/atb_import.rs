//! The ATB deck importer against the hand transcriptions (issue 9, acceptance 1).
//!
//! "Equal" is equality of the deserialized spec structs, field by field, except the free text the
//! deck cannot give: the files' `name`, `source` and `notes`, and the harness belts' `name` (the deck
//! numbers belts only; the importer writes "belt N"). The one other documented exception is the
//! GEBOD occupant's `posture`: a `.ain` body file has no cards G (see `gebod_50m_matches_*`).

use std::path::Path;

use egress::atb::deck::Deck;
use egress::atb::gebod;
use egress::atb::import::{import, Imported};
use egress::io::ron::parse_ron;
use egress::spec::occupant::{OccupantSpec, PostureFrameSpec};
use egress::spec::seat::SeatSpec;

const DECKS: &str = "validation/atb/decks";

fn deck(name: &str) -> Deck {
    Deck::read(&Path::new(DECKS).join(name)).unwrap()
}

fn hand<T: serde::de::DeserializeOwned>(path: &str) -> T {
    parse_ron(path, &std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Blank the free text (names, sources, notes, belt names).
fn occupant_without_text(mut o: OccupantSpec) -> OccupantSpec {
    o.name.clear();
    o.source.clear();
    o.notes.clear();
    o
}

fn seat_without_text(mut s: SeatSpec) -> SeatSpec {
    s.name.clear();
    s.source.clear();
    s.notes.clear();
    if let Some(h) = &mut s.harness {
        for b in &mut h.belts {
            b.name.clear();
        }
    }
    s
}

/// Compare part by part so that a failure names the part.
macro_rules! same_parts {
    ($a:expr, $b:expr, $($f:ident),+) => {{
        $(assert_eq!($a.$f, $b.$f, concat!("`", stringify!($f), "` differs between the importer and the hand file"));)+
        assert_eq!($a, $b);
    }};
}

fn ejection() -> Imported {
    import(&deck("ejection.lin"), None).unwrap()
}

#[test]
fn aces2_seat_matches_the_hand_transcription() {
    let got = seat_without_text(ejection().seat);
    let want = seat_without_text(hand("seats/aces2.ron"));
    same_parts!(
        got,
        want,
        body,
        initial_pose,
        planes,
        extra_ellipsoids,
        functions,
        plane_contacts,
        segment_contacts,
        harness,
        pulse,
        wind
    );
}

#[test]
fn atb_95m_occupant_matches_the_hand_transcription() {
    let got = occupant_without_text(ejection().occupant);
    let want = occupant_without_text(hand("occupants/atb-95m.ron"));
    same_parts!(got, want, segments, joints, torque_functions, posture, spring_neutral);
}

#[test]
fn run_control_is_card_a4() {
    let run = ejection().run;
    // A.4 line 5: 250 outputs every 0.002 s.
    assert_eq!(run.outputs, 250);
    assert_eq!(run.output_interval_s, 0.002);
    assert!((run.end_time_s() - 0.5).abs() < 1e-12);
}

/// `gebod-50m.ron` against `ejection.lin` with the `.ain` body: equal but for the posture, which the
/// `.ain` file cannot give. The hand file's posture is an ESTIMATE by a rule its comment states: the
/// deck's G.3.a pitches less the seat's 13 deg pitch, in the seat frame. That rule is checked here.
#[test]
fn gebod_50m_matches_the_hand_transcription_but_for_its_posture() {
    let body = gebod::read(&Path::new(DECKS).join("gebod-50m.ain")).unwrap();
    let got = import(&deck("ejection.lin"), Some(&body)).unwrap().occupant;
    let want: OccupantSpec = hand("occupants/gebod-50m.ron");
    let (gp, wp) = (got.posture.clone(), want.posture.clone());
    let mut got = occupant_without_text(got);
    let mut want = occupant_without_text(want);
    got.posture = wp.clone();
    want.posture = wp.clone();
    same_parts!(got, want, segments, joints, torque_functions, spring_neutral);

    let PostureFrameSpec::Inertial { seat_yaw_pitch_roll_deg, .. } = gp.frame else {
        panic!("the deck's posture is inertial")
    };
    assert!(matches!(wp.frame, PostureFrameSpec::Seat));
    assert_eq!(gp.orientations.len(), wp.orientations.len());
    for (g, w) in gp.orientations.iter().zip(&wp.orientations) {
        assert_eq!(g.segment, w.segment);
        let re_expressed = g.yaw_pitch_roll_deg[1] - seat_yaw_pitch_roll_deg[1];
        assert!(
            (re_expressed - w.yaw_pitch_roll_deg[1]).abs() < 1e-9,
            "{}: {re_expressed} vs {}",
            g.segment,
            w.yaw_pitch_roll_deg[1]
        );
        assert_eq!(
            [g.yaw_pitch_roll_deg[0], g.yaw_pitch_roll_deg[2]],
            [w.yaw_pitch_roll_deg[0], w.yaw_pitch_roll_deg[2]]
        );
    }
}

/// The files `atb import` writes read back as the specs it made.
#[test]
fn written_files_read_back_equal() {
    let dir = std::env::temp_dir().join(format!("egress-atb-import-{}", std::process::id()));
    let imported = ejection();
    let w = imported.write(&dir, "ejection.lin").unwrap();
    let occ: OccupantSpec = hand(w.occupant.to_str().unwrap());
    let seat: SeatSpec = hand(w.seat.to_str().unwrap());
    assert_eq!(occ, imported.occupant);
    assert_eq!(seat, imported.seat);
    let sc: egress::spec::scenario::ScenarioSpec = hand(w.scenario.to_str().unwrap());
    assert_eq!(sc.duration_s, imported.run.end_time_s());
    assert_eq!(sc.settle_s, 0.0);
    // the scenario names its sibling files relative to itself (a scenario file's paths are read so)
    let folder = w.scenario.parent().unwrap();
    assert_eq!(folder.join(&sc.occupant), w.occupant);
    assert_eq!(folder.join(&sc.seat), w.seat);
    assert_eq!((sc.occupant.as_str(), sc.seat.as_str()), ("occupant.ron", "seat.ron"));
}

/// A deck cut short anywhere before its last card G.3.a (line 453; the H cards after it are not
/// read), or with any one line emptied, is an input error (exit 2), never a panic.
#[test]
fn broken_decks_are_input_errors() {
    let text = std::fs::read_to_string(Path::new(DECKS).join("human.lin")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[452].ends_with("Card G.3.a") && lines[453].contains("Card H.1.a"));
    for k in (0..453).step_by(4) {
        let cut = Deck::parse("cut.lin", &lines[..k].join("\n")).unwrap();
        let Err(e) = import(&cut, None) else { panic!("the deck cut after line {k} imports") };
        assert_eq!(e.exit_code(), 2, "cut after line {k}: {e}");
        assert!(e.to_string().starts_with("cut.lin"), "cut after line {k}: {e}");
        let mut emptied = lines.clone();
        emptied[k] = "";
        if let Err(e) = import(&Deck::parse("emptied.lin", &emptied.join("\n")).unwrap(), None) {
            assert_eq!(e.exit_code(), 2, "line {} emptied: {e}", k + 1);
        }
    }
}
