//! The ordered stages of one time step; see [`STAGES`].
//!
//! Each stage is a function of the run's [`State`] (and the rapier [`World`] for the stages that
//! touch it). Force stages accumulate into `State::force` / `State::torque` (engine frame, about
//! each body's C.G.) and into their own outputs; [`Stage::ApplyForces`] hands the totals to rapier,
//! which holds them constant over the step.

use nalgebra::{UnitQuaternion, Vector3};

use crate::engine::energy::{joint_energy, law_energy};
use crate::engine::state::State;
use crate::engine::world::World;
use crate::forces::ellipsoid::{ellipsoid_ellipsoid_from, plane_ellipsoid, ContactPlane, PosedEllipsoid};
use crate::forces::joint::JointMotion;
use crate::forces::section::plane_ellipsoid_section;
use crate::forces::wind::{area_load, velocity_pressure_ground};
use crate::forces::wind_refresh::held_grid_load;
use crate::model::assembly::desc::EdgeRule;
use crate::model::assembly::desc::WindBlockerDesc;
use crate::model::assembly::{Assembly, ResolvedBeltPoint};
use crate::model::body::{PressureTable, VelocityPressure};
use crate::model::ground::GroundFrame;
use crate::model::seat_motion::SeatState;
use crate::numerics::interp::interpolate_vec3;
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::WindMethod;
use crate::spec::seat::WindLaw;
use crate::{Error, Result};

/// One named stage of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Seat pose, velocity and acceleration at `t` from the prescribed motion (exact integral).
    SeatKinematics,
    /// Read body poses and velocities from rapier (multibody: Jacobian velocities); clear the
    /// force accumulators and per-step outputs.
    BodyState,
    /// Stop with [`Error::Diverged`] on NaN, `|v - v_seat| > 100 m/s` or `|w| > 1000 rad/s`.
    DivergenceCheck,
    /// Plane-ellipsoid (seat) and ellipsoid-ellipsoid (body-body) contact forces and friction.
    Contacts,
    /// Joint resistance torques from the true relative rotation, equal and opposite.
    JointResistance,
    /// Belt tensions and the forces at their body points.
    Belts,
    /// Windblast on the allocated body ellipsoids (t >= 0 only).
    Wind,
    /// Settle phase only (t < 0): numerical damping toward the seat's motion.
    SettleDamping,
    /// Append a sample to the record (t >= 0, every `record_every` steps).
    Record,
    /// Hand the accumulated forces and torques to rapier; stop with [`Error::Diverged`] if one is
    /// not finite.
    ApplyForces,
    /// One rapier step (symplectic Euler, one substep).
    Integrate,
}

/// The stages of every step, in order. Forces are computed from the state at `t` and recorded with
/// it; `Integrate` then advances to `t + dt`. (`DivergenceCheck` on the state read at the start of a
/// step checks the result of the previous `Integrate`.)
pub const STAGES: [Stage; 11] = [
    Stage::SeatKinematics,
    Stage::BodyState,
    Stage::DivergenceCheck,
    Stage::Contacts,
    Stage::JointResistance,
    Stage::Belts,
    Stage::Wind,
    Stage::SettleDamping,
    Stage::Record,
    Stage::ApplyForces,
    Stage::Integrate,
];

/// Largest C.G. speed relative to the seat before a run counts as diverged [m/s].
const MAX_SPEED: f64 = 100.0;
/// Largest angular speed before a run counts as diverged [rad/s].
const MAX_ANGULAR_SPEED: f64 = 1000.0;

/// [`Stage::BodyState`]: body kinematics from rapier, their world-frame inverse inertias, and the
/// per-step accumulators cleared.
pub fn body_state(a: &Assembly, world: &mut World, s: &mut State) {
    world.read(&mut s.bodies);
    for b in 0..s.bodies.len() {
        s.inv_inertia[b] = inv_inertia(a, s, b);
    }
    s.force
        .iter_mut()
        .chain(s.torque.iter_mut())
        .chain(s.plane_force.iter_mut())
        .chain(s.joint_torque.iter_mut())
        .for_each(|v| *v = Vector3::zeros());
    s.belt_tension.iter_mut().for_each(|v| *v = Default::default());
    s.elastic_energy = 0.0;
}

