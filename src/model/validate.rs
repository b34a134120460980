//! Spec -> validated model: unit choice, conversion to SI, physical and structural checks.
//!
//! Every failure is an [`Error::Invalid`] naming the file, the dotted field path as written in the file
//! (e.g. `segments[3].weight_lb`) and what is wrong.

use std::collections::{HashMap, HashSet, VecDeque};

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::forces::joint_function::{FlexureFunction, FlexurePolynomials, FlexureTable};
use crate::model::body::*;
use crate::model::pulse::{ParametricPulse, Pulse, TablePulse};
use crate::spec::body::*;
use crate::units::{DEG, G, INCH, LBF, LBF_IN, LB_MASS};
use crate::{Error, Result};

/// The 15 segment names of the standard ATB human; seat files may refer to these and to the seat itself.
pub const ATB_SEGMENTS: [&str; 15] =
    ["LT", "CT", "UT", "N", "H", "RUL", "RLL", "RF", "LUL", "LLL", "LF", "RUA", "RLA", "LUA", "LLA"];

/// Name of the root segment.
pub const ROOT: &str = "LT";

/// lbf s^2 in -> kg m^2 (the same number as lbf in -> N m).
const LB_IN_S2: f64 = LBF_IN;

/// Something a unit factor can scale and whose finiteness can be checked.
trait Scalable: Copy {
    fn scaled(self, k: f64) -> Self;
    fn finite(&self) -> bool;
}

impl Scalable for f64 {
    fn scaled(self, k: f64) -> Self {
        self * k
    }
    fn finite(&self) -> bool {
        self.is_finite()
    }
}

impl Scalable for V3 {
    fn scaled(self, k: f64) -> Self {
        self.map(|x| x * k)
    }
    fn finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

impl Scalable for [V3; 3] {
    fn scaled(self, k: f64) -> Self {
        self.map(|v| v.scaled(k))
    }
    fn finite(&self) -> bool {
        self.iter().all(Scalable::finite)
    }
}

/// A value picked from a deck-unit / SI pair: the SI value and the field it came from.
struct Picked<T> {
    si: T,
    field: String,
}

/// Validation context: the file name and helpers that build errors for it.
struct Ctx<'a> {
    file: &'a str,
}

impl Ctx<'_> {
    fn err(&self, field: impl Into<String>, msg: impl Into<String>) -> Error {
        Error::invalid(self.file, field, msg)
    }

    /// Exactly one of `(us_name, us)` (deck units, multiplied by `k`) and `(si_name, si)` must be given, finite.
    fn pick<T: Scalable>(
        &self,
        path: &str,
        us: (&str, Option<T>),
        k: f64,
        si: (&str, Option<T>),
    ) -> Result<Picked<T>> {
        let (field, value) =
            match (us.1, si.1) {
                (Some(v), None) => (us.0, v.scaled(k)),
                (None, Some(v)) => (si.0, v),
                (Some(_), Some(_)) => {
                    return Err(self
                        .err(format!("{path}{}", us.0), format!("give `{}` or `{}`, not both", us.0, si.0)))
                }
                (None, None) => {
                    return Err(self
                        .err(format!("{path}{}", si.0), format!("missing: give `{}` or `{}`", us.0, si.0)))
                }
            };
        let field = format!("{path}{field}");
        if !value.finite() {
            return Err(self.err(field, "must be finite"));
        }
        Ok(Picked { si: value, field })
    }

    /// Like [`Self::pick`] with a default of zero when neither is given.
    fn pick_or_zero(
        &self,
        path: &str,
        us: (&str, Option<f64>),
        k: f64,
        si: (&str, Option<f64>),
    ) -> Result<Picked<f64>> {
        if us.1.is_none() && si.1.is_none() {
            return Ok(Picked { si: 0.0, field: format!("{path}{}", si.0) });
        }
        self.pick(path, us, k, si)
    }

    fn non_negative(&self, p: Picked<f64>) -> Result<f64> {
        if p.si < 0.0 {
            return Err(self.err(p.field, format!("must be >= 0, got {}", p.si)));
        }
        Ok(p.si)
    }

    fn finite(&self, field: impl Into<String>, v: &[f64]) -> Result<()> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(self.err(field, "must be finite"))
        }
    }

    fn rotation(&self, field: &str, ypr_deg: V3) -> Result<Rotation3<f64>> {
        self.finite(field, &ypr_deg)?;
        let r = Rotation3::from_euler_angles(ypr_deg[2] * DEG, ypr_deg[1] * DEG, ypr_deg[0] * DEG);
        let m = r.matrix();
        if (m.transpose() * m - Matrix3::identity()).norm() > 1e-9 || m.determinant() < 0.0 {
            return Err(self.err(field, "does not give an orthonormal right-handed rotation"));
        }
        Ok(r)
    }
}

fn vec3(v: V3) -> Vector3<f64> {
    Vector3::from(v)
}

fn ellipsoid(ctx: &Ctx, path: &str, e: &EllipsoidSpec, orientation: Rotation3<f64>) -> Result<Ellipsoid> {
    let axes = ctx.pick(path, ("semi_axes_in", e.semi_axes_in), INCH, ("semi_axes_m", e.semi_axes_m))?;
    if let Some(a) = axes.si.iter().find(|a| **a <= 0.0) {
        return Err(ctx.err(axes.field, format!("semi-axes must be > 0, got {a} m")));
    }
    let centre = ctx.pick(path, ("centre_in", e.centre_in), INCH, ("centre_m", e.centre_m))?;
    Ok(Ellipsoid { semi_axes_m: vec3(axes.si), centre_m: vec3(centre.si), orientation })
}

