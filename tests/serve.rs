//! `bemrom serve` under a limit of 20 file descriptors: accept failing with EMFILE
//! backs off and is logged once, and the server serves again
//! once descriptors are free. The rest of the server's tests are the binary's unit tests
//! (src/bin/bemrom/serve/tests.rs).
#![cfg(target_os = "linux")]

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::PathBuf;
use std::time::{Duration, Instant};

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

/// The CPU time (user + system, in clock ticks) and the thread count of process `pid`.
fn cpu_and_threads(pid: u32) -> (u64, usize) {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap();
    let fields: Vec<&str> = stat.rsplit_once(')').unwrap().1.split_whitespace().collect();
    let ticks = fields[11].parse::<u64>().unwrap() + fields[12].parse::<u64>().unwrap();
    (ticks, fields[17].parse().unwrap())
}

#[test]
fn accept_failures_back_off() {
    use std::process::{Command, Stdio};
    let root = tree("emfile");
    let log = root.join("stderr.log");
    // 20 descriptors: fewer than the 8 workers and 32 queued connections need, so that
    // accept fails with EMFILE (as `ulimit -n 64` does for the default pool).
    let mut child = Command::new("sh")
        .args(["-c", "ulimit -n 20 && exec \"$0\" serve --port 0 --root \"$1\" 2>\"$2\""])
        .arg(env!("CARGO_BIN_EXE_bemrom"))
        .args([&root, &log])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    stdout.read_line(&mut line).unwrap();
    let port: u16 = line.split("127.0.0.1:").nth(1).and_then(|s| s.split('/').next()?.parse().ok()).expect(&line);
    let pid = child.id();
    let idle: Vec<TcpStream> = (0..100).map(|_| TcpStream::connect(("127.0.0.1", port)).unwrap()).collect();
    std::thread::sleep(Duration::from_millis(500));
    let (before, _) = cpu_and_threads(pid);
    std::thread::sleep(Duration::from_secs(2));
    let (after, threads) = cpu_and_threads(pid);
    let logged = std::fs::read_to_string(&log).unwrap();
    eprintln!("EMFILE for 2 s: {} CPU ticks, {threads} threads, {} log bytes", after - before, logged.len());
    // Retrying at once would spin (81 % of a core and 20 MB of log a second); the
    // retries back off to at most a second apart, so 2 s cost at most 20 ticks of 10 ms,
    // and one line says what happened.
    assert!(after - before <= 20, "{} ticks of CPU in 2 s", after - before);
    assert_eq!(logged.lines().count(), 1, "{logged}");
    assert!(logged.contains("accept failed") && logged.contains("pen files"), "{logged}");
    assert!(threads <= 9, "{threads} threads: the main one and 8 workers");
    // Descriptors free again: it serves again.
    drop(idle);
    let t = Instant::now();
    loop {
        let r = get(port, "GET /www/ HTTP/1.1\r\n\r\n");
        if r.starts_with("HTTP/1.1 200") {
            break;
        }
        assert!(t.elapsed() < Duration::from_secs(10), "{r}");
        std::thread::sleep(Duration::from_millis(100));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    // The backlog accepted after the idle clients left may run out of descriptors again:
    // still the one line (at most one a minute).
    assert_eq!(std::fs::read_to_string(&log).unwrap().lines().count(), 1);
}
