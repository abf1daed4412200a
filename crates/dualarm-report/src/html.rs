//! The report page: one self-contained HTML file (inline style, SVG figures,
//! animation data and script; nothing is fetched) for a run or a comparison.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use crate::animation::{arrow_scale, run_animation, script_json, MAX_FRAMES};
use crate::data::{drop_time, RunData};
pub use crate::format::{esc, num, sci};
use crate::plot::{Figure, Rendered};

const CSS: &str = include_str!("report.css");
const SCRIPT: &str = include_str!("animation.js");
/// Captures script errors and `console.error` before anything else runs, for the page's self-test.
const CAPTURE: &str = "window.__reportErrors=[];window.addEventListener('error',function(e){window.__reportErrors.push(String(e.message||e))});\
(function(){var c=console.error;console.error=function(){window.__reportErrors.push(Array.prototype.join.call(arguments,' '));return c.apply(console,arguments)}})();";

/// The paper's largest tracking errors (Figs. 4–6): x 5 mm, y 0.6 mm, θ 0.015 rad.
use dualarm_io::run_folder::PAPER_MAX_ABS_ERROR as PAPER_MAX_ERROR;

/// Whether a run is the paper's experiment ([`dualarm_io::run_folder::is_paper_scenario`]).
pub fn is_paper_scenario(run: &RunData) -> bool {
    dualarm_io::run_folder::is_paper_scenario(&run.scenario)
}

/// A ratio to the paper's value within this fraction above it is "close", not red.
pub const CLOSE_TO_PAPER: f64 = 0.10;

/// The verdict cell of a largest error against the paper's.
fn verdict(v: f64, paper: f64) -> String {
    if !v.is_finite() {
        "<td class=\"bad\">no finite value</td>".to_string()
    } else if v <= paper {
        format!("<td class=\"good\">within ({:.0} % of the paper's)</td>", 100.0 * v / paper)
    } else if v <= paper * (1.0 + CLOSE_TO_PAPER) {
        format!("<td class=\"close\">close: {:.2}× the paper's (within 10 %)</td>", v / paper)
    } else {
        format!("<td class=\"bad\">{:.2}× the paper's</td>", v / paper)
    }
}

pub(crate) fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n<script>{CAPTURE}</script>\n<style>\n{CSS}</style>\n</head>\n<body>\n",
        esc(title)
    )
}

fn tail(animation: &Value) -> String {
    format!(
        "<pre id=\"selftest-result\" hidden></pre>\n<script type=\"application/json\" id=\"run-data\">{}</script>\n<script>\n{SCRIPT}</script>\n</body>\n</html>\n",
        script_json(animation)
    )
}

fn animation_section(select: bool) -> String {
    let mut s = String::from("<section id=\"animation\">\n<h2>Animation</h2>\n");
    s.push_str(
        "<p class=\"note\">Drawn from the run's recorded joint angles and object pose. The desired pose z_d is the dashed ghost; \
         arrows are the forces the contacts apply to the object: <span class=\"k-normal\">normal f_i</span> along the face normal \
         (into the object when it presses) and <span class=\"k-tangent\">tangential λ_i</span> along the face.</p>\n",
    );
    s.push_str("<canvas id=\"scene\" width=\"960\" height=\"600\"></canvas>\n<div class=\"controls\">\n<button id=\"play\" type=\"button\">Play</button>\n");
    s.push_str("<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" aria-label=\"time\">\n<span id=\"time\">t = 0.000 s</span>\n");
    s.push_str("<label>speed <select id=\"speed\"><option value=\"0.25\">0.25×</option><option value=\"0.5\">0.5×</option><option value=\"1\" selected>1×</option><option value=\"2\">2×</option></select></label>\n");
    if select {
        s.push_str("<label>variant <select id=\"variant\"></select></label>\n");
    }
    s.push_str("</div>\n</section>\n");
    s
}

/// Why the time plots show a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowNote {
    /// The user asked for it (`--window`).
    Asked,
    /// The object was dropped early: the window around the drop ([`crate::drop_window`]).
    Drop,
}

