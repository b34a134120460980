//! The validated, immutable SI description of a multibody occupant in a seat: an **assembly**.
//!
//! Build an [`AssemblyDesc`] (plain data, names as references) and validate it with
//! [`Assembly::new`], which resolves every name to an index, checks the joint tree and derives the
//! child joint frames. Frames and sign conventions are those of the module [`crate::engine`]:
//! the seat frame and every body frame follow ATB (x forward, y right, z down); every body frame has
//! its origin at the body's C.G.
//!
//! The description's types are in [`desc`] (bodies, joints, seat, contacts, belts, windblast pressure
//! laws and allocations, the whole [`desc::AssemblyDesc`]); this module holds
//! the validated [`Assembly`] and its index-resolved parts, and `resolve` its constructor
//! [`Assembly::new`] (name resolution and checks).

pub mod desc;
mod resolve;

use nalgebra::{UnitQuaternion, Vector3};

use crate::model::assembly::desc::AssemblyDesc;

/// A resolved wind allocation: body indices.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedWind {
    /// Index of the loaded body.
    pub body: usize,
    /// Blockers on bodies: `(body, ellipsoid)`; seat blockers stay in the description.
    pub body_blockers: Vec<(usize, usize)>,
}

/// A resolved joint.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedJoint {
    /// Index of the parent body.
    pub parent: usize,
    /// Index of the child body.
    pub child: usize,
    /// Joint frame orientation relative to the child's body frame (joint frame to child frame),
    /// derived so that the two joint frames coincide in the initial posture.
    pub frame_in_child: UnitQuaternion<f64>,
}

/// A resolved belt point: fixed in the seat (seat frame \[m\]) or in a body (its index, and the
/// point in its body frame \[m\]).
pub type ResolvedBeltPoint = desc::Attachment<Vector3<f64>, usize, Vector3<f64>>;

/// The validated assembly: the description plus resolved indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    desc: AssemblyDesc,
    joints: Vec<ResolvedJoint>,
    /// Joint indices ordered parent before child (breadth-first from the root).
    joint_order: Vec<usize>,
    plane_contacts: Vec<(usize, usize)>,
    ellipsoid_contacts: Vec<(usize, usize)>,
    belt_points: Vec<Vec<ResolvedBeltPoint>>,
    wind: Vec<ResolvedWind>,
    /// Per wind pressure: the body whose velocity makes it (`None`: the seat or a table).
    wind_sources: Vec<Option<usize>>,
}

/// Tolerance on the initial coincidence of a joint's two points \[m\].
pub const JOINT_GAP_TOL: f64 = 1e-6;

impl Assembly {
    /// The description this assembly was validated from.
    pub fn desc(&self) -> &AssemblyDesc {
        &self.desc
    }

    /// Resolved joints, in the order of [`AssemblyDesc::joints`].
    pub fn joints(&self) -> &[ResolvedJoint] {
        &self.joints
    }

    /// Joint indices ordered parent before child (breadth-first from `bodies[0]`).
    pub fn joint_order(&self) -> &[usize] {
        &self.joint_order
    }

    /// `(plane index, body index)` of each plane contact, in the order of the description.
    pub fn plane_contacts(&self) -> &[(usize, usize)] {
        &self.plane_contacts
    }

    /// `(body a, body b)` of each ellipsoid contact, in the order of the description.
    pub fn ellipsoid_contacts(&self) -> &[(usize, usize)] {
        &self.ellipsoid_contacts
    }

    /// Resolved points of each belt.
    pub fn belt_points(&self) -> &[Vec<ResolvedBeltPoint>] {
        &self.belt_points
    }

    /// Resolved wind allocations, in the order of [`AssemblyDesc::wind`].
    pub fn wind(&self) -> &[ResolvedWind] {
        &self.wind
    }

    /// Per wind pressure, the body whose C.G. velocity makes it (`None`: the seat, or a table law).
    pub fn wind_sources(&self) -> &[Option<usize>] {
        &self.wind_sources
    }

    /// Total mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.desc.bodies.iter().map(|b| b.mass).sum()
    }
}
