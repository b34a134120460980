//! The 1 g settle: run the occupant in the stationary seat until it comes to rest, then rebuild the
//! assembly in the settled posture so that every pulse run (and every time step or joint method being
//! compared) starts from the same state. t = 0 of the pulse run is the end of the settle.
//!
//! The settle reports whether the occupant reached rest ([`SettleReport`]); a settle that ends at
//! `settle_max_s` with the occupant still moving is an error for `simulate` unless the user allows it
//! ([`SettleReport::require_rest`]). `settle_s = 0` skips the settle: the run starts from the initial
//! posture at rest.

use nalgebra::{UnitQuaternion, Vector3};
use serde::Serialize;

use crate::engine::run::{run, Settings};
use crate::model::assembly::desc::AssemblyDesc;
use crate::model::assembly::Assembly;
use crate::model::seat_motion::SeatMotion;
use crate::scenario::build::Scenario;
use crate::scenario::provenance::sha256_hex;
use crate::spec::choice::{JointMethod, PlaneOwner};
use crate::{Error, Result};

/// How well the occupant settled.
#[derive(Debug, Clone, Serialize)]
pub struct SettleStats {
    /// Settle duration \[s\].
    pub settle_s: f64,
    /// Extra settle damping rate [1/s].
    pub settle_damping_per_s: f64,
    /// Largest whole-body C.G. speed relative to the seat over the check window after the settle [m/s].
    pub cg_speed_m_s: f64,
    /// Largest body C.G. speed over the check window [m/s].
    pub max_body_speed_m_s: f64,
    /// The body that reached `max_body_speed_m_s`.
    pub fastest_body: String,
    /// Body weight `M |g|` \[N\].
    pub weight_n: f64,
    /// Magnitude of the total support (seat planes, floor and belts), mean over the check window \[N\].
    pub support_n: f64,
    /// `|support + M g| / (M |g|)`: 0 when the seat, floor and belts carry exactly the weight.
    pub support_error: f64,
    /// Share of the support carried by the aircraft floor and pedals, along gravity [-].
    pub floor_share: f64,
    /// Largest joint gap after the settle, before re-posing \[m\].
    pub max_joint_gap_m: f64,
}

/// Whole-body C.G. speed below which the occupant counts as at rest [m/s].
pub const REST_CG_SPEED: f64 = 0.5e-3;
/// Largest single-body speed allowed at rest [m/s].
pub const REST_BODY_SPEED: f64 = 5e-3;
/// Length of the check window after each settle chunk \[s\].
pub const CHECK_S: f64 = 0.05;
/// Length of each extra settle chunk when the first settle did not bring the occupant to rest \[s\].
pub const SETTLE_CHUNK_S: f64 = 0.25;

/// The rest criterion, in words.
pub fn rest_criterion() -> String {
    format!(
        "whole-body C.G. speed <= {} mm/s and every body <= {} mm/s over a {} s check window with the settle damping off",
        REST_CG_SPEED * 1e3,
        REST_BODY_SPEED * 1e3,
        CHECK_S
    )
}

/// The outcome of the settle.
#[derive(Debug, Clone, Serialize)]
pub struct SettleReport {
    /// Whether a settle ran (`false` when `settle_s = 0`: the pulse run starts from the initial posture
    /// at rest, not from equilibrium with the seat).
    pub ran: bool,
    /// Whether the occupant reached rest by [`rest_criterion`] (`false` when no settle ran).
    pub reached_rest: bool,
    /// The rest criterion.
    pub criterion: String,
    /// One line: `no settle`, `at rest after ...` or `not at rest after ...`, with the values reached.
    pub verdict: String,
    /// Settle time spent \[s\] (0 without a settle).
    pub settle_s: f64,
    /// Statistics of the last check window (`None` without a settle).
    pub stats: Option<SettleStats>,
}

/// The rest criteria `st` fails, each as `value > limit`.
fn failures(st: &SettleStats) -> Vec<String> {
    let mut out = Vec::new();
    if st.cg_speed_m_s > REST_CG_SPEED {
        out.push(format!(
            "whole-body C.G. speed {:.2} mm/s > {:.2} mm/s",
            st.cg_speed_m_s * 1e3,
            REST_CG_SPEED * 1e3
        ));
    }
    if st.max_body_speed_m_s > REST_BODY_SPEED {
        out.push(format!(
            "body {} speed {:.2} mm/s > {:.2} mm/s",
            st.fastest_body,
            st.max_body_speed_m_s * 1e3,
            REST_BODY_SPEED * 1e3
        ));
    }
    out
}

