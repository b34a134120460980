//! Run a sweep: every run's scenario built and checked first (a bad `--vary` value stops the
//! sweep before any run), one settle per distinct pre-pulse configuration
//! ([`crate::scenario::settle::settle_key`]: pulse-only keys share a settle), then the pulse runs, all on
//! rayon's pool with progress on stderr (a bar on a terminal, plain lines otherwise: [`Progress`]).
//!
//! The output folder: `rows/<id>.csv` holds each finished run's row (written whole, after its
//! SHA-256 in `rows/<id>.sha256`), so an interrupted sweep started again skips the runs already
//! done, each checked first (the row contract, its id and inputs, its checksum); `sweep.lock` is held
//! while a sweep runs in the folder; `summary.csv` is the header (the
//! sweep's provenance as `#` lines, then the column names) and the rows of this shard in id order,
//! the same bytes however the sweep was split, interrupted or threaded. `runs/<id>/` holds a run's
//! `simulate` outputs on request.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use rayon::prelude::*;

use crate::io::temp_name::{process_alive, user_path};
use crate::io::write::write_atomic;
use crate::outputs::channels::check_sample_rate_for_channels;
use crate::outputs::simulate::simulate_settled;
use crate::outputs::write::write_outputs;
use crate::progress::Progress;
use crate::scenario::build::build;
use crate::scenario::provenance::{sha256_hex, Provenance};
use crate::scenario::settle::{settle_key, settle_with, Relaxation, Settled};
use crate::spec::scenario::ScenarioSpec;
use crate::sweep::design::{Design, Run, Shard};
use crate::sweep::row_check::{check_row, columns, record};
use crate::sweep::summary::{metrics, row};
use crate::{Error, Result};

/// What a sweep needs.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The scenario every run starts from (before its `--set` values).
    pub base: ScenarioSpec,
    /// Names the scenario in errors.
    pub src: String,
    /// The runs.
    pub design: Design,
    /// The header of `summary.csv` (provenance lines and column names).
    pub header: String,
    /// This process's shard.
    pub shard: Shard,
    /// Output folder.
    pub out: PathBuf,
    /// Also write each run's `simulate` outputs to `runs/<id>/`.
    pub write_runs: bool,
    /// The `--set` values every run applies (before its own), for the runs' provenance.
    pub set: Vec<String>,
    /// Input files beyond the occupant, seat and pulse (`(role, path)`), for the runs' provenance.
    pub files: Vec<(&'static str, PathBuf)>,
}

/// What a sweep did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Outcome {
    /// Runs in this shard.
    pub runs: usize,
    /// Runs found done and skipped.
    pub skipped: usize,
    /// Settles computed.
    pub settles: usize,
    /// Runs whose row carries an error.
    pub failed: usize,
}

/// The spec of `run`: `base` with the run's `--set` values applied and checked.
fn run_spec(base: &ScenarioSpec, src: &str, run: &Run) -> Result<ScenarioSpec> {
    let mut spec = base.clone();
    for (k, v) in &run.values {
        spec.set(&format!("{k}={v}"))
            .map_err(|e| Error::input("--vary", format!("run {} ({k}={v}): {e}", run.name())))?;
    }
    spec.validate(src).map_err(|e| in_run(run, e))?;
    Ok(spec)
}

/// An input error of `run`'s scenario named by the `--vary` values that made it (the base scenario's
/// own errors, with no varied value, stay as they are).
fn in_run(run: &Run, e: Error) -> Error {
    if run.values.is_empty() || e.exit_code() != 2 {
        return e;
    }
    let values: Vec<String> = run.values.iter().map(|(k, v)| format!("{k}={v}")).collect();
    Error::input("--vary", format!("run {} ({}): {e}", run.name(), values.join(", ")))
}

fn row_path(out: &Path, run: &Run) -> PathBuf {
    out.join("rows").join(format!("{}.csv", run.name()))
}