fn segment(ctx: &Ctx, path: &str, s: &SegmentSpec) -> Result<Segment> {
    let mass = ctx.pick(path, ("weight_lb", s.weight_lb), LB_MASS, ("mass_kg", s.mass_kg))?;
    if mass.si <= 0.0 {
        return Err(ctx.err(mass.field, format!("mass must be > 0, got {} kg", mass.si)));
    }
    let moments = ctx.pick(
        path,
        ("principal_moments_lb_in_s2", s.principal_moments_lb_in_s2),
        LB_IN_S2,
        ("principal_moments_kg_m2", s.principal_moments_kg_m2),
    )?;
    let i = moments.si;
    if let Some(v) = i.iter().find(|v| **v <= 0.0) {
        return Err(ctx.err(moments.field, format!("principal moments must be > 0, got {v} kg m^2")));
    }
    for k in 0..3 {
        let (a, b, c) = (i[k], i[(k + 1) % 3], i[(k + 2) % 3]);
        if a > (b + c) * (1.0 + 1e-12) {
            return Err(ctx.err(
                moments.field,
                format!(
                    "triangle inequality violated: I{} = {a:.6e} > I{} + I{} = {:.6e} kg m^2 \
                     (no rigid body has one principal moment above the sum of the other two)",
                    k + 1,
                    (k + 1) % 3 + 1,
                    (k + 2) % 3 + 1,
                    b + c
                ),
            ));
        }
    }
    let axes = ctx
        .rotation(&format!("{path}principal_axes_yaw_pitch_roll_deg"), s.principal_axes_yaw_pitch_roll_deg)?;
    let tensor = axes.matrix() * Matrix3::from_diagonal(&vec3(i)) * axes.matrix().transpose();
    Ok(Segment {
        name: s.name.clone(),
        mass_kg: mass.si,
        principal_moments_kg_m2: vec3(i),
        principal_axes: axes,
        inertia_kg_m2: tensor,
        ellipsoid: ellipsoid(ctx, &format!("{path}ellipsoid."), &s.ellipsoid, Rotation3::identity())?,
    })
}

/// A joint spring card. `function_refused`: why this card may not name a joint-torque function
/// (`None`: it may, a ball joint's flexure).
fn spring(
    ctx: &Ctx,
    path: &str,
    s: &SpringSpec,
    torque_ids: &HashMap<u32, usize>,
    function_refused: Option<&str>,
) -> Result<Spring> {
    if let Some(id) = s.torque_function {
        let field = format!("{path}torque_function");
        if let Some(why) = function_refused {
            return Err(ctx.err(field, format!("joint-torque function {id}: {why}")));
        }
        let k = *torque_ids
            .get(&id)
            .ok_or_else(|| ctx.err(&field, format!("no torque function with id {id}")))?;
        let given = [
            ("linear_lb_in_per_deg", s.linear_lb_in_per_deg),
            ("quadratic_lb_in_per_deg2", s.quadratic_lb_in_per_deg2),
            ("cubic_lb_in_per_deg3", s.cubic_lb_in_per_deg3),
            ("linear_n_m_per_rad", s.linear_n_m_per_rad),
            ("quadratic_n_m_per_rad2", s.quadratic_n_m_per_rad2),
            ("cubic_n_m_per_rad3", s.cubic_n_m_per_rad3),
            ("energy_dissipation", s.energy_dissipation),
            ("stop_deg", s.stop_deg),
            ("stop_rad", s.stop_rad),
        ];
        if let Some((name, _)) = given.iter().find(|(_, v)| v.is_some()) {
            return Err(ctx.err(
                format!("{path}{name}"),
                format!("the card names joint-torque function {id}, which replaces the whole flexure card (ATB discards its other values): remove `{name}`"),
            ));
        }
        return Ok(Spring {
            linear_n_m_per_rad: 0.0,
            quadratic_n_m_per_rad2: 0.0,
            cubic_n_m_per_rad3: 0.0,
            energy_dissipation: 0.0,
            stop_rad: 0.0,
            torque_function: Some(k),
        });
    }
    let lin = ctx.pick_or_zero(
        path,
        ("linear_lb_in_per_deg", s.linear_lb_in_per_deg),
        LBF_IN / DEG,
        ("linear_n_m_per_rad", s.linear_n_m_per_rad),
    )?;
    let quad = ctx.pick_or_zero(
        path,
        ("quadratic_lb_in_per_deg2", s.quadratic_lb_in_per_deg2),
        LBF_IN / (DEG * DEG),
        ("quadratic_n_m_per_rad2", s.quadratic_n_m_per_rad2),
    )?;
    let cub = ctx.pick_or_zero(
        path,
        ("cubic_lb_in_per_deg3", s.cubic_lb_in_per_deg3),
        LBF_IN / (DEG * DEG * DEG),
        ("cubic_n_m_per_rad3", s.cubic_n_m_per_rad3),
    )?;
    let stop = ctx.pick(path, ("stop_deg", s.stop_deg), DEG, ("stop_rad", s.stop_rad))?;
    let ed = s
        .energy_dissipation
        .ok_or_else(|| ctx.err(format!("{path}energy_dissipation"), "missing: give `energy_dissipation`"))?;
    if !(0.0..=1.0).contains(&ed) {
        return Err(ctx.err(format!("{path}energy_dissipation"), format!("must be in [0, 1], got {ed}")));
    }
    Ok(Spring {
        linear_n_m_per_rad: lin.si,
        quadratic_n_m_per_rad2: quad.si,
        cubic_n_m_per_rad3: cub.si,
        energy_dissipation: ed,
        stop_rad: ctx.non_negative(stop)?,
        torque_function: None,
    })
}

fn resistance(
    ctx: &Ctx,
    path: &str,
    r: &JointResistanceSpec,
    kind: JointKindSpec,
    torque_ids: &HashMap<u32, usize>,
) -> Result<JointResistance> {
    let flexure_refused = match kind {
        JointKindSpec::Ball => None,
        JointKindSpec::Pin => None,
    };
    let flexure = spring(ctx, &format!("{path}flexure."), &r.flexure, torque_ids, flexure_refused)?;
    let torsion_refused =
        Some("joint-torque functions on torsion are not supported (ball joints' flexure only)");
    let torsion = match &r.torsion {
        Some(t) => Some(spring(ctx, &format!("{path}torsion."), t, torque_ids, torsion_refused)?),
        None => None,
    };
    let viscous = ctx.pick(
        path,
        ("viscous_lb_in_s_per_deg", r.viscous_lb_in_s_per_deg),
        LBF_IN / DEG,
        ("viscous_n_m_s_per_rad", r.viscous_n_m_s_per_rad),
    )?;
    let coulomb =
        ctx.pick_or_zero(path, ("coulomb_lb_in", r.coulomb_lb_in), LBF_IN, ("coulomb_n_m", r.coulomb_n_m))?;
    let speed = ctx.pick(
        path,
        ("coulomb_full_speed_deg_s", r.coulomb_full_speed_deg_s),
        DEG,
        ("coulomb_full_speed_rad_s", r.coulomb_full_speed_rad_s),
    )?;
    if speed.si <= 0.0 {
        return Err(ctx.err(speed.field, format!("must be > 0, got {} rad/s", speed.si)));
    }
    Ok(JointResistance {
        flexure,
        torsion,
        viscous_n_m_s_per_rad: ctx.non_negative(viscous)?,
        coulomb_n_m: ctx.non_negative(coulomb)?,
        coulomb_full_speed_rad_s: speed.si,
    })
}

