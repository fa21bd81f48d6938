//! Configuration defaults, JSON round trip and validation errors.

use bemrom::config::{Config, MeshPreset, MeshSpec};
use bemrom::Error;

#[test]
fn defaults_are_the_papers() {
    let c = Config::default();
    assert_eq!((c.sigma, c.a, c.x_alpha, c.mass_ratio, c.r_alpha), (0.4, -0.2, 0.1, 20.0, 0.5));
    assert_eq!((c.aspect_ratio, c.body_diameter_ratio, c.thickness_ratio), (2.0, 0.0, 0.12));
    assert_eq!((c.wake_length, c.wake_rows, c.wake_first_row), (10.0, 40, 0.25));
    assert_eq!(c.mesh, MeshSpec::Preset(MeshPreset::Auto));
    c.validate().unwrap();
}

#[test]
fn json_round_trip_and_partial_input() {
    let c = Config { aspect_ratio: 3.5, mesh: MeshSpec::Custom { chordwise: 12, spanwise: 7 }, ..Config::default() };
    let back = Config::from_json(&c.to_json()).unwrap();
    assert_eq!(c, back);
    let partial = Config::from_json(r#"{"aspect_ratio": 1, "mesh": "paper"}"#).unwrap();
    assert_eq!(partial.aspect_ratio, 1.0);
    assert_eq!(partial.panels(), (16, 50));
    assert_eq!(partial.sigma, 0.4);
    // A typo is an error, not a silently ignored field, and the nearest key is suggested.
    // Its `parameter` is the key as given: what to rename or remove (inside a nested
    // object it is the object, a field of the form).
    let e = Config::from_json(r#"{"aspect_ration": 1}"#).unwrap_err();
    assert!(matches!(e, Error::UnknownKey { .. }), "{e}");
    assert_eq!(e.parameter(), Some("aspect_ration"));
    assert!(e.to_string().contains("did you mean `aspect_ratio`"), "{e}");
}

fn field_of(c: Config) -> Option<&'static str> {
    c.validate().err().and_then(|e| e.parameter().and_then(bemrom::config::field_name))
}

#[test]
fn bad_input_names_the_parameter() {
    let d = Config::default;
    assert_eq!(field_of(Config { aspect_ratio: -1.0, ..d() }), Some("aspect_ratio"));
    assert_eq!(field_of(Config { aspect_ratio: f64::NAN, ..d() }), Some("aspect_ratio"));
    assert_eq!(field_of(Config { aspect_ratio: f64::INFINITY, ..d() }), Some("aspect_ratio"));
    assert_eq!(field_of(Config { sigma: 0.0, ..d() }), Some("sigma"));
    assert_eq!(field_of(Config { mass_ratio: -3.0, ..d() }), Some("mass_ratio"));
    assert_eq!(field_of(Config { r_alpha: 0.05, ..d() }), Some("r_alpha"));
    assert_eq!(field_of(Config { thickness_ratio: 0.0, ..d() }), Some("thickness_ratio"));
    assert_eq!(
        field_of(Config { mesh: MeshSpec::Custom { chordwise: 0, spanwise: 10 }, ..d() }),
        Some("mesh.chordwise")
    );
    assert_eq!(field_of(Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 0 }, ..d() }), Some("mesh.spanwise"));
    assert_eq!(field_of(Config { wake_rows: 0, ..d() }), Some("wake_rows"));
    assert_eq!(field_of(Config { wake_length: f64::NAN, ..d() }), Some("wake_length"));
    let msg = Config { aspect_ratio: -1.0, ..d() }.validate().unwrap_err().to_string();
    assert!(msg.contains("aspect_ratio") && msg.contains("[0.1, 200]"), "{msg}");
}

#[test]
fn too_large_a_mesh_is_refused_before_allocation() {
    let c = Config { mesh: MeshSpec::Custom { chordwise: 200, spanwise: 500 }, ..Config::default() };
    let e = c.validate().unwrap_err();
    assert!(matches!(e, Error::TooCostly { .. }), "{e}");
    assert_eq!(e.parameter(), Some("mesh"));
    // The pipeline refuses it too, without a panic.
    assert!(bemrom::Case::of_purpose(&c, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 0.0, &mut |_| {}))
        .is_err());
    assert!(bemrom::Case::of_purpose(&Config::default(), bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, f64::NAN, &mut |_| {}))
        .is_err());
}

