//! Harness belts (ATB `HBELT`, `HPTURB`, `HSETC`; cards F.8): a tension and a reference length per
//! span, and Coulomb friction (stick and slip) where the belt passes a point.
//!
//! ## Geometry, strain, tension
//! A belt is a polyline of points `p_0 .. p_n` (world frame \[m\]): an anchor on the seat, routing
//! points fixed in body segments, and an anchor or buckle at the other end. **Span** `k` joins `p_k`
//! and `p_{k+1}`; its length is `L_k = |p_{k+1} - p_k|` \[m\] and its unit vector `u_k` points from
//! `p_k` to `p_{k+1}`. Every span has its own **reference length** `B_k` \[m\] (the length of belt
//! material in it, unstretched), strain `e_k = L_k / B_k - 1` [-] and tension `T_k = F(e_k)` \[N\],
//! tension only (`F = 0` for `e_k <= 0`), with the belt's force-strain law and ATB's R/G unloading
//! kept **per span** (its own [`ContactState`]). ATB's `HBELT` computes the same (`BL/BB - 1`).
//!
//! **Slack** (ATB `XLONG`, card F.8.c field 6): at t = 0 every span's reference length is its
//! length then, scaled by `1 + slack / sum(L_k(0))`, so the belt starts with strain
//! `-slack / (sum L(0) + slack)` in every span: a positive slack \[m\] is that much extra belt, a
//! negative one a pretension. (egress before the per-span model used `(L - L0 - slack) / L0`; the two
//! agree for zero slack.)
//!
//! **Forces.** The belt pulls point `i` with `T_i u_i - T_{i-1} u_{i-1}` (one term at the ends);
//! these internal forces sum to zero over the belt.
//!
//! ## Friction at a point (ATB `HSETC`/`HPTURB`, re-derived here)
//! At an interior point `i` the two spans meet at the bend angle `theta` (`cos theta = u_{i-1} . u_i`;
//! 0 for a straight belt). Its frame: **normal** `e3 = (u_i - u_{i-1}) / |u_i - u_{i-1}|`, the
//! direction in which the two span tensions pull the point (their vector sum when they are equal),
//! and **along** `e2 = (u_i + u_{i-1}) / |u_i + u_{i-1}|`, the belt direction at the point. The net
//! belt force on the point resolves exactly into
//! * normal force `N = (T_i + T_{i-1}) sin(theta / 2) >= 0`,
//! * along force `A = (T_i - T_{i-1}) cos(theta / 2)`, and nothing across the belt.
//!
//! (ATB takes `e3` as the outward normal of the ellipsoid the point sits on and `e2` as the belt
//! bisector projected onto its tangent plane; the frames coincide where the belt bends in a plane
//! containing the surface normal. The bend needs no surface, and puts the whole net force in `N`
//! and `A`.)
//!
//! With friction coefficient `mu` (ATB: E.2 D4 of the point's friction function, the along-belt
//! coefficient; D2 is across the belt) the point **sticks** (no belt material passes it) while
//! `|A| <= mu N`; otherwise material **slips** through it toward the higher tension, moving
//! reference length from one span to the next (their sum is conserved), until `|A| = mu N`. For a
//! straight belt `N = 0`: the tensions equalise. Where `mu tan(theta/2) >= 1` the point is
//! **self-locking** (no tension ratio exceeds its hold; with `mu = 0.99`, bends beyond 90.6 deg); a
//! point whose bend opens past that angle while one side is slack lets go at once, so a span's
//! tension can drop within one step. A `Locked` point passes no material at all (ATB:
//! friction function 0, and every belt end). So each run of spans between locked points (a
//! **section**) is independent of the others.
//!
//! **Solution, once per step** (the return mapping from the step's start, points fixed in their
//! bodies): find the slips `y_j` (material moved across point `j` this step \[m\], `> 0` from span
//! `j-1` into span `j`) such that `y_j > 0` only where `A_j = mu N_j`, `y_j < 0` only where
//! `A_j = -mu N_j`, and `|A_j| <= mu N_j` where `y_j = 0`. ATB linearises this (block-tridiagonal
//! Newton rows, at most 10 iterations to a 0.01 relative change, card F.8.a, with a 10 % step limit),
//! which leaves the balance inexact. egress **solves it to round-off** every step, because the
//! structure allows it: with `p = cos - mu sin`, `q = cos + mu sin` (of `theta/2`) the conditions
//! read `p T_j <= q T_{j-1}` and `p T_{j-1} <= q T_j`, so where a point slips the tensions on its
//! two sides are in the fixed ratio `q/p` (or `p/q`): a capstan. Given which points stick and which
//! slip (and which way), the spans between sticking points form **clusters** whose total material
//! is fixed and whose tensions are one unknown times known ratios; the material each span needs
//! rises as that unknown falls, so each cluster is a monotone one-dimensional root (Illinois), with
//! the span's law inverted the same way. An active-set loop then lets a slipping point whose slip
//! came out backwards stick, and a sticking point whose limit is exceeded (by more than `1e-10` of
//! the largest tension, at least `1e-9` N) slip, until nothing changes. A cluster whose spans would
//! all be slack carries no tension; its material is shared so that no span is taut. (A semismooth
//! Newton on the slips, tried first, stalls where spans go slack: zero tension on both sides of a
//! point admits any slip.) A section whose points are all frictionless (`mu = 0`) has the closed form
//! "equal strain `sum L / sum B - 1` in every span"; with zero slack it reproduces the single-tension
//! belt bit for bit.
//!
//! ## Lift-off and return of points (ATB `HBPLAY`)
//! An interior point with friction (not [`PointFriction::Locked`]) that lies on a body ellipsoid
//! ([`Belt::with_surfaces`]) **lifts off** when the belt no longer bends into the surface there:
//! with `n` the outward normal at the point (the ellipsoid's quadratic form times the point's offset
//! from its centre) and `u_in`, `u_out` the unit vectors of the spans arriving at and leaving it,
//! the point is out of play when `n . (u_out - u_in) >= 0`. Which points are in play is decided
//! afresh every step, as ATB does, by walking the belt from its first point and keeping a stack of
//! the points in play: each new point is pushed after testing the point on top of the stack against
//! the stack's previous point and the new one, popping it while it fails (so a point that lifts off
//! may let its predecessor lift off too). A point out of play is tested at its own position again at
//! the next step, and **returns** as soon as the belt between its in-play neighbours would bend into
//! the surface at it.
//!
//! The spans between two consecutive in-play points form **one span**: its length is the straight
//! distance between them, its reference length the sum of theirs, one tension, and no force at the
//! points out of play. It is computed as the spans it replaces, with each point out of play placed
//! on the straight line at the fraction of the merged reference length before it: the sub-spans are
//! collinear (no bend, so friction cannot hold a tension difference), have equal strain, and their
//! forces cancel at the points out of play. When a point returns, the reference length of the span it
//! returns into is shared between the two new spans in proportion to their current lengths (ATB's
//! `HBPLAY_POINTS`), so the strain is unchanged across the return. Not modelled: ATB moves a
//! returning point onto the intersection of its ellipsoid with the plane of its neighbours; egress's
//! points stay fixed in their bodies. Locked interior points never lift off here (in ATB a locked
//! point on an ellipsoid could), so the sections stay fixed. A rate-dependent law sees, in each
//! sub-span of a merged span, the merged span's path-length rate shared by reference length.
//!
//! **Not modelled** (stated in the run notes): ATB's across-belt sliding of a point over its
//! ellipsoid surface (`e1` increments), the relocation of a returning point (see above),
//! tie points and `KEEP` rings; the slip rate in the strain rate of rate-dependent laws (the rate is
//! `dL_k/dt / B_k` with `B_k` at the step's start); belt damping. The R/G hysteresis is the only
//! dissipation besides friction.

