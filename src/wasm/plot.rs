//! Canvas drawing for the page: the U-g and U-ω graphs (`drawPlots`) and the panel
//! mesh view (`drawMesh`), through web-sys. Drawing lives in Rust so that the graphs of
//! the page, of the CLI's SVG and of embedding pages share one choice of ticks and
//! colours ([`crate::plot`], tested natively); the core never sees the DOM.
//!
//! Both functions size the canvas's backing store to its CSS size times
//! `devicePixelRatio` (sharp on HiDPI screens) and draw in CSS pixels; the page calls
//! them again on resize. Bad input is an `Error`, never a panic.

use serde::Deserialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::plot::{colour, damping_range, data_range, nice_step, nice_ticks, tick_label};

const FONT: &str = "system-ui, 'Segoe UI', 'DejaVu Sans', 'Liberation Sans', Arial, sans-serif";
const INK: &str = "#222";
const GRID: &str = "#e4e6ea";

/// A branch as drawn: the fields of a `BemromBranch` or a section branch.
#[derive(Deserialize, Default)]
#[serde(default)]
struct Curve {
    mode: usize,
    speed: Vec<f64>,
    damping: Vec<f64>,
    frequency: Vec<f64>,
    /// The typical section's p-k flags: where false the values are only indicative
    /// (no p-k root near the branch), so the line is broken there.
    converged: Vec<bool>,
}

#[derive(Deserialize, Clone, Copy)]
struct Point {
    speed: f64,
    frequency: f64,
}

/// The parts of a `BemromAnalysis` (or `BemromSectionResult`) the graphs need; other
/// fields are ignored.
#[derive(Deserialize, Default)]
#[serde(default)]
struct Curves {
    flutter: Option<Point>,
    branches: Vec<Curve>,
    frequencies: Vec<f64>,
}

#[derive(Deserialize, Default)]
#[serde(default)]
struct Overlays {
    section: Option<Curves>,
    #[serde(rename = "wingAlone")]
    wing_alone: Option<Curves>,
}

fn err(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// The 2-D context of `canvas`, its backing store sized for the screen, cleared to
/// white; returns it with the CSS width and height to draw in.
fn prepare(canvas: &HtmlCanvasElement) -> Result<(CanvasRenderingContext2d, f64, f64), JsValue> {
    let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).filter(|d| d.is_finite() && *d > 0.0).unwrap_or(1.0);
    let (mut w, mut h) = (canvas.client_width() as f64, canvas.client_height() as f64);
    if w <= 0.0 || h <= 0.0 {
        // Not laid out (hidden): draw at the size its attributes give.
        w = canvas.width().max(1) as f64;
        h = canvas.height().max(1) as f64;
    } else {
        canvas.set_width((w * dpr).round() as u32);
        canvas.set_height((h * dpr).round() as u32);
    }
    let scale = canvas.width() as f64 / w;
    let ctx = canvas
        .get_context("2d")?
        .ok_or_else(|| err("drawPlots: the canvas has no 2-D context"))?
        .dyn_into::<CanvasRenderingContext2d>()?;
    ctx.set_transform(scale, 0.0, 0.0, scale, 0.0, 0.0)?;
    ctx.set_fill_style_str("#fff");
    ctx.fill_rect(0.0, 0.0, w, h);
    Ok((ctx, w, h))
}

fn font(ctx: &CanvasRenderingContext2d, size: f64, bold: bool) {
    ctx.set_font(&format!("{}{size:.1}px {FONT}", if bold { "600 " } else { "" }));
}

