//! The windblast part of an assembly's description (ATB cards E.6, F.7.b): pressure laws, area
//! methods, blockers and the allocations to body ellipsoids.

use nalgebra::Vector3;

use crate::forces::ellipsoid::Plane;
use crate::model::assembly::desc::ContactEllipsoid;
use crate::model::ground::PlaneFrame;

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
    /// Index into [`AssemblyDesc::wind_pressures`](super::desc::AssemblyDesc::wind_pressures).
    pub pressure: usize,
    /// Drag coefficient against time, `(t [s], Cd [-])`, linear, held at the ends; `None`: 1.
    pub drag: Option<Vec<(f64, f64)>>,
    /// Shading ellipsoids (grid method only).
    pub blockers: Vec<WindBlockerDesc>,
}
