//! The unsteady panel model and its reduced-order model (docs/method.md §3.2–§3.4, §5.4–§5.5).

use bemrom::aero::modes::{arnoldi_eigenvalues, compute_modes, dense_eigenvalues, select, EigenMethod};
use bemrom::aero::motion::{pitch, plunge};
use bemrom::analysis::{steady_wing, step_response, AeroModel, AeroOptions, AeroSolver};
use bemrom::config::{Config, MeshSpec, WakeModel};
use bemrom::reference::analytic::WAGNER;
use bemrom::reference::validation::{lift_deficiency, long_wing};
use faer::c64;

fn build(cfg: &Config) -> AeroModel {
    bemrom::Case::of_purpose(cfg, bemrom::Purpose::Aero)
        .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
        .expect("model builds")
}

/// Relative difference of two complex numbers.
fn rel(a: c64, b: c64) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn kept_modes_are_stable_eigenpairs_of_the_pencil() {
    let m = build(&Config::default());
    let mesh = &m.mesh;
    let (nb, ns) = (mesh.body_panels(), mesh.strips());
    assert!(m.modes.len() >= 20 && m.modes.len() <= 21, "{} modes", m.modes.len());
    // ‖A‖ (Frobenius) for the relative residual of (zA + B)x.
    let mut a_norm2 = 0.0;
    for j in 0..nb {
        for i in 0..nb {
            a_norm2 += m.matrices.doublet[(i, j)].powi(2);
        }
    }
    for j in 0..mesh.wake_panels() {
        for i in 0..nb {
            a_norm2 += m.matrices.wake[(i, j)].powi(2);
        }
    }
    let a_norm = (a_norm2 + mesh.wake_panels() as f64 + 2.0 * ns as f64).sqrt();
    for (q, mode) in m.modes.iter().enumerate() {
        assert!(mode.z.norm() < 1.0, "mode {q}: |z| = {}", mode.z.norm());
        assert!(mode.residual < 1e-10, "mode {q}: residual {}", mode.residual);
        // Full pencil: x = [x̄; γ] with x̄ = −C⁻¹ D γ. Body rows: z (C x̄ + D γ); wake
        // rows: z (γ − K̃ x̄) − Sh γ.
        let g = &mode.right;
        let dre = faer::Mat::from_fn(mesh.wake_panels(), 2, |w, c| if c == 0 { g[w].re } else { g[w].im });
        let dg = &m.matrices.wake * &dre;
        let xb = m.steady.lu_c().solve(&dg);
        let xbar: Vec<c64> = (0..nb).map(|i| -c64::new(xb[(i, 0)], xb[(i, 1)])).collect();
        let mut r2 = 0.0;
        for i in 0..nb {
            let mut s = c64::new(dg[(i, 0)], dg[(i, 1)]);
            for k in 0..nb {
                s += xbar[k] * m.matrices.doublet[(i, k)];
            }
            r2 += (mode.z * s).norm_sqr();
        }
        for (j, e) in mesh.trailing_edges.iter().enumerate() {
            r2 += (mode.z * (g[j] - (xbar[e.upper] - xbar[e.lower]))).norm_sqr();
        }
        for w in ns..mesh.wake_panels() {
            r2 += (mode.z * g[w] - g[w - ns]).norm_sqr();
        }
        let x_norm = (xbar.iter().chain(g).map(|v| v.norm_sqr()).sum::<f64>()).sqrt();
        let rel_res = r2.sqrt() / (a_norm * x_norm);
        assert!(rel_res < 1e-10, "mode {q}: ‖(zA + B)x‖/(‖A‖‖x‖) = {rel_res:e}");
        // Biorthonormality uᵀγ = δ (Yᵀ A X = I), relative to ‖u‖‖γ‖ (‖γ‖ = 1; ‖u‖ is
        // the mode's condition number, up to ~10³ here).
        let u_norm = mode.left.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        for (p, other) in m.modes.iter().enumerate() {
            let s: c64 = mode.left.iter().zip(&other.right).map(|(a, b)| a * b).sum();
            let expect = if p == q { 1.0 } else { 0.0 };
            assert!((s - expect).norm() < 1e-10 * u_norm.max(1.0), "u_{q}ᵀγ_{p} = {s}, ‖u‖ = {u_norm}");
        }
    }
}

