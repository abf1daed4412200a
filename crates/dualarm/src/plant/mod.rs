//! Plants: the physical systems a controller drives. A plant owns a slice of
//! the closed-loop state vector and gives its time derivative for given joint
//! torques τ (6: arm 1's three joints, then arm 2's).
//!
//! * [`rigid::RigidGrasp`]: tips welded to the object, 3 DOF (docs/model.md#the-rigid-grasp-plant).
//! * [`constrained`]: the same closed chain in 9 coordinates with 6 Lagrange
//!   multipliers, an independent formulation used to check the first.
//! * [`pad_plant::PadPlant`]: arms and object as separate bodies held by
//!   two compliant finger pads with Coulomb friction ([`pad_law`]): the grasp can
//!   slip or drop the object (docs/model.md#the-finger-pad-plant).

pub mod constrained;
pub mod pad_law;
pub mod pad_plant;
pub mod rigid;
pub mod stiff;

use nalgebra::{Vector3, Vector6};

use crate::error::SimError;
use crate::model::GraspKinematics;

/// Contact i's wrench on the object in the paper's terms: normal force `f`
/// (N, > 0 presses into the object), tangential force `lambda` (N, along −n)
/// and moment `n` (N m, counter-clockwise; n_i in docs/model.md).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactWrench {
    /// f_i, N.
    pub f: f64,
    /// λ_i, N.
    pub lambda: f64,
    /// n_i, N m.
    pub n: f64,
}

/// What a plant reports at one evaluation besides its derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOutputs {
    /// Each contact's wrench on the object.
    pub wrench: [ContactWrench; 2],
    /// The resultant of the contact wrenches about the object's centre,
    /// `F_z = Σ G_iᵀ w_i = H_z z̈ + g_z` (Figure 7's "actual").
    pub resultant: Vector3<f64>,
    /// Object acceleration z̈.
    pub z_ddot: Vector3<f64>,
    /// Slip of each contact along the object's face since the start, m (0 on the rigid grasp).
    pub slip: [f64; 2],
    /// Separation of each pad from its face, m (> 0: apart; 0 on the rigid grasp).
    pub gap: [f64; 2],
    /// Friction coefficient μ of each contact; NaN on the rigid grasp (no friction law).
    pub friction_coefficient: [f64; 2],
    /// Whether the object is still held (always true on the rigid grasp).
    pub held: bool,
    /// w, the pads' half-width, m: a pad carries a moment up to `w f_i`; NaN on the rigid grasp.
    pub pad_half_width: f64,
}

impl Default for PlantOutputs {
    fn default() -> Self {
        Self {
            wrench: Default::default(),
            resultant: Vector3::zeros(),
            z_ddot: Vector3::zeros(),
            slip: [0.0; 2],
            gap: [0.0; 2],
            friction_coefficient: [f64::NAN; 2],
            held: true,
            pad_half_width: f64::NAN,
        }
    }
}

/// A plant: a continuous-time system driven by the six joint torques.
pub trait Plant {
    /// Length of this plant's part of the state vector.
    fn state_dim(&self) -> usize;
    /// The state the reference run starts from, the object at `z0` at rest.
    fn initial_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), SimError>;
    /// What a controller measures at state `x` (joint encoders and the object
    /// pose), as the rigid-grasp kinematics built from them, written into
    /// `kin` (in place: no copy of the ~1 kB record); returns whether the
    /// object is held (some pad touches it and both pads are on their faces;
    /// always on the rigid grasp), a function of the state alone, so the closed
    /// loop stays a plain ODE. On an error `kin` is meaningless.
    fn measure(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<bool, SimError>;
    /// The stiff forces of this plant linearised at `x`, for linearly implicit
    /// integrators ([`stiff`]); None when the plant has none (the default).
    fn stiff_forces(&self, _x: &[f64]) -> Option<stiff::StiffForces> {
        None
    }
    /// The size of each state entry's local error an error-controlled step
    /// compares with its tolerance ([`crate::sim::rosenbrock_w::TOLERANCE`],
    /// 1e-7): 1 for coordinates (m, rad) and first-order states, 1e3 for rates
    /// (so 1e-4 m/s), 0 for an entry left out. All 1 by default.
    fn error_scale(&self, scale: &mut [f64]) {
        scale.fill(1.0);
    }
    /// `dx/dt` at state `x` under torques `tau`, given this state's measurement `kin`.
    fn derivative(&self, t: f64, x: &[f64], kin: &GraspKinematics, tau: &Vector6<f64>, dxdt: &mut [f64], out: &mut PlantOutputs) -> Result<(), SimError>;
    /// Total mechanical energy (arms and object, kinetic plus potential), J.
    fn energy(&self, x: &[f64]) -> Result<f64, SimError>;
    /// The arms' true joint angles and rates `(q_i, q̇_i)` at state `x` with
    /// measurement `kin` (what encoders read). On the rigid grasp these are
    /// `kin`'s; a plant whose arms move apart from the object overrides this.
    fn joint_state(&self, _x: &[f64], kin: &GraspKinematics) -> ([Vector3<f64>; 2], [Vector3<f64>; 2]) {
        (kin.q(), kin.q_dot)
    }
}

impl GraspKinematics {
    /// The measurement of `plant` at state `x` ([`Plant::measure`]) as a new record.
    pub fn measured<P: Plant + ?Sized>(plant: &P, t: f64, x: &[f64]) -> Result<Self, SimError> {
        let mut kin = Self::default();
        plant.measure(t, x, &mut kin)?;
        Ok(kin)
    }
}
