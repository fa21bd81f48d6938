//! The aeroelastic model: signs of the coupling, flutter and divergence (docs/method.md §5.7).

use bemrom::aero::motion::{downwash, freestream_downwash, pitch, plunge};
use bemrom::aeroelastic::coupling::Coupling;
use bemrom::aeroelastic::state_space::AeroelasticModel;
use bemrom::analysis::{beam_of, flutter, steady_wing, AeroModel, AeroOptions};
use bemrom::config::{Config, MeshSpec, SpeedRange};
use bemrom::Error;
use faer::Mat;

/// Strip theory on the Table 1 cantilever: the infinitely long wing (docs/method.md §7).
const STRIP_THEORY: f64 = 2.2635;

fn speed(cfg: &Config) -> f64 {
    point(cfg).speed
}

#[test]
fn rigid_pitch_and_plunge_give_the_steady_lift() {
    // Two rigid "modes", plunge (up) and pitch (nose-up about x = 0.8 b), put through
    // the same coupling and load matrices as the beam modes. Generalised force of the
    // plunge mode = lift: Ξ₀ = q∞ S C_L. So a pitch θ must give −ρU²K_a[0][1] θ =
    // ½ρU² S C_Lα θ and a plunge velocity −ρU C_a[0][0] ḣ = ½ρU² S C_Lα (−ḣ/U).
    let cfg = Config::default();
    let aero = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Aero)
        .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
        .unwrap();
    let mesh = &aero.mesh;
    let motions = vec![plunge(mesh), pitch(mesh, 0.8)];
    let nb = mesh.body_panels();
    let mut e = Mat::zeros(nb, 2);
    let mut f = Mat::zeros(nb, 2);
    let mut s = Mat::zeros(2, nb);
    for (i, m) in motions.iter().enumerate() {
        let (ei, fi) = downwash(mesh, m);
        for k in 0..nb {
            e[(k, i)] = ei[k];
            f[(k, i)] = fi[k];
            s[(i, k)] = -mesh.panels[k].area * mesh.panels[k].normal.dot(&m.displacement[k]);
        }
    }
    let coupling = Coupling { motions, e, f, s, w0: freestream_downwash(mesh) };
    let modes = beam_of(&cfg).modes(2).unwrap();
    let model = AeroelasticModel::new(&aero, &modes, &coupling, &[0.0, 0.0], 1.0);
    let cla = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope
        .wing;
    let expect = 0.5 * mesh.reference_area * cla;
    // 0.1 %: the steady solver's −C_F,x(0) term is the only difference. The steady lift
    // is the infinite wake's (K_a of the static problem); the ROM's K_a and C_a are the
    // truncated wake's, a little less (its steady lift loss, 0.2 % for 10 chords).
    let pitch = -model.ka_steady[(0, 1)];
    assert!((pitch - expect).abs() / expect < 1e-3, "pitch: {pitch} vs {expect}");
    let truncated = -model.ka[(0, 1)];
    assert!(truncated < expect && truncated > 0.99 * expect, "truncated pitch {truncated} vs {expect}");
    assert!((model.ca[(0, 0)] - truncated).abs() / truncated < 1e-3, "plunge: {} vs {truncated}", model.ca[(0, 0)]);
    // A symmetric section at zero incidence carries no steady load.
    assert!(model.f[0].abs() < 1e-10, "f = {:?}", model.f);
}

#[test]
fn flutter_speed_falls_toward_strip_theory_as_the_span_grows() {
    let speeds: Vec<f64> = [1.0, 2.0, 7.0, 20.0, 100.0]
        .iter()
        .map(|&ar| {
            speed(&Config {
                aspect_ratio: ar,
                speeds: SpeedRange { min: 0.5, max: 5.0, count: 46 },
                ..Config::default()
            })
        })
        .collect();
    println!("flutter speed at AR 1, 2, 7, 20, 100: {speeds:?}");
    for w in speeds.windows(2) {
        assert!(w[0] > w[1], "{speeds:?}");
    }
    // The long-wing limit: AR 100 within 0.5 % of the infinitely long flat-plate wing
    // (measured −0.11 %; a 4 % section gives +0.9 %: the 12 % section lifts more than
    // the flat plate, which lowers U_F, and the wing's finite span raises it). The
    // finite wake does not enter: docs/validation.md, wake length.
    assert!((speeds[4] - STRIP_THEORY).abs() / STRIP_THEORY < 0.005, "{speeds:?}");
    assert!(speeds[..4].iter().all(|&u| u > STRIP_THEORY), "{speeds:?}");
}

