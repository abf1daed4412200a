//! Forward dynamics by the articulated-body algorithm (Featherstone 2008,
//! §7.3, Table 7.1), written in the world frame as Pinocchio 3's `aba`: the
//! articulated inertias `IA_i` are then summed without a change of frame.
//!
//! 1. forward: `v_i = v_{i−1} + S_i q̇_i`, `c_i = v_i × S_i q̇_i`,
//!    `IA_i = oI_i`, `pA_i = v_i ×* oI_i v_i`;
//! 2. backward: `U_i = IA_i S_i`, `D_i = S_iᵀ U_i`, `u_i = τ_i − S_iᵀ pA_i`,
//!    `IA_{i−1} += IA_i − U_i U_iᵀ / D_i`,
//!    `pA_{i−1} += pA_i + (IA_i − U_i U_iᵀ / D_i) c_i + U_i u_i / D_i`;
//! 3. forward: `a'_i = a_{i−1} + c_i`, `q̈_i = (u_i − U_iᵀ a'_i) / D_i`,
//!    `a_i = a'_i + S_i q̈_i`, from `a_{−1} = (−g, 0)`.

use nalgebra::{DVector, Vector6};

use crate::data::Data;
use crate::jacobian::world_axis;
use crate::joint::joint_placement;
use crate::kinematics::check_len;
use crate::model::Model;
use crate::motion::Motion;

/// Joint accelerations `q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q))` at `q`, `v = q̇`
/// and joint torques `tau` (n entries each), into `data.ddq`.
pub fn aba<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], tau: &[f64]) -> &'a DVector<f64> {
    check_len(model, "q", q);
    check_len(model, "v", v);
    check_len(model, "tau", tau);
    let n = model.nv();
    let mut parent = *model.base_placement();
    let mut v_parent = Motion::zero();
    for (i, joint) in model.joints().iter().enumerate() {
        let li = joint_placement(joint, q[i]);
        parent = parent.compose(&li);
        data.joint_placements[i] = li;
        data.placements[i] = parent;
        let s = world_axis(joint.kind.is_rotational(), &joint.axis, &parent);
        let vj = s * v[i];
        let vi = v_parent + vj;
        let oi = joint.inertia.transformed(&parent);
        data.s_world[i] = s;
        data.v_world[i] = vi;
        data.c_world[i] = vi.cross(&vj);
        data.ia[i] = oi.matrix();
        data.pa[i] = vi.cross_force(&oi.apply(&vi)).to_vector();
        v_parent = vi;
    }
    for i in (0..n).rev() {
        let s = data.s_world[i].to_vector();
        let u = data.ia[i] * s;
        let d_inv = 1.0 / s.dot(&u);
        let ui = tau[i] - s.dot(&data.pa[i]);
        data.u[i] = u;
        data.d_inv[i] = d_inv;
        data.u_tau[i] = ui;
        if i > 0 {
            let mut ia = data.ia[i];
            ia.ger(-d_inv, &u, &u, 1.0);
            let c = data.c_world[i].to_vector();
            let pa = data.pa[i] + ia * c + u * (ui * d_inv);
            data.ia[i - 1] += ia;
            data.pa[i - 1] += pa;
        }
    }
    let g = model.gravity();
    let mut a_parent = Vector6::new(-g.x, -g.y, -g.z, 0.0, 0.0, 0.0);
    for i in 0..n {
        let a = a_parent + data.c_world[i].to_vector();
        let ddq = (data.u_tau[i] - data.u[i].dot(&a)) * data.d_inv[i];
        data.ddq[i] = ddq;
        a_parent = a + data.s_world[i].to_vector() * ddq;
    }
    &data.ddq
}
