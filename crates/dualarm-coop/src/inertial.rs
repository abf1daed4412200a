//! The ten inertial parameters of a rigid body and their physically
//! consistent form (docs/spatial-cooperation.md#the-object).
//!
//! `π = (m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)` (Pinocchio's
//! order, `h = m c`, `I` about the body frame's origin). They belong to a
//! real mass distribution iff the pseudo-inertia
//! `P(π) = [[Σ, h], [hᵀ, m]]`, `Σ = ½ tr(I) 1 − I = ∫ x xᵀ dm`, is positive
//! semidefinite (Wensing, Kim, Slotine, *Linear matrix inequalities for
//! physically consistent inertial parameter identification*, IEEE RA-L 2017).
//!
//! The log-Cholesky parameters `θ = (α, d₁, d₂, d₃, s₁₂, s₂₃, s₁₃, t₁, t₂, t₃)`
//! (Rucker, Wensing, *Smooth parameterization of rigid-body inertia*, IEEE
//! RA-L 2022) write `P = U Uᵀ` with
//! `U = e^α [[e^{d₁}, s₁₂, s₁₃, t₁], [0, e^{d₂}, s₂₃, t₂], [0, 0, e^{d₃}, t₃], [0, 0, 0, 1]]`:
//! every θ ∈ ℝ¹⁰ gives a positive definite P (m = e^{2α} > 0), and every
//! positive definite P has exactly one θ. Adapting θ keeps the estimate
//! physically consistent by construction.

use nalgebra::{Matrix3, Matrix4, SMatrix};

/// Ten inertial parameters (module docs).
pub type Params = [f64; 10];

/// The pseudo-inertia `P(π)` (4×4, symmetric).
pub fn pseudo_inertia(p: &Params) -> Matrix4<f64> {
    let i = Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]);
    let sigma = Matrix3::identity() * (0.5 * i.trace()) - i;
    let mut j = Matrix4::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&sigma);
    for k in 0..3 {
        j[(k, 3)] = p[1 + k];
        j[(3, k)] = p[1 + k];
    }
    j[(3, 3)] = p[0];
    j
}

/// `π` from a pseudo-inertia (the inverse of [`pseudo_inertia`]): `m = P₄₄`,
/// `h = P₁:₃,₄`, `I = tr(Σ) 1 − Σ`.
pub fn from_pseudo_inertia(j: &Matrix4<f64>) -> Params {
    let sigma = j.fixed_view::<3, 3>(0, 0);
    let tr = sigma.trace();
    let i = |r: usize, c: usize| if r == c { tr - sigma[(r, c)] } else { -0.5 * (sigma[(r, c)] + sigma[(c, r)]) };
    [j[(3, 3)], j[(0, 3)], j[(1, 3)], j[(2, 3)], i(0, 0), i(0, 1), i(1, 1), i(0, 2), i(1, 2), i(2, 2)]
}

/// The smallest eigenvalue of the pseudo-inertia: ≥ 0 iff `π` is physically consistent.
pub fn consistency_margin(p: &Params) -> f64 {
    pseudo_inertia(p).symmetric_eigenvalues().min()
}

/// `U(θ)` (module docs).
fn upper(theta: &Params) -> Matrix4<f64> {
    let [alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3] = *theta;
    Matrix4::new(d1.exp(), s12, s13, t1, 0.0, d2.exp(), s23, t2, 0.0, 0.0, d3.exp(), t3, 0.0, 0.0, 0.0, 1.0) * alpha.exp()
}

/// `π(θ)`, always physically consistent.
pub fn params_from_log_cholesky(theta: &Params) -> Params {
    let u = upper(theta);
    from_pseudo_inertia(&(u * u.transpose()))
}