#[test]
fn thin_section_limit_matches_the_doublet_lattice_reference() {
    // docs/method.md §7: an independent doublet-lattice + P-K computation (flat plate,
    // ±0.14 %) gives 3.3322 (AR 1), 2.8677 (AR 2), 2.4512 (AR 7). A 4 % section on the
    // auto mesh within 3 %: measured −2.4 %, −1.2 %, −0.4 %, below it as a section that
    // lifts more than the flat plate should be (docs/validation.md).
    for (ar, dlm) in [(1.0, 3.3322), (2.0, 2.8677), (7.0, 2.4512)] {
        let cfg = Config { aspect_ratio: ar, thickness_ratio: 0.04, ..Config::default() };
        let u = speed(&cfg);
        assert!((u - dlm).abs() / dlm < 0.03, "AR {ar}: {u} vs DLM {dlm}");
    }
}

/// The flutter point of `cfg` (full order, with the ROM's crossing beside it).
fn point(cfg: &Config) -> bemrom::aeroelastic::FlutterPoint {
    bemrom::Case::of(cfg)
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .unwrap()
        .sweep
        .flutter
        .expect("flutter in range")
}

#[test]
fn the_flutter_speed_does_not_depend_on_the_roms_modes() {
    // U_F is the full-order model's flutter point (docs/method.md §3.11): the mode count
    // only moves the ROM's crossing that Newton's method starts from. Measured on the
    // default: the crossings 2.8267, 2.8083, 2.8014 (20, 40, all 52 well-conditioned
    // modes) against the full-order 2.7864 at each; the bound 1e-9 is Newton's stopping
    // step (1e-7, quadratic) with room.
    let base = Config::default();
    let points: Vec<_> = [10, 20, 40, 80].iter().map(|&n| point(&Config { aero_modes: n, ..base.clone() })).collect();
    let full = points[1].speed;
    for p in &points {
        assert!((p.speed - full).abs() < 1e-9 * full, "{points:?}");
    }
    // The ROM's crossings converge toward it from above, and are not it: the error
    // falls with the modes (1.4 % at 20, 0.5 % with all 52).
    let errors: Vec<f64> = points.iter().map(|p| (p.rom_speed.unwrap() - full) / full).collect();
    assert!(errors.iter().all(|&e| e > 1e-3), "{errors:?}");
    assert!(errors[1] < errors[0] && errors[3] < 0.5 * errors[1], "{errors:?}");
}

#[test]
fn the_flutter_speed_is_converged_in_the_wake_length() {
    // A wake of 20 and of 40 chords at the same δ (80 and 160 rows): U_F within 0.3 %
    // at AR 1, 2, 7 and 20 (measured 0.002–0.04 %). The far wake's vorticity oscillates
    // along the wake at the flutter frequency, so its influence on the wing cancels; its
    // steady part (the lift loss of the truncation) is a divergence question.
    for ar in [1.0, 2.0, 7.0, 20.0] {
        let at = |chords: f64| {
            let rows = (4.0 * chords) as usize;
            speed(&Config { aspect_ratio: ar, wake_length: chords, wake_rows: rows, ..Config::default() })
        };
        let (u20, u40) = (at(20.0), at(40.0));
        assert!((u20 - u40).abs() / u40 < 0.003, "AR {ar}: {u20} (20 chords) vs {u40} (40)");
    }
}

#[test]
fn flutter_speed_is_converged_in_modes_and_mesh() {
    let base = Config::default();
    let (nc, ns) = base.panels();
    let u20 = speed(&base);
    // (The modes: the_flutter_speed_does_not_depend_on_the_roms_modes.)
    // Spanwise: 10 → 20 strips within 0.5 % (measured 0.3 %).
    let u_span = speed(&Config { mesh: MeshSpec::Custom { chordwise: nc, spanwise: 2 * ns }, ..base.clone() });
    assert!((u20 - u_span).abs() / u_span < 0.005, "{u20} vs {u_span}");
    // Chordwise: n_c → 1.5 n_c → 2 n_c, the changes shrink.
    let mesh = |c: usize| MeshSpec::Custom { chordwise: c, spanwise: ns };
    let u_mid = speed(&Config { mesh: mesh(nc * 3 / 2), ..base.clone() });
    let u_fine = speed(&Config { mesh: mesh(2 * nc), ..base.clone() });
    assert!((u_fine - u_mid).abs() < (u_mid - u20).abs(), "{u20} {u_mid} {u_fine}");
}

