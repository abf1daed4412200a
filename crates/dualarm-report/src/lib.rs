//! # dualarm-report
//!
//! Figures and the self-contained `report.html` of a run folder, a compare
//! folder or a sweep folder, rebuilt from the files they hold (never from
//! memory): the report `dualarm report DIR` writes, the one written at the
//! end of `dualarm run`, `compare` and `sweep`, and Python's
//! `dualarm.report(dir)` are the same calls.
//!
//! - [`detect`] tells the kind of a folder; [`write`] reports any of them;
//!   [`write_run_report`], [`write_compare_report`], [`sweep::write_sweep_report`] one kind.
//! - [`data`] reads a run folder (columns by header name); [`sweep::data`] a sweep folder.
//! - [`figures`] defines the figures of a run (the paper's Figures 4–7 and
//!   more) and of a comparison, [`sweep::figures`] those of a sweep; [`plot`]
//!   draws a figure as PNG and SVG.
//! - [`html`] writes the run and compare pages (summary, inline SVG figures and
//!   an animation drawn by the page's own script, prepared by [`animation`]);
//!   [`sweep::report`] the sweep page; [`format`] how they write numbers and text.
//!
//! File names, the paper's figures and a run's figures come from `dualarm-io`.

pub mod animation;
pub mod data;
pub mod figures;
pub mod format;
pub mod html;
pub mod plot;
pub mod sweep;

use std::path::{Path, PathBuf};

pub use data::RunData;
pub use dualarm_io::compare_folder::COMPARISON_FILE;

/// What a report wrote: every figure (PNG and SVG) and the page.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportFiles {
    /// The figure files, PNG and SVG, in the order of the report.
    pub figures: Vec<PathBuf>,
    /// `report.html`.
    pub html: PathBuf,
}

/// Why a report could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A file's content is not what a run folder holds.
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: PathBuf,
        /// What was wrong, naming the line, field or value.
        message: String,
    },
    /// The folder is neither a run folder, a compare folder nor a sweep folder.
    #[error("{path}: not a run folder (no timeseries.csv), a compare folder (no comparison.csv) nor a sweep folder (no sweep.json and results.csv)")]
    NotARunFolder {
        /// The folder.
        path: PathBuf,
    },
    /// A command-line value is not what was expected.
    #[error("{0}")]
    Argument(String),
    /// Drawing a figure failed.
    #[error("figure {file}: {message}")]
    Plot {
        /// The figure file.
        file: PathBuf,
        /// The plotting library's message.
        message: String,
    },
}

impl ReportError {
    /// A file could not be read or written.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        ReportError::Io { path: path.to_path_buf(), source }
    }
    /// A file's content is wrong.
    pub fn format(path: &Path, message: impl Into<String>) -> Self {
        ReportError::Format { path: path.to_path_buf(), message: message.into() }
    }
}

/// Name of the page in a run or compare folder.
pub const REPORT_FILE: &str = "report.html";

/// Renders every figure into `dir`: the PNG and SVG paths written, and the
/// rendered figures for the page.
fn render_all(figs: &[plot::Figure], dir: &Path) -> Result<(Vec<PathBuf>, Vec<plot::Rendered>), ReportError> {
    let mut files = Vec::with_capacity(2 * figs.len());
    let mut rendered = Vec::with_capacity(figs.len());
    for fig in figs {
        let r = plot::render(fig, dir)?;
        files.push(r.png.clone());
        files.push(r.svg_path.clone());
        rendered.push(r);
    }
    Ok((files, rendered))
}

/// Writes the figures and `report.html` of the run folder `dir`; the time
/// plots show `window` (t0, t1) when given, else the whole run.
pub fn write_run_report(dir: &Path, window: Option<Window>) -> Result<ReportFiles, ReportError> {
    let run = RunData::load(dir)?;
    let (window, note) = match Window::pair(window) {
        Some(w) => (Some(w), html::WindowNote::Asked),
        None => match drop_window(&run) {
            Some(w) => (Some(w), html::WindowNote::Drop),
            None => (None, html::WindowNote::Asked),
        },
    };
    let shown = windowed(&run, window, dir)?;
    let figs = figures::run_figures(&shown);
    let (files, rendered) = render_all(&figs, dir)?;
    let page = html::run_page(&run, &figs, &rendered, window, note);
    let html = dir.join(REPORT_FILE);
    write_atomic(&html, page.as_bytes())?;
    Ok(ReportFiles { figures: files, html })
}

