//! The canvas back end (wasm32 only): a [`Figure`] painted on a `<canvas>` through
//! web-sys ([`draw`]), and the U-g and U-ω graphs of an analysis as the JS API's
//! `drawPlots` reads it ([`plots`]). The binding (`crate::wasm`) converts the arguments
//! and calls these.
//!
//! The canvas's backing store is sized to its CSS size times `devicePixelRatio` (sharp on
//! HiDPI screens) and the figure is drawn in CSS pixels; the page calls the functions
//! again on resize. Bad input is an `Error`, never a panic.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::figure::{Anchor, Figure, Primitive, Shape, Stroke, Text, FONT, SUB_DROP, SUB_SCALE};
use super::graphs::{plan, ug_uw_figure, Curve, Curves, Kind, Mark, Overlays, Selected};
use super::mode::{mode_figure, section_figure, time_response_figure, ColourBy, SectionFlap};
use crate::aeroelastic::flutter::Branch;
use crate::aeroelastic::mode_shape::{RootMode, SectionMode};
use crate::aeroelastic::time_response::TimeResponse;

fn err(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// The 2-D context of `canvas` with its backing store sized for the screen and the
/// transform set to CSS pixels; returns it with the CSS width and height to draw in.
fn prepare(canvas: &HtmlCanvasElement) -> Result<(CanvasRenderingContext2d, f64, f64), JsValue> {
    let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).filter(|d| d.is_finite() && *d > 0.0).unwrap_or(1.0);
    let (mut w, mut h) = (canvas.client_width() as f64, canvas.client_height() as f64);
    if w <= 0.0 || h <= 0.0 {
        // Not laid out (hidden): draw at the size its attributes give.
        w = canvas.width().max(1) as f64;
        h = canvas.height().max(1) as f64;
    } else {
        // Only when the size changed: setting either (even to its value) discards the
        // backing store and the context's state, and `paint` covers the whole canvas
        // and sets every state it uses anyway.
        let (bw, bh) = ((w * dpr).round() as u32, (h * dpr).round() as u32);
        if canvas.width() != bw {
            canvas.set_width(bw);
        }
        if canvas.height() != bh {
            canvas.set_height(bh);
        }
    }
    let scale = canvas.width() as f64 / w;
    let ctx = canvas
        .get_context("2d")?
        .ok_or_else(|| err("the canvas has no 2-D context"))?
        .dyn_into::<CanvasRenderingContext2d>()?;
    ctx.set_transform(scale, 0.0, 0.0, scale, 0.0, 0.0)?;
    Ok((ctx, w, h))
}

fn font(ctx: &CanvasRenderingContext2d, size: f64, bold: bool) {
    ctx.set_font(&format!("{}{size:.1}px {FONT}", if bold { "600 " } else { "" }));
}

fn set_stroke(ctx: &CanvasRenderingContext2d, s: &Stroke) {
    ctx.set_stroke_style_str(&s.colour);
    ctx.set_line_width(s.width);
    ctx.set_global_alpha(s.opacity);
    let dash = js_sys::Array::new();
    for d in &s.dash {
        dash.push(&JsValue::from_f64(*d));
    }
    let _ = ctx.set_line_dash(&dash);
}

fn path(ctx: &CanvasRenderingContext2d, points: &[[f64; 2]]) {
    ctx.begin_path();
    for (k, [x, y]) in points.iter().enumerate() {
        if k == 0 {
            ctx.move_to(*x, *y);
        } else {
            ctx.line_to(*x, *y);
        }
    }
}

