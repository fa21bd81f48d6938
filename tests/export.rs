//! The state-space export, the flutter margin and the air of a dimensional analysis, run
//! through the CLI as a user runs them (docs/usage.md), checked against the sweep, the
//! beam's statics and the standard atmosphere.
//!
//! Tolerances:
//! * 1e-9 relative (to max(1, |λ|)) between the eigenvalues of the exported A and the
//!   sweep's roots: both are eigenvalues of A(U) computed by faer from the same matrix
//!   (the JSON keeps every bit), so they agree to round-off; 1e-9, far above it, still
//!   tells a wrong matrix or a wrong speed at once.
//! * Between numpy's eigenvalues and faer's: two LAPACK-style QR algorithms on the same
//!   bits differ by ~1e-15·‖A‖·(condition of the eigenvalue); 1e-9 leaves room for the
//!   aerodynamic states' worse conditioning.
//! * The speed form against A at another speed: −(P₀ + U P₁)⁻¹(R₀ + U R₁ + U² R₂) is a
//!   second LU of the same P; 1e-10 relative to ‖A‖.
//! * The static tip deflection and twist: with every mode of the beam kept, the modal
//!   sum is the finite-element statics, exact for a cubic (tip load) and linear (tip
//!   torque) field, so only round-off and the aerodynamic stiffness ρU²K_a at U = 1e-4
//!   remain (~1e-8 relative): 1e-6.

use std::path::PathBuf;
use std::process::{Command, Output};

use faer::Mat;
use serde_json::Value;

/// A small case: 4 × 2 panels a surface, 10 wake rows, 6 aerodynamic modes (tests/cli.rs).
const SMALL: [&str; 10] =
    ["--mesh", "custom", "--mesh-chordwise", "4", "--mesh-spanwise", "2", "--wake-rows", "10", "--aero-modes", "6"];

fn bemrom(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bemrom")).args(args).output().expect("bemrom runs")
}

fn args<'a>(command: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut out = vec![command];
    out.extend(SMALL);
    out.extend(extra);
    out
}

fn ok(args: &[&str]) -> String {
    let out = bemrom(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "bemrom {args:?}: {:?}\n{stderr}", out.status);
    assert!(stderr.lines().all(|l| l.starts_with("warning: ")), "bemrom {args:?} wrote:\n{stderr}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("JSON output")
}

/// The names of the invalid fields of a failed run (exit status 2).
fn fails(args: &[&str]) -> Vec<String> {
    let out = bemrom(args);
    assert_eq!(out.status.code(), Some(2), "bemrom {args:?} should fail: {out:?}");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    stderr
        .lines()
        .filter_map(|l| l.strip_prefix("error: invalid `"))
        .filter_map(|l| l.split('`').next())
        .map(String::from)
        .collect()
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("bemrom-export-{}-{name}", std::process::id()))
}

fn matrix(v: &Value) -> Mat<f64> {
    let rows = v.as_array().expect("rows");
    let n = rows.len();
    let m = rows.first().and_then(|r| r.as_array()).map_or(0, |r| r.len());
    Mat::from_fn(n, m, |i, j| rows[i][j].as_f64().expect("a number"))
}

fn names(v: &Value) -> Vec<String> {
    v.as_array().expect("names").iter().map(|s| s.as_str().expect("a name").to_string()).collect()
}

fn eigenvalues(a: &Mat<f64>) -> Vec<[f64; 2]> {
    a.eigenvalues().expect("eigenvalues").iter().map(|z| [z.re, z.im]).collect()
}

fn norm(m: &Mat<f64>) -> f64 {
    (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| (i, j))).map(|(i, j)| m[(i, j)].abs()).fold(0.0, f64::max)
}

