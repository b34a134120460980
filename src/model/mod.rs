//! Input data and validated model of the ATB-style multibody occupant and its seat (no simulation here).
//!
//! Pipeline: RON file -> [`crate::spec`] (`occupant`, `seat`, `pulse`: serde, deck or SI units in the field
//! names, unknown fields rejected) -> [`validate`] (checks, conversion to SI) -> [`body`] (immutable validated
//! structs in SI).
//! [`load`] reads files or the built-in copies embedded in the binary.
//!
//! # Units
//! Validated structs hold SI: m, kg, kg m^2, s, N, N m, rad. The RON files may keep ATB deck units
//! (in, lbf, lbf s^2 in, deg); a weight in lbf becomes a mass through standard gravity
//! ([`crate::units::LB_MASS`]); the decks' g = 386.088 in/s^2 differs from standard gravity by 1.5e-6.
//!
//! # Frames (all right-handed)
//! * **Segment frame** (ATB): origin at the segment C.G., x forward, y right, z down in the standing
//!   reference posture. Joint locations, ellipsoid centres and belt points on a segment are in its frame,
//!   relative to its C.G.
//! * **Seat frame** (ATB vehicle style, the deck's segment-16 frame): x forward, y right, z down, origin at the
//!   seat reference point (intersection of the back plane and the seat-pan plane on the centre line). Seat planes,
//!   seat belt anchors and the initial posture of the validated model are in this frame.
//! * **Inertial frame** (ATB): x forward, y right, z down (gravity along +z). The seat's initial pose and the
//!   aircraft-fixed planes are in it.
//!
//! # Angles
//! Orientations are ATB yaw, pitch, roll: intrinsic rotations about z, then the new y, then the new x; the
//! resulting rotation `R = Rz(yaw) Ry(pitch) Rx(roll)` maps vectors in the rotated frame into the reference frame
//! (its columns are the rotated axes). A positive pitch turns x toward -z (nose up, i.e. a reclined torso).

pub mod assembly;
pub mod body;
pub mod ground;
pub mod load;
pub mod pulse;
pub mod role;
pub mod seat_motion;
pub mod seat_params;
pub mod seat_report;
pub mod validate;
