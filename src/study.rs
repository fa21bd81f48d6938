//! Parameter studies: the flutter speed, frequency and divergence speed against one
//! numeric field of the configuration, optionally for a few values of a second field
//! (a *series*: one curve each).
//!
//! The contract:
//!
//! * A [`StudySpec`] names a field of the parameter table ([`crate::config::schema`]) and
//!   its values (a list, or `MIN:MAX:N` evenly spaced, ends included); [`plan`] checks it
//!   against the field's kind and range (each point's configuration is validated like
//!   any other, so an error names the field and its valid range), caps the count at
//!   [`MAX_POINTS`] and the estimated CPU time ([`crate::resources`]) at
//!   [`STUDY_TIME_LIMIT`].
//! * Each point is the base configuration with the field (and the series' field) set,
//!   analysed exactly as `bemrom flutter` analyses it ([`crate::analysis::flutter`],
//!   docs/method.md §5–§7): its `flutter` is the report's flutter point
//!   ([`crate::report::Report`]), its `divergence` U_D.
//! * Points are run through a [`crate::model::Model`] kept from one point to the next
//!   ([`Model::update`] redoes only what the change needs, [`Param::rebuilds`]): a study
//!   of a structural field (Table 1, n_q, n_e) or of the speeds builds the aerodynamic
//!   ROM once per run of points that share it. The work order puts such points next to
//!   each other; the result is the same as fresh analyses (the ROM of a geometry is
//!   deterministic), which `tests/study.rs` checks to 1e-12.
//! * Natively the points run on threads ([`run`]), each thread a contiguous chunk of the
//!   work order with its own model; the numbers equal the sequential run's exactly.
//!   The page runs the same [`point`] in a pool of Web Workers and [`assemble`]s the
//!   result in the same way.
//! * A *branch switch* is where the flutter branch (its in-vacuo mode) changes between
//!   two neighbouring points of a curve: the switch lies between them ([`Switch`]).
//!
//! ```
//! use bemrom::study::{self, StudySpec, Values};
//! use bemrom::{Case, Config, MeshSpec};
//! let cfg = Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 4 }, ..Config::default() };
//! let spec = StudySpec { param: "x_alpha".into(), values: Values::Text("0.1:0.3:3".into()), series: None };
//! let result = study::run(&Case::new(cfg).unwrap(), &spec).unwrap();
//! let speeds: Vec<f64> = result.points.iter().map(|p| p.flutter.as_ref().unwrap().speed).collect();
//! // The c.g. further aft of the elastic axis lowers the flutter speed.
//! assert!(speeds.windows(2).all(|w| w[1] < w[0]), "{speeds:?}");
//! // A field out of its range is the user's field's error.
//! let bad = StudySpec { param: "x_alpha".into(), values: Values::Text("0.1:9:3".into()), series: None };
//! assert!(study::run(&Case::new(Config::default()).unwrap(), &bad).is_err());
//! ```

use serde::{Deserialize, Serialize};

use crate::aeroelastic::flutter::FlutterPoint;
use crate::case::Case;
use crate::config::schema::{self, Access, Param, Rebuilds};
use crate::config::{Config, MeshPreset, MeshSpec};
use crate::error::{short, Error, Result};
use crate::model::Model;

/// Most points of a study (all series together).
pub const MAX_POINTS: usize = 400;

/// Largest estimated CPU time of a whole study on one core of the development machine,
/// in seconds ([`crate::resources::estimate`]): ten minutes, ten times one run's limit.
/// A study beyond it is almost always a count or a mesh chosen by mistake.
pub const STUDY_TIME_LIMIT: f64 = 600.0;

/// The values of a field: a list, `"MIN:MAX:N"` (or a list `"v1,v2,…"`) as text, or an
/// evenly spaced range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Values {
    /// The values as given.
    List(Vec<f64>),
    /// `MIN:MAX:N` or `v1,v2,…`.
    Text(String),
    /// `count` values from `min` to `max`, ends included.
    Range {
        /// First value.
        min: f64,
        /// Last value.
        max: f64,
        /// How many (≥ 1; 1 gives `min`).
        count: usize,
    },
}

/// A study: the field to vary, its values, and optionally one more field with a few
/// values, one curve each.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySpec {
    /// The key of a numeric field of the parameter table (dotted for nested fields).
    pub param: String,
    /// Its values.
    pub values: Values,
    /// The second field and its values: one curve each.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<SeriesSpec>,
}

