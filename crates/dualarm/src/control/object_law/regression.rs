//! The object and the arms in one linear regression, from the joint torques
//! and the measured motion only (docs/model.md#the-object-laws-payload-identification).
//!
//! With the rigid grasp the closed chain is a Lagrangian system in z: its
//! generalised momentum and the rest of its dynamics are linear in the full
//! parameter vector φ = (M, J, β_1, β_2) (the object's mass and inertia, each
//! arm's six base parameters, [`crate::arm::regressor`]):
//!
//! ```text
//! Aᵀ τ = ṗ + r,   p = Y_p(z, ż) φ,   r = Y_r(z, ż) φ
//! p = H_z ż + Σ_i A_iᵀ H_i q̇_i
//! r = g_z + Σ_i (A_iᵀ G_i − A_iᵀ C_iᵀ q̇_i − Ȧ_iᵀ H_i q̇_i)
//! ```
//!
//! (Ḣ_i = C_i + C_iᵀ for the Christoffel C_i; `Aᵀτ = Σ A_iᵀ τ_i`). Both sides
//! through the filter `λ_f/(s + λ_f)` started at rest give a regression with
//! no acceleration in it,
//!
//! ```text
//! y = W φ,   y = [λ_f/(s+λ_f)] Aᵀτ,   W = λ_f Y_p − Z,   Ż = λ_f (λ_f Y_p − Y_r − Z)
//! ```
//!
//! (Slotine & Li, *Applied Nonlinear Control*, 1991, §9.3 "filtering"; the
//! momentum form avoids differentiating the regressor). The filter states Z
//! (3×14) and y (3) are controller states. The arms' parameters the law does
//! not identify are taken from the controller's nominal model and moved to the
//! left-hand side.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

use crate::arm::regressor::{absolute_map, ARM_PARAMETERS};
use crate::model::{DualArm, GraspKinematics};

/// Entries of φ: M, J, then arm 1's β, then arm 2's.
pub const FULL: usize = 2 + 2 * ARM_PARAMETERS;

/// A 3×14 regressor.
pub type FullRegressor = SMatrix<f64, 3, FULL>;

/// The full parameter vector φ = (M, J, β_1, β_2) of a model.
pub fn parameters(model: &DualArm) -> SVector<f64, FULL> {
    let mut phi = SVector::<f64, FULL>::zeros();
    phi[0] = model.object.mass();
    phi[1] = model.object.inertia();
    for i in 0..2 {
        phi.fixed_rows_mut::<ARM_PARAMETERS>(2 + ARM_PARAMETERS * i).copy_from(&model.arms[i].base_parameters());
    }
    phi
}

/// `(Y_p, Y_r)` at the kinematic state `kin` (module docs); `model` gives
/// the geometry and gravity (its masses are not read).
pub fn momentum_and_rest(model: &DualArm, kin: &GraspKinematics) -> (FullRegressor, FullRegressor) {
    let mut yp = FullRegressor::zeros();
    let mut yr = FullRegressor::zeros();
    let zd = kin.z_dot;
    yp[(0, 0)] = zd.x;
    yp[(1, 0)] = zd.y;
    yp[(2, 1)] = zd.z;
    yr[(1, 0)] = model.object.gravity();
    let t = absolute_map();
    for i in 0..2 {
        let arm = &model.arms[i];
        let ang = &kin.link_trig[i];
        // φ̇_i = T q̇_i = B_i ż with B_i = T A_i; Ḃ_i = T Ȧ_i
        let b: Matrix3<f64> = t * kin.a[i];
        let b_dot: Matrix3<f64> = t * kin.a_dot[i];
        let phi_dot = t * kin.q_dot[i];
        let u = arm.momentum_regressor(ang, &phi_dot);
        let v = arm.coriolis_transpose_regressor(ang, &phi_dot);
        let g = arm.gravity_regressor(ang);
        let col = 2 + ARM_PARAMETERS * i;
        yp.fixed_view_mut::<3, ARM_PARAMETERS>(0, col).copy_from(&(b.transpose() * u));
        yr.fixed_view_mut::<3, ARM_PARAMETERS>(0, col).copy_from(&(b.transpose() * (g - v) - b_dot.transpose() * u));
    }
    (yp, yr)
}

