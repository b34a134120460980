//! The multibody engine: an ATB-style occupant of rigid bodies, joints, contacts and belts, moved by
//! a prescribed seat, integrated by rapier.
//!
//! ## Frames (ATB convention: x forward, y right, z down; ARCHITECTURE.md "Frames")
//! * **Engine frame**: the seat frame at the pulse start, moving at the seat's initial ground velocity
//!   (Galilean; [`crate::model::ground::GroundFrame`] relates it to the ground frame). rapier integrates the
//!   bodies here; every body state, force and torque of this module is in it unless its name says otherwise.
//!   Gravity is [`crate::model::assembly::desc::AssemblyDesc::gravity`], `(0, 0, +g)` for an upright seat.
//! * **Seat frame**: fixed in the seat; coincides with the engine frame until the pulse
//!   starts, then moves and turns with the prescribed 6-DoF motion ([`crate::model::seat_motion::SeatMotion`]). Seat
//!   planes, belt anchors and initial poses are given in it; recorded C.G. positions are in it.
//! * **Body frames**: one per body, origin at the body's C.G. (required: rapier's multibody
//!   dynamics assume it), axes fixed in the body; ellipsoids, joint points and belt points are in it.
//! * **Ground frame** (still air; the decks' "inertial") and **aircraft frame** (at rest in the engine
//!   frame): ground- and aircraft-fixed planes are fixed in them; the wind's velocity law and the recorded
//!   seat attitude are relative to the ground.
//! * **Joint frames**: fixed in parent and child, coinciding in the initial posture (the neutral
//!   posture of the joint springs); see [`crate::model::assembly::desc::JointDesc::frame_in_parent`].
//!
//! ## How the seat couples
//! The seat is not a rapier body. Its state at time t is the integral of its piecewise-linear linear
//! and angular accelerations (RK4 on a knot-aligned grid, round-off accurate; see [`crate::model::seat_motion`]). Every coupling to it (plane contacts, belts anchored on it) is a force computed by
//! egress from the seat pose and velocity at t and the bodies' state at t, applied to the bodies as
//! rapier user forces, constant over the step (one substep, `num_solver_iterations = 1`).
//!
//! ## Joints ([`crate::spec::choice::JointMethod`])
//! *Impulse*: rapier impulse joints (spherical / revolute). *Multibody*: rapier reduced-coordinate
//! joints, root = `bodies[0]` (dynamic, free), default DOF damping zeroed, link velocities from
//! the Jacobians. In both, joint resistance torques come from the true relative rotation of the
//! two joint frames ([`crate::forces::joint`]) and act equal and opposite on child and parent.
//!
//! ## A step
//! [`stages::STAGES`], in order: `SeatKinematics`, `BodyState`, `DivergenceCheck`, `Contacts`,
//! `JointResistance`, `Belts`, `Wind`, `SettleDamping`, `Record`, `ApplyForces`, `Integrate`.
//!
//! ## Settle
//! The run starts at `t = -settle_s` in the initial posture at rest; the seat is stationary until
//! t = 0 (the pulse start) and the occupant settles under gravity, optionally with an extra damping
//! ([`run::Settings::settle_damping`]) that is switched off at t = 0. Only t >= 0 is recorded.

pub mod energy;
pub mod record;
pub mod run;
pub mod stages;
pub mod state;
pub mod world;
