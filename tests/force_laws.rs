//! Force laws of the ATB-style occupant against hand-computed or closed-form values.
//!
//! Unit constants are written out here (not taken from `egress::units`) so that the conversions are
//! checked too: 1 in = 0.0254 m, 1 lbf = 0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N.

use egress::forces::belt::BeltLaw;
use egress::forces::contact::{ContactState, ForceLaw, Friction};
use egress::forces::ellipsoid::{
    ellipsoid_ellipsoid, ellipsoid_ellipsoid_from, plane_ellipsoid, ContactPlane, PosedEllipsoid,
};
use egress::forces::function::ForceFunction;
use egress::forces::joint::{AngularSpring, ElasticLaw, JointDamping, JointMotion, ResistanceLaw};
use egress::Error;
use nalgebra::{Unit, UnitQuaternion, Vector3};
use proptest::prelude::*;
use std::f64::consts::PI;

const IN: f64 = 0.0254;
const LBF: f64 = 4.4482216152605;
const LBF_IN: f64 = LBF * IN; // 0.1129848290276167 N m
const DEG: f64 = PI / 180.0;

fn close(actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "actual {actual:.12e}, expected {expected:.12e}, |diff| {:.3e} > {tol:.3e}",
        (actual - expected).abs()
    );
}

fn close_v(actual: &Vector3<f64>, expected: &Vector3<f64>, tol: f64) {
    assert!((actual - expected).norm() <= tol, "actual {actual:?}, expected {expected:?}");
}

fn is_invalid<T: std::fmt::Debug>(r: egress::Result<T>) -> bool {
    matches!(r, Err(Error::Invalid { .. }))
}

fn linear_law(k: f64, r: f64, g: f64) -> ForceLaw {
    ForceLaw::hysteretic(ForceFunction::table(&[(0.0, 0.0), (1.0, k)]).unwrap(), r, g).unwrap()
}

// ---------------------------------------------------------------------------------------------
// Functions

#[test]
fn function_forms_interpolate_hold_and_vanish_below_zero() {
    // "SEAT CUSHION" (ACES II): 0->0, 1->60, 2->200, 3->800, 4->2000 lb versus in.
    let cushion = ForceFunction::table(&[(0.0, 0.0), (1.0, 60.0), (2.0, 200.0), (3.0, 800.0), (4.0, 2000.0)])
        .unwrap()
        .rescaled(IN, LBF)
        .unwrap();
    close(cushion.of_deflection(2.5 * IN), 500.0 * LBF, 1e-9); // halfway between 200 and 800
    close(cushion.of_deflection(6.0 * IN), 2000.0 * LBF, 1e-9); // held at the last value
    assert_eq!(cushion.of_deflection(0.0), 0.0);
    assert_eq!(cushion.of_deflection(-0.01), 0.0);
    // Energy to 2 in: 0.5*60*1 + (60+200)/2*1 = 160 lbf in.
    close(cushion.energy(2.0 * IN), 160.0 * LBF_IN, 1e-9);

    // Polynomial: Hybrid III posterior pelvis -0.76 + 35.10 D + 40.04 D^2 - 12.49 D^3 (lb, in) to 1.96 in.
    let p = ForceFunction::polynomial([-0.76, 35.10, 40.04, -12.49, 0.0, 0.0], 0.0, 1.96).unwrap();
    close(p.of_deflection(1.0), -0.76 + 35.10 + 40.04 - 12.49, 1e-12); // 61.89 lb (ANTHROPOMETRY: 62)
    let at_end = -0.76 + 35.10 * 1.96 + 40.04 * 1.96f64.powi(2) - 12.49 * 1.96f64.powi(3);
    close(p.of_deflection(3.0), at_end, 1e-9); // held beyond 1.96 in
                                               // Energy to 1 in: -0.76 + 35.10/2 + 40.04/3 - 12.49/4.
    close(p.energy(1.0), -0.76 + 35.10 / 2.0 + 40.04 / 3.0 - 12.49 / 4.0, 1e-12);

    let c = ForceFunction::constant(0.5).unwrap();
    assert_eq!(c.eval(-3.0), 0.5);
    assert_eq!(c.of_deflection(-3.0), 0.0);

    // A table starting at a positive abscissa ("STIFF SURFACES" 0.1 in -> 5 lb) rises from the origin.
    let stiff = ForceFunction::table(&[(0.1, 5.0), (0.2, 20.0)]).unwrap();
    close(stiff.of_deflection(0.05), 2.5, 1e-12);
    close(stiff.eval(0.05), 5.0, 1e-12); // as a plain function it is held at its first value
}

// ---------------------------------------------------------------------------------------------
// Geometry

#[test]
fn plane_sphere_penetration_depth_point_and_normal() {
    let plane = ContactPlane::infinite(Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0)).unwrap();
    let sphere =
        PosedEllipsoid::new(Vector3::new(0.3, -0.2, 0.08), UnitQuaternion::identity(), Vector3::repeat(0.1))
            .unwrap();
    let deep = plane_ellipsoid(&plane, &sphere, 0.0).unwrap();
    close(deep.depth, 0.02, 1e-15);
    close_v(&deep.normal.into_inner(), &Vector3::z(), 1e-15);
    close_v(&deep.deepest, &Vector3::new(0.3, -0.2, -0.02), 1e-15);
    close_v(&deep.point, &deep.deepest, 1e-15);
    // rho = 1: centroid of the cross-section = foot of the centre on the plane.
    let cen = plane_ellipsoid(&plane, &sphere, 1.0).unwrap();
    close_v(&cen.point, &Vector3::new(0.3, -0.2, 0.0), 1e-15);
    // Above the plane: no contact.
    let up = PosedEllipsoid { centre: Vector3::new(0.0, 0.0, 0.1001), ..sphere };
    assert!(plane_ellipsoid(&plane, &up, 0.0).is_none());
}

