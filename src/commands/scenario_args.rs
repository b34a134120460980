//! The scenario flags the commands share, each defined once here: the occupant ([`OccupantArg`]) and
//! the settle flags with the `--set` overrides ([`OverrideArgs`]), both also taken by `seat plot`,
//! and with them the seat, pulse and run options of `simulate`, `compare` and `sweep`
//! ([`ScenarioArgs`]); what those run, a scenario file, an ATB deck or the flags ([`RunArgs`]); and
//! the lumped fits' window ([`FitWindowArg`]).

use std::path::{Path, PathBuf};

use crate::atb::import::import_deck;
use crate::io::ron::parse_ron;
use crate::io::temp_name::user_path;
use crate::model::load::{BUILTIN_OCCUPANTS, BUILTIN_POSTURES, BUILTIN_SEATS};
use crate::paper::pulse::TowerStats;
use crate::scenario::provenance::Provenance;
use crate::spec::choice::JointMethod;
use crate::spec::keys;
use crate::spec::scenario::{PulseChoice, ScenarioSpec, DEFAULT_OCCUPANT, DEFAULT_SEAT};
use crate::studies::compare::FitWindow;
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
        self.apply_checked(spec)
    }

    /// Refuse `--allow-unsettled` for a run with no settle to allow (`settle_s = 0`: `--no-settle`, or an
    /// ATB deck run as ATB does): the flag would be silently ignored.
    pub fn refuse_without_settle(&self, spec: &ScenarioSpec) -> Result<()> {
        if self.allow_unsettled && spec.settle_s == 0.0 {
            return Err(Error::input(
                "--allow-unsettled",
                "applies to the 1 g settle, and this run has none (settle_s = 0: --no-settle, or an --atb deck without --set settle_s=...)",
            ));
        }
        Ok(())
    }

    /// [`Self::apply`] once the caller has checked [`Self::given`] (with its own settings).
    fn apply_checked(&self, spec: &mut ScenarioSpec) -> Result<()> {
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
    /// How the occupant is seated: `ejection` (default: against the back, cushion, head pad and
    /// floor, held while it settles), `deck` (the occupant file's own posture), or a posture file.
    #[arg(long, value_name = "ejection|deck|FILE")]
    pub posture: Option<String>,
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
            ("--posture", "posture", self.posture.is_some()),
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
            spec.method = if m == "multibody" { JointMethod::Multibody } else { JointMethod::Impulse };
        }
        if let Some(p) = &self.posture {
            spec.posture = Some(p.clone());
        }
        self.overrides.apply_checked(spec)
    }
}

/// A scenario file's relative paths (occupant, seat, pulse CSV) are relative to the scenario file
/// itself, so it runs the same from any folder; built-in and population names are names, not paths.
fn relative_to_scenario(spec: &mut ScenarioSpec, scenario: &Path) {
    let Some(dir) = scenario.parent().filter(|d| !d.as_os_str().is_empty()) else { return };
    let resolve = |name: &mut String| {
        if Path::new(name.as_str()).is_relative() {
            *name = dir.join(name.as_str()).display().to_string();
        }
    };
    let is_name = |n: &str| BUILTIN_OCCUPANTS.contains(&n) || crate::population::parse_name(n).is_some();
    if !is_name(&spec.occupant) {
        resolve(&mut spec.occupant);
    }
    if !BUILTIN_SEATS.contains(&spec.seat.as_str()) {
        resolve(&mut spec.seat);
    }
    if let PulseChoice::Csv(path) = &mut spec.pulse {
        resolve(path);
    }
    if let Some(p) = spec.posture.as_mut().filter(|p| !BUILTIN_POSTURES.contains(&p.as_str())) {
        resolve(p);
    }
}

/// What to run: a scenario file, an ATB deck, or the flags alone (`simulate`, `compare`; `sweep`
/// takes the scenario file and the flags).
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// Scenario file (RON); flags below override it.
    #[arg(long, conflicts_with = "atb")]
    pub scenario: Option<PathBuf>,
    /// Run an ATB deck (`.lin`) as ATB does: imported (its RON files go to `--out`/deck), from its
    /// cards G (no settle unless `--set settle_s=...`), to its card A.4 end time. Flags below override it.
    #[arg(long, conflicts_with_all = ["occupant", "seat", "pulse", "tower"])]
    pub atb: Option<PathBuf>,
    /// With `--atb`: a GEBOD body file (`.ain`) in place of the deck's occupant segments and joints.
    #[arg(long, requires = "atb")]
    pub body: Option<PathBuf>,
    /// Occupant, seat, pulse and run options.
    #[command(flatten)]
    pub base: ScenarioArgs,
}

/// `--fit-window` (`simulate --fit`, `compare`).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct FitWindowArg {
    /// Fit window: `END` or `0,END` \[s\] from the pulse start, or `all`; default: the pulse start to
    /// the thrust end + 20 ms.
    #[arg(long, value_name = "END|0,END|all")]
    pub fit_window: Option<String>,
}

impl FitWindowArg {
    /// The window given (`None`: the default, which depends on the scenario's pulse).
    pub fn parsed(&self) -> Result<Option<FitWindow>> {
        self.fit_window.as_deref().map(FitWindow::parse).transpose()
    }
}

impl RunArgs {
    /// The provenance of a run of `spec` made from these arguments: its input files (scenario, deck,
    /// body) with their hashes and every `--set`.
    pub fn provenance(&self, spec: &ScenarioSpec) -> Result<Provenance> {
        let mut files: Vec<(&str, &std::path::Path)> = Vec::new();
        for (role, p) in [("scenario", &self.scenario), ("atb_deck", &self.atb), ("atb_body", &self.body)] {
            if let Some(p) = p {
                files.push((role, p));
            }
        }
        Provenance::of(spec, &files, &self.base.overrides.set)
    }

    /// The scenario these arguments describe, and where it came from; with `--atb`, the deck's
    /// imported files are written into `out_dir`/deck (a run's staging folder, see [`crate::io::write::RunDir`]).
    pub fn spec_into(&self, out_dir: &std::path::Path) -> Result<(ScenarioSpec, String)> {
        let (mut spec, src) = match (&self.scenario, &self.atb) {
            (Some(p), _) => {
                let text = crate::io::input::read_text(p)?;
                let mut spec = parse_ron::<ScenarioSpec>(&p.display().to_string(), &text)?;
                relative_to_scenario(&mut spec, p);
                (spec, p.display().to_string())
            }
            (None, Some(deck)) => {
                let imported = import_deck(deck, self.body.as_deref())?;
                let written = imported.write(&out_dir.join("deck"), &deck.display().to_string())?;
                (imported.scenario(&written.occupant, &written.seat), user_path(&written.scenario))
            }
            (None, None) => {
                (ScenarioSpec::default_for(DEFAULT_OCCUPANT, DEFAULT_SEAT), "command line".to_string())
            }
        };
        self.base.apply(&mut spec)?;
        self.base.overrides.refuse_without_settle(&spec)?;
        Ok((spec, src))
    }
}