/// A text with its subscripts, aligned by the canvas's own measure (each span measured
/// once: a figure has dozens of texts, and every call crosses into JavaScript).
fn text(ctx: &CanvasRenderingContext2d, t: &Text) {
    let size = |sub: bool| if sub { SUB_SCALE * t.size } else { t.size };
    let widths: Vec<f64> = t
        .spans
        .iter()
        .map(|s| {
            font(ctx, size(s.sub), t.bold);
            ctx.measure_text(&s.text).map(|m| m.width()).unwrap_or(0.0)
        })
        .collect();
    let width: f64 = widths.iter().sum();
    ctx.save();
    let _ = ctx.translate(t.x, t.y);
    if t.rotate != 0.0 {
        let _ = ctx.rotate(t.rotate.to_radians());
    }
    let mut x = match t.anchor {
        Anchor::Start => 0.0,
        Anchor::Middle => -0.5 * width,
        Anchor::End => -width,
    };
    ctx.set_fill_style_str(&t.colour);
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    for (s, w) in t.spans.iter().zip(&widths) {
        // The last span measured left the font set for a single-span text.
        if t.spans.len() > 1 {
            font(ctx, size(s.sub), t.bold);
        }
        let _ = ctx.fill_text(&s.text, x, if s.sub { SUB_DROP * t.size } else { 0.0 });
        x += w;
    }
    ctx.restore();
}

/// Paints `fig` on `ctx` (in CSS pixels) over a white background.
pub fn paint(ctx: &CanvasRenderingContext2d, fig: &Figure) {
    ctx.set_global_alpha(1.0);
    ctx.set_fill_style_str("#fff");
    ctx.fill_rect(0.0, 0.0, fig.width, fig.height);
    let mut clips = 0usize;
    for p in &fig.items {
        match p {
            Primitive::Polyline { points, stroke } => {
                set_stroke(ctx, stroke);
                path(ctx, points);
                ctx.stroke();
            }
            Primitive::Polygon { points, fill, stroke } => {
                path(ctx, points);
                ctx.close_path();
                ctx.set_global_alpha(fill.opacity);
                ctx.set_fill_style_str(&fill.colour);
                ctx.fill();
                if let Some(s) = stroke {
                    set_stroke(ctx, s);
                    ctx.stroke();
                }
            }
            Primitive::Rect { rect: [x, y, w, h], fill, stroke } => {
                if let Some(f) = fill {
                    ctx.set_global_alpha(f.opacity);
                    ctx.set_fill_style_str(&f.colour);
                    ctx.fill_rect(*x, *y, *w, *h);
                }
                if let Some(s) = stroke {
                    set_stroke(ctx, s);
                    ctx.stroke_rect(*x, *y, *w, *h);
                }
            }
            Primitive::Marker { x, y, shape, size } => {
                match shape {
                    Shape::Circle => {
                        ctx.begin_path();
                        let _ = ctx.arc(*x, *y, *size, 0.0, std::f64::consts::TAU);
                    }
                    Shape::Diamond => {
                        path(ctx, &[[*x, y - size], [x + size, *y], [*x, y + size], [x - size, *y]]);
                        ctx.close_path();
                    }
                }
                ctx.set_global_alpha(1.0);
                ctx.set_fill_style_str("#fff");
                ctx.fill();
                set_stroke(ctx, &Stroke::solid("#000", 2.0));
                ctx.stroke();
            }
            Primitive::Text(t) => {
                ctx.set_global_alpha(1.0);
                text(ctx, t);
            }
            Primitive::BeginClip([x, y, w, h]) => {
                clips += 1;
                ctx.save();
                ctx.begin_path();
                ctx.rect(*x, *y, *w, *h);
                ctx.clip();
            }
            Primitive::EndClip => {
                if clips > 0 {
                    clips -= 1;
                    ctx.restore();
                }
            }
        }
    }
    for _ in 0..clips {
        ctx.restore();
    }
    ctx.set_global_alpha(1.0);
    let _ = ctx.set_line_dash(&js_sys::Array::new());
}

/// Paints the figure `figure(width, height)` makes for the canvas's CSS size.
pub fn draw(canvas: &HtmlCanvasElement, figure: impl FnOnce(f64, f64) -> Figure) -> Result<(), JsValue> {
    let (ctx, w, h) = prepare(canvas)?;
    paint(&ctx, &figure(w, h));
    Ok(())
}

