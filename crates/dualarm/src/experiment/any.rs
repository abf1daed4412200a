//! The plants and controllers a scenario can name, as enums that forward to
//! them (enum dispatch keeps the loop monomorphic), and the loops they make.

use nalgebra::{Vector3, Vector6};

use crate::closed_loop::ClosedLoop;
use crate::control::adaptive::AdaptiveController;
use crate::control::computed_torque::ComputedTorque;
use crate::control::{ControlOutputs, Controller, Passive};
use crate::error::SimError;
use crate::model::GraspKinematics;
use crate::plant::pad_plant::PadPlant;
use crate::plant::rigid::RigidGrasp;
use crate::plant::{Plant, PlantOutputs};
use crate::sampled_loop::SampledLoop;
use crate::trajectory::Reference;

/// Any plant a scenario can name (enum dispatch keeps the loop monomorphic).
#[derive(Debug, Clone)]
pub enum AnyPlant {
    /// The rigid grasp.
    Rigid(RigidGrasp),
    /// Finger pads with friction.
    Pads(PadPlant),
}

impl Plant for AnyPlant {
    fn state_dim(&self) -> usize {
        match self {
            AnyPlant::Rigid(p) => p.state_dim(),
            AnyPlant::Pads(p) => p.state_dim(),
        }
    }
    fn initial_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), SimError> {
        match self {
            AnyPlant::Rigid(p) => p.initial_state(z0, x),
            AnyPlant::Pads(p) => p.initial_state(z0, x),
        }
    }
    fn measure(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<bool, SimError> {
        match self {
            AnyPlant::Rigid(p) => p.measure(t, x, kin),
            AnyPlant::Pads(p) => p.measure(t, x, kin),
        }
    }
    fn stiff_forces(&self, x: &[f64]) -> Option<crate::plant::stiff::StiffForces> {
        match self {
            AnyPlant::Rigid(p) => p.stiff_forces(x),
            AnyPlant::Pads(p) => p.stiff_forces(x),
        }
    }
    fn error_scale(&self, scale: &mut [f64]) {
        match self {
            AnyPlant::Rigid(p) => p.error_scale(scale),
            AnyPlant::Pads(p) => p.error_scale(scale),
        }
    }
    fn derivative(&self, t: f64, x: &[f64], kin: &GraspKinematics, tau: &Vector6<f64>, dxdt: &mut [f64], out: &mut PlantOutputs) -> Result<(), SimError> {
        match self {
            AnyPlant::Rigid(p) => p.derivative(t, x, kin, tau, dxdt, out),
            AnyPlant::Pads(p) => p.derivative(t, x, kin, tau, dxdt, out),
        }
    }
    fn energy(&self, x: &[f64]) -> Result<f64, SimError> {
        match self {
            AnyPlant::Rigid(p) => p.energy(x),
            AnyPlant::Pads(p) => p.energy(x),
        }
    }
    fn joint_state(&self, x: &[f64], kin: &GraspKinematics) -> ([Vector3<f64>; 2], [Vector3<f64>; 2]) {
        match self {
            AnyPlant::Rigid(p) => p.joint_state(x, kin),
            AnyPlant::Pads(p) => p.joint_state(x, kin),
        }
    }
}

/// Any controller a scenario can name.
// one value per run, matched in the hot loop: kept inline, not boxed
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum AnyController {
    /// Eq. (19) or one of its reductions.
    Adaptive(AdaptiveController),
    /// Exact-model computed torque.
    ComputedTorque(ComputedTorque),
    /// τ = 0.
    Passive(Passive),
}

impl Controller for AnyController {
    fn state_dim(&self) -> usize {
        match self {
            AnyController::Adaptive(c) => c.state_dim(),
            AnyController::ComputedTorque(c) => c.state_dim(),
            AnyController::Passive(c) => c.state_dim(),
        }
    }
    fn initial_state(&self, x: &mut [f64]) {
        match self {
            AnyController::Adaptive(c) => c.initial_state(x),
            AnyController::ComputedTorque(c) => c.initial_state(x),
            AnyController::Passive(c) => c.initial_state(x),
        }
    }
    fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
        match self {
            AnyController::Adaptive(c) => c.control(t, kin, r, state, dstate),
            AnyController::ComputedTorque(c) => c.control(t, kin, r, state, dstate),
            AnyController::Passive(c) => c.control(t, kin, r, state, dstate),
        }
    }
    fn project_state(&self, state: &mut [f64]) {
        match self {
            AnyController::Adaptive(c) => c.project_state(state),
            AnyController::ComputedTorque(c) => c.project_state(state),
            AnyController::Passive(c) => c.project_state(state),
        }
    }
    fn weight_norm(&self, state: &[f64]) -> f64 {
        match self {
            AnyController::Adaptive(c) => c.weight_norm(state),
            AnyController::ComputedTorque(c) => c.weight_norm(state),
            AnyController::Passive(c) => c.weight_norm(state),
        }
    }
    fn sigma0_hat(&self, state: &[f64]) -> Option<nalgebra::Vector2<f64>> {
        match self {
            AnyController::Adaptive(c) => c.sigma0_hat(state),
            AnyController::ComputedTorque(c) => c.sigma0_hat(state),
            AnyController::Passive(c) => c.sigma0_hat(state),
        }
    }
    fn weight_count(&self) -> usize {
        match self {
            AnyController::Adaptive(c) => c.weight_count(),
            AnyController::ComputedTorque(c) => c.weight_count(),
            AnyController::Passive(c) => c.weight_count(),
        }
    }
}

/// The closed loop a scenario describes.
pub type Loop = ClosedLoop<AnyPlant, AnyController>;

/// The sampled-data loop a scenario with `controller.rate` describes.
pub type DigitalLoop = SampledLoop<AnyPlant, AnyController>;
