//! The harness: seat anchors and belts through their points in the initial posture, with their
//! laws, point friction, surfaces for lift-off, and slack (or the slack a pretension needs).

use nalgebra::Matrix3;

use super::laws::seat_function;
use crate::forces::belt::{BeltLaw, BeltSurface};
use crate::forces::contact::ForceLaw;
use crate::forces::function::ForceFunction;
use crate::model::assembly::desc::{BeltDesc, BeltPointDesc, SeatAnchor};
use crate::model::body::{Occupant, Posture, Seat};
use crate::spec::scenario::ScenarioSpec;
use crate::{Error, Result};

/// The harness: seat anchors and belts (reference lengths from the posture).
pub(super) fn harness(
    spec: &ScenarioSpec,
    occ: &Occupant,
    seat: &Seat,
    posture: &Posture,
    src: &str,
    notes: &mut Vec<String>,
) -> Result<(Vec<SeatAnchor>, Vec<BeltDesc>)> {
    let pos = occ.segment_positions_m(posture);
    let mut anchors = Vec::new();
    let mut belts = Vec::new();
    if let Some(h) = &seat.harness {
        for b in &h.belts {
            let mut pts = Vec::new();
            let mut xs = Vec::new();
            let mut surfaces = Vec::new();
            for (i, p) in b.points.iter().enumerate() {
                if p.segment == seat.body.name {
                    let name = format!("{}#{i}", b.name);
                    anchors.push(SeatAnchor { name: name.clone(), point: p.location_m });
                    pts.push(BeltPointDesc::Seat(name));
                    xs.push(p.location_m);
                    surfaces.push(None);
                } else {
                    let si = occ.segment_index(&p.segment).ok_or_else(|| {
                        Error::invalid(
                            &spec.seat,
                            format!("belt {}", b.name),
                            format!("no segment `{}`", p.segment),
                        )
                    })?;
                    let x = p.in_segment_m(&occ.segments[si].ellipsoid).ok_or_else(|| {
                        Error::invalid(&spec.seat, format!("belt {} point {i}", b.name), format!("location at the centre of {}'s ellipsoid: no radial projection onto its surface", p.segment))
                    })?;
                    let e = &occ.segments[si].ellipsoid;
                    surfaces.push(p.on_ellipsoid.then(|| {
                        let o = e.orientation.matrix();
                        BeltSurface {
                            centre_m: e.centre_m,
                            form: o
                                * Matrix3::from_diagonal(&e.semi_axes_m.map(|a| 1.0 / (a * a)))
                                * o.transpose(),
                        }
                    }));
                    pts.push(BeltPointDesc::Body(p.segment.clone(), x));
                    xs.push(pos[si] + posture.orientations[si] * x);
                }
            }
            let friction = b.points.iter().map(|p| p.friction).collect();
            let f = |i: usize| seat_function(seat, &spec.seat, i, 1.0);
            let stretch = seat_function(seat, &spec.seat, b.force_strain, spec.belt_stiffness_scale)?;
            let spans = BeltLaw::span_lengths(&xs);
            let slack = match spec.belt_pretension_n {
                Some(t) => pretension_slack(&stretch, t, spans.iter().sum())
                    .map_err(|e| Error::invalid(src, format!("belt {}", b.name), e))?,
                None => spec.belt_slack_m.unwrap_or(b.initial_slack_m),
            };
            let bl = ForceLaw::hysteretic_fn(
                stretch,
                None,
                b.r.map(f).transpose()?.unwrap_or(ForceFunction::constant(1.0)?),
                b.g.map(f).transpose()?.unwrap_or(ForceFunction::constant(0.0)?),
            )
            .map_err(|e| Error::invalid(&spec.seat, format!("belt {} law", b.name), e.to_string()))?;
            let length: f64 = spans.iter().sum();
            if !(slack.is_finite() && slack > -length) {
                let (from, field) = match (spec.belt_pretension_n, spec.belt_slack_m) {
                    (Some(_), _) => {
                        (src.to_string(), "belt_pretension_n (--set belt_pretension_n)".to_string())
                    }
                    (None, Some(_)) => {
                        (src.to_string(), "belt_slack_m (--set belt_slack_m / belt_slack_in)".to_string())
                    }
                    (None, None) => (spec.seat.clone(), format!("harness belt `{}` initial_slack_m", b.name)),
                };
                return Err(Error::invalid(
                    from,
                    field,
                    format!(
                        "slack {slack} m must be finite and > -{length:.4} m (minus the length of belt `{}` in the initial posture)",
                        b.name
                    ),
                ));
            }
            let belt = BeltLaw::new(bl, spans, slack, friction)
                .and_then(|belt| if spec.belt_lift_off { belt.with_surfaces(surfaces) } else { Ok(belt) })
                .map_err(|e| Error::invalid(&spec.seat, format!("belt {}", b.name), e.to_string()))?;
            belts.push(BeltDesc { name: b.name.clone(), points: pts, belt });
        }
        notes.push(if spec.belt_lift_off {
            "harness belts: per-span strain and tension, Coulomb stick/slip of belt material at the routing points (locked where the deck's friction function is 0); interior points with friction on an ellipsoid lift off where the belt stops bending into the surface and return when it bends into it again (ATB HBPLAY; the returning point is not relocated); the points stay fixed in their segments (ATB's across-belt sliding over the ellipsoid surface is not modelled)"
                .into()
        } else {
            "harness belts: per-span strain and tension, Coulomb stick/slip of belt material at the routing points (locked where the deck's friction function is 0); the points stay fixed in their segments and in play (ATB's lift-off, HBPLAY, is off: belt_lift_off = false; across-belt sliding over the surface is not modelled)"
                .into()
        }
        );
    }

    Ok((anchors, belts))
}

/// The slack \[m\] (negative: a pretension) that gives a belt of t = 0 length `length_m` and
/// force-strain function `law` the tension `tension_n` \[N\] at t = 0: the strain `e` with
/// `law(e) = T` (bisection; the law rises with strain), then `slack = -e L / (1 + e)` (the belt's
/// initial strain is `-slack / (L + slack)`, `forces::belt`).
fn pretension_slack(law: &ForceFunction, tension_n: f64, length_m: f64) -> std::result::Result<f64, String> {
    if tension_n <= 0.0 {
        return Ok(0.0);
    }
    let hi_end = if law.x_end().is_finite() { law.x_end() } else { 1.0 };
    if law.of_deflection(hi_end) < tension_n {
        return Err(format!(
            "pretension {tension_n:.0} N exceeds the belt law's {:.0} N at strain {hi_end}",
            law.of_deflection(hi_end)
        ));
    }
    let (mut lo, mut hi) = (0.0, hi_end);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if law.of_deflection(mid) < tension_n {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let e = 0.5 * (lo + hi);
    Ok(-e * length_m / (1.0 + e))
}
