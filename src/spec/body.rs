//! Input specs: serde structs mirroring the RON files in `occupants/` and `seats/`.
//!
//! Every struct rejects unknown fields. Field names carry their unit. Where a quantity may be given in the ATB
//! deck units (in, lb, lb s^2 in, deg, in lb / deg^J) or in SI, both fields exist and exactly one must be given
//! (e.g. `weight_lb` or `mass_kg`); [`crate::model::validate`] enforces that and converts to SI.
//! Frames and sign conventions are those of the validated model, documented in [`super`].

use serde::{Deserialize, Serialize};

/// A 3-vector as written in RON: `(x, y, z)`.
pub type V3 = [f64; 3];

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
    /// Tabulated joint-torque functions (ATB card E.7), referenced by [`SpringSpec::torque_function`].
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

/// Joint kind (ATB card B.3.A joint type).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum JointKindSpec {
    /// Ball and socket (ATB type 0).
    Ball,
    /// Pin (ATB type 1): rotation about the y axis of the joint frame.
    Pin,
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
    pub kind: JointKindSpec,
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
    pub flexure: SpringSpec,
    /// Torsion spring (`None` for pin joints whose deck row is all zero).
    pub torsion: Option<SpringSpec>,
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
pub struct SpringSpec {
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
    /// The ATB inertial frame, with the seat's pose in it at t = 0.
    Inertial {
        /// Seat-frame origin in the inertial frame \[in\].
        seat_origin_in: V3,
        /// Seat-frame orientation in the inertial frame: yaw, pitch, roll \[deg\].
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

/// A seat file (`seats/*.ron`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatSpec {
    /// Human-readable name.
    pub name: String,
    /// Where the data come from.
    pub source: String,
    /// Free notes.
    #[serde(default)]
    pub notes: Vec<String>,
    /// The seat as a rigid segment.
    pub body: SegmentSpec,
    /// Seat-frame pose in the inertial frame at t = 0.
    pub initial_pose: PoseSpec,
    /// Contact planes.
    pub planes: Vec<PlaneSpec>,
    /// Extra contact ellipsoids (ATB card D.5).
    #[serde(default)]
    pub extra_ellipsoids: Vec<ExtraEllipsoidSpec>,
    /// Force-deflection and other functions (ATB cards E.1-E.4).
    pub functions: Vec<FunctionSpec>,
    /// Plane-segment contacts (ATB card F.1.B).
    pub plane_contacts: Vec<PlaneContactSpec>,
    /// Segment-segment contacts (ATB card F.3.B).
    #[serde(default)]
    pub segment_contacts: Vec<SegmentContactSpec>,
    /// Harness (ATB cards F.8).
    pub harness: Option<HarnessSpec>,
    /// Prescribed seat motion.
    pub pulse: PulseSpec,
    /// Windblast (ATB cards E.6 and F.7); `None`: no wind.
    #[serde(default)]
    pub wind: Option<WindSpec>,
}

/// A pose of the seat frame in the inertial frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// Origin \[in\].
    pub position_in: Option<V3>,
    /// Origin \[m\].
    pub position_m: Option<V3>,
    /// Yaw, pitch, roll \[deg\].
    pub yaw_pitch_roll_deg: V3,
    /// Initial velocity of the origin [in/s].
    pub velocity_in_s: Option<V3>,
    /// Initial velocity of the origin [m/s].
    pub velocity_m_s: Option<V3>,
}

/// Which body a plane is fixed to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlaneOwnerSpec {
    /// The seat: points in the seat frame.
    Seat,
    /// The aircraft (constant velocity): points in the inertial frame.
    Aircraft,
    /// The ground (still air; ATB's ground segment): points in the ground frame, which is the
    /// aircraft frame at t = 0.
    Ground,
}

/// A bounded contact plane given by three points, as ATB card D.2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// Deck plane number.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// Body the plane is fixed to.
    pub owner: PlaneOwnerSpec,
    /// P1, P2, P3 \[in\].
    pub points_in: Option<[V3; 3]>,
    /// P1, P2, P3 \[m\].
    pub points_m: Option<[V3; 3]>,
    /// What the plane is for (`Cushion`, `Back`, `HeadPad`, `Side`, `Front`, `Floor`, `Other`);
    /// absent: derived from the owner and geometry by the rules of [`crate::model::role`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub role: Option<crate::spec::choice::PlaneRole>,
}

