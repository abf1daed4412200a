//! Figures of a sweep, drawn by the report's plotting: for each random key a
//! scatter of every run's figures against the key's value (`sweep_<key>`;
//! one colour and marker per grid cell, points never joined: the draws have
//! no order), with dropped and failed runs ringed and crossed; and the
//! histograms of the largest errors and torque per cell (`sweep_histograms`).

use super::data::{Cell, SweepData};
use crate::figures::variant_colors;
use crate::plot::{Figure, Marker, Panel, Series, Stroke, BLACK_INDEX, MARKERS};

/// The panels of a scatter, row by row: (results.csv column, axis name).
pub const SCATTER: [(&str, &str); 8] = [
    ("max_abs_error_x", "max |e_x| [m]"),
    ("final_abs_error_x", "final |e_x| [m]"),
    ("max_abs_error_y", "max |e_y| [m]"),
    ("final_abs_error_y", "final |e_y| [m]"),
    ("max_abs_error_theta", "max |e_θ| [rad]"),
    ("final_abs_error_theta", "final |e_θ| [rad]"),
    ("min_normal_force_f1", "min f1 [N]"),
    ("max_abs_torque", "max |τ| [N m]"),
];

/// The histograms' metrics.
pub const HISTOGRAMS: [(&str, &str); 4] = [
    ("max_abs_error_x", "max |e_x| [m]"),
    ("max_abs_error_y", "max |e_y| [m]"),
    ("max_abs_error_theta", "max |e_θ| [rad]"),
    ("max_abs_torque", "max |τ| [N m]"),
];

/// Bins of a histogram.
pub const BINS: usize = 20;

/// The colour and marker of each cell: its value's colour, markers in cell order.
pub fn cell_styles(cells: &[Cell]) -> Vec<(usize, Marker)> {
    let labels: Vec<&str> = cells.iter().map(|c| c.label.as_str()).collect();
    variant_colors(&labels).into_iter().enumerate().map(|(k, c)| (c, MARKERS[k % MARKERS.len()])).collect()
}

fn metric(name: &str) -> usize {
    SweepData::metric_index(name).unwrap_or(0)
}

/// One scatter per random key.
pub fn scatters(d: &SweepData) -> Vec<Figure> {
    let cells = d.cells();
    let styles = cell_styles(&cells);
    let mut figs = Vec::new();
    for (rk, r) in d.random.iter().enumerate() {
        let kc = d.grid.len() + rk;
        let x_of = |i: usize| d.rows[i].values[kc].parse::<f64>().unwrap_or(f64::NAN);
        let panels = SCATTER
            .iter()
            .map(|(col, name)| {
                let m = metric(col);
                let mut series: Vec<Series> = cells
                    .iter()
                    .zip(&styles)
                    .map(|(c, &(color, marker))| {
                        let (x, y): (Vec<f64>, Vec<f64>) = c.rows.iter().map(|&i| (x_of(i), d.rows[i].metrics[m])).unzip();
                        Series::new(c.label.clone(), &x, &y, color, Stroke::Points(marker))
                    })
                    .collect();
                for (status, marker) in [("dropped", Marker::Ring), ("failed", Marker::Cross)] {
                    let idx: Vec<usize> = (0..d.rows.len()).filter(|&i| d.rows[i].status == status).collect();
                    if !idx.is_empty() {
                        let (x, y): (Vec<f64>, Vec<f64>) = idx.iter().map(|&i| (x_of(i), d.rows[i].metrics[m])).unzip();
                        series.push(Series::new(format!("{status} ({} runs)", idx.len()), &x, &y, BLACK_INDEX, Stroke::Points(marker)));
                    }
                }
                Panel::new(*name, series)
            })
            .collect();
        let counts = status_counts(d);
        figs.push(Figure {
            stem: format!("sweep_{}", dualarm_io::folder::safe_name(&r.key)),
            title: format!("The runs against {}", r.key),
            caption: format!(
                "Every run's figures against its draw of {} (uniform on [{}, {}]); one colour and marker per grid cell, points not joined (the draws have no order). Dropped runs are ringed, failed runs crossed ({} ok, {} dropped, {} failed; a failed run without values is listed in the table of failed runs).",
                r.key, r.low, r.high, counts.0, counts.1, counts.2
            ),
            x_label: r.key.clone(),
            grid: (4, 2),
            panels,
            marks: Vec::new(),
        });
    }
    figs
}

