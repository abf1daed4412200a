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

    /// One step, handing `(t, x)` to `observer` right after the first stage
    /// (the system's outputs then describe the start of the step).
    pub fn step_observed<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64, observer: &mut O) -> Result<(), SimError> {
        let n = x.len();
        debug_assert_eq!(n, self.k1.len());
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        let h2 = 0.5 * dt;
        for i in 0..n {
            self.tmp[i] = x[i] + h2 * self.k1[i];
        }
        system.derivative(t + h2, &self.tmp, &mut self.k2)?;
        for i in 0..n {
            self.tmp[i] = x[i] + h2 * self.k2[i];
        }
        system.derivative(t + h2, &self.tmp, &mut self.k3)?;
        for i in 0..n {
            self.tmp[i] = x[i] + dt * self.k3[i];
        }
        system.derivative(t + dt, &self.tmp, &mut self.k4)?;
        let h6 = dt / 6.0;
        for i in 0..n {
            x[i] += h6 * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
        Ok(())
    }
}
