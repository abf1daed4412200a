//! The fixed-size linear algebra of the cooperative model: joint-space
//! quantities padded to [`MAX_JOINTS`] (an arm of n joints uses the first n
//! entries; its padded mass matrix has 1 on the unused diagonal, its
//! Jacobians zero columns there, so every formula holds unchanged), and the
//! semidefinite solve of the 6×6 constraint and operational-space matrices.
//! Everything lives on the stack: no call here allocates.

use nalgebra::{Matrix6, SMatrix, SVector, Vector6};

/// The most joints an arm may have (TIAGo's arm with its torso lift has 8).
pub const MAX_JOINTS: usize = 8;

/// A joint-space vector (q, q̇, τ of one arm), padded with zeros.
pub type JointVec = SVector<f64, MAX_JOINTS>;
/// A joint-space matrix (the mass matrix), padded with the identity.
pub type JointMat = SMatrix<f64, MAX_JOINTS, MAX_JOINTS>;
/// A 6 × n task Jacobian, padded with zero columns.
pub type TaskJac = SMatrix<f64, 6, MAX_JOINTS>;
/// An n × 6 generalised inverse of a task Jacobian, padded with zero rows.
pub type InvJac = SMatrix<f64, MAX_JOINTS, 6>;

/// `x[..n]` as a padded vector.
pub fn joint_vec(x: &[f64]) -> JointVec {
    let mut v = JointVec::zeros();
    for (a, b) in v.iter_mut().zip(x) {
        *a = *b;
    }
    v
}

/// The LDLᵀ factors of a symmetric positive semidefinite 6×6 matrix with
/// the pivots below `tolerance × max diagonal` dropped: directions the
/// matrix does not reach (a constraint no joint can move, such as the
/// out-of-plane rows of two planar arms) get no multiplier. On a positive
/// definite matrix it is the plain LDLᵀ solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiDefinite6 {
    l: Matrix6<f64>,
    d_inv: Vector6<f64>,
    /// How many pivots were kept (6 for a positive definite matrix).
    pub rank: usize,
}

/// The relative pivot below which a direction counts as unreached.
pub const PIVOT_TOLERANCE: f64 = 1e-12;

impl SemiDefinite6 {
    /// Factors `a` (only its lower triangle is read).
    pub fn new(a: &Matrix6<f64>) -> Self {
        let scale = (0..6).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
        let tol = PIVOT_TOLERANCE * scale;
        let mut l = Matrix6::identity();
        let mut d = Vector6::zeros();
        let mut d_inv = Vector6::zeros();
        let mut rank = 0;
        for j in 0..6 {
            let mut dj = a[(j, j)];
            for k in 0..j {
                dj -= l[(j, k)] * l[(j, k)] * d[k];
            }
            if dj > tol {
                d[j] = dj;
                d_inv[j] = 1.0 / dj;
                rank += 1;
                for i in j + 1..6 {
                    let mut v = a[(i, j)];
                    for k in 0..j {
                        v -= l[(i, k)] * l[(j, k)] * d[k];
                    }
                    l[(i, j)] = v * d_inv[j];
                }
            }
            // a dropped pivot leaves its column of L zero below the diagonal
        }
        Self { l, d_inv, rank }
    }

    /// `x = A⁺ b` on the kept directions.
    pub fn solve(&self, b: &Vector6<f64>) -> Vector6<f64> {
        let mut y = *b;
        for i in 0..6 {
            for k in 0..i {
                y[i] -= self.l[(i, k)] * y[k];
            }
        }
        for i in 0..6 {
            y[i] *= self.d_inv[i];
        }
        for i in (0..6).rev() {
            for k in i + 1..6 {
                y[i] -= self.l[(k, i)] * y[k];
            }
        }
        y
    }

    /// `A⁺` as a matrix (six solves).
    pub fn inverse(&self) -> Matrix6<f64> {
        let mut out = Matrix6::zeros();
        for j in 0..6 {
            let x = self.solve(&Vector6::ith(j, 1.0));
            out.set_column(j, &x);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_definite_matrix_and_drops_an_unreached_direction() {
        let b = SMatrix::<f64, 6, 6>::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 6.0 } else { 0.0 });
        let a = b * b.transpose();
        let f = SemiDefinite6::new(&a);
        assert_eq!(f.rank, 6);
        let rhs = Vector6::new(1.0, -2.0, 0.5, 3.0, 0.0, 1.0);
        assert!((a * f.solve(&rhs) - rhs).norm() < 1e-12);
        // rows and columns 1 and 4 zero: the solve is the inverse of the rest, 0 there
        let mut c = a;
        for k in [1, 4] {
            c.row_mut(k).fill(0.0);
            c.column_mut(k).fill(0.0);
        }
        let f = SemiDefinite6::new(&c);
        assert_eq!(f.rank, 4);
        let x = f.solve(&rhs);
        assert_eq!((x[1], x[4]), (0.0, 0.0));
        let r = c * x - rhs;
        for k in [0, 2, 3, 5] {
            assert!(r[k].abs() < 1e-12, "{r:?}");
        }
    }
}
