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
use crate::sweep::summary::{header as column_names, METRIC_COLUMNS, SETTLE_VERDICTS};
use crate::{Error, Result};

/// What one column of `summary.csv` holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Cell {
    /// The run id (`r0001`).
    Id,
    /// A varied key's value: any non-empty text, but never a non-finite number.
    Input,
    /// `ok`, or `error: ` and the error that stopped the run.
    Status,
    /// One of [`SETTLE_VERDICTS`].
    Settle,
    /// `true` or `false`.
    Flag,
    /// A finite number.
    Number,
}

impl Cell {
    /// The kind of metric column `name` (one of [`METRIC_COLUMNS`]).
    fn of_metric(name: &str) -> Cell {
        match name {
            "status" => Cell::Status,
            "settle" => Cell::Settle,
            n if n.ends_with("_identifiable") => Cell::Flag,
            _ => Cell::Number,
        }
    }
}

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

/// The single CSV record of `line`, if it is one.
fn record(line: &str) -> Option<csv::StringRecord> {
    let mut r = csv::ReaderBuilder::new().has_headers(false).from_reader(line.as_bytes());
    let mut records = r.records();
    let first = records.next()?.ok()?;
    records.next().is_none().then_some(first)
}

/// The columns of the column-names `line` (line `n` of `file`) with what each holds: `id`, the
/// varied keys, then [`METRIC_COLUMNS`], written as a sweep writes them.
fn columns(file: &str, n: usize, line: &str) -> Result<Vec<(String, Cell)>> {
    let names: Vec<String> = record(line).map(|r| r.iter().map(str::to_string).collect()).unwrap_or_default();
    let m = METRIC_COLUMNS.len();
    let well_formed = names.len() > m
        && names[0] == "id"
        && names[names.len() - m..].iter().eq(METRIC_COLUMNS.iter())
        && column_names(&names[1..names.len() - m]) == line;
    if !well_formed {
        return Err(Error::input_at(
            file,
            n,
            format!(
                "not the column names of a sweep summary (`id`, the varied keys, then `{}` ... `{}`)",
                METRIC_COLUMNS[0],
                METRIC_COLUMNS[m - 1]
            ),
        ));
    }
    let keys = names.len() - m - 1;
    Ok(names
        .into_iter()
        .enumerate()
        .map(|(j, name)| {
            let kind = match j {
                0 => Cell::Id,
                j if j <= keys => Cell::Input,
                _ => Cell::of_metric(&name),
            };
            (name, kind)
        })
        .collect())
}

/// The run number of id `cell` of a sweep of `runs` runs (`r0001` ..), or what is wrong with it.
fn run_id(cell: &str, runs: usize) -> std::result::Result<usize, String> {
    let id = cell.strip_prefix('r').and_then(|n| n.parse::<usize>().ok());
    match id {
        Some(i) if format!("r{i:04}") == cell && (1..=runs).contains(&i) => Ok(i),
        Some(i) if format!("r{i:04}") == cell => {
            Err(format!("run `{cell}` is not one of the sweep's {runs} runs"))
        }
        _ => Err(format!("`{cell}` is not a run id (r0001, r0002, ...)")),
    }
}

/// What is wrong with `cell` of kind `kind` in a row whose run is `ok` (or failed), if anything.
fn cell_problem(cell: &str, kind: Cell, ok: bool) -> Option<String> {
    let finite = |c: &str| c.parse::<f64>().map(f64::is_finite);
    match kind {
        Cell::Id => None,
        Cell::Input if cell.is_empty() => Some("empty (every run has a value of each varied key)".into()),
        Cell::Input => (finite(cell) == Ok(false)).then(|| format!("`{cell}` is not a finite number")),
        Cell::Status => (cell != "ok" && !cell.starts_with("error: "))
            .then(|| format!("`{cell}` is neither `ok` nor `error: ...`")),
        _ if !ok => {
            (!cell.is_empty()).then(|| format!("`{cell}` in a failed run's row (its metrics are empty)"))
        }
        Cell::Settle => (!SETTLE_VERDICTS.contains(&cell))
            .then(|| format!("`{cell}` is not a settle verdict ({})", SETTLE_VERDICTS.join(", "))),
        Cell::Flag => {
            (!matches!(cell, "true" | "false")).then(|| format!("`{cell}` is neither `true` nor `false`"))
        }
        Cell::Number => match finite(cell) {
            Ok(true) => None,
            Ok(false) => Some(format!("`{cell}` is not a finite number")),
            Err(_) => Some(format!("`{cell}` is not a number")),
        },
    }
}

/// Check row `line` (line `n` of `file`) against `cols`; returns its run number.
fn check_row(file: &str, n: usize, line: &str, cols: &[(String, Cell)], runs: usize) -> Result<usize> {
    let bad = |msg: String| Error::input_at(file, n, msg);
    let rec = record(line).ok_or_else(|| bad("not one CSV record (an empty or broken line)".into()))?;
    if rec.len() != cols.len() {
        let cut = match rec.len().checked_sub(1).and_then(|last| cols.get(last).zip(cols.get(last + 1))) {
            Some(((last, _), (next, _))) => {
                format!(": the row ends after `{last}`, `{next}` onward are missing")
            }
            None => String::new(),
        };
        return Err(bad(format!("{} fields where the column names have {}{cut}", rec.len(), cols.len())));
    }
    if !line.ends_with('\n') {
        return Err(bad("the last row has no line end: the file is cut short".into()));
    }
    let id = run_id(&rec[0], runs).map_err(|m| bad(format!("column 1 `id`: {m}")))?;
    let ok = cols.iter().zip(rec.iter()).any(|((_, kind), cell)| *kind == Cell::Status && cell == "ok");
    for (j, ((name, kind), cell)) in cols.iter().zip(rec.iter()).enumerate() {
        if let Some(p) = cell_problem(cell, *kind, ok) {
            return Err(bad(format!("column {} `{name}`: {p}", j + 1)));
        }
    }
    Ok(id)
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
