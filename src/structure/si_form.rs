//! A wing in SI units as the page's form gives it: the table of its fields ([`SI_FIELDS`],
//! written once, like the configuration's parameter table) and the conversion to and
//! from the dimensionless configuration, through [`Dimensional`] and [`Air`]
//! (docs/method.md §2, physical units).
//!
//! The form holds what a `--structure` file and the CLI's `--altitude`/`--density`/
//! `--dive-speed-eas` hold, in the units an engineer has them in: the root chord and the
//! semispan (m), EI and GJ (N·m²), m (kg/m) and I_α (kg·m²/m) at the root and, optionally,
//! at the tip, the elastic axis and the c.g. in % of the chord, an optional trailing-edge
//! flap (its hinge line in % of the chord, its ends in m, its spring as a frequency in Hz
//! or a stiffness in N·m/rad, its mass, c.g. and inertia about the hinge per length), the
//! air (an ISA altitude in km or a density in kg/m³) and an optional design dive speed
//! V_D (m/s EAS). [`SiForm::apply`] makes the configuration (σ, a, x_α, μ̃, r_α, the
//! beam's taper, the aspect ratio, the flap's Table 1 fields and V_D/(bω_θ): the fields of
//! [`REPLACES`]) and the [`SiReference`] that turns its results into m/s and Hz;
//! [`SiForm::from_config`] is its inverse for a kept reference (the chord, ω_θ and the
//! air), so that a wing edited in Table 1's terms can be shown in SI again. The planform's
//! taper and sweep are the configuration's own fields ([`READS`]): they set the beam's
//! length along the swept elastic axis, hence ω_θ.

use serde::{Deserialize, Serialize};

use crate::config::schema::Choice;
use crate::config::Config;
use crate::error::{short, Error, Result};
use crate::structure::air::{Air, SiReference, MAX_DENSITY};
use crate::structure::dimensional::{Dimensional, SiFlap};
use crate::structure::dimensional::{SiBeamStation, SiPointMass};

/// Where a field is shown on the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum SiGroup {
    /// The planform's size.
    #[serde(rename = "Wing (SI)")]
    Wing,
    /// The beam's section properties.
    #[serde(rename = "Beam sections (SI)")]
    Beam,
    /// The trailing-edge flap.
    #[serde(rename = "Flap (SI)")]
    Flap,
    /// The air and the design dive speed.
    #[serde(rename = "Air and dive speed")]
    Air,
}

/// The groups in the order they are shown.
pub const SI_GROUPS: [SiGroup; 4] = [SiGroup::Wing, SiGroup::Beam, SiGroup::Flap, SiGroup::Air];

/// What kind of value a field holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SiKind {
    /// A number that must be given.
    Number,
    /// A number that may be left out (empty on the page): the tip's values (the root's
    /// then), the flap's hinge (no flap then) and V_D (none then).
    Optional,
    /// One of [`SiField::choices`].
    Choice,
}

/// The choices of the air.
pub const AIR_CHOICES: [Choice; 2] = [
    Choice { value: "altitude", label: "ISA altitude (1976 standard atmosphere)" },
    Choice { value: "density", label: "a density" },
];

/// The choices of the flap's spring.
pub const FLAP_SPRING_CHOICES: [Choice; 2] = [
    Choice { value: "frequency", label: "its frequency (Hz)" },
    Choice { value: "stiffness", label: "its stiffness (N·m/rad)" },
];

/// One field of the SI form.
#[derive(Debug, Clone, Copy)]
pub struct SiField {
    /// The key: the JS API's and the shared link's (`si.<key>`), and the name its errors
    /// carry; the `--structure` file's key for the structure's fields, the CLI's flag's
    /// for the air's.
    pub key: &'static str,
    /// The symbol (markup: `_` subscripts).
    pub symbol: &'static str,
    /// What it means.
    pub meaning: &'static str,
    /// The unit on the page.
    pub unit: &'static str,
    /// Where it is shown.
    pub group: SiGroup,
    /// Its kind.
    pub kind: SiKind,
    /// The valid range in the page's unit: ends and whether each is excluded.
    pub range: (f64, f64, bool, bool),
    /// The page's first value (a documented wing: [`SiForm::default`]).
    pub default: f64,
    /// The value in the `--structure` file's unit per page unit (0.01 for % of the chord,
    /// which the file gives as a fraction; 1 otherwise).
    pub to_file: f64,
    /// Shown and used only when a choice has a value: (key, value) of the air's or the
    /// flap spring's choice.
    pub when: Option<(&'static str, &'static str)>,
    /// The choices of a [`SiKind::Choice`] (empty otherwise); the first is the default.
    pub choices: &'static [Choice],
    /// Used only with a flap (`flap_hinge` given and not 0): checked only then (the hinge
    /// too, whose 0 is no flap).
    pub with_flap: bool,
    /// A remark (markup, as the symbol's).
    pub note: &'static str,
}

impl SiField {
    /// What is valid, in words: `(0, 100)`, `(0, ∞)`, `(−∞, ∞)`.
    pub fn valid(&self) -> String {
        let (lo, hi, open_lo, open_hi) = self.range;
        let end = |v: f64| match v {
            f64::INFINITY => "∞".to_string(),
            f64::NEG_INFINITY => "−∞".to_string(),
            v => short(v),
        };
        format!(
            "{}{}, {}{}",
            if open_lo || lo.is_infinite() { "(" } else { "[" },
            end(lo),
            end(hi),
            if open_hi || hi.is_infinite() { ")" } else { "]" }
        )
    }

    /// Whether `v` is in the range (NaN and ±∞ never are).
    pub fn contains(&self, v: f64) -> bool {
        let (lo, hi, open_lo, open_hi) = self.range;
        v.is_finite() && (if open_lo { v > lo } else { v >= lo }) && (if open_hi { v < hi } else { v <= hi })
    }

    /// The error of a value out of range, naming the field with its unit.
    fn range_error(&self, v: f64) -> Error {
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        Error::invalid(self.key, short(v), format!("a finite number in {}{unit} ({})", self.valid(), self.meaning))
    }

