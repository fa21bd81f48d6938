//! The parameter table and every form derived from it agree field by field: the
//! README's table, the TypeScript types of the JS API (pkg/bemrom.d.ts), the CLI's flags
//! and `--set`, and the validation that reports every bad field at once. (The page's
//! form is built from `configSchema()` at load; tests/e2e/page.test.mjs checks it.)

use std::process::Command;

use bemrom::config::schema::{self, Access, Needs, CASES, PARAMS};
use bemrom::{Config, Error};

fn root(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).expect(path)
}

fn between<'a>(text: &'a str, begin: &str, end: &str) -> &'a str {
    let a = text.find(begin).unwrap_or_else(|| panic!("no {begin}")) + begin.len();
    let b = text[a..].find(end).unwrap_or_else(|| panic!("no {end}")) + a;
    text[a..b].trim()
}

#[test]
fn readme_table_is_the_schema() {
    let readme = root("README.md");
    let table = between(&readme, "<!-- parameters:begin -->", "<!-- parameters:end -->");
    assert_eq!(table, schema::markdown_table().trim(), "run bash scripts/update-readme.sh");
    // One row a parameter, in the table's order.
    let keys: Vec<&str> = table.lines().skip(2).map(|l| l.split('`').nth(1).unwrap()).collect();
    let tables: Vec<_> = bemrom::config::tables::TABLES.iter().map(|t| t.entry()).collect();
    let columns = tables.iter().flat_map(|t| t.columns.iter().map(|c| c.key));
    let expected: Vec<&str> = schema::GROUPS
        .iter()
        .flat_map(|g| PARAMS.iter().filter(move |p| p.group == *g).map(|p| p.key))
        .chain(columns)
        .collect();
    assert_eq!(keys, expected);
}

/// The fields of a TypeScript object type `{ a?: number; b?: "x" | "y"; c?: { … } }`,
/// flattened to dotted keys with their type text.
fn ts_fields(body: &str, prefix: &str, out: &mut Vec<(String, String)>) {
    let mut rest = body;
    while let Some(colon) = rest.find(':') {
        let name = rest[..colon].trim().trim_end_matches('?').rsplit(['{', ';', '\n', ' ']).next().unwrap().to_string();
        let after = rest[colon + 1..].trim_start();
        let key = if prefix.is_empty() { name.clone() } else { format!("{prefix}.{name}") };
        if let Some(inner) = after.strip_prefix('{') {
            let close = inner.find('}').unwrap();
            ts_fields(&inner[..close], &key, out);
            rest = &inner[close + 1..];
        } else {
            let end = after.find(';').unwrap_or(after.len());
            out.push((key, after[..end].trim().to_string()));
            rest = &after[end.min(after.len())..];
        }
        rest = rest.trim_start_matches(';');
    }
}

#[test]
fn typescript_config_type_is_the_schema() {
    let dts = root("pkg/bemrom.d.ts");
    let body = between(&dts, "export interface BemromConfig {", "\n}");
    let body: String = body.lines().filter(|l| !l.trim_start().starts_with("/**")).collect::<Vec<_>>().join("\n");
    let mut fields = Vec::new();
    ts_fields(&body, "", &mut fields);
    // `mesh` is `BemromMesh` (a preset name or {chordwise, spanwise}).
    let mesh = between(&dts, "export type BemromMesh =", ";");
    fields.retain(|(k, _)| k != "mesh");
    fields.push(("mesh".into(), mesh.to_string()));
    fields.push(("mesh.chordwise".into(), "number".into()));
    fields.push(("mesh.spanwise".into(), "number".into()));
    // The tables are arrays of their row types.
    let types = [
        ("beam_table", "BemromBeamStation[]"),
        ("point_masses", "BemromPointMass[]"),
        ("modal_damping", "BemromModeDamping[]"),
    ];
    let keys: Vec<&str> = bemrom::config::tables::TABLES.iter().map(|t| t.key()).collect();
    assert_eq!(keys, types.map(|t| t.0), "a row type for every table");
    for (key, ty) in types {
        let found = fields.iter().position(|(k, _)| k == key).unwrap_or_else(|| panic!("{key} in BemromConfig"));
        assert_eq!(fields.remove(found).1, ty, "{key}");
    }
    let mut keys: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
    let mut expected: Vec<&str> = PARAMS.iter().map(|p| p.key).collect();
    keys.sort();
    expected.sort();
    assert_eq!(keys, expected, "BemromConfig in src/wasm/bemrom.d.ts");
    for p in PARAMS.iter() {
        let ty = &fields.iter().find(|(k, _)| k == p.key).unwrap().1;
        match p.access {
            Access::Number { .. } | Access::Integer { .. } => assert_eq!(ty, "number", "{}", p.key),
            Access::Choice { choices, .. } => {
                for c in choices.iter().filter(|c| c.value != "custom") {
                    assert!(ty.contains(&format!("\"{}\"", c.value)), "{}: {ty} lacks {}", p.key, c.value);
                }
                assert_eq!(ty.matches('"').count() / 2, choices.iter().filter(|c| c.value != "custom").count(), "{ty}");
            }
        }
    }
}

