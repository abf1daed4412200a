//! A scenario: every parameter of one experiment, as plain serde data. The
//! defaults are the reference scenario of docs/model.md#the-reference-scenario, so a partial
//! scenario takes the reference value for whatever it leaves out.
//! [`Scenario::build`] validates it (errors name the field, the value and what
//! was expected) and assembles the model, plant and controller. No I/O here:
//! reading and writing files is the command line's job.

use serde::{Deserialize, Serialize};

use crate::actuators::ActuatorSpec;
use crate::arm::Link;
use crate::control::discretization::Discretization;
use crate::control::nominal::Variant;
use crate::control::object_law::{IdentificationSpec, ObjectLaw};
use crate::control::squeeze::Squeeze;
use crate::control::update_law::AdaptationSpec;
use crate::model::Elbow;
use crate::plant::pad_law::PadLaw;
use crate::sensors::SensorSpec;

/// One experiment, fully described.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// A short name, used for output folders ("paper").
    pub name: String,
    /// g, m/s², along −Y (9.8).
    pub gravity: f64,
    /// The two arms.
    pub arms: ArmsSpec,
    /// The held object.
    pub object: ObjectSpec,
    /// Where the tips hold the object.
    pub grasp: GraspSpec,
    /// The planned path.
    pub trajectory: TrajectorySpec,
    /// The controller's model error.
    pub model: ModelSpec,
    /// Which plant.
    pub plant: PlantSpec,
    /// Which controller, and its gains.
    pub controller: ControllerSpec,
    /// Integration.
    pub sim: SimSpec,
    /// What the controller measures (`[sensors]`); absent: the exact state.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensors: Option<SensorSpec>,
    /// The drives (`[actuators]`); absent: τ applied as commanded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub actuators: Option<ActuatorSpec>,
}

/// Arm 1 (left) and arm 2 (right).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmsSpec {
    /// Arm 1, on the object's left face.
    pub left: ArmSpec,
    /// Arm 2, on the object's right face.
    pub right: ArmSpec,
}

/// One planar arm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// Position of joint 1, m.
    pub base: [f64; 2],
    /// Inverse-kinematics branch: the sign of q_2 ("negative" for arm 1, "positive" for arm 2).
    pub elbow: Elbow,
    /// Links from base to tip (3 for the rigid grasp).
    pub links: Vec<Link>,
}

/// The object (a rectangle).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// M, kg (1.0).
    pub mass: f64,
    /// L, the face-to-face width between the contacts, m (0.5).
    pub width: f64,
    /// h, m (0.5).
    pub height: f64,
    /// J about the centre, kg m²; omitted: the rectangle's M (L² + h²) / 12.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
}

/// The grasp.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspSpec {
    /// Y_1, Y_2: contact offsets along the object's n axis, m (0, 0).
    pub offsets: [f64; 2],
    /// α_1, α_2: tip angle relative to the object, rad (0, π).
    pub tip_angles: [f64; 2],
}

/// The rest-to-rest quintic path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectorySpec {
    /// z0 = (x, y, θ), m and rad ((0.54, 1.4, 0)).
    pub start: [f64; 3],
    /// zf, m and rad ((1.2, 1.9, π/9)).
    pub end: [f64; 3],
    /// T, s (2.05902); the pose is held after T.
    pub duration: f64,
    /// An identification motion about `start` before the quintic
    /// ([`crate::trajectory::Excitation`]); absent: none (the quintic starts at t = 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub excitation: Option<ExcitationSpec>,
}

/// `[trajectory.excitation]`: on each axis `a_i sin²(π t/T_e) sin(2π n_i t/T_e)`
/// for `0 ≤ t ≤ T_e`, then the quintic (which then ends at T_e + T: lengthen
/// `sim.duration` to match). Any key given turns it on; the others take
/// their defaults.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExcitationSpec {
    /// T_e, s (1).
    pub duration: f64,
    /// a_i: amplitude per axis (x m, y m, θ rad) ((0.01, 0.01, 0.2)).
    pub amplitude: [f64; 3],
    /// n_i ≥ 1: whole cycles per axis over T_e ((1, 2, 2)).
    pub cycles: [u32; 3],
}

