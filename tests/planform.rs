//! The planform (taper and sweep) and the beam along the swept elastic axis
//! (docs/method.md §2.1–§2.2, docs/validation.md "Planform"): geometry, the straight-wing
//! limit, the lift slope of swept and tapered thin wings against an independent vortex
//! lattice, the sweep trend of the flutter speed against modified strip theory, and the
//! mesh convergence of a tapered, swept wing-body.

use bemrom::aeroelastic::coupling::modal_motion;
use bemrom::config::MeshSpec;
use bemrom::geometry::CHORD;
use bemrom::geometry::{Component, Vec3};
use bemrom::reference::analytic::PLANFORM_VLM_CL_ALPHA;
use bemrom::reference::validation::{
    planform_convergence, planform_datcom, planform_lift_slope, sweep_trend_point, SWEEP_TREND_ANGLES,
};
use bemrom::Config;

fn small(cfg: Config) -> Config {
    Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 4 }, wake_rows: 12, aero_modes: 10, ..cfg }
}

#[test]
fn the_mesh_follows_the_planform_and_stays_closed() {
    let cfg = small(Config { taper_ratio: 0.4, sweep_deg: 35.0, ..Config::default() });
    let spec = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let mesh = spec.mesh();
    let plan = spec.planform();
    let s = spec.semispan();
    // Leading and trailing edge and the quarter-chord line at the tip.
    let tan = 35f64.to_radians().tan();
    let c_tip = 0.4 * CHORD;
    assert!((plan.chord(s) - c_tip).abs() < 1e-12);
    assert!((plan.x_at(s, 0.25) - (0.25 * CHORD + s * tan)).abs() < 1e-12);
    let xs: Vec<f64> = mesh.panels.iter().flat_map(|p| p.corners.iter().filter(|c| c.y == s).map(|c| c.x)).collect();
    let (lo, hi) = xs.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!((lo - plan.leading_edge(s)).abs() < 1e-12 && (hi - (plan.leading_edge(s) + c_tip)).abs() < 1e-12);
    // The exposed planform area: reference area, and half the wetted area of a thin wing.
    assert!((mesh.reference_area - s * CHORD * 0.7).abs() < 1e-12);
    // Closed (Σ s n = 0 with the mirror image, docs/method.md §5.1) and watertight.
    assert!(mesh.closure().norm() < 1e-12 * mesh.wetted_area(), "{:?}", mesh.closure());
    // Each wake strip leaves its own trailing edge, streamwise: row 0's corners at the
    // trailing-edge nodes, every edge of a strip parallel to x̂.
    let ys = &mesh.strip_edges;
    for (j, p) in mesh.wake.iter().take(mesh.strips()).enumerate() {
        let te = |y: f64| plan.leading_edge(y) + plan.chord(y);
        assert!((p.corners[0] - Vec3::new(te(ys[j]), ys[j], 0.0)).norm() < 1e-12, "strip {j}");
        assert!((p.corners[3] - Vec3::new(te(ys[j + 1]), ys[j + 1], 0.0)).norm() < 1e-12, "strip {j}");
        let (a, b) = (p.corners[1] - p.corners[0], p.corners[2] - p.corners[3]);
        assert!(a.y.abs() < 1e-12 && b.y.abs() < 1e-12 && (a.x - b.x).abs() < 1e-12);
    }
}

#[test]
fn the_beam_lies_along_the_swept_elastic_axis() {
    // With taper the elastic axis x_ea(y) = x_LE + (1 + a) b(y) is straight: its sweep
    // from the planform, its length s/cos Λ_ea.
    let cfg = small(Config { taper_ratio: 0.5, sweep_deg: 30.0, a: -0.2, ..Config::default() });
    let beam = bemrom::analysis::beam_of(&cfg);
    let spec = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let plan = spec.planform();
    let s = spec.semispan();
    let f = 0.5 * (1.0 + cfg.a);
    let tan = (plan.x_at(s, f) - plan.x_at(0.0, f)) / s;
    let mid = (plan.x_at(0.5 * s, f) - plan.x_at(0.0, f)) / (0.5 * s);
    assert!((tan - mid).abs() < 1e-12, "straight: {tan} {mid}");
    assert!((beam.sweep.tan() - tan).abs() < 1e-12);
    assert!((beam.length - s * (1.0 + tan * tan).sqrt()).abs() < 1e-12);
    // Table 1 keeps its meaning: the uncoupled frequencies of the beam of that length.
    let uncoupled = bemrom::structure::beam::Beam {
        section: bemrom::structure::beam::Section { unbalance: 0.0, ..beam.section },
        tip: bemrom::structure::beam::Section { unbalance: 0.0, ..beam.section },
        ..beam.clone()
    };
    let w = uncoupled.modes(3).unwrap().frequencies;
    assert!((w[0] - cfg.sigma).abs() < 1e-3 * cfg.sigma && w.iter().any(|w| (w - 1.0).abs() < 1e-3), "{w:?}");
}

