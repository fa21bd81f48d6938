//! The command-line tool run as a user runs it: every subcommand's text, JSON and CSV,
//! the SVG and OBJ files, `--structure` in SI units, the errors and their exit code, and
//! a closed standard output.
//!
//! The numbers are never written down here: each is compared with the library's own
//! call on the same configuration (the numerics may change; the CLI must print what the
//! library computes), and the formats with one another (the text's U_F is the JSON's,
//! the CSV's rows are the JSON's branches).
//!
//! Tolerances, used throughout:
//! * [`same`], 1e-12 relative: the binary runs the library's code on the same
//!   configuration (deterministic, single-threaded) and its JSON keeps every bit
//!   (serde_json's `float_roundtrip`), so the numbers agree exactly; the 1e-12 only keeps
//!   the test from failing on a last-bit difference, should the two builds ever differ.
//! * CSV values and the OBJ's coordinates are printed in Rust's shortest round-trip form
//!   and compare exactly.
//! * [`printed`]: a number in the text output with d decimals is the JSON's value to
//!   half a unit of its last digit, 0.5·10⁻ᵈ (plus 1e-12 for the rounding of the
//!   comparison itself).
//!
//! The runs use a small mesh ([`SMALL`]: tens of milliseconds a flutter analysis); only
//! `validate` computes its full table (about a minute).

use std::collections::HashSet;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

use bemrom::aero::motion;
use bemrom::analysis::{AeroModel, AeroOptions, AeroSolver, AERO_STAGES, FLUTTER_STAGES, STEADY_STAGES};
use bemrom::config::{schema, Fuselage};
use bemrom::geometry::Component;
use bemrom::reference::typical_section::{analyze, SectionAero};
use bemrom::report::Report;
use bemrom::{Branch, Config, FlutterPoint, MeshSpec};
use serde_json::Value;

/// The flags of a small case: 4 × 2 panels a surface, 10 wake rows, 6 aerodynamic modes.
const SMALL: [&str; 10] =
    ["--mesh", "custom", "--mesh-chordwise", "4", "--mesh-spanwise", "2", "--wake-rows", "10", "--aero-modes", "6"];

/// [`SMALL`] built through the library, not through the CLI's flags.
fn small() -> Config {
    Config { mesh: MeshSpec::Custom { chordwise: 4, spanwise: 2 }, wake_rows: 10, aero_modes: 6, ..Config::default() }
}

fn bemrom(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bemrom")).args(args).output().expect("bemrom runs")
}

/// `command` on the small case with `extra` flags.
fn small_args<'a>(command: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![command];
    args.extend(SMALL);
    args.extend(extra);
    args
}

/// Whether stderr holds nothing but `warning:` lines (the coarse-mesh warning, which
/// [`SMALL`] earns: `coarse_mesh_is_warned_about_on_stderr`).
fn only_warnings(stderr: &str) -> bool {
    stderr.lines().all(|l| l.starts_with("warning: "))
}

/// The standard output of a run that must succeed with nothing on stderr but warnings.
fn ok(args: &[&str]) -> String {
    let out = bemrom(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "bemrom {args:?}: {:?}\n{stderr}", out.status);
    assert!(only_warnings(&stderr), "bemrom {args:?} wrote to stderr:\n{stderr}");
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

#[test]
fn coarse_mesh_is_warned_about_on_stderr() {
    // SMALL (4 × 2) is coarser than the auto mesh: one warning naming both meshes; the
    // default (auto) mesh gets none. The warning does not touch standard output.
    let out = bemrom(&small_args("flutter", &["--format", "json"]));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success());
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("warning: 4 × 2 panels is coarser than the auto mesh (32 × 10)"), "{stderr}");
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["warnings"][0].as_str(), stderr.strip_prefix("warning: ").map(str::trim_end));
    let auto = bemrom(&["flutter", "--format", "json"]);
    assert!(auto.stderr.is_empty(), "{}", String::from_utf8_lossy(&auto.stderr));
}

fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("bemrom {args:?}: not JSON ({e}):\n{text}"))
}

/// The standard error of a run that must fail with exit status 2 and print nothing.
fn fails(args: &[&str]) -> String {
    let out = bemrom(args);
    let stderr = String::from_utf8(out.stderr).expect("UTF-8 errors");
    assert_eq!(out.status.code(), Some(2), "bemrom {args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "bemrom {args:?} printed {:?}", String::from_utf8_lossy(&out.stdout));
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

/// Equal but for the last bits (see the module's documentation).
fn same(a: f64, b: f64, what: &str) {
    assert!(a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()), "{what}: {a} ≠ {b}");
}

fn same_all(a: &[f64], b: &[f64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        same(*x, *y, &format!("{what}[{i}]"));
    }
}

/// `text`, printed with `decimals` decimals, is `value` (see the module's documentation).
fn printed(text: f64, value: f64, decimals: i32, what: &str) {
    let tol = 0.5 * 10f64.powi(-decimals) + 1e-12;
    assert!((text - value).abs() <= tol, "{what}: printed {text}, the value is {value}");
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap_or_else(|| panic!("not an array: {v}")).iter().map(f).collect()
}

/// The number just after `key` in `text` (after spaces; up to the first character that
/// cannot be part of it).
fn number_after(text: &str, key: &str) -> f64 {
    let at = text.find(key).unwrap_or_else(|| panic!("{key:?} not in:\n{text}")) + key.len();
    let rest = text[at..].trim_start();
    let end = rest.find(|c: char| !(c.is_ascii_digit() || "+-.e".contains(c))).unwrap_or(rest.len());
    rest[..end].parse().unwrap_or_else(|e| panic!("{key:?} is followed by {:?}: {e}", &rest[..end]))
}

/// The line of `text` that contains `key`.
fn line_with<'a>(text: &'a str, key: &str) -> &'a str {
    text.lines().find(|l| l.contains(key)).unwrap_or_else(|| panic!("no line with {key:?} in:\n{text}"))
}

/// A file in the temporary directory, unique to this process and `name`.
fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("bemrom-cli-{}-{name}", std::process::id()))
}

fn path(p: &std::path::Path) -> &str {
    p.to_str().expect("UTF-8 temporary path")
}

/// The timings of a report: the stages in order, then "total"; each a finite,
/// non-negative number of milliseconds, none beyond the total.
fn check_timings(timings: &[(String, f64)], stages: &[&str]) {
    let names: Vec<&str> = timings.iter().map(|t| t.0.as_str()).collect();
    let mut expected = stages.to_vec();
    expected.push("total");
    assert_eq!(names, expected);
    let total = timings.last().expect("total").1;
    for (name, ms) in timings {
        assert!(ms.is_finite() && *ms >= 0.0 && *ms <= total + 1e-9, "{name}: {ms} ms of {total}");
    }
}

/// A JSON object of stage timings, in the order of `stages` then "total" (the object's
/// keys come sorted).
fn timings_of(v: &Value, stages: &[&str]) -> Vec<(String, f64)> {
    let mut t: Vec<(String, f64)> =
        v.as_object().expect("timings object").iter().map(|(k, v)| (k.clone(), f(v))).collect();
    let order: Vec<&str> = stages.iter().copied().chain(["total"]).collect();
    t.sort_by_key(|t| order.iter().position(|s| *s == t.0));
    t
}

fn same_branches(a: &[Branch], b: &[Branch], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: branches");
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x.mode, y.mode, "{what}: branch numbers");
        same_all(&x.speed, &y.speed, &format!("{what}: branch {} speed", x.mode));
        same_all(&x.damping, &y.damping, &format!("{what}: branch {} damping", x.mode));
        same_all(&x.frequency, &y.frequency, &format!("{what}: branch {} frequency", x.mode));
        assert_eq!(x.converged, y.converged, "{what}: branch {} converged", x.mode);
    }
}