/// An extra contact ellipsoid (ATB card D.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExtraEllipsoidSpec {
    /// Deck ellipsoid number.
    pub id: u32,
    /// Segment it is attached to.
    pub segment: String,
    /// Semi-axes \[in\].
    pub semi_axes_in: Option<V3>,
    /// Semi-axes \[m\].
    pub semi_axes_m: Option<V3>,
    /// Centre relative to the segment C.G. \[in\].
    pub centre_in: Option<V3>,
    /// Centre relative to the segment C.G. \[m\].
    pub centre_m: Option<V3>,
    /// Orientation in the segment frame: yaw, pitch, roll \[deg\].
    #[serde(default)]
    pub yaw_pitch_roll_deg: V3,
}

/// Unit of a function's argument or value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum UnitSpec {
    /// Inch.
    In,
    /// Metre.
    M,
    /// Pound-force.
    Lb,
    /// Newton.
    N,
    /// Inch per second.
    InPerS,
    /// Metre per second.
    MPerS,
    /// Belt strain [-].
    Strain,
    /// Pure number (friction coefficient, R or G factor, multiplier).
    Dimensionless,
}

/// The shape of a function (ATB card E.2 D1: 0 constant, > 0 polynomial, < 0 table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum FormSpec {
    /// Constant (E.2 D1 = 0, value D2).
    Constant(f64),
    /// Polynomial a0 + a1 x + ... (E.3), valid for `x_min < x < x_max` (E.2 D0, D1), held beyond.
    Polynomial {
        /// a0..a5.
        coefficients: Vec<f64>,
        /// Lower end of validity (E.2 D0).
        x_min: f64,
        /// Upper end of validity (E.2 D1).
        x_max: f64,
    },
    /// Table of (x, y) points (E.4), linear between points, held beyond the ends.
    Table(Vec<(f64, f64)>),
}

/// A function of one variable (ATB cards E.1-E.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FunctionSpec {
    /// Deck function number.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// Unit of the argument.
    pub x_unit: UnitSpec,
    /// Unit of the value.
    pub y_unit: UnitSpec,
    /// Shape.
    pub form: FormSpec,
    /// E.2 D4 verbatim: for belt-friction functions the across-belt coefficient.
    #[serde(default)]
    pub d4: f64,
}

/// How a contact's force is computed from its functions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum LawSpec {
    /// ATB classic loading/unloading (F2-F4 numbers >= 0): F1(D) [+ spike], unloading by R, permanent set by G.
    Classic {
        /// Force-deflection function.
        force: u32,
        /// Inertial spike function.
        spike: Option<u32>,
        /// R (energy-return) function.
        r: Option<u32>,
        /// G (permanent-set) function.
        g: Option<u32>,
    },
    /// ATB rate-dependent form (negative F2-F4 numbers): F1(D) + F2(D) F3(D') + F4(D').
    RateDependent {
        /// F1(D).
        f1: u32,
        /// F2(D).
        f2: u32,
        /// F3(D').
        f3: u32,
        /// F4(D').
        f4: Option<u32>,
    },
}

/// A plane-segment contact (ATB card F.1.B).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneContactSpec {
    /// Plane number.
    pub plane: u32,
    /// Contacting segment.
    pub segment: String,
    /// Extra ellipsoid number; `None` = the segment's own.
    pub ellipsoid: Option<u32>,
    /// Force law.
    pub law: LawSpec,
    /// Friction function.
    pub friction: Option<u32>,
    /// ATB edge-test option, verbatim.
    pub edge_test: i32,
}

/// A segment-segment (ellipsoid-ellipsoid) contact (ATB card F.3.B).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentContactSpec {
    /// Segment A.
    pub segment_a: String,
    /// Extra ellipsoid of A; `None` = its own.
    pub ellipsoid_a: Option<u32>,
    /// Segment B.
    pub segment_b: String,
    /// Extra ellipsoid of B; `None` = its own.
    pub ellipsoid_b: Option<u32>,
    /// Force law.
    pub law: LawSpec,
    /// Friction function.
    pub friction: Option<u32>,
}

