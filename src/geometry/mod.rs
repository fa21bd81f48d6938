//! Surface meshes: flat quadrilateral panels, the wing and body meshers, and the wake.
//!
//! Conventions (docs/method.md §2): x downstream, y spanwise from the symmetry plane y = 0,
//! z up. Each panel's corners follow the right-hand rule about its normal, and the
//! normal points into the fluid. A triangle is a quadrilateral with two equal corners.
//! The collocation point is the area centroid of the flat panel.

pub mod body;
pub mod fuselage;
pub mod naca;
pub(crate) mod planform;
pub mod wake;
pub mod wing;

use nalgebra::Vector3;

/// Root chord in the mesh's length unit: the unit convention of the whole crate (the root
/// semichord b = 1, so c = 2b = 2; docs/method.md §2).
pub const CHORD: f64 = 2.0;

/// A 3-D point or vector.
pub type Vec3 = Vector3<f64>;

/// Mirror image in the symmetry plane y = 0.
pub fn mirror(p: &Vec3) -> Vec3 {
    Vec3::new(p.x, -p.y, p.z)
}

/// A flat quadrilateral panel with its local frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Corners, counter-clockwise seen from the fluid side (right-hand rule about `normal`).
    pub corners: [Vec3; 4],
    /// Area centroid of the flat panel: the collocation point.
    pub centroid: Vec3,
    /// Unit normal, into the fluid.
    pub normal: Vec3,
    /// First in-plane unit vector of the local frame (along corner 1 → corner 2, projected).
    pub l: Vec3,
    /// Second in-plane unit vector, m = n × l.
    pub m: Vec3,
    /// Area.
    pub area: f64,
    /// Largest distance between two corners: the panel's size for the far-field switch.
    pub diameter: f64,
    /// Corners projected on the panel plane, in the local frame (l, m) about the centroid.
    pub local: [[f64; 2]; 4],
    /// Second moments of the (projected) area about the centroid in the local frame,
    /// [∫x² dS, ∫xy dS, ∫y² dS]: the quadrupole of the far-field forms.
    pub moments: [f64; 3],
    /// Edge k (corner k → k + 1 of `local`) as [its unit direction's x, y, its length];
    /// [0, 0, 0] for the repeated corner of a triangle (a length ≤ 1e-12 `diameter`).
    /// The exact source coefficient's edge terms need them at every point (four square
    /// roots and divisions an evaluation, saved).
    pub edges: [[f64; 3]; 4],
    /// The panel cut across its longer direction into two pieces ([`Panel::pieces`]
    /// `[..2]`) and into three (`[2..]`), each piece's multipole data: what the far-field
    /// forms of an elongated panel use nearer than its own diameter allows.
    pub pieces: [Piece; 5],
}

/// A piece of a panel for the far-field forms: its area, area centroid, diameter and
/// second moments about its centroid in the panel's frame (l, m), as for a whole panel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Piece {
    /// Area centroid (3-D, in the panel's plane).
    pub centroid: Vec3,
    /// Area.
    pub area: f64,
    /// Largest distance between two of its corners.
    pub diameter: f64,
    /// [∫x² dS, ∫xy dS, ∫y² dS] about `centroid`, x along l and y along m.
    pub moments: [f64; 3],
}

/// The area, centroid and second moments about the centroid of the polygon `q` (2-D,
/// counter-clockwise; a repeated corner adds nothing) by Green's theorem. (The sums are
/// scaled once at the end: a mesh builds five pieces a panel, and divisions are slow in
/// WebAssembly.)
fn polygon_moments(q: &[[f64; 2]]) -> (f64, [f64; 2], [f64; 3]) {
    let n = q.len();
    let (mut a2, mut cx6, mut cy6) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let ([x0, y0], [x1, y1]) = (q[k], q[(k + 1) % n]);
        let c = x0 * y1 - x1 * y0;
        a2 += c;
        cx6 += c * (x0 + x1);
        cy6 += c * (y0 + y1);
    }
    let a = 0.5 * a2;
    let inv = 1.0 / (3.0 * a2); // ∫x dS = Σ c (x0 + x1)/6, over A = a2/2
    let centre = [cx6 * inv, cy6 * inv];
    let (mut ixx, mut ixy, mut iyy) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let (x0, y0) = (q[k][0] - centre[0], q[k][1] - centre[1]);
        let (x1, y1) = (q[(k + 1) % n][0] - centre[0], q[(k + 1) % n][1] - centre[1]);
        let c = x0 * y1 - x1 * y0;
        ixx += c * (x0 * x0 + x0 * x1 + x1 * x1);
        ixy += c * (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0);
        iyy += c * (y0 * y0 + y0 * y1 + y1 * y1);
    }
    (a, centre, [ixx * (1.0 / 12.0), ixy * (1.0 / 24.0), iyy * (1.0 / 12.0)])
}

