//! Theodorsen's function, the Bessel functions behind it, and the 2-D typical section
//! flutter reference (docs/method.md §7).
//!
//! Tolerances. The Bessel values are checked to 1e-13 (relative; the implementation is good
//! to a few 1e-15 against 40-digit values), C(k) to 2e-6 against the six-digit table of
//! docs/method.md §7. The flutter and divergence numbers of §7 are asserted within 0.5 %: tight
//! enough that any sign or factor error in a coupling term fails (flipping the sign of S_α,
//! dropping the apparent mass or the non-circulatory damping each moves U_F by well over
//! 1 %; the Jones and exact Theodorsen answers, 0.6 % apart, are told apart by the separate
//! check against the independent V-g solution below), and loose enough not to tie the test to one
//! refinement scheme. Each number is also checked to the digits printed in §7
//! (|x − x_§7| ≤ 0.6e-4), and the flutter points against solutions computed here
//! independently (a V-g determinant solver, the steady coalescence) to 1e-7.

use bemrom::aeroelastic::flutter::FlutterPoint;
use bemrom::reference::theodorsen::{bessel_j0, bessel_j1, bessel_y0, bessel_y1, jones, theodorsen, JONES};
use bemrom::reference::typical_section::{analyze, SectionAero, SectionResult};
use bemrom::{Case, Config, Error, Purpose};
use faer::c64;
use std::f64::consts::PI;

/// Table 1 structure with r_α² given.
fn table1(r_alpha_sq: f64) -> Config {
    Config { r_alpha: r_alpha_sq.sqrt(), ..Config::default() }
}

/// 0.05, 0.10, …, 3.00.
fn sweep() -> Vec<f64> {
    (1..=60).map(|i| 0.05 * i as f64).collect()
}

/// The section of a configuration: its case (every error of the configuration), then
/// the analysis (the speeds' errors).
fn section(config: &Config, aero: SectionAero, speeds: &[f64]) -> bemrom::Result<SectionResult> {
    analyze(&Case::of_purpose(config, Purpose::Steady)?, aero, speeds)
}

fn run(config: &Config, aero: SectionAero, speeds: &[f64]) -> SectionResult {
    let case = Case::of_purpose(config, Purpose::Steady).expect("valid input");
    analyze(&case, aero, speeds).expect("valid input")
}

fn flutter(config: &Config, aero: SectionAero) -> FlutterPoint {
    run(config, aero, &sweep()).flutter.expect("flutter below U = 3")
}

fn assert_close(what: &str, got: f64, reference: f64, relative: f64) {
    let err = (got - reference).abs() / reference.abs();
    assert!(err <= relative, "{what}: got {got}, reference {reference}, relative error {err:.2e} > {relative:.1e}");
}

/// Both the 0.5 % tolerance and the printed digits of docs/method.md §7 (4 decimals).
fn assert_reference(what: &str, got: f64, reference: f64) {
    assert_close(what, got, reference, 5e-3);
    assert!((got - reference).abs() <= 0.6e-4, "{what}: got {got}, not {reference} to the printed digits");
}

// ---------------------------------------------------------------------------------------
// Bessel functions and C(k)
// ---------------------------------------------------------------------------------------

