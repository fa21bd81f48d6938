//! Structural damping by mode: a table of rows, row i the critical-damping ratio of the
//! (i+1)-th structural mode (docs/method.md §3.1); the modes past the rows take
//! `structural_damping`, so no table is one value for every mode. In the structure's
//! equations it is the modal damping 2 γ_i ω_i of each mass-normalised mode.

use serde::{Deserialize, Serialize};

use super::table::{Column, Table};

/// One mode's damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeDamping {
    /// γ_i, the mode's critical-damping ratio.
    pub damping: f64,
}

/// The most rows (the most structural modes).
pub const MAX_ROWS: usize = 50;

/// The columns.
pub const COLUMNS: [Column<ModeDamping>; 1] = [Column {
    name: "damping",
    key: "modal_damping.damping",
    symbol: "γ_i",
    meaning: "critical-damping ratio of structural mode i + 1 (row i; the modes past the rows take γ)",
    unit: "–",
    lo: 0.0,
    hi: 0.999,
    open_lo: false,
    default: None,
    get: |r| r.damping,
    set: |r, v| r.damping = v,
}];

/// The table.
pub const TABLE: Table<ModeDamping> = Table {
    key: "modal_damping",
    max_rows: MAX_ROWS,
    columns: &COLUMNS,
    example: "[{\"damping\": 0.02}, {\"damping\": 0.01}]",
    blank: || ModeDamping { damping: 0.0 },
};

/// The damping of each of `modes` modes: the rows' where they reach, `uniform` past them.
pub fn of_modes(rows: &[ModeDamping], uniform: f64, modes: usize) -> Vec<f64> {
    (0..modes).map(|i| rows.get(i).map_or(uniform, |r| r.damping)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rows_give_their_modes_and_the_rest_the_uniform_value() {
        let rows = [ModeDamping { damping: 0.02 }, ModeDamping { damping: 0.05 }];
        assert_eq!(of_modes(&rows, 0.01, 4), [0.02, 0.05, 0.01, 0.01]);
        assert_eq!(of_modes(&rows, 0.01, 1), [0.02]);
        assert_eq!(of_modes(&[], 0.03, 2), [0.03, 0.03]);
    }
}
