//! Bounds on the sizes egress computes from user input (steps, samples, rates, durations, the
//! seat-motion grid, rows, runs, segments), checked before anything is allocated, so a mistyped
//! duration is refused (exit 2, with the size asked for and the limit) instead of exhausting memory;
//! and upper bounds on the physical inputs (segment masses, ellipsoid sizes, seat accelerations,
//! friction, belt slack, anchor moves), each justified below by what it guards, so that a unit
//! mistake is refused on input instead of running to nonsense. The limits sit far above every real
//! use: a seat pulse is a fraction of a second, a test record a few seconds at 10-20 kHz.

use crate::{Error, Result};

/// Most samples of one sampled series (a pulse, a test record, a lumped run): 10 million, 16 s at
/// 625 kHz or 1000 s at 10 kHz; a few hundred MB with the arrays that go with them.
pub const MAX_SAMPLES: usize = 10_000_000;

/// Most steps of one multibody run (the pulse phase, every step recorded): 100 000, 10 s at the
/// default 1e-4 s step, about 1.3 GB of record and output files (13 kB per step measured on the
/// default GEBOD/ACES II run).
pub const MAX_STEPS: usize = 100_000;

/// Most runs of one sweep design (factorial cells times hypercube samples): 1 million, about a week of
/// default runs on a 2-core machine; more is a mistyped plan, refused before the design is built.
pub const MAX_RUNS: usize = 1_000_000;

/// Most worker threads of a sweep (`--jobs`).
pub const MAX_JOBS: u64 = 1024;

/// Most steps of the 1 g settle (not recorded step by step): 1 million, 100 s at 1e-4 s.
pub const MAX_SETTLE_STEPS: usize = 1_000_000;

/// Most points of the seat-motion grid (`model::seat_motion`: every sample interval cut into steps of
/// at most 1e-4 s, 112 bytes a point): 2 million, 200 s of pulse, or a 2-million-row record at any rate
/// (about 220 MB). An ejection's catapult and rocket last under 1 s and an ATB run a few seconds; a
/// longer span is a unit mistake (milliseconds written under `time[s]`, which asks for 1e8 points).
pub const MAX_SEAT_GRID_POINTS: usize = 2_000_000;

/// Most segments of one occupant: 100. ATB's arrays hold 30 segments, GEBOD's human 15 and the
/// Hybrid III deck 17; a file with more is not a human body model.
pub const MAX_SEGMENTS: usize = 100;

/// Heaviest segment \[kg\]: 1000. The heaviest person on record weighed about 635 kg, so no segment
/// of a human (the lower torso of GEBOD's heaviest regression is under 60 kg) comes near it, and an
/// ejection seat with its rocket is under 200 kg; more is a unit mistake, not a body.
pub const MAX_SEGMENT_MASS_KG: f64 = 1000.0;

/// Largest semi-axis of a contact ellipsoid \[m\]: 10. A human segment's is under 0.5 m and the
/// largest seat or cockpit ellipsoid in an ATB deck under 1 m; 10 m is beyond any aircraft part an
/// occupant can touch.
pub const MAX_SEMI_AXIS_M: f64 = 10.0;

/// Largest principal moment of inertia of a segment \[kg m^2\]: 1e5, the heaviest segment
/// ([`MAX_SEGMENT_MASS_KG`]) at the largest semi-axis ([`MAX_SEMI_AXIS_M`]) from its C.G. (`m a^2`; a
/// solid ellipsoid has at most 2/5 of it). A human segment's is under 1 kg m^2.
pub const MAX_SEGMENT_MOMENT_KG_M2: f64 = MAX_SEGMENT_MASS_KG * MAX_SEMI_AXIS_M * MAX_SEMI_AXIS_M;

/// Largest distance of a joint or an ellipsoid centre from its segment's C.G. \[m\]: 10, the
/// largest semi-axis ([`MAX_SEMI_AXIS_M`]): a joint farther off is on no part of that segment.
pub const MAX_SEGMENT_OFFSET_M: f64 = MAX_SEMI_AXIS_M;

/// Largest coordinate of a seat, aircraft or ground plane's points \[m\]: 1000. A cockpit is a few
/// metres across and an ATB ground plane lies below the aircraft, within an ejection's altitude
/// reach of a few hundred metres; past 1e150 the plane's normal overflows.
pub const MAX_PLANE_POINT_M: f64 = 1000.0;

/// Largest seat acceleration \[g\] in a pulse (a pulse CSV, a seat table, a tower or parametric
/// pulse, after `pulse_scale`): 500 g. Ejection catapults peak near 20 g, the harshest crash-sled
/// pulses with an occupant near 100 g, so 500 g leaves room for unfiltered spikes of a measured
/// record; beyond it the occupant model (and the DRI, 148 575 at 1e5 g) means nothing.
pub const MAX_SEAT_ACCEL_G: f64 = 500.0;

/// Largest Coulomb friction coefficient \[-\]: 10. Rubber on dry concrete is about 1, webbing on a
/// buckle or a flight suit on a cushion well below; 10 is a typo (or a locked point, which the seat
/// file says with `Locked`).
pub const MAX_FRICTION: f64 = 10.0;