impl SettleReport {
    /// The report of a skipped settle.
    fn skipped() -> SettleReport {
        SettleReport {
            ran: false,
            reached_rest: false,
            criterion: rest_criterion(),
            verdict: "no settle (settle_s = 0): the pulse run starts from the initial posture at rest, not from equilibrium with the seat".into(),
            settle_s: 0.0,
            stats: None,
        }
    }

    /// The report of a settle that ended with `st`.
    fn of(st: SettleStats) -> SettleReport {
        let f = failures(&st);
        let verdict = if f.is_empty() {
            format!(
                "at rest after {:.2} s: whole-body C.G. speed {:.2} mm/s <= {:.2} mm/s, fastest body {} {:.2} mm/s <= {:.2} mm/s",
                st.settle_s,
                st.cg_speed_m_s * 1e3,
                REST_CG_SPEED * 1e3,
                st.fastest_body,
                st.max_body_speed_m_s * 1e3,
                REST_BODY_SPEED * 1e3
            )
        } else {
            format!("{} after {:.2} s", f.join(", "), st.settle_s)
        };
        SettleReport {
            ran: true,
            reached_rest: f.is_empty(),
            criterion: rest_criterion(),
            verdict,
            settle_s: st.settle_s,
            stats: Some(st),
        }
    }

    /// `Err(Error::Unsettled)` when a settle ran and did not reach rest and `allow` is false; otherwise
    /// the note the run summary should carry (a warning when an unsettled run was allowed, the
    /// "no settle" statement when none ran), or `None` when the occupant is at rest.
    pub fn require_rest(&self, allow: bool) -> Result<Option<String>> {
        match (self.ran, self.reached_rest) {
            (false, _) => Ok(Some(self.verdict.clone())),
            (true, true) => Ok(None),
            (true, false) if allow => Ok(Some(format!(
                "WARNING: the settle did not reach rest ({}); run anyway (allow_unsettled)",
                self.verdict
            ))),
            (true, false) => Err(Error::Unsettled(format!(
                "{} (raise settle_max_s, or allow it with --allow-unsettled)",
                self.verdict
            ))),
        }
    }
}

/// How the settle relaxes the occupant before each exact check: the time step and damping rate of
/// the damped relaxation run. The check that follows always runs at the scenario's own step with the
/// damping off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relaxation {
    /// Time step of the relaxation \[s\].
    pub dt_s: f64,
    /// Extra damping rate during the relaxation [1/s] (mass- and inertia-proportional, relative to
    /// the seat: it does not move the equilibrium).
    pub damping_per_s: f64,
}

/// Time step of the damped relaxation \[s\] when the scenario's own step is finer.
pub const RELAX_DT_S: f64 = 5e-4;

impl Relaxation {
    /// The relaxation the settle of `sc` uses: [`RELAX_DT_S`] (or the scenario's step if coarser)
    /// and the scenario's settle damping.
    pub fn of(sc: &Scenario) -> Relaxation {
        Relaxation { dt_s: RELAX_DT_S.max(sc.settings.dt), damping_per_s: sc.settings.settle_damping }
    }
}

/// The engine settings the settle of `sc` runs with: the scenario's, with the multibody joint method
/// when the posture is held (the locked occupant is then one rigid multibody, exactly rigid; locked
/// impulse joints hold it only to their solver tolerance, and the ringing that leaves keeps the
/// head and feet above the rest speeds on the ACES II seat's stiff head pad and floor).
fn settle_settings(sc: &Scenario) -> Settings {
    let method = if sc.hold_during_settle { JointMethod::Multibody } else { sc.settings.method };
    Settings { method, ..sc.settings }
}

/// What the settle changes in an assembly: the settled posture (body poses, re-chained through the
/// joints), the joint frames of the initial posture (kept as the joint springs' neutral), and each
/// belt's settled span reference lengths.
#[derive(Debug, Clone, PartialEq)]
struct SettledPose {
    /// Per body: C.G. position (engine frame \[m\]) and orientation.
    bodies: Vec<(Vector3<f64>, UnitQuaternion<f64>)>,
    /// Per joint: the child's joint frame.
    frames_in_child: Vec<UnitQuaternion<f64>>,
    /// Per belt: span reference lengths \[m\] (empty when the belts were off during the settle).
    belt_reference_m: Vec<Vec<f64>>,
    /// Fit every belt to the settled posture ([`fit_belts`]): the belts were off during the settle.
    refit_belts: bool,
}