/// Index of every name, rejecting duplicates; `what` is the list's field name.
fn index_names<'a>(
    ctx: &Ctx,
    what: &str,
    names: impl Iterator<Item = &'a str>,
) -> Result<HashMap<&'a str, usize>> {
    let mut map = HashMap::new();
    for (i, n) in names.enumerate() {
        if map.insert(n, i).is_some() {
            return Err(ctx.err(format!("{what}[{i}].name"), format!("duplicate name `{n}`")));
        }
    }
    Ok(map)
}

fn joint(
    ctx: &Ctx,
    i: usize,
    j: &JointSpec,
    seg: &HashMap<&str, usize>,
    torque_ids: &HashMap<u32, usize>,
) -> Result<Joint> {
    let path = format!("joints[{i}].");
    let find = |field: &str, name: &str| {
        seg.get(name).copied().ok_or_else(|| {
            ctx.err(
                format!("{path}{field}"),
                format!("joint `{}` names segment `{name}`, which does not exist", j.name),
            )
        })
    };
    let parent = find("parent", &j.parent)?;
    let child = find("child", &j.child)?;
    if parent == child {
        return Err(ctx.err(
            format!("{path}child"),
            format!("joint `{}` joins segment `{}` to itself", j.name, j.child),
        ));
    }
    let lp = ctx.pick(
        &path,
        ("location_in_parent_in", j.location_in_parent_in),
        INCH,
        ("location_in_parent_m", j.location_in_parent_m),
    )?;
    let lc = ctx.pick(
        &path,
        ("location_in_child_in", j.location_in_child_in),
        INCH,
        ("location_in_child_m", j.location_in_child_m),
    )?;
    let fp =
        ctx.rotation(&format!("{path}parent_frame_yaw_pitch_roll_deg"), j.parent_frame_yaw_pitch_roll_deg)?;
    let fc =
        ctx.rotation(&format!("{path}child_frame_yaw_pitch_roll_deg"), j.child_frame_yaw_pitch_roll_deg)?;
    let kind = match j.kind {
        JointKindSpec::Ball => JointKind::Ball,
        JointKindSpec::Pin => JointKind::Pin {
            axis_in_parent: nalgebra::Unit::new_normalize(fp * Vector3::y()),
            axis_in_child: nalgebra::Unit::new_normalize(fc * Vector3::y()),
        },
    };
    Ok(Joint {
        name: j.name.clone(),
        parent,
        child,
        kind,
        location_in_parent_m: vec3(lp.si),
        location_in_child_m: vec3(lc.si),
        frame_in_parent: fp,
        frame_in_child: fc,
        resistance: resistance(ctx, &format!("{path}resistance."), &j.resistance, j.kind, torque_ids)?,
    })
}

/// Checks that the joints form a tree rooted at `root` (one parent per non-root segment, none for the root,
/// no cycles, all reachable) and returns the joints in breadth-first order.
fn tree_order(ctx: &Ctx, segments: &[Segment], joints: &[Joint], root: usize) -> Result<Vec<usize>> {
    let n = segments.len();
    let mut parent_joint: Vec<Option<usize>> = vec![None; n];
    for (i, j) in joints.iter().enumerate() {
        if j.child == root {
            return Err(ctx.err(
                format!("joints[{i}].child"),
                format!("`{ROOT}` is the root and cannot be a child (joint `{}`)", j.name),
            ));
        }
        if let Some(k) = parent_joint[j.child] {
            return Err(ctx.err(
                format!("joints[{i}].child"),
                format!(
                    "segment `{}` already has a parent through joint `{}`",
                    segments[j.child].name, joints[k].name
                ),
            ));
        }
        parent_joint[j.child] = Some(i);
    }
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, j) in joints.iter().enumerate() {
        children[j.parent].push(i);
    }
    let mut order = Vec::with_capacity(joints.len());
    let mut seen = vec![false; n];
    seen[root] = true;
    let mut queue = VecDeque::from([root]);
    while let Some(s) = queue.pop_front() {
        for &j in &children[s] {
            order.push(j);
            seen[joints[j].child] = true;
            queue.push_back(joints[j].child);
        }
    }
    if let Some(lost) = seen.iter().position(|s| !s) {
        // Follow parents from the unreachable segment: either a cycle or a segment with no parent.
        let mut chain = vec![lost];
        let mut visited = HashSet::from([lost]);
        let mut s = lost;
        while let Some(j) = parent_joint[s] {
            s = joints[j].parent;
            chain.push(s);
            if !visited.insert(s) {
                let names: Vec<&str> = chain.iter().map(|&k| segments[k].name.as_str()).collect();
                return Err(ctx.err("joints", format!("joints form a cycle: {}", names.join(" <- "))));
            }
        }
        return Err(ctx.err(
            "joints",
            format!("segment `{}` is not connected to the root `{ROOT}` by joints", segments[s].name),
        ));
    }
    Ok(order)
}

