//! The run folder of a Python run: the files `dualarm run --out DIR` writes,
//! by the same writer (dualarm-io's [`RunWriter`]).

use std::path::Path;

use dualarm_io::folder::OutputError;
use dualarm_io::run_folder::RunWriter;

use crate::run::Outcome;

/// Writes the run folder of `o` at `dir` (replacing a folder already there).
pub fn write(dir: &Path, o: &Outcome) -> Result<(), OutputError> {
    // the outcome's scenario built once more (it ran, so it builds): the writer takes the experiment
    let ex = o.scenario.build().map_err(|e| OutputError { path: dir.to_path_buf(), source: std::io::Error::other(e.to_string()) })?;
    let mut w = RunWriter::create(dir, &ex, true)?.with_controller_name(&o.controller);
    for s in &o.samples {
        w.record(s);
    }
    let result = match &o.error {
        None => Ok(()),
        Some(e) => Err(e.clone()),
    };
    w.finish(&result, o.wall_time_s)?.commit().map(drop)
}
