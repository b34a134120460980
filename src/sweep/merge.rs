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
use crate::sweep::row_check::{check_row, columns};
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
    Ok(ShardSummary { file, header, runs, rows })
}

/// The merged `summary.csv` of the shards in `dirs`, and its run count; every shard checked whole.
fn merged_summary(dirs: &[PathBuf]) -> Result<(String, usize)> {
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
    Ok((text, n))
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
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<usize> {
    let (text, n) = merged_summary(dirs)?;
    refuse_out_holding_a_shard(dirs, out)?;
    let run = RunDir::begin(out)?;
    write_atomic(&run.path().join("summary.csv"), text.as_bytes())?;
    crate::sweep::plot::draw_summary(&text, &run.path().join("summary.png"))?;
    run.commit()?;
    Ok(n)
}
