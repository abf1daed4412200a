//! RK4 for the scenario's closed loop with the paper's network law, Ŵ carried
//! in factored form (docs/model.md#integration-and-the-closed-loop): one
//! concrete stepper that owns its stage scratch, chosen by
//! [`super::Experiment::run`]. Every other loop, and every loop of one's own,
//! takes the plain [`crate::sim::rk4::Rk4`].
//!
//! Under `dŴ/dt = Γ h ξᵀ` the rate of Ŵ at each RK4 stage is rank one and does
//! not read Ŵ. The stage's weights `Ŵ_n + c h K_{k−1}` enter the law only
//! through `Ŵᵀ h_k = Ŵ_nᵀ h_k + c h Γ (h_{k−1}·h_k) ξ_{k−1}`, so the step keeps
//! each stage's `(h_k, ξ_k)` ([`FactoredStages`]) and applies
//! `Ŵ_n + h/6 (K₁ + 2 (K₂ + K₃) + K₄)` once at the end: the same method as
//! [`crate::sim::rk4::Rk4`], rounded differently, without forming three stage
//! values and four rates of the 300 weights.

use core::ops::Range;

use super::{AnyController, Loop};
use crate::control::adaptive::{AdaptiveController, FactoredStages};
use crate::control::Controller;
use crate::error::SimError;
use crate::sim::rk4::{axpy, combine};
use crate::sim::{check_state_length, Observer, System};

/// The factored RK4 stepper of a [`Loop`] whose controller is the adaptive one
/// with the paper's network law ([`AdaptiveController::weights_rank_one`]).
#[derive(Debug, Clone)]
pub struct FactoredRk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
    stages: FactoredStages,
    /// Ŵ's entries in the state.
    weights: Range<usize>,
}

/// The adaptive controller of `system` when its weights' rate is rank one.
pub(super) fn rank_one(system: &Loop) -> Option<&AdaptiveController> {
    match &system.controller {
        AnyController::Adaptive(c) if c.weights_rank_one() => Some(c),
        _ => None,
    }
}

impl FactoredRk4 {
    /// The stepper for `system`, None unless its controller is the adaptive one
    /// with the paper's network law (then the plain RK4 applies).
    pub fn new(system: &Loop) -> Option<Self> {
        let c = rank_one(system)?;
        let net = c.network()?;
        let n = system.dim();
        let start = system.plant_dim();
        Some(Self {
            k1: vec![0.0; n],
            k2: vec![0.0; n],
            k3: vec![0.0; n],
            k4: vec![0.0; n],
            tmp: vec![0.0; n],
            stages: FactoredStages::new(net.nodes()),
            weights: start..start + c.weight_count(),
        })
    }

    /// One step `x(t) → x(t + dt)`, handing `(t, x)` to `observer` right after
    /// the first stage.
    pub fn step_observed<O: Observer<Loop>>(&mut self, system: &mut Loop, t: f64, x: &mut [f64], dt: f64, observer: &mut O) -> Result<(), SimError> {
        debug_assert_eq!(x.len(), self.k1.len());
        let (a, b) = (self.weights.start, self.weights.end);
        stage(&mut self.stages, system, t, x, &mut self.k1, 0, &[0.0; 4])?;
        observer.observe(t, x, system);
        let h2 = 0.5 * dt;
        // the stage state holds Ŵ_n throughout
        self.tmp[a..b].copy_from_slice(&x[a..b]);
        let outside = |out: &mut [f64], x: &[f64], h: f64, k: &[f64]| {
            axpy(&mut out[..a], &x[..a], h, &k[..a]);
            axpy(&mut out[b..], &x[b..], h, &k[b..]);
        };
        outside(&mut self.tmp, x, h2, &self.k1);
        stage(&mut self.stages, system, t + h2, &self.tmp, &mut self.k2, 1, &[h2, 0.0, 0.0, 0.0])?;
        outside(&mut self.tmp, x, h2, &self.k2);
        stage(&mut self.stages, system, t + h2, &self.tmp, &mut self.k3, 2, &[0.0, h2, 0.0, 0.0])?;
        outside(&mut self.tmp, x, dt, &self.k3);
        stage(&mut self.stages, system, t + dt, &self.tmp, &mut self.k4, 3, &[0.0, 0.0, dt, 0.0])?;
        let h6 = dt / 6.0;
        combine(&mut x[..a], h6, &self.k1[..a], &self.k2[..a], &self.k3[..a], &self.k4[..a]);
        combine(&mut x[b..], h6, &self.k1[b..], &self.k2[b..], &self.k3[b..], &self.k4[b..]);
        if let Some(net) = rank_one(system).and_then(AdaptiveController::network) {
            self.stages.advance(net, &mut x[a..b], dt);
        }
        Ok(())
    }

    /// Integrates `system` from `x` at `t0` over `steps` steps of `dt`, as
    /// [`crate::sim::simulate`] does (observed N + 1 times, `t_k = t0 + k dt`).
    pub fn simulate<O: Observer<Loop>>(&mut self, system: &mut Loop, x: &mut [f64], t0: f64, dt: f64, steps: usize, observer: &mut O) -> Result<(), SimError> {
        check_state_length(system, x, t0)?;
        for k in 0..steps {
            self.step_observed(system, t0 + k as f64 * dt, x, dt, observer)?;
            crate::sim::interrupted(observer, t0 + (k + 1) as f64 * dt)?;
        }
        let t = t0 + steps as f64 * dt;
        system.derivative(t, x, &mut self.k1)?;
        observer.observe(t, x, system);
        Ok(())
    }
}

/// One evaluation at stage `index` of a step with the stage's weights
/// `Ŵ_n + Σ_k shifts[k] K_k` (x's weights hold Ŵ_n); this stage's rate kept
/// in `stages`. Shared by the factored steppers (RK4 here, Rosenbrock-W in
/// [`super::factored_rosw`]).
pub(super) fn stage(
    stages: &mut FactoredStages,
    system: &mut Loop,
    t: f64,
    x: &[f64],
    dxdt: &mut [f64],
    index: usize,
    shifts: &[f64; 4],
) -> Result<(), SimError> {
    let held = system.evaluate_with(t, x, dxdt, |c, kin, r, xc, dxc| match c {
        AnyController::Adaptive(a) => a.control_factored(kin, r, xc, dxc, stages, index, shifts),
        // FactoredRk4::new admits the adaptive controller alone
        _ => unreachable!("FactoredRk4 steps the adaptive controller's loop only"),
    })?;
    if !held {
        // the controller let go: it no longer adapts
        stages.zero(index);
    }
    Ok(())
}