fn posture(ctx: &Ctx, p: &PostureSpec, seg: &HashMap<&str, usize>, n: usize) -> Result<Posture> {
    let root = ctx.pick(
        "posture.",
        ("root_position_in", p.root_position_in),
        INCH,
        ("root_position_m", p.root_position_m),
    )?;
    let (origin, frame) = match &p.frame {
        PostureFrameSpec::Seat => (Vector3::zeros(), Rotation3::identity()),
        PostureFrameSpec::Inertial { seat_origin_in, seat_yaw_pitch_roll_deg } => {
            ctx.finite("posture.frame.seat_origin_in", seat_origin_in)?;
            (
                vec3(*seat_origin_in) * INCH,
                ctx.rotation("posture.frame.seat_yaw_pitch_roll_deg", *seat_yaw_pitch_roll_deg)?,
            )
        }
    };
    let mut orientations: Vec<Option<Rotation3<f64>>> = vec![None; n];
    for (i, o) in p.orientations.iter().enumerate() {
        let field = format!("posture.orientations[{i}].segment");
        let k = *seg
            .get(o.segment.as_str())
            .ok_or_else(|| ctx.err(&field, format!("no segment named `{}`", o.segment)))?;
        if orientations[k].is_some() {
            return Err(ctx.err(field, format!("segment `{}` given twice", o.segment)));
        }
        let r =
            ctx.rotation(&format!("posture.orientations[{i}].yaw_pitch_roll_deg"), o.yaw_pitch_roll_deg)?;
        orientations[k] = Some(frame.inverse() * r);
    }
    let orientations = orientations
        .into_iter()
        .enumerate()
        .map(|(k, o)| {
            o.ok_or_else(|| ctx.err("posture.orientations", format!("no orientation for segment {k}")))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Posture { root_position_m: frame.inverse() * (vec3(root.si) - origin), orientations })
}

/// A joint-torque function (cards E.7) -> its SI table (dead bands filled in, as ATB reads the deck).
fn torque_function(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<TorqueFunction> {
    if t.d.iter().any(|d| *d != 0.0) {
        return Err(ctx.err(
            format!("{path}d"),
            format!("{:?}: card E.7.b values other than 0 are not supported (ATB V.3 reads and ignores them; their meaning is undefined)", t.d),
        ));
    }
    if t.n_theta < 0 {
        return polynomial_torque_function(ctx, path, t);
    }
    if t.n_theta < 2 {
        return Err(ctx.err(
            format!("{path}n_theta"),
            format!("{}: at least 2 flexure angles (0 and 180 deg) are needed", t.n_theta),
        ));
    }
    torque_rows(ctx, path, t)?;
    let n_theta = t.n_theta as usize;
    let mut dead_band = Vec::with_capacity(t.n_phi);
    let mut torque = Vec::with_capacity(t.n_phi);
    let mut names = Vec::with_capacity(t.n_phi);
    for (i, r) in t.rows.iter().enumerate() {
        let row = format!("{path}rows[{i}].");
        if r.polynomial_lb_in_per_rad_n.is_some() || r.polynomial_n_m_per_rad_n.is_some() {
            return Err(ctx.err(
                format!("{row}polynomial_lb_in_per_rad_n"),
                "a tabulated row (NTHETA > 0) has no polynomial coefficients",
            ));
        }
        let theta0 =
            ctx.pick(&row, ("dead_band_deg", r.dead_band_deg), DEG, ("dead_band_rad", r.dead_band_rad))?;
        let (values, torque_field) =
            pick_row(ctx, &row, ("torque_lb_in", &r.torque_lb_in), ("torque_n_m", &r.torque_n_m))?;
        if values.len() != n_theta - 1 {
            let angles: Vec<String> =
                (1..n_theta).map(|j| format!("{}", 180.0 * j as f64 / (n_theta - 1) as f64)).collect();
            return Err(ctx.err(
                format!("{row}{torque_field}"),
                format!(
                    "{} values, expected n_theta - 1 = {} (theta = {} deg)",
                    values.len(),
                    n_theta - 1,
                    angles.join(", ")
                ),
            ));
        }
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(ctx.err(format!("{row}{torque_field}[{k}]"), "must be finite"));
        }
        dead_band.push(theta0.si);
        torque.push(values);
        names.push((theta0.field, format!("{row}{torque_field}")));
    }
    // the table's own checks (dead-band consistency) name `rows[i].dead_band` / `rows[i].torque[k]`
    let table = FlexureTable::atb(&dead_band, &torque).map_err(|e| match e {
        Error::Invalid { field, msg, .. } => {
            let named = names.iter().enumerate().find_map(|(i, (d, q))| {
                let rest = field.strip_prefix(&format!("rows[{i}]."))?;
                Some(match rest.strip_prefix("torque") {
                    Some(index) => format!("{q}{index}"),
                    None => d.clone(),
                })
            });
            ctx.err(
                named.unwrap_or_else(|| format!("{path}{field}")),
                format!("{msg} (values converted to SI)"),
            )
        }
        e => e,
    })?;
    Ok(TorqueFunction { id: t.id, name: t.name.clone(), table: FlexureFunction::Table(table) })
}

/// A row's values in lbf in (converted to SI) or SI: exactly one given; returns them and the field.
fn pick_row<'a>(
    ctx: &Ctx,
    row: &str,
    us: (&'a str, &Option<Vec<f64>>),
    si: (&'a str, &Option<Vec<f64>>),
) -> Result<(Vec<f64>, &'a str)> {
    match (us.1, si.1) {
        (Some(v), None) => Ok((v.iter().map(|x| x * LBF_IN).collect(), us.0)),
        (None, Some(v)) => Ok((v.clone(), si.0)),
        (Some(_), Some(_)) => {
            Err(ctx.err(format!("{row}{}", us.0), format!("give `{}` or `{}`, not both", us.0, si.0)))
        }
        (None, None) => {
            Err(ctx.err(format!("{row}{}", si.0), format!("missing: give `{}` or `{}`", us.0, si.0)))
        }
    }
}

/// Rows and azimuths of a torque function: as many rows as `n_phi`, each at its azimuth.
fn torque_rows(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<()> {
    if t.n_phi == 0 {
        return Err(ctx.err(format!("{path}n_phi"), "0: at least 1 azimuth is needed"));
    }
    if t.rows.len() != t.n_phi {
        return Err(ctx.err(
            format!("{path}rows"),
            format!("{} rows, expected n_phi = {} (one per azimuth)", t.rows.len(), t.n_phi),
        ));
    }
    for (i, r) in t.rows.iter().enumerate() {
        let phi = -180.0 + 360.0 * i as f64 / t.n_phi as f64;
        if !((r.phi_deg - phi).abs() <= 1e-9) {
            return Err(ctx.err(
                format!("{path}rows[{i}].phi_deg"),
                format!("{} deg, but row {i} of {} lies at azimuth {phi} deg", r.phi_deg, t.n_phi),
            ));
        }
    }
    Ok(())
}

/// A joint-torque function with polynomial rows (NTHETA <= -2).
fn polynomial_torque_function(ctx: &Ctx, path: &str, t: &TorqueFunctionSpec) -> Result<TorqueFunction> {
    if t.n_theta > -2 {
        return Err(ctx.err(
            format!("{path}n_theta"),
            format!("{}: polynomial rows need NTHETA <= -2 (at least one coefficient)", t.n_theta),
        ));
    }
    torque_rows(ctx, path, t)?;
    let n = (-t.n_theta - 1) as usize;
    let (mut theta0, mut coefficients) = (Vec::with_capacity(t.n_phi), Vec::with_capacity(t.n_phi));
    for (i, r) in t.rows.iter().enumerate() {
        let row = format!("{path}rows[{i}].");
        if r.torque_lb_in.is_some() || r.torque_n_m.is_some() {
            return Err(ctx.err(
                format!("{row}torque_lb_in"),
                "a polynomial row (NTHETA < 0) has no torque values: give `polynomial_lb_in_per_rad_n`",
            ));
        }
        let t0 =
            ctx.pick(&row, ("dead_band_deg", r.dead_band_deg), DEG, ("dead_band_rad", r.dead_band_rad))?;
        let (c, field) = pick_row(
            ctx,
            &row,
            ("polynomial_lb_in_per_rad_n", &r.polynomial_lb_in_per_rad_n),
            ("polynomial_n_m_per_rad_n", &r.polynomial_n_m_per_rad_n),
        )?;
        if c.len() != n {
            return Err(ctx.err(
                format!("{row}{field}"),
                format!("{} coefficients, expected -NTHETA - 1 = {n}", c.len()),
            ));
        }
        theta0.push(t0.si);
        coefficients.push(c);
    }
    let table = FlexurePolynomials::new(&theta0, &coefficients).map_err(|e| match e {
        Error::Invalid { field, msg, .. } => {
            ctx.err(format!("{path}{field}"), format!("{msg} (values converted to SI)"))
        }
        e => e,
    })?;
    Ok(TorqueFunction { id: t.id, name: t.name.clone(), table: FlexureFunction::Polynomials(table) })
}

/// Validates an occupant spec read from `file`.
pub fn occupant(file: &str, spec: &OccupantSpec) -> Result<Occupant> {
    let ctx = Ctx { file };
    let seg = index_names(&ctx, "segments", spec.segments.iter().map(|s| s.name.as_str()))?;
    let root = *seg.get(ROOT).ok_or_else(|| ctx.err("segments", format!("no root segment `{ROOT}`")))?;
    let segments = spec
        .segments
        .iter()
        .enumerate()
        .map(|(i, s)| segment(&ctx, &format!("segments[{i}]."), s))
        .collect::<Result<Vec<_>>>()?;
    let mut torque_ids = HashMap::new();
    let mut torque_functions = Vec::with_capacity(spec.torque_functions.len());
    for (i, t) in spec.torque_functions.iter().enumerate() {
        let path = format!("torque_functions[{i}].");
        if torque_ids.insert(t.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate id {}", t.id)));
        }
        torque_functions.push(torque_function(&ctx, &path, t)?);
    }
    index_names(&ctx, "joints", spec.joints.iter().map(|j| j.name.as_str()))?;
    let joints = spec
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| joint(&ctx, i, j, &seg, &torque_ids))
        .collect::<Result<Vec<_>>>()?;
    let joint_order = tree_order(&ctx, &segments, &joints, root)?;
    let posture = posture(&ctx, &spec.posture, &seg, segments.len())?;
    Ok(Occupant {
        name: spec.name.clone(),
        source: spec.source.clone(),
        segments,
        joints,
        root,
        joint_order,
        torque_functions,
        posture,
        spring_neutral: spec.spring_neutral.unwrap_or(crate::spec::body::SpringNeutral::JointFrames),
    })
}

fn quantity(u: UnitSpec) -> (Quantity, f64) {
    match u {
        UnitSpec::In => (Quantity::Length, INCH),
        UnitSpec::M => (Quantity::Length, 1.0),
        UnitSpec::Lb => (Quantity::Force, LBF),
        UnitSpec::N => (Quantity::Force, 1.0),
        UnitSpec::InPerS => (Quantity::Speed, INCH),
        UnitSpec::MPerS => (Quantity::Speed, 1.0),
        UnitSpec::Strain => (Quantity::Strain, 1.0),
        UnitSpec::Dimensionless => (Quantity::Dimensionless, 1.0),
    }
}

fn function(ctx: &Ctx, i: usize, f: &FunctionSpec) -> Result<Function> {
    let path = format!("functions[{i}].form");
    let (x, sx) = quantity(f.x_unit);
    let (y, sy) = quantity(f.y_unit);
    let form = match &f.form {
        FormSpec::Constant(c) => {
            ctx.finite(&path, &[*c])?;
            Form::Constant(c * sy)
        }
        FormSpec::Polynomial { coefficients, x_min, x_max } => {
            ctx.finite(&path, coefficients)?;
            ctx.finite(&path, &[*x_min, *x_max])?;
            if coefficients.is_empty() || coefficients.len() > 6 {
                return Err(ctx.err(&path, format!("1 to 6 coefficients, got {}", coefficients.len())));
            }
            if x_min >= x_max {
                return Err(ctx.err(&path, format!("x_min {x_min} must be < x_max {x_max}")));
            }
            let coefficients =
                coefficients.iter().enumerate().map(|(k, a)| a * sy / sx.powi(k as i32)).collect();
            Form::Polynomial { coefficients, x_min: x_min * sx, x_max: x_max * sx }
        }
        FormSpec::Table(points) => {
            if points.is_empty() {
                return Err(ctx.err(&path, "table has no points"));
            }
            for (k, w) in points.windows(2).enumerate() {
                if w[1].0 <= w[0].0 {
                    return Err(ctx.err(
                        &path,
                        format!("x must increase strictly: point {} x = {} after {}", k + 1, w[1].0, w[0].0),
                    ));
                }
            }
            ctx.finite(&path, &points.iter().flat_map(|p| [p.0, p.1]).collect::<Vec<_>>())?;
            Form::Table(points.iter().map(|(a, b)| (a * sx, b * sy)).collect())
        }
    };
    ctx.finite(format!("functions[{i}].d4"), &[f.d4])?;
    Ok(Function { id: f.id, name: f.name.clone(), x, y, form, d4: f.d4 })
}

/// Function-id lookup for a seat.
struct Funcs<'a> {
    ctx: &'a Ctx<'a>,
    ids: HashMap<u32, usize>,
}

impl Funcs<'_> {
    fn get(&self, field: &str, id: u32) -> Result<usize> {
        self.ids.get(&id).copied().ok_or_else(|| self.ctx.err(field, format!("no function with id {id}")))
    }
    fn opt(&self, field: &str, id: Option<u32>) -> Result<Option<usize>> {
        id.map(|id| self.get(field, id)).transpose()
    }
    fn law(&self, path: &str, l: &LawSpec) -> Result<ContactLaw> {
        let f = |name: &str| format!("{path}law.{name}");
        Ok(match l {
            LawSpec::Classic { force, spike, r, g } => ContactLaw::Classic {
                force: self.get(&f("force"), *force)?,
                spike: self.opt(&f("spike"), *spike)?,
                r: self.opt(&f("r"), *r)?,
                g: self.opt(&f("g"), *g)?,
            },
            LawSpec::RateDependent { f1, f2, f3, f4 } => ContactLaw::RateDependent {
                f1: self.get(&f("f1"), *f1)?,
                f2: self.get(&f("f2"), *f2)?,
                f3: self.get(&f("f3"), *f3)?,
                f4: self.opt(&f("f4"), *f4)?,
            },
        })
    }
}

