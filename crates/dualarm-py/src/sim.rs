//! `dualarm.Sim`: the scenario's plant as a step-wise environment for a
//! user's own controller: each `step(tau)` holds τ over one control period
//! (RK4 sub-steps of `sim.dt`, docs/model.md#sampled-control-and-sensors), and
//! every period becomes a row of the run, so the end is the same run folder
//! `dualarm run` writes.

use dualarm::closed_loop::StepOutputs;
use dualarm::control::ControlOutputs;
use dualarm::experiment::AnyPlant;
use dualarm::record::Sample;
use dualarm::sim::sampled::{Observation, PlantStepper};
use dualarm::trajectory::Path;
use dualarm::GraspKinematics;
use dualarm::SimError;
use nalgebra::Vector6;
use numpy::PyArrayMethods;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{array, fixed};
use crate::errors::simulation_error;
use crate::run::PyRun;
use crate::scenario::PyScenario;

/// The scenario's plant, stepped one control period at a time under a held τ.
///
/// ``reset()`` puts it at the scenario's start and returns the observation;
/// ``step(tau)`` holds the six joint torques ``tau`` (N m) over one control
/// period and returns the observation at its end: a dict with ``t``, ``q``
/// (6), ``qdot`` (6), ``z`` (3), ``zdot`` (3), ``wrench`` (2 × 3: each contact's
/// f_i, λ_i, μ_i on the object), ``held`` (bool), and the planned path's
/// ``z_d``, ``zdot_d``, ``zddot_d`` at ``t``. ``result()`` gives the Run of the
/// periods so far (``.write(dir)`` makes the run folder ``dualarm report`` reads).
#[pyclass(module = "dualarm", name = "Sim")]
pub struct PySim {
    scenario: dualarm::Scenario,
    stepper: PlantStepper<AnyPlant>,
    trajectory: Path,
    x0: Vec<f64>,
    x: Vec<f64>,
    k: usize,
    planned: usize,
    samples: Vec<Sample>,
    error: Option<SimError>,
    controller_name: String,
    /// The torque held over the last period (the end sample's τ).
    last_tau: Vector6<f64>,
}

impl PySim {
    fn t(&self) -> f64 {
        self.k as f64 * self.stepper.period()
    }

    fn observation<'py>(&self, py: Python<'py>, o: &Observation) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let q: Vec<f64> = o.q.iter().flat_map(|v| v.iter().copied()).collect();
        let q_dot: Vec<f64> = o.q_dot.iter().flat_map(|v| v.iter().copied()).collect();
        let w: Vec<f64> = o.wrench.iter().flat_map(|w| [w.f, w.lambda, w.n]).collect();
        let r = self.trajectory.at(o.t);
        d.set_item("t", o.t)?;
        d.set_item("q", array(py, &q))?;
        d.set_item("qdot", array(py, &q_dot))?;
        d.set_item("z", array(py, o.z.as_slice()))?;
        d.set_item("zdot", array(py, o.z_dot.as_slice()))?;
        d.set_item("wrench", array(py, &w).reshape((2, 3))?)?;
        d.set_item("held", o.held)?;
        d.set_item("z_d", array(py, r.z.as_slice()))?;
        d.set_item("zdot_d", array(py, r.z_dot.as_slice()))?;
        d.set_item("zddot_d", array(py, r.z_ddot.as_slice()))?;
        Ok(d)
    }
}

impl PySim {
    /// The sample at `t_now` under the last held τ (the end of the periods so far).
    fn end_sample(&mut self) -> PyResult<Sample> {
        let t = self.t();
        let kin = GraspKinematics::measured(self.stepper.plant(), t, &self.x).map_err(simulation_error)?;
        let reference = self.trajectory.at(t);
        let tau = self.last_tau;
        let plant = *self.stepper.outputs_at(t, &self.x, &tau).map_err(simulation_error)?;
        let control = ControlOutputs::torque_only(tau);
        Ok(Sample::from_outputs(&StepOutputs { t, kin, reference, control, plant }, f64::NAN))
    }
}

