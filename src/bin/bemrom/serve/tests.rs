//! The file server over real sockets: routes, MIME types, refusals, the policy header,
//! caching, and the hostile clients it must outlast (a slow client, a full pool, over-long
//! heads, a large PUT, bytes that are not a request, an open redirect, dotfiles). Accept
//! failing with EMFILE needs the binary under a descriptor limit: tests/serve.rs.

use std::io::{Read, Write};
use std::net::{Shutdown, TcpStream};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use super::server::{bind, mime_type, route, run, run_with, Limits, Route, FRAME_ANCESTORS, PAGE_CSP};

/// A served tree of its own for each test (they run in parallel).
fn tree(name: &str) -> PathBuf {
    let root = std::env::temp_dir().join(format!("bemrom-serve-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    for dir in ["www/sub", "www/.git", "www/ü", "pkg"] {
        std::fs::create_dir_all(root.join(dir)).unwrap();
    }
    std::fs::write(root.join("www/index.html"), "<!doctype html><title>t</title>").unwrap();
    std::fs::write(root.join("www/sub/index.html"), "sub").unwrap();
    std::fs::write(root.join("www/app.js"), "export {}").unwrap();
    std::fs::write(root.join("www/.secret"), "dotfile").unwrap();
    std::fs::write(root.join("www/.git/config"), "dotfile").unwrap();
    std::fs::write(root.join("pkg/bemrom_bg.wasm"), b"\0asm\x01\0\0\0").unwrap();
    std::fs::write(root.join("pkg/bemrom.js"), "export {}").unwrap();
    std::fs::write(root.join("secret.txt"), "not served").unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(root.join("www/.secret"), root.join("www/link.txt")).unwrap();
    root
}

/// Short deadlines, so that the tests that wait for them take a second or two.
fn quick() -> Limits {
    Limits { head_deadline: Duration::from_secs(1), linger: Duration::from_millis(300), ..Limits::default() }
}

/// Serves `root` on a free port in a thread of its own.
fn start(root: PathBuf, limits: Limits) -> u16 {
    let listener = bind(0).unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || run_with(listener, root, limits));
    port
}

/// Everything the server sends until it closes (what arrived before an error too).
fn read_all(s: &mut TcpStream) -> String {
    s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
    let (mut out, mut buf) = (Vec::new(), [0u8; 4096]);
    while let Ok(n @ 1..) = s.read(&mut buf) {
        out.extend_from_slice(&buf[..n]);
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Sends `request` on a new connection and returns the whole answer.
fn exchange(port: u16, request: &[u8]) -> String {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let _ = s.write_all(request);
    read_all(&mut s)
}

fn get(port: u16, request: &str) -> String {
    exchange(port, request.as_bytes())
}

/// A header's value in a response (names as the server spells them).
fn header<'a>(response: &'a str, name: &str) -> Option<&'a str> {
    let head = response.split("\r\n\r\n").next().unwrap();
    head.lines().find_map(|l| l.strip_prefix(name)?.strip_prefix(": "))
}

