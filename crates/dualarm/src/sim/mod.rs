//! Simulation: a small "derivative of x at t" interface ([`System`]),
//! fixed-step integrators that know nothing about robots ([`rk4::Rk4`]), and
//! observers that receive each step ([`Observer`]). No I/O here.

pub mod rk4;
pub mod rosenbrock;
pub mod sampled;
pub mod step;

use crate::error::SimError;

/// A continuous-time system `ẋ = f(t, x)`. `&mut self` lets a system keep
/// preallocated scratch memory and the outputs of its last evaluation; its
/// state lives only in `x`.
pub trait System {
    /// Length of the state vector.
    fn dim(&self) -> usize;
    /// Writes `f(t, x)` into `dxdt` (same length as `x`).
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError>;
    /// Completes the outputs of the last evaluation, at `(t, x)`, with what
    /// only a recorded sample needs (the joint angles, which the dynamics do
    /// not read). The integrators call it before handing a step to an
    /// observer that [`Observer::wants_outputs`]; a caller of
    /// [`System::derivative`] that reads the outputs calls it itself.
    fn complete_outputs(&mut self, _t: f64, _x: &[f64]) {}
    /// For linearly implicit integrators ([`rosenbrock::Ros2`]): prepares
    /// [`System::solve_implicit`] with `g = γ h` and J the system's
    /// approximation of the stiff part of ∂f/∂x at `(t, x)`. The default is J = 0.
    fn prepare_implicit(&mut self, _t: f64, _x: &[f64], _g: f64) -> Result<(), SimError> {
        Ok(())
    }
    /// `f ← (I − g J)⁻¹ f` with the J and g of the last [`System::prepare_implicit`]
    /// (the default, J = 0, leaves `f` as it is).
    fn solve_implicit(&self, _f: &mut [f64]) {}

    /// The block of the state that RK4 carries in factored form (None: every
    /// entry is integrated alike, the default): a block whose rate at each
    /// stage is a low-rank product that the system keeps itself, so that RK4
    /// never forms the block's stage values or rates
    /// ([`rk4::Rk4::step_observed`]). A system that gives a block implements
    /// the two methods below.
    fn factored_block(&self) -> Option<core::ops::Range<usize>> {
        None
    }
    /// The derivative at RK4 stage `stage` with the factored block of `x`
    /// holding its value at the start of the step, X_n: the stage's value of
    /// the block is `X_n + shift K_{index−1}`, from the rate the system kept at
    /// the previous stage. Writes `dxdt` outside the block; keeps this stage's
    /// rate of the block.
    fn derivative_factored(&mut self, t: f64, x: &[f64], dxdt: &mut [f64], _stage: Stage) -> Result<(), SimError> {
        self.derivative(t, x, dxdt)
    }
    /// `X ← X + dt/6 (K₁ + 2 (K₂ + K₃) + K₄)` on the factored block `block`,
    /// from the rates kept at the step's four stages.
    fn advance_factored(&mut self, _block: &mut [f64], _dt: f64) {}
}

/// An RK4 stage in factored form ([`System::derivative_factored`]): stage
/// `index` (0–3) evaluates the factored block at `X_n + shift K_{index−1}`
/// (shift 0 at stage 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage {
    /// 0–3.
    pub index: usize,
    /// The multiple of the previous stage's rate in this stage's value, s.
    pub shift: f64,
}

/// Which fixed-step integrator advances a run (`sim.integrator`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// The classical fourth-order Runge–Kutta method ([`rk4::Rk4`]), explicit:
    /// on the pad plant its stability bound forces about 1e-4 s.
    #[default]
    Rk4,
    /// The linearly implicit ROS2 method ([`rosenbrock::Ros2`]), second order,
    /// with the plant's stiff contact forces treated implicitly.
    Ros2,
}

impl Integrator {
    /// Every integrator, as written in a scenario.
    pub const ALL: [&'static str; 2] = ["rk4", "ros2"];

    /// Whether this is RK4, the default (left out of a written scenario, which
    /// then reads as before this key existed).
    pub fn is_rk4(&self) -> bool {
        *self == Integrator::Rk4
    }
}

/// Receives the state at the start of every step, after the system was
/// evaluated there (so the system's outputs describe `(t, x)`).
pub trait Observer<S: ?Sized> {
    /// Called once per step, first at `t0`.
    fn observe(&mut self, t: f64, x: &[f64], system: &S);
    /// Whether this observer reads the system's outputs (then the integrator
    /// completes them first, [`System::complete_outputs`]).
    fn wants_outputs(&self) -> bool {
        true
    }
}

/// An observer that records nothing.
impl<S: ?Sized> Observer<S> for () {
    fn observe(&mut self, _t: f64, _x: &[f64], _system: &S) {}
    fn wants_outputs(&self) -> bool {
        false
    }
}

/// Any closure `(t, x, system)` is an observer.
impl<S: ?Sized, F: FnMut(f64, &[f64], &S)> Observer<S> for F {
    fn observe(&mut self, t: f64, x: &[f64], system: &S) {
        self(t, x, system)
    }
}

/// Number of steps of length `dt` that cover `duration` (rounded to the nearest).
pub fn step_count(duration: f64, dt: f64) -> usize {
    (duration / dt).round().max(0.0) as usize
}

/// Integrates `system` from `x` at `t0` over `steps` fixed steps of `dt` with
/// `integrator`, as [`simulate`] does with RK4 (observed N + 1 times).
pub fn simulate_with<S: System, O: Observer<S>>(
    integrator: Integrator,
    system: &mut S,
    x: &mut [f64],
    t0: f64,
    dt: f64,
    steps: usize,
    observer: &mut O,
) -> Result<(), SimError> {
    match integrator {
        Integrator::Rk4 => simulate(system, x, t0, dt, steps, observer),
        Integrator::Ros2 => {
            let mut ros = rosenbrock::Ros2::new(system.dim());
            for k in 0..steps {
                ros.step_observed(system, t0 + k as f64 * dt, x, dt, observer)?;
            }
            ros.observe_at(system, t0 + steps as f64 * dt, x, observer)
        }
    }
}

/// Integrates `system` from `x` at `t0` over `steps` fixed steps of `dt` with
/// RK4, calling `observer` at the start of each step and once more at the
/// end, `t0 + steps dt`: a run of N steps is observed N + 1 times, so its
/// record covers the whole span. `t_k = t0 + k dt` exactly (no accumulated
/// rounding), so runs are reproducible. On a failure the observer has seen
/// every step before it; `x` holds the last good state.
pub fn simulate<S: System, O: Observer<S>>(system: &mut S, x: &mut [f64], t0: f64, dt: f64, steps: usize, observer: &mut O) -> Result<(), SimError> {
    let mut rk = rk4::Rk4::new(system.dim());
    for k in 0..steps {
        let t = t0 + k as f64 * dt;
        rk.step_observed(system, t, x, dt, observer)?;
    }
    rk.observe_at(system, t0 + steps as f64 * dt, x, observer)
}