    /// The value in `form`.
    pub fn get(&self, form: &SiForm) -> Option<f64> {
        match self.key {
            "chord" => Some(form.chord),
            "semispan" => Some(form.semispan),
            "ei" => Some(form.ei),
            "ei_tip" => form.ei_tip,
            "gj" => Some(form.gj),
            "gj_tip" => form.gj_tip,
            "mass" => Some(form.mass),
            "mass_tip" => form.mass_tip,
            "inertia" => Some(form.inertia),
            "inertia_tip" => form.inertia_tip,
            "elastic_axis" => Some(form.elastic_axis),
            "centre_of_gravity" => Some(form.centre_of_gravity),
            "flap_hinge" => form.flap_hinge,
            "flap_span_start" => form.flap_span_start,
            "flap_span_end" => form.flap_span_end,
            "flap_frequency" => form.flap_frequency,
            "flap_hinge_stiffness" => form.flap_hinge_stiffness,
            "flap_mass" => form.flap_mass,
            "flap_centre_of_gravity" => form.flap_centre_of_gravity,
            "flap_inertia" => form.flap_inertia,
            "altitude" => form.altitude,
            "density" => form.density,
            "dive_speed_eas" => form.dive_speed_eas,
            _ => None,
        }
    }
}

const POSITIVE: (f64, f64, bool, bool) = (0.0, f64::INFINITY, true, true);

/// The fields of the SI form, in the order the page shows them. The defaults are the
/// README's example wing (examples/tailplane.json, a made-up light aircraft's tailplane
/// half) at 3 km with V_D = 55 m/s EAS, without a flap; the flap's are an elevator over
/// the outer half (η 0.5–1, Table 1's default ends) for when a hinge is entered.
pub static SI_FIELDS: [SiField; 25] = [
    f("chord", "c_r", "root chord", "m", SiGroup::Wing, SiKind::Number, POSITIVE, 0.8, ""),
    f("semispan", "s", "exposed semispan (AR = s/c_r)", "m", SiGroup::Wing, SiKind::Number, POSITIVE, 1.6, ""),
    f("ei", "EI_r", "bending stiffness at the root", "N·m²", SiGroup::Beam, SiKind::Number, POSITIVE, 6450.0, ""),
    f(
        "ei_tip",
        "EI_t",
        "bending stiffness at the tip",
        "N·m²",
        SiGroup::Beam,
        SiKind::Optional,
        POSITIVE,
        f64::NAN,
        TIP,
    ),
    f("gj", "GJ_r", "torsional stiffness at the root", "N·m²", SiGroup::Beam, SiKind::Number, POSITIVE, 1560.0, ""),
    f(
        "gj_tip",
        "GJ_t",
        "torsional stiffness at the tip",
        "N·m²",
        SiGroup::Beam,
        SiKind::Optional,
        POSITIVE,
        f64::NAN,
        TIP,
    ),
    f("mass", "m_r", "mass per length at the root", "kg/m", SiGroup::Beam, SiKind::Number, POSITIVE, 6.0, ""),
    f(
        "mass_tip",
        "m_t",
        "mass per length at the tip",
        "kg/m",
        SiGroup::Beam,
        SiKind::Optional,
        POSITIVE,
        f64::NAN,
        TIP,
    ),
    f(
        "inertia",
        "I_{α,r}",
        "mass moment of inertia per length about the elastic axis, at the root",
        "kg·m²/m",
        SiGroup::Beam,
        SiKind::Number,
        POSITIVE,
        0.12,
        "",
    ),
    f(
        "inertia_tip",
        "I_{α,t}",
        "mass moment of inertia per length about the elastic axis, at the tip",
        "kg·m²/m",
        SiGroup::Beam,
        SiKind::Optional,
        POSITIVE,
        f64::NAN,
        TIP,
    ),
    SiField {
        to_file: 0.01,
        ..f(
            "elastic_axis",
            "x_ea",
            "elastic axis, aft of the leading edge",
            "% c",
            SiGroup::Beam,
            SiKind::Number,
            (0.0, 100.0, true, true),
            35.0,
            "",
        )
    },
    SiField {
        to_file: 0.01,
        ..f(
            "centre_of_gravity",
            "x_cg",
            "centre of gravity, aft of the leading edge",
            "% c",
            SiGroup::Beam,
            SiKind::Number,
            (0.0, 100.0, true, true),
            42.0,
            "",
        )
    },
    SiField {
        to_file: 0.01,
        ..flap(
            "flap_hinge",
            "x_h",
            "flap's hinge line, aft of the leading edge (empty or 0: no flap)",
            "% c",
            SiKind::Optional,
            (50.0, 100.0, false, true),
            f64::NAN,
            "c_f = 1 − x_h/c; aft of the elastic axis",
        )
    },
    flap(
        "flap_span_start",
        "y_1",
        "flap's inboard end, spanwise from the exposed root",
        "m",
        SiKind::Number,
        (0.0, f64::INFINITY, false, true),
        0.8,
        "from the wing's root (the body's side with a body); η_1 = y_1/s",
    ),
    flap(
        "flap_span_end",
        "y_2",
        "flap's outboard end, spanwise from the exposed root",
        "m",
        SiKind::Number,
        POSITIVE,
        1.6,
        "> y_1, ≤ s; η_2 = y_2/s",
    ),
    SiField {
        choices: &FLAP_SPRING_CHOICES,
        ..flap(
            "flap_spring",
            "spring",
            "the flap's hinge spring: its frequency or its stiffness",
            "",
            SiKind::Choice,
            (0.0, 0.0, false, false),
            f64::NAN,
            "the flap's frequency on the held wing, or the spring's stiffness",
        )
    },
    SiField {
        when: Some(("flap_spring", "frequency")),
        ..flap(
            "flap_frequency",
            "f_β",
            "flap's uncoupled frequency: the flap on its spring, the wing held",
            "Hz",
            SiKind::Optional,
            POSITIVE,
            25.0,
            "ω_β = 2πf_β",
        )
    },
    SiField {
        when: Some(("flap_spring", "stiffness")),
        ..flap(
            "flap_hinge_stiffness",
            "K_β",
            "hinge spring's stiffness for the whole flap",
            "N·m/rad",
            SiKind::Optional,
            POSITIVE,
            240.0,
            "ω_{β}² = K_β/∫I_β ds along the beam",
        )
    },
    flap(
        "flap_mass",
        "m_β",
        "flap's mass per length",
        "kg/m",
        SiKind::Number,
        POSITIVE,
        1.2,
        "< m_r; along the span it scales with the section's mass",
    ),
    flap(
        "flap_centre_of_gravity",
        "d_β",
        "flap's centre of gravity, aft of the hinge",
        "m",
        SiKind::Number,
        (f64::NEG_INFINITY, f64::INFINITY, true, true),
        0.03,
        "x_β = m_β d_β/(m_r b_r); < 0: ahead of the hinge",
    ),
    flap(
        "flap_inertia",
        "I_β",
        "flap's moment of inertia per length about the hinge",
        "kg·m²/m",
        SiKind::Number,
        POSITIVE,
        0.012,
        "r_{β}² = I_β/(m_r b_{r}²); > m_β d_{β}²",
    ),
    SiField {
        choices: &AIR_CHOICES,
        ..f(
            "air",
            "air",
            "the air: an ISA altitude or a density",
            "",
            SiGroup::Air,
            SiKind::Choice,
            (0.0, 0.0, false, false),
            f64::NAN,
            "the 1976 U.S. Standard Atmosphere at a geometric altitude, or a density",
        )
    },
    SiField {
        when: Some(("air", "altitude")),
        ..f(
            "altitude",
            "z",
            "geometric altitude in the standard atmosphere",
            "km",
            SiGroup::Air,
            SiKind::Optional,
            (0.0, 20.0, false, false),
            3.0,
            "",
        )
    },
    SiField {
        when: Some(("air", "density")),
        ..f(
            "density",
            "ρ",
            "air density",
            "kg/m³",
            SiGroup::Air,
            SiKind::Optional,
            (0.0, MAX_DENSITY, true, false),
            1.225,
            "",
        )
    },
    f(
        "dive_speed_eas",
        "V_D",
        "design dive speed, equivalent airspeed (empty: none)",
        "m/s EAS",
        SiGroup::Air,
        SiKind::Optional,
        POSITIVE,
        55.0,
        "the results give U_F/V_D and whether U_F clears 1.2 V_D (14 CFR 23.629(c))",
    ),
];

