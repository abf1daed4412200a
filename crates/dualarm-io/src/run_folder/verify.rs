//! A run folder read back whole or not at all: the files `summary.json`
//! lists must be the ones written with it (same size, same digest), so a
//! folder holding files of two runs is refused.

use std::collections::BTreeMap;
use std::path::Path;

use super::digest::{of_file, FileDigest};
use super::SUMMARY_FILE;

/// Checks that the files of the run folder `dir` belong to the run of its
/// `summary.json`. Folders written before runs carried digests (no `files`
/// entry), and folders without a `summary.json`, pass.
pub fn verify(dir: &Path) -> Result<(), String> {
    let path = dir.join(SUMMARY_FILE);
    let text = match crate::read::read_text_if_present(&path, crate::read::MAX_JSON_BYTES) {
        Ok(Some(t)) => t,
        Ok(None) => return Ok(()),
        Err(e) => return Err(e.to_string()),
    };
    let doc: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    let Some(files) = doc.get("files") else { return Ok(()) };
    let files: BTreeMap<String, FileDigest> = serde_json::from_value(files.clone()).map_err(|e| format!("{}: `files`: {e}", path.display()))?;
    let run = doc.get("run_id").and_then(|v| v.as_str()).unwrap_or("?");
    for (name, want) in &files {
        let file = dir.join(name);
        let got = of_file(&file, want).map_err(|e| format!("{} lists {name} of run {run}, which cannot be read: {e}", path.display()))?;
        if &got != want {
            return Err(format!(
                "{} is not the file of run {run} that {} describes ({} bytes, digest {}; expected {} bytes, digest {}): the folder mixes files of different runs",
                file.display(),
                SUMMARY_FILE,
                got.bytes,
                got.text(),
                want.bytes,
                want.text()
            ));
        }
    }
    Ok(())
}

/// The page of a folder's report (dualarm-report writes it beside its figures).
pub const REPORT_FILE: &str = "report.html";

/// Whether `name` is a file a report writes into a folder: its page, a figure
/// (PNG or SVG), or one of those half-written (`.NAME.tmp-PID.ext`).
pub fn is_report_file(name: &str) -> bool {
    name == REPORT_FILE || name.ends_with(".png") || name.ends_with(".svg")
}

/// Checks that `dir` is a run folder dualarm wrote, and nothing else: its
/// `summary.json` lists the digests of its files and they match
/// ([`verify`]), and every other entry is one a run or its report writes.
/// What `--force` may replace; the error says what is not dualarm's.
pub fn replaceable_run(dir: &Path) -> Result<(), String> {
    let summary = dir.join(SUMMARY_FILE);
    let text = crate::read::read_text_if_present(&summary, crate::read::MAX_JSON_BYTES)
        .map_err(|e| e.to_string())?
        .ok_or_else(|| format!("has no {SUMMARY_FILE}: not a run folder that dualarm wrote"))?;
    let doc: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", summary.display()))?;
    if doc.get("files").and_then(|f| f.as_object()).is_none_or(|f| f.is_empty()) {
        return Err(format!("{} lists no files with their digests: not a run folder that dualarm wrote", summary.display()));
    }
    verify(dir)?;
    let own = [SUMMARY_FILE, super::TIMESERIES_FILE, super::SCENARIO_FILE];
    for entry in std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))? {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if !(is_file && (own.contains(&name.as_str()) || is_report_file(&name))) {
            return Err(format!("holds {}, which dualarm did not write", entry.path().display()));
        }
    }
    Ok(())
}
