//! The paper reproduction: Table 1 pulses reconstructed from their statistics, the bilinear model with
//! Table 2's dummy parameters run on them, turn times and displacements compared row by row, and the
//! human-simulation parameter sets shown against the dummy ones on a common pulse.

use std::path::Path;

use serde::Serialize;

use crate::io::testdata::cg_csv;
use crate::io::write::{write_atomic, write_json};
use crate::lumped::dri;
use crate::lumped::model::LumpedModel;
use crate::lumped::solver::simulate;
use crate::paper::data::{table1, table2, Table1Row, Table2Case};
use crate::plot::{draw, Chart, Line};
use crate::signal::turns::{turns, Turn};
use crate::units::{G, INCH};
use crate::Result;

/// Sample interval of the reproduction \[s\] (10 kHz, as the tower data would be digitised).
const DT_S: f64 = 1e-4;
/// Simulated duration \[s\].
const DURATION_S: f64 = 0.4;

/// One Table 1 row against one dummy parameter set.
#[derive(Debug, Clone, Serialize)]
pub struct RowResult {
    /// Test number.
    pub test: String,
    /// Table 2 case used (`tower-145lb` or `tower-212lb`).
    pub params: String,
    /// True when Table 2 lists this test under this parameter set.
    pub matched: bool,
    /// Reconstructed rocket sustain level \[g\].
    pub sustain_g: f64,
    /// DRI of the reconstructed pulse.
    pub dri: f64,
    /// Table 1 values.
    pub table: Table1Row,
    /// Model first turn.
    pub model_first: Option<Turn>,
    /// Model second turn.
    pub model_second: Option<Turn>,
    /// Model - Table 1, first-turn time \[s\].
    pub err_t_first_s: Option<f64>,
    /// Model - Table 1, first-turn displacement \[m\].
    pub err_d_first_m: Option<f64>,
    /// Model - Table 1, second-turn time \[s\].
    pub err_t_second_s: Option<f64>,
    /// Model - Table 1, second-turn displacement \[m\].
    pub err_d_second_m: Option<f64>,
}

/// One Table 2 case on the common pulse.
#[derive(Debug, Clone, Serialize)]
pub struct CaseShape {
    /// Case id.
    pub case: String,
    /// Human simulation (true) or dummy (false).
    pub human: bool,
    /// Largest compression of the bilinear model \[m\].
    pub peak_compression_m: f64,
    /// Largest |bilinear - linear| over the record, as a fraction of the bilinear peak compression: how far
    /// the paper's two fits of the same case disagree (small = "much more linear").
    pub linear_vs_bilinear: f64,
    /// Displacement at the second turn over that at the first (1 = flat plateau, trapezoidal).
    pub plateau_ratio: Option<f64>,
    /// Largest rebound overshoot above the initial position after the pulse, as a fraction of the peak
    /// compression (underdamped dummies overshoot, near-critically damped humans hardly do).
    pub rebound_overshoot: f64,
}

/// Summary statistics over the matched rows.
#[derive(Debug, Clone, Serialize)]
pub struct MatchSummary {
    /// Matched rows (test in its Table 2 group).
    pub matched_rows: usize,
    /// Mean |error| of the first-turn time over matched rows \[s\].
    pub mean_abs_err_t_first_s: f64,
    /// Mean |error| of the first-turn displacement over matched rows \[m\].
    pub mean_abs_err_d_first_m: f64,
    /// Mean |error| of the second-turn time over matched rows \[s\].
    pub mean_abs_err_t_second_s: f64,
    /// Mean |error| of the second-turn displacement over matched rows \[m\].
    pub mean_abs_err_d_second_m: f64,
    /// Same four over all rows and both dummy sets [s, m, s, m].
    pub all_rows_mean_abs_err: [f64; 4],
    /// Correlation between Table 1 thrust-end time and model second-turn time over all rows (145 lb set).
    pub corr_thrust_end_vs_model_second_turn: f64,
    /// Same correlation in Table 1's own data.
    pub corr_thrust_end_vs_table_second_turn: f64,
}

/// The whole reproduction.
#[derive(Debug, Clone, Serialize)]
pub struct Reproduction {
    /// Per row and dummy set.
    pub rows: Vec<RowResult>,
    /// Human vs dummy shapes on the common pulse (Table 1 row 5843).
    pub shapes: Vec<CaseShape>,
    /// Summary statistics.
    pub summary: MatchSummary,
}

