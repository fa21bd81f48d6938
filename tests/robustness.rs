//! Random configurations (fixed seed) through the whole flutter pipeline: every one ends
//! in a result or a typed error, never a panic (a panic in wasm kills the page's module).

use bemrom::config::{Config, MeshSpec};

/// xorshift64 in [0, 1): reproducible without a dependency.
fn uniform(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn random_configurations_give_results_or_errors_never_panics() {
    let mut s = 0x1234_5678_9abc_def0u64;
    let (mut results, mut errors) = (0, 0);
    for _ in 0..40 {
        let mut r = || uniform(&mut s);
        let mut cfg = Config {
            aspect_ratio: 0.2 + 10.0 * r(),
            thickness_ratio: 0.02 + 0.2 * r(),
            mesh: MeshSpec::Custom { chordwise: 4 + (r() * 8.0) as usize, spanwise: 1 + (r() * 5.0) as usize },
            wake_rows: 5 + (r() * 40.0) as usize,
            wake_length: 1.0 + 20.0 * r(),
            aero_modes: 1 + (r() * 30.0) as usize,
            struct_modes: 1 + (r() * 8.0) as usize,
            sigma: 0.1 + 2.0 * r(),
            a: 1.6 * r() - 0.8,
            x_alpha: r() - 0.5,
            r_alpha: 0.55 + r(),
            mass_ratio: 1.0 + 100.0 * r(),
            ..Config::default()
        };
        cfg.body_diameter_ratio = if r() < 0.3 { 0.0 } else { 0.3 + r() };
        cfg.fuselage.length = 4.0 + 6.0 * r();
        cfg.fuselage.wing_position = 1.0 + 2.0 * r();
        cfg.fuselage.nose_length = 0.1 + r();
        cfg.fuselage.tail_length = 0.1 + r();
        cfg.speeds.min = 0.05 + r();
        cfg.speeds.max = 2.0 + 6.0 * r();
        cfg.speeds.count = 5 + (r() * 30.0) as usize;
        let json = cfg.to_json();
        let outcome = std::panic::catch_unwind(|| bemrom::analysis::flutter(&cfg, false, &mut |_| {}));
        match outcome {
            Ok(Ok(r)) => {
                if let Some(f) = r.sweep.flutter {
                    assert!(f.speed.is_finite() && f.speed > 0.0, "{json}: U_F {}", f.speed);
                }
                results += 1;
            }
            Ok(Err(e)) => {
                // A refusal names what is wrong.
                assert!(!e.to_string().is_empty());
                errors += 1;
            }
            Err(_) => panic!("the pipeline panicked for {json}"),
        }
    }
    // Most of these are valid; the rest are refused (e.g. more modes than the wake has).
    assert!(results >= 30, "{results} results, {errors} errors");
}
