//! A figure as plain data (panels of curves, scatters or bars) and its
//! drawing: plotters draws it once, as SVG, and resvg rasterises that SVG to
//! the PNG, both with the font shipped in the repository (no system font is
//! needed), so the PNG and the SVG are the same figure (text shaped and
//! kerned, lines antialiased). [`layout`] computes where every part goes
//! (plot areas, legends outside them, ticks); [`draw`] draws that layout, so
//! the tests can check the drawing's geometry.

pub mod draw;
pub mod layout;
pub mod ticks;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::{write_atomic, ReportError};

/// DejaVu Sans (its licence is beside it in `assets/`).
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// The most points one curve keeps: min/max decimation per bucket keeps every
/// peak a figure of ≤ 1000 px width can show.
pub const MAX_POINTS: usize = 2000;

/// Width of a figure, px; each panel row is [`PANEL_HEIGHT`] high.
pub const WIDTH: u32 = 960;
/// Height of one row of panels, px.
pub const PANEL_HEIGHT: u32 = 300;

/// Marker shapes of a scatter, one per grid cell of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled circle.
    Circle,
    /// A filled square.
    Square,
    /// A filled triangle.
    Triangle,
    /// A cross (×).
    Cross,
    /// An open circle.
    Ring,
}

/// The markers in the order grid cells take them.
pub const MARKERS: [Marker; 5] = [Marker::Circle, Marker::Square, Marker::Triangle, Marker::Cross, Marker::Ring];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stroke {
    /// A full line (measured, actual values), drawn wide.
    Solid,
    /// A dashed line, drawn narrow over the solid ones (desired values, true parameters).
    Dashed,
    /// Unconnected points (samples in no order, e.g. a sweep's random draws).
    Points(Marker),
    /// Bars from 0 to y, centred on x, of this width in x units (histograms).
    Bars(f64),
}

/// One curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text ("" for none).
    pub label: String,
    /// Abscissae (time, s, for the time plots), decimated for lines.
    pub t: Vec<f64>,
    /// Ordinates; non-finite values leave a gap.
    pub y: Vec<f64>,
    /// Index into [`PALETTE`].
    pub color: usize,
    /// Line, dashes, points or bars.
    pub stroke: Stroke,
}

impl Series {
    /// A curve of `y(t)`, decimated to at most [`MAX_POINTS`] points.
    pub fn new(label: impl Into<String>, t: &[f64], y: &[f64], color: usize, stroke: Stroke) -> Self {
        let (t, y) = match stroke {
            Stroke::Solid | Stroke::Dashed => decimate(t, y, MAX_POINTS),
            _ => (t.to_vec(), y.to_vec()),
        };
        Self { label: label.into(), t, y, color, stroke }
    }
}

/// A vertical line on every panel of a figure, with its legend entry (a drop time).
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// Where, in abscissa units.
    pub x: f64,
    /// Legend text.
    pub label: String,
    /// Index into [`PALETTE`].
    pub color: usize,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The ordinate's name and unit, "x [m]".
    pub y_label: String,
    /// The abscissa's name and unit when it is not the figure's.
    pub x_label: Option<String>,
    /// The curves (a legend is drawn when there are several).
    pub series: Vec<Series>,
}

impl Panel {
    /// A panel on the figure's abscissa.
    pub fn new(y_label: impl Into<String>, series: Vec<Series>) -> Self {
        Self { y_label: y_label.into(), x_label: None, series }
    }
}

/// A figure: a title, a caption for the report and a grid of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File stem: `fig4_x` gives `fig4_x.png` and `fig4_x.svg`.
    pub stem: String,
    /// Drawn above the panels.
    pub title: String,
    /// Shown under the figure in the report.
    pub caption: String,
    /// The abscissa's name and unit.
    pub x_label: String,
    /// Rows × columns.
    pub grid: (usize, usize),
    /// The panels, row by row.
    pub panels: Vec<Panel>,
    /// Vertical lines drawn on every panel (e.g. the time the object was dropped).
    pub marks: Vec<Mark>,
}