/// The second field of a study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesSpec {
    /// The key of a numeric field, not the study's own.
    pub param: String,
    /// Its values.
    pub values: Values,
}

/// A field of a study as its result names it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Field {
    /// The key (`aspect_ratio`).
    pub key: String,
    /// The symbol, in the figures' markup (`x_α`).
    pub symbol: String,
    /// The unit (`–` when dimensionless).
    pub unit: String,
    /// Its value in the base configuration (the page marks it).
    pub current: f64,
    /// The values studied, increasing.
    pub values: Vec<f64>,
}

/// One point of the work order: where it goes and its configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannedPoint {
    /// The study field's value.
    pub value: f64,
    /// The series field's value, in a study with a series.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<f64>,
    /// Where it is, in words (`aspect_ratio = 0.5, body_diameter_ratio = 0.4`).
    pub label: String,
    /// The configuration analysed.
    pub config: Config,
    /// Its case, checked when the plan was made (absent in a point read back from JSON,
    /// which [`point`] checks then).
    #[serde(skip)]
    pub case: Option<Case>,
}

impl PlannedPoint {
    /// The point's case: the plan's, or (read back from JSON) its configuration's.
    fn case(&self) -> Result<std::borrow::Cow<'_, Case>> {
        match &self.case {
            Some(case) => Ok(std::borrow::Cow::Borrowed(case)),
            None => Case::new(self.config.clone())
                .map(std::borrow::Cow::Owned)
                .map_err(|e| at_point(Error::first(e), &self.label)),
        }
    }
}

/// A checked study: the fields and every point's configuration in the work order. Read
/// back from JSON (the JS API's `studyResult`), its points' cases are checked again
/// only where a point is run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The field varied.
    pub param: Field,
    /// The series' field, when asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<Field>,
    /// The points in the order they are best run: neighbours that share the aerodynamic
    /// ROM next to each other.
    pub points: Vec<PlannedPoint>,
    /// The estimated CPU seconds of the whole study, run in this order on one core.
    pub seconds: f64,
    /// The mesh every point is run on (chordwise panels a surface, spanwise strips) when
    /// the base mesh is `auto`: the finest the auto mesh takes over the study's points,
    /// held, so that its switches (at t/c 0.1 and AR 1) are not steps in the curves.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_mesh: Option<[usize; 2]>,
}

/// One point's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyPoint {
    /// The study field's value.
    pub value: f64,
    /// The series field's value, in a study with a series.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<f64>,
    /// The flutter point, as `bemrom flutter`'s JSON has it (U_F, ω_F, k_F, branch), or
    /// `None` (no crossing in the sweep, or a branch unstable at its first speed: see
    /// `warnings`).
    pub flutter: Option<FlutterPoint>,
    /// U_D/(bω_θ), if the static stiffness vanishes at some speed.
    pub divergence: Option<f64>,
    /// The report's warnings.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// The stages this point ran (after a kept ROM: structure, coupling, sweep).
    #[serde(default)]
    pub stages: Vec<String>,
}

/// Where the flutter branch changes along a curve: between two neighbouring points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Switch {
    /// The curve's series value, in a study with a series.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<f64>,
    /// The two values the switch lies between (increasing).
    pub between: [f64; 2],
    /// The flutter branch at `between[0]`.
    pub from: usize,
    /// The flutter branch at `between[1]`.
    pub to: usize,
}

/// A study's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyResult {
    /// The field varied.
    pub param: Field,
    /// The series' field, when asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<Field>,
    /// The points computed, curve by curve (series value, then value, increasing).
    pub points: Vec<StudyPoint>,
    /// The branch switches along each curve.
    pub switches: Vec<Switch>,
    /// The mesh held over the study ([`Plan::held_mesh`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub held_mesh: Option<[usize; 2]>,
}

/// The numeric fields a study may vary.
fn numeric_keys() -> Vec<&'static str> {
    schema::PARAMS.iter().filter(|p| !matches!(p.access, Access::Choice { .. })).map(|p| p.key).collect()
}