/// Splits "U_F = 2.7" / "ω_{θ}" into (text, is_subscript) runs: `_x` subscripts one
/// character, `_{...}` a group. Engineers read ω_θ as a subscript, not an underscore.
fn runs(text: &str) -> Vec<(String, bool)> {
    let mut out: Vec<(String, bool)> = Vec::new();
    let mut chars = text.chars().peekable();
    let mut normal = String::new();
    while let Some(c) = chars.next() {
        if c == '_' && chars.peek().is_some() {
            if !normal.is_empty() {
                out.push((std::mem::take(&mut normal), false));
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
            out.push((sub, true));
        } else {
            normal.push(c);
        }
    }
    if !normal.is_empty() {
        out.push((normal, false));
    }
    out
}

#[derive(Clone, Copy, PartialEq)]
enum Align {
    Left,
    Centre,
    Right,
}

fn rich_width(ctx: &CanvasRenderingContext2d, text: &str, size: f64, bold: bool) -> f64 {
    runs(text)
        .iter()
        .map(|(t, sub)| {
            font(ctx, if *sub { 0.72 * size } else { size }, bold);
            ctx.measure_text(t).map(|m| m.width()).unwrap_or(0.0)
        })
        .sum()
}

/// Draws `text` with subscripts, vertically centred on `y`.
fn rich_text(ctx: &CanvasRenderingContext2d, text: &str, x: f64, y: f64, size: f64, align: Align, bold: bool) {
    let width = rich_width(ctx, text, size, bold);
    let mut x = match align {
        Align::Left => x,
        Align::Centre => x - 0.5 * width,
        Align::Right => x - width,
    };
    ctx.set_text_align("left");
    ctx.set_text_baseline("middle");
    for (t, sub) in runs(text) {
        let s = if sub { 0.72 * size } else { size };
        font(ctx, s, bold);
        let _ = ctx.fill_text(&t, x, if sub { y + 0.3 * size } else { y });
        x += ctx.measure_text(&t).map(|m| m.width()).unwrap_or(0.0);
    }
}

/// The typographic minus sign (U+2212) for printed numbers: a hyphen is too short to
/// read as negative at tick-label size.
fn minus(text: &str) -> String {
    text.replace('-', "\u{2212}")
}

fn dash(ctx: &CanvasRenderingContext2d, pattern: &[f64]) {
    let a = js_sys::Array::new();
    for p in pattern {
        a.push(&JsValue::from_f64(*p));
    }
    let _ = ctx.set_line_dash(&a);
}

/// Data-to-screen mapping of one graph.
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: (f64, f64),
    y: (f64, f64),
}

impl Frame {
    fn sx(&self, u: f64) -> f64 {
        self.left + (u - self.x.0) / (self.x.1 - self.x.0) * self.width
    }
    fn sy(&self, v: f64) -> f64 {
        // Clamped far outside the clip so that a huge value cannot upset the rasteriser.
        (self.top + (self.y.1 - v) / (self.y.1 - self.y.0) * self.height)
            .clamp(self.top - 10.0 * self.height, self.top + 11.0 * self.height)
    }
}

/// One polyline per branch; NaN/∞ values break the line.
fn curves(ctx: &CanvasRenderingContext2d, f: &Frame, set: &Curves, pick: fn(&Curve) -> &[f64], width: f64) {
    for (i, b) in set.branches.iter().enumerate() {
        ctx.set_stroke_style_str(colour(i));
        ctx.set_line_width(width);
        ctx.begin_path();
        let mut pen = false;
        for (i, (u, v)) in b.speed.iter().zip(pick(b)).enumerate() {
            if u.is_finite() && v.is_finite() && b.converged.get(i) != Some(&false) {
                if pen {
                    ctx.line_to(f.sx(*u), f.sy(*v));
                } else {
                    ctx.move_to(f.sx(*u), f.sy(*v));
                }
                pen = true;
            } else {
                pen = false;
            }
        }
        ctx.stroke();
    }
}

