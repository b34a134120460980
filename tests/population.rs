//! The occupant population (issue 12, item 3): GEBOD's method recovered from GEBOD's own output,
//! ANSUR II percentiles, the accepted names and ranges, and the five population members settling and
//! running in the ACES II seat.

use std::process::Command;

use egress::io::ron::parse_ron;
use egress::outputs::simulate::simulate;
use egress::population::regression::{samples, Regression, Sample, GEBOD_50M_STATURE_IN, SEGMENT_FIELDS};
use egress::population::{generate, parse_name, Anthropometry, Sex};
use egress::spec::occupant::OccupantSpec;
use egress::spec::scenario::ScenarioSpec;

fn gebod_50m() -> OccupantSpec {
    parse_ron("gebod-50m.ron", include_str!("../occupants/gebod-50m.ron")).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Segment weights (R side) of a generated spec by right-side name.
fn weight(spec: &OccupantSpec, name: &str) -> f64 {
    spec.segments.iter().find(|s| s.name == name).unwrap().weight_lb.unwrap()
}

/// Acceptance 3(a): given the GEBOD 50th file's weight (173.55 lb, the sum of its segments) and stature,
/// the generator reproduces `occupants/gebod-50m.ron` (GEBOD's own output): every segment weight within
/// 3 %, the total within 1 %. The 50th male is one of the two male bodies the male regression passes
/// through, so this checks the whole chain (regression, mirroring, weight scaling, the RON schema), not
/// the regression's power to predict a body it has not seen: `female_leave_one_out` does that.
/// Moments, semi-axes and joint locations are compared too and printed.
#[test]
fn gebod_50m_reproduced_from_its_weight_and_stature() {
    let want = gebod_50m();
    let total: f64 = want.segments.iter().map(|s| s.weight_lb.unwrap()).sum();
    let a = Anthropometry::new(Sex::Male, total, GEBOD_50M_STATURE_IN, "GEBOD 50th", "test").unwrap();
    let got = generate(&a).unwrap();
    let got_total: f64 = got.segments.iter().map(|s| s.weight_lb.unwrap()).sum();
    assert!(rel(got_total, total) < 0.01, "total {got_total} lb vs {total} lb");
    let mut worst = [0.0f64; 4];
    for (g, w) in got.segments.iter().zip(&want.segments) {
        assert_eq!(g.name, w.name);
        let e = rel(g.weight_lb.unwrap(), w.weight_lb.unwrap());
        assert!(
            e < 0.03,
            "{}: weight {} lb vs GEBOD {} lb",
            g.name,
            g.weight_lb.unwrap(),
            w.weight_lb.unwrap()
        );
        let (gi, wi) = (g.principal_moments_lb_in_s2.unwrap(), w.principal_moments_lb_in_s2.unwrap());
        let (ga, wa) = (g.ellipsoid.semi_axes_in.unwrap(), w.ellipsoid.semi_axes_in.unwrap());
        let (gc, wc) = (g.ellipsoid.centre_in.unwrap(), w.ellipsoid.centre_in.unwrap());
        worst[0] = worst[0].max(e);
        for k in 0..3 {
            worst[1] = worst[1].max(rel(gi[k], wi[k]));
            worst[2] = worst[2].max(rel(ga[k], wa[k]));
            worst[3] = worst[3].max((gc[k] - wc[k]).abs());
        }
        assert_eq!(g.principal_axes_yaw_pitch_roll_deg, w.principal_axes_yaw_pitch_roll_deg, "{}", g.name);
    }
    let mut worst_joint = 0.0f64;
    for (g, w) in got.joints.iter().zip(&want.joints) {
        assert_eq!((g.name.as_str(), g.kind), (w.name.as_str(), w.kind));
        assert_eq!(g.resistance, w.resistance, "{}", g.name);
        for k in 0..3 {
            worst_joint = worst_joint
                .max((g.location_in_parent_in.unwrap()[k] - w.location_in_parent_in.unwrap()[k]).abs());
            worst_joint = worst_joint
                .max((g.location_in_child_in.unwrap()[k] - w.location_in_child_in.unwrap()[k]).abs());
        }
    }
    // the file's numbers have 2-4 decimals; the regression reproduces them to that
    assert!(
        worst[1] < 0.01 && worst[2] < 0.001 && worst[3] < 0.006 && worst_joint < 0.006,
        "{worst:?} {worst_joint}"
    );
    // the posture's root: placed as the hand-made template's (5.19, 0, -4.36 in)
    let r = got.posture.root_position_in.unwrap();
    assert!((r[0] - 5.19).abs() < 0.01 && r[1] == 0.0 && (r[2] + 4.36).abs() < 0.01, "root {r:?}");
    println!(
        "GEBOD 50th reproduced: weights {:.4} %, moments {:.3} %, semi-axes {:.4} %, centres {:.4} in, joints {:.4} in (worst)",
        worst[0] * 100.0,
        worst[1] * 100.0,
        worst[2] * 100.0,
        worst[3],
        worst_joint
    );
}

fn females() -> Vec<Sample> {
    samples().unwrap().into_iter().filter(|s| s.sex == Sex::Female).collect()
}

/// GEBOD's method, checked against GEBOD bodies it was not fitted to: each female GEBOD body predicted
/// by the regression fitted to the other seven: segment weights within 3 % (after scaling to the body
/// weight, as `generate` does; the total is then exact), every semi-axis, ellipsoid centre and joint
/// location within 0.001 in (GEBOD's female geometry is exactly linear in stature and weight).
#[test]
fn female_leave_one_out() {
    let f = females();
    assert_eq!(f.len(), 8);
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for (i, held) in f.iter().enumerate() {
        let rest: Vec<&Sample> = f.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, s)| s).collect();
        let reg = Regression::fit(Sex::Female, &rest).unwrap();
        let p = reg.at(held.stature_in, held.weight_lb);
        let count = |k: &str| {
            if k == "seg:LT" || k == "seg:CT" || k == "seg:UT" || k == "seg:N" || k == "seg:H" {
                1.0
            } else {
                2.0
            }
        };
        let sum: f64 = p.iter().filter(|(k, _)| k.starts_with("seg:")).map(|(k, v)| count(k) * v[0]).sum();
        for (key, truth) in &held.values {
            let v = &p[key];
            if key.starts_with("seg:") {
                let w = v[0] * held.weight_lb / sum;
                let e = rel(w, truth[0]);
                assert!(e < 0.03, "{}: {key} weight {w} vs GEBOD {}", held.body, truth[0]);
                worst.0 = worst.0.max(e);
                for k in 4..SEGMENT_FIELDS {
                    let d = (v[k] - truth[k]).abs();
                    assert!(d < 1e-3, "{}: {key} field {k}: {} vs GEBOD {}", held.body, v[k], truth[k]);
                    worst.1 = worst.1.max(d);
                }
            } else {
                for k in 0..6 {
                    let d = (v[k] - truth[k]).abs();
                    assert!(d < 1e-3, "{}: {key} field {k}: {} vs GEBOD {}", held.body, v[k], truth[k]);
                    worst.2 = worst.2.max(d);
                }
            }
        }
    }
    println!(
        "female leave-one-out: weights {:.3} %, ellipsoids {:.1e} in, joints {:.1e} in (worst)",
        worst.0 * 100.0,
        worst.1,
        worst.2
    );
}