impl Default for ExcitationSpec {
    fn default() -> Self {
        Self { duration: 1.0, amplitude: [0.01, 0.01, 0.2], cycles: [1, 2, 2] }
    }
}

/// The controller's model error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// The controller's masses and inertias are the plant's divided by (1 + deviation); > −1 (0.3).
    pub deviation: f64,
    /// The controller's nominal object, where given (overrides the deviation for that body).
    #[serde(default, skip_serializing_if = "NominalObject::is_empty")]
    pub object: NominalObject,
    /// The controller's nominal links, where given (overrides the deviation for those links).
    #[serde(default, skip_serializing_if = "NominalArms::is_empty")]
    pub arms: NominalArms,
}

/// The controller's belief about the object (`model.object`): each value left
/// out is the plant's divided by (1 + `model.deviation`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NominalObject {
    /// M̂(0), the nominal mass, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Ĵ(0), the nominal inertia about the centre, kg m².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
}

impl NominalObject {
    /// True when nothing is given.
    pub fn is_empty(&self) -> bool {
        self.mass.is_none() && self.inertia.is_none()
    }
}

/// The controller's belief about the links of both arms (`model.arms`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NominalArms {
    /// Arm 1.
    #[serde(default, skip_serializing_if = "NominalArm::is_empty")]
    pub left: NominalArm,
    /// Arm 2.
    #[serde(default, skip_serializing_if = "NominalArm::is_empty")]
    pub right: NominalArm,
}

impl NominalArms {
    /// True when nothing is given.
    pub fn is_empty(&self) -> bool {
        self.left.is_empty() && self.right.is_empty()
    }
}

/// The controller's nominal link masses and inertias of one arm, base to tip.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NominalArm {
    /// Nominal link masses m̂_k, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub masses: Option<[f64; 3]>,
    /// Nominal link inertias Î_k about their centres of mass, kg m².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertias: Option<[f64; 3]>,
}

impl NominalArm {
    /// True when nothing is given.
    pub fn is_empty(&self) -> bool {
        self.masses.is_none() && self.inertias.is_none()
    }
}

/// Which plant the controller drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlantKind {
    /// Tips welded to the object (docs/model.md#the-rigid-grasp-plant).
    Rigid,
    /// Arms and object as separate bodies held by two finger pads with
    /// compliant contact and Coulomb friction (`plant.friction`; docs/model.md#the-finger-pad-plant).
    Friction,
}

/// The plant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSpec {
    /// "rigid" or "friction".
    pub kind: PlantKind,
    /// A pose where σ_min(J_i) falls below this ends the run, m (1e-3).
    pub sigma_min: f64,
    /// The finger pads' contact law, used by `kind = "friction"` (per contact
    /// point: two per pad). Defaults: a stiff rubber pad, see [`PadLaw`].
    #[serde(default)]
    pub friction: PadLaw,
}

/// Which controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Eq. (19): f0 + Ŵᵀh + J_Bᵀ F^d + K_s ξ.
    Paper,
    /// Eq. (19) without the network.
    PaperNoNn,
    /// Eq. (14): f0 + K_s ξ.
    Eq14,
    /// Computed torque with the exact model.
    ComputedTorque,
    /// τ = 0.
    Passive,
}