/// A label in a white box, placed right of and above (x, y), or left of it when it
/// would leave the frame; `below` = Some(k) puts it in the k-th slot under the point
/// instead, so that the overlays' labels stack rather than overlap.
fn callout(ctx: &CanvasRenderingContext2d, f: &Frame, text: &str, x: f64, y: f64, size: f64, below: Option<usize>) {
    let w = rich_width(ctx, text, size, true) + 8.0;
    let h = size + 6.0;
    let bx = if x + 8.0 + w <= f.left + f.width { x + 8.0 } else { x - 8.0 - w };
    let by = match below {
        Some(k) => y + 8.0 + k as f64 * (h + 3.0),
        None => y - 8.0 - h,
    };
    let by = by.clamp(f.top + 2.0, f.top + f.height - h - 2.0);
    ctx.set_fill_style_str("rgba(255,255,255,0.92)");
    ctx.fill_rect(bx, by, w, h);
    ctx.set_stroke_style_str("#999");
    ctx.set_line_width(1.0);
    dash(ctx, &[]);
    ctx.stroke_rect(bx + 0.5, by + 0.5, w - 1.0, h - 1.0);
    ctx.set_fill_style_str(INK);
    rich_text(ctx, text, bx + 4.0, by + 0.5 * h, size, Align::Left, true);
}

fn marker(ctx: &CanvasRenderingContext2d, x: f64, y: f64, diamond: bool) {
    ctx.begin_path();
    if diamond {
        ctx.move_to(x, y - 6.0);
        ctx.line_to(x + 6.0, y);
        ctx.line_to(x, y + 6.0);
        ctx.line_to(x - 6.0, y);
        ctx.close_path();
    } else {
        let _ = ctx.arc(x, y, 5.5, 0.0, std::f64::consts::TAU);
    }
    ctx.set_fill_style_str("#fff");
    ctx.fill();
    ctx.set_stroke_style_str("#000");
    ctx.set_line_width(2.0);
    dash(ctx, &[]);
    ctx.stroke();
}

struct Graph<'a> {
    title: &'a str,
    ylabel: &'a str,
    pick: fn(&Curve) -> &[f64],
    damping: bool,
}

