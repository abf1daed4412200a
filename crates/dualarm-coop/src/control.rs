//! The paper's controller, eq. (19), on SE(3), without its network
//! (docs/spatial-cooperation.md#the-controller):
//! `τ_i = f0_i + J_iᵀ F^d_i + K_s ξ_i + N_iᵀ τ_post,i` — no network term
//! `Ŵᵀ h` yet; the object model π̂ fixed or adapted (below).
//!
//! Term by term, with the object's pose `(R, p)` and twist `ν = (ṗ, ω)` from
//! arm 1's forward kinematics (`T_o = T_g1 B_1⁻¹`, as the paper measures z
//! through the arms), the planned `(R_d, p_d, ν_d, ν̇_d)`, and `Λ = λ 1`:
//!
//! * errors: `e = (p_d − p, log(R_d Rᵀ)^∨)` (world axes; the log map of
//!   [`crate::so3::orientation_error`]), `ė = ν_d − ν` (exact for the
//!   translation, first order in `e` for the rotation), `s = ė + Λ e`;
//! * reference twist and acceleration of the object: `ν_r = ν_d + Λ e`,
//!   `a_r = ν̇_d + Λ ė` (the paper's ż_r, z̈_r);
//! * at grasp i (`r_i = R b_i`): `ν_ri = W_i ν_r`, `a_ri = W_i a_r + Ẇ_i ν_r`
//!   ([`crate::grasp`]); joint references through the least-norm inverse
//!   `J_i⁺ = J_iᵀ (J_i J_iᵀ)⁻¹`: `q̇_r = J_i⁺ ν_ri`, `q̈_r = J_i⁺ (a_ri − J̇_i q̇_i)`;
//! * `ξ_i = q̇_r − J_i⁺ J_i q̇_i = J_i⁺ W_i s` (the paper's `A s`);
//! * `f0_i = M_i(q) q̈_r + C_i(q, q̇) q̇_r + g_i(q)` from the nominal model,
//!   the paper's `H A a + (H Ȧ + C A) v + G` with the Slotine–Li C
//!   (`Ṁ − 2C` skew, `dualarm_spatial::coriolis_times`) and
//!   `q̇_r = q̇ + ξ_i` (the reference's null-space part is the measured one,
//!   so `ξ` has none): `f0 = M q̈_r + (C q̇ + g) + C ξ`;
//! * `F^d = G⁺ Y(R, ν, a_r) π̂ + (s_int d̂, 0, −s_int d̂, 0)`: the object's
//!   wrench at the reference acceleration from its model, distributed by the
//!   grasp matrix's pseudo-inverse, plus a squeeze `s_int` (N) along the
//!   line between the grasps;
//! * the adaptive object model (`Gains::object_rate` = γ > 0): π̂ = π(θ̂)
//!   through the log-Cholesky parameters θ̂ ([`crate::inertial`]), so π̂ is
//!   physically consistent for every θ̂, with the paper's eq. (17)
//!   `dπ̂/dt = −Γ₀ Y₀ᵀ s₀` (`s₀ = ν − ν_r`) carried to θ by the chain rule:
//!   `dθ̂/dt = γ (∂π/∂θ)ᵀ Y₀ᵀ (ν_r − ν)`. θ̂ is state, integrated with the
//!   plant ([`crate::closed_loop`]). Its gain on π is `γ (∂π/∂θ)(∂π/∂θ)ᵀ`,
//!   which changes with θ̂: the paper's Lyapunov argument (constant Γ₀) does
//!   not carry over as it stands;
//! * redundant arms (7 joints for a 6-D grasp): a posture task
//!   `τ_post = k_p (q_post − q) − k_d q̇` through the dynamically consistent
//!   null-space projector `N_iᵀ = 1 − J_iᵀ Λ_i J_i M_i⁻¹`,
//!   `Λ_i = (J_i M_i⁻¹ J_iᵀ)⁻¹` (Khatib 1987): it moves no grasp, so it
//!   changes neither the object's motion nor the grasp wrenches.
//!
//! With the exact model, `e(0) = ė(0) = 0`, the closed chain's unique
//! solution is `q̈ = q̈_r + M⁻¹ Nᵀ τ_post`, `w = F^d`: the object follows the
//! path and each grasp applies its `F^d_i` exactly (the check of
//! tests/coop_tracking.rs).