const TIP: &str = "empty: the root's (uniform); else linear from the root";

#[allow(clippy::too_many_arguments)]
const fn f(
    key: &'static str,
    symbol: &'static str,
    meaning: &'static str,
    unit: &'static str,
    group: SiGroup,
    kind: SiKind,
    range: (f64, f64, bool, bool),
    default: f64,
    note: &'static str,
) -> SiField {
    SiField {
        key,
        symbol,
        meaning,
        unit,
        group,
        kind,
        range,
        default,
        to_file: 1.0,
        when: None,
        choices: &[],
        with_flap: false,
        note,
    }
}

/// A field of the flap's group, used only with a flap.
#[allow(clippy::too_many_arguments)]
const fn flap(
    key: &'static str,
    symbol: &'static str,
    meaning: &'static str,
    unit: &'static str,
    kind: SiKind,
    range: (f64, f64, bool, bool),
    default: f64,
    note: &'static str,
) -> SiField {
    SiField { with_flap: true, ..f(key, symbol, meaning, unit, SiGroup::Flap, kind, range, default, note) }
}

/// The configuration's fields an SI form sets (its [`SiForm::apply`] replaces them): the
/// page shows them, computed and read-only, in SI mode. The flap's too: without a flap
/// the form sets c_f = 0 and leaves the rest as they are (unused). Its `flap.hinge`
/// (spring or locked) stays the configuration's.
pub const REPLACES: [&str; 17] = [
    "sigma",
    "a",
    "x_alpha",
    "mass_ratio",
    "r_alpha",
    "aspect_ratio",
    "beam_taper.ei",
    "beam_taper.gj",
    "beam_taper.mass",
    "beam_taper.inertia",
    "flap.chord_fraction",
    "flap.span_start",
    "flap.span_end",
    "flap.frequency_ratio",
    "flap.unbalance",
    "flap.gyration",
    "design_dive_speed",
];

/// The configuration's fields the conversion reads besides the form: the planform's,
/// which set the beam's length along the swept elastic axis.
pub const READS: [&str; 2] = ["taper_ratio", "sweep_deg"];

/// The field of `key`.
pub fn si_field(key: &str) -> Option<&'static SiField> {
    SI_FIELDS.iter().find(|f| f.key == key)
}

/// The air of a form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum AirChoice {
    /// The standard atmosphere at `altitude`.
    #[default]
    Altitude,
    /// `density`.
    Density,
}

/// How the flap's spring is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum FlapSpring {
    /// `flap_frequency`.
    #[default]
    Frequency,
    /// `flap_hinge_stiffness`.
    Stiffness,
}

