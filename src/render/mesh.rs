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
//! [`super::plot::COMPONENTS`]); [`mesh_arrays`] makes them from a [`Mesh`].

use std::fmt::Write;

use super::figure::{Anchor, Figure, Fill, Primitive, Stroke, Text};
use super::plot::{panel_colour, COMPONENTS, INK};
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
/// `width` × `height` sheet: panels shaded and in painter's order, the legend of the
/// components present with their counts, the axis triad, and `title` (taken literally;
/// none when empty) above the legend. Panels with non-finite corners are left out.
pub fn mesh_figure(corners: &[f64], components: &[u8], width: f64, height: f64, title: &str) -> Figure {
    let mut fig = Figure::new(width, height);
    let view = View::new();
    let Some([xlo, ylo, xhi, yhi]) = extent(&view, corners, components) else {
        return fig;
    };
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
    for (_, [a, b, c, d], k) in order {
        let shade = view.shade(a, b, c, d);
        fig.push(Primitive::Polygon {
            points: [a, b, c, d].map(screen).to_vec(),
            fill: Fill::solid(&panel_colour(k, shade)),
            stroke: edge.clone(),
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
            let fig = mesh_figure(&c, &k, w, h, title);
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
        let fig = mesh_figure(&c, &[0, 0], 600.0, 300.0, "");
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
        let cfg: crate::config::Config =
            crate::config::Config::from_json(r#"{"aspect_ratio": 1, "body_diameter_ratio": 0.4}"#).expect("valid");
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).expect("valid").mesh();
        let (c, k) = mesh_arrays(&mesh);
        let fig = mesh_figure(&c, &k, 900.0, fitted_height(&c, &k, 900.0, "t"), "t");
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
        let fig = mesh_figure(&c, &k, 600.0, 300.0, "");
        assert_eq!(fig.items.iter().filter(|p| matches!(p, Primitive::Polygon { .. })).count(), 33);
        // Nothing drawable: an empty sheet, no panic.
        assert!(mesh_figure(&[], &[], 600.0, 300.0, "t").items.is_empty());
        assert!(mesh_figure(&[f64::NAN; 12], &[0], 600.0, 300.0, "").items.is_empty());
        // The fitted height makes the mesh touch both side margins.
        let (c, k) = arrays();
        let h = fitted_height(&c, &k, 800.0, "t");
        let fig = mesh_figure(&c, &k, 800.0, h, "t");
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
        let cfg = crate::config::Config::from_json(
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

    #[test]
    fn arrays_and_obj_of_a_wing_mesh() {
        let cfg = crate::config::Config::default();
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
}