pub(crate) fn figures_section(figs: &[Figure], rendered: &[Rendered], window: Option<(f64, f64)>, note: WindowNote) -> String {
    let mut s = String::from("<section id=\"figures\">\n<h2>Figures</h2>\n");
    match (window, note) {
        (Some((t0, t1)), WindowNote::Asked) => {
            let _ = writeln!(
                s,
                "<p class=\"note\">The time plots show the window {t0} s ≤ t ≤ {t1} s (<code>--window {t0},{t1}</code>); the tables above cover the whole run.</p>"
            );
        }
        (Some((t0, t1)), WindowNote::Drop) => {
            let _ = writeln!(
                s,
                "<p class=\"note\">The object was dropped early: the time plots show {t0} s ≤ t ≤ {t1} s, the time it was held and a little after the drop (<code>dualarm report DIR --window T0,T1</code> shows any other part of the run); the tables above cover the whole run.</p>"
            );
        }
        (None, _) => {}
    }
    for (fig, r) in figs.iter().zip(rendered) {
        let png = file_name(&r.png);
        let svg = file_name(&r.svg_path);
        let _ = write!(
            s,
            "<figure id=\"fig-{}\">\n{}\n<figcaption>{} <span class=\"files\">(<a href=\"{}\">PNG</a>, <a href=\"{}\">SVG</a>)</span></figcaption>\n</figure>\n",
            esc(&fig.stem),
            r.svg,
            esc(&fig.caption),
            esc(&png),
            esc(&svg)
        );
    }
    s.push_str("</section>\n");
    s
}

