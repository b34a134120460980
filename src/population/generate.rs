//! A GEBOD-method occupant file from a subject's size: the regression's numbers put into the schema of
//! `occupants/gebod-50m.ron` (the template for everything GEBOD does not regress).
//!
//! From the template, unchanged for every size and sex: the joint kinds, joint-frame angles and joint
//! resistance (GEBOD's "standard" joint properties, which are the same numbers in every GEBOD body of
//! `occupants/population/`: GEBOD does not scale them), and the seated posture's segment angles (an
//! ESTIMATE, see the template). The female principal-axis angles are GEBOD's female ones (card B.2.b of
//! every female body). The root position is placed as the template's: the LT contact ellipsoid touching
//! the ACES II back plane and 0.30 in into its seat-pan plane (planes 2 and 1 of `seats/aces2.ron`).

use std::collections::BTreeMap;

use nalgebra::{Rotation3, Vector3};
use ron::extensions::Extensions;
use ron::ser::PrettyConfig;

use crate::io::ron::parse_ron;
use crate::model::body::Occupant;
use crate::model::validate;
use crate::population::anthropometry::Anthropometry;
use crate::population::regression::Regression;
use crate::population::sex::Sex;
use crate::spec::common::V3;
use crate::spec::occupant::OccupantSpec;
use crate::spec::seat::SeatSpec;
use crate::units::DEG;
use crate::{Error, Result};

const TEMPLATE: &str = include_str!("../../occupants/gebod-50m.ron");
const TEMPLATE_FILE: &str = "occupants/gebod-50m.ron";
const ACES2: &str = include_str!("../../seats/aces2.ron");
const ACES2_FILE: &str = "seats/aces2.ron";

/// Initial penetration of the LT ellipsoid into the seat-pan plane \[in\] (the template's; DERIVED
/// there from the ATB 95th male of the ACES II deck).
const PAN_PENETRATION_IN: f64 = 0.30;

/// Female principal-axis angles (yaw, pitch, roll \[deg\]) by right-side segment: GEBOD's female card
/// B.2.b, the same in all eight female bodies of `occupants/population/gebod_segments.csv`; segments
/// not listed have none.
const FEMALE_AXES: &[(&str, V3)] = &[
    ("UT", [0.0, 19.1, 0.0]),
    ("H", [0.0, 42.2, 0.0]),
    ("RUL", [13.0, 8.2, 2.3]),
    ("RF", [2.0, -6.2, -16.6]),
    ("RUA", [-27.0, 2.9, -8.4]),
    ("RLA", [0.0, -8.3, 0.0]),
];

/// The right-side name of `name` and whether `name` is its mirror image (left side).
fn right_side(name: &str) -> (String, bool) {
    match name.strip_prefix('L') {
        Some(rest) if name != "LT" && !rest.is_empty() => (format!("R{rest}"), true),
        _ => (name.to_string(), false),
    }
}

fn mirror(v: V3, on: bool) -> V3 {
    if on {
        [v[0], -v[1], v[2]]
    } else {
        v
    }
}

/// Rounded to 1e-6 (GEBOD prints 4-7 significant digits): readable files, same bits every run.
fn r6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

fn v3(x: &[f64]) -> V3 {
    [r6(x[0]), r6(x[1]), r6(x[2])]
}

fn rot(ypr: V3) -> Rotation3<f64> {
    Rotation3::from_euler_angles(ypr[2] * DEG, ypr[1] * DEG, ypr[0] * DEG)
}

/// Half-width of an ellipsoid (semi-axes `a` in its frame, turned by `r`) along unit vector `n`.
fn support(a: V3, r: &Rotation3<f64>, n: &Vector3<f64>) -> f64 {
    let m = r.inverse() * n;
    ((a[0] * m.x).powi(2) + (a[1] * m.y).powi(2) + (a[2] * m.z).powi(2)).sqrt()
}

fn plane_normal(seat: &SeatSpec, id: u32) -> Result<(Vector3<f64>, Vector3<f64>)> {
    let p = seat
        .planes
        .iter()
        .find(|p| p.id == id)
        .and_then(|p| p.points_in)
        .ok_or_else(|| Error::input(ACES2_FILE, format!("plane {id} with points_in not found")))?;
    let [a, b, c] = p.map(Vector3::from);
    Ok((a, (b - a).cross(&(c - a)).normalize()))
}

