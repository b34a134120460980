//! The description of an assembly before validation, names as references: bodies and their contact
//! ellipsoids, joints, the seat's planes and anchors, contact allocations, belts, and the whole
//! [`AssemblyDesc`] with its windblast.

use nalgebra::{Unit, UnitQuaternion, Vector3};

use crate::forces::belt::BeltLaw;
use crate::forces::contact::{ForceLaw, Friction};
use crate::forces::ellipsoid::ContactPlane;
use crate::forces::joint::ResistanceLaw;
use crate::model::body::{PressureTable, VelocityPressure};
use crate::model::ground::GroundFrame;
use crate::model::seat_motion::SeatMotion;
use crate::spec::choice::PlaneOwner;
use crate::spec::choice::WindMethod;
use crate::spec::seat::WindLaw;

/// A contact ellipsoid fixed in a body.
///
/// Default frame: the owning body's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEllipsoid {
    /// Centre of the ellipsoid, body frame \[m\] (from the body's C.G.).
    pub centre: Vector3<f64>,
    /// Rotation from the ellipsoid's principal-axis frame to the body frame.
    pub rotation: UnitQuaternion<f64>,
    /// Semi-axes along the ellipsoid's principal x, y, z axes \[m\], all > 0.
    pub semi_axes: Vector3<f64>,
}

/// One rigid body (ATB segment).
///
/// Default frame: the seat frame (initial pose); inertia and ellipsoids in the body frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyDesc {
    /// Unique name (used in errors, e.g. [`crate::Error::Diverged`]'s `location`).
    pub name: String,
    /// Mass \[kg\], > 0.
    pub mass: f64,
    /// Principal moments of inertia about the C.G. [kg m^2], all > 0 and satisfying the triangle
    /// inequality (`I1 + I2 >= I3` for every permutation).
    pub principal_inertia: Vector3<f64>,
    /// Rotation from the principal-axes frame to the body frame.
    pub principal_axes: UnitQuaternion<f64>,
    /// Initial position of the C.G. (body frame origin) in the seat frame \[m\].
    pub position: Vector3<f64>,
    /// Initial orientation: rotation from the body frame to the seat frame.
    pub orientation: UnitQuaternion<f64>,
    /// Contact ellipsoids in the body frame (referred to by index in contact allocations).
    pub ellipsoids: Vec<ContactEllipsoid>,
}

/// A joint between a parent and a child body.
///
/// Default frame: the parent and child body frames, as each field says.
#[derive(Debug, Clone, PartialEq)]
pub struct JointDesc {
    /// Unique name.
    pub name: String,
    /// Name of the parent body.
    pub parent: String,
    /// Name of the child body.
    pub child: String,
    /// Joint point in the parent's body frame \[m\].
    pub point_in_parent: Vector3<f64>,
    /// Joint point in the child's body frame \[m\]; must coincide with `point_in_parent` in the initial
    /// posture (within 1e-6 m).
    pub point_in_child: Vector3<f64>,
    /// Orientation of the joint frame relative to the parent's body frame (joint frame to parent
    /// frame). For ball joints its z axis should lie along the child segment (flexure is measured
    /// from it). The child's joint frame is the same frame in the initial posture: **the initial
    /// posture is the neutral posture** of the joint springs.
    pub frame_in_parent: UnitQuaternion<f64>,
    /// Orientation of the child's joint frame relative to the child's body frame (joint frame to child
    /// frame). `None`: derived so that the two joint frames coincide in the initial posture (the initial
    /// posture is the springs' neutral). `Some`: as given (ATB semantics: the springs' neutral is where
    /// the two joint frames coincide, which need not be the initial posture); a pin joint's two hinge
    /// axes must then coincide in the initial posture (within 1e-4 rad, the alignment impulse joints keep).
    pub frame_in_child: Option<UnitQuaternion<f64>>,
    /// Hinge axis, unit vector in the joint frame (see [`JointDesc::frame_in_parent`]): a pin joint
    /// (one rotational degree of freedom about it); `None`: ball and socket (three).
    pub pin_axis: Option<Unit<Vector3<f64>>>,
    /// Resistance torques (springs, stops, damping), or `None` for a free joint. Its kind must match
    /// `kind` (ball springs on a ball joint; a pin spring about the same axis on a pin joint).
    pub resistance: Option<ResistanceLaw>,
}

