//! A structure in physical units: the conversion to and from the dimensionless
//! parameters of Table 1 (docs/method.md §2), with optional tip values of EI, GJ, m and
//! I_α for a beam whose properties vary linearly from the root to the tip (§2.2), and an
//! optional trailing-edge flap in SI units (§2.3).

use serde::{Deserialize, Serialize};

use crate::config::table::{Column, Table};
use crate::config::{Config, Flap, FlapHinge};
use crate::error::{short, Error, Result};
use crate::geometry::CHORD;
use crate::structure::beam::{Beam, BETA1};

/// Checks that `value` is finite and lies in the interval (open at the ends asked for).
fn check(name: &'static str, value: f64, lo: f64, hi: f64, open_lo: bool, open_hi: bool) -> Result<()> {
    let lo_ok = if open_lo { value > lo } else { value >= lo };
    let hi_ok = if open_hi { value < hi } else { value <= hi };
    if value.is_finite() && lo_ok && hi_ok {
        Ok(())
    } else {
        let expected = if hi == f64::MAX {
            format!("a finite number {} {}", if open_lo { ">" } else { "≥" }, short(lo))
        } else {
            let (l, r) = (if open_lo { "(" } else { "[" }, if open_hi { ")" } else { "]" });
            format!("a finite number in {l}{}, {}{r}", short(lo), short(hi))
        };
        Err(Error::invalid(name, short(value), expected))
    }
}

/// A concentrated mass in SI units ([`crate::config::point_masses`] in Table 1's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiPointMass {
    /// Spanwise distance from the exposed root, m (0 to `semispan`).
    pub station: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Its c.g. aft of the elastic axis, m.
    #[serde(default)]
    pub offset: f64,
    /// Its pitch inertia about its own c.g., kg·m².
    #[serde(default)]
    pub inertia: f64,
}

/// A station of a spanwise table in SI units ([`crate::config::beam_table`] in Table 1's
/// ratios). Every field is needed but `elastic_axis` (absent or 0: the structure's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiBeamStation {
    /// Spanwise distance from the exposed root, m (0 to `semispan`).
    pub station: f64,
    /// EI, N·m².
    pub ei: f64,
    /// GJ, N·m².
    pub gj: f64,
    /// Mass per length, kg/m.
    pub mass: f64,
    /// I_α about the (local) elastic axis per length, kg·m²/m.
    pub inertia: f64,
    /// Centre of gravity, fraction of the local chord from the leading edge.
    pub centre_of_gravity: f64,
    /// The local elastic axis, fraction of the local chord from the leading edge (0, the
    /// default: the structure's `elastic_axis`, the straight axis through the root's).
    /// A leading-edge axis is no section's, so 0 is free to mean "not given": the SI
    /// table's column default is a number (the page's editor fills it in).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub elastic_axis: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// The section fields a `beam_table`'s first row gives (absent beside a table, they are
/// its; given, they must equal it).
const SECTION_FIELDS: [&str; 5] = ["ei", "gj", "mass", "inertia", "centre_of_gravity"];

/// A column of an SI table: any finite value in [lo, hi] (the station's and the c.g.'s
/// ranges on the wing are checked by the conversion).
#[allow(clippy::too_many_arguments)]
const fn si_column<R>(
    name: &'static str,
    key: &'static str,
    symbol: &'static str,
    meaning: &'static str,
    unit: &'static str,
    (lo, hi, open_lo): (f64, f64, bool),
    default: Option<f64>,
    (get, set): Access<R>,
) -> Column<R> {
    Column { name, key, symbol, meaning, unit, lo, hi, open_lo, default, get, set }
}

const POSITIVE: (f64, f64, bool) = (0.0, f64::MAX, true);

/// A column's reader and writer.
type Access<R> = (fn(&R) -> f64, fn(&mut R, f64));

/// A structure file's spanwise table.
pub const SI_BEAM_TABLE: Table<SiBeamStation> = Table {
    key: "structure.beam_table",
    max_rows: crate::config::beam_table::MAX_ROWS,
    columns: &[
        si_column("station", "structure.beam_table.station", "y", "spanwise distance from the exposed root", "m", (0.0, f64::MAX, false), None, (|r| r.station, |r, v| r.station = v)),
        si_column("ei", "structure.beam_table.ei", "EI", "bending stiffness", "N·m²", POSITIVE, None, (|r| r.ei, |r, v| r.ei = v)),
        si_column("gj", "structure.beam_table.gj", "GJ", "torsional stiffness", "N·m²", POSITIVE, None, (|r| r.gj, |r, v| r.gj = v)),
        si_column("mass", "structure.beam_table.mass", "m", "mass per length", "kg/m", POSITIVE, None, (|r| r.mass, |r, v| r.mass = v)),
        si_column("inertia", "structure.beam_table.inertia", "I_α", "pitch inertia per length about the elastic axis", "kg·m²/m", POSITIVE, None, (|r| r.inertia, |r, v| r.inertia = v)),
        si_column("centre_of_gravity", "structure.beam_table.centre_of_gravity", "x_{cg}/c", "centre of gravity as a fraction of the local chord from the leading edge", "–", (0.0, 1.0, true), None, (|r| r.centre_of_gravity, |r, v| r.centre_of_gravity = v)),
        si_column("elastic_axis", "structure.beam_table.elastic_axis", "x_{ea}/c", "the local elastic axis as a fraction of the local chord from the leading edge (0: the structure's elastic_axis; I_α and the c.g.'s arm are about it)", "–", (0.0, 1.0, false), Some(0.0), (|r| r.elastic_axis, |r, v| r.elastic_axis = v)),
    ],
    example: "[{\"station\": 0, \"ei\": 6450, \"gj\": 1560, \"mass\": 6, \"inertia\": 0.12, \"centre_of_gravity\": 0.42}, {\"station\": 1.6, \"ei\": 3000, \"gj\": 800, \"mass\": 4, \"inertia\": 0.06, \"centre_of_gravity\": 0.42}]",
    blank: || SiBeamStation { station: 0.0, ei: 0.0, gj: 0.0, mass: 0.0, inertia: 0.0, centre_of_gravity: 0.0, elastic_axis: 0.0 },
};

/// A structure file's concentrated masses.
pub const SI_POINT_MASSES: Table<SiPointMass> = Table {
    key: "structure.point_masses",
    max_rows: crate::config::point_masses::MAX_ROWS,
    columns: &[
        si_column(
            "station",
            "structure.point_masses.station",
            "y",
            "spanwise distance from the exposed root",
            "m",
            (0.0, f64::MAX, false),
            None,
            (|r| r.station, |r, v| r.station = v),
        ),
        si_column(
            "mass",
            "structure.point_masses.mass",
            "M",
            "mass",
            "kg",
            POSITIVE,
            None,
            (|r| r.mass, |r, v| r.mass = v),
        ),
        si_column(
            "offset",
            "structure.point_masses.offset",
            "x_p",
            "its c.g. aft of the elastic axis",
            "m",
            (-f64::MAX, f64::MAX, false),
            Some(0.0),
            (|r| r.offset, |r, v| r.offset = v),
        ),
        si_column(
            "inertia",
            "structure.point_masses.inertia",
            "I_p",
            "its pitch inertia about its own c.g.",
            "kg·m²",
            (0.0, f64::MAX, false),
            Some(0.0),
            (|r| r.inertia, |r, v| r.inertia = v),
        ),
    ],
    example: "[{\"station\": 1.6, \"mass\": 0.3, \"offset\": -0.05, \"inertia\": 0}]",
    blank: || SiPointMass { station: 0.0, mass: 0.0, offset: 0.0, inertia: 0.0 },
};

