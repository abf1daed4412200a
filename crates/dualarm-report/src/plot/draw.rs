//! Draws a figure's [`FigureLayout`] with plotters: the title, each panel's
//! mesh with the layout's ticks, its series (lines, dashes, points, bars),
//! the vertical marks, and the legends where the layout put them.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, PathElement};
use plotters::prelude::*;

use super::layout::{Entry, FigureLayout, Legend, PanelLayout, LEGEND_FONT, LEGEND_SAMPLE};
use super::ticks::label;
use super::{segments, Figure, Marker, Series, Stroke, PALETTE};

/// Solid lines are wide and dashed ones narrow, drawn after them: a desired
/// curve stays visible on top of an actual one that follows it closely.
const SOLID_WIDTH: u32 = 3;
const DASHED_WIDTH: u32 = 1;
/// Marker size (radius), px.
const MARKER_SIZE: i32 = 3;

fn color(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

fn style(s: Stroke, c: usize) -> ShapeStyle {
    let width = if matches!(s, Stroke::Dashed) { DASHED_WIDTH + 1 } else { SOLID_WIDTH };
    ShapeStyle { color: color(c).to_rgba(), filled: false, stroke_width: width }
}

/// Draws `fig` on `root` at the places of `l`.
pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure, l: &FigureLayout) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let title = ("sans-serif", 22)
        .into_font()
        .color(&BLACK)
        .pos(plotters::style::text_anchor::Pos::new(plotters::style::text_anchor::HPos::Center, plotters::style::text_anchor::VPos::Center));
    root.draw_text(&fig.title, &title, (l.width as i32 / 2, super::layout::TITLE_HEIGHT / 2)).map_err(e)?;
    if let Some(legend) = &l.legend {
        draw_legend(root, legend)?;
    }
    for (p, pl) in fig.panels.iter().zip(&l.panels) {
        draw_panel(root, fig, p, pl)?;
        if let Some(legend) = &pl.legend {
            draw_legend(root, legend)?;
        }
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure, p: &super::Panel, pl: &PanelLayout) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (m_l, m_r, m_t, m_b) = super::layout::MARGIN;
    let chart_x1 = pl.plot.x1 + m_r;
    let area = root.clone().shrink((pl.cell.x0, pl.cell.y0), ((chart_x1 - pl.cell.x0) as u32, (pl.cell.y1 - pl.cell.y0) as u32));
    let xt = pl.x.ticks.clone();
    let yt = pl.y.ticks.clone();
    let mut chart = ChartBuilder::on(&area)
        .margin_left(m_l as u32)
        .margin_right(m_r as u32)
        .margin_top(m_t as u32)
        .margin_bottom(m_b as u32)
        .x_label_area_size(super::layout::X_LABEL_AREA as u32)
        .y_label_area_size(super::layout::Y_LABEL_AREA as u32)
        .build_cartesian_2d(Ticked { lo: pl.x.lo, hi: pl.x.hi, ticks: xt.values.clone() }, Ticked { lo: pl.y.lo, hi: pl.y.hi, ticks: yt.values.clone() })
        .map_err(e)?;
    // the layout is what the tests check: plotters must put the plot area there
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    if (xr.start, xr.end, yr.start, yr.end) != (pl.plot.x0, pl.plot.x1, pl.plot.y0, pl.plot.y1) {
        return Err(format!("plot area {xr:?} × {yr:?} differs from the layout's {:?}", pl.plot));
    }
    let x_fmt = move |v: &f64| label(*v, xt.exponent, xt.decimals);
    let y_fmt = move |v: &f64| label(*v, yt.exponent, yt.decimals);
    chart
        .configure_mesh()
        .x_desc(pl.x.name.as_str())
        .y_desc(pl.y.name.as_str())
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(225, 225, 225))
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()
        .map_err(e)?;
    // solid lines first, then points and bars, dashed lines last (on top)
    let order = |s: &Series| match s.stroke {
        Stroke::Bars(_) => 0,
        Stroke::Solid => 1,
        Stroke::Points(_) => 2,
        Stroke::Dashed => 3,
    };
    let mut series: Vec<&Series> = p.series.iter().collect();
    series.sort_by_key(|s| order(s));
    for s in series {
        let st = style(s.stroke, s.color);
        match s.stroke {
            Stroke::Solid => {
                for seg in segments(s) {
                    chart.draw_series(LineSeries::new(seg, st)).map_err(e)?;
                }
            }
            Stroke::Dashed => {
                for seg in segments(s) {
                    chart.draw_series(DashedLineSeries::new(seg, 7, 4, st)).map_err(e)?;
                }
            }
            Stroke::Points(m) => {
                let pts: Vec<(f64, f64)> = segments(s).into_iter().flatten().collect();
                let c = color(s.color);
                let r = MARKER_SIZE;
                let line = ShapeStyle { color: c.to_rgba(), filled: false, stroke_width: 2 };
                match m {
                    Marker::Circle => chart.draw_series(pts.into_iter().map(|pt| Circle::new(pt, r, c.filled()))).map(drop),
                    Marker::Ring => chart.draw_series(pts.into_iter().map(|pt| Circle::new(pt, r + 1, ShapeStyle { stroke_width: 1, ..line }))).map(drop),
                    Marker::Square => {
                        chart.draw_series(pts.into_iter().map(|pt| EmptyElement::at(pt) + Rectangle::new([(-r, -r), (r, r)], c.filled()))).map(drop)
                    }
                    Marker::Triangle => chart.draw_series(pts.into_iter().map(|pt| TriangleMarker::new(pt, r + 1, c.filled()))).map(drop),
                    Marker::Cross => chart.draw_series(pts.into_iter().map(|pt| Cross::new(pt, r + 1, line))).map(drop),
                }
                .map_err(e)?;
            }
            Stroke::Bars(w) => {
                let c = color(s.color);
                let bars: Vec<(f64, f64)> = segments(s).into_iter().flatten().collect();
                chart.draw_series(bars.into_iter().map(|(x, y)| Rectangle::new([(x - w / 2.0, 0.0), (x + w / 2.0, y)], c.mix(0.55).filled()))).map_err(e)?;
            }
        }
    }
    for m in &fig.marks {
        if m.x >= pl.x.lo && m.x <= pl.x.hi {
            let st = ShapeStyle { color: color(m.color).to_rgba(), filled: false, stroke_width: 2 };
            chart.draw_series(DashedLineSeries::new(vec![(m.x, pl.y.lo), (m.x, pl.y.hi)], 5, 4, st)).map_err(e)?;
        }
    }
    Ok(())
}

