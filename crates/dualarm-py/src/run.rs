//! `dualarm.run(scenario) -> Run`: one simulation, as `dualarm run` makes it
//! (dualarm-study's `prepare` and `run_recorded`), with the GIL released while
//! it integrates; and `Run`, what it leaves: its summary (the text of
//! `summary.json`, from the one figure table), its time series as numpy
//! arrays, its folder and report.

use std::path::PathBuf;

use dualarm::record::{Sample, COLUMNS};
use dualarm_study::run::RecordedRun;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{json_loads, prepare, py_path};
use crate::errors::{scenario_error, study_error};
use crate::scenario::PyScenario;

/// The result of a simulation: its figures, its time series and its files.
///
/// ``summary`` is a dict with the keys and values of ``summary.json``
/// (``run_id`` and ``files`` are those of a written folder: None in memory);
/// ``timeseries`` a dict of numpy arrays named as the columns of
/// ``timeseries.csv`` (one value per step); ``write(dir)`` writes the run
/// folder ``dualarm run`` writes; ``report(dir)`` writes it with its figures
/// and report.html.
#[pyclass(module = "dualarm", name = "Run", frozen)]
pub struct PyRun {
    pub run: RecordedRun,
    /// The controller's name in the summary: `controller.kind`, or a user's own.
    pub controller: Option<String>,
}

/// The time series as a dict of numpy arrays, one per column.
pub fn timeseries_dict<'py>(py: Python<'py>, samples: &[Sample]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, c) in COLUMNS.iter().enumerate() {
        let col: Vec<f64> = samples.iter().map(|s| s.0[k]).collect();
        d.set_item(c.name, PyArray1::from_vec(py, col))?;
    }
    Ok(d)
}

