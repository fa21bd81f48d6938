//! Meshes against their definitions (docs/method.md §2, §5.1): closure, normals into the
//! fluid, the wake behind the trailing edge, the NACA 0012 section, and the wetted area
//! and volume converging to the exact surface's.

use std::f64::consts::PI;

use crate::config::{Config, MeshSpec, SpanwiseSpacing};
use crate::geometry::body::BodySpec;
use crate::geometry::naca::{cosine_stations, half_thickness, section_contour};
use crate::geometry::wake::WakeModel;
use crate::geometry::wing::WingSpec;
use crate::geometry::CHORD;
use crate::geometry::{mirror, Component, Mesh, Panel, Vec3};

use crate::testing::gauss_legendre;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

fn v(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}

fn wing(aspect_ratio: f64, chordwise: usize, spanwise: usize) -> (WingSpec, Mesh) {
    let cfg = Config { aspect_ratio, mesh: MeshSpec::Custom { chordwise, spanwise }, ..Config::default() };
    let spec = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let mesh = spec.mesh();
    (spec, mesh)
}

fn ellipsoid(axial: usize, azimuthal: usize, half: bool) -> Mesh {
    BodySpec { semi_axis: 2.0, radius: 1.0, axial, azimuthal, half }.mesh().unwrap()
}

/// Vector area ½ Σ c_i × c_{i+1} of a (possibly non-planar) polygon, computed from the
/// corners only: independent of `Panel::new`'s diagonal formula.
fn polygon_vector_area(c: &[Vec3; 4]) -> Vec3 {
    // About the corner mean, so that round-off scales with the panel, not its position.
    let o = (c[0] + c[1] + c[2] + c[3]) / 4.0;
    let mut s = Vec3::zeros();
    for i in 0..4 {
        s += (c[i] - o).cross(&(c[(i + 1) % 4] - o));
    }
    s * 0.5
}

/// Area of the closed surface: both halves for a half model.
fn closed_area(mesh: &Mesh) -> f64 {
    mesh.wetted_area() * if mesh.symmetric { 2.0 } else { 1.0 }
}

/// Volume by the divergence theorem, V = (1/3) Σ (c_k·n_k) s_k, mirror images included.
/// Exact for a closed polyhedron with planar faces, and positive only if the normals
/// point out of the body.
fn volume(mesh: &Mesh) -> f64 {
    let mut vol = 0.0;
    for p in &mesh.panels {
        vol += p.centroid.dot(&p.normal) * p.area / 3.0;
        if mesh.symmetric {
            vol += mirror(&p.centroid).dot(&mirror(&p.normal)) * p.area / 3.0;
        }
    }
    vol
}

/// NACA 00xx half thickness over chord, written out here (docs/method.md §2), independent of
/// the crate's.
fn naca(x: f64, t: f64) -> f64 {
    5.0 * t * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3) - 0.1036 * x.powi(4))
}

/// Exact perimeter over chord of the NACA 00xx section. With x = u², the upper surface
/// (x, z) = (u², z_t(u²)) is a polynomial in u with x'(0) = 0, z'(0) = 5t·0.2969 ≠ 0, so
/// the arc-length integrand √(x'² + z'²) is analytic on [0, 1]: Gauss–Legendre on 8
/// subintervals × 40 nodes is exact to round-off.
fn naca_perimeter(t: f64) -> f64 {
    let gl = gauss_legendre(40);
    let dz = |u: f64| {
        5.0 * t * (0.2969 - 0.2520 * u - 4.0 * 0.3516 * u.powi(3) + 6.0 * 0.2843 * u.powi(5) - 8.0 * 0.1036 * u.powi(7))
    };
    let mut s = 0.0;
    let m = 8;
    for k in 0..m {
        let (a, b) = (k as f64 / m as f64, (k + 1) as f64 / m as f64);
        for &(x, w) in &gl {
            let u = a + (b - a) * x;
            s += w * (b - a) * ((2.0 * u).powi(2) + dz(u).powi(2)).sqrt();
        }
    }
    2.0 * s
}

/// Exact section area over chord²: 2 ∫₀¹ z_t dx in closed form.
fn naca_area(t: f64) -> f64 {
    2.0 * 5.0 * t * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0)
}

/// Surface area of the prolate spheroid with semi-axes a > b.
fn spheroid_area(a: f64, b: f64) -> f64 {
    let e = (1.0 - b * b / (a * a)).sqrt();
    2.0 * PI * b * b * (1.0 + a / (b * e) * e.asin())
}

// ---------------------------------------------------------------------------------------
// Panels
// ---------------------------------------------------------------------------------------