/// Every eigenvalue of `a` has one of `b` within `tol`·max(1, |λ|), one to one.
fn same_spectrum(a: &[[f64; 2]], b: &[[f64; 2]], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: {} vs {} eigenvalues", a.len(), b.len());
    let mut taken = vec![false; b.len()];
    for x in a {
        let d = |y: &[f64; 2]| ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2)).sqrt();
        let (j, dist) = b
            .iter()
            .enumerate()
            .filter(|(j, _)| !taken[*j])
            .map(|(j, y)| (j, d(y)))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .expect("a candidate");
        let scale = (x[0] * x[0] + x[1] * x[1]).sqrt().max(1.0);
        assert!(dist <= tol * scale, "{what}: {x:?} is {dist:e} from the nearest, {:?}", b[j]);
        taken[j] = true;
    }
}

#[test]
fn the_exported_a_has_the_sweep_s_roots_at_that_speed() {
    let sweep = json(&args("flutter", &["--speeds", "0.5:4:8", "--all-roots", "--format", "json"]));
    let k = 3;
    let u = sweep["branches"][0]["speed"][k].as_f64().expect("a speed");
    let roots: Vec<[f64; 2]> = sweep["roots"][k]
        .as_array()
        .expect("roots at every speed")
        .iter()
        .map(|z| [z[0].as_f64().expect("re"), z[1].as_f64().expect("im")])
        .collect();
    let speed = format!("{u:?}");
    let s = json(&args("state-space", &["--speeds", "0.5:4:8", "--speed", &speed, "--format", "json"]));
    assert_eq!(s["speed"].as_f64(), Some(u));
    let a = matrix(&s["A"]);
    let ev = eigenvalues(&a);
    same_spectrum(&ev, &roots, 1e-9, "A's eigenvalues against the sweep's roots");
    // Each tracked branch's root at that speed is one of them.
    for b in sweep["branches"].as_array().expect("branches") {
        let z = [b["damping"][k].as_f64().expect("g"), b["frequency"][k].as_f64().expect("ω")];
        let nearest =
            ev.iter().map(|e| ((e[0] - z[0]).powi(2) + (e[1] - z[1]).powi(2)).sqrt()).fold(f64::MAX, f64::min);
        let scale = (z[0] * z[0] + z[1] * z[1]).sqrt().max(1.0);
        assert!(nearest <= 1e-9 * scale, "branch {} at U = {u}: {z:?} is {nearest:e} from A's eigenvalues", b["mode"]);
    }

    // Names and sizes: 4 structural modes (q̇, q), 6 aerodynamic states at most.
    let (states, inputs, outputs) = (names(&s["states"]), names(&s["inputs"]), names(&s["outputs"]));
    let nq = inputs.len();
    assert_eq!(nq, 4);
    let na = states.len() - 2 * nq;
    assert!((1..=7).contains(&na), "{states:?}");
    assert_eq!(&states[..2], ["qdot_1", "qdot_2"]);
    assert_eq!(states[nq], "q_1");
    assert_eq!(states[2 * nq], "c_1");
    assert_eq!(outputs[..3], ["tip_deflection", "tip_twist", "q_1"]);
    let n = states.len();
    let (b, c, d) = (matrix(&s["B"]), matrix(&s["C"]), matrix(&s["D"]));
    assert_eq!((a.nrows(), a.ncols(), b.nrows(), b.ncols()), (n, n, n, nq));
    assert_eq!((c.nrows(), c.ncols(), d.nrows(), d.ncols()), (2 + nq, n, 2 + nq, nq));
    assert_eq!(norm(&d), 0.0);
    // The q outputs pick the states q.
    for i in 0..nq {
        for j in 0..n {
            assert_eq!(c[(2 + i, j)], if j == nq + i { 1.0 } else { 0.0 });
        }
    }

    // The speed form rebuilds A and B, here and at another speed.
    let f = &s["speed_form"];
    let (p0, p1, r0, r1, r2, e) =
        (matrix(&f["P0"]), matrix(&f["P1"]), matrix(&f["R0"]), matrix(&f["R1"]), matrix(&f["R2"]), matrix(&f["E"]));
    use faer::linalg::solvers::Solve;
    for (v, want_a, want_b) in [(u, a.clone(), b.clone()), (3.25, Mat::zeros(0, 0), Mat::zeros(0, 0))] {
        let (want_a, want_b) = if want_a.nrows() == 0 {
            let other = json(&args("state-space", &["--speed", "3.25", "--format", "json"]));
            (matrix(&other["A"]), matrix(&other["B"]))
        } else {
            (want_a, want_b)
        };
        let p = &p0 + v * &p1;
        let r = &r0 + v * &r1 + (v * v) * &r2;
        let lu = p.partial_piv_lu();
        let rebuilt_a = -lu.solve(&r);
        let rebuilt_b = lu.solve(&e);
        assert!(norm(&(&rebuilt_a - &want_a)) <= 1e-10 * norm(&want_a), "A at U = {v}");
        assert!(norm(&(&rebuilt_b - &want_b)) <= 1e-10 * norm(&want_b), "B at U = {v}");
    }
}

