//! The classical fourth-order Runge–Kutta method with a fixed step and
//! preallocated stage buffers: after [`Rk4::new`], stepping never allocates.

use super::{Observer, Stage, System};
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
        if observer.wants_outputs() {
            system.complete_outputs(t, x);
        }
        observer.observe(t, x, system);
        Ok(())
    }

    /// One step, handing `(t, x)` to `observer` right after the first stage
    /// (the system's outputs then describe the start of the step). A system
    /// with a [`System::factored_block`] has that block advanced in factored
    /// form ([`Rk4::step_factored`]), every other entry as [`Rk4::step_full`] does.
    pub fn step_observed<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64, observer: &mut O) -> Result<(), SimError> {
        match system.factored_block() {
            Some(block) => self.step_factored(system, t, x, dt, observer, block),
            None => self.step_full(system, t, x, dt, observer),
        }
    }

    /// One step with every entry of the state integrated alike: the stage
    /// values `x + c h k` and the update `x + h/6 (k₁ + 2 (k₂ + k₃) + k₄)`
    /// formed over the whole vector.
    pub fn step_full<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &mut [f64], dt: f64, observer: &mut O) -> Result<(), SimError> {
        debug_assert_eq!(x.len(), self.k1.len());
        system.derivative(t, x, &mut self.k1)?;
        if observer.wants_outputs() {
            system.complete_outputs(t, x);
        }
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

    /// One step with the state's `block` in factored form
    /// (docs/model.md#integration-and-the-closed-loop): the block's stage
    /// values and rates are never formed here. Its rate at each stage is the
    /// rank-one `K_k = Γ h_k ξ_kᵀ`, which the system keeps
    /// ([`System::derivative_factored`]), and at the end the system applies
    /// `X + h/6 (K₁ + 2 (K₂ + K₃) + K₄)` ([`System::advance_factored`]). The
    /// same method as [`Rk4::step_full`], rounded differently; on the
    /// reference run's 300 network weights it spares forming 3 stage values and
    /// 4 rates of 300 entries each.
    pub fn step_factored<S: System, O: Observer<S>>(
        &mut self,
        system: &mut S,
        t: f64,
        x: &mut [f64],
        dt: f64,
        observer: &mut O,
        block: core::ops::Range<usize>,
    ) -> Result<(), SimError> {
        debug_assert_eq!(x.len(), self.k1.len());
        let (a, b) = (block.start, block.end);
        system.derivative_factored(t, x, &mut self.k1, Stage { index: 0, shift: 0.0 })?;
        if observer.wants_outputs() {
            system.complete_outputs(t, x);
        }
        observer.observe(t, x, system);
        let h2 = 0.5 * dt;
        // the stage state holds X_n in the block throughout
        self.tmp[a..b].copy_from_slice(&x[a..b]);
        let outside = |out: &mut [f64], x: &[f64], h: f64, k: &[f64]| {
            axpy(&mut out[..a], &x[..a], h, &k[..a]);
            axpy(&mut out[b..], &x[b..], h, &k[b..]);
        };
        outside(&mut self.tmp, x, h2, &self.k1);
        system.derivative_factored(t + h2, &self.tmp, &mut self.k2, Stage { index: 1, shift: h2 })?;
        outside(&mut self.tmp, x, h2, &self.k2);
        system.derivative_factored(t + h2, &self.tmp, &mut self.k3, Stage { index: 2, shift: h2 })?;
        outside(&mut self.tmp, x, dt, &self.k3);
        system.derivative_factored(t + dt, &self.tmp, &mut self.k4, Stage { index: 3, shift: dt })?;
        let h6 = dt / 6.0;
        combine(&mut x[..a], h6, &self.k1[..a], &self.k2[..a], &self.k3[..a], &self.k4[..a]);
        combine(&mut x[b..], h6, &self.k1[b..], &self.k2[b..], &self.k3[b..], &self.k4[b..]);
        system.advance_factored(&mut x[a..b], dt);
        Ok(())
    }
}

/// `out = x + h k`; zipped iterators let the loop vectorise.
fn axpy(out: &mut [f64], x: &[f64], h: f64, k: &[f64]) {
    for ((o, x), k) in out.iter_mut().zip(x).zip(k) {
        *o = x + h * k;
    }
}

/// `x += h6 (k₁ + 2 (k₂ + k₃) + k₄)`.
fn combine(x: &mut [f64], h6: f64, k1: &[f64], k2: &[f64], k3: &[f64], k4: &[f64]) {
    for ((((x, k1), k2), k3), k4) in x.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *x += h6 * (k1 + 2.0 * (k2 + k3) + k4);
    }
}
