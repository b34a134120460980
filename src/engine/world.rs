//! The rapier side: occupant bodies as dynamic rapier bodies in the engine frame, joined by impulse
//! or multibody joints. No colliders: every contact, belt and joint resistance is a force computed by
//! egress and applied as a user force ([`World::apply`]), held constant over one step (one substep).
//!
//! Conversions between nalgebra (egress's API) and glam (rapier's math) are done component-wise here.

use nalgebra::{UnitQuaternion, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::prelude::*;

use crate::model::assembly::Assembly;
use crate::spec::choice::JointMethod;

/// Pose and velocity of one body, engine frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyKinematics {
    /// Position of the C.G. (body frame origin), engine frame \[m\].
    pub position: Vector3<f64>,
    /// Rotation from the body frame to the engine frame.
    pub rotation: UnitQuaternion<f64>,
    /// Velocity of the C.G., engine frame [m/s].
    pub velocity: Vector3<f64>,
    /// Angular velocity, engine frame [rad/s].
    pub omega: Vector3<f64>,
}

impl BodyKinematics {
    /// Velocity [m/s] of the body's material point at engine-frame position `x` \[m\].
    #[inline]
    pub fn velocity_at(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.velocity + self.omega.cross(&(x - self.position))
    }

    /// Engine-frame position \[m\] of the body-frame point `p` \[m\].
    #[inline]
    pub fn point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.position + self.rotation * p
    }
}

