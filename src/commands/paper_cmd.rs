//! `egress paper`: reproduce the seed paper (Table 1 against the bilinear model with Table 2 dummy
//! parameters; human vs dummy parameter sets).

use std::path::PathBuf;

use crate::studies::reproduce::run as reproduce;
use crate::units::INCH;
use crate::Result;

/// Arguments of `egress paper`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  egress paper --out validation/paper/results")]
pub struct PaperArgs {
    /// Output folder (tables, JSON, curves, plots).
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    /// Do not write the per-test model curves (CSV contract files under `curves/`).
    #[arg(long)]
    pub no_curves: bool,
}

/// Run the command.
pub fn run(a: &PaperArgs) -> Result<()> {
    let out = crate::io::write::RunDir::begin(&a.out)?;
    let rep = reproduce(Some(out.path()), !a.no_curves)?;
    out.commit()?;
    println!(
        "Seed paper reproduction: Table 1 tower tests vs the bilinear model with Table 2 dummy parameters"
    );
    println!(
        "{:<6} {:<12} {:>4} | {:>7} {:>7} {:>7} {:>7} | {:>7} {:>7} {:>7} {:>7}",
        "test",
        "params",
        "T2",
        "t1 tab",
        "t1 mod",
        "d1 tab",
        "d1 mod",
        "t2 tab",
        "t2 mod",
        "d2 tab",
        "d2 mod"
    );
    let f = |v: Option<f64>, s: f64| v.map_or("-".to_string(), |x| format!("{:.3}", x / s));
    for r in &rep.rows {
        println!(
            "{:<6} {:<12} {:>4} | {:>7.3} {:>7} {:>7.2} {:>7} | {:>7.3} {:>7} {:>7.2} {:>7}",
            r.test,
            r.params,
            if r.matched { "yes" } else { "" },
            r.table.t_first_s,
            f(r.model_first.map(|x| x.t_s), 1.0),
            r.table.d_first_m / INCH,
            f(r.model_first.map(|x| x.d_m), INCH),
            r.table.t_second_s,
            f(r.model_second.map(|x| x.t_s), 1.0),
            r.table.d_second_m / INCH,
            f(r.model_second.map(|x| x.d_m), INCH),
        );
    }
    let s = &rep.summary;
    println!(
        "matched rows ({}): mean |err| t1 {:.4} s, d1 {:.3} in, t2 {:.4} s, d2 {:.3} in",
        s.matched_rows,
        s.mean_abs_err_t_first_s,
        s.mean_abs_err_d_first_m / INCH,
        s.mean_abs_err_t_second_s,
        s.mean_abs_err_d_second_m / INCH
    );
    println!(
        "thrust end vs second-turn time correlation: model {:.2}, Table 1 {:.2}",
        s.corr_thrust_end_vs_model_second_turn, s.corr_thrust_end_vs_table_second_turn
    );
    println!(
        "\nTable 2 sets on the 5843 pulse: {:<12} {:>6} {:>12} {:>10} {:>10}",
        "case", "human", "peak [in]", "lin-vs-bil", "overshoot"
    );
    for c in &rep.shapes {
        println!(
            "                               {:<12} {:>6} {:>12.2} {:>10.3} {:>10.3}",
            c.case,
            c.human,
            c.peak_compression_m / INCH,
            c.linear_vs_bilinear,
            c.rebound_overshoot
        );
    }
    println!("\nwrote {}", a.out.display());
    Ok(())
}