#[test]
fn plane_tilted_ellipsoid_matches_closed_form_extent() {
    // Semi-axes (0.2, 0.1, 0.05) m, pitched 30 deg about y; plane z = 0, normal +z.
    // Body-frame normal n_b = R^T z = (-sin 30, 0, cos 30), so h = sqrt(a^2 n1^2 + b^2 n2^2 + c^2 n3^2).
    let (a, b, c) = (0.2, 0.1, 0.05);
    let (n1, n2, n3) = (-0.5, 0.0, 3f64.sqrt() / 2.0);
    let h = (a * a * n1 * n1 + b * b * n2 * n2 + c * c * n3 * n3).sqrt(); // 0.108972...
    let rot = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 30.0 * DEG);
    let ell = PosedEllipsoid::new(Vector3::new(0.0, 0.0, 0.1), rot, Vector3::new(a, b, c)).unwrap();
    let plane = ContactPlane::infinite(Vector3::new(5.0, 7.0, 0.0), Vector3::z()).unwrap();
    let p = plane_ellipsoid(&plane, &ell, 0.0).unwrap();
    close(p.depth, h - 0.1, 1e-14);
    // The deepest point is on the surface, at depth h below the centre.
    close(p.deepest.z, 0.1 - h, 1e-14);
    let body = rot.inverse_transform_vector(&(p.deepest - ell.centre));
    close((body.x / a).powi(2) + (body.y / b).powi(2) + (body.z / c).powi(2), 1.0, 1e-12);
    // Body-frame deepest point is -A^2 n_b / h: x = a^2 sin30 / h.
    close(body.x, a * a * 0.5 / h, 1e-14);
}

#[test]
fn finite_rectangle_rejects_contacts_outside_its_edges() {
    // Seat pan 0.4 x 0.4 m at z = 0 (normal +z from the right-hand order of the points).
    let pan = ContactPlane::parallelogram(
        Vector3::zeros(),
        Vector3::new(0.4, 0.0, 0.0),
        Vector3::new(0.0, 0.4, 0.0),
    )
    .unwrap();
    close_v(&pan.normal.into_inner(), &Vector3::z(), 1e-15);
    let inside =
        PosedEllipsoid::new(Vector3::new(0.2, 0.2, 0.09), UnitQuaternion::identity(), Vector3::repeat(0.1))
            .unwrap();
    close(plane_ellipsoid(&pan, &inside, 0.0).unwrap().depth, 0.01, 1e-15);
    let outside = PosedEllipsoid { centre: Vector3::new(0.45, 0.2, 0.09), ..inside };
    assert!(plane_ellipsoid(&pan, &outside, 0.0).is_none());
    assert!(is_invalid(ContactPlane::parallelogram(
        Vector3::zeros(),
        Vector3::x(),
        Vector3::new(2.0, 0.0, 0.0)
    )));
}

#[test]
fn finite_parallelogram_bounds_by_its_oblique_edges() {
    // ATB card D.2 parallelogram: corner 0, edges (0.4, 0, 0) and (0.2, 0.4, 0). A point at y = 0.2
    // is inside for 0.1 < x < 0.5 (the slanted edges x = y / 2 and x = 0.4 + y / 2), outside beyond.
    let pan = ContactPlane::parallelogram(
        Vector3::zeros(),
        Vector3::new(0.4, 0.0, 0.0),
        Vector3::new(0.2, 0.4, 0.0),
    )
    .unwrap();
    let ball = |x: f64| {
        PosedEllipsoid::new(Vector3::new(x, 0.2, 0.09), UnitQuaternion::identity(), Vector3::repeat(0.1))
            .unwrap()
    };
    for (x, inside) in [(0.09, false), (0.11, true), (0.45, true), (0.49, true), (0.51, false)] {
        assert_eq!(plane_ellipsoid(&pan, &ball(x), 0.0).is_some(), inside, "x = {x}");
    }
}

#[test]
fn two_spheres_penetrate_by_radius_sum_minus_distance() {
    let dir = Vector3::new(1.0, 1.0, 1.0).normalize();
    let s1 =
        PosedEllipsoid::new(Vector3::new(0.1, 0.2, 0.3), UnitQuaternion::identity(), Vector3::repeat(0.1))
            .unwrap();
    let s2 = PosedEllipsoid::new(
        s1.centre + 0.12 * dir,
        UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1),
        Vector3::repeat(0.05),
    )
    .unwrap();
    let p = ellipsoid_ellipsoid(&s1, &s2).unwrap();
    close(p.depth, 0.1 + 0.05 - 0.12, 1e-12);
    close_v(&p.normal.into_inner(), &dir, 1e-9);
    // Contact point midway between the two surface points along the normal.
    close_v(&p.point, &(s1.centre + 0.5 * (0.1 + 0.12 - 0.05) * dir), 1e-9);
    let far = PosedEllipsoid { centre: s1.centre + 0.16 * dir, ..s2 };
    assert!(ellipsoid_ellipsoid(&s1, &far).is_none());
}

#[test]
fn sphere_on_ellipsoid_axis() {
    // Ellipsoid (0.2, 0.1, 0.05) turned 90 deg about z: its long axis lies along world y.
    let e = PosedEllipsoid::new(
        Vector3::zeros(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 90.0 * DEG),
        Vector3::new(0.2, 0.1, 0.05),
    )
    .unwrap();
    let s =
        PosedEllipsoid::new(Vector3::new(0.0, 0.22, 0.0), UnitQuaternion::identity(), Vector3::repeat(0.05))
            .unwrap();
    let p = ellipsoid_ellipsoid(&e, &s).unwrap();
    close(p.depth, 0.2 + 0.05 - 0.22, 1e-12);
    close_v(&p.normal.into_inner(), &Vector3::y(), 1e-9);
    // Along the short z axis: extent 0.05.
    let s = PosedEllipsoid { centre: Vector3::new(0.0, 0.0, 0.09), ..s };
    close(ellipsoid_ellipsoid(&e, &s).unwrap().depth, 0.05 + 0.05 - 0.09, 1e-12);
}

