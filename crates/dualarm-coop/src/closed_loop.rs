//! The closed chain under the controller (or passive), as a
//! [`dualarm::System`], and its step: one RK4 step of the plant with the
//! controller evaluated at every stage (continuous control), then the
//! projection back onto the closure ([`ClosedChain::project`]).
//! docs/spatial-cooperation.md#running-it.
//!
//! The state is the chain's `(q_1, q_2, q̇_1, q̇_2)` followed, when the
//! controller adapts its object model, by θ̂ (10 log-Cholesky parameters).
//!
//! After [`CoopLoop::new`], [`CoopLoop::step`] does not allocate
//! (tests/coop_no_alloc.rs).

use dualarm::sim::rk4::Rk4;
use dualarm::{PoseError, SimError, System};
use nalgebra::Vector6;

use crate::chain::{ChainData, ChainOutputs, ClosedChain};
use crate::control::{ControlOutputs, CoopController};
use crate::dense::JointVec;
use crate::inertial::Params;
use crate::path::SpatialQuintic;

/// The plant, its workspace and what drives it.
#[derive(Debug, Clone)]
pub struct CoopLoop {
    chain: ClosedChain,
    data: ChainData,
    /// The controller and its path; None: passive (τ = 0).
    controller: Option<(CoopController, SpatialQuintic)>,
    /// The plant's outputs at the last evaluation.
    pub plant: ChainOutputs,
    /// The controller's at the last evaluation (default when passive).
    pub control: ControlOutputs,
    rk4: Rk4,
    /// The projection's tolerance on the closure residual, m and rad.
    pub tolerance: f64,
    /// Newton steps of the projection at most.
    pub iterations: usize,
    /// Project after each step (default); off, the closure drifts (to measure it).
    pub projection: bool,
    /// Whether θ̂ follows the chain's state.
    adaptive: bool,
}

/// A [`ClosedChain`] with its data, so the integrator sees one [`System`].
struct Driven<'a> {
    chain: &'a ClosedChain,
    data: &'a mut ChainData,
    controller: Option<&'a mut (CoopController, SpatialQuintic)>,
    plant: &'a mut ChainOutputs,
    control: &'a mut ControlOutputs,
    adaptive: bool,
}

impl System for Driven<'_> {
    fn dim(&self) -> usize {
        self.chain.state_dim() + if self.adaptive { 10 } else { 0 }
    }

    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError> {
        let n = self.chain.state_dim();
        let (x, theta) = x.split_at(n);
        let (dxdt, dtheta) = dxdt.split_at_mut(n);
        let (qa, qb, va, vb) = self.chain.split(x);
        let theta: Option<&Params> = if self.adaptive { theta.try_into().ok() } else { None };
        let tau = match self.controller.as_deref_mut() {
            Some((c, path)) => {
                *self.control = c.control([qa, qb], [va, vb], &path.at(t), theta);
                if self.adaptive {
                    dtheta.copy_from_slice(&self.control.theta_rate);
                }
                self.control.tau
            }
            None => [JointVec::zeros(); 2],
        };
        self.chain.derivative(self.data, x, &tau, dxdt, self.plant).map_err(|cause| SimError { t, cause })
    }
}

impl CoopLoop {
    /// The loop of `chain` driven by `controller` along its path (None:
    /// passive). With `Gains::object_rate > 0` the state carries θ̂ ([`CoopLoop::state_dim`]).
    pub fn new(chain: ClosedChain, controller: Option<(CoopController, SpatialQuintic)>) -> Self {
        let data = chain.data();
        let adaptive = controller.as_ref().is_some_and(|(c, _)| c.gains().object_rate > 0.0);
        let rk4 = Rk4::new(chain.state_dim() + if adaptive { 10 } else { 0 });
        Self {
            chain,
            data,
            controller,
            plant: ChainOutputs::default(),
            control: ControlOutputs::default(),
            rk4,
            tolerance: 1e-14,
            iterations: 3,
            projection: true,
            adaptive,
        }
    }

    /// Length of the state: the chain's, plus 10 when the object model adapts.
    pub fn state_dim(&self) -> usize {
        self.chain.state_dim() + if self.adaptive { 10 } else { 0 }
    }

    /// The plant.
    pub fn chain(&self) -> &ClosedChain {
        &self.chain
    }

    /// Evaluates plant and controller at `(t, x)` (fills [`CoopLoop::plant`] and [`CoopLoop::control`]).
    pub fn evaluate(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError> {
        let mut sys = Driven {
            chain: &self.chain,
            data: &mut self.data,
            controller: self.controller.as_mut(),
            plant: &mut self.plant,
            control: &mut self.control,
            adaptive: self.adaptive,
        };
        sys.derivative(t, x, dxdt)
    }

    /// One step `x(t) → x(t + dt)` (module docs); the closure residual at the
    /// new state (position m, rotation rad), before projection when it is off.
    /// [`CoopLoop::plant`] and [`CoopLoop::control`] then describe `(t, x(t))`.
    pub fn step(&mut self, t: f64, x: &mut [f64], dt: f64) -> Result<Vector6<f64>, SimError> {
        if x.len() != self.state_dim() {
            return Err(SimError { t, cause: PoseError::StateLength { expected: self.state_dim(), got: x.len() } });
        }
        let mut sys = Driven {
            chain: &self.chain,
            data: &mut self.data,
            controller: self.controller.as_mut(),
            plant: &mut self.plant,
            control: &mut self.control,
            adaptive: self.adaptive,
        };
        let mut observed = Snapshot { plant: ChainOutputs::default(), control: ControlOutputs::default() };
        self.rk4.step_observed(&mut sys, t, x, dt, &mut observed)?;
        self.plant = observed.plant;
        self.control = observed.control;
        let err = |cause: PoseError| SimError { t: t + dt, cause };
        if self.projection {
            let n = self.chain.state_dim();
            self.chain.project(&mut self.data, &mut x[..n], self.tolerance, self.iterations).map_err(err)?;
        }
        Ok(self.chain.residual(&mut self.data, &x[..self.chain.state_dim()]))
    }

    /// Kinetic plus potential energy of the chain at `x`, J.
    pub fn energy(&mut self, x: &[f64]) -> f64 {
        self.chain.energy(&mut self.data, &x[..self.chain.state_dim()])
    }
}

/// The outputs at the first stage of a step (the start of the step).
struct Snapshot {
    plant: ChainOutputs,
    control: ControlOutputs,
}

impl<'a> dualarm::Observer<Driven<'a>> for Snapshot {
    fn observe(&mut self, _t: f64, _x: &[f64], system: &Driven<'a>) {
        self.plant = *system.plant;
        self.control = *system.control;
    }
}
