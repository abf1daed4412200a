//! A controller run at a fixed rate, as an embedded implementation would run
//! it (docs/model.md, *Sampled control and sensors*): at t_k = k T it reads
//! the measurement, samples the reference, computes τ_k and the rates of its
//! states, and advances the states (Ŵ, σ̂₀) by one forward-Euler step,
//! `x_c ← x_c + T ẋ_c`, followed by the update law's projection if it has one.
//! τ_k is meant to be held on [t_k, t_k + T) ([`crate::sim::sampled::PlantStepper`]).

use nalgebra::Vector2;

use super::{ControlOutputs, Controller};
use crate::error::ParamError;
use crate::model::GraspKinematics;
use crate::trajectory::{Path, Reference};

/// A controller with its own state, stepped at period T.
#[derive(Debug, Clone)]
pub struct DiscreteController<C> {
    controller: C,
    trajectory: Path,
    period: f64,
    state: Vec<f64>,
    rate: Vec<f64>,
    reference: Reference,
}

impl<C: Controller> DiscreteController<C> {
    /// `controller` run every `period` s along `trajectory`, from its initial state.
    pub fn new(controller: C, trajectory: impl Into<Path>, period: f64) -> Self {
        let n = controller.state_dim();
        let mut state = vec![0.0; n];
        controller.initial_state(&mut state);
        Self { controller, trajectory: trajectory.into(), period, state, rate: vec![0.0; n], reference: Reference::default() }
    }

    /// T, s.
    pub fn period(&self) -> f64 {
        self.period
    }
    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }
    /// The planned path.
    pub fn trajectory(&self) -> &Path {
        &self.trajectory
    }

    /// τ_k at `t` from the measurement `kin`, the reference sampled at `t`;
    /// then the states advance one Euler step (unless `adapt` is false: a
    /// frozen update, for a saturated drive or a released object).
    pub fn step_with(&mut self, t: f64, kin: &GraspKinematics, adapt: bool) -> ControlOutputs {
        let out = self.evaluate(t, kin);
        if adapt {
            self.advance_states();
        }
        out
    }

    /// [`DiscreteController::step_with`] with adaptation on.
    pub fn step(&mut self, t: f64, kin: &GraspKinematics) -> ControlOutputs {
        self.step_with(t, kin, true)
    }

    /// The control law alone at `t`: τ and the states' rates (into
    /// [`DiscreteController::rate`]), the states unchanged.
    pub fn evaluate(&mut self, t: f64, kin: &GraspKinematics) -> ControlOutputs {
        self.reference = self.trajectory.at(t);
        self.controller.control(t, kin, &self.reference, &self.state, &mut self.rate)
    }

    /// The reference of the last evaluation, sampled at its t_k.
    pub fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The Euler step `x_c ← x_c + T ẋ_c` with the rates of the last
    /// evaluation, then the update law's projection.
    pub fn advance_states(&mut self) {
        let h = self.period;
        for (x, r) in self.state.iter_mut().zip(&self.rate) {
            *x += h * r;
        }
        self.controller.project_state(&mut self.state);
    }

    /// The whole controller state (Ŵ row-major, then σ̂₀ if it has an object model).
    pub fn state(&self) -> &[f64] {
        &self.state
    }
    /// The rates ẋ_c of the last evaluation.
    pub fn rate(&self) -> &[f64] {
        &self.rate
    }
    /// Replaces the whole state (same length as [`DiscreteController::state`]).
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), ParamError> {
        if state.len() != self.state.len() {
            return Err(ParamError::new("controller state", format!("{} values", state.len()), format!("{} values", self.state.len())));
        }
        finite_all("state", state)?;
        self.state.copy_from_slice(state);
        Ok(())
    }
    /// Ŵ (m×6, row-major; empty without a network).
    pub fn w_hat(&self) -> &[f64] {
        &self.state[..self.controller.weight_count()]
    }
    /// Replaces Ŵ.
    pub fn set_w_hat(&mut self, w_hat: &[f64]) -> Result<(), ParamError> {
        let n = self.controller.weight_count();
        if w_hat.len() != n {
            return Err(ParamError::new("w_hat", format!("{} values", w_hat.len()), format!("{n} values (nodes x 6)")));
        }
        finite_all("w_hat", w_hat)?;
        self.state[..n].copy_from_slice(w_hat);
        Ok(())
    }
    /// σ̂₀ = (M̂, Ĵ), None without an object model.
    pub fn sigma0_hat(&self) -> Option<Vector2<f64>> {
        self.controller.sigma0_hat(&self.state)
    }
    /// Replaces σ̂₀ (an error without an object model, or when σ̂₀ is not a
    /// state of its own: a learning object law keeps its information instead).
    pub fn set_sigma0_hat(&mut self, sigma0: Vector2<f64>) -> Result<(), ParamError> {
        let n = self.controller.weight_count();
        if self.state.len() != n + 2 {
            return Err(ParamError::new(
                "sigma0_hat",
                "(M, J)",
                "a controller whose object model is the paper's eq. (17) (controller.kind paper or paper-no-nn, controller.object_law = \"paper\")",
            ));
        }
        finite_all("sigma0_hat", sigma0.as_slice())?;
        self.state[n] = sigma0.x;
        self.state[n + 1] = sigma0.y;
        Ok(())
    }
}

/// Refuses a value that is not finite, naming it with its index.
fn finite_all(name: &str, values: &[f64]) -> Result<(), ParamError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(ParamError::new(format!("{name}[{k}]"), values[k], "a finite number")),
        None => Ok(()),
    }
}
