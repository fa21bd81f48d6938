//! Steady flow against analytic solutions and reference values (docs/method.md §5.3, §7).

use bemrom::config::Config;
use bemrom::geometry::body::BodySpec;
use bemrom::reference::analytic::{
    ellipsoid_potential_factor, NACA0012_CL_ALPHA_2D, NACA0012_CP_MIN_2D, THIN_WING_CL_ALPHA,
};
use bemrom::reference::validation::{body_errors, thin_section_lift_slope, two_dimensional_limit, wing_lift_slope};
use faer::linalg::solvers::Solve;
use faer::Mat;

#[test]
fn sphere_potential_and_pressure_converge() {
    // Half sphere on the symmetry plane (tests the mirror images too).
    let coarse = body_errors(&BodySpec::sphere(1.0, 12, 12, true)).unwrap();
    let fine = body_errors(&BodySpec::sphere(1.0, 24, 24, true)).unwrap();
    // φ within 1 % of ½Ux, C_p within 0.02 away from the poles: above the coarse mesh's
    // discretisation error (0.83 % and 0.0054, docs/validation.md), which a wrong sign or
    // a missing mirror image would exceed by far.
    assert!(coarse.potential < 0.01, "coarse potential error {}", coarse.potential);
    assert!(coarse.cp < 0.02, "coarse C_p error {}", coarse.cp);
    assert!(fine.potential < 0.01 && fine.cp < 0.02, "{fine:?}");
    // Constant-strength panels converge at second order in the panel size; demand at
    // least a factor 2 when the panel size halves.
    assert!(fine.potential < 0.5 * coarse.potential, "{coarse:?} → {fine:?}");
    assert!(fine.cp < 0.5 * coarse.cp, "{coarse:?} → {fine:?}");
}

#[test]
fn full_sphere_matches_half_sphere_with_mirror() {
    // The symmetry plane must reproduce the full body exactly (to round-off).
    let full = body_errors(&BodySpec::sphere(1.0, 12, 24, false)).unwrap();
    let half = body_errors(&BodySpec::sphere(1.0, 12, 12, true)).unwrap();
    assert!((full.potential - half.potential).abs() < 1e-9, "{full:?} vs {half:?}");
    assert!((full.cp - half.cp).abs() < 1e-9, "{full:?} vs {half:?}");
}

#[test]
fn prolate_ellipsoid_against_analytic_flow() {
    let k = ellipsoid_potential_factor(2.0, 1.0);
    // docs/method.md §7 gives 0.21002 and C_p,min = −0.46414 (1 − (1 + k)²).
    assert!((k - 0.21002).abs() < 2e-5, "k = {k}");
    assert!((1.0 - (1.0 + k).powi(2) - -0.46414).abs() < 1e-4);
    let e = body_errors(&BodySpec { semi_axis: 2.0, radius: 1.0, axial: 24, azimuthal: 24, half: true }).unwrap();
    // Surface potential within 1 % of k U x, and the fitted factor within 0.5 %.
    assert!(e.potential < 0.01, "{e:?}");
    assert!((e.k_fit - k).abs() / k < 0.005, "{e:?}");
    assert!((e.cp_min - -0.46414).abs() < 0.02, "{e:?}");
}

#[test]
fn thick_two_dimensional_limit() {
    // Root section of wings of aspect ratio 40 and 80, extrapolated in 1/AR; 48 panels a
    // surface. Within 2 % of the 2-D reference values (docs/method.md §7): room for the
    // 48-panel section's and the extrapolation's error (c_lα −1.3 %, docs/validation.md).
    let l = two_dimensional_limit(48).unwrap();
    let err = (l.extrapolated - NACA0012_CL_ALPHA_2D).abs() / NACA0012_CL_ALPHA_2D;
    assert!(err < 0.02, "c_lα {} vs {NACA0012_CL_ALPHA_2D}: {l:?}", l.extrapolated);
    let err = (l.cp_min - NACA0012_CP_MIN_2D).abs() / NACA0012_CP_MIN_2D.abs();
    assert!(err < 0.02, "C_p,min {} vs {NACA0012_CP_MIN_2D}", l.cp_min);
    assert!((l.x_cp_min - 0.12).abs() < 0.02, "C_p,min at x/c {}", l.x_cp_min);
    // The induced loss falls with the aspect ratio: the longer wing is closer to 2-D.
    assert!(l.cl_alpha[1] > l.cl_alpha[0], "{l:?}");
}