#[test]
fn a_point_moves_with_the_beam_section_through_it() {
    // Mode 1 of a swept wing: the collocation points on the elastic axis move by w alone,
    // a point Δn aft of it (normal to the axis) by w − θΔn, and a point whose projection
    // falls inboard of the clamped root does not move.
    let cfg = Config {
        mesh: MeshSpec::Custom { chordwise: 8, spanwise: 16 },
        ..small(Config { sweep_deg: 40.0, ..Config::default() })
    };
    let mesh = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh();
    let modes = bemrom::analysis::beam_of(&cfg).modes(2).unwrap();
    let x_ea = 1.0 + cfg.a;
    let (es, en) = modes.beam.axes();
    for mode in 0..2 {
        let m = modal_motion(&mesh, &modes, mode, x_ea);
        let mut inboard = 0;
        for (k, p) in mesh.panels.iter().enumerate() {
            if mesh.components[k] != Component::Wing {
                continue;
            }
            let r = p.centroid;
            let s = (r.x - x_ea) * es[0] + r.y * es[1];
            let n = (r.x - x_ea) * en[0] + r.y * en[1];
            let d = m.displacement[k];
            if s <= 0.0 {
                assert!(d.norm() == 0.0, "panel {k} inboard of the root moves: {d:?}");
                inboard += 1;
                continue;
            }
            // Beyond the tip the point moves rigidly with the tip section: its w grows
            // by the slope times its distance past the tip.
            let l = modes.beam.length;
            let sec = modes.at(mode, s.min(l));
            let beyond = (s - l).max(0.0);
            assert!((d.z - (sec.w - sec.theta * n + sec.slope * beyond)).abs() < 1e-12, "panel {k}");
            // Rotation: slope about ê_n, twist about ê_s.
            let rot = m.rotation[k];
            let expected = Vec3::new(en[0], en[1], 0.0) * sec.slope + Vec3::new(es[0], es[1], 0.0) * sec.theta;
            assert!((rot - expected).norm() < 1e-12);
        }
        // At 40° the root triangle ahead of the axis holds panels (the leading edge
        // x = y tan Λ inboard of y = (1 + a) sin Λ cos Λ ≈ 0.39 projects ahead of the
        // beam's root).
        assert!(inboard > 0);
    }
}

#[test]
fn the_straight_wing_is_the_limit_of_small_taper_and_sweep() {
    // Exactly λ = 1, Λ = 0 is the rectangular wing (tests/wasm.rs's goldens, 1e-9). The
    // flutter speed is continuous there: a sweep of ±0.05° and a taper of 0.999 move it
    // by less than 1e-4 (linear in the sweep: dU_F/dΛ ~ 0.2 % per degree near 0, see
    // the sweep trend; 0.05° is 1e-4 of it), and with opposite signs for ±Λ.
    let base = small(Config::default());
    let speed = |cfg: &Config| {
        bemrom::Case::of(cfg)
            .and_then(|case| bemrom::analysis::flutter(&case, false, &mut |_| {}))
            .unwrap()
            .sweep
            .flutter
            .unwrap()
            .speed
    };
    let u0 = speed(&base);
    let up = speed(&Config { sweep_deg: 0.05, ..base.clone() });
    let down = speed(&Config { sweep_deg: -0.05, ..base.clone() });
    let taper = speed(&Config { taper_ratio: 0.999, ..base.clone() });
    for (name, u) in [("+0.05°", up), ("−0.05°", down), ("λ 0.999", taper)] {
        assert!((u / u0 - 1.0).abs() < 1e-3, "{name}: {u} against {u0}");
        assert!(u != u0, "{name}: the planform has no effect");
    }
}

