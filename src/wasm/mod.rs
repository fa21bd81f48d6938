//! The WebAssembly binding: a thin layer over the core for the page and for pages that
//! embed bemrom as a JavaScript module. Each export converts its arguments ([`from_js`];
//! a configuration through [`config_from_js`]), asks the core and converts the answer
//! ([`to_js`]); the drawings are [`crate::render::canvas`]'s. The exports' TypeScript
//! declarations with their documentation, and the values' types, are in `bemrom.d.ts`.
//!
//! Every [`crate::error::Error`] becomes a JavaScript `Error` whose message names the parameter,
//! whose `parameter` property holds the field's name (so that the page can mark it) and
//! whose `errors` property lists every `{parameter, message}`. Nothing here panics on bad
//! input.

use std::cell::RefCell;

use js_sys::Function;
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

use crate::aeroelastic::mode_shape::RootMode;
use crate::case::{Case, Purpose};
use crate::config::Config;
use crate::error::Error;
use crate::render::canvas::{self, Drawn, MotionOptions};
use crate::structure::air::SiReference;
use crate::structure::si_form::{si_field, SiField, SiForm};

#[wasm_bindgen(typescript_custom_section)]
const TS: &str = include_str!("bemrom.d.ts");

/// What an export returns: its answer, or the JavaScript `Error` it throws.
type Reply = Result<JsValue, JsValue>;

/// The errors as one JavaScript `Error`: the first one's message (saying how many more
/// there are) and `parameter`, and every `{parameter, message}` in `errors`.
fn js_errors(errors: &[Error]) -> JsValue {
    let parameter = |e: Option<&Error>| e.and_then(Error::parameter).map_or(JsValue::NULL, JsValue::from);
    let entry =
        |e| with(js_sys::Object::new().into(), [("parameter", parameter(Some(e))), ("message", e.to_string().into())]);
    let list: js_sys::Array = errors.iter().map(|e| entry(e).unwrap_or_default()).collect();
    let first = errors.first().map_or_else(|| "unknown error".to_string(), Error::to_string);
    let more = if errors.len() > 1 { format!(" (and {} more)", errors.len() - 1) } else { String::new() };
    let err = js_sys::Error::new(&(first + &more)).into();
    with(err, [("parameter", parameter(errors.first())), ("errors", list.into())]).unwrap_or_default()
}

impl From<Error> for JsValue {
    fn from(e: Error) -> JsValue {
        js_errors(&[e])
    }
}

/// Ok without errors, else the `Error` of them all.
fn none_of(errors: Vec<Error>) -> Result<(), JsValue> {
    errors.is_empty().then_some(()).ok_or_else(|| js_errors(&errors))
}

/// A value for JavaScript: plain objects and arrays (maps as objects, `None` as null).
fn to_js<T: Serialize + ?Sized>(value: &T) -> Reply {
    let js = value.serialize(&serde_wasm_bindgen::Serializer::json_compatible());
    Ok(js.map_err(|e| Error::Parse { message: e.to_string() })?)
}

/// A JavaScript argument as a `T`, read through its JSON as a file is, so that a key `T`
/// does not know is refused (serde-wasm-bindgen would skip it); `undefined` is `null`.
/// What JSON would lose ([`lossy`]) is refused first. An error names the argument, `what`.
fn from_js<T: DeserializeOwned>(value: &JsValue, what: &'static str) -> Result<T, JsValue> {
    refuse_lossy(value, |key, got| Some(Error::invalid(what, format!("{got} at `{key}`"), "what JSON can hold")))?;
    let text = json(value).map_err(|got| Error::invalid(what, got, "a JSON value"))?;
    serde_json::from_str(&text).map_err(|e| {
        let why = e.to_string().split(" at line ").next().unwrap_or_default().to_string();
        Error::invalid(what, js_type(value), format!("what bemrom.d.ts declares ({why})")).into()
    })
}

/// The JSON text of a JavaScript value (`undefined`: `null`), or what the value is.
fn json(value: &JsValue) -> Result<String, String> {
    if value.is_undefined() {
        return Ok("null".into());
    }
    js_sys::JSON::stringify(value).ok().and_then(|t| t.as_string()).ok_or_else(|| js_type(value))
}

