//! The WebAssembly binding: a thin layer over the pure core for the page and for
//! documentation pages that embed bemrom as a JavaScript module.
//!
//! Configurations and results cross the boundary as plain JavaScript objects
//! (serde-wasm-bindgen); every [`crate::error::Error`] becomes a `js_sys::Error` whose message
//! names the parameter and whose `parameter` property holds the field's name, so that
//! the page can mark it. Nothing here panics on bad input.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::aeroelastic::flutter::Branch;
use crate::analysis::flutter;
use crate::config::Config;
use crate::error::Error;

pub use crate::render::canvas::{
    draw_mesh, draw_mode, draw_plots, draw_section, draw_study, draw_time_response, last_plots_figure,
};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** Panels per surface: a preset or explicit counts. */
export type BemromMesh = "auto" | "coarse" | "medium" | "paper" | { chordwise: number; spanwise: number };
/** The configuration (every field optional on input; see the README's parameter table). */
export interface BemromConfig {
  sigma?: number; a?: number; x_alpha?: number; mass_ratio?: number; r_alpha?: number;
  aspect_ratio?: number; body_diameter_ratio?: number; thickness_ratio?: number;
  /** Planform: tip chord / root chord, and the quarter-chord line's sweep in degrees (aft > 0). */
  taper_ratio?: number; sweep_deg?: number;
  /** The fuselage (D > 0): lengths in chords from the nose. */
  fuselage?: { length?: number; wing_position?: number; nose_length?: number; tail_length?: number };
  mesh?: BemromMesh; spanwise_spacing?: "uniform" | "tip-cosine";
  wake_length?: number; wake_rows?: number; wake_first_row?: number; wake_model?: "linear" | "constant";
  aero_modes?: number; pressure_linearisation?: "steady" | "freestream";
  struct_modes?: number; beam_elements?: number; structural_damping?: number;
  /** The beam's tip-to-root ratios of EI, GJ, mass and inertia (1: uniform; linear between). */
  beam_taper?: { ei?: number; gj?: number; mass?: number; inertia?: number };
  speeds?: { min: number; max: number; count: number };
  /** Design dive speed V_D/(bω_θ) for the flutter margin; 0 = none. */
  design_dive_speed?: number;
}
/** The flutter margin: U_F/V_D and whether the wing is free of flutter and divergence up to 1.2 V_D (null: the sweep cannot tell). */
export interface BemromMargin {
  design_dive_speed: number; required: number; ratio: number | null; divergence_ratio: number | null;
  clears: boolean | null; verdict: string;
}
/** A speed in m/s and knots, true and equivalent airspeed; Mach with an altitude. */
export interface BemromSiSpeed { tas: number; eas: number; tas_knots: number; eas_knots: number; mach: number | null }
/** What structureConfig returns as `reference` and siResults takes. */
export interface BemromSiReference {
  semichord: number; omega_theta: number; density: number;
  atmosphere: { altitude: number; temperature: number; pressure: number; density: number; speed_of_sound: number } | null;
}
/** What siResults returns. */
export interface BemromSiResults {
  reference: BemromSiReference; speed_scale: number;
  flutter: { speed: BemromSiSpeed; frequency_hz: number } | null; divergence: BemromSiSpeed | null;
  design_dive_speed: BemromSiSpeed | null; required: BemromSiSpeed | null; frequencies_hz: number[];
}
/** What stateSpace returns: named states [qdot_i; q_i; c_j], inputs Q_i, outputs (tip_deflection, tip_twist, q_i),
 *  A, B, C, D as arrays of rows, and the speed-dependent form A(U) = -(P0 + U P1)^-1 (R0 + U R1 + U^2 R2), B(U) = (P0 + U P1)^-1 E. */
export interface BemromStateSpace {
  speed: number; units: string; states: string[]; inputs: string[]; outputs: string[];
  A: number[][]; B: number[][]; C: number[][]; D: number[][];
  speed_form: { P0: number[][]; P1: number[][]; R0: number[][]; R1: number[][]; R2: number[][]; E: number[][] };
}
/** A flutter crossing: U_F/(bω_θ), ω_F/ω_θ, k_F and the branch (its in-vacuo mode, 1 = the lowest). */
export interface BemromFlutterPoint { speed: number; frequency: number; reduced_frequency: number; branch: number; speed_error: number | null }
/** One structural branch (mode 1 = the lowest): the U-g (damping = Re λ/ω_θ) and U-ω
 *  (frequency = Im λ/ω_θ) data. `converged` only for the typical section's p-k solution:
 *  false where p-k found no root near the branch (those values are indicative). */
export interface BemromBranch { mode: number; speed: number[]; damping: number[]; frequency: number[]; converged?: boolean[] }
/** What analyze returns (the CLI's `flutter --format json` too); timings are [stage, milliseconds] pairs. */
export interface BemromAnalysis {
  flutter: BemromFlutterPoint | null; divergence: number | null; frequencies: number[];
  branches: BemromBranch[]; crossings: BemromFlutterPoint[];
  mesh: { body: number; wake: number; chordwise: number; spanwise: number };
  aero_states: number; timings: [string, number][]; warnings: string[]; config: BemromConfig;
  /** With design_dive_speed > 0. */
  margin?: BemromMargin;
}
/** What typicalSection returns: flutter (null if none up to speeds.max), divergence
 *  U_D/(bω_θ) (null when 1 + 2a ≤ 0), and the two branches, bending-like (mode 1) then
 *  torsion-like (mode 2). */
export interface BemromSectionResult {
  flutter: BemromFlutterPoint | null; divergence: number | null; branches: BemromBranch[];
}
/** One entry of an Error's `errors` list: the configuration field (null when the error
 *  is about no one field) and the message. */
export interface BemromFieldError { parameter: string | null; message: string }
/** One parameter of configSchema(): symbol, meaning and unit as markup (`_` subscripts)
 *  and as HTML; the range's ends for the default configuration, with the rule when an
 *  end depends on other fields. */
