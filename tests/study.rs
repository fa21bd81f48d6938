//! Parameter studies (src/study.rs): a study's points are single runs of the same
//! configurations, whether the points run on one thread or several and whether the
//! aerodynamic ROM is kept from one point to the next; a bad spec is an error naming
//! the field; the branch switch is marked between the points whose branches differ.
//!
//! Tolerances: 1e-12 (absolute, on U_F, ω_F, k_F and U_D of order 1). A kept ROM is the
//! ROM a fresh build makes (the build is deterministic) and the threads run the same
//! code on the same inputs, so the numbers agree to the last bit in practice; 1e-12
//! leaves room only for round-off, not for a different model.

use bemrom::study::{self, SeriesSpec, StudyPoint, StudySpec, Values};
use bemrom::{Config, Error, MeshSpec};

/// A small mesh (12 × 6 a surface) that flutters near the default's U_F: these tests
/// compare a study with single runs of the same mesh, not with the converged answer.
fn small() -> Config {
    Config { mesh: MeshSpec::Custom { chordwise: 12, spanwise: 6 }, ..Config::default() }
}

fn spec(param: &str, values: &str) -> StudySpec {
    StudySpec { param: param.into(), values: Values::Text(values.into()), series: None }
}

/// The point's numbers against a single run of `cfg`, to 1e-12.
fn assert_single_run(p: &StudyPoint, cfg: &Config) {
    let once = bemrom::Case::of(cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() <= 1e-12, "{what} at {}: {a} vs {b}", p.value);
    match (&p.flutter, &once.sweep.flutter) {
        (Some(a), Some(b)) => {
            close(a.speed, b.speed, "U_F");
            close(a.frequency, b.frequency, "ω_F");
            close(a.reduced_frequency, b.reduced_frequency, "k_F");
            assert_eq!(a.branch, b.branch, "branch at {}", p.value);
        }
        (None, None) => {}
        (a, b) => panic!("flutter at {}: {a:?} vs {b:?}", p.value),
    }
    match (p.divergence, once.divergence) {
        (Some(a), Some(b)) => close(a, b, "U_D"),
        (a, b) => assert_eq!(a, b, "U_D at {}", p.value),
    }
}

#[test]
fn an_aerodynamic_study_s_points_equal_single_runs() {
    let base = small();
    let plan = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec("aspect_ratio", "1.5:3:3"))).unwrap();
    let r = study::run_plan(&plan, 2).unwrap();
    assert_eq!(r.points.len(), 3);
    assert!(r.series.is_none());
    for p in &r.points {
        // Each point rebuilt everything: the aspect ratio changes the mesh.
        assert_eq!(p.stages, bemrom::analysis::FLUTTER_STAGES, "{}", p.value);
        assert_single_run(p, &Config { aspect_ratio: p.value, ..base.clone() });
    }
    assert!(r.points.iter().all(|p| p.flutter.is_some()), "the small wing flutters at each aspect ratio");
}

#[test]
fn a_structural_study_keeps_the_rom_and_equals_fresh_analyses() {
    let base = small();
    let s = StudySpec {
        param: "mass_ratio".into(),
        values: Values::Text("5:25:5".into()),
        series: Some(SeriesSpec { param: "body_diameter_ratio".into(), values: Values::List(vec![0.0, 0.4]) }),
    };
    let plan = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &s)).unwrap();
    let r = study::run_plan(&plan, 2).unwrap();
    assert_eq!(r.points.len(), 10);
    // The points are curve by curve in the result, whatever the work order.
    let keys: Vec<(f64, f64)> = r.points.iter().map(|p| (p.series.unwrap(), p.value)).collect();
    let want: Vec<(f64, f64)> =
        [0.0, 0.4].iter().flat_map(|s| [5.0, 10.0, 15.0, 20.0, 25.0].map(|v| (*s, v))).collect();
    assert_eq!(keys, want);
    // Two threads, two curves: each thread's chunk is one curve, whose ROM it builds
    // once; every other point only rebuilds the structure.
    let kept = r.points.iter().filter(|p| p.stages == ["structure", "coupling", "sweep"]).count();
    let built = r.points.iter().filter(|p| p.stages.first().map(String::as_str) == Some("mesh")).count();
    assert_eq!((kept + built, built), (10, 2), "{:?}", r.points.iter().map(|p| &p.stages).collect::<Vec<_>>());
    for p in &r.points {
        let cfg = Config { mass_ratio: p.value, body_diameter_ratio: p.series.unwrap(), ..base.clone() };
        assert_single_run(p, &cfg);
    }
}

#[test]
fn threads_give_the_sequential_numbers() {
    let base = small();
    let plan = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec("x_alpha", "0.05:0.3:6"))).unwrap();
    let (one, two) = (study::run_plan(&plan, 1).unwrap(), study::run_plan(&plan, 2).unwrap());
    let numbers =
        |r: &study::StudyResult| -> Vec<_> { r.points.iter().map(|p| (p.value, p.flutter, p.divergence)).collect() };
    assert_eq!(numbers(&one), numbers(&two));
    assert_eq!(one.switches, two.switches);
}

