//! The rigid-grasp plant (docs/model.md#the-rigid-grasp-plant): both tips welded to the object,
//! a 3-DOF closed chain with state `(z, ż)`.
//!
//! Reduced dynamics (the paper's eq. 8 premultiplied by Aᵀ, Lemma 1):
//! `(H_z + Σ A_iᵀ H_i A_i) z̈ = Σ A_iᵀ (τ_i − H_i Ȧ_i ż − C_i q̇_i − G_i) − g_z`,
//! and the contact wrench `w_i = J_i⁻ᵀ (τ_i − H_i q̈_i − C_i q̇_i − G_i)`.

use nalgebra::{Matrix3, Vector2, Vector3, Vector6};

use super::{ContactWrench, Plant, PlantOutputs};
use crate::error::{PoseError, SimError};
use crate::grasp::side_sign;
use crate::linalg::SinCos;
use crate::model::{DualArm, GraspKinematics};

/// Default singularity threshold on σ_min(J_i), m (the Jacobian's position rows are in m).
pub const DEFAULT_SIGMA_THRESHOLD: f64 = 1e-3;

/// The rigid-grasp plant.
#[derive(Debug, Clone)]
pub struct RigidGrasp {
    model: DualArm,
    sigma_threshold: f64,
}

/// Converts an arm's wrench on the object `w = (F_x, F_y, M_z)` to the paper's
/// `(f_i, λ_i, n_i)`: `f_i = −(−1)^i F·u`, `λ_i = −F·n`, `n_i = M_z`, for θ
/// with sine and cosine `theta`.
pub fn paper_wrench(idx: usize, theta: SinCos, w: &Vector3<f64>) -> ContactWrench {
    let (s, c) = (theta.sin, theta.cos);
    let u = Vector2::new(c, s);
    let n = Vector2::new(-s, c);
    let f = Vector2::new(w.x, w.y);
    ContactWrench { f: -side_sign(idx) * f.dot(&u), lambda: -f.dot(&n), n: w.z }
}

fn split6(v: &Vector6<f64>) -> [Vector3<f64>; 2] {
    [Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5])]
}

impl RigidGrasp {
    /// A rigid-grasp plant of `model`; a pose with σ_min(J_i) < `sigma_threshold` ends the run.
    pub fn new(model: DualArm, sigma_threshold: f64) -> Self {
        Self { model, sigma_threshold }
    }

    /// The physical model.
    pub fn model(&self) -> &DualArm {
        &self.model
    }

    /// The grasp kinematics at `(z, ż)`.
    #[inline]
    pub fn kinematics(&self, z: &Vector3<f64>, z_dot: &Vector3<f64>) -> Result<GraspKinematics, PoseError> {
        let mut kin = GraspKinematics::default();
        self.kinematics_into(z, z_dot, &mut kin)?;
        Ok(kin)
    }

    /// [`RigidGrasp::kinematics`] written into `kin` (on an error `kin` is
    /// meaningless): the inverse kinematics' link trig, the joint angles
    /// computed when asked ([`GraspKinematics::q`]).
    #[inline]
    pub fn kinematics_into(&self, z: &Vector3<f64>, z_dot: &Vector3<f64>, kin: &mut GraspKinematics) -> Result<(), PoseError> {
        if !(z.iter().chain(z_dot.iter()).all(|v| v.is_finite())) {
            return Err(PoseError::NonFinite { what: "object state" });
        }
        let theta = SinCos::of(z.z);
        let ik = self.model.grasp_ik(z, theta)?;
        kin.set_from_grasp_ik(&self.model, z, z_dot, &ik, theta, self.sigma_threshold)
    }

