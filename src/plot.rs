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
}

impl Line {
    /// A solid line.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, color: usize) -> Line {
        Line { label: label.into(), x, y, color, points: false }
    }
    /// Markers only.
    pub fn points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, color: usize) -> Line {
        Line { label: label.into(), x, y, color, points: true }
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

fn color(i: usize) -> RGBColor {
    const P: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(80, 80, 80),
    ];
    P[i % P.len()]
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = vals
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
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
    let mut ch = ChartBuilder::on(area)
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
            ch.draw_series(pts.iter().map(|&p| Circle::new(p, 4, col.filled())))
                .map_err(|e| e.to_string())?
                .label(&l.label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
        } else {
            ch.draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(&l.label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
        }
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .position(if scatter { SeriesLabelPosition::UpperRight } else { SeriesLabelPosition::LowerRight })
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(())
}

fn draw_all<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    charts: &[Chart],
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((charts.len().max(1), 1));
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
    register_font();
    let err = |msg: String| Error::Plot { path: crate::io::temp_name::user_path(path), msg };
    let size = (width, panel_height * charts.len().max(1) as u32);
    let bytes = match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => {
            let mut s = String::new();
            draw_all(SVGBackend::with_string(&mut s, size).into_drawing_area(), charts).map_err(err)?;
            s.into_bytes()
        }
        Some("png") => {
            let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
            draw_all(BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area(), charts).map_err(err)?;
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