fn file_name(p: &Path) -> String {
    p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// What the run was: scenario name, controller, plant and model error.
fn describe(run: &RunData) -> String {
    let sc = &run.scenario;
    // summary.json names a controller of one's own (dualarm_io::run_folder::RunWriter::with_controller_name)
    let kind = run
        .summary
        .get("controller")
        .and_then(|c| c.get("kind"))
        .and_then(|k| k.as_str().map(String::from))
        .or_else(|| serde_json::to_value(sc.controller.kind).ok().and_then(|v| v.as_str().map(String::from)))
        .unwrap_or_default();
    let plant = serde_json::to_value(sc.plant.kind).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default();
    format!(
        "scenario <b>{}</b> · controller <b>{}</b> · plant <b>{}</b> · model deviation {:.0} % · dt = {} s · {} samples, t = {} … {} s",
        esc(&sc.name),
        esc(&kind),
        esc(&plant),
        100.0 * sc.model.deviation,
        sc.sim.dt.map_or_else(|| "auto".to_string(), |d| d.to_string()),
        run.len(),
        num(run.t()[0], 3),
        num(run.t()[run.len() - 1], 3)
    )
}

fn status_line(run: &RunData) -> String {
    let status = run.summary_str("status").unwrap_or_else(|| "unknown (no summary.json)".into());
    let mut s = format!("<p class=\"status\">status: <b>{}</b>", esc(&status));
    if let Some(err) = run.summary_str("error") {
        let _ = write!(s, " — {}", esc(&err));
    }
    if let Some(w) = run.summary_f64("wall_time_s") {
        let _ = write!(s, " · wall time {} s", num(w, 3));
    }
    s.push_str("</p>\n");
    s
}

/// The value of a figure in `summary.json` (its dotted place, `[i]` for an
/// array entry), NaN when absent or null.
pub fn summary_figure(summary: &Value, place: &str) -> f64 {
    let mut v = summary;
    for part in place.split('.') {
        let (key, index) = match part.split_once('[') {
            Some((k, i)) => (k, i.trim_end_matches(']').parse::<usize>().ok()),
            None => (part, None),
        };
        let Some(next) = v.get(key) else { return f64::NAN };
        v = match index {
            Some(i) => match next.get(i) {
                Some(x) => x,
                None => return f64::NAN,
            },
            None => next,
        };
    }
    v.as_f64().unwrap_or(f64::NAN)
}

/// The summary against the paper's numbers: the rows the command line
/// prints ([`dualarm_io::run_folder::table::rows`]), their values from
/// summary.json, and against the paper only on the paper's scenario.
fn summary_table(run: &RunData) -> String {
    use dualarm_io::run_folder::table::{has_squeeze, rows, value_text, Paper};
    let paper_scenario = is_paper_scenario(run);
    let paper_head = if paper_scenario { "paper (reference scenario)" } else { "paper" };
    let mut s =
        format!("<table class=\"summary\">\n<thead><tr><th>quantity</th><th>unit</th><th>this run</th><th>{paper_head}</th><th></th></tr></thead>\n<tbody>\n");
    let fig = |place: &str| summary_figure(&run.summary, place);
    // the friction rows for a plant with a friction law (its ratios may be infinite: null in summary.json)
    let friction = run.scenario.plant.kind == dualarm::scenario::PlantKind::Friction;
    let squeeze = has_squeeze(fig("squeeze.internal_force_error_rms"));
    let dropped = drop_time(run);
    for r in rows(friction, squeeze) {
        let v = fig(r.figure.json);
        let unit = if r.figure.name == "dropped_at" { "" } else { r.figure.unit };
        let (paper, cell) = match r.paper {
            Paper::Value(p) if paper_scenario => (sci(p), verdict(v, p)),
            Paper::Value(_) => ("—".to_string(), "<td class=\"note\">not compared: another scenario</td>".to_string()),
            Paper::Text(t) if paper_scenario => (t.to_string(), "<td></td>".to_string()),
            _ => ("—".to_string(), "<td></td>".to_string()),
        };
        let text = if r.figure.name == "dropped_at" { value_text(&r, v) } else { sci(v) };
        let _ = writeln!(s, "<tr><td>{}</td><td>{unit}</td><td>{}</td><td>{}</td>{cell}</tr>", esc(r.html_label), esc(&text), esc(&paper));
    }
    s.push_str("</tbody>\n</table>\n");
    if let Some(t) = dropped {
        let _ = writeln!(s, "<p class=\"note\">The object was dropped at t = {t} s: the largest errors and the smallest forces are those while it was held (after the drop the error is its free fall), as in summary.json.</p>");
    }
    s.push_str(&summary_details(&run.summary));
    s
}

/// Every scalar of `summary.json`, flattened (`max_abs_error.x`).
fn summary_details(v: &Value) -> String {
    let mut rows = Vec::new();
    flatten("", v, &mut rows);
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from("<details><summary>all fields of summary.json</summary>\n<table class=\"fields\">\n");
    for (k, v) in rows {
        let _ = writeln!(s, "<tr><td>{}</td><td>{}</td></tr>", esc(&k), esc(&v));
    }
    s.push_str("</table>\n</details>\n");
    s
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                flatten(&key, x, out);
            }
        }
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                flatten(&format!("{prefix}[{i}]"), x, out);
            }
        }
        Value::Null if prefix.is_empty() => {}
        Value::String(s) => out.push((prefix.into(), s.clone())),
        other => out.push((prefix.into(), other.to_string())),
    }
}

/// The report page of one run.
pub fn run_page(run: &RunData, figs: &[Figure], rendered: &[Rendered], window: Option<(f64, f64)>, note: WindowNote) -> String {
    let name = &run.scenario.name;
    let mut s = head(&format!("dualarm report: {name}"));
    let _ = write!(s, "<header>\n<h1>dualarm run: {}</h1>\n<p>{}</p>\n{}</header>\n", esc(name), describe(run), status_line(run));
    s.push_str("<section id=\"summary\">\n<h2>Summary against the paper</h2>\n");
    s.push_str(&summary_table(run));
    s.push_str("</section>\n");
    s.push_str(&animation_section(false));
    s.push_str(&figures_section(figs, rendered, window, note));
    s.push_str(&tail(&json!({ "runs": [run_animation(name, run, MAX_FRAMES, arrow_scale(&[run]))] })));
    s
}