/// Root (LT C.G.) position in the seat frame \[in\]: the LT ellipsoid touching the back plane and
/// [`PAN_PENETRATION_IN`] into the pan plane of the ACES II seat, LT turned by `lt_ypr`.
fn root_position(semi: V3, centre: V3, lt_ypr: V3) -> Result<V3> {
    let seat: SeatSpec = parse_ron(ACES2_FILE, ACES2)?;
    let (pan_p, pan_n) = plane_normal(&seat, 1)?;
    let (back_p, back_n) = plane_normal(&seat, 2)?;
    let r = rot(lt_ypr);
    let c = r * Vector3::from(centre);
    // unknown root (x, 0, z): the ellipsoid's extent toward each plane, (root + c - p) . n = h(n) - depth
    let rows = [
        (back_n, support(semi, &r, &back_n) - (c - back_p).dot(&back_n)),
        (pan_n, support(semi, &r, &pan_n) - PAN_PENETRATION_IN - (c - pan_p).dot(&pan_n)),
    ];
    let det = rows[0].0.x * rows[1].0.z - rows[0].0.z * rows[1].0.x;
    if det.abs() < 1e-9 {
        return Err(Error::Numerical("ACES II back and pan planes are parallel".into()));
    }
    let x = (rows[0].1 * rows[1].0.z - rows[0].0.z * rows[1].1) / det;
    let z = (rows[0].0.x * rows[1].1 - rows[0].1 * rows[1].0.x) / det;
    Ok([x, 0.0, z])
}

/// Refuse a segment value the regressions give for subject `a` when it is not physical: each of the
/// subject's weight and stature may lie inside GEBOD's input range while their combination lies too
/// far from the bodies the regressions are fitted to (light and tall, or a male far from the two male
/// bodies), so the error names the subject's size, not only the segment.
fn check(a: &Anthropometry, field: &str, ok: bool, what: impl FnOnce() -> String) -> Result<()> {
    if ok {
        Ok(())
    } else {
        let fitted = match a.sex {
            Sex::Female => "eight female bodies of 62-68 in and 105-180 lb",
            Sex::Male => "two male bodies near 66-69 in and 170-174 lb",
        };
        Err(Error::invalid(
            format!("occupant size {:.2} lb with stature {:.2} in ({})", a.weight_lb, a.stature_in, a.origin),
            field,
            format!(
                "{}: GEBOD's regressions, fitted to {fitted}, give no physical segment at this \
                 combination of weight and stature (each is inside GEBOD's input range); choose a \
                 weight or stature nearer those bodies",
                what()
            ),
        ))
    }
}

