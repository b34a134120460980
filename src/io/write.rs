//! Writing outputs whole or not at all.
//!
//! - One file ([`write_atomic`]): written to a uniquely named hidden sibling, then renamed into place.
//! - A folder of files ([`RunDir`]): every file of the run is written into a uniquely named hidden
//!   staging folder beside the target, which replaces the target in one rename at the end (an atomic
//!   exchange on Linux), and is removed on any failure. A folder holds the old run or the new one,
//!   never a mix, and concurrent runs never share a temporary name.
//!
//! A process killed with SIGKILL cannot clean up: its hidden staging entry stays until the next egress
//! run that writes into the same parent folder, which removes the entries of processes no longer alive.
//! Messages name the user's path, never a temporary one ([`user_path`]).

use std::path::{Path, PathBuf};

use crate::io::temp_name::{parse_temp_name, process_alive, temp_name, user_path};
use crate::{Error, Result};

/// Marker file in every output folder egress writes; only such folders (or empty ones) are replaced.
const RUN_MARKER: &str = ".egress-run";

/// Remove the temporary entries in `dir` left by egress processes that are no longer alive (a run
/// killed with SIGKILL). Only on Linux, where `/proc` tells whether a process is alive; best effort.
fn remove_stale(dir: &Path) {
    if !cfg!(target_os = "linux") {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some((_, pid)) = name.to_str().and_then(parse_temp_name) else { continue };
        if process_alive(pid) {
            continue;
        }
        let p = e.path();
        let _ = if p.is_dir() { std::fs::remove_dir_all(&p) } else { std::fs::remove_file(&p) };
    }
}

/// The folder `path` lives in ("." for a bare file name), created if missing.
fn parent_of(path: &Path) -> Result<PathBuf> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    Ok(dir)
}

fn file_name(path: &Path) -> Result<String> {
    path.file_name()
        .and_then(|n| n.to_str())
        .map(str::to_string)
        .ok_or_else(|| Error::input(user_path(path), "output path has no file name"))
}

/// How an output file reaches its path.
#[derive(Debug, PartialEq)]
enum Destination {
    /// A regular file (or none yet) at this path: replaced atomically. For a symlink, the path is
    /// the file the link names, so the link stays and its target is replaced.
    Replace(PathBuf),
    /// Not a regular file (a device, a FIFO, a socket, `/dev/stdout`): opened and written in place,
    /// never replaced.
    Direct,
}

/// Where `bytes` for `path` go. Paths under `/dev` and `/proc` (`/dev/stdout`, `/dev/full`,
/// `/proc/self/fd/1`) are written directly whatever they resolve to: replacing the file behind
/// `/dev/stdout` would unlink what the shell redirected into.
fn destination(path: &Path) -> Result<Destination> {
    let folder = || Error::input(user_path(path), "is a folder; an output file path is needed here");
    if path.starts_with("/dev") || path.starts_with("/proc") {
        return if path.is_dir() { Err(folder()) } else { Ok(Destination::Direct) };
    }
    let Ok(link) = std::fs::symlink_metadata(path) else {
        return Ok(Destination::Replace(path.to_path_buf()));
    };
    if link.is_dir() {
        return Err(folder());
    }
    if link.is_file() {
        return Ok(Destination::Replace(path.to_path_buf()));
    }
    if !link.file_type().is_symlink() {
        return Ok(Destination::Direct);
    }
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => Err(folder()),
        Ok(m) if m.is_file() => {
            Ok(Destination::Replace(std::fs::canonicalize(path).map_err(|e| Error::io(path, e))?))
        }
        Ok(_) => Ok(Destination::Direct),
        // a dangling link: the file it names is created (relative targets from the link's folder)
        Err(_) => {
            let target = std::fs::read_link(path).map_err(|e| Error::io(path, e))?;
            let base = path.parent().unwrap_or(Path::new(""));
            Ok(Destination::Replace(base.join(target)))
        }
    }
}

/// Write `bytes` to `path`: a regular file atomically (a uniquely named hidden sibling, then
/// rename), through a symlink to the file it names, and a device, FIFO or `/dev/stdout` directly.
/// Nothing that is not a regular file is ever replaced. Errors name `path` as the user gave it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let target = match destination(path)? {
        Destination::Direct => {
            use std::io::Write;
            let written =
                std::fs::OpenOptions::new().write(true).open(path).and_then(|mut f| f.write_all(bytes));
            return written.map_err(|e| Error::io(path, e));
        }
        Destination::Replace(target) => target,
    };
    let dir = parent_of(&target)?;
    remove_stale(&dir);
    let tmp = dir.join(temp_name(&file_name(&target)?, "tmp"));
    let written = std::fs::write(&tmp, bytes).and_then(|_| std::fs::rename(&tmp, &target));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, e)
    })
}

