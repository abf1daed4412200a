//! `dualarm run`: one scenario into one folder, and its figures beside the paper's.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::args::ScenarioArgs;
use crate::error::{CliError, EXIT_RUN_FAILED};
use crate::output::{errln, out, outln};
use crate::run::{self, RunOutcome};

/// Options of `dualarm run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,

    /// Output folder. It must not hold files already, unless --force. The run is
    /// built beside it as .DIR.partial-PID and renamed into place when whole.
    /// Default: a new folder runs/<scenario name>[+<key>=<value>...]-<UTC
    /// yyyymmdd-hhmmss>, naming each --set (e.g. runs/paper+kind=eq14-...).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Replace a used --out folder whole (the old run stays in place until the new one is complete).
    #[arg(long)]
    pub force: bool,

    /// Skip the figures (PNG and SVG) and report.html (`dualarm report DIR` makes them later).
    #[arg(long)]
    pub no_plots: bool,

    #[command(flatten)]
    pub window: crate::report::command::WindowArgs,
}

/// Runs the scenario; exit code 0 (also when the object was dropped: that is
/// the physics' answer), or 1 when the run failed numerically.
pub fn execute(args: &RunArgs) -> Result<u8, CliError> {
    let window = args.window.parse()?;
    let scenario = args.scenario.load()?;
    let (ex, _) = run::prepare(&scenario)?;
    let dir = match &args.out {
        Some(d) => d.clone(),
        None => crate::output::new_run_path(Path::new("runs"), &run_name(&scenario.name, &args.scenario.sets))?,
    };
    let c = &scenario.controller;
    let overrides = if args.scenario.sets.is_empty() { String::new() } else { format!(" with --set {}", args.scenario.sets.join(", --set ")) };
    outln!(
        "scenario `{}`{overrides}: controller {} (variant {}), {} plant, {}",
        scenario.name,
        enum_name(&c.kind),
        enum_name(&c.variant),
        enum_name(&scenario.plant.kind),
        ex.describe_steps()
    )?;
    let pending = run::run_pending(ex, &dir, args.force)?;
    out!("{}", run::table::render(&pending.outcome().summary))?;
    let figures = if args.no_plots { None } else { crate::report::command::after_run(pending.dir(), pending.outcome().error.is_some(), window)? };
    let outcome = pending.commit()?;
    report(&outcome)?;
    if let Some(mut files) = figures {
        files.html = outcome.dir.join(files.html.file_name().unwrap_or_default());
        outln!("{}", crate::report::command::summary_line(&files))?;
    }
    Ok(if outcome.failed() { EXIT_RUN_FAILED } else { 0 })
}

/// The default folder name of a run: the scenario's name, then `+key=value`
/// for each `--set` (the key's last segment), at most 80 characters
/// (`+N-more` stands for the rest).
pub fn run_name(scenario: &str, sets: &[String]) -> String {
    let mut name = scenario.to_string();
    for (i, set) in sets.iter().enumerate() {
        let (key, value) = set.split_once('=').unwrap_or((set, ""));
        let key = key.trim();
        let last = key.rsplit('.').next().unwrap_or(key);
        let value: String = value.trim().chars().filter(|c| !"[]{}\"' ".contains(*c)).collect();
        let part = crate::output::safe_name(&format!("{last}={value}"));
        if name.len() + 1 + part.len() > 80 {
            name.push_str(&format!("+{}-more", sets.len() - i));
            break;
        }
        name.push('+');
        name.push_str(&part);
    }
    name
}

fn report(o: &RunOutcome) -> Result<(), crate::output::OutputError> {
    let every = if o.record_every > 1 { format!(", every {}th step", o.record_every) } else { String::new() };
    outln!(
        "wrote {}: timeseries.csv ({} rows{every}, t = 0 … {} s), summary.json, scenario.toml ({:.3} s wall time to simulate and write)",
        o.dir.display(),
        o.rows,
        o.last_t,
        o.wall_time_s
    )?;
    if let Some(t) = o.summary.dropped_at {
        let end = match &o.error {
            Some(e) => format!("the simulation, the arms limp and the object falling, went on until {e}"),
            None => "the simulation went on to the end".into(),
        };
        outln!("the object was DROPPED at t = {t:.4} s; {end}; status \"dropped\" in summary.json")?;
    } else if let Some(e) = &o.error {
        errln!(
            "run failed {e}; kept the {} rows before it ({} of {} planned steps taken) in timeseries.csv, status \"failed\" in summary.json",
            o.rows,
            o.steps,
            o.planned_steps
        );
    }
    Ok(())
}

/// A scenario enum as written in a scenario file.
pub fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match toml::Value::try_from(v) {
        Ok(toml::Value::String(s)) => s,
        _ => "?".into(),
    }
}
