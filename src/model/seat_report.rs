//! Which function each contact of a seat uses (`egress seat check`): every plane with its role, every
//! plane contact with its law's functions, every function with what uses it, and the findings a seat
//! designer should read (functions no contact or belt uses; the cushion's force function shared with
//! planes of other roles, so that editing it changes them too).

use std::collections::BTreeSet;

use serde::Serialize;

use crate::model::body::Seat;
use crate::model::role::plane_roles;
use crate::model::seat_params::seat_geometry;
use crate::spec::choice::PlaneOwner;
use crate::spec::seat::ContactLaw;
use crate::units::INCH;

/// One plane.
#[derive(Debug, Clone, Serialize)]
pub struct PlaneRow {
    /// Deck plane number.
    pub id: u32,
    /// Title.
    pub name: String,
    /// Owner (`seat`, `aircraft`, `ground`).
    pub owner: String,
    /// Role label (`cushion`, `back`, ...).
    pub role: String,
    /// Whether the file gave the role (false: derived).
    pub role_given: bool,
    /// Unit normal in the seat frame at t = 0 (x forward, y right, z down).
    pub normal_seat: [f64; 3],
    /// Segments in contact with it.
    pub segments: Vec<String>,
}

/// One plane-segment contact.
#[derive(Debug, Clone, Serialize)]
pub struct ContactRow {
    /// Plane number.
    pub plane: u32,
    /// The plane's role.
    pub role: String,
    /// Contacting segment.
    pub segment: String,
    /// `classic` or `rate-dependent`.
    pub law: String,
    /// The force-deflection function (F1): `id "title"`.
    pub force_function: String,
    /// The law's other functions, `slot=id` (`R=7`, `F2=20`, ...).
    pub other_functions: Vec<String>,
    /// Friction function id.
    pub friction: Option<u32>,
}

/// One function and its users.
#[derive(Debug, Clone, Serialize)]
pub struct FunctionRow {
    /// Deck function number.
    pub id: u32,
    /// Title.
    pub name: String,
    /// Users, e.g. `plane 1 (cushion) LT F1`, `belt lap belt force-strain`.
    pub used_by: Vec<String>,
    /// Plane numbers whose contacts use it.
    pub planes: Vec<u32>,
}

/// The report.
#[derive(Debug, Clone, Serialize)]
pub struct SeatReport {
    /// Seat name.
    pub seat: String,
    /// Back angle from the aircraft vertical \[deg\] (None: no back or pan plane).
    pub back_angle_deg: Option<f64>,
    /// Pan angle from the aircraft horizontal, front up \[deg\].
    pub pan_angle_deg: Option<f64>,
    /// Planes.
    pub planes: Vec<PlaneRow>,
    /// Plane contacts.
    pub contacts: Vec<ContactRow>,
    /// Functions.
    pub functions: Vec<FunctionRow>,
    /// Findings.
    pub findings: Vec<String>,
}

/// The law's functions as `(slot, index)`.
fn law_functions(l: &ContactLaw<usize>) -> Vec<(&'static str, usize)> {
    let mut v = Vec::new();
    match l {
        ContactLaw::Classic { force, spike, r, g } => {
            v.push(("F1", *force));
            v.extend(spike.map(|i| ("spike", i)));
            v.extend(r.map(|i| ("R", i)));
            v.extend(g.map(|i| ("G", i)));
        }
        ContactLaw::RateDependent { f1, f2, f3, f4 } => {
            v.extend([("F1", *f1), ("F2", *f2), ("F3", *f3)]);
            v.extend(f4.map(|i| ("F4", i)));
        }
    }
    v
}

