//! The backend-neutral figure: a white sheet `width` × `height` CSS pixels and a list of
//! primitives painted in order (later ones on top). Coordinates are CSS pixels, x to the
//! right and y down from the top-left corner, the same for every back end.
//!
//! Text carries a small markup for subscripts (`U_F`, `ω_θ`, `ω_{0}`), parsed once into
//! [`Span`]s, and is centred vertically on its `y`. Widths of text are *estimated* here
//! ([`text_width`], from the advance widths of a common sans-serif) for the layout
//! decisions (legend wrapping, callout boxes, overlap checks); each back end still
//! aligns the text with its own measure.

use serde::Serialize;

/// The font stack of every text.
pub const FONT: &str = "system-ui, 'Segoe UI', 'DejaVu Sans', 'Liberation Sans', Arial, sans-serif";

/// Size of a subscript relative to its text.
pub const SUB_SCALE: f64 = 0.72;
/// Drop of a subscript's centre below the text's centre, relative to the text size.
pub const SUB_DROP: f64 = 0.3;

/// A line's paint: CSS colour (`#rrggbb` or `rgb(r,g,b)`), width, dash pattern (empty =
/// solid) and opacity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stroke {
    /// CSS colour.
    pub colour: String,
    /// Line width in pixels.
    pub width: f64,
    /// Dash and gap lengths in pixels; empty for a solid line.
    pub dash: Vec<f64>,
    /// 0 (invisible) to 1 (opaque).
    pub opacity: f64,
}

impl Stroke {
    /// A solid, opaque line.
    pub fn solid(colour: &str, width: f64) -> Self {
        Stroke { colour: colour.into(), width, dash: Vec::new(), opacity: 1.0 }
    }

    /// The same line with a dash pattern.
    pub fn dashed(mut self, dash: &[f64]) -> Self {
        self.dash = dash.to_vec();
        self
    }

    /// The same line with an opacity.
    pub fn alpha(mut self, opacity: f64) -> Self {
        self.opacity = opacity;
        self
    }
}

/// A fill: CSS colour and opacity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fill {
    /// CSS colour.
    pub colour: String,
    /// 0 (invisible) to 1 (opaque).
    pub opacity: f64,
}

impl Fill {
    /// An opaque fill.
    pub fn solid(colour: &str) -> Self {
        Fill { colour: colour.into(), opacity: 1.0 }
    }
}

/// Horizontal anchor of a text: its start, middle or end is at `x`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Anchor {
    /// The text starts at x.
    Start,
    /// The text is centred on x.
    Middle,
    /// The text ends at x.
    End,
}

/// A run of text, normal or subscript.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Span {
    /// The characters.
    pub text: String,
    /// Drawn smaller and lower.
    pub sub: bool,
}

/// A text: spans, position, size in pixels, anchor, weight, colour and rotation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Text {
    /// Anchor point x.
    pub x: f64,
    /// Vertical centre of the (normal-size) text.
    pub y: f64,
    /// The runs, in order.
    pub spans: Vec<Span>,
    /// Font size in pixels.
    pub size: f64,
    /// Which end of the text is at x.
    pub anchor: Anchor,
    /// Semi-bold (600) rather than normal.
    pub bold: bool,
    /// CSS colour.
    pub colour: String,
    /// Rotation about (x, y) in degrees, clockwise on screen (−90 reads upwards).
    pub rotate: f64,
}

impl Text {
    /// A text from the markup `text` (see [`spans`]), normal weight, not rotated.
    pub fn new(text: &str, x: f64, y: f64, size: f64, anchor: Anchor, colour: &str) -> Self {
        Text { x, y, spans: spans(text), size, anchor, bold: false, colour: colour.into(), rotate: 0.0 }
    }

    /// A text taken literally (an underscore stays an underscore): titles from the user.
    pub fn plain(text: &str, x: f64, y: f64, size: f64, anchor: Anchor, colour: &str) -> Self {
        let spans = vec![Span { text: text.into(), sub: false }];
        Text { x, y, spans, size, anchor, bold: false, colour: colour.into(), rotate: 0.0 }
    }

    /// The same text, semi-bold.
    pub fn bold(mut self) -> Self {
        self.bold = true;
        self
    }

    /// The same text, rotated by `degrees` about its anchor point.
    pub fn rotated(mut self, degrees: f64) -> Self {
        self.rotate = degrees;
        self
    }

    /// The characters without markup.
    pub fn string(&self) -> String {
        self.spans.iter().map(|s| s.text.as_str()).collect()
    }

