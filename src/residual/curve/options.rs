//! Options of the curve loop.

use crate::lumped::model::DampingMode;
use crate::lumped::model::ModelKind;
use crate::progress::Progress;
use crate::residual::curve::campaign::SeatKernel;
use crate::residual::effects::Effect;
use crate::residual::gates::GateConfig;

/// Loop options.
#[derive(Debug, Clone)]
pub struct LoopOptions {
    /// Declared model.
    pub kind: ModelKind,
    /// Bilinear damping interpretation.
    pub damping: DampingMode,
    /// GLS grid points per test.
    pub grid_points: usize,
    /// Early fraction of each record (held-out gate).
    pub split: f64,
    /// Most effects accepted.
    pub k_max: usize,
    /// Candidates.
    pub library: Vec<Effect>,
    /// Gate settings.
    pub gates: GateConfig,
    /// Most held-out evaluations per round.
    pub max_heldout: usize,
    /// Noise override when a record has no pre-trigger window: per-channel accelerometer noise
    /// [m/s^2] (None: estimated from the record's high-frequency part, `NoiseParams::from_record`).
    pub assumed_sigma_mps2: Option<f64>,
    /// Seat-noise kernel of the noise model.
    pub seat_kernel: SeatKernel,
    /// Noise kernels with the exact per-sample weights of the reduction's double trapezoid integration
    /// (false: midpoint quadrature of the continuous kernels on the half grid spacing).
    pub discrete_kernels: bool,
    /// Where the loop's progress goes (stderr only; nothing the loop returns depends on it).
    pub progress: Progress,
}

impl Default for LoopOptions {
    fn default() -> Self {
        LoopOptions {
            kind: ModelKind::Bilinear,
            damping: DampingMode::RatioEachPhase,
            grid_points: 200,
            split: 0.5,
            k_max: 3,
            library: Effect::ALL.to_vec(),
            gates: GateConfig::default(),
            max_heldout: 4,
            assumed_sigma_mps2: None,
            seat_kernel: SeatKernel::Trajectory,
            discrete_kernels: false,
            progress: Progress::none(),
        }
    }
}
