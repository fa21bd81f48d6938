//! Random configurations (fixed seed) through the whole flutter pipeline: every one ends
//! in a result or a typed error, never a panic (a panic in wasm kills the page's module).

use bemrom::config::{Config, MeshSpec};

/// xorshift64 in [0, 1): reproducible without a dependency.
fn uniform(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn random_configurations_give_results_or_errors_never_panics() {
    let mut s = 0x1234_5678_9abc_def0u64;
    let (mut results, mut errors) = (0, 0);
    for _ in 0..40 {
        let mut r = || uniform(&mut s);
        let mut cfg = Config {
            aspect_ratio: 0.2 + 10.0 * r(),
            thickness_ratio: 0.02 + 0.2 * r(),
            mesh: MeshSpec::Custom { chordwise: 4 + (r() * 8.0) as usize, spanwise: 1 + (r() * 5.0) as usize },
            wake_rows: 5 + (r() * 40.0) as usize,
            wake_length: 1.0 + 20.0 * r(),
            aero_modes: 1 + (r() * 30.0) as usize,
            struct_modes: 1 + (r() * 8.0) as usize,
            sigma: 0.1 + 2.0 * r(),
            a: 1.6 * r() - 0.8,
            x_alpha: r() - 0.5,
            r_alpha: 0.55 + r(),
            mass_ratio: 1.0 + 100.0 * r(),
            ..Config::default()
        };
        cfg.body_diameter_ratio = if r() < 0.3 { 0.0 } else { 0.3 + r() };
        cfg.fuselage.length = 4.0 + 6.0 * r();
        cfg.fuselage.wing_position = 1.0 + 2.0 * r();
        cfg.fuselage.nose_length = 0.1 + r();
        cfg.fuselage.tail_length = 0.1 + r();
        cfg.speeds.min = 0.05 + r();
        cfg.speeds.max = 2.0 + 6.0 * r();
        cfg.speeds.count = 5 + (r() * 30.0) as usize;
        let json = cfg.to_json();
        let outcome = std::panic::catch_unwind(|| {
            bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        });
        match outcome {
            Ok(Ok(r)) => {
                if let Some(f) = r.sweep.flutter {
                    assert!(f.speed.is_finite() && f.speed > 0.0, "{json}: U_F {}", f.speed);
                }
                results += 1;
            }
            Ok(Err(e)) => {
                // A refusal names what is wrong.
                assert!(!e.to_string().is_empty());
                errors += 1;
            }
            Err(_) => panic!("the pipeline panicked for {json}"),
        }
    }
    // Most of these are valid; the rest are refused (e.g. more modes than the wake has).
    assert!(results >= 30, "{results} results, {errors} errors");
}

/// The small case of the CLI tests: 4 × 2 panels a surface, 6 aerodynamic modes.
fn small() -> Config {
    Config { mesh: MeshSpec::Custom { chordwise: 4, spanwise: 2 }, aero_modes: 6, ..Config::default() }
}

fn with_speeds(min: f64, max: f64, count: usize) -> Config {
    Config { speeds: bemrom::config::SpeedRange { min, max, count }, ..small() }
}

#[test]
fn the_flutter_point_lies_in_the_swept_range_or_is_none() {
    // The small case flutters at U ≈ 2.79; swept from 3 (above it) the flutter point was
    // once the crossing of the march from U ≈ 0 up to the first speed, 2.79, outside the
    // range.
    let below = bemrom::Case::of(&with_speeds(0.1, 10.0, 100))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
    let u_f = below.sweep.flutter.expect("flutter from 0.1").speed;
    assert!(u_f < 3.0, "{u_f}");
    let r = bemrom::Case::of(&with_speeds(3.0, 10.0, 10))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
    assert_eq!(r.sweep.flutter, None, "{:?}", r.sweep.flutter);
    assert_eq!(r.sweep.unstable_at_start, [below.sweep.flutter.unwrap().branch]);
    for c in &r.sweep.crossings {
        assert!((3.0..=10.0).contains(&c.speed), "crossing at {}", c.speed);
    }
    // The report says why, and what to do.
    let report = bemrom::Report::new(r, &bemrom::Case::of(&with_speeds(3.0, 10.0, 10)).unwrap(), Vec::new());
    assert!(report.flutter.is_none());
    assert!(report.warnings.iter().any(|w| w.contains("already unstable") && w.contains("speeds.min")));
    // Swept from below, the same flutter point as before.
    let r = bemrom::Case::of(&with_speeds(0.1, 5.0, 50))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
    assert!(r.sweep.unstable_at_start.is_empty());
    assert!((r.sweep.flutter.unwrap().speed - u_f).abs() < 1e-6 * u_f);
}

#[test]
fn lost_branches_blame_the_sweep_and_say_how_dense() {
    // Two speeds 1000 apart: the branches cannot be followed across the step.
    let e = bemrom::Case::of(&with_speeds(0.1, 1000.0, 2))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("speeds.count"), "{e}");
    assert!(e.to_string().contains("201 speeds"), "{e}");
    // The suggestion works.
    bemrom::Case::of(&with_speeds(0.1, 1000.0, 201))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
    // A grid that starts high is reached in steps, not in one from U ≈ 0.
    bemrom::Case::of(&with_speeds(999.0, 1000.0, 2))
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
}