export interface BemromParam {
  key: string; symbol: string; symbol_html: string; meaning: string; meaning_html: string;
  unit: string; unit_html: string; group: string; kind: "number" | "integer" | "choice";
  default: number | string;
  range: { lo: number; hi: number; open_lo: boolean; open_hi: boolean; lo_rule: string | null; hi_rule: string | null } | null;
  choices: { value: string; label: string }[] | null;
  rule: string | null; valid_html: string; with_body: boolean; flag: string; note: string;
  /** What a change of it makes Model.analyze(config) redo. */
  rebuilds: "aerodynamics" | "structure" | "sweep";
}
/** What configSchema returns. */
export interface BemromSchema {
  groups: string[]; params: BemromParam[];
  presets: { name: string; chordwise: number; spanwise: number }[];
  cases: { name: string; title: string; settings: [string, string][] }[];
  stages: string[];
}
/** What meshPanels returns: 4 corners × (x, y, z) per body panel, in semichords (the
 *  chord is 2, x downstream, y spanwise from the root, z up), and each panel's component
 *  as an index into component_names. */
export interface BemromMeshPanels {
  count: number; corners: Float64Array; components: Uint8Array;
  component_names: ["wing", "tip cap", "body"]; chordwise: number; spanwise: number;
}
/** What lastPlotsFigure returns: the figure drawPlots painted last (CSS pixels, y down),
 *  the canvas's backing-store pixels a CSS pixel, each graph's data-to-pixel frame and
 *  the primitives in paint order as {kind, data}. For tests and debugging. */
export interface BemromDrawnFigure {
  width: number; height: number; scale: number;
  frames: { graph: "damping" | "frequency"; rect: [number, number, number, number]; x: [number, number]; y: [number, number] }[];
  items: { kind: "polyline" | "polygon" | "rect" | "marker" | "text" | "beginclip" | "endclip"; data?: any }[];
}
/** One wing section's motion in a root: complex amplitudes as [re, im]. */
export interface BemromSectionMode { station: number; plunge: [number, number]; twist: [number, number]; phase_deg: number }
/** What Model.root returns: the root's eigenvalue λ/ω_θ as [re, im], the generalised
 *  coordinates, the tip and the asked section, and the complex corner displacements
 *  (12 a panel, as meshPanels' corners; the largest is 1 b) and ΔC_p per panel (per b). */
export interface BemromRoot {
  speed: number; branch: number; eigenvalue: [number, number]; q: [number, number][];
  tip: BemromSectionMode; section: BemromSectionMode;
  displacement_re: Float64Array; displacement_im: Float64Array; cp_re: Float64Array; cp_im: Float64Array;
}
/** What Model.timeResponse takes (all but speed optional). */
export interface BemromTimeResponseSpec {
  speed: number; duration?: number; initial?: string; amplitude?: number; samples_per_period?: number;
}
/** What Model.timeResponse returns: time in periods of ω_θ, tip deflection (b) and tip
 *  twist (rad), and the least-stable root λ/ω_θ it should follow once the rest decay. */
export interface BemromTimeResponse {
  speed: number; initial: string; amplitude: number; time: number[]; tip_deflection: number[]; tip_twist: number[];
  eigenvalue: [number, number]; branch: number;
}
/** Curves drawn dashed/lighter under the analysis by drawPlots. */
export interface BemromOverlays {
  /** typicalSection(config, "theodorsen"): the 2-D strip-theory limit. */
  section?: BemromSectionResult | null;
  /** The wing alone (body_diameter_ratio 0) beside a wing-body analysis. */
  wingAlone?: BemromAnalysis | null;
  /** A root ringed on both graphs (the mode view's). */
  selected?: { speed: number; damping: number; frequency: number } | null;
  /** "damping": the U-g graph alone across the canvas; "both" (the default): U-g and U-ω. */
  graphs?: "both" | "damping";
}
"#;

/// `{parameter, message}` for one error.
fn error_entry(e: &Error) -> JsValue {
    let entry = js_sys::Object::new();
    let parameter = e.parameter().map_or(JsValue::NULL, JsValue::from_str);
    let _ = js_sys::Reflect::set(&entry, &JsValue::from_str("parameter"), &parameter);
    let _ = js_sys::Reflect::set(&entry, &JsValue::from_str("message"), &JsValue::from_str(&e.to_string()));
    entry.into()
}

/// Converts core errors to one JavaScript `Error`: its message is the first error's (and
/// says how many more there are), its `parameter` the first error's field, and its
/// `errors` property lists every `{parameter, message}`, so that a page can mark every
/// invalid field from one call.
fn js_errors(errors: &[Error]) -> JsValue {
    let first = errors.first().map(|e| e.to_string()).unwrap_or_else(|| "unknown error".into());
    let message = match errors.len() {
        0 | 1 => first,
        n => format!("{first} (and {} more)", n - 1),
    };
    let err = js_sys::Error::new(&message);
    if let Some(p) = errors.first().and_then(|e| e.parameter()) {
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str("parameter"), &JsValue::from_str(p));
    }
    let list: js_sys::Array = errors.iter().map(error_entry).collect();
    let _ = js_sys::Reflect::set(&err, &JsValue::from_str("errors"), &list);
    err.into()
}

/// [`js_errors`] of one error.
fn js_error(e: Error) -> JsValue {
    js_errors(std::slice::from_ref(&e))
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_error(Error::Parse { message: e.to_string() }))
}

