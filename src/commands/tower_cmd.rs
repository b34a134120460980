//! `egress tower-loop`: the residual loop on the seed paper's tower tests (Table 1 statistics against
//! the bilinear model with Table 2 parameters; see [`crate::residual::tower`]).

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::io::write::{write_atomic, write_json};
use crate::lumped::model::ModelKind;
use crate::plot::{draw, Chart, Line};
use crate::progress::Progress;
use crate::residual::effects::Effect;
use crate::residual::tower::{curve, rows, run_tower_loop, TowerOptions, TowerReport, FEATURES};
use crate::units::INCH;
use crate::Result;

/// Arguments of `egress tower-loop`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  egress tower-loop --out validation/loop/tower/results")]
pub struct TowerArgs {
    /// Output folder (`tower_loop.json`, `tower_loop.md`, `tower_curves.png`).
    #[arg(long, default_value = "out/tower-loop")]
    pub out: PathBuf,
    /// Table 2 dummy set (`145lb` or `212lb`) for the Table 1 rows Table 2 does not name.
    #[arg(long, default_value = "145lb")]
    pub unknown_group: String,
    /// Declared model: Table 2's `bilinear` (default) or `linear` set; with `linear` the library
    /// includes `bottoming` (the paper's finding: a linear spring misses, a two-slope spring fits).
    #[arg(long, default_value = "bilinear")]
    pub baseline: String,
    /// Print the JSON report instead of the table.
    #[arg(long)]
    pub json: bool,
}

fn feature_in(j: usize, v: f64) -> String {
    if j % 2 == 0 {
        format!("{:.1} ms", v * 1e3)
    } else {
        format!("{:+.2} in", v / INCH)
    }
}

/// The Markdown report.
pub fn markdown(r: &TowerReport) -> String {
    let mut s = String::new();
    let kind = if r.options.baseline == ModelKind::Linear { "linear" } else { "bilinear" };
    let _ = writeln!(s, "# Tower-test loop (Table 1 statistics vs {kind} model with Table 2 parameters)\n");
    let _ = writeln!(
        s,
        "verdict **{}**; accepted: {}; ambiguous: {}\n",
        r.verdict,
        if r.accepted.is_empty() { "none".into() } else { r.accepted.join(", ") },
        if r.ambiguous.is_empty() { "-".into() } else { r.ambiguous.join(" / ") }
    );
    let _ = writeln!(s, "## Where the baseline misses (residual = model - Table 1)\n");
    let _ = writeln!(s, "| feature | mean residual | t = mean / s.e. | noise scale | rows beyond 3 scales |\n|---|---|---|---|---|");
    for (j, m) in r.misses.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {} | {} |",
            m.feature,
            feature_in(j, m.mean),
            m.t,
            feature_in(j, m.sigma).trim_start_matches('+'),
            m.outlier_rows.join(", ")
        );
    }
    let _ = writeln!(s, "\n## Before and after\n");
    let _ = writeln!(s, "| | displacement RMS [in] | time RMS [ms] | chi2 | chi2 p | systematic-miss p |\n|---|---|---|---|---|---|");
    for (name, e) in [
        ("baseline (Table 2)", &r.baseline),
        ("final", &r.final_),
        ("reference: Table 2 parameters refit, no effect", &r.declared_refit.0),
    ] {
        let _ = writeln!(
            s,
            "| {name} | {:.3} | {:.1} | {:.1} | {:.2e} | {:.2e} |",
            e.disp_rms_m / INCH,
            e.time_rms_s * 1e3,
            e.chi2,
            e.chi2_p,
            e.systematic_p
        );
    }
    let on = &r.onset_reference;
    let _ = writeln!(s, "| reference: pulse onset rate refit ({:.0} g/s instead of 250), Table 2, no effect | {:.3} | {:.1} | {:.1} | {:.2e} | {:.2e} |", on.onset_g_per_s, on.errors.disp_rms_m / INCH, on.errors.time_rms_s * 1e3, on.errors.chi2, on.errors.chi2_p, on.errors.systematic_p);
    let _ = writeln!(
        s,
        "| held-out, baseline / final | {:.3} / {:.3} | {:.1} / {:.1} | | | |",
        r.heldout.before_m / INCH,
        r.heldout.after_m / INCH,
        r.heldout.before_time_s * 1e3,
        r.heldout.after_time_s * 1e3
    );
    let _ = writeln!(s, "| held-out, onset-rate reference | {:.3} | | | | |", on.heldout_disp_rms_m / INCH);
    let f = &r.declared_refit.1;
    if f.len() == 4 {
        let _ = writeln!(
            s,
            "\nReference refit factors on Table 2: k1 x{:.2}, k2 x{:.2}, Dbot x{:.2}, zeta x{:.2}.",
            f[0], f[1], f[2], f[3]
        );
    }
    let _ = writeln!(s, "\n## Candidates\n\n| round | effect | Delta chi2 | df | p | p threshold | Delta BIC | Wald t | held-out before / after [in] | parameters (SI) | failed gate |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &r.candidates {
        let g = &c.significance;
        let ho = c.heldout_m.map_or("-".into(), |(b, a)| format!("{:.3} / {:.3}", b / INCH, a / INCH));
        let params: Vec<String> = c.detail.params.iter().map(|v| format!("{v:.3e}")).collect();
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {} | {:.1e} | {:.1e} | {:.1} | {} | {} | {} | {} |",
            c.round,
            c.effect.name(),
            g.lr,
            g.df,
            g.p_value,
            g.p_threshold,
            g.delta_bic,
            c.wald_t.map_or("-".into(), |t| format!("{t:.1}")),
            ho,
            params.join(" "),
            c.failed_gate.map_or("passed", |g| g.as_str())
        );
    }
    let _ = writeln!(
        s,
        "\n## Rows (Table 1 / baseline / final)\n\n| test | group | {} |\n|---|---|---|---|---|---|",
        FEATURES.join(" | ")
    );
    for row in &r.rows {
        let cells: Vec<String> = (0..4)
            .map(|j| {
                format!(
                    "{} / {} / {}",
                    feature_in(j, row.table1[j]),
                    feature_in(j, row.baseline[j]),
                    feature_in(j, row.final_[j])
                )
            })
            .collect();
        let _ = writeln!(s, "| {} | {} | {} |", row.test, row.group, cells.join(" | "));
    }
    let _ = writeln!(s, "\nNotes:");
    for n in &r.notes {
        let _ = writeln!(s, "- {n}");
    }
    s
}

