//! The design of a sweep: which `--set` values each run applies. A full factorial over the
//! `--vary KEY=V1,V2,...` lists and a plan file's lists (the first factor varies slowest), optionally
//! crossed with a seeded Latin hypercube over continuous ranges (the hypercube's sample varies
//! fastest). Run ids number the runs in that order from 1. Deterministic: the same plan and flags
//! give the same runs, on every machine.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::io::ron::parse_ron;
use crate::limits::MAX_RUNS;
use crate::{Error, Result};

/// One factor of the full factorial: a `--set` key and its values (as `--set` reads them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Factor {
    /// The `--set` key.
    pub key: String,
    /// Its values, in order.
    pub values: Vec<String>,
}

/// One dimension of the Latin hypercube: a numeric `--set` key and its range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Range {
    /// The `--set` key (a number).
    pub key: String,
    /// Lower end of the range, in the key's own unit.
    pub min: f64,
    /// Upper end of the range, in the key's own unit.
    pub max: f64,
}

/// A seeded Latin hypercube: `samples` points, each range cut into `samples` equal strata, every
/// stratum of every range used once, the point placed uniformly inside its stratum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hypercube {
    /// Seed of the ChaCha8 generator that draws the strata permutations and the offsets.
    pub seed: u64,
    /// Number of points, >= 1.
    pub samples: usize,
    /// The ranges.
    pub ranges: Vec<Range>,
}

/// A plan file (`--plan PLAN.ron`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// Full-factorial lists (after those of `--vary`).
    #[serde(default)]
    pub factors: Vec<Factor>,
    /// A Latin hypercube crossed with the factorial.
    #[serde(default)]
    pub hypercube: Option<Hypercube>,
}

/// One run: its id and the `--set` values it applies, in the design's key order.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// 1-based run number.
    pub id: usize,
    /// `(key, value)` pairs.
    pub values: Vec<(String, String)>,
}

impl Run {
    /// The run's id as written (`r0001`).
    pub fn name(&self) -> String {
        format!("r{:04}", self.id)
    }
}

/// The runs of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The keys every run sets, in column order.
    pub keys: Vec<String>,
    /// The runs, by id.
    pub runs: Vec<Run>,
}

/// `KEY=V1,V2,...` of `--vary` as a factor.
pub fn parse_vary(text: &str) -> Result<Factor> {
    let bad = |m: String| Error::input("--vary", m);
    let (k, v) = text.split_once('=').ok_or_else(|| bad(format!("`{text}`: expected KEY=V1,V2,...")))?;
    let values: Vec<String> = v.split(',').map(|s| s.trim().to_string()).collect();
    if k.trim().is_empty() || values.iter().any(|s| s.is_empty()) {
        return Err(bad(format!("`{text}`: expected KEY=V1,V2,... with no empty value")));
    }
    Ok(Factor { key: k.trim().to_string(), values })
}

/// Read a plan file.
pub fn read_plan(path: &std::path::Path) -> Result<Plan> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_ron(&path.display().to_string(), &text)
}

/// The unit-interval points of a Latin hypercube: `n` points in `d` dimensions, drawn from `seed`.
pub fn latin_hypercube(seed: u64, n: usize, d: usize) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut pts = vec![vec![0.0; d]; n];
    for j in 0..d {
        // Fisher-Yates permutation of the strata
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            perm.swap(i, rng.gen_range(0..=i));
        }
        for (i, p) in pts.iter_mut().enumerate() {
            p[j] = (perm[i] as f64 + rng.gen::<f64>()) / n as f64;
        }
    }
    pts
}

/// The refusal of a design of `what` runs.
fn too_many(what: &str) -> Error {
    Error::input(
        "plan",
        format!("the design has {what} runs (factor values times hypercube samples); at most {MAX_RUNS}"),
    )
}

impl Design {
    /// The design of `factors` (full factorial, first slowest) crossed with `cube` (fastest).
    /// Errors name the key: a key given twice, a factor with no values, an empty or reversed range.
    pub fn new(factors: &[Factor], cube: Option<&Hypercube>) -> Result<Design> {
        let mut keys: Vec<String> = factors.iter().map(|f| f.key.clone()).collect();
        let mut points: Vec<Vec<String>> = Vec::new();
        // the design's size, refused before anything is allocated
        let cells = factors.iter().try_fold(1usize, |n, f| n.checked_mul(f.values.len()));
        let size = cells.and_then(|n| n.checked_mul(cube.map_or(1, |c| c.samples)));
        let (Some(cells), Some(n)) = (cells, size) else {
            return Err(too_many("more than 2^64"));
        };
        if n > MAX_RUNS {
            return Err(too_many(&n.to_string()));
        }
        if let Some(c) = cube {
            if c.samples == 0 {
                return Err(Error::input("plan", "hypercube.samples must be >= 1"));
            }
            for r in &c.ranges {
                if !(r.min.is_finite() && r.max.is_finite() && r.min <= r.max) {
                    return Err(Error::input(
                        "plan",
                        format!(
                            "hypercube range `{}`: min {} and max {} must be finite, min <= max",
                            r.key, r.min, r.max
                        ),
                    ));
                }
                keys.push(r.key.clone());
            }
            points = latin_hypercube(c.seed, c.samples, c.ranges.len())
                .iter()
                .map(|u| {
                    c.ranges.iter().zip(u).map(|(r, x)| format!("{}", r.min + (r.max - r.min) * x)).collect()
                })
                .collect();
        }
        for (i, k) in keys.iter().enumerate() {
            if keys[..i].contains(k) {
                return Err(Error::input("--vary", format!("key `{k}` is varied twice")));
            }
        }
        if let Some(f) = factors.iter().find(|f| f.values.is_empty()) {
            return Err(Error::input("--vary", format!("key `{}` has no values", f.key)));
        }
        if points.is_empty() {
            points.push(Vec::new());
        }
        let mut runs = Vec::with_capacity(cells * points.len());
        for c in 0..cells {
            // mixed-radix digits of c, the last factor fastest
            let mut rest = c;
            let mut idx = vec![0; factors.len()];
            for (j, f) in factors.iter().enumerate().rev() {
                idx[j] = rest % f.values.len();
                rest /= f.values.len();
            }
            for p in &points {
                let mut values: Vec<(String, String)> =
                    factors.iter().zip(&idx).map(|(f, &i)| (f.key.clone(), f.values[i].clone())).collect();
                values.extend(keys[factors.len()..].iter().cloned().zip(p.iter().cloned()));
                runs.push(Run { id: runs.len() + 1, values });
            }
        }
        Ok(Design { keys, runs })
    }
}

/// Shard `i` of `n` (`I/N` of `--shard`, 1-based): a contiguous block of runs, so that runs
/// sharing a settle (neighbours in the factorial) tend to share a shard. Every run is in exactly
/// one shard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based shard number.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Parse `I/N` (1 <= I <= N).
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = || Error::input("--shard", format!("`{text}`: expected I/N with 1 <= I <= N"));
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) =
            (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// The runs of `runs` in this shard.
    pub fn select<'a>(&self, runs: &'a [Run]) -> &'a [Run] {
        let n = runs.len();
        &runs[(self.index - 1) * n / self.count..self.index * n / self.count]
    }
}
