//! Composite adaptation with a least-squares gain, in information form
//! (`controller.object_law = "composite"`; docs/model.md#composite).
//!
//! J.-J. E. Slotine and W. Li, "Composite adaptive control of robot
//! manipulators", Automatica 25(4), 1989, 509–519: the parameter update is
//! driven by the tracking error and by the prediction error of the filtered
//! dynamics, with the least-squares gain P,
//!
//! ```text
//! dθ̂/dt = −P (k_t Y_tᵀ s₀ + W_Sᵀ (W_S θ̂ − y_S)),   d(P⁻¹)/dt = W_Sᵀ W_S − ℓ (P⁻¹ − P₀⁻¹)
//! ```
//!
//! (Y_t = [Y₀ 0]: the paper's tracking regressor on (M, J), none on the arms;
//! P₀ = diag(Γ₀, θ₀,a²/w₀): on (M, J) the paper's gain Γ₀ of eq. (17), so the
//! law starts as the paper's and the tracking term fades as information comes
//! in; on the arms' parameters the weak prior w₀. With P₀ = θ₀²/w₀ on (M, J)
//! too, 6·10⁴ kg² per N² s for M at the defaults, the tracking term's gain
//! made M̂ run away under sensor noise before any information came in
//! (docs/payload.md). ℓ = 0 is plain least squares, ℓ > 0 forgets towards the prior and keeps
//! P ≤ P₀: bounded-gain forgetting). Since `d(P⁻¹ θ̂)/dt` is then free of θ̂,
//! the law is carried exactly as two integrals of measured signals,
//!
//! ```text
//! Q = P⁻¹ − P₀⁻¹ = ∫ (W_Sᵀ W_S − ℓ Q),   b = P⁻¹ θ̂ = P₀⁻¹ θ₀ + ∫ (W_Sᵀ y_S − k_t Y_tᵀ s₀ − ℓ (b − P₀⁻¹ θ₀)),
//! θ̂ = (P₀⁻¹ + Q)⁻¹ b,
//! ```
//!
//! so neither RK4 nor the sampled loop's Euler step meets the stiffness of a
//! large P‖W‖² (the rates of Q and b do not depend on θ̂). Assumptions: the
//! rigid-grasp dynamics of the regression hold, the parameters are constant
//! (ℓ = 0) or slowly varying (ℓ > 0), and the fixed parameters are exact.

use nalgebra::Vector2;

use super::dense::{solve_spd, MAX};
use super::Identification;

/// All p estimated parameters `θ̂ = (P₀⁻¹ + Q)⁻¹ b` into `theta` (free order: M, J first).
pub fn parameters(id: &Identification, q: &[f64], b: &[f64], theta: &mut [f64]) {
    let p = id.free.len();
    let mut a = [0.0; MAX * MAX];
    a[..p * p].copy_from_slice(&q[..p * p]);
    for j in 0..p {
        a[j * p + j] += id.prior_of(j);
    }
    theta[..p].copy_from_slice(&b[..p]);
    solve_spd(&a, p, 0.0, theta, 1);
}

/// (M̂, Ĵ) before projection.
pub(super) fn estimate(id: &Identification, q: &[f64], b: &[f64]) -> Vector2<f64> {
    let mut theta = [0.0; MAX];
    parameters(id, q, b, &mut theta);
    Vector2::new(theta[0], theta[1])
}

/// Completes `db` (holding `W_Sᵀ y_S − ℓ b`) to b's rate: `+ ℓ P₀⁻¹ θ₀ − k_t Y_tᵀ s₀`
/// (`track` = k_t Y₀ᵀ s₀ on (M, J)).
pub(super) fn add_rates(id: &Identification, track: &Vector2<f64>, db: &mut [f64]) {
    let forgetting = id.forgetting;
    if forgetting != 0.0 {
        for (j, t) in id.free.theta0().iter().enumerate() {
            db[j] += forgetting * id.prior[j] * t;
        }
    }
    db[0] -= track.x;
    db[1] -= track.y;
}

#[cfg(test)]
mod tests {
    use super::super::tests::identification;
    use super::super::{ArmIdentification, ObjectLaw};
    use super::*;