/// The SI form's values, in the page's units ([`SI_FIELDS`]). Both the altitude and the
/// density may be held; `air` says which one is the air. Likewise the flap's frequency
/// and stiffness, `flap_spring` saying which one is the spring; the flap's fields are
/// used only with `flap_hinge` (none or 0: no flap).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiForm {
    /// Root chord, m.
    pub chord: f64,
    /// Exposed semispan, m.
    pub semispan: f64,
    /// EI at the root, N·m².
    pub ei: f64,
    /// EI at the tip, N·m² (none: the root's).
    #[serde(default)]
    pub ei_tip: Option<f64>,
    /// GJ at the root, N·m².
    pub gj: f64,
    /// GJ at the tip.
    #[serde(default)]
    pub gj_tip: Option<f64>,
    /// Mass per length at the root, kg/m.
    pub mass: f64,
    /// At the tip.
    #[serde(default)]
    pub mass_tip: Option<f64>,
    /// I_α at the root, kg·m²/m.
    pub inertia: f64,
    /// At the tip.
    #[serde(default)]
    pub inertia_tip: Option<f64>,
    /// Elastic axis, % of the chord.
    pub elastic_axis: f64,
    /// Centre of gravity, % of the chord.
    pub centre_of_gravity: f64,
    /// The flap's hinge line, % of the chord from the leading edge (none or 0: no flap).
    #[serde(default)]
    pub flap_hinge: Option<f64>,
    /// The flap's inboard end, m spanwise from the exposed root.
    #[serde(default)]
    pub flap_span_start: Option<f64>,
    /// The flap's outboard end, m spanwise from the exposed root.
    #[serde(default)]
    pub flap_span_end: Option<f64>,
    /// Which of the two is the flap's spring.
    #[serde(default)]
    pub flap_spring: FlapSpring,
    /// The flap's frequency on the held wing, Hz.
    #[serde(default)]
    pub flap_frequency: Option<f64>,
    /// The hinge spring's stiffness for the whole flap, N·m/rad.
    #[serde(default)]
    pub flap_hinge_stiffness: Option<f64>,
    /// The flap's mass per length, kg/m.
    #[serde(default)]
    pub flap_mass: Option<f64>,
    /// The flap's c.g. aft of the hinge, m.
    #[serde(default)]
    pub flap_centre_of_gravity: Option<f64>,
    /// The flap's moment of inertia about the hinge per length, kg·m²/m.
    #[serde(default)]
    pub flap_inertia: Option<f64>,
    /// Which of the two is the air.
    #[serde(default)]
    pub air: AirChoice,
    /// ISA altitude, km.
    #[serde(default)]
    pub altitude: Option<f64>,
    /// Density, kg/m³.
    #[serde(default)]
    pub density: Option<f64>,
    /// V_D, m/s EAS (none: no margin).
    #[serde(default)]
    pub dive_speed_eas: Option<f64>,
    /// Concentrated masses in the structure file's units (none: the configuration's
    /// stand).
    #[serde(default)]
    pub point_masses: Option<Vec<SiPointMass>>,
    /// The spanwise table in the structure file's units (its first row is the root: it
    /// replaces the root's EI, GJ, m, I_α and c.g. fields, and the tip values are not
    /// used).
    #[serde(default)]
    pub beam_table: Option<Vec<SiBeamStation>>,
}

impl Default for SiForm {
    /// The table's defaults: the README's tailplane at 3 km, V_D = 55 m/s EAS, no flap
    /// (the flap's other fields at the table's defaults).
    fn default() -> Self {
        let d = |key: &str| si_field(key).map(|f| f.default).filter(|v| v.is_finite());
        SiForm {
            chord: d("chord").unwrap_or(1.0),
            semispan: d("semispan").unwrap_or(1.0),
            ei: d("ei").unwrap_or(1.0),
            ei_tip: None,
            gj: d("gj").unwrap_or(1.0),
            gj_tip: None,
            mass: d("mass").unwrap_or(1.0),
            mass_tip: None,
            inertia: d("inertia").unwrap_or(1.0),
            inertia_tip: None,
            elastic_axis: d("elastic_axis").unwrap_or(50.0),
            centre_of_gravity: d("centre_of_gravity").unwrap_or(50.0),
            flap_hinge: d("flap_hinge"),
            flap_span_start: d("flap_span_start"),
            flap_span_end: d("flap_span_end"),
            flap_spring: FlapSpring::Frequency,
            flap_frequency: d("flap_frequency"),
            flap_hinge_stiffness: d("flap_hinge_stiffness"),
            flap_mass: d("flap_mass"),
            flap_centre_of_gravity: d("flap_centre_of_gravity"),
            flap_inertia: d("flap_inertia"),
            air: AirChoice::Altitude,
            altitude: d("altitude"),
            density: d("density"),
            dive_speed_eas: d("dive_speed_eas"),
            point_masses: None,
            beam_table: None,
        }
    }
}

/// What an SI form makes: the configuration to analyse, the reference of its results,
/// the `--structure` file's structure and the air (as the CLI's flags give it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SiApplied {
    /// The configuration, [`REPLACES`] set from the form.
    pub config: Config,
    /// b, ω_θ, ρ and the atmosphere.
    pub reference: SiReference,
    /// The same wing as a `--structure` file (its density the air's).
    pub structure: Dimensional,
    /// `{altitude_km}` or `{density}`: the CLI's `--altitude` or `--density`.
    pub air: AirFlags,
    /// bω_θ, m/s: the speeds of the sweep are in it.
    pub speed_scale: f64,
    /// The sweep's first and last speeds in m/s TAS.
    pub speeds_tas: [f64; 2],
}

/// The air as the CLI's flags and `structureConfig` take it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AirFlags {
    /// `--altitude`, km.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub altitude_km: Option<f64>,
    /// `--density`, kg/m³.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
}

