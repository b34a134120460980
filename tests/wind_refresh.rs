//! The wind grid's geometry held between refreshes (issue 22, acceptance 5): tolerance 0 is
//! `grid_load` bit for bit at every step of a moving configuration; with a tolerance, a held geometry
//! applies this step's pressure and carries its centre of pressure with the ellipsoid, and a shift
//! past the tolerance refreshes it; at 1 mm the default run keeps acceptance 4's C.G. and belt bounds
//! against the every-step wind.

use egress::forces::ellipsoid::{ContactPlane, PosedEllipsoid};
use egress::forces::wind::{grid_geometry, grid_load, WindLoad};
use egress::forces::wind_refresh::{held_grid_load, HeldGrid};
use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};

type Rng8 = rand_chacha::ChaCha8Rng;

fn unit(rng: &mut Rng8) -> Vector3<f64> {
    Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0f64))
}

fn bits(l: &WindLoad) -> Vec<u64> {
    l.force.iter().chain(l.moment.iter()).chain([l.area].iter()).map(|v| v.to_bits()).collect()
}

/// An ellipsoid moved by `d` [m] and turned by the scaled axis `w` [rad].
fn moved(e: &PosedEllipsoid, d: Vector3<f64>, w: Vector3<f64>) -> PosedEllipsoid {
    PosedEllipsoid::new(e.centre + d, UnitQuaternion::from_scaled_axis(w) * e.rotation, e.semi_axes).unwrap()
}

#[test]
fn tolerance_zero_is_grid_load_bit_for_bit_along_a_moving_path() {
    let mut rng = Rng8::seed_from_u64(22);
    let (mut loaded, mut partial, mut shaded) = (0, 0, 0);
    for path in 0..40 {
        let ell = |rng: &mut Rng8, c: Vector3<f64>| {
            let axes =
                Vector3::new(rng.gen_range(0.03..0.2), rng.gen_range(0.03..0.2), rng.gen_range(0.03..0.2));
            PosedEllipsoid::new(c, UnitQuaternion::from_scaled_axis(unit(rng) * 3.0), axes).unwrap()
        };
        let c = unit(&mut rng) * 0.5;
        let mut e = ell(&mut rng, c);
        let n_blockers = rng.gen_range(0..5);
        let mut blockers = Vec::new();
        for _ in 0..n_blockers {
            let at = c + unit(&mut rng) * 0.3;
            blockers.push(ell(&mut rng, at));
        }
        let mut plane_point = c + unit(&mut rng) * 0.15;
        let normal = unit(&mut rng).normalize();
        let mut p = unit(&mut rng).normalize() * 30e3;
        let mut held: Option<HeldGrid> = None;
        for step in 0..60 {
            // every part of the configuration moves a little each step, as in a run
            e = moved(&e, unit(&mut rng) * 2e-3, unit(&mut rng) * 0.02);
            for b in &mut blockers {
                *b = moved(b, unit(&mut rng) * 2e-3, unit(&mut rng) * 0.02);
            }
            plane_point += unit(&mut rng) * 2e-3;
            p += unit(&mut rng) * 300.0;
            let plane = ContactPlane::infinite(plane_point, normal).unwrap();
            let cg = e.centre + Vector3::new(0.01, -0.02, 0.03);
            let exact = grid_load(&e, &cg, &plane, &p, &blockers);
            let got = held_grid_load(&mut held, 0.0, &e, &cg, &plane, &p, &blockers);
            assert_eq!(bits(&got), bits(&exact), "path {path} step {step}: {got:?} vs {exact:?}");
            let free = grid_load(
                &e,
                &cg,
                &ContactPlane::infinite(c + Vector3::z() * 10.0, Vector3::z()).unwrap(),
                &p,
                &[],
            );
            let unblocked = grid_load(&e, &cg, &plane, &p, &[]);
            loaded += usize::from(exact.area > 0.0);
            partial += usize::from(unblocked.area > 0.0 && unblocked.area < free.area);
            shaded += usize::from(exact.area < unblocked.area);
        }
    }
    // the paths exercised loaded, partly exposed and shaded grids
    assert!(
        loaded > 1000 && partial > 200 && shaded > 100,
        "loaded {loaded}, partial {partial}, shaded {shaded}"
    );
}