/// What a study varies: a numeric field of the parameter table, or one cell of one of
/// the base's tables (`point_masses.N.column`, a row the base has:
/// [`crate::config::tables`]).
#[derive(Clone)]
pub enum Knob {
    /// A field of [`schema::PARAMS`].
    Param(&'static Param),
    /// Cell (`row`, `column`) of `table`.
    Cell {
        /// `KEY.N.column`.
        key: String,
        /// The table.
        table: &'static dyn crate::config::tables::ConfigTable,
        /// N.
        row: usize,
        /// The column's name.
        column: String,
        /// Its symbol and unit.
        label: (&'static str, &'static str),
    },
}

impl Knob {
    /// Its key.
    pub fn key(&self) -> &str {
        match self {
            Knob::Param(p) => p.key,
            Knob::Cell { key, .. } => key,
        }
    }

    fn symbol(&self) -> &'static str {
        match self {
            Knob::Param(p) => p.symbol,
            Knob::Cell { label, .. } => label.0,
        }
    }

    fn unit(&self) -> &'static str {
        match self {
            Knob::Param(p) => p.unit,
            Knob::Cell { label, .. } => label.1,
        }
    }

    fn integer(&self) -> bool {
        matches!(self, Knob::Param(p) if matches!(p.access, Access::Integer { .. }))
    }

    fn rebuilds(&self) -> Rebuilds {
        match self {
            Knob::Param(p) => p.rebuilds(),
            Knob::Cell { .. } => Rebuilds::Structure,
        }
    }

    /// Sets it in `cfg` to `v` (a count's integer value; [`values_of`] checked it).
    fn set(&self, cfg: &mut Config, v: f64) {
        match self {
            Knob::Param(p) => match p.access {
                Access::Number { set, .. } => set(cfg, v),
                Access::Integer { set, .. } => set(cfg, v as usize),
                Access::Choice { .. } => {}
            },
            Knob::Cell { table, row, column, .. } => table.set_cell(cfg, *row, column, v),
        }
    }

    /// Its value in `cfg` as a number (a choice's: NaN).
    fn value(&self, cfg: &Config) -> f64 {
        match self {
            Knob::Param(p) => match p.get(cfg) {
                schema::Value::Number(v) => v,
                schema::Value::Integer(v) => v as f64,
                schema::Value::Choice(_) => f64::NAN,
            },
            Knob::Cell { table, row, column, .. } => table.cell(cfg, *row, column).unwrap_or(f64::NAN),
        }
    }
}

/// What `key` varies on `base`: an unknown key is the configuration's own error
/// ([`Error::UnknownKey`], the keys listed), a choice or a point mass `base` lacks a
/// typed error of `field`.
fn numeric_param(key: &str, field: &'static str, base: &Config) -> Result<Knob> {
    if let Some(table) = crate::config::tables::of_key(key) {
        let rest = &key[table.key().len()..];
        let mut parts = rest.trim_start_matches('.').splitn(2, '.');
        let (row, name) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
        let rows = table.len(base);
        return match (row.parse::<usize>().ok().filter(|&r| r < rows), table.column(name)) {
            (Some(row), Some(label)) => {
                Ok(Knob::Cell { key: key.to_string(), table, row, column: name.to_string(), label })
            }
            _ => {
                let names: Vec<String> = table.entry().columns.iter().map(|c| format!(".{}", c.name)).collect();
                Err(Error::invalid(
                    field,
                    crate::error::quoted(key),
                    format!(
                        "{}.N{} with N a row of the configuration's {rows} rows of {}",
                        table.key(),
                        names.join(", "),
                        table.key()
                    ),
                ))
            }
        };
    }
    let keys = numeric_keys();
    match schema::param(key) {
        None => Err(Error::UnknownKey { key: key.to_string(), hint: crate::config::keys_hint(key, &keys) }),
        Some(p) if matches!(p.access, Access::Choice { .. }) => Err(Error::invalid(
            field,
            crate::error::quoted(key),
            format!("a numeric field (not a choice): {}", keys.join(", ")),
        )),
        Some(p) => Ok(Knob::Param(p)),
    }
}

