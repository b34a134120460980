//! The occupant file (`occupants/*.ron`): its segments and their contact ellipsoids, joints and their
//! springs, joint-torque functions (ATB cards E.7), and the initial posture. The seat's own rigid
//! segment is a [`SegmentSpec`] too.

use serde::{Deserialize, Serialize};

use super::common::V3;
use crate::spec::choice::JointKind;

/// An occupant file (`occupants/*.ron`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OccupantSpec {
    /// Human-readable name.
    pub name: String,
    /// Where the data come from (deck and cards).
    pub source: String,
    /// Free notes: decoding, estimates.
    #[serde(default)]
    pub notes: Vec<String>,
    /// Body segments; the first must be the root, `LT`.
    pub segments: Vec<SegmentSpec>,
    /// Joints, each joining a parent segment to a child segment.
    pub joints: Vec<JointSpec>,
    /// Tabulated joint-torque functions (ATB card E.7), referenced by [`JointSpringSpec::torque_function`].
    #[serde(default)]
    pub torque_functions: Vec<TorqueFunctionSpec>,
    /// Initial seated posture.
    pub posture: PostureSpec,
    /// Neutral (zero-torque) position of the joint springs: `JointFrames` (ATB: where each joint's
    /// parent and child frames coincide; the default) or `InitialPosture` (for files whose joint-axis
    /// angles are estimates).
    #[serde(default)]
    pub spring_neutral: Option<SpringNeutral>,
}

/// Neutral position of the joint springs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpringNeutral {
    /// Where the parent's and child's joint frames coincide (ATB semantics).
    JointFrames,
    /// The initial seated posture.
    InitialPosture,
}

/// One rigid segment (ATB card B.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    /// Segment name (`LT`, `CT`, ...).
    pub name: String,
    /// Weight \[lbf\] under standard gravity.
    pub weight_lb: Option<f64>,
    /// Mass \[kg\].
    pub mass_kg: Option<f64>,
    /// Principal moments of inertia about the C.G. [lbf s^2 in].
    pub principal_moments_lb_in_s2: Option<V3>,
    /// Principal moments of inertia about the C.G. [kg m^2].
    pub principal_moments_kg_m2: Option<V3>,
    /// Orientation of the principal axes in the segment frame: yaw, pitch, roll \[deg\] (ATB card B.2.B).
    #[serde(default)]
    pub principal_axes_yaw_pitch_roll_deg: V3,
    /// Contact ellipsoid.
    pub ellipsoid: EllipsoidSpec,
}

/// A contact ellipsoid aligned with the segment axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EllipsoidSpec {
    /// Semi-axes along the segment x, y, z \[in\].
    pub semi_axes_in: Option<V3>,
    /// Semi-axes along the segment x, y, z \[m\].
    pub semi_axes_m: Option<V3>,
    /// Centre relative to the segment C.G., in the segment frame \[in\].
    pub centre_in: Option<V3>,
    /// Centre relative to the segment C.G., in the segment frame \[m\].
    pub centre_m: Option<V3>,
}

/// One joint (ATB cards B.3, B.4, B.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// Joint name (`P`, `W`, ...).
    pub name: String,
    /// Parent segment name (ATB "Seg JNT").
    pub parent: String,
    /// Child segment name (ATB "Seg J+1").
    pub child: String,
    /// Ball or pin.
    pub kind: JointKind,
    /// Joint location relative to the parent C.G., parent frame \[in\].
    pub location_in_parent_in: Option<V3>,
    /// Joint location relative to the parent C.G., parent frame \[m\].
    pub location_in_parent_m: Option<V3>,
    /// Joint location relative to the child C.G., child frame \[in\].
    pub location_in_child_in: Option<V3>,
    /// Joint location relative to the child C.G., child frame \[m\].
    pub location_in_child_m: Option<V3>,
    /// Joint-frame orientation in the parent frame: yaw, pitch, roll \[deg\].
    #[serde(default)]
    pub parent_frame_yaw_pitch_roll_deg: V3,
    /// Joint-frame orientation in the child frame: yaw, pitch, roll \[deg\].
    #[serde(default)]
    pub child_frame_yaw_pitch_roll_deg: V3,
    /// Resistive torque characteristics.
    pub resistance: JointResistanceSpec,
}

/// Joint resistance (ATB cards B.4.A and B.5.A).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointResistanceSpec {
    /// Flexure spring.
    pub flexure: JointSpringSpec,
    /// Torsion spring (`None` for pin joints whose deck row is all zero).
    pub torsion: Option<JointSpringSpec>,
    /// Viscous coefficient [in lbf s / deg].
    pub viscous_lb_in_s_per_deg: Option<f64>,
    /// Viscous coefficient [N m s / rad].
    pub viscous_n_m_s_per_rad: Option<f64>,
    /// Coulomb friction torque [in lbf].
    pub coulomb_lb_in: Option<f64>,
    /// Coulomb friction torque [N m].
    pub coulomb_n_m: Option<f64>,
    /// Angular speed at which the full Coulomb torque acts [deg/s].
    pub coulomb_full_speed_deg_s: Option<f64>,
    /// Angular speed at which the full Coulomb torque acts [rad/s].
    pub coulomb_full_speed_rad_s: Option<f64>,
}

