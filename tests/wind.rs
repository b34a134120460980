//! Windblast geometry against closed forms (issue 8, acceptance item 1): ATB's velocity pressure law,
//! the grid method's cell rule on a sphere (whole and cut by a plane), the entire-area method on a
//! sphere and on a partly exposed ellipsoid, blocking.

use egress::forces::ellipsoid::{ContactPlane, PosedEllipsoid};
use egress::forces::wind::{area_load, grid_load, velocity_pressure_ground, GRID_SHRINK, GRID_STEPS};
use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// A plane far "below" everything (normal +z, point at z = +10 m): every body at z < 10 is exposed.
fn open_sky() -> ContactPlane {
    ContactPlane::infinite(Vector3::new(0.0, 0.0, 10.0), Vector3::z()).unwrap()
}

fn sphere(c: Vector3<f64>, r: f64) -> PosedEllipsoid {
    PosedEllipsoid::new(c, UnitQuaternion::identity(), Vector3::repeat(r)).unwrap()
}

/// Number of grid points `(i, j)` whose ray hits a circle of unit radius, optionally only those with
/// `keep(i, j)`: the grid rule's cell count, computed from the lattice alone (no rays).
fn lattice_count(keep: impl Fn(f64, f64) -> bool) -> usize {
    let h = GRID_SHRINK / GRID_STEPS as f64;
    let mut n = 0;
    for i in -GRID_STEPS..=GRID_STEPS {
        for j in -GRID_STEPS..=GRID_STEPS {
            let (x, y) = (h * i as f64, h * j as f64);
            if x * x + y * y <= 1.0 && keep(x, y) {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn velocity_law_is_per_component_and_equals_half_rho_v_squared_on_an_axis() {
    // ATB's E.6 velocity law with the ACES II deck's gas: gamma 1.4, c 13404 in/s, p 14.696 psi.
    let rho = 1.4 * 14.696 * 4.4482216152605 / (0.0254 * 0.0254) / (13404.0 * 0.0254f64).powi(2);
    assert!(rel(rho, 1.2238) < 1e-4, "rho {rho}");
    let v = 8857.1 * 0.0254;
    let p = velocity_pressure_ground(&Vector3::new(v, 0.0, 0.0), rho, 1.0);
    assert!(rel(-p.x, 0.5 * rho * v * v) < 1e-15 && p.y == 0.0 && p.z == 0.0);
    // 437 kt: q = 30.97 kPa
    assert!(rel(-p.x, 30.97e3) < 1e-3, "q {}", -p.x);
    // per component, opposing each component's sign; Cd scales it
    let p2 = velocity_pressure_ground(&Vector3::new(3.0, -4.0, 0.0), 2.0, 0.5);
    assert!(rel(p2.x, -0.5 * 0.5 * 2.0 * 9.0) < 1e-15 && rel(p2.y, 0.5 * 0.5 * 2.0 * 16.0) < 1e-15);
}

#[test]
fn grid_on_a_whole_sphere_counts_the_lattice_inside_its_silhouette() {
    let (r, p) = (0.1, Vector3::new(-30e3, 0.0, 0.0));
    let c = Vector3::new(0.3, -0.2, 0.5);
    let load = grid_load(&sphere(c, r), &c, &open_sky(), &p, &[]);
    let n = lattice_count(|_, _| true);
    assert_eq!(n, 317);
    let area = n as f64 * r * r / (GRID_STEPS * GRID_STEPS) as f64;
    assert!(rel(load.area, area) < 1e-12, "{} vs {area}", load.area);
    assert!((load.force - p * area).norm() <= 1e-9 * (p * area).norm());
    // symmetric cells: no moment about the centre
    assert!(load.moment.norm() <= 1e-9 * p.norm() * area * r);
    // grid area is within 1 % of the silhouette's pi r^2 (317/100 vs pi)
    assert!(rel(load.area, PI * r * r) < 0.01);
}

#[test]
fn grid_on_a_sphere_cut_by_a_plane_along_the_wind_loads_the_exposed_cells_only() {
    // wind along -x; plane z = z0 with normal +z: the exposed side is z <= z0. A ray along x keeps its z,
    // so a cell is exposed iff its grid point's z is <= z0 (its windward point has the same z).
    let (r, c) = (0.1, Vector3::zeros());
    let p = Vector3::new(-30e3, 0.0, 0.0);
    for z0 in [-0.095, -0.05, -0.013, 0.0, 0.031, 0.07] {
        let plane = ContactPlane::infinite(Vector3::new(0.0, 0.0, z0), Vector3::z()).unwrap();
        let load = grid_load(&sphere(c, r), &c, &plane, &p, &[]);
        // a sphere's silhouette axes can be any orthonormal pair, so the cell count is checked
        // against the exact exposed silhouette area within the grid's resolution (and exactly below
        // for an ellipsoid, whose silhouette axes are fixed)
        let n = (load.area / (r * r / 100.0)).round() as usize;
        assert!(rel(load.area, n as f64 * r * r / 100.0) < 1e-12);
        // exact circular-segment area of the exposed part of the silhouette, z <= z0
        let u = (z0 / r).clamp(-1.0, 1.0);
        let segment = r * r * (u * (1.0 - u * u).sqrt() + u.asin() + PI / 2.0);
        assert!(
            (load.area - segment).abs() <= 0.04 * PI * r * r,
            "z0 {z0}: grid {} vs segment {segment}",
            load.area
        );
        assert!((load.force - p * load.area).norm() <= 1e-9 * p.norm() * load.area.max(1e-12));
    }
    // aligned lattice: an ellipsoid with axes along x, y, z gives silhouette axes along y and z (up to
    // sign and order), so the count is exactly the lattice points with r * (coordinate) <= z0.
    let e = PosedEllipsoid::new(c, UnitQuaternion::identity(), Vector3::new(0.2, 0.1, 0.15)).unwrap();
    let z0 = 0.04;
    let plane = ContactPlane::infinite(Vector3::new(0.0, 0.0, z0), Vector3::z()).unwrap();
    let load = grid_load(&e, &c, &plane, &p, &[]);
    let n = lattice_count(|x, _| 0.15 * x <= z0 + 1e-15);
    let n_alt = lattice_count(|_, y| 0.15 * y <= z0 + 1e-15);
    assert_eq!(n, n_alt);
    let expect = n as f64 * 0.1 * 0.15 / 100.0;
    assert!(rel(load.area, expect) < 1e-12, "{} vs {expect}", load.area);
}

#[test]
fn a_wholly_sheltered_ellipsoid_gets_no_wind() {
    let plane = ContactPlane::infinite(Vector3::new(0.0, 0.0, -0.2), Vector3::z()).unwrap();
    let s = sphere(Vector3::zeros(), 0.1);
    let p = Vector3::new(-30e3, 0.0, 0.0);
    assert_eq!(grid_load(&s, &Vector3::zeros(), &plane, &p, &[]).area, 0.0);
    assert_eq!(area_load(&s, &Vector3::zeros(), &plane, &p).area, 0.0);
    assert_eq!(grid_load(&s, &Vector3::zeros(), &open_sky(), &Vector3::zeros(), &[]).area, 0.0);
}

#[test]
fn a_blocker_upstream_shades_and_one_downstream_does_not() {
    let p = Vector3::new(-30e3, 0.0, 0.0); // wind blows toward -x: upstream is +x
    let s = sphere(Vector3::zeros(), 0.1);
    let big_up = sphere(Vector3::new(0.5, 0.0, 0.0), 0.2);
    let big_down = sphere(Vector3::new(-0.5, 0.0, 0.0), 0.2);
    assert_eq!(grid_load(&s, &Vector3::zeros(), &open_sky(), &p, &[big_up]).area, 0.0);
    let free = grid_load(&s, &Vector3::zeros(), &open_sky(), &p, &[]);
    let shaded_down = grid_load(&s, &Vector3::zeros(), &open_sky(), &p, &[big_down]);
    assert_eq!(free.area, shaded_down.area);
    // partly shaded: an equal sphere upstream, offset sideways by one radius
    let wall = sphere(Vector3::new(0.5, 0.1, 0.0), 0.1);
    let half = grid_load(&s, &Vector3::zeros(), &open_sky(), &p, &[wall]);
    assert!(half.area < free.area && half.area > 0.0);
}

#[test]
fn entire_area_method_on_a_sphere_and_on_a_cut_ellipsoid_matches_the_closed_form() {
    let p = Vector3::new(0.0, 0.0, 20e3); // wind toward +z: it meets the exposed side (low z) first
    let r = 0.12;
    let c = Vector3::new(0.1, 0.2, 0.3);
    let whole = area_load(&sphere(c, r), &c, &open_sky(), &p);
    assert!(
        rel(whole.area, PI * r * r) < 1e-12
            && (whole.force - p * PI * r * r).norm() < 1e-9 * p.norm() * PI * r * r
    );
    assert!(whole.moment.norm() < 1e-9);
    // Axis-aligned ellipsoid (a, b, c), wind along its c axis, plane normal to the wind, the
    // centre at depth d on the sheltered side: the exposed cap projects onto its section at the
    // plane, an ellipse of area pi a b (1 - d^2 / c^2), centred on the axis at the plane.
    let (a, b, cz) = (0.1, 0.07, 0.2);
    let e = PosedEllipsoid::new(c, UnitQuaternion::identity(), Vector3::new(a, b, cz)).unwrap();
    for d in [0.0, 0.05, 0.13, 0.19] {
        // exposed side is opposite the normal: normal +z, plane at z = c.z - d (the centre lies d on the +z side)
        let plane = ContactPlane::infinite(c - Vector3::new(0.0, 0.0, d), Vector3::z()).unwrap();
        let cg = c + Vector3::new(0.01, -0.02, 0.0);
        let load = area_load(&e, &cg, &plane, &p);
        let area = PI * a * b * (1.0 - d * d / (cz * cz));
        assert!(rel(load.area, area) < 1e-9, "d {d}: {} vs {area}", load.area);
        assert!((load.force - p * area).norm() <= 1e-9 * p.norm() * area);
        let at = c - Vector3::new(0.0, 0.0, d);
        let moment = (at - cg).cross(&(p * area));
        assert!(
            (load.moment - moment).norm() <= 1e-9 * moment.norm().max(1e-9),
            "{:?} vs {moment:?}",
            load.moment
        );
    }
}

/// The grid rule cell by cell, written independently of `grid_load`: the silhouette from the
/// shadow's shape matrix `P R A^2 R^T P` (not the quadratic form's Schur complement), every ray
/// solved in the ellipsoid's own axes, each cell's force applied at its windward point. The
/// lattice is symmetric under sign flips and swaps of its axes, so any orthogonal pair of
/// silhouette semi-axes gives the same cells.
fn grid_load_cell_by_cell(
    e: &PosedEllipsoid,
    cg: &Vector3<f64>,
    plane: &ContactPlane,
    p: &Vector3<f64>,
    blockers: &[PosedEllipsoid],
) -> (usize, f64, Vector3<f64>, Vector3<f64>) {
    let e3 = p.normalize();
    let proj = nalgebra::Matrix3::identity() - e3 * e3.transpose();
    let r = e.rotation.to_rotation_matrix();
    let shape = proj
        * r.matrix()
        * nalgebra::Matrix3::from_diagonal(&e.semi_axes.component_mul(&e.semi_axes))
        * r.matrix().transpose()
        * proj;
    let eig = shape.symmetric_eigen();
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let u: Vec<Vector3<f64>> =
        order[..2].iter().map(|&k| eig.eigenvectors.column(k) * eig.eigenvalues[k].sqrt()).collect();
    // entry parameter of the ray q + s e3 into ellipsoid b, if it hits
    let entry = |b: &PosedEllipsoid, q: &Vector3<f64>| {
        let z0 = b.rotation.inverse_transform_vector(&(q - b.centre)).component_div(&b.semi_axes);
        let dz = b.rotation.inverse_transform_vector(&e3).component_div(&b.semi_axes);
        let (qa, qb, qc) = (dz.dot(&dz), z0.dot(&dz), z0.dot(&z0) - 1.0);
        let disc = qb * qb - qa * qc;
        (disc >= 0.0).then(|| (-qb - disc.sqrt()) / qa)
    };
    let h = GRID_SHRINK / GRID_STEPS as f64;
    let (mut n, mut arm_sum) = (0usize, Vector3::zeros());
    for i in -GRID_STEPS..=GRID_STEPS {
        for j in -GRID_STEPS..=GRID_STEPS {
            let q = e.centre + u[0] * (h * i as f64) + u[1] * (h * j as f64);
            let Some(s) = entry(e, &q) else { continue };
            let w = q + e3 * s;
            if plane.height(&w) > 0.0
                || blockers.iter().take(15).any(|b| entry(b, &q).is_some_and(|sb| sb < s))
            {
                continue;
            }
            n += 1;
            arm_sum += w - cg;
        }
    }
    let da = u[0].norm() * u[1].norm() / (GRID_STEPS * GRID_STEPS) as f64;
    let f_cell = p * da;
    (n, da, f_cell * n as f64, arm_sum.cross(&f_cell))
}

#[test]
fn grid_load_equals_the_cell_by_cell_rule_on_random_ellipsoids_planes_and_blockers() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
    let unit = |rng: &mut rand_chacha::ChaCha8Rng| {
        Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0f64))
    };
    let (mut partial, mut shaded, mut depth_tests) = (0, 0, 0);
    for case in 0..3000 {
        let ell = |rng: &mut rand_chacha::ChaCha8Rng, c: Vector3<f64>| {
            let axes =
                Vector3::new(rng.gen_range(0.03..0.2), rng.gen_range(0.03..0.2), rng.gen_range(0.03..0.2));
            let rot = UnitQuaternion::from_scaled_axis(Vector3::new(
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
            ));
            PosedEllipsoid::new(c, rot, axes).unwrap()
        };
        let c = unit(&mut rng) * 0.5;
        let e = ell(&mut rng, c);
        let cg = c + unit(&mut rng) * 0.05;
        let p = unit(&mut rng).normalize() * 30e3;
        let plane = if case % 3 == 0 {
            open_sky()
        } else {
            ContactPlane::infinite(c + unit(&mut rng) * 0.15, unit(&mut rng).normalize()).unwrap()
        };
        let nb = rng.gen_range(0..5);
        let blockers: Vec<PosedEllipsoid> = (0..nb)
            .map(|_| {
                let o = unit(&mut rng) * 0.3;
                ell(&mut rng, c + o)
            })
            .collect();
        let load = grid_load(&e, &cg, &plane, &p, &blockers);
        let (n, da, force, moment) = grid_load_cell_by_cell(&e, &cg, &plane, &p, &blockers);
        let free = grid_load_cell_by_cell(&e, &cg, &open_sky(), &p, &[]).0;
        let unblocked = grid_load_cell_by_cell(&e, &cg, &plane, &p, &[]).0;
        partial += usize::from(unblocked > 0 && unblocked < free);
        shaded += usize::from(n < unblocked);
        depth_tests += usize::from(n < unblocked && n > 0);
        assert_eq!((load.area / da).round() as usize, n, "case {case}: cells");
        assert!((load.area - n as f64 * da).abs() <= 1e-12 * da * n as f64, "case {case}: cell area");
        assert!(
            (load.force - force).norm() <= 1e-12 * force.norm().max(1e-9),
            "case {case}: force {} vs {force}",
            load.force
        );
        let scale = p.norm() * load.area * 0.5;
        assert!(
            (load.moment - moment).norm() <= 1e-9 * scale.max(1e-9),
            "case {case}: moment {} vs {moment}",
            load.moment
        );
    }
    // the cases exercised each branch: partial exposure, shading, partial shading
    assert!(
        partial > 500 && shaded > 300 && depth_tests > 200,
        "partial {partial}, shaded {shaded}, partly shaded {depth_tests}"
    );
}
