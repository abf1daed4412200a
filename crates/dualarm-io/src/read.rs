//! Files read back from run, compare and sweep folders: each must be a
//! regular file no larger than the most such a file can hold, or the read is
//! an error naming it. A folder is the user's: a `summary.json` that is a link
//! to `/dev/zero`, a named pipe or a multi-gigabyte file is refused at once,
//! never read until memory runs out or forever.

use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The most a JSON file of a folder holds (`summary.json`, `sweep.json`, whose
/// scenario text is at most 1 MiB), bytes.
pub const MAX_JSON_BYTES: u64 = 4 << 20;

/// The most `comparison.csv` holds (1000 rows of a few kB), bytes.
pub const MAX_COMPARISON_BYTES: u64 = 64 << 20;

/// The most `journal.csv` or `results.csv` holds (10⁷ rows of under 1 kB), bytes.
pub const MAX_RESULTS_BYTES: u64 = 16 << 30;

/// The most `timeseries.csv` holds (10⁷ rows of about 1.1 kB), bytes.
pub const MAX_TIMESERIES_BYTES: u64 = 16 << 30;

/// A file of a folder that cannot be read as one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {message}")]
pub struct ReadError {
    /// The file.
    pub path: PathBuf,
    /// Why: not a regular file, too large, not readable, not UTF-8.
    pub message: String,
}

impl ReadError {
    fn at(path: &Path, message: impl Into<String>) -> Self {
        Self { path: path.to_path_buf(), message: message.into() }
    }

    /// Whether the file does not exist.
    pub fn is_not_found(&self) -> bool {
        self.message == NOT_FOUND
    }
}

const NOT_FOUND: &str = "not found";

/// Opens `path` for reading after checking that it is a regular file of at
/// most `max` bytes (following links: a link to a device is refused).
pub fn open_regular(path: &Path, max: u64) -> Result<File, ReadError> {
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => ReadError::at(path, NOT_FOUND),
        _ => ReadError::at(path, format!("cannot read: {e}")),
    })?;
    if !meta.is_file() {
        let what = if meta.is_dir() { "a folder" } else { "a device, pipe or socket" };
        return Err(ReadError::at(path, format!("is {what}, not a regular file")));
    }
    if meta.len() > max {
        return Err(ReadError::at(path, format!("holds {} bytes, more than the {max} such a file may hold", meta.len())));
    }
    File::open(path).map_err(|e| ReadError::at(path, format!("cannot read: {e}")))
}

/// The bytes of `path`, a regular file of at most `max` bytes (read with
/// that bound too, so a file that grows meanwhile is refused, not followed).
pub fn read_bytes(path: &Path, max: u64) -> Result<Vec<u8>, ReadError> {
    let file = open_regular(path, max)?;
    let mut bytes = Vec::new();
    file.take(max + 1).read_to_end(&mut bytes).map_err(|e| ReadError::at(path, format!("cannot read: {e}")))?;
    if bytes.len() as u64 > max {
        return Err(ReadError::at(path, format!("grew past the {max} bytes such a file may hold while it was read")));
    }
    Ok(bytes)
}

/// The text of `path` ([`read_bytes`]), which must be UTF-8.
pub fn read_text(path: &Path, max: u64) -> Result<String, ReadError> {
    String::from_utf8(read_bytes(path, max)?).map_err(|e| ReadError::at(path, format!("not UTF-8 text (byte {} is not valid)", e.utf8_error().valid_up_to())))
}

/// [`read_text`], None when the file does not exist.
pub fn read_text_if_present(path: &Path, max: u64) -> Result<Option<String>, ReadError> {
    match read_text(path, max) {
        Ok(t) => Ok(Some(t)),
        Err(e) if e.is_not_found() => Ok(None),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_folders_and_large_files_are_refused_naming_them() {
        let e = read_text(Path::new("/dev/zero"), 100).unwrap_err();
        assert!(e.to_string().starts_with("/dev/zero: is a device"), "{e}");
        let dir = std::env::temp_dir().join(format!("dualarm-io-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert!(read_text(&dir, 100).unwrap_err().message.contains("a folder"));
        let big = dir.join("big.json");
        std::fs::write(&big, vec![b'x'; 101]).unwrap();
        let e = read_text(&big, 100).unwrap_err();
        assert!(e.message.contains("101 bytes, more than the 100"), "{e}");
        assert_eq!(read_text_if_present(&dir.join("absent"), 100), Ok(None));
        std::fs::write(&big, b"{}").unwrap();
        assert_eq!(read_text(&big, 100).unwrap(), "{}");
        #[cfg(unix)]
        {
            let link = dir.join("link.json");
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
            assert!(read_text(&link, 100).unwrap_err().message.contains("a device"));
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
