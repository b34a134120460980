//! Issue 12, item 1 and acceptance 2: `egress sweep` and `egress merge`. Shards 1/4..4/4 merged give
//! the same `summary.csv` bytes as one unsharded run; an interrupted sweep resumed gives them too; so
//! does another thread count. Pulse-only keys share one settle. A short scenario keeps it quick.
//! `merge` checks every shard whole before it writes anything (a cut row, a NaN, another sweep, a run
//! in two shards are refused naming the shard's file and line) and writes only into its own folders.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use egress::scenario::build::build;
use egress::scenario::settle::settle_key;
use egress::spec::scenario::ScenarioSpec;
use egress::sweep::design::{latin_hypercube, Design, Factor, Hypercube, Range, Shard};
use egress::sweep::summary::{header, row, Metrics};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("egress-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn egress(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    assert!(out.status.success(), "egress {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A small sweep: 2 cushion scales (2 settles) x 3 pulse scales (pulse only), 30 ms of pulse.
fn sweep(out: &Path, extra: &[&str]) -> String {
    let o = out.to_str().unwrap();
    let mut args = vec![
        "sweep",
        "--duration",
        "0.03",
        "--vary",
        "cushion_scale=1,0.8",
        "--vary",
        "pulse_scale=0.9,1,1.1",
        "--out",
        o,
    ];
    args.extend_from_slice(extra);
    egress(&args)
}

fn summary(d: &Path) -> Vec<u8> {
    std::fs::read(d.join("summary.csv")).unwrap()
}

#[test]
fn shards_merged_resumed_and_threaded_give_the_bytes_of_one_run() {
    let whole = dir("whole");
    let said = sweep(&whole, &["--jobs", "2"]);
    // 6 runs, 2 settles: the pulse scale does not re-settle
    assert!(said.contains("6 runs") && said.contains("2 settles"), "{said}");
    let one = summary(&whole);
    let text = String::from_utf8(one.clone()).unwrap();
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with('r')).collect();
    assert_eq!(rows.len(), 6, "{text}");
    assert!(rows.iter().all(|r| r.contains(",ok,at_rest,")), "{text}");
    // the inputs are in the rows, in design order (first factor slowest)
    assert!(rows[0].starts_with("r0001,1,0.9,") && rows[5].starts_with("r0006,0.8,1.1,"), "{text}");
    // the pulse scale moves the results: a larger pulse compresses the C.G. more
    let col = |r: &str, name: &str| -> f64 {
        let header = text.lines().find(|l| l.starts_with("id,")).unwrap();
        let i = header.split(',').position(|c| c == name).unwrap();
        r.split(',').nth(i).unwrap().parse().unwrap()
    };
    assert!(col(rows[2], "peak_cg_compression[mm]") > col(rows[0], "peak_cg_compression[mm]"));

    let mut shards = Vec::new();
    for i in 1..=4 {
        let d = dir(&format!("shard{i}"));
        sweep(&d, &["--shard", &format!("{i}/4"), "--jobs", "1"]);
        shards.push(d);
    }
    let merged = dir("merged");
    let mut args: Vec<&str> = vec!["merge"];
    args.extend(shards.iter().map(|d| d.to_str().unwrap()));
    args.extend(["--out", merged.to_str().unwrap()]);
    egress(&args);
    assert_eq!(summary(&merged), one, "merged shards differ from one run");
    // the same picture from the same summary (plots are drawn deterministically)
    let png = |d: &Path| std::fs::read(d.join("summary.png")).unwrap();
    assert_eq!(png(&merged), png(&whole), "the merged sweep's summary.png differs");

    // interrupted: drop two finished runs and the summary, then resume
    std::fs::remove_file(whole.join("rows/r0002.csv")).unwrap();
    std::fs::remove_file(whole.join("rows/r0005.csv")).unwrap();
    std::fs::remove_file(whole.join("summary.csv")).unwrap();
    let said = sweep(&whole, &["--jobs", "1"]);
    assert!(said.contains("4 done before"), "{said}");
    assert_eq!(summary(&whole), one, "resumed sweep differs");

    // a missing shard is an error naming the missing runs
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["merge", shards[0].to_str().unwrap(), "--out", dir("partial").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("runs missing"));
}

#[test]
fn another_sweep_in_the_same_folder_is_refused_and_a_bad_key_named() {
    let d = dir("other");
    let o = d.to_str().unwrap();
    egress(&["sweep", "--no-settle", "--duration", "0.01", "--vary", "pulse_scale=1", "--out", o]);
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["sweep", "--no-settle", "--duration", "0.01", "--vary", "pulse_scale=2", "--out", o])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("another sweep"));
    let out = Command::new(env!("CARGO_BIN_EXE_egress"))
        .args(["sweep", "--vary", "cushion_scal=1,2", "--out", dir("bad").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cushion_scal"));
}

#[test]
fn a_folder_in_use_by_a_live_sweep_is_refused_a_stale_lock_taken_and_another_shard_refused() {
    let d = dir("lock");
    let o = d.to_str().unwrap();
    let args = ["sweep", "--no-settle", "--duration", "0.01", "--vary", "pulse_scale=1,2", "--out", o];
    egress(&args);
    let lock = d.join("sweep.lock");
    assert!(!lock.exists(), "a finished sweep leaves no lock");
    let before = std::fs::read(d.join("summary.csv")).unwrap();
    // held by a live process (this test)
    std::fs::write(&lock, format!("{}\n", std::process::id())).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(
        msg.contains("in use by another sweep") && msg.contains(&std::process::id().to_string()),
        "{msg}"
    );
    // left by a process that is gone: taken over, and removed at the end
    std::fs::write(&lock, "4000000000\n").unwrap();
    egress(&args);
    assert!(!lock.exists());
    assert_eq!(std::fs::read(d.join("summary.csv")).unwrap(), before);
    // shard 2 of 2 into shard 1's folder: refused, the folder as it was
    let s = dir("shard-into-other");
    let so = s.to_str().unwrap();
    let shard = |i: &str| {
        Command::new(env!("CARGO_BIN_EXE_egress"))
            .args(["sweep", "--no-settle", "--duration", "0.01", "--vary", "pulse_scale=1,2", "--shard", i])
            .args(["--out", so])
            .output()
            .unwrap()
    };
    assert!(shard("1/2").status.success());
    let first = std::fs::read(s.join("summary.csv")).unwrap();
    let out = shard("2/2");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("another shard's folder"));
    assert_eq!(std::fs::read(s.join("summary.csv")).unwrap(), first);
}

