//! Line plots (PNG or SVG by file extension) with plotters. The font (DejaVu Sans, in `assets/`, under
//! the Bitstream Vera / DejaVu licence) is compiled in, so plots look the same on every machine.
//! Files are drawn to a temporary sibling and renamed: a plot is written whole or not at all.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::{Error, Result};

static FONT: Once = Once::new();
const FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

pub(crate) fn register_font() {
    FONT.call_once(|| {
        // The bytes are a valid TrueType font shipped with the crate; failure would be a packaging bug.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_BYTES);
    });
}

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Line {
    /// Legend label.
    pub label: String,
    /// Abscissae (already in display units).
    pub x: Vec<f64>,
    /// Ordinates (already in display units).
    pub y: Vec<f64>,
    /// Palette index.
    pub color: usize,
    /// Draw as points instead of a line.
    pub points: bool,
    /// Marker radius in pixels (points only).
    pub radius: u32,
}

impl Line {
    /// A solid line.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, color: usize) -> Line {
        Line { label: label.into(), x, y, color, points: false, radius: 0 }
    }
    /// Markers only.
    pub fn points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, color: usize) -> Line {
        Line { label: label.into(), x, y, color, points: true, radius: 4 }
    }
    /// One larger marker at (`x`, `y`): a start or an end point on a path.
    pub fn marker(label: impl Into<String>, x: f64, y: f64, color: usize) -> Line {
        Line { label: label.into(), x: vec![x], y: vec![y], color, points: true, radius: 7 }
    }
}

/// One chart panel.
#[derive(Debug, Clone, Default)]
pub struct Chart {
    /// Title above the panel.
    pub title: String,
    /// Abscissa label with unit.
    pub x_label: String,
    /// Ordinate label with unit.
    pub y_label: String,
    /// The lines.
    pub lines: Vec<Line>,
}

/// The palette: colours told apart on white, the first eight those every plot has used; a chart with
/// more lines than [`PALETTE`] has repeats (callers with more series draw small multiples).
const PALETTE: [RGBColor; 16] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(80, 80, 80),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(128, 0, 0),
    RGBColor(0, 128, 128),
    RGBColor(255, 0, 255),
    RGBColor(0, 0, 0),
    RGBColor(170, 110, 40),
];

/// Distinct colours [`Line::color`] can name before they repeat.
pub const DISTINCT_COLORS: usize = PALETTE.len();

/// More lines than this and the legend is drawn beside the chart instead of over it.
const LEGEND_INSIDE_MAX: usize = 5;

/// Width of a legend beside the chart \[px\].
const LEGEND_BESIDE_PX: u32 = 230;

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = vals
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let size = lo.abs().max(hi.abs());
    if hi - lo <= 1e-9 * size || size == 0.0 {
        // a constant series: a band around it (a tenth of its value, or one unit around zero), not a
        // range of round-off whose tick labels read as noise
        let pad = if size > 0.0 { 0.1 * size } else { 1.0 };
        return (lo - pad, hi + pad);
    }
    let pad = (hi - lo) * 0.05;
    (lo - pad, hi + pad)
}

