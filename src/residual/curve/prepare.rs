//! Reduce the records of a campaign and build their noise models (the curve loop's data).

use crate::fit::problem::FitSeries;
use crate::io::testdata::TestRecord;
use crate::residual::curve::campaign::Prepared;
use crate::residual::curve::options::LoopOptions;
use crate::residual::noise::NoiseParams;
use crate::signal::reduce::{reduce, ReduceOptions};
use crate::{Error, Result};

/// Reduce the records of a campaign and build their noise models.
pub fn prepare(records: &[TestRecord], o: &LoopOptions) -> Result<Vec<Prepared>> {
    if records.is_empty() {
        return Err(Error::input("loop", "no test files given"));
    }
    records
        .iter()
        .map(|rec| {
            let name = &rec.name;
            match (&rec.occupant_accel_mps2, &rec.cg_disp_m) {
                (Some(occ), _) => {
                    let has_pre = rec.time_s.first().is_some_and(|&t| t < 0.0);
                    let noise = if has_pre {
                        NoiseParams::from_pretrigger(name, &rec.time_s, &rec.seat_accel_mps2, occ)?
                    } else if let Some(s) = o.assumed_sigma_mps2 {
                        // an accelerometer reduction has no white displacement error: 1 nm numerical floor
                        assumed(rec, s, 1e-9, true)
                    } else {
                        NoiseParams::from_record(name, &rec.time_s, &rec.seat_accel_mps2, Some(occ), None)?
                    };
                    let red = reduce(
                        name,
                        &rec.time_s,
                        &rec.seat_accel_mps2,
                        occ,
                        &ReduceOptions { remove_pretrigger_mean: has_pre, cfc: None },
                    )?;
                    Prepared::new(
                        name,
                        red.time_s,
                        red.seat_accel_mps2,
                        red.cg_disp_m,
                        noise,
                        o.grid_points,
                        o.split,
                    )
                }
                (None, Some(d)) => {
                    let fs = FitSeries::from_samples(name, &rec.time_s, &rec.seat_accel_mps2, d)?;
                    let noise = match o.assumed_sigma_mps2 {
                        Some(s) => assumed(rec, s, 1e-5, false),
                        None => NoiseParams::from_record(
                            name,
                            &fs.time_s,
                            &fs.seat_accel_mps2,
                            None,
                            Some(&fs.cg_disp_m),
                        )?,
                    };
                    Prepared::new(
                        name,
                        fs.time_s,
                        fs.seat_accel_mps2,
                        fs.cg_disp_m,
                        noise,
                        o.grid_points,
                        o.split,
                    )
                }
                (None, None) => Err(Error::input(name.as_str(), "needs occupant_accel or cg_disp")),
            }
        })
        .collect()
}

/// The noise model of `--sigma-accel` (`s` per channel [m/s^2]) with the white displacement floor
/// `sigma_disp` \[m\]; `raw_pair`: the record is an accelerometer pair (the reduction's sampling error
/// at the damping steps is included).
fn assumed(rec: &TestRecord, s: f64, sigma_disp: f64, raw_pair: bool) -> NoiseParams {
    let n = rec.time_s.len();
    let dt = (rec.time_s[n - 1] - rec.time_s[0]) / (n - 1).max(1) as f64;
    NoiseParams {
        sigma_occ_mps2: s,
        sigma_seat_mps2: s,
        dt_s: dt,
        n_pretrigger: 0,
        sigma_disp_m: sigma_disp,
        source: "assumed",
        quantisation_step: None,
        sampling_kicks: raw_pair,
    }
}
