//! The sweep's `report.html`, beside results.csv, self-contained like a run's:
//! what was swept, how many runs were held, dropped or failed per grid cell,
//! the statistics of every figure per cell (count, mean with its bootstrap
//! confidence interval, median, 5th and 95th percentiles, the worst run and
//! the command that re-runs it alone), the robustness map when two keys
//! vary, the failed runs, and the figures (scatters over each random key,
//! histograms).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::data::{SweepData, SweepRow};
use super::figures::{histograms, scatters, status_counts};
use super::stats::{stats, BOOTSTRAP_RESAMPLES};
use crate::format::{esc, sci};
use crate::html::{figures_section, head};
use crate::{plot, ReportError, ReportFiles, REPORT_FILE};

const SCRIPT: &str = include_str!("sweep.js");

/// The figures the statistics cover: (results.csv column, name, unit, whether larger is worse).
pub const METRICS: [(&str, &str, &str, bool); 9] = [
    ("max_abs_error_x", "max |e_x|", "m", true),
    ("max_abs_error_y", "max |e_y|", "m", true),
    ("max_abs_error_theta", "max |e_θ|", "rad", true),
    ("final_abs_error_x", "final |e_x|", "m", true),
    ("final_abs_error_y", "final |e_y|", "m", true),
    ("final_abs_error_theta", "final |e_θ|", "rad", true),
    ("min_normal_force_f1", "min f1", "N", false),
    ("min_normal_force_f2", "min f2", "N", false),
    ("max_abs_torque", "max |τ|", "N m", true),
];

/// The values of metric `m` over `rows` (indices into `d.rows`) of runs that
/// ran (held or dropped; a failed run's figures are not its controller's).
pub fn values(d: &SweepData, rows: &[usize], m: usize) -> Vec<(f64, usize)> {
    rows.iter().map(|&i| &d.rows[i]).filter(|r| r.status == "ok" || r.status == "dropped").map(|r| (r.metrics[m], r.run)).collect()
}

/// The command that re-runs run `id` of the sweep in `dir` alone.
pub fn rerun_command(dir: &Path, id: usize) -> String {
    format!("dualarm sweep {} --rerun {id} --out {}", dir.display(), dir.join(format!("rerun-{id}")).display())
}

/// Writes the sweep figures and `report.html` into the sweep folder `dir`.
pub fn write_sweep_report(dir: &Path) -> Result<ReportFiles, ReportError> {
    let d = SweepData::load(dir)?;
    let mut figs = scatters(&d);
    if !d.rows.is_empty() {
        figs.push(histograms(&d));
    }
    let mut files = Vec::new();
    let mut rendered = Vec::new();
    for f in &figs {
        let r = plot::render(f, dir)?;
        files.push(r.png.clone());
        files.push(r.svg_path.clone());
        rendered.push(r);
    }
    let html = dir.join(REPORT_FILE);
    crate::write_atomic(&html, page(&d, &figs, &rendered).as_bytes())?;
    Ok(ReportFiles { figures: files, html })
}

fn page(d: &SweepData, figs: &[plot::Figure], rendered: &[plot::Rendered]) -> String {
    let m = &d.manifest;
    let mut s = head("dualarm sweep");
    let (ok, dropped, failed) = status_counts(d);
    let _ = write!(
        s,
        "<header>\n<h1>dualarm sweep: {} runs</h1>\n<p>scenario <b>{}</b>{} · seed {} · {} samples per grid cell{}</p>\n<p class=\"status\">{ok} held to the end · <b>{dropped} dropped</b> · <b>{failed} failed</b></p>\n</header>\n",
        d.rows.len(),
        esc(m.scenario_path.as_deref().unwrap_or("built-in scenarios/paper.toml")),
        m.sets.iter().map(|x| format!(" · <code>--set {}</code>", esc(x))).collect::<String>(),
        m.seed,
        m.samples,
        m.shard.map_or(String::new(), |sh| format!(" · shard {}/{}", sh.k, sh.n))
    );
    s.push_str("<section id=\"swept\">\n<h2>What was swept</h2>\n<ul>\n");
    for g in &m.grid {
        let _ = writeln!(s, "<li>grid <code>{}</code></li>", esc(g));
    }
    for r in &m.random {
        let _ = writeln!(s, "<li>random <code>{}</code></li>", esc(r));
    }
    s.push_str("</ul>\n</section>\n");
    s.push_str(&counts_section(d));
    s.push_str(&stats_section(d));
    s.push_str(&super::map::section(d));
    s.push_str(&failed_section(d));
    s.push_str(&figures_section(figs, rendered, None, crate::html::WindowNote::Asked));
    let _ = write!(s, "<pre id=\"selftest-result\" hidden></pre>\n<script>\n{SCRIPT}</script>\n</body>\n</html>\n");
    s
}