/// Distance from (px, pz) to the ellipse x^2/a^2 + z^2/c^2 = 1, by dense sampling of the parametric
/// form and golden-section refinement: an independent reference for the depth search.
fn point_ellipse_distance(px: f64, pz: f64, a: f64, c: f64) -> f64 {
    let d = |t: f64| ((a * t.cos() - px).powi(2) + (c * t.sin() - pz).powi(2)).sqrt();
    let n = 20000;
    let best = (0..n).map(|i| 2.0 * PI * i as f64 / n as f64).fold((0.0, f64::MAX), |acc, t| {
        if d(t) < acc.1 {
            (t, d(t))
        } else {
            acc
        }
    });
    let (mut lo, mut hi) = (best.0 - 2.0 * PI / n as f64, best.0 + 2.0 * PI / n as f64);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let (m1, m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if d(m1) < d(m2) {
            hi = m2
        } else {
            lo = m1
        }
    }
    d(0.5 * (lo + hi))
}

#[test]
fn sphere_off_centre_on_flat_ellipsoid_finds_true_normal() {
    // A flat spheroid (1, 1, 0.05) and a sphere of radius 0.05 centred at (0.9, 0, 0.04): the centre
    // line is nearly along x, far from the contact normal; the depth is r - distance(centre, surface).
    let (a, c, r) = (1.0, 0.05, 0.05);
    let disk =
        PosedEllipsoid::new(Vector3::zeros(), UnitQuaternion::identity(), Vector3::new(a, a, c)).unwrap();
    let ball =
        PosedEllipsoid::new(Vector3::new(0.9, 0.0, 0.04), UnitQuaternion::identity(), Vector3::repeat(r))
            .unwrap();
    let expected = r - point_ellipse_distance(0.9, 0.04, a, c);
    let p = ellipsoid_ellipsoid(&disk, &ball).unwrap();
    close(p.depth, expected, 1e-7);
    assert!(expected > 0.02 && expected < 0.05, "reference depth {expected}");
    // Warm start from a nearby normal (last step's) reaches the same minimum.
    let guess = Unit::new_normalize(p.normal.into_inner() + Vector3::new(0.05, 0.02, 0.0));
    close(ellipsoid_ellipsoid_from(&disk, &ball, Some(guess)).unwrap().depth, p.depth, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Contact law

/// Trapezoidal work of the law along `path` (from the state it is given).
fn work_along(law: &ForceLaw, state: &mut ContactState, path: impl Iterator<Item = f64>) -> f64 {
    let mut prev: Option<(f64, f64)> = None;
    let mut w = 0.0;
    for d in path {
        let f = law.step(state, d, 0.0);
        if let Some((d0, f0)) = prev {
            w += 0.5 * (f + f0) * (d - d0);
        }
        prev = Some((d, f));
    }
    w
}

/// A fresh state after loading monotonically from 0 to `dmax` in `n` steps.
fn loaded_to(law: &ForceLaw, dmax: f64, n: usize) -> ContactState {
    let mut st = ContactState::default();
    work_along(law, &mut st, ramp(0.0, dmax, n));
    st
}

fn ramp(from: f64, to: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| from + (to - from) * i as f64 / n as f64)
}

#[test]
fn load_unload_cycle_returns_r_times_loading_energy_with_permanent_set() {
    // "SEGMENT-SEGMENT FCN": 1->470, 2->890, 3->1220 lb (in), from the origin; R = 0.7, G = 0.1.
    let f = ForceFunction::table(&[
        (0.0, 0.0),
        (1.0, 470.0),
        (2.0, 890.0),
        (3.0, 1220.0),
        (4.0, 1470.0),
        (5.0, 1580.0),
    ])
    .unwrap()
    .rescaled(IN, LBF)
    .unwrap();
    let law = ForceLaw::hysteretic(f, 0.7, 0.1).unwrap();
    let dmax = 3.0 * IN;
    // Loading energy to 3 in: 470/2 + (470+890)/2 + (890+1220)/2 = 1970 lbf in.
    let e_load = 1970.0 * LBF_IN;
    let mut st = ContactState::default();
    let n = 30_000;
    let w_load = work_along(&law, &mut st, ramp(0.0, dmax, n));
    close(w_load, e_load, 1e-9 * e_load);
    let w_unload = -work_along(&law, &mut st, ramp(dmax, 0.0, n));
    close(w_unload / (0.7 * e_load), 1.0, 1e-6);
    // Dissipated (1 - R) of the loading energy.
    close((w_load - w_unload) / e_load, 0.3, 1e-6);
    // Permanent set 0.1 x 3 in: zero force below, positive just above.
    close(st.permanent_set(), 0.3 * IN, 1e-15);
    assert_eq!(law.step(&mut loaded_to(&law, dmax, 1), 0.2999 * IN, 0.0), 0.0);
    assert!(law.step(&mut loaded_to(&law, dmax, 1), 0.31 * IN, 0.0) > 0.0);
}

#[test]
fn unloading_curve_honours_atb_nonnegative_coefficients() {
    // F = k D, G = 0, R = 0.2: R E = 0.1 k Dmax^2 is below the steepest admissible parabola's area
    // F(Dmax) Dmax / 3 = k Dmax^2 / 3, so (as ATB forces A1 >= 0) unloading returns k Dmax^2 / 3.
    let (k, dmax) = (1.0e5, 0.02);
    let law = linear_law(k, 0.2, 0.0);
    let mut st = loaded_to(&law, dmax, 1000);
    close(st.unloading_energy().unwrap(), k * dmax * dmax / 3.0, 1e-12);
    let w = -work_along(&law, &mut st, ramp(dmax, 0.0, 20_000));
    close(w / (k * dmax * dmax / 3.0), 1.0, 1e-6);
    // R = 1: elastic, unloading along the loading curve returns everything.
    let law = linear_law(k, 1.0, 0.0);
    let mut st = loaded_to(&law, dmax, 100);
    close(-work_along(&law, &mut st, ramp(dmax, 0.0, 100)), 0.5 * k * dmax * dmax, 1e-9);
}

#[test]
fn partial_unload_and_reload_rejoins_loading_curve_at_dmax() {
    let (k, dmax) = (1.0e5, 0.02);
    let law = linear_law(k, 0.8, 0.0);
    let mut st = loaded_to(&law, dmax, 100);
    let low = law.step(&mut st, 0.5 * dmax, 0.0);
    assert!(low < k * 0.5 * dmax, "unloading force {low} must lie below the loading curve");
    // Reload: continuous at the start, back on the loading curve at Dmax and beyond.
    let first = law.step(&mut st, 0.5 * dmax + 1e-9, 0.0);
    close(first, low, 1e-3);
    close(law.step(&mut st, dmax, 0.0), k * dmax, 1e-9);
    close(law.step(&mut st, 1.2 * dmax, 0.0), k * 1.2 * dmax, 1e-9);
    assert_eq!(st.max_deflection(), 1.2 * dmax);
}

#[test]
fn reload_follows_atb_cubic_and_reversal_returns_r_times_reload_work() {
    // F = k D, R = 0.8, G = 0. Unloading quadratic (hand): A1 = 2/Dm (3 R k Dm^2/2 / Dm - k Dm)
    // = 0.4 k, A2 = 0.6 k / Dm. After unloading to 0, reloading follows the Hermite cubic from
    // (0, 0, slope 0.4 k) to (Dm, k Dm, slope k): F / (k Dm) = 0.4 t + 1.2 t^2 - 0.6 t^3, t = D / Dm.
    let (k, dm) = (1.0e5, 0.02);
    let law = linear_law(k, 0.8, 0.0);
    let mut st = loaded_to(&law, dm, 100);
    close(law.step(&mut st, 0.5 * dm, 0.0), k * dm * (0.4 * 0.5 + 0.6 * 0.25), 1e-9); // on the quadratic
    work_along(&law, &mut st, ramp(0.5 * dm, 0.0, 100));
    let n = 20_000;
    let w_reload = work_along(&law, &mut st, ramp(0.0, 0.5 * dm, n));
    close(law.step(&mut st, 0.5 * dm, 0.0), k * dm * (0.2 + 0.3 - 0.075), 1e-9);
    // Reload work to t = 0.5: k Dm^2 (0.4/8 + 1.2/24 - 0.6/64) = 0.090625 k Dm^2.
    close(w_reload / (0.090625 * k * dm * dm), 1.0, 1e-6);
    // Reversal at t = 0.5: the new unloading quadratic returns R times the area under the path.
    let w_unload = -work_along(&law, &mut st, ramp(0.5 * dm, 0.0, n));
    close(w_unload / (0.8 * 0.090625 * k * dm * dm), 1.0, 1e-6);
}

#[test]
fn inertial_spike_acts_on_first_loading_only() {
    let f1 = ForceFunction::table(&[(0.0, 0.0), (1.0, 1.0e5)]).unwrap();
    let spike = ForceFunction::table(&[(0.0, 100.0), (0.01, 100.0)]).unwrap();
    let law = ForceLaw::hysteretic_fn(
        f1,
        Some(spike),
        ForceFunction::constant(0.8).unwrap(),
        ForceFunction::constant(0.0).unwrap(),
    )
    .unwrap();
    let mut st = ContactState::default();
    close(law.step(&mut st, 0.005, 0.0), 500.0 + 100.0, 1e-9);
    close(law.step(&mut st, 0.02, 0.0), 2000.0, 1e-9); // past the spike's 0.01 m range
    let mut st = ContactState::default();
    law.step(&mut st, 0.005, 0.0);
    law.step(&mut st, 0.002, 0.0); // unload: the spike ends
    close(law.step(&mut st, 0.03, 0.0), 3000.0, 1e-9);
}

#[test]
fn rate_dependent_form_at_known_deflection_and_rate() {
    // F1 = 1000 D, F2 = 5000 D (N, m), F3 = ATB "RATE OF DEFLEC." (in/s -> factor), F4 = 10 N.
    let f1 = ForceFunction::table(&[(0.0, 0.0), (1.0, 1000.0)]).unwrap();
    let f2 = ForceFunction::table(&[(0.0, 0.0), (1.0, 5000.0)]).unwrap();
    let f3 = ForceFunction::table(&[
        (0.0, 0.0),
        (5.0, 1.0),
        (10.0, 1.0),
        (20.0, 0.99),
        (30.0, 0.965),
        (40.0, 0.928),
    ])
    .unwrap()
    .rescaled(IN, 1.0)
    .unwrap();
    let f4 = ForceFunction::constant(10.0).unwrap();
    let law = ForceLaw::rate_dependent(f1, Some(f2), Some(f3), Some(f4)).unwrap();
    let mut st = ContactState::default();
    // D = 0.02 m, D' = 25 in/s: F3 = (0.99 + 0.965)/2 = 0.9775; F = 20 + 100 * 0.9775 + 10.
    close(law.step(&mut st, 0.02, 25.0 * IN), 20.0 + 100.0 * 0.9775 + 10.0, 1e-9);
    // Unloading (D' < 0): F3 held at its first value 0.
    close(law.step(&mut st, 0.02, -0.3), 30.0, 1e-12);
    assert_eq!(law.step(&mut st, -0.001, 1.0), 0.0);
}

#[test]
fn friction_ramps_linearly_to_two_inches_per_second() {
    let fr = Friction::atb(0.5).unwrap();
    let dir = Vector3::new(3.0, -4.0, 0.0) / 5.0;
    assert_eq!(fr.force(100.0, &Vector3::zeros()), Vector3::zeros());
    // 1 in/s: half of mu |Fn| = 25 N, against the sliding velocity.
    close_v(&fr.force(-100.0, &(1.0 * IN * dir)), &(-25.0 * dir), 1e-12);
    // 3 in/s: full 50 N.
    close_v(&fr.force(100.0, &(3.0 * IN * dir)), &(-50.0 * dir), 1e-12);
    close(fr.full_speed, 0.0508, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Joints

fn ball(flexure: AngularSpring, torsion: AngularSpring, damping: JointDamping) -> ResistanceLaw {
    ResistanceLaw { kind: ElasticLaw::Ball { flexure, torsion }, damping }
}

fn no_damping() -> JointDamping {
    JointDamping::new(0.0, 0.0, 1.0).unwrap()
}

fn still(parent: UnitQuaternion<f64>, rel: UnitQuaternion<f64>) -> JointMotion {
    JointMotion { parent, child: parent * rel, omega_parent: Vector3::zeros(), omega_child: Vector3::zeros() }
}

#[test]
fn flexure_torque_at_known_bend_is_restoring_about_the_bend_axis() {
    // T = 10 theta + 5 theta^2 [N m], bend 0.3 rad about an in-plane axis at 30 deg azimuth.
    let flex = AngularSpring::new([10.0, 5.0, 0.0], PI, [0.0; 3], 0.0).unwrap();
    let j = ball(flex, AngularSpring::linear(1.0).unwrap(), no_damping());
    let parent = UnitQuaternion::from_euler_angles(0.4, -0.7, 1.1);
    let axis = Unit::new_normalize(Vector3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0));
    let out = j.torque(&still(parent, UnitQuaternion::from_axis_angle(&axis, 0.3)));
    close(out.flexure, 0.3, 1e-12);
    close(out.torsion, 0.0, 1e-12);
    let expected = parent.transform_vector(&(-(10.0 * 0.3 + 5.0 * 0.09) * axis.into_inner()));
    close_v(&out.torque_on_child, &expected, 1e-12);
}

#[test]
fn torsion_torque_at_known_twist_and_combined_angles() {
    let j = ball(AngularSpring::linear(10.0).unwrap(), AngularSpring::linear(4.0).unwrap(), no_damping());
    let parent = UnitQuaternion::from_euler_angles(-0.2, 0.5, 0.3);
    let out = j.torque(&still(parent, UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -0.2)));
    close(out.torsion, -0.2, 1e-12);
    close_v(&out.torque_on_child, &parent.transform_vector(&Vector3::new(0.0, 0.0, 4.0 * 0.2)), 1e-12);
    // Bend 0.5 rad about x, then twist 0.25 rad about the child's own z: both angles recovered.
    let rel = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.5)
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.25);
    let out = j.torque(&still(parent, rel));
    close(out.flexure, 0.5, 1e-12);
    close(out.torsion, 0.25, 1e-12);
}

