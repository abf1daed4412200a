//! The immutable, validated model of a serial arm: its joints from base to
//! tip, the rigid body each one moves, and named frames (docs/spatial.md).
//!
//! Joint `i` (0-based) sits in the frame of body `i − 1` (the base for
//! `i = 0`) at the constant placement [`Joint::placement`], then turns or
//! slides about [`Joint::axis`] by `q[i]`; body `i` rides on it. Bodies fixed
//! to it (a URDF fixed joint) are merged into it, their frames kept, as
//! Pinocchio does. `nq = nv = n`: a continuous joint's `q` is its angle
//! (Pinocchio stores `(cos θ, sin θ)`).

use nalgebra::Vector3;

use crate::inertia::Inertia;
use crate::se3::Se3;

/// What a joint does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Turns about its axis within position limits; `q` in rad.
    Revolute,
    /// Turns about its axis without position limits; `q` in rad.
    Continuous,
    /// Slides along its axis; `q` in m.
    Prismatic,
}

impl JointKind {
    /// The URDF name of the type.
    pub fn urdf_name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
        }
    }
    /// Whether it turns (revolute or continuous).
    pub fn is_rotational(self) -> bool {
        !matches!(self, JointKind::Prismatic)
    }
}

/// A joint's axis in its own frame: along a coordinate axis (the common case
/// in URDFs, computed with fewer operations) or any unit vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum AxisKind {
    /// `sign · e_k`, `k` in 0..3.
    Aligned(usize, f64),
    /// Any other unit vector.
    Unaligned,
}

/// Limits of a joint as URDF's `<limit>` gives them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Lowest position, rad or m (−∞ for a continuous joint).
    pub lower: f64,
    /// Highest position, rad or m (+∞ for a continuous joint).
    pub upper: f64,
    /// Largest speed, rad/s or m/s.
    pub velocity: f64,
    /// Largest torque or force, N m or N.
    pub effort: f64,
}

impl Limits {
    /// No limits at all.
    pub fn none() -> Self {
        Self { lower: f64::NEG_INFINITY, upper: f64::INFINITY, velocity: f64::INFINITY, effort: f64::INFINITY }
    }
}

/// One moving joint and the body it carries.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's name (URDF `<joint name>`).
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Placement of the joint's frame in the frame of the previous body (the
    /// base for the first joint) at `q = 0`.
    pub placement: Se3,
    /// Unit axis in the joint's frame.
    pub axis: Vector3<f64>,
    /// Position, speed and effort limits.
    pub limits: Limits,
    /// The name of the body it moves (URDF child link).
    pub body_name: String,
    /// Inertia of the body it moves, in the joint's frame, fixed bodies merged.
    pub inertia: Inertia,
    pub(crate) axis_kind: AxisKind,
}

/// A named frame fixed to the base or to a body.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Its name (URDF link name).
    pub name: String,
    /// The joint whose body carries it; `None` for the base.
    pub parent: Option<usize>,
    /// Its placement in the frame of that joint (or of the base).
    pub placement: Se3,
}

/// A joint as given to [`Model::new`] (before validation).
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// The joint's name.
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Placement of its frame in the previous body's frame at `q = 0`.
    pub placement: Se3,
    /// Axis (any non-zero vector; normalised).
    pub axis: Vector3<f64>,
    /// Limits (for a continuous joint, lower and upper are ignored).
    pub limits: Limits,
    /// Name of the body it moves; a frame of that name is added at the joint's frame.
    pub body_name: String,
    /// Inertia of that body in the joint's frame (mass > 0).
    pub inertia: Inertia,
}

/// A parameter of [`Model::new`] out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {value}: expected {expected}")]
pub struct ModelError {
    /// Which parameter (e.g. `joints[2].inertia.mass`).
    pub field: String,
    /// Its value.
    pub value: String,
    /// What it should be.
    pub expected: String,
}

impl ModelError {
    fn new(field: impl Into<String>, value: impl std::fmt::Display, expected: impl Into<String>) -> Self {
        Self { field: field.into(), value: value.to_string(), expected: expected.into() }
    }
}