/// The report page of a comparison: a table of the variants, the overlays, and an animation of each.
pub fn compare_page(
    dir: &Path,
    runs: &[(String, RunData)],
    paths: &[(String, PathBuf)],
    figs: &[Figure],
    rendered: &[Rendered],
    window: Option<(f64, f64)>,
) -> String {
    let mut s = head("dualarm comparison");
    let _ = write!(s, "<header>\n<h1>dualarm comparison: {} variants</h1>\n</header>\n", runs.len());
    let all_paper = runs.iter().all(|(_, r)| is_paper_scenario(r));
    s.push_str("<section id=\"summary\">\n<h2>Variants against the paper</h2>\n<table class=\"summary\">\n<thead><tr><th>variant</th><th>status</th>");
    s.push_str("<th>max |e_x| [m]</th><th>max |e_y| [m]</th><th>max |e_θ| [rad]</th><th>min f1 [N]</th><th>min f2 [N]</th><th>max |τ| [N m]</th><th>report</th></tr></thead>\n<tbody>\n");
    if all_paper {
        let _ = writeln!(
            s,
            "<tr class=\"paper\"><td>paper (reference scenario)</td><td></td><td>{}</td><td>{}</td><td>{}</td><td>—</td><td>—</td><td>—</td><td></td></tr>",
            sci(PAPER_MAX_ERROR[0]),
            sci(PAPER_MAX_ERROR[1]),
            sci(PAPER_MAX_ERROR[2])
        );
    }
    for ((label, run), (_, path)) in runs.iter().zip(paths) {
        let fig = |place: &str| summary_figure(&run.summary, place);
        let page = path.join(crate::REPORT_FILE);
        let report = if page.is_file() {
            format!("<a href=\"{}\">report</a>", esc(&relative_link(dir, &page)))
        } else {
            format!("<a href=\"{}\">folder</a>", esc(&relative_link(dir, path)))
        };
        let err = |k: usize, place: &str| {
            let v = fig(place);
            let class = if !all_paper || !v.is_finite() {
                ""
            } else if v <= PAPER_MAX_ERROR[k] {
                " class=\"good\""
            } else if v <= PAPER_MAX_ERROR[k] * (1.0 + CLOSE_TO_PAPER) {
                " class=\"close\""
            } else {
                " class=\"bad\""
            };
            format!("<td{class}>{}</td>", sci(v))
        };
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td>{}</td>{}{}{}<td>{}</td><td>{}</td><td>{}</td><td>{report}</td></tr>",
            esc(label),
            esc(&run.summary_str("status").unwrap_or_else(|| "unknown".into())),
            err(0, "max_abs_error.x"),
            err(1, "max_abs_error.y"),
            err(2, "max_abs_error.theta"),
            sci(fig("min_normal_force.f1")),
            sci(fig("min_normal_force.f2")),
            sci(fig("max_abs_torque"))
        );
    }
    s.push_str("</tbody>\n</table>\n");
    if all_paper {
        s.push_str("<p class=\"note\">Green: at most the paper's value; amber: within 10 % above it; red: more.</p>\n");
    } else {
        s.push_str("<p class=\"note\">Some variants change the paper's scenario (beyond its controller): they are not compared with the paper's values.</p>\n");
    }
    s.push_str("<p class=\"note\">A variant's own figures and report: <code>dualarm report DIR/&lt;variant&gt;</code>. The errors and minimum forces of a dropped variant are those while held, as in its summary.json.</p>\n</section>\n");
    s.push_str(&animation_section(true));
    s.push_str(&figures_section(figs, rendered, window, WindowNote::Asked));
    let frames = (MAX_FRAMES / runs.len().max(1)).clamp(300, MAX_FRAMES);
    let all: Vec<&RunData> = runs.iter().map(|(_, r)| r).collect();
    let scale = arrow_scale(&all);
    let anim: Vec<Value> = runs.iter().map(|(label, run)| run_animation(label, run, frames, scale)).collect();
    s.push_str(&tail(&json!({ "runs": anim })));
    s
}

/// `target` relative to `dir` when it lies below it, else its full path.
fn relative_link(dir: &Path, target: &Path) -> String {
    match target.strip_prefix(dir) {
        Ok(rel) => rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect::<Vec<_>>().join("/"),
        Err(_) => target.display().to_string(),
    }
}
