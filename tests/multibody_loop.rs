//! Issue 4, acceptance 5 (multibody half), checked: the same steps as `validation/loop/multibody/run.sh`
//! (GEBOD 50th male in the tower seat on Table 1 pulses 5842, 5843, 5850, 0.3 s; the loop on the three
//! whole-body C.G. curves) must find the lumped model's missing mechanism again: `second_mode` first,
//! through every gate, and the final model must predict the held-out tests better than the baseline.
//! Run with deepest-point contacts, the point test at plane edges and every belt point in play (the
//! configuration these numbers were measured in).
//!
//! Measured (issue 12's settle: damped relaxation, exact check; the occupant at rest after 1.95 s,
//! C.G. 0.12 mm/s): `second_mode` accepted, held-out RMS 9.56 -> 9.39 mm; in round 2 nothing passes
//! (`separation` 9.39 -> 10.06 mm fails the held-out gate). Before issue 12 (the settle at the run's
//! step, 6 s, C.G. still at 0.39 mm/s) the loop also accepted `separation` and `belt_slack`, 9.64 ->
//! 6.82 mm (-29 %); that path went through a noise-model rebuild that raised the held-out error
//! (9.53 -> 10.99 mm) before `separation` brought it down. The loop now undoes such a rebuild, so the
//! held-out error of the reported model never exceeds that of the model as accepted.

use std::process::Command;

fn egress(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    assert!(out.status.success(), "egress {args:?}: {}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn multibody_cg_curves_through_the_loop() {
    let dir = std::env::temp_dir().join(format!("egress-mb-loop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut files = Vec::new();
    for (n, p) in [
        ("5842", "13.2,36.34,0.149,0.182"),
        ("5843", "15.5,45.5,0.170,0.169"),
        ("5850", "19.4,37.72,0.154,0.172"),
    ] {
        let out = dir.join(n);
        // the tower seat does not bring the occupant to rest within the default settle: go on anyway
        egress(&[
            "simulate",
            "--occupant",
            "gebod-50m",
            "--seat",
            "tower",
            "--tower",
            p,
            "--duration",
            "0.3",
            "--allow-unsettled",
            // the curves this test was written on: the occupant file's own posture, free settle
            "--posture",
            "deck",
            "--set",
            "contact_point=deepest",
            "--set",
            "plane_edges=point",
            "--set",
            "belt_lift_off=false",
            "--out",
            out.to_str().unwrap(),
        ]);
        let f = dir.join(format!("gebod-{n}.csv"));
        std::fs::copy(out.join("cg.csv"), &f).unwrap();
        files.push(f.to_str().unwrap().to_string());
    }
    let loop_out = dir.join("loop");
    let mut args: Vec<&str> = vec!["loop"];
    args.extend(files.iter().map(|s| s.as_str()));
    args.extend(["--weight-lb", "173.55", "--sigma-accel", "0.49", "--out", loop_out.to_str().unwrap()]);
    egress(&args);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(loop_out.join("loop.json")).unwrap()).unwrap();
    let accepted: Vec<&str> = r["accepted"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    let (before, after) =
        (r["heldout"]["before_m"].as_f64().unwrap(), r["heldout"]["after_m"].as_f64().unwrap());
    eprintln!("accepted {accepted:?}, held-out {:.2} -> {:.2} mm", before * 1e3, after * 1e3);
    assert_eq!(accepted.first(), Some(&"second_mode"));
    assert!(after < before, "held-out {before} -> {after}");
    // every accepted effect passed the held-out gate against the model before it, and the reported
    // model is the last one accepted (or its refit under a rebuilt noise model, kept only when it
    // predicts no worse): its held-out error is at most that gate's
    let last = r["candidates"]
        .as_array()
        .unwrap()
        .iter()
        .rfind(|c| c["effect"].as_str() == accepted.last().copied() && c["failed_gate"].is_null())
        .unwrap();
    assert!(after <= last["heldout_m"][1].as_f64().unwrap(), "{after} vs {last}");
    let _ = std::fs::remove_dir_all(&dir);
}
