//! What ties the files of one run together: each file's size and FNV-1a
//! 64-bit digest, recorded in `summary.json` beside the run's id, so that a
//! folder holding files of two runs is recognised ([`super::verify`]).

use serde::{Deserialize, Serialize};

/// FNV-1a, 64 bits, fed as the bytes are written.
#[derive(Debug, Clone, Copy)]
pub struct Digest {
    hash: u64,
    bytes: u64,
}

impl Default for Digest {
    fn default() -> Self {
        Self::new()
    }
}

impl Digest {
    /// The digest of no bytes.
    pub fn new() -> Self {
        Self { hash: 0xcbf2_9ce4_8422_2325, bytes: 0 }
    }

    /// Takes `data` in.
    pub fn update(&mut self, data: &[u8]) {
        for b in data {
            self.hash ^= u64::from(*b);
            self.hash = self.hash.wrapping_mul(0x0100_0000_01b3);
        }
        self.bytes += data.len() as u64;
    }

    /// Size and digest.
    pub fn finish(self) -> FileDigest {
        FileDigest { bytes: self.bytes, fnv1a64: format!("{:016x}", self.hash) }
    }

    /// The digest of a whole byte string.
    pub fn of(data: &[u8]) -> FileDigest {
        let mut d = Self::new();
        d.update(data);
        d.finish()
    }
}

/// A file's size and digest, as `summary.json` records them.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileDigest {
    /// Size, bytes.
    pub bytes: u64,
    /// FNV-1a 64-bit digest, 16 hex digits.
    pub fnv1a64: String,
}

/// The digest of a file on disk, read in blocks: a regular file of at most
/// [`crate::read::MAX_TIMESERIES_BYTES`] (a link to a device is refused, not read forever).
pub fn of_file(path: &std::path::Path) -> std::io::Result<FileDigest> {
    use std::io::Read;
    let mut f = crate::read::open_regular(path, crate::read::MAX_TIMESERIES_BYTES).map_err(|e| std::io::Error::other(e.message))?;
    let mut d = Digest::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            return Ok(d.finish());
        }
        d.update(&buf[..n]);
    }
}