#[inline]
pub(crate) fn to_glam(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

#[inline]
fn from_glam(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

#[inline]
fn rot_to_glam(q: &UnitQuaternion<f64>) -> Rotation {
    Rotation::from_xyzw(q.i, q.j, q.k, q.w)
}

#[inline]
fn rot_from_glam(q: Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
}

/// The rapier world of one run.
pub struct World {
    method: JointMethod,
    gravity: Vector,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: DefaultBroadPhase,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd: CCDSolver,
    handles: Vec<RigidBodyHandle>,
    /// Multibody link id of each body (multibody method only).
    links: Vec<usize>,
    /// Scratch: generalized velocity of the multibody.
    qdot: nalgebra::DVector<f64>,
}

impl World {
    /// Build the world for `assembly` in its initial posture (seat frame = engine frame, at rest),
    /// stepping by `dt` \[s\] with `pgs_iterations` internal PGS iterations (impulse joints).
    pub fn new(assembly: &Assembly, method: JointMethod, dt: f64, pgs_iterations: usize) -> Self {
        let desc = assembly.desc();
        let params = IntegrationParameters {
            dt,
            // One substep: user forces are held constant over the step (NOTES §3).
            num_solver_iterations: 1,
            num_internal_pgs_iterations: pgs_iterations.max(1),
            // No silent velocity clamp and no CCD (there are no colliders).
            normalized_max_linear_velocity: f64::MAX,
            max_ccd_substeps: 0,
            ..IntegrationParameters::default()
        };
        let mut bodies = RigidBodySet::new();
        let handles: Vec<_> = desc
            .bodies
            .iter()
            .map(|b| {
                let mass = MassProperties::with_principal_inertia_frame(
                    Vector::ZERO,
                    b.mass,
                    to_glam(&b.principal_inertia),
                    rot_to_glam(&b.principal_axes),
                );
                let rb = RigidBodyBuilder::dynamic()
                    .pose(Pose::from_parts(to_glam(&b.position), rot_to_glam(&b.orientation)))
                    .additional_mass_properties(mass)
                    .can_sleep(false)
                    .linear_damping(0.0)
                    .angular_damping(0.0)
                    .build();
                bodies.insert(rb)
            })
            .collect();
        let mut impulse_joints = ImpulseJointSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        for &j in assembly.joint_order() {
            let (jd, jr) = (&desc.joints[j], &assembly.joints()[j]);
            // rapier's free revolute axis is the joint frames' x axis: turn x onto the pin axis.
            let (mask, to_axis) = match jd.pin_axis {
                _ if desc.hold_joints => (JointAxesMask::LOCKED_FIXED_AXES, UnitQuaternion::identity()),
                None => (JointAxesMask::LOCKED_SPHERICAL_AXES, UnitQuaternion::identity()),
                Some(axis) => (
                    JointAxesMask::LOCKED_REVOLUTE_AXES,
                    UnitQuaternion::rotation_between(&Vector3::x(), &axis).unwrap_or_else(|| {
                        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
                    }),
                ),
            };
            let f1 =
                Pose::from_parts(to_glam(&jd.point_in_parent), rot_to_glam(&(jd.frame_in_parent * to_axis)));
            // The kinematic joint frame in the child coincides with the parent's in the initial posture
            // (rapier's multibody joints place the child at zero joint coordinates from these frames);
            // the springs' neutral (`jr.frame_in_child`) may differ from it (ATB deck frames).
            let (bp, bc) = (&desc.bodies[jr.parent], &desc.bodies[jr.child]);
            let kinematic = bc.orientation.inverse() * bp.orientation * jd.frame_in_parent;
            let f2 = Pose::from_parts(to_glam(&jd.point_in_child), rot_to_glam(&(kinematic * to_axis)));
            let joint = GenericJointBuilder::new(mask).local_frame1(f1).local_frame2(f2).build();
            let (p, c) = (handles[jr.parent], handles[jr.child]);
            match method {
                JointMethod::Impulse => {
                    impulse_joints.insert(p, c, joint, true);
                }
                JointMethod::Multibody => {
                    multibody_joints
                        .insert(p, c, joint, true)
                        .expect("validated tree: child is a fresh root");
                }
            }
        }
        let mut links = vec![0; handles.len()];
        let mut ndofs = 0;
        if method == JointMethod::Multibody && !desc.joints.is_empty() {
            for (i, h) in handles.iter().enumerate() {
                links[i] = multibody_joints.rigid_body_link(*h).expect("every body is a link").id;
            }
            let mb_ix = multibody_joints.rigid_body_link(handles[0]).expect("root").multibody;
            let mb = multibody_joints.get_multibody_mut(mb_ix).expect("multibody");
            // Forward kinematics now, so that the Jacobians exist before the first step.
            mb.forward_kinematics(&bodies, true);
            mb.damping_mut().fill(0.0);
            ndofs = mb.ndofs();
        }
        Self {
            method,
            gravity: to_glam(&desc.gravity),
            params,
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: DefaultBroadPhase::new(),
            narrow_phase: NarrowPhase::new(),
            bodies,
            colliders: ColliderSet::new(),
            impulse_joints,
            multibody_joints,
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            handles,
            links,
            qdot: nalgebra::DVector::zeros(ndofs),
        }
    }

    /// Whether the multibody path is active (multibody method with at least one joint).
    fn uses_multibody(&self) -> bool {
        self.method == JointMethod::Multibody && !self.qdot.is_empty()
    }

    /// Read every body's current pose and velocity into `out` (engine frame). For multibody links
    /// the velocities come from the body Jacobians times the generalized velocity (the rigid-body
    /// velocities rapier leaves after `step` are stale; NOTES §3).
    pub fn read(&mut self, out: &mut [BodyKinematics]) {
        for (i, h) in self.handles.iter().enumerate() {
            let rb = &self.bodies[*h];
            let pose = rb.position();
            out[i] = BodyKinematics {
                position: from_glam(pose.translation),
                rotation: rot_from_glam(pose.rotation),
                velocity: from_glam(rb.linvel()),
                omega: from_glam(rb.angvel()),
            };
        }
        if self.uses_multibody() {
            let link = self.multibody_joints.rigid_body_link(self.handles[0]).expect("root");
            let mb = self.multibody_joints.get_multibody(link.multibody).expect("multibody");
            self.qdot.copy_from(&mb.generalized_velocity());
            for (i, k) in out.iter_mut().enumerate() {
                let jac = mb.body_jacobian(self.links[i]);
                assert_eq!(jac.ncols(), self.qdot.len(), "multibody Jacobian out of date");
                let v = jac * &self.qdot;
                k.velocity = Vector3::new(v[0], v[1], v[2]);
                k.omega = Vector3::new(v[3], v[4], v[5]);
            }
        }
    }

    /// Give every body the velocity of a rigid motion: C.G. velocity `velocity_at(x)` at its C.G. `x`
    /// and angular velocity `omega` [rad/s], engine frame (the occupant moving with a seat that
    /// is already turning at the start). Multibody: the root's free joint takes the rigid motion and
    /// every other joint rate is zero.
    pub fn set_rigid_motion(
        &mut self,
        velocity_at: impl Fn(&Vector3<f64>) -> Vector3<f64>,
        omega: &Vector3<f64>,
    ) {
        for h in &self.handles {
            let rb = &mut self.bodies[*h];
            let x = from_glam(rb.position().translation);
            rb.set_linvel(to_glam(&velocity_at(&x)), true);
            rb.set_angvel(to_glam(omega), true);
        }
        if self.uses_multibody() {
            let root = from_glam(self.bodies[self.handles[0]].position().translation);
            let link = self.multibody_joints.rigid_body_link(self.handles[0]).expect("root");
            let mb = self.multibody_joints.get_multibody_mut(link.multibody).expect("multibody");
            // the root link's Jacobian columns of its free joint map its 6 rates to its twist
            let jac = mb.body_jacobian(self.links[0]).fixed_view::<6, 6>(0, 0).into_owned();
            let v = velocity_at(&root);
            let twist = nalgebra::Vector6::new(v.x, v.y, v.z, omega.x, omega.y, omega.z);
            let rates = jac.lu().solve(&twist).unwrap_or_else(nalgebra::Vector6::zeros);
            let mut q = mb.generalized_velocity_mut();
            q.fill(0.0);
            q.fixed_rows_mut::<6>(0).copy_from(&rates);
        }
    }

    /// Set the user force \[N\] (through the C.G.) and torque [N m] on body `i`, engine frame,
    /// replacing the previous ones; they act over the next [`step`](Self::step).
    pub fn apply(&mut self, i: usize, force: &Vector3<f64>, torque: &Vector3<f64>) {
        let rb = &mut self.bodies[self.handles[i]];
        rb.reset_forces(false);
        rb.reset_torques(false);
        rb.add_force(to_glam(force), false);
        rb.add_torque(to_glam(torque), false);
    }

    /// Advance the world by one step `dt` (gravity plus the user forces set by [`apply`](Self::apply)).
    pub fn step(&mut self) {
        self.pipeline.step(
            self.gravity,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
    }
}