fn draw_graph(ctx: &CanvasRenderingContext2d, f: &Frame, g: &Graph, main: &Curves, overlays: &Overlays) {
    // Grid and ticks: about one tick every 70 px across, 40 px up.
    let xt = ((f.width / 55.0) as usize).clamp(2, 10);
    let yt = ((f.height / 42.0) as usize).clamp(2, 8);
    let xstep = nice_step(f.x.0, f.x.1, xt);
    let ystep = nice_step(f.y.0, f.y.1, yt);
    ctx.set_line_width(1.0);
    dash(ctx, &[]);
    ctx.set_fill_style_str("#444");
    for t in nice_ticks(f.x.0, f.x.1, xt) {
        let x = f.sx(t).round() + 0.5;
        ctx.set_stroke_style_str(GRID);
        ctx.begin_path();
        ctx.move_to(x, f.top);
        ctx.line_to(x, f.top + f.height);
        ctx.stroke();
        ctx.set_stroke_style_str("#555");
        ctx.begin_path();
        ctx.move_to(x, f.top + f.height);
        ctx.line_to(x, f.top + f.height + 4.0);
        ctx.stroke();
        rich_text(ctx, &minus(&tick_label(t, xstep)), x, f.top + f.height + 13.0, 11.0, Align::Centre, false);
    }
    for t in nice_ticks(f.y.0, f.y.1, yt) {
        let y = f.sy(t).round() + 0.5;
        ctx.set_stroke_style_str(GRID);
        ctx.begin_path();
        ctx.move_to(f.left, y);
        ctx.line_to(f.left + f.width, y);
        ctx.stroke();
        ctx.set_stroke_style_str("#555");
        ctx.begin_path();
        ctx.move_to(f.left - 4.0, y);
        ctx.line_to(f.left, y);
        ctx.stroke();
        rich_text(ctx, &minus(&tick_label(t, ystep)), f.left - 6.0, y, 11.0, Align::Right, false);
    }
    // Axis labels and title.
    ctx.set_fill_style_str(INK);
    rich_text(ctx, "U / (b ω_θ)", f.left + 0.5 * f.width, f.top + f.height + 31.0, 12.5, Align::Centre, false);
    ctx.save();
    let _ = ctx.translate(f.left - 44.0, f.top + 0.5 * f.height);
    let _ = ctx.rotate(-std::f64::consts::FRAC_PI_2);
    rich_text(ctx, g.ylabel, 0.0, 0.0, 12.5, Align::Centre, false);
    ctx.restore();
    rich_text(ctx, g.title, f.left, f.top - 12.0, 13.0, Align::Left, true);

    ctx.save();
    ctx.begin_path();
    ctx.rect(f.left, f.top, f.width, f.height);
    ctx.clip();
    if g.damping {
        // The zero-damping line: above it a branch is unstable.
        let y = f.sy(0.0);
        ctx.set_stroke_style_str("#000");
        ctx.set_line_width(1.2);
        ctx.begin_path();
        ctx.move_to(f.left, y);
        ctx.line_to(f.left + f.width, y);
        ctx.stroke();
        ctx.set_fill_style_str("#777");
        rich_text(ctx, "unstable ↑", f.left + f.width - 6.0, y - 9.0, 10.5, Align::Right, false);
        rich_text(ctx, "stable ↓", f.left + f.width - 6.0, y + 9.0, 10.5, Align::Right, false);
    }
    // Overlays first, light and dashed, so the analysis is drawn over them.
    if let Some(w) = &overlays.wing_alone {
        ctx.set_global_alpha(0.55);
        dash(ctx, &[2.0, 3.0]);
        curves(ctx, f, w, g.pick, 1.6);
    }
    if let Some(s) = &overlays.section {
        ctx.set_global_alpha(0.5);
        dash(ctx, &[7.0, 4.0]);
        curves(ctx, f, s, g.pick, 1.6);
    }
    ctx.set_global_alpha(1.0);
    dash(ctx, &[]);
    curves(ctx, f, main, g.pick, 2.2);
    // The flutter speed across the graph, then the points on top.
    if let Some(p) = main.flutter {
        ctx.set_stroke_style_str("rgba(0,0,0,0.45)");
        ctx.set_line_width(1.0);
        dash(ctx, &[3.0, 3.0]);
        ctx.begin_path();
        ctx.move_to(f.sx(p.speed), f.top);
        ctx.line_to(f.sx(p.speed), f.top + f.height);
        ctx.stroke();
        dash(ctx, &[]);
    }
    ctx.restore();
    let at = |p: &Point| (f.sx(p.speed), if g.damping { f.sy(0.0) } else { f.sy(p.frequency) });
    let marked = [(&overlays.section, "2-D"), (&overlays.wing_alone, "wing alone")];
    let marked = marked.iter().filter_map(|(set, name)| set.as_ref().and_then(|s| s.flutter).map(|p| (p, *name)));
    for (slot, (p, name)) in marked.enumerate() {
        let (x, y) = at(&p);
        marker(ctx, x, y, true);
        let text = if g.damping {
            format!("{name} U_F = {:.3}", p.speed)
        } else {
            format!("{name} ω_F = {:.3}", p.frequency)
        };
        callout(ctx, f, &text, x, y, 11.0, Some(slot));
    }
    if let Some(p) = main.flutter {
        let (x, y) = at(&p);
        marker(ctx, x, y, false);
        let text = if g.damping {
            format!("U_F = {:.3}", p.speed)
        } else {
            format!("U_F = {:.3}, ω_F = {:.3}", p.speed, p.frequency)
        };
        callout(ctx, f, &text, x, y, 12.0, None);
    }
    ctx.set_stroke_style_str("#555");
    ctx.set_line_width(1.0);
    dash(ctx, &[]);
    ctx.stroke_rect(f.left + 0.5, f.top + 0.5, f.width - 1.0, f.height - 1.0);
}