/// The pieces of the flat quadrilateral `local` (2-D corners about the centroid, as
/// [`Panel::local`]) cut into `n` strips across its longer pair of opposite edges, at
/// equal fractions of both: each piece a quadrilateral (or triangle) of the panel, the
/// pieces its partition.
fn cut(q: [[f64; 2]; 4], edges: &[[f64; 3]; 4], n: usize) -> impl Iterator<Item = [[f64; 2]; 4]> {
    let lerp = |a: [f64; 2], b: [f64; 2], t: f64| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    // Along edges 0 (q0 → q1) and 2 (q3 → q2) when they are the longer pair, else along
    // edges 1 (q1 → q2) and 3 (q0 → q3); each piece counter-clockwise like the panel.
    let along_0 = edges[0][2] + edges[2][2] >= edges[1][2] + edges[3][2];
    (0..n).map(move |j| {
        let (t0, t1) = (j as f64 / n as f64, (j + 1) as f64 / n as f64);
        if along_0 {
            [lerp(q[0], q[1], t0), lerp(q[0], q[1], t1), lerp(q[3], q[2], t1), lerp(q[3], q[2], t0)]
        } else {
            [lerp(q[0], q[3], t0), lerp(q[1], q[2], t0), lerp(q[1], q[2], t1), lerp(q[0], q[3], t1)]
        }
    })
}

impl Panel {
    /// Builds a panel from four corners (two may coincide). The normal comes from the
    /// diagonals, n ∝ (c₃ − c₁) × (c₄ − c₂), which is exact for planar quadrilaterals and
    /// for triangles given with a repeated corner.
    pub fn new(corners: [Vec3; 4]) -> Self {
        let d1 = corners[2] - corners[0];
        let d2 = corners[3] - corners[1];
        let cross = d1.cross(&d2);
        let area = 0.5 * cross.norm();
        let normal = cross / cross.norm();
        // Mean plane through the corner average; project the corners on it.
        let mean = (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0;
        let proj: Vec<Vec3> = corners.iter().map(|c| c - normal * (c - mean).dot(&normal)).collect();
        // Local frame: l along the first non-degenerate edge.
        let mut edge = proj[1] - proj[0];
        if edge.norm() < 1e-12 * d1.norm().max(d2.norm()) {
            edge = proj[2] - proj[1];
        }
        let l = (edge - normal * edge.dot(&normal)).normalize();
        let m = normal.cross(&l);
        // Area centroid from the two triangles (0,1,2) and (0,2,3).
        let tri = |a: &Vec3, b: &Vec3, c: &Vec3| -> (f64, Vec3) {
            (0.5 * (b - a).cross(&(c - a)).dot(&normal), (a + b + c) / 3.0)
        };
        let (a1, g1) = tri(&proj[0], &proj[1], &proj[2]);
        let (a2, g2) = tri(&proj[0], &proj[2], &proj[3]);
        let centroid = (g1 * a1 + g2 * a2) / (a1 + a2);
        let mut local = [[0.0; 2]; 4];
        for (k, p) in proj.iter().enumerate() {
            let r = p - centroid;
            local[k] = [r.dot(&l), r.dot(&m)];
        }
        let mut diameter: f64 = 0.0;
        for i in 0..4 {
            for j in i + 1..4 {
                diameter = diameter.max((corners[i] - corners[j]).norm());
            }
        }
        // Green's theorem over the polygon (the repeated corner of a triangle adds 0).
        let mut moments = [0.0; 3];
        for k in 0..4 {
            let ([x0, y0], [x1, y1]) = (local[k], local[(k + 1) % 4]);
            let c = x0 * y1 - x1 * y0;
            moments[0] += c * (x0 * x0 + x0 * x1 + x1 * x1) / 12.0;
            moments[1] += c * (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) / 24.0;
            moments[2] += c * (y0 * y0 + y0 * y1 + y1 * y1) / 12.0;
        }
        let mut edges = [[0.0; 3]; 4];
        for (k, e) in edges.iter_mut().enumerate() {
            let ([x0, y0], [x1, y1]) = (local[k], local[(k + 1) % 4]);
            let d = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
            if d > 1e-12 * diameter {
                *e = [(x1 - x0) / d, (y1 - y0) / d, d];
            }
        }
        let mut pieces = [Piece::default(); 5];
        for (piece, q) in pieces.iter_mut().zip(cut(local, &edges, 2).chain(cut(local, &edges, 3))) {
            let (a, [cx, cy], moments) = polygon_moments(&q);
            let mut d2: f64 = 0.0;
            for i in 0..4 {
                for j in i + 1..4 {
                    d2 = d2.max((q[i][0] - q[j][0]).powi(2) + (q[i][1] - q[j][1]).powi(2));
                }
            }
            *piece = Piece { centroid: centroid + l * cx + m * cy, area: a, diameter: d2.sqrt(), moments };
        }
        Panel { corners, centroid, normal, l, m, area, diameter, local, moments, edges, pieces }
    }

    /// The same panel reflected in y = 0, corners reordered so that the normal is the
    /// mirror of this one's (reflection reverses orientation).
    pub fn mirrored(&self) -> Self {
        let c = &self.corners;
        Panel::new([mirror(&c[0]), mirror(&c[3]), mirror(&c[2]), mirror(&c[1])])
    }
}

/// A neighbour in a gradient stencil: a panel index, possibly its mirror image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Neighbour {
    /// Index of the body panel.
    pub panel: usize,
    /// The neighbour is the mirror image (y → −y) of that panel; in the symmetric flow
    /// of a half model it carries the same potential.
    pub mirrored: bool,
}