/// A structure given in physical units, converted to the dimensionless parameters of
/// Table 1 (docs/method.md §2). SI units throughout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dimensional {
    /// Bending stiffness EI, N·m².
    pub ei: f64,
    /// Torsional stiffness GJ, N·m².
    pub gj: f64,
    /// Mass per length m, kg/m.
    pub mass: f64,
    /// Mass moment of inertia about the elastic axis per length I_α, kg·m²/m.
    pub inertia: f64,
    /// Elastic axis, fraction of the chord from the leading edge.
    pub elastic_axis: f64,
    /// Centre of gravity, fraction of the chord from the leading edge.
    pub centre_of_gravity: f64,
    /// Root chord c, m.
    pub chord: f64,
    /// Exposed semispan s, m (the beam's length L = s/cos Λ_ea when swept).
    pub semispan: f64,
    /// Air density ρ, kg/m³.
    pub density: f64,
    /// EI at the tip, N·m² (absent: `ei`, a uniform beam).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ei_tip: Option<f64>,
    /// GJ at the tip, N·m² (absent: `gj`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gj_tip: Option<f64>,
    /// Mass per length at the tip, kg/m (absent: `mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_tip: Option<f64>,
    /// I_α at the tip, kg·m²/m (absent: `inertia`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_tip: Option<f64>,
    /// The flap's hinge line, fraction of the chord from the leading edge (c_f = 1 − it);
    /// 0: no flap; absent: the configuration's flap (Table 1's `flap.*`, none by
    /// default). With a hinge in [0.5, 1) the other `flap_*` fields are needed: the
    /// spring by one of `flap_frequency` and `flap_hinge_stiffness`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_hinge: Option<f64>,
    /// The flap's inboard end, m spanwise from the exposed root (the wing–body junction
    /// with a body): η₁ = this/`semispan`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_span_start: Option<f64>,
    /// The flap's outboard end, m spanwise from the exposed root (`semispan`: the tip).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_span_end: Option<f64>,
    /// The flap's uncoupled frequency on its hinge spring, the wing held, f_β = ω_β/2π, Hz.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_frequency: Option<f64>,
    /// The hinge spring's stiffness for the whole flap, K_β = ω_β² ∫I_β ds, N·m/rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_hinge_stiffness: Option<f64>,
    /// The flap's mass per length m_β, kg/m, where the section's is `mass` (along a beam
    /// with `mass_tip` it follows the section's, as S_α does).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_mass: Option<f64>,
    /// The flap's centre of gravity d_β aft of the hinge, m (S_β = m_β d_β).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_centre_of_gravity: Option<f64>,
    /// The flap's moment of inertia about the hinge per length I_β, kg·m²/m, where the
    /// section's mass is `mass` (it follows the section's mass too).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_inertia: Option<f64>,
    /// Concentrated masses (they replace the configuration's `point_masses`; absent: the
    /// configuration's stand).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point_masses: Option<Vec<SiPointMass>>,
    /// The section along the span (it replaces the configuration's `beam_table`; the
    /// first row, at the root, is the section `ei`, `gj`, `mass`, `inertia` and
    /// `centre_of_gravity` describe, and the tip fields are left out).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beam_table: Option<Vec<SiBeamStation>>,
}

/// The reference scales of a dimensional structure: multiply a dimensionless result
/// by them to get physical units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Scales {
    /// Semichord b, m.
    pub semichord: f64,
    /// First uncoupled torsion frequency ω_θ, rad/s.
    pub omega_theta: f64,
    /// Speed scale b ω_θ, m/s.
    pub speed: f64,
}

/// The beam's length L = s/cos Λ_ea along the elastic axis (at fraction (1 + a)/2 of the
/// local chord) of `cfg`'s planform with semispan `semispan` and root chord `chord`:
/// the semispan itself for an unswept wing (docs/method.md §2.2).
fn beam_length(semispan: f64, chord: f64, a: f64, cfg: &Config) -> f64 {
    let plan = crate::geometry::planform::Planform {
        root_chord: chord,
        semispan,
        root_y: 0.0,
        taper_ratio: cfg.taper_ratio,
        sweep_deg: cfg.sweep_deg,
    };
    let tan = plan.tan_sweep_at(0.5 * (1.0 + a));
    semispan * (1.0 + tan * tan).sqrt()
}

/// The optional fields of a structure file (the tip's values), each named as its
/// errors name it.
const TIP_FIELDS: [(&str, &str); 4] = [
    ("ei_tip", "structure.ei_tip"),
    ("gj_tip", "structure.gj_tip"),
    ("mass_tip", "structure.mass_tip"),
    ("inertia_tip", "structure.inertia_tip"),
];

/// The flap's fields of a structure file (all optional), each named as its errors name
/// it: the hinge first (it says whether there is a flap), the spring's two forms last
/// but one.
const FLAP_FIELDS: [(&str, &str); 8] = [
    ("flap_hinge", "structure.flap_hinge"),
    ("flap_span_start", "structure.flap_span_start"),
    ("flap_span_end", "structure.flap_span_end"),
    ("flap_frequency", "structure.flap_frequency"),
    ("flap_hinge_stiffness", "structure.flap_hinge_stiffness"),
    ("flap_mass", "structure.flap_mass"),
    ("flap_centre_of_gravity", "structure.flap_centre_of_gravity"),
    ("flap_inertia", "structure.flap_inertia"),
];

/// The name a structure file's errors give its flap field `key`.
fn flap_name(key: &str) -> &'static str {
    FLAP_FIELDS.iter().find(|(k, _)| *k == key).map_or("structure", |(_, name)| name)
}

/// The fields of a structure file, each named as its errors name it.
const FIELDS: [(&str, &str); 9] = [
    ("ei", "structure.ei"),
    ("gj", "structure.gj"),
    ("mass", "structure.mass"),
    ("inertia", "structure.inertia"),
    ("elastic_axis", "structure.elastic_axis"),
    ("centre_of_gravity", "structure.centre_of_gravity"),
    ("chord", "structure.chord"),
    ("semispan", "structure.semispan"),
    ("density", "structure.density"),
];

