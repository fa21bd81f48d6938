//! The plunge–pitch–flap typical section (docs/method.md §7): Theodorsen's three-degree-
//! of-freedom section of NACA Rep. 496 with the flap free on its hinge spring.
//!
//! Tolerances. Against the solutions written here from Theodorsen's equations (a V-g
//! determinant solver for the exact and the Jones C(k), the steady coalescence), to 1e-7
//! as the plunge–pitch section's (the crate refines U_F to 1e-10; the V-g bisection in k
//! is exact to round-off; 1e-7 leaves room for the conditioning of a 3 × 3 determinant).

use bemrom::config::{Flap, FlapHinge};
use bemrom::reference::flap_theory::FlapFunctions;
use bemrom::reference::theodorsen::{jones, theodorsen};
use bemrom::reference::typical_section::{analyze, SectionAero, SectionResult};
use bemrom::{Case, Config, Purpose};
use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use std::f64::consts::PI;

const AEROS: [SectionAero; 3] = [SectionAero::Theodorsen, SectionAero::Jones, SectionAero::Steady];

/// Table 1 with the default flap (c_f 0.2, ω_β/ω_θ 1.5, x_β 0.0125, r_β 0.0346) changed by
/// `f`.
fn with_flap(f: impl FnOnce(&mut Flap)) -> Config {
    let mut c = Config { flap: Flap { chord_fraction: 0.2, ..Flap::default() }, ..Config::default() };
    f(&mut c.flap);
    c
}

fn run(config: &Config, aero: SectionAero, speeds: &[f64]) -> SectionResult {
    let case = Case::of_purpose(config, Purpose::Steady).expect("valid input");
    analyze(&case, aero, speeds).expect("valid input")
}

/// 0.05, 0.10, …, 5.00.
fn sweep() -> Vec<f64> {
    (1..=100).map(|i| 0.05 * i as f64).collect()
}

fn assert_close(what: &str, got: f64, reference: f64, relative: f64) {
    let err = (got - reference).abs() / reference.abs();
    assert!(err <= relative, "{what}: got {got}, reference {reference}, relative error {err:.2e} > {relative:.1e}");
}

// ---------------------------------------------------------------------------------------
// Independent solutions, written here from Theodorsen's equations (not from the crate's
// matrices): b = ρ = ω_θ = 1, q = (h down, α nose-up, β trailing edge down)
// ---------------------------------------------------------------------------------------

/// Structural mass matrix and the springs.
fn structure(c: &Config) -> ([[f64; 3]; 3], [f64; 3]) {
    let m = PI * c.mass_ratio;
    let (s_a, i_a) = (m * c.x_alpha, m * c.r_alpha * c.r_alpha);
    let f = &c.flap;
    let (s_b, i_b) = (m * f.unbalance, m * f.gyration * f.gyration);
    let cross = i_b + (f.hinge_position() - c.a) * s_b;
    let mass = [[m, s_a, s_b], [s_a, i_a, cross], [s_b, cross, i_b]];
    let k = [m * c.sigma * c.sigma, i_a, i_b * f.frequency_ratio * f.frequency_ratio];
    (mass, k)
}

/// The aerodynamic generalised forces over ω² for harmonic motion at reduced frequency k
/// (U = ω/k) with lift deficiency C, column j the loads of a unit q_j: rows −L, M_α, M_β
/// (the forces on the right-hand side of the equations of motion).
fn loads_over_omega_sq(c: &Config, k: f64, lift: c64) -> [[c64; 3]; 3] {
    let t = FlapFunctions::new(c.flap.hinge_position(), c.a);
    let (a, cc) = (c.a, c.flap.hinge_position());
    let i = c64::new(0.0, 1.0);
    let re = |x: f64| c64::new(x, 0.0);
    // Per unit amplitude and over ω²: d/dt → iω, so ḧ/ω² = −h, Uḣ/ω² = (i/k)h, U²/ω² = 1/k².
    let (acc, vel, stat) = (re(-1.0), i / k, re(1.0 / (k * k)));
    let mut out = [[c64::new(0.0, 0.0); 3]; 3];
    for j in 0..3 {
        let (h, al, be) = (re((j == 0) as u8 as f64), re((j == 1) as u8 as f64), re((j == 2) as u8 as f64));
        // 2πU C Q/ω², Q = ḣ + Uα + (½ − a)α̇ + (T₁₀/π)Uβ + (T₁₁/2π)β̇.
        let q = vel * h + stat * al + vel * (0.5 - a) * al + stat * (t.t10 / PI) * be + vel * (t.t11 / (2.0 * PI)) * be;
        let circ = lift * q * (2.0 * PI);
        let lift_nc = (acc * h + vel * al - acc * a * al) * PI - vel * t.t4 * be - acc * t.t1 * be;
        let l = lift_nc + circ;
        let m_nc = -(vel * (PI * (0.5 - a)) * al + acc * (PI * (0.125 + a * a)) * al - acc * (PI * a) * h
            + stat * (t.t4 + t.t10) * be
            + vel * (t.t1 - t.t8 - (cc - a) * t.t4 + 0.5 * t.t11) * be
            - acc * (t.t7 + (cc - a) * t.t1) * be);
        let m_a = m_nc + circ * (a + 0.5);
        let mb_nc = -(vel * (-2.0 * t.t9 - t.t1 + t.t4 * (a - 0.5)) * al
            + acc * (2.0 * t.t13) * al
            + stat * ((t.t5 - t.t4 * t.t10) / PI) * be
            - vel * (t.t4 * t.t11 / (2.0 * PI)) * be
            - acc * (t.t3 / PI) * be
            - acc * t.t1 * h);
        let m_b = mb_nc - circ * (t.t12 / (2.0 * PI));
        out[0][j] = -l;
        out[1][j] = m_a;
        out[2][j] = m_b;
    }
    out
}

