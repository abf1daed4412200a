//! `dualarm robot URDF`: a URDF's chain as the spatial model sees it (joints,
//! limits, masses, the tip frame; at `--q` the tip placement, the mass
//! matrix and the gravity torques). The report is the library's
//! (`dualarm_spatial::inspect`); this file parses options and prints.

use std::path::PathBuf;

use clap::Args;

use crate::error::{CliError, EXIT_CONFIG};
use crate::output::{errln, one_line, out};

/// Options of `dualarm robot`.
#[derive(Debug, Clone, Args)]
pub struct RobotArgs {
    /// The URDF file (e.g. example-robot-data's panda_description/urdf/panda.urdf).
    pub urdf: PathBuf,
    /// Base link of the chain [default: the URDF's root link].
    #[arg(long, value_name = "LINK")]
    pub base: Option<String>,
    /// Tip link of the chain [default: down the moving joints while there is one way on].
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// Joint positions, rad or m, comma-separated, base to tip [default: all 0].
    #[arg(long, value_name = "Q1,Q2,...", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Print one JSON object (keys joints, tip, mass_matrix, gravity, ...) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Exit code 0 with the report on stdout; 2 with one line on stderr naming
/// the file, element or value that is wrong.
pub fn execute(args: &RobotArgs) -> Result<u8, CliError> {
    use dualarm_spatial::inspect;
    let report =
        args.q.as_deref().map(inspect::parse_q).transpose().and_then(|q| inspect::inspect(&args.urdf, args.base.as_deref(), args.tip.as_deref(), q.as_deref()));
    match report {
        Ok(r) if args.json => out!("{}\n", r.json())?,
        Ok(r) => out!("{}", r.text())?,
        Err(e) => {
            errln!("error: {}", one_line(&e.to_string()));
            return Ok(EXIT_CONFIG);
        }
    }
    Ok(0)
}
