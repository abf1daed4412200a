//! What ends a study early: a scenario or argument the user must fix, a
//! folder or file that cannot be written, or a report that cannot be made.

use dualarm_io::folder::OutputError;
use dualarm_io::ConfigError;
use dualarm_report::ReportError;

/// Why a run, comparison or sweep could not be made.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The scenario, an override or an argument is wrong.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// An output folder or file cannot be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// Figures or report.html cannot be made.
    #[error(transparent)]
    Report(#[from] ReportError),
}

impl StudyError {
    /// A configuration error with `message`.
    pub fn invalid(message: impl Into<String>) -> Self {
        StudyError::Config(ConfigError::Argument(message.into()))
    }
}