#[test]
fn divergence_approaches_the_lifting_line_value() {
    // Strip theory on the uniform cantilever diverges at the flat-plate typical section's
    // r_α √(μ̃/(1 + 2a)) = 2.8868; a finite wing later, the more so the shorter. The
    // reference for the long wings is Prandtl's lifting line with the NACA 0012 section's
    // lift slope and aerodynamic centre on the same beam (docs/method.md §7): 3.0626 at
    // AR 20 and 2.9131 at AR 100, above 2.8868 because the tips lose lift where the
    // torsion mode twists most (+1.7 % at AR 100) less the thick section's larger moment
    // slope (−0.9 %). On 32 × 20 panels (the spanwise strips converged to 0.06 % at AR
    // 100: 10, 20, 40 strips 2.9094, 2.9112, 2.9128) within 0.5 % (measured −0.29 %,
    // −0.06 %; the lifting line's own model error, ±0.3 % near the tips).
    let d = |ar: f64, mesh: MeshSpec| {
        bemrom::Case::of(&Config { aspect_ratio: ar, mesh, ..Config::default() })
            .and_then(|case| flutter(&case, false, &mut |_| {}))
            .unwrap()
            .divergence
            .unwrap()
    };
    let auto: Vec<f64> = [2.0, 20.0, 100.0].iter().map(|&ar| d(ar, Config::default().mesh)).collect();
    assert!(auto[0] > auto[1] && auto[1] > auto[2] && auto[2] > 2.8868, "{auto:?}");
    for (ar, reference) in bemrom::reference::analytic::LIFTING_LINE_DIVERGENCE {
        let u = d(ar, MeshSpec::Custom { chordwise: 32, spanwise: 20 });
        assert!((u / reference - 1.0).abs() < 0.005, "AR {ar}: {u} against {reference}");
    }
}

#[test]
fn bad_configurations_give_clear_errors() {
    let base = Config::default();
    let e = bemrom::Case::of(&Config { speeds: SpeedRange { min: 3.0, max: 1.0, count: 10 }, ..base.clone() })
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("speeds.max"), "{e}");
    let e = bemrom::Case::of(&Config { aero_modes: 100_000, ..base.clone() })
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("aero_modes"), "{e}");
    let e = bemrom::Case::of(&Config { struct_modes: 0, ..base.clone() })
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .unwrap_err();
    assert_eq!(e.parameter(), Some("struct_modes"), "{e}");
    assert!(matches!(e, Error::InvalidParameter { .. }));
    // No flutter below 2: a clean None, not an error.
    let r = bemrom::Case::of(&Config { speeds: SpeedRange { min: 0.2, max: 2.0, count: 10 }, ..base })
        .and_then(|case| flutter(&case, false, &mut |_| {}))
        .unwrap();
    assert!(r.sweep.flutter.is_none());
    assert_eq!(r.sweep.branches.len(), 4);
    assert!(r.sweep.branches.iter().all(|b| b.speed.len() == 10 && b.damping.iter().all(|g| *g < 0.0)));
}

