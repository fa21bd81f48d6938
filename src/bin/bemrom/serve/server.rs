//! A static file server for the web page (`bemrom serve`), on std::net alone.
//!
//! It serves the repository's `www/` (the page) and `pkg/` (the wasm package the page
//! imports as `../pkg/bemrom.js`), nothing else: `/` redirects to `/www/`. The page
//! needs a server at all because browsers refuse ES modules, module workers and
//! `WebAssembly.instantiateStreaming` from `file://`, and the latter also wants the
//! `application/wasm` type. It compiles for wasm32, where binding fails at run time.
//!
//! # Contract
//!
//! * It listens on 127.0.0.1 only and answers `GET` and `HEAD`, one request a
//!   connection (`Connection: close`); other methods get 405 with `Allow: GET, HEAD`.
//! * Every request gets an answer unless the client leaves first: 400 unless the head is
//!   an ASCII `METHOD /path HTTP/1.x` line and `name: value` lines in UTF-8 ([`scan_head`],
//!   [`parse_head`]), 414, 431, 408 (the deadline passed), 505, 503 (all workers busy and
//!   the queue full).
//! * Paths: `.` and `..` segments (also percent-encoded) get 403, any other segment
//!   starting with `.` (dotfiles, `.git/`) 404, and a file must lie under its directory
//!   after symlinks are resolved. A directory without its slash redirects (302) to a
//!   `Location` rebuilt from the decoded segments and percent-escaped: it starts with one
//!   `/` (never a protocol-relative `//host`) and holds only URL-safe ASCII.
//! * Files carry an `ETag` (size and modification time) and `Last-Modified`, and
//!   `If-None-Match` / `If-Modified-Since` get 304. Text, JavaScript, JSON, SVG and wasm
//!   are sent gzip-compressed where `Accept-Encoding` allows it, with their own `ETag`
//!   and `Vary: Accept-Encoding`, compressed once per file version ([`gzip`]). `Cache-Control: no-cache` on all of
//!   them: the names are not content-hashed and `pkg/bemrom.js` must match
//!   `pkg/bemrom_bg.wasm`, so the browser revalidates every time and a 304 keeps that cheap.
//! * HTML gets [`PAGE_CSP`] and [`FRAME_ANCESTORS`] as a `Content-Security-Policy`
//!   header; JavaScript gets [`PAGE_CSP`] alone, because a worker's policy comes from its
//!   script's response, not from the page's meta tag (a page of another origin importing
//!   `pkg/bemrom.js` is unaffected: a script's policy means nothing outside a worker).
//!   Every response has `X-Content-Type-Options: nosniff`.
//!
//! # Limits ([`Limits::default`]) and why
//!
//! * 8 worker threads: a browser opens at most 6 connections to one host, so a page
//!   loads in parallel with room to spare; more would only let a hostile client hold more.
//! * A queue of 32 accepted connections waiting for a worker; beyond it a connection
//!   gets 503 at once from the accepting thread and is closed. So threads and open
//!   descriptors are bounded (8 + 32 sockets, one descriptor each).
//! * 10 s for the whole request head, however slowly it trickles in (a timeout per read
//!   would let one byte every 9 s hold a thread forever); a browser sends its head in
//!   one packet. 30 s to send the whole response (the 1.4 MB wasm takes milliseconds on
//!   loopback). So a worker is held at most 10 + 30 + 1 s (the linger below).
//! * A request line of 8 KiB, including its CRLF (RFC 9112 asks for at least 8000
//!   octets; the page keeps its inputs in the fragment, which is never sent), else 414;
//!   a head of 32 KiB (cookies for 127.0.0.1 are shared by every local server, on any
//!   port), else 431.
//! * After a response it shuts its sending side and discards at most 1 MiB for at most
//!   1 s, so that a client still sending a body (a 10 MB PUT) reads the answer before the
//!   close: closing a socket with unread data sends a reset.
//! * A failing `accept` (EMFILE when descriptors run out) sleeps 5 ms, doubling to 1 s,
//!   and is logged at most once a minute, with the count since the last line.
//!
//! `docs/server.md` says the same for users.

use std::io::{self, Read, Write};
use std::net::{Shutdown, TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, TrySendError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, UNIX_EPOCH};

use super::gzip;

/// The directories served, by their first path segment.
pub const SERVED: [&str; 2] = ["www", "pkg"];

/// The calculator page's Content-Security-Policy: the `content` of the `<meta
/// http-equiv="Content-Security-Policy">` in `www/index.html`, sent as a header too (a
/// test checks the two agree; change both together).
pub const PAGE_CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self'; \
style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; \
form-action 'none'";

/// What a meta tag cannot carry, added to [`PAGE_CSP`] for HTML: who may frame the page.
pub const FRAME_ANCESTORS: &str = "frame-ancestors 'self'";

