//! The planar 3-link arm's dynamics in regressor form
//! (docs/model.md#the-object-laws-payload-identification): `H`, `C` and `G`
//! are linear in six base parameters
//!
//! ```text
//! β = (a_11, a_22, a_33, m_1, m_2, m_3)
//! a_jj = I_j + m_j r_j² + (Σ_{k>j} m_k) l_j²      (about joint j)
//! m_j  = m_j r_j + (Σ_{k>j} m_k) l_j               (first moment carried by link j's axis)
//! ```
//!
//! (the `a` and `first_moment` of [`Arm::new`]); the off-diagonal inertia
//! coefficients are `a_jk = l_j m_k` for j < k, so they add no parameter.
//! In absolute angles φ (φ̇ = T q̇, T the lower-triangular ones):
//!
//! ```text
//! H_φ φ̇ = U(φ, φ̇) β       (H_φ,jk = a_jk cos(φ_j − φ_k))
//! C_φᵀ φ̇ = V(φ, φ̇) β      (C_φ,jk = a_jk sin(φ_j − φ_k) φ̇_k, the Christoffel form)
//! G_φ    = Γ(φ) β          (G_φ,j = g cos φ_j m_j)
//! ```
//!
//! and the joint-space quantities are `Tᵀ` of these (`H q̇ = Tᵀ H_φ φ̇`,
//! `Cᵀ q̇ = Tᵀ C_φᵀ φ̇`, `G = Tᵀ G_φ`). Source: the Lagrangian of
//! docs/model.md#the-arm-model; the base-parameter reduction is the planar
//! case of W. Khalil and E. Dombre, *Modeling, Identification and Control of
//! Robots* (2002), ch. 12 (link 1's first moment appears only in gravity).

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::{Arm, LinkTrig};

/// The number of base parameters of a planar 3-link arm with each centre of
/// mass on its link's axis.
pub const ARM_PARAMETERS: usize = 6;

/// A 3×6 regressor block.
pub type ArmRegressor = SMatrix<f64, 3, ARM_PARAMETERS>;

impl Arm<3> {
    /// The base parameters β (module docs): `(a_11, a_22, a_33, m_1, m_2, m_3)`,
    /// kg m² and kg m.
    pub fn base_parameters(&self) -> SMatrix<f64, ARM_PARAMETERS, 1> {
        SMatrix::<f64, ARM_PARAMETERS, 1>::from_column_slice(&[
            self.a[(0, 0)],
            self.a[(1, 1)],
            self.a[(2, 2)],
            self.first_moment[0],
            self.first_moment[1],
            self.first_moment[2],
        ])
    }

    /// `U` with `H_φ φ̇ = U β` (absolute coordinates; `phi_dot` = φ̇ = T q̇).
    pub fn momentum_regressor(&self, ang: &LinkTrig<3>, phi_dot: &Vector3<f64>) -> ArmRegressor {
        let mut u = ArmRegressor::zeros();
        for j in 0..3 {
            u[(j, j)] = phi_dot[j];
        }
        // a_nm = l_n m_m (n < m): the pair (n, m) adds l_n cos(φ_n − φ_m) to rows n and m
        for m in 1..3 {
            for n in 0..m {
                let c = self.links[n].length * ang.cos_diff(n, m);
                u[(n, 3 + m)] += c * phi_dot[m];
                u[(m, 3 + m)] += c * phi_dot[n];
            }
        }
        u
    }

    /// `V` with `C_φᵀ φ̇ = V β`: `(C_φᵀ φ̇)_k = Σ_{j≠k} a_jk sin(φ_j − φ_k) φ̇_j φ̇_k`.
    pub fn coriolis_transpose_regressor(&self, ang: &LinkTrig<3>, phi_dot: &Vector3<f64>) -> ArmRegressor {
        let mut v = ArmRegressor::zeros();
        for m in 1..3 {
            for n in 0..m {
                let s = self.links[n].length * ang.sin_diff(n, m) * phi_dot[n] * phi_dot[m];
                // row m: a_nm sin(φ_n − φ_m) φ̇_n φ̇_m; row n: a_nm sin(φ_m − φ_n) φ̇_m φ̇_n
                v[(m, 3 + m)] += s;
                v[(n, 3 + m)] -= s;
            }
        }
        v
    }

    /// `Γ` with `G_φ = Γ β`.
    pub fn gravity_regressor(&self, ang: &LinkTrig<3>) -> ArmRegressor {
        let mut g = ArmRegressor::zeros();
        for j in 0..3 {
            g[(j, 3 + j)] = self.gravity * ang.cos[j];
        }
        g
    }
}

/// `T` (3×3), the lower-triangular matrix of ones: `φ = T q`.
pub fn absolute_map() -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arm::Link;
    use nalgebra::Vector2;

    fn arm() -> Arm<3> {
        let links = [
            Link { length: 1.0, mass: 1.5, com: 0.45, inertia: 0.13 },
            Link { length: 0.8, mass: 1.2, com: 0.3, inertia: 0.07 },
            Link { length: 0.6, mass: 1.0, com: 0.35, inertia: 0.02 },
        ];
        Arm::new(Vector2::new(0.1, 0.8), links, 9.8).unwrap()
    }

    #[test]
    fn the_regressors_times_the_base_parameters_are_the_arms_own_dynamics() {
        let a = arm();
        let beta = a.base_parameters();
        let t = absolute_map();
        for (q, qd) in [(Vector3::new(2.9, -2.4, -0.5), Vector3::new(0.3, -1.1, 0.7)), (Vector3::new(0.2, 1.7, 0.9), Vector3::new(-2.0, 0.4, 1.5))] {
            let ang = LinkTrig::of(&q);
            let phid = t * qd;
            let h = a.mass_matrix(&q);
            let c = a.coriolis_matrix(&q, &qd);
            let hq = t.transpose() * a.momentum_regressor(&ang, &phid) * beta;
            assert!((hq - h * qd).norm() < 1e-12, "H q̇");
            let cq = t.transpose() * a.coriolis_transpose_regressor(&ang, &phid) * beta;
            assert!((cq - c.transpose() * qd).norm() < 1e-12, "Cᵀ q̇");
            let g = t.transpose() * a.gravity_regressor(&ang) * beta;
            assert!((g - a.gravity_torque(&q)).norm() < 1e-12, "G");
        }
    }

    #[test]
    fn link_one_first_moment_appears_in_gravity_only() {
        let a = arm();
        let ang = LinkTrig::of(&Vector3::new(0.4, 0.3, -0.2));
        let phid = Vector3::new(1.0, -2.0, 0.5);
        assert!(a.momentum_regressor(&ang, &phid).column(3).iter().all(|&x| x == 0.0));
        assert!(a.coriolis_transpose_regressor(&ang, &phid).column(3).iter().all(|&x| x == 0.0));
        assert!(a.gravity_regressor(&ang).column(3).norm() > 0.0);
    }
}