#[test]
fn the_static_gain_is_the_cantilever_s_tip_deflection_and_twist() {
    // Every mode of a 4-element beam (12 = 3 n_e): the modal sum is the FE statics,
    // exact for a tip force (w cubic) and a tip torque (θ linear). At U = 1e-4 the air
    // barely loads the wing: the steady state of q̄̇ = A q̄ + B u is y = −C A⁻¹ B u.
    let s = json(&args(
        "state-space",
        &["--beam-elements", "4", "--struct-modes", "12", "--speed", "1e-4", "--format", "json"],
    ));
    let (a, b, c) = (matrix(&s["A"]), matrix(&s["B"]), matrix(&s["C"]));
    use faer::linalg::solvers::Solve;
    let gain = -(&c * a.partial_piv_lu().solve(&b));
    // A tip force F = 1 at the elastic axis: Q_i = w_i(L), the tip deflection row of C;
    // a tip torque T = 1: Q_i = θ_i(L), its twist row.
    let nq = b.ncols();
    let force = Mat::from_fn(nq, 1, |i, _| c[(0, nq + i)]);
    let torque = Mat::from_fn(nq, 1, |i, _| c[(1, nq + i)]);
    let (w, theta) = (&gain * &force, &gain * &torque);
    // Table 1 in the model's units (b = 1, ρ = 1, ω_θ = 1; docs/method.md §2): L = AR·c = 4,
    // m = μ̃π, EI = m(σL²/β₁²)², GJ = m r_α² (2L/π)².
    let cfg = bemrom::Config::default();
    let l = cfg.aspect_ratio * 2.0;
    let m = cfg.mass_ratio * std::f64::consts::PI;
    let beta1 = bemrom::structure::beam::BETA1;
    let ei = m * (cfg.sigma * l * l / (beta1 * beta1)).powi(2);
    let gj = m * cfg.r_alpha * cfg.r_alpha * (2.0 * l / std::f64::consts::PI).powi(2);
    let (w_exact, theta_exact) = (l.powi(3) / (3.0 * ei), l / gj);
    assert!((w[(0, 0)] - w_exact).abs() <= 1e-6 * w_exact, "tip deflection {} vs FL³/3EI = {w_exact}", w[(0, 0)]);
    assert!((theta[(1, 0)] - theta_exact).abs() <= 1e-6 * theta_exact, "tip twist {} vs TL/GJ", theta[(1, 0)]);
    // A force at the elastic axis does not twist the wing, a torque does not bend it
    // (the stiffness is uncoupled; the static unbalance is inertial).
    assert!(theta[(0, 0)].abs() <= 1e-6 * theta_exact * 1.0, "{}", theta[(0, 0)]);
    assert!(w[(1, 0)].abs() <= 1e-6 * w_exact, "{}", w[(1, 0)]);
}

/// The Python interpreter: `$PYTHON`, else `python3`; `None` (with the reason printed)
/// when it has no numpy.
fn python_with_numpy() -> Option<String> {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    match Command::new(&python).args(["-c", "import numpy"]).output() {
        Ok(out) if out.status.success() => Some(python),
        Ok(out) => {
            let why = String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or("").to_string();
            println!("skipped: `{python} -c \"import numpy\"` failed: {why}");
            None
        }
        Err(e) => {
            println!("skipped: no `{python}` ({e}); set PYTHON to an interpreter with numpy");
            None
        }
    }
}