#[test]
fn wing_body_configuration_round_trips_and_counts_its_body_panels() {
    let text = r#"{"body_diameter_ratio": 0.4, "fuselage": {"length": 8, "wing_position": 3}}"#;
    let c = Config::from_json(text).unwrap();
    assert_eq!(c.fuselage.length, 8.0);
    assert_eq!(c.fuselage.nose_length, 1.0, "absent fields take the defaults");
    assert_eq!(Config::from_json(&c.to_json()).unwrap(), c);
    // A typo inside the fuselage is refused like any other.
    let e = Config::from_json(r#"{"fuselage": {"lenght": 8}}"#).unwrap_err();
    assert!(e.to_string().contains("lenght"), "{e}");
    // The body's panels count towards the memory limit: a mesh that fits as a wing
    // alone may not fit with the fuselage.
    // (135 × 20: 5535 wing panels, an estimated 1.0 GiB alone and 1.6 GiB with the body's
    // 1440 more, against the 1.5 GiB limit.)
    let alone = Config { mesh: MeshSpec::Custom { chordwise: 135, spanwise: 20 }, ..Config::default() };
    alone.validate().unwrap();
    let body = Config { body_diameter_ratio: 0.4, ..alone.clone() };
    assert!(body.body_panels() > alone.body_panels());
    let e = body.validate().unwrap_err();
    assert!(matches!(e, Error::TooCostly { .. }), "{e}");
}

/// The field a JSON text's first error names.
fn json_field(text: &str) -> Option<&'static str> {
    Config::from_json(text).err().and_then(|e| e.parameter().and_then(bemrom::config::field_name))
}

