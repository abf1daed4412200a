//! One run: validate a scenario (build it, check its planned path), then
//! simulate it into a folder with [`dualarm_io::run_folder`] (rows streamed to
//! disk, the folder built aside and renamed into place when whole).

use std::path::Path;

use dualarm::{Experiment, Scenario};
use dualarm_io::run_folder::PendingRun;
pub use dualarm_io::run_folder::{table, RunOutcome};

use crate::output::OutputError;
use dualarm_io::scenario::ConfigError;

/// Poses checked along the planned path before a run (and by `dualarm check`).
pub const PATH_INTERVALS: usize = 4000;

/// Builds the scenario and checks its planned path: every configuration
/// error is found here, before anything is written.
pub fn prepare(scenario: &Scenario) -> Result<(Experiment, dualarm::reachability::PathCheck), ConfigError> {
    let ex = scenario.build().map_err(|e| ConfigError::Invalid(e.to_string()))?;
    let check = dualarm::reachability::check_experiment(&ex, PATH_INTERVALS)
        .map_err(|e| ConfigError::Invalid(format!("the planned path (trajectory.*) cannot be followed with the grasp: {e}")))?;
    Ok((ex, check))
}

/// Runs a prepared experiment into the folder `dir`, not yet in place
/// (refused when `dir` is in use, unless `replace`).
pub fn run_pending(ex: Experiment, dir: &Path, replace: bool) -> Result<PendingRun, OutputError> {
    dualarm_io::run_folder::run_experiment(ex, dir, replace)
}

/// Runs a prepared experiment into `dir` and puts the folder in place.
pub fn run_into(ex: Experiment, dir: &Path, replace: bool) -> Result<RunOutcome, OutputError> {
    run_pending(ex, dir, replace)?.commit()
}
