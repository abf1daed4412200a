//! # dualarm-study
//!
//! Runs, comparisons and sweeps of the dualarm simulator as library calls,
//! with the folders they write and their reports: the command line
//! (`dualarm run`, `compare`, `sweep`, `merge`, `check`) and the Python
//! package (`dualarm.run`, `compare`, `sweep`, `report`) are thin layers over
//! these, so they refuse, run, write and report the same things.
//!
//! - [`prepare`]: a scenario built and its planned path checked (every front
//!   end and every row of a sweep refuse the same things).
//! - [`run`]: one run into a folder ([`run::run_into`]) or in memory
//!   ([`run::run_recorded`]), and a run in memory written as a folder.
//! - [`compare`]: every combination of varied values, in parallel, into one
//!   comparison folder with `comparison.csv`.
//! - [`sweep`]: a grid and random draws, resumable and sharded, into
//!   `results.csv`; [`sweep::merge`] joins shards; [`sweep::rerun_scenario`].
//! - [`source`]: a scenario file or the reference, and its overrides.
//!
//! ```no_run
//! use dualarm_study::{run, source::ScenarioSource};
//! let source = ScenarioSource::builtin(&["controller.kind=eq14".to_string()]);
//! let ex = dualarm_study::prepare(&source.scenario()?)?.experiment;
//! let folder = run::run_into(ex, std::path::Path::new("runs/eq14"), run::RunOptions { replace: false, report: Some(None) })?;
//! println!("{} in {}", folder.outcome.status(), folder.outcome.dir.display());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The crates depend downhill: `dualarm` (the core) ← `dualarm-io` (files and
//! their formats) ← `dualarm-report` (figures and pages from files) ← this
//! crate ← the command line and the Python bindings.

pub mod compare;
pub mod error;
mod prepare;
pub mod run;
pub mod source;
pub mod sweep;

pub use error::StudyError;
pub use prepare::{prepare, Prepared, PATH_INTERVALS};

/// The default folder of a study: a new `runs/<stem>-<UTC yyyymmdd-hhmmss>`
/// (`-2`, `-3`, … when taken), created empty at once so that two studies
/// started in the same second never share it.
pub fn default_folder(stem: &str) -> Result<std::path::PathBuf, StudyError> {
    Ok(dualarm_io::folder::new_run_dir(std::path::Path::new("runs"), stem)?)
}
