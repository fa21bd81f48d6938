//! The parameter table: every configuration field written once.
//!
//! Each [`Param`] gives a field's key (dotted for nested fields, as in the JSON
//! configuration), symbol, meaning, unit, group, kind and valid range. Everything else
//! that describes a field is derived from this table:
//!
//! * validation: [`crate::config::Config::validate_all`] checks every range here, then the
//!   rules that tie fields together ([`Param::rule`]);
//! * the CLI: one `--flag` per parameter (its key with `-` for `.` and `_`) and
//!   `--set key=value` for any of them, both parsed by [`set`];
//! * the JS API's `configSchema()` (the serialisation of [`schema`]), from which the
//!   page builds its form, its groups, the mesh presets and the paper's cases;
//! * the README's parameter table ([`markdown_table`], written by
//!   `scripts/update-readme.sh`; a test fails when the README disagrees).
//!
//! Symbols and units use a small markup: `_` starts a subscript that runs to the next
//! character that is not a letter or digit (`ω_θ`, `x_LE`), or `_{…}` for a longer one.
//! The JS API gives the markup; the page and the README's table turn it into `<sub>`
//! (www/markup.js, and `html` here for [`markdown_table`]).
//!
//! The defaults are [`Config::default`]'s, read through each parameter's accessor, so
//! they too live in one place.

use serde::Serialize;

use super::{ActuatorModel, Config, FlapHinge, Linearisation, MeshPreset, MeshSpec, SpanwiseSpacing, WakeModel};
use crate::error::{quoted, short, Error, Result};

/// The page's and the README's grouping of the parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Group {
    /// The dimensionless structure of the paper's Table 1.
    #[serde(rename = "Structure (Table 1)")]
    Structure,
    /// Wing and fuselage shape.
    Geometry,
    /// Mesh, wake and model sizes.
    Numerics,
    /// The stability sweep.
    Speeds,
    /// A trailing-edge flap: its geometry and its hinge.
    #[serde(rename = "Control surface")]
    ControlSurface,
}

/// The groups in the order they are shown.
pub const GROUPS: [Group; 5] = [Structure, Geometry, ControlSurface, Numerics, Speeds];

/// What a field needs to be used: fields a configuration does not use are checked
/// against their ranges' fixed ends only ([`Param::unused_error`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Needs {
    /// Always used.
    Nothing,
    /// Used with a body (D/c > 0).
    Body,
    /// Used with a flap (c_f > 0).
    Flap,
}

impl Needs {
    /// Whether `cfg` has what the field needs.
    pub fn met(self, cfg: &Config) -> bool {
        match self {
            Needs::Nothing => true,
            Needs::Body => cfg.body_diameter_ratio > 0.0,
            Needs::Flap => cfg.flap.chord_fraction > 0.0,
        }
    }

    /// Why an unused field is not used, for its error.
    fn unused(self) -> &'static str {
        match self {
            Needs::Nothing => "",
            Needs::Body => "unused while body_diameter_ratio = 0",
            Needs::Flap => "unused while flap.chord_fraction = 0",
        }
    }
}

/// What a change of a parameter makes a built model ([`crate::model::Model`]) redo: the stages
/// of [`crate::analysis::FLUTTER_STAGES`] from the first one it invalidates. None of the
/// Table 1 parameters touches the aerodynamics: they change the beam, the coupling and
/// the sweep only, so the aerodynamic ROM (the costly part) is kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Rebuilds {
    /// Only the sweep (the speed range).
    Sweep,
    /// The beam, its coupling to the panels and the sweep; the aerodynamic ROM is kept.
    Structure,
    /// Everything: the mesh, the aerodynamic ROM, then the structure and the sweep.
    Aerodynamics,
}

impl Rebuilds {
    /// The first stage of [`crate::analysis::FLUTTER_STAGES`] that must run again.
    pub fn first_stage(self) -> &'static str {
        match self {
            Rebuilds::Sweep => "sweep",
            Rebuilds::Structure => "structure",
            Rebuilds::Aerodynamics => "mesh",
        }
    }
}

/// One end of a range: a constant, or a value that depends on other fields.
#[derive(Clone, Copy)]
pub enum Bound {
    /// A fixed number.
    Value(f64),
    /// A number computed from the configuration; `text` says how, in symbols.
    Rule {
        /// e.g. `L − l_n`.
        text: &'static str,
        /// Its value for a configuration.
        at: fn(&Config) -> f64,
    },
}

impl Bound {
    /// The bound's value for `cfg`.
    pub fn at(&self, cfg: &Config) -> f64 {
        match self {
            Bound::Value(v) => *v,
            Bound::Rule { at, .. } => at(cfg),
        }
    }

    fn text(&self) -> String {
        match self {
            // A typeset minus in the symbolic form.
            Bound::Value(v) => format_number(*v).replace('-', "−"),
            Bound::Rule { text, .. } => (*text).to_string(),
        }
    }
}

/// An interval; open or closed at either end.
#[derive(Clone, Copy)]
pub struct Range {
    /// Lower end.
    pub lo: Bound,
    /// Upper end.
    pub hi: Bound,
    /// Whether `lo` itself is excluded.
    pub open_lo: bool,
    /// Whether `hi` itself is excluded.
    pub open_hi: bool,
}

impl Range {
    /// The interval in symbols, e.g. `(0, L − l_n)`.
    pub fn text(&self) -> String {
        format!(
            "{}{}, {}{}",
            if self.open_lo { "(" } else { "[" },
            self.lo.text(),
            self.hi.text(),
            if self.open_hi { ")" } else { "]" }
        )
    }

    /// The interval with its ends evaluated for `cfg`, e.g. `(0, 4.5)`.
    pub fn numbers(&self, cfg: &Config) -> String {
        format!(
            "{}{}, {}{}",
            if self.open_lo { "(" } else { "[" },
            format_number(self.lo.at(cfg)),
            format_number(self.hi.at(cfg)),
            if self.open_hi { ")" } else { "]" }
        )
    }

    /// Whether `v` lies in the interval for `cfg` (NaN and ±∞ never do).
    pub fn contains(&self, cfg: &Config, v: f64) -> bool {
        let (lo, hi) = (self.lo.at(cfg), self.hi.at(cfg));
        let lo_ok = if self.open_lo { v > lo } else { v >= lo };
        let hi_ok = if self.open_hi { v < hi } else { v <= hi };
        v.is_finite() && lo_ok && hi_ok
    }
}

/// A parameter's value, as read from or written to a configuration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// A real number.
    Number(f64),
    /// A count.
    Integer(usize),
    /// One of the choices.
    Choice(&'static str),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(v) => write!(f, "{}", format_number(*v)),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Choice(v) => write!(f, "{v}"),
        }
    }
}

/// One allowed value of a choice.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Choice {
    /// The value in the configuration.
    pub value: &'static str,
    /// What the page shows.
    pub label: &'static str,
}

/// How a parameter is read and written; the variant is its kind.
#[derive(Clone, Copy)]
pub enum Access {
    /// A real number in a range.
    Number {
        /// Reads it.
        get: fn(&Config) -> f64,
        /// Writes it.
        set: fn(&mut Config, f64),
        /// The valid range.
        range: Range,
    },
    /// A count in a range.
    Integer {
        /// Reads it.
        get: fn(&Config) -> usize,
        /// Writes it.
        set: fn(&mut Config, usize),
        /// The valid range.
        range: Range,
    },
    /// One of a list of names.
    Choice {
        /// Reads it.
        get: fn(&Config) -> &'static str,
        /// Writes it; `value` is one of `choices`.
        set: fn(&mut Config, &str),
        /// The allowed values.
        choices: &'static [Choice],
    },
}

