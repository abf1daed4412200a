//! The paper's hybrid force/position controller, eq. (19):
//! `τ = f0 + Ŵᵀ h(x) + J_Bᵀ F^d + K_s ξ`, with the network update
//! `dŴ/dt = Γ h ξᵀ` and the object model `F^d = E⁺ Y₀ σ̂₀`,
//! `dσ̂₀/dt = −Γ₀ Y₀ᵀ s₀` (docs/model.md#the-controller-eq-19).
//!
//! Switching parts off gives the baselines: no network and no object model is
//! eq. (14); no network alone is "eq. (19) without Ŵᵀh".
//!
//! With a squeeze ([`super::squeeze`]) the distribution becomes
//! `F^d = E⁺ F_z^d + N f_int` (docs/model.md#the-squeeze-laws).
//!
//! The update laws may carry the modifications of [`super::update_law`]
//! (off by default: the paper's laws), and σ̂₀ may learn by one of the laws of
//! [`super::object_law`] instead of eq. (17) (`controller.object_law`).
//!
//! State layout: Ŵ (m×6, row-major) if the network is on, then, if the object
//! model is on, σ̂₀ (2) under the paper's law or the learning law's state.

use nalgebra::{Vector2, Vector3, Vector4, Vector6};

use super::discretization::{implicit_errors, Discretization};
use super::grasp_force_optimization::optimal_internal_wrench;
use super::nominal::{force_map, nominal_torque, Variant};
use super::object_law::{Identification, RegressorSource};
use super::object_model::{desired_resultant, parameter_rate, regressor};
use super::rbf::RbfNetwork;
use super::squeeze::{Squeeze, SqueezeLaw};
use super::update_law::UpdateLaw;
use super::{joint_error, ControlOutputs, Controller, Gains, TrackingError};
use crate::grasp::side_sign;
use crate::model::{DualArm, GraspKinematics};
use crate::plant::rigid::{paper_wrench, RigidGrasp};
use crate::plant::ContactWrench;
use crate::trajectory::Reference;

/// The joint torques `J_iᵀ W_i` that apply the paper-frame wrenches `w`
/// (`(f_i, λ_i, μ_i)` on the object) at the tips: `W_i = (−(−1)^i f_i u − λ_i n, μ_i)`
/// in the world frame, the inverse of [`paper_wrench`].
pub fn internal_torque(kin: &GraspKinematics, w: &[ContactWrench; 2]) -> Vector6<f64> {
    let (s, c) = (kin.theta_sin_cos.sin, kin.theta_sin_cos.cos);
    let mut tau = Vector6::zeros();
    for i in 0..2 {
        let fx = -side_sign(i) * w[i].f * c + w[i].lambda * s;
        let fy = -side_sign(i) * w[i].f * s - w[i].lambda * c;
        let t = kin.j[i].transpose() * Vector3::new(fx, fy, w[i].n);
        tau.fixed_rows_mut::<3>(3 * i).copy_from(&t);
    }
    tau
}

/// The rigid-grasp kinematics of the planned motion `(z_d, ż_d)` into `kin`
/// (inverse kinematics on the model's elbow branches); false where the
/// planned pose cannot be grasped or is singular (then the caller keeps the measured).
fn planned_kinematics(model: &DualArm, r: &Reference, kin: &mut GraspKinematics) -> bool {
    let theta = crate::linalg::SinCos::of(r.z.z);
    match model.grasp_ik(&r.z, theta) {
        Ok(ik) => kin.set_from_grasp_ik(model, &r.z, &r.z_dot, &ik, theta, 0.0).is_ok(),
        Err(_) => false,
    }
}

/// The contact forces `(f_1, λ_1, f_2, λ_2)` of two contact wrenches.
fn forces(w: &[ContactWrench; 2]) -> Vector4<f64> {
    Vector4::new(w[0].f, w[0].lambda, w[1].f, w[1].lambda)
}

/// The network part of eq. (19): its shape and the initial weight Ŵ(0).
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkPart {
    /// Shape and learning rate.
    pub net: RbfNetwork,
    /// Every entry of Ŵ(0) (reference 6; the conclusion's variant 0).
    pub w0: f64,
}