/// A harness (ATB card F.8.A).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarnessSpec {
    /// Maximum iterations of the belt solution.
    pub max_iterations: u32,
    /// Strain convergence tolerance [-].
    pub strain_tolerance: f64,
    /// Belts.
    pub belts: Vec<BeltSpec>,
}

/// One harness belt (ATB card F.8.C and its points).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeltSpec {
    /// Name given here (the deck numbers belts only).
    pub name: String,
    /// Force-strain function.
    pub force_strain: u32,
    /// R function.
    pub r: Option<u32>,
    /// G function.
    pub g: Option<u32>,
    /// Initial slack \[in\]; negative = pretension.
    pub initial_slack_in: Option<f64>,
    /// Initial slack \[m\]; negative = pretension.
    pub initial_slack_m: Option<f64>,
    /// Points in order along the belt.
    pub points: Vec<BeltPointSpec>,
}

/// A belt point (ATB cards F.8.D.1/F.8.D.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeltPointSpec {
    /// Segment the point is on (the seat's name for anchors).
    pub segment: String,
    /// What the point sits on (F.8.D.1 field 2, the contact-ellipsoid number).
    pub surface: BeltSurfaceSpec,
    /// How belt material passes the point (F.8.D.1 field 9, the friction function number).
    pub friction: BeltPointFrictionSpec,
    /// Location in the segment frame \[in\]: relative to the segment C.G. for a `Point`, relative to the
    /// ellipsoid centre for `Ellipsoid` (then projected radially onto the ellipsoid surface).
    pub location_in: Option<V3>,
    /// Location in the segment frame \[m\], as `location_in`.
    pub location_m: Option<V3>,
}

/// What a belt point sits on (ATB F.8.D.1 field 2, KE).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BeltSurfaceSpec {
    /// A bare point fixed in the segment (KE = 0), located relative to the segment C.G.
    Point,
    /// On the segment's own contact ellipsoid (KE = the segment's number): located relative to the
    /// ellipsoid centre and moved radially (along the line from the centre) onto its surface, as ATB
    /// does when it reads the card. Not for seat anchors.
    Ellipsoid,
}

/// How belt material passes a belt point (ATB F.8.D.1 friction function number).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BeltPointFrictionSpec {
    /// No belt material passes the point (ATB: friction function number 0). The two belt ends must
    /// be `Locked`.
    Locked,
    /// Coulomb stick/slip with the along-belt coefficient of this function (its E.2 D4, `d4`, `>= 0`;
    /// 0 slides freely). An interior point only.
    Function(u32),
}

/// Prescribed seat motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum PulseSpec {
    /// A table (ATB card C).
    Table(TablePulseSpec),
    /// A parametric catapult + rocket pulse.
    Parametric(ParametricPulseSpec),
}

/// A tabulated seat motion (ATB card C.5 rows).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TablePulseSpec {
    /// Rows `(t [s], linear deceleration x, y, z [g], angular acceleration x, y, z [deg/s^2])`; ATB vehicle
    /// deceleration sign: a positive linear value is an acceleration of the seat along the negative seat axis.
    pub rows_s_g_deg_s2: Vec<[f64; 7]>,
    /// Frame of the linear columns (ATB card C.2.a motion-reference flag): `Inertial` (0, the ground
    /// axes; ATB's default) or `Vehicle` (1, the seat's own moving axes).
    #[serde(default)]
    pub motion_reference: MotionReferenceSpec,
    /// How the rows are interpolated in time: `Linear` (ATB's vehicle options 3 and 4; the default)
    /// or `QuadraticPairs` (option 2).
    #[serde(default)]
    pub interpolation: TableInterpolationSpec,
}

/// Interpolation of a seat table between its rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum TableInterpolationSpec {
    /// Linear between rows (ATB's VEHPOS, vehicle options 3 and 4).
    #[default]
    Linear,
    /// ATB's VEHPOS for vehicle option 2 (consistent with its Simpson integration of the table): the
    /// parabola through rows `2k`, `2k + 1`, `2k + 2` (from 0) over the pair of intervals between
    /// them. The rows must be equally spaced in time and odd in number.
    QuadraticPairs,
}