use dualarm_spatial::{coriolis_times, Data, Se3};
use nalgebra::{Cholesky, Const, Vector3, Vector6};

use crate::arm::{dynamics, frame_kinematics, jacobian_dot_times};
use crate::dense::{JointVec, SemiDefinite6, MAX_JOINTS};
use crate::grasp::{distribute, grasp_line, move_twist, squeeze_and_twist, twist_at_centre, twist_map_dot_times};
use crate::inertial::{log_cholesky_from_params, log_cholesky_jacobian, params_from_log_cholesky, Params};
use crate::model::CoopModel;
use crate::object::world_regressor;
use crate::path::SpatialReference;
use crate::so3;

/// The controller's gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// λ of `Λ = λ 1`, 1/s (the paper's Λ; typical 10–50).
    pub lambda: f64,
    /// `K_s = k_s 1`, N m s/rad (typical 5–20; with a Panda's light wrist,
    /// k_s = 50 makes the loop too stiff for RK4 at 2 ms, docs/spatial-cooperation.md).
    pub k_s: f64,
    /// Posture stiffness k_p, N m/rad (typical 10).
    pub posture_kp: f64,
    /// Posture damping k_d, N m s/rad (typical 2).
    pub posture_kd: f64,
    /// The squeeze `s_int` along the line between the grasps, N (≥ 0).
    pub squeeze: f64,
    /// Γ of the adaptive object model (`Γ = γ 1` on θ, module docs); 0: π̂ fixed.
    pub object_rate: f64,
}

impl Default for Gains {
    fn default() -> Self {
        Self { lambda: 20.0, k_s: 10.0, posture_kp: 10.0, posture_kd: 2.0, squeeze: 0.0, object_rate: 0.0 }
    }
}

/// What one control evaluation gives (world axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlOutputs {
    /// `e = (p_d − p, log(R_d Rᵀ))`, m and rad.
    pub e: Vector6<f64>,
    /// `ė = ν_d − ν`, m/s and rad/s.
    pub e_dot: Vector6<f64>,
    /// The measured object pose.
    pub pose: Se3,
    /// `F^d_i`, the wrench asked of grasp i (on the object, at the grasp frame), N and N m.
    pub wrench_d: [Vector6<f64>; 2],
    /// The joint torques, N m (padded).
    pub tau: [JointVec; 2],
    /// `dθ̂/dt` of the adaptive object model (zero without it).
    pub theta_rate: [f64; 10],
}

/// Eq. (19) without the network, the object model fixed or adapted (module docs).
#[derive(Debug, Clone)]
pub struct CoopController {
    /// The nominal model: arms, object π̂, grasps.
    model: CoopModel,
    gains: Gains,
    /// The redundant arms' posture, rad (padded).
    posture: [JointVec; 2],
    data: [Data; 2],
}

type Chol = Cholesky<f64, Const<MAX_JOINTS>>;

impl CoopController {
    /// The controller of the nominal model `model` with `gains` and the
    /// posture `posture[i]` (one angle per joint of arm i).
    pub fn new(model: CoopModel, gains: Gains, posture: [&[f64]; 2]) -> Self {
        let data = [Data::new(&model.arms[0]), Data::new(&model.arms[1])];
        Self { posture: posture.map(crate::dense::joint_vec), model, gains, data }
    }

    /// The nominal model.
    pub fn model(&self) -> &CoopModel {
        &self.model
    }

    /// The gains.
    pub fn gains(&self) -> &Gains {
        &self.gains
    }

    /// θ̂(0): the log-Cholesky parameters of the nominal model's object
    /// (None if its pseudo-inertia is singular, as for a point mass).
    pub fn initial_theta(&self) -> Option<Params> {
        log_cholesky_from_params(&self.model.object)
    }