#[test]
fn resume_checks_every_done_row_and_names_a_damaged_one() {
    let d = dir("resume-check");
    let o = d.to_str().unwrap();
    let args = ["sweep", "--no-settle", "--duration", "0.01", "--vary", "pulse_scale=1,2", "--out", o];
    egress(&args);
    let whole = std::fs::read(d.join("summary.csv")).unwrap();
    let row = d.join("rows").join("r0001.csv");
    let good = std::fs::read_to_string(&row).unwrap();
    let resumed = |text: &str| {
        std::fs::write(&row, text).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
    };
    // cut short (the last cells and the line end gone)
    let (code, msg) = resumed(&good[..good.len() / 2]);
    assert_eq!(code, Some(2), "{msg}");
    assert!(msg.contains("rows/r0001.csv:1"), "{msg}");
    // a number edited, the format kept: only the checksum sees it
    let cells: Vec<&str> = good.trim_end().split(',').collect();
    let j = cells.iter().rposition(|c| c.parse::<f64>().is_ok_and(|x| x != 0.0)).unwrap();
    let mut edited: Vec<String> = cells.iter().map(|c| c.to_string()).collect();
    edited[j] = format!("{}", edited[j].parse::<f64>().unwrap() * 2.0);
    let (code, msg) = resumed(&(edited.join(",") + "\n"));
    assert_eq!(code, Some(2), "{msg}");
    assert!(msg.contains("checksum") && msg.contains("r0001"), "{msg}");
    // another run's value of the varied key
    let (code, msg) = resumed(&good.replacen(",1,", ",2,", 1));
    assert_eq!(code, Some(2), "{msg}");
    assert!(msg.contains("pulse_scale"), "{msg}");
    // restored, the resume gives the same bytes; a deleted row is run again
    resumed(&good);
    assert_eq!(std::fs::read(d.join("summary.csv")).unwrap(), whole);
    std::fs::remove_file(&row).unwrap();
    egress(&args);
    assert_eq!(std::fs::read(d.join("summary.csv")).unwrap(), whole);
}