/// The server's bounds; [`Limits::default`] is what `bemrom serve` uses (the module
/// documentation says why), tests pass smaller ones.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Limits {
    /// Worker threads, each answering one connection at a time (at least 1).
    pub workers: usize,
    /// Accepted connections waiting for a worker; more get 503.
    pub queue: usize,
    /// Time for the whole request head, from when a worker takes the connection; then 408.
    pub head_deadline: Duration,
    /// Time to send the whole response.
    pub send_deadline: Duration,
    /// After the response, how long unread input is discarded before the close.
    pub linger: Duration,
    /// The longest request line, CRLF included; longer gets 414.
    pub max_line: usize,
    /// The largest request head, blank line included; larger gets 431.
    pub max_head: usize,
    /// At most this much unread input (a body) is discarded before the close.
    pub max_discard: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            workers: 8,
            queue: 32,
            head_deadline: Duration::from_secs(10),
            send_deadline: Duration::from_secs(30),
            linger: Duration::from_secs(1),
            max_line: 8 * 1024,
            max_head: 32 * 1024,
            max_discard: 1024 * 1024,
        }
    }
}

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

/// A status code and its reason phrase.
pub type Status = (u16, &'static str);

const BAD_REQUEST: Status = (400, "Bad Request");

/// What [`scan_head`] finds in the bytes received so far.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Head {
    /// More bytes are needed.
    Incomplete,
    /// The head is complete: its length, the blank line included.
    Complete(usize),
    /// Refused before it is complete: 400 (the request line cannot be one), 414, 431.
    Refused(Status),
}

/// Looks at the start of a request: is its head complete, too long, or not a request
/// line at all (a byte outside printable ASCII before the first LF)? Lines may end in
/// CRLF or LF. `from`: how many bytes of `buf` an earlier call found [`Head::Incomplete`]
/// (0 to look at all of it), so that a head arriving a byte at a time costs linear time.
pub fn scan_head(buf: &[u8], from: usize, max_line: usize, max_head: usize) -> Head {
    let from = from.min(buf.len());
    if !buf[..from].contains(&b'\n') {
        let newline = buf[from..].iter().position(|&b| b == b'\n').map(|i| i + from);
        let line = &buf[from..newline.unwrap_or(buf.len())];
        if line.iter().any(|&b| !(b.is_ascii_graphic() || b == b' ' || b == b'\r')) {
            return Head::Refused(BAD_REQUEST);
        }
        if newline.map_or(buf.len() >= max_line, |i| i + 1 > max_line) {
            return Head::Refused((414, "URI Too Long"));
        }
    }
    // A blank line ends the head; one may straddle `from`.
    let end = (from.saturating_sub(2)..buf.len()).find_map(|i| match &buf[i..] {
        [b'\n', b'\n', ..] => Some(i + 2),
        [b'\n', b'\r', b'\n', ..] => Some(i + 3),
        _ => None,
    });
    match end {
        Some(n) if n <= max_head => Head::Complete(n),
        None if buf.len() <= max_head => Head::Incomplete,
        _ => Head::Refused((431, "Request Header Fields Too Large")),
    }
}

/// A parsed request head.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Request {
    /// The method, as sent (methods are case-sensitive).
    pub method: String,
    /// The request target: an absolute path and optional query, printable ASCII.
    pub target: String,
    /// The header fields in order, names lower-cased, values without surrounding blanks.
    pub headers: Vec<(String, String)>,
}

impl Request {
    /// The first value of the header `name` (lower-case).
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_str())
    }
}

/// A token character (RFC 9110 §5.6.2): what methods and header names are made of.
fn is_tchar(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b"!#$%&'*+-.^_`|~".contains(&b)
}

