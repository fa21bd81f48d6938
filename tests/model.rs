//! The model handle (src/model.rs): built once it gives what the one-shot analysis
//! gives, a change rebuilds only what it must and still gives a fresh analysis's
//! numbers, the mode of a root moves and loads the wing as its eigenvalue says, and the
//! free response grows or decays at the least-stable root's rate.

use bemrom::aeroelastic::time_response::{free_response, TimeResponseSpec};
use bemrom::config::schema::{Rebuilds, Value, PARAMS};
use bemrom::{Config, MeshSpec, Model};
use faer::c64;

/// A small mesh (12 × 6 a surface) that still flutters near the default's U_F: these
/// tests compare the handle with itself and with exact relations, not with the
/// converged answer, so the coarse mesh costs nothing in what they show.
fn small() -> Config {
    Config { mesh: MeshSpec::Custom { chordwise: 12, spanwise: 6 }, ..Config::default() }
}

fn flutter_speed(r: &bemrom::FlutterResult) -> f64 {
    r.sweep.flutter.expect("the case flutters in its range").speed
}

#[test]
fn build_then_analyze_equals_the_one_shot_analysis() {
    let cfg = Config::default();
    let mut stages = Vec::new();
    let model =
        bemrom::Case::of(&cfg).and_then(|case| Model::build(&case, &mut |s| stages.push(s.to_string()))).unwrap();
    let via = model.analyze(false, &mut |s| stages.push(s.to_string())).unwrap();
    assert_eq!(stages, bemrom::analysis::FLUTTER_STAGES);
    let once = bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    let (a, b) = (via.sweep.flutter.unwrap(), once.sweep.flutter.unwrap());
    // The same arithmetic in the same order, so bit-identical in practice; 1e-12 admits
    // round-off only (the native and wasm builds, whose eigenvectors round differently,
    // are ~1e-9 apart: docs/method.md §3.9).
    assert!((a.speed - b.speed).abs() <= 1e-12 * b.speed, "{} vs {}", a.speed, b.speed);
    assert!((a.frequency - b.frequency).abs() <= 1e-12);
    for (x, y) in via.sweep.branches.iter().zip(&once.sweep.branches) {
        assert_eq!(x.damping, y.damping);
        assert_eq!(x.frequency, y.frequency);
    }
}

/// A valid value of `key` other than the default's, for the update test.
fn changed(cfg: &Config, key: &str) -> Config {
    let mut c = cfg.clone();
    let p = bemrom::config::schema::param(key).unwrap();
    let text = match (key, p.get(cfg)) {
        ("struct_modes", _) => "3".to_string(),
        ("beam_elements", _) => "12".to_string(),
        (_, Value::Number(0.0)) => "0.02".to_string(),
        (_, Value::Number(v)) => format!("{}", v * 0.9),
        (_, Value::Integer(n)) => format!("{}", n + 1),
        ("actuator.model", _) => "first-order".to_string(),
        (_, Value::Choice(_)) => unreachable!("no other structural choice"),
    };
    bemrom::schema::set(&mut c, key, &text).unwrap();
    c
}