/// The values of `v` for parameter `p`, increasing and each once: finite; a count's
/// integers (a range's rounded); at most [`MAX_POINTS`]. `field`
/// names the spec's field in errors.
pub fn values_of(v: &Values, p: &Knob, field: &'static str) -> Result<Vec<f64>> {
    let integer = p.integer();
    let range = |min: f64, max: f64, count: usize| -> Result<Vec<f64>> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(Error::invalid(
                field,
                format!("{}:{}:{count}", short(min), short(max)),
                "finite ends MIN:MAX:N",
            ));
        }
        if !(1..=MAX_POINTS).contains(&count) {
            return Err(Error::invalid(field, format!("N = {count}"), format!("a count N in [1, {MAX_POINTS}]")));
        }
        let n = count.max(2) - 1;
        let mut out: Vec<f64> = (0..count).map(|i| tidy(min + (max - min) * i as f64 / n as f64, min, max)).collect();
        if count > 1 {
            out[count - 1] = max;
        }
        if integer {
            out.iter_mut().for_each(|x| *x = x.round());
        }
        Ok(out)
    };
    let list = |xs: &[f64]| -> Result<Vec<f64>> {
        if xs.is_empty() || xs.len() > MAX_POINTS {
            return Err(Error::invalid(field, format!("{} values", xs.len()), format!("1 to {MAX_POINTS} values")));
        }
        for x in xs {
            if !x.is_finite() {
                return Err(Error::invalid(field, short(*x), format!("finite values of `{}`", p.key())));
            }
            if integer && x.fract() != 0.0 {
                return Err(Error::invalid(field, short(*x), format!("integers: `{}` is a count", p.key())));
            }
        }
        Ok(xs.to_vec())
    };
    let mut out = match v {
        Values::List(xs) => list(xs),
        Values::Range { min, max, count } => range(*min, *max, *count),
        Values::Text(text) => {
            let bad =
                || Error::invalid(field, crate::error::quoted(text), "MIN:MAX:N (e.g. 0.5:7:20) or V1,V2,… (numbers)");
            let num = |s: &str| s.trim().replace('−', "-").parse::<f64>().map_err(|_| bad());
            if text.contains(':') {
                let parts: Vec<&str> = text.split(':').collect();
                let [a, b, n] = parts.as_slice() else { return Err(bad()) };
                let count = n.trim().parse::<usize>().map_err(|_| bad())?;
                range(num(a)?, num(b)?, count)
            } else {
                list(&text.split(',').map(num).collect::<Result<Vec<f64>>>()?)
            }
        }
    }?;
    // Increasing, each once: a curve is drawn, and its switches found, in this order.
    out.sort_by(f64::total_cmp);
    out.dedup();
    Ok(out)
}

