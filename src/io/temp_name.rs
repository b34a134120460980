//! egress's temporary names (`.<target name>.egress-<pid>-<n>.<kind>`): made for staged outputs, and
//! read back so that a message names the user's path, never a temporary one ([`user_path`]).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Infix of every temporary name: `.<target name>.egress-<pid>-<n>.<kind>`.
const TEMP_INFIX: &str = ".egress-";

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// A fresh temporary name for `target_name`, unique within this process and across live processes.
pub fn temp_name(target_name: &str, kind: &str) -> String {
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    format!(".{target_name}{TEMP_INFIX}{}-{n}.{kind}", std::process::id())
}

/// `(target name, pid)` if `name` is one of egress's temporary names.
pub fn parse_temp_name(name: &str) -> Option<(&str, u32)> {
    let rest = name.strip_prefix('.')?;
    let at = rest.rfind(TEMP_INFIX)?;
    let (target, tail) = (&rest[..at], &rest[at + TEMP_INFIX.len()..]);
    let (ids, kind) = tail.split_once('.')?;
    let (pid, n) = ids.split_once('-')?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if target.is_empty() || !digits(pid) || !digits(n) || !matches!(kind, "tmp" | "run" | "old") {
        return None;
    }
    Some((target, pid.parse().ok()?))
}

/// `path` as the user named it: every temporary component is replaced by the name it stands for.
pub fn user_path(path: &Path) -> String {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c.as_os_str().to_str().and_then(parse_temp_name) {
            Some((target, _)) => out.push(target),
            None => out.push(c),
        }
    }
    out.display().to_string()
}

/// Whether process `pid` is alive: this process, or one `/proc` lists. Off Linux, where `/proc` does
/// not tell, every process counts as alive, so nothing a live process may own is taken from it.
pub fn process_alive(pid: u32) -> bool {
    pid == std::process::id() || !cfg!(target_os = "linux") || Path::new(&format!("/proc/{pid}")).exists()
}
