//! Wing-body configurations: the fuselage mesh, its junction with the wing,
//! the wake's root edge along the body, and the steady flow.

use std::collections::HashMap;

use bemrom::config::Config;
use bemrom::geometry::fuselage::{FuselageSpec, Seam};
use bemrom::geometry::{Component, Mesh, Vec3};
use bemrom::reference::analytic::ellipsoid_potential_factor;
use bemrom::reference::validation::ellipsoid_errors;

fn wing_body(aspect_ratio: f64, diameter: f64) -> Config {
    Config { aspect_ratio, body_diameter_ratio: diameter, ..Config::default() }
}

fn mesh_of(cfg: &Config) -> Mesh {
    bemrom::Case::of(cfg).map(|c| c.wing().clone()).unwrap().mesh()
}

/// An edge as the bit patterns of its end points, in a fixed order.
type EdgeKey = [u64; 6];

fn edge_key(a: &Vec3, b: &Vec3) -> EdgeKey {
    let bits = |p: &Vec3| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
    let (pa, pb) = (bits(a), bits(b));
    let (lo, hi) = if pa <= pb { (pa, pb) } else { (pb, pa) };
    [lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]]
}

/// Every non-degenerate panel edge with the components of the panels that have it.
fn edges(mesh: &Mesh) -> HashMap<EdgeKey, (Vec3, Vec3, Vec<Component>)> {
    let mut out: HashMap<EdgeKey, (Vec3, Vec3, Vec<Component>)> = HashMap::new();
    for (p, c) in mesh.panels.iter().zip(&mesh.components) {
        for q in 0..4 {
            let (a, b) = (p.corners[q], p.corners[(q + 1) % 4]);
            if a == b {
                continue; // the repeated corner of a triangle
            }
            out.entry(edge_key(&a, &b)).or_insert_with(|| (a, b, Vec::new())).2.push(*c);
        }
    }
    out
}

#[test]
fn wing_body_surface_is_closed_and_watertight() {
    // The last case has no cylinder ahead of or behind the root chord: the nose ends at
    // the leading edge and the tail starts at the trailing edge.
    let tight = bemrom::config::Fuselage { length: 1.2, wing_position: 0.1, nose_length: 0.1, tail_length: 0.1 };
    for (ar, d, fuselage) in [
        (2.0, 0.4, Default::default()),
        (7.0, 0.4, Default::default()),
        (1.0, 0.4, Default::default()),
        (2.0, 1.0, Default::default()),
        (2.0, 0.4, tight),
    ] {
        let mesh = mesh_of(&Config { fuselage, ..wing_body(ar, d) });
        // Σ s n over the mirrored closed surface: zero up to round-off (the vector area of
        // each quadrilateral is exact, so a watertight mesh sums to 1e-15 of its area).
        let closure = mesh.closure().norm() / mesh.wetted_area();
        assert!(closure < 1e-13, "AR {ar}, D/c {d}: |Σ s n|/S = {closure:e}");
        // Watertight: every edge belongs to exactly two panels, except the edges in the
        // symmetry plane y = 0, which the mirror image closes.
        let mut junction = 0;
        for (a, b, owners) in edges(&mesh).values() {
            if a.y == 0.0 && b.y == 0.0 {
                assert_eq!(owners.len(), 1, "AR {ar}: symmetry-plane edge {a:?}–{b:?} has {owners:?}");
                continue;
            }
            assert_eq!(owners.len(), 2, "AR {ar}: edge {a:?}–{b:?} belongs to {owners:?}");
            if owners.contains(&Component::Body) && !owners.iter().all(|c| *c == Component::Body) {
                // A junction edge: one body and one wing panel.
                assert!(owners.contains(&Component::Wing), "{owners:?}");
                junction += 1;
            }
        }
        // The root contour has 2n_c edges (n_c on each surface).
        let (nc, _) = Config { fuselage, ..wing_body(ar, d) }.panels();
        assert_eq!(junction, 2 * nc, "AR {ar}: junction edges");
    }
}

