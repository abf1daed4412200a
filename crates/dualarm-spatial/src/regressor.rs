//! Regressors: the dynamics written linear in the ten inertial parameters
//! of each body, `π = (m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)`
//! (`h = m c`, `I` about the body frame's origin: Pinocchio's order, see
//! [`Inertia::dynamic_parameters`](crate::Inertia::dynamic_parameters)).
//!
//! A body's wrench `f = I a + v ×* I v` is `Y_b(v, a) π` (Atkeson, An,
//! Hollerbach 1986; Pinocchio's `bodyRegressor`). The joint torques are
//! `τ_j = Σ_{i ≥ j} S_jᵀ jX*_i f_i`, so `τ = Y(q, q̇, q̈) π` with block
//! `Y[j, 10i..10i+10] = (iX_j S_j)ᵀ Y_b(v_i, a_i)` for `j ≤ i`, zero for `j > i`
//! (Pinocchio's `computeJointTorqueRegressor`).

use nalgebra::{DMatrix, SMatrix, Vector3};

use crate::motion::Force;
use crate::small::{add, cross, scale, sub};

use crate::data::Data;
use crate::joint::motion_subspace;
use crate::model::Model;
use crate::motion::Motion;

/// The 6 × 10 regressor of one rigid body's wrench: `f = I a + v ×* I v = Y_b(v, a) π`
/// with the twist `v` and the spatial acceleration `a` in the body's frame.
pub fn body_regressor(v: &Motion, a: &Motion) -> SMatrix<f64, 6, 10> {
    let cols = body_regressor_columns(v, a);
    let mut y = SMatrix::<f64, 6, 10>::zeros();
    for (k, c) in cols.iter().enumerate() {
        for r in 0..3 {
            y[(r, k)] = c.linear[r];
            y[(3 + r, k)] = c.angular[r];
        }
    }
    y
}

/// The ten columns of [`body_regressor`], each the wrench of a unit parameter:
/// * `m`: `(a_v + ω × v, 0)`;
/// * `h_k`: `(−e_k × α − ω × (e_k × ω), e_k × a_v + ω × (e_k × v) − v × (e_k × ω))`;
/// * `I` entries (xx, xy, yy, xz, yz, zz): `(0, E α + ω × (E ω))` for the unit symmetric `E`.
#[inline]
pub(crate) fn body_regressor_columns(v: &Motion, a: &Motion) -> [Force; 10] {
    let (vl, w) = (&v.linear, &v.angular);
    let (al, alpha) = (&a.linear, &a.angular);
    let mut cols = [Force::zero(); 10];
    cols[0].linear = add(al, &cross(w, vl));
    for k in 0..3 {
        let e = Vector3::ith(k, 1.0);
        let e_w = cross(&e, w);
        cols[1 + k] = Force {
            linear: scale(&add(&cross(&e, alpha), &cross(w, &e_w)), -1.0),
            angular: sub(&add(&cross(&e, al), &cross(w, &cross(&e, vl))), &cross(vl, &e_w)),
        };
    }
    let pairs = [(0, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 2)];
    for (c, &(r, s)) in pairs.iter().enumerate() {
        let mut e_alpha = Vector3::zeros();
        let mut e_w = Vector3::zeros();
        e_alpha[r] += alpha[s];
        e_w[r] += w[s];
        if r != s {
            e_alpha[s] += alpha[r];
            e_w[s] += w[r];
        }
        cols[4 + c].angular = add(&e_alpha, &cross(w, &e_w));
    }
    cols
}

/// The regressor of a free rigid body's wrench under gravity: the wrench `f`
/// that moves it with twist `v` and spatial acceleration `a` (its frame)
/// while gravity `g` (m/s², in its frame) pulls, `f = I (a − (g, 0)) + v ×* I v
/// = Y_b(v, a − (g, 0)) π`.
pub fn rigid_body_regressor(v: &Motion, a: &Motion, gravity: &Vector3<f64>) -> SMatrix<f64, 6, 10> {
    body_regressor(v, &Motion { linear: a.linear - gravity, angular: a.angular })
}

/// The joint-torque regressor `Y(q, q̇, q̈)` (n × 10 n) with `τ = Y π`, `π` the
/// bodies' parameters stacked base to tip, into `data.regressor` (its blocks
/// below the block diagonal, joint j after body i, are never written: they
/// keep the zeros of `Data::new`). Runs the
/// forward pass of [`rnea`](crate::rnea) (gravity as `a_{−1} = −g`) and carries
/// every joint axis down the chain in the current body's frame.
pub fn joint_torque_regressor<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], a: &[f64]) -> &'a DMatrix<f64> {
    crate::rnea::motion_pass(model, data, q, v, a);
    let n = model.nv();
    let y = data.regressor.as_mut_slice(); // column-major, n rows
                                           // data.s_world holds here S_j expressed in body i's frame, j ≤ i
    let axes = &mut data.s_world;
    for (i, joint) in model.joints().iter().enumerate() {
        let li = &data.joint_placements[i];
        for s in axes[..i].iter_mut() {
            *s = li.act_inv_motion(s);
        }
        axes[i] = motion_subspace(joint);
        let cols = body_regressor_columns(&data.v[i], &data.a[i]);
        // Y_b by rows (6 × 10), so that sᵀ Y_b is six multiply-adds of 10-vectors
        let mut rows = [[0.0; 10]; 6];
        for (k, c) in cols.iter().enumerate() {
            for r in 0..3 {
                rows[r][k] = c.linear[r];
                rows[3 + r][k] = c.angular[r];
            }
        }
        for (j, s) in axes[..=i].iter().enumerate() {
            let sv = [s.linear.x, s.linear.y, s.linear.z, s.angular.x, s.angular.y, s.angular.z];
            let mut row = [0.0; 10];
            for (sr, yr) in sv.iter().zip(&rows) {
                for (x, y) in row.iter_mut().zip(yr) {
                    *x += sr * y;
                }
            }
            for (k, x) in row.iter().enumerate() {
                y[(10 * i + k) * n + j] = *x;
            }
        }
        // entries with j > i (joint j after body i) stay the zeros Data::new wrote
    }
    &data.regressor
}
