//! A run's result: the recorded samples with the scenario, settle report, derived channels and the
//! summary ([`Simulation`], made by [`crate::outputs::simulate`]).

use nalgebra::Vector3;
use serde::Serialize;

use crate::engine::record::Record;
use crate::outputs::injury::Injury;
use crate::outputs::loadcell::LoadCell;
use crate::scenario::build::Scenario;
use crate::scenario::provenance::Provenance;
use crate::scenario::settle::SettleReport;

/// Everything a run produces.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The scenario as run (settled posture).
    pub scenario: Scenario,
    /// The settle's outcome.
    pub settle: SettleReport,
    /// The pulse-run record (t = 0 is the pulse start).
    pub record: Record,
    /// Occupant C.G. displacement along the rail axis from t = 0 \[m\] (CSV contract: negative toward the pan).
    pub cg_disp_m: Vec<f64>,
    /// Seat acceleration along the rail axis [m/s^2] at the record's samples.
    pub seat_accel_mps2: Vec<f64>,
    /// Seat + occupant C.G., seat frame \[m\] (seat C.G. at the seat-frame origin).
    pub system_cg_m: Vec<Vector3<f64>>,
    /// Lumbar load cell (P joint, child CT), raw.
    pub lumbar: LoadCell,
    /// Upper-neck load cell (HP joint, child H: head on neck), raw.
    pub neck: LoadCell,
    /// Head C.G. accelerometer reading, raw: specific force `a - g` in head axes [m/s^2].
    pub head_accel_mps2: Vec<Vector3<f64>>,
    /// `lumbar` filtered to SAE J211 CFC 600.
    pub lumbar_cfc: LoadCell,
    /// `neck` filtered to SAE J211 CFC 600.
    pub neck_cfc: LoadCell,
    /// `head_accel_mps2` filtered to SAE J211 CFC 1000 [m/s^2].
    pub head_accel_cfc_mps2: Vec<Vector3<f64>>,
    /// The summary.
    pub summary: Summary,
}

/// The run summary (`summary.json`).
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Occupant name.
    pub occupant: String,
    /// Seat name.
    pub seat: String,
    /// Segments in the ATB configuration (occupant + seat).
    pub segments: usize,
    /// Joints in the ATB configuration (occupant + the seat's NULL joint).
    pub joints: usize,
    /// Occupant mass \[kg\].
    pub occupant_mass_kg: f64,
    /// Time step \[s\].
    pub dt_s: f64,
    /// Sample interval of the record and of every output channel \[s\] (time step x recording stride).
    pub sample_interval_s: f64,
    /// Joint method.
    pub method: String,
    /// Largest C.G. displacement toward the pan along the rail (= -min cg_disp) \[m\].
    pub peak_cg_compression_m: f64,
    /// Its time \[s\].
    pub time_of_peak_s: f64,
    /// Injury measures (each from its SAE J211-filtered channel).
    pub injury: Injury,
    /// Peak belt tensions, by belt (raw).
    pub peak_belt_tension: Vec<BeltPeaks>,
    /// The settle: whether the occupant reached rest, by what criterion, the values and the time.
    pub settle: SettleReport,
    /// The occupant's loads at the pulse start, after the settle (see
    /// [`crate::outputs::start_state`]).
    pub start: crate::outputs::start_state::StartState,
    /// Pulse-run steps.
    pub steps: usize,
    /// Wall time of the settle \[s\].
    pub settle_wall_s: f64,
    /// Wall time of the pulse run \[s\].
    pub pulse_wall_s: f64,
    /// Modelling simplifications that apply, and warnings.
    pub notes: Vec<String>,
    /// Where the run came from: egress version, input files with SHA-256, `--set` values, pulse
    /// source (set by the command that ran it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub provenance: Option<Provenance>,
}

/// Peak tensions of one belt over the run \[N\] (each the largest value of its own time history).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeltPeaks {
    /// Belt name.
    pub belt: String,
    /// Peak of the largest span tension.
    pub max_span_n: f64,
    /// Peak tension of the first span (ATB's "end 1", at the belt's first point).
    pub end1_n: f64,
    /// Peak tension of the last span (ATB's "end 2").
    pub end2_n: f64,
}