/// Refuses what JSON would lose in `value`'s plain objects, each error as `name(dotted key,
/// what it is)` makes it (`None`: left to the JSON's check): a NaN or ±Infinity (written
/// null), a `Map` or `Set` (written `{}`), a BigInt (a TypeError).
fn refuse_lossy(value: &JsValue, name: impl Fn(&str, &'static str) -> Option<Error>) -> Result<(), JsValue> {
    fn walk(value: &JsValue, key: &str, found: &mut Vec<(String, &'static str)>) {
        let v = value.as_f64().unwrap_or(0.0);
        let kinds = [
            (value.is_instance_of::<js_sys::Map>(), "a Map"),
            (value.is_instance_of::<js_sys::Set>(), "a Set"),
            (value.is_bigint(), "a BigInt"),
            (v.is_nan(), "NaN"),
            (v == f64::INFINITY, "Infinity"),
            (v == f64::NEG_INFINITY, "-Infinity"),
        ];
        if let Some(got) = kinds.into_iter().find_map(|(is, got)| is.then_some(got)) {
            found.push((key.to_string(), got));
        } else if value.is_object() && !js_sys::Array::is_array(value) && !js_sys::ArrayBuffer::is_view(value) {
            // (Arrays are the JSON's to check: null is no number. The key's length bounds
            // a cyclic object's depth; JSON.stringify refuses it.)
            for pair in js_sys::Object::entries(value.unchecked_ref()).iter().filter(|_| key.len() < 256) {
                let pair: js_sys::Array = pair.unchecked_into();
                let Some(k) = pair.get(0).as_string() else { continue };
                walk(&pair.get(1), &if key.is_empty() { k } else { format!("{key}.{k}") }, found);
            }
        }
    }
    let mut found = Vec::new();
    walk(value, "", &mut found);
    none_of(found.into_iter().filter_map(|(key, got)| name(&key, got)).collect())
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

/// A configuration (`undefined` or `null`: the default), read as strictly as a file
/// ([`Config::from_json_all`]) once what JSON would lose is refused by field.
fn config_from_js(value: &JsValue) -> Result<Config, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(Config::default());
    }
    refuse_lossy(value, crate::config::unrepresentable)?;
    let text = json(value).map_err(|got| Error::Parse { message: format!("the configuration is {got}") })?;
    Config::from_json_all(&text).map_err(|e| js_errors(&e))
}

/// The case of a configuration ([`config_from_js`], [`Case::new`]): every error at once.
fn case_from_js(value: &JsValue) -> Result<Case, JsValue> {
    Case::new(config_from_js(value)?).map_err(|e| js_errors(&e))
}

/// An SI form ([`from_js`]), a NaN or ±Infinity refused first by its field's name.
fn si_form_from_js(form: &JsValue) -> Result<SiForm, JsValue> {
    let expected = |f: &SiField| format!("a finite number in {} {}", f.valid(), f.unit);
    refuse_lossy(form, |key, got| si_field(key).map(|f| Error::invalid(f.key, got, expected(f))))?;
    from_js(form, "si")
}

/// `out` with properties set on it (typed arrays: one copy, not thousands of numbers).
fn with<'a>(out: JsValue, properties: impl IntoIterator<Item = (&'a str, JsValue)>) -> Reply {
    properties.into_iter().try_for_each(|(k, v)| js_sys::Reflect::set(&out, &k.into(), &v).map(drop))?;
    Ok(out)
}

/// `defaultConfig()`: the default configuration.
#[wasm_bindgen(js_name = defaultConfig, skip_typescript)]
pub fn default_config() -> Reply {
    to_js(&Config::default())
}

/// `validateConfig(config)`: the configuration completed, or every invalid field.
#[wasm_bindgen(js_name = validateConfig, skip_typescript)]
pub fn validate_config(config: JsValue) -> Reply {
    let cfg = config_from_js(&config)?;
    none_of(cfg.validate_all())?;
    to_js(&cfg)
}

/// `configSchema()`: the parameter table and the stages of an analysis.
#[wasm_bindgen(js_name = configSchema, skip_typescript)]
pub fn config_schema() -> Reply {
    with(to_js(&crate::config::schema::schema())?, [("stages", to_js(&crate::analysis::FLUTTER_STAGES)?)])
}

