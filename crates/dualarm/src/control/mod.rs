//! Controllers as continuous-time systems: each gives the joint torques τ and
//! the time derivative of its own state (Ŵ, σ̂₀), which sits in the
//! closed-loop state vector and is advanced by the same integrator as the plant.
//!
//! * [`adaptive::AdaptiveController`]: eq. (19) and its reductions — eq. (14)
//!   (`f0 + K_s ξ`) and eq. (19) without the network.
//! * [`computed_torque::ComputedTorque`]: exact-model computed torque, a baseline.
//! * [`Passive`]: τ = 0.

pub mod adaptive;
pub mod computed_torque;
pub mod discrete;
pub mod discretization;
pub mod grasp_force_optimization;
pub mod nominal;
pub mod object_law;
pub mod object_model;
pub mod rbf;
pub mod squeeze;
pub mod update_law;

use nalgebra::{Vector2, Vector3, Vector4, Vector6};

use crate::error::{positive, ParamError};
use crate::model::GraspKinematics;
use crate::trajectory::Reference;

/// What a controller reports at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOutputs {
    /// Joint torques τ (arm 1's three, then arm 2's), N m.
    pub tau: Vector6<f64>,
    /// Desired resultant on the object F_z^d (eq. 16); zero when the controller has none.
    pub fz_d: Vector3<f64>,
    /// Desired contact forces F^d = (f1, λ1, f2, λ2) (eq. 18); zero when none.
    pub f_d: Vector4<f64>,
    /// σ̂₀ = (M̂, Ĵ); the nominal values when the controller does not adapt them.
    pub sigma0_hat: Vector2<f64>,
    /// The `optimal` squeeze's least violation v*, N: > 0 when no internal
    /// wrench keeps both predicted pad wrenches inside their cones
    /// ([`grasp_force_optimization`]); 0 otherwise and for every other law.
    pub squeeze_violation: f64,
    /// N, the unit null-space vector of E along which `Nᵀ F` is the internal
    /// (squeeze) force of contact forces F; zero when the controller has no F^d.
    pub internal_direction: Vector4<f64>,
    /// `Nᵀ F̂`, N: the internal force of the contact forces F̂ that the
    /// controller's own rigid-grasp model predicts for the torque it applies
    /// (`auto` and `optimal`, which compute that prediction); NaN for the other laws.
    pub internal_force_predicted: f64,
    /// The object law's excitation certificate ([`object_law::Identification::excitation`]),
    /// N² s: 0 while (M, J) cannot be told apart from the data; NaN for the
    /// paper's law and the controllers without an object model.
    pub excitation: f64,
}

impl Default for ControlOutputs {
    /// Every figure zero, the excitation certificate NaN (no information matrix).
    fn default() -> Self {
        Self {
            tau: Vector6::zeros(),
            fz_d: Vector3::zeros(),
            f_d: Vector4::zeros(),
            sigma0_hat: Vector2::zeros(),
            squeeze_violation: 0.0,
            internal_direction: Vector4::zeros(),
            internal_force_predicted: 0.0,
            excitation: f64::NAN,
        }
    }
}

impl ControlOutputs {
    /// What a loop that knows only the applied torque records (a controller
    /// closed outside the library, e.g. in Python): τ, and every internal of
    /// the controller NaN (unknown, not zero: an estimate of M = 0 kg would be a claim).
    pub fn torque_only(tau: Vector6<f64>) -> Self {
        let nan2 = Vector2::repeat(f64::NAN);
        let nan3 = Vector3::repeat(f64::NAN);
        let nan4 = Vector4::repeat(f64::NAN);
        Self {
            tau,
            fz_d: nan3,
            f_d: nan4,
            sigma0_hat: nan2,
            squeeze_violation: f64::NAN,
            internal_direction: nan4,
            internal_force_predicted: f64::NAN,
            excitation: f64::NAN,
        }
    }
}

/// A controller: torques from the measured state and the reference, and the
/// rate of its own state.
pub trait Controller {
    /// Length of this controller's part of the state vector (0 if stateless).
    fn state_dim(&self) -> usize;
    /// Writes the initial controller state (Ŵ(0), σ̂₀(0)).
    fn initial_state(&self, x: &mut [f64]);
    /// τ at time `t` for the measured kinematic state `kin`, the reference `r`
    /// and the controller state `state`; writes the state's rate into `dstate`.
    fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs;

