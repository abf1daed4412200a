//! Small dense linear-algebra helpers that nalgebra does not give without
//! iteration: the smallest singular value of a 3×3 matrix in closed form, a
//! closed-form 3×3 inverse, and an angle's sine and cosine computed once.

use nalgebra::Matrix3;

/// An angle's sine and cosine, computed once and shared by everything that
/// rotates by it (the hot path would otherwise call `sin_cos` many times per state).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SinCos {
    /// sin of the angle.
    pub sin: f64,
    /// cos of the angle.
    pub cos: f64,
}

impl SinCos {
    /// The sine and cosine of `angle` (rad).
    #[inline]
    pub fn of(angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        Self { sin, cos }
    }
}

/// Inverse of a 3×3 matrix by its adjugate, `M⁻¹ = adj(M) / det M`, with the
/// determinant expanded along the first row; None when `det M` is zero or not
/// finite. The cofactors are those of nalgebra's `try_inverse` for 3×3.
#[inline]
pub fn inverse3(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let (m11, m12, m13) = (m[(0, 0)], m[(0, 1)], m[(0, 2)]);
    let (m21, m22, m23) = (m[(1, 0)], m[(1, 1)], m[(1, 2)]);
    let (m31, m32, m33) = (m[(2, 0)], m[(2, 1)], m[(2, 2)]);
    let c11 = m22 * m33 - m32 * m23;
    let c12 = m21 * m33 - m31 * m23;
    let c13 = m21 * m32 - m31 * m22;
    let det = m11 * c11 - m12 * c12 + m13 * c13;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    Some(Matrix3::new(
        c11 * inv,
        (m13 * m32 - m33 * m12) * inv,
        (m12 * m23 - m22 * m13) * inv,
        -c12 * inv,
        (m11 * m33 - m31 * m13) * inv,
        (m21 * m13 - m23 * m11) * inv,
        c13 * inv,
        (m31 * m12 - m32 * m11) * inv,
        (m11 * m22 - m21 * m12) * inv,
    ))
}

/// A rigorous lower bound on the smallest singular value of a 3×3 matrix,
/// without roots or trigonometry: with σ_1 ≥ σ_2 ≥ σ_3, `|det M| = σ_1 σ_2 σ_3`
/// and `σ_1 σ_2 ≤ (σ_1² + σ_2²)/2 ≤ ‖M‖_F²/2`, so `σ_3 ≥ 2 |det M| / ‖M‖_F²`.
/// NaN when `M` has a NaN; 0 for the zero matrix.
#[inline]
pub fn smallest_singular_value_lower_bound(m: &Matrix3<f64>) -> f64 {
    let f2 = m.norm_squared();
    if f2 == 0.0 {
        return 0.0;
    }
    2.0 * m.determinant().abs() / f2
}

/// Smallest singular value of a 3×3 matrix: the square root of the smallest
/// eigenvalue of the symmetric `MᵀM`, by the trigonometric (Smith 1961)
/// closed form. No iteration, no allocation.
pub fn smallest_singular_value(m: &Matrix3<f64>) -> f64 {
    let a = m.transpose() * m;
    let (a00, a11, a22, a01, a02, a12) = (a[(0, 0)], a[(1, 1)], a[(2, 2)], a[(0, 1)], a[(0, 2)], a[(1, 2)]);
    let p1 = a01 * a01 + a02 * a02 + a12 * a12;
    let q = (a00 + a11 + a22) / 3.0;
    if p1 <= 1e-300 {
        let d = a00.min(a11).min(a22);
        return d.max(0.0).sqrt();
    }
    let (b00, b11, b22) = (a00 - q, a11 - q, a22 - q);
    let p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    // det((A − q I) / p) / 2, the symmetric determinant expanded
    let det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02) + a02 * (a01 * a12 - b11 * a02);
    let r = (det / (2.0 * p * p * p)).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    // eigenvalues q + 2p cos(phi + 2πk/3); the smallest is k = 1
    let lmin = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    lmin.max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse3_matches_nalgebra() {
        let ms = [
            Matrix3::new(1.0, 2.0, 3.0, 0.5, -1.0, 2.0, 1.0, 1.0, 1.0),
            Matrix3::new(-0.3, 0.2, 0.1, 0.9, 0.4, -0.2, 1.0, 1.0, 1.0),
            Matrix3::identity() * 2.0,
        ];
        for m in ms {
            let want = m.try_inverse().unwrap();
            let got = inverse3(&m).unwrap();
            assert!((got - want).norm() < 1e-14 * want.norm(), "{got} vs {want}");
        }
        assert_eq!(inverse3(&Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 1.0, 1.0, 1.0)), None);
    }

    #[test]
    fn lower_bound_is_below_the_smallest_singular_value() {
        let ms = [
            Matrix3::new(1.0, 2.0, 3.0, 0.5, -1.0, 2.0, 1.0, 1.0, 1.0),
            Matrix3::new(-0.3, 0.2, 0.1, 0.9, 0.4, -0.2, 1.0, 1.0, 1.0),
            Matrix3::identity() * 2.0,
            Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 1.0, 1.0, 1.0),
            Matrix3::new(-1.2, -0.5, -0.1, 0.3, 0.9, 0.6, 1.0, 1.0, 1.0),
            Matrix3::zeros(),
        ];
        for m in ms {
            let exact = m.singular_values().min();
            let bound = smallest_singular_value_lower_bound(&m);
            assert!(bound >= 0.0 && bound <= exact * (1.0 + 1e-12) + 1e-15, "{bound} vs {exact}");
        }
        // tight for a multiple of the identity (all σ equal): 2σ³ / 3σ² = 2σ/3
        assert!((smallest_singular_value_lower_bound(&(Matrix3::identity() * 2.0)) - 4.0 / 3.0).abs() < 1e-15);
        assert!(smallest_singular_value_lower_bound(&Matrix3::from_element(f64::NAN)).is_nan());
    }

    #[test]
    fn matches_svd() {
        let ms = [
            Matrix3::new(1.0, 2.0, 3.0, 0.5, -1.0, 2.0, 1.0, 1.0, 1.0),
            Matrix3::new(-0.3, 0.2, 0.1, 0.9, 0.4, -0.2, 1.0, 1.0, 1.0),
            Matrix3::identity() * 2.0,
            Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 1.0, 1.0, 1.0),
        ];
        for m in ms {
            let svd = m.singular_values();
            let want = svd.min();
            let got = smallest_singular_value(&m);
            assert!((got - want).abs() < 1e-7 * (1.0 + svd.max()), "{got} vs {want}");
        }
    }
}
