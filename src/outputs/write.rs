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

/// A panel over the run's time.
fn over_time(title: impl Into<String>, y_label: &str, lines: Vec<Line>) -> Chart {
    Chart { title: title.into(), x_label: "time [s]".into(), y_label: y_label.into(), lines }
}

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
    let mut path = vec![Line::new("C.G. path", x_in.clone(), up_in.clone(), 0)];
    // the path's two ends, so that its direction can be read
    if let (Some(&x0), Some(&y0), Some(&t0)) = (x_in.first(), up_in.first(), t.first()) {
        path.push(Line::marker(format!("start, t = {t0:.3} s"), x0, y0, 2));
    }
    if let (Some(&x1), Some(&y1), Some(&t1)) = (x_in.last(), up_in.last(), t.last()) {
        path.push(Line::marker(format!("end, t = {t1:.3} s"), x1, y1, 1));
    }
    draw(
        &dir.join("cg.png"),
        &[
            Chart {
                title: format!("{}: occupant C.G. path in the seat frame", s.summary.occupant),
                x_label: "C.G. x forward [in]".into(),
                y_label: "C.G. height above the seat reference point [in]".into(),
                lines: path,
            },
            over_time(
                "C.G. displacement along the rail (cg_disp, negative toward the pan)",
                "cg_disp [in]",
                vec![Line::new("cg_disp", t.clone(), s.cg_disp_m.iter().map(|d| d / INCH).collect(), 1)],
            ),
            over_time(
                "Seat acceleration along the rail",
                "seat acceleration [g]",
                vec![Line::new(
                    "seat accel",
                    t.clone(),
                    s.seat_accel_mps2.iter().map(|x| x / G).collect(),
                    7,
                )],
            ),
        ],
        1000,
        340,
    )?;
    let mut forces = Vec::new();
    for &k in &planes {
        let nrm = a.desc().seat.planes[k].plane.normal.into_inner();
        let f: Vec<f64> = r.plane_force_n[k].iter().map(|f| f.dot(&nrm)).collect();
        if peak(&f) > 50.0 {
            // one palette colour per contact (`DISTINCT_COLORS` of them before any repeats)
            let c = forces.len();
            forces.push(Line::new(r.plane_names[k].clone(), t.clone(), f, c));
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
            over_time("Contact normal forces on the occupant", "force [N]", forces),
            over_time("Belt tensions (largest span)", "tension [N]", belts),
            over_time(
                "Lumbar (P) and upper neck (HP) axial force, child axes, CFC 600",
                "axial force, tension > 0 [N]",
                vec![
                    Line::new("lumbar Fz", t.clone(), s.lumbar_cfc.axial_n(), 0),
                    Line::new("neck Fz", t.clone(), s.neck_cfc.axial_n(), 2),
                ],
            ),
            over_time(
                "Lumbar (P) and upper neck (HP) flexion moment, child axes, CFC 600",
                "flexion moment [N m]",
                vec![
                    Line::new("lumbar flexion", t.clone(), s.lumbar_cfc.flexion_nm(), 1),
                    Line::new("neck flexion", t.clone(), s.neck_cfc.flexion_nm(), 3),
                ],
            ),
            over_time(
                "Head accelerometer (specific force a - g), CFC 1000",
                "head acceleration [g]",
                vec![Line::new(
                    "head resultant",
                    t.clone(),
                    s.head_accel_cfc_mps2.iter().map(|x| x.norm() / G).collect(),
                    0,
                )],
            ),
        ],
        1000,
        320,
    )
}
