//! Rotations: the exponential and logarithm of SO(3) (Rodrigues), and the
//! orientation error the controller uses (docs/spatial-cooperation.md#the-controller).
//!
//! `exp(ω) = 1 + sin θ [a] + (1 − cos θ) [a]²` with `θ = |ω|`, `a = ω/θ`;
//! `log` is its inverse on angles in `[0, π]` (Murray, Li, Sastry, *A
//! Mathematical Introduction to Robotic Manipulation*, 1994, §2.2).

use dualarm_spatial::se3::skew;
use nalgebra::{Matrix3, Vector3};

/// `exp([ω])`, the rotation by `|ω|` rad about `ω`.
pub fn exp(w: &Vector3<f64>) -> Matrix3<f64> {
    let theta2 = w.norm_squared();
    let k = skew(w);
    let (a, b) = if theta2 < 1e-8 {
        // sin θ / θ and (1 − cos θ)/θ² by their series
        (1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0, 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0)
    } else {
        let theta = theta2.sqrt();
        let (s, c) = theta.sin_cos();
        (s / theta, (1.0 - c) / theta2)
    };
    Matrix3::identity() + k * a + k * k * b
}

/// `log(R)^∨`: the rotation vector `θ a` with `θ ∈ [0, π]`, `exp(log(R)) = R`.
/// Accurate to rounding over the whole range (near 0 from the skew part,
/// near π from the symmetric part).
pub fn log(r: &Matrix3<f64>) -> Vector3<f64> {
    let vee = Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let sin2 = vee.norm(); // 2 sin θ
    let cos = 0.5 * (r.trace() - 1.0);
    let theta = sin2.atan2(2.0 * cos);
    if theta < 1e-4 {
        // θ / (2 sin θ) = ½ (1 + θ²/6 + …)
        return vee * (0.5 * (1.0 + theta * theta / 6.0));
    }
    if theta < std::f64::consts::PI - 1e-3 {
        return vee * (theta / sin2);
    }
    // near π: R + Rᵀ = 2 cos θ 1 + 2 (1 − cos θ) a aᵀ; the largest diagonal gives a
    let s = (r + r.transpose()) * 0.5;
    let one_minus = 1.0 - cos;
    let k = (0..3).max_by(|&i, &j| s[(i, i)].total_cmp(&s[(j, j)])).unwrap_or(0);
    let ak = ((s[(k, k)] - cos) / one_minus).max(0.0).sqrt();
    let mut a = Vector3::zeros();
    for i in 0..3 {
        a[i] = if i == k { ak } else { s[(i, k)] / (one_minus * ak) };
    }
    // the sign from the skew part (sin θ a = vee / 2)
    if a.dot(&vee) < 0.0 {
        a = -a;
    }
    a.normalize() * theta
}

/// The orientation error of `r` against the desired `r_d`, world axes:
/// `e_R = log(R_d Rᵀ)^∨`, the rotation that takes R to R_d; `|e_R|` is the
/// angle between them, rad.
pub fn orientation_error(r_d: &Matrix3<f64>, r: &Matrix3<f64>) -> Vector3<f64> {
    log(&(r_d * r.transpose()))
}

/// The rotation nearest `r` (its polar factor, by Newton's iteration
/// `R ← ½ (R + R⁻ᵀ)`; a few steps from a matrix near a rotation).
pub fn orthonormalize(r: &Matrix3<f64>) -> Matrix3<f64> {
    let mut x = *r;
    for _ in 0..4 {
        match x.try_inverse() {
            Some(inv) => x = (x + inv.transpose()) * 0.5,
            None => break,
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_inverts_exp_over_the_whole_range() {
        let axes = [Vector3::new(1.0, 2.0, -0.5), Vector3::new(0.0, 0.0, 1.0), Vector3::new(-0.3, 0.9, 0.1)];
        for a in axes {
            let a = a.normalize();
            for theta in [0.0, 1e-9, 1e-5, 1e-3, 0.5, 2.0, 3.0, std::f64::consts::PI - 1e-4, std::f64::consts::PI - 1e-7] {
                let w = a * theta;
                let r = exp(&w);
                assert!((r.transpose() * r - Matrix3::identity()).abs().max() < 1e-15);
                let back = log(&r);
                assert!((back - w).norm() < 1e-9 * (1.0 + theta), "θ = {theta}: {back:?} vs {w:?}");
                assert!((exp(&back) - r).abs().max() < 1e-14);
            }
        }
    }

    #[test]
    fn the_orientation_error_is_the_angle_between() {
        let r = exp(&Vector3::new(0.2, -0.4, 0.1));
        let d = exp(&Vector3::new(0.0, 0.0, 0.3)) * r;
        let e = orientation_error(&d, &r);
        assert!((e - Vector3::new(0.0, 0.0, 0.3)).norm() < 1e-14);
    }
}