#[test]
fn typescript_row_types_are_the_tables_columns() {
    // The hand-written row interfaces (src/wasm/bemrom.d.ts, which pkg/ copies) list every
    // column of their table, optional exactly where the column has a default.
    let dts = root("src/wasm/bemrom.d.ts");
    let row = |name: &str| -> Vec<(String, String)> {
        let body = between(&dts, &format!("export interface {name} {{"), "}");
        let body: String = body.lines().filter(|l| !l.trim_start().starts_with("/**")).collect::<Vec<_>>().join(" ");
        body.split(';')
            .filter(|f| !f.trim().is_empty())
            .map(|f| {
                let (name, ty) = f.split_once(':').expect("name: type");
                (name.trim().to_string(), ty.trim().to_string())
            })
            .collect()
    };
    let expect = |entry: bemrom::config::table::TableEntry| -> Vec<(String, String)> {
        entry
            .columns
            .iter()
            .map(|c| (format!("{}{}", c.name, if c.default.is_some() { "?" } else { "" }), "number".into()))
            .collect()
    };
    let beam = bemrom::config::tables::TABLES.iter().find(|t| t.key() == "beam_table").unwrap().entry();
    assert_eq!(row("BemromBeamStation"), expect(beam), "BemromBeamStation");
    assert_eq!(
        row("BemromSiBeamStation"),
        expect(bemrom::structure::dimensional::SI_BEAM_TABLE.entry()),
        "BemromSiBeamStation"
    );
}

fn bemrom(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_bemrom")).args(args).output().expect("bemrom runs")
}

