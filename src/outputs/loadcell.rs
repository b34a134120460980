//! A load cell at a joint: the force and moment the proximal side exerts on the distal side, resolved in
//! the **child segment's own body axes** (ATB: x forward, y right, z down; for the lumbar P joint the child
//! is CT, for the upper neck HP joint it is H), with the moment taken about the joint point. This is the
//! one home of the load-cell axes; `loads::joint_load` fills it, every output and injury measure reads it.
//!
//! Sign convention (SAE J211-1 load-cell polarity: positive when positive loads, in the segment's axes, are
//! applied to the bottom surface of the part above the cell, i.e. the load the lower part exerts on the
//! upper part):
//! - `Fz > 0` is **tension** (the joint pulls the distal segment toward its +z, away from its head end);
//!   `Fz < 0` is **compression** (the joint pushes it headward, toward -z, as the pelvis pushes the upper
//!   body up under +Gz). Compression and tension are reported separately, each >= 0.
//! - `My > 0` is **flexion** loading: the joint holds the distal segment against a forward bend (e.g. the
//!   weight of a head whose C.G. lies forward of the condyles); `My < 0` is extension.
//! - `Mx` is the lateral bending moment (> 0 about the child's forward axis, the joint resisting a bend of
//!   the distal segment toward its left), `Mz` the torsion (> 0 about the child's downward axis).

use nalgebra::{UnitQuaternion, Vector3};

use crate::signal::cfc::{cfc_filter, Cfc};
use crate::Result;

/// Force and moment through one joint, per sample, in the child's body axes at the joint.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LoadCell {
    /// Force exerted by the parent side on the distal subtree, child body axes \[N\] (x forward, y right,
    /// z down; `z > 0` tension).
    pub force_n: Vec<Vector3<f64>>,
    /// Moment about the joint point exerted by the parent side on the distal subtree (constraint plus
    /// joint resistance), child body axes [N m] (`y > 0` flexion).
    pub moment_nm: Vec<Vector3<f64>>,
}

/// `max(x, 0)` of every sample.
fn positive(v: impl Iterator<Item = f64>) -> Vec<f64> {
    v.map(|x| x.max(0.0)).collect()
}

impl LoadCell {
    /// Append one sample given in the engine frame: force `f_n` \[N\] and moment `m_nm` [N m] on the
    /// distal subtree, and `child` the child body's rotation (body -> engine frame).
    pub fn push_inertial(&mut self, child: &UnitQuaternion<f64>, f_n: &Vector3<f64>, m_nm: &Vector3<f64>) {
        self.force_n.push(child.inverse_transform_vector(f_n));
        self.moment_nm.push(child.inverse_transform_vector(m_nm));
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.force_n.len()
    }

    /// Whether there is no sample.
    pub fn is_empty(&self) -> bool {
        self.force_n.is_empty()
    }

    /// Axial force along the child's z \[N\], J211 sign: > 0 tension, < 0 compression.
    pub fn axial_n(&self) -> Vec<f64> {
        self.force_n.iter().map(|f| f.z).collect()
    }

    /// Axial compression \[N\], >= 0: the joint pushing the distal segment headward (toward its -z).
    pub fn compression_n(&self) -> Vec<f64> {
        positive(self.force_n.iter().map(|f| -f.z))
    }

    /// Axial tension \[N\], >= 0: the joint pulling the distal segment toward its +z.
    pub fn tension_n(&self) -> Vec<f64> {
        positive(self.force_n.iter().map(|f| f.z))
    }

    /// Fore-aft shear on the distal segment along the child's x \[N\] (> 0 forward).
    pub fn shear_x_n(&self) -> Vec<f64> {
        self.force_n.iter().map(|f| f.x).collect()
    }

    /// Lateral shear on the distal segment along the child's y \[N\] (> 0 to the right).
    pub fn shear_y_n(&self) -> Vec<f64> {
        self.force_n.iter().map(|f| f.y).collect()
    }

    /// Shear magnitude `sqrt(Fx^2 + Fy^2)` \[N\], >= 0.
    pub fn shear_n(&self) -> Vec<f64> {
        self.force_n.iter().map(|f| f.x.hypot(f.y)).collect()
    }

