//! A figure as plain data (panels of time series) and its drawing with
//! plotters, to PNG and to SVG, with the font shipped in the repository (no
//! system font is needed).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::element::{DashedPathElement, PathElement};
use plotters::prelude::*;
use plotters::style::FontStyle;

use super::{temp_name, write_atomic, ReportError};

/// DejaVu Sans (its licence is beside it in `assets/`).
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// The most points one curve keeps: min/max decimation per bucket keeps every
/// peak a figure of ≤ 1000 px width can show.
pub const MAX_POINTS: usize = 2000;

/// Width of a figure, px; each panel row is [`PANEL_HEIGHT`] high.
pub const WIDTH: u32 = 960;
/// Height of one row of panels, px.
pub const PANEL_HEIGHT: u32 = 300;

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A full line (measured, actual values).
    Solid,
    /// A dashed line (desired values, true parameters).
    Dashed,
}

/// One curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text ("" for none).
    pub label: String,
    /// Abscissae (time, s), decimated.
    pub t: Vec<f64>,
    /// Ordinates; non-finite values leave a gap.
    pub y: Vec<f64>,
    /// Index into [`PALETTE`].
    pub color: usize,
    /// Solid or dashed.
    pub stroke: Stroke,
}

impl Series {
    /// A curve of `y(t)`, decimated to at most [`MAX_POINTS`] points.
    pub fn new(label: impl Into<String>, t: &[f64], y: &[f64], color: usize, stroke: Stroke) -> Self {
        let (t, y) = decimate(t, y, MAX_POINTS);
        Self { label: label.into(), t, y, color, stroke }
    }
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The ordinate's name and unit, "x [m]".
    pub y_label: String,
    /// The curves (a legend is drawn when there are several).
    pub series: Vec<Series>,
}

/// A figure: a title, a caption for the report and a grid of panels sharing the time axis.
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
}

impl Figure {
    /// Pixel size: [`WIDTH`] × rows · [`PANEL_HEIGHT`] plus the title.
    pub fn size(&self) -> (u32, u32) {
        (WIDTH, 40 + PANEL_HEIGHT * self.grid.0.max(1) as u32)
    }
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

/// Draws `fig` into `dir/<stem>.png` and `dir/<stem>.svg` (each through a temporary file).
pub fn render(fig: &Figure, dir: &Path) -> Result<Rendered, ReportError> {
    ensure_font()?;
    let size = fig.size();
    let png = dir.join(format!("{}.png", fig.stem));
    let svg_path = dir.join(format!("{}.svg", fig.stem));
    let tmp = temp_name(&png);
    let drawn = {
        let root = BitMapBackend::new(&tmp, size).into_drawing_area();
        draw(&root, fig).and_then(|()| root.present().map_err(|e| e.to_string()))
    };
    if let Err(message) = drawn {
        let _ = std::fs::remove_file(&tmp);
        return Err(ReportError::Plot { file: png, message });
    }
    std::fs::rename(&tmp, &png).map_err(|e| ReportError::io(&png, e))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(&root, fig).and_then(|()| root.present().map_err(|e| e.to_string())).map_err(|message| ReportError::Plot { file: svg_path.clone(), message })?;
    }
    write_atomic(&svg_path, svg.as_bytes())?;
    Ok(Rendered { png, svg_path, svg })
}

/// Registers the shipped font as plotters' "sans-serif" (once per process).
fn ensure_font() -> Result<(), ReportError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(ReportError::Plot { file: PathBuf::from("assets/DejaVuSans.ttf"), message: "the shipped font does not parse".into() })
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let body = root.titled(&fig.title, ("sans-serif", 22)).map_err(e)?;
    let (x0, x1) = x_range(fig);
    for (area, panel) in body.split_evenly(fig.grid).iter().zip(&fig.panels) {
        let (y0, y1) = y_range(panel);
        let mut chart = ChartBuilder::on(area)
            .margin_left(8)
            .margin_right(18)
            .margin_top(8)
            .margin_bottom(4)
            .x_label_area_size(42)
            .y_label_area_size(78)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(fig.x_label.as_str())
            .y_desc(panel.y_label.as_str())
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(247, 247, 247))
            .bold_line_style(RGBColor(210, 210, 210))
            .y_label_formatter(&|v| tick_label(*v))
            .draw()
            .map_err(e)?;
        for s in &panel.series {
            let style = ShapeStyle { color: PALETTE[s.color % PALETTE.len()].to_rgba(), filled: false, stroke_width: 2 };
            let mut labelled = s.label.is_empty();
            for seg in segments(s) {
                let anno = match s.stroke {
                    Stroke::Solid => chart.draw_series(LineSeries::new(seg, style)).map_err(e)?,
                    Stroke::Dashed => chart.draw_series(DashedLineSeries::new(seg, 8, 5, style)).map_err(e)?,
                };
                if !labelled {
                    labelled = true;
                    anno.label(s.label.as_str());
                    match s.stroke {
                        Stroke::Solid => anno.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 26, y)], style)),
                        Stroke::Dashed => anno.legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 26, y)], 7, 4, style)),
                    };
                }
            }
        }
        if panel.series.iter().filter(|s| !s.label.is_empty()).count() > 1 {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(170, 170, 170))
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(e)?;
        }
    }
    Ok(())
}

/// Tick text: short, and without the float noise of `{}` (1e-3 → "0.001").
fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".into()
        } else {
            s.into()
        }
    }
}

/// The runs of finite points of a series (a gap at each non-finite value).
fn segments(s: &Series) -> Vec<Vec<(f64, f64)>> {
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

fn x_range(fig: &Figure) -> (f64, f64) {
    let ts = fig.panels.iter().flat_map(|p| p.series.iter()).flat_map(|s| s.t.iter().copied());
    padded(ts, 0.0)
}

fn y_range(panel: &Panel) -> (f64, f64) {
    padded(panel.series.iter().flat_map(|s| s.y.iter().copied()), 0.06)
}

/// [min, max] of the finite values, widened by `pad` of the span (and to a
/// non-empty interval when all values are equal).
fn padded(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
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
    fn ranges_are_never_empty() {
        assert_eq!(padded([2.0, 2.0].into_iter(), 0.1), (1.8, 2.2));
        assert_eq!(padded([f64::NAN].into_iter(), 0.1), (-1.0, 1.0));
        assert_eq!(tick_label(0.0015), "0.0015");
        assert_eq!(tick_label(-0.0), "0");
    }
}
