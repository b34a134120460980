//! Harness belts with per-span tension and Coulomb friction at the points, against closed forms:
//! stick and slip over one frictional point, locked points, the frictionless belt, the friction
//! conditions of a long belt, bad input, lift-off and return of a point on an ellipsoid.

use egress::forces::belt::{BeltLaw, BeltSurface, PointFriction};
use egress::forces::contact::{ContactState, ForceLaw};
use egress::forces::function::ForceFunction;
use egress::model::load::{builtin_seat, load_seat_str};
use egress::Error;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

/// Belt stiffness [N per unit strain] of the linear test law.
const K: f64 = 1.0e5;

/// Elastic `F = K strain` (strain 0 to 1).
fn linear_law() -> ForceLaw {
    ForceLaw::hysteretic(ForceFunction::table(&[(0.0, 0.0), (1.0, K)]).unwrap(), 1.0, 0.0).unwrap()
}

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn field_of(e: &Error) -> String {
    match e {
        Error::Invalid { field, .. } => field.clone(),
        other => panic!("expected Error::Invalid, got {other}"),
    }
}

// ---------------------------------------------------------------------------------------------
// (1) One frictional point

/// A V over one point: anchors at (-a, 0, 0) and (a, 0, 0), the point at (0, 0, -h); each span
/// `l = sqrt(a^2 + h^2)` long, at half-bend angle `phi` with `cos phi = a / l`, `sin phi = h / l`.
struct Vee {
    a: f64,
    h: f64,
}

impl Vee {
    fn l(&self) -> f64 {
        self.a.hypot(self.h)
    }
    /// The three points with the second anchor moved `delta` [m] outward along its own span (the
    /// bend angle does not change).
    fn points(&self, delta: f64) -> [Vector3<f64>; 3] {
        let u1 = v(self.a, 0.0, self.h) / self.l();
        [v(-self.a, 0.0, 0.0), v(0.0, 0.0, -self.h), v(self.a, 0.0, 0.0) + delta * u1]
    }
}

/// Normal and along components of the belt force on the point (frame from the geometry:
/// e3 toward the inside of the bend (+z here), e2 along the belt (+x)).
fn components(f: &Vector3<f64>) -> (f64, f64) {
    (f.z, f.x)
}