/// The time plots' window of a dropped run when none is asked for: from the
/// start to half as long again after the drop (at least 2 ms after it), so the
/// time the object was held fills the plots; None when the object was held
/// for most of the run (the window would cover 90 % of it or more).
pub fn drop_window(run: &RunData) -> Option<(f64, f64)> {
    let td = figures::drop_time(run)?;
    let t = run.t();
    let (first, last) = (t[0], t[t.len() - 1]);
    // to the nanosecond, so the page prints 0.0099, not 0.009899999999999999
    let end = ((td + (0.5 * (td - first)).max(2e-3)) * 1e9).round() / 1e9;
    (end < first + 0.9 * (last - first) && run.window(first, end).len() >= 2).then_some((first, end))
}

/// Writes the overlay figures and `report.html` of a comparison into `dir`:
/// `runs` are the variants' labels and run folders (each already holding its
/// `timeseries.csv`, `summary.json` and `scenario.toml`).
pub fn write_compare_report(dir: &Path, runs: &[(String, PathBuf)], window: Option<Window>) -> Result<ReportFiles, ReportError> {
    let window = Window::pair(window);
    if runs.is_empty() {
        return Err(ReportError::NotARunFolder { path: dir.to_path_buf() });
    }
    let mut loaded = Vec::with_capacity(runs.len());
    for (label, path) in runs {
        loaded.push((label.clone(), RunData::load(path)?));
    }
    let shown = loaded.iter().map(|(l, r)| Ok((l.clone(), windowed(r, window, &runs_dir(runs, l))?))).collect::<Result<Vec<_>, ReportError>>()?;
    let figs = figures::compare_figures(&shown);
    let (files, rendered) = render_all(&figs, dir)?;
    let page = html::compare_page(dir, &loaded, runs, &figs, &rendered, window);
    let html = dir.join(REPORT_FILE);
    write_atomic(&html, page.as_bytes())?;
    Ok(ReportFiles { figures: files, html })
}

fn runs_dir(runs: &[(String, PathBuf)], label: &str) -> PathBuf {
    runs.iter().find(|(l, _)| l == label).map(|(_, p)| p.clone()).unwrap_or_default()
}

/// The rows of `run` inside `window` (all of them without one); an error
/// naming the folder when the window holds fewer than two samples.
fn windowed(run: &RunData, window: Option<(f64, f64)>, dir: &Path) -> Result<RunData, ReportError> {
    let Some((t0, t1)) = window else { return Ok(run.clone()) };
    let w = run.window(t0, t1);
    if w.len() < 2 {
        let t = run.t();
        return Err(ReportError::Argument(format!(
            "--window {t0},{t1}: {} holds {} samples in it (the run covers {} s to {} s); expected at least 2",
            dir.display(),
            w.len(),
            t[0],
            t[t.len() - 1]
        )));
    }
    Ok(w)
}

/// What `dualarm report DIR` finds in `dir`.
#[derive(Debug, Clone, PartialEq)]
pub enum FolderKind {
    /// A run folder (it holds `timeseries.csv`).
    Run,
    /// A compare folder: the runs its `comparison.csv` names, with their folders.
    Compare(Vec<(String, PathBuf)>),
    /// A sweep folder (`sweep.json` and `results.csv`).
    Sweep,
}

/// The time window of the time plots, `T0,T1` (s): two finite numbers, T0 < T1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// T0, s.
    pub t0: f64,
    /// T1, s.
    pub t1: f64,
}

