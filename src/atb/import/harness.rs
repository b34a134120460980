//! Cards F.8: the harness (F.8.a), its belts (F.8.b points per belt, F.8.c functions and slack) and
//! their points (F.8.d.1/2).

use super::fields::{count, id, refuse};
use super::reader::Reader;
use crate::atb::origin::{self as o, Place};
use crate::spec::seat::{
    BeltPointFrictionSpec, BeltPointSpec, BeltSpec, BeltSurfaceSpec, HarnessSpec, UnitSpec,
};
use crate::Result;

impl Reader<'_> {
    pub(super) fn read_harness(&mut self) -> Result<HarnessSpec> {
        let a = self.cur.card("F.8.a")?;
        self.seat_origins.add("harness.", &Place::of(&a), "harness", o::F8A);
        for i in 1..5 {
            a.zero(i, "belts in harness", "more than one harness")?;
        }
        let nbelts = count(&a, 0, "belts in harness")?;
        let max_iterations = match id(&a, 5, "max iterations")? {
            0 => 10,
            n => n,
        };
        let strain_tolerance = match a.f64(6, "max strain convergence")? {
            0.0 => 0.01,
            e => e,
        };
        let b = self.cur.values("F.8.b", nbelts)?;
        let npts = (0..nbelts).map(|i| count(&b, i, "points per belt")).collect::<Result<Vec<_>>>()?;
        let mut belts = Vec::with_capacity(nbelts);
        for (n, &np) in npts.iter().enumerate() {
            let c = self.cur.card("F.8.c")?;
            let (path, label) = (format!("harness.belts[{n}]."), format!("belt {}", n + 1));
            self.seat_origins.add(&path, &Place::of(&c), &label, o::F8C);
            self.seat_origins.add_shifted(format!("{path}points"), &Place::of(&b), &label, o::F8B, n);
            let f: Vec<u32> =
                (0..4).map(|i| id(&c, i, ["F1", "F2", "F3", "F4"][i])).collect::<Result<_>>()?;
            c.zero(1, "F2", "a rate-dependent belt")?;
            self.role(&c, 0, f[0], UnitSpec::Strain, UnitSpec::Lb, "belt force-strain function")?;
            self.role(&c, 2, f[2], UnitSpec::Strain, UnitSpec::Dimensionless, "belt R function")?;
            self.role(&c, 3, f[3], UnitSpec::Strain, UnitSpec::Dimensionless, "belt G function")?;
            let mut points = Vec::with_capacity(np);
            for p in 0..np {
                let (point, place) = self.read_belt_point(p == 0 || p + 1 == np)?;
                self.seat_origins.add(
                    format!("{path}points[{p}]."),
                    &place,
                    format!("{label} point {}", p + 1),
                    o::F8D1,
                );
                points.push(point);
            }
            belts.push(BeltSpec {
                name: format!("belt {}", n + 1),
                force_strain: f[0],
                r: (f[2] != 0).then_some(f[2]),
                g: (f[3] != 0).then_some(f[3]),
                initial_slack_in: Some(c.f64(5, "initial slack")?),
                initial_slack_m: None,
                points,
            });
        }
        Ok(HarnessSpec { max_iterations, strain_tolerance, belts })
    }

    /// Cards F.8.d.1/2: segment, ellipsoid (0: a bare point; the segment's own number: on its
    /// ellipsoid), preferred-direction and delta-R flags, F1-F4 (the point's own contact: must be 0),
    /// friction (0: locked; N: function N), location; then offset and preferred direction.
    fn read_belt_point(&mut self, end: bool) -> Result<(BeltPointSpec, Place)> {
        let c = self.cur.card("F.8.d.1")?;
        let d2 = self.cur.card("F.8.d.2")?;
        let k = count(&c, 0, "segment")?;
        if k > 100 {
            return Err(refuse(&c, 0, "segment", format!("{k}: a tie point")));
        }
        for (i, what) in [(4, "F1"), (5, "F2"), (6, "F3"), (7, "F4")] {
            c.zero(i, what, "a belt point's own contact with its ellipsoid")?;
        }
        if !end && c.int(3, "delta R")? != 0 {
            return Err(refuse(&c, 3, "delta R", "an interior belt point that moves over its ellipsoid"));
        }
        let f = c.int(8, "friction")?;
        let friction = match f {
            0 => BeltPointFrictionSpec::Locked,
            f if f > 0 => {
                self.role(&c, 8, f as u32, UnitSpec::In, UnitSpec::Dimensionless, "belt friction function")?;
                BeltPointFrictionSpec::Function(f as u32)
            }
            f => return Err(refuse(&c, 8, "friction", format!("{f}: a point that never lifts off (KEEP)"))),
        };
        let e = count(&c, 1, "ellipsoid")?;
        let mut location = c.v3(9, "location")?;
        let surface = if e == 0 {
            let offset = d2.v3(0, "offset")?;
            for (l, o) in location.iter_mut().zip(offset) {
                *l += o;
            }
            BeltSurfaceSpec::Point
        } else if e == k {
            BeltSurfaceSpec::Ellipsoid
        } else {
            return Err(refuse(
                &c,
                1,
                "ellipsoid",
                format!("{e}: a belt point on another ellipsoid than segment {k}'s own"),
            ));
        };
        let point = BeltPointSpec {
            segment: self.body_name(&c, 0, k)?,
            surface,
            friction,
            location_in: Some(location),
            location_m: None,
        };
        Ok((point, Place::of(&c)))
    }
}