#[test]
fn junction_nodes_lie_on_the_cylinder_and_the_section() {
    let cfg = wing_body(2.0, 0.4);
    let spec = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let mesh = spec.mesh();
    let r = spec.root_y();
    assert!((r - 0.4).abs() < 1e-15, "R = D/2 = 0.4 mesh units (c = 2)");
    for &i in &mesh.sections[0] {
        let p = &mesh.panels[i];
        for c in &p.corners[0..2] {
            // The root corners: on the cylinder y² + z² = R² and on the NACA 0012 surface.
            assert!((c.y * c.y + c.z * c.z - r * r).abs() < 1e-14, "{c:?}");
            let zt = bemrom::geometry::naca::half_thickness(c.x / 2.0, 0.12) * 2.0;
            assert!((c.z.abs() - zt).abs() < 1e-12, "{c:?} vs z_t {zt}");
        }
    }
}

#[test]
fn body_normals_point_into_the_fluid() {
    let mesh = mesh_of(&wing_body(2.0, 0.4));
    let mut body = 0;
    for (p, c) in mesh.panels.iter().zip(&mesh.components) {
        if *c == Component::Body {
            // Away from the axis: the outward normal of a body of revolution has a
            // positive radial component at every panel.
            let radial = Vec3::new(0.0, p.centroid.y, p.centroid.z);
            assert!(p.normal.dot(&radial) > 0.0, "{p:?}");
            body += 1;
        }
    }
    let f = FuselageSpec::from_config(&wing_body(2.0, 0.4));
    assert_eq!(body, f.panel_count());
    assert_eq!(mesh.body_panels(), Config { body_diameter_ratio: 0.4, ..Config::default() }.body_panels());
}

#[test]
fn wetted_area_converges_under_refinement() {
    // The body alone as a prolate spheroid, a = 2, b = 1: S = 2πb²(1 + (a/(b e)) asin e).
    let (a, b) = (2.0f64, 1.0f64);
    let e = (1.0 - b * b / (a * a)).sqrt();
    let exact = std::f64::consts::PI * b * b * (1.0 + a / (b * e) * e.asin()); // half body
    let errs: Vec<f64> = [4, 8, 16]
        .iter()
        .map(|&n| {
            let mesh = FuselageSpec::alone(b, a, 0.0, a, [n, n / 2, 0]).mesh_alone();
            (mesh.wetted_area() - exact).abs() / exact
        })
        .collect();
    // Flat panels inscribed in a curved surface: second order, ×4 per halving of the size.
    assert!(errs[2] < 0.01, "{errs:?}");
    assert!(errs[1] < 0.3 * errs[0] && errs[2] < 0.3 * errs[1], "{errs:?}");

    // The wing-body's body (the cylinder with the root cut out): every count doubles
    // with the wing's chordwise count; the area converges at second order.
    let body_area = |nc: usize| {
        let cfg = Config {
            body_diameter_ratio: 0.4,
            mesh: bemrom::config::MeshSpec::Custom { chordwise: nc, spanwise: 4 },
            ..Config::default()
        };
        let mut spec = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
        if let Some(b) = spec.body.as_mut() {
            b.cap_panels = nc / 4;
            b.side_panels = nc / 4;
        }
        let mesh = spec.mesh();
        mesh.panels
            .iter()
            .zip(&mesh.components)
            .filter(|(_, c)| **c == Component::Body)
            .map(|(p, _)| p.area)
            .sum::<f64>()
    };
    let s: Vec<f64> = [16, 32, 64].iter().map(|&n| body_area(n)).collect();
    let (d1, d2) = ((s[1] - s[0]).abs(), (s[2] - s[1]).abs());
    assert!(d2 < 0.35 * d1, "body areas {s:?}: differences {d1:e}, {d2:e}");
    // At second order the error of the finest mesh is about d2/3 (Richardson): ~0.1 %.
    assert!(d2 / 3.0 / s[2] < 2e-3, "body areas {s:?}");
}