#[test]
fn every_parameter_has_a_cli_flag() {
    let help = String::from_utf8(bemrom(&["flutter", "--help"]).stdout).unwrap();
    for p in PARAMS.iter() {
        assert!(help.contains(&format!("--{} ", p.flag())), "--{} missing from flutter --help", p.flag());
        if let Some(alias) = p.alias {
            assert!(help.contains(alias), "alias --{alias} of {}", p.key);
        }
    }
    // A flag sets its field like --set does.
    let out = bemrom(&["config", "--beam-elements", "20", "--fuselage-length", "8", "--wake-model", "constant"]);
    let cfg = Config::from_json(&String::from_utf8(out.stdout).unwrap()).unwrap();
    assert_eq!((cfg.beam_elements, cfg.fuselage.length), (20, 8.0));
    assert_eq!(cfg.wake_model, bemrom::config::WakeModel::Constant);
    // A choice outside the table is refused by the parser, naming the allowed values.
    let bad = bemrom(&["config", "--wake-model", "cubic"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8(bad.stderr).unwrap().contains("linear"));
}

#[test]
fn set_takes_any_field_with_dotted_keys() {
    let out = bemrom(&["flutter", "--set", "beam_elements=20", "--set", "fuselage.length=8", "--format", "json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: bemrom::report::Report = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((report.config.beam_elements, report.config.fuselage.length), (20, 8.0));
    assert!(report.flutter.is_some());
    let cfg = Config::default();
    let mut set = cfg.clone();
    schema::set_pair(&mut set, "mesh.chordwise=24").unwrap();
    assert_eq!(set.panels(), (24, 10));
}

#[test]
fn three_bad_fields_give_three_errors() {
    let cfg = Config { sigma: -1.0, aspect_ratio: 0.0, wake_rows: 0, ..Config::default() };
    let errors = cfg.validate_all();
    let names: Vec<_> = errors.iter().map(|e| e.parameter()).collect();
    assert_eq!(names, [Some("sigma"), Some("aspect_ratio"), Some("wake_rows")]);
    // The first is validate's.
    assert_eq!(cfg.validate().unwrap_err().parameter(), Some("sigma"));
    // The CLI prints all three and exits with 2.
    let out = bemrom(&["config", "--sigma", "-1", "--set", "aspect_ratio=0", "--wake-rows", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("error: invalid `")).collect();
    assert_eq!(lines.len(), 3, "{stderr}");
    for (line, key) in lines.iter().zip(["sigma", "aspect_ratio", "wake_rows"]) {
        assert!(line.contains(&format!("`{key}`")), "{line}");
    }
}

#[test]
fn rules_are_checked_only_where_the_ranges_pass() {
    // r_alpha out of its range is one error, not also its rule's.
    let cfg = Config { r_alpha: -0.05, ..Config::default() };
    assert_eq!(cfg.validate_all().len(), 1);
    // The rule alone.
    let cfg = Config { r_alpha: 0.05, ..Config::default() };
    let e = cfg.validate_all();
    assert!(matches!(&e[..], [Error::InvalidParameter { name: "r_alpha", .. }]), "{e:?}");
    // Unused fields (the fuselage's without a body) are checked against their ranges'
    // fixed ends, so that the configuration reads back; not against the ends that
    // depend on other fields, nor their rules.
    let fuselage = |f: bemrom::config::Fuselage| Config { fuselage: f, ..Config::default() };
    let cfg = fuselage(bemrom::config::Fuselage { length: -1.0, ..Default::default() });
    assert_eq!(cfg.validate().unwrap_err().parameter(), Some("fuselage.length"));
    let nan = fuselage(bemrom::config::Fuselage { nose_length: f64::NAN, ..Default::default() });
    assert_eq!(nan.validate().unwrap_err().parameter(), Some("fuselage.nose_length"));
    let cfg = fuselage(bemrom::config::Fuselage { nose_length: 7.0, ..Default::default() });
    assert!(cfg.validate_all().is_empty(), "{:?}", cfg.validate_all());
    let with_body = Config { body_diameter_ratio: 0.4, ..cfg };
    assert!(with_body.validate_all().iter().any(|e| e.parameter() == Some("fuselage.nose_length")));
}

#[test]
fn the_papers_cases_are_valid_configurations() {
    let names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    assert_eq!(names, ["A", "B", "C", "C′"]);
    for case in CASES {
        let cfg = case.config().unwrap();
        cfg.validate().unwrap_or_else(|e| panic!("case {}: {e}", case.name));
    }
    assert_eq!(CASES[0].config().unwrap().body_diameter_ratio, 0.4);
}

#[test]
fn printed_ranges_are_the_checked_ones() {
    // At each constant end of every range, and just beyond it, validation accepts or
    // names the field as the printed interval says (dependent ends at the defaults).
    let mut checked = 0;
    for p in PARAMS.iter() {
        let Some(range) = p.range() else { continue };
        let mut base =
            Config { body_diameter_ratio: if p.needs == Needs::Body { 0.4 } else { 0.0 }, ..Config::default() };
        if p.needs == Needs::Flap {
            base.flap.chord_fraction = 0.2;
        }
        for (end, open, outward) in [(range.lo, range.open_lo, -1.0), (range.hi, range.open_hi, 1.0)] {
            let v = end.at(&base);
            let integer = matches!(p.access, Access::Integer { .. });
            let step = if integer { 1.0 } else { 1e-6 * v.abs().max(1.0) };
            for (x, ok) in [(v, !open), (v + outward * step, false), (v - outward * step, true)] {
                if x < 0.0 && integer {
                    continue;
                }
                let text = if integer { format!("{}", x as i64) } else { format!("{x}") };
                let mut cfg = base.clone();
                schema::set(&mut cfg, p.key, &text).unwrap();
                let refused = cfg.field_errors().iter().any(|e| e.parameter() == Some(p.key));
                // Inside the range a rule may still refuse (e.g. r_alpha > |x_alpha|).
                if p.rule.is_none() || !ok {
                    assert_eq!(refused, !ok, "{} = {text}: printed {}", p.key, p.valid());
                }
                checked += 1;
            }
        }
    }
    assert!(checked >= 100, "{checked}");
}

/// The parameter names of a signature's text `a, b: T, c: (x: U) => V`: each name before
/// its type, the commas inside brackets skipped (the `>` of `=>` closes none).
fn parameter_names(list: &str) -> Vec<String> {
    let (mut names, mut depth, mut item) = (Vec::new(), 0i32, String::new());
    for c in list.chars().chain([',']) {
        match c {
            '(' | '{' | '[' | '<' => depth += 1,
            '>' if item.ends_with('=') => {}
            ')' | '}' | ']' | '>' => depth -= 1,
            ',' if depth == 0 => {
                let name = item.split(':').next().unwrap_or("").trim().trim_end_matches('?').to_string();
                names.extend(Some(name).filter(|n| !n.is_empty()));
                item.clear();
                continue;
            }
            _ => {}
        }
        item.push(c);
    }
    names
}

/// `name(parameters)` of each line of `text` that is `prefix` then a declaration
/// (`[static |get ]name(…`; the parameter list up to its closing bracket).
fn signatures(text: &str, prefix: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    for line in text.lines().filter_map(|l| l.strip_prefix(prefix)) {
        let Some((name, rest)) = line.split_once('(') else { continue };
        let bare = name.trim_start_matches("static ").trim_start_matches("get ");
        if bare.is_empty() || !bare.chars().all(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let (mut depth, mut end) = (1, rest.len());
        for (i, c) in rest.char_indices() {
            depth += match c {
                '(' => 1,
                ')' => -1,
                _ => 0,
            };
            if depth == 0 {
                end = i;
                break;
            }
        }
        out.push((name.trim().to_string(), parameter_names(&rest[..end])));
    }
    out.sort();
    out
}

#[test]
fn typescript_declares_every_export_with_its_parameters() {
    // The exports' declarations are written by hand in src/wasm/bemrom.d.ts (the
    // binding skips wasm-bindgen's): every function and Model method of the built
    // pkg/bemrom.js is declared there, with its parameters in order.
    let (js, dts) = (root("pkg/bemrom.js"), root("pkg/bemrom.d.ts"));
    let mut dts_functions = signatures(&dts, "export function ");
    dts_functions.retain(|(name, _)| !["initSync", "__wbg_init"].contains(&name.as_str()));
    assert_eq!(signatures(&js, "export function "), dts_functions);
    assert!(dts_functions.iter().any(|(name, args)| name == "studyResult" && args == &["plan", "points"]));
    let class = |text: &str, end: &str| between(text, "export class Model {", end).to_string();
    let (js_class, dts_class) = (class(&js, "\n}"), class(&dts, "\n}"));
    let mut js_methods = signatures(&js_class, "    ");
    js_methods
        .retain(|(name, _)| !["static __wrap", "__destroy_into_raw", "free", "get config"].contains(&name.as_str()));
    let mut dts_methods = signatures(&dts_class, "    ");
    dts_methods.retain(|(name, _)| !["private constructor", "free", "[Symbol.dispose]"].contains(&name.as_str()));
    assert_eq!(js_methods, dts_methods);
    assert_eq!(dts_methods.len(), 10, "{dts_methods:?}");
    assert!(js_class.contains("get config()") && dts_class.contains("readonly config: BemromConfig;"));
}