/// `analyze(config, onProgress)`: `Model.build(config).analyze()`.
#[wasm_bindgen(skip_typescript)]
pub fn analyze(config: JsValue, on_progress: Option<Function>) -> Reply {
    JsModel::build(config, on_progress.clone(), JsValue::UNDEFINED)?.analyze(JsValue::UNDEFINED, on_progress)
}

/// `refinedConfigs(config)`: the two configurations of the error estimate.
#[wasm_bindgen(js_name = refinedConfigs, skip_typescript)]
pub fn refined_configs(config: JsValue) -> Reply {
    to_js(&case_from_js(&config)?.refined()?.map(|c| c.config().clone()))
}

/// `speedError(speed, [uc, us])`: the error estimate of a flutter speed.
#[wasm_bindgen(js_name = speedError, skip_typescript)]
pub fn speed_error(speed: f64, refined: Vec<f64>) -> Result<f64, JsValue> {
    let error = || Error::invalid("speed_error", format!("{refined:?}"), "two finite flutter speeds").into();
    let [c, s] = <[f64; 2]>::try_from(&refined[..]).map_err(|_| error())?;
    let finite = [speed, c, s].iter().all(|u| u.is_finite());
    finite.then(|| crate::mesh_error::speed_error(speed, [c, s])).ok_or_else(error)
}

/// `meshWarning(config)`: the warning of a mesh coarser than the auto mesh, or null.
#[wasm_bindgen(js_name = meshWarning, skip_typescript)]
pub fn mesh_warning(config: JsValue) -> Reply {
    to_js(&crate::config::coarse_mesh_warning(&config_from_js(&config)?))
}

/// `marginText(margin)`: an analysis's flutter margin in the CLI's words.
#[wasm_bindgen(js_name = marginText, skip_typescript)]
pub fn margin_text(margin: JsValue) -> Result<String, JsValue> {
    Ok(from_js::<crate::report::Margin>(&margin, "margin")?.summary())
}

/// `branchesCsv(result)`: the branches as the CLI's CSV.
#[wasm_bindgen(js_name = branchesCsv, skip_typescript)]
pub fn branches_csv(result: JsValue) -> Result<String, JsValue> {
    #[derive(serde::Deserialize)]
    struct WithBranches {
        branches: Vec<crate::aeroelastic::Branch>,
    }
    Ok(crate::report::branches_csv(&from_js::<WithBranches>(&result, "result")?.branches))
}

/// `typicalSection(config, aero)`: the 2-D typical section of the Table 1 parameters.
#[wasm_bindgen(js_name = typicalSection, skip_typescript)]
pub fn typical_section(config: JsValue, aero: JsValue) -> Reply {
    use crate::reference::typical_section::{analyze, SectionAero};
    // The case is checked before the speed list is built: `count: 1e9` would allocate
    // 8 GB first.
    let case = Case::for_purpose(config_from_js(&config)?, Purpose::Steady).map_err(|e| js_errors(&e))?;
    let got = if aero.is_undefined() { "nothing".to_string() } else { js_type(&aero) };
    let name =
        aero.as_string().ok_or_else(|| Error::invalid("aero", got, "one of \"theodorsen\", \"jones\", \"steady\""))?;
    to_js(&analyze(&case, SectionAero::parse(&name)?, &case.config().speeds.values())?)
}

/// `meshPanels(config)`: the mesh view's panels (typed arrays), caption and flap.
#[wasm_bindgen(js_name = meshPanels, skip_typescript)]
pub fn mesh_panels(config: JsValue) -> Reply {
    let case = case_from_js(&config)?;
    let mesh = case.wing().mesh(); // the analysis's (AeroModel::build)
    let ((corners, components), (nc, ns)) = (crate::render::mesh_arrays(&mesh), case.panels());
    let properties = [
        ("count", JsValue::from(mesh.panels.len() as f64)),
        ("corners", js_sys::Float64Array::from(&corners[..]).into()),
        ("components", js_sys::Uint8Array::from(&components[..]).into()),
        ("component_names", to_js(&["wing", "tip cap", "body"])?),
        ("chordwise", (nc as f64).into()),
        ("spanwise", (ns as f64).into()),
        ("caption", case.mesh_view_caption(&mesh.components).into()),
        ("flap", to_js(&crate::render::MeshFlap::of_config(case.config()))?),
        ("masses", to_js(&crate::render::MeshMarks::of_config(case.config()).masses)?),
    ];
    with(js_sys::Object::new().into(), properties)
}

