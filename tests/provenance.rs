//! Issue 12, item 6 and acceptance 6: `summary.json` (simulate) and `summary.csv` (sweep) record the
//! egress version, every input file with its SHA-256, every `--set` value and the pulse source. The
//! hashes change when an input changes and not otherwise; they agree with coreutils' `sha256sum`
//! (an independent implementation).

use std::path::{Path, PathBuf};
use std::process::Command;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("egress-provenance-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn sha256sum(p: &Path) -> String {
    let out = Command::new("sha256sum").arg(p).output().expect("sha256sum (coreutils)");
    String::from_utf8_lossy(&out.stdout).split_whitespace().next().unwrap().to_string()
}

fn pulse_csv(peak_g: f64) -> String {
    let mut s = String::from("time[s],seat_accel[g]\n");
    for i in 0..=40 {
        let t = i as f64 * 1e-3;
        s.push_str(&format!("{t},{}\n", peak_g * (t / 0.04)));
    }
    s
}

/// Run simulate on `scenario` and `pulse`; the provenance of its summary.json.
fn provenance(scenario: &Path, pulse: &Path, out: &Path) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["simulate", "--scenario", scenario.to_str().unwrap(), "--pulse", pulse.to_str().unwrap()])
        .args(["--no-settle", "--set", "belt_slack_in=0.5", "--set", "cushion_scale=0.9", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    s["provenance"].clone()
}

fn hash(p: &serde_json::Value, role: &str) -> String {
    let f = p["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["role"] == role)
        .unwrap_or_else(|| panic!("no {role}: {p}"));
    f["sha256"].as_str().unwrap().to_string()
}

#[test]
fn hashes_follow_the_inputs_and_nothing_else() {
    let d = dir("simulate");
    let scenario = d.join("s.ron");
    let pulse = d.join("p.csv");
    std::fs::write(&scenario, "(occupant: \"gebod-50m\", seat: \"tower\", duration_s: 0.01)\n").unwrap();
    std::fs::write(&pulse, pulse_csv(10.0)).unwrap();
    let a = provenance(&scenario, &pulse, &d.join("a"));
    assert_eq!(a["egress_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(a["set"], serde_json::json!(["belt_slack_in=0.5", "cushion_scale=0.9"]));
    assert!(a["pulse_source"].as_str().unwrap().contains("p.csv"), "{a}");
    assert_eq!(hash(&a, "scenario"), sha256sum(&scenario));
    assert_eq!(hash(&a, "pulse"), sha256sum(&pulse));
    // built-ins are hashed from the text compiled in: the repository's files
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert_eq!(hash(&a, "occupant"), sha256sum(&root.join("occupants/gebod-50m.ron")));
    assert_eq!(hash(&a, "seat"), sha256sum(&root.join("seats/tower.ron")));

    // the same inputs again: the same provenance
    assert_eq!(provenance(&scenario, &pulse, &d.join("b")), a);
    // a changed pulse: only the pulse hash changes
    std::fs::write(&pulse, pulse_csv(11.0)).unwrap();
    let c = provenance(&scenario, &pulse, &d.join("c"));
    assert_ne!(hash(&c, "pulse"), hash(&a, "pulse"));
    for role in ["scenario", "occupant", "seat"] {
        assert_eq!(hash(&c, role), hash(&a, role), "{role}");
    }
    // a changed scenario file (one more comment line): only its hash changes
    std::fs::write(
        &scenario,
        "// tower what-if\n(occupant: \"gebod-50m\", seat: \"tower\", duration_s: 0.01)\n",
    )
    .unwrap();
    let e = provenance(&scenario, &pulse, &d.join("e"));
    assert_ne!(hash(&e, "scenario"), hash(&c, "scenario"));
    for role in ["pulse", "occupant", "seat"] {
        assert_eq!(hash(&e, role), hash(&c, role), "{role}");
    }
    assert_eq!(hash(&e, "scenario"), sha256sum(&scenario));
}

#[test]
fn sweep_summary_records_its_provenance() {
    let d = dir("sweep");
    let scenario = d.join("s.ron");
    std::fs::write(
        &scenario,
        "(occupant: \"gebod-50m\", seat: \"tower\", duration_s: 0.01, settle_s: 0.0)\n",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["sweep", "--scenario", scenario.to_str().unwrap(), "--set", "belt_slack_in=0.25"])
        .args(["--vary", "pulse_scale=0.9,1.1", "--out"])
        .arg(d.join("out"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(d.join("out/summary.csv")).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for needle in [
        format!("# egress_version: {}", env!("CARGO_PKG_VERSION")),
        format!("# input: scenario {} sha256={}", scenario.display(), sha256sum(&scenario)),
        format!(
            "# input: seat seats/tower.ron (built-in) sha256={}",
            sha256sum(&root.join("seats/tower.ron"))
        ),
        "# set: belt_slack_in=0.25".to_string(),
        "# vary: pulse_scale=0.9,1.1".to_string(),
        "# pulse_source: the seat file's own pulse".to_string(),
    ] {
        assert!(text.contains(&needle), "summary.csv lacks `{needle}`:\n{text}");
    }
}

/// A population occupant (`female-5`, no file behind it) is recorded by name with the hash of the
/// occupant file it generates: the same for the same name, different for another size.
#[test]
fn population_occupants_are_recorded_by_the_file_they_generate() {
    use egress::scenario::provenance::Provenance;
    use egress::spec::scenario::ScenarioSpec;
    let of = |name: &str| {
        let spec = ScenarioSpec::default_for(name, "aces2");
        let p = Provenance::of::<&Path>(&spec, &[], &[]).unwrap();
        p.inputs.into_iter().find(|f| f.role == "occupant").unwrap()
    };
    let a = of("female-5");
    assert!(a.path.starts_with("female-5 (generated"), "{}", a.path);
    assert_eq!(a.sha256.len(), 64);
    assert_eq!(a.sha256, of("female-5").sha256);
    assert_ne!(a.sha256, of("male-95").sha256);
    let built = egress::population::parse_name("female-5").unwrap().unwrap();
    let text =
        egress::population::generate::to_ron(&built, &egress::population::generate(&built).unwrap()).unwrap();
    let path = dir("population").join("female-5.ron");
    std::fs::write(&path, text).unwrap();
    assert_eq!(a.sha256, sha256sum(&path), "the hash of the file `egress occupant` would write");
}