/// One configuration field.
pub struct Param {
    /// The key: the JSON field, dotted for a nested one (`fuselage.length`).
    pub key: &'static str,
    /// The symbol (markup: `_` subscripts).
    pub symbol: &'static str,
    /// What it means, in a phrase.
    pub meaning: &'static str,
    /// The unit (`b` semichords, `c` chords, `bω_θ`, or `–`).
    pub unit: &'static str,
    /// Where it is shown.
    pub group: Group,
    /// Its kind, accessors and range.
    pub access: Access,
    /// A condition beyond the range, in words (e.g. `> |x_α|`), checked by `check`; the
    /// wake's conditions for the aerodynamic modes by [`modes_errors`] instead.
    pub rule: Option<&'static str>,
    /// Checks the rule for a configuration whose ranges passed.
    check: Option<fn(&Config) -> Option<Error>>,
    /// What the field needs to be used (a body for the fuselage's, a flap for the
    /// flap's).
    pub needs: Needs,
    /// Older, shorter CLI flag, kept working.
    pub alias: Option<&'static str>,
    /// A remark: the page shows a choice's under it; a number's says why its range is
    /// what it is.
    pub note: &'static str,
    /// Set for the fields of the Numerics and Control surface groups that change the
    /// structure, not the aerodynamics ([`Param::rebuilds`]).
    structural: bool,
}

impl Param {
    /// The kind's name: `number`, `integer` or `choice`.
    pub fn kind(&self) -> &'static str {
        match self.access {
            Access::Number { .. } => "number",
            Access::Integer { .. } => "integer",
            Access::Choice { .. } => "choice",
        }
    }

    /// The value in `cfg`.
    pub fn get(&self, cfg: &Config) -> Value {
        match self.access {
            Access::Number { get, .. } => Value::Number(get(cfg)),
            Access::Integer { get, .. } => Value::Integer(get(cfg)),
            Access::Choice { get, .. } => Value::Choice(get(cfg)),
        }
    }

    /// The default (the value in [`Config::default`]).
    pub fn default_value(&self) -> Value {
        self.get(&Config::default())
    }

    /// The range, for numbers and counts.
    pub fn range(&self) -> Option<&Range> {
        match &self.access {
            Access::Number { range, .. } | Access::Integer { range, .. } => Some(range),
            Access::Choice { .. } => None,
        }
    }

    /// What a change of this field makes a built model redo: the Table 1 structure and
    /// the structural numerics (n_q, n_e) keep the aerodynamic ROM, the speed range keeps
    /// everything but the sweep, the geometry and the aerodynamic numerics rebuild all.
    pub fn rebuilds(&self) -> Rebuilds {
        match self.group {
            Structure => Rebuilds::Structure,
            Speeds => Rebuilds::Sweep,
            Numerics | ControlSurface if self.structural => Rebuilds::Structure,
            Geometry | Numerics | ControlSurface => Rebuilds::Aerodynamics,
        }
    }

    /// The CLI flag: the key with `-` for `.` and `_` (`fuselage.length` →
    /// `fuselage-length`).
    pub fn flag(&self) -> String {
        self.key.replace(['.', '_'], "-")
    }

    /// What is valid, in symbols: the interval and the rule, or the choices.
    pub fn valid(&self) -> String {
        match &self.access {
            Access::Choice { choices, .. } => choices.iter().map(|c| c.value).collect::<Vec<_>>().join(", "),
            Access::Number { range, .. } | Access::Integer { range, .. } => match self.rule {
                Some(rule) => format!("{}, {rule}", range.text()),
                None => range.text(),
            },
        }
    }

    /// Whether this field is used by `cfg`.
    pub fn is_active(&self, cfg: &Config) -> bool {
        self.needs.met(cfg)
    }

    /// The error for this field's value in `cfg` if it lies outside its range.
    pub fn range_error(&self, cfg: &Config) -> Option<Error> {
        // An empty interval (its ends depend on other fields) is the rule's to explain,
        // or, without a rule, the error of the field it depends on (wake_length's end
        // 100 AR for a negative aspect_ratio).
        if let Some(range) = self.range() {
            let (lo, hi) = (range.lo.at(cfg), range.hi.at(cfg));
            if lo > hi || lo.is_nan() || hi.is_nan() {
                return self.check.and_then(|check| check(cfg));
            }
        }
        match &self.access {
            Access::Number { get, range, .. } => {
                let v = get(cfg);
                (!range.contains(cfg, v))
                    .then(|| Error::invalid(self.key, short(v), self.expected("a finite number", range, cfg)))
            }
            Access::Integer { get, range, .. } => {
                let v = get(cfg);
                (!range.contains(cfg, v as f64))
                    .then(|| Error::invalid(self.key, v, self.expected("an integer", range, cfg)))
            }
            Access::Choice { .. } => None,
        }
    }

    /// The error for a field the configuration does not use (the fuselage's for the
    /// wing alone): it must still be a finite number within the range's fixed ends, so
    /// that the configuration's file reads back and stays valid when a body is added;
    /// the ends that depend on other fields, and the rule, are not checked.
    pub fn unused_error(&self, cfg: &Config) -> Option<Error> {
        let Access::Number { get, range, .. } = &self.access else { return None };
        let v = get(cfg);
        let end = |b: &Bound, open: bool, sign: f64| match b {
            Bound::Value(x) => (*x, open),
            Bound::Rule { .. } => (sign * f64::INFINITY, true),
        };
        let ((lo, open_lo), (hi, open_hi)) = (end(&range.lo, range.open_lo, -1.0), end(&range.hi, range.open_hi, 1.0));
        let ok = v.is_finite() && if open_lo { v > lo } else { v >= lo } && if open_hi { v < hi } else { v <= hi };
        (!ok).then(|| {
            Error::invalid(
                self.key,
                short(v),
                format!(
                    "a finite number in {} ({}, but checked: the configuration must read back)",
                    range.text(),
                    self.needs.unused()
                ),
            )
        })
    }

    /// The error for this field if it breaks its rule (checked once the ranges pass).
    pub fn rule_error(&self, cfg: &Config) -> Option<Error> {
        self.check.and_then(|check| check(cfg))
    }

    /// "a finite number in [0.1, 200]", and the rule that gives a dependent end.
    fn expected(&self, what: &str, range: &Range, cfg: &Config) -> String {
        let dependent = matches!(range.lo, Bound::Rule { .. }) || matches!(range.hi, Bound::Rule { .. });
        if dependent {
            format!("{what} in {} here ({} for this field)", range.numbers(cfg), range.text())
        } else {
            format!("{what} in {}", range.numbers(cfg))
        }
    }
}

/// Numbers as a person writes them: `0.1`, `1000`, `100000`; a bound's slack of 1e-9
/// (fuselage.wing_position) is not shown.
fn format_number(v: f64) -> String {
    let rounded = (v * 1e6).round() / 1e6;
    let v = if (rounded - v).abs() <= 1e-8 * v.abs().max(1.0) { rounded } else { v };
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        short(v)
    }
}

const fn closed(lo: f64, hi: f64) -> Range {
    Range { lo: Bound::Value(lo), hi: Bound::Value(hi), open_lo: false, open_hi: false }
}
const fn open_closed(lo: f64, hi: f64) -> Range {
    Range { lo: Bound::Value(lo), hi: Bound::Value(hi), open_lo: true, open_hi: false }
}
const fn open(lo: f64, hi: f64) -> Range {
    Range { lo: Bound::Value(lo), hi: Bound::Value(hi), open_lo: true, open_hi: true }
}
const fn closed_open(lo: f64, hi: f64) -> Range {
    Range { lo: Bound::Value(lo), hi: Bound::Value(hi), open_lo: false, open_hi: true }
}

/// The parameter with `key`, if there is one.
pub fn param(key: &str) -> Option<&'static Param> {
    PARAMS.iter().find(|p| p.key == key)
}

