//! Composite learning with an information memory
//! (`controller.object_law = "memory"`; docs/model.md#memory).
//!
//! Y. Pan and H. Yu, "Composite learning from adaptive dynamic surface
//! control", IEEE TAC 61(9), 2016, 2603–2609, and "Composite learning robot
//! control with guaranteed parameter convergence", Automatica 89, 2018,
//! 398–406: the tracking term plus the prediction error of a memory of the
//! regression, `Q θ − r` with `Q = ∫ W_Sᵀ W_S`, `r = ∫ W_Sᵀ y_S`, which
//! converges exponentially once the memory is excited (σ_min(Q) > 0) —
//! interval excitation, not persistent excitation:
//!
//! ```text
//! dθ̂/dt = −k_t Γ₀ Y_tᵀ s₀ − κ N⁻¹ (Q θ̂ − r),   N = P₀⁻¹ + Q
//! ```
//!
//! Departures from the papers: the memory is the integral over the whole
//! run, or exponentially weighted with forgetting ℓ (`Q̇ = W_SᵀW_S − ℓQ`), not
//! Pan & Yu's sliding window kept at its most exciting instant (a latch the
//! continuous-time loop cannot integrate); and the memory term is normalised
//! by N (a least-squares metric instead of their constant gain), which makes
//! κ a rate in 1/s in every excited direction whatever the units, the
//! correlation of the parameters and the length of the run. N⁻¹Q has
//! eigenvalues in [0, 1), so the sampled loop's Euler step is stable for
//! `T κ < 2` (checked when the key enters). The projection onto the
//! consistent set is taken in the metric N, so the projected law still
//! descends `½ θᵀQθ − rᵀθ`. Assumptions as for composite.

use nalgebra::Vector2;

use super::dense::{solve_spd, MAX};
use super::Identification;

/// N = P₀⁻¹ + Q (p×p row-major) into `n`.
pub(super) fn metric(id: &Identification, q: &[f64], n: &mut [f64]) {
    let p = id.free.len();
    n[..p * p].copy_from_slice(&q[..p * p]);
    for j in 0..p {
        n[j * p + j] += id.prior_of(j);
    }
}

/// `dθ̂/dt` of all p free parameters into `dtheta`; `track` = k_t Γ₀ Y₀ᵀ s₀
/// on (M, J); with `projection`, its outward part on the active faces of the
/// consistent set removed in the metric N.
pub(super) fn estimate_rate(id: &Identification, theta: &[f64], q: &[f64], r: &[f64], track: &Vector2<f64>, projection: bool, dtheta: &mut [f64]) {
    let p = id.free.len();
    let mut n = [0.0; MAX * MAX];
    metric(id, q, &mut n);
    let mut e = [0.0; MAX];
    for a in 0..p {
        e[a] = -r[a];
        for b in 0..p {
            e[a] += q[a * p + b] * theta[b];
        }
    }
    solve_spd(&n, p, 0.0, &mut e, 1);
    for a in 0..p {
        dtheta[a] = -id.gain * e[a];
    }
    dtheta[0] -= track.x;
    dtheta[1] -= track.y;
    if projection {
        let sigma = Vector2::new(theta[0], theta[1]);
        // twice over the faces: a vertex has two
        for _ in 0..2 {
            for normal in id.set.active_normals(&sigma) {
                let outward = normal.x * dtheta[0] + normal.y * dtheta[1];
                if outward > 0.0 {
                    // v ← v − (aᵀv / aᵀN⁻¹a) N⁻¹a
                    let mut na = [0.0; MAX];
                    na[0] = normal.x;
                    na[1] = normal.y;
                    solve_spd(&n, p, 0.0, &mut na, 1);
                    let k = outward / (normal.x * na[0] + normal.y * na[1]);
                    for a in 0..p {
                        dtheta[a] -= k * na[a];
                    }
                }
            }
        }
        if id.set.active_normals(&sigma).any(|a| a.x * dtheta[0] + a.y * dtheta[1] > 1e-12 * (dtheta[0].abs() + dtheta[1].abs())) {
            dtheta[..p].fill(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::identification;
    use super::super::{ArmIdentification, ObjectLaw};
    use super::*;

    /// p = 2: `dθ̂/dt = −track − κ N⁻¹ (Qθ̂ − r)` with N = P₀⁻¹ + Q by the 2×2 inverse.
    #[test]
    fn one_step_against_a_hand_computation() {
        let id = identification(ObjectLaw::Memory, ArmIdentification::Nominal, 0.0);
        let kappa = super::super::DEFAULT_MEMORY_GAIN;
        let (p1, p2) = (id.prior_of(0), id.prior_of(1));
        let q = [40.0, 3.0, 3.0, 2.0];
        let r = [50.0, 0.4];
        let theta = [1.1, 0.05];
        let mut d = [0.0; 2];
        estimate_rate(&id, &theta, &q, &r, &Vector2::new(0.3, -0.2), false, &mut d);
        let e0 = 40.0 * 1.1 + 3.0 * 0.05 - 50.0;
        let e1 = 3.0 * 1.1 + 2.0 * 0.05 - 0.4;
        let (a, b, c) = (40.0 + p1, 3.0, 2.0 + p2);
        let det = a * c - b * b;
        let (x0, x1) = ((c * e0 - b * e1) / det, (a * e1 - b * e0) / det);
        assert!((d[0] - (-kappa * x0 - 0.3)).abs() < 1e-12, "{}", d[0]);
        assert!((d[1] - (-kappa * x1 + 0.2)).abs() < 1e-12, "{}", d[1]);
    }

    /// On the face J = R² M, a rate pushing J up keeps no outward part, and the
    /// projected law still descends ½ θᵀQθ − rᵀθ.
    #[test]
    fn the_projected_rate_stays_in_the_set_and_descends() {
        let id = identification(ObjectLaw::Memory, ArmIdentification::Nominal, 0.0);
        let q = [40.0, -3.0, -3.0, 2.0];
        let r = [0.0, 10.0];
        let theta = [1.0, 0.125];
        let mut d = [0.0; 2];
        estimate_rate(&id, &theta, &q, &r, &Vector2::zeros(), true, &mut d);
        assert!(d[1] <= 0.125 * d[0] + 1e-12, "{d:?}");
        let grad = [40.0 * theta[0] - 3.0 * theta[1] - r[0], -3.0 * theta[0] + 2.0 * theta[1] - r[1]];
        assert!(grad[0] * d[0] + grad[1] * d[1] <= 0.0, "{d:?}");
    }
}
