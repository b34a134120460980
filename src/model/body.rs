//! Validated, immutable occupant and seat models in SI. Frames and angle conventions: see [`super`].

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use crate::forces::belt::PointFriction;
use crate::forces::function::ForceFunction;
use crate::model::pulse::{ParametricPulse, TablePulse};
use crate::spec::choice::JointKind;
use crate::spec::choice::PlaneOwner;
use crate::spec::pulse::Pulse;
use crate::spec::seat::{ContactLaw, WindLaw};
use crate::{Error, Result};

/// A validated occupant: segments, joints forming a tree rooted at `LT`, initial posture.
#[derive(Debug, Clone)]
pub struct Occupant {
    /// Human-readable name.
    pub name: String,
    /// Data source.
    pub source: String,
    /// Segments, in file order.
    pub segments: Vec<Segment>,
    /// Joints, in file order.
    pub joints: Vec<Joint>,
    /// Index of the root segment (`LT`).
    pub root: usize,
    /// Joint indices ordered so that every joint's parent segment is placed before its child (breadth first).
    pub joint_order: Vec<usize>,
    /// Tabulated joint-torque functions (ATB E.7), in SI.
    pub torque_functions: Vec<TorqueFunction>,
    /// Initial posture from the file, in the seat frame.
    pub posture: Posture,
    /// Neutral position of the joint springs (from the file; default `JointFrames`).
    pub spring_neutral: crate::spec::occupant::SpringNeutral,
}

/// One rigid segment.
///
/// Default frame: the segment frame (origin at its C.G.).
#[derive(Debug, Clone)]
pub struct Segment {
    /// Name (`LT`, `CT`, ...).
    pub name: String,
    /// Mass \[kg\], > 0.
    pub mass_kg: f64,
    /// Principal moments of inertia about the C.G. [kg m^2], each > 0, each <= the sum of the other two.
    pub principal_moments_kg_m2: Vector3<f64>,
    /// Principal axes in the segment frame (columns = principal axes 1, 2, 3).
    pub principal_axes: Rotation3<f64>,
    /// Inertia tensor about the C.G. in the segment frame [kg m^2] = `P diag(I) P^T`.
    pub inertia_kg_m2: Matrix3<f64>,
    /// Contact ellipsoid.
    pub ellipsoid: Ellipsoid,
}

/// A contact ellipsoid.
///
/// Default frame: the owning segment's frame.
#[derive(Debug, Clone)]
pub struct Ellipsoid {
    /// Semi-axes along the ellipsoid's own x, y, z \[m\], each > 0.
    pub semi_axes_m: Vector3<f64>,
    /// Centre relative to the owning segment's C.G., segment frame \[m\].
    pub centre_m: Vector3<f64>,
    /// Ellipsoid axes in the segment frame (identity for the segment's own ellipsoid).
    pub orientation: Rotation3<f64>,
}

/// One joint between a parent and a child segment.
///
/// Default frame: the parent and child segment frames, as each field says.
#[derive(Debug, Clone)]
pub struct Joint {
    /// Name (`P`, `W`, ...).
    pub name: String,
    /// Parent segment index.
    pub parent: usize,
    /// Child segment index.
    pub child: usize,
    /// Ball or pin.
    pub kind: JointKind,
    /// Joint centre relative to the parent C.G., parent frame \[m\].
    pub location_in_parent_m: Vector3<f64>,
    /// Joint centre relative to the child C.G., child frame \[m\].
    pub location_in_child_m: Vector3<f64>,
    /// Joint frame in the parent frame (columns = joint axes).
    pub frame_in_parent: Rotation3<f64>,
    /// Joint frame in the child frame (columns = joint axes).
    pub frame_in_child: Rotation3<f64>,
    /// Resistive torque characteristics.
    pub resistance: JointResistance,
}

impl Joint {
    /// A pin joint's axis in the parent segment frame (unit): the joint frame's y axis.
    pub fn pin_axis_in_parent(&self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.frame_in_parent * Vector3::y())
    }

    /// A pin joint's axis in the child segment frame (unit): the joint frame's y axis.
    pub fn pin_axis_in_child(&self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.frame_in_child * Vector3::y())
    }
}