#[test]
fn the_python_file_runs_and_prints_the_eigenvalues_of_a() {
    let s = json(&args("state-space", &["--speed", "2.5", "--format", "json"]));
    let file = temp("ss.py");
    ok(&args("state-space", &["--speed", "2.5", "--format", "python", "--output", file.to_str().expect("path")]));
    let text = std::fs::read_to_string(&file).expect("the file");
    assert!(text.contains("import numpy as np") && text.contains("A = np.array(["), "{}", &text[..200]);
    let Some(python) = python_with_numpy() else { return };
    let out = Command::new(&python).arg(&file).output().expect("python runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let printed: Vec<[f64; 2]> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().expect("a float")).collect();
            [v[0], v[1]]
        })
        .collect();
    same_spectrum(&printed, &eigenvalues(&matrix(&s["A"])), 1e-9, "numpy's eigenvalues of the .py's A");
    // Its arrays are the JSON's to the bit, and state_matrices rebuilds A and B.
    let dir = file.parent().expect("dir").to_str().expect("path").to_string();
    let module = file.file_stem().expect("stem").to_str().expect("name").replace('-', "_");
    let module_file = file.with_file_name(format!("{module}.py"));
    std::fs::copy(&file, &module_file).expect("copy");
    let check = format!(
        "import sys, json; sys.path.insert(0, {dir:?}); import {module} as m; import numpy as np\n\
         A, B = m.state_matrices(m.speed)\n\
         print(float(np.abs(A - m.A).max() / np.abs(m.A).max()), float(np.abs(B - m.B).max() / np.abs(m.B).max()))\n\
         print(json.dumps({{'A': m.A.tolist(), 'C': m.C.tolist(), 'states': m.states}}))"
    );
    let out = Command::new(&python).args(["-c", &check]).output().expect("python runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let mut lines = stdout.lines();
    let errs: Vec<f64> = lines.next().expect("errors").split_whitespace().map(|x| x.parse().expect("f")).collect();
    assert!(errs[0] <= 1e-10 && errs[1] <= 1e-10, "state_matrices(speed) against A, B: {errs:?}");
    let back: Value = serde_json::from_str(lines.next().expect("arrays")).expect("json");
    assert_eq!(back["A"], s["A"]);
    assert_eq!(back["C"], s["C"]);
    assert_eq!(back["states"], s["states"]);
    let _ = std::fs::remove_file(file);
    let _ = std::fs::remove_file(module_file);
}

/// The assignments `name = [ rows ];` of a MATLAB script, parsed strictly: each row a
/// line of comma-separated numbers ending in `;`, the matrix closed by `];`.
fn matlab_matrices(text: &str) -> Vec<(String, Vec<Vec<f64>>)> {
    let mut out = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if line.starts_with('%') || line.trim().is_empty() {
            continue;
        }
        assert!(line.ends_with(';') || line.ends_with('['), "a statement not ended by `;`: {line}");
        if let Some(name) = line.strip_suffix(" = [") {
            let mut rows = Vec::new();
            loop {
                let row = lines.next().expect("the matrix is closed");
                if row == "];" {
                    break;
                }
                let cells = row.trim().strip_suffix(';').expect("a row ends in ;");
                rows.push(cells.split(", ").map(|x| x.parse::<f64>().expect("a number")).collect());
            }
            out.push((name.to_string(), rows));
        }
    }
    out
}