/// [`Stage::DivergenceCheck`].
pub fn divergence_check(a: &Assembly, s: &State) -> Result<()> {
    for (i, k) in s.bodies.iter().enumerate() {
        let finite = k
            .position
            .iter()
            .chain(k.velocity.iter())
            .chain(k.omega.iter())
            .chain(k.rotation.coords.iter())
            .all(|v| v.is_finite());
        let (v, w) = ((k.velocity - s.seat.velocity_at(&k.position)).norm(), k.omega.norm());
        let msg = if !finite {
            "non-finite position or velocity".to_string()
        } else if v > MAX_SPEED {
            format!("speed relative to the seat {v:.3e} m/s exceeds {MAX_SPEED} m/s")
        } else if w > MAX_ANGULAR_SPEED {
            format!("angular speed {w:.3e} rad/s exceeds {MAX_ANGULAR_SPEED} rad/s")
        } else {
            continue;
        };
        return Err(Error::Diverged { time_s: s.t, location: a.desc().bodies[i].name.clone(), msg });
    }
    Ok(())
}

/// The plane `p`, fixed in `frame`, in the engine frame at time `t` [s] with the seat at `seat`.
fn plane_at(
    p: &ContactPlane,
    frame: PlaneOwner,
    t: f64,
    seat: &SeatState,
    ground: &GroundFrame,
) -> ContactPlane {
    let r = frame.rotation(seat);
    let at = |x: &Vector3<f64>| frame.point(x, t, seat, ground);
    ContactPlane {
        point: at(&p.point),
        normal: r * p.normal,
        extent: p.extent.map(|e| e.moved(&r, at(&e.corner))),
    }
}

/// Contact ellipsoid `e` of a body in the engine frame.
fn ellipsoid_at(
    k: &crate::engine::world::BodyKinematics,
    e: &crate::model::assembly::desc::ContactEllipsoid,
) -> PosedEllipsoid {
    PosedEllipsoid { centre: k.point(&e.centre), rotation: k.rotation * e.rotation, semi_axes: e.semi_axes }
}

/// [`Stage::Contacts`]. The penetration rate is the approach speed along the normal of the body's
/// material point at the deepest point (exact derivative of the penetration); friction acts on the
/// sliding velocity at the point of force application.
///
/// Accuracy: velocities at t are symplectic Euler's, which lag half a step, so every damping and
/// friction term is first-order accurate in `dt` (spring terms see exact positions). The lumped
/// acceptance test shows it: its error halves when `dt` halves.
pub fn contacts(a: &Assembly, s: &mut State) {
    let d = a.desc();
    for (k, pc) in d.plane_contacts.iter().enumerate() {
        let (p, b) = a.plane_contacts()[k];
        let sp = &d.seat.planes[p];
        let plane = plane_at(&sp.plane, sp.frame, s.t, &s.seat, &d.ground);
        let v_plane = |x: &Vector3<f64>| sp.frame.velocity_at(x, &s.seat, &d.ground);
        let kin = s.bodies[b];
        let ell = ellipsoid_at(&kin, &d.bodies[b].ellipsoids[pc.ellipsoid]);
        let found = match pc.edges {
            EdgeRule::Section => plane_ellipsoid_section(&plane, &ell, pc.rho),
            EdgeRule::Point => plane_ellipsoid(&plane, &ell, pc.rho),
            EdgeRule::Unbounded => plane_ellipsoid(&ContactPlane { extent: None, ..plane }, &ell, pc.rho),
        };
        let Some(pen) = found else {
            pc.law.step(&mut s.plane_contacts[k], 0.0, 0.0);
            continue;
        };
        let n = pen.normal.into_inner();
        let rate = -n.dot(&(kin.velocity_at(&pen.deepest) - v_plane(&pen.deepest)));
        let fn_ = pc.law.step(&mut s.plane_contacts[k], pen.depth, rate);
        let v_rel = kin.velocity_at(&pen.point) - v_plane(&pen.point);
        let f = fn_ * n + pc.friction.force(fn_, &(v_rel - n * n.dot(&v_rel)));
        s.add_force_at(b, &f, &pen.point);
        s.plane_force[p] += f;
        s.elastic_energy += law_energy(&pc.law, pen.depth);
    }
    for (k, ec) in d.ellipsoid_contacts.iter().enumerate() {
        let (ba, bb) = a.ellipsoid_contacts()[k];
        let (ka, kb) = (s.bodies[ba], s.bodies[bb]);
        let e1 = ellipsoid_at(&ka, &d.bodies[ba].ellipsoids[ec.ellipsoid_a]);
        let e2 = ellipsoid_at(&kb, &d.bodies[bb].ellipsoids[ec.ellipsoid_b]);
        let (state, guess) = &mut s.ellipsoid_contacts[k];
        // bounding spheres apart: no contact (skips the iterative depth search for most pairs)
        let reach = e1.semi_axes.max() + e2.semi_axes.max();
        let apart = (e1.centre - e2.centre).norm_squared() > reach * reach;
        let found = if apart { None } else { ellipsoid_ellipsoid_from(&e1, &e2, *guess) };
        let Some(pen) = found else {
            ec.law.step(state, 0.0, 0.0);
            continue;
        };
        *guess = Some(pen.normal);
        let n = pen.normal.into_inner();
        let v_rel = kb.velocity_at(&pen.point) - ka.velocity_at(&pen.point);
        let fn_ = ec.law.step(state, pen.depth, -n.dot(&v_rel));
        let f = fn_ * n + ec.friction.force(fn_, &(v_rel - n * n.dot(&v_rel)));
        s.add_force_at(bb, &f, &pen.point);
        s.add_force_at(ba, &-f, &pen.point);
        s.elastic_energy += law_energy(&ec.law, pen.depth);
    }
}