/// Panel::new on a trapezoid: area, the *area* centroid (4/9 of the height from the long
/// base, not the corner mean ½), the right-hand normal, the frame, the diameter and the
/// local corners. All exact to round-off (1e-15).
#[test]
fn panel_construction() {
    let c = [v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(1.5, 1.0, 0.0), v(0.5, 1.0, 0.0)];
    let p = Panel::new(c);
    assert!((p.area - 1.5).abs() < 1e-15, "area {}", p.area);
    assert!((p.centroid - v(1.0, 4.0 / 9.0, 0.0)).norm() < 1e-15, "centroid {:?}", p.centroid);
    assert!((p.normal - v(0.0, 0.0, 1.0)).norm() < 1e-15);
    assert!((p.l - v(1.0, 0.0, 0.0)).norm() < 1e-15 && (p.m - v(0.0, 1.0, 0.0)).norm() < 1e-15);
    assert!((p.diameter - 2.0).abs() < 1e-15);
    for k in 0..4 {
        let r = c[k] - p.centroid;
        assert!((p.local[k][0] - r.x).abs() < 1e-15 && (p.local[k][1] - r.y).abs() < 1e-15, "local corner {k}");
    }
    // Clockwise corners give the opposite normal (right-hand rule).
    let q = Panel::new([c[0], c[3], c[2], c[1]]);
    assert!((q.normal + p.normal).norm() < 1e-15);
}

/// A triangle as a quad with a repeated corner, the pair in each of the four positions,
/// tilted in 3-D: area ½|a × b|, centroid the corner mean, normal by the right-hand rule,
/// an orthonormal frame with m = n × l. The mirrored panel's normal is the mirror of the
/// normal (reflection reverses the corner order).
#[test]
fn triangle_panels_and_mirror_images() {
    let (a, b, c) = (v(0.3, 1.0, -0.2), v(1.4, 1.5, 0.3), v(0.6, 2.1, 0.9));
    let n_ref = (b - a).cross(&(c - a));
    let area = 0.5 * n_ref.norm();
    let n_ref = n_ref.normalize();
    let mean = (a + b + c) / 3.0;
    for corners in [[a, a, b, c], [a, b, b, c], [a, b, c, c], [a, b, c, a]] {
        let p = Panel::new(corners);
        assert!((p.area - area).abs() < 1e-15, "area {} vs {area}", p.area);
        assert!((p.centroid - mean).norm() < 1e-15, "centroid {:?}", p.centroid);
        assert!((p.normal - n_ref).norm() < 1e-15, "normal {:?}", p.normal);
        assert!((p.l.norm() - 1.0).abs() < 1e-15 && p.l.dot(&p.normal).abs() < 1e-15);
        assert!((p.m - p.normal.cross(&p.l)).norm() < 1e-15);
        assert!(p.local.iter().all(|q| q[0].is_finite() && q[1].is_finite()));
        let mp = p.mirrored();
        assert!((mp.normal - mirror(&p.normal)).norm() < 1e-15, "mirrored normal");
        assert!((mp.centroid - mirror(&p.centroid)).norm() < 1e-15);
        assert!((mp.area - p.area).abs() < 1e-15);
        for q in &mp.corners {
            assert!(corners.iter().any(|c| (mirror(c) - q).norm() == 0.0));
        }
    }
}

/// A non-planar quad: the normal is along (c₃ − c₁) × (c₄ − c₂), the local corners are
/// the corners projected on the mean plane (so they reproduce the projections), and the
/// area is ½|d₁ × d₂| = |polygon vector area|.
#[test]
fn non_planar_panel_is_projected_on_its_mean_plane() {
    let c = [v(0.0, 0.0, 0.05), v(1.0, 0.0, -0.05), v(1.1, 0.9, 0.05), v(-0.1, 1.0, -0.05)];
    let p = Panel::new(c);
    let n = (c[2] - c[0]).cross(&(c[3] - c[1])).normalize();
    assert!((p.normal - n).norm() < 1e-15);
    assert!((p.area - polygon_vector_area(&c).norm()).abs() < 1e-15);
    let mean = (c[0] + c[1] + c[2] + c[3]) / 4.0;
    for k in 0..4 {
        let proj = c[k] - n * (c[k] - mean).dot(&n);
        let back = p.centroid + p.l * p.local[k][0] + p.m * p.local[k][1];
        assert!((proj - back).norm() < 1e-15, "corner {k}: {proj:?} vs {back:?}");
    }
    assert!((p.centroid - mean).dot(&n).abs() < 1e-15, "centroid in the mean plane");
}

// ---------------------------------------------------------------------------------------
// 1. Closure
// ---------------------------------------------------------------------------------------

fn meshes() -> Vec<(String, Mesh)> {
    let mut out = vec![
        ("sphere 12×24".to_string(), BodySpec::sphere(1.0, 12, 24, false).mesh().unwrap()),
        ("half sphere 12×12".to_string(), BodySpec::sphere(1.0, 12, 12, true).mesh().unwrap()),
        ("sphere 30×40".to_string(), BodySpec::sphere(2.5, 30, 40, false).mesh().unwrap()),
        ("ellipsoid 16×20".to_string(), ellipsoid(16, 20, false)),
        ("half ellipsoid 24×9".to_string(), ellipsoid(24, 9, true)),
    ];
    for ar in [1.0, 3.5] {
        for (nc, ns) in [(8, 10), (16, 50)] {
            out.push((format!("wing AR {ar} {nc}×{ns}"), wing(ar, nc, ns).1));
        }
    }
    let cfg = Config { spanwise_spacing: SpanwiseSpacing::Uniform, thickness_ratio: 0.2, ..Config::default() };
    out.push(("wing 20 % uniform".to_string(), crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh()));
    out
}

