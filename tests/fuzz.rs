//! Fuzzing of the configuration reader, the validation and the flutter analysis, on
//! stable Rust without a fuzzing crate: a seeded generator of configurations built from
//! the parameter table (so that a new parameter is covered without a change here),
//! with values in, at the ends of, just outside and far outside each range; random JSON
//! texts; and mutations of valid configurations' texts.
//!
//! Checks, for every input:
//! * nothing panics (`catch_unwind`);
//! * every error names a field (`parameter`), or is the JSON parser's;
//! * a valid configuration whose estimate is small ([`RUN_SECONDS`]) runs, and its
//!   results are finite, the flutter speed inside the swept range, and its memory and
//!   time within the resource estimate ([`within_estimate`]);
//! * no valid configuration has an estimate above the limits (validation refuses those).
//!
//! `cargo test --release --test fuzz` runs a fixed seed briefly; `scripts/fuzz.sh
//! [minutes]` runs the ignored long test with a new seed for the given time. A finding
//! prints its input and seed; each becomes a regression test in tests/robustness.rs.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use bemrom::config::schema::{Access, PARAMS};
use bemrom::{Config, Error};
use serde_json::{Map, Number, Value};

/// A run is attempted when its estimated CPU time is below this (seconds): the fuzzer
/// looks for wrong answers on many small cases, not for slow ones.
const RUN_SECONDS: f64 = 1.5;

/// xorshift64*: reproducible without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.uniform() < p
    }
}

