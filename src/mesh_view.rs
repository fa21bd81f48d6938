//! Pictures and exports of a panel mesh, so that a person can look at the geometry:
//! an SVG axonometric view (both halves, shaded, wake outlined) and Wavefront OBJ.
//!
//! The view turns the configuration about z by −35° and tilts it 25° towards the viewer;
//! panels are painted back to front (painter's algorithm), which is exact for the convex
//! pieces here and good enough at their junctions.

use std::fmt::Write;

use crate::geometry::{Component, Mesh, Vec3};

/// Screen position (u right, v up) and depth (larger = nearer) of a point.
fn project(p: &Vec3) -> (f64, f64, f64) {
    let (az, el) = ((-35.0f64).to_radians(), 25.0f64.to_radians());
    // Turn about z, so that the view looks along the rotated −y towards +y.
    let x = p.x * az.cos() - p.y * az.sin();
    let y = p.x * az.sin() + p.y * az.cos();
    let z = p.z;
    // Tilt: the eye above the x-y plane.
    let v = z * el.cos() + y * el.sin();
    let depth = -y * el.cos() + z * el.sin();
    (x, v, depth)
}

fn colour(c: Component) -> (f64, f64, f64) {
    match c {
        Component::Wing => (0.35, 0.55, 0.85),
        Component::TipCap => (0.30, 0.45, 0.75),
        Component::Body => (0.80, 0.78, 0.72),
    }
}

/// The mesh as an SVG picture `width` pixels wide: both halves (the mirror image
/// drawn too), Lambert-shaded by the panel normal, with the first chord of the wake
/// outlined. `title` goes in the corner.
pub fn mesh_svg(mesh: &Mesh, width: f64, title: &str) -> String {
    // Panels of both halves with their colours.
    let mut faces: Vec<([Vec3; 4], Vec3, Component)> = Vec::new();
    for (p, c) in mesh.panels.iter().zip(&mesh.components) {
        faces.push((p.corners, p.normal, *c));
        if mesh.symmetric {
            let m = p.mirrored();
            faces.push((m.corners, m.normal, *c));
        }
    }
    let mut wake: Vec<[Vec3; 4]> = Vec::new();
    for w in mesh.wake.iter() {
        if w.centroid.x < 3.0 * mesh.chord {
            wake.push(w.corners);
            if mesh.symmetric {
                wake.push(w.mirrored().corners);
            }
        }
    }
    let all: Vec<(f64, f64, f64)> =
        faces.iter().flat_map(|f| f.0.iter()).chain(wake.iter().flat_map(|w| w.iter())).map(project).collect();
    let (mut umin, mut umax, mut vmin, mut vmax) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (u, v, _) in &all {
        umin = umin.min(*u);
        umax = umax.max(*u);
        vmin = vmin.min(*v);
        vmax = vmax.max(*v);
    }
    let margin = 20.0;
    let scale = (width - 2.0 * margin) / (umax - umin).max(1e-12);
    let height = (vmax - vmin) * scale + 2.0 * margin + 20.0;
    let to_screen = |p: &Vec3| {
        let (u, v, _) = project(p);
        (margin + (u - umin) * scale, margin + 20.0 + (vmax - v) * scale)
    };
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(svg, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
    let _ = writeln!(svg, r##"<text x="{margin}" y="18" font-size="13" fill="#222">{}</text>"##, escape(title));
    let polygon = |svg: &mut String, corners: &[Vec3; 4], fill: &str, stroke: &str| {
        let pts: Vec<String> = corners
            .iter()
            .map(|c| {
                let (x, y) = to_screen(c);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        let _ = writeln!(
            svg,
            r#"<polygon points="{}" fill="{fill}" stroke="{stroke}" stroke-width="0.4" stroke-linejoin="round"/>"#,
            pts.join(" ")
        );
    };
    for w in &wake {
        polygon(&mut svg, w, "none", "#b8c4d6");
    }
    // Back to front.
    let depth = |f: &[Vec3; 4]| f.iter().map(|c| project(c).2).sum::<f64>() / 4.0;
    faces.sort_by(|a, b| depth(&a.0).total_cmp(&depth(&b.0)));
    let light = Vec3::new(-0.3, -0.4, 0.87).normalize();
    for (corners, normal, c) in &faces {
        let shade = 0.45 + 0.55 * normal.dot(&light).abs();
        let (r, g, b) = colour(*c);
        let fill = format!("rgb({:.0},{:.0},{:.0})", 255.0 * r * shade, 255.0 * g * shade, 255.0 * b * shade);
        polygon(&mut svg, corners, &fill, "#333333");
    }
    svg.push_str("</svg>\n");
    svg
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The body panels (and their mirror images for a half model) as Wavefront OBJ, one
/// group per component, in mesh units (chord 2).
pub fn mesh_obj(mesh: &Mesh) -> String {
    let mut out = String::from("# bemrom panel mesh, mesh units (semichord b = 1, chord 2)\n");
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