use nalgebra::{Matrix3, Vector3};

use crate::forces::contact::{ContactState, ForceLaw};
use crate::{Error, Result};

/// How belt material passes a belt point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PointFriction {
    /// No belt material passes the point; the spans on either side keep their own reference lengths
    /// (ATB: a point whose F.8.d.1 friction function number is 0). Belt ends are always locked.
    Locked,
    /// Coulomb stick/slip along the belt with coefficient `mu` [-] (finite, `>= 0`; 0 slides freely).
    Coulomb {
        /// Friction coefficient along the belt [-] (ATB: E.2 D4 of the friction function).
        mu: f64,
    },
}

/// The body ellipsoid a belt point lies on, in the frame of the body carrying the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeltSurface {
    /// Ellipsoid centre, body frame \[m\].
    pub centre_m: Vector3<f64>,
    /// Quadratic form `Q` of the ellipsoid (`(x - c)^T Q (x - c) = 1` on the surface), body frame
    /// [1/m^2]; `Q (x - c)` is the outward normal at `x`.
    pub form: Matrix3<f64>,
}

impl BeltSurface {
    /// Outward normal (not normalised) at the body-frame point `x` \[m\], body frame.
    #[inline]
    pub fn normal(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.form * (x - self.centre_m)
    }
}

/// A run of spans between two locked points: spans `first .. end`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Section {
    first: usize,
    end: usize,
    /// Every interior point of the section has `mu = 0` (closed form).
    frictionless: bool,
}

