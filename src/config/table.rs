//! Tables of rows in a configuration (the point masses, the beam's spanwise stations):
//! each column's key, symbol, meaning, unit and range written once ([`Column`]), and from
//! them the strict JSON reading, `--set` (the whole table as JSON, or one cell as
//! `KEY.N.column`, N from 0, N equal to the row count appending a row), the range checks
//! and the parameter listing. Errors name the column (`point_masses.mass`) and give the
//! row in the value (`-1 in row 0`).

use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::Value;

use crate::error::{quoted, short, Error, Result};

/// One column of a table of rows `R`.
pub struct Column<R: 'static> {
    /// The JSON key of a row.
    pub name: &'static str,
    /// The key errors name: the table's and the column's.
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
    /// The value of a row that does not give it (`None`: the row must).
    pub default: Option<f64>,
    /// Reads it.
    pub get: fn(&R) -> f64,
    /// Writes it.
    pub set: fn(&mut R, f64),
}

/// A table: its key, its most rows, its columns and an example row for errors.
pub struct Table<R: 'static> {
    /// The configuration's key.
    pub key: &'static str,
    /// The most rows.
    pub max_rows: usize,
    /// The columns.
    pub columns: &'static [Column<R>],
    /// A JSON example of the whole table.
    pub example: &'static str,
    /// A row of the columns' defaults (0 where a column has none), for a cell set one
    /// past the last row.
    pub blank: fn() -> R,
}

/// A table as the JS API's `configSchema()` gives it (the page's table editor is built
/// from it).
#[derive(Debug, Serialize)]
pub struct TableEntry {
    /// The configuration's key.
    pub key: &'static str,
    /// The most rows.
    pub max_rows: usize,
    /// A JSON example of the whole table.
    pub example: &'static str,
    /// The columns in order.
    pub columns: Vec<ColumnEntry>,
}

/// One column of a [`TableEntry`].
#[derive(Debug, Serialize)]
pub struct ColumnEntry {
    /// The JSON key of a row.
    pub name: &'static str,
    /// The key errors name.
    pub key: &'static str,
    /// Its symbol (markup).
    pub symbol: &'static str,
    /// What it means.
    pub meaning: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The lower end of the range.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// Whether lo is excluded.
    pub open_lo: bool,
    /// The value of a row that does not give it (`None`: the row must).
    pub default: Option<f64>,
    /// The range as text.
    pub valid: String,
}

impl<R> Table<R> {
    /// Its description for the schema.
    pub fn entry(&self) -> TableEntry {
        TableEntry {
            key: self.key,
            max_rows: self.max_rows,
            example: self.example,
            columns: self
                .columns
                .iter()
                .map(|c| ColumnEntry {
                    name: c.name,
                    key: c.key,
                    symbol: c.symbol,
                    meaning: c.meaning,
                    unit: c.unit,
                    lo: c.lo,
                    hi: c.hi,
                    open_lo: c.open_lo,
                    default: c.default,
                    valid: c.valid(),
                })
                .collect(),
        }
    }
}

impl<R> Column<R> {
    /// The range as text: `[0, 1]`, `(0, 1000]`.
    pub fn valid(&self) -> String {
        match (self.lo == -f64::MAX, self.hi == f64::MAX) {
            (true, true) => "any finite number".into(),
            (false, true) => format!("{} {}", if self.open_lo { ">" } else { "≥" }, self.lo),
            _ => format!("{}{}, {}]", if self.open_lo { "(" } else { "[" }, self.lo, self.hi),
        }
    }

    /// The range as a phrase after "a number": `in [0, 1]`, `> 0`, empty for any.
    pub fn within(&self) -> String {
        match self.valid().as_str() {
            "any finite number" => String::new(),
            v if v.starts_with(['>', '≥']) => format!(" {v}"),
            v => format!(" in {v}"),
        }
    }

    fn contains(&self, v: f64) -> bool {
        v.is_finite() && (if self.open_lo { v > self.lo } else { v >= self.lo }) && v <= self.hi
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null (JSON writes NaN and ±Infinity as null)".into(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => quoted(s),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
        Value::Bool(b) => b.to_string(),
    }
}

