//! Plane-ellipsoid contact over the plane's section of the ellipsoid, clipped to the plane's
//! parallelogram: ATB's edge-tested contact (allocation card F.1 with a positive edge-test field;
//! routines PLELP and PLEDG, read in the ATB source and re-derived here).
//!
//! All vectors are in one common frame ("world"), lengths in m.
//!
//! The plane cuts the ellipsoid in an ellipse (the **section**). The part of the section inside the
//! plane's parallelogram is the contact area; with `x_c` its centroid (on the plane), the
//! **penetration** is the depth of the ellipsoid's surface below `x_c` along `-n`, and the force acts
//! at `x_c - (1 - rho) d n` (`rho = 1`: at the centroid, on the plane; `rho = 0`: on the surface below
//! it). No area, no contact. For a section wholly inside the parallelogram `x_c` is the section's
//! centre, and `d` is the full penetration only when the normal is a principal direction (a sphere,
//! an upright ellipsoid); a tilted ellipsoid reads less than its deepest point's depth. As a section
//! slides over an edge, its area, centroid and depth change continuously, unlike the
//! point-in-parallelogram test of [`crate::forces::ellipsoid::plane_ellipsoid`] (a force that switches off
//! whole).
//!
//! **Area and centroid.** In coordinates where the section is the unit disk (an affine map, which
//! keeps centroids and scales every area alike) the parallelogram is a convex quadrilateral; the disk
//! intersected with it is summed edge by edge as signed triangles from the disk centre, each edge
//! split where it crosses the circle: the parts inside contribute their triangle, the parts outside
//! the circular sector between their end rays. Exact, for any position of the quadrilateral (the
//! centre inside or outside it). Hand-written: no crate computes ellipse-polygon overlap moments.

use nalgebra::{Matrix2, Vector2, Vector3};

use crate::forces::ellipsoid::{tangent_basis, ContactPlane, Penetration, PosedEllipsoid};

/// Smallest clipped area, as a fraction of the unit disk's, that counts as contact.
const MIN_DISK_AREA: f64 = 1e-9;

/// Area and first moment `(integral of z dA)` of the unit disk intersected with the polygon
/// `poly` (vertices in order, either orientation; convex or not, simple). Area >= 0.
pub fn disk_polygon_overlap(poly: &[Vector2<f64>]) -> (f64, Vector2<f64>) {
    let cross = |p: &Vector2<f64>, q: &Vector2<f64>| p.x * q.y - p.y * q.x;
    let (mut area, mut moment) = (0.0, Vector2::zeros());
    for (k, p) in poly.iter().enumerate() {
        let q = &poly[(k + 1) % poly.len()];
        let d = q - p;
        let (a, b, c) = (d.dot(&d), p.dot(&d), p.dot(p) - 1.0);
        // the edge's crossings with the circle, at parameters in (0, 1)
        let mut ts = [0.0, 1.0, 1.0, 1.0];
        let mut n = 1;
        let disc = b * b - a * c;
        if a > 0.0 && disc > 0.0 {
            for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                if t > 0.0 && t < 1.0 {
                    ts[n] = t;
                    n += 1;
                }
            }
        }
        ts[n] = 1.0;
        for w in ts[..=n].windows(2) {
            let (u, v) = (p + d * w[0], p + d * w[1]);
            let mid = p + d * (0.5 * (w[0] + w[1]));
            if mid.norm_squared() <= 1.0 {
                let tri = 0.5 * cross(&u, &v);
                area += tri;
                moment += (u + v) * (tri / 3.0);
            } else {
                // the sector between the rays through u and v: area dt / 2, first moment
                // (sin t2 - sin t1, cos t1 - cos t2) / 3 from the rays' unit vectors
                let dt = cross(&u, &v).atan2(u.dot(&v));
                let (uh, vh) = (u / u.norm(), v / v.norm());
                area += 0.5 * dt;
                moment += Vector2::new(vh.y - uh.y, uh.x - vh.x) / 3.0;
            }
        }
    }
    if area < 0.0 {
        (-area, -moment)
    } else {
        (area, moment)
    }
}