/// Reads a configuration object through JSON, so that unknown fields (typos) are refused
/// exactly as in a configuration file (serde-wasm-bindgen reads only the known fields).
/// What JSON would lose is refused first, by name ([`js_value_errors`]): a NaN or
/// ±Infinity (`JSON.stringify` writes null), a `Map` or `Set` (written as `{}`), a
/// BigInt (a TypeError).
fn from_js(config: JsValue) -> Result<Config, JsValue> {
    if config.is_undefined() || config.is_null() {
        return Ok(Config::default());
    }
    let mut errors = Vec::new();
    js_value_errors(&config, "", &mut errors);
    if !errors.is_empty() {
        return Err(js_errors(&errors));
    }
    let text = js_sys::JSON::stringify(&config)
        .map_err(|_| js_error(Error::Parse { message: "the configuration is not a JSON-compatible object".into() }))?;
    Config::from_json_all(&String::from(text)).map_err(|errors| js_errors(&errors))
}

/// The case of a configuration object ([`from_js`], then [`crate::case::Case::new`]): every
/// error at once.
fn case_from_js(config: JsValue) -> Result<crate::case::Case, JsValue> {
    crate::case::Case::new(from_js(config)?).map_err(|errors| js_errors(&errors))
}

/// The errors of the JavaScript values that JSON cannot carry, named by their dotted
/// key (`speeds.max`); a key the table does not know is left to the JSON check, which
/// refuses it by name.
fn js_value_errors(value: &JsValue, prefix: &str, errors: &mut Vec<Error>) {
    use wasm_bindgen::JsCast;
    let name = crate::config::field_name(prefix);
    let fail = |what: &str, expected: String| match name {
        Some(key) => Error::invalid(key, what, expected),
        None => Error::Parse { message: format!("the configuration is {what}; expected {expected}") },
    };
    if value.is_instance_of::<js_sys::Map>() || value.is_instance_of::<js_sys::Set>() {
        let kind = if value.is_instance_of::<js_sys::Map>() { "a Map" } else { "a Set" };
        errors.push(fail(kind, "a plain object (for a Map: Object.fromEntries(map))".into()));
        return;
    }
    let expected = || match crate::config::schema::param(prefix) {
        Some(p) if p.kind() == "integer" => format!("an integer in {}", p.valid()),
        Some(p) => format!("a finite number in {}", p.valid()),
        None => "an object".to_string(),
    };
    if let Some(v) = value.as_f64() {
        if !v.is_finite() && !prefix.is_empty() {
            let what = if v.is_nan() {
                "NaN"
            } else if v > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            };
            errors.push(fail(what, expected()));
        }
        return;
    }
    if value.is_bigint() {
        errors.push(fail("a BigInt", format!("a Number: {}", expected())));
        return;
    }
    if !value.is_object() || js_sys::Array::is_array(value) || value.is_function() {
        return;
    }
    let entries = js_sys::Object::entries(value.unchecked_ref());
    for entry in entries.iter() {
        let pair: js_sys::Array = entry.unchecked_into();
        let Some(key) = pair.get(0).as_string() else { continue };
        let key = if prefix.is_empty() { key } else { format!("{prefix}.{key}") };
        if crate::config::field_name(&key).is_some() {
            js_value_errors(&pair.get(1), &key, errors);
        }
    }
}

/// The default configuration: the paper's case B, wing alone, aspect ratio 2, coarse mesh.
#[wasm_bindgen(js_name = defaultConfig, unchecked_return_type = "BemromConfig")]
pub fn default_config() -> Result<JsValue, JsValue> {
    to_js(&Config::default())
}

/// Validates a (possibly partial) configuration and returns it completed with the
/// defaults; throws one `Error` whose `errors` property lists every invalid field as
/// `{parameter, message}` (and whose `parameter` is the first one's).
#[wasm_bindgen(js_name = validateConfig, unchecked_return_type = "BemromConfig")]
pub fn validate_config(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    let errors = cfg.validate_all();
    if !errors.is_empty() {
        return Err(js_errors(&errors));
    }
    to_js(&cfg)
}