/// World-frame inverse inertia tensor of body `b` [1/(kg m^2)].
fn inv_inertia(a: &Assembly, s: &State, b: usize) -> nalgebra::Matrix3<f64> {
    let bd = &a.desc().bodies[b];
    let r = (s.bodies[b].rotation * bd.principal_axes).to_rotation_matrix();
    r.matrix()
        * nalgebra::Matrix3::from_diagonal(&bd.principal_inertia.map(|i| 1.0 / i))
        * r.matrix().transpose()
}

/// [`Stage::JointResistance`]. Viscous joint damping is taken implicitly over the step `dt` \[s\]
/// ([`crate::forces::joint::ResistanceLaw::torque_implicit`]): explicit damping of the light neck
/// between two damped joints is unstable at dt = 1e-4 s with the ATB 95th male's coefficients.
pub fn joint_resistance(a: &Assembly, s: &mut State, dt: f64) {
    let d = a.desc();
    if d.hold_joints {
        // locked joints: the joint constraint carries every torque
        return;
    }
    for (j, jd) in d.joints.iter().enumerate() {
        let Some(r) = &jd.resistance else { continue };
        let jr = &a.joints()[j];
        let (kp, kc) = (s.bodies[jr.parent], s.bodies[jr.child]);
        let frame = |q: UnitQuaternion<f64>, f: UnitQuaternion<f64>| q * f;
        let m = JointMotion {
            parent: frame(kp.rotation, jd.frame_in_parent),
            child: frame(kc.rotation, jr.frame_in_child),
            omega_parent: kp.omega,
            omega_child: kc.omega,
        };
        let k_world = s.inv_inertia[jr.parent] + s.inv_inertia[jr.child];
        let jm = m.parent.to_rotation_matrix();
        let k_joint = jm.matrix().transpose() * k_world * jm.matrix();
        let t = r.torque_implicit(&m, &k_joint, dt);
        s.torque[jr.child] += t.torque_on_child;
        s.torque[jr.parent] -= t.torque_on_child;
        s.joint_torque[j] = t.torque_on_child;
        s.elastic_energy += joint_energy(r, &t);
    }
}