#[test]
fn settle_key_ignores_pulse_only_keys_and_sees_pre_pulse_ones() {
    let key = |kv: &[&str]| {
        let mut s = ScenarioSpec::default_for("gebod-50m", "aces2");
        kv.iter().for_each(|k| s.set(k).unwrap());
        let sc = build(&s, "t").unwrap();
        settle_key(&sc, s.settle_max_s)
    };
    let base = key(&[]);
    // the `ejection` posture settles with the harness off and fits it afterwards: the belt slack
    // does not enter its settle
    for pulse_only in [
        "pulse_scale=1.2",
        "duration_s=0.2",
        "wind=false",
        "seat_rotation=false",
        "contact_point=deepest",
        "belt_slack_in=1",
    ] {
        assert_eq!(key(&[pulse_only]), base, "{pulse_only} re-settles");
    }
    for pre in ["cushion_scale=0.8", "dt_s=5e-5", "settle_damping_per_s=6", "pitch.H_deg=5", "posture=deck"] {
        assert_ne!(key(&[pre]), base, "{pre} shares the settle");
    }
    // in the `deck` posture the harness settles with the occupant
    let deck = key(&["posture=deck"]);
    assert_ne!(
        key(&["posture=deck", "belt_slack_in=1"]),
        deck,
        "belt slack shares the deck posture's settle"
    );
}

#[test]
fn design_full_factorial_and_latin_hypercube() {
    let f = |k: &str, v: &[&str]| Factor { key: k.into(), values: v.iter().map(|s| s.to_string()).collect() };
    let d = Design::new(&[f("a", &["1", "2"]), f("b", &["x", "y", "z"])], None).unwrap();
    let cells: Vec<String> = d.runs.iter().map(|r| format!("{}{}", r.values[0].1, r.values[1].1)).collect();
    assert_eq!(cells, ["1x", "1y", "1z", "2x", "2y", "2z"]);
    // shards partition the runs
    let mut ids: Vec<usize> = Vec::new();
    for i in 1..=4 {
        ids.extend(Shard { index: i, count: 4 }.select(&d.runs).iter().map(|r| r.id));
    }
    assert_eq!(ids, (1..=6).collect::<Vec<_>>());
    // Latin hypercube: each of n strata of each dimension holds exactly one point; seeded
    let n = 17;
    let p = latin_hypercube(42, n, 3);
    for j in 0..3 {
        let mut strata: Vec<usize> = p.iter().map(|x| (x[j] * n as f64).floor() as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>(), "dimension {j}");
    }
    assert_eq!(p, latin_hypercube(42, n, 3));
    assert_ne!(p, latin_hypercube(43, n, 3));
    let cube = Hypercube {
        seed: 1,
        samples: 4,
        ranges: vec![Range { key: "cushion_scale".into(), min: 0.5, max: 1.5 }],
    };
    let d = Design::new(&[f("a", &["1", "2"])], Some(&cube)).unwrap();
    assert_eq!(d.runs.len(), 8);
    assert_eq!(d.keys, ["a", "cushion_scale"]);
    assert!(d.runs.iter().all(|r| (0.5..=1.5).contains(&r.values[1].1.parse::<f64>().unwrap())));
}

/// A hand-made 4-run sweep (2 x 2 design) split into shard folders, without simulating: the header a
/// sweep writes (`#` provenance lines with `# runs: 4`, then the column names) and the rows
/// `summary::row` writes, run 4 a failed run (status `error: ...`, its metrics empty). Shard `i`
/// holds the runs of `groups[i]`. Returns the unsharded `summary.csv` and the shard folders.
fn fixture(name: &str, groups: &[&[usize]]) -> (String, Vec<PathBuf>) {
    let f = |k: &str, v: &[&str]| Factor { key: k.into(), values: v.iter().map(|s| s.to_string()).collect() };
    let design =
        Design::new(&[f("belt_slack_in", &["0", "1"]), f("cushion_scale", &["0.8", "1.2"])], None).unwrap();
    let head = format!(
        "# egress sweep summary\n# egress_version: {}\n# vary: belt_slack_in=0,1\n# vary: cushion_scale=0.8,1.2\n# runs: 4\n{}",
        env!("CARGO_PKG_VERSION"),
        header(&design.keys)
    );
    let line = |id: usize| {
        let x = id as f64;
        let outcome = if id == 4 {
            Err("simulation diverged at t = 0.0001 s in LT: speed 4.8e3 m/s, above 100 m/s".to_string())
        } else {
            Ok(Metrics {
                settle: "at_rest",
                settle_s: 1.2 + x,
                peak_cg_compression_m: 0.002 * x,
                time_of_peak_s: 0.03 + 0.001 * x,
                peak_pan_force_n: 13000.0 + x,
                peak_belt_tension_n: 4000.0 + x,
                lumbar_compression_n: 3000.0 + x,
                lumbar_tension_n: 500.0 + x,
                neck_tension_n: 3200.0 + x,
                neck_compression_n: 1350.0 + x,
                nij: 0.5 + 0.01 * x,
                head_accel_g: 170.0 + x,
                hic15: 1600.0 + x,
                dri: 11.5,
                fit_end_s: 0.5,
                linear: [1.3e6 + x, 0.1 * x, 1e-4 * x],
                bilinear: [2.9e6 + x, 7e5 + x, 6e-4 * x, 0.8, 2e-5 * x],
                identifiable: [id != 2, true],
            })
        };
        row(&design.runs[id - 1], &outcome)
    };
    let whole: String = head.clone() + &(1..=4).map(line).collect::<String>();
    let shards = groups
        .iter()
        .enumerate()
        .map(|(i, ids)| {
            let d = dir(&format!("{name}-shard{}", i + 1));
            std::fs::create_dir_all(&d).unwrap();
            let text: String = head.clone() + &ids.iter().map(|&id| line(id)).collect::<String>();
            std::fs::write(d.join("summary.csv"), text).unwrap();
            d
        })
        .collect();
    (whole, shards)
}

