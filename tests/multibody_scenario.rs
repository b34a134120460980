//! Issue 3 acceptance on the full ATB occupant in the ACES II seat: settle (item 3), convergence and
//! method agreement (item 2), determinism (item 9), bad input (item 8).

use egress::outputs::simulate::simulate;
use egress::scenario::build::build;
use egress::scenario::settle::settle;
use egress::spec::scenario::ScenarioSpec;
use egress::studies::convergence::convergence;
use rayon::prelude::*;

fn default_spec() -> ScenarioSpec {
    ScenarioSpec::default_for("gebod-50m", "aces2")
}

#[test]
fn settled_occupant_is_at_rest_and_carried_by_seat_floor_and_belts() {
    for occ in ["gebod-50m", "atb-95m"] {
        let spec = ScenarioSpec::default_for(occ, "aces2");
        let sc = build(&spec, "test").unwrap();
        let (_, rep) = settle(&sc, spec.settle_max_s).unwrap();
        eprintln!("{occ}: {}", rep.verdict);
        assert!(rep.ran && rep.reached_rest, "{occ}: {}", rep.verdict);
        assert!(rep.require_rest(false).unwrap().is_none());
        let st = rep.stats.unwrap();
        assert!(st.cg_speed_m_s < 1e-3, "{occ}: C.G. speed {} m/s", st.cg_speed_m_s);
        assert!(st.support_error < 0.01, "{occ}: support {} N vs weight {} N", st.support_n, st.weight_n);
        // the feet on the floor carry part of the legs' weight, and less than all of it: the thighs
        // rest on the cushion (the legs from the hips down: thighs, shanks and feet)
        let occupant = egress::model::load::builtin_occupant(occ).unwrap();
        let legs: f64 = ["RUL", "RLL", "RF", "LUL", "LLL", "LF"]
            .iter()
            .map(|n| occupant.segments[occupant.segment_index(n).unwrap()].mass_kg)
            .sum::<f64>()
            / occupant.total_mass_kg();
        eprintln!("{occ}: floor share {:.3}, legs' share of the mass {legs:.3}", st.floor_share);
        assert!(st.floor_share > 0.0 && st.floor_share < legs, "{occ}: floor share {}", st.floor_share);
    }
}

#[test]
fn halving_the_step_and_exact_joints_change_the_cg_by_under_one_percent() {
    // The integrator's convergence on the default scenario without the windblast (measured: peak
    // 0.15 %, RMS 0.30 % and 0.34 % of the 0.10 m excursion). With the wind the GEBOD head strikes
    // the head pad at 0.08 s and the paths separate more: over the first 0.2 s the peak changes by
    // 0.02 % but the RMS is 1.2 % (dt/2) and 1.6 % (multibody), measured and reported in
    // validation/atb/README.md, not asserted here.
    let mut spec = default_spec();
    spec.wind = false;
    let c = convergence(&spec).unwrap();
    eprintln!("{}", serde_json::to_string_pretty(&c).unwrap());
    for cmp in &c.comparisons {
        assert!(cmp.peak_change < 0.01, "{}: peak changes {:.3} %", cmp.label, cmp.peak_change * 100.0);
        assert!(cmp.rms_of_peak < 0.01, "{}: RMS {:.3} % of peak", cmp.label, cmp.rms_of_peak * 100.0);
    }
    // the C.G. really moves (centimetres), and stays in the seat
    assert!(c.runs[0].peak_m > 0.01 && c.runs[0].peak_m < 0.2, "peak {}", c.runs[0].peak_m);
}