/// The SHA-256 of a run's row, written before the row (`rows/<id>.sha256`).
fn checksum_path(out: &Path, run: &Run) -> PathBuf {
    out.join("rows").join(format!("{}.sha256", run.name()))
}

/// Check every row this shard finds already done (a resumed sweep) before any is trusted: the row
/// contract of `summary.csv` ([`check_row`]), one line, the run's own id and input values, and the
/// checksum written beside it. A damaged row is an input error naming its file and what is wrong.
fn check_done_rows(sw: &Sweep, runs: &[Run]) -> Result<()> {
    let names_line = sw.header.lines().last().unwrap_or_default();
    let cols = columns("header.txt", sw.header.lines().count(), &format!("{names_line}\n"))?;
    for run in runs {
        let path = row_path(&sw.out, run);
        let Ok(text) = std::fs::read_to_string(&path) else { continue };
        let file = user_path(&path);
        let damaged = |why: String| {
            Error::input_at(&file, 1, format!("{why}: a damaged row (delete it to run {} again)", run.name()))
        };
        let id = check_row(&file, 1, &text, &cols, sw.design.runs.len())?;
        if text.lines().count() != 1 {
            return Err(damaged("more than one line".into()));
        }
        if format!("r{id:04}") != run.name() {
            return Err(damaged(format!("it holds run r{id:04}, not {}", run.name())));
        }
        let rec = record(&text).unwrap_or_default();
        for (j, (key, value)) in run.values.iter().enumerate() {
            if rec.get(1 + j) != Some(value.as_str()) {
                return Err(damaged(format!("column {} `{key}` is not this run's value `{value}`", j + 2)));
            }
        }
        let sum = std::fs::read_to_string(checksum_path(&sw.out, run)).unwrap_or_default();
        if sum.trim() != sha256_hex(text.as_bytes()) {
            return Err(damaged(format!(
                "its checksum (rows/{}.sha256) is missing or does not match: the row was cut or edited",
                run.name()
            )));
        }
    }
    Ok(())
}

/// The lock file a running sweep holds in its `--out` folder: one sweep process per folder.
const LOCK_FILE: &str = "sweep.lock";

/// `--out`'s lock, held while the sweep runs and removed when it ends (also on an error). A lock
/// left by a process that is no longer alive (a killed sweep) is stale and taken over.
struct SweepLock {
    path: PathBuf,
}

impl SweepLock {
    fn take(out: &Path) -> Result<SweepLock> {
        let path = out.join(LOCK_FILE);
        for _ in 0..2 {
            match std::fs::OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(mut f) => {
                    use std::io::Write;
                    writeln!(f, "{}", std::process::id()).map_err(|e| Error::io(&path, e))?;
                    return Ok(SweepLock { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let text = std::fs::read_to_string(&path).unwrap_or_default();
                    let pid: Option<u32> = text.trim().parse().ok();
                    // off Linux a lock is always held (liveness cannot be told there); on Linux one
                    // naming no live process (or nothing readable) is stale
                    if pid.is_some_and(process_alive) || !cfg!(target_os = "linux") {
                        return Err(Error::input(
                            "--out",
                            format!(
                                "{} is in use by another sweep (process {}, {}); wait for it to end or use another folder",
                                out.display(),
                                pid.map_or("?".to_string(), |p| p.to_string()),
                                path.display()
                            ),
                        ));
                    }
                    // stale: its process is gone
                    let _ = std::fs::remove_file(&path);
                }
                Err(e) => return Err(Error::io(&path, e)),
            }
        }
        Err(Error::input("--out", format!("{}: could not take {LOCK_FILE}", out.display())))
    }
}

impl Drop for SweepLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Refuse a folder whose `rows/` holds rows of runs outside this shard: another shard's folder
/// (its `summary.csv` would be replaced by this shard's rows). Each shard has its own `--out`.
fn refuse_other_shards_rows(sw: &Sweep, runs: &[Run]) -> Result<()> {
    let mine: std::collections::BTreeSet<String> = runs.iter().map(|r| format!("{}.csv", r.name())).collect();
    let Ok(entries) = std::fs::read_dir(sw.out.join("rows")) else { return Ok(()) };
    let mut other: Vec<String> = entries
        .flatten()
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| n.ends_with(".csv") && !mine.contains(n))
        .collect();
    other.sort();
    match other.first() {
        None => Ok(()),
        Some(first) => Err(Error::input(
            "--out",
            format!(
                "{} holds rows of {} run(s) outside shard {}/{} (e.g. rows/{first}): another shard's folder; give each shard its own --out",
                sw.out.display(),
                other.len(),
                sw.shard.index,
                sw.shard.count
            ),
        )),
    }
}

