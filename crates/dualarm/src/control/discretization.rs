//! How a sampled controller discretises eq. (19) (`controller.discretization`;
//! docs/digital-control.md#why-about-175-hz).
//!
//! * `euler` (the default): the continuous law evaluated at the sample t_k,
//!   its torque held over the period, its states stepped by forward Euler.
//!   Stable only above the critical rate of [`super::sampled_stability`].
//! * `implicit`: the law evaluated at the errors it predicts for the end of
//!   the period, `t_k + T`, under its own torque — backward Euler of the
//!   closed-loop error dynamics (the implicit discretisation of V. Acary and
//!   B. Brogliato, "Implicit Euler numerical scheme and chattering-free
//!   implementation of sliding mode systems", Systems & Control Letters 59,
//!   2010, 284–293, applied to the whole feedback of eq. 19). In the
//!   controller's model the feedback of eq. (19) is, in object coordinates,
//!   a force `f = D ė + P e` (f0's `Ĥ Λ ė`, `Aᵀ K_s A (ė + Λ e)`, the object
//!   model's `Y₀(γ ė) σ̂₀`):
//!
//!   ```text
//!   D = M_f Λ + K + diag(M̂ γ_x, M̂ γ_y, Ĵ γ_θ),   P = K Λ,   K = Aᵀ K_s A
//!   ```
//!
//!   (M_f the z-space inertia f0 multiplies Λė by: the nominal arms', plus the
//!   nominal object's in the paper variant). It changes the error's
//!   acceleration by `−M_c⁻¹ f` (M_c the controller's model of the plant's
//!   z-space inertia, the nominal arms' plus diag(M̂, M̂, Ĵ)); held over T,
//!
//!   ```text
//!   ė' = ė − T a,   e' = e + T ė − T²/2 a,   a = M_c⁻¹ (D ė' + P e')
//!   ⇒ (M_c + T D + T²/2 P) a = D ė + P (e + T ė)
//!   ```
//!
//!   one 3×3 solve. The feedback of eq. (19) (f0's a and v, K_s ξ, the γ ė
//!   of F_z^d's z̈_r) then reads (e', ė') instead of (e, ė); the network's
//!   input and the update laws (Ŵ's ξ, the object model's s₀ and Y₀) keep the
//!   measured errors: a predicted motion that a disturbance prevents would
//!   otherwise drive them the wrong way (measured: with the predicted s₀,
//!   M̂ of paper-no-nn runs away at 200 Hz). As T → 0, (e', ė') → (e, ė):
//!   the continuous law. With the exact model the loop is stable at every period (backward
//!   Euler of a stable linear system is stable); a model whose inertia is off
//!   by a factor c scales the correction by 1/c, stable for c > 1/2
//!   (docs/digital-control.md).

use nalgebra::{Matrix3, Vector2};
use serde::{Deserialize, Serialize};

use super::nominal::Variant;
use super::{Gains, TrackingError};
use crate::model::{DualArm, GraspKinematics};

/// `controller.discretization`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Discretization {
    /// The continuous law at t_k, held; forward-Euler states (today's sampled loop).
    #[default]
    Euler,
    /// The law at the errors predicted for t_k + T (module docs).
    Implicit,
}