impl Dimensional {
    /// Reads a structure from JSON (a leading byte order mark skipped): an object with
    /// every field of [`Dimensional`] a number (the tip's values optional). A wrong or
    /// missing field is an error naming it (`structure.ei`); an unknown key names the
    /// structure.
    pub fn from_json(text: &str) -> Result<Self> {
        use serde_json::Value;
        let value: Value = serde_json::from_str(crate::config::strip_bom(text))
            .map_err(|e| Error::Parse { message: e.to_string() })?;
        let keys = FIELDS.map(|(k, _)| k).join(", ");
        let optional = TIP_FIELDS
            .iter()
            .chain(&FLAP_FIELDS)
            .map(|(k, _)| *k)
            .chain(["point_masses", "beam_table"])
            .collect::<Vec<_>>()
            .join(", ");
        let Value::Object(map) = &value else {
            return Err(Error::invalid("structure", "not an object", format!("a JSON object with the keys {keys}")));
        };
        let known = |k: &str| {
            ["point_masses", "beam_table"].contains(&k)
                || FIELDS.iter().chain(&TIP_FIELDS).chain(&FLAP_FIELDS).any(|(f, _)| *f == k)
        };
        if let Some(k) = map.keys().find(|k| !known(k)) {
            return Err(Error::invalid(
                "structure",
                format!("the unknown key {k:?}"),
                format!("only the keys {keys} and, optionally, {optional}"),
            ));
        }
        for &(key, name) in TIP_FIELDS.iter().chain(&FLAP_FIELDS) {
            match map.get(key) {
                None | Some(Value::Number(_)) => {}
                Some(Value::Null) => return Err(Error::invalid(name, "null", "a finite number (JSON has no NaN)")),
                Some(_) => return Err(Error::invalid(name, "not a number", "a finite number")),
            }
        }
        // The tables' rows: arrays of objects of numbers, by row (the values' ranges are
        // checked by the conversion).
        for (key, errors) in [
            ("point_masses", map.get("point_masses").map(|v| SI_POINT_MASSES.check_json(v))),
            ("beam_table", map.get("beam_table").map(|v| SI_BEAM_TABLE.check_json(v))),
        ] {
            if let Some(e) = errors.and_then(|e| e.into_iter().next()) {
                debug_assert!(e.parameter().is_some_and(|p| p.contains(key)));
                return Err(e);
            }
        }
        // Beside a table the root's section is its first row: the fields left out are
        // taken from it, those given must equal it.
        let mut value = value;
        if let Some(first) = value.get("beam_table").and_then(|t| t.get(0)).cloned() {
            let map = value.as_object_mut().expect("an object");
            for key in SECTION_FIELDS {
                let name = FIELDS.iter().find(|(k, _)| *k == key).map_or("structure", |f| f.1);
                match map.get(key) {
                    None => {
                        map.insert(key.into(), first[key].clone());
                    }
                    Some(v) if v.as_f64() != first[key].as_f64() => {
                        return Err(Error::invalid(
                            name,
                            v.to_string(),
                            format!("{} (the beam_table's first row, the root) or left out", first[key]),
                        ))
                    }
                    Some(_) => {}
                }
            }
        }
        let Value::Object(map) = &value else { unreachable!("checked above") };
        for (key, name) in FIELDS {
            match map.get(key) {
                Some(Value::Number(_)) => {}
                Some(Value::Null) => return Err(Error::invalid(name, "null", "a finite number (JSON has no NaN)")),
                Some(_) => return Err(Error::invalid(name, "not a number", "a finite number")),
                None => {
                    return Err(Error::invalid(name, "nothing", format!("a number: a structure needs all of {keys}")))
                }
            }
        }
        serde_json::from_value(value).map_err(|e| Error::Parse { message: e.to_string() })
    }

    /// The configuration with Table 1's parameters and the aspect ratio replaced by the
    /// ones of this structure, and the scales that convert results back to SI units:
    /// b = c/2, a = 2x_ea/c − 1, x_α = (x_cg − x_ea)/b, μ̃ = m/(πρb²), r_α = √(I_α/(m b²)),
    /// ω_θ = (π/2L)√(GJ/I_α), ω_h = (1.875104/L)²√(EI/m), σ = ω_h/ω_θ, AR = s/c, all of
    /// the root section (the uniform beam of its properties; L is the beam's length,
    /// the semispan for an unswept wing), and the tip-to-root ratios of EI, GJ, m and
    /// I_α (`beam_taper`, 1 where no tip value is given). The chord is the root chord.
    /// With a flap, its Table 1 fields too ([`Dimensional::flap`]).
    pub fn apply(&self, base: &Config) -> Result<(Config, Scales)> {
        let (cfg, scales) = self.convert(base)?;
        cfg.validate()?;
        Ok((cfg, scales))
    }

    /// [`Dimensional::apply`] without the check of the configuration it makes (the
    /// page's SI form has `validateConfig` name every out-of-range Table 1 value at once):
    /// only this structure's own fields are checked.
    pub fn convert(&self, base: &Config) -> Result<(Config, Scales)> {
        crate::audit::si_conversion();
        for (name, v) in [
            ("structure.ei", self.ei),
            ("structure.gj", self.gj),
            ("structure.mass", self.mass),
            ("structure.inertia", self.inertia),
            ("structure.chord", self.chord),
            ("structure.semispan", self.semispan),
            ("structure.density", self.density),
        ] {
            check(name, v, 0.0, f64::MAX, true, false)?;
        }
        for (name, v) in [
            ("structure.ei_tip", self.ei_tip),
            ("structure.gj_tip", self.gj_tip),
            ("structure.mass_tip", self.mass_tip),
            ("structure.inertia_tip", self.inertia_tip),
        ] {
            if let Some(v) = v {
                check(name, v, 0.0, f64::MAX, true, false)?;
            }
        }
        check("structure.elastic_axis", self.elastic_axis, 0.0, 1.0, true, true)?;
        check("structure.centre_of_gravity", self.centre_of_gravity, 0.0, 1.0, true, true)?;
        let b = 0.5 * self.chord;
        let l = beam_length(self.semispan, self.chord, 2.0 * self.elastic_axis - 1.0, base);
        let omega_theta = std::f64::consts::PI / (2.0 * l) * (self.gj / self.inertia).sqrt();
        let omega_h = (BETA1 / l).powi(2) * (self.ei / self.mass).sqrt();
        let mut cfg = Config {
            sigma: omega_h / omega_theta,
            a: 2.0 * self.elastic_axis - 1.0,
            x_alpha: (self.centre_of_gravity - self.elastic_axis) * self.chord / b,
            mass_ratio: self.mass / (std::f64::consts::PI * self.density * b * b),
            r_alpha: (self.inertia / (self.mass * b * b)).sqrt(),
            aspect_ratio: self.semispan / self.chord,
            beam_taper: crate::config::BeamTaper {
                ei: self.ei_tip.map_or(1.0, |v| v / self.ei),
                gj: self.gj_tip.map_or(1.0, |v| v / self.gj),
                mass: self.mass_tip.map_or(1.0, |v| v / self.mass),
                inertia: self.inertia_tip.map_or(1.0, |v| v / self.inertia),
            },
            ..base.clone()
        };
        if let Some(flap) = self.flap(&cfg, omega_theta)? {
            cfg.flap = flap;
        }
        if let Some(rows) = &self.point_masses {
            cfg.point_masses = self.point_masses_of(rows, b)?;
        }
        if let Some(rows) = &self.beam_table {
            cfg.beam_table = self.beam_table_of(rows, &cfg)?;
        }
        Ok((cfg, Scales { semichord: b, omega_theta, speed: b * omega_theta }))
    }