/// ANSUR II percentiles against the survey's published summary values: the men's 5th/50th/95th
/// percentile weights 64.4/84.6/110.7 kg and statures 1648/1755/1870 mm (issue 12; the ANSUR II
/// release notes), the women's 5th percentile 51.3 kg, 1525 mm.
#[test]
fn ansur_percentiles() {
    for (sex, p, mm, kg) in [
        (Sex::Male, 5.0, 1648.0, 64.4),
        (Sex::Male, 50.0, 1755.0, 84.6),
        (Sex::Male, 95.0, 1870.0, 110.7),
        (Sex::Female, 5.0, 1525.0, 51.3),
    ] {
        let a = Anthropometry::percentile(sex, p, "test").unwrap();
        assert!((a.stature_in * 25.4 - mm).abs() < 0.5, "{p}: {} mm", a.stature_in * 25.4);
        assert!((a.weight_lb * 0.45359237 - kg).abs() < 0.05, "{p}: {} kg", a.weight_lb * 0.45359237);
    }
    // the seat range's ends: 103 lb is the women's 1st percentile weight, 245 lb the men's 95th
    let f1 = Anthropometry::percentile(Sex::Female, 1.0, "test").unwrap();
    assert!((f1.weight_lb - 103.0).abs() < 0.5, "{}", f1.weight_lb);
}

#[test]
fn occupant_names() {
    assert!(parse_name("gebod-50m").is_none());
    assert!(parse_name("occupants/x.ron").is_none());
    let a = parse_name("male:245lb:74in").unwrap().unwrap();
    assert_eq!((a.sex, a.weight_lb, a.stature_in), (Sex::Male, 245.0, 74.0));
    let b = parse_name("female:47kg:152cm").unwrap().unwrap();
    assert!((b.weight_lb - 47.0 / 0.45359237).abs() < 1e-9 && (b.stature_in - 152.0 / 2.54).abs() < 1e-9);
    let c = parse_name("female-5").unwrap().unwrap();
    assert_eq!(c, Anthropometry::percentile(Sex::Female, 5.0, "x").unwrap());
    for bad in ["female-0", "male-100", "male:300lb:70in", "female:103lb:80in", "male:80kg", "male:180:70in"]
    {
        let e = parse_name(bad).unwrap().unwrap_err();
        assert_eq!(e.exit_code(), 2, "{bad}: {e}");
    }
}