#[pymethods]
impl PyRun {
    /// The run's figures: a dict with the keys and values of ``summary.json``
    /// (``status`` is "ok", "dropped" or "failed"; NaN and infinities are None).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.run.summary_document(self.controller.as_deref()))
    }

    /// The time series: a dict of 1-D float64 numpy arrays named as the
    /// columns of ``timeseries.csv`` (``t``, ``x``, ..., ``held``), one value per step.
    #[getter]
    fn timeseries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        timeseries_dict(py, &self.run.samples)
    }

    /// The time series as a pandas DataFrame (raises ImportError without pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas")?;
        let columns: Vec<&str> = dualarm::record::column_names().collect();
        let kwargs = PyDict::new(py);
        kwargs.set_item("columns", columns)?;
        pandas.getattr("DataFrame")?.call((self.timeseries(py)?,), Some(&kwargs))
    }

    /// "ok", "dropped" (the object left the pads) or "failed" (a numerical failure).
    #[getter]
    fn status(&self) -> &'static str {
        self.run.status()
    }

    /// Why and when the simulation stopped early, or None.
    #[getter]
    fn error(&self) -> Option<String> {
        self.run.error.as_ref().map(|e| e.to_string())
    }

    /// The scenario that was run.
    #[getter]
    fn scenario(&self) -> PyScenario {
        PyScenario { inner: self.run.scenario.clone() }
    }

    /// The summary table ``dualarm run`` prints.
    fn table(&self) -> String {
        dualarm_io::run_folder::table::render(&self.run.summary, dualarm_io::run_folder::is_paper_scenario(&self.run.scenario))
    }

    /// Writes the run folder ``dualarm run --out DIR`` writes (``scenario.toml``,
    /// ``timeseries.csv``, ``summary.json``; ``dualarm report DIR`` adds the
    /// figures); a folder there is replaced whole. Returns its path.
    fn write<'py>(&self, py: Python<'py>, dir: PathBuf) -> PyResult<Bound<'py, PyAny>> {
        let (run, controller) = (&self.run, self.controller.as_deref());
        let o = py.detach(|| dualarm_study::run::write_recorded(run, &dir, controller, true)).map_err(study_error)?;
        py_path(py, &o.dir)
    }

    /// Writes the run folder (as ``write``) with its figures and report.html;
    /// ``window`` (t0, t1) limits the time plots. Returns report.html's path.
    #[pyo3(signature = (dir, window=None))]
    fn report<'py>(&self, py: Python<'py>, dir: PathBuf, window: Option<(f64, f64)>) -> PyResult<Bound<'py, PyAny>> {
        let window = crate::convert::window(window)?;
        let (run, controller) = (&self.run, self.controller.as_deref());
        let files = py
            .detach(|| {
                let o = dualarm_study::run::write_recorded(run, &dir, controller, true)?;
                Ok::<_, dualarm_study::StudyError>(dualarm_report::write_run_report(&o.dir, window)?)
            })
            .map_err(study_error)?;
        py_path(py, &files.html)
    }

    /// A Run made from time series computed elsewhere (another simulator, a
    /// robot's log): ``columns`` maps column names of ``timeseries.csv`` to
    /// equal-length sequences; a column left out is NaN (``held``: 1). Its
    /// ``summary``, ``table()`` and ``write(dir)`` are then those of ``dualarm run``.
    #[staticmethod]
    #[pyo3(signature = (scenario, columns, controller="external"))]
    fn from_columns(scenario: &PyScenario, columns: &Bound<'_, PyDict>, controller: &str) -> PyResult<Self> {
        let mut data: Vec<(usize, Vec<f64>)> = Vec::new();
        let mut len = None;
        for (k, v) in columns.iter() {
            let name: String = k.extract()?;
            let idx = dualarm::record::column(&name)
                .ok_or_else(|| scenario_error(format!("unknown column `{name}`; the columns are those of timeseries.csv (dualarm.columns())")))?;
            let values: Vec<f64> = match v.call_method0("tolist") {
                Ok(l) => l.extract()?,
                Err(_) => v.extract()?,
            };
            if *len.get_or_insert(values.len()) != values.len() {
                return Err(scenario_error(format!("column `{name}` has {} values, the others {}", values.len(), len.unwrap_or(0))));
            }
            data.push((idx, values));
        }
        let n = len.unwrap_or(0);
        if n == 0 {
            return Err(scenario_error("columns: expected at least one row (a dict of equal-length sequences, e.g. {\"t\": [0.0, 0.001], \"x\": [...]})"));
        }
        let held = dualarm::record::column("held").unwrap_or(0);
        let mut samples = vec![Sample([f64::NAN; COLUMNS.len()]); n];
        for s in samples.iter_mut() {
            s.0[held] = 1.0;
        }
        for (idx, values) in &data {
            for (s, v) in samples.iter_mut().zip(values) {
                s.0[*idx] = *v;
            }
        }
        let planned = n.saturating_sub(1);
        Ok(Self { run: RecordedRun::from_samples(scenario.inner.clone(), samples, planned, None, 0.0), controller: Some(controller.to_string()) })
    }

    fn __len__(&self) -> usize {
        self.run.samples.len()
    }

    fn __repr__(&self) -> String {
        format!("Run(scenario={:?}, status={:?}, steps={})", self.run.scenario.name, self.status(), self.run.samples.len())
    }
}

/// Simulates ``scenario`` as ``dualarm run`` does and returns its Run (nothing
/// is written: ``Run.write(dir)`` does that). The GIL is released while it
/// simulates, so runs in threads use every core. Raises ScenarioError for a
/// scenario that would not run (``dualarm run``'s message); a run that fails
/// numerically returns a Run with ``status == "failed"`` and its steps so far.
#[pyfunction]
pub fn run(py: Python<'_>, scenario: &PyScenario) -> PyResult<PyRun> {
    let ex = prepare(&scenario.inner)?;
    // Ctrl-C: the signal is seen at most INTERRUPT_CHECK after it arrives; the run
    // then stops and KeyboardInterrupt is raised
    let mut signal: Option<PyErr> = None;
    let mut last = std::time::Instant::now();
    let mut stop = || {
        if last.elapsed() < INTERRUPT_CHECK {
            return false;
        }
        last = std::time::Instant::now();
        match Python::attach(|py| py.check_signals()) {
            Ok(()) => false,
            Err(e) => {
                signal = Some(e);
                true
            }
        }
    };
    let run = py.detach(|| dualarm_study::run::run_recorded_until(ex, &mut stop));
    if let Some(e) = signal {
        return Err(e);
    }
    Ok(PyRun { run, controller: None })
}

/// How often a run in Python looks for a signal (Ctrl-C).
const INTERRUPT_CHECK: std::time::Duration = std::time::Duration::from_millis(50);