/// Sets the field `key` from its text form: a number, a count or one of the choices
/// (`mesh` also takes `custom`, which keeps the current counts). Setting
/// `mesh.chordwise` or `mesh.spanwise` makes the mesh custom. The value is parsed, not
/// range-checked: [`Config::validate_all`] does that.
pub fn set(cfg: &mut Config, key: &str, text: &str) -> Result<()> {
    if let Some(t) = super::tables::of_key(key) {
        return t.set(cfg, key, text);
    }
    let Some(p) = param(key) else {
        let keys: Vec<&str> =
            PARAMS.iter().map(|p| p.key).chain(super::tables::TABLES.iter().map(|t| t.key())).collect();
        return Err(Error::invalid("set", quoted(key), format!("a configuration key: {}", keys.join(", "))));
    };
    let text = text.trim();
    match p.access {
        Access::Number { set, range, .. } => {
            let v = text
                .replace('−', "-")
                .parse::<f64>()
                .map_err(|_| Error::invalid(p.key, quoted(text), format!("a number in {}", range.text())))?;
            set(cfg, v);
        }
        Access::Integer { set, range, .. } => {
            let v = text
                .parse::<usize>()
                .map_err(|_| Error::invalid(p.key, quoted(text), format!("an integer in {}", range.text())))?;
            set(cfg, v);
        }
        Access::Choice { set, choices, .. } => {
            if key == "mesh" && text == "custom" {
                let (chordwise, spanwise) = cfg.panels();
                cfg.mesh = MeshSpec::Custom { chordwise, spanwise };
            } else if choices.iter().any(|c| c.value == text) {
                set(cfg, text);
            } else {
                return Err(Error::invalid(p.key, quoted(text), format!("one of {}", p.valid())));
            }
        }
    }
    Ok(())
}

/// Applies `key=value` (the CLI's `--set`).
pub fn set_pair(cfg: &mut Config, pair: &str) -> Result<()> {
    let Some((key, value)) = pair.split_once('=') else {
        return Err(Error::invalid("set", quoted(pair), "KEY=VALUE, e.g. beam_elements=20 or fuselage.length=8"));
    };
    set(cfg, key.trim(), value)
}

/// The mesh presets with their panel counts (chordwise, spanwise), for the page.
pub const PRESETS: [MeshPreset; 3] = [MeshPreset::Coarse, MeshPreset::Medium, MeshPreset::Paper];

/// One of the paper's test cases (§V, docs/method.md §6): the defaults with a few
/// fields set.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Case {
    /// The paper's name for it.
    pub name: &'static str,
    /// What it is, with the paper's number.
    pub title: &'static str,
    /// The fields set, as `(key, value)` in text form (parsed by [`set`]).
    pub settings: &'static [(&'static str, &'static str)],
}

/// The paper's cases A, B, C and C′ (case A on the paper's 16 × 50 mesh as the paper
/// ran it, the others on the default mesh).
pub const CASES: [Case; 4] = [
    Case {
        name: "A",
        title: "wing-body, D/c 0.4, AR 7, 16 × 50 (paper 2.23)",
        settings: &[("aspect_ratio", "7"), ("body_diameter_ratio", "0.4"), ("mesh", "paper")],
    },
    Case {
        name: "B",
        title: "wing alone, AR 2 (paper 2.93, NASTRAN 2.91)",
        settings: &[("aspect_ratio", "2"), ("body_diameter_ratio", "0")],
    },
    Case {
        name: "C",
        title: "wing alone, AR 1 (paper 3.38)",
        settings: &[("aspect_ratio", "1"), ("body_diameter_ratio", "0")],
    },
    Case {
        name: "C′",
        title: "wing-body, D/c 0.4, AR 1 (paper +8.1 % over C)",
        settings: &[("aspect_ratio", "1"), ("body_diameter_ratio", "0.4")],
    },
];

impl Case {
    /// The case's configuration: the defaults with its settings.
    pub fn config(&self) -> Result<Config> {
        let mut cfg = Config::default();
        for (k, v) in self.settings {
            set(&mut cfg, k, v)?;
        }
        Ok(cfg)
    }
}

// ---- the rules that tie fields together -------------------------------------------

fn r_alpha_rule(c: &Config) -> Option<Error> {
    (c.r_alpha * c.r_alpha <= c.x_alpha * c.x_alpha).then(|| {
        Error::invalid(
            "r_alpha",
            short(c.r_alpha),
            format!(
                "r_alpha > |x_alpha| = {} (a section's inertia about its c.g. is positive)",
                format_number(c.x_alpha.abs())
            ),
        )
    })
}

/// The tip section's inertia about its c.g. is positive: S_α,t² < m_t I_α,t with
/// S_α,t = m_t x_α b, i.e. x_α² (m_t/m_r) < r_α² (I_t/I_r) (between root and tip the
/// properties are linear, so positive at both ends is positive everywhere). Where the
/// root's own section fails r_alpha's rule that rule reports it, and the tip's bounds are
/// their fixed ends.
fn tip_mass_limit(c: &Config) -> f64 {
    // NaN compares false: the root's own check reports it.
    let root_ok = c.r_alpha > c.x_alpha.abs();
    if !root_ok || c.x_alpha == 0.0 {
        return 1000.0;
    }
    (c.r_alpha * c.r_alpha * c.beam_taper.inertia / (c.x_alpha * c.x_alpha)).min(1000.0)
}

/// The lower end of the tip's inertia ratio ([`tip_mass_limit`] says why).
fn tip_inertia_limit(c: &Config) -> f64 {
    let root_ok = c.r_alpha > c.x_alpha.abs();
    if !root_ok {
        return 0.001;
    }
    (c.x_alpha * c.x_alpha * c.beam_taper.mass / (c.r_alpha * c.r_alpha)).max(0.001)
}

/// With a body: the root section fits on its side (the section meets the cylinder at
/// ψ = asin(z/R); beyond ~50° the junction panels degenerate, so t/2 ≤ 0.8·R, i.e.
/// D/c ≥ 1.25·t/c), and the body is not wider than the two exposed wings together.
fn body_rule(c: &Config) -> Option<Error> {
    let d = c.body_diameter_ratio;
    if d == 0.0 {
        return None;
    }
    let min_d = 1.25 * c.thickness_ratio;
    if d < min_d {
        return Some(Error::invalid(
            "body_diameter_ratio",
            short(d),
            format!(
                "0 (wing alone) or a diameter in [{}, {}]: the root section (t/c = {}) must fit on the body's side with room to spare",
                format_number(min_d),
                format_number((2.0 * c.aspect_ratio).min(2.0)),
                format_number(c.thickness_ratio)
            ),
        ));
    }
    (d > 2.0 * c.aspect_ratio).then(|| {
        Error::invalid(
            "body_diameter_ratio",
            short(d),
            format!(
                "at most 2 × aspect_ratio = {}: the body may not be wider than the two exposed wings together",
                format_number(2.0 * c.aspect_ratio)
            ),
        )
    })
}

/// The root chord lies on the cylinder, behind the nose and ahead of the tail (1e-9
/// chords of slack: a cylinder exactly one chord long is meant to fit).
fn wing_position_rule(c: &Config) -> Option<Error> {
    let f = &c.fuselage;
    let (lo, hi) = (f.nose_length, f.length - f.tail_length - 1.0);
    let slack = 1e-9;
    let ok = f.wing_position.is_finite() && f.wing_position >= lo - slack && f.wing_position <= hi + slack;
    (!ok).then(|| {
        Error::invalid(
            "fuselage.wing_position",
            short(f.wing_position),
            if hi + slack >= lo {
                format!("a position in [{}, {}] chords: the root chord must lie on the cylinder, behind the nose and ahead of the tail", format_number(lo), format_number(hi))
            } else {
                format!(
                    "a fuselage whose cylinder can carry the root chord: length − nose_length − tail_length is {:.4} chords here, less than 1",
                    f.length - f.nose_length - f.tail_length
                )
            },
        )
    })
}

