//! The rigid-grasp closed chain in all 9 coordinates `(q_1, q_2, z)` with 6
//! Lagrange multipliers — the contact wrenches — solved as one linear system:
//!
//! ```text
//! [ M    Φᵀ ] [ ẍ ]   [ Q        ]        M = blockdiag(H_1, H_2, H_z)
//! [ Φ    0  ] [ w ] = [ −Φ̇ ẋ     ]        Φ_i = [ J_i (on q_i), −G_i (on z) ]
//! ```
//!
//! with `Q = (τ_1 − h_1, τ_2 − h_2, −g_z)`. Here the arms' `H_i` and
//! velocity terms `h_i` come from the links' centre-of-mass Jacobians
//! (`H = Σ m_k J_ckᵀ J_ck + I_k J_ωkᵀ J_ωk`, `h = Σ m_k J_ckᵀ J̇_ck q̇ + G`), not
//! from the closed form of [`crate::arm::dynamics`]: an independent check of
//! the reduced dynamics. Slow (a 15×15 LU); for verification only.

use nalgebra::{DMatrix, DVector, Matrix3, SVector, Vector3, Vector6};

use crate::arm::Arm;
use crate::linalg::SinCos;
use crate::model::DualArm;
use crate::model::GraspKinematics;

/// Mass matrix and velocity-plus-gravity torques of an arm from its bodies' Jacobians.
fn body_jacobian_dynamics(arm: &Arm<3>, q: &SVector<f64, 3>, q_dot: &SVector<f64, 3>) -> (Matrix3<f64>, Vector3<f64>) {
    let mut h = Matrix3::zeros();
    let mut bias = Vector3::zeros();
    for (k, link) in arm.links().iter().enumerate() {
        let jc = arm.com_jacobian(q, k);
        let jcd = arm.com_jacobian_dot(q, q_dot, k);
        let mut jw = nalgebra::RowVector3::zeros();
        for m in 0..=k {
            jw[m] = 1.0;
        }
        h += link.mass * jc.transpose() * jc + link.inertia * jw.transpose() * jw;
        bias += link.mass * jc.transpose() * (jcd * q_dot);
        // gravity: ∂(m g y_c)/∂q = m g J_c,yᵀ
        bias += link.mass * arm.gravity() * jc.row(1).transpose();
    }
    (h, bias)
}

/// Solves the 9-coordinate constrained dynamics at the state in `kin` under
/// `tau`; returns z̈ and each arm's wrench on the object `(F_x, F_y, M_z)`.
pub fn constrained_dynamics(model: &DualArm, kin: &GraspKinematics, tau: &Vector6<f64>) -> (Vector3<f64>, [Vector3<f64>; 2]) {
    let mut a = DMatrix::<f64>::zeros(15, 15);
    let mut b = DVector::<f64>::zeros(15);
    let theta = SinCos::of(kin.z.z);
    let obj = &model.object;
    let q = kin.q();
    for i in 0..2 {
        let (h, bias) = body_jacobian_dynamics(&model.arms[i], &q[i], &kin.q_dot[i]);
        let o = 3 * i;
        a.view_mut((o, o), (3, 3)).copy_from(&h);
        for r in 0..3 {
            b[o + r] = tau[o + r] - bias[r];
        }
        let j = model.arms[i].jacobian(&q[i]);
        let jd = model.arms[i].jacobian_dot(&q[i], &kin.q_dot[i]);
        let g = model.grasp.contact_map(i, theta);
        let gd = model.grasp.contact_map_dot(i, theta, kin.z_dot.z);
        let c = 9 + o;
        a.view_mut((c, o), (3, 3)).copy_from(&j);
        a.view_mut((c, 6), (3, 3)).copy_from(&(-g));
        a.view_mut((o, c), (3, 3)).copy_from(&j.transpose());
        a.view_mut((6, c), (3, 3)).copy_from(&(-g.transpose()));
        let rhs = -(jd * kin.q_dot[i] - gd * kin.z_dot);
        for r in 0..3 {
            b[c + r] = rhs[r];
        }
    }
    a.view_mut((6, 6), (3, 3)).copy_from(&obj.mass_matrix());
    let gz = obj.gravity_wrench();
    for r in 0..3 {
        b[6 + r] = -gz[r];
    }
    let x = a.lu().solve(&b).unwrap_or_else(|| DVector::from_element(15, f64::NAN));
    let z_ddot = Vector3::new(x[6], x[7], x[8]);
    let w = [Vector3::new(x[9], x[10], x[11]), Vector3::new(x[12], x[13], x[14])];
    (z_ddot, w)
}
