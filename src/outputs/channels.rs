//! The output channels of a run (`history.csv` columns and their `channels.json` sidecar): each raw
//! channel and its SAE J211-1 filtered copy, with the channel class J211-1 assigns to that kind of
//! measurement. Classes: head acceleration CFC 1000; upper neck and lumbar forces and moments CFC 600;
//! seat-pan, seat-back and belt forces CFC 60; whole-body C.G. displacement CFC 180; seat (sled)
//! acceleration CFC 60. Vector channels are filtered per component and their derived channels
//! (resultant, compression, shear magnitude, ...) taken from the filtered components.

use nalgebra::Vector3;
use serde::Serialize;

use crate::outputs::loadcell::{filter_vectors, LoadCell};
use crate::outputs::simulation::Simulation;
use crate::signal::cfc::{cfc_filter, check_sample_rate, Cfc};
use crate::units::G;
use crate::{Error, Result};

/// Class of the head acceleration channels.
const HEAD_ACCEL_CFC: Cfc = Cfc::Cfc1000;
/// Class of the upper-neck force and moment channels.
const NECK_CFC: Cfc = Cfc::Cfc600;
/// Class of the lumbar force and moment channels.
const LUMBAR_CFC: Cfc = Cfc::Cfc600;
/// Class of the seat-pan/back contact and belt force channels.
const SEAT_FORCE_CFC: Cfc = Cfc::Cfc60;
/// Class of the whole-body C.G. displacement channels.
const CG_CFC: Cfc = Cfc::Cfc180;
/// Class of the seat (sled) acceleration channel.
const SEAT_ACCEL_CFC: Cfc = Cfc::Cfc60;

/// Every class used, with the channel that needs it, fastest first.
const CLASSES: [(Cfc, &str); 5] = [
    (HEAD_ACCEL_CFC, "head acceleration"),
    (NECK_CFC, "upper neck and lumbar loads"),
    (CG_CFC, "C.G. displacement"),
    (SEAT_FORCE_CFC, "seat and belt forces"),
    (SEAT_ACCEL_CFC, "seat acceleration"),
];

/// Check that records sampled every `dt_s` \[s\] (the time step when every step is recorded) can be filtered to every class used: the error names the
/// scenario `src`, the field `dt_s` and the channel, and says which step would do.
pub fn check_sample_rate_for_channels(src: &str, dt_s: f64) -> Result<()> {
    for (c, what) in CLASSES {
        if check_sample_rate(dt_s, c).is_err() {
            let min_hz = 2.0 * c.design_hz();
            return Err(Error::invalid(
                src,
                "dt_s",
                format!(
                    "{dt_s:e} s records at {:.0} Hz, too slow for the SAE J211 CFC {} filter of the {what} channels (needs > {min_hz:.0} Hz: use dt_s < {:.3e} s)",
                    1.0 / dt_s,
                    c.class(),
                    1.0 / min_hz
                ),
            ));
        }
    }
    Ok(())
}

/// One output column.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Channel {
    /// CSV header, with the unit in brackets (`neck_tension_cfc600[N]`).
    pub column: String,
    /// Unit.
    pub unit: String,
    /// SAE J211 class of the filtered copy: `Some` on the filtered column, `None` on a raw one.
    pub cfc: Option<u32>,
    /// Meaning, frame and sign.
    pub quantity: String,
    /// The samples (not in the sidecar).
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// Columns under construction.
struct ColumnSet {
    dt_s: f64,
    cols: Vec<Channel>,
}

impl ColumnSet {
    fn push(&mut self, name: &str, unit: &str, cfc: Option<Cfc>, quantity: &str, values: Vec<f64>) {
        let column = match cfc {
            Some(c) => format!("{name}_cfc{}[{unit}]", c.class()),
            None => format!("{name}[{unit}]"),
        };
        self.cols.push(Channel {
            column,
            unit: unit.into(),
            cfc: cfc.map(Cfc::class),
            quantity: quantity.into(),
            values,
        });
    }

