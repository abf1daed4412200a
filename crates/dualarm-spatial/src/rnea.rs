//! Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone
//! 2008, §5.3, Table 5.1; Pinocchio's `rnea`, `nonLinearEffects`,
//! `computeGeneralizedGravity`), in each body's own frame:
//!
//! * forward: `v_i = iX_{i−1} v_{i−1} + S_i q̇_i`,
//!   `a_i = iX_{i−1} a_{i−1} + S_i q̈_i + v_i × S_i q̇_i` with `a_{−1} = −g`
//!   (gravity as a fictitious upward acceleration of the base),
//!   `f_i = I_i a_i + v_i ×* I_i v_i`;
//! * backward: `τ_i = S_iᵀ f_i`, `f_{i−1} += {i−1}X*_i f_i`.
//!
//! `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` in N m (N for prismatic joints).

use nalgebra::DVector;

use crate::data::Data;
use crate::joint::{joint_placement, motion_subspace};
use crate::kinematics::check_len;
use crate::model::Model;
use crate::motion::Motion;

/// Gravity as the base's spatial acceleration `(−g, 0)` in the base frame.
#[inline]
pub(crate) fn base_acceleration(model: &Model) -> Motion {
    Motion { linear: -model.base_placement().rotation.tr_mul(model.gravity()), angular: nalgebra::Vector3::zeros() }
}

/// Joint torques `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` at `q`, `v = q̇`, `a = q̈`
/// (n entries each), into `data.tau`; also fills the kinematics, `data.v`,
/// `data.a` (gravity included) and `data.f`.
pub fn rnea<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], a: &[f64]) -> &'a DVector<f64> {
    check_len(model, "q", q);
    check_len(model, "v", v);
    check_len(model, "a", a);
    forward_pass(model, data, q, |i| (v[i], a[i]));
    backward_pass(model, data);
    &data.tau
}

/// The bias forces `C(q, q̇) q̇ + g(q)` (RNEA at `q̈ = 0`), into `data.tau`.
pub fn nonlinear_effects<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64]) -> &'a DVector<f64> {
    check_len(model, "q", q);
    check_len(model, "v", v);
    forward_pass(model, data, q, |i| (v[i], 0.0));
    backward_pass(model, data);
    &data.tau
}

/// The gravity torques `g(q)` (RNEA at `q̇ = q̈ = 0`), into `data.tau`.
pub fn gravity<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DVector<f64> {
    check_len(model, "q", q);
    let mut parent = *model.base_placement();
    let mut a_parent = base_acceleration(model);
    for (i, joint) in model.joints().iter().enumerate() {
        let li = joint_placement(joint, q[i]);
        parent = parent.compose(&li);
        let ai = li.act_inv_motion(&a_parent);
        data.joint_placements[i] = li;
        data.placements[i] = parent;
        data.v[i] = Motion::zero();
        data.a[i] = ai;
        data.f[i] = joint.inertia.apply(&ai);
        a_parent = ai;
    }
    backward_pass(model, data);
    &data.tau
}

#[inline]
fn forward_pass(model: &Model, data: &mut Data, q: &[f64], va: impl Fn(usize) -> (f64, f64)) {
    let mut parent = *model.base_placement();
    let mut v_parent = Motion::zero();
    let mut a_parent = base_acceleration(model);
    for (i, joint) in model.joints().iter().enumerate() {
        let (vi_dot, ai_dot) = va(i);
        let li = joint_placement(joint, q[i]);
        parent = parent.compose(&li);
        let s = motion_subspace(joint);
        let vj = s * vi_dot;
        let vi = li.act_inv_motion(&v_parent) + vj;
        let ai = li.act_inv_motion(&a_parent) + s * ai_dot + vi.cross(&vj);
        let inertia = &joint.inertia;
        data.f[i] = inertia.apply(&ai) + vi.cross_force(&inertia.apply(&vi));
        data.joint_placements[i] = li;
        data.placements[i] = parent;
        data.v[i] = vi;
        data.a[i] = ai;
        v_parent = vi;
        a_parent = ai;
    }
}

#[inline]
fn backward_pass(model: &Model, data: &mut Data) {
    for i in (0..model.nv()).rev() {
        let joint = &model.joints()[i];
        let fi = data.f[i];
        data.tau[i] = motion_subspace(joint).dot(&fi);
        if i > 0 {
            let up = data.joint_placements[i].act_force(&fi);
            data.f[i - 1] += up;
        }
    }
}