impl<R: DeserializeOwned> Table<R> {
    fn column(&self, name: &str) -> Option<&'static Column<R>> {
        self.columns.iter().find(|c| c.name == name)
    }

    fn too_many(&self, n: usize) -> Error {
        Error::invalid(self.key, format!("{n} rows"), format!("at most {} rows", self.max_rows))
    }

    /// Every row's values outside their ranges, and a table longer than its limit.
    pub fn check(&self, rows: &[R]) -> Vec<Error> {
        if rows.len() > self.max_rows {
            return vec![self.too_many(rows.len())];
        }
        let mut errors = Vec::new();
        for (i, row) in rows.iter().enumerate() {
            for c in self.columns {
                let v = (c.get)(row);
                if !c.contains(v) {
                    errors.push(Error::invalid(
                        c.key,
                        format!("{} in row {i}", short(v)),
                        format!("a finite number{} ({}, {})", c.within(), c.meaning, c.unit),
                    ));
                }
            }
        }
        errors
    }

    /// The type errors of the table's JSON value: an array of at most `max_rows`
    /// objects with the columns' keys, each a number, the required ones given.
    pub fn check_json(&self, v: &Value) -> Vec<Error> {
        let Value::Array(rows) = v else {
            return vec![Error::invalid(
                self.key,
                describe(v),
                format!("an array of objects such as {}", self.example),
            )];
        };
        if rows.len() > self.max_rows {
            return vec![self.too_many(rows.len())];
        }
        let names: Vec<&str> = self.columns.iter().map(|c| c.name).collect();
        let mut errors = Vec::new();
        for (i, row) in rows.iter().enumerate() {
            let Value::Object(map) = row else {
                errors.push(Error::invalid(
                    self.key,
                    format!("row {i}: {}", describe(row)),
                    format!("an object with the keys {}", names.join(", ")),
                ));
                continue;
            };
            for (k, value) in map {
                match self.column(k) {
                    None => errors.push(Error::invalid(
                        self.key,
                        format!("row {i}: the unknown key {}", quoted(k)),
                        format!("only the keys {}", crate::config::keys_hint(k, &names)),
                    )),
                    Some(c) if !value.is_number() => errors.push(Error::invalid(
                        c.key,
                        format!("row {i}: {}", describe(value)),
                        format!("a finite number{} ({})", c.within(), c.unit),
                    )),
                    Some(_) => {}
                }
            }
            for c in self.columns.iter().filter(|c| c.default.is_none() && !map.contains_key(c.name)) {
                errors.push(Error::invalid(c.key, format!("nothing in row {i}"), format!("a value{}", c.within())));
            }
        }
        errors
    }

    /// `--set KEY=JSON` (the whole table) or `--set KEY.N.column=V` (one cell; N equal
    /// to the row count appends a blank row with it): parsed, not range-checked.
    pub fn set(&self, rows: &mut Vec<R>, key: &str, text: &str) -> Result<()> {
        if key == self.key {
            let value: Value = serde_json::from_str(text)
                .map_err(|e| Error::invalid(self.key, quoted(text), format!("a JSON array of objects ({e})")))?;
            if let Some(e) = self.check_json(&value).into_iter().next() {
                return Err(e);
            }
            *rows = serde_json::from_value(value).map_err(|e| Error::Parse { message: e.to_string() })?;
            return Ok(());
        }
        let rest = key.strip_prefix(self.key).and_then(|r| r.strip_prefix('.')).unwrap_or("");
        let mut parts = rest.splitn(2, '.');
        let (index, name) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
        let Some(c) = self.column(name) else {
            let names: Vec<String> = self.columns.iter().map(|c| format!(".{}", c.name)).collect();
            return Err(Error::invalid(
                self.key,
                quoted(key),
                format!("{}=[…] or {}.N{}", self.key, self.key, names.join(", ")),
            ));
        };
        let i = index.parse::<usize>().ok().filter(|&i| i <= rows.len() && i < self.max_rows).ok_or_else(|| {
            Error::invalid(
                self.key,
                quoted(key),
                format!("a row index in [0, {}] (the rows so far, or one more)", rows.len().min(self.max_rows - 1)),
            )
        })?;
        let v = text.trim().replace('−', "-").parse::<f64>().map_err(|_| {
            Error::invalid(c.key, format!("{} in row {i}", quoted(text)), format!("a number{}", c.within()))
        })?;
        if i == rows.len() {
            rows.push((self.blank)());
        }
        (c.set)(&mut rows[i], v);
        Ok(())
    }
}