#[test]
fn joint_stop_acts_beyond_stop_angle_and_dissipates_on_unloading() {
    // c1 = 10 N m/rad; stop at 0.5 rad with k2 = 1000 N m/rad^2 on the excess; dissipation 0.7.
    let spring = AngularSpring::new([10.0, 0.0, 0.0], 0.5, [0.0, 1000.0, 0.0], 0.7).unwrap();
    let j =
        ResistanceLaw { kind: ElasticLaw::Pin { axis: Vector3::y_axis(), spring }, damping: no_damping() };
    let at = |angle: f64, rate: f64| {
        let rel = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angle);
        let m = JointMotion {
            parent: UnitQuaternion::identity(),
            child: rel,
            omega_parent: Vector3::zeros(),
            omega_child: Vector3::new(0.0, rate, 0.0),
        };
        j.torque(&m).torque_on_child.y
    };
    close(at(0.4, 0.0), -4.0, 1e-12); // inside the stop: spring only
    close(at(0.6, 1.0), -(6.0 + 1000.0 * 0.01), 1e-9); // loading past the stop
    close(at(0.6, -1.0), -(6.0 + 0.3 * 1000.0 * 0.01), 1e-9); // unloading: stop torque x (1 - 0.7)
    close(at(-0.6, -1.0), 16.0, 1e-9); // negative side loading
}

