//! Where each part of a figure goes, in pixels: the title, the panels, each
//! panel's plot area and axes, and the legends — always outside every plot
//! area (a strip right of each panel, or one band under the title when every
//! panel has the same entries), so a legend never covers data. [`super::draw`]
//! draws exactly this layout and checks plotters agrees with it.

use plotters::style::IntoFont;

use super::ticks::{ticks, Ticks};
use super::{padded, Figure, Panel, Stroke, PANEL_HEIGHT, WIDTH};

/// Height of the title band, px.
pub const TITLE_HEIGHT: i32 = 40;
/// Space for the tick labels and name under a plot area, px.
pub const X_LABEL_AREA: i32 = 42;
/// Space for the tick labels and name left of a plot area, px.
pub const Y_LABEL_AREA: i32 = 78;
/// Margins of a plot area inside its cell (left, right, top, bottom), px.
pub const MARGIN: (i32, i32, i32, i32) = (8, 14, 10, 4);
/// Legend text size, px.
pub const LEGEND_FONT: f64 = 13.0;
/// Height of one legend entry, px.
pub const LEGEND_ROW: i32 = 19;
/// Length of the line sample before a legend text, px.
pub const LEGEND_SAMPLE: i32 = 28;
/// Ticks aimed at per axis.
const TICKS_X: usize = 8;
const TICKS_Y: usize = 5;

/// A pixel rectangle: `x0 <= x < x1`, `y0 <= y < y1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// Left.
    pub x0: i32,
    /// Top.
    pub y0: i32,
    /// Right (exclusive).
    pub x1: i32,
    /// Bottom (exclusive).
    pub y1: i32,
}

// the geometry queries are the tests' (the drawing needs only the rectangles)
#[cfg_attr(not(test), allow(dead_code))]
impl Rect {
    /// Whether the point lies inside.
    pub fn contains(&self, (x, y): (i32, i32)) -> bool {
        (self.x0..self.x1).contains(&x) && (self.y0..self.y1).contains(&y)
    }
    /// Whether two rectangles share a pixel.
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

/// One legend entry: what its sample looks like and its text.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The text.
    pub label: String,
    /// Palette index.
    pub color: usize,
    /// The sample's look (a mark is drawn as a dashed line).
    pub stroke: Stroke,
    /// Top-left corner of the entry, px.
    pub at: (i32, i32),
}

/// A legend: its frame and entries.
#[derive(Debug, Clone, PartialEq)]
pub struct Legend {
    /// The frame.
    pub rect: Rect,
    /// The entries, placed.
    pub entries: Vec<Entry>,
}

/// One axis: its data range and ticks.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Lower end of the range (data units).
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// The ticks.
    pub ticks: Ticks,
    /// The axis name, with the shared power of ten.
    pub name: String,
}

/// A panel placed.
#[derive(Debug, Clone, PartialEq)]
pub struct PanelLayout {
    /// The panel's cell (plot area, axes and its own legend).
    pub cell: Rect,
    /// Where data is drawn.
    pub plot: Rect,
    /// The abscissa.
    pub x: Axis,
    /// The ordinate.
    pub y: Axis,
    /// This panel's own legend, right of its axes.
    pub legend: Option<Legend>,
}

#[cfg_attr(not(test), allow(dead_code))]
impl PanelLayout {
    /// The pixel of a data point, as plotters maps it (clamped to the plot area).
    pub fn px(&self, x: f64, y: f64) -> (i32, i32) {
        let map = |v: f64, lo: f64, hi: f64, p0: i32, p1: i32| -> i32 {
            let f = (v - lo) / (hi - lo);
            (p0 + ((p1 - p0) as f64 * f + 1e-3).floor() as i32).clamp(p0.min(p1), p0.max(p1))
        };
        (map(x, self.x.lo, self.x.hi, self.plot.x0, self.plot.x1 - 1), map(y, self.y.lo, self.y.hi, self.plot.y1 - 1, self.plot.y0))
    }
}

/// A figure placed.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureLayout {
    /// Pixel width.
    pub width: u32,
    /// Pixel height.
    pub height: u32,
    /// The legend shared by every panel, under the title.
    pub legend: Option<Legend>,
    /// The panels, in the figure's order.
    pub panels: Vec<PanelLayout>,
}

/// Width of `text` in the legend font, px (the shipped font's metrics; an estimate without it).
pub fn text_width(text: &str) -> i32 {
    let _ = super::ensure_font();
    ("sans-serif", LEGEND_FONT).into_font().box_size(text).map(|(w, _)| w as i32).unwrap_or(8 * text.chars().count() as i32)
}

/// The legend entries of a panel: its labelled series when there are two or
/// more, then the figure's marks.
fn entries(fig: &Figure, p: &Panel) -> Vec<Entry> {
    let labelled: Vec<Entry> = p
        .series
        .iter()
        .filter(|s| !s.label.is_empty() && !s.y.is_empty())
        .map(|s| Entry { label: s.label.clone(), color: s.color, stroke: s.stroke, at: (0, 0) })
        .collect();
    let mut out = if labelled.len() >= 2 { labelled } else { Vec::new() };
    out.extend(fig.marks.iter().map(|m| Entry { label: m.label.clone(), color: m.color, stroke: Stroke::Dashed, at: (0, 0) }));
    out
}

