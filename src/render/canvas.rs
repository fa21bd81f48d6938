//! The canvas back end (wasm32 only): a [`Figure`] painted on a `<canvas>` through
//! web-sys, and the page's `drawPlots` and `drawMesh`, which only read their input, build
//! the figure and paint it.
//!
//! The canvas's backing store is sized to its CSS size times `devicePixelRatio` (sharp on
//! HiDPI screens) and the figure is drawn in CSS pixels; the page calls the functions
//! again on resize. Bad input is an `Error`, never a panic.

use std::cell::RefCell;

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::figure::{Anchor, Figure, Primitive, Shape, Stroke, Text, FONT, SUB_DROP, SUB_SCALE};
use super::graphs::{plan, ug_uw_figure, Curve, Curves, Kind, Mark, Overlays, Selected};
use super::mesh::mesh_figure;
use crate::aeroelastic::flutter::Branch;

fn err(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// The 2-D context of `canvas` with its backing store sized for the screen and the
/// transform set to CSS pixels; returns it with the CSS width and height to draw in.
fn prepare(canvas: &HtmlCanvasElement, caller: &str) -> Result<(CanvasRenderingContext2d, f64, f64), JsValue> {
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
        .ok_or_else(|| err(&format!("{caller}: the canvas has no 2-D context")))?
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

#[derive(Deserialize, Clone, Copy)]
struct PointData {
    speed: f64,
    frequency: f64,
}

/// The parts of a `BemromAnalysis` (or `BemromSectionResult`) the graphs need; other
/// fields are ignored.
#[derive(Deserialize, Default)]
#[serde(default)]
struct CurvesData {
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

impl CurvesData {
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

#[derive(Deserialize, Default)]
#[serde(default)]
struct OverlaysData {
    section: Option<CurvesData>,
    #[serde(rename = "wingAlone")]
    wing_alone: Option<CurvesData>,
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

/// Draws the U-g and U-ω graphs of `analysis` (what `analyze` returns) on `canvas`:
/// side by side when the canvas is wide, stacked otherwise, one colour per structural
/// branch with a legend, the zero-damping line and the flutter point. `overlays`
/// (`{section, wingAlone}`, both optional) are drawn dashed and lighter; `graphs:
/// "damping"` in it draws the U-g graph alone, across the canvas.
#[wasm_bindgen(js_name = drawPlots)]
pub fn draw_plots(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromAnalysis")] analysis: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromOverlays | undefined")] overlays: JsValue,
) -> Result<(), JsValue> {
    let main: CurvesData = serde_wasm_bindgen::from_value(analysis)
        .map_err(|e| err(&format!("drawPlots: not an analysis result: {e}")))?;
    let overlays: OverlaysData = if overlays.is_undefined() || overlays.is_null() {
        OverlaysData::default()
    } else {
        serde_wasm_bindgen::from_value(overlays).map_err(|e| err(&format!("drawPlots: bad overlays: {e}")))?
    };
    let (ctx, w, h) = prepare(canvas, "drawPlots")?;
    let view = Overlays {
        section: overlays.section.as_ref().map(|s| s.curves()),
        wing_alone: overlays.wing_alone.as_ref().map(|s| s.curves()),
        damping_only: overlays.graphs == Some(GraphsChoice::Damping),
        speed_axis: overlays.reference.as_ref().and_then(crate::render::graphs::SpeedAxis::tas),
    };
    let mut curves = main.curves();
    curves.selected = overlays
        .selected
        .filter(|r| r.speed.is_finite() && r.damping.is_finite() && r.frequency.is_finite())
        .map(|r| Selected { speed: r.speed, damping: r.damping, frequency: r.frequency });
    let fig = ug_uw_figure(&curves, &view, w, h, None);
    paint(&ctx, &fig);
    // What was painted, for lastPlotsFigure: the frames are the plan the figure was laid
    // out by (none when there was nothing to draw).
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
    LAST_PLOTS.with(|l| {
        *l.borrow_mut() = Some(Drawn { width: fig.width, height: fig.height, scale, frames, items: fig.items })
    });
    Ok(())
}

/// One graph of the last drawn figure: which, where (CSS pixels) and its data ranges.
#[derive(Serialize)]
struct DrawnFrame {
    graph: &'static str,
    rect: [f64; 4],
    x: [f64; 2],
    y: [f64; 2],
}

/// The figure [`draw_plots`] painted last, with the canvas's scale and the graphs' frames.
#[derive(Serialize)]
struct Drawn {
    width: f64,
    height: f64,
    scale: f64,
    frames: Vec<DrawnFrame>,
    items: Vec<Primitive>,
}

thread_local! {
    static LAST_PLOTS: RefCell<Option<Drawn>> = const { RefCell::new(None) };
}

/// The figure `drawPlots` painted last, for tests and debugging (the page's end-to-end
/// test reads back what the graphs show): `{width, height}` of the sheet in CSS pixels,
/// `scale` (backing-store pixels a CSS pixel: devicePixelRatio), `frames` (each graph's
/// `{graph: "damping" | "frequency", rect: [left, top, width, height], x: [lo, hi], y:
/// [lo, hi]}`: a value v across is at left + (v − lo)/(hi − lo)·width) and `items`, the
/// primitives in paint order as `{kind, data}` (see `render::figure::Primitive`); null
/// before the first draw.
#[wasm_bindgen(js_name = lastPlotsFigure, unchecked_return_type = "BemromDrawnFigure | null")]
pub fn last_plots_figure() -> Result<JsValue, JsValue> {
    LAST_PLOTS.with(|l| match &*l.borrow() {
        Some(d) => serde_wasm_bindgen::to_value(d).map_err(|e| err(&format!("lastPlotsFigure: {e}"))),
        None => Ok(JsValue::NULL),
    })
}

/// Draws the panels of `mesh` (what `meshPanels` returns) on `canvas` in an oblique
/// view from upstream, above and the tip side (so the tip cap shows): filled, shaded by
/// their normal, far panels first (painter's order), coloured by component, with a legend
/// and an axis triad.
#[wasm_bindgen(js_name = drawMesh)]
pub fn draw_mesh(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromMeshPanels")] mesh: JsValue,
) -> Result<(), JsValue> {
    let get = |k: &str| js_sys::Reflect::get(&mesh, &JsValue::from_str(k));
    let corners = get("corners")?
        .dyn_into::<js_sys::Float64Array>()
        .map_err(|_| err("drawMesh: `corners` is not a Float64Array (pass what meshPanels returns)"))?
        .to_vec();
    let components = get("components")?
        .dyn_into::<js_sys::Uint8Array>()
        .map_err(|_| err("drawMesh: `components` is not a Uint8Array (pass what meshPanels returns)"))?
        .to_vec();
    let n = corners.len() / 12;
    if corners.len() != 12 * n || components.len() != n || corners.iter().any(|v| !v.is_finite()) {
        return Err(err("drawMesh: corners must hold 12 finite numbers per panel, one component per panel"));
    }
    let (ctx, w, h) = prepare(canvas, "drawMesh")?;
    paint(&ctx, &mesh_figure(&corners, &components, w, h, ""));
    Ok(())
}

/// A `Float64Array` property of a JS object, by name, for `caller`'s error.
fn f64_array(obj: &JsValue, key: &str, caller: &str) -> Result<Vec<f64>, JsValue> {
    js_sys::Reflect::get(obj, &JsValue::from_str(key))?
        .dyn_into::<js_sys::Float64Array>()
        .map(|a| a.to_vec())
        .map_err(|_| err(&format!("{caller}: `{key}` is not a Float64Array (pass what Model.root returns)")))
}

/// A root as `Model.root` returns it, read back.
fn root_from_js(root: &JsValue, caller: &str) -> Result<crate::aeroelastic::mode_shape::RootMode, JsValue> {
    use crate::aeroelastic::mode_shape::{RootMode, SectionMode};
    #[derive(Deserialize)]
    struct Light {
        speed: f64,
        branch: usize,
        eigenvalue: [f64; 2],
        q: Vec<[f64; 2]>,
        tip: SectionMode,
        section: SectionMode,
    }
    let l: Light = serde_wasm_bindgen::from_value(root.clone())
        .map_err(|e| err(&format!("{caller}: not a root of Model.root: {e}")))?;
    Ok(RootMode {
        speed: l.speed,
        branch: l.branch,
        eigenvalue: l.eigenvalue,
        q: l.q,
        tip: l.tip,
        section: l.section,
        scale: faer::c64::new(1.0, 0.0),
        displacement_re: f64_array(root, "displacement_re", caller)?,
        displacement_im: f64_array(root, "displacement_im", caller)?,
        cp_re: f64_array(root, "cp_re", caller)?,
        cp_im: f64_array(root, "cp_im", caller)?,
    })
}

/// A number option of an options object, or its default; an error names the option.
fn option(options: &JsValue, key: &str, default: f64, caller: &str) -> Result<f64, JsValue> {
    if options.is_undefined() || options.is_null() {
        return Ok(default);
    }
    let v = js_sys::Reflect::get(options, &JsValue::from_str(key))?;
    if v.is_undefined() {
        return Ok(default);
    }
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| err(&format!("{caller}: option `{key}` must be a finite number")))
}

/// Draws the root `root` (what `Model.root` returns) on the panels of `mesh` (what
/// `meshPanels` returns for the same configuration) at `options.phase` (rad, default 0)
/// and display `options.scale` (b for the largest displacement, default 0.3): the
/// deformed wing coloured by ΔC_p (`options.colour`: "amplitude", "real" or
/// "imaginary") with its colour bar, over the undeformed wing ghosted.
#[wasm_bindgen(js_name = drawMode)]
pub fn draw_mode(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromMeshPanels")] mesh: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromRoot")] root: JsValue,
    #[wasm_bindgen(
        unchecked_param_type = "{ phase?: number; scale?: number; colour?: \"amplitude\" | \"real\" | \"imaginary\" } | undefined"
    )]
    options: JsValue,
) -> Result<(), JsValue> {
    let corners = f64_array(&mesh, "corners", "drawMode")?;
    let components = js_sys::Reflect::get(&mesh, &JsValue::from_str("components"))?
        .dyn_into::<js_sys::Uint8Array>()
        .map_err(|_| err("drawMode: `components` is not a Uint8Array (pass what meshPanels returns)"))?
        .to_vec();
    let root = root_from_js(&root, "drawMode")?;
    if root.displacement_re.len() != corners.len() || components.len() * 12 != corners.len() {
        return Err(err("drawMode: the root and the mesh are of different configurations (panel counts differ)"));
    }
    let phase = option(&options, "phase", 0.0, "drawMode")?;
    let scale = option(&options, "scale", 0.3, "drawMode")?;
    let colour = match (!options.is_undefined() && !options.is_null())
        .then(|| js_sys::Reflect::get(&options, &JsValue::from_str("colour")).ok())
        .flatten()
        .and_then(|v| v.as_string())
    {
        None => crate::render::ColourBy::Amplitude,
        Some(name) => crate::render::ColourBy::parse(&name)
            .ok_or_else(|| err("drawMode: option `colour` must be \"amplitude\", \"real\" or \"imaginary\""))?,
    };
    let (ctx, w, h) = prepare(canvas, "drawMode")?;
    paint(&ctx, &crate::render::mode_figure(&corners, &components, &root, phase, scale, colour, w, h));
    Ok(())
}