/// What `configSchema` returns: the parameter table and the stages of an analysis.
#[derive(Serialize)]
struct SchemaWithStages {
    #[serde(flatten)]
    schema: crate::config::schema::Schema,
    stages: [&'static str; 8],
}

/// The parameter table every form of the configuration is derived from: for each field
/// its key (dotted for nested fields), symbol, meaning, unit (plain markup with `_`
/// subscripts and as HTML), group, kind (`number`, `integer`, `choice`), default, range
/// (ends for the default configuration, and the rule when an end depends on other
/// fields), choices, CLI flag; with the groups, the mesh presets, the paper's cases and
/// the stages an analysis announces.
#[wasm_bindgen(js_name = configSchema, unchecked_return_type = "BemromSchema")]
pub fn config_schema() -> Result<JsValue, JsValue> {
    to_js(&SchemaWithStages { schema: crate::config::schema::schema(), stages: crate::analysis::FLUTTER_STAGES })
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
    let case = case_from_js(config)?;
    let mut marks: Vec<(String, f64)> = Vec::new();
    let r = flutter(&case, false, &mut marking(&mut marks, &on_progress)).map_err(js_error)?;
    let timings = crate::report::stage_durations(&marks, now());
    to_js(&crate::report::Report::new(r, &case, timings))
}

/// The two configurations whose flutter speeds give the error estimate of `config`'s
/// (`speedError`): its mesh with 1.5× the chordwise panels, and with 1.5× the strips. A
/// page may run them in other workers.
#[wasm_bindgen(js_name = refinedConfigs, unchecked_return_type = "[BemromConfig, BemromConfig]")]
pub fn refined_configs(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let fine = case_from_js(config)?.refined().map_err(js_error)?;
    to_js(&fine.map(|c| c.config().clone()))
}

/// The estimated discretisation error of a flutter speed (absolute, in bω_θ) from the
/// flutter speeds of the two `refinedConfigs` runs, `[chordwise, spanwise]`.
#[wasm_bindgen(js_name = speedError)]
pub fn speed_error(speed: f64, refined: Vec<f64>) -> Result<f64, JsValue> {
    match refined.as_slice() {
        [c, s] if speed.is_finite() && c.is_finite() && s.is_finite() => {
            Ok(crate::mesh_error::speed_error(speed, [*c, *s]))
        }
        _ => Err(js_error(Error::invalid("speed_error", format!("{refined:?}"), "two finite flutter speeds"))),
    }
}

/// The warning for a mesh coarser than the auto mesh of `config`'s wing, or `null`.
#[wasm_bindgen(js_name = meshWarning, unchecked_return_type = "string | null")]
pub fn mesh_warning(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    Ok(crate::config::coarse_mesh_warning(&from_js(config)?).map_or(JsValue::NULL, |w| JsValue::from_str(&w)))
}

/// The branches of an `analyze` (or `typicalSection`) result as CSV, the CLI's layout:
/// `branch,speed,damping,frequency`, one row a branch and speed.
#[wasm_bindgen(js_name = branchesCsv)]
pub fn branches_csv(
    #[wasm_bindgen(unchecked_param_type = "{ branches: BemromBranch[] }")] result: JsValue,
) -> Result<String, JsValue> {
    #[derive(serde::Deserialize)]
    struct WithBranches {
        branches: Vec<Branch>,
    }
    let r: WithBranches =
        serde_wasm_bindgen::from_value(result).map_err(|e| js_error(Error::Parse { message: e.to_string() }))?;
    Ok(crate::report::branches_csv(&r.branches))
}

/// The 2-D typical section of the same Table 1 parameters (`aero`: "theodorsen",
/// "jones" or "steady"), for the page's overlay.
#[wasm_bindgen(js_name = typicalSection, unchecked_return_type = "BemromSectionResult")]
pub fn typical_section(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"theodorsen\" | \"jones\" | \"steady\"")] aero: JsValue,
) -> Result<JsValue, JsValue> {
    use crate::reference::typical_section::SectionAero;
    let cfg = from_js(config)?;
    // Validated before the speed list is built: `count: 1e9` would allocate 8 GB first.
    let errors = cfg.validate_all();
    if !errors.is_empty() {
        return Err(js_errors(&errors));
    }
    let kind = match aero.as_string() {
        Some(name) => SectionAero::parse(&name).map_err(js_error)?,
        None => {
            let got = if aero.is_undefined() { "nothing".to_string() } else { js_type(&aero) };
            return Err(js_error(Error::invalid("aero", got, "one of \"theodorsen\", \"jones\", \"steady\"")));
        }
    };
    let r = crate::reference::typical_section::analyze(&cfg, kind, &cfg.speeds.values()).map_err(js_error)?;
    to_js(&r)
}

/// "a number", "an object", …: what a JavaScript argument was, for an error.
fn js_type(v: &JsValue) -> String {
    match v.js_typeof().as_string().as_deref() {
        Some("object") if v.is_null() => "null".into(),
        Some("object") if js_sys::Array::is_array(v) => "an array".into(),
        Some(t @ ("object" | "undefined")) => format!("an {t}"),
        Some(t) => format!("a {t}"),
        None => "a value".into(),
    }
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
    let case = case_from_js(config)?;
    // The same mesh as the analysis builds (AeroModel::build).
    let mesh = case.wing().mesh();
    let corners: Vec<f64> = mesh.panels.iter().flat_map(|p| p.corners.iter().flat_map(|c| [c.x, c.y, c.z])).collect();
    let components: Vec<u8> = mesh.components.iter().map(|c| component_code(*c)).collect();
    let out = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&out, &JsValue::from_str(k), v).map(|_| ());
    let (chordwise, spanwise) = case.panels();
    set("count", &JsValue::from_f64(mesh.panels.len() as f64))?;
    set("corners", &js_sys::Float64Array::from(corners.as_slice()).into())?;
    set("components", &js_sys::Uint8Array::from(components.as_slice()).into())?;
    let names = js_sys::Array::of3(&"wing".into(), &"tip cap".into(), &"body".into());
    set("component_names", &names.into())?;
    set("chordwise", &JsValue::from_f64(chordwise as f64))?;
    set("spanwise", &JsValue::from_f64(spanwise as f64))?;
    Ok(out.into())
}

/// The model handle for JavaScript: `Model.build(config, onProgress?)` builds once;
/// `analyze(config?)` sweeps (after an update that redoes only what the changed fields
/// need: `timings` lists the stages that ran), `root(speed, branch, options?)` gives
/// the motion and pressure of one root, `timeResponse(spec)` the free response, and
/// `free()` releases it. The one-shot `analyze` is `Model.build(c).analyze()`.
#[wasm_bindgen(js_name = Model)]
pub struct JsModel {
    inner: crate::model::Model,
    /// The build's stage marks, reported with the first analysis.
    pending: Vec<(String, f64)>,
}

/// Stage marks with `performance`-less wall times, passed on to `on_progress`.
/// Milliseconds from the global's `performance.now()` (a page, a worker, Node: sub-
/// millisecond), else `Date.now()` (whole milliseconds).
fn now() -> f64 {
    let performance = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance")).ok();
    let now = performance.as_ref().and_then(|p| js_sys::Reflect::get(p, &JsValue::from_str("now")).ok());
    match (performance, now.and_then(|f| f.dyn_into::<js_sys::Function>().ok())) {
        (Some(p), Some(f)) => f.call0(&p).ok().and_then(|v| v.as_f64()).unwrap_or_else(js_sys::Date::now),
        _ => js_sys::Date::now(),
    }
}

fn marking<'a>(marks: &'a mut Vec<(String, f64)>, on_progress: &'a Option<js_sys::Function>) -> impl FnMut(&str) + 'a {
    move |stage: &str| {
        marks.push((stage.to_string(), now()));
        if let Some(f) = on_progress {
            let _ = f.call1(&JsValue::NULL, &JsValue::from_str(stage));
        }
    }
}

