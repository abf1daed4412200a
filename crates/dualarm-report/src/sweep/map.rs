//! The robustness map of a sweep: when two or more keys vary, tables over
//! the first two (a grid key by its values, a random key in [`RANDOM_BINS`]
//! equal bins of its range), aggregated over the other keys: the largest
//! error in each cell (a heat map on a log scale), and how many runs were
//! held, dropped or failed there.

use std::fmt::Write as _;

use super::data::SweepData;
use crate::format::{esc, sci};

/// Bins of a random key's range on a map axis.
pub const RANDOM_BINS: usize = 8;

/// One axis of the map: its key, its labels and each row's bin.
pub struct MapAxis {
    /// The key.
    pub key: String,
    /// The label of each bin.
    pub labels: Vec<String>,
    /// The bin of each row of the sweep (None: outside, e.g. a value not in the grid).
    pub bin_of_row: Vec<Option<usize>>,
}

/// The map axis of varied key `k` (grid keys first, then random keys).
pub fn axis(d: &SweepData, k: usize) -> MapAxis {
    let key = d.keys[k].clone();
    if k < d.grid.len() {
        let labels = d.grid[k].values.clone();
        let bin_of_row = d.rows.iter().map(|r| labels.iter().position(|v| *v == r.values[k])).collect();
        return MapAxis { key, labels, bin_of_row };
    }
    let r = &d.random[k - d.grid.len()];
    let w = (r.high - r.low) / RANDOM_BINS as f64;
    let labels = (0..RANDOM_BINS).map(|b| format!("[{}, {})", edge(r.low + b as f64 * w), edge(r.low + (b + 1) as f64 * w))).collect();
    let bin_of_row = d
        .rows
        .iter()
        .map(|row| row.values[k].parse::<f64>().ok().filter(|v| v.is_finite()).map(|v| (((v - r.low) / w).floor().max(0.0) as usize).min(RANDOM_BINS - 1)))
        .collect();
    MapAxis { key, labels, bin_of_row }
}

/// A bin edge: up to 4 decimals when of moderate size, else scientific.
fn edge(v: f64) -> String {
    if v == 0.0 || (1e-3..1e4).contains(&v.abs()) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        sci(v)
    }
}

/// The runs of each map cell, `[row bin][column bin]`.
pub fn cells(d: &SweepData, a: &MapAxis, b: &MapAxis) -> Vec<Vec<Vec<usize>>> {
    let mut out = vec![vec![Vec::new(); b.labels.len()]; a.labels.len()];
    for i in 0..d.rows.len() {
        if let (Some(p), Some(q)) = (a.bin_of_row[i], b.bin_of_row[i]) {
            out[p][q].push(i);
        }
    }
    out
}

/// A viridis-like colour for `f` in [0, 1], and whether text on it should be white.
fn ramp(f: f64) -> ((u8, u8, u8), bool) {
    const STOPS: [(f64, f64, f64); 5] = [(68.0, 1.0, 84.0), (59.0, 82.0, 139.0), (33.0, 145.0, 140.0), (94.0, 201.0, 98.0), (253.0, 231.0, 37.0)];
    let f = if f.is_finite() { f.clamp(0.0, 1.0) } else { 0.0 };
    let x = f * 4.0;
    let k = (x.floor() as usize).min(3);
    let t = x - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let c = |p: f64, q: f64| (p + t * (q - p)).round() as u8;
    ((c(a.0, b.0), c(a.1, b.1), c(a.2, b.2)), f < 0.6)
}

/// The map section of the page ("" when fewer than two keys vary).
pub fn section(d: &SweepData) -> String {
    if d.keys.len() < 2 {
        return String::new();
    }
    let (a, b) = (axis(d, 0), axis(d, 1));
    let grid = cells(d, &a, &b);
    let mut s = String::from("<section id=\"map\">\n<h2>Robustness map</h2>\n");
    let others = d.keys[2..].join(", ");
    let _ = writeln!(
        s,
        "<p class=\"note\">Rows: {}; columns: {}{}. A random key is cut into {RANDOM_BINS} equal bins of its range.</p>",
        esc(&a.key),
        esc(&b.key),
        if others.is_empty() { String::new() } else { format!("; each cell holds every value of {}", esc(&others)) }
    );
    for (col, name) in
        [("max_abs_error_x", "largest max |e_x| [m]"), ("max_abs_error_y", "largest max |e_y| [m]"), ("max_abs_error_theta", "largest max |e_θ| [rad]")]
    {
        let m = SweepData::metric_index(col).unwrap_or(0);
        let worst = |runs: &[usize]| runs.iter().map(|&i| d.rows[i].metrics[m]).filter(|v| v.is_finite()).fold(f64::NAN, f64::max);
        let values: Vec<f64> = grid.iter().flatten().map(|c| worst(c)).filter(|v| v.is_finite() && *v > 0.0).collect();
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min).log10();
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max).log10();
        let _ = writeln!(
            s,
            "<table class=\"map\" data-metric=\"{col}\">\n<caption>{} (colour: log scale from {} to {})</caption>",
            esc(name),
            sci(10f64.powf(lo)),
            sci(10f64.powf(hi))
        );
        s.push_str(&header_row(&a, &b));
        for (p, row) in grid.iter().enumerate() {
            let _ = write!(s, "<tr><th>{}</th>", esc(&a.labels[p]));
            for c in row {
                let v = worst(c);
                if v.is_finite() && v > 0.0 {
                    let f = if hi > lo { (v.log10() - lo) / (hi - lo) } else { 0.5 };
                    let ((r, g, bl), white) = ramp(f);
                    let fg = if white { "#fff" } else { "#000" };
                    let _ = write!(s, "<td style=\"background:rgb({r},{g},{bl});color:{fg}\">{}<br><small>{} runs</small></td>", sci(v), c.len());
                } else {
                    let _ = write!(s, "<td>—<br><small>{} runs</small></td>", c.len());
                }
            }
            s.push_str("</tr>\n");
        }
        s.push_str("</table>\n");
    }
    let _ = writeln!(
        s,
        "<table class=\"map\" data-metric=\"status\">\n<caption>held / dropped / failed runs (colour: the share not held, green 0 to red 1)</caption>"
    );
    s.push_str(&header_row(&a, &b));
    for (p, row) in grid.iter().enumerate() {
        let _ = write!(s, "<tr><th>{}</th>", esc(&a.labels[p]));
        for c in row {
            let n = |st: &str| c.iter().filter(|&&i| d.rows[i].status == st).count();
            let (ok, dropped) = (n("ok"), n("dropped"));
            let failed = c.len() - ok - dropped;
            let bad = if c.is_empty() { 0.0 } else { (dropped + failed) as f64 / c.len() as f64 };
            let (r, g) = ((60.0 + 180.0 * bad).round() as u8, (170.0 - 120.0 * bad).round() as u8);
            let _ = write!(s, "<td style=\"background:rgb({r},{g},70);color:#fff\">{ok} / {dropped} / {failed}</td>");
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n</section>\n");
    s
}

fn header_row(a: &MapAxis, b: &MapAxis) -> String {
    let mut s = format!("<tr><th>{} \\ {}</th>", esc(&a.key), esc(&b.key));
    for l in &b.labels {
        let _ = write!(s, "<th>{}</th>", esc(l));
    }
    s.push_str("</tr>\n");
    s
}
