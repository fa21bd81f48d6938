//! Tangential gradient of a panel potential on the surface (∇_s φ).
//!
//! On the structured panel grid each panel has two grid lines through it
//! ([`crate::geometry::Stencil`]). Along each line the derivative dφ/ds at the panel is
//! dφ/dξ ÷ ds/dξ, each the derivative of the quadratic through three centroids in the
//! grid index ξ (central where the line continues on both sides, one-sided at a trailing
//! edge or a tip), with s the arc length along the panels (docs/method.md §3.6).
//! The two directional derivatives d₁, d₂ along the unit tangents t₁, t₂ (not
//! orthogonal in general) give the gradient in the tangent plane through the dual basis,
//! g = d₁ e₁ + d₂ e₂ with eᵢ·tⱼ = δᵢⱼ: Katz & Plotkin §12's non-orthogonal correction.
//!
//! The result is a sparse linear operator: ∇_s φ_i = Σ_k w_ik φ_k with vector weights,
//! built once per mesh; the pressure operator O of Eq. 25 is its projection on the local
//! steady velocity. Mirror-image neighbours carry the potential of their panel (the flow
//! of a half model is symmetric).

use crate::geometry::{mirror, GridLine, Mesh, Neighbour, Vec3};

/// The surface-gradient operator of a mesh.
#[derive(Debug, Clone)]
pub struct SurfaceGradient {
    rows: Vec<Vec<(usize, Vec3)>>,
}

/// Weights of the derivative at s = 0 of the quadratic (or, for two nodes, the line)
/// through the nodes `s`.
fn derivative_weights(s: &[f64]) -> Vec<f64> {
    match s.len() {
        2 => {
            let w = 1.0 / (s[1] - s[0]);
            vec![-w, w]
        }
        3 => (0..3)
            .map(|j| {
                let (a, b) = match j {
                    0 => (s[1], s[2]),
                    1 => (s[0], s[2]),
                    _ => (s[0], s[1]),
                };
                (-a - b) / ((s[j] - a) * (s[j] - b))
            })
            .collect(),
        _ => unreachable!("a grid-line stencil has two or three nodes"),
    }
}

impl SurfaceGradient {
    /// Builds the operator from the mesh's stencils.
    pub fn new(mesh: &Mesh) -> Self {
        let pos = |n: &Neighbour| {
            let c = mesh.panels[n.panel].centroid;
            if n.mirrored {
                mirror(&c)
            } else {
                c
            }
        };
        let corners = |n: &Neighbour| {
            let c = mesh.panels[n.panel].corners;
            if n.mirrored {
                c.map(|p| mirror(&p))
            } else {
                c
            }
        };
        let step = |a: &Neighbour, b: &Neighbour| surface_step(&pos(a), &corners(a), &pos(b), &corners(b));
        let mut rows = Vec::with_capacity(mesh.panels.len());
        for (i, panel) in mesh.panels.iter().enumerate() {
            let me = Neighbour::direct(i);
            let normal = panel.normal;
            let mut lines: Vec<(Vec3, Vec<(usize, f64)>)> = Vec::new();
            for line in &mesh.stencils[i].lines {
                if let Some(l) = line_derivative(line, me, &pos, &step, &normal) {
                    lines.push(l);
                }
            }
            let mut row: Vec<(usize, Vec3)> = Vec::new();
            let mut add = |k: usize, w: Vec3| {
                if let Some(e) = row.iter_mut().find(|e| e.0 == k) {
                    e.1 += w;
                } else {
                    row.push((k, w));
                }
            };
            match lines.len() {
                2 => {
                    let (t1, t2) = (lines[0].0, lines[1].0);
                    let c = t1.dot(&t2);
                    let det = 1.0 - c * c;
                    let e1 = (t1 - t2 * c) / det;
                    let e2 = (t2 - t1 * c) / det;
                    for &(k, w) in &lines[0].1 {
                        add(k, e1 * w);
                    }
                    for &(k, w) in &lines[1].1 {
                        add(k, e2 * w);
                    }
                }
                1 => {
                    for &(k, w) in &lines[0].1 {
                        add(k, lines[0].0 * w);
                    }
                }
                _ => {}
            }
            rows.push(row);
        }
        SurfaceGradient { rows }
    }

    /// ∇_s φ at every panel.
    pub fn apply(&self, phi: &[f64]) -> Vec<Vec3> {
        self.rows.iter().map(|row| row.iter().fold(Vec3::zeros(), |g, &(k, w)| g + w * phi[k])).collect()
    }

