//! Panel kernels against independent computations (docs/method.md §2, §5.2, §7).
//!
//! Contract under test (kernels.rs):
//!
//! * source  b(P) = (1/4π) ∫_S 1/|P − Q| dS,
//! * doublet c(P) = (1/4π) ∫_S n·(P − Q)/|P − Q|³ dS = Ω/4π, positive on the side the
//!   normal points to,
//! * `panel_influence` = `near_field` within FAR_FIELD_FACTOR × diameter of the centroid
//!   and `far_field` (to the quadrupole) beyond.
//!
//! The references are built here from nothing but the panel's corners: an adaptive
//! tensor Gauss–Legendre quadrature of the two integrands over the bilinear map of the
//! quad, closed-form solid angles, and the Gauss identity on closed meshes.

use std::f64::consts::PI;

use crate::aero::influence::{
    assemble, assemble_with, far_field, near_field, panel_doublet, panel_doublets, panel_influence, panel_influences,
    pieces_far_field, z_partners, Targets, FAR_FIELD_FACTOR, PIECE_FACTOR,
};
use crate::config::{Config, MeshSpec};
use crate::geometry::body::BodySpec;
use crate::geometry::wing::WingSpec;
use crate::geometry::{mirror, Mesh, Panel, Vec3};

use crate::testing::gauss_legendre;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// xorshift64* with a fixed seed: reproducible pseudo-random numbers without a crate.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.max(1))
    }
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [a, b).
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }
    /// Uniform on the unit sphere.
    fn unit_vector(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

/// Bilinear map of the quad's four corners: X(u, v), u, v ∈ [0, 1].
fn bilinear(c: &[Vec3; 4], u: f64, v: f64) -> Vec3 {
    c[0] * ((1.0 - u) * (1.0 - v)) + c[1] * (u * (1.0 - v)) + c[2] * (u * v) + c[3] * ((1.0 - u) * v)
}

/// (X_u × X_v): the area element times the (right-hand-rule) normal.
fn area_vector(c: &[Vec3; 4], u: f64, v: f64) -> Vec3 {
    let xu = (c[1] - c[0]) * (1.0 - v) + (c[2] - c[3]) * v;
    let xv = (c[3] - c[0]) * (1.0 - u) + (c[2] - c[1]) * u;
    xu.cross(&xv)
}

/// Adaptive tensor Gauss–Legendre quadrature of b and c over the bilinear quad.
///
/// A parameter cell is integrated with `n`×`n` nodes once P is more than 2.5 cell sizes
/// (largest corner-to-corner distance of the mapped cell) from the cell's centre, and
/// split in four otherwise. Then the nearest complex singularity of the integrand is at
/// least ≈ 2·(2.5 − 0.71) = 3.6 half-widths away in the cell's [−1, 1] coordinates, so the
/// Gauss error per cell is of order ρ^(−2n), ρ = 3.6 + √(3.6² + 1) ≈ 7.3: 1e-34 for n = 20,
/// far below round-off. The answer is accurate to round-off for every point not on the
/// panel itself (tested below against the rectangle's closed form).
struct Quadrature {
    nodes: Vec<(f64, f64)>,
}

impl Quadrature {
    fn new(n: usize) -> Self {
        Quadrature { nodes: gauss_legendre(n) }
    }

    fn integrate(&self, c: &[Vec3; 4], p: &Vec3) -> (f64, f64) {
        let mut acc = (0.0, 0.0);
        self.cell(c, p, 0.0, 1.0, 0.0, 1.0, 0, &mut acc);
        (acc.0 / (4.0 * PI), acc.1 / (4.0 * PI))
    }

    #[allow(clippy::too_many_arguments)]
    fn cell(&self, c: &[Vec3; 4], p: &Vec3, u0: f64, u1: f64, v0: f64, v1: f64, depth: usize, acc: &mut (f64, f64)) {
        let k = [bilinear(c, u0, v0), bilinear(c, u1, v0), bilinear(c, u1, v1), bilinear(c, u0, v1)];
        let mut h: f64 = 0.0;
        for i in 0..4 {
            for j in i + 1..4 {
                h = h.max((k[i] - k[j]).norm());
            }
        }
        let centre = bilinear(c, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
        if (p - centre).norm() < 2.5 * h && depth < 40 {
            let (um, vm) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
            self.cell(c, p, u0, um, v0, vm, depth + 1, acc);
            self.cell(c, p, um, u1, v0, vm, depth + 1, acc);
            self.cell(c, p, um, u1, vm, v1, depth + 1, acc);
            self.cell(c, p, u0, um, vm, v1, depth + 1, acc);
            return;
        }
        let (du, dv) = (u1 - u0, v1 - v0);
        for &(su, wu) in &self.nodes {
            let u = u0 + du * su;
            for &(sv, wv) in &self.nodes {
                let v = v0 + dv * sv;
                let q = bilinear(c, u, v);
                let jac = area_vector(c, u, v);
                let w = wu * wv * du * dv;
                let r = p - q;
                let d2 = r.norm_squared();
                let d = d2.sqrt();
                acc.0 += w * jac.norm() / d;
                acc.1 += w * r.dot(&jac) / (d2 * d);
            }
        }
    }
}

/// Right-handed orthonormal frame (l, m, n) of a planar quad and its corners in it,
/// computed here independently of `Panel::new`.
struct Frame {
    origin: Vec3,
    l: Vec3,
    m: Vec3,
    n: Vec3,
    /// Corners in (l, m), counter-clockwise, degenerate edges dropped.
    poly: Vec<[f64; 2]>,
}

impl Frame {
    fn new(c: &[Vec3; 4]) -> Self {
        let n = (c[2] - c[0]).cross(&(c[3] - c[1])).normalize();
        let origin = (c[0] + c[1] + c[2] + c[3]) / 4.0;
        let l = (c[2] - c[0]).normalize();
        let m = n.cross(&l);
        let mut poly: Vec<[f64; 2]> = Vec::new();
        for q in c {
            let r = q - origin;
            assert!(r.dot(&n).abs() < 1e-14, "test panels are planar");
            let xy = [r.dot(&l), r.dot(&m)];
            if poly.last().is_none_or(|p| (p[0] - xy[0]).hypot(p[1] - xy[1]) > 1e-14) {
                poly.push(xy);
            }
        }
        if (poly[0][0] - poly[poly.len() - 1][0]).hypot(poly[0][1] - poly[poly.len() - 1][1]) < 1e-14 {
            poly.pop();
        }
        Frame { origin, l, m, n, poly }
    }

    fn to_global(&self, x: f64, y: f64, z: f64) -> Vec3 {
        self.origin + self.l * x + self.m * y + self.n * z
    }

    fn inside(&self, x: f64, y: f64) -> bool {
        let k = self.poly.len();
        (0..k).all(|i| {
            let (a, b) = (self.poly[i], self.poly[(i + 1) % k]);
            (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) > 0.0
        })
    }

    /// Distance from the global point to the (flat, convex) panel.
    fn distance(&self, p: &Vec3) -> f64 {
        let r = p - self.origin;
        let (x, y, z) = (r.dot(&self.l), r.dot(&self.m), r.dot(&self.n));
        if self.inside(x, y) {
            return z.abs();
        }
        let k = self.poly.len();
        let mut d2 = f64::INFINITY;
        for i in 0..k {
            let (a, b) = (self.poly[i], self.poly[(i + 1) % k]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let t = (((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
            let (dx, dy) = (x - a[0] - t * ex, y - a[1] - t * ey);
            d2 = d2.min(dx * dx + dy * dy);
        }
        (d2 + z * z).sqrt()
    }

    fn bounds(&self) -> (f64, f64, f64, f64) {
        let xs = self.poly.iter().map(|p| p[0]);
        let ys = self.poly.iter().map(|p| p[1]);
        (
            xs.clone().fold(f64::INFINITY, f64::min),
            xs.fold(f64::NEG_INFINITY, f64::max),
            ys.clone().fold(f64::INFINITY, f64::min),
            ys.fold(f64::NEG_INFINITY, f64::max),
        )
    }
}

fn v(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}

fn unit_square() -> [Vec3; 4] {
    [v(-0.5, -0.5, 0.0), v(0.5, -0.5, 0.0), v(0.5, 0.5, 0.0), v(-0.5, 0.5, 0.0)]
}

/// A planar, skewed trapezoid (no two sides parallel except one pair, not centred).
fn skewed_quad() -> [Vec3; 4] {
    [v(0.1, -0.2, 0.0), v(1.3, 0.0, 0.0), v(0.9, 0.7, 0.0), v(0.3, 0.55, 0.0)]
}

/// A triangle given as a quad whose last two corners coincide.
fn triangle() -> [Vec3; 4] {
    [v(0.0, 0.0, 0.0), v(1.0, 0.1, 0.0), v(0.3, 0.8, 0.0), v(0.3, 0.8, 0.0)]
}

/// Rotation about a unit axis by an angle (Rodrigues).
fn rotate(p: &Vec3, axis: &Vec3, angle: f64) -> Vec3 {
    let k = axis.normalize();
    p * angle.cos() + k.cross(p) * angle.sin() + k * (k.dot(p) * (1.0 - angle.cos()))
}

/// The skewed quad rotated by 1.1 rad about (1, 2, 0.5) and shifted: a general panel in 3-D.
fn tilted_quad() -> [Vec3; 4] {
    let axis = v(1.0, 2.0, 0.5);
    let shift = v(0.3, -1.2, 2.0);
    skewed_quad().map(|c| rotate(&c, &axis, 1.1) + shift)
}

/// A tilted triangle with the repeated corner first (exercises the frame fallback in
/// `Panel::new`, which takes l from edge 2→3 then).
fn tilted_triangle() -> [Vec3; 4] {
    let t = triangle();
    let axis = v(-0.4, 0.3, 1.0);
    let shift = v(-2.0, 0.5, 0.7);
    [t[2], t[2], t[0], t[1]].map(|c| rotate(&c, &axis, 2.3) + shift)
}

fn test_panels() -> Vec<(&'static str, [Vec3; 4])> {
    vec![
        ("unit square", unit_square()),
        ("skewed quad", skewed_quad()),
        ("triangle", triangle()),
        ("tilted quad", tilted_quad()),
        ("tilted triangle", tilted_triangle()),
    ]
}

// ---------------------------------------------------------------------------------------
// 1. Brute-force quadrature
// ---------------------------------------------------------------------------------------

/// Compares `near_field` with the adaptive quadrature at random points, returning the
/// largest (source, doublet) errors. Source: relative error. Doublet: error relative to
/// max(|c|, A/(4π r²)), r the distance to the centroid; the doublet passes through zero
/// near the panel plane, and there its natural scale is the point-doublet magnitude.
fn quadrature_errors(c: &[Vec3; 4], points: &[Vec3], quad: &Quadrature) -> (f64, f64) {
    let panel = Panel::new(*c);
    let (mut es, mut ed) = (0.0f64, 0.0f64);
    for p in points {
        let (bq, cq) = quad.integrate(c, p);
        let inf = near_field(&panel, p);
        assert!(bq > 0.0);
        es = es.max((inf.source - bq).abs() / bq);
        let r2 = (p - panel.centroid).norm_squared();
        let scale = cq.abs().max(panel.area / (4.0 * PI * r2));
        ed = ed.max((inf.doublet - cq).abs() / scale);
    }
    (es, ed)
}

/// Random points around a panel of size L (its diameter), at distances from the panel
/// between d_min·L and d_max·L (log-uniform), in four families: above the footprint,
/// the mirror points below it, outside the footprint's prism (a random boundary point
/// plus a random offset, kept if its true distance to the panel is in range), and
/// exactly in the panel plane outside the footprint.
fn sample_points(c: &[Vec3; 4], rng: &mut Rng, count: usize, d_min: f64, d_max: f64) -> [Vec<Vec3>; 4] {
    let frame = Frame::new(c);
    let size = Panel::new(*c).diameter;
    let (x0, x1, y0, y1) = frame.bounds();
    let (lo, hi) = (d_min.ln(), d_max.ln());
    let mut above = Vec::new();
    let mut below = Vec::new();
    while above.len() < count {
        let (x, y) = (rng.range(x0, x1), rng.range(y0, y1));
        if !frame.inside(x, y) {
            continue;
        }
        let z = size * rng.range(lo, hi).exp();
        above.push(frame.to_global(x, y, z));
        below.push(frame.to_global(x, y, -z));
    }
    let k = frame.poly.len();
    let boundary = |rng: &mut Rng| {
        let i = (rng.next_u64() % k as u64) as usize;
        let (a, b) = (frame.poly[i], frame.poly[(i + 1) % k]);
        let t = rng.uniform();
        [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
    };
    let mut outside = Vec::new();
    let mut in_plane = Vec::new();
    while outside.len() < count || in_plane.len() < count / 2 {
        let q = boundary(rng);
        let d = size * rng.range(lo, hi).exp();
        let u = rng.unit_vector();
        let (x, y, z) = (q[0] + d * u.x, q[1] + d * u.y, d * u.z);
        for (zz, set, want) in [(z, &mut outside, count), (0.0, &mut in_plane, count / 2)] {
            let p = frame.to_global(x, y, zz);
            let dist = frame.distance(&p);
            if set.len() < want && !frame.inside(x, y) && dist >= d_min * size && dist <= d_max * size {
                set.push(p);
            }
        }
    }
    [above, below, outside, in_plane]
}

/// Closed form for the rectangle [x0, x1] × [y0, y1] in the plane z = 0 (normal +z) at
/// P = (x, y, z): inclusion–exclusion over the four rectangles with a corner under P, with
/// G(a, b, z) = ∫₀^a∫₀^b dA/r = a·asinh(b/√(a²+z²)) + b·asinh(a/√(b²+z²)) − |z|·atan(ab/(|z|R))
/// and Ω(a, b, z) = atan(ab/(zR)), R = √(a²+b²+z²), both odd in a and in b.
fn rectangle_closed_form(x0: f64, x1: f64, y0: f64, y1: f64, p: &Vec3) -> (f64, f64) {
    let z = p.z;
    let g = |a: f64, b: f64| {
        let r = (a * a + b * b + z * z).sqrt();
        let mut s = a * (b / (a * a + z * z).sqrt()).asinh() + b * (a / (b * b + z * z).sqrt()).asinh();
        if z != 0.0 {
            s -= z.abs() * (a * b / (z.abs() * r)).atan();
        }
        s
    };
    let w = |a: f64, b: f64| if z == 0.0 { 0.0 } else { (a * b / (z * (a * a + b * b + z * z).sqrt())).atan() };
    let (a0, a1, b0, b1) = (x0 - p.x, x1 - p.x, y0 - p.y, y1 - p.y);
    let src = g(a1, b1) - g(a0, b1) - g(a1, b0) + g(a0, b0);
    let omega = w(a1, b1) - w(a0, b1) - w(a1, b0) + w(a0, b0);
    (src / (4.0 * PI), omega / (4.0 * PI))
}

/// The reference quadrature against the rectangle's closed form, at points from 1e-3 to
/// 5 sizes from it: both are exact to round-off, so 1e-12 (measured 4.6e-14). This is
/// what justifies using the quadrature as the reference for the other panel shapes.
#[test]
fn quadrature_reference_matches_rectangle_closed_form() {
    let quad = Quadrature::new(20);
    let rect = [v(-1.0, -0.25, 0.0), v(1.0, -0.25, 0.0), v(1.0, 0.25, 0.0), v(-1.0, 0.25, 0.0)];
    let mut rng = Rng::new(4242);
    let sets = sample_points(&rect, &mut rng, 15, 1e-3, 5.0);
    let mut worst: f64 = 0.0;
    for p in sets.iter().flatten() {
        let (bq, cq) = quad.integrate(&rect, p);
        let (be, ce) = rectangle_closed_form(-1.0, 1.0, -0.25, 0.25, p);
        let scale = ce.abs().max(1.0 / (4.0 * PI * p.norm_squared()));
        let e = ((bq - be).abs() / be).max((cq - ce).abs() / scale);
        worst = worst.max(e);
        assert!(e < 1e-12, "{p:?}: quadrature ({bq}, {cq}) vs closed form ({be}, {ce})");
    }
    println!("quadrature vs closed form: worst {worst:.2e}");
}

/// `near_field` against the rectangle's closed form, for a 2 × 0.5 rectangle
///
/// (a) axis-aligned about the origin, so that the kernel's local coordinates of P are
///     exact and any error is the kernel's own: points 1e-5 to 20 sizes away, above,
///     below, outside and in the plane. Tolerance 1e-10. Far away, round-off grows like
///     (r/L)² in both closed forms (edge logarithms ln(1 + O(L/r)) summed to a result
///     O(L/r) smaller): ≈ 1e-13 at 20 L. Close to the plane the kernel's doublet has
///     ≈ 2e-17·L/z absolute round-off (see `round_off_near_the_plane`): ≈ 5e-12 at
///     z = 1e-5 L. Measured 1.0e-11 (axis-aligned), 5.8e-13 (rotated).
/// (b) rotated and shifted in 3-D (the point is generated in the rectangle's frame and
///     mapped out): points 1e-3 to 20 sizes away. Here mapping P costs ~1e-15 absolute in
///     its coordinates, times the kernel's gradient (≤ 1/(2π d) for the doublet at
///     distance d from an edge): ≈ 2e-13 at d = 1e-3 L, so the same 1e-10 holds.
#[test]
fn near_field_matches_rectangle_closed_form() {
    let local = [v(-1.0, -0.25, 0.0), v(1.0, -0.25, 0.0), v(1.0, 0.25, 0.0), v(-1.0, 0.25, 0.0)];
    let axis = v(0.3, -1.0, 0.8).normalize();
    let angle = 0.9;
    let shift = v(1.0, 2.0, -0.5);
    let placed = local.map(|c| rotate(&c, &axis, angle) + shift);
    let mut rng = Rng::new(31337);
    for (name, corners, ranges, map) in [
        ("axis-aligned", local, vec![(1e-5, 1e-3), (1e-3, 1.0), (1.0, 20.0)], false),
        ("rotated", placed, vec![(1e-3, 1.0), (1.0, 20.0)], true),
    ] {
        let panel = Panel::new(corners);
        let mut worst: f64 = 0.0;
        for (d_min, d_max) in ranges {
            let sets = sample_points(&local, &mut rng, 100, d_min, d_max);
            for q in sets.iter().flatten() {
                let p = if map { rotate(q, &axis, angle) + shift } else { *q };
                let inf = near_field(&panel, &p);
                let (be, ce) = rectangle_closed_form(-1.0, 1.0, -0.25, 0.25, q);
                let scale = ce.abs().max(1.0 / (4.0 * PI * q.norm_squared()));
                let es = (inf.source - be).abs() / be;
                let ed = (inf.doublet - ce).abs() / scale;
                worst = worst.max(es).max(ed);
                assert!(
                    es < 1e-10 && ed < 1e-10,
                    "{name}: {q:?}: near_field ({}, {}) vs closed form ({be}, {ce})",
                    inf.source,
                    inf.doublet
                );
            }
        }
        println!("near_field vs rectangle closed form, {name}: worst {worst:.2e}");
    }
}

/// Test 1: `near_field` against brute-force quadrature, at 0.2–5 panel sizes.
///
/// Tolerance 1e-11: the quadrature is exact to round-off (see above), and the closed
/// forms lose at most ≈ (r/L)² digits to cancellation (the edge logarithms are
/// ln(1 + O(L/r)), summed to a result O(L/r) smaller than each term): 25·1e-16 at 5L.
/// Measured: 2.0e-14 (source) and 7.0e-15 (doublet).
#[test]
fn near_field_matches_quadrature() {
    let quad = Quadrature::new(20);
    let mut rng = Rng::new(0x5eed_1234_abcd_0001);
    let mut worst = (0.0f64, 0.0f64);
    for (name, c) in test_panels() {
        let sets = sample_points(&c, &mut rng, 60, 0.2, 5.0);
        for (set, pts) in ["above", "below", "outside", "in plane"].iter().zip(sets.iter()) {
            let (es, ed) = quadrature_errors(&c, pts, &quad);
            println!("{name:16} {set:9}: source {es:.2e}, doublet {ed:.2e}");
            assert!(es < 1e-11, "{name}, {set}: source relative error {es:.3e}");
            assert!(ed < 1e-11, "{name}, {set}: doublet error {ed:.3e}");
            worst = (worst.0.max(es), worst.1.max(ed));
        }
    }
    println!("worst: source {:.2e}, doublet {:.2e}", worst.0, worst.1);
}

/// Test 1b: the same close to the panel, 1e-3–0.2 panel sizes from it, where the
/// adaptive quadrature refines towards the nearest point. Same tolerance argument; the
/// closed forms have no cancellation there. Measured ≲ 6e-14.
#[test]
fn near_field_matches_quadrature_close_to_the_panel() {
    let quad = Quadrature::new(20);
    let mut rng = Rng::new(0x0bad_cafe_f00d_0002);
    for (name, c) in test_panels() {
        let sets = sample_points(&c, &mut rng, 12, 1e-3, 0.2);
        for (set, pts) in ["above", "below", "outside", "in plane"].iter().zip(sets.iter()) {
            let (es, ed) = quadrature_errors(&c, pts, &quad);
            println!("{name:16} {set:9}: source {es:.2e}, doublet {ed:.2e}");
            assert!(es < 1e-11, "{name}, {set}: source relative error {es:.3e}");
            assert!(ed < 1e-11, "{name}, {set}: doublet error {ed:.3e}");
        }
    }
}

/// The panel's own frame and normal agree with the independent ones used above (else the
/// quadrature comparison would compare different things).
#[test]
fn panel_frame_matches_corners() {
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let frame = Frame::new(&c);
        assert!((panel.normal - frame.n).norm() < 1e-14, "{name}: normal");
        // The bilinear area vector points along the normal everywhere (a planar,
        // counter-clockwise quad).
        for (u, w) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.7)] {
            let a = area_vector(&c, u, w);
            assert!(a.normalize().dot(&panel.normal) > 1.0 - 1e-14, "{name}: orientation");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 2. Unit-square solid angle
// ---------------------------------------------------------------------------------------

/// Test 2: the unit square's solid angle over its centre, Ω = 4 atan(1/(4z√(½ + z²))).
/// Tolerance 1e-6 on the tabulated 7-digit values (their rounding is 5e-7), 1e-13 on the
/// formula itself (round-off of the two atan2's).
#[test]
fn unit_square_solid_angle() {
    let panel = Panel::new(unit_square());
    let table = [(0.001, 6.271872), (0.1, 5.170198), (0.5, 2.094395), (2.0, 0.235430)];
    for (z, omega_ref) in table {
        let omega = 4.0 * PI * near_field(&panel, &v(0.0, 0.0, z)).doublet;
        let formula = 4.0 * (1.0 / (4.0 * z * (0.5 + z * z).sqrt())).atan();
        println!("z = {z}: Ω = {omega:.9}, table {omega_ref}, formula {formula:.12}");
        assert!((omega - omega_ref).abs() < 1e-6, "z = {z}: Ω = {omega} vs {omega_ref}");
        // The centre lies on the diagonal the kernel splits the square along; there the
        // two triangles' van Oosterom denominators are O(z) sums of O(1) terms, so Ω
        // carries ≈ 1e-16·L/z absolute round-off (1.4e-13 measured at z = 0.001).
        assert!((omega - formula).abs() < 1e-12, "z = {z}: Ω = {omega} vs formula {formula}");
        // Below the panel the sign flips.
        let below = 4.0 * PI * near_field(&panel, &v(0.0, 0.0, -z)).doublet;
        assert!((below + omega).abs() < 1e-12, "z = −{z}: Ω = {below}, expected {}", -omega);
        // panel_influence is the same here (well inside the far-field radius).
        assert_eq!(panel_influence(&panel, &v(0.0, 0.0, z)), near_field(&panel, &v(0.0, 0.0, z)));
    }
    // In the plane, outside the panel: exactly the principal value 0, and continuously
    // approached just off the plane (|Ω| = O(z)).
    for (x, y) in [(1.0, 0.0), (0.0, -0.8), (2.0, 3.0), (-0.7, 0.7), (0.5, 0.9), (1.5, 0.5)] {
        let c0 = near_field(&panel, &v(x, y, 0.0)).doublet;
        assert_eq!(c0, 0.0, "in-plane point ({x}, {y})");
        for z in [1e-9, -1e-9, 1e-6, -1e-6] {
            let cz = near_field(&panel, &v(x, y, z)).doublet;
            assert!(cz.abs() < 2.0 * z.abs() && cz * z >= 0.0, "({x}, {y}, {z}): c = {cz}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 3. Parity, sign and limits
// ---------------------------------------------------------------------------------------

/// Test 3: b is even in z and positive, c is odd in z, with relative tolerance 1e-13
/// (round-off: the two evaluations differ only in the sign of z in the same formulae);
/// c → ±½ just above/below the panel (|c ∓ ½| < 1e-6 at z = 1e-8 L: the deficit is
/// O(z/e) with e ≥ 0.05 L the distance to the nearest edge); b is continuous across the
/// plane inside the footprint (|Δb| ≤ z/2 + 1e-14, since ∂b/∂z = −c → ∓½).
#[test]
fn source_even_doublet_odd_and_jump_limits() {
    let mut rng = Rng::new(77);
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let frame = Frame::new(&c);
        let size = panel.diameter;
        let (x0, x1, y0, y1) = frame.bounds();
        let mut n = 0;
        while n < 200 {
            let (x, y) = (rng.range(x0 - size, x1 + size), rng.range(y0 - size, y1 + size));
            let z = size * 10f64.powf(rng.range(-6.0, 0.7));
            let up = near_field(&panel, &frame.to_global(x, y, z));
            let dn = near_field(&panel, &frame.to_global(x, y, -z));
            assert!(up.source > 0.0 && dn.source > 0.0, "{name}: b > 0");
            assert!(
                (up.source - dn.source).abs() <= 1e-13 * up.source,
                "{name}: b even: {} vs {}",
                up.source,
                dn.source
            );
            // Mapping the two points into 3-D costs ~1e-15 in their coordinates, times
            // |∇c| ≤ 1/(2π d) at distance d from the panel's edges (d ≥ z here).
            assert!(
                (up.doublet + dn.doublet).abs() <= 1e-15 * (1.0 + size / z),
                "{name}: c odd: {} vs {}",
                up.doublet,
                dn.doublet
            );
            assert!(up.doublet >= 0.0, "{name}: c ≥ 0 on the normal side, got {}", up.doublet);
            n += 1;
        }
        // Limits at points well inside the footprint: shrink the panel towards its centroid.
        let centre = frame.poly.iter().fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
        let centre = [centre[0] / frame.poly.len() as f64, centre[1] / frame.poly.len() as f64];
        for _ in 0..20 {
            let k = rng.next_u64() as usize % frame.poly.len();
            let t = rng.range(0.0, 0.7);
            let (x, y) =
                (centre[0] + t * (frame.poly[k][0] - centre[0]), centre[1] + t * (frame.poly[k][1] - centre[1]));
            let z = 1e-8 * size;
            let up = near_field(&panel, &frame.to_global(x, y, z));
            let dn = near_field(&panel, &frame.to_global(x, y, -z));
            let on = near_field(&panel, &frame.to_global(x, y, 0.0));
            assert!((up.doublet - 0.5).abs() < 1e-6, "{name}: c(0+) = {}", up.doublet);
            assert!((dn.doublet + 0.5).abs() < 1e-6, "{name}: c(0−) = {}", dn.doublet);
            assert_eq!(on.doublet, 0.0, "{name}: principal value on the panel");
            assert!(
                (up.source - on.source).abs() <= 0.5 * z + 1e-14,
                "{name}: b jumps: {} vs {}",
                up.source,
                on.source
            );
        }
    }
}

/// The wake's doublet-only kernel is the full kernel's doublet, bit for bit, near the
/// panel, across the far-field radius and in its plane (the wake assembly relies on it:
/// D must not change when the edge logarithms are skipped).
#[test]
fn doublet_only_kernel_is_the_full_kernels_doublet() {
    let mut rng = Rng::new(2026);
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let mut n = 0;
        for family in sample_points(&c, &mut rng, 200, 1e-6, 3.0 * FAR_FIELD_FACTOR) {
            for p in family {
                assert_eq!(panel_doublet(&panel, &p), panel_influence(&panel, &p).doublet, "{name} at {p:?}");
                n += 1;
            }
        }
        assert!(n >= 600, "{name}: {n} points");
    }
}

/// Closed-form source values in the plane of the unit square, including the singular
/// points the kernel must guard (the centre, corners, edge midpoints, a point on an
/// edge's extension): inclusion–exclusion over rectangles with a corner at P, with
/// F(a, b) = ∫₀^a∫₀^b dA/r = a·asinh(b/a) + b·asinh(a/b) (so 4 ln(1+√2) at the centre,
/// 2 ln(1+√2) at a corner). Tolerance 1e-14 (round-off of O(1) numbers); 1e-9 at
/// z = 1e-10 (b changes by at most z/2 + O(z ln z)).
#[test]
fn source_on_the_panel_closed_form() {
    let panel = Panel::new(unit_square());
    let f = |a: f64, b: f64| a * (b / a).asinh() + b * (a / b).asinh();
    let cases = [
        ((0.0, 0.0), 4.0 * f(0.5, 0.5)),
        ((0.5, 0.5), f(1.0, 1.0)),
        ((-0.5, 0.5), f(1.0, 1.0)),
        ((0.5, 0.0), 2.0 * f(1.0, 0.5)),
        ((0.0, -0.5), 2.0 * f(1.0, 0.5)),
        ((0.2, -0.1), f(0.3, 0.6) + f(0.7, 0.6) + f(0.3, 0.4) + f(0.7, 0.4)),
        // In the plane, outside: difference of rectangles, here P = (1, 0.5) on the
        // extension of the edge y = 0.5: F(1.5, 1) − F(0.5, 1).
        ((1.0, 0.5), f(1.5, 1.0) - f(0.5, 1.0)),
        // Outside, on neither edge line: P = (1, 1).
        ((1.0, 1.0), f(1.5, 1.5) - 2.0 * f(1.5, 0.5) + f(0.5, 0.5)),
    ];
    for ((x, y), integral) in cases {
        let inf = near_field(&panel, &v(x, y, 0.0));
        let exact = integral / (4.0 * PI);
        assert!(inf.source.is_finite() && inf.doublet == 0.0, "({x}, {y}): {inf:?}");
        assert!((inf.source - exact).abs() < 1e-14, "({x}, {y}): b = {} vs {exact}", inf.source);
        // And just off the plane, where the −zΩ term must not spoil it.
        let off = near_field(&panel, &v(x, y, 1e-10));
        assert!((off.source - exact).abs() < 1e-9, "({x}, {y}, 1e-10): b = {} vs {exact}", off.source);
    }
}

// ---------------------------------------------------------------------------------------
// 4. Gauss identity on closed meshes
// ---------------------------------------------------------------------------------------

/// Σ_k c_k(P) with the exact near field, plus the mirror images for a half model.
fn doublet_sum(mesh: &Mesh, p: &Vec3) -> f64 {
    let image = mirror(p);
    let mut s = 0.0;
    for panel in &mesh.panels {
        s += near_field(panel, p).doublet;
        if mesh.symmetric {
            s += near_field(panel, &image).doublet;
        }
    }
    s
}

/// Checks the identity at given interior/exterior points and at every `step`-th
/// collocation point moved ±ε·diameter along its normal (the limit the assembler's −½
/// self term relies on), and on the panel itself (principal value: −½).
fn check_gauss(name: &str, mesh: &Mesh, interior: &[Vec3], exterior: &[Vec3], step: usize) -> f64 {
    let mut worst: f64 = 0.0;
    for p in interior {
        let s = doublet_sum(mesh, p);
        worst = worst.max((s + 1.0).abs());
        assert!((s + 1.0).abs() < 1e-10, "{name}: interior {p:?}: Σc = {s:.15}");
    }
    for p in exterior {
        let s = doublet_sum(mesh, p);
        worst = worst.max(s.abs());
        assert!(s.abs() < 1e-10, "{name}: exterior {p:?}: Σc = {s:.3e}");
    }
    for (i, panel) in mesh.panels.iter().enumerate().step_by(step) {
        let eps = 1e-4 * panel.diameter;
        let inside = doublet_sum(mesh, &(panel.centroid - panel.normal * eps));
        let outside = doublet_sum(mesh, &(panel.centroid + panel.normal * eps));
        let on = doublet_sum(mesh, &panel.centroid);
        worst = worst.max((inside + 1.0).abs()).max(outside.abs()).max((on + 0.5).abs());
        assert!((inside + 1.0).abs() < 1e-10, "{name}: panel {i} −εn: Σc = {inside:.15}");
        assert!(outside.abs() < 1e-10, "{name}: panel {i} +εn: Σc = {outside:.3e}");
        assert!((on + 0.5).abs() < 1e-10, "{name}: panel {i} on the panel: Σc = {on:.15}");
    }
    println!("{name}: {} panels, worst Gauss-identity error {worst:.2e}", mesh.panels.len());
    worst
}

/// Test 4: the Gauss identity to 1e-10 (the kernel is exact for flat panels and these
/// meshes are watertight polyhedra with planar faces, so only round-off remains: a few
/// hundred terms of size ≤ ½ give ~1e-14; measured ≤ 7.3e-15 for the bodies).
#[test]
fn gauss_identity_sphere_and_ellipsoid() {
    let sphere = BodySpec::sphere(1.0, 12, 24, false).mesh().unwrap();
    let half = BodySpec::sphere(1.0, 12, 12, true).mesh().unwrap();
    let ellipsoid = BodySpec { semi_axis: 2.0, radius: 1.0, axial: 16, azimuthal: 20, half: false }.mesh().unwrap();
    let half_ellipsoid = BodySpec { semi_axis: 2.0, radius: 1.0, axial: 16, azimuthal: 10, half: true }.mesh().unwrap();
    let sphere_in = [v(0.0, 0.0, 0.0), v(0.3, 0.2, -0.4), v(-0.1, -0.6, 0.2), v(0.0, 0.0, 0.9), v(0.9, 0.0, 0.0)];
    let sphere_out = [v(0.0, 0.0, 1.5), v(2.0, 0.3, 0.1), v(-1.0, -1.0, 1.0), v(0.0, 1.2, 0.0), v(30.0, 5.0, -2.0)];
    let ell_in = [v(0.0, 0.0, 0.0), v(1.5, 0.2, -0.3), v(-1.7, -0.1, 0.2), v(0.4, -0.7, 0.5)];
    let ell_out = [v(2.2, 0.0, 0.0), v(0.0, 0.0, -1.1), v(1.8, 0.5, 0.5), v(-3.0, 2.0, 1.0)];
    check_gauss("full sphere", &sphere, &sphere_in, &sphere_out, 1);
    check_gauss("half sphere + image", &half, &sphere_in, &sphere_out, 1);
    check_gauss("prolate ellipsoid", &ellipsoid, &ell_in, &ell_out, 1);
    check_gauss("half ellipsoid + image", &half_ellipsoid, &ell_in, &ell_out, 1);
}

fn wing_mesh(aspect_ratio: f64, chordwise: usize, spanwise: usize) -> (WingSpec, Mesh) {
    let cfg = Config { aspect_ratio, mesh: MeshSpec::Custom { chordwise, spanwise }, ..Config::default() };
    let spec = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap();
    let mesh = spec.mesh();
    (spec, mesh)
}

/// Test 4 (wing): the NACA 0012 half wing with its mirror image is a closed polyhedron
/// (the root plane is not panelled; the image closes it), so the identity holds to
/// round-off there too: measured 1.3e-12 (8×10) and 6.5e-12 (12×24). These come from
/// the ±εn points, 1e-4 D above the split diagonal of their own parallelogram panel and
/// above the edges of its coplanar neighbours, where the kernel carries ≈ 2e-17·D/z of
/// round-off (`round_off_near_the_plane`); with ε = 1e-2 D they fall to 6e-14. Interior points on the chord line (the section polygon contains
/// it for 0 < x < c), exterior points around, in the wake plane, beyond the tip and on
/// the symmetry plane.
#[test]
fn gauss_identity_wing() {
    for (ar, nc, ns, step) in [(2.0, 8, 10, 1), (1.0, 12, 24, 3)] {
        let (spec, mesh) = wing_mesh(ar, nc, ns);
        let s = spec.semispan();
        assert!((s - 2.0 * ar).abs() < 1e-15);
        let interior = [
            v(0.6, s / 2.0, 0.0),
            v(0.6, -s / 2.0, 0.0),
            v(1.0, 0.0, 0.0),
            v(1.9, 0.9 * s, 0.0),
            v(0.05, 0.99 * s, 0.0),
            v(0.6, 0.3 * s, 0.08),
        ];
        let exterior = [
            v(0.6, s / 2.0, 0.5),
            v(0.6, s / 2.0, -0.2),
            v(-0.5, 1.0, 0.0),
            v(2.5, s / 2.0, 0.0),
            v(1.0, s + 0.5, 0.0),
            v(0.6, 0.0, 0.3),
            v(1.0, -s - 0.1, 0.0),
        ];
        check_gauss(&format!("NACA 0012 wing AR {ar}, {nc}×{ns}"), &mesh, &interior, &exterior, step);
    }
}

/// The assembled doublet matrix has row sums −1 (Σ_k C_ik, self term −½ included). For
/// the 6 × 12 sphere every panel pair is within the far-field radius (6 diameters ≈ 3.6,
/// more than the sphere's diameter 2), so it is the exact identity, 1e-10; for the finer sphere
/// and the wing the far-field forms enter and the row sums are off by their error:
/// tolerance 1e-5 (measured 3.3e-7 and 2.4e-7: sums of many far-field errors, each
/// ≤ 2e-4 of an already small term and of both signs; the point forms from 12 diameters
/// give the wing 3.2e-6).
#[test]
fn assembled_doublet_row_sums() {
    for (name, mesh, tol) in [
        ("sphere 6 × 12", BodySpec::sphere(1.0, 6, 12, false).mesh().unwrap(), 1e-10),
        ("half sphere 6 × 6", BodySpec::sphere(1.0, 6, 6, true).mesh().unwrap(), 1e-10),
        ("sphere 12 × 24", BodySpec::sphere(1.0, 12, 24, false).mesh().unwrap(), 1e-5),
        ("wing AR 2", wing_mesh(2.0, 12, 24).1, 1e-5),
    ] {
        let m = assemble(&mesh);
        let n = mesh.body_panels();
        let mut worst: f64 = 0.0;
        for i in 0..n {
            let s: f64 = (0..n).map(|k| m.doublet[(i, k)]).sum();
            worst = worst.max((s + 1.0).abs());
        }
        println!("{name}: worst |Σ_k C_ik + 1| = {worst:.2e}");
        assert!(worst < tol, "{name}: row sums off by {worst:.3e}");
        // Entries are the panel's plus its image's panel_influence, self term −½.
        let mut rng = Rng::new(99);
        for _ in 0..200 {
            let i = rng.next_u64() as usize % n;
            let k = rng.next_u64() as usize % n;
            let p = mesh.panels[i].centroid;
            let mut expect = panel_influence(&mesh.panels[k], &p);
            if mesh.symmetric {
                expect += panel_influence(&mesh.panels[k], &mirror(&p));
            }
            let self_term = if i == k { -0.5 } else { 0.0 };
            assert!((m.doublet[(i, k)] - expect.doublet - self_term).abs() < 1e-15, "{name}: C[{i},{k}]");
            assert!((m.source[(i, k)] - expect.source).abs() < 1e-15, "{name}: B[{i},{k}]");
        }
    }
}

/// The z-symmetric assembly (half the body columns and half the wake rows computed, the
/// rest copied: C_{īk̄} = C_ik, B_{īk̄} = B_ik, D_{īw} = −D_iw) equals the full one for the
/// wing alone, a mid-wing body and a swept tapered wing, to the kernel's own round-off:
/// a copy is the coefficient of the reflected pair, whose frames are built from reordered
/// corners, and near a neighbouring panel's plane the doublet carries ≈ 1e-15·L/z of
/// round-off (`round_off_near_the_plane`); adjacent collocation points lie z/L ≈ 1e-3
/// above their neighbours' planes on the curved section (less for long panels), so
/// ≈ 1e-12 of the largest entry for AR 2 and up to 1e-10 for the AR 7 wing's panels,
/// 3.5 times as long (measured for C: 1.1e-12, 1.5e-12, 8.2e-11; B and D 1e-14 and
/// below). Tolerance 2e-10: what the full assembly itself carries. A mesh that is not
/// symmetric is assembled in full.
#[test]
fn symmetric_assembly_equals_the_full_one() {
    let cases = [
        ("wing AR 2", Config::default()),
        ("wing-body D/c 0.4", Config { body_diameter_ratio: 0.4, ..Config::default() }),
        ("swept tapered AR 7", Config { aspect_ratio: 7.0, taper_ratio: 0.5, sweep_deg: 30.0, ..Config::default() }),
    ];
    for (name, cfg) in cases {
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh();
        let partners = z_partners(&mesh).unwrap_or_else(|| panic!("{name}: symmetric"));
        let self_paired = partners.iter().enumerate().filter(|&(k, &p)| p == k).count();
        assert!(self_paired < mesh.body_panels() / 4, "{name}: {self_paired} panels their own partners");
        let fast = assemble(&mesh);
        let full = assemble_with(&mesh, None);
        for (what, a, b) in
            [("C", &fast.doublet, &full.doublet), ("B", &fast.source, &full.source), ("D", &fast.wake, &full.wake)]
        {
            let scale = b.norm_max();
            let diff = (a - b).norm_max();
            println!("{name}: {what} max |Δ| = {diff:.2e} of {scale:.2e}");
            assert!(diff <= 2e-10 * scale, "{name}: {what} differs by {diff:e} (scale {scale:e})");
        }
        assert!(fast.evaluations < full.evaluations * 6 / 10, "{name}: {} of {}", fast.evaluations, full.evaluations);
    }
    // One corner moved off the reflection: no pairs, the full assembly.
    let mut mesh = crate::case::Case::of(&Config::default()).map(|c| c.wing().clone()).unwrap().mesh();
    let c = mesh.panels[3].corners;
    mesh.panels[3] = Panel::new([c[0], c[1] + v(0.0, 0.0, 1e-9), c[2], c[3]]);
    assert!(z_partners(&mesh).is_none(), "a perturbed corner breaks the symmetry");
    assert_eq!(assemble(&mesh).evaluations, assemble_with(&mesh, None).evaluations);
}

/// The assembly's batched evaluation (`panel_influences`, `panel_doublets`: the far-field
/// test and forms four targets at a time, the others queued by form and evaluated four
/// at a time, all in SIMD lanes) gives every coefficient exactly as `panel_influence`
/// and `panel_doublet` do point by point: the same double, equal by `==` (the lanes' dot
/// products may give a zero the other sign; nothing else may differ, as the lanes are
/// independent and each form does the same operations in the same order). The batched
/// loops run compiled for AVX2 where the CPU has it (`crate::simd`), the point-by-point
/// functions as built (SSE2 on x86-64): so this also shows the two instruction sets give
/// the same doubles. On the
/// wing-body mesh (its body's compact panels, the wing's elongated ones, the tip cap's
/// triangles) at every collocation point and mirror point, for every 7th body panel and
/// wake element, with the slots in a scrambled order; each form is exercised (the counts
/// are asserted) and every slot is reported once.
#[test]
fn batched_evaluation_is_the_pointwise_one() {
    let cfg = Config { body_diameter_ratio: 0.4, ..Config::default() };
    let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).unwrap().mesh();
    let points: Vec<Vec3> = mesh.panels.iter().flat_map(|p| [p.centroid, mirror(&p.centroid)]).collect();
    // A scrambled order of the slots (a stride coprime with the count).
    let n = points.len();
    let stride = (1..).map(|k| 7 * k + 3).find(|s| gcd(*s, n) == 1).unwrap();
    let targets = Targets::new((0..n).map(|k| (k * stride) % n).map(|k| (k, points[k])));
    let mut forms = [0usize; 3]; // far, pieces, exact
    let panels = mesh.panels.iter().step_by(7).chain(mesh.wake_elements.iter().step_by(7).map(|e| &e.panel));
    for panel in panels {
        // Collected first and compared after: the sinks run inside the batched loops
        // (compiled for AVX2 where the CPU has it), the point-by-point calls outside.
        let (mut both, mut alone) = (Vec::new(), Vec::new());
        panel_influences(panel, &targets, |k, inf| both.push((k, inf)));
        panel_doublets(panel, &targets, |k, d| alone.push((k, d)));
        let mut seen = vec![0u8; n];
        for (k, inf) in both {
            seen[k] += 1;
            let one = panel_influence(panel, &points[k]);
            assert!(inf.source == one.source && inf.doublet == one.doublet, "slot {k}: {inf:?} against {one:?}");
        }
        for (k, d) in alone {
            seen[k] += 1;
            assert_eq!(d, panel_doublet(panel, &points[k]), "doublet alone at slot {k}");
        }
        assert!(seen.iter().all(|&c| c == 2), "every slot once from each");
        for p in &points {
            let far = (p - panel.centroid).norm() > FAR_FIELD_FACTOR * panel.diameter;
            forms[if far {
                0
            } else if pieces_far_field(panel, p).is_some() {
                1
            } else {
                2
            }] += 1;
        }
    }
    println!("batched = pointwise: {forms:?} points (far, pieces, exact)");
    assert!(forms.iter().all(|&c| c > 1000), "every form exercised: {forms:?}");
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

// ---------------------------------------------------------------------------------------
// 5. Far-field switch
// ---------------------------------------------------------------------------------------

/// Test 5: at r = FAR_FIELD_FACTOR × diameter, in 500 random directions, the far-field
/// forms (to the quadrupole) agree with the exact ones to better than 2e-4 of the
/// kernel's scale (A/4πr for the source, A/4πr² for the doublet): that is the jump a
/// solver sees at the switch. The difference must also fall as (D/r)³ (the centroid kills
/// the dipole term, the second moments the quadrupole's; a centrally symmetric panel's
/// third moments vanish too, so its error falls as (D/r)⁴): at 2× the distance it is 8
/// to 16 times smaller, asserted as a ratio in [6, 20] of the direction-maxima. And the
/// quadrupole is what brings the error down: the point forms alone are ≥ 5× worse there.
/// And `panel_influence` switches exactly there.
#[test]
fn far_field_switch_is_continuous() {
    let mut rng = Rng::new(0xfa7_f1e1d);
    let dirs: Vec<Vec3> = (0..500).map(|_| rng.unit_vector()).collect();
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let mut errs = [[0.0f64; 2]; 2];
        let mut point = [0.0f64; 2];
        for (j, factor) in [FAR_FIELD_FACTOR, 2.0 * FAR_FIELD_FACTOR].into_iter().enumerate() {
            let r = factor * panel.diameter;
            for d in &dirs {
                let p = panel.centroid + d * r;
                let (near, far) = (near_field(&panel, &p), far_field(&panel, &p));
                let (s_scale, d_scale) = (panel.area / (4.0 * PI * r), panel.area / (4.0 * PI * r * r));
                errs[j][0] = errs[j][0].max((near.source - far.source).abs() / s_scale);
                errs[j][1] = errs[j][1].max((near.doublet - far.doublet).abs() / d_scale);
                if j == 0 {
                    // The point source and doublet alone (the quadrupole's terms dropped).
                    let rv = p - panel.centroid;
                    let z = rv.dot(&panel.normal);
                    let (ps, pd) = (panel.area / (4.0 * PI * r), panel.area * z / (4.0 * PI * r * r * r));
                    point[0] = point[0].max((near.source - ps).abs() / s_scale);
                    point[1] = point[1].max((near.doublet - pd).abs() / d_scale);
                }
            }
        }
        println!(
            "{name:16}: at {FAR_FIELD_FACTOR} D source {:.2e} doublet {:.2e} (point forms {:.2e} {:.2e}); at 2× distance ratios {:.2} {:.2}",
            errs[0][0],
            errs[0][1],
            point[0],
            point[1],
            errs[0][0] / errs[1][0],
            errs[0][1] / errs[1][1]
        );
        assert!(errs[0][0] < 2e-4, "{name}: source jump {:.3e}", errs[0][0]);
        assert!(errs[0][1] < 2e-4, "{name}: doublet jump {:.3e}", errs[0][1]);
        for k in 0..2 {
            let ratio = errs[0][k] / errs[1][k];
            assert!((6.0..20.0).contains(&ratio), "{name}: far-field error not O((D/r)³): ratio {ratio}");
            assert!(point[k] > 5.0 * errs[0][k], "{name}: the quadrupole gains little: {} vs {}", point[k], errs[0][k]);
        }
        // The switch itself.
        let limit = FAR_FIELD_FACTOR * panel.diameter;
        for d in dirs.iter().take(20) {
            let inside = panel.centroid + d * (limit * (1.0 - 1e-9));
            let outside = panel.centroid + d * (limit * (1.0 + 1e-9));
            assert_eq!(panel_influence(&panel, &inside), near_field(&panel, &inside), "{name}: near side");
            assert_eq!(panel_influence(&panel, &outside), far_field(&panel, &outside), "{name}: far side");
        }
    }
}

/// Elongated panels, the ones the pieces are for: a 5 : 1 strip, a skewed tapered strip
/// along the other edge pair, and a tilted sliver triangle.
fn elongated_panels() -> Vec<(&'static str, [Vec3; 4])> {
    let axis = v(0.3, -1.0, 0.6);
    let sliver = [v(0.0, 0.0, 0.0), v(0.4, 0.0, 0.0), v(0.1, 3.0, 0.0), v(0.1, 3.0, 0.0)];
    vec![
        ("strip 5 : 1", [v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(1.0, 5.0, 0.0), v(0.0, 5.0, 0.0)]),
        ("skewed strip", [v(0.0, 0.0, 0.0), v(4.0, 0.3, 0.0), v(3.6, 1.1, 0.0), v(0.2, 0.8, 0.0)]),
        ("tilted sliver", sliver.map(|c| rotate(&c, &axis, 0.9) + v(1.0, 2.0, -0.5))),
    ]
}

/// Test 5b: the pieces of a panel (halves and thirds, `Panel::pieces`) partition it: at
/// each cut their areas sum to the panel's, their first moments to its centroid's, and
/// their second moments moved to its centroid (parallel axes) to its own, to round-off
/// (1e-13 relative). Their far field (`pieces_far_field`), used beyond PIECE_FACTOR (10)
/// diameters of every piece, agrees with the exact forms to the whole panel's far-field
/// bound scaled by (6/10)³: below 5e-5 of the kernel's scale (A/4πr, A/4πr² with r the
/// distance from the panel's centroid) at 400 random points from 1.5 to 6 diameters
/// (measured 3.9e-7 to 1.3e-5). Every elongated panel uses both cuts somewhere, the five
/// compact ones of `test_panels` never (their pieces reach no nearer than their own far
/// field), and `panel_influence` is the pieces' where they apply.
#[test]
fn pieces_partition_the_panel_and_their_far_field_is_the_panels() {
    let mut rng = Rng::new(0x91ece5);
    for (name, c) in elongated_panels().into_iter().chain(test_panels()) {
        let panel = Panel::new(c);
        let scale = panel.diameter;
        for (cut, pieces) in [("halves", &panel.pieces[..2]), ("thirds", &panel.pieces[2..])] {
            let area: f64 = pieces.iter().map(|q| q.area).sum();
            let first = pieces.iter().fold(Vec3::zeros(), |s, q| s + (q.centroid - panel.centroid) * q.area);
            let mut second = [0.0; 3];
            for q in pieces {
                let d = q.centroid - panel.centroid;
                let (dx, dy) = (d.dot(&panel.l), d.dot(&panel.m));
                second[0] += q.moments[0] + q.area * dx * dx;
                second[1] += q.moments[1] + q.area * dx * dy;
                second[2] += q.moments[2] + q.area * dy * dy;
                assert!(q.diameter > 0.0 && q.diameter <= panel.diameter * (1.0 + 1e-12), "{name} {cut}: diameter");
                assert!(d.dot(&panel.normal).abs() <= 1e-13 * scale, "{name} {cut}: a piece off the panel's plane");
            }
            assert!((area - panel.area).abs() <= 1e-13 * panel.area, "{name} {cut}: area {area} vs {}", panel.area);
            assert!(first.norm() <= 1e-13 * panel.area * scale, "{name} {cut}: centroid off by {:e}", first.norm());
            let m2 = panel.area * scale * scale;
            for k in 0..3 {
                assert!((second[k] - panel.moments[k]).abs() <= 1e-13 * m2, "{name} {cut}: moment {k}");
            }
        }
        let (mut worst, mut used) = ([0.0f64; 2], [0usize; 2]);
        let mut tries = 0;
        while used[0] + used[1] < 400 && tries < 400_000 {
            tries += 1;
            let r = scale * rng.range(1.5, FAR_FIELD_FACTOR);
            let p = panel.centroid + rng.unit_vector() * r;
            let Some(pieces) = pieces_far_field(&panel, &p) else { continue };
            let halves = panel.pieces[..2].iter().all(|q| (p - q.centroid).norm() > PIECE_FACTOR * q.diameter);
            used[usize::from(!halves)] += 1;
            assert_eq!(panel_influence(&panel, &p), pieces, "{name}: panel_influence uses the pieces");
            let exact = near_field(&panel, &p);
            worst[0] = worst[0].max((pieces.source - exact.source).abs() / (panel.area / (4.0 * PI * r)));
            worst[1] = worst[1].max((pieces.doublet - exact.doublet).abs() / (panel.area / (4.0 * PI * r * r)));
        }
        println!(
            "{name:16}: pieces used at {} points (halves {}, thirds {}): source {:.2e} doublet {:.2e}",
            used[0] + used[1],
            used[0],
            used[1],
            worst[0],
            worst[1]
        );
        if elongated_panels().iter().any(|(n, _)| *n == name) {
            assert!(used[0] > 0 && used[1] > 0, "{name}: both cuts in use ({used:?})");
        } else {
            assert_eq!(used, [0, 0], "{name}: a compact panel's pieces are not tried");
        }
        assert!(worst[0] < 5e-5 && worst[1] < 5e-5, "{name}: the pieces' far field off by {worst:?}");
    }
}

// ---------------------------------------------------------------------------------------
// 6. Continuity: no branch jumps
// ---------------------------------------------------------------------------------------

/// Largest change between consecutive samples of (b, c) along a straight segment.
fn sweep(panel: &Panel, a: &Vec3, b: &Vec3, samples: usize) -> (f64, f64) {
    let mut prev = near_field(panel, a);
    let (mut db, mut dc) = (0.0f64, 0.0f64);
    for k in 1..=samples {
        let p = a + (b - a) * (k as f64 / samples as f64);
        let inf = near_field(panel, &p);
        assert!(inf.source.is_finite() && inf.doublet.is_finite(), "non-finite at {p:?}");
        db = db.max((inf.source - prev.source).abs());
        dc = dc.max((inf.doublet - prev.doublet).abs());
        prev = inf;
    }
    (db, dc)
}

/// Test 6: lines at height ±1e-3 L (and, for the source, in the plane) sweeping across
/// the panel: through the centre, along each edge line and its extensions (the edge is
/// crossed lengthwise at height z), through each corner, and across the diagonal the
/// solid angle is split along. Step 2e-5 L. Near an edge at height z the doublet behaves
/// like the half-plane's 1/4 + atan(x/z)/2π, slope ≤ 1/(2πz), so a legitimate step
/// changes c by ≤ 2e-5/(2π·1e-3) ≈ 3.2e-3 (corners: the same order); a ±π branch jump
/// of one triangle's atan2 would be ±½ in c. Asserted: max |Δc| < 1e-2 (measured 3.2e-3).
/// The source's gradient is bounded off the plane (≈ ln(L/z)/2π): max |Δb| < 1e-4
/// (measured 2.5e-5); in the plane it is log-singular at the edges, and steps of 2e-4 L
/// change b by ≲ (h/4π)(2 ln(L/h) + 2) ≈ 3e-4: asserted < 1e-3.
#[test]
fn doublet_has_no_branch_jumps() {
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let frame = Frame::new(&c);
        let size = panel.diameter;
        let k = frame.poly.len();
        let mut lines: Vec<([f64; 2], [f64; 2])> = Vec::new();
        // Through the centroid along l and m.
        let gc = panel.centroid - frame.origin;
        let gc = [gc.dot(&frame.l), gc.dot(&frame.m)];
        lines.push(([gc[0] - 1.5 * size, gc[1]], [gc[0] + 1.5 * size, gc[1]]));
        lines.push(([gc[0], gc[1] - 1.5 * size], [gc[0], gc[1] + 1.5 * size]));
        for i in 0..k {
            let (a, b) = (frame.poly[i], frame.poly[(i + 1) % k]);
            let e = [b[0] - a[0], b[1] - a[1]];
            // Along the edge line, extended a panel size beyond both corners.
            let len = e[0].hypot(e[1]);
            let u = [e[0] / len, e[1] / len];
            lines.push(([a[0] - size * u[0], a[1] - size * u[1]], [b[0] + size * u[0], b[1] + size * u[1]]));
            // Across the corner a, perpendicular-ish to the bisector.
            lines.push(([a[0] - size, a[1] - 0.37 * size], [a[0] + size, a[1] + 0.37 * size]));
        }
        // Across the diagonal 1–3 of the original quad (the split of the solid angle),
        // and along it.
        let cl = |q: &Vec3| {
            let r = q - frame.origin;
            [r.dot(&frame.l), r.dot(&frame.m)]
        };
        let (d0, d2) = (cl(&c[0]), cl(&c[2]));
        let mid = [0.5 * (d0[0] + d2[0]), 0.5 * (d0[1] + d2[1])];
        let dn = [-(d2[1] - d0[1]), d2[0] - d0[0]];
        lines.push(([mid[0] - dn[0], mid[1] - dn[1]], [mid[0] + dn[0], mid[1] + dn[1]]));
        lines.push((
            [d0[0] - 0.5 * (d2[0] - d0[0]), d0[1] - 0.5 * (d2[1] - d0[1])],
            [d2[0] + 0.5 * (d2[0] - d0[0]), d2[1] + 0.5 * (d2[1] - d0[1])],
        ));

        let (mut wb, mut wc, mut wp) = (0.0f64, 0.0f64, 0.0f64);
        for (a, b) in &lines {
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let samples = (len / (2e-5 * size)).ceil() as usize;
            for z in [1e-3 * size, -1e-3 * size] {
                let (db, dc) = sweep(&panel, &frame.to_global(a[0], a[1], z), &frame.to_global(b[0], b[1], z), samples);
                wb = wb.max(db);
                wc = wc.max(dc);
            }
            // In the plane the doublet is 0 off the panel and its principal value 0 on
            // it; only the source is checked for continuity there.
            let (db, _) =
                sweep(&panel, &frame.to_global(a[0], a[1], 0.0), &frame.to_global(b[0], b[1], 0.0), samples / 10);
            wp = wp.max(db);
        }
        println!(
            "{name:16}: {} lines, max |Δb| {wb:.2e}, max |Δc| {wc:.2e} per 2e-5 L step; in the plane max |Δb| {wp:.2e} per 2e-4 L",
            lines.len()
        );
        assert!(wc < 1e-2, "{name}: doublet jumps by {wc:.3e}");
        assert!(wb < 1e-4, "{name}: source jumps by {wb:.3e}");
        assert!(wp < 1e-3, "{name}: in-plane source jumps by {wp:.3e}");
    }
}

/// Vertical sweeps through the panel plane: at points outside the footprint (on edge
/// extensions and elsewhere) c passes continuously through 0; inside it jumps by exactly
/// 1 (from −½ to +½) between z = −0 and +0, and nowhere else. Step 1e-5 L over ±0.5 L.
#[test]
fn doublet_crosses_the_plane_continuously_off_the_panel() {
    for (name, c) in test_panels() {
        let panel = Panel::new(c);
        let frame = Frame::new(&c);
        let size = panel.diameter;
        let (a, b) = (frame.poly[0], frame.poly[1]);
        let e = [b[0] - a[0], b[1] - a[1]];
        let offpoints = [
            [b[0] + 0.3 * e[0], b[1] + 0.3 * e[1]],   // on an edge extension
            [a[0] - 0.01 * e[0], a[1] - 0.01 * e[1]], // just beyond a corner, on the extension
            [a[0] - 0.5 * size, a[1] - 0.5 * size],
        ];
        for q in offpoints {
            assert!(frame.distance(&frame.to_global(q[0], q[1], 0.0)) > 0.0);
            let (_, dc) = sweep(
                &panel,
                &frame.to_global(q[0], q[1], -0.5 * size),
                &frame.to_global(q[0], q[1], 0.5 * size),
                100_000,
            );
            assert!(dc < 5e-3, "{name}: c jumps by {dc:.3e} crossing the plane at {q:?}");
        }
        // The jump at an interior point off the split diagonal, at z = ±1e-9 L: the
        // deficit of each side is O(z·perimeter/(distance to the edges)) ≈ 1e-8.
        let centre = cl_centre(&frame);
        let q = [0.7 * centre[0] + 0.3 * frame.poly[1][0], 0.7 * centre[1] + 0.3 * frame.poly[1][1]];
        let below = near_field(&panel, &frame.to_global(q[0], q[1], -1e-9 * size));
        let above = near_field(&panel, &frame.to_global(q[0], q[1], 1e-9 * size));
        let jump = above.doublet - below.doublet;
        assert!((jump - 1.0).abs() < 1e-7, "{name}: jump {jump}");
    }
}

fn cl_centre(frame: &Frame) -> [f64; 2] {
    let n = frame.poly.len() as f64;
    let s = frame.poly.iter().fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

/// Round-off close to the panel plane, measured against the closed form with exact local
/// coordinates (unit square about the origin). The kernel splits the quad along the
/// diagonal 1–3 into two triangles; above that diagonal (and above the edges) each
/// triangle's van Oosterom denominator r₁r₂r₃ + (R₁·R₂)r₃ + … is an O(z) sum of O(1)
/// terms, so the doublet carries an absolute round-off of order 1e-17·L/z even though
/// the true c is smooth across the diagonal (≈ ½). This pins that behaviour down: the
/// error must stay below 1e-15·L/z + 1e-14 for 1e-11 ≤ z/L ≤ 1 (and below 1e-10 for
/// z ≥ 1e-4 L, where the Gauss-identity checks above put their ±εn points).
#[test]
fn round_off_near_the_plane() {
    let panel = Panel::new(unit_square());
    let mut report = Vec::new();
    for k in 0..=11 {
        let z = 10f64.powi(-k);
        let mut worst = [0.0f64; 3];
        for (j, (x, y)) in [(0.2, 0.2), (-0.3, -0.3), (0.5, 0.1), (0.13, 0.31)].iter().enumerate() {
            let p = v(*x, *y, z);
            let (_, ce) = rectangle_closed_form(-0.5, 0.5, -0.5, 0.5, &p);
            let e = (near_field(&panel, &p).doublet - ce).abs();
            let slot = [0, 0, 1, 2][j]; // diagonal, diagonal, edge, generic interior
            worst[slot] = worst[slot].max(e);
            assert!(e < 1e-15 / z + 1e-14, "z = {z:e}, ({x}, {y}): |Δc| = {e:.3e}");
            if z >= 1e-4 {
                assert!(e < 1e-10, "z = {z:e}, ({x}, {y}): |Δc| = {e:.3e}");
            }
        }
        report.push(format!("z=1e-{k}: diag {:.1e} edge {:.1e} interior {:.1e}", worst[0], worst[1], worst[2]));
    }
    println!("{}", report.join("\n"));
}