fn corr(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let ma = a.iter().sum::<f64>() / n;
    let mb = b.iter().sum::<f64>() / n;
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

fn mean_abs(v: impl Iterator<Item = Option<f64>>) -> f64 {
    let xs: Vec<f64> = v.flatten().map(f64::abs).collect();
    if xs.is_empty() {
        f64::NAN
    } else {
        xs.iter().sum::<f64>() / xs.len() as f64
    }
}

fn shape(case: &Table2Case, t: &[f64], a: &[f64]) -> Result<(CaseShape, Vec<f64>, Vec<f64>)> {
    let b = simulate(&case.id, &case.bilinear, t, a)?;
    let l = simulate(&case.id, &case.linear, t, a)?;
    let peak = b.cg_disp_m.iter().fold(0.0f64, |m, d| m.max(-d));
    let diff = b.cg_disp_m.iter().zip(&l.cg_disp_m).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    let (f, s) = turns(t, &b.cg_disp_m);
    let plateau = match (f, s) {
        (Some(f), Some(s)) => Some(s.d_m / f.d_m),
        _ => None,
    };
    let over = b.cg_disp_m.iter().fold(0.0f64, |m, &d| m.max(d));
    Ok((
        CaseShape {
            case: case.id.clone(),
            human: case.human,
            peak_compression_m: peak,
            linear_vs_bilinear: diff / peak,
            plateau_ratio: plateau,
            rebound_overshoot: over / peak,
        },
        b.cg_disp_m,
        l.cg_disp_m,
    ))
}

fn row_result(
    row: &Table1Row,
    case: &Table2Case,
    model: &LumpedModel,
    t: &[f64],
    a: &[f64],
    sustain_g: f64,
) -> Result<(RowResult, Vec<f64>)> {
    let r = simulate(&row.test, model, t, a)?;
    let (f, s) = turns(t, &r.cg_disp_m);
    let d = dri(&row.test, t, a)?;
    Ok((
        RowResult {
            test: row.test.clone(),
            params: case.id.clone(),
            matched: format!("tower-{}", row.group) == case.id,
            sustain_g,
            dri: d.dri,
            table: row.clone(),
            model_first: f,
            model_second: s,
            err_t_first_s: f.map(|f| f.t_s - row.t_first_s),
            err_d_first_m: f.map(|f| f.d_m - row.d_first_m),
            err_t_second_s: s.map(|s| s.t_s - row.t_second_s),
            err_d_second_m: s.map(|s| s.d_m - row.d_second_m),
        },
        r.cg_disp_m,
    ))
}

fn fmt_opt(v: Option<f64>, scale: f64, prec: usize) -> String {
    v.map_or("-".into(), |x| format!("{:.*}", prec, x / scale))
}

fn markdown(rep: &Reproduction) -> String {
    let mut s = String::from(
        "| test | params | in Table 2 | t1 table [s] | t1 model [s] | d1 table [in] | d1 model [in] | err d1 [in] | t2 table [s] | t2 model [s] | d2 table [in] | d2 model [in] | err d2 [in] | sustain [g] | DRI |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &rep.rows {
        s.push_str(&format!(
            "| {} | {} | {} | {:.3} | {} | {:.2} | {} | {} | {:.3} | {} | {:.2} | {} | {} | {:.2} | {:.1} |\n",
            r.test,
            r.params,
            if r.matched { "yes" } else { "no" },
            r.table.t_first_s,
            fmt_opt(r.model_first.map(|x| x.t_s), 1.0, 3),
            r.table.d_first_m / INCH,
            fmt_opt(r.model_first.map(|x| x.d_m), INCH, 2),
            fmt_opt(r.err_d_first_m, INCH, 2),
            r.table.t_second_s,
            fmt_opt(r.model_second.map(|x| x.t_s), 1.0, 3),
            r.table.d_second_m / INCH,
            fmt_opt(r.model_second.map(|x| x.d_m), INCH, 2),
            fmt_opt(r.err_d_second_m, INCH, 2),
            r.sustain_g,
            r.dri
        ));
    }
    let m = &rep.summary;
    s.push_str(&format!(
        "\nMatched rows ({}): mean |error| first turn {:.4} s, {:.3} in; second turn {:.4} s, {:.3} in.\n\
         All rows, both dummy sets: first turn {:.4} s, {:.3} in; second turn {:.4} s, {:.3} in.\n\
         Correlation of thrust end with the second-turn time: model {:.2}, Table 1 {:.2}.\n",
        m.matched_rows,
        m.mean_abs_err_t_first_s,
        m.mean_abs_err_d_first_m / INCH,
        m.mean_abs_err_t_second_s,
        m.mean_abs_err_d_second_m / INCH,
        m.all_rows_mean_abs_err[0],
        m.all_rows_mean_abs_err[1] / INCH,
        m.all_rows_mean_abs_err[2],
        m.all_rows_mean_abs_err[3] / INCH,
        m.corr_thrust_end_vs_model_second_turn,
        m.corr_thrust_end_vs_table_second_turn
    ));
    s.push_str("\n| case | human | peak compression [in] | max abs(bilinear - linear) / peak | plateau ratio d2/d1 | rebound overshoot / peak |\n|---|---|---|---|---|---|\n");
    for c in &rep.shapes {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {:.3} | {} | {:.3} |\n",
            c.case,
            if c.human { "yes" } else { "no" },
            c.peak_compression_m / INCH,
            c.linear_vs_bilinear,
            c.plateau_ratio.map_or("-".into(), |p| format!("{p:.2}")),
            c.rebound_overshoot
        ));
    }
    s
}