#[test]
fn fewer_modes_kept_than_asked_is_reported() {
    // The small case's wake has 78 modes, 52 of them well-conditioned: only those are
    // kept (the others add round-off, docs/method.md §3.3), and the report says so.
    let cfg = Config { aero_modes: 70, ..small() };
    let r = bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    assert!(r.aero_states < 70, "{}", r.aero_states);
    let report = bemrom::Report::new(r, &bemrom::Case::of(&cfg).unwrap(), Vec::new());
    let kept = report.aero_states.to_string();
    assert!(
        report.warnings.iter().any(|w| w.contains("aero_modes = 70") && w.contains(&kept)),
        "{:?}",
        report.warnings
    );
    // As many as asked: no such warning.
    let r = bemrom::Case::of(&small()).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    assert!(bemrom::Report::new(r, &bemrom::Case::of(&small()).unwrap(), Vec::new())
        .warnings
        .iter()
        .all(|w| !w.contains("aero_modes")));
}

#[test]
fn the_ends_of_every_range_run_or_name_a_field() {
    // Each number and count of the parameter table at both ends of its range (an open
    // end approached to 1e-6), the others at the small case's values: a result, or an
    // error that names a field, never an anonymous numerical failure. (beam_elements
    // 1000 is left out: 18 s.)
    use bemrom::config::schema::{Access, Needs, PARAMS};
    let mut runs = 0;
    for p in PARAMS.iter() {
        let Some(range) = p.range() else { continue };
        if p.key == "beam_elements" || p.key == "mesh.chordwise" || p.key == "mesh.spanwise" {
            continue; // sizes: their cost is another check's
        }
        let mut base = Config { body_diameter_ratio: if p.needs == Needs::Body { 0.4 } else { 0.0 }, ..small() };
        if p.needs == Needs::Flap {
            base.flap.chord_fraction = 0.2;
        }
        for (end, open, inward) in [(range.lo, range.open_lo, 1.0), (range.hi, range.open_hi, -1.0)] {
            let v = end.at(&base);
            let x = match p.access {
                Access::Integer { .. } => v,
                _ if open => v + inward * 1e-6 * v.abs().max(1.0),
                _ => v,
            };
            let mut cfg = base.clone();
            let text =
                if matches!(p.access, Access::Integer { .. }) { format!("{}", x as i64) } else { format!("{x}") };
            bemrom::schema::set(&mut cfg, p.key, &text).unwrap();
            if p.key == "wake_first_row" {
                cfg.wake_model = bemrom::config::WakeModel::Constant;
            }
            if p.key == "r_alpha" && x < 0.2 {
                cfg.x_alpha = 0.0;
            }
            if p.key == "x_alpha" {
                cfg.r_alpha = 1.0;
            }
            match bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})) {
                Ok(_) => runs += 1,
                Err(e) => assert!(e.parameter().is_some(), "{} = {text}: {e}", p.key),
            }
        }
    }
    assert!(runs >= 30, "{runs}");
}

/// A configuration from `key=value` pairs of the parameter table over the defaults.
fn with(pairs: &[(&str, &str)]) -> Config {
    let mut cfg = Config::default();
    for (k, v) in pairs {
        bemrom::schema::set(&mut cfg, k, v).unwrap();
    }
    cfg
}