    /// The rows in Table 1's units: η = y/s, M/(m b), x_p/b, I_p/(m b³) with the root's
    /// m and b; each value checked, the error naming the row.
    fn point_masses_of(&self, rows: &[SiPointMass], b: f64) -> Result<Vec<crate::config::point_masses::PointMass>> {
        if rows.len() > crate::config::point_masses::MAX_ROWS {
            return Err(Error::invalid(
                "structure.point_masses",
                format!("{} rows", rows.len()),
                format!("at most {} rows", crate::config::point_masses::MAX_ROWS),
            ));
        }
        let mut out = Vec::with_capacity(rows.len());
        for (i, r) in rows.iter().enumerate() {
            let bad = |name: &'static str, v: f64, valid: String| {
                Error::invalid(name, format!("{} in row {i}", short(v)), valid)
            };
            if !(r.station.is_finite() && (0.0..=self.semispan).contains(&r.station)) {
                return Err(bad(
                    "structure.point_masses.station",
                    r.station,
                    format!("a spanwise distance in [0, {}] m from the exposed root", short(self.semispan)),
                ));
            }
            if !(r.mass.is_finite() && r.mass > 0.0) {
                return Err(bad("structure.point_masses.mass", r.mass, "a finite mass > 0 in kg".into()));
            }
            if !r.offset.is_finite() {
                return Err(bad(
                    "structure.point_masses.offset",
                    r.offset,
                    "a finite distance in m aft of the elastic axis".into(),
                ));
            }
            if !(r.inertia.is_finite() && r.inertia >= 0.0) {
                return Err(bad("structure.point_masses.inertia", r.inertia, "a finite inertia ≥ 0 in kg·m²".into()));
            }
            out.push(crate::config::point_masses::PointMass {
                station: r.station / self.semispan,
                mass: r.mass / (self.mass * b),
                offset: r.offset / b,
                inertia: r.inertia / (self.mass * b * b * b),
            });
        }
        Ok(out)
    }

    /// The rows in Table 1's ratios: η = y/s (the last row's within 1e-9 of s taken as
    /// the tip), each property over the first row's, the axis shift in root semichords
    /// Δa = (x_ea,row − x_ea)c(η)/b (the straight reference line at the structure's
    /// `elastic_axis` x_ea of every chord, as the swept axis of a linear taper is) and
    /// the c.g. shift Δx_α = ((x_cg − x_ea,row)c(η) − (x_cg,root − x_ea)c_r)/b (c(η) the
    /// local chord of the taper; x_ea,row the row's `elastic_axis`, x_ea without one);
    /// each value checked, the error naming the row. The first row's axis is the
    /// structure's. The tip fields cannot stand beside a table.
    fn beam_table_of(
        &self,
        rows: &[SiBeamStation],
        cfg: &Config,
    ) -> Result<Vec<crate::config::beam_table::BeamStation>> {
        use crate::config::beam_table::{BeamStation, MAX_ROWS};
        if rows.len() > MAX_ROWS {
            return Err(Error::invalid(
                "structure.beam_table",
                format!("{} rows", rows.len()),
                format!("at most {MAX_ROWS} rows"),
            ));
        }
        if let Some((_, name)) = TIP_FIELDS.iter().zip(self.tip_values()).find_map(|(f, v)| v.map(|_| f)) {
            return Err(Error::invalid(
                name,
                "a tip value beside beam_table",
                "left out: the table's last row is the tip",
            ));
        }
        let Some(first) = rows.first() else {
            return Err(Error::invalid(
                "structure.beam_table",
                "no rows",
                "at least two rows: the root (0 m) and the tip",
            ));
        };
        let b = 0.5 * self.chord;
        let mut out = Vec::with_capacity(rows.len());
        for (i, r) in rows.iter().enumerate() {
            let bad = |name: &'static str, v: f64, valid: String| {
                Error::invalid(name, format!("{} in row {i}", short(v)), valid)
            };
            if !(r.station.is_finite() && (0.0..=self.semispan * (1.0 + 1e-9)).contains(&r.station)) {
                return Err(bad(
                    "structure.beam_table.station",
                    r.station,
                    format!("a spanwise distance in [0, {}] m from the exposed root", short(self.semispan)),
                ));
            }
            for (name, v, unit) in [
                ("structure.beam_table.ei", r.ei, "N·m²"),
                ("structure.beam_table.gj", r.gj, "N·m²"),
                ("structure.beam_table.mass", r.mass, "kg/m"),
                ("structure.beam_table.inertia", r.inertia, "kg·m²/m"),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(bad(name, v, format!("a finite number > 0 in {unit}")));
                }
            }
            if !(r.centre_of_gravity.is_finite() && r.centre_of_gravity > 0.0 && r.centre_of_gravity < 1.0) {
                return Err(bad(
                    "structure.beam_table.centre_of_gravity",
                    r.centre_of_gravity,
                    "a fraction of the local chord in (0, 1)".into(),
                ));
            }
            if !(r.elastic_axis.is_finite() && (0.0..1.0).contains(&r.elastic_axis)) {
                return Err(bad(
                    "structure.beam_table.elastic_axis",
                    r.elastic_axis,
                    "a fraction of the local chord in (0, 1), or 0 for the structure's elastic_axis".into(),
                ));
            }
            let ea = if r.elastic_axis == 0.0 { self.elastic_axis } else { r.elastic_axis };
            if i == 0 && ea != self.elastic_axis {
                return Err(bad(
                    "structure.beam_table.elastic_axis",
                    r.elastic_axis,
                    format!("the structure's elastic_axis {} (or left out) at the root", short(self.elastic_axis)),
                ));
            }
            let eta = r.station / self.semispan;
            let eta = if (eta - 1.0).abs() <= 1e-9 { 1.0 } else { eta };
            let local = 1.0 - (1.0 - cfg.taper_ratio) * eta;
            let arm = |x: f64, from: f64, c: f64| (x - from) * c * self.chord / b;
            out.push(BeamStation {
                station: eta,
                ei: r.ei / first.ei,
                gj: r.gj / first.gj,
                mass: r.mass / first.mass,
                inertia: r.inertia / first.inertia,
                cg_shift: arm(r.centre_of_gravity, ea, local) - arm(first.centre_of_gravity, self.elastic_axis, 1.0),
                ea_shift: arm(ea, self.elastic_axis, local),
            });
        }
        Ok(out)
    }

    /// The tip fields' values, in [`TIP_FIELDS`]' order.
    fn tip_values(&self) -> [Option<f64>; 4] {
        [self.ei_tip, self.gj_tip, self.mass_tip, self.inertia_tip]
    }

    /// The flap's fields as (key, value), in [`FLAP_FIELDS`]' order.
    fn flap_values(&self) -> [(&'static str, Option<f64>); 8] {
        [
            ("flap_hinge", self.flap_hinge),
            ("flap_span_start", self.flap_span_start),
            ("flap_span_end", self.flap_span_end),
            ("flap_frequency", self.flap_frequency),
            ("flap_hinge_stiffness", self.flap_hinge_stiffness),
            ("flap_mass", self.flap_mass),
            ("flap_centre_of_gravity", self.flap_centre_of_gravity),
            ("flap_inertia", self.flap_inertia),
        ]
    }

    /// The Table 1 flap of this structure's flap fields on `cfg` (the configuration with
    /// the rest of the structure converted; its flap's `hinge`, spring or locked, is kept),
    /// for the torsion frequency `omega_theta`; `None` without `flap_hinge` (the
    /// configuration's flap stands). In Theodorsen's notation (docs/method.md §2.3), with
    /// the root section's m and b, as the beam takes them (S_β = m x_β b and I_β = m r_β² b²
    /// per length, m the local section's mass, b the root semichord):
    ///
    /// * c_f = 1 − x_h (the hinge line at the fraction x_h of the chord);
    /// * η₁,₂ = y₁,₂/s, the ends spanwise from the exposed root over the exposed semispan;
    /// * x_β = m_β d_β/(m b), r_β = √(I_β/(m b²));
    /// * ω_β/ω_θ with ω_β = 2π f_β, or ω_β = √(K_β/∫I_β ds), the integral the beam's over
    ///   the flap's stations ([`Beam::flap_inertia`]: the spring is K_ββ = ω_β² M_ββ).
    ///
    /// The fields are checked here, each named `structure.flap_*`: the ranges (the hinge
    /// 0 or in [0.5, 1), the lengths, masses, inertia, frequency and stiffness > 0 but the
    /// c.g., any finite distance), the rules of `flap_rules` (below), then Table 1's ranges
    /// of r_β and ω_β/ω_θ as ranges of I_β and of f_β or K_β on this wing (x_β's follows:
    /// |x_β| < r_β √(m_β/m) < 1 by the rules).
    pub fn flap(&self, cfg: &Config, omega_theta: f64) -> Result<Option<Flap>> {
        let values = self.flap_values();
        let given = values.iter().skip(1).find_map(|&(key, v)| v.map(|v| (key, v)));
        let Some(hinge) = self.flap_hinge else {
            return match given {
                Some((key, v)) => Err(Error::invalid(
                    flap_name(key),
                    short(v),
                    "nothing without structure.flap_hinge (absent: the configuration's flap)",
                )),
                None => Ok(None),
            };
        };
        if hinge == 0.0 {
            if let Some((key, v)) = given {
                return Err(Error::invalid(
                    flap_name(key),
                    short(v),
                    "nothing beside structure.flap_hinge = 0 (no flap)",
                ));
            }
            return Ok(Some(Flap { chord_fraction: 0.0, ..cfg.flap }));
        }
        if !(hinge.is_finite() && (0.5..1.0).contains(&hinge)) {
            return Err(Error::invalid(
                "structure.flap_hinge",
                short(hinge),
                "0 (no flap) or a hinge in [0.5, 1) of the chord from the leading edge",
            ));
        }
        let need = |key: &'static str, v: Option<f64>| {
            v.ok_or_else(|| Error::invalid(flap_name(key), "nothing", "a number: a flap needs all its flap_* fields"))
        };
        let y1 = need("flap_span_start", self.flap_span_start)?;
        check("structure.flap_span_start", y1, 0.0, f64::MAX, false, false)?;
        let y2 = need("flap_span_end", self.flap_span_end)?;
        check("structure.flap_span_end", y2, 0.0, f64::MAX, true, false)?;
        let spring = match (self.flap_frequency, self.flap_hinge_stiffness) {
            (Some(hz), None) => {
                check("structure.flap_frequency", hz, 0.0, f64::MAX, true, false)?;
                Spring::Frequency(hz)
            }
            (None, Some(k)) => {
                check("structure.flap_hinge_stiffness", k, 0.0, f64::MAX, true, false)?;
                Spring::Stiffness(k)
            }
            (Some(_), Some(k)) => {
                return Err(Error::invalid(
                    "structure.flap_hinge_stiffness",
                    short(k),
                    "nothing beside structure.flap_frequency: the spring is one or the other",
                ))
            }
            (None, None) => {
                return Err(Error::invalid(
                    "structure.flap_frequency",
                    "nothing",
                    "a frequency in Hz (or structure.flap_hinge_stiffness in N·m/rad): a flap needs its spring",
                ))
            }
        };
        let mass = need("flap_mass", self.flap_mass)?;
        check("structure.flap_mass", mass, 0.0, f64::MAX, true, false)?;
        let cg = need("flap_centre_of_gravity", self.flap_centre_of_gravity)?;
        if !cg.is_finite() {
            return Err(Error::invalid("structure.flap_centre_of_gravity", short(cg), "a finite distance in m"));
        }
        let inertia = need("flap_inertia", self.flap_inertia)?;
        check("structure.flap_inertia", inertia, 0.0, f64::MAX, true, false)?;
        if let Some(rule) = self.flap_rules().into_iter().next() {
            return Err(rule.error(flap_name(rule.key), 1.0, rule.unit));
        }
        let (b, m) = (0.5 * self.chord, self.mass);
        let mut flap = Flap {
            chord_fraction: 1.0 - hinge,
            span_start: y1 / self.semispan,
            span_end: y2 / self.semispan,
            unbalance: mass * cg / (m * b),
            gyration: (inertia / (m * b * b)).sqrt(),
            ..cfg.flap
        };
        // Table 1's range of r_β, as I_β = r_β² m b².
        let with = Config { flap, ..cfg.clone() };
        let si = Si { name: "structure.flap_inertia", given: inertia, unit: "kg·m²/m", per: m * b * b, power: 2 };
        table1_range(&with, "flap.gyration", flap.gyration, si)?;
        let (ratio, si) = match spring {
            Spring::Frequency(hz) => {
                let per = omega_theta / (2.0 * std::f64::consts::PI);
                (
                    2.0 * std::f64::consts::PI * hz / omega_theta,
                    Si { name: "structure.flap_frequency", given: hz, unit: "Hz", per, power: 1 },
                )
            }
            Spring::Stiffness(k) => {
                let inertia = hinge_inertia(&with, b, self.density);
                if !(inertia.is_finite() && inertia > 0.0) {
                    return Err(Error::invalid(
                        "structure.flap_hinge_stiffness",
                        short(k),
                        "a flap with an inertia about its hinge along the beam (its ends' hinge points project apart on the elastic axis)",
                    ));
                }
                let per = omega_theta * omega_theta * inertia;
                (
                    (k / per).sqrt(),
                    Si { name: "structure.flap_hinge_stiffness", given: k, unit: "N·m/rad", per, power: 2 },
                )
            }
        };
        flap.frequency_ratio = ratio;
        // And of ω_β/ω_θ, as f_β = (ω_β/ω_θ) ω_θ/2π or K_β = (ω_β/ω_θ)² ω_θ² ∫I_β ds.
        table1_range(&Config { flap, ..cfg.clone() }, "flap.frequency_ratio", flap.frequency_ratio, si)?;
        Ok(Some(flap))
    }

    /// The rules tying the flap's fields to each other and to the wing's (each value
    /// given and in its range), every broken one as the bound of its field, in the file's
    /// units: the hinge aft of the elastic axis (Theodorsen's c > a: Table 1's rule of
    /// `flap.chord_fraction`); the outboard end beyond the inboard one and within the
    /// exposed semispan; the flap lighter than the section, m_β < m; and its inertia
    /// about its own c.g. positive, I_β − m_β d_β² > 0, which with m_β < m gives
    /// Table 1's r_β > |x_β| (r_β²/x_β² = I_β m/(m_β d_β)² > m/m_β > 1).
    pub(crate) fn flap_rules(&self) -> Vec<FlapBound> {
        let (Some(hinge), Some(y1), Some(y2), Some(mass), Some(cg), Some(inertia)) = (
            self.flap_hinge,
            self.flap_span_start,
            self.flap_span_end,
            self.flap_mass,
            self.flap_centre_of_gravity,
            self.flap_inertia,
        ) else {
            return Vec::new();
        };
        let bound = |key, value, lo, hi, hi_open, unit, why| FlapBound { key, value, lo, hi, hi_open, unit, why };
        [
            bound("flap_hinge", hinge, Some(self.elastic_axis), None, false, "", "the hinge aft of the elastic axis"),
            bound(
                "flap_span_end",
                y2,
                Some(y1),
                Some(self.semispan),
                false,
                "m",
                "beyond the inboard end, within the exposed semispan",
            ),
            bound("flap_mass", mass, None, Some(self.mass), true, "kg/m", "lighter than the section's mass per length"),
            bound(
                "flap_inertia",
                inertia,
                Some(mass * cg * cg),
                None,
                false,
                "kg·m²/m",
                "more than m_β d_β²: the flap's inertia about its own c.g. is positive (so r_β > |x_β|)",
            ),
        ]
        .into_iter()
        .filter(|b| !b.holds())
        .collect()
    }

    /// The inverse of [`Dimensional::apply`] for a configuration and chosen chord, ω_θ
    /// and density: the physical structure whose dimensionless parameters are `cfg`'s,
    /// with tip values where the beam's taper is not 1. Without flap fields: applied to a
    /// configuration with `cfg`'s flap it gives `cfg` (a flap's mass and c.g. are not
    /// apart in Table 1: [`SiFlap::of_config`] takes the mass).
    pub fn from_config(cfg: &Config, chord: f64, omega_theta: f64, density: f64) -> Self {
        let b = 0.5 * chord;
        let semispan = cfg.aspect_ratio * chord;
        let l = beam_length(semispan, chord, cfg.a, cfg);
        let mass = cfg.mass_ratio * std::f64::consts::PI * density * b * b;
        let inertia = mass * (cfg.r_alpha * b).powi(2);
        let ea = 0.5 * (1.0 + cfg.a);
        let ei = mass * (cfg.sigma * omega_theta * l * l / (BETA1 * BETA1)).powi(2);
        let gj = inertia * (2.0 * l * omega_theta / std::f64::consts::PI).powi(2);
        Dimensional {
            ei,
            gj,
            mass,
            inertia,
            elastic_axis: ea,
            centre_of_gravity: ea + cfg.x_alpha * b / chord,
            chord,
            semispan,
            density,
            ei_tip: tip(ei, cfg.beam_taper.ei),
            gj_tip: tip(gj, cfg.beam_taper.gj),
            mass_tip: tip(mass, cfg.beam_taper.mass),
            inertia_tip: tip(inertia, cfg.beam_taper.inertia),
            flap_hinge: None,
            flap_span_start: None,
            flap_span_end: None,
            flap_frequency: None,
            flap_hinge_stiffness: None,
            flap_mass: None,
            flap_centre_of_gravity: None,
            flap_inertia: None,
            point_masses: (!cfg.point_masses.is_empty()).then(|| {
                cfg.point_masses
                    .iter()
                    .map(|p| SiPointMass {
                        station: p.station * semispan,
                        mass: p.mass * mass * b,
                        offset: p.offset * b,
                        inertia: p.inertia * mass * b * b * b,
                    })
                    .collect()
            }),
            beam_table: (!cfg.beam_table.is_empty()).then(|| {
                let x_root = cfg.x_alpha * b;
                cfg.beam_table
                    .iter()
                    .map(|r| {
                        let local = chord * (1.0 - (1.0 - cfg.taper_ratio) * r.station);
                        // The row's axis Δa b aft of the reference line at ea of the chord.
                        let axis = ea + r.ea_shift * b / local;
                        SiBeamStation {
                            station: r.station * semispan,
                            ei: r.ei * ei,
                            gj: r.gj * gj,
                            mass: r.mass * mass,
                            inertia: r.inertia * inertia,
                            centre_of_gravity: axis + (x_root + r.cg_shift * b) / local,
                            elastic_axis: if r.ea_shift == 0.0 { 0.0 } else { axis },
                        }
                    })
                    .collect()
            }),
        }
    }
}