fn same_point(a: Option<&FlutterPoint>, b: Option<&FlutterPoint>, what: &str) {
    match (a, b) {
        (Some(a), Some(b)) => {
            same(a.speed, b.speed, &format!("{what}: speed"));
            same(a.frequency, b.frequency, &format!("{what}: frequency"));
            same(a.reduced_frequency, b.reduced_frequency, &format!("{what}: reduced frequency"));
            assert_eq!(a.branch, b.branch, "{what}: branch");
        }
        (None, None) => {}
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

fn same_option(a: Option<f64>, b: Option<f64>, what: &str) {
    match (a, b) {
        (Some(a), Some(b)) => same(a, b, what),
        (None, None) => {}
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

// --- config and parameters -------------------------------------------------------------

#[test]
fn config_prints_the_defaults_the_file_the_flags_and_set_in_that_order() {
    assert_eq!(Config::from_json(&ok(&["config"])).expect("config JSON"), Config::default());
    assert_eq!(Config::from_json(&ok(&small_args("config", &[]))).expect("config JSON"), small());
    // A file, the field flags over it, --set over the flags; --format json is the same.
    let file = temp("config.json");
    std::fs::write(&file, Config { sigma: 0.3, aspect_ratio: 3.0, ..small() }.to_json()).expect("write");
    let args =
        ["config", "--config", path(&file), "--sigma", "0.35", "--set", "sigma=0.45", "--set", "fuselage.length=8"];
    let expected =
        Config { sigma: 0.45, aspect_ratio: 3.0, fuselage: Fuselage { length: 8.0, ..Fuselage::default() }, ..small() };
    assert_eq!(Config::from_json(&ok(&args)).expect("config JSON"), expected);
    let mut with_json = args.to_vec();
    with_json.extend(["--format", "json"]);
    assert_eq!(ok(&with_json), ok(&args));
    let _ = std::fs::remove_file(file);
}

#[test]
fn parameters_prints_the_library_s_table() {
    let text = ok(&["parameters"]);
    assert_eq!(text, schema::markdown_table());
    for p in schema::PARAMS.iter() {
        assert!(text.contains(p.key), "{} not in the table", p.key);
    }
}

// --- steady ----------------------------------------------------------------------------

#[test]
fn steady_text_and_json_are_the_library_s_lift() {
    for extra in [&[][..], &["--body-diameter-ratio", "0.4"][..]] {
        let mut cfg = small();
        if !extra.is_empty() {
            cfg.body_diameter_ratio = 0.4;
        }
        let r = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
            .and_then(|case| bemrom::analysis::steady_wing(&case, 3.0, &mut |_| {}))
            .expect("library steady");
        let mut flags = extra.to_vec();
        flags.extend(["--alpha-deg", "3"]);
        let mut j_flags = flags.clone();
        j_flags.extend(["--format", "json"]);
        let j = json(&small_args("steady", &j_flags));
        same(f(&j["alpha_deg"]), 3.0, "alpha");
        same(f(&j["cl"]), r.cl, "C_L");
        same(f(&j["cl_alpha"]), r.slope.wing, "C_L_alpha");
        same(f(&j["cl_alpha_circulation"]), r.slope.circulation, "C_L_alpha (circulation)");
        assert_eq!(j["panels"]["body"], r.mesh.body_panels());
        assert_eq!(j["panels"]["wake"], r.mesh.wake_panels());
        assert_eq!((j["panels"]["chordwise"].as_u64(), j["panels"]["spanwise"].as_u64()), (Some(4), Some(2)));
        assert_eq!(j["kernel_evaluations"].as_u64(), Some(r.evaluations));
        let config: Config = serde_json::from_value(j["config"].clone()).expect("config");
        assert_eq!(config, cfg);
        check_timings(&timings_of(&j["timings"], &STEADY_STAGES), &STEADY_STAGES);

        let text = ok(&small_args("steady", &flags));
        let fuselage = r.mesh.components.iter().filter(|c| **c == Component::Body).count();
        let fuselage = if fuselage > 0 { format!(" + {fuselage} fuselage") } else { String::new() };
        let panels = format!(
            "{} body (4 × 2 per surface + 4 tip cap{fuselage}), {} wake",
            r.mesh.body_panels(),
            r.mesh.wake_panels()
        );
        assert!(line_with(&text, "panels").contains(&panels), "{text}");
        printed(number_after(&text, "alpha "), 3.0, 0, "alpha");
        printed(number_after(&text, "C_L "), r.cl, 5, "C_L");
        printed(number_after(&text, "C_L_alpha "), r.slope.wing, 5, "C_L_alpha");
        printed(number_after(line_with(&text, "Trefftz"), ""), r.slope.circulation, 5, "C_L_alpha (circulation)");
        for stage in STEADY_STAGES.iter().chain(&["total"]) {
            assert!(line_with(&text, "timings").contains(&format!(" {stage} ")), "{stage}: {text}");
        }
    }
}

// --- aero-modes ------------------------------------------------------------------------

#[test]
fn aero_modes_lists_the_model_s_kept_modes_then_the_rejected_ones() {
    let cfg = small();
    let model = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero)
        .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
        .expect("library model");
    let extra = 3;
    let j = json(&small_args("aero-modes", &["--extra", "3", "--format", "json"]));
    let delta = model.delta;
    same(f(&j["delta"]), delta, "δ");
    assert_eq!(j["body_panels"], model.mesh.body_panels());
    assert_eq!(j["wake_panels"], model.mesh.wake_panels());
    let rows = j["modes"].as_array().expect("modes");
    let n = model.modes.len();
    assert_eq!(rows.len(), n + extra, "the kept modes and --extra rejected ones");
    for (i, r) in rows.iter().enumerate() {
        let z = faer::c64::new(f(&r["z"][0]), f(&r["z"][1]));
        assert_eq!(r["kept"].as_bool(), Some(i < n), "row {i}: kept first");
        if let Some(m) = model.modes.get(i) {
            same(z.re, m.z.re, "Re z");
            same(z.im, m.z.im, "Im z");
            same(f(&r["residual"]), m.residual, "residual");
        } else {
            assert!(r["residual"].is_null());
            assert!(model.modes.iter().all(|m| (m.z - z).norm() > 1e-6), "row {i} rejected but kept: {z}");
        }
        // The derived columns: |z|, λ = ln z / δ (per b/U), and the ROM's rate κ = −λ
        // (docs/method.md §3.4).
        let lambda = z.ln() / delta;
        same(f(&r["abs_z"]), z.norm(), "|z|");
        same_all(&floats(&r["lambda"]), &[lambda.re, lambda.im], "λ");
        let kappa = bemrom::aero::rom::continuous_rate(z, delta).0;
        same_all(&floats(&r["kappa"]), &[kappa.re, kappa.im], "κ");
    }
    check_timings(&timings_of(&j["timings"], &AERO_STAGES), &AERO_STAGES);

    let text = ok(&small_args("aero-modes", &["--extra", "3"]));
    let header = format!(
        "{} body, {} wake panels, δ = {} b, {} modes kept",
        model.mesh.body_panels(),
        model.mesh.wake_panels(),
        delta,
        n
    );
    assert!(text.lines().next().expect("header").contains(&header), "{text}");
    // One table row per JSON row, numbered, with z (6 decimals), |z| (5) and λ (5).
    let table: Vec<&str> =
        text.lines().filter(|l| l.split_whitespace().next().is_some_and(|w| w.parse::<usize>().is_ok())).collect();
    assert_eq!(table.len(), rows.len(), "{text}");
    for (i, (line, r)) in table.iter().zip(rows).enumerate() {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w[0], (i + 1).to_string());
        let num = |s: &str| s.trim_end_matches('i').parse::<f64>().unwrap_or_else(|e| panic!("{s}: {e} in {line}"));
        printed(num(w[1]), f(&r["z"][0]), 6, "Re z");
        printed(num(w[2]), f(&r["z"][1]), 6, "Im z");
        printed(num(w[3]), f(&r["abs_z"]), 5, "|z|");
        printed(num(w[4]), f(&r["lambda"][0]), 5, "Re λ");
        printed(num(w[5]), f(&r["lambda"][1]), 5, "Im λ");
        assert_eq!(line.ends_with("kept"), i < n, "{line}");
    }
}

// --- response --------------------------------------------------------------------------

#[test]
fn response_is_the_library_s_harmonic_loads() {
    let cfg = small();
    let model = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero)
        .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
        .expect("library model");
    let (k, axis) = (0.3, 0.25);
    let x = axis * model.mesh.chord;
    for (name, solver_flag, solver) in [
        ("pitch", "rom", AeroSolver::Rom),
        ("plunge", "full", AeroSolver::FullOrder),
        ("pitch", "rom-discrete", AeroSolver::RomDiscrete),
    ] {
        let m = if name == "pitch" { motion::pitch(&model.mesh, x) } else { motion::plunge(&model.mesh) };
        let r = model.harmonic_response(&m, x, k, solver);
        let flags = ["--motion", name, "--solver", solver_flag, "--reduced-frequency", "0.3", "--axis", "0.25"];
        let mut j_flags = flags.to_vec();
        j_flags.extend(["--format", "json"]);
        let j = json(&small_args("response", &j_flags));
        let what = format!("{name} ({solver_flag})");
        assert_eq!(j["motion"], name);
        same(f(&j["reduced_frequency"]), k, "k");
        same(f(&j["axis"]), axis, "axis");
        assert_eq!(j["aero_modes"], model.modes.len());
        same_all(&floats(&j["cl"]), &[r.cl.re, r.cl.im], &format!("{what}: C_L"));
        same_all(&floats(&j["cm"]), &[r.cm.re, r.cm.im], &format!("{what}: C_M"));
        let sections = j["section_cl"].as_array().expect("section_cl");
        assert_eq!(sections.len(), 2, "one a strip");
        for (s, c) in sections.iter().zip(&r.section_cl) {
            same_all(&floats(s), &[c.re, c.im], &format!("{what}: section C_L"));
        }

        let text = ok(&small_args("response", &flags));
        let head =
            if name == "pitch" { "unit pitch (rad, nose-up) at k = 0.3" } else { "unit plunge (b, up) at k = 0.3" };
        assert!(text.contains(head) && text.contains("axis at 0.25 c"), "{text}");
        // "C_L = +re +imi   (|C_L| abs, phase deg deg)"
        let w: Vec<&str> = line_with(&text, "C_L =").split_whitespace().collect();
        let num = |s: &str| s.trim_end_matches('i').parse::<f64>().unwrap_or_else(|e| panic!("{s}: {e}"));
        printed(num(w[2]), r.cl.re, 5, "Re C_L");
        printed(num(w[3]), r.cl.im, 5, "Im C_L");
        printed(number_after(&text, "|C_L|"), r.cl.norm(), 5, "|C_L|");
        printed(number_after(&text, "phase"), r.cl.arg().to_degrees(), 2, "phase");
        let w: Vec<&str> = line_with(&text, "C_M =").split_whitespace().collect();
        printed(num(w[2]), r.cm.re, 5, "Re C_M");
        printed(num(w[3]), r.cm.im, 5, "Im C_M");
    }
}

// --- flutter ---------------------------------------------------------------------------

/// A flutter report compared with the library's analysis of `cfg`.
fn check_report(report: &Report, cfg: &Config, keep_roots: bool) {
    let lib = bemrom::Case::of(cfg)
        .and_then(|case| bemrom::analysis::flutter(&case, keep_roots, &mut |_| {}))
        .expect("library flutter");
    same_point(report.flutter.as_ref(), lib.sweep.flutter.as_ref(), "flutter point");
    same_option(report.divergence, lib.divergence, "divergence");
    same_all(&report.frequencies, &lib.frequencies, "in-vacuo frequencies");
    same_branches(&report.branches, &lib.sweep.branches, "branches");
    assert_eq!(report.crossings.len(), lib.sweep.crossings.len(), "crossings");
    for (a, b) in report.crossings.iter().zip(&lib.sweep.crossings) {
        same_point(Some(a), Some(b), "crossing");
    }
    match (&report.roots, &lib.sweep.roots) {
        (Some(a), Some(b)) => {
            assert_eq!(a.len(), b.len(), "roots: speeds");
            for (x, y) in a.iter().zip(b) {
                let flat = |r: &Vec<[f64; 2]>| r.iter().flatten().copied().collect::<Vec<f64>>();
                same_all(&flat(x), &flat(y), "roots");
            }
        }
        (None, None) => {}
        (a, b) => panic!("roots: {} vs {}", a.is_some(), b.is_some()),
    }
    assert_eq!(report.roots.is_some(), keep_roots);
    let (nc, ns) = cfg.panels();
    assert_eq!(
        (report.mesh.body, report.mesh.wake, report.mesh.chordwise, report.mesh.spanwise),
        (lib.panels.0, lib.panels.1, nc, ns)
    );
    assert_eq!(report.aero_states, lib.aero_states);
    assert_eq!(&report.config, cfg);
    check_timings(&report.timings, &FLUTTER_STAGES);
    // Every branch over the whole sweep.
    for b in &report.branches {
        same_all(&b.speed, &cfg.speeds.values(), "branch speeds");
    }
}

fn report(args: &[&str]) -> Report {
    let text = ok(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("bemrom {args:?}: not a report ({e})"))
}

#[test]
fn flutter_text_json_and_csv_agree_with_the_library_and_one_another() {
    let cfg = small();
    let r = report(&small_args("flutter", &["--format", "json"]));
    check_report(&r, &cfg, false);
    let f = r.flutter.expect("the small case flutters in U = 0.1 … 5 (its typical section does at 2.2)");

    // Text: the same numbers, rounded as printed.
    let text = ok(&small_args("flutter", &[]));
    let head = format!(
        "4 × 2 panels a surface ({} body, {} wake), {} aerodynamic states",
        r.mesh.body, r.mesh.wake, r.aero_states
    );
    assert!(text.lines().next().expect("header").contains(&head), "{text}");
    let freqs: Vec<f64> = line_with(&text, "in-vacuo frequencies")
        .split(':')
        .nth(1)
        .expect("a list")
        .split(',')
        .map(|s| s.trim().parse().expect("a frequency"))
        .collect();
    assert_eq!(freqs.len(), r.frequencies.len());
    for (t, v) in freqs.iter().zip(&r.frequencies) {
        printed(*t, *v, 5, "in-vacuo frequency");
    }
    printed(number_after(&text, "U_F ="), f.speed, 4, "U_F");
    printed(number_after(&text, "ω_F ="), f.frequency, 4, "ω_F");
    printed(number_after(&text, "k_F ="), f.reduced_frequency, 4, "k_F");
    assert_eq!(number_after(line_with(&text, "U_F ="), "branch"), f.branch as f64);
    match r.divergence {
        Some(u) => printed(number_after(&text, "U_D ="), u, 4, "U_D"),
        None => assert!(text.contains("divergence none"), "{text}"),
    }
    assert!(!text.contains("in SI"), "SI units only with --structure");

    // CSV: a row per branch and speed, in the JSON's order; the values are printed with
    // Rust's shortest round-trip form, so they read back to the same bits.
    let csv = ok(&small_args("flutter", &["--format", "csv"]));
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("branch,speed,damping,frequency"));
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or_else(|e| panic!("{l}: {e}"))).collect()).collect();
    let expected: Vec<Vec<f64>> = r
        .branches
        .iter()
        .flat_map(|b| (0..b.speed.len()).map(move |i| vec![b.mode as f64, b.speed[i], b.damping[i], b.frequency[i]]))
        .collect();
    assert_eq!(rows, expected);
    assert_eq!(csv, r.csv());
}

