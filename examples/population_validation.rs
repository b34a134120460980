//! `validation/population/`: the population's lumped fits beside Table 2's human rows, and the GEBOD
//! regression checks. Run by `validation/population/run.sh`:
//! `cargo run --release --example population_validation -- validation/population`.
//!
//! Writes `fits.csv`, `fits.md`, `population.png` (C.G. displacement on each pulse; fitted stiffness
//! against weight beside Table 2), `gebod_check.csv` and `gebod_check.md` (the generator against GEBOD
//! bodies: the 50th male and female leave-one-out, and the male model built without the 50th male).

use std::fmt::Write as _;
use std::path::PathBuf;

use rayon::prelude::*;

use egress::io::write::write_atomic;
use egress::lumped::model::{Bottoming, Spring};
use egress::paper::data::{table1, table2};
use egress::plot::{draw, Chart, Line};
use egress::population::regression::{samples, Regression, Sample};
use egress::population::{parse_name, Sex};
use egress::spec::scenario::{PulseChoice, ScenarioSpec};
use egress::studies::validation::{fitted, FittedRun};
use egress::units::{INCH, LBF_PER_IN};

/// The population: name (as `simulate --occupant` takes it) and description.
const POPULATION: [(&str, &str); 5] = [
    ("female-5", "ANSUR II 5th percentile female"),
    ("male-50", "ANSUR II 50th percentile male"),
    ("male-95", "ANSUR II 95th percentile male"),
    ("female:103lb:60.0in", "103 lb female (seat range low end), 5th percentile stature"),
    ("male:245lb:73.6in", "245 lb male (seat range high end), 95th percentile stature"),
];

const SEGMENT_COUNT: [(&str, f64); 10] = [
    ("LT", 1.0),
    ("CT", 1.0),
    ("UT", 1.0),
    ("N", 1.0),
    ("H", 1.0),
    ("RUL", 2.0),
    ("RLL", 2.0),
    ("RF", 2.0),
    ("RUA", 2.0),
    ("RLA", 2.0),
];

/// Predicted segment weights of `s` by `reg`, scaled to the body weight, and the GEBOD ones.
fn weights(reg: &Regression, s: &Sample) -> Vec<(String, f64, f64)> {
    let p = reg.at(s.stature_in, s.weight_lb);
    let have: Vec<_> =
        SEGMENT_COUNT.iter().filter(|(n, _)| s.values.contains_key(&format!("seg:{n}"))).collect();
    let sum: f64 = SEGMENT_COUNT.iter().map(|(n, c)| c * p[&format!("seg:{n}")][0]).sum();
    have.iter()
        .map(|(n, _)| {
            (n.to_string(), p[&format!("seg:{n}")][0] * s.weight_lb / sum, s.values[&format!("seg:{n}")][0])
        })
        .collect()
}

/// Largest relative difference of fields `k` (a segment's moments 1..4 or semi-axes 4..7) over segments.
fn worst(reg: &Regression, s: &Sample, ks: std::ops::Range<usize>) -> f64 {
    let p = reg.at(s.stature_in, s.weight_lb);
    let mut w = 0.0f64;
    for (key, truth) in s.values.iter().filter(|(k, _)| k.starts_with("seg:")) {
        for k in ks.clone() {
            w = w.max(((p[key][k] - truth[k]) / truth[k]).abs());
        }
    }
    w
}

fn worst_joint(reg: &Regression, s: &Sample) -> f64 {
    let p = reg.at(s.stature_in, s.weight_lb);
    s.values
        .iter()
        .filter(|(k, _)| k.starts_with("joint:"))
        .flat_map(|(key, t)| (0..6).map(move |k| (key, k, t[k])))
        .map(|(key, k, t)| (p[key][k] - t).abs())
        .fold(0.0, f64::max)
}