/// A number to 6 digits, for an error's text: a bound computed from others (1.2 · 0.03²
/// is not 0.00108 to the last bit, nor 0.6/0.01 60).
fn digits6(x: f64) -> String {
    short(format!("{x:.5e}").parse().unwrap_or(x))
}

/// An SI field that sets a Table 1 value t as `per`·t^`power` (t ≥ 0): its name, its
/// value `given` and its unit.
struct Si {
    name: &'static str,
    given: f64,
    unit: &'static str,
    per: f64,
    power: i32,
}

/// The error of the SI field `si` whose Table 1 value `v` of `key` is outside that
/// field's range in `cfg`: the SI field is refused by its own name, with the interval it
/// may take on this wing (Table 1's, through `si`'s map, which increases with t ≥ 0).
fn table1_range(cfg: &Config, key: &str, v: f64, si: Si) -> Result<()> {
    let Some(range) = crate::config::schema::param(key).and_then(|p| p.range()) else { return Ok(()) };
    if range.contains(cfg, v) {
        return Ok(());
    }
    let (lo, hi) = (range.lo.at(cfg), range.hi.at(cfg));
    let to_si = |t: f64| si.per * t.powi(si.power);
    Err(Error::invalid(
        si.name,
        short(si.given),
        format!(
            "a number in {}{}, {}{} {} on this wing: Table 1's {key} {} in {}",
            if range.open_lo { "(" } else { "[" },
            digits6(to_si(lo)),
            digits6(to_si(hi)),
            if range.open_hi { ")" } else { "]" },
            si.unit,
            digits6(v),
            range.numbers(cfg),
        ),
    ))
}