/// The occupant file of subject `a`, by GEBOD's method (see the module docs).
pub fn generate(a: &Anthropometry) -> Result<OccupantSpec> {
    let reg = Regression::builtin(a.sex)?;
    let nums: BTreeMap<String, Vec<f64>> = reg.at(a.stature_in, a.weight_lb);
    let get =
        |key: &str| nums.get(key).ok_or_else(|| Error::Numerical(format!("GEBOD regression has no `{key}`")));
    let mut spec: OccupantSpec = parse_ron(TEMPLATE_FILE, TEMPLATE)?;
    // segment weights: GEBOD's add up to the body weight exactly; the regression's nearly (scale them)
    let mut total = 0.0;
    for s in &spec.segments {
        total += get(&format!("seg:{}", right_side(&s.name).0))?[0];
    }
    let scale = a.weight_lb / total;
    let female_axes: BTreeMap<&str, V3> = FEMALE_AXES.iter().copied().collect();
    for s in &mut spec.segments {
        let (r, m) = right_side(&s.name);
        let v = get(&format!("seg:{r}"))?;
        let (w, moments, semi) = (r6(v[0] * scale), v3(&v[1..4]), v3(&v[4..7]));
        check(a, &format!("segments.{}.weight_lb", s.name), w > 0.0, || format!("weight {w:.3} lb"))?;
        check(a, &format!("segments.{}.semi_axes_in", s.name), semi.iter().all(|&x| x > 0.0), || {
            format!("semi-axes {semi:?} in")
        })?;
        let [i1, i2, i3] = moments;
        check(
            a,
            &format!("segments.{}.principal_moments_lb_in_s2", s.name),
            moments.iter().all(|&x| x > 0.0) && i1 + i2 >= i3 && i2 + i3 >= i1 && i1 + i3 >= i2,
            || format!("moments {moments:?} lb s^2 in are not a rigid body's"),
        )?;
        s.weight_lb = Some(w);
        s.mass_kg = None;
        s.principal_moments_lb_in_s2 = Some(moments);
        s.principal_moments_kg_m2 = None;
        s.ellipsoid.semi_axes_in = Some(semi);
        s.ellipsoid.semi_axes_m = None;
        s.ellipsoid.centre_in = Some(mirror(v3(&v[7..10]), m));
        s.ellipsoid.centre_m = None;
        if a.sex == Sex::Female {
            let ypr = female_axes.get(r.as_str()).copied().unwrap_or([0.0; 3]);
            s.principal_axes_yaw_pitch_roll_deg = if m { [-ypr[0], ypr[1], -ypr[2]] } else { ypr };
        }
    }
    for j in &mut spec.joints {
        let (r, m) = right_side(&j.name);
        let v = get(&format!("joint:{r}"))?;
        j.location_in_parent_in = Some(mirror(v3(&v[0..3]), m));
        j.location_in_parent_m = None;
        j.location_in_child_in = Some(mirror(v3(&v[3..6]), m));
        j.location_in_child_m = None;
    }
    let lt = &spec.segments[0];
    let lt_ypr = spec
        .posture
        .orientations
        .iter()
        .find(|o| o.segment == lt.name)
        .map(|o| o.yaw_pitch_roll_deg)
        .unwrap_or([0.0; 3]);
    let (semi, centre) =
        (lt.ellipsoid.semi_axes_in.unwrap_or_default(), lt.ellipsoid.centre_in.unwrap_or_default());
    spec.posture.root_position_in = Some(v3(&root_position(semi, centre, lt_ypr)?));
    spec.posture.root_position_m = None;
    spec.name = format!("GEBOD-method adult {}", a.label());
    spec.source = "egress occupant: GEBOD's regressions on stature and weight, fitted to GEBOD's output bodies (occupants/population/gebod_*.csv); template occupants/gebod-50m.ron".into();
    spec.notes = vec![
        format!("Subject: {}, stature {:.2} in, weight {:.2} lb.", a.sex.name(), a.stature_in, a.weight_lb),
        match a.sex {
            Sex::Female => "Segment weights, principal moments, ellipsoid semi-axes and centres, joint locations: least-squares a + b S + c W over the eight GEBOD female bodies of occupants/population/ (62-68 in, 105-180 lb); weights scaled to add up to the body weight.".into(),
            Sex::Male => "Segment weights, principal moments, ellipsoid semi-axes and centres, joint locations: linear in S and W through GEBOD's two male bodies (66 in 170 lb; 50th percentile 173.55 lb, stature taken as 69.1 in, UNVERIFIED), across that line with the female gradient (ESTIMATE); weights scaled to add up to the body weight.".into(),
        },
        "Principal-axis angles: GEBOD's for the sex. Joint kinds, joint-frame angles and resistance: GEBOD's standard joint properties (the same in every GEBOD body; GEBOD does not scale them), from occupants/gebod-50m.ron.".into(),
        format!("Posture: ESTIMATE, the segment angles of occupants/gebod-50m.ron; root placed so that the LT ellipsoid touches the ACES II back plane and sits {PAN_PENETRATION_IN} in into its seat-pan plane. Settle it in the seat before use."),
    ];
    Ok(spec)
}

/// The validated occupant of subject `a`.
pub fn occupant(a: &Anthropometry) -> Result<Occupant> {
    validate::occupant(&format!("occupant {}", a.label()), &generate(a)?)
}

/// `spec` as an occupant RON file with a header comment.
pub fn to_ron(a: &Anthropometry, spec: &OccupantSpec) -> Result<String> {
    let cfg = PrettyConfig::new().extensions(Extensions::IMPLICIT_SOME).struct_names(false);
    let body =
        ron::ser::to_string_pretty(spec, cfg).map_err(|e| Error::Numerical(format!("RON encoding: {e}")))?;
    Ok(format!(
        "// Written by `egress occupant` ({}). Deck units: in, lb, lb s^2 in, deg. Sources in `source` and `notes`.\n{body}\n",
        a.label()
    ))
}