#[test]
fn lift_slope_of_swept_and_tapered_wings_against_the_vortex_lattice() {
    // bemrom's thick (t/c 0.04) wing lifts more than the thin lattice: the rectangular
    // wing by +3.5 % (the section's thickness, ~2.5–3 %, and the auto mesh's ~1 %).
    // Sweep and taper must not change that excess by more than 1.5 % (the lattice's own
    // extrapolation uncertainty is ~0.5 %, the mesh error of bemrom's sheared panels
    // ~1 % at 45°). Measured: −0.6 to +1.4 % (Λ −30° and 45°).
    let rect = PLANFORM_VLM_CL_ALPHA[0];
    let excess = planform_lift_slope(rect.0, rect.1, rect.2).unwrap() / rect.3;
    assert!((1.0..1.06).contains(&excess), "rectangular: {excess}");
    for (ar, taper, sweep, vlm) in &PLANFORM_VLM_CL_ALPHA[1..] {
        let ours = planform_lift_slope(*ar, *taper, *sweep).unwrap();
        let rel = ours / vlm / excess;
        assert!((rel - 1.0).abs() < 0.015, "λ {taper} Λ {sweep}: {ours} against {vlm} ({rel})");
        // A second, published reference: the DATCOM formula, within its stated ±5 %.
        // (It lies 3–7.5 % above the lattice here: it assumes a near-elliptic loading.)
        let datcom = planform_datcom(*ar, *taper, *sweep);
        assert!((ours / datcom - 1.0).abs() < 0.05, "DATCOM λ {taper} Λ {sweep}: {ours} against {datcom}");
    }
    let datcom = planform_datcom(rect.0, rect.1, rect.2);
    assert!((excess * rect.3 / datcom - 1.0).abs() < 0.05, "DATCOM rectangular: {datcom}");
}

#[test]
fn sweep_trend_of_the_flutter_speed_against_modified_strip_theory() {
    // U_F(Λ)/U_F(0) of the uniform Table 1 cantilever (AR 7), bemrom against the
    // modified strip theory of Barmby, Cunningham & Garrick (NACA Rep. 1014) on the same
    // beam. The strip theory omits the tip and root effects and the spanwise-flow terms
    // beyond the bending-slope incidence, which grow with tan Λ: 3 % allowed below 30°,
    // 4 % from 30° (measured: −3.6 % at −30°, where divergence is 20 % above the flutter
    // speed, −1.5 % at −15°, +0.5 % at 15°, −0.2 % at 30°, −2.4 % at 45°).
    // Both give the sweep's signature: U_F rises for sweep back and for sweep forward.
    let (zero, zero_strip) = sweep_trend_point(0.0).unwrap();
    // The strip theory's unswept point is the strip-theory limit of docs/method.md §7.
    assert!((zero_strip - 2.2635).abs() < 1e-3, "{zero_strip}");
    for sweep in SWEEP_TREND_ANGLES {
        let (ours, strip) = sweep_trend_point(sweep).unwrap();
        let (r, rs) = (ours / zero, strip / zero_strip);
        let tol = if sweep.abs() < 30.0 { 0.03 } else { 0.04 };
        println!("Λ {sweep}: {r} against strip theory {rs} ({:+.1} %)", 100.0 * (r / rs - 1.0));
        assert!((r / rs - 1.0).abs() < tol, "Λ {sweep}: {r} against strip theory {rs}");
        assert!(r > 1.0 && rs > 1.0, "Λ {sweep}: {r} {rs}");
    }
}

#[test]
fn flutter_speed_of_a_tapered_swept_wing_body_converges_with_the_mesh() {
    // λ 0.5, Λ 30°, D/c 0.4, AR 2: 16×8, 24×12, 36×18. The differences shrink
    // (ratio < 0.8; measured 0.74, order ~0.8 in the refinement 1.5), all from above,
    // and the finest is within 1 % of the Richardson extrapolation (measured 0.55 %).
    let (speeds, extrapolated) = planform_convergence().unwrap();
    let (d1, d2) = (speeds[1] - speeds[0], speeds[2] - speeds[1]);
    assert!(d1 < 0.0 && d2 < 0.0 && d2 / d1 < 0.8, "{speeds:?}");
    assert!((speeds[2] / extrapolated - 1.0).abs() < 0.01, "{speeds:?} → {extrapolated}");
}

