//! A sweep folder on disk, made to survive being killed at any moment:
//!
//! * `sweep.json`, the manifest: every argument that changes a result
//!   (scenario text, --set, --grid, --random, --samples, --seed, --shard),
//!   written once through a temporary file; a restart must match it.
//! * `journal.csv`, append-only: one line per finished run (its results.csv
//!   row), each written whole and `fsync`'d before the next. A line cut short
//!   by a kill is dropped on restart, so at most the runs in flight are lost.
//! * `results.csv`, rebuilt from the journal in run-index order at the end
//!   (temporary file, then rename): the same bytes however the runs were
//!   scheduled, split or interrupted.

use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::folder::{write_atomic, OutputError};
use crate::grid::Shard;

/// Manifest file name.
pub const MANIFEST: &str = "sweep.json";
/// Journal file name.
pub const JOURNAL: &str = "journal.csv";
/// Results file name.
pub const RESULTS: &str = "results.csv";

/// The arguments that determine a sweep's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format version.
    pub version: u32,
    /// The scenario file's text ("" for the built-in scenario) and its name.
    pub scenario_text: String,
    /// The scenario file's path as given (None: built-in).
    pub scenario_path: Option<String>,
    /// --set arguments, in order.
    pub sets: Vec<String>,
    /// --grid arguments.
    pub grid: Vec<String>,
    /// --random arguments.
    pub random: Vec<String>,
    /// --samples.
    pub samples: usize,
    /// --seed.
    pub seed: u64,
    /// --shard (None: every run).
    pub shard: Option<Shard>,
    /// Number of runs of the whole sweep (all shards).
    pub runs: usize,
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError { path: path.to_path_buf(), source }
}

/// Reads `dir/sweep.json` (None when absent).
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>, String> {
    let path = dir.join(MANIFEST);
    match crate::read::read_text_if_present(&path, crate::read::MAX_JSON_BYTES) {
        Ok(Some(text)) => serde_json::from_str(&text).map(Some).map_err(|e| format!("{} is not a sweep manifest: {e}", path.display())),
        Ok(None) => Ok(None),
        Err(e) => Err(e.to_string()),
    }
}

/// Writes `dir/sweep.json` through a temporary file.
pub fn write_manifest(dir: &Path, m: &Manifest) -> Result<(), OutputError> {
    let text = serde_json::to_string_pretty(m).map_err(|e| OutputError { path: dir.join(MANIFEST), source: std::io::Error::other(e) })?;
    write_atomic(dir, MANIFEST, |w| w.write_all(format!("{text}\n").as_bytes())).map(|_| ())
}

/// The run index at the start of a journal or results line.
fn index_of(line: &str) -> Option<usize> {
    line.split(',').next()?.parse().ok()
}

/// Reads the journal without touching it (for `merge`, whose inputs are
/// read-only): every complete line by run index; a torn last line is left out.
pub fn read_journal_only(dir: &Path) -> Result<BTreeMap<usize, String>, OutputError> {
    read_journal_with(dir, false)
}

/// Reads the journal: every complete line by run index (the first of
/// duplicates kept). A trailing line without its newline — a write cut short
/// — is cut off the file, so the next append starts on a fresh line.
pub fn read_journal(dir: &Path) -> Result<BTreeMap<usize, String>, OutputError> {
    read_journal_with(dir, true)
}

fn read_journal_with(dir: &Path, repair: bool) -> Result<BTreeMap<usize, String>, OutputError> {
    let path = dir.join(JOURNAL);
    let text = match crate::read::read_text_if_present(&path, crate::read::MAX_RESULTS_BYTES) {
        Ok(Some(t)) => t,
        Ok(None) => return Ok(BTreeMap::new()),
        Err(e) => return Err(OutputError { path, source: std::io::Error::other(e.message) }),
    };
    let complete = text.rfind('\n').map_or(0, |i| i + 1);
    if repair && complete < text.len() {
        let f = OpenOptions::new().write(true).open(&path).map_err(io_err(&path))?;
        f.set_len(complete as u64).map_err(io_err(&path))?;
        f.sync_all().map_err(io_err(&path))?;
    }
    let mut rows = BTreeMap::new();
    for line in text[..complete].lines() {
        if let Some(i) = index_of(line) {
            rows.entry(i).or_insert_with(|| line.to_string());
        }
    }
    Ok(rows)
}

/// The append-only journal of a sweep in progress.
pub struct Journal {
    file: File,
    path: PathBuf,
}

impl Journal {
    /// Opens `dir/journal.csv` for appending (created if absent).
    pub fn open(dir: &Path) -> Result<Self, OutputError> {
        let path = dir.join(JOURNAL);
        let file = OpenOptions::new().create(true).append(true).open(&path).map_err(io_err(&path))?;
        Ok(Self { file, path })
    }

