//! The tower loop's data: Table 1 rows, their reconstructed pulses and Table 2's declared sets.

use serde::Serialize;

use crate::lumped::model::LumpedModel;
use crate::lumped::model::ModelKind;
use crate::paper::data::{table1, table2};
use crate::progress::Progress;
use crate::residual::effects::Effect;
use crate::residual::gates::GateConfig;
use crate::units::INCH;
use crate::{Error, Result};

/// Feature names (JSON vocabulary), SI: times \[s\], C.G. displacements \[m\] (negative toward the pan).
pub const FEATURES: [&str; 4] = ["t_first_s", "d_first_m", "t_second_s", "d_second_m"];

/// Printed resolution of Table 1 per feature (1 ms, 0.01 in).
pub(super) const RESOLUTION: [f64; 4] = [1e-3, 0.01 * INCH, 1e-3, 0.01 * INCH];

/// Options of the tower loop.
#[derive(Debug, Clone, Serialize)]
pub struct TowerOptions {
    /// Simulation sample rate \[Hz\].
    pub rate_hz: f64,
    /// Simulated record length after the trigger \[s\].
    pub t_end_s: f64,
    /// Table 2 group (`145lb` or `212lb`) of the rows Table 2 does not name.
    pub unknown_group: String,
    /// Gate settings.
    pub gates: GateConfig,
    /// At most this many accepted effects.
    pub k_max: usize,
    /// Candidate library.
    pub library: Vec<Effect>,
    /// Declared model: Table 2's bilinear (default) or linear set of the row's group.
    #[serde(skip_serializing_if = "is_bilinear")]
    pub baseline: ModelKind,
    /// Where the loop's progress goes (stderr only; not part of the options a report records).
    #[serde(skip)]
    pub progress: Progress,
}

pub(super) fn is_bilinear(k: &ModelKind) -> bool {
    *k == ModelKind::Bilinear
}

impl Default for TowerOptions {
    fn default() -> Self {
        // BIC margin 10 here (the curve loop uses 0): 36 features whose noise scales are estimated from
        // the same 9 rows, so the chi2 scale itself is uncertain by tens of per cent
        TowerOptions {
            rate_hz: 2000.0,
            t_end_s: 0.4,
            unknown_group: "145lb".into(),
            gates: GateConfig { bic_margin: 10.0, ..GateConfig::default() },
            k_max: 3,
            library: Effect::library(ModelKind::Bilinear),
            baseline: ModelKind::Bilinear,
            progress: Progress::none(),
        }
    }
}

/// One Table 1 row prepared for the loop.
#[derive(Debug, Clone)]
pub struct TowerRow {
    /// Test number.
    pub test: String,
    /// Table 2 group whose parameters are the declared model.
    pub group: String,
    /// Declared model (Table 2 bilinear set of the group).
    pub model: LumpedModel,
    /// Times \[s\] from the trigger.
    pub t: Vec<f64>,
    /// Reconstructed seat acceleration [m/s^2], positive up.
    pub a: Vec<f64>,
    /// Table 1 features (order of [`FEATURES`]).
    pub obs: [f64; 4],
}

/// Build the rows: Table 1, the reconstructed pulses, and the Table 2 bilinear sets.
pub fn rows(o: &TowerOptions) -> Result<Vec<TowerRow>> {
    rows_with_onset(o, crate::paper::pulse::ONSET_G_PER_S)
}

/// [`rows`] with the pulses' catapult onset rate `onset_g_per_s` [g/s].
pub fn rows_with_onset(o: &TowerOptions, onset_g_per_s: f64) -> Result<Vec<TowerRow>> {
    if !(o.rate_hz >= 500.0) || !(o.t_end_s > 0.2) {
        return Err(Error::invalid(
            "tower-loop",
            "--rate-hz / record",
            format!("need rate >= 500 Hz and a record > 0.2 s, got {} Hz, {} s", o.rate_hz, o.t_end_s),
        ));
    }
    let sets = table2()?;
    let group_model = |g: &str| -> Result<LumpedModel> {
        let id = format!("tower-{g}");
        sets.iter()
            .find(|c| c.id == id)
            .map(|c| if o.baseline == ModelKind::Linear { c.linear } else { c.bilinear })
            .ok_or_else(|| {
                Error::invalid(
                    "tower-loop",
                    "--unknown-group",
                    format!("no Table 2 tower set `{g}` (use 145lb or 212lb)"),
                )
            })
    };
    table1()?
        .iter()
        .map(|r| {
            let group = if r.group.is_empty() { o.unknown_group.clone() } else { r.group.clone() };
            let (t, a) = r
                .stats
                .pulse_with_onset(&format!("Table 1 test {}", r.test), onset_g_per_s)?
                .sample(1.0 / o.rate_hz, o.t_end_s);
            Ok(TowerRow {
                test: r.test.clone(),
                model: group_model(&group)?,
                group,
                t,
                a,
                obs: [r.t_first_s, r.d_first_m, r.t_second_s, r.d_second_m],
            })
        })
        .collect()
}
