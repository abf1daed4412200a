//! A linearly implicit two-stage Rosenbrock-type method for stiff systems:
//! ROS2 of Verwer, Spee, Blom and Hundsdorfer (SIAM J. Sci. Comput. 20, 1999),
//! L-stable, second order for any Jacobian approximation J (a W-method), with
//! `γ = 1 + 1/√2`:
//!
//! ```text
//! (I − γ h J) k₁ = f(t, x)
//! (I − γ h J) k₂ = f(t + h, x + h k₁) − 2 k₁
//! x(t + h) = x + (3/2) h k₁ + (1/2) h k₂
//! ```
//!
//! J is the system's own approximation of the stiff part of ∂f/∂x at the
//! step's start ([`LinearlyImplicit::prepare_implicit`]); with J = 0 the method is
//! Heun's (explicit trapezoidal) rule. Two evaluations and one factorisation a
//! step; preallocated buffers: after [`Ros2::new`] stepping never allocates.

use super::{LinearlyImplicit, Observer, System};
use crate::error::SimError;

/// γ = 1 + 1/√2.
pub const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

/// ROS2 stage buffers for a state of fixed length.
#[derive(Debug, Clone)]
pub struct Ros2 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    tmp: Vec<f64>,
}

impl Ros2 {
    /// Buffers for a state of length `dim`.
    pub fn new(dim: usize) -> Self {
        Self { k1: vec![0.0; dim], k2: vec![0.0; dim], tmp: vec![0.0; dim] }
    }

    /// One step `x(t) → x(t + dt)`.
    pub fn step<S: LinearlyImplicit>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64) -> Result<(), SimError> {
        self.step_observed(system, t, x, dt, &mut ())
    }

    /// Evaluates the system at `(t, x)` and hands it to `observer` without
    /// stepping (the end of a run: [`super::simulate_with`]).
    pub fn observe_at<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &[f64], observer: &mut O) -> Result<(), SimError> {
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        Ok(())
    }

    /// One step, handing `(t, x)` to `observer` right after the first evaluation.
    pub fn step_observed<S: LinearlyImplicit, O: Observer<S>>(
        &mut self,
        system: &mut S,
        t: f64,
        x: &mut [f64],
        dt: f64,
        observer: &mut O,
    ) -> Result<(), SimError> {
        debug_assert_eq!(x.len(), self.k1.len());
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        system.prepare_implicit(t, x, GAMMA * dt)?;
        system.solve_implicit(&mut self.k1);
        for ((o, x), k) in self.tmp.iter_mut().zip(x.iter()).zip(&self.k1) {
            *o = x + dt * k;
        }
        system.derivative(t + dt, &self.tmp, &mut self.k2)?;
        for (k2, k1) in self.k2.iter_mut().zip(&self.k1) {
            *k2 -= 2.0 * k1;
        }
        system.solve_implicit(&mut self.k2);
        let (h1, h2) = (1.5 * dt, 0.5 * dt);
        for ((x, k1), k2) in x.iter_mut().zip(&self.k1).zip(&self.k2) {
            *x += h1 * k1 + h2 * k2;
        }
        Ok(())
    }
}