#[pymethods]
impl PySim {
    /// The plant of ``scenario`` (rigid grasp or pads, ``plant.kind``) at its
    /// start. ``controller`` names the controller in the run's summary
    /// (default "python"). Raises ScenarioError for a scenario that would not run.
    #[new]
    #[pyo3(signature = (scenario, controller="python"))]
    fn new(scenario: &PyScenario, controller: &str) -> PyResult<Self> {
        let ex = crate::convert::prepare(&scenario.inner)?;
        let stepper = ex.plant_stepper();
        let x0 = ex.x0[..ex.system.plant_dim()].to_vec();
        Ok(Self {
            scenario: ex.scenario.clone(),
            trajectory: ex.system.trajectory,
            x: x0.clone(),
            x0,
            stepper,
            k: 0,
            planned: ex.steps,
            samples: Vec::with_capacity(ex.steps + 1),
            error: None,
            controller_name: controller.to_string(),
            last_tau: Vector6::zeros(),
        })
    }

    /// Back to the start (the recorded periods are dropped); returns the observation there.
    fn reset<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.x.copy_from_slice(&self.x0);
        self.k = 0;
        self.samples.clear();
        self.error = None;
        self.last_tau = Vector6::zeros();
        self.observe(py)
    }

    /// The observation now (under τ = 0 for the contact wrenches), without stepping.
    fn observe<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = self.stepper.observe(self.t(), &self.x, &Vector6::zeros()).map_err(simulation_error)?;
        self.observation(py, &o)
    }

    /// Holds ``tau`` (6 joint torques, N m) over one control period; returns the
    /// observation at its end. Raises SimulationError when the plant fails
    /// (an arm out of reach or singular); the periods before it stay in ``result()``.
    fn step<'py>(&mut self, py: Python<'py>, tau: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        if let Some(e) = &self.error {
            return Err(simulation_error(format!("the simulation has failed ({e}); call reset()")));
        }
        if self.k >= self.planned {
            return Err(simulation_error(format!(
                "the simulation is done: {} periods simulate sim.duration = {} s; result() holds the run, reset() starts again",
                self.planned, self.scenario.sim.duration
            )));
        }
        let tau = Vector6::from(fixed::<6>(tau, "tau")?);
        let t = self.t();
        let kin = match GraspKinematics::measured(self.stepper.plant(), t, &self.x) {
            Ok(k) => k,
            Err(e) => {
                self.error = Some(e.clone());
                return Err(simulation_error(e));
            }
        };
        let reference = self.trajectory.at(t);
        let x = &mut self.x;
        let stepper = &mut self.stepper;
        // t_{k+1} = (k + 1) T exactly, as the library's loop counts time
        let t_next = (self.k + 1) as f64 * stepper.period();
        let result = py.detach(|| stepper.advance(t, x, &tau).and_then(|()| stepper.observe(t_next, x, &tau)));
        let control = ControlOutputs::torque_only(tau);
        let outputs = StepOutputs { t, kin, reference, control, plant: *self.stepper.start_outputs() };
        self.samples.push(Sample::from_outputs(&outputs, f64::NAN));
        match result {
            Ok(o) => {
                self.k += 1;
                self.last_tau = tau;
                self.observation(py, &o)
            }
            Err(e) => {
                self.error = Some(e.clone());
                Err(simulation_error(e))
            }
        }
    }

    /// Time now, s.
    #[getter]
    fn t_now(&self) -> f64 {
        self.t()
    }

    /// The control period, s (1/``controller.rate``, or ``sim.dt``).
    #[getter]
    fn period(&self) -> f64 {
        self.stepper.period()
    }

    /// Periods in ``sim.duration``.
    #[getter]
    fn steps(&self) -> usize {
        self.planned
    }

    /// Whether ``sim.duration`` has been simulated.
    #[getter]
    fn done(&self) -> bool {
        self.k >= self.planned || self.error.is_some()
    }

    /// The run of the periods so far: a Run (``summary``, ``timeseries``,
    /// ``write(dir)``), its controller named as given to Sim(). As ``dualarm
    /// run`` records, k periods give k + 1 rows: one at the start of each
    /// period and one at ``t_now``, the end (its τ is the one held over the
    /// last period; no end row after a failure).
    fn result(&mut self) -> PyResult<PyRun> {
        let mut samples = self.samples.clone();
        if self.error.is_none() {
            samples.push(self.end_sample()?);
        }
        Ok(PyRun {
            run: dualarm_study::run::RecordedRun::from_samples(self.scenario.clone(), samples, self.k, self.error.clone(), 0.0),
            controller: Some(self.controller_name.clone()),
        })
    }

    fn __repr__(&self) -> String {
        format!("Sim(scenario={:?}, t={}, period={})", self.scenario.name, self.t(), self.stepper.period())
    }
}
