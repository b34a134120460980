//! Running an assembly: settings, the step loop over [`STAGES`], and the record.

use nalgebra::Vector3;

use crate::engine::record::Record;
use crate::engine::stages::{self, Stage, STAGES};
use crate::engine::state::State;
use crate::engine::world::{BodyKinematics, World};
use crate::model::assembly::Assembly;
use crate::spec::choice::JointMethod;
use crate::{Error, Result};

/// How to run an assembly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Time step \[s\], > 0 (e.g. 1e-4 for impulse joints).
    pub dt: f64,
    /// Joint method.
    pub method: JointMethod,
    /// Settle time before the pulse \[s\], >= 0: the occupant starts at `t = -settle_s` in its
    /// initial posture, at rest, in the stationary seat under gravity.
    pub settle_s: f64,
    /// Extra numerical damping rate during the settle phase only [1/s], >= 0 (see
    /// [`stages::settle_damping`]); switched off at t = 0. Keep `settle_damping * dt` well below 1.
    pub settle_damping: f64,
    /// Simulated time after the pulse start \[s\], >= 0.
    pub duration_s: f64,
    /// Record every this many steps (>= 1), starting at t = 0.
    pub record_every: usize,
    /// rapier internal PGS iterations (impulse joints: 4 cuts joint gaps about 5x; NOTES §3), >= 1.
    pub pgs_iterations: usize,
    /// Recompute the wind load every this many steps (>= 1); in between, the last load is held
    /// (zero-order hold; see [`stages::wind`]).
    pub wind_every: usize,
    /// Tolerance of the wind grid's geometry refresh \[m\], `>= 0`: the loaded cells and their centre
    /// of pressure are held until the configuration has shifted by more than this
    /// ([`crate::forces::wind_refresh`]); 0 (the default) refreshes every step.
    pub wind_refresh_m: f64,
    /// Also record every body's kinematics and applied loads (for joint loads and segment
    /// accelerations in post-processing).
    pub record_bodies: bool,
}

impl Default for Settings {
    /// Impulse joints at 1e-4 s, 0.3 s settle with 20 1/s damping, 0.3 s run, every step recorded.
    fn default() -> Self {
        Self {
            dt: 1e-4,
            method: JointMethod::Impulse,
            settle_s: 0.3,
            settle_damping: 20.0,
            duration_s: 0.3,
            record_every: 1,
            pgs_iterations: 4,
            wind_every: 1,
            wind_refresh_m: 0.0,
            record_bodies: false,
        }
    }
}

impl Settings {
    fn validate(&self) -> Result<()> {
        let bad = |f: &str, m: String| Err(Error::invalid("settings", f, m));
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", format!("time step {} s must be > 0", self.dt));
        }
        for (f, v) in [
            ("settle_s", self.settle_s),
            ("settle_damping", self.settle_damping),
            ("duration_s", self.duration_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(f, format!("{v} must be finite and >= 0"));
            }
        }
        if self.record_every == 0 {
            return bad("record_every", "must be >= 1".into());
        }
        if self.wind_every == 0 {
            return bad("wind_every", "must be >= 1".into());
        }
        if !(self.wind_refresh_m.is_finite() && self.wind_refresh_m >= 0.0) {
            return bad("wind_refresh_m", format!("{} m must be finite and >= 0", self.wind_refresh_m));
        }
        Ok(())
    }
}

fn empty_record(a: &Assembly) -> Record {
    let d = a.desc();
    Record {
        body_names: d.bodies.iter().map(|b| b.name.clone()).collect(),
        plane_names: d.seat.planes.iter().map(|p| p.name.clone()).collect(),
        belt_names: d.belts.iter().map(|b| b.name.clone()).collect(),
        joint_names: d.joints.iter().map(|j| j.name.clone()).collect(),
        wind_names: d.wind.iter().map(|w| w.body.clone()).collect(),
        wind_force_n: vec![Vec::new(); d.wind.len()],
        plane_force_n: vec![Vec::new(); d.seat.planes.len()],
        belt_tension_n: vec![Vec::new(); d.belts.len()],
        belt_end1_tension_n: vec![Vec::new(); d.belts.len()],
        belt_end2_tension_n: vec![Vec::new(); d.belts.len()],
        joint_torque_nm: vec![Vec::new(); d.joints.len()],
        segment_cg_m: vec![Vec::new(); d.bodies.len()],
        ..Record::default()
    }
}