/// `Model`: the model handle, built once and asked many questions without a rebuild.
#[wasm_bindgen(js_name = Model, skip_typescript)]
pub struct JsModel {
    inner: crate::model::Model,
    /// The build's stage marks, reported with the first analysis.
    pending: Vec<(String, f64)>,
}

/// Milliseconds from the global's `performance.now()` (a page, a worker, Node: sub-
/// millisecond), else `Date.now()`.
fn now() -> f64 {
    let performance = js_sys::Reflect::get(&js_sys::global(), &"performance".into()).unwrap_or_default();
    let now = js_sys::Reflect::get(&performance, &"now".into()).ok().and_then(|f| f.dyn_into::<Function>().ok());
    now.and_then(|f| f.call0(&performance).ok()?.as_f64()).unwrap_or_else(js_sys::Date::now)
}

/// The core's stage hook: each stage's start marked in `marks` and passed on.
fn marking<'a>(marks: &'a mut Vec<(String, f64)>, on_progress: &'a Option<Function>) -> impl FnMut(&str) + 'a {
    move |stage: &str| {
        marks.push((stage.to_string(), now()));
        let _ = on_progress.as_ref().map(|f| f.call1(&JsValue::NULL, &JsValue::from_str(stage)));
    }
}

#[wasm_bindgen(js_class = Model)]
impl JsModel {
    /// `Model.build(config, onProgress, reference)`: the model of a configuration, of a
    /// wing in SI units with the reference of its conversion.
    pub fn build(config: JsValue, on_progress: Option<Function>, reference: JsValue) -> Result<JsModel, JsValue> {
        let case = match from_js::<Option<SiReference>>(&reference, "reference")? {
            Some(r) => Case::with_reference(config_from_js(&config)?, r).map_err(|e| js_errors(&e))?,
            None => case_from_js(&config)?,
        };
        let mut pending = Vec::new();
        let inner = crate::model::Model::build(&case, &mut marking(&mut pending, &on_progress))?;
        Ok(JsModel { inner, pending })
    }

    /// `model.analyze(config?, onProgress)`: the sweep, the model first updated to `config`.
    pub fn analyze(&mut self, config: JsValue, on_progress: Option<Function>) -> Reply {
        let mut marks = std::mem::take(&mut self.pending);
        if !(config.is_undefined() || config.is_null()) {
            // The case of the new configuration keeps the model's SI reference.
            let case = self.inner.case().with_config(config_from_js(&config)?).map_err(|e| js_errors(&e))?;
            self.inner.update(&case, &mut marking(&mut marks, &on_progress))?;
        }
        let r = self.inner.analyze(false, &mut marking(&mut marks, &on_progress))?;
        let timings = crate::report::stage_durations(&marks, now());
        to_js(&crate::report::Report::new(r, self.inner.case(), timings))
    }

    /// `model.config`: the configuration the model is of.
    #[wasm_bindgen(getter)]
    pub fn config(&self) -> Reply {
        to_js(self.inner.config())
    }

    /// `model.root(speed, branch, options)`: one root's motion and pressure.
    pub fn root(&self, speed: f64, branch: f64, options: JsValue) -> Reply {
        #[derive(serde::Deserialize)]
        struct Options {
            station: Option<f64>,
        }
        if !(branch.is_finite() && branch >= 1.0 && branch.fract() == 0.0 && branch <= 1e6) {
            return Err(Error::invalid("branch", crate::error::short(branch), "a branch number 1, 2, …").into());
        }
        let station = from_js::<Option<Options>>(&options, "station")?.and_then(|o| o.station);
        let mut m = self.inner.root(speed, branch as usize, station)?;
        // The flap on the tip and on the asked section, for drawSection.
        let flap =
            |eta: f64| to_js(&crate::render::SectionFlap::of_root(self.inner.config(), self.inner.modes(), &m.q, eta));
        let flaps = [("tip_flap", flap(1.0)?), ("section_flap", flap(station.unwrap_or(1.0))?)];
        let typed = |v: &mut Vec<f64>| js_sys::Float64Array::from(&std::mem::take(v)[..]).into();
        let arrays: Vec<(&str, JsValue)> = RootMode::ARRAYS.into_iter().zip(m.arrays_mut().map(typed)).collect();
        with(to_js(&m)?, arrays.into_iter().chain(flaps))
    }