/// The options of `drawMode` and `drawSection`, each optional: the phase (rad; 0), the
/// display scale (b for the largest motion; 0.3), drawMode's colour ("amplitude", "real"
/// or "imaginary"), drawSection's thickness ratio (0.12), elastic axis (x in b from the
/// leading edge; 0.8) and `section` (true: the root's asked station, not the tip).
#[derive(Deserialize, Default)]
#[serde(default)]
pub struct MotionOptions {
    phase: Option<f64>,
    scale: Option<f64>,
    colour: Option<String>,
    thickness: Option<f64>,
    elastic_axis: Option<f64>,
    /// Whether drawSection draws the asked station's section rather than the tip's.
    pub section: bool,
}

/// Draws `root` on the panels `corners` and `components` (drawMode): the deformed wing
/// coloured by ΔC_p, with its colour bar, over the undeformed wing ghosted.
pub fn mode(
    canvas: &HtmlCanvasElement,
    (corners, components): (&[f64], &[u8]),
    root: &RootMode,
    o: &MotionOptions,
) -> Result<(), JsValue> {
    if root.displacement_re.len() != corners.len() {
        return Err(err("drawMode: the root and the mesh are of different configurations (panel counts differ)"));
    }
    let colour = match o.colour.as_deref() {
        None => ColourBy::Amplitude,
        Some(name) => ColourBy::parse(name)
            .ok_or_else(|| err("drawMode: option `colour` must be \"amplitude\", \"real\" or \"imaginary\""))?,
    };
    let (phase, scale) = (o.phase.unwrap_or(0.0), o.scale.unwrap_or(0.3));
    draw(canvas, |w, h| mode_figure(corners, components, root, phase, scale, colour, w, h))
}

/// Draws the section `s` of a root plunging and pitching in 2-D (drawSection), with the
/// amplitudes and the phase of twist relative to plunge, and on a flap the flap turning
/// about its hinge.
pub fn section(
    canvas: &HtmlCanvasElement,
    s: &SectionMode,
    flap: Option<&SectionFlap>,
    o: &MotionOptions,
) -> Result<(), JsValue> {
    let (phase, scale) = (o.phase.unwrap_or(0.0), o.scale.unwrap_or(0.3));
    let (t, x_ea) = (o.thickness.unwrap_or(0.12), o.elastic_axis.unwrap_or(0.8));
    draw(canvas, |w, h| section_figure(s, flap, t, x_ea, phase, scale, w, h))
}

/// Draws a free response (drawTimeResponse): the tip deflection and twist against time
/// with the least-stable root's envelope.
pub fn time_response(canvas: &HtmlCanvasElement, r: &TimeResponse) -> Result<(), JsValue> {
    if r.time.len() != r.tip_deflection.len() || r.time.len() != r.tip_twist.len() {
        return Err(err("drawTimeResponse: time, tip_deflection and tip_twist differ in length"));
    }
    draw(canvas, |w, h| time_response_figure(r, w, h, None))
}

#[derive(Deserialize, Clone, Copy)]
struct PointData {
    speed: f64,
    frequency: f64,
}

/// The parts of a `BemromAnalysis` (or `BemromSectionResult`) the graphs need; other
/// fields are ignored.
#[derive(Deserialize, Default)]
#[serde(default)]
pub struct PlotData {
    flutter: Option<PointData>,
    /// A `BemromBranch` or a section branch each.
    branches: Vec<Branch>,
    frequencies: Vec<f64>,
    /// An analysis's flutter margin: its V_D is marked.
    margin: Option<MarginData>,
}

#[derive(Deserialize, Clone, Copy)]
struct MarginData {
    design_dive_speed: f64,
}

