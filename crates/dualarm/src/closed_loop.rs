//! Plant + controller + reference as one [`System`]: the state vector is the
//! plant's state followed by the controller's (Ŵ, σ̂₀), so the adaptive
//! states are integrated with the plant and the controller is evaluated at
//! every integration stage (docs/model.md#integration-and-the-closed-loop).

use crate::control::{ControlOutputs, Controller};
use crate::error::SimError;
use crate::model::GraspKinematics;
use crate::plant::stiff::{StiffForces, StiffSolve};
use crate::plant::{Plant, PlantOutputs};
use crate::sim::{LinearlyImplicit, System};
use crate::trajectory::{Path, Reference};

/// Everything computed at the last evaluation of the closed loop.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepOutputs {
    /// Time, s.
    pub t: f64,
    /// The measured kinematic state (z, ż, q, q̇, J, A, σ_min).
    pub kin: GraspKinematics,
    /// The reference z_d, ż_d, z̈_d.
    pub reference: Reference,
    /// τ, F_z^d, F^d, ‖Ŵ‖, σ̂₀.
    pub control: ControlOutputs,
    /// Contact wrenches, resultant, z̈.
    pub plant: PlantOutputs,
}

/// The closed loop.
#[derive(Debug, Clone)]
pub struct ClosedLoop<P, C> {
    /// The plant.
    pub plant: P,
    /// The controller.
    pub controller: C,
    /// The planned path.
    pub trajectory: Path,
    plant_dim: usize,
    /// The outputs of the last evaluation, written in place (no copy of the
    /// ~1 kB record per evaluation); meaningful only when `last_valid`.
    last: StepOutputs,
    last_valid: bool,
    /// The factorised stiff part of the plant for a linearly implicit step (None: J = 0).
    stiff: Option<StiffSolve>,
    /// The stiff forces J was made of, and the g of `stiff` (None: not prepared yet).
    stiff_forces: Option<(Option<StiffForces>, f64)>,
}

impl<P: Plant, C: Controller> ClosedLoop<P, C> {
    /// Connects `plant`, `controller` and `trajectory`.
    pub fn new(plant: P, controller: C, trajectory: impl Into<Path>) -> Self {
        let plant_dim = plant.state_dim();
        Self { plant, controller, trajectory: trajectory.into(), plant_dim, last: StepOutputs::default(), last_valid: false, stiff: None, stiff_forces: None }
    }

    /// Length of the plant's part of the state.
    pub fn plant_dim(&self) -> usize {
        self.plant_dim
    }

    /// The initial closed-loop state: the plant at rest at `z0`, the controller at its initial state.
    pub fn initial_state(&self, z0: &nalgebra::Vector3<f64>) -> Result<Vec<f64>, SimError> {
        let mut x = vec![0.0; self.dim()];
        let (xp, xc) = x.split_at_mut(self.plant_dim);
        self.plant.initial_state(z0, xp)?;
        self.controller.initial_state(xc);
        Ok(x)
    }

    /// The outputs of the last evaluation (None before the first, and after a
    /// failed one).
    pub fn outputs(&self) -> Option<&StepOutputs> {
        self.last_valid.then_some(&self.last)
    }

    /// The outputs record, marked valid, for a loop that evaluates plant and
    /// controller itself and fills it in ([`crate::sampled_loop`]).
    pub fn outputs_mut(&mut self) -> &mut StepOutputs {
        self.last_valid = true;
        &mut self.last
    }
}

impl<P: Plant, C: Controller> ClosedLoop<P, C> {
    /// One evaluation: measure, reference, `control` (the controller's law at
    /// this evaluation: [`Controller::control`], or a stepper's own form of
    /// it), then the plant. Returns whether the object is held; when it is not,
    /// the controller, which sees the object's pose, lets go (τ = 0) and stops
    /// adapting (its rates zero), and the run goes on with the arms limp and the
    /// object falling; its outputs stay in the record.
    pub fn evaluate_with<F>(&mut self, t: f64, x: &[f64], dxdt: &mut [f64], control: F) -> Result<bool, SimError>
    where
        F: FnOnce(&mut C, &GraspKinematics, &Reference, &[f64], &mut [f64]) -> ControlOutputs,
    {
        let (xp, xc) = x.split_at(self.plant_dim);
        let (dxp, dxc) = dxdt.split_at_mut(self.plant_dim);
        self.last_valid = false;
        let out = &mut self.last;
        out.t = t;
        let held = self.plant.measure(t, xp, &mut out.kin)?;
        out.reference = self.trajectory.at(t);
        out.control = control(&mut self.controller, &out.kin, &out.reference, xc, dxc);
        if !held {
            out.control.tau = nalgebra::Vector6::zeros();
            dxc.fill(0.0);
        }
        out.plant = PlantOutputs::default();
        self.plant.derivative(t, xp, &out.kin, &out.control.tau, dxp, &mut out.plant)?;
        self.last_valid = true;
        Ok(held)
    }
}

impl<P: Plant, C: Controller> System for ClosedLoop<P, C> {
    fn dim(&self) -> usize {
        self.plant_dim + self.controller.state_dim()
    }

    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError> {
        self.evaluate_with(t, x, dxdt, |c, kin, r, xc, dxc| c.control(t, kin, r, xc, dxc)).map(drop)
    }
}

/// J holds the plant's stiff forces only ([`Plant::stiff_forces`]); the
/// controller's states and its feedback are treated explicitly.
impl<P: Plant, C: Controller> LinearlyImplicit for ClosedLoop<P, C> {
    fn prepare_implicit(&mut self, _t: f64, x: &[f64], g: f64) -> Result<(), SimError> {
        let forces = self.plant.stiff_forces(&x[..self.plant_dim]);
        self.stiff = forces.and_then(|f| f.factorise(g));
        self.stiff_forces = Some((forces, g));
        Ok(())
    }

    fn solve_implicit(&self, f: &mut [f64]) {
        if let Some(s) = &self.stiff {
            s.solve(&mut f[..self.plant_dim]);
        }
    }

    fn refactorise(&mut self, g: f64) -> Result<bool, SimError> {
        match &mut self.stiff_forces {
            None => Ok(false),
            Some((_, last)) if *last == g => Ok(true),
            Some((forces, last)) => {
                self.stiff = forces.and_then(|f| f.factorise(g));
                *last = g;
                Ok(true)
            }
        }
    }

    /// The plant's entries as the plant scales them ([`Plant::error_scale`]);
    /// the controller's states are left out (slow next to the pads, and Ŵ is
    /// carried in factored form by the stepper that uses this).
    fn error_scale(&self, scale: &mut [f64]) {
        let (p, c) = scale.split_at_mut(self.plant_dim);
        self.plant.error_scale(p);
        c.fill(0.0);
    }
}