/// Eq. (19) and its reductions.
#[derive(Debug, Clone)]
pub struct AdaptiveController {
    model: DualArm,
    gains: Gains,
    variant: Variant,
    network: Option<NetworkPart>,
    object_model: bool,
    /// The internal force added to F^d (off unless [`AdaptiveController::with_squeeze`]).
    squeeze: SqueezeLaw,
    /// Modifications of the update laws (the paper's unless [`AdaptiveController::with_update_law`]).
    update_law: UpdateLaw,
    /// How σ̂₀ learns: None, the paper's eq. (17); else a law of [`super::object_law`].
    object_law: Option<Identification>,
    /// The control period of the implicit design ([`super::discretization`]); None: the law at t_k.
    implicit_period: Option<f64>,
    /// Workspace: the m activations h(x).
    h: Vec<f64>,
    /// Workspace: the planned motion's kinematics, for an object law whose regressor follows the plan.
    planned: GraspKinematics,
}

/// How [`AdaptiveController::evaluate`] treats the weights' rate.
enum WeightRate<'a> {
    /// Ŵ as given; its rate written into the state rate.
    Full,
    /// Stage `stage` of a step in factored form: Ŵ_n + Σ_{k<stage} `shifts[k]` K_k; the rate kept in `stages`.
    Factored { stages: &'a mut FactoredStages, stage: usize, shifts: &'a [f64; 4] },
}

/// The rates of Ŵ at the four stages of one RK4 step in factored form
/// (docs/model.md#integration-and-the-closed-loop): under the paper's law the
/// stage rate is the rank-one `K_k = Γ h_k ξ_kᵀ`, kept as its activations h_k
/// (m each) and its ξ_k, so the step never forms Ŵ's stage values or rates.
/// Owned by the stepper that uses it (`experiment::FactoredRk4`).
#[derive(Debug, Clone)]
pub struct FactoredStages {
    h: Vec<f64>,
    xi: [Vector6<f64>; 4],
}

impl FactoredStages {
    /// Room for the stages of a network of `nodes` hidden nodes.
    pub fn new(nodes: usize) -> Self {
        Self { h: vec![0.0; 4 * nodes], xi: [Vector6::zeros(); 4] }
    }

    /// Sets the rate kept for stage `stage` to zero (the object left the pads:
    /// the controller stops adapting).
    pub fn zero(&mut self, stage: usize) {
        self.xi[stage] = Vector6::zeros();
    }

    /// The RK4 update of the weights `w` over a step of `dt` from the rates
    /// kept at its four stages: `Ŵ ← Ŵ + dt/6 (K₁ + 2 (K₂ + K₃) + K₄)`.
    pub fn advance(&self, net: &RbfNetwork, w: &mut [f64], dt: f64) {
        net.advance_rk4(w, &self.h, &self.xi, dt);
    }

    /// `Ŵ ← Ŵ + Σ_k weights[k] K_k` from the rates kept at the stages (a
    /// Rosenbrock-W step's update of the weights, which it treats explicitly).
    pub fn advance_combination(&self, net: &RbfNetwork, w: &mut [f64], weights: &[f64; 4]) {
        net.advance_combination(w, &self.h, &self.xi, weights);
    }
}

impl AdaptiveController {
    /// `model` is the controller's nominal model; `network` None drops Ŵᵀh;
    /// `object_model` false drops `J_Bᵀ F^d` (eq. 14 when both are off).
    pub fn new(model: DualArm, gains: Gains, variant: Variant, network: Option<NetworkPart>, object_model: bool) -> Self {
        let m = network.as_ref().map_or(0, |n| n.net.nodes());
        let squeeze = SqueezeLaw { mode: Squeeze::Off, friction: 1.0, margin: 0.0, half_width: 0.0, min_normal_force: 0.0, max_normal_force: f64::INFINITY };
        Self {
            model,
            gains,
            variant,
            network,
            object_model,
            squeeze,
            update_law: UpdateLaw::default(),
            object_law: None,
            implicit_period: None,
            h: vec![0.0; m],
            planned: GraspKinematics::default(),
        }
    }

    /// The same controller with σ̂₀ learnt by `law` ([`super::object_law`])
    /// instead of eq. (17) (it acts only with the object model on).
    pub fn with_object_law(mut self, law: Option<Identification>) -> Self {
        self.object_law = law;
        self
    }

