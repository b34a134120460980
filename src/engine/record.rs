//! Recorded outputs of a run, one sample per recorded step, as columns.

use nalgebra::Vector3;

/// Time histories from t = 0 (pulse start) on. Every column has one entry per sample; nested
/// columns are indexed `[element][sample]`. Frames follow ATB (x forward, y right, z down): the
/// seat frame turns with the seat; the engine frame is the seat frame at t = 0 (see
/// [`crate::model::seat_motion`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Record {
    /// Body names, in assembly order.
    pub body_names: Vec<String>,
    /// Seat plane names, in assembly order.
    pub plane_names: Vec<String>,
    /// Belt names, in assembly order.
    pub belt_names: Vec<String>,
    /// Joint names, in assembly order.
    pub joint_names: Vec<String>,
    /// Names of the bodies the wind allocations load, in assembly order.
    pub wind_names: Vec<String>,
    /// Sample time \[s\]; 0 = pulse start (the settle phase before it is not recorded).
    pub time_s: Vec<f64>,
    /// Whole-body C.G. `sum m_i x_i / sum m_i`, seat frame \[m\] (z down: +z is toward the seat pan).
    pub cg_m: Vec<Vector3<f64>>,
    /// Per body: its C.G. relative to the seat C.G., seat axes \[m\] (ATB's segment positions in the
    /// vehicle frame), `[body][sample]`.
    pub segment_cg_m: Vec<Vec<Vector3<f64>>>,
    /// The seat's attitude relative to the ground (still air) at each sample: ATB's yaw, pitch and
    /// roll \[deg\], the z, y and x turns that take the ground's axes onto the seat's.
    pub seat_yaw_pitch_roll_deg: Vec<Vector3<f64>>,
    /// Velocity of the whole-body C.G. relative to the seat, seat axes [m/s].
    pub cg_vel_m_s: Vec<Vector3<f64>>,
    /// Per seat plane: total contact force (normal + friction) exerted **by the plane on the
    /// occupant**, in the axes of the plane's frame (seat axes for seat planes: a seat pan pushing
    /// up gives a negative z) \[N\].
    pub plane_force_n: Vec<Vec<Vector3<f64>>>,
    /// Per wind allocation: wind force on its body, engine frame \[N\].
    pub wind_force_n: Vec<Vec<Vector3<f64>>>,
    /// Per belt: largest span tension \[N\], >= 0 (the belt's only tension when it slides freely).
    pub belt_tension_n: Vec<Vec<f64>>,
    /// Per belt: tension of the first span, at the belt's first point (ATB's "end 1") \[N\], >= 0.
    pub belt_end1_tension_n: Vec<Vec<f64>>,
    /// Per belt: tension of the last span (ATB's "end 2") \[N\], >= 0.
    pub belt_end2_tension_n: Vec<Vec<f64>>,
    /// Per joint: resistance torque on the child body (the parent gets the opposite),
    /// engine-frame axes [N m]; zero for joints without resistance.
    pub joint_torque_nm: Vec<Vec<Vector3<f64>>>,
    /// Total mechanical energy \[J\]: kinetic (translation + rotation, engine frame) plus
    /// gravitational potential `-sum m_i g . x_i` (engine frame, zero at its origin) plus
    /// the elastic energy of the springs (see [`crate::engine::energy`]).
    pub energy_j: Vec<f64>,
    /// The kinetic part of `energy_j` \[J\] (translation + rotation of every body, engine frame).
    pub kinetic_energy_j: Vec<f64>,
    /// Per body (when [`crate::engine::run::Settings::record_bodies`] is set): pose and velocity at each sample,
    /// engine frame (position of the C.G. \[m\], rotation body -> engine frame, velocity [m/s], angular
    /// velocity [rad/s]); empty otherwise.
    pub bodies: Vec<Vec<crate::engine::world::BodyKinematics>>,
    /// Per body (with `record_bodies`): total force applied by egress's force stages (contacts, belts,
    /// settle damping; not gravity, not joint constraints), engine frame \[N\].
    pub applied_force_n: Vec<Vec<Vector3<f64>>>,
    /// Per belt: steps of the whole run (settle included) whose friction balance stopped short of its
    /// tolerance ([`crate::forces::belt::BeltState::unconverged_steps`]; 0 in a healthy run).
    pub belt_unconverged_steps: Vec<u64>,
    /// Per belt (with `record_bodies`): the reference length of each span at each sample, after that
    /// step's friction balance, `[belt][sample][span]` \[m\].
    pub belt_span_reference_m: Vec<Vec<Vec<f64>>>,
    /// Per body (with `record_bodies`): total torque about the C.G. applied by egress's force stages
    /// (including joint resistance torques), engine frame [N m].
    pub applied_torque_nm: Vec<Vec<Vector3<f64>>>,
    /// Largest joint gap \[m\]: distance between a joint's point on the parent and on the child,
    /// maximised over joints (a diagnostic of the joint method; 0 when there are no joints).
    pub max_joint_gap_m: Vec<f64>,
}

impl Record {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether no sample was recorded.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// Every recorded number as its bit pattern, in a fixed order: two records are bitwise
    /// identical iff their fingerprints are equal (unlike `==`, this tells `-0.0` from `0.0` and
    /// matches NaNs).
    pub fn fingerprint(&self) -> Vec<u64> {
        let mut out = Vec::new();
        let v3 = |out: &mut Vec<u64>, v: &Vector3<f64>| out.extend(v.iter().map(|x| x.to_bits()));
        out.extend(self.time_s.iter().map(|x| x.to_bits()));
        out.extend(
            self.energy_j
                .iter()
                .chain(&self.kinetic_energy_j)
                .chain(&self.max_joint_gap_m)
                .map(|x| x.to_bits()),
        );
        for v in self
            .cg_m
            .iter()
            .chain(&self.cg_vel_m_s)
            .chain(self.segment_cg_m.iter().flatten())
            .chain(&self.seat_yaw_pitch_roll_deg)
        {
            v3(&mut out, v);
        }
        for v in self.plane_force_n.iter().chain(&self.joint_torque_nm).chain(&self.wind_force_n).flatten() {
            v3(&mut out, v);
        }
        for col in [&self.belt_tension_n, &self.belt_end1_tension_n, &self.belt_end2_tension_n] {
            out.extend(col.iter().flatten().map(|x| x.to_bits()));
        }
        out
    }
}