impl SiForm {
    /// The value of the choice `key` (`air`, `flap_spring`).
    pub fn choice(&self, key: &str) -> Option<&'static str> {
        match key {
            "air" => Some(match self.air {
                AirChoice::Altitude => "altitude",
                AirChoice::Density => "density",
            }),
            "flap_spring" => Some(match self.flap_spring {
                FlapSpring::Frequency => "frequency",
                FlapSpring::Stiffness => "stiffness",
            }),
            _ => None,
        }
    }

    /// Whether the form has a flap: a hinge given and not 0.
    pub fn has_flap(&self) -> bool {
        self.flap_hinge.is_some_and(|h| h != 0.0)
    }

    /// Every error of the form at once, each naming its field (`ei`, `altitude`, …) and
    /// its range in the page's unit: the ranges of the fields in use (the chosen one of
    /// the air's and of the spring's, the flap's with a flap), then, where the fields
    /// they read are in range, the rules tying the flap's fields to each other and to the
    /// wing's ([`Dimensional`]'s, named by the form's keys).
    pub fn errors(&self) -> Vec<Error> {
        let mut errors = Vec::new();
        let flap = self.has_flap();
        for field in SI_FIELDS.iter().filter(|f| f.kind != SiKind::Choice) {
            let chosen = field.when.is_none_or(|(key, value)| self.choice(key) == Some(value));
            let active = chosen && (flap || !field.with_flap);
            match field.get(self) {
                Some(v) if active && !field.contains(v) => errors.push(field.range_error(v)),
                None if active && field.when.is_some() => errors.push(Error::invalid(
                    field.key,
                    "nothing",
                    format!("a number in {} {}: {} is chosen", field.valid(), field.unit, field.meaning),
                )),
                None if active && field.kind == SiKind::Number => errors.push(Error::invalid(
                    field.key,
                    "nothing",
                    format!("a number in {} {}: a flap needs its {}", field.valid(), field.unit, field.meaning),
                )),
                _ => {}
            }
        }
        // The rules read the flap's fields, the semispan, the elastic axis and the mass.
        let read = |e: &Error| {
            e.parameter().is_some_and(|p| p.starts_with("flap_") || matches!(p, "semispan" | "elastic_axis" | "mass"))
        };
        if flap && !errors.iter().any(read) {
            for rule in self.structure(1.0).flap_rules() {
                if let Some(field) = si_field(rule.key) {
                    errors.push(rule.error(field.key, field.to_file, field.unit));
                }
            }
        }
        errors
    }

    /// The air the form chooses.
    pub fn air_flags(&self) -> AirFlags {
        match self.air {
            AirChoice::Altitude => AirFlags { altitude_km: self.altitude, density: None },
            AirChoice::Density => AirFlags { altitude_km: None, density: self.density },
        }
    }

    /// The form's structure as a `--structure` file has it (the density set by the air):
    /// without a flap `flap_hinge` 0 (the form's wing has none, whatever the
    /// configuration's), with one its fields and the chosen form of its spring.
    fn structure(&self, density: f64) -> Dimensional {
        let file = |key: &str, v: f64| v * si_field(key).map_or(1.0, |f| f.to_file);
        let flap = self.has_flap();
        let used = |v: Option<f64>| v.filter(|_| flap);
        let spring = |v: Option<f64>, by: FlapSpring| used(v).filter(|_| self.flap_spring == by);
        let structure = Dimensional {
            ei: self.ei,
            gj: self.gj,
            mass: self.mass,
            inertia: self.inertia,
            elastic_axis: file("elastic_axis", self.elastic_axis),
            centre_of_gravity: file("centre_of_gravity", self.centre_of_gravity),
            chord: self.chord,
            semispan: self.semispan,
            density,
            ei_tip: self.ei_tip,
            gj_tip: self.gj_tip,
            mass_tip: self.mass_tip,
            inertia_tip: self.inertia_tip,
            flap_hinge: Some(used(self.flap_hinge).map_or(0.0, |h| file("flap_hinge", h))),
            flap_span_start: used(self.flap_span_start),
            flap_span_end: used(self.flap_span_end),
            flap_frequency: spring(self.flap_frequency, FlapSpring::Frequency),
            flap_hinge_stiffness: spring(self.flap_hinge_stiffness, FlapSpring::Stiffness),
            flap_mass: used(self.flap_mass),
            flap_centre_of_gravity: used(self.flap_centre_of_gravity),
            flap_inertia: used(self.flap_inertia),
            point_masses: self.point_masses.clone(),
            beam_table: None,
        };
        // A table is the section: its first row the root's, no tip values.
        match self.beam_table.as_ref().and_then(|t| t.first().map(|r| (t, r))) {
            Some((table, root)) => Dimensional {
                ei: root.ei,
                gj: root.gj,
                mass: root.mass,
                inertia: root.inertia,
                centre_of_gravity: root.centre_of_gravity,
                ei_tip: None,
                gj_tip: None,
                mass_tip: None,
                inertia_tip: None,
                beam_table: Some(table.clone()),
                ..structure
            },
            None => structure,
        }
    }

    /// The configuration of this wing on `base` (its planform's taper and sweep, its
    /// numerics), the reference of its results and the structure file, or every error of
    /// the form. The configuration itself is not validated here (`validateConfig` does,
    /// naming the Table 1 field a wing's values put out of range).
    pub fn apply(&self, base: &Config) -> std::result::Result<SiApplied, Vec<Error>> {
        let errors = self.errors();
        if !errors.is_empty() {
            return Err(errors);
        }
        let flags = self.air_flags();
        let one = |r: Result<SiApplied>| r.map_err(|e| vec![e]);
        one((|| {
            let air = Air::from_fields(flags.altitude_km, flags.density)?
                .ok_or_else(|| Error::invalid("air", "nothing", "an altitude or a density"))?;
            let structure = self.structure(air.density()?);
            let (mut config, scales) = structure.convert(base).map_err(form_name)?;
            let reference = SiReference::new(&scales, structure.density, air.atmosphere()?);
            config.design_dive_speed = self.dive_speed_eas.map_or(0.0, |eas| reference.from_eas(eas));
            let speeds_tas = [config.speeds.min, config.speeds.max].map(|u| reference.speed(u).tas);
            Ok(SiApplied { config, reference, structure, air: flags, speed_scale: reference.speed_scale(), speeds_tas })
        })())
    }

    /// The form of the wing whose dimensionless parameters are `cfg`'s, for the chord,
    /// ω_θ and air of `reference` and the air's choice and values of `kept` (the form the
    /// reference came from): [`Dimensional::from_config`] with the beam's taper as tip
    /// values and V_D as an equivalent airspeed, and the flap of [`SiFlap::of_config`]
    /// with `kept`'s flap mass (its c.g. then follows from x_β; both forms of the spring,
    /// `kept`'s choice of them; without a flap, `kept`'s flap fields but no hinge). Exact
    /// but for rounding: `apply` of the result gives `cfg`'s values to ~1e-15.
    pub fn from_config(cfg: &Config, kept: &SiForm, reference: &SiReference) -> Result<SiForm> {
        reference.validate()?;
        let chord = 2.0 * reference.semichord;
        let d = Dimensional::from_config(cfg, chord, reference.omega_theta, reference.density);
        let page = |key: &str, v: f64| v / si_field(key).map_or(1.0, |f| f.to_file);
        let vd = cfg.design_dive_speed;
        let flap_mass = kept
            .flap_mass
            .filter(|m| m.is_finite() && *m > 0.0)
            .or(si_field("flap_mass").map(|f| f.default))
            .unwrap_or(1.0);
        let flap = SiFlap::of_config(cfg, chord, reference.omega_theta, reference.density, flap_mass);
        let flap_fields = match flap {
            Some(f) => SiForm {
                flap_hinge: Some(page("flap_hinge", f.hinge)),
                flap_span_start: Some(f.span[0]),
                flap_span_end: Some(f.span[1]),
                flap_frequency: Some(f.frequency),
                flap_hinge_stiffness: Some(f.hinge_stiffness),
                flap_mass: Some(f.mass),
                flap_centre_of_gravity: Some(f.centre_of_gravity),
                flap_inertia: Some(f.inertia),
                ..kept.clone()
            },
            None => SiForm { flap_hinge: None, ..kept.clone() },
        };
        Ok(SiForm {
            chord: d.chord,
            semispan: d.semispan,
            ei: d.ei,
            ei_tip: d.ei_tip,
            gj: d.gj,
            gj_tip: d.gj_tip,
            mass: d.mass,
            mass_tip: d.mass_tip,
            inertia: d.inertia,
            inertia_tip: d.inertia_tip,
            elastic_axis: page("elastic_axis", d.elastic_axis),
            centre_of_gravity: page("centre_of_gravity", d.centre_of_gravity),
            dive_speed_eas: (vd.is_finite() && vd > 0.0).then(|| reference.speed(vd).eas),
            point_masses: d.point_masses,
            beam_table: d.beam_table,
            ..flap_fields
        })
    }
}

