//! What a fit reports: parameters in SI and in the paper's units, standard errors and 95 % intervals
//! from the Jacobian at the solution, error measures, per-test errors, and the fitted curves.

use serde::Serialize;
use std::collections::BTreeMap;

use crate::lumped::model::ModelKind;
use crate::lumped::model::{DampingMode, LumpedModel};

/// One estimated parameter.
#[derive(Debug, Clone, Serialize)]
pub struct Estimate {
    /// Parameter name with its SI unit, e.g. `k1_N_per_m`.
    pub name: String,
    /// Estimate in SI.
    pub value: f64,
    /// Standard error in SI (from `s^2 (J^T J)^-1`; infinite when not identifiable).
    pub std_error: f64,
    /// 95 % confidence interval in SI (Student t with N - p degrees of freedom).
    pub ci95: [f64; 2],
    /// Name in the paper's units, e.g. `k1_lb_per_in`.
    pub paper_name: String,
    /// Estimate in the paper's units.
    pub paper_value: f64,
    /// 95 % interval in the paper's units.
    pub paper_ci95: [f64; 2],
    /// True when the estimate sits on a bound of the search box (its interval is then not reliable).
    pub at_bound: bool,
}

/// Error measures of one test.
#[derive(Debug, Clone, Serialize)]
pub struct TestError {
    /// Test name.
    pub name: String,
    /// Number of samples fitted.
    pub n_samples: usize,
    /// RMS of (model - data) \[m\].
    pub rms_error_m: f64,
    /// Largest |model - data| \[m\].
    pub peak_error_m: f64,
    /// Largest measured compression \[m\] (= -min cg_disp).
    pub max_compression_m: f64,
}

/// The full fit report (`egress fit --json` prints this).
#[derive(Debug, Clone, Serialize)]
pub struct FitReport {
    /// `linear` or `bilinear`.
    pub model: ModelKind,
    /// Damping interpretation used.
    pub damping: String,
    /// Occupant mass \[kg\].
    pub mass_kg: f64,
    /// Occupant weight \[lbf\].
    pub weight_lb: f64,
    /// Parameter values in SI keyed by name (`k_N_per_m` or `k1_N_per_m`, `k2_N_per_m`, `dbot_m`;
    /// `damping_ratio`).
    pub params: BTreeMap<String, f64>,
    /// Parameter values in the paper's units (lb/in, in).
    pub params_paper_units: BTreeMap<String, f64>,
    /// Every parameter with its uncertainty.
    pub estimates: Vec<Estimate>,
    /// RMS error over all samples of all tests \[m\].
    pub rms_error_m: f64,
    /// Largest |error| over all tests \[m\].
    pub peak_error_m: f64,
    /// Coefficient of determination over all samples, `1 - SSE/SST`.
    pub r_squared: f64,
    /// Residual standard deviation `sqrt(SSE/(N - p))` \[m\].
    pub residual_sd_m: f64,
    /// Total samples fitted.
    pub n_samples: usize,
    /// Free parameters.
    pub n_params: usize,
    /// Per-test errors.
    pub tests: Vec<TestError>,
    /// Solver iterations of the final refinement.
    pub iterations: usize,
    /// Whether the final refinement met its tolerance.
    pub converged: bool,
    /// Bottoming-distance profile (bilinear only): `(dbot_m, sse_m2)` per grid point.
    pub dbot_profile: Vec<(f64, f64)>,
    /// Whether the data determine every parameter: false when the normal matrix is singular, when a
    /// parameter's 95 % interval is wider than its whole search range (no information), or when the
    /// bilinear bottoming distance sits at the largest compression (k2 never acts). `egress fit` exits
    /// 1 on a fit that is not identifiable.
    pub identifiable: bool,
    /// Why the fit is not identifiable (empty when it is).
    pub identifiability: String,
    /// Warnings a user should read (parameters at bounds, unidentifiable k2, ...).
    pub notes: Vec<String>,
    /// The fitted model (not serialized; use `params`).
    #[serde(skip)]
    pub fitted: LumpedModel,
    /// Fitted curves per test \[m\] (not serialized; written as CSV by the CLI).
    #[serde(skip)]
    pub curves: Vec<Vec<f64>>,
}

impl FitReport {
    /// Damping mode of the fitted model.
    pub fn damping_mode(&self) -> DampingMode {
        self.fitted.damping
    }
}
