//! The occupant as the pulse finds it (t = 0, after the settle if one ran): the force of each seat
//! plane on it, the belt tensions and the lumbar and neck axial loads, and a warning when it starts
//! far from rest. An occupant at rest in 1 g carries its weight between the planes and the belts; a
//! plane pushing with several times the weight, or a spine loaded with several times it, means the
//! occupant starts interpenetrated (a posture the seat does not fit, a body brought into a deck
//! written for another) and the first milliseconds of every channel are a start-up transient, not
//! the pulse's doing.

use serde::Serialize;

use crate::engine::record::Record;
use crate::outputs::loadcell::LoadCell;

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
}

impl StartState {
    /// The loads of the record's first sample; `weight_n` \[N\] the occupant's weight.
    pub fn of(r: &Record, lumbar: &LoadCell, neck: &LoadCell, weight_n: f64) -> StartState {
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
        planes.chain(self.spine.iter().filter_map(|l| over("the joint", l))).collect()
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
}
