//! Forward kinematics of a planar arm: tip pose, link centres of mass, the
//! tip Jacobian J (3×N; rows ẋ, ẏ, φ̇) and its time derivative J̇.

use nalgebra::{SMatrix, SVector, Vector2, Vector3};

use super::Arm;

/// The cosines and sines of one arm's absolute link angles
/// `φ_k = q_0 + … + q_k`: everything the kinematics and dynamics (the `_at`
/// functions) take from the joint angles, computed once per state (the hot
/// path otherwise calls `sin`/`cos` of the same angles a dozen times).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkTrig<const N: usize> {
    /// cos φ_k.
    pub cos: SVector<f64, N>,
    /// sin φ_k.
    pub sin: SVector<f64, N>,
}

impl<const N: usize> Default for LinkTrig<N> {
    /// All angles zero.
    fn default() -> Self {
        Self::of(&SVector::zeros())
    }
}

impl<const N: usize> LinkTrig<N> {
    /// The link angles' cosines and sines of joint state `q`: φ by partial
    /// sums ([`Arm::absolute_angles`]), then N `sin_cos` calls.
    pub fn of(q: &SVector<f64, N>) -> Self {
        let mut phi = *q;
        for k in 1..N {
            phi[k] += phi[k - 1];
        }
        let mut cos = SVector::<f64, N>::zeros();
        let mut sin = SVector::<f64, N>::zeros();
        for k in 0..N {
            (sin[k], cos[k]) = phi[k].sin_cos();
        }
        Self { cos, sin }
    }

    /// `cos(φ_i − φ_j) = cos φ_i cos φ_j + sin φ_i sin φ_j`.
    #[inline]
    pub fn cos_diff(&self, i: usize, j: usize) -> f64 {
        self.cos[i] * self.cos[j] + self.sin[i] * self.sin[j]
    }

    /// `sin(φ_i − φ_j) = sin φ_i cos φ_j − cos φ_i sin φ_j`.
    #[inline]
    pub fn sin_diff(&self, i: usize, j: usize) -> f64 {
        self.sin[i] * self.cos[j] - self.cos[i] * self.sin[j]
    }
}

impl<const N: usize> Arm<N> {
    /// Absolute link angles `phi_k = q_0 + ... + q_k`, rad.
    pub fn absolute_angles(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        let mut phi = *q;
        for k in 1..N {
            phi[k] += phi[k - 1];
        }
        phi
    }

    /// Tip pose `(x, y, phi_N)`: position of the end of the last link, m, and
    /// its absolute angle, rad.
    pub fn tip_pose(&self, q: &SVector<f64, N>) -> Vector3<f64> {
        let phi = self.absolute_angles(q);
        let mut p = self.base;
        for k in 0..N {
            p += self.links[k].length * Vector2::new(phi[k].cos(), phi[k].sin());
        }
        Vector3::new(p.x, p.y, phi[N - 1])
    }

    /// The tip's position of [`Arm::tip_pose`] from the link angles' cosines and sines (the same arithmetic), m.
    pub fn tip_position_at(&self, trig: &LinkTrig<N>) -> Vector2<f64> {
        let mut p = self.base;
        for k in 0..N {
            p += self.links[k].length * Vector2::new(trig.cos[k], trig.sin[k]);
        }
        p
    }

    /// Position of each link's centre of mass, m.
    pub fn com_positions(&self, q: &SVector<f64, N>) -> [Vector2<f64>; N] {
        let phi = self.absolute_angles(q);
        let mut joint = self.base;
        let mut out = [Vector2::zeros(); N];
        for k in 0..N {
            let u = Vector2::new(phi[k].cos(), phi[k].sin());
            out[k] = joint + self.links[k].com * u;
            joint += self.links[k].length * u;
        }
        out
    }

    /// Positions of the joints and the tip: `out[0]` is the base, `out[N]` the tip, m.
    pub fn joint_positions(&self, q: &SVector<f64, N>) -> Vec<Vector2<f64>> {
        let phi = self.absolute_angles(q);
        let mut out = Vec::with_capacity(N + 1);
        let mut p = self.base;
        out.push(p);
        for k in 0..N {
            p += self.links[k].length * Vector2::new(phi[k].cos(), phi[k].sin());
            out.push(p);
        }
        out
    }

