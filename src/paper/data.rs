//! The paper's tables, compiled in from `validation/paper/` so the reproduction runs with no files on
//! disk. Table 1: NADC ejection-tower tests (legible OCR rows); Table 2: fitted parameter sets.

use crate::lumped::model::LumpedModel;
use crate::paper::pulse::TowerStats;
use crate::units::INCH;
use crate::{Error, Result};

/// Table 1 as shipped (`validation/paper/table1.csv`).
const TABLE1_CSV: &str = include_str!("../../validation/paper/table1.csv");

/// One Table 1 row, SI.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Table1Row {
    /// Test number.
    pub test: String,
    /// Time of the first displacement turn \[s\].
    pub t_first_s: f64,
    /// C.G. displacement at the first turn \[m\] (negative toward the pan).
    pub d_first_m: f64,
    /// Time of the second displacement turn \[s\].
    pub t_second_s: f64,
    /// C.G. displacement at the second turn \[m\].
    pub d_second_m: f64,
    /// Pulse statistics.
    pub stats: TowerStats,
    /// Table 2 group the test belongs to (`145lb`, `212lb`), or empty when not in Table 2.
    pub group: String,
    /// OCR reading note.
    pub note: String,
}

/// Parse Table 1.
pub fn table1() -> Result<Vec<Table1Row>> {
    let src = "validation/paper/table1.csv";
    let mut rdr = csv::Reader::from_reader(TABLE1_CSV.as_bytes());
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| Error::input_at(src, i + 2, e.to_string()))?;
        let f = |j: usize| -> Result<f64> {
            rec.get(j)
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| Error::input_at(src, i + 2, format!("column {j} is not a number")))
        };
        out.push(Table1Row {
            test: rec.get(0).unwrap_or("").to_string(),
            t_first_s: f(1)?,
            d_first_m: f(2)? * INCH,
            t_second_s: f(3)?,
            d_second_m: f(4)? * INCH,
            stats: TowerStats {
                peak_g: f(6)?,
                max_vel_ft_per_s: f(7)?,
                t_max_vel_s: f(8)?,
                t_thrust_end_s: f(5)?,
            },
            group: rec.get(9).unwrap_or("").to_string(),
            note: rec.get(10).unwrap_or("").to_string(),
        });
    }
    Ok(out)
}

/// Table 2 parameter files: (case id, is human simulation, linear RON, bilinear RON).
const TABLE2: [(&str, bool, &str, &str); 6] = [
    (
        "tower-145lb",
        false,
        include_str!("../../validation/paper/table2/tower-145lb-linear.ron"),
        include_str!("../../validation/paper/table2/tower-145lb-bilinear.ron"),
    ),
    (
        "tower-212lb",
        false,
        include_str!("../../validation/paper/table2/tower-212lb-linear.ron"),
        include_str!("../../validation/paper/table2/tower-212lb-bilinear.ron"),
    ),
    (
        "sim-F18ECQK",
        true,
        include_str!("../../validation/paper/table2/sim-F18ECQK-linear.ron"),
        include_str!("../../validation/paper/table2/sim-F18ECQK-bilinear.ron"),
    ),
    (
        "sim-AV8BEWL",
        true,
        include_str!("../../validation/paper/table2/sim-AV8BEWL-linear.ron"),
        include_str!("../../validation/paper/table2/sim-AV8BEWL-bilinear.ron"),
    ),
    (
        "sim-F14KDJF",
        true,
        include_str!("../../validation/paper/table2/sim-F14KDJF-linear.ron"),
        include_str!("../../validation/paper/table2/sim-F14KDJF-bilinear.ron"),
    ),
    (
        "sim-A4KPAQD",
        true,
        include_str!("../../validation/paper/table2/sim-A4KPAQD-linear.ron"),
        include_str!("../../validation/paper/table2/sim-A4KPAQD-bilinear.ron"),
    ),
];

/// One Table 2 case, validated.
#[derive(Debug, Clone)]
pub struct Table2Case {
    /// Case id (file stem without the model suffix).
    pub id: String,
    /// True for the Calspan Simulator human runs, false for the tower dummies.
    pub human: bool,
    /// Linear fit.
    pub linear: LumpedModel,
    /// Bilinear fit.
    pub bilinear: LumpedModel,
}

/// Load the Table 2 cases.
pub fn table2() -> Result<Vec<Table2Case>> {
    TABLE2
        .iter()
        .map(|&(id, human, lin, bil)| {
            Ok(Table2Case {
                id: id.to_string(),
                human,
                linear: LumpedModel::from_ron_str(&format!("validation/paper/table2/{id}-linear.ron"), lin)?,
                bilinear: LumpedModel::from_ron_str(
                    &format!("validation/paper/table2/{id}-bilinear.ron"),
                    bil,
                )?,
            })
        })
        .collect()
}
