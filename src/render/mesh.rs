//! The panel mesh as a [`Figure`], and as Wavefront OBJ.
//!
//! One view for the page and the CLI: an axonometric projection from upstream, above and
//! the tip side (so that the tip cap shows), the span running to the right and the chord
//! receding upwards. Panels are filled in the component's colour, shaded by their
//! normal, and painted far ones first (painter's order: exact for the convex pieces here,
//! good enough at their junctions); a legend of the components and an axis triad go with
//! them.
//!
//! The figure takes the flat arrays of the page's `meshPanels` (corner c of panel p,
//! coordinate k at `12p + 3c + k`; component codes 0 wing, 1 tip cap, 2 body, see
//! [`super::plot::COMPONENTS`]); [`mesh_arrays`] makes them from a [`Mesh`]. A
//! trailing-edge flap ([`MeshFlap`]) is filled in a colour of its own on the panels it
//! covers.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use super::figure::{Anchor, Figure, Fill, Primitive, Stroke, Text};
use super::plot::{panel_colour, shaded, COMPONENTS, FLAP, INK, MASS};
use crate::config::{Config, Flap, FlapHinge};
use crate::geometry::{Component, Mesh, Vec3};

type V = [f64; 3];

fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(v: V) -> V {
    let l = dot(v, v).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}

/// `v` without its component along the unit vector `d`.
fn reject(v: V, d: V) -> V {
    let k = dot(v, d);
    [v[0] - k * d[0], v[1] - k * d[1], v[2] - k * d[2]]
}

/// The one view of the mesh.
pub(crate) struct View {
    /// From the mesh towards the viewer.
    pub eye: V,
    /// Screen right and up, in mesh coordinates.
    right: V,
    up: V,
    /// Towards the light.
    light: V,
}

impl View {
    pub(crate) fn new() -> Self {
        let eye = unit([-1.0, 0.7, 1.0]);
        // Screen up is ẑ's projection, screen right ŷ's.
        let up = unit(reject([0.0, 0.0, 1.0], eye));
        let right = unit(reject(reject([0.0, 1.0, 0.0], eye), up));
        View { eye, right, up, light: unit([-0.3, -0.5, 1.0]) }
    }

    /// Screen coordinates (right, up) of a point, in mesh units.
    pub(crate) fn project(&self, p: V) -> (f64, f64) {
        (dot(p, self.right), dot(p, self.up))
    }

    /// The lighting of the quadrilateral a b c d: 0.5 edge-on to the light … 1 facing it
    /// (either side), from the normal of its diagonals.
    pub(crate) fn shade(&self, a: V, b: V, c: V, d: V) -> f64 {
        let (d1, d2) = ([c[0] - a[0], c[1] - a[1], c[2] - a[2]], [d[0] - b[0], d[1] - b[1], d[2] - b[2]]);
        let n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
        let l = dot(n, n).sqrt();
        if l > 0.0 {
            0.5 + 0.5 * (dot(n, self.light) / l).abs()
        } else {
            0.75
        }
    }
}

/// The component code of the page's `meshPanels` (an index into
/// [`super::plot::COMPONENTS`]).
pub fn component_code(c: Component) -> u8 {
    match c {
        Component::Wing => 0,
        Component::TipCap => 1,
        Component::Body => 2,
    }
}

/// The body panels of `mesh` (the half model, as the analysis sees it) as the flat
/// arrays [`mesh_figure`] takes: 12 corner coordinates and one component code a panel.
pub fn mesh_arrays(mesh: &Mesh) -> (Vec<f64>, Vec<u8>) {
    let corners = mesh.panels.iter().flat_map(|p| p.corners.iter().flat_map(|c| [c.x, c.y, c.z])).collect();
    (corners, mesh.components.iter().map(|c| component_code(*c)).collect())
}

/// A trailing-edge flap as the mesh view draws it (docs/method.md §2.3): the part of the
/// wing aft of its hinge line between the spans of the line's ends.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshFlap {
    /// The hinge line's ends (inboard, outboard) in mesh coordinates, z = 0.
    pub hinge: [[f64; 3]; 2],
    /// Locked to the wing: part of it, on the plain wing's mesh (whose panels the hinge
    /// line and the ends then cross).
    pub locked: bool,
}

/// A concentrated mass as the mesh view marks it (docs/method.md §3.1): its c.g. in mesh
/// coordinates (z = 0), at its station along the elastic axis and its offset along ê_n,
/// and its mass (in m·b; the marks' sizes go with it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshMass {
    /// Its c.g.
    pub at: [f64; 3],
    /// Its mass.
    pub mass: f64,
}

/// What the mesh view marks over the panels: the flap and the point masses.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshMarks {
    /// The flap, if any.
    #[serde(default)]
    pub flap: Option<MeshFlap>,
    /// The point masses.
    #[serde(default)]
    pub masses: Vec<MeshMass>,
}

impl MeshMarks {
    /// The marks of a configuration whose fields lie in their ranges.
    pub fn of_config(cfg: &Config) -> Self {
        let beam = crate::model::beam_of(cfg);
        let (sn, cs) = beam.sweep.sin_cos();
        // The axis through (x_ea, y_root) at the root (chord 2, b = 1): a mass at s along
        // it, x_p along ê_n = (cos Λ, −sin Λ) from the local axis, d(s) aft of the straight
        // one, as the beam's arms are measured.
        let x_ea = 1.0 + cfg.a;
        let masses = beam
            .masses
            .iter()
            .map(|m| {
                let n = m.offset + beam.axis_shift(m.station);
                MeshMass {
                    at: [x_ea + m.station * sn + n * cs, beam.root + m.station * cs - n * sn, 0.0],
                    mass: m.mass,
                }
            })
            .collect();
        MeshMarks { flap: MeshFlap::of_config(cfg), masses }
    }
}

