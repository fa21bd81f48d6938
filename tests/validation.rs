//! The README's validation table: its key rows, computed by the same functions that
//! `bemrom validate` prints.

use bemrom::validation::{flutter_table, typical_section_table, Row};

fn row<'a>(rows: &'a [Row], key: &str) -> &'a Row {
    rows.iter().find(|r| r.key == key).unwrap_or_else(|| panic!("no row {key}"))
}

fn rel(r: &Row) -> f64 {
    let reference = r.reference.expect("a reference value");
    (r.ours - reference).abs() / reference.abs()
}

#[test]
fn flutter_rows() {
    let rows = flutter_table().unwrap();
    // The flat-plate limit against the independent doublet lattice: 3 %.
    for key in ["flutter.ar2.thin", "flutter.ar1.thin", "flutter.ar7.thin"] {
        assert!(rel(row(&rows, key)) < 0.03, "{:?}", row(&rows, key));
    }
    // The thick wing against the paper: below it for the short wings (it lifts ~7 %
    // more), within 11 % (README: the difference explained).
    for key in ["flutter.ar2.16×10 (coarse, default)", "flutter.ar1.16×10 (coarse, default)"] {
        let r = row(&rows, key);
        assert!(r.ours < r.reference.unwrap() && rel(r) < 0.11, "{r:?}");
    }
    // Case A: the paper's 2.23 is below the strip-theory limit; ours is above it.
    assert!(row(&rows, "flutter.ar7.16×10 (coarse, default)").ours > 2.2635);
    assert!(rel(row(&rows, "flutter.ar20")) < 0.03);
}

#[test]
fn typical_section_rows() {
    let rows = typical_section_table().unwrap();
    assert_eq!(rows.len(), 7);
    for r in &rows {
        // DESIGN.md §7's values, 0.5 % (the bound).
        assert!(rel(r) < 0.005, "{r:?}");
    }
}