fn gebod_check() -> egress::Result<(String, String)> {
    let all = samples()?;
    let of = |sx| all.iter().filter(|s| s.sex == sx).collect::<Vec<_>>();
    let (f, m) = (of(Sex::Female), of(Sex::Male));
    let female = Regression::fit(Sex::Female, &f)?;
    let find = |b: &str| all.iter().find(|s| s.body == b).expect("body");
    let (m50, m66) = (find("M50"), find("M2496"));
    let mut cases: Vec<(String, Regression, &Sample)> = Vec::new();
    cases.push((
        "male model (both male bodies) at the 50th male".into(),
        Regression::male(m66, Some(m50), &female)?,
        m50,
    ));
    cases.push((
        "male model from the 66 in 170 lb body alone + female gradient, at the 50th male".into(),
        Regression::male(m66, None, &female)?,
        m50,
    ));
    cases.push((
        "male model from the 50th alone + female gradient, at the 66 in 170 lb male".into(),
        Regression::male(m50, None, &female)?,
        m66,
    ));
    for (i, s) in f.iter().enumerate() {
        let rest: Vec<&Sample> = f.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, s)| *s).collect();
        cases.push((
            format!("female leave-one-out: {} ({} in, {} lb)", s.body, s.stature_in, s.weight_lb),
            Regression::fit(Sex::Female, &rest)?,
            s,
        ));
    }
    let _ = m;
    let mut csv = String::from("case,body,segment,predicted_weight_lb,gebod_weight_lb,difference_percent\n");
    let mut md = String::from("| case | worst segment weight | segment | worst principal moment | worst semi-axis | worst joint location [in] |\n|---|---|---|---|---|---|\n");
    for (label, reg, s) in &cases {
        let w = weights(reg, s);
        let mut wmax = (0.0f64, String::new());
        for (n, p, t) in &w {
            let d = (p - t) / t * 100.0;
            writeln!(csv, "\"{label}\",{},{n},{p:.4},{t:.4},{d:.2}", s.body).ok();
            if d.abs() > wmax.0.abs() {
                wmax = (d, n.clone());
            }
        }
        writeln!(
            md,
            "| {label} | {:+.2} % | {} | {:.1} % | {:.2} % | {:.3} |",
            wmax.0,
            wmax.1,
            worst(reg, s, 1..4) * 100.0,
            worst(reg, s, 4..7) * 100.0,
            worst_joint(reg, s)
        )
        .ok();
    }
    Ok((csv, md))
}

