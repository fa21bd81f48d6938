//! Measures a flutter analysis stage by stage against the resource model
//! (src/resources.rs): the peak resident memory (VmHWM, reset at each stage) and the
//! CPU time (/proc/self/stat, 10 ms ticks) of each stage, beside the estimates (Linux). The
//! calibration table of docs/limits.md comes from it.
//!
//! ```text
//! cargo run --release --example resources -- mesh.chordwise=2 mesh.spanwise=150 wake_rows=600
//! ```
//!
//! Each argument is `key=value` with a key of the parameter table; `--estimate` prints
//! the estimate without running.

/// A line of /proc/self/status in bytes (`VmRSS`, `VmHWM`; Linux).
fn status_bytes(key: &str) -> usize {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(':'))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<usize>().ok())
        .map_or(0, |kb| kb * 1024)
}

/// The peak resident memory since the last call, then resets it (writing 5 to
/// /proc/self/clear_refs resets VmHWM to the current VmRSS).
fn peak_since_last() -> usize {
    let peak = status_bytes("VmHWM");
    let _ = std::fs::write("/proc/self/clear_refs", "5");
    peak
}

/// CPU seconds (user + system) of this process so far.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command's closing parenthesis, from field 3 (the state):
    // utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')').map(|r| r.1).unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
    (tick(11) + tick(12)) / 100.0
}

fn main() {
    let mut cfg = bemrom::Config::default();
    let only_estimate = std::env::args().any(|a| a == "--estimate");
    for arg in std::env::args().skip(1).filter(|a| a != "--estimate") {
        let (k, v) = arg.split_once('=').expect("key=value");
        bemrom::schema::set(&mut cfg, k, v).unwrap_or_else(|e| panic!("{e}"));
    }
    if let Err(e) = cfg.validate() {
        eprintln!("(refused: {e})");
    }
    let est = bemrom::resources::estimate_config(&cfg);
    let sizes = bemrom::resources::Sizes::of(&cfg);
    if only_estimate {
        println!("sizes {sizes:?}");
        for s in &est.stages {
            println!("{:<14} {:>12.1} MiB {:>9.2} s", s.name, s.bytes as f64 / 1048576.0, s.seconds);
        }
        println!("whole {:.1} MiB, {:.2} s", est.bytes() as f64 / 1048576.0, est.seconds());
        return;
    }
    let mut marks: Vec<(String, usize, f64)> = Vec::new();
    let wall = std::time::Instant::now();
    let mut on_stage = |s: &str| {
        // The peak since the last mark belongs to the stage before.
        marks.push((s.to_string(), peak_since_last(), cpu_seconds()));
    };
    // Past validation: measure whatever the model is asked about.
    let case =
        bemrom::Case::ignoring_limits(cfg.clone(), bemrom::Purpose::Flutter).unwrap_or_else(|e| panic!("{}", e[0]));
    let r = (|| {
        use bemrom::analysis::{aeroelastic_model, AeroModel, AeroOptions};
        let aero = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut on_stage)?;
        let (_, model) = aeroelastic_model(&case, &aero, &mut on_stage)?;
        on_stage("sweep");
        bemrom::aeroelastic::flutter::sweep(&model, &case.config().speeds.values(), false)
    })();
    marks.push(("end".into(), peak_since_last(), cpu_seconds()));
    let total_wall = wall.elapsed().as_secs_f64();
    println!("sizes {sizes:?}");
    println!("{:<14} {:>12} {:>12} {:>9} {:>9}", "stage", "peak MiB", "est. MiB", "CPU s", "est. s");
    let mib = |b: f64| b / 1048576.0;
    for (i, w) in marks.windows(2).enumerate() {
        let s = est.stages.get(i).copied();
        println!(
            "{:<14} {:>12.1} {:>12.1} {:>9.2} {:>9.2}",
            w[0].0,
            mib(w[1].1 as f64),
            mib(s.map_or(f64::NAN, |s| s.bytes as f64)),
            w[1].2 - w[0].2,
            s.map_or(f64::NAN, |s| s.seconds)
        );
    }
    let peak = marks.iter().skip(1).map(|m| m.1).max().unwrap_or(0);
    println!(
        "{:<14} {:>12.1} {:>12.1} {:>9.2} {:>9.2}   wall {total_wall:.2} s, {}",
        "whole",
        mib(peak as f64),
        mib(est.bytes() as f64),
        marks.last().unwrap().2 - marks[0].2,
        est.seconds(),
        match r {
            Ok(r) => format!("U_F = {:?}", r.flutter.map(|f| f.speed)),
            Err(e) => format!("error: {e}"),
        }
    );
}