/// A value of an evenly spaced range as a person writes it: 12 significant digits
/// (0.1:2:20 gives 0.8, not 0.7999999999999999), and 0 within round-off of zero.
fn tidy(v: f64, min: f64, max: f64) -> f64 {
    if v.abs() <= 1e-12 * min.abs().max(max.abs()) {
        return 0.0;
    }
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// The error `e` of the point `label` of a study: the same error, saying where.
fn at_point(e: Error, label: &str) -> Error {
    let at = |text: String| format!("{text} (at the study's point {label})");
    match e {
        Error::InvalidParameter { name, value, expected } => {
            Error::InvalidParameter { name, value: at(value), expected }
        }
        Error::TooCostly { parameter, value, cost, advice } => {
            Error::TooCostly { parameter, value: at(value), cost, advice }
        }
        Error::Numerical { what } => Error::Numerical { what: at(what) },
        e => e,
    }
}

fn field(p: &Knob, base: &Config, values: Vec<f64>) -> Field {
    Field {
        key: p.key().to_string(),
        symbol: p.symbol().to_string(),
        unit: p.unit().to_string(),
        current: p.value(base),
        values,
    }
}

/// Checks `spec` on the (valid) base configuration `base`: the fields, their values,
/// every point's configuration (the first error names its field and range), the count
/// and the estimated time; returns the points in the work order.
pub fn plan(base_case: &Case, spec: &StudySpec) -> Result<Plan> {
    let base = base_case.config();
    let p = &numeric_param(&spec.param, "study.param", base)?;
    let values = values_of(&spec.values, p, "study.values")?;
    let series = match &spec.series {
        Some(s) => {
            let q = numeric_param(&s.param, "study.series", base)?;
            if q.key() == p.key() {
                return Err(Error::invalid(
                    "study.series",
                    crate::error::quoted(&s.param),
                    format!("a field other than the study's own `{}`", p.key()),
                ));
            }
            let values = values_of(&s.values, &q, "study.series")?;
            Some((q, values))
        }
        None => None,
    };
    let curves: Vec<Option<f64>> = match &series {
        Some((_, vs)) => vs.iter().map(|v| Some(*v)).collect(),
        None => vec![None],
    };
    let total = values.len() * curves.len();
    if total > MAX_POINTS {
        return Err(Error::invalid(
            "study.values",
            format!("{} × {} = {total} points", values.len(), curves.len()),
            format!("at most {MAX_POINTS} points in all"),
        ));
    }
    // The work order: points sharing the aerodynamic ROM next to each other. A study of
    // a structural field runs curve by curve; one of an aerodynamic field with a
    // structural series runs value by value (the series then shares the ROM).
    let series_major = match &series {
        Some((q, _)) => p.rebuilds() <= Rebuilds::Structure || q.rebuilds() > Rebuilds::Structure,
        None => true,
    };
    let mut order: Vec<(f64, Option<f64>)> = Vec::with_capacity(total);
    if series_major {
        for s in &curves {
            order.extend(values.iter().map(|v| (*v, *s)));
        }
    } else {
        for v in &values {
            order.extend(curves.iter().map(|s| (*v, *s)));
        }
    }
    let mut configs = Vec::with_capacity(total);
    for (v, s) in order {
        let mut cfg = base.clone();
        p.set(&mut cfg, v);
        if let (Some((q, _)), Some(s)) = (&series, s) {
            q.set(&mut cfg, s);
        }
        configs.push((v, s, cfg));
    }
    // An auto mesh is resolved once for the whole study, to the finest counts its points
    // would take: a curve then shows the physics, not the rule's switches (Plan::held_mesh).
    let held_mesh = (base.mesh == MeshSpec::Preset(MeshPreset::Auto)).then(|| {
        configs.iter().fold([0, 0], |[c, s], (_, _, cfg)| {
            let (nc, ns) = crate::config::auto_panels(cfg.thickness_ratio, cfg.aspect_ratio);
            [c.max(nc), s.max(ns)]
        })
    });
    let mut points = Vec::with_capacity(total);
    for (v, s, mut cfg) in configs {
        if let Some([chordwise, spanwise]) = held_mesh {
            cfg.mesh = MeshSpec::Custom { chordwise, spanwise };
        }
        let mut label = format!("{} = {}", p.key(), short(v));
        if let (Some((q, _)), Some(s)) = (&series, s) {
            label.push_str(&format!(", {} = {}", q.key(), short(s)));
        }
        let case = base_case.with_config(cfg.clone()).map_err(|e| at_point(Error::first(e), &label))?;
        points.push(PlannedPoint { value: v, series: s, label, config: cfg, case: Some(case) });
    }
    let seconds = estimated_seconds(&points);
    if seconds > STUDY_TIME_LIMIT {
        let each = seconds / total as f64;
        let fits = ((STUDY_TIME_LIMIT / each).floor() as usize).max(1);
        return Err(Error::TooCostly {
            parameter: "study.values",
            value: format!("{total} points"),
            cost: format!(
                "about {} of CPU time, over the study's limit of {}",
                crate::resources::seconds_text(seconds),
                crate::resources::seconds_text(STUDY_TIME_LIMIT)
            ),
            advice: format!("at most {fits} points, or a coarser mesh"),
        });
    }
    Ok(Plan {
        param: field(p, base, values),
        series: series.map(|(q, vs)| field(&q, base, vs)),
        points,
        seconds,
        held_mesh,
    })
}

/// The estimated CPU seconds of the points run in order through one model: each point
/// costs the stages from the first its change from the previous point invalidates.
fn estimated_seconds(points: &[PlannedPoint]) -> f64 {
    let stages = crate::analysis::FLUTTER_STAGES;
    let mut prev: Option<&Config> = None;
    let mut total = 0.0;
    for pt in points {
        let est = crate::resources::estimate_config(&pt.config);
        let first = match prev.map(|c| schema::rebuilds_between(c, &pt.config)) {
            None => 0,
            Some(None) => stages.len() - 1,
            Some(Some(r)) => stages.iter().position(|s| *s == r.first_stage()).unwrap_or(0),
        };
        total += est.stages[first..].iter().map(|s| s.seconds).sum::<f64>();
        prev = Some(&pt.config);
    }
    total
}

/// Analyses one point through `model` (built on the first call, then updated: only what
/// the change needs is redone), as `bemrom flutter` would.
pub fn point(model: &mut Option<Model>, planned: &PlannedPoint) -> Result<StudyPoint> {
    match model {
        Some(m) => point_on(m, planned, Vec::new()),
        None => {
            let mut built = Vec::new();
            let m = Model::build(planned.case()?.as_ref(), &mut |s| built.push(s.to_string()))
                .map_err(|e| at_point(e, &planned.label))?;
            point_on(model.insert(m), planned, built)
        }
    }
}

/// Analyses one point on a built `model` (made the point's configuration first: only
/// what the change needs is redone); `built` lists the stages that built the model for
/// this point, if it was (the JS API's `Model.build` just before).
pub fn point_on(model: &mut Model, planned: &PlannedPoint, built: Vec<String>) -> Result<StudyPoint> {
    let case = planned.case()?;
    let mut stages = built;
    stages.extend(model.update(&case, &mut |_| {}).map_err(|e| at_point(e, &planned.label))?);
    let m = &*model;
    stages.push("sweep".into());
    let r = m.analyze(false, &mut |_| {}).map_err(|e| at_point(e, &planned.label))?;
    let report = crate::report::Report::new(r, &case, Vec::new());
    Ok(StudyPoint {
        value: planned.value,
        series: planned.series,
        flutter: report.flutter,
        divergence: report.divergence,
        warnings: report.warnings,
        stages,
    })
}

/// Runs `plan` on `threads` threads (1: in this thread), each a contiguous chunk of the
/// work order with its own model, and assembles the result.
pub fn run_plan(plan: &Plan, threads: usize) -> Result<StudyResult> {
    let n = plan.points.len();
    let threads = threads.clamp(1, n.max(1));
    let chunk = |k: usize| &plan.points[k * n / threads..(k + 1) * n / threads];
    let run_chunk = |pts: &[PlannedPoint]| -> Result<Vec<StudyPoint>> {
        let mut model = None;
        pts.iter().map(|p| point(&mut model, p)).collect()
    };
    let results: Vec<Result<Vec<StudyPoint>>> = if threads == 1 || cfg!(target_arch = "wasm32") {
        vec![run_chunk(&plan.points)]
    } else {
        run_threads(threads, &chunk, &run_chunk)
    };
    let mut all = Vec::with_capacity(n);
    for r in results {
        all.extend(r?.into_iter().map(Some));
    }
    Ok(assemble(plan, all))
}

#[cfg(not(target_arch = "wasm32"))]
fn run_threads<'a>(
    threads: usize,
    chunk: &(dyn Fn(usize) -> &'a [PlannedPoint] + Sync),
    run_chunk: &(dyn Fn(&[PlannedPoint]) -> Result<Vec<StudyPoint>> + Sync),
) -> Vec<Result<Vec<StudyPoint>>> {
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads).map(|k| s.spawn(move || run_chunk(chunk(k)))).collect();
        let lost = || Err(Error::Numerical { what: "a thread of the study failed".into() });
        handles.into_iter().map(|h| h.join().unwrap_or_else(|_| lost())).collect()
    })
}