/// A number for a field of range [lo, hi]: inside (uniform, or log-uniform across
/// decades), at an end, just outside, or far outside (±1e308, 0, negative, NaN, ±∞ as
/// JSON writes them: null).
fn number(rng: &mut Rng, lo: f64, hi: f64, tame: bool) -> Value {
    let lo = if lo.is_finite() { lo } else { -1e3 };
    let hi = if hi.is_finite() { hi } else { 1e3 };
    let v = match rng.below(if tame { 7 } else { 12 }) {
        0..=4 => lo + (hi - lo) * rng.uniform(),
        5 if lo > 0.0 => (lo.ln() + (hi.ln() - lo.ln()) * rng.uniform()).exp(),
        5 | 6 => [lo, hi][rng.below(2)],
        7 => lo - (1e-9 + 1e-6 * rng.uniform()) * lo.abs().max(1.0),
        8 => hi + (1e-9 + 1e-6 * rng.uniform()) * hi.abs().max(1.0),
        9 => [0.0, -1.0, 1e308, -1e308, 5e-324, 1e-308, -0.0][rng.below(7)],
        10 => return Value::Null,
        _ => (rng.uniform() - 0.5) * 10f64.powi(rng.below(40) as i32 - 10),
    };
    Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// A count for a field of range [lo, hi], mostly small ones (so that runs are cheap).
fn integer(rng: &mut Rng, lo: f64, hi: f64, tame: bool) -> Value {
    let (lo, hi) = (lo.max(0.0) as u64, hi.min(1e9) as u64);
    match rng.below(if tame { 8 } else { 12 }) {
        0..=5 => Value::from(lo + rng.below(((hi - lo).min(30) + 1) as usize) as u64),
        6 => Value::from(lo + rng.below((hi - lo + 1) as usize) as u64),
        7 => Value::from([lo, hi][rng.below(2)]),
        8 => Value::from(hi + 1 + rng.below(10) as u64),
        9 => Value::from([0u64, u64::MAX, 1 << 53, u32::MAX as u64][rng.below(4)]),
        10 => Value::from(-(rng.below(5) as i64) - 1),
        _ => number(rng, lo as f64, hi as f64, false),
    }
}

/// A value of the wrong kind, or a name.
fn odd_value(rng: &mut Rng) -> Value {
    match rng.below(6) {
        0 => Value::Null,
        1 => Value::Bool(rng.chance(0.5)),
        2 => Value::String(["", "auto", "1", "NaN", "coarse", "x".repeat(300).as_str()][rng.below(6)].to_string()),
        3 => Value::Array(vec![Value::from(1), Value::from(2.5)]),
        4 => Value::Object(Map::new()),
        _ => Value::from(rng.uniform()),
    }
}

/// Puts `v` at the dotted key in `map` (`speeds.min` inside `speeds`).
fn insert(map: &mut Map<String, Value>, key: &str, v: Value) {
    match key.split_once('.') {
        None => {
            map.insert(key.to_string(), v);
        }
        Some((head, rest)) => {
            let inner = map.entry(head.to_string()).or_insert_with(|| Value::Object(Map::new()));
            if !inner.is_object() {
                *inner = Value::Object(Map::new());
            }
            if let Value::Object(m) = inner {
                insert(m, rest, v);
            }
        }
    }
}

/// A configuration as JSON: a random subset of the table's fields, each with a value
/// from its own range (or an odd one), sometimes an unknown key. Half the
/// configurations are tame: their values lie in or at the ends of the fixed ranges, so
/// that many are valid and run.
fn random_config(rng: &mut Rng) -> Value {
    let tame = rng.chance(0.5);
    let cfg = Config::default();
    let mut map = Map::new();
    // A complete speed range and, often, a small custom mesh, so that runs are cheap.
    insert(&mut map, "speeds.min", Value::from(0.1 + rng.uniform()));
    insert(&mut map, "speeds.max", Value::from(2.0 + 6.0 * rng.uniform()));
    insert(&mut map, "speeds.count", Value::from(2 + rng.below(40) as u64));
    if rng.chance(0.7) {
        insert(&mut map, "mesh.chordwise", Value::from(2 + rng.below(14) as u64));
        insert(&mut map, "mesh.spanwise", Value::from(1 + rng.below(8) as u64));
    }
    let p_field = if rng.chance(0.2) { 0.5 } else { 0.15 };
    for p in PARAMS.iter() {
        if !rng.chance(p_field) {
            continue;
        }
        let v = match &p.access {
            _ if !tame && rng.chance(0.05) => odd_value(rng),
            Access::Number { range, .. } => number(rng, range.lo.at(&cfg), range.hi.at(&cfg), tame),
            Access::Integer { range, .. } => integer(rng, range.lo.at(&cfg), range.hi.at(&cfg), tame),
            Access::Choice { choices, .. } => {
                let c = choices[rng.below(choices.len())].value;
                if p.key == "mesh" && c == "custom" {
                    continue;
                }
                Value::String(c.to_string())
            }
        };
        // A mesh preset replaces the custom counts.
        if p.key == "mesh" {
            map.remove("mesh");
        }
        if p.key.starts_with("mesh.") && map.get("mesh").is_some_and(Value::is_string) {
            map.remove("mesh");
            let other = if p.key == "mesh.chordwise" { "mesh.spanwise" } else { "mesh.chordwise" };
            insert(&mut map, other, Value::from(4));
        }
        insert(&mut map, p.key, v);
    }
    if !tame && rng.chance(0.03) {
        insert(&mut map, ["sigmaa", "mesh.wake_rows", "speeds.step", "fuselage.width"][rng.below(4)], Value::from(1));
    }
    Value::Object(map)
}

/// A mutation of a text: characters deleted, inserted, duplicated or swapped.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for _ in 0..1 + rng.below(4) {
        if chars.is_empty() {
            break;
        }
        let i = rng.below(chars.len());
        match rng.below(5) {
            0 => {
                chars.remove(i);
            }
            1 => chars.insert(
                i,
                ['{', '}', '[', ']', '"', ',', ':', '-', '0', '9', 'e', '.', '\u{feff}', 'é'][rng.below(14)],
            ),
            2 => {
                let j = (i + rng.below(20)).min(chars.len());
                let piece: Vec<char> = chars[i..j].to_vec();
                chars.splice(i..i, piece);
            }
            3 => {
                let j = rng.below(chars.len());
                chars.swap(i, j);
            }
            _ => chars.truncate(i),
        }
    }
    chars.into_iter().collect()
}

