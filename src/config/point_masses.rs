//! Concentrated masses on the beam (stores, tip tanks, a wind-tunnel model's tip rod): a
//! table of rows, each a mass at a spanwise station with its c.g. offset and its own
//! pitch inertia (docs/method.md §3.1), in Table 1 units.
//!
//! One fact in one place: [`COLUMNS`] names each column's key, symbol, meaning, unit and
//! range; the JSON reader, `--set`, the checks, the parameter listing and the errors
//! come from it. A configuration holds the rows as `point_masses`, a JSON array of
//! objects (`[{"station": 1, "mass": 0.4, "offset": -1}]`); `--set` takes the whole
//! array as JSON, or one cell as `point_masses.N.column` (N from 0; N equal to the row
//! count appends a row). Errors name the column (`point_masses.mass`) and give the row.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::error::{quoted, short, Error, Result};

/// The most rows.
pub const MAX_ROWS: usize = 50;

/// A mass at a station of the beam.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMass {
    /// η, the station as a fraction of the exposed semispan (0 root, 1 tip).
    pub station: f64,
    /// M in m·b (m the root's mass per length).
    pub mass: f64,
    /// x_p, the c.g. aft of the elastic axis, b (normal to the axis, in the wing plane).
    #[serde(default)]
    pub offset: f64,
    /// I_p, the pitch inertia about its own c.g., m·b³.
    #[serde(default)]
    pub inertia: f64,
}

/// One column of the table.
pub struct Column {
    /// The JSON key of a row.
    pub name: &'static str,
    /// The key errors name: `point_masses.` and the column.
    pub key: &'static str,
    /// Its symbol.
    pub symbol: &'static str,
    /// What it means.
    pub meaning: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The valid range [lo, hi], open at lo where `open_lo`.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// Whether lo is excluded.
    pub open_lo: bool,
    /// Whether the row must give it.
    pub required: bool,
    /// Reads it.
    pub get: fn(&PointMass) -> f64,
    /// Writes it.
    pub set: fn(&mut PointMass, f64),
}

/// The columns.
pub const COLUMNS: [Column; 4] = [
    Column {
        name: "station",
        key: "point_masses.station",
        symbol: "η_p",
        meaning: "station of a point mass, as a fraction of the exposed semispan",
        unit: "–",
        lo: 0.0,
        hi: 1.0,
        open_lo: false,
        required: true,
        get: |p| p.station,
        set: |p, v| p.station = v,
    },
    Column {
        name: "mass",
        key: "point_masses.mass",
        symbol: "M_p",
        meaning: "a point mass, in the root's mass per length times b",
        unit: "m·b",
        lo: 0.0,
        hi: 1000.0,
        open_lo: true,
        required: true,
        get: |p| p.mass,
        set: |p, v| p.mass = v,
    },
    Column {
        name: "offset",
        key: "point_masses.offset",
        symbol: "x_p",
        meaning: "a point mass's c.g. aft of the elastic axis",
        unit: "b",
        lo: -10.0,
        hi: 10.0,
        open_lo: false,
        required: false,
        get: |p| p.offset,
        set: |p, v| p.offset = v,
    },
    Column {
        name: "inertia",
        key: "point_masses.inertia",
        symbol: "I_p",
        meaning: "a point mass's pitch inertia about its own c.g.",
        unit: "m·b³",
        lo: 0.0,
        hi: 1000.0,
        open_lo: false,
        required: false,
        get: |p| p.inertia,
        set: |p, v| p.inertia = v,
    },
];

impl Column {
    /// The range as text: `[0, 1]`, `(0, 1000]`.
    pub fn valid(&self) -> String {
        format!("{}{}, {}]", if self.open_lo { "(" } else { "[" }, self.lo, self.hi)
    }

    fn contains(&self, v: f64) -> bool {
        v.is_finite() && (if self.open_lo { v > self.lo } else { v >= self.lo }) && v <= self.hi
    }
}

fn column(name: &str) -> Option<&'static Column> {
    COLUMNS.iter().find(|c| c.name == name)
}

/// Every row's values outside their ranges, and a table longer than [`MAX_ROWS`].
pub fn check(rows: &[PointMass]) -> Vec<Error> {
    let mut errors = Vec::new();
    if rows.len() > MAX_ROWS {
        errors.push(Error::invalid("point_masses", format!("{} rows", rows.len()), format!("at most {MAX_ROWS} rows")));
        return errors;
    }
    for (i, row) in rows.iter().enumerate() {
        for c in &COLUMNS {
            let v = (c.get)(row);
            if !c.contains(v) {
                errors.push(Error::invalid(
                    c.key,
                    format!("{} in row {i}", short(v)),
                    format!("a finite number in {} ({}, {})", c.valid(), c.meaning, c.unit),
                ));
            }
        }
    }
    errors
}