#[cfg(target_arch = "wasm32")]
fn run_threads<'a>(
    _threads: usize,
    _chunk: &(dyn Fn(usize) -> &'a [PlannedPoint] + Sync),
    _run_chunk: &(dyn Fn(&[PlannedPoint]) -> Result<Vec<StudyPoint>> + Sync),
) -> Vec<Result<Vec<StudyPoint>>> {
    unreachable!("wasm runs the study in one chunk")
}

/// The threads a study of `plan` may use here: the cores, at most as many as there are
/// points, and no more than the memory limit holds side by side (each point's peak
/// estimate, [`crate::resources::MEMORY_LIMIT`]).
pub fn threads_for(plan: &Plan) -> usize {
    let cores = crate::parallel::threads();
    let peak = plan.points.iter().map(|p| crate::resources::estimate_config(&p.config).bytes()).max().unwrap_or(1);
    let by_memory = (crate::resources::MEMORY_LIMIT / peak.max(1)).max(1) as usize;
    cores.min(by_memory).min(plan.points.len()).max(1)
}

/// Plans and runs a study of `spec` on `base` (natively on [`threads_for`] threads).
pub fn run(base: &Case, spec: &StudySpec) -> Result<StudyResult> {
    let plan = plan(base, spec)?;
    run_plan(&plan, threads_for(&plan))
}