#[test]
fn viscous_and_coulomb_joint_torques() {
    let free = AngularSpring::linear(0.0).unwrap();
    let viscous = ball(free, free, JointDamping::new(2.0, 0.0, 1.0).unwrap());
    let w = Vector3::new(0.1, -0.3, 0.5);
    let m = JointMotion {
        parent: UnitQuaternion::from_euler_angles(0.3, 0.1, -0.4),
        child: UnitQuaternion::from_euler_angles(0.3, 0.1, -0.4),
        omega_parent: Vector3::new(1.0, 2.0, 3.0),
        omega_child: Vector3::new(1.0, 2.0, 3.0) + w,
    };
    close_v(&viscous.torque(&m).torque_on_child, &(-2.0 * w), 1e-12);
    // Coulomb 5 N m, full at 30 deg/s: full above, half at 15 deg/s.
    let coulomb = ball(free, free, JointDamping::from_atb(0.0, 5.0 / LBF_IN, 30.0).unwrap());
    let spin = |deg_s: f64| JointMotion {
        parent: UnitQuaternion::identity(),
        child: UnitQuaternion::identity(),
        omega_parent: Vector3::zeros(),
        omega_child: Vector3::new(0.0, deg_s * DEG, 0.0),
    };
    close_v(&coulomb.torque(&spin(60.0)).torque_on_child, &Vector3::new(0.0, -5.0, 0.0), 1e-12);
    close_v(&coulomb.torque(&spin(600.0)).torque_on_child, &Vector3::new(0.0, -5.0, 0.0), 1e-12);
    close_v(&coulomb.torque(&spin(15.0)).torque_on_child, &Vector3::new(0.0, -2.5, 0.0), 1e-12);
    close_v(&coulomb.torque(&spin(0.0)).torque_on_child, &Vector3::zeros(), 0.0);
}

