//! The library's error type. Every fallible public function returns [`Result`].
//!
//! Exit-code contract of the CLI: [`Error::exit_code`] is 2 for anything wrong with what the user gave
//! (inputs, flags, output paths; the message names the file, line, flag or field and what is wrong) and
//! 1 for any other failure (a run that diverged or did not settle, a numerical failure, a plot that
//! could not be drawn). An I/O failure is always on a path the user gave (an input read or an output
//! written), so it is 2 whatever the errno.

use std::path::Path;

/// Everything that can go wrong in egress.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Malformed or unphysical input at a known place: `file` (or a pseudo-name such as `--weight-lb`),
    /// optional 1-based `line` and `column`, and a message saying what is wrong.
    #[error("{}", fmt_input(.file, *.line, *.column, .msg))]
    Input {
        /// File name, or the flag/field name when the input did not come from a file.
        file: String,
        /// 1-based line number, when known.
        line: Option<usize>,
        /// 1-based column number, when known.
        column: Option<usize>,
        /// What is wrong.
        msg: String,
    },
    /// A value that parsed but is not physically valid; `field` is a dotted path (e.g. `segments[3].mass_kg`).
    #[error("{source_name}: field `{field}`: {msg}")]
    Invalid {
        /// File or scenario the value came from.
        source_name: String,
        /// Dotted path of the offending field.
        field: String,
        /// What is wrong.
        msg: String,
    },
    /// An I/O failure reading or writing `path` (the user's path, never a temporary one).
    #[error("{path}: {source}")]
    Io {
        /// The path involved.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A simulation that diverged: when and where.
    #[error("simulation diverged at t = {time_s:.6} s in {location}: {msg}")]
    Diverged {
        /// Simulation time at which divergence was detected \[s\].
        time_s: f64,
        /// Segment, joint or state component that diverged.
        location: String,
        /// What was detected (NaN, absurd velocity, ...).
        msg: String,
    },
    /// A numerical failure that is not the user's input (singular matrix, no convergence, ...).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// The 1 g settle ended (at `settle_max_s`) with the occupant still moving: which rest criterion
    /// failed, the value reached and after how long. Exit code 1: the input is valid, the run is not.
    #[error("settle did not reach rest: {0}")]
    Unsettled(String),
    /// A fit the data cannot determine (no motion, too few samples, a parameter with no information).
    /// Exit code 1: the input is readable, the answer would be meaningless.
    #[error("fit not identifiable: {0}")]
    Unidentifiable(String),
    /// Failure while drawing a plot.
    #[error("plot {path}: {msg}")]
    Plot {
        /// Output path of the plot.
        path: String,
        /// What went wrong.
        msg: String,
    },
}

fn fmt_input(file: &str, line: Option<usize>, column: Option<usize>, msg: &str) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!("{file}:{l}:{c}: {msg}"),
        (Some(l), None) => format!("{file}:{l}: {msg}"),
        _ => format!("{file}: {msg}"),
    }
}

/// Shorthand result type.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// CLI exit code: 2 for what the user gave (inputs, flags, output paths), 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input { .. } | Error::Invalid { .. } | Error::Io { .. } => 2,
            Error::Diverged { .. }
            | Error::Numerical(_)
            | Error::Unsettled(_)
            | Error::Unidentifiable(_)
            | Error::Plot { .. } => 1,
        }
    }

    /// Bad input in `file` with no line information.
    pub fn input(file: impl Into<String>, msg: impl Into<String>) -> Self {
        Error::Input { file: file.into(), line: None, column: None, msg: msg.into() }
    }

    /// Bad input in `file` at 1-based `line`.
    pub fn input_at(file: impl Into<String>, line: usize, msg: impl Into<String>) -> Self {
        Error::Input { file: file.into(), line: Some(line), column: None, msg: msg.into() }
    }

    /// An unphysical or out-of-range value in a named field.
    pub fn invalid(source_name: impl Into<String>, field: impl Into<String>, msg: impl Into<String>) -> Self {
        Error::Invalid { source_name: source_name.into(), field: field.into(), msg: msg.into() }
    }

    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Error::Io { path: crate::io::temp_name::user_path(path), source }
    }

    /// A RON parse error in `file`, with its line and column.
    pub fn ron(file: &Path, err: &ron::error::SpannedError) -> Self {
        Error::Input {
            file: file.display().to_string(),
            line: Some(err.position.line),
            column: Some(err.position.col),
            msg: err.code.to_string(),
        }
    }
}