/// The result of `plan` from its points' results in the work order (`None` for a point
/// not computed: a cancelled study): the points curve by curve and the branch switches.
pub fn assemble(plan: &Plan, results: Vec<Option<StudyPoint>>) -> StudyResult {
    let curves: Vec<Option<f64>> = match &plan.series {
        Some(s) => s.values.iter().map(|v| Some(*v)).collect(),
        None => vec![None],
    };
    let mut done: Vec<StudyPoint> = results.into_iter().flatten().collect();
    let mut points = Vec::with_capacity(done.len());
    let mut switches = Vec::new();
    for s in curves {
        let key = |p: &StudyPoint| p.series.map(f64::to_bits) == s.map(f64::to_bits);
        let mut curve: Vec<StudyPoint> = Vec::new();
        for v in &plan.param.values {
            if let Some(i) = done.iter().position(|p| key(p) && p.value.to_bits() == v.to_bits()) {
                curve.push(done.swap_remove(i));
            }
        }
        switches.extend(branch_switches(&curve, s));
        points.extend(curve);
    }
    StudyResult { param: plan.param.clone(), series: plan.series.clone(), points, switches, held_mesh: plan.held_mesh }
}

/// [`assemble`] of results read back from elsewhere (the JS API's `studyResult`, whose
/// points ran in workers): one result a planned point, or an error naming `points`.
pub fn assemble_checked(plan: &Plan, results: Vec<Option<StudyPoint>>) -> Result<StudyResult> {
    let (got, planned) = (results.len(), plan.points.len());
    if got != planned {
        let expected = format!("the plan's {planned} (null for a point not run)");
        return Err(Error::invalid("points", format!("{got} points"), expected));
    }
    Ok(assemble(plan, results))
}

/// The switches of one curve's points (in the order of the values): neighbours that
/// both flutter, on different branches.
pub fn branch_switches(curve: &[StudyPoint], series: Option<f64>) -> Vec<Switch> {
    curve
        .windows(2)
        .filter_map(|w| match (&w[0].flutter, &w[1].flutter) {
            (Some(a), Some(b)) if a.branch != b.branch => {
                let (lo, hi) = (w[0].value.min(w[1].value), w[0].value.max(w[1].value));
                let (from, to) = if w[0].value <= w[1].value { (a.branch, b.branch) } else { (b.branch, a.branch) };
                Some(Switch { series, between: [lo, hi], from, to })
            }
            _ => None,
        })
        .collect()
}

/// The study in words: "U_F against aspect_ratio 0.5 … 7 (20 values), body_diameter_ratio = 0, 0.4".
pub fn describe(r: &StudyResult) -> String {
    let v = &r.param.values;
    let mut out = match (v.first(), v.last()) {
        (Some(a), Some(b)) if v.len() > 1 => {
            format!("U_F against {} {} … {} ({} values)", r.param.key, short(*a), short(*b), v.len())
        }
        (Some(a), _) => format!("U_F at {} = {}", r.param.key, short(*a)),
        _ => format!("U_F against {}", r.param.key),
    };
    if let Some(s) = &r.series {
        let list: Vec<String> = s.values.iter().map(|x| short(*x)).collect();
        out.push_str(&format!(", {} = {}", s.key, list.join(", ")));
    }
    if let Some([c, s]) = r.held_mesh {
        out.push_str(&format!(", on {c} × {s} panels (the auto mesh's finest over the study, held)"));
    }
    out
}