impl MeshFlap {
    /// The flap of a configuration whose fields lie in their ranges, or `None` without
    /// one (c_f = 0). Its hinge line is the beam's ([`crate::structure::beam::BeamFlap`],
    /// which the coupling's points on the flap are tested against), a locked flap's
    /// where the free one's would be.
    pub fn of_config(cfg: &Config) -> Option<Self> {
        if cfg.flap.chord_fraction <= 0.0 {
            return None;
        }
        let free = Config { flap: Flap { hinge: FlapHinge::Spring, ..cfg.flap }, ..cfg.clone() };
        let placed = crate::model::beam_of(&free).flap?;
        Some(MeshFlap { hinge: placed.hinge, locked: cfg.flap.hinge == FlapHinge::Locked })
    }

    /// The part of the planar polygon `quad` on the flap, or `None` where it has none:
    /// the polygon clipped (Sutherland–Hodgman) to the half-planes in (x, y) that bound
    /// the flap, each widened by the slack of
    /// [`crate::structure::beam::BeamFlap::contains`] so that a corner on a boundary
    /// stays where it is. On a free flap's mesh, whose lines run along the hinge and the
    /// ends, a panel is wholly on the flap or not at all; a locked flap's hinge line and
    /// ends cut the panels they cross.
    pub fn part(&self, quad: &[V; 4]) -> Option<Vec<V>> {
        let [h0, h1] = self.hinge;
        let span = h1[1] - h0[1];
        if !(span > 0.0 && self.hinge.iter().flatten().all(|v| v.is_finite())) {
            return None;
        }
        let slack = 1e-9 * (1.0 + h1[1].abs());
        // Each boundary as a function ≥ 0 inside, linear in (x, y).
        let inboard = |p: &V| p[1] - h0[1] + slack;
        let outboard = |p: &V| h1[1] - p[1] + slack;
        let aft = |p: &V| p[0] - (h0[0] + (p[1] - h0[1]) / span * (h1[0] - h0[0])) + slack;
        let mut poly = quad.to_vec();
        for side in [&inboard as &dyn Fn(&V) -> f64, &outboard, &aft] {
            poly = clip(&poly, side);
            if poly.len() < 3 {
                return None;
            }
        }
        // What the slack leaves of a panel beside a boundary (a sliver of its width) is
        // no part.
        (area(&poly) > 1e-6 * area(quad).max(f64::MIN_POSITIVE)).then_some(poly)
    }
}

/// The polygon `poly` cut to where `inside` ≥ 0 (one step of Sutherland–Hodgman).
fn clip(poly: &[V], inside: &dyn Fn(&V) -> f64) -> Vec<V> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    for (k, a) in poly.iter().enumerate() {
        let b = &poly[(k + 1) % poly.len()];
        let (fa, fb) = (inside(a), inside(b));
        if fa >= 0.0 {
            out.push(*a);
        }
        if (fa >= 0.0) != (fb >= 0.0) {
            let t = fa / (fa - fb);
            out.push(std::array::from_fn(|i| a[i] + t * (b[i] - a[i])));
        }
    }
    out
}

/// The area of a planar polygon: half the length of Σ p_k × p_{k+1}.
fn area(poly: &[V]) -> f64 {
    let mut n = [0.0; 3];
    for (k, a) in poly.iter().enumerate() {
        let b = poly[(k + 1) % poly.len()];
        n = [n[0] + a[1] * b[2] - a[2] * b[1], n[1] + a[2] * b[0] - a[0] * b[2], n[2] + a[0] * b[1] - a[1] * b[0]];
    }
    0.5 * dot(n, n).sqrt()
}

/// The panels to draw: those with a component and four finite corners.
fn panels<'a>(corners: &'a [f64], components: &'a [u8]) -> impl Iterator<Item = ([V; 4], u8)> + 'a {
    corners
        .chunks_exact(12)
        .zip(components)
        .filter(|(c, _)| c.iter().all(|v| v.is_finite()))
        .map(|(c, k)| (std::array::from_fn(|m| [c[3 * m], c[3 * m + 1], c[3 * m + 2]]), *k))
}

