//! # dualarm
//!
//! Adaptive force/position control of two planar 3-DOF arms carrying a
//! rectangular object without a force sensor: the model, the plants, the
//! paper's controller (eq. 19) and its baselines, and a simulator. The
//! specification is the paper (its reference: `docs/model.md#the-paper`) as read consistently
//! in `docs/model.md`; equation numbers below are the paper's.
//!
//! The library does no I/O: the `dualarm` command line writes files, and the
//! crate `dualarm-io` reads scenario files and writes run folders for every
//! front end (also from your own program).
//!
//! ## From zero to a result
//!
//! The reference scenario (the paper's experiment), run with an observer:
//! every step's sample goes into the [`Summary`], nothing is stored.
//!
//! ```
//! use dualarm::{Scenario, Summary};
//!
//! let mut scenario = Scenario::default();
//! scenario.sim.duration = 0.5; // the paper runs 3 s; shortened for the doc-test
//! let mut ex = scenario.build()?;
//! let mut summary = Summary::start();
//! ex.run(&mut summary)?;
//! let s = summary.finish();
//! assert_eq!(s.steps, 501); // samples at t = 0, 0.001, ..., 0.5: the run records its end
//! assert!(s.max_abs_error[0] < 1e-2, "max |e_x| = {} m", s.max_abs_error[0]); // 7.06 mm (the paper: 5 mm)
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A controller of one's own implements [`Controller`] and runs in a
//! [`ClosedLoop`] with a plant and a path. Here the paper's controller with
//! every joint torque saturated at ±100 N m (the nalgebra types it needs are
//! re-exported: [`Vector6`] and friends):
//!
//! ```
//! use dualarm::{simulate, ClosedLoop, ControlOutputs, Controller, GraspKinematics, Reference, Scenario, Summary};
//!
//! struct Saturated<C> {
//!     inner: C,
//!     limit: f64,
//! }
//!
//! impl<C: Controller> Controller for Saturated<C> {
//!     fn state_dim(&self) -> usize {
//!         self.inner.state_dim()
//!     }
//!     fn initial_state(&self, x: &mut [f64]) {
//!         self.inner.initial_state(x)
//!     }
//!     fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
//!         let mut out = self.inner.control(t, kin, r, state, dstate);
//!         out.tau = out.tau.map(|tau| tau.clamp(-self.limit, self.limit));
//!         out
//!     }
//!     fn project_state(&self, state: &mut [f64]) {
//!         self.inner.project_state(state)
//!     }
//!     fn weight_norm(&self, state: &[f64]) -> f64 {
//!         self.inner.weight_norm(state)
//!     }
//! }
//!
//! let mut scenario = Scenario::default();
//! scenario.sim.duration = 0.2;
//! let ex = scenario.build()?;
//! // the scenario's plant and path, its controller inside the saturation
//! let z0 = ex.start_pose();
//! let mut system = ClosedLoop::new(ex.system.plant, Saturated { inner: ex.system.controller, limit: 100.0 }, ex.system.trajectory);
//! let mut x = system.initial_state(&z0)?; // this loop's own state vector
//! let mut summary = Summary::start();
//! simulate(&mut system, &mut x, 0.0, ex.dt, ex.steps, &mut summary)?;
//! let s = summary.finish();
//! assert!(s.max_abs_torque <= 100.0);
//! assert_eq!(s.steps, ex.steps + 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! To write the run folder of such a run (`timeseries.csv`, `summary.json`,
//! `scenario.toml`, which `dualarm report` turns into figures), hand
//! `dualarm_io::run_folder::RunWriter` to [`simulate`] in place of the
//! summary; `crates/dualarm-io/examples/custom_controller.rs` does it end to end.
//!
//! ## Notation
//!
//! | paper | meaning | code |
//! |---|---|---|
//! | q_i, q̇_i | joint angles / rates of arm i | `GraspKinematics::q()`, `::q_dot` |
//! | z = (x, y, θ), ż | object pose / velocity | `GraspKinematics::z`, `::z_dot` |
//! | z_d, ż_d, z̈_d | planned path | [`trajectory::Reference`] `z`, `z_dot`, `z_ddot` |
//! | H_i, C_i, G_i | arm mass matrix, Coriolis matrix, gravity | [`arm::Arm::mass_matrix`], `coriolis_matrix`, `gravity_torque` |
//! | J_i, J̇_i | tip Jacobian (3×3) | [`arm::Arm::jacobian`], `jacobian_dot` |
//! | H_z, g_z | object mass matrix, gravity wrench | [`object::Object::mass_matrix`], `gravity_wrench` |
//! | r_i, Y_i, α_i, L | contact offset, its n-component, tip angle, width | [`grasp::Grasp`] |
//! | G_i, Ġ_i | twist map of contact i | [`grasp::Grasp::contact_map`], `contact_map_dot` |
//! | sin θ, cos θ | the object angle's sine and cosine, computed once per state | `GraspKinematics::theta_sin_cos`, [`linalg::SinCos`] |
//! | A_i, Ȧ_i (A = [A_1; A_2]) | `q̇_i = A_i ż` | `GraspKinematics::a`, `::a_dot` |
//! | E, E⁺ | grasp matrix (3×4), pseudo-inverse | [`grasp::Grasp::grasp_matrix`], `grasp_matrix_pinv` |
//! | J_Bᵀ | contact-force Jacobian (6×4) | [`grasp::Grasp::force_jacobian_t`] |
//! | F = (f1, λ1, f2, λ2), n_i | contact forces (and moments) | [`plant::ContactWrench`] `f`, `lambda`, `n` |
//! | e, ė, s = ė + Λe | tracking errors | [`control::TrackingError`] `e`, `e_dot`, `s` |
//! | ξ = A s | joint-space error | [`control::joint_error`] |
//! | f0 | nominal part of eq. (14) | [`control::nominal::nominal_torque`] |
//! | K_s, Λ, γ, Γ₀ | gains | [`control::Gains`] `ks`, `lambda`, `gamma`, `gamma0` |
//! | h(x), Ŵ, Γ, c_j, b | RBF network | [`control::rbf::RbfNetwork`], `w_hat` |
//! | ż_r, z̈_r, s₀ | reference velocity, residual | in [`control::adaptive`] `z_dot_r`, `z_ddot_r`, `s0` |
//! | σ̂₀ = (M̂, Ĵ), Y₀ | object estimate, regressor | `sigma_hat`, [`control::object_model::regressor`] |
//! | F_z^d, F^d | desired resultant / contact forces | `ControlOutputs::fz_d`, `::f_d` |
//! | τ | joint torques (6) | `ControlOutputs::tau` |
//!
//! Units are SI throughout: m, kg, s, rad, N, N m.

