//! The fuzz targets' checks (`fuzz/src/checks.rs`) under `cargo test`, for machines without a nightly
//! toolchain: every seed of `fuzz/seeds/<target>/`, then seeds mutated at random (bit flips,
//! insertions, deletions, duplicated and spliced ranges, numbers replaced by extreme values) and
//! random text. A check panics when a parser panics, when an error does not name the input, or when
//! an accepted input breaks the model's invariants; proptest then shrinks the input and reports it.
//! The runs are deterministic (a fixed ChaCha seed). `fuzz/seeds/<target>/crash-*` files are inputs
//! the fuzzing campaign found (see `validation/reliability/fuzz.md`); each also has a test here
//! that checks the message it now gets.

#[path = "../fuzz/src/checks.rs"]
mod checks;

use std::path::PathBuf;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

type Check = fn(&[u8]) -> usize;

fn seed_dir(target: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds").join(target)
}

/// The seeds of `target`, sorted by file name.
fn seeds(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = seed_dir(target);
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| {
            let p = e.unwrap().path();
            (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap())
        })
        .collect();
    v.sort();
    assert!(!v.is_empty(), "{}: no seeds", dir.display());
    v
}

/// Values that sit on the edges of what the parsers check.
const EXTREMES: &[&str] = &[
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "4.9e-324",
    "1e-320",
    "0",
    "-0",
    "-1",
    "1e999",
    "18446744073709551616",
    "9223372036854775807",
    "100000",
    "1e15",
    "0x10",
    "",
    "\"",
    "(",
    ")",
    "[",
    "]",
    ",",
    "=",
    "\n",
];

/// One edit of a seed; positions are taken modulo the current length.
#[derive(Debug, Clone)]
enum Edit {
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize, usize),
    Splice(usize, usize, usize, usize),
    Extreme(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let pos = any::<usize>();
    prop_oneof![
        (pos, 0u8..8).prop_map(|(p, b)| Edit::Flip(p, b)),
        (pos, proptest::collection::vec(any::<u8>(), 1..8)).prop_map(|(p, b)| Edit::Insert(p, b)),
        (pos, 1usize..64).prop_map(|(p, n)| Edit::Delete(p, n)),
        (pos, 1usize..256, pos).prop_map(|(p, n, at)| Edit::Duplicate(p, n, at)),
        (pos, any::<usize>(), pos, 1usize..512).prop_map(|(p, s, from, n)| Edit::Splice(p, s, from, n)),
        (pos, 0..EXTREMES.len()).prop_map(|(p, k)| Edit::Extreme(p, k)),
    ]
}

/// The number (or word) at or after `p`: its byte range.
fn token_after(b: &[u8], p: usize) -> (usize, usize) {
    let is_num = |c: u8| c.is_ascii_alphanumeric() || matches!(c, b'.' | b'-' | b'+' | b'_');
    let start = (p..b.len()).find(|&i| b[i].is_ascii_digit()).unwrap_or(p);
    let mut s = start;
    while s > 0 && is_num(b[s - 1]) {
        s -= 1;
    }
    let mut e = start;
    while e < b.len() && is_num(b[e]) {
        e += 1;
    }
    (s, e)
}

fn apply(seed: &[u8], edits: &[Edit], all: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for e in edits {
        let at = |p: usize, b: &Vec<u8>| if b.is_empty() { 0 } else { p % (b.len() + 1) };
        match e {
            Edit::Flip(p, bit) => {
                if !b.is_empty() {
                    let i = p % b.len();
                    b[i] ^= 1 << bit;
                }
            }
            Edit::Insert(p, bytes) => {
                let i = at(*p, &b);
                b.splice(i..i, bytes.iter().copied());
            }
            Edit::Delete(p, n) => {
                let i = at(*p, &b);
                let j = (i + n).min(b.len());
                b.drain(i..j);
            }
            Edit::Duplicate(p, n, to) => {
                let i = at(*p, &b);
                let j = (i + n).min(b.len());
                let piece = b[i..j].to_vec();
                let k = at(*to, &b);
                b.splice(k..k, piece);
            }
            Edit::Splice(p, s, from, n) => {
                let other = &all[s % all.len()].1;
                let i = if other.is_empty() { 0 } else { from % other.len() };
                let j = (i + n).min(other.len());
                let k = at(*p, &b);
                b.splice(k..k, other[i..j].iter().copied());
            }
            Edit::Extreme(p, k) => {
                let (s, e) = token_after(&b, at(*p, &b).min(b.len()));
                b.splice(s..e, EXTREMES[*k].bytes());
            }
        }
    }
    b
}

/// A mutated seed, shown as text when proptest reports it.
#[derive(Clone)]
struct Input {
    seed: String,
    edits: Vec<Edit>,
    input: Vec<u8>,
}

impl std::fmt::Debug for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "seed {} with {:?}:\n{}", self.seed, self.edits, String::from_utf8_lossy(&self.input))
    }
}

fn runner(cases: u32) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

