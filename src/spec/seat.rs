//! The seat file (`seats/*.ron`): the seat's segment and initial pose, contact planes, extra
//! ellipsoids, functions (ATB cards E.1-E.4), plane and segment contacts, the harness and the wind.
//! Its prescribed motion is in [`super::pulse`].

use serde::{Deserialize, Serialize};

use super::common::V3;
use super::occupant::SegmentSpec;
use super::pulse::PulseSpec;
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::WindMethod;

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
    /// Seat-frame pose in the ground frame (ATB's inertial frame) at t = 0.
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

/// A pose of the seat frame in the ground frame.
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

/// A bounded contact plane given by three points, as ATB card D.2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// Deck plane number.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// Body the plane is fixed to.
    pub owner: PlaneOwner,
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

/// The shape of a function of one variable (ATB card E.2 D1: 0 constant, > 0 polynomial, < 0
/// table). One enum for both stages: the seat file's [`FormSpec`] (the file's units, as written) and
/// the engine's [`ForceFunction`](crate::forces::function::ForceFunction) (SI, validated); they differ
/// only in how the coefficients `C` and the table `T` are stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Form<C, T> {
    /// Constant (E.2 D1 = 0, value D2), in the unit of `y`.
    Constant(f64),
    /// Polynomial `a0 + a1 x + ...` (E.3), valid for `x_min <= x <= x_max` (E.2 D0, D1), held at the
    /// end values beyond. `a_k` has the unit of `y` per unit of `x` to the power `k`.
    Polynomial {
        /// `a0 .. a5`, constant term first.
        coefficients: C,
        /// Lower end of validity (E.2 D0), unit of `x`.
        x_min: f64,
        /// Upper end of validity (E.2 D1), unit of `x`.
        x_max: f64,
    },
    /// Table of (x, y) points (E.4), x strictly ascending, linear between points, held beyond the ends.
    Table(T),
}

/// A function's shape as a seat file writes it: 1 to 6 coefficients, `(x, y)` points.
pub type FormSpec = Form<Vec<f64>, Vec<(f64, f64)>>;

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

/// How a contact's force is computed from its functions. One enum for both stages: the seat file's
/// [`LawSpec`] names functions by deck number (`F = u32`), the model's `ContactLaw<usize>` by index
/// into [`crate::model::body::Seat::functions`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ContactLaw<F> {
    /// ATB classic loading/unloading (F2-F4 numbers >= 0): F1(D) [+ spike], unloading by R, permanent set by G.
    Classic {
        /// Force-deflection function.
        force: F,
        /// Inertial spike function.
        spike: Option<F>,
        /// R (energy-return) function.
        r: Option<F>,
        /// G (permanent-set) function.
        g: Option<F>,
    },
    /// ATB rate-dependent form (negative F2-F4 numbers): F1(D) + F2(D) F3(D') + F4(D').
    RateDependent {
        /// F1(D).
        f1: F,
        /// F2(D).
        f2: F,
        /// F3(D').
        f3: F,
        /// F4(D').
        f4: Option<F>,
    },
}

/// A contact law as a seat file writes it: functions by deck number.
pub type LawSpec = ContactLaw<u32>;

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

/// How a wind pressure is computed (ATB card E.6): from a segment's velocity, or from a time table.
/// One enum for both stages: the seat file's [`WindLawSpec`] (the file's units) and the model's
/// `WindLaw<VelocityPressure, PressureTable>` ([`crate::model::body`], SI, validated). The file form,
/// `Velocity(specific_heat_ratio: .., ..)` and `Table(rows_s_psi: ..)`, is read and written by
/// [`crate::spec::wind_law`].
#[derive(Debug, Clone, PartialEq)]
pub enum WindLaw<V, T> {
    /// E.6 velocity mode.
    Velocity(V),
    /// E.6 table mode.
    Table(T),
}

/// A wind pressure law as a seat file writes it.
pub type WindLawSpec = WindLaw<VelocityPressureSpec, PressureTableSpec>;

/// E.6 velocity mode: per ground-axes component, `p_i = -sign(V_i) Cd gamma p_abs V_i^2 / (2 c^2)`,
/// with `V` the velocity of `velocity_segment`'s C.G. relative to still air (the ground).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VelocityPressureSpec {
    /// Specific-heat ratio gamma [-].
    pub specific_heat_ratio: f64,
    /// Speed of sound c [in/s].
    #[serde(default)]
    pub sound_speed_in_s: Option<f64>,
    /// Speed of sound c [m/s].
    #[serde(default)]
    pub sound_speed_m_s: Option<f64>,
    /// Absolute air pressure \[psi\].
    #[serde(default)]
    pub pressure_psi: Option<f64>,
    /// Absolute air pressure \[Pa\].
    #[serde(default)]
    pub pressure_pa: Option<f64>,
    /// Segment whose velocity makes the wind (the seat's name or an occupant segment).
    pub velocity_segment: String,
}

/// E.6 table mode: pressure components in the ground's axes against time, linear between rows,
/// held beyond the last row.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PressureTableSpec {
    /// Rows `(t [s], px, py, pz [psi])`.
    #[serde(default)]
    pub rows_s_psi: Option<Vec<[f64; 4]>>,
    /// Rows `(t [s], px, py, pz [Pa])`.
    #[serde(default)]
    pub rows_s_pa: Option<Vec<[f64; 4]>>,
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
    pub method: WindMethod,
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
