//! The subcommands: each module holds its options (clap) and its `execute`,
//! which returns the process exit code or a [`crate::error::CliError`].

pub mod check;
pub mod compare;
pub mod export;
pub mod keys;
pub mod report;
pub mod robot;
pub mod run;
pub mod sweep;