#[test]
fn flutter_all_roots_and_a_sweep_without_flutter() {
    let cfg = small();
    let r = report(&small_args("flutter", &["--all-roots", "--format", "json"]));
    check_report(&r, &cfg, true);
    let roots = r.roots.as_ref().expect("roots");
    assert_eq!(roots.len(), cfg.speeds.count);
    // Far below the flutter speed (U_F ≈ 1.5 here, 2.2 for the typical section).
    let low = Config { speeds: bemrom::config::SpeedRange { min: 0.1, max: 0.5, count: 5 }, ..small() };
    let r = report(&small_args("flutter", &["--speeds", "0.1:0.5:5", "--format", "json"]));
    check_report(&r, &low, false);
    assert!(r.flutter.is_none());
    let text = ok(&small_args("flutter", &["--speeds", "0.1:0.5:5"]));
    assert!(text.contains("flutter    none in U = 0.1 … 0.5"), "{text}");
}

/// The text of an SVG element and its descendants (the subscripts are `<tspan>`s).
fn text_of(n: roxmltree::Node) -> String {
    n.descendants().filter(|d| d.is_text()).filter_map(|d| d.text()).collect()
}

/// A parsed SVG document: well-formed XML, an `<svg>` root in the SVG namespace with its
/// size, and every `clip-path` reference defined.
fn parse_svg(text: &str) -> roxmltree::Document<'_> {
    let doc = roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("not well-formed XML: {e}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(root.tag_name().namespace(), Some("http://www.w3.org/2000/svg"));
    let (w, h) = (root.attribute("width").expect("width"), root.attribute("height").expect("height"));
    assert_eq!(root.attribute("viewBox"), Some(format!("0 0 {w} {h}").as_str()));
    let ids: HashSet<&str> = doc.descendants().filter_map(|n| n.attribute("id")).collect();
    for n in doc.descendants() {
        if let Some(c) = n.attribute("clip-path") {
            let id = c.strip_prefix("url(#").and_then(|c| c.strip_suffix(')')).expect("url(#id)");
            assert!(ids.contains(id), "clip-path {c} is not defined");
        }
    }
    doc
}

fn elements<'a, 'i>(doc: &'a roxmltree::Document<'i>, tag: &'a str) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    doc.descendants().filter(move |n| n.tag_name().name() == tag)
}

#[test]
fn flutter_svg_has_a_curve_per_branch_the_flutter_point_and_the_axes() {
    let file = temp("flutter.svg");
    let r = report(&small_args("flutter", &["--svg", path(&file), "--format", "json"]));
    let f = r.flutter.expect("the small case flutters");
    let text = std::fs::read_to_string(&file).expect("the SVG was written");
    let _ = std::fs::remove_file(&file);
    let doc = parse_svg(&text);
    let root = doc.root_element();
    assert_eq!((root.attribute("width"), root.attribute("height")), (Some("1000"), Some("460")));
    // A curve per branch in its colour and the analysis' width, in each of the two
    // graphs, and its legend sample.
    for i in 0..r.branches.len() {
        let colour = bemrom::render::plot::colour(i);
        let lines = elements(&doc, "polyline")
            .filter(|n| n.attribute("stroke") == Some(colour) && n.attribute("stroke-width") == Some("2.2"))
            .count();
        assert!(lines >= 3, "branch {}: {lines} polylines in {colour}", i + 1);
    }
    let texts: Vec<String> = elements(&doc, "text").map(text_of).collect();
    for (b, w0) in r.branches.iter().zip(&r.frequencies) {
        let entry = format!("branch {} (ω0 = {:.3})", b.mode, w0);
        assert!(texts.contains(&entry), "no legend entry {entry:?} in {texts:?}");
    }
    // The flutter point: a circle in each graph and in the legend, labelled with U_F
    // (and ω_F) as the JSON has them.
    assert_eq!(elements(&doc, "circle").count(), 3);
    assert!(texts.contains(&"flutter point".to_string()));
    assert!(texts.contains(&format!("UF = {:.3}", f.speed)), "{texts:?}");
    assert!(texts.contains(&format!("UF = {:.3}, ωF = {:.3}", f.speed, f.frequency)), "{texts:?}");
    // Axis labels and titles; the figure's title names the mesh.
    assert_eq!(texts.iter().filter(|t| *t == "U / (b ωθ)").count(), 2, "{texts:?}");
    assert!(texts.contains(&"g = Re λ / ωθ".to_string()) && texts.contains(&"ω / ωθ = Im λ / ωθ".to_string()));
    assert!(texts.iter().any(|t| t.starts_with("U-g: damping")) && texts.contains(&"U-ω: frequency".to_string()));
    assert!(texts.iter().any(|t| t.contains("aspect ratio 2, 4 × 2 panels")), "{texts:?}");
}

// --- typical-section -------------------------------------------------------------------

#[test]
fn typical_section_is_the_library_s_for_each_aerodynamics() {
    let cfg = small();
    for (name, aero) in
        [("theodorsen", SectionAero::Theodorsen), ("jones", SectionAero::Jones), ("steady", SectionAero::Steady)]
    {
        let case = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady).expect("a valid case");
        let lib = analyze(&case, aero, &cfg.speeds.values()).expect("library section");
        let j = json(&small_args("typical-section", &["--aero", name, "--format", "json"]));
        assert_eq!(j["aero"], name);
        let flutter: Option<FlutterPoint> = serde_json::from_value(j["flutter"].clone()).expect("flutter");
        same_point(flutter.as_ref(), lib.flutter.as_ref(), name);
        same_option(j["divergence"].as_f64(), lib.divergence, name);
        let branches: Vec<Branch> = serde_json::from_value(j["branches"].clone()).expect("branches");
        same_branches(&branches, &lib.branches, name);
        assert_eq!(branches.iter().map(|b| b.mode).collect::<Vec<_>>(), [1, 2]);

        let text = ok(&small_args("typical-section", &["--aero", name]));
        assert!(text.starts_with(&format!("bemrom typical-section: {name} aerodynamics")), "{text}");
        let f = lib.flutter.expect("the typical section flutters in U = 0.1 … 5");
        printed(number_after(&text, "U_F ="), f.speed, 4, "U_F");
        printed(number_after(&text, "ω_F ="), f.frequency, 4, "ω_F");
        printed(number_after(&text, "k_F ="), f.reduced_frequency, 4, "k_F");
        match lib.divergence {
            Some(u) => printed(number_after(&text, "U_D ="), u, 4, "U_D"),
            None => assert!(text.contains("divergence none")),
        }
    }
}

#[test]
fn typical_section_prints_the_flap_s_branch_when_the_flap_is_free() {
    // A free flap: the library's three branches, the third labelled "flap", in the JSON
    // and the text; a locked one prints the plunge–pitch section with no flap fields.
    let cfg = Config { flap: bemrom::config::Flap { chord_fraction: 0.2, ..Default::default() }, ..small() };
    let case = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady).expect("a valid case");
    let lib = analyze(&case, SectionAero::Theodorsen, &cfg.speeds.values()).expect("library section");
    let j = json(&small_args("typical-section", &["--flap-chord-fraction", "0.2", "--format", "json"]));
    let branches: Vec<Branch> = serde_json::from_value(j["branches"].clone()).expect("branches");
    same_branches(&branches, &lib.branches, "flap");
    assert_eq!(branches.iter().map(|b| b.mode).collect::<Vec<_>>(), [1, 2, 3]);
    assert_eq!(j["flap_branch"].as_u64(), Some(3));
    assert_eq!(j["labels"], serde_json::json!(["bending", "torsion", "flap"]));
    let flutter: Option<FlutterPoint> = serde_json::from_value(j["flutter"].clone()).expect("flutter");
    same_point(flutter.as_ref(), lib.flutter.as_ref(), "flap");
    same_option(j["divergence"].as_f64(), lib.divergence, "flap");

    let text = ok(&small_args("typical-section", &["--flap-chord-fraction", "0.2"]));
    assert!(line_with(&text, "bemrom typical-section:").contains("flap c_f 0.2 ω_β/ω_θ 1.5 x_β 0.0125 r_β 0.0346"));
    let f = lib.flutter.expect("the flap section flutters in U = 0.1 … 5");
    printed(number_after(&text, "U_F ="), f.speed, 4, "U_F");
    assert!(line_with(&text, "U_F =").ends_with(&format!("branch {} ({})", f.branch, lib.label(f.branch))), "{text}");
    for (b, label) in lib.branches.iter().zip(["bending", "torsion", "flap"]) {
        let line = line_with(&text, &format!("  branch {} ({label})", b.mode));
        printed(number_after(line, "ω"), b.frequency[0], 4, "the first frequency");
    }

    let locked = ok(&small_args("typical-section", &["--flap-chord-fraction", "0.2", "--set", "flap.hinge=locked"]));
    assert_eq!(locked, ok(&small_args("typical-section", &[])));
    let j = json(&small_args(
        "typical-section",
        &["--flap-chord-fraction", "0.2", "--set", "flap.hinge=locked", "--format", "json"],
    ));
    assert!(j.get("flap_branch").is_none() && j.get("labels").is_none());
}

// --- mesh ------------------------------------------------------------------------------

