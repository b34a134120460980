//! The time histories an ATB user reads from a run (ATB's H-card tables), in SI and ATB terms:
//! segment C.G. positions in the seat frame, joint forces and torques (the load each joint transmits to its distal segment), belt forces,
//! plane contact normal forces, wind forces and segment C.G. accelerations. Raw, unfiltered, as ATB prints them.
//! Written as `atb_channels.csv` beside `history.csv`; `egress atb compare` reads these names.

use crate::outputs::channels::Channel;
use crate::outputs::loads::{body_accel, joint_load};
use crate::outputs::simulation::Simulation;
use crate::units::G;
use crate::Result;

fn col(column: String, unit: &str, quantity: String, values: Vec<f64>) -> Channel {
    Channel { column, unit: unit.into(), cfc: None, quantity, values }
}

/// Every ATB-term channel of `s`; the first is `time[s]`, then `cg_x[m]`, `cg_y[m]`, `cg_z[m]`.
pub fn atb_channels(s: &Simulation) -> Result<Vec<Channel>> {
    let r = &s.record;
    let a = &s.scenario.assembly;
    let d = a.desc();
    let mut cols = vec![col("time[s]".into(), "s", "time from the pulse start".into(), r.time_s.clone())];
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        let q = format!("occupant's total-body C.G. relative to the seat C.G., seat axes (ATB: x forward, y right, z down), {axis}");
        cols.push(col(format!("cg_{axis}[m]"), "m", q, r.cg_m.iter().map(|c| c[k]).collect()));
    }
    for (b, path) in d.bodies.iter().zip(&r.segment_cg_m) {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let q = format!("{}'s C.G. relative to the seat C.G., seat axes, {axis}", b.name);
            cols.push(col(
                format!("segment_cg:{}:{axis}[m]", b.name),
                "m",
                q,
                path.iter().map(|c| c[k]).collect(),
            ));
        }
    }
    for j in &d.joints {
        let cell = joint_load(a, r, &j.name)?;
        let q =
            format!("magnitude of the force joint {} transmits to its distal segment {}", j.name, j.child);
        cols.push(col(
            format!("joint_force:{}[N]", j.name),
            "N",
            q,
            cell.force_n.iter().map(|f| f.norm()).collect(),
        ));
        let q = format!("magnitude of the moment joint {} transmits to {}, about the joint", j.name, j.child);
        cols.push(col(
            format!("joint_torque:{}[N*m]", j.name),
            "N*m",
            q,
            cell.moment_nm.iter().map(|m| m.norm()).collect(),
        ));
    }
    for (k, name) in r.belt_names.iter().enumerate() {
        let b = name.replace(',', " ");
        let ends = [
            ("end1", "first span (at the belt's first point)", &r.belt_end1_tension_n[k]),
            ("end2", "last span", &r.belt_end2_tension_n[k]),
        ];
        for (end, what, v) in ends {
            cols.push(col(
                format!("belt_force:{b}:{end}[N]"),
                "N",
                format!("tension of belt {name}'s {what}, >= 0 (ATB's {end})"),
                v.clone(),
            ));
        }
        cols.push(col(
            format!("belt_force:{b}:max[N]"),
            "N",
            format!("largest span tension of belt {name}, >= 0"),
            r.belt_tension_n[k].clone(),
        ));
    }
    for (k, name) in r.plane_names.iter().enumerate() {
        if r.plane_force_n[k].iter().all(|f| f.norm() == 0.0) {
            continue;
        }
        let id = name.split_whitespace().next().unwrap_or(name);
        let nrm = d.seat.planes[k].plane.normal.into_inner();
        let q = format!("sum of the normal forces of plane `{name}` on the occupant, >= 0");
        cols.push(col(
            format!("plane_normal_force:{id}[N]"),
            "N",
            q,
            r.plane_force_n[k].iter().map(|f| f.dot(&nrm).max(0.0)).collect(),
        ));
    }
    for (name, f) in r.wind_names.iter().zip(&r.wind_force_n) {
        let q = format!("magnitude of the wind force on {name}");
        cols.push(col(format!("wind_force:{name}[N]"), "N", q, f.iter().map(|v| v.norm()).collect()));
    }
    for b in &d.bodies {
        let acc = body_accel(a, r, &b.name)?;
        let q =
            format!("magnitude of {}'s C.G. acceleration, inertial (kinematic, gravity not removed)", b.name);
        cols.push(col(
            format!("segment_accel:{}[g]", b.name),
            "g",
            q,
            acc.iter().map(|x| x.norm() / G).collect(),
        ));
    }
    Ok(cols)
}