/// The section's contact with `plane` as ATB's edge-tested contact (see the module documentation):
/// `None` when the ellipsoid does not cross the plane or its section lies wholly outside the
/// parallelogram. `deepest` is the surface point below the centroid (the material point whose
/// approach rate is the penetration rate), `point` the point of force application for `rho` in
/// `[0, 1]` (clamped).
pub fn plane_ellipsoid_section(plane: &ContactPlane, ell: &PosedEllipsoid, rho: f64) -> Option<Penetration> {
    let n = plane.normal.into_inner();
    let height = plane.height(&ell.centre);
    if !(ell.extent(&n) - height > 0.0) {
        return None;
    }
    let m = ell.form();
    // plane coordinates y about the foot o of the centre: x = o + t1 y1 + t2 y2
    let (t1, t2) = tangent_basis(&n);
    let o = ell.centre - n * height;
    let (mt1, mt2, mn) = (m * t1, m * t2, m * n);
    let q = Matrix2::new(t1.dot(&mt1), t1.dot(&mt2), t2.dot(&mt1), t2.dot(&mt2));
    let g = Vector2::new(t1.dot(&mn), t2.dot(&mn));
    let q_inv = q.try_inverse()?;
    // (x - c)^T M (x - c) <= 1 on the plane: (y - y0)^T Q (y - y0) <= r2
    let y0 = q_inv * g * height;
    let r2 = 1.0 - height * height * (n.dot(&mn) - g.dot(&(q_inv * g)));
    if !(r2 > 0.0) {
        return None;
    }
    // z = L^T (y - y0) / sqrt(r2) maps the section onto the unit disk (Q = L L^T)
    let l = (q / r2).cholesky()?.l();
    let lt = l.transpose();
    let to_disk = |x: &Vector3<f64>| lt * (Vector2::new(t1.dot(&(x - o)), t2.dot(&(x - o))) - y0);
    let lt_inv = lt.try_inverse()?;
    let centroid_disk = match &plane.extent {
        None => Vector2::zeros(),
        Some(e) => {
            // the section's extent in the parallelogram's edge coordinates (alpha along edge_a, beta
            // along edge_b, each 0..1 inside): centre +- the half-width |L^-1 T^T dual|
            let centre = o + t1 * y0.x + t2 * y0.y;
            let strip = |dual: &Vector3<f64>| {
                (
                    dual.dot(&(centre - e.corner)),
                    (lt_inv.transpose() * Vector2::new(t1.dot(dual), t2.dot(dual))).norm(),
                )
            };
            let ((ca, ra), (cb, rb)) = (strip(&e.dual_a), strip(&e.dual_b));
            if ca + ra < 0.0 || ca - ra > 1.0 || cb + rb < 0.0 || cb - rb > 1.0 {
                return None; // wholly outside one edge strip: no overlap
            }
            if ca - ra >= 0.0 && ca + ra <= 1.0 && cb - rb >= 0.0 && cb + rb <= 1.0 {
                Vector2::zeros() // wholly inside: the section's centre
            } else {
                let corners =
                    [e.corner, e.corner + e.edge_a, e.corner + e.edge_a + e.edge_b, e.corner + e.edge_b];
                let (a, mz) = disk_polygon_overlap(&corners.map(|x| to_disk(&x)));
                // below MIN_DISK_AREA the sum of signed sectors is round-off (a section wholly outside
                // sums to zero, not exactly): no contact, and no centroid from noise
                if !(a > MIN_DISK_AREA) {
                    return None;
                }
                mz / a
            }
        }
    };
    let yc = y0 + lt_inv * centroid_disk;
    let xc = o + t1 * yc.x + t2 * yc.y;
    // depth below x_c: (x_c - s n - c)^T M (x_c - s n - c) = 1, the positive root
    let w = xc - ell.centre;
    let (a2, b2, c2) = (n.dot(&mn), n.dot(&(m * w)), w.dot(&(m * w)) - 1.0);
    let depth = (b2 + (b2 * b2 - a2 * c2).max(0.0).sqrt()) / a2;
    if !(depth > 0.0) {
        return None;
    }
    let point = xc - n * ((1.0 - rho.clamp(0.0, 1.0)) * depth);
    Some(Penetration { depth, normal: plane.normal, deepest: xc - n * depth, point })
}
