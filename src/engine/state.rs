//! The mutable state of one run between and within steps (everything rapier does not hold).

use nalgebra::{Matrix3, Unit, Vector3};

use crate::engine::world::BodyKinematics;
use crate::forces::belt::{BeltState, BeltTensions};
use crate::forces::contact::ContactState;
use crate::model::assembly::Assembly;
use crate::model::seat_motion::SeatState;

/// Mutable per-run state. Force accumulators and per-step outputs are cleared at the start of each
/// step by the stages that own them.
#[derive(Debug, Clone)]
pub struct State {
    /// Current time \[s\] (negative during the settle phase, 0 at the pulse start).
    pub t: f64,
    /// Seat state at `t`, engine frame.
    pub seat: SeatState,
    /// Body poses and velocities at `t`, engine frame.
    pub bodies: Vec<BodyKinematics>,
    /// World-frame inverse inertia tensor of each body at `t` about its C.G. [1/(kg m^2)] (set by
    /// the body-state stage; the implicit joint damping uses it).
    pub inv_inertia: Vec<Matrix3<f64>>,
    /// Force accumulated on each body this step, through its C.G., engine frame \[N\].
    pub force: Vec<Vector3<f64>>,
    /// Torque accumulated on each body this step, about its C.G., engine frame [N m].
    pub torque: Vec<Vector3<f64>>,
    /// Loading history of each plane contact.
    pub plane_contacts: Vec<ContactState>,
    /// Loading history and last contact normal (warm start, engine frame) of each ellipsoid contact.
    pub ellipsoid_contacts: Vec<(ContactState, Option<Unit<Vector3<f64>>>)>,
    /// Each belt's span reference lengths, span loading histories and last span tensions.
    pub belts: Vec<BeltState>,
    /// This step: total force of each seat plane on the occupant, engine frame \[N\].
    pub plane_force: Vec<Vector3<f64>>,
    /// This step: each belt's end-span and largest span tensions \[N\].
    pub belt_tension: Vec<BeltTensions>,
    /// This step: resistance torque on the child of each joint, engine-frame axes [N m].
    pub joint_torque: Vec<Vector3<f64>>,
    /// Wind force on the body of each wind allocation, engine frame \[N\] (held between
    /// wind updates).
    pub wind_force: Vec<Vector3<f64>>,
    /// Wind moment about the body's C.G. of each wind allocation, engine frame [N m].
    pub wind_moment: Vec<Vector3<f64>>,
    /// Scratch: each wind law's pressure this step, engine frame \[Pa\].
    pub wind_pressure: Vec<Vector3<f64>>,
    /// Scratch: the blocking ellipsoids of one wind allocation, engine frame.
    pub wind_blockers: Vec<crate::forces::ellipsoid::PosedEllipsoid>,
    /// Each wind allocation's grid geometry at its last refresh (grid method with a refresh
    /// tolerance; `None` before the first, [`crate::forces::wind_refresh`]).
    pub wind_held: Vec<Option<crate::forces::wind_refresh::HeldGrid>>,
    /// This step: elastic energy stored in contacts, belts and joint springs \[J\].
    pub elastic_energy: f64,
    /// Scratch per belt: point positions, engine frame \[m\].
    pub belt_points: Vec<Vec<Vector3<f64>>>,
    /// Scratch per belt: forces at the points, engine frame \[N\].
    pub belt_forces: Vec<Vec<Vector3<f64>>>,
    /// Scratch per belt: rate of change of each span's length [m/s].
    pub belt_length_rates: Vec<Vec<f64>>,
    /// Scratch per belt: outward surface normal at each point on an ellipsoid, engine frame.
    pub belt_normals: Vec<Vec<Option<Vector3<f64>>>>,
}

impl State {
    /// Fresh state for `assembly` (nothing loaded), at time `t` \[s\].
    pub fn new(assembly: &Assembly, t: f64, seat: SeatState, bodies: Vec<BodyKinematics>) -> Self {
        let d = assembly.desc();
        let n = d.bodies.len();
        Self {
            t,
            seat,
            bodies,
            inv_inertia: vec![Matrix3::zeros(); n],
            force: vec![Vector3::zeros(); n],
            torque: vec![Vector3::zeros(); n],
            plane_contacts: vec![ContactState::default(); d.plane_contacts.len()],
            ellipsoid_contacts: vec![(ContactState::default(), None); d.ellipsoid_contacts.len()],
            belts: d.belts.iter().map(|b| b.belt.initial_state()).collect(),
            plane_force: vec![Vector3::zeros(); d.seat.planes.len()],
            belt_tension: vec![BeltTensions::default(); d.belts.len()],
            joint_torque: vec![Vector3::zeros(); d.joints.len()],
            wind_force: vec![Vector3::zeros(); d.wind.len()],
            wind_moment: vec![Vector3::zeros(); d.wind.len()],
            wind_pressure: Vec::with_capacity(d.wind_pressures.len()),
            wind_blockers: Vec::with_capacity(crate::forces::wind::MAX_BLOCKERS),
            wind_held: vec![None; d.wind.len()],
            elastic_energy: 0.0,
            belt_points: d.belts.iter().map(|b| vec![Vector3::zeros(); b.points.len()]).collect(),
            belt_forces: d.belts.iter().map(|b| vec![Vector3::zeros(); b.points.len()]).collect(),
            belt_length_rates: d.belts.iter().map(|b| vec![0.0; b.points.len().saturating_sub(1)]).collect(),
            belt_normals: d.belts.iter().map(|b| vec![None; b.points.len()]).collect(),
        }
    }

    /// Add force `f` \[N\] acting at point `x` \[m\] on body `b` (both in the engine frame).
    #[inline]
    pub fn add_force_at(&mut self, b: usize, f: &Vector3<f64>, x: &Vector3<f64>) {
        self.force[b] += f;
        self.torque[b] += (x - self.bodies[b].position).cross(f);
    }
}