#[test]
fn a_real_root_crossing_is_divergence_not_flutter() {
    // With the c.g. ahead of the elastic axis (x_α = −0.1) the default wing diverges
    // (a real root of branch 1 crosses zero, ω = 0) before branch 2 flutters. The
    // zero-frequency crossing must be the static divergence speed, det(K_s + ρU²K_a) = 0,
    // an independent calculation (1e-9 relative: the crossing is refined to a bracket of
    // 1e-10 U), and the flutter point the oscillatory crossing above it.
    // The sweep's roots are the ROM's: their real crossing is the truncated wake's static
    // problem (the reported U_D, the infinite wake's, lies below it).
    let cfg = Config { x_alpha: -0.1, ..Config::default() };
    let model = bemrom::Case::of(&cfg).and_then(|case| bemrom::model::Model::build(&case, &mut |_| {})).unwrap();
    let r = model.analyze(false, &mut |_| {}).unwrap();
    let u_d = model.system().state_divergence_speed().expect("diverges");
    assert!(r.divergence.unwrap() < u_d);
    let real: Vec<_> = r.sweep.crossings.iter().filter(|c| c.frequency == 0.0).collect();
    assert_eq!(real.len(), 1, "{:?}", r.sweep.crossings);
    assert!((real[0].speed - u_d).abs() < 1e-9 * u_d, "real crossing {} against U_D {u_d}", real[0].speed);
    let f = r.sweep.flutter.expect("flutter in range");
    assert!(f.frequency > 0.1 && f.speed > u_d, "{f:?} with U_D {u_d}");
}

/// `cfg` with its elastic axis `d` root semichords aft by a `beam_table` (a step at η = 0
/// to `ea_shift` d), the c.g. held in space (`cg_shift` −d) and I_α and GJ about the new
/// axis (the inertia and gj ratios q: I_α,new = I_cg + m(x_α − d)², and Table 1's GJ is
/// I_α (2Lω_θ/π)², so the moved axis's Table 1 section has GJ × q too); and the same wing
/// with `a` moved by d instead: x_α − d, r_α² − x_α² + (x_α − d)².
fn shifted_and_moved(cfg: &Config, d: f64) -> (Config, Config) {
    use bemrom::config::beam_table::BeamStation;
    let (x, r) = (cfg.x_alpha, cfg.r_alpha);
    let r2 = r * r - x * x + (x - d) * (x - d);
    let q = r2 / (r * r);
    let root = BeamStation { station: 0.0, ei: 1.0, gj: 1.0, mass: 1.0, inertia: 1.0, cg_shift: 0.0, ea_shift: 0.0 };
    let off = |station: f64| BeamStation { station, gj: q, inertia: q, cg_shift: -d, ea_shift: d, ..root };
    let shifted = Config { beam_table: vec![root, off(0.0), off(1.0)], ..cfg.clone() };
    let moved = Config { a: cfg.a + d, x_alpha: x - d, r_alpha: r2.sqrt(), ..cfg.clone() };
    (shifted, moved)
}

