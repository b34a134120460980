//! Bounds on the sizes egress computes from user input (steps, samples, rates, durations), checked
//! before anything is allocated, so a mistyped duration is refused (exit 2, with the size asked for and
//! the limit) instead of exhausting memory. The limits sit far above every real use: a seat pulse is
//! a fraction of a second, a test record a few seconds at 10-20 kHz.

use crate::{Error, Result};

/// Most samples of one sampled series (a pulse, a test record, a lumped run): 10 million, 16 s at
/// 625 kHz or 1000 s at 10 kHz; a few hundred MB with the arrays that go with them.
pub const MAX_SAMPLES: usize = 10_000_000;

/// Most steps of one multibody run (the pulse phase, every step recorded): 100 000, 10 s at the
/// default 1e-4 s step, about 1.3 GB of record and output files (13 kB per step measured on the
/// default GEBOD/ACES II run).
pub const MAX_STEPS: usize = 100_000;

/// Most runs of one sweep design (factorial cells times hypercube samples): 1 million, about a week of
/// default runs on a 2-core machine; more is a mistyped plan, refused before the design is built.
pub const MAX_RUNS: usize = 1_000_000;

/// Most worker threads of a sweep (`--jobs`).
pub const MAX_JOBS: u64 = 1024;

/// Most steps of the 1 g settle (not recorded step by step): 1 million, 100 s at 1e-4 s.
pub const MAX_SETTLE_STEPS: usize = 1_000_000;

/// The number of intervals of `interval` in `span` (both in the same unit, usually s), refused with an
/// input error naming `what` (the flag or field) when it exceeds `max` or is not a finite count.
pub fn count(what: &str, span: f64, interval: f64, max: usize, unit_hint: &str) -> Result<usize> {
    check(span, interval, max, unit_hint).map_err(|msg| Error::input(what, msg))
}

/// [`count`], with the refusal as a bare message (for callers that name the field their own way).
pub fn check(span: f64, interval: f64, max: usize, unit_hint: &str) -> std::result::Result<usize, String> {
    let n = span / interval;
    if !(n.is_finite() && n >= 0.0) {
        return Err(format!("{span} / {interval} is not a finite number of {unit_hint}"));
    }
    if n > max as f64 {
        return Err(format!(
            "asks for {n:.3e} {unit_hint} ({span} / {interval}); egress allows at most {max} per run: \
             shorten the span or coarsen the interval"
        ));
    }
    Ok(n.ceil() as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_within_the_limit_pass_and_beyond_it_are_refused_before_allocation() {
        assert_eq!(count("--duration", 0.4, 1e-4, MAX_SAMPLES, "samples").unwrap(), 4000);
        let e = count("duration_s", 1e6, 1e-4, MAX_STEPS, "steps").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let msg = e.to_string();
        assert!(
            msg.starts_with("duration_s:") && msg.contains("1.000e10") && msg.contains("100000"),
            "{msg}"
        );
        assert!(count("--rate-hz", 1.0, 0.0, MAX_SAMPLES, "samples").is_err());
        assert!(count("x", f64::NAN, 1.0, MAX_SAMPLES, "samples").is_err());
    }
}