/// Run `egress tower-loop`.
pub fn run(a: &TowerArgs) -> Result<()> {
    let baseline = match a.baseline.as_str() {
        "bilinear" => ModelKind::Bilinear,
        "linear" => ModelKind::Linear,
        o => {
            return Err(crate::Error::invalid(
                "command line",
                "--baseline",
                format!("`{o}`: expected `bilinear` or `linear`"),
            ))
        }
    };
    let o = TowerOptions {
        unknown_group: a.unknown_group.clone(),
        baseline,
        library: Effect::library(baseline),
        // on stderr: a bar on a terminal, plain lines otherwise
        progress: Progress::stderr("egress tower-loop", 0),
        ..TowerOptions::default()
    };
    let rs = rows(&o)?;
    let r = run_tower_loop(&rs, &o)?;
    o.progress.finish();
    let out = crate::io::write::RunDir::begin(&a.out)?;
    write_json(&out.path().join("tower_loop.json"), &r)?;
    let md = markdown(&r);
    write_atomic(&out.path().join("tower_loop.md"), md.as_bytes())?;
    // curves: baseline and final model per row, Table 1's turns as dots
    let n = rs.len();
    let charts: Vec<Chart> = rs
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let b = curve(row, &crate::residual::augmented::AugmentedModel::plain(row.model), &[]);
            let (m, c) = r.final_fit.spec.model_of(row, i, n, &r.final_fit.p);
            let f = curve(row, &m, &c);
            let ms: Vec<f64> = row.t.iter().map(|t| t * 1e3).collect();
            Chart {
                title: format!("test {} ({} set)", row.test, row.group),
                x_label: "time after trigger [ms]".into(),
                y_label: "C.G. displacement [in]".into(),
                lines: vec![
                    Line::new("baseline (Table 2)", ms.clone(), b.iter().map(|x| x / INCH).collect(), 0),
                    Line::new(
                        format!(
                            "final ({})",
                            if r.accepted.is_empty() { "no effect".into() } else { r.accepted.join("+") }
                        ),
                        ms,
                        f.iter().map(|x| x / INCH).collect(),
                        1,
                    ),
                    Line::points(
                        "Table 1 turns",
                        vec![row.obs[0] * 1e3, row.obs[2] * 1e3],
                        vec![row.obs[1] / INCH, row.obs[3] / INCH],
                        2,
                    ),
                ],
            }
        })
        .collect();
    draw(&out.path().join("tower_curves.png"), &charts, 900, 260)?;
    out.commit()?;
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&r).map_err(|e| crate::Error::invalid(
                "tower-loop",
                "json",
                e.to_string()
            ))?
        );
    } else {
        print!("{md}");
        println!("\nwrote {}", a.out.display());
    }
    Ok(())
}
