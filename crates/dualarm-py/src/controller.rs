//! `dualarm.Controller`: the scenario's controller (the paper's, eq. 19, or a
//! baseline) as an object stepped at the control rate, as an embedded
//! implementation runs it (docs/model.md#sampled-control-and-sensors).

use dualarm::control::discrete::DiscreteController;
use dualarm::control::Controller as _;
use dualarm::experiment::AnyController;
use dualarm::model::{DualArm, GraspKinematics};
use dualarm::sensors::{measurement_kinematics, Measurement};
use nalgebra::Vector3;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{array, fixed, write_out};
use crate::errors::simulation_error;
use crate::scenario::PyScenario;

/// The scenario's controller, stepped every control period.
///
/// ``step(t, q, qdot, z, zdot)`` returns the six joint torques τ (N m, arm
/// 1's three joints, then arm 2's) at time ``t`` for the measured joint angles
/// ``q`` (6), joint rates ``qdot`` (6), object pose ``z = (x, y, θ)`` and
/// velocity ``zdot``, then advances the controller's state (Ŵ, σ̂₀) one
/// forward-Euler step of the control period, as ``dualarm run`` does with
/// ``controller.rate`` set. The measurement becomes the controller's
/// kinematics as the library's sensors make it: J_i from ``q``, the grasp
/// maps from ``z``, and the joint rates the rigid grasp implies, ``q̇ = A ż``
/// (the controllers are designed for it), so ``qdot`` is checked (6 finite
/// values) but does not enter. With ``out=`` (a float64 array of 6)
/// nothing is allocated per call.
///
/// The state is readable and settable (``state``, ``w_hat``, ``sigma0_hat``),
/// and a Controller pickles (scenario and state), so it can be sent to worker
/// processes and continues identically.
#[pyclass(module = "dualarm", name = "Controller")]
pub struct PyController {
    scenario: dualarm::Scenario,
    model: DualArm,
    sigma_threshold: f64,
    inner: DiscreteController<AnyController>,
    /// Workspace: the kinematics of the last measurement.
    kin: GraspKinematics,
}

impl PyController {
    fn build(scenario: &dualarm::Scenario) -> PyResult<Self> {
        let ex = crate::convert::prepare(scenario)?;
        Ok(Self {
            scenario: scenario.clone(),
            model: ex.model.clone(),
            sigma_threshold: scenario.plant.sigma_min,
            inner: ex.discrete_controller(),
            kin: GraspKinematics::default(),
        })
    }

    /// τ at the measurement, and the state advanced.
    pub fn tau(&mut self, t: f64, q: [f64; 6], q_dot: [f64; 6], z: [f64; 3], z_dot: [f64; 3]) -> PyResult<[f64; 6]> {
        let m = Measurement {
            q: [Vector3::new(q[0], q[1], q[2]), Vector3::new(q[3], q[4], q[5])],
            q_dot: [Vector3::new(q_dot[0], q_dot[1], q_dot[2]), Vector3::new(q_dot[3], q_dot[4], q_dot[5])],
            z: Vector3::from(z),
            z_dot: Vector3::from(z_dot),
        };
        measurement_kinematics(&self.model, &m, self.sigma_threshold, &mut self.kin).map_err(|e| simulation_error(format!("at t = {t} s: {e}")))?;
        let out = self.inner.step(t, &self.kin);
        let mut tau = [0.0; 6];
        tau.copy_from_slice(out.tau.as_slice());
        Ok(tau)
    }
}

#[pymethods]
impl PyController {
    /// The controller of ``scenario`` (``controller.kind``, its gains and
    /// network, the nominal model), at its initial state. Raises ScenarioError
    /// for a scenario that would not run.
    #[new]
    fn new(scenario: &PyScenario) -> PyResult<Self> {
        Self::build(&scenario.inner)
    }

    /// τ (6) for the measurement at ``t``; then the state advances one
    /// control period (class docs). ``out``: a float64 array of 6 to write τ into.
    #[pyo3(signature = (t, q, qdot, z, zdot, out=None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        z: &Bound<'py, PyAny>,
        zdot: &Bound<'py, PyAny>,
        out: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        if !t.is_finite() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!("t = {t}: expected a finite time in s")));
        }
        let q = fixed::<6>(q, "q")?;
        let q_dot = fixed::<6>(qdot, "qdot")?;
        let z = fixed::<3>(z, "z")?;
        let z_dot = fixed::<3>(zdot, "zdot")?;
        let tau = self.tau(t, q, q_dot, z, z_dot)?;
        write_out(py, &tau, out)
    }

    /// Back to the initial state (Ŵ(0), σ̂₀(0)).
    fn reset(&mut self) -> PyResult<()> {
        let fresh = Self::build(&self.scenario)?;
        self.inner = fresh.inner;
        Ok(())
    }

    /// The control period T, s (1/``controller.rate``, or ``sim.dt`` without one).
    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }

    /// The whole state: Ŵ (nodes × 6, row-major) if the controller has the
    /// network, then σ̂₀ = (M̂, Ĵ) if it has the object model. A copy; assign to set it.
    #[getter]
    fn get_state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(py, self.inner.state())
    }

    #[setter]
    fn set_state(&mut self, state: Vec<f64>) -> PyResult<()> {
        self.inner.set_state(&state).map_err(crate::errors::value_error)
    }

    /// Ŵ as a (nodes, 6) array (a copy; empty without the network). Assign to set it.
    #[getter]
    fn get_w_hat<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let w = self.inner.w_hat();
        array(py, w).reshape((w.len() / 6, 6)).map(|a| a.into_any())
    }

    #[setter]
    fn set_w_hat(&mut self, w_hat: &Bound<'_, PyAny>) -> PyResult<()> {
        let flat: Vec<f64> = match w_hat.call_method0("ravel") {
            Ok(r) => r.extract()?,
            Err(_) => w_hat.extract()?,
        };
        self.inner.set_w_hat(&flat).map_err(crate::errors::value_error)
    }

    /// σ̂₀ = (M̂, Ĵ) (a copy), or None for a controller without the object model. Assign to set it.
    #[getter]
    fn get_sigma0_hat<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.sigma0_hat().map(|s| array(py, s.as_slice()))
    }

    #[setter]
    fn set_sigma0_hat(&mut self, s: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = fixed::<2>(s, "sigma0_hat")?;
        self.inner.set_sigma0_hat(nalgebra::Vector2::new(v[0], v[1])).map_err(crate::errors::value_error)
    }

    /// ‖Ŵ‖ (Frobenius), 0 without the network.
    #[getter]
    fn w_hat_norm(&self) -> f64 {
        self.inner.controller().weight_norm(self.inner.state())
    }

    /// The scenario.
    #[getter]
    fn scenario(&self) -> PyScenario {
        PyScenario { inner: self.scenario.clone() }
    }

    fn __getnewargs__(&self) -> (PyScenario,) {
        (PyScenario { inner: self.scenario.clone() },)
    }

    fn __getstate__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, [self.inner.state().to_vec()])
    }

    fn __setstate__(&mut self, state: &Bound<'_, PyTuple>) -> PyResult<()> {
        let s: Vec<f64> = state.get_item(0)?.extract()?;
        self.inner.set_state(&s).map_err(crate::errors::scenario_error)
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller(scenario={:?}, kind={:?}, period={})",
            self.scenario.name,
            dualarm_io::scenario::enum_name(&self.scenario.controller.kind),
            self.inner.period()
        )
    }
}
