//! `timeseries.csv` written as the run goes: the header
//! [`dualarm::record::COLUMNS`] names, then one row per recorded sample, each
//! value in its shortest round-trip form and the time as the step count times
//! the step ([`super::number`]; the same scenario gives the same bytes). Rows
//! are formatted straight into one buffer, which goes to disk (and into the
//! file's digest) whenever it fills: memory does not grow with the run.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use dualarm::record::{column_names, Sample};

use super::digest::{Digest, FileDigest};
use super::number::{write_f64, StepTime};

/// Bytes gathered before they go to disk.
const BUFFER: usize = 1 << 16;
/// Room one row may take (71 values of at most 24 bytes, and the separators).
const ROW_ROOM: usize = 4096;

/// A `timeseries.csv` being written.
#[derive(Debug)]
pub struct TimeseriesWriter {
    file: File,
    buf: Vec<u8>,
    digest: Digest,
    rows: usize,
    clock: Option<StepTime>,
}

impl TimeseriesWriter {
    /// Creates `path` and writes the header; `step` is the time between
    /// samples before recording, s (`sim.dt`, or the control period: the `t`
    /// column prints `k × step`; None or a step that is not positive: `t` as any value).
    pub fn create(path: &Path, step: Option<f64>) -> std::io::Result<Self> {
        let mut w =
            Self { file: File::create(path)?, buf: Vec::with_capacity(BUFFER + ROW_ROOM), digest: Digest::new(), rows: 0, clock: step.and_then(StepTime::new) };
        w.buf.extend_from_slice(column_names().collect::<Vec<_>>().join(",").as_bytes());
        w.buf.push(b'\n');
        Ok(w)
    }

    /// Appends one row.
    pub fn write(&mut self, s: &Sample) -> std::io::Result<()> {
        let [t, rest @ ..] = &s.0;
        match &self.clock {
            Some(c) => c.write(&mut self.buf, *t),
            None => write_f64(&mut self.buf, *t),
        }
        for v in rest {
            self.buf.push(b',');
            write_f64(&mut self.buf, *v);
        }
        self.buf.push(b'\n');
        self.rows += 1;
        if self.buf.len() >= BUFFER {
            self.flush_buffer()?;
        }
        Ok(())
    }

    fn flush_buffer(&mut self) -> std::io::Result<()> {
        self.digest.update(&self.buf);
        self.file.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }

    /// Rows written so far (the header not counted).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Flushes to disk; the file's size and digest.
    pub fn finish(mut self) -> std::io::Result<FileDigest> {
        self.flush_buffer()?;
        self.file.sync_all()?;
        Ok(self.digest.finish())
    }
}