#[test]
fn conjugate_pairs_are_kept_together_and_zero_modes_dropped() {
    let z = [
        c64::new(0.9, 0.1),
        c64::new(0.9, -0.1),
        c64::new(0.95, 0.0),
        c64::new(0.0, 0.0),
        c64::new(0.5, 0.3),
        c64::new(0.5, -0.3),
    ];
    let s = select(&z, 2);
    // 0.95 is nearest 1, then the pair at 0.9 ± 0.1i: both members, so three.
    assert_eq!(s.len(), 3);
    assert_eq!(s[0], c64::new(0.95, 0.0));
    assert_eq!((s[1], s[2]), (c64::new(0.9, 0.1), c64::new(0.9, -0.1)));
    assert!(select(&z, 10).iter().all(|v| v.norm() > 0.0), "z = 0 is dropped");
}

#[test]
fn dense_eigenvalues_of_the_leading_block_are_the_whole_matrixs() {
    // G's last block column is zero, so the dense path solves the leading block only
    // and appends n_s zeros. Every well-conditioned eigenvalue of the whole G near z = 1
    // must be among them, to its conditioning: |Δz| ≤ κ ‖G‖ ε with ε = 1e-15 (a few
    // ulps of the two backward-stable QR runs); the ill-conditioned cluster (κ up to
    // 1e19) is not compared, its computed positions are round-off.
    use bemrom::aero::modes::{condition, refine};
    let m = build(&Config::default());
    let g = m.pencil.dense();
    let g_norm = g.norm_l2();
    let whole = g.eigenvalues().unwrap();
    let leading = dense_eigenvalues(&m.pencil).unwrap();
    assert_eq!(leading.len(), whole.len());
    let zeros = leading.iter().filter(|z| z.norm() == 0.0).count();
    assert!(zeros >= m.pencil.strips(), "{zeros} zeros");
    let mut compared = 0;
    for z in select(&whole, 40) {
        let mode = refine(&m.pencil, z);
        let kappa = condition(&mode);
        if kappa > 1e6 {
            continue;
        }
        let nearest = leading.iter().map(|w| (w - z).norm()).fold(f64::INFINITY, f64::min);
        assert!(nearest <= kappa * g_norm * 1e-15, "{z}: nearest {nearest:e}, κ = {kappa:e}");
        compared += 1;
    }
    assert!(compared >= 20, "{compared} well-conditioned eigenvalues compared");
}

#[test]
fn arnoldi_finds_the_dense_solvers_modes() {
    let cfg = Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 8 }, ..Config::default() };
    let m = build(&cfg);
    // Raw Ritz values of a 160-vector Krylov space: the wanted end converges first.
    let dense = select(&dense_eigenvalues(&m.pencil).unwrap(), 20);
    let arnoldi = select(&arnoldi_eigenvalues(&m.pencil, 24, 160).unwrap(), 20);
    assert_eq!(dense.len(), arnoldi.len());
    for (a, b) in dense.iter().zip(&arnoldi) {
        assert!((a - b).norm() < 1e-4, "dense {a} vs Arnoldi {b}");
    }
    // After the inverse-iteration refinement both paths give the same modes.
    let by_arnoldi = compute_modes(&m.pencil, 20, EigenMethod::Arnoldi).unwrap();
    let by_dense = compute_modes(&m.pencil, 20, EigenMethod::Dense).unwrap();
    assert_eq!(by_arnoldi.len(), by_dense.len());
    for (a, b) in by_arnoldi.iter().zip(&by_dense) {
        assert!((a.z - b.z).norm() < 1e-9, "{} vs {}", a.z, b.z); // condition number ~1e3 × round-off
        assert!(a.residual < 1e-10 && b.residual < 1e-10, "residuals {} {}", a.residual, b.residual);
    }
}