fn counts_section(d: &SweepData) -> String {
    let mut s = String::from("<section id=\"counts\">\n<h2>Held, dropped and failed runs per grid cell</h2>\n<table class=\"counts\">\n<thead><tr><th>grid cell</th><th>runs</th><th>held</th><th>dropped</th><th>failed</th></tr></thead>\n<tbody>\n");
    for c in d.cells() {
        let n = |st: &str| c.rows.iter().filter(|&&i| d.rows[i].status == st).count();
        let (ok, dropped) = (n("ok"), n("dropped"));
        let _ =
            writeln!(s, "<tr><td>{}</td><td>{}</td><td>{ok}</td><td>{dropped}</td><td>{}</td></tr>", esc(&c.label), c.rows.len(), c.rows.len() - ok - dropped);
    }
    s.push_str("</tbody>\n</table>\n</section>\n");
    s
}

fn stats_section(d: &SweepData) -> String {
    let mut s = format!(
        "<section id=\"statistics\">\n<h2>Statistics per grid cell</h2>\n<p class=\"note\">Over the runs that ran to the end or dropped the object (failed runs are counted above, not here). Percentiles interpolate linearly between order statistics; the 95 % interval of the mean is a bootstrap of {BOOTSTRAP_RESAMPLES} resamples with a fixed seed. The worst run is re-run alone, with its exact scenario, into a standard run folder and report by the command beside it.</p>\n"
    );
    let cells = d.cells();
    for (col, name, unit, higher) in METRICS {
        let Some(m) = SweepData::metric_index(col) else { continue };
        let _ = writeln!(
            s,
            "<table class=\"stats\" data-metric=\"{col}\">\n<caption>{} [{unit}] (<code>{col}</code>)</caption>\n<thead><tr><th>grid cell</th><th>count</th><th>mean</th><th>95 % CI of the mean</th><th>median</th><th>5th pct.</th><th>95th pct.</th><th>worst</th><th>worst run</th></tr></thead>\n<tbody>",
            esc(name)
        );
        for c in &cells {
            let _ = write!(s, "<tr><td>{}</td>", esc(&c.label));
            match stats(&values(d, &c.rows, m), higher) {
                None => s.push_str("<td class=\"num\">0</td><td class=\"num\">—</td><td class=\"num\">—</td><td class=\"num\">—</td><td class=\"num\">—</td><td class=\"num\">—</td><td class=\"num\">—</td><td></td></tr>\n"),
                Some(st) => {
                    let id = st.worst.1;
                    let link = d.dir.join(format!("rerun-{id}")).join(REPORT_FILE);
                    let run = if link.is_file() { format!("<a href=\"rerun-{id}/report.html\">run {id}</a>") } else { format!("run {id}") };
                    let _ = writeln!(
                        s,
                        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{} … {}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{run} <details><summary>re-run it</summary><code>{}</code></details></td></tr>",
                        st.count,
                        sci(st.mean),
                        sci(st.mean_ci.0),
                        sci(st.mean_ci.1),
                        sci(st.median),
                        sci(st.p5),
                        sci(st.p95),
                        sci(st.worst.0),
                        esc(&rerun_command(&d.dir, id))
                    );
                }
            }
        }
        s.push_str("</tbody>\n</table>\n");
    }
    s.push_str("</section>\n");
    s
}

fn failed_section(d: &SweepData) -> String {
    let bad: Vec<&SweepRow> = d.rows.iter().filter(|r| r.status != "ok").collect();
    let mut s = format!("<section id=\"failed\">\n<h2>Dropped and failed runs ({})</h2>\n", bad.len());
    if bad.is_empty() {
        s.push_str("<p>Every run held the object to the end.</p>\n</section>\n");
        return s;
    }
    s.push_str("<table class=\"failed\">\n<thead><tr><th>run</th>");
    for k in &d.keys {
        let _ = write!(s, "<th>{}</th>", esc(k));
    }
    s.push_str("<th>status</th><th>why</th></tr></thead>\n<tbody>\n");
    const SHOWN: usize = 200;
    for r in bad.iter().take(SHOWN) {
        let _ = write!(s, "<tr><td>{}</td>", r.run);
        for v in &r.values {
            let _ = write!(s, "<td>{}</td>", esc(v));
        }
        let _ = writeln!(s, "<td>{}</td><td>{}</td></tr>", esc(&r.status), esc(&r.error));
    }
    s.push_str("</tbody>\n</table>\n");
    if bad.len() > SHOWN {
        let _ = writeln!(s, "<p class=\"note\">The first {SHOWN} of {}; results.csv holds them all.</p>", bad.len());
    }
    s.push_str("</section>\n");
    s
}

/// The folder of run `id`'s re-run (for messages).
pub fn rerun_dir(dir: &Path, id: usize) -> PathBuf {
    dir.join(format!("rerun-{id}"))
}