fn main() -> egress::Result<()> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "validation/population".into()));
    let (csv, md) = gebod_check()?;
    write_atomic(&out.join("gebod_check.csv"), csv.as_bytes())?;
    write_atomic(&out.join("gebod_check.md"), md.as_bytes())?;

    let test = table1()?.into_iter().find(|r| r.test == "5842").expect("Table 1 test 5842");
    let mut cases: Vec<(ScenarioSpec, String, usize)> = Vec::new();
    for (i, (name, _)) in POPULATION.iter().enumerate() {
        cases.push((ScenarioSpec::default_for(name, "aces2"), "ACES II deck pulse".into(), i));
        let mut s = ScenarioSpec::default_for(name, "tower");
        s.pulse = PulseChoice::Tower(test.stats);
        s.duration_s = 0.4;
        cases.push((s, "tower, Table 1 test 5842 pulse".into(), i));
    }
    // a case that fails is a row saying why, not the end of the table
    type Run = (FittedRun, Vec<f64>, Vec<f64>);
    let results: Vec<(String, usize, egress::Result<Run>)> =
        cases.par_iter().map(|(s, l, i)| (l.clone(), *i, fitted(s, l))).collect();
    let mut failures = String::new();
    let mut runs: Vec<(FittedRun, Vec<f64>, Vec<f64>, usize)> = Vec::new();
    for (label, i, r) in results {
        match r {
            Ok((f, t, d)) => runs.push((f, t, d, i)),
            Err(e) => {
                writeln!(failures, "| {} | {label} | failed: {e} |", POPULATION[i].0).ok();
            }
        }
    }

    let mut csv = String::from("occupant,description,pulse,weight[lb],stature[in],peak_cg_compression[in],fit_end[s],linear_k[lb/in],linear_c[-],linear_rms[in],k1[lb/in],k2[lb/in],dbot[in],bilinear_c[-],bilinear_rms[in],linear_identifiable,bilinear_identifiable,settle\n");
    let mut md = String::from("| occupant | pulse | weight [lb] | stature [in] | peak [in] | fit to [s] | linear k [lb/in] | linear c | RMS [in] | k1 [lb/in] | k2 [lb/in] | Dbot [in] | c | RMS [in] | settle |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (f, _, _, i) in &runs {
        let (name, desc) = POPULATION[*i];
        let a = parse_name(name).expect("population name")?;
        writeln!(
            csv,
            "{name},\"{desc}\",\"{}\",{:.2},{:.2},{:.3},{:.3},{:.0},{:.3},{:.3},{:.0},{:.0},{:.3},{:.3},{:.3},{},{},\"{}\"",
            f.pulse, f.weight_lb, a.stature_in, f.peak_in, f.fit_end_s, f.linear.0, f.linear.1, f.linear.2, f.bilinear.0, f.bilinear.1, f.bilinear.2, f.bilinear.3, f.bilinear.4, f.identifiable[0], f.identifiable[1], f.settle
        )
        .ok();
        writeln!(
            md,
            "| {name} | {} | {:.1} | {:.1} | {:.2} | {:.3} | {:.0}{} | {:.2} | {:.3} | {:.0}{} | {:.0} | {:.2} | {:.2} | {:.3} | {} |",
            f.pulse, f.weight_lb, a.stature_in, f.peak_in, f.fit_end_s, f.linear.0, f.mark(0), f.linear.1, f.linear.2, f.bilinear.0, f.mark(1), f.bilinear.1, f.bilinear.2, f.bilinear.3, f.bilinear.4, f.settle
        )
        .ok();
    }
    let mut paper_k = (Vec::new(), Vec::new());
    for c in table2()?.into_iter().filter(|c| c.human) {
        let w = c.linear.mass_kg / egress::units::LB_MASS;
        let k = match c.linear.spring {
            Spring { k1: k, bottoming: None } => k / LBF_PER_IN,
            _ => f64::NAN,
        };
        let (k1, k2, dbot) = match c.bilinear.spring {
            Spring { k1, bottoming: Some(Bottoming { k2, dbot }) } => {
                (k1 / LBF_PER_IN, k2 / LBF_PER_IN, dbot / INCH)
            }
            _ => (f64::NAN, f64::NAN, f64::NAN),
        };
        writeln!(csv, "paper Table 2 {},\"Calspan Simulator human\",\"-\",{w:.0},,,,{k:.0},{:.2},,{k1:.0},{k2:.0},{dbot:.2},{:.2},,,,", c.id, c.linear.damping_ratio, c.bilinear.damping_ratio).ok();
        writeln!(md, "| paper Table 2 {} | Calspan Simulator (human) | {w:.0} | - | - | - | {k:.0} | {:.2} | - | {k1:.0} | {k2:.0} | {dbot:.2} | {:.2} | - | - |", c.id, c.linear.damping_ratio, c.bilinear.damping_ratio).ok();
        paper_k.0.push(w);
        paper_k.1.push(k);
    }
    if !failures.is_empty() {
        md.push_str("\n| occupant | pulse | run |\n|---|---|---|\n");
        md.push_str(&failures);
    }
    write_atomic(&out.join("fits.csv"), csv.as_bytes())?;
    write_atomic(&out.join("fits.md"), md.as_bytes())?;

    let curves = |pulse: &str| -> Vec<Line> {
        runs.iter()
            .filter(|r| r.0.pulse == pulse)
            .map(|(_, t, d, i)| {
                Line::new(POPULATION[*i].0.to_string(), t.clone(), d.iter().map(|x| x / INCH).collect(), *i)
            })
            .collect()
    };
    let mut k_lines = Vec::new();
    // the deck-pulse fits stop at the fitter's stiffness bound (the whole run, separation included): not drawn
    for (j, pulse) in ["tower, Table 1 test 5842 pulse"].iter().enumerate() {
        let rs: Vec<_> = runs.iter().filter(|r| r.0.pulse == *pulse).collect();
        let mut l = Line::new(
            format!("population, {pulse}"),
            rs.iter().map(|r| r.0.weight_lb).collect(),
            rs.iter().map(|r| r.0.linear.0).collect(),
            j,
        );
        l.points = true;
        k_lines.push(l);
    }
    let mut p = Line::new("paper Table 2, Calspan Simulator humans", paper_k.0, paper_k.1, 3);
    p.points = true;
    k_lines.push(p);
    draw(
        &out.join("population.png"),
        &[
            Chart {
                title: "Population in the ACES II seat: C.G. displacement along the rail".into(),
                x_label: "t [s]".into(),
                y_label: "cg_disp [in]".into(),
                lines: curves("ACES II deck pulse"),
            },
            Chart {
                title: "Population on the tower pulse of Table 1 test 5842".into(),
                x_label: "t [s]".into(),
                y_label: "cg_disp [in]".into(),
                lines: curves("tower, Table 1 test 5842 pulse"),
            },
            Chart {
                title: "Fitted linear stiffness (tower pulse, fit to thrust end + 20 ms) against weight, beside Table 2".into(),
                x_label: "weight [lb]".into(),
                y_label: "linear k [lb/in]".into(),
                lines: k_lines,
            },
        ],
        1000,
        420,
    )?;
    println!("wrote {}", out.display());
    Ok(())
}
