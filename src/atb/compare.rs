//! Channel-by-channel comparison of a run with a reference run (e.g. ATB V.3 on the same deck).
//!
//! Both sides are CSV tables with a `time[s]` column and unit-bearing headers; a channel is compared
//! when both have the column. The reference's samples set the times; the run is interpolated onto
//! them (linear) within the common time window. Measures per channel: the RMS of the difference as a
//! percentage of the reference's peak magnitude, each side's peak (largest value) and its time, and
//! the peak difference as a percentage of the reference peak. The whole-body C.G. (`cg_x/y/z[m]`) is
//! also compared as a 3-D path: each side's displacement from its first sample, the RMS of the 3-D
//! difference as a percentage of the reference's peak excursion, over the whole window and over its
//! first 0.2 s.
//!
//! A percentage of a base that is 0 (a reference peak of 0, a reference at 0 throughout, a C.G. that
//! does not move) has no value: it is `None` (null in JSON) and the Markdown says `n/a` and why.

use std::path::Path;

use serde::Serialize;

use crate::numerics::interp::bracket;
use crate::{Error, Result};

/// A CSV table of named columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Where it came from (errors, reports).
    pub source: String,
    /// Column names, as in the header.
    pub names: Vec<String>,
    /// Columns, `[column][sample]`.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Parse CSV text: one header row, numeric rows of equal length, a strictly increasing `time[s]`.
    pub fn parse(source: &str, text: &str) -> Result<Table> {
        let mut rd = csv::ReaderBuilder::new().has_headers(true).from_reader(text.as_bytes());
        let names: Vec<String> = rd
            .headers()
            .map_err(|e| Error::input(source, format!("header: {e}")))?
            .iter()
            .map(|s| s.trim().to_string())
            .collect();
        let mut columns = vec![Vec::new(); names.len()];
        for (i, rec) in rd.records().enumerate() {
            let rec = rec.map_err(|e| Error::input(source, format!("line {}: {e}", i + 2)))?;
            if rec.len() != names.len() {
                return Err(Error::input(
                    source,
                    format!("line {}: {} fields, header has {}", i + 2, rec.len(), names.len()),
                ));
            }
            for (k, f) in rec.iter().enumerate() {
                let v: f64 = f.trim().parse().map_err(|_| {
                    Error::input(
                        source,
                        format!("line {}, column `{}`: `{f}` is not a number", i + 2, names[k]),
                    )
                })?;
                if !v.is_finite() {
                    return Err(Error::input(
                        source,
                        format!("line {}, column `{}`: not finite", i + 2, names[k]),
                    ));
                }
                columns[k].push(v);
            }
        }
        let t = Self { source: source.into(), names, columns };
        let time = t.column("time[s]").ok_or_else(|| Error::input(source, "no `time[s]` column"))?;
        if time.len() < 2 {
            return Err(Error::input(source, "need at least 2 rows"));
        }
        if let Some(i) = time.windows(2).position(|w| !(w[1] > w[0])) {
            return Err(Error::input(source, format!("line {}: time[s] must increase strictly", i + 3)));
        }
        Ok(t)
    }

    /// Read `path`: a CSV file, or a run folder holding `atb_channels.csv`.
    pub fn read(path: &Path) -> Result<Table> {
        let file = if path.is_dir() { path.join("atb_channels.csv") } else { path.to_path_buf() };
        let text = crate::io::input::read_text(&file)?;
        Self::parse(&file.display().to_string(), &text)
    }

    /// The column named `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|k| self.columns[k].as_slice())
    }

    /// Sample times \[s\].
    pub fn time(&self) -> &[f64] {
        self.column("time[s]").expect("checked in parse")
    }
}

/// Linear interpolation of `(t, v)` at `x`, held at the ends (`t` has >= 2 samples).
fn at(t: &[f64], v: &[f64], x: f64) -> f64 {
    let (i, w) = bracket(t, x);
    v[i] + (v[i + 1] - v[i]) * w
}

/// Largest value and its time (`t` and `v` not empty).
fn peak(t: &[f64], v: &[f64]) -> (f64, f64) {
    v.iter().zip(t).skip(1).fold((v[0], t[0]), |b, (x, s)| if *x > b.0 { (*x, *s) } else { b })
}

/// `100 x / base`, or `None` when `base` is 0.
fn pct(x: f64, base: f64) -> Option<f64> {
    (base != 0.0).then(|| 100.0 * x / base)
}

/// A percentage for the Markdown (`format` applied to a value), or `n/a (why)`.
fn pct_text(p: Option<f64>, format: fn(f64) -> String, why: &str) -> String {
    p.map_or_else(|| format!("n/a ({why})"), format)
}

