//! Dynamic regressor extension and mixing on the object's parameters
//! (`controller.object_law = "drem"`; docs/model.md#drem).
//!
//! S. Aranovskiy, A. Bobtsov, R. Ortega and A. Pyrkin, "Performance
//! enhancement of parameter estimators via dynamic regressor extension and
//! mixing", IEEE TAC 62(7), 2017, 3546–3550. The regression y_S = W_S θ (3
//! equations, p unknowns) is extended by the memory (Kreisselmeier's filter)
//! to `Q θ = r` (p×p), the arms' free parameters are eliminated (the Schur
//! complement, [`super::regression::object_information`]), `S θ_o = r_S`
//! (2×2), and the mixing step multiplies by adj(S):
//!
//! ```text
//! Δ θ_i = 𝒴_i,   Δ = det S / n,   𝒴 = adj(S) r_S / n,   n = (S_MM + p_M)(S_JJ + p_J)
//! dθ̂_i/dt = γ Δ (𝒴_i − Δ θ̂_i)          (i = M, J: two scalar regressions)
//! ```
//!
//! The normalisation n (p the prior weights) keeps Δ in [0, 1), so each
//! parameter converges monotonically at the rate γΔ² once Δ > 0, and the
//! sampled loop's Euler step is stable for `T γ < 2`. Δ is the law's own
//! excitation condition. A pure estimator: no tracking term. Assumptions as
//! for composite.

use super::regression::object_information;
use super::Identification;

/// The normalised Δ and 𝒴 of the module docs.
pub fn mixing(id: &Identification, q: &[f64], r: &[f64]) -> (f64, [f64; 2]) {
    let (s, rs) = object_information(q, r, id.free.len());
    let n = (s[0] + id.prior_of(0)) * (s[2] + id.prior_of(1));
    let det = (s[0] * s[2] - s[1] * s[1]).max(0.0);
    // adj(S) = [[S_JJ, −S_MJ], [−S_MJ, S_MM]]
    let y = [(s[2] * rs[0] - s[1] * rs[1]) / n, (s[0] * rs[1] - s[1] * rs[0]) / n];
    (det / n, y)
}

/// `dθ̂_o/dt` of (M̂, Ĵ) into `dtheta`.
pub(super) fn estimate_rate(id: &Identification, theta: &[f64], q: &[f64], r: &[f64], dtheta: &mut [f64]) {
    let gamma = id.gain;
    let (delta, y) = mixing(id, q, r);
    for i in 0..2 {
        dtheta[i] = gamma * delta * (y[i] - delta * theta[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::identification;
    use super::super::{ArmIdentification, ObjectLaw};
    use super::*;

    /// p = 2 (nothing to eliminate): Δ = det Q / n, 𝒴 = adj(Q) r / n,
    /// `dθ̂_i/dt = γ Δ (𝒴_i − Δ θ̂_i)`; and with Q θ* = r the mixed
    /// regressions are exact, 𝒴 = Δ θ*.
    #[test]
    fn one_step_against_a_hand_computation() {
        let id = identification(ObjectLaw::Drem, ArmIdentification::Nominal, 0.0);
        let gamma = super::super::DEFAULT_DREM_GAIN;
        let (p1, p2) = (id.prior_of(0), id.prior_of(1));
        let q = [40.0, 3.0, 3.0, 2.0];
        let star = [1.5, 0.06];
        let r = [40.0 * star[0] + 3.0 * star[1], 3.0 * star[0] + 2.0 * star[1]];
        let n = (40.0 + p1) * (2.0 + p2);
        let delta = (80.0 - 9.0) / n;
        let (dl, y) = mixing(&id, &q, &r);
        assert!((dl - delta).abs() < 1e-15);
        for i in 0..2 {
            assert!((y[i] - delta * star[i]).abs() < 1e-12, "𝒴 = Δ θ*");
        }
        let theta = [1.0, 0.04];
        let mut d = [0.0; 2];
        estimate_rate(&id, &theta, &q, &r, &mut d);
        for i in 0..2 {
            assert!((d[i] - gamma * delta * delta * (star[i] - theta[i])).abs() < 1e-10, "{i}: {}", d[i]);
        }
    }
}