#[test]
fn mesh_text_json_svg_and_obj_count_the_library_s_panels() {
    for (body, extra) in [(false, &[][..]), (true, &["--body-diameter-ratio", "0.4"][..])] {
        let cfg = Config { body_diameter_ratio: if body { 0.4 } else { 0.0 }, ..small() };
        let mesh = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).expect("library mesh").mesh();
        let count = |c: Component| mesh.components.iter().filter(|x| **x == c).count();
        let (wing, cap, fuselage) = (count(Component::Wing), count(Component::TipCap), count(Component::Body));
        assert_eq!((wing, cap), (2 * 4 * 2, 4), "4 × 2 a surface, a tip cap of 4");
        assert_eq!(fuselage > 0, body);

        let mut flags = extra.to_vec();
        flags.extend(["--format", "json"]);
        let j = json(&small_args("mesh", &flags));
        assert_eq!(
            (j["wing"].as_u64(), j["tip_cap"].as_u64(), j["body"].as_u64()),
            (Some(wing as u64), Some(cap as u64), Some(fuselage as u64))
        );
        assert_eq!((j["wake"].as_u64(), j["strips"].as_u64()), (Some(mesh.wake_panels() as u64), Some(2)));
        same(f(&j["closure"]), mesh.closure().norm() / mesh.wetted_area(), "closure");
        same(f(&j["wetted_area"]), 2.0 * mesh.wetted_area(), "wetted area, both halves");
        same(f(&j["reference_area"]), mesh.reference_area, "reference area");

        let (svg, obj) = (temp(&format!("mesh{body}.svg")), temp(&format!("mesh{body}.obj")));
        let mut flags = extra.to_vec();
        flags.extend(["--svg", path(&svg), "--obj", path(&obj)]);
        let text = ok(&small_args("mesh", &flags));
        let head = format!(
            "{wing} wing + {cap} tip-cap + {fuselage} body panels a half, {} wake panels (2 strips)",
            mesh.wake_panels()
        );
        assert!(text.contains(&head), "{text}");
        printed(number_after(&text, "wetted area (both halves)"), f(&j["wetted_area"]), 4, "wetted area");
        printed(number_after(&text, "exposed reference area"), mesh.reference_area, 4, "reference area");
        assert!(number_after(&text, "|Σ s n|/S =") < 1e-12, "a closed surface: {text}");

        // The picture: one polygon a panel of the half model, the legend with the counts.
        let svg_text = std::fs::read_to_string(&svg).expect("the SVG was written");
        let doc = parse_svg(&svg_text);
        assert_eq!(elements(&doc, "polygon").count(), mesh.body_panels());
        let (corners, components) = bemrom::render::mesh_arrays(&mesh);
        let title = if body { "wing-body: AR 2, D/c 0.4" } else { "wing alone: AR 2" };
        let height = bemrom::render::fitted_height(&corners, &components, 900.0, title);
        let root = doc.root_element();
        assert_eq!(root.attribute("width"), Some("900"));
        assert_eq!(root.attribute("height").and_then(|h| h.parse::<f64>().ok()), Some(height));
        let texts: Vec<String> = elements(&doc, "text").map(text_of).collect();
        let mut legend = vec![format!("wing ({wing})"), format!("tip cap ({cap})")];
        if body {
            legend.push(format!("body ({fuselage})"));
        }
        for t in legend.iter().chain([&title.to_string(), &"x".into(), &"y".into(), &"z".into()]) {
            assert!(texts.contains(t), "{t:?} not in {texts:?}");
        }

        // The OBJ: both halves (the mirror image of each panel), four vertices a face,
        // one group per component, every index a vertex; it is the library's export.
        let obj_text = std::fs::read_to_string(&obj).expect("the OBJ was written");
        assert_eq!(obj_text, bemrom::render::mesh_obj(&mesh));
        let vertices: Vec<[f64; 3]> = obj_text
            .lines()
            .filter_map(|l| l.strip_prefix("v "))
            .map(|v| {
                let c: Vec<f64> = v.split_whitespace().map(|x| x.parse().expect("a coordinate")).collect();
                assert_eq!(c.len(), 3, "{v}");
                [c[0], c[1], c[2]]
            })
            .collect();
        let faces: Vec<Vec<usize>> = obj_text
            .lines()
            .filter_map(|l| l.strip_prefix("f "))
            .map(|l| l.split_whitespace().map(|i| i.parse().expect("an index")).collect())
            .collect();
        assert!(mesh.symmetric);
        assert_eq!(faces.len(), 2 * mesh.body_panels());
        assert_eq!(vertices.len(), 4 * faces.len());
        assert!(faces.iter().flatten().all(|i| (1..=vertices.len()).contains(i)));
        assert!(faces.iter().all(|f| f.len() == 4));
        // Both halves: y and −y alike.
        let y: f64 = vertices.iter().map(|v| v[1]).sum();
        let scale: f64 = vertices.iter().map(|v| v[1].abs()).sum();
        assert!(y.abs() <= 1e-12 * scale, "Σ y = {y} of Σ |y| = {scale}");
        let mut groups = Vec::new();
        let mut faces_in: Vec<usize> = Vec::new();
        for l in obj_text.lines() {
            if let Some(g) = l.strip_prefix("g ") {
                groups.push(g.to_string());
                faces_in.push(0);
            } else if l.starts_with("f ") {
                *faces_in.last_mut().expect("a face in a group") += 1;
            }
        }
        let mut expected = vec![("Wing".to_string(), 2 * wing), ("TipCap".into(), 2 * cap)];
        if body {
            expected.push(("Body".into(), 2 * fuselage));
        }
        let mut got: Vec<(String, usize)> = groups.into_iter().zip(faces_in).collect();
        got.sort();
        expected.sort();
        assert_eq!(got, expected);
        let _ = std::fs::remove_file(svg);
        let _ = std::fs::remove_file(obj);
    }
}

// --- a structure in SI units -----------------------------------------------------------

#[test]
fn structure_in_si_gives_m_per_s_and_hz_from_the_dimensionless_result() {
    // A wing of 0.3 m chord and 0.6 m semispan (AR 2) near Table 1's proportions.
    let (ei, gj, mass, inertia, ea, cg, chord, semispan, density): (f64, f64, f64, f64, f64, f64, f64, f64, f64) =
        (84.0, 41.0, 5.0, 0.028, 0.4, 0.45, 0.3, 0.6, 1.225);
    let file = temp("structure.json");
    let doc = serde_json::json!({
        "ei": ei, "gj": gj, "mass": mass, "inertia": inertia, "elastic_axis": ea,
        "centre_of_gravity": cg, "chord": chord, "semispan": semispan, "density": density,
    });
    std::fs::write(&file, doc.to_string()).expect("write");
    // The scales and Table 1's parameters, from the definitions (docs/method.md §2).
    let b = 0.5 * chord;
    let omega_theta = std::f64::consts::PI / (2.0 * semispan) * (gj / inertia).sqrt();
    let beta1 = bemrom::structure::beam::BETA1;
    let omega_h = (beta1 / semispan).powi(2) * (ei / mass).sqrt();
    let expected = Config {
        sigma: omega_h / omega_theta,
        a: 2.0 * ea - 1.0,
        x_alpha: (cg - ea) * chord / b,
        mass_ratio: mass / (std::f64::consts::PI * density * b * b),
        r_alpha: (inertia / (mass * b * b)).sqrt(),
        aspect_ratio: semispan / chord,
        ..small()
    };

    let r = report(&small_args("flutter", &["--structure", path(&file), "--format", "json"]));
    for (what, got, want) in [
        ("sigma", r.config.sigma, expected.sigma),
        ("a", r.config.a, expected.a),
        ("x_alpha", r.config.x_alpha, expected.x_alpha),
        ("mass_ratio", r.config.mass_ratio, expected.mass_ratio),
        ("r_alpha", r.config.r_alpha, expected.r_alpha),
        ("aspect_ratio", r.config.aspect_ratio, expected.aspect_ratio),
    ] {
        // The same formulas in another order: 1e-12 relative.
        same(got, want, what);
    }
    check_report(&r, &r.config.clone(), false);
    let f = r.flutter.expect("this structure flutters in U = 0.1 … 5");

    // The text: U_F in m/s = U_F/(bω_θ) · bω_θ, f_F in Hz = ω_F/ω_θ · ω_θ/2π, printed
    // with 2 and 3 decimals; b exactly, ω_θ with 3 decimals.
    let text = ok(&small_args("flutter", &["--structure", path(&file)]));
    let si = line_with(&text, "in SI");
    printed(number_after(si, "U_F ="), f.speed * b * omega_theta, 2, "U_F in m/s");
    printed(number_after(si, "f_F ="), f.frequency * omega_theta / (2.0 * std::f64::consts::PI), 3, "f_F in Hz");
    assert!(si.contains(" m/s,") && si.contains(" Hz "), "{si}");
    assert_eq!(number_after(si, "b ="), b);
    printed(number_after(si, "ω_θ ="), omega_theta, 3, "ω_θ in rad/s");
    printed(number_after(&text, "U_F ="), f.speed, 4, "U_F");

    // The typical section of the same structure, in SI units too.
    let case = bemrom::Case::of_purpose(&r.config, bemrom::Purpose::Steady).expect("a valid case");
    let lib = analyze(&case, SectionAero::Theodorsen, &r.config.speeds.values()).expect("library section");
    let fs = lib.flutter.expect("its typical section flutters");
    let text = ok(&small_args("typical-section", &["--structure", path(&file)]));
    let si = line_with(&text, "in SI");
    printed(number_after(si, "U_F ="), fs.speed * b * omega_theta, 2, "section U_F in m/s");
    printed(number_after(si, "f_F ="), fs.frequency * omega_theta / (2.0 * std::f64::consts::PI), 3, "section f_F");
    let _ = std::fs::remove_file(file);
}

// --- errors ----------------------------------------------------------------------------

/// The names of the invalid fields in `stderr`, one `error: invalid `name`` a line.
fn invalid_fields(stderr: &str) -> Vec<&str> {
    stderr.lines().filter_map(|l| l.strip_prefix("error: invalid `")).filter_map(|l| l.split('`').next()).collect()
}

#[test]
fn every_invalid_field_is_named_and_the_exit_status_is_2() {
    // Several at once, across the configuration, the format and a command's own flags.
    // (In the parameter table's order, then the format, then the command's own.)
    let e = fails(&small_args(
        "flutter",
        &["--sigma", "-1", "--set", "aspect_ratio=0", "--mass-ratio", "0", "--format", "xml"],
    ));
    assert_eq!(invalid_fields(&e), ["sigma", "mass_ratio", "aspect_ratio", "format"], "{e}");
    let e = fails(&small_args("response", &["--reduced-frequency", "20", "--axis", "5", "--sigma", "-1"]));
    assert_eq!(invalid_fields(&e), ["sigma", "reduced_frequency", "axis"], "{e}");
    let e = fails(&small_args("typical-section", &["--aero", "exact", "--format", "csv"]));
    assert_eq!(invalid_fields(&e), ["format", "aero"], "{e}");
    for (args, field) in [
        (small_args("steady", &["--alpha-deg", "45"]), "alpha_deg"),
        (small_args("mesh", &["--format", "csv"]), "format"),
        (small_args("aero-modes", &["--format", "csv"]), "format"),
        (small_args("config", &["--format", "csv"]), "format"),
        (small_args("flutter", &["--speeds", "5:1:10"]), "speeds.max"),
        (small_args("flutter", &["--speeds", "1:2"]), "speeds"),
        (small_args("flutter", &["--set", "nosuch=1"]), "set"),
        (vec!["flutter", "--mesh-chordwise", "2.5"], "mesh.chordwise"),
        (vec!["flutter", "--mesh", "custom", "--mesh-chordwise", "200", "--mesh-spanwise", "500"], "mesh"),
    ] {
        let e = fails(&args);
        assert_eq!(invalid_fields(&e), [field], "bemrom {args:?}: {e}");
    }
    // The expected range is given beside the value.
    let e = fails(&["config", "--sigma", "9"]);
    assert!(e.contains("got 9, expected") && e.contains("[0.001, 5]"), "{e}");
}

