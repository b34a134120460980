//! The picture of a sweep (`DIR/summary.png`, drawn by `sweep` and by `merge` from the same
//! `summary.csv`): per run, the peak C.G. compression, the lumbar and neck loads, the head
//! acceleration, and the fitted lumped stiffnesses beside the seed paper's Table 2 human rows, so the
//! lumped-vs-multibody comparison of issue 12 is one plot over the whole study.

use std::path::Path;

use crate::lumped::model::Spring;
use crate::paper::data::table2;
use crate::plot::{draw, Chart, Line};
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

/// Draw the sweep picture of `summary` (the text of a `summary.csv`: `#` provenance lines, a header,
/// one row per run) into `path`.
pub fn draw_summary(summary: &str, path: &Path) -> Result<()> {
    let body: String = summary.lines().filter(|l| !l.starts_with('#')).map(|l| format!("{l}\n")).collect();
    let bad =
        |e: csv::Error| Error::invalid(crate::io::temp_name::user_path(path), "summary.csv", e.to_string());
    let mut r = csv::ReaderBuilder::new().from_reader(body.as_bytes());
    let header = r.headers().map_err(bad)?.clone();
    let rows = r.records().collect::<std::result::Result<Vec<_>, _>>().map_err(bad)?;
    let x: Vec<f64> = (1..=rows.len()).map(|i| i as f64).collect();
    let col = |n: &str| column(&rows, &header, n, None);
    let fitted = |n: &str, model: &str| column(&rows, &header, n, Some(&format!("{model}_identifiable")));
    let scale = |v: Vec<f64>, k: f64| v.into_iter().map(|y| y * k).collect::<Vec<_>>();
    let flat = |y: f64| vec![y; x.len()];
    let mut stiffness = vec![
        Line::points(
            "fitted linear k",
            x.clone(),
            scale(fitted("linear_k[N/m]", "linear"), 1.0 / LBF_PER_IN),
            0,
        ),
        Line::points(
            "fitted bilinear k1",
            x.clone(),
            scale(fitted("bilinear_k1[N/m]", "bilinear"), 1.0 / LBF_PER_IN),
            1,
        ),
    ];
    // Table 2's human rows (the paper's fits to its subjects) as reference levels
    for (i, c) in table2()?.into_iter().filter(|c| c.human).enumerate() {
        let k = match c.bilinear.spring {
            Spring { k1, bottoming: Some(_) } => k1,
            Spring { k1: k, bottoming: None } => k,
        };
        stiffness.push(Line::new(
            format!("Table 2 {} bilinear k1", c.id),
            x.clone(),
            flat(k / LBF_PER_IN),
            2 + i,
        ));
    }
    // a panel of fits none of which is identifiable says so (else it is just empty)
    let none = stiffness[..2].iter().all(|l| l.y.iter().all(|y| !y.is_finite()));
    let fits_title = if none {
        "lumped fits: none identifiable in this sweep; Table 2's human rows"
    } else {
        "identifiable lumped fits over the fit window (pulse start to thrust end + 20 ms) and Table 2"
    };
    let no_fit_note = if none { ": no identifiable fit" } else { "" };
    let charts = vec![
        Chart {
            title: format!("sweep: {} runs (failed runs left out)", rows.len()),
            x_label: "run".into(),
            y_label: "peak C.G. compression [mm]".into(),
            lines: vec![Line::points("multibody", x.clone(), scale(col("peak_cg_compression[mm]"), 1.0), 0)],
        },
        Chart {
            title: "spinal and neck loads".into(),
            x_label: "run".into(),
            y_label: "force [kN]".into(),
            lines: vec![
                Line::points("lumbar compression", x.clone(), scale(col("lumbar_compression[N]"), 1e-3), 0),
                Line::points("neck tension", x.clone(), scale(col("neck_tension[N]"), 1e-3), 1),
                Line::points("peak belt tension", x.clone(), scale(col("peak_belt_tension[N]"), 1e-3), 2),
            ],
        },
        Chart {
            title: "head acceleration".into(),
            x_label: "run".into(),
            y_label: "peak head acceleration [g]".into(),
            lines: vec![Line::points("head", x.clone(), col("head_accel[g]"), 0)],
        },
        Chart {
            title: fits_title.into(),
            x_label: "run".into(),
            y_label: "stiffness [lb/in]".into(),
            lines: stiffness,
        },
        Chart {
            title: format!("lumped fit error{no_fit_note}"),
            x_label: "run".into(),
            y_label: "RMS error over the window [mm]".into(),
            lines: vec![
                Line::points("linear", x.clone(), fitted("linear_rms[mm]", "linear"), 0),
                Line::points("bilinear", x, fitted("bilinear_rms[mm]", "bilinear"), 1),
            ],
        },
    ];
    draw(path, &charts, 900, 240)
}
