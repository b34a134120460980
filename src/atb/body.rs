//! A body as ATB's cards B.2-B.5 give it (read from a `.lin` deck by [`crate::atb::import`] or from a GEBOD
//! `.ain` file by [`crate::atb::gebod`]), and its conversion to egress's segment and joint specs, by the
//! rules of the hand transcriptions:
//! - B.2: weight, principal moments, ellipsoid semi-axes and centre in deck units; B.2.b (or the
//!   `.ain` second line) the principal-axis yaw, pitch, roll.
//! - B.3: joint `j` (1-based) joins segment `Seg JNT` (the parent) to segment `j + 1` (the child);
//!   type 0 ball, 1 pin; the joint-axis Z, Y, X rotations are yaw, pitch, roll.
//! - B.4: a negative flexure linear value `-N` is joint-torque function `N` (E.7), and ATB discards
//!   the other four flexure values; a pin joint has no torsion spring (its torsion values must be 0).
//! - B.5: viscous, Coulomb, Coulomb full-friction angular velocity.

use crate::spec::choice::JointKind;
use crate::spec::common::V3;
use crate::spec::occupant::{EllipsoidSpec, JointResistanceSpec, JointSpec, JointSpringSpec, SegmentSpec};
use crate::{Error, Result};

/// One segment's cards.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentCards {
    /// Deck line of its B.2 card.
    pub line: usize,
    /// Segment name.
    pub name: String,
    /// Weight \[lb\].
    pub weight_lb: f64,
    /// Principal moments [lb s^2 in].
    pub moments: V3,
    /// Ellipsoid semi-axes \[in\].
    pub semi_axes: V3,
    /// Ellipsoid centre \[in\].
    pub centre: V3,
    /// Principal-axis yaw, pitch, roll \[deg\].
    pub axes_ypr: V3,
}

/// One joint's cards.
#[derive(Debug, Clone, PartialEq)]
pub struct JointCards {
    /// Deck line of its B.3 card.
    pub line: usize,
    /// Joint name.
    pub name: String,
    /// Parent segment number (`Seg JNT`); 0: the joint starts a new tree.
    pub parent: usize,
    /// ATB joint type.
    pub kind: i64,
    /// Location in the parent \[in\].
    pub in_parent: V3,
    /// Location in the child \[in\].
    pub in_child: V3,
    /// Joint-axis yaw, pitch, roll in the parent \[deg\].
    pub parent_ypr: V3,
    /// Joint-axis yaw, pitch, roll in the child \[deg\].
    pub child_ypr: V3,
    /// B.4 values: flexure linear, quadratic, cubic, energy dissipation, stop; torsion the same.
    pub spring: [f64; 10],
    /// Deck line of the B.4 card.
    pub spring_line: usize,
    /// B.5 values: viscous, Coulomb, Coulomb full-friction angular velocity.
    pub viscous: V3,
}

/// A body: title, segments and joints.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// File the cards came from.
    pub file: String,
    /// Body name (B.1).
    pub name: String,
    /// Segments in deck order (segment `k` is `segments[k - 1]`).
    pub segments: Vec<SegmentCards>,
    /// Joints in deck order (joint `j` has child segment `j + 1`).
    pub joints: Vec<JointCards>,
}

impl SegmentCards {
    /// The segment spec.
    pub fn spec(&self) -> SegmentSpec {
        SegmentSpec {
            name: self.name.clone(),
            weight_lb: Some(self.weight_lb),
            mass_kg: None,
            principal_moments_lb_in_s2: Some(self.moments),
            principal_moments_kg_m2: None,
            principal_axes_yaw_pitch_roll_deg: self.axes_ypr,
            ellipsoid: EllipsoidSpec {
                semi_axes_in: Some(self.semi_axes),
                semi_axes_m: None,
                centre_in: Some(self.centre),
                centre_m: None,
            },
        }
    }
}

fn spring(v: &[f64]) -> JointSpringSpec {
    JointSpringSpec {
        linear_lb_in_per_deg: Some(v[0]),
        quadratic_lb_in_per_deg2: Some(v[1]),
        cubic_lb_in_per_deg3: Some(v[2]),
        linear_n_m_per_rad: None,
        quadratic_n_m_per_rad2: None,
        cubic_n_m_per_rad3: None,
        energy_dissipation: Some(v[3]),
        stop_deg: Some(v[4]),
        stop_rad: None,
        torque_function: None,
    }
}

impl Body {
    fn err(&self, line: usize, msg: String) -> Error {
        Error::input_at(&self.file, line, msg)
    }

    /// Segment `k`'s name (1-based), or an error naming the joint card.
    fn segment_name(&self, k: usize, j: &JointCards, what: &str) -> Result<String> {
        self.segments.get(k.wrapping_sub(1)).map(|s| s.name.clone()).ok_or_else(|| {
            self.err(
                j.line,
                format!(
                    "card B.3 joint {} ({what}): segment {k} does not exist ({} segments)",
                    j.name,
                    self.segments.len()
                ),
            )
        })
    }

    /// The spec of joint `j` (0-based: child segment `j + 2`).
    pub fn joint_spec(&self, j: usize) -> Result<JointSpec> {
        let c = &self.joints[j];
        let kind = match c.kind {
            0 => JointKind::Ball,
            1 => JointKind::Pin,
            k => return Err(self.err(c.line, format!("card B.3 joint {} field 3 (joint type): {k} is not supported (egress models ball 0 and pin 1 joints)", c.name))),
        };
        let s = &c.spring;
        let flexure = if s[0] < 0.0 {
            if s[0].fract() != 0.0 {
                return Err(self.err(c.spring_line, format!("card B.4 joint {} field 1 (flexure linear): {} is negative but not a function number", c.name, s[0])));
            }
            JointSpringSpec {
                linear_lb_in_per_deg: None,
                quadratic_lb_in_per_deg2: None,
                cubic_lb_in_per_deg3: None,
                energy_dissipation: None,
                stop_deg: None,
                torque_function: Some(-s[0] as u32),
                ..spring(s)
            }
        } else {
            spring(&s[..5])
        };
        if s[5] < 0.0 {
            return Err(self.err(c.spring_line, format!("card B.4 joint {} field 6 (torsion linear): {}: a joint-torque function for torsion is not supported (egress does not model it)", c.name, s[5])));
        }
        let torsion = match kind {
            JointKind::Ball => Some(spring(&s[5..])),
            JointKind::Pin => {
                if let Some(i) = (5..10).find(|&i| s[i] != 0.0) {
                    return Err(self.err(c.spring_line, format!("card B.4 joint {} field {} (torsion): {} on a pin joint is not supported (egress does not model it)", c.name, i + 1, s[i])));
                }
                None
            }
        };
        Ok(JointSpec {
            name: c.name.clone(),
            parent: self.segment_name(c.parent, c, "Seg JNT")?,
            child: self.segment_name(j + 2, c, "child segment")?,
            kind,
            location_in_parent_in: Some(c.in_parent),
            location_in_parent_m: None,
            location_in_child_in: Some(c.in_child),
            location_in_child_m: None,
            parent_frame_yaw_pitch_roll_deg: c.parent_ypr,
            child_frame_yaw_pitch_roll_deg: c.child_ypr,
            resistance: JointResistanceSpec {
                flexure,
                torsion,
                viscous_lb_in_s_per_deg: Some(c.viscous[0]),
                viscous_n_m_s_per_rad: None,
                coulomb_lb_in: Some(c.viscous[1]),
                coulomb_n_m: None,
                coulomb_full_speed_deg_s: Some(c.viscous[2]),
                coulomb_full_speed_rad_s: None,
            },
        })
    }
}