#[test]
fn runs_too_large_for_memory_or_time_are_refused_before_anything_is_allocated() {
    use bemrom::resources::{estimate_config, MEMORY_LIMIT, TIME_LIMIT};
    // Runs far over the limits (unchecked they would take 4.6 GB and 152 s; > 6 GB and
    // 300 s; 10 GB; 2.24 GB), each refused, naming a count that fits.
    // (the configuration's fields, the fields the refusal may blame)
    type Case<'a> = (&'a [(&'a str, &'a str)], &'a [&'a str]);
    let cases: [Case; 5] = [
        (&[("mesh.chordwise", "2"), ("mesh.spanwise", "150"), ("wake_rows", "2000")], &["mesh", "wake_rows"]),
        (&[("wake_rows", "2000"), ("aero_modes", "4000")], &["aero_modes"]),
        (
            &[("mesh.chordwise", "2"), ("mesh.spanwise", "100"), ("wake_rows", "2000"), ("aero_modes", "4000")],
            &["aero_modes", "mesh", "wake_rows"],
        ),
        (&[("mesh.chordwise", "76"), ("mesh.spanwise", "50")], &["mesh"]),
        (&[("aero_modes", "1000"), ("wake_rows", "200"), ("speeds.count", "5000")], &["aero_modes", "speeds.count"]),
    ];
    for (pairs, blamed) in cases {
        let cfg = with(pairs);
        let est = estimate_config(&cfg);
        assert!(est.bytes() > MEMORY_LIMIT || est.seconds() > TIME_LIMIT, "{pairs:?}: {est:?}");
        let e = cfg.validate().unwrap_err();
        assert!(matches!(e, bemrom::Error::TooCostly { .. }), "{pairs:?}: {e}");
        let p = e.parameter().unwrap();
        assert!(blamed.contains(&p), "{pairs:?} blames {p}: {e}");
        let msg = e.to_string();
        assert!(msg.contains("at its peak") && msg.contains("fits with"), "{msg}");
        // What it says fits does fit, and one more does not: the suggestion is the largest.
        let Some(fits) = msg.split("fits with at most ").nth(1) else {
            // 2 × 100 panels, 2000 rows, 4000 modes: no count alone brings it within.
            assert!(msg.contains("together") && pairs.len() == 4, "{msg}");
            continue;
        };
        let first = fits.split(", or").next().unwrap();
        let n: usize = first.split(' ').next().unwrap().parse().unwrap();
        let key = match (p, first.contains(" chordwise")) {
            ("mesh", true) => "mesh.chordwise",
            ("mesh", false) => "mesh.spanwise",
            (p, _) => p,
        };
        let mut fitted = cfg.clone();
        bemrom::schema::set(&mut fitted, key, &n.to_string()).unwrap();
        assert!(estimate_config(&fitted).fits(), "{pairs:?}: {key} = {n}");
        bemrom::schema::set(&mut fitted, key, &(n + 1).to_string()).unwrap();
        assert!(!estimate_config(&fitted).fits(), "{pairs:?}: {key} = {}", n + 1);
        // The pipeline refuses it the same way, at once.
        let start = std::time::Instant::now();
        assert_eq!(
            bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap_err(),
            e
        );
        assert!(start.elapsed().as_secs_f64() < 1.0, "{pairs:?}: refused after {:?}", start.elapsed());
    }
}

#[test]
fn the_configurations_in_use_fit_the_limits() {
    // The paper's mesh, the auto meshes, the convergence study's meshes (its finest
    // levels 128 × 20 and 64 × 30, with its bodies), the error estimate's refinements of
    // the defaults and the largest runs of the other tests all stay accepted.
    use bemrom::config::MeshPreset;
    let mut configs = vec![Config { mesh: MeshSpec::Preset(MeshPreset::Paper), ..Config::default() }];
    for case in bemrom::reference::validation::converged_cases().unwrap() {
        let base = Config {
            thickness_ratio: case.thickness_ratio,
            aspect_ratio: case.aspect_ratio,
            body_diameter_ratio: case.body_diameter_ratio,
            ..Config::default()
        };
        for (chordwise, spanwise) in [(128, 20), (64, 30)] {
            configs.push(Config { mesh: MeshSpec::Custom { chordwise, spanwise }, ..base.clone() });
        }
        let fine = bemrom::Case::new(base.clone()).unwrap().refined().unwrap();
        configs.extend(fine.map(|c| c.config().clone()));
        configs.push(base);
    }
    configs.push(Config {
        mesh: MeshSpec::Custom { chordwise: 16, spanwise: 10 },
        aero_modes: 160,
        ..Config::default()
    });
    configs.push(Config { mesh: MeshSpec::Custom { chordwise: 96, spanwise: 4 }, ..Config::default() });
    configs.push(with(&[("wake_length", "40"), ("wake_rows", "160")]));
    configs.push(with(&[("speeds.count", "5000")]));
    for cfg in &configs {
        if let Err(e) = cfg.validate() {
            panic!("{:?} × AR {} D/c {}: {e}", cfg.panels(), cfg.aspect_ratio, cfg.body_diameter_ratio);
        }
    }
    // The unsteady tests' long wing keeps 700 aerodynamic modes: its model builds (the
    // aerodynamic stages' estimate), a flutter sweep of its 709 states would not fit.
    use bemrom::config::WakeModel;
    let long = bemrom::reference::validation::long_wing(15.0, 360, WakeModel::Linear, 700);
    bemrom::Case::of_purpose(&long, bemrom::Purpose::Aero).unwrap();
    let e = long.validate().unwrap_err();
    assert_eq!(e.parameter(), Some("aero_modes"), "{e}");
}