fn entry_width(e: &Entry) -> i32 {
    LEGEND_SAMPLE + 8 + text_width(&e.label)
}

fn axis_range(p: &Panel, x: bool) -> (f64, f64) {
    let vals = p.series.iter().flat_map(|s| if x { s.t.iter() } else { s.y.iter() }).copied();
    let discrete = p.series.iter().any(|s| matches!(s.stroke, Stroke::Points(_) | Stroke::Bars(_)));
    if x {
        let mut vals: Vec<f64> = vals.collect();
        // bars extend half a width each side of their centre
        for s in &p.series {
            if let Stroke::Bars(w) = s.stroke {
                vals.extend(s.t.iter().flat_map(|t| [t - w / 2.0, t + w / 2.0]));
            }
        }
        padded(vals.into_iter(), if discrete { 0.04 } else { 0.0 })
    } else {
        let bars = p.series.iter().any(|s| matches!(s.stroke, Stroke::Bars(_)));
        let (lo, hi) = padded(vals.chain(bars.then_some(0.0)), 0.06);
        // bars (counts) stand on 0
        if bars {
            (0.0, hi)
        } else {
            (lo, hi)
        }
    }
}

fn axis(lo: f64, hi: f64, target: usize, name: &str) -> Axis {
    let t = ticks(lo, hi, target);
    let name = super::ticks::with_exponent(name, t.exponent);
    Axis { lo, hi, ticks: t, name }
}

/// Places every part of `fig`.
pub fn layout(fig: &Figure) -> FigureLayout {
    let (rows, cols) = (fig.grid.0.max(1), fig.grid.1.max(1));
    let per_panel: Vec<Vec<Entry>> = fig.panels.iter().map(|p| entries(fig, p)).collect();
    // entries alike when their text, colour and kind of sample agree (bar widths may differ)
    let kind = |s: Stroke| match s {
        Stroke::Bars(_) => Stroke::Bars(0.0),
        other => other,
    };
    let strip = |e: &Vec<Entry>| e.iter().map(|x| (x.label.clone(), x.color, kind(x.stroke))).collect::<Vec<_>>();
    let shared = fig.panels.len() > 1 && !per_panel[0].is_empty() && per_panel.iter().all(|e| strip(e) == strip(&per_panel[0]));
    let width = WIDTH as i32;
    // a shared legend: rows of entries under the title
    let mut legend = None;
    let mut top = TITLE_HEIGHT;
    if shared {
        let (mut x, mut y) = (16, top + 4);
        let mut placed = Vec::new();
        for e in &per_panel[0] {
            let w = entry_width(e) + 22;
            if x + w > width - 16 && x > 16 {
                x = 16;
                y += LEGEND_ROW;
            }
            placed.push(Entry { at: (x, y), ..e.clone() });
            x += w;
        }
        let rect = Rect { x0: 8, y0: top, x1: width - 8, y1: y + LEGEND_ROW + 6 };
        top = rect.y1 + 4;
        legend = Some(Legend { rect, entries: placed });
    }
    // per-panel legends: one strip width for the whole figure, so the time axes align
    let strip_w = if shared { 0 } else { per_panel.iter().flat_map(|e| e.iter().map(entry_width)).max().map_or(0, |w| (w + 20).clamp(90, 320)) };
    let cell_w = width / cols as i32;
    let height = top + PANEL_HEIGHT as i32 * rows as i32;
    let mut panels = Vec::with_capacity(fig.panels.len());
    for (k, p) in fig.panels.iter().enumerate() {
        let (r, c) = ((k / cols) as i32, (k % cols) as i32);
        let cell = Rect { x0: c * cell_w, y0: top + r * PANEL_HEIGHT as i32, x1: (c + 1) * cell_w, y1: top + (r + 1) * PANEL_HEIGHT as i32 };
        let chart_x1 = cell.x1 - strip_w;
        let plot = Rect { x0: cell.x0 + MARGIN.0 + Y_LABEL_AREA, y0: cell.y0 + MARGIN.2, x1: chart_x1 - MARGIN.1, y1: cell.y1 - MARGIN.3 - X_LABEL_AREA };
        let (x0, x1) = axis_range(p, true);
        let (y0, y1) = axis_range(p, false);
        let x_name = p.x_label.clone().unwrap_or_else(|| fig.x_label.clone());
        let own = if shared || per_panel[k].is_empty() {
            None
        } else {
            let mut placed = Vec::new();
            let (x, mut y) = (chart_x1 + 6, plot.y0 + 4);
            for e in &per_panel[k] {
                placed.push(Entry { at: (x, y), ..e.clone() });
                y += LEGEND_ROW;
            }
            Some(Legend { rect: Rect { x0: chart_x1, y0: plot.y0, x1: cell.x1 - 4, y1: y + 6 }, entries: placed })
        };
        panels.push(PanelLayout { cell, plot, x: axis(x0, x1, TICKS_X / cols, &x_name), y: axis(y0, y1, TICKS_Y, &p.y_label), legend: own });
    }
    FigureLayout { width: width as u32, height: height as u32, legend, panels }
}
