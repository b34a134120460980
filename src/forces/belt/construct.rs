//! Building a belt: the checks of [`BeltLaw::new`] and its variants (surfaces, carried-over reference
//! lengths, free sliding), its accessors and polyline lengths, and the state at the start of a run.

use nalgebra::Vector3;

use super::{BeltLaw, BeltState, BeltSurface, Mode, PointFriction, Section};
use crate::forces::contact::{ContactState, ForceLaw, Trial};
use crate::{Error, Result};

impl BeltLaw {
    /// A belt with `span_lengths_m[k]` the length of span `k` at t = 0 \[m\] (each finite and `> 0`),
    /// `slack` \[m\] (finite, `> -sum`), and `friction[i]` for point `i` (one more than the spans; the
    /// two ends must be [`PointFriction::Locked`]; every `mu` finite and `>= 0`). Errors name the
    /// offending field.
    pub fn new(
        law: ForceLaw,
        span_lengths_m: Vec<f64>,
        slack: f64,
        friction: Vec<PointFriction>,
    ) -> Result<Self> {
        if span_lengths_m.is_empty() {
            return Err(Error::invalid(
                "belt",
                "span_lengths_m",
                "a belt needs at least one span (two points)",
            ));
        }
        for (k, l) in span_lengths_m.iter().enumerate() {
            if !(l.is_finite() && *l > 0.0) {
                return Err(Error::invalid(
                    "belt",
                    format!("span_lengths_m[{k}]"),
                    format!(
                        "span length {l} m at t = 0 must be finite and > 0 (two coincident belt points?)"
                    ),
                ));
            }
        }
        let total: f64 = span_lengths_m.iter().sum();
        if !(slack.is_finite() && slack > -total) {
            return Err(Error::invalid(
                "belt",
                "slack",
                format!("slack {slack} m must be finite and greater than minus the belt length ({})", -total),
            ));
        }
        if friction.len() != span_lengths_m.len() + 1 {
            return Err(Error::invalid(
                "belt",
                "friction",
                format!(
                    "{} points need {} friction entries, got {}",
                    span_lengths_m.len() + 1,
                    span_lengths_m.len() + 1,
                    friction.len()
                ),
            ));
        }
        let last = friction.len() - 1;
        for (i, f) in friction.iter().enumerate() {
            match f {
                PointFriction::Coulomb { .. } if i == 0 || i == last => {
                    return Err(Error::invalid(
                        "belt",
                        format!("friction[{i}]"),
                        "a belt end is always locked: no belt material passes an anchor",
                    ));
                }
                PointFriction::Coulomb { mu } if !(mu.is_finite() && *mu >= 0.0) => {
                    return Err(Error::invalid(
                        "belt",
                        format!("friction[{i}].mu"),
                        format!("friction coefficient {mu} must be finite and >= 0"),
                    ));
                }
                _ => {}
            }
        }
        let mut sections = Vec::new();
        let mut first = 0;
        for i in 1..=last {
            if friction[i] == PointFriction::Locked {
                let frictionless =
                    friction[first + 1..i].iter().all(|f| *f == PointFriction::Coulomb { mu: 0.0 });
                sections.push(Section { first, end: i, frictionless });
                first = i;
            }
        }
        let scale = 1.0 + slack / total;
        let initial_reference_m = span_lengths_m.iter().map(|l| l * scale).collect();
        let surfaces = vec![None; friction.len()];
        let lifts = vec![false; friction.len()];
        Ok(Self {
            law,
            slack,
            span_lengths_m,
            initial_reference_m,
            friction,
            sections,
            surfaces,
            lifts,
            carried_reference: false,
        })
    }

    /// The same belt with `surfaces[i]` the body ellipsoid point `i` lies on (one entry per point;
    /// `None` for a bare point). Interior points with friction on an ellipsoid may then lift off the
    /// body (module documentation) when [`step_on_surfaces`](Self::step_on_surfaces) is given their
    /// normals.
    pub fn with_surfaces(mut self, surfaces: Vec<Option<BeltSurface>>) -> Result<Self> {
        if surfaces.len() != self.friction.len() {
            return Err(Error::invalid(
                "belt",
                "surfaces",
                format!(
                    "{} points need {} surfaces, got {}",
                    self.friction.len(),
                    self.friction.len(),
                    surfaces.len()
                ),
            ));
        }
        let last = self.friction.len() - 1;
        self.lifts = (0..=last)
            .map(|i| i > 0 && i < last && surfaces[i].is_some() && self.friction[i] != PointFriction::Locked)
            .collect();
        self.surfaces = surfaces;
        Ok(self)
    }

    /// The ellipsoid each point lies on (`None`: a bare point).
    pub fn surfaces(&self) -> &[Option<BeltSurface>] {
        &self.surfaces
    }