fn merge(dirs: &[PathBuf], out: &Path) -> Output {
    let mut args: Vec<&str> = vec!["merge"];
    args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
    args.extend(["--out", out.to_str().unwrap()]);
    Command::new(env!("CARGO_BIN_EXE_egress")).args(args).output().unwrap()
}

/// Exit 2 with a message holding every one of `says`; returns the message.
fn refused(o: &Output, says: &[&str]) -> String {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{err}");
    for s in says {
        assert!(err.contains(s), "expected `{s}` in: {err}");
    }
    err
}

/// Every file under `d` (names relative to `d`, sorted) with its bytes.
fn snapshot(d: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    let mut todo = vec![d.to_path_buf()];
    while let Some(p) = todo.pop() {
        for e in std::fs::read_dir(&p).unwrap() {
            let e = e.unwrap().path();
            if e.is_dir() {
                todo.push(e);
            } else {
                let name = e.strip_prefix(d).unwrap().display().to_string();
                files.push((name, std::fs::read(&e).unwrap()));
            }
        }
    }
    files.sort();
    files
}

/// Replace line `n` (1-based) of `file` by `edit` of it.
fn edit_line(file: &Path, n: usize, edit: impl Fn(&str) -> String) {
    let text = std::fs::read_to_string(file).unwrap();
    let lines: Vec<String> =
        text.lines().zip(1..).map(|(l, i)| if i == n { edit(l) } else { l.to_string() }).collect();
    std::fs::write(file, lines.join("\n") + "\n").unwrap();
}

/// Merge `shards` into `out`, which must write the whole summary and, as the fixture's run 4 failed,
/// exit 1 saying so (issue 23); returns the merged `summary.csv`.
fn merged(shards: &[PathBuf], out: &Path) -> String {
    let o = merge(shards, out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("1 of 4 runs failed"), "{err}");
    assert!(String::from_utf8_lossy(&o.stdout).contains("4 runs from"), "{err}");
    std::fs::read_to_string(out.join("summary.csv")).unwrap()
}

#[test]
fn a_row_whose_values_are_not_its_ids_is_refused() {
    let (_, shards) = fixture("swapped", &[&[1, 2], &[3, 4]]);
    let out = dir("swapped-merged");
    let file = shards[1].join("summary.csv");
    // line 7 is run 3's row (belt_slack_in = 1, cushion_scale = 0.8): give it run 1's values
    edit_line(&file, 7, |l| l.replacen("r0003,1,0.8,", "r0003,0,0.8,", 1));
    refused(&merge(&shards, &out), &[&format!("{}:7:", file.display()), "r0003", "`belt_slack_in`"]);
    assert!(!out.exists());
}