#[test]
fn arnoldi_enlarges_its_space_until_the_well_conditioned_modes_are_in_it() {
    // AR 1: the first 200-vector Krylov space holds only 13 of the 21 well-conditioned
    // modes (the ill-conditioned cluster crowds it); the doubled space holds them all, so
    // the Arnoldi path keeps exactly the dense path's modes.
    use bemrom::aero::modes::compute_modes_conditioned;
    let cfg = Config { aspect_ratio: 1.0, ..Config::default() };
    let m = build(&cfg);
    let a = compute_modes_conditioned(&m.pencil, 20, EigenMethod::Arnoldi, 1e6).unwrap();
    let d = compute_modes_conditioned(&m.pencil, 20, EigenMethod::Dense, 1e6).unwrap();
    assert_eq!(a.len(), d.len());
    for (a, d) in a.iter().zip(&d) {
        assert!((a.z - d.z).norm() < 1e-9, "Arnoldi {} vs dense {}", a.z, d.z);
    }
    // No eigenvalue is kept twice (two Ritz values can refine onto one mode).
    for (i, x) in a.iter().enumerate() {
        for y in &a[i + 1..] {
            assert!((x.z - y.z).norm() > 1e-8, "{} kept twice", x.z);
        }
    }
}

#[test]
fn rom_with_all_modes_is_the_discrete_model() {
    // Two strips and eight rows: every nonzero mode is well conditioned, so the ROM in
    // its exact discrete form must reproduce the full-order model to round-off, and the
    // continuous form (Eq. 14) to O(kδ).
    for model in [WakeModel::Linear, WakeModel::Constant] {
        let cfg = Config {
            mesh: MeshSpec::Custom { chordwise: 8, spanwise: 2 },
            wake_rows: 8,
            wake_length: 2.0,
            wake_model: model,
            aero_modes: 14,
            ..Config::default()
        };
        let m = build(&cfg);
        assert_eq!(m.modes.len(), 14);
        let mo = pitch(&m.mesh, 1.0);
        for k in [0.0, 0.05, 0.2, 1.0] {
            let full = m.harmonic_response(&mo, 1.0, k, AeroSolver::FullOrder).cl;
            let disc = m.harmonic_response(&mo, 1.0, k, AeroSolver::RomDiscrete).cl;
            let cont = m.harmonic_response(&mo, 1.0, k, AeroSolver::Rom).cl;
            assert!(rel(disc, full) < 1e-9, "{model:?} k = {k}: discrete ROM {disc} vs full {full}");
            // Continuous vs discrete time: (e^{ikδ} − 1)/δ = ik (1 + ikδ/2 + …); δ = 0.5 b.
            let bound = if k == 0.0 { 1e-12 } else { 0.5 * k * 0.5 + 0.002 };
            assert!(rel(cont, full) < bound, "{model:?} k = {k}: ROM {cont} vs full {full}");
        }
    }
}

#[test]
fn rom_with_twenty_modes_against_the_full_order_model() {
    // The default case (aspect ratio 2, auto mesh, 10-chord wake in 40 rows).
    let m = build(&Config::default());
    for (name, mo) in [("pitch", pitch(&m.mesh, 0.8)), ("plunge", plunge(&m.mesh))] {
        let mut errors = Vec::new();
        // (A plunge displacement without velocity lifts nothing: k = 0 only for pitch.)
        let ks: &[f64] = if name == "pitch" { &[0.0, 0.05, 0.1, 0.2, 0.5, 1.0] } else { &[0.05, 0.1, 0.2, 0.5, 1.0] };
        for &k in ks {
            let full = m.harmonic_response(&mo, 0.8, k, AeroSolver::FullOrder).cl;
            let rom = m.harmonic_response(&mo, 0.8, k, AeroSolver::Rom).cl;
            errors.push((k, rel(rom, full)));
        }
        println!("{name}: ROM (n_a = {}) vs full order: {errors:?}", m.modes.len());
        // k = 0 is exact (the static correction); the rest is the truncation to 20 modes,
        // as measured (docs/validation.md), with headroom for rounding: < 1 % at k ≤ 0.1,
        // < 5 % at k ≤ 0.5, < 15 % at k = 1. (The paper's Euler form of the continuous
        // ROM, K̂ = (I − Z)/δ, is closer here — 3 % and 8 % — by an error of its own that
        // offsets part of the truncation's (docs/method.md §3.4); with more modes it does
        // not converge to the full-order model:
        // `rom_converges_to_the_full_order_model_with_the_modes`.)
        for (k, e) in errors {
            let bound = match k {
                k if k <= 0.0 => 1e-12,
                k if k <= 0.1 => 0.01,
                k if k <= 0.5 => 0.05,
                _ => 0.15,
            };
            assert!(e < bound, "{name} k = {k}: error {e}");
        }
    }
}

