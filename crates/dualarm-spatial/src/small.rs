//! 3-vector and 3×3 arithmetic written out component by component: the
//! operations every algorithm spends its time in. nalgebra's generic
//! operators on fixed sizes compile to loops with bounds checks here (seen
//! with callgrind, docs/spatial.md#speed); these compile to straight-line code.
//! Same operations in the same order as the textbook formulas.

use nalgebra::{Matrix3, Vector3};

/// `a + b`.
#[inline(always)]
pub fn add(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(a.x + b.x, a.y + b.y, a.z + b.z)
}

/// `a − b`.
#[inline(always)]
pub fn sub(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

/// `s a`.
#[inline(always)]
pub fn scale(a: &Vector3<f64>, s: f64) -> Vector3<f64> {
    Vector3::new(a.x * s, a.y * s, a.z * s)
}

/// `a · b`.
#[inline(always)]
pub fn dot(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// `a × b`.
#[inline(always)]
pub fn cross(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)
}

/// `R v`.
#[inline(always)]
pub fn mul_vec(r: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(r.m11 * v.x + r.m12 * v.y + r.m13 * v.z, r.m21 * v.x + r.m22 * v.y + r.m23 * v.z, r.m31 * v.x + r.m32 * v.y + r.m33 * v.z)
}

/// `Rᵀ v`.
#[inline(always)]
pub fn tr_mul_vec(r: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(r.m11 * v.x + r.m21 * v.y + r.m31 * v.z, r.m12 * v.x + r.m22 * v.y + r.m32 * v.z, r.m13 * v.x + r.m23 * v.y + r.m33 * v.z)
}

/// `A B`.
#[inline(always)]
pub fn mul(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        a.m11 * b.m11 + a.m12 * b.m21 + a.m13 * b.m31,
        a.m11 * b.m12 + a.m12 * b.m22 + a.m13 * b.m32,
        a.m11 * b.m13 + a.m12 * b.m23 + a.m13 * b.m33,
        a.m21 * b.m11 + a.m22 * b.m21 + a.m23 * b.m31,
        a.m21 * b.m12 + a.m22 * b.m22 + a.m23 * b.m32,
        a.m21 * b.m13 + a.m22 * b.m23 + a.m23 * b.m33,
        a.m31 * b.m11 + a.m32 * b.m21 + a.m33 * b.m31,
        a.m31 * b.m12 + a.m32 * b.m22 + a.m33 * b.m32,
        a.m31 * b.m13 + a.m32 * b.m23 + a.m33 * b.m33,
    )
}

/// `R S Rᵀ` for a symmetric `S` (the result symmetric, its lower triangle mirrored).
#[inline(always)]
pub fn congruence(r: &Matrix3<f64>, s: &Matrix3<f64>) -> Matrix3<f64> {
    let a = mul(r, s);
    let m11 = a.m11 * r.m11 + a.m12 * r.m12 + a.m13 * r.m13;
    let m12 = a.m11 * r.m21 + a.m12 * r.m22 + a.m13 * r.m23;
    let m13 = a.m11 * r.m31 + a.m12 * r.m32 + a.m13 * r.m33;
    let m22 = a.m21 * r.m21 + a.m22 * r.m22 + a.m23 * r.m23;
    let m23 = a.m21 * r.m31 + a.m22 * r.m32 + a.m23 * r.m33;
    let m33 = a.m31 * r.m31 + a.m32 * r.m32 + a.m33 * r.m33;
    Matrix3::new(m11, m12, m13, m12, m22, m23, m13, m23, m33)
}

/// `A + B`.
#[inline(always)]
pub fn add_mat(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::new(a.m11 + b.m11, a.m12 + b.m12, a.m13 + b.m13, a.m21 + b.m21, a.m22 + b.m22, a.m23 + b.m23, a.m31 + b.m31, a.m32 + b.m32, a.m33 + b.m33)
}
