//! Lagrangian dynamics of a planar arm (docs/model.md#the-arm-model):
//! `H(q) q̈ + C(q, q̇) q̇ + G(q) = τ − Jᵀ w`.
//!
//! In absolute angles φ = T q (T lower-triangular ones) the mass matrix is
//! `H_φ,ij = a_ij cos(φ_i − φ_j)` and the Christoffel-symbol Coriolis matrix
//! is `C_φ,ij = a_ij sin(φ_i − φ_j) φ̇_j`; since T is constant,
//! `H = Tᵀ H_φ T` and `C = Tᵀ C_φ T`, so `Ḣ − 2C` is skew-symmetric.

use nalgebra::{SMatrix, SVector};

use super::{Arm, LinkTrig};

/// `Tᵀ X T` for T the lower-triangular matrix of ones: suffix sums over rows and columns.
fn congruence_lower_ones<const N: usize>(x: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let mut y = *x;
    for i in (0..N.saturating_sub(1)).rev() {
        for j in 0..N {
            y[(i, j)] += y[(i + 1, j)];
        }
    }
    for j in (0..N.saturating_sub(1)).rev() {
        for i in 0..N {
            y[(i, j)] += y[(i, j + 1)];
        }
    }
    y
}

/// `Tᵀ v` for T the lower-triangular matrix of ones: suffix sums.
fn transpose_lower_ones<const N: usize>(v: &SVector<f64, N>) -> SVector<f64, N> {
    let mut y = *v;
    for i in (0..N.saturating_sub(1)).rev() {
        y[i] += y[i + 1];
    }
    y
}

impl<const N: usize> Arm<N> {
    /// Mass (inertia) matrix `H(q)` (N×N, symmetric positive definite), kg m².
    pub fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.mass_matrix_at(&LinkTrig::of(q))
    }

    /// [`Arm::mass_matrix`] from the link angles' cosines and sines.
    pub fn mass_matrix_at(&self, ang: &LinkTrig<N>) -> SMatrix<f64, N, N> {
        let mut hphi = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            hphi[(i, i)] = self.a[(i, i)];
            for j in 0..i {
                let v = self.a[(i, j)] * ang.cos_diff(i, j);
                hphi[(i, j)] = v;
                hphi[(j, i)] = v;
            }
        }
        congruence_lower_ones(&hphi)
    }

    /// Coriolis and centrifugal matrix `C(q, q̇)` (N×N) from the Christoffel
    /// symbols of H, so that `Ḣ − 2C` is skew-symmetric; N m s.
    pub fn coriolis_matrix(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let ang = LinkTrig::of(q);
        let phid = self.absolute_angles(q_dot);
        let mut cphi = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            for j in 0..N {
                if i != j {
                    cphi[(i, j)] = self.a[(i, j)] * ang.sin_diff(i, j) * phid[j];
                }
            }
        }
        congruence_lower_ones(&cphi)
    }

    /// The velocity-product torques `C(q, q̇) q̇`, N m: cheaper than forming C.
    pub fn coriolis_torque(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>) -> SVector<f64, N> {
        self.coriolis_apply(q, q_dot, q_dot)
    }

    /// [`Arm::coriolis_torque`] from the link angles' cosines and sines.
    pub fn coriolis_torque_at(&self, ang: &LinkTrig<N>, q_dot: &SVector<f64, N>) -> SVector<f64, N> {
        self.coriolis_apply_at(ang, q_dot, q_dot)
    }

    /// `C(q, q̇) w` for any joint-rate vector `w`, without forming C:
    /// `Tᵀ (C_φ (T w))`, `(C_φ y)_i = Σ_j a_ij sin(φ_i − φ_j) φ̇_j y_j`.
    pub fn coriolis_apply(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>, w: &SVector<f64, N>) -> SVector<f64, N> {
        self.coriolis_apply_at(&LinkTrig::of(q), q_dot, w)
    }

    /// [`Arm::coriolis_apply`] from the link angles' cosines and sines.
    pub fn coriolis_apply_at(&self, ang: &LinkTrig<N>, q_dot: &SVector<f64, N>, w: &SVector<f64, N>) -> SVector<f64, N> {
        let phid = self.absolute_angles(q_dot);
        let y = self.absolute_angles(w);
        let mut c = SVector::<f64, N>::zeros();
        for i in 0..N {
            let mut s = 0.0;
            for j in 0..N {
                if i != j {
                    s += self.a[(i, j)] * ang.sin_diff(i, j) * phid[j] * y[j];
                }
            }
            c[i] = s;
        }
        transpose_lower_ones(&c)
    }

    /// Gravity torques `G(q) = ∂V/∂q`, N m: `G_φ,j = g cos φ_j Σ_{k≥j} m_k d_kj`, `G = Tᵀ G_φ`.
    pub fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        self.gravity_torque_at(&LinkTrig::of(q))
    }

    /// [`Arm::gravity_torque`] from the link angles' cosines and sines.
    pub fn gravity_torque_at(&self, ang: &LinkTrig<N>) -> SVector<f64, N> {
        let mut g = SVector::<f64, N>::zeros();
        for j in 0..N {
            g[j] = self.gravity * ang.cos[j] * self.first_moment[j];
        }
        transpose_lower_ones(&g)
    }

    /// Kinetic energy `½ q̇ᵀ H q̇`, J.
    pub fn kinetic_energy(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>) -> f64 {
        0.5 * q_dot.dot(&(self.mass_matrix(q) * q_dot))
    }

    /// Potential energy `Σ m_k g y_ck` (zero at y = 0), J.
    pub fn potential_energy(&self, q: &SVector<f64, N>) -> f64 {
        let c = self.com_positions(q);
        (0..N).map(|k| self.links[k].mass * self.gravity * c[k].y).sum()
    }

    /// Inverse dynamics without contact, `H q̈ + C q̇ + G`, N m.
    pub fn inverse_dynamics(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>, q_ddot: &SVector<f64, N>) -> SVector<f64, N> {
        self.mass_matrix(q) * q_ddot + self.coriolis_torque(q, q_dot) + self.gravity_torque(q)
    }
}
