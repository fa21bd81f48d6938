//! `bemrom serve`'s file server: routes, MIME types, refusals, over real sockets.
#![cfg(not(target_arch = "wasm32"))]

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::PathBuf;

use bemrom::serve::{bind, mime_type, route, run, Route};

fn tree() -> PathBuf {
    let root = std::env::temp_dir().join(format!("bemrom-serve-{}", std::process::id()));
    std::fs::create_dir_all(root.join("www/sub")).unwrap();
    std::fs::create_dir_all(root.join("pkg")).unwrap();
    std::fs::write(root.join("www/index.html"), "<!doctype html><title>t</title>").unwrap();
    std::fs::write(root.join("www/sub/index.html"), "sub").unwrap();
    std::fs::write(root.join("pkg/bemrom_bg.wasm"), b"\0asm\x01\0\0\0").unwrap();
    std::fs::write(root.join("pkg/bemrom.js"), "export {}").unwrap();
    std::fs::write(root.join("secret.txt"), "not served").unwrap();
    root
}

fn get(port: u16, request: &str) -> String {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    s.write_all(request.as_bytes()).unwrap();
    let mut out = String::new();
    s.read_to_string(&mut out).unwrap();
    out
}

#[test]
fn routes_and_refusals() {
    let root = tree();
    assert_eq!(route(&root, "/"), Route::Redirect("/www/".into()));
    assert_eq!(route(&root, "/www"), Route::Redirect("/www/".into()));
    assert!(matches!(route(&root, "/www/?cfg=1"), Route::File(p) if p.ends_with("www/index.html")));
    assert!(matches!(route(&root, "/pkg/bemrom_bg.wasm"), Route::File(_)));
    assert_eq!(route(&root, "/secret.txt"), Route::Status(404, "Not Found"));
    assert_eq!(route(&root, "/www/../secret.txt"), Route::Status(403, "Forbidden"));
    assert_eq!(route(&root, "/www/%2e%2e/secret.txt"), Route::Status(403, "Forbidden"));
    assert_eq!(route(&root, "/www/%zz"), Route::Status(400, "Bad Request"));
    assert_eq!(route(&root, "/www/nope.js"), Route::Status(404, "Not Found"));
    assert_eq!(mime_type("a/b.wasm".as_ref()), "application/wasm");
    assert_eq!(mime_type("b.mjs".as_ref()), "text/javascript; charset=utf-8");
    assert_eq!(mime_type("b.JS".as_ref()), "text/javascript; charset=utf-8");
    assert_eq!(mime_type("index.html".as_ref()), "text/html; charset=utf-8");
}

#[test]
fn serves_over_tcp() {
    let root = tree();
    let listener = bind(0).unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || run(listener, root));
    let r = get(port, "GET /pkg/bemrom_bg.wasm HTTP/1.1\r\nHost: x\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200 OK\r\n"), "{r}");
    assert!(r.contains("Content-Type: application/wasm\r\n") && r.contains("Content-Length: 8\r\n"), "{r}");
    let r = get(port, "GET / HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 302") && r.contains("Location: /www/\r\n"), "{r}");
    let r = get(port, "GET /www/../secret.txt HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 403") && !r.contains("not served"), "{r}");
    let r = get(port, "HEAD /www/ HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 200") && r.contains("text/html") && r.ends_with("\r\n\r\n"), "{r}");
    let r = get(port, "POST /www/ HTTP/1.1\r\n\r\n");
    assert!(r.starts_with("HTTP/1.1 405"), "{r}");
}