/// The rules of the wake that only the aerodynamic modes need (the unsteady model:
/// flutter, response, aero-modes), checked by [`crate::aero::AeroModel::build`] after
/// [`Config::validate`]: a steady analysis runs with one row of 1000 chords. Their text is
/// in the table ([`Param::rule`] of `wake_rows`, `wake_length` and `aero_modes`).
///
/// * `wake_rows ≥ 2`: the wake has one z = 0 mode a strip, which the model never keeps,
///   so at most (R − 1)·n_s modes; one row has none.
/// * `0.01 ≤ wake_length ≤ min(5000, 100 AR)`: no mode passes the condition limit
///   beyond 1000, 1000, 600 and 500 semispans at AR 0.1, 0.5, 2 and 10 (fewer and fewer
///   from ~100: 21 of 20 asked at 100, 9 at 200, 3 at 500 for AR 10), and below 1e-8
///   chords the wake's eigenproblem degenerates.
/// * `aero_modes ≤ (R − 1)·n_s`.
pub fn modes_errors(c: &Config) -> Vec<Error> {
    let mut out = Vec::new();
    if c.wake_rows < 2 {
        out.push(Error::invalid(
            "wake_rows",
            c.wake_rows,
            "at least 2 rows for the aerodynamic modes: one row's only mode a strip is z = 0, never kept",
        ));
    }
    let longest = (100.0 * c.aspect_ratio).min(5000.0);
    if !(0.01..=longest).contains(&c.wake_length) {
        out.push(Error::invalid(
            "wake_length",
            short(c.wake_length),
            format!(
                "a wake in [0.01, {}] chords for the aerodynamic modes (up to 100 semispans, AR = {}): a longer one's \
                 modes are ill-conditioned, a shorter one's eigenproblem degenerates",
                format_number(longest),
                format_number(c.aspect_ratio)
            ),
        ));
    }
    let strips = c.panels().1;
    if c.wake_rows >= 2 && c.aero_modes > strips * (c.wake_rows - 1) {
        out.push(Error::invalid(
            "aero_modes",
            c.aero_modes,
            format!(
                "at most {} for this wake ({} rows × {strips} strips, less one z = 0 mode a strip): fewer modes or more wake rows",
                strips * (c.wake_rows - 1),
                c.wake_rows
            ),
        ));
    }
    out
}

// ---- the flap's rules -----------------------------------------------------------------

const FLAP_HINGE_CHOICES: [Choice; 2] = [
    Choice { value: "spring", label: "free on its hinge spring (ω_β)" },
    Choice { value: "locked", label: "locked (the plain wing)" },
];

const ACTUATOR_CHOICES: [Choice; 3] = [
    Choice { value: "ideal", label: "ideal: β_a = β_c" },
    Choice { value: "first-order", label: "first-order lag (ω_a)" },
    Choice { value: "second-order", label: "second-order lag (ω_a, ζ_a)" },
];

fn actuator_name(c: &Config) -> &'static str {
    match c.actuator.model {
        ActuatorModel::Ideal => "ideal",
        ActuatorModel::FirstOrder => "first-order",
        ActuatorModel::SecondOrder => "second-order",
    }
}

fn set_actuator(c: &mut Config, name: &str) {
    c.actuator.model = match name {
        "first-order" => ActuatorModel::FirstOrder,
        "second-order" => ActuatorModel::SecondOrder,
        _ => ActuatorModel::Ideal,
    };
}

fn flap_hinge_name(c: &Config) -> &'static str {
    match c.flap.hinge {
        FlapHinge::Spring => "spring",
        FlapHinge::Locked => "locked",
    }
}

fn set_flap_hinge(c: &mut Config, name: &str) {
    c.flap.hinge = if name == "locked" { FlapHinge::Locked } else { FlapHinge::Spring };
}

/// The hinge lies aft of the elastic axis: Theodorsen's c = 1 − 2c_f > a (a flap that
/// reached ahead of the axis would overlap the section the beam carries).
fn flap_hinge_rule(c: &Config) -> Option<Error> {
    let f = &c.flap;
    (f.chord_fraction > 0.0 && f.hinge_position() <= c.a).then(|| {
        Error::invalid(
            "flap.chord_fraction",
            short(f.chord_fraction),
            format!(
                "0 or a flap whose hinge lies aft of the elastic axis: c_f < (1 − a)/2 = {}",
                format_number(0.5 * (1.0 - c.a))
            ),
        )
    })
}

/// The ends in order, and strips enough that each end inside the span is a strip edge
/// with a strip between them.
fn flap_span_rule(c: &Config) -> Option<Error> {
    let f = &c.flap;
    if f.span_end <= f.span_start {
        return Some(Error::invalid(
            "flap.span_end",
            short(f.span_end),
            format!("an outboard end in ({}, 1]: beyond flap.span_start", format_number(f.span_start)),
        ));
    }
    let inner = [f.span_start, f.span_end].iter().filter(|&&e| e > 0.0 && e < 1.0).count();
    let strips = c.panels().1;
    (f.is_free() && strips <= inner).then(|| {
        Error::invalid(
            "mesh.spanwise",
            strips,
            format!("at least {} strips: each end of the flap inside the span is a strip edge", inner + 1),
        )
    })
}

/// The section's mass matrix with the flap, per m, in (w up, θ nose-up, β trailing edge
/// down) at the fraction η of the exposed semispan (docs/method.md §2.3):
/// [[1, −x_α, −x_β], [−x_α, r_α² (I/I_r)/(m/m_r), r_β² + d x_β], [−x_β, …, r_β²]] with the
/// hinge d = (c − a) b(η)/b_r aft of the elastic axis. Beam properties follow
/// `beam_taper`, the flap's follow the mass (as S_α does).
pub(crate) fn flap_section_mass(c: &Config, eta: f64) -> [[f64; 3]; 3] {
    let f = &c.flap;
    let t = &c.beam_taper;
    let (tm, ti) = (1.0 + (t.mass - 1.0) * eta, 1.0 + (t.inertia - 1.0) * eta);
    let chord = 1.0 - (1.0 - c.taper_ratio) * eta;
    let d = (f.hinge_position() - c.a) * chord;
    let (xb, rb2) = (f.unbalance, f.gyration * f.gyration);
    let cross = rb2 + d * xb;
    [[1.0, -c.x_alpha, -xb], [-c.x_alpha, c.r_alpha * c.r_alpha * ti / tm, cross], [-xb, cross, rb2]]
}

/// Whether a symmetric 3 × 3 matrix is positive definite (its leading minors).
fn positive_definite3(m: &[[f64; 3]; 3]) -> bool {
    let d1 = m[0][0];
    let d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    d1 > 0.0 && d2 > 0.0 && d3 > 0.0
}

/// The flap's inertia about its c.g. is positive (r_β > |x_β|, since S_β² ≤ m_β I_β and
/// m_β < m) and the section's 3 × 3 mass matrix is positive definite at the flap's two
/// ends (a mass distribution gives one; numbers typed in need not).
fn flap_inertia_rule(c: &Config) -> Option<Error> {
    let f = &c.flap;
    if f.gyration <= f.unbalance.abs() {
        return Some(Error::invalid(
            "flap.gyration",
            short(f.gyration),
            format!(
                "r_β > |x_β| = {} (the flap's inertia about its own c.g. is positive)",
                format_number(f.unbalance.abs())
            ),
        ));
    }
    let bad = [f.span_start, f.span_end].into_iter().find(|&eta| !positive_definite3(&flap_section_mass(c, eta)))?;
    Some(Error::invalid(
        "flap.gyration",
        short(f.gyration),
        format!(
            "a flap whose section inertia with the wing's is positive definite (it is not at η = {}): a larger r_β, or a smaller |x_β| or x_α",
            format_number(bad)
        ),
    ))
}

