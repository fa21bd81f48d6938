//! The WebAssembly binding: a thin layer over the pure core for the page and for
//! documentation pages that embed bemrom as a JavaScript module.
//!
//! Configurations and results cross the boundary as plain JavaScript objects
//! (serde-wasm-bindgen); every [`crate::Error`] becomes a `js_sys::Error` whose message
//! names the parameter and whose `parameter` property holds the field's name, so that
//! the page can mark it. Nothing here panics on bad input.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::analysis::flutter;
use crate::config::Config;
use crate::flutter::{Branch, FlutterPoint};
use crate::Error;

pub use crate::render::canvas::{draw_mesh, draw_plots};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** Panels per surface: a preset or explicit counts. */
export type BemromMesh = "coarse" | "medium" | "paper" | { chordwise: number; spanwise: number };
/** The configuration (every field optional on input; see the README's parameter table). */
export interface BemromConfig {
  sigma?: number; a?: number; x_alpha?: number; mass_ratio?: number; r_alpha?: number;
  aspect_ratio?: number; body_diameter_ratio?: number; thickness_ratio?: number;
  /** The fuselage (D > 0): lengths in chords from the nose. */
  fuselage?: { length?: number; wing_position?: number; nose_length?: number; tail_length?: number };
  mesh?: BemromMesh; spanwise_spacing?: "uniform" | "tip-cosine";
  wake_length?: number; wake_rows?: number; wake_first_row?: number; wake_model?: "linear" | "constant";
  aero_modes?: number; pressure_linearisation?: "steady" | "freestream";
  struct_modes?: number; beam_elements?: number; structural_damping?: number;
  speeds?: { min: number; max: number; count: number };
}
/** A flutter crossing: U_F/(bω_θ), ω_F/ω_θ, k_F and the branch (1 = lowest mode). */
export interface BemromFlutterPoint { speed: number; frequency: number; reduced_frequency: number; branch: number }
/** One structural branch: the U-g (damping = Re λ/ω_θ) and U-ω (frequency = Im λ/ω_θ) data. */
export interface BemromBranch { mode: number; speed: number[]; damping: number[]; frequency: number[] }
/** What analyze returns; timings are [stage, milliseconds] pairs. */
export interface BemromAnalysis {
  flutter: BemromFlutterPoint | null; divergence: number | null; frequencies: number[];
  branches: BemromBranch[]; crossings: BemromFlutterPoint[];
  mesh: { body: number; wake: number; chordwise: number; spanwise: number };
  aero_states: number; timings: [string, number][];
}
/** The 2-D typical section's flutter point; branch 0 is bending-like, 1 torsion-like. */
export interface BemromSectionFlutter { speed: number; frequency: number; reduced_frequency: number; branch: number }
/** One branch of the typical section at the configuration's speeds. `converged` is false
 *  where p-k (Theodorsen) found no root near the branch: those values are indicative. */
export interface BemromSectionBranch { speed: number[]; damping: number[]; frequency: number[]; converged: boolean[] }
/** What typicalSection returns: flutter (null if none up to speeds.max), divergence
 *  U_D/(bω_θ) (null when 1 + 2a ≤ 0), and the two branches, bending-like then torsion-like. */
export interface BemromSectionResult {
  flutter: BemromSectionFlutter | null; divergence: number | null; branches: BemromSectionBranch[];
}
/** What meshPanels returns: 4 corners × (x, y, z) per body panel, in semichords (the
 *  chord is 2, x downstream, y spanwise from the root, z up), and each panel's component
 *  as an index into component_names. */
export interface BemromMeshPanels {
  count: number; corners: Float64Array; components: Uint8Array;
  component_names: ["wing", "tip cap", "body"]; chordwise: number; spanwise: number;
}
/** Curves drawn dashed/lighter under the analysis by drawPlots. */
export interface BemromOverlays {
  /** typicalSection(config, "theodorsen"): the 2-D strip-theory limit. */
  section?: BemromSectionResult | null;
  /** The wing alone (body_diameter_ratio 0) beside a wing-body analysis. */
  wingAlone?: BemromAnalysis | null;
}
"#;

/// Converts a core error to a JavaScript `Error` with a `parameter` property.
fn js_error(e: Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    if let Some(p) = e.parameter() {
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str("parameter"), &JsValue::from_str(p));
    }
    err.into()
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_error(Error::Parse { message: e.to_string() }))
}

/// Reads a configuration object through JSON, so that unknown fields (typos) are refused
/// exactly as in a configuration file (serde-wasm-bindgen reads only the known fields).
fn from_js(config: JsValue) -> Result<Config, JsValue> {
    if config.is_undefined() || config.is_null() {
        return Ok(Config::default());
    }
    let text = js_sys::JSON::stringify(&config)
        .map_err(|_| js_error(Error::Parse { message: "the configuration is not a JSON-compatible object".into() }))?;
    Config::from_json(&String::from(text)).map_err(js_error)
}