#[test]
fn a_bad_spec_is_an_error_naming_the_field() {
    let base = small();
    let err = |s: StudySpec| bemrom::Case::of(&base).and_then(|case| study::plan(&case, &s)).unwrap_err();
    // An unknown key: the configuration's own error, with the nearest key.
    match err(spec("mas_ratio", "1:2:2")) {
        Error::UnknownKey { key, hint } => assert!(key == "mas_ratio" && hint.contains("`mass_ratio`"), "{hint}"),
        e => panic!("{e}"),
    }
    // A choice is not a numeric field.
    assert_eq!(err(spec("wake_model", "1:2:2")).parameter(), Some("study.param"));
    // Values outside the field's range: the field's error, its range and the point.
    let e = err(spec("mass_ratio", "-1:10:3"));
    assert_eq!(e.parameter(), Some("mass_ratio"));
    assert!(e.to_string().contains("[0.001, 100000]") && e.to_string().contains("mass_ratio = -1"), "{e}");
    // A count takes integers: a list's fractions are refused, a range's rounded.
    assert_eq!(err(spec("beam_elements", "10,12.5")).parameter(), Some("study.values"));
    let plan = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec("beam_elements", "10:12:5"))).unwrap();
    assert_eq!(plan.param.values, [10.0, 11.0, 12.0]);
    // Not MIN:MAX:N; a NaN; too many points; the series on the study's own field.
    assert_eq!(err(spec("sigma", "0.1:0.5")).parameter(), Some("study.values"));
    assert_eq!(err(spec("sigma", "0.1,NaN")).parameter(), Some("study.values"));
    assert_eq!(err(spec("sigma", "0.1:0.5:401")).parameter(), Some("study.values"));
    let own = StudySpec {
        series: Some(SeriesSpec { param: "sigma".into(), values: Values::List(vec![0.3]) }),
        ..spec("sigma", "0.1:0.5:3")
    };
    assert_eq!(err(own).parameter(), Some("study.series"));
    // A study that would take too long: the cost model's estimate, the count advised.
    let fine = Config { mesh: MeshSpec::Custom { chordwise: 40, spanwise: 40 }, ..Config::default() };
    match bemrom::Case::of(&fine).and_then(|case| study::plan(&case, &spec("aspect_ratio", "1:7:400"))).unwrap_err() {
        Error::TooCostly { parameter, advice, .. } => {
            assert_eq!(parameter, "study.values");
            assert!(advice.contains("at most"), "{advice}");
        }
        e => panic!("{e}"),
    }
}

#[test]
fn the_branch_switch_lies_between_the_points_whose_branches_differ() {
    // The default wing: as the c.g. moves aft of x_α ≈ 0.35 the flutter crossing moves
    // from the second branch (torsion-like) to the first (bending-like).
    let base = Config::default();
    let r = bemrom::Case::of(&base).and_then(|case| study::run(&case, &spec("x_alpha", "0.3:0.45:4"))).unwrap();
    let branches: Vec<usize> = r.points.iter().map(|p| p.flutter.expect("flutters").branch).collect();
    assert_eq!(branches, [2, 2, 1, 1]);
    assert_eq!(r.switches.len(), 1, "{:?}", r.switches);
    let s = &r.switches[0];
    assert_eq!((s.between, s.from, s.to), ([0.35, 0.4], 2, 1));
    // The two neighbours, run on their own, flutter on those branches.
    for (x, b) in [(0.35, 2), (0.4, 1)] {
        let once = bemrom::Case::of(&Config { x_alpha: x, ..base.clone() })
            .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
            .unwrap();
        assert_eq!(once.sweep.flutter.unwrap().branch, b, "x_α = {x}");
    }
}

#[test]
fn json_and_csv_carry_every_point() {
    let r = bemrom::Case::of(&small()).and_then(|case| study::run(&case, &spec("sigma", "0.3,0.5"))).unwrap();
    let json: serde_json::Value = serde_json::from_str(&r.to_json()).unwrap();
    assert_eq!(json["points"].as_array().unwrap().len(), 2);
    assert_eq!(json["points"][1]["value"], 0.5);
    assert!(json["points"][0]["flutter"]["speed"].is_number());
    assert!(json.get("series").is_none());
    let csv = r.csv();
    assert_eq!(csv.lines().next(), Some("sigma,flutter_speed,flutter_frequency,reduced_frequency,branch,divergence"));
    assert_eq!(csv.lines().count(), 3);
    let u: f64 = csv.lines().nth(2).unwrap().split(',').nth(1).unwrap().parse().unwrap();
    assert_eq!(Some(u), r.points[1].flutter.map(|f| f.speed));
}