/// A belt's force law, its t = 0 span lengths, slack and point friction.
#[derive(Debug, Clone, PartialEq)]
pub struct Belt {
    /// Span tension \[N\] versus span strain [-] (hysteretic, or rate-dependent in strain rate [1/s]).
    pub law: ForceLaw,
    /// Initial slack \[m\] (ATB `XLONG`); negative = pretension. `slack > -sum(span_lengths)`.
    pub slack: f64,
    span_lengths_m: Vec<f64>,
    /// Reference length of each span at the start of a run [m]: `L_k(0) (1 + slack / sum L(0))`, or
    /// as carried over by [`with_initial_reference`](Self::with_initial_reference).
    initial_reference_m: Vec<f64>,
    friction: Vec<PointFriction>,
    sections: Vec<Section>,
    /// The ellipsoid each point lies on (`None`: a bare point, never lifts off).
    surfaces: Vec<Option<BeltSurface>>,
    /// Whether each point may lift off: interior, with friction, on an ellipsoid.
    lifts: Vec<bool>,
    /// The initial reference lengths were carried over ([`with_initial_reference`](Self::with_initial_reference)),
    /// not taken from the t = 0 geometry.
    carried_reference: bool,
}

/// Tensions of one belt at one step \[N\], all `>= 0`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BeltTensions {
    /// Tension of the first span (ATB's "end 1": the span at the belt's first point).
    pub end1: f64,
    /// Tension of the last span (ATB's "end 2").
    pub end2: f64,
    /// Largest span tension.
    pub max: f64,
}

/// Whether a point sticks or slips (and which way) in the active-set iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Mode {
    /// No material passes this step.
    #[default]
    Stick,
    /// Material slips from span `j-1` into span `j` (`T_j = (q/p) T_{j-1}`).
    Forward,
    /// Material slips from span `j` into span `j-1` (`T_{j-1} = (q/p) T_j`).
    Back,
}

/// The state of one belt carried between steps, plus its per-step scratch (no allocation per step).
/// Create it with [`Belt::initial_state`].
#[derive(Debug, Clone, PartialEq)]
pub struct BeltState {
    /// Reference length of each span [m].
    reference_m: Vec<f64>,
    /// Total reference length of each section [m], conserved exactly.
    section_total_m: Vec<f64>,
    /// Loading history of each span, in strain.
    history: Vec<ContactState>,
    /// Last step: tension of each span [N].
    tension_n: Vec<f64>,
    /// Last step: strain of each span [-] (negative = slack).
    strain: Vec<f64>,
    /// Steps whose friction balance did not reach its tolerance (the best iterate was used).
    unconverged_steps: u64,
    // scratch, per span
    length: Vec<f64>,
    dir: Vec<Vector3<f64>>,
    rate: Vec<f64>,
    b_try: Vec<f64>,
    t_try: Vec<f64>,
    pi: Vec<f64>,
    slack: Vec<bool>,
    // per point: friction geometry (scratch) and whether it sticks or slips (kept as the next
    // step's first guess)
    p: Vec<f64>,
    q: Vec<f64>,
    mode: Vec<Mode>,
    /// Per point: in play (on the body) at the last step.
    in_play: Vec<bool>,
    /// A step has been taken.
    started: bool,
    // scratch: this step's in-play points, the points as the spans see them, span rates
    play: Vec<bool>,
    stack: Vec<usize>,
    eff: Vec<Vector3<f64>>,
    eff_rate: Vec<f64>,
}