/// A named contact plane fixed in the seat.
///
/// Default frame: the frame of its owner ([`PlaneOwner`]): the seat frame for seat planes, the engine frame at t = 0 for aircraft and ground planes.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatPlane {
    /// Unique name (e.g. "seat pan").
    pub name: String,
    /// The plane in the seat frame \[m\]; its normal points to the occupant's side.
    pub plane: ContactPlane,
    /// The body the plane is fixed in (the seat, the aircraft: floor, rudder pedals, or the
    /// ground); `plane` is given in that frame as [`PlaneOwner`] describes.
    pub frame: PlaneOwner,
}

/// A named belt anchor fixed in the seat.
///
/// Default frame: the seat frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatAnchor {
    /// Unique name.
    pub name: String,
    /// Anchor point in the seat frame \[m\].
    pub point: Vector3<f64>,
}

/// The seat's contact geometry and anchors (its motion is [`AssemblyDesc::motion`]).
///
/// Default frame: the seat frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SeatDesc {
    /// Contact planes, seat frame.
    pub planes: Vec<SeatPlane>,
    /// Belt anchors, seat frame.
    pub anchors: Vec<SeatAnchor>,
}

/// A plane-ellipsoid contact allocation (seat plane against a body ellipsoid).
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneContactDesc {
    /// Name of the seat plane.
    pub plane: String,
    /// Name of the body.
    pub body: String,
    /// Index into the body's `ellipsoids`.
    pub ellipsoid: usize,
    /// Normal force \[N\] versus penetration \[m\] and penetration rate [m/s].
    pub law: ForceLaw,
    /// Friction against sliding on the plane.
    pub friction: Friction,
    /// ATB's point-of-application parameter in `[0, 1]` (0: deepest point; 1: centroid of the
    /// cross-section); see [`crate::forces::ellipsoid`].
    pub rho: f64,
    /// How the contact treats the plane's edges.
    pub edges: EdgeRule,
}

/// How a plane contact treats the edges of its plane's parallelogram.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeRule {
    /// The section clipped to the parallelogram, penetration below its centroid (ATB's edge test,
    /// [`crate::forces::section`]).
    Section,
    /// The point of application must project inside the parallelogram
    /// ([`crate::forces::ellipsoid::plane_ellipsoid`]).
    Point,
    /// No edge test: the plane acts as unbounded.
    Unbounded,
}

/// An ellipsoid-ellipsoid contact allocation between two bodies.
#[derive(Debug, Clone, PartialEq)]
pub struct EllipsoidContactDesc {
    /// Name of the first body.
    pub body_a: String,
    /// Index into the first body's `ellipsoids`.
    pub ellipsoid_a: usize,
    /// Name of the second body.
    pub body_b: String,
    /// Index into the second body's `ellipsoids`.
    pub ellipsoid_b: usize,
    /// Normal force \[N\] versus penetration depth \[m\] and its rate [m/s].
    pub law: ForceLaw,
    /// Friction against sliding between the two surfaces.
    pub friction: Friction,
}

/// Something fixed in the seat or in a body: one enum for belt points and wind blockers, named
/// ([`BeltPointDesc`], [`WindBlockerDesc`]) or resolved to indices ([`ResolvedBeltPoint`](super::ResolvedBeltPoint)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attachment<S, B, X> {
    /// Fixed in the seat: `S` says where.
    Seat(S),
    /// Fixed in a body: the body `B` (its name or index) and where in it, `X`.
    Body(B, X),
}

/// A belt point as written: a seat anchor by name, or a body by name and a point in its body frame \[m\].
pub type BeltPointDesc = Attachment<String, String, Vector3<f64>>;

