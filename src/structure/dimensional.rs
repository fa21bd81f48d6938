//! A structure in physical units: the conversion to and from the dimensionless
//! parameters of Table 1 (docs/method.md §2), with optional tip values of EI, GJ, m and
//! I_α for a beam whose properties vary linearly from the root to the tip (§2.2).

use serde::{Deserialize, Serialize};

use crate::config::Config;
use crate::error::{short, Error, Result};
use crate::structure::beam::BETA1;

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

/// A structure given in physical units, converted to the dimensionless parameters of
/// Table 1 (docs/method.md §2). SI units throughout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
        let optional = TIP_FIELDS.map(|(k, _)| k).join(", ");
        let Value::Object(map) = &value else {
            return Err(Error::invalid("structure", "not an object", format!("a JSON object with the keys {keys}")));
        };
        if let Some(k) = map.keys().find(|k| !FIELDS.iter().chain(&TIP_FIELDS).any(|(f, _)| f == k)) {
            return Err(Error::invalid(
                "structure",
                format!("the unknown key {k:?}"),
                format!("only the keys {keys} and, optionally, {optional}"),
            ));
        }
        for (key, name) in TIP_FIELDS {
            match map.get(key) {
                None | Some(Value::Number(_)) => {}
                Some(Value::Null) => return Err(Error::invalid(name, "null", "a finite number (JSON has no NaN)")),
                Some(_) => return Err(Error::invalid(name, "not a number", "a finite number")),
            }
        }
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
        let cfg = Config {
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
        Ok((cfg, Scales { semichord: b, omega_theta, speed: b * omega_theta }))
    }

    /// The inverse of [`Dimensional::apply`] for a configuration and chosen chord, ω_θ
    /// and density: the physical structure whose dimensionless parameters are `cfg`'s,
    /// with tip values where the beam's taper is not 1.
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
        }
    }
}

/// A tip value from the root's and the tip-to-root ratio: none for a ratio of 1.
fn tip(root: f64, ratio: f64) -> Option<f64> {
    (ratio != 1.0).then_some(root * ratio)
}