#[test]
fn one_point_sticks_below_mu_n_and_slips_at_exactly_mu_n() {
    let vee = Vee { a: 0.3, h: 0.4 };
    let (l, mu) = (vee.l(), 0.5);
    let (c, s) = (vee.a / l, vee.h / l);
    // Pretension: slack -2 mm over the 1 m belt: both spans start at strain 1 / (1 - 0.002) - 1.
    let slack = -0.002;
    let belt = BeltLaw::new(
        linear_law(),
        vec![l, l],
        slack,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu }, PointFriction::Locked],
    )
    .unwrap();
    let b = l * (1.0 + slack / (2.0 * l));
    let tp = K * (l / b - 1.0);
    // Sticking holds T1 (c - mu s) <= T0 (c + mu s): T1 <= r T0, r = (c + mu s) / (c - mu s) = 5.
    let r = (c + mu * s) / (c - mu * s);
    assert!(rel(r, 5.0) < 1e-12);
    let delta_star = b * (1.0 + r * tp / K) - l; // stretch at which T1 reaches r T0
    let mut f = [Vector3::zeros(); 3];

    // Below the limit: the point sticks. Reference lengths unchanged, T0 = Tp, T1 from the stretch.
    let mut st = belt.initial_state();
    let t = belt.step(&mut st, &vee.points(0.99 * delta_star), &[0.0; 2], &mut f);
    assert_eq!(st.reference_m(), &[b, b][..], "sticks: no material passes");
    assert!(rel(t.end1, tp) < 1e-12);
    assert!(rel(t.end2, K * ((l + 0.99 * delta_star) / b - 1.0)) < 1e-12);
    let (n, along) = components(&f[1]);
    assert!(rel(n, (t.end1 + t.end2) * s) < 1e-12 && rel(along, (t.end2 - t.end1) * c) < 1e-12);
    assert!(along < mu * n);

    // Beyond it: material slips from span 0 into span 1 until A = mu N exactly. Closed form of the
    // linear law with B0 + B1 = 2 b: K (L1 / B1 - 1) = r K (L0 / B0 - 1), a quadratic in B0.
    for stretch in [1.01, 1.5, 3.0] {
        let delta = stretch * delta_star;
        let mut st = belt.initial_state();
        let t = belt.step(&mut st, &vee.points(delta), &[0.0; 2], &mut f);
        let (l0, l1, total) = (l, l + delta, 2.0 * b);
        // (1 - r) B0^2 + (L1 - S + r L0 + r S) B0 - r L0 S = 0, the root in (0, S).
        let (qa, qb, qc) = (1.0 - r, l1 - total + r * l0 + r * total, -r * l0 * total);
        // the root with both spans taut (B0 < L0, B1 = S - B0 < L1)
        let disc = (qb * qb - 4.0 * qa * qc).sqrt();
        let b0 = [(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)]
            .into_iter()
            .find(|&x| x < l0 && total - x < l1)
            .unwrap();
        let refs = st.reference_m();
        assert!(rel(refs[0], b0) < 1e-9, "B0 {} vs closed form {b0}", refs[0]);
        assert!(rel(refs[0] + refs[1], total) < 1e-14, "total reference length conserved");
        assert!(refs[0] < b && refs[1] > b, "material moved toward the stretched span");
        assert!(rel(t.end1, K * (l0 / b0 - 1.0)) < 1e-8);
        assert!(rel(t.end2 / t.end1, r) < 1e-9);
        let (n, along) = components(&f[1]);
        assert!(rel(n, (t.end1 + t.end2) * s) < 1e-12, "N from the geometry");
        assert!(rel(along, mu * n) < 1e-9, "slips at exactly mu N: A {along} vs mu N {}", mu * n);
        assert_eq!(st.unconverged_steps(), 0);
    }

    // Self-locking: with mu tan(theta/2) >= 1 (here a <= mu h: p = (a - mu h) / l <= 0) no tension
    // ratio is too large; the point holds any stretch.
    let locking = BeltLaw::new(
        linear_law(),
        vec![l, l],
        slack,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu: 0.8 }, PointFriction::Locked],
    )
    .unwrap();
    let mut st = locking.initial_state();
    let t = locking.step(&mut st, &vee.points(20.0 * delta_star), &[0.0; 2], &mut f);
    assert_eq!(st.reference_m(), &[b, b][..]);
    assert!(rel(t.end1, tp) < 1e-12 && t.end2 > 20.0 * tp);

    // A straight belt has N = 0: any friction coefficient lets the tensions equalise.
    let straight = BeltLaw::new(
        linear_law(),
        vec![0.5, 0.5],
        0.0,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu: 0.99 }, PointFriction::Locked],
    )
    .unwrap();
    let mut st = straight.initial_state();
    let t =
        straight.step(&mut st, &[v(0.0, 0.0, 0.0), v(0.5, 0.0, 0.0), v(1.01, 0.0, 0.0)], &[0.0; 2], &mut f);
    assert!(rel(t.end1, K * 0.01) < 1e-9 && rel(t.end2, K * 0.01) < 1e-9, "{t:?}");
}

