//! The seat file's windblast (ATB cards E.6, F.7) as the engine's wind pressure laws and
//! allocations.

use std::collections::BTreeMap;

use super::occupant::quat;
use crate::model::assembly::desc::{ContactEllipsoid, SeatPlane};
use crate::model::assembly::desc::{WindBlockerDesc, WindDesc};
use crate::model::body::{PressureTable, Seat, VelocityPressure, Wind};
use crate::spec::choice::WindMethod;
use crate::spec::seat::WindLaw;
use crate::Result;

/// The seat file's windblast (ATB cards E.6, F.7) as engine wind laws and allocations. `planes` are
/// the seat planes as built; `ell_index` maps an extra ellipsoid to its body and index.
pub(super) fn windblast(
    seat: &Seat,
    w: &Wind,
    planes: &[SeatPlane],
    ell_index: &BTreeMap<usize, (String, usize)>,
) -> Result<(Vec<WindLaw<VelocityPressure, PressureTable>>, Vec<WindDesc>)> {
    let pressures = w.pressures.iter().map(|p| p.law.clone()).collect();
    let own = |extra: Option<usize>| extra.and_then(|k| ell_index.get(&k)).map_or(0, |(_, i)| *i);
    let seat_ellipsoid = |extra: Option<usize>| {
        let e = extra.map_or(&seat.body.ellipsoid, |k| &seat.extra_ellipsoids[k].ellipsoid);
        ContactEllipsoid { centre: e.centre_m, rotation: quat(&e.orientation), semi_axes: e.semi_axes_m }
    };
    let allocations = w
        .allocations
        .iter()
        .map(|a| WindDesc {
            body: a.segment.clone(),
            ellipsoid: own(a.ellipsoid),
            method: if a.grid { WindMethod::Grid } else { WindMethod::EntireArea },
            plane: planes[a.plane].plane,
            plane_frame: planes[a.plane].frame,
            pressure: a.pressure,
            drag: a.drag.clone(),
            blockers: a
                .blockers
                .iter()
                .map(|(s, e)| {
                    if s == &seat.body.name {
                        WindBlockerDesc::Seat(seat_ellipsoid(*e))
                    } else {
                        WindBlockerDesc::Body(s.clone(), own(*e))
                    }
                })
                .collect(),
        })
        .collect();
    Ok((pressures, allocations))
}