/// Every seed, then `cases` mutated seeds and `cases / 4` random texts, through `check`.
fn fuzz(target: &str, check: Check, cases: u32) {
    let all = seeds(target);
    for (name, bytes) in &all {
        let r = std::panic::catch_unwind(|| check(bytes));
        assert!(r.is_ok(), "seed {target}/{name} fails its check");
    }
    let n = all.len();
    let shared = std::sync::Arc::new(all);
    let mutated = (0..n, proptest::collection::vec(edit(), 1..6)).prop_map(move |(s, edits)| {
        let input = apply(&shared[s].1, &edits, &shared);
        Input { seed: shared[s].0.clone(), edits, input }
    });
    runner(cases)
        .run(&mutated, |m| {
            check(&m.input);
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{target}: {e}"));
    let text = "[-+0-9a-zA-Z_.,:;()\\[\\]{}\"'= \t\r\n]{0,300}";
    runner(cases / 4)
        .run(&text, |t| {
            check(t.as_bytes());
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{target}: {e}"));
    runner(cases / 8)
        .run(&proptest::collection::vec(any::<u8>(), 0..300), |b| {
            check(&b);
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{target}: {e}"));
}

/// The project's own files among the seeds pass every stage of their check.
fn accepted(target: &str, check: Check, files: &[(&str, usize)]) {
    for (file, stages) in files {
        let bytes = std::fs::read(seed_dir(target).join(file)).unwrap();
        assert_eq!(check(&bytes), *stages, "{target}/{file}: stages accepted");
    }
}

#[test]
fn csv() {
    accepted(
        "csv",
        checks::csv,
        &[("synth-occupant-accel.csv", 2), ("cg-disp-in.csv", 2), ("pulse-only.csv", 1), ("nan.csv", 0)],
    );
    fuzz("csv", checks::csv, 4000);
}

#[test]
fn occupant() {
    accepted(
        "occupant",
        checks::occupant,
        &[("gebod-50m.ron", 1), ("atb-95m.ron", 1), ("hybrid3-50m.ron", 1)],
    );
    fuzz("occupant", checks::occupant, 1500);
}

#[test]
fn seat() {
    accepted("seat", checks::seat, &[("aces2.ron", 1), ("tower.ron", 1)]);
    fuzz("seat", checks::seat, 800);
}

#[test]
fn lumped() {
    accepted("lumped", checks::lumped, &[("tower-145lb-bilinear.ron", 1), ("sim-F14KDJF-linear.ron", 1)]);
    fuzz("lumped", checks::lumped, 5000);
}

#[test]
fn set() {
    // Each line that parses counts once, a scenario that then validates once more.
    accepted(
        "set",
        checks::set,
        &[
            ("combo-short-run.txt", 6),
            ("pitch_H_deg_10.txt", 2),
            ("dt_s_abc.txt", 1),
            ("pitch_LT_deg_-91.txt", 1),
        ],
    );
    fuzz("set", checks::set, 10000);
}

#[test]
fn atb() {
    // The deck is imported (1) and its occupant (1) and seat (1) validate; the body file parses (1).
    accepted("atb", checks::atb, &[("ejection.lin", 3), ("gebod-50m.ain", 1)]);
    fuzz("atb", checks::atb, 400);
}

#[test]
fn edits_change_the_seed_as_described() {
    let all = vec![("a".to_string(), b"x=12.5\n".to_vec())];
    assert_eq!(apply(&all[0].1, &[Edit::Extreme(0, 0)], &all), b"x=NaN\n");
    assert_eq!(apply(&all[0].1, &[Edit::Delete(1, 3)], &all), b"x.5\n");
    assert_eq!(apply(&all[0].1, &[Edit::Duplicate(0, 2, 7)], &all), b"x=12.5\nx=");
    assert_eq!(apply(&all[0].1, &[Edit::Flip(0, 0)], &all), b"y=12.5\n");
    assert_eq!(apply(&all[0].1, &[Edit::Splice(0, 0, 2, 2)], &all), b"12x=12.5\n");
}

/// The error `check`'s parser gives for seed `target/file`, as text.
fn error_of(target: &str, file: &str) -> String {
    let text = std::fs::read_to_string(seed_dir(target).join(file)).unwrap();
    let r = match target {
        "csv" => egress::io::testdata::parse_csv(checks::CSV_FILE, "x", &text).map(|_| ()),
        "lumped" => egress::lumped::model::LumpedModel::from_ron_str(checks::LUMPED_FILE, &text).map(|_| ()),
        _ => unreachable!("no regression reader for {target}"),
    };
    r.expect_err(file).to_string()
}

/// `1e308` g is finite but not in m/s^2: it was accepted as an infinite acceleration.
#[test]
fn regression_csv_value_overflowing_in_si() {
    let e = error_of("csv", "crash-si-overflow.csv");
    assert_eq!(e, "fuzz-input.csv:3: `seat_accel`: `1e308` is out of range (overflows when converted to SI)");
}

/// A weight of 1e-320 lbf passed `> 0` but made k/m infinite.
#[test]
fn regression_lumped_subnormal_mass() {
    let e = error_of("lumped", "crash-subnormal-weight.ron");
    assert!(e.starts_with("fuzz-lumped.ron: field `k_N_per_m`: stiffness / mass = inf 1/s^2"), "{e}");
}

/// A finite damping ratio whose damping rate 2 c w0 overflows.
#[test]
fn regression_lumped_damping_overflow() {
    let e = error_of("lumped", "crash-damping-overflow.ron");
    assert!(
        e.starts_with("fuzz-lumped.ron: field `damping_ratio`: 1e307 gives a damping rate 2 c w0 = inf 1/s"),
        "{e}"
    );
}
