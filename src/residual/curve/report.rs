//! Human table, JSON and residual plots of a [`LoopReport`].

use std::fmt::Write as _;
use std::path::Path;

use crate::plot::{draw, Chart, Line};
use crate::residual::curve::summary::LoopReport;
use crate::units::INCH;
use crate::Result;

fn mm_in(m: f64) -> String {
    format!("{:8.3} mm ({:7.4} in)", m * 1e3, m / INCH)
}

/// The stdout table.
pub fn table(r: &LoopReport) -> String {
    let mut s = String::new();
    let names = |v: &[crate::residual::effects::Effect]| {
        if v.is_empty() {
            "-".to_string()
        } else {
            v.iter().map(|e| e.name()).collect::<Vec<_>>().join(", ")
        }
    };
    let _ = writeln!(
        s,
        "verdict: {}   accepted: {}   ambiguous: {}   baseline: {}",
        r.verdict,
        names(&r.accepted),
        names(&r.ambiguous),
        r.model.name()
    );
    let _ = writeln!(s, "\n{:<22} {:>28} {:>28}", "campaign", "before (baseline)", "after (final)");
    let _ = writeln!(
        s,
        "{:<22} {:>28} {:>28}",
        "RMS error",
        mm_in(r.baseline.rms_error_m),
        mm_in(r.final_.rms_error_m)
    );
    let _ = writeln!(
        s,
        "{:<22} {:>28} {:>28}",
        "peak error",
        mm_in(r.baseline.peak_error_m),
        mm_in(r.final_.peak_error_m)
    );
    let _ = writeln!(
        s,
        "{:<22} {:>28} {:>28}",
        "held-out RMS error",
        mm_in(r.heldout.before_m),
        mm_in(r.heldout.after_m)
    );
    let _ = writeln!(
        s,
        "{:<22} {:>28} {:>28}",
        "held-out peak error",
        mm_in(r.heldout.before_peak_m),
        mm_in(r.heldout.after_peak_m)
    );
    let d = |x: &crate::residual::diagnose::Diagnostics| {
        format!("LB p {:.3}, indep p {:.3}", x.ljung_box_p, x.independence_p)
    };
    let _ = writeln!(
        s,
        "{:<22} {:>28} {:>28}",
        "whitened diagnostics",
        d(&r.baseline.diagnostics),
        d(&r.final_.diagnostics)
    );
    let _ = writeln!(
        s,
        "held-out: {}; noise floor of the records (noise model): {}",
        r.heldout.method,
        mm_in(r.heldout.noise_floor_m)
    );
    let _ = writeln!(
        s,
        "\n{:<14} {:>28} {:>28} {:>28} {:>28}",
        "test", "RMS before", "peak before", "RMS after", "peak after"
    );
    for t in &r.tests {
        let _ = writeln!(
            s,
            "{:<14} {:>28} {:>28} {:>28} {:>28}",
            t.name,
            mm_in(t.before_rms_m),
            mm_in(t.before_peak_m),
            mm_in(t.after_rms_m),
            mm_in(t.after_peak_m)
        );
    }
    let _ = writeln!(s, "\nparameters of the final model (95 % intervals, whitened Gauss-Newton):");
    for p in &r.parameters {
        let _ = writeln!(s, "  {:<40} {:>14.6e}  [{:.6e}, {:.6e}]", p.name, p.value, p.ci95[0], p.ci95[1]);
    }
    let _ = writeln!(
        s,
        "\ncandidates (round, effect, dBIC_w, LR p, threshold, Wald t, held-out before->after, outcome):"
    );
    for c in &r.candidates {
        let ho = c.heldout_m.map_or("-".to_string(), |(a, b)| format!("{:.3}->{:.3} mm", a * 1e3, b * 1e3));
        let w = c.wald_t.map_or("-".to_string(), |t| format!("{t:.1}"));
        let _ = writeln!(
            s,
            "  {} {:<18} {:>10.1} {:>10.2e} {:>9.1e} {:>8} {:>22}  {}",
            c.round,
            c.effect.name(),
            c.significance.delta_bic,
            c.significance.p_value,
            c.significance.p_threshold,
            w,
            ho,
            c.failed_gate.map_or("passed".to_string(), |g| format!("rejected: {g}"))
        );
    }
    for n in &r.notes {
        let _ = writeln!(s, "note: {n}");
    }
    s
}

/// Residual plots before and after, one panel per test (at most 9), into `path` (.png or .svg).
pub fn plot_residuals(r: &LoopReport, path: &Path) -> Result<()> {
    let charts: Vec<Chart> = r
        .residual_curves
        .iter()
        .take(9)
        .map(|(name, t, b, f)| Chart {
            title: format!("{name}: residual (model - measured)"),
            x_label: "time [ms]".into(),
            y_label: "residual [mm]".into(),
            lines: vec![
                Line::new(
                    "baseline",
                    t.iter().map(|x| x * 1e3).collect(),
                    b.iter().map(|x| x * 1e3).collect(),
                    0,
                ),
                Line::new(
                    "final",
                    t.iter().map(|x| x * 1e3).collect(),
                    f.iter().map(|x| x * 1e3).collect(),
                    1,
                ),
            ],
        })
        .collect();
    draw(path, &charts, 900, 260)
}