fn speeds_rule(c: &Config) -> Option<Error> {
    (c.speeds.max <= c.speeds.min).then(|| {
        Error::invalid(
            "speeds.max",
            short(c.speeds.max),
            format!("a finite speed in ({}, 1000]: the range must increase", format_number(c.speeds.min)),
        )
    })
}

// ---- the table -----------------------------------------------------------------------

macro_rules! number {
    ($($f:ident).+, $range:expr) => {
        Access::Number { get: |c| c.$($f).+, set: |c, v| c.$($f).+ = v, range: $range }
    };
}
macro_rules! integer {
    ($($f:ident).+, $range:expr) => {
        Access::Integer { get: |c| c.$($f).+, set: |c, v| c.$($f).+ = v, range: $range }
    };
}

const fn p(
    key: &'static str,
    symbol: &'static str,
    meaning: &'static str,
    unit: &'static str,
    group: Group,
    access: Access,
) -> Param {
    Param {
        key,
        symbol,
        meaning,
        unit,
        group,
        access,
        rule: None,
        check: None,
        needs: Needs::Nothing,
        alias: None,
        note: "",
        structural: false,
    }
}

impl Param {
    const fn rule(mut self, text: &'static str, check: fn(&Config) -> Option<Error>) -> Self {
        self.rule = Some(text);
        self.check = Some(check);
        self
    }
    const fn with_body(mut self) -> Self {
        self.needs = Needs::Body;
        self
    }
    const fn with_flap(mut self) -> Self {
        self.needs = Needs::Flap;
        self
    }
    const fn alias(mut self, flag: &'static str) -> Self {
        self.alias = Some(flag);
        self
    }
    const fn note(mut self, note: &'static str) -> Self {
        self.note = note;
        self
    }
    /// A Numerics or Control surface field that changes only the structure
    /// ([`Param::rebuilds`]).
    const fn structural(mut self) -> Self {
        self.structural = true;
        self
    }
}

const MESH_CHOICES: [Choice; 5] = [
    Choice { value: "auto", label: "auto (from t/c and AR, 1.5 %)" },
    Choice { value: "coarse", label: "coarse 16×10" },
    Choice { value: "medium", label: "medium 16×24" },
    Choice { value: "paper", label: "paper 16×50" },
    Choice { value: "custom", label: "custom (chordwise × spanwise)" },
];

fn mesh_name(c: &Config) -> &'static str {
    match c.mesh {
        MeshSpec::Preset(MeshPreset::Auto) => "auto",
        MeshSpec::Preset(MeshPreset::Coarse) => "coarse",
        MeshSpec::Preset(MeshPreset::Medium) => "medium",
        MeshSpec::Preset(MeshPreset::Paper) => "paper",
        MeshSpec::Custom { .. } => "custom",
    }
}

fn set_mesh(c: &mut Config, name: &str) {
    if let Ok(p) = MeshPreset::parse(name) {
        c.mesh = MeshSpec::Preset(p);
    }
}

fn set_chordwise(c: &mut Config, n: usize) {
    c.mesh = MeshSpec::Custom { chordwise: n, spanwise: c.panels().1 };
}

fn set_spanwise(c: &mut Config, n: usize) {
    c.mesh = MeshSpec::Custom { chordwise: c.panels().0, spanwise: n };
}

use Group::{ControlSurface, Geometry, Numerics, Speeds, Structure};

