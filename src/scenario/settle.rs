//! The 1 g settle: run the occupant in the stationary seat until it comes to rest, then rebuild the
//! assembly in the settled posture so that every pulse run (and every time step or joint method being
//! compared) starts from the same state. t = 0 of the pulse run is the end of the settle.

use nalgebra::Vector3;
use serde::Serialize;

use super::build::Scenario;
use crate::multibody::{run, Assembly, SeatMotion, Settings};
use crate::{Error, Result};

/// How well the occupant settled.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SettleStats {
    /// Settle duration [s].
    pub settle_s: f64,
    /// Extra settle damping rate [1/s].
    pub settle_damping_per_s: f64,
    /// Whole-body C.G. speed relative to the seat at the end of the settle [m/s].
    pub cg_speed_m_s: f64,
    /// Largest body C.G. speed at the end of the settle [m/s].
    pub max_body_speed_m_s: f64,
    /// Body weight `M |g|` [N].
    pub weight_n: f64,
    /// Magnitude of the total support (seat planes, floor and belts) [N].
    pub support_n: f64,
    /// `|support + M g| / (M |g|)`: 0 when the seat, floor and belts carry exactly the weight.
    pub support_error: f64,
    /// Share of the support carried by the aircraft floor and pedals, along gravity [-].
    pub floor_share: f64,
    /// Largest joint gap after the settle, before re-posing [m].
    pub max_joint_gap_m: f64,
}

/// Settle `sc` (its `settings.settle_s` and `settle_damping`), measure, and return the scenario rebuilt in
/// the settled posture (no further settle) with the statistics.
pub fn settle(sc: &Scenario) -> Result<(Scenario, SettleStats)> {
    let a = &sc.assembly;
    let mut desc = a.desc().clone();
    let pulse = std::mem::replace(&mut desc.motion, SeatMotion::stationary());
    let still = Assembly::new(desc.clone())?;
    // one sample, 1 step after the settle: the forces recorded at t = 0 are from the settled state
    let settings = Settings { duration_s: 0.0, record_every: 1, record_bodies: true, ..sc.settings };
    let r = run(&still, &settings)?;
    let m = a.total_mass();
    let g = desc.gravity;
    let support: Vector3<f64> = r.applied_force_n.iter().map(|f| f[0]).sum();
    let floor: Vector3<f64> = r.plane_force_n.iter().zip(&desc.seat.planes).filter(|(_, p)| p.inertial).map(|(f, _)| f[0]).sum();
    let gu = g.normalize();
    let stats = SettleStats {
        settle_s: sc.settings.settle_s,
        settle_damping_per_s: sc.settings.settle_damping,
        cg_speed_m_s: r.cg_vel_m_s[0].norm(),
        max_body_speed_m_s: r.bodies.iter().map(|b| b[0].velocity.norm()).fold(0.0, f64::max),
        weight_n: m * g.norm(),
        support_n: support.norm(),
        support_error: (support + m * g).norm() / (m * g.norm()),
        floor_share: -floor.dot(&gu) / (m * g.norm()),
        max_joint_gap_m: r.max_joint_gap_m[0],
    };
    // re-pose: orientations as settled; positions re-chained from the root through the joints so the
    // joint points coincide exactly (removes the impulse-joint gaps, < 1e-6 m)
    let k: Vec<_> = r.bodies.iter().map(|b| b[0]).collect();
    for (i, b) in desc.bodies.iter_mut().enumerate() {
        b.orientation = k[i].rotation;
        b.position = k[i].position;
    }
    for &j in a.joint_order() {
        let jr = &a.joints()[j];
        let jd = &desc.joints[j];
        let xp = desc.bodies[jr.parent].position + desc.bodies[jr.parent].orientation * jd.point_in_parent;
        let c = &mut desc.bodies[jr.child];
        c.position = xp - c.orientation * jd.point_in_child;
    }
    for (j, jd) in desc.joints.iter_mut().enumerate() {
        jd.frame_in_child = Some(a.joints()[j].frame_in_child);
    }
    // belts keep their reference lengths: their strain carries the settled pre-load
    desc.motion = pulse;
    let assembly = Assembly::new(desc).map_err(|e| Error::Numerical(format!("re-posing after the settle failed: {e}")))?;
    let mut out = sc.clone();
    out.assembly = assembly;
    out.settings.settle_s = 0.0;
    Ok((out, stats))
}