/// Run `sw`; with `progress`, on stderr ([`Progress::stderr`]).
pub fn run_sweep(sw: &Sweep, progress: bool) -> Result<Outcome> {
    let runs = sw.shard.select(&sw.design.runs);
    let specs = runs.iter().map(|r| run_spec(&sw.base, &sw.src, r)).collect::<Result<Vec<_>>>()?;
    let pending: Vec<(usize, &Run)> =
        runs.iter().enumerate().filter(|(_, r)| !row_path(&sw.out, r).exists()).collect();
    // build every pending run before the folder is touched: a value the scenario refuses (an input
    // error, exit 2) stops the sweep naming its run; any other failure to build is that run's row
    let built: Vec<Result<_>> = pending
        .par_iter()
        .map(|(i, _)| {
            let sc = build(&specs[*i], &sw.src)?;
            check_sample_rate_for_channels(&sw.src, sc.settings.dt * sc.settings.record_every as f64)?;
            Ok(sc)
        })
        .collect();
    if let Some(p) = built.iter().position(|b| b.as_ref().is_err_and(|e| e.exit_code() == 2)) {
        let run = pending[p].1;
        if let Some(Err(e)) = built.into_iter().nth(p) {
            // the base scenario's own error (every run has it) is not the varied values'
            let base = sw.base.validate(&sw.src).and_then(|_| build(&sw.base, &sw.src));
            if base.as_ref().is_err_and(|b| b.to_string() == e.to_string()) {
                return Err(e);
            }
            return Err(in_run(run, e));
        }
        return Err(Error::Numerical(format!("run {}: its build error went missing", run.name())));
    }
    let built: Vec<std::result::Result<_, String>> =
        built.into_iter().map(|b| b.map_err(|e| e.to_string())).collect();
    // the same folder holds the same sweep only: a new or empty folder, or one this sweep began
    let head = sw.out.join("header.txt");
    if sw.out.is_file() {
        return Err(Error::input("--out", format!("{} is a file; give a folder", sw.out.display())));
    }
    let non_empty = std::fs::read_dir(&sw.out).is_ok_and(|mut d| d.next().is_some());
    if non_empty && !head.exists() {
        return Err(Error::input(
            "--out",
            format!(
                "{} is not empty and holds no sweep (no header.txt); use a new or empty folder",
                sw.out.display()
            ),
        ));
    }
    std::fs::create_dir_all(sw.out.join("rows")).map_err(|e| Error::io(&sw.out, e))?;
    let _lock = SweepLock::take(&sw.out)?;
    match std::fs::read_to_string(&head) {
        Ok(h) if h != sw.header => {
            return Err(Error::input(
                "--out",
                format!("{} holds another sweep (its header.txt differs: other inputs, values or version); use a new folder", sw.out.display()),
            ))
        }
        Ok(_) => {}
        Err(_) => write_atomic(&head, sw.header.as_bytes())?,
    }
    refuse_other_shards_rows(sw, runs)?;
    let skipped = runs.len() - pending.len();
    check_done_rows(sw, runs)?;
    let mut keys: Vec<String> = Vec::new();
    let run_keys: Vec<Option<String>> = pending
        .iter()
        .zip(&built)
        .map(|((i, _), b)| {
            b.as_ref().ok().map(|sc| {
                let k = settle_key(sc, specs[*i].settle_max_s);
                if !keys.contains(&k) {
                    keys.push(k.clone());
                }
                k
            })
        })
        .collect();
    let work = keys.len() as u64 + pending.len() as u64;
    let bar = if progress { Progress::stderr("egress sweep", work) } else { Progress::none() };
    bar.set_message(format!("{} settles", keys.len()));
    // one settle per key, from the first run that has it
    let settles: BTreeMap<String, std::result::Result<(Settled, f64), String>> = keys
        .par_iter()
        .map(|k| {
            let j = run_keys.iter().position(|rk| rk.as_deref() == Some(k)).unwrap_or(0);
            let (i, _) = pending[j];
            let res = match &built[j] {
                Ok(sc) => {
                    let t0 = Instant::now();
                    settle_with(sc, specs[i].settle_max_s, Relaxation::of(sc))
                        .map(|s| (s, t0.elapsed().as_secs_f64()))
                        .map_err(|e| e.to_string())
                }
                Err(e) => Err(e.clone()),
            };
            bar.inc(1);
            (k.clone(), res)
        })
        .collect();
    bar.set_message(format!("{} runs", pending.len()));
    pending
        .par_iter()
        .zip(&built)
        .zip(&run_keys)
        .map(|(((i, run), b), k)| {
            let outcome = (|| -> std::result::Result<_, String> {
                let sc0 = b.as_ref().map_err(|e| e.clone())?;
                let (settled, wall) =
                    settles[k.as_ref().ok_or("no settle")?].as_ref().map_err(|e| e.clone())?;
                let mut s =
                    simulate_settled(&specs[*i], &sw.src, sc0, settled, *wall).map_err(|e| e.to_string())?;
                if sw.write_runs {
                    let set: Vec<String> = sw
                        .set
                        .iter()
                        .cloned()
                        .chain(run.values.iter().map(|(k, v)| format!("{k}={v}")))
                        .collect();
                    s.summary.provenance =
                        Some(Provenance::of(&specs[*i], &sw.files, &set).map_err(|e| e.to_string())?);
                    // each run's folder whole or absent, like `simulate --out`
                    let d = crate::io::write::RunDir::begin(&sw.out.join("runs").join(run.name()))
                        .map_err(|e| e.to_string())?;
                    write_outputs(d.path(), &s).map_err(|e| e.to_string())?;
                    d.commit().map_err(|e| e.to_string())?;
                }
                metrics(&s).map_err(|e| e.to_string())
            })();
            // the checksum first: a row on disk always has its checksum beside it
            let text = row(run, &outcome);
            let r = write_atomic(&checksum_path(&sw.out, run), sha256_hex(text.as_bytes()).as_bytes())
                .and_then(|_| write_atomic(&row_path(&sw.out, run), text.as_bytes()));
            bar.inc(1);
            r
        })
        .collect::<Result<Vec<()>>>()?;
    bar.finish();
    // the summary: header and this shard's rows in id order
    let mut text = sw.header.clone();
    let mut n_failed = 0;
    for r in runs {
        let line =
            std::fs::read_to_string(row_path(&sw.out, r)).map_err(|e| Error::io(&row_path(&sw.out, r), e))?;
        n_failed += usize::from(line.split(',').nth(1 + r.values.len()).is_some_and(|s| s != "ok"));
        text.push_str(&line);
    }
    // the picture first: `summary.csv` is written last, so that a sweep that fails on the way (a full
    // disk) never leaves a summary that looks complete
    crate::sweep::plot::draw_summary(&text, &sw.out.join("summary.png"))?;
    write_atomic(&sw.out.join("summary.csv"), text.as_bytes())?;
    Ok(Outcome { runs: runs.len(), skipped, settles: keys.len(), failed: n_failed })
}