impl BeltState {
    /// Reference length of each span \[m\].
    pub fn reference_m(&self) -> &[f64] {
        &self.reference_m
    }
    /// Tension of each span at the last step \[N\].
    pub fn tension_n(&self) -> &[f64] {
        &self.tension_n
    }
    /// Strain of each span at the last step [-] (negative while slack).
    pub fn strain(&self) -> &[f64] {
        &self.strain
    }
    /// Whether each point was in play (on the body, not lifted off) at the last step.
    pub fn in_play(&self) -> &[bool] {
        &self.in_play
    }
    /// Number of steps whose friction balance stopped short of its tolerance (0 in a healthy run).
    pub fn unconverged_steps(&self) -> u64 {
        self.unconverged_steps
    }
}

/// Tolerance on every friction condition, relative to the largest tension in the section.
const TOL_REL: f64 = 1e-10;
/// Absolute floor of that tolerance [N].
const TOL_ABS_N: f64 = 1e-9;

impl Belt {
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

    /// One step: balance friction at the points (moving reference length between spans), advance
    /// every span's history and compute the forces. `points` are the belt points in order (world
    /// frame \[m\]); `length_rates[k]` is `dL_k/dt` [m/s], used only by a rate-dependent law. Writes
    /// into `forces[i]` the belt's force on the body carrying `points[i]` (world frame \[N\]) and
    /// returns the end and largest tensions. Coincident neighbouring points contribute no direction.
    ///
    /// # Panics
    /// If the slice lengths do not match the belt (a programming error, not an input error).
    pub fn step(
        &self,
        st: &mut BeltState,
        points: &[Vector3<f64>],
        length_rates: &[f64],
        forces: &mut [Vector3<f64>],
    ) -> BeltTensions {
        self.step_on_surfaces(st, points, &[], length_rates, forces)
    }

    /// [`step`](Self::step) with `normals[i]` the outward surface normal at point `i` (world frame,
    /// any positive length; `None` where the point is not on a surface), so that points that may
    /// lift off ([`lifts`](Self::lifts)) leave and rejoin the belt (module documentation). An empty
    /// `normals` keeps every point in play. Points out of play receive no force.
    ///
    /// # Panics
    /// If the slice lengths do not match the belt.
    pub fn step_on_surfaces(
        &self,
        st: &mut BeltState,
        points: &[Vector3<f64>],
        normals: &[Option<Vector3<f64>>],
        length_rates: &[f64],
        forces: &mut [Vector3<f64>],
    ) -> BeltTensions {
        let m = self.span_count();
        assert!(
            points.len() == m + 1 && forces.len() == m + 1 && length_rates.len() == m,
            "one point and force slot per belt point, one rate per span"
        );
        assert!(normals.is_empty() || normals.len() == m + 1, "no normals, or one per point");
        self.update_play(st, points, normals);
        if !st.started {
            st.started = true;
            if !self.carried_reference && st.play.iter().any(|&p| !p) {
                self.initial_reference_in_play(st, points);
            }
        }
        let all_in_play = st.play.iter().all(|&p| p);
        if !all_in_play || st.play != st.in_play {
            self.merge_spans(st, points, length_rates);
        }
        let (eff, eff_rate) = (std::mem::take(&mut st.eff), std::mem::take(&mut st.eff_rate));
        let (points, length_rates) =
            if all_in_play { (points, length_rates) } else { (&eff[..], &eff_rate[..]) };
        for k in 0..m {
            let d = points[k + 1] - points[k];
            st.length[k] = d.norm();
            st.dir[k] = d.try_normalize(0.0).unwrap_or_else(Vector3::zeros);
        }
        for (si, sec) in self.sections.iter().enumerate() {
            if sec.frictionless {
                self.closed_form(st, si, sec, length_rates);
            } else {
                for k in sec.first..sec.end {
                    st.rate[k] = length_rates[k] / st.reference_m[k];
                }
                self.balance(st, sec);
                for k in sec.first..sec.end {
                    let e = st.length[k] / st.reference_m[k] - 1.0;
                    st.strain[k] = e;
                    st.tension_n[k] = self.law.step(&mut st.history[k], e, st.rate[k]);
                }
            }
        }
        forces.iter_mut().for_each(|f| *f = Vector3::zeros());
        for k in 0..m {
            if st.length[k] > 0.0 {
                let f = st.tension_n[k] * st.dir[k];
                forces[k] += f;
                forces[k + 1] -= f;
            }
        }
        // a point out of play carries no force: the equal, collinear tensions of its two sub-spans
        // cancel there up to the balance's tolerance, and that remainder is dropped
        for (f, &p) in forces.iter_mut().zip(&st.play) {
            if !p {
                *f = Vector3::zeros();
            }
        }
        std::mem::swap(&mut st.in_play, &mut st.play);
        (st.eff, st.eff_rate) = (eff, eff_rate);
        BeltTensions {
            end1: st.tension_n[0],
            end2: st.tension_n[m - 1],
            max: st.tension_n.iter().fold(0.0, |a, &t| a.max(t)),
        }
    }

