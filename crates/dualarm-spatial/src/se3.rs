//! Placements in SE(3) and how they act on points, motions and forces.
//!
//! `aMb = (R, p)` is frame `b` in frame `a`: a point with coordinates `x_b`
//! in `b` has `x_a = R x_b + p` in `a` (Pinocchio's `SE3`; Featherstone's
//! Plücker transform `aXb` of §2.8 is `act_motion`, its dual `aX*b`
//! `act_force`).

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::motion::{Force, Motion};
use crate::small::{add, cross, mul, mul_vec, sub, tr_mul_vec};

/// A rigid placement: rotation `R` (orthonormal, det 1) and translation `p`, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Se3 {
    /// `R`: the axes of the child frame in the parent frame, as columns.
    pub rotation: Matrix3<f64>,
    /// `p`: the child frame's origin in the parent frame, m.
    pub translation: Vector3<f64>,
}

impl Default for Se3 {
    fn default() -> Self {
        Self::identity()
    }
}

impl Se3 {
    /// The identity placement.
    pub fn identity() -> Self {
        Self { rotation: Matrix3::identity(), translation: Vector3::zeros() }
    }
    /// `(R, p)`.
    pub fn new(rotation: Matrix3<f64>, translation: Vector3<f64>) -> Self {
        Self { rotation, translation }
    }
    /// A pure translation.
    pub fn from_translation(translation: Vector3<f64>) -> Self {
        Self { rotation: Matrix3::identity(), translation }
    }
    /// URDF's `<origin xyz rpy>`: `R = Rz(yaw) Ry(pitch) Rx(roll)` (fixed axes x, y, z).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self { rotation: rpy_matrix(rpy), translation: Vector3::new(xyz[0], xyz[1], xyz[2]) }
    }
    /// `aMb · bMc = aMc`.
    #[inline]
    pub fn compose(&self, other: &Se3) -> Se3 {
        Se3 { rotation: mul(&self.rotation, &other.rotation), translation: add(&mul_vec(&self.rotation, &other.translation), &self.translation) }
    }
    /// `bMa` from `aMb`: `(Rᵀ, −Rᵀ p)`.
    #[inline]
    pub fn inverse(&self) -> Se3 {
        let rt = self.rotation.transpose();
        Se3 { rotation: rt, translation: -mul_vec(&rt, &self.translation) }
    }
    /// A point of `b` in `a`: `R x + p`.
    #[inline]
    pub fn act_point(&self, x: &Vector3<f64>) -> Vector3<f64> {
        add(&mul_vec(&self.rotation, x), &self.translation)
    }
    /// A motion given in `b`, expressed in `a`: `ω' = R ω`, `v' = R v + p × ω'`.
    #[inline]
    pub fn act_motion(&self, m: &Motion) -> Motion {
        let angular = mul_vec(&self.rotation, &m.angular);
        Motion { linear: add(&mul_vec(&self.rotation, &m.linear), &cross(&self.translation, &angular)), angular }
    }
    /// A motion given in `a`, expressed in `b`: `ω = Rᵀ ω'`, `v = Rᵀ (v' − p × ω')`.
    #[inline]
    pub fn act_inv_motion(&self, m: &Motion) -> Motion {
        Motion { linear: tr_mul_vec(&self.rotation, &sub(&m.linear, &cross(&self.translation, &m.angular))), angular: tr_mul_vec(&self.rotation, &m.angular) }
    }
    /// A force given in `b`, expressed in `a`: `f' = R f`, `n' = R n + p × f'`.
    #[inline]
    pub fn act_force(&self, f: &Force) -> Force {
        let linear = mul_vec(&self.rotation, &f.linear);
        Force { linear, angular: add(&mul_vec(&self.rotation, &f.angular), &cross(&self.translation, &linear)) }
    }
    /// A force given in `a`, expressed in `b`: `f = Rᵀ f'`, `n = Rᵀ (n' − p × f')`.
    #[inline]
    pub fn act_inv_force(&self, f: &Force) -> Force {
        Force { linear: tr_mul_vec(&self.rotation, &f.linear), angular: tr_mul_vec(&self.rotation, &sub(&f.angular, &cross(&self.translation, &f.linear))) }
    }
    /// The 4×4 homogeneous matrix `[[R, p], [0, 1]]`.
    pub fn to_homogeneous(&self) -> Matrix4<f64> {
        let mut h = Matrix4::identity();
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        h.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        h
    }
}

/// `Rz(yaw) Ry(pitch) Rx(roll)`, URDF's roll-pitch-yaw about the fixed axes.
pub fn rpy_matrix(rpy: [f64; 3]) -> Matrix3<f64> {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    Matrix3::new(cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, -sp, cp * sr, cp * cr)
}

/// The skew-symmetric matrix `[x]` with `[x] y = x × y`.
#[inline]
pub fn skew(x: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -x.z, x.y, x.z, 0.0, -x.x, -x.y, x.x, 0.0)
}
