//! `dualarm.Model`: the scenario's physical model (the plant's masses), for
//! checks against other engines and for users' own controllers.

use dualarm::model::DualArm;
use nalgebra::Vector3;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;

use crate::arrays::{array, fixed};
use crate::errors::{scenario_error, simulation_error};
use crate::scenario::PyScenario;

/// The scenario's dual-arm model: arm dynamics, kinematics and the object
/// (docs/model.md#the-arm-model). Joint vectors have 6 entries, arm 1's three
/// joints then arm 2's.
#[pyclass(module = "dualarm", name = "Model", frozen)]
pub struct PyModel {
    model: DualArm,
}

fn split(q: [f64; 6]) -> [Vector3<f64>; 2] {
    [Vector3::new(q[0], q[1], q[2]), Vector3::new(q[3], q[4], q[5])]
}

#[pymethods]
impl PyModel {
    /// The plant's model of ``scenario`` (its true masses, not the controller's nominal ones).
    #[new]
    fn new(scenario: &PyScenario) -> PyResult<Self> {
        let model = scenario.inner.dual_arm().map_err(|e| scenario_error(dualarm_io::ConfigError::Invalid(e.to_string())))?;
        Ok(Self { model })
    }

    /// The arms' mass matrices H_1(q_1), H_2(q_2) as one block-diagonal 6 × 6 array, kg m².
    fn mass_matrix<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let q = split(fixed::<6>(q, "q")?);
        let mut h = [0.0; 36];
        for i in 0..2 {
            let m = self.model.arms[i].mass_matrix(&q[i]);
            for r in 0..3 {
                for c in 0..3 {
                    h[(3 * i + r) * 6 + 3 * i + c] = m[(r, c)];
                }
            }
        }
        Ok(array(py, &h).reshape((6, 6))?.into_any())
    }

    /// The arms' gravity torques G(q) (6), N m.
    fn gravity_torque<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = split(fixed::<6>(q, "q")?);
        let g: Vec<f64> = (0..2).flat_map(|i| self.model.arms[i].gravity_torque(&q[i]).iter().copied().collect::<Vec<_>>()).collect();
        Ok(array(py, &g))
    }

    /// The tips' poses (x, y, φ) of both arms, a 2 × 3 array (m, rad).
    fn tip_poses<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let q = split(fixed::<6>(q, "q")?);
        let t: Vec<f64> = (0..2).flat_map(|i| self.model.arms[i].tip_pose(&q[i]).iter().copied().collect::<Vec<_>>()).collect();
        Ok(array(py, &t).reshape((2, 3))?.into_any())
    }

    /// The contact points' poses (x, y, φ_i = θ + α_i) on the object at pose ``z``, 2 × 3 (m, rad).
    fn contact_poses<'py>(&self, py: Python<'py>, z: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let z = Vector3::from(fixed::<3>(z, "z")?);
        let t: Vec<f64> = (0..2).flat_map(|i| self.model.grasp.tip_pose(i, &z, dualarm::linalg::SinCos::of(z.z)).iter().copied().collect::<Vec<_>>()).collect();
        Ok(array(py, &t).reshape((2, 3))?.into_any())
    }

    /// The joint angles (6) that hold the object at pose ``z`` with the rigid
    /// grasp, on each arm's elbow branch; raises SimulationError when out of reach.
    fn joint_angles<'py>(&self, py: Python<'py>, z: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let z = Vector3::from(fixed::<3>(z, "z")?);
        let q = self.model.joint_angles(&z).map_err(simulation_error)?;
        let v: Vec<f64> = q.iter().flat_map(|v| v.iter().copied()).collect();
        Ok(array(py, &v))
    }

    /// The object's mass M, kg.
    #[getter]
    fn object_mass(&self) -> f64 {
        self.model.object.mass()
    }

    /// The object's moment of inertia J about its centre, kg m².
    #[getter]
    fn object_inertia(&self) -> f64 {
        self.model.object.inertia()
    }

    /// g, m/s² (along −y).
    #[getter]
    fn gravity(&self) -> f64 {
        self.model.object.gravity()
    }
}
