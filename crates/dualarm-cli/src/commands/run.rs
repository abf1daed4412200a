//! `dualarm run`: one scenario into one folder, and its figures beside the paper's.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::args::ScenarioArgs;
use crate::error::{CliError, EXIT_RUN_FAILED};
use crate::run::{self, RunOutcome};

/// Options of `dualarm run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,

    /// Output folder, created if needed (files in it are replaced). Default:
    /// a new folder runs/<scenario name>-<UTC yyyymmdd-hhmmss>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Skip the figures (PNG and SVG) and report.html (`dualarm report DIR` makes them later).
    #[arg(long)]
    pub no_plots: bool,
}

/// Runs the scenario; exit code 0 (also when the object was dropped: that is
/// the physics' answer), or 1 when the run failed numerically.
pub fn execute(args: &RunArgs) -> Result<u8, CliError> {
    let scenario = args.scenario.load()?;
    let (ex, _) = run::prepare(&scenario)?;
    let dir = match &args.out {
        Some(d) => d.clone(),
        None => crate::output::new_run_dir(Path::new("runs"), &scenario.name)?,
    };
    let c = &scenario.controller;
    println!(
        "scenario `{}`: controller {} (variant {}), {} plant, {} steps of {} s",
        scenario.name,
        enum_name(&c.kind),
        enum_name(&c.variant),
        enum_name(&scenario.plant.kind),
        ex.steps,
        ex.dt
    );
    let outcome = run::run_into(ex, &dir)?;
    print!("{}", run::table::render(&outcome));
    report(&outcome);
    if !args.no_plots {
        crate::report::command::after_run(&outcome.dir, outcome.error.is_some())?;
    }
    Ok(if outcome.failed() { EXIT_RUN_FAILED } else { 0 })
}

fn report(o: &RunOutcome) {
    println!("wrote {}: timeseries.csv ({} rows), summary.json, scenario.toml ({:.3} s of simulation)", o.dir.display(), o.summary.steps, o.wall_time_s);
    if let Some(t) = o.summary.dropped_at {
        let end = match &o.error {
            Some(e) => format!("the simulation went on until {e} (the controller chasing a falling object)"),
            None => "the simulation went on to the end".into(),
        };
        println!("the object was DROPPED at t = {t:.4} s; {end}; status \"dropped\" in summary.json");
    } else if let Some(e) = &o.error {
        eprintln!(
            "run failed {e}; kept the {} rows before it (of {} planned) in timeseries.csv, status \"failed\" in summary.json",
            o.summary.steps, o.planned_steps
        );
    }
}

/// A scenario enum as written in a scenario file.
pub fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match toml::Value::try_from(v) {
        Ok(toml::Value::String(s)) => s,
        _ => "?".into(),
    }
}