#[test]
fn bessel_functions_match_known_values() {
    // (x, J0, J1, Y0, Y1), 17 digits from 40-digit arithmetic (mpmath).
    let table = [
        (1.0, 0.7651976865579666, 0.4400505857449335, 0.08825696421567696, -0.7812128213002887),
        (5.0, -0.1775967713143383, -0.32757913759146523, -0.30851762524903376, 0.14786314339122683),
        (10.0, -0.24593576445134835, 0.04347274616886144, 0.055671167283599395, 0.24901542420695388),
        (0.1, 0.99750156206604, 0.049937526036242, -1.5342386513503667, -6.4589510947020266),
        (3.0, -0.26005195490193345, 0.3390589585259365, 0.3768500100127904, 0.3246744247918),
        (8.0, 0.1716508071375539, 0.23463634685391463, 0.22352148938756622, -0.1580604617312475),
        (20.0, 0.16702466434058316, 0.06683312417585005, 0.06264059680938383, -0.1655116143625213),
        (30.0, -0.08636798358104021, -0.11875106261662294, -0.11729573168666403, 0.08442557066174723),
        (100.0, 0.019985850304223122, -0.07714535201411216, -0.07724431336508315, -0.020372312002759792),
    ];
    for (x, j0, j1, y0, y1) in table {
        assert_close(&format!("J0({x})"), bessel_j0(x), j0, 1e-13);
        assert_close(&format!("J1({x})"), bessel_j1(x), j1, 1e-13);
        assert_close(&format!("Y0({x})"), bessel_y0(x), y0, 1e-13);
        assert_close(&format!("Y1({x})"), bessel_y1(x), y1, 1e-13);
    }
    // Parity, the origin, and the Wronskian J1 Y0 − J0 Y1 = 2/(πx) across all three methods.
    assert_eq!(bessel_j0(0.0), 1.0);
    assert_eq!(bessel_j1(0.0), 0.0);
    assert_eq!(bessel_j1(-2.5), -bessel_j1(2.5));
    assert_eq!(bessel_y0(0.0), f64::NEG_INFINITY);
    assert!(bessel_y1(-1.0).is_nan());
    for i in 1..400 {
        let x = 0.137 * i as f64;
        let w = bessel_j1(x) * bessel_y0(x) - bessel_j0(x) * bessel_y1(x);
        assert_close(&format!("Wronskian at {x}"), w, 2.0 / (PI * x), 1e-12);
    }
}

#[test]
fn theodorsen_function_matches_the_table() {
    // docs/method.md §7 (also bemrom::reference::analytic::THEODORSEN).
    let table = [
        (0.05, 0.909009, -0.130644),
        (0.1, 0.831924, -0.172302),
        (0.2, 0.727580, -0.188624),
        (0.5, 0.597936, -0.150710),
        (1.0, 0.539435, -0.100273),
    ];
    for (k, f, g) in table {
        let c = theodorsen(k);
        assert!((c.re - f).abs() <= 2e-6 && (c.im - g).abs() <= 2e-6, "C({k}) = {c}, table {f} {g}i");
    }
    assert_eq!(theodorsen(0.0), c64::new(1.0, 0.0));
    assert!((theodorsen(1e-12) - c64::new(1.0, 0.0)).norm() < 1e-10);
    assert!((theodorsen(1e4) - c64::new(0.5, 0.0)).norm() < 1e-4);
    assert_eq!(theodorsen(f64::INFINITY), c64::new(0.5, 0.0));
    assert_eq!(theodorsen(-0.3), theodorsen(0.3).conj());
}

#[test]
fn jones_approximation() {
    assert_eq!(JONES, [(0.165, 0.0455), (0.335, 0.3)]);
    assert_eq!(jones(0.0), c64::new(1.0, 0.0));
    assert!((jones(1e9) - c64::new(0.5, 0.0)).norm() < 1e-9);
    for i in 0..200 {
        let k = 10f64.powf(-3.0 + 5.0 * i as f64 / 200.0);
        let (cj, ct) = (jones(k), theodorsen(k));
        let ik = c64::new(0.0, k);
        let direct = c64::new(1.0, 0.0) - ik * 0.165 / (ik + 0.0455) - ik * 0.335 / (ik + 0.3);
        assert!((cj - direct).norm() < 1e-15);
        assert!((cj - ct).norm() / ct.norm() < 0.025, "Jones at k = {k}: {cj} vs {ct}");
    }
}

// ---------------------------------------------------------------------------------------
// Independent solutions, written here from the equations (not from the crate)
// ---------------------------------------------------------------------------------------

/// Structural mass, stiffness diagonal and the elastic-axis position of the section.
struct Structure {
    m: f64,
    s: f64,
    i: f64,
    kh: f64,
    ka: f64,
    a: f64,
}

fn structure(c: &Config) -> Structure {
    let m = PI * c.mass_ratio;
    let i = m * c.r_alpha * c.r_alpha;
    Structure { m, s: m * c.x_alpha, i, kh: m * c.sigma * c.sigma, ka: i, a: c.a }
}