    /// The same controller discretised by `design` at the control period
    /// `period` ([`super::discretization`]; `euler` leaves the law as it is).
    pub fn with_discretization(mut self, design: Discretization, period: f64) -> Self {
        self.implicit_period = (design == Discretization::Implicit).then_some(period);
        self
    }

    /// The object law in force (None: the paper's eq. 17).
    pub fn object_law(&self) -> Option<&Identification> {
        self.object_law.as_ref()
    }

    /// The length of the object model's state (0 without it).
    fn object_dim(&self) -> usize {
        match (&self.object_law, self.object_model) {
            (_, false) => 0,
            (None, true) => 2,
            (Some(l), true) => l.state_dim(),
        }
    }

    /// σ̂₀ = (M̂, Ĵ) that eq. (19) uses at the object model's state `x`.
    fn sigma_hat(&self, x: &[f64]) -> Vector2<f64> {
        match &self.object_law {
            None => Vector2::new(x[0], x[1]),
            Some(l) => l.estimate(x),
        }
    }

    /// The same controller with the squeeze `squeeze` added to its desired
    /// contact forces (it acts only with the object model on, where F^d exists).
    pub fn with_squeeze(mut self, squeeze: SqueezeLaw) -> Self {
        self.squeeze = squeeze;
        self
    }

    /// The same controller with the update-law modifications `law`.
    pub fn with_update_law(mut self, law: UpdateLaw) -> Self {
        self.update_law = law;
        self
    }

    /// The update-law modifications in force.
    pub fn update_law(&self) -> &UpdateLaw {
        &self.update_law
    }

    /// The contact wrenches `(f_i, λ_i, μ_i)` that the controller's own
    /// rigid-grasp model (its nominal masses) predicts under the torque `tau`
    /// at the measured state (docs/model.md#the-rigid-grasp-plant: `w_i = J_i⁻ᵀ (τ_i − H_i q̈_i − C_i q̇_i − G_i)`).
    pub fn predicted_wrenches(&self, kin: &GraspKinematics, tau: &Vector6<f64>) -> [ContactWrench; 2] {
        self.predicted_wrenches_with(kin, tau, None)
    }

    /// [`AdaptiveController::predicted_wrenches`] with the object's (M, J)
    /// replaced by `object` when given (a learning object law's estimate: the
    /// prediction then holds the payload the law has found, not the nominal one).
    fn predicted_wrenches_with(&self, kin: &GraspKinematics, tau: &Vector6<f64>, object: Option<Vector2<f64>>) -> [ContactWrench; 2] {
        // a stack copy of the model (no heap), only in auto mode
        let mut model = self.model.clone();
        if let Some(s) = object.filter(|s| s.x > 0.0 && s.y > 0.0 && s.iter().all(|v| v.is_finite())) {
            let o = &self.model.object;
            model.object = crate::object::Object::new(s.x, o.width(), o.height(), Some(s.y), o.gravity()).unwrap_or(*o);
        }
        let (_, w) = RigidGrasp::new(model, 0.0).forward_dynamics(kin, tau);
        [paper_wrench(0, kin.theta_sin_cos, &w[0]), paper_wrench(1, kin.theta_sin_cos, &w[1])]
    }

    /// The nominal object parameters σ₀ = (M, J) of the controller's model: σ̂₀(0).
    pub fn nominal_sigma0(&self) -> Vector2<f64> {
        Vector2::new(self.model.object.mass(), self.model.object.inertia())
    }

    /// The network, when eq. (19) has one.
    pub fn network(&self) -> Option<&RbfNetwork> {
        self.network.as_ref().map(|n| &n.net)
    }

    /// Whether the weights' rate is rank one and free of Ŵ, `dŴ/dt = Γ h ξᵀ`
    /// (the paper's law, eq. 27, with no modification that reads Ŵ): then
    /// RK4 may carry Ŵ in factored form ([`FactoredStages`]).
    pub fn weights_rank_one(&self) -> bool {
        self.network.is_some() && self.update_law.is_paper()
    }

