//! The seat's geometry as a picture (`egress seat plot`): side view (seat x-z) and front view (seat
//! y-z) of a built scenario at t = 0: the planes as parallelograms coloured by role, the belt paths
//! through their anchors and body points, and the occupant's contact ellipsoids (each drawn as its
//! orthographic outline: the ellipse `c + L u`, `|u| = 1`, `L L^T` the 2 x 2 block of
//! `R diag(a^2) R^T` for the two axes shown). Equal scales on both axes; up is `-z`.

use std::path::Path;

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use plotters::prelude::*;

use crate::model::role::plane_roles;
use crate::scenario::build::Scenario;
use crate::spec::choice::PlaneRole;
use crate::units::INCH;
use crate::{Error, Result};

/// What is drawn, in seat-frame inches (x forward, y right, z down).
#[derive(Debug, Clone, Default)]
pub struct SeatPicture {
    /// Plane outlines (4 corners) and roles.
    pub planes: Vec<(String, PlaneRole, [Vector3<f64>; 4])>,
    /// Belt paths (points in order).
    pub belts: Vec<(String, Vec<Vector3<f64>>)>,
    /// Occupant ellipsoids: segment name, centre, and `R diag(a^2) R^T` (seat frame, in^2).
    pub ellipsoids: Vec<(String, Vector3<f64>, Matrix3<f64>)>,
}

/// The picture of a scenario as built (settled or not).
pub fn picture(sc: &Scenario) -> SeatPicture {
    let d = sc.assembly.desc();
    let roles = plane_roles(&sc.config.seat);
    let planes = d
        .seat
        .planes
        .iter()
        .zip(&roles)
        .filter_map(|(p, r)| {
            p.plane.extent.map(|e| {
                let c = [e.corner, e.corner + e.edge_a, e.corner + e.edge_a + e.edge_b, e.corner + e.edge_b];
                (p.name.clone(), r.role, c.map(|v| v / INCH))
            })
        })
        .collect();
    let belts = d
        .belts
        .iter()
        .map(|b| {
            let pts = b.points.iter().filter_map(|p| d.belt_point_m(p)).map(|v| v / INCH).collect();
            (b.name.clone(), pts)
        })
        .collect();
    let mut ellipsoids = Vec::new();
    for b in &d.bodies {
        for e in &b.ellipsoids {
            let r = (b.orientation * e.rotation).to_rotation_matrix().into_inner();
            let a2 = Matrix3::from_diagonal(&e.semi_axes.map(|a| (a / INCH).powi(2)));
            ellipsoids.push((
                b.name.clone(),
                (b.position + b.orientation * e.centre) / INCH,
                r * a2 * r.transpose(),
            ));
        }
    }
    SeatPicture { planes, belts, ellipsoids }
}

/// The outline of an ellipsoid seen along the axis not in `(i, j)`: 73 points.
fn outline(c: &Vector3<f64>, m: &Matrix3<f64>, i: usize, j: usize) -> Vec<(f64, f64)> {
    let block = Matrix2::new(m[(i, i)], m[(i, j)], m[(j, i)], m[(j, j)]);
    let l = block.cholesky().map(|ch| ch.l()).unwrap_or_else(Matrix2::zeros);
    (0..=72)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / 72.0;
            let p = l * Vector2::new(t.cos(), t.sin());
            (c[i] + p.x, c[j] + p.y)
        })
        .collect()
}

fn role_color(r: PlaneRole) -> RGBColor {
    match r {
        PlaneRole::Cushion => RGBColor(214, 39, 40),
        PlaneRole::Back => RGBColor(31, 119, 180),
        PlaneRole::HeadPad => RGBColor(148, 103, 189),
        PlaneRole::Side => RGBColor(44, 160, 44),
        PlaneRole::Front => RGBColor(255, 127, 14),
        PlaneRole::Floor => RGBColor(140, 86, 75),
        PlaneRole::Other => RGBColor(170, 170, 170),
    }
}