#[test]
fn unsteady_lift_at_zero_frequency_is_the_steady_lift() {
    let cfg = Config::default();
    let steady = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope
        .wing;
    let m = build(&cfg);
    let k = 1e-5;
    // A rigid pitch θ is α = θ; a plunge velocity ḣ is α = −ḣ/U.
    let cl_pitch = m.harmonic_response(&pitch(&m.mesh, 0.8), 0.8, k, AeroSolver::Rom).cl;
    let cl_plunge = m.harmonic_response(&plunge(&m.mesh), 0.8, k, AeroSolver::Rom).cl / c64::new(0.0, -k);
    for (name, v) in [("pitch", cl_pitch), ("plunge", cl_plunge)] {
        // The unsteady model's wake is the truncated one, whose starting vortex costs
        // 0.3 % of the lift at AR 2 for 10 chords; the steady answer is the infinite
        // wake's (src/aero/steady.rs). Besides, O(k) and the steady solver's −C_F,x(0)
        // term (0.1 %). Measured 0.3 % below.
        assert!(v.re < steady && v.re > 0.995 * steady, "{name}: {v} vs steady C_Lα {steady}");
    }
}

#[test]
fn long_wing_section_follows_theodorsen() {
    // Aspect ratio 100, 24 × 4 panels, linear wake 15 chords long in 360 rows
    // (δ = c/24), 700 aerodynamic modes. Both models within 5 % of C(k) for k ≤ 1.
    let m = build(&long_wing(15.0, 360, WakeModel::Linear, 700));
    for solver in [AeroSolver::FullOrder, AeroSolver::Rom] {
        for row in lift_deficiency(&m, solver) {
            println!("{solver:?} {row:?}");
            assert!(row.plunge_error < 0.05 && row.pitch_error < 0.05, "{solver:?}: {row:?}");
        }
    }
}

#[test]
fn thin_long_wing_section_converges_to_theodorsen() {
    // Theodorsen's theory is for the flat plate: a 4 % thick section with 96 panels a
    // surface and a 50-chord linear wake in 400 rows is within 3 % for k ≤ 1 (the 12 %
    // section converges to within 6 %: thickness changes the lift deficiency).
    let cfg = Config {
        thickness_ratio: 0.04,
        mesh: MeshSpec::Custom { chordwise: 96, spanwise: 4 },
        aero_modes: 4,
        ..long_wing(50.0, 400, WakeModel::Linear, 4)
    };
    let m = build(&cfg);
    for row in lift_deficiency(&m, AeroSolver::FullOrder) {
        assert!(row.plunge_error < 0.03 && row.pitch_error < 0.03, "{row:?}");
    }
}