/// One compared channel.
#[derive(Debug, Clone, Serialize)]
pub struct ChannelDiff {
    /// Column name.
    pub channel: String,
    /// RMS of run - reference over the common window [unit].
    pub rms_diff: f64,
    /// `rms_diff`, % of the reference's peak magnitude; `None`
    /// when the reference is 0 throughout.
    pub rms_pct_of_peak: Option<f64>,
    /// Reference peak (largest value) and its time [unit, s].
    pub reference_peak: (f64, f64),
    /// Run peak (largest value) and its time [unit, s], within the common window.
    pub run_peak: (f64, f64),
    /// (run peak - reference peak) / |reference peak|, %; `None` when the reference peak is 0.
    pub peak_diff_pct: Option<f64>,
}

/// The 3-D whole-body C.G. path comparison.
#[derive(Debug, Clone, Serialize)]
pub struct CgPathDiff {
    /// Reference's largest 3-D displacement from its first sample \[m\].
    pub reference_peak_excursion_m: f64,
    /// RMS of the 3-D difference of the two displacement paths over the common window \[m\].
    pub rms_m: f64,
    /// `rms_m` as % of the reference's peak excursion; `None` when the reference does not move.
    pub rms_pct: Option<f64>,
    /// The same over the first 0.2 s, %.
    pub rms_pct_first_0_2_s: Option<f64>,
}

/// A run against a reference.
#[derive(Debug, Clone, Serialize)]
pub struct ChannelComparison {
    /// Run source.
    pub run: String,
    /// Reference source.
    pub reference: String,
    /// Common time window \[s\].
    pub window_s: (f64, f64),
    /// C.G. path, when both sides have `cg_x/y/z[m]`.
    pub cg_path: Option<CgPathDiff>,
    /// Channels both sides have (other than time and the C.G.), in the reference's order.
    pub channels: Vec<ChannelDiff>,
    /// Reference channels the run does not have.
    pub missing_in_run: Vec<String>,
}

/// Compare `run` with `reference`: an input error when they have no common time window, no
/// reference sample in it, or no channel in common.
pub fn compare(run: &Table, reference: &Table) -> Result<ChannelComparison> {
    let (tr, tf) = (run.time(), reference.time());
    let (t0, t1) = (tr[0].max(tf[0]), tr[tr.len() - 1].min(tf[tf.len() - 1]));
    if !(t1 > t0) {
        return Err(Error::input(&run.source, format!("no common time window with {}", reference.source)));
    }
    let idx: Vec<usize> = (0..tf.len()).filter(|&i| tf[i] >= t0 && tf[i] <= t1).collect();
    if idx.is_empty() {
        return Err(Error::input(
            &reference.source,
            format!("no sample in the time window it shares with {} ({t0}-{t1} s)", run.source),
        ));
    }
    let cg_names = ["cg_x[m]", "cg_y[m]", "cg_z[m]"];
    let cg_path = match (cg_names.map(|n| run.column(n)), cg_names.map(|n| reference.column(n))) {
        ([Some(rx), Some(ry), Some(rz)], [Some(fx), Some(fy), Some(fz)]) => {
            let r0 = [at(tr, rx, t0), at(tr, ry, t0), at(tr, rz, t0)];
            let f0 = [at(tf, fx, t0), at(tf, fy, t0), at(tf, fz, t0)];
            let (mut peak_ex, mut s, mut n, mut s2, mut n2) = (0.0f64, 0.0, 0usize, 0.0, 0usize);
            for &i in &idx {
                let t = tf[i];
                let df = [fx[i] - f0[0], fy[i] - f0[1], fz[i] - f0[2]];
                let dr = [at(tr, rx, t) - r0[0], at(tr, ry, t) - r0[1], at(tr, rz, t) - r0[2]];
                peak_ex = peak_ex.max((df[0] * df[0] + df[1] * df[1] + df[2] * df[2]).sqrt());
                let e2: f64 = (0..3).map(|k| (dr[k] - df[k]).powi(2)).sum();
                s += e2;
                n += 1;
                if t <= t0 + 0.2 {
                    s2 += e2;
                    n2 += 1;
                }
            }
            let rms = (s / n as f64).sqrt();
            Some(CgPathDiff {
                reference_peak_excursion_m: peak_ex,
                rms_m: rms,
                rms_pct: pct(rms, peak_ex),
                rms_pct_first_0_2_s: pct((s2 / n2.max(1) as f64).sqrt(), peak_ex),
            })
        }
        _ => None,
    };
    let mut channels = Vec::new();
    let mut missing = Vec::new();
    for (k, name) in reference.names.iter().enumerate() {
        if name == "time[s]" || cg_names.contains(&name.as_str()) {
            continue;
        }
        let Some(rv) = run.column(name) else {
            missing.push(name.clone());
            continue;
        };
        let fv = &reference.columns[k];
        let ts: Vec<f64> = idx.iter().map(|&i| tf[i]).collect();
        let fs: Vec<f64> = idx.iter().map(|&i| fv[i]).collect();
        let rs: Vec<f64> = ts.iter().map(|&t| at(tr, rv, t)).collect();
        let mag = fs.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let rms = (fs.iter().zip(&rs).map(|(a, b)| (b - a).powi(2)).sum::<f64>() / fs.len() as f64).sqrt();
        let (wt, wv): (Vec<f64>, Vec<f64>) =
            tr.iter().zip(rv).filter(|(t, _)| **t >= t0 && **t <= t1).map(|(t, v)| (*t, *v)).unzip();
        // a run sampled more coarsely than the window: its values interpolated at the reference's times
        let rp = if wt.is_empty() { peak(&ts, &rs) } else { peak(&wt, &wv) };
        let fp = peak(&ts, &fs);
        channels.push(ChannelDiff {
            channel: name.clone(),
            rms_diff: rms,
            rms_pct_of_peak: pct(rms, mag),
            reference_peak: fp,
            run_peak: rp,
            peak_diff_pct: pct(rp.0 - fp.0, fp.0.abs()),
        });
    }
    if channels.is_empty() && cg_path.is_none() {
        let names: Vec<&str> = run.names.iter().map(String::as_str).filter(|n| *n != "time[s]").collect();
        let more = if names.len() > 6 { format!(", ... ({} in all)", names.len()) } else { String::new() };
        return Err(Error::input(
            &reference.source,
            format!(
                "no channel matches the run's ({}): the run has {}{more}; a channel is compared when both tables have its column, named alike (the C.G. needs all of cg_x[m], cg_y[m], cg_z[m])",
                run.source,
                names[..names.len().min(6)].join(", ")
            ),
        ));
    }
    Ok(ChannelComparison {
        run: run.source.clone(),
        reference: reference.source.clone(),
        window_s: (t0, t1),
        cg_path,
        channels,
        missing_in_run: missing,
    })
}