/// [`Stage::Belts`]. Each span's length rate is the exact rate of its length from the velocities of
/// the material points at its ends; each point on a body ellipsoid gets its outward normal (for
/// lift-off, [`crate::forces::belt`]); forces at seat anchors act on the prescribed seat and are
/// dropped. The stored elastic energy is `sum_k B_k W(e_k)`, `W` the area under the loading function
/// in strain, `B_k` the span's reference length.
pub fn belts(a: &Assembly, s: &mut State) {
    let d = a.desc();
    for (k, bd) in d.belts.iter().enumerate() {
        let pts = &a.belt_points()[k];
        for (i, p) in pts.iter().enumerate() {
            s.belt_points[k][i] = match p {
                ResolvedBeltPoint::Seat(x) => s.seat.to_inertial(x),
                ResolvedBeltPoint::Body(b, x) => s.bodies[*b].point(x),
            };
        }
        let vel = |i: usize, x: &Vector3<f64>| match pts[i] {
            ResolvedBeltPoint::Seat(_) => s.seat.velocity_at(x),
            ResolvedBeltPoint::Body(b, _) => s.bodies[b].velocity_at(x),
        };
        let xs = &s.belt_points[k];
        for i in 0..xs.len() - 1 {
            s.belt_length_rates[k][i] = match (xs[i + 1] - xs[i]).try_normalize(0.0) {
                Some(u) => u.dot(&(vel(i + 1, &xs[i + 1]) - vel(i, &xs[i]))),
                None => 0.0,
            };
        }
        for (i, p) in pts.iter().enumerate() {
            s.belt_normals[k][i] = match (p, bd.belt.surfaces()[i]) {
                (ResolvedBeltPoint::Body(b, x), Some(sf)) => Some(s.bodies[*b].rotation * sf.normal(x)),
                _ => None,
            };
        }
        s.belt_tension[k] = bd.belt.step_on_surfaces(
            &mut s.belts[k],
            &s.belt_points[k],
            &s.belt_normals[k],
            &s.belt_length_rates[k],
            &mut s.belt_forces[k],
        );
        let st = &s.belts[k];
        s.elastic_energy += st
            .reference_m()
            .iter()
            .zip(st.strain())
            .map(|(b, e)| b * law_energy(&bd.belt.law, *e))
            .sum::<f64>();
        for (i, p) in pts.iter().enumerate() {
            if let ResolvedBeltPoint::Body(b, _) = p {
                let (f, x) = (s.belt_forces[k][i], s.belt_points[k][i]);
                s.add_force_at(*b, &f, &x);
            }
        }
    }
}

/// [`Stage::Wind`]: from t = 0 on (no wind during the settle), the pressure of each law at `t`
/// (the velocity law from the named C.G.'s velocity relative to the ground, per ground-axes
/// component), then each allocation's load on its body ellipsoid beyond its wind plane, shaded by
/// its blockers; force and moment on the body. With `update` false the last loads are applied again
/// (zero-order hold between updates, [`crate::engine::run::Settings::wind_every`]). A grid
/// allocation's geometry is refreshed when its configuration has shifted by more than
/// `refresh_m` \[m\] (0: every update; [`crate::forces::wind_refresh`]).
pub fn wind(a: &Assembly, s: &mut State, update: bool, refresh_m: f64) {
    let d = a.desc();
    if s.t < 0.0 || d.wind.is_empty() {
        return;
    }
    if update || s.t == 0.0 {
        wind_loads(a, s, refresh_m);
    }
    for (k, w) in a.wind().iter().enumerate() {
        s.force[w.body] += s.wind_force[k];
        s.torque[w.body] += s.wind_moment[k];
    }
}