/// One legend entry: a line sample (solid, dashed or dotted, or a marker) and its text.
enum Sample {
    Line(&'static str, &'static [f64], f64),
    Grey(&'static [f64]),
    Marker(bool),
}

/// Lays the legend out in rows across `width` and draws it from `top`; returns its height.
fn legend(ctx: &CanvasRenderingContext2d, entries: &[(Sample, String)], left: f64, top: f64, width: f64) -> f64 {
    let row = 20.0;
    let (mut x, mut y) = (left, top + 0.5 * row);
    for (sample, text) in entries {
        let w = 30.0 + rich_width(ctx, text, 12.0, false) + 18.0;
        if x + w > left + width && x > left {
            x = left;
            y += row;
        }
        let line = match sample {
            Sample::Line(c, d, lw) => Some((*c, *d, *lw)),
            Sample::Grey(d) => Some(("#666", *d, 1.6)),
            Sample::Marker(_) => None,
        };
        match (line, sample) {
            (Some((c, d, lw)), _) => {
                ctx.set_stroke_style_str(c);
                ctx.set_line_width(lw);
                dash(ctx, d);
                ctx.begin_path();
                ctx.move_to(x, y);
                ctx.line_to(x + 24.0, y);
                ctx.stroke();
                dash(ctx, &[]);
            }
            (None, Sample::Marker(diamond)) => marker(ctx, x + 12.0, y, *diamond),
            (None, _) => {}
        }
        ctx.set_fill_style_str(INK);
        rich_text(ctx, text, x + 30.0, y, 12.0, Align::Left, false);
        x += w;
    }
    y + 0.5 * row - top
}

/// Draws the U-g and U-ω graphs of `analysis` (what `analyze` returns) on `canvas`:
/// side by side when the canvas is wide, stacked otherwise, one colour per structural
/// branch with a legend, the zero-damping line and the flutter point. `overlays`
/// (`{section, wingAlone}`, both optional) are drawn dashed and lighter.
#[wasm_bindgen(js_name = drawPlots)]
pub fn draw_plots(
    canvas: &HtmlCanvasElement,
    #[wasm_bindgen(unchecked_param_type = "BemromAnalysis")] analysis: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromOverlays | undefined")] overlays: JsValue,
) -> Result<(), JsValue> {
    let main: Curves = serde_wasm_bindgen::from_value(analysis)
        .map_err(|e| err(&format!("drawPlots: not an analysis result: {e}")))?;
    let overlays: Overlays = if overlays.is_undefined() || overlays.is_null() {
        Overlays::default()
    } else {
        serde_wasm_bindgen::from_value(overlays).map_err(|e| err(&format!("drawPlots: bad overlays: {e}")))?
    };
    let (ctx, w, h) = prepare(canvas)?;
    if main.branches.is_empty() {
        ctx.set_fill_style_str("#666");
        rich_text(&ctx, "no branches to draw", 0.5 * w, 0.5 * h, 13.0, Align::Centre, false);
        return Ok(());
    }

    // The legend first, to know the height it takes (it may wrap on narrow canvases).
    let mut entries: Vec<(Sample, String)> = main
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let f0 = b.mode.checked_sub(1).and_then(|m| main.frequencies.get(m));
            let text = match f0 {
                Some(f0) => format!("branch {} (ω_0 = {:.3})", b.mode, f0),
                None => format!("branch {}", b.mode),
            };
            (Sample::Line(colour(i), &[], 2.2), text)
        })
        .collect();
    if overlays.section.is_some() {
        entries.push((Sample::Grey(&[7.0, 4.0]), "2-D typical section (Theodorsen)".into()));
    }
    if overlays.wing_alone.is_some() {
        entries.push((Sample::Grey(&[2.0, 3.0]), "wing alone".into()));
    }
    if main.flutter.is_some() {
        entries.push((Sample::Marker(false), "flutter point".into()));
    }
    let legend_h = {
        // Measure by drawing off-canvas, then draw for real below the graphs.
        ctx.save();
        let h = legend(&ctx, &entries, 0.0, -1e4, w - 70.0);
        ctx.restore();
        h
    };

    let (ml, mr, mt, mb) = (62.0, 14.0, 30.0, 44.0);
    let side_by_side = w >= 720.0;
    let graphs_h = h - legend_h - 10.0;
    let (gw, gh) = if side_by_side { (0.5 * w, graphs_h) } else { (w, 0.5 * graphs_h) };
    let speeds = main.branches.iter().flat_map(|b| b.speed.iter());
    let mut x = data_range(speeds, false, 0.0);
    if x.0 > 0.0 && x.0 < 0.05 * (x.1 - x.0) {
        // A sweep from 0.1 to 5 reads better on an axis from 0.
        x.0 = 0.0;
    }
    let (damp, cut) = damping_range(main.branches.iter().flat_map(|b| b.damping.iter()), 0.06);
    let damp_title = if cut {
        format!("U-g: damping (axis cut at g = {})", minus(&format!("{:.2}", damp.0)))
    } else {
        "U-g: damping".into()
    };
    let freq = data_range(main.branches.iter().flat_map(|b| b.frequency.iter()), true, 0.04);
    let graphs = [
        (Graph { title: &damp_title, ylabel: "g = Re λ / ω_θ", pick: |b| &b.damping, damping: true }, damp),
        (
            Graph {
                title: "U-ω: frequency", ylabel: "ω / ω_θ = Im λ / ω_θ", pick: |b| &b.frequency, damping: false
            },
            freq,
        ),
    ];
    for (i, (g, y)) in graphs.iter().enumerate() {
        let (ox, oy) = if side_by_side { (i as f64 * gw, 0.0) } else { (0.0, i as f64 * gh) };
        let f = Frame {
            left: ox + ml,
            top: oy + mt,
            width: (gw - ml - mr).max(10.0),
            height: (gh - mt - mb).max(10.0),
            x,
            y: *y,
        };
        draw_graph(&ctx, &f, g, &main, &overlays);
    }
    legend(&ctx, &entries, ml, graphs_h + 4.0, w - ml - mr);
    Ok(())
}

