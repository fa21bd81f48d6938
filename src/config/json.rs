//! Reading a configuration from JSON strictly, with errors that name the field.
//!
//! serde alone would accept `[0.9, 0.3]` as σ = 0.9, a = 0.3 (a struct reads from a
//! sequence), and say "invalid type: null, expected f64 at line 1 column 13" for a NaN
//! that `JSON.stringify` wrote as `null`. So the text is first parsed into a JSON value
//! and walked against the parameter table ([`schema::PARAMS`]): the configuration must
//! be an object, every key must be a field of the table (dotted keys are nested
//! objects: `fuselage`, `mesh`, `speeds`), a number field a number, a count a
//! non-negative integer, a choice one of its names. Only then does serde build the
//! [`Config`]. Ranges are checked later, by [`Config::validate_all`].
//!
//! Files are read through [`read_file`], capped at [`FILE_LIMIT`] bytes; a UTF-8 byte
//! order mark at the start of the text is skipped.

use std::io::Read;

use serde_json::{Map, Value};

use super::schema::{self, Access, Param, PARAMS};
use super::Config;
use crate::error::{quoted, short, Error, Result};

/// The largest configuration (or `--structure`) file read, in bytes: a configuration
/// is under 2 kB, so 1 MiB is generous and stops `/dev/zero` at once.
pub const FILE_LIMIT: u64 = 1 << 20;

/// The nested objects whose fields must all be given (serde has no defaults for them):
/// `speeds` and the custom `mesh`. `fuselage`'s absent fields take their defaults.
const COMPLETE: [&str; 2] = ["speeds", "mesh"];

/// Reads a text file of at most [`FILE_LIMIT`] bytes; the error names the file.
pub fn read_file(path: &str) -> Result<String> {
    let io = |e: std::io::Error| Error::Io { message: format!("{path}: {e}") };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(FILE_LIMIT + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > FILE_LIMIT {
        return Err(Error::Io {
            message: format!(
                "{path}: larger than {} MiB; a configuration or structure file is a few kB of JSON",
                FILE_LIMIT >> 20
            ),
        });
    }
    String::from_utf8(bytes).map_err(|e| Error::Io {
        message: format!("{path}: not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to()),
    })
}

/// The text without a leading UTF-8 byte order mark (some Windows editors write one).
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The configuration of a JSON text, or every error found in it.
pub fn parse(text: &str) -> std::result::Result<Config, Vec<Error>> {
    let value: Value =
        serde_json::from_str(strip_bom(text)).map_err(|e| vec![Error::Parse { message: e.to_string() }])?;
    let Value::Object(map) = &value else {
        return Err(vec![Error::Parse {
            message: format!(
                "the configuration must be a JSON object such as {{\"aspect_ratio\": 2}}, not {}",
                describe(&value)
            ),
        }]);
    };
    let mut errors = Vec::new();
    walk(map, "", &mut errors);
    if !errors.is_empty() {
        return Err(errors);
    }
    serde_json::from_value(value).map_err(|e| vec![Error::Parse { message: e.to_string() }])
}

/// The static name of a configuration key or of a nested object's (`fuselage`,
/// `speeds`, `mesh`), for an error; `None` for a key that is neither.
pub fn field_name(key: &str) -> Option<&'static str> {
    PARAMS.iter().find_map(|p| {
        if p.key == key {
            Some(p.key)
        } else {
            p.key.strip_prefix(key).filter(|rest| rest.starts_with('.')).map(|_| &p.key[..key.len()])
        }
    })
}

/// The error of a value that JSON cannot hold (`got`: "NaN", "Infinity", "-Infinity", "a
/// Map", "a Set" or "a BigInt", what a JavaScript caller passed) at the dotted `key` of a
/// configuration ("" the configuration itself), named by its field with what is valid;
/// `None` for a key the table does not know (the text's check names that one).
pub fn unrepresentable(key: &str, got: &str) -> Option<Error> {
    let expected = match (got, schema::param(key)) {
        ("a Map" | "a Set", _) => "a plain object (for a Map: Object.fromEntries(map))".to_string(),
        (_, Some(p)) => {
            let number = if p.kind() == "integer" { "an integer" } else { "a finite number" };
            format!("{}{number} in {}", if got == "a BigInt" { "a Number: " } else { "" }, p.valid())
        }
        _ => "an object".to_string(),
    };
    match field_name(key) {
        Some(name) => Some(Error::invalid(name, got, expected)),
        None if key.is_empty() => {
            Some(Error::Parse { message: format!("the configuration is {got}; expected {expected}") })
        }
        None => None,
    }
}

/// The keys directly inside the object `prefix` ("" for the top level).
fn members(prefix: &str) -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for p in PARAMS.iter() {
        let rest =
            if prefix.is_empty() { Some(p.key) } else { p.key.strip_prefix(prefix).and_then(|r| r.strip_prefix('.')) };
        if let Some(rest) = rest {
            let first = rest.split('.').next().unwrap_or(rest);
            if !out.contains(&first) {
                out.push(first);
            }
        }
    }
    out
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// A JSON value as an error shows it: numbers short, strings quoted and cut, the rest
/// by kind.
fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        // As written (`16.0` stays a float), unless that is long.
        Value::Number(n) => match (n.to_string(), n.as_f64()) {
            (text, Some(f)) if text.len() > 20 => short(f),
            (text, _) => text,
        },
        Value::String(s) => quoted(s),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
    }
}