/// `Aᵀ τ = Σ_i A_iᵀ τ_i`: the joint torques as a wrench on the object's coordinates.
pub fn object_torque(kin: &GraspKinematics, tau: &Vector6<f64>) -> Vector3<f64> {
    kin.a[0].transpose() * tau.fixed_rows::<3>(0) + kin.a[1].transpose() * tau.fixed_rows::<3>(3)
}

/// The regression filter (module docs): `λ_f/(s + λ_f)` on both sides, and,
/// when the measured velocity lags the true one (q̇ from a filtered backward
/// difference, the pose from the joints), the same lag `F_v` on every term
/// that does not pass through the measured velocity, so both sides lag alike:
///
/// ```text
/// without lag: W = λ_f Y_p − Z,          Ż = λ_f (λ_f Y_p − Y_r − Z),            y = L_f[Aᵀτ]
/// with lag:    W = λ_f Y_p − Z + F_v[B], Ż = λ_f (λ_f Y_p − Z), Ḃ = λ_f (Y_r − B), y = F_v[L_f[Aᵀτ]]
/// ```
///
/// (the measured momentum p_m ≈ F_v[p], so λ_f (p_m − L_f[p_m]) ≈ F_v[L_f[ṗ]]).
/// F_v is first order, `ẋ = ω_v (u − x)`; its rate is chosen where the key
/// enters so that its Euler step has the sensor's mean delay (its low-pass
/// and the half period of the backward difference).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Filter {
    /// λ_f, 1/s.
    pub lambda: f64,
    /// ω_v, 1/s, of the velocity's lag; None: the velocity does not lag.
    pub lag: Option<f64>,
}

const Z: usize = 3 * FULL;

impl Filter {
    /// Its number of states: 45 without lag (Z, y), 132 with (Z, B, F_v[B], L_f[Aᵀτ], y).
    pub fn dim(&self) -> usize {
        match self.lag {
            None => Z + 3,
            Some(_) => 3 * Z + 6,
        }
    }

    /// The filtered regression `y = W φ` at the filter state `x`.
    pub fn filtered(&self, yp: &FullRegressor, x: &[f64]) -> (FullRegressor, Vector3<f64>) {
        let z = FullRegressor::from_column_slice(&x[..Z]);
        let mut w = yp * self.lambda - z;
        let y_at = if self.lag.is_some() {
            w += FullRegressor::from_column_slice(&x[2 * Z..3 * Z]);
            3 * Z + 3
        } else {
            Z
        };
        (w, Vector3::new(x[y_at], x[y_at + 1], x[y_at + 2]))
    }

    /// The filter's rates at state `x` for the regressors `(Y_p, Y_r)` and `Aᵀτ`.
    pub fn rates(&self, yp: &FullRegressor, yr: &FullRegressor, object_torque: &Vector3<f64>, x: &[f64], dx: &mut [f64]) {
        let l = self.lambda;
        match self.lag {
            None => {
                for c in 0..FULL {
                    for r in 0..3 {
                        let k = 3 * c + r;
                        dx[k] = l * (l * yp[(r, c)] - yr[(r, c)] - x[k]);
                    }
                }
                for r in 0..3 {
                    dx[Z + r] = l * (object_torque[r] - x[Z + r]);
                }
            }
            Some(wv) => {
                for c in 0..FULL {
                    for r in 0..3 {
                        let k = 3 * c + r;
                        dx[k] = l * (l * yp[(r, c)] - x[k]);
                        dx[Z + k] = l * (yr[(r, c)] - x[Z + k]);
                        dx[2 * Z + k] = wv * (x[Z + k] - x[2 * Z + k]);
                    }
                }
                for r in 0..3 {
                    dx[3 * Z + r] = l * (object_torque[r] - x[3 * Z + r]);
                    dx[3 * Z + 3 + r] = wv * (x[3 * Z + r] - x[3 * Z + 3 + r]);
                }
            }
        }
    }
}