#[wasm_bindgen(js_class = Model)]
impl JsModel {
    /// Validates and builds the model of `config` (undefined: the default), calling
    /// `on_progress(stage)` as each stage starts (mesh … coupling).
    pub fn build(
        #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
        #[wasm_bindgen(unchecked_param_type = "((stage: string) => void) | undefined")] on_progress: Option<
            js_sys::Function,
        >,
    ) -> Result<JsModel, JsValue> {
        let case = case_from_js(config)?;
        let mut pending = Vec::new();
        let inner = crate::model::Model::build(&case, &mut marking(&mut pending, &on_progress)).map_err(js_error)?;
        Ok(JsModel { inner, pending })
    }

    /// The sweep, as the one-shot `analyze` returns it. With a `config`, the model is
    /// first made that configuration's, redoing only the stages the changes need (a
    /// Table 1 field keeps the aerodynamic ROM); `timings` lists the stages that ran. On
    /// an invalid `config` it throws and the model is unchanged.
    #[wasm_bindgen(unchecked_return_type = "BemromAnalysis")]
    pub fn analyze(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
        #[wasm_bindgen(unchecked_param_type = "((stage: string) => void) | undefined")] on_progress: Option<
            js_sys::Function,
        >,
    ) -> Result<JsValue, JsValue> {
        let mut marks = std::mem::take(&mut self.pending);
        if !(config.is_undefined() || config.is_null()) {
            let case = case_from_js(config)?;
            self.inner.update(&case, &mut marking(&mut marks, &on_progress)).map_err(js_error)?;
        }
        let r = self.inner.analyze(false, &mut marking(&mut marks, &on_progress)).map_err(js_error)?;
        let timings = crate::report::stage_durations(&marks, now());
        to_js(&crate::report::Report::new(r, self.inner.case(), timings))
    }

    /// The configuration the model is of, completed with the defaults.
    #[wasm_bindgen(getter, unchecked_return_type = "BemromConfig")]
    pub fn config(&self) -> Result<JsValue, JsValue> {
        to_js(self.inner.config())
    }

    /// The root of `branch` (in-vacuo mode, 1 = the lowest) at `speed` (0: the in-vacuo
    /// mode): its eigenvalue, the tip section's and `options.station`'s (fraction of
    /// the span, default 1) plunge and twist with their phase, and as typed arrays the
    /// complex corner displacements (12 a panel, as `meshPanels`' corners) and ΔC_p on
    /// each panel.
    #[wasm_bindgen(unchecked_return_type = "BemromRoot")]
    pub fn root(
        &self,
        speed: f64,
        branch: f64,
        #[wasm_bindgen(unchecked_param_type = "{ station?: number } | undefined")] options: JsValue,
    ) -> Result<JsValue, JsValue> {
        if !(branch.is_finite() && branch >= 1.0 && branch.fract() == 0.0 && branch <= 1e6) {
            return Err(js_error(Error::invalid("branch", crate::error::short(branch), "a branch number 1, 2, …")));
        }
        let station = if options.is_undefined() || options.is_null() {
            None
        } else {
            let s = js_sys::Reflect::get(&options, &JsValue::from_str("station"))?;
            if s.is_undefined() {
                None
            } else {
                Some(s.as_f64().ok_or_else(|| {
                    js_error(Error::invalid("station", js_type(&s), "a fraction of the span in [0, 1]"))
                })?)
            }
        };
        let m = self.inner.root(speed, branch as usize, station).map_err(js_error)?;
        root_to_js(&m)
    }

    /// The free response at `spec.speed` from `spec.initial` ("tip-twist", "tip-plunge"
    /// or "mode:N"; size `amplitude`) over `duration` periods of ω_θ, `samples_per_period`
    /// samples each: exact samples of the linear system's e^{At} q̄(0).
    #[wasm_bindgen(js_name = timeResponse, unchecked_return_type = "BemromTimeResponse")]
    pub fn time_response(
        &self,
        #[wasm_bindgen(unchecked_param_type = "BemromTimeResponseSpec")] spec: JsValue,
    ) -> Result<JsValue, JsValue> {
        let spec = time_spec_from_js(spec)?;
        let r = self.inner.time_response(&spec).map_err(|e| js_errors(&e))?;
        to_js(&r)
    }
}

/// The request of `timeResponse`, read through JSON like a configuration (unknown keys
/// refused by name).
fn time_spec_from_js(spec: JsValue) -> Result<crate::aeroelastic::time_response::TimeResponseSpec, JsValue> {
    if !spec.is_object() {
        return Err(js_error(Error::invalid(
            "speed",
            js_type(&spec),
            "an object {speed, duration?, initial?, amplitude?, samples_per_period?}",
        )));
    }
    let text = js_sys::JSON::stringify(&spec)
        .map_err(|_| js_error(Error::Parse { message: "the time-response request is not JSON-compatible".into() }))?;
    serde_json::from_str(&String::from(text)).map_err(|e| {
        let msg = e.to_string();
        let field = ["speed", "duration", "initial", "amplitude", "samples_per_period"]
            .into_iter()
            .find(|k| msg.contains(&format!("`{k}`")));
        js_error(match field {
            Some(k) => Error::invalid(k, "a value of the wrong type", msg),
            None => Error::Parse { message: format!("the time-response request: {msg}") },
        })
    })
}

/// A root for JavaScript: the small fields as plain values, the per-corner and
/// per-panel arrays as `Float64Array`s (one copy, not 24 000 numbers).
fn root_to_js(m: &crate::aeroelastic::mode_shape::RootMode) -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Light<'a> {
        speed: f64,
        branch: usize,
        eigenvalue: [f64; 2],
        q: &'a [[f64; 2]],
        tip: crate::aeroelastic::mode_shape::SectionMode,
        section: crate::aeroelastic::mode_shape::SectionMode,
    }
    let out = to_js(&Light {
        speed: m.speed,
        branch: m.branch,
        eigenvalue: m.eigenvalue,
        q: &m.q,
        tip: m.tip,
        section: m.section,
    })?;
    for (k, v) in [
        ("displacement_re", &m.displacement_re),
        ("displacement_im", &m.displacement_im),
        ("cp_re", &m.cp_re),
        ("cp_im", &m.cp_im),
    ] {
        js_sys::Reflect::set(&out, &JsValue::from_str(k), &js_sys::Float64Array::from(v.as_slice()).into())?;
    }
    Ok(out)
}