    /// p = 2 (arms nominal): θ̂ = (P₀⁻¹ + Q)⁻¹ b by the 2×2 inverse, and b's
    /// rate `W_Sᵀ y_S − k_t Y₀ᵀ s₀` with the prior's forgetting term.
    #[test]
    fn one_step_against_a_hand_computation() {
        let id = identification(ObjectLaw::Composite, ArmIdentification::Nominal, 0.5);
        let (p1, p2) = (id.prior_of(0), id.prior_of(1));
        let q = [40.0, 3.0, 3.0, 2.0];
        let b = [50.0, 0.4];
        let (a, c, d) = (40.0 + p1, 3.0, 2.0 + p2);
        let det = a * d - c * c;
        let want = [(d * b[0] - c * b[1]) / det, (a * b[1] - c * b[0]) / det];
        let got = estimate(&id, &q, &b);
        assert!((got.x - want[0]).abs() < 1e-13 && (got.y - want[1]).abs() < 1e-13, "{got} vs {want:?}");
        // rate: ℓ = 0.5 adds ℓ P₀⁻¹ θ₀, the tracking term subtracts
        let mut db = [1.0, 2.0];
        add_rates(&id, &Vector2::new(0.25, -0.5), &mut db);
        let theta0 = (id.nominal[0], id.nominal[1]);
        assert!((db[0] - (1.0 + 0.5 * p1 * theta0.0 - 0.25)).abs() < 1e-13);
        assert!((db[1] - (2.0 + 0.5 * p2 * theta0.1 + 0.5)).abs() < 1e-13);
    }

    /// With Q growing as W_Sᵀ W_S and b as W_Sᵀ y_S − Y_tᵀ s₀, the estimate
    /// θ̂ = N⁻¹ b (N = P₀⁻¹ + Q) moves at `−P (Y_tᵀ s₀ + W_Sᵀ (W_S θ̂ − y_S))`
    /// (the law in the module docs; finite difference of one small step), and
    /// the tracking gain P(0) on (M, J) is Γ₀ once set by the controller's gains.
    #[test]
    fn the_information_form_moves_the_estimate_by_the_law() {
        let id = identification(ObjectLaw::Composite, ArmIdentification::Nominal, 0.0).with_tracking_gain(&Vector2::new(10.0, 4.0));
        assert_eq!((id.prior_of(0), id.prior_of(1)), (0.1, 0.25));
        let q = [40.0, 3.0, 3.0, 2.0];
        let b = [50.0, 0.4];
        let theta = estimate(&id, &q, &b);
        // one regression W (3×2), y, and a tracking term t
        let w = [[1.0, 0.2], [9.8, 0.0], [0.0, 0.5]];
        let y = [0.9, 8.0, 0.03];
        let t = Vector2::new(0.3, -0.1);
        let h = 1e-7;
        let mut dq = [0.0; 4];
        let mut db = [0.0; 2];
        for r in 0..3 {
            for a in 0..2 {
                db[a] += w[r][a] * y[r];
                for c in 0..2 {
                    dq[a * 2 + c] += w[r][a] * w[r][c];
                }
            }
        }
        add_rates(&id, &t, &mut db);
        let q2: Vec<f64> = q.iter().zip(&dq).map(|(a, b)| a + h * b).collect();
        let b2: Vec<f64> = b.iter().zip(&db).map(|(a, b)| a + h * b).collect();
        let rate = (estimate(&id, &q2, &b2) - theta) / h;
        let n = nalgebra::Matrix2::new(q[0] + 0.1, q[1], q[2], q[3] + 0.25);
        let wm = nalgebra::Matrix3x2::new(w[0][0], w[0][1], w[1][0], w[1][1], w[2][0], w[2][1]);
        let ym = nalgebra::Vector3::new(y[0], y[1], y[2]);
        let want = -n.try_inverse().unwrap() * (t + wm.transpose() * (wm * theta - ym));
        assert!((rate - want).norm() < 1e-5 * want.norm().max(1.0), "{rate} vs {want}");
    }
}