/// An error of the form's structure file (`structure.flap_frequency`: the ranges of the
/// flap's Table 1 values on the wing, which need its conversion) named by the form's key,
/// in the same unit (the flap's spring, mass and inertia are the file's units).
fn form_name(e: Error) -> Error {
    match e {
        Error::InvalidParameter { name, value, expected } => {
            let key = name.strip_prefix("structure.").and_then(si_field).filter(|f| f.to_file == 1.0);
            Error::InvalidParameter { name: key.map_or(name, |f| f.key), value, expected }
        }
        e => e,
    }
}

/// One field as the JS API's `siSchema()` gives it.
#[derive(Debug, Serialize)]
pub struct SiFieldEntry {
    key: &'static str,
    /// The symbol, meaning and unit in the table's markup (`x_{ea}`: a subscript).
    symbol: &'static str,
    meaning: &'static str,
    unit: &'static str,
    group: SiGroup,
    kind: SiKind,
    /// The default in the page's unit (`null`: empty).
    default: Option<f64>,
    range: Option<[f64; 2]>,
    open: [bool; 2],
    /// What is valid, in the markup ("" for the choice).
    valid: String,
    choices: Option<&'static [Choice]>,
    when: Option<(&'static str, &'static str)>,
    /// Used only with a flap (a hinge given, not 0).
    with_flap: bool,
    note: &'static str,
    /// What a change of it makes a built model redo (`aerodynamics` for the chord and the
    /// semispan, which set the aspect ratio, and for the flap's hinge and ends, mesh lines;
    /// `structure` for the rest).
    rebuilds: &'static str,
}

/// Everything `siSchema()` returns: the groups, the fields, the configuration's fields
/// the form sets and those it reads.
#[derive(Debug, Serialize)]
pub struct SiSchema {
    groups: Vec<SiGroup>,
    fields: Vec<SiFieldEntry>,
    replaces: [&'static str; REPLACES.len()],
    reads: [&'static str; 2],
    /// The structure file's tables (the form's `beam_table` and `point_masses`).
    tables: [crate::config::table::TableEntry; 2],
}

/// The table in serialisable form.
pub fn si_schema() -> SiSchema {
    let fields = SI_FIELDS
        .iter()
        .map(|f| SiFieldEntry {
            key: f.key,
            symbol: f.symbol,
            meaning: f.meaning,
            unit: f.unit,
            group: f.group,
            kind: f.kind,
            default: Some(f.default).filter(|v| f.kind != SiKind::Choice && v.is_finite()),
            range: (f.kind != SiKind::Choice).then_some([f.range.0, f.range.1]),
            open: [f.range.2, f.range.3],
            valid: if f.kind == SiKind::Choice { String::new() } else { f.valid() },
            choices: (f.kind == SiKind::Choice).then_some(f.choices),
            when: f.when,
            with_flap: f.with_flap,
            note: f.note,
            rebuilds: if matches!(f.key, "chord" | "semispan" | "flap_hinge" | "flap_span_start" | "flap_span_end") {
                "aerodynamics"
            } else {
                "structure"
            },
        })
        .collect();
    use crate::structure::dimensional::{SI_BEAM_TABLE, SI_POINT_MASSES};
    let tables = [SI_BEAM_TABLE.entry(), SI_POINT_MASSES.entry()];
    SiSchema { groups: SI_GROUPS.to_vec(), fields, replaces: REPLACES, reads: READS, tables }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::schema::param;
    use crate::config::Flap;

    #[test]
    fn the_table_names_real_fields_and_the_replaced_keys_are_the_configurations() {
        for key in REPLACES.iter().chain(&READS) {
            assert!(param(key).is_some(), "{key} is not a configuration field");
        }
        let form = SiForm::default();
        for field in SI_FIELDS.iter().filter(|f| f.kind != SiKind::Choice) {
            // Every entered field reads its own value: a key the accessor forgets fails.
            let mut v = serde_json::to_value(&form).unwrap();
            v[field.key] = serde_json::json!(12.5);
            let changed: SiForm = serde_json::from_value(v).unwrap();
            assert_eq!(field.get(&changed), Some(12.5), "{}", field.key);
        }
    }

    #[test]
    fn apply_is_the_structure_files_conversion_and_from_config_its_inverse() {
        // The default wing, tapered: the form's conversion is Dimensional::apply of the same
        // wing (e.a. and c.g. in % → fractions), in the ISA density of 3 km.
        let form = SiForm { ei_tip: Some(3000.0), mass_tip: Some(4.0), dive_speed_eas: None, ..SiForm::default() };
        let base = Config { sweep_deg: 20.0, taper_ratio: 0.6, ..Config::default() };
        let got = form.apply(&base).unwrap();
        let rho = crate::structure::atmosphere::isa(3000.0).unwrap().density;
        let file = Dimensional {
            ei: 6450.0,
            gj: 1560.0,
            mass: 6.0,
            inertia: 0.12,
            elastic_axis: 0.35,
            centre_of_gravity: 0.42,
            chord: 0.8,
            semispan: 1.6,
            density: rho,
            ei_tip: Some(3000.0),
            gj_tip: None,
            mass_tip: Some(4.0),
            inertia_tip: None,
            flap_hinge: Some(0.0),
            flap_span_start: None,
            flap_span_end: None,
            flap_frequency: None,
            flap_hinge_stiffness: None,
            flap_mass: None,
            flap_centre_of_gravity: None,
            flap_inertia: None,
            point_masses: None,
            beam_table: None,
        };
        assert_eq!(got.structure.flap_hinge, Some(0.0), "the form's wing has no flap: 0, not the base's");
        let (cfg, scales) = file.apply(&base).unwrap();
        for (a, b) in [
            (got.config.sigma, cfg.sigma),
            (got.config.a, cfg.a),
            (got.config.x_alpha, cfg.x_alpha),
            (got.config.mass_ratio, cfg.mass_ratio),
            (got.config.r_alpha, cfg.r_alpha),
            (got.config.beam_taper.ei, cfg.beam_taper.ei),
            (got.config.beam_taper.mass, cfg.beam_taper.mass),
            (got.reference.omega_theta, scales.omega_theta),
        ] {
            // 0.33 as 33 × 0.01 differs from 0.33 in the last bit: 1e-14.
            assert!((a - b).abs() < 1e-14 * b.abs().max(1.0), "{a} vs {b}");
        }
        assert_eq!(got.config.aspect_ratio, 1.6 / 0.8);
        // Back: the same form to round-off, the tip values and the air kept.
        let back = SiForm::from_config(&got.config, &form, &got.reference).unwrap();
        for field in SI_FIELDS.iter().filter(|f| f.kind != SiKind::Choice) {
            match (field.get(&form), field.get(&back)) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12 * a.abs(), "{}: {a} vs {b}", field.key),
                (a, b) => assert_eq!(a, b, "{}", field.key),
            }
        }
        // V_D: 80 m/s EAS → V_D/(bω_θ) → 80 m/s EAS; without one, none.
        assert_eq!(got.config.design_dive_speed, 0.0);
        let with_vd = SiForm { dive_speed_eas: Some(80.0), ..form };
        let applied = with_vd.apply(&base).unwrap();
        assert!(applied.config.design_dive_speed > 0.0);
        let vd = SiForm::from_config(&applied.config, &with_vd, &applied.reference).unwrap().dive_speed_eas.unwrap();
        assert!((vd - 80.0).abs() < 1e-12, "{vd}");
    }