/// A random text of JSON tokens.
fn random_text(rng: &mut Rng) -> String {
    let tokens = ["{", "}", "[", "]", ",", ":", "\"sigma\"", "\"mesh\"", "1", "-0", "1e999", "null", "true", "\"", " "];
    (0..rng.below(30)).map(|_| tokens[rng.below(tokens.len())]).collect()
}

/// What a case did.
#[derive(Default, Debug)]
struct Tally {
    inputs: usize,
    parse_errors: usize,
    invalid: usize,
    refused_cost: usize,
    runs: usize,
    run_errors: usize,
}

/// A line of /proc/self/status in bytes (Linux; 0 elsewhere).
fn status_bytes(key: &str) -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(':'))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        .map_or(0, |kb| 1024 * kb)
}

/// Starts a measurement of the peak resident memory: resets the peak to the current
/// resident size (writing 5 to /proc/self/clear_refs) and returns that size.
fn start_peak() -> u64 {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
    status_bytes("VmRSS")
}

/// CPU seconds (user + system, every thread) of this process so far (Linux; 0
/// elsewhere): unlike the wall time, not inflated by other processes on the machine.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // After the command's closing parenthesis, from field 3: utime and stime are 14, 15.
    let f: Vec<&str> = stat.rsplit_once(')').map_or("", |r| r.1).split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    (tick(11) + tick(12)) / 100.0
}

/// Whether a run's measured memory and time lie within the estimate: the growth of the
/// resident memory during the run at most the estimate (which counts the program's
/// base too; what the allocator kept from earlier runs is reused first); with
/// `check_time`, the CPU time at most 4× the estimate plus 0.5 s (the sweep's budget is
/// 3× its plan, a doubled Krylov space is not in the estimate, and the clock ticks
/// 10 ms).
fn within_estimate(est: &bemrom::resources::Estimate, grown: u64, cpu: f64, check_time: bool) -> Result<(), String> {
    if grown > est.bytes() {
        return Err(format!("the memory grew by {} MiB, over the estimate {} MiB", grown >> 20, est.bytes() >> 20));
    }
    if check_time && cpu > 4.0 * est.seconds() + 0.5 {
        return Err(format!("{cpu:.2} s of CPU time, over the estimate {:.2} s", est.seconds()));
    }
    Ok(())
}