/// How a law's p free parameters θ map to φ = (M, J, β_1, β_2):
/// `φ = B θ + φ_fixed`, with B's first two columns the object's M and J
/// (`controller.identification.arms`). Columns of unit vectors identify
/// entries of φ; a column holding an arm's nominal β identifies that arm's
/// scale (every mass and inertia of the arm times one factor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basis {
    columns: [SVector<f64, FULL>; FULL],
    len: usize,
    fixed: SVector<f64, FULL>,
    theta0: [f64; FULL],
}

impl Basis {
    /// The entries `indices` of φ free (M and J first), the others fixed at `nominal`.
    pub fn entries(indices: &[usize], nominal: &SVector<f64, FULL>) -> Self {
        debug_assert!(indices.len() >= 2 && indices[0] == 0 && indices[1] == 1 && indices.len() <= FULL);
        let mut b = Self { columns: [SVector::zeros(); FULL], len: indices.len(), fixed: *nominal, theta0: [0.0; FULL] };
        for (j, &k) in indices.iter().enumerate() {
            b.columns[j][k] = 1.0;
            b.fixed[k] = 0.0;
            b.theta0[j] = nominal[k];
        }
        b
    }

    /// M, J and one scale per arm: `β_i = κ_i β_nom,i` (κ_i(0) = 1).
    pub fn arm_scales(nominal: &SVector<f64, FULL>) -> Self {
        let mut b = Self::entries(&[0, 1], nominal);
        for i in 0..2 {
            let rows = 2 + ARM_PARAMETERS * i..2 + ARM_PARAMETERS * (i + 1);
            for k in rows {
                b.columns[2 + i][k] = nominal[k];
                b.fixed[k] = 0.0;
            }
            b.theta0[2 + i] = 1.0;
        }
        b.len = 4;
        b
    }

    /// p, the number of free parameters.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Never empty: (M, J) are always free.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// θ₀, the free parameters of the nominal model.
    pub fn theta0(&self) -> &[f64] {
        &self.theta0[..self.len]
    }
}

/// The free columns `W_S = W B` (3×p, row-major into `w_s`) and the
/// left-hand side with the fixed part moved over, `y_S = y − W φ_fixed`.
pub fn select(w: &FullRegressor, y: &Vector3<f64>, basis: &Basis, w_s: &mut [f64]) -> Vector3<f64> {
    let p = basis.len();
    for j in 0..p {
        let c = w * basis.columns[j];
        for r in 0..3 {
            w_s[r * p + j] = c[r];
        }
    }
    y - w * basis.fixed
}

/// The information rates `Q̇ = W_Sᵀ W_S − ℓ Q` (p×p row-major) and
/// `v̇ = W_Sᵀ y_S − ℓ v` (p) at `Q = q`, `v = v`.
pub fn information_rates(w_s: &[f64], y_s: &Vector3<f64>, p: usize, forgetting: f64, q: &[f64], v: &[f64], dq: &mut [f64], dv: &mut [f64]) {
    for a in 0..p {
        for b in 0..p {
            let s = w_s[a] * w_s[b] + w_s[p + a] * w_s[p + b] + w_s[2 * p + a] * w_s[2 * p + b];
            dq[a * p + b] = s - forgetting * q[a * p + b];
        }
        dv[a] = w_s[a] * y_s.x + w_s[p + a] * y_s.y + w_s[2 * p + a] * y_s.z - forgetting * v[a];
    }
}