impl SettledPose {
    /// `desc` in this pose.
    fn apply(&self, desc: &mut AssemblyDesc) -> Result<()> {
        for (b, (x, q)) in desc.bodies.iter_mut().zip(&self.bodies) {
            b.position = *x;
            b.orientation = *q;
        }
        for (jd, f) in desc.joints.iter_mut().zip(&self.frames_in_child) {
            jd.frame_in_child = Some(*f);
        }
        if self.refit_belts {
            fit_belts(desc)?;
        }
        for (b, r) in desc.belts.iter_mut().zip(&self.belt_reference_m) {
            b.belt = b.belt.clone().with_initial_reference(r.clone())?;
        }
        Ok(())
    }
}

/// The harness fitted to `desc`'s posture, as a seat test fits it once the occupant is seated: each
/// belt's span lengths measured through its points in this posture (straight spans, the body points
/// on their ellipsoids as the seat file routes them), its reference lengths from them and the seat's
/// slack or pretension ([`BeltLaw::refitted`](crate::forces::belt::BeltLaw::refitted)).
fn fit_belts(desc: &mut AssemblyDesc) -> Result<()> {
    let mut fitted = Vec::with_capacity(desc.belts.len());
    for b in &desc.belts {
        let xs =
            b.points.iter().map(|p| desc.belt_point_m(p)).collect::<Option<Vec<_>>>().ok_or_else(|| {
                Error::Numerical(format!("belt {}: a point's seat anchor or body is missing", b.name))
            })?;
        let spans = crate::forces::belt::BeltLaw::span_lengths(&xs);
        fitted.push(
            b.belt.refitted(spans).map_err(|e| {
                Error::Numerical(format!("fitting belt {} to the seated occupant: {e}", b.name))
            })?,
        );
    }
    for (b, f) in desc.belts.iter_mut().zip(fitted) {
        b.belt = f;
    }
    Ok(())
}

/// The outcome of a settle, to apply to every scenario that shares its pre-pulse configuration
/// ([`settle_key`]).
#[derive(Debug, Clone)]
pub struct Settled {
    /// The settled pose (`None` when no settle ran).
    pose: Option<SettledPose>,
    /// The settle's report.
    pub report: SettleReport,
}

impl Settled {
    /// `sc` rebuilt in the settled posture (no further settle: `settings.settle_s = 0`); `sc` itself
    /// when no settle ran. `sc` must share the settle's [`settle_key`].
    pub fn apply(&self, sc: &Scenario) -> Result<Scenario> {
        let Some(pose) = &self.pose else { return Ok(sc.clone()) };
        let mut desc = sc.assembly.desc().clone();
        pose.apply(&mut desc)?;
        let mut out = sc.clone();
        out.assembly = Assembly::new(desc)
            .map_err(|e| Error::Numerical(format!("re-posing after the settle failed: {e}")))?;
        out.settings.settle_s = 0.0;
        if pose.refit_belts {
            for b in &out.assembly.desc().belts {
                out.notes.push(format!(
                    "harness belt `{}` fitted to the seated occupant: {:.1} mm through its {} points in the settled posture, slack {:+.1} mm (negative: pretension by length)",
                    b.name,
                    b.belt.reference_length() * 1e3,
                    b.points.len(),
                    b.belt.slack * 1e3
                ));
            }
        }
        Ok(out)
    }
}

/// The settle's view of an assembly: a still seat, no wind, and every plane contact at its deepest
/// point (ATB's rho = 0: with the deck's point of application the GEBOD 50th's forearms keep rocking
/// on the side-seat planes' edges and never come to rest; the pulse run uses the scenario's contact
/// point again).
///
/// With `hold` every joint is locked ([`AssemblyDesc::hold_joints`]): the posture's angles are held,
/// the segment-segment contacts are off, and so is the harness (fitted after the settle).
fn still(desc: &AssemblyDesc, hold: bool) -> AssemblyDesc {
    let mut d = desc.clone();
    d.hold_joints = hold;
    if hold {
        // internal to the rigid body the locked occupant is: they cannot move its equilibrium, and
        // against the joint locks' solver tolerance they only make it ring
        d.ellipsoid_contacts.clear();
        // the harness is fitted once the occupant is seated (`fit_belts`), not before
        d.belts.clear();
    }
    d.motion = SeatMotion::stationary();
    d.wind = Vec::new();
    d.wind_pressures = Vec::new();
    d.plane_contacts.iter_mut().for_each(|c| c.rho = 0.0);
    d
}