/// The model: base, joints base to tip, frames, gravity. Immutable once built.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    name: String,
    base_name: String,
    base_placement: Se3,
    gravity: Vector3<f64>,
    joints: Vec<Joint>,
    frames: Vec<Frame>,
    tip: usize,
}

fn finite_vec(field: &str, v: &Vector3<f64>) -> Result<(), ModelError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(ModelError::new(field, format!("[{}, {}, {}]", v.x, v.y, v.z), "finite numbers"))
    }
}

fn finite_se3(field: &str, m: &Se3) -> Result<(), ModelError> {
    finite_vec(&format!("{field}.translation"), &m.translation)?;
    if !m.rotation.iter().all(|x| x.is_finite()) {
        return Err(ModelError::new(format!("{field}.rotation"), format!("{:?}", m.rotation.as_slice()), "finite numbers"));
    }
    let err = (m.rotation.transpose() * m.rotation - nalgebra::Matrix3::identity()).abs().max();
    if err > 1e-9 || m.rotation.determinant() < 0.0 {
        return Err(ModelError::new(format!("{field}.rotation"), format!("{:?}", m.rotation.as_slice()), "a rotation matrix (RᵀR = 1, det R = 1)"));
    }
    Ok(())
}

fn check_inertia(field: &str, i: &Inertia, moving: bool) -> Result<(), ModelError> {
    if !i.mass.is_finite() || i.mass < 0.0 || (moving && i.mass <= 0.0) {
        let expected = if moving { "a positive mass, kg (a moving body)" } else { "a mass >= 0, kg" };
        return Err(ModelError::new(format!("{field}.mass"), i.mass, expected));
    }
    finite_vec(&format!("{field}.first_moment"), &i.first_moment)?;
    if !i.rotational.iter().all(|x| x.is_finite()) {
        return Err(ModelError::new(format!("{field}.rotational"), format!("{:?}", i.rotational.as_slice()), "finite numbers"));
    }
    Ok(())
}