    /// Appends one row (without its newline) in a single write, then syncs it to disk.
    pub fn append(&mut self, row: &str) -> Result<(), OutputError> {
        let line = format!("{row}\n");
        self.file.write_all(line.as_bytes()).map_err(io_err(&self.path))?;
        self.file.sync_data().map_err(io_err(&self.path))
    }
}

/// Writes `dir/results.csv`: `header`, then `rows` in run-index order.
pub fn write_results(dir: &Path, header: &str, rows: &BTreeMap<usize, String>) -> Result<PathBuf, OutputError> {
    write_atomic(dir, RESULTS, |w| {
        writeln!(w, "{header}")?;
        for row in rows.values() {
            writeln!(w, "{row}")?;
        }
        Ok(())
    })
}

/// One CSV record as a line without its newline, quoted by the `csv` crate
/// (line breaks inside a field become spaces: a journal line is one line).
pub fn csv_line(fields: &[String]) -> String {
    let clean: Vec<String> = fields.iter().map(|f| f.replace(['\n', '\r'], " ")).collect();
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    // writing to memory cannot fail
    let _ = w.write_record(&clean);
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8_lossy(&bytes).trim_end_matches('\n').to_string()
}

/// One journal or results line read back as a record (None when it is not CSV).
pub fn parse_line(line: &str) -> Option<csv::StringRecord> {
    let mut r = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(line.as_bytes());
    r.records().next()?.ok()
}

/// The journal's format: 2 since the columns took comparison.csv's names.
pub const FORMAT_VERSION: u32 = 3;

/// Whether `dir` holds a sweep (its manifest and results.csv).
pub fn is_sweep_folder(dir: &Path) -> bool {
    dir.join(MANIFEST).is_file() && dir.join(RESULTS).is_file()
}

/// The header of results.csv: the run index, the varied keys, the status,
/// every figure of a run ([`crate::figures::FIGURES`]) and why it failed.
pub fn results_header(keys: &[String]) -> String {
    let mut cols = vec!["run".to_string()];
    cols.extend(keys.iter().cloned());
    cols.push("status".into());
    cols.extend(crate::figures::FIGURES.iter().map(|f| f.name.to_string()));
    cols.push("error".into());
    csv_line(&cols)
}

/// One row of results.csv (and of the journal): run `index`, its values of
/// the varied keys, its status, its figures' CSV fields, and the reason it
/// failed or dropped (empty when ok).
pub fn results_row(index: usize, values: &[String], status: &str, figures: &[String], reason: &str) -> String {
    let mut fields = Vec::with_capacity(values.len() + figures.len() + 3);
    fields.push(index.to_string());
    fields.extend(values.iter().cloned());
    fields.push(status.to_string());
    fields.extend(figures.iter().cloned());
    fields.push(reason.to_string());
    csv_line(&fields)
}

/// Rows whose status (after the run index and the `keys` values) is not `ok`.
pub fn count_failed(rows: &BTreeMap<usize, String>, keys: usize) -> usize {
    rows.values().filter(|r| parse_line(r).and_then(|rec| rec.get(1 + keys).map(|s| s != "ok")).unwrap_or(true)).count()
}

/// What differs between two manifests, for a message ("its --grid, --seed differ").
pub fn manifest_difference(a: &Manifest, b: &Manifest) -> String {
    let fields: [(&str, bool); 9] = [
        ("scenario file", a.scenario_text != b.scenario_text || a.scenario_path != b.scenario_path),
        ("--set", a.sets != b.sets),
        ("--grid", a.grid != b.grid),
        ("--random", a.random != b.random),
        ("--samples", a.samples != b.samples),
        ("--seed", a.seed != b.seed),
        ("--shard", a.shard != b.shard),
        ("number of runs", a.runs != b.runs),
        ("format version", a.version != b.version),
    ];
    let diff: Vec<&str> = fields.iter().filter(|(_, d)| *d).map(|(n, _)| *n).collect();
    if diff.is_empty() {
        "nothing the manifest records differs".into()
    } else {
        format!("its {} differ", diff.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_round_trips_through_the_csv_crate() {
        let fields: Vec<String> = ["7", "[0.01,0,0]", "say \"hi\"", "a\nb", ""].map(String::from).to_vec();
        let line = csv_line(&fields);
        assert!(!line.contains('\n'));
        let back: Vec<String> = parse_line(&line).unwrap().iter().map(String::from).collect();
        assert_eq!(back, ["7", "[0.01,0,0]", "say \"hi\"", "a b", ""]);
    }
}