    /// Decide which points are in play this step (`st.play`): ATB's stack walk (module
    /// documentation). Without normals every point is in play.
    fn update_play(&self, st: &mut BeltState, points: &[Vector3<f64>], normals: &[Option<Vector3<f64>>]) {
        st.play.iter_mut().for_each(|p| *p = true);
        if normals.is_empty() || !self.lifts.iter().any(|&l| l) {
            return;
        }
        st.stack.clear();
        st.stack.push(0);
        for k in 1..points.len() {
            while st.stack.len() >= 2 {
                let (prev, top) = (st.stack[st.stack.len() - 2], st.stack[st.stack.len() - 1]);
                let Some(n) = normals[top].filter(|_| self.lifts[top]) else { break };
                let (Some(u_in), Some(u_out)) = (
                    (points[top] - points[prev]).try_normalize(0.0),
                    (points[k] - points[top]).try_normalize(0.0),
                ) else {
                    break;
                };
                if n.dot(&(u_out - u_in)) >= 0.0 {
                    st.stack.pop();
                } else {
                    break;
                }
            }
            st.stack.push(k);
        }
        st.play.iter_mut().for_each(|p| *p = false);
        for &i in &st.stack {
            st.play[i] = true;
        }
    }

    /// At the first step, when points are already out of play and the reference lengths come from
    /// the t = 0 geometry: as ATB's first `HBPLAY`, the belt's material is the length of the in-play
    /// polyline (each merged span its straight length), scaled by `1 + slack / sum` of those lengths,
    /// shared inside a merged span as the spans it replaces were. The sections' totals follow.
    fn initial_reference_in_play(&self, st: &mut BeltState, points: &[Vector3<f64>]) {
        let n = points.len();
        let mut chords = 0.0;
        let mut a = 0;
        for c in 1..n {
            if st.play[c] {
                chords += (points[c] - points[a]).norm();
                a = c;
            }
        }
        let scale = 1.0 + self.slack / chords;
        let mut a = 0;
        for c in 1..n {
            if st.play[c] {
                let target = (points[c] - points[a]).norm() * scale;
                let old: f64 = st.reference_m[a..c].iter().sum();
                for k in a..c {
                    st.reference_m[k] *= target / old;
                }
                a = c;
            }
        }
        st.in_play.copy_from_slice(&st.play);
        for (total, sec) in st.section_total_m.iter_mut().zip(&self.sections) {
            *total = st.reference_m[sec.first..sec.end].iter().sum();
        }
    }