/// The nearest existing folder at or above `path`'s parent, refused when what exists there is a file
/// (`out.csv/x.png` under a file `out.csv`): the path can then never be written.
fn check_parent(path: &Path) -> Result<()> {
    let mut up = path.parent();
    while let Some(d) = up.filter(|d| !d.as_os_str().is_empty()) {
        if let Ok(m) = std::fs::metadata(d) {
            if m.is_dir() {
                return Ok(());
            }
            return Err(Error::input(user_path(path), format!("{} is a file, not a folder", d.display())));
        }
        up = d.parent();
    }
    Ok(())
}

/// Check, before a run starts, that the output file `path` can be one: not a folder, under a folder
/// (or one that can be made), and ending in one of `extensions` (any name when empty). Errors name
/// `flag` and the path, as the write itself would, so a bad path is found before any work is done.
pub fn check_output_file(flag: &str, path: &Path, extensions: &[&str]) -> Result<()> {
    destination(path)?;
    check_parent(path)?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or_default();
    if !extensions.is_empty() && !extensions.contains(&ext) {
        let want: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
        return Err(Error::input(user_path(path), format!("{flag}: file must end in {}", want.join(" or "))));
    }
    Ok(())
}

/// Check, before a run starts, that the output folder `path` can be one ([`RunDir::begin`]'s refusals:
/// a file, or a non-empty folder egress did not write), without creating anything.
pub fn check_output_dir(path: &Path) -> Result<()> {
    if let Some(why) = refuse_replacing(path) {
        return Err(Error::input(user_path(path), why));
    }
    check_parent(path)
}

/// Serialize `value` as pretty JSON into `path` atomically.
pub fn write_json<T: serde::Serialize>(path: &Path, value: &T) -> Result<()> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| Error::Numerical(format!("JSON encoding: {e}")))?;
    write_atomic(path, text.as_bytes())
}

/// An output folder being written: files go into [`RunDir::path`] (a hidden staging folder beside the
/// target) and appear at the target only when [`RunDir::commit`] succeeds. Dropped uncommitted (an
/// error, a panic), it removes the staging folder and leaves the target as it was.
#[derive(Debug)]
pub struct RunDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

/// Why an existing `target` may not be replaced by a run's folder, if it may not.
fn refuse_replacing(target: &Path) -> Option<&'static str> {
    let meta = std::fs::symlink_metadata(target).ok()?;
    if !meta.is_dir() {
        return Some("exists and is not a folder; an output folder is needed here");
    }
    let mut entries = std::fs::read_dir(target).ok()?;
    if entries.next().is_none() || target.join(RUN_MARKER).exists() {
        return None;
    }
    Some(
        "is a folder egress did not write (no .egress-run marker) and is not empty; egress replaces its \
         output folders whole, so give a new or empty folder, or one an earlier egress run wrote",
    )
}

impl RunDir {
    /// Start writing a run's folder at `target`; refuses (exit 2) a target that is a file, or a
    /// non-empty folder egress did not write.
    pub fn begin(target: &Path) -> Result<RunDir> {
        if let Some(why) = refuse_replacing(target) {
            return Err(Error::input(user_path(target), why));
        }
        let dir = parent_of(target)?;
        remove_stale(&dir);
        let staging = dir.join(temp_name(&file_name(target)?, "run"));
        std::fs::create_dir(&staging).map_err(|e| Error::io(target, e))?;
        let run = RunDir { target: target.to_path_buf(), staging, committed: false };
        let marker = format!("egress {}\n", env!("CARGO_PKG_VERSION"));
        std::fs::write(run.staging.join(RUN_MARKER), marker).map_err(|e| Error::io(target, e))?;
        Ok(run)
    }