/// Draws a section of `root` plunging and pitching in 2-D at `options.phase`: the tip
/// (or, with `options.section: true`, the root's asked station), thickness ratio
/// `options.thickness` (default 0.12), elastic axis at `options.elastic_axis` (x in b
/// from the leading edge, default 0.8), display `options.scale` (default 0.3), with the
/// amplitudes and the phase of twist relative to plunge.
#[wasm_bindgen(js_name = drawSection)]
pub fn draw_section(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromRoot")] root: JsValue,
    #[wasm_bindgen(
        unchecked_param_type = "{ phase?: number; scale?: number; thickness?: number; elastic_axis?: number; section?: boolean } | undefined"
    )]
    options: JsValue,
) -> Result<(), JsValue> {
    let root = root_from_js(&root, "drawSection")?;
    let phase = option(&options, "phase", 0.0, "drawSection")?;
    let scale = option(&options, "scale", 0.3, "drawSection")?;
    let t = option(&options, "thickness", 0.12, "drawSection")?;
    let x_ea = option(&options, "elastic_axis", 0.8, "drawSection")?;
    let which = (!options.is_undefined() && !options.is_null())
        && js_sys::Reflect::get(&options, &JsValue::from_str("section")).map(|v| v.is_truthy()).unwrap_or(false);
    let s = if which { root.section } else { root.tip };
    let (ctx, w, h) = prepare(canvas, "drawSection")?;
    paint(&ctx, &crate::render::section_figure(&s, t, x_ea, phase, scale, w, h));
    Ok(())
}