#[test]
fn a_shifted_axis_is_the_moved_axis_with_the_cg_held() {
    // Shifting every section's elastic axis by d (ea_shift) is moving the axis (a + d)
    // with the c.g. and the inertia about it held: the beams' matrices agree to
    // round-off (the table's lerp of equal rows is the row; S_α = m x_α − m d against
    // m (x_α − d); measured 3e-17 and 5e-18 of the largest term, bound 1e-15), and every
    // collocation point's arm (x − x_ea) − d against x − (x_ea + d). The root torque of a
    // gust response is about the root's axis line, the straight one through x_ea of the
    // shifted wing and through x_ea + d of the moved: T_shifted = T_moved − d × shear,
    // the air's and the inertia's parts alike (rigid_participation's −∫d(m w − S_α θ)).
    // Measured on the plain wing: frequencies 4e-14, U_F 4e-14, torque 3e-14 (held: the
    // air's alone, 5e-15); bound 1e-11. With a flap and a store the eigensolve itself
    // is the floor: x_α × (1 + 1e-15) alone moves that beam's frequencies by 1.4e-8
    // (measured, the same solver), and the two wings differ by 1.6e-9 (frequencies),
    // 1.1e-10 (U_F), 2.3e-9 (torque; held 1e-15): bound 1e-7, still orders below any
    // modelling change (moving the axis without the table's fix of the c.g. changes U_F
    // by percent).
    use bemrom::aeroelastic::response::ResponseInput;
    use bemrom::model::Model;
    let d = 0.15;
    let mut flapped = Config::default();
    flapped.flap.chord_fraction = 0.2;
    flapped.flap.span_start = 0.5;
    flapped.flap.frequency_ratio = 1.5;
    flapped.point_masses =
        vec![bemrom::config::point_masses::PointMass { station: 0.8, mass: 0.3, offset: -0.4, inertia: 0.01 }];
    for (base, tol) in [(Config::default(), 1e-11), (flapped, 1e-7)] {
        let (shifted, moved) = shifted_and_moved(&base, d);
        let build = |c: &Config| Model::build(&bemrom::Case::of(c).unwrap(), &mut |_| {}).unwrap();
        let (ma, _) = beam_of(&shifted).matrices();
        let (mb, _) = beam_of(&moved).matrices();
        let dm = (&ma - &mb).norm_max() / mb.norm_max();
        assert!(dm < 1e-15, "the mass matrices differ by {dm:e}");
        let (a, b) = (build(&shifted), build(&moved));
        let (fa, fb) = (&a.modes().frequencies, &b.modes().frequencies);
        let worst = fa.iter().zip(fb).map(|(x, y)| (x / y - 1.0).abs()).fold(0.0, f64::max);
        let ua = a.analyze(false, &mut |_| {}).unwrap().sweep.flutter.expect("flutter").speed;
        let ub = b.analyze(false, &mut |_| {}).unwrap().sweep.flutter.expect("flutter").speed;
        eprintln!("M {dm:e}, frequencies {worst:e}, U_F {ua} against {ub}: {:e}", (ua / ub - 1.0).abs());
        assert!(worst < tol, "{fa:?} against {fb:?}");
        assert!((ua / ub - 1.0).abs() < tol, "U_F {ua} against {ub}");
        let names: Vec<&str> = a.response_model().outputs().iter().map(|o| o.name).collect();
        let at = |n: &str| names.iter().position(|m| *m == n).unwrap();
        let (shear, torque) = (at("root_shear"), at("root_torque"));
        for held in [true, false] {
            let ra = a.response_model().at(ResponseInput::Gust, 1.5, 0.3, held);
            let rb = b.response_model().at(ResponseInput::Gust, 1.5, 0.3, held);
            let expect = rb[torque] - rb[shear] * d;
            let err = (ra[torque] - expect).norm() / ra[torque].norm();
            eprintln!("held {held}: torque {:?} against {:?}: {err:e}", ra[torque], expect);
            assert!(err < if held { 1e-11 } else { tol }, "held {held}: {:?} against {:?}", ra[torque], expect);
            assert!((ra[shear] - rb[shear]).norm() < tol * rb[shear].norm());
        }
    }
}

#[test]
fn the_thin_section_limit_is_the_flat_plate_doublet_lattice() {
    // U_F falls with thickness faster the thinner the section (the aerodynamic centre
    // moves forward fastest there): converged, AR 1 gives 3.286, 3.250, 3.204 at t/c
    // 0.01, 0.02, 0.04 (a slope of −3.7 between the first two, −1.25 from 8 % to 12 %), so
    // a line through the 4 % and 12 % wings misses the flat plate by 1.7 % at AR 1. A
    // quadratic in t/c through 1, 2 and 4 % reaches the independent flat-plate doublet
    // lattice (src/reference/analytic.rs, ±0.06–0.14 %): on 64 × 20 panels within 1.5 %
    // at AR 1, 2 and 7 (measured +0.21, +0.16, +0.44 %; the converged values' quadratic
    // gives 3.332 at AR 1, 0.0 %, docs/validation.md).
    let u = |ar: f64, t: f64| {
        let cfg = Config {
            aspect_ratio: ar,
            thickness_ratio: t,
            mesh: MeshSpec::Custom { chordwise: 64, spanwise: 20 },
            ..Config::default()
        };
        flutter(&bemrom::Case::of(&cfg).unwrap(), false, &mut |_| {}).unwrap().sweep.flutter.unwrap().speed
    };
    for (ar, dlm) in bemrom::reference::analytic::DLM_FLUTTER_SPEED {
        let (u1, u2, u4) = (u(ar, 0.01), u(ar, 0.02), u(ar, 0.04));
        // The quadratic through (0.01, u1), (0.02, u2), (0.04, u4) at t/c = 0.
        let limit = (8.0 * u1 - 6.0 * u2 + u4) / 3.0;
        assert!((limit / dlm - 1.0).abs() < 0.015, "AR {ar}: {limit} against {dlm} ({u1}, {u2}, {u4})");
        assert!(u1 > u2 && u2 > u4, "AR {ar}: thickness lowers U_F");
    }
}
