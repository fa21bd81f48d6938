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

use crate::error::Error;

use super::table::{Column, Table};

/// A mass at a station of the beam.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMass {
    /// η, the station as a fraction of the exposed semispan (0 root, 1 tip).
    pub station: f64,
    /// M in m·b (m the root's mass per length).
    pub mass: f64,
    /// x_p, the c.g. aft of the elastic axis (the local one with a `beam_table` shift), b
    /// (normal to the axis, in the wing plane).
    #[serde(default)]
    pub offset: f64,
    /// I_p, the pitch inertia about its own c.g., m·b³.
    #[serde(default)]
    pub inertia: f64,
}

/// The most rows.
pub const MAX_ROWS: usize = 50;

/// The columns.
pub const COLUMNS: [Column<PointMass>; 4] = [
    Column {
        name: "station",
        key: "point_masses.station",
        symbol: "η_p",
        meaning: "station of a point mass, as a fraction of the exposed semispan",
        unit: "–",
        lo: 0.0,
        hi: 1.0,
        open_lo: false,
        default: None,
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
        default: None,
        get: |p| p.mass,
        set: |p, v| p.mass = v,
    },
    Column {
        name: "offset",
        key: "point_masses.offset",
        symbol: "x_p",
        meaning: "a point mass's c.g. aft of the elastic axis (the local one where the beam's table shifts it)",
        unit: "b",
        lo: -10.0,
        hi: 10.0,
        open_lo: false,
        default: Some(0.0),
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
        default: Some(0.0),
        get: |p| p.inertia,
        set: |p, v| p.inertia = v,
    },
];

/// The table.
pub const TABLE: Table<PointMass> = Table {
    key: "point_masses",
    max_rows: MAX_ROWS,
    columns: &COLUMNS,
    example: "[{\"station\": 1, \"mass\": 0.4, \"offset\": -1}]",
    blank: || PointMass { station: 0.0, mass: 0.0, offset: 0.0, inertia: 0.0 },
};

/// Every row's values outside their ranges, and a table longer than [`MAX_ROWS`].
pub fn check(rows: &[PointMass]) -> Vec<Error> {
    TABLE.check(rows)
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
        TABLE.set(&mut rows, "point_masses", r#"[{"station": 1, "mass": 0.4, "offset": -1}]"#).unwrap();
        assert_eq!(rows, vec![PointMass { station: 1.0, mass: 0.4, offset: -1.0, inertia: 0.0 }]);
        TABLE.set(&mut rows, "point_masses.1.mass", "2").unwrap();
        TABLE.set(&mut rows, "point_masses.1.station", "0.5").unwrap();
        assert_eq!(rows[1], PointMass { station: 0.5, mass: 2.0, offset: 0.0, inertia: 0.0 });
        let e = TABLE.set(&mut rows, "point_masses.5.mass", "2").unwrap_err().to_string();
        assert!(e.contains("a row index in [0, 2]"), "{e}");
        for (text, key) in [
            (r#"[{"station": 1}]"#, "point_masses.mass"),
            (r#"[{"station": 1, "mass": null}]"#, "point_masses.mass"),
            (r#"[{"station": 1, "mass": 1, "masss": 2}]"#, "did you mean `mass`"),
            (r#"{"station": 1}"#, "an array of objects"),
        ] {
            let e = TABLE.set(&mut rows, "point_masses", text).unwrap_err().to_string();
            assert!(e.contains(key), "{text}: {e}");
        }
    }
}