#[test]
fn bad_files_and_arguments_exit_with_2_and_say_why() {
    let missing = temp("no-such-config.json");
    let e = fails(&["flutter", "--config", path(&missing)]);
    assert!(e.starts_with("error: i/o error: ") && e.contains(path(&missing)), "{e}");

    let bad = temp("bad-config.json");
    std::fs::write(&bad, r#"{"sigma": 0.5, "sigmaa": 1}"#).expect("write");
    let e = fails(&["flutter", "--config", path(&bad)]);
    assert!(e.contains("could not parse") && e.contains(path(&bad)) && e.contains("\"sigmaa\""), "{e}");
    std::fs::write(&bad, r#"{"sigma": "#).expect("write");
    let e = fails(&["config", "--config", path(&bad)]);
    assert!(e.contains("could not parse") && e.contains(path(&bad)), "{e}");

    // A structure: a non-positive stiffness is named; a missing field too.
    std::fs::write(&bad, r#"{"ei": -1, "gj": 41, "mass": 5, "inertia": 0.028, "elastic_axis": 0.4, "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6, "density": 1.225}"#).expect("write");
    let e = fails(&small_args("flutter", &["--structure", path(&bad)]));
    assert_eq!(invalid_fields(&e), ["structure.ei"], "{e}");
    std::fs::write(&bad, r#"{"ei": 84}"#).expect("write");
    let e = fails(&small_args("flutter", &["--structure", path(&bad)]));
    assert_eq!(invalid_fields(&e), ["structure.gj"], "{e}");
    std::fs::write(&bad, r#"{"ei": null}"#).expect("write");
    let e = fails(&small_args("flutter", &["--structure", path(&bad)]));
    assert_eq!(invalid_fields(&e), ["structure.ei"], "{e}");
    std::fs::write(&bad, r#"{"ei": 84, "eii": 1}"#).expect("write");
    let e = fails(&small_args("flutter", &["--structure", path(&bad)]));
    assert!(invalid_fields(&e) == ["structure"] && e.contains("eii"), "{e}");
    let _ = std::fs::remove_file(bad);

    // The argument parser's own errors: the same exit status.
    let e = fails(&["flutter", "--bogus"]);
    assert!(e.contains("unexpected argument '--bogus'"), "{e}");
    let e = fails(&["flutter", "--wake-model", "cubic"]);
    assert!(e.contains("linear") && e.contains("constant"), "{e}");
    let e = fails(&["nosuchcommand"]);
    assert!(e.contains("unrecognized subcommand"), "{e}");
    let e = fails(&[]);
    assert!(e.contains("Usage:"), "{e}");
}

#[test]
fn input_is_strict_and_errors_name_the_users_field() {
    // Files are capped: /dev/zero is refused at once, by name.
    for flag in ["--config", "--structure"] {
        let start = std::time::Instant::now();
        let e = fails(&["config", flag, "/dev/zero"]);
        assert!(e.contains("/dev/zero") && e.contains("MiB"), "{e}");
        assert!(start.elapsed().as_secs_f64() < 10.0);
    }
    // A byte order mark is accepted; an unknown key inside the mesh is not.
    let file = temp("strict.json");
    std::fs::write(&file, "\u{feff}{\"sigma\": 0.5}").expect("write");
    let text = ok(&["config", "--config", path(&file)]);
    assert_eq!(serde_json::from_str::<Value>(&text).unwrap()["sigma"], 0.5);
    std::fs::write(&file, r#"{"mesh": {"chordwise": 16, "spanwise": 10, "wake_rows": 80}}"#).expect("write");
    let e = fails(&["config", "--config", path(&file)]);
    assert!(invalid_fields(&e) == ["mesh"] && e.contains("wake_rows"), "{e}");
    std::fs::write(&file, "[0.9, 0.3]").expect("write");
    let e = fails(&["config", "--config", path(&file)]);
    assert!(e.contains("must be a JSON object"), "{e}");
    std::fs::write(&file, r#"{"speeds": [1, 5, 10], "sigma": null}"#).expect("write");
    let e = fails(&["config", "--config", path(&file)]);
    assert_eq!(invalid_fields(&e), ["sigma", "speeds"], "{e}");
    let _ = std::fs::remove_file(file);
    // Unused fields are checked: this wrote a file --config could not read back.
    let e = fails(&["config", "--fuselage-length", "nan"]);
    assert_eq!(invalid_fields(&e), ["fuselage.length"], "{e}");
    // Negative values as separate arguments reach the range check.
    for (flag, value, field) in [
        ("--aspect-ratio", "-1", "aspect_ratio"),
        ("--aspect-ratio", "-inf", "aspect_ratio"),
        ("--sigma", "-.5", "sigma"),
        ("--wake-rows", "-3", "wake_rows"),
        ("--speeds", "-1:5:10", "speeds.min"),
    ] {
        let e = fails(&["config", flag, value]);
        assert_eq!(invalid_fields(&e), [field], "{flag} {value}: {e}");
    }
    // One wake row: wake_rows is to blame, not aero_modes. A wake whose modes the
    // eigenanalysis cannot use: refused before any work, by name. (The steady lift
    // takes both.)
    for (flag, value) in [("--wake-rows", "1"), ("--wake-length", "1e-9"), ("--wake-length", "2000")] {
        let e = fails(&["flutter", flag, value]);
        let field = flag[2..].replace('-', "_");
        assert_eq!(invalid_fields(&e), [field.as_str()], "{e}");
        ok(&["steady", flag, value]);
    }
    // Numbers are printed short: not 309 digits.
    let big = format!("1{}", "0".repeat(308));
    let e = fails(&["config", "--sigma", &big]);
    assert!(e.contains("got 1e308,") && e.len() < 150, "{e}");
    let e = fails(&["config", "--wake-rows", &big]);
    assert!(invalid_fields(&e) == ["wake_rows"] && e.len() < 150, "{e}");
    // A sweep too coarse to follow the branches: speeds.count, with a denser one.
    let e = fails(&small_args("flutter", &["--speeds", "0.1:1000:2"]));
    assert!(invalid_fields(&e) == ["speeds.count"] && e.contains("201 speeds"), "{e}");
}

#[test]
fn a_sweep_above_the_flutter_speed_has_no_flutter_point() {
    // The small case flutters at U ≈ 2.8: swept from 3, the flutter point is below the
    // range, so none is reported in it, and a warning says why.
    let out = bemrom(&small_args("flutter", &["--speeds", "3:10:10"]));
    assert!(out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("already unstable at the first speed U = 3"), "{stderr}");
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("flutter    below U = 3 (branch 2 already unstable there)"), "{text}");
    let out = bemrom(&small_args("flutter", &["--speeds", "3:10:10", "--format", "json"]));
    let r: Report = serde_json::from_slice(&out.stdout).expect("a report");
    assert!(r.flutter.is_none(), "{:?}", r.flutter);
    assert!(r.warnings.iter().any(|w| w.contains("already unstable")), "{:?}", r.warnings);
    assert!(r.crossings.iter().all(|c| (3.0..=10.0).contains(&c.speed)), "{:?}", r.crossings);
}

// --- a closed standard output ----------------------------------------------------------

#[test]
fn a_reader_that_goes_away_ends_the_run_quietly() {
    // 2000 speeds × 4 branches: some 450 kB of CSV (and more JSON), far beyond a pipe's
    // buffer (64 KiB on Linux), so the binary is still writing when the reader closes.
    for format in ["csv", "json"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_bemrom"))
            .args(small_args("flutter", &["--speeds", "0.1:5:2000", "--format", format]))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("bemrom starts");
        let mut reader = BufReader::new(child.stdout.take().expect("stdout"));
        let mut first = String::new();
        reader.read_line(&mut first).expect("a first line");
        assert!(first.starts_with(if format == "csv" { "branch," } else { "{" }), "{first}");
        drop(reader); // `| head -1`
        let out = child.wait_with_output().expect("bemrom ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{format}: {:?}\n{stderr}", out.status);
        assert!(only_warnings(&stderr), "{format}: {stderr}");
    }
    // Any other write error is one: a full disk is reported, with exit status 2.
    if let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") {
        let out = Command::new(env!("CARGO_BIN_EXE_bemrom")).arg("parameters").stdout(full).output().expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.starts_with("error: i/o error: standard output: ") && !stderr.contains("panicked"), "{stderr}");
    }
}

// --- validate --------------------------------------------------------------------------

#[test]
fn validate_markdown_is_the_json_table_and_its_rows_are_the_library_s() {
    // The two formats compute the whole table (about a minute each): run them at once.
    let spawn = |format: &str| {
        Command::new(env!("CARGO_BIN_EXE_bemrom"))
            .args(["validate", "--format", format])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("bemrom starts")
    };
    let (md, js) = (spawn("markdown"), spawn("json"));
    let finish = |child: std::process::Child| {
        let out = child.wait_with_output().expect("bemrom ends");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).expect("UTF-8")
    };
    let (md, js) = (finish(md), finish(js));
    let rows: Vec<Value> = serde_json::from_str(&js).expect("JSON rows");
    // NaN (no value) is written as null.
    let number = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let rows: Vec<bemrom::reference::validation::Row> = rows
        .iter()
        .map(|r| bemrom::reference::validation::Row {
            key: r["key"].as_str().expect("key").into(),
            quantity: r["quantity"].as_str().expect("quantity").into(),
            ours: number(&r["ours"]),
            reference: r["reference"].as_f64(),
            source: r["source"].as_str().expect("source").into(),
        })
        .collect();
    let keys: HashSet<&str> = rows.iter().map(|r| r.key.as_str()).collect();
    assert_eq!(keys.len(), rows.len(), "keys are unique");
    // The Markdown is the JSON's rows as the library formats them: a header, a rule and
    // one line of five cells a row.
    assert_eq!(md, bemrom::reference::validation::markdown(&rows));
    let lines: Vec<&str> = md.lines().collect();
    assert_eq!(lines.len(), rows.len() + 2);
    assert!(lines[0].starts_with("| quantity | bemrom | reference |"));
    for l in &lines[2..] {
        assert_eq!(l.matches(" | ").count(), 4, "{l}");
    }
    // Rows the library computes quickly: the typical section, and the default case's U_F.
    let section = bemrom::reference::validation::typical_section_table().expect("library rows");
    for s in &section {
        let r = rows.iter().find(|r| r.key == s.key).unwrap_or_else(|| panic!("no row {}", s.key));
        same(r.ours, s.ours, &s.key);
        assert_eq!((r.reference, &r.quantity), (s.reference, &s.quantity));
    }
    let default = bemrom::reference::validation::flutter_speed(&Config::default()).expect("library U_F");
    let r = rows.iter().find(|r| r.key == "flutter.paper.ar2.auto mesh").expect("the default case");
    same(r.ours, default.expect("the default case flutters"), "default U_F");
}

#[test]
fn mode_prints_the_library_root_in_every_format() {
    // `bemrom mode` at a given speed and branch is Model::root on the same case: its
    // eigenvalue, phase and per-panel arrays exactly; the CSV a row per panel corner.
    let model = bemrom::Case::of(&small()).and_then(|case| bemrom::Model::build(&case, &mut |_| {})).unwrap();
    let want = model.root(2.0, 2, Some(0.5)).unwrap();
    let v = json(&small_args("mode", &["--speed", "2", "--branch", "2", "--station", "0.5", "--format", "json"]));
    same_all(&floats(&v["eigenvalue"]), &want.eigenvalue, "eigenvalue");
    same(f(&v["tip"]["phase_deg"]), want.tip.phase_deg, "phase");
    same(f(&v["section"]["station"]), want.section.station, "station");
    same_all(&floats(&v["cp_re"]), &want.cp_re, "cp_re");
    same_all(&floats(&v["displacement_im"]), &want.displacement_im, "displacement_im");
    let csv = ok(&small_args("mode", &["--speed", "2", "--branch", "2", "--format", "csv"]));
    assert_eq!(csv.lines().count(), 1 + 4 * want.cp_re.len());
    let text = ok(&small_args("mode", &["--speed", "2", "--branch", "2"]));
    printed(number_after(line_with(&text, "eigenvalue"), "="), want.eigenvalue[0], 6, "Re λ");
    // OBJ frames over a period: one file each, the deformed corners of both halves.
    let obj = temp("mode.obj");
    ok(&small_args("mode", &["--speed", "2", "--branch", "2", "--obj", path(&obj), "--frames", "3"]));
    for k in 0..3 {
        let stem = obj.file_stem().unwrap().to_string_lossy().into_owned();
        let frame = obj.with_file_name(format!("{stem}_{k}.obj"));
        let body = std::fs::read_to_string(&frame).expect("an OBJ frame");
        assert_eq!(body.lines().filter(|l| l.starts_with("f ")).count(), 2 * want.cp_re.len(), "{frame:?}");
        std::fs::remove_file(frame).ok();
    }
    // Errors name the flag.
    assert!(fails(&small_args("mode", &["--speed", "2", "--branch", "9"])).contains("`branch`"));
    assert!(fails(&small_args("mode", &["--speed", "-1", "--branch", "1"])).contains("`speed`"));
    assert!(fails(&small_args("mode", &["--speed", "2", "--branch", "1", "--frames", "0"])).contains("`frames`"));
}

#[test]
fn time_response_prints_the_library_response_in_every_format() {
    let model = bemrom::Case::of(&small()).and_then(|case| bemrom::Model::build(&case, &mut |_| {})).unwrap();
    let spec = bemrom::aeroelastic::time_response::TimeResponseSpec {
        speed: 2.0,
        duration: 3.0,
        initial: "tip-plunge".into(),
        amplitude: 0.1,
        samples_per_period: 20,
    };
    let want = model.time_response(&spec).unwrap();
    let args = [
        "--speed",
        "2",
        "--duration",
        "3",
        "--initial",
        "tip-plunge",
        "--amplitude",
        "0.1",
        "--samples-per-period",
        "20",
    ];
    let mut with_json = args.to_vec();
    with_json.extend(["--format", "json"]);
    let v = json(&small_args("time-response", &with_json));
    same_all(&floats(&v["time"]), &want.time, "time");
    same_all(&floats(&v["tip_deflection"]), &want.tip_deflection, "tip_deflection");
    same_all(&floats(&v["tip_twist"]), &want.tip_twist, "tip_twist");
    same_all(&floats(&v["eigenvalue"]), &want.eigenvalue, "eigenvalue");
    let mut with_csv = args.to_vec();
    with_csv.extend(["--format", "csv"]);
    let csv = ok(&small_args("time-response", &with_csv));
    assert_eq!(csv.lines().count(), 1 + want.time.len());
    let svg = temp("response.svg");
    let mut with_svg = args.to_vec();
    with_svg.extend(["--svg", path(&svg)]);
    ok(&small_args("time-response", &with_svg));
    let doc = std::fs::read_to_string(&svg).unwrap();
    roxmltree::Document::parse(&doc).expect("well-formed SVG");
    std::fs::remove_file(svg).ok();
    // Every bad flag at once, by name.
    let e = fails(&small_args("time-response", &["--speed", "0", "--duration", "-2", "--initial", "mode:0"]));
    assert!(e.contains("`speed`") && e.contains("`duration`") && e.contains("`initial`"), "{e}");
}

#[test]
fn runs_over_the_memory_or_time_limits_are_refused_at_once() {
    // Runs far over the limits (unchecked they would take 4.6 GB and 152 s, over 6 GB
    // and 300 s, 2.24 GB). Each exits 2 at once (the 10 s bound catches a hang, not a
    // speed), naming a count and what fits.
    for (args, blamed) in [
        (&["--chordwise", "2", "--spanwise", "150", "--wake-rows", "2000"][..], &["mesh", "wake_rows"][..]),
        (&["--wake-rows", "2000", "--aero-modes", "4000"][..], &["aero_modes"][..]),
        (&["--chordwise", "76", "--spanwise", "50"][..], &["mesh"][..]),
    ] {
        let mut all = vec!["flutter"];
        all.extend(args);
        let start = std::time::Instant::now();
        let e = fails(&all);
        assert!(start.elapsed().as_secs_f64() < 10.0, "{args:?}: {:?}", start.elapsed());
        let fields = invalid_fields(&e);
        assert!(fields.len() == 1 && blamed.contains(&fields[0]), "{args:?}: {e}");
        assert!(e.contains("GiB") && e.contains("fits with"), "{e}");
    }
    // With the error estimate, the three runs count together (natively side by side):
    // 50 × 30 needs about 0.3 GiB, its refinements 75 × 30 and 50 × 45 about 0.7 GiB each.
    let e = fails(&["flutter", "--chordwise", "50", "--spanwise", "30", "--error-estimate"]);
    assert!(e.contains("three runs") && invalid_fields(&e) == ["mesh"], "{e}");
}

// --- the README's SI example (examples/tailplane.json) -----------------------------------

/// The README's example: the tailplane of examples/tailplane.json at 3 km with V_D =
/// 55 m/s EAS. Its U_F in m/s is the dimensionless U_F × bω_θ with b and ω_θ from the
/// file by the definitions (docs/method.md §2), EAS is TAS·√(ρ/ρ₀), V_D converts back to
/// 55 m/s EAS, and the README's printed lines are what the CLI prints.
#[test]
fn the_readme_si_example_gives_u_f_in_m_per_s_and_the_margin() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tailplane.json");
    let wing: Value = serde_json::from_str(&std::fs::read_to_string(file).expect("the example")).expect("JSON");
    let get = |k: &str| wing[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    let args = ["flutter", "--structure", file, "--altitude", "3", "--dive-speed-eas", "55"];
    let mut json_args = args.to_vec();
    json_args.extend(["--format", "json"]);
    let r: Value = serde_json::from_str(&ok(&json_args)).expect("JSON report");
    let (b, l) = (0.5 * get("chord"), get("semispan"));
    let omega_theta = std::f64::consts::PI / (2.0 * l) * (get("gj") / get("inertia")).sqrt();
    let si = &r["si"];
    let num = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    // The same formulas in another order: 1e-12 relative.
    same(num(&si["reference"]["omega_theta"]), omega_theta, "ω_θ");
    same(num(&si["speed_scale"]), b * omega_theta, "bω_θ");
    let u_f = num(&r["flutter"]["speed"]);
    let tas = num(&si["flutter"]["speed"]["tas"]);
    same(tas, u_f * b * omega_theta, "U_F TAS = U_F × bω_θ");
    // ISA at 3 km: 0.90925 kg/m³ (the 1976 table's 0.909 25, to its 5 digits).
    let rho = num(&si["reference"]["density"]);
    assert!((rho - 0.90925).abs() < 5e-6, "{rho}");
    same(num(&si["flutter"]["speed"]["eas"]), tas * (rho / 1.225).sqrt(), "EAS");
    same(
        num(&si["flutter"]["frequency_hz"]),
        num(&r["flutter"]["frequency"]) * omega_theta / std::f64::consts::TAU,
        "f_F",
    );
    // The margin: V_D back in m/s EAS is the 55 given; U_F clears 1.2 V_D.
    let m = &r["margin"];
    same(num(&m["design_dive_speed"]) * b * omega_theta * (rho / 1.225).sqrt(), 55.0, "V_D EAS");
    same(num(&si["required"]["eas"]), 66.0, "1.2 V_D EAS");
    let ratio = num(&m["ratio"]);
    same(ratio, u_f / num(&m["design_dive_speed"]), "U_F/V_D");
    assert_eq!(
        m["clears"],
        Value::Bool(ratio >= 1.2 && r["divergence"].as_f64().is_none_or(|u| u >= 1.2 * num(&m["design_dive_speed"])))
    );
    // The README shows this run: each of its lines but the timings is the CLI's.
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).expect("README");
    let shown = readme
        .split("$ bemrom flutter --structure examples/tailplane.json --altitude 3 --dive-speed-eas 55\n")
        .nth(1)
        .expect("the README shows the example's run")
        .split("```")
        .next()
        .expect("its block");
    let text = ok(&args);
    let printed: Vec<&str> = text.lines().collect();
    let lines: Vec<&str> = shown.lines().filter(|l| !l.trim_start().starts_with("timings")).collect();
    assert!(lines.len() >= 7, "{shown}");
    for line in lines {
        assert!(printed.contains(&line), "the README's line\n{line}\nis not in what the CLI prints:\n{text}");
    }
}

/// A `--structure` file's flap in SI units is Table 1's flap (docs/method.md §2.3): the
/// README's tailplane with an elevator over its outer half gives, bit for bit, the report
/// of the same file without the flap and `--set` of the Table 1 values it converts to,
/// and those are the definitions' (c_f = 1 − x_h, η = y/s, x_β = m_β d_β/(m b),
/// r_β = √(I_β/(m b²)), ω_β/ω_θ = 2πf_β/ω_θ with the root's m and b).
#[test]
fn a_structure_files_flap_is_the_set_of_its_table1_values() {
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tailplane.json");
    let wing: Value = serde_json::from_str(&std::fs::read_to_string(example).expect("the example")).expect("JSON");
    let get = |k: &str| wing[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    let mut flapped = wing.clone();
    for (key, v) in [
        ("flap_hinge", 0.75),
        ("flap_span_start", 0.8),
        ("flap_span_end", 1.6),
        ("flap_frequency", 25.0),
        ("flap_mass", 1.2),
        ("flap_centre_of_gravity", 0.03),
        ("flap_inertia", 0.012),
    ] {
        flapped[key] = serde_json::json!(v);
    }
    let file = temp("flapped.json");
    std::fs::write(&file, flapped.to_string()).expect("write");
    let args = |structure: &str, extra: &[String]| -> Value {
        let mut args = small_args("flutter", &["--structure", structure, "--altitude", "3", "--format", "json"]);
        args.extend(extra.iter().map(String::as_str));
        let mut v = json(&args);
        v.as_object_mut().expect("a report").remove("timings");
        v
    };
    let with = args(path(&file), &[]);
    let (b, m) = (0.5 * get("chord"), get("mass"));
    let omega_theta = std::f64::consts::PI / (2.0 * get("semispan")) * (get("gj") / get("inertia")).sqrt();
    let flap = &with["config"]["flap"];
    for (key, want) in [
        ("chord_fraction", 1.0 - 0.75),
        ("span_start", 0.8 / 1.6),
        ("span_end", 1.0),
        ("unbalance", 1.2 * 0.03 / (m * b)),
        ("gyration", (0.012 / (m * b * b)).sqrt()),
        ("frequency_ratio", std::f64::consts::TAU * 25.0 / omega_theta),
    ] {
        same(f(&flap[key]), want, key);
    }
    assert!(with["flap"].is_object(), "a flap's report: {}", with["flap"]);
    // The Table 1 values, each to its last bit ({:?} is Rust's shortest round trip).
    let sets: Vec<String> = ["chord_fraction", "span_start", "span_end", "frequency_ratio", "unbalance", "gyration"]
        .iter()
        .flat_map(|key| ["--set".to_string(), format!("flap.{key}={:?}", f(&flap[key]))])
        .collect();
    assert_eq!(args(example, &sets), with, "the file's flap vs --set {sets:?}");
    let _ = std::fs::remove_file(file);
}

/// The SI reference of a swept wing's `--structure` comes from the beam along the swept
/// elastic axis (L = s/cos Λ), as σ does: ω_θ of the unswept beam (L = s) would make its
/// m/s too high by 1/cos Λ. A straight-tapered wing of taper 1 has every chord
/// line at the quarter-chord's sweep, so Λ_ea = 30°.
#[test]
fn the_si_reference_of_a_swept_wing_is_its_swept_beams() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tailplane.json");
    let wing: Value = serde_json::from_str(&std::fs::read_to_string(file).expect("the example")).expect("JSON");
    let get = |k: &str| wing[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    let r: Value = serde_json::from_str(&ok(&small_args(
        "flutter",
        &["--structure", file, "--density", "1.225", "--sweep-deg", "30", "--format", "json"],
    )))
    .expect("JSON report");
    let l = get("semispan") / 30f64.to_radians().cos();
    let omega_theta = std::f64::consts::PI / (2.0 * l) * (get("gj") / get("inertia")).sqrt();
    same(r["si"]["reference"]["omega_theta"].as_f64().expect("ω_θ"), omega_theta, "ω_θ of the swept beam");
    // And σ = ω_h/ω_θ of that beam: ω_h = (β₁/L)²√(EI/m).
    let omega_h = (bemrom::structure::beam::BETA1 / l).powi(2) * (get("ei") / get("mass")).sqrt();
    same(r["config"]["sigma"].as_f64().expect("σ"), omega_h / omega_theta, "σ");
}

#[test]
fn study_gives_points_as_single_runs_and_its_series() {
    // The JSON: `points`, each with `value` and `flutter` as `bemrom flutter` has it
    // (here compared with the library's analysis of the same configuration), and
    // `series` when asked.
    let v = json(&small_args(
        "study",
        &["--param", "mass_ratio", "--values", "10:20:2", "--series", "body_diameter_ratio=0,0.4", "--format", "json"],
    ));
    let points = v["points"].as_array().expect("points");
    assert_eq!(points.len(), 4);
    assert_eq!(v["series"]["key"], "body_diameter_ratio");
    assert_eq!(floats(&v["series"]["values"]), [0.0, 0.4]);
    for p in points {
        let cfg = Config { mass_ratio: f(&p["value"]), body_diameter_ratio: f(&p["series"]), ..small() };
        let once =
            bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
        let want: FlutterPoint = once.sweep.flutter.expect("the small case flutters");
        let got: FlutterPoint = serde_json::from_value(p["flutter"].clone()).expect("a flutter point");
        same(got.speed, want.speed, "U_F");
        same(got.frequency, want.frequency, "ω_F");
        assert_eq!(got.branch, want.branch);
    }
    // Without a series: no `series`; the CSV has a row a point, the JSON's numbers.
    let v = json(&small_args("study", &["--param", "sigma", "--values", "0.3,0.5", "--format", "json"]));
    assert!(v.get("series").is_none());
    let csv = ok(&small_args("study", &["--param", "sigma", "--values", "0.3,0.5", "--format", "csv"]));
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 3);
    let u: f64 = rows[2].split(',').nth(1).unwrap().parse().unwrap();
    assert_eq!(u, f(&v["points"][1]["flutter"]["speed"]));
    // The SVG draws the curve; a bad spec names its field.
    let svg = temp("study.svg");
    ok(&small_args("study", &["--param", "sigma", "--values", "0.3,0.5", "--svg", path(&svg)]));
    let doc = std::fs::read_to_string(&svg).unwrap();
    assert!(doc.starts_with("<svg") && doc.contains("flutter speed"), "{}", &doc[..200.min(doc.len())]);
    std::fs::remove_file(svg).ok();
    let e = fails(&small_args("study", &["--param", "sigma", "--values", "0.3,0.5", "--series", "x_alpha"]));
    assert!(e.contains("`study.series`"), "{e}");
    let e = fails(&small_args("study", &["--param", "sigma", "--values", "0.3:0.5"]));
    assert!(e.contains("`study.values`") && e.contains("MIN:MAX:N"), "{e}");
}

/// The texts of an SVG file, which is removed.
fn svg_texts(file: &std::path::Path) -> (Vec<String>, String) {
    let text = std::fs::read_to_string(file).expect("the SVG was written");
    let _ = std::fs::remove_file(file);
    let doc = parse_svg(&text);
    (elements(&doc, "text").map(text_of).collect(), text)
}

/// A figure's text as the SVG holds it: the markup's subscripts are `<tspan>`s.
fn shown(markup: &str) -> String {
    markup.replace('_', "")
}

#[test]
fn response_svgs_draw_the_outputs_asked_and_their_numbers() {
    use bemrom::render::{number, output_label, unit_label};
    // The Bode plot: a legend entry with its unit per the input's, a curve in gain and
    // phase for each output asked, in the order asked.
    let file = temp("frf.svg");
    let flags = ["--output", "tip_twist", "--output", "lift_coefficient", "--points", "20", "--svg", path(&file)];
    ok(&small_args("frf", &flags));
    let (texts, svg) = svg_texts(&file);
    for want in ["tip twist (rad per b·ωθ)", "CL (per b·ωθ)", "reduced frequency k = ωb/U"] {
        assert!(texts.iter().any(|t| t == want), "{want} in {texts:?}");
    }
    let doc = parse_svg(&svg);
    let curves = |i: usize| {
        let colour = bemrom::render::plot::colour(i);
        elements(&doc, "polyline").filter(|n| n.attribute("stroke") == Some(colour)).count()
    };
    assert!(curves(0) >= 3 && curves(1) >= 3 && curves(2) == 0, "{} {} {}", curves(0), curves(1), curves(2));
    // The gust: a graph an output (the default four), each titled with its extremes, the
    // JSON's peaks.
    let file = temp("gust.svg");
    let v = json(&small_args("gust", &["--svg", path(&file), "--format", "json"]));
    let (texts, _) = svg_texts(&file);
    for name in bemrom::render::DEFAULT_OUTPUTS {
        let p = v["peaks"].as_array().unwrap().iter().find(|p| p["name"] == name).expect("its peak");
        let title =
            format!("{}: max {} at t = {}", output_label(name), number(f(&p["max"])), number(f(&p["max_time"])));
        assert!(texts.iter().any(|t| t.starts_with(&shown(&title))), "{title} in {texts:?}");
    }
    // The tuned gust: the peaks against H, each graph titled with its critical H.
    let file = temp("tuned.svg");
    let flags = ["--tuned", "--lengths", "5:30:4", "--output", "root_torque", "--svg", path(&file), "--format", "json"];
    let v = json(&small_args("gust", &flags));
    let (texts, _) = svg_texts(&file);
    let c = v["outputs"].as_array().unwrap().iter().find(|c| c["name"] == "root_torque").unwrap();
    let title = format!("root torque: tuned H = {} b", number(f(&c["critical_length"])));
    assert!(texts.iter().any(|t| t.starts_with(&title)), "{title} in {texts:?}");
    assert!(texts.iter().any(|t| t == "gradient distance H (b)"), "{texts:?}");
    // The spectra: the RMS in the legend, the JSON's.
    let file = temp("psd.svg");
    let v = json(&small_args("turbulence", &["--output", "root_shear", "--svg", path(&file), "--format", "json"]));
    let (texts, _) = svg_texts(&file);
    let c = v["outputs"].as_array().unwrap().iter().find(|c| c["name"] == "root_shear").unwrap();
    let entry = format!("root shear: RMS {} {}", number(f(&c["rms"])), unit_label("rho*b^4*omega_theta^2"));
    assert!(texts.iter().any(|t| t == &shown(&entry)), "{entry} in {texts:?}");
    // A name no output has is refused before any work, a flap's on a wing without one
    // once its responses are known; --output draws, so it needs --svg.
    let e = fails(&small_args("gust", &["--output", "lift", "--svg", path(&temp("no.svg"))]));
    assert!(e.contains("`output`") && e.contains("lift_coefficient"), "{e}");
    let e = fails(&small_args("frf", &["--output", "hinge_moment", "--svg", path(&temp("no.svg"))]));
    assert!(e.contains("`output`") && e.contains("\"hinge_moment\""), "{e}");
    assert!(!temp("no.svg").exists());
    let out = bemrom(&small_args("turbulence", &["--output", "root_shear"]));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--svg"));
}

#[test]
fn turbulence_of_a_structure_in_si_units_has_its_scales() {
    // As a gust's record: each output's SI unit and factor, the time and speed scales;
    // the numbers themselves are the dimensionless run's.
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tailplane.json");
    let v = json(&small_args("turbulence", &["--structure", file, "--altitude", "3", "--format", "json"]));
    let [seconds, speed] = [f(&v["si"][0]), f(&v["si"][1])];
    let g = json(&small_args("gust", &["--structure", file, "--altitude", "3", "--format", "json"]));
    same(seconds, f(&g["si"][0]), "1/ω_θ");
    same(speed, f(&g["si"][1]), "bω_θ");
    let units: Vec<&str> = v["outputs"].as_array().unwrap().iter().map(|c| c["si"]["unit"].as_str().unwrap()).collect();
    assert_eq!(units, ["-", "-", "N", "N*m", "N*m", "m", "rad", "m/s^2"]);
    for (c, o) in v["outputs"].as_array().unwrap().iter().zip(g["outputs"].as_array().unwrap()) {
        same(f(&c["si"]["factor"]), f(&o["si"]["factor"]), "factor");
    }
    let svg = temp("psd-si.svg");
    ok(&small_args("turbulence", &["--structure", file, "--altitude", "3", "--svg", path(&svg)]));
    let (texts, _) = svg_texts(&svg);
    assert!(texts.iter().any(|t| t == "frequency f (Hz)"), "{texts:?}");
}

// --- the work a run does once (src/audit.rs) ----------------------------------------------

/// The counts of `bemrom args` with `BEMROM_AUDIT` set, from the `audit:` line it writes
/// last on stderr: (checks of the configuration, conversions of an SI structure).
fn audit_counts(args: &[&str]) -> (usize, usize) {
    let out = Command::new(env!("CARGO_BIN_EXE_bemrom")).args(args).env("BEMROM_AUDIT", "1").output().expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "bemrom {args:?}: {:?}\n{stderr}", out.status);
    let line = stderr.lines().last().and_then(|l| l.strip_prefix("audit: ")).unwrap_or_else(|| panic!("{stderr}"));
    let count = |key: &str| -> usize {
        let field = line.split(' ').find_map(|f| f.strip_prefix(key)?.strip_prefix('='));
        field.and_then(|n| n.parse().ok()).unwrap_or_else(|| panic!("no {key} in {line:?}"))
    };
    (count("validations"), count("si_conversions"))
}

#[test]
fn a_run_checks_its_case_once_and_converts_its_structure_once() {
    // The case is resolved once and every stage takes it: the configuration is checked
    // once, the SI structure converted once (not again for the SI results).
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tailplane.json");
    assert_eq!(audit_counts(&["flutter", "--structure", file, "--altitude", "3"]), (1, 1));
    assert_eq!(audit_counts(&["flutter"]), (1, 0));
    // The 2-D reference takes the same case.
    assert_eq!(audit_counts(&["typical-section", "--structure", file, "--altitude", "3"]), (1, 1));
}

#[test]
fn gust_gives_histories_peaks_and_a_tuned_sweep_with_errors_by_field() {
    // The issue's form: arrays `time` and one per output, and `peaks`.
    let v = json(&["gust", "--length", "12.5", "--amplitude", "1", "--format", "json"]);
    let n = v["time"].as_array().unwrap().len();
    assert!(n > 100 && v["gust_velocity"].as_array().unwrap().len() == n);
    for o in v["outputs"].as_array().unwrap() {
        assert_eq!(o["values"].as_array().unwrap().len(), n, "{}", o["name"]);
    }
    assert_eq!(v["peaks"].as_array().unwrap().len(), v["outputs"].as_array().unwrap().len());
    let t = json(&["gust", "--tuned", "--lengths", "5:50:3", "--speed", "2", "--format", "json"]);
    assert_eq!(t["lengths"], serde_json::json!([5.0, 27.5, 50.0]));
    assert_eq!(t["outputs"][0]["max"].as_array().unwrap().len(), 3);
    // Every bad flag at once, by field; a rule without a structure; a sweep without --tuned.
    let e = fails(&["gust", "--tuned", "--lengths", "50:5:3", "--amplitude", "nan", "--speed", "-1"]);
    for field in ["`length_max`", "`amplitude`", "`speed`"] {
        assert!(e.contains(field), "{field}: {e}");
    }
    assert!(fails(&["gust", "--lengths", "5:50:3"]).contains("`lengths`"));
    assert!(fails(&["gust", "--design", "cs-25"]).contains("`design`"));
    assert!(fails(&["gust", "--amplitude-eas", "5"]).contains("`amplitude_eas`"));
}

#[test]
fn point_masses_are_set_as_json_or_by_cell_and_their_errors_name_the_row() {
    let whole =
        json(&["flutter", "--set", r#"point_masses=[{"station": 1, "mass": 0.4, "offset": 1}]"#, "--format", "json"]);
    let cells = json(&[
        "flutter",
        "--set",
        "point_masses.0.station=1",
        "--set",
        "point_masses.0.mass=0.4",
        "--set",
        "point_masses.0.offset=1",
        "--format",
        "json",
    ]);
    assert_eq!(whole["flutter"]["speed"], cells["flutter"]["speed"]);
    let bare = json(&["flutter", "--format", "json"]);
    assert!(whole["flutter"]["speed"].as_f64().unwrap() < bare["flutter"]["speed"].as_f64().unwrap());
    // A file's rows, strictly read.
    let dir = std::env::temp_dir().join(format!("bemrom-masses-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("c.json");
    std::fs::write(&file, r#"{"point_masses": [{"station": 0.5, "mass": 1}, {"station": 2, "mass": 1, "ofset": 0}]}"#)
        .unwrap();
    let e = fails(&["flutter", "--config", file.to_str().unwrap()]);
    assert!(e.contains("row 1: the unknown key \"ofset\"") && e.contains("did you mean `offset`"), "{e}");
    std::fs::write(&file, r#"{"point_masses": [{"station": 2, "mass": 0}]}"#).unwrap();
    let e = fails(&["flutter", "--config", file.to_str().unwrap()]);
    assert!(
        e.contains("`point_masses.station`: got 2 in row 0") && e.contains("`point_masses.mass`: got 0 in row 0"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).ok();
    let e = fails(&["flutter", "--set", "point_masses.3.mass=1"]);
    assert!(e.contains("a row index in [0, 0]"), "{e}");
}

#[test]
fn a_beam_table_is_read_strictly_and_its_order_checked_by_row() {
    let table = r#"beam_table=[{"station":0,"ei":1,"gj":1,"mass":1,"inertia":1},{"station":1,"ei":0.5,"gj":0.5,"mass":0.7,"inertia":0.5}]"#;
    let taper = json(&[
        "flutter",
        "--beam-taper-ei",
        "0.5",
        "--beam-taper-gj",
        "0.5",
        "--beam-taper-mass",
        "0.7",
        "--beam-taper-inertia",
        "0.5",
        "--format",
        "json",
    ]);
    let v = json(&["flutter", "--set", table, "--format", "json"]);
    let (a, b) = (v["flutter"]["speed"].as_f64().unwrap(), taper["flutter"]["speed"].as_f64().unwrap());
    assert!((a / b - 1.0).abs() < 1e-9, "the linear table {a} against the taper {b}");
    let e = fails(&[
        "flutter",
        "--set",
        r#"beam_table=[{"station":0,"ei":1,"gj":1,"mass":1,"inertia":1},{"station":0.7,"ei":1,"gj":1,"mass":1,"inertia":1},{"station":0.4,"ei":1,"gj":1,"mass":1,"inertia":1}]"#,
    ]);
    assert!(e.contains("0.4 in row 2 after 0.7") && e.contains("a last row at η = 1"), "{e}");
    let e = fails(&["flutter", "--set", table, "--beam-taper-ei", "0.5"]);
    assert!(e.contains("`beam_taper`"), "{e}");
    let e = fails(&["flutter", "--set", r#"beam_table=[{"station":0,"ei":1}]"#]);
    assert!(e.contains("`beam_table.gj`: got nothing in row 0"), "{e}");
}

#[test]
fn a_structure_s_point_masses_in_si_are_the_table_1_rows() {
    // 0.3 kg at the tip (0.6 m), 0.15 m aft of the elastic axis, on a wing of 5 kg/m and
    // b = 0.15 m: 0.4 m·b at η = 1, one semichord aft. The same U_F to round-off.
    let dir = std::env::temp_dir().join(format!("bemrom-si-masses-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wing = r#""ei": 84, "gj": 41, "mass": 5, "inertia": 0.028, "elastic_axis": 0.4, "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6, "density": 1.225"#;
    let (si, plain) = (dir.join("si.json"), dir.join("plain.json"));
    std::fs::write(&si, format!(r#"{{{wing}, "point_masses": [{{"station": 0.6, "mass": 0.3, "offset": 0.15}}]}}"#))
        .unwrap();
    std::fs::write(&plain, format!("{{{wing}}}")).unwrap();
    let a = json(&["flutter", "--structure", si.to_str().unwrap(), "--format", "json"]);
    let b = json(&[
        "flutter",
        "--structure",
        plain.to_str().unwrap(),
        "--set",
        r#"point_masses=[{"station":1,"mass":0.4,"offset":1}]"#,
        "--format",
        "json",
    ]);
    let (ua, ub) = (a["flutter"]["speed"].as_f64().unwrap(), b["flutter"]["speed"].as_f64().unwrap());
    assert!((ua / ub - 1.0).abs() < 1e-12, "{ua} against {ub}");
    std::fs::write(&si, format!(r#"{{{wing}, "point_masses": [{{"station": 0.7, "mass": 0.3}}]}}"#)).unwrap();
    let e = fails(&["flutter", "--structure", si.to_str().unwrap()]);
    assert!(e.contains("`structure.point_masses.station`: got 0.7 in row 0"), "{e}");
    std::fs::write(&si, format!(r#"{{{wing}, "point_masses": [{{"station": 0.5, "mass": null}}]}}"#)).unwrap();
    let e = fails(&["flutter", "--structure", si.to_str().unwrap()]);
    assert!(e.contains("`structure.point_masses.mass`: got row 0: null"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_structure_s_spanwise_table_in_si_is_the_table_1_rows() {
    // The same wing with its outer half stepped down and its c.g. 3 cm further aft
    // there: 0.6, 0.7, 0.8, 0.75 of the root's EI, GJ, m, I_α beyond y = 0.3 m, and the
    // c.g. at 55 % of the chord, 0.1 of the chord = 0.2 b aft of the root's 45 %. The same
    // U_F as the Table 1 rows to round-off; a linear table as the tip values' taper to
    // the eigensolver's stopping test (1e-9, tests/structure.rs).
    let dir = std::env::temp_dir().join(format!("bemrom-si-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.json");
    let run = |text: String, extra: &[&str]| {
        std::fs::write(&file, text).unwrap();
        let mut args = vec!["flutter", "--structure", file.to_str().unwrap(), "--format", "json"];
        args.extend_from_slice(extra);
        json(&args)["flutter"]["speed"].as_f64().unwrap()
    };
    let air = r#""elastic_axis": 0.4, "chord": 0.3, "semispan": 0.6, "density": 1.225"#;
    let row = |y: f64, f: [f64; 4], cg: f64| {
        format!(
            r#"{{"station": {y}, "ei": {}, "gj": {}, "mass": {}, "inertia": {}, "centre_of_gravity": {cg}}}"#,
            84.0 * f[0],
            41.0 * f[1],
            5.0 * f[2],
            0.028 * f[3]
        )
    };
    let (one, step) = ([1.0; 4], [0.6, 0.7, 0.8, 0.75]);
    let table = [row(0.0, one, 0.45), row(0.3, one, 0.45), row(0.3, step, 0.55), row(0.6, step, 0.55)].join(", ");
    let si = run(format!(r#"{{{air}, "beam_table": [{table}]}}"#), &[]);
    let t1 = |eta: f64, f: [f64; 4], shift: f64| {
        format!(
            r#"{{"station":{eta},"ei":{},"gj":{},"mass":{},"inertia":{},"cg_shift":{shift}}}"#,
            f[0], f[1], f[2], f[3]
        )
    };
    let rows = [t1(0.0, one, 0.0), t1(0.5, one, 0.0), t1(0.5, step, 0.2), t1(1.0, step, 0.2)].join(",");
    let wing = r#""ei": 84, "gj": 41, "mass": 5, "inertia": 0.028, "centre_of_gravity": 0.45"#;
    let set = format!("beam_table=[{rows}]");
    let table1 = run(format!("{{{air}, {wing}}}"), &["--set", &set]);
    assert!((si / table1 - 1.0).abs() < 1e-12, "{si} against {table1}");
    // Beside a table the root's fields may be given if they are its first row's.
    let given = run(format!(r#"{{{air}, {wing}, "beam_table": [{table}]}}"#), &[]);
    assert_eq!(given, si);
    let linear = [row(0.0, one, 0.45), row(0.6, step, 0.45)].join(", ");
    let tips = r#""ei_tip": 50.4, "gj_tip": 28.7, "mass_tip": 4, "inertia_tip": 0.021"#;
    let (a, b) =
        (run(format!(r#"{{{air}, "beam_table": [{linear}]}}"#), &[]), run(format!("{{{air}, {wing}, {tips}}}"), &[]));
    assert!((a / b - 1.0).abs() < 1e-9, "{a} against {b}");
    // Errors name the field and the row.
    let fails_with = |text: String, want: &str| {
        std::fs::write(&file, text).unwrap();
        let e = fails(&["flutter", "--structure", file.to_str().unwrap()]);
        assert!(e.contains(want), "{e}");
    };
    fails_with(format!(r#"{{{air}, "ei": 80, "beam_table": [{table}]}}"#), "`structure.ei`: got 80");
    fails_with(format!(r#"{{{air}, "ei_tip": 50, "beam_table": [{table}]}}"#), "`structure.ei_tip`");
    let far = [row(0.0, one, 0.45), row(0.7, step, 0.45)].join(", ");
    fails_with(format!(r#"{{{air}, "beam_table": [{far}]}}"#), "`structure.beam_table.station`: got 0.7 in row 1");
    let short = r#"{"station": 0, "ei": 84, "gj": 41, "mass": 5, "inertia": 0.028}"#;
    fails_with(
        format!(r#"{{{air}, "beam_table": [{short}]}}"#),
        "`structure.beam_table.centre_of_gravity`: got nothing in row 0",
    );
    let bad = [row(0.0, one, 0.45), row(0.6, [1.0, 1.0, -1.0, 1.0], 0.45)].join(", ");
    fails_with(format!(r#"{{{air}, "beam_table": [{bad}]}}"#), "`structure.beam_table.mass`: got -5 in row 1");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_pazy_wing_is_near_its_published_beam_and_doublet_lattice_results() {
    // examples/pazy.json and pazy-tip-mass.json (scripts/pazy.py from the UM/NAST beam of
    // UM-A2SRL/AePW3-LDWG, skin on; docs/validation.md, "The Pazy wing"). The published
    // in-vacuo frequencies of that beam (03_2023_JA_Riso_Cesnik/01_Modal_Undeformed/
    // 00_Comparisons/GFEM_vs_Beam.xlsx; with the tip mass 01_2022_SciTech_Riso_Cesnik/
    // 01_Modal_Undeformed/frequencies.xlsx), bending 1 and 2, torsion 1, bending 3: within
    // 1 % (measured −0.10 … +0.90 %: the converted beam leaves out the bend-twist coupling,
    // the bending rotary inertia and the spanwise c.g. offsets; an independent element
    // model of the same conversion is 0.7 % above in bending 2 and 3 too). The linear
    // flutter point of the shell model with the doublet lattice (03_2023_JA_Riso_Cesnik/
    // 05_Flutter_Undeformed/00_Comparisons/GFEM_vs_Beam.xlsx: 67.301 m/s, 34.722 Hz without
    // the tip mass, torsion; 86.525 m/s, 16.159 Hz with it, bending 2): U_F within 3 %
    // (measured −1.5 %, +2.4 % on the auto mesh: an 18 % thick section against a flat
    // lattice, the beam's couplings), f_F within 5 % (−0.1 %, +4.2 %: the tip-mass case
    // flutters at k 0.06, where the frequency moves fast along the branch).
    let cases = [
        ("pazy.json", [4.1906, 28.4932, 41.8789, 83.0646], (67.301, 34.722, 3)),
        ("pazy-tip-mass.json", [4.0277, 27.8954, 38.5836, 82.5691], (86.525, 16.159, 2)),
    ];
    for (file, published, (u_f, f_f, branch)) in cases {
        let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
        let r = json(&["flutter", "--config", &path, "--format", "json"]);
        let hz: Vec<f64> = r["si"]["frequencies_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        for (ours, theirs) in hz.iter().zip(published) {
            assert!((ours / theirs - 1.0).abs() < 0.01, "{file}: {hz:?} against {published:?}");
        }
        let speed = r["si"]["flutter"]["speed"]["tas"].as_f64().unwrap();
        let freq = r["si"]["flutter"]["frequency_hz"].as_f64().unwrap();
        assert!((speed / u_f - 1.0).abs() < 0.03, "{file}: U_F {speed} m/s against {u_f}");
        assert!((freq / f_f - 1.0).abs() < 0.05, "{file}: f_F {freq} Hz against {f_f}");
        assert_eq!(r["flutter"]["branch"].as_u64(), Some(branch), "{file}: the branch");
    }
    // The structure is the file's or --structure's, not both.
    let path = format!("{}/examples/pazy.json", env!("CARGO_MANIFEST_DIR"));
    let tail = format!("{}/examples/tailplane.json", env!("CARGO_MANIFEST_DIR"));
    let e = fails(&["flutter", "--config", &path, "--structure", &tail]);
    assert!(e.contains("`structure`") && e.contains("one structure"), "{e}");
}
