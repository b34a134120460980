//! Run a scenario: build, settle, pulse run, derived loads, the CSV-contract C.G. displacement and the
//! summary.

use std::time::Instant;

use nalgebra::Vector3;

use crate::engine::record::Record;
use crate::engine::run::run;
use crate::lumped::dri;
use crate::lumped::dri::multi_axis_dri;
use crate::outputs::channels::{check_sample_rate_for_channels, filtered_cells};
use crate::outputs::injury::Injury;
use crate::outputs::loads::{accelerometer, joint_load};
use crate::outputs::simulation::{BeltPeaks, Simulation, Summary};
use crate::outputs::start_state::StartState;
use crate::scenario::build::{build, Scenario};
use crate::scenario::settle::{settle_with, Relaxation, Settled};
use crate::spec::scenario::ScenarioSpec;
use crate::Result;

/// C.G. displacement along the unit `rail` axis from the first sample \[m\] (the CSV contract's
/// `cg_disp`: negative toward the pan when `rail` points up).
fn rail_displacement(r: &Record, rail: &Vector3<f64>) -> Vec<f64> {
    r.cg_m.iter().map(|c| (c - r.cg_m[0]).dot(rail)).collect()
}

/// Largest value of `v`, at least 0.
pub fn peak(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

/// A note naming the belts whose friction balance did not converge in some steps, if any.
fn unconverged_note(r: &Record) -> Option<String> {
    let bad: Vec<String> = r
        .belt_names
        .iter()
        .zip(&r.belt_unconverged_steps)
        .filter(|(_, n)| **n > 0)
        .map(|(b, n)| format!("{b} ({n} steps)"))
        .collect();
    (!bad.is_empty()).then(|| {
        format!(
            "belt friction balance stopped short of its tolerance in: {} (the best iterate was used)",
            bad.join(", ")
        )
    })
}

/// Build, settle and run `spec`; `src` names it in errors. A settle that does not reach rest is an
/// [`crate::Error::Unsettled`] unless `spec.allow_unsettled`.
pub fn simulate(spec: &ScenarioSpec, src: &str) -> Result<Simulation> {
    let sc0 = build(spec, src)?;
    check_sample_rate_for_channels(src, sc0.settings.dt * sc0.settings.record_every as f64)?;
    let t0 = Instant::now();
    let settled = settle_with(&sc0, spec.settle_max_s, Relaxation::of(&sc0))?;
    simulate_settled(spec, src, &sc0, &settled, t0.elapsed().as_secs_f64())
}

/// Run the built scenario `sc0` (of `spec`) from `settled`, a settle that shares its
/// [`crate::scenario::settle::settle_key`] (computed once for every run of a sweep that shares its pre-pulse
/// configuration); `settle_wall` \[s\] is the settle's wall time, for the summary.
pub fn simulate_settled(
    spec: &ScenarioSpec,
    src: &str,
    sc0: &Scenario,
    settled: &Settled,
    settle_wall: f64,
) -> Result<Simulation> {
    let sample_dt = sc0.settings.dt * sc0.settings.record_every as f64;
    check_sample_rate_for_channels(src, sample_dt)?;
    let st = settled.report.clone();
    let settle_note = st.require_rest(spec.allow_unsettled)?;
    let sc = settled.apply(sc0)?;
    let t1 = Instant::now();
    let r = run(&sc.assembly, &sc.settings)?;
    let pulse_wall = t1.elapsed().as_secs_f64();
    let a = &sc.assembly;
    let m_occ = a.total_mass();
    let u = sc.rail_axis;
    let cg_disp = rail_displacement(&r, &u);
    let seat_accel: Vec<f64> =
        r.time_s.iter().map(|&t| a.desc().motion.state(t).acceleration_seat().dot(&u)).collect();
    let sys: Vec<Vector3<f64>> = r.cg_m.iter().map(|c| c * (m_occ / (m_occ + sc.seat_mass_kg))).collect();
    let lumbar = joint_load(a, &r, "P")?;
    let neck = joint_load(a, &r, "HP")?;
    let head = accelerometer(a, &r, "H")?;
    let (lumbar_cfc, neck_cfc, head_cfc) = filtered_cells(sample_dt, &lumbar, &neck, &head)?;
    let (imin, dmin) =
        cg_disp.iter().enumerate().fold((0, 0.0), |b, (i, &d)| if d < b.1 { (i, d) } else { b });
    let d = dri(src, &sc.pulse_time_s, &sc.pulse_accel_mps2)?;
    let seat_xyz: Vec<Vector3<f64>> =
        sc.pulse_time_s.iter().map(|&t| a.desc().motion.state(t).acceleration).collect();
    let md = multi_axis_dri(src, &sc.pulse_time_s, &seat_xyz)?;
    let injury = Injury::new(&r.time_s, &head_cfc, &neck_cfc, &lumbar_cfc, d, md)?;
    let head_pads: Vec<usize> = crate::model::role::plane_roles(&sc.config.seat)
        .iter()
        .enumerate()
        .filter(|(_, r)| r.role == crate::spec::choice::PlaneRole::HeadPad)
        .map(|(k, _)| k)
        .collect();
    let start = StartState::of(&r, a.desc(), &head_pads, &lumbar, &neck, m_occ * crate::units::G);
    let mut notes = sc.notes.clone();
    notes.extend(settle_note);
    notes.extend(start.warnings());
    let summary = Summary {
        occupant: sc.config.occupant.name.clone(),
        seat: sc.config.seat.name.clone(),
        segments: sc.config.segment_count(),
        joints: sc.config.joint_count(),
        occupant_mass_kg: m_occ,
        dt_s: sc.settings.dt,
        sample_interval_s: sample_dt,
        method: format!("{:?}", sc.settings.method),
        peak_cg_compression_m: -dmin,
        time_of_peak_s: r.time_s[imin],
        injury,
        peak_belt_tension: (0..r.belt_names.len())
            .map(|k| BeltPeaks {
                belt: r.belt_names[k].clone(),
                max_span_n: peak(&r.belt_tension_n[k]),
                end1_n: peak(&r.belt_end1_tension_n[k]),
                end2_n: peak(&r.belt_end2_tension_n[k]),
            })
            .collect(),
        settle: st.clone(),
        start,
        steps: r.len().saturating_sub(1),
        settle_wall_s: settle_wall,
        pulse_wall_s: pulse_wall,
        notes: notes.into_iter().chain(unconverged_note(&r)).collect(),
        provenance: None,
    };
    Ok(Simulation {
        scenario: sc,
        settle: st,
        record: r,
        cg_disp_m: cg_disp,
        seat_accel_mps2: seat_accel,
        system_cg_m: sys,
        lumbar,
        neck,
        head_accel_mps2: head,
        lumbar_cfc,
        neck_cfc,
        head_accel_cfc_mps2: head_cfc,
        summary,
    })
}