/// A key (SHA-256, hex) of everything the settle of `sc` depends on: the still assembly (occupant,
/// posture, seat planes, contacts, belts, gravity: every number, bit for bit) and the settle
/// settings (time steps, settle time and damping, joint method, solver iterations, `max_settle_s`).
/// The pulse, the run's duration and the wind do not enter: scenarios that differ only in them
/// share one settle.
pub fn settle_key(sc: &Scenario, max_settle_s: f64) -> String {
    let s = &sc.settings;
    let text = format!(
        "{:?}\n{:?}\n{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
        still(sc.assembly.desc(), sc.hold_during_settle),
        Relaxation::of(sc),
        s.dt,
        s.settle_s,
        s.method,
        s.pgs_iterations,
        max_settle_s,
        (REST_CG_SPEED, REST_BODY_SPEED, CHECK_S, SETTLE_CHUNK_S)
    );
    sha256_hex(text.as_bytes())
}

/// Settle `sc` ([`settle_with`] with [`Relaxation::of`]); returns the scenario rebuilt in the
/// settled posture (no further settle) and the report.
pub fn settle(sc: &Scenario, max_settle_s: f64) -> Result<(Scenario, SettleReport)> {
    let s = settle_with(sc, max_settle_s, Relaxation::of(sc))?;
    Ok((s.apply(sc)?, s.report))
}

/// Settle `sc`: a damped relaxation (`relax`) for `settings.settle_s`, the re-pose, then the exact
/// check: the re-posed occupant, at rest, run at the scenario's step with the damping off for
/// [`CHECK_S`]; is it still at rest ([`REST_CG_SPEED`], [`REST_BODY_SPEED`]), and do the seat, floor
/// and belts carry its weight? If not, further [`SETTLE_CHUNK_S`] relaxations, each followed by its
/// check, until it is or `max_settle_s` is spent. The report is that of the last check (`settle_s` =
/// the total relaxation time). With `settings.settle_s = 0` nothing runs ("no settle").
///
/// A relaxation that diverges at `relax.dt_s` is rerun at the scenario's step.
pub fn settle_with(sc: &Scenario, max_settle_s: f64, relax: Relaxation) -> Result<Settled> {
    if sc.settings.settle_s == 0.0 {
        return Ok(Settled { pose: None, report: SettleReport::skipped() });
    }
    let a = &sc.assembly;
    let mut desc = still(a.desc(), sc.hold_during_settle);
    let mut chunk = sc.settings.settle_s;
    let mut total = 0.0;
    loop {
        // the relaxation, re-posed and checked; at the scenario's step if the coarse one diverges or
        // leaves a pin joint off its axis (beyond Assembly::new's 1e-4 rad)
        let attempt = |r: Relaxation| -> Result<(SettledPose, f64, AssemblyDesc, SettleStats)> {
            let (pose, gap) = relax_once(sc, &desc, chunk, r)?;
            let mut next = desc.clone();
            pose.apply(&mut next)?;
            let st = check(sc, &next)?;
            Ok((pose, gap, next, st))
        };
        let (pose, gap, next, mut st) = match attempt(relax) {
            Err(_) if relax.dt_s > sc.settings.dt => attempt(Relaxation { dt_s: sc.settings.dt, ..relax })?,
            r => r?,
        };
        desc = next;
        total += chunk;
        st.settle_s = total;
        st.max_joint_gap_m = gap;
        if failures(&st).is_empty() || total + SETTLE_CHUNK_S > max_settle_s + 1e-9 {
            return Ok(Settled { pose: Some(pose), report: SettleReport::of(st) });
        }
        chunk = SETTLE_CHUNK_S;
    }
}

