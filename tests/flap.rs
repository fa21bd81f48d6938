//! The trailing-edge flap (docs/method.md §2.3): a locked or absent flap is the plain
//! wing, the flap's steady derivatives in the strip limit against thin-aerofoil theory,
//! the flap branch, and the mass-balance trend.

use bemrom::aeroelastic::control::{derivatives, FlapDerivatives};
use bemrom::analysis::{beam_of, flutter, AeroModel, AeroOptions, FlutterResult};
use bemrom::case::Case;
use bemrom::config::{Config, FlapHinge, MeshSpec};

fn flapped(aspect_ratio: f64, chord_fraction: f64, span: [f64; 2]) -> Config {
    let mut cfg = Config { aspect_ratio, ..Config::default() };
    cfg.flap.chord_fraction = chord_fraction;
    (cfg.flap.span_start, cfg.flap.span_end) = (span[0], span[1]);
    cfg
}

fn steady(cfg: &Config) -> FlapDerivatives {
    let case = Case::of(cfg).unwrap();
    let aero = AeroModel::build(case.wing(), cfg, AeroOptions::default(), &mut |_| {}).unwrap();
    derivatives(&aero, beam_of(cfg).flap.as_ref().unwrap(), 1.0 + cfg.a)
}

fn run(cfg: &Config) -> FlutterResult {
    flutter(&Case::of(cfg).unwrap(), false, &mut |_| {}).unwrap()
}

#[test]
fn a_locked_or_absent_flap_is_the_plain_wing_bit_for_bit() {
    let plain = run(&Config::default());
    let mut locked = flapped(2.0, 0.2, [0.3, 0.9]);
    locked.flap.hinge = FlapHinge::Locked;
    let mut absent = flapped(2.0, 0.0, [0.1, 0.4]);
    absent.flap.frequency_ratio = 7.0;
    for cfg in [locked, absent] {
        let r = run(&cfg);
        assert_eq!(r.sweep.flutter, plain.sweep.flutter);
        assert_eq!(r.divergence, plain.divergence);
        assert_eq!(r.frequencies, plain.frequencies);
        assert_eq!(r.sweep.branches, plain.sweep.branches);
        assert!(r.flap.is_none());
    }
}

#[test]
fn a_full_span_flap_s_lift_in_the_strip_limit_is_thin_aerofoil_theory_s() {
    // Thin-aerofoil theory (Glauert; Theodorsen's 2 T10): dc_l/dβ = 2(√(1 − c²) + arccos c)
    // with the hinge at c = 1 − 2c_f semichords aft of mid-chord, 3.4546 for c_f = 0.2,
    // and dc_l/dα = 2π: their ratio 0.5498 is what a full-span flap keeps on a long wing,
    // where the lift of either is the section's times the same spanwise factor. Measured
    // on a 2 % section at AR 50 (48 × 40 panels): 0.5430, −1.2 %; at AR 2 0.5738, the
    // ratio rising as the span shrinks (the flap's lift sits aft, nearer the wake, whose
    // downwash a short span concentrates). The tolerance, 2 %, is the thin section's
    // own: thickness lowers a flap's effectiveness relative to its lift slope (12 %:
    // 0.5800 at AR 2, against 0.5738 at 2 %).
    let c: f64 = 0.6;
    let theory = 2.0 * ((1.0 - c * c).sqrt() + c.acos()) / (2.0 * std::f64::consts::PI);
    let mut cfg = flapped(50.0, 0.2, [0.0, 1.0]);
    cfg.thickness_ratio = 0.02;
    cfg.mesh = MeshSpec::Custom { chordwise: 48, spanwise: 40 };
    let d = steady(&cfg);
    let ratio = d.lift / d.lift_alpha;
    assert!((ratio / theory - 1.0).abs() < 0.02, "ratio {ratio}, theory {theory}");
    assert!(d.hinge < 0.0 && d.hinge_alpha < 0.0, "{d:?}");
}

#[test]
fn the_flap_branch_is_labelled_and_an_under_balanced_flap_flutters_lower() {
    // On a soft hinge (ω_β = ω_θ) a flap whose c.g. is aft of its hinge (x_β > 0) is
    // driven by the wing's motion through the inertia coupling −S_β ẅ + (I_β + d S_β) θ̈
    // and flutters well below the mass-balanced flap (x_β < 0), the classic reason
    // ailerons are balanced (docs/validation.md, mass balance). Measured on the default
    // wing, the flap over the outer half, r_β = 0.04: U_F 1.8803 at x_β = 0.0125 against
    // 2.4125 at x_β = −0.01; the test asks for 10 % lower.
    let mut cfg = flapped(2.0, 0.2, [0.5, 1.0]);
    (cfg.flap.frequency_ratio, cfg.flap.gyration) = (1.0, 0.04);
    cfg.flap.unbalance = 0.0125;
    let under = run(&cfg);
    cfg.flap.unbalance = -0.01;
    let balanced = run(&cfg);
    let (u, b) = (under.sweep.flutter.unwrap(), balanced.sweep.flutter.unwrap());
    assert!(u.speed < 0.9 * b.speed, "{} {}", u.speed, b.speed);
    // The flap's mode is the one near ω_β whose energy is mostly in β.
    let f = under.flap.unwrap();
    assert!(f.share > 0.5, "{f:?}");
    assert!(under.frequencies.len() >= 8, "a free flap keeps at least 8 modes");
}