/// The flap's spring as a structure file gives it.
enum Spring {
    /// f_β, Hz.
    Frequency(f64),
    /// K_β, N·m/rad.
    Stiffness(f64),
}

/// The flap's inertia about its hinge over the beam, M_ββ = ∫I_β ds in kg·m², of `cfg`'s
/// flap (held free: a locked flap's spring is that of the same flap free) on the wing of
/// semichord `b` in air of density `density`: the beam's own integral
/// ([`Beam::flap_inertia`], over the stations of the hinge's ends with I_β following the
/// section's mass), which is in ρb⁵ in Table 1's units (I_β per length in ρb⁴, lengths in b).
fn hinge_inertia(cfg: &Config, b: f64, density: f64) -> f64 {
    let free = Config { flap: Flap { hinge: FlapHinge::Spring, ..cfg.flap }, ..cfg.clone() };
    Beam::of_config(&free, CHORD).flap_inertia() * density * b.powi(5)
}

/// A bound on a flap field set by others' values ([`Dimensional::flap_rules`]): `value`
/// must exceed `lo` and be at most `hi` (below it if `hi_open`), in the file's `unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FlapBound {
    /// The field's key.
    pub key: &'static str,
    /// Its value.
    pub value: f64,
    /// The lower end, excluded.
    pub lo: Option<f64>,
    /// The upper end.
    pub hi: Option<f64>,
    /// Whether the upper end is excluded.
    pub hi_open: bool,
    /// The file's unit of the field ("" for a fraction of the chord).
    pub unit: &'static str,
    /// Why, in words.
    pub why: &'static str,
}

impl FlapBound {
    /// Whether the value lies within.
    fn holds(&self) -> bool {
        self.lo.is_none_or(|lo| self.value > lo)
            && self.hi.is_none_or(|hi| if self.hi_open { self.value < hi } else { self.value <= hi })
    }

    /// The error of the field named `name`, its values shown in a unit `scale` of the
    /// file's per shown one (0.01 for % of the chord) called `unit`, to 6 digits.
    pub fn error(&self, name: &'static str, scale: f64, unit: &str) -> Error {
        let v = |x: f64| digits6(x / scale);
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        let interval = match (self.lo, self.hi) {
            (Some(lo), Some(hi)) => format!("in ({}, {}{}", v(lo), v(hi), if self.hi_open { ")" } else { "]" }),
            (Some(lo), None) => format!("> {}", v(lo)),
            (None, Some(hi)) => format!("{} {}", if self.hi_open { "<" } else { "≤" }, v(hi)),
            (None, None) => "any".to_string(),
        };
        Error::invalid(name, v(self.value), format!("a number {interval}{unit}: {}", self.why))
    }
}

/// A Table 1 flap in SI units: the values of a structure file's `flap_*` fields, with
/// both forms of the spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiFlap {
    /// The hinge line, fraction of the chord.
    pub hinge: f64,
    /// The ends, m spanwise from the exposed root.
    pub span: [f64; 2],
    /// f_β, Hz.
    pub frequency: f64,
    /// K_β, N·m/rad.
    pub hinge_stiffness: f64,
    /// m_β, kg/m.
    pub mass: f64,
    /// d_β, m aft of the hinge.
    pub centre_of_gravity: f64,
    /// I_β, kg·m²/m.
    pub inertia: f64,
}