impl ChannelComparison {
    /// The comparison as a Markdown table (`label_run` and `label_ref` name the two sides).
    pub fn markdown(&self, label_run: &str, label_ref: &str) -> String {
        let mut s = format!(
            "{label_run}: `{}`\n{label_ref}: `{}`\nwindow {:.4}-{:.4} s\n\n",
            self.run, self.reference, self.window_s.0, self.window_s.1
        );
        let one_decimal: fn(f64) -> String = |p| format!("{p:.1} %");
        if let Some(c) = &self.cg_path {
            let why = "reference excursion 0";
            s.push_str(&format!(
                "Whole-body C.G. path (seat frame, displacement from the first sample): RMS of the 3-D difference {:.1} mm = **{}** of {label_ref}'s peak excursion {:.1} mm ({} over the first 0.2 s)\n\n",
                c.rms_m * 1e3,
                pct_text(c.rms_pct, one_decimal, why),
                c.reference_peak_excursion_m * 1e3,
                pct_text(c.rms_pct_first_0_2_s, one_decimal, why)
            ));
        }
        s.push_str(&format!("| channel | {label_ref} peak (at s) | {label_run} peak (at s) | peak diff | RMS diff, % of peak |\n|---|---|---|---|---|\n"));
        for c in &self.channels {
            let peaks_why = if c.run_peak.0 == 0.0 { "both peaks 0" } else { "reference peak 0" };
            let rms_why = if c.rms_diff == 0.0 { "both 0 throughout" } else { "reference 0 throughout" };
            s.push_str(&format!(
                "| {} | {:.4} ({:.4}) | {:.4} ({:.4}) | {} | {} |\n",
                c.channel,
                c.reference_peak.0,
                c.reference_peak.1,
                c.run_peak.0,
                c.run_peak.1,
                pct_text(c.peak_diff_pct, |p| format!("{p:+.1} %"), peaks_why),
                pct_text(c.rms_pct_of_peak, one_decimal, rms_why)
            ));
        }
        if !self.missing_in_run.is_empty() {
            s.push_str(&format!("\nNot in the run: {}\n", self.missing_in_run.join(", ")));
        }
        s
    }
}