// ---- the state-space export and SI results (docs/usage.md) ------------------------

/// The aeroelastic system of `config` at `speed` (U/(bω_θ), in (0, 1000]) as a state
/// space: `{speed, units, states, inputs, outputs, A, B, C, D, speed_form: {P0, P1, R0,
/// R1, R2, E}}`, the matrices as arrays of rows; the CLI's `state-space --format json`.
#[wasm_bindgen(js_name = stateSpace, unchecked_return_type = "BemromStateSpace")]
pub fn state_space(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    speed: f64,
) -> Result<JsValue, JsValue> {
    let case = case_from_js(config)?;
    let s = crate::analysis::state_space(&case, Some(speed), &mut |_| {}).map_err(js_error)?;
    to_js(&s)
}

/// A structure in SI units (the CLI's `--structure` object: ei, gj, mass, inertia,
/// elastic_axis, centre_of_gravity, chord, semispan, and density unless `air` gives it)
/// in the air `air` (`{altitude_km}` in the 1976 standard atmosphere, or `{density}` in
/// kg/m³; undefined: the structure's density), applied to `config`: `{config, reference}`,
/// the configuration to `analyze` and the reference `siResults` converts its results with.
#[wasm_bindgen(js_name = structureConfig, unchecked_return_type = "{ config: BemromConfig; reference: BemromSiReference }")]
pub fn structure_config(
    structure: JsValue,
    #[wasm_bindgen(unchecked_param_type = "{ altitude_km?: number; density?: number } | undefined")] air: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    #[derive(serde::Deserialize, Default)]
    #[serde(deny_unknown_fields)]
    struct AirFields {
        altitude_km: Option<f64>,
        density: Option<f64>,
    }
    let base = from_js(config)?;
    let air: AirFields = if air.is_undefined() || air.is_null() {
        AirFields::default()
    } else {
        serde_wasm_bindgen::from_value(air)
            .map_err(|e| js_error(Error::invalid("air", e, "{altitude_km} or {density}")))?
    };
    let air = crate::structure::air::Air::from_fields(air.altitude_km, air.density).map_err(js_error)?;
    let text = js_sys::JSON::stringify(&structure)
        .map_err(|_| js_error(Error::invalid("structure", "not JSON", "an object of numbers")))?;
    let (d, atmosphere) = crate::structure::air::structure_in_air(&String::from(text), air).map_err(js_error)?;
    let (cfg, scales) = d.apply(&base).map_err(js_error)?;
    let reference = crate::structure::air::SiReference::new(&scales, d.density, atmosphere);
    #[derive(Serialize)]
    struct Out {
        config: Config,
        reference: crate::structure::air::SiReference,
    }
    to_js(&Out { config: cfg, reference })
}

/// The SI form of an `analyze` result for the reference of `structureConfig`: U_F,
/// U_D, V_D and 1.2 V_D in m/s and knots (TAS and EAS, Mach at an altitude), f_F and the
/// in-vacuo frequencies in Hz (the `si` field of the CLI's JSON with --structure).
#[wasm_bindgen(js_name = siResults, unchecked_return_type = "BemromSiResults")]
pub fn si_results(
    #[wasm_bindgen(unchecked_param_type = "BemromAnalysis")] analysis: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromSiReference")] reference: JsValue,
) -> Result<JsValue, JsValue> {
    let bad = |what: &'static str| {
        move |e: serde_wasm_bindgen::Error| js_error(Error::invalid(what, e, "what analyze and structureConfig return"))
    };
    let report: crate::report::Report = serde_wasm_bindgen::from_value(analysis).map_err(bad("analysis"))?;
    let reference: crate::structure::air::SiReference =
        serde_wasm_bindgen::from_value(reference).map_err(bad("reference"))?;
    reference.validate().map_err(js_error)?;
    to_js(&crate::report::SiResults::of(&report, &reference))
}

// ---- the page's SI form (docs/usage.md, the units switch) --------------------------

#[wasm_bindgen(typescript_custom_section)]
const SI_TYPES: &'static str = r#"
/** One field of siSchema(): the SI form's table (src/structure/si_form.rs). `kind`
 *  "optional" may be left out (the tip's values: the root's; V_D: none); `when` shows a
 *  field only for that value of another (the air's choice); `range` and `open` in the
 *  page's unit. */
export interface BemromSiField {
  key: string; symbol: string; symbol_html: string; meaning: string; meaning_html: string;
  unit: string; unit_html: string; group: string; kind: "number" | "optional" | "choice";
  default: number | null; range: [number, number] | null; open: [boolean, boolean]; valid_html: string;
  choices: { value: string; label: string }[] | null; when: [string, string] | null; note: string;
  rebuilds: "aerodynamics" | "structure";
}
/** What siSchema returns: the groups, the fields, the configuration's fields the form
 *  sets (`replaces`) and those the conversion reads (`reads`: the planform's). */
export interface BemromSiSchema { groups: string[]; fields: BemromSiField[]; replaces: string[]; reads: string[] }
/** The SI form's values in the page's units (e.a. and c.g. in % of the chord, the
 *  altitude in km); the tip's values, the altitude, the density and V_D optional. */
