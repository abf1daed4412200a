//! The rigid-grasp plant: two arms and the object as one closed chain
//! (docs/spatial-cooperation.md#the-closed-chain-plant).
//!
//! **Coordinates.** The object is welded to arm 1's grasp frame, so it is
//! part of arm 1's last body: arm "a" is arm 1 with the object's inertia
//! added to that body and two more frames on it, the object's centre and the
//! object's grasp-2 frame. What remains of the grasp is one 6-D loop
//! closure: arm 2's grasp frame ("b") must coincide with the object's grasp-2
//! frame. The state is `x = (q_a, q_b, q̇_a, q̇_b)`: `2 (n_1 + n_2)` numbers, of
//! which `n_1 + n_2 − 6` are free (8 for two Pandas).
//!
//! **Dynamics** (exact; Featherstone 2008, §8.1, with the loop-closure
//! constraint in Lagrange-multiplier form). With `w` the wrench arm 2's
//! grasp applies to the object (at the grasp point, world axes) and `J_a`,
//! `J_b` the `LocalWorldAligned` Jacobians of the two coinciding frames:
//!
//! ```text
//! M_a q̈_a + h_a = τ_a + J_aᵀ w          M_b q̈_b + h_b = τ_b − J_bᵀ w
//! J_b q̈_b + J̇_b q̇_b = J_a q̈_a + J̇_a q̇_a                   (the closure, twice differentiated)
//! ⇒ (J_a M_a⁻¹ J_aᵀ + J_b M_b⁻¹ J_bᵀ) w = J_b q̈_b⁰ + J̇_b q̇_b − J_a q̈_a⁰ − J̇_a q̇_a
//! ```
//!
//! with `q̈⁰ = M⁻¹ (τ − h)` the unconstrained accelerations. Arm 1's wrench on
//! the object follows from the object's own Newton–Euler equation:
//! `W_1ᵀ w_1 = Y(ν, ν̇) π − W_2ᵀ w` ([`crate::object`]).
//!
//! **Drift.** The closure holds only to the integrator's error between
//! steps; [`ClosedChain::project`] puts the state back on it after each
//! step, to rounding: the positions by Newton's method in the metric of the
//! mass matrix (`δq_a = M_a⁻¹ J_aᵀ μ`, `δq_b = −M_b⁻¹ J_bᵀ μ`, `S μ = r`), then
//! the velocities by the same projection (`S μ = J_b q̇_b − J_a q̇_a`). A
//! projection after each step keeps the integrator's order (Ascher, Chin,
//! Reich, *Stabilization of DAEs and invariant manifolds*, Numer. Math. 1994).

use dualarm::error::{ParamError, PoseError};
use dualarm_spatial::{kinetic_energy, potential_energy, Data, Inertia, Model, Se3};
use nalgebra::{Cholesky, Const, Matrix6, Vector3, Vector6};

use crate::arm::{dynamics, frame_kinematics, jacobian_dot_times, ArmDynamics, FrameKinematics};
use crate::dense::{joint_vec, InvJac, JointVec, SemiDefinite6, TaskJac, MAX_JOINTS};
use crate::grasp::wrench_at_centre;
use crate::model::{extra_frames, joint_specs, CoopModel};
use crate::so3;

/// The closed chain of a [`CoopModel`] (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedChain {
    /// Arm 1 carrying the object ("a") and arm 2 ("b").
    arms: [Model; 2],
    /// On arm a: arm 1's grasp frame, the object's centre, the object's grasp-2 frame.
    a_grasp1: usize,
    a_object: usize,
    a_grasp2: usize,
    /// Arm 2's grasp frame on b.
    b_grasp2: usize,
    n: [usize; 2],
    object: crate::inertial::Params,
    gravity: Vector3<f64>,
}

/// The workspace of one [`ClosedChain`].
#[derive(Debug, Clone)]
pub struct ChainData {
    data: [Data; 2],
}

/// What one evaluation of the plant gives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChainOutputs {
    /// Joint accelerations of arm 1 and arm 2, rad/s² (padded).
    pub q_ddot: [JointVec; 2],
    /// The wrenches the grasps apply to the object, `(f, n)` at each grasp
    /// frame's origin, world axes, N and N m.
    pub wrench: [Vector6<f64>; 2],
    /// The object's pose (its centre).
    pub pose: Se3,
    /// Its twist `(ṗ, ω)`, world axes.
    pub twist: Vector6<f64>,
    /// Its acceleration `(p̈, ω̇)`.
    pub accel: Vector6<f64>,
    /// The closure's residual: position (m) and rotation vector (rad) of arm
    /// 2's grasp frame relative to the object's grasp-2 frame.
    pub residual: Vector6<f64>,
}