/// A polynomial joint spring `T = k1 θ + k2 θ^2 + k3 θ^3` (θ the flexure or torsion angle), or a
/// ball joint's flexure given by a joint-torque function (`torque_function`; the coefficients, the
/// dissipation and the stop are then all 0, as ATB discards them).
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpring {
    /// Linear coefficient [N m / rad].
    pub linear_n_m_per_rad: f64,
    /// Quadratic coefficient [N m / rad^2].
    pub quadratic_n_m_per_rad2: f64,
    /// Cubic coefficient [N m / rad^3].
    pub cubic_n_m_per_rad3: f64,
    /// ATB energy-dissipation coefficient [-], in [0, 1].
    pub energy_dissipation: f64,
    /// Joint stop angle \[rad\], >= 0.
    pub stop_rad: f64,
    /// Index into [`Occupant::torque_functions`] when the deck names a joint-torque function (ball
    /// joints' flexure only): that function is the whole flexure torque.
    pub torque_function: Option<usize>,
}

/// Joint resistance (ATB B.4/B.5).
#[derive(Debug, Clone, PartialEq)]
pub struct JointResistance {
    /// Flexure (bending) spring.
    pub flexure: JointSpring,
    /// Torsion (twist) spring; `None` for pins.
    pub torsion: Option<JointSpring>,
    /// Viscous coefficient [N m s / rad], >= 0.
    pub viscous_n_m_s_per_rad: f64,
    /// Coulomb friction torque [N m], >= 0.
    pub coulomb_n_m: f64,
    /// Angular speed at which the full Coulomb torque acts [rad/s], > 0.
    pub coulomb_full_speed_rad_s: f64,
}

/// A joint-torque function (ATB E.7): flexure torque table in SI, its dead bands filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueFunction {
    /// Deck id.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// The table `F(theta, phi)` [N m].
    pub table: crate::forces::joint_function::FlexureFunction,
}

/// An initial posture in the seat frame.
///
/// Default frame: the seat frame.
#[derive(Debug, Clone)]
pub struct Posture {
    /// Root (LT) C.G. position in the seat frame \[m\].
    pub root_position_m: Vector3<f64>,
    /// Orientation of each segment frame in the seat frame, indexed like [`Occupant::segments`].
    pub orientations: Vec<Rotation3<f64>>,
}

impl Occupant {
    /// Total mass \[kg\].
    pub fn total_mass_kg(&self) -> f64 {
        self.segments.iter().map(|s| s.mass_kg).sum()
    }

    /// Index of the segment called `name`.
    pub fn segment_index(&self, name: &str) -> Option<usize> {
        self.segments.iter().position(|s| s.name == name)
    }

    /// C.G. position of every segment in the seat frame \[m\] for `posture`: the root is placed, then each child
    /// so that its joint centre coincides with the parent's (`p_c = p_p + R_p r_p - R_c r_c`).
    pub fn segment_positions_m(&self, posture: &Posture) -> Vec<Vector3<f64>> {
        let mut p = vec![Vector3::zeros(); self.segments.len()];
        p[self.root] = posture.root_position_m;
        for &j in &self.joint_order {
            let jt = &self.joints[j];
            let rp = &posture.orientations[jt.parent];
            let rc = &posture.orientations[jt.child];
            p[jt.child] = p[jt.parent] + rp * jt.location_in_parent_m - rc * jt.location_in_child_m;
        }
        p
    }

    /// Whole-body C.G. in the seat frame \[m\] for `posture` (mass-weighted mean of the segment C.G.s).
    pub fn cg_in_seat_frame(&self, posture: &Posture) -> Vector3<f64> {
        let p = self.segment_positions_m(posture);
        let m: Vector3<f64> = self.segments.iter().zip(&p).map(|(s, x)| x * s.mass_kg).sum();
        m / self.total_mass_kg()
    }
}