fn draw_on<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    c: &Chart,
) -> std::result::Result<(), String> {
    let (x0, x1) = range(c.lines.iter().flat_map(|l| l.x.iter().copied()));
    let (mut y0, mut y1) = range(c.lines.iter().flat_map(|l| l.y.iter().copied()));
    // a scatter chart keeps its top band free for the legend, so that no point hides behind it, and
    // room below its lowest marker
    let scatter = c.lines.iter().all(|l| l.points);
    if scatter {
        let h = y1 - y0;
        (y0, y1) = (y0 - 0.05 * h, y1 + 0.35 * h);
    }
    let beside = c.lines.len() > LEGEND_INSIDE_MAX;
    let (w, _) = area.dim_in_pixel();
    let (area, legend) = if beside && w > 2 * LEGEND_BESIDE_PX {
        let (a, l) = area.split_horizontally(w - LEGEND_BESIDE_PX);
        (a, Some(l))
    } else {
        (area.clone(), None)
    };
    let mut ch = ChartBuilder::on(&area)
        .caption(&c.title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    let span = (y1 - y0).abs().max(y0.abs().max(y1.abs()) * 1e-12);
    let yfmt = move |v: &f64| {
        if !(1e-2..=1e5).contains(&span) {
            format!("{v:.2e}")
        } else {
            // enough decimals to tell the ticks apart
            let dec = (2.0 - span.log10().floor()).clamp(0.0, 6.0) as usize;
            format!("{v:.dec$}")
        }
    };
    ch.configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .y_label_formatter(&yfmt)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())?;
    for l in &c.lines {
        let col = color(l.color);
        let pts: Vec<(f64, f64)> =
            l.x.iter()
                .copied()
                .zip(l.y.iter().copied())
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .collect();
        if l.points {
            let r = l.radius;
            ch.draw_series(pts.iter().map(|&p| Circle::new(p, r, col.filled())))
                .map_err(|e| e.to_string())?
                .label(&l.label)
                .legend(move |(x, y)| Circle::new((x + 10, y), r.min(5), col.filled()));
        } else {
            ch.draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(&l.label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
        }
    }
    if let Some(legend) = legend {
        return draw_legend_beside(&legend, &c.lines);
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .position(legend_corner(c, (x0, x1), (y0, y1), scatter))
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// The corner of the chart the legend covers least: of the four corner boxes (a third of the width,
/// 40 % of the height), the one holding the fewest samples, a marker ([`Line::marker`]) counting as a
/// thousand so that no start or end point hides behind the legend; ties keep the usual corner (upper
/// right for a scatter chart, lower right otherwise).
fn legend_corner(
    c: &Chart,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    scatter: bool,
) -> SeriesLabelPosition {
    use SeriesLabelPosition::{LowerLeft, LowerRight, UpperLeft, UpperRight};
    let corners = if scatter {
        [UpperRight, UpperLeft, LowerRight, LowerLeft]
    } else {
        [LowerRight, UpperRight, LowerLeft, UpperLeft]
    };
    let mut count = [0usize; 4];
    for l in &c.lines {
        let weight = if l.points && l.x.len() == 1 { 1000 } else { 1 };
        for (&x, &y) in l.x.iter().zip(&l.y) {
            let (u, v) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
            if !(u.is_finite() && v.is_finite()) {
                continue;
            }
            let (right, left, up, low) = (u > 2.0 / 3.0, u < 1.0 / 3.0, v > 0.6, v < 0.4);
            for (k, corner) in corners.iter().enumerate() {
                let inside = match corner {
                    UpperRight => right && up,
                    UpperLeft => left && up,
                    LowerRight => right && low,
                    _ => left && low,
                };
                if inside {
                    count[k] += weight;
                }
            }
        }
    }
    let best = (0..4).min_by_key(|&k| (count[k], k)).unwrap_or(0);
    corners.into_iter().nth(best).unwrap_or(LowerRight)
}

/// The legend of `lines` in its own area beside the chart, one entry a row from the top.
fn draw_legend_beside<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    lines: &[Line],
) -> std::result::Result<(), String> {
    let font = ("sans-serif", 13).into_font().color(&BLACK);
    for (i, l) in lines.iter().enumerate() {
        let y = 45 + 18 * i as i32;
        let col = color(l.color);
        if l.points {
            area.draw(&Circle::new((15, y), l.radius.min(5), col.filled())).map_err(|e| e.to_string())?;
        } else {
            area.draw(&PathElement::new(vec![(5, y), (25, y)], col.stroke_width(2)))
                .map_err(|e| e.to_string())?;
        }
        area.draw(&Text::new(l.label.clone(), (32, y - 7), font.clone())).map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn draw_all<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    charts: &[Chart],
    cols: usize,
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let cols = cols.clamp(1, charts.len().max(1));
    let panels = root.split_evenly((charts.len().max(1).div_ceil(cols), cols));
    for (a, c) in panels.iter().zip(charts) {
        draw_on(a, c)?;
    }
    root.present().map_err(|e| e.to_string())
}

/// The plot file extensions [`draw`] writes.
const PLOT_EXTENSIONS: [&str; 2] = ["png", "svg"];

fn plot_extension_error(path: &Path) -> Error {
    Error::input(crate::io::temp_name::user_path(path), "plot file must end in .png or .svg")
}

/// Check, before a run starts, that `path` can take a plot ([`draw`]): a `.png` or `.svg` file that
/// can be written (see [`crate::io::write::check_output_file`]).
pub fn check_plot_path(path: &Path) -> Result<()> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or_default();
    if !PLOT_EXTENSIONS.contains(&ext) {
        return Err(plot_extension_error(path));
    }
    crate::io::write::check_output_file("plot", path, &PLOT_EXTENSIONS)
}

/// Draw `charts` stacked vertically into `path` (`.png` or `.svg`), each panel `width x panel_height` px.
/// The picture is drawn in memory and written with [`crate::io::write::write_atomic`], so a failed write
/// leaves no partial plot.
pub fn draw(path: &Path, charts: &[Chart], width: u32, panel_height: u32) -> Result<()> {
    draw_grid(path, charts, 1, width, panel_height)
}

/// Draw `charts` in a grid of `cols` columns, row by row, each panel `panel_width x panel_height` px
/// (as [`draw`] does for one column).
pub fn draw_grid(
    path: &Path,
    charts: &[Chart],
    cols: usize,
    panel_width: u32,
    panel_height: u32,
) -> Result<()> {
    register_font();
    let err = |msg: String| Error::Plot { path: crate::io::temp_name::user_path(path), msg };
    let cols = cols.clamp(1, charts.len().max(1));
    let rows = charts.len().max(1).div_ceil(cols);
    let size = (panel_width * cols as u32, panel_height * rows as u32);
    let bytes = match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => {
            let mut s = String::new();
            draw_all(SVGBackend::with_string(&mut s, size).into_drawing_area(), charts, cols).map_err(err)?;
            s.into_bytes()
        }
        Some("png") => {
            let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
            draw_all(BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area(), charts, cols)
                .map_err(err)?;
            encode_png(&rgb, size).map_err(|e| err(format!("PNG encoding: {e}")))?
        }
        _ => return Err(plot_extension_error(path)),
    };
    crate::io::write::write_atomic(path, &bytes)
}

/// An 8-bit RGB buffer as PNG bytes.
fn encode_png(rgb: &[u8], (w, h): (u32, u32)) -> std::result::Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()?.write_image_data(rgb)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_keeps_off_a_marker_and_the_data() {
        // a path through the upper left and a start marker in the lower right (the usual corner)
        let x: Vec<f64> = (0..50).map(|i| i as f64 / 100.0).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.0 - v).collect();
        let c = Chart {
            lines: vec![Line::new("path", x, y, 0), Line::marker("start", 0.95, 0.05, 2)],
            ..Chart::default()
        };
        let at = legend_corner(&c, (0.0, 1.0), (0.0, 1.0), false);
        assert!(matches!(at, SeriesLabelPosition::UpperRight), "{at:?}");
        // nothing anywhere: the usual corner
        let empty = Chart::default();
        assert!(matches!(
            legend_corner(&empty, (0.0, 1.0), (0.0, 1.0), false),
            SeriesLabelPosition::LowerRight
        ));
    }

    #[test]
    fn a_constant_series_gets_a_band_not_round_off() {
        assert_eq!(range([0.0, 0.0].into_iter()), (-1.0, 1.0));
        assert_eq!(range([5.0, 5.0].into_iter()), (4.5, 5.5));
        let (lo, hi) = range([0.0, 10.0].into_iter());
        assert!((lo + 0.5).abs() < 1e-12 && (hi - 10.5).abs() < 1e-12);
    }

    #[test]
    fn the_palette_has_no_repeats() {
        for i in 0..PALETTE.len() {
            for j in 0..i {
                assert_ne!(PALETTE[i], PALETTE[j], "colours {j} and {i} are the same");
            }
        }
    }
}
