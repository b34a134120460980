//! Every command in README.md's fenced `sh` blocks, run as a newcomer pastes it: from the root of a
//! fresh copy of the repository, one line at a time, in the README's order, each line's exit code
//! checked (issue 23: "a test runs every fenced command in the README, from a fresh clone's root").
//!
//! - **A fresh clone's root**: a temporary folder holding the files git tracks (`git ls-files`, as they
//!   are in the work tree, so an edited README is tested before it is committed) and nothing else: no
//!   `target/`, no `out/` left by earlier runs, no untracked file a command could lean on.
//! - **`cargo run --release -- ARGS`** runs the binary this test was built with
//!   (`CARGO_BIN_EXE_egress`) with the same ARGS, and a bare `egress ARGS` does too (a shell function
//!   in the line's `bash`): nesting cargo would rebuild the crate inside its own test. Any other
//!   `cargo` line fails the test, except `cargo test --locked`, which is the command that runs this
//!   test: it is checked by finding it in `.ci/run`, and listed as such.
//! - **Exit codes**: 0, or the code the line's comment gives as `# exits N`.
//! - Every line is listed with its exit code and wall time (`-- --nocapture`), and the whole README
//!   is checked, not a sample: a failure names each line that failed with the end of its stderr.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// One command of the README.
#[derive(Debug)]
struct ReadmeCommand {
    /// 1-based line in README.md.
    line: usize,
    /// The text as pasted (continuation lines joined).
    text: String,
    /// The exit code the README gives for it.
    expected: i32,
}

/// The commands of every fenced `sh` block of `readme`, with their expected exit codes.
fn commands(readme: &str) -> Vec<ReadmeCommand> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending: Option<(usize, String)> = None;
    for (i, raw) in readme.lines().enumerate() {
        let l = raw.trim_end();
        if !in_sh {
            in_sh = l.trim() == "```sh";
            continue;
        }
        if l.trim() == "```" {
            in_sh = false;
            continue;
        }
        let (start, mut text) = pending.take().unwrap_or((i + 1, String::new()));
        if let Some(head) = l.strip_suffix('\\') {
            text.push_str(head);
            pending = Some((start, text));
            continue;
        }
        text.push_str(l);
        let t = text.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        out.push(ReadmeCommand { line: start, text: t.to_string(), expected: expected_code(t) });
    }
    out
}

/// `# exits N` in a line's comment, else 0.
fn expected_code(line: &str) -> i32 {
    line.split_once("# exits ")
        .and_then(|(_, rest)| rest.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok())
        .unwrap_or(0)
}

