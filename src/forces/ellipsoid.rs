//! Contact geometry of ATB contact ellipsoids: plane-ellipsoid (closed form, ATB `PLELP`) and
//! ellipsoid-ellipsoid (support-function penetration depth, for segment pairs such as chin-chest).
//!
//! All positions and directions here are in one common frame, called "world" below (egress passes the
//! engine frame; any frame works as long as every argument uses it). Lengths in m.
//!
//! ## Plane-ellipsoid (ATB `PLELP`, read in the ATB source)
//! With `A = diag(a, b, c)` the semi-axes, `R` the ellipsoid's rotation (body to world) and `n_b = R^T n`
//! the plane's outward normal in the body frame, the ellipsoid's extent along `-n` is
//! `h = |A n_b| = sqrt(a^2 n1^2 + b^2 n2^2 + c^2 n3^2)` and its extreme point towards the plane is
//! `x_deep = centre - R A^2 n_b / h`. With `s = n . (centre - plane point)` the signed height of the
//! centre above the plane, the **penetration** is `d = h - s` (positive when the ellipsoid crosses the
//! plane): the distance along the normal from the plane to the extreme point, as in `PLELP`
//! (`PEN_DIST = BET - BTE`).
//!
//! **Point of force application**, as `PLELP` places it: on the segment from the centre to the
//! extreme point, `x_f = centre + (1 - rho d / h) (x_deep - centre)`, with ATB's `rho` in `[0, 1]`
//! (the fifth value of the contact's friction function, `TAB(MCF+4)`). `rho = 0` puts the force at
//! the deepest point; `rho = 1` puts it where that line crosses the plane, which is the centroid of
//! the plane's cross-section of the ellipsoid (centroids of parallel sections lie on the conjugate
//! diameter through the extreme point). egress returns both the deepest point and `x_f`.
//!
//! **Finite planes**: ATB's "old" boundary check (an allocation's edge-test field 0) tests the point
//! of force application against the plane's edges; egress does the same for ATB's parallelogram
//! (corner P1 and edges P1P2, P1P3): no contact when `x_f`'s projection falls outside it. A positive
//! edge-test field selects ATB's `PLEDG` instead: [`crate::forces::section`].
//!
//! ## Ellipsoid-ellipsoid (egress's method, not ATB's `SEGSEG`)
//! The Minkowski difference `K1 - K2` of two convex bodies has support function
//! `h(n) = |M1 n| + |M2 n| - n . (c2 - c1)` with `M = A R^T`. The bodies overlap iff `h(n) >= 0` for
//! every unit `n`, and the penetration depth (minimum translation distance) is `min_n h(n)`, reached
//! along the contact normal. egress minimises `h` on the unit sphere by a Riemannian Newton method
//! (steepest descent where the Hessian is not positive definite) with backtracking, starting from
//! the centre line `n0 = (c2 - c1)/|c2 - c1|` or a caller's guess such as last step's normal (at
//! most [`SEG_SEG_MAX_ITER`] iterations, no allocation). The centre-line start is already exact for two
//! spheres and for a sphere on a principal axis of an ellipsoid; in general the result is a local
//! minimum, i.e. the exact depth unless the ellipsoids are very elongated and deeply crossed.

use nalgebra::{Matrix3, Unit, UnitQuaternion, Vector3};

use crate::{Error, Result};

/// Iteration cap of the ellipsoid-ellipsoid depth search.
pub const SEG_SEG_MAX_ITER: usize = 50;

/// A contact ellipsoid in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PosedEllipsoid {
    /// Centre of the ellipsoid, world frame \[m\].
    pub centre: Vector3<f64>,
    /// Rotation from the ellipsoid's principal-axis frame to world.
    pub rotation: UnitQuaternion<f64>,
    /// Semi-axes `(a, b, c)` along the principal x, y, z axes \[m\], all positive.
    pub semi_axes: Vector3<f64>,
}

