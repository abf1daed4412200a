//! # dualarm-spatial
//!
//! Rigid-body kinematics and dynamics of spatial serial arms described in
//! URDF, in Pinocchio's split: an immutable, validated [`Model`] (joints,
//! frames, inertias, limits) and a preallocated [`Data`] holding every
//! computed quantity; algorithms are free functions `algo(&model, &mut data, ...)`
//! named after the textbook quantity (Featherstone, *Rigid Body Dynamics
//! Algorithms*, 2008; Pinocchio). No algorithm allocates once `Data` exists.
//!
//! Conventions (docs/spatial.md): spatial vectors linear part first,
//! `(v, ω)` and `(f, n)`, as Pinocchio; a placement `aMb = (R, p)` maps
//! coordinates in `b` to `a`; `q`, `q̇`, `q̈` and `τ` have one entry per joint
//! (a continuous joint's `q` is its angle); the ten inertial parameters of a
//! body are `(m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)` with `I` about the
//! body frame's origin.
//!
//! | algorithm | quantity | source |
//! |---|---|---|
//! | [`forward_kinematics`], [`update_frame_placements`] | `oMi`, `oMf` | Featherstone §4.1 |
//! | [`frame_jacobian`], [`compute_joint_jacobians`] | `J(q)` | §8.2 |
//! | [`frame_jacobian_time_variation_times_v`] | `J̇(q, q̇) q̇` | §8.2 |
//! | [`rnea`], [`nonlinear_effects`], [`gravity`] | `τ = M q̈ + C q̇ + g` | Table 5.1 |
//! | [`crba`] | `M(q)` | Table 6.2 |
//! | [`coriolis_times`] | `C(q, q̇) y`, `Ṁ − 2C` skew | Niemeyer, Slotine 1991 |
//! | [`aba`] | `q̈ = M⁻¹ (τ − C q̇ − g)` | Table 7.1 |
//! | [`joint_torque_regressor`], [`body_regressor`] | `τ = Y π` | Atkeson et al. 1986 |
//!
//! ```
//! use dualarm_spatial::{crba, rnea, Data, Model, UrdfOptions};
//!
//! let urdf = r#"<robot name="pendulum">
//!   <link name="base"/>
//!   <link name="rod"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
//!     <inertia ixx="0" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
//!   <joint name="hinge" type="continuous"><parent link="base"/><child link="rod"/>
//!     <axis xyz="0 1 0"/></joint>
//! </robot>"#;
//! let model = Model::from_urdf_str(urdf, "pendulum.urdf", &UrdfOptions::default())?;
//! let mut data = Data::new(&model);
//! let m = crba(&model, &mut data, &[0.0])[(0, 0)];
//! assert!((m - (0.1 + 2.0 * 0.25)).abs() < 1e-12); // I_c + m r²
//! // a horizontal rod along +x, gravity along −z: gravity turns it by +m g r
//! // about +y, so holding it takes τ = −m g r
//! let tau = rnea(&model, &mut data, &[0.0], &[0.0], &[0.0])[0];
//! assert!((tau + 2.0 * 9.81 * 0.5).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod aba;
pub mod chain;
pub mod coriolis;
pub mod crba;
pub mod data;
pub mod energy;
pub mod export;
pub mod inertia;
pub mod inspect;
pub mod jacobian;
pub mod joint;
pub mod kinematics;
pub mod model;
pub mod motion;
pub mod regressor;
pub mod rnea;
pub mod se3;
mod small;
pub mod urdf;

pub use aba::aba;
pub use chain::UrdfOptions;
pub use coriolis::coriolis_times;
pub use crba::crba;
pub use data::Data;
pub use energy::{kinetic_energy, potential_energy};
pub use inertia::Inertia;
pub use jacobian::{compute_joint_jacobians, frame_jacobian};
pub use kinematics::{
    forward_kinematics, forward_kinematics_motion, frame_acceleration, frame_classical_acceleration, frame_jacobian_time_variation_times_v, frame_placement,
    frame_velocity, update_frame_placements, Reference,
};
pub use model::{Frame, Joint, JointKind, JointSpec, Limits, Model, ModelError};
pub use motion::{Force, Motion};
pub use regressor::{body_regressor, joint_torque_regressor, rigid_body_regressor};
pub use rnea::{gravity, nonlinear_effects, rnea};
pub use se3::Se3;
pub use urdf::UrdfError;