/// A polynomial joint spring: torque = linear θ + quadratic θ² + cubic θ³ (ATB card B.4.A), or, for
/// a ball joint's flexure, a joint-torque function (ATB: a negative linear value `-N` on the card,
/// which then discards the card's other flexure values; here: `torque_function: N` and no other field).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpringSpec {
    /// Linear coefficient [in lbf / deg].
    pub linear_lb_in_per_deg: Option<f64>,
    /// Quadratic coefficient [in lbf / deg^2].
    pub quadratic_lb_in_per_deg2: Option<f64>,
    /// Cubic coefficient [in lbf / deg^3].
    pub cubic_lb_in_per_deg3: Option<f64>,
    /// Linear coefficient [N m / rad].
    pub linear_n_m_per_rad: Option<f64>,
    /// Quadratic coefficient [N m / rad^2].
    pub quadratic_n_m_per_rad2: Option<f64>,
    /// Cubic coefficient [N m / rad^3].
    pub cubic_n_m_per_rad3: Option<f64>,
    /// ATB energy-dissipation coefficient [-]; required for a spring, absent with `torque_function`.
    pub energy_dissipation: Option<f64>,
    /// Joint stop angle \[deg\].
    pub stop_deg: Option<f64>,
    /// Joint stop angle \[rad\].
    pub stop_rad: Option<f64>,
    /// Joint-torque function id (ATB: a negative first B.4.A value `-N`): the flexure torque is
    /// [`OccupantSpec::torque_functions`] entry `N` (ball joints' flexure only).
    #[serde(default)]
    pub torque_function: Option<u32>,
}

/// A tabulated joint-torque function (ATB cards E.7): flexure torque over the flexure angle theta
/// (columns) and its azimuth phi (rows). See [`crate::forces::joint_function`] for the angles, the
/// dead band and the interpolation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorqueFunctionSpec {
    /// Function id (card E.7.a).
    pub id: u32,
    /// Deck title (card E.7.a).
    pub name: String,
    /// Card E.7.b values D0..D4 (ATB V.3 reads and ignores them: "for now a blank card"); must be 0.
    pub d: [f64; 5],
    /// Card E.7.c NTHETA: flexure angles per row, at `theta_j = 180 (j - 1) / (NTHETA - 1)` deg,
    /// `j = 1 .. NTHETA`, `>= 2`; or `<= -2`: each row is `theta0` and `-NTHETA - 1` polynomial
    /// coefficients (`polynomial_*` fields).
    pub n_theta: i32,
    /// Card E.7.c NPHI: number of rows (azimuths), `>= 1`.
    pub n_phi: usize,
    /// The NPHI rows (cards E.7.d), in deck order.
    pub rows: Vec<TorqueRowSpec>,
}

/// One row of a joint-torque function: one azimuth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorqueRowSpec {
    /// Azimuth of the row \[deg\]: row `i` (from 0) is at `-180 + 360 i / NPHI` (ATB's layout; written
    /// out for the reader and checked).
    pub phi_deg: f64,
    /// Dead-band edge theta0 \[deg\] (the deck row's first value; 0 = no dead band, zero torque at
    /// theta = 0).
    pub dead_band_deg: Option<f64>,
    /// Dead-band edge theta0 \[rad\].
    pub dead_band_rad: Option<f64>,
    /// Torque at theta_2 .. theta_NTHETA [lbf in] (the deck row's other NTHETA - 1 values).
    pub torque_lb_in: Option<Vec<f64>>,
    /// Torque at theta_2 .. theta_NTHETA [N m].
    pub torque_n_m: Option<Vec<f64>>,
    /// Polynomial rows (NTHETA < 0, in place of `torque_*`): the deck row's other `-NTHETA - 1`
    /// values, coefficients `c_1 .. c_N` of `(theta - theta0)^n` with the angles in rad
    /// [lbf in / rad^n]; the torque is 0 below `theta0`.
    #[serde(default)]
    pub polynomial_lb_in_per_rad_n: Option<Vec<f64>>,
    /// As `polynomial_lb_in_per_rad_n` [N m / rad^n].
    #[serde(default)]
    pub polynomial_n_m_per_rad_n: Option<Vec<f64>>,
}

/// The frame a posture is written in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum PostureFrameSpec {
    /// The seat frame.
    Seat,
    /// The ground frame (ATB's inertial frame), with the seat's pose in it at t = 0.
    Inertial {
        /// Seat-frame origin in the ground frame \[in\].
        seat_origin_in: V3,
        /// Seat-frame orientation in the ground frame: yaw, pitch, roll \[deg\].
        seat_yaw_pitch_roll_deg: V3,
    },
}

/// One segment's orientation in a posture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrientationSpec {
    /// Segment name.
    pub segment: String,
    /// Yaw, pitch, roll \[deg\] of the segment frame in the posture frame.
    pub yaw_pitch_roll_deg: V3,
}

/// An initial posture (ATB cards G.2, G.3): root C.G. position and every segment's orientation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PostureSpec {
    /// Frame of the values below.
    pub frame: PostureFrameSpec,
    /// Root (LT) C.G. position \[in\].
    pub root_position_in: Option<V3>,
    /// Root (LT) C.G. position \[m\].
    pub root_position_m: Option<V3>,
    /// Orientation of every segment.
    pub orientations: Vec<OrientationSpec>,
}