    /// `model.timeResponse(spec)`: the free response.
    #[wasm_bindgen(js_name = timeResponse)]
    pub fn time_response(&self, spec: JsValue) -> Reply {
        to_js(&self.inner.time_response(&from_js(&spec, "spec")?).map_err(|e| js_errors(&e))?)
    }

    /// `model.frequencyResponse(spec)`: every output's response to a gust or to the
    /// flap's command, full order.
    #[wasm_bindgen(js_name = frequencyResponse)]
    pub fn frequency_response(&self, spec: JsValue) -> Reply {
        let spec = from_js(&spec, "spec")?;
        to_js(&crate::analysis::frequency_response(&self.inner, &spec, &mut |_| {}).map_err(|e| js_errors(&e))?)
    }

    /// `model.gust(spec, speed)`: a discrete gust's time histories and peaks.
    pub fn gust(&self, spec: JsValue, speed: Option<f64>) -> Reply {
        let spec = from_js(&spec, "spec")?;
        to_js(&crate::analysis::gust(&self.inner, &spec, speed, &mut |_| {}).map_err(|e| js_errors(&e))?)
    }

    /// `model.tunedGust(spec, speed, onProgress)`: each output's peaks over a sweep of
    /// the gust's length.
    #[wasm_bindgen(js_name = tunedGust)]
    pub fn tuned_gust(&self, spec: JsValue, speed: Option<f64>, on_progress: Option<Function>) -> Reply {
        let spec = from_js(&spec, "spec")?;
        let mut marks = Vec::new();
        let r = crate::analysis::tuned_gust(&self.inner, &spec, speed, &mut marking(&mut marks, &on_progress));
        to_js(&r.map_err(|e| js_errors(&e))?)
    }

    /// `model.turbulence(spec, speed, held)`: continuous turbulence's RMS, Ā, N₀ and
    /// spectra; a wing in SI units has its SI scales, as a gust's record does.
    pub fn turbulence(&self, spec: JsValue, speed: Option<f64>, held: Option<bool>) -> Reply {
        let spec = from_js(&spec, "spec")?;
        let held = held.unwrap_or(false);
        let r = crate::analysis::turbulence(&self.inner, &spec, speed, held, &mut |_| {}).map_err(|e| js_errors(&e))?;
        to_js(&r)
    }

    /// `model.stateSpace(speed)`: the aeroelastic system as a state space.
    #[wasm_bindgen(js_name = stateSpace)]
    pub fn state_space(&self, speed: f64) -> Reply {
        to_js(&crate::analysis::state_space_of(&self.inner, Some(speed), &mut |_| {})?)
    }

    /// `model.studyPoint(point)`: one point of a study plan.
    #[wasm_bindgen(js_name = studyPoint)]
    pub fn study_point(&mut self, point: JsValue) -> Reply {
        let planned = from_js(&point, "point")?;
        let built = std::mem::take(&mut self.pending).into_iter().map(|(s, _)| s).collect();
        to_js(&crate::study::point_on(&mut self.inner, &planned, built)?)
    }
}

/// `stateSpace(config, speed)`: the state space of a configuration (built for it).
#[wasm_bindgen(js_name = stateSpace, skip_typescript)]
pub fn state_space(config: JsValue, speed: f64) -> Reply {
    to_js(&crate::analysis::state_space(&case_from_js(&config)?, Some(speed), &mut |_| {})?)
}