impl Model {
    /// Validates and builds a model.
    ///
    /// * `name`: the robot's name; `base_name`: the base frame's name.
    /// * `base_placement`: the base frame in the world frame (gravity's frame).
    /// * `gravity`: gravitational acceleration in the world frame, m/s²
    ///   (URDFs: `(0, 0, −9.81)`).
    /// * `joints`: base to tip; each adds a frame named after its body.
    /// * `frames`: further frames (fixed links); parents index `joints`.
    pub fn new(
        name: &str,
        base_name: &str,
        base_placement: Se3,
        gravity: Vector3<f64>,
        joints: Vec<JointSpec>,
        frames: Vec<Frame>,
    ) -> Result<Model, ModelError> {
        finite_se3("base_placement", &base_placement)?;
        finite_vec("gravity", &gravity)?;
        let mut out = Vec::with_capacity(joints.len());
        let mut all_frames = vec![Frame { name: base_name.to_string(), parent: None, placement: Se3::identity() }];
        for (i, j) in joints.into_iter().enumerate() {
            let field = format!("joints[{i}] ({})", j.name);
            finite_se3(&format!("{field}.placement"), &j.placement)?;
            finite_vec(&format!("{field}.axis"), &j.axis)?;
            let norm = j.axis.norm();
            if norm < 1e-12 {
                return Err(ModelError::new(format!("{field}.axis"), format!("[{}, {}, {}]", j.axis.x, j.axis.y, j.axis.z), "a non-zero vector"));
            }
            let axis = j.axis / norm;
            let mut limits = j.limits;
            if j.kind == JointKind::Continuous {
                limits.lower = f64::NEG_INFINITY;
                limits.upper = f64::INFINITY;
            } else if limits.lower.is_nan() || limits.upper.is_nan() || limits.lower > limits.upper {
                return Err(ModelError::new(format!("{field}.limits"), format!("[{}, {}]", limits.lower, limits.upper), "lower <= upper"));
            }
            if limits.velocity.is_nan() || limits.velocity < 0.0 || limits.effort.is_nan() || limits.effort < 0.0 {
                return Err(ModelError::new(
                    format!("{field}.limits"),
                    format!("velocity {}, effort {}", limits.velocity, limits.effort),
                    "velocity >= 0 and effort >= 0",
                ));
            }
            check_inertia(&format!("{field}.inertia"), &j.inertia, true)?;
            let axis_kind = aligned(&axis);
            all_frames.push(Frame { name: j.body_name.clone(), parent: Some(i), placement: Se3::identity() });
            out.push(Joint { name: j.name, kind: j.kind, placement: j.placement, axis, limits, body_name: j.body_name, inertia: j.inertia, axis_kind });
        }
        for (k, f) in frames.into_iter().enumerate() {
            if let Some(p) = f.parent {
                if p >= out.len() {
                    return Err(ModelError::new(format!("frames[{k}] ({}).parent", f.name), p, format!("a joint index below {}", out.len())));
                }
            }
            finite_se3(&format!("frames[{k}] ({}).placement", f.name), &f.placement)?;
            all_frames.push(f);
        }
        for (k, f) in all_frames.iter().enumerate() {
            if all_frames[..k].iter().any(|g| g.name == f.name) {
                return Err(ModelError::new("frames", &f.name, "unique frame names"));
            }
        }
        for (k, j) in out.iter().enumerate() {
            if out[..k].iter().any(|o| o.name == j.name) {
                return Err(ModelError::new("joints", &j.name, "unique joint names"));
            }
        }
        let tip = out.len();
        Ok(Model { name: name.to_string(), base_name: base_name.to_string(), base_placement, gravity, joints: out, frames: all_frames, tip })
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The base frame's name.
    pub fn base_name(&self) -> &str {
        &self.base_name
    }
    /// The base frame in the world frame.
    pub fn base_placement(&self) -> &Se3 {
        &self.base_placement
    }
    /// Gravitational acceleration in the world frame, m/s².
    pub fn gravity(&self) -> &Vector3<f64> {
        &self.gravity
    }
    /// Number of joints `n = nq = nv`.
    pub fn nv(&self) -> usize {
        self.joints.len()
    }
    /// The joints, base to tip.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// All frames: the base first, then each joint's body, then the rest.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }
    /// The index of the frame called `name`.
    pub fn frame_id(&self, name: &str) -> Option<usize> {
        self.frames.iter().position(|f| f.name == name)
    }
    /// The tip frame: the one the URDF chain was cut at, else the last body's.
    pub fn tip_frame(&self) -> usize {
        self.tip
    }
    /// The same model with frame `frame` as its tip.
    pub fn with_tip_frame(&self, frame: usize) -> Result<Model, ModelError> {
        if frame >= self.frames.len() {
            return Err(ModelError::new("tip", frame, format!("a frame index below {}", self.frames.len())));
        }
        Ok(Model { tip: frame, ..self.clone() })
    }
    /// Total mass of the moving bodies, kg.
    pub fn total_mass(&self) -> f64 {
        self.joints.iter().map(|j| j.inertia.mass).sum()
    }
    /// The same model with another base placement (a second arm mounted elsewhere).
    pub fn with_base_placement(&self, base_placement: Se3) -> Result<Model, ModelError> {
        finite_se3("base_placement", &base_placement)?;
        Ok(Model { base_placement, ..self.clone() })
    }
    /// The same model with other gravity (world frame, m/s²).
    pub fn with_gravity(&self, gravity: Vector3<f64>) -> Result<Model, ModelError> {
        finite_vec("gravity", &gravity)?;
        Ok(Model { gravity, ..self.clone() })
    }
}

/// `Aligned(k, ±1)` when `axis` is `±e_k` to rounding, else `Unaligned`.
fn aligned(axis: &Vector3<f64>) -> AxisKind {
    for k in 0..3 {
        let others = (0..3).filter(|&j| j != k).all(|j| axis[j] == 0.0);
        if others && axis[k].abs() == 1.0 {
            return AxisKind::Aligned(k, axis[k]);
        }
    }
    AxisKind::Unaligned
}