    /// Estimated width in pixels (see [`text_width`]).
    pub fn width(&self) -> f64 {
        text_width(&self.spans, self.size, self.bold)
    }

    /// Estimated bounding box `[x0, y0, x1, y1]`, rotation included.
    pub fn bounds(&self) -> [f64; 4] {
        let w = self.width();
        let x0 = match self.anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => -0.5 * w,
            Anchor::End => -w,
        };
        let has_sub = self.spans.iter().any(|s| s.sub);
        let (y0, y1) = (-0.5 * self.size, if has_sub { (0.5 + SUB_DROP) * self.size } else { 0.5 * self.size });
        let (c, s) = (self.rotate.to_radians().cos(), self.rotate.to_radians().sin());
        let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        for (u, v) in [(x0, y0), (x0 + w, y0), (x0, y1), (x0 + w, y1)] {
            let (x, y) = (self.x + c * u - s * v, self.y + s * u + c * v);
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
        b
    }
}

/// Shape of a point marker: white inside, black outline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// A circle: the analysis's flutter point.
    Circle,
    /// A diamond: an overlay's flutter point.
    Diamond,
}

/// One thing to paint. Serialised (the page's `lastPlotsFigure`) as `{kind, data}`:
/// `{kind: "polyline", data: {points, stroke}}`, `{kind: "beginclip", data: [x, y, w, h]}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", content = "data", rename_all = "lowercase")]
pub enum Primitive {
    /// An open line through the points.
    Polyline {
        /// The vertices, in order.
        points: Vec<[f64; 2]>,
        /// Its paint.
        stroke: Stroke,
    },
    /// A closed, filled polygon, outlined when `stroke` is given.
    Polygon {
        /// The vertices, in order.
        points: Vec<[f64; 2]>,
        /// Its fill.
        fill: Fill,
        /// Its outline, if any.
        stroke: Option<Stroke>,
    },
    /// An axis-aligned rectangle, filled and/or outlined.
    Rect {
        /// `[x, y, width, height]`.
        rect: [f64; 4],
        /// Its fill, if any.
        fill: Option<Fill>,
        /// Its outline, if any.
        stroke: Option<Stroke>,
    },
    /// A point marker of half-size `size` centred on (x, y).
    Marker {
        /// Centre x.
        x: f64,
        /// Centre y.
        y: f64,
        /// Circle or diamond.
        shape: Shape,
        /// Radius of the circle, half-diagonal of the diamond.
        size: f64,
    },
    /// A text.
    Text(Text),
    /// Everything up to the matching [`Primitive::EndClip`] is clipped to `[x, y, w, h]`.
    BeginClip([f64; 4]),
    /// Ends the innermost clip.
    EndClip,
}

impl Primitive {
    /// The region the primitive paints, `[x0, y0, x1, y1]` (text estimated, line widths
    /// and marker outlines included); `None` for the clip markers.
    pub fn bounds(&self) -> Option<[f64; 4]> {
        let hull = |points: &[[f64; 2]], pad: f64| {
            let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
            for p in points {
                b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
            }
            [b[0] - pad, b[1] - pad, b[2] + pad, b[3] + pad]
        };
        match self {
            Primitive::Polyline { points, stroke } => Some(hull(points, 0.5 * stroke.width)),
            Primitive::Polygon { points, stroke, .. } => {
                Some(hull(points, stroke.as_ref().map(|s| 0.5 * s.width).unwrap_or(0.0)))
            }
            Primitive::Rect { rect: [x, y, w, h], stroke, .. } => {
                let p = stroke.as_ref().map(|s| 0.5 * s.width).unwrap_or(0.0);
                Some([x - p, y - p, x + w + p, y + h + p])
            }
            Primitive::Marker { x, y, size, .. } => {
                Some([x - size - 1.0, y - size - 1.0, x + size + 1.0, y + size + 1.0])
            }
            Primitive::Text(t) => Some(t.bounds()),
            Primitive::BeginClip(_) | Primitive::EndClip => None,
        }
    }
}

/// A picture: its size in CSS pixels, a white background and the primitives in paint order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figure {
    /// Width in CSS pixels.
    pub width: f64,
    /// Height in CSS pixels.
    pub height: f64,
    /// The primitives, painted in order.
    pub items: Vec<Primitive>,
}

impl Figure {
    /// An empty white sheet.
    pub fn new(width: f64, height: f64) -> Self {
        Figure { width, height, items: Vec::new() }
    }

