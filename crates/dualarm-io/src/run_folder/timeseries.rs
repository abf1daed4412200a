//! `timeseries.csv` written as the run goes: the header
//! [`dualarm::record::COLUMNS`] names, then one row per recorded sample, each value
//! in Rust's shortest round-trip `{}` form (the same scenario gives the same
//! bytes). Rows go to disk through a buffer: memory does not grow with the run.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use dualarm::record::{column_names, Sample};

use super::digest::{Digest, FileDigest};

/// A `timeseries.csv` being written.
#[derive(Debug)]
pub struct TimeseriesWriter {
    out: BufWriter<File>,
    line: Vec<u8>,
    digest: Digest,
    rows: usize,
}

impl TimeseriesWriter {
    /// Creates `path` and writes the header.
    pub fn create(path: &Path) -> std::io::Result<Self> {
        let mut w = Self { out: BufWriter::with_capacity(1 << 16, File::create(path)?), line: Vec::with_capacity(2048), digest: Digest::new(), rows: 0 };
        w.line.extend_from_slice(column_names().collect::<Vec<_>>().join(",").as_bytes());
        w.line.push(b'\n');
        w.flush_line()?;
        Ok(w)
    }

    /// Appends one row.
    pub fn write(&mut self, s: &Sample) -> std::io::Result<()> {
        for (i, v) in s.0.iter().enumerate() {
            if i > 0 {
                self.line.push(b',');
            }
            write!(self.line, "{v}")?;
        }
        self.line.push(b'\n');
        self.rows += 1;
        self.flush_line()
    }

    fn flush_line(&mut self) -> std::io::Result<()> {
        self.digest.update(&self.line);
        self.out.write_all(&self.line)?;
        self.line.clear();
        Ok(())
    }

    /// Rows written so far (the header not counted).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Flushes to disk; the file's size and digest.
    pub fn finish(self) -> std::io::Result<FileDigest> {
        let digest = self.digest.finish();
        self.out.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        Ok(digest)
    }
}