/// `null` in a configuration is almost always a NaN or ±Infinity that JSON could not
/// write (`JSON.stringify` and serde both write them as null).
fn got(v: &Value) -> String {
    match v {
        Value::Null => "null (JSON writes NaN and ±Infinity as null)".into(),
        v => describe(v),
    }
}

/// Edit distance, for "did you mean".
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(row[j + 1] + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// "the keys are a, b, c" with the nearest one suggested when it is close.
pub fn keys_hint(key: &str, allowed: &[&str]) -> String {
    let list = allowed.join(", ");
    match allowed.iter().min_by_key(|k| distance(key, k)) {
        Some(best) if distance(key, best) <= 2.max(key.len() / 3) => format!("{list} (did you mean `{best}`?)"),
        _ => list,
    }
}

fn walk(map: &Map<String, Value>, prefix: &str, errors: &mut Vec<Error>) {
    let mut allowed = members(prefix);
    if prefix.is_empty() {
        allowed.extend(super::tables::TABLES.iter().map(|t| t.key()));
    }
    for (k, v) in map {
        let key = join(prefix, k);
        if let Some(t) = super::tables::TABLES.iter().find(|t| t.key() == key) {
            errors.extend(t.check_json(v));
            continue;
        }
        if !allowed.contains(&k.as_str()) {
            let hint = keys_hint(k, &allowed);
            errors.push(match field_name(prefix) {
                Some(object) => {
                    Error::invalid(object, format!("the unknown key {}", quoted(k)), format!("only the keys {hint}"))
                }
                None => Error::UnknownKey { key: k.clone(), hint },
            });
            continue;
        }
        let param = schema::param(&key);
        let nested = PARAMS.iter().any(|p| p.key.starts_with(&key) && p.key[key.len()..].starts_with('.'));
        match (v, param, nested) {
            (Value::Object(inner), _, true) => {
                walk(inner, &key, errors);
                if COMPLETE.contains(&key.as_str()) {
                    for m in members(&key) {
                        if !inner.contains_key(m) {
                            let name = field_name(&join(&key, m)).expect("a member of the table");
                            let all = members(&key).join(", ");
                            errors.push(Error::invalid(
                                name,
                                "nothing",
                                format!("a value: `{key}` needs all of {all}"),
                            ));
                        }
                    }
                }
            }
            (v, Some(p), _) => errors.extend(leaf(p, v)),
            (v, None, _) => {
                let name = field_name(&key).expect("a member of the table");
                errors.push(Error::invalid(
                    name,
                    got(v),
                    format!("an object with the keys {}", members(&key).join(", ")),
                ));
            }
        }
    }
}

/// The error of one field's JSON value, if its type is wrong.
fn leaf(p: &'static Param, v: &Value) -> Option<Error> {
    match p.access {
        Access::Number { .. } => match v {
            Value::Number(_) => None,
            v => Some(Error::invalid(p.key, got(v), format!("a finite number in {}", p.valid()))),
        },
        Access::Integer { .. } => {
            let fits = v.as_u64().is_some_and(|n| usize::try_from(n).is_ok());
            (!fits).then(|| Error::invalid(p.key, got(v), format!("an integer in {}", p.valid())))
        }
        Access::Choice { choices, .. } => {
            // In JSON a custom mesh is the object of its counts, not the name "custom".
            let names: Vec<&str> =
                choices.iter().map(|c| c.value).filter(|c| !(p.key == "mesh" && *c == "custom")).collect();
            let ok = v.as_str().is_some_and(|s| names.contains(&s));
            (!ok).then(|| {
                let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
                let also = if p.key == "mesh" { " or {\"chordwise\": n, \"spanwise\": n}" } else { "" };
                Error::invalid(p.key, got(v), format!("one of {}{also}", quoted.join(", ")))
            })
        }
    }
}