#[test]
fn the_matlab_file_defines_the_json_s_matrices_and_names() {
    let s = json(&args("state-space", &["--speed", "2.5", "--format", "json"]));
    let text = ok(&args("state-space", &["--speed", "2.5", "--format", "matlab"]));
    let m = matlab_matrices(&text);
    let defined: Vec<&str> = m.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(defined, ["A", "B", "C", "D", "P0", "P1", "R0", "R1", "R2", "E"]);
    for (name, rows) in &m {
        let top = ["A", "B", "C", "D"].contains(&name.as_str());
        let want = if top { &s[name.as_str()] } else { &s["speed_form"][name.as_str()] };
        let want: Vec<Vec<f64>> = serde_json::from_value(want.clone()).expect("rows");
        // Shortest round-trip numbers: the same bits.
        assert_eq!(rows, &want, "{name}");
        assert!(rows.iter().all(|r| r.len() == rows[0].len()), "{name}: ragged");
    }
    let cell = |name: &str| -> Vec<String> {
        let line = text.lines().find(|l| l.starts_with(&format!("{name} = {{"))).expect("a cell array");
        let inner = line.strip_prefix(&format!("{name} = {{")).and_then(|l| l.strip_suffix("};")).expect("{…};");
        inner.split(", ").map(|x| x.trim_matches('\'').to_string()).collect()
    };
    for key in ["states", "inputs", "outputs"] {
        assert_eq!(cell(key), names(&s[key]), "{key}");
    }
    assert!(text.lines().any(|l| l == "speed = 2.5;"));
    assert!(text.is_ascii(), "MATLAB scripts in ASCII");
    // Octave, where it exists, runs it.
    match Command::new("octave").args(["--version"]).output() {
        Ok(o) if o.status.success() => {
            let file = temp("ss.m");
            std::fs::write(&file, &text).expect("write");
            let script = format!("run('{}'); disp(size(A)); disp(max(real(eig(A))));", file.display());
            let out = Command::new("octave").args(["--no-gui", "--quiet", "--eval", &script]).output().expect("runs");
            assert!(out.status.success(), "octave: {}", String::from_utf8_lossy(&out.stderr));
            let _ = std::fs::remove_file(file);
        }
        _ => println!("octave not found: the .m file was checked structurally only"),
    }
}

#[test]
fn the_text_summary_lists_the_least_stable_eigenvalues() {
    let text = ok(&args("state-space", &["--speed", "2.5"]));
    assert!(text.starts_with("bemrom state-space at U = 2.5 bω_θ:"), "{text}");
    let s = json(&args("state-space", &["--speed", "2.5", "--format", "json"]));
    let mut ev: Vec<[f64; 2]> = eigenvalues(&matrix(&s["A"])).into_iter().filter(|z| z[1] >= 0.0).collect();
    ev.sort_by(|x, y| y[0].total_cmp(&x[0]));
    let first = text.lines().skip_while(|l| !l.contains("eigenvalues of A")).nth(1).expect("a row");
    let v: Vec<f64> =
        first.trim().trim_end_matches('i').split(' ').map(|x| x.parse::<f64>().expect("a number")).collect();
    // Printed with 6 decimals.
    assert!((v[0] - ev[0][0]).abs() <= 5e-7 + 1e-12 && (v[1] - ev[0][1]).abs() <= 5e-7 + 1e-12, "{first} {:?}", ev[0]);
}

#[test]
fn bad_speeds_formats_and_air_are_named() {
    for speed in ["0", "-1", "nan", "1001", "inf"] {
        assert_eq!(fails(&args("state-space", &["--speed", speed])), ["speed"], "{speed}");
    }
    assert_eq!(fails(&args("state-space", &["--speed", "1", "--format", "csv"])), ["format"]);
    // No speed and no flutter in the sweep: nothing to default to.
    assert_eq!(fails(&args("state-space", &["--speeds", "0.1:0.5:3"])), ["speed"]);
    // The air needs a structure in SI units, and is one of altitude or density.
    assert_eq!(fails(&args("flutter", &["--altitude", "1"])), ["altitude"]);
    assert_eq!(fails(&args("flutter", &["--density", "1"])), ["density"]);
    assert_eq!(fails(&args("flutter", &["--dive-speed-eas", "50"])), ["dive_speed_eas"]);
    let file = structure_file("air");
    let f = file.to_str().expect("path");
    assert_eq!(fails(&args("flutter", &["--structure", f, "--altitude", "3000"])), ["altitude"]);
    assert_eq!(fails(&args("flutter", &["--structure", f, "--altitude", "1", "--density", "1"])), ["density"]);
    assert_eq!(fails(&args("flutter", &["--structure", f, "--density", "0"])), ["density"]);
    let _ = std::fs::remove_file(file);
}