    /// The default wing with an elevator hinged at 75 % (the flap's defaults: y = 0.8 …
    /// 1.6 m, 25 Hz or 240 N·m/rad, m_β = 1.2 kg/m, d_β = 0.03 m, I_β = 0.012 kg·m²/m).
    fn with_flap(spring: FlapSpring) -> SiForm {
        SiForm { flap_hinge: Some(75.0), flap_spring: spring, ..SiForm::default() }
    }

    fn close(a: f64, b: f64, what: &str) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-300), "{what}: {a} vs {b}");
    }

    #[test]
    fn a_flap_round_trips_through_table1_with_either_spring() {
        // A tapered, swept wing on a body with its mass tapered: I_β follows the mass along
        // the beam, so K_β ↔ ω_β goes through the beam's own integral of it.
        let base = Config { sweep_deg: 20.0, taper_ratio: 0.6, body_diameter_ratio: 0.3, ..Config::default() };
        for spring in [FlapSpring::Frequency, FlapSpring::Stiffness] {
            let form = SiForm { mass_tip: Some(4.0), ..with_flap(spring) };
            let got = form.apply(&base).unwrap();
            got.config.validate().unwrap();
            // c_f = 1 − 0.75; η = 0.8/1.6 … 1.6/1.6; x_β = 1.2 · 0.03/(6 · 0.4) = 0.015;
            // r_β² = 0.012/(6 · 0.4²) = 0.0125 (the root's m and b).
            let f = got.config.flap;
            close(f.chord_fraction, 0.25, "c_f");
            close(f.span_start, 0.5, "η_1");
            close(f.span_end, 1.0, "η_2");
            close(f.unbalance, 0.015, "x_β");
            close(f.gyration, 0.0125f64.sqrt(), "r_β");
            // The spring: ω_β = 2π · 25 Hz, or K_β = the beam's hinge spring K_ββ = ω_β² M_ββ
            // (ρb⁵ω_θ² in Table 1's units).
            let r = got.reference;
            let beam = crate::structure::Beam::of_config(&got.config, crate::geometry::CHORD);
            match spring {
                FlapSpring::Frequency => close(f.frequency_ratio * r.omega_theta, 50.0 * std::f64::consts::PI, "ω_β"),
                FlapSpring::Stiffness => close(
                    beam.hinge_stiffness() * r.density * r.semichord.powi(5) * r.omega_theta.powi(2),
                    240.0,
                    "K_β",
                ),
            }
            // Back: the same form to round-off (the spring not chosen is computed, not kept).
            let back = SiForm::from_config(&got.config, &form, &got.reference).unwrap();
            for field in SI_FIELDS.iter().filter(|f| f.kind != SiKind::Choice) {
                if field.when.is_some_and(|(key, value)| form.choice(key) != Some(value)) {
                    continue;
                }
                match (field.get(&form), field.get(&back)) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12 * a.abs(), "{}: {a} vs {b}", field.key),
                    (a, b) => assert_eq!(a, b, "{}", field.key),
                }
            }
            assert_eq!((back.flap_spring, back.air), (form.flap_spring, form.air));
        }
        // The two springs agree: the stiffness of a frequency's flap gives that frequency.
        let by_f = with_flap(FlapSpring::Frequency).apply(&base).unwrap();
        let as_k = SiForm::from_config(&by_f.config, &with_flap(FlapSpring::Stiffness), &by_f.reference).unwrap();
        let by_k = as_k.apply(&base).unwrap();
        close(by_k.config.flap.frequency_ratio, by_f.config.flap.frequency_ratio, "ω_β/ω_θ via K_β");
        // Without a flap the form sets c_f = 0 whatever the base's and leaves the rest: the
        // default form is the plain wing, and its inverse has no hinge but the kept fields.
        let flapped = Config { flap: Flap { chord_fraction: 0.2, ..Flap::default() }, ..base.clone() };
        let plain = SiForm::default().apply(&flapped).unwrap();
        assert_eq!(plain.config.flap, Flap { chord_fraction: 0.0, ..flapped.flap });
        assert_eq!(SiForm::default().apply(&base).unwrap().config.flap, base.flap);
        let kept = with_flap(FlapSpring::Stiffness);
        let back = SiForm::from_config(&plain.config, &kept, &plain.reference).unwrap();
        for field in SI_FIELDS.iter().filter(|f| f.with_flap && f.kind != SiKind::Choice && f.key != "flap_hinge") {
            assert_eq!(field.get(&back), field.get(&kept), "{}", field.key);
        }
        assert_eq!((back.flap_hinge, back.flap_spring), (None, kept.flap_spring));
    }

    #[test]
    fn a_bad_flap_is_named_by_its_si_field_with_its_page_unit() {
        let named = |form: SiForm| -> Vec<(String, String)> {
            let errors = form.apply(&Config::default()).unwrap_err();
            errors.iter().map(|e| (e.parameter().unwrap().to_string(), e.to_string())).collect()
        };
        let flap = with_flap(FlapSpring::Frequency);
        let stiff = with_flap(FlapSpring::Stiffness);
        for (bad, field, says) in [
            (
                SiForm { flap_span_start: Some(1.2), flap_span_end: Some(1.0), ..flap.clone() },
                "flap_span_end",
                "(1.2, 1.6] m",
            ),
            (SiForm { flap_span_end: Some(1.7), ..flap.clone() }, "flap_span_end", "(0.8, 1.6] m"),
            // r_β = √(1e-4/(6 · 0.16)) = 0.0102 < x_β = 0.015: its least I_β is
            // m_β d_β² = 1.2 · 0.03² = 0.00108 kg·m²/m.
            (SiForm { flap_inertia: Some(1e-4), ..flap.clone() }, "flap_inertia", "> 0.00108 kg·m²/m"),
            (SiForm { flap_hinge: Some(55.0), elastic_axis: 60.0, ..flap.clone() }, "flap_hinge", "> 60 % c"),
            (SiForm { flap_hinge: Some(30.0), ..flap.clone() }, "flap_hinge", "[50, 100) % c"),
            (SiForm { flap_mass: Some(6.0), ..flap.clone() }, "flap_mass", "< 6 kg/m"),
            (SiForm { flap_inertia: None, ..flap.clone() }, "flap_inertia", "a flap needs"),
            (SiForm { flap_hinge_stiffness: Some(-1.0), ..stiff.clone() }, "flap_hinge_stiffness", "(0, ∞) N·m/rad"),
            (SiForm { flap_hinge_stiffness: None, ..stiff.clone() }, "flap_hinge_stiffness", "is chosen"),
            (
                SiForm { flap_centre_of_gravity: Some(f64::INFINITY), ..flap.clone() },
                "flap_centre_of_gravity",
                "(−∞, ∞) m",
            ),
            // Table 1's ranges on this wing, mapped to the SI field's: r_β ≤ 1 is
            // I_β ≤ m b² = 6 · 0.4² = 0.96 kg·m²/m; ω_β/ω_θ in [0.001, 100] is f_β in
            // [0.001, 100] ω_θ/2π, or K_β in [1e-6, 1e4] ω_θ² ∫I_β ds.
            (SiForm { flap_inertia: Some(1.0), ..flap.clone() }, "flap_inertia", "(0, 0.96] kg·m²/m on this wing"),
            (SiForm { flap_frequency: Some(25e3), ..flap.clone() }, "flap_frequency", "Hz on this wing"),
            (
                SiForm { flap_hinge_stiffness: Some(1e-9), ..stiff.clone() },
                "flap_hinge_stiffness",
                "N·m/rad on this wing",
            ),
        ] {
            let errors = named(bad);
            assert_eq!(errors.len(), 1, "{errors:?}");
            assert_eq!(errors[0].0, field, "{}", errors[0].1);
            assert!(errors[0].1.contains(says), "{} lacks {says:?}", errors[0].1);
        }
        // With the wing's own errors, all at once; a bad semispan holds the flap's rules back.
        let both = SiForm { ei: -1.0, flap_span_start: Some(1.2), flap_span_end: Some(1.0), ..flap.clone() };
        assert_eq!(named(both).iter().map(|e| e.0.as_str()).collect::<Vec<_>>(), ["ei", "flap_span_end"]);
        let short = SiForm { semispan: -1.0, flap_span_end: Some(1.7), ..flap.clone() };
        assert_eq!(named(short).iter().map(|e| e.0.as_str()).collect::<Vec<_>>(), ["semispan"]);
        // Without a flap (no hinge, or 0) its fields are not checked, nor the spring not chosen.
        let unused = SiForm { flap_span_end: Some(-1.0), flap_inertia: None, ..SiForm::default() };
        assert!(unused.apply(&Config::default()).is_ok());
        assert!(SiForm { flap_hinge: Some(0.0), ..unused.clone() }.apply(&Config::default()).is_ok());
        assert!(SiForm { flap_hinge_stiffness: Some(-1.0), ..flap.clone() }.apply(&Config::default()).is_ok());
    }

    #[test]
    fn bad_fields_are_named_with_their_page_units_all_at_once() {
        let form = SiForm { ei: -1.0, elastic_axis: 120.0, altitude: Some(30.0), ..SiForm::default() };
        let errors = form.apply(&Config::default()).unwrap_err();
        let names: Vec<_> = errors.iter().map(|e| e.parameter().unwrap()).collect();
        assert_eq!(names, ["ei", "elastic_axis", "altitude"]);
        assert!(errors[1].to_string().contains("(0, 100) % c"), "{}", errors[1]);
        // The density is not the air: its value is not checked; chosen, it must be there.
        let form = SiForm { density: Some(-1.0), ..SiForm::default() };
        assert!(form.apply(&Config::default()).is_ok());
        let form = SiForm { air: AirChoice::Density, density: None, ..SiForm::default() };
        assert_eq!(form.apply(&Config::default()).unwrap_err()[0].parameter(), Some("density"));
        // A tip value of zero is out of range, not "none".
        let form = SiForm { gj_tip: Some(0.0), ..SiForm::default() };
        assert_eq!(form.apply(&Config::default()).unwrap_err()[0].parameter(), Some("gj_tip"));
    }
}