#[test]
fn routes_and_refusals() {
    let root = tree("routes");
    assert_eq!(route(&root, "/"), Route::Redirect("/www/".into()));
    assert_eq!(route(&root, "/www"), Route::Redirect("/www/".into()));
    assert!(matches!(route(&root, "/www/?cfg=1"), Route::File(p) if p.ends_with("www/index.html")));
    assert!(matches!(route(&root, "/pkg/bemrom_bg.wasm"), Route::File(_)));
    assert_eq!(route(&root, "/secret.txt"), Route::Status(404, "Not Found"));
    assert_eq!(route(&root, "/www/../secret.txt"), Route::Status(403, "Forbidden"));
    assert_eq!(route(&root, "/www/%2e%2e/secret.txt"), Route::Status(403, "Forbidden"));
    assert_eq!(route(&root, "/www/%zz"), Route::Status(400, "Bad Request"));
    assert_eq!(route(&root, "/www/nope.js"), Route::Status(404, "Not Found"));
    // Never a protocol-relative redirect; the segments escaped again, the query kept.
    assert_eq!(route(&root, "//www"), Route::Redirect("/www/".into()));
    assert_eq!(route(&root, "///www//sub?a=1"), Route::Redirect("/www/sub/?a=1".into()));
    assert_eq!(route(&root, "/www/%C3%BC"), Route::Redirect("/www/%C3%BC/".into()));
    assert_eq!(route(&root, "/www/%0d%0aSet-Cookie:%20a=b"), Route::Status(400, "Bad Request"));
    // Dotfiles, also percent-encoded or behind a symlink.
    for hidden in ["/www/.secret", "/www/.git/config", "/www/%2egit/config", "/www/.git/", "/.git"] {
        assert_eq!(route(&root, hidden), Route::Status(404, "Not Found"), "{hidden}");
    }
    #[cfg(unix)]
    assert_eq!(route(&root, "/www/link.txt"), Route::Status(404, "Not Found"));
    assert_eq!(mime_type("a/b.wasm".as_ref()), "application/wasm");
    assert_eq!(mime_type("b.mjs".as_ref()), "text/javascript; charset=utf-8");
    assert_eq!(mime_type("b.JS".as_ref()), "text/javascript; charset=utf-8");
    assert_eq!(mime_type("index.html".as_ref()), "text/html; charset=utf-8");
}

#[test]
fn serves_over_tcp() {
    let root = tree("tcp");
    let listener = bind(0).unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || run(listener, root));
    let r = get(port, "GET /pkg/bemrom_bg.wasm HTTP/1.1\r\nHost: x\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200 OK\r\n"), "{r}");
    assert!(r.contains("Content-Type: application/wasm\r\n") && r.contains("Content-Length: 8\r\n"), "{r}");
    assert!(r.ends_with("\r\n\r\n\0asm\x01\0\0\0"), "{r:?}");
    let r = get(port, "GET / HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 302") && r.contains("Location: /www/\r\n"), "{r}");
    let r = get(port, "GET /www/../secret.txt HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 403") && !r.contains("not served"), "{r}");
    let r = get(port, "HEAD /www/ HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200") && r.contains("text/html") && r.ends_with("\r\n\r\n"), "{r}");
    let r = get(port, "GET /www/ HTTP/1.0\n\n");
    assert!(r.starts_with("HTTP/1.1 200") && r.ends_with("<title>t</title>"), "{r}");
}

#[test]
fn no_open_redirect_and_escaped_location() {
    let port = start(tree("redirect"), quick());
    // Not `Location: //www/`, which a browser would read as the host `www`.
    let r = get(port, "GET //www HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 302") && header(&r, "Location") == Some("/www/"), "{r}");
    let r = get(port, "GET //www//sub?x=%22y HTTP/1.1\r\n\r\n");
    assert_eq!(header(&r, "Location"), Some("/www/sub/?x=%22y"), "{r}");
    // The path percent-encoded in the header, as sent, never decoded into it.
    let r = get(port, "GET /www/%C3%BC HTTP/1.1\r\n\r\n");
    assert_eq!(header(&r, "Location"), Some("/www/%C3%BC/"), "{r}");
    let r = get(port, "GET /www/%0D%0ASet-Cookie:%20a=b HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 400") && !r.contains("\nSet-Cookie"), "{r}");
}

#[test]
fn no_dotfiles() {
    let port = start(tree("dotfiles"), quick());
    for path in ["/www/.secret", "/www/.git/config", "/www/%2Egit/config", "/www/link.txt"] {
        let r = get(port, &format!("GET {path} HTTP/1.1\r\n\r\n"));
        assert!(r.starts_with("HTTP/1.1 404") && !r.contains("dotfile"), "{path}: {r}");
    }
}

