//! `dualarm report DIR`: rebuild the figures and `report.html` of a run
//! folder, or of a compare folder, from the files in it.

use std::path::PathBuf;

use clap::Args;

use super::{detect, write_compare_report, write_run_report, FolderKind, ReportError};

/// Options of `dualarm report`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// A run folder (timeseries.csv, summary.json, scenario.toml) or a
    /// compare folder (one such folder per variant).
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
}

/// Writes the report; exit code 0.
pub fn execute(args: &ReportArgs) -> Result<u8, ReportError> {
    let files = match detect(&args.dir)? {
        FolderKind::Run => write_run_report(&args.dir)?,
        FolderKind::Compare(runs) => {
            println!("compare folder: {} variants ({})", runs.len(), runs.iter().map(|(l, _)| l.as_str()).collect::<Vec<_>>().join(", "));
            write_compare_report(&args.dir, &runs)?
        }
    };
    println!("{}", summary_line(&files));
    Ok(0)
}

/// "wrote N figures (PNG and SVG) and DIR/report.html".
pub fn summary_line(files: &super::ReportFiles) -> String {
    format!("wrote {} figures (PNG and SVG) and {}", files.figures.len() / 2, files.html.display())
}
