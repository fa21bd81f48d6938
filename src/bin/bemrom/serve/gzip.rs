//! gzip for `bemrom serve`: which requests get it, and the compressed files, made once
//! per file version and kept.
//!
//! # Contract
//!
//! * A response is compressed when its type is text, JavaScript, JSON, SVG or wasm
//!   ([`compressible`]) and the request's `Accept-Encoding` accepts `gzip` ([`accepts_gzip`],
//!   RFC 9110 §12.5.3: a `gzip` entry with q > 0, or `*` with q > 0 and no `gzip;q=0`).
//!   Such responses carry `Vary: Accept-Encoding` whether compressed or not, so that a
//!   cache keeps the two apart.
//! * The compressed body is a different representation, so it gets its own `ETag` (the
//!   file's with `-gz` added, [`gzip_etag`]) and a 304 only for that one.
//! * [`Cache`] compresses a file once per version (its identity `ETag`: size and
//!   modification time), at the best level (the wasm is compressed once and served many
//!   times), and holds at most [`Cache::MAX_BYTES`] of compressed bodies; files above
//!   [`Cache::MAX_FILE`] are sent as they are. A rebuilt `pkg/` is seen at once: its new
//!   modification time is a new version.

use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use flate2::write::GzEncoder;
use flate2::Compression;

/// Whether a response of MIME type `mime` is worth compressing (images other than SVG are
/// compressed already).
pub fn compressible(mime: &str) -> bool {
    mime.starts_with("text/")
        || mime.starts_with("application/wasm")
        || mime.starts_with("application/json")
        || mime.starts_with("application/manifest+json")
        || mime.starts_with("image/svg+xml")
}

/// Whether an `Accept-Encoding` value accepts gzip: a `gzip` (or `x-gzip`) entry with a
/// non-zero q, else a `*` with a non-zero q. Malformed q values count as 1 (lenient, as
/// browsers only send well-formed ones).
pub fn accepts_gzip(accept_encoding: Option<&str>) -> bool {
    let Some(value) = accept_encoding else { return false };
    let (mut gzip, mut star) = (None, None);
    for entry in value.split(',') {
        let mut parts = entry.split(';');
        let coding = parts.next().unwrap_or("").trim().to_ascii_lowercase();
        let q = parts
            .filter_map(|p| p.trim().strip_prefix("q=").or_else(|| p.trim().strip_prefix("Q=")))
            .find_map(|q| q.trim().parse::<f64>().ok())
            .unwrap_or(1.0);
        match coding.as_str() {
            "gzip" | "x-gzip" => gzip = Some(q > 0.0),
            "*" => star = Some(q > 0.0),
            _ => {}
        }
    }
    gzip.or(star).unwrap_or(false)
}

/// The `ETag` of the gzip representation of the file whose identity `ETag` is `etag`.
pub fn gzip_etag(etag: &str) -> String {
    match etag.strip_suffix('"') {
        Some(open) => format!("{open}-gz\""),
        None => format!("{etag}-gz"),
    }
}

/// gzip of `bytes` at the best level.
pub fn compress(bytes: &[u8]) -> Vec<u8> {
    let mut e = GzEncoder::new(Vec::with_capacity(bytes.len() / 3), Compression::best());
    e.write_all(bytes).expect("writing to a Vec cannot fail");
    e.finish().expect("writing to a Vec cannot fail")
}

/// A compressed file: the identity `ETag` of the version it was made from, and its body.
type Entry = (String, Arc<Vec<u8>>);

/// The compressed files, by path. Shared by the server's workers.
#[derive(Debug, Default)]
pub struct Cache {
    entries: Mutex<HashMap<PathBuf, Entry>>,
}

impl Cache {
    /// Files larger than this are sent uncompressed (the largest served, the wasm, is
    /// 1.4 MB; compressing costs about 0.1 s a MB once).
    pub const MAX_FILE: u64 = 16 << 20;
    /// At most this much compressed data is kept; beyond it the cache starts afresh
    /// (the page and the package need about 0.6 MB).
    pub const MAX_BYTES: usize = 64 << 20;

    /// The gzip body of the file at `path`, version `etag`, `len` bytes: from the cache,
    /// or read and compressed now (outside the lock, so other files are not held up).
    /// `None` when it is too large or cannot be read (then it is sent as it is).
    pub fn get(&self, path: &Path, etag: &str, len: u64) -> Option<Arc<Vec<u8>>> {
        if len > Self::MAX_FILE {
            return None;
        }
        if let Ok(entries) = self.entries.lock() {
            if let Some((e, body)) = entries.get(path) {
                if e == etag {
                    return Some(body.clone());
                }
            }
        }
        let bytes = std::fs::read(path).ok()?;
        // The file changed between the metadata and the read: its next request compresses it.
        if bytes.len() as u64 != len {
            return None;
        }
        let body = Arc::new(compress(&bytes));
        if let Ok(mut entries) = self.entries.lock() {
            let held: usize = entries.values().map(|(_, b)| b.len()).sum();
            if held + body.len() > Self::MAX_BYTES {
                entries.clear();
            }
            entries.insert(path.to_path_buf(), (etag.to_string(), body.clone()));
        }
        Some(body)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn reads_accept_encoding() {
        for yes in
            ["gzip", "gzip, deflate, br, zstd", "br;q=1.0, gzip;q=0.8", "*", "identity, *;q=0.5", "x-gzip", "GZIP"]
        {
            assert!(accepts_gzip(Some(yes)), "{yes}");
        }
        for no in ["", "identity", "br", "gzip;q=0", "gzip; q=0.000, br", "*;q=0", "gzip;q=0, *", "deflate"] {
            assert!(!accepts_gzip(Some(no)), "{no}");
        }
        assert!(!accepts_gzip(None));
    }

    #[test]
    fn types_and_tags() {
        for yes in ["text/html; charset=utf-8", "text/javascript; charset=utf-8", "application/wasm", "image/svg+xml"] {
            assert!(compressible(yes), "{yes}");
        }
        for no in ["image/png", "image/x-icon", "application/octet-stream"] {
            assert!(!compressible(no), "{no}");
        }
        assert_eq!(gzip_etag("\"8-1f\""), "\"8-1f-gz\"");
    }

    #[test]
    fn round_trip_and_cache() {
        let dir = std::env::temp_dir().join(format!("bemrom-gzip-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.js");
        let text = "export const x = 1;\n".repeat(500);
        std::fs::write(&path, &text).unwrap();
        let cache = Cache::default();
        let body = cache.get(&path, "\"v1\"", text.len() as u64).unwrap();
        let mut back = String::new();
        flate2::read::GzDecoder::new(&body[..]).read_to_string(&mut back).unwrap();
        assert_eq!(back, text);
        // A repeated text compresses to a small fraction of its size.
        assert!(body.len() * 20 < text.len(), "{} of {}", body.len(), text.len());
        // The same version: the same body, not compressed again.
        assert!(Arc::ptr_eq(&body, &cache.get(&path, "\"v1\"", text.len() as u64).unwrap()));
        // A new version: compressed anew.
        std::fs::write(&path, "export {}").unwrap();
        let again = cache.get(&path, "\"v2\"", 9).unwrap();
        let mut back = String::new();
        flate2::read::GzDecoder::new(&again[..]).read_to_string(&mut back).unwrap();
        assert_eq!(back, "export {}");
        // A length that is not the file's (it changed meanwhile), a file too large: none.
        assert!(cache.get(&path, "\"v3\"", 10).is_none());
        assert!(cache.get(&path, "\"v4\"", Cache::MAX_FILE + 1).is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