/// One view: horizontal axis = seat axis `h` (0 = x, 1 = y), vertical = up (`-z`).
fn view<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pic: &SeatPicture,
    h: usize,
    title: &str,
) -> std::result::Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    let up = |v: &Vector3<f64>| (v[h], -v.z);
    let mut pts: Vec<(f64, f64)> = pic.planes.iter().flat_map(|(_, _, c)| c.iter().map(up)).collect();
    pts.extend(pic.belts.iter().flat_map(|(_, p)| p.iter().map(up)));
    for (_, c, m) in &pic.ellipsoids {
        pts.extend(outline(c, m, h, 2).into_iter().map(|(a, b)| (a, -b)));
    }
    let (mut x0, mut x1, mut y0, mut y1) = pts.iter().fold(
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY),
        |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
    );
    if !(x0.is_finite() && y0.is_finite()) {
        (x0, x1, y0, y1) = (-1.0, 1.0, -1.0, 1.0);
    }
    // equal scales: widen the narrower range to the panel's aspect
    let (w, hgt) = area.dim_in_pixel();
    let aspect = (w.saturating_sub(70)) as f64 / (hgt.saturating_sub(80)).max(1) as f64;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (mut sx, mut sy) = ((x1 - x0) * 1.05 + 1.0, (y1 - y0) * 1.05 + 1.0);
    if sx / sy > aspect {
        sy = sx / aspect;
    } else {
        sx = sy * aspect;
    }
    let mut ch = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(cx - sx / 2.0..cx + sx / 2.0, cy - sy / 2.0..cy + sy / 2.0)
        .map_err(|x| x.to_string())?;
    ch.configure_mesh()
        .x_desc(if h == 0 { "seat x, forward [in]" } else { "seat y, right [in]" })
        .y_desc("up, -z [in]")
        .light_line_style(WHITE)
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(e)?;
    let mut seen = std::collections::BTreeSet::new();
    // the large side and other planes first, so that they do not hide the back and pan
    let mut order: Vec<&(String, PlaneRole, [Vector3<f64>; 4])> = pic.planes.iter().collect();
    order.sort_by_key(|(_, r, _)| !matches!(r, PlaneRole::Other | PlaneRole::Side));
    for (_, role, c) in order {
        let col = role_color(*role);
        let mut poly: Vec<(f64, f64)> = c.iter().map(up).collect();
        poly.push(poly[0]);
        let s = ch.draw_series(std::iter::once(PathElement::new(poly, col.stroke_width(2)))).map_err(e)?;
        if seen.insert(*role) {
            s.label(role.label())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
        }
    }
    let grey = RGBColor(90, 90, 90);
    for (k, (_, c, m)) in pic.ellipsoids.iter().enumerate() {
        let o: Vec<(f64, f64)> = outline(c, m, h, 2).into_iter().map(|(a, b)| (a, -b)).collect();
        let s = ch.draw_series(std::iter::once(PathElement::new(o, grey.stroke_width(1)))).map_err(e)?;
        if k == 0 {
            s.label("occupant ellipsoids")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey));
        }
    }
    let belt = RGBColor(0, 0, 0);
    for (k, (_, p)) in pic.belts.iter().enumerate() {
        ch.draw_series(p.iter().map(|v| Circle::new(up(v), 3, belt.filled()))).map_err(e)?;
        let s = ch
            .draw_series(std::iter::once(PathElement::new(
                p.iter().map(up).collect::<Vec<_>>(),
                belt.stroke_width(2),
            )))
            .map_err(e)?;
        if k == 0 {
            s.label("belts")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], belt.stroke_width(2)));
        }
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 12))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    Ok(())
}

fn draw_both<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    pic: &SeatPicture,
    title: &str,
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|x| x.to_string())?;
    let (top, rest) = root.split_vertically(30);
    top.titled(title, ("sans-serif", 20)).map_err(|x| x.to_string())?;
    let (a, b) = rest.split_horizontally(rest.dim_in_pixel().0 * 11 / 20);
    view(&a, pic, 0, "side view (from the right)")?;
    view(&b, pic, 1, "front view (from ahead)")?;
    root.present().map_err(|x| x.to_string())
}

/// Draw `pic` into `path` (`.png` or `.svg`), written whole or not at all.
pub fn draw_seat(path: &Path, pic: &SeatPicture, title: &str) -> Result<()> {
    crate::plot::register_font();
    let err = |msg: String| Error::Plot { path: path.display().to_string(), msg };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let size = (1400, 760);
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => {
            let mut s = String::new();
            draw_both(SVGBackend::with_string(&mut s, size).into_drawing_area(), pic, title).map_err(err)?;
            crate::io::write::write_atomic(path, s.as_bytes())
        }
        Some("png") => {
            let tmp = path.with_extension("tmp.png");
            draw_both(BitMapBackend::new(&tmp, size).into_drawing_area(), pic, title).map_err(err)?;
            std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
        }
        _ => Err(Error::input(path.display().to_string(), "plot file must end in .png or .svg")),
    }
}
