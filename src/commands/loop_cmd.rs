//! `egress loop`: residual -> missing effect -> augmented model -> error before and after.

use std::path::PathBuf;

use crate::io::testdata::read_csv;
use crate::lumped::model::DampingMode;
use crate::lumped::model::ModelKind;
use crate::progress::Progress;
use crate::residual::curve::options::LoopOptions;
use crate::residual::curve::report::{plot_residuals, table};
use crate::residual::curve::{prepare, run_loop};
use crate::residual::effects::Effect;
use crate::residual::synth::check_flag;
use crate::units::LB_MASS;
use crate::{Error, Result};

/// Arguments of `egress loop`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example:\n  egress loop campaign/test*.csv --weight-lb 145 --json --out results/loop\n\nThe files are the tests of one campaign (raw accelerometer pair, with or without a pre-trigger window,\nor digitized cg_disp curves; without a pre-trigger window the noise is estimated from the record). Effects: accel_bias bias_drift time_offset gain_error stiffening\nhysteresis quadratic_damping coulomb_friction viscoelastic second_mode separation belt_slack."
)]
pub struct LoopArgs {
    /// Test CSV files of one campaign (CSV contract).
    #[arg(required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// Occupant weight \[lbf\].
    #[arg(long, conflicts_with = "mass_kg", allow_hyphen_values = true)]
    pub weight_lb: Option<f64>,
    /// Occupant mass \[kg\].
    #[arg(long, allow_hyphen_values = true)]
    pub mass_kg: Option<f64>,
    /// Declared baseline model: `bilinear` (default) or `linear`.
    #[arg(long, default_value = "bilinear")]
    pub baseline: String,
    /// Bilinear damping: `ratio-each-phase` (default) or `one-coefficient` (bilinear baseline only).
    #[arg(long)]
    pub damping: Option<String>,
    /// Candidate effects (comma separated; default: the whole library).
    #[arg(long, value_delimiter = ',')]
    pub effects: Vec<String>,
    /// Most effects accepted.
    #[arg(long, default_value_t = 3)]
    pub k_max: usize,
    /// GLS grid points per test.
    #[arg(long, default_value_t = 200)]
    pub grid_points: usize,
    /// Accelerometer noise per channel [m/s^2] for records without a pre-trigger window (overrides
    /// the estimate from the record's high-frequency part).
    #[arg(long, allow_hyphen_values = true)]
    pub sigma_accel: Option<f64>,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Folder for `loop.json` and `residuals.png`.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Run `egress loop`.
pub fn run(args: &LoopArgs) -> Result<()> {
    let mass = match (args.weight_lb, args.mass_kg) {
        (Some(w), None) => w * LB_MASS,
        (None, Some(m)) => m,
        _ => {
            return Err(Error::input(
                "--weight-lb",
                "give the occupant weight (--weight-lb) or mass (--mass-kg)",
            ))
        }
    };
    if !(mass.is_finite() && mass > 0.0) {
        return Err(Error::invalid(
            "command line",
            "--weight-lb/--mass-kg",
            format!("must be > 0, got {mass} kg"),
        ));
    }
    let kind = match args.baseline.as_str() {
        "bilinear" => ModelKind::Bilinear,
        "linear" => ModelKind::Linear,
        o => {
            return Err(Error::invalid(
                "command line",
                "--baseline",
                format!("`{o}`: expected `bilinear` or `linear`"),
            ))
        }
    };
    if args.damping.is_some() && kind == ModelKind::Linear {
        return Err(Error::input(
            "--damping",
            "applies to the bilinear baseline's two phases, not to --baseline linear",
        ));
    }
    let damping = match args.damping.as_deref().unwrap_or("ratio-each-phase") {
        "ratio-each-phase" => DampingMode::RatioEachPhase,
        "one-coefficient" => DampingMode::OneCoefficient,
        o => {
            return Err(Error::invalid(
                "command line",
                "--damping",
                format!("`{o}`: expected `ratio-each-phase` or `one-coefficient`"),
            ))
        }
    };
    let library = if args.effects.is_empty() {
        Effect::ALL.to_vec()
    } else {
        args.effects
            .iter()
            .map(|n| {
                Effect::from_name(n).ok_or_else(|| {
                    Error::invalid("command line", "--effects", format!("unknown effect `{n}`"))
                })
            })
            .collect::<Result<Vec<_>>>()?
    };
    if let Some(i) = (1..library.len()).find(|&i| library[..i].contains(&library[i])) {
        return Err(Error::invalid(
            "command line",
            "--effects",
            format!("`{}` is given twice: each candidate effect is listed once", args.effects[i]),
        ));
    }
    crate::io::input::refuse_same_file_twice(&args.files)?;
    if let Some(dir) = &args.out {
        crate::io::write::check_output_dir(dir)?;
    }
    if let Some(s) = args.sigma_accel {
        check_flag("--sigma-accel", s, 0.0, true, 1e3)?;
    }
    if args.grid_points < 10 || args.grid_points > 5000 {
        return Err(Error::invalid(
            "command line",
            "--grid-points",
            format!("need 10 to 5000 grid points per test, got {}", args.grid_points),
        ));
    }
    let o = LoopOptions {
        kind,
        damping,
        grid_points: args.grid_points,
        k_max: args.k_max,
        library,
        assumed_sigma_mps2: args.sigma_accel,
        // on stderr: a bar on a terminal, plain lines otherwise
        progress: Progress::stderr("egress loop", 0),
        ..LoopOptions::default()
    };
    let records = args.files.iter().map(|f| read_csv(f)).collect::<Result<Vec<_>>>()?;
    // --sigma-accel replaces the noise estimate of records without a pre-trigger window only
    let has_pre = |r: &crate::io::testdata::TestRecord| {
        r.occupant_accel_mps2.is_some() && r.time_s.first().is_some_and(|&t| t < 0.0)
    };
    if args.sigma_accel.is_some() && records.iter().all(has_pre) {
        return Err(Error::input(
            "--sigma-accel",
            format!(
                "applies to records without a pre-trigger window, and every file given has one ({}): their noise comes from that window",
                args.files[0].display()
            ),
        ));
    }
    let tests = prepare(&records, &o)?;
    let report = run_loop(tests, mass, &o)?;
    o.progress.finish();
    if let Some(dir) = &args.out {
        let out = crate::io::write::RunDir::begin(dir)?;
        crate::io::write::write_json(&out.path().join("loop.json"), &report)?;
        plot_residuals(&report, &out.path().join("residuals.png"))?;
        out.commit()?;
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&report)
                .map_err(|e| Error::Numerical(format!("JSON encoding: {e}")))?
        );
    } else {
        print!("{}", table(&report));
    }
    Ok(())
}