#[test]
fn validators_and_304() {
    let port = start(tree("cache"), quick());
    let r = get(port, "GET /pkg/bemrom_bg.wasm HTTP/1.1\r\n\r\n");
    let etag = header(&r, "ETag").expect("an ETag").to_string();
    let modified = header(&r, "Last-Modified").expect("a Last-Modified").to_string();
    assert!(etag.starts_with("\"8-") && etag.ends_with('"'), "{etag}");
    assert!(modified.ends_with(" GMT"), "{modified}");
    assert_eq!(header(&r, "Cache-Control"), Some("no-cache"));
    // A matching validator gets 304, not the whole file again.
    for (h, v) in [("If-None-Match", etag.as_str()), ("If-None-Match", "\"x\", *"), ("If-Modified-Since", &modified)] {
        for method in ["GET", "HEAD"] {
            let r = get(port, &format!("{method} /pkg/bemrom_bg.wasm HTTP/1.1\r\n{h}: {v}\r\n\r\n"));
            assert!(r.starts_with("HTTP/1.1 304 Not Modified\r\n") && r.ends_with("\r\n\r\n"), "{h}: {v}: {r}");
            assert_eq!(header(&r, "ETag"), Some(etag.as_str()));
            assert_eq!(header(&r, "Content-Length"), None, "{r}");
        }
    }
    let stale = [("If-None-Match", "\"x\""), ("If-Modified-Since", "Thu, 01 Jan 1970 00:00:00 GMT")];
    for (h, v) in stale {
        let r = get(port, &format!("GET /pkg/bemrom_bg.wasm HTTP/1.1\r\n{h}: {v}\r\n\r\n"));
        assert!(r.starts_with("HTTP/1.1 200") && r.ends_with("\0asm\x01\0\0\0"), "{h}: {v}: {r}");
    }
    let r = get(port, "GET /www/ HTTP/1.1\r\n\r\n");
    assert_eq!(header(&r, "Cache-Control"), Some("no-cache"));
    assert!(header(&r, "ETag").is_some());
}

/// The policy of the page's meta tag, as the page's HTML holds it.
fn meta_csp(html: &str) -> &str {
    let tag = "<meta http-equiv=\"Content-Security-Policy\" content=\"";
    let start = html.find(tag).expect("a CSP meta tag") + tag.len();
    &html[start..start + html[start..].find('"').unwrap()]
}

#[test]
fn page_policy_header_matches_the_page() {
    // The real page: the header is its meta tag's policy plus frame-ancestors.
    let port = start(PathBuf::from(env!("CARGO_MANIFEST_DIR")), quick());
    let r = get(port, "GET /www/ HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200"), "{r}");
    assert_eq!(meta_csp(&r), PAGE_CSP, "www/index.html's meta tag and server::PAGE_CSP differ");
    let expected = format!("{PAGE_CSP}; {FRAME_ANCESTORS}");
    assert_eq!(header(&r, "Content-Security-Policy"), Some(expected.as_str()));
    assert_eq!(FRAME_ANCESTORS, "frame-ancestors 'self'");
    assert_eq!(header(&r, "X-Content-Type-Options"), Some("nosniff"));
    // The worker's script: the policy without frame-ancestors (meaningless there).
    let r = get(port, "GET /www/worker.js HTTP/1.1\r\n\r\n");
    assert_eq!(header(&r, "Content-Security-Policy"), Some(PAGE_CSP), "{r}");
    // The wasm carries none (a policy means something only for a document or a worker).
    let r = get(port, "HEAD /pkg/bemrom_bg.wasm HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200") && header(&r, "Content-Security-Policy").is_none(), "{r}");
    assert_eq!(header(&r, "X-Content-Type-Options"), Some("nosniff"));
}

