//! Computed torque with the exact model, a baseline (docs/model.md#baselines):
//! `τ = H_p (z̈_d + Λ ė) + C_p ż + G_p + K_s A s`, eq. (8)'s matrices from the
//! plant's own parameters. In closed loop `Aᵀ H_p ṡ = −Aᵀ K_s A s`: the
//! filtered error decays whatever the path.

use super::nominal::{force_map, nominal_torque, Variant};
use super::{joint_error, ControlOutputs, Controller, Gains, TrackingError};
use crate::model::{DualArm, GraspKinematics};
use crate::trajectory::Reference;

/// Exact-model computed torque.
#[derive(Debug, Clone)]
pub struct ComputedTorque {
    model: DualArm,
    gains: Gains,
}

impl ComputedTorque {
    /// `model` must be the plant's true model.
    pub fn new(model: DualArm, gains: Gains) -> Self {
        Self { model, gains }
    }
}

impl Controller for ComputedTorque {
    fn state_dim(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn control(&mut self, _t: f64, kin: &GraspKinematics, r: &Reference, _state: &[f64], _dstate: &mut [f64]) -> ControlOutputs {
        let g = &self.gains;
        let err = TrackingError::new(kin, r, &g.lambda);
        let theta = kin.theta_sin_cos;
        let grasp = &self.model.grasp;
        let jbt_epinv = force_map(&grasp.force_jacobian_t(theta, &kin.j), &grasp.grasp_matrix_pinv(theta));
        let a = r.z_ddot + g.lambda.component_mul(&err.e_dot);
        let tau = nominal_torque(&self.model, kin, &a, &kin.z_dot, Variant::Paper, &jbt_epinv) + g.ks.component_mul(&joint_error(kin, &err.s));
        ControlOutputs { tau, sigma0_hat: nalgebra::Vector2::new(self.model.object.mass(), self.model.object.inertia()), ..Default::default() }
    }
    fn project_state(&self, _state: &mut [f64]) {}
    fn weight_norm(&self, _state: &[f64]) -> f64 {
        0.0
    }
}
