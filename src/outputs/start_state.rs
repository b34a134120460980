//! The occupant as the pulse finds it (t = 0, after the settle if one ran): the force of each seat
//! plane on it, the belt tensions and the lumbar and neck axial loads, and a warning when it starts
//! far from rest. An occupant at rest in 1 g carries its weight between the planes and the belts; a
//! plane pushing with several times the weight, or a spine loaded with several times it, means the
//! occupant starts interpenetrated (a posture the seat does not fit, a body brought into a deck
//! written for another) and the first milliseconds of every channel are a start-up transient, not
//! the pulse's doing.

use serde::Serialize;

use crate::engine::record::Record;
use crate::forces::ellipsoid::{ellipsoid_ellipsoid, PosedEllipsoid};
use crate::model::assembly::desc::AssemblyDesc;
use crate::outputs::loadcell::LoadCell;

/// A segment-segment interpenetration at t = 0 deeper than this is named in a warning \[m\]: 5 mm,
/// a fifth of the contact law's first inch, where the ACES II deck's segment functions (E.2 "SEGMENT
/// CONTACT") already push with tens of newtons; a pair that starts deeper springs apart at t = 0.
pub const OVERLAP_WARN_M: f64 = 5e-3;

/// A load at t = 0 above this many times the occupant's weight is called far from rest \[-\]. At rest
/// in 1 g no plane and no spinal joint carries more than the whole weight (the seat pan takes most
/// of it; the back, pitched 13 deg in ACES II, about a quarter; the lumbar joint the upper body's
/// share); twice the weight leaves room for a pitched seat and a pretensioned harness.
pub const FAR_FROM_REST_WEIGHTS: f64 = 2.0;

/// One named load at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NamedLoad {
    /// The plane, belt or joint.
    pub name: String,
    /// Its magnitude \[N\] (a plane's whole force on the occupant, normal and friction; a belt's
    /// largest span tension; a joint's axial force, tension > 0).
    pub n: f64,
}

/// The occupant's loads at the pulse start (`summary.json`'s `start`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartState {
    /// Occupant weight \[N\] (mass times standard gravity).
    pub weight_n: f64,
    /// Each seat plane's force on the occupant at t = 0.
    pub planes: Vec<NamedLoad>,
    /// Each belt's largest span tension at t = 0.
    pub belts: Vec<NamedLoad>,
    /// Lumbar (P) and upper-neck (HP) axial force at t = 0, child axes (tension > 0).
    pub spine: Vec<NamedLoad>,
    /// Each segment-segment contact that starts interpenetrated: the pair (`A/B`) and its depth \[m\].
    pub overlaps: Vec<Overlap>,
    /// Each plane contact pressed into its plane at t = 0, with its depth.
    pub plane_depths: Vec<PlaneDepth>,
    /// Clearance between the head-pad planes and the segments in contact with them at t = 0 \[m\]
    /// (the smallest; negative: pressed in); `None` when the seat has no head pad or no such segment
    /// faces the pad's parallelogram (a head below the pad's lower edge).
    pub head_pad_gap_m: Option<f64>,
}

/// A plane contact's penetration at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlaneDepth {
    /// The seat plane.
    pub plane: String,
    /// The body whose ellipsoid it is.
    pub body: String,
    /// Penetration of the ellipsoid into the plane along its normal \[m\], > 0 (its nearest point
    /// facing the plane's parallelogram).
    pub depth_m: f64,
}

/// The clearance at t = 0 of each plane contact of `desc` whose ellipsoid's nearest point faces the
/// plane's parallelogram: (plane index, contact) and the clearance \[m\] (negative: pressed in).
fn clearances(desc: &AssemblyDesc) -> Vec<(usize, &crate::model::assembly::desc::PlaneContactDesc, f64)> {
    desc.plane_contacts
        .iter()
        .filter_map(|c| {
            let k = desc.seat.planes.iter().position(|p| p.name == c.plane)?;
            let e = posed(desc, &c.body, c.ellipsoid)?;
            let p = &desc.seat.planes[k].plane;
            let n = p.normal.into_inner();
            // the ellipsoid's point nearest the plane must face the plane's parallelogram
            p.contains_projection(&e.support(&-n))
                .then(|| (k, c, n.dot(&(e.centre - p.point)) - e.extent(&n)))
        })
        .collect()
}

/// Every plane contact of `desc` pressed into its plane at t = 0, with its depth.
pub fn plane_depths(desc: &AssemblyDesc) -> Vec<PlaneDepth> {
    clearances(desc)
        .into_iter()
        .filter(|(_, _, d)| *d < 0.0)
        .map(|(_, c, d)| PlaneDepth { plane: c.plane.clone(), body: c.body.clone(), depth_m: -d })
        .collect()
}

/// The smallest clearance at t = 0 of the plane contacts of `desc` on the seat planes `planes`
/// (indices into `desc.seat.planes`) \[m\]: the distance from each ellipsoid to the plane along its
/// normal, negative when it is pressed in, for the ellipsoids whose nearest point faces the plane's
/// parallelogram; `None` when there is none.
pub fn clearance_m(desc: &AssemblyDesc, planes: &[usize]) -> Option<f64> {
    clearances(desc).into_iter().filter(|(k, _, _)| planes.contains(k)).map(|(_, _, d)| d).reduce(f64::min)
}

/// A segment-segment contact's interpenetration at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Overlap {
    /// The two bodies, `A/B`.
    pub pair: String,
    /// Depth of interpenetration along the contact normal \[m\], > 0.
    pub depth_m: f64,
}