impl StudyResult {
    /// The result as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a study always serialises")
    }

    /// The points as CSV, one row a point: the series field (when asked), the field,
    /// then `flutter_speed,flutter_frequency,reduced_frequency,branch,divergence`
    /// (U/(bω_θ), ω/ω_θ; empty where there is none).
    pub fn csv(&self) -> String {
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        let mut out = String::new();
        if let Some(s) = &self.series {
            out.push_str(&s.key);
            out.push(',');
        }
        out.push_str(&self.param.key);
        out.push_str(",flutter_speed,flutter_frequency,reduced_frequency,branch,divergence\n");
        for p in &self.points {
            if self.series.is_some() {
                out.push_str(&opt(p.series));
                out.push(',');
            }
            let f = p.flutter.as_ref();
            out.push_str(&format!(
                "{},{},{},{},{},{}\n",
                p.value,
                opt(f.map(|f| f.speed)),
                opt(f.map(|f| f.frequency)),
                opt(f.map(|f| f.reduced_frequency)),
                f.map_or(String::new(), |f| f.branch.to_string()),
                opt(p.divergence)
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(param: &str, values: Values) -> StudySpec {
        StudySpec { param: param.into(), values, series: None }
    }

    #[test]
    fn values_parse_ranges_and_lists_and_counts_are_integers() {
        let p = &Knob::Param(schema::param("x_alpha").unwrap());
        assert_eq!(values_of(&Values::Text("0:0.3:4".into()), p, "v").unwrap().len(), 4);
        let ar = Knob::Param(schema::param("aspect_ratio").unwrap());
        let v = values_of(&Values::Text("0.5:7:20".into()), &ar, "v").unwrap();
        assert_eq!((v[0], v[19], v.len()), (0.5, 7.0, 20));
        assert_eq!(values_of(&Values::Text("0.1, 0.2".into()), p, "v").unwrap(), vec![0.1, 0.2]);
        assert_eq!(values_of(&Values::List(vec![0.3, 0.1, 0.3]), p, "v").unwrap(), vec![0.1, 0.3]);
        let tidy = values_of(&Values::Text("-0.2:0.45:14".into()), p, "v").unwrap();
        assert!(tidy.contains(&0.0) && tidy.contains(&0.35) && tidy[13] == 0.45, "{tidy:?}");
        let n = &Knob::Param(schema::param("beam_elements").unwrap());
        assert_eq!(values_of(&Values::Range { min: 4.0, max: 6.0, count: 5 }, n, "v").unwrap(), vec![4.0, 5.0, 6.0]);
        let e = values_of(&Values::List(vec![4.5]), n, "study.values").unwrap_err();
        assert_eq!(e.parameter(), Some("study.values"));
        assert!(values_of(&Values::Text("1:2".into()), p, "v").is_err());
        assert!(values_of(&Values::List(vec![f64::NAN]), p, "v").is_err());
        assert!(values_of(&Values::Range { min: 0.0, max: 1.0, count: MAX_POINTS + 1 }, p, "v").is_err());
    }

    #[test]
    fn the_spec_s_errors_name_the_field() {
        let base = Case::new(Config::default()).unwrap();
        let e = plan(&base, &spec("aspect_ration", Values::List(vec![1.0]))).unwrap_err();
        assert!(
            matches!(&e, Error::UnknownKey { key, hint } if key == "aspect_ration" && hint.contains("did you mean `aspect_ratio`")),
            "{e}"
        );
        assert_eq!(plan(&base, &spec("mesh", Values::List(vec![1.0]))).unwrap_err().parameter(), Some("study.param"));
        // Out of the field's range: the field's own error, with its range.
        let e = plan(&base, &spec("mass_ratio", Values::Text("0:10:3".into()))).unwrap_err();
        assert_eq!(e.parameter(), Some("mass_ratio"));
        assert!(e.to_string().contains("[0.001, 100000]"), "{e}");
    }

    #[test]
    fn a_structural_study_runs_curve_by_curve_and_costs_one_rom_a_curve() {
        let base = Case::new(Config::default()).unwrap();
        let s = StudySpec {
            param: "mass_ratio".into(),
            values: Values::Text("5:20:4".into()),
            series: Some(SeriesSpec { param: "body_diameter_ratio".into(), values: Values::List(vec![0.0, 0.4]) }),
        };
        let p = plan(&base, &s).unwrap();
        let series: Vec<Option<f64>> = p.points.iter().map(|p| p.series).collect();
        assert_eq!(series, [Some(0.0); 4].into_iter().chain([Some(0.4); 4]).collect::<Vec<_>>());
        // Two full builds and six structural rebuilds, against eight full builds.
        let fresh: f64 = p.points.iter().map(|p| crate::resources::estimate_config(&p.config).seconds()).sum();
        assert!(p.seconds < 0.5 * fresh, "{} {}", p.seconds, fresh);
    }
}