/// Checks one input; a finding is returned as its description.
fn check(text: &str, tally: &mut Tally, check_time: bool) -> Result<(), String> {
    tally.inputs += 1;
    let parsed = catch_unwind(|| Config::from_json_all(text)).map_err(|_| "panic in from_json_all".to_string())?;
    let cfg = match parsed {
        Ok(cfg) => cfg,
        Err(errors) => {
            tally.parse_errors += 1;
            for e in &errors {
                if e.parameter().is_none() && !matches!(e, Error::Parse { .. }) {
                    return Err(format!("a reading error without a field: {e}"));
                }
            }
            return Ok(());
        }
    };
    let errors = catch_unwind(AssertUnwindSafe(|| cfg.validate_all())).map_err(|_| "panic in validate_all")?;
    if let Some(e) = errors.iter().find(|e| e.parameter().is_none()) {
        return Err(format!("a validation error without a field: {e}"));
    }
    if errors.iter().any(|e| matches!(e, Error::TooCostly { .. })) {
        tally.refused_cost += 1;
        return Ok(());
    }
    if !errors.is_empty() {
        tally.invalid += 1;
        return Ok(());
    }
    // Valid: its text reads back to the same configuration.
    let back =
        Config::from_json(&cfg.to_json()).map_err(|e| format!("the valid configuration does not read back: {e}"))?;
    if back != cfg {
        return Err("the configuration's text reads back differently".into());
    }
    let est = bemrom::resources::estimate_config(&cfg);
    if !est.fits() {
        return Err(format!("valid, but estimated {} bytes and {:.0} s", est.bytes(), est.seconds()));
    }
    if est.seconds() > RUN_SECONDS {
        return Ok(());
    }
    tally.runs += 1;
    let before = start_peak();
    let start = cpu_seconds();
    let result = catch_unwind(AssertUnwindSafe(|| {
        bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
    }))
    .map_err(|_| "panic in the analysis".to_string())?;
    let (cpu, grown) = (cpu_seconds() - start, status_bytes("VmHWM").saturating_sub(before));
    within_estimate(&est, grown, cpu, check_time)?;
    match result {
        Err(e) => {
            tally.run_errors += 1;
            if e.parameter().is_none() {
                return Err(format!("an analysis error without a field: {e}"));
            }
        }
        Ok(r) => {
            let finite = r.frequencies.iter().all(|w| w.is_finite())
                && r.sweep.branches.iter().all(|b| b.damping.iter().chain(&b.frequency).all(|v| v.is_finite()));
            if !finite {
                return Err("a result that is not finite".into());
            }
            if let Some(f) = r.sweep.flutter {
                let (lo, hi) = (cfg.speeds.min, cfg.speeds.max);
                if !(f.speed.is_finite() && f.frequency.is_finite() && f.speed >= lo && f.speed <= hi) {
                    return Err(format!("flutter point U = {} outside [{lo}, {hi}]", f.speed));
                }
            }
        }
    }
    Ok(())
}

/// Runs the generator for `duration` (or `cases` inputs, whichever ends first) from
/// `seed`; panics with every finding.
fn fuzz(seed: u64, duration: Duration, cases: usize, check_time: bool) -> Tally {
    let mut rng = Rng(seed.max(1));
    let mut tally = Tally::default();
    let mut findings = Vec::new();
    let valid_text = Config::default().to_json();
    let start = Instant::now();
    while start.elapsed() < duration && tally.inputs < cases {
        let text = match rng.below(10) {
            0..=5 => random_config(&mut rng).to_string(),
            6 | 7 => {
                let text = random_config(&mut rng).to_string();
                mutate(&mut rng, &text)
            }
            8 => mutate(&mut rng, &valid_text),
            _ => random_text(&mut rng),
        };
        if let Err(finding) = check(&text, &mut tally, check_time) {
            eprintln!("FINDING (seed {seed:#x}, input {}): {finding}\n  {text}", tally.inputs);
            findings.push(finding);
        }
    }
    eprintln!("seed {seed:#x}, {:.0} s: {tally:?}", start.elapsed().as_secs_f64());
    assert!(findings.is_empty(), "{} findings: {findings:#?}", findings.len());
    tally
}

/// The suite's short run: a fixed seed, a few hundred inputs, some of them analysed.
/// (Times are the long run's to check: the suite asserts no speed.)
#[test]
fn fuzz_fixed_seed_briefly() {
    let t = fuzz(0x005E_ED0F_B3A1, Duration::from_secs(30), 200, false);
    // The generator reaches every outcome (else it tests less than it claims).
    assert!(t.parse_errors > 0 && t.invalid > 0 && t.runs > 0, "{t:?}");
}

/// The long run of scripts/fuzz.sh: `BEMROM_FUZZ_SECONDS` (default 60) from
/// `BEMROM_FUZZ_SEED` (default: from the clock, printed).
#[test]
#[ignore]
fn fuzz_long() {
    let seconds = std::env::var("BEMROM_FUZZ_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(60);
    let seed = std::env::var("BEMROM_FUZZ_SEED")
        .ok()
        .and_then(|s| u64::from_str_radix(s.trim_start_matches("0x"), 16).ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap().as_nanos() as u64
        });
    fuzz(seed, Duration::from_secs(seconds), usize::MAX, true);
}