/// `∂π/∂θ` (10×10, column k the derivative along θ_k): `∂P = ∂U Uᵀ + U ∂Uᵀ`.
pub fn log_cholesky_jacobian(theta: &Params) -> SMatrix<f64, 10, 10> {
    let u = upper(theta);
    let ea = theta[0].exp();
    let mut out = SMatrix::<f64, 10, 10>::zeros();
    for k in 0..10 {
        let du = match k {
            0 => u,
            1..=3 => {
                let mut d = Matrix4::zeros();
                d[(k - 1, k - 1)] = ea * theta[k].exp();
                d
            }
            _ => {
                let (r, c) = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)][k - 4];
                let mut d = Matrix4::zeros();
                d[(r, c)] = ea;
                d
            }
        };
        let dj = du * u.transpose() + u * du.transpose();
        let dp = from_pseudo_inertia(&dj);
        for (r, v) in dp.iter().enumerate() {
            out[(r, k)] = *v;
        }
    }
    out
}

/// The θ of a physically consistent `π` (positive definite pseudo-inertia);
/// None when it is not.
pub fn log_cholesky_from_params(p: &Params) -> Option<Params> {
    let j = pseudo_inertia(p);
    // P = U Uᵀ with U upper: reverse the order, take the lower Cholesky factor, reverse back
    let rev = Matrix4::from_fn(|r, c| j[(3 - r, 3 - c)]);
    let l = rev.cholesky()?.l();
    let u = Matrix4::from_fn(|r, c| l[(3 - r, 3 - c)]);
    let ea = u[(3, 3)];
    if ea.is_nan() || ea <= 0.0 {
        return None;
    }
    Some([
        ea.ln(),
        (u[(0, 0)] / ea).ln(),
        (u[(1, 1)] / ea).ln(),
        (u[(2, 2)] / ea).ln(),
        u[(0, 1)] / ea,
        u[(1, 2)] / ea,
        u[(0, 2)] / ea,
        u[(0, 3)] / ea,
        u[(1, 3)] / ea,
        u[(2, 3)] / ea,
    ])
}

/// The ten parameters of a uniform box of `mass` (kg) and edge lengths
/// `size` (m) along its axes, about its centre: `I = m/12 diag(b² + c², a² + c², a² + b²)`.
pub fn uniform_box(mass: f64, size: [f64; 3]) -> Params {
    let [a, b, c] = size.map(|x| x * x);
    let k = mass / 12.0;
    [mass, 0.0, 0.0, 0.0, k * (b + c), 0.0, k * (a + c), 0.0, 0.0, k * (a + b)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_cholesky_round_trips_and_its_jacobian_is_the_derivative() {
        let p = [2.0, 0.02, -0.01, 0.03, 0.05, 0.001, 0.04, -0.002, 0.003, 0.03];
        assert!(consistency_margin(&p) > 0.0);
        let theta = log_cholesky_from_params(&p).unwrap();
        let back = params_from_log_cholesky(&theta);
        for (a, b) in back.iter().zip(&p) {
            assert!((a - b).abs() < 1e-14, "{back:?} vs {p:?}");
        }
        let jac = log_cholesky_jacobian(&theta);
        for k in 0..10 {
            let h = 1e-6;
            let (mut tp, mut tm) = (theta, theta);
            tp[k] += h;
            tm[k] -= h;
            let (fp, fm) = (params_from_log_cholesky(&tp), params_from_log_cholesky(&tm));
            for r in 0..10 {
                let fd = (fp[r] - fm[r]) / (2.0 * h);
                assert!((fd - jac[(r, k)]).abs() < 1e-8 * (1.0 + fd.abs()), "∂π_{r}/∂θ_{k}: {fd} vs {}", jac[(r, k)]);
            }
        }
    }

    #[test]
    fn every_theta_is_consistent_and_a_point_mass_far_out_is_not_a_box() {
        let theta = [-3.0, 4.0, -5.0, 0.5, 7.0, -9.0, 3.0, 10.0, -20.0, 5.0];
        assert!(consistency_margin(&params_from_log_cholesky(&theta)) > -1e-9);
        // a negative moment of inertia is not physical
        let mut bad = uniform_box(2.0, [0.3, 0.2, 0.1]);
        bad[9] = -0.01;
        assert!(consistency_margin(&bad) < 0.0);
        assert!(log_cholesky_from_params(&bad).is_none());
    }
}