export interface BemromSiForm {
  chord: number; semispan: number; ei: number; ei_tip?: number | null; gj: number; gj_tip?: number | null;
  mass: number; mass_tip?: number | null; inertia: number; inertia_tip?: number | null;
  elastic_axis: number; centre_of_gravity: number; air?: "altitude" | "density";
  altitude?: number | null; density?: number | null; dive_speed_eas?: number | null;
}
/** What siConfig returns: the configuration to analyze, the reference siResults and
 *  drawPlots take, the same wing as a `--structure` file and the air as the CLI's flags. */
export interface BemromSiApplied {
  config: BemromConfig; reference: BemromSiReference;
  structure: { ei: number; gj: number; mass: number; inertia: number; elastic_axis: number; centre_of_gravity: number;
    chord: number; semispan: number; density: number; ei_tip?: number; gj_tip?: number; mass_tip?: number; inertia_tip?: number };
  air: { altitude_km?: number; density?: number };
  /** bω_θ in m/s, and the sweep's first and last speeds in m/s TAS. */
  speed_scale: number; speeds_tas: [number, number];
}
export interface BemromOverlays {
  /** An SI reference (siConfig's or structureConfig's): the speed axis in m/s TAS. */
  reference?: BemromSiReference | null;
}
"#;

/// Reads an SI form object through JSON (a NaN or ±Infinity refused first, by the name of
/// its field, as in a configuration: JSON would write null).
fn si_form_from_js(form: JsValue) -> Result<crate::structure::si_form::SiForm, JsValue> {
    let mut errors = Vec::new();
    for field in crate::structure::si_form::SI_FIELDS.iter() {
        let v = js_sys::Reflect::get(&form, &JsValue::from_str(field.key)).unwrap_or(JsValue::UNDEFINED);
        if let Some(x) = v.as_f64().filter(|x| !x.is_finite()) {
            let what = if x.is_nan() {
                "NaN"
            } else if x > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            };
            errors.push(Error::invalid(
                field.key,
                what,
                format!("a finite number in {} {}", field.valid(), field.unit),
            ));
        }
    }
    if !errors.is_empty() {
        return Err(js_errors(&errors));
    }
    let text = js_sys::JSON::stringify(&form)
        .map_err(|_| js_error(Error::invalid("si", "not JSON", "an object of the SI form's fields")))?;
    serde_json::from_str(&String::from(text)).map_err(|e| {
        js_error(Error::invalid("si", e, "an object of the SI form's fields (siSchema(): chord, semispan, ei, …)"))
    })
}

/// The SI form's table: for each field its key, symbol, meaning, unit (markup and HTML),
/// group, kind, default, range in the page's unit, the air's choices; the configuration's
/// fields the form sets and those it reads.
#[wasm_bindgen(js_name = siSchema, unchecked_return_type = "BemromSiSchema")]
pub fn si_schema() -> Result<JsValue, JsValue> {
    to_js(&crate::structure::si_form::si_schema())
}

/// A wing in SI units (the page's form: siSchema's fields) on `config` (its planform and
/// numerics): `{config, reference, structure, air}`. Every error of the form at once,
/// each naming its field; the configuration it makes is not validated here
/// (`validateConfig` names the Table 1 field a wing puts out of range).
#[wasm_bindgen(js_name = siConfig, unchecked_return_type = "BemromSiApplied")]
pub fn si_config(
    #[wasm_bindgen(unchecked_param_type = "BemromSiForm")] form: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let base = from_js(config)?;
    let form = si_form_from_js(form)?;
    let applied = form.apply(&base).map_err(|errors| js_errors(&errors))?;
    to_js(&applied)
}

/// The inverse of siConfig for a kept reference: the SI form of the wing whose
/// dimensionless parameters are `config`'s, with the chord, ω_θ and air of `reference`
/// and the air's choice of `kept` (the form the reference came from).
#[wasm_bindgen(js_name = siForm, unchecked_return_type = "BemromSiForm")]
pub fn si_form(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromSiForm")] kept: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromSiReference")] reference: JsValue,
) -> Result<JsValue, JsValue> {
    let cfg = from_js(config)?;
    let kept = si_form_from_js(kept)?;
    let reference: crate::structure::air::SiReference = serde_wasm_bindgen::from_value(reference)
        .map_err(|e| js_error(Error::invalid("reference", e, "what siConfig returns as reference")))?;
    let form = crate::structure::si_form::SiForm::from_config(&cfg, &kept, &reference).map_err(js_error)?;
    to_js(&form)
}

// ---- parameter studies (src/study.rs; docs/usage.md) ------------------------------

#[wasm_bindgen(typescript_custom_section)]
const STUDY_TYPES: &'static str = r#"
/** A parameter study: a numeric field's values (a list, "MIN:MAX:N" or "V1,V2,…", or
 * {min, max, count}), and optionally a second field with a few values, one curve each. */
export interface BemromStudySpec {
  param: string;
  values: number[] | string | { min: number; max: number; count: number };
  series?: { param: string; values: number[] | string | { min: number; max: number; count: number } };
}
/** A field of a study: key, symbol (markup), unit, its value in the base configuration, the values studied. */
export interface BemromStudyField { key: string; symbol: string; unit: string; current: number; values: number[] }
/** One point of a study's work order. */
export interface BemromStudyPlannedPoint { value: number; series?: number; label: string; config: BemromConfig }
/** A checked study: its points in the order best run (neighbours sharing the aerodynamic ROM together). */
export interface BemromStudyPlan {
  param: BemromStudyField; series?: BemromStudyField; points: BemromStudyPlannedPoint[];
  /** Estimated CPU seconds on one core of the development machine. */
  seconds: number;
}
/** One point's result: `flutter` as the analysis report has it; U_D; the stages that ran. */
export interface BemromStudyPoint {
  value: number; series?: number; flutter: BemromFlutterPoint | null; divergence: number | null;
  warnings: string[]; stages: string[];
}
/** Where the flutter branch changes along a curve: between two neighbouring points. */
export interface BemromStudySwitch { series?: number; between: [number, number]; from: number; to: number }
/** A study's result: the points curve by curve, the branch switches. */
export interface BemromStudyResult {
  param: BemromStudyField; series?: BemromStudyField; points: BemromStudyPoint[]; switches: BemromStudySwitch[];
}
"#;