impl SiFlap {
    /// The inverse of [`Dimensional::flap`]: `cfg`'s flap (none without one, c_f = 0) for
    /// the chord, ω_θ and density of [`Dimensional::from_config`], with the flap's mass
    /// per length `mass` (Table 1 has S_β, not m_β and d_β apart): d_β = x_β m b/m_β,
    /// I_β = r_β² m b², f_β = (ω_β/ω_θ) ω_θ/2π and K_β = ω_β² ∫I_β ds.
    pub fn of_config(cfg: &Config, chord: f64, omega_theta: f64, density: f64, mass: f64) -> Option<SiFlap> {
        let f = &cfg.flap;
        if f.chord_fraction <= 0.0 {
            return None;
        }
        let b = 0.5 * chord;
        let semispan = cfg.aspect_ratio * chord;
        let m = cfg.mass_ratio * std::f64::consts::PI * density * b * b;
        let omega_beta = f.frequency_ratio * omega_theta;
        Some(SiFlap {
            hinge: 1.0 - f.chord_fraction,
            span: [f.span_start * semispan, f.span_end * semispan],
            frequency: omega_beta / (2.0 * std::f64::consts::PI),
            hinge_stiffness: omega_beta * omega_beta * hinge_inertia(cfg, b, density),
            mass,
            centre_of_gravity: f.unbalance * m * b / mass,
            inertia: f.gyration * f.gyration * m * b * b,
        })
    }
}