#[test]
fn a_structural_change_keeps_the_aerodynamics_and_gives_a_fresh_analysis() {
    // Every parameter that keeps the ROM, changed through the handle: the stages that
    // run are the structure's, and U_F equals a fresh analysis's to 1e-12 (the same
    // operations on the same ROM); with a free flap and a law, so do the flap's
    // derivatives, which the model keeps across structural changes.
    let structural: Vec<&str> = PARAMS.iter().filter(|p| p.rebuilds() == Rebuilds::Structure).map(|p| p.key).collect();
    assert!(structural.len() >= 8, "the Table 1 structure, γ, n_q and n_e: {structural:?}");
    let mut flapped = small();
    (flapped.flap.chord_fraction, flapped.feedback.tip_twist) = (0.25, 0.5);
    for base in [flapped, small()] {
        let mut model = bemrom::Case::of(&base).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
        model.analyze(false, &mut |_| {}).unwrap();
        for key in &structural {
            let cfg = changed(&base, key);
            let ran = bemrom::Case::of(&cfg).and_then(|case| model.update(&case, &mut |_| {})).unwrap();
            assert_eq!(ran, ["structure", "coupling"], "{key}");
            let via = model.analyze(false, &mut |_| {}).unwrap();
            let fresh =
                bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
            match (via.sweep.flutter, fresh.sweep.flutter) {
                (Some(a), Some(b)) => {
                    assert!((a.speed - b.speed).abs() <= 1e-12 * b.speed, "{key}: {} vs {}", a.speed, b.speed)
                }
                (a, b) => assert_eq!(a.is_some(), b.is_some(), "{key}"),
            }
            assert_eq!(via.flap.map(|f| f.derivatives), fresh.flap.map(|f| f.derivatives), "{key}");
            bemrom::Case::of(&base).and_then(|case| model.update(&case, &mut |_| {})).unwrap();
        }
    }
    let base = small();
    let mut model = bemrom::Case::of(&base).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
    // The speeds keep everything but the sweep; a geometry change rebuilds all.
    let speeds = Config { speeds: bemrom::config::SpeedRange { min: 0.2, max: 4.0, count: 39 }, ..base.clone() };
    assert!(bemrom::Case::of(&speeds).and_then(|case| model.update(&case, &mut |_| {})).unwrap().is_empty());
    let fresh =
        bemrom::Case::of(&speeds).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    assert_eq!(flutter_speed(&model.analyze(false, &mut |_| {}).unwrap()), flutter_speed(&fresh));
    let ran = bemrom::Case::of(&Config { aspect_ratio: 3.0, ..base.clone() })
        .and_then(|case| model.update(&case, &mut |_| {}))
        .unwrap();
    assert_eq!(ran, &bemrom::analysis::FLUTTER_STAGES[..7]);
    // An invalid change is refused by name and leaves the model as it was.
    let e = bemrom::Case::of(&Config { mass_ratio: -1.0, ..base })
        .and_then(|case| model.update(&case, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("mass_ratio"));
    assert_eq!(model.config().aspect_ratio, 3.0);
}

#[test]
fn the_flutter_root_is_neutral_at_the_flutter_frequency() {
    let cfg = Config::default();
    let model = bemrom::Case::of(&cfg).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
    let f = model.analyze(false, &mut |_| {}).unwrap().sweep.flutter.unwrap();
    // The ROM's crossing (U_F itself is the full-order model's, docs/method.md §3.11).
    let (u, w) = (f.rom_speed.unwrap(), f.rom_frequency.unwrap());
    let m = model.root(u, f.branch, None).unwrap();
    // The crossing is bisected to 1e-10 U_F; Re λ there is ~|dRe λ/dU| 1e-10 U_F.
    assert!(m.eigenvalue[0].abs() < 1e-8, "Re λ = {:e}", m.eigenvalue[0]);
    // ω_F is the mean of the bracketing roots' frequencies, 1e-10 U_F apart.
    assert!((m.eigenvalue[1] - w).abs() < 1e-8, "{} vs {w}", m.eigenvalue[1]);
    // The eigenvector is one: the motion Re(q̄ e^{λt}) is what the exact march gives
    // from its real part, so the shape the mode view animates is a solution.
    let a = model.system().state_matrix(f.speed);
    let e = a.eigen().unwrap();
    let s = e.S().column_vector();
    let j = (0..a.nrows())
        .min_by(|&i, &k| {
            (s[i] - c64::new(m.eigenvalue[0], m.eigenvalue[1]))
                .norm()
                .total_cmp(&(s[k] - c64::new(m.eigenvalue[0], m.eigenvalue[1])).norm())
        })
        .unwrap();
    let v: Vec<c64> = (0..a.nrows()).map(|i| e.U()[(i, j)]).collect();
    let x0: Vec<f64> = v.iter().map(|z| z.re).collect();
    let dt = 0.05;
    let xs = free_response(&a, &x0, dt, 400).unwrap();
    let peak = x0.iter().map(|x| x.abs()).fold(0.0, f64::max);
    for (n, x) in xs.iter().enumerate().step_by(40) {
        let z = (s[j] * (n as f64 * dt)).exp();
        for (k, xk) in x.iter().enumerate() {
            let want = (v[k] * z).re;
            assert!((xk - want).abs() < 1e-9 * peak, "t = {}: state {k}: {xk} vs {want}", n as f64 * dt);
        }
    }
    // Scaled as documented: the largest corner displacement 1 b, the tip plunge real ≥ 0.
    let largest = m
        .displacement_re
        .chunks(3)
        .zip(m.displacement_im.chunks(3))
        .map(|(r, i)| (0..3).map(|k| r[k] * r[k] + i[k] * i[k]).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    assert!((largest - 1.0).abs() < 1e-12, "{largest}");
    assert!(m.tip.plunge[0] > 0.0 && m.tip.plunge[1].abs() < 1e-12 * m.tip.plunge[0]);
    // The pressure is nonzero where the wing moves and zero on no panel of the wing only
    // by accident: it loads the wing.
    let cp_peak = m.cp_re.iter().zip(&m.cp_im).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
    assert!(cp_peak > 0.1 && cp_peak.is_finite(), "{cp_peak}");
}

#[test]
fn in_vacuo_roots_are_the_beam_modes() {
    // At U = 0 the root of branch b is the beam's mode b: its frequency and, at the tip,
    // its plunge and twist in the beam's own ratio (mode shapes of src/structure/beam.rs).
    let cfg = small();
    let model = bemrom::Case::of(&cfg).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
    let modes = model.modes();
    let tip = modes.beam.length; // the tip station along the beam
    for b in 1..=modes.count() {
        let m = model.root(0.0, b, None).unwrap();
        assert_eq!(m.eigenvalue, [0.0, modes.frequencies[b - 1]]);
        let s = modes.at(b - 1, tip);
        let (w, t) = (m.tip.plunge[0], m.tip.twist[0]);
        // Real modes: no imaginary part; the same twist-to-plunge ratio as the beam's.
        assert_eq!((m.tip.plunge[1], m.tip.twist[1]), (0.0, 0.0));
        assert!(
            (t * s.w - w * s.theta).abs() < 1e-12 * (w.abs() + t.abs()),
            "mode {b}: {w}, {t} vs {}, {}",
            s.w,
            s.theta
        );
        assert!(m.cp_re.iter().all(|v| *v == 0.0), "no flow, no pressure");
    }
    assert_eq!(model.root(0.0, 0, None).unwrap_err().parameter(), Some("branch"));
    assert_eq!(model.root(0.0, modes.count() + 1, None).unwrap_err().parameter(), Some("branch"));
    assert_eq!(model.root(-1.0, 1, None).unwrap_err().parameter(), Some("speed"));
    assert_eq!(model.root(1.0, 1, Some(1.5)).unwrap_err().parameter(), Some("station"));
}

/// Rate σ of a response dominated by one root, from the peaks of |x| in the second
/// half: the least-squares slope of ln |peak| against t ω_θ.
fn fitted_rate(time_periods: &[f64], x: &[f64]) -> f64 {
    let start = x.len() / 2;
    let mut pts = Vec::new();
    for n in start.max(1)..x.len() - 1 {
        let (a, b, c) = (x[n - 1].abs(), x[n].abs(), x[n + 1].abs());
        if b > a && b >= c {
            pts.push((time_periods[n] * std::f64::consts::TAU, b.ln()));
        }
    }
    assert!(pts.len() > 10, "too few peaks: {}", pts.len());
    let n = pts.len() as f64;
    let (mt, my) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt) * (p.0 - mt)).sum();
    sxy / sxx
}

