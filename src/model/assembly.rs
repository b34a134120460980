//! The validated, immutable SI description of a multibody occupant in a seat: an **assembly**.
//!
//! Build an [`AssemblyDesc`] (plain data, names as references) and validate it with
//! [`Assembly::new`], which resolves every name to an index, checks the joint tree and derives the
//! child joint frames. Frames and sign conventions are those of the module [`crate::engine`]:
//! the seat frame and every body frame follow ATB (x forward, y right, z down); every body frame has
//! its origin at the body's C.G.

use std::collections::HashMap;

use nalgebra::{Unit, UnitQuaternion, Vector3};

use crate::forces::belt::Belt;
use crate::forces::contact::{ForceLaw, Friction};
use crate::forces::ellipsoid::Plane;
use crate::forces::joint::{JointKind, JointResistance};
use crate::model::ground::{GroundFrame, PlaneFrame};
use crate::model::seat_motion::SeatMotion;
use crate::{Error, Result};

/// A contact ellipsoid fixed in a body.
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
#[derive(Debug, Clone, PartialEq)]
pub struct BodyDesc {
    /// Unique name (used in errors, e.g. [`Error::Diverged`]'s `location`).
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

/// The kinematic type of a joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointType {
    /// Ball-and-socket: three rotational degrees of freedom.
    Ball,
    /// Pin (hinge): one rotational degree of freedom about `axis`.
    Pin {
        /// Hinge axis, unit vector in the joint frame (see [`JointDesc::frame_in_parent`]).
        axis: Unit<Vector3<f64>>,
    },
}

/// A joint between a parent and a child body.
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
    /// Ball or pin.
    pub kind: JointType,
    /// Resistance torques (springs, stops, damping), or `None` for a free joint. Its kind must match
    /// `kind` (ball springs on a ball joint; a pin spring about the same axis on a pin joint).
    pub resistance: Option<JointResistance>,
}

/// A named contact plane fixed in the seat.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatPlane {
    /// Unique name (e.g. "seat pan").
    pub name: String,
    /// The plane in the seat frame \[m\]; its normal points to the occupant's side.
    pub plane: Plane,
    /// The body the plane is fixed in (the seat, the aircraft: floor, rudder pedals, or the
    /// ground); `plane` is given in that frame as [`PlaneFrame`] describes.
    pub frame: PlaneFrame,
}

/// A named belt anchor fixed in the seat.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatAnchor {
    /// Unique name.
    pub name: String,
    /// Anchor point in the seat frame \[m\].
    pub point: Vector3<f64>,
}

/// The seat's contact geometry and anchors (its motion is [`AssemblyDesc::motion`]).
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

/// A belt point as written: on the seat (by anchor name) or on a body.
#[derive(Debug, Clone, PartialEq)]
pub enum BeltPointDesc {
    /// A seat anchor, by name.
    Seat(String),
    /// A point fixed in a body: body name and point in the body frame \[m\].
    Body(String, Vector3<f64>),
}

/// A harness belt: an ordered polyline of points and its law.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltDesc {
    /// Unique name.
    pub name: String,
    /// Points in order along the belt (at least 2).
    pub points: Vec<BeltPointDesc>,
    /// Tension law in strain, reference length and slack.
    pub belt: Belt,
}

/// Everything an assembly is made of, before validation.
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
    /// Gravitational acceleration in the inertial frame [m/s^2]; ATB upright: `(0, 0, +g)` (z down).
    pub gravity: Vector3<f64>,
    /// The engine-inertial frame relative to the ground (still air).
    pub ground: GroundFrame,
    /// Wind pressure laws, referred to by index from `wind`.
    pub wind_pressures: Vec<WindPressureDesc>,
    /// Wind allocations (applied from t = 0 on; none during the settle).
    pub wind: Vec<WindDesc>,
}

/// A wind pressure law (ATB card E.6); see [`crate::forces::wind`].
#[derive(Debug, Clone, PartialEq)]
pub enum WindPressureDesc {
    /// Per ground-axes component `-sign(V_i) Cd rho V_i^2 / 2`, with `V` the velocity of the
    /// seat's C.G. (`source: None`) or of body `source`'s C.G. relative to the ground.
    Velocity {
        /// Air density [kg/m^3].
        density_kg_m3: f64,
        /// Body whose C.G. velocity makes the wind; `None`: the seat.
        source: Option<String>,
    },
    /// Pressure vectors \[Pa\] in the ground's axes against time \[s\] (linear, held at the ends).
    Table {
        /// Times \[s\], strictly increasing.
        time_s: Vec<f64>,
        /// Pressure vectors, ground axes \[Pa\].
        pressure_ground_pa: Vec<Vector3<f64>>,
    },
}

