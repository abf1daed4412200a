//! Inverse kinematics of one arm's grasp frame (the start pose, and the check
//! of the planned path before a run): Newton's method on the pose residual
//! `r = (p* − p, log(R* Rᵀ))` with the least-norm step `δq = Jᵀ (J Jᵀ)⁺ r`
//! (damped while far), plus, on a redundant arm, a step in the null space of
//! J toward the seed posture, so the solution stays near the posture asked for.

use dualarm_spatial::{compute_joint_jacobians, Data, Model, Se3};
use nalgebra::{Matrix6, Vector6};

use crate::arm::frame_kinematics;
use crate::dense::{joint_vec, JointVec, SemiDefinite6, MAX_JOINTS};
use crate::so3;

/// Why no joint angles reach a pose.
#[derive(Debug, Clone, PartialEq)]
pub enum IkFailure {
    /// Newton's method did not bring the residual under the tolerance.
    Unreached {
        /// The residual left: position (m) and angle (rad).
        position: f64,
        /// rad.
        angle: f64,
    },
    /// The solution needs a joint outside its limits.
    Limit {
        /// The joint's name.
        joint: String,
        /// Its angle, rad (or m).
        value: f64,
        /// Its limits.
        lower: f64,
        /// Its limits.
        upper: f64,
    },
}

impl std::fmt::Display for IkFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IkFailure::Unreached { position, angle } => write!(f, "out of reach (inverse kinematics stopped {position:.3e} m and {angle:.3e} rad away)"),
            IkFailure::Limit { joint, value, lower, upper } => write!(f, "it needs joint {joint} at {value:.4}, outside its limits [{lower}, {upper}]"),
        }
    }
}

/// The pose residual `(p* − p, log(R* Rᵀ))`.
pub fn pose_residual(target: &Se3, at: &Se3) -> Vector6<f64> {
    let dp = target.translation - at.translation;
    let dr = so3::orientation_error(&target.rotation, &at.rotation);
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Joint angles that put frame `frame` of `model` at `target`, from `seed`
/// (n entries), within the joints' limits; the residual left is below
/// `1e-12` m and rad.
pub fn solve(model: &Model, data: &mut Data, frame: usize, target: &Se3, seed: &[f64]) -> Result<Vec<f64>, IkFailure> {
    let n = model.nv();
    let mut q = joint_vec(seed);
    let seed_v = joint_vec(seed);
    let zeros = [0.0; MAX_JOINTS];
    let mut r = Vector6::zeros();
    let mut damping = 1e-2;
    for _ in 0..400 {
        compute_joint_jacobians(model, data, &q.as_slice()[..n]);
        let k = frame_kinematics(model, data, frame, &zeros[..n]);
        r = pose_residual(target, &k.placement);
        let j = k.jacobian;
        let norm = r.norm();
        if norm < 1e-13 {
            break;
        }
        // damped least norm while far, plain Newton near the solution
        let lambda2 = if norm > 1e-6 { damping } else { 0.0 };
        let jjt = j * j.transpose() + Matrix6::identity() * lambda2;
        let f = SemiDefinite6::new(&jjt);
        let step_task = j.transpose() * f.solve(&r);
        // a pull toward the seed in J's null space: (1 − J⁺ J)(seed − q)
        let pull = seed_v - q;
        let pull_null = pull - j.transpose() * SemiDefinite6::new(&(j * j.transpose())).solve(&(j * pull));
        let gain = if norm > 1e-6 { 0.2 } else { 0.0 };
        let mut step = step_task + pull_null * gain;
        // limit the step to keep the iteration in its basin
        let big = step.amax();
        if big > 0.5 {
            step *= 0.5 / big;
        }
        let trial = q + step;
        compute_joint_jacobians(model, data, &trial.as_slice()[..n]);
        let r_trial = pose_residual(target, &frame_kinematics(model, data, frame, &zeros[..n]).placement);
        if r_trial.norm() < norm || norm < 1e-6 {
            q = trial;
            damping = (damping * 0.5).max(1e-6);
        } else {
            damping *= 4.0;
            if damping > 1e6 {
                break;
            }
        }
    }
    let position = r.fixed_rows::<3>(0).norm();
    let angle = r.fixed_rows::<3>(3).norm();
    if position > 1e-12 || angle > 1e-12 {
        return Err(IkFailure::Unreached { position, angle });
    }
    for (j, joint) in model.joints().iter().enumerate() {
        let l = &joint.limits;
        if q[j] < l.lower || q[j] > l.upper {
            return Err(IkFailure::Limit { joint: joint.name.clone(), value: q[j], lower: l.lower, upper: l.upper });
        }
    }
    Ok(q.as_slice()[..n].to_vec())
}

/// The smallest singular value of a frame's Jacobian at `q` (its rows m and rad).
pub fn sigma_min(model: &Model, data: &mut Data, frame: usize, q: &[f64]) -> f64 {
    compute_joint_jacobians(model, data, q);
    let zeros = [0.0; MAX_JOINTS];
    let j = frame_kinematics(model, data, frame, &zeros[..q.len()]).jacobian;
    (j * j.transpose()).symmetric_eigenvalues().min().max(0.0).sqrt()
}

/// A padded vector's first n entries, owned.
pub fn to_vec(x: &JointVec, n: usize) -> Vec<f64> {
    x.as_slice()[..n].to_vec()
}
