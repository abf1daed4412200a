//! # dualarm-coop
//!
//! Two spatial arms from URDF holding one rigid box
//! (docs/spatial-cooperation.md): the cooperative model, the rigid grasp as
//! a closed chain with exact constrained dynamics, the grasp matrix of two
//! 6-D grasps and its pseudo-inverse, the object's ten inertial parameters
//! kept physically consistent, a quintic path in SE(3), and the paper's
//! controller (eq. 19) on SE(3) without its network, with the object model
//! fixed or adapted.
//!
//! Notation (the paper's symbols, in 3-D):
//!
//! | paper | code | meaning |
//! |---|---|---|
//! | z, ż | `pose`, `twist` | object pose (R, p) and twist ν = (ṗ, ω), world axes |
//! | z_d | [`path::SpatialReference`] | the planned pose, twist, acceleration |
//! | E, E⁺ | [`grasp::grasp_matrix`], [`grasp::distribute`] | G (6×12) and G⁺ |
//! | F | `wrench` | the two grasp wrenches (f, n), at the grasp frames, world axes |
//! | F_z | `resultant` | the object's wrench about its centre |
//! | π | [`inertial::Params`] | (m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz) |
//!
//! Conventions: twists `(ṗ, ω)` and wrenches `(f, n)` linear part first, in
//! world axes at the point named (Pinocchio's `LocalWorldAligned`); joint
//! quantities are padded to [`dense::MAX_JOINTS`] so nothing in a step
//! allocates.

pub mod arm;
pub mod chain;
pub mod closed_loop;
pub mod control;
pub mod dense;
pub mod grasp;
pub mod ik;
pub mod inertial;
pub mod model;
pub mod object;
pub mod pair;
pub mod path;
pub mod so3;

pub use chain::{ChainData, ChainOutputs, ClosedChain};
pub use model::CoopModel;
pub use path::{SpatialQuintic, SpatialReference};