#[test]
fn atb_joint_card_converts_units() {
    // ACES II knee: 50 lbf in/deg linear, 16.75 lbf in/deg^2 past the 58.3 deg stop, dissipation 1.
    let s = AngularSpring::from_atb(50.0, 16.75, 0.0, 1.0, 58.3).unwrap();
    close(s.spring[0], 50.0 * 0.1129848290276167 * 180.0 / PI, 1e-9);
    close(s.stop[1], 16.75 * 0.1129848290276167 * (180.0 / PI).powi(2), 1e-6);
    close(s.stop_angle, 58.3 * PI / 180.0, 1e-15);
    // At 60 deg, loading: 50*60 + 16.75*(1.7)^2 lbf in.
    close(s.torque(60.0 * DEG, 1.0), (50.0 * 60.0 + 16.75 * 1.7 * 1.7) * 0.1129848290276167, 1e-9);
    // Dissipation 1: no stop torque on unloading.
    close(s.torque(60.0 * DEG, -1.0), 50.0 * 60.0 * 0.1129848290276167, 1e-9);
    assert!(is_invalid(AngularSpring::from_atb(-8.0, 609.23, 0.0, 0.7, 122.5))); // E.7 function reference
    let d = JointDamping::from_atb(0.1, 0.0, 30.0).unwrap();
    close(d.viscous, 0.1 * 0.1129848290276167 * 180.0 / PI, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Belts

fn restraint_belt(spans: usize, l0: f64, slack: f64) -> BeltLaw {
    // ACES II "RESTRAINT BELT": F = 25000 x strain lbf (table to strain 1), elastic; free sliding,
    // reference length l0 shared equally by the spans.
    let f = ForceFunction::table(&[(0.0, 0.0), (1.0, 25_000.0)]).unwrap().rescaled(1.0, LBF).unwrap();
    BeltLaw::free_sliding(ForceLaw::hysteretic(f, 1.0, 0.0).unwrap(), vec![l0 / spans as f64; spans], slack)
        .unwrap()
}

#[test]
fn belt_slack_then_tension_with_routing_directions() {
    let belt = restraint_belt(2, 1.4, 0.05);
    let (a, c) = (Vector3::zeros(), Vector3::new(1.0, 0.0, 0.0));
    let mut st = belt.initial_state();
    let mut f = [Vector3::zeros(); 3];
    // Routed length 2 sqrt(0.5) = 1.41421 m < L0 + slack = 1.45 m: no load.
    assert_eq!(belt.step(&mut st, &[a, Vector3::new(0.5, 0.0, 0.5), c], &[0.0; 2], &mut f).max, 0.0);
    assert!(f.iter().all(|v| *v == Vector3::zeros()));
    // Routing point raised to z = 0.6: L = 2 sqrt(0.61), strain = L / (L0 + slack) - 1 (ATB's slack).
    let half = 0.61f64.sqrt();
    let strain = 2.0 * half / 1.45 - 1.0;
    let t_expected = 25_000.0 * LBF * strain;
    let b = Vector3::new(0.5, 0.0, 0.6);
    let t = belt.step(&mut st, &[a, b, c], &[0.0; 2], &mut f);
    close(t.end1, t_expected, 1e-9);
    close(t.end2, t_expected, 1e-9);
    // At the routing point: T (u_BA + u_BC) = T (0, 0, -1.2 / sqrt(0.61)); anchors pulled towards B.
    close_v(&f[1], &Vector3::new(0.0, 0.0, -t_expected * 1.2 / half), 1e-8);
    close_v(&f[0], &(t_expected * Vector3::new(0.5, 0.0, 0.6) / half), 1e-8);
    close_v(&f[2], &(t_expected * Vector3::new(-0.5, 0.0, 0.6) / half), 1e-8);
}

#[test]
fn belt_pretension_loads_at_zero_stretch() {
    // Slack -0.01 m on 1 m: reference length 0.99 m, strain 1 / 0.99 - 1.
    let belt = restraint_belt(1, 1.0, -0.01);
    let mut st = belt.initial_state();
    let mut f = [Vector3::zeros(); 2];
    let t = belt.step(&mut st, &[Vector3::zeros(), Vector3::new(0.0, 1.0, 0.0)], &[0.0], &mut f).max;
    close(t, 25_000.0 * LBF * (1.0 / 0.99 - 1.0), 1e-9);
    close_v(&f[0], &Vector3::new(0.0, t, 0.0), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Validation

#[test]
fn unphysical_parameters_are_errors_not_panics() {
    let f = || ForceFunction::table(&[(0.0, 0.0), (1.0, 1.0)]).unwrap();
    assert!(is_invalid(ForceLaw::hysteretic(f(), 0.0, 0.0))); // R = 0
    assert!(is_invalid(ForceLaw::hysteretic(f(), 1.2, 0.0))); // R > 1
    assert!(is_invalid(ForceLaw::hysteretic(f(), -0.5, 0.0)));
    assert!(is_invalid(ForceLaw::hysteretic(f(), 0.7, 1.0))); // G = 1
    assert!(is_invalid(ForceLaw::hysteretic(f(), 0.7, -0.1)));
    let r_table = ForceFunction::table(&[(0.0, 0.5), (1.0, 1.5)]).unwrap();
    assert!(is_invalid(ForceLaw::hysteretic_fn(f(), None, r_table, ForceFunction::constant(0.0).unwrap())));
    let negative = ForceFunction::table(&[(0.0, 0.0), (1.0, -100.0)]).unwrap();
    assert!(is_invalid(ForceLaw::hysteretic(negative, 0.7, 0.0))); // negative stiffness
    let falling = ForceFunction::polynomial([0.0, 100.0, 0.0, -1000.0, 0.0, 0.0], 0.0, 1.0).unwrap();
    assert!(is_invalid(ForceLaw::rate_dependent(falling, None, None, None)));
    let hybrid3_pelvis =
        ForceFunction::polynomial([-0.76, 35.10, 40.04, -12.49, 0.0, 0.0], 0.0, 1.96).unwrap();
    assert!(ForceLaw::hysteretic(hybrid3_pelvis, 0.7, 0.0).is_ok()); // small negative constant tolerated
    assert!(is_invalid(ForceFunction::table(&[(0.0, 0.0), (0.0, 1.0)])));
    assert!(is_invalid(ForceFunction::table(&[(0.0, 0.0)])));
    assert!(is_invalid(ForceFunction::polynomial([0.0; 6], 1.0, 1.0)));
    assert!(is_invalid(AngularSpring::new([-1.0, 0.0, 0.0], 0.5, [0.0; 3], 0.5)));
    assert!(is_invalid(AngularSpring::new([1.0, 0.0, -10.0], 0.5, [0.0; 3], 0.5))); // negative at large angle
    assert!(is_invalid(AngularSpring::new([1.0, 0.0, 0.0], 0.5, [0.0; 3], 1.5)));
    assert!(is_invalid(JointDamping::new(-0.1, 0.0, 1.0)));
    assert!(is_invalid(Friction::atb(-0.2)));
    assert!(is_invalid(PosedEllipsoid::new(
        Vector3::zeros(),
        UnitQuaternion::identity(),
        Vector3::new(0.1, -0.1, 0.1)
    )));
    assert!(is_invalid(ContactPlane::infinite(Vector3::zeros(), Vector3::zeros())));
    assert!(is_invalid(BeltLaw::free_sliding(linear_law(1.0, 1.0, 0.0), vec![0.0], 0.0)));
    assert!(is_invalid(BeltLaw::free_sliding(linear_law(1.0, 1.0, 0.0), vec![1.0], -1.0)));
}

// ---------------------------------------------------------------------------------------------
// Properties

proptest! {
    /// `ForceLaw::trial` is the force a step would give, bit for bit, from any history (loading,
    /// unloading, reloading, inside and past the spike's range), and leaves the history as it was.
    #[test]
    fn trial_force_is_the_step_force_bit_for_bit(
        r in 0.05f64..=1.0, g in 0.0f64..0.9,
        path in proptest::collection::vec(-0.01f64..0.05, 1..120),
        tries in proptest::collection::vec(-0.01f64..0.06, 1..8),
    ) {
        let loading = ForceFunction::table(&[(0.0, 0.0), (0.01, 1.0e3), (0.03, 5.0e3), (0.05, 6.0e3)]).unwrap();
        let spike = ForceFunction::table(&[(0.0, 100.0), (0.02, 100.0)]).unwrap();
        let r_fn = ForceFunction::table(&[(0.0, r), (0.05, r.min(0.9))]).unwrap();
        let g_fn = ForceFunction::table(&[(0.0, g), (0.05, 0.5 * g)]).unwrap();
        let law = ForceLaw::hysteretic_fn(loading, Some(spike), r_fn, g_fn).unwrap();
        let mut st = ContactState::default();
        for d in path {
            for &e in &tries {
                let before = st;
                let by_trial = law.trial(&st, e, 0.0);
                let by_step = law.step(&mut st.clone(), e, 0.0);
                prop_assert_eq!(by_trial.to_bits(), by_step.to_bits());
                prop_assert_eq!(st, before);
            }
            prop_assert_eq!(law.trial(&st, d, 0.0).to_bits(), law.step(&mut st.clone(), d, 0.0).to_bits());
            law.step(&mut st, d, 0.0);
        }
    }

    #[test]
    fn contact_force_is_never_negative(
        r in 0.05f64..=1.0, g in 0.0f64..0.9,
        path in proptest::collection::vec(-0.01f64..0.05, 1..200),
    ) {
        let law = linear_law(2.0e5, r, g);
        let mut st = ContactState::default();
        for d in path {
            let f = law.step(&mut st, d, 0.0);
            prop_assert!(f >= 0.0 && f.is_finite());
            // Never above the loading curve at the largest deflection reached.
            prop_assert!(f <= 2.0e5 * st.max_deflection() * (1.0 + 1e-12));
        }
    }

    #[test]
    fn belt_tension_is_never_negative(
        pts in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), 4),
        slack in -0.2f64..0.5,
    ) {
        let belt = restraint_belt(3, 2.0, slack);
        let points: Vec<Vector3<f64>> = pts.iter().map(|p| Vector3::new(p.0, p.1, p.2)).collect();
        let mut f = vec![Vector3::zeros(); 4];
        let t = belt.step(&mut belt.initial_state(), &points, &[0.0; 3], &mut f).max;
        prop_assert!(t >= 0.0);
        // Internal forces: they sum to zero.
        prop_assert!(f.iter().sum::<Vector3<f64>>().norm() <= 1e-9 * (1.0 + t));
    }

    #[test]
    fn ball_joint_springs_are_conservative(
        ax in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), angle in 0.05f64..2.5,
        dx in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
    ) {
        // Linear springs: V = k_f theta^2 / 2 + k_t psi^2 / 2. A small child rotation delta changes
        // V by -torque . delta to first order.
        let (kf, kt) = (30.0, 7.0);
        let j = ball(AngularSpring::linear(kf).unwrap(), AngularSpring::linear(kt).unwrap(), no_damping());
        let axis = Vector3::new(ax.0, ax.1, ax.2);
        prop_assume!(axis.norm() > 0.1);
        let rel = UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), angle);
        let parent = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9);
        let m = still(parent, rel);
        let out = j.torque(&m);
        let v = |o: &egress::forces::joint::JointTorque| 0.5 * kf * o.flexure.powi(2) + 0.5 * kt * o.torsion.powi(2);
        let delta = 1e-6 * Vector3::new(dx.0, dx.1, dx.2);
        let rot = UnitQuaternion::from_scaled_axis(delta);
        let moved = j.torque(&JointMotion { child: rot * m.child, ..m });
        let dv = v(&moved) - v(&out);
        prop_assert!((dv + out.torque_on_child.dot(&delta)).abs() <= 1e-9 * (1.0 + dv.abs() * 1e3), "dV {} vs -T.delta {}", dv, -out.torque_on_child.dot(&delta));
    }
}