    /// Forward dynamics at the kinematic state `kin` under `tau`: returns z̈ and
    /// each arm's wrench on the object `w_i = (F_x, F_y, M_z)`.
    pub fn forward_dynamics(&self, kin: &GraspKinematics, tau: &Vector6<f64>) -> (Vector3<f64>, [Vector3<f64>; 2]) {
        let obj = &self.model.object;
        let taus = split6(tau);
        let mut m = obj.mass_matrix();
        let mut rhs = -obj.gravity_wrench();
        let mut h = [Matrix3::zeros(); 2];
        let mut bias = [Vector3::zeros(); 2];
        for i in 0..2 {
            let arm = &self.model.arms[i];
            let ang = &kin.link_trig[i];
            h[i] = arm.mass_matrix_at(ang);
            // C_i q̇_i + G_i
            bias[i] = arm.coriolis_torque_at(ang, &kin.q_dot[i]) + arm.gravity_torque_at(ang);
            let at = kin.a[i].transpose();
            m += at * h[i] * kin.a[i];
            rhs += at * (taus[i] - h[i] * (kin.a_dot[i] * kin.z_dot) - bias[i]);
        }
        let z_ddot = m.cholesky().map(|c| c.solve(&rhs)).unwrap_or_else(|| Vector3::repeat(f64::NAN));
        let mut w = [Vector3::zeros(); 2];
        for i in 0..2 {
            let q_ddot = kin.a[i] * z_ddot + kin.a_dot[i] * kin.z_dot;
            w[i] = kin.j_inv[i].transpose() * (taus[i] - h[i] * q_ddot - bias[i]);
        }
        (z_ddot, w)
    }
}

impl Plant for RigidGrasp {
    fn state_dim(&self) -> usize {
        6
    }

    fn initial_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), SimError> {
        self.kinematics(z0, &Vector3::zeros()).map_err(|cause| SimError { t: 0.0, cause })?;
        x[..3].copy_from_slice(z0.as_slice());
        x[3..6].fill(0.0);
        Ok(())
    }

    fn measure(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<bool, SimError> {
        let z = Vector3::new(x[0], x[1], x[2]);
        let z_dot = Vector3::new(x[3], x[4], x[5]);
        self.kinematics_into(&z, &z_dot, kin).map_err(|cause| SimError { t, cause })?;
        Ok(true)
    }

    /// z (m, rad) at 1, ż at 1e3 ([`Plant::error_scale`]).
    fn error_scale(&self, scale: &mut [f64]) {
        scale[..3].fill(1.0);
        scale[3..6].fill(1e3);
    }

    fn derivative(&self, t: f64, _x: &[f64], kin: &GraspKinematics, tau: &Vector6<f64>, dxdt: &mut [f64], out: &mut PlantOutputs) -> Result<(), SimError> {
        let (z_ddot, w) = self.forward_dynamics(kin, tau);
        if !z_ddot.iter().all(|v| v.is_finite()) {
            return Err(SimError { t, cause: PoseError::NonFinite { what: "object acceleration" } });
        }
        dxdt[..3].copy_from_slice(kin.z_dot.as_slice());
        dxdt[3..6].copy_from_slice(z_ddot.as_slice());
        let theta = kin.theta_sin_cos;
        out.z_ddot = z_ddot;
        out.resultant = Vector3::zeros();
        for i in 0..2 {
            out.wrench[i] = paper_wrench(i, theta, &w[i]);
            out.resultant += self.model.grasp.contact_map(i, theta).transpose() * w[i];
        }
        Ok(())
    }

    fn energy(&self, x: &[f64]) -> Result<f64, SimError> {
        let z = Vector3::new(x[0], x[1], x[2]);
        let z_dot = Vector3::new(x[3], x[4], x[5]);
        let kin = self.kinematics(&z, &z_dot).map_err(|cause| SimError { t: f64::NAN, cause })?;
        let mut e = self.model.object.energy(z.y, &z_dot);
        let q = kin.q();
        for i in 0..2 {
            let arm = &self.model.arms[i];
            e += arm.kinetic_energy(&q[i], &kin.q_dot[i]) + arm.potential_energy(&q[i]);
        }
        Ok(e)
    }
}
