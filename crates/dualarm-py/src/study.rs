//! `dualarm.compare`, `dualarm.sweep` and `dualarm.report`: the command
//! line's comparisons, sweeps and reports, the same library calls
//! (dualarm-study, dualarm-report) with Python arguments. A Python sweep's
//! folder is the CLI's for the same arguments, byte for byte but wall times.

use std::path::PathBuf;

use dualarm_study::source::ScenarioSource;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use crate::convert::{json_loads, py_path, window as to_window};
use crate::errors::{scenario_error, study_error};
use crate::scenario::{set_literal, PyScenario};

/// The scenario argument of a study: None (the built-in reference), a path
/// (str or os.PathLike: a scenario file, as the CLI's SCENARIO), or a
/// Scenario (its TOML text); then `sets`, `KEY=VALUE` strings or (key, value) pairs.
fn source(scenario: Option<&Bound<'_, PyAny>>, sets: Option<&Bound<'_, PyAny>>) -> PyResult<ScenarioSource> {
    let sets = match sets {
        None => Vec::new(),
        Some(s) => {
            let mut out = Vec::new();
            for item in s.try_iter()? {
                let item = item?;
                if let Ok(text) = item.cast::<PyString>() {
                    out.push(text.to_string());
                } else {
                    let (k, v): (String, Bound<'_, PyAny>) =
                        item.extract().map_err(|_| scenario_error("sets: expected KEY=VALUE strings or (key, value) pairs"))?;
                    out.push(format!("{k}={}", set_literal(&v)?));
                }
            }
            out
        }
    };
    match scenario {
        None => Ok(ScenarioSource::builtin(&sets)),
        Some(s) if s.is_none() => Ok(ScenarioSource::builtin(&sets)),
        Some(s) => {
            if let Ok(sc) = s.cast::<PyScenario>() {
                let text = dualarm_io::reference::to_toml(&sc.borrow().inner);
                return Ok(ScenarioSource::from_text(&text, &sets));
            }
            let path: PathBuf = s.extract().map_err(|_| scenario_error("scenario: expected None, a path to a scenario file or a Scenario"))?;
            ScenarioSource::new(Some(&path), &sets).map_err(scenario_error)
        }
    }
}

/// Strings from a str or a sequence of str (`vary`, `grid`, `random`).
fn strings(v: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Vec<String>> {
    match v {
        None => Ok(Vec::new()),
        Some(v) if v.is_instance_of::<PyString>() => Ok(vec![v.extract()?]),
        Some(v) => v.extract().map_err(|_| scenario_error(format!("{what}: expected a string or a list of strings such as \"KEY=V1,V2\""))),
    }
}

/// Progress to a Python callable `progress(done, total)`, or to a tqdm bar
/// when tqdm is installed and no callable is given (`progress=False`: none).
struct Progress {
    call: Option<Py<PyAny>>,
    bar: Option<Py<PyAny>>,
    error: std::sync::Mutex<Option<PyErr>>,
}

impl Progress {
    fn new(py: Python<'_>, progress: Option<&Bound<'_, PyAny>>, total: usize, done: usize) -> PyResult<Self> {
        match progress {
            Some(p) if p.is_callable() => Ok(Self { call: Some(p.clone().unbind()), bar: None, error: Default::default() }),
            Some(p) if p.is_truthy()? || p.is_none() => Ok(Self { call: None, bar: tqdm(py, total, done), error: Default::default() }),
            None => Ok(Self { call: None, bar: tqdm(py, total, done), error: Default::default() }),
            Some(_) => Ok(Self { call: None, bar: None, error: Default::default() }),
        }
    }

    /// Reports one more finished run; false (stop the sweep) on Ctrl-C or when
    /// the callback raised: the error is kept for [`Progress::error`].
    fn tick(&self, done: usize, total: usize) -> bool {
        Python::attach(|py| {
            let mut result = py.check_signals();
            if result.is_ok() {
                if let Some(c) = &self.call {
                    result = c.call1(py, (done, total)).map(drop);
                }
            }
            if let Some(b) = &self.bar {
                let _ = b.call_method1(py, "update", (1,));
            }
            match result {
                Ok(()) => true,
                Err(e) => {
                    *self.error.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
                    false
                }
            }
        })
    }

    /// The error that stopped the sweep (Ctrl-C's KeyboardInterrupt, the callback's exception).
    fn error(&self) -> Option<PyErr> {
        self.error.lock().unwrap_or_else(|p| p.into_inner()).take()
    }

    fn close(&self, py: Python<'_>) {
        if let Some(b) = &self.bar {
            let _ = b.call_method0(py, "close");
        }
    }
}

fn tqdm(py: Python<'_>, total: usize, done: usize) -> Option<Py<PyAny>> {
    let kwargs = PyDict::new(py);
    kwargs.set_item("total", total).ok()?;
    kwargs.set_item("initial", done).ok()?;
    kwargs.set_item("unit", "run").ok()?;
    py.import("tqdm").ok()?.getattr("tqdm").ok()?.call((), Some(&kwargs)).ok().map(Bound::unbind)
}

/// Every combination of the varied values, as ``dualarm compare``: each run
/// in its own folder inside ``out`` with ``comparison.csv`` and (unless
/// ``plots=False``) the overlay figures and report.html. ``vary`` is one or
/// more ``"KEY=V1,V2,..."``; ``scenario`` None (the reference), a scenario
/// file's path or a Scenario; ``sets`` overrides applied first. Returns a dict:
/// ``dir`` (the folder), ``runs`` (per combination: ``settings``, ``folder``,
/// ``status``, ``summary``), ``report`` (report.html or None).
#[pyfunction]
#[pyo3(signature = (vary, *, scenario=None, sets=None, out=None, force=false, plots=true, window=None))]
#[allow(clippy::too_many_arguments)]
pub fn compare<'py>(
    py: Python<'py>,
    vary: &Bound<'py, PyAny>,
    scenario: Option<&Bound<'py, PyAny>>,
    sets: Option<&Bound<'py, PyAny>>,
    out: Option<PathBuf>,
    force: bool,
    plots: bool,
    window: Option<(f64, f64)>,
) -> PyResult<Bound<'py, PyDict>> {
    let src = source(scenario, sets)?;
    let varies = strings(Some(vary), "vary")?;
    let report = if plots { Some(to_window(window)?) } else { None };
    let prepared = dualarm_study::compare::prepare_compare(&src, &varies).map_err(study_error)?;
    let target = match out {
        Some(d) => d,
        None => dualarm_study::default_folder(&format!("compare-{}", prepared.base.name)).map_err(study_error)?,
    };
    let outcome = py.detach(|| dualarm_study::compare::run_compare(prepared, &target, force, report)).map_err(study_error)?;
    let d = PyDict::new(py);
    d.set_item("dir", py_path(py, &outcome.dir)?)?;
    let runs = PyList::empty(py);
    for r in &outcome.runs {
        let e = PyDict::new(py);
        let settings = PyDict::new(py);
        for (k, v) in &r.combo {
            settings.set_item(k, v)?;
        }
        e.set_item("settings", settings)?;
        e.set_item("folder", py_path(py, &r.outcome.dir)?)?;
        e.set_item("status", r.outcome.status())?;
        let text = std::fs::read_to_string(r.outcome.dir.join(dualarm_io::run_folder::SUMMARY_FILE))
            .map_err(|e| pyo3::exceptions::PyOSError::new_err(e.to_string()))?;
        e.set_item("summary", json_loads(py, &text)?)?;
        runs.append(e)?;
    }
    d.set_item("runs", runs)?;
    d.set_item("report", outcome.report.as_ref().map(|f| py_path(py, &f.html)).transpose()?)?;
    Ok(d)
}