impl PosedEllipsoid {
    /// An ellipsoid; errors unless every semi-axis is finite and positive and the centre is finite.
    pub fn new(centre: Vector3<f64>, rotation: UnitQuaternion<f64>, semi_axes: Vector3<f64>) -> Result<Self> {
        if let Some(i) = semi_axes.iter().position(|s| !(s.is_finite() && *s > 0.0)) {
            return Err(Error::invalid(
                "ellipsoid",
                format!("semi_axes[{i}]"),
                format!("semi-axis {} m must be positive", semi_axes[i]),
            ));
        }
        if !centre.iter().all(|v| v.is_finite()) {
            return Err(Error::invalid("ellipsoid", "centre", "centre is not finite"));
        }
        Ok(Self { centre, rotation, semi_axes })
    }

    /// Extent of the ellipsoid along the world unit direction `u`, from the centre \[m\]:
    /// `max over surface points x of u . (x - centre)`.
    #[inline]
    pub fn extent(&self, u: &Vector3<f64>) -> f64 {
        self.rotation.inverse_transform_vector(u).component_mul(&self.semi_axes).norm()
    }

    /// Surface point furthest along the world unit direction `u` (support point), world frame \[m\].
    #[inline]
    pub fn support(&self, u: &Vector3<f64>) -> Vector3<f64> {
        let ub = self.rotation.inverse_transform_vector(u);
        let a2 = self.semi_axes.component_mul(&self.semi_axes);
        let h = ub.component_mul(&self.semi_axes).norm();
        self.centre + self.rotation.transform_vector(&(a2.component_mul(&ub) / h))
    }

    /// The ellipsoid's quadratic form `R A^-2 R^T` (`(x - c)^T M (x - c) = 1` on the surface), world
    /// frame [1/m^2].
    #[inline]
    pub fn form(&self) -> Matrix3<f64> {
        let r = self.rotation.to_rotation_matrix();
        r.matrix() * Matrix3::from_diagonal(&self.semi_axes.map(|a| 1.0 / (a * a))) * r.matrix().transpose()
    }

    /// `M^T M = R A^2 R^T`, the world-frame quadratic form of the support function [m^2].
    #[inline]
    fn support_form(&self) -> Matrix3<f64> {
        let r = self.rotation.to_rotation_matrix();
        let a2 = self.semi_axes.component_mul(&self.semi_axes);
        r.matrix() * Matrix3::from_diagonal(&a2) * r.matrix().transpose()
    }
}

/// An orthonormal pair `(t1, t2)` perpendicular to the unit vector `n`, with `t1 x t2 = n`
/// (`t1` from `n x` the world axis furthest from `n`'s direction among x, y).
#[inline]
pub fn tangent_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let pick = if n.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let t1 = n.cross(&pick).normalize();
    (t1, n.cross(&t1))
}

/// Finite extent of a [`ContactPlane`]: the parallelogram `corner + a edge_a + b edge_b`, `a, b` in
/// `[0, 1]` (ATB card D.2: P1 the corner, P2 - P1 and P3 - P1 the edges; ATB's INPUT_PLANES).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parallelogram {
    /// The corner P1, world frame \[m\]; lies on the plane.
    pub corner: Vector3<f64>,
    /// First edge P2 - P1, world frame \[m\].
    pub edge_a: Vector3<f64>,
    /// Second edge P3 - P1, world frame \[m\].
    pub edge_b: Vector3<f64>,
    /// Dual of `edge_a` in the plane (`dual_a . edge_a = 1`, `dual_a . edge_b = 0`), world frame [1/m].
    pub dual_a: Vector3<f64>,
    /// Dual of `edge_b` in the plane, world frame [1/m].
    pub dual_b: Vector3<f64>,
}

impl Parallelogram {
    /// The same parallelogram turned by `r` and its corner moved to `corner` (all of its vectors
    /// rotate rigidly, so the duals stay dual).
    pub fn moved(&self, r: &UnitQuaternion<f64>, corner: Vector3<f64>) -> Self {
        Self {
            corner,
            edge_a: r * self.edge_a,
            edge_b: r * self.edge_b,
            dual_a: r * self.dual_a,
            dual_b: r * self.dual_b,
        }
    }
}

/// A contact plane: a point, the outward normal and an optional finite extent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPlane {
    /// A point on the plane, world frame \[m\].
    pub point: Vector3<f64>,
    /// Outward unit normal, world frame: the force on the ellipsoid acts along `+normal`.
    pub normal: Unit<Vector3<f64>>,
    /// `None` for an unbounded plane.
    pub extent: Option<Parallelogram>,
}

