//! Join the `summary.csv` of a sweep's shards into the file one unsharded run writes, byte for byte:
//! the shared header (every shard's must be the same bytes: the same inputs, design and version),
//! then every run's row once, in id order.
//!
//! Every shard is checked whole before anything is written: the header (`#` lines with `# runs: N`,
//! then the column names a sweep writes), and each row (as many fields as columns, a run id of the
//! sweep, a status of `ok` or `error: ...`, and for an `ok` run a settle verdict, `true`/`false`
//! flags and finite numbers; a failed run's metric cells are empty). A bad cell, a run in two shards,
//! shards of different sweeps or missing runs are errors naming the shard's file and line. The
//! merged folder (`summary.csv`, `summary.png`) is written whole or not at all ([`RunDir`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::io::write::{write_atomic, RunDir};
use crate::scenario::provenance::sha256_hex;
use crate::sweep::design::{parse_vary, read_plan, Design};
use crate::sweep::row_check::{check_row, columns, failed, record, Cell};
use crate::{Error, Result};

/// One run's row of a shard: its id, its 1-based line in the file and its bytes (newline included).
#[derive(Debug)]
struct Row {
    id: usize,
    line: usize,
    text: String,
}

/// A shard's `summary.csv`, checked whole.
#[derive(Debug)]
struct ShardSummary {
    /// The file as the user named it, for messages.
    file: String,
    /// The `#` lines and the column names, as bytes.
    header: String,
    /// The sweep's run count (`# runs: N`).
    runs: usize,
    /// Its rows, in file order.
    rows: Vec<Row>,
    /// Its columns and what each holds.
    cols: Vec<(String, Cell)>,
}