    /// The torques at the joint state `(q_i, v_i)` of both arms for the
    /// reference `reference`, with the object model π̂ = π(θ̂) when `theta_hat`
    /// is given (else the nominal model's π); no allocation.
    pub fn control(&mut self, q: [&[f64]; 2], v: [&[f64]; 2], reference: &SpatialReference, theta_hat: Option<&Params>) -> ControlOutputs {
        let g = self.gains;
        let model = &self.model;
        // each arm's terms and its grasp frame
        let d0 = dynamics(&model.arms[0], &mut self.data[0], q[0], v[0]);
        let k0 = frame_kinematics(&model.arms[0], &self.data[0], model.grasp_frames[0], v[0]);
        let c0 = jacobian_dot_times(&model.arms[0], &self.data[0], model.grasp_frames[0], v[0], v[0]);
        let d1 = dynamics(&model.arms[1], &mut self.data[1], q[1], v[1]);
        let k1 = frame_kinematics(&model.arms[1], &self.data[1], model.grasp_frames[1], v[1]);
        let c1 = jacobian_dot_times(&model.arms[1], &self.data[1], model.grasp_frames[1], v[1], v[1]);
        let dyns = [d0, d1];
        let kin = [k0, k1];
        let jdot_v = [c0, c1];
        // the object, measured through arm 1
        let pose = k0.placement.compose(&model.grasps[0].inverse());
        let rot = pose.rotation;
        let r = [rot * model.grasps[0].translation, rot * model.grasps[1].translation];
        let nu = twist_at_centre(&r[0], &k0.twist);
        let omega = Vector3::new(nu[3], nu[4], nu[5]);
        let dp = reference.pose.translation - pose.translation;
        let e_rot = so3::orientation_error(&reference.pose.rotation, &rot);
        let e = Vector6::new(dp.x, dp.y, dp.z, e_rot.x, e_rot.y, e_rot.z);
        let e_dot = reference.twist - nu;
        let nu_r = reference.twist + e * g.lambda;
        let a_r = reference.accel + e_dot * g.lambda;
        // F^d = G⁺ Y(R, ν, a_r) π̂ + squeeze
        let pi_hat = theta_hat.map_or(model.object, params_from_log_cholesky);
        let pi = nalgebra::SVector::<f64, 10>::from_column_slice(&pi_hat);
        let y_o = world_regressor(&rot, &nu, &a_r, &model.gravity);
        let resultant = y_o * pi;
        // dθ̂/dt = Γ (∂π/∂θ)ᵀ Y₀ᵀ s, s = ν_r − ν = −s₀ (eq. 17 through θ)
        let mut theta_rate = [0.0; 10];
        if let (Some(theta), true) = (theta_hat, g.object_rate > 0.0) {
            let s = nu_r - nu;
            let rate = log_cholesky_jacobian(theta).transpose() * (y_o.transpose() * s) * g.object_rate;
            theta_rate.copy_from_slice(rate.as_slice());
        }
        let mut wrench_d = distribute(&r, &resultant);
        if g.squeeze != 0.0 {
            let int = squeeze_and_twist(&grasp_line(&r), g.squeeze, 0.0);
            wrench_d[0] += int[0];
            wrench_d[1] += int[1];
        }
        let mut tau = [JointVec::zeros(); 2];
        for i in 0..2 {
            let j = kin[i].jacobian;
            let jjt = SemiDefinite6::new(&(j * j.transpose()));
            let nu_ri = move_twist(&r[i], &nu_r);
            let a_ri = move_twist(&r[i], &a_r) + twist_map_dot_times(&r[i], &omega, &nu_r);
            let q_ddot_r = j.transpose() * jjt.solve(&(a_ri - jdot_v[i]));
            let xi = j.transpose() * jjt.solve(&(nu_ri - kin[i].twist));
            let qi = crate::dense::joint_vec(q[i]);
            let vi = crate::dense::joint_vec(v[i]);
            let c_xi = coriolis_times(&model.arms[i], &mut self.data[i], q[i], v[i], &xi.as_slice()[..model.nv(i)]);
            let mut t = dyns[i].mass * q_ddot_r + dyns[i].bias + j.transpose() * wrench_d[i] + xi * g.k_s;
            for k in 0..model.nv(i) {
                t[k] += c_xi[k];
            }
            // the posture through Nᵀ = 1 − Jᵀ Λ J M⁻¹ (module docs)
            let post = (self.posture[i] - qi) * g.posture_kp - vi * g.posture_kd;
            if let Some(chol) = Chol::new(dyns[i].mass) {
                let m_inv_jt = chol.solve(&j.transpose());
                let lambda = SemiDefinite6::new(&(j * m_inv_jt));
                let m_inv_post = chol.solve(&post);
                t += post - j.transpose() * lambda.solve(&(j * m_inv_post));
            }
            for k in model.nv(i)..MAX_JOINTS {
                t[k] = 0.0;
            }
            tau[i] = t;
        }
        ControlOutputs { e, e_dot, pose, wrench_d, tau, theta_rate }
    }
}
