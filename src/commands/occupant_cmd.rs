//! `egress occupant`: a GEBOD-method 15-segment occupant file from sex and size.

use std::path::PathBuf;

use crate::io::write::write_atomic;
use crate::population::generate::to_ron;
use crate::population::{generate, Anthropometry, Sex};
use crate::{Error, Result};

/// Arguments of `egress occupant`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  egress occupant --sex female --percentile 5 --out occupants/population/female-5.ron\n  egress occupant --sex male --weight-lb 245 --stature-in 73.6 --out big.ron\n\nPercentiles are ANSUR II (2012) stature and weight percentiles of the sex, each on its own.\nSizes outside GEBOD's input range (female 85-200 lb, 56.93-72.05 in; male 118-264 lb, 62.17-77.64 in) exit 2.\n`simulate --occupant` takes the same as names: female-5, male-95, male:245lb:73.6in, female:47kg:152cm."
)]
pub struct OccupantArgs {
    /// female or male.
    #[arg(long)]
    pub sex: String,
    /// ANSUR II percentile (1-99) of stature and of weight.
    #[arg(long, conflicts_with_all = ["weight_lb", "stature_in"])]
    pub percentile: Option<f64>,
    /// Body weight \[lb\] (with --stature-in).
    #[arg(long, requires = "stature_in")]
    pub weight_lb: Option<f64>,
    /// Standing height \[in\] (with --weight-lb).
    #[arg(long, requires = "weight_lb")]
    pub stature_in: Option<f64>,
    /// Output occupant RON file.
    #[arg(long)]
    pub out: PathBuf,
}

/// Run the command.
pub fn run(a: &OccupantArgs) -> Result<()> {
    let sex = Sex::parse("--sex", &a.sex)?;
    let subject = match (a.percentile, a.weight_lb, a.stature_in) {
        (Some(p), _, _) => Anthropometry::percentile(sex, p, "--percentile")?,
        (None, Some(w), Some(s)) => Anthropometry::new(sex, w, s, "given", "--weight-lb/--stature-in")?,
        _ => {
            return Err(Error::input(
                "egress occupant",
                "give --percentile P, or --weight-lb W and --stature-in S",
            ))
        }
    };
    let spec = generate(&subject)?;
    crate::model::validate::occupant(&a.out.display().to_string(), &spec)?;
    write_atomic(&a.out, to_ron(&subject, &spec)?.as_bytes())?;
    let total: f64 = spec.segments.iter().filter_map(|s| s.weight_lb).sum();
    println!(
        "occupant {}: {} segments, {:.2} lb; wrote {}",
        subject.label(),
        spec.segments.len(),
        total,
        a.out.display()
    );
    Ok(())
}