/// The aeroelastic model with a count of the state matrices the sweep asks of it.
struct Counting<'a> {
    model: &'a bemrom::aeroelastic::state_space::AeroelasticModel,
    calls: std::cell::Cell<usize>,
}

impl bemrom::aeroelastic::flutter::StateSystem for Counting<'_> {
    fn state_matrix(&self, u: f64) -> faer::Mat<f64> {
        self.calls.set(self.calls.get() + 1);
        self.model.state_matrix(u)
    }
    fn structural_entries(&self) -> Vec<usize> {
        (0..2 * self.model.nq()).collect()
    }
    fn vacuum_frequencies(&self) -> Vec<f64> {
        self.model.frequencies.clone()
    }
}

#[test]
fn a_sweep_whose_steps_keep_halving_stops_at_its_budget() {
    // Fuzz finding (seed 0x18f1c48ed01b8b1b): 6 speeds over 0.4…253 with 18 structural
    // modes make the sweep halve its steps; unbounded, that takes 3.6 s against an
    // estimate of 0.2 s (1559 eigen decompositions where 127 are planned) and then loses
    // a branch. The sweep stops at its budget, three times the planned ones, with the
    // error of any sweep that cannot follow its branches: speeds.count (a denser one).
    use bemrom::aeroelastic::flutter::{evaluation_budget, planned_evaluations, sweep};
    let text = r#"{"fuselage":{"tail_length":5.0},"speeds":{"count":6,"max":252.7188875292601,"min":0.39816300305017494},
        "struct_modes":18,"wake_first_row":0.27695828498398306,"x_alpha":0.24479703044542034}"#;
    let cfg = Config::from_json(text).unwrap();
    let case = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero).unwrap();
    let aero = bemrom::AeroModel::build(case.wing(), case.config(), Default::default(), &mut |_| {}).unwrap();
    let (_, model) = bemrom::analysis::aeroelastic_model(&case, &aero, &mut |_| {}).unwrap();
    let system = Counting { model: &model, calls: std::cell::Cell::new(0) };
    let speeds = cfg.speeds.values();
    let e = sweep(&system, &speeds, false).unwrap_err();
    assert_eq!(e.parameter(), Some("speeds.count"), "{e}");
    // The model itself, whose grid roots are computed ahead on a second core (Counting
    // cannot be shared, so it runs on one thread): the same halvings, the same budget
    // and the same error, to the speed where the branches were lost.
    assert_eq!(sweep(&model, &speeds, false).unwrap_err().to_string(), e.to_string());
    assert!(e.to_string().contains("denser sweep"), "{e}");
    let (planned, budget) = (planned_evaluations(6, speeds[0], speeds[5]), evaluation_budget(6, speeds[0], speeds[5]));
    assert_eq!(planned, 6 + 1 + 120);
    assert!(system.calls.get() <= budget, "{} eigen decompositions, budget {budget}", system.calls.get());
    // Without the budget it fails too, after 1559 (a lost branch at U = 94 with the
    // suggested 52 speeds, after 678). With it the denser grid stops within its budget.
    let dense = bemrom::config::SpeedRange { count: 52, ..cfg.speeds };
    let speeds = dense.values();
    system.calls.set(0);
    let dense_result = sweep(&system, &speeds, false);
    if let Err(e) = &dense_result {
        assert_eq!(e.parameter(), Some("speeds.count"), "{e}");
    }
    let text = |r: &bemrom::Result<bemrom::aeroelastic::flutter::Sweep>| match r {
        Ok(s) => serde_json::to_string(s).expect("serialises"),
        Err(e) => e.to_string(),
    };
    assert_eq!(text(&sweep(&model, &speeds, false)), text(&dense_result));
    assert!(system.calls.get() <= evaluation_budget(52, speeds[0], speeds[51]), "{}", system.calls.get());
}