#[test]
fn wake_root_edge_runs_along_the_body_side_line() {
    let cfg = wing_body(2.0, 0.4);
    let spec = bemrom::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let mesh = spec.mesh();
    let f = spec.body.clone().unwrap();
    let r = f.radius;
    let seams = f.seams();
    let xs = f.station_x();
    let naz = f.azimuthal();
    let n = f.side_panels;
    let base = mesh.body_panels() - f.panel_count();
    // Behind the trailing edge every segment, to the tail's tip, carries the wake's
    // root edge on its side line ψ = 0: the stencils must not cross it.
    let first = seams.iter().position(|s| *s == Seam::Wake).unwrap();
    assert_eq!(xs[first], 2.0, "the wake seam starts at the trailing edge");
    assert!(seams[first..].iter().all(|s| *s == Seam::Wake), "{seams:?}");
    let side: Vec<Vec3> = (first..seams.len())
        .map(|i| {
            let lower = &mesh.panels[base + i * naz + n - 1];
            assert!(mesh.stencils[base + i * naz + n - 1].lines[1].after.is_empty(), "segment {i} crosses the wake");
            assert!(mesh.stencils[base + i * naz + n].lines[1].before.is_empty(), "segment {i} crosses the wake");
            lower.corners[1] // the node on the side line at the segment's start
        })
        .collect();
    assert_eq!((side[0].y, side[0].z), (r, 0.0), "the trailing edge's root node");
    // Strip 0's wake elements: the inner edge runs through the body's side-line nodes
    // (exactly: cut at them) and reaches the symmetry plane behind the tail.
    let strips = mesh.strips();
    let tail_tip = *xs.last().unwrap();
    let mut on_body = 0;
    for e in &mesh.wake_elements {
        let c = &e.panel.corners;
        if (c[3].y - mesh.strip_edges[1]).abs() > 1e-12 || e.weights[0].0 % strips != 0 {
            continue; // not strip 0
        }
        for p in &c[0..2] {
            assert_eq!(p.z, 0.0);
            if p.x >= tail_tip {
                assert_eq!(p.y, 0.0, "behind the tail the inner edge is on the symmetry plane: {p:?}");
            } else if let Some(node) = side.iter().find(|s| s.x == p.x) {
                assert_eq!(p.y, node.y, "{p:?} is a side-line node");
                on_body += 1;
            } else {
                // Between nodes: on the straight side-line segment through them.
                let k = side.iter().position(|s| s.x > p.x).unwrap_or(side.len() - 1);
                let (a, b) = (side[k - 1], side[k]);
                let y = a.y + (b.y - a.y) * (p.x - a.x) / (b.x - a.x);
                assert!((p.y - y).abs() < 1e-12, "{p:?} off the side line ({y})");
            }
        }
    }
    assert!(on_body >= side.len(), "every side-line node is a wake node ({on_body})");
    // Ahead of the wing the two grids are one.
    let open = (0..seams.len()).find(|&i| seams[i] == Seam::Open).unwrap();
    assert_eq!(mesh.stencils[base + open * naz + n - 1].lines[1].after.len(), 2);
}