#[test]
fn the_free_response_grows_and_decays_at_the_least_stable_rate() {
    // Below U_F it decays, above it grows, at Re λ of the least-stable root. The
    // response starts from the in-vacuo mode of that root's branch, so that the other
    // roots start small and die out; peaks are sampled 100 times a torsion period (the
    // peak's sampling error ~(π·ω/100)²/2 < 0.5 % of a peak, and it does not drift).
    // 1 %: room for the peaks' sampling error and what is left of the other roots;
    // measured 0.0006 % at 0.8 U_F and 0.015 % at 1.1 U_F.
    let cfg = Config::default();
    let model = bemrom::Case::of(&cfg).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
    let uf = flutter_speed(&model.analyze(false, &mut |_| {}).unwrap());
    for (u, periods) in [(0.8 * uf, 120.0), (1.1 * uf, 40.0)] {
        let roots = model.branch_roots(u).unwrap();
        let (b, lambda) = roots.iter().enumerate().max_by(|a, b| a.1.re.total_cmp(&b.1.re)).unwrap();
        let spec = TimeResponseSpec {
            speed: u,
            duration: periods,
            initial: format!("mode:{}", b + 1),
            amplitude: 1.0,
            samples_per_period: 100,
        };
        let r = model.time_response(&spec).unwrap();
        assert_eq!(r.eigenvalue, [lambda.re, lambda.im]);
        assert_eq!(r.branch, b + 1);
        let series = if r.tip_twist.iter().map(|v| v.abs()).sum::<f64>()
            > r.tip_deflection.iter().map(|v| v.abs()).sum::<f64>()
        {
            &r.tip_twist
        } else {
            &r.tip_deflection
        };
        let sigma = fitted_rate(&r.time, series);
        assert_eq!(sigma < 0.0, u < uf, "U = {u}: σ = {sigma}");
        let err = (sigma - lambda.re).abs() / lambda.re.abs();
        eprintln!("U = {u:.4}: fitted σ = {sigma:.6}, Re λ = {:.6} ({:.4} %)", lambda.re, 100.0 * err);
        assert!(err < 0.01, "U = {u}: fitted {sigma}, Re λ {} ({:.3} %)", lambda.re, 100.0 * err);
    }
}