/// The object's information after the free arm parameters are eliminated:
/// the Schur complement `S = Q_oo − Q_oa Q_aa⁺ Q_ao` (2×2, as (S_MM, S_MJ, S_JJ))
/// and `r_S = r_o − Q_oa Q_aa⁺ r_a`, for `Q θ = r` over the p free parameters
/// with (M, J) first. A direction of Q_aa with no information is left out (Q_aa⁺).
pub fn object_information(q: &[f64], r: &[f64], p: usize) -> ([f64; 3], [f64; 2]) {
    let mut s = [q[0], q[1], q[p + 1]];
    let mut rs = [r[0], r[1]];
    let na = p - 2;
    if na > 0 {
        let mut qaa = [0.0; super::dense::MAX * super::dense::MAX];
        // right-hand sides: the two columns Q_ao and r_a
        let mut rhs = [0.0; super::dense::MAX * 3];
        for i in 0..na {
            for j in 0..na {
                qaa[i * na + j] = q[(i + 2) * p + j + 2];
            }
            rhs[i * 3] = q[(i + 2) * p];
            rhs[i * 3 + 1] = q[(i + 2) * p + 1];
            rhs[i * 3 + 2] = r[i + 2];
        }
        super::dense::solve_spd(&qaa, na, 0.0, &mut rhs, 3);
        for i in 0..na {
            let (q_m, q_j) = (q[i + 2], q[p + i + 2]);
            s[0] -= q_m * rhs[i * 3];
            s[1] -= q_m * rhs[i * 3 + 1];
            s[2] -= q_j * rhs[i * 3 + 1];
            rs[0] -= q_m * rhs[i * 3 + 2];
            rs[1] -= q_j * rhs[i * 3 + 2];
        }
    }
    (s, rs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::Plant;
    use crate::Scenario;

    /// Along a motion of the rigid plant under a constant torque, `Aᵀτ − r`
    /// equals the rate of the momentum `p = Y_p φ` (central difference).
    #[test]
    fn momentum_rate_plus_rest_is_the_object_torque() {
        let ex = Scenario::default().build().unwrap();
        let model = &ex.model;
        let phi = parameters(model);
        let crate::experiment::AnyPlant::Rigid(plant) = &ex.system.plant else { panic!("rigid") };
        let mut x = ex.x0[..6].to_vec();
        // moving: start with a velocity
        x[3] = 0.2;
        x[4] = -0.3;
        x[5] = 0.5;
        let tau = Vector6::new(40.0, 10.0, -3.0, -20.0, 15.0, 4.0);
        let momentum = |x: &[f64]| {
            let mut kin = GraspKinematics::default();
            plant.measure(0.0, x, &mut kin).unwrap();
            momentum_and_rest(model, &kin).0 * phi
        };
        let mut kin = GraspKinematics::default();
        plant.measure(0.0, &x, &mut kin).unwrap();
        let (_, yr) = momentum_and_rest(model, &kin);
        let rest = yr * phi;
        let lhs = object_torque(&kin, &tau) - rest;
        // the plant's own rates: ż, z̈ under τ; step x by ± h along them
        let mut dx = vec![0.0; 6];
        let mut out = crate::plant::PlantOutputs::default();
        plant.derivative(0.0, &x, &kin, &tau, &mut dx, &mut out).unwrap();
        let h = 1e-6;
        let step = |s: f64| x.iter().zip(&dx).map(|(a, b)| a + s * h * b).collect::<Vec<_>>();
        let p_dot = (momentum(&step(1.0)) - momentum(&step(-1.0))) / (2.0 * h);
        assert!((p_dot - lhs).norm() < 1e-6 * lhs.norm().max(1.0), "ṗ = {p_dot}, Aᵀτ − r = {lhs}");
    }

    #[test]
    fn the_object_information_of_independent_columns_is_the_object_block() {
        // Q = diag(2, 3, 5): nothing to eliminate beyond the object block
        let q = [2.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 5.0];
        let (s, rs) = object_information(&q, &[1.0, 2.0, 7.0], 3);
        assert_eq!(s, [2.0, 0.0, 3.0]);
        assert_eq!(rs, [1.0, 2.0]);
        // a third column equal to the first: M is not identifiable (S_MM = 0)
        let w = [[1.0, 0.0, 1.0], [0.0, 1.0, 0.0], [2.0, 0.5, 2.0]];
        let mut q = [0.0; 9];
        for row in &w {
            for a in 0..3 {
                for b in 0..3 {
                    q[a * 3 + b] += row[a] * row[b];
                }
            }
        }
        let (s, _) = object_information(&q, &[0.0; 3], 3);
        assert!(s[0].abs() < 1e-12, "{s:?}");
        assert!(s[2] > 0.1, "J stays identifiable: {s:?}");
    }
}
