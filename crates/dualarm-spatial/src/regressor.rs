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

use crate::data::Data;
use crate::jacobian::world_axis;
use crate::kinematics::check_len;
use crate::model::Model;
use crate::motion::Motion;

/// The 6 × 10 regressor of one rigid body's wrench: `f = I a + v ×* I v = Y_b(v, a) π`
/// with the twist `v` and the spatial acceleration `a` in the body's frame.
pub fn body_regressor(v: &Motion, a: &Motion) -> SMatrix<f64, 6, 10> {
    let (vl, w) = (&v.linear, &v.angular);
    let (al, alpha) = (&a.linear, &a.angular);
    let mut y = SMatrix::<f64, 6, 10>::zeros();
    // m: the linear acceleration of the frame's origin, a_v + ω × v
    let lin_m = al + w.cross(vl);
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(&lin_m);
    // h_k: f = −e_k × α − ω × (e_k × ω), n = e_k × a_v + ω × (e_k × v) − v × (e_k × ω)
    for k in 0..3 {
        let e = Vector3::ith(k, 1.0);
        let e_w = e.cross(w);
        let lin = -e.cross(alpha) - w.cross(&e_w);
        let ang = e.cross(al) + w.cross(&e.cross(vl)) - vl.cross(&e_w);
        y.fixed_view_mut::<3, 1>(0, 1 + k).copy_from(&lin);
        y.fixed_view_mut::<3, 1>(3, 1 + k).copy_from(&ang);
    }
    // I entries (xx, xy, yy, xz, yz, zz): n = E α + ω × (E ω) for the unit symmetric E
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
        let ang = e_alpha + w.cross(&e_w);
        y.fixed_view_mut::<3, 1>(3, 4 + c).copy_from(&ang);
    }
    y
}

/// The regressor of a free rigid body's wrench under gravity: the wrench `f`
/// that moves it with twist `v` and spatial acceleration `a` (its frame)
/// while gravity `g` (m/s², in its frame) pulls, `f = I (a − (g, 0)) + v ×* I v
/// = Y_b(v, a − (g, 0)) π`.
pub fn rigid_body_regressor(v: &Motion, a: &Motion, gravity: &Vector3<f64>) -> SMatrix<f64, 6, 10> {
    body_regressor(v, &Motion { linear: a.linear - gravity, angular: a.angular })
}

/// The joint-torque regressor `Y(q, q̇, q̈)` (n × 10 n) with `τ = Y π`, `π` the
/// bodies' parameters stacked base to tip, into `data.regressor`.
pub fn joint_torque_regressor<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], a: &[f64]) -> &'a DMatrix<f64> {
    check_len(model, "a", a);
    crate::kinematics::forward_kinematics_motion(model, data, q, v, a);
    let gravity = crate::rnea::base_acceleration(model);
    let n = model.nv();
    for (i, joint) in model.joints().iter().enumerate() {
        data.s_world[i] = world_axis(joint.kind.is_rotational(), &joint.axis, &data.placements[i]);
    }
    data.regressor.fill(0.0);
    for i in 0..n {
        // gravity enters as the base's acceleration −g, seen from body i
        let g_i = data.placements[i].act_inv_motion(&model.base_placement().act_motion(&gravity));
        let yb = body_regressor(&data.v[i], &(data.a[i] + g_i));
        let o_m_i = data.placements[i];
        for j in 0..=i {
            let s = o_m_i.act_inv_motion(&data.s_world[j]).to_vector();
            let row = s.transpose() * yb;
            for k in 0..10 {
                data.regressor[(j, 10 * i + k)] = row[k];
            }
        }
    }
    &data.regressor
}