/// Draws a free response (what `Model.timeResponse` returns): the tip deflection and
/// twist against time with the least-stable root's envelope.
#[wasm_bindgen(js_name = drawTimeResponse)]
pub fn draw_time_response(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromTimeResponse")] response: JsValue,
) -> Result<(), JsValue> {
    let r: crate::aeroelastic::time_response::TimeResponse = serde_wasm_bindgen::from_value(response)
        .map_err(|e| err(&format!("drawTimeResponse: not a time response: {e}")))?;
    if r.time.len() != r.tip_deflection.len() || r.time.len() != r.tip_twist.len() {
        return Err(err("drawTimeResponse: time, tip_deflection and tip_twist differ in length"));
    }
    let (ctx, w, h) = prepare(canvas, "drawTimeResponse")?;
    paint(&ctx, &crate::render::time_response_figure(&r, w, h, None));
    Ok(())
}

/// Draws a parameter study (what `studyResult` returns): U_F and U_D, and ω_F, against
/// the field, one curve a series value, the current value and the branch switches
/// marked; the CLI's `study --svg` figure.
#[wasm_bindgen(js_name = drawStudy)]
pub fn draw_study(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromStudyResult")] result: JsValue,
) -> Result<(), JsValue> {
    let r: crate::study::StudyResult =
        serde_wasm_bindgen::from_value(result).map_err(|e| err(&format!("drawStudy: not a study result: {e}")))?;
    let (ctx, w, h) = prepare(canvas, "drawStudy")?;
    paint(&ctx, &crate::render::study_figure(&r, w, h, None));
    Ok(())
}