impl ControllerKind {
    /// Every kind, as written in a scenario.
    pub const ALL: [&'static str; 5] = ["paper", "paper-no-nn", "eq14", "computed-torque", "passive"];
}

/// The controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSpec {
    /// One of paper, paper-no-nn, eq14, computed-torque, passive.
    pub kind: ControllerKind,
    /// f0's model: "paper" (eq. 8 as printed) or "split" (arms only).
    pub variant: Variant,
    /// Gains.
    pub gains: GainsSpec,
    /// The RBF network.
    pub rbf: RbfSpec,
    /// Internal force added to the desired contact forces, `F^d = E⁺F_z^d + N f_int`:
    /// "off" (the paper), a number (constant f_int, N, along the unit null-space
    /// vector N of E), "auto-forces" (the smallest f_int ≥ 0 that keeps both desired
    /// forces inside their friction cones with `friction_margin`), or "auto"
    /// (the same for the contact wrenches the controller's own model predicts,
    /// moments within the pads' capacity w f_i included). Only the
    /// controllers with an object model (paper, paper-no-nn) have F^d. ("off")
    #[serde(default)]
    pub squeeze: Squeeze,
    /// m in [0, 1): the automatic squeezes keep `|λ_i| ≤ (1 − m) μ f_i` (and, for
    /// "auto", `|μ_i| ≤ (1 − m) w f_i`), μ and w the pads' `plant.friction.friction`
    /// and `half_width`; dimensionless (0.2).
    #[serde(default = "default_friction_margin")]
    pub friction_margin: f64,
    /// Control rate, Hz: a sampled-data controller (zero-order hold on τ,
    /// forward-Euler controller states, reference sampled at t_k; docs/model.md,
    /// *Sampled control and sensors*). Absent: the continuous-time controller,
    /// evaluated at every RK4 stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate: Option<f64>,
    /// Modifications of the update laws (σ-, e-modification, projection, dead
    /// zone, freezing); absent: the paper's laws.
    #[serde(default, skip_serializing_if = "AdaptationSpec::is_paper")]
    pub adaptation: AdaptationSpec,
    /// f_min, N: the least normal force the "optimal" squeeze keeps on each pad
    /// (absent: [`DEFAULT_MIN_NORMAL_FORCE`]); used by "optimal" only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_normal_force: Option<f64>,
    /// How the object model σ̂₀ learns: "paper" (eq. 17, from the tracking
    /// error), "composite", "memory" or "drem" (from the filtered regression of
    /// the joint torques; docs/model.md#the-object-laws-payload-identification).
    /// Only the controllers with an object model (paper, paper-no-nn). ("paper")
    #[serde(default, skip_serializing_if = "ObjectLaw::is_paper")]
    pub object_law: ObjectLaw,
    /// The learning laws' settings (`[controller.identification]`); absent: their defaults.
    #[serde(default, skip_serializing_if = "IdentificationSpec::is_empty")]
    pub identification: IdentificationSpec,
    /// With `controller.rate`: "euler" (the law at t_k, held, forward-Euler
    /// states) or "implicit" (the law at the errors predicted for t_k + T;
    /// docs/digital-control.md). ("euler")
    #[serde(default, skip_serializing_if = "Discretization::is_euler")]
    pub discretization: Discretization,
    /// f_max, N: the largest normal force the "optimal" squeeze asks of each pad
    /// (absent: no bound); used by "optimal" only. Beyond it the law takes the
    /// least-violating wrench and flags the step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_normal_force: Option<f64>,
}

/// `controller.min_normal_force` when absent, N: the pads' default preload.
pub const DEFAULT_MIN_NORMAL_FORCE: f64 = 10.0;

/// The reference `controller.friction_margin`.
pub const DEFAULT_FRICTION_MARGIN: f64 = 0.2;

fn default_friction_margin() -> f64 {
    DEFAULT_FRICTION_MARGIN
}

/// Diagonal gains.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GainsSpec {
    /// K_s (15 × 6).
    pub ks: [f64; 6],
    /// Λ, 1/s (350 × 3).
    pub lambda: [f64; 3],
    /// γ, 1/s ((0.3, 5, 0.5)).
    pub gamma: [f64; 3],
    /// Γ₀ ((10, 10)).
    pub gamma0: [f64; 2],
}