    /// With some points out of play: re-share the reference length of every span a point returned
    /// into (in proportion to the new spans' lengths, keeping the proportions inside each new span),
    /// then place the points as the spans see them (`st.eff`: out-of-play points on the straight line
    /// between their in-play neighbours, at their fraction of the merged reference length) and share
    /// each merged span's length rate among its sub-spans (`st.eff_rate`).
    fn merge_spans(&self, st: &mut BeltState, points: &[Vector3<f64>], length_rates: &[f64]) {
        let n = points.len();
        // spans of last step's in-play list that now contain a returned point
        let mut a = 0;
        for c in 1..n {
            if !st.in_play[c] {
                continue;
            }
            if (a + 1..c).any(|j| st.play[j]) {
                let total: f64 = st.reference_m[a..c].iter().sum();
                let mut chord = 0.0;
                let mut s0 = a;
                for j in a + 1..=c {
                    if st.play[j] {
                        chord += (points[j] - points[s0]).norm();
                        s0 = j;
                    }
                }
                if chord > 0.0 {
                    let mut s0 = a;
                    for j in a + 1..=c {
                        if st.play[j] {
                            let share = total * (points[j] - points[s0]).norm() / chord;
                            let old: f64 = st.reference_m[s0..j].iter().sum();
                            for k in s0..j {
                                st.reference_m[k] = if old > 0.0 {
                                    st.reference_m[k] * share / old
                                } else {
                                    share / (j - s0) as f64
                                };
                            }
                            s0 = j;
                        }
                    }
                }
            }
            a = c;
        }
        let mut a = 0;
        st.eff[0] = points[0];
        for c in 1..n {
            if !st.play[c] {
                continue;
            }
            st.eff[c] = points[c];
            let total: f64 = st.reference_m[a..c].iter().sum();
            let rate: f64 = length_rates[a..c].iter().sum();
            let mut before = 0.0;
            for k in a..c {
                if k > a {
                    st.eff[k] = points[a] + (before / total) * (points[c] - points[a]);
                }
                before += st.reference_m[k];
                st.eff_rate[k] = rate * st.reference_m[k] / total;
            }
            a = c;
        }
    }

    /// A frictionless section: equal strain `(sum L - sum B) / sum B` in every span, reference
    /// lengths shared in proportion to the span lengths (when the section has any length).
    fn closed_form(&self, st: &mut BeltState, si: usize, sec: &Section, length_rates: &[f64]) {
        let (a, b) = (sec.first, sec.end);
        let total = st.section_total_m[si];
        let length: f64 = st.length[a..b].iter().sum();
        let e = (length - total) / total;
        let rate = if e > 0.0 { length_rates[a..b].iter().sum::<f64>() / total } else { 0.0 };
        for k in a..b {
            if length > 0.0 {
                st.reference_m[k] = st.length[k] * (total / length);
            }
            st.strain[k] = e;
            st.tension_n[k] = self.law.step(&mut st.history[k], e, rate);
        }
    }

    /// Tension [N] of span `k` at strain `e` [-], from the span's history at the step's start (the
    /// history is not advanced) and this step's strain rate.
    fn tension_of_strain(&self, st: &BeltState, k: usize, e: f64) -> f64 {
        let mut h = st.history[k];
        self.law.step(&mut h, e, st.rate[k])
    }

    /// The reference length [m] at which span `k` carries tension `target` [N] (`>= 0`; history at
    /// the step's start): `L_k / (1 + e)` with `e` the smallest strain whose tension exceeds `target`
    /// (for `target = 0`, the strain where the tension starts to rise). The law's tension rises with
    /// strain, so this is a root bracketed between 0 and a growing upper strain (Illinois: regula
    /// falsi kept two-sided, bisection where the tension is flat); 0 for a span of zero length, and
    /// the span's length over 1e4 when the law never reaches `target`.
    fn reference_for(&self, st: &BeltState, k: usize, target: f64) -> f64 {
        let l = st.length[k];
        if l == 0.0 {
            return 0.0;
        }
        let g = |e: f64| self.tension_of_strain(st, k, e) - target;
        if target == 0.0 && g(1e-14) > 0.0 {
            return l / (1.0 + 1e-14);
        }
        let (mut lo, mut glo) = (0.0, g(0.0).min(0.0));
        let mut hi = (2.0 * st.strain[k]).max(1e-4);
        let mut ghi = g(hi);
        while ghi <= 0.0 {
            (lo, glo) = (hi, ghi);
            hi *= 4.0;
            if hi > 1e4 {
                return l / (1.0 + hi);
            }
            ghi = g(hi);
        }
        let ftol = if target > 0.0 { 1e-15 * target } else { -1.0 };
        let e = match illinois(g, (lo, glo), (hi, ghi), ftol) {
            Ok(root) => root,
            Err((_, hi)) if target == 0.0 => hi,
            Err((lo, hi)) => 0.5 * (lo + hi),
        };
        l / (1.0 + e)
    }