/// The wind laws' pressures at `t` and each allocation's load, into `s.wind_force` / `s.wind_moment`
/// (scratch vectors of the state reused, no allocation per step).
fn wind_loads(a: &Assembly, s: &mut State, refresh_m: f64) {
    let d = a.desc();
    let to_ground = d.ground.to_ground;
    let mut pressure = std::mem::take(&mut s.wind_pressure);
    pressure.clear();
    pressure.extend(d.wind_pressures.iter().zip(a.wind_sources()).map(|(p, src)| {
        let p_ground = match p {
            WindLaw::Velocity(VelocityPressure { density_kg_m3, .. }) => {
                let v = src.map_or(s.seat.velocity, |b| s.bodies[b].velocity);
                velocity_pressure_ground(&d.ground.air_velocity_ground(&v), *density_kg_m3, 1.0)
            }
            WindLaw::Table(PressureTable { time_s, pressure_ground_pa }) => {
                interpolate_vec3(time_s, pressure_ground_pa, s.t)
            }
        };
        to_ground.inverse_transform_vector(&p_ground)
    }));
    let mut blockers = std::mem::take(&mut s.wind_blockers);
    for (k, (wd, w)) in d.wind.iter().zip(a.wind()).enumerate() {
        let cd = wd.drag.as_deref().map_or(1.0, |t| crate::numerics::interp::interpolate(t, s.t));
        let p = pressure[wd.pressure] * cd;
        let kin = s.bodies[w.body];
        let ell = ellipsoid_at(&kin, &d.bodies[w.body].ellipsoids[wd.ellipsoid]);
        let plane = plane_at(&wd.plane, wd.plane_frame, s.t, &s.seat, &d.ground);
        let load = match wd.method {
            WindMethod::Grid => {
                blockers.clear();
                blockers.extend(
                    w.body_blockers
                        .iter()
                        .map(|&(b, e)| ellipsoid_at(&s.bodies[b], &d.bodies[b].ellipsoids[e])),
                );
                blockers.extend(wd.blockers.iter().filter_map(|bl| match bl {
                    WindBlockerDesc::Seat(e) => Some(PosedEllipsoid {
                        centre: s.seat.to_inertial(&e.centre),
                        rotation: s.seat.rotation * e.rotation,
                        semi_axes: e.semi_axes,
                    }),
                    WindBlockerDesc::Body(..) => None,
                }));
                held_grid_load(&mut s.wind_held[k], refresh_m, &ell, &kin.position, &plane, &p, &blockers)
            }
            WindMethod::EntireArea => area_load(&ell, &kin.position, &plane, &p),
        };
        s.wind_force[k] = load.force;
        s.wind_moment[k] = load.moment;
    }
    s.wind_pressure = pressure;
    s.wind_blockers = blockers;
}

/// [`Stage::SettleDamping`]: while `t < 0`, force `-rate m_i (v_i - v_seat)` \[N\] and torque
/// `-rate I_i w_i` [N m] on every body (`rate` [1/s], `I_i` the inertia tensor in the engine frame).
pub fn settle_damping(a: &Assembly, s: &mut State, rate: f64) {
    if s.t >= 0.0 || rate == 0.0 {
        return;
    }
    for (i, b) in a.desc().bodies.iter().enumerate() {
        let k = s.bodies[i];
        s.force[i] -= rate * b.mass * (k.velocity - s.seat.velocity_at(&k.position));
        let axes = k.rotation * b.principal_axes;
        let w_p = axes.inverse_transform_vector(&k.omega);
        s.torque[i] -= rate * axes.transform_vector(&b.principal_inertia.component_mul(&w_p));
    }
}

/// [`Stage::ApplyForces`].
/// Stops with [`Error::Diverged`] (time and body) when a force or torque is not finite: a force law
/// overflowed (for example a force-deflection function scaled past `f64`), and rapier would carry on
/// with the bodies held or flung.
pub fn apply_forces(a: &Assembly, world: &mut World, s: &State) -> Result<()> {
    for i in 0..s.force.len() {
        if !s.force[i].iter().chain(s.torque[i].iter()).all(|v| v.is_finite()) {
            return Err(Error::Diverged {
                time_s: s.t,
                location: a.desc().bodies[i].name.clone(),
                msg: format!(
                    "non-finite applied force {:?} N / torque {:?} N m from the force stages (a contact, \
                     belt, joint or wind law overflowed: check scaled force-deflection functions)",
                    s.force[i].as_slice(),
                    s.torque[i].as_slice()
                ),
            });
        }
        world.apply(i, &s.force[i], &s.torque[i]);
    }
    Ok(())
}

/// Kinetic energy (translation + rotation) and gravitational potential energy `-sum m_i g . x_i`
/// of the bodies \[J\], engine frame.
pub fn body_energy(a: &Assembly, s: &State) -> (f64, f64) {
    let d = a.desc();
    d.bodies.iter().zip(&s.bodies).fold((0.0, 0.0), |(ke, pe), (b, k)| {
        let w_p = (k.rotation * b.principal_axes).inverse_transform_vector(&k.omega);
        let ke_b = 0.5 * b.mass * k.velocity.norm_squared()
            + 0.5 * w_p.dot(&b.principal_inertia.component_mul(&w_p));
        (ke + ke_b, pe - b.mass * d.gravity.dot(&k.position))
    })
}