fn record_sample(a: &Assembly, s: &State, r: &mut Record, bodies: bool) {
    if bodies {
        if r.bodies.is_empty() {
            let n = s.bodies.len();
            r.bodies = vec![Vec::new(); n];
            r.applied_force_n = vec![Vec::new(); n];
            r.applied_torque_nm = vec![Vec::new(); n];
        }
        if r.belt_span_reference_m.is_empty() {
            r.belt_span_reference_m = vec![Vec::new(); s.belts.len()];
        }
        for (col, b) in r.belt_span_reference_m.iter_mut().zip(&s.belts) {
            col.push(b.reference_m().to_vec());
        }
        for i in 0..s.bodies.len() {
            r.bodies[i].push(s.bodies[i]);
            r.applied_force_n[i].push(s.force[i]);
            r.applied_torque_nm[i].push(s.torque[i]);
        }
    }
    let d = a.desc();
    let m = a.total_mass();
    let (mut x, mut v) = (Vector3::zeros(), Vector3::zeros());
    for (b, k) in d.bodies.iter().zip(&s.bodies) {
        x += b.mass * k.position;
        v += b.mass * k.velocity;
    }
    r.time_s.push(s.t);
    let cg = x / m;
    r.cg_m.push(s.seat.to_seat(&cg));
    let (roll, pitch, yaw) = (d.ground.to_ground * s.seat.rotation).euler_angles();
    r.seat_yaw_pitch_roll_deg.push(Vector3::new(yaw, pitch, roll).map(f64::to_degrees));
    for (col, k) in r.segment_cg_m.iter_mut().zip(&s.bodies) {
        col.push(s.seat.to_seat(&k.position));
    }
    r.cg_vel_m_s.push(s.seat.rotation.inverse_transform_vector(&(v / m - s.seat.velocity_at(&cg))));
    for ((col, f), p) in r.plane_force_n.iter_mut().zip(&s.plane_force).zip(&d.seat.planes) {
        col.push(p.frame.rotation(&s.seat).inverse_transform_vector(f));
    }
    for (col, f) in r.wind_force_n.iter_mut().zip(&s.wind_force) {
        col.push(*f);
    }
    for (k, t) in s.belt_tension.iter().enumerate() {
        r.belt_tension_n[k].push(t.max);
        r.belt_end1_tension_n[k].push(t.end1);
        r.belt_end2_tension_n[k].push(t.end2);
    }
    for (col, t) in r.joint_torque_nm.iter_mut().zip(&s.joint_torque) {
        col.push(*t);
    }
    let (ke, pe) = stages::body_energy(a, s);
    r.kinetic_energy_j.push(ke);
    r.energy_j.push(ke + pe + s.elastic_energy);
    let gap = d.joints.iter().zip(a.joints()).map(|(jd, j)| {
        (s.bodies[j.parent].point(&jd.point_in_parent) - s.bodies[j.child].point(&jd.point_in_child)).norm()
    });
    r.max_joint_gap_m.push(gap.fold(0.0, f64::max));
}

/// Run `assembly` with `settings`: settle from `t = -settle_s` (rounded to whole steps), then the
/// pulse from t = 0 to `duration_s`. Each step runs [`STAGES`] in order. Errors with
/// [`Error::Diverged`] (time and body) when the state blows up, or [`Error::Invalid`] for bad
/// settings. Deterministic: the same inputs give a bitwise-identical record, also when several runs
/// execute in parallel.
pub fn run(assembly: &Assembly, settings: &Settings) -> Result<Record> {
    settings.validate()?;
    let dt = settings.dt;
    let n_settle = (settings.settle_s / dt).round() as i64;
    let n_end = (settings.duration_s / dt).round() as i64;
    let mut world = World::new(assembly, settings.method, dt, settings.pgs_iterations);
    let motion = &assembly.desc().motion;
    let t0 = -(n_settle as f64) * dt;
    let kin0 = BodyKinematics {
        position: Vector3::zeros(),
        rotation: nalgebra::UnitQuaternion::identity(),
        velocity: Vector3::zeros(),
        omega: Vector3::zeros(),
    };
    let mut s = State::new(assembly, t0, motion.state(t0), vec![kin0; assembly.desc().bodies.len()]);
    // the occupant starts at rest relative to the seat (which may already be turning)
    if s.seat.velocity != Vector3::zeros() || s.seat.omega != Vector3::zeros() {
        let seat = s.seat;
        world.set_rigid_motion(|x| seat.velocity_at(x), &seat.omega);
    }
    let mut record = empty_record(assembly);
    for n in -n_settle..=n_end {
        // Time from the step index, not accumulated: t = 0 exactly at the pulse start.
        s.t = n as f64 * dt;
        for stage in STAGES {
            match stage {
                Stage::SeatKinematics => s.seat = motion.state(s.t),
                Stage::BodyState => stages::body_state(assembly, &mut world, &mut s),
                Stage::DivergenceCheck => stages::divergence_check(assembly, &s)?,
                Stage::Contacts => stages::contacts(assembly, &mut s),
                Stage::JointResistance => stages::joint_resistance(assembly, &mut s, dt),
                Stage::Belts => stages::belts(assembly, &mut s),
                Stage::Wind => stages::wind(
                    assembly,
                    &mut s,
                    n % settings.wind_every as i64 == 0,
                    settings.wind_refresh_m,
                ),
                Stage::SettleDamping => stages::settle_damping(assembly, &mut s, settings.settle_damping),
                Stage::Record => {
                    if n >= 0 && n % settings.record_every as i64 == 0 {
                        record_sample(assembly, &s, &mut record, settings.record_bodies);
                    }
                }
                Stage::ApplyForces => stages::apply_forces(assembly, &mut world, &s)?,
                Stage::Integrate => {
                    if n < n_end {
                        world.step();
                    }
                }
            }
        }
    }
    record.belt_unconverged_steps = s.belts.iter().map(|b| b.unconverged_steps()).collect();
    Ok(record)
}