/// Reads a study spec through JSON (unknown keys refused by name).
fn study_spec_from_js(spec: JsValue) -> Result<crate::study::StudySpec, JsValue> {
    let text = js_sys::JSON::stringify(&spec)
        .ok()
        .and_then(|t| t.as_string())
        .filter(|_| spec.is_object())
        .ok_or_else(|| js_error(Error::invalid("study", js_type(&spec), "an object {param, values, series?}")))?;
    serde_json::from_str(&text).map_err(|e| {
        let msg = e.to_string();
        let field = match ["param", "values", "series"].into_iter().find(|k| msg.contains(&format!("`{k}`"))) {
            Some("param") => "study.param",
            Some("series") => "study.series",
            _ => "study.values",
        };
        js_error(Error::invalid(field, "a value of the wrong kind", msg))
    })
}

/// Checks a parameter study of `config` (undefined: the default) and returns its plan:
/// the fields, and each point's configuration in the order best run, for a pool of
/// workers (`Model.studyPoint`). Throws an error naming the field (an unknown key as a
/// configuration's; a value outside the field's range with its range; too many points,
/// or an estimated time over ten minutes, as `study.values`).
#[wasm_bindgen(js_name = studyPlan, unchecked_return_type = "BemromStudyPlan")]
pub fn study_plan(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromStudySpec")] spec: JsValue,
) -> Result<JsValue, JsValue> {
    let case = case_from_js(config)?;
    to_js(&crate::study::plan(&case, &study_spec_from_js(spec)?).map_err(js_error)?)
}

/// The result of the study of `config` and `spec` from its points' results (in the
/// plan's order; `null` for a point not run, as after a cancel): the points curve by
/// curve and the branch switches, as `bemrom study` gives them.
#[wasm_bindgen(js_name = studyResult, unchecked_return_type = "BemromStudyResult")]
pub fn study_result(
    #[wasm_bindgen(unchecked_param_type = "BemromConfig | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BemromStudySpec")] spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "(BemromStudyPoint | null)[]")] points: JsValue,
) -> Result<JsValue, JsValue> {
    let case = case_from_js(config)?;
    let plan = crate::study::plan(&case, &study_spec_from_js(spec)?).map_err(js_error)?;
    let text = js_sys::JSON::stringify(&points).ok().and_then(|t| t.as_string()).unwrap_or_default();
    let results: Vec<Option<crate::study::StudyPoint>> = serde_json::from_str(&text).map_err(|e| {
        js_error(Error::invalid("points", "not study points", format!("an array of studyPoint results: {e}")))
    })?;
    if results.len() != plan.points.len() {
        return Err(js_error(Error::invalid(
            "points",
            format!("{} points", results.len()),
            format!("the plan's {} (null for a point not run)", plan.points.len()),
        )));
    }
    to_js(&crate::study::assemble(&plan, results))
}

#[wasm_bindgen(js_class = Model)]
impl JsModel {
    /// One point of a study plan (`studyPlan(...).points[i]`): the model is made the
    /// point's configuration (a structural field keeps the aerodynamic ROM) and swept.
    /// Build the model on the first point's configuration (`Model.build(point.config)`):
    /// its build's stages are reported with that point.
    #[wasm_bindgen(js_name = studyPoint, unchecked_return_type = "BemromStudyPoint")]
    pub fn study_point(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "BemromStudyPlannedPoint")] point: JsValue,
    ) -> Result<JsValue, JsValue> {
        let text = js_sys::JSON::stringify(&point).ok().and_then(|t| t.as_string()).unwrap_or_default();
        let planned: crate::study::PlannedPoint = serde_json::from_str(&text).map_err(|e| {
            js_error(Error::invalid("point", "not a planned point", format!("a point of studyPlan: {e}")))
        })?;
        let built: Vec<String> = std::mem::take(&mut self.pending).into_iter().map(|(s, _)| s).collect();
        to_js(&crate::study::point_on(&mut self.inner, &planned, built).map_err(js_error)?)
    }
}

/// A study result (what `studyResult` returns) as `bemrom study --format csv` gives it:
/// one row a point.
#[wasm_bindgen(js_name = studyCsv)]
pub fn study_csv(
    #[wasm_bindgen(unchecked_param_type = "BemromStudyResult")] result: JsValue,
) -> Result<String, JsValue> {
    let text = js_sys::JSON::stringify(&result).ok().and_then(|t| t.as_string()).unwrap_or_default();
    let r: crate::study::StudyResult = serde_json::from_str(&text).map_err(|e| {
        js_error(Error::invalid("result", "not a study result", format!("what studyResult returns: {e}")))
    })?;
    Ok(r.csv())
}

/// The study figure of a result (what `drawStudy` paints) at `width` × `height` CSS
/// pixels, as data: `{width, height, items}` (the primitives, as `lastPlotsFigure`'s).
#[wasm_bindgen(js_name = studyFigure)]
pub fn study_figure(
    #[wasm_bindgen(unchecked_param_type = "BemromStudyResult")] result: JsValue,
    width: f64,
    height: f64,
) -> Result<JsValue, JsValue> {
    let text = js_sys::JSON::stringify(&result).ok().and_then(|t| t.as_string()).unwrap_or_default();
    let r: crate::study::StudyResult = serde_json::from_str(&text).map_err(|e| {
        js_error(Error::invalid("result", "not a study result", format!("what studyResult returns: {e}")))
    })?;
    if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0 && width <= 1e4 && height <= 1e4) {
        return Err(js_error(Error::invalid(
            "width",
            format!("{width} × {height}"),
            "a size in (0, 10000] CSS pixels",
        )));
    }
    to_js(&crate::render::study_figure(&r, width, height, None))
}