/// `structureConfig(structure, air, config)`: a structure in SI units on `config`.
#[wasm_bindgen(js_name = structureConfig, skip_typescript)]
pub fn structure_config(structure: JsValue, air: JsValue, config: JsValue) -> Reply {
    use crate::structure::air::{structure_in_air, Air};
    let base = config_from_js(&config)?;
    let air = from_js::<Option<crate::structure::si_form::AirFlags>>(&air, "air")?;
    let air = air.map_or(Ok(None), |a| Air::from_fields(a.altitude_km, a.density))?;
    let text = json(&structure).map_err(|got| Error::invalid("structure", got, "an object of numbers"))?;
    let (d, atmosphere) = structure_in_air(&text, air)?;
    let (config, scales) = d.apply(&base)?;
    let reference = to_js(&SiReference::new(&scales, d.density, atmosphere))?;
    with(js_sys::Object::new().into(), [("config", to_js(&config)?), ("reference", reference)])
}

/// `siResults(analysis, reference)`: an analysis in SI units.
#[wasm_bindgen(js_name = siResults, skip_typescript)]
pub fn si_results(analysis: JsValue, reference: JsValue) -> Reply {
    let report: crate::report::Report = from_js(&analysis, "analysis")?;
    let reference: SiReference = from_js(&reference, "reference")?;
    reference.validate()?;
    to_js(&crate::report::SiResults::of(&report, &reference))
}

/// `siSchema()`: the SI form's table.
#[wasm_bindgen(js_name = siSchema, skip_typescript)]
pub fn si_schema() -> Reply {
    to_js(&crate::structure::si_form::si_schema())
}

/// `siConfig(form, config)`: the SI form's wing on `config`.
#[wasm_bindgen(js_name = siConfig, skip_typescript)]
pub fn si_config(form: JsValue, config: JsValue) -> Reply {
    let base = config_from_js(&config)?;
    to_js(&si_form_from_js(&form)?.apply(&base).map_err(|e| js_errors(&e))?)
}

/// `siForm(config, kept, reference)`: the inverse of `siConfig` for a kept reference.
#[wasm_bindgen(js_name = siForm, skip_typescript)]
pub fn si_form(config: JsValue, kept: JsValue, reference: JsValue) -> Reply {
    let (cfg, kept) = (config_from_js(&config)?, si_form_from_js(&kept)?);
    to_js(&SiForm::from_config(&cfg, &kept, &from_js(&reference, "reference")?)?)
}

/// `studyPlan(config, spec)`: a parameter study checked and planned.
#[wasm_bindgen(js_name = studyPlan, skip_typescript)]
pub fn study_plan(config: JsValue, spec: JsValue) -> Reply {
    let case = case_from_js(&config)?;
    to_js(&crate::study::plan(&case, &from_js(&spec, "study")?)?)
}

/// `studyResult(plan, points)`: a study's result from its points'.
#[wasm_bindgen(js_name = studyResult, skip_typescript)]
pub fn study_result(plan: JsValue, points: JsValue) -> Reply {
    let plan: crate::study::Plan = from_js(&plan, "plan")?;
    to_js(&crate::study::assemble_checked(&plan, from_js(&points, "points")?)?)
}

/// `studyCsv(result)`: a study's result as the CLI's CSV.
#[wasm_bindgen(js_name = studyCsv, skip_typescript)]
pub fn study_csv(result: JsValue) -> Result<String, JsValue> {
    Ok(from_js::<crate::study::StudyResult>(&result, "result")?.csv())
}

// ---- the drawings: the figures of crate::render on a canvas --------------------------

thread_local! {
    /// What `drawPlots` painted last.
    static LAST_PLOTS: RefCell<Option<Drawn>> = const { RefCell::new(None) };
}

/// The outputs `names` (an array of output names; `undefined` or `null`: the figures'
/// default ones) of a result whose outputs are `available`.
fn outputs_from_js(names: &JsValue, available: Vec<&str>) -> Result<Vec<usize>, JsValue> {
    let names: Option<Vec<String>> = from_js(names, "outputs")?;
    Ok(crate::render::select(&available, &names.unwrap_or_default())?)
}

/// `drawGust(canvas, response, outputs)`: a gust's histories.
#[wasm_bindgen(js_name = drawGust, skip_typescript)]
pub fn draw_gust(canvas: &HtmlCanvasElement, response: JsValue, outputs: JsValue) -> Result<(), JsValue> {
    let r: crate::aeroelastic::gust::GustResponse = from_js(&response, "response")?;
    let chosen = outputs_from_js(&outputs, r.outputs.iter().map(|o| o.name.as_str()).collect())?;
    canvas::draw(canvas, |w, h| crate::render::gust_figure(&r, &chosen, w, h, None))
}