impl ContactPlane {
    /// An unbounded plane through `point` with outward normal `normal` (normalised here). Errors if
    /// the normal is zero or not finite.
    pub fn infinite(point: Vector3<f64>, normal: Vector3<f64>) -> Result<Self> {
        let normal = Unit::try_new(normal, 1e-12)
            .filter(|n| n.iter().all(|v| v.is_finite()))
            .ok_or_else(|| Error::invalid("plane", "normal", "normal is zero or not finite"))?;
        Ok(Self { point, normal, extent: None })
    }

    /// A parallelogram with corner `p1`, edges `p1 -> p2` and `p1 -> p3` (not parallel) and outward
    /// normal `(p2 - p1) x (p3 - p1)` normalised (the right-hand order of ATB's 3-point plane card
    /// D.2). Errors for degenerate or parallel edges.
    pub fn parallelogram(p1: Vector3<f64>, p2: Vector3<f64>, p3: Vector3<f64>) -> Result<Self> {
        let (e1, e2) = (p2 - p1, p3 - p1);
        let (s11, s12, s22) = (e1.dot(&e1), e1.dot(&e2), e2.dot(&e2));
        if !(s11 > 0.0 && s22 > 0.0 && s11.is_finite() && s22.is_finite()) {
            return Err(Error::invalid(
                "plane",
                "points",
                "parallelogram edges must have positive finite length",
            ));
        }
        let det = s11 * s22 - s12 * s12;
        if det <= 1e-12 * s11 * s22 {
            return Err(Error::invalid("plane", "points", "edges p1->p2 and p1->p3 are parallel"));
        }
        let normal = Unit::new_normalize(e1.cross(&e2));
        let dual_a = (e1 * s22 - e2 * s12) / det;
        let dual_b = (e2 * s11 - e1 * s12) / det;
        Ok(Self {
            point: p1,
            normal,
            extent: Some(Parallelogram { corner: p1, edge_a: e1, edge_b: e2, dual_a, dual_b }),
        })
    }

    /// Signed height of `x` above the plane along the outward normal \[m\] (negative below).
    #[inline]
    pub fn height(&self, x: &Vector3<f64>) -> f64 {
        self.normal.dot(&(x - self.point))
    }

    /// Whether the projection of `x` onto the plane lies inside the plane's extent (always true for
    /// an unbounded plane).
    #[inline]
    pub fn contains_projection(&self, x: &Vector3<f64>) -> bool {
        match &self.extent {
            None => true,
            Some(r) => {
                let rel = x - r.corner;
                (0.0..=1.0).contains(&r.dual_a.dot(&rel)) && (0.0..=1.0).contains(&r.dual_b.dot(&rel))
            }
        }
    }
}

/// Result of a contact-geometry query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Penetration {
    /// Penetration depth \[m\], positive (contacts are only reported when penetrating).
    pub depth: f64,
    /// Unit contact normal, world frame. Plane-ellipsoid: the plane's outward normal (force on the
    /// ellipsoid along `+normal`). Ellipsoid-ellipsoid: from the first ellipsoid towards the second
    /// (force on the second along `+normal`, on the first along `-normal`).
    pub normal: Unit<Vector3<f64>>,
    /// Deepest point, world frame \[m\]. Plane-ellipsoid: the ellipsoid's extreme point below the
    /// plane. Ellipsoid-ellipsoid: midpoint of the two bodies' support points along the normal.
    pub deepest: Vector3<f64>,
    /// Point of force application, world frame \[m\]; see the module documentation.
    pub point: Vector3<f64>,
}

/// Plane-ellipsoid penetration in closed form (ATB `PLELP`). `rho` in `[0, 1]` places the point of
/// force application (0: deepest point, 1: centroid of the cross-section; values outside are
/// clamped). Returns `None` when there is no penetration or when the point of force application falls
/// outside a finite plane.
#[inline]
pub fn plane_ellipsoid(plane: &ContactPlane, ell: &PosedEllipsoid, rho: f64) -> Option<Penetration> {
    let n = plane.normal.into_inner();
    let h = ell.extent(&n);
    let depth = h - plane.height(&ell.centre);
    if depth.is_nan() || depth <= 0.0 {
        return None;
    }
    let deepest = ell.support(&-n);
    let frac = 1.0 - rho.clamp(0.0, 1.0) * depth / h;
    let point = ell.centre + frac * (deepest - ell.centre);
    if !plane.contains_projection(&point) {
        return None;
    }
    Some(Penetration { depth, normal: plane.normal, deepest, point })
}