#[test]
fn thick_wings_above_thin_wing_theory_and_converging() {
    for (ar, thin) in THIN_WING_CL_ALPHA {
        let meshes = [(16, 20), (24, 30), (32, 40)];
        let v: Vec<(f64, f64)> = meshes.iter().map(|&(nc, ns)| wing_lift_slope(ar, nc, ns).unwrap()).collect();
        let (p, c) = v[2];
        // A 12 % thick section lifts more than the thin plate: 2-D says +10 %
        // (6.92 vs 2π); in 3-D it is a few per cent. Bound it to (0, 10 %].
        for x in [p, c] {
            let ratio = x / thin;
            assert!(ratio > 1.0 && ratio < 1.10, "AR {ar}: C_Lα {x} vs thin {thin}");
        }
        // Pressure integration and the wake circulation (Trefftz) agree within 3 % on the
        // finest mesh (measured at AR 1: −2.5 %). The gap is the flat wake's, not the
        // mesh's: it grows linearly with t/c and vanishes for a thin section
        // (`lift_gap_is_the_flat_wakes_and_vanishes_with_thickness`).
        assert!((p - c).abs() / c < 0.03, "AR {ar}: pressure {p} vs circulation {c}");
        // Mesh convergence of the pressure-integrated slope: successive changes shrink.
        let d1 = (v[1].0 - v[0].0).abs();
        let d2 = (v[2].0 - v[1].0).abs();
        assert!(d2 < d1, "AR {ar}: changes {d1} then {d2}: {v:?}");
    }
}

#[test]
fn thin_section_limit_approaches_lifting_surface() {
    // As t → 0 the thick-wing panel method must approach thin-wing theory: with t = 1 %
    // the circulation lift slope is within 3 % of the lifting-surface value (the thick
    // part is ~ +0.8 t·c_lα, the rest discretisation).
    for (ar, thin) in THIN_WING_CL_ALPHA {
        let slope = thin_section_lift_slope(ar).unwrap();
        let err = (slope - thin).abs() / thin;
        assert!(err < 0.03, "AR {ar}, t = 0.01: {slope} vs {thin}");
    }
}

#[test]
fn lift_is_linear_and_odd_in_alpha() {
    let cfg = Config::default();
    let r5 = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 2.0, &mut |_| {}))
        .unwrap();
    let rm = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, -2.0, &mut |_| {}))
        .unwrap();
    // Symmetric section: C_L(−α) = −C_L(α) to round-off.
    assert!((r5.cl + rm.cl).abs() < 1e-10, "{} vs {}", r5.cl, rm.cl);
    // Small α: C_L ≈ C_Lα α within the quadratic Bernoulli term (< 1 % at 2°).
    let lin = r5.slope.wing * 2f64.to_radians();
    assert!((r5.cl - lin).abs() / lin < 0.01, "{} vs {lin}", r5.cl);
}

#[test]
fn steady_operator_residuals_through_the_woodbury_form() {
    // T = (C + D_Σ K)⁻¹ B_σ is applied from the LU of C and the n_s × n_s capacitance;
    // check it against the assembled A = C + D_Σ K by residuals (fixed-seed data).
    use bemrom::aero::influence::assemble;
    use bemrom::aero::steady::{wake_sum, SteadySolver};
    use bemrom::analysis::steady_on_mesh;
    for d in [0.0, 0.4] {
        let cfg = Config { body_diameter_ratio: d, ..Config::default() };
        let mesh = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh();
        let m = assemble(&mesh);
        let solver = SteadySolver::new(&mesh, &m).unwrap();
        let mut a = m.doublet.clone();
        solver.kutta().fold_into(&mut a, &wake_sum(&mesh, &m.wake));
        let nb = mesh.body_panels();
        let mut seed = 12345u64;
        let mut rand = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let w = Mat::from_fn(nb, 3, |_, _| rand());
        let x = solver.apply_t(&m, &w);
        let r = &a * &x - &m.source * &w;
        let rel = r.norm_l2() / (a.norm_l2() * x.norm_l2());
        assert!(rel < 1e-13, "D/c {d}: residual {rel:e}");
        // The transposed form: (L T) w = L (T w).
        let l = Mat::from_fn(2, nb, |_, _| rand());
        let lt = solver.left_apply_t(&m, &l);
        let lhs = &lt * &w;
        let rhs = &l * &x;
        let rel = (&lhs - &rhs).norm_l2() / rhs.norm_l2();
        assert!(rel < 1e-10, "D/c {d}: L T w vs L (T w): {rel:e}");
        // And the pipeline's solve through it gives the steady C_Lα of the wing.
        let s = steady_on_mesh(mesh.clone(), &m, 0.0, &mut |_| {}).unwrap();
        assert!(s.slope.wing > 3.0 && s.slope.wing < 5.0, "{}", s.slope.wing);
    }
}

/// Steady C_Lα of the default wing of aspect ratio `ar` with a wake of `length` chords.
fn slope_with_wake(ar: f64, length: f64) -> f64 {
    let cfg = Config { aspect_ratio: ar, wake_length: length, ..Config::default() };
    bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope
        .wing
}

#[test]
fn the_steady_lift_does_not_depend_on_the_wakes_length() {
    // The steady wake runs on to infinity (its tail, docs/method.md §2): a truncated one
    // lost 0.3 % of the lift at AR 2 and 2.7 % at AR 20 for 10 chords (the starting
    // vortex at its end). Now 5 to 40 chords agree to 1e-5 (measured 1e-7: the tail ends
    // at 10⁴ chords, and the last interval's sub-panels differ with δ).
    for ar in [1.0, 2.0, 7.0, 20.0] {
        let slopes: Vec<f64> = [5.0, 10.0, 20.0, 40.0].iter().map(|&l| slope_with_wake(ar, l)).collect();
        let spread = slopes.iter().fold(0.0_f64, |m, s| m.max((s / slopes[1] - 1.0).abs()));
        assert!(spread < 1e-5, "AR {ar}: {slopes:?}");
    }
}