/// A sweep, as ``dualarm sweep``: ``grid`` (``"KEY=V1,V2,..."``, every
/// combination) and ``random`` (``"KEY=uniform(A,B)"``, ``samples`` draws per
/// combination, seeded by ``seed``) into the folder ``out`` (``results.csv``,
/// its journal and manifest, the report unless ``plots=False``): resumable
/// (called again with the same arguments and folder it continues), ``jobs``
/// worker threads (default every core; the results do not depend on it),
/// ``shard="K/N"`` a slice. ``progress``: a callable ``progress(done, total)``,
/// else a tqdm bar when tqdm is installed (``progress=False``: none). Returns
/// a dict: ``dir``, ``results`` (results.csv), ``rows``, ``failed``, ``report``.
#[pyfunction]
#[pyo3(signature = (*, grid=None, random=None, samples=1, seed=0, scenario=None, sets=None, out=None, jobs=None, shard=None, plots=true, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    grid: Option<&Bound<'py, PyAny>>,
    random: Option<&Bound<'py, PyAny>>,
    samples: usize,
    seed: u64,
    scenario: Option<&Bound<'py, PyAny>>,
    sets: Option<&Bound<'py, PyAny>>,
    out: Option<PathBuf>,
    jobs: Option<usize>,
    shard: Option<String>,
    plots: bool,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = dualarm_study::sweep::SweepSpec {
        source: source(scenario, sets)?,
        grid: strings(grid, "grid")?,
        random: strings(random, "random")?,
        samples,
        seed,
        shard,
    };
    let prepared = dualarm_study::sweep::prepare_sweep(&spec).map_err(study_error)?;
    let dir = match out {
        Some(d) => d,
        None => dualarm_study::default_folder(&format!("sweep-{}", prepared.base.name)).map_err(study_error)?,
    };
    let open = dualarm_study::sweep::open_sweep(prepared, &dir, jobs).map_err(study_error)?;
    let bar = Progress::new(py, progress, open.total, open.already_done)?;
    let result = py.detach(|| open.run(plots, &|done, total| bar.tick(done, total)));
    bar.close(py);
    if let Some(e) = bar.error() {
        return Err(e);
    }
    let s = result.map_err(study_error)?;
    let d = PyDict::new(py);
    d.set_item("dir", py_path(py, &s.dir)?)?;
    d.set_item("results", py_path(py, &s.results)?)?;
    d.set_item("rows", s.rows)?;
    d.set_item("failed", s.failed)?;
    d.set_item("report", s.report.as_ref().map(|f| py_path(py, &f.html)).transpose()?)?;
    Ok(d)
}

/// The figures and report.html of a run, compare or sweep folder, as
/// ``dualarm report DIR``; ``window`` (t0, t1) limits the time plots. Returns
/// report.html's path.
#[pyfunction]
#[pyo3(signature = (dir, window=None))]
pub fn report<'py>(py: Python<'py>, dir: PathBuf, window: Option<(f64, f64)>) -> PyResult<Bound<'py, PyAny>> {
    let w = to_window(window)?;
    let (_, files) = py.detach(|| dualarm_report::write(&dir, w)).map_err(|e| study_error(e.into()))?;
    py_path(py, &files.html)
}