/// ATB card C.2.a motion-reference flag: the frame of a vehicle table's linear columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum MotionReferenceSpec {
    /// Flag 0: the inertial (ground) axes.
    #[default]
    Inertial,
    /// Flag 1: the vehicle's own moving axes.
    Vehicle,
}

/// Parametric catapult + rocket acceleration along the tower (inertial up), as data:
/// zero before `start_s`; linear rise to `peak_g` over `onset_s`; held `peak_hold_s`; linear fall to `sustain_g`
/// over `transition_s`; held until `thrust_end_s`; linear fall to zero over `tail_s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametricPulseSpec {
    /// Ignition \[s\].
    pub start_s: f64,
    /// Rise time to the peak \[s\].
    pub onset_s: f64,
    /// Peak acceleration \[g\].
    pub peak_g: f64,
    /// Time held at the peak \[s\].
    pub peak_hold_s: f64,
    /// Fall time from the peak to the sustain level \[s\].
    pub transition_s: f64,
    /// Sustained (rocket) acceleration \[g\].
    pub sustain_g: f64,
    /// End of thrust \[s\].
    pub thrust_end_s: f64,
    /// Fall time to zero after thrust end \[s\].
    pub tail_s: f64,
}

/// Windblast (ATB cards E.6 and F.7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// Wind pressure functions (card E.6).
    pub pressures: Vec<WindPressureSpec>,
    /// Segments the wind loads (cards F.7.b/F.7.c).
    pub allocations: Vec<WindAllocationSpec>,
}

/// A wind pressure function (card E.6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindPressureSpec {
    /// Deck function number.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// The law.
    pub law: WindLawSpec,
}

/// How a wind pressure is computed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum WindLawSpec {
    /// E.6 velocity mode: per ground-axes component, `p_i = -sign(V_i) Cd gamma p_abs V_i^2 / (2 c^2)`,
    /// with `V` the velocity of `velocity_segment`'s C.G. relative to still air (the ground).
    Velocity {
        /// Specific-heat ratio gamma [-].
        specific_heat_ratio: f64,
        /// Speed of sound c [in/s].
        sound_speed_in_s: Option<f64>,
        /// Speed of sound c [m/s].
        sound_speed_m_s: Option<f64>,
        /// Absolute air pressure \[psi\].
        pressure_psi: Option<f64>,
        /// Absolute air pressure \[Pa\].
        pressure_pa: Option<f64>,
        /// Segment whose velocity makes the wind (the seat's name or an occupant segment).
        velocity_segment: String,
    },
    /// E.6 table mode: pressure components in the ground's axes against time, linear between rows,
    /// held beyond the last row.
    Table {
        /// Rows `(t [s], px, py, pz [psi])`.
        rows_s_psi: Option<Vec<[f64; 4]>>,
        /// Rows `(t [s], px, py, pz [Pa])`.
        rows_s_pa: Option<Vec<[f64; 4]>>,
    },
}

/// How the wind's loaded area is found (F.7.b field 1 sign).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum WindMethodSpec {
    /// The grid method with blocking segments (negative segment number).
    Grid,
    /// The entire-area method (positive segment number); no blockers.
    EntireArea,
}

/// One wind allocation (cards F.7.b and F.7.c).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindAllocationSpec {
    /// Loaded segment.
    pub segment: String,
    /// Extra ellipsoid id (card D.5); `None`: the segment's own ellipsoid.
    pub ellipsoid: Option<u32>,
    /// Area method.
    pub method: WindMethodSpec,
    /// Wind plane (a plane id of `planes`): only the part of the ellipsoid on the side opposite its
    /// normal is loaded. The plane moves with its owner.
    pub plane: u32,
    /// Pressure function id.
    pub pressure: u32,
    /// Drag coefficient against time, rows `(t [s], Cd [-])`, linear, held at the ends; `None`: Cd = 1.
    #[serde(default)]
    pub drag: Option<Vec<(f64, f64)>>,
    /// Ellipsoids that shade this one (grid method only).
    #[serde(default)]
    pub blockers: Vec<WindBlockerSpec>,
}

/// A shading ellipsoid (card F.7.c pair).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindBlockerSpec {
    /// Segment (the seat's name or an occupant segment).
    pub segment: String,
    /// Extra ellipsoid id (card D.5); `None`: the segment's own ellipsoid.
    pub ellipsoid: Option<u32>,
}