    /// Tip Jacobian `J(q)` (3×N): `(ṗ_x, ṗ_y, φ̇) = J q̇`. Column m is
    /// `(−Σ_{j≥m} l_j sin φ_j, Σ_{j≥m} l_j cos φ_j, 1)`.
    pub fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 3, N> {
        self.jacobian_at(&LinkTrig::of(q))
    }

    /// [`Arm::jacobian`] from the link angles' cosines and sines.
    pub fn jacobian_at(&self, ang: &LinkTrig<N>) -> SMatrix<f64, 3, N> {
        let mut j = SMatrix::<f64, 3, N>::zeros();
        let (mut sx, mut sy) = (0.0, 0.0);
        for m in (0..N).rev() {
            let l = self.links[m].length;
            sx -= l * ang.sin[m];
            sy += l * ang.cos[m];
            j[(0, m)] = sx;
            j[(1, m)] = sy;
            j[(2, m)] = 1.0;
        }
        j
    }

    /// Time derivative of the tip Jacobian, `J̇(q, q̇)` (3×N). Column m is
    /// `(−Σ_{j≥m} l_j cos φ_j φ̇_j, −Σ_{j≥m} l_j sin φ_j φ̇_j, 0)`.
    pub fn jacobian_dot(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>) -> SMatrix<f64, 3, N> {
        self.jacobian_dot_at(&LinkTrig::of(q), q_dot)
    }

    /// [`Arm::jacobian_dot`] from the link angles' cosines and sines.
    pub fn jacobian_dot_at(&self, ang: &LinkTrig<N>, q_dot: &SVector<f64, N>) -> SMatrix<f64, 3, N> {
        let phid = self.absolute_angles(q_dot);
        let mut jd = SMatrix::<f64, 3, N>::zeros();
        let (mut sx, mut sy) = (0.0, 0.0);
        for m in (0..N).rev() {
            let l = self.links[m].length;
            sx -= l * ang.cos[m] * phid[m];
            sy -= l * ang.sin[m] * phid[m];
            jd[(0, m)] = sx;
            jd[(1, m)] = sy;
        }
        jd
    }

    /// Jacobian of link k's centre of mass (2×N): `ċ_k = J_c q̇`. Used by the
    /// independent (body-Jacobian) formulation of the dynamics.
    pub fn com_jacobian(&self, q: &SVector<f64, N>, k: usize) -> SMatrix<f64, 2, N> {
        let phi = self.absolute_angles(q);
        let mut jc = SMatrix::<f64, 2, N>::zeros();
        // velocity of c_k = sum_{j<=k} d_kj * perp(u_j) * phid_j, phid_j = sum_{m<=j} q_dot_m
        for m in 0..=k {
            let (mut sx, mut sy) = (0.0, 0.0);
            for j in m..=k {
                let d = if j < k { self.links[j].length } else { self.links[k].com };
                sx -= d * phi[j].sin();
                sy += d * phi[j].cos();
            }
            jc[(0, m)] = sx;
            jc[(1, m)] = sy;
        }
        jc
    }

    /// Time derivative of [`Arm::com_jacobian`].
    pub fn com_jacobian_dot(&self, q: &SVector<f64, N>, q_dot: &SVector<f64, N>, k: usize) -> SMatrix<f64, 2, N> {
        let phi = self.absolute_angles(q);
        let phid = self.absolute_angles(q_dot);
        let mut jc = SMatrix::<f64, 2, N>::zeros();
        for m in 0..=k {
            let (mut sx, mut sy) = (0.0, 0.0);
            for j in m..=k {
                let d = if j < k { self.links[j].length } else { self.links[k].com };
                sx -= d * phi[j].cos() * phid[j];
                sy -= d * phi[j].sin() * phid[j];
            }
            jc[(0, m)] = sx;
            jc[(1, m)] = sy;
        }
        jc
    }
}
