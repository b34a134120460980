//! ATB's edge-tested plane contact (the plane's section of the ellipsoid clipped to the plane's
//! parallelogram) against closed forms: the unit disk cut by polygons, a sphere over an edge, a
//! tilted ellipsoid's section centre and depth.

use egress::forces::ellipsoid::{ContactPlane, PosedEllipsoid};
use egress::forces::section::{disk_polygon_overlap, plane_ellipsoid_section};
use nalgebra::{UnitQuaternion, Vector2, Vector3};
use std::f64::consts::PI;

fn v2(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

/// A square of half-width `w` centred at `c`, counter-clockwise.
fn square(c: Vector2<f64>, w: f64) -> Vec<Vector2<f64>> {
    vec![c + v2(-w, -w), c + v2(w, -w), c + v2(w, w), c + v2(-w, w)]
}

#[test]
fn disk_cut_by_polygons_matches_the_closed_forms() {
    // the disk inside a large square: pi, centroid 0
    let (a, m) = disk_polygon_overlap(&square(v2(0.3, -0.2), 5.0));
    assert!((a - PI).abs() < 1e-12 && m.norm() < 1e-12, "{a} {m}");
    // a small square inside the disk: its own area and moment; clockwise gives the same
    let sq = square(v2(0.2, 0.1), 0.3);
    let (a, m) = disk_polygon_overlap(&sq);
    assert!((a - 0.36).abs() < 1e-12 && (m - v2(0.2, 0.1) * 0.36).norm() < 1e-12);
    let rev: Vec<_> = sq.iter().rev().cloned().collect();
    let (a2, m2) = disk_polygon_overlap(&rev);
    assert!((a2 - a).abs() < 1e-15 && (m2 - m).norm() < 1e-15);
    // a half-plane x >= d (a square reaching far right, left edge at x = d): the circular segment,
    // area acos(d) - d sqrt(1 - d^2), centroid 2 (1 - d^2)^(3/2) / (3 A)
    for d in [-0.7, -0.2, 0.0, 0.35, 0.9] {
        let poly = vec![v2(d, -3.0), v2(d + 6.0, -3.0), v2(d + 6.0, 3.0), v2(d, 3.0)];
        let (a, m) = disk_polygon_overlap(&poly);
        let area = d.acos() - d * (1.0 - d * d).sqrt();
        let xbar = 2.0 * (1.0 - d * d).powf(1.5) / (3.0 * area);
        assert!((a - area).abs() < 1e-12, "d {d}: area {a} vs {area}");
        assert!((m.x / a - xbar).abs() < 1e-12 && m.y.abs() < 1e-12, "d {d}: centroid {} vs {xbar}", m.x / a);
    }
    // a quadrant (corner at the centre): pi/4, centroid (4/(3 pi), 4/(3 pi))
    let (a, m) = disk_polygon_overlap(&[v2(0.0, 0.0), v2(2.0, 0.0), v2(2.0, 2.0), v2(0.0, 2.0)]);
    assert!((a - PI / 4.0).abs() < 1e-12 && (m / a - v2(1.0, 1.0) * (4.0 / (3.0 * PI))).norm() < 1e-12);
    // wholly outside
    assert_eq!(disk_polygon_overlap(&square(v2(3.0, 0.0), 0.5)).0, 0.0);
}

#[test]
fn sphere_over_a_plane_edge_loads_the_clipped_half_section() {
    // plane z = 0, outward normal +z; the sphere (radius R) is centred at height hc above it. Section:
    // radius a = sqrt(R^2 - hc^2) about the origin. The parallelogram is x in [xe, 1], y in [-1, 1].
    let (r, hc) = (0.1f64, 0.06);
    let a = (r * r - hc * hc).sqrt();
    let s = PosedEllipsoid::new(Vector3::new(0.0, 0.0, hc), UnitQuaternion::identity(), Vector3::repeat(r))
        .unwrap();
    for xe in [-0.2, -0.05, 0.0, 0.03, 0.079] {
        let plane = ContactPlane::parallelogram(
            Vector3::new(xe, -1.0, 0.0),
            Vector3::new(1.0, -1.0, 0.0),
            Vector3::new(xe, 1.0, 0.0),
        )
        .unwrap();
        let plane = if plane.normal.z > 0.0 {
            plane
        } else {
            ContactPlane::parallelogram(
                Vector3::new(xe, -1.0, 0.0),
                Vector3::new(xe, 1.0, 0.0),
                Vector3::new(1.0, -1.0, 0.0),
            )
            .unwrap()
        };
        assert!(plane.normal.z > 0.99);
        let pen = plane_ellipsoid_section(&plane, &s, 1.0).expect("contact");
        let d = (xe / a).max(-1.0);
        let seg = d.acos() - d * (1.0 - d * d).sqrt();
        let xbar = a * 2.0 * (1.0 - d * d).powf(1.5) / (3.0 * seg);
        assert!(
            (pen.point - Vector3::new(xbar, 0.0, 0.0)).norm() < 1e-12,
            "xe {xe}: point {} vs x {xbar}",
            pen.point
        );
        // depth of the sphere's surface below the centroid
        let depth = (r * r - xbar * xbar).sqrt() - hc;
        assert!((pen.depth - depth).abs() < 1e-12, "xe {xe}: depth {} vs {depth}", pen.depth);
        assert!((pen.deepest - Vector3::new(xbar, 0.0, -depth)).norm() < 1e-12);
        // rho = 0: the force on the surface below the centroid
        let pen0 = plane_ellipsoid_section(&plane, &s, 0.0).unwrap();
        assert!((pen0.point - pen.deepest).norm() < 1e-12);
    }
    // the edge beyond the section: no contact
    let plane = ContactPlane::parallelogram(
        Vector3::new(0.09, 1.0, 0.0),
        Vector3::new(1.0, 1.0, 0.0),
        Vector3::new(0.09, -1.0, 0.0),
    )
    .unwrap();
    let plane = if plane.normal.z > 0.0 {
        plane
    } else {
        ContactPlane::parallelogram(
            Vector3::new(0.09, -1.0, 0.0),
            Vector3::new(1.0, -1.0, 0.0),
            Vector3::new(0.09, 1.0, 0.0),
        )
        .unwrap()
    };
    assert!(plane_ellipsoid_section(&plane, &s, 1.0).is_none());
    // not crossing the plane: no contact
    let high =
        PosedEllipsoid::new(Vector3::new(0.0, 0.0, 0.2), UnitQuaternion::identity(), Vector3::repeat(r))
            .unwrap();
    assert!(plane_ellipsoid_section(
        &ContactPlane::infinite(Vector3::zeros(), Vector3::z()).unwrap(),
        &high,
        1.0
    )
    .is_none());
}

#[test]
fn tilted_ellipsoid_reads_the_depth_below_its_section_centre() {
    // The section's centre is where M (x - c) is parallel to n: x0 = c - h M^-1 n / (n^T M^-1 n)
    // (h the centre's height), independent of how the section is parametrised.
    let rot = UnitQuaternion::from_euler_angles(0.4, -0.7, 0.25);
    let axes = Vector3::new(0.2, 0.08, 0.12);
    let c = Vector3::new(0.01, -0.02, 0.07);
    let e = PosedEllipsoid::new(c, rot, axes).unwrap();
    let plane = ContactPlane::infinite(Vector3::zeros(), Vector3::z()).unwrap();
    let n = Vector3::z();
    let r = rot.to_rotation_matrix();
    let minv =
        r.matrix() * nalgebra::Matrix3::from_diagonal(&axes.component_mul(&axes)) * r.matrix().transpose();
    let h = c.z;
    let x0 = c - minv * n * (h / n.dot(&(minv * n)));
    assert!(x0.z.abs() < 1e-15);
    let pen = plane_ellipsoid_section(&plane, &e, 1.0).unwrap();
    assert!((pen.point - x0).norm() < 1e-12, "{} vs {x0}", pen.point);
    // the surface below x0 by bisection on the ellipsoid's implicit function
    let inside = |z: f64| {
        let w = r.inverse() * (Vector3::new(x0.x, x0.y, z) - c);
        (w.component_div(&axes)).norm_squared() <= 1.0
    };
    let (mut lo, mut hi) = (0.0, -1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if inside(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!((pen.depth + lo).abs() < 1e-12, "depth {} vs {}", pen.depth, -lo);
    // less than the deepest point's penetration (the support along -n minus the height)
    let deepest = (minv * n).dot(&n).sqrt() - h;
    assert!(pen.depth < deepest - 1e-4, "{} vs deepest {deepest}", pen.depth);
}

#[test]
fn section_contact_is_continuous_as_the_ellipsoid_slides_off_an_edge() {
    // A tilted ellipsoid slides in x across the edge x = 0 of the half-plane x <= 0 (as the GEBOD
    // forearms slide on the side-seat planes): the depth falls smoothly to zero, with no jump.
    let e0 = PosedEllipsoid::new(
        Vector3::zeros(),
        UnitQuaternion::from_euler_angles(0.2, 0.5, -0.3),
        Vector3::new(0.15, 0.05, 0.05),
    )
    .unwrap();
    let plane = ContactPlane::parallelogram(
        Vector3::new(0.0, 1.0, 0.03),
        Vector3::new(0.0, -1.0, 0.03),
        Vector3::new(-1.0, 1.0, 0.03),
    )
    .unwrap();
    let plane = if plane.normal.z > 0.0 {
        plane
    } else {
        ContactPlane::parallelogram(
            Vector3::new(0.0, 1.0, 0.03),
            Vector3::new(-1.0, 1.0, 0.03),
            Vector3::new(0.0, -1.0, 0.03),
        )
        .unwrap()
    };
    let mut last: Option<f64> = None;
    let mut max_jump: f64 = 0.0;
    let step = 1e-4;
    for k in -2500..2500 {
        let e = PosedEllipsoid { centre: Vector3::new(k as f64 * step, 0.0, 0.0), ..e0 };
        let d = plane_ellipsoid_section(&plane, &e, 1.0).map_or(0.0, |p| p.depth);
        if let Some(l) = last {
            max_jump = max_jump.max((d - l).abs());
        }
        last = Some(d);
    }
    // the depth's slope is bounded by its geometry (a few x the centroid's speed): jumps of the
    // step's order, never the full depth
    let full = plane_ellipsoid_section(
        &ContactPlane::infinite(Vector3::new(0.0, 0.0, 0.03), Vector3::z()).unwrap(),
        &e0,
        1.0,
    )
    .unwrap()
    .depth;
    assert!(max_jump < 0.05 * full, "jump {max_jump} vs depth {full}");
    assert_eq!(last, Some(0.0));
}
