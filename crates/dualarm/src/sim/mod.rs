//! Simulation: a small "derivative of x at t" interface ([`System`]),
//! fixed-step integrators that know nothing about robots ([`rk4::Rk4`]), and
//! observers that receive each step ([`Observer`]). No I/O here.

pub mod rk4;
pub mod rosenbrock;
pub mod rosenbrock_w;
pub mod sampled;
pub mod step;

use crate::error::{PoseError, SimError};

/// A continuous-time system `ẋ = f(t, x)`: what an integrator needs.
/// `&mut self` lets a system keep preallocated scratch memory and the outputs
/// of its last evaluation; its state lives only in `x`.
pub trait System {
    /// Length of the state vector.
    fn dim(&self) -> usize;
    /// Writes `f(t, x)` into `dxdt` (same length as `x`).
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError>;
}

/// A system with a stiff part that a linearly implicit integrator
/// ([`rosenbrock::Ros2`]) treats implicitly: J, the system's approximation of
/// the stiff part of ∂f/∂x.
pub trait LinearlyImplicit: System {
    /// Prepares [`LinearlyImplicit::solve_implicit`] with `g = γ h` and J at `(t, x)`.
    fn prepare_implicit(&mut self, t: f64, x: &[f64], g: f64) -> Result<(), SimError>;
    /// `f ← (I − g J)⁻¹ f` with the J and g of the last [`LinearlyImplicit::prepare_implicit`].
    fn solve_implicit(&self, f: &mut [f64]);
    /// Factorises `I − g J` again for a new `g`, keeping the J of the last
    /// [`LinearlyImplicit::prepare_implicit`] (a W-method may lag its J);
    /// false when there is none yet (call `prepare_implicit` then).
    fn refactorise(&mut self, _g: f64) -> Result<bool, SimError> {
        Ok(false)
    }
    /// The size of each state entry's local error that an error-controlled
    /// step ([`rosenbrock_w`]) compares with its tolerance: entry i's error
    /// divided by `scale[i]`; 0 leaves the entry out. All 1 by default.
    fn error_scale(&self, scale: &mut [f64]) {
        scale.fill(1.0);
    }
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
    /// The Rosenbrock-W method ROS34PW2 ([`rosenbrock_w`]), third order,
    /// L-stable, the plant's stiff contact forces in its implicit part, with
    /// sub-steps chosen by its error estimate inside every step of `sim.dt`
    /// ([`rosenbrock_w::TOLERANCE`]): accurate through the pads' onsets and
    /// slips at a fraction of RK4's cost.
    Rosw,
}

impl Integrator {
    /// Every integrator, as written in a scenario.
    pub const ALL: [&'static str; 3] = ["rk4", "ros2", "rosw"];

    /// The name as written in a scenario.
    pub fn name(&self) -> &'static str {
        Self::ALL[*self as usize]
    }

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
    /// Asked after each step: true ends the run there with
    /// [`PoseError::Interrupted`] (a front end's Ctrl-C, a time budget). False by default.
    fn stop(&mut self) -> bool {
        false
    }
}

/// An observer that records nothing.
impl<S: ?Sized> Observer<S> for () {
    fn observe(&mut self, _t: f64, _x: &[f64], _system: &S) {}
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
pub fn simulate_with<S: LinearlyImplicit, O: Observer<S>>(
    integrator: Integrator,
    system: &mut S,
    x: &mut [f64],
    t0: f64,
    dt: f64,
    steps: usize,
    observer: &mut O,
) -> Result<(), SimError> {
    check_state_length(system, x, t0)?;
    match integrator {
        Integrator::Rk4 => simulate(system, x, t0, dt, steps, observer),
        Integrator::Ros2 => {
            let mut ros = rosenbrock::Ros2::new(system.dim());
            for k in 0..steps {
                ros.step_observed(system, t0 + k as f64 * dt, x, dt, observer)?;
                interrupted(observer, t0 + (k + 1) as f64 * dt)?;
            }
            ros.observe_at(system, t0 + steps as f64 * dt, x, observer)
        }
        Integrator::Rosw => rosenbrock_w::RosenbrockW::new(rosenbrock_w::Tableau::ros34pw2(), system.dim()).simulate(system, x, t0, dt, steps, observer),
    }
}

/// Integrates `system` from `x` at `t0` over `steps` fixed steps of `dt` with
/// RK4, calling `observer` at the start of each step and once more at the
/// end, `t0 + steps dt`: a run of N steps is observed N + 1 times, so its
/// record covers the whole span. `t_k = t0 + k dt` exactly (no accumulated
/// rounding), so runs are reproducible. On a failure the observer has seen
/// every step before it; `x` holds the last good state. A state whose length is
/// not the system's is refused before the first step ([`PoseError::StateLength`]).
pub fn simulate<S: System, O: Observer<S>>(system: &mut S, x: &mut [f64], t0: f64, dt: f64, steps: usize, observer: &mut O) -> Result<(), SimError> {
    check_state_length(system, x, t0)?;
    let mut rk = rk4::Rk4::new(system.dim());
    for k in 0..steps {
        let t = t0 + k as f64 * dt;
        rk.step_observed(system, t, x, dt, observer)?;
        interrupted(observer, t + dt)?;
    }
    rk.observe_at(system, t0 + steps as f64 * dt, x, observer)
}

/// Ends a run at `t` when `observer` asks to ([`Observer::stop`]).
#[inline]
pub fn interrupted<S: ?Sized, O: Observer<S> + ?Sized>(observer: &mut O, t: f64) -> Result<(), SimError> {
    if observer.stop() {
        Err(SimError { t, cause: PoseError::Interrupted })
    } else {
        Ok(())
    }
}

/// Refuses a state whose length is not the system's.
pub fn check_state_length<S: System + ?Sized>(system: &S, x: &[f64], t: f64) -> Result<(), SimError> {
    if x.len() == system.dim() {
        Ok(())
    } else {
        Err(SimError { t, cause: PoseError::StateLength { expected: system.dim(), got: x.len() } })
    }
}
