//! Jacobians: joint axes in the world frame and the Jacobian of a frame
//! (Featherstone 2008, §8.2; Pinocchio's `computeJointJacobians`,
//! `computeFrameJacobian`). Column `j` of a frame's Jacobian is joint `j`'s
//! unit twist `S_j`, in the world frame `oX_j S_j`, then expressed in the
//! chosen [`Reference`]; columns of joints past the frame's body are zero.

use nalgebra::DMatrix;

use crate::data::Data;
use crate::joint::joint_placement;
use crate::kinematics::{check_len, Reference};
use crate::model::Model;
use crate::motion::Motion;
use crate::se3::Se3;

/// Joint `j`'s unit twist in the world frame from its placement `oMj`.
#[inline]
pub(crate) fn world_axis(rotational: bool, axis: &nalgebra::Vector3<f64>, o_m_j: &Se3) -> Motion {
    let w = o_m_j.rotation * axis;
    if rotational {
        Motion { linear: o_m_j.translation.cross(&w), angular: w }
    } else {
        Motion { linear: w, angular: nalgebra::Vector3::zeros() }
    }
}

#[inline]
fn set_column(m: &mut DMatrix<f64>, j: usize, x: &Motion) {
    let mut c = m.column_mut(j);
    c[0] = x.linear.x;
    c[1] = x.linear.y;
    c[2] = x.linear.z;
    c[3] = x.angular.x;
    c[4] = x.angular.y;
    c[5] = x.angular.z;
}

/// Forward kinematics at `q` (n entries) and every joint's unit twist in the
/// world frame: `data.jacobian` (6 × n, `(v, ω)` rows).
pub fn compute_joint_jacobians<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    crate::kinematics::forward_kinematics(model, data, q);
    for (j, joint) in model.joints().iter().enumerate() {
        let s = world_axis(joint.kind.is_rotational(), &joint.axis, &data.placements[j]);
        data.s_world[j] = s;
        set_column(&mut data.jacobian, j, &s);
    }
    &data.jacobian
}

/// The Jacobian (6 × n) of frame `frame` at `q` in `reference`: the frame's
/// twist is `J q̇` (for `LocalWorldAligned`, `(ṗ, ω)` in world axes). Computes
/// the kinematics of the joints up to the frame's body only; result in
/// `data.frame_jacobian`.
pub fn frame_jacobian<'a>(model: &Model, data: &'a mut Data, q: &[f64], frame: usize, reference: Reference) -> &'a DMatrix<f64> {
    check_len(model, "q", q);
    let f = &model.frames()[frame];
    let last = f.parent.map_or(0, |j| j + 1);
    let mut parent = *model.base_placement();
    for (i, joint) in model.joints()[..last].iter().enumerate() {
        let li = joint_placement(joint, q[i]);
        parent = parent.compose(&li);
        data.joint_placements[i] = li;
        data.placements[i] = parent;
    }
    let o_m_f = parent.compose(&f.placement);
    let p = o_m_f.translation;
    for (j, joint) in model.joints()[..last].iter().enumerate() {
        let s = world_axis(joint.kind.is_rotational(), &joint.axis, &data.placements[j]);
        let col = match reference {
            Reference::World => s,
            Reference::LocalWorldAligned => Motion { linear: s.linear + s.angular.cross(&p), angular: s.angular },
            Reference::Local => o_m_f.act_inv_motion(&s),
        };
        set_column(&mut data.frame_jacobian, j, &col);
    }
    for j in last..model.nv() {
        data.frame_jacobian.column_mut(j).fill(0.0);
    }
    &data.frame_jacobian
}
