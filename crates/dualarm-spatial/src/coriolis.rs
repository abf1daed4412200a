//! `C(q, q̇) y` for the Coriolis matrix whose `Ṁ − 2C` is skew-symmetric
//! (Niemeyer, Slotine, *Performance in adaptive manipulator control*,
//! IJRR 1991; Echeandia, Wensing, *Numerical methods to compute the Coriolis
//! matrix and Christoffel symbols for rigid-body systems*, JCND 2021): the
//! `C q̇_r` of Slotine–Li adaptive control, which the paper's eq. (12) uses.
//!
//! In the world frame, with body i's twist `V_i = J_i q̇`, `U_i = J_i y`,
//! `U̇_i = J̇_i y = Σ_{j≤i} (V_j × S_j) y_j` and its inertia `I_i`:
//!
//! ```text
//! C(q, q̇) y = Σ_i J_iᵀ (I_i U̇_i + B_i),   B_i = ½ (V_i ×* I_i U_i − I_i (V_i × U_i) + U_i ×* I_i V_i)
//! ```
//!
//! At `y = q̇` it is RNEA's `C(q, q̇) q̇` (`B_i = V_i ×* I_i V_i`). The
//! skew symmetry does not single this C out (`B_i = V_i ×* I_i U_i` has it
//! too); the symmetric ½(…) form is the one of the Christoffel symbols
//! (Echeandia, Wensing 2021).

use nalgebra::DVector;

use crate::data::Data;
use crate::jacobian::world_axis;
use crate::kinematics::{check_len, forward_kinematics};
use crate::model::Model;
use crate::motion::{Force, Motion};

/// `C(q, v) y` (n entries each; N m) into `data.tau`. Fills the kinematics
/// and leaves in `data.f` each body's force `I_i U̇_i + B_i` in world axes.
pub fn coriolis_times<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], y: &[f64]) -> &'a DVector<f64> {
    check_len(model, "v", v);
    check_len(model, "y", y);
    forward_kinematics(model, data, q);
    let (mut vel, mut u, mut u_dot) = (Motion::zero(), Motion::zero(), Motion::zero());
    for (i, joint) in model.joints().iter().enumerate() {
        let s = world_axis(joint.kind.is_rotational(), &joint.axis, &data.placements[i]);
        data.s_world[i] = s;
        vel += s * v[i];
        // Ṡ_i = V_{i−1} × S_i = V_i × S_i (S_i × S_i = 0)
        u_dot += vel.cross(&s) * y[i];
        u += s * y[i];
        let inertia = joint.inertia.transformed(&data.placements[i]);
        let b = (vel.cross_force(&inertia.apply(&u)) - inertia.apply(&vel.cross(&u)) + u.cross_force(&inertia.apply(&vel))) * 0.5;
        data.f[i] = inertia.apply(&u_dot) + b;
    }
    let mut total = Force::zero();
    for i in (0..model.nv()).rev() {
        total += data.f[i];
        data.tau[i] = data.s_world[i].dot(&total);
    }
    &data.tau
}