/// Every configuration field, in the order the page and the README show them.
pub static PARAMS: [Param; 49] = [
    p("sigma", "σ", "bending/torsion frequency ratio ω_h/ω_θ", "–", Structure, number!(sigma, closed(0.001, 5.0)))
        .note("below 1e-6 the bending branches cannot be told apart at U → 0"),
    p("a", "a", "elastic axis at (1 + a)b aft of the leading edge", "b", Structure, number!(a, open(-1.0, 1.0))),
    p(
        "x_alpha",
        "x_α",
        "static unbalance: c.g. aft of the elastic axis",
        "b",
        Structure,
        number!(x_alpha, open(-1.0, 1.0)),
    ),
    p("mass_ratio", "μ̃", "mass ratio m/(πρb²)", "–", Structure, number!(mass_ratio, closed(0.001, 1e5)))
        .note("below ~1e-12 the branches are lost at U → 0 (a hydrofoil's is ~1)"),
    p(
        "r_alpha",
        "r_α",
        "radius of gyration about the elastic axis",
        "b",
        Structure,
        number!(r_alpha, open_closed(0.0, 2.0)),
    )
    .rule("> |x_α|", r_alpha_rule),
    p(
        "structural_damping",
        "γ",
        "modal critical-damping ratio of every structural mode",
        "–",
        Structure,
        number!(structural_damping, closed_open(0.0, 1.0)),
    ),
    p(
        "beam_taper.ei",
        "EI_t/EI_r",
        "bending stiffness at the tip / at the root (linear between)",
        "–",
        Structure,
        number!(beam_taper.ei, closed(0.001, 1000.0)),
    )
    .note("1: a uniform beam; σ describes the root section (the uniform beam of its properties)"),
    p(
        "beam_taper.gj",
        "GJ_t/GJ_r",
        "torsional stiffness at the tip / at the root (linear between)",
        "–",
        Structure,
        number!(beam_taper.gj, closed(0.001, 1000.0)),
    )
    .note("1: a uniform beam; ω_θ describes the root section (the uniform beam of its properties)"),
    p(
        "beam_taper.mass",
        "m_t/m_r",
        "mass per length at the tip / at the root, and the static unbalance with it",
        "–",
        Structure,
        number!(
            beam_taper.mass,
            Range {
                lo: Bound::Value(0.001),
                hi: Bound::Rule { text: "min(1000, r_α² (I_t/I_r)/x_α²)", at: tip_mass_limit },
                open_lo: false,
                open_hi: true,
            }
        ),
    )
    .note("the tip section's inertia about its c.g. must be positive: S_α,t² < m_t I_α,t with S_α,t = m_t x_α b"),
    p(
        "beam_taper.inertia",
        "I_t/I_r",
        "inertia about the elastic axis at the tip / at the root",
        "–",
        Structure,
        number!(
            beam_taper.inertia,
            Range {
                lo: Bound::Rule { text: "max(0.001, x_α² (m_t/m_r)/r_α²)", at: tip_inertia_limit },
                hi: Bound::Value(1000.0),
                open_lo: true,
                open_hi: false,
            }
        ),
    ),
    p(
        "aspect_ratio",
        "AR",
        "aspect ratio: exposed semispan / chord",
        "–",
        Geometry,
        number!(aspect_ratio, closed(0.1, 200.0)),
    ),
    p("taper_ratio", "λ", "taper ratio: tip chord / root chord", "–", Geometry, number!(taper_ratio, closed(0.1, 1.0)))
        .note(
            "the chord falls linearly from the root to λ times it at the tip; aspect_ratio stays the exposed \
         semispan over the root chord. Below 0.1 the tip panels are tiny and the auto mesh is unchecked; \
         inverse taper (λ > 1) is not validated",
        ),
    p(
        "sweep_deg",
        "Λ",
        "sweep of the quarter-chord line (aft > 0)",
        "°",
        Geometry,
        number!(sweep_deg, open(-60.0, 60.0)),
    )
    .note(
        "the leading and trailing edges and the elastic axis follow from the quarter-chord line and the \
         local chord; the beam lies along the swept elastic axis. Beyond ±60° the sheared panels and the \
         streamwise wake are far from what has been validated (lift slope to 45°, flutter to 45°)",
    ),
    p(
        "body_diameter_ratio",
        "D/c",
        "body diameter / chord (0 = wing alone)",
        "–",
        Geometry,
        number!(body_diameter_ratio, closed(0.0, 2.0)),
    )
    .rule("D/c = 0 (wing alone) or 1.25 t/c ≤ D/c ≤ 2 AR", body_rule),
    p(
        "thickness_ratio",
        "t/c",
        "thickness ratio of the NACA 00xx section",
        "–",
        Geometry,
        number!(thickness_ratio, closed(0.01, 0.4)),
    )
    .alias("thickness"),
    p(
        "fuselage.length",
        "L",
        "fuselage length (with D/c > 0)",
        "c",
        Geometry,
        number!(fuselage.length, open_closed(0.0, 100.0)),
    )
    .with_body(),
    p(
        "fuselage.wing_position",
        "x_LE",
        "wing root leading edge behind the nose",
        "c",
        Geometry,
        number!(
            fuselage.wing_position,
            Range {
                // 1e-9 chords of slack: a cylinder exactly one chord long is meant to fit.
                lo: Bound::Rule { text: "l_n", at: |c| c.fuselage.nose_length - 1e-9 },
                hi: Bound::Rule {
                    text: "L − l_t − 1",
                    at: |c| c.fuselage.length - c.fuselage.tail_length - 1.0 + 1e-9,
                },
                open_lo: false,
                open_hi: false,
            }
        ),
    )
    .rule("the root chord on the cylinder", wing_position_rule)
    .with_body()
    .alias("wing-position"),
    p(
        "fuselage.nose_length",
        "l_n",
        "ellipsoidal nose length",
        "c",
        Geometry,
        number!(
            fuselage.nose_length,
            Range {
                lo: Bound::Value(0.0),
                hi: Bound::Rule { text: "L", at: |c| c.fuselage.length },
                open_lo: true,
                open_hi: true,
            }
        ),
    )
    .with_body()
    .alias("nose-length"),
    p(
        "fuselage.tail_length",
        "l_t",
        "ellipsoidal tail length",
        "c",
        Geometry,
        number!(
            fuselage.tail_length,
            Range {
                lo: Bound::Value(0.0),
                hi: Bound::Rule { text: "L − l_n", at: |c| c.fuselage.length - c.fuselage.nose_length },
                open_lo: true,
                open_hi: true,
            }
        ),
    )
    .with_body()
    .alias("tail-length"),
    p(
        "flap.chord_fraction",
        "c_f",
        "flap chord / local chord (0 = no flap)",
        "–",
        ControlSurface,
        number!(flap.chord_fraction, closed(0.0, 0.5)),
    )
    .rule("hinge aft of the elastic axis: 1 − 2c_f > a", flap_hinge_rule)
    .note("a trailing-edge flap, its hinge a chordwise mesh line and its ends strip edges; the gaps are sealed"),
    p(
        "flap.span_start",
        "η_1",
        "flap's inboard end, fraction of the exposed semispan",
        "–",
        ControlSurface,
        number!(flap.span_start, closed_open(0.0, 1.0)),
    )
    .with_flap(),
    p(
        "flap.span_end",
        "η_2",
        "flap's outboard end, fraction of the exposed semispan",
        "–",
        ControlSurface,
        number!(flap.span_end, open_closed(0.0, 1.0)),
    )
    .rule("> η_1", flap_span_rule)
    .with_flap(),
    p(
        "flap.hinge",
        "hinge",
        "the flap free on its hinge spring, or locked",
        "",
        ControlSurface,
        Access::Choice { get: flap_hinge_name, set: set_flap_hinge, choices: &FLAP_HINGE_CHOICES },
    )
    .note("locked: the flap is part of the wing, and every result is the plain wing's")
    .with_flap(),
    p(
        "flap.frequency_ratio",
        "ω_β/ω_θ",
        "uncoupled flap frequency: the flap on its spring, the wing held",
        "–",
        ControlSurface,
        number!(flap.frequency_ratio, closed(0.001, 100.0)),
    )
    .structural()
    .with_flap(),
    p(
        "flap.unbalance",
        "x_β",
        "flap's static unbalance about the hinge, S_β/(m b) (c.g. aft > 0)",
        "b",
        ControlSurface,
        number!(flap.unbalance, open(-1.0, 1.0)),
    )
    .structural()
    .with_flap(),
    p(
        "flap.gyration",
        "r_β",
        "flap's radius of gyration about the hinge, √(I_β/(m b²))",
        "b",
        ControlSurface,
        number!(flap.gyration, open_closed(0.0, 1.0)),
    )
    .rule("> |x_β|, and the section's inertia with the flap positive definite", flap_inertia_rule)
    .structural()
    .with_flap(),
    p(
        "feedback.tip_deflection",
        "g_w",
        "flap command per tip deflection (β_c = g_w w + g_θ θ + g_ẇ ẇ + g_θ̇ θ̇)",
        "rad/b",
        ControlSurface,
        number!(feedback.tip_deflection, closed(-1000.0, 1000.0)),
    )
    .note("a static output-feedback law on the tip's motion closes the loop through the free flap; 0: open loop")
    .structural()
    .with_flap(),
    p(
        "feedback.tip_twist",
        "g_θ",
        "flap command per tip twist",
        "–",
        ControlSurface,
        number!(feedback.tip_twist, closed(-1000.0, 1000.0)),
    )
    .structural()
    .with_flap(),
    p(
        "feedback.tip_deflection_rate",
        "g_ẇ",
        "flap command per tip deflection rate",
        "rad/(bω_θ)",
        ControlSurface,
        number!(feedback.tip_deflection_rate, closed(-1000.0, 1000.0)),
    )
    .structural()
    .with_flap(),
    p(
        "feedback.tip_twist_rate",
        "g_θ̇",
        "flap command per tip twist rate",
        "1/ω_θ",
        ControlSurface,
        number!(feedback.tip_twist_rate, closed(-1000.0, 1000.0)),
    )
    .structural()
    .with_flap(),
    p(
        "actuator.model",
        "actuator",
        "how the flap's servo follows the command: ideal, or a first- or second-order lag",
        "",
        ControlSurface,
        Access::Choice { get: actuator_name, set: set_actuator, choices: &ACTUATOR_CHOICES },
    )
    .note("the servo holds the flap through the hinge spring K_β = ω_β² I_β; its reference β_a lags the command β_c")
    .structural()
    .with_flap(),
    p(
        "actuator.bandwidth",
        "ω_a/ω_θ",
        "actuator bandwidth: the lag's corner or natural frequency",
        "–",
        ControlSurface,
        number!(actuator.bandwidth, closed(0.01, 1000.0)),
    )
    .structural()
    .with_flap(),
    p(
        "actuator.damping",
        "ζ_a",
        "actuator damping ratio (second order)",
        "–",
        ControlSurface,
        number!(actuator.damping, closed(0.01, 10.0)),
    )
    .structural()
    .with_flap(),
    p(
        "mesh",
        "mesh",
        "panels per surface, chordwise × spanwise",
        "",
        Numerics,
        Access::Choice { get: mesh_name, set: set_mesh, choices: &MESH_CHOICES },
    )
    .note("auto keeps U_F within 1.5 % of the converged mesh; coarse is the fastest; paper is the paper’s mesh"),
    p(
        "mesh.chordwise",
        "n_c",
        "chordwise panels a surface (full-cosine spacing)",
        "–",
        Numerics,
        Access::Integer { get: |c| c.panels().0, set: set_chordwise, range: closed(2.0, 200.0) },
    )
    .alias("chordwise"),
    p(
        "mesh.spanwise",
        "n_s",
        "spanwise strips, root to tip",
        "–",
        Numerics,
        Access::Integer { get: |c| c.panels().1, set: set_spanwise, range: closed(1.0, 500.0) },
    )
    .alias("spanwise"),
    p(
        "spanwise_spacing",
        "y_j",
        "placement of the strip edges",
        "",
        Numerics,
        Access::Choice {
            get: |c| match c.spanwise_spacing {
                SpanwiseSpacing::Uniform => "uniform",
                SpanwiseSpacing::TipCosine => "tip-cosine",
            },
            set: |c, v| {
                c.spanwise_spacing = if v == "uniform" { SpanwiseSpacing::Uniform } else { SpanwiseSpacing::TipCosine }
            },
            choices: &[
                Choice { value: "tip-cosine", label: "half-cosine, fine at the tip" },
                Choice { value: "uniform", label: "equal strips" },
            ],
        },
    )
    .note("the loading falls to zero at the tip"),
    p(
        "aero_modes",
        "n_a",
        "aerodynamic modes kept in the ROM",
        "–",
        Numerics,
        integer!(aero_modes, closed(1.0, 4000.0)),
    )
    .rule("≤ wake panels − strips", |_| None),
    p(
        "struct_modes",
        "n_q",
        "structural (beam) modes",
        "–",
        Numerics,
        integer!(
            struct_modes,
            Range {
                lo: Bound::Value(1.0),
                hi: Bound::Rule {
                    text: "min(50, 3 n_e + f), f = 1 with a free flap",
                    at: |c| (3 * c.beam_elements + usize::from(c.flap.is_free())).min(50) as f64,
                },
                open_lo: false,
                open_hi: false,
            }
        ),
    )
    .note("with a free flap at least 8 are kept: its hinge load needs the beam's higher modes")
    .structural(),
    p("beam_elements", "n_e", "beam finite elements", "–", Numerics, integer!(beam_elements, closed(2.0, 1000.0)))
        .structural(),
    p("wake_length", "L_w", "wake length", "c", Numerics, number!(wake_length, open_closed(0.0, 5000.0)))
        .rule("0.01 ≤ L_w ≤ 100 AR for the aerodynamic modes", |_| None)
        .note(
            "the aerodynamic modes (flutter, response) need a wake of up to 100 semispans: a longer one barely \
             reaches the wing and its modes become ill-conditioned (none is left beyond ~500 semispans); \
             below 1e-8 chords the wake's eigenproblem degenerates. The steady lift takes any length",
        ),
    p("wake_rows", "R", "wake rows: δ = L_w/R = UΔt", "–", Numerics, integer!(wake_rows, closed(1.0, 2000.0)))
        .rule("≥ 2 for the aerodynamic modes", |_| None)
        .note("one row has no aerodynamic mode (a strip's one mode is z = 0); the steady lift takes one"),
    p(
        "wake_first_row",
        "δ_1/δ",
        "first wake row over δ (constant wake)",
        "–",
        Numerics,
        number!(wake_first_row, closed(0.001, 1.0)),
    )
    .note("below ~1e-16 the first row vanishes in round-off and the wake's eigenvalues do not converge"),
    p(
        "wake_model",
        "wake",
        "how Δφ is spread along the wake",
        "",
        Numerics,
        Access::Choice {
            get: |c| match c.wake_model {
                WakeModel::Linear => "linear",
                WakeModel::Constant => "constant",
            },
            set: |c, v| c.wake_model = if v == "constant" { WakeModel::Constant } else { WakeModel::Linear },
            choices: &[
                Choice { value: "linear", label: "linear between nodes" },
                Choice { value: "constant", label: "constant rows" },
            ],
        },
    )
    .note("linear converges as δ → 0 (docs/method.md §3.2)"),
    p(
        "pressure_linearisation",
        "C_p",
        "unsteady pressure linearised about",
        "",
        Numerics,
        Access::Choice {
            get: |c| match c.pressure_linearisation {
                Linearisation::Steady => "steady",
                Linearisation::Freestream => "freestream",
            },
            set: |c, v| {
                c.pressure_linearisation =
                    if v == "freestream" { Linearisation::Freestream } else { Linearisation::Steady }
            },
            choices: &[
                Choice { value: "steady", label: "the steady flow" },
                Choice { value: "freestream", label: "the freestream (paper)" },
            ],
        },
    )
    .alias("linearisation")
    .note("the paper’s choice loses ~13 % of the thick section’s lift"),
    p(
        "speeds.min",
        "U_min",
        "lowest speed of the sweep",
        "bω_θ",
        Speeds,
        number!(speeds.min, open_closed(0.0, 1000.0)),
    ),
    p(
        "speeds.max",
        "U_max",
        "highest speed of the sweep",
        "bω_θ",
        Speeds,
        number!(
            speeds.max,
            Range {
                lo: Bound::Rule { text: "U_min", at: |c| c.speeds.min },
                hi: Bound::Value(1000.0),
                open_lo: true,
                open_hi: false,
            }
        ),
    )
    .rule("the range must increase", speeds_rule),
    p("speeds.count", "N", "speeds, evenly spaced", "–", Speeds, integer!(speeds.count, closed(2.0, 5000.0))),
    p(
        "design_dive_speed",
        "V_D",
        "design dive speed for the flutter margin (0 = none)",
        "bω_θ",
        Speeds,
        number!(design_dive_speed, closed(0.0, 1000.0)),
    )
    .note(
        "the results give U_F/V_D and whether U_F ≥ 1.2 V_D, the speed a rational flutter analysis must \
         cover (14 CFR 23.629(c)); the graphs mark V_D and 1.2 V_D",
    ),
];