    /// Solve one cluster, spans `c0 .. c1` joined by slipping points with tension ratios
    /// `T_k = tau pi_k` (`pi` in `st.pi`), its total reference length `S` fixed (its end points
    /// stick or are locked): the first span's tension `tau` with `sum_k B_k(tau pi_k) = S`, `B_k(T)`
    /// from [`reference_for`](Self::reference_for), falling in `tau`. If even `tau -> 0` needs no more
    /// than `S` (the cluster is slack) every span is set just slack or left as it was: spans that
    /// would be taut get the length where tension starts, taken from the slack ones in proportion
    /// to their spare length. Leaves `b_try`, `t_try` and the slack flags.
    fn solve_cluster(&self, st: &mut BeltState, c0: usize, c1: usize) {
        let total: f64 = st.reference_m[c0..c1].iter().sum();
        if c1 - c0 == 1 {
            st.b_try[c0] = st.reference_m[c0];
            st.t_try[c0] = self.tension_of_strain(st, c0, st.length[c0] / st.b_try[c0] - 1.0);
            st.slack[c0] = false;
            return;
        }
        let mut g0 = 0.0;
        for k in c0..c1 {
            st.b_try[k] = self.reference_for(st, k, 0.0);
            g0 += st.b_try[k];
        }
        if total >= g0 {
            let need: f64 = (c0..c1).map(|k| (st.b_try[k] - st.reference_m[k]).max(0.0)).sum();
            let spare: f64 = (c0..c1).map(|k| (st.reference_m[k] - st.b_try[k]).max(0.0)).sum();
            for k in c0..c1 {
                let (b0, bz) = (st.reference_m[k], st.b_try[k]);
                st.b_try[k] = if b0 < bz {
                    bz
                } else if spare > 0.0 {
                    b0 - need * (b0 - bz) / spare
                } else {
                    b0
                };
                st.slack[k] = true;
            }
        } else {
            let sum_at = |st: &BeltState, tau: f64| {
                (c0..c1).map(|k| self.reference_for(st, k, tau * st.pi[k])).sum::<f64>() - total
            };
            let (mut lo, mut glo) = (0.0, g0 - total);
            let mut hi = (c0..c1)
                .map(|k| self.tension_of_strain(st, k, st.length[k] / st.reference_m[k] - 1.0) / st.pi[k])
                .fold(0.0, f64::max)
                .max(1.0);
            let mut ghi = sum_at(st, hi);
            while ghi > 0.0 && hi < 1e300 {
                (lo, glo) = (hi, ghi);
                hi *= 4.0;
                ghi = sum_at(st, hi);
            }
            let tau = match illinois(|tau| -sum_at(st, tau), (lo, -glo), (hi, -ghi), 1e-16 * total) {
                Ok(root) => root,
                Err((lo, hi)) => 0.5 * (lo + hi),
            };
            for k in c0..c1 {
                st.b_try[k] = self.reference_for(st, k, tau * st.pi[k]);
                st.slack[k] = false;
            }
            // the cluster's material is conserved exactly: round-off goes to its last span
            let drift = st.b_try[c0..c1].iter().sum::<f64>() - total;
            st.b_try[c1 - 1] -= drift;
        }
        for k in c0..c1 {
            st.t_try[k] = self.tension_of_strain(st, k, st.length[k] / st.b_try[k] - 1.0);
        }
    }

