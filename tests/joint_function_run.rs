//! Measurement (ignored by default): the ATB 95th male in the ACES II seat without settle, the
//! shoulders' (RS, LS) resistance-torque peaks and their parts, next to ATB's figures.
//! Run: `cargo test --release --test joint_function_run -- --ignored --nocapture`.

use egress::forces::joint::{ElasticLaw, JointMotion};
use egress::outputs::simulate::simulate;
use egress::spec::scenario::ScenarioSpec;

/// ATB V.3 on ejection.lin, `|T|` peaks of RS and LS [N m] and their times [s], with the deck's wind
/// and without it (the peak tables of ATB's reference runs, `validation/atb/reference/README.md`).
const ATB_PEAKS: [(&str, f64, f64, f64, f64); 2] =
    [("RS", 161.5, 0.1690, 48.7, 0.2000), ("LS", 161.2, 0.1695, 48.8, 0.3830)];

/// Index and value of the largest `f(n)` over `n in 0..len`.
fn argmax(len: usize, f: impl Fn(usize) -> f64) -> (usize, f64) {
    (0..len).map(|n| (n, f(n))).fold((0, f64::MIN), |b, x| if x.1 > b.1 { x } else { b })
}

#[test]
#[ignore = "measurement: a 0.5 s ejection run; prints the shoulder torque peaks"]
fn aces2_shoulder_torque_peaks_next_to_atb() {
    let mut spec = ScenarioSpec::default_for("atb-95m", "aces2");
    spec.set("settle_s=0").unwrap();
    spec.set("settle_max_s=0").unwrap();
    let s = simulate(&spec, "measurement").unwrap();
    let (r, a) = (&s.record, &s.scenario.assembly);
    for (name, atb_nm, atb_t, nowind_nm, nowind_t) in ATB_PEAKS {
        let j = r.joint_names.iter().position(|n| n == name).unwrap();
        let (jr, jd) = (&a.joints()[j], &a.desc().joints[j]);
        let res = jd.resistance.as_ref().unwrap();
        // the joint's angles at each recorded sample, from the recorded poses
        let angles = |n: usize| {
            let (p, c) = (&r.bodies[jr.parent][n], &r.bodies[jr.child][n]);
            let m = JointMotion {
                parent: p.rotation * jd.frame_in_parent,
                child: c.rotation * jr.frame_in_child,
                omega_parent: p.omega,
                omega_child: c.omega,
            };
            res.torque(&m)
        };
        let flexure_nm = |n: usize| match &res.kind {
            ElasticLaw::BallTable { flexure, .. } => {
                let t = angles(n);
                flexure.magnitude(t.flexure, t.azimuth)
            }
            _ => f64::NAN,
        };
        let (nt, t_peak) = argmax(r.len(), |n| r.joint_torque_nm[j][n].norm());
        let (nf, f_peak) = argmax(r.len(), flexure_nm);
        let (nth, th_max) = argmax(r.len(), |n| angles(n).flexure);
        let (_, psi_max) = argmax(r.len(), |n| angles(n).torsion.abs());
        let deg = f64::to_degrees;
        println!(
            "{name}: |T| peak {t_peak:.1} N m at {:.4} s (flexure {:.1} deg, azimuth {:.1} deg, torsion {:.1} deg there); ATB {atb_nm} N m at {atb_t} s, without wind {nowind_nm} N m at {nowind_t} s",
            r.time_s[nt],
            deg(angles(nt).flexure),
            deg(angles(nt).azimuth),
            deg(angles(nt).torsion)
        );
        println!(
            "    E.7 flexure torque peak {f_peak:.1} N m at {:.4} s (flexure {:.1} deg, azimuth {:.1} deg); max flexure {:.1} deg at {:.4} s (azimuth {:.1} deg); max |torsion| {:.1} deg",
            r.time_s[nf],
            deg(angles(nf).flexure),
            deg(angles(nf).azimuth),
            deg(th_max),
            r.time_s[nth],
            deg(angles(nth).azimuth),
            deg(psi_max)
        );
        let at = |t: f64| r.time_s.iter().position(|x| *x >= t - 1e-9).unwrap_or(r.len() - 1);
        let series: Vec<String> =
            (0..=10).map(|k| format!("{:.0}", r.joint_torque_nm[j][at(0.05 * k as f64)].norm())).collect();
        println!("    |T| [N m] at t = 0, 0.05, .., 0.5 s: {}", series.join(", "));
        assert!(t_peak.is_finite() && f_peak.is_finite());
    }
    for n in &s.summary.notes {
        println!("note: {n}");
    }
}