/// Test 1: Σ s_k n_k = 0 over the closed surface (mirror images added for half models),
/// relative to the closed surface's area, to 1e-12 (round-off: the sum of ~1e3 vectors
/// of size ~1e-3 of the area; measured ≲ 1e-15). Also per panel: s n equals the vector
/// area ½ Σ c_i × c_{i+1} of its corners (1e-14 of the panel area: the panels are
/// planar, so both formulae are exact), which pins the corner order to the normal.
#[test]
fn closed_surfaces_close() {
    for (name, mesh) in meshes() {
        let area = closed_area(&mesh);
        let closure = mesh.closure();
        // Independent sum from the corners.
        let mut indep = Vec3::zeros();
        for p in &mesh.panels {
            let va = polygon_vector_area(&p.corners);
            assert!((va - p.normal * p.area).norm() < 1e-14 * p.area.max(1e-300), "{name}: panel vector area");
            indep += va;
            if mesh.symmetric {
                indep += mirror(&va);
            }
        }
        println!("{name}: |Σ s n|/S = {:.2e} (independent {:.2e})", closure.norm() / area, indep.norm() / area);
        assert!(closure.norm() < 1e-12 * area, "{name}: closure {closure:?}");
        assert!(indep.norm() < 1e-12 * area, "{name}: corner closure {indep:?}");
        // A half model alone is open at the symmetry plane: the mirror images matter.
        if mesh.symmetric {
            let half: Vec3 = mesh.panels.iter().map(|p| p.normal * p.area).sum();
            assert!(half.y.abs() > 1e-3 * area, "{name}: the half surface should be open");
        }
    }
}

