//! `dualarm export mjcf`: a scenario as a MuJoCo model on stdout
//! ([`dualarm::mjcf`]; docs/mujoco.md).

use clap::{Args, Subcommand};

use crate::args::ScenarioArgs;
use crate::error::CliError;
use dualarm_io::ConfigError;

/// Options of `dualarm export`.
#[derive(Debug, Clone, Args)]
pub struct ExportArgs {
    #[command(subcommand)]
    pub format: ExportFormat,
}

/// What to export.
#[derive(Debug, Clone, Subcommand)]
pub enum ExportFormat {
    /// The scenario as MuJoCo MJCF (XML) on stdout: hinge-chain arms, the object
    /// on slides x, y and hinge theta, welds for the rigid plant, pads and faces
    /// with the scenario's friction for the pad plant (docs/mujoco.md).
    Mjcf(ScenarioOnly),
}

/// Just a scenario.
#[derive(Debug, Clone, Args)]
pub struct ScenarioOnly {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
}

/// Writes the model to stdout; exit code 0.
pub fn execute(args: &ExportArgs) -> Result<u8, CliError> {
    match &args.format {
        ExportFormat::Mjcf(a) => {
            let scenario = a.scenario.load()?;
            let xml = dualarm::mjcf::to_mjcf(&scenario).map_err(|e| ConfigError::Invalid(e.to_string()))?;
            // a full disk is an error (exit 2); a closed stdout (`| head`) ends quietly (main)
            crate::output::out!("{xml}")?;
            Ok(0)
        }
    }
}