/// Parses a complete head (as [`scan_head`] delimits it): `METHOD SP /target SP
/// HTTP/1.x`, then `name: value` lines. Anything else is refused: 400, or 505 for
/// another HTTP version. No allocation beyond the result; the input is already bounded.
pub fn parse_head(head: &[u8]) -> Result<Request, Status> {
    let text = std::str::from_utf8(head).map_err(|_| BAD_REQUEST)?;
    let mut lines = text.split('\n').map(|l| l.strip_suffix('\r').unwrap_or(l));
    let mut parts = lines.next().unwrap_or("").split(' ');
    let (Some(method), Some(target), Some(version), None) = (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(BAD_REQUEST);
    };
    if method.is_empty() || !method.bytes().all(is_tchar) {
        return Err(BAD_REQUEST);
    }
    // Origin form only: no `*`, no absolute URL (this is not a proxy).
    if !target.starts_with('/') || !target.bytes().all(|b| b.is_ascii_graphic()) {
        return Err(BAD_REQUEST);
    }
    match version.strip_prefix("HTTP/").map(str::as_bytes) {
        Some(b"1.0" | b"1.1") => {}
        Some([major, b'.', minor]) if major.is_ascii_digit() && minor.is_ascii_digit() => {
            return Err((505, "HTTP Version Not Supported"))
        }
        _ => return Err(BAD_REQUEST),
    }
    let mut headers = Vec::new();
    for line in lines.filter(|l| !l.is_empty()) {
        // A name of token characters right before the colon: this also refuses obsolete
        // line folding (a leading blank) and a blank before the colon (RFC 9112 §5.1).
        let (name, value) = line.split_once(':').ok_or(BAD_REQUEST)?;
        let value = value.trim_matches([' ', '\t']);
        if name.is_empty() || !name.bytes().all(is_tchar) || value.chars().any(|c| c.is_control() && c != '\t') {
            return Err(BAD_REQUEST);
        }
        headers.push((name.to_ascii_lowercase(), value.to_string()));
    }
    Ok(Request { method: method.into(), target: target.into(), headers })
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

/// Appends `bytes` to `out`, percent-escaping all but RFC 3986's unreserved characters
/// and the sub-delimiters, `:` and `@` (a path segment's `pchar`); in a query also `/`,
/// `?` and escapes already there.
fn escape_into(out: &mut String, bytes: &[u8], query: bool) {
    let hex = |i: usize| bytes.get(i).is_some_and(u8::is_ascii_hexdigit);
    for (i, &b) in bytes.iter().enumerate() {
        let keep = b.is_ascii_alphanumeric()
            || b"-._~!$&'()*+,;=:@".contains(&b)
            || (query && (b == b'/' || b == b'?' || (b == b'%' && hex(i + 1) && hex(i + 2))));
        if keep {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
}

/// The redirect to a directory's slash: one leading `/`, the decoded segments escaped
/// again, the query kept.
fn directory_location(segments: &[&str], query: Option<&str>) -> String {
    let mut out = String::new();
    for s in segments {
        out.push('/');
        escape_into(&mut out, s.as_bytes(), false);
    }
    out.push('/');
    if let Some(q) = query {
        out.push('?');
        escape_into(&mut out, q.as_bytes(), true);
    }
    out
}

/// Maps a request target (path and optional query) to a file under `root`.
pub fn route(root: &Path, target: &str) -> Route {
    let target = target.split('#').next().unwrap_or("");
    let (path, query) = match target.split_once('?') {
        Some((p, q)) => (p, Some(q)),
        None => (target, None),
    };
    let Some(path) = percent_decode(path) else { return Route::Status(400, "Bad Request") };
    if !path.starts_with('/') || path.chars().any(char::is_control) || path.contains('\\') {
        return Route::Status(400, "Bad Request");
    }
    let segments: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
    // Refused outright, not normalised: no legitimate link of the page contains them.
    if segments.iter().any(|s| *s == ".." || *s == ".") {
        return Route::Status(403, "Forbidden");
    }
    if segments.iter().any(|s| s.starts_with('.')) {
        return Route::Status(404, "Not Found");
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
            return Route::Redirect(directory_location(&segments, query));
        }
        file.push("index.html");
    }
    // Symlinks must not lead out of the served directory, nor into a dotfile.
    match (file.canonicalize(), base.canonicalize()) {
        (Ok(f), Ok(b)) if f.starts_with(&b) && f.is_file() => {
            let mut inside = f.strip_prefix(&b).into_iter().flat_map(Path::components);
            if inside.any(|c| c.as_os_str().to_string_lossy().starts_with('.')) {
                Route::Status(404, "Not Found")
            } else {
                Route::File(f)
            }
        }
        (Ok(_), Ok(_)) => Route::Status(403, "Forbidden"),
        _ => Route::Status(404, "Not Found"),
    }
}

const WEEKDAYS: [&str; 7] = ["Thu", "Fri", "Sat", "Sun", "Mon", "Tue", "Wed"]; // 1970-01-01 was a Thursday
const MONTHS: [&str; 12] = ["Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"];

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's `days_from_civil`).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let (era, yoe) = (y.div_euclid(400), y.rem_euclid(400));
    let doy = (153 * ((m + 9) % 12) + 2) / 5 + d - 1;
    era * 146_097 + yoe * 365 + yoe / 4 - yoe / 100 + doy - 719_468
}

/// The HTTP date (IMF-fixdate, RFC 9110 §5.6.7) of `secs` since the Unix epoch.
pub fn http_date(secs: u64) -> String {
    let (days, t) = ((secs / 86_400) as i64, secs % 86_400);
    // Hinnant's `civil_from_days`.
    let z = days + 719_468;
    let (era, doe) = (z.div_euclid(146_097), z.rem_euclid(146_097));
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let (d, m) = (doy - (153 * mp + 2) / 5 + 1, if mp < 10 { mp + 3 } else { mp - 9 });
    let y = yoe + era * 400 + i64::from(m <= 2);
    let (wd, mon) = (WEEKDAYS[days.rem_euclid(7) as usize], MONTHS[m as usize - 1]);
    format!("{wd}, {d:02} {mon} {y} {:02}:{:02}:{:02} GMT", t / 3600, t / 60 % 60, t % 60)
}

/// Seconds since the Unix epoch of an IMF-fixdate; `None` for anything else (the
/// obsolete formats too: a client echoes our `Last-Modified`, and an unreadable
/// `If-Modified-Since` only costs a full response).
pub fn parse_http_date(s: &str) -> Option<u64> {
    let num =
        |s: &str, len: usize| (s.len() == len && s.bytes().all(|b| b.is_ascii_digit())).then(|| s.parse().ok())?;
    let mut f = s.split(' ');
    let (wd, d, mon, y, hms, gmt) = (f.next()?, f.next()?, f.next()?, f.next()?, f.next()?, f.next()?);
    if f.next().is_some() || gmt != "GMT" || !WEEKDAYS.iter().any(|w| wd.strip_suffix(',') == Some(w)) {
        return None;
    }
    let m = MONTHS.iter().position(|x| *x == mon)? as i64 + 1;
    let (d, y): (i64, i64) = (num(d, 2)?, num(y, 4)?);
    let mut t = hms.split(':');
    let (h, mi, sec): (i64, i64, i64) = (num(t.next()?, 2)?, num(t.next()?, 2)?, num(t.next()?, 2)?);
    if t.next().is_some() || !(1..=31).contains(&d) || h > 23 || mi > 59 || sec > 60 {
        return None;
    }
    u64::try_from(days_from_civil(y, m, d) * 86_400 + h * 3600 + mi * 60 + sec).ok()
}

/// Whether the client's copy is current: `If-None-Match` against `etag` (weak
/// comparison, `*` matches), else `If-Modified-Since` against `modified` (seconds).
pub fn not_modified(req: &Request, etag: Option<&str>, modified: Option<u64>) -> bool {
    if let Some(list) = req.header("if-none-match") {
        let opaque = |t: &str| t.trim().trim_start_matches("W/").to_string();
        return list.split(',').any(|t| t.trim() == "*" || etag.is_some_and(|e| opaque(t) == opaque(e)));
    }
    match (req.header("if-modified-since").and_then(parse_http_date), modified) {
        (Some(since), Some(m)) => m <= since,
        _ => false,
    }
}

/// A response's body.
enum Body {
    Empty,
    Text(String),
    File(std::fs::File, u64),
    /// A compressed file, from the [`gzip::Cache`].
    Shared(Arc<Vec<u8>>),
}

/// A response, before it is written.
struct Response {
    status: Status,
    headers: Vec<(&'static str, String)>,
    body: Body,
}

fn status_response((code, reason): Status) -> Response {
    let headers = vec![("Content-Type", "text/plain; charset=utf-8".to_string())];
    Response { status: (code, reason), headers, body: Body::Text(format!("{code} {reason}\n")) }
}

/// The response to a parsed request; compressed bodies come from `cache`.
fn respond(req: &Request, root: &Path, cache: &gzip::Cache) -> Response {
    if req.method != "GET" && req.method != "HEAD" {
        let mut r = status_response((405, "Method Not Allowed"));
        r.headers.push(("Allow", "GET, HEAD".into()));
        return r;
    }
    let path = match route(root, &req.target) {
        Route::File(path) => path,
        Route::Redirect(location) => {
            return Response { status: (302, "Found"), headers: vec![("Location", location)], body: Body::Empty }
        }
        Route::Status(code, reason) => return status_response((code, reason)),
    };
    let Ok((file, meta)) = std::fs::File::open(&path).and_then(|f| f.metadata().map(|m| (f, m))) else {
        return status_response((404, "Not Found"));
    };
    let mime = mime_type(&path);
    let mut headers = vec![("Content-Type", mime.to_string()), ("Cache-Control", "no-cache".to_string())];
    let modified = meta.modified().ok().and_then(|t| t.duration_since(UNIX_EPOCH).ok());
    let etag = modified.map(|m| format!("\"{:x}-{:x}\"", meta.len(), m.as_nanos()));
    if let (Some(m), Some(e)) = (modified, &etag) {
        headers.push(("ETag", e.clone()));
        headers.push(("Last-Modified", http_date(m.as_secs())));
    }
    if mime.starts_with("text/html") {
        headers.push(("Content-Security-Policy", format!("{PAGE_CSP}; {FRAME_ANCESTORS}")));
    } else if mime.starts_with("text/javascript") {
        headers.push(("Content-Security-Policy", PAGE_CSP.into()));
    }
    // gzip where the client takes it: another representation, so its own ETag, and Vary
    // on both representations so that a cache keeps them apart. A 304 needs no body, so
    // the compression waits until a 200 needs it.
    let mut gzip_etag = None;
    if gzip::compressible(mime) {
        headers.push(("Vary", "Accept-Encoding".into()));
        if gzip::accepts_gzip(req.header("accept-encoding")) && meta.len() <= gzip::Cache::MAX_FILE {
            gzip_etag = etag.as_deref().map(gzip::gzip_etag);
        }
    }
    let set_etag = |headers: &mut Vec<(&'static str, String)>, tag: &str| {
        for h in headers.iter_mut().filter(|(k, _)| *k == "ETag") {
            h.1 = tag.to_string();
        }
    };
    if let Some(tag) = &gzip_etag {
        set_etag(&mut headers, tag);
    }
    if not_modified(req, gzip_etag.as_deref().or(etag.as_deref()), modified.map(|m| m.as_secs())) {
        return Response { status: (304, "Not Modified"), headers, body: Body::Empty };
    }
    let compressed = gzip_etag.as_ref().zip(etag.as_deref()).and_then(|(_, e)| cache.get(&path, e, meta.len()));
    let body = match compressed {
        Some(b) => {
            headers.push(("Content-Encoding", "gzip".into()));
            Body::Shared(b)
        }
        None => {
            // Unreadable or changed meanwhile: sent as it is, under its own tag.
            if let Some(e) = &etag {
                set_etag(&mut headers, e);
            }
            Body::File(file, meta.len())
        }
    };
    Response { status: (200, "OK"), headers, body }
}

/// Time left before `deadline`, `None` once it has passed.
fn remaining(deadline: Instant) -> Option<Duration> {
    deadline.checked_duration_since(Instant::now()).filter(|d| !d.is_zero())
}

/// Reads the request head within `limits.head_deadline`: the head's bytes, or the
/// refusal to send (`None`: the client left or the socket failed; nothing to answer).
fn read_head(mut stream: &TcpStream, limits: &Limits) -> Result<Vec<u8>, Option<Status>> {
    let deadline = Instant::now() + limits.head_deadline;
    let mut buf = Vec::new();
    let mut chunk = [0u8; 4096];
    loop {
        let left = remaining(deadline).ok_or(Some((408, "Request Timeout")))?;
        stream.set_read_timeout(Some(left)).map_err(|_| None)?;
        // Never more than one byte past the limit: enough to know it is exceeded.
        let room = (limits.max_head + 1 - buf.len()).min(chunk.len());
        let n = match stream.read(&mut chunk[..room]) {
            Ok(0) if buf.is_empty() => return Err(None),
            Ok(0) => return Err(Some(BAD_REQUEST)), // the client stopped mid-head
            Ok(n) => n,
            Err(e) if matches!(e.kind(), io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut) => continue,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(_) => return Err(None),
        };
        let from = buf.len();
        buf.extend_from_slice(&chunk[..n]);
        match scan_head(&buf, from, limits.max_line, limits.max_head) {
            Head::Incomplete => {}
            Head::Complete(len) => {
                buf.truncate(len);
                return Ok(buf);
            }
            Head::Refused(status) => return Err(Some(status)),
        }
    }
}

/// Writes all of `bytes` before `deadline`.
fn write_by(mut stream: &TcpStream, mut bytes: &[u8], deadline: Instant) -> io::Result<()> {
    while !bytes.is_empty() {
        stream.set_write_timeout(Some(remaining(deadline).ok_or(io::ErrorKind::TimedOut)?))?;
        match stream.write(bytes) {
            Ok(0) => return Err(io::ErrorKind::WriteZero.into()),
            Ok(n) => bytes = &bytes[n..],
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

/// Sends `response` before `deadline` (the head only for HEAD and 304).
fn send(stream: &TcpStream, response: Response, head_only: bool, deadline: Instant) -> io::Result<()> {
    let (code, reason) = response.status;
    let mut head = format!("HTTP/1.1 {code} {reason}\r\n");
    for (k, v) in &response.headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    let length = match &response.body {
        Body::Empty => 0,
        Body::Text(t) => t.len() as u64,
        Body::File(_, n) => *n,
        Body::Shared(b) => b.len() as u64,
    };
    if code != 304 {
        head.push_str(&format!("Content-Length: {length}\r\n"));
    }
    head.push_str("X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n");
    if head_only || code == 304 {
        return write_by(stream, head.as_bytes(), deadline);
    }
    match response.body {
        Body::Empty => write_by(stream, head.as_bytes(), deadline),
        Body::Text(t) => write_by(stream, (head + &t).as_bytes(), deadline),
        Body::Shared(b) => write_by(stream, head.as_bytes(), deadline).and_then(|()| write_by(stream, &b, deadline)),
        Body::File(file, n) => {
            write_by(stream, head.as_bytes(), deadline)?;
            let (mut file, mut buf) = (file.take(n), vec![0u8; 64 * 1024]);
            loop {
                match file.read(&mut buf)? {
                    0 => return Ok(()),
                    k => write_by(stream, &buf[..k], deadline)?,
                }
            }
        }
    }
}

/// Ends a connection after its response: shuts the sending side (the client sees the
/// end of the response), then discards what the client still sends, within
/// `limits.linger` and `limits.max_discard`, so that the close sends no reset before
/// the client has read the answer.
fn finish(mut stream: &TcpStream, limits: &Limits) {
    let _ = stream.shutdown(Shutdown::Write);
    let deadline = Instant::now() + limits.linger;
    let (mut left, mut buf) = (limits.max_discard, [0u8; 16 * 1024]);
    while left > 0 {
        let Some(t) = remaining(deadline) else { return };
        if stream.set_read_timeout(Some(t)).is_err() {
            return;
        }
        match stream.read(&mut buf[..left.min(16 * 1024)]) {
            Ok(0) => return,
            Ok(n) => left -= n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(_) => return,
        }
    }
}

/// Answers one connection: reads and parses its request, sends the response (compressed
/// bodies from `cache`), closes.
pub fn handle(stream: TcpStream, root: &Path, limits: &Limits, cache: &gzip::Cache) {
    let (response, head_only) = match read_head(&stream, limits).map(|h| parse_head(&h)) {
        Ok(Ok(req)) => (respond(&req, root, cache), req.method == "HEAD"),
        Ok(Err(status)) | Err(Some(status)) => (status_response(status), false),
        Err(None) => return,
    };
    let _ = send(&stream, response, head_only, Instant::now() + limits.send_deadline);
    finish(&stream, limits);
}

/// Turns a connection away without reading it (on the accepting thread, so nothing
/// may block): 503, then close.
fn overloaded(mut stream: TcpStream) {
    let _ = stream.set_nonblocking(true);
    // What has arrived already is read, so that it does not turn the close into a reset.
    let mut buf = [0u8; 4096];
    for _ in 0..16 {
        if !matches!(stream.read(&mut buf), Ok(n) if n > 0) {
            break;
        }
    }
    let _ = stream.write_all(
        b"HTTP/1.1 503 Service Unavailable\r\nRetry-After: 1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
    );
    let _ = stream.shutdown(Shutdown::Write);
}

/// After failed `accept`s: a pause of 5 ms, doubling to 1 s, back to 5 ms on a
/// success; and a log line at most once a [`Backoff::REPORT_EVERY`], however often the
/// failures start and stop.
#[derive(Debug, Default)]
struct Backoff {
    /// Consecutive failures (for the pause).
    failures: u32,
    /// Failures since the last log line, and when that was.
    unreported: u64,
    reported: Option<Instant>,
}

impl Backoff {
    const REPORT_EVERY: Duration = Duration::from_secs(60);

    /// A failure at `now`: how long to sleep, and `Some(failures since the last line)`
    /// when it is time to log.
    fn failed(&mut self, now: Instant) -> (Duration, Option<u64>) {
        self.failures = self.failures.saturating_add(1);
        self.unreported += 1;
        let pause = Duration::from_millis(5 << (self.failures - 1).min(8)).min(Duration::from_secs(1));
        let due = self.reported.is_none_or(|t| now.duration_since(t) >= Self::REPORT_EVERY);
        if due {
            self.reported = Some(now);
        }
        (pause, due.then(|| std::mem::take(&mut self.unreported)))
    }

    /// A success: the next failure pauses briefly again.
    fn succeeded(&mut self) {
        self.failures = 0;
    }
}

/// Binds 127.0.0.1:`port` (0 picks a free port).
pub fn bind(port: u16) -> io::Result<TcpListener> {
    TcpListener::bind(("127.0.0.1", port))
}

/// Serves `root`'s `www/` and `pkg/` on `listener` with the default [`Limits`] until
/// the process ends.
pub fn run(listener: TcpListener, root: PathBuf) -> io::Result<()> {
    run_with(listener, root, Limits::default())
}

/// Serves `root`'s `www/` and `pkg/` on `listener` within `limits` until the process
/// ends: `limits.workers` threads take connections from a queue of `limits.queue`.
pub fn run_with(listener: TcpListener, root: PathBuf, limits: Limits) -> io::Result<()> {
    let (queue, taken) = mpsc::sync_channel::<TcpStream>(limits.queue);
    let taken = Arc::new(Mutex::new(taken));
    let shared = Arc::new((root, limits, gzip::Cache::default()));
    for i in 0..shared.1.workers.max(1) {
        let (taken, shared) = (taken.clone(), shared.clone());
        std::thread::Builder::new()
            .name(format!("bemrom-serve-{i}"))
            .spawn(move || worker(&taken, &shared.0, &shared.1, &shared.2))?;
    }
    let mut backoff = Backoff::default();
    loop {
        match listener.accept() {
            Ok((stream, _)) => {
                backoff.succeeded();
                match queue.try_send(stream) {
                    Ok(()) => {}
                    Err(TrySendError::Full(stream)) => overloaded(stream),
                    Err(TrySendError::Disconnected(_)) => return Err(io::Error::other("every worker has stopped")),
                }
            }
            // One client's failure (it left before accept completed), not the server's.
            Err(e) if matches!(e.kind(), io::ErrorKind::ConnectionAborted | io::ErrorKind::Interrupted) => {}
            // Out of descriptors (EMFILE) or memory: retrying at once would spin.
            Err(e) => {
                let (pause, report) = backoff.failed(Instant::now());
                if let Some(n) = report {
                    eprintln!(
                        "bemrom serve: accept failed: {e} ({n} time(s) since the last such message); \
                         retrying at most a second apart, reported at most once a minute"
                    );
                }
                std::thread::sleep(pause);
            }
        }
    }
}

/// A worker thread: answers connections from the queue, one at a time.
fn worker(taken: &Mutex<Receiver<TcpStream>>, root: &Path, limits: &Limits, cache: &gzip::Cache) {
    loop {
        let next = match taken.lock() {
            Ok(queue) => queue.recv(),
            Err(_) => return,
        };
        let Ok(stream) = next else { return };
        // A panic loses its connection, not the thread.
        let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| handle(stream, root, limits, cache)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn req(head: &str) -> Request {
        parse_head(head.as_bytes()).unwrap()
    }

    #[test]
    fn scans_heads() {
        assert_eq!(scan_head(b"GET / HTTP/1.1\r\nHost: x\r\n", 0, 100, 1000), Head::Incomplete);
        assert_eq!(scan_head(b"GET / HTTP/1.1\r\n\r\nbody", 0, 100, 1000), Head::Complete(18));
        assert_eq!(scan_head(b"GET / HTTP/1.1\n\n", 0, 100, 1000), Head::Complete(16));
        // The line limit counts the CRLF; with no LF yet, reaching it is already too long.
        assert_eq!(scan_head(b"GET /aaaa HTTP/1.1\r\n\r\n", 0, 20, 1000), Head::Complete(22));
        assert_eq!(scan_head(b"GET /aaaaa HTTP/1.1\r\n\r\n", 0, 20, 1000), Head::Refused((414, "URI Too Long")));
        assert_eq!(scan_head(&[b'a'; 20], 0, 20, 1000), Head::Refused((414, "URI Too Long")));
        let big = format!("GET / HTTP/1.1\r\nX: {}\r\n", "a".repeat(100));
        assert_eq!(scan_head(big.as_bytes(), 0, 100, 100), Head::Refused((431, "Request Header Fields Too Large")));
        let big = big + "\r\n";
        assert_eq!(scan_head(big.as_bytes(), 0, 100, 100), Head::Refused((431, "Request Header Fields Too Large")));
        assert_eq!(scan_head(big.as_bytes(), 0, 100, big.len()), Head::Complete(big.len()));
        // Not a request line: refused at once, without waiting for the rest.
        assert_eq!(scan_head(b"\x16\x03\x01\x02\x00", 0, 100, 1000), Head::Refused(BAD_REQUEST));
        assert_eq!(scan_head(b"GET /\xff", 0, 100, 1000), Head::Refused(BAD_REQUEST));
        assert_eq!(scan_head(b"GET /\tx", 0, 100, 1000), Head::Refused(BAD_REQUEST));
        // Fed a byte at a time with `from`, the first verdict is that of looking at each
        // prefix whole.
        for input in [
            &b"GET / HTTP/1.1\r\nHost: x\r\n\r\n"[..],
            b"GET / HTTP/1.1\n\r\n",
            b"GET /aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa",
            b"GET / HTTP/1.1\r\nX: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r\n\r\n",
            b"GET /\x01 HTTP/1.1\r\n\r\n",
        ] {
            let verdict = |from: &dyn Fn(usize) -> usize| {
                (1..=input.len()).map(|n| scan_head(&input[..n], from(n), 30, 40)).find(|h| *h != Head::Incomplete)
            };
            assert_eq!(verdict(&|n| n - 1), verdict(&|_| 0), "{input:?}");
            assert!(verdict(&|_| 0).is_some());
        }
    }

    #[test]
    fn parses_heads() {
        let r = req("GET /www/?a=1 HTTP/1.1\r\nHost: x\r\nIf-None-Match:  \"a\" \t\r\n\r\n");
        assert_eq!((r.method.as_str(), r.target.as_str()), ("GET", "/www/?a=1"));
        assert_eq!(r.headers, [("host".into(), "x".into()), ("if-none-match".into(), "\"a\"".into())]);
        assert_eq!(r.header("host"), Some("x"));
        assert_eq!(req("HEAD / HTTP/1.0\n\n").method, "HEAD");
        // A header value may be UTF-8.
        assert_eq!(req("GET / HTTP/1.1\r\nX: é\r\n\r\n").header("x"), Some("é"));
        for bad in [
            "GET /é HTTP/1.1\r\n\r\n",
            "GET / HTTP/1.1\r\nX: \u{7f}\r\n\r\n",
            "GET /\r\n\r\n",
            "GET  / HTTP/1.1\r\n\r\n",
            "GET / HTTP/1.1 x\r\n\r\n",
            "GET www HTTP/1.1\r\n\r\n",
            "GET http://evil/ HTTP/1.1\r\n\r\n",
            "G(T / HTTP/1.1\r\n\r\n",
            "GET / HTTPS/1.1\r\n\r\n",
            "GET / HTTP/1.1\r\nno colon\r\n\r\n",
            "GET / HTTP/1.1\r\nX : y\r\n\r\n",
            "GET / HTTP/1.1\r\nX: y\r\n folded\r\n\r\n",
            "GET / HTTP/1.1\r\nX: a\rb\r\n\r\n",
        ] {
            assert_eq!(parse_head(bad.as_bytes()), Err(BAD_REQUEST), "{bad:?}");
        }
        assert_eq!(parse_head(b"GET / \xff\r\n\r\n"), Err(BAD_REQUEST));
        assert_eq!(parse_head(b"GET / HTTP/2.0\r\n\r\n"), Err((505, "HTTP Version Not Supported")));
    }

    #[test]
    fn escapes_locations() {
        assert_eq!(directory_location(&["www"], None), "/www/");
        assert_eq!(directory_location(&["www", "a b", "ü"], Some("x=1&y=%2F/?")), "/www/a%20b/%C3%BC/?x=1&y=%2F/?");
        assert_eq!(
            directory_location(&["www", "x\r\nSet-Cookie: a"], Some("%zz\"<")),
            "/www/x%0D%0ASet-Cookie:%20a/?%25zz%22%3C"
        );
        assert_eq!(directory_location(&["a%2Fb"], None), "/a%252Fb/");
    }

    #[test]
    fn http_dates() {
        // RFC 9110's example.
        assert_eq!(http_date(784_111_777), "Sun, 06 Nov 1994 08:49:37 GMT");
        assert_eq!(parse_http_date("Sun, 06 Nov 1994 08:49:37 GMT"), Some(784_111_777));
        assert_eq!(http_date(0), "Thu, 01 Jan 1970 00:00:00 GMT");
        assert_eq!(http_date(951_782_400), "Tue, 29 Feb 2000 00:00:00 GMT");
        for secs in (0..4_000_000_000u64).step_by(7_919_993) {
            assert_eq!(parse_http_date(&http_date(secs)), Some(secs));
        }
        for bad in [
            "Sunday, 06-Nov-94 08:49:37 GMT",
            "Sun Nov  6 08:49:37 1994",
            "Sun, 06 Nov 1994 08:49:37 UTC",
            "Sun, 6 Nov 1994 08:49:37 GMT",
            "Sun, 06 Nov 1994 24:00:00 GMT",
            "Sun, 06 Nov 1994 08:49 GMT",
            "Sun, 06 Nov 1994 08:49:37 GMT x",
            "Sun, +6 Nov 1994 08:49:37 GMT",
            "",
        ] {
            assert_eq!(parse_http_date(bad), None, "{bad}");
        }
    }

    #[test]
    fn conditional_requests() {
        let plain = req("GET / HTTP/1.1\r\n\r\n");
        assert!(!not_modified(&plain, Some("\"a\""), Some(10)));
        let inm = |v: &str| req(&format!("GET / HTTP/1.1\r\nIf-None-Match: {v}\r\n\r\n"));
        assert!(not_modified(&inm("\"a\""), Some("\"a\""), Some(10)));
        assert!(not_modified(&inm("\"b\", W/\"a\""), Some("\"a\""), Some(10)));
        assert!(not_modified(&inm("*"), Some("\"a\""), None));
        assert!(!not_modified(&inm("\"b\""), Some("\"a\""), Some(10)));
        let ims = |v: &str| req(&format!("GET / HTTP/1.1\r\nIf-Modified-Since: {v}\r\n\r\n"));
        let date = http_date(1_000_000);
        assert!(not_modified(&ims(&date), None, Some(1_000_000)));
        assert!(!not_modified(&ims(&date), None, Some(1_000_001)));
        assert!(!not_modified(&ims("yesterday"), None, Some(0)));
        // If-None-Match wins over If-Modified-Since (RFC 9110 §13.2.2).
        let both = req(&format!("GET / HTTP/1.1\r\nIf-None-Match: \"b\"\r\nIf-Modified-Since: {date}\r\n\r\n"));
        assert!(!not_modified(&both, Some("\"a\""), Some(0)));
    }

    #[test]
    fn backs_off() {
        let (mut b, t0) = (Backoff::default(), Instant::now());
        let at = |ms: u64| t0 + Duration::from_millis(ms);
        let steps: Vec<_> = (0..12).map(|i| b.failed(at(i))).collect();
        assert_eq!(steps[0], (Duration::from_millis(5), Some(1)));
        assert_eq!(steps[1], (Duration::from_millis(10), None));
        assert!(steps[1..].iter().all(|&(_, report)| report.is_none()));
        assert!(steps.windows(2).all(|w| w[0].0 <= w[1].0));
        assert_eq!(steps[11].0, Duration::from_secs(1));
        // A success resets the pause, not the reporting: bursts that come and go are
        // reported once a minute, with their count.
        b.succeeded();
        assert_eq!(b.failed(at(1000)), (Duration::from_millis(5), None));
        b.succeeded();
        assert_eq!(b.failed(at(60_000)), (Duration::from_millis(5), Some(13)));
        assert_eq!(b.failed(at(60_001)).1, None);
    }
}