/// Out-of-range sizes exit 2 with a message naming the range; a good one writes a file that loads.
#[test]
fn occupant_command() {
    let dir = std::env::temp_dir().join(format!("egress-population-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("o.ron");
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    let r = run(&[
        "occupant",
        "--sex",
        "female",
        "--weight-lb",
        "80",
        "--stature-in",
        "60",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("85-200 lb"), "{err}");
    assert!(!out.exists());
    // inside the range, but a combination the regressions give no rigid body for: exit 2 naming the
    // size and the segment (before: the message named `--occupant` and read as a range error)
    let r = run(&[
        "occupant",
        "--sex",
        "male",
        "--weight-lb",
        "118",
        "--stature-in",
        "62.17",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    for n in ["118.00 lb with stature 62.17 in", "principal_moments", "combination of weight and stature"] {
        assert!(err.contains(n), "`{n}` missing: {err}");
    }
    assert!(!out.exists());
    let r = run(&["occupant", "--sex", "male", "--percentile", "95", "--out", out.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let o = egress::model::load::load_occupant(&out).unwrap();
    let a = Anthropometry::percentile(Sex::Male, 95.0, "x").unwrap();
    // segment weights are written to 1e-6 lb: the 15 add up to the body weight within 1e-5 lb
    assert!((o.total_mass_kg() / 0.45359237 - a.weight_lb).abs() < 1e-5);
    let spec = generate(&a).unwrap();
    assert!(weight(&spec, "UT") > weight(&gebod_50m(), "UT"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Acceptance 3(b): the 5th female, 50th and 95th male, and the seat range's ends (103 lb female at
/// the women's 5th percentile stature, 245 lb male at the men's 95th) settle at 1 g in the ACES II seat
/// (the settle's own rest check) and run its pulse (the first 0.15 s here, the full run in
/// `validation/population/run.sh`).
#[test]
fn population_settles_and_runs_in_aces2() {
    for name in ["female-5", "male-50", "male-95", "female:103lb:60.0in", "male:245lb:73.6in"] {
        let mut spec = ScenarioSpec::default_for(name, "aces2");
        spec.duration_s = 0.15;
        let s = simulate(&spec, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(s.settle.reached_rest, "{name}: {}", s.settle.verdict);
        let peak = s.summary.peak_cg_compression_m;
        assert!(peak.is_finite() && peak > 0.0, "{name}: peak {peak}");
    }
}

/// The committed population files are what the generator writes today (regenerated by
/// `validation/population/run.sh`; same bits every run).
#[test]
fn committed_population_files_are_current() {
    for (file, name) in [
        ("female-5", "female-5"),
        ("male-50", "male-50"),
        ("male-95", "male-95"),
        ("female-103lb", "female:103lb:60.0in"),
        ("male-245lb", "male:245lb:73.6in"),
    ] {
        let a = parse_name(name).unwrap().unwrap();
        let text = egress::population::generate::to_ron(&a, &generate(&a).unwrap()).unwrap();
        let path = format!("{}/occupants/population/{file}.ron", env!("CARGO_MANIFEST_DIR"));
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            text,
            "{path} is stale: run validation/population/run.sh"
        );
    }
}

/// The heavy end of the population in the tower seat: after the settle the occupant is re-posed with
/// every pin joint's hinge axes laid together exactly (an impulse joint holds them only to its solver
/// tolerance: the 95th male's knee was left 1.007e-4 rad off, and the re-posed assembly was refused
/// at Assembly::new's 1e-4 rad). The run must start, and its pin axes must agree to round-off.
#[test]
fn heavy_occupants_re_pose_in_the_tower_seat() {
    use egress::scenario::build::build;
    use egress::scenario::settle::settle;
    for name in ["male-95", "male:245lb:73.6in"] {
        let mut spec = ScenarioSpec::default_for(name, "tower");
        spec.duration_s = 0.01;
        spec.allow_unsettled = true;
        let sc = build(&spec, name).unwrap();
        let (settled, _) = settle(&sc, spec.settle_max_s).unwrap_or_else(|e| panic!("{name}: {e}"));
        let a = &settled.assembly;
        for (j, d) in a.joints().iter().zip(&a.desc().joints) {
            if let Some(axis) = d.pin_axis {
                let (bp, bc) = (&a.desc().bodies[j.parent], &a.desc().bodies[j.child]);
                let ap = bp.orientation * d.frame_in_parent * axis;
                let ac = bc.orientation * j.frame_in_child * axis;
                assert!(ap.cross(&ac).norm() < 1e-9, "{name}: joint {}: {:e}", d.name, ap.cross(&ac).norm());
            }
        }
    }
}