    /// The weights of panel i: ∇_s φ_i = Σ w φ_k.
    pub fn row(&self, i: usize) -> &[(usize, Vec3)] {
        &self.rows[i]
    }
}

/// The unit tangent of one grid line at the panel and the derivative weights along it.
fn line_derivative(
    line: &GridLine,
    me: Neighbour,
    pos: &dyn Fn(&Neighbour) -> Vec3,
    step: &dyn Fn(&Neighbour, &Neighbour) -> f64,
    normal: &Vec3,
) -> Option<(Vec3, Vec<(usize, f64)>)> {
    let nodes: Vec<Neighbour> = if !line.before.is_empty() && !line.after.is_empty() {
        vec![line.before[0], me, line.after[0]]
    } else if line.after.len() >= 2 {
        vec![me, line.after[0], line.after[1]]
    } else if line.before.len() >= 2 {
        vec![line.before[1], line.before[0], me]
    } else if let Some(n) = line.after.first().or(line.before.first()) {
        if line.after.is_empty() {
            vec![*n, me]
        } else {
            vec![me, *n]
        }
    } else {
        return None;
    };
    let at = nodes.iter().position(|n| *n == me).expect("the panel is a node of its stencil");
    // Arc length along the surface between consecutive centroids, zero at the panel.
    let pts: Vec<Vec3> = nodes.iter().map(pos).collect();
    let mut s = vec![0.0; nodes.len()];
    for q in 1..nodes.len() {
        s[q] = s[q - 1] + step(&nodes[q - 1], &nodes[q]);
    }
    let s0 = s[at];
    s.iter_mut().for_each(|v| *v -= s0);
    let chord = pts[nodes.len() - 1] - pts[0];
    let t = chord - normal * chord.dot(normal);
    let t = t / t.norm();
    // Differentiate in the grid index ξ, then divide by ds/dξ (docs/method.md §3.6):
    // the meshes are smooth maps of a uniform index grid (full-cosine chordwise,
    // tip-cosine spanwise), under which φ is smooth, while in arc length it is not:
    // near the leading edge of a thin section φ ∝ √s over the first panels (as √x on a
    // flat plate) and near the tip ∝ √(s − y). A quadratic in s through three centroids
    // there overestimated the nose load (pitching moment +12 % at t/c 0.04 on 16 panels).
    let xi: Vec<f64> = (0..nodes.len()).map(|q| q as f64 - at as f64).collect();
    let w_xi = derivative_weights(&xi);
    let ds_dxi: f64 = w_xi.iter().zip(&s).map(|(w, s)| w * s).sum();
    let w = w_xi.iter().map(|w| w / ds_dxi);
    Some((t, nodes.iter().zip(w).map(|(n, w)| (n.panel, w)).collect()))
}

/// Distance between the centroids of two neighbouring panels measured along the surface:
/// when they share an edge (two common corners), the shortest path over that edge's line
/// (the two panels unfolded into one plane: √((u_a − u_b)² + (h_a + h_b)²) with u the
/// centroids' positions along the edge and h their distances from it); the straight
/// distance otherwise. Why over the edge: across the nose of a thin section the two
/// leading-edge panels meet at 60° on 16 panels (t/c 0.04), and the chord between their
/// centroids is half the path along them; it doubles dφ/ds there (C_Lα +19 %). Why the
/// shortest path, not the one through the edge's midpoint: on a tapered wing the
/// chordwise panels are trapezoids whose centroids lie inboard of their shared edge's
/// midpoint, and on a coarse spanwise mesh the path through it is 40 % longer than the
/// panels' distance (C_Lα −6 % at λ = 0.5). Where the centroids face each other across
/// the edge's midpoint (a rectangular wing) the two agree.
fn surface_step(ca: &Vec3, a: &[Vec3; 4], cb: &Vec3, b: &[Vec3; 4]) -> f64 {
    let size = (a[2] - a[0]).norm().max((b[2] - b[0]).norm());
    let tol = 1e-9 * size;
    let mut common: Vec<Vec3> = Vec::new();
    for p in a {
        if b.iter().any(|q| (p - q).norm() <= tol) && !common.iter().any(|c| (c - p).norm() <= tol) {
            common.push(*p);
        }
    }
    if common.len() == 2 {
        let e = (common[1] - common[0]).normalize();
        let along = |c: &Vec3| {
            let r = c - common[0];
            let u = r.dot(&e);
            (u, (r - e * u).norm())
        };
        let ((ua, ha), (ub, hb)) = (along(ca), along(cb));
        ((ua - ub).powi(2) + (ha + hb).powi(2)).sqrt()
    } else {
        (ca - cb).norm()
    }
}
