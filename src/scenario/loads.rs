//! Loads derived from a recorded run: the force and moment transmitted through a joint (Newton-Euler on
//! the subtree distal to the joint, with each body's acceleration over a step taken from its recorded
//! velocities, which for rapier's symplectic Euler step is the step's exact acceleration), and segment
//! accelerations.

use nalgebra::{Matrix3, Vector3};

use crate::multibody::{Assembly, Record};
use crate::{Error, Result};

/// Load transmitted through one joint, per sample.
#[derive(Debug, Clone, Default)]
pub struct JointLoad {
    /// Axial force [N] along the line from the joint to the child's C.G., positive in compression (the
    /// joint pushes the distal subtree away from itself, as the pelvis pushes the upper body up under +Gz).
    pub axial_compression_n: Vec<f64>,
    /// Shear force magnitude [N], perpendicular to that line.
    pub shear_n: Vec<f64>,
    /// Flexion moment [N m] about the parent's lateral (y) axis, positive when it bends the child forward
    /// (ATB axes: a forward bend is a negative rotation about +y for a segment above the joint).
    pub flexion_nm: Vec<f64>,
}

/// Bodies distal to joint `j` (its child and the child's descendants).
fn subtree(a: &Assembly, j: usize) -> Vec<usize> {
    let mut out = vec![a.joints()[j].child];
    let mut i = 0;
    while i < out.len() {
        let b = out[i];
        out.extend(a.joints().iter().filter(|jt| jt.parent == b).map(|jt| jt.child));
        i += 1;
    }
    out
}

fn accel(r: &Record, b: usize, n: usize) -> (Vector3<f64>, Vector3<f64>) {
    let k = &r.bodies[b];
    let (i0, i1) = if n + 1 < k.len() { (n, n + 1) } else { (n - 1, n) };
    let dt = r.time_s[i1] - r.time_s[i0];
    ((k[i1].velocity - k[i0].velocity) / dt, (k[i1].omega - k[i0].omega) / dt)
}

/// Load through the joint named `name` over the record.
pub fn joint_load(a: &Assembly, r: &Record, name: &str) -> Result<JointLoad> {
    let d = a.desc();
    let j = d.joints.iter().position(|jd| jd.name == name).ok_or_else(|| Error::input("joint loads", format!("no joint `{name}`")))?;
    if r.bodies.is_empty() || r.len() < 2 {
        return Err(Error::Numerical("joint loads need a record with body kinematics and >= 2 samples".into()));
    }
    let sub = subtree(a, j);
    let jr = &a.joints()[j];
    let jd = &d.joints[j];
    let g = d.gravity;
    let mut out = JointLoad::default();
    for n in 0..r.len() {
        let kp = r.bodies[jr.parent][n];
        let xj = kp.position + kp.rotation * jd.point_in_parent;
        let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
        for &b in &sub {
            let bd = &d.bodies[b];
            let k = r.bodies[b][n];
            let (acc, alpha) = accel(r, b, n);
            let rot = (k.rotation * bd.principal_axes).to_rotation_matrix();
            let inertia: Matrix3<f64> = rot.matrix() * Matrix3::from_diagonal(&bd.principal_inertia) * rot.matrix().transpose();
            let ma = bd.mass * (acc - g) - r.applied_force_n[b][n];
            let arm = k.position - xj;
            f += ma;
            m += inertia * alpha + k.omega.cross(&(inertia * k.omega)) + arm.cross(&(bd.mass * (acc - g))) - r.applied_torque_nm[b][n] - arm.cross(&r.applied_force_n[b][n]);
        }
        // the joint's own resistance torque is part of what the joint transmits
        m += r.joint_torque_nm[j][n];
        let axis = (r.bodies[jr.child][n].position - xj).try_normalize(1e-12).unwrap_or_else(Vector3::z);
        let lateral = kp.rotation * Vector3::y();
        out.axial_compression_n.push(f.dot(&axis));
        out.shear_n.push((f - axis * f.dot(&axis)).norm());
        out.flexion_nm.push(-m.dot(&lateral));
    }
    Ok(out)
}

/// Inertial acceleration of body `name`'s C.G. per sample [m/s^2].
pub fn body_accel(a: &Assembly, r: &Record, name: &str) -> Result<Vec<Vector3<f64>>> {
    let b = a.desc().bodies.iter().position(|bd| bd.name == name).ok_or_else(|| Error::input("accelerations", format!("no body `{name}`")))?;
    if r.bodies.is_empty() || r.len() < 2 {
        return Err(Error::Numerical("accelerations need a record with body kinematics and >= 2 samples".into()));
    }
    Ok((0..r.len()).map(|n| accel(r, b, n).0).collect())
}