/// The default configuration: the paper's case B, wing alone, aspect ratio 2, coarse mesh.
#[wasm_bindgen(js_name = defaultConfig, unchecked_return_type = "BemromConfig")]
pub fn default_config() -> Result<JsValue, JsValue> {
    to_js(&Config::default())
}

/// Validates a (possibly partial) configuration and returns it completed with the
/// defaults; throws an `Error` naming the first invalid field.
#[wasm_bindgen(js_name = validateConfig, unchecked_return_type = "BemromConfig")]
pub fn validate_config(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    cfg.validate().map_err(js_error)?;
    to_js(&cfg)
}

/// What `analyze` returns.
#[derive(Serialize)]
struct Analysis {
    flutter: Option<FlutterPoint>,
    divergence: Option<f64>,
    frequencies: Vec<f64>,
    branches: Vec<Branch>,
    crossings: Vec<FlutterPoint>,
    mesh: MeshSummary,
    aero_states: usize,
    timings: Vec<(String, f64)>,
}

#[derive(Serialize)]
struct MeshSummary {
    body: usize,
    wake: usize,
    chordwise: usize,
    spanwise: usize,
}

/// The whole flutter analysis of a configuration. `on_progress(stage)` is called as
/// each stage starts (mesh, influence, factorise, eigenanalysis, rom, structure,
/// coupling, sweep); `timings` are milliseconds per stage from `performance.now()`
/// where available.
#[wasm_bindgen(unchecked_return_type = "BemromAnalysis")]
pub fn analyze(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "((stage: string) => void) | undefined")] on_progress: Option<
        js_sys::Function,
    >,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    let now = || js_sys::Date::now();
    let mut marks: Vec<(String, f64)> = Vec::new();
    let r = flutter(&cfg, false, &mut |stage| {
        marks.push((stage.to_string(), now()));
        if let Some(f) = &on_progress {
            let _ = f.call1(&JsValue::NULL, &JsValue::from_str(stage));
        }
    })
    .map_err(js_error)?;
    let end = now();
    let timings = marks
        .iter()
        .enumerate()
        .map(|(i, (name, t))| (name.clone(), marks.get(i + 1).map(|m| m.1).unwrap_or(end) - t))
        .collect();
    let (chordwise, spanwise) = cfg.panels();
    to_js(&Analysis {
        flutter: r.sweep.flutter,
        divergence: r.divergence,
        frequencies: r.frequencies,
        branches: r.sweep.branches,
        crossings: r.sweep.crossings,
        mesh: MeshSummary { body: r.panels.0, wake: r.panels.1, chordwise, spanwise },
        aero_states: r.aero_states,
        timings,
    })
}

/// The 2-D typical section of the same Table 1 parameters (`aero`: "theodorsen",
/// "jones" or "steady"), for the page's overlay.
#[wasm_bindgen(js_name = typicalSection, unchecked_return_type = "BemromSectionResult")]
pub fn typical_section(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    aero: &str,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    let kind = crate::typical_section::SectionAero::parse(aero).map_err(js_error)?;
    let r = crate::typical_section::analyze(&cfg, kind, &cfg.speeds.values()).map_err(js_error)?;
    to_js(&r)
}

/// Component codes of [`mesh_panels`], in the order of `component_names`.
fn component_code(c: crate::geometry::Component) -> u8 {
    match c {
        crate::geometry::Component::Wing => 0,
        crate::geometry::Component::TipCap => 1,
        crate::geometry::Component::Body => 2,
    }
}

/// The body panels of a configuration's mesh, for the page's mesh view: corners as a
/// flat `Float64Array` (panel p, corner c, coordinate k at `12p + 3c + k`) and each
/// panel's component (0 wing, 1 tip cap, 2 body) as a `Uint8Array`. Typed arrays
/// because the paper's mesh has 1616 panels: one copy, not 20 000 JS numbers.
#[wasm_bindgen(js_name = meshPanels, unchecked_return_type = "BemromMeshPanels")]
pub fn mesh_panels(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    // The same mesh as the analysis builds (AeroModel::build); from_config validates.
    let mesh = crate::geometry::wing::WingSpec::from_config(&cfg).map_err(js_error)?.mesh();
    let corners: Vec<f64> = mesh.panels.iter().flat_map(|p| p.corners.iter().flat_map(|c| [c.x, c.y, c.z])).collect();
    let components: Vec<u8> = mesh.components.iter().map(|c| component_code(*c)).collect();
    let out = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&out, &JsValue::from_str(k), v).map(|_| ());
    let (chordwise, spanwise) = cfg.panels();
    set("count", &JsValue::from_f64(mesh.panels.len() as f64))?;
    set("corners", &js_sys::Float64Array::from(corners.as_slice()).into())?;
    set("components", &js_sys::Uint8Array::from(components.as_slice()).into())?;
    let names = js_sys::Array::of3(&"wing".into(), &"tip cap".into(), &"body".into());
    set("component_names", &names.into())?;
    set("chordwise", &JsValue::from_f64(chordwise as f64))?;
    set("spanwise", &JsValue::from_f64(spanwise as f64))?;
    Ok(out.into())
}
