//! Before anything runs: a scenario built (every range checked) and its
//! planned path checked pose by pose with the grasp. Every front end and every
//! row of a sweep refuse the same things, here.

use dualarm::reachability::PathCheck;
use dualarm::{Experiment, Scenario};
use dualarm_io::ConfigError;

/// Poses checked along the planned path before a run (and by `dualarm check`).
pub const PATH_INTERVALS: usize = 4000;

/// A scenario ready to run, and what the check of its path found.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The experiment.
    pub experiment: Experiment,
    /// The planned path: every pose reachable, the smallest σ_min(J_i) and where.
    pub path: PathCheck,
}

/// Builds `scenario` and checks its planned path: every configuration error
/// is found here, before anything is simulated or written.
pub fn prepare(scenario: &Scenario) -> Result<Prepared, ConfigError> {
    let experiment = scenario.build().map_err(|e| ConfigError::Invalid(e.to_string()))?;
    let path = dualarm::reachability::check_experiment(&experiment, PATH_INTERVALS)
        .map_err(|e| ConfigError::Invalid(format!("the planned path (trajectory.*) cannot be followed with the grasp: {e}")))?;
    Ok(Prepared { experiment, path })
}
