//! The nominal part `f0` of eqs. (12)–(14), from the controller's model:
//! `f0 = H_p a + C_p v + G_p` with `a = z̈_d + Λ ė`, `v = ż_d + Λ e` and
//! the paper's eq. (8) matrices
//! `H_p = H A + J_Bᵀ E⁺ H_z`, `C_p = H Ȧ + C A (+ J_Bᵀ E⁺ C_z, C_z = 0)`,
//! `G_p = G + J_Bᵀ E⁺ g_z`.
//!
//! [`Variant::Paper`] is eq. (8) as printed; [`Variant::Split`] drops the
//! object terms (arms only), the object then entering only through
//! `J_Bᵀ F^d` (docs/model.md#the-nominal-part-f0-variants-paper-and-split).

use nalgebra::{Matrix4x3, SMatrix, Vector3, Vector6};

use crate::model::{DualArm, GraspKinematics};

/// Which nominal model f0 uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Variant {
    /// Eq. (8) as printed: arms and object (the object is then counted again by `J_Bᵀ F^d`).
    Paper,
    /// Arms only: `H A`, `H Ȧ + C A`, `G`.
    Split,
}

/// `f0` (6 joint torques) at the kinematic state `kin`, for the model `model`.
/// `jbt_epinv` is `J_Bᵀ E⁺` (6×3) at this state, used by the paper variant.
pub fn nominal_torque(
    model: &DualArm,
    kin: &GraspKinematics,
    a: &Vector3<f64>,
    v: &Vector3<f64>,
    variant: Variant,
    jbt_epinv: &SMatrix<f64, 6, 3>,
) -> Vector6<f64> {
    let mut f0 = Vector6::zeros();
    for i in 0..2 {
        let arm = &model.arms[i];
        let ang = &kin.link_trig[i];
        let h = arm.mass_matrix_at(ang);
        let av = kin.a[i] * v;
        let t = h * (kin.a[i] * a + kin.a_dot[i] * v) + arm.coriolis_apply_at(ang, &kin.q_dot[i], &av) + arm.gravity_torque_at(ang);
        f0.fixed_rows_mut::<3>(3 * i).copy_from(&t);
    }
    if variant == Variant::Paper {
        let obj = &model.object;
        f0 += jbt_epinv * (obj.mass_matrix() * a + obj.gravity_wrench());
    }
    f0
}

/// `J_Bᵀ E⁺` (6×3) from `J_Bᵀ` (6×4) and `E⁺` (4×3).
pub fn force_map(jbt: &SMatrix<f64, 6, 4>, e_pinv: &Matrix4x3<f64>) -> SMatrix<f64, 6, 3> {
    jbt * e_pinv
}