pub mod actuators;
pub mod arm;
pub mod closed_loop;
pub mod control;
pub mod error;
pub mod experiment;
pub mod grasp;
pub mod limits;
pub mod linalg;
pub mod mjcf;
pub mod model;
pub mod object;
pub mod plant;
pub mod random;
pub mod reachability;
pub mod record;
pub mod sampled_loop;
pub mod sampled_stability;
pub mod scenario;
pub mod sensors;
pub mod sim;
pub mod trajectory;

pub use closed_loop::ClosedLoop;
pub use control::{ControlOutputs, Controller};
pub use error::{ParamError, PoseError, SimError};
pub use experiment::{BuildError, Experiment};
pub use model::GraspKinematics;
pub use record::{Recorder, Sample, Summary};
pub use scenario::Scenario;
pub use sim::{simulate, Observer, System};
pub use trajectory::Reference;

/// The linear algebra of the interfaces (nalgebra), so a controller author
/// needs no dependency of their own: `Vector3` for poses z = (x, y, θ),
/// `Vector6` for joint torques τ, `Matrix3` for Jacobians J_i.
pub use nalgebra;
pub use nalgebra::{Matrix3, Matrix3x4, Matrix4x3, Matrix6, Matrix6x4, Vector2, Vector3, Vector4, Vector6};