    /// A scalar channel and its copy filtered to `cfc`.
    fn pair(&mut self, name: &str, unit: &str, cfc: Cfc, quantity: &str, values: Vec<f64>) -> Result<()> {
        let f = cfc_filter(&values, self.dt_s, cfc)?;
        self.push(name, unit, None, quantity, values);
        self.push(name, unit, Some(cfc), quantity, f);
        Ok(())
    }

    /// Derived channels `series` of a raw and a filtered source, interleaved raw/filtered.
    fn derived<T: ?Sized>(&mut self, prefix: &str, cfc: Cfc, raw: &T, filtered: &T, series: &[Series<T>]) {
        for (name, unit, q, f) in series {
            let n = format!("{prefix}_{name}");
            self.push(&n, unit, None, q, f(raw));
            self.push(&n, unit, Some(cfc), q, f(filtered));
        }
    }
}

/// A derived channel of a source `T`: name, unit, meaning, and how to compute it.
type Series<T> = (&'static str, &'static str, &'static str, fn(&T) -> Vec<f64>);

/// The load-cell channels (see `loadcell` for the signs).
const CELL_SERIES: [Series<LoadCell>; 8] = [
    (
        "compression",
        "N",
        "axial compression along the child's z, >= 0 (the joint pushes the distal segment headward)",
        LoadCell::compression_n,
    ),
    ("tension", "N", "axial tension along the child's z, >= 0", LoadCell::tension_n),
    ("shear_x", "N", "fore-aft shear on the distal segment, child x axis, > 0 forward", LoadCell::shear_x_n),
    (
        "shear_y",
        "N",
        "lateral shear on the distal segment, child y axis, > 0 to the right",
        LoadCell::shear_y_n,
    ),
    ("shear", "N", "shear magnitude sqrt(Fx^2 + Fy^2)", LoadCell::shear_n),
    (
        "flexion",
        "N*m",
        "moment about the child's y axis at the joint, > 0 flexion, < 0 extension (SAE J211 My)",
        LoadCell::flexion_nm,
    ),
    (
        "lateral_moment",
        "N*m",
        "moment about the child's x axis at the joint (SAE J211 Mx)",
        LoadCell::lateral_nm,
    ),
    ("torsion", "N*m", "moment about the child's z axis at the joint (SAE J211 Mz)", LoadCell::torsion_nm),
];

/// The head accelerometer channels.
const HEAD_SERIES: [Series<[Vector3<f64>]>; 4] = [
    ("x", "g", "head C.G. specific force a - g (accelerometer reading), head x axis (forward)", |v| {
        v.iter().map(|a| a.x / G).collect()
    }),
    ("y", "g", "head C.G. specific force a - g, head y axis (right)", |v| {
        v.iter().map(|a| a.y / G).collect()
    }),
    ("z", "g", "head C.G. specific force a - g, head z axis (down; -1 g at rest upright)", |v| {
        v.iter().map(|a| a.z / G).collect()
    }),
    ("resultant", "g", "magnitude of the head C.G. specific force, >= 0 (1 g at rest)", |v| {
        v.iter().map(|a| a.norm() / G).collect()
    }),
];

/// Every output column of `s`, raw then filtered for each channel; the first is `time[s]`.
pub fn channels(s: &Simulation) -> Result<Vec<Channel>> {
    let r = &s.record;
    let a = &s.scenario.assembly;
    let mut t = ColumnSet { dt_s: s.summary.sample_interval_s, cols: Vec::new() };
    t.push("time", "s", None, "time from the pulse start", r.time_s.clone());
    let cg = "whole-body C.G., seat frame (ATB: x forward, y right, z down)";
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        t.pair(
            &format!("cg_{axis}"),
            "m",
            CG_CFC,
            &format!("{cg}, {axis}"),
            r.cg_m.iter().map(|c| c[k]).collect(),
        )?;
    }
    let sys = "seat + occupant C.G., seat frame, relative to the seat C.G.";
    t.pair("system_cg_x", "m", CG_CFC, &format!("{sys}, x"), s.system_cg_m.iter().map(|c| c.x).collect())?;
    t.pair("system_cg_z", "m", CG_CFC, &format!("{sys}, z"), s.system_cg_m.iter().map(|c| c.z).collect())?;
    t.pair(
        "cg_disp",
        "m",
        CG_CFC,
        "occupant C.G. displacement along the rail from t = 0, negative toward the pan (CSV contract)",
        s.cg_disp_m.clone(),
    )?;
    t.pair(
        "seat_accel",
        "m/s^2",
        SEAT_ACCEL_CFC,
        "seat acceleration along the rail (the prescribed pulse)",
        s.seat_accel_mps2.clone(),
    )?;
    for (k, turn) in ["yaw", "pitch", "roll"].iter().enumerate() {
        let q = format!("seat attitude relative to the ground (still air), ATB's {turn} (z, y, x turns of the ground's axes onto the seat's)");
        t.push(
            &format!("seat_{turn}"),
            "deg",
            None,
            &q,
            r.seat_yaw_pitch_roll_deg.iter().map(|v| v[k]).collect(),
        );
    }
    for k in 0..r.plane_names.len() {
        if r.plane_force_n[k].iter().all(|f| f.norm() == 0.0) {
            continue;
        }
        let nrm = a.desc().seat.planes[k].plane.normal.into_inner();
        let name = format!("plane_normal_force:{}", r.plane_names[k].replace(',', " "));
        t.pair(
            &name,
            "N",
            SEAT_FORCE_CFC,
            "contact force of the plane on the occupant along the plane normal, > 0 pushing",
            r.plane_force_n[k].iter().map(|f| f.dot(&nrm)).collect(),
        )?;
    }
    for (name, v) in r.belt_names.iter().zip(&r.belt_tension_n) {
        t.pair(
            &format!("belt_tension:{}", name.replace(',', " ")),
            "N",
            SEAT_FORCE_CFC,
            "belt tension, >= 0 raw (the filtered copy may ring below 0)",
            v.clone(),
        )?;
    }
    t.derived("lumbar", LUMBAR_CFC, &s.lumbar, &s.lumbar_cfc, &CELL_SERIES);
    t.derived("neck", NECK_CFC, &s.neck, &s.neck_cfc, &CELL_SERIES);
    t.derived(
        "head_accel",
        HEAD_ACCEL_CFC,
        s.head_accel_mps2.as_slice(),
        s.head_accel_cfc_mps2.as_slice(),
        &HEAD_SERIES,
    );
    Ok(t.cols)
}

