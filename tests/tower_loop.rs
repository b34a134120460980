//! Issue 4, acceptance 5 (tower-test half): the loop on Table 1 statistics
//! (`egress::residual::tower`). Known-truth checks on synthetic Table 1 features (same rows, pulses and
//! Table 2 models; features from a known model plus Gaussian reading noise), then the real Table 1.

use egress::residual::augmented::{AugmentedModel, PhysParams};
use egress::residual::effects::Effect;
use egress::residual::tower::{curve, features, rows, run_tower_loop, TowerOptions, TowerRow};
use egress::units::INCH;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// Reading noise of the synthetic features: 3 ms on the turn times, 0.05 in on the displacements.
const SIGMA: [f64; 4] = [3e-3, 0.05 * INCH, 3e-3, 0.05 * INCH];

fn synthetic(seed: u64, phys: PhysParams) -> Vec<TowerRow> {
    let mut rs = rows(&TowerOptions::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for r in rs.iter_mut() {
        let f = features(&r.t, &curve(r, &AugmentedModel { base: r.model, phys }, &[]));
        for j in 0..4 {
            r.obs[j] = f[j] + Normal::new(0.0, SIGMA[j]).unwrap().sample(&mut rng);
        }
    }
    rs
}

/// The seeds whose loop names `effect`: accepted first, or in the ambiguous pair when nothing is
/// accepted; the held-out displacement error must fall whenever it is named.
fn identified(
    effect: &str,
    seeds: std::ops::Range<u64>,
    o: &TowerOptions,
    data: impl Fn(u64) -> Vec<TowerRow>,
) -> usize {
    let mut found = 0;
    for seed in seeds {
        let r = run_tower_loop(&data(seed), o).unwrap();
        eprintln!(
            "{effect} seed {seed}: verdict {} accepted {:?} ambiguous {:?} held-out {:.3} -> {:.3} in",
            r.verdict,
            r.accepted,
            r.ambiguous,
            r.heldout.before_m / INCH,
            r.heldout.after_m / INCH
        );
        let hit =
            r.accepted.first() == Some(&effect) || (r.accepted.is_empty() && r.ambiguous.contains(&effect));
        if hit {
            assert!(r.heldout.after_m < r.heldout.before_m, "seed {seed}: held-out error did not fall");
        }
        found += hit as usize;
    }
    found
}

/// Clean synthetic Table 1 (the declared model is the truth): something accepted in at most 2 of 20
/// seeds, and at least 18 of 20 end `clean`.
#[test]
fn clean_synthetic_table1_accepts_nothing() {
    let o = TowerOptions::default();
    let (mut accepted, mut clean) = (0, 0);
    for seed in 0..20 {
        let r = run_tower_loop(&synthetic(seed, PhysParams::default()), &o).unwrap();
        eprintln!(
            "clean seed {seed}: verdict {} accepted {:?} ambiguous {:?}",
            r.verdict, r.accepted, r.ambiguous
        );
        accepted += (!r.accepted.is_empty() || !r.ambiguous.is_empty()) as usize;
        clean += (r.verdict == "clean") as usize;
    }
    eprintln!("clean synthetic Table 1: accepted in {accepted} of 20, verdict clean {clean} of 20");
    assert!(accepted <= 2, "false positives {accepted} of 20");
    assert!(clean >= 18, "clean verdicts {clean} of 20");
}

/// Stiffening (beta = 1) in synthetic Table 1 features: identified first (or in the ambiguous pair)
/// in at least 8 of 10 seeds, and the held-out displacement error falls whenever it is accepted.
#[test]
fn stiffening_in_synthetic_table1_is_identified() {
    let o = TowerOptions::default();
    let mut phys = PhysParams::default();
    phys.set(Effect::Stiffening, &[1.0]);
    let found = identified("stiffening", 100..110, &o, |seed| synthetic(seed, phys));
    assert!(found >= 8, "identified {found} of 10");
}

/// The real Table 1: the baseline's systematic miss is the first-turn compression (model deeper than
/// Table 1 by more than 0.5 in on average, |t| > 5); whatever is accepted lowers chi2 and the held-out
/// displacement error. Numbers in validation/loop/tower/README.md.
#[test]
fn real_table1_loop() {
    let o = TowerOptions::default();
    let r = run_tower_loop(&rows(&o).unwrap(), &o).unwrap();
    let d1 = &r.misses[1];
    eprintln!(
        "verdict {} accepted {:?} d1 miss {:.2} in t {:.1}; chi2 {:.1} -> {:.1}; held-out {:.3} -> {:.3} in",
        r.verdict,
        r.accepted,
        d1.mean / INCH,
        d1.t,
        r.baseline.chi2,
        r.final_.chi2,
        r.heldout.before_m / INCH,
        r.heldout.after_m / INCH
    );
    assert!(d1.mean < -0.5 * INCH && d1.t < -5.0, "{d1:?}");
    // measured: `viscoelastic` accepted, systematic-miss p 1.2e-5 -> 0.43, held-out 1.084 -> 1.020 in
    let loading = ["viscoelastic", "quadratic_damping", "stiffening", "coulomb_friction"];
    assert!(r.accepted.first().is_some_and(|e| loading.contains(e)), "{:?}", r.accepted);
    assert!(
        r.baseline.systematic_p < 0.01 && r.final_.systematic_p > 0.01,
        "{} -> {}",
        r.baseline.systematic_p,
        r.final_.systematic_p
    );
    assert!(r.final_.chi2 < r.baseline.chi2);
    assert!(r.heldout.after_m < r.heldout.before_m);
}

/// Issue 11, acceptance 4: with Table 2's linear set as the declared model, the loop names `bottoming`
/// (the paper's two-slope spring, first-phase stiffness, jump and bottoming distance free) on the real
/// Table 1: it passes every gate in round 1 with its held-out displacement error below the baseline's
/// and its bottoming distance inside the measured stroke, and it is accepted (after
/// `quadratic_damping`, whose Delta BIC is lower in round 1); the final held-out error is below the
/// baseline's. Measured: accepted quadratic_damping, bottoming; held-out 1.135 -> 0.896 in
/// (`validation/loop/tower/README.md`).
#[test]
fn linear_baseline_names_bottoming() {
    use egress::lumped::model::ModelKind;
    let o = TowerOptions {
        baseline: ModelKind::Linear,
        library: Effect::library(ModelKind::Linear),
        ..TowerOptions::default()
    };
    let rs = rows(&o).unwrap();
    let r = run_tower_loop(&rs, &o).unwrap();
    eprintln!(
        "linear baseline: verdict {} accepted {:?}; held-out {:.3} -> {:.3} in",
        r.verdict,
        r.accepted,
        r.heldout.before_m / INCH,
        r.heldout.after_m / INCH
    );
    let c = r
        .candidates
        .iter()
        .find(|c| c.round == 1 && c.effect == Effect::Bottoming)
        .expect("bottoming is a candidate");
    assert_eq!(c.failed_gate, None, "{c:?}");
    let (before, after) = c.heldout_m.unwrap();
    assert!(after < before, "{before} -> {after}");
    // parameters: first-phase stiffness factor, dk, dbot [m]
    let dmax = rs.iter().fold(0.0f64, |m, x| m.max(-x.obs[1]));
    let p = &c.detail.params;
    assert!(p.len() == 3 && p[0] > 0.0 && p[1] > 0.0, "{p:?}");
    assert!(p[2] > 0.05 * dmax && p[2] < dmax, "{p:?}");
    assert!(r.accepted.contains(&"bottoming"), "{:?}", r.accepted);
    assert!(r.heldout.after_m < r.heldout.before_m);
    // the bilinear baseline never offers it
    let rb = run_tower_loop(&rows(&TowerOptions::default()).unwrap(), &TowerOptions::default()).unwrap();
    assert!(rb.candidates.iter().all(|c| c.effect != Effect::Bottoming));
}

/// Known truth for the linear baseline: synthetic Table 1 features from Table 2's *bilinear* models
/// (the paper's finding as data), Table 2's linear set declared. The loop accepts `bottoming` first in
/// at least 8 of 10 seeds, and the held-out displacement error falls whenever it does.
#[test]
fn linear_baseline_on_bilinear_truth_finds_bottoming() {
    use egress::lumped::model::ModelKind;
    let o = TowerOptions {
        baseline: ModelKind::Linear,
        library: Effect::library(ModelKind::Linear),
        ..TowerOptions::default()
    };
    // features of the bilinear truth (default options: Table 2's bilinear sets), declared linear
    let found = identified("bottoming", 200..210, &o, |seed| {
        let truth = synthetic(seed, PhysParams::default());
        let mut rs = rows(&o).unwrap();
        for (r, t) in rs.iter_mut().zip(&truth) {
            r.obs = t.obs;
        }
        rs
    });
    assert!(found >= 8, "identified {found} of 10");
}