    /// The folder to write this run's files into (the staging folder until commit).
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The folder the run appears at once committed.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Put the run in place: the staging folder becomes the target in one rename (replacing an
    /// earlier run's folder atomically where the platform allows), the old folder is removed.
    pub fn commit(mut self) -> Result<()> {
        if let Some(why) = refuse_replacing(&self.target) {
            return Err(Error::input(user_path(&self.target), why));
        }
        match std::fs::rename(&self.staging, &self.target) {
            Ok(()) => {}
            Err(_) if self.target.is_dir() => self.replace()?,
            Err(e) => return Err(Error::io(&self.target, e)),
        }
        self.committed = true;
        Ok(())
    }

    /// Replace an existing target folder by the staging folder, then remove the old one.
    fn replace(&self) -> Result<()> {
        if exchange(&self.staging, &self.target).is_ok() {
            // the staging path now holds the old run
            let _ = std::fs::remove_dir_all(&self.staging);
            return Ok(());
        }
        // No atomic exchange here: move the old folder aside, then the new one in. In between the
        // target is briefly absent, never mixed.
        let old = parent_of(&self.target)?.join(temp_name(&file_name(&self.target)?, "old"));
        std::fs::rename(&self.target, &old).map_err(|e| Error::io(&self.target, e))?;
        std::fs::rename(&self.staging, &self.target).map_err(|e| Error::io(&self.target, e))?;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// Swap two paths atomically: Linux `renameat2(RENAME_EXCHANGE)`. Hand-written because std has no
/// exchanging rename; elsewhere (or on a file system without it) the caller falls back.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let ca = CString::new(a.as_os_str().as_bytes())?;
    let cb = CString::new(b.as_os_str().as_bytes())?;
    // SAFETY: both arguments are valid NUL-terminated paths that outlive the call.
    let rc = unsafe {
        libc::renameat2(libc::AT_FDCWD, ca.as_ptr(), libc::AT_FDCWD, cb.as_ptr(), libc::RENAME_EXCHANGE)
    };
    if rc == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_a: &Path, _b: &Path) -> std::io::Result<()> {
    Err(std::io::Error::new(std::io::ErrorKind::Unsupported, "no atomic exchange"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("egress-output-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        v.sort();
        v
    }

    #[test]
    fn a_symlinked_output_is_written_through_and_stays_a_link() {
        let d = scratch("symlink");
        std::fs::write(d.join("real.csv"), "old").unwrap();
        std::os::unix::fs::symlink("real.csv", d.join("link.csv")).unwrap();
        write_atomic(&d.join("link.csv"), b"new").unwrap();
        assert!(std::fs::symlink_metadata(d.join("link.csv")).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(d.join("real.csv")).unwrap(), "new");
        // a dangling link: the file it names is made
        std::os::unix::fs::symlink("made.csv", d.join("dangling.csv")).unwrap();
        write_atomic(&d.join("dangling.csv"), b"x").unwrap();
        assert!(std::fs::symlink_metadata(d.join("dangling.csv")).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(d.join("made.csv")).unwrap(), "x");
        assert_eq!(listing(&d), ["dangling.csv", "link.csv", "made.csv", "real.csv"]);
    }

    #[test]
    fn a_fifo_is_written_into_not_replaced() {
        use std::io::Read;
        use std::os::unix::ffi::OsStrExt;
        use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
        let d = scratch("fifo");
        let fifo = d.join("pipe");
        let c = std::ffi::CString::new(fifo.as_os_str().as_bytes()).unwrap();
        // SAFETY: `c` is a valid NUL-terminated path; mkfifo only reads it.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        // the reading end first, non-blocking, so that a writer that replaced the FIFO instead of
        // writing into it leaves it empty rather than hanging the test
        let mut reader =
            std::fs::OpenOptions::new().read(true).custom_flags(libc::O_NONBLOCK).open(&fifo).unwrap();
        write_atomic(&fifo, b"through the pipe").unwrap();
        let mut got = Vec::new();
        let _ = reader.read_to_end(&mut got);
        assert_eq!(got, b"through the pipe");
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "still a FIFO");
        assert_eq!(listing(&d), ["pipe"]);
    }

    #[test]
    fn device_and_stdout_paths_are_written_directly() {
        use std::os::unix::fs::FileTypeExt;
        assert_eq!(destination(Path::new("/dev/null")).unwrap(), Destination::Direct);
        assert_eq!(destination(Path::new("/dev/stdout")).unwrap(), Destination::Direct);
        assert_eq!(destination(Path::new("/proc/self/fd/1")).unwrap(), Destination::Direct);
        // checked before the write below, so that a regression cannot replace the device
        assert_eq!(destination(Path::new("/dev/full")).unwrap(), Destination::Direct);
        let e = write_atomic(Path::new("/dev/full"), b"x").unwrap_err().to_string();
        assert!(e.contains("/dev/full"), "{e}");
        assert!(
            std::fs::metadata("/dev/full").unwrap().file_type().is_char_device(),
            "/dev/full is not replaced"
        );
        assert!(destination(Path::new("/dev")).is_err());
    }

    #[test]
    fn temp_names_map_back_to_the_user_path() {
        let t = temp_name("simulate", "run");
        assert_eq!(parse_temp_name(&t).map(|p| p.0), Some("simulate"));
        assert_eq!(user_path(&Path::new("out").join(&t).join("cg.csv")), "out/simulate/cg.csv");
        assert_eq!(user_path(Path::new("out/.cg.csv.egress-12-3.tmp")), "out/cg.csv");
        assert_eq!(parse_temp_name(".x.egress-1-2.png"), None);
        assert_eq!(parse_temp_name(".egress-run"), None);
    }

    #[test]
    fn a_committed_run_replaces_the_old_one_whole_and_a_dropped_one_leaves_it() {
        let d = scratch("replace");
        let target = d.join("run");
        let first = RunDir::begin(&target).unwrap();
        std::fs::write(first.path().join("a.csv"), "1").unwrap();
        std::fs::write(first.path().join("old_only.csv"), "1").unwrap();
        first.commit().unwrap();
        assert_eq!(listing(&target), [".egress-run", "a.csv", "old_only.csv"]);

        let failed = RunDir::begin(&target).unwrap();
        std::fs::write(failed.path().join("a.csv"), "half").unwrap();
        drop(failed);
        assert_eq!(std::fs::read_to_string(target.join("a.csv")).unwrap(), "1");
        assert_eq!(listing(&d), ["run"], "the failed run's staging folder is gone");

        let second = RunDir::begin(&target).unwrap();
        std::fs::write(second.path().join("a.csv"), "2").unwrap();
        second.commit().unwrap();
        assert_eq!(listing(&target), [".egress-run", "a.csv"], "no file of the old run survives");
        assert_eq!(std::fs::read_to_string(target.join("a.csv")).unwrap(), "2");
        assert_eq!(listing(&d), ["run"]);
    }

    #[test]
    fn a_foreign_folder_or_a_file_is_not_replaced() {
        let d = scratch("foreign");
        std::fs::create_dir_all(d.join("mine")).unwrap();
        std::fs::write(d.join("mine/notes.txt"), "keep").unwrap();
        let e = RunDir::begin(&d.join("mine")).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("no .egress-run marker"), "{e}");
        std::fs::write(d.join("file"), "x").unwrap();
        assert!(RunDir::begin(&d.join("file")).unwrap_err().to_string().contains("not a folder"));
        std::fs::create_dir_all(d.join("empty")).unwrap();
        RunDir::begin(&d.join("empty")).unwrap().commit().unwrap();
        assert_eq!(std::fs::read_to_string(d.join("mine/notes.txt")).unwrap(), "keep");
    }

    #[test]
    fn concurrent_runs_into_one_folder_leave_one_whole_run() {
        let d = scratch("concurrent");
        let target = d.join("run");
        std::thread::scope(|s| {
            for k in 0..8 {
                let target = &target;
                s.spawn(move || {
                    let r = RunDir::begin(target).unwrap();
                    for f in 0..5 {
                        std::fs::write(r.path().join(format!("f{f}.txt")), format!("{k}")).unwrap();
                    }
                    r.commit().unwrap();
                });
            }
        });
        let texts: Vec<String> =
            (0..5).map(|f| std::fs::read_to_string(target.join(format!("f{f}.txt"))).unwrap()).collect();
        assert!(texts.iter().all(|t| t == &texts[0]), "mixed folder: {texts:?}");
        assert_eq!(listing(&d), ["run"]);
    }

    #[test]
    fn stale_entries_of_dead_processes_are_removed() {
        let d = scratch("stale");
        // pid 0 is never a user process (no /proc/0)
        std::fs::create_dir_all(d.join(".run.egress-0-7.run")).unwrap();
        std::fs::write(d.join(".cg.csv.egress-0-8.tmp"), "x").unwrap();
        write_atomic(&d.join("cg.csv"), b"y").unwrap();
        assert_eq!(listing(&d), ["cg.csv"]);
    }
}
