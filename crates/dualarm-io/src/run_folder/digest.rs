//! What ties the files of one run together: each file's size and 64-bit
//! digest, recorded in `summary.json` beside the run's id, so that a folder
//! holding files of two runs is recognised ([`super::verify`]).
//!
//! The digest is XXH64 with seed 0 (Y. Collet's xxHash, 64-bit variant: four
//! lanes of 8-byte words, each `acc = rotl(acc + w P₂, 31) P₁`, merged, the
//! tail taken 8, 4 and 1 bytes at a time, then an avalanche), about a byte per
//! cycle faster than the size of the file matters. Folders written before it
//! carry FNV-1a 64 digests (`fnv1a64`), which [`of_file`] still computes for them.

use serde::{Deserialize, Serialize};

const P1: u64 = 0x9E37_79B1_85EB_CA87;
const P2: u64 = 0xC2B2_AE3D_27D4_EB4F;
const P3: u64 = 0x1656_67B1_9E37_79F9;
const P4: u64 = 0x85EB_CA77_C2B2_AE63;
const P5: u64 = 0x27D4_EB2F_1656_67C5;

#[inline(always)]
fn round(acc: u64, word: u64) -> u64 {
    acc.wrapping_add(word.wrapping_mul(P2)).rotate_left(31).wrapping_mul(P1)
}

#[inline(always)]
fn merge(h: u64, lane: u64) -> u64 {
    (h ^ round(0, lane)).wrapping_mul(P1).wrapping_add(P4)
}

#[inline(always)]
fn word(b: &[u8]) -> u64 {
    u64::from_le_bytes(b[..8].try_into().expect("8 bytes"))
}

/// XXH64 (seed 0), fed as the bytes are written.
#[derive(Debug, Clone, Copy)]
pub struct Digest {
    lanes: [u64; 4],
    /// Bytes not yet taken into a lane (fewer than 32).
    pending: [u8; 32],
    pending_len: usize,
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
        Self { lanes: [P1.wrapping_add(P2), P2, 0, 0u64.wrapping_sub(P1)], pending: [0; 32], pending_len: 0, bytes: 0 }
    }

    #[inline(always)]
    fn stripe(&mut self, s: &[u8]) {
        for (l, lane) in self.lanes.iter_mut().enumerate() {
            *lane = round(*lane, word(&s[8 * l..]));
        }
    }

    /// Takes `data` in.
    pub fn update(&mut self, mut data: &[u8]) {
        self.bytes += data.len() as u64;
        if self.pending_len > 0 {
            let take = (32 - self.pending_len).min(data.len());
            self.pending[self.pending_len..self.pending_len + take].copy_from_slice(&data[..take]);
            self.pending_len += take;
            data = &data[take..];
            if self.pending_len < 32 {
                return;
            }
            let p = self.pending;
            self.stripe(&p);
            self.pending_len = 0;
        }
        let mut stripes = data.chunks_exact(32);
        for s in &mut stripes {
            self.stripe(s);
        }
        let rest = stripes.remainder();
        self.pending[..rest.len()].copy_from_slice(rest);
        self.pending_len = rest.len();
    }

    /// The 64-bit digest of the bytes so far.
    pub fn value(&self) -> u64 {
        let [v1, v2, v3, v4] = self.lanes;
        let mut h = if self.bytes >= 32 {
            let h = v1.rotate_left(1).wrapping_add(v2.rotate_left(7)).wrapping_add(v3.rotate_left(12)).wrapping_add(v4.rotate_left(18));
            [v1, v2, v3, v4].into_iter().fold(h, merge)
        } else {
            P5
        };
        h = h.wrapping_add(self.bytes);
        let mut tail = &self.pending[..self.pending_len];
        while tail.len() >= 8 {
            h = (h ^ round(0, word(tail))).rotate_left(27).wrapping_mul(P1).wrapping_add(P4);
            tail = &tail[8..];
        }
        if tail.len() >= 4 {
            let w = u64::from(u32::from_le_bytes(tail[..4].try_into().expect("4 bytes")));
            h = (h ^ w.wrapping_mul(P1)).rotate_left(23).wrapping_mul(P2).wrapping_add(P3);
            tail = &tail[4..];
        }
        for b in tail {
            h = (h ^ u64::from(*b).wrapping_mul(P5)).rotate_left(11).wrapping_mul(P1);
        }
        h ^= h >> 33;
        h = h.wrapping_mul(P2);
        h ^= h >> 29;
        h = h.wrapping_mul(P3);
        h ^ (h >> 32)
    }

    /// Size and digest.
    pub fn finish(self) -> FileDigest {
        FileDigest { bytes: self.bytes, xxh64: Some(format!("{:016x}", self.value())), fnv1a64: None }
    }

    /// The digest of a whole byte string.
    pub fn of(data: &[u8]) -> FileDigest {
        let mut d = Self::new();
        d.update(data);
        d.finish()
    }
}