impl Window {
    /// Parses `T0,T1` (as `--window` writes it); the error names the value.
    pub fn parse(text: &str) -> Result<Self, ReportError> {
        let bad = |m: &str| ReportError::Argument(format!("--window {text}: {m}"));
        let (a, b) = text.split_once(',').ok_or_else(|| bad("expected T0,T1 (two times in s, e.g. 2.06,3)"))?;
        let num = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let (Some(t0), Some(t1)) = (num(a), num(b)) else { return Err(bad("T0 and T1 must be finite numbers (s)")) };
        Self::new(t0, t1).map_err(|_| bad(&format!("T0 = {t0} must be less than T1 = {t1}")))
    }

    /// The window `[t0, t1]`, refused unless both are finite and t0 < t1.
    pub fn new(t0: f64, t1: f64) -> Result<Self, ReportError> {
        if t0.is_finite() && t1.is_finite() && t0 < t1 {
            Ok(Self { t0, t1 })
        } else {
            Err(ReportError::Argument(format!("window ({t0}, {t1}): expected two finite times in s with t0 < t1")))
        }
    }

    fn pair(w: Option<Self>) -> Option<(f64, f64)> {
        w.map(|w| (w.t0, w.t1))
    }
}

/// Writes the report of the folder `dir`, whatever its kind ([`detect`]);
/// `window` applies to the time plots of runs and comparisons.
pub fn write(dir: &Path, window: Option<Window>) -> Result<(FolderKind, ReportFiles), ReportError> {
    let kind = detect(dir)?;
    let files = match &kind {
        FolderKind::Run => write_run_report(dir, window)?,
        FolderKind::Compare(runs) => write_compare_report(dir, runs, window)?,
        FolderKind::Sweep => sweep::report::write_sweep_report(dir)?,
    };
    Ok((kind, files))
}

/// Tells a run folder, a compare folder (one whose `comparison.csv` names
/// its runs, every one of which must be there whole) and a sweep folder apart.
/// A folder that merely holds run folders (such as `runs/`) is not a
/// comparison: its runs are unrelated, and the error names them.
pub fn detect(dir: &Path) -> Result<FolderKind, ReportError> {
    let meta = std::fs::metadata(dir).map_err(|e| ReportError::io(dir, e))?;
    if !meta.is_dir() {
        return Err(ReportError::format(dir, "not a folder"));
    }
    if dir.join(data::TIMESERIES_FILE).is_file() {
        return Ok(FolderKind::Run);
    }
    if sweep::data::is_sweep_folder(dir) {
        return Ok(FolderKind::Sweep);
    }
    if dir.join(COMPARISON_FILE).exists() {
        return dualarm_io::compare_folder::listed_runs(dir).map(FolderKind::Compare).map_err(|e| ReportError::Format { path: e.path, message: e.message });
    }
    let mut runs = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| ReportError::io(dir, e))? {
        let entry = entry.map_err(|e| ReportError::io(dir, e))?;
        if entry.path().join(data::TIMESERIES_FILE).is_file() {
            runs.push(entry.file_name().to_string_lossy().into_owned());
        }
    }
    if runs.is_empty() {
        return Err(ReportError::NotARunFolder { path: dir.to_path_buf() });
    }
    runs.sort();
    let shown = runs.iter().take(3).cloned().collect::<Vec<_>>().join(", ");
    let more = if runs.len() > 3 { format!(" and {} more", runs.len() - 3) } else { String::new() };
    Err(ReportError::format(
        dir,
        format!(
            "holds {} run folders ({shown}{more}) but no {COMPARISON_FILE}, so it is not a compare folder; report one run: dualarm report {}",
            runs.len(),
            dir.join(&runs[0]).display()
        ),
    ))
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    let tmp = temp_name(path);
    let written =
        std::fs::write(&tmp, bytes).map_err(|e| ReportError::io(path, e)).and_then(|()| std::fs::rename(&tmp, path).map_err(|e| ReportError::io(path, e)));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

/// `dir/.name.tmp-PID.ext`: a hidden sibling that keeps the extension (the PNG
/// encoder picks its format from it).
pub(crate) fn temp_name(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let (stem, ext) = match name.rsplit_once('.') {
        Some((s, e)) => (s.to_string(), format!(".{e}")),
        None => (name.clone(), String::new()),
    };
    path.with_file_name(format!(".{stem}.tmp-{}{ext}", std::process::id()))
}