/// Checks a seat-side segment reference: one of the ATB human segments or the seat itself.
fn seat_segment(ctx: &Ctx, field: &str, name: &str, seat: &str) -> Result<String> {
    if name == seat || ATB_SEGMENTS.contains(&name) {
        Ok(name.to_string())
    } else {
        Err(ctx.err(
            field,
            format!("unknown segment `{name}` (expected `{seat}` or one of {})", ATB_SEGMENTS.join(", ")),
        ))
    }
}

fn plane(ctx: &Ctx, i: usize, p: &PlaneSpec) -> Result<Plane> {
    let pts =
        ctx.pick(&format!("planes[{i}]."), ("points_in", p.points_in), INCH, ("points_m", p.points_m))?;
    let [p1, p2, p3] = pts.si.map(vec3);
    let (a, b) = (p2 - p1, p3 - p1);
    let n = a.cross(&b);
    if n.norm() <= 1e-12 * (a.norm() * b.norm()).max(f64::MIN_POSITIVE) {
        return Err(ctx.err(pts.field, "the three points are collinear: no plane"));
    }
    let owner = match p.owner {
        PlaneOwnerSpec::Seat => PlaneOwner::Seat,
        PlaneOwnerSpec::Aircraft => PlaneOwner::Aircraft,
        PlaneOwnerSpec::Ground => PlaneOwner::Ground,
    };
    Ok(Plane {
        id: p.id,
        name: p.name.clone(),
        owner,
        origin_m: p1,
        edge_a_m: a,
        edge_b_m: b,
        normal: nalgebra::Unit::new_normalize(n),
        role: p.role,
    })
}