    /// [`Controller::control`] at stage `stage` (0–3) of a step with the
    /// weights in factored form: `state[..weight_count()]` holds Ŵ_n, the
    /// weights at the start of the step, and the stage's weights are
    /// `Ŵ_n + Σ_{k<stage} shifts[k] K_k` with the rates K_k kept in `stages`
    /// at the earlier stages (RK4: only `shifts[stage − 1]`, c dt). Keeps this
    /// stage's rate in `stages` and writes `dstate` beyond the weights only.
    /// Only where [`AdaptiveController::weights_rank_one`].
    pub fn control_factored(
        &mut self,
        kin: &GraspKinematics,
        r: &Reference,
        state: &[f64],
        dstate: &mut [f64],
        stages: &mut FactoredStages,
        stage: usize,
        shifts: &[f64; 4],
    ) -> ControlOutputs {
        debug_assert!(self.weights_rank_one() && stage < 4);
        self.evaluate(kin, r, state, dstate, WeightRate::Factored { stages, stage, shifts })
    }
}

impl Controller for AdaptiveController {
    fn weight_count(&self) -> usize {
        self.network.as_ref().map_or(0, |n| n.net.weight_count())
    }

    fn project_state(&self, state: &mut [f64]) {
        let (w, object) = state.split_at_mut(self.weight_count());
        match &self.object_law {
            None => self.update_law.project_state(w, object),
            Some(l) => {
                self.update_law.project_state(w, &mut []);
                l.project_state(object);
            }
        }
    }

    fn sigma0_hat(&self, state: &[f64]) -> Option<Vector2<f64>> {
        self.object_model.then(|| self.sigma_hat(&state[self.weight_count()..]))
    }

    fn weight_norm(&self, state: &[f64]) -> f64 {
        RbfNetwork::weight_norm(&state[..self.weight_count()])
    }

    fn state_dim(&self) -> usize {
        self.weight_count() + self.object_dim()
    }

    fn initial_state(&self, x: &mut [f64]) {
        let nw = self.weight_count();
        if let Some(n) = &self.network {
            x[..nw].fill(n.w0);
        }
        match (&self.object_law, self.object_model) {
            (_, false) => {}
            (None, true) => {
                let s0 = self.nominal_sigma0();
                x[nw] = s0.x;
                x[nw + 1] = s0.y;
            }
            (Some(l), true) => l.initial_state(&mut x[nw..]),
        }
    }

    fn control(&mut self, _t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
        self.evaluate(kin, r, state, dstate, WeightRate::Full)
    }
}

impl AdaptiveController {
    /// Eq. (19) at one evaluation, with the weights as `mode` says.
    fn evaluate(&mut self, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64], mode: WeightRate<'_>) -> ControlOutputs {
        let g = &self.gains;
        let nw = self.weight_count();
        let sigma_hat = self.object_model.then(|| self.sigma_hat(&state[nw..]));
        let err = TrackingError::new(kin, r, &g.lambda);
        // the errors the feedback reads: the measured ones, or (implicit design) those
        // predicted for the end of the period; the update laws always read the measured ones
        let fb = match self.implicit_period {
            Some(period) => implicit_errors(&self.model, kin, &err, g, self.variant, sigma_hat, period),
            None => err,
        };
        let xi = joint_error(kin, &err.s);
        let xi_fb = if self.implicit_period.is_some() { joint_error(kin, &fb.s) } else { xi };
        let grasp = &self.model.grasp;
        let e_pinv = grasp.grasp_matrix_pinv(kin.theta_sin_cos);
        let jbt = grasp.force_jacobian_t(kin.theta_sin_cos, &kin.j);
        let jbt_epinv = force_map(&jbt, &e_pinv);
        let a = r.z_ddot + g.lambda.component_mul(&fb.e_dot);
        let v = r.z_dot + g.lambda.component_mul(&fb.e);
        let mut tau = nominal_torque(&self.model, kin, &a, &v, self.variant, &jbt_epinv) + g.ks.component_mul(&xi_fb);
        let mut out = ControlOutputs { sigma0_hat: self.nominal_sigma0(), internal_force_predicted: f64::NAN, ..Default::default() };