/// The RBF network of eqs. (20)–(22).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RbfSpec {
    /// m, hidden nodes (50).
    pub nodes: usize,
    /// First centre along the diagonal (−2).
    pub centre_min: f64,
    /// Last centre along the diagonal (2).
    pub centre_max: f64,
    /// b, the Gaussian width (10).
    pub width: f64,
    /// Γ, the learning rate (2).
    pub rate: f64,
    /// Every entry of Ŵ(0) (6).
    pub w0: f64,
}

/// Integration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSpec {
    /// Fixed RK4 step, s; absent: chosen by [`crate::sim::step::choose_step`]
    /// (1e-3 on the rigid grasp, from the stability bound on the pads).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt: Option<f64>,
    /// Simulated time, s (3).
    pub duration: f64,
    /// The plant starts at z_d(0) + this offset, at rest, m and rad ((0, 0, 0)).
    pub initial_offset: [f64; 3],
    /// Record every k-th step (and always the last sample, at t = duration);
    /// omitted: every step. The summary's figures cover every step whatever k.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub record_every: Option<u64>,
    /// The integrator: "rk4" (classical Runge–Kutta, explicit), "ros2" (linearly
    /// implicit in the pad plant's contact forces, second order) or "rosw"
    /// (the Rosenbrock-W method ROS34PW2, third order, the contact forces in
    /// its implicit part, sub-steps chosen by its error estimate inside each
    /// step). ("rk4")
    #[serde(default, skip_serializing_if = "crate::sim::Integrator::is_rk4")]
    pub integrator: crate::sim::Integrator,
    /// Seed of every noise stream (sensors); absent: 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl Default for Scenario {
    fn default() -> Self {
        let links = || vec![Link::uniform_rod(1.0, 1.5), Link::uniform_rod(0.8, 1.2), Link::uniform_rod(0.6, 1.0)];
        Self {
            name: "paper".into(),
            gravity: 9.8,
            arms: ArmsSpec {
                left: ArmSpec { base: [0.0, 0.8], elbow: Elbow::Negative, links: links() },
                right: ArmSpec { base: [1.08, 0.8], elbow: Elbow::Positive, links: links() },
            },
            object: ObjectSpec { mass: 1.0, width: 0.5, height: 0.5, inertia: None },
            grasp: GraspSpec { offsets: [0.0, 0.0], tip_angles: [0.0, std::f64::consts::PI] },
            trajectory: TrajectorySpec { start: [0.54, 1.4, 0.0], end: [1.2, 1.9, std::f64::consts::PI / 9.0], duration: 2.05902, excitation: None },
            model: ModelSpec { deviation: 0.3, object: NominalObject::default(), arms: NominalArms::default() },
            plant: PlantSpec { kind: PlantKind::Rigid, sigma_min: crate::plant::rigid::DEFAULT_SIGMA_THRESHOLD, friction: PadLaw::default() },
            controller: ControllerSpec {
                kind: ControllerKind::Paper,
                variant: Variant::Paper,
                gains: GainsSpec { ks: [15.0; 6], lambda: [350.0; 3], gamma: [0.3, 5.0, 0.5], gamma0: [10.0, 10.0] },
                rbf: RbfSpec { nodes: 50, centre_min: -2.0, centre_max: 2.0, width: 10.0, rate: 2.0, w0: 6.0 },
                squeeze: Squeeze::Off,
                friction_margin: DEFAULT_FRICTION_MARGIN,
                rate: None,
                adaptation: AdaptationSpec::default(),
                min_normal_force: None,
                max_normal_force: None,
                object_law: ObjectLaw::Paper,
                identification: IdentificationSpec::default(),
                discretization: Discretization::Euler,
            },
            sim: SimSpec { dt: None, duration: 3.0, initial_offset: [0.0; 3], record_every: None, integrator: crate::sim::Integrator::Rk4, seed: None },
            sensors: None,
            actuators: None,
        }
    }
}
