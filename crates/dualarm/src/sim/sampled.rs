//! The plant alone, advanced one control period under a held torque
//! (zero-order hold; docs/model.md, *Sampled control and sensors*): RK4
//! sub-steps of `sim.dt` with τ constant, no controller inside the period.
//! This is the plant half of a sampled-data loop, and what a front end that
//! runs its own controller calls (Python's `Sim.step(tau)`).

use nalgebra::{Vector3, Vector6};

use super::rk4::Rk4;
use super::step::Step;
use super::System;
use crate::error::SimError;
use crate::model::GraspKinematics;
use crate::plant::{ContactWrench, Plant, PlantOutputs};

/// What the plant shows at one instant: the true state a sensor would read,
/// and the contact wrenches under the torque held there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// Time, s.
    pub t: f64,
    /// Joint angles q_i of each arm, rad.
    pub q: [Vector3<f64>; 2],
    /// Joint rates q̇_i, rad/s.
    pub q_dot: [Vector3<f64>; 2],
    /// Object pose z = (x, y, θ), m and rad.
    pub z: Vector3<f64>,
    /// Object velocity ż, m/s and rad/s.
    pub z_dot: Vector3<f64>,
    /// Each contact's wrench on the object (f_i, λ_i, μ_i), N and N m.
    pub wrench: [ContactWrench; 2],
    /// Whether the object is still held (always on the rigid grasp).
    pub held: bool,
}

/// A plant driven by a torque held constant: `ẋ = f(t, x, τ)` as a [`System`].
#[derive(Debug, Clone)]
pub struct HeldTorque<P> {
    /// The plant.
    pub plant: P,
    /// τ, N m (arm 1's three joints, then arm 2's).
    pub tau: Vector6<f64>,
    kin: GraspKinematics,
    held: bool,
    out: PlantOutputs,
}

impl<P: Plant> System for HeldTorque<P> {
    fn dim(&self) -> usize {
        self.plant.state_dim()
    }
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError> {
        self.held = self.plant.measure(t, x, &mut self.kin)?;
        self.out = PlantOutputs::default();
        self.plant.derivative(t, x, &self.kin, &self.tau, dxdt, &mut self.out)
    }
}

/// Advances a plant by whole control periods under a held τ.
#[derive(Debug, Clone)]
pub struct PlantStepper<P> {
    system: HeldTorque<P>,
    rk: Rk4,
    dt: f64,
    substeps: usize,
    /// The plant's outputs at the start of the last period (its first RK4 stage).
    start: PlantOutputs,
    scratch: Vec<f64>,
}

impl<P: Plant> PlantStepper<P> {
    /// A stepper of `plant` with `step.substeps` RK4 steps of `step.dt` per period.
    pub fn new(plant: P, step: Step) -> Self {
        let n = plant.state_dim();
        Self {
            system: HeldTorque { plant, tau: Vector6::zeros(), kin: GraspKinematics::default(), held: true, out: PlantOutputs::default() },
            rk: Rk4::new(n),
            dt: step.dt,
            substeps: step.substeps.max(1),
            start: PlantOutputs::default(),
            scratch: vec![0.0; n],
        }
    }

    /// The plant.
    pub fn plant(&self) -> &P {
        &self.system.plant
    }
    /// RK4 sub-step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Sub-steps per period.
    pub fn substeps(&self) -> usize {
        self.substeps
    }
    /// The control period, s: `substeps × dt`.
    pub fn period(&self) -> f64 {
        self.substeps as f64 * self.dt
    }
    /// The plant's outputs (contact wrenches, z̈, slip, held) at the start of
    /// the last period, under the torque held on it.
    pub fn start_outputs(&self) -> &PlantOutputs {
        &self.start
    }

    /// Advances the plant state `x` from `t` over one period with `tau` held.
    /// Sub-step j starts at `t + j dt` (no accumulated rounding). On a failure
    /// `x` holds the last good sub-step.
    pub fn advance(&mut self, t: f64, x: &mut [f64], tau: &Vector6<f64>) -> Result<(), SimError> {
        self.advance_observed(t, x, tau, |_| {})
    }

    /// [`PlantStepper::advance`], handing the plant's outputs at the start of
    /// the period (its first RK4 stage, under `tau`) to `on_start`.
    pub fn advance_observed(&mut self, t: f64, x: &mut [f64], tau: &Vector6<f64>, mut on_start: impl FnMut(&PlantOutputs)) -> Result<(), SimError> {
        self.system.tau = *tau;
        let start = &mut self.start;
        let mut first = true;
        let mut keep = |_t: f64, _x: &[f64], s: &HeldTorque<P>| {
            if first {
                *start = s.out;
                on_start(&s.out);
                first = false;
            }
        };
        for j in 0..self.substeps {
            self.rk.step_observed(&mut self.system, t + j as f64 * self.dt, x, self.dt, &mut keep)?;
        }
        Ok(())
    }

    /// The plant's outputs at `(t, x)` under `tau` (one evaluation, no step).
    pub fn outputs_at(&mut self, t: f64, x: &[f64], tau: &Vector6<f64>) -> Result<&PlantOutputs, SimError> {
        self.system.tau = *tau;
        let mut dx = std::mem::take(&mut self.scratch);
        let r = self.system.derivative(t, x, &mut dx);
        self.scratch = dx;
        r.map(|()| &self.system.out)
    }

    /// What the plant shows at `(t, x)` with `tau` held there (the contact
    /// wrenches depend on it); one evaluation of the plant, no step.
    pub fn observe(&mut self, t: f64, x: &[f64], tau: &Vector6<f64>) -> Result<Observation, SimError> {
        self.system.tau = *tau;
        let mut dx = std::mem::take(&mut self.scratch);
        let r = self.system.derivative(t, x, &mut dx);
        self.scratch = dx;
        r?;
        let kin = &self.system.kin;
        let (q, q_dot) = self.system.plant.joint_state(x, kin);
        Ok(Observation { t, q, q_dot, z: kin.z, z_dot: kin.z_dot, wrench: self.system.out.wrench, held: self.system.out.held && self.system.held })
    }

    /// One period: [`PlantStepper::advance`], then the observation at its end
    /// `t + period` under the same τ.
    pub fn step(&mut self, t: f64, x: &mut [f64], tau: &Vector6<f64>) -> Result<Observation, SimError> {
        self.advance(t, x, tau)?;
        self.observe(t + self.period(), x, tau)
    }
}
