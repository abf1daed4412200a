//! `dualarm sweep DIR --rerun ID --out RUN`: one run of a finished (or
//! running) sweep alone, with its exact scenario — the sweep's scenario file,
//! its --set arguments, then run ID's grid values and random draws, as in
//! results.csv — written as a standard run folder with its report.

use std::path::Path;

use super::journal::{read_manifest, MANIFEST};
use super::plan::{Plan, Random};
use crate::commands::compare::Vary;
use crate::error::{CliError, EXIT_RUN_FAILED};
use dualarm_io::scenario::ConfigError;

fn invalid(msg: String) -> CliError {
    CliError::Config(ConfigError::Invalid(msg))
}

/// The scenario of run `id` of the sweep in `dir`.
pub fn scenario_of(dir: &Path, id: usize) -> Result<dualarm::Scenario, CliError> {
    let m = read_manifest(dir).map_err(invalid)?.ok_or_else(|| invalid(format!("{} is not a sweep folder (no {MANIFEST})", dir.display())))?;
    if id >= m.runs {
        return Err(invalid(format!("--rerun {id}: the sweep in {} has runs 0 to {}", dir.display(), m.runs.saturating_sub(1))));
    }
    let grid = m.grid.iter().map(|g| Vary::parse(g)).collect::<Result<Vec<_>, _>>()?;
    let random = m.random.iter().map(|r| Random::parse(r)).collect::<Result<Vec<_>, _>>()?;
    let plan = Plan::new(grid, random, m.samples, m.seed)?;
    let mut sets = m.sets.clone();
    sets.extend(plan.settings(id).into_iter().map(|(k, v)| format!("{k}={v}")));
    let (text, origin) = match &m.scenario_path {
        None => (dualarm_io::scenario::PAPER_TOML.to_string(), "built-in scenarios/paper.toml".to_string()),
        Some(p) => (m.scenario_text.clone(), p.clone()),
    };
    let stem = m.scenario_path.as_deref().and_then(|p| Path::new(p).file_stem()).map(|s| s.to_string_lossy().into_owned());
    Ok(dualarm_io::scenario::resolve(&text, &origin, stem.as_deref(), &sets)?)
}

/// Re-runs run `id` into `out` (a run folder, with figures unless `no_plots`).
pub fn execute(dir: &Path, id: usize, out: &Path, no_plots: bool) -> Result<u8, CliError> {
    let scenario = scenario_of(dir, id)?;
    crate::output::outln!("sweep {}: run {id} alone, scenario `{}`", dir.display(), scenario.name)?;
    let (ex, _) = crate::run::prepare(&scenario)?;
    let pending = crate::run::run_pending(ex, out, false)?;
    crate::output::out!("{}", crate::run::table::render(&pending.outcome().summary))?;
    let figures = if no_plots { None } else { crate::report::command::after_run(pending.dir(), pending.outcome().error.is_some(), None)? };
    let outcome = pending.commit()?;
    crate::output::outln!("wrote {}: timeseries.csv ({} rows), summary.json, scenario.toml", outcome.dir.display(), outcome.summary.steps)?;
    if let Some(mut files) = figures {
        files.html = outcome.dir.join(files.html.file_name().unwrap_or_default());
        crate::output::outln!("{}", crate::report::command::summary_line(&files))?;
    }
    Ok(if outcome.failed() { EXIT_RUN_FAILED } else { 0 })
}