/// Run the reproduction; when `out_dir` is given, write the tables (CSV, Markdown, JSON), the plots and,
/// with `write_curves`, the model curves (CSV contract, readable by `egress fit`) there.
pub fn run(out_dir: Option<&Path>, write_curves: bool) -> Result<Reproduction> {
    let rows = table1()?;
    let cases = table2()?;
    let dummies: Vec<&Table2Case> = cases.iter().filter(|c| !c.human).collect();
    let mut results = Vec::new();
    let mut curves: Vec<(String, Vec<f64>, Vec<f64>, Vec<f64>)> = Vec::new();
    let mut pulse_lines = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let p = row.stats.pulse(&format!("table1 test {}", row.test))?;
        let (t, a) = p.sample(DT_S, DURATION_S);
        pulse_lines.push(Line::new(row.test.clone(), t.clone(), a.iter().map(|x| x / G).collect(), i));
        for case in &dummies {
            let (r, d) = row_result(row, case, &case.bilinear, &t, &a, p.sustain_g)?;
            curves.push((format!("{}-{}", row.test, case.id), t.clone(), a.clone(), d));
            results.push(r);
        }
    }
    let matched: Vec<&RowResult> = results.iter().filter(|r| r.matched).collect();
    let te: Vec<f64> = rows.iter().map(|r| r.stats.t_thrust_end_s).collect();
    let t2_table: Vec<f64> = rows.iter().map(|r| r.t_second_s).collect();
    let t2_model: Vec<f64> = results
        .iter()
        .filter(|r| r.params == "tower-145lb")
        .map(|r| r.model_second.map_or(f64::NAN, |s| s.t_s))
        .collect();
    let summary = MatchSummary {
        matched_rows: matched.len(),
        mean_abs_err_t_first_s: mean_abs(matched.iter().map(|r| r.err_t_first_s)),
        mean_abs_err_d_first_m: mean_abs(matched.iter().map(|r| r.err_d_first_m)),
        mean_abs_err_t_second_s: mean_abs(matched.iter().map(|r| r.err_t_second_s)),
        mean_abs_err_d_second_m: mean_abs(matched.iter().map(|r| r.err_d_second_m)),
        all_rows_mean_abs_err: [
            mean_abs(results.iter().map(|r| r.err_t_first_s)),
            mean_abs(results.iter().map(|r| r.err_d_first_m)),
            mean_abs(results.iter().map(|r| r.err_t_second_s)),
            mean_abs(results.iter().map(|r| r.err_d_second_m)),
        ],
        corr_thrust_end_vs_model_second_turn: corr(&te, &t2_model),
        corr_thrust_end_vs_table_second_turn: corr(&te, &t2_table),
    };
    // common pulse for the human vs dummy comparison: Table 1 row 5843
    let common = rows.iter().find(|r| r.test == "5843").unwrap_or(&rows[0]);
    let (tc, ac) = common.stats.pulse("5843")?.sample(DT_S, DURATION_S);
    let mut shapes = Vec::new();
    let mut shape_lines = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        let (s, b, l) = shape(c, &tc, &ac)?;
        shape_lines.push(Line::new(
            format!("{} bilinear", c.id),
            tc.clone(),
            b.iter().map(|x| x / INCH).collect(),
            i,
        ));
        if !c.human {
            shape_lines.push(Line::new(
                format!("{} linear", c.id),
                tc.clone(),
                l.iter().map(|x| x / INCH).collect(),
                7 - i,
            ));
        }
        shapes.push(s);
    }
    let rep = Reproduction { rows: results, shapes, summary };
    if let Some(dir) = out_dir {
        write_outputs(dir, &rep, &curves, write_curves, pulse_lines, shape_lines)?;
    }
    Ok(rep)
}