impl Neighbour {
    /// The panel itself, not mirrored.
    pub fn direct(panel: usize) -> Self {
        Neighbour { panel, mirrored: false }
    }
}

/// One grid line through a panel: up to two neighbours on each side, nearest first.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct GridLine {
    /// Neighbours before the panel along the line.
    pub before: Vec<Neighbour>,
    /// Neighbours after the panel along the line.
    pub after: Vec<Neighbour>,
}

/// The two grid lines through a panel (the structured-grid directions), used by the
/// surface gradient.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Stencil {
    /// The two grid directions.
    pub lines: [GridLine; 2],
}

/// Which part of the configuration a body panel belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// Upper or lower wing surface.
    Wing,
    /// The flat cap closing the wing tip.
    TipCap,
    /// A body (fuselage, sphere, ellipsoid).
    Body,
}

/// The Kutta condition's panels of one wake strip (docs/method.md §3.2): the first wake row
/// of the strip holds φ_upper − φ_lower of these two trailing-edge panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrailingEdge {
    /// The upper-surface trailing-edge panel.
    pub upper: usize,
    /// The lower-surface trailing-edge panel.
    pub lower: usize,
}

/// A complete surface mesh: body panels with their stencils, and the wake.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Body panels (unknown potentials φ).
    pub panels: Vec<Panel>,
    /// What each body panel belongs to.
    pub components: Vec<Component>,
    /// The gradient stencil of each body panel.
    pub stencils: Vec<Stencil>,
    /// Wake panels, row-major: index = row · strips + strip, row 0 at the trailing edge
    /// (one per wake unknown; for display and geometry checks).
    pub wake: Vec<Panel>,
    /// The constant-strength elements whose influence makes up the wake columns of D.
    pub wake_elements: Vec<wake::WakeElement>,
    /// The steady wake's tail ([`wake::tail_elements`]): weights name the strip.
    pub wake_tail: Vec<wake::WakeElement>,
    /// Trailing-edge panels of each wake strip (empty for a non-lifting body).
    pub trailing_edges: Vec<TrailingEdge>,
    /// Wake rows (0 without a wake).
    pub wake_rows: usize,
    /// The plane y = 0 is a plane of symmetry: every influence adds the mirror image.
    pub symmetric: bool,
    /// Reference area for force coefficients (planform area of the half wing; for a
    /// closed body, its frontal area).
    pub reference_area: f64,
    /// Reference chord (the root chord of a wing).
    pub chord: f64,
    /// Spanwise strip edges y_j (for a wing), root to tip.
    pub strip_edges: Vec<f64>,
    /// Mean chord of each spanwise strip (its planform area over its width; the chord
    /// for a rectangular wing): the reference of the strip's section coefficients.
    pub strip_chords: Vec<f64>,
    /// Body panels of each spanwise strip's wing section, around the section from the
    /// lower trailing edge (empty for a body).
    pub sections: Vec<Vec<usize>>,
}

impl Mesh {
    /// A closed non-lifting body: its panels and stencils, no wake; `half` uses the
    /// symmetry plane; force coefficients refer to `reference_area` and `length`.
    pub fn closed_body(
        panels: Vec<Panel>,
        stencils: Vec<Stencil>,
        half: bool,
        reference_area: f64,
        length: f64,
    ) -> Self {
        Mesh {
            components: vec![Component::Body; panels.len()],
            panels,
            stencils,
            wake: Vec::new(),
            wake_elements: Vec::new(),
            wake_tail: Vec::new(),
            trailing_edges: Vec::new(),
            wake_rows: 0,
            symmetric: half,
            reference_area,
            chord: length,
            strip_edges: Vec::new(),
            strip_chords: Vec::new(),
            sections: Vec::new(),
        }
    }

    /// Number of body panels n_B.
    pub fn body_panels(&self) -> usize {
        self.panels.len()
    }

    /// Number of wake panels n_W.
    pub fn wake_panels(&self) -> usize {
        self.wake.len()
    }

    /// Number of wake strips n_s.
    pub fn strips(&self) -> usize {
        self.trailing_edges.len()
    }

    /// Σ s_k n_k over the closed surface (with the mirror image for a half model): zero
    /// for a closed surface (docs/method.md §5.1).
    pub fn closure(&self) -> Vec3 {
        let mut sum = Vec3::zeros();
        for p in &self.panels {
            sum += p.normal * p.area;
            if self.symmetric {
                sum += mirror(&p.normal) * p.area;
            }
        }
        sum
    }

    /// Total wetted area of the body panels (one side of the symmetry plane).
    pub fn wetted_area(&self) -> f64 {
        self.panels.iter().map(|p| p.area).sum()
    }
}

#[cfg(test)]
mod tests;
