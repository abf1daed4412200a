//! Conversions between the library's values and Python's, shared by the
//! classes and functions: paths, JSON text, time windows, and a scenario
//! prepared with the Python error a user expects.

use pyo3::prelude::*;

use crate::errors::scenario_error;

/// Builds and checks a scenario as `dualarm run` does (dualarm-study's
/// `prepare`); a scenario that would not run raises ScenarioError.
pub fn prepare(scenario: &dualarm::Scenario) -> PyResult<dualarm::Experiment> {
    dualarm_study::prepare(scenario).map(|p| p.experiment).map_err(scenario_error)
}

/// A path as a `pathlib.Path`.
pub fn py_path<'py>(py: Python<'py>, p: &std::path::Path) -> PyResult<Bound<'py, PyAny>> {
    py.import("pathlib")?.getattr("Path")?.call1((p.to_path_buf(),))
}

/// JSON text as Python objects (`json.loads`).
pub fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.getattr("loads")?.call1((text,))
}

/// A time window `(t0, t1)` as the report's.
pub fn window(w: Option<(f64, f64)>) -> PyResult<Option<dualarm_report::Window>> {
    w.map(|(t0, t1)| dualarm_report::Window::new(t0, t1).map_err(|e| scenario_error(e.to_string()))).transpose()
}