// ---- derived forms -------------------------------------------------------------------

/// The markup as HTML, for [`markdown_table`]: `x_α` → `x<sub>α</sub>`, `_{LE}` →
/// `<sub>LE</sub>`; `<`, `>` and `&` escaped. (The page renders the markup itself:
/// www/markup.js.)
fn html(markup: &str) -> String {
    let mut out = String::new();
    let mut chars = markup.chars().peekable();
    while let Some(ch) = chars.next() {
        match ch {
            '_' if chars.peek() == Some(&'{') => {
                chars.next();
                out.push_str("<sub>");
                for c in chars.by_ref() {
                    if c == '}' {
                        break;
                    }
                    push_escaped(&mut out, c);
                }
                out.push_str("</sub>");
            }
            '_' if chars.peek().is_some_and(|c| c.is_alphanumeric()) => {
                out.push_str("<sub>");
                while let Some(&c) = chars.peek() {
                    if !c.is_alphanumeric() {
                        break;
                    }
                    out.push(c);
                    chars.next();
                }
                out.push_str("</sub>");
            }
            c => push_escaped(&mut out, c),
        }
    }
    out
}

fn push_escaped(out: &mut String, c: char) {
    match c {
        '<' => out.push_str("&lt;"),
        '>' => out.push_str("&gt;"),
        '&' => out.push_str("&amp;"),
        c => out.push(c),
    }
}

/// The README's parameter table (Markdown with HTML subscripts), one row a parameter.
pub fn markdown_table() -> String {
    let mut out = String::from("| key | symbol | meaning | unit | default | valid |\n|---|---|---|---|---|---|\n");
    for g in GROUPS {
        for p in PARAMS.iter().filter(|p| p.group == g) {
            let unit = if p.unit.is_empty() { "–".to_string() } else { html(p.unit) };
            out.push_str(&format!(
                "| `{}` | {} | {} | {} | {} | {} |\n",
                p.key,
                html(p.symbol),
                html(p.meaning).replace('|', "\\|"),
                unit,
                p.default_value(),
                html(&p.valid()).replace('|', "\\|"),
            ));
        }
    }
    // The tables' columns: rows, none by default (super::tables).
    for t in super::tables::TABLES.iter().map(|t| t.entry()) {
        for c in &t.columns {
            out.push_str(&format!(
                "| `{}` | {} | {} (rows of `{}`, at most {}) | {} | {} | {} |\n",
                c.key,
                html(c.symbol),
                html(c.meaning),
                t.key,
                t.max_rows,
                html(c.unit),
                c.default.map_or("–".to_string(), short),
                c.valid,
            ));
        }
    }
    out
}