/// C_Lα by pressure integration and from the Trefftz-plane circulation, per radian.
fn lift_slopes(aspect_ratio: f64, diameter: f64) -> (f64, f64) {
    let r = bemrom::Case::of_purpose(&wing_body(aspect_ratio, diameter), bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap();
    (r.slope.wing, r.slope.circulation)
}

#[test]
fn wing_body_lift_against_the_wing_alone_and_slender_body_theory() {
    let mut previous = f64::INFINITY;
    for ar in [1.0, 2.0, 7.0] {
        let (alone, _) = lift_slopes(ar, 0.0);
        let (pressure, trefftz) = lift_slopes(ar, 0.4);
        // Momentum: the pressure integral over wing and body and the Trefftz-plane lift
        // of the wake (strip 0 spanning the body to the symmetry plane) agree within 5 %
        // (measured −4.0 % at AR 1). As for the wing alone (tests/steady.rs,
        // `lift_gap_is_the_flat_wakes_and_vanishes_with_thickness`: −2.5 % at AR 1) the
        // flat wake carries a force in the thickness flow, here the body's too.
        println!("AR {ar}: pressure / Trefftz − 1 = {:.4}", pressure / trefftz - 1.0);
        assert!((pressure - trefftz).abs() / pressure < 0.05, "AR {ar}: {pressure} vs {trefftz}");
        // Favourable interference, falling with the aspect ratio (the paper's §V), and
        // close to slender-body theory's (K_W(B) + K_B(W)) ≈ (1 + r/s_m)² with s_m the
        // combination's semispan: exact as AR → 0, within 3 % here (AR 1: 1.359 vs 1.361).
        let ratio = pressure / alone;
        let slender = bemrom::reference::validation::slender_body_factor(0.4, ar);
        assert!(ratio > 1.0 && ratio < previous, "AR {ar}: ratio {ratio}, previous {previous}");
        assert!((ratio - slender).abs() / slender < 0.03, "AR {ar}: {ratio} vs slender body {slender}");
        previous = ratio;
    }
}

#[test]
fn fuselage_alone_reproduces_the_ellipsoid_flow() {
    // With no cylinder and equal caps the fuselage is the 2:1 prolate spheroid of
    // docs/method.md §7: k = 0.21002, C_p,min = −0.46414.
    let k = ellipsoid_potential_factor(2.0, 1.0);
    let mesh = FuselageSpec::alone(1.0, 2.0, 0.0, 2.0, [12, 12, 0]).mesh_alone();
    let e = ellipsoid_errors(&mesh, 2.0, 1.0).unwrap();
    // Same bounds as the ellipsoid mesher's test (tests/steady.rs) at the same 24 × 24
    // resolution: φ within 1 % of kUx, the fitted k within 0.5 %, C_p,min within 0.02.
    assert!(e.potential < 0.01, "{e:?}");
    assert!((e.k_fit - k).abs() / k < 0.005, "{e:?}");
    assert!((e.cp_min - -0.46414).abs() < 0.02, "{e:?}");
}

#[test]
fn bad_wing_body_geometry_is_refused_with_the_parameter_named() {
    let cases: [(Config, &str); 5] = [
        (wing_body(0.15, 0.4), "body_diameter_ratio"), // wider than the two wings
        (wing_body(2.0, 0.1), "body_diameter_ratio"),  // the 12 % root does not fit
        (
            Config {
                fuselage: bemrom::config::Fuselage { wing_position: 0.5, ..Default::default() },
                ..wing_body(2.0, 0.4)
            },
            "fuselage.wing_position", // the leading edge on the nose
        ),
        (
            Config {
                fuselage: bemrom::config::Fuselage { wing_position: 4.0, ..Default::default() },
                ..wing_body(2.0, 0.4)
            },
            "fuselage.wing_position", // the trailing edge on the tail
        ),
        (
            Config {
                fuselage: bemrom::config::Fuselage { length: f64::NAN, ..Default::default() },
                ..wing_body(2.0, 0.4)
            },
            "fuselage.length",
        ),
    ];
    for (cfg, name) in cases {
        let err = cfg.validate().expect_err(name);
        assert_eq!(err.parameter(), Some(name), "{err}");
        assert!(bemrom::Case::of(&cfg).map(|c| c.wing().clone()).is_err());
    }
    // The fuselage's lengths do not matter for the wing alone.
    let ok =
        Config { fuselage: bemrom::config::Fuselage { wing_position: 0.0, ..Default::default() }, ..Config::default() };
    ok.validate().unwrap();
}

fn aero_model(cfg: &Config) -> bemrom::analysis::AeroModel {
    bemrom::Case::of_purpose(cfg, bemrom::Purpose::Aero)
        .and_then(|case| {
            bemrom::analysis::AeroModel::build(
                case.wing(),
                case.config(),
                bemrom::analysis::AeroOptions::default(),
                &mut |_| {},
            )
        })
        .unwrap()
}

#[test]
fn unsteady_wing_body_lift_at_zero_frequency_is_the_steady_lift() {
    use bemrom::analysis::AeroSolver;
    use faer::c64;
    let cfg = wing_body(2.0, 0.4);
    let steady = bemrom::Case::of_purpose(&cfg, bemrom::Purpose::Steady)
        .and_then(|case| bemrom::analysis::steady_wing(&case, 0.0, &mut |_| {}))
        .unwrap()
        .slope
        .wing;
    let m = aero_model(&cfg);
    // The whole configuration (body too) pitching or plunging slowly: α = θ, α = −ḣ/U,
    // through the wake pencil, the ROM and the pressure of the wing and the body.
    let k = 1e-5;
    let pitch = bemrom::aero::motion::pitch(&m.mesh, 0.8);
    let plunge = bemrom::aero::motion::plunge(&m.mesh);
    let cl_pitch = m.harmonic_response(&pitch, 0.8, k, AeroSolver::Rom).cl;
    let cl_plunge = m.harmonic_response(&plunge, 0.8, k, AeroSolver::Rom).cl / c64::new(0.0, -k);
    for (name, v) in [("pitch", cl_pitch), ("plunge", cl_plunge)] {
        // As for the wing alone (tests/unsteady.rs): below the infinite wake's steady
        // lift by the truncated wake's loss, within 0.5 %.
        assert!(v.re < steady && v.re > 0.995 * steady, "{name}: {v} vs steady {steady}");
    }
    // The ROM (n_a = 20) against the full-order model: the truncation to 20 modes.
    // Measured on the auto mesh: 0.4 %, 1.0 %, 4.9 % at k = 0.1, 0.2 (the flutter
    // point's k_F), 0.5; bounds with headroom for rounding.
    for (k, bound) in [(0.1, 0.01), (0.2, 0.015), (0.5, 0.07)] {
        let full = m.harmonic_response(&pitch, 0.8, k, AeroSolver::FullOrder).cl;
        let rom = m.harmonic_response(&pitch, 0.8, k, AeroSolver::Rom).cl;
        println!("k = {k}: ROM vs full order {:.4}", (rom - full).norm() / full.norm());
        assert!((rom - full).norm() / full.norm() < bound, "k = {k}: ROM {rom} vs full {full}");
    }
}

#[test]
fn body_panels_do_not_move_and_the_beam_is_clamped_at_the_body_side() {
    let cfg = wing_body(2.0, 0.4);
    let m = aero_model(&cfg);
    let beam = bemrom::analysis::beam_of(&cfg);
    assert_eq!(beam.root, 0.4, "clamped at y = R");
    assert_eq!(beam.length, 4.0, "the exposed semispan");
    let modes = beam.modes(cfg.struct_modes).unwrap();
    let c = bemrom::aeroelastic::coupling::Coupling::new(&m.mesh, &modes, 1.0 + cfg.a);
    let mut wing_motion = 0.0f64;
    for (k, comp) in m.mesh.components.iter().enumerate() {
        for i in 0..modes.count() {
            let d = c.motions[i].displacement[k].norm() + c.motions[i].rotation[k].norm();
            if *comp == Component::Body {
                // Rigid and fixed: no displacement, no downwash from the modes, no
                // generalised force from its pressure.
                assert_eq!(d, 0.0);
                assert_eq!(c.e[(k, i)], 0.0);
                assert_eq!(c.f[(k, i)], 0.0);
                assert_eq!(c.s[(i, k)], 0.0);
            } else {
                wing_motion = wing_motion.max(d);
            }
        }
    }
    assert!(wing_motion > 0.1, "the wing moves");
    // The same structure as the wing alone: the in-vacuo frequencies do not change.
    let alone = bemrom::analysis::beam_of(&Config::default()).modes(4).unwrap();
    for (a, b) in alone.frequencies.iter().zip(&modes.frequencies) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}
