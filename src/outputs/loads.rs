//! Loads derived from a recorded run: the force and moment transmitted through a joint (Newton-Euler on
//! the subtree distal to the joint, with each body's acceleration over a step taken from its recorded
//! velocities, which for rapier's symplectic Euler step is the step's exact acceleration), resolved as a
//! [`LoadCell`] in the child's body axes; segment accelerations, and what an accelerometer on a segment
//! reads.

use nalgebra::{Matrix3, Vector3};

use crate::engine::record::Record;
use crate::model::assembly::Assembly;
use crate::outputs::loadcell::LoadCell;
use crate::{Error, Result};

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

/// The record's body kinematics, checked: `what` names the output in the error.
fn check_record(r: &Record, what: &str) -> Result<()> {
    if r.bodies.is_empty() || r.len() < 2 {
        return Err(Error::Numerical(format!("{what} need a record with body kinematics and >= 2 samples")));
    }
    Ok(())
}

/// Index of the body named `name`.
fn body_index(a: &Assembly, name: &str, what: &str) -> Result<usize> {
    a.desc()
        .bodies
        .iter()
        .position(|bd| bd.name == name)
        .ok_or_else(|| Error::input(what, format!("no body `{name}`")))
}

/// Load cell at the joint named `name` over the record: force and moment (about the joint point) that
/// the parent side exerts on the distal subtree, in the child's body axes (see [`LoadCell`]).
pub fn joint_load(a: &Assembly, r: &Record, name: &str) -> Result<LoadCell> {
    let d = a.desc();
    let j = d
        .joints
        .iter()
        .position(|jd| jd.name == name)
        .ok_or_else(|| Error::input("joint loads", format!("no joint `{name}`")))?;
    check_record(r, "joint loads")?;
    let sub = subtree(a, j);
    let jr = &a.joints()[j];
    let jd = &d.joints[j];
    let g = d.gravity;
    let mut out = LoadCell::default();
    for n in 0..r.len() {
        let kp = r.bodies[jr.parent][n];
        let xj = kp.position + kp.rotation * jd.point_in_parent;
        let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
        for &b in &sub {
            let bd = &d.bodies[b];
            let k = r.bodies[b][n];
            let (acc, alpha) = accel(r, b, n);
            let rot = (k.rotation * bd.principal_axes).to_rotation_matrix();
            let inertia: Matrix3<f64> =
                rot.matrix() * Matrix3::from_diagonal(&bd.principal_inertia) * rot.matrix().transpose();
            let ma = bd.mass * (acc - g) - r.applied_force_n[b][n];
            let arm = k.position - xj;
            f += ma;
            m += inertia * alpha + k.omega.cross(&(inertia * k.omega)) + arm.cross(&(bd.mass * (acc - g)))
                - r.applied_torque_nm[b][n]
                - arm.cross(&r.applied_force_n[b][n]);
        }
        // the joint's own resistance torque is part of what the joint transmits
        m += r.joint_torque_nm[j][n];
        out.push_inertial(&r.bodies[jr.child][n].rotation, &f, &m);
    }
    Ok(out)
}

/// Acceleration of body `name`'s C.G. per sample (gravity not removed), engine frame [m/s^2].
pub fn body_accel(a: &Assembly, r: &Record, name: &str) -> Result<Vec<Vector3<f64>>> {
    let b = body_index(a, name, "accelerations")?;
    check_record(r, "accelerations")?;
    Ok((0..r.len()).map(|n| accel(r, b, n).0).collect())
}

/// What a triaxial accelerometer at body `name`'s C.G. reads, per sample: the specific force `a - g`
/// (inertial acceleration minus gravity) in the body's own axes [m/s^2] (ATB: x forward, y right, z
/// down). At rest upright it reads 1 g toward the head (-z); in free fall it reads 0.
pub fn accelerometer(a: &Assembly, r: &Record, name: &str) -> Result<Vec<Vector3<f64>>> {
    let b = body_index(a, name, "accelerometer")?;
    check_record(r, "accelerometer")?;
    let g = a.desc().gravity;
    Ok((0..r.len())
        .map(|n| r.bodies[b][n].rotation.inverse_transform_vector(&(accel(r, b, n).0 - g)))
        .collect())
}
