//! What ends a command early. Every variant is the user's to fix and exits
//! with code 2; a run that fails numerically is not an error of the command
//! (it writes its files and exits with code 1).

use crate::output::OutputError;
use dualarm_io::ConfigError;

/// A configuration or output error.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The scenario, a `--set` or a `--vary` is wrong.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// An output folder or file cannot be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// Figures or report.html cannot be made from a folder.
    #[error(transparent)]
    Report(#[from] dualarm_report::ReportError),
}

impl From<dualarm_study::StudyError> for CliError {
    fn from(e: dualarm_study::StudyError) -> Self {
        match e {
            dualarm_study::StudyError::Config(e) => CliError::Config(e),
            dualarm_study::StudyError::Output(e) => CliError::Output(e),
            dualarm_study::StudyError::Report(e) => CliError::Report(e),
        }
    }
}

/// Exit code of a configuration or output error.
pub const EXIT_CONFIG: u8 = 2;
/// Exit code of a run that failed numerically.
pub const EXIT_RUN_FAILED: u8 = 1;