#[test]
fn same_scenario_same_bits_also_in_parallel() {
    let mut spec = default_spec();
    spec.duration_s = 0.1;
    let fp = |s: &egress::outputs::simulation::Simulation| {
        let mut v = s.record.fingerprint();
        v.extend(s.cg_disp_m.iter().map(|x| x.to_bits()));
        v.extend(s.lumbar.compression_n().iter().chain(&s.neck_cfc.axial_n()).map(|x| x.to_bits()));
        v.extend(s.head_accel_cfc_mps2.iter().flat_map(|a| a.iter()).map(|x| x.to_bits()));
        v
    };
    let a = fp(&simulate(&spec, "a").unwrap());
    let b = fp(&simulate(&spec, "b").unwrap());
    assert_eq!(a, b, "two serial runs differ");
    let par: Vec<Vec<u64>> = (0..2).into_par_iter().map(|_| fp(&simulate(&spec, "p").unwrap())).collect();
    assert!(par.iter().all(|p| *p == a), "parallel runs differ");
}

#[test]
fn scenario_bad_input_is_a_clear_error() {
    let mut spec = default_spec();
    let e = spec.set("belt_slak_in=1").unwrap_err().to_string();
    assert!(e.contains("belt_slak_in") && e.contains("unknown key"), "{e}");
    let e = spec.set("dt_s=abc").unwrap_err().to_string();
    assert!(e.contains("dt_s"), "{e}");
    let mut s2 = default_spec();
    s2.occupant = "nobody-50m".into();
    let e = build(&s2, "t").unwrap_err();
    assert_eq!(e.exit_code(), 2, "{e}");
    let mut s3 = default_spec();
    s3.cushion_scale = -1.0;
    let e = build(&s3, "t").unwrap_err().to_string();
    assert!(e.contains("cushion_scale"), "{e}");
    let mut s4 = default_spec();
    s4.pitch_deg.insert("XX".into(), 5.0);
    let e = build(&s4, "t").unwrap_err().to_string();
    assert!(e.contains("XX"), "{e}");
    // RON scenario with an unknown field: file, line and column
    let text = "(\n  occupant: \"gebod-50m\",\n  seat: \"aces2\",\n  dt: 1e-4,\n)";
    let e = egress::io::ron::parse_ron::<ScenarioSpec>("s.ron", text).unwrap_err().to_string();
    assert!(e.starts_with("s.ron:4:"), "{e}");
}

/// Issue 20 acceptance 2, the warning: an occupant that starts pressed into a seat plane (the Hybrid
/// III's estimated posture, unsettled, drives its upper torso into the ACES II back panel) is warned
/// about, naming the plane; the settled default is not. The oracle is statics: at rest in 1 g the
/// planes and belts share the weight, so no plane carries twice of it.
#[test]
fn an_occupant_starting_far_from_rest_is_warned_naming_the_plane() {
    let far = |n: &String| n.contains("far from rest");
    // the occupant file's own posture (an estimate, placed by hand): it starts in the back panel
    let mut spec = ScenarioSpec::default_for("hybrid3-50m", "aces2");
    spec.posture = Some("deck".into());
    spec.settle_s = 0.0;
    spec.duration_s = 0.002;
    let sim = simulate(&spec, "test").unwrap();
    let warned: Vec<&String> = sim.summary.notes.iter().filter(|n| far(n)).collect();
    assert!(warned.iter().any(|n| n.contains("`2 BACK PANEL.")), "{warned:?}");
    let start = &sim.summary.start;
    let back = start.planes.iter().find(|p| p.name.starts_with("2 BACK PANEL.")).unwrap();
    assert!(back.n > 2.0 * start.weight_n, "{back:?} vs weight {} N", start.weight_n);
    // seated by the `ejection` procedure it touches the planes instead: not far from rest, unsettled
    spec.posture = None;
    let sim = simulate(&spec, "test").unwrap();
    assert!(!sim.summary.notes.iter().any(far), "{:?}", sim.summary.notes);

    let mut spec = default_spec();
    spec.duration_s = 0.002;
    let sim = simulate(&spec, "test").unwrap();
    assert!(!sim.summary.notes.iter().any(far), "{:?}", sim.summary.notes);
    let start = &sim.summary.start;
    assert!(start.planes.iter().all(|p| p.n < 2.0 * start.weight_n), "{:?}", start.planes);
    assert!(start.planes.iter().map(|p| p.n).sum::<f64>() > 0.5 * start.weight_n, "{:?}", start.planes);
}