#[test]
fn refusals_are_answered() {
    let port = start(tree("refusals"), quick());
    // An over-long request line is refused, not truncated and served.
    let long = format!("GET /www/index.html?{} HTTP/1.1\r\n\r\n", "a".repeat(10_000));
    let r = get(port, &long);
    assert!(r.starts_with("HTTP/1.1 414 URI Too Long\r\n") && !r.contains("<title>"), "{}", &r[..r.len().min(200)]);
    let big =
        format!("GET /www/ HTTP/1.1\r\n{}\r\n", "X-Pad: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r\n".repeat(1000));
    let r = get(port, &big);
    assert!(r.starts_with("HTTP/1.1 431 Request Header Fields Too Large\r\n") && !r.contains("<title>"), "{r}");
    for method in ["DELETE", "OPTIONS", "POST", "put"] {
        let r = get(port, &format!("{method} /www/ HTTP/1.1\r\nContent-Length: 3\r\n\r\nabc"));
        assert!(r.starts_with("HTTP/1.1 405 Method Not Allowed\r\n"), "{method}: {r}");
        assert_eq!(header(&r, "Allow"), Some("GET, HEAD"), "{r}");
    }
    // Bytes that are not a request get a 400 at once, not silence until the deadline.
    for bad in [
        &b"GET /www/\xff HTTP/1.1\r\n\r\n"[..],
        b"GET /www/ HTTP/1.1\r\nX: \xff\xfe\r\n\r\n",
        b"GET /www/\r\n\r\n",
        b"GET /www/ HTTP/1.1\r\nno colon\r\n\r\n",
        b"\x16\x03\x01\x00\xa5\x01\x00\x00\xa1\x03\x03", // a TLS ClientHello
        b"\xef\xbb\xbfGET / HTTP/1.1\r\n\r\n",
    ] {
        let t = Instant::now();
        let r = exchange(port, bad);
        assert!(r.starts_with("HTTP/1.1 400 Bad Request\r\n"), "{bad:?}: {r}");
        assert!(t.elapsed() < Duration::from_millis(900), "{bad:?} waited for the deadline");
    }
    let r = get(port, "GET /www/ HTTP/2.0\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 505"), "{r}");
    // A client that stops mid-head (half-closes) is told so.
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    s.write_all(b"GET /www/ HTTP/1.1\r\nHost: x\r\n").unwrap();
    s.shutdown(Shutdown::Write).unwrap();
    let r = read_all(&mut s);
    assert!(r.starts_with("HTTP/1.1 400"), "{r}");
}

#[test]
fn large_put_gets_its_405() {
    let port = start(tree("put"), quick());
    let body = vec![b'x'; 10 << 20];
    // The client sends all of it while the server answers (as curl does).
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let mut w = s.try_clone().unwrap();
    let sender = std::thread::spawn(move || {
        let head = format!("PUT /www/big HTTP/1.1\r\nContent-Length: {}\r\n\r\n", 10 << 20);
        w.write_all(head.as_bytes()).and_then(|()| w.write_all(&body)).is_ok()
    });
    let r = read_all(&mut s);
    assert!(r.starts_with("HTTP/1.1 405 Method Not Allowed\r\n"), "{r}");
    assert_eq!(header(&r, "Allow"), Some("GET, HEAD"));
    let _ = sender.join();
    // A client that writes first and reads afterwards: its writes fail after the
    // bounded discard, yet the answer waits in its socket to be read.
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let head = format!("PUT /www/big HTTP/1.1\r\nContent-Length: {}\r\n\r\n", 10 << 20);
    let _ = s.write_all(head.as_bytes()).and_then(|()| s.write_all(&vec![b'x'; 10 << 20]));
    let r = read_all(&mut s);
    assert!(r.starts_with("HTTP/1.1 405 Method Not Allowed\r\n"), "{r}");
}

