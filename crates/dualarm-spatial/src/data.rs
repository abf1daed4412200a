//! The workspace of every algorithm, sized once for a model and never
//! resized (no algorithm allocates). Fields are grouped by the algorithm
//! that fills them; `n` is the number of joints. Pinocchio's `Data`.

use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

use crate::inertia::Inertia;
use crate::model::Model;
use crate::motion::{Force, Motion};
use crate::se3::Se3;

/// Computed quantities and scratch for one [`Model`].
#[derive(Debug, Clone)]
pub struct Data {
    // --- forward_kinematics (every algorithm below fills these too)
    /// `n` placements of joint `i`'s frame in the previous body's frame (`liMi`).
    pub joint_placements: Vec<Se3>,
    /// `n` placements of joint `i`'s frame in the world frame (`oMi`).
    pub placements: Vec<Se3>,
    // --- update_frame_placements
    /// One placement per model frame, in the world frame (`oMf`).
    pub frame_placements: Vec<Se3>,
    // --- forward_kinematics_motion, rnea, regressor: in each joint's frame
    /// `n` body twists `v_i`.
    pub v: Vec<Motion>,
    /// `n` body spatial accelerations `a_i` (gravity included in rnea: `a_0 = −g`).
    pub a: Vec<Motion>,
    // --- rnea
    /// `n` wrenches `f_i` transmitted by joint `i` to body `i`, in its frame.
    pub f: Vec<Force>,
    /// `n` joint torques (forces for prismatic joints), N m / N.
    pub tau: DVector<f64>,
    // --- crba
    /// `n × n` joint-space mass matrix, symmetric (both triangles filled).
    pub mass_matrix: DMatrix<f64>,
    // --- aba
    /// `n` joint accelerations.
    pub ddq: DVector<f64>,
    // --- compute_joint_jacobians, crba, aba: joint axes in the world frame
    /// `6 × n` world-frame joint Jacobian: column `i` is joint `i`'s `S` in the world frame.
    pub jacobian: DMatrix<f64>,
    /// `6 × n` the last frame Jacobian asked for.
    pub frame_jacobian: DMatrix<f64>,
    // --- joint_torque_regressor
    /// `n × 10 n` regressor `Y(q, v, a)` with `τ = Y π`.
    pub regressor: DMatrix<f64>,
    // --- scratch
    pub(crate) s_world: Vec<Motion>,
    pub(crate) v_world: Vec<Motion>,
    pub(crate) c_world: Vec<Motion>,
    pub(crate) inertia_world: Vec<Inertia>,
    pub(crate) ia: Vec<Matrix6<f64>>,
    pub(crate) pa: Vec<Vector6<f64>>,
    pub(crate) u: Vec<Vector6<f64>>,
    pub(crate) d_inv: Vec<f64>,
    pub(crate) u_tau: Vec<f64>,
}

impl Data {
    /// Workspace for `model`.
    pub fn new(model: &Model) -> Data {
        let n = model.nv();
        Data {
            joint_placements: vec![Se3::identity(); n],
            placements: vec![Se3::identity(); n],
            frame_placements: vec![Se3::identity(); model.frames().len()],
            v: vec![Motion::zero(); n],
            a: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            tau: DVector::zeros(n),
            mass_matrix: DMatrix::zeros(n, n),
            ddq: DVector::zeros(n),
            jacobian: DMatrix::zeros(6, n),
            frame_jacobian: DMatrix::zeros(6, n),
            regressor: DMatrix::zeros(n, 10 * n),
            s_world: vec![Motion::zero(); n],
            v_world: vec![Motion::zero(); n],
            c_world: vec![Motion::zero(); n],
            inertia_world: vec![Inertia::zero(); n],
            ia: vec![Matrix6::zeros(); n],
            pa: vec![Vector6::zeros(); n],
            u: vec![Vector6::zeros(); n],
            d_inv: vec![0.0; n],
            u_tau: vec![0.0; n],
        }
    }
}