fn write_outputs(
    dir: &Path,
    rep: &Reproduction,
    curves: &[(String, Vec<f64>, Vec<f64>, Vec<f64>)],
    write_curves: bool,
    pulse_lines: Vec<Line>,
    shape_lines: Vec<Line>,
) -> Result<()> {
    write_json(&dir.join("reproduction.json"), rep)?;
    write_atomic(&dir.join("table1_comparison.md"), markdown(rep).as_bytes())?;
    let mut csv = String::from("test,params,matched,t_first_table[s],t_first_model[s],d_first_table[in],d_first_model[in],t_second_table[s],t_second_model[s],d_second_table[in],d_second_model[in],sustain[g],dri\n");
    for r in &rep.rows {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            r.test,
            r.params,
            r.matched,
            r.table.t_first_s,
            fmt_opt(r.model_first.map(|x| x.t_s), 1.0, 4),
            r.table.d_first_m / INCH,
            fmt_opt(r.model_first.map(|x| x.d_m), INCH, 4),
            r.table.t_second_s,
            fmt_opt(r.model_second.map(|x| x.t_s), 1.0, 4),
            r.table.d_second_m / INCH,
            fmt_opt(r.model_second.map(|x| x.d_m), INCH, 4),
            r.sustain_g,
            r.dri
        ));
    }
    write_atomic(&dir.join("table1_comparison.csv"), csv.as_bytes())?;
    for (name, t, a, d) in curves.iter().filter(|_| write_curves) {
        write_atomic(&dir.join("curves").join(format!("{name}.csv")), cg_csv(t, a, d, &[]).as_bytes())?;
    }
    draw(
        &dir.join("pulses.png"),
        &[Chart {
            title: "Tower pulses reconstructed from Table 1".into(),
            x_label: "time [s]".into(),
            y_label: "seat acceleration [g]".into(),
            lines: pulse_lines,
        }],
        900,
        450,
    )?;
    let mut panels = Vec::new();
    for set in ["tower-145lb", "tower-212lb"] {
        let mut lines = Vec::new();
        for (i, (name, t, _, d)) in curves.iter().filter(|c| c.0.ends_with(set)).enumerate() {
            lines.push(Line::new(
                name.split('-').next().unwrap_or(name).to_string(),
                t.clone(),
                d.iter().map(|x| x / INCH).collect(),
                i,
            ));
        }
        let rows: Vec<&RowResult> = rep.rows.iter().filter(|r| r.params == set).collect();
        lines.push(Line::points(
            "Table 1 turns",
            rows.iter().flat_map(|r| [r.table.t_first_s, r.table.t_second_s]).collect(),
            rows.iter().flat_map(|r| [r.table.d_first_m / INCH, r.table.d_second_m / INCH]).collect(),
            7,
        ));
        panels.push(Chart {
            title: format!("Bilinear model, Table 2 {set} parameters, on each Table 1 pulse"),
            x_label: "time [s]".into(),
            y_label: "C.G. displacement [in]".into(),
            lines,
        });
    }
    draw(&dir.join("table1_model_curves.png"), &panels, 1000, 450)?;
    let m: Vec<&RowResult> = rep.rows.iter().collect();
    let pick = |f: &dyn Fn(&RowResult) -> Option<(f64, f64)>| -> (Vec<f64>, Vec<f64>) {
        m.iter().filter_map(|r| f(r)).unzip()
    };
    let (x1, y1) = pick(&|r| r.model_first.map(|t| (r.table.d_first_m / INCH, t.d_m / INCH)));
    let (x2, y2) = pick(&|r| r.model_second.map(|t| (r.table.d_second_m / INCH, t.d_m / INCH)));
    let (tx1, ty1) = pick(&|r| r.model_first.map(|t| (r.table.t_first_s, t.t_s)));
    let (tx2, ty2) = pick(&|r| r.model_second.map(|t| (r.table.t_second_s, t.t_s)));
    draw(
        &dir.join("turns_scatter.png"),
        &[
            Chart {
                title: "Turn displacement: model vs Table 1 (both dummy sets)".into(),
                x_label: "Table 1 [in]".into(),
                y_label: "model [in]".into(),
                lines: vec![
                    Line::points("first turn", x1, y1, 0),
                    Line::points("second turn", x2, y2, 1),
                    Line::new("equality", vec![-4.0, 0.0], vec![-4.0, 0.0], 7),
                ],
            },
            Chart {
                title: "Turn time: model vs Table 1".into(),
                x_label: "Table 1 [s]".into(),
                y_label: "model [s]".into(),
                lines: vec![
                    Line::points("first turn", tx1, ty1, 0),
                    Line::points("second turn", tx2, ty2, 1),
                    Line::new("equality", vec![0.05, 0.25], vec![0.05, 0.25], 7),
                ],
            },
        ],
        800,
        450,
    )?;
    draw(
        &dir.join("human_vs_dummy.png"),
        &[Chart {
            title: "Table 2 parameter sets on the Table 1 test 5843 pulse".into(),
            x_label: "time [s]".into(),
            y_label: "C.G. displacement [in]".into(),
            lines: shape_lines,
        }],
        1000,
        550,
    )
}