/// Half bodies lie in y ≥ 0 with the symmetry-plane corners exactly at y = 0 (else the
/// mirror image leaves a gap); body corners lie on the exact ellipsoid.
#[test]
fn body_corners_on_the_surface() {
    for (a, b, half) in [(1.0, 1.0, false), (1.0, 1.0, true), (2.0, 1.0, false), (2.0, 1.0, true)] {
        let mesh = BodySpec { semi_axis: a, radius: b, axial: 14, azimuthal: 10, half }.mesh().unwrap();
        assert_eq!(mesh.panels.len(), 140);
        assert_eq!(mesh.symmetric, half);
        let mut on_plane = 0;
        for p in &mesh.panels {
            for c in &p.corners {
                let f = (c.x / a).powi(2) + (c.y / b).powi(2) + (c.z / b).powi(2);
                assert!((f - 1.0).abs() < 1e-14, "corner {c:?} off the ellipsoid: {f}");
                if half {
                    assert!(c.y >= 0.0, "half body corner at y = {}", c.y);
                    if c.y == 0.0 {
                        on_plane += 1;
                    }
                }
            }
        }
        if half {
            // The two symmetry-plane edges of each of the 14 rows: 2 corners each, plus
            // the triangles' repeated axis corners.
            assert!(on_plane >= 2 * 2 * 14, "only {on_plane} corners on y = 0");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 2. Normals into the fluid
// ---------------------------------------------------------------------------------------

/// Test 2 (bodies): every normal points out of the body: n·(centroid − origin) > 0 (the
/// polyhedra are convex and contain the origin, so this is each face plane's distance
/// from the origin), n·(centroid − axis point (x_c, 0, 0)) > 0, and n is within ~18° of
/// the exact surface normal at the centroid (cos > 0.95; the nose triangles of the
/// coarse ellipsoid are the worst).
#[test]
fn body_normals_point_into_the_fluid() {
    for (name, mesh, a, b) in [
        ("sphere", BodySpec::sphere(1.0, 12, 24, false).mesh().unwrap(), 1.0, 1.0),
        ("half sphere", BodySpec::sphere(1.0, 12, 12, true).mesh().unwrap(), 1.0, 1.0),
        ("ellipsoid", ellipsoid(16, 20, false), 2.0, 1.0),
        ("half ellipsoid", ellipsoid(16, 10, true), 2.0, 1.0),
    ] {
        let mut worst: f64 = 1.0;
        for (k, p) in mesh.panels.iter().enumerate() {
            let c = p.centroid;
            assert!(p.normal.dot(&c) > 0.0, "{name}: panel {k} normal {:?} at {c:?}", p.normal);
            let axis = v(c.x, 0.0, 0.0);
            assert!(p.normal.dot(&(c - axis)) > 0.0, "{name}: panel {k} normal {:?} at {c:?}", p.normal);
            let exact = v(c.x / (a * a), c.y / (b * b), c.z / (b * b)).normalize();
            worst = worst.min(p.normal.dot(&exact));
        }
        println!("{name}: min n·n_exact = {worst:.4}");
        assert!(worst > 0.95, "{name}: a normal is {:.1}° off the surface normal", worst.acos().to_degrees());
        assert!(volume(&mesh) > 0.0);
    }
}

/// Test 2 (wing): the panel order of `wing.rs` (index j·2n_c + i, i from the lower
/// trailing edge round the leading edge to the upper trailing edge, then the n_c cap
/// panels): lower panels have n_z < 0, upper n_z > 0, no spanwise component (the
/// surface is ruled along y), n_x < 0 at the leading edge and > 0 at the trailing edge;
/// cap panels have n = +ŷ (to 1e-15) and lie in y = s.
#[test]
fn wing_normals_point_into_the_fluid() {
    for (ar, nc, ns) in [(2.0, 8, 10), (1.0, 16, 50), (3.5, 5, 3)] {
        let (spec, mesh) = wing(ar, nc, ns);
        let s = spec.semispan();
        assert_eq!(mesh.body_panels(), 2 * nc * ns + nc);
        for j in 0..ns {
            for i in 0..2 * nc {
                let k = spec.surface_index(i, j);
                assert_eq!(k, j * 2 * nc + i);
                assert_eq!(mesh.components[k], Component::Wing);
                let n = mesh.panels[k].normal;
                if i < nc {
                    assert!(n.z < 0.0, "lower panel ({i}, {j}): n = {n:?}");
                } else {
                    assert!(n.z > 0.0, "upper panel ({i}, {j}): n = {n:?}");
                }
                assert!(n.y.abs() < 1e-15, "panel ({i}, {j}): n = {n:?}");
                if i == nc - 1 || i == nc {
                    assert!(n.x < 0.0, "leading-edge panel ({i}, {j}): n = {n:?}");
                }
                if i == 0 || i == 2 * nc - 1 {
                    assert!(n.x > 0.0, "trailing-edge panel ({i}, {j}): n = {n:?}");
                }
            }
        }
        for k in 0..nc {
            let idx = spec.cap_index(k);
            assert_eq!(mesh.components[idx], Component::TipCap);
            let p = &mesh.panels[idx];
            assert!((p.normal - v(0.0, 1.0, 0.0)).norm() < 1e-15, "cap {k}: n = {:?}", p.normal);
            assert!(p.corners.iter().all(|c| c.y == s), "cap {k} not at the tip");
        }
        assert!(volume(&mesh) > 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// 3. The wake
// ---------------------------------------------------------------------------------------

/// Test 3: wake strip j starts at the trailing edge of strip j: the first-row panel's
/// upstream edge is exactly the edge the upper and lower trailing-edge panels of
/// `mesh.trailing_edges[j]` share; the strip's sides are `mesh.strip_edges[j..=j+1]`
/// (= `WingSpec::strip_edges`, 0 … s, half-cosine or uniform as configured); rows follow
/// each other without gaps, row 0 being wake_first_row·δ and the others δ long,
/// δ = wake_length·c/wake_rows; the wake is flat in z = 0 with normal +z. Exact
/// comparisons except for sums of row lengths (1e-12).
#[test]
fn wake_strips_line_up_with_the_trailing_edge() {
    let constant = WakeModel::Constant;
    let configs = [
        Config { wake_model: constant, ..Config::default() },
        Config {
            wake_model: constant,
            aspect_ratio: 1.0,
            spanwise_spacing: SpanwiseSpacing::Uniform,
            wake_first_row: 1.0,
            wake_rows: 20,
            wake_length: 5.0,
            mesh: MeshSpec::Custom { chordwise: 12, spanwise: 7 },
            ..Config::default()
        },
        Config {
            wake_model: constant,
            aspect_ratio: 3.5,
            wake_first_row: 0.3,
            wake_rows: 13,
            wake_length: 2.5,
            ..Config::default()
        },
    ];
    for cfg in &configs {
        let spec = crate::case::Case::of(cfg).map(|c| c.wing().clone()).unwrap();
        let mesh = spec.mesh();
        let (nc, ns) = cfg.panels();
        let s = spec.semispan();
        let rows = cfg.wake_rows;
        let delta = cfg.wake_length * CHORD / rows as f64;
        assert_eq!(mesh.strips(), ns);
        assert_eq!(mesh.wake_rows, rows);
        assert_eq!(mesh.wake_panels(), rows * ns);
        assert!(mesh.symmetric);
        assert_eq!(mesh.chord, CHORD);
        assert!((mesh.reference_area - CHORD * s).abs() < 1e-14);

        // Strip edges.
        let ys = &mesh.strip_edges;
        assert_eq!(ys, &spec.strip_edges());
        assert_eq!(ys.len(), ns + 1);
        assert_eq!(ys[0], 0.0);
        assert!((ys[ns] - s).abs() < 1e-14 * s);
        for j in 0..=ns {
            let f = j as f64 / ns as f64;
            let expect = match cfg.spanwise_spacing {
                SpanwiseSpacing::Uniform => s * f,
                SpanwiseSpacing::TipCosine => s * (0.5 * PI * f).sin(),
            };
            assert!((ys[j] - expect).abs() < 1e-14 * s, "strip edge {j}");
            if j > 0 {
                assert!(ys[j] > ys[j - 1]);
            }
        }
        // The wing's strips use the same edges.
        for j in 0..ns {
            for i in 0..2 * nc {
                let p = &mesh.panels[spec.surface_index(i, j)];
                let mut yset: Vec<f64> = p.corners.iter().map(|c| c.y).collect();
                yset.sort_by(f64::total_cmp);
                yset.dedup();
                assert_eq!(yset, vec![ys[j], ys[j + 1]], "panel ({i}, {j}) strip edges");
            }
        }

        for j in 0..ns {
            let te = mesh.trailing_edges[j];
            assert_eq!(te.upper, spec.surface_index(2 * nc - 1, j));
            assert_eq!(te.lower, spec.surface_index(0, j));
            let (up, lo) = (&mesh.panels[te.upper], &mesh.panels[te.lower]);
            assert!(up.normal.z > 0.0 && lo.normal.z < 0.0, "strip {j}: TE panels' sides");
            // The edge the two trailing-edge panels share.
            let shared: Vec<Vec3> = up.corners.iter().filter(|c| lo.corners.contains(c)).copied().collect();
            assert_eq!(shared.len(), 2, "strip {j}: TE panels share {shared:?}");
            for c in &shared {
                assert_eq!((c.x, c.z), (CHORD, 0.0), "strip {j}: shared corner {c:?} is not at the trailing edge");
            }
            // First wake row: upstream edge = that shared edge.
            let w = &mesh.wake[j];
            let upstream: Vec<Vec3> = w.corners.iter().filter(|c| c.x == CHORD).copied().collect();
            assert_eq!(upstream.len(), 2, "strip {j}: wake upstream edge {:?}", w.corners);
            for c in &upstream {
                assert!(shared.contains(c), "strip {j}: wake corner {c:?} not on the TE edge {shared:?}");
            }
            assert_ne!(upstream[0], upstream[1]);
            // Every row of the strip: sides at the strip edges, flat, +z, lengths.
            let mut x0 = CHORD;
            for r in 0..rows {
                let p = &mesh.wake[r * ns + j];
                assert!((p.normal - v(0.0, 0.0, 1.0)).norm() < 1e-15, "wake ({r}, {j}) normal");
                assert!(p.corners.iter().all(|c| c.z == 0.0));
                let xs: Vec<f64> = p.corners.iter().map(|c| c.x).collect();
                let lo_x = xs.iter().copied().fold(f64::INFINITY, f64::min);
                let hi_x = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                assert!((lo_x - x0).abs() < 1e-12, "wake ({r}, {j}) starts at {lo_x}, previous row ends at {x0}");
                let len = if r == 0 { cfg.wake_first_row * delta } else { delta };
                assert!((hi_x - lo_x - len).abs() < 1e-12, "wake ({r}, {j}) length {} vs {len}", hi_x - lo_x);
                let mut yset: Vec<f64> = p.corners.iter().map(|c| c.y).collect();
                yset.sort_by(f64::total_cmp);
                yset.dedup();
                assert_eq!(yset, vec![ys[j], ys[j + 1]], "wake ({r}, {j}) strip edges");
                // Rectangle: area = length × width.
                assert!((p.area - len * (ys[j + 1] - ys[j])).abs() < 1e-12);
                x0 = hi_x;
            }
            let total = (cfg.wake_first_row + (rows - 1) as f64) * delta;
            assert!((x0 - CHORD - total).abs() < 1e-12);
        }
        // The constant model's influence elements are the rows themselves, weight 1.
        assert_eq!(mesh.wake_elements.len(), mesh.wake.len());
        for (i, el) in mesh.wake_elements.iter().enumerate() {
            assert_eq!(el.panel, mesh.wake[i]);
            assert_eq!(el.weights, vec![(i, 1.0)]);
        }
    }
}

/// The linear wake model (src/geometry/wake.rs): per strip, the constant-strength
/// sub-panels tile [c, c + rows·δ] without gaps, starting at the trailing-edge edge, the
/// first no longer than the trailing-edge panels' chordwise size, each inside one node
/// interval [rδ, (r+1)δ], and within two chords of the edge none longer than 1.5·δ/2
/// (the local size is capped at δ/2, and a remainder shorter than half a step is merged
/// into the last sub-panel of an interval); the hat weights interpolate the nodal values
/// linearly (nodes at rδ: Δφ_r = 1 gives strength 1 and Δφ_r = rδ gives the element's
/// midpoint x − c, except over the last δ, where Δφ falls linearly to zero), and the
/// display panels of `mesh.wake` are centred on the nodes. Exact up to 1e-12.
#[test]
fn linear_wake_elements_tile_the_strips() {
    for (nc, ns, rows, length) in [(8, 10, 40, 10.0), (16, 5, 25, 4.0)] {
        let cfg = Config {
            wake_model: WakeModel::Linear,
            mesh: MeshSpec::Custom { chordwise: nc, spanwise: ns },
            wake_rows: rows,
            wake_length: length,
            ..Config::default()
        };
        let spec = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
        let mesh = spec.mesh();
        let delta = length * CHORD / rows as f64;
        let xs = cosine_stations(nc);
        let edge_size = (xs[nc] - xs[nc - 1]) * CHORD;
        let ys = &mesh.strip_edges;
        assert_eq!(mesh.wake.len(), rows * ns);
        for j in 0..ns {
            // Display panels.
            for r in 0..rows {
                let p = &mesh.wake[r * ns + j];
                let lo = p.corners.iter().map(|c| c.x).fold(f64::INFINITY, f64::min) - CHORD;
                let hi = p.corners.iter().map(|c| c.x).fold(f64::NEG_INFINITY, f64::max) - CHORD;
                let (elo, ehi) =
                    if r == 0 { (0.0, 0.5 * delta) } else { ((r as f64 - 0.5) * delta, (r as f64 + 0.5) * delta) };
                assert!((lo - elo).abs() < 1e-12 && (hi - ehi).abs() < 1e-12, "display ({r}, {j}): [{lo}, {hi}]");
            }
            // Elements of strip j, in x order.
            let mut els: Vec<_> = mesh
                .wake_elements
                .iter()
                .filter(|e| e.panel.corners.iter().all(|c| c.y == ys[j] || c.y == ys[j + 1]))
                .collect();
            els.sort_by(|a, b| a.panel.centroid.x.total_cmp(&b.panel.centroid.x));
            assert!(els.len() >= rows);
            let te = mesh.trailing_edges[j];
            let shared: Vec<Vec3> = mesh.panels[te.upper]
                .corners
                .iter()
                .filter(|c| mesh.panels[te.lower].corners.contains(c))
                .copied()
                .collect();
            let upstream: Vec<Vec3> = els[0].panel.corners.iter().filter(|c| c.x == CHORD).copied().collect();
            assert_eq!(upstream.len(), 2);
            assert!(upstream.iter().all(|c| shared.contains(c)), "strip {j}: first element off the trailing edge");
            let mut x = 0.0;
            for (k, el) in els.iter().enumerate() {
                let p = &el.panel;
                assert!((p.normal - v(0.0, 0.0, 1.0)).norm() < 1e-15 && p.corners.iter().all(|c| c.z == 0.0));
                let lo = p.corners.iter().map(|c| c.x).fold(f64::INFINITY, f64::min) - CHORD;
                let hi = p.corners.iter().map(|c| c.x).fold(f64::NEG_INFINITY, f64::max) - CHORD;
                assert!((lo - x).abs() < 1e-12, "strip {j}, element {k}: gap at {x} → {lo}");
                if k == 0 {
                    assert!(hi - lo <= edge_size * (1.0 + 1e-12), "first element {} > TE panel {edge_size}", hi - lo);
                }
                if lo <= 4.0 {
                    assert!(hi - lo <= 0.75 * delta * (1.0 + 1e-12), "element at {lo}: length {}", hi - lo);
                }
                // Inside the interval of its first node.
                let r0 = el.weights.iter().map(|&(idx, _)| idx / ns).min().unwrap();
                assert!(
                    lo >= r0 as f64 * delta - 1e-12 && hi <= (r0 + 1) as f64 * delta + 1e-12,
                    "element [{lo}, {hi}] outside interval {r0}"
                );
                // Hat weights on the nodes of this strip.
                let mid = 0.5 * (lo + hi);
                let (mut one, mut lin) = (0.0, 0.0);
                for &(idx, w) in &el.weights {
                    assert_eq!(idx % ns, j, "weight on another strip");
                    one += w;
                    lin += w * (idx / ns) as f64 * delta;
                }
                let last = lo >= (rows - 1) as f64 * delta - 1e-12;
                if last {
                    let fall = 1.0 - (mid - (rows - 1) as f64 * delta) / delta;
                    assert!((one - fall).abs() < 1e-12, "last interval: Σw = {one}, expected {fall}");
                } else {
                    assert!((one - 1.0).abs() < 1e-12, "element at {mid}: Σw = {one}");
                    assert!((lin - mid).abs() < 1e-12, "element at {mid}: interpolates {lin}");
                }
                x = hi;
            }
            assert!((x - rows as f64 * delta).abs() < 1e-12, "strip {j} ends at {x}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 4. The NACA 0012 section
// ---------------------------------------------------------------------------------------

/// Test 4: the NACA 0012 half thickness peaks at 0.06 c at x/c ≈ 0.30 (the formula's
/// maximum with the closed-TE coefficient −0.1036, found here by golden-section search
/// to 1e-10, is 0.060007 c at x/c = 0.2995; asserted |z_max − 0.06| < 1e-4 and
/// |x_max − 0.30| < 0.01),
/// the trailing edge is closed (z_t(1) = 0 to 1e-15) and the crate's function is the
/// formula of docs/method.md §2 (to 1e-15) and scales linearly with t.
#[test]
fn naca0012_section() {
    let t = 0.12;
    for k in 0..=1000 {
        let x = k as f64 / 1000.0;
        assert!((half_thickness(x, t) - naca(x, t)).abs() < 1e-15, "x = {x}");
        assert!((half_thickness(x, 0.2) - half_thickness(x, 0.1) * 2.0).abs() < 1e-15);
        if k > 0 && k < 1000 {
            assert!(half_thickness(x, t) > 0.0);
        }
    }
    assert!(half_thickness(1.0, t).abs() < 1e-15, "open trailing edge: {}", half_thickness(1.0, t));
    assert_eq!(half_thickness(0.0, t), 0.0);
    // Golden-section search for the maximum.
    let (mut a, mut b) = (0.1, 0.6);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    while b - a > 1e-10 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if half_thickness(c, t) > half_thickness(d, t) {
            b = d;
        } else {
            a = c;
        }
    }
    let xm = 0.5 * (a + b);
    let zm = half_thickness(xm, t);
    println!("NACA 0012: max half thickness {zm:.6} c at x/c = {xm:.4}");
    assert!((zm - 0.06).abs() < 1e-4, "max half thickness {zm}");
    assert!((xm - 0.30).abs() < 0.01, "max thickness at x/c = {xm}");
}

/// The section contour and the wing mesh built on it: 2n + 1 points from the trailing
/// edge along the lower surface to the leading edge (0, 0) and back, full-cosine
/// stations, symmetric, closed; every wing corner lies on the scaled section
/// (|z| = c·z_t(x/c), 1e-15) at full-cosine x, and the trailing edge is sharp: the lower
/// and upper TE panels meet in one edge at (c, 0).
#[test]
fn section_contour_and_wing_surface() {
    for n in [2, 5, 8, 16] {
        let pts = section_contour(n, 0.12);
        let xs = cosine_stations(n);
        assert_eq!(pts.len(), 2 * n + 1);
        assert_eq!(pts[0], [1.0, 0.0]);
        assert_eq!(pts[2 * n], [1.0, 0.0]);
        assert_eq!(pts[n], [0.0, 0.0]);
        for k in 0..=n {
            let xk = 0.5 * (1.0 - (PI * k as f64 / n as f64).cos());
            assert!((xs[k] - xk).abs() < 1e-15);
            let (lo, up) = (pts[n - k], pts[n + k]);
            assert_eq!(lo[0], xs[k]);
            assert_eq!(up[0], xs[k]);
            assert!((up[1] - naca(xs[k], 0.12)).abs() < 1e-15, "upper point {k}");
            assert_eq!(lo[1], -up[1]);
        }
    }
    let (spec, mesh) = wing(2.0, 8, 10);
    let xs = cosine_stations(8);
    for p in mesh.panels.iter().take(2 * 8 * 10) {
        for c in &p.corners {
            let x = c.x / CHORD;
            assert!(xs.iter().any(|&s| (s - x).abs() < 1e-15), "corner x/c = {x} is not a cosine station");
            assert!((c.z.abs() - CHORD * naca(x, 0.12)).abs() < 1e-15, "corner {c:?} off the section");
        }
    }
    let _ = spec;
}

// ---------------------------------------------------------------------------------------
// 5. Wetted area and volume converge
// ---------------------------------------------------------------------------------------

/// Test 5: the wing's wetted area (upper and lower surfaces, tip cap) approaches the exact
/// one, perimeter·c·s + section area·c², with the error falling as n_c⁻² (cosine spacing
/// resolves the round nose: in θ, x = (1 − cos θ)/2 and z ∝ √x ∝ θ are smooth):
/// n_c = 8 → 16 → 32 must cut the error by ≥ 3× each time (measured 3.6×, 4.0×), and the
/// finest must be within 5e-4 relative (measured 2.7e-4; volume 3e-3, measured 1.6e-3). The volume (divergence theorem) likewise approaches 2·section area·c²·s
/// (the mirror image included). The panelled surface is inscribed, so both are below the
/// exact values. Sphere and ellipsoid areas and volumes likewise converge (second order:
/// ≥ 3× per doubling).
#[test]
fn wetted_area_and_volume_converge() {
    let t = 0.12;
    let perimeter = naca_perimeter(t);
    // Cross-check the perimeter with a fine polyline in u = √x (error O(N⁻²) ≈ 1e-12).
    let m = 400_000;
    let mut poly = 0.0;
    for k in 0..m {
        let (u0, u1) = (k as f64 / m as f64, (k + 1) as f64 / m as f64);
        let (x0, x1) = (u0 * u0, u1 * u1);
        poly += (x1 - x0).hypot(naca(x1, t) - naca(x0, t));
    }
    assert!((2.0 * poly - perimeter).abs() < 1e-10, "perimeter {perimeter} vs polyline {}", 2.0 * poly);
    println!("NACA 0012 perimeter {perimeter:.12} c, area {:.12} c²", naca_area(t));

    for ar in [1.0, 2.0] {
        let s = ar * CHORD;
        let exact_area = perimeter * CHORD * s + naca_area(t) * CHORD * CHORD;
        let exact_volume = 2.0 * naca_area(t) * CHORD * CHORD * s;
        let mut errs = Vec::new();
        for (nc, ns) in [(8, 6), (16, 12), (32, 24)] {
            let (_, mesh) = wing(ar, nc, ns);
            let ea = (exact_area - mesh.wetted_area()) / exact_area;
            let ev = (exact_volume - volume(&mesh)) / exact_volume;
            println!("wing AR {ar} {nc}×{ns}: area error {ea:.3e}, volume error {ev:.3e}");
            assert!(ea > 0.0 && ev > 0.0, "inscribed surface must be smaller");
            errs.push((ea, ev));
        }
        for k in 1..errs.len() {
            assert!(errs[k - 1].0 / errs[k].0 > 3.0, "AR {ar}: area error {:?} not converging", errs);
            assert!(errs[k - 1].1 / errs[k].1 > 3.0, "AR {ar}: volume error {:?} not converging", errs);
        }
        assert!(errs[2].0 < 5e-4 && errs[2].1 < 3e-3, "AR {ar}: finest errors {:?}", errs[2]);
    }

    for (name, a, b) in [("sphere", 1.0, 1.0), ("ellipsoid", 2.0, 1.0)] {
        let exact_area = if a == b { 4.0 * PI * a * a } else { spheroid_area(a, b) };
        let exact_volume = 4.0 / 3.0 * PI * a * b * b;
        let mut errs = Vec::new();
        for (nk, nl) in [(10, 16), (20, 32), (40, 64)] {
            for half in [false, true] {
                let mesh =
                    BodySpec { semi_axis: a, radius: b, axial: nk, azimuthal: if half { nl / 2 } else { nl }, half }
                        .mesh()
                        .unwrap();
                let ea = (exact_area - closed_area(&mesh)) / exact_area;
                let ev = (exact_volume - volume(&mesh)) / exact_volume;
                if !half {
                    println!("{name} {nk}×{nl}: area error {ea:.3e}, volume error {ev:.3e}");
                    errs.push((ea, ev));
                } else {
                    // The half body with its image is the same polyhedron.
                    let (fa, fv) = errs[errs.len() - 1];
                    assert!((ea - fa).abs() < 1e-13 && (ev - fv).abs() < 1e-13, "{name} half vs full");
                }
                assert!(ea > 0.0 && ev > 0.0);
            }
        }
        for k in 1..errs.len() {
            assert!(errs[k - 1].0 / errs[k].0 > 3.0, "{name}: area error {:?} not converging", errs);
            assert!(errs[k - 1].1 / errs[k].1 > 3.0, "{name}: volume error {:?} not converging", errs);
        }
    }
}

#[test]
fn a_free_flap_puts_mesh_lines_on_its_hinge_and_ends() {
    // The hinge is a chordwise station and the flap's ends strip edges, exactly; the
    // stretched maps stay increasing, keep their ends and move no station by more than
    // the spacing it sits in (half an interval of the map at each break); a locked flap
    // leaves the mesh the plain wing's, bit for bit.
    use crate::config::FlapHinge;
    let base = Config { aspect_ratio: 3.0, taper_ratio: 0.6, sweep_deg: 20.0, ..Config::default() };
    for (cf, ends, spacing) in [
        (0.2, [0.5, 1.0], SpanwiseSpacing::TipCosine),
        (0.3, [0.0, 0.7], SpanwiseSpacing::TipCosine),
        (0.25, [0.33, 0.81], SpanwiseSpacing::Uniform),
        (0.013, [0.05, 0.95], SpanwiseSpacing::TipCosine),
    ] {
        let mut cfg = Config { spanwise_spacing: spacing, ..base.clone() };
        cfg.flap.chord_fraction = cf;
        (cfg.flap.span_start, cfg.flap.span_end) = (ends[0], ends[1]);
        let spec = crate::case::Case::of(&cfg).unwrap().wing().clone();
        let xs = spec.chord_stations();
        let plain = cosine_stations(spec.chordwise);
        assert!(xs.contains(&(1.0 - cf)), "{cf}: {xs:?}");
        assert!(xs.windows(2).all(|w| w[1] > w[0]) && xs[0] == 0.0 && xs[spec.chordwise] == 1.0);
        for (k, (a, b)) in xs.iter().zip(&plain).enumerate().skip(1) {
            let gap = (plain[k] - plain[k - 1]).max(plain[(k + 1).min(spec.chordwise)] - plain[k]);
            assert!((a - b).abs() <= gap, "{cf}: station {k} moved {a} from {b}");
        }
        let ys = spec.strip_edges();
        let s = spec.semispan();
        for e in ends {
            assert!(ys.iter().any(|y| ((y - spec.root_y()) / s - e).abs() < 1e-14), "{ends:?}: {ys:?}");
        }
        assert!(ys.windows(2).all(|w| w[1] > w[0]));
        let mesh = spec.mesh();
        assert_eq!(mesh.panels.len(), 2 * spec.chordwise * spec.spanwise + spec.chordwise);
        cfg.flap.hinge = FlapHinge::Locked;
        let locked = crate::case::Case::of(&cfg).unwrap().wing().mesh();
        cfg.flap.chord_fraction = 0.0;
        let plain = crate::case::Case::of(&cfg).unwrap().wing().mesh();
        let same = locked.panels.iter().zip(&plain.panels).all(|(a, b)| a.centroid == b.centroid);
        assert!(same && locked.panels.len() == plain.panels.len(), "a locked flap changed the mesh");
    }
}
