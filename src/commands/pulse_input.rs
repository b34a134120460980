//! Shared CLI input: a seat pulse from a CSV file or from Table-1-style tower statistics.

use std::path::PathBuf;

use crate::io::testdata::read_pulse_from_trigger;
use crate::limits;
use crate::paper::pulse::TowerStats;
use crate::{Error, Result};

/// Where the seat pulse comes from.
#[derive(clap::Args, Debug, Clone)]
pub struct PulseArgs {
    /// Pulse CSV (`time[s]`, `seat_accel[g]` or `[m/s^2]`, `[ft/s^2]`; see the CSV contract).
    #[arg(long, value_name = "FILE.csv", conflicts_with = "tower")]
    pub pulse: Option<PathBuf>,
    /// Tower pulse from Table 1 statistics: peak \[g\], max velocity [ft/s], time of max velocity \[s\],
    /// thrust end \[s\], e.g. `15.5,45.5,0.170,0.169`.
    #[arg(
        long,
        value_name = "PEAK_G,VMAX_FTPS,T_VMAX_S,T_END_S",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub tower: Option<Vec<f64>>,
    /// Sample interval for a tower pulse \[s\] (default 1e-4; only with `--tower`: a CSV has its own).
    #[arg(long)]
    pub dt: Option<f64>,
    /// Duration for a tower pulse \[s\] (default 0.4; only with `--tower`: a CSV has its own).
    #[arg(long)]
    pub duration: Option<f64>,
}

/// `--dt` of a tower pulse when not given \[s\].
const TOWER_DT_S: f64 = 1e-4;
/// `--duration` of a tower pulse when not given \[s\].
const TOWER_DURATION_S: f64 = 0.4;

impl PulseArgs {
    /// `(name, time [s], seat acceleration [m/s^2])` from t = 0 on.
    pub fn load(&self) -> Result<(String, Vec<f64>, Vec<f64>)> {
        if let Some(p) = &self.pulse {
            for (flag, given) in [("--dt", self.dt.is_some()), ("--duration", self.duration.is_some())] {
                if given {
                    return Err(Error::input(
                        flag,
                        format!(
                            "applies to a --tower pulse, not to --pulse {} (a CSV has its own samples)",
                            p.display()
                        ),
                    ));
                }
            }
            let r = read_pulse_from_trigger(p)?;
            return Ok((r.name, r.time_s, r.seat_accel_mps2));
        }
        if let Some(v) = &self.tower {
            if v.len() != 4 {
                return Err(Error::input("--tower", format!("needs 4 comma-separated numbers (peak g, max velocity ft/s, its time s, thrust end s), got {}", v.len())));
            }
            let (dt, duration) = (self.dt.unwrap_or(TOWER_DT_S), self.duration.unwrap_or(TOWER_DURATION_S));
            if !(dt.is_finite() && dt > 0.0) {
                return Err(Error::input("--dt", format!("must be > 0, got {dt}")));
            }
            if !(duration.is_finite() && duration > dt) {
                return Err(Error::input("--duration", format!("must exceed --dt, got {duration}")));
            }
            limits::count("--duration", duration, dt, limits::MAX_SAMPLES, "samples")?;
            let st =
                TowerStats { peak_g: v[0], max_vel_ft_per_s: v[1], t_max_vel_s: v[2], t_thrust_end_s: v[3] };
            let (t, a) = st.pulse("--tower")?.sample(dt, duration);
            return Ok(("tower".into(), t, a));
        }
        Err(Error::input("pulse", "give --pulse FILE.csv or --tower PEAK_G,VMAX_FTPS,T_VMAX_S,T_END_S"))
    }
}