    /// Appends a primitive.
    pub fn push(&mut self, p: Primitive) {
        self.items.push(p);
    }

    /// Appends a line through `points`, unless it has fewer than two.
    pub fn line(&mut self, points: Vec<[f64; 2]>, stroke: Stroke) {
        if points.len() >= 2 {
            self.push(Primitive::Polyline { points, stroke });
        }
    }

    /// Appends a text.
    pub fn text(&mut self, t: Text) {
        self.push(Primitive::Text(t));
    }

    /// The texts, in paint order.
    pub fn texts(&self) -> impl Iterator<Item = &Text> {
        self.items.iter().filter_map(|p| match p {
            Primitive::Text(t) => Some(t),
            _ => None,
        })
    }
}

/// Splits the markup `text` into spans: `_x` makes the one character x a subscript,
/// `_{...}` a group; a trailing `_` is kept. Engineers read ω_θ as a subscript, not an
/// underscore.
pub fn spans(text: &str) -> Vec<Span> {
    let mut out: Vec<Span> = Vec::new();
    let mut chars = text.chars().peekable();
    let mut normal = String::new();
    while let Some(c) = chars.next() {
        if c == '_' && chars.peek().is_some() {
            if !normal.is_empty() {
                out.push(Span { text: std::mem::take(&mut normal), sub: false });
            }
            let mut sub = String::new();
            if chars.peek() == Some(&'{') {
                chars.next();
                for d in chars.by_ref() {
                    if d == '}' {
                        break;
                    }
                    sub.push(d);
                }
            } else if let Some(d) = chars.next() {
                sub.push(d);
            }
            if !sub.is_empty() {
                out.push(Span { text: sub, sub: true });
            }
        } else {
            normal.push(c);
        }
    }
    if !normal.is_empty() {
        out.push(Span { text: normal, sub: false });
    }
    out
}

/// Advance width of a character in ems, for a DejaVu-Sans-like face (the widest of the
/// usual fallbacks, so that boxes sized by it hold the text in any of them).
fn advance(c: char) -> f64 {
    match c {
        ' ' => 0.32,
        '.' | ',' | ':' | ';' | '!' | '|' | '\'' => 0.32,
        'i' | 'j' | 'l' | 'I' | 'J' => 0.29,
        'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '{' | '}' | '/' => 0.4,
        'm' | 'w' | 'M' | 'W' => 0.92,
        '0'..='9' => 0.64,
        'A'..='Z' => 0.72,
        'a'..='z' => 0.61,
        '-' => 0.36,
        '−' | '=' | '+' | '×' | '<' | '>' => 0.84,
        '↑' | '↓' | '→' | '←' => 0.84,
        'θ' | 'ω' | 'λ' | 'σ' | 'α' | 'β' | 'μ' | 'γ' => 0.64,
        _ => 0.7,
    }
}

/// Estimated width in pixels of `spans` at `size` pixels (semi-bold 6 % wider).
pub fn text_width(spans: &[Span], size: f64, bold: bool) -> f64 {
    let w: f64 = spans
        .iter()
        .map(|s| s.text.chars().map(advance).sum::<f64>() * if s.sub { SUB_SCALE * size } else { size })
        .sum();
    if bold {
        1.06 * w
    } else {
        w
    }
}

/// The typographic minus sign (U+2212) for printed numbers: a hyphen is too short to
/// read as negative at tick-label size.
pub fn minus(text: &str) -> String {
    text.replace('-', "\u{2212}")
}