/// Prandtl's lifting line by Glauert's series for a wing of span b = 2 `semispan` and
/// chord c(θ) at y = (b/2) cos θ, section lift slope `a0` (symmetric: odd terms,
/// collocation on the half span): Σ A_n sin nθ (μ sin θ + n) = sin θ with μ = 4b/(a0 c),
/// and C_Lα = π A A₁, A = b²/`area`.
fn lifting_line(semispan: f64, a0: f64, chord: impl Fn(f64) -> f64, area: f64) -> f64 {
    let n = 40;
    let b = 2.0 * semispan;
    let theta: Vec<f64> = (1..=n).map(|i| 0.5 * std::f64::consts::PI * i as f64 / n as f64).collect();
    let m = Mat::from_fn(n, n, |i, j| {
        let k = (2 * j + 1) as f64;
        let mu = 4.0 * b / (a0 * chord(theta[i]));
        (k * theta[i]).sin() * (mu * theta[i].sin() + k)
    });
    let rhs = Mat::from_fn(n, 1, |i, _| theta[i].sin());
    let a = m.partial_piv_lu().solve(&rhs);
    std::f64::consts::PI * b * b / area * a[(0, 0)]
}

/// [`lifting_line`] of the rectangular wing of unit chord.
fn rectangular(semispan: f64, a0: f64) -> f64 {
    lifting_line(semispan, a0, |_| 1.0, 2.0 * semispan)
}

#[test]
fn a_long_wings_lift_loses_to_its_span_as_lifting_line_theory_says() {
    // The section's own lift slope a0 (the 12 % section on the auto mesh's chord) from
    // the AR 100 wing by lifting-line theory, then AR 20 against lifting line with that
    // a0: within 0.5 % (measured −0.3 %, a0 = 6.78 per rad; the 2-D value of the
    // converged section is 6.92). Before the steady wake's tail the truncated wake's
    // loss alone was 2.7 % at AR 20.
    let long = slope_with_wake(100.0, 10.0);
    let (mut lo, mut hi) = (5.0, 8.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if rectangular(100.0, mid) < long {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a0 = 0.5 * (lo + hi);
    // The series itself: the elliptic wing's a0/(1 + a0/(πA)), exactly.
    let (semispan, c0) = (3.0, 1.0);
    let area = std::f64::consts::PI * 2.0 * semispan * c0 / 4.0;
    let aspect = 4.0 * semispan * semispan / area;
    let elliptic = lifting_line(semispan, 6.0, |t| c0 * t.sin(), area);
    assert!((elliptic / (6.0 / (1.0 + 6.0 / (std::f64::consts::PI * aspect))) - 1.0).abs() < 1e-10, "{elliptic}");
    let (ours, theory) = (slope_with_wake(20.0, 10.0), rectangular(20.0, a0));
    assert!((ours / theory - 1.0).abs() < 0.005, "AR 20: {ours} against lifting line {theory} (a0 = {a0})");
}

/// Pressure-integrated over circulation lift slope minus one, AR 1, one mesh.
fn lift_gap(thickness_ratio: f64, chordwise: usize, spanwise: usize) -> f64 {
    use bemrom::config::MeshSpec;
    let cfg = Config {
        aspect_ratio: 1.0,
        thickness_ratio,
        mesh: MeshSpec::Custom { chordwise, spanwise },
        ..Config::default()
    };
    let s = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope;
    s.wing / s.circulation - 1.0
}

#[test]
fn lift_gap_is_the_flat_wakes_and_vanishes_with_thickness() {
    // At AR 1 the pressure lift of a thick wing is below the Trefftz lift, by an amount
    // that grows with t/c while the mesh is refined (docs/validation.md: −0.4 %, −0.7 %,
    // −2.2 %, −4.0 % at t/c 0.01, 0.04, 0.12, 0.2 on 128 × 30). A flat wake in the
    // thickness flow carries a force (its trailing vorticity crosses the spanwise flow
    // about the tip), so the two need not agree for a thick wing; a mesh error would
    // fall with the mesh instead. On 64 × 20: beyond 1.5 % at 12 % and larger at 20 %
    // (measured −2.2 %, −3.7 %).
    let g12 = lift_gap(0.12, 64, 20);
    let g20 = lift_gap(0.2, 64, 20);
    assert!(g12 < -0.015 && g20 < g12, "{g12} {g20}");
    // The thin section's gap is the mesh's and falls with it: within 0.7 % on 96 × 30
    // (measured −0.58 %; −2.4 % on 32 × 10).
    let thin = lift_gap(0.01, 96, 30);
    assert!(thin.abs() < 0.007, "{thin}");
}