/// A fresh copy of the repository's tracked files in a new temporary folder.
fn fresh_root(repo: &Path) -> PathBuf {
    let root = std::env::temp_dir().join(format!("egress-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let ls = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(repo)
        .output()
        .expect("git is needed to list the files a clone holds");
    assert!(ls.status.success(), "git ls-files: {}", String::from_utf8_lossy(&ls.stderr));
    let mut n = 0;
    for rel in ls.stdout.split(|&b| b == 0).filter(|r| !r.is_empty()) {
        let rel = Path::new(std::str::from_utf8(rel).unwrap());
        let from = repo.join(rel);
        if !from.is_file() {
            continue; // deleted in the work tree, not yet committed
        }
        let to = root.join(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(&from, &to).unwrap();
        n += 1;
    }
    assert!(n > 100, "only {n} tracked files copied from {}", repo.display());
    root
}

/// The shell prelude of every line: `cargo run --release --` and `egress` run the built binary.
const PRELUDE: &str = r#"set -o pipefail
cargo() {
    if [ "$1" = run ] && [ "$2" = --release ] && [ "$3" = -- ]; then
        shift 3
        "$EGRESS_BIN" "$@"
    else
        echo "readme_commands: only 'cargo run --release -- ...' runs inside this test, not: cargo $*" >&2
        return 97
    fi
}
egress() { "$EGRESS_BIN" "$@"; }
"#;

#[test]
fn every_readme_command_runs_from_a_fresh_root() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(repo.join("README.md")).unwrap();
    let cmds = commands(&readme);
    assert!(cmds.len() >= 10, "README.md has only {} fenced sh commands", cmds.len());
    let root = fresh_root(repo);
    let ci = std::fs::read_to_string(repo.join(".ci/run")).unwrap();
    let t_all = Instant::now();
    let mut failures = Vec::new();
    for c in &cmds {
        let t0 = Instant::now();
        if c.text.starts_with("cargo test") {
            // the README's test command is the suite this test runs in: .ci/run must run it as written
            let cmd = c.text.split('#').next().unwrap().trim();
            let found = ci.lines().any(|l| l.trim() == cmd);
            eprintln!("README:{:<4} {} -> run by .ci/run: {found}", c.line, c.text);
            if !found {
                failures.push(format!("README:{}: `{cmd}` is not what .ci/run runs", c.line));
            }
            continue;
        }
        let out = Command::new("bash")
            .arg("-c")
            .arg(format!("{PRELUDE}{}", c.text))
            .current_dir(&root)
            .env("EGRESS_BIN", env!("CARGO_BIN_EXE_egress"))
            .stdin(std::process::Stdio::null())
            .output()
            .unwrap();
        let code = out.status.code().unwrap_or(-1);
        eprintln!(
            "README:{:<4} exit {code} (expected {}) {:6.1} s  {}",
            c.line,
            c.expected,
            t0.elapsed().as_secs_f64(),
            c.text
        );
        if code != c.expected {
            let err = String::from_utf8_lossy(&out.stderr);
            let tail: Vec<&str> = err.lines().rev().take(6).collect();
            failures.push(format!(
                "README:{}: `{}` exited {code}, expected {}:\n    {}",
                c.line,
                c.text,
                c.expected,
                tail.into_iter().rev().collect::<Vec<_>>().join("\n    ")
            ));
        }
    }
    eprintln!("{} README commands in {:.1} s", cmds.len(), t_all.elapsed().as_secs_f64());
    failures.extend(slurm_script(&root));
    let _ = std::fs::remove_dir_all(&root);
    assert!(
        failures.is_empty(),
        "{} of {} README commands failed:\n{}",
        failures.len(),
        cmds.len(),
        failures.join("\n")
    );
}

/// `examples/sweep.slurm`, which the README says to submit with `sbatch` after `cargo build
/// --release`: every task of its `#SBATCH --array=A-B` run one after another as Slurm would run it
/// (`bash`, `SLURM_ARRAY_TASK_ID` set), with the built binary where `cargo build --release` puts it;
/// then the merge its comment gives, which must equal the README's unsharded `out/sweep` byte for byte.
fn slurm_script(root: &Path) -> Vec<String> {
    let Ok(script) = std::fs::read_to_string(root.join("examples/sweep.slurm")) else {
        return vec!["examples/sweep.slurm, which the README names, is not among the tracked files".into()];
    };
    let array = script.lines().find_map(|l| l.strip_prefix("#SBATCH --array=")).expect("#SBATCH --array");
    let range = array.split_whitespace().next().unwrap();
    let (a, b) = range.split_once('-').unwrap();
    let (a, b): (u32, u32) = (a.parse().unwrap(), b.parse().unwrap());
    let bin = root.join("target/release/egress");
    std::fs::create_dir_all(bin.parent().unwrap()).unwrap();
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_egress"), &bin).unwrap();
    let mut failures = Vec::new();
    for task in a..=b {
        let t0 = Instant::now();
        let out = Command::new("bash")
            .arg("examples/sweep.slurm")
            .current_dir(root)
            .env("SLURM_ARRAY_TASK_ID", task.to_string())
            .stdin(std::process::Stdio::null())
            .output()
            .unwrap();
        let code = out.status.code().unwrap_or(-1);
        eprintln!("examples/sweep.slurm task {task}/{b}: exit {code} {:6.1} s", t0.elapsed().as_secs_f64());
        if code != 0 {
            failures.push(format!(
                "examples/sweep.slurm task {task}: exit {code}: {}",
                String::from_utf8_lossy(&out.stderr)
            ));
        }
    }
    let merge = script
        .lines()
        .find_map(|l| l.split_once("then join the shards:").map(|(_, c)| c.trim().to_string()))
        .expect("the merge command in the script's comment");
    let out = Command::new("bash").arg("-c").arg(&merge).current_dir(root).output().unwrap();
    let merged = std::fs::read(root.join("study/merged/summary.csv")).unwrap_or_default();
    let unsharded = std::fs::read(root.join("out/sweep/summary.csv")).unwrap_or_default();
    eprintln!("{merge}: exit {:?}; equals out/sweep/summary.csv: {}", out.status.code(), merged == unsharded);
    if !out.status.success() || merged.is_empty() || merged != unsharded {
        failures.push(format!(
            "`{merge}`: exit {:?}, merged summary.csv {} the README's unsharded out/sweep/summary.csv: {}",
            out.status.code(),
            if merged == unsharded { "equals" } else { "differs from" },
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    failures
}

#[test]
fn the_extraction_reads_blocks_continuations_and_exit_codes() {
    let md = "text\n```sh\n# a comment\ncargo run --release -- simulate   # exits 1: why\negress a \\\n  --b c\n```\n```text\nnot a command\n```\n";
    let c = commands(md);
    assert_eq!(c.len(), 2, "{c:?}");
    assert_eq!((c[0].line, c[0].expected), (4, 1));
    assert_eq!(c[1].text, "egress a   --b c");
    assert_eq!((c[1].line, c[1].expected), (5, 0));
}