/// A validated seat: its body, planes, contact functions and allocations, harness and prescribed motion.
#[derive(Debug, Clone)]
pub struct Seat {
    /// Human-readable name.
    pub name: String,
    /// Data source.
    pub source: String,
    /// The seat as a rigid body (motion prescribed).
    pub body: Segment,
    /// Seat-frame pose in the ground frame at t = 0.
    pub initial_pose: SeatPose,
    /// Contact planes.
    pub planes: Vec<Plane>,
    /// Extra contact ellipsoids.
    pub extra_ellipsoids: Vec<ExtraEllipsoid>,
    /// Functions, referenced by index from contacts and belts.
    pub functions: Vec<Function>,
    /// Plane-segment contacts.
    pub plane_contacts: Vec<PlaneContact>,
    /// Segment-segment contacts.
    pub segment_contacts: Vec<SegmentContact>,
    /// Harness, if any.
    pub harness: Option<Harness>,
    /// Prescribed seat acceleration.
    pub pulse: Pulse<TablePulse, ParametricPulse>,
    /// Windblast, if any.
    pub wind: Option<Wind>,
}

impl Seat {
    /// The segment names this seat refers to (contacts, extra ellipsoids, belt points), without duplicates.
    pub fn referenced_segments(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.plane_contacts.iter().map(|c| c.segment.as_str()).collect();
        v.extend(self.segment_contacts.iter().flat_map(|c| [c.segment_a.as_str(), c.segment_b.as_str()]));
        v.extend(self.extra_ellipsoids.iter().map(|e| e.segment.as_str()));
        if let Some(h) = &self.harness {
            v.extend(h.belts.iter().flat_map(|b| b.points.iter().map(|p| p.segment.as_str())));
        }
        if let Some(w) = &self.wind {
            v.extend(w.allocations.iter().flat_map(|a| {
                std::iter::once(a.segment.as_str()).chain(a.blockers.iter().map(|b| b.0.as_str()))
            }));
            v.extend(w.pressures.iter().filter_map(|p| match &p.law {
                WindLaw::Velocity(v) => v.source.as_deref(),
                WindLaw::Table(_) => None,
            }));
        }
        v.sort_unstable();
        v.dedup();
        v
    }
}

/// The seat's pose in the ground frame (ATB's inertial frame).
///
/// Default frame: the ground frame.
#[derive(Debug, Clone)]
pub struct SeatPose {
    /// Seat-frame origin in the ground frame \[m\].
    pub position_m: Vector3<f64>,
    /// Seat-frame axes in the ground frame.
    pub orientation: Rotation3<f64>,
    /// Velocity of the origin, ground frame [m/s].
    pub velocity_m_s: Vector3<f64>,
}

/// A bounded plane: the parallelogram `origin + s edge_a + t edge_b`, `s, t` in [0, 1] (ATB three-point plane).
///
/// Default frame: the frame of its owner (`owner`): the seat frame, or the ground frame for aircraft and ground planes.
#[derive(Debug, Clone)]
pub struct Plane {
    /// Deck plane number.
    pub id: u32,
    /// Title.
    pub name: String,
    /// Owner body; fixes the frame of the vectors below.
    pub owner: PlaneOwner,
    /// P1 \[m\].
    pub origin_m: Vector3<f64>,
    /// P2 - P1 \[m\].
    pub edge_a_m: Vector3<f64>,
    /// P3 - P1 \[m\].
    pub edge_b_m: Vector3<f64>,
    /// Unit normal `(P2 - P1) x (P3 - P1)`, pointing to the contact side.
    pub normal: Unit<Vector3<f64>>,
    /// The role the seat file gives the plane; `None`: derived ([`crate::model::role::plane_roles`]).
    pub role: Option<crate::spec::choice::PlaneRole>,
}

/// An extra contact ellipsoid attached to a named segment.
#[derive(Debug, Clone)]
pub struct ExtraEllipsoid {
    /// Deck ellipsoid number.
    pub id: u32,
    /// Owning segment name.
    pub segment: String,
    /// Shape and placement in the owning segment's frame.
    pub ellipsoid: Ellipsoid,
}

/// SI unit of a function's argument or value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Length \[m\] (deflection).
    Length,
    /// Force \[N\].
    Force,
    /// Speed [m/s] (deflection rate).
    Speed,
    /// Belt strain [-].
    Strain,
    /// Pure number.
    Dimensionless,
}

