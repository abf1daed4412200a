//! `dualarm.run(scenario) -> Run`: one simulation, as `dualarm run` makes
//! it, with the GIL released while it integrates; and `Run`, what it leaves.

use std::path::PathBuf;
use std::time::Instant;

use dualarm::record::{Recorder, Sample, Summary, COLUMNS};
use dualarm::{Experiment, Scenario, SimError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::scenario_error;
use crate::scenario::PyScenario;

/// Poses checked along the planned path before a run, as `dualarm run` and `dualarm check` do.
pub const PATH_INTERVALS: usize = 4000;

/// Builds the scenario and checks its planned path, with the command line's messages.
pub fn prepare(scenario: &Scenario) -> PyResult<Experiment> {
    let ex = scenario.build().map_err(|e| scenario_error(dualarm_io::ConfigError::Invalid(e.to_string())))?;
    dualarm::reachability::check_experiment(&ex, PATH_INTERVALS)
        .map_err(|e| scenario_error(dualarm_io::ConfigError::Invalid(format!("the planned path (trajectory.*) cannot be followed with the grasp: {e}"))))?;
    Ok(ex)
}

/// A scenario enum as written in a scenario file ("paper", "rigid").
pub fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match toml::Value::try_from(v) {
        Ok(toml::Value::String(s)) => s,
        _ => "?".into(),
    }
}

/// A finite number, or None.
fn fin(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// What a finished simulation holds (made by `run` and by `Sim`).
#[derive(Debug, Clone)]
pub struct Outcome {
    pub scenario: Scenario,
    pub samples: Vec<Sample>,
    pub summary: Summary,
    pub planned_steps: usize,
    pub error: Option<SimError>,
    pub wall_time_s: f64,
    /// The controller's name in the summary: `controller.kind`, or a user's own.
    pub controller: String,
    /// The plant's RK4 step, s (`sim.dt`, or the one chosen).
    pub dt: f64,
}

impl Outcome {
    /// "ok", "dropped" or "failed".
    pub fn status(&self) -> &'static str {
        self.summary.status(self.error.is_some())
    }
}

/// Runs a prepared experiment to its end (or its numerical failure).
pub fn simulate(mut ex: Experiment) -> Outcome {
    let mut rec = Recorder::with_capacity(ex.steps);
    let start = Instant::now();
    let result = ex.run(&mut rec);
    let wall_time_s = start.elapsed().as_secs_f64();
    let summary = Summary::of(&rec.samples);
    let controller = enum_name(&ex.scenario.controller.kind);
    Outcome { dt: ex.dt, scenario: ex.scenario, samples: rec.samples, summary, planned_steps: ex.steps, error: result.err(), wall_time_s, controller }
}

/// The result of a simulation: its figures, its time series and its files.
///
/// ``summary`` is a dict with the keys of ``summary.json``; ``timeseries`` a
/// dict of numpy arrays named as the columns of ``timeseries.csv`` (one value
/// per step); ``write(dir)`` writes the run folder ``dualarm run`` writes, which
/// ``dualarm report DIR`` turns into figures.
#[pyclass(module = "dualarm", name = "Run", frozen)]
pub struct PyRun {
    pub outcome: Outcome,
}

fn xyt<'py>(py: Python<'py>, v: [f64; 3]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("x", fin(v[0]))?;
    d.set_item("y", fin(v[1]))?;
    d.set_item("theta", fin(v[2]))?;
    Ok(d)
}

fn pair<'py>(py: Python<'py>, v: [f64; 2]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("1", fin(v[0]))?;
    d.set_item("2", fin(v[1]))?;
    Ok(d)
}

