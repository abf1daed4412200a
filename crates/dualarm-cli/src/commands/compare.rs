//! `dualarm compare`: every combination of the varied values, run in
//! parallel, each in its own folder, and one comparison table
//! ([`dualarm_study::compare`]).

use std::path::PathBuf;

use clap::Args;
use dualarm_io::run_folder::table::num;
use dualarm_study::compare::{CompareRun, PreparedCompare};

use crate::args::{ScenarioArgs, WindowArgs};
use crate::error::{CliError, EXIT_RUN_FAILED};
use crate::output::{errln, out, outln};

/// Options of `dualarm compare`.
#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,

    /// One key and the values to compare, `KEY=V1,V2,...`, each value a TOML
    /// literal or a string as in --set; commas inside [...] or "..." do not
    /// split (`--vary sim.initial_offset=[0,0,0],[0.01,0,0]`). Repeat it for
    /// a grid: every combination runs, in parallel. Applied after every --set.
    #[arg(long = "vary", value_name = "KEY=V1,V2,...", required = true)]
    pub varies: Vec<String>,

    /// Output folder, holding one subfolder per combination and
    /// comparison.csv. It must not hold files already, unless --force; it is
    /// built beside it as .DIR.partial-PID and renamed into place when whole.
    /// Default: a new folder runs/compare-<scenario name>-<UTC yyyymmdd-hhmmss>.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Replace a used --out folder whole (the old one stays in place until the new one is complete).
    #[arg(long)]
    pub force: bool,

    /// Skip the figures (PNG and SVG) and report.html (`dualarm report DIR` makes them later).
    #[arg(long)]
    pub no_plots: bool,

    #[command(flatten)]
    pub window: WindowArgs,
}

/// Checks everything a comparison needs before it writes anything.
pub fn prepare(args: &CompareArgs) -> Result<PreparedCompare, CliError> {
    Ok(dualarm_study::compare::prepare_compare(&args.scenario.source()?, &args.varies)?)
}

/// Runs every combination; exit code 0, or 1 when a run failed numerically.
pub fn execute(args: &CompareArgs) -> Result<u8, CliError> {
    let window = args.window.parse()?;
    let prepared = prepare(args)?;
    let target = match &args.out {
        Some(d) => d.clone(),
        None => dualarm_study::default_folder(&format!("compare-{}", prepared.base.name))?,
    };
    let keys: Vec<String> = prepared.varies.iter().map(|v| v.key.clone()).collect();
    outln!("compare: {} runs of scenario `{}` into {}", prepared.len(), prepared.base.name, target.display())?;
    let report = (!args.no_plots).then_some(window);
    let outcome = dualarm_study::compare::run_compare(prepared, &target, args.force, report)?;
    out!("{}", render(&keys, &outcome.runs))?;
    outln!("wrote {}", outcome.dir.join(dualarm_io::compare_folder::COMPARISON_FILE).display())?;
    if let Some(files) = &outcome.report {
        outln!("{}", crate::commands::report::summary_line(files))?;
    }
    let failed: Vec<&CompareRun> = outcome.runs.iter().filter(|r| r.outcome.failed()).collect();
    for r in &failed {
        errln!("run {} failed {}", r.folder, r.outcome.error.as_ref().map(|e| e.to_string()).unwrap_or_default());
    }
    Ok(if failed.is_empty() { 0 } else { EXIT_RUN_FAILED })
}

/// The figures the terminal table shows, by their names in the figure table.
const SHOWN: [(&str, &str); 9] = [
    ("max_abs_error_x", "max e_x m"),
    ("max_abs_error_y", "max e_y m"),
    ("max_abs_error_theta", "max e_th rad"),
    ("final_abs_error_x", "fin e_x m"),
    ("final_abs_error_y", "fin e_y m"),
    ("final_abs_error_theta", "fin e_th rad"),
    ("min_normal_force_f1", "min f1 N"),
    ("min_normal_force_f2", "min f2 N"),
    ("max_abs_torque", "max tau Nm"),
];

fn render(keys: &[String], runs: &[CompareRun]) -> String {
    let mut header: Vec<String> = keys.iter().map(|k| k.rsplit('.').next().unwrap_or(k).to_string()).collect();
    header.push("status".into());
    header.extend(SHOWN.iter().map(|(_, label)| label.to_string()));
    let body: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            let mut cells: Vec<String> = r.combo.iter().map(|(_, v)| v.clone()).collect();
            cells.push(r.outcome.status().into());
            let f = r.outcome.figures();
            cells.extend(SHOWN.iter().map(|(name, _)| num(dualarm_io::figures::figure(name).map_or(f64::NAN, |fig| (fig.value)(&f).as_f64()))));
            cells
        })
        .collect();
    let widths: Vec<usize> = (0..header.len()).map(|i| body.iter().map(|r| r[i].chars().count()).chain([header[i].len()]).max().unwrap_or(0)).collect();
    let line = |cells: &[String]| cells.iter().zip(&widths).map(|(c, w)| format!("{c:>w$}")).collect::<Vec<_>>().join("  ") + "\n";
    let mut out = line(&header);
    for r in &body {
        out.push_str(&line(r));
    }
    out
}