impl Discretization {
    /// Every design, as written in a scenario.
    pub const ALL: [&'static str; 2] = ["euler", "implicit"];

    /// True for the default.
    pub fn is_euler(&self) -> bool {
        *self == Discretization::Euler
    }
}

/// The z-space inertia of the nominal arms, `Σ_i A_iᵀ Ĥ_i A_i`, kg (kg m² on θ).
pub fn arms_inertia(model: &DualArm, kin: &GraspKinematics) -> Matrix3<f64> {
    let mut m = Matrix3::zeros();
    for i in 0..2 {
        let h = model.arms[i].mass_matrix_at(&kin.link_trig[i]);
        m += kin.a[i].transpose() * h * kin.a[i];
    }
    m
}

/// `K = Aᵀ K_s A`, the joint-space gain seen in object coordinates.
pub fn object_gain(kin: &GraspKinematics, gains: &Gains) -> Matrix3<f64> {
    let mut k = Matrix3::zeros();
    for i in 0..2 {
        let ks = Matrix3::from_diagonal(&gains.ks.fixed_rows::<3>(3 * i).into_owned());
        k += kin.a[i].transpose() * ks * kin.a[i];
    }
    k
}

/// The feedback matrices `(D, P)` of the module docs and the controller's
/// inertia model M_c, at `kin`; `sigma_hat` is σ̂₀ when eq. (19) has an object model.
pub fn feedback_matrices(
    model: &DualArm,
    kin: &GraspKinematics,
    gains: &Gains,
    variant: Variant,
    sigma_hat: Option<Vector2<f64>>,
) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let arms = arms_inertia(model, kin);
    let m_f = if variant == Variant::Paper { arms + model.object.mass_matrix() } else { arms };
    let lambda = Matrix3::from_diagonal(&gains.lambda);
    let k = object_gain(kin, gains);
    let mut d = m_f * lambda + k;
    let mut m_c = arms;
    if let Some(s) = sigma_hat {
        let obj = nalgebra::Vector3::new(s.x, s.x, s.y);
        d += Matrix3::from_diagonal(&obj.component_mul(&gains.gamma));
        m_c += Matrix3::from_diagonal(&obj);
    } else {
        m_c += model.object.mass_matrix();
    }
    (d, k * lambda, m_c)
}

/// The errors the implicit design evaluates the law at (module docs): those
/// predicted for `t + period` from `err` at t, with `s' = ė' + Λ e'`.
pub fn implicit_errors(
    model: &DualArm,
    kin: &GraspKinematics,
    err: &TrackingError,
    gains: &Gains,
    variant: Variant,
    sigma_hat: Option<Vector2<f64>>,
    period: f64,
) -> TrackingError {
    let t = period;
    let (d, p, m_c) = feedback_matrices(model, kin, gains, variant, sigma_hat);
    let lhs = m_c + d * t + p * (0.5 * t * t);
    let rhs = d * err.e_dot + p * (err.e + err.e_dot * t);
    let a = lhs.lu().solve(&rhs).unwrap_or_else(nalgebra::Vector3::zeros);
    let e_dot = err.e_dot - a * t;
    let e = err.e + err.e_dot * t - a * (0.5 * t * t);
    TrackingError { e, e_dot, s: e_dot + gains.lambda.component_mul(&e) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// One axis, no coupling: the implicit step is backward Euler of
    /// ë = −(d ė + p e)/m held over T, so it lands on the solution of
    /// (1 + T d/m + T² p/(2m)) a = (d ė + p (e + T ė))/m.
    #[test]
    fn the_prediction_satisfies_the_implicit_equations() {
        let sc = crate::Scenario::default();
        let ex = sc.build().unwrap();
        let np = ex.system.plant_dim();
        let kin = GraspKinematics::measured(&ex.system.plant, 0.0, &ex.x0[..np]).unwrap();
        let gains = sc.gains().unwrap();
        let err = TrackingError { e: Vector3::new(1e-3, -2e-3, 5e-3), e_dot: Vector3::new(0.02, 0.01, -0.03), s: Vector3::zeros() };
        let sigma = Some(Vector2::new(0.8, 0.03));
        for t in [1e-4, 1e-2, 5e-2] {
            let next = implicit_errors(&ex.nominal, &kin, &err, &gains, Variant::Paper, sigma, t);
            let (d, p, m_c) = feedback_matrices(&ex.nominal, &kin, &gains, Variant::Paper, sigma);
            let a = m_c.try_inverse().unwrap() * (d * next.e_dot + p * next.e);
            assert!((next.e_dot - (err.e_dot - a * t)).norm() < 1e-12 * (1.0 + err.e_dot.norm()), "T = {t}");
            assert!((next.e - (err.e + err.e_dot * t - a * (0.5 * t * t))).norm() < 1e-12, "T = {t}");
        }
        // and tends to the sampled errors as T → 0
        let next = implicit_errors(&ex.nominal, &kin, &err, &gains, Variant::Paper, sigma, 1e-9);
        assert!((next.e - err.e).norm() < 1e-9 && (next.e_dot - err.e_dot).norm() < 1e-6);
    }
}
