//! The joint-space mass matrix by the composite-rigid-body algorithm
//! (Featherstone 2008, §6.2, Table 6.2), written in the world frame as
//! Pinocchio's `crba` does: with `S_j` and the body inertias in world axes,
//! the composite inertia of the bodies from `i` to the tip is the plain sum
//! `Ic_i = Σ_{k ≥ i} oI_k`, and `M_ji = S_jᵀ Ic_i S_i` for `j ≤ i`.

use nalgebra::DMatrix;

use crate::data::Data;
use crate::jacobian::world_axis;
use crate::kinematics::forward_kinematics;
use crate::model::Model;

/// The mass matrix `M(q)` (n × n, symmetric positive definite, kg m² / kg)
/// into `data.mass_matrix`, both triangles; also fills the kinematics and
/// `data.jacobian`.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    forward_kinematics(model, data, q);
    let n = model.nv();
    let rows = data.s_world.iter_mut().zip(data.inertia_world.iter_mut()).zip(&data.placements);
    for (joint, ((s, inertia), o_m_i)) in model.joints().iter().zip(rows) {
        *s = world_axis(joint.kind.is_rotational(), &joint.axis, o_m_i);
        *inertia = joint.inertia.transformed(o_m_i);
    }
    for i in (0..n).rev() {
        if i + 1 < n {
            let child = data.inertia_world[i + 1];
            data.inertia_world[i] += child;
        }
        let fi = data.inertia_world[i].apply(&data.s_world[i]);
        let m = data.mass_matrix.as_mut_slice(); // column-major
        for j in 0..=i {
            let mji = data.s_world[j].dot(&fi);
            m[i * n + j] = mji;
            m[j * n + i] = mji;
        }
    }
    for (j, s) in data.s_world.iter().enumerate() {
        let mut c = data.jacobian.column_mut(j);
        c.copy_from_slice(&[s.linear.x, s.linear.y, s.linear.z, s.angular.x, s.angular.y, s.angular.z]);
    }
    &data.mass_matrix
}
