//! The wind grid's geometry held between refreshes (issue 22): which cells are loaded (blocking and
//! exposure), their area and their centre of pressure, found by [`grid_geometry`] and refreshed only
//! when the configuration they were found in has moved by more than a tolerance; the pressure, which
//! depends on velocity, is applied every step.
//!
//! **What is held.** At a refresh, the grid's loaded cells (their number and area) and their summed
//! moment arm about the body's C.G., that arm in the own ellipsoid's axes. Between refreshes the
//! arm turns with the ellipsoid (the centre of pressure is carried with the body) and the load is
//! [`GridGeometry::load_with_arm`] of this step's pressure: force `N dA p`, moment `arm x (p dA)`.
//!
//! **The configuration and its shift.** The grid's cells depend on where the blockers, the wind
//! plane and the wind direction are relative to the own ellipsoid, not on where the ellipsoid is.
//! So each is kept in the own ellipsoid's axes at the refresh, and its **shift** \[m\] since then is:
//! * each blocker: the move of its centre relative to the own ellipsoid's centre, in those axes,
//!   plus its largest semi-axis times the angle it has turned relative to them;
//! * the wind plane: the change of the own centre's height above it, plus the own largest semi-axis
//!   times the angle its normal has turned in those axes; nothing while the ellipsoid stays wholly
//!   on the exposed side, or wholly sheltered (the grid then does not depend on the plane);
//! * the wind direction `e3`: the angle it has turned in those axes times the reach of the
//!   configuration (the own largest semi-axis, or a blocker's distance plus its largest semi-axis,
//!   whichever is larger): how far a cell's ray moves at that distance.
//!
//! The largest shift is a bound on how far any surface point of the configuration has moved
//! relative to the grid, to first order. The geometry is refreshed when it exceeds the tolerance
//! (the `--set` key `wind_refresh_m`), when the pressure was zero at the last refresh or the blocker
//! count differs; **tolerance 0 refreshes every step** and returns [`crate::forces::wind::grid_load`]'s
//! result bit for bit (it is the same arithmetic).

use nalgebra::{UnitQuaternion, Vector3};

use crate::forces::ellipsoid::{ContactPlane, PosedEllipsoid};
use crate::forces::wind::{
    grid_geometry, wholly_exposed, wholly_sheltered, GridGeometry, WindLoad, MAX_BLOCKERS,
};

/// Where an ellipsoid lies with respect to its wind plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// Wholly on the exposed side.
    Exposed,
    /// Wholly sheltered.
    Sheltered,
    /// Cut by the plane.
    Cut,
}

fn side(e: &PosedEllipsoid, plane: &ContactPlane) -> Side {
    if wholly_sheltered(e, plane) {
        Side::Sheltered
    } else if wholly_exposed(e, plane) {
        Side::Exposed
    } else {
        Side::Cut
    }
}

/// One grid allocation's geometry at its last refresh and the configuration it was found in, in the
/// own ellipsoid's axes at that refresh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldGrid {
    /// The grid at the refresh; `None`: the ellipsoid was wholly sheltered.
    geometry: Option<GridGeometry>,
    /// The grid's summed moment arm [m], own ellipsoid axes.
    arm_own: Vector3<f64>,
    /// The wind direction (unit), own ellipsoid axes.
    e3_own: Vector3<f64>,
    /// The wind plane's outward normal (unit), own ellipsoid axes.
    normal_own: Vector3<f64>,
    /// The own ellipsoid centre's height above the wind plane [m].
    height_m: f64,
    /// Where the own ellipsoid lay with respect to the wind plane.
    side: Side,
    /// Number of blockers.
    n_blockers: usize,
    /// Each blocker's centre relative to the own centre [m], own ellipsoid axes.
    blocker_at_own: [Vector3<f64>; MAX_BLOCKERS],
    /// Each blocker's rotation relative to the own ellipsoid's.
    blocker_turn: [UnitQuaternion<f64>; MAX_BLOCKERS],
}

/// Angle between two unit vectors [rad], accurate for small angles.
fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}