fn pulse(ctx: &Ctx, p: &PulseSpec) -> Result<Pulse> {
    match p {
        PulseSpec::Table(t) => {
            let rows = &t.rows_s_g_deg_s2;
            if rows.len() < 2 {
                return Err(
                    ctx.err("pulse.rows_s_g_deg_s2", format!("need at least 2 rows, got {}", rows.len()))
                );
            }
            for (k, r) in rows.iter().enumerate() {
                ctx.finite(format!("pulse.rows_s_g_deg_s2[{k}]"), r)?;
                if k > 0 && r[0] <= rows[k - 1][0] {
                    return Err(ctx.err(
                        format!("pulse.rows_s_g_deg_s2[{k}]"),
                        format!("time must increase strictly: t = {} s after {} s", r[0], rows[k - 1][0]),
                    ));
                }
            }
            if t.interpolation == TableInterpolationSpec::QuadraticPairs {
                if rows.len() % 2 == 0 {
                    return Err(ctx.err(
                        "pulse.interpolation",
                        format!(
                            "QuadraticPairs needs an odd number of rows (pairs of intervals), got {}",
                            rows.len()
                        ),
                    ));
                }
                let h = (rows[rows.len() - 1][0] - rows[0][0]) / (rows.len() - 1) as f64;
                if let Some(k) =
                    (1..rows.len()).find(|&k| ((rows[k][0] - rows[k - 1][0]) - h).abs() > 1e-9 * h)
                {
                    return Err(ctx.err(
                        format!("pulse.rows_s_g_deg_s2[{k}]"),
                        format!(
                            "QuadraticPairs needs equally spaced rows ({h} s); t = {} s after {} s",
                            rows[k][0],
                            rows[k - 1][0]
                        ),
                    ));
                }
            }
            Ok(Pulse::Table(TablePulse {
                interpolation: t.interpolation,
                t_s: rows.iter().map(|r| r[0]).collect(),
                accel_mps2: rows.iter().map(|r| -G * Vector3::new(r[1], r[2], r[3])).collect(),
                angular_accel_rad_s2: rows.iter().map(|r| DEG * Vector3::new(r[4], r[5], r[6])).collect(),
                motion_reference: t.motion_reference,
            }))
        }
        PulseSpec::Parametric(q) => {
            let named = [
                ("start_s", q.start_s),
                ("onset_s", q.onset_s),
                ("peak_g", q.peak_g),
                ("peak_hold_s", q.peak_hold_s),
                ("transition_s", q.transition_s),
                ("sustain_g", q.sustain_g),
                ("thrust_end_s", q.thrust_end_s),
                ("tail_s", q.tail_s),
            ];
            for (name, v) in named {
                if !v.is_finite() || v < 0.0 {
                    return Err(ctx.err(format!("pulse.{name}"), format!("must be finite and >= 0, got {v}")));
                }
            }
            if q.peak_g <= 0.0 {
                return Err(ctx.err("pulse.peak_g", format!("must be > 0, got {}", q.peak_g)));
            }
            let shaped = q.start_s + q.onset_s + q.peak_hold_s + q.transition_s;
            if q.thrust_end_s < shaped {
                return Err(ctx.err(
                    "pulse.thrust_end_s",
                    format!(
                        "must be >= start + onset + hold + transition = {shaped} s, got {}",
                        q.thrust_end_s
                    ),
                ));
            }
            Ok(Pulse::Parametric(ParametricPulse {
                start_s: q.start_s,
                onset_s: q.onset_s,
                peak_mps2: q.peak_g * G,
                peak_hold_s: q.peak_hold_s,
                transition_s: q.transition_s,
                sustain_mps2: q.sustain_g * G,
                thrust_end_s: q.thrust_end_s,
                tail_s: q.tail_s,
            }))
        }
    }
}

fn harness(ctx: &Ctx, h: &HarnessSpec, funcs: &Funcs, functions: &[Function], seat: &str) -> Result<Harness> {
    if !(h.strain_tolerance.is_finite() && h.strain_tolerance > 0.0) {
        return Err(ctx.err("harness.strain_tolerance", format!("must be > 0, got {}", h.strain_tolerance)));
    }
    let mut belts = Vec::with_capacity(h.belts.len());
    for (b, belt) in h.belts.iter().enumerate() {
        let path = format!("harness.belts[{b}].");
        if belt.points.len() < 2 {
            return Err(ctx.err(
                format!("{path}points"),
                format!("a belt needs at least 2 points, got {}", belt.points.len()),
            ));
        }
        let slack = ctx.pick_or_zero(
            &path,
            ("initial_slack_in", belt.initial_slack_in),
            INCH,
            ("initial_slack_m", belt.initial_slack_m),
        )?;
        let mut points = Vec::with_capacity(belt.points.len());
        for (k, p) in belt.points.iter().enumerate() {
            let pp = format!("{path}points[{k}].");
            let loc = ctx.pick(&pp, ("location_in", p.location_in), INCH, ("location_m", p.location_m))?;
            let end = k == 0 || k + 1 == belt.points.len();
            let friction = match p.friction {
                BeltPointFrictionSpec::Locked => BeltPointFriction::Locked,
                BeltPointFrictionSpec::Function(id) if end => {
                    return Err(ctx.err(format!("{pp}friction"), format!("a belt end is always locked (no belt material passes an anchor or buckle end); write `Locked`, not `Function({id})`")));
                }
                BeltPointFrictionSpec::Function(id) => {
                    let function = funcs.get(&format!("{pp}friction"), id)?;
                    let mu_along = functions[function].d4;
                    if !(mu_along.is_finite() && mu_along >= 0.0) {
                        return Err(ctx.err(
                            format!("{pp}friction"),
                            format!("friction function {id}: its along-belt coefficient (E.2 D4, `d4`) is {mu_along}; it must be finite and >= 0"),
                        ));
                    }
                    BeltPointFriction::Coulomb { function, mu_along }
                }
            };
            let segment = seat_segment(ctx, &format!("{pp}segment"), &p.segment, seat)?;
            let on_ellipsoid = p.surface == BeltSurfaceSpec::Ellipsoid;
            if on_ellipsoid && segment == seat {
                return Err(
                    ctx.err(format!("{pp}surface"), "a point on the seat is a bare anchor: write `Point`")
                );
            }
            points.push(BeltPoint { segment, friction, on_ellipsoid, location_m: vec3(loc.si) });
        }
        belts.push(Belt {
            name: belt.name.clone(),
            force_strain: funcs.get(&format!("{path}force_strain"), belt.force_strain)?,
            r: funcs.opt(&format!("{path}r"), belt.r)?,
            g: funcs.opt(&format!("{path}g"), belt.g)?,
            initial_slack_m: slack.si,
            points,
        });
    }
    Ok(Harness { max_iterations: h.max_iterations, strain_tolerance: h.strain_tolerance, belts })
}

