//! The picture of a sweep (`DIR/summary.png`, drawn by `sweep` and by `merge` from the same
//! `summary.csv`): each swept factor against the responses users compare (peak C.G. compression,
//! lumbar compression, neck tension, head acceleration), one row of panels per factor, the runs
//! grouped by the levels of another factor; and, when some lumped fit is identifiable, the fitted
//! stiffnesses beside the seed paper's Table 2 human rows and the fits' error against the first
//! factor, so the lumped-vs-multibody comparison of issue 12 is one plot over the whole study.
//! No panel is drawn empty.

use std::path::Path;

use crate::paper::data::table2;
use crate::plot::{draw_grid, Chart, Line, DISTINCT_COLORS};
use crate::units::LBF_PER_IN;
use crate::{Error, Result};

/// One column of `summary.csv` by name, per data row: NaN where the cell is empty, the run failed,
/// or (with `only_if`) that flag column is not `true` (a fit that is not identifiable).
fn column(
    rows: &[csv::StringRecord],
    header: &csv::StringRecord,
    name: &str,
    only_if: Option<&str>,
) -> Vec<f64> {
    let Some(k) = header.iter().position(|h| h == name) else { return vec![f64::NAN; rows.len()] };
    let status = header.iter().position(|h| h == "status");
    let flag = only_if.and_then(|f| header.iter().position(|h| h == f));
    rows.iter()
        .map(|r| {
            if status.is_some_and(|s| r.get(s) != Some("ok"))
                || flag.is_some_and(|f| r.get(f) != Some("true"))
            {
                return f64::NAN;
            }
            r.get(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
        })
        .collect()
}

/// The responses plotted against each factor: column, panel title, axis label, scale to the axis unit.
const RESPONSES: [(&str, &str, &str, f64); 4] = [
    ("peak_cg_compression[mm]", "C.G. compression", "peak C.G. compression [mm]", 1.0),
    ("lumbar_compression[N]", "lumbar compression", "peak lumbar compression [kN]", 1e-3),
    ("neck_tension[N]", "neck tension", "peak neck tension [kN]", 1e-3),
    ("head_accel[g]", "head acceleration", "peak head acceleration [g]", 1.0),
];

/// Factor rows drawn at most (a plan with more factors draws its first ones).
const MAX_FACTORS: usize = 4;

/// A swept factor's values per run as abscissae: numbers as they are, or (when some value is not a
/// number, e.g. `wind=true,false`) the level's position in order of first appearance, named in the
/// axis label.
struct Axis {
    name: String,
    x: Vec<f64>,
    label: String,
    levels: Vec<String>,
}

fn factor(rows: &[csv::StringRecord], k: usize, name: &str) -> Axis {
    let cells: Vec<&str> = rows.iter().map(|r| r.get(k).unwrap_or("")).collect();
    let mut levels: Vec<String> = Vec::new();
    for c in &cells {
        if !levels.iter().any(|l| l == c) {
            levels.push(c.to_string());
        }
    }
    let numeric: Option<Vec<f64>> =
        cells.iter().map(|c| c.parse::<f64>().ok().filter(|v| v.is_finite())).collect();
    match numeric {
        Some(x) => Axis { name: name.into(), x, label: name.into(), levels },
        None => {
            let x =
                cells.iter().map(|c| levels.iter().position(|l| l == c).map_or(f64::NAN, |p| p as f64 + 1.0));
            let names: Vec<String> =
                levels.iter().enumerate().map(|(i, l)| format!("{} = {l}", i + 1)).collect();
            Axis {
                name: name.into(),
                x: x.collect(),
                label: format!("{name} ({})", names.join(", ")),
                levels,
            }
        }
    }
}

/// `y` against factor `f`, one series per level of `by` (when given), else one series.
fn series(f: &Axis, by: Option<(&Axis, &[csv::StringRecord], usize)>, y: &[f64]) -> Vec<Line> {
    match by {
        Some((g, rows, k)) => g
            .levels
            .iter()
            .enumerate()
            .map(|(c, level)| {
                let keep: Vec<bool> = rows.iter().map(|r| r.get(k) == Some(level.as_str())).collect();
                let pick =
                    |v: &[f64]| v.iter().zip(&keep).map(|(v, &k)| if k { *v } else { f64::NAN }).collect();
                Line::points(format!("{} = {level}", g.name), pick(&f.x), pick(y), c)
            })
            .collect(),
        None => vec![Line::points("runs", f.x.clone(), y.to_vec(), 0)],
    }
}

fn has_points(c: &Chart) -> bool {
    c.lines.iter().any(|l| l.points && l.x.iter().zip(&l.y).any(|(x, y)| x.is_finite() && y.is_finite()))
}

/// Draw the sweep picture of `summary` (the text of a `summary.csv`: `#` provenance lines, a header,
/// one row per run) into `path`.
pub fn draw_summary(summary: &str, path: &Path) -> Result<()> {
    draw_grid(path, &summary_charts(summary, path)?, RESPONSES.len(), 450, 320)
}

/// The panels of [`draw_summary`], row by row (`path` names the picture in errors).
fn summary_charts(summary: &str, path: &Path) -> Result<Vec<Chart>> {
    let body: String = summary.lines().filter(|l| !l.starts_with('#')).map(|l| format!("{l}\n")).collect();
    let bad =
        |e: csv::Error| Error::invalid(crate::io::temp_name::user_path(path), "summary.csv", e.to_string());
    let mut r = csv::ReaderBuilder::new().from_reader(body.as_bytes());
    let header = r.headers().map_err(bad)?.clone();
    let rows = r.records().collect::<std::result::Result<Vec<_>, _>>().map_err(bad)?;
    let col = |n: &str| column(&rows, &header, n, None);
    let fitted = |n: &str, model: &str| column(&rows, &header, n, Some(&format!("{model}_identifiable")));
    let scale = |v: Vec<f64>, k: f64| v.into_iter().map(|y| y * k).collect::<Vec<_>>();
    // the factors are the columns between `id` and `status`; a sweep of none plots against the run
    let status = header.iter().position(|h| h == "status").unwrap_or(1);
    let mut factors: Vec<(usize, Axis)> =
        (1..status).map(|k| (k, factor(&rows, k, header.get(k).unwrap_or("?")))).collect();
    if factors.is_empty() {
        let x: Vec<f64> = (1..=rows.len()).map(|i| i as f64).collect();
        factors.push((0, Axis { name: "run".into(), x, label: "run".into(), levels: Vec::new() }));
    }
    let failed = rows.iter().filter(|r| r.get(status) != Some("ok")).count();
    let mut charts = Vec::new();
    for (fi, (_, f)) in factors.iter().enumerate().take(MAX_FACTORS) {
        // the runs grouped by the next factor's levels (a few of them: a factorial design's)
        let by = factors
            .iter()
            .enumerate()
            .find(|(gi, (k, g))| {
                *gi != fi && *k > 0 && (2..=DISTINCT_COLORS.min(8)).contains(&g.levels.len())
            })
            .map(|(_, (k, g))| (g, rows.as_slice(), *k));
        for (name, title, unit, k) in RESPONSES {
            // the first panel's abscissa also counts the runs
            let x_label = if charts.is_empty() {
                format!("{} ({} runs, {failed} failed and left out)", f.label, rows.len())
            } else {
                f.label.clone()
            };
            charts.push(Chart {
                title: format!("{title} vs {}", f.name),
                x_label,
                y_label: unit.into(),
                lines: series(f, by, &scale(col(name), k)),
            });
        }
    }
    // the lumped fits against the first factor, when any is identifiable
    let f = &factors[0].1;
    let mut stiffness = vec![
        Line::points(
            "fitted linear k",
            f.x.clone(),
            scale(fitted("linear_k[N/m]", "linear"), 1.0 / LBF_PER_IN),
            0,
        ),
        Line::points(
            "fitted bilinear k1",
            f.x.clone(),
            scale(fitted("bilinear_k1[N/m]", "bilinear"), 1.0 / LBF_PER_IN),
            1,
        ),
    ];
    let fits = Chart {
        title: "identifiable lumped fits (pulse start to thrust end + 20 ms)".into(),
        x_label: f.label.clone(),
        y_label: "RMS error over the window [mm]".into(),
        lines: vec![
            Line::points("linear", f.x.clone(), fitted("linear_rms[mm]", "linear"), 0),
            Line::points("bilinear", f.x.clone(), fitted("bilinear_rms[mm]", "bilinear"), 1),
        ],
    };
    if has_points(&fits) {
        // Table 2's human rows (the paper's fits to its subjects) as reference levels
        let (x0, x1) =
            f.x.iter()
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        for (i, c) in table2()?.into_iter().filter(|c| c.human).enumerate() {
            let k = c.bilinear.spring.k1;
            stiffness.push(Line::new(
                format!("Table 2 {} bilinear k1", c.id),
                vec![x0, x1],
                vec![k / LBF_PER_IN; 2],
                2 + i,
            ));
        }
        charts.push(Chart {
            title: "fitted stiffness and Table 2's human rows".into(),
            x_label: f.label.clone(),
            y_label: "stiffness [lb/in]".into(),
            lines: stiffness,
        });
        charts.push(fits);
    }
    charts.retain(has_points);
    Ok(charts)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "id,pulse_scale,wind,status,peak_cg_compression[mm],lumbar_compression[N],neck_tension[N],head_accel[g],linear_k[N/m],linear_rms[mm],linear_identifiable,bilinear_k1[N/m],bilinear_rms[mm],bilinear_identifiable";

    fn charts(rows: &[&str]) -> Vec<Chart> {
        let text = format!("# a provenance line\n{HEAD}\n{}\n", rows.join("\n"));
        summary_charts(&text, Path::new("summary.png")).unwrap()
    }

    #[test]
    fn one_row_of_responses_per_factor_grouped_by_the_other() {
        let c = charts(&[
            "r0001,0.9,true,ok,1.5,3000,,170,,,false,,,false",
            "r0002,0.9,false,ok,1.6,3100,,171,,,false,,,false",
            "r0003,1.1,true,ok,1.9,3300,,175,,,false,,,false",
            "r0004,1.1,false,failed,,,,,,,false,,,false",
        ]);
        // neck tension is empty in every run: its panels are left out, as are the fits (none identifiable)
        let titles: Vec<&str> = c.iter().map(|c| c.title.as_str()).collect();
        assert_eq!(
            titles,
            [
                "C.G. compression vs pulse_scale",
                "lumbar compression vs pulse_scale",
                "head acceleration vs pulse_scale",
                "C.G. compression vs wind",
                "lumbar compression vs wind",
                "head acceleration vs wind",
            ]
        );
        // the first panel counts the runs; a factor of words is plotted at its levels' positions
        assert_eq!(c[0].x_label, "pulse_scale (4 runs, 1 failed and left out)");
        assert_eq!(c[3].x_label, "wind (1 = true, 2 = false)");
        // (grouped by pulse_scale there: 0.9 holds runs 1 and 2, 1.1 runs 3 and 4)
        assert_eq!(c[3].lines[0].x[..2], [1.0, 2.0]);
        assert_eq!(c[3].lines[1].x[2], 1.0);
        assert!(c[3].lines[1].x[0].is_nan());
        // grouped by the other factor's levels: one series each, the failed run's response missing
        assert_eq!(
            c[0].lines.iter().map(|l| l.label.as_str()).collect::<Vec<_>>(),
            ["wind = true", "wind = false"]
        );
        assert!(c[0].lines[1].y[3].is_nan() && c[0].lines[1].y[1] == 1.6);
        assert_eq!(c[1].lines[0].y[0], 3.0, "lumbar compression in kN");
    }

    #[test]
    fn fit_panels_only_when_a_fit_is_identifiable() {
        let c = charts(&[
            "r0001,0.9,true,ok,1.5,3000,800,170,175000,0.5,true,180000,0.3,true",
            "r0002,1.1,true,ok,1.9,3300,900,175,176000,0.6,false,181000,0.4,true",
        ]);
        assert_eq!(c.len(), 4 + 4 + 2, "{:?}", c.iter().map(|c| &c.title).collect::<Vec<_>>());
        let k = &c[8];
        assert!(k.title.starts_with("fitted stiffness"));
        // the linear fit of r0002 is not identifiable: left out
        assert!(k.lines[0].y[1].is_nan() && (k.lines[0].y[0] - 175000.0 / LBF_PER_IN).abs() < 1e-9);
        assert!(k.lines.iter().any(|l| l.label.starts_with("Table 2")));
    }
}
