//! Forward kinematics: joint and frame placements, body twists and
//! accelerations (Featherstone 2008, §3.3 and the first pass of Table 5.1;
//! Pinocchio's `forwardKinematics`, `updateFramePlacements`, `getFrame*`).
//!
//! Body `i`'s twist in its own frame is `v_i = iX_{i−1} v_{i−1} + S_i q̇_i` and
//! its acceleration `a_i = iX_{i−1} a_{i−1} + S_i q̈_i + v_i × S_i q̇_i`.

use crate::data::Data;
use crate::joint::{joint_placement, motion_subspace};
use crate::model::Model;
use crate::motion::Motion;
use crate::se3::Se3;

/// The frame in which a frame's velocity, acceleration or Jacobian is given
/// (Pinocchio's `ReferenceFrame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    /// The frame itself: twist of the body at the frame's origin, in its axes.
    Local,
    /// The world frame: twist of the body at the world's origin, in world axes.
    World,
    /// At the frame's origin, in world axes (the "classical" Jacobian `[ṗ; ω]`).
    LocalWorldAligned,
}

pub(crate) fn check_len(model: &Model, what: &str, x: &[f64]) {
    assert!(x.len() == model.nv(), "{what} has {} entries; the model has {} joints", x.len(), model.nv());
}

/// Joint placements at `q` (n entries): fills `data.joint_placements` and `data.placements`.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64]) {
    check_len(model, "q", q);
    let mut parent = model.base_placement();
    let rows = model.joints().iter().zip(q).zip(data.joint_placements.iter_mut().zip(data.placements.iter_mut()));
    for ((joint, &qi), (li, oi)) in rows {
        *li = joint_placement(joint, qi);
        *oi = parent.compose(li);
        parent = oi;
    }
}

/// [`forward_kinematics`] and the body twists `data.v` and accelerations
/// `data.a` (each in its body's frame, gravity not included) at `(q, v, a)`.
pub fn forward_kinematics_motion(model: &Model, data: &mut Data, q: &[f64], v: &[f64], a: &[f64]) {
    check_len(model, "v", v);
    check_len(model, "a", a);
    forward_kinematics(model, data, q);
    let mut v_parent = Motion::zero();
    let mut a_parent = Motion::zero();
    for (i, joint) in model.joints().iter().enumerate() {
        let s = motion_subspace(joint);
        let li = &data.joint_placements[i];
        let vj = s * v[i];
        let vi = li.act_inv_motion(&v_parent) + vj;
        let ai = li.act_inv_motion(&a_parent) + s * a[i] + vi.cross(&vj);
        data.v[i] = vi;
        data.a[i] = ai;
        v_parent = vi;
        a_parent = ai;
    }
}

/// The placement of frame `frame` in the world from `data.placements`.
pub fn frame_placement(model: &Model, data: &Data, frame: usize) -> Se3 {
    let f = &model.frames()[frame];
    match f.parent {
        Some(j) => data.placements[j].compose(&f.placement),
        None => model.base_placement().compose(&f.placement),
    }
}

/// Every frame's world placement into `data.frame_placements` (after [`forward_kinematics`]).
pub fn update_frame_placements(model: &Model, data: &mut Data) {
    for k in 0..model.frames().len() {
        data.frame_placements[k] = frame_placement(model, data, k);
    }
}

/// A motion of the body carrying `frame`, given in that body's joint frame
/// (`m_body`), expressed in `reference` for frame `frame`.
fn express(model: &Model, data: &Data, frame: usize, m_body: &Motion, reference: Reference) -> Motion {
    let f = &model.frames()[frame];
    match reference {
        Reference::Local => f.placement.act_inv_motion(m_body),
        Reference::World => match f.parent {
            Some(j) => data.placements[j].act_motion(m_body),
            None => model.base_placement().act_motion(m_body),
        },
        Reference::LocalWorldAligned => {
            let local = f.placement.act_inv_motion(m_body);
            let r = frame_placement(model, data, frame).rotation;
            Motion { linear: r * local.linear, angular: r * local.angular }
        }
    }
}

fn body_motion(model: &Model, frame: usize, of: &[Motion]) -> Motion {
    match model.frames()[frame].parent {
        Some(j) => of[j],
        None => Motion::zero(),
    }
}

/// The twist of the body carrying `frame` at the frame's origin, in
/// `reference` (after [`forward_kinematics_motion`]): `J(q) v`.
pub fn frame_velocity(model: &Model, data: &Data, frame: usize, reference: Reference) -> Motion {
    express(model, data, frame, &body_motion(model, frame, &data.v), reference)
}

/// The spatial acceleration of the body carrying `frame`, in `reference`
/// (after [`forward_kinematics_motion`]): `J a + J̇ v` for `Local` and `World`.
pub fn frame_acceleration(model: &Model, data: &Data, frame: usize, reference: Reference) -> Motion {
    express(model, data, frame, &body_motion(model, frame, &data.a), reference)
}

/// The classical acceleration of the frame's origin and the angular
/// acceleration, in world axes: `(p̈, ω̇) = J_lwa a + J̇_lwa v` (after
/// [`forward_kinematics_motion`]). With `a = 0` it is `J̇ v`, the term a task-space
/// controller needs: `p̈ = R (a_v + ω × v)` from the local spatial `(v, ω)`, `(a_v, ω̇)`.
pub fn frame_classical_acceleration(model: &Model, data: &Data, frame: usize) -> Motion {
    let f = &model.frames()[frame];
    let v = f.placement.act_inv_motion(&body_motion(model, frame, &data.v));
    let a = f.placement.act_inv_motion(&body_motion(model, frame, &data.a));
    let r = frame_placement(model, data, frame).rotation;
    Motion { linear: r * (a.linear + v.angular.cross(&v.linear)), angular: r * a.angular }
}

/// `J̇(q, v) v` of frame `frame` in `reference`: the frame's acceleration at
/// `q̈ = 0` (classical for `LocalWorldAligned`, spatial otherwise). Runs
/// [`forward_kinematics_motion`] with `a = 0`.
pub fn frame_jacobian_time_variation_times_v(model: &Model, data: &mut Data, q: &[f64], v: &[f64], frame: usize, reference: Reference) -> Motion {
    check_len(model, "q", q);
    check_len(model, "v", v);
    // a = 0 without a buffer: the recursion of forward_kinematics_motion with q̈ = 0
    forward_kinematics(model, data, q);
    let mut v_parent = Motion::zero();
    let mut a_parent = Motion::zero();
    for (i, joint) in model.joints().iter().enumerate() {
        let s = motion_subspace(joint);
        let li = &data.joint_placements[i];
        let vj = s * v[i];
        let vi = li.act_inv_motion(&v_parent) + vj;
        let ai = li.act_inv_motion(&a_parent) + vi.cross(&vj);
        data.v[i] = vi;
        data.a[i] = ai;
        v_parent = vi;
        a_parent = ai;
    }
    match reference {
        Reference::LocalWorldAligned => frame_classical_acceleration(model, data, frame),
        r => frame_acceleration(model, data, frame, r),
    }
}
