//! The accuracy of what the page shows: U_F on the default mesh within 1.5 % of its
//! mesh-converged value (docs/validation.md, "Mesh accuracy").
//!
//! `src/reference/converged.json` holds a mesh-convergence study of U_F (made by
//! `python3 scripts/convergence.py`, the command stored in the file): for each case of a
//! grid of thickness ratios, aspect ratios and bodies, U_F on chordwise sequences up to
//! 128 × 20 and the converged value (Richardson in the chordwise count plus the 20 → 30
//! strip change). Here the default (auto) mesh is run on every case and checked against
//! it, with and without the error estimate.

use bemrom::analysis::flutter_with_error;
use bemrom::reference::validation::{converged_cases, ConvergedCase};
use bemrom::Config;

fn cases() -> Vec<ConvergedCase> {
    converged_cases().expect("the study's JSON")
}

#[test]
fn the_study_covers_the_issues_grid() {
    // t/c 0.04, 0.08, 0.12, 0.2 at AR 1, 2, 7, the ends AR 0.5 and 20, and bodies.
    let c = cases();
    for t in [0.04, 0.08, 0.12, 0.2] {
        for ar in [1.0, 2.0, 7.0] {
            assert!(c.iter().any(|k| k.thickness_ratio == t && k.aspect_ratio == ar && k.body_diameter_ratio == 0.0));
        }
    }
    assert!(c.iter().any(|k| k.aspect_ratio == 0.5) && c.iter().any(|k| k.aspect_ratio == 20.0));
    assert!(c.iter().filter(|k| k.body_diameter_ratio > 0.0).count() >= 3);
}

#[test]
fn auto_mesh_is_within_one_and_a_half_per_cent_and_inside_its_error_estimate() {
    let mut worst: f64 = 0.0;
    let mut failures: Vec<String> = Vec::new();
    for case in cases() {
        let cfg = Config {
            thickness_ratio: case.thickness_ratio,
            aspect_ratio: case.aspect_ratio,
            body_diameter_ratio: case.body_diameter_ratio,
            ..Config::default()
        };
        let f = bemrom::Case::of(&cfg)
            .and_then(|case| flutter_with_error(&case, false, &mut |_| {}))
            .unwrap()
            .sweep
            .flutter
            .expect("flutter in range");
        let error = f.speed / case.converged - 1.0;
        let estimate = f.speed_error.expect("an estimate");
        println!(
            "t/c {} AR {} D/c {}: U_F {:.4} vs converged {:.4} ({:+.2} %), estimate ±{:.4}",
            case.thickness_ratio,
            case.aspect_ratio,
            case.body_diameter_ratio,
            f.speed,
            case.converged,
            100.0 * error,
            estimate
        );
        // 1.5 %: the accuracy the auto mesh's counts are chosen for (docs/method.md §2,
        // mesh presets: the cheapest counts within it; measured at most 1.41 %).
        failures.extend((error.abs() >= 0.015).then(|| format!("{case:?}: error {error}")));
        // The estimate holds the converged value (measured: the true error is 0.26–0.97 of
        // it) and is not vacuous: below 3 % of U_F (measured at most 2.7 %, thin sections).
        failures
            .extend(((f.speed - case.converged).abs() > estimate).then(|| format!("{case:?}: outside ±{estimate}")));
        failures.extend((estimate > 0.03 * f.speed).then(|| format!("{case:?}: estimate ±{estimate} is vacuous")));
        worst = worst.max(error.abs());
    }
    assert!(failures.is_empty(), "{failures:#?}");
    println!("worst auto-mesh error {:.2} %", 100.0 * worst);
}
