//! `dualarm check`: validate a scenario without simulating it.

use clap::Args;

use crate::args::ScenarioArgs;
use crate::commands::run::enum_name;
use crate::error::CliError;

/// Options of `dualarm check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
}

/// Exit code 0 when the scenario would run; a configuration error otherwise.
pub fn execute(args: &CheckArgs) -> Result<u8, CliError> {
    let scenario = args.scenario.load()?;
    let (ex, path) = crate::run::prepare(&scenario)?;
    let c = &scenario.controller;
    println!("scenario `{}` is valid and would run:", scenario.name);
    println!(
        "  controller {} (variant {}), {} plant, {} steps of {} s over {} s",
        enum_name(&c.kind),
        enum_name(&c.variant),
        enum_name(&scenario.plant.kind),
        ex.steps,
        ex.dt,
        scenario.sim.duration
    );
    println!("  planned path: {} poses over [0, {}] s (start offset included), all reachable with the grasp", path.samples, scenario.sim.duration);
    for i in 0..2 {
        println!("  smallest sigma_min(J_{}) = {:.6} m at t = {:.4} s", i + 1, path.sigma_min[i], path.sigma_min_at[i]);
    }
    let (arm, sigma, t) = path.worst();
    println!("  closest to a singularity: {arm}, sigma_min = {sigma:.6} m at t = {t:.4} s (plant.sigma_min = {})", scenario.plant.sigma_min);
    for (i, q) in path.q0.iter().enumerate() {
        println!("  initial joint angles, arm {} (rad): q{} = {:.6}, q{} = {:.6}, q{} = {:.6}", i + 1, 3 * i + 1, q.x, 3 * i + 2, q.y, 3 * i + 3, q.z);
    }
    Ok(0)
}