/// One damped relaxation of the still assembly `desc` for `settle_s`: the pose it ends in and the
/// largest joint gap before re-chaining \[m\].
fn relax_once(
    sc: &Scenario,
    desc: &AssemblyDesc,
    settle_s: f64,
    relax: Relaxation,
) -> Result<(SettledPose, f64)> {
    let a = Assembly::new(desc.clone())?;
    let settings = Settings {
        dt: relax.dt_s,
        settle_s,
        settle_damping: relax.damping_per_s,
        duration_s: 0.0,
        record_every: 1,
        record_bodies: true,
        ..settle_settings(sc)
    };
    let r = run(&a, &settings)?;
    // re-pose: orientations as settled; positions re-chained from the root through the joints so the
    // joint points coincide exactly (removes the impulse-joint gaps, < 1e-6 m); the joint frames stay
    // those of the initial posture (the original assembly's)
    let mut bodies: Vec<(Vector3<f64>, UnitQuaternion<f64>)> =
        r.bodies.iter().map(|b| (b[0].position, b[0].rotation)).collect();
    // At the run's own step, a pin joint's child is also turned by the smallest rotation that lays
    // its hinge axis back on the parent's: an impulse joint holds the axes together only to its
    // solver tolerance, which for a heavy occupant can just exceed Assembly::new's 1e-4 rad (the 95th
    // male's knees: 1.007e-4 rad in the tower seat). Root to leaves, so each child is aligned with its
    // already aligned parent. The coarse relaxation is not aligned: its larger axis error (~3e-4 rad)
    // sends the settle to the run's step instead (see settle_with), as aligning it would start each
    // check from a pose the joint solver pulls apart again.
    let align = relax.dt_s <= sc.settings.dt;
    let joints = sc.assembly.joints();
    for &j in a.joint_order() {
        let (jr, jd) = (&joints[j], &desc.joints[j]);
        let (pp, pq) = bodies[jr.parent];
        if let (true, Some(axis)) = (align, jd.pin_axis) {
            let ap = pq * jd.frame_in_parent * axis;
            let ac = bodies[jr.child].1 * jr.frame_in_child * axis;
            if let Some(r) = UnitQuaternion::rotation_between_axis(&ac, &ap) {
                bodies[jr.child].1 = r * bodies[jr.child].1;
            }
        }
        let xp = pp + pq * jd.point_in_parent;
        let cq = bodies[jr.child].1;
        bodies[jr.child].0 = xp - cq * jd.point_in_child;
    }
    let pose = SettledPose {
        bodies,
        frames_in_child: joints.iter().map(|j| j.frame_in_child).collect(),
        belt_reference_m: r.belt_span_reference_m.iter().map(|b| b[0].clone()).collect(),
        refit_belts: desc.hold_joints,
    };
    Ok((pose, r.max_joint_gap_m[0]))
}

/// The exact check of the still, settled assembly `desc`: [`CHECK_S`] at the scenario's step and
/// joint method with the damping off, from rest. Speeds are the largest over the window; the support
/// is the window mean (stiff-contact vibration averages out).
fn check(sc: &Scenario, desc: &AssemblyDesc) -> Result<SettleStats> {
    let a = Assembly::new(desc.clone())?;
    let settings = Settings {
        settle_s: 0.0,
        duration_s: CHECK_S,
        record_every: 1,
        record_bodies: true,
        ..settle_settings(sc)
    };
    let r = run(&a, &settings)?;
    let m = a.total_mass();
    let g = desc.gravity;
    let ns = r.len() as f64;
    let support: Vector3<f64> = r.applied_force_n.iter().flat_map(|f| f.iter()).sum::<Vector3<f64>>() / ns;
    let floor: Vector3<f64> = r
        .plane_force_n
        .iter()
        .zip(&desc.seat.planes)
        .filter(|(_, p)| p.frame == PlaneOwner::Aircraft)
        .flat_map(|(f, _)| f.iter())
        .sum::<Vector3<f64>>()
        / ns;
    let gu = g.normalize();
    let fastest = r.bodies.iter().enumerate().fold((0, 0.0), |best, (b, ks)| {
        let v = ks.iter().map(|k| k.velocity.norm()).fold(0.0, f64::max);
        if v > best.1 {
            (b, v)
        } else {
            best
        }
    });
    Ok(SettleStats {
        settle_s: 0.0,
        settle_damping_per_s: sc.settings.settle_damping,
        cg_speed_m_s: r.cg_vel_m_s.iter().map(|v| v.norm()).fold(0.0, f64::max),
        max_body_speed_m_s: fastest.1,
        fastest_body: desc.bodies[fastest.0].name.clone(),
        weight_n: m * g.norm(),
        support_n: support.norm(),
        support_error: (support + m * g).norm() / (m * g.norm()),
        floor_share: -floor.dot(&gu) / (m * g.norm()),
        max_joint_gap_m: 0.0,
    })
}