type Chol = Cholesky<f64, Const<MAX_JOINTS>>;

/// One arm's factors at a state: its dynamics, the closure frame, `M⁻¹ Jᵀ`.
struct ArmFactors {
    dynamics: ArmDynamics,
    closure: FrameKinematics,
    chol: Chol,
    m_inv_jt: InvJac,
}

impl ClosedChain {
    /// The closed chain of `model` (module docs).
    pub fn new(model: &CoopModel) -> Result<Self, ParamError> {
        let arm1 = &model.arms[0];
        let n1 = arm1.nv();
        // the object's frame and its grasp-2 frame on arm 1's last body
        let t1 = model.grasp_on_body(0);
        let object_on_body = t1.compose(&model.grasps[0].inverse());
        let grasp2_on_body = object_on_body.compose(&model.grasps[1]);
        let mut joints = joint_specs(arm1);
        let object = Inertia::from_dynamic_parameters(&model.object).transformed(&object_on_body);
        joints[n1 - 1].inertia += object;
        let mut frames = extra_frames(arm1);
        frames.push(dualarm_spatial::Frame { name: "object".into(), parent: Some(n1 - 1), placement: object_on_body });
        frames.push(dualarm_spatial::Frame { name: "object_grasp2".into(), parent: Some(n1 - 1), placement: grasp2_on_body });
        let err = |e: dualarm_spatial::ModelError| ParamError::new(format!("arms.left.{}", e.field), e.value, e.expected);
        let a = Model::new(arm1.name(), arm1.base_name(), *arm1.base_placement(), *arm1.gravity(), joints, frames).map_err(err)?;
        let a_grasp1 = a.frame_id(&arm1.frames()[model.grasp_frames[0]].name).unwrap_or(0);
        let a_object = a.frame_id("object").unwrap_or(0);
        let a_grasp2 = a.frame_id("object_grasp2").unwrap_or(0);
        let b = model.arms[1].clone();
        Ok(Self { n: [n1, b.nv()], arms: [a, b], a_grasp1, a_object, a_grasp2, b_grasp2: model.grasp_frames[1], object: model.object, gravity: model.gravity })
    }

    /// A workspace for this chain.
    pub fn data(&self) -> ChainData {
        ChainData { data: [Data::new(&self.arms[0]), Data::new(&self.arms[1])] }
    }

    /// Joints of arm 1 and arm 2.
    pub fn nv(&self) -> [usize; 2] {
        self.n
    }

    /// Length of the state `(q_a, q_b, q̇_a, q̇_b)`.
    pub fn state_dim(&self) -> usize {
        2 * (self.n[0] + self.n[1])
    }

    /// Arm 1 with the object on it, and arm 2.
    pub fn arms(&self) -> &[Model; 2] {
        &self.arms
    }

