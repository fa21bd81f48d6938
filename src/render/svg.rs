//! The SVG back end: a [`Figure`] as a standalone SVG document, one element per
//! primitive (a clip is a `<clipPath>` and a group around what it clips).

use std::fmt::Write;

use super::figure::{Anchor, Figure, Fill, Primitive, Shape, Stroke, Text, FONT, SUB_DROP, SUB_SCALE};

/// A coordinate with at most two decimals and no trailing zeros.
fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn points(p: &[[f64; 2]]) -> String {
    p.iter().map(|[x, y]| format!("{},{}", num(*x), num(*y))).collect::<Vec<_>>().join(" ")
}

fn stroke(s: Option<&Stroke>) -> String {
    let Some(s) = s else {
        return r#" stroke="none""#.into();
    };
    let mut out = format!(r#" stroke="{}" stroke-width="{}""#, escape(&s.colour), num(s.width));
    if !s.dash.is_empty() {
        let d: Vec<String> = s.dash.iter().map(|v| num(*v)).collect();
        let _ = write!(out, r#" stroke-dasharray="{}""#, d.join(" "));
    }
    if s.opacity < 1.0 {
        let _ = write!(out, r#" stroke-opacity="{}""#, num(s.opacity));
    }
    out
}

fn fill(f: Option<&Fill>) -> String {
    match f {
        None => r#" fill="none""#.into(),
        Some(f) if f.opacity < 1.0 => format!(r#" fill="{}" fill-opacity="{}""#, escape(&f.colour), num(f.opacity)),
        Some(f) => format!(r#" fill="{}""#, escape(&f.colour)),
    }
}

fn text(out: &mut String, t: &Text) {
    let anchor = match t.anchor {
        Anchor::Start => "start",
        Anchor::Middle => "middle",
        Anchor::End => "end",
    };
    let _ = write!(
        out,
        r#"<text x="{}" y="{}" font-size="{}" fill="{}" text-anchor="{anchor}" dominant-baseline="central""#,
        num(t.x),
        num(t.y),
        num(t.size),
        escape(&t.colour)
    );
    if t.bold {
        out.push_str(r#" font-weight="600""#);
    }
    if t.rotate != 0.0 {
        let _ = write!(out, r#" transform="rotate({} {} {})""#, num(t.rotate), num(t.x), num(t.y));
    }
    out.push('>');
    // Subscripts: smaller and lowered by dy, the next normal run raised back.
    let mut lowered = false;
    for s in &t.spans {
        match (s.sub, lowered) {
            (true, false) => {
                let _ = write!(
                    out,
                    r#"<tspan font-size="{}" dy="{}">{}</tspan>"#,
                    num(SUB_SCALE * t.size),
                    num(SUB_DROP * t.size),
                    escape(&s.text)
                );
            }
            (true, true) => {
                let _ = write!(out, r#"<tspan font-size="{}">{}</tspan>"#, num(SUB_SCALE * t.size), escape(&s.text));
            }
            (false, true) => {
                let _ = write!(out, r#"<tspan dy="{}">{}</tspan>"#, num(-SUB_DROP * t.size), escape(&s.text));
            }
            (false, false) => out.push_str(&escape(&s.text)),
        }
        lowered = s.sub;
    }
    out.push_str("</text>\n");
}

/// The figure as an SVG document (width and height in CSS pixels, white background).
pub fn to_svg(fig: &Figure) -> String {
    let (w, h) = (num(fig.width), num(fig.height));
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{}">"#,
        escape(FONT)
    );
    out.push_str("<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
    let (mut clips, mut open) = (0usize, 0usize);
    for p in &fig.items {
        match p {
            Primitive::Polyline { points: p, stroke: s } => {
                let _ = writeln!(out, r#"<polyline points="{}" fill="none"{}/>"#, points(p), stroke(Some(s)));
            }
            Primitive::Polygon { points: p, fill: f, stroke: s } => {
                let _ = writeln!(out, r#"<polygon points="{}"{}{}/>"#, points(p), fill(Some(f)), stroke(s.as_ref()));
            }
            Primitive::Rect { rect: [x, y, rw, rh], fill: f, stroke: s } => {
                let _ = writeln!(
                    out,
                    r#"<rect x="{}" y="{}" width="{}" height="{}"{}{}/>"#,
                    num(*x),
                    num(*y),
                    num(*rw),
                    num(*rh),
                    fill(f.as_ref()),
                    stroke(s.as_ref())
                );
            }
            Primitive::Marker { x, y, shape, size } => {
                let paint = "fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"2\"";
                let _ = match shape {
                    Shape::Circle => {
                        writeln!(out, r#"<circle cx="{}" cy="{}" r="{}" {paint}/>"#, num(*x), num(*y), num(*size))
                    }
                    Shape::Diamond => writeln!(
                        out,
                        r#"<path d="M{} {}L{} {}L{} {}L{} {}Z" {paint}/>"#,
                        num(*x),
                        num(y - size),
                        num(x + size),
                        num(*y),
                        num(*x),
                        num(y + size),
                        num(x - size),
                        num(*y)
                    ),
                };
            }
            Primitive::Text(t) => text(&mut out, t),
            Primitive::BeginClip([x, y, cw, ch]) => {
                clips += 1;
                open += 1;
                let _ = writeln!(
                    out,
                    r#"<clipPath id="clip{clips}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath><g clip-path="url(#clip{clips})">"#,
                    num(*x),
                    num(*y),
                    num(*cw),
                    num(*ch)
                );
            }
            Primitive::EndClip => {
                if open > 0 {
                    open -= 1;
                    out.push_str("</g>\n");
                }
            }
        }
    }
    for _ in 0..open {
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::super::graphs::{ug_uw_figure, Curves, Overlays};
    use super::super::mesh::{mesh_figure, MeshMarks};
    use super::*;
    use crate::aeroelastic::flutter::{Branch, FlutterPoint};

    fn count(svg: &str, tag: &str) -> usize {
        svg.matches(&format!("<{tag} ")).count() + svg.matches(&format!("<{tag}>")).count()
    }

    /// Every primitive is one element of its kind (a clip one `<clipPath>` with its
    /// `<rect>` and one `<g>`; the background one more `<rect>`).
    fn same_primitives(fig: &Figure) {
        let svg = to_svg(fig);
        let n = |f: fn(&Primitive) -> bool| fig.items.iter().filter(|p| f(p)).count();
        let clips = n(|p| matches!(p, Primitive::BeginClip(_)));
        assert_eq!(count(&svg, "polyline"), n(|p| matches!(p, Primitive::Polyline { .. })));
        assert_eq!(count(&svg, "polygon"), n(|p| matches!(p, Primitive::Polygon { .. })));
        assert_eq!(count(&svg, "rect"), n(|p| matches!(p, Primitive::Rect { .. })) + 1 + clips);
        assert_eq!(count(&svg, "circle"), n(|p| matches!(p, Primitive::Marker { shape: Shape::Circle, .. })));
        assert_eq!(count(&svg, "path"), n(|p| matches!(p, Primitive::Marker { shape: Shape::Diamond, .. })));
        assert_eq!(count(&svg, "text"), n(|p| matches!(p, Primitive::Text(_))));
        assert_eq!(count(&svg, "clipPath"), clips);
        assert_eq!(count(&svg, "g"), clips);
        assert_eq!(svg.matches("</g>").count(), clips);
        // One line per element (tspans inside their text).
        let elements = fig.items.iter().filter(|p| !matches!(p, Primitive::EndClip)).count();
        assert_eq!(svg.lines().count(), 2 + elements + clips + 1);
    }

    #[test]
    fn the_svg_has_the_figure_s_primitives() {
        let speed: Vec<f64> = (0..30).map(|i| 0.2 * i as f64).collect();
        let branches: Vec<Branch> = (1..=3)
            .map(|mode| Branch {
                mode,
                speed: speed.clone(),
                damping: speed.iter().map(|u| 0.03 * (u - mode as f64)).collect(),
                frequency: speed.iter().map(|u| mode as f64 - 0.05 * u).collect(),
                converged: Vec::new(),
            })
            .collect();
        let f = FlutterPoint::crossing(1.0, 0.95, 1);
        let main = Curves::sweep(&branches, Some(&f));
        let wing = Curves::sweep(&branches, Some(&f));
        let overlays = Overlays { section: None, wing_alone: Some(wing), ..Overlays::default() };
        let fig = ug_uw_figure(&main, &overlays, 1000.0, 460.0, Some("a & b <c>"));
        same_primitives(&fig);
        let svg = to_svg(&fig);
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"460\""));
        assert!(svg.contains(">a &amp; b &lt;c&gt;</text>"));
        // Subscripts: lowered and smaller, the rest raised back.
        assert!(
            svg.contains(r#">U<tspan font-size="8.64" dy="3.6">F</tspan><tspan dy="-3.6"> = 1.000</tspan></text>"#),
            "{svg}"
        );
        let corners: Vec<f64> = (0..5)
            .flat_map(|i| {
                let x = i as f64;
                [x, 0.0, 0.0, x + 1.0, 0.0, 0.0, x + 1.0, 1.0, 0.1, x, 1.0, 0.1]
            })
            .collect();
        same_primitives(&mesh_figure(&corners, &[0, 0, 1, 2, 2], &MeshMarks::default(), 600.0, 300.0, "mesh"));
    }

    /// The document parsed as XML: an `<svg>` root in the SVG namespace whose viewBox is
    /// its size, and every `clip-path` reference to a defined `<clipPath>`.
    fn parse(svg: &str) -> roxmltree::Document<'_> {
        let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not well-formed: {e}\n{svg}"));
        let root = doc.root_element();
        assert_eq!((root.tag_name().name(), root.tag_name().namespace()), ("svg", Some("http://www.w3.org/2000/svg")));
        let (w, h) = (root.attribute("width").expect("width"), root.attribute("height").expect("height"));
        assert_eq!(root.attribute("viewBox"), Some(format!("0 0 {w} {h}").as_str()));
        let clips: Vec<&str> =
            doc.descendants().filter(|n| n.has_tag_name("clipPath")).filter_map(|n| n.attribute("id")).collect();
        for n in doc.descendants() {
            if let Some(c) = n.attribute("clip-path") {
                assert!(clips.iter().any(|id| c == format!("url(#{id})")), "{c} is not defined");
            }
        }
        doc
    }

    /// The texts of the document, each with its subscripts' `<tspan>`s run together.
    fn texts(doc: &roxmltree::Document) -> Vec<String> {
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.descendants().filter(|d| d.is_text()).filter_map(|d| d.text()).collect())
            .collect()
    }

    #[test]
    fn the_graphs_parse_with_a_curve_per_branch_the_flutter_marker_and_the_axis_labels() {
        let speed: Vec<f64> = (0..30).map(|i| 0.2 * i as f64).collect();
        let branches: Vec<Branch> = (1..=3)
            .map(|mode| Branch {
                mode,
                speed: speed.clone(),
                damping: speed.iter().map(|u| 0.03 * (u - mode as f64)).collect(),
                frequency: speed.iter().map(|u| mode as f64 - 0.05 * u).collect(),
                converged: Vec::new(),
            })
            .collect();
        let f = FlutterPoint::crossing(1.0, 0.95, 1);
        let freqs = [0.4, 1.0, 2.5];
        let main = Curves::sweep(&branches, Some(&f)).with_frequencies(&freqs);
        let title = r#"a & b <c> "d""#;
        let svg = to_svg(&ug_uw_figure(&main, &Overlays::default(), 1000.0, 460.0, Some(title)));
        let doc = parse(&svg);
        let lines = |colour: &str| {
            doc.descendants()
                .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(colour))
                .filter(|n| n.attribute("stroke-width") == Some("2.2"))
                .count()
        };
        // Each branch in its colour: a curve in each graph and the legend's sample.
        for i in 0..branches.len() {
            assert_eq!(lines(crate::render::plot::colour(i)), 3, "branch {}", i + 1);
        }
        assert_eq!(lines(crate::render::plot::colour(branches.len())), 0);
        // The flutter point: a circle in each graph and one in the legend, labelled.
        assert_eq!(doc.descendants().filter(|n| n.has_tag_name("circle")).count(), 3);
        let t = texts(&doc);
        let has = |s: &str| t.iter().filter(|x| *x == s).count();
        assert_eq!(has("UF = 1.000"), 1, "{t:?}");
        assert_eq!(has("UF = 1.000, ωF = 0.950"), 1);
        assert_eq!(has("flutter point"), 1);
        // Axis labels (both graphs share the speed axis), titles, legend, the sheet's title.
        assert_eq!(has("U / (b ωθ)"), 2);
        assert_eq!(has("g = Re λ / ωθ"), 1);
        assert_eq!(has("ω / ωθ = Im λ / ωθ"), 1);
        assert_eq!(has("U-g: damping") + has("U-ω: frequency"), 2);
        for (mode, w0) in [(1, "0.400"), (2, "1.000"), (3, "2.500")] {
            assert_eq!(has(&format!("branch {mode} (ω0 = {w0})")), 1, "{t:?}");
        }
        assert_eq!(has(title), 1, "the title, escaped and read back: {t:?}");
        // Without a crossing: no marker, no label.
        let svg = to_svg(&ug_uw_figure(&Curves::sweep(&branches, None), &Overlays::default(), 600.0, 500.0, None));
        let doc = parse(&svg);
        assert_eq!(doc.descendants().filter(|n| n.has_tag_name("circle")).count(), 0);
        assert!(!texts(&doc).iter().any(|t| t.starts_with("UF") || t == "flutter point"));
    }

    #[test]
    fn the_mesh_parses_with_a_polygon_a_panel_the_legend_and_the_triad() {
        let corners: Vec<f64> = (0..5)
            .flat_map(|i| {
                let x = i as f64;
                [x, 0.0, 0.0, x + 1.0, 0.0, 0.0, x + 1.0, 1.0, 0.1, x, 1.0, 0.1]
            })
            .collect();
        let svg = to_svg(&mesh_figure(&corners, &[0, 0, 1, 2, 2], &MeshMarks::default(), 600.0, 300.0, "wing & body"));
        let doc = parse(&svg);
        assert_eq!(doc.descendants().filter(|n| n.has_tag_name("polygon")).count(), 5);
        let t = texts(&doc);
        for s in ["wing & body", "wing (2)", "tip cap (1)", "body (2)", "x", "y", "z"] {
            assert!(t.iter().any(|x| x == s), "{s:?} not in {t:?}");
        }
        // An empty figure is still a document: the white sheet alone.
        let svg = to_svg(&Figure::new(10.0, 10.0));
        let doc = parse(&svg);
        assert_eq!(doc.root_element().children().filter(|n| n.is_element()).count(), 1);
    }

    #[test]
    fn numbers_and_paint() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(0.126), "0.13");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.5), "12.5");
        let s = Stroke::solid("#123456", 1.5).dashed(&[7.0, 4.0]).alpha(0.5);
        assert_eq!(
            stroke(Some(&s)),
            r##" stroke="#123456" stroke-width="1.5" stroke-dasharray="7 4" stroke-opacity="0.5""##
        );
        assert_eq!(fill(None), r#" fill="none""#);
        // An unbalanced end of clip is ignored; an open clip is closed.
        let mut fig = Figure::new(10.0, 10.0);
        fig.push(Primitive::EndClip);
        fig.push(Primitive::BeginClip([0.0, 0.0, 5.0, 5.0]));
        let svg = to_svg(&fig);
        assert_eq!(svg.matches("<g ").count(), 1);
        assert_eq!(svg.matches("</g>").count(), 1);
    }
}
