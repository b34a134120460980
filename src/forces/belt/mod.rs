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
//! ([`BeltLaw::with_surfaces`]) **lifts off** when the belt no longer bends into the surface there:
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
//!
//! ## Files
//! The types are here; their methods by concept: `construct` (a belt's checks, accessors and
//! initial state), `step` (one step: lengths, section solves, forces, commit), `lift_off` (which
//! points are in play, merged spans), `balance` (a section's friction balance: closed form or
//! active set of sticking and slipping points) and `cluster` (the tension of one cluster of spans
//! joined by slipping points, and its root finder).

mod balance;
mod cluster;
mod construct;
mod lift_off;
mod step;

use nalgebra::{Matrix3, Vector3};

use crate::forces::contact::{ContactState, ForceLaw, Trial};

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
pub struct BeltLaw {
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
/// Create it with [`BeltLaw::initial_state`].
#[derive(Debug, Clone, PartialEq)]
pub struct BeltState {
    /// Reference length of each span [m].
    reference_m: Vec<f64>,
    /// Total reference length of each section [m], conserved exactly.
    section_total_m: Vec<f64>,
    /// Loading history of each span, in strain.
    history: Vec<ContactState>,
    /// Scratch: each span's history prepared for this step's trial strains (the friction balance).
    trial: Vec<Trial>,
    /// Scratch: each span's tension \[N\] at the strains its reference-length searches try first
    /// (0, a tiny strain, the first upper strain), this step.
    bracket_n: Vec<[f64; 3]>,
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