#[test]
fn a_bad_shard_is_named_with_its_line_and_out_is_left_as_it_was() {
    let (whole, shards) = fixture("cut", &[&[1, 2], &[3, 4]]);
    let out = dir("cut-merged");
    assert_eq!(merged(&shards, &out), whole);
    let before = snapshot(&out);
    assert!(
        before.iter().any(|(n, _)| n == "summary.png"),
        "{:?}",
        before.iter().map(|f| &f.0).collect::<Vec<_>>()
    );

    // the last row of shard 1 (run 2, line 8: 5 `#` lines, the column names, 2 rows) cut to 5 fields
    let file = shards[0].join("summary.csv");
    edit_line(&file, 8, |l| l.split(',').take(5).collect::<Vec<_>>().join(","));
    let err = refused(&merge(&shards, &out), &[&format!("{}:8:", file.display()), "5 fields", "`settle`"]);
    assert!(!err.contains("summary.png"), "{err}");
    assert_eq!(snapshot(&out), before, "a failed merge changed --out");

    // into a new folder: nothing is created, nothing is left beside it
    let fresh = dir("cut-fresh");
    let parent = fresh.parent().unwrap();
    let beside = |p: &Path| {
        std::fs::read_dir(p)
            .unwrap()
            .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().contains("cut-fresh"))
            .count()
    };
    refused(&merge(&shards, &fresh), &[&file.display().to_string()]);
    assert!(!fresh.exists(), "a failed merge created --out");
    assert_eq!(beside(parent), 0, "a failed merge left a staging entry");
}

#[test]
fn merge_refuses_a_folder_egress_did_not_write_and_replaces_its_own() {
    let (whole, shards) = fixture("foreign", &[&[1, 3], &[2, 4]]);
    let mine = dir("foreign-mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("mine.txt"), "keep").unwrap();
    refused(&merge(&shards, &mine), &[&mine.display().to_string(), "no .egress-run marker"]);
    assert_eq!(snapshot(&mine), [("mine.txt".to_string(), b"keep".to_vec())]);

    // its own folder (and an empty one) it replaces whole
    let out = dir("foreign-out");
    std::fs::create_dir_all(&out).unwrap();
    assert_eq!(merged(&shards, &out), whole);
    assert_eq!(merged(&shards, &out), whole);

    // nor a folder egress wrote that holds the shards: replacing it would remove them
    let study = dir("foreign-study");
    std::fs::create_dir_all(&study).unwrap();
    std::fs::write(study.join(".egress-run"), "egress\n").unwrap();
    let inside: Vec<PathBuf> = shards
        .iter()
        .zip(1..)
        .map(|(s, i)| {
            let d = study.join(format!("shard-{i}"));
            std::fs::create_dir_all(&d).unwrap();
            std::fs::copy(s.join("summary.csv"), d.join("summary.csv")).unwrap();
            d
        })
        .collect();
    let before = snapshot(&study);
    refused(&merge(&inside, &study), &["holds the shard folder"]);
    assert_eq!(snapshot(&study), before);
}

#[test]
fn a_nan_or_inf_cell_is_refused_and_a_failed_runs_empty_cells_kept() {
    let (whole, shards) = fixture("nan", &[&[1, 2], &[3, 4]]);
    let out = dir("nan-merged");
    // run 4 failed: its empty metric cells are a valid row
    let text = merged(&shards, &out);
    assert_eq!(text, whole);
    assert!(text.lines().last().unwrap().contains(",\"error: simulation diverged"), "{text}");
    let before = snapshot(&out);

    let file = shards[0].join("summary.csv");
    let original = std::fs::read_to_string(&file).unwrap();
    let col = |name: &str| {
        header(&["belt_slack_in".into(), "cushion_scale".into()])
            .trim_end()
            .split(',')
            .position(|c| c == name)
            .unwrap()
    };
    for (name, bad) in [("peak_cg_compression[mm]", "NaN"), ("hic15[-]", "inf"), ("linear_k[N/m]", "-inf")] {
        let k = col(name);
        std::fs::write(&file, &original).unwrap();
        // line 7 is run 1's row
        edit_line(&file, 7, |l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells[k] = bad;
            cells.join(",")
        });
        refused(&merge(&shards, &out), &[&format!("{}:7:", file.display()), &format!("`{name}`"), bad]);
        assert_eq!(snapshot(&out), before, "a refused merge changed --out");
    }
}

#[test]
fn shards_of_another_sweep_or_a_run_in_two_shards_are_refused() {
    let (_, shards) = fixture("other", &[&[1, 2], &[3, 4]]);
    let out = dir("other-merged");
    let file = shards[1].join("summary.csv");
    edit_line(&file, 4, |l| l.replace("cushion_scale=0.8,1.2", "cushion_scale=0.8,1.3"));
    refused(&merge(&shards, &out), &[&file.display().to_string(), "another sweep"]);
    assert!(!out.exists());

    // the same run in two shards, even with the same row
    let (_, shards) = fixture("twice", &[&[1, 2], &[2, 3, 4]]);
    refused(
        &merge(&shards, &out),
        &[
            "r0002",
            &shards[0].join("summary.csv").display().to_string(),
            &shards[1].join("summary.csv").display().to_string(),
        ],
    );
    assert!(!out.exists());
}