#[test]
fn an_auto_mesh_study_holds_one_mesh_and_its_curve_has_no_steps() {
    // U_F and ω_F against AR 0.5–7 at 40 points on the auto mesh: the auto mesh's counts
    // switch at AR 1 (15 → 10 strips), so the study holds its finest, 32 × 15, over the
    // whole range and says so. A step J between neighbours shows in the fourth
    // difference as 3J ([1, −4, 6, −4, 1] on a step); a smooth curve's is its h⁴
    // derivative. Bound: a quarter of the error estimate shown at the default (±1.0 % of
    // U_F), 0.25 %: the strips' switch at AR 1 was a 0.37 % step; measured on the held
    // mesh at most 0.11 % for U_F (at AR 0.8, the steep short-wing end) and 0.04 % for ω_F.
    let base = bemrom::Case::of(&Config::default()).unwrap();
    let r = study::run(&base, &spec("aspect_ratio", "0.5:7:40")).unwrap();
    assert_eq!(r.held_mesh, Some([32, 15]));
    assert!(study::describe(&r).contains("32 × 15"), "{}", study::describe(&r));
    let f: Vec<_> = r.points.iter().map(|p| p.flutter.expect("flutter at every AR")).collect();
    for (name, v) in
        [("U_F", f.iter().map(|p| p.speed).collect::<Vec<_>>()), ("ω_F", f.iter().map(|p| p.frequency).collect())]
    {
        for (i, w) in v.windows(5).enumerate() {
            let jump = (w[0] - 4.0 * w[1] + 6.0 * w[2] - 4.0 * w[3] + w[4]).abs() / 3.0;
            assert!(jump < 0.0025 * w[2], "{name}: a step of {jump:.2e} at AR {}", r.points[i + 2].value);
        }
    }
}

#[test]
fn a_store_position_study_keeps_the_rom_and_raises_u_f_as_the_store_moves_forward() {
    // The store trade: a tip store of 0.4 m·b moved from one semichord ahead of the
    // elastic axis to one behind it. Each point equals a fresh analysis (1e-12), keeps
    // the aerodynamic ROM (a structural change), and U_F falls monotonically as the
    // store moves aft (mass balance: 6.50, 3.70, 3.07, 2.67, 2.28 on the auto mesh).
    let mut base = small();
    base.speeds.max = 10.0;
    base.speeds.count = 120;
    base.point_masses =
        vec![bemrom::config::point_masses::PointMass { station: 1.0, mass: 0.4, offset: 0.0, inertia: 0.0 }];
    let plan =
        bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec("point_masses.0.offset", "-1:1:5"))).unwrap();
    let r = study::run_plan(&plan, 1).unwrap();
    let speeds: Vec<f64> = r.points.iter().map(|p| p.flutter.as_ref().unwrap().speed).collect();
    assert!(speeds.windows(2).all(|w| w[1] < w[0]), "{speeds:?}");
    // One thread: the first point builds the ROM, every other only the structure.
    for p in &r.points[1..] {
        assert_eq!(p.stages, ["structure", "coupling", "sweep"], "{}", p.value);
    }
    for p in &r.points {
        let mut cfg = base.clone();
        cfg.point_masses[0].offset = p.value;
        assert_single_run(p, &cfg);
    }
    // A row the base lacks is an error of the study's field.
    let e = bemrom::Case::of(&base)
        .and_then(|case| study::plan(&case, &spec("point_masses.1.offset", "0:1:2")))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("study.param"));
}

#[test]
fn a_study_varies_any_table_s_cell() {
    // The outer half's bending stiffness of a stepped beam table, and one mode's
    // damping: each point equals a fresh analysis (1e-12) and rebuilds only the
    // structure.
    use bemrom::config::beam_table::BeamStation;
    let row = |station: f64, ei: f64| BeamStation {
        station,
        ei,
        gj: 1.0,
        mass: 1.0,
        inertia: 1.0,
        cg_shift: 0.0,
        ea_shift: 0.0,
    };
    let mut base = small();
    base.beam_table = vec![row(0.0, 1.0), row(0.5, 1.0), row(0.5, 0.5), row(1.0, 0.5)];
    base.modal_damping = vec![bemrom::config::modal_damping::ModeDamping { damping: 0.01 }];
    for (key, values) in [("beam_table.2.ei", "0.4:0.8:3"), ("modal_damping.0.damping", "0:0.04:3")] {
        let plan = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec(key, values))).unwrap();
        let r = study::run_plan(&plan, 1).unwrap();
        for p in &r.points[1..] {
            assert_eq!(p.stages, ["structure", "coupling", "sweep"], "{key} {}", p.value);
        }
        for p in &r.points {
            let mut cfg = base.clone();
            match key {
                "beam_table.2.ei" => cfg.beam_table[2].ei = p.value,
                _ => cfg.modal_damping[0].damping = p.value,
            }
            assert_single_run(p, &cfg);
        }
    }
    let e = bemrom::Case::of(&base).and_then(|case| study::plan(&case, &spec("beam_table.9.ei", "0:1:2"))).unwrap_err();
    assert!(e.to_string().contains("beam_table.N.station"), "{e}");
}
