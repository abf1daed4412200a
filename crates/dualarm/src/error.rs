//! Errors: invalid parameters (caught once, where they enter) and numerical
//! failures during a run (an unreachable pose, a singular arm).

use thiserror::Error;

/// A parameter that failed validation. `field` is the dotted path a user
/// would write in a scenario file (for example `arms.left.links[1].mass`).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{field} = {value}: expected {expected}")]
pub struct ParamError {
    /// Dotted path of the offending field.
    pub field: String,
    /// The value given, as text.
    pub value: String,
    /// What was expected, in words ("a positive number of kg").
    pub expected: String,
}

impl ParamError {
    /// Builds an error for `field` holding `value`, which should have been `expected`.
    pub fn new(field: impl Into<String>, value: impl ToString, expected: impl Into<String>) -> Self {
        Self { field: field.into(), value: value.to_string(), expected: expected.into() }
    }

    /// The same error with `prefix.` put in front of the field path.
    pub fn within(mut self, prefix: &str) -> Self {
        self.field = format!("{prefix}.{}", self.field);
        self
    }
}

/// " (unit)" or nothing for a dimensionless quantity.
fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" ({unit})")
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn positive(field: &str, value: f64, unit: &str) -> Result<f64, ParamError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::new(field, value, format!("a finite positive number{}", unit_suffix(unit))))
    }
}

/// Checks that `value` is finite and not negative.
pub fn non_negative(field: &str, value: f64, unit: &str) -> Result<f64, ParamError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParamError::new(field, value, format!("a finite number >= 0{}", unit_suffix(unit))))
    }
}

/// Checks that `value` is finite.
pub fn finite(field: &str, value: f64, unit: &str) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::new(field, value, format!("a finite number{}", unit_suffix(unit))))
    }
}

/// Which arm an error concerns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArmId {
    /// Arm 1, on the object's left face.
    Left,
    /// Arm 2, on the object's right face.
    Right,
}

impl ArmId {
    /// 0 for the left arm, 1 for the right.
    pub fn index(self) -> usize {
        match self {
            ArmId::Left => 0,
            ArmId::Right => 1,
        }
    }
    /// The arm of index 0 or 1.
    pub fn from_index(i: usize) -> Self {
        if i == 0 {
            ArmId::Left
        } else {
            ArmId::Right
        }
    }
}

impl std::fmt::Display for ArmId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArmId::Left => write!(f, "arm 1 (left)"),
            ArmId::Right => write!(f, "arm 2 (right)"),
        }
    }
}

/// A failure of the model at one configuration (no time attached yet).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PoseError {
    /// The grasp point asks the arm's wrist to be farther from (or nearer to)
    /// the base than its first two links can reach.
    #[error("{arm} cannot reach the grasp: wrist at distance {distance:.6} m from the base, reachable [{min:.6}, {max:.6}] m")]
    OutOfReach { arm: ArmId, distance: f64, min: f64, max: f64 },
    /// The arm's tip Jacobian is nearly singular.
    #[error("{arm} is near a singularity: sigma_min(J) = {sigma_min:.3e} < {threshold:.3e}")]
    Singular { arm: ArmId, sigma_min: f64, threshold: f64 },
    /// A state or input is not finite.
    #[error("non-finite value in {what}")]
    NonFinite { what: &'static str },
    /// A state vector whose length is not the system's (an initial state made
    /// for another controller or plant).
    #[error("the state has {got} entries, the system {expected}: build the initial state from the system that runs (ClosedLoop::initial_state)")]
    StateLength { expected: usize, got: usize },
    /// The run was stopped from outside ([`crate::sim::Observer::stop`]: Ctrl-C, a budget).
    #[error("interrupted")]
    Interrupted,
}

/// A run stopped by a numerical failure: when and why.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("at t = {t:.6} s: {cause}")]
pub struct SimError {
    /// Simulated time of the failure, s.
    pub t: f64,
    /// What went wrong.
    pub cause: PoseError,
}