/// (ok, dropped, failed) runs.
pub fn status_counts(d: &SweepData) -> (usize, usize, usize) {
    let n = |s: &str| d.rows.iter().filter(|r| r.status == s).count();
    (n("ok"), n("dropped"), d.rows.len() - n("ok") - n("dropped"))
}

/// The most grid cells that get a column of histograms each; beyond, the
/// cells share the bins of one panel per metric, side by side.
pub const HISTOGRAM_COLUMNS: usize = 4;

/// The bars of `values` in [`BINS`] bins over [lo, hi], each `share` of a bin wide at slot `slot`.
fn bars(label: &str, values: &[f64], (lo, hi): (f64, f64), color: usize, (slot, slots): (usize, usize)) -> Series {
    let width = if hi > lo { (hi - lo) / BINS as f64 } else { lo.abs().max(1e-12) * 0.1 };
    let mut counts = vec![0.0; BINS];
    for v in values.iter().filter(|v| v.is_finite()) {
        counts[(((v - lo) / width).max(0.0) as usize).min(BINS - 1)] += 1.0;
    }
    let sub = width / slots as f64;
    let x: Vec<f64> = (0..BINS).map(|b| lo + b as f64 * width + (slot as f64 + 0.5) * sub).collect();
    Series::new(label, &x, &counts, color, Stroke::Bars(sub * 0.9))
}

fn range(values: &[f64]) -> (f64, f64) {
    let finite = values.iter().copied().filter(|v| v.is_finite());
    finite.clone().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
}

/// Histograms of the largest errors and torque: one row per metric, one
/// column per grid cell with its own bins (up to [`HISTOGRAM_COLUMNS`] cells;
/// more share one panel per metric, bars side by side).
pub fn histograms(d: &SweepData) -> Figure {
    let cells = d.cells();
    let styles = cell_styles(&cells);
    let per_cell = cells.len() <= HISTOGRAM_COLUMNS;
    let mut panels = Vec::new();
    for (col, name) in HISTOGRAMS {
        let m = metric(col);
        let of = |c: &Cell| -> Vec<f64> { c.rows.iter().map(|&i| d.rows[i].metrics[m]).collect() };
        if per_cell {
            for (c, &(color, _)) in cells.iter().zip(&styles) {
                let v = of(c);
                panels.push(Panel {
                    y_label: "runs".into(),
                    x_label: Some(format!("{}: {name}", c.label)),
                    series: vec![bars(&c.label, &v, range(&v), color, (0, 1))],
                });
            }
        } else {
            let all: Vec<f64> = d.rows.iter().map(|r| r.metrics[m]).collect();
            let r = range(&all);
            let series = cells.iter().zip(&styles).enumerate().map(|(k, (c, &(color, _)))| bars(&c.label, &of(c), r, color, (k, cells.len()))).collect();
            panels.push(Panel { y_label: "runs".into(), x_label: Some(name.to_string()), series });
        }
    }
    let cols = if per_cell { cells.len() } else { 2 };
    let rows = panels.len().div_ceil(cols);
    Figure {
        stem: "sweep_histograms".into(),
        title: "Distributions of the largest errors and torque".into(),
        caption: format!(
            "How many runs reach each value ({BINS} bins{}). Runs without a value (failed before they started) are not counted here.",
            if per_cell { " over each grid cell's own range: one column per cell" } else { " over the range of all runs; bars of the cells side by side" }
        ),
        x_label: String::new(),
        grid: (rows, cols),
        panels,
        marks: Vec::new(),
    }
}