/// Ellipsoid `k` of body `body` of `desc` in its initial posture, engine frame.
fn posed(desc: &AssemblyDesc, body: &str, k: usize) -> Option<PosedEllipsoid> {
    desc.bodies.iter().find(|b| b.name == body).and_then(|b| {
        b.ellipsoids.get(k).map(|e| PosedEllipsoid {
            centre: b.position + b.orientation * e.centre,
            rotation: b.orientation * e.rotation,
            semi_axes: e.semi_axes,
        })
    })
}

/// The segment-segment contacts of `desc` that interpenetrate in its initial posture.
pub fn overlaps(desc: &AssemblyDesc) -> Vec<Overlap> {
    desc.ellipsoid_contacts
        .iter()
        .filter_map(|c| {
            let (a, b) = (posed(desc, &c.body_a, c.ellipsoid_a)?, posed(desc, &c.body_b, c.ellipsoid_b)?);
            let pen = ellipsoid_ellipsoid(&a, &b)?;
            (pen.depth > 0.0)
                .then(|| Overlap { pair: format!("{}/{}", c.body_a, c.body_b), depth_m: pen.depth })
        })
        .collect()
}

impl StartState {
    /// The loads of the record's first sample, and the interpenetrations and head-pad clearance of
    /// `desc` (the assembly the run started from; `head_pads`: its head-pad planes, indices into
    /// `desc.seat.planes`); `weight_n` \[N\] the occupant's weight.
    pub fn of(
        r: &Record,
        desc: &AssemblyDesc,
        head_pads: &[usize],
        lumbar: &LoadCell,
        neck: &LoadCell,
        weight_n: f64,
    ) -> StartState {
        let first = |name: &str, v: Option<f64>| NamedLoad { name: name.to_string(), n: v.unwrap_or(0.0) };
        StartState {
            weight_n,
            planes: r
                .plane_names
                .iter()
                .zip(&r.plane_force_n)
                .map(|(p, f)| first(p, f.first().map(|f| f.norm())))
                .collect(),
            belts: r
                .belt_names
                .iter()
                .zip(&r.belt_tension_n)
                .map(|(b, t)| first(b, t.first().copied()))
                .collect(),
            spine: vec![
                first("lumbar (P)", lumbar.force_n.first().map(|f| f.z)),
                first("upper neck (HP)", neck.force_n.first().map(|f| f.z)),
            ],
            overlaps: overlaps(desc),
            head_pad_gap_m: clearance_m(desc, head_pads),
            plane_depths: plane_depths(desc),
        }
    }

    /// A warning for each plane and spinal joint loaded above [`FAR_FROM_REST_WEIGHTS`] times the
    /// weight at t = 0, naming it.
    pub fn warnings(&self) -> Vec<String> {
        let limit = FAR_FROM_REST_WEIGHTS * self.weight_n;
        let over = |what: &str, l: &NamedLoad| {
            (l.n.abs() > limit).then(|| {
                format!(
                    "WARNING: at t = 0 {what} `{}` carries {:.0} N, {:.1} times the occupant's weight: it starts \
                     interpenetrated and far from rest, so the first milliseconds of the outputs are a start-up \
                     transient (settle it, or give it a posture the seat fits)",
                    l.name,
                    l.n.abs(),
                    l.n.abs() / self.weight_n
                )
            })
        };
        let planes = self.planes.iter().filter_map(|l| over("the seat plane", l));
        let deep = self.overlaps.iter().filter(|o| o.depth_m > OVERLAP_WARN_M).map(|o| {
            format!(
                "WARNING: at t = 0 the segment contact `{}` is {:.1} mm interpenetrated (more than {:.0} mm): the two spring apart as the run starts, a start-up transient (give it a posture whose segments do not overlap)",
                o.pair,
                o.depth_m * 1e3,
                OVERLAP_WARN_M * 1e3
            )
        });
        planes.chain(self.spine.iter().filter_map(|l| over("the joint", l))).chain(deep).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(plane_n: f64, lumbar_n: f64) -> StartState {
        let load = |name: &str, n: f64| NamedLoad { name: name.into(), n };
        StartState {
            weight_n: 750.0,
            planes: vec![load("pan", 600.0), load("back", plane_n)],
            belts: vec![load("lap", 200.0)],
            spine: vec![load("lumbar (P)", lumbar_n), load("upper neck (HP)", -40.0)],
            overlaps: vec![Overlap { pair: "RUL/LUL".into(), depth_m: 0.004 }],
            head_pad_gap_m: None,
            plane_depths: vec![],
        }
    }

    #[test]
    fn loads_within_twice_the_weight_are_quiet() {
        assert!(state(1499.0, -1499.0).warnings().is_empty());
    }

    #[test]
    fn a_plane_or_a_joint_beyond_twice_the_weight_is_named() {
        let w = state(12_300.0, -4300.0).warnings();
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(
            w[0].contains("seat plane `back`") && w[0].contains("12300 N") && w[0].contains("16.4 times"),
            "{w:?}"
        );
        assert!(w[1].contains("joint `lumbar (P)`") && w[1].contains("4300 N"), "{w:?}");
    }

    #[test]
    fn a_deep_segment_overlap_is_named() {
        let mut s = state(600.0, -400.0);
        assert!(s.warnings().is_empty(), "4 mm is within the bound");
        s.overlaps[0].depth_m = 0.012;
        let w = s.warnings();
        assert!(w.len() == 1 && w[0].contains("`RUL/LUL`") && w[0].contains("12.0 mm"), "{w:?}");
    }
}
