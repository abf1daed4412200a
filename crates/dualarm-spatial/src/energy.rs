//! Mechanical energy of the arm (Featherstone 2008, §5.1 and eq. 9.2):
//! kinetic `T = Σ ½ v_iᵀ I_i v_i = ½ q̇ᵀ M q̇`, potential `U = −Σ m_i gᵀ c_i`
//! (zero with every centre of mass at the world's origin).

use crate::data::Data;
use crate::kinematics::{check_len, forward_kinematics, forward_kinematics_motion};
use crate::model::Model;

/// Kinetic energy at `(q, q̇)`, J. Fills `data.v`.
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> f64 {
    check_len(model, "v", v);
    // the accelerations this also computes are not used (any `a` will do)
    forward_kinematics_motion(model, data, q, v, v);
    model.joints().iter().zip(&data.v).map(|(j, vi)| j.inertia.kinetic_energy(vi)).sum()
}

/// Potential energy in gravity at `q`, J.
pub fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> f64 {
    forward_kinematics(model, data, q);
    let g = model.gravity();
    model.joints().iter().zip(&data.placements).map(|(j, m)| -j.inertia.mass * g.dot(&m.act_point(&j.inertia.com()))).sum()
}