impl HeldGrid {
    /// The configuration of `e`, `plane`, wind direction `e3` and `blockers` now, with `geometry`.
    fn new(
        geometry: Option<GridGeometry>,
        e: &PosedEllipsoid,
        plane: &ContactPlane,
        e3: &Vector3<f64>,
        blockers: &[PosedEllipsoid],
    ) -> Self {
        let r = e.rotation;
        let mut held = Self {
            geometry,
            arm_own: geometry.map_or_else(Vector3::zeros, |g| r.inverse_transform_vector(&g.arm)),
            e3_own: r.inverse_transform_vector(e3),
            normal_own: r.inverse_transform_vector(&plane.normal),
            height_m: plane.height(&e.centre),
            side: side(e, plane),
            n_blockers: blockers.len().min(MAX_BLOCKERS),
            blocker_at_own: [Vector3::zeros(); MAX_BLOCKERS],
            blocker_turn: [UnitQuaternion::identity(); MAX_BLOCKERS],
        };
        for (k, b) in blockers.iter().take(MAX_BLOCKERS).enumerate() {
            held.blocker_at_own[k] = r.inverse_transform_vector(&(b.centre - e.centre));
            held.blocker_turn[k] = r.inverse() * b.rotation;
        }
        held
    }

    /// The largest shift [m] of the configuration since this refresh (module documentation);
    /// infinite when the blocker count differs.
    fn shift(
        &self,
        e: &PosedEllipsoid,
        plane: &ContactPlane,
        e3: &Vector3<f64>,
        blockers: &[PosedEllipsoid],
    ) -> f64 {
        if blockers.len().min(MAX_BLOCKERS) != self.n_blockers {
            return f64::INFINITY;
        }
        let r = e.rotation;
        let own_reach = e.semi_axes.max();
        let now = side(e, plane);
        let mut shift = if now == self.side && now != Side::Cut {
            0.0
        } else {
            let normal_own = r.inverse_transform_vector(&plane.normal);
            (plane.height(&e.centre) - self.height_m).abs() + own_reach * angle(&normal_own, &self.normal_own)
        };
        let mut reach = own_reach;
        for (k, b) in blockers.iter().take(MAX_BLOCKERS).enumerate() {
            let b_reach = b.semi_axes.max();
            let at_own = r.inverse_transform_vector(&(b.centre - e.centre));
            let turn = r.inverse() * b.rotation;
            let moved =
                (at_own - self.blocker_at_own[k]).norm() + b_reach * turn.angle_to(&self.blocker_turn[k]);
            shift = shift.max(moved);
            reach = reach.max(at_own.norm() + b_reach);
        }
        let e3_own = r.inverse_transform_vector(e3);
        shift.max(reach * angle(&e3_own, &self.e3_own))
    }

    /// The held geometry's load of pressure `p` [Pa, world frame] on `e` (the own ellipsoid now):
    /// the arm turned with the ellipsoid.
    fn load(&self, e: &PosedEllipsoid, p: &Vector3<f64>) -> WindLoad {
        self.geometry.map_or_else(WindLoad::default, |g| {
            g.load_with_arm(p, &e.rotation.transform_vector(&self.arm_own))
        })
    }
}

/// The grid method's wind load ([`crate::forces::wind::grid_load`], same arguments) with its
/// geometry held in `held` between refreshes: refreshed when the configuration has shifted by more
/// than `tolerance_m` \[m\] (`>= 0`; 0: every step, bit for bit `grid_load`) since the last refresh,
/// and whenever `held` is empty. The pressure `p` is applied every step.
pub fn held_grid_load(
    held: &mut Option<HeldGrid>,
    tolerance_m: f64,
    e: &PosedEllipsoid,
    cg: &Vector3<f64>,
    plane: &ContactPlane,
    p: &Vector3<f64>,
    blockers: &[PosedEllipsoid],
) -> WindLoad {
    let pn = p.norm();
    if pn == 0.0 || !pn.is_finite() {
        // no wind direction to hold a geometry for
        *held = None;
        return WindLoad::default();
    }
    if tolerance_m == 0.0 {
        return grid_geometry(e, cg, plane, p, blockers).map_or_else(WindLoad::default, |g| g.load(p));
    }
    let e3 = p / pn;
    if let Some(h) = held.as_ref().filter(|h| h.shift(e, plane, &e3, blockers) <= tolerance_m) {
        return h.load(e, p);
    }
    let geometry = grid_geometry(e, cg, plane, p, blockers);
    *held = Some(HeldGrid::new(geometry, e, plane, &e3, blockers));
    geometry.map_or_else(WindLoad::default, |g| g.load(p))
}