/// The type errors of a configuration's `point_masses` JSON value: an array of at most
/// [`MAX_ROWS`] objects with the columns' keys, each a number, the required ones given.
pub fn check_json(v: &Value) -> Vec<Error> {
    let Value::Array(rows) = v else {
        return vec![Error::invalid(
            "point_masses",
            quoted(&v.to_string()),
            "an array of objects such as [{\"station\": 1, \"mass\": 0.4, \"offset\": -1}]",
        )];
    };
    if rows.len() > MAX_ROWS {
        return vec![Error::invalid(
            "point_masses",
            format!("{} rows", rows.len()),
            format!("at most {MAX_ROWS} rows"),
        )];
    }
    let names: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
    let mut errors = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let Value::Object(map) = row else {
            errors.push(Error::invalid(
                "point_masses",
                format!("row {i}: {}", short_json(row)),
                "an object with the keys station, mass, offset, inertia",
            ));
            continue;
        };
        for (k, value) in map {
            match column(k) {
                None => errors.push(Error::invalid(
                    "point_masses",
                    format!("row {i}: the unknown key {}", quoted(k)),
                    format!("only the keys {}", crate::config::keys_hint(k, &names)),
                )),
                Some(c) if !value.is_number() => errors.push(Error::invalid(
                    c.key,
                    format!("row {i}: {}", short_json(value)),
                    format!("a finite number in {} ({})", c.valid(), c.unit),
                )),
                Some(_) => {}
            }
        }
        for c in COLUMNS.iter().filter(|c| c.required && !map.contains_key(c.name)) {
            errors.push(Error::invalid(c.key, format!("nothing in row {i}"), format!("a value in {}", c.valid())));
        }
    }
    errors
}

fn short_json(v: &Value) -> String {
    match v {
        Value::Null => "null (JSON writes NaN and ±Infinity as null)".into(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => quoted(s),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
        Value::Bool(b) => b.to_string(),
    }
}

/// `--set point_masses=JSON` (the whole table) or `--set point_masses.N.column=V` (one
/// cell; N equal to the row count appends a row of zeros with it): the text parsed, not
/// range-checked ([`check`] does that).
pub fn set(rows: &mut Vec<PointMass>, key: &str, text: &str) -> Result<()> {
    if key == "point_masses" {
        let value: Value = serde_json::from_str(text)
            .map_err(|e| Error::invalid("point_masses", quoted(text), format!("a JSON array of objects ({e})")))?;
        if let Some(e) = check_json(&value).into_iter().next() {
            return Err(e);
        }
        *rows = serde_json::from_value(value).map_err(|e| Error::Parse { message: e.to_string() })?;
        return Ok(());
    }
    let mut parts = key.splitn(3, '.').skip(1);
    let (index, name) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let Some(c) = column(name) else {
        return Err(Error::invalid(
            "point_masses",
            quoted(key),
            "point_masses=[…] or point_masses.N.station, .mass, .offset or .inertia",
        ));
    };
    let i = index.parse::<usize>().ok().filter(|&i| i <= rows.len() && i < MAX_ROWS).ok_or_else(|| {
        Error::invalid(
            "point_masses",
            quoted(key),
            format!("a row index in [0, {}] (the rows so far, or one more)", rows.len().min(MAX_ROWS - 1)),
        )
    })?;
    let v = text.trim().replace('−', "-").parse::<f64>().map_err(|_| {
        Error::invalid(c.key, format!("{} in row {i}", quoted(text)), format!("a number in {}", c.valid()))
    })?;
    if i == rows.len() {
        rows.push(PointMass { station: 0.0, mass: 0.0, offset: 0.0, inertia: 0.0 });
    }
    (c.set)(&mut rows[i], v);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_rows_are_named_by_column_and_row() {
        let rows = [
            PointMass { station: 0.5, mass: 1.0, offset: 0.0, inertia: 0.0 },
            PointMass { station: 1.5, mass: 0.0, offset: f64::NAN, inertia: -1.0 },
        ];
        let errors: Vec<String> = check(&rows).iter().map(|e| e.to_string()).collect();
        assert_eq!(errors.len(), 4, "{errors:?}");
        for (e, key) in errors.iter().zip(["station", "mass", "offset", "inertia"]) {
            assert!(e.contains(&format!("point_masses.{key}")) && e.contains("row 1"), "{e}");
        }
        let many = vec![rows[0]; MAX_ROWS + 1];
        assert!(check(&many)[0].to_string().contains("at most 50 rows"));
    }

    #[test]
    fn json_and_cells_set_the_rows() {
        let mut rows = Vec::new();
        set(&mut rows, "point_masses", r#"[{"station": 1, "mass": 0.4, "offset": -1}]"#).unwrap();
        assert_eq!(rows, vec![PointMass { station: 1.0, mass: 0.4, offset: -1.0, inertia: 0.0 }]);
        set(&mut rows, "point_masses.1.mass", "2").unwrap();
        set(&mut rows, "point_masses.1.station", "0.5").unwrap();
        assert_eq!(rows[1], PointMass { station: 0.5, mass: 2.0, offset: 0.0, inertia: 0.0 });
        let e = set(&mut rows, "point_masses.5.mass", "2").unwrap_err().to_string();
        assert!(e.contains("a row index in [0, 2]"), "{e}");
        for (text, key) in [
            (r#"[{"station": 1}]"#, "point_masses.mass"),
            (r#"[{"station": 1, "mass": null}]"#, "point_masses.mass"),
            (r#"[{"station": 1, "mass": 1, "masss": 2}]"#, "did you mean `mass`"),
            (r#"{"station": 1}"#, "an array of objects"),
        ] {
            let e = set(&mut rows, "point_masses", text).unwrap_err().to_string();
            assert!(e.contains(key), "{text}: {e}");
        }
    }
}