/// A harness belt: an ordered polyline of points and its law.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltDesc {
    /// Unique name.
    pub name: String,
    /// Points in order along the belt (at least 2).
    pub points: Vec<BeltPointDesc>,
    /// Tension law in strain, reference length and slack.
    pub belt: BeltLaw,
}

/// Everything an assembly is made of, before validation.
///
/// Default frame: the engine frame (gravity); each part states its own.
#[derive(Debug, Clone, PartialEq)]
pub struct AssemblyDesc {
    /// Name of the assembly (used as the source name in validation errors).
    pub name: String,
    /// Bodies; `bodies[0]` is the root of the joint tree.
    pub bodies: Vec<BodyDesc>,
    /// Joints; together they must form one tree rooted at `bodies[0]`.
    pub joints: Vec<JointDesc>,
    /// Seat geometry.
    pub seat: SeatDesc,
    /// Plane-ellipsoid contacts.
    pub plane_contacts: Vec<PlaneContactDesc>,
    /// Ellipsoid-ellipsoid contacts.
    pub ellipsoid_contacts: Vec<EllipsoidContactDesc>,
    /// Belts.
    pub belts: Vec<BeltDesc>,
    /// Prescribed seat motion from t = 0 (the pulse).
    pub motion: SeatMotion,
    /// Gravitational acceleration in the engine frame [m/s^2]; ATB upright: `(0, 0, +g)` (z down).
    pub gravity: Vector3<f64>,
    /// The engine frame relative to the ground frame (still air).
    pub ground: GroundFrame,
    /// Wind pressure laws, referred to by index from `wind`.
    pub wind_pressures: Vec<WindLaw<VelocityPressure, PressureTable>>,
    /// Wind allocations (applied from t = 0 on; none during the settle).
    pub wind: Vec<WindDesc>,
    /// Every joint locked (all six axes; no joint resistance): the occupant moves as one rigid body
    /// in its initial posture. The settle of a posture that holds its angles (`hold_during_settle`).
    pub hold_joints: bool,
}

impl AssemblyDesc {
    /// Where belt point `p` lies in the initial posture, engine frame \[m\] (`None`: its seat anchor
    /// or body is not in this description).
    pub fn belt_point_m(&self, p: &BeltPointDesc) -> Option<Vector3<f64>> {
        match p {
            Attachment::Seat(name) => self.seat.anchors.iter().find(|a| &a.name == name).map(|a| a.point),
            Attachment::Body(body, x) => {
                self.bodies.iter().find(|b| &b.name == body).map(|b| b.position + b.orientation * x)
            }
        }
    }
}

/// An ellipsoid that shades a wind allocation: one fixed in the seat, in the seat frame (its `centre`
/// from the seat-frame origin), or a body's contact ellipsoid by body name and index into its
/// `ellipsoids`.
pub type WindBlockerDesc = Attachment<ContactEllipsoid, String, usize>;

/// Wind on one body ellipsoid (ATB card F.7.b).
///
/// Default frame: the frame of `plane_frame` (see [`PlaneOwner`]).
#[derive(Debug, Clone, PartialEq)]
pub struct WindDesc {
    /// Name of the loaded body.
    pub body: String,
    /// Index into the body's `ellipsoids`.
    pub ellipsoid: usize,
    /// Area method.
    pub method: WindMethod,
    /// Wind plane, given in `plane_frame` (see [`PlaneOwner`]); the side opposite its normal is exposed.
    pub plane: ContactPlane,
    /// Frame the wind plane is fixed in.
    pub plane_frame: PlaneOwner,
    /// Index into [`AssemblyDesc::wind_pressures`](super::desc::AssemblyDesc::wind_pressures).
    pub pressure: usize,
    /// Drag coefficient against time, `(t [s], Cd [-])`, linear, held at the ends; `None`: 1.
    pub drag: Option<Vec<(f64, f64)>>,
    /// Shading ellipsoids (grid method only).
    pub blockers: Vec<WindBlockerDesc>,
}