/// The lowest root in (lo, hi) of f, by scanning and bisection.
fn first_root(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let n = 400;
    let mut a = lo;
    let mut fa = f(a);
    for i in 1..=n {
        let b = lo + (hi - lo) * i as f64 / n as f64;
        let fb = f(b);
        if fa.signum() != fb.signum() {
            let (mut x0, mut x1, mut f0) = (a, b, fa);
            for _ in 0..80 {
                let m = 0.5 * (x0 + x1);
                let fm = f(m);
                if fm.signum() == f0.signum() {
                    x0 = m;
                    f0 = fm;
                } else {
                    x1 = m;
                }
            }
            return 0.5 * (x0 + x1);
        }
        a = b;
        fa = fb;
    }
    panic!("no root in ({lo}, {hi})");
}

/// RK4 for y′ = g(s, y) from 0 to `length` in `steps` steps.
fn rk4<const N: usize>(g: &dyn Fn(f64, &[f64; N]) -> [f64; N], y0: [f64; N], length: f64, steps: usize) -> [f64; N] {
    let h = length / steps as f64;
    let mut y = y0;
    let add = |y: &[f64; N], k: &[f64; N], c: f64| -> [f64; N] { std::array::from_fn(|i| y[i] + c * k[i]) };
    for n in 0..steps {
        let s = n as f64 * h;
        let k1 = g(s, &y);
        let k2 = g(s + 0.5 * h, &add(&y, &k1, 0.5 * h));
        let k3 = g(s + 0.5 * h, &add(&y, &k2, 0.5 * h));
        let k4 = g(s + h, &add(&y, &k3, h));
        y = std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    y
}

#[test]
fn a_linearly_tapered_beam_against_shooting() {
    // EI, GJ, m, I_α linear from the root to tip values 0.3, 0.5, 0.4 and 0.2 of the
    // root's, no unbalance (bending and torsion uncouple): the first bending and torsion
    // frequencies of the finite elements against an independent solution of the ODEs,
    // (EI w″)″ = ω² m w and (GJ θ′)′ + ω² I_α θ = 0, clamped–free, by shooting (RK4,
    // 4000 steps; the root of the end conditions' determinant by bisection). 50 Hermite
    // elements converge as h⁴ (bending within 1e-6); the linear torsion elements as h²,
    // from above: (π/2 · 1/50)²/12 ≈ 8e-5 for a uniform beam's first mode, so 1e-4.
    let cfg = Config {
        x_alpha: 0.0,
        beam_taper: bemrom::config::BeamTaper { ei: 0.3, gj: 0.5, mass: 0.4, inertia: 0.2 },
        ..Config::default()
    };
    let beam = bemrom::analysis::beam_of(&cfg);
    assert!(beam.tip.ei == 0.3 * beam.section.ei && beam.tip.unbalance == 0.0);
    let w = beam.modes(4).unwrap().frequencies;
    let (r, t, l) = (beam.section, beam.tip, beam.length);
    let lin = |a: f64, b: f64, s: f64| a + (b - a) * s / l;
    // Bending: y = [w, w′, M = EI w″, V = M′]; M″ = ω² m w.
    let bending = |om: f64| -> f64 {
        let g = |s: f64, y: &[f64; 4]| [y[1], y[2] / lin(r.ei, t.ei, s), y[3], om * om * lin(r.mass, t.mass, s) * y[0]];
        let a = rk4(&g, [0.0, 0.0, 1.0, 0.0], l, 4000);
        let b = rk4(&g, [0.0, 0.0, 0.0, 1.0], l, 4000);
        a[2] * b[3] - a[3] * b[2]
    };
    // Torsion: y = [θ, T = GJ θ′]; T′ = −ω² I θ; free end T(L) = 0.
    let torsion = |om: f64| -> f64 {
        let g = |s: f64, y: &[f64; 2]| [y[1] / lin(r.gj, t.gj, s), -om * om * lin(r.inertia, t.inertia, s) * y[0]];
        rk4(&g, [0.0, 1.0], l, 4000)[1]
    };
    let wb = first_root(&bending, 0.05, 2.0);
    let wt = first_root(&torsion, 0.05, 3.0);
    let near = |x: f64| w.iter().map(|v| (v / x - 1.0).abs()).fold(f64::MAX, f64::min);
    assert!(near(wb) < 1e-6, "bending {wb} against {w:?}");
    assert!(near(wt) < 1e-4, "torsion {wt} against {w:?}");
    // And they differ from the uniform beam's (σ = 0.4, 1): the taper acts.
    assert!((wb / cfg.sigma - 1.0).abs() > 0.05 && (wt - 1.0).abs() > 0.05, "{wb} {wt}");
}

#[test]
fn an_si_structure_with_tip_values_gives_the_tapered_beam() {
    use bemrom::structure::dimensional::Dimensional;
    let text = r#"{"ei": 2.0e4, "gj": 1.5e4, "mass": 3.0, "inertia": 0.05, "elastic_axis": 0.4,
        "centre_of_gravity": 0.45, "chord": 0.5, "semispan": 2.0, "density": 1.225,
        "ei_tip": 5.0e3, "gj_tip": 6.0e3, "mass_tip": 1.5, "inertia_tip": 0.0125}"#;
    let d = Dimensional::from_json(text).unwrap();
    let (cfg, _) = d.apply(&Config::default()).unwrap();
    let t = cfg.beam_taper;
    assert!((t.ei - 0.25).abs() < 1e-12 && (t.gj - 0.4).abs() < 1e-12);
    assert!((t.mass - 0.5).abs() < 1e-12 && (t.inertia - 0.25).abs() < 1e-12);
    // The beam's tip section is the root's times the ratios; without tip values, uniform.
    let beam = bemrom::analysis::beam_of(&cfg);
    assert!((beam.tip.ei / beam.section.ei - 0.25).abs() < 1e-12);
    let plain = Dimensional { ei_tip: None, gj_tip: None, mass_tip: None, inertia_tip: None, ..d };
    let uniform = bemrom::analysis::beam_of(&plain.apply(&Config::default()).unwrap().0);
    assert_eq!(uniform.tip, uniform.section);
    // A tip section lighter in inertia than its unbalance allows is refused by name.
    let heavy =
        Config { beam_taper: bemrom::config::BeamTaper { mass: 30.0, ..Default::default() }, ..Config::default() };
    let e = heavy.validate().unwrap_err();
    assert_eq!(e.parameter(), Some("beam_taper.mass"), "{e}");
    // A bad tip value is named.
    let bad = text.replace("\"mass_tip\": 1.5", "\"mass_tip\": -1");
    let e = Dimensional::from_json(&bad).unwrap().apply(&Config::default()).unwrap_err();
    assert_eq!(e.parameter(), Some("structure.mass_tip"), "{e}");
    // Swept, the beam is longer than the semispan and ω_θ refers to it: the round trip
    // through the dimensionless parameters keeps GJ.
    let base = Config { sweep_deg: 30.0, ..Config::default() };
    let (swept, scales) = plain.apply(&base).unwrap();
    let back = Dimensional::from_config(&swept, plain.chord, scales.omega_theta, plain.density);
    assert!((back.gj / plain.gj - 1.0).abs() < 1e-12 && (back.ei / plain.ei - 1.0).abs() < 1e-12, "{back:?}");
}