/// Projected bounding box `[xlo, ylo, xhi, yhi]` of the panels, or `None` without any.
fn extent(view: &View, corners: &[f64], components: &[u8]) -> Option<[f64; 4]> {
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for (quad, _) in panels(corners, components) {
        for p in quad {
            let (x, y) = view.project(p);
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
    }
    b[0].is_finite().then_some(b)
}

const PAD: f64 = 16.0;
const ROW: f64 = 22.0;

/// Height of the legend (and title) rows above the mesh.
fn header(title: &str) -> f64 {
    if title.is_empty() {
        ROW
    } else {
        2.0 * ROW
    }
}

/// The height at which the mesh fills a sheet `width` pixels wide (for a picture of its
/// own, such as the CLI's SVG).
pub fn fitted_height(corners: &[f64], components: &[u8], width: f64, title: &str) -> f64 {
    let Some([xlo, ylo, xhi, yhi]) = extent(&View::new(), corners, components) else {
        return header(title) + 2.0 * PAD;
    };
    let scale = (width - 2.0 * PAD) / (xhi - xlo).max(1e-9);
    (header(title) + 2.0 * PAD + scale * (yhi - ylo)).ceil()
}

const AXES: [(V, &str); 3] = [([1.0, 0.0, 0.0], "x"), ([0.0, 1.0, 0.0], "y"), ([0.0, 0.0, 1.0], "z")];

/// The triad's extent about its origin: `[x0, y0, x1, y1]`, labels included.
fn triad_box(view: &View) -> [f64; 4] {
    let mut b = [0.0f64; 4];
    for (v, _) in AXES {
        let (dx, dy) = view.project(v);
        let (x, y) = (30.0 * dx, -30.0 * dy);
        b = [b[0].min(x - 5.0), b[1].min(y - 7.0), b[2].max(x + 5.0), b[3].max(y + 7.0)];
    }
    b
}

/// Whether (x, y) is inside the polygon (crossing number).
fn contains(poly: &[[f64; 2]], x: f64, y: f64) -> bool {
    let mut inside = false;
    for (k, a) in poly.iter().enumerate() {
        let b = poly[(k + 1) % poly.len()];
        if (a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            inside = !inside;
        }
    }
    inside
}

/// The triad's origin in the corner of `area` (`[x0, y0, x1, y1]`) where the fewest of
/// 5 × 5 sample points of its box fall on a panel: lower left, lower right, upper right,
/// upper left, the first of the emptiest.
fn triad_origin(view: &View, shapes: &[Vec<[f64; 2]>], area: [f64; 4]) -> [f64; 2] {
    let b = triad_box(view);
    let origins = [
        [area[0] - b[0], area[3] - b[3]],
        [area[2] - b[2], area[3] - b[3]],
        [area[2] - b[2], area[1] - b[1]],
        [area[0] - b[0], area[1] - b[1]],
    ];
    let covered = |o: &[f64; 2]| {
        let mut n = 0;
        for i in 0..5 {
            for j in 0..5 {
                let x = o[0] + b[0] + (b[2] - b[0]) * i as f64 / 4.0;
                let y = o[1] + b[1] + (b[3] - b[1]) * j as f64 / 4.0;
                n += shapes.iter().any(|s| contains(s, x, y)) as usize;
            }
        }
        n
    };
    let counts: Vec<usize> = origins.iter().map(covered).collect();
    let best = counts.iter().min().copied().unwrap_or(0);
    origins[counts.iter().position(|c| *c == best).unwrap_or(0)]
}

/// The mesh of `corners` and `components` (see the module's documentation) on a
/// `width` × `height` sheet: panels shaded and in painter's order, the part of each wing
/// and tip-cap panel on `flap` filled in its colour over it, the legend of the
/// components present with their counts (and of the flap), the axis triad, and `title`
/// (taken literally; none when empty) above the legend. Panels with non-finite corners
/// are left out.
pub fn mesh_figure(
    corners: &[f64],
    components: &[u8],
    marks: &MeshMarks,
    width: f64,
    height: f64,
    title: &str,
) -> Figure {
    let mut fig = Figure::new(width, height);
    let flap = marks.flap.as_ref();
    let view = View::new();
    let Some([mut xlo, mut ylo, mut xhi, mut yhi]) = extent(&view, corners, components) else {
        return fig;
    };
    // A store ahead of the leading edge stays in the picture.
    for m in marks.masses.iter().filter(|m| m.at.iter().all(|v| v.is_finite())) {
        let (x, y) = view.project(m.at);
        (xlo, xhi, ylo, yhi) = (xlo.min(x), xhi.max(x), ylo.min(y), yhi.max(y));
    }
    let top = header(title);
    if !title.is_empty() {
        fig.text(Text::plain(title, PAD, 0.5 * ROW + 1.0, 13.0, Anchor::Start, INK));
    }
    // Fit the projected bounding box into the sheet below the header.
    let scale = ((width - 2.0 * PAD) / (xhi - xlo).max(1e-9)).min((height - top - 2.0 * PAD) / (yhi - ylo).max(1e-9));
    let ox = 0.5 * (width - scale * (xhi - xlo)) - scale * xlo;
    let oy = top + 0.5 * (height - top + scale * (yhi - ylo)) + scale * ylo;
    let screen = |p: V| {
        let (x, y) = view.project(p);
        [ox + scale * x, oy - scale * y]
    };

    let mut order: Vec<(f64, [V; 4], u8)> = panels(corners, components)
        .map(|(q, k)| {
            let centre: V = std::array::from_fn(|i| q.iter().map(|c| c[i]).sum::<f64>() / 4.0);
            (dot(centre, view.eye), q, k)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Below 6 px a mesh unit, edges would paint the panels black.
    let edge = (scale > 6.0).then(|| Stroke::solid("rgb(20,30,50)", 0.6).alpha(0.45));
    let mut on_flap = 0;
    for (_, [a, b, c, d], k) in order {
        let shade = view.shade(a, b, c, d);
        fig.push(Primitive::Polygon {
            points: [a, b, c, d].map(screen).to_vec(),
            fill: Fill::solid(&panel_colour(k, shade)),
            stroke: edge.clone(),
        });
        // The flap's part right over its panel, so that it takes the panel's place in
        // the painter's order. (The body carries no flap.)
        if let Some(part) = flap.filter(|_| k != component_code(Component::Body)).and_then(|f| f.part(&[a, b, c, d])) {
            on_flap += 1;
            fig.push(Primitive::Polygon {
                points: part.into_iter().map(screen).collect(),
                fill: Fill::solid(&shaded(FLAP, shade)),
                stroke: edge.clone(),
            });
        }
    }

    // The point masses over the panels: a disc each at its c.g., its radius growing with
    // the square root of the mass (4 px to 9 px for the heaviest), dark with a white rim
    // to stand out on any shade.
    let heaviest = marks.masses.iter().map(|m| m.mass).fold(0.0, f64::max);
    for m in marks.masses.iter().filter(|m| m.at.iter().all(|v| v.is_finite())) {
        let [cx, cy] = screen(m.at);
        let r = 4.0 + 5.0 * (m.mass / heaviest).max(0.0).sqrt();
        fig.push(Primitive::Polygon {
            points: (0..16)
                .map(|i| {
                    let t = std::f64::consts::TAU * i as f64 / 16.0;
                    [cx + r * t.cos(), cy + r * t.sin()]
                })
                .collect(),
            fill: Fill::solid(MASS),
            stroke: Some(Stroke::solid("#fff", 1.5)),
        });
    }

    // The axis triad, in the corner the panels cover least (lower left on a tie).
    let shapes: Vec<Vec<[f64; 2]>> = fig
        .items
        .iter()
        .filter_map(|p| match p {
            Primitive::Polygon { points, .. } => Some(points.clone()),
            _ => None,
        })
        .collect();
    let [tx, ty] = triad_origin(&view, &shapes, [PAD, top + PAD, width - PAD, height - PAD]);
    for (v, name) in AXES {
        let (dx, dy) = view.project(v);
        fig.line(vec![[tx, ty], [tx + 22.0 * dx, ty - 22.0 * dy]], Stroke::solid("#333", 1.4));
        fig.text(Text::new(name, tx + 30.0 * dx, ty - 30.0 * dy, 11.0, Anchor::Middle, "#333"));
    }

    // Legend of the components present.
    let (mut x, y) = (PAD, top - 0.5 * ROW + 1.0);
    for (code, (name, rgb)) in COMPONENTS.iter().enumerate() {
        let count = components.iter().filter(|c| **c as usize == code).count();
        if count == 0 {
            continue;
        }
        let colour = format!("rgb({},{},{})", rgb[0], rgb[1], rgb[2]);
        fig.push(Primitive::Rect { rect: [x, y - 6.0, 12.0, 12.0], fill: Some(Fill::solid(&colour)), stroke: None });
        let text = Text::new(&format!("{name} ({count})"), x + 17.0, y, 12.0, Anchor::Start, INK);
        x += 30.0 + text.width();
        fig.text(text);
    }
    if let Some(f) = flap.filter(|_| on_flap > 0) {
        // The legend's last entry: without its count where a narrow sheet has no room
        // for it, and left out where it has none for the word.
        let name = if f.locked { "flap, locked".to_string() } else { format!("flap ({on_flap})") };
        let text = [name.as_str(), "flap"]
            .map(|n| Text::new(n, x + 17.0, y, 12.0, Anchor::Start, INK))
            .into_iter()
            .find(|t| x + 17.0 + t.width() <= width - PAD);
        if let Some(text) = text {
            let colour = shaded(FLAP, 1.0);
            fig.push(Primitive::Rect {
                rect: [x, y - 6.0, 12.0, 12.0],
                fill: Some(Fill::solid(&colour)),
                stroke: None,
            });
            x += 30.0 + text.width();
            fig.text(text);
        }
    }
    if !marks.masses.is_empty() {
        let n = marks.masses.len();
        let text = Text::new(
            &format!("point {} ({n})", if n == 1 { "mass" } else { "masses" }),
            x + 17.0,
            y,
            12.0,
            Anchor::Start,
            INK,
        );
        if x + 17.0 + text.width() <= width - PAD {
            fig.push(Primitive::Polygon {
                points: (0..16)
                    .map(|i| {
                        let t = std::f64::consts::TAU * i as f64 / 16.0;
                        [x + 6.0 + 6.0 * t.cos(), y + 6.0 * t.sin()]
                    })
                    .collect(),
                fill: Fill::solid(MASS),
                stroke: None,
            });
            fig.text(text);
        }
    }
    fig
}

/// The body panels (and their mirror images for a half model) as Wavefront OBJ, one
/// group per component, in mesh units (root chord 2).
pub fn mesh_obj(mesh: &Mesh) -> String {
    let mut out = String::from("# bemrom panel mesh, mesh units (root semichord b = 1, root chord 2)\n");
    let mut groups: Vec<(Component, Vec<[Vec3; 4]>)> = Vec::new();
    for (p, c) in mesh.panels.iter().zip(&mesh.components) {
        let list = match groups.iter_mut().find(|g| g.0 == *c) {
            Some(g) => &mut g.1,
            None => {
                groups.push((*c, Vec::new()));
                &mut groups.last_mut().expect("just pushed").1
            }
        };
        list.push(p.corners);
        if mesh.symmetric {
            list.push(p.mirrored().corners);
        }
    }
    let mut vertex = 0usize;
    for (c, faces) in &groups {
        let _ = writeln!(out, "g {c:?}");
        for f in faces {
            for v in f {
                let _ = writeln!(out, "v {} {} {}", v.x, v.y, v.z);
            }
            // A triangle's repeated corner gives a zero-length edge, which OBJ readers accept.
            let _ = writeln!(out, "f {} {} {} {}", vertex + 1, vertex + 2, vertex + 3, vertex + 4);
            vertex += 4;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat plate of nx × ny panels in z = 0 (wing), a vertical cap at its tip (tip cap)
    /// and one tilted body panel.
    fn arrays() -> (Vec<f64>, Vec<u8>) {
        let (mut corners, mut components) = (Vec::new(), Vec::new());
        for i in 0..8 {
            for j in 0..4 {
                let (x0, x1, y0, y1) = (0.25 * i as f64, 0.25 * (i + 1) as f64, j as f64, (j + 1) as f64);
                corners.extend([x0, y0, 0.0, x1, y0, 0.0, x1, y1, 0.0, x0, y1, 0.0]);
                components.push(0);
            }
        }
        corners.extend([0.0, 4.0, -0.1, 2.0, 4.0, -0.1, 2.0, 4.0, 0.1, 0.0, 4.0, 0.1]);
        components.push(1);
        corners.extend([-1.0, 0.0, -0.5, 0.0, 0.0, -0.5, 0.0, 0.0, 0.5, -1.0, 0.2, 0.5]);
        components.push(2);
        (corners, components)
    }

    #[test]
    fn the_mesh_fills_the_sheet_inside_its_margins() {
        let (c, k) = arrays();
        for (w, h, title) in [(600.0, 270.0, ""), (900.0, 500.0, "wing-body"), (300.0, 600.0, "")] {
            let fig = mesh_figure(&c, &k, &MeshMarks::default(), w, h, title);
            let polygons: Vec<&Vec<[f64; 2]>> = fig
                .items
                .iter()
                .filter_map(|p| match p {
                    Primitive::Polygon { points, .. } => Some(points),
                    _ => None,
                })
                .collect();
            assert_eq!(polygons.len(), 34);
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for p in polygons.iter().copied().flatten() {
                lo = [lo[0].min(p[0]), lo[1].min(p[1])];
                hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            }
            let top = header(title);
            let tol = 1e-6;
            assert!(lo[0] >= PAD - tol && hi[0] <= w - PAD + tol && lo[1] >= top + PAD - tol && hi[1] <= h - PAD + tol);
            // Fitted: touching the margins across or up and down.
            assert!((lo[0] - PAD).abs() < tol || (lo[1] - top - PAD).abs() < tol, "{lo:?} {hi:?}");
            for p in &fig.items {
                if let Some(b) = p.bounds() {
                    assert!(b[0] >= 0.0 && b[1] >= 0.0 && b[2] <= w && b[3] <= h, "{b:?} {p:?}");
                }
            }
            // Legend: one entry per component present, with its count.
            let names: Vec<String> = fig.texts().map(|t| t.string()).filter(|t| t.ends_with(')')).collect();
            assert_eq!(names, ["wing (32)", "tip cap (1)", "body (1)"]);
            assert_eq!(fig.texts().any(|t| t.string() == "wing-body"), !title.is_empty());
        }
    }

    #[test]
    fn one_projection_span_right_chord_up_tip_cap_visible() {
        let view = View::new();
        // The span (y) runs to the right, the chord (x) recedes upward, z is up.
        assert!(view.project([0.0, 1.0, 0.0]).0 > 0.5);
        assert!(view.project([1.0, 0.0, 0.0]).1 > 0.3);
        assert!(view.project([0.0, 0.0, 1.0]).1 > 0.5 && view.project([0.0, 0.0, 1.0]).0.abs() < 1e-12);
        // Seen from the tip side (+y), upstream (−x) and above (+z).
        assert!(view.eye[1] > 0.0 && view.eye[0] < 0.0 && view.eye[2] > 0.0);
        // Painter's order: of two stacked panels, the upper (nearer) one is painted last.
        let quad = |z: f64| [0.0, 0.0, z, 1.0, 0.0, z, 1.0, 1.0, z, 0.0, 1.0, z];
        let c: Vec<f64> = quad(1.0).into_iter().chain(quad(0.0)).collect();
        let fig = mesh_figure(&c, &[0, 0], &MeshMarks::default(), 600.0, 300.0, "");
        let ys: Vec<f64> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polygon { points, .. } => Some(points.iter().map(|q| q[1]).sum::<f64>()),
                _ => None,
            })
            .collect();
        // Screen y grows downwards: the upper panel has the smaller y.
        assert!(ys.len() == 2 && ys[1] < ys[0], "{ys:?}");
    }

    #[test]
    fn the_triad_goes_where_the_panels_are_not() {
        let view = View::new();
        let square = |x0: f64, y0: f64| vec![[x0, y0], [x0 + 100.0, y0], [x0 + 100.0, y0 + 100.0], [x0, y0 + 100.0]];
        let area = [0.0, 0.0, 400.0, 300.0];
        let b = triad_box(&view);
        let at = |shapes: &[Vec<[f64; 2]>]| triad_origin(&view, shapes, area);
        // Nothing in the way: lower left.
        assert_eq!(at(&[]), [-b[0], 300.0 - b[3]]);
        // The lower left covered: lower right.
        assert_eq!(at(&[square(0.0, 200.0)]), [400.0 - b[2], 300.0 - b[3]]);
        // Both lower corners covered: upper right.
        assert_eq!(at(&[square(0.0, 200.0), square(300.0, 200.0)]), [400.0 - b[2], -b[1]]);
        // In the wing-body picture the triad is off the body.
        let cfg: Config = Config::from_json(r#"{"aspect_ratio": 1, "body_diameter_ratio": 0.4}"#).expect("valid");
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).expect("valid").mesh();
        let (c, k) = mesh_arrays(&mesh);
        let fig = mesh_figure(&c, &k, &MeshMarks::default(), 900.0, fitted_height(&c, &k, 900.0, "t"), "t");
        let shapes: Vec<&Vec<[f64; 2]>> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polygon { points, .. } => Some(points),
                _ => None,
            })
            .collect();
        for t in fig.texts().filter(|t| ["x", "y", "z"].contains(&t.string().as_str())) {
            assert!(!shapes.iter().any(|s| contains(s, t.x, t.y)), "{t:?}");
        }
    }

    #[test]
    fn bad_panels_are_left_out_and_the_height_fits() {
        let (mut c, k) = arrays();
        c[0] = f64::NAN;
        let fig = mesh_figure(&c, &k, &MeshMarks::default(), 600.0, 300.0, "");
        assert_eq!(fig.items.iter().filter(|p| matches!(p, Primitive::Polygon { .. })).count(), 33);
        // Nothing drawable: an empty sheet, no panic.
        assert!(mesh_figure(&[], &[], &MeshMarks::default(), 600.0, 300.0, "t").items.is_empty());
        assert!(mesh_figure(&[f64::NAN; 12], &[0], &MeshMarks::default(), 600.0, 300.0, "").items.is_empty());
        // The fitted height makes the mesh touch both side margins.
        let (c, k) = arrays();
        let h = fitted_height(&c, &k, 800.0, "t");
        let fig = mesh_figure(&c, &k, &MeshMarks::default(), 800.0, h, "t");
        let xs: Vec<f64> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polygon { points, .. } => Some(points.iter().map(|q| q[0])),
                _ => None,
            })
            .flatten()
            .collect();
        let (lo, hi) = xs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
        assert!((lo - PAD).abs() < 0.5 && (hi - (800.0 - PAD)).abs() < 0.5, "{lo} {hi}");
    }

    #[test]
    fn the_obj_of_a_wing_body_has_each_panel_and_its_mirror_image_in_its_component_s_group() {
        let cfg = Config::from_json(
            r#"{"aspect_ratio": 1, "body_diameter_ratio": 0.4, "mesh": {"chordwise": 4, "spanwise": 2}}"#,
        )
        .expect("valid");
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).expect("valid").mesh();
        assert!(mesh.symmetric);
        let obj = mesh_obj(&mesh);
        // Read back: groups in order, each face's four vertices.
        let (mut groups, mut vertices) = (Vec::<(String, Vec<[V; 4]>)>::new(), Vec::<V>::new());
        for line in obj.lines() {
            let words: Vec<&str> = line.split_whitespace().collect();
            match words.first().copied() {
                Some("g") => groups.push((words[1].to_string(), Vec::new())),
                Some("v") => vertices.push(std::array::from_fn(|k| words[k + 1].parse().expect("a coordinate"))),
                Some("f") => {
                    let face = std::array::from_fn(|m| vertices[words[m + 1].parse::<usize>().expect("an index") - 1]);
                    groups.last_mut().expect("a group").1.push(face);
                }
                _ => assert!(line.starts_with('#'), "{line}"),
            }
        }
        let names: Vec<&str> = groups.iter().map(|g| g.0.as_str()).collect();
        assert_eq!(names, ["Wing", "TipCap", "Body"]);
        let xyz = |v: &Vec3| [v.x, v.y, v.z];
        for (name, faces) in &groups {
            let panels: Vec<_> =
                mesh.panels.iter().zip(&mesh.components).filter(|(_, c)| format!("{c:?}") == *name).collect();
            assert_eq!(faces.len(), 2 * panels.len(), "{name}");
            // The panel, then its mirror image: y → −y, the corners in the opposite sense
            // so that the normal still points out. The coordinates are printed to
            // round-trip, so they compare exactly.
            let m = |v: V| [v[0], -v[1], v[2]];
            for (pair, (p, _)) in faces.chunks(2).zip(&panels) {
                assert_eq!(pair[0], p.corners.each_ref().map(xyz), "{name}");
                assert_eq!(pair[1], [m(pair[0][0]), m(pair[0][3]), m(pair[0][2]), m(pair[0][1])], "{name}");
            }
        }
        assert_eq!(vertices.len(), 8 * mesh.panels.len());
    }

    /// The default wing with a flap over η 0.5 … `end` of chord fraction 0.2, free or
    /// locked; its mesh as the page's arrays, the flap as the mesh view takes it, and
    /// the figure of both.
    fn flapped(end: f64, hinge: &str) -> (crate::case::Case, Vec<f64>, Vec<u8>, Option<MeshFlap>, Figure) {
        let text = format!(
            r#"{{"flap": {{"chord_fraction": 0.2, "span_start": 0.5, "span_end": {end}, "hinge": "{hinge}"}}}}"#
        );
        let case = crate::case::Case::of(&Config::from_json(&text).expect("valid")).expect("valid");
        let (c, k) = mesh_arrays(&case.wing().mesh());
        let flap = MeshFlap::of_config(case.config());
        let fig =
            mesh_figure(&c, &k, &MeshMarks { flap, masses: Vec::new() }, 900.0, fitted_height(&c, &k, 900.0, ""), "");
        (case, c, k, flap, fig)
    }

    fn polygons(fig: &Figure) -> Vec<&Vec<[f64; 2]>> {
        fig.items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polygon { points, .. } => Some(points),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_free_flap_fills_the_panels_the_beam_counts_as_its_own() {
        for end in [1.0, 0.8] {
            let (case, c, k, flap, fig) = flapped(end, "spring");
            let flap = flap.expect("a flap");
            let beam = case.beam().flap.clone().expect("a free flap");
            // One hinge line: the beam's, whose `contains` the coupling asks.
            assert_eq!(flap.hinge, beam.hinge);
            assert!(!flap.locked);
            // The flap's panels: the wing's and the tip cap's whose centroid is on it.
            let quads: Vec<([V; 4], u8)> = panels(&c, &k).collect();
            let own = quads
                .iter()
                .filter(|(q, _)| {
                    let m: V = std::array::from_fn(|i| q.iter().map(|p| p[i]).sum::<f64>() / 4.0);
                    beam.contains(m[0], m[1])
                })
                .count();
            assert!(own > 0);
            assert_eq!(polygons(&fig).len(), quads.len() + own);
            // On a free flap's mesh a panel is on the flap whole or not at all: each
            // flap polygon repeats the panel just before it.
            let mut parts = 0;
            for pair in fig.items.windows(2) {
                if let [Primitive::Polygon { points: a, .. }, Primitive::Polygon { points: b, .. }] = pair {
                    parts += usize::from(a == b);
                }
            }
            assert_eq!(parts, own);
            let legend: Vec<String> = fig.texts().map(|t| t.string()).filter(|t| t.ends_with(')')).collect();
            assert_eq!(legend, ["wing (640)".to_string(), "tip cap (32)".into(), format!("flap ({own})")]);
            // Only the tip cap's aft part at the tip: the flap to η = 0.8 has none of it.
            let caps = quads.iter().filter(|(q, code)| *code == 1 && flap.part(q).is_some()).count();
            assert_eq!(caps > 0, end == 1.0, "{caps}");
        }
    }

    #[test]
    fn a_locked_flap_is_drawn_where_the_free_one_is_and_no_flap_adds_nothing() {
        let (_, c_free, _, free, _) = flapped(0.8, "spring");
        let (case, c, k, locked, fig) = flapped(0.8, "locked");
        let (free, locked) = (free.expect("a flap"), locked.expect("a flap"));
        assert!(locked.locked && case.beam().flap.is_none());
        assert_eq!(locked.hinge, free.hinge);
        // The plain wing's mesh, which the hinge and the ends cut: parts of panels.
        let plain = crate::case::Case::of(&Config::default()).expect("valid");
        assert_eq!(c, mesh_arrays(&plain.wing().mesh()).0);
        assert_ne!(c, c_free);
        let [h0, h1] = locked.hinge;
        let (mut cut, mut area_on) = (0, 0.0);
        for (q, code) in panels(&c, &k) {
            let Some(part) = locked.part(&q) else { continue };
            assert!(code != 2);
            let whole = area(&q);
            let a = area(&part);
            assert!(a <= whole * (1.0 + 1e-12));
            cut += usize::from(a < whole * (1.0 - 1e-9));
            area_on += a;
            // Every vertex on the flap: between the ends, not ahead of the hinge line.
            for p in &part {
                let t = (p[1] - h0[1]) / (h1[1] - h0[1]);
                assert!(t > -1e-8 && t < 1.0 + 1e-8, "{p:?}");
                assert!(p[0] >= h0[0] + t * (h1[0] - h0[0]) - 1e-8, "{p:?}");
            }
        }
        assert!(cut > 0 && area_on > 0.0);
        // Its parts are the wing's area aft of the hinge: on the two surfaces of the
        // 12 % section about twice the planform's 0.2 c × 0.3 s = 0.48 b², a little more.
        assert!(area_on > 2.0 * 0.48 && area_on < 2.0 * 0.48 * 1.01, "{area_on}");
        let legend: Vec<String> = fig.texts().map(|t| t.string()).filter(|t| t.starts_with("flap")).collect();
        assert_eq!(legend, ["flap, locked"]);
        // Without a flap: nothing of it, the figure of no flap.
        let (c, k) = mesh_arrays(&plain.wing().mesh());
        assert_eq!(MeshFlap::of_config(plain.config()), None);
        let fig = mesh_figure(&c, &k, &MeshMarks::default(), 900.0, 400.0, "");
        assert_eq!(polygons(&fig).len(), k.len());
        assert!(!fig.texts().any(|t| t.string().starts_with("flap")));
    }

    #[test]
    fn the_flap_s_legend_entry_stays_on_a_narrow_sheet() {
        let text =
            r#"{"aspect_ratio": 1, "body_diameter_ratio": 0.4, "flap": {"chord_fraction": 0.25, "span_start": 0}}"#;
        let case = crate::case::Case::of(&Config::from_json(text).expect("valid")).expect("valid");
        let (c, k) = mesh_arrays(&case.wing().mesh());
        let flap = MeshFlap::of_config(case.config());
        for (w, entry) in [(900.0, Some("flap (231)")), (385.0, Some("flap")), (330.0, None)] {
            let fig = mesh_figure(&c, &k, &MeshMarks { flap, masses: Vec::new() }, w, fitted_height(&c, &k, w, ""), "");
            let shown = fig.texts().map(|t| t.string()).find(|t| t.starts_with("flap"));
            assert_eq!(shown.as_deref(), entry, "at {w}");
            for p in &fig.items {
                if let Some(b) = p.bounds() {
                    assert!(b[0] >= 0.0 && b[2] <= w, "{b:?} {p:?}");
                }
            }
        }
    }

    #[test]
    fn a_panel_across_the_hinge_is_cut_on_it() {
        let flap = MeshFlap { hinge: [[1.5, 1.0, 0.0], [1.5, 3.0, 0.0]], locked: true };
        let square =
            |x0: f64, y0: f64| [[x0, y0, 0.0], [x0 + 1.0, y0, 0.0], [x0 + 1.0, y0 + 1.0, 0.0], [x0, y0 + 1.0, 0.0]];
        // Across the hinge: the aft half.
        let half = flap.part(&square(1.0, 1.5)).expect("a part");
        assert!((area(&half) - 0.5).abs() < 1e-8 && half.iter().all(|p| p[0] >= 1.5 - 1e-8));
        // Across the hinge and the inboard end: a quarter.
        assert!((area(&flap.part(&square(1.0, 0.5)).expect("a part")) - 0.25).abs() < 1e-8);
        // Ahead of the hinge, or touching it with an edge: none; aft of it: all of it.
        assert_eq!(flap.part(&square(0.5, 1.5)), None);
        assert_eq!(flap.part(&square(0.2, 1.5)), None);
        assert_eq!(flap.part(&square(1.5, 1.5)), Some(square(1.5, 1.5).to_vec()));
        // Outboard of the flap, or on a degenerate hinge: none.
        assert_eq!(flap.part(&square(1.5, 3.5)), None);
        let bad = MeshFlap { hinge: [[1.5, 1.0, 0.0], [1.5, 1.0, 0.0]], locked: false };
        assert_eq!(bad.part(&square(1.5, 0.5)), None);
    }

    #[test]
    fn arrays_and_obj_of_a_wing_mesh() {
        let cfg = Config::default();
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).expect("default is valid").mesh();
        let (corners, components) = mesh_arrays(&mesh);
        assert_eq!(corners.len(), 12 * mesh.panels.len());
        assert_eq!(components.len(), mesh.panels.len());
        assert_eq!(corners[12 + 3 * 2 + 1], mesh.panels[1].corners[2].y);
        assert!(components.contains(&0) && components.contains(&1) && !components.contains(&2));
        let obj = mesh_obj(&mesh);
        let faces = obj.lines().filter(|l| l.starts_with("f ")).count();
        assert_eq!(faces, 2 * mesh.panels.len());
        assert_eq!(obj.lines().filter(|l| l.starts_with("v ")).count(), 4 * faces);
        assert!(obj.contains("g Wing") && obj.contains("g TipCap"));
    }

    #[test]
    fn point_masses_are_marked_at_their_c_g_and_named_in_the_legend() {
        // A store of 0.4 m·b one semichord ahead of the axis at the tip and a lighter
        // one aft at mid-span: two discs, the heavier larger, each centred where the
        // beam's station and arm put it (x = 1 + a − 1 at y = AR·2 for the first).
        use crate::config::point_masses::PointMass;
        let cfg = Config {
            point_masses: vec![
                PointMass { station: 1.0, mass: 0.4, offset: -1.0, inertia: 0.0 },
                PointMass { station: 0.5, mass: 0.1, offset: 0.5, inertia: 0.0 },
            ],
            ..Config::default()
        };
        let marks = MeshMarks::of_config(&cfg);
        let tip = [1.0 + cfg.a - 1.0, 2.0 * cfg.aspect_ratio, 0.0];
        assert!(marks.masses[0].at.iter().zip(tip).all(|(a, b)| (a - b).abs() < 1e-12), "{:?}", marks.masses);
        // A table shifting the axis 0.3 b aft from η = 0.5 on: the tip store's offset is
        // from the local axis, so its mark moves 0.3 aft.
        {
            use crate::config::beam_table::BeamStation;
            let row = |station: f64, ea_shift: f64| BeamStation {
                station,
                ei: 1.0,
                gj: 1.0,
                mass: 1.0,
                inertia: 1.0,
                cg_shift: 0.0,
                ea_shift,
            };
            let shifted =
                Config { beam_table: vec![row(0.0, 0.0), row(0.5, 0.0), row(0.5, 0.3), row(1.0, 0.3)], ..cfg.clone() };
            let at = MeshMarks::of_config(&shifted).masses[0].at;
            assert!((at[0] - (tip[0] + 0.3)).abs() < 1e-12 && (at[1] - tip[1]).abs() < 1e-12, "{at:?}");
        }
        let case = crate::case::Case::of(&cfg).unwrap();
        let (c, k) = mesh_arrays(&case.wing().mesh());
        let fig = mesh_figure(&c, &k, &marks, 900.0, fitted_height(&c, &k, 900.0, ""), "");
        let discs: Vec<f64> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polygon { points, fill, stroke: Some(_) }
                    if points.len() == 16 && *fill == Fill::solid(MASS) =>
                {
                    Some(
                        points.iter().map(|q| q[0]).fold(f64::MIN, f64::max)
                            - points.iter().map(|q| q[0]).fold(f64::MAX, f64::min),
                    )
                }
                _ => None,
            })
            .collect();
        assert!(discs.len() == 2 && discs[0] > discs[1], "{discs:?}");
        let texts: Vec<String> =
            fig.items.iter().filter_map(|p| if let Primitive::Text(t) = p { Some(t.string()) } else { None }).collect();
        assert!(texts.iter().any(|t| t == "point masses (2)"), "{texts:?}");
        assert!(MeshMarks::of_config(&Config::default()).masses.is_empty());
    }
}