/// Draws the panels of `mesh` (what `meshPanels` returns) on `canvas` in an oblique
/// view from upstream, above and the tip side (so the tip cap shows): filled, shaded by their normal, far
/// panels first (painter's order), coloured by component, with a legend and an axis triad.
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
    let (ctx, w, h) = prepare(canvas)?;
    if n == 0 {
        return Ok(());
    }

    // The view: e points from the wing to the viewer; screen up is ẑ's projection,
    // screen right ŷ's (the span runs to the right, the chord recedes upward).
    let norm = |v: [f64; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        [v[0] / l, v[1] / l, v[2] / l]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let reject = |v: [f64; 3], d: [f64; 3]| {
        let k = dot(v, d);
        [v[0] - k * d[0], v[1] - k * d[1], v[2] - k * d[2]]
    };
    let e = norm([-1.0, 0.7, 1.0]);
    let up = norm(reject([0.0, 0.0, 1.0], e));
    let right = norm(reject(reject([0.0, 1.0, 0.0], e), up));
    let light = norm([-0.3, -0.5, 1.0]);
    let project = |p: [f64; 3]| (dot(p, right), dot(p, up));

    let corner =
        |p: usize, c: usize| [corners[12 * p + 3 * c], corners[12 * p + 3 * c + 1], corners[12 * p + 3 * c + 2]];
    // Fit the projected bounding box into the canvas.
    let (mut xlo, mut xhi, mut ylo, mut yhi) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for p in 0..n {
        for c in 0..4 {
            let (x, y) = project(corner(p, c));
            xlo = xlo.min(x);
            xhi = xhi.max(x);
            ylo = ylo.min(y);
            yhi = yhi.max(y);
        }
    }
    let (legend_h, pad) = (22.0, 16.0);
    let scale = ((w - 2.0 * pad) / (xhi - xlo).max(1e-9)).min((h - legend_h - 2.0 * pad) / (yhi - ylo).max(1e-9));
    let ox = 0.5 * (w - scale * (xhi - xlo)) - scale * xlo;
    let oy = legend_h + 0.5 * (h - legend_h + scale * (yhi - ylo)) + scale * ylo;
    let screen = |p: [f64; 3]| {
        let (x, y) = project(p);
        (ox + scale * x, oy - scale * y)
    };

    let mut order: Vec<(f64, usize)> = (0..n)
        .map(|p| {
            let c: [f64; 3] = std::array::from_fn(|k| (0..4).map(|m| corner(p, m)[k]).sum::<f64>() / 4.0);
            (dot(c, e), p)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let base = [[74.0, 127.0, 181.0], [224.0, 123.0, 57.0], [150.0, 150.0, 150.0]];
    let edge = scale > 6.0; // below that the edges would paint the panels black
    for (_, p) in order {
        let (a, b, c, d) = (corner(p, 0), corner(p, 1), corner(p, 2), corner(p, 3));
        let d1 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let d2 = [d[0] - b[0], d[1] - b[1], d[2] - b[2]];
        let nrm = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
        let l = dot(nrm, nrm).sqrt();
        let shade = if l > 0.0 { 0.5 + 0.5 * (dot(nrm, light) / l).abs() } else { 0.75 };
        let rgb = base[(components[p] as usize).min(2)];
        ctx.set_fill_style_str(&format!(
            "rgb({:.0},{:.0},{:.0})",
            rgb[0] * shade + 40.0 * (1.0 - shade),
            rgb[1] * shade + 40.0 * (1.0 - shade),
            rgb[2] * shade + 40.0 * (1.0 - shade)
        ));
        ctx.begin_path();
        for (k, q) in [a, b, c, d].iter().enumerate() {
            let (x, y) = screen(*q);
            if k == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        ctx.close_path();
        ctx.fill();
        if edge {
            ctx.set_stroke_style_str("rgba(20,30,50,0.45)");
            ctx.set_line_width(0.6);
            ctx.stroke();
        }
    }

    // Axis triad in the lower left corner.
    let (tx, ty) = (pad + 18.0, h - pad - 10.0);
    for (v, name) in [([1.0, 0.0, 0.0], "x"), ([0.0, 1.0, 0.0], "y"), ([0.0, 0.0, 1.0], "z")] {
        let (dx, dy) = project(v);
        let (ex, ey) = (tx + 22.0 * dx, ty - 22.0 * dy);
        ctx.set_stroke_style_str("#333");
        ctx.set_line_width(1.4);
        ctx.begin_path();
        ctx.move_to(tx, ty);
        ctx.line_to(ex, ey);
        ctx.stroke();
        ctx.set_fill_style_str("#333");
        rich_text(&ctx, name, tx + 30.0 * dx, ty - 30.0 * dy, 11.0, Align::Centre, false);
    }

    // Legend of the components present.
    let names = ["wing", "tip cap", "body"];
    let mut x = pad;
    for (k, name) in names.iter().enumerate() {
        let count = components.iter().filter(|c| **c as usize == k).count();
        if count == 0 {
            continue;
        }
        let rgb = base[k];
        ctx.set_fill_style_str(&format!("rgb({},{},{})", rgb[0], rgb[1], rgb[2]));
        ctx.fill_rect(x, 6.0, 12.0, 12.0);
        ctx.set_fill_style_str(INK);
        let text = format!("{name} ({count})");
        rich_text(&ctx, &text, x + 17.0, 12.0, 12.0, Align::Left, false);
        x += 30.0 + rich_width(&ctx, &text, 12.0, false);
    }
    Ok(())
}
