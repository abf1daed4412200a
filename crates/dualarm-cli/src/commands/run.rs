//! `dualarm run`: one scenario into one folder, and its figures beside the paper's.

use std::path::PathBuf;

use clap::Args;
use dualarm_study::run::{RunFolder, RunOptions};

use crate::args::{enum_name, ScenarioArgs, WindowArgs};
use crate::error::{CliError, EXIT_RUN_FAILED};
use crate::output::{errln, out, outln};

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
    pub window: WindowArgs,
}

/// Runs the scenario; exit code 0 (also when the object was dropped: that is
/// the physics' answer), or 1 when the run failed numerically.
pub fn execute(args: &RunArgs) -> Result<u8, CliError> {
    let window = args.window.parse()?;
    let scenario = args.scenario.load()?;
    let ex = dualarm_study::prepare(&scenario)?.experiment;
    let dir = match &args.out {
        Some(d) => d.clone(),
        None => dualarm_study::default_folder(&dualarm_study::run::folder_name(&scenario.name, &args.scenario.sets))?,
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
    let report = (!args.no_plots).then_some(window);
    let paper = dualarm_io::run_folder::is_paper_scenario(&ex.scenario);
    let folder = dualarm_study::run::run_into(ex, &dir, RunOptions { replace: args.force, report })?;
    print_run(&folder, paper)
}

/// What a run into a folder prints: its table (the paper's column when it is
/// the paper's experiment, `paper`), its files, how it ended, its report.
pub fn print_run(folder: &RunFolder, paper: bool) -> Result<u8, CliError> {
    let o = &folder.outcome;
    out!("{}", dualarm_io::run_folder::table::render(&o.summary, paper))?;
    if let Some(w) = &folder.report_warning {
        errln!("warning: {w}");
    }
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
    if let Some(files) = &folder.report {
        outln!("{}", crate::commands::report::summary_line(files))?;
    }
    Ok(if o.failed() { EXIT_RUN_FAILED } else { 0 })
}