/// Largest positive belt slack \[m\]: 1. A harness with a metre of slack restrains nothing, and the
/// belt law's strain loses its meaning (`--set belt_slack_in=1e308` gives an infinite belt). The
/// negative side is bounded by the belt's own length (`scenario::build::harness`).
pub const MAX_BELT_SLACK_M: f64 = 1.0;

/// Largest move of the belt anchors (`anchor_dx_m`, `anchor_dy_m`, `anchor_dz_m`) \[m\]: 1. An ejection
/// seat is about 0.5 m wide and deep; an anchor moved further is off the seat, not a design variant.
pub const MAX_ANCHOR_MOVE_M: f64 = 1.0;

/// Largest clearance a posture places a segment from a seat plane \[m\] (`--posture`,
/// `posture.*_gap_*`): 0.3 m, more than the head-to-head-pad distance of any seated adult leaning
/// forward; a larger gap is not a seating position but an occupant out of the seat.
pub const MAX_POSTURE_GAP_M: f64 = 0.3;

/// Deepest a seated posture may leave a segment in a plane it is in contact with \[m\]: 25 mm, an
/// inch, where the ACES II "STIFF SURFACES" law (E.2, 860 lb at 1 in) already pushes with 3.8 kN,
/// five times a 50th male's weight; deeper is a segment through the seat, not seated on it.
pub const MAX_SEATED_PENETRATION_M: f64 = 0.025;

/// `value` \[`unit`\] refused when its magnitude exceeds `max` (or it is not finite): the message says
/// the value as given, the bound, and the constant of this file that sets it.
pub fn magnitude(value: f64, max: f64, unit: &str, bound: &str) -> std::result::Result<(), String> {
    if value.is_finite() && value.abs() <= max {
        return Ok(());
    }
    let v = crate::units::readable(value);
    let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    Err(format!("{v}{u} is beyond the bound of +-{max}{u} (limits::{bound})"))
}

/// The number of rows of CSV `text` after its header, refused (naming `file` and the bound) when above
/// [`MAX_SAMPLES`], before any row is parsed.
pub fn csv_rows(file: &str, text: &str) -> Result<usize> {
    let rows = text.lines().skip(1).filter(|l| !l.trim().is_empty()).count();
    if rows > MAX_SAMPLES {
        return Err(Error::input(
            file,
            format!(
                "{rows} rows; egress reads at most {MAX_SAMPLES} samples per series (limits::MAX_SAMPLES)"
            ),
        ));
    }
    Ok(rows)
}

/// The number of intervals of `interval` in `span` (both in the same unit, usually s), refused with an
/// input error naming `what` (the flag or field) when it exceeds `max` or is not a finite count.
pub fn count(what: &str, span: f64, interval: f64, max: usize, unit_hint: &str) -> Result<usize> {
    check(span, interval, max, unit_hint).map_err(|msg| Error::input(what, msg))
}

/// [`count`], with the refusal as a bare message (for callers that name the field their own way).
pub fn check(span: f64, interval: f64, max: usize, unit_hint: &str) -> std::result::Result<usize, String> {
    let n = span / interval;
    if !(n.is_finite() && n >= 0.0) {
        return Err(format!("{span} / {interval} is not a finite number of {unit_hint}"));
    }
    if n > max as f64 {
        return Err(format!(
            "asks for {n:.3e} {unit_hint} ({span} / {interval}); egress allows at most {max} per run: \
             shorten the span or coarsen the interval"
        ));
    }
    Ok(n.ceil() as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_within_the_limit_pass_and_beyond_it_are_refused_before_allocation() {
        assert_eq!(count("--duration", 0.4, 1e-4, MAX_SAMPLES, "samples").unwrap(), 4000);
        let e = count("duration_s", 1e6, 1e-4, MAX_STEPS, "steps").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let msg = e.to_string();
        assert!(
            msg.starts_with("duration_s:") && msg.contains("1.000e10") && msg.contains("100000"),
            "{msg}"
        );
        assert!(count("--rate-hz", 1.0, 0.0, MAX_SAMPLES, "samples").is_err());
        assert!(count("x", f64::NAN, 1.0, MAX_SAMPLES, "samples").is_err());
    }

    #[test]
    fn magnitudes_beyond_a_bound_are_refused_quoting_the_value_as_given() {
        assert!(magnitude(20.0, MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G").is_ok());
        assert!(magnitude(-500.0, MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G").is_ok());
        let m = magnitude(1e5, MAX_SEAT_ACCEL_G, "g", "MAX_SEAT_ACCEL_G").unwrap_err();
        assert!(m.contains("100000 g") && m.contains("MAX_SEAT_ACCEL_G"), "{m}");
        assert!(magnitude(f64::INFINITY, 1.0, "m", "X").is_err());
        let big = format!("time[s],seat_accel[g]\n{}", "1,0\n".repeat(3));
        assert_eq!(csv_rows("f.csv", &big).unwrap(), 3);
    }
}