/// Build the report; `src` names the seat in the geometry's errors.
pub fn seat_report(seat: &Seat, src: &str) -> SeatReport {
    let roles = plane_roles(seat);
    let f = |i: usize| &seat.functions[i];
    let mut used: Vec<Vec<String>> = vec![Vec::new(); seat.functions.len()];
    let mut planes_of: Vec<BTreeSet<u32>> = vec![BTreeSet::new(); seat.functions.len()];
    let mut contacts = Vec::new();
    for c in &seat.plane_contacts {
        let p = &seat.planes[c.plane];
        let role = roles[c.plane].role.label();
        let fs = law_functions(&c.law);
        for &(slot, i) in &fs {
            used[i].push(format!("plane {} ({role}) {} {slot}", p.id, c.segment));
            planes_of[i].insert(p.id);
        }
        if let Some(i) = c.friction {
            used[i].push(format!("plane {} ({role}) {} friction", p.id, c.segment));
        }
        contacts.push(ContactRow {
            plane: p.id,
            role: role.into(),
            segment: c.segment.clone(),
            law: match c.law {
                ContactLaw::Classic { .. } => "classic".into(),
                ContactLaw::RateDependent { .. } => "rate-dependent".into(),
            },
            force_function: format!("{} \"{}\"", f(fs[0].1).id, f(fs[0].1).name.trim()),
            other_functions: fs[1..].iter().map(|(s, i)| format!("{s}={}", f(*i).id)).collect(),
            friction: c.friction.map(|i| f(i).id),
        });
    }
    for c in &seat.segment_contacts {
        for (slot, i) in law_functions(&c.law) {
            used[i].push(format!("segments {}-{} {slot}", c.segment_a, c.segment_b));
        }
        if let Some(i) = c.friction {
            used[i].push(format!("segments {}-{} friction", c.segment_a, c.segment_b));
        }
    }
    if let Some(h) = &seat.harness {
        for b in &h.belts {
            used[b.force_strain].push(format!("belt {} force-strain", b.name));
            for (i, slot) in [(b.r, "R"), (b.g, "G")] {
                if let Some(i) = i {
                    used[i].push(format!("belt {} {slot}", b.name));
                }
            }
            for p in &b.points {
                if let Some(function) = p.friction_function {
                    if !used[function].iter().any(|u| u == &format!("belt {} point friction", b.name)) {
                        used[function].push(format!("belt {} point friction", b.name));
                    }
                }
            }
        }
    }
    let planes: Vec<PlaneRow> = seat
        .planes
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let (n, _) = crate::model::role::in_seat_frame(seat, p);
            let segs: BTreeSet<String> =
                seat.plane_contacts.iter().filter(|c| c.plane == k).map(|c| c.segment.clone()).collect();
            PlaneRow {
                id: p.id,
                name: p.name.trim().into(),
                owner: match p.owner {
                    PlaneOwner::Seat => "seat",
                    PlaneOwner::Aircraft => "aircraft",
                    PlaneOwner::Ground => "ground",
                }
                .into(),
                role: roles[k].role.label().into(),
                role_given: roles[k].given,
                normal_seat: [n.x, n.y, n.z],
                segments: segs.into_iter().collect(),
            }
        })
        .collect();
    let mut findings = Vec::new();
    for (i, u) in used.iter().enumerate() {
        if u.is_empty() {
            findings.push(format!(
                "function {} \"{}\" is used by no contact or belt",
                f(i).id,
                f(i).name.trim()
            ));
        }
    }
    // the cushion's force functions and the other planes that share them
    let cushion: BTreeSet<usize> = seat
        .plane_contacts
        .iter()
        .filter(|c| roles[c.plane].role == crate::spec::choice::PlaneRole::Cushion)
        .map(|c| law_functions(&c.law)[0].1)
        .collect();
    for &i in &cushion {
        let others: Vec<String> = seat
            .planes
            .iter()
            .enumerate()
            .filter(|(k, p)| {
                roles[*k].role != crate::spec::choice::PlaneRole::Cushion && planes_of[i].contains(&p.id)
            })
            .map(|(k, p)| format!("{} ({})", p.id, roles[k].role.label()))
            .collect();
        let msg = format!("the cushion's force-deflection function is {} \"{}\"", f(i).id, f(i).name.trim());
        findings.push(if others.is_empty() {
            format!("{msg}, used by no other plane")
        } else {
            format!(
                "{msg}, shared with {} other planes: {} (editing it changes them too; `cushion_scale` scales the cushion contacts' copy only)",
                others.len(),
                others.join(", ")
            )
        });
    }
    let geo = seat_geometry(seat, src).ok();
    if let Some(g) = &geo {
        findings.push(format!(
            "back: plane {}, {:.2} deg from the aircraft vertical; pan: plane {}, {:.2} deg from the horizontal, front up; hinge at ({:.2}, 0, {:.2}) in, seat frame",
            seat.planes[g.back].id,
            g.back_angle_deg,
            seat.planes[g.pan].id,
            g.pan_angle_deg,
            g.hinge_m.x / INCH,
            g.hinge_m.z / INCH
        ));
    }
    SeatReport {
        seat: seat.name.clone(),
        back_angle_deg: geo.map(|g| g.back_angle_deg),
        pan_angle_deg: geo.map(|g| g.pan_angle_deg),
        planes,
        contacts,
        functions: seat
            .functions
            .iter()
            .zip(used)
            .zip(planes_of)
            .map(|((fun, u), p)| FunctionRow {
                id: fun.id,
                name: fun.name.trim().into(),
                used_by: u,
                planes: p.into_iter().collect(),
            })
            .collect(),
        findings,
    }
}

impl SeatReport {
    /// The report as markdown tables (what `egress seat check` prints).
    pub fn markdown(&self) -> String {
        let mut s = format!("# {}\n\n## Planes\n\n| plane | title | owner | role | normal (seat frame) | segments |\n|---|---|---|---|---|---|\n", self.seat);
        for p in &self.planes {
            s.push_str(&format!(
                "| {} | {} | {} | {}{} | ({:.3}, {:.3}, {:.3}) | {} |\n",
                p.id,
                p.name,
                p.owner,
                p.role,
                if p.role_given { "" } else { " (derived)" },
                p.normal_seat[0],
                p.normal_seat[1],
                p.normal_seat[2],
                p.segments.join(" ")
            ));
        }
        s.push_str("\n## Plane contacts\n\n| plane | role | segment | law | force function (F1) | other functions | friction |\n|---|---|---|---|---|---|---|\n");
        for c in &self.contacts {
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} |\n",
                c.plane,
                c.role,
                c.segment,
                c.law,
                c.force_function,
                c.other_functions.join(" "),
                c.friction.map_or("-".into(), |i| i.to_string())
            ));
        }
        s.push_str("\n## Functions\n\n| function | title | planes | used by |\n|---|---|---|---|\n");
        for f in &self.functions {
            let planes: Vec<String> = f.planes.iter().map(|p| p.to_string()).collect();
            s.push_str(&format!(
                "| {} | {} | {} | {} |\n",
                f.id,
                f.name,
                planes.join(" "),
                if f.used_by.is_empty() {
                    "**unused**".into()
                } else {
                    f.used_by.len().to_string() + " uses"
                }
            ));
        }
        s.push_str("\n## Findings\n\n");
        for x in &self.findings {
            s.push_str(&format!("- {x}\n"));
        }
        s
    }
}