#[test]
fn json_input_is_strict_at_every_level() {
    // An unknown key inside a custom mesh names the mesh and the key.
    let e = Config::from_json(r#"{"mesh": {"chordwise": 16, "spanwise": 10, "wake_rows": 80}}"#).unwrap_err();
    assert_eq!(e.parameter(), Some("mesh"));
    assert!(e.to_string().contains("wake_rows") && e.to_string().contains("chordwise, spanwise"), "{e}");
    assert_eq!(json_field(r#"{"mesh": {"chordwise": 16}}"#), Some("mesh.spanwise"));
    assert_eq!(json_field(r#"{"mesh": "custom"}"#), Some("mesh"));
    assert_eq!(json_field(r#"{"mesh": [16, 10]}"#), Some("mesh"));
    assert_eq!(json_field(r#"{"fuselage": {"lenght": 8}}"#), Some("fuselage"));
    // The configuration is an object: an array is not σ, a.
    for text in ["[0.9, 0.3]", "0.9", "\"sigma\"", "null"] {
        let e = Config::from_json(text).unwrap_err();
        assert!(e.to_string().contains("must be a JSON object"), "{text}: {e}");
    }
    // Arrays, strings and null where numbers are expected, by name.
    assert_eq!(json_field(r#"{"speeds": [1, 5, 10]}"#), Some("speeds"));
    assert_eq!(json_field(r#"{"sigma": [0.4]}"#), Some("sigma"));
    assert_eq!(json_field(r#"{"sigma": "0.4"}"#), Some("sigma"));
    assert_eq!(json_field(r#"{"speeds": {"min": 0.1, "max": 5}}"#), Some("speeds.count"));
    assert_eq!(json_field(r#"{"wake_rows": 16.5}"#), Some("wake_rows"));
    assert_eq!(json_field(r#"{"wake_rows": -1}"#), Some("wake_rows"));
    assert_eq!(json_field(r#"{"wake_model": "cubic"}"#), Some("wake_model"));
    // NaN and ±Infinity arrive as null (JSON.stringify, serde): named, and said so.
    let e = Config::from_json(r#"{"sigma": null}"#).unwrap_err();
    assert_eq!(e.parameter(), Some("sigma"));
    assert!(e.to_string().contains("NaN") && !e.to_string().contains("line 1"), "{e}");
    // Every error at once.
    let all = Config::from_json_all(r#"{"sigma": null, "mesh": {"chordwise": 4, "x": 1}, "speeds": [1]}"#).unwrap_err();
    let names: Vec<_> = all.iter().map(|e| e.parameter()).collect();
    assert!(names.contains(&Some("sigma")) && names.contains(&Some("mesh")) && names.contains(&Some("speeds")));
    // A syntax error is one error, with its place.
    assert!(Config::from_json(r#"{"sigma": }"#).unwrap_err().to_string().contains("line 1"));
    // What the strict reader accepts still reads: every form the configuration writes.
    let custom = Config { mesh: MeshSpec::Custom { chordwise: 12, spanwise: 7 }, ..Config::default() };
    assert_eq!(Config::from_json(&custom.to_json()).unwrap(), custom);
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let c = Config::from_json("\u{feff}{\"sigma\": 0.5}").unwrap();
    assert_eq!(c.sigma, 0.5);
}

#[test]
fn unused_fields_are_validated_so_the_file_reads_back() {
    // `bemrom config --fuselage-length nan` wrote a file `--config` could not read.
    let mut c = Config::default();
    bemrom::schema::set(&mut c, "fuselage.length", "nan").unwrap();
    assert_eq!(c.validate().unwrap_err().parameter(), Some("fuselage.length"));
    // …and what a NaN writes is refused by name when read.
    assert_eq!(Config::from_json(&c.to_json()).unwrap_err().parameter(), Some("fuselage.length"));
}

#[test]
fn files_are_read_with_a_cap() {
    use bemrom::config::{read_file, FILE_LIMIT};
    let start = std::time::Instant::now();
    let e = read_file("/dev/zero").unwrap_err();
    assert!(start.elapsed().as_secs_f64() < 5.0);
    assert!(
        matches!(e, Error::Io { .. }) && e.to_string().contains("/dev/zero") && e.to_string().contains("MiB"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("bemrom-cap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.json");
    std::fs::write(&big, vec![b' '; FILE_LIMIT as usize + 1]).unwrap();
    assert!(read_file(big.to_str().unwrap()).is_err());
    let bom = dir.join("bom.json");
    std::fs::write(&bom, "\u{feff}{\"aspect_ratio\": 3}").unwrap();
    assert_eq!(Config::from_json(&read_file(bom.to_str().unwrap()).unwrap()).unwrap().aspect_ratio, 3.0);
    let binary = dir.join("binary.json");
    std::fs::write(&binary, [b'{', 0xff, b'}']).unwrap();
    assert!(read_file(binary.to_str().unwrap()).unwrap_err().to_string().contains("UTF-8"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn numbers_in_messages_are_short() {
    use bemrom::error::short;
    assert_eq!(short(0.1), "0.1");
    assert_eq!(short(-2000.0), "-2000");
    assert_eq!(short(1e308), "1e308");
    assert_eq!(short(1e-308), "1e-308");
    assert_eq!(short(f64::MAX), "1.797693e308");
    assert_eq!(short(f64::NAN), "NaN");
    let mut c = Config::default();
    bemrom::schema::set(&mut c, "sigma", &format!("1{}", "0".repeat(308))).unwrap();
    let msg = c.validate().unwrap_err().to_string();
    assert!(msg.len() < 100 && msg.contains("got 1e308,"), "{msg}");
    // A 309-digit count is cut, not echoed.
    let mut c = Config::default();
    let e = bemrom::schema::set(&mut c, "wake_rows", &"9".repeat(309)).unwrap_err();
    assert!(e.parameter() == Some("wake_rows") && e.to_string().len() < 150, "{e}");
}

#[test]
fn extreme_values_name_the_users_field_not_the_beams() {
    let d = Config::default;
    // Inside every range, an inertia m r_α² that underflows to 0: the beam's own check
    // (`beam.inertia`) is reported as r_alpha's.
    let c = Config { r_alpha: 1e-161, x_alpha: 0.0, mass_ratio: 0.001, ..d() };
    let e = c.validate().unwrap_err();
    assert_eq!(e.parameter(), Some("r_alpha"), "{e}");
    assert!(!e.to_string().contains("beam."), "{e}");
    // σ and μ̃ at 1e-308 (EI and m I_α − S_α² underflow: `beam.ei`, `beam.unbalance`)
    // are outside the ranges, whose messages are short.
    for (key, text) in [("sigma", "1e-308"), ("mass_ratio", "1e-308"), ("wake_first_row", "1e-300")] {
        let mut c = d();
        bemrom::schema::set(&mut c, key, text).unwrap();
        let e = c.validate().unwrap_err();
        assert_eq!(e.parameter(), Some(key));
        assert!(e.to_string().len() < 100 && e.to_string().contains(text), "{e}");
    }
}

#[test]
fn the_wake_fields_are_checked_where_the_wake_works() {
    use bemrom::config::schema::modes_errors;
    let d = Config::default;
    let modes = |c: Config| -> Vec<Option<&'static str>> {
        assert!(c.validate_all().is_empty(), "{:?}", c.validate_all());
        modes_errors(&c).iter().map(|e| e.parameter().and_then(bemrom::config::field_name)).collect()
    };
    // One wake row has no aerodynamic mode: wake_rows is to blame, alone. (A steady
    // analysis takes it: validation passes.)
    assert_eq!(modes(Config { wake_rows: 1, ..d() }), [Some("wake_rows")]);
    // More modes than the wake has: aero_modes, with the maximum.
    let c = Config { wake_rows: 3, mesh: MeshSpec::Custom { chordwise: 4, spanwise: 2 }, ..d() };
    let e = modes_errors(&c);
    assert_eq!(e[0].parameter(), Some("aero_modes"));
    assert!(e[0].to_string().contains("at most 4"), "{}", e[0]);
    // The wake's eigenproblem fails below ~1e-8 chords and beyond ~500 semispans.
    assert_eq!(modes(Config { wake_length: 1e-9, ..d() }), [Some("wake_length")]);
    assert_eq!(modes(Config { wake_length: 2000.0, ..d() }), [Some("wake_length")]);
    assert_eq!(modes(Config { wake_length: 100.0, aspect_ratio: 0.1, ..d() }), [Some("wake_length")]);
    assert!(modes(Config { wake_length: 10.0, aspect_ratio: 0.1, ..d() }).is_empty());
    assert!(modes(d()).is_empty());
    // The pipeline checks them before any work.
    let e = bemrom::Case::of(&Config { wake_rows: 1, ..d() })
        .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("wake_rows"), "{e}");
    // A first row lost in round-off: the wake's eigenvalues did not converge.
    assert_eq!(field_of(Config { wake_first_row: 1e-300, ..d() }), Some("wake_first_row"));
}

#[test]
fn a_value_json_cannot_hold_is_named_by_its_field() {
    // What a JavaScript caller passes that JSON would lose (the binding finds it): the
    // field with its range, the configuration itself as a parse error, an unknown key
    // left to the JSON's check.
    let e = bemrom::config::unrepresentable("speeds.max", "Infinity").unwrap();
    assert_eq!(e.parameter(), Some("speeds.max"));
    assert!(e.to_string().contains("Infinity") && e.to_string().contains("a finite number in"), "{e}");
    let e = bemrom::config::unrepresentable("wake_rows", "a BigInt").unwrap();
    assert!(e.to_string().contains("a Number: an integer in"), "{e}");
    let e = bemrom::config::unrepresentable("fuselage", "a Map").unwrap();
    assert!(e.to_string().contains("Object.fromEntries"), "{e}");
    assert!(matches!(bemrom::config::unrepresentable("", "a Set"), Some(Error::Parse { .. })));
    assert_eq!(bemrom::config::unrepresentable("aspect_ration", "NaN"), None);
}