/// A function of one variable (ATB E cards), in SI.
#[derive(Debug, Clone)]
pub struct Function {
    /// Deck id.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// What the argument is.
    pub x: Quantity,
    /// What the value is.
    pub y: Quantity,
    /// Shape, in SI (the units `x` and `y` name).
    pub form: ForceFunction,
    /// E.2 D4 verbatim (across-belt friction coefficient for belt-friction functions).
    pub d4: f64,
}

/// A plane-segment contact.
#[derive(Debug, Clone)]
pub struct PlaneContact {
    /// Index into [`Seat::planes`].
    pub plane: usize,
    /// Contacting segment name.
    pub segment: String,
    /// Index into [`Seat::extra_ellipsoids`]; `None` = the segment's own ellipsoid.
    pub ellipsoid: Option<usize>,
    /// Force law.
    pub law: ContactLaw<usize>,
    /// Friction function index.
    pub friction: Option<usize>,
    /// ATB edge-test option, verbatim.
    pub edge_test: i32,
}

/// A segment-segment contact.
#[derive(Debug, Clone)]
pub struct SegmentContact {
    /// Segment A.
    pub segment_a: String,
    /// Extra ellipsoid of A (index), `None` = its own.
    pub ellipsoid_a: Option<usize>,
    /// Segment B.
    pub segment_b: String,
    /// Extra ellipsoid of B (index), `None` = its own.
    pub ellipsoid_b: Option<usize>,
    /// Force law.
    pub law: ContactLaw<usize>,
    /// Friction function index.
    pub friction: Option<usize>,
}

/// A harness of belts.
#[derive(Debug, Clone)]
pub struct Harness {
    /// Maximum belt-solution iterations.
    pub max_iterations: u32,
    /// Strain convergence tolerance [-].
    pub strain_tolerance: f64,
    /// Belts.
    pub belts: Vec<Belt>,
}

/// A tension-only belt through a sequence of points.
#[derive(Debug, Clone)]
pub struct Belt {
    /// Name.
    pub name: String,
    /// Force-strain function index (force \[N\] vs strain [-]).
    pub force_strain: usize,
    /// R function index.
    pub r: Option<usize>,
    /// G function index.
    pub g: Option<usize>,
    /// Initial slack \[m\]; negative = pretension.
    pub initial_slack_m: f64,
    /// Points in order.
    pub points: Vec<BeltPoint>,
}

/// A point of a belt.
///
/// Default frame: the segment frame (the seat frame for an anchor).
#[derive(Debug, Clone)]
pub struct BeltPoint {
    /// Segment the point is on (the seat's name for anchors).
    pub segment: String,
    /// How belt material passes the point (the along-belt coefficient from the friction function's
    /// E.2 D4).
    pub friction: PointFriction,
    /// Index into [`Seat::functions`] of the friction function the coefficient came from; `None` for a
    /// locked point.
    pub friction_function: Option<usize>,
    /// Whether `location_m` is to be projected onto the segment's own contact ellipsoid.
    pub on_ellipsoid: bool,
    /// Location, segment frame (seat frame for the seat) \[m\]: relative to the segment C.G., or to its
    /// ellipsoid centre when `on_ellipsoid` (the point proper is then on the ellipsoid surface, see
    /// [`BeltPoint::in_segment_m`]).
    pub location_m: Vector3<f64>,
}

impl BeltPoint {
    /// The point relative to the segment C.G., segment frame \[m\]. On an ellipsoid (ATB F.8.D.1 KE > 0,
    /// read as `INPUT_HARNESS` does): `c + x / sqrt(x^T Q x)` with `x` the location relative to the
    /// ellipsoid centre `c` and `Q = R diag(1 / a_i^2) R^T` the ellipsoid's quadratic form, i.e. moved
    /// along the ray from the centre onto the surface. `None` for a location at the centre.
    pub fn in_segment_m(&self, ellipsoid: &Ellipsoid) -> Option<Vector3<f64>> {
        if !self.on_ellipsoid {
            return Some(self.location_m);
        }
        let local = ellipsoid.orientation.transpose() * self.location_m;
        let r = local.component_div(&ellipsoid.semi_axes_m).norm();
        (r > 0.0 && r.is_finite()).then(|| ellipsoid.centre_m + self.location_m / r)
    }
}