// ---------------------------------------------------------------------------------------------
// Cost (run with `cargo test --test force_laws -- --ignored --nocapture`)

#[test]
#[ignore = "timing, not a correctness check"]
fn per_step_cost() {
    use std::hint::black_box;
    use std::time::Instant;
    let n = 200_000;
    let time = |name: &str, f: &mut dyn FnMut(usize) -> f64| {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            acc += f(i);
        }
        black_box(acc);
        println!("{name}: {:.1} ns per call", t0.elapsed().as_nanos() as f64 / n as f64);
    };
    let plane = ContactPlane::infinite(Vector3::zeros(), Vector3::z()).unwrap();
    let ell = PosedEllipsoid::new(
        Vector3::new(0.0, 0.0, 0.1),
        UnitQuaternion::from_euler_angles(0.2, 0.5, 0.1),
        Vector3::new(0.2, 0.1, 0.05),
    )
    .unwrap();
    time("plane_ellipsoid", &mut |i| {
        let e = PosedEllipsoid { centre: Vector3::new(0.0, 0.0, 0.1 + 1e-9 * i as f64), ..ell };
        plane_ellipsoid(black_box(&plane), &e, 0.0).map_or(0.0, |p| p.depth)
    });
    let disk =
        PosedEllipsoid::new(Vector3::zeros(), UnitQuaternion::identity(), Vector3::new(1.0, 1.0, 0.05))
            .unwrap();
    time("ellipsoid_ellipsoid (off-centre sphere on flat spheroid)", &mut |i| {
        let b = PosedEllipsoid::new(
            Vector3::new(0.9, 1e-9 * i as f64, 0.04),
            UnitQuaternion::identity(),
            Vector3::repeat(0.05),
        )
        .unwrap();
        ellipsoid_ellipsoid(black_box(&disk), &b).map_or(0.0, |p| p.depth)
    });
    let normal = ellipsoid_ellipsoid(
        &disk,
        &PosedEllipsoid::new(Vector3::new(0.9, 0.0, 0.04), UnitQuaternion::identity(), Vector3::repeat(0.05))
            .unwrap(),
    )
    .unwrap()
    .normal;
    time("ellipsoid_ellipsoid_from (same, warm-started)", &mut |i| {
        let b = PosedEllipsoid::new(
            Vector3::new(0.9, 1e-9 * i as f64, 0.04),
            UnitQuaternion::identity(),
            Vector3::repeat(0.05),
        )
        .unwrap();
        ellipsoid_ellipsoid_from(black_box(&disk), &b, Some(normal)).map_or(0.0, |p| p.depth)
    });
    let table = ForceFunction::table(&[
        (0.0, 0.0),
        (1.0, 470.0),
        (2.0, 890.0),
        (3.0, 1220.0),
        (4.0, 1470.0),
        (5.0, 1580.0),
    ])
    .unwrap();
    let law = ForceLaw::hysteretic(table, 0.7, 0.1).unwrap();
    let mut st = ContactState::default();
    time("hysteretic contact step (oscillating)", &mut |i| {
        law.step(&mut st, 2.0 + (i as f64 * 0.01).sin(), 0.0)
    });
    let j = ball(
        AngularSpring::from_atb(0.0, 10.0, 0.0, 0.7, 20.0).unwrap(),
        AngularSpring::linear(5.0).unwrap(),
        JointDamping::from_atb(0.1, 5.0, 30.0).unwrap(),
    );
    time("ball joint torque", &mut |i| {
        let rel = UnitQuaternion::from_euler_angles(0.3, 1e-7 * i as f64, 0.2);
        let m = JointMotion {
            omega_child: Vector3::new(0.1, 0.2, 0.3),
            ..still(UnitQuaternion::identity(), rel)
        };
        j.torque(black_box(&m)).torque_on_child.x
    });
    let belt = restraint_belt(4, 1.4, 0.0);
    let mut bst = belt.initial_state();
    let mut f = [Vector3::zeros(); 5];
    time("belt step (5 points, free sliding)", &mut |i| {
        let pts = [
            Vector3::zeros(),
            Vector3::new(0.3, 0.1, 0.4),
            Vector3::new(0.5, 0.0, 0.6 + 1e-7 * i as f64),
            Vector3::new(0.7, -0.1, 0.4),
            Vector3::new(1.0, 0.0, 0.0),
        ];
        belt.step(&mut bst, &pts, &[0.0; 4], &mut f).max
    });
}
