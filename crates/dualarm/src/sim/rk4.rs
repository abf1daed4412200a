//! The classical fourth-order Runge–Kutta method with a fixed step and
//! preallocated stage buffers: after [`Rk4::new`], stepping never allocates.

use super::{Observer, System};
use crate::error::SimError;

/// RK4 stage buffers for a state of fixed length.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Buffers for a state of length `dim`.
    pub fn new(dim: usize) -> Self {
        Self { k1: vec![0.0; dim], k2: vec![0.0; dim], k3: vec![0.0; dim], k4: vec![0.0; dim], tmp: vec![0.0; dim] }
    }

    /// One step `x(t) → x(t + dt)`.
    pub fn step<S: System>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64) -> Result<(), SimError> {
        self.step_observed(system, t, x, dt, &mut ())
    }

    /// Evaluates the system at `(t, x)` and hands it to `observer`, without
    /// stepping: the last observation of a run, at its end.
    pub fn observe_at<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &[f64], observer: &mut O) -> Result<(), SimError> {
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        Ok(())
    }

    /// One step, handing `(t, x)` to `observer` right after the first stage
    /// (the system's outputs then describe the start of the step): the stage
    /// values `x + c h k` and the update `x + h/6 (k₁ + 2 (k₂ + k₃) + k₄)`.
    pub fn step_observed<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64, observer: &mut O) -> Result<(), SimError> {
        debug_assert_eq!(x.len(), self.k1.len());
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        let h2 = 0.5 * dt;
        axpy(&mut self.tmp, x, h2, &self.k1);
        system.derivative(t + h2, &self.tmp, &mut self.k2)?;
        axpy(&mut self.tmp, x, h2, &self.k2);
        system.derivative(t + h2, &self.tmp, &mut self.k3)?;
        axpy(&mut self.tmp, x, dt, &self.k3);
        system.derivative(t + dt, &self.tmp, &mut self.k4)?;
        combine(x, dt / 6.0, &self.k1, &self.k2, &self.k3, &self.k4);
        Ok(())
    }
}

/// `out = x + h k`; zipped iterators let the loop vectorise.
pub(crate) fn axpy(out: &mut [f64], x: &[f64], h: f64, k: &[f64]) {
    for ((o, x), k) in out.iter_mut().zip(x).zip(k) {
        *o = x + h * k;
    }
}

/// `x += h6 (k₁ + 2 (k₂ + k₃) + k₄)`.
pub(crate) fn combine(x: &mut [f64], h6: f64, k1: &[f64], k2: &[f64], k3: &[f64], k4: &[f64]) {
    for ((((x, k1), k2), k3), k4) in x.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *x += h6 * (k1 + 2.0 * (k2 + k3) + k4);
    }
}