/// The filtered copies the injury measures need: lumbar and upper-neck cells at their class, head
/// specific force at CFC 1000.
pub fn filtered_cells(
    dt_s: f64,
    lumbar: &LoadCell,
    neck: &LoadCell,
    head_mps2: &[Vector3<f64>],
) -> Result<(LoadCell, LoadCell, Vec<Vector3<f64>>)> {
    Ok((
        lumbar.filtered(dt_s, LUMBAR_CFC)?,
        neck.filtered(dt_s, NECK_CFC)?,
        filter_vectors(head_mps2, dt_s, HEAD_ACCEL_CFC)?,
    ))
}

/// `channels` as CSV text (one header row, every sample), ready for `output::write_atomic`. A value
/// that is not finite is an error naming the column and the time (the first column), never a
/// written `inf` or `NaN`.
pub fn csv(cols: &[Channel]) -> Result<String> {
    for c in cols {
        if let Some(i) = c.values.iter().position(|v| !v.is_finite()) {
            let at = cols
                .first()
                .and_then(|t| t.values.get(i))
                .map_or(String::new(), |t| format!(" at t = {t} s"));
            return Err(Error::Numerical(format!(
                "output channel `{}` is {}{at} (sample {i}): the run's forces or accelerations overflowed; \
                 nothing written",
                c.column, c.values[i]
            )));
        }
    }
    let mut text = cols.iter().map(|c| c.column.as_str()).collect::<Vec<_>>().join(",");
    text.push('\n');
    let n = cols.first().map_or(0, |c| c.values.len());
    for i in 0..n {
        let row: Vec<String> = cols.iter().map(|c| format!("{:e}", c.values[i])).collect();
        text.push_str(&row.join(","));
        text.push('\n');
    }
    Ok(text)
}
