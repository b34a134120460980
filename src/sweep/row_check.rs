//! The contract of a row of `summary.csv` (and of `rows/<id>.csv`): what each column holds and the
//! check of one row, shared by `merge` (every shard's rows) and the runner (rows found on resume).

use crate::sweep::summary::{header as column_names, METRIC_COLUMNS, SETTLE_VERDICTS};
use crate::{Error, Result};

/// What one column of `summary.csv` holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Cell {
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

/// The single CSV record of `line`, if it is one.
pub(crate) fn record(line: &str) -> Option<csv::StringRecord> {
    let mut r = csv::ReaderBuilder::new().has_headers(false).from_reader(line.as_bytes());
    let mut records = r.records();
    let first = records.next()?.ok()?;
    records.next().is_none().then_some(first)
}

/// The columns of the column-names `line` (line `n` of `file`) with what each holds: `id`, the
/// varied keys, then [`METRIC_COLUMNS`], written as a sweep writes them.
pub(crate) fn columns(file: &str, n: usize, line: &str) -> Result<Vec<(String, Cell)>> {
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
pub(crate) fn check_row(
    file: &str,
    n: usize,
    line: &str,
    cols: &[(String, Cell)],
    runs: usize,
) -> Result<usize> {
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

/// `Ok` when no run failed; otherwise the error `sweep` and `merge` exit with (1: the inputs were
/// valid, some runs are not), saying how many failed, after `summary.csv` is written with their rows.
pub(crate) fn failures(failed: usize, runs: usize) -> Result<()> {
    if failed == 0 {
        return Ok(());
    }
    Err(Error::Numerical(format!(
        "{failed} of {runs} runs failed (their rows in summary.csv carry the error)"
    )))
}

/// Whether row `line` records a failed run (its status cell is not `ok`); `cols` as [`columns`] gives.
pub(crate) fn failed(line: &str, cols: &[(String, Cell)]) -> bool {
    let status = cols.iter().position(|(_, kind)| *kind == Cell::Status);
    let rec = record(line);
    matches!((status, rec), (Some(j), Some(r)) if r.get(j) != Some("ok"))
}
