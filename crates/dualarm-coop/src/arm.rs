//! One arm's terms in the cooperative model, from `dualarm-spatial`
//! (docs/spatial-cooperation.md#the-arms): the mass matrix `M(q)` and the
//! bias `C(q, q̇) q̇ + g(q)` (CRBA and RNEA), and for a frame on the arm its
//! placement, its Jacobian `J` in `LocalWorldAligned` form (`(ṗ, ω) = J q̇`,
//! world axes at the frame's origin) and `J̇(q, q̇) y` for any `y`, all padded
//! to [`MAX_JOINTS`](crate::dense::MAX_JOINTS).
//!
//! `J̇ y` comes from the world joint twists `S_j` (the columns of CRBA's
//! world Jacobian): joint j's axis is fixed in the body before it, so
//! `Ṡ_j = V_{j−1} × S_j` with `V_k = Σ_{i≤k} S_i q̇_i` the world twist of body
//! k (Featherstone 2008, §8.2), and a `LocalWorldAligned` column
//! `(S_v + S_ω × p, S_ω)` at the frame's origin `p` moving with `ṗ` has the
//! derivative `(Ṡ_v + Ṡ_ω × p + S_ω × ṗ, Ṡ_ω)`.

use dualarm_spatial::{crba, frame_placement, nonlinear_effects, Data, Model, Motion, Se3};
use nalgebra::{Vector3, Vector6};

use crate::dense::{JointMat, JointVec, TaskJac, MAX_JOINTS};

/// The joint-space terms of one arm at `(q, q̇)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmDynamics {
    /// `M(q)`, padded with the identity.
    pub mass: JointMat,
    /// `C(q, q̇) q̇ + g(q)`, N m, padded with zeros.
    pub bias: JointVec,
}

/// A frame's kinematics at `(q, q̇)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameKinematics {
    /// The frame in the world.
    pub placement: Se3,
    /// `J` (6 × n, padded): `(ṗ, ω) = J q̇`.
    pub jacobian: TaskJac,
    /// `(ṗ, ω)`, m/s and rad/s.
    pub twist: Vector6<f64>,
}

/// `M`, `C q̇ + g` at `(q, v)` (CRBA then RNEA at `q̈ = 0`); leaves in `data`
/// the world placements and joint twists the frame functions below read.
pub fn dynamics(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> ArmDynamics {
    let n = model.nv();
    let m = crba(model, data, q);
    let mut mass = JointMat::identity();
    for j in 0..n {
        for i in 0..n {
            mass[(i, j)] = m[(i, j)];
        }
    }
    let h = nonlinear_effects(model, data, q, v);
    let mut bias = JointVec::zeros();
    for i in 0..n {
        bias[i] = h[i];
    }
    ArmDynamics { mass, bias }
}

/// The world twist of joint `j` (column `j` of `data.jacobian`).
#[inline]
fn joint_twist(data: &Data, j: usize) -> Motion {
    let c = data.jacobian.column(j);
    Motion { linear: Vector3::new(c[0], c[1], c[2]), angular: Vector3::new(c[3], c[4], c[5]) }
}

/// The frame `frame`'s placement, Jacobian and twist at `v`, from the world
/// placements and joint twists in `data` (after [`dynamics`] or
/// `compute_joint_jacobians` at the same q).
pub fn frame_kinematics(model: &Model, data: &Data, frame: usize, v: &[f64]) -> FrameKinematics {
    let placement = frame_placement(model, data, frame);
    let p = placement.translation;
    let last = model.frames()[frame].parent.map_or(0, |j| j + 1);
    let mut jacobian = TaskJac::zeros();
    let mut twist = Vector6::zeros();
    for j in 0..last {
        let s = joint_twist(data, j);
        let lin = s.linear + s.angular.cross(&p);
        let col = Vector6::new(lin.x, lin.y, lin.z, s.angular.x, s.angular.y, s.angular.z);
        jacobian.set_column(j, &col);
        twist += col * v[j];
    }
    FrameKinematics { placement, jacobian, twist }
}

/// `J̇(q, v) y` of frame `frame` (`LocalWorldAligned`), from the joint twists
/// in `data` at q (module docs). With `y = v` it is the classical
/// acceleration of the frame at `q̈ = 0`: `(p̈, ω̇) = J q̈ + J̇ q̇`.
pub fn jacobian_dot_times(model: &Model, data: &Data, frame: usize, v: &[f64], y: &[f64]) -> Vector6<f64> {
    let p = frame_placement(model, data, frame).translation;
    let last = model.frames()[frame].parent.map_or(0, |j| j + 1);
    let mut body = Motion::zero(); // V_{j−1}
    let mut u = Motion::zero(); // Σ y_j Ṡ_j
    let mut y_ang = Vector3::zeros(); // Σ y_j S_ω,j
    for j in 0..last.min(MAX_JOINTS) {
        let s = joint_twist(data, j);
        u += body.cross(&s) * y[j];
        y_ang += s.angular * y[j];
        body += s * v[j];
    }
    let p_dot = body.linear + body.angular.cross(&p);
    let lin = u.linear + u.angular.cross(&p) + y_ang.cross(&p_dot);
    Vector6::new(lin.x, lin.y, lin.z, u.angular.x, u.angular.y, u.angular.z)
}

/// `x[..n]` of a padded vector.
pub fn active(x: &JointVec, n: usize) -> &[f64] {
    &x.as_slice()[..n]
}