/// `drawBode(canvas, response, outputs)`: a frequency response's gain and phase.
#[wasm_bindgen(js_name = drawBode, skip_typescript)]
pub fn draw_bode(canvas: &HtmlCanvasElement, response: JsValue, outputs: JsValue) -> Result<(), JsValue> {
    let r: crate::aeroelastic::response::FrequencyResponse = from_js(&response, "response")?;
    let chosen = outputs_from_js(&outputs, r.outputs.iter().map(|o| o.name.as_str()).collect())?;
    canvas::draw(canvas, |w, h| crate::render::bode_figure(&r, &chosen, w, h, None))
}

/// `drawTuned(canvas, sweep, outputs)`: a tuned-gust sweep's peaks against H.
#[wasm_bindgen(js_name = drawTuned, skip_typescript)]
pub fn draw_tuned(canvas: &HtmlCanvasElement, sweep: JsValue, outputs: JsValue) -> Result<(), JsValue> {
    let r: crate::aeroelastic::gust::TunedGust = from_js(&sweep, "sweep")?;
    let chosen = outputs_from_js(&outputs, r.outputs.iter().map(|o| o.name.as_str()).collect())?;
    canvas::draw(canvas, |w, h| crate::render::tuned_figure(&r, &chosen, w, h, None))
}

/// `drawPsd(canvas, response, outputs)`: turbulence's spectra.
#[wasm_bindgen(js_name = drawPsd, skip_typescript)]
pub fn draw_psd(canvas: &HtmlCanvasElement, response: JsValue, outputs: JsValue) -> Result<(), JsValue> {
    let r: crate::aeroelastic::turbulence::TurbulenceResponse = from_js(&response, "response")?;
    let chosen = outputs_from_js(&outputs, r.outputs.iter().map(|o| o.name.as_str()).collect())?;
    canvas::draw(canvas, |w, h| crate::render::psd_figure(&r, &chosen, w, h, None))
}

/// A typed-array property of what `meshPanels` or `Model.root` returns, copied once.
fn typed<A: JsCast>(obj: &JsValue, key: &'static str) -> Result<A, JsValue> {
    let v = js_sys::Reflect::get(obj, &key.into())?;
    v.dyn_into().map_err(|v| Error::invalid(key, js_type(&v), "a typed array: meshPanels' or Model.root's").into())
}

/// The corners and components of what `meshPanels` returns.
fn mesh_from_js(mesh: &JsValue) -> Result<(Vec<f64>, Vec<u8>), JsValue> {
    let corners = typed::<js_sys::Float64Array>(mesh, "corners")?.to_vec();
    let components = typed::<js_sys::Uint8Array>(mesh, "components")?.to_vec();
    if corners.len() != 12 * components.len() || corners.iter().any(|v| !v.is_finite()) {
        let got = format!("{} numbers for {} panels", corners.len(), components.len());
        return Err(Error::invalid("corners", got, "12 finite numbers a panel, one component a panel").into());
    }
    Ok((corners, components))
}

/// `drawPlots(canvas, analysis, overlays)`: the U-g and U-ω graphs.
#[wasm_bindgen(js_name = drawPlots, skip_typescript)]
pub fn draw_plots(canvas: &HtmlCanvasElement, analysis: JsValue, overlays: JsValue) -> Result<(), JsValue> {
    let overlays = from_js::<Option<_>>(&overlays, "overlays")?.unwrap_or_default();
    let drawn = canvas::plots(canvas, &from_js(&analysis, "analysis")?, &overlays)?;
    LAST_PLOTS.with(|l| *l.borrow_mut() = Some(drawn));
    Ok(())
}

/// `lastPlotsFigure()`: what `drawPlots` painted last, or null.
#[wasm_bindgen(js_name = lastPlotsFigure, skip_typescript)]
pub fn last_plots_figure() -> Reply {
    LAST_PLOTS.with(|l| to_js(&*l.borrow()))
}