    /// The slices `(q_a, q_b, v_a, v_b)` of a state.
    pub fn split<'x>(&self, x: &'x [f64]) -> (&'x [f64], &'x [f64], &'x [f64], &'x [f64]) {
        let [na, nb] = self.n;
        let (q, v) = x.split_at(na + nb);
        (&q[..na], &q[na..], &v[..na], &v[na..])
    }

    fn factors(&self, data: &mut ChainData, i: usize, q: &[f64], v: &[f64]) -> Result<ArmFactors, PoseError> {
        let model = &self.arms[i];
        let d = &mut data.data[i];
        let dynamics = dynamics(model, d, q, v);
        let frame = if i == 0 { self.a_grasp2 } else { self.b_grasp2 };
        let closure = frame_kinematics(model, d, frame, v);
        let chol = Cholesky::new(dynamics.mass).ok_or(PoseError::NonFinite { what: "a mass matrix that is not positive definite" })?;
        let m_inv_jt = chol.solve(&closure.jacobian.transpose());
        Ok(ArmFactors { dynamics, closure, chol, m_inv_jt })
    }

    /// `ẋ` of the state `x` under the joint torques `tau` (arm 1's, arm 2's;
    /// padded), and the plant's outputs (module docs).
    pub fn derivative(&self, data: &mut ChainData, x: &[f64], tau: &[JointVec; 2], dx: &mut [f64], out: &mut ChainOutputs) -> Result<(), PoseError> {
        let (qa, qb, va, vb) = self.split(x);
        let fa = self.factors(data, 0, qa, va)?;
        let fb = self.factors(data, 1, qb, vb)?;
        let ca = jacobian_dot_times(&self.arms[0], &data.data[0], self.a_grasp2, va, va);
        let cb = jacobian_dot_times(&self.arms[1], &data.data[1], self.b_grasp2, vb, vb);
        let free_a = fa.chol.solve(&(tau[0] - fa.dynamics.bias));
        let free_b = fb.chol.solve(&(tau[1] - fb.dynamics.bias));
        let s = schur(&fa, &fb);
        let rhs = fb.closure.jacobian * free_b + cb - fa.closure.jacobian * free_a - ca;
        let w = SemiDefinite6::new(&s).solve(&rhs);
        let qdd_a = free_a + fa.m_inv_jt * w;
        let qdd_b = free_b - fb.m_inv_jt * w;
        // the object: a frame on arm a
        let da = &data.data[0];
        let obj = frame_kinematics(&self.arms[0], da, self.a_object, va);
        let accel = obj.jacobian * qdd_a + jacobian_dot_times(&self.arms[0], da, self.a_object, va, va);
        let total = crate::object::wrench(&self.object, &obj.placement.rotation, &obj.twist, &accel, &self.gravity);
        let p_o = obj.placement.translation;
        let r2 = fa.closure.placement.translation - p_o;
        let g1 = dualarm_spatial::frame_placement(&self.arms[0], da, self.a_grasp1);
        let r1 = g1.translation - p_o;
        let at_centre = total - wrench_at_centre(&r2, &w);
        // at the centre (f, n) → at grasp 1 (f, n − r_1 × f)
        let f1 = Vector3::new(at_centre[0], at_centre[1], at_centre[2]);
        let n1 = Vector3::new(at_centre[3], at_centre[4], at_centre[5]) - r1.cross(&f1);
        let [na, nb] = self.n;
        let (dq, dv) = dx.split_at_mut(na + nb);
        dq[..na].copy_from_slice(va);
        dq[na..].copy_from_slice(vb);
        dv[..na].copy_from_slice(&qdd_a.as_slice()[..na]);
        dv[na..].copy_from_slice(&qdd_b.as_slice()[..nb]);
        *out = ChainOutputs {
            q_ddot: [qdd_a, qdd_b],
            wrench: [Vector6::new(f1.x, f1.y, f1.z, n1.x, n1.y, n1.z), w],
            pose: obj.placement,
            twist: obj.twist,
            accel,
            residual: residual(&fa.closure.placement, &fb.closure.placement),
        };
        if !dx.iter().all(|v| v.is_finite()) {
            return Err(PoseError::NonFinite { what: "the plant's accelerations" });
        }
        Ok(())
    }

    /// The closure's residual at `q` (position, m; rotation vector, rad).
    pub fn residual(&self, data: &mut ChainData, x: &[f64]) -> Vector6<f64> {
        let (qa, qb, _, _) = self.split(x);
        let pa = self.closure_placement(data, 0, qa);
        let pb = self.closure_placement(data, 1, qb);
        residual(&pa, &pb)
    }

    fn closure_placement(&self, data: &mut ChainData, i: usize, q: &[f64]) -> Se3 {
        let d = &mut data.data[i];
        dualarm_spatial::forward_kinematics(&self.arms[i], d, q);
        let frame = if i == 0 { self.a_grasp2 } else { self.b_grasp2 };
        dualarm_spatial::frame_placement(&self.arms[i], d, frame)
    }

    /// Puts the state back on the closure (module docs): at most `iterations`
    /// Newton steps on the positions while `|r| > tolerance`, then one
    /// projection of the velocities. Returns the residual left (positions).
    pub fn project(&self, data: &mut ChainData, x: &mut [f64], tolerance: f64, iterations: usize) -> Result<Vector6<f64>, PoseError> {
        let [na, nb] = self.n;
        let mut r = Vector6::zeros();
        let mut metric: Option<(Chol, Chol)> = None;
        for k in 0..=iterations {
            let (qa, qb, va, vb) = self.split(x);
            let (qa, qb, va, vb) = (joint_vec(qa), joint_vec(qb), joint_vec(va), joint_vec(vb));
            // the mass matrices of the first pass serve as the metric throughout
            let (ja, jb, pa, pb) = if metric.is_none() {
                let (ka, ca) = self.metric_factors(data, 0, &qa.as_slice()[..na])?;
                let (kb, cb) = self.metric_factors(data, 1, &qb.as_slice()[..nb])?;
                metric = Some((ca, cb));
                (ka.jacobian, kb.jacobian, ka.placement, kb.placement)
            } else {
                let ka = self.closure_kinematics(data, 0, &qa.as_slice()[..na]);
                let kb = self.closure_kinematics(data, 1, &qb.as_slice()[..nb]);
                (ka.jacobian, kb.jacobian, ka.placement, kb.placement)
            };
            r = residual(&pa, &pb);
            let (ca, cb) = metric.as_ref().ok_or(PoseError::NonFinite { what: "the projection's metric" })?;
            let (ya, yb) = (ca.solve(&ja.transpose()), cb.solve(&jb.transpose()));
            let s = SemiDefinite6::new(&(ja * ya + jb * yb));
            let converged = r.norm() <= tolerance || k == iterations;
            if !converged {
                // J_b δq_b − J_a δq_a = −r
                let mu = s.solve(&r);
                let (dqa, dqb) = (ya * mu, -(yb * mu));
                for j in 0..na {
                    x[j] += dqa[j];
                }
                for j in 0..nb {
                    x[na + j] += dqb[j];
                }
                continue;
            }
            // velocities: J_b v_b − J_a v_a → 0
            let u = jb * vb - ja * va;
            let mu = s.solve(&u);
            let (dva, dvb) = (ya * mu, -(yb * mu));
            let off = na + nb;
            for j in 0..na {
                x[off + j] += dva[j];
            }
            for j in 0..nb {
                x[off + na + j] += dvb[j];
            }
            break;
        }
        if !r.iter().all(|v| v.is_finite()) {
            return Err(PoseError::NonFinite { what: "the closure's residual" });
        }
        Ok(r)
    }

    /// The closure frame's kinematics and the factored mass matrix at `q` (CRBA only).
    fn metric_factors(&self, data: &mut ChainData, i: usize, q: &[f64]) -> Result<(FrameKinematics, Chol), PoseError> {
        let model = &self.arms[i];
        let d = &mut data.data[i];
        let m = dualarm_spatial::crba(model, d, q);
        let mut mass = crate::dense::JointMat::identity();
        for c in 0..q.len() {
            for r in 0..q.len() {
                mass[(r, c)] = m[(r, c)];
            }
        }
        let chol = Cholesky::new(mass).ok_or(PoseError::NonFinite { what: "a mass matrix that is not positive definite" })?;
        let frame = if i == 0 { self.a_grasp2 } else { self.b_grasp2 };
        let zeros = [0.0; MAX_JOINTS];
        Ok((frame_kinematics(model, d, frame, &zeros[..q.len()]), chol))
    }

    fn closure_kinematics(&self, data: &mut ChainData, i: usize, q: &[f64]) -> FrameKinematics {
        let d = &mut data.data[i];
        dualarm_spatial::compute_joint_jacobians(&self.arms[i], d, q);
        let frame = if i == 0 { self.a_grasp2 } else { self.b_grasp2 };
        let zeros = [0.0; MAX_JOINTS];
        frame_kinematics(&self.arms[i], d, frame, &zeros[..q.len()])
    }

    /// Kinetic plus potential energy of the whole chain (object included), J.
    pub fn energy(&self, data: &mut ChainData, x: &[f64]) -> f64 {
        let (qa, qb, va, vb) = self.split(x);
        let mut e = 0.0;
        for (i, (q, v)) in [(qa, va), (qb, vb)].into_iter().enumerate() {
            let d = &mut data.data[i];
            e += kinetic_energy(&self.arms[i], d, q, v) + potential_energy(&self.arms[i], d, q);
        }
        e
    }

    /// The object's pose and twist at the state `x` (forward kinematics of arm a).
    pub fn object_state(&self, data: &mut ChainData, x: &[f64]) -> (Se3, Vector6<f64>) {
        let (qa, _, va, _) = self.split(x);
        let d = &mut data.data[0];
        dualarm_spatial::compute_joint_jacobians(&self.arms[0], d, qa);
        let k = frame_kinematics(&self.arms[0], d, self.a_object, va);
        (k.placement, k.twist)
    }
}

/// `S = J_a M_a⁻¹ J_aᵀ + J_b M_b⁻¹ J_bᵀ`.
fn schur(a: &ArmFactors, b: &ArmFactors) -> Matrix6<f64> {
    let s = a.closure.jacobian * a.m_inv_jt + b.closure.jacobian * b.m_inv_jt;
    (s + s.transpose()) * 0.5
}

/// Position and rotation of `b` relative to `a`: `(p_b − p_a, log(R_b R_aᵀ))`.
pub fn residual(a: &Se3, b: &Se3) -> Vector6<f64> {
    let dp = b.translation - a.translation;
    let dr = so3::log(&(b.rotation * a.rotation.transpose()));
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// The jacobian type of the closure frames (for users of [`ChainOutputs`]).
pub type ClosureJacobian = TaskJac;