    /// Whether point `i` may lift off the body (interior, with friction, on an ellipsoid).
    pub fn lifts(&self, i: usize) -> bool {
        self.lifts[i]
    }

    /// The same belt starting from the span reference lengths `reference_m` \[m\] (each finite and
    /// `> 0`, one per span), e.g. those reached at the end of a settle, so that a run restarted in
    /// the settled posture keeps the settled distribution of belt material between spans.
    pub fn with_initial_reference(mut self, reference_m: Vec<f64>) -> Result<Self> {
        if reference_m.len() != self.span_count() {
            return Err(Error::invalid(
                "belt",
                "reference_m",
                format!(
                    "{} spans need {} reference lengths, got {}",
                    self.span_count(),
                    self.span_count(),
                    reference_m.len()
                ),
            ));
        }
        if let Some((k, b)) = reference_m.iter().enumerate().find(|(_, b)| !(b.is_finite() && **b > 0.0)) {
            return Err(Error::invalid(
                "belt",
                format!("reference_m[{k}]"),
                format!("reference length {b} m must be finite and > 0"),
            ));
        }
        self.initial_reference_m = reference_m;
        self.carried_reference = true;
        Ok(self)
    }

    /// The same belt (law, slack, point friction and surfaces) fitted to other span lengths
    /// `span_lengths_m` \[m\]: its reference lengths taken afresh from them and the slack, as
    /// [`new`](Self::new) does. The harness fitted to a body after it has been seated.
    pub fn refitted(&self, span_lengths_m: Vec<f64>) -> Result<Self> {
        let b = Self::new(self.law.clone(), span_lengths_m, self.slack, self.friction.clone())?;
        if self.surfaces.iter().any(Option::is_some) {
            b.with_surfaces(self.surfaces.clone())
        } else {
            Ok(b)
        }
    }

    /// A belt that slides without friction through every interior point (`mu = 0`, no locks).
    pub fn free_sliding(law: ForceLaw, span_lengths_m: Vec<f64>, slack: f64) -> Result<Self> {
        let n = span_lengths_m.len();
        let friction = (0..=n)
            .map(
                |i| if i == 0 || i == n { PointFriction::Locked } else { PointFriction::Coulomb { mu: 0.0 } },
            )
            .collect();
        Self::new(law, span_lengths_m, slack, friction)
    }

    /// Length of the polyline through `points` \[m\] (any common frame).
    #[inline]
    pub fn length(points: &[Vector3<f64>]) -> f64 {
        points.windows(2).map(|p| (p[1] - p[0]).norm()).sum()
    }

    /// Lengths of the spans of the polyline through `points` \[m\].
    pub fn span_lengths(points: &[Vector3<f64>]) -> Vec<f64> {
        points.windows(2).map(|p| (p[1] - p[0]).norm()).collect()
    }

    /// Number of spans (points - 1).
    pub fn span_count(&self) -> usize {
        self.span_lengths_m.len()
    }

    /// Span lengths at t = 0 \[m\].
    pub fn span_lengths_m(&self) -> &[f64] {
        &self.span_lengths_m
    }

    /// Total belt length at t = 0 \[m\].
    pub fn reference_length(&self) -> f64 {
        self.span_lengths_m.iter().sum()
    }

    /// Friction at each point (ends locked).
    pub fn friction(&self) -> &[PointFriction] {
        &self.friction
    }

    /// The state at the start of a run: the initial reference lengths, nothing loaded.
    pub fn initial_state(&self) -> BeltState {
        let (m, n) = (self.span_count(), self.span_count() + 1);
        let reference_m = self.initial_reference_m.clone();
        let section_total_m =
            self.sections.iter().map(|s| reference_m[s.first..s.end].iter().sum()).collect();
        BeltState {
            reference_m,
            section_total_m,
            history: vec![ContactState::default(); m],
            trial: vec![Trial::default(); m],
            bracket_n: vec![[0.0; 3]; m],
            tension_n: vec![0.0; m],
            strain: vec![0.0; m],
            unconverged_steps: 0,
            length: vec![0.0; m],
            dir: vec![Vector3::zeros(); m],
            rate: vec![0.0; m],
            b_try: vec![0.0; m],
            t_try: vec![0.0; m],
            pi: vec![1.0; m],
            slack: vec![false; m],
            p: vec![0.0; n],
            q: vec![0.0; n],
            mode: vec![Mode::Stick; n],
            in_play: vec![true; n],
            started: false,
            play: vec![true; n],
            stack: Vec::with_capacity(n),
            eff: vec![Vector3::zeros(); n],
            eff_rate: vec![0.0; m],
        }
    }
}