/// How a wind allocation finds its loaded area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindMethod {
    /// ATB's grid method with blockers ([`crate::forces::wind::grid_load`]).
    Grid,
    /// ATB's entire-area method ([`crate::forces::wind::area_load`]).
    EntireArea,
}

/// An ellipsoid that shades a wind allocation.
#[derive(Debug, Clone, PartialEq)]
pub enum WindBlockerDesc {
    /// A body's contact ellipsoid: body name and index into its `ellipsoids`.
    Body(String, usize),
    /// An ellipsoid fixed in the seat, in the seat frame (its `centre` from the seat-frame origin).
    Seat(ContactEllipsoid),
}

/// Wind on one body ellipsoid (ATB card F.7.b).
#[derive(Debug, Clone, PartialEq)]
pub struct WindDesc {
    /// Name of the loaded body.
    pub body: String,
    /// Index into the body's `ellipsoids`.
    pub ellipsoid: usize,
    /// Area method.
    pub method: WindMethod,
    /// Wind plane, given in `plane_frame` (see [`PlaneFrame`]); the side opposite its normal is exposed.
    pub plane: Plane,
    /// Frame the wind plane is fixed in.
    pub plane_frame: PlaneFrame,
    /// Index into [`AssemblyDesc::wind_pressures`].
    pub pressure: usize,
    /// Drag coefficient against time, `(t [s], Cd [-])`, linear, held at the ends; `None`: 1.
    pub drag: Option<Vec<(f64, f64)>>,
    /// Shading ellipsoids (grid method only).
    pub blockers: Vec<WindBlockerDesc>,
}

/// A resolved wind allocation: body indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Wind {
    /// Index of the loaded body.
    pub body: usize,
    /// Blockers on bodies: `(body, ellipsoid)`; seat blockers stay in the description.
    pub body_blockers: Vec<(usize, usize)>,
}

/// A resolved joint.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Index of the parent body.
    pub parent: usize,
    /// Index of the child body.
    pub child: usize,
    /// Joint frame orientation relative to the child's body frame (joint frame to child frame),
    /// derived so that the two joint frames coincide in the initial posture.
    pub frame_in_child: UnitQuaternion<f64>,
}

/// A resolved belt point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BeltPoint {
    /// Fixed in the seat, seat frame \[m\].
    Seat(Vector3<f64>),
    /// Fixed in body `.0`, body frame \[m\].
    Body(usize, Vector3<f64>),
}

/// The validated assembly: the description plus resolved indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    desc: AssemblyDesc,
    joints: Vec<Joint>,
    /// Joint indices ordered parent before child (breadth-first from the root).
    joint_order: Vec<usize>,
    plane_contacts: Vec<(usize, usize)>,
    ellipsoid_contacts: Vec<(usize, usize)>,
    belt_points: Vec<Vec<BeltPoint>>,
    wind: Vec<Wind>,
    /// Per wind pressure: the body whose velocity makes it (`None`: the seat or a table).
    wind_sources: Vec<Option<usize>>,
}

/// Tolerance on the initial coincidence of a joint's two points \[m\].
pub const JOINT_GAP_TOL: f64 = 1e-6;

fn index_of<'a>(names: impl Iterator<Item = &'a str>) -> HashMap<&'a str, usize> {
    names.enumerate().map(|(i, n)| (n, i)).collect()
}

fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl Assembly {
    /// Validate `desc`: positive masses and inertias, unique names, every reference resolves, the
    /// joints form one tree rooted at `bodies[0]` (one parent per body, no cycles, all bodies
    /// connected), joint points coincide initially, joint resistances match their joint kinds,
    /// contact ellipsoid indices exist, belts have at least two points. Errors with
    /// [`Error::invalid`] naming the field.
    pub fn new(desc: AssemblyDesc) -> Result<Self> {
        let src = desc.name.clone();
        let bad = |field: String, msg: String| Error::invalid(&src, field, msg);
        if desc.bodies.is_empty() {
            return Err(bad("bodies".into(), "an assembly needs at least one body".into()));
        }
        if !finite3(&desc.gravity) {
            return Err(bad("gravity".into(), "gravity is not finite".into()));
        }
        let body_ix = index_of(desc.bodies.iter().map(|b| b.name.as_str()));
        if body_ix.len() != desc.bodies.len() {
            return Err(bad("bodies".into(), "body names must be unique".into()));
        }
        for (i, b) in desc.bodies.iter().enumerate() {
            validate_body(b).map_err(|m| bad(format!("bodies[{i}]"), format!("{}: {m}", b.name)))?;
        }
        let body = |field: String, name: &str| {
            body_ix.get(name).copied().ok_or_else(|| bad(field, format!("no body named `{name}`")))
        };

        let mut parent_of: Vec<Option<usize>> = vec![None; desc.bodies.len()];
        let mut joints = Vec::with_capacity(desc.joints.len());
        for (j, jd) in desc.joints.iter().enumerate() {
            let f = |s: &str| format!("joints[{j}].{s}");
            let p = body(f("parent"), &jd.parent)?;
            let c = body(f("child"), &jd.child)?;
            if p == c {
                return Err(bad(
                    f("child"),
                    format!("joint `{}` connects `{}` to itself", jd.name, jd.child),
                ));
            }
            if c == 0 {
                return Err(bad(f("child"), format!("the root body `{}` cannot be a child", jd.child)));
            }
            if let Some(other) = parent_of[c] {
                return Err(bad(
                    f("child"),
                    format!(
                        "body `{}` already has parent `{}`: one parent each",
                        jd.child, desc.bodies[other].name
                    ),
                ));
            }
            parent_of[c] = Some(p);
            let (bp, bc) = (&desc.bodies[p], &desc.bodies[c]);
            let xp = bp.position + bp.orientation * jd.point_in_parent;
            let xc = bc.position + bc.orientation * jd.point_in_child;
            let gap = (xp - xc).norm();
            if gap.is_nan() || gap > JOINT_GAP_TOL {
                return Err(bad(
                    f("point_in_child"),
                    format!("joint `{}` points are {gap:.3e} m apart in the initial posture", jd.name),
                ));
            }
            validate_resistance(jd).map_err(|m| bad(f("resistance"), m))?;
            let derived = bc.orientation.inverse() * bp.orientation * jd.frame_in_parent;
            let frame_in_child = match jd.frame_in_child {
                None => derived,
                Some(given) => {
                    if let JointType::Pin { axis } = jd.kind {
                        // both hinge axes in the seat frame
                        let ap = bp.orientation * jd.frame_in_parent * axis.into_inner();
                        let ac = bc.orientation * given * axis.into_inner();
                        let mis = ap.cross(&ac).norm();
                        if !(mis <= 1e-4) {
                            return Err(bad(f("frame_in_child"), format!("joint `{}`: the pin axes of parent and child differ by {:.3e} rad in the initial posture", jd.name, mis.asin())));
                        }
                    }
                    given
                }
            };
            joints.push(Joint { parent: p, child: c, frame_in_child });
        }
        let joint_order = tree_order(&joints, desc.bodies.len()).map_err(|b| {
            bad(
                "joints".into(),
                format!(
                    "body `{}` is not connected to the root `{}` (cycle or missing joint)",
                    desc.bodies[b].name, desc.bodies[0].name
                ),
            )
        })?;

        let plane_ix = index_of(desc.seat.planes.iter().map(|p| p.name.as_str()));
        let anchor_ix = index_of(desc.seat.anchors.iter().map(|a| a.name.as_str()));
        let ellipsoid = |field: String, b: usize, e: usize| {
            if e < desc.bodies[b].ellipsoids.len() {
                Ok(())
            } else {
                Err(bad(field, format!("body `{}` has no ellipsoid {e}", desc.bodies[b].name)))
            }
        };
        let mut plane_contacts = Vec::with_capacity(desc.plane_contacts.len());
        for (k, pc) in desc.plane_contacts.iter().enumerate() {
            let f = |s: &str| format!("plane_contacts[{k}].{s}");
            let p = plane_ix
                .get(pc.plane.as_str())
                .copied()
                .ok_or_else(|| bad(f("plane"), format!("no seat plane `{}`", pc.plane)))?;
            let b = body(f("body"), &pc.body)?;
            ellipsoid(f("ellipsoid"), b, pc.ellipsoid)?;
            if !(0.0..=1.0).contains(&pc.rho) {
                return Err(bad(f("rho"), format!("rho {} must lie in [0, 1]", pc.rho)));
            }
            plane_contacts.push((p, b));
        }
        let mut ellipsoid_contacts = Vec::with_capacity(desc.ellipsoid_contacts.len());
        for (k, ec) in desc.ellipsoid_contacts.iter().enumerate() {
            let f = |s: &str| format!("ellipsoid_contacts[{k}].{s}");
            let a = body(f("body_a"), &ec.body_a)?;
            let b = body(f("body_b"), &ec.body_b)?;
            ellipsoid(f("ellipsoid_a"), a, ec.ellipsoid_a)?;
            ellipsoid(f("ellipsoid_b"), b, ec.ellipsoid_b)?;
            if a == b {
                return Err(bad(f("body_b"), "an ellipsoid contact needs two different bodies".into()));
            }
            ellipsoid_contacts.push((a, b));
        }
        let mut belt_points = Vec::with_capacity(desc.belts.len());
        for (k, bd) in desc.belts.iter().enumerate() {
            if bd.points.len() < 2 {
                return Err(bad(
                    format!("belts[{k}].points"),
                    format!("belt `{}` needs at least 2 points", bd.name),
                ));
            }
            let pts = bd
                .points
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let field = format!("belts[{k}].points[{i}]");
                    match p {
                        BeltPointDesc::Seat(a) => anchor_ix
                            .get(a.as_str())
                            .map(|&ai| BeltPoint::Seat(desc.seat.anchors[ai].point))
                            .ok_or_else(|| bad(field, format!("no seat anchor `{a}`"))),
                        BeltPointDesc::Body(b, x) if finite3(x) => Ok(BeltPoint::Body(body(field, b)?, *x)),
                        BeltPointDesc::Body(..) => Err(bad(field, "point is not finite".into())),
                    }
                })
                .collect::<Result<Vec<_>>>()?;
            belt_points.push(pts);
        }
        let mut wind_sources = Vec::with_capacity(desc.wind_pressures.len());
        for (k, p) in desc.wind_pressures.iter().enumerate() {
            wind_sources.push(match p {
                WindPressureDesc::Velocity { density_kg_m3, source } => {
                    if !(density_kg_m3.is_finite() && *density_kg_m3 > 0.0) {
                        return Err(bad(
                            format!("wind_pressures[{k}].density_kg_m3"),
                            format!("{density_kg_m3} must be > 0"),
                        ));
                    }
                    source.as_deref().map(|b| body(format!("wind_pressures[{k}].source"), b)).transpose()?
                }
                WindPressureDesc::Table { time_s, pressure_ground_pa } => {
                    if time_s.is_empty()
                        || time_s.len() != pressure_ground_pa.len()
                        || time_s.windows(2).any(|w| !(w[1] > w[0]))
                        || !pressure_ground_pa.iter().all(finite3)
                    {
                        return Err(bad(
                            format!("wind_pressures[{k}]"),
                            "need matching rows, increasing times and finite pressures".into(),
                        ));
                    }
                    None
                }
            });
        }
        let mut wind = Vec::with_capacity(desc.wind.len());
        for (k, w) in desc.wind.iter().enumerate() {
            let f = |s: &str| format!("wind[{k}].{s}");
            let b = body(f("body"), &w.body)?;
            ellipsoid(f("ellipsoid"), b, w.ellipsoid)?;
            if w.pressure >= desc.wind_pressures.len() {
                return Err(bad(f("pressure"), format!("no wind pressure {}", w.pressure)));
            }
            if w.method == WindMethod::EntireArea && !w.blockers.is_empty() {
                return Err(bad(f("blockers"), "blockers need the grid method".into()));
            }
            if w.blockers.len() > crate::forces::wind::MAX_BLOCKERS {
                return Err(bad(
                    f("blockers"),
                    format!(
                        "{} blockers: at most {} (ATB's limit)",
                        w.blockers.len(),
                        crate::forces::wind::MAX_BLOCKERS
                    ),
                ));
            }
            let mut body_blockers = Vec::new();
            for (i, bl) in w.blockers.iter().enumerate() {
                if let WindBlockerDesc::Body(name, e) = bl {
                    let bb = body(f(&format!("blockers[{i}]")), name)?;
                    ellipsoid(f(&format!("blockers[{i}]")), bb, *e)?;
                    body_blockers.push((bb, *e));
                }
            }
            wind.push(Wind { body: b, body_blockers });
        }
        if !(finite3(&desc.ground.velocity)) {
            return Err(bad("ground.velocity".into(), "not finite".into()));
        }
        Ok(Self {
            desc,
            joints,
            joint_order,
            plane_contacts,
            ellipsoid_contacts,
            belt_points,
            wind,
            wind_sources,
        })
    }

    /// The description this assembly was validated from.
    pub fn desc(&self) -> &AssemblyDesc {
        &self.desc
    }

    /// Resolved joints, in the order of [`AssemblyDesc::joints`].
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Joint indices ordered parent before child (breadth-first from `bodies[0]`).
    pub fn joint_order(&self) -> &[usize] {
        &self.joint_order
    }

    /// `(plane index, body index)` of each plane contact, in the order of the description.
    pub fn plane_contacts(&self) -> &[(usize, usize)] {
        &self.plane_contacts
    }

    /// `(body a, body b)` of each ellipsoid contact, in the order of the description.
    pub fn ellipsoid_contacts(&self) -> &[(usize, usize)] {
        &self.ellipsoid_contacts
    }

    /// Resolved points of each belt.
    pub fn belt_points(&self) -> &[Vec<BeltPoint>] {
        &self.belt_points
    }

    /// Resolved wind allocations, in the order of [`AssemblyDesc::wind`].
    pub fn wind(&self) -> &[Wind] {
        &self.wind
    }

    /// Per wind pressure, the body whose C.G. velocity makes it (`None`: the seat, or a table law).
    pub fn wind_sources(&self) -> &[Option<usize>] {
        &self.wind_sources
    }

    /// Total mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.desc.bodies.iter().map(|b| b.mass).sum()
    }
}