/// The SI structure of tests/cli.rs (0.3 m chord, 0.6 m semispan, AR 2), without its
/// density (the air gives it), written to a temporary file.
fn structure_file(name: &str) -> PathBuf {
    let file = temp(&format!("{name}.json"));
    let doc = serde_json::json!({
        "ei": 84.0, "gj": 41.0, "mass": 5.0, "inertia": 0.028, "elastic_axis": 0.4,
        "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6,
    });
    std::fs::write(&file, doc.to_string()).expect("write");
    file
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn an_altitude_sets_the_density_and_the_report_gives_tas_eas_knots_and_hz() {
    let file = structure_file("altitude");
    let path = file.to_str().expect("path");
    // Thinner air, a heavier wing (μ̃ 78 against 58 at sea level): U_F above 5 bω_θ.
    let sweep = ["--speeds", "0.2:10:60"];
    let r =
        json(&args("flutter", &[&sweep[..], &["--structure", path, "--altitude", "3", "--format", "json"]].concat()));
    let isa = bemrom::structure::atmosphere::isa(3000.0).expect("3 km");
    // 1976 standard atmosphere, 3 km: ρ = 0.90925 kg/m³ (Table I).
    assert!((isa.density - 0.909_25).abs() <= 5e-6, "{}", isa.density);
    let si = &r["si"];
    assert_eq!(f(&si["reference"]["density"]), isa.density);
    // μ̃ = m/(πρb²) with that density (1e-12: the same formula).
    let b = 0.15;
    let mu = 5.0 / (std::f64::consts::PI * isa.density * b * b);
    assert!((f(&r["config"]["mass_ratio"]) - mu).abs() <= 1e-12 * mu);
    // TAS = U_F bω_θ, EAS = TAS √(ρ/ρ₀), knots = m/s · 3600/1852, f = ω_F ω_θ/2π.
    let omega = std::f64::consts::PI / (2.0 * 0.6) * (41.0f64 / 0.028).sqrt();
    let uf = f(&r["flutter"]["speed"]);
    let s = &si["flutter"]["speed"];
    let tas = uf * b * omega;
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() <= 1e-12 * b.abs(), "{what}: {a} vs {b}");
    close(f(&s["tas"]), tas, "TAS");
    close(f(&s["eas"]), tas * (isa.density / 1.225).sqrt(), "EAS");
    close(f(&s["tas_knots"]), tas * 3600.0 / 1852.0, "knots");
    close(f(&s["mach"]), tas / isa.speed_of_sound, "Mach");
    close(
        f(&si["flutter"]["frequency_hz"]),
        f(&r["flutter"]["frequency"]) * omega / (2.0 * std::f64::consts::PI),
        "Hz",
    );
    // The same air as a density: the same analysis.
    let d = format!("{:?}", isa.density);
    let r2 =
        json(&args("flutter", &[&sweep[..], &["--structure", path, "--density", &d, "--format", "json"]].concat()));
    assert_eq!(r2["flutter"], r["flutter"]);
    assert_eq!(r2["si"]["reference"]["atmosphere"], Value::Null);
    // The text prints EAS and knots on the line after TAS.
    let text = ok(&args("flutter", &[&sweep[..], &["--structure", path, "--altitude", "3"]].concat()));
    let line = text.lines().find(|l| l.contains("m/s EAS")).expect("an EAS line");
    let eas: f64 = line.split("U_F = ").nth(1).and_then(|x| x.split(' ').next()).expect("EAS").parse().expect("number");
    assert!((eas - f(&s["eas"])).abs() <= 0.005 + 1e-12, "{line}");
    assert!(line.contains("ISA 3 km"), "{line}");
    let _ = std::fs::remove_file(file);
}

