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
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(format!("cannot read {}: {e}", path.display())),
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
