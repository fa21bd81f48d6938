//! The README's validation table: its key rows, computed by the same functions that
//! `bemrom validate` prints.

use bemrom::reference::validation::{flutter_table, typical_section_table, Row};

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
    // The flat-plate limit against the independent doublet lattice (±0.14 %), auto mesh
    // and converged, the 4 % section below it: within 4 % (measured −2.4/−1.2/−0.4 %
    // auto, −3.6/−1.9/−1.1 % converged at AR 1/2/7). Not the auto mesh's 1.5 %: the gap at
    // AR 1 is open (docs/validation.md).
    for ar in ["1", "2", "7"] {
        for key in [format!("flutter.ar{ar}.thin"), format!("flutter.ar{ar}.thin.converged")] {
            assert!(rel(row(&rows, &key)) < 0.04, "{:?}", row(&rows, &key));
        }
    }
    // The auto mesh against the converged values: 1.5 % (tests/accuracy.rs has the
    // whole grid, with the bodies and the error estimate).
    let auto: Vec<&Row> = rows.iter().filter(|r| r.key.starts_with("flutter.auto.")).collect();
    assert_eq!(auto.len(), 12);
    for r in auto {
        assert!(rel(r) < 0.015, "{r:?}");
    }
    // The long wing: AR 100 within 0.5 % of strip theory, its U_D within 0.5 % of the
    // lifting line with its section (tests/flutter.rs; measured −0.13 % on the auto mesh).
    assert!(rel(row(&rows, "flutter.ar100")) < 0.005);
    assert!(rel(row(&rows, "divergence.ar100")) < 0.005);
    // The wake's length: 10 and 20 chords against 40 within 0.3 % (measured 0.05 %).
    let wake: Vec<&Row> = rows.iter().filter(|r| r.key.starts_with("flutter.wake_length.")).collect();
    assert_eq!(wake.len(), 8);
    for r in wake {
        assert!(rel(r) < 0.003, "{r:?}");
    }
    // The modes: the full-order point for any count (1e-9), the ROM's crossing above it.
    for n in [20, 40, 80] {
        assert!(rel(row(&rows, &format!("flutter.modes.{n}"))) < 1e-9);
        let rom = row(&rows, &format!("flutter.modes.{n}.rom"));
        assert!(rom.ours > rom.reference.unwrap(), "{rom:?}");
    }
    // The paper's cases are for information; the rows exist and are finite.
    assert!(rows.iter().filter(|r| r.key.starts_with("flutter.paper.")).all(|r| r.ours.is_finite()));
}

#[test]
fn typical_section_rows() {
    let rows = typical_section_table().unwrap();
    assert_eq!(rows.len(), 7);
    for r in &rows {
        // docs/method.md §7's values within 0.5 %: tight enough that a sign or factor
        // error in a coupling term fails, loose enough not to tie the rows to one
        // refinement scheme (tests/typical_section.rs).
        assert!(rel(r) < 0.005, "{r:?}");
    }
}

#[test]
fn wing_body_rows() {
    let rows = bemrom::reference::validation::wing_body_table().unwrap();
    // The fuselage mesher's spheroid: k within 0.5 % (as the ellipsoid mesher's test).
    assert!(rel(row(&rows, "fuselage.ellipsoid.k")) < 0.005);
    // Steady interference against slender-body theory, which is exact only as AR → 0:
    // its lift increment (ratio − 1) is matched within 2 % at AR 1 (measured −0.4 %),
    // and the relative error of the increment grows with the aspect ratio (measured
    // −0.4 %, −8.4 %, −23 % at AR 1, 2, 7). (A 3 % bound on the ratio would test
    // nothing at AR 7, where the whole effect is 5.6 %.)
    let increment_error = |ar: &str| {
        let r = row(&rows, &format!("wing_body.lift.ar{ar}"));
        assert!(r.ours > 1.0, "{r:?}");
        ((r.ours - 1.0) / (r.reference.unwrap() - 1.0) - 1.0).abs()
    };
    let e: Vec<f64> = ["1", "2", "7"].iter().map(|ar| increment_error(ar)).collect();
    assert!(e[0] < 0.02 && e[0] < e[1] && e[1] < e[2], "{e:?}");
    // The wing-body minus wing-alone flutter speed: positive and shrinking with the
    // aspect ratio, as the paper observes. The physics reference is the independent
    // potential-flow estimate of docs/method.md §7, 0 to +4 % at AR 1 (ours +1.5 %, converged
    // over every refinement tried, docs/method.md §6); the paper's +8.1 % is not
    // reproduced.
    let inc = |ar: &str| row(&rows, &format!("flutter.wing_body_increment.ar{ar}")).ours;
    assert!(inc("1") > 0.0 && inc("1") < 4.0, "AR 1: {}", inc("1"));
    assert!(inc("1") > inc("2") && inc("2") > inc("7"), "{} {} {}", inc("1"), inc("2"), inc("7"));
    // At AR 7 the body is 3 % of the span: "the same" (the paper), below 0.1 %.
    assert!(inc("7").abs() < 0.1, "AR 7: {}", inc("7"));
    // Case A: as the wing alone, above the strip-theory limit 2.2635 that the paper's
    // 2.23 lies below (no finite wing can be under it), on the auto and the paper's mesh.
    let auto = row(&rows, "flutter.case_a.auto").ours;
    let paper_mesh = row(&rows, "flutter.case_a.16×50 (paper's)").ours;
    assert!(auto > 2.2635 && paper_mesh > 2.2635, "{auto} {paper_mesh}");
}