/// The pieces of the polyline through `points` inside the rectangle `[x, y, w, h]`
/// (Liang–Barsky on each segment): a curve that leaves the frame is cut at its edge and
/// resumes where it comes back, so that nothing is painted outside and no coordinate is
/// huge.
pub fn clip_polyline(points: &[[f64; 2]], rect: [f64; 4]) -> Vec<Vec<[f64; 2]>> {
    let [x0, y0, w, h] = rect;
    let (x1, y1) = (x0 + w, y0 + h);
    let inside = |p: [f64; 2]| p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1;
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    let flush = |current: &mut Vec<[f64; 2]>, out: &mut Vec<Vec<[f64; 2]>>| {
        if current.len() >= 2 {
            out.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    if points.len() == 1 && inside(points[0]) {
        return Vec::new();
    }
    for seg in points.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let mut visible = true;
        for (p, q) in [(-dx, a[0] - x0), (dx, x1 - a[0]), (-dy, a[1] - y0), (dy, y1 - a[1])] {
            if p == 0.0 {
                if q < 0.0 {
                    visible = false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if !visible || t0 > t1 {
            flush(&mut current, &mut out);
            continue;
        }
        let pa = [a[0] + t0 * dx, a[1] + t0 * dy];
        let pb = [a[0] + t1 * dx, a[1] + t1 * dy];
        if t0 > 0.0 || current.is_empty() {
            flush(&mut current, &mut out);
            current.push(pa);
        }
        current.push(pb);
        if t1 < 1.0 {
            flush(&mut current, &mut out);
        }
    }
    flush(&mut current, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sp(t: &str, sub: bool) -> Span {
        Span { text: t.into(), sub }
    }

    #[test]
    fn subscripts_parse() {
        assert_eq!(spans("U_F = 2.742"), vec![sp("U", false), sp("F", true), sp(" = 2.742", false)]);
        assert_eq!(spans("ω / ω_θ"), vec![sp("ω / ω", false), sp("θ", true)]);
        assert_eq!(
            spans("branch 1 (ω_{0} = 0.4)"),
            vec![sp("branch 1 (ω", false), sp("0", true), sp(" = 0.4)", false)]
        );
        assert_eq!(spans("k_{F,2}"), vec![sp("k", false), sp("F,2", true)]);
        // A trailing underscore is a character; no markup is plain text.
        assert_eq!(spans("a_"), vec![sp("a_", false)]);
        assert_eq!(spans("flutter point"), vec![sp("flutter point", false)]);
        assert!(spans("").is_empty());
        // Plain text keeps its underscores.
        assert_eq!(Text::plain("mesh_1", 0.0, 0.0, 12.0, Anchor::Start, "#000").string(), "mesh_1");
    }

    #[test]
    fn text_boxes_follow_anchor_and_rotation() {
        let t = Text::new("U_F", 100.0, 50.0, 10.0, Anchor::End, "#000");
        let w = t.width();
        assert!((w - (0.72 * 10.0 + 0.72 * 7.2)).abs() < 1e-12, "{w}");
        let b = t.bounds();
        assert!((b[0] - (100.0 - w)).abs() < 1e-9 && (b[2] - 100.0).abs() < 1e-9);
        assert!((b[1] - 45.0).abs() < 1e-9 && (b[3] - 58.0).abs() < 1e-9, "{b:?}");
        // Rotated −90° about its centre: as tall as it was wide.
        let r = Text::new("abcd", 20.0, 100.0, 10.0, Anchor::Middle, "#000").rotated(-90.0);
        let b = r.bounds();
        assert!(((b[3] - b[1]) - r.width()).abs() < 1e-9 && ((b[2] - b[0]) - 10.0).abs() < 1e-9, "{b:?}");
        assert!((0.5 * (b[1] + b[3]) - 100.0).abs() < 1e-9);
        assert!(text_width(&spans("x"), 10.0, true) > text_width(&spans("x"), 10.0, false));
    }

    #[test]
    fn polylines_are_cut_at_the_frame() {
        let r = [0.0, 0.0, 10.0, 10.0];
        // Entirely inside: unchanged.
        let p = vec![[1.0, 1.0], [5.0, 5.0], [9.0, 2.0]];
        assert_eq!(clip_polyline(&p, r), vec![p.clone()]);
        // Out through the top and back: two pieces ending and starting on the edge.
        let p = vec![[1.0, 5.0], [5.0, -5.0], [9.0, 5.0]];
        let c = clip_polyline(&p, r);
        assert_eq!(c.len(), 2, "{c:?}");
        assert_eq!(c[0], vec![[1.0, 5.0], [3.0, 0.0]]);
        assert_eq!(c[1], vec![[7.0, 0.0], [9.0, 5.0]]);
        // Crossing the frame from outside to outside.
        let c = clip_polyline(&[[-5.0, 5.0], [15.0, 5.0]], r);
        assert_eq!(c, vec![vec![[0.0, 5.0], [10.0, 5.0]]]);
        // Never inside.
        assert!(clip_polyline(&[[-5.0, -5.0], [-1.0, 20.0]], r).is_empty());
        assert!(clip_polyline(&[[1.0, 1.0]], r).is_empty());
        // A huge value is cut, not drawn: every vertex stays in the frame.
        let c = clip_polyline(&[[1.0, 1.0], [2.0, 1e300], [3.0, 2.0]], r);
        assert!(c.iter().flatten().all(|p| p[0] >= 0.0 && p[0] <= 10.0 && p[1] >= 0.0 && p[1] <= 10.0), "{c:?}");
    }
}