#[test]
fn a_held_geometry_applies_this_steps_pressure_and_a_shift_past_the_tolerance_refreshes_it() {
    let tol = 1e-3;
    let open_sky = ContactPlane::infinite(Vector3::new(0.0, 0.0, 10.0), Vector3::z()).unwrap();
    let e = PosedEllipsoid::new(
        Vector3::new(0.0, 0.0, 0.0),
        UnitQuaternion::from_scaled_axis(Vector3::new(0.2, -0.1, 0.3)),
        Vector3::new(0.12, 0.08, 0.1),
    )
    .unwrap();
    let blocker = PosedEllipsoid::new(
        Vector3::new(-0.15, 0.05, 0.0),
        UnitQuaternion::identity(),
        Vector3::repeat(0.07),
    )
    .unwrap();
    let cg = Vector3::new(0.01, 0.0, -0.02);
    let p = Vector3::new(30e3, 2e3, -1e3);
    let mut held = None;
    // the first call refreshes: grid_load's result
    let first = held_grid_load(&mut held, tol, &e, &cg, &open_sky, &p, &[blocker]);
    assert_eq!(bits(&first), bits(&grid_load(&e, &cg, &open_sky, &p, &[blocker])));
    assert!(first.area > 0.0 && first.area < grid_load(&e, &cg, &open_sky, &p, &[]).area, "partly shaded");
    // everything translated together by 0.3 m (no shift relative to the ellipsoid), pressure doubled
    // in the same direction: the held cells carry twice the force and moment, exactly
    let d = Vector3::new(0.3, -0.1, 0.2);
    let (e2, b2, cg2) = (moved(&e, d, Vector3::zeros()), moved(&blocker, d, Vector3::zeros()), cg + d);
    let held_load = held_grid_load(&mut held, tol, &e2, &cg2, &open_sky, &(p * 2.0), &[b2]);
    assert_eq!(held_load.area.to_bits(), first.area.to_bits());
    assert_eq!(held_load.force, first.force * 2.0);
    assert!((held_load.moment - first.moment * 2.0).norm() <= 1e-12 * first.moment.norm());
    // the blocker moved by 2 mm relative to the ellipsoid (past the tolerance): refreshed
    let b3 = moved(&b2, Vector3::new(0.0, 0.002, 0.0), Vector3::zeros());
    let refreshed = held_grid_load(&mut held, tol, &e2, &cg2, &open_sky, &(p * 2.0), &[b3]);
    assert_eq!(bits(&refreshed), bits(&grid_load(&e2, &cg2, &open_sky, &(p * 2.0), &[b3])));
    // the ellipsoid turned by 0.5 mrad about its centre (0.06 mm at its largest semi-axis, inside
    // the tolerance) with the wind direction unchanged: held, the centre of pressure turned with it
    let w = Vector3::new(0.0, 0.0, 5e-4);
    let (e4, b4) = (moved(&e2, Vector3::zeros(), w), b3);
    let cg4 = e4.centre + UnitQuaternion::from_scaled_axis(w) * (cg2 - e2.centre);
    let turned = held_grid_load(&mut held, tol, &e4, &cg4, &open_sky, &(p * 2.0), &[b4]);
    assert_eq!(turned.area.to_bits(), refreshed.area.to_bits());
    let g = grid_geometry(&e2, &cg2, &open_sky, &(p * 2.0), &[b3]).unwrap();
    let expected = (UnitQuaternion::from_scaled_axis(w) * g.arm).cross(&(p * 2.0 * g.cell_area));
    assert!((turned.moment - expected).norm() <= 1e-12 * expected.norm(), "{} vs {expected}", turned.moment);
    assert!((turned.moment - refreshed.moment).norm() > 1e-6 * refreshed.moment.norm(), "the arm turned");
    assert_eq!(turned.force, refreshed.force);
    // a wind turned by 0.1 rad shifts the rays by more than the tolerance: refreshed
    let p5 = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 0.1)) * (p * 2.0);
    let turned_wind = held_grid_load(&mut held, tol, &e4, &cg4, &open_sky, &p5, &[b4]);
    assert_eq!(bits(&turned_wind), bits(&grid_load(&e4, &cg4, &open_sky, &p5, &[b4])));
}

#[test]
fn a_1_mm_tolerance_keeps_the_default_runs_cg_path_within_its_bound_and_the_belts_within_5_percent() {
    // issue 22, acceptance 4's bounds, against the every-step wind at the same step (measured:
    // C.G. path 0.035 % of its 69 mm excursion, belt peaks 0.04 %; validation/benchmarks.md)
    use egress::outputs::simulate::simulate;
    use egress::spec::scenario::ScenarioSpec;
    let exact_spec = ScenarioSpec::default_for("gebod-50m", "aces2");
    let mut held_spec = exact_spec.clone();
    held_spec.set("wind_refresh_m=0.001").unwrap();
    let (exact, held) = (simulate(&exact_spec, "exact").unwrap(), simulate(&held_spec, "held").unwrap());
    let (a, b) = (&exact.record, &held.record);
    assert_eq!(a.time_s, b.time_s);
    let excursion = a.cg_m.iter().map(|c| (c - a.cg_m[0]).norm()).fold(0.0, f64::max);
    let deviation = a.cg_m.iter().zip(&b.cg_m).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
    assert!(excursion > 0.03, "the C.G. moves: {excursion} m");
    assert!(deviation > 0.0, "the held geometry was used");
    assert!(deviation <= 0.005 * excursion, "C.G. path off by {deviation} m of {excursion} m");
    for (ta, tb) in a.belt_tension_n.iter().zip(&b.belt_tension_n) {
        let (pa, pb) =
            (ta.iter().fold(0.0, |m: f64, t| m.max(*t)), tb.iter().fold(0.0, |m: f64, t| m.max(*t)));
        assert!(pa > 100.0, "the belt is loaded: {pa} N");
        assert!((pb - pa).abs() <= 0.05 * pa, "belt peak {pb} N vs {pa} N");
    }
}
