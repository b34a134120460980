//! The scenario flags the commands share, each defined once here: the occupant ([`OccupantArg`]) and
//! the settle flags with the `--set` overrides ([`OverrideArgs`]), both also taken by `seat plot`,
//! and with them the seat, pulse and run options of `simulate`, `compare` and `sweep`
//! ([`ScenarioArgs`]).

use std::path::PathBuf;

use crate::paper::pulse::TowerStats;
use crate::scenario::{keys, Method, PulseChoice, ScenarioSpec, DEFAULT_OCCUPANT};
use crate::{Error, Result};

/// `--occupant`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct OccupantArg {
    /// Occupant: gebod-50m (the default), atb-95m, hybrid3-50m, a population name (female-5,
    /// male-95, male:245lb:74in; see `egress occupant`), or a RON file.
    #[arg(long)]
    pub occupant: Option<String>,
}

impl OccupantArg {
    /// The occupant named, or the default one.
    pub fn name(&self) -> &str {
        self.occupant.as_deref().unwrap_or(DEFAULT_OCCUPANT)
    }
}

/// The settle flags and the `--set` overrides.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct OverrideArgs {
    /// Go on even if the settle does not reach rest (the warning goes into the summary notes; a
    /// sweep row's settle column says so).
    #[arg(long)]
    pub allow_unsettled: bool,
    /// Skip the 1 g settle (settle_s = 0): start from the initial posture at rest.
    #[arg(long)]
    pub no_settle: bool,
    /// Override any scenario value: `--set key=value` (repeatable; the keys are listed in
    /// `egress simulate --help`; in a sweep, every run uses it).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl OverrideArgs {
    /// How each setting was given, with the `--set` key it sets (see [`keys::check_distinct`]).
    pub fn given(&self) -> Vec<(&str, &str)> {
        let mut g = Vec::new();
        if self.allow_unsettled {
            g.push(("--allow-unsettled", "allow_unsettled"));
        }
        if self.no_settle {
            g.push(("--no-settle", "settle_s"));
        }
        g.extend(self.set.iter().map(|kv| ("--set", keys::key_of(kv))));
        g
    }

    /// Apply to `spec`: the settle flags, then every `--set` in order. A flag and a `--set` of the same
    /// key, or two settings of one quantity, are refused ([`keys::check_distinct`]).
    pub fn apply(&self, spec: &mut ScenarioSpec) -> Result<()> {
        keys::check_distinct(&self.given())?;
        if self.allow_unsettled {
            spec.allow_unsettled = true;
        }
        if self.no_settle {
            spec.settle_s = 0.0;
        }
        for kv in &self.set {
            spec.set(kv)?;
        }
        Ok(())
    }
}

/// The scenario flags `simulate`, `compare` and `sweep` share.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ScenarioArgs {
    #[command(flatten)]
    pub occupant: OccupantArg,
    /// Seat: aces2, tower, or a RON file.
    #[arg(long)]
    pub seat: Option<String>,
    /// Pulse CSV (`time[s]`, `seat_accel[g]`) along the seat's rail axis.
    #[arg(long, conflicts_with = "tower")]
    pub pulse: Option<PathBuf>,
    /// Tower pulse from Table 1 statistics: peak \[g\], max velocity [ft/s], its time \[s\], thrust end \[s\].
    #[arg(long, value_delimiter = ',')]
    pub tower: Option<Vec<f64>>,
    /// Time step \[s\].
    #[arg(long)]
    pub dt: Option<f64>,
    /// Duration after the pulse start \[s\].
    #[arg(long)]
    pub duration: Option<f64>,
    /// Joint method.
    #[arg(long, value_parser = ["impulse", "multibody"])]
    pub method: Option<String>,
    /// The settle flags and `--set`.
    #[command(flatten)]
    pub overrides: OverrideArgs,
}

impl ScenarioArgs {
    /// How each setting was given, with the `--set` key it sets (see [`keys::check_distinct`]).
    pub fn given(&self) -> Vec<(&str, &str)> {
        let flags = [
            ("--pulse", "pulse", self.pulse.is_some()),
            ("--tower", "pulse", self.tower.is_some()),
            ("--dt", "dt_s", self.dt.is_some()),
            ("--duration", "duration_s", self.duration.is_some()),
            ("--method", "method", self.method.is_some()),
        ];
        let mut g: Vec<(&str, &str)> =
            flags.iter().filter(|f| f.2).map(|&(how, key, _)| (how, key)).collect();
        g.extend(self.overrides.given());
        g
    }

    /// Apply to `spec`: each option given replaces the spec's value; `--set` comes last. Two settings
    /// of one key or quantity are refused ([`keys::check_distinct`]).
    pub fn apply(&self, spec: &mut ScenarioSpec) -> Result<()> {
        keys::check_distinct(&self.given())?;
        if let Some(o) = &self.occupant.occupant {
            spec.occupant = o.clone();
        }
        if let Some(s) = &self.seat {
            spec.seat = s.clone();
        }
        if let Some(p) = &self.pulse {
            spec.pulse = PulseChoice::Csv(p.display().to_string());
        }
        if let Some(v) = &self.tower {
            if v.len() != 4 {
                return Err(Error::input(
                    "--tower",
                    format!("needs 4 comma-separated numbers, got {}", v.len()),
                ));
            }
            spec.pulse = PulseChoice::Tower(TowerStats {
                peak_g: v[0],
                max_vel_ft_per_s: v[1],
                t_max_vel_s: v[2],
                t_thrust_end_s: v[3],
            });
        }
        if let Some(d) = self.dt {
            spec.dt_s = d;
        }
        if let Some(d) = self.duration {
            spec.duration_s = d;
        }
        if let Some(m) = &self.method {
            spec.method = if m == "multibody" { Method::Multibody } else { Method::Impulse };
        }
        self.overrides.apply(spec)
    }
}
