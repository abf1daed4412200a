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
//!
//! These fill `data.joint_placements` but not the world placements
//! `data.placements` (not needed here; [`forward_kinematics`](crate::forward_kinematics) fills them).

use nalgebra::DVector;

use crate::data::Data;
use crate::joint::{joint_placement, motion_subspace};
use crate::kinematics::check_len;
use crate::model::Model;
use crate::motion::{Force, Motion};

/// Gravity as the base's spatial acceleration `(−g, 0)` in the base frame.
#[inline]
pub(crate) fn base_acceleration(model: &Model) -> Motion {
    Motion { linear: -model.base_placement().rotation.tr_mul(model.gravity()), angular: nalgebra::Vector3::zeros() }
}

/// Joint torques `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` at `q`, `v = q̇`, `a = q̈`
/// (n entries each), into `data.tau`; also fills `data.joint_placements`,
/// `data.v`, `data.a` (gravity included) and `data.f`.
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
    let mut a_parent = base_acceleration(model);
    let rows = data.joint_placements.iter_mut().zip(data.v.iter_mut()).zip(data.a.iter_mut().zip(data.f.iter_mut()));
    for ((joint, &qi), ((li, vi), (ai, fi))) in model.joints().iter().zip(q).zip(rows) {
        *li = joint_placement(joint, qi);
        *ai = li.act_inv_motion(&a_parent);
        *vi = Motion::zero();
        *fi = joint.inertia.apply(ai);
        a_parent = *ai;
    }
    backward_pass(model, data);
    &data.tau
}

#[inline]
fn forward_pass(model: &Model, data: &mut Data, q: &[f64], va: impl Fn(usize) -> (f64, f64)) {
    let mut v_parent = Motion::zero();
    let mut a_parent = base_acceleration(model);
    let rows = data.joint_placements.iter_mut().zip(data.v.iter_mut()).zip(data.a.iter_mut().zip(data.f.iter_mut()));
    for (i, ((joint, &qi), ((li, vi), (ai, fi)))) in model.joints().iter().zip(q).zip(rows).enumerate() {
        let (vi_dot, ai_dot) = va(i);
        *li = joint_placement(joint, qi);
        let s = motion_subspace(joint);
        let vj = s * vi_dot;
        *vi = li.act_inv_motion(&v_parent) + vj;
        *ai = li.act_inv_motion(&a_parent) + s * ai_dot + vi.cross(&vj);
        let inertia = &joint.inertia;
        *fi = inertia.apply(ai) + vi.cross_force(&inertia.apply(vi));
        v_parent = *vi;
        a_parent = *ai;
    }
}

/// The forward pass without the wrenches: `data.joint_placements`, `data.v`,
/// `data.a` with gravity (`a_{−1} = −g`).
pub(crate) fn motion_pass(model: &Model, data: &mut Data, q: &[f64], v: &[f64], a: &[f64]) {
    check_len(model, "q", q);
    check_len(model, "v", v);
    check_len(model, "a", a);
    let mut v_parent = Motion::zero();
    let mut a_parent = base_acceleration(model);
    let rows = data.joint_placements.iter_mut().zip(data.v.iter_mut().zip(data.a.iter_mut()));
    for ((joint, ((&qi, &vi_dot), &ai_dot)), (li, (vi, ai))) in model.joints().iter().zip(q.iter().zip(v).zip(a)).zip(rows) {
        *li = joint_placement(joint, qi);
        let s = motion_subspace(joint);
        let vj = s * vi_dot;
        *vi = li.act_inv_motion(&v_parent) + vj;
        *ai = li.act_inv_motion(&a_parent) + s * ai_dot + vi.cross(&vj);
        v_parent = *vi;
        a_parent = *ai;
    }
}

#[inline]
fn backward_pass(model: &Model, data: &mut Data) {
    let mut child = Force::zero();
    let rows = data.joint_placements.iter().zip(data.f.iter_mut()).zip(data.tau.iter_mut());
    // f_i += {i}X*_{i+1} f_{i+1}, carried from the tip down (zero past the tip)
    for (joint, ((li, fi), tau)) in model.joints().iter().zip(rows).rev() {
        *fi += child;
        *tau = motion_subspace(joint).dot(fi);
        child = li.act_force(fi);
    }
}