/// The summary as a dict with `summary.json`'s keys and values.
pub fn summary_dict<'py>(py: Python<'py>, o: &Outcome) -> PyResult<Bound<'py, PyDict>> {
    let s = &o.summary;
    let sc = &o.scenario;
    let d = PyDict::new(py);
    d.set_item("status", o.status())?;
    d.set_item("error", o.error.as_ref().map(|e| e.to_string()))?;
    d.set_item("failed_at", o.error.as_ref().map(|e| e.t))?;
    d.set_item("scenario", &sc.name)?;
    let c = PyDict::new(py);
    c.set_item("kind", &o.controller)?;
    c.set_item("variant", enum_name(&sc.controller.variant))?;
    d.set_item("controller", c)?;
    d.set_item("plant", enum_name(&sc.plant.kind))?;
    // steps taken: the planned ones for a run that reached its end
    d.set_item("steps", if o.error.is_some() { s.steps } else { o.planned_steps })?;
    d.set_item("planned_steps", o.planned_steps)?;
    d.set_item("dt", o.dt)?;
    d.set_item("wall_time_s", o.wall_time_s)?;
    d.set_item("max_abs_error", xyt(py, s.max_abs_error)?)?;
    d.set_item("final_abs_error", xyt(py, s.final_abs_error)?)?;
    let f = PyDict::new(py);
    f.set_item("f1", fin(s.min_normal_force[0]))?;
    f.set_item("f2", fin(s.min_normal_force[1]))?;
    d.set_item("min_normal_force", f)?;
    d.set_item("max_abs_torque", fin(s.max_abs_torque))?;
    d.set_item("max_friction_ratio", pair(py, s.max_friction_ratio)?)?;
    d.set_item("max_slip", pair(py, s.max_slip)?)?;
    d.set_item("max_gap", pair(py, s.max_gap)?)?;
    d.set_item("dropped_at", s.dropped_at.and_then(fin))?;
    d.set_item("samples", s.steps)?;
    d.set_item("record_every", sc.sim.record_every.unwrap_or(1))?;
    Ok(d)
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
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        summary_dict(py, &self.outcome)
    }

    /// The time series: a dict of 1-D float64 numpy arrays named as the
    /// columns of ``timeseries.csv`` (``t``, ``x``, ..., ``held``), one value per step.
    #[getter]
    fn timeseries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        timeseries_dict(py, &self.outcome.samples)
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
        self.outcome.status()
    }

    /// Why and when the simulation stopped early, or None.
    #[getter]
    fn error(&self) -> Option<String> {
        self.outcome.error.as_ref().map(|e| e.to_string())
    }

    /// The scenario that was run.
    #[getter]
    fn scenario(&self) -> PyScenario {
        PyScenario { inner: self.outcome.scenario.clone() }
    }

    /// The summary table ``dualarm run`` prints.
    fn table(&self) -> String {
        dualarm_io::run_folder::table::render(&self.outcome.summary)
    }

    /// Writes the run folder ``dualarm run --out DIR`` writes (``scenario.toml``,
    /// ``timeseries.csv``, ``summary.json``; ``dualarm report DIR`` adds the
    /// figures); the folder is made if needed. Returns its path.
    fn write<'py>(&self, py: Python<'py>, dir: PathBuf) -> PyResult<Bound<'py, PyAny>> {
        let o = self.outcome.clone();
        let target = dir.clone();
        py.detach(move || crate::folder::write(&target, &o)).map_err(|e| pyo3::exceptions::PyOSError::new_err(format!("{}: {e}", dir.display())))?;
        py.import("pathlib")?.getattr("Path")?.call1((dir,))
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
        let summary = Summary::of(&samples);
        let sc = scenario.inner.clone();
        let dt = if n > 1 { samples[1].0[0] - samples[0].0[0] } else { f64::NAN };
        Ok(Self {
            outcome: Outcome { planned_steps: n, scenario: sc, samples, summary, error: None, wall_time_s: 0.0, controller: controller.to_string(), dt },
        })
    }

    fn __len__(&self) -> usize {
        self.outcome.samples.len()
    }

    fn __repr__(&self) -> String {
        format!("Run(scenario={:?}, status={:?}, steps={})", self.outcome.scenario.name, self.status(), self.outcome.samples.len())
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
    let outcome = py.detach(move || simulate(ex));
    Ok(PyRun { outcome })
}