/// Colours: blue, orange, green, red, purple, brown, pink, grey, olive, cyan; then black.
pub const PALETTE: [RGBColor; 11] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 0),
];
/// The palette index of black (desired values).
pub const BLACK_INDEX: usize = 10;

/// The values of a label, without the keys: `controller.kind=eq14, sim.dt=1e-4`
/// and `kind=eq14, dt=1e-4` both give `eq14, 1e-4` (a compare names a variant
/// by the key's last part, a sweep's cell by the whole key).
pub fn label_values(label: &str) -> String {
    label.split(", ").map(|part| part.split_once('=').map_or(part, |(_, v)| v)).collect::<Vec<_>>().join(", ")
}

/// The colour of a value (a compare variant's label, a sweep's grid cell):
/// FNV-1a of its values' text ([`label_values`], keys left out) into the ten
/// colours, so the same value has the same colour in every figure, whatever
/// the order of the variants and however the key is spelled.
pub fn value_color(label: &str) -> usize {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in label_values(label).as_bytes() {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    (h % 10) as usize
}

/// A figure drawn: the two files and the SVG text (inlined in the report).
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    /// The PNG file.
    pub png: PathBuf,
    /// The SVG file.
    pub svg_path: PathBuf,
    /// The SVG document.
    pub svg: String,
}

/// Draws `fig` into `dir/<stem>.svg` and, rasterised from that SVG,
/// `dir/<stem>.png` (each through a temporary file).
pub fn render(fig: &Figure, dir: &Path) -> Result<Rendered, ReportError> {
    ensure_font()?;
    let geometry = layout::layout(fig);
    let size = (geometry.width, geometry.height);
    let png = dir.join(format!("{}.png", fig.stem));
    let svg_path = dir.join(format!("{}.svg", fig.stem));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw::draw(&root, fig, &geometry)
            .and_then(|()| root.present().map_err(describe))
            .map_err(|message| ReportError::Plot { file: svg_path.clone(), message })?;
    }
    let bytes = rasterize(&svg).map_err(|message| ReportError::Plot { file: png.clone(), message })?;
    write_atomic(&png, &bytes)?;
    write_atomic(&svg_path, svg.as_bytes())?;
    Ok(Rendered { png, svg_path, svg })
}

/// The shipped font as the only font resvg knows: every family the SVG
/// names (plotters writes `sans-serif`) is drawn with it.
struct ShippedFont;

impl resvg::usvg::FontResolver for ShippedFont {
    fn select_font(&self, _: &resvg::usvg::Font) -> Option<resvg::usvg::FontKey> {
        Some(resvg::usvg::FontKey(0))
    }

    fn select_fallback(&self, _: char, _: &resvg::usvg::Font, _: &[resvg::usvg::FontKey]) -> Option<resvg::usvg::FontKey> {
        None
    }

    fn load(&self, _: resvg::usvg::FontKey) -> Option<resvg::usvg::FontData> {
        Some(resvg::usvg::FontData::new(FONT, 0))
    }
}

/// The PNG of an SVG document, rendered by resvg with the shipped font.
pub fn rasterize(svg: &str) -> Result<Vec<u8>, String> {
    let resolvers = resvg::usvg::Resolvers { font: &ShippedFont, ..Default::default() };
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default(), &resolvers).map_err(|e| format!("the figure's SVG does not parse: {e}"))?;
    let size = tree.size().to_int_size();
    let mut pixmap =
        resvg::tiny_skia::Pixmap::new(size.width(), size.height()).ok_or_else(|| format!("no {}×{} pixel image can be made", size.width(), size.height()))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(&tree, resvg::tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| format!("PNG encoding: {e}"))
}

