//! The seat spec: the seat vehicle's body segment and motion table (cards B.2, C), the planes (D.2)
//! and the frames they are fixed in, the D.5 ellipsoids in use, the functions (E.1-E.4) with the
//! units their uses imply, the contacts (F.1, F.3), the harness (F.8) and the wind (E.6, F.7).

use super::functions::RawFunction;
use super::reader::{Reader, Seg};
use super::vehicles::Motion;
use crate::atb::body::SegmentCards;
use crate::atb::origin::{self as o, Place};
use crate::spec::choice::PlaneOwner;
use crate::spec::common::V3;
use crate::spec::pulse::{PulseSpec, TablePulseSpec};
use crate::spec::seat::{
    ExtraEllipsoidSpec, FormSpec, FunctionSpec, HarnessSpec, PlaneContactSpec, PlaneSpec, PoseSpec, SeatSpec,
    SegmentContactSpec, UnitSpec, WindSpec,
};
use crate::{Error, Result};

impl Reader<'_> {
    /// The seat spec from what was read.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn seat_spec(
        &mut self,
        seat: usize,
        planes: Vec<(u32, String, [V3; 3])>,
        extras: Vec<(u32, V3, V3, V3, Place)>,
        functions: Vec<RawFunction>,
        plane_contacts: Vec<PlaneContactSpec>,
        segment_contacts: Vec<SegmentContactSpec>,
        harness: Option<HarnessSpec>,
        wind: Option<WindSpec>,
    ) -> Result<SeatSpec> {
        let v = &self.vehicles[seat];
        let Motion::Table { position_in, ypr_deg, velocity_in_s, rows, reference, interpolation } = &v.motion
        else {
            return Err(Error::input_at(
                &self.file,
                v.line,
                format!("card C.2.a: the seat \"{}\" has no prescribed motion table", v.title),
            ));
        };
        let mut notes = vec![format!(
            "Imported by `egress atb import` from {}; see validation/atb/cards.md for the rules.",
            self.file
        )];
        self.seat_origins.add("pulse.", &v.c2a, format!("vehicle \"{}\"", v.title), o::C2A);
        let body = match self.body.segments.get(v.segment.wrapping_sub(1)) {
            Some(s) => {
                let place = &self.places.segments[v.segment - 1];
                self.seat_origins.add("body.", place, format!("seat segment {}", s.name), o::B2A);
                s.spec()
            }
            None => {
                notes.push("The seat vehicle has no body segment (B.2): placeholder mass properties; its motion is prescribed, so they act on nothing.".into());
                SegmentCards {
                    line: v.line,
                    name: "SEAT".into(),
                    weight_lb: 1.0,
                    moments: [1.0; 3],
                    semi_axes: [1.0; 3],
                    centre: [0.0; 3],
                    axes_ypr: [0.0; 3],
                }
                .spec()
            }
        };
        for u in self.vehicles.iter().filter(|u| !matches!(self.kind(u.segment), Seg::Seat | Seg::Aircraft)) {
            notes.push(format!(
                "Vehicle \"{}\" (card C.2.a line {}, segment {}): no force uses it; not carried.",
                u.title, u.line, u.segment
            ));
        }
        let planes = planes
            .into_iter()
            .map(|(id, name, points)| {
                let owner = self.owners.get(&id).map(|o| o.0).unwrap_or_else(|| {
                    notes.push(format!(
                        "Plane {id} \"{name}\": no allocation uses it; fixed in the aircraft by rule."
                    ));
                    PlaneOwner::Aircraft
                });
                PlaneSpec { id, name, owner, points_in: Some(points), points_m: None, role: None }
            })
            .collect();
        let mut extra_ellipsoids = Vec::with_capacity(extras.len());
        for (id, semi, centre, ypr, place) in extras {
            let k = match self.extra_uses.get(&id) {
                Some(&(k, _)) => k,
                None if (1..=self.body.segments.len()).contains(&(id as usize)) => id as usize,
                None => {
                    notes
                        .push(format!("Ellipsoid {id} (card D.5): no contact or wind uses it; not carried."));
                    continue;
                }
            };
            let segment = match self.kind(k) {
                Seg::Occupant(k) => self.body.segments[k - 1].name.clone(),
                Seg::Seat => self.seat_name(),
                _ => {
                    return Err(Error::input(
                        &self.file,
                        format!("card D.5 ellipsoid {id}: segment {k} is not a body segment or the seat"),
                    ))
                }
            };
            let path = format!("extra_ellipsoids[{}].", extra_ellipsoids.len());
            self.seat_origins.add(path, &place, format!("ellipsoid {id}"), o::D5);
            extra_ellipsoids.push(ExtraEllipsoidSpec {
                id,
                segment,
                semi_axes_in: Some(semi),
                semi_axes_m: None,
                centre_in: Some(centre),
                centre_m: None,
                yaw_pitch_roll_deg: ypr,
            });
        }
        let functions = functions
            .into_iter()
            .map(|f| {
                let (x_unit, y_unit) = match (self.roles.get(&f.id), &f.form) {
                    (Some((x, y, _)), _) => (*x, *y),
                    (None, FormSpec::Constant(_)) => (UnitSpec::In, UnitSpec::Dimensionless),
                    (None, _) => (UnitSpec::In, UnitSpec::Lb),
                };
                FunctionSpec { id: f.id, name: f.name, x_unit, y_unit, form: f.form, d4: f.d4 }
            })
            .collect();
        Ok(SeatSpec {
            name: v.title.clone(),
            source: format!("{}: cards B.2, C, D.2, D.5, E.1-E.6, F.1, F.3, F.7, F.8", self.file),
            notes,
            body,
            initial_pose: PoseSpec {
                position_in: Some(*position_in),
                position_m: None,
                yaw_pitch_roll_deg: *ypr_deg,
                velocity_in_s: Some(*velocity_in_s),
                velocity_m_s: None,
            },
            planes,
            extra_ellipsoids,
            functions,
            plane_contacts,
            segment_contacts,
            harness,
            pulse: PulseSpec::Table(TablePulseSpec {
                rows_s_g_deg_s2: rows.clone(),
                motion_reference: *reference,
                interpolation: *interpolation,
            }),
            wind,
        })
    }
}
