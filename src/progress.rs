//! Progress of a long command on stderr: an indicatif bar when stderr is a terminal, plain lines
//! otherwise (a Slurm log, a pipe, CI), at most one per [`LINE_PERCENT`] % of the work or per
//! [`LINE_SECONDS`] s, whichever comes first, plus the first and the last. Progress is stderr only:
//! no output file and nothing on stdout depends on it.

use std::io::{IsTerminal, Write};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

/// Plain mode prints a line when the work done crosses another multiple of this percentage.
pub const LINE_PERCENT: u64 = 10;
/// Plain mode prints a line at least this often while work is being done.
pub const LINE_SECONDS: u64 = 5;

/// A handle to one command's progress; cheap to clone and shared across threads. The default
/// handle reports nothing.
#[derive(Clone, Default)]
pub struct Progress(Option<Arc<Sink>>);

enum Sink {
    Bar(ProgressBar),
    Lines { label: String, state: Mutex<LineState>, to: Mutex<Box<dyn Write + Send>> },
}

struct LineState {
    done: u64,
    total: u64,
    msg: String,
    start: Instant,
    last: Instant,
    /// The last percentage band (`done * 100 / total / LINE_PERCENT`) a line was printed for.
    band: u64,
}

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let kind = match self.0.as_deref() {
            None => "none",
            Some(Sink::Bar(_)) => "bar",
            Some(Sink::Lines { .. }) => "lines",
        };
        write!(f, "Progress({kind})")
    }
}

impl Progress {
    /// No progress at all (library callers, tests).
    pub fn none() -> Progress {
        Progress(None)
    }

    /// Progress of `total` steps of work named `label` on stderr: a bar on a terminal, plain lines
    /// otherwise.
    pub fn stderr(label: &str, total: u64) -> Progress {
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(total);
            if let Ok(style) = ProgressStyle::with_template(
                "{prefix} {elapsed_precise} [{bar:40}] {pos}/{len} {msg} (ETA {eta})",
            ) {
                bar.set_style(style);
            }
            bar.set_prefix(label.to_string());
            Progress(Some(Arc::new(Sink::Bar(bar))))
        } else {
            Progress::lines(label, total, Box::new(std::io::stderr()))
        }
    }

    /// Plain lines into `to` (what [`Progress::stderr`] does off a terminal; tests give a buffer).
    pub fn lines(label: &str, total: u64, to: Box<dyn Write + Send>) -> Progress {
        let now = Instant::now();
        let state = LineState { done: 0, total, msg: String::new(), start: now, last: now, band: 0 };
        Progress(Some(Arc::new(Sink::Lines {
            label: label.to_string(),
            state: Mutex::new(state),
            to: Mutex::new(to),
        })))
    }

    /// Add `n` steps to the total (work found as it goes, e.g. a selection round's candidates).
    pub fn add_total(&self, n: u64) {
        match self.0.as_deref() {
            None => {}
            Some(Sink::Bar(b)) => b.inc_length(n),
            Some(Sink::Lines { state, .. }) => {
                if let Ok(mut s) = state.lock() {
                    s.total += n;
                }
            }
        }
    }

    /// Name the phase the work is in; a plain line says so when it changes.
    pub fn set_message(&self, msg: impl Into<String>) {
        let msg = msg.into();
        match self.0.as_deref() {
            None => {}
            Some(Sink::Bar(b)) => b.set_message(msg),
            Some(sink @ Sink::Lines { state, .. }) => {
                let line = match state.lock() {
                    Ok(mut s) if s.msg != msg => {
                        s.msg = msg;
                        s.last = Instant::now();
                        Some(s.line())
                    }
                    _ => None,
                };
                sink.print(line);
            }
        }
    }

    /// `n` more steps done.
    pub fn inc(&self, n: u64) {
        match self.0.as_deref() {
            None => {}
            Some(Sink::Bar(b)) => b.inc(n),
            Some(sink @ Sink::Lines { state, .. }) => {
                let line = match state.lock() {
                    Ok(mut s) => {
                        s.done += n;
                        let band = s.band_now();
                        let due = s.last.elapsed() >= Duration::from_secs(LINE_SECONDS);
                        (band > s.band || due).then(|| {
                            s.band = band;
                            s.last = Instant::now();
                            s.line()
                        })
                    }
                    Err(_) => None,
                };
                sink.print(line);
            }
        }
    }

    /// The work is over: the bar is cleared; a plain line gives the count and the time taken.
    pub fn finish(&self) {
        match self.0.as_deref() {
            None => {}
            Some(Sink::Bar(b)) => b.finish_and_clear(),
            Some(sink @ Sink::Lines { state, .. }) => {
                let line = state.lock().ok().map(|s| {
                    format!("done: {}/{} in {:.1} s", s.done, s.total, s.start.elapsed().as_secs_f64())
                });
                sink.print(line);
            }
        }
    }
}

impl LineState {
    fn band_now(&self) -> u64 {
        (self.done.min(self.total) * 100).checked_div(self.total).unwrap_or(100) / LINE_PERCENT
    }

    fn line(&self) -> String {
        let t = self.start.elapsed().as_secs_f64();
        let pct = (self.done.min(self.total) * 100).checked_div(self.total).unwrap_or(100);
        let eta = if self.done > 0 && self.done < self.total {
            format!(", ETA {:.0} s", t / self.done as f64 * (self.total - self.done) as f64)
        } else {
            String::new()
        };
        let msg = if self.msg.is_empty() { String::new() } else { format!(" {}", self.msg) };
        format!("{}/{} ({pct} %){msg}, {t:.1} s{eta}", self.done, self.total)
    }
}

impl Sink {
    fn print(&self, line: Option<String>) {
        if let (Some(line), Sink::Lines { label, to, .. }) = (line, self) {
            if let Ok(mut w) = to.lock() {
                // progress is advisory: a closed stderr must not stop the work
                let _ = writeln!(w, "{label}: {line}");
                let _ = w.flush();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Default)]
    struct Buf(Arc<Mutex<Vec<u8>>>);
    impl Write for Buf {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().map_err(|_| std::io::Error::other("poisoned"))?.extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn plain_lines_are_rate_limited_by_percent() {
        let buf = Buf::default();
        let p = Progress::lines("sweep", 100, Box::new(buf.clone()));
        p.set_message("runs");
        for _ in 0..100 {
            p.inc(1);
        }
        p.finish();
        let text = String::from_utf8(buf.0.lock().unwrap().clone()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        // the phase line, one per 10 % band (10 of them), the final line
        assert_eq!(lines.len(), 12, "{text}");
        assert!(lines.iter().all(|l| l.starts_with("sweep: ")), "{text}");
        assert!(lines[10].starts_with("sweep: 100/100 (100 %) runs"), "{text}");
        assert!(lines[11].starts_with("sweep: done: 100/100 in "), "{text}");
    }

    #[test]
    fn a_growing_total_and_no_sink() {
        let buf = Buf::default();
        let p = Progress::lines("loop", 0, Box::new(buf.clone()));
        p.add_total(4);
        p.inc(2);
        let text = String::from_utf8(buf.0.lock().unwrap().clone()).unwrap();
        assert!(text.contains("loop: 2/4 (50 %)"), "{text}");
        Progress::none().inc(1);
        assert_eq!(format!("{:?}", Progress::none()), "Progress(none)");
    }
}