    /// Projects the state back into the bounds of the update law after a
    /// discrete step ([`update_law::UpdateLaw::project_state`]; a controller
    /// without bounds leaves it as it is). Part of the controller's
    /// integration, so it has no default: a wrapper forwards it.
    fn project_state(&self, state: &mut [f64]);

    /// ‖Ŵ‖ (Frobenius) of the network weights held in `state`, for the
    /// records (computed only where a sample is kept: the control law does not
    /// need it). NaN by default: a controller that does not say is recorded
    /// as unknown, not as 0.
    fn weight_norm(&self, _state: &[f64]) -> f64 {
        f64::NAN
    }

    /// Number of network weights at the front of the state (Ŵ, m×6 row-major);
    /// any further entries are the object model's (σ̂₀ = (M̂, Ĵ) under the
    /// paper's law). 0 without a network (the default).
    fn weight_count(&self) -> usize {
        0
    }

    /// σ̂₀ = (M̂, Ĵ) held in `state` (for a learning law, the estimate its
    /// state gives); None for a controller without an object model (the default).
    fn sigma0_hat(&self, _state: &[f64]) -> Option<Vector2<f64>> {
        None
    }
}

/// The controller gains of eqs. (11), (14), (16)–(17), all diagonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// K_s (6), on ξ = A s; reference 15.
    pub ks: Vector6<f64>,
    /// Λ (3), in s = ė + Λ e; reference 350.
    pub lambda: Vector3<f64>,
    /// γ (3), in ż_r = ż_d + γ e; reference (0.3, 5, 0.5).
    pub gamma: Vector3<f64>,
    /// Γ₀ (2), the object model's adaptation gain; reference 10.
    pub gamma0: Vector2<f64>,
}

impl Gains {
    /// Validates every entry as finite and positive.
    pub fn new(ks: Vector6<f64>, lambda: Vector3<f64>, gamma: Vector3<f64>, gamma0: Vector2<f64>) -> Result<Self, ParamError> {
        for (i, v) in ks.iter().enumerate() {
            positive(&format!("controller.gains.ks[{i}]"), *v, "")?;
        }
        for (i, v) in lambda.iter().enumerate() {
            positive(&format!("controller.gains.lambda[{i}]"), *v, "1/s")?;
        }
        for (i, v) in gamma.iter().enumerate() {
            positive(&format!("controller.gains.gamma[{i}]"), *v, "1/s")?;
        }
        for (i, v) in gamma0.iter().enumerate() {
            positive(&format!("controller.gains.gamma0[{i}]"), *v, "")?;
        }
        Ok(Self { ks, lambda, gamma, gamma0 })
    }
}

/// The tracking errors of eq. (10)–(11): `e = z_d − z`, `ė`, `s = ė + Λ e`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingError {
    /// e = z_d − z.
    pub e: Vector3<f64>,
    /// ė = ż_d − ż.
    pub e_dot: Vector3<f64>,
    /// s = ė + Λ e.
    pub s: Vector3<f64>,
}

impl TrackingError {
    /// Errors of the measured state against the reference, with Λ = diag(lambda).
    pub fn new(kin: &GraspKinematics, r: &Reference, lambda: &Vector3<f64>) -> Self {
        let e = r.z - kin.z;
        let e_dot = r.z_dot - kin.z_dot;
        Self { e, e_dot, s: e_dot + lambda.component_mul(&e) }
    }
}

/// `ξ = A s` (eq. 11), joint space (6).
pub fn joint_error(kin: &GraspKinematics, s: &Vector3<f64>) -> Vector6<f64> {
    let a = kin.a[0] * s;
    let b = kin.a[1] * s;
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// τ = 0.
#[derive(Debug, Clone, Copy, Default)]
pub struct Passive;

impl Controller for Passive {
    fn state_dim(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn control(&mut self, _t: f64, _kin: &GraspKinematics, _r: &Reference, _state: &[f64], _dstate: &mut [f64]) -> ControlOutputs {
        ControlOutputs::default()
    }
    fn project_state(&self, _state: &mut [f64]) {}
    fn weight_norm(&self, _state: &[f64]) -> f64 {
        0.0
    }
}