/// An occupant in a seat: the ATB ejection configuration (the occupant's segments + the seat as one more
/// segment; the occupant's joints + the seat's NULL joint, which joins nothing).
#[derive(Debug, Clone)]
pub struct EjectionConfig {
    /// The occupant.
    pub occupant: Occupant,
    /// The seat.
    pub seat: Seat,
}

impl EjectionConfig {
    /// Pairs `occupant` with `seat`; every segment the seat names must be an occupant segment or the seat.
    pub fn new(occupant: Occupant, seat: Seat) -> Result<Self> {
        for name in seat.referenced_segments() {
            if name != seat.body.name && occupant.segment_index(name).is_none() {
                return Err(Error::invalid(
                    &seat.name,
                    "segments",
                    format!(
                        "seat refers to segment `{name}`, which occupant `{}` does not have",
                        occupant.name
                    ),
                ));
            }
        }
        Ok(EjectionConfig { occupant, seat })
    }

    /// Number of segments: occupant segments + the seat.
    pub fn segment_count(&self) -> usize {
        self.occupant.segments.len() + 1
    }

    /// Number of joints: occupant joints + the seat's NULL joint.
    pub fn joint_count(&self) -> usize {
        self.occupant.joints.len() + 1
    }
}

/// Windblast (ATB cards E.6, F.7), validated, SI.
#[derive(Debug, Clone)]
pub struct Wind {
    /// Pressure functions.
    pub pressures: Vec<WindPressure>,
    /// Loaded segments.
    pub allocations: Vec<WindAllocation>,
}

/// A wind pressure function.
#[derive(Debug, Clone)]
pub struct WindPressure {
    /// Deck function number.
    pub id: u32,
    /// Deck title.
    pub name: String,
    /// The law.
    pub law: WindLaw<VelocityPressure, PressureTable>,
}

/// The velocity mode of a wind pressure law (ATB card E.6), in SI: per ground-axes component
/// `-sign(V_i) Cd rho V_i^2 / 2`, with `V` the velocity of the seat's C.G. (`source: None`) or of
/// segment `source`'s C.G. relative to the ground. The law is a
/// [`WindLaw<VelocityPressure, PressureTable>`](crate::spec::seat::WindLaw), as the seat holds it and
/// the engine reads it ([`crate::model::assembly::desc::AssemblyDesc::wind_pressures`]); see
/// [`crate::forces::wind`].
#[derive(Debug, Clone, PartialEq)]
pub struct VelocityPressure {
    /// Air density `gamma p_abs / c^2` [kg/m^3], > 0.
    pub density_kg_m3: f64,
    /// Segment whose C.G. velocity makes the wind; `None`: the seat.
    pub source: Option<String>,
}

/// The table mode of a wind pressure law: pressure \[Pa\] in the ground's axes against time \[s\]
/// (linear, held at the ends).
#[derive(Debug, Clone, PartialEq)]
pub struct PressureTable {
    /// Times \[s\], strictly increasing.
    pub time_s: Vec<f64>,
    /// Pressure vectors \[Pa\], ground axes.
    pub pressure_ground_pa: Vec<Vector3<f64>>,
}

/// One wind allocation.
#[derive(Debug, Clone)]
pub struct WindAllocation {
    /// Loaded segment.
    pub segment: String,
    /// Index into the seat's `extra_ellipsoids`; `None`: the segment's own ellipsoid.
    pub ellipsoid: Option<usize>,
    /// `true`: grid method with blockers; `false`: entire-area method.
    pub grid: bool,
    /// Index into the seat's `planes`: the wind plane.
    pub plane: usize,
    /// Index into `Wind::pressures`.
    pub pressure: usize,
    /// Drag coefficient rows `(t [s], Cd [-])`; `None`: Cd = 1.
    pub drag: Option<Vec<(f64, f64)>>,
    /// Shading ellipsoids: segment and index into `extra_ellipsoids` (`None`: its own ellipsoid).
    pub blockers: Vec<(String, Option<usize>)>,
}
