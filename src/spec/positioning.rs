//! A posture file (`postures/*.ron`, `--posture NAME|FILE`): how an occupant is seated before the
//! run, as seat tests seat a manikin. It gives the segment angles, then the seating procedure: the
//! pelvis and torso against the back, the pelvis and thighs on the cushion, the head against the head
//! pad, the feet on the floor, each by the seat planes' roles (`model::role`), and whether the joints
//! hold the posture while the occupant settles. The procedure itself is `scenario::build::position`.

use serde::{Deserialize, Serialize};

use crate::spec::choice::PlaneRole;
use crate::spec::occupant::OrientationSpec;
use crate::spec::scenario::JointNeutral;

/// A posture file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositioningSpec {
    /// Its name (`ejection`, `deck`, ...).
    pub name: String,
    /// Where its values come from.
    pub source: String,
    /// Segment orientations in the seat frame (x forward, y right, z down; yaw, pitch, roll \[deg\]),
    /// replacing the occupant file's for the segments named; the others keep the occupant file's.
    #[serde(default)]
    pub segment_angles: Vec<OrientationSpec>,
    /// The seating procedure; `None`: the occupant file's own root position is kept.
    #[serde(default)]
    pub seating: Option<SeatingSpec>,
    /// Hold every joint at the posture's angles during the 1 g settle (stiff springs about the
    /// positioned posture, as a seat test's technician holds a manikin while the harness is fitted),
    /// so the settle finds the contact and belt equilibrium of this posture; `false`: the joints' own
    /// resistance acts during the settle (the occupant slumps as its joint springs let it).
    pub hold_during_settle: bool,
    /// What the joint springs take as neutral in the run; `None`: what the occupant file says
    /// (ATB's joint frames for a deck occupant). A scenario's `joint_neutral` overrides it.
    #[serde(default)]
    pub joint_neutral: Option<JointNeutral>,
}

/// The seating procedure: which segments are placed against which plane roles, in this order:
/// torso lean, then the whole body translated until the `back` segments touch the back (plus
/// `back_gap_m`) and the `pan` segments touch the cushion, then each `reach` in turn (the thighs onto
/// the cushion, the head onto the head pad, the feet onto the floor), each by turning one joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatingSpec {
    /// Segments whose ellipsoids are placed against the seat's `Back` planes (those of them with a
    /// plane contact there).
    pub back: Vec<String>,
    /// Segments whose ellipsoids are placed on the seat's `Cushion` planes.
    pub pan: Vec<String>,
    /// Clearance between the back segments and the back plane \[m\], >= 0 (the pelvis sits this much
    /// forward on the cushion).
    #[serde(default)]
    pub back_gap_m: f64,
    /// Extra pitch of the torso \[deg\] about the seat's y axis (positive: top rearward, ATB pitch
    /// sign), applied to the root and every segment not distal to a `reach` pivot on a `Cushion`
    /// plane (the legs), before the placement.
    #[serde(default)]
    pub torso_lean_deg: f64,
    /// Segments brought to a plane role by turning a joint, in order.
    #[serde(default)]
    pub reach: Vec<ReachSpec>,
}

/// What a reach places a segment against.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Onto {
    /// The seat's planes of this role.
    Plane(PlaneRole),
    /// This segment's own ellipsoid.
    Segment(String),
}

/// One segment brought to a plane role or another segment by turning one joint about the seat's y
/// axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReachSpec {
    /// The segment placed (its own ellipsoid).
    pub segment: String,
    /// What it is placed against: the planes of a role the seat gives a contact with the segment
    /// (`Plane(Cushion)`, `Plane(HeadPad)`, `Plane(Floor)`, ...), or another segment the seat gives a
    /// segment contact with it (`Segment("RUL")`: the forearm on the thigh; touching, `gap_m` 0).
    pub onto: Onto,
    /// The joint turned: its child and everything distal to it turn about the joint centre.
    pub pivot_joint: String,
    /// Clearance to the plane \[m\] (>= 0; 0: touching).
    #[serde(default)]
    pub gap_m: f64,
    /// Largest turn of the pivot allowed \[deg\] (> 0): a segment that cannot reach within it is
    /// refused when `required`, else left at its closest with a note.
    pub max_turn_deg: f64,
    /// Whether the reach must succeed (the head on the head pad); `false`: a short occupant's feet
    /// may hang above the floor.
    pub required: bool,
}