/// Read and check the `summary.csv` at `path` whole.
fn read_summary(path: &Path) -> Result<ShardSummary> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text.split_inclusive('\n').zip(1..);
    let mut header = String::new();
    let mut runs = None;
    let cols = loop {
        let Some((line, n)) = lines.next() else {
            let what = if header.is_empty() { "empty" } else { "no column names after the `#` lines" };
            return Err(Error::input(&file, format!("{what}: not a sweep summary")));
        };
        header.push_str(line);
        if !line.starts_with('#') {
            break columns(&file, n, line)?;
        }
        if let Some(count) = line.strip_prefix("# runs: ") {
            let count = count.trim().parse().ok().filter(|&c| c > 0);
            runs = Some(count.ok_or_else(|| Error::input_at(&file, n, "`# runs:` is not a positive count"))?);
        }
    };
    let runs = runs.ok_or_else(|| Error::input(&file, "no `# runs: N` line: not a sweep summary"))?;
    let rows = lines
        .map(|(text, line)| {
            Ok(Row { id: check_row(&file, line, text, &cols, runs)?, line, text: text.to_string() })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(ShardSummary { file, header, runs, rows, cols })
}

/// The merged `summary.csv` of the shards in `dirs`; every shard checked whole.
fn merged_summary(dirs: &[PathBuf]) -> Result<Merged> {
    let shards = dirs.iter().map(|d| read_summary(&d.join("summary.csv"))).collect::<Result<Vec<_>>>()?;
    let first = shards.first().ok_or_else(|| Error::input("merge", "no folders given"))?;
    let mut rows: BTreeMap<usize, (&ShardSummary, &Row)> = BTreeMap::new();
    for s in &shards {
        if s.header != first.header {
            return Err(Error::invalid(
                &s.file,
                "header",
                format!("differs from {}'s: another sweep (inputs, values or version)", first.file),
            ));
        }
        for r in &s.rows {
            if let Some((s0, r0)) = rows.insert(r.id, (s, r)) {
                return Err(Error::input_at(
                    &s.file,
                    r.line,
                    format!(
                        "run r{:04} is also at {}:{}: every run belongs to one shard",
                        r.id, s0.file, r0.line
                    ),
                ));
            }
        }
    }
    check_rows_match_ids(&shards)?;
    let n = first.runs;
    if rows.len() != n {
        let missing: Vec<usize> = (1..=n).filter(|i| !rows.contains_key(i)).collect();
        return Err(Error::input(
            "merge",
            format!(
                "{} of {n} runs missing (first: r{:04}); the {} folder{} given hold {}",
                missing.len(),
                missing[0],
                dirs.len(),
                if dirs.len() == 1 { "" } else { "s" },
                rows.len()
            ),
        ));
    }
    let mut text = first.header.clone();
    rows.values().for_each(|(_, r)| text.push_str(&r.text));
    let failed = rows.values().filter(|(s, r)| failed(&r.text, &s.cols)).count();
    Ok(Merged { text, runs: n, failed })
}

/// The merged `summary.csv`: its text, its run count and how many of those runs failed.
#[derive(Debug)]
pub struct Merged {
    /// The file's bytes.
    pub text: String,
    /// Runs of the sweep.
    pub runs: usize,
    /// Runs whose row records an error.
    pub failed: usize,
}

/// The design a shard's `header` records, to check each row's values against its id: the `# vary:`
/// lines, and the plan file of a `# input: plan PATH sha256=HEX` line when it is still there with
/// that hash. `None` when the plan cannot be read back (the rows' ids are then checked for range
/// and uniqueness only).
fn header_design(header: &str) -> Option<Design> {
    let mut factors = Vec::new();
    let mut plan = None;
    for line in header.lines() {
        if let Some(v) = line.strip_prefix("# vary: ") {
            factors.push(parse_vary(v).ok()?);
        }
        if let Some((path, sum)) = line.strip_prefix("# input: plan ").and_then(|r| r.rsplit_once(" sha256="))
        {
            let bytes = std::fs::read(path).ok()?;
            if sha256_hex(&bytes) != sum {
                return None;
            }
            plan = Some(read_plan(Path::new(path)).ok()?);
        }
    }
    let plan = plan.unwrap_or_default();
    factors.extend(plan.factors.iter().cloned());
    Design::new(&factors, plan.hypercube.as_ref()).ok()
}

/// Refuse a row whose varied values are not those the sweep's design gives its id (a row pasted from
/// another run or another sweep, or edited).
fn check_rows_match_ids(shards: &[ShardSummary]) -> Result<()> {
    let Some(first) = shards.first() else { return Ok(()) };
    let Some(design) = header_design(&first.header) else { return Ok(()) };
    for s in shards {
        for r in &s.rows {
            let (Some(run), Some(rec)) = (design.runs.get(r.id - 1), record(&r.text)) else { continue };
            for (j, (key, want)) in run.values.iter().enumerate() {
                let got = rec.get(1 + j).unwrap_or_default();
                if got != want {
                    return Err(Error::input_at(
                        &s.file,
                        r.line,
                        format!(
                            "run r{:04} has `{key}` = `{got}`, but the sweep's design (its header) gives that run `{want}`: the row is not run r{:04}'s",
                            r.id, r.id
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Refuse an existing `out` that holds one of the shard folders `dirs`: replacing it whole would
/// remove the shard.
fn refuse_out_holding_a_shard(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let Ok(out_abs) = std::fs::canonicalize(out) else { return Ok(()) };
    for d in dirs {
        if std::fs::canonicalize(d).is_ok_and(|d| d != out_abs && d.starts_with(&out_abs)) {
            return Err(Error::input(
                "--out",
                format!(
                    "{} holds the shard folder {}, and merge replaces its output folder whole; give a \
                     folder beside the shards (e.g. {})",
                    out.display(),
                    d.display(),
                    out.join("merged").display()
                ),
            ));
        }
    }
    Ok(())
}

/// Merge the summaries in `dirs` into `out` (`summary.csv` and its picture `summary.png`), written
/// whole or not at all and only after every shard checked out; returns the number of runs. `out`
/// must be new, empty, or a folder egress wrote ([`RunDir::begin`]), and hold none of the shards.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Merged> {
    let merged = merged_summary(dirs)?;
    refuse_out_holding_a_shard(dirs, out)?;
    let run = RunDir::begin(out)?;
    write_atomic(&run.path().join("summary.csv"), merged.text.as_bytes())?;
    crate::sweep::plot::draw_summary(&merged.text, &run.path().join("summary.png"))?;
    run.commit()?;
    Ok(merged)
}