/// Ellipsoid-ellipsoid penetration (support-function depth; see the module documentation). Returns
/// `None` when the ellipsoids do not overlap. Coincident centres start the search along world x.
pub fn ellipsoid_ellipsoid(e1: &PosedEllipsoid, e2: &PosedEllipsoid) -> Option<Penetration> {
    ellipsoid_ellipsoid_from(e1, e2, None)
}

/// [`ellipsoid_ellipsoid`] with the search started from `guess` (e.g. last step's normal, from `e1`
/// towards `e2`) instead of the centre line; the result does not depend on the guess except when
/// the depth function has several local minima.
pub fn ellipsoid_ellipsoid_from(
    e1: &PosedEllipsoid,
    e2: &PosedEllipsoid,
    guess: Option<Unit<Vector3<f64>>>,
) -> Option<Penetration> {
    let delta = e2.centre - e1.centre;
    let (q1, q2) = (e1.support_form(), e2.support_form());
    // h(n), its Euclidean gradient and Hessian.
    let eval = |n: &Vector3<f64>| {
        let (w1, w2) = (q1 * n, q2 * n);
        let (s1, s2) = (n.dot(&w1).sqrt(), n.dot(&w2).sqrt());
        (s1 + s2 - n.dot(&delta), w1 / s1 + w2 / s2 - delta, (w1, s1, w2, s2))
    };
    let mut n = match guess {
        Some(g) => g.into_inner(),
        None => delta.try_normalize(1e-300).unwrap_or_else(Vector3::x),
    };
    let (mut f, mut g, mut parts) = eval(&n);
    let scale = e1.semi_axes.max() + e2.semi_axes.max() + delta.norm();
    for _ in 0..SEG_SEG_MAX_ITER {
        if f < 0.0 {
            return None; // n is a separating axis
        }
        let (t1, t2) = tangent_basis(&n);
        let gt = [t1.dot(&g), t2.dot(&g)];
        let gnorm = (gt[0] * gt[0] + gt[1] * gt[1]).sqrt();
        // Converged: the depth error is then of order gnorm^2 / curvature, far below 1e-15 m.
        if gnorm < 1e-9 * scale {
            break;
        }
        // Riemannian Hessian on the sphere: P (d2h) P - (n . g) I.
        let (w1, s1, w2, s2) = parts;
        let hess =
            q1 / s1 - w1 * w1.transpose() / (s1 * s1 * s1) + q2 / s2 - w2 * w2.transpose() / (s2 * s2 * s2);
        let ng = n.dot(&g);
        let (h11, h12, h22) = (t1.dot(&(hess * t1)) - ng, t1.dot(&(hess * t2)), t2.dot(&(hess * t2)) - ng);
        let det = h11 * h22 - h12 * h12;
        // Newton step when the Hessian is positive definite, else steepest descent starting with a
        // trial turn of 0.5 rad (the backtracking below shortens it).
        let step = if h11 > 0.0 && det > 0.0 {
            [-(h22 * gt[0] - h12 * gt[1]) / det, -(h11 * gt[1] - h12 * gt[0]) / det]
        } else {
            [-0.5 * gt[0] / gnorm, -0.5 * gt[1] / gnorm]
        };
        let slope = gt[0] * step[0] + gt[1] * step[1];
        let dir = step[0] * t1 + step[1] * t2;
        // Backtracking (Armijo) along the step, projected back onto the sphere.
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..20 {
            let cand = (n + alpha * dir).normalize();
            let (fc, gc, pc) = eval(&cand);
            if fc <= f + 1e-4 * alpha * slope {
                (n, f, g, parts) = (cand, fc, gc, pc);
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if f.is_nan() || f <= 0.0 {
        return None;
    }
    let (s1, s2) = (e1.support(&n), e2.support(&-n));
    let mid = 0.5 * (s1 + s2);
    Some(Penetration { depth: f, normal: Unit::new_unchecked(n), deepest: mid, point: mid })
}