/// Validates a seat spec read from `file`.
pub fn seat(file: &str, spec: &SeatSpec) -> Result<Seat> {
    let ctx = Ctx { file };
    let body = segment(&ctx, "body.", &spec.body)?;
    let seat_name = body.name.as_str();
    let ip = &spec.initial_pose;
    let pos =
        ctx.pick("initial_pose.", ("position_in", ip.position_in), INCH, ("position_m", ip.position_m))?;
    let vel = ctx.pick(
        "initial_pose.",
        ("velocity_in_s", ip.velocity_in_s),
        INCH,
        ("velocity_m_s", ip.velocity_m_s),
    )?;
    let initial_pose = SeatPose {
        position_m: vec3(pos.si),
        orientation: ctx.rotation("initial_pose.yaw_pitch_roll_deg", ip.yaw_pitch_roll_deg)?,
        velocity_m_s: vec3(vel.si),
    };

    let planes =
        spec.planes.iter().enumerate().map(|(i, p)| plane(&ctx, i, p)).collect::<Result<Vec<_>>>()?;
    let mut plane_ids = HashMap::new();
    for (i, p) in planes.iter().enumerate() {
        if plane_ids.insert(p.id, i).is_some() {
            return Err(ctx.err(format!("planes[{i}].id"), format!("duplicate plane id {}", p.id)));
        }
    }

    let mut extra_ellipsoids = Vec::with_capacity(spec.extra_ellipsoids.len());
    let mut ellipsoid_ids = HashMap::new();
    for (i, e) in spec.extra_ellipsoids.iter().enumerate() {
        let path = format!("extra_ellipsoids[{i}].");
        if ellipsoid_ids.insert(e.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate ellipsoid id {}", e.id)));
        }
        let shape = EllipsoidSpec {
            semi_axes_in: e.semi_axes_in,
            semi_axes_m: e.semi_axes_m,
            centre_in: e.centre_in,
            centre_m: e.centre_m,
        };
        let orientation = ctx.rotation(&format!("{path}yaw_pitch_roll_deg"), e.yaw_pitch_roll_deg)?;
        extra_ellipsoids.push(ExtraEllipsoid {
            id: e.id,
            segment: seat_segment(&ctx, &format!("{path}segment"), &e.segment, seat_name)?,
            ellipsoid: ellipsoid(&ctx, &path, &shape, orientation)?,
        });
    }
    // An extra ellipsoid named by a contact must exist and belong to the contacting segment.
    let ellipsoid_ref = |field: String, id: Option<u32>, segment: &str| -> Result<Option<usize>> {
        let Some(id) = id else { return Ok(None) };
        let k = *ellipsoid_ids
            .get(&id)
            .ok_or_else(|| ctx.err(&field, format!("no extra ellipsoid with id {id}")))?;
        if extra_ellipsoids[k].segment != segment {
            return Err(ctx.err(
                field,
                format!("ellipsoid {id} belongs to `{}`, not `{segment}`", extra_ellipsoids[k].segment),
            ));
        }
        Ok(Some(k))
    };

    let functions =
        spec.functions.iter().enumerate().map(|(i, f)| function(&ctx, i, f)).collect::<Result<Vec<_>>>()?;
    let mut ids = HashMap::new();
    for (i, f) in functions.iter().enumerate() {
        if ids.insert(f.id, i).is_some() {
            return Err(ctx.err(format!("functions[{i}].id"), format!("duplicate function id {}", f.id)));
        }
    }
    let funcs = Funcs { ctx: &ctx, ids };

    let mut plane_contacts = Vec::with_capacity(spec.plane_contacts.len());
    for (i, c) in spec.plane_contacts.iter().enumerate() {
        let path = format!("plane_contacts[{i}].");
        if c.edge_test < -2 {
            return Err(ctx.err(format!("{path}edge_test"), format!("{}: not modelled (modelled: positive = the section clipped to the plane, ATB PLEDG; 0 = the point test; -1, -2 = no edge test)", c.edge_test)));
        }
        plane_contacts.push(PlaneContact {
            plane: *plane_ids
                .get(&c.plane)
                .ok_or_else(|| ctx.err(format!("{path}plane"), format!("no plane with id {}", c.plane)))?,
            segment: seat_segment(&ctx, &format!("{path}segment"), &c.segment, seat_name)?,
            ellipsoid: ellipsoid_ref(format!("{path}ellipsoid"), c.ellipsoid, &c.segment)?,
            law: funcs.law(&path, &c.law)?,
            friction: funcs.opt(&format!("{path}friction"), c.friction)?,
            edge_test: c.edge_test,
        });
    }
    let mut segment_contacts = Vec::with_capacity(spec.segment_contacts.len());
    for (i, c) in spec.segment_contacts.iter().enumerate() {
        let path = format!("segment_contacts[{i}].");
        segment_contacts.push(SegmentContact {
            segment_a: seat_segment(&ctx, &format!("{path}segment_a"), &c.segment_a, seat_name)?,
            ellipsoid_a: ellipsoid_ref(format!("{path}ellipsoid_a"), c.ellipsoid_a, &c.segment_a)?,
            segment_b: seat_segment(&ctx, &format!("{path}segment_b"), &c.segment_b, seat_name)?,
            ellipsoid_b: ellipsoid_ref(format!("{path}ellipsoid_b"), c.ellipsoid_b, &c.segment_b)?,
            law: funcs.law(&path, &c.law)?,
            friction: funcs.opt(&format!("{path}friction"), c.friction)?,
        });
    }
    let harness =
        spec.harness.as_ref().map(|h| harness(&ctx, h, &funcs, &functions, seat_name)).transpose()?;
    let pulse = pulse(&ctx, &spec.pulse)?;
    let wind =
        spec.wind.as_ref().map(|w| wind(&ctx, w, seat_name, &plane_ids, &ellipsoid_ref)).transpose()?;
    Ok(Seat {
        name: spec.name.clone(),
        source: spec.source.clone(),
        body,
        initial_pose,
        planes,
        extra_ellipsoids,
        functions,
        plane_contacts,
        segment_contacts,
        harness,
        pulse,
        wind,
    })
}