/// A tip value from the root's and the tip-to-root ratio: none for a ratio of 1.
fn tip(root: f64, ratio: f64) -> Option<f64> {
    (ratio != 1.0).then_some(root * ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wing of 1 m chord (b = 0.5 m) and 2 m semispan, m = 10 kg/m, I_α = 0.625 kg·m²/m
    /// (r_α = 0.5), GJ = 1000 N·m², so ω_θ = (π/2L)√(GJ/I_α) = (π/4)·40 = 10π rad/s, with a
    /// flap hinged at 80 % over y = 1 … 2 m, f_β = 7.5 Hz, m_β = 2.5 kg/m, d_β = 0.025 m and
    /// I_β = 0.0346² · 10 · 0.5² = 0.0029929 kg·m²/m.
    fn flapped_wing() -> Dimensional {
        Dimensional {
            ei: 2000.0,
            gj: 1000.0,
            mass: 10.0,
            inertia: 0.625,
            elastic_axis: 0.4,
            centre_of_gravity: 0.45,
            chord: 1.0,
            semispan: 2.0,
            density: 1.225,
            flap_hinge: Some(0.8),
            flap_span_start: Some(1.0),
            flap_span_end: Some(2.0),
            flap_frequency: Some(7.5),
            flap_mass: Some(2.5),
            flap_centre_of_gravity: Some(0.025),
            flap_inertia: Some(0.0346 * 0.0346 * 10.0 * 0.25),
            ..Dimensional::from_config(&Config::default(), 1.0, 1.0, 1.0)
        }
    }

    fn close(a: f64, b: f64, what: &str) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-300), "{what}: {a} vs {b}");
    }

    #[test]
    fn a_flap_in_si_units_is_the_default_flap_of_table1() {
        // By hand: c_f = 1 − 0.8 = 0.2; η = 1/2 … 2/2 = 0.5 … 1; x_β = m_β d_β/(m b) =
        // 2.5 · 0.025/(10 · 0.5) = 0.0125; r_β = √(I_β/(m b²)) = 0.0346; ω_β = 2π · 7.5 =
        // 15π = 1.5 ω_θ. The flap's spring on the held wing is K_β = ω_β² ∫I_β ds = 225π² ·
        // 0.0029929 · 1 m = 6.646216277704576 N·m/rad (the flap 1 m of the unswept uniform
        // beam): given instead of f_β, the same ratio.
        let file = flapped_wing();
        let (cfg, scales) = file.apply(&Config::default()).unwrap();
        close(scales.omega_theta, 10.0 * std::f64::consts::PI, "ω_θ");
        let f = cfg.flap;
        close(f.chord_fraction, 0.2, "c_f");
        close(f.span_start, 0.5, "η_1");
        close(f.span_end, 1.0, "η_2");
        close(f.unbalance, 0.0125, "x_β");
        close(f.gyration, 0.0346, "r_β");
        close(f.frequency_ratio, 1.5, "ω_β/ω_θ");
        assert_eq!(f.hinge, Config::default().flap.hinge);
        let by_stiffness =
            Dimensional { flap_frequency: None, flap_hinge_stiffness: Some(6.646_216_277_704_576), ..file };
        let (cfg_k, _) = by_stiffness.apply(&Config::default()).unwrap();
        close(cfg_k.flap.frequency_ratio, 1.5, "ω_β/ω_θ from K_β");
        // K_β is the beam's hinge spring (K_ββ = ω_β² M_ββ, in ρb⁵ω_θ² of Table 1's units).
        let beam = Beam::of_config(&cfg, CHORD);
        let b = 0.5 * file.chord;
        let k = beam.hinge_stiffness() * file.density * b.powi(5) * scales.omega_theta.powi(2);
        close(k, 6.646_216_277_704_576, "the beam's K_ββ in N·m/rad");
        // And back, with the flap's mass: every field as it was.
        let back = SiFlap::of_config(&cfg, file.chord, scales.omega_theta, file.density, 2.5).unwrap();
        close(back.hinge, 0.8, "hinge");
        close(back.span[0], 1.0, "y_1");
        close(back.span[1], 2.0, "y_2");
        close(back.frequency, 7.5, "f_β");
        close(back.hinge_stiffness, 6.646_216_277_704_576, "K_β");
        close(back.centre_of_gravity, 0.025, "d_β");
        close(back.inertia, file.flap_inertia.unwrap(), "I_β");
        assert_eq!(SiFlap::of_config(&Config::default(), 1.0, 1.0, 1.0, 1.0), None, "no flap, none");
    }

    #[test]
    fn without_a_hinge_the_configurations_flap_stands_and_0_is_none() {
        let base = Config {
            flap: Flap { chord_fraction: 0.25, hinge: FlapHinge::Locked, ..Flap::default() },
            ..Config::default()
        };
        let plain = Dimensional { flap_hinge: None, ..Dimensional::from_config(&Config::default(), 1.0, 30.0, 1.2) };
        assert_eq!(plain.apply(&base).unwrap().0.flap, base.flap);
        let none = Dimensional { flap_hinge: Some(0.0), ..plain };
        assert_eq!(none.apply(&base).unwrap().0.flap, Flap { chord_fraction: 0.0, ..base.flap });
        // A flap of the file keeps the configuration's hinge (locked here).
        let flap = flapped_wing().apply(&base).unwrap().0.flap;
        assert_eq!((flap.chord_fraction, flap.hinge), (1.0 - 0.8, FlapHinge::Locked));
    }

    #[test]
    fn bad_flap_fields_are_named_with_their_range() {
        let good = flapped_wing();
        let name = |d: Dimensional| {
            let e = d.apply(&Config::default()).unwrap_err();
            (e.parameter().unwrap().to_string(), e.to_string())
        };
        for (bad, field, says) in [
            (
                Dimensional { flap_hinge: None, ..good.clone() },
                "structure.flap_span_start",
                "without structure.flap_hinge",
            ),
            (Dimensional { flap_hinge: Some(0.0), ..good.clone() }, "structure.flap_span_start", "flap_hinge = 0"),
            (Dimensional { flap_hinge: Some(0.3), ..good.clone() }, "structure.flap_hinge", "[0.5, 1)"),
            (
                Dimensional { flap_hinge: Some(0.6), elastic_axis: 0.65, ..good.clone() },
                "structure.flap_hinge",
                "> 0.65",
            ),
            (
                Dimensional { flap_span_start: Some(1.5), flap_span_end: Some(1.2), ..good.clone() },
                "structure.flap_span_end",
                "in (1.5, 2] m",
            ),
            (Dimensional { flap_span_end: Some(2.5), ..good.clone() }, "structure.flap_span_end", "in (1, 2] m"),
            (
                Dimensional { flap_hinge_stiffness: Some(5.0), ..good.clone() },
                "structure.flap_hinge_stiffness",
                "one or the other",
            ),
            (Dimensional { flap_frequency: None, ..good.clone() }, "structure.flap_frequency", "needs its spring"),
            (Dimensional { flap_frequency: Some(-1.0), ..good.clone() }, "structure.flap_frequency", "> 0"),
            (Dimensional { flap_inertia: None, ..good.clone() }, "structure.flap_inertia", "nothing"),
            (Dimensional { flap_mass: Some(10.0), ..good.clone() }, "structure.flap_mass", "< 10 kg/m"),
            (
                Dimensional { flap_centre_of_gravity: Some(f64::NAN), ..good.clone() },
                "structure.flap_centre_of_gravity",
                "finite",
            ),
            // r_β = √(0.0001/2.5) = 0.0063 < x_β = 0.0125: refused by the inertia, whose
            // least is m_β d_β² = 0.0015625 kg·m²/m.
            (Dimensional { flap_inertia: Some(1e-4), ..good.clone() }, "structure.flap_inertia", "> 0.0015625 kg·m²/m"),
            // Table 1's ω_β/ω_θ ≤ 100 is f_β ≤ 100 · 10π/2π = 500 Hz on this wing; r_β ≤ 1
            // is I_β ≤ m b² = 2.5 kg·m²/m.
            (
                Dimensional { flap_frequency: Some(600.0), ..good.clone() },
                "structure.flap_frequency",
                "[0.005, 500] Hz",
            ),
            (Dimensional { flap_inertia: Some(3.0), ..good.clone() }, "structure.flap_inertia", "(0, 2.5] kg·m²/m"),
        ] {
            let (got, text) = name(bad);
            assert_eq!(got, field, "{text}");
            assert!(text.contains(says), "{text} lacks {says:?}");
        }
    }

    #[test]
    fn a_structure_file_takes_the_flaps_keys() {
        let text = serde_json::to_string(&flapped_wing()).unwrap();
        assert!(text.contains("\"flap_hinge\":0.8") && !text.contains("flap_hinge_stiffness"), "{text}");
        assert_eq!(Dimensional::from_json(&text).unwrap(), flapped_wing());
        let typo = text.replace("flap_mass", "flap_weight");
        let e = Dimensional::from_json(&typo).unwrap_err().to_string();
        assert!(e.contains("flap_weight") && e.contains("flap_mass"), "{e}");
        let null = text.replace("\"flap_mass\":2.5", "\"flap_mass\":null");
        assert_eq!(Dimensional::from_json(&null).unwrap_err().parameter(), Some("structure.flap_mass"));
    }

    #[test]
    fn a_table_1_beam_table_goes_to_si_and_back() {
        // A tapered wing (λ 0.5) with a step and a c.g. shift: from_config writes the
        // SI rows (the c.g. as a fraction of the local chord), convert reads them back to
        // the same rows to round-off.
        use crate::config::beam_table::BeamStation;
        let row = |station: f64, r: f64, cg_shift: f64| BeamStation {
            station,
            ei: r,
            gj: r,
            mass: r,
            inertia: r,
            cg_shift,
            ea_shift: 0.0,
        };
        let cfg = Config {
            taper_ratio: 0.5,
            x_alpha: 0.1,
            beam_table: vec![row(0.0, 1.0, 0.0), row(0.4, 0.9, 0.05), row(0.4, 0.6, 0.1), row(1.0, 0.5, -0.05)],
            ..Config::default()
        };
        let si = Dimensional::from_config(&cfg, 0.8, 40.0, 1.1);
        let table = si.beam_table.as_ref().expect("the SI rows");
        assert_eq!((table.len(), table[0].ei), (4, si.ei));
        let (back, _) = si.convert(&Config { beam_table: Vec::new(), ..cfg.clone() }).unwrap();
        for (a, b) in back.beam_table.iter().zip(&cfg.beam_table) {
            for (x, y) in [
                (a.station, b.station),
                (a.ei, b.ei),
                (a.mass, b.mass),
                (a.inertia, b.inertia),
                (a.cg_shift, b.cg_shift),
            ] {
                assert!((x - y).abs() < 1e-12, "{a:?} against {b:?}");
            }
        }
        assert!((back.x_alpha - cfg.x_alpha).abs() < 1e-12);
    }

    #[test]
    fn a_shifted_axis_goes_to_si_and_back() {
        // λ 0.5, a = −0.2 (the axis at 0.4 of every chord): rows whose axis lies 0.1 b
        // ahead and 0.15 b aft of that line, c.g. shifts about the local axis. from_config
        // writes each shifted row's axis as a fraction of its chord, 0.4 + Δa b/c(η),
        // leaves the unshifted rows' out (0), and convert reads them back to round-off
        // (1e-12: a few operations on numbers of order 1).
        use crate::config::beam_table::BeamStation;
        let row = |station: f64, r: f64, cg_shift: f64, ea_shift: f64| BeamStation {
            station,
            ei: r,
            gj: r,
            mass: r,
            inertia: r,
            cg_shift,
            ea_shift,
        };
        let cfg = Config {
            taper_ratio: 0.5,
            x_alpha: 0.1,
            beam_table: vec![
                row(0.0, 1.0, 0.0, 0.0),
                row(0.4, 0.9, 0.05, 0.0),
                row(0.4, 0.6, 0.1, -0.1),
                row(1.0, 0.5, -0.05, 0.15),
            ],
            ..Config::default()
        };
        let (chord, b) = (0.8, 0.4);
        let si = Dimensional::from_config(&cfg, chord, 40.0, 1.1);
        let table = si.beam_table.clone().expect("the SI rows");
        assert_eq!([table[0].elastic_axis, table[1].elastic_axis], [0.0, 0.0]);
        // Row 2 at η 0.4: c = 0.8 · 0.8 = 0.64 m, 0.4 − 0.1 · 0.4/0.64; row 3 at the tip.
        assert!((table[2].elastic_axis - (0.4 - 0.1 * b / 0.64)).abs() < 1e-12, "{:?}", table[2]);
        assert!((table[3].elastic_axis - (0.4 + 0.15 * b / 0.4)).abs() < 1e-12, "{:?}", table[3]);
        // The c.g. stays x_α + Δx_α b aft of the local axis: row 3's 0.05 b.
        assert!((table[3].centre_of_gravity - table[3].elastic_axis - 0.05 * b / 0.4).abs() < 1e-12);
        let text = serde_json::to_string(&si).unwrap();
        assert_eq!(text.matches("\"elastic_axis\"").count(), 3, "the structure's and rows 2 and 3: {text}");
        let (back, _) = si.convert(&Config { beam_table: Vec::new(), ..cfg.clone() }).unwrap();
        for (a, b) in back.beam_table.iter().zip(&cfg.beam_table) {
            for (x, y) in
                [(a.station, b.station), (a.inertia, b.inertia), (a.cg_shift, b.cg_shift), (a.ea_shift, b.ea_shift)]
            {
                assert!((x - y).abs() < 1e-12, "{a:?} against {b:?}");
            }
        }
        // The root's axis is the structure's; a row's is a fraction of its chord.
        let mut root = table.clone();
        root[0].elastic_axis = 0.45;
        let e = Dimensional { beam_table: Some(root), ..si.clone() }.convert(&cfg).unwrap_err();
        assert_eq!(e.parameter(), Some("structure.beam_table.elastic_axis"));
        assert!(e.to_string().contains("0.45 in row 0"), "{e}");
        let mut far = table.clone();
        far[2].elastic_axis = 1.2;
        let e = Dimensional { beam_table: Some(far), ..si.clone() }.convert(&cfg).unwrap_err();
        assert!(e.to_string().contains("1.2 in row 2"), "{e}");
    }
}