/// Natural frequencies of det(diag(kh, ka) − ω²M) = 0, ascending.
fn natural_frequencies(m: [[f64; 2]; 2], kh: f64, ka: f64) -> [f64; 2] {
    let a = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let b = -(kh * m[1][1] + ka * m[0][0]);
    let c = kh * ka;
    let d = (b * b - 4.0 * a * c).sqrt();
    [((-b - d) / (2.0 * a)).sqrt(), ((-b + d) / (2.0 * a)).sqrt()]
}

/// V-g roots X = (1 + ig)/ω² of det(diag(kh, ka)X − M_s + [L; −M_ea]/ω²) = 0 for harmonic
/// motion at reduced frequency k with lift-deficiency C, from Theodorsen's L and M_ea
/// with d/dt = iω and U = ω/k (b = ρ = 1).
fn vg_roots(st: &Structure, k: f64, c: c64) -> [c64; 2] {
    let i = c64::new(0.0, 1.0);
    let a = st.a;
    // Q/ω² per unit h and per unit α: (iω h + Uα + (½ − a) iω α)/ω².
    let qh = i / k;
    let qa = c64::new(1.0 / (k * k), 0.0) + i * ((0.5 - a) / k);
    // L/ω² = π(−h + (i/k)α + aα) + 2πC Q/ω²
    let lh = -PI + c * qh * (2.0 * PI);
    let la = i * (PI / k) + PI * a + c * qa * (2.0 * PI);
    // M/ω² = π(−a h − i(½ − a)α/k + (⅛ + a²)α) + 2π(a + ½)C Q/ω²
    let mh = -PI * a + c * qh * (2.0 * PI * (a + 0.5));
    let ma = -i * (PI * (0.5 - a) / k) + PI * (0.125 + a * a) + c * qa * (2.0 * PI * (a + 0.5));
    // Rows: plunge  (kh X − m) h − S α + L = 0;  pitch  −S h + (ka X − I) α − M = 0.
    let a00 = lh - st.m;
    let a01 = la - st.s;
    let a10 = -mh - st.s;
    let a11 = -ma - st.i;
    let c2 = c64::new(st.kh * st.ka, 0.0);
    let c1 = a11 * st.kh + a00 * st.ka;
    let c0 = a00 * a11 - a01 * a10;
    let d = (c1 * c1 - c2 * c0 * 4.0).sqrt();
    [(-c1 + d) / (c2 * 2.0), (-c1 - d) / (c2 * 2.0)]
}

/// The lowest neutral point (g = 0) of the V-g solution with lift deficiency `lift`, by a
/// scan in k from 5 down to 0.01 and bisection in k: (U, ω).
fn vg_flutter(config: &Config, lift: fn(f64) -> c64) -> (f64, f64) {
    let st = structure(config);
    let n = 3000;
    let ks: Vec<f64> = (0..=n).map(|j| 5.0 * (0.01f64 / 5.0).powf(j as f64 / n as f64)).collect();
    let mut prev = vg_roots(&st, ks[0], lift(ks[0]));
    let mut best: Option<(f64, f64)> = None;
    for w in ks.windows(2) {
        let now_raw = vg_roots(&st, w[1], lift(w[1]));
        // Pair by nearness to the previous k's roots.
        let now = if (now_raw[0] - prev[0]).norm() + (now_raw[1] - prev[1]).norm()
            <= (now_raw[1] - prev[0]).norm() + (now_raw[0] - prev[1]).norm()
        {
            now_raw
        } else {
            [now_raw[1], now_raw[0]]
        };
        for r in 0..2 {
            if prev[r].im.signum() != now[r].im.signum() && prev[r].re > 0.0 && now[r].re > 0.0 {
                let (mut k_hi, mut k_lo) = (w[0], w[1]);
                let (mut x_hi, mut x_lo) = (prev[r], now[r]);
                for _ in 0..100 {
                    let k_mid = 0.5 * (k_hi + k_lo);
                    let roots = vg_roots(&st, k_mid, lift(k_mid));
                    let x = if (roots[0] - x_hi).norm().min((roots[0] - x_lo).norm())
                        < (roots[1] - x_hi).norm().min((roots[1] - x_lo).norm())
                    {
                        roots[0]
                    } else {
                        roots[1]
                    };
                    if x.im.signum() == x_hi.im.signum() {
                        (k_hi, x_hi) = (k_mid, x);
                    } else {
                        (k_lo, x_lo) = (k_mid, x);
                    }
                }
                let omega = 1.0 / x_hi.re.sqrt();
                let u = omega / k_hi;
                if best.is_none_or(|b| u < b.0) {
                    best = Some((u, omega));
                }
            }
        }
        prev = now;
    }
    best.expect("a neutral point")
}

