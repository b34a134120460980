//! What the curve loop ([`crate::residual::curve`]) and the tower loop ([`crate::residual::tower`]) share: the
//! forward-selection driver over a [`driver::SelectionProblem`], the parameter layout, and the verdict.

pub mod driver;
pub mod layout;
pub mod verdict;

pub use verdict::Verdict;

#[cfg(test)]
mod tests {
    use std::path::{Path, PathBuf};

    fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                sources(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }

    /// Forward selection lives in one place: the rounds, the gate sequence and the ambiguity rule are
    /// spelled out (outside comments) only in `select/` (and the gates' definitions in `gates.rs`), so neither loop carries its own copy.
    #[test]
    fn forward_selection_is_written_once() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/residual");
        let mut files = Vec::new();
        sources(&root, &mut files);
        assert!(
            files.iter().any(|p| p.ends_with("curve/problem.rs"))
                && files.iter().any(|p| p.ends_with("tower/mod.rs"))
        );
        let markers = ["first_failed(", "AMBIGUITY_COSINE", "for round in", "fn cosine("];
        for f in &files {
            let rel = f.strip_prefix(&root).unwrap().to_string_lossy().replace('\\', "/");
            // the driver's own module (this test names the markers) and the gates' definitions
            if rel.starts_with("select/") || rel == "gates.rs" {
                continue;
            }
            let text = std::fs::read_to_string(f).unwrap();
            for (n, line) in text.lines().enumerate() {
                let code = line.trim_start();
                if code.starts_with("//") {
                    continue;
                }
                for m in markers {
                    assert!(!code.contains(m), "{rel}:{}: `{m}` outside the selection driver: {line}", n + 1);
                }
            }
        }
    }
}
