//! `dualarm sweep` and `dualarm merge`: hundreds of runs of one scenario over
//! a grid of values and random draws ([`dualarm_study::sweep`]), with a
//! progress bar on a terminal.

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use dualarm_study::run::RunOptions;
use dualarm_study::sweep::{PreparedSweep, SweepOutcome, SweepSpec};

use crate::args::ScenarioArgs;
use crate::error::CliError;
use crate::output::{errln, outln};

/// Options of `dualarm sweep`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,

    /// A grid key and its values, `KEY=V1,V2,...` (as --vary of compare).
    /// Repeat for a grid: every combination runs.
    #[arg(long = "grid", value_name = "KEY=V1,V2,...")]
    pub grid: Vec<String>,

    /// A key drawn at random for each run, `KEY=uniform(A,B)`. Repeatable.
    #[arg(long = "random", value_name = "KEY=uniform(A,B)")]
    pub random: Vec<String>,

    /// Random draws per grid combination (default 1); grid combinations ×
    /// samples is at most 10,000,000 runs.
    #[arg(long, default_value_t = 1)]
    pub samples: usize,

    /// Seed of the random draws; run i's values depend only on (seed, i).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,

    /// Worker threads (default: every core). Clamped to the cores this
    /// process may use and to the runs left to do; the results are the same
    /// whatever the count.
    #[arg(long)]
    pub jobs: Option<usize>,

    /// Run only the K-th of N disjoint slices (run index ≡ K − 1 mod N); `dualarm merge` joins them.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,

    /// Output folder (created if needed). Restarting with the same arguments
    /// and folder continues an interrupted sweep. Default: runs/sweep-<scenario name>-<UTC time>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Skip the figures and report.html (`dualarm report DIR` makes them later).
    #[arg(long)]
    pub no_plots: bool,

    /// Re-run run ID of the sweep folder given in place of the scenario
    /// (`dualarm sweep DIR --rerun ID --out RUN`) alone, with its exact
    /// scenario, into a standard run folder with its report.
    #[arg(long, value_name = "ID")]
    pub rerun: Option<usize>,
}

/// Options of `dualarm merge`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The shard folders of one sweep (`--shard 1/N` … `N/N`), each finished.
    #[arg(value_name = "DIR", required = true)]
    pub dirs: Vec<PathBuf>,

    /// The folder of the merged sweep.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,

    /// Skip the figures.
    #[arg(long)]
    pub no_plots: bool,
}

/// Checks a sweep's arguments, writing nothing.
pub fn prepare(args: &SweepArgs) -> Result<PreparedSweep, CliError> {
    let spec = SweepSpec {
        source: args.scenario.source()?,
        grid: args.grid.clone(),
        random: args.random.clone(),
        samples: args.samples,
        seed: args.seed,
        shard: args.shard.clone(),
    };
    if args.jobs == Some(0) {
        return Err(dualarm_study::StudyError::invalid("--jobs 0: expected at least 1 worker thread").into());
    }
    Ok(dualarm_study::sweep::prepare_sweep(&spec)?)
}

/// Runs (or continues) a sweep; exit code 0 (failed runs are rows, not errors).
pub fn execute(args: &SweepArgs) -> Result<u8, CliError> {
    if let Some(id) = args.rerun {
        return rerun(args, id);
    }
    let prepared = prepare(args)?;
    let dir = match &args.out {
        Some(d) => d.clone(),
        None => dualarm_study::default_folder(&format!("sweep-{}", prepared.base.name))?,
    };
    let name = prepared.base.name.clone();
    let open = dualarm_study::sweep::open_sweep(prepared, &dir, args.jobs)?;
    errln!("sweep: {} runs of `{name}` into {} ({} already done), {} worker threads", open.total, dir.display(), open.already_done, open.threads);
    let bar = progress_bar(open.total as u64, open.already_done as u64);
    let tick = |_done: usize, _total: usize| {
        if let Some(b) = &bar {
            b.inc(1);
        }
        true
    };
    let result = open.run(!args.no_plots, &tick);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    print_sweep("sweep:", &result?)
}

/// "sweep: N runs, K failed or dropped; wrote DIR/results.csv" (`prefix` "sweep:" or "merge: N shards,").
fn print_sweep(prefix: &str, s: &SweepOutcome) -> Result<u8, CliError> {
    outln!("{prefix} {} runs, {} failed or dropped; wrote {}", s.rows, s.failed, s.results.display())?;
    if let Some(files) = &s.report {
        outln!("{}", crate::commands::report::summary_line(files))?;
    }
    Ok(0)
}

/// `dualarm sweep DIR --rerun ID --out RUN`: one run of a sweep alone.
fn rerun(args: &SweepArgs, id: usize) -> Result<u8, CliError> {
    let invalid = |m: String| CliError::from(dualarm_study::StudyError::invalid(m));
    let Some(dir) = &args.scenario.scenario else {
        return Err(invalid(format!("--rerun {id}: give the sweep folder, `dualarm sweep DIR --rerun {id} --out RUN`")));
    };
    if !args.scenario.sets.is_empty() || !args.grid.is_empty() || !args.random.is_empty() {
        return Err(invalid(format!("--rerun {id}: the run's scenario comes from {}; drop --set, --grid and --random", dir.display())));
    }
    let out = args.out.clone().unwrap_or_else(|| dualarm_report::sweep::report::rerun_dir(dir, id));
    let scenario = dualarm_study::sweep::rerun_scenario(dir, id)?;
    outln!("sweep {}: run {id} alone, scenario `{}`", dir.display(), scenario.name)?;
    let ex = dualarm_study::prepare(&scenario)?.experiment;
    let report = (!args.no_plots).then_some(None);
    let paper = dualarm_io::run_folder::is_paper_scenario(&ex.scenario);
    let folder = dualarm_study::run::run_into(ex, &out, RunOptions { replace: false, report })?;
    crate::commands::run::print_run(&folder, paper)
}

/// Joins the finished shard folders of one sweep into `--out`.
pub fn execute_merge(args: &MergeArgs) -> Result<u8, CliError> {
    let m = dualarm_study::sweep::merge(&args.dirs, &args.out, !args.no_plots)?;
    print_sweep(&format!("merge: {} shards,", m.shards), &m.sweep)
}

/// A progress bar with the time left, only when stderr is a terminal.
fn progress_bar(total: u64, done: u64) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}")
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_position(done);
    bar.reset_eta();
    Some(bar)
}
