//! `dualarm.Scenario`: a resolved scenario, read and changed through the
//! same layer as the command line's files and `--set` (dualarm-io).

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::errors::scenario_error;

/// A scenario: every parameter of one experiment.
///
/// ``Scenario()`` is the reference (the paper's experiment, the built-in
/// ``scenarios/paper.toml``); ``Scenario.from_toml(text)`` and
/// ``Scenario.from_file(path)`` lay a (partial) TOML scenario over it, as
/// ``dualarm run FILE`` does. ``set(key, value)`` changes one key by its dotted
/// path, as ``--set KEY=VALUE`` does, with the same checks and messages.
/// Picklable (as its TOML text), so it can be sent to worker processes.
#[pyclass(module = "dualarm", name = "Scenario", eq)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyScenario {
    pub inner: dualarm::Scenario,
}

/// A Python value as the TOML value `--set` would read: bool, int, float,
/// str, sequences (list, tuple, numpy arrays) and dicts.
fn toml_value(v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    toml_value_at(v, 0)
}

/// The deepest a value may nest (a scenario nests 4 deep: `arms.left.links[1].mass`).
const MAX_DEPTH: usize = 32;

fn toml_value_at(v: &Bound<'_, PyAny>, depth: usize) -> PyResult<toml::Value> {
    if depth > MAX_DEPTH {
        return Err(scenario_error(format!(
            "a scenario value nested more than {MAX_DEPTH} deep (dicts and lists inside each other); a scenario nests at most 4 deep"
        )));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, val) in d.iter() {
            t.insert(k.extract::<String>()?, toml_value_at(&val, depth + 1)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.extract()?;
        return Ok(toml::Value::Array(items.iter().map(|i| toml_value_at(i, depth + 1)).collect::<PyResult<_>>()?));
    }
    if v.hasattr("tolist")? {
        // numpy arrays and scalars
        return toml_value_at(&v.call_method0("tolist")?, depth + 1);
    }
    Err(scenario_error(format!("a scenario value must be a bool, number, string, sequence or dict, not {}", v.get_type().name()?)))
}

/// The text of `value` after `KEY=` in a `--set`: a str as given (so
/// `"[0.01,0,0]"` and `"eq14"` read as on the command line), anything else
/// as its TOML literal.
pub fn set_literal(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.is_instance_of::<PyString>() {
        return value.extract();
    }
    Ok(match toml_value(value)? {
        toml::Value::Float(f) => float_literal(f),
        other => other.to_string(),
    })
}

/// A float as a TOML literal that reads back to the same number.
fn float_literal(f: f64) -> String {
    if f.is_nan() {
        "nan".into()
    } else if f.is_infinite() {
        if f > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{f:e}")
    }
}

#[pymethods]
impl PyScenario {
    /// The reference scenario (the paper's experiment).
    #[new]
    fn new() -> PyResult<Self> {
        Ok(Self { inner: dualarm_io::scenario::load(None, &[]).map_err(scenario_error)? })
    }

    /// The reference scenario (the same as ``Scenario()``).
    #[staticmethod]
    fn reference() -> PyResult<Self> {
        Self::new()
    }

    /// A scenario from (partial) TOML text laid over the reference; ``name``
    /// names it when the text sets no ``name``.
    #[staticmethod]
    #[pyo3(signature = (text, name=None))]
    fn from_toml(text: &str, name: Option<&str>) -> PyResult<Self> {
        Ok(Self { inner: dualarm_io::scenario::from_toml_str(text, name).map_err(scenario_error)? })
    }

    /// A scenario file (partial TOML laid over the reference), as ``dualarm run FILE``
    /// reads it; a file that sets no ``name`` is named after its stem.
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self { inner: dualarm_io::scenario::load_file(&path, &[]).map_err(scenario_error)? })
    }

    /// Changes one key, as ``--set KEY=VALUE`` does: ``key`` is a dotted path
    /// (``"controller.rbf.w0"``, ``"arms.left.links[1].mass"``), ``value`` a
    /// bool, number, string, sequence or dict; a string is read as the text after
    /// ``=`` (a TOML literal, else a string). Raises ScenarioError with the
    /// command line's message, leaving the scenario unchanged. Returns the
    /// scenario itself, so calls chain.
    fn set<'py>(mut slf: PyRefMut<'py, Self>, key: &str, value: &Bound<'py, PyAny>) -> PyResult<PyRefMut<'py, Self>> {
        let arg = format!("{key}={}", set_literal(value)?);
        dualarm_io::scenario::apply_set(&mut slf.inner, &arg).map_err(scenario_error)?;
        Ok(slf)
    }

    /// A copy of this scenario.
    fn copy(&self) -> Self {
        self.clone()
    }

    /// The fully resolved scenario as TOML (what a run folder's ``scenario.toml`` holds).
    fn to_toml(&self) -> String {
        dualarm_io::scenario::to_toml(&self.inner)
    }

    /// The scenario's name (output folders are named after it).
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Validates the scenario as ``dualarm check`` does (every range, the
    /// planned path reachable with the grasp); raises ScenarioError if it would not run.
    fn check(&self) -> PyResult<()> {
        crate::convert::prepare(&self.inner).map(drop)
    }

    fn __repr__(&self) -> String {
        format!("Scenario(name={:?})", self.inner.name)
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    fn __getstate__(&self) -> String {
        self.to_toml()
    }

    fn __setstate__(&mut self, state: &str) -> PyResult<()> {
        self.inner = dualarm_io::scenario::from_toml_str(state, None).map_err(scenario_error)?;
        Ok(())
    }
}
