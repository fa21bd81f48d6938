//! A static file server for the web page (`bemrom serve`), on std::net alone.
//!
//! It serves the repository's `www/` (the page) and `pkg/` (the wasm package the page
//! imports as `../pkg/bemrom.js`), nothing else: `/` redirects to `/www/`. The page
//! needs a server at all because browsers refuse ES modules, module workers and
//! `WebAssembly.instantiateStreaming` from `file://`, and the latter also wants the
//! `application/wasm` type. It listens on 127.0.0.1 only, one thread a connection,
//! one request a connection; paths with `..` (also percent-encoded) are refused and
//! every file is checked to lie under its directory after symlinks are resolved.

use std::io::{self, BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The directories served, by their first path segment.
pub const SERVED: [&str; 2] = ["www", "pkg"];

/// The MIME type of a file by its extension (what the page and the package contain).
pub fn mime_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase()).as_deref() {
        Some("html" | "htm") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("css") => "text/css; charset=utf-8",
        Some("json" | "map") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("ico") => "image/x-icon",
        Some("webmanifest") => "application/manifest+json",
        Some("txt" | "md") => "text/plain; charset=utf-8",
        Some("ts") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// What a request path resolves to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Route {
    /// A file to send.
    File(PathBuf),
    /// A redirect to this location (`/` → `/www/`, a directory without its slash).
    Redirect(String),
    /// An error status and its reason.
    Status(u16, &'static str),
}

/// Decodes `%XX` escapes; `None` for a malformed escape or non-UTF-8 result.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Maps a request target (path and optional query) to a file under `root`.
pub fn route(root: &Path, target: &str) -> Route {
    let path = target.split(['?', '#']).next().unwrap_or("");
    let Some(path) = percent_decode(path) else { return Route::Status(400, "Bad Request") };
    if !path.starts_with('/') || path.contains('\0') || path.contains('\\') {
        return Route::Status(400, "Bad Request");
    }
    let segments: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
    // Refused outright, not normalised: no legitimate link of the page contains them.
    if segments.iter().any(|s| *s == ".." || *s == ".") {
        return Route::Status(403, "Forbidden");
    }
    let Some(first) = segments.first() else { return Route::Redirect("/www/".into()) };
    if !SERVED.contains(first) {
        return Route::Status(404, "Not Found");
    }
    let base = root.join(first);
    let mut file = base.clone();
    for s in &segments[1..] {
        file.push(s);
    }
    if file.is_dir() {
        if !path.ends_with('/') {
            return Route::Redirect(format!("{path}/"));
        }
        file.push("index.html");
    }
    // Symlinks must not lead out of the served directory.
    match (file.canonicalize(), base.canonicalize()) {
        (Ok(f), Ok(b)) if f.starts_with(&b) && f.is_file() => Route::File(f),
        (Ok(_), Ok(_)) => Route::Status(403, "Forbidden"),
        _ => Route::Status(404, "Not Found"),
    }
}

fn respond(
    stream: &mut TcpStream,
    status: u16,
    reason: &str,
    headers: &[(&str, String)],
    body: &[u8],
    head_only: bool,
) {
    let mut head = format!("HTTP/1.1 {status} {reason}\r\n");
    for (k, v) in headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    // no-cache: the page and pkg/ change while one develops them; the browser revalidates.
    head.push_str(&format!(
        "Content-Length: {}\r\nCache-Control: no-cache\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
        body.len()
    ));
    let _ = stream.write_all(head.as_bytes());
    if !head_only {
        let _ = stream.write_all(body);
    }
    let _ = stream.flush();
}

/// Answers one request on `stream`.
pub fn handle(mut stream: TcpStream, root: &Path) {
    let _ = stream.set_read_timeout(Some(Duration::from_secs(10)));
    let Ok(read_half) = stream.try_clone() else { return };
    // The request head only (a GET has no body we need); at most 16 KiB of it.
    let mut reader = BufReader::new(read_half.take(16 * 1024));
    let mut line = String::new();
    if reader.read_line(&mut line).is_err() || line.is_empty() {
        return;
    }
    loop {
        let mut header = String::new();
        match reader.read_line(&mut header) {
            Ok(0) | Err(_) => break,
            Ok(_) if header == "\r\n" || header == "\n" => break,
            Ok(_) => {}
        }
    }
    let mut parts = line.split_whitespace();
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let head_only = method == "HEAD";
    if method != "GET" && !head_only {
        respond(&mut stream, 405, "Method Not Allowed", &[("Allow", "GET, HEAD".into())], b"", false);
        return;
    }
    match route(root, target) {
        Route::File(path) => match std::fs::read(&path) {
            Ok(body) => respond(&mut stream, 200, "OK", &[("Content-Type", mime_type(&path).into())], &body, head_only),
            Err(_) => respond(&mut stream, 404, "Not Found", &[], b"not found\n", head_only),
        },
        Route::Redirect(location) => respond(&mut stream, 302, "Found", &[("Location", location)], b"", head_only),
        Route::Status(code, reason) => {
            let body = format!("{code} {reason}\n");
            respond(&mut stream, code, reason, &[("Content-Type", "text/plain".into())], body.as_bytes(), head_only)
        }
    }
}

/// Binds 127.0.0.1:`port` (0 picks a free port).
pub fn bind(port: u16) -> io::Result<TcpListener> {
    TcpListener::bind(("127.0.0.1", port))
}

/// Serves `root`'s `www/` and `pkg/` on `listener` until the process ends, a thread a
/// connection.
pub fn run(listener: TcpListener, root: PathBuf) -> io::Result<()> {
    let root = std::sync::Arc::new(root);
    for stream in listener.incoming() {
        match stream {
            Ok(s) => {
                let root = root.clone();
                std::thread::spawn(move || handle(s, &root));
            }
            // A connection that failed before accept completed: keep serving the others.
            Err(e) => eprintln!("bemrom serve: {e}"),
        }
    }
    Ok(())
}