    /// Solve the friction balance of a section with friction (see the module documentation) by an
    /// active set over the points: given which points stick and which slip (and which way), the
    /// spans between sticking points form clusters solved exactly by
    /// [`solve_cluster`](Self::solve_cluster); then a slipping point whose slip came out the wrong
    /// way sticks, and a sticking point whose friction limit is exceeded slips. Repeat until nothing
    /// changes (all changes at once at first; one at a time, the worst first, if that does not settle).
    /// Leaves the new reference lengths in `st.reference_m` and the span tensions in `st.t_try`.
    fn balance(&self, st: &mut BeltState, sec: &Section) {
        let (a, b) = (sec.first, sec.end);
        for j in a + 1..b {
            let mu = match self.friction[j] {
                PointFriction::Coulomb { mu } => mu,
                PointFriction::Locked => unreachable!("sections end at locked points"),
            };
            let cos = st.dir[j - 1].dot(&st.dir[j]).clamp(-1.0, 1.0);
            let straight = st.length[j - 1] == 0.0 || st.length[j] == 0.0;
            let (c, s) =
                if straight { (1.0, 0.0) } else { (((1.0 + cos) / 2.0).sqrt(), ((1.0 - cos) / 2.0).sqrt()) };
            st.p[j] = c - mu * s;
            st.q[j] = c + mu * s;
        }
        let n = b - a;
        let mut converged = false;
        for iteration in 0..6 * n + 20 {
            let one_at_a_time = iteration >= 2 * n + 5;
            let mut c0 = a;
            for j in a + 1..=b {
                if j == b || st.mode[j] == Mode::Stick {
                    st.pi[c0] = 1.0;
                    for k in c0 + 1..j {
                        st.pi[k] = st.pi[k - 1]
                            * if st.mode[k] == Mode::Forward { st.q[k] / st.p[k] } else { st.p[k] / st.q[k] };
                    }
                    self.solve_cluster(st, c0, j);
                    c0 = j;
                }
            }
            let tol = (TOL_REL * st.t_try[a..b].iter().fold(0.0f64, |x, &t| x.max(t))).max(TOL_ABS_N);
            let (mut y, mut worst, mut worst_j) = (0.0, 0.0, None);
            for j in a + 1..b {
                y += st.reference_m[j - 1] - st.b_try[j - 1];
                let (t0, t1) = (st.t_try[j - 1], st.t_try[j]);
                let inside_slack = st.slack[j - 1] && st.slack[j];
                let (new, excess) = match st.mode[j] {
                    Mode::Forward if y < 0.0 && !inside_slack => (Mode::Stick, f64::INFINITY),
                    Mode::Back if y > 0.0 && !inside_slack => (Mode::Stick, f64::INFINITY),
                    Mode::Stick if st.p[j] * t1 - st.q[j] * t0 > tol => {
                        (Mode::Forward, st.p[j] * t1 - st.q[j] * t0)
                    }
                    Mode::Stick if st.p[j] * t0 - st.q[j] * t1 > tol => {
                        (Mode::Back, st.p[j] * t0 - st.q[j] * t1)
                    }
                    m => (m, 0.0),
                };
                if new != st.mode[j] {
                    if one_at_a_time {
                        if excess > worst {
                            (worst, worst_j) = (excess, Some((j, new)));
                        }
                    } else {
                        st.mode[j] = new;
                        worst_j = Some((j, new));
                    }
                }
            }
            match worst_j {
                None => {
                    converged = true;
                    break;
                }
                Some((j, new)) if one_at_a_time => st.mode[j] = new,
                Some(_) => {}
            }
        }
        if !converged {
            st.unconverged_steps += 1;
        }
        st.reference_m[a..b].copy_from_slice(&st.b_try[a..b]);
    }
}

/// Root of a nondecreasing `f` in `(lo, hi)` from the bracket `(lo, f(lo) <= 0)`, `(hi, f(hi) >= 0)`:
/// Illinois (regula falsi, halving the value at an end kept twice in a row) while `f(lo) < 0`,
/// bisection while `f` is still 0 at `lo`. `Ok(x)` once `|f(x)| <= ftol`; otherwise `Err` with the
/// bracket shrunk to round-off (`f <= 0` at its low end, `f > 0` at its high end).
fn illinois(
    f: impl Fn(f64) -> f64,
    (mut lo, mut flo): (f64, f64),
    (mut hi, mut fhi): (f64, f64),
    ftol: f64,
) -> std::result::Result<f64, (f64, f64)> {
    let mut side = 0;
    for _ in 0..200 {
        let falsi = (lo * fhi - hi * flo) / (fhi - flo);
        let x = if flo < 0.0 && falsi > lo && falsi < hi { falsi } else { 0.5 * (lo + hi) };
        if x <= lo || x >= hi {
            break;
        }
        let fx = f(x);
        if fx.abs() <= ftol {
            return Ok(x);
        }
        if fx > 0.0 {
            (hi, fhi) = (x, fx);
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        } else {
            (lo, flo) = (x, fx);
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    Err((lo, hi))
}