fn validate_body(b: &BodyDesc) -> std::result::Result<(), String> {
    if !(b.mass.is_finite() && b.mass > 0.0) {
        return Err(format!("mass {} kg must be > 0", b.mass));
    }
    let i = b.principal_inertia;
    if !(finite3(&i) && i.iter().all(|v| *v > 0.0)) {
        return Err(format!("principal inertia {i:?} kg m^2 must be > 0"));
    }
    // Physical inertia tensors satisfy the triangle inequality (small relative slack for round-off).
    let tol = 1e-9 * i.sum();
    if i.x + i.y < i.z - tol || i.y + i.z < i.x - tol || i.z + i.x < i.y - tol {
        return Err(format!("principal inertia {i:?} kg m^2 violates the triangle inequality"));
    }
    if !finite3(&b.position) {
        return Err("initial position is not finite".into());
    }
    for (k, e) in b.ellipsoids.iter().enumerate() {
        if !(finite3(&e.centre) && finite3(&e.semi_axes) && e.semi_axes.iter().all(|s| *s > 0.0)) {
            return Err(format!("ellipsoids[{k}]: centre must be finite and semi-axes > 0"));
        }
    }
    Ok(())
}

fn validate_resistance(jd: &JointDesc) -> std::result::Result<(), String> {
    match (&jd.kind, jd.resistance.as_ref().map(|r| &r.kind)) {
        (_, None) | (JointType::Ball, Some(JointKind::Ball { .. } | JointKind::BallTable { .. })) => Ok(()),
        (
            JointType::Pin { axis },
            Some(JointKind::Pin { axis: ra, .. } | JointKind::PinTable { axis: ra, .. }),
        ) if (axis.into_inner() - ra.into_inner()).norm() < 1e-9 => Ok(()),
        (JointType::Pin { .. }, Some(JointKind::Pin { .. } | JointKind::PinTable { .. })) => {
            Err(format!("joint `{}`: resistance pin axis differs from the joint's axis", jd.name))
        }
        _ => Err(format!("joint `{}`: resistance kind does not match the joint kind", jd.name)),
    }
}

/// Joint indices breadth-first from body 0, or the index of a body not reached.
fn tree_order(joints: &[Joint], n_bodies: usize) -> std::result::Result<Vec<usize>, usize> {
    let mut reached = vec![false; n_bodies];
    reached[0] = true;
    let mut order = Vec::with_capacity(joints.len());
    let mut frontier = vec![0usize];
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for &b in &frontier {
            for (j, jt) in joints.iter().enumerate() {
                if jt.parent == b && !reached[jt.child] {
                    reached[jt.child] = true;
                    order.push(j);
                    next.push(jt.child);
                }
            }
        }
        frontier = next;
    }
    match reached.iter().position(|r| !r) {
        Some(b) => Err(b),
        None => Ok(order),
    }
}
