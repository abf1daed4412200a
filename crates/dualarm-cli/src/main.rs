//! `dualarm`: run, compare and check scenarios of the dual-arm simulator.
//! Exit codes: 0 done, 1 a run failed numerically (its files are written),
//! 2 a configuration or output error (one message on stderr).
//!
//! Terminal output goes through `output::outln!` / `out!` / `errln!`, never
//! `println!`, which panics when stdout cannot be written (a full disk).
#![deny(clippy::print_stdout, clippy::print_stderr)]

mod args;
mod commands;
mod error;
#[cfg(test)]
mod fuzz;
mod output;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Cooperative dual-arm force/position control (adaptive RBF-network
/// controller, eq. 19 of the paper): simulate, compare and check scenarios.
#[derive(Debug, Parser)]
#[command(name = "dualarm", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate one scenario and write timeseries.csv, summary.json and scenario.toml.
    Run(commands::run::RunArgs),
    /// Run every combination of varied keys (in parallel) and tabulate their figures.
    Compare(commands::compare::CompareArgs),
    /// Validate a scenario without simulating: ranges, the planned path's reach, sigma_min(J_i).
    Check(commands::check::CheckArgs),
    /// List every scenario key with its default value, unit and meaning.
    Keys,
    /// Rebuild the figures and report.html of a run, compare or sweep folder.
    Report(commands::report::ReportArgs),
    /// Run a scenario hundreds of times over a grid and random draws (parallel, resumable) into results.csv.
    Sweep(commands::sweep::SweepArgs),
    /// Join the folders of `sweep --shard K/N` runs into one results.csv.
    Merge(commands::sweep::MergeArgs),
    /// Write a scenario in another program's format: `export mjcf` gives a MuJoCo model.
    Export(commands::export::ExportArgs),
    /// Inspect a URDF arm: joints, limits, masses, the tip frame, and at --q the tip placement, M(q) and g(q).
    Robot(commands::robot::RobotArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(a) => commands::run::execute(a),
        Command::Compare(a) => commands::compare::execute(a),
        Command::Check(a) => commands::check::execute(a),
        Command::Keys => commands::keys::print_keys().map(|()| 0).map_err(error::CliError::from),
        Command::Report(a) => commands::report::execute(a),
        Command::Sweep(a) => commands::sweep::execute(a),
        Command::Merge(a) => commands::sweep::execute_merge(a),
        Command::Export(a) => commands::export::execute(a),
        Command::Robot(a) => commands::robot::execute(a),
    };
    let result = result.and_then(|code| output::flush_stdout().map(|()| code).map_err(error::CliError::from));
    match result {
        Ok(code) => ExitCode::from(code),
        Err(error::CliError::Output(e)) if output::is_closed_stdout(&e) => ExitCode::from(141),
        Err(e) => {
            output::errln!("error: {}", output::one_line(&e.to_string()));
            ExitCode::from(error::EXIT_CONFIG)
        }
    }
}
