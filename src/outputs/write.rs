//! A run's files: `history.csv`, `channels.json`, `atb_channels.csv`, `cg.csv`, `summary.json` and the
//! plots `cg.png` and `loads.png`, written by `simulate` and by each run of a sweep (`--runs`).

use crate::io::testdata::cg_csv;
use crate::io::write::{write_atomic, write_json};
use crate::outputs::atb_channels::atb_channels;
use crate::outputs::channels::{channels, csv};
use crate::outputs::simulate::peak;
use crate::outputs::simulation::Simulation;
use crate::plot::{draw, Chart, Line};
use crate::units::{G, INCH};
use crate::Result;

/// Write the run's files into `dir`: `history.csv` (every channel raw and SAE J211-filtered),
/// `channels.json` (each column's unit, class, meaning, frame and sign), `cg.csv` (CSV contract),
/// `summary.json` (with its provenance when the command set it), plots.
pub fn write_outputs(dir: &std::path::Path, s: &Simulation) -> Result<()> {
    let r = &s.record;
    let a = &s.scenario.assembly;
    let cols = channels(s)?;
    write_atomic(&dir.join("history.csv"), csv(&cols)?.as_bytes())?;
    write_json(&dir.join("channels.json"), &cols)?;
    write_atomic(&dir.join("atb_channels.csv"), csv(&atb_channels(s)?)?.as_bytes())?;
    let planes: Vec<usize> =
        (0..r.plane_names.len()).filter(|&k| r.plane_force_n[k].iter().any(|f| f.norm() > 0.0)).collect();
    write_atomic(&dir.join("cg.csv"), cg_csv(&r.time_s, &s.seat_accel_mps2, &s.cg_disp_m, &[]).as_bytes())?;
    write_json(&dir.join("summary.json"), &s.summary)?;
    let t = r.time_s.clone();
    let x_in: Vec<f64> = r.cg_m.iter().map(|c| c.x / INCH).collect();
    let up_in: Vec<f64> = r.cg_m.iter().map(|c| -c.z / INCH).collect();
    draw(
        &dir.join("cg.png"),
        &[
            Chart {
                title: format!("{}: occupant C.G. path in the seat frame", s.summary.occupant),
                x_label: "C.G. x forward [in]".into(),
                y_label: "C.G. height above the seat reference point [in]".into(),
                lines: vec![Line::new("C.G. path", x_in, up_in, 0)],
            },
            Chart {
                title: "C.G. displacement along the rail and seat acceleration".into(),
                x_label: "time [s]".into(),
                y_label: "cg_disp [in] / seat accel [g/10]".into(),
                lines: vec![
                    Line::new("cg_disp [in]", t.clone(), s.cg_disp_m.iter().map(|d| d / INCH).collect(), 1),
                    Line::new(
                        "seat accel [g/10]",
                        t.clone(),
                        s.seat_accel_mps2.iter().map(|x| x / G / 10.0).collect(),
                        7,
                    ),
                ],
            },
        ],
        1000,
        420,
    )?;
    let mut forces = Vec::new();
    for (i, &k) in planes.iter().enumerate() {
        let nrm = a.desc().seat.planes[k].plane.normal.into_inner();
        let f: Vec<f64> = r.plane_force_n[k].iter().map(|f| f.dot(&nrm)).collect();
        if peak(&f) > 50.0 {
            forces.push(Line::new(r.plane_names[k].clone(), t.clone(), f, i));
        }
    }
    let belts: Vec<Line> = r
        .belt_names
        .iter()
        .zip(&r.belt_tension_n)
        .enumerate()
        .map(|(i, (n, v))| Line::new(n.clone(), t.clone(), v.clone(), i))
        .collect();
    draw(
        &dir.join("loads.png"),
        &[
            Chart {
                title: "Contact normal forces on the occupant".into(),
                x_label: "time [s]".into(),
                y_label: "force [N]".into(),
                lines: forces,
            },
            Chart {
                title: "Belt tensions (largest span)".into(),
                x_label: "time [s]".into(),
                y_label: "tension [N]".into(),
                lines: belts,
            },
            Chart {
                title: "Lumbar (P) and upper neck (HP), child axes, CFC 600".into(),
                x_label: "time [s]".into(),
                y_label: "axial force, tension > 0 [N] / flexion [10 N m]".into(),
                lines: vec![
                    Line::new("lumbar Fz [N]", t.clone(), s.lumbar_cfc.axial_n(), 0),
                    Line::new(
                        "lumbar flexion [10 N m]",
                        t.clone(),
                        s.lumbar_cfc.flexion_nm().iter().map(|m| m * 10.0).collect(),
                        1,
                    ),
                    Line::new("neck Fz [N]", t.clone(), s.neck_cfc.axial_n(), 2),
                    Line::new(
                        "neck flexion [10 N m]",
                        t.clone(),
                        s.neck_cfc.flexion_nm().iter().map(|m| m * 10.0).collect(),
                        3,
                    ),
                ],
            },
            Chart {
                title: "Head accelerometer (specific force a - g), CFC 1000".into(),
                x_label: "time [s]".into(),
                y_label: "[g]".into(),
                lines: vec![Line::new(
                    "head resultant [g]",
                    t.clone(),
                    s.head_accel_cfc_mps2.iter().map(|x| x.norm() / G).collect(),
                    0,
                )],
            },
        ],
        1000,
        320,
    )
}