#[test]
fn step_response_follows_wagner() {
    // Aspect ratio 100, linear wake 30 chords in 480 rows: the starting vortex stays in
    // the wake up to s = 60. Normalised by the steady lift with a 2000-chord wake.
    let cfg = long_wing(30.0, 480, WakeModel::Linear, 4);
    let m = build(&cfg);
    let steady_cfg = Config {
        wake_length: 2000.0,
        wake_rows: 1,
        wake_first_row: 1.0,
        wake_model: WakeModel::Constant,
        ..cfg.clone()
    };
    let a0 = bemrom::Case::of_purpose(&steady_cfg, bemrom::Purpose::Steady)
        .and_then(|case| steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope
        .sections[0];
    let r = step_response(&m, &pitch(&m.mesh, 1.0), (55.0 / m.delta) as usize);
    for &(s, phi) in WAGNER.iter().skip(1) {
        let (_, _, sec) = r.iter().min_by(|x, y| (x.0 - s).abs().total_cmp(&(y.0 - s).abs())).unwrap();
        let ours = sec[0] / a0;
        // 3 %: measured 1.6 % at worst (s = 2), from the discrete start.
        assert!((ours - phi).abs() / phi < 0.03, "s = {s}: {ours} vs Wagner {phi}");
    }
}

#[test]
fn lower_aspect_ratios_lift_less_and_lag_less() {
    // Plunge at k = 0.2: the circulatory lift per unit −ikh falls with the aspect ratio
    // (3-D relief), and its phase lag shrinks (the trailing vortices dominate the wake).
    let mut last: Option<(f64, f64)> = None;
    for ar in [1.0, 2.0, 7.0] {
        let m = build(&Config { aspect_ratio: ar, aero_modes: 4, ..Config::default() });
        let l = m.harmonic_response(&plunge(&m.mesh), 1.0, 0.2, AeroSolver::FullOrder).cl / c64::new(0.0, -0.2);
        let (amp, lag) = (l.norm(), -l.arg());
        if let Some((a, g)) = last {
            assert!(amp > a, "AR {ar}: |C_L| {amp} not above {a}");
            assert!(lag > g, "AR {ar}: lag {lag} not above {g}");
        }
        last = Some((amp, lag));
    }
}

#[test]
fn rom_time_response_follows_the_full_order_march() {
    // A step in pitch from rest on the default wing: the ROM's discrete-time march
    // against the full-order model, lift from the same pressure operator. At the first
    // steps both carry the impulsive start and the ROM, missing the fast modes it
    // truncated, oscillates about the full response (measured 19 % at step 1); from
    // s = 4 (step 8) on they agree within 1.5 % of the final lift (measured 0.7 %), and
    // exactly at the steady state.
    let m = build(&Config::default());
    let mo = pitch(&m.mesh, 0.8);
    let (e, _) = bemrom::aero::motion::downwash(&m.mesh, &mo);
    let steps = 200;
    let full = step_response(&m, &mo, steps);
    let mus = m.rom.march(&m.matrices, &m.steady, &vec![e.clone(); steps]);
    let dcp = bemrom::aero::unsteady_loads::motion_cp(
        &m.steady_velocity,
        &mo.displacement,
        &mo.rotation,
        0.0,
        m.config.pressure_linearisation,
    );
    let dt = m.delta;
    let mut prev = vec![0.0; m.mesh.body_panels()];
    let final_lift = full.last().unwrap().1;
    for (n, mu) in mus.iter().enumerate() {
        let cp = bemrom::aero::unsteady_loads::marched_cp(&m.pressure, mu, &prev, dt, &dcp);
        let (cl, _) = bemrom::aero::unsteady_loads::lift_and_moment(&m.mesh, &cp, None, m.mesh.reference_area, 0.0);
        if n >= 1 {
            // The truncated fast modes (z ≈ 0.4–0.5) have decayed after ~8 steps (s = 4).
            let bound = if n >= 8 { 0.015 } else { 0.25 };
            assert!((cl.re - full[n].1).abs() < bound * final_lift, "step {n}: ROM {} vs full {}", cl.re, full[n].1);
        }
        prev = mu.clone();
    }
    let last = mus.last().unwrap();
    let steady = m.steady.apply_t(&m.matrices, &faer::Mat::from_fn(e.len(), 1, |i, _| e[i]));
    let worst = (0..last.len()).map(|i| (last[i] - steady[(i, 0)]).abs()).fold(0.0, f64::max);
    let scale = (0..last.len()).map(|i| steady[(i, 0)].abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6 * scale, "steady state: {worst} vs {scale}");
}

#[test]
fn rom_converges_to_the_full_order_model_with_the_modes() {
    // AR 7, where the ROM needs the most modes: with 160 of them the continuous ROM
    // (K̂ = −ln Z/δ with its hold factor, docs/method.md §3.4) must give the full-order
    // model's pitch lift at k = 0.2 within 0.5 % (measured 0.07 % on 24 × 10). The
    // paper's Euler form K̂ = (I − Z)/δ stayed 14 % off in the out-of-phase lift there.
    let cfg = Config {
        aspect_ratio: 7.0,
        thickness_ratio: 0.04,
        mesh: MeshSpec::Custom { chordwise: 16, spanwise: 10 },
        aero_modes: 160,
        ..Config::default()
    };
    let m = build(&cfg);
    let mo = pitch(&m.mesh, 0.8);
    let full = m.harmonic_response(&mo, 0.8, 0.2, AeroSolver::FullOrder).cl;
    let rom = m.harmonic_response(&mo, 0.8, 0.2, AeroSolver::Rom).cl;
    assert!(rel(rom, full) < 0.005, "ROM {rom} vs full order {full}");
    // And the out-of-phase part alone within 2 % (measured 0.3 %).
    assert!((rom.im - full.im).abs() / full.im.abs() < 0.02, "ROM {rom} vs full order {full}");
}

#[test]
fn the_outer_path_keeps_the_dense_paths_modes() {
    // The outer path (count by the argument principle, unshifted Arnoldi, refinement;
    // docs/method.md §3.3) against the dense eigenvalues for wings that move the rings of
    // eigenvalues: aspect ratios 0.5 to 7, a thin and a thick section, a body, a swept
    // tapered wing, a shorter and a longer wake. Where it is accepted it must keep the
    // same modes: eigenvalues to 1e-12 (both refined by the same inverse iteration from
    // candidates 1e-8 apart; the modes' condition numbers are ≤ 1e6). It must be accepted
    // where the rings leave a gap below the well-conditioned ones (`true`): its Krylov
    // space of the count plus a ring (R + 10 vectors, from the filtered start vector)
    // fits in 2n/3 = 260 vectors with up to 210 outside; the body and the swept tapered
    // wing have 117 (167 vectors); the 20-row wake is accepted too. At AR 7 the rings
    // merge (386 of the 390 eigenvalues lie outside the inner circle): the dense path
    // serves it.
    use bemrom::aero::model::MAX_MODE_CONDITION;
    use bemrom::aero::modes::{compute_modes_conditioned, outer_modes};
    let d = Config::default;
    let cases = [
        (d(), true),
        (Config { aspect_ratio: 0.5, ..d() }, true),
        (Config { aspect_ratio: 1.0, ..d() }, true),
        (Config { aspect_ratio: 7.0, ..d() }, false),
        (Config { thickness_ratio: 0.04, ..d() }, true),
        (Config { thickness_ratio: 0.2, ..d() }, true),
        (Config { body_diameter_ratio: 0.4, ..d() }, true),
        (Config { taper_ratio: 0.5, sweep_deg: 30.0, ..d() }, true),
        (Config { wake_length: 5.0, wake_rows: 20, ..d() }, true),
        (Config { wake_length: 20.0, wake_rows: 80, ..d() }, true),
    ];
    for (i, (cfg, must_accept)) in cases.iter().enumerate() {
        let m = build(cfg);
        let n_a = cfg.aero_modes;
        let dense = compute_modes_conditioned(&m.pencil, n_a, EigenMethod::Dense, MAX_MODE_CONDITION).unwrap();
        let Some(outer) = outer_modes(&m.pencil, n_a, MAX_MODE_CONDITION) else {
            assert!(!must_accept, "case {i}: the outer path fell back to the dense one");
            continue;
        };
        assert_eq!(outer.len(), dense.len(), "case {i}");
        for (a, b) in outer.iter().zip(&dense) {
            assert!((a.z - b.z).norm() < 1e-12, "case {i}: outer {} vs dense {}", a.z, b.z);
        }
    }
}