/// FNV-1a 64, the digest of folders written before XXH64.
#[derive(Debug, Clone, Copy)]
struct Fnv1a(u64);

impl Fnv1a {
    fn update(&mut self, data: &[u8]) {
        for b in data {
            self.0 = (self.0 ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// A file's size and digest, as `summary.json` records them: `xxh64`, or
/// `fnv1a64` in a folder written before it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileDigest {
    /// Size, bytes.
    pub bytes: u64,
    /// XXH64 (seed 0), 16 hex digits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub xxh64: Option<String>,
    /// FNV-1a 64, 16 hex digits (older folders).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fnv1a64: Option<String>,
}

impl FileDigest {
    /// The digest's text, whichever kind it is ("none" when it has neither).
    pub fn text(&self) -> &str {
        self.xxh64.as_deref().or(self.fnv1a64.as_deref()).unwrap_or("none")
    }
}

/// The digest of a file on disk, read in blocks, of the kind `like` holds
/// (XXH64, or FNV-1a 64 for an older folder's entry): a regular file of at most
/// [`crate::read::MAX_TIMESERIES_BYTES`] (a link to a device is refused, not read forever).
pub fn of_file(path: &std::path::Path, like: &FileDigest) -> std::io::Result<FileDigest> {
    use std::io::Read;
    let legacy = like.xxh64.is_none() && like.fnv1a64.is_some();
    let mut f = crate::read::open_regular(path, crate::read::MAX_TIMESERIES_BYTES).map_err(|e| std::io::Error::other(e.message))?;
    let (mut d, mut fnv, mut bytes) = (Digest::new(), Fnv1a(0xcbf2_9ce4_8422_2325), 0u64);
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            break;
        }
        bytes += n as u64;
        if legacy {
            fnv.update(&buf[..n]);
        } else {
            d.update(&buf[..n]);
        }
    }
    Ok(if legacy { FileDigest { bytes, xxh64: None, fnv1a64: Some(format!("{:016x}", fnv.0)) } } else { d.finish() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xxh64_of_the_published_vectors() {
        let vectors: [(&[u8], u64); 5] = [
            (b"", 0xEF46_DB37_51D8_E999),
            (b"a", 0xD24E_C4F1_A98C_6E5B),
            (b"abc", 0x44BC_2CF5_AD77_0999),
            (b"12345678901234567890123456789012", 0x40FD_1AA5_2D98_274C),
            (b"The quick brown fox jumps over the lazy dog", 0x0B24_2D36_1FDA_71BC),
        ];
        for (data, want) in vectors {
            let mut d = Digest::new();
            d.update(data);
            assert_eq!(d.value(), want, "{:?}", std::str::from_utf8(data));
        }
    }

    #[test]
    fn fed_in_pieces_it_is_the_digest_of_the_whole() {
        let data: Vec<u8> = (0..5000u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8).collect();
        let whole = Digest::of(&data);
        for piece in [1, 3, 7, 31, 32, 33, 64, 1000] {
            let mut d = Digest::new();
            for c in data.chunks(piece) {
                d.update(c);
            }
            assert_eq!(d.finish(), whole, "pieces of {piece}");
        }
        assert_ne!(Digest::of(&data[1..]), whole);
    }

    #[test]
    fn an_older_folder_s_fnv1a_digest_is_computed_as_it_was() {
        let dir = std::env::temp_dir().join(format!("dualarm-digest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("f");
        std::fs::write(&path, b"a").unwrap();
        // FNV-1a 64 of "a": 0xaf63dc4c8601ec8c (the published vector)
        let old = FileDigest { bytes: 1, xxh64: None, fnv1a64: Some("0".into()) };
        assert_eq!(of_file(&path, &old).unwrap().fnv1a64.as_deref(), Some("af63dc4c8601ec8c"));
        let new = of_file(&path, &Digest::of(b"a")).unwrap();
        assert_eq!(new, Digest::of(b"a"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