#[test]
fn the_margin_is_u_f_over_v_d_against_1_2() {
    let base = json(&args("flutter", &["--format", "json"]));
    let uf = f(&base["flutter"]["speed"]);
    assert!(base.get("margin").is_none(), "no V_D, no margin");
    for (ratio, clears) in [(1.1, false), (1.3, true)] {
        let vd = format!("{:?}", uf / ratio);
        let r = json(&args("flutter", &["--design-dive-speed", &vd, "--format", "json"]));
        let m = &r["margin"];
        assert!((f(&m["ratio"]) - ratio).abs() <= 1e-12 * ratio);
        assert_eq!(f(&m["required"]), 1.2 * f(&m["design_dive_speed"]));
        assert_eq!(m["clears"], Value::Bool(clears), "{m}");
        let text = ok(&args("flutter", &["--design-dive-speed", &vd]));
        let line = text.lines().find(|l| l.trim_start().starts_with("margin")).expect("a margin line");
        assert!(line.contains(if clears { ": clears" } else { ": does not clear" }), "{line}");
    }
    // V_D as an equivalent airspeed of a structure in SI units: V_D/(bω_θ) = EAS/√(ρ/ρ₀)/(bω_θ).
    let file = structure_file("vd");
    let path = file.to_str().expect("path");
    let r =
        json(&args("flutter", &["--structure", path, "--altitude", "2", "--dive-speed-eas", "20", "--format", "json"]));
    let rho = bemrom::structure::atmosphere::isa(2000.0).expect("2 km").density;
    let omega = std::f64::consts::PI / (2.0 * 0.6) * (41.0f64 / 0.028).sqrt();
    let want = 20.0 / (rho / 1.225).sqrt() / (0.15 * omega);
    assert!((f(&r["config"]["design_dive_speed"]) - want).abs() <= 1e-12 * want);
    assert!((f(&r["si"]["design_dive_speed"]["eas"]) - 20.0).abs() <= 1e-12 * 20.0);
    let _ = std::fs::remove_file(file);
}

#[test]
fn numpy_s_closed_loop_from_the_exported_plant_and_k_is_the_sweep_s() {
    // A free flap with a tip-twist and a twist-rate law through a first-order actuator:
    // the Python file's A + b K C (b the flap command's column of B), eigenvalues by
    // numpy, equals the closed-loop sweep's roots at that speed (1e-9 as above: two
    // routes to the same matrix, round-off of LAPACK's against faer's eigenvalues).
    let law = [
        "--set",
        "flap.chord_fraction=0.2",
        "--set",
        "feedback.tip_twist=1.5",
        "--set",
        "feedback.tip_twist_rate=0.3",
        "--set",
        "actuator.model=first-order",
        "--set",
        "actuator.bandwidth=4",
    ];
    let mut extra = vec!["--speeds", "0.5:4:8", "--all-roots", "--format", "json"];
    extra.extend(law);
    let sweep = json(&args("flutter", &extra));
    let k = 3;
    let u = sweep["branches"][0]["speed"][k].as_f64().expect("a speed");
    let roots: Vec<[f64; 2]> = sweep["roots"][k]
        .as_array()
        .expect("roots at every speed")
        .iter()
        .map(|z| [z[0].as_f64().expect("re"), z[1].as_f64().expect("im")])
        .collect();
    let file = temp("closed.py");
    let speed = format!("{u:?}");
    let mut extra = vec!["--speeds", "0.5:4:8", "--speed", &speed, "--format", "python", "--output"];
    extra.push(file.to_str().expect("path"));
    extra.extend(law);
    ok(&args("state-space", &extra));
    let text = std::fs::read_to_string(&file).expect("the file");
    assert!(text.contains("\nK = np.array(["), "the gains in the file");
    assert!(text.contains("\"flap_reference\""), "the actuator's state in the file");
    let Some(python) = python_with_numpy() else { return };
    let check = format!(
        "import runpy, numpy as np\n\
         m = runpy.run_path({:?})\n\
         j = m['inputs'].index('flap_command')\n\
         for z in np.linalg.eigvals(m['A'] + np.outer(m['B'][:, j], m['K'] @ m['C'])):\n    \
         print(repr(float(z.real)), repr(float(z.imag)))",
        file.to_str().expect("path")
    );
    let out = Command::new(&python).args(["-c", &check]).output().expect("python runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let printed: Vec<[f64; 2]> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().expect("a float")).collect();
            [v[0], v[1]]
        })
        .collect();
    same_spectrum(&printed, &roots, 1e-9, "numpy's closed loop against the sweep's roots");
    let _ = std::fs::remove_file(file);
}
