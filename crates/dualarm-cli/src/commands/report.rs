//! `dualarm report DIR`: rebuild the figures and `report.html` of a run,
//! compare or sweep folder from the files in it ([`dualarm_report::write`]).

use std::path::PathBuf;

use clap::Args;
use dualarm_report::{FolderKind, ReportFiles};

use crate::args::WindowArgs;
use crate::error::CliError;
use crate::output::outln;

/// Options of `dualarm report`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// A run folder (timeseries.csv, summary.json, scenario.toml), a
    /// compare folder (comparison.csv and one such folder per variant) or a
    /// sweep folder (sweep.json and results.csv).
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,

    #[command(flatten)]
    pub window: WindowArgs,
}

/// Writes the report; exit code 0.
pub fn execute(args: &ReportArgs) -> Result<u8, CliError> {
    let window = args.window.parse()?;
    let (kind, files) = dualarm_report::write(&args.dir, window)?;
    match kind {
        FolderKind::Run => {}
        FolderKind::Compare(runs) => {
            outln!("compare folder: {} variants ({})", runs.len(), runs.iter().map(|(l, _)| l.as_str()).collect::<Vec<_>>().join(", "))?;
        }
        FolderKind::Sweep => outln!("sweep folder: {}", args.dir.display())?,
    }
    outln!("{}", summary_line(&files))?;
    Ok(0)
}

/// "wrote N figures (PNG and SVG) and DIR/report.html".
pub fn summary_line(files: &ReportFiles) -> String {
    format!("wrote {} figures (PNG and SVG) and {}", files.figures.len() / 2, files.html.display())
}