impl PlotData {
    /// The figure's view of the data (3-D and section branches are numbered alike, by
    /// in-vacuo mode from 1).
    fn curves(&self) -> Curves<'_> {
        Curves {
            branches: self.branches.iter().map(Curve::from).collect(),
            flutter: self.flutter.map(|p| Mark { speed: p.speed, frequency: p.frequency }),
            frequencies: &self.frequencies,
            design_dive_speed: self.margin.map(|m| m.design_dive_speed),
            selected: None,
        }
    }
}

/// What `drawPlots` draws under and over the analysis (`BemromOverlays`).
#[derive(Deserialize, Default)]
#[serde(default)]
pub struct PlotOverlays {
    section: Option<PlotData>,
    #[serde(rename = "wingAlone")]
    wing_alone: Option<PlotData>,
    /// A closed loop's analysis: its `open_loop` (the plant without the feedback law).
    #[serde(rename = "openLoop")]
    open_loop: Option<PlotData>,
    selected: Option<SelectedData>,
    /// `"damping"`: the U-g graph alone; `"both"` (the default) both graphs.
    graphs: Option<GraphsChoice>,
    /// An SI reference (`structureConfig`'s, `siConfig`'s): the speed axis in m/s TAS.
    reference: Option<crate::structure::air::SiReference>,
}

#[derive(Deserialize, Clone, Copy)]
struct SelectedData {
    speed: f64,
    damping: f64,
    frequency: f64,
}

/// Which graphs `drawPlots` draws.
#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum GraphsChoice {
    Both,
    Damping,
}

/// Draws the U-g and U-ω graphs of `data` on `canvas` (side by side when the canvas is
/// wide, stacked otherwise; `overlays` dashed and lighter) and returns what it painted.
pub fn plots(canvas: &HtmlCanvasElement, data: &PlotData, overlays: &PlotOverlays) -> Result<Drawn, JsValue> {
    let (ctx, w, h) = prepare(canvas)?;
    let view = Overlays {
        section: overlays.section.as_ref().map(|s| s.curves()),
        wing_alone: overlays.wing_alone.as_ref().map(|s| s.curves()),
        open_loop: overlays.open_loop.as_ref().map(|s| s.curves()),
        damping_only: overlays.graphs == Some(GraphsChoice::Damping),
        speed_axis: overlays.reference.as_ref().and_then(crate::render::graphs::SpeedAxis::tas),
    };
    let mut curves = data.curves();
    curves.selected = overlays
        .selected
        .filter(|r| r.speed.is_finite() && r.damping.is_finite() && r.frequency.is_finite())
        .map(|r| Selected { speed: r.speed, damping: r.damping, frequency: r.frequency });
    let fig = ug_uw_figure(&curves, &view, w, h, None);
    paint(&ctx, &fig);
    // The frames are the plan the figure was laid out by (none when there was nothing
    // to draw).
    let frames = if curves.branches.is_empty() {
        Vec::new()
    } else {
        plan(&curves, &view, w, h, None)
            .graphs
            .iter()
            .map(|(kind, _, f)| DrawnFrame {
                graph: match kind {
                    Kind::Damping => "damping",
                    Kind::Frequency => "frequency",
                },
                rect: f.rect(),
                x: [f.x.0, f.x.1],
                y: [f.y.0, f.y.1],
            })
            .collect()
    };
    let scale = canvas.width() as f64 / w;
    Ok(Drawn { width: fig.width, height: fig.height, scale, frames, items: fig.items })
}

/// One graph of a drawn figure: which, where (CSS pixels) and its data ranges.
#[derive(Serialize)]
struct DrawnFrame {
    graph: &'static str,
    rect: [f64; 4],
    x: [f64; 2],
    y: [f64; 2],
}

/// What [`plots`] painted: the figure, the canvas's scale (backing-store pixels a CSS
/// pixel) and the graphs' frames (`lastPlotsFigure`).
#[derive(Serialize)]
pub struct Drawn {
    width: f64,
    height: f64,
    scale: f64,
    frames: Vec<DrawnFrame>,
    items: Vec<Primitive>,
}