        if let Some(n) = &self.network {
            let x = Vector6::new(err.e.x, err.e.y, err.e.z, err.e_dot.x, err.e_dot.y, err.e_dot.z);
            let w_hat = &state[..nw];
            match mode {
                WeightRate::Full => {
                    n.net.activations(&x, &mut self.h);
                    tau += n.net.output(w_hat, &self.h);
                    n.net.weight_rate(&self.h, &xi, &mut dstate[..nw]);
                    if !self.update_law.is_paper() {
                        self.update_law.weight_rate(w_hat, &mut dstate[..nw], n.net.rate(), xi.norm(), err.s.norm());
                    }
                }
                WeightRate::Factored { stages, stage, shifts } => {
                    // (Ŵ_n + Σ s_k Γ h_k ξ_kᵀ)ᵀ h = Ŵ_nᵀ h + Σ s_k Γ (h_k·h) ξ_k
                    let m = n.net.nodes();
                    let (before, this) = stages.h.split_at_mut(stage * m);
                    let h = &mut this[..m];
                    n.net.activations(&x, h);
                    tau += n.net.output(w_hat, h);
                    for k in 0..stage {
                        if shifts[k] != 0.0 {
                            let c = shifts[k] * n.net.rate() * n.net.activation_dot(&before[k * m..], h);
                            tau += stages.xi[k] * c;
                        }
                    }
                    stages.xi[stage] = xi;
                }
            }
        }
        if let Some(sigma_hat) = sigma_hat {
            let z_dot_r = r.z_dot + g.gamma.component_mul(&err.e);
            let z_ddot_r = r.z_ddot + g.gamma.component_mul(&err.e_dot);
            let s0 = kin.z_dot - z_dot_r;
            let gravity = self.model.object.gravity();
            // F_z^d's z̈_r is feedback (its γ ė term): the implicit design's from fb
            let z_ddot_r_fb = if self.implicit_period.is_some() { r.z_ddot + g.gamma.component_mul(&fb.e_dot) } else { z_ddot_r };
            let fz_d = desired_resultant(&z_ddot_r_fb, gravity, &sigma_hat);
            let f_min: Vector4<f64> = e_pinv * fz_d;
            let n = grasp.internal_force();
            let base = tau + jbt * f_min;
            let predicted = match self.squeeze.mode {
                Squeeze::Auto | Squeeze::Optimal => self.predicted_wrenches_with(kin, &base, self.object_law.as_ref().map(|_| sigma_hat)),
                _ => [ContactWrench::default(); 2],
            };
            let f_d = if self.squeeze.mode == Squeeze::Optimal {
                let cones = self.squeeze.cones(2.0 * grasp.half_width, grasp.offsets[0] - grasp.offsets[1]);
                let y = optimal_internal_wrench(&predicted, &cones);
                // τ_i += J_iᵀ w_i: in the controller's rigid-grasp model this adds
                // exactly the internal wrench to the contact wrenches (E_full w = 0).
                tau = base + internal_torque(kin, &y.wrenches(&cones));
                out.squeeze_violation = y.violation;
                let added = Vector4::new(y.squeeze, y.tangential, y.squeeze, -y.tangential);
                out.internal_force_predicted = n.dot(&(forces(&predicted) + added));
                f_min + added
            } else {
                let f_int = self.squeeze.internal_force(&f_min, &n, &predicted);
                out.internal_force_predicted = if self.squeeze.mode == Squeeze::Auto { n.dot(&forces(&predicted)) + f_int } else { f64::NAN };
                let f_d = f_min + n * f_int;
                tau = base + jbt * (f_d - f_min);
                f_d
            };
            match &self.object_law {
                None => {
                    let mut rate = parameter_rate(&z_ddot_r, gravity, &s0, &g.gamma0);
                    if !self.update_law.is_paper() {
                        self.update_law.sigma0_rate(&sigma_hat, &mut rate, err.s.norm());
                    }
                    dstate[nw] = rate.x;
                    dstate[nw + 1] = rate.y;
                }
                Some(law) => {
                    // eq. (17)'s tracking term Y₀ᵀ s₀, then the law's rates for the torque it applies
                    let tracking = regressor(&z_ddot_r, gravity).transpose() * s0;
                    let along =
                        if law.regressor() == RegressorSource::Planned && planned_kinematics(&self.model, r, &mut self.planned) { &self.planned } else { kin };
                    law.rates(&self.model, kin, along, &tau, &tracking, &g.gamma0, &state[nw..], &mut dstate[nw..]);
                    out.excitation = law.excitation(&state[nw..]);
                }
            }
            out.fz_d = fz_d;
            out.f_d = f_d;
            out.internal_direction = n;
            out.sigma0_hat = sigma_hat;
        }
        out.tau = tau;
        out
    }
}