/// Steady-aerodynamics flutter: the coalescence of the two roots Ω = ω² of
/// det(K_s + U²K_a − ΩM_s) = 0, K_a = 2π[[0, 1], [0, −(½ + a)]], by bisection on the
/// discriminant in U: (U, ω).
fn steady_flutter(config: &Config) -> (f64, f64) {
    let st = structure(config);
    let coefficients = |u: f64| {
        let q = 2.0 * PI * u * u;
        // det([[kh − Ωm, q − ΩS], [−ΩS, ka − q(½ + a) − ΩI]])
        let ka_eff = st.ka - q * (0.5 + st.a);
        let a2 = st.m * st.i - st.s * st.s;
        let a1 = -(st.kh * st.i + ka_eff * st.m) + q * st.s;
        let a0 = st.kh * ka_eff;
        (a2, a1, a0)
    };
    let disc = |u: f64| {
        let (a2, a1, a0) = coefficients(u);
        a1 * a1 - 4.0 * a2 * a0
    };
    let (mut lo, mut hi) = (0.0, 0.0);
    let mut u = 0.0;
    while disc(u) > 0.0 {
        lo = u;
        u += 0.01;
        hi = u;
        assert!(u < 10.0, "no coalescence");
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if disc(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (a2, a1, _) = coefficients(lo);
    (lo, (-a1 / (2.0 * a2)).sqrt())
}

// ---------------------------------------------------------------------------------------
// The docs/method.md §7 reference numbers
// ---------------------------------------------------------------------------------------

/// (r_α², aero, U_F, ω_F) from docs/method.md §7.
const FLUTTER_REFERENCE: [(f64, SectionAero, f64, f64); 6] = [
    (0.25, SectionAero::Theodorsen, 2.2162, 0.6540),
    (0.24, SectionAero::Theodorsen, 2.1839, 0.6490),
    (0.25, SectionAero::Jones, 2.2025, 0.6495),
    (0.24, SectionAero::Jones, 2.1704, 0.6443),
    (0.25, SectionAero::Steady, 1.8791, 0.5567),
    (0.24, SectionAero::Steady, 1.8425, 0.5568),
];

#[test]
fn flutter_matches_design_reference() {
    for (r2, aero, u_ref, w_ref) in FLUTTER_REFERENCE {
        let f = flutter(&table1(r2), aero);
        let what = format!("{aero:?}, r_alpha^2 = {r2}");
        assert_reference(&format!("{what}: U_F"), f.speed, u_ref);
        assert_reference(&format!("{what}: omega_F"), f.frequency, w_ref);
        assert!((f.reduced_frequency - f.frequency / f.speed).abs() < 1e-15);
        // Table 1 flutters in the torsion-like branch (for the steady model the two
        // branches coalesce and either may be the one reported).
        if aero != SectionAero::Steady {
            assert_eq!(f.branch, 2, "{what}: the torsion-like branch, mode 2");
        }
    }
}

#[test]
fn divergence_matches_design_reference() {
    for (r2, u_ref) in [(0.25, 2.8868), (0.24, 2.8284)] {
        let c = table1(r2);
        let exact = c.r_alpha * (c.mass_ratio / (1.0 + 2.0 * c.a)).sqrt();
        for aero in [SectionAero::Theodorsen, SectionAero::Jones, SectionAero::Steady] {
            let d = run(&c, aero, &[1.0]).divergence.expect("1 + 2a > 0");
            assert_reference(&format!("divergence, {aero:?}, r_alpha^2 = {r2}"), d, u_ref);
            assert!((d - exact).abs() < 1e-14 * exact);
        }
    }
    // Elastic axis at or ahead of the quarter chord: no divergence.
    for a in [-0.5, -0.6] {
        let c = Config { a, ..Config::default() };
        assert_eq!(run(&c, SectionAero::Steady, &[1.0]).divergence, None);
    }
}

#[test]
fn flutter_matches_independent_solutions() {
    // The exact Theodorsen point is the V-g solution at g = 0; the Jones P-method's is the
    // V-g solution with C replaced by Jones' C(k) (the lag states are exact at p = iω); the
    // steady model's is the coalescence of its two frequencies.
    let mut configs = vec![table1(0.25), table1(0.24)];
    configs.push(Config { sigma: 0.2, a: -0.4, x_alpha: 0.2, mass_ratio: 10.0, r_alpha: 0.5, ..Config::default() });
    configs.push(Config { sigma: 0.6, a: 0.1, x_alpha: 0.05, mass_ratio: 50.0, r_alpha: 0.45, ..Config::default() });
    configs.push(Config { sigma: 0.3, a: -0.6, x_alpha: 0.25, mass_ratio: 5.0, r_alpha: 0.55, ..Config::default() });
    let speeds: Vec<f64> = (1..=100).map(|i| 0.06 * i as f64).collect();
    for c in &configs {
        for (aero, (u, w)) in [
            (SectionAero::Theodorsen, vg_flutter(c, theodorsen)),
            (SectionAero::Jones, vg_flutter(c, jones)),
            (SectionAero::Steady, steady_flutter(c)),
        ] {
            let f = run(c, aero, &speeds).flutter.unwrap_or_else(|| panic!("{aero:?} {c:?}: no flutter"));
            let what = format!("{aero:?} (sigma {}, a {}, x {}, mu {})", c.sigma, c.a, c.x_alpha, c.mass_ratio);
            assert_close(&format!("{what}: U_F"), f.speed, u, 1e-7);
            assert_close(&format!("{what}: omega_F"), f.frequency, w, 1e-7);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Branches
// ---------------------------------------------------------------------------------------

#[test]
fn branches_start_at_the_natural_frequencies() {
    // At U → 0 the aerodynamic damping and stiffness vanish. The steady model has no
    // apparent mass, so its branches start at the in-vacuo coupled frequencies of the 2-DOF
    // section; Theodorsen's and Jones' loads keep the apparent mass of the fluid,
    // π[[1, −a], [−a, ⅛ + a²]] (still air), so theirs start at the "wet" frequencies, about
    // 1/(2μ̃) lower — not the in-vacuo ones.
    for r2 in [0.25, 0.24] {
        let c = table1(r2);
        let st = structure(&c);
        let m_s = [[st.m, st.s], [st.s, st.i]];
        let a = c.a;
        let m_wet = [[st.m + PI, st.s - PI * a], [st.s - PI * a, st.i + PI * (0.125 + a * a)]];
        let vacuo = natural_frequencies(m_s, st.kh, st.ka);
        let wet = natural_frequencies(m_wet, st.kh, st.ka);
        assert!(vacuo[0] < c.sigma && c.sigma < vacuo[1] && vacuo[0] > 0.99 * c.sigma);
        let speeds = [1e-5, 2e-5];
        for aero in [SectionAero::Theodorsen, SectionAero::Jones, SectionAero::Steady] {
            let r = run(&c, aero, &speeds);
            let expected = if aero == SectionAero::Steady { vacuo } else { wet };
            for b in 0..2 {
                let what = format!("{aero:?}, r_alpha^2 = {r2}, branch {b}");
                assert_close(&what, r.branches[b].frequency[0], expected[b], 1e-6);
                assert!(r.branches[b].damping[0].abs() < 1e-4, "{what}: damping {}", r.branches[b].damping[0]);
                assert_eq!(r.branches[b].speed, speeds.to_vec());
                if aero != SectionAero::Steady {
                    // Apparent mass lowers the frequencies by more than 1 %.
                    assert!(r.branches[b].frequency[0] < 0.99 * vacuo[b], "{what}");
                }
            }
        }
    }
}

#[test]
fn branches_are_followed_through_flutter() {
    let c = table1(0.25);
    let speeds = sweep();
    for aero in [SectionAero::Theodorsen, SectionAero::Jones, SectionAero::Steady] {
        let r = run(&c, aero, &speeds);
        let f = r.flutter.expect("flutter below 3");
        assert_eq!(r.branches.len(), 2);
        for b in &r.branches {
            assert_eq!(b.damping.len(), speeds.len());
            assert_eq!(b.frequency.len(), speeds.len());
            assert!(b.converged.iter().all(|&x| x), "{aero:?}: a p-k point did not converge");
        }
        // No branch is unstable below U_F; the fluttering one is just above.
        let tol = 1e-9;
        for (j, &u) in speeds.iter().enumerate() {
            let max_re = r.branches[0].damping[j].max(r.branches[1].damping[j]);
            if u < f.speed {
                assert!(max_re <= tol, "{aero:?}: unstable at U = {u} below U_F = {}", f.speed);
            } else {
                assert!(r.branches[f.branch - 1].damping[j] > tol, "{aero:?}: stable at U = {u} above U_F");
            }
        }
        if aero != SectionAero::Steady {
            // Followed, not sorted: the torsion-like branch (mode 2, from ω ≈ 1) is the one
            // that flutters, and its frequency falls steadily towards the bending branch's
            // without a jump.
            assert_eq!(f.branch, 2);
            assert_eq!((r.branches[0].mode, r.branches[1].mode), (1, 2));
            assert!(r.branches[1].frequency[0] > 0.95 && r.branches[0].frequency[0] < 0.45);
            for b in &r.branches {
                for j in 1..speeds.len() {
                    assert!((b.frequency[j] - b.frequency[j - 1]).abs() < 0.1, "{aero:?}: jump at U = {}", speeds[j]);
                }
            }
        }
    }
}

#[test]
fn flutter_is_found_from_zero_speed_and_only_up_to_the_last_speed() {
    let c = table1(0.25);
    // Speeds entirely below the flutter speed: no flutter.
    let low: Vec<f64> = (1..=36).map(|i| 0.05 * i as f64).collect();
    for aero in [SectionAero::Theodorsen, SectionAero::Jones, SectionAero::Steady] {
        let r = run(&c, aero, &low);
        assert!(r.flutter.is_none(), "{aero:?}: {:?}", r.flutter);
        assert!(r.divergence.is_some());
    }
    // Speeds entirely above it: the path from U = 0 still finds it.
    let f = run(&c, SectionAero::Theodorsen, &[2.5, 2.6]).flutter.expect("flutter below 2.5");
    assert_close("U_F from a range above it", f.speed, flutter(&c, SectionAero::Theodorsen).speed, 1e-9);
}

#[test]
fn bad_input_is_refused_with_the_parameter_named() {
    let c = Config::default();
    let cases: [&[f64]; 6] = [&[], &[1.0, 1.0], &[1.0, 0.5], &[0.5, f64::NAN], &[0.0, 1.0], &[1.0, f64::INFINITY]];
    for speeds in cases {
        let e = section(&c, SectionAero::Theodorsen, speeds).expect_err("bad speeds");
        assert_eq!(e.parameter(), Some("speeds"), "{speeds:?}: {e}");
        assert!(e.to_string().contains("speeds"));
    }
    let bad = Config { mass_ratio: f64::NAN, ..Config::default() };
    let e = section(&bad, SectionAero::Jones, &[1.0]).expect_err("NaN mass ratio");
    assert_eq!(e.parameter(), Some("mass_ratio"));
    let bad = Config { r_alpha: 0.05, ..Config::default() };
    assert!(matches!(section(&bad, SectionAero::Steady, &[1.0]), Err(Error::InvalidParameter { name: "r_alpha", .. })));
    assert_eq!(SectionAero::parse("jones").unwrap(), SectionAero::Jones);
    assert_eq!(SectionAero::parse("nope").unwrap_err().parameter(), Some("aero"));
}
