//! The `dualarm` Python package's extension module (`dualarm._dualarm`),
//! built by maturin from this crate (pyproject.toml):
//! [`scenario::PyScenario`] (files and `--set` through dualarm-io),
//! [`run::run`] and [`run::PyRun`], [`study::compare`], [`study::sweep`] and
//! [`study::report`] (dualarm-study and dualarm-report, as the command line
//! calls them), [`model::PyModel`], [`sim::PySim`] and
//! [`controller::PyController`] (sampled control), and the MJCF export
//! (docs/mujoco.md). Errors are [`errors::ScenarioError`], a `ValueError`
//! with the command line's message.

mod arrays;
mod controller;
mod convert;
mod errors;
mod model;
mod run;
mod scenario;
mod sim;
mod study;

use pyo3::prelude::*;

/// A scenario as a MuJoCo model (MJCF text), as ``dualarm export mjcf`` writes it.
///
/// The engine settings default to the scenario's step and the choices of
/// docs/mujoco.md; ``timestep`` (s), ``weld_timeconst`` (s), ``weld_dampratio``,
/// ``weld_solimp`` (5 numbers), ``contact_timeconst`` (s), ``noslip_iterations``
/// and ``impratio`` override them.
#[pyfunction]
#[pyo3(signature = (scenario, *, timestep=None, weld_timeconst=None, weld_dampratio=None, weld_solimp=None, contact_timeconst=None, noslip_iterations=None, impratio=None))]
#[allow(clippy::too_many_arguments)]
fn export_mjcf(
    scenario: &scenario::PyScenario,
    timestep: Option<f64>,
    weld_timeconst: Option<f64>,
    weld_dampratio: Option<f64>,
    weld_solimp: Option<[f64; 5]>,
    contact_timeconst: Option<f64>,
    noslip_iterations: Option<u32>,
    impratio: Option<f64>,
) -> PyResult<String> {
    let s = &scenario.inner;
    let mut o = dualarm::mjcf::MjcfOptions::for_scenario(s);
    o = dualarm::mjcf::MjcfOptions::with_timestep(timestep.unwrap_or(o.timestep));
    o.weld_timeconst = weld_timeconst.unwrap_or(o.weld_timeconst);
    o.weld_dampratio = weld_dampratio.unwrap_or(o.weld_dampratio);
    o.weld_solimp = weld_solimp.unwrap_or(o.weld_solimp);
    o.contact_timeconst = contact_timeconst.unwrap_or(o.contact_timeconst);
    o.noslip_iterations = noslip_iterations.unwrap_or(o.noslip_iterations);
    o.impratio = impratio.unwrap_or(o.impratio);
    dualarm::mjcf::to_mjcf_with(s, &o).map_err(|e| errors::scenario_error(dualarm_io::ConfigError::Invalid(e.to_string())))
}

/// The columns of ``timeseries.csv``, in order (the keys of ``Run.timeseries``).
#[pyfunction]
fn columns() -> Vec<&'static str> {
    dualarm::record::column_names().collect()
}

#[pymodule]
fn _dualarm(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<run::PyRun>()?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<sim::PySim>()?;
    m.add_class::<controller::PyController>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(study::compare, m)?)?;
    m.add_function(wrap_pyfunction!(study::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(study::report, m)?)?;
    m.add_function(wrap_pyfunction!(export_mjcf, m)?)?;
    m.add_function(wrap_pyfunction!(columns, m)?)?;
    m.add("ScenarioError", py.get_type::<errors::ScenarioError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    Ok(())
}
