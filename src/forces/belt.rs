//! Harness belts (ATB `HBELT`, F.8 cards), frictionless sliding through routing points.
//!
//! A belt is a polyline of points in order: typically an anchor on the seat, routing points on body
//! segments, and an anchor on the seat (or a buckle on a segment). Its length is the sum of the
//! segment lengths, `L = sum |p_{i+1} - p_i|`, and its **strain** is
//! `strain = max((L - L0 - slack) / L0, 0)` with `L0` the reference length [m] and `slack` the
//! initial slack [m]: tension only; a negative slack is a pretension (the belt is loaded at
//! `L = L0`), as the 1995 volunteer deck's `-0.2` in lap belt suggests (ANTHROPOMETRY §1.5).
//! The tension [N] comes from a [`ForceLaw`] in strain, with ATB's R/G unloading exactly as for
//! contacts (`FRCDFL` on the strain), e.g. ACES II "RESTRAINT BELT" `F = 25000 strain` lbf.
//!
//! **Sliding**: the belt slides without friction through its routing points, so the tension is the
//! same all along it, and the force at point `i` is `T (u_{i,i-1} + u_{i,i+1})` with `u` the unit
//! vectors from the point to its neighbours (only one neighbour at the ends). ATB's `HBELT` instead
//! gives every belt segment its own strain and limits the force difference across each point by
//! friction (`D2 |N|` along the belt, `D4 |N|` across it, e.g. "BELT FRICTION" 0.9 / 0.2), iterating
//! until the strains converge; that is **not implemented** (it needs per-segment states and an
//! iteration with the contact normal forces at the points). No belt damping is added: the R/G
//! hysteresis is the only dissipation.

use nalgebra::Vector3;

use super::contact::{ContactState, ForceLaw};
use crate::{Error, Result};

/// A belt's force law and reference geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct Belt {
    /// Tension [N] versus strain [-] (hysteretic or rate-dependent in strain rate [1/s]).
    pub law: ForceLaw,
    /// Reference length `L0` [m], `> 0`.
    pub reference_length: f64,
    /// Initial slack [m]; negative = pretension. Must exceed `-L0`.
    pub slack: f64,
}

impl Belt {
    /// A belt; errors unless `reference_length > 0` and `slack > -reference_length`, both finite.
    pub fn new(law: ForceLaw, reference_length: f64, slack: f64) -> Result<Self> {
        if !(reference_length.is_finite() && reference_length > 0.0) {
            return Err(Error::invalid("belt", "reference_length", format!("reference length {reference_length} m must be > 0")));
        }
        if !(slack.is_finite() && slack > -reference_length) {
            return Err(Error::invalid(
                "belt",
                "slack",
                format!("slack {slack} m must be finite and greater than -reference_length ({})", -reference_length),
            ));
        }
        Ok(Self { law, reference_length, slack })
    }

    /// Length of the polyline through `points` [m] (any common frame).
    #[inline]
    pub fn length(points: &[Vector3<f64>]) -> f64 {
        points.windows(2).map(|p| (p[1] - p[0]).norm()).sum()
    }

    /// Strain at routed length `length` [m]: `max((L - L0 - slack) / L0, 0)` [-].
    #[inline]
    pub fn strain(&self, length: f64) -> f64 {
        ((length - self.reference_length - self.slack) / self.reference_length).max(0.0)
    }

    /// Advance the belt's history and compute its forces. `points` are the belt points in order
    /// (world frame [m]); `strain_rate` [1/s] is used only by a rate-dependent law. Writes into
    /// `forces[i]` the force on the body carrying `points[i]` (world frame [N]) and returns the
    /// tension [N], never negative. Coincident neighbouring points contribute no direction.
    ///
    /// # Panics
    /// If `forces.len() != points.len()` (a programming error, not an input error).
    pub fn step(
        &self,
        state: &mut ContactState,
        points: &[Vector3<f64>],
        strain_rate: f64,
        forces: &mut [Vector3<f64>],
    ) -> f64 {
        assert_eq!(points.len(), forces.len(), "one force slot per belt point");
        let tension = self.law.step(state, self.strain(Self::length(points)), strain_rate);
        forces.iter_mut().for_each(|f| *f = Vector3::zeros());
        for i in 0..points.len().saturating_sub(1) {
            if let Some(u) = (points[i + 1] - points[i]).try_normalize(0.0) {
                forces[i] += tension * u;
                forces[i + 1] -= tension * u;
            }
        }
        tension
    }
}
