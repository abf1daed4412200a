//! `dualarm check`: validate a scenario without simulating it.

use clap::Args;

use crate::args::enum_name;
use crate::args::ScenarioArgs;
use crate::error::CliError;
use crate::output::outln;

/// Options of `dualarm check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
}

/// Exit code 0 when the scenario would run; a configuration error otherwise.
pub fn execute(args: &CheckArgs) -> Result<u8, CliError> {
    let scenario = args.scenario.load()?;
    let prepared = dualarm_study::prepare(&scenario)?;
    let (ex, path) = (&prepared.experiment, &prepared.path);
    let c = &scenario.controller;
    outln!("scenario `{}` is valid and would run:", scenario.name)?;
    outln!(
        "  controller {} (variant {}), {} plant, {} over {} s",
        enum_name(&c.kind),
        enum_name(&c.variant),
        enum_name(&scenario.plant.kind),
        ex.describe_steps(),
        scenario.sim.duration
    )?;
    let rows = dualarm::experiment::recorded_samples(ex.steps, ex.record_every);
    let every = if ex.record_every > 1 { format!(" (every {}th step and the last)", ex.record_every) } else { String::new() };
    outln!(
        "  records {rows} samples, t = 0 … {} s{every}: timeseries.csv about {} (sim.record_every thins it)",
        scenario.sim.duration,
        human_bytes(rows as f64 * dualarm_io::run_folder::ROW_BYTES_ESTIMATE)
    )?;
    outln!("  planned path: {} poses over [0, {}] s (start offset included), all reachable with the grasp", path.samples, scenario.sim.duration)?;
    for i in 0..2 {
        outln!("  smallest sigma_min(J_{}) = {:.6} m at t = {:.4} s", i + 1, path.sigma_min[i], path.sigma_min_at[i])?;
    }
    let (arm, sigma, t) = path.worst();
    outln!("  closest to a singularity: {arm}, sigma_min = {sigma:.6} m at t = {t:.4} s (plant.sigma_min = {})", scenario.plant.sigma_min)?;
    for (i, q) in path.q0.iter().enumerate() {
        outln!("  initial joint angles, arm {} (rad): q{} = {:.6}, q{} = {:.6}, q{} = {:.6}", i + 1, 3 * i + 1, q.x, 3 * i + 2, q.y, 3 * i + 3, q.z)?;
    }
    Ok(0)
}

/// A size in B, kB, MB, GB (powers of 1000), to one decimal.
fn human_bytes(b: f64) -> String {
    let units = ["B", "kB", "MB", "GB", "TB"];
    let mut v = b;
    let mut i = 0;
    while v >= 1000.0 && i + 1 < units.len() {
        v /= 1000.0;
        i += 1;
    }
    if i == 0 {
        format!("{v} B")
    } else {
        format!("{v:.1} {}", units[i])
    }
}