/// Time rows: at least one, finite, strictly increasing times.
fn time_rows<const N: usize>(ctx: &Ctx, field: &str, rows: &[[f64; N]]) -> Result<()> {
    if rows.is_empty() {
        return Err(ctx.err(field, "need at least one row"));
    }
    for (k, r) in rows.iter().enumerate() {
        ctx.finite(format!("{field}[{k}]"), r)?;
        if k > 0 && r[0] <= rows[k - 1][0] {
            return Err(ctx.err(
                format!("{field}[{k}]"),
                format!("time must increase strictly: t = {} s after {} s", r[0], rows[k - 1][0]),
            ));
        }
    }
    Ok(())
}

fn wind(
    ctx: &Ctx,
    w: &WindSpec,
    seat: &str,
    plane_ids: &HashMap<u32, usize>,
    ellipsoid_ref: &dyn Fn(String, Option<u32>, &str) -> Result<Option<usize>>,
) -> Result<Wind> {
    let mut ids = HashMap::new();
    let mut pressures = Vec::with_capacity(w.pressures.len());
    for (i, p) in w.pressures.iter().enumerate() {
        let path = format!("wind.pressures[{i}].");
        if ids.insert(p.id, i).is_some() {
            return Err(ctx.err(format!("{path}id"), format!("duplicate wind function id {}", p.id)));
        }
        let law = match &p.law {
            WindLawSpec::Velocity {
                specific_heat_ratio,
                sound_speed_in_s,
                sound_speed_m_s,
                pressure_psi,
                pressure_pa,
                velocity_segment,
            } => {
                let c = ctx.pick(
                    &path,
                    ("sound_speed_in_s", *sound_speed_in_s),
                    INCH,
                    ("sound_speed_m_s", *sound_speed_m_s),
                )?;
                let pa = ctx.pick(
                    &path,
                    ("pressure_psi", *pressure_psi),
                    LBF / (INCH * INCH),
                    ("pressure_pa", *pressure_pa),
                )?;
                for (f, v) in [
                    ("specific_heat_ratio", *specific_heat_ratio),
                    (c.field.as_str(), c.si),
                    (pa.field.as_str(), pa.si),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(ctx.err(format!("{path}{f}"), format!("must be > 0, got {v}")));
                    }
                }
                WindLaw::Velocity {
                    density_kg_m3: specific_heat_ratio * pa.si / (c.si * c.si),
                    velocity_segment: seat_segment(
                        ctx,
                        &format!("{path}velocity_segment"),
                        velocity_segment,
                        seat,
                    )?,
                }
            }
            WindLawSpec::Table { rows_s_psi, rows_s_pa } => {
                let (rows, k, f) = match (rows_s_psi, rows_s_pa) {
                    (Some(r), None) => (r, LBF / (INCH * INCH), "rows_s_psi"),
                    (None, Some(r)) => (r, 1.0, "rows_s_pa"),
                    _ => {
                        return Err(ctx.err(format!("{path}law"), "give exactly one of rows_s_psi, rows_s_pa"))
                    }
                };
                time_rows(ctx, &format!("{path}{f}"), rows)?;
                WindLaw::Table {
                    time_s: rows.iter().map(|r| r[0]).collect(),
                    pressure_pa: rows.iter().map(|r| k * Vector3::new(r[1], r[2], r[3])).collect(),
                }
            }
        };
        pressures.push(WindPressure { id: p.id, name: p.name.clone(), law });
    }
    let mut allocations = Vec::with_capacity(w.allocations.len());
    for (i, a) in w.allocations.iter().enumerate() {
        let path = format!("wind.allocations[{i}].");
        let segment = seat_segment(ctx, &format!("{path}segment"), &a.segment, seat)?;
        if segment == seat {
            return Err(ctx.err(
                format!("{path}segment"),
                "the seat's motion is prescribed: wind on it has no effect (remove this allocation)",
            ));
        }
        let grid = a.method == WindMethodSpec::Grid;
        if !grid && !a.blockers.is_empty() {
            return Err(ctx.err(
                format!("{path}blockers"),
                "blockers need the grid method (ATB: blocking with the entire-area method is refused)",
            ));
        }
        if let Some(d) = &a.drag {
            let rows: Vec<[f64; 2]> = d.iter().map(|(t, c)| [*t, *c]).collect();
            time_rows(ctx, &format!("{path}drag"), &rows)?;
            if let Some(k) = d.iter().position(|(_, c)| *c < 0.0) {
                return Err(
                    ctx.err(format!("{path}drag[{k}]"), format!("drag coefficient {} must be >= 0", d[k].1))
                );
            }
        }
        let mut blockers = Vec::with_capacity(a.blockers.len());
        for (k, b) in a.blockers.iter().enumerate() {
            let bp = format!("{path}blockers[{k}].");
            let s = seat_segment(ctx, &format!("{bp}segment"), &b.segment, seat)?;
            let e = ellipsoid_ref(format!("{bp}ellipsoid"), b.ellipsoid, &s)?;
            blockers.push((s, e));
        }
        allocations.push(WindAllocation {
            ellipsoid: ellipsoid_ref(format!("{path}ellipsoid"), a.ellipsoid, &segment)?,
            segment,
            grid,
            plane: *plane_ids
                .get(&a.plane)
                .ok_or_else(|| ctx.err(format!("{path}plane"), format!("no plane with id {}", a.plane)))?,
            pressure: *ids.get(&a.pressure).ok_or_else(|| {
                ctx.err(format!("{path}pressure"), format!("no wind function with id {}", a.pressure))
            })?,
            drag: a.drag.clone(),
            blockers,
        });
    }
    Ok(Wind { pressures, allocations })
}
