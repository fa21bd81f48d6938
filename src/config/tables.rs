//! The configuration's tables of rows, listed once ([`TABLES`]): each a [`Table`] with
//! the configuration's field that holds its rows and its checks. The JSON reader, `--set`,
//! the field checks, the rebuild rule, the schema, the README's listing and the study's
//! cells all walk this list, so a new table is one entry.

use serde::de::DeserializeOwned;
use serde_json::Value;

use super::table::{Column, Table, TableEntry};
use super::{beam_table, modal_damping, point_masses, BeamTaper, Config};
use crate::error::{Error, Result};

/// A table of the configuration, its row type hidden.
pub trait ConfigTable: Sync {
    /// Its key (`point_masses`).
    fn key(&self) -> &'static str;
    /// Its description for the schema.
    fn entry(&self) -> TableEntry;
    /// The type errors of its JSON value.
    fn check_json(&self, v: &Value) -> Vec<Error>;
    /// Its rows' errors in `cfg`.
    fn check(&self, cfg: &Config) -> Vec<Error>;
    /// `--set KEY=JSON` or `--set KEY.N.column=V`.
    fn set(&self, cfg: &mut Config, key: &str, text: &str) -> Result<()>;
    /// Whether its rows differ between two configurations.
    fn differs(&self, a: &Config, b: &Config) -> bool;
    /// The number of rows in `cfg`.
    fn len(&self, cfg: &Config) -> usize;
    /// Whether `cfg` has none.
    fn is_empty(&self, cfg: &Config) -> bool {
        self.len(cfg) == 0
    }
    /// Column `name`'s symbol and unit.
    fn column(&self, name: &str) -> Option<(&'static str, &'static str)>;
    /// Cell (`row`, `name`) of `cfg`, if it has it.
    fn cell(&self, cfg: &Config, row: usize, name: &str) -> Option<f64>;
    /// Sets cell (`row`, `name`) of `cfg` where it has it.
    fn set_cell(&self, cfg: &mut Config, row: usize, name: &str, v: f64);
}

/// A [`Table`] bound to its field of [`Config`].
struct Bound<R: 'static> {
    table: &'static Table<R>,
    rows: fn(&Config) -> &Vec<R>,
    rows_mut: fn(&mut Config) -> &mut Vec<R>,
    check: fn(&Config) -> Vec<Error>,
}

impl<R: DeserializeOwned + PartialEq + 'static> Bound<R> {
    fn find(&self, name: &str) -> Option<&'static Column<R>> {
        self.table.columns.iter().find(|c| c.name == name)
    }
}

impl<R: DeserializeOwned + PartialEq + 'static> ConfigTable for Bound<R> {
    fn key(&self) -> &'static str {
        self.table.key
    }
    fn entry(&self) -> TableEntry {
        self.table.entry()
    }
    fn check_json(&self, v: &Value) -> Vec<Error> {
        self.table.check_json(v)
    }
    fn check(&self, cfg: &Config) -> Vec<Error> {
        (self.check)(cfg)
    }
    fn set(&self, cfg: &mut Config, key: &str, text: &str) -> Result<()> {
        self.table.set((self.rows_mut)(cfg), key, text)
    }
    fn differs(&self, a: &Config, b: &Config) -> bool {
        (self.rows)(a) != (self.rows)(b)
    }
    fn len(&self, cfg: &Config) -> usize {
        (self.rows)(cfg).len()
    }
    fn column(&self, name: &str) -> Option<(&'static str, &'static str)> {
        self.find(name).map(|c| (c.symbol, c.unit))
    }
    fn cell(&self, cfg: &Config, row: usize, name: &str) -> Option<f64> {
        Some((self.find(name)?.get)((self.rows)(cfg).get(row)?))
    }
    fn set_cell(&self, cfg: &mut Config, row: usize, name: &str, v: f64) {
        if let (Some(c), Some(r)) = (self.find(name), (self.rows_mut)(cfg).get_mut(row)) {
            (c.set)(r, v);
        }
    }
}

/// The tables, in the order the schema and the README list them.
pub static TABLES: [&dyn ConfigTable; 3] = [
    &Bound {
        table: &beam_table::TABLE,
        rows: |c| &c.beam_table,
        rows_mut: |c| &mut c.beam_table,
        check: |c| {
            let root = beam_table::Root {
                r_alpha: c.r_alpha,
                x_alpha: c.x_alpha,
                a: c.a,
                taper_ratio: c.taper_ratio,
                taper_is_uniform: c.beam_taper == BeamTaper::default(),
            };
            beam_table::check(&c.beam_table, root)
        },
    },
    &Bound {
        table: &point_masses::TABLE,
        rows: |c| &c.point_masses,
        rows_mut: |c| &mut c.point_masses,
        check: |c| point_masses::check(&c.point_masses),
    },
    &Bound {
        table: &modal_damping::TABLE,
        rows: |c| &c.modal_damping,
        rows_mut: |c| &mut c.modal_damping,
        check: |c| modal_damping::TABLE.check(&c.modal_damping),
    },
];

/// The table whose key `key` is, or whose cell (`KEY.N.column`) it names.
pub fn of_key(key: &str) -> Option<&'static dyn ConfigTable> {
    TABLES.iter().copied().find(|t| key == t.key() || key.strip_prefix(t.key()).is_some_and(|r| r.starts_with('.')))
}