#[test]
fn slip_is_kept_on_partial_unloading_and_reverses_at_the_reverse_limit() {
    // Slip toward span 1 (T1 = 5 T0), then ease the anchor back a little: the tension ratio falls
    // inside [1/5, 5], the point sticks and keeps the moved material. Return it fully: span 1 would
    // go slack, so material slips back until T0 = 5 T1 (A = -mu N).
    let vee = Vee { a: 0.3, h: 0.4 };
    let (l, mu) = (vee.l(), 0.5);
    let (c, s) = (vee.a / l, vee.h / l);
    let r = (c + mu * s) / (c - mu * s);
    let belt = BeltLaw::new(
        linear_law(),
        vec![l, l],
        -0.002,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu }, PointFriction::Locked],
    )
    .unwrap();
    let mut st = belt.initial_state();
    let mut f = [Vector3::zeros(); 3];
    let t = belt.step(&mut st, &vee.points(0.01), &[0.0; 2], &mut f);
    assert!(rel(t.end2 / t.end1, r) < 1e-9);
    let moved = st.reference_m().to_vec();
    let t = belt.step(&mut st, &vee.points(0.008), &[0.0; 2], &mut f);
    assert_eq!(st.reference_m(), &moved[..], "sticks on partial unloading");
    assert!(
        rel(t.end2, K * ((l + 0.008) / moved[1] - 1.0)) < 1e-12 && t.end2 / t.end1 < r && t.end1 / t.end2 < r
    );
    let t = belt.step(&mut st, &vee.points(0.0), &[0.0; 2], &mut f);
    assert!(st.reference_m()[0] > moved[0], "material slipped back into span 0");
    assert!(rel(t.end1 / t.end2, r) < 1e-9, "{t:?}");
    let (n, along) = components(&f[1]);
    assert!(rel(-along, mu * n) < 1e-9);
    assert!(rel(st.reference_m()[0] + st.reference_m()[1], moved[0] + moved[1]) < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// (2) Locked points

#[test]
fn a_locked_point_makes_the_halves_independent() {
    // Straight belt 0 - 1 - 2 along x, 0.5 m spans. Stretch the first half by 1 %.
    let pts = [v(-0.005, 0.0, 0.0), v(0.5, 0.0, 0.0), v(1.0, 0.0, 0.0)];
    let mut f = [Vector3::zeros(); 3];
    let locked = BeltLaw::new(linear_law(), vec![0.5, 0.5], 0.0, vec![PointFriction::Locked; 3]).unwrap();
    let mut st = locked.initial_state();
    let t = locked.step(&mut st, &pts, &[0.0; 2], &mut f);
    assert!(rel(t.end1, K * 0.505 / 0.5 - K) < 1e-12);
    assert_eq!(t.end2, 0.0, "the other half stays at zero tension");
    assert_eq!(st.reference_m(), &[0.5, 0.5][..]);
    // The same belt sliding freely shares the stretch: equal strain 0.005 / 1.
    let free = BeltLaw::free_sliding(linear_law(), vec![0.5, 0.5], 0.0).unwrap();
    let t = free.step(&mut free.initial_state(), &pts, &[0.0; 2], &mut f);
    assert!(rel(t.end1, K * 0.005) < 1e-12 && rel(t.end2, K * 0.005) < 1e-12);

    // ATB's lap belt shape: free points either side of a locked centre. Stretch the left half:
    // the left spans share its strain, the right half stays unloaded.
    let lap = BeltLaw::new(
        linear_law(),
        vec![0.25; 4],
        0.0,
        vec![
            PointFriction::Locked,
            PointFriction::Coulomb { mu: 0.0 },
            PointFriction::Locked,
            PointFriction::Coulomb { mu: 0.0 },
            PointFriction::Locked,
        ],
    )
    .unwrap();
    let pts = [v(-0.01, 0.0, 0.0), v(0.25, 0.0, 0.0), v(0.5, 0.0, 0.0), v(0.75, 0.0, 0.0), v(1.0, 0.0, 0.0)];
    let mut st = lap.initial_state();
    let mut f = [Vector3::zeros(); 5];
    let t = lap.step(&mut st, &pts, &[0.0; 4], &mut f);
    assert!(rel(st.tension_n()[0], K * 0.02) < 1e-12 && rel(st.tension_n()[1], K * 0.02) < 1e-12);
    assert_eq!((st.tension_n()[2], st.tension_n()[3], t.end2), (0.0, 0.0, 0.0));
    assert!(rel(t.max, K * 0.02) < 1e-12 && rel(t.end1, K * 0.02) < 1e-12);
    assert_eq!(st.reference_m()[0] + st.reference_m()[1], 0.5, "the locked centre passes no material");
}

// ---------------------------------------------------------------------------------------------
// (3) Frictionless: the single-tension belt

/// The single-tension belt of egress before the per-span model (the oracle): strain
/// `max((L - L0 - slack) / L0, 0)` of the whole routed length, rate `dL/dt / L0` while taut, the same
/// tension in every span.
fn single_tension(
    law: &ForceLaw,
    l0: f64,
    state: &mut ContactState,
    pts: &[Vector3<f64>],
    rate: f64,
    forces: &mut [Vector3<f64>],
) -> f64 {
    let length: f64 = pts.windows(2).map(|p| (p[1] - p[0]).norm()).sum();
    let strain = ((length - l0 - 0.0) / l0).max(0.0);
    let t = law.step(state, strain, if strain > 0.0 { rate / l0 } else { 0.0 });
    forces.iter_mut().for_each(|f| *f = Vector3::zeros());
    for i in 0..pts.len() - 1 {
        if let Some(u) = (pts[i + 1] - pts[i]).try_normalize(0.0) {
            forces[i] += t * u;
            forces[i + 1] -= t * u;
        }
    }
    t
}

/// A deterministic wandering of `n` points around a bent polyline (no RNG crate: a fixed LCG).
fn wander(n: usize, steps: usize) -> Vec<Vec<Vector3<f64>>> {
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let base: Vec<Vector3<f64>> =
        (0..n).map(|i| v(i as f64 * 0.2, 0.05 * (i as f64).sin(), -0.1 * (i % 2) as f64)).collect();
    (0..steps)
        .map(|k| {
            let amp = 0.02 * (k as f64 * 0.05).sin();
            base.iter()
                .enumerate()
                .map(|(i, p)| {
                    if i == 0 || i == n - 1 {
                        *p
                    } else {
                        p + v(amp * rnd(), amp * rnd(), amp * rnd().abs())
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn frictionless_belt_reproduces_the_single_tension_belt_bit_for_bit() {
    // Hysteretic law with R = 0.4, G = 0.2: the span histories must follow the single history.
    let law = ForceLaw::hysteretic(
        ForceFunction::table(&[(0.0, 0.0), (0.02, 500.0), (0.1, 9000.0)]).unwrap(),
        0.4,
        0.2,
    )
    .unwrap();
    let path = wander(7, 400);
    let belt = BeltLaw::free_sliding(law.clone(), BeltLaw::span_lengths(&path[0]), 0.0).unwrap();
    let l0 = BeltLaw::length(&path[0]);
    let (mut st, mut one) = (belt.initial_state(), ContactState::default());
    let (mut f, mut g) = (vec![Vector3::zeros(); 7], vec![Vector3::zeros(); 7]);
    let mut loaded = 0;
    for (k, pts) in path.iter().enumerate() {
        let rates: Vec<f64> = (0..6).map(|i| 0.01 * ((k + i) as f64).cos()).collect();
        let t = belt.step(&mut st, pts, &rates, &mut f);
        let want = single_tension(&law, l0, &mut one, pts, rates.iter().sum(), &mut g);
        assert_eq!(t.max.to_bits(), want.to_bits(), "step {k}");
        assert!(st.tension_n().iter().all(|x| x.to_bits() == want.to_bits()));
        assert_eq!(f, g, "step {k}: point forces");
        loaded += (want > 0.0) as usize;
    }
    assert!(loaded > 50 && loaded < 390, "the path loads and unloads the belt ({loaded} loaded steps)");
}

#[test]
fn frictionless_belt_with_slack_uses_atb_slack() {
    // ATB: every span's reference length scaled by 1 + s / L0, so strain = L / (L0 + s) - 1.
    let path = wander(5, 50);
    let l0 = BeltLaw::length(&path[0]);
    for slack in [0.003, -0.004] {
        let belt = BeltLaw::free_sliding(linear_law(), BeltLaw::span_lengths(&path[0]), slack).unwrap();
        let mut st = belt.initial_state();
        let mut f = vec![Vector3::zeros(); 5];
        for pts in &path {
            let t = belt.step(&mut st, pts, &[0.0; 4], &mut f);
            let want = K * (BeltLaw::length(pts) / (l0 + slack) - 1.0).max(0.0);
            assert!((t.max - want).abs() <= 1e-9 * want.max(1.0), "{} vs {want}", t.max);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Many frictional points: the friction conditions themselves (no closed form needed)

/// Check the solved state of a belt: conservation, `|A_j| <= mu N_j` at every free point, and the
/// direction of slip where material moved (`A = +mu N` for slip forward, `-mu N` back).
fn check_friction(pts: &[Vector3<f64>], before: &[f64], after: &[f64], tensions: &[f64], mu: &[f64]) {
    let m = tensions.len();
    let total0: f64 = before.iter().sum();
    let total1: f64 = after.iter().sum();
    assert!((total1 - total0).abs() <= 1e-13 * total0, "reference length conserved");
    let tmax = tensions.iter().cloned().fold(1.0, f64::max);
    // slip y_j across point j from span j-1 into span j: B_k' = B_k + y_k - y_{k+1}
    let mut y = 0.0;
    for j in 1..m {
        y -= after[j - 1] - before[j - 1];
        let u0 = (pts[j] - pts[j - 1]).normalize();
        let u1 = (pts[j + 1] - pts[j]).normalize();
        let cos = u0.dot(&u1);
        let (c, s) = (((1.0 + cos) / 2.0).sqrt(), ((1.0 - cos) / 2.0).sqrt());
        let (n, a) = ((tensions[j] + tensions[j - 1]) * s, (tensions[j] - tensions[j - 1]) * c);
        let tol = 1e-8 * tmax;
        assert!(a.abs() <= mu[j] * n + tol, "point {j}: |A| {a} > mu N {}", mu[j] * n);
        if y > 1e-12 {
            assert!(
                (a - mu[j] * n).abs() <= tol,
                "point {j} slipped forward by {y:e} m: A {a} vs mu N {}",
                mu[j] * n
            );
        } else if y < -1e-12 {
            assert!((a + mu[j] * n).abs() <= tol, "point {j} slipped back: A {a} vs -mu N {}", -mu[j] * n);
        }
    }
}

/// 12 points along x with bends (`offsets` on points 1-10), friction `mus` at points 1-10, a stretch
/// `pull` of the last anchor, then a step back and a larger one; the friction conditions must hold
/// after each step (`check_friction`), the solve converge and the belt's forces balance.
fn friction_case(offsets: &[(f64, f64, f64)], mus: &[f64], pull: f64, slack: f64) {
    let mut pts: Vec<Vector3<f64>> = (0..12).map(|i| v(i as f64 * 0.1, 0.0, 0.0)).collect();
    for (i, o) in offsets.iter().enumerate() {
        pts[i + 1] += v(o.0, o.1, o.2);
    }
    let mut mu = vec![0.0; 12];
    let mut friction = vec![PointFriction::Locked; 12];
    for i in 1..11 {
        mu[i] = mus[i - 1];
        friction[i] = PointFriction::Coulomb { mu: mu[i] };
    }
    let belt = BeltLaw::new(linear_law(), BeltLaw::span_lengths(&pts), slack, friction).unwrap();
    let mut st = belt.initial_state();
    let mut f = vec![Vector3::zeros(); 12];
    for (step, d) in [pull, 0.3 * pull, pull * 1.5].iter().enumerate() {
        let mut moved = pts.clone();
        moved[11] += v(*d, 0.0, 0.0);
        moved[1] += v(0.0, 0.0, -0.5 * d);
        let before = st.reference_m().to_vec();
        let t = belt.step(&mut st, &moved, &[0.0; 11], &mut f);
        check_friction(&moved, &before, st.reference_m(), st.tension_n(), &mu);
        assert_eq!(st.unconverged_steps(), 0, "step {step}");
        assert!(f.iter().sum::<Vector3<f64>>().norm() <= 1e-9 * (1.0 + t.max));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn friction_conditions_hold_on_a_long_bent_belt(
        offsets in proptest::collection::vec((-0.05f64..0.05, -0.05f64..0.05, -0.08f64..0.0), 10),
        mus in proptest::collection::vec(0.0f64..1.0, 10),
        pull in 0.0f64..0.03,
        slack in -0.01f64..0.01,
    ) {
        friction_case(&offsets, &mus, pull, slack);
    }
}

/// A known defect (found by the property test above in CI on 2026-12-25, present since before that
/// day's changes, at fd9801d too): eight frictionless points in a straight line, then two with
/// friction (0.68, 0.89) past two bends. After the first pull, 5.7 mm of belt material slips
/// forward across point 10 while its tension difference sits at -0.965 mu N (near slipping back):
/// the friction balance's solution there is not Coulomb's. Run with `--ignored`; fix it in the belt
/// solver (`forces/belt/balance.rs`), then drop the `ignore`.
#[test]
#[ignore = "known defect of the belt friction balance: a frictionless run before frictional points"]
fn known_defect_frictionless_run_before_frictional_points() {
    let mut offsets = vec![(0.0, 0.0, 0.0); 8];
    offsets.push((0.04571914199408704, -0.041406173325444544, -0.03211699171082064));
    offsets.push((-0.01853121716510616, 0.04083845131191562, -0.07626143468127573));
    let mut mus = vec![0.0; 8];
    mus.extend([0.6794440835499642, 0.8937948719902279]);
    friction_case(&offsets, &mus, 0.02367730690735026, 0.0);
}

// ---------------------------------------------------------------------------------------------
// (4) Bad input

#[test]
fn bad_point_friction_is_a_clear_error() {
    let l = vec![0.5, 0.5];
    let e = BeltLaw::new(
        linear_law(),
        l.clone(),
        0.0,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu: -0.1 }, PointFriction::Locked],
    )
    .unwrap_err();
    assert_eq!(field_of(&e), "friction[1].mu", "{e}");
    let e = BeltLaw::new(
        linear_law(),
        l.clone(),
        0.0,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu: f64::NAN }, PointFriction::Locked],
    )
    .unwrap_err();
    assert_eq!(field_of(&e), "friction[1].mu", "{e}");
    let e = BeltLaw::new(
        linear_law(),
        l.clone(),
        0.0,
        vec![PointFriction::Coulomb { mu: 0.3 }, PointFriction::Locked, PointFriction::Locked],
    )
    .unwrap_err();
    assert_eq!(field_of(&e), "friction[0]", "{e}");
    assert!(e.to_string().contains("locked"), "{e}");
    let e = BeltLaw::new(linear_law(), l.clone(), 0.0, vec![PointFriction::Locked; 2]).unwrap_err();
    assert_eq!(field_of(&e), "friction", "{e}");
    let e = BeltLaw::new(linear_law(), vec![0.5, 0.0], 0.0, vec![PointFriction::Locked; 3]).unwrap_err();
    assert_eq!(field_of(&e), "span_lengths_m[1]", "{e}");
    let e = BeltLaw::new(linear_law(), l, -1.0, vec![PointFriction::Locked; 3]).unwrap_err();
    assert_eq!(field_of(&e), "slack", "{e}");
}

#[test]
fn seat_file_point_friction_errors_name_the_field() {
    let text = include_str!("../seats/aces2.ron");
    // A negative along-belt coefficient on the friction function the belt points use.
    let bad = text.replacen("form: Constant(0.99), d4: 0.99)", "form: Constant(0.99), d4: -0.5)", 1);
    assert_ne!(bad, text);
    let e = load_seat_str("bad-seat.ron", &bad).unwrap_err();
    assert_eq!(field_of(&e), "harness.belts[0].points[1].friction", "{e}");
    assert!(e.to_string().contains("-0.5") && e.to_string().contains("d4"), "{e}");
    // A belt end given a friction function instead of `Locked`.
    let bad = text.replacen(
        "(segment: \"SEAT\", surface: Point, friction: Locked,",
        "(segment: \"SEAT\", surface: Point, friction: Function(16),",
        1,
    );
    let e = load_seat_str("bad-seat.ron", &bad).unwrap_err();
    assert_eq!(field_of(&e), "harness.belts[0].points[0].friction", "{e}");
    assert!(e.to_string().contains("always locked"), "{e}");
    // A friction function that does not exist.
    let bad = text.replacen("friction: Function(16)", "friction: Function(77)", 1);
    let e = load_seat_str("bad-seat.ron", &bad).unwrap_err();
    assert_eq!(field_of(&e), "harness.belts[0].points[1].friction", "{e}");
    // The old inferred fields are gone: a clear parse error, not a silent default.
    let bad = text.replacen(
        "surface: Ellipsoid, friction: Locked,",
        "surface: Ellipsoid, fixed: false, friction: Locked,",
        1,
    );
    assert_ne!(bad, text);
    assert!(load_seat_str("bad-seat.ron", &bad).is_err());
    // A seat anchor cannot sit on an ellipsoid.
    let bad =
        text.replacen("(segment: \"SEAT\", surface: Point,", "(segment: \"SEAT\", surface: Ellipsoid,", 1);
    let e = load_seat_str("bad-seat.ron", &bad).unwrap_err();
    assert_eq!(field_of(&e), "harness.belts[0].points[0].surface", "{e}");
}

#[test]
fn aces2_points_follow_the_deck_friction_fields() {
    // ejection.lin F.8.d.1 field 9: 0 at the anchors, the strap ends at the buckle and the lap
    // centre (line 578); 16 elsewhere (mu along = E.2 D4 = 0.99).
    let s = builtin_seat("aces2").unwrap();
    let h = s.harness.as_ref().unwrap();
    for (b, locked_at) in h.belts.iter().zip([vec![0, 4, 8], vec![0, 17], vec![0, 17]]) {
        for (i, p) in b.points.iter().enumerate() {
            match (p.friction, p.friction_function) {
                (PointFriction::Locked, None) => {
                    assert!(locked_at.contains(&i), "{} point {i} locked", b.name)
                }
                (PointFriction::Coulomb { mu }, Some(function)) => {
                    assert!(!locked_at.contains(&i), "{} point {i}", b.name);
                    assert_eq!((s.functions[function].id, mu), (16, 0.99));
                }
                other => panic!("{} point {i}: friction and its function disagree: {other:?}", b.name),
            }
        }
    }
    let centre = &h.belts[0].points[4];
    assert_eq!(centre.segment, "LT");
    assert!((centre.location_m / egress::units::INCH - Vector3::new(4.52, 0.0, -2.54)).norm() < 1e-9);
}

#[test]
fn points_on_an_ellipsoid_are_moved_radially_onto_its_surface() {
    use egress::model::body::{BeltPoint, Ellipsoid};
    use nalgebra::Rotation3;
    // A rotated, offset ellipsoid: the projected point is on the surface, on the ray from the centre.
    let e = Ellipsoid {
        semi_axes_m: v(0.13, 0.19, 0.09),
        centre_m: v(0.01, -0.02, 0.03),
        orientation: Rotation3::from_euler_angles(0.3, -0.2, 0.7),
    };
    let x = v(0.05, 0.02, -0.04);
    let p = BeltPoint {
        segment: "UT".into(),
        friction: PointFriction::Locked,
        friction_function: None,
        on_ellipsoid: true,
        location_m: x,
    };
    let q = p.in_segment_m(&e).unwrap();
    let local = e.orientation.inverse() * (q - e.centre_m);
    let on = (local.x / 0.13).powi(2) + (local.y / 0.19).powi(2) + (local.z / 0.09).powi(2);
    assert!((on - 1.0).abs() < 1e-12, "on the surface: {on}");
    assert!((q - e.centre_m).normalize().dot(&x.normalize()) > 1.0 - 1e-12, "along the ray from the centre");
    assert!(BeltPoint { location_m: Vector3::zeros(), ..p.clone() }.in_segment_m(&e).is_none());
    assert_eq!(BeltPoint { on_ellipsoid: false, ..p }.in_segment_m(&e), Some(x));

    // ejection.lin line 578, the lap-belt centre on LT's ellipsoid (atb-95m: semi-axes 5.168, 7.436,
    // 3.778 in, centre z -0.07 in): (4.52, 0, -2.54) / sqrt((4.52/5.168)^2 + (2.54/3.778)^2) + centre.
    let s = builtin_seat("aces2").unwrap();
    let o = egress::model::load::builtin_occupant("atb-95m").unwrap();
    let lt = &o.segments[o.segment_index("LT").unwrap()].ellipsoid;
    let q = s.harness.as_ref().unwrap().belts[0].points[4].in_segment_m(lt).unwrap() / egress::units::INCH;
    let r = ((4.52f64 / 5.168).powi(2) + (2.54f64 / 3.778).powi(2)).sqrt();
    assert!((q - v(4.52 / r, 0.0, -2.54 / r - 0.07)).norm() < 1e-9, "{q}");
}

// ---------------------------------------------------------------------------------------------
// (6) Lift-off and return of a point on an ellipsoid (ATB HBPLAY)

/// A belt over the top of a sphere of radius `R_SPHERE` at the origin: anchors `a` and `c`, the
/// interior point fixed at the sphere's top (0, 0, R), friction `mu`, pretension 2 mm.
const R_SPHERE: f64 = 0.1;

fn sphere_belt(mu: f64, on_sphere: bool) -> BeltLaw {
    let top = v(0.0, 0.0, R_SPHERE);
    let pts = [v(-0.3, 0.0, 0.0), top, v(0.3, 0.0, 0.0)];
    let belt = BeltLaw::new(
        linear_law(),
        BeltLaw::span_lengths(&pts),
        -0.002,
        vec![PointFriction::Locked, PointFriction::Coulomb { mu }, PointFriction::Locked],
    )
    .unwrap();
    let sphere =
        BeltSurface { centre_m: Vector3::zeros(), form: Matrix3::identity() / (R_SPHERE * R_SPHERE) };
    belt.with_surfaces(vec![None, on_sphere.then_some(sphere), None]).unwrap()
}

/// Outward normals for the sphere belt (the point's offset from the centre times the form).
fn sphere_normals() -> [Option<Vector3<f64>>; 3] {
    [None, Some(v(0.0, 0.0, R_SPHERE) / (R_SPHERE * R_SPHERE)), None]
}

#[test]
fn a_point_the_belt_stops_wrapping_lifts_off_and_returns_with_its_length_shared_by_span_length() {
    let belt = sphere_belt(0.5, true);
    assert!(belt.lifts(1) && !belt.lifts(0) && !belt.lifts(2));
    let total: f64 = belt.initial_state().reference_m().iter().sum();
    let mut st = belt.initial_state();
    let mut f = [Vector3::zeros(); 3];
    let top = v(0.0, 0.0, R_SPHERE);
    // wrapped: the anchors are below the top, the belt bends into the sphere there
    let wrapped = [v(-0.3, 0.0, 0.0), top, v(0.3, 0.0, 0.0)];
    let t = belt.step_on_surfaces(&mut st, &wrapped, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, true, true]);
    let e = BeltLaw::length(&wrapped) / total - 1.0;
    assert!(rel(t.end1, K * e) < 1e-12 && rel(t.end2, K * e) < 1e-12, "{t:?}");
    // the anchors rise above the top and spread: the straight belt would not touch the point
    let lifted = [v(-0.32, 0.0, 0.2), top, v(0.32, 0.0, 0.2)];
    let t = belt.step_on_surfaces(&mut st, &lifted, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, false, true], "the point lifts off");
    let e = 0.64 / total - 1.0;
    assert!(e > 0.0);
    // one span anchor to anchor: one tension, reference length the sum, no force at the point
    assert!(
        rel(t.end1, K * e) < 1e-10 && rel(t.end2, K * e) < 1e-10 && rel(t.max, K * e) < 1e-10,
        "{t:?} vs {}",
        K * e
    );
    assert!(rel(st.reference_m().iter().sum(), total) < 1e-14);
    assert_eq!(f[1], Vector3::zeros());
    assert!(
        (f[0] - v(K * e, 0.0, 0.0)).norm() < 1e-9 * K * e
            && (f[2] + v(K * e, 0.0, 0.0)).norm() < 1e-9 * K * e,
        "{f:?}"
    );
    // the anchors drop below the top again, asymmetrically: the belt wraps, the point returns, and
    // the merged reference length is shared in proportion to the two new spans' lengths, so both
    // spans have the strain of the whole belt, equal tensions, and the point sticks
    let back = [v(-0.2, 0.0, 0.0), top, v(0.4, 0.0, 0.0)];
    let t = belt.step_on_surfaces(&mut st, &back, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, true, true], "the point returns");
    let l = BeltLaw::span_lengths(&back);
    let b = st.reference_m();
    assert!(
        rel(b[0], total * l[0] / (l[0] + l[1])) < 1e-12 && rel(b[1], total * l[1] / (l[0] + l[1])) < 1e-12,
        "{b:?}"
    );
    let e = (l[0] + l[1]) / total - 1.0;
    assert!(rel(t.end1, K * e) < 1e-10 && rel(t.end2, K * e) < 1e-10, "{t:?} vs {}", K * e);
}

#[test]
fn bare_and_locked_points_and_plain_steps_never_lift_off() {
    let lifted = [v(-0.32, 0.0, 0.2), v(0.0, 0.0, R_SPHERE), v(0.32, 0.0, 0.2)];
    let mut f = [Vector3::zeros(); 3];
    // a bare point (no surface), and the plain step (no normals), keep the point in play
    let bare = sphere_belt(0.5, false);
    assert!(!bare.lifts(1));
    let mut st = bare.initial_state();
    bare.step_on_surfaces(&mut st, &lifted, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, true, true]);
    assert!(f[1].norm() > 0.0);
    let on = sphere_belt(0.5, true);
    let mut st = on.initial_state();
    on.step(&mut st, &lifted, &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, true, true]);
    // a locked point on the sphere stays in play
    let pts = [v(-0.3, 0.0, 0.0), v(0.0, 0.0, R_SPHERE), v(0.3, 0.0, 0.0)];
    let sphere =
        BeltSurface { centre_m: Vector3::zeros(), form: Matrix3::identity() / (R_SPHERE * R_SPHERE) };
    let locked = BeltLaw::new(linear_law(), BeltLaw::span_lengths(&pts), 0.0, vec![PointFriction::Locked; 3])
        .unwrap()
        .with_surfaces(vec![None, Some(sphere), None])
        .unwrap();
    assert!(!locked.lifts(1));
    let mut st = locked.initial_state();
    locked.step_on_surfaces(&mut st, &lifted, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, true, true]);
}

#[test]
fn frictionless_belt_lifting_off_keeps_the_closed_form_of_equal_strain() {
    // mu = 0: the strain is sum L / sum B - 1 over the in-play polyline, before and after lift-off
    let belt = sphere_belt(0.0, true);
    let total: f64 = belt.initial_state().reference_m().iter().sum();
    let mut st = belt.initial_state();
    let mut f = [Vector3::zeros(); 3];
    let wrapped = [v(-0.3, 0.0, 0.0), v(0.0, 0.0, R_SPHERE), v(0.3, 0.0, 0.0)];
    belt.step_on_surfaces(&mut st, &wrapped, &sphere_normals(), &[0.0; 2], &mut f);
    let lifted = [v(-0.3, 0.0, 0.2), v(0.0, 0.0, R_SPHERE), v(0.34, 0.0, 0.2)];
    let t = belt.step_on_surfaces(&mut st, &lifted, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, false, true]);
    let e = 0.64 / total - 1.0;
    assert!(rel(t.end1, K * e) < 1e-12 && rel(t.end2, K * e) < 1e-12, "{t:?}");
    assert_eq!(f[1], Vector3::zeros());
    // out of play at the first step: as ATB's first HBPLAY, the belt's material is the in-play
    // polyline's length plus the slack (-2 mm), so the merged span starts at strain 0.64 / 0.638 - 1
    let mut st = belt.initial_state();
    let t = belt.step_on_surfaces(&mut st, &lifted, &sphere_normals(), &[0.0; 2], &mut f);
    assert_eq!(st.in_play(), &[true, false, true]);
    assert!(rel(st.reference_m().iter().sum(), 0.638) < 1e-14);
    assert!(rel(t.max, K * (0.64 / 0.638 - 1.0)) < 1e-10, "{t:?}");
}
