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
//! # Frames (right-handed, ATB axes: x forward, y right, z down; ARCHITECTURE.md "Frames")
//! * **Body frame** (ATB's segment frame), one per segment: origin at the segment C.G., axes as above in
//!   the standing reference posture. Joint locations, ellipsoid centres and belt points on a segment are
//!   in its frame, relative to its C.G.
//! * **Seat frame** (the deck's segment-16 frame): fixed in the seat, origin at the seat reference point
//!   (intersection of the back plane and the seat-pan plane on the centre line), the seat segment's C.G.
//!   in ATB's convention. Seat planes, seat belt anchors and the initial posture of the validated model
//!   are in it.
//! * **Ground frame** (still air; ATB's inertial frame; the aircraft frame at t = 0): gravity along +z.
//!   The seat's initial pose, card C columns with motion reference 0 and the ground- and aircraft-fixed
//!   planes are in it.
//! * **Aircraft frame**: flies at constant velocity, taken to be the seat's initial velocity: at rest in
//!   the engine frame.
//! * **Engine frame**: the seat frame at t = 0, moving at the seat's initial ground velocity (Galilean);
//!   [`assembly`], [`seat_motion`] and [`ground`] work in it.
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
