//! End to end through the CLI: `egress paper` writes model curves in the CSV contract, `egress fit`
//! reads them back and recovers the Table 2 parameters that generated them (noise-free: to 1e-6), its
//! `--params-out` file runs in `egress lumped`, and `--json` carries the contract's fields.

use std::process::Command;

fn egress(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    assert!(out.status.success(), "egress {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn paper_curves_fit_back_to_table2() {
    let dir = std::env::temp_dir().join(format!("egress-roundtrip-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    egress(&["paper", "--out", d]);
    for f in [
        "table1_comparison.md",
        "table1_comparison.csv",
        "reproduction.json",
        "pulses.png",
        "table1_model_curves.png",
        "turns_scatter.png",
        "human_vs_dummy.png",
    ] {
        assert!(dir.join(f).metadata().unwrap().len() > 0, "{f} written");
    }
    let c1 = dir.join("curves/5842-tower-145lb.csv");
    let c2 = dir.join("curves/5843-tower-145lb.csv");
    let params = dir.join("fitted.ron");
    let json = egress(&[
        "fit",
        c1.to_str().unwrap(),
        c2.to_str().unwrap(),
        "--model",
        "bilinear",
        "--weight-lb",
        "145",
        "--json",
        "--params-out",
        params.to_str().unwrap(),
    ]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["model"], "bilinear");
    let p = &v["params"];
    let lbin = 4.4482216152605 / 0.0254;
    let rel = |x: &serde_json::Value, t: f64| (x.as_f64().unwrap() - t).abs() / t;
    assert!(rel(&p["k1_N_per_m"], 1000.0 * lbin) < 1e-6, "{p}");
    assert!(rel(&p["k2_N_per_m"], 2000.0 * lbin) < 1e-6, "{p}");
    assert!(rel(&p["dbot_m"], 1.25 * 0.0254) < 1e-6, "{p}");
    assert!(rel(&p["damping_ratio"], 0.30) < 1e-6, "{p}");
    assert!(v["rms_error_m"].as_f64().unwrap() < 1e-8);
    let out = egress(&["lumped", params.to_str().unwrap(), "--tower", "15.5,45.5,0.170,0.169"]);
    assert!(out.contains("peak compression"));
}

#[test]
fn simulate_writes_the_contract_that_fit_reads() {
    let dir = std::env::temp_dir().join(format!("egress-sim-roundtrip-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    egress(&["simulate", "--duration", "0.2", "--out", d]);
    for f in ["history.csv", "channels.json", "cg.csv", "summary.json", "cg.png", "loads.png"] {
        assert!(dir.join(f).metadata().unwrap().len() > 0, "{f} written");
    }
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["segments"], 16);
    assert_eq!(s["joints"], 15);
    assert_eq!(s["settle"]["reached_rest"], true, "{}", s["settle"]);
    assert!(s["settle"]["stats"]["cg_speed_m_s"].as_f64().unwrap() < 1e-3);
    // every history.csv column is described in channels.json, with the class on the filtered ones
    let header =
        std::fs::read_to_string(dir.join("history.csv")).unwrap().lines().next().unwrap().to_string();
    let ch: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("channels.json")).unwrap()).unwrap();
    let cols: Vec<&str> = ch.as_array().unwrap().iter().map(|c| c["column"].as_str().unwrap()).collect();
    assert_eq!(header.split(',').collect::<Vec<_>>(), cols);
    for (c, class) in [
        ("head_accel_resultant_cfc1000[g]", 1000),
        ("neck_tension_cfc600[N]", 600),
        ("lumbar_compression_cfc600[N]", 600),
        ("cg_disp_cfc180[m]", 180),
        ("belt_tension:lap belt_cfc60[N]", 60),
    ] {
        let e = ch
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["column"] == c)
            .unwrap_or_else(|| panic!("no column {c}"));
        assert_eq!(e["cfc"], class, "{c}");
    }
    // the ACES II run's C.G. moves away from the pan along the rail once the windblast acts, which no
    // lumped spring driven by the rail acceleration does: `fit` reads every sample of the contract and
    // its best spring explains none of the curve's variance over 0.2 s (R^2 < 0.5; measured -0.04 in
    // the seated `ejection` posture, the damping on its lower bound)
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args([
            "fit",
            dir.join("cg.csv").to_str().unwrap(),
            "--model",
            "linear",
            "--mass-kg",
            "78.72",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(matches!(out.status.code(), Some(0) | Some(1)), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["model"], "linear");
    let rows = std::fs::read_to_string(dir.join("cg.csv")).unwrap().lines().skip(1).count();
    assert_eq!(v["n_samples"].as_u64().unwrap() as usize, rows);
    assert!(v["r_squared"].as_f64().unwrap() < 0.5, "R^2 {}", v["r_squared"]);
}
