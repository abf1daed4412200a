//! Small dense linear-algebra helpers that nalgebra does not give without
//! iteration: the smallest singular value of a 3×3 matrix in closed form.

use nalgebra::Matrix3;

/// Smallest singular value of a 3×3 matrix: the square root of the smallest
/// eigenvalue of the symmetric `MᵀM`, by the trigonometric (Smith 1961)
/// closed form. No iteration, no allocation.
pub fn smallest_singular_value(m: &Matrix3<f64>) -> f64 {
    let a = m.transpose() * m;
    let p1 = a[(0, 1)].powi(2) + a[(0, 2)].powi(2) + a[(1, 2)].powi(2);
    let q = a.trace() / 3.0;
    if p1 <= 1e-300 {
        let d = a[(0, 0)].min(a[(1, 1)]).min(a[(2, 2)]);
        return d.max(0.0).sqrt();
    }
    let p2 = (a[(0, 0)] - q).powi(2) + (a[(1, 1)] - q).powi(2) + (a[(2, 2)] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = (a - Matrix3::identity() * q) / p;
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    // eigenvalues q + 2p cos(phi + 2πk/3); the smallest is k = 1
    let lmin = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    lmin.max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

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