/// Registers the shipped font as plotters' "sans-serif" (once per process).
pub(crate) fn ensure_font() -> Result<(), ReportError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(ReportError::Plot { file: PathBuf::from("assets/DejaVuSans.ttf"), message: "the shipped font does not parse".into() })
    }
}

/// A drawing error as a sentence (plotters' own Display of a backend error is Rust Debug text).
fn describe<E: std::error::Error + Send + Sync + 'static>(e: DrawingAreaErrorKind<E>) -> String {
    use plotters_backend::DrawingErrorKind;
    match e {
        DrawingAreaErrorKind::BackendError(DrawingErrorKind::DrawingError(inner)) => inner.to_string(),
        DrawingAreaErrorKind::BackendError(DrawingErrorKind::FontError(font)) => format!("font: {font}"),
        other => other.to_string(),
    }
}

/// The runs of finite points of a series (a gap at each non-finite value).
pub(crate) fn segments(s: &Series) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for (&t, &y) in s.t.iter().zip(&s.y) {
        if t.is_finite() && y.is_finite() {
            cur.push((t, y));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// [min, max] of the finite values, widened by `pad` of the span (and to a
/// non-empty interval when all values are equal).
pub(crate) fn padded(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - d, hi + d);
    }
    (lo - pad * span, hi + pad * span)
}

/// Min/max decimation: `n` points become at most `max_points`, keeping in each
/// bucket its smallest and largest value (in time order) and a gap marker if
/// the bucket holds a non-finite value.
pub fn decimate(t: &[f64], y: &[f64], max_points: usize) -> (Vec<f64>, Vec<f64>) {
    let n = t.len().min(y.len());
    if n <= max_points || max_points < 6 {
        return (t[..n].to_vec(), y[..n].to_vec());
    }
    let buckets = max_points / 3;
    let mut ot = Vec::with_capacity(3 * buckets);
    let mut oy = Vec::with_capacity(3 * buckets);
    for b in 0..buckets {
        let (i0, i1) = (b * n / buckets, ((b + 1) * n / buckets).max(b * n / buckets + 1));
        let (mut imin, mut imax, mut igap) = (None::<usize>, None::<usize>, None::<usize>);
        for i in i0..i1 {
            let v = y[i];
            if !v.is_finite() {
                igap.get_or_insert(i);
                continue;
            }
            match imin {
                Some(k) if v >= y[k] => {}
                _ => imin = Some(i),
            }
            match imax {
                Some(k) if v <= y[k] => {}
                _ => imax = Some(i),
            }
        }
        let mut keep: Vec<usize> = [imin, imax, igap].into_iter().flatten().collect();
        keep.sort_unstable();
        keep.dedup();
        for i in keep {
            ot.push(t[i]);
            oy.push(y[i]);
        }
    }
    (ot, oy)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_gaps() {
        let t: Vec<f64> = (0..10_000).map(|i| i as f64).collect();
        let mut y: Vec<f64> = t.iter().map(|v| (v * 0.01).sin()).collect();
        y[5000] = 7.0;
        y[7000] = f64::NAN;
        let (dt, dy) = decimate(&t, &y, 600);
        assert!(dt.len() <= 600);
        assert!(dy.contains(&7.0));
        assert!(dy.iter().any(|v| v.is_nan()));
        assert!(dt.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn a_value_has_one_colour_however_its_key_is_spelled() {
        assert_eq!(label_values("controller.kind=eq14, sim.dt=1e-4"), "eq14, 1e-4");
        assert_eq!(value_color("controller.kind=eq14"), value_color("kind=eq14"));
        assert_eq!(value_color("kind=eq14"), value_color("eq14"));
    }

    #[test]
    fn ranges_are_never_empty() {
        assert_eq!(padded([2.0, 2.0].into_iter(), 0.1), (1.8, 2.2));
        assert_eq!(padded([f64::NAN].into_iter(), 0.1), (-1.0, 1.0));
    }
}
