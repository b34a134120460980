//! The seat's prescribed motion as a seat file gives it: an ATB table (card C) or a parametric
//! catapult + rocket pulse.

use serde::{Deserialize, Serialize};

/// Prescribed seat motion: a table (ATB card C) or a parametric catapult + rocket pulse. One enum for
/// both stages: the seat file's [`PulseSpec`] (the file's units) and the model's
/// `Pulse<TablePulse, ParametricPulse>` ([`crate::model::pulse`], SI, validated). The Table 1 tower
/// reconstruction ([`crate::paper::pulse`]) is one way to make one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Pulse<T, P> {
    /// A table (ATB card C).
    Table(T),
    /// A parametric catapult + rocket pulse.
    Parametric(P),
}

/// Prescribed seat motion as a seat file writes it.
pub type PulseSpec = Pulse<TablePulseSpec, ParametricPulseSpec>;

/// A tabulated seat motion (ATB card C.5 rows).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TablePulseSpec {
    /// Rows `(t [s], linear deceleration x, y, z [g], angular acceleration x, y, z [deg/s^2])`; ATB vehicle
    /// deceleration sign: a positive linear value is an acceleration of the seat along the negative seat axis.
    pub rows_s_g_deg_s2: Vec<[f64; 7]>,
    /// Frame of the linear columns (ATB card C.2.a motion-reference flag): `Inertial` (0, the ground
    /// axes; ATB's default) or `Vehicle` (1, the seat's own moving axes).
    #[serde(default)]
    pub motion_reference: MotionReferenceSpec,
    /// How the rows are interpolated in time: `Linear` (ATB's vehicle options 3 and 4; the default)
    /// or `QuadraticPairs` (option 2).
    #[serde(default)]
    pub interpolation: TableInterpolationSpec,
}

/// Interpolation of a seat table between its rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum TableInterpolationSpec {
    /// Linear between rows (ATB's VEHPOS, vehicle options 3 and 4).
    #[default]
    Linear,
    /// ATB's VEHPOS for vehicle option 2 (consistent with its Simpson integration of the table): the
    /// parabola through rows `2k`, `2k + 1`, `2k + 2` (from 0) over the pair of intervals between
    /// them. The rows must be equally spaced in time and odd in number.
    QuadraticPairs,
}

/// ATB card C.2.a motion-reference flag: the frame of a vehicle table's linear columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum MotionReferenceSpec {
    /// Flag 0: the ground frame's axes (ATB's inertial frame).
    #[default]
    Inertial,
    /// Flag 1: the vehicle's own moving axes.
    Vehicle,
}

/// Parametric catapult + rocket acceleration along the tower (up in the ground frame), as data:
/// zero before `start_s`; linear rise to `peak_g` over `onset_s`; held `peak_hold_s`; linear fall to `sustain_g`
/// over `transition_s`; held until `thrust_end_s`; linear fall to zero over `tail_s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParametricPulseSpec {
    /// Ignition \[s\].
    pub start_s: f64,
    /// Rise time to the peak \[s\].
    pub onset_s: f64,
    /// Peak acceleration \[g\].
    pub peak_g: f64,
    /// Time held at the peak \[s\].
    pub peak_hold_s: f64,
    /// Fall time from the peak to the sustain level \[s\].
    pub transition_s: f64,
    /// Sustained (rocket) acceleration \[g\].
    pub sustain_g: f64,
    /// End of thrust \[s\].
    pub thrust_end_s: f64,
    /// Fall time to zero after thrust end \[s\].
    pub tail_s: f64,
}