#[test]
fn the_time_response_request_is_checked_by_field() {
    let model = bemrom::Case::of(&small()).and_then(|case| Model::build(&case, &mut |_| {})).unwrap();
    let bad = |spec: TimeResponseSpec| -> Vec<String> {
        model.time_response(&spec).unwrap_err().iter().map(|e| e.parameter().unwrap_or("?").to_string()).collect()
    };
    let ok = TimeResponseSpec { speed: 2.0, ..TimeResponseSpec::default() };
    assert_eq!(bad(TimeResponseSpec { speed: f64::NAN, ..ok.clone() }), ["speed"]);
    assert_eq!(
        bad(TimeResponseSpec { duration: 0.0, amplitude: f64::INFINITY, ..ok.clone() }),
        ["duration", "amplitude"]
    );
    assert_eq!(bad(TimeResponseSpec { samples_per_period: 2, ..ok.clone() }), ["samples_per_period"]);
    assert_eq!(bad(TimeResponseSpec { duration: 2000.0, samples_per_period: 1000, ..ok.clone() }), ["duration"]);
    assert_eq!(bad(TimeResponseSpec { initial: "mode:9".into(), ..ok.clone() }), ["initial"]);
    assert_eq!(bad(TimeResponseSpec { initial: "twist".into(), ..ok.clone() }), ["initial"]);
    // Far above U_F a long response outgrows f64: refused by name, not infinite numbers.
    assert_eq!(bad(TimeResponseSpec { speed: 20.0, duration: 2000.0, ..ok.clone() }), ["duration"]);
    let r = model.time_response(&ok).unwrap();
    assert_eq!(r.time.len(), 20 * 40 + 1);
    // The tip twist disturbance starts at the asked tip twist, the wing at rest.
    assert!((r.tip_twist[0] - 1.0).abs() < 1e-12);
}