/// The three V-g roots X = (1 + ig)/ω² of det(X K − M_s − F(k)/ω²) = 0 (F the loads at
/// reduced frequency k with lift deficiency C).
fn vg_roots(c: &Config, k: f64, lift: c64) -> Vec<c64> {
    let (mass, springs) = structure(c);
    let f = loads_over_omega_sq(c, k, lift);
    let a = Mat::<c64>::from_fn(3, 3, |r, col| (c64::new(mass[r][col], 0.0) + f[r][col]) / springs[r]);
    a.eigenvalues().expect("3 × 3 eigenvalues")
}

/// The lowest neutral point (g = 0, ω real) of the V-g solution, by a scan in k from
/// 1000 down to 0.005 (the roots paired by the cheapest of the 3! assignments) and
/// bisection in k: (U, ω). The scan reaches k = 1000 (U ≈ 0.001ω): a free flap can make
/// a branch neutral at a very low speed (below).
fn vg_flutter(c: &Config, lift: fn(f64) -> c64) -> Option<(f64, f64)> {
    let n = 12000;
    let ks: Vec<f64> = (0..=n).map(|j| 1000.0 * (0.005f64 / 1000.0).powf(j as f64 / n as f64)).collect();
    let pair = |prev: &[c64], now: Vec<c64>| -> Vec<c64> {
        let perms = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
        let best = perms
            .iter()
            .min_by(|x, y| {
                let cost = |p: &[usize; 3]| (0..3).map(|r| (now[p[r]] - prev[r]).norm()).sum::<f64>();
                cost(x).total_cmp(&cost(y))
            })
            .expect("six");
        best.iter().map(|&j| now[j]).collect()
    };
    let mut prev = vg_roots(c, ks[0], lift(ks[0]));
    let mut best: Option<(f64, f64)> = None;
    for w in ks.windows(2) {
        let now = pair(&prev, vg_roots(c, w[1], lift(w[1])));
        for r in 0..3 {
            if prev[r].im.signum() != now[r].im.signum() && prev[r].re > 0.0 && now[r].re > 0.0 {
                let (mut k_hi, mut k_lo) = (w[0], w[1]);
                let (mut x_hi, mut x_lo) = (prev[r], now[r]);
                for _ in 0..100 {
                    let k_mid = 0.5 * (k_hi + k_lo);
                    let roots = vg_roots(c, k_mid, lift(k_mid));
                    let x = *roots
                        .iter()
                        .min_by(|p, q| {
                            let d = |z: &c64| (*z - x_hi).norm().min((*z - x_lo).norm());
                            d(p).total_cmp(&d(q))
                        })
                        .expect("three");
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
    best
}

/// The steady loads per U² (C = 1, no motion), column j those of a unit q_j: rows −L,
/// M_α, M_β (L = 2πU²(α + T₁₀β/π) at the quarter chord, the flap's camber moments).
fn static_loads(c: &Config) -> [[f64; 3]; 3] {
    let t = FlapFunctions::new(c.flap.hinge_position(), c.a);
    let a = c.a;
    // The angle the circulation sees per unit α and β.
    let angle = [0.0, 1.0, t.t10 / PI];
    let mut out = [[0.0; 3]; 3];
    for j in 0..3 {
        let beta = (j == 2) as u8 as f64;
        let lift = 2.0 * PI * angle[j];
        out[0][j] = -lift;
        out[1][j] = -(t.t4 + t.t10) * beta + (a + 0.5) * lift;
        out[2][j] = -(t.t5 - t.t4 * t.t10) / PI * beta - t.t12 / (2.0 * PI) * lift;
    }
    out
}

fn det3<T: Copy + std::ops::Mul<Output = T> + std::ops::Sub<Output = T> + std::ops::Add<Output = T>>(
    m: &[[T; 3]; 3],
) -> T {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// |det D| over the product of D's row norms: 0 for a singular D, at most 1.
fn relative_det(d: &[[c64; 3]; 3]) -> f64 {
    let rows: f64 = d.iter().map(|r| r.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()).product();
    det3(d).norm() / rows
}

/// The flutter matrix K − ω²M_s − F(ω, U) of harmonic motion (C(k) given by `lift`), or
/// for the steady model K − ω²M_s − U²F_steady.
fn flutter_matrix(c: &Config, aero: SectionAero, u: f64, omega: f64) -> [[c64; 3]; 3] {
    let (mass, springs) = structure(c);
    let k = omega / u;
    let loads: [[c64; 3]; 3] = match aero {
        SectionAero::Theodorsen => loads_over_omega_sq(c, k, theodorsen(k)).map(|r| r.map(|z| z * omega * omega)),
        SectionAero::Jones => loads_over_omega_sq(c, k, jones(k)).map(|r| r.map(|z| z * omega * omega)),
        SectionAero::Steady => static_loads(c).map(|r| r.map(|x| c64::new(x * u * u, 0.0))),
    };
    std::array::from_fn(|r| {
        std::array::from_fn(|col| {
            let diag = if r == col { springs[r] } else { 0.0 };
            c64::new(diag - omega * omega * mass[r][col], 0.0) - loads[r][col]
        })
    })
}

/// The configurations of the checks: Table 1 with flaps over the hinge's frequency and
/// unbalance, and three other sections.
fn configs() -> Vec<Config> {
    let mut out = Vec::new();
    for w in [0.5, 1.0, 1.5, 3.0] {
        for xb in [-0.01, 0.0, 0.005, 0.0125] {
            out.push(with_flap(|f| {
                f.frequency_ratio = w;
                f.unbalance = xb;
            }));
        }
    }
    let flap = |chord_fraction, frequency_ratio, unbalance, gyration| Flap {
        chord_fraction,
        frequency_ratio,
        unbalance,
        gyration,
        ..Flap::default()
    };
    out.push(Config {
        sigma: 0.2,
        a: -0.4,
        x_alpha: 0.2,
        mass_ratio: 10.0,
        r_alpha: 0.5,
        flap: flap(0.2, 0.8, 0.01, 0.05),
        ..Config::default()
    });
    out.push(Config {
        sigma: 0.6,
        a: 0.1,
        x_alpha: 0.05,
        mass_ratio: 50.0,
        r_alpha: 0.45,
        flap: flap(0.3, 2.0, 0.0, 0.06),
        ..Config::default()
    });
    out.push(Config {
        sigma: 0.3,
        a: -0.6,
        x_alpha: 0.25,
        mass_ratio: 5.0,
        r_alpha: 0.55,
        flap: flap(0.15, 1.2, -0.003, 0.03),
        ..Config::default()
    });
    out
}

fn describe(c: &Config) -> String {
    let f = &c.flap;
    format!(
        "σ {} a {} x_α {} μ̃ {}, c_f {} ω_β {} x_β {} r_β {}",
        c.sigma, c.a, c.x_alpha, c.mass_ratio, f.chord_fraction, f.frequency_ratio, f.unbalance, f.gyration
    )
}

// ---------------------------------------------------------------------------------------
// (a) A locked or absent flap is the plunge–pitch section
// ---------------------------------------------------------------------------------------

#[test]
fn a_locked_or_absent_flap_is_the_plunge_pitch_section_bit_for_bit() {
    // docs/method.md §7, Table 1 (tests/typical_section.rs checks them in full).
    let table1 = [
        (SectionAero::Theodorsen, 2.2162, 0.6540),
        (SectionAero::Jones, 2.2025, 0.6495),
        (SectionAero::Steady, 1.8791, 0.5567),
    ];
    let plain = Config::default();
    let locked = with_flap(|f| f.hinge = FlapHinge::Locked);
    let absent = Config {
        flap: Flap { chord_fraction: 0.0, frequency_ratio: 0.7, unbalance: -0.01, ..Flap::default() },
        ..Config::default()
    };
    assert!(!locked.flap.is_free() && !absent.flap.is_free());
    for (aero, u, w) in table1 {
        let r = run(&plain, aero, &sweep());
        assert_eq!(run(&locked, aero, &sweep()), r, "{aero:?}: locked");
        assert_eq!(run(&absent, aero, &sweep()), r, "{aero:?}: c_f = 0");
        assert_eq!((r.branches.len(), r.flap_branch), (2, None));
        let f = r.flutter.expect("Table 1 flutters");
        assert!((f.speed - u).abs() <= 0.6e-4 && (f.frequency - w).abs() <= 0.6e-4, "{aero:?}: {f:?}");
    }
}

// ---------------------------------------------------------------------------------------
// (b) A stiff hinge tends to the locked flap
// ---------------------------------------------------------------------------------------

#[test]
fn a_stiff_hinge_tends_to_the_plunge_pitch_section() {
    // On a spring of ω_β ≫ ω_F the flap follows the wing quasi-statically, β = O(ω²/ω_β²)
    // of the wing's motion, and U_F approaches the locked (plunge–pitch) value as
    // (ω_θ/ω_β)²: measured (U_F/U_F,2 − 1) = 1.52e-5 (Theodorsen), 1.22e-5 (Jones),
    // −6.49e-5 (steady) at ω_β/ω_θ = 100, and 11.1 times that at 30 ((100/30)² = 11.1).
    // The tolerances: the limit itself (|error| ≤ 1e-4 at 100) and the rate (the ratio
    // within 10 % of 11.1).
    for aero in AEROS {
        let locked = run(&Config::default(), aero, &sweep()).flutter.expect("Table 1 flutters").speed;
        let error = |w: f64| {
            let f = run(&with_flap(|f| f.frequency_ratio = w), aero, &sweep()).flutter.expect("flutter");
            f.speed / locked - 1.0
        };
        let (e30, e100) = (error(30.0), error(100.0));
        assert!(e100.abs() <= 1e-4, "{aero:?}: U_F at ω_β = 100 is {e100:.2e} off the locked flap's");
        let ratio = e30 / e100;
        let expected = (100.0f64 / 30.0).powi(2);
        assert!((ratio / expected - 1.0).abs() < 0.1, "{aero:?}: errors {e30:.3e}, {e100:.3e}: not as 1/ω_β²");
    }
}

// ---------------------------------------------------------------------------------------
// (c) The flutter point against solutions written here
// ---------------------------------------------------------------------------------------

#[test]
fn the_flutter_determinant_vanishes_at_the_reported_point() {
    // |det| over the product of the row norms: 0 at a singular matrix, ~1 far from one.
    // U_F is refined to 1e-10; the residual is linear in the error of (U, ω) at a
    // simple root (Theodorsen, Jones) and quadratic at the steady model's double root.
    for c in configs() {
        for aero in AEROS {
            let f = run(&c, aero, &sweep()).flutter.unwrap_or_else(|| panic!("{aero:?} {}: no flutter", describe(&c)));
            let residual = relative_det(&flutter_matrix(&c, aero, f.speed, f.frequency));
            assert!(residual < 1e-8, "{aero:?} {}: residual {residual:.2e} at {f:?}", describe(&c));
            // And not singular away from it.
            let off = relative_det(&flutter_matrix(&c, aero, 1.01 * f.speed, f.frequency));
            assert!(off > 1e3 * residual.max(1e-12), "{aero:?} {}: {off:.2e} at 1.01 U_F", describe(&c));
        }
    }
}

#[test]
fn flutter_is_the_lowest_neutral_point_of_the_v_g_solution() {
    // The exact Theodorsen point is the V-g solution at g = 0; the Jones P-method's is
    // the V-g solution with Jones' C(k) (the lag states are exact at p = iω).
    for c in configs() {
        for (aero, lift) in [(SectionAero::Theodorsen, theodorsen as fn(f64) -> c64), (SectionAero::Jones, jones)] {
            let r = run(&c, aero, &sweep());
            let f = r.flutter.unwrap_or_else(|| panic!("{aero:?} {}: no flutter", describe(&c)));
            let (u, w) = vg_flutter(&c, lift).expect("a neutral point");
            let what = format!("{aero:?} {}", describe(&c));
            assert_close(&format!("{what}: U_F"), f.speed, u, 1e-7);
            assert_close(&format!("{what}: ω_F"), f.frequency, w, 1e-7);
            // No branch is unstable below U_F; the fluttering one is just above it.
            for (j, &s) in r.branches[0].speed.iter().enumerate() {
                let max_re = r.branches.iter().map(|b| b.damping[j]).fold(f64::NEG_INFINITY, f64::max);
                if s < f.speed {
                    assert!(max_re <= 1e-9, "{what}: unstable at U = {s} below U_F = {}", f.speed);
                } else {
                    assert!(r.branches[f.branch - 1].damping[j] > 0.0, "{what}: stable at U = {s} above U_F");
                    break;
                }
            }
        }
    }
}

#[test]
fn steady_flutter_is_a_coalescence() {
    // The steady model's roots Ω = ω² of det(K − U²F_steady − ΩM_s) = 0 are real below
    // U_F and a complex pair just above it.
    for c in configs() {
        let f = run(&c, SectionAero::Steady, &sweep()).flutter.expect("steady flutter");
        let (mass, springs) = structure(&c);
        let loads = static_loads(&c);
        let roots = |u: f64| {
            // M_s⁻¹(K − U²F): its eigenvalues are the Ω.
            let k =
                Mat::<f64>::from_fn(3, 3, |r, col| (if r == col { springs[r] } else { 0.0 }) - u * u * loads[r][col]);
            let m = Mat::<f64>::from_fn(3, 3, |r, col| mass[r][col]);
            let a = m.partial_piv_lu().solve(&k);
            a.eigenvalues().expect("3 × 3 eigenvalues")
        };
        let complex = |u: f64| roots(u).iter().filter(|z| z.im.abs() > 1e-9 * z.norm()).count();
        let what = describe(&c);
        assert_eq!(complex(f.speed * (1.0 - 1e-7)), 0, "{what}: complex roots below U_F = {}", f.speed);
        assert_eq!(complex(f.speed * (1.0 + 1e-6)), 2, "{what}: no complex pair above U_F = {}", f.speed);
    }
}

#[test]
fn a_branch_nearly_undamped_at_high_k_can_be_neutral_at_a_very_low_speed() {
    // As U → 0 at fixed ω (k → ∞, C → ½) the aerodynamic damping is U times a symmetric
    // part of rank one (the shed wake's), so a mode nearly orthogonal to it has damping
    // O(U³) of either sign. On this section the torsion-like branch's is −8.6e-6 U +
    // O(U³): neutral at U = 0.0088 (k ≈ 130), by p-k, the Jones P-method and V-g alike.
    // There dRe λ/dU ≈ 1.7e-5 only, so the instability threshold Re λ > 1e-12|λ| moves U_F
    // by ~6e-8 (7e-6 of it): the tolerance is 2e-5.
    let c = Config {
        sigma: 0.2,
        a: -0.4,
        x_alpha: 0.2,
        mass_ratio: 10.0,
        r_alpha: 0.5,
        flap: Flap { chord_fraction: 0.2, frequency_ratio: 0.8, unbalance: 0.004, gyration: 0.05, ..Flap::default() },
        ..Config::default()
    };
    for (aero, lift) in [(SectionAero::Theodorsen, theodorsen as fn(f64) -> c64), (SectionAero::Jones, jones)] {
        let f = run(&c, aero, &sweep()).flutter.expect("flutter");
        let (u, w) = vg_flutter(&c, lift).expect("a neutral point");
        assert!(u < 0.01 && f.branch == 2, "{aero:?}: {f:?}");
        assert_close(&format!("{aero:?}: U_F"), f.speed, u, 2e-5);
        assert_close(&format!("{aero:?}: ω_F"), f.frequency, w, 1e-7);
    }
}

#[test]
fn a_branch_past_a_fold_of_the_p_k_equations_keeps_a_root_of_its_own() {
    // ω_β/ω_θ = 1, x_β = 0.015 (and 0.0175): the heavily damped torsion–flap branch meets
    // a fold of the p-k equations near U = 2.31 (Re p ≈ −0.18), where Newton's method
    // finds the bending branch's root. No two branches may then share a root (which
    // also made every later step the smallest one); the flutter point, on the bending
    // branch, is the independent computation's.
    for (xb, u_ref) in [(0.015, 2.5213), (0.0175, 2.7660)] {
        let c = with_flap(|f| {
            f.frequency_ratio = 1.0;
            f.unbalance = xb;
        });
        let r = run(&c, SectionAero::Theodorsen, &sweep());
        for j in 0..r.branches[0].speed.len() {
            for (a, b) in [(0, 1), (0, 2), (1, 2)] {
                let (x, y) = (&r.branches[a], &r.branches[b]);
                let gap = (x.damping[j] - y.damping[j]).abs() + (x.frequency[j] - y.frequency[j]).abs();
                assert!(gap > 1e-6, "x_β {xb}: branches {} and {} share a root at U = {}", a + 1, b + 1, x.speed[j]);
            }
        }
        let f = r.flutter.expect("flutter");
        assert!((f.speed - u_ref).abs() <= 0.6e-4, "x_β {xb}: {f:?}");
    }
}

// ---------------------------------------------------------------------------------------
// Divergence, the branches' start and labels
// ---------------------------------------------------------------------------------------

#[test]
fn divergence_is_where_the_static_stiffness_is_singular() {
    // det(K − U²F_steady) changes sign at U_D and not below it; the same for every model
    // (C(0) = 1).
    for c in configs() {
        let (_, springs) = structure(&c);
        let loads = static_loads(&c);
        let det = |u: f64| {
            let m: [[f64; 3]; 3] = std::array::from_fn(|r| {
                std::array::from_fn(|col| (if r == col { springs[r] } else { 0.0 }) - u * u * loads[r][col])
            });
            det3(&m)
        };
        let d = run(&c, SectionAero::Theodorsen, &[1.0]).divergence;
        for aero in [SectionAero::Jones, SectionAero::Steady] {
            assert_eq!(run(&c, aero, &[1.0]).divergence, d, "{aero:?} {}", describe(&c));
        }
        let what = describe(&c);
        let first_sign_change = (1..=2000).map(|i| 0.005 * i as f64).find(|&u| det(u).signum() != det(0.0).signum());
        match d {
            Some(u) => {
                assert!(det(u * (1.0 - 1e-9)) * det(u * (1.0 + 1e-9)) < 0.0, "{what}: no sign change at U_D = {u}");
                let seen = first_sign_change.expect("a sign change below U = 10");
                assert!((seen - u).abs() <= 0.005, "{what}: U_D = {u}, the first sign change at {seen}");
            }
            None => assert_eq!(first_sign_change, None, "{what}: a sign change, but no U_D"),
        }
    }
}

#[test]
fn branches_start_at_the_natural_frequencies_with_the_flap_s_last() {
    // At U → 0 the modes of K q = ω²(M_s + M_a)q (M_a the apparent mass; none for the
    // steady model). Branch 3 is the one with the largest share of its strain energy in
    // the hinge spring; 1 and 2 the others, by frequency.
    for c in configs() {
        let (mass, springs) = structure(&c);
        for aero in AEROS {
            // F/ω² as k → ∞ (U → 0 at fixed ω) is minus the apparent mass.
            let apparent = if aero == SectionAero::Steady {
                [[c64::new(0.0, 0.0); 3]; 3]
            } else {
                loads_over_omega_sq(&c, 1e9, theodorsen(1e9))
            };
            let a = Mat::<c64>::from_fn(3, 3, |r, col| (c64::new(mass[r][col], 0.0) + apparent[r][col]) / springs[r]);
            let evd = a.eigen().expect("3 × 3 modes");
            let mut modes: Vec<(f64, f64)> = (0..3)
                .map(|j| {
                    let energy: Vec<f64> = (0..3).map(|r| springs[r] * evd.U()[(r, j)].norm_sqr()).collect();
                    (1.0 / evd.S()[j].re.sqrt(), energy[2] / energy.iter().sum::<f64>())
                })
                .collect();
            modes.sort_by(|x, y| x.0.total_cmp(&y.0));
            let flap = (0..3).max_by(|&i, &j| modes[i].1.total_cmp(&modes[j].1)).expect("three");
            let mut expected: Vec<f64> = (0..3).filter(|&j| j != flap).map(|j| modes[j].0).collect();
            expected.push(modes[flap].0);
            let r = run(&c, aero, &[1e-5, 2e-5]);
            assert_eq!(r.flap_branch, Some(3));
            assert_eq!(r.branches.iter().map(|b| b.mode).collect::<Vec<_>>(), [1, 2, 3]);
            assert_eq!([r.label(1), r.label(2), r.label(3)], ["bending", "torsion", "flap"]);
            for (b, w) in r.branches.iter().zip(&expected) {
                let what = format!("{aero:?} {}, branch {}", describe(&c), b.mode);
                assert_close(&what, b.frequency[0], *w, 1e-6);
                assert!(b.damping[0].abs() < 1e-4, "{what}: damping {}", b.damping[0]);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// (e) Mass balance
// ---------------------------------------------------------------------------------------

#[test]
fn an_under_balanced_flap_on_a_soft_hinge_flutters_lower() {
    // ω_β/ω_θ = 0.5: the flap's c.g. aft of the hinge (x_β > 0) couples it to the wing's
    // motion in the sense that feeds the flutter; balanced (x_β = 0) or over-balanced
    // (x_β < 0) it flutters higher.
    for aero in AEROS {
        let speed = |xb: f64| {
            let c = with_flap(|f| {
                f.frequency_ratio = 0.5;
                f.unbalance = xb;
            });
            run(&c, aero, &sweep()).flutter.map_or(f64::INFINITY, |f| f.speed)
        };
        let balanced = speed(0.0).min(speed(-0.01));
        for xb in [0.005, 0.0125] {
            let u = speed(xb);
            assert!(u < balanced, "{aero:?}: x_β = {xb} flutters at {u}, the balanced flap at {balanced}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// (d) Against an independent computation from NACA Rep. 496
// ---------------------------------------------------------------------------------------

/// The flap of the independent computation's cases: c_f 0.2 on Table 1.
fn reference_case(frequency_ratio: f64, unbalance: f64, gyration: f64) -> Config {
    with_flap(|f| {
        f.frequency_ratio = frequency_ratio;
        f.unbalance = unbalance;
        f.gyration = gyration;
    })
}

/// An independent computation (Python, from NACA Rep. 496 alone: its own T-functions,
/// loads verified entry by entry against a 2-D harmonic vortex lattice to 2e-8, p-k and
/// U-g solvers; validation.md "The typical section with a flap"): exact solutions of the
/// same linear model, quoted to 4 decimals, so each entry is good to ±0.5e-4. Ours are
/// refined to 1e-10 (and agree with the V-g solution above to 1e-9): |ours − theirs| ≤
/// 0.6e-4, the rounding of the quotation with a margin; ω_F quoted to 3 decimals within
/// 0.6e-3.
#[test]
fn flutter_matches_the_independent_computation() {
    let close = |what: &str, got: f64, want: f64, tol: f64| {
        assert!((got - want).abs() <= tol, "{what}: ours {got}, the independent {want}");
    };
    // Table 1 with c_f 0.2, ω_β/ω_θ 1.5, x_β 0.0125, r_β 0.0346: (U_F, ω_F) and U_D.
    let c = reference_case(1.5, 0.0125, 0.0346);
    for (aero, u, w) in [
        (SectionAero::Theodorsen, 2.3255, 0.6902),
        (SectionAero::Jones, 2.2930, 0.6767),
        (SectionAero::Steady, 1.5331, 0.6196),
    ] {
        let r = run(&c, aero, &sweep());
        let f = r.flutter.expect("flutter");
        close(&format!("{aero:?} U_F"), f.speed, u, 0.6e-4);
        close(&format!("{aero:?} ω_F"), f.frequency, w, 0.6e-4);
        close(&format!("{aero:?} U_D"), r.divergence.expect("divergence"), 2.8115, 0.6e-4);
    }
    // Its p-k roots p = Re p + i Im p of the three branches (bending, torsion, flap, named
    // by their U → 0 modes, which start at 0.3865, 0.9221, 2.1856), to 6 decimals.
    let roots = [
        (0.5, [(-0.015786, 0.398271), (-0.049373, 0.932323), (-0.188634, 2.179451)]),
        (1.0, [(-0.030887, 0.429091), (-0.094494, 0.950390), (-0.389022, 2.168341)]),
        (2.0, [(-0.120490, 0.563259), (-0.137020, 0.829708), (-0.835776, 2.218832)]),
        (3.0, [(-0.861948, 0.083248), (0.146824, 0.640180), (-1.271101, 2.440215)]),
    ];
    let speeds: Vec<f64> = roots.iter().map(|r| r.0).collect();
    let r = run(&c, SectionAero::Theodorsen, &speeds);
    for (j, (u, p)) in roots.iter().enumerate() {
        for (b, (re, im)) in p.iter().enumerate() {
            let what = format!("U = {u}, branch {} ({})", b + 1, r.label(b + 1));
            close(&format!("{what}: Re p"), r.branches[b].damping[j], *re, 0.6e-6);
            close(&format!("{what}: Im p"), r.branches[b].frequency[j], *im, 0.6e-6);
        }
    }
    let start = run(&c, SectionAero::Theodorsen, &[1e-6, 2e-6]);
    for (b, w) in start.branches.iter().zip([0.3865, 0.9221, 2.1856]) {
        close(&format!("branch {} at U → 0", b.mode), b.frequency[0], w, 0.6e-4);
    }

    // Its mass-balance map (Theodorsen, c_f 0.2): the lowest crossing (U_F, ω_F) over
    // ω_β/ω_θ × x_β, at r_β = 0.0346 (x_β ≥ 0.02 is not a physical section there: the
    // configuration refuses it) and at r_β = 0.06 (the whole grid admissible; ω_F to 3
    // decimals).
    let map_0346 = [
        (0.5, [(-0.01, 1.2262, 0.8390), (0.0, 0.6544, 0.9876), (0.005, 0.2396, 1.0654), (0.0125, 0.4790, 0.4325)]),
        (1.0, [(-0.01, 1.0182, 0.8878), (0.0, 2.1474, 0.6801), (0.005, 2.2107, 0.6873), (0.0125, 2.3875, 0.7222)]),
        (1.5, [(-0.01, 2.0857, 0.6689), (0.0, 2.1652, 0.6730), (0.005, 2.2145, 0.6768), (0.0125, 2.3255, 0.6902)]),
        (3.0, [(-0.01, 2.1498, 0.6603), (0.0, 2.1941, 0.6620), (0.005, 2.2167, 0.6625), (0.0125, 2.2506, 0.6631)]),
    ];
    let extra_0346 = [
        (0.5, [(0.015, 0.4792, 0.4369), (0.0175, 0.4861, 0.4414)]),
        (1.0, [(0.015, 2.5213, 0.7586), (0.0175, 2.7660, 0.8449)]),
        (1.5, [(0.015, 2.3905, 0.7008), (0.0175, 2.4997, 0.7218)]),
        (3.0, [(0.015, 2.2618, 0.6632), (0.0175, 2.2730, 0.6633)]),
    ];
    let mut cases: Vec<(f64, f64, f64, f64, f64, f64)> = Vec::new();
    for (w, row) in map_0346 {
        cases.extend(row.iter().map(|&(xb, u, f)| (w, xb, 0.0346, u, f, 0.6e-4)));
    }
    for (w, row) in extra_0346 {
        cases.extend(row.iter().map(|&(xb, u, f)| (w, xb, 0.0346, u, f, 0.6e-4)));
    }
    let map_06 = [
        (
            0.5,
            [
                (-0.01, 1.3779, 0.818),
                (0.0, 1.0033, 0.948),
                (0.005, 0.5163, 1.034),
                (0.0125, 0.0423, 1.152),
                (0.02, 0.5205, 1.350),
                (0.03, 0.5710, 0.461),
            ],
        ),
        (
            1.0,
            [
                (-0.01, 2.1008, 0.670),
                (0.0, 2.1774, 0.674),
                (0.005, 2.2255, 0.678),
                (0.0125, 2.3376, 0.693),
                (0.02, 1.4494, 1.512),
                (0.03, 1.6568, 0.571),
            ],
        ),
        (
            1.5,
            [
                (-0.01, 2.1421, 0.663),
                (0.0, 2.1941, 0.665),
                (0.005, 2.2220, 0.666),
                (0.0125, 2.2675, 0.668),
                (0.02, 2.3228, 0.671),
                (0.03, 3.2701, 3.089),
            ],
        ),
        (
            3.0,
            [
                (-0.01, 2.1893, 0.657),
                (0.0, 2.2094, 0.657),
                (0.005, 2.2180, 0.657),
                (0.0125, 2.2286, 0.657),
                (0.02, 2.2355, 0.656),
                (0.03, 2.2370, 0.654),
            ],
        ),
    ];
    for (w, row) in map_06 {
        cases.extend(row.iter().map(|&(xb, u, f)| (w, xb, 0.06, u, f, 0.6e-3)));
    }
    for (w, xb, rb, u, f, omega_tol) in cases {
        let what = format!("ω_β {w}, x_β {xb}, r_β {rb}");
        let got = run(&reference_case(w, xb, rb), SectionAero::Theodorsen, &sweep()).flutter.expect("flutter");
        close(&format!("{what}: U_F"), got.speed, u, 0.6e-4);
        close(&format!("{what}: ω_F"), got.frequency, f, omega_tol);
    }
    // And the configuration refuses the inadmissible corner of the requested grid.
    for xb in [0.02, 0.03] {
        let e = Case::of_purpose(&reference_case(1.5, xb, 0.0346), Purpose::Steady).expect_err("indefinite inertia");
        assert_eq!(e.parameter(), Some("flap.gyration"), "x_β {xb}: {e}");
    }
}