/// A range as the JS API gives it.
#[derive(Debug, Serialize)]
pub struct RangeEntry {
    /// Lower end for the default configuration.
    pub lo: f64,
    /// Upper end for the default configuration.
    pub hi: f64,
    /// Whether `lo` is excluded.
    pub open_lo: bool,
    /// Whether `hi` is excluded.
    pub open_hi: bool,
    /// The lower end in symbols when it depends on other fields.
    pub lo_rule: Option<&'static str>,
    /// The upper end in symbols when it depends on other fields.
    pub hi_rule: Option<&'static str>,
}

/// One parameter as the JS API's `configSchema()` gives it.
#[derive(Debug, Serialize)]
pub struct ParamEntry {
    /// Dotted key.
    pub key: &'static str,
    /// Symbol (markup: `_` subscripts, `_{LE}` for a longer one).
    pub symbol: &'static str,
    /// Meaning (markup).
    pub meaning: &'static str,
    /// Unit (markup).
    pub unit: &'static str,
    /// Group name.
    pub group: Group,
    /// `number`, `integer` or `choice`.
    pub kind: &'static str,
    /// Default value.
    pub default: Value,
    /// The range (numbers and integers).
    pub range: Option<RangeEntry>,
    /// The choices (choice).
    pub choices: Option<&'static [Choice]>,
    /// The rule beyond the range, in words.
    pub rule: Option<&'static str>,
    /// What is valid, in the markup (the interval and the rule, or the choices).
    pub valid: String,
    /// Used only with a body (D/c > 0).
    pub with_body: bool,
    /// What the field needs to be used.
    pub needs: Needs,
    /// The CLI flag.
    pub flag: String,
    /// Remark for a choice.
    pub note: &'static str,
    /// What a change of it makes a built model redo.
    pub rebuilds: Rebuilds,
}

/// A preset with its counts.
#[derive(Debug, Serialize)]
pub struct PresetEntry {
    /// Its name.
    pub name: &'static str,
    /// Chordwise panels a surface.
    pub chordwise: usize,
    /// Spanwise strips.
    pub spanwise: usize,
}

/// Everything the JS API's `configSchema()` returns.
#[derive(Debug, Serialize)]
pub struct Schema {
    /// The groups in order.
    pub groups: Vec<Group>,
    /// The parameters in order.
    pub params: Vec<ParamEntry>,
    /// The mesh presets.
    pub presets: Vec<PresetEntry>,
    /// The paper's cases.
    pub cases: Vec<Case>,
    /// The tables of rows (the beam's stations, the point masses).
    pub tables: Vec<super::table::TableEntry>,
}

/// What a built model of `old` must redo to become one of `new`: the most that any
/// changed field asks for ([`Param::rebuilds`]), or `None` when no field differs.
pub fn rebuilds_between(old: &Config, new: &Config) -> Option<Rebuilds> {
    let tables = super::tables::TABLES.iter().any(|t| t.differs(old, new)).then_some(Rebuilds::Structure);
    PARAMS.iter().filter(|p| p.get(old) != p.get(new)).map(Param::rebuilds).chain(tables).max()
}

/// The whole table in serialisable form.
pub fn schema() -> Schema {
    let default = Config::default();
    let params = PARAMS
        .iter()
        .map(|p| ParamEntry {
            key: p.key,
            symbol: p.symbol,
            meaning: p.meaning,
            unit: p.unit,
            group: p.group,
            kind: p.kind(),
            default: p.default_value(),
            range: p.range().map(|r| RangeEntry {
                lo: r.lo.at(&default),
                hi: r.hi.at(&default),
                open_lo: r.open_lo,
                open_hi: r.open_hi,
                lo_rule: match r.lo {
                    Bound::Rule { text, .. } => Some(text),
                    Bound::Value(_) => None,
                },
                hi_rule: match r.hi {
                    Bound::Rule { text, .. } => Some(text),
                    Bound::Value(_) => None,
                },
            }),
            choices: match p.access {
                Access::Choice { choices, .. } => Some(choices),
                _ => None,
            },
            rule: p.rule,
            valid: p.valid(),
            with_body: p.needs == Needs::Body,
            needs: p.needs,
            flag: p.flag(),
            note: p.note,
            rebuilds: p.rebuilds(),
        })
        .collect();
    let presets = PRESETS
        .iter()
        .map(|&preset| {
            let (chordwise, spanwise) = preset.panels().expect("PRESETS lists fixed presets");
            PresetEntry { name: preset.name(), chordwise, spanwise }
        })
        .collect();
    let tables = super::tables::TABLES.iter().map(|t| t.entry()).collect();
    Schema { groups: GROUPS.to_vec(), params, presets, cases: CASES.to_vec(), tables }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_reads_back_what_set_wrote() {
        for p in PARAMS.iter() {
            let mut c = Config::default();
            let text = match p.access {
                Access::Number { range, .. } => format_number(0.5 * (range.lo.at(&c) + range.hi.at(&c).min(10.0))),
                Access::Integer { .. } => "3".to_string(),
                Access::Choice { choices, .. } => choices[choices.len() - 1].value.to_string(),
            };
            set(&mut c, p.key, &text).unwrap();
            assert_eq!(p.get(&c).to_string(), text, "{}", p.key);
            // …and the JSON form carries it (the serde names agree with the choices).
            let back = Config::from_json(&c.to_json()).unwrap();
            assert_eq!(p.get(&back), p.get(&c), "{}", p.key);
        }
    }

    #[test]
    fn keys_are_the_json_fields() {
        let json: serde_json::Value = serde_json::from_str(&Config::default().to_json()).unwrap();
        let mut leaves = Vec::new();
        fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
            match v.as_object() {
                Some(m) => m.iter().for_each(|(k, v)| {
                    walk(&if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") }, v, out)
                }),
                None => out.push(prefix.to_string()),
            }
        }
        walk("", &json, &mut leaves);
        // The default mesh is a preset name; its counts are the mesh.* parameters.
        leaves.extend(["mesh.chordwise".to_string(), "mesh.spanwise".to_string()]);
        let mut keys: Vec<String> = PARAMS.iter().map(|p| p.key.to_string()).collect();
        leaves.sort();
        keys.sort();
        assert_eq!(keys, leaves);
    }

    #[test]
    fn subscripts_become_html() {
        assert_eq!(html("ω_h/ω_θ"), "ω<sub>h</sub>/ω<sub>θ</sub>");
        assert_eq!(html("x_{LE} < 1"), "x<sub>LE</sub> &lt; 1");
        assert_eq!(html("L − l_t − 1"), "L − l<sub>t</sub> − 1");
    }

    #[test]
    fn set_refuses_unknown_keys_and_bad_text_by_name() {
        let mut c = Config::default();
        assert_eq!(set(&mut c, "sigmaa", "1").unwrap_err().parameter(), Some("set"));
        assert_eq!(set(&mut c, "beam_elements", "2.5").unwrap_err().parameter(), Some("beam_elements"));
        assert_eq!(set(&mut c, "wake_model", "cubic").unwrap_err().parameter(), Some("wake_model"));
        let (chordwise, _) = c.panels();
        set(&mut c, "mesh.spanwise", "7").unwrap();
        assert_eq!(c.panels(), (chordwise, 7), "setting a count keeps the preset's other count");
    }
}