    /// Flexion/extension moment `My` about the child's y axis [N m]: > 0 flexion, < 0 extension.
    pub fn flexion_nm(&self) -> Vec<f64> {
        self.moment_nm.iter().map(|m| m.y).collect()
    }

    /// Lateral bending moment `Mx` about the child's x axis [N m].
    pub fn lateral_nm(&self) -> Vec<f64> {
        self.moment_nm.iter().map(|m| m.x).collect()
    }

    /// Torsion `Mz` about the child's z axis [N m].
    pub fn torsion_nm(&self) -> Vec<f64> {
        self.moment_nm.iter().map(|m| m.z).collect()
    }

    /// The cell with each of its six components filtered to SAE J211 class `cfc` (uniform samples every
    /// `dt_s`); derived channels (compression, shear magnitude, ...) of the result are then taken from
    /// the filtered components, as J211 combines filtered channels.
    pub fn filtered(&self, dt_s: f64, cfc: Cfc) -> Result<LoadCell> {
        Ok(LoadCell {
            force_n: filter_vectors(&self.force_n, dt_s, cfc)?,
            moment_nm: filter_vectors(&self.moment_nm, dt_s, cfc)?,
        })
    }
}

/// Each component of `v` filtered to SAE J211 class `cfc` (uniform samples every `dt_s`), same unit.
pub fn filter_vectors(v: &[Vector3<f64>], dt_s: f64, cfc: Cfc) -> Result<Vec<Vector3<f64>>> {
    let c: Vec<Vec<f64>> = (0..3)
        .map(|k| cfc_filter(&v.iter().map(|x| x[k]).collect::<Vec<_>>(), dt_s, cfc))
        .collect::<Result<_>>()?;
    Ok((0..v.len()).map(|i| Vector3::new(c[0][i], c[1][i], c[2][i])).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A child pitched by `a` about y: an inertial push straight up of magnitude P is, in the child's
    /// axes, compression P cos a and a shear P sin a (closed form of the rotation).
    #[test]
    fn inertial_loads_resolve_in_the_child_axes() {
        let a = 0.4f64;
        let rot = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a);
        let mut c = LoadCell::default();
        let p = 1000.0;
        // up is -z inertial; a moment about inertial +y stays about the child's +y (rotation about y)
        c.push_inertial(&rot, &Vector3::new(0.0, 0.0, -p), &Vector3::new(0.0, 7.0, 0.0));
        // child z in inertial axes = (sin a, 0, cos a): the push's component along it is -p cos a
        assert!((c.compression_n()[0] - p * a.cos()).abs() < 1e-9 * p);
        assert_eq!(c.tension_n()[0], 0.0);
        // child x in inertial axes = (cos a, 0, -sin a): component p sin a
        assert!((c.shear_x_n()[0] - p * a.sin()).abs() < 1e-9 * p);
        assert!((c.shear_n()[0] - p * a.sin()).abs() < 1e-9 * p);
        assert!(
            (c.flexion_nm()[0] - 7.0).abs() < 1e-12
                && c.lateral_nm()[0].abs() < 1e-12
                && c.torsion_nm()[0].abs() < 1e-12
        );
        // a pull the other way is tension of the same size
        c.push_inertial(&rot, &Vector3::new(0.0, 0.0, p), &Vector3::zeros());
        assert!((c.tension_n()[1] - p * a.cos()).abs() < 1e-9 * p && c.compression_n()[1] == 0.0);
        assert!((c.axial_n()[1] - p * a.cos()).abs() < 1e-9 * p);
    }

    /// Filtering has unit DC gain: a constant load passes unchanged through every class.
    #[test]
    fn constant_load_passes_the_filter() {
        let n = 400;
        let c = LoadCell {
            force_n: vec![Vector3::new(1.0, -2.0, 3.0); n],
            moment_nm: vec![Vector3::new(-4.0, 5.0, 6.0); n],
        };
        let f = c.filtered(1e-4, Cfc::Cfc600).unwrap();
        for (a, b) in f.force_n.iter().zip(&c.force_n).chain(f.moment_nm.iter().zip(&c.moment_nm)) {
            assert!((a - b).norm() < 1e-12, "{a} vs {b}");
        }
    }
}