/// A linear axis whose ticks are the layout's (plotters draws its mesh and labels there).
struct Ticked {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;
    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        RangedCoordf64::from(self.lo..self.hi).map(v, limit)
    }
    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }
    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

fn draw_legend<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, legend: &Legend) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let r = legend.rect;
    root.draw(&Rectangle::new([(r.x0, r.y0), (r.x1 - 1, r.y1 - 1)], ShapeStyle { color: RGBColor(190, 190, 190).to_rgba(), filled: false, stroke_width: 1 }))
        .map_err(e)?;
    for en in &legend.entries {
        draw_entry(root, en)?;
    }
    Ok(())
}

fn draw_entry<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, en: &Entry) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (x, y) = en.at;
    let mid = y + 8;
    let st = style(en.stroke, en.color);
    match en.stroke {
        Stroke::Solid => root.draw(&PathElement::new(vec![(x, mid), (x + LEGEND_SAMPLE, mid)], st)).map_err(e)?,
        Stroke::Dashed => root.draw(&DashedPathElement::new(vec![(x, mid), (x + LEGEND_SAMPLE, mid)], 6, 3, st)).map_err(e)?,
        Stroke::Points(m) => {
            let c = color(en.color);
            let s = MARKER_SIZE;
            let cx = x + LEGEND_SAMPLE / 2;
            match m {
                Marker::Circle => root.draw(&Circle::new((cx, mid), s, c.filled())).map_err(e)?,
                Marker::Ring => root.draw(&Circle::new((cx, mid), s + 1, ShapeStyle { color: c.to_rgba(), filled: false, stroke_width: 1 })).map_err(e)?,
                Marker::Square => root.draw(&Rectangle::new([(cx - s, mid - s), (cx + s, mid + s)], c.filled())).map_err(e)?,
                Marker::Triangle => root.draw(&TriangleMarker::new((cx, mid), s + 1, c.filled())).map_err(e)?,
                Marker::Cross => root.draw(&Cross::new((cx, mid), s + 1, ShapeStyle { color: c.to_rgba(), filled: false, stroke_width: 2 })).map_err(e)?,
            }
        }
        Stroke::Bars(_) => root.draw(&Rectangle::new([(x + 4, mid - 6), (x + LEGEND_SAMPLE - 4, mid + 6)], color(en.color).mix(0.55).filled())).map_err(e)?,
    }
    root.draw_text(&en.label, &("sans-serif", LEGEND_FONT).into_font().color(&BLACK), (x + LEGEND_SAMPLE + 8, y + 1)).map_err(e)?;
    Ok(())
}