/// `drawMesh(canvas, mesh)`: the panels of `meshPanels`, and its flap (absent or null:
/// none).
#[wasm_bindgen(js_name = drawMesh, skip_typescript)]
pub fn draw_mesh(canvas: &HtmlCanvasElement, mesh: JsValue) -> Result<(), JsValue> {
    let (corners, components) = mesh_from_js(&mesh)?;
    let flap: Option<crate::render::MeshFlap> = from_js(&js_sys::Reflect::get(&mesh, &"flap".into())?, "flap")?;
    let masses = js_sys::Reflect::get(&mesh, &"masses".into())?;
    let masses: Vec<crate::render::MeshMass> =
        if masses.is_undefined() || masses.is_null() { Vec::new() } else { from_js(&masses, "masses")? };
    let marks = crate::render::MeshMarks { flap, masses };
    canvas::draw(canvas, |w, h| crate::render::mesh_figure(&corners, &components, &marks, w, h, ""))
}

/// `drawMode(canvas, mesh, root, options)`: a root's motion on the mesh, coloured by ΔC_p.
#[wasm_bindgen(js_name = drawMode, skip_typescript)]
pub fn draw_mode(canvas: &HtmlCanvasElement, mesh: JsValue, root: JsValue, options: JsValue) -> Result<(), JsValue> {
    // The root's small fields through the JSON of a copy without its typed arrays.
    let small = js_sys::Object::assign(&js_sys::Object::new(), root.unchecked_ref());
    for k in RootMode::ARRAYS {
        js_sys::Reflect::delete_property(&small, &k.into())?;
    }
    let mut m: RootMode = from_js(&small.into(), "root")?;
    for (k, v) in RootMode::ARRAYS.into_iter().zip(m.arrays_mut()) {
        *v = typed::<js_sys::Float64Array>(&root, k)?.to_vec();
    }
    let (corners, components) = mesh_from_js(&mesh)?;
    let options: Option<MotionOptions> = from_js(&options, "options")?;
    canvas::mode(canvas, (&corners, &components), &m, &options.unwrap_or_default())
}

/// `drawSection(canvas, root, options)`: a root's section in 2-D, with its flap
/// (`tip_flap` or `section_flap`; absent or null: none).
#[wasm_bindgen(js_name = drawSection, skip_typescript)]
pub fn draw_section(canvas: &HtmlCanvasElement, root: JsValue, options: JsValue) -> Result<(), JsValue> {
    let o = from_js::<Option<MotionOptions>>(&options, "options")?.unwrap_or_default();
    let (key, flap_key) = if o.section { ("section", "section_flap") } else { ("tip", "tip_flap") };
    let section = js_sys::Reflect::get(&root, &key.into())?;
    let flap: Option<crate::render::SectionFlap> = from_js(&js_sys::Reflect::get(&root, &flap_key.into())?, "flap")?;
    canvas::section(canvas, &from_js(&section, "root")?, flap.as_ref(), &o)
}

/// `drawTimeResponse(canvas, response)`: a free response.
#[wasm_bindgen(js_name = drawTimeResponse, skip_typescript)]
pub fn draw_time_response(canvas: &HtmlCanvasElement, response: JsValue) -> Result<(), JsValue> {
    canvas::time_response(canvas, &from_js(&response, "response")?)
}

/// `drawStudy(canvas, result)`: a parameter study's figure.
#[wasm_bindgen(js_name = drawStudy, skip_typescript)]
pub fn draw_study(canvas: &HtmlCanvasElement, result: JsValue) -> Result<(), JsValue> {
    let r: crate::study::StudyResult = from_js(&result, "result")?;
    canvas::draw(canvas, |w, h| crate::render::study_figure(&r, w, h, None))
}

/// `studyFigure(result, width, height)`: what `drawStudy` paints, as data.
#[wasm_bindgen(js_name = studyFigure, skip_typescript)]
pub fn study_figure(result: JsValue, width: f64, height: f64) -> Reply {
    let r: crate::study::StudyResult = from_js(&result, "result")?;
    if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0 && width <= 1e4 && height <= 1e4) {
        return Err(Error::invalid("width", format!("{width} × {height}"), "a size in (0, 10000] CSS pixels").into());
    }
    to_js(&crate::render::study_figure(&r, width, height, None))
}
