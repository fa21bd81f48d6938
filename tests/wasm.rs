//! The WebAssembly binding under `wasm-pack test --node`: the same default analysis as
//! natively, the configuration round trip and the errors. `tests/data/default_flutter.json`
//! holds the native run's numbers; `native_reference_is_current` (native) fails when
//! the code does not reproduce them, so the wasm comparison is against the live code.

const REFERENCE: &str = include_str!("data/default_flutter.json");
/// The free response of the default case at U = 3 from a unit tip twist over 5 periods
/// (`bemrom time-response --speed 3 --duration 5 --format json`).
const TIME_RESPONSE: &str = include_str!("data/time_response.json");

/// `key`'s array of the time-response reference.
fn series(key: &str) -> Vec<f64> {
    let v: serde_json::Value = serde_json::from_str(TIME_RESPONSE).expect("reference JSON");
    v[key].as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// Largest difference between two series over the largest magnitude of the first.
fn relative_gap(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let peak = a.iter().map(|x| x.abs()).fold(0.0, f64::max);
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / peak
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn native_time_response_reference_is_current() {
    let model =
        bemrom::Case::of(&bemrom::Config::default()).and_then(|case| bemrom::Model::build(&case, &mut |_| {})).unwrap();
    let spec = bemrom::aeroelastic::time_response::TimeResponseSpec { speed: 3.0, duration: 5.0, ..Default::default() };
    let r = model.time_response(&spec).unwrap();
    // Regenerate with the command in TIME_RESPONSE's doc if the model changes on purpose.
    assert!(relative_gap(&series("tip_twist"), &r.tip_twist) < 1e-12);
    assert!(relative_gap(&series("tip_deflection"), &r.tip_deflection) < 1e-12);
}

/// The same for the wing-body (D/c 0.4, otherwise the default case).
const WING_BODY: &str = include_str!("data/wing_body_flutter.json");

fn value(json: &str, key: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).expect("reference JSON");
    v[key].as_f64().expect("a number")
}

fn reference(key: &str) -> f64 {
    value(REFERENCE, key)
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn native_wing_body_reference_is_current() {
    let cfg = bemrom::Config { body_diameter_ratio: 0.4, ..bemrom::Config::default() };
    let r = bemrom::Case::of(&cfg).and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {})).unwrap();
    let f = r.sweep.flutter.unwrap();
    // Regenerate with: bemrom flutter --body-diameter-ratio 0.4 --format json.
    assert!((f.speed - value(WING_BODY, "speed")).abs() < 1e-9 * f.speed, "{}", f.speed);
    assert!((f.frequency - value(WING_BODY, "frequency")).abs() < 1e-9, "{}", f.frequency);
    assert!((r.divergence.unwrap() - value(WING_BODY, "divergence")).abs() < 1e-9 * 3.7);
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn native_reference_is_current() {
    let r = bemrom::Case::of(&bemrom::Config::default())
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap();
    let f = r.sweep.flutter.unwrap();
    // Regenerate with: bemrom flutter --format json (keys flutter.speed, flutter.frequency,
    // divergence) if the model changes on purpose.
    assert!((f.speed - reference("speed")).abs() < 1e-9 * f.speed, "{} vs {}", f.speed, reference("speed"));
    assert!((f.frequency - reference("frequency")).abs() < 1e-9, "{}", f.frequency);
    assert!((r.divergence.unwrap() - reference("divergence")).abs() < 1e-9 * reference("divergence"));
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use super::{reference, relative_gap, series};
    use bemrom::wasm::{
        analyze, branches_csv, config_schema, default_config, mesh_panels, mesh_warning, refined_configs, speed_error,
        typical_section, validate_config,
    };
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn get(obj: &JsValue, path: &[&str]) -> JsValue {
        let mut v = obj.clone();
        for p in path {
            v = js_sys::Reflect::get(&v, &JsValue::from_str(p)).expect("property");
        }
        v
    }

    #[wasm_bindgen_test]
    fn error_estimate_and_mesh_warning_as_natively() {
        // The two refined configurations of the default case: 48 × 10 and 32 × 15.
        let r = refined_configs(JsValue::UNDEFINED).unwrap();
        let counts = |i: u32| {
            let c = js_sys::Reflect::get_u32(&r, i).unwrap();
            (get(&c, &["mesh", "chordwise"]).as_f64(), get(&c, &["mesh", "spanwise"]).as_f64())
        };
        assert_eq!(counts(0), (Some(48.0), Some(10.0)));
        assert_eq!(counts(1), (Some(32.0), Some(15.0)));
        // The estimate's arithmetic is the core's, to the last bit.
        let e = speed_error(2.0, vec![1.99, 2.005]).unwrap();
        assert_eq!(e, bemrom::mesh_error::speed_error(2.0, [1.99, 2.005]));
        assert!(speed_error(2.0, vec![1.0]).is_err());
        // No warning on the auto mesh; one on the coarse mesh of a thin wing.
        assert!(mesh_warning(JsValue::UNDEFINED).unwrap().is_null());
        let coarse = js_sys::JSON::parse(r#"{"mesh": "coarse", "thickness_ratio": 0.04}"#).unwrap();
        assert!(mesh_warning(coarse).unwrap().as_string().unwrap().contains("16 × 10"));
    }

    #[wasm_bindgen_test]
    fn the_model_handle_agrees_with_analyze_and_with_native() {
        use bemrom::wasm::JsModel;
        let mut stages = Vec::new();
        let progress = js_sys::Function::new_with_args("s", "this.push(s)");
        let list = js_sys::Array::new();
        let progress = progress.bind0(&list);
        let mut model = JsModel::build(JsValue::UNDEFINED, Some(progress), JsValue::UNDEFINED).unwrap();
        stages.extend(list.iter().map(|s| s.as_string().unwrap()));
        assert_eq!(stages, &bemrom::analysis::FLUTTER_STAGES[..7]);
        let via = model.analyze(JsValue::UNDEFINED, None).unwrap();
        let once = analyze(JsValue::UNDEFINED, None).unwrap();
        // The same arithmetic: the same numbers (1e-12 admits round-off only; the native
        // and wasm builds are ~1e-9 apart, docs/method.md §3.9).
        let (a, b) =
            (get(&via, &["flutter", "speed"]).as_f64().unwrap(), get(&once, &["flutter", "speed"]).as_f64().unwrap());
        assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
        // A structural change runs the structure, the coupling and the sweep only.
        let cfg = js_sys::JSON::parse(r#"{"x_alpha": 0.3}"#).unwrap();
        let r = model.analyze(cfg, None).unwrap();
        let ran: Vec<String> = js_sys::Array::from(&get(&r, &["timings"]))
            .iter()
            .map(|t| js_sys::Array::from(&t).get(0).as_string().unwrap())
            .collect();
        assert_eq!(ran, ["structure", "coupling", "sweep"]);
        // The free response against the native run's. The wasm model's roots differ from
        // the native ones by ~1e-9 (the ROM's eigenvectors round differently: U_F agrees
        // to 1.6e-9); a response e^{λt} then differs by |Δλ| t relative to its size, 4e-8
        // after 5 periods. So: the roots within 1e-8, and the response within 1e-9 plus
        // what that root difference explains. The response's own arithmetic (e^{AΔt} and
        // the march) agrees to 1e-12 on a given matrix (`free_response_is_exact_in_wasm`).
        model.analyze(default_config().unwrap(), None).unwrap();
        let spec = js_sys::JSON::parse(r#"{"speed": 3, "duration": 5}"#).unwrap();
        let tr = model.time_response(spec).unwrap();
        let arr = |k: &str| -> Vec<f64> {
            js_sys::Array::from(&get(&tr, &[k])).iter().map(|v| v.as_f64().unwrap()).collect()
        };
        let gap = relative_gap(&series("tip_twist"), &arr("tip_twist"))
            .max(relative_gap(&series("tip_deflection"), &arr("tip_deflection")));
        let (ev, ev_ref) = (arr("eigenvalue"), series("eigenvalue"));
        let dl = (ev[0] - ev_ref[0]).hypot(ev[1] - ev_ref[1]);
        assert!(dl < 1e-8, "the least-stable root {ev:?} vs native {ev_ref:?}");
        let t_end = 2.0 * std::f64::consts::PI * 5.0;
        assert!(gap < 1e-9 + 2.0 * dl * t_end, "{gap:e} with |Δλ| = {dl:e}");
        // The flutter root: typed arrays of the mesh's size, and errors by name.
        let f = get(&once, &["flutter"]);
        let (u, b) = (get(&f, &["speed"]).as_f64().unwrap(), get(&f, &["branch"]).as_f64().unwrap());
        let root = model.root(u, b, JsValue::UNDEFINED).unwrap();
        let n = get(&once, &["mesh", "body"]).as_f64().unwrap() as u32;
        let cp: js_sys::Float64Array = get(&root, &["cp_re"]).into();
        assert_eq!(cp.length(), n);
        let disp: js_sys::Float64Array = get(&root, &["displacement_re"]).into();
        assert_eq!(disp.length(), 12 * n);
        let e = model.root(u, 0.0, JsValue::UNDEFINED).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("branch"));
        let e = model
            .time_response(js_sys::JSON::parse(r#"{"speed": 3, "duration": -1, "colour": 1}"#).unwrap())
            .unwrap_err();
        assert!(get(&e, &["message"]).as_string().unwrap().contains("colour"), "unknown key refused");
    }

    #[wasm_bindgen_test]
    fn free_response_is_exact_in_wasm() {
        // The same accuracy test natively (src/aeroelastic/time_response.rs) and here: a
        // damped oscillator marched by e^{AΔt} against its closed form, to 1e-12.
        let (zeta, w) = (0.05f64, 1.3f64);
        let a = faer::Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => 1.0,
            (1, 0) => -w * w,
            (1, 1) => -2.0 * zeta * w,
            _ => 0.0,
        });
        let xs = bemrom::aeroelastic::time_response::free_response(&a, &[1.0, 0.0], 0.1, 500).unwrap();
        let wd = w * (1.0 - zeta * zeta).sqrt();
        for (n, x) in xs.iter().enumerate() {
            let t = n as f64 * 0.1;
            let want = (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
            assert!((x[0] - want).abs() < 1e-12, "t = {t}: {} vs {want}", x[0]);
        }
    }

    #[wasm_bindgen_test]
    fn config_round_trip() {
        let d = default_config().unwrap();
        let back = validate_config(d.clone()).unwrap();
        assert_eq!(js_sys::JSON::stringify(&d).unwrap(), js_sys::JSON::stringify(&back).unwrap());
        assert_eq!(get(&d, &["aspect_ratio"]).as_f64(), Some(2.0));
        assert_eq!(get(&d, &["mesh"]).as_string().as_deref(), Some("auto"));
    }

    #[wasm_bindgen_test]
    fn invalid_input_names_the_parameter() {
        let cfg = js_sys::JSON::parse(r#"{"aspect_ratio": -1}"#).unwrap();
        let e = validate_config(cfg).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("aspect_ratio"));
        let msg = get(&e, &["message"]).as_string().unwrap();
        assert!(msg.contains("[0.1, 200]"), "{msg}");
        let typo = js_sys::JSON::parse(r#"{"aspect_ration": 1}"#).unwrap();
        assert!(validate_config(typo).is_err());
    }

    #[wasm_bindgen_test]
    fn every_invalid_field_in_one_error() {
        // Three fields out of range: one Error, its `errors` list names all three in the
        // parameter table's order, and `parameter` is the first.
        let cfg =
            js_sys::JSON::parse(r#"{"sigma": -1, "aspect_ratio": 0, "speeds": {"min": 0.1, "max": 5, "count": 1}}"#)
                .unwrap();
        let e = validate_config(cfg).unwrap_err();
        let list = js_sys::Array::from(&get(&e, &["errors"]));
        let names: Vec<String> = list.iter().map(|x| get(&x, &["parameter"]).as_string().unwrap()).collect();
        assert_eq!(names, ["sigma", "aspect_ratio", "speeds.count"]);
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("sigma"));
        let msg = get(&list.get(1), &["message"]).as_string().unwrap();
        assert!(msg.contains("aspect_ratio") && msg.contains("[0.1, 200]"), "{msg}");
    }

    #[wasm_bindgen_test]
    fn schema_lists_every_field_with_its_default() {
        let s = config_schema().unwrap();
        let params = js_sys::Array::from(&get(&s, &["params"]));
        assert_eq!(params.length() as usize, bemrom::config::schema::PARAMS.len());
        let d = default_config().unwrap();
        for p in params.iter() {
            let key = get(&p, &["key"]).as_string().unwrap();
            let path: Vec<&str> = key.split('.').collect();
            if key.starts_with("mesh") {
                continue; // the default mesh is a preset name; its counts are derived
            }
            let default = get(&p, &["default"]);
            assert_eq!(
                js_sys::JSON::stringify(&default).unwrap(),
                js_sys::JSON::stringify(&get(&d, &path)).unwrap(),
                "{key}"
            );
        }
        assert_eq!(js_sys::Array::from(&get(&s, &["stages"])).length(), 8);
    }

    #[wasm_bindgen_test]
    fn default_analysis_agrees_with_native() {
        let r = analyze(JsValue::UNDEFINED, None).unwrap();
        let speed = get(&r, &["flutter", "speed"]).as_f64().unwrap();
        let freq = get(&r, &["flutter", "frequency"]).as_f64().unwrap();
        // Native and wasm round differently (different libm, no FMA): 1e-6 relative.
        assert!((speed - reference("speed")).abs() < 1e-6 * speed, "{speed} vs {}", reference("speed"));
        assert!((freq - reference("frequency")).abs() < 1e-6, "{freq}");
        let branches = js_sys::Array::from(&get(&r, &["branches"]));
        assert_eq!(branches.length(), 4);
        // The CLI's CSV layout: a header and a row a branch and speed (4 × 50).
        let csv = branches_csv(r).unwrap();
        assert_eq!(csv.lines().next(), Some("branch,speed,damping,frequency"));
        assert_eq!(csv.lines().count(), 1 + 4 * 50);
    }

    #[wasm_bindgen_test]
    fn wing_body_analysis_agrees_with_native() {
        let cfg = js_sys::JSON::parse(r#"{"body_diameter_ratio": 0.4}"#).unwrap();
        let r = analyze(cfg, None).unwrap();
        let speed = get(&r, &["flutter", "speed"]).as_f64().unwrap();
        let expected = super::value(super::WING_BODY, "speed");
        // As for the wing alone: 1e-6 relative between native and wasm rounding.
        assert!((speed - expected).abs() < 1e-6 * speed, "{speed} vs {expected}");
        // The fuselage's panels are in the mesh summary: 672 wing (auto 32 × 10) + 560 body.
        assert_eq!(get(&r, &["mesh", "body"]).as_f64(), Some(1232.0));
        // A body wider than the two wings is refused with the parameter named.
        let bad = js_sys::JSON::parse(r#"{"body_diameter_ratio": 1.0, "aspect_ratio": 0.2}"#).unwrap();
        let e = validate_config(bad).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("body_diameter_ratio"));
    }

    #[wasm_bindgen_test]
    fn typical_section_overlay() {
        let r = typical_section(JsValue::UNDEFINED, JsValue::from_str("theodorsen")).unwrap();
        let u = get(&r, &["flutter", "speed"]).as_f64().unwrap();
        assert!((u - 2.2162).abs() / 2.2162 < 5e-3, "{u}");
        assert!(typical_section(JsValue::UNDEFINED, JsValue::from_str("nope")).is_err());
    }

    /// The `parameter` of the Error a call threw.
    fn parameter(e: &JsValue) -> Option<String> {
        get(e, &["parameter"]).as_string()
    }

    fn message(e: &JsValue) -> String {
        get(e, &["message"]).as_string().unwrap_or_default()
    }

    /// A JS object from `(key, value)` pairs (values JSON can not carry, like NaN).
    fn object(pairs: &[(&str, JsValue)]) -> JsValue {
        let o = js_sys::Object::new();
        for (k, v) in pairs {
            js_sys::Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
        }
        o.into()
    }

    #[wasm_bindgen_test]
    fn non_finite_numbers_maps_and_arrays_are_named() {
        // NaN and ±Infinity: JSON.stringify would write null ("invalid type: null").
        let e = validate_config(object(&[("sigma", JsValue::from_f64(f64::NAN))])).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("sigma"));
        assert!(message(&e).contains("NaN") && !message(&e).contains("line 1"), "{}", message(&e));
        let speeds = object(&[
            ("min", JsValue::from_f64(0.1)),
            ("max", JsValue::from_f64(f64::INFINITY)),
            ("count", JsValue::from_f64(10.0)),
        ]);
        let e = validate_config(object(&[("speeds", speeds)])).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("speeds.max"));
        assert!(message(&e).contains("Infinity"), "{}", message(&e));
        // A Map is refused, not read as {} (the defaults).
        let map = js_sys::Map::new();
        map.set(&JsValue::from_str("sigma"), &JsValue::from_f64(0.9));
        let e = validate_config(map.into()).unwrap_err();
        assert!(message(&e).contains("Map"), "{}", message(&e));
        // The configuration is an object: [0.9, 0.3] is not σ, a.
        let e = validate_config(js_sys::JSON::parse("[0.9, 0.3]").unwrap()).unwrap_err();
        assert!(message(&e).contains("must be a JSON object"), "{}", message(&e));
        let e = validate_config(js_sys::JSON::parse(r#"{"speeds": [1, 5, 10]}"#).unwrap()).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("speeds"));
        // An unknown key inside a custom mesh names the mesh and the key.
        let cfg = js_sys::JSON::parse(r#"{"mesh": {"chordwise": 16, "spanwise": 10, "wake_rows": 80}}"#).unwrap();
        let e = validate_config(cfg).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("mesh"));
        assert!(message(&e).contains("wake_rows"), "{}", message(&e));
    }

    #[wasm_bindgen_test]
    fn typical_section_checks_before_it_allocates_and_names_aero() {
        // count 1e9 is refused before the speed list is built (8 GB: a trap).
        let cfg = js_sys::JSON::parse(r#"{"speeds": {"min": 0.1, "max": 5, "count": 1e9}}"#).unwrap();
        let e = typical_section(cfg, JsValue::from_str("theodorsen")).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("speeds.count"));
        // An aero that is not a string: an Error naming aero, not a memory-access trap.
        for aero in [JsValue::from_f64(5.0), js_sys::Object::new().into(), JsValue::UNDEFINED] {
            let e = typical_section(default_config().unwrap(), aero).unwrap_err();
            assert_eq!(parameter(&e).as_deref(), Some("aero"));
            assert!(message(&e).contains("theodorsen"), "{}", message(&e));
        }
    }

    #[wasm_bindgen_test]
    fn mesh_panels_for_the_mesh_view() {
        use wasm_bindgen::JsCast;
        let m = mesh_panels(JsValue::UNDEFINED).unwrap();
        // The default (auto) mesh of the 12 % wing: 32 × 10 a surface, two surfaces and a
        // 32-panel tip cap.
        assert_eq!(get(&m, &["count"]).as_f64(), Some(672.0));
        let corners = get(&m, &["corners"]).dyn_into::<js_sys::Float64Array>().unwrap().to_vec();
        let components = get(&m, &["components"]).dyn_into::<js_sys::Uint8Array>().unwrap().to_vec();
        assert_eq!(corners.len(), 672 * 12);
        assert_eq!(components.iter().filter(|c| **c == 0).count(), 640);
        assert_eq!(components.iter().filter(|c| **c == 1).count(), 32);
        // Chord 2 (b = 1), semispan AR·c = 4, 12 % thick.
        let (mut xmax, mut ymax, mut zmax) = (0f64, 0f64, 0f64);
        for p in corners.chunks(3) {
            xmax = xmax.max(p[0]);
            ymax = ymax.max(p[1]);
            zmax = zmax.max(p[2]);
        }
        assert!((xmax - 2.0).abs() < 1e-9 && (ymax - 4.0).abs() < 1e-9, "{xmax} {ymax}");
        assert!((zmax - 0.12).abs() < 0.01, "{zmax}");
        let names = js_sys::Array::from(&get(&m, &["component_names"]));
        assert_eq!(names.get(1).as_string().as_deref(), Some("tip cap"));
        // Bad input is an Error naming the field, never a panic.
        let e = mesh_panels(js_sys::JSON::parse(r#"{"aspect_ratio": -1}"#).unwrap()).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("aspect_ratio"));
    }

    #[wasm_bindgen_test]
    fn runs_over_the_tab_s_memory_are_refused_before_allocation() {
        // The convergence study's finest wing-body mesh needs an estimated 1.45 GiB
        // (measured 1.40 GiB natively): within the native limit, over the 1 GiB a tab
        // is given. Refused at once, naming the mesh and what fits.
        let cfg = js_sys::JSON::parse(
            r#"{"aspect_ratio": 2, "body_diameter_ratio": 0.4, "mesh": {"chordwise": 128, "spanwise": 20}}"#,
        )
        .unwrap();
        let e = analyze(cfg, None).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("mesh"));
        let m = message(&e);
        assert!(m.contains("1.0 GiB") && m.contains("fits with at most"), "{m}");
        // 76 × 50 (unchecked, 2.2 GB of wasm memory and 59 s in Node) likewise.
        let cfg = js_sys::JSON::parse(r#"{"mesh": {"chordwise": 76, "spanwise": 50}}"#).unwrap();
        assert_eq!(parameter(&analyze(cfg, None).unwrap_err()).as_deref(), Some("mesh"));
    }

    #[wasm_bindgen_test]
    fn an_unknown_key_is_the_parameter() {
        let e = validate_config(js_sys::JSON::parse(r#"{"aspect_ration": 1}"#).unwrap()).unwrap_err();
        assert_eq!(parameter(&e).as_deref(), Some("aspect_ration"));
        assert!(message(&e).contains("did you mean `aspect_ratio`"), "{}", message(&e));
    }

    // The state-space export and the SI results (docs/usage.md): the binding returns the
    // core's numbers, which the JSON of JS values carries bit for bit.
    const SMALL: &str =
        r#"{"mesh": {"chordwise": 4, "spanwise": 2}, "wake_rows": 10, "aero_modes": 6, "design_dive_speed": 2}"#;

    #[wasm_bindgen_test]
    fn state_space_is_the_core_s_export() {
        let cfg = js_sys::JSON::parse(SMALL).unwrap();
        let s = bemrom::wasm::state_space(cfg.clone(), 2.5).unwrap();
        let native = bemrom::Case::of(&bemrom::Config::from_json(SMALL).unwrap())
            .and_then(|case| bemrom::analysis::state_space(&case, Some(2.5), &mut |_| {}))
            .unwrap();
        let text = js_sys::JSON::stringify(&s).unwrap().as_string().unwrap();
        let back: bemrom::aeroelastic::export::StateSpace = serde_json::from_str(&text).unwrap();
        assert_eq!(back, native);
        let e = bemrom::wasm::state_space(cfg, 0.0).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("speed"));
    }

    #[wasm_bindgen_test]
    fn the_model_handle_answers_the_page_s_questions() {
        use bemrom::wasm::JsModel;
        let cfg = js_sys::JSON::parse(SMALL).unwrap();
        // The state space from a model at hand: the free function's, without a rebuild.
        let model = JsModel::build(cfg.clone(), None, JsValue::UNDEFINED).unwrap();
        let json = |v: &JsValue| js_sys::JSON::stringify(v).unwrap().as_string().unwrap();
        assert_eq!(json(&model.state_space(2.5).unwrap()), json(&bemrom::wasm::state_space(cfg.clone(), 2.5).unwrap()));
        assert_eq!(get(&model.state_space(0.0).unwrap_err(), &["parameter"]).as_string().as_deref(), Some("speed"));
        // The CLI's words: the margin, the mesh view's caption.
        let analysis = analyze(cfg.clone(), None).unwrap();
        let report: bemrom::Report = serde_json::from_str(&json(&analysis)).unwrap();
        let text = bemrom::wasm::margin_text(get(&analysis, &["margin"])).unwrap();
        assert_eq!(text, report.margin.unwrap().summary());
        let case = bemrom::Case::new(bemrom::Config::from_json(SMALL).unwrap()).unwrap();
        let caption = case.mesh_view_caption(&case.wing().mesh().components);
        assert_eq!(get(&mesh_panels(cfg.clone()).unwrap(), &["caption"]).as_string(), Some(caption));
        // A study's result from its plan and the points' results, as the CLI assembles it.
        let spec = js_sys::JSON::parse(r#"{"param": "x_alpha", "values": "0.1:0.3:3"}"#).unwrap();
        let plan = bemrom::wasm::study_plan(cfg.clone(), spec).unwrap();
        let points: js_sys::Array = js_sys::Array::from(&get(&plan, &["points"]));
        let mut runner = JsModel::build(get(&points.get(0), &["config"]), None, JsValue::UNDEFINED).unwrap();
        let done: js_sys::Array = points.iter().map(|p| runner.study_point(p).unwrap()).collect();
        let result = bemrom::wasm::study_result(plan.clone(), done.clone().into()).unwrap();
        let back: bemrom::study::StudyResult = serde_json::from_str(&json(&result)).unwrap();
        let spec = serde_json::from_str(r#"{"param": "x_alpha", "values": "0.1:0.3:3"}"#).unwrap();
        let core = bemrom::study::run(&case, &spec).unwrap();
        assert_eq!((back.points.len(), &back.switches), (3, &core.switches));
        for (a, b) in back.points.iter().zip(&core.points) {
            let (a, b) = (a.flutter.unwrap().speed, b.flutter.unwrap().speed);
            assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
        }
        done.pop();
        let e = bemrom::wasm::study_result(plan, done.into()).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("points"));
    }

    #[wasm_bindgen_test]
    fn each_call_checks_the_configuration_and_converts_the_structure_once() {
        use bemrom::audit::counts;
        use bemrom::wasm::JsModel;
        let cfg = || js_sys::JSON::parse(SMALL).unwrap();
        let before = counts();
        analyze(cfg(), None).unwrap();
        assert_eq!(counts().validations - before.validations, 1, "analyze(config)");
        let before = counts();
        let mut model = JsModel::build(cfg(), None, JsValue::UNDEFINED).unwrap();
        model.analyze(JsValue::UNDEFINED, None).unwrap();
        assert_eq!(counts().validations - before.validations, 1, "Model.build(config) + model.analyze()");
        // The SI structure: converted once by structureConfig, or by the page's siConfig;
        // the analysis of the configuration either gives converts nothing more.
        let structure = js_sys::JSON::parse(
            r#"{"ei": 84, "gj": 41, "mass": 5, "inertia": 0.028, "elastic_axis": 0.4, "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6}"#,
        )
        .unwrap();
        let before = counts();
        let out =
            bemrom::wasm::structure_config(structure, js_sys::JSON::parse(r#"{"altitude_km": 3}"#).unwrap(), cfg())
                .unwrap();
        analyze(get(&out, &["config"]), None).unwrap();
        assert_eq!(counts().si_conversions - before.si_conversions, 1, "structureConfig + analyze");
        let form = r#"{"chord": 0.8, "semispan": 1.6, "ei": 6450, "gj": 1560, "mass": 6, "inertia": 0.12,
            "elastic_axis": 35, "centre_of_gravity": 42, "air": "altitude", "altitude": 3}"#;
        let before = counts();
        let out = bemrom::wasm::si_config(js_sys::JSON::parse(form).unwrap(), cfg()).unwrap();
        analyze(get(&out, &["config"]), None).unwrap();
        assert_eq!(counts().si_conversions - before.si_conversions, 1, "siConfig + analyze");
    }

    #[wasm_bindgen_test]
    fn structure_in_the_air_and_si_results_as_natively() {
        let structure = js_sys::JSON::parse(
            r#"{"ei": 84, "gj": 41, "mass": 5, "inertia": 0.028, "elastic_axis": 0.4, "centre_of_gravity": 0.45, "chord": 0.3, "semispan": 0.6}"#,
        )
        .unwrap();
        let air = js_sys::JSON::parse(r#"{"altitude_km": 3}"#).unwrap();
        let out = bemrom::wasm::structure_config(structure.clone(), air, js_sys::JSON::parse(SMALL).unwrap()).unwrap();
        let reference = get(&out, &["reference"]);
        let rho = bemrom::structure::atmosphere::isa(3000.0).unwrap().density;
        assert_eq!(get(&reference, &["density"]).as_f64(), Some(rho));
        let analysis = analyze(get(&out, &["config"]), None).unwrap();
        let si = bemrom::wasm::si_results(analysis.clone(), reference.clone()).unwrap();
        // The native SI form of the same report.
        let report: bemrom::Report =
            serde_json::from_str(&js_sys::JSON::stringify(&analysis).unwrap().as_string().unwrap()).unwrap();
        let r: bemrom::structure::air::SiReference =
            serde_json::from_str(&js_sys::JSON::stringify(&reference).unwrap().as_string().unwrap()).unwrap();
        let native = bemrom::report::SiResults::of(&report, &r);
        let back: bemrom::report::SiResults =
            serde_json::from_str(&js_sys::JSON::stringify(&si).unwrap().as_string().unwrap()).unwrap();
        assert_eq!(back, native);
        assert!(get(&analysis, &["margin", "ratio"]).as_f64().is_some() || get(&analysis, &["flutter"]).is_null());
        // Both an altitude and a density: an error naming the density.
        let both = js_sys::JSON::parse(r#"{"altitude_km": 3, "density": 1}"#).unwrap();
        let e = bemrom::wasm::structure_config(structure, both, JsValue::UNDEFINED).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("density"));
    }

    #[wasm_bindgen_test]
    fn a_model_of_a_wing_in_si_units_answers_in_them_as_natively() {
        use bemrom::wasm::JsModel;
        use wasm_bindgen::JsCast;
        // The page's SI form's wing: the model built with its reference keeps it through
        // an update, and its responses are the CLI's of the same --structure: SI scales,
        // and a rule's design gust in m/s EAS at the altitude.
        let form = r#"{"chord": 0.8, "semispan": 1.6, "ei": 6450, "gj": 1560, "mass": 6, "inertia": 0.12,
            "elastic_axis": 35, "centre_of_gravity": 42, "air": "altitude", "altitude": 3}"#;
        let out =
            bemrom::wasm::si_config(js_sys::JSON::parse(form).unwrap(), js_sys::JSON::parse(SMALL).unwrap()).unwrap();
        let (config, reference) = (get(&out, &["config"]), get(&out, &["reference"]));
        let mut model = JsModel::build(config.clone(), None, reference.clone()).unwrap();
        model.analyze(config.clone(), None).unwrap();
        let text = |v: &JsValue| js_sys::JSON::stringify(v).unwrap().as_string().unwrap();
        let native = {
            let r: bemrom::structure::air::SiReference = serde_json::from_str(&text(&reference)).unwrap();
            let cfg = bemrom::Config::from_json(&text(&config)).unwrap();
            bemrom::Model::build(&bemrom::Case::with_reference(cfg, r).unwrap(), &mut |_| {}).unwrap()
        };
        let spec = r#"{"design": {"rule": "cs-25"}, "length_m": 20}"#;
        let got: bemrom::aeroelastic::gust::GustResponse =
            serde_json::from_str(&text(&model.gust(js_sys::JSON::parse(spec).unwrap(), None).unwrap())).unwrap();
        let want = bemrom::analysis::gust(&native, &serde_json::from_str(spec).unwrap(), None, &mut |_| {}).unwrap();
        assert!(got.si.is_some() && got.outputs[2].si.as_ref().map(|s| s.unit.as_str()) == Some("N"));
        assert_eq!((got.gust.length, got.time.len()), (want.gust.length, want.time.len()));
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
        assert!(rel(got.gust.amplitude, want.gust.amplitude) < 1e-6, "{} {}", got.gust.amplitude, want.gust.amplitude);
        assert!(rel(got.peaks[3].max, want.peaks[3].max) < 1e-6, "{:?} {:?}", got.peaks[3], want.peaks[3]);
        let t = model.turbulence(js_sys::Object::new().into(), None, None).unwrap();
        assert!(get(&t, &["outputs"]).dyn_into::<js_sys::Array>().unwrap().get(3).is_object());
        assert_eq!(get(&t, &["si", "1"]).as_f64(), got.si.map(|s| s[1]));
        let tuned = model
            .tuned_gust(js_sys::JSON::parse(r#"{"count": 3, "length_min": 10, "length_max": 30}"#).unwrap(), None, None)
            .unwrap();
        assert_eq!(get(&tuned, &["lengths"]).dyn_into::<js_sys::Array>().unwrap().length(), 3);
        // Without a reference the SI fields are refused by name.
        let plain = JsModel::build(config, None, JsValue::UNDEFINED).unwrap();
        let e = plain.gust(js_sys::JSON::parse(spec).unwrap(), None).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("design"));
    }

    #[wasm_bindgen_test]
    fn the_si_form_is_the_core_s_conversion_and_its_errors_are_named() {
        use bemrom::structure::si_form::SiForm;
        let text = r#"{"chord": 0.8, "semispan": 1.6, "ei": 6450, "ei_tip": 3000, "gj": 1560, "mass": 6, "inertia": 0.12,
            "elastic_axis": 35, "centre_of_gravity": 42, "air": "altitude", "altitude": 3, "dive_speed_eas": 55}"#;
        let base = r#"{"sweep_deg": 20, "taper_ratio": 0.6}"#;
        let out =
            bemrom::wasm::si_config(js_sys::JSON::parse(text).unwrap(), js_sys::JSON::parse(base).unwrap()).unwrap();
        let form: SiForm = serde_json::from_str(text).unwrap();
        let native = form.apply(&bemrom::Config::from_json(base).unwrap()).unwrap();
        let json = |v: &JsValue| js_sys::JSON::stringify(v).unwrap().as_string().unwrap();
        let cfg = bemrom::Config::from_json(&json(&get(&out, &["config"]))).unwrap();
        assert_eq!(cfg, native.config);
        let reference: bemrom::structure::air::SiReference =
            serde_json::from_str(&json(&get(&out, &["reference"]))).unwrap();
        assert_eq!(reference, native.reference);
        assert_eq!(get(&out, &["speed_scale"]).as_f64(), Some(native.speed_scale));
        // The inverse: the same form back, to round-off.
        let back = bemrom::wasm::si_form(
            get(&out, &["config"]),
            js_sys::JSON::parse(text).unwrap(),
            get(&out, &["reference"]),
        )
        .unwrap();
        let back: SiForm = serde_json::from_str(&json(&back)).unwrap();
        assert_eq!(back, SiForm::from_config(&native.config, &form, &native.reference).unwrap());
        assert!((back.ei - 6450.0).abs() < 1e-9 && (back.ei_tip.unwrap() - 3000.0).abs() < 1e-9);
        // Every bad field at once, each by its key; a NaN by name; an unknown key.
        let bad = text.replace("\"ei\": 6450", "\"ei\": -1").replace("\"elastic_axis\": 35", "\"elastic_axis\": 135");
        let e = bemrom::wasm::si_config(js_sys::JSON::parse(&bad).unwrap(), JsValue::UNDEFINED).unwrap_err();
        let names: Vec<String> = js_sys::Array::from(&get(&e, &["errors"]))
            .iter()
            .map(|x| get(&x, &["parameter"]).as_string().unwrap())
            .collect();
        assert_eq!(names, ["ei", "elastic_axis"]);
        let nan = js_sys::JSON::parse(text).unwrap();
        js_sys::Reflect::set(&nan, &"gj".into(), &f64::NAN.into()).unwrap();
        let e = bemrom::wasm::si_config(nan, JsValue::UNDEFINED).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("gj"));
        let typo = text.replace("\"gj\"", "\"gjj\"");
        let e = bemrom::wasm::si_config(js_sys::JSON::parse(&typo).unwrap(), JsValue::UNDEFINED).unwrap_err();
        assert!(message(&e).contains("gjj"), "{}", message(&e));
        // The table: every field, the replaced keys.
        let schema = bemrom::wasm::si_schema().unwrap();
        assert_eq!(
            js_sys::Array::from(&get(&schema, &["fields"])).length() as usize,
            bemrom::structure::si_form::SI_FIELDS.len()
        );
        assert_eq!(js_sys::Array::from(&get(&schema, &["replaces"])).length(), 17);
        // A flap in the form: the core's conversion too, and its rules' errors by the form's keys.
        let flap = r#", "flap_hinge": 75, "flap_span_start": 0.8, "flap_span_end": 1.6, "flap_spring": "stiffness",
            "flap_hinge_stiffness": 240, "flap_mass": 1.2, "flap_centre_of_gravity": 0.03, "flap_inertia": 0.012}"#;
        let flapped = text.replace('}', flap);
        let out = bemrom::wasm::si_config(js_sys::JSON::parse(&flapped).unwrap(), js_sys::JSON::parse(base).unwrap())
            .unwrap();
        let form: SiForm = serde_json::from_str(&flapped).unwrap();
        let native = form.apply(&bemrom::Config::from_json(base).unwrap()).unwrap();
        let cfg = bemrom::Config::from_json(&json(&get(&out, &["config"]))).unwrap();
        assert_eq!(cfg, native.config);
        assert!((cfg.flap.chord_fraction - 0.25).abs() < 1e-15, "{:?}", cfg.flap);
        let inverted = flapped.replace("\"flap_span_start\": 0.8", "\"flap_span_start\": 1.7");
        let e = bemrom::wasm::si_config(js_sys::JSON::parse(&inverted).unwrap(), JsValue::UNDEFINED).unwrap_err();
        assert_eq!(get(&e, &["parameter"]).as_string().as_deref(), Some("flap_span_end"), "{}", message(&e));
    }
}