#[test]
fn slow_client_is_cut_off() {
    let port = start(tree("slow"), quick());
    // A byte every 200 ms: never idle long enough for a per-read timeout (the old
    // server's 10 s), but the whole head has a deadline (1 s here).
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let mut w = s.try_clone().unwrap();
    let t = Instant::now();
    std::thread::spawn(move || {
        for b in b"GET /www/ HTTP/1.1\r\nHost: x\r\n\r\n" {
            if w.write_all(&[*b]).is_err() {
                return;
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    });
    let r = read_all(&mut s);
    let elapsed = t.elapsed();
    assert!(r.starts_with("HTTP/1.1 408 Request Timeout\r\n"), "{r}");
    assert!(elapsed > Duration::from_millis(900) && elapsed < Duration::from_millis(2500), "{elapsed:?}");
    // An idle connection too.
    let t = Instant::now();
    let r = read_all(&mut TcpStream::connect(("127.0.0.1", port)).unwrap());
    assert!(r.starts_with("HTTP/1.1 408") && t.elapsed() < Duration::from_millis(2500), "{r}");
}

#[test]
fn pool_and_queue_are_bounded() {
    let limits = Limits { workers: 2, queue: 1, head_deadline: Duration::from_secs(3), ..quick() };
    let port = start(tree("pool"), limits);
    // Two idle connections hold both workers, a third waits in the queue...
    let mut idle = Vec::new();
    for _ in 0..3 {
        idle.push(TcpStream::connect(("127.0.0.1", port)).unwrap());
        std::thread::sleep(Duration::from_millis(100));
    }
    // ...so the next ones are turned away at once (was: a thread each, without limit).
    let t = Instant::now();
    for _ in 0..20 {
        let r = read_all(&mut TcpStream::connect(("127.0.0.1", port)).unwrap());
        assert!(r.starts_with("HTTP/1.1 503 Service Unavailable\r\n"), "{r}");
    }
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    // Once the idle clients leave, it serves again.
    drop(idle);
    let t = Instant::now();
    loop {
        let r = get(port, "GET /www/ HTTP/1.1\r\n\r\n");
        if r.starts_with("HTTP/1.1 200") {
            break;
        }
        assert!(t.elapsed() < Duration::from_secs(5), "{r}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The body of a response (everything after the head), as bytes.
fn body_bytes(response: &[u8]) -> &[u8] {
    let at = response.windows(4).position(|w| w == b"\r\n\r\n").expect("a head") + 4;
    &response[at..]
}

/// Sends `request` and returns the whole answer as bytes (a gzip body is not UTF-8).
fn exchange_bytes(port: u16, request: &str) -> Vec<u8> {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    s.write_all(request.as_bytes()).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out);
    out
}

fn gunzip(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    flate2::read::GzDecoder::new(bytes).read_to_end(&mut out).expect("a gzip body");
    out
}

#[test]
fn gzip_where_asked() {
    // The real package: the wasm and the glue as the page loads them.
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let port = start(root.clone(), quick());
    for file in ["pkg/bemrom_bg.wasm", "pkg/bemrom.js", "www/index.html"] {
        let original = std::fs::read(root.join(file)).unwrap();
        let ask = format!("GET /{file} HTTP/1.1\r\nAccept-Encoding: gzip, deflate, br, zstd\r\n\r\n");
        let r = exchange_bytes(port, &ask);
        let head = String::from_utf8_lossy(&r[..r.len() - body_bytes(&r).len()]).into_owned();
        assert!(head.starts_with("HTTP/1.1 200"), "{head}");
        assert_eq!(header(&head, "Content-Encoding"), Some("gzip"), "{file}: {head}");
        assert_eq!(header(&head, "Vary"), Some("Accept-Encoding"));
        let body = body_bytes(&r);
        assert_eq!(header(&head, "Content-Length"), Some(body.len().to_string().as_str()));
        // What arrives is the file, byte for byte, in well under its size: the wasm to
        // about a third (measured 0.34), the glue and the page to a quarter or less.
        assert_eq!(gunzip(body), original, "{file}");
        assert!((body.len() as f64) < 0.45 * original.len() as f64, "{file}: {} of {}", body.len(), original.len());
        // Its own ETag, and a 304 for it (GET and HEAD), without a body.
        let etag = header(&head, "ETag").unwrap().to_string();
        assert!(etag.ends_with("-gz\""), "{etag}");
        for method in ["GET", "HEAD"] {
            let again = format!("{method} /{file} HTTP/1.1\r\nAccept-Encoding: gzip\r\nIf-None-Match: {etag}\r\n\r\n");
            let r = get(port, &again);
            assert!(r.starts_with("HTTP/1.1 304") && r.ends_with("\r\n\r\n"), "{r}");
            assert_eq!(header(&r, "ETag"), Some(etag.as_str()));
            assert_eq!(header(&r, "Vary"), Some("Accept-Encoding"));
        }
        // HEAD: the compressed length, no body.
        let r = get(port, &format!("HEAD /{file} HTTP/1.1\r\nAccept-Encoding: gzip\r\n\r\n"));
        assert_eq!(header(&r, "Content-Length"), Some(body.len().to_string().as_str()), "{r}");
        assert!(r.ends_with("\r\n\r\n"));
        // Not asked, or refused: the file as it is, under the identity ETag, which does
        // not validate the gzip one (nor the other way round).
        for refuse in ["", "Accept-Encoding: identity\r\n", "Accept-Encoding: gzip;q=0, br\r\n"] {
            let r = exchange_bytes(port, &format!("GET /{file} HTTP/1.1\r\n{refuse}\r\n"));
            let head = String::from_utf8_lossy(&r[..r.len() - body_bytes(&r).len()]).into_owned();
            assert_eq!(header(&head, "Content-Encoding"), None, "{refuse}: {head}");
            assert_eq!(body_bytes(&r), &original[..], "{refuse}");
            assert_eq!(header(&head, "Vary"), Some("Accept-Encoding"));
            let plain = header(&head, "ETag").unwrap();
            assert_ne!(plain, etag);
            let r =
                get(port, &format!("GET /{file} HTTP/1.1\r\nAccept-Encoding: gzip\r\nIf-None-Match: {plain}\r\n\r\n"));
            assert!(r.starts_with("HTTP/1.1 200"), "an identity tag for the gzip body: {}", &r[..40]);
        }
    }
}

#[test]
fn gzip_follows_the_file() {
    let root = tree("gzip");
    std::fs::write(root.join("www/big.js"), "let a = 1;\n".repeat(2000)).unwrap();
    std::fs::write(root.join("www/pic.png"), [0x89u8, b'P', b'N', b'G', 0, 0, 0, 0].repeat(200)).unwrap();
    let port = start(root.clone(), quick());
    let fetch = |path: &str| {
        let r = exchange_bytes(port, &format!("GET {path} HTTP/1.1\r\nAccept-Encoding: gzip\r\n\r\n"));
        let head = String::from_utf8_lossy(&r[..r.len() - body_bytes(&r).len()]).into_owned();
        (head, body_bytes(&r).to_vec())
    };
    let (head, body) = fetch("/www/big.js");
    assert_eq!(header(&head, "Content-Encoding"), Some("gzip"));
    assert_eq!(gunzip(&body), "let a = 1;\n".repeat(2000).as_bytes());
    // A rebuilt file (another size, so another ETag whatever the clock's resolution) is
    // served anew, not from the compressed copy of the old one.
    std::fs::write(root.join("www/big.js"), "let b = 22;\n".repeat(3000)).unwrap();
    let (head2, body) = fetch("/www/big.js");
    assert_eq!(gunzip(&body), "let b = 22;\n".repeat(3000).as_bytes());
    assert_ne!(header(&head, "ETag"), header(&head2, "ETag"));
    // A PNG is compressed already: as it is, without Vary.
    let (head, body) = fetch("/www/pic.png");
    assert_eq!(header(&head, "Content-Encoding"), None, "{head}");
    assert_eq!(header(&head, "Vary"), None);
    assert_eq!(body.len(), 1600);
    // Errors and redirects are never compressed.
    let (head, _) = fetch("/www/nope.js");
    assert!(head.starts_with("HTTP/1.1 404") && header(&head, "Content-Encoding").is_none(), "{head}");
}
