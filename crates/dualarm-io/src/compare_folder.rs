//! A comparison's folder: one run folder per combination of the varied
//! values, and `comparison.csv`, its table: the varied keys' values, the run's
//! folder, its status, every figure of a run ([`crate::figures::FIGURES`])
//! and why it failed. Written by a comparison; read back by its report.

use std::path::{Path, PathBuf};

use crate::folder::{write_atomic, OutputError};
use crate::run_folder::{SCENARIO_FILE, SUMMARY_FILE, TIMESERIES_FILE};

/// The table a comparison writes beside its run folders.
pub const COMPARISON_FILE: &str = "comparison.csv";

/// One row of `comparison.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonRow {
    /// The varied keys' values, in the order of the keys.
    pub values: Vec<String>,
    /// The run's folder name inside the comparison's folder.
    pub run: String,
    /// `ok`, `dropped` or `failed`.
    pub status: String,
    /// The figures' CSV fields, in the order of [`crate::figures::FIGURES`].
    pub figures: Vec<String>,
    /// Why the run stopped early (empty when it did not).
    pub error: String,
}

/// Writes `dir/comparison.csv`.
pub fn write_comparison(dir: &Path, keys: &[String], rows: &[ComparisonRow]) -> Result<(), OutputError> {
    write_atomic(dir, COMPARISON_FILE, |w| {
        let mut csv = csv::Writer::from_writer(w);
        let header: Vec<&str> =
            keys.iter().map(String::as_str).chain(["run", "status"]).chain(crate::figures::FIGURES.iter().map(|f| f.name)).chain(["error"]).collect();
        csv.write_record(&header)?;
        for r in rows {
            let rec: Vec<&str> = r
                .values
                .iter()
                .map(String::as_str)
                .chain([r.run.as_str(), r.status.as_str()])
                .chain(r.figures.iter().map(String::as_str))
                .chain([r.error.as_str()])
                .collect();
            csv.write_record(&rec)?;
        }
        csv.flush()
    })
    .map(drop)
}

/// Why a comparison's table cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {message}")]
pub struct CompareFolderError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong, naming the line.
    pub message: String,
}

/// The runs named in `dir/comparison.csv` (its `run` column, in its order):
/// their names and folders; an error names the first one that is missing or
/// not a whole run folder.
pub fn listed_runs(dir: &Path) -> Result<Vec<(String, PathBuf)>, CompareFolderError> {
    let file = dir.join(COMPARISON_FILE);
    let bad = |m: String| CompareFolderError { path: file.clone(), message: m };
    let opened = crate::read::open_regular(&file, crate::read::MAX_COMPARISON_BYTES).map_err(|e| bad(e.message))?;
    let mut reader = csv::Reader::from_reader(opened);
    let k = reader.headers().map_err(|e| bad(e.to_string()))?.iter().position(|h| h == "run").ok_or_else(|| bad("no `run` column".into()))?;
    let mut runs = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| bad(e.to_string()))?;
        let name = record.get(k).unwrap_or_default().to_string();
        let path = dir.join(&name);
        if name.is_empty() || name.contains(['/', '\\']) || name == ".." {
            return Err(bad(format!("line {}: `{name}` is not the name of a run folder", line + 2)));
        }
        if let Some(missing) = [TIMESERIES_FILE, SUMMARY_FILE, SCENARIO_FILE].into_iter().find(|f| !path.join(f).is_file()) {
            return Err(bad(format!("line {}: variant `{name}` is incomplete: {} is missing", line + 2, path.join(missing).display())));
        }
        runs.push((name, path));
    }
    if runs.is_empty() {
        return Err(bad("names no run".into()));
    }
    Ok(runs)
}

/// Checks that `dir` is a comparison folder dualarm wrote, and nothing else:
/// its `comparison.csv` names its runs, each a run folder dualarm wrote
/// ([`crate::run_folder::replaceable_run`]), and every other entry is the
/// table or a file of its report. What `--force` may replace.
pub fn replaceable_compare(dir: &Path) -> Result<(), String> {
    if !dir.join(COMPARISON_FILE).is_file() {
        return Err(format!("has no {COMPARISON_FILE}: not a comparison folder that dualarm wrote"));
    }
    let runs = listed_runs(dir).map_err(|e| e.to_string())?;
    for (_, path) in &runs {
        crate::run_folder::replaceable_run(path).map_err(|why| format!("{}: {why}", path.display()))?;
    }
    for entry in std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))? {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let listed = runs.iter().any(|(r, _)| *r == name);
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if !(listed || (is_file && (name == COMPARISON_FILE || crate::run_folder::is_report_file(&name)))) {
            return Err(format!("holds {}, which dualarm did not write", entry.path().display()));
        }
    }
    Ok(())
}
