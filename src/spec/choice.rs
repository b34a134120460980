//! The choices a spec file makes that the model keeps as written: enums of plain alternatives, read by
//! serde and used unchanged by the model and the engine (one enum per choice).

use serde::{Deserialize, Serialize};

/// The role of a seat plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum PlaneRole {
    /// The seat pan: what the pelvis and thighs sit on (the planes `cushion_scale` acts on).
    Cushion,
    /// The seat back.
    Back,
    /// The head pad (head rest) on the back.
    HeadPad,
    /// A side panel (thighs, arms).
    Side,
    /// The panel below the pan's front edge (calves).
    Front,
    /// What the feet stand on: floor, rudder pedals.
    Floor,
    /// Anything else (canopy, firewall, rails, wind planes).
    Other,
}

impl PlaneRole {
    /// The role as written in tables (`cushion`, `back`, `head pad`, ...).
    pub fn label(self) -> &'static str {
        match self {
            PlaneRole::Cushion => "cushion",
            PlaneRole::Back => "back",
            PlaneRole::HeadPad => "head pad",
            PlaneRole::Side => "side",
            PlaneRole::Front => "front",
            PlaneRole::Floor => "floor",
            PlaneRole::Other => "other",
        }
    }
}

/// The body a plane is fixed in (ATB: the plane's segment).
///
/// A seat file gives a plane's points in its owner's frame: the seat frame for [`PlaneOwner::Seat`],
/// the ground frame (the aircraft frame at t = 0) for the other two. In the engine
/// ([`crate::model::ground`]) the aircraft and ground planes are given in the engine frame at t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlaneOwner {
    /// The seat: the plane moves and turns with it.
    Seat,
    /// The aircraft, flying at constant velocity: at rest in the engine frame.
    Aircraft,
    /// The ground (still air; ATB's ground segment): in the engine frame it moves at minus the
    /// frame's ground velocity.
    Ground,
}

/// How a wind allocation's loaded area is found (ATB card F.7.b, the sign of field 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum WindMethod {
    /// ATB's grid method with blocking segments (a negative segment number;
    /// [`crate::forces::wind::grid_load`]).
    Grid,
    /// ATB's entire-area method (a positive segment number; no blockers;
    /// [`crate::forces::wind::area_load`]).
    EntireArea,
}

/// How the joints are enforced (`method` in a scenario, `--method` on the command line).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum JointMethod {
    /// rapier impulse joints: maximal coordinates, iterative constraint solver, small joint gaps
    /// (fast; the default, chosen by measurement: see `validation/multibody/`).
    #[default]
    Impulse,
    /// rapier multibody joints: reduced coordinates, joints held exactly (~10x slower); root =
    /// `bodies[0]`, dynamic, with a free 6-DoF joint to the world; rapier's default 0.1 N m s/rad
    /// angular DOF damping is set to zero.
    Multibody,
}

/// The kind of a joint (ATB card B.3.A joint type).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum JointKind {
    /// Ball and socket (ATB type 0): three rotational degrees of freedom.
    Ball,
    /// Pin (ATB type 1): rotation about the y axis of the joint frame
    /// ([`crate::model::body::Joint::pin_axis_in_parent`]).
    Pin,
}
