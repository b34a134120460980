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