#[test]
fn the_cli_draws_and_exports_a_tapered_swept_wing_body() {
    // The mesh view's SVG names the planform, the OBJ holds both halves of every panel
    // (wing, cap, body), and the flutter run of the same configuration gives a flutter
    // point (16 × 8 panels to keep it cheap).
    let dir = std::env::temp_dir().join(format!("bemrom-planform-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, obj) = (dir.join("mesh.svg"), dir.join("mesh.obj"));
    let args = ["--taper-ratio", "0.4", "--sweep-deg", "35", "--body-diameter-ratio", "0.4"];
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_bemrom"))
        .args(["mesh", "--format", "json", "--svg", svg.to_str().unwrap(), "--obj", obj.to_str().unwrap()])
        .args(args)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("λ 0.4, Λ 35°"), "the SVG's title");
    let cfg = Config { taper_ratio: 0.4, sweep_deg: 35.0, body_diameter_ratio: 0.4, ..Config::default() };
    let mesh = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh();
    let faces = std::fs::read_to_string(&obj).unwrap().lines().filter(|l| l.starts_with("f ")).count();
    assert_eq!(faces, 2 * mesh.body_panels());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_bemrom"))
        .args(["flutter", "--format", "json", "--mesh", "custom", "--mesh-chordwise", "16", "--mesh-spanwise", "8"])
        .args(args)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let speed = v["flutter"]["speed"].as_f64().unwrap();
    assert!(speed > 2.8 && speed < 6.0, "{speed}");
    std::fs::remove_dir_all(&dir).ok();
}
