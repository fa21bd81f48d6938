//! The one configuration shared by the CLI, the web page and the JS API.
//!
//! It is plain data (serde, JSON) with documented fields and the paper's defaults
//! (Table 1, DESIGN.md §2 and §6). [`Config::validate`] checks every field and returns an
//! [`Error::InvalidParameter`] that names the field and its valid range.
//!
//! Units: the structure is dimensionless as in Table 1 (semichord b = 1, ρ = 1,
//! ω_θ = 1); lengths of the geometry are in chords, so the chord is c = 2b = 2.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
pub use crate::geometry::wake::WakeModel;

/// Largest memory the dense influence matrices may take, in bytes. A browser tab often
/// has well under 2 GiB for a wasm module; refusing early beats an out-of-memory abort.
pub const MATRIX_MEMORY_LIMIT: u64 = 1536 * 1024 * 1024;

/// A named mesh resolution (panels per surface, chordwise × spanwise).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshPreset {
    /// 16 × 10 per surface: the default, fast enough for the browser in well under a
    /// second. Fewer than 16 chordwise panels resolve the leading-edge suction poorly
    /// (8 panels overestimate the pressure-integrated lift slope by 14 %).
    Coarse,
    /// 16 × 24 per surface.
    Medium,
    /// 16 × 50 per surface: the paper's mesh (§V).
    Paper,
}

impl MeshPreset {
    /// Panels per surface (chordwise, spanwise).
    pub fn panels(self) -> (usize, usize) {
        match self {
            MeshPreset::Coarse => (16, 10),
            MeshPreset::Medium => (16, 24),
            MeshPreset::Paper => (16, 50),
        }
    }

    /// Parses `coarse`, `medium` or `paper`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "coarse" => Ok(MeshPreset::Coarse),
            "medium" => Ok(MeshPreset::Medium),
            "paper" => Ok(MeshPreset::Paper),
            other => Err(Error::invalid("mesh", format!("{other:?}"), "one of \"coarse\", \"medium\", \"paper\"")),
        }
    }
}

/// The wing mesh: a preset name, or explicit panel counts per surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum MeshSpec {
    /// `"coarse"`, `"medium"` or `"paper"`.
    Preset(MeshPreset),
    /// `{"chordwise": 16, "spanwise": 50}`: panels on each of the upper and lower surfaces.
    Custom {
        /// Chordwise panels on each surface (full-cosine spacing).
        chordwise: usize,
        /// Spanwise panels (strips) from root to tip.
        spanwise: usize,
    },
}

impl MeshSpec {
    /// Panels per surface (chordwise, spanwise).
    pub fn panels(&self) -> (usize, usize) {
        match *self {
            MeshSpec::Preset(p) => p.panels(),
            MeshSpec::Custom { chordwise, spanwise } => (chordwise, spanwise),
        }
    }
}

/// How the spanwise strip edges are placed between root and tip.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpanwiseSpacing {
    /// Equal strips.
    Uniform,
    /// Half-cosine, y_j = s·sin(πj/2n): fine at the tip, where the loading falls to zero.
    TipCosine,
}

/// The full input of an analysis. Missing JSON fields take the defaults below.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// σ = ω_h/ω_θ, uncoupled bending–torsion frequency ratio (Table 1: 0.4).
    pub sigma: f64,
    /// a, elastic axis position: x_ea = (1 + a)·b aft of the leading edge (Table 1: −0.2).
    pub a: f64,
    /// x_α, static unbalance: c.g. x_α·b aft of the elastic axis (Table 1: 0.1).
    pub x_alpha: f64,
    /// μ̃ = m/(πρb²), mass ratio (Table 1: 20).
    pub mass_ratio: f64,
    /// r_α, radius of gyration about the elastic axis in semichords (Table 1: 0.5).
    pub r_alpha: f64,
    /// Exposed semispan over chord, s = AR·c: the paper's aspect ratio of a wall-mounted
    /// half wing (DESIGN.md §2). The mirrored full wing has aspect ratio 2·AR.
    pub aspect_ratio: f64,
    /// Body diameter over chord, D/c; 0 is the wing alone on a reflection plane. With
    /// D > 0 the wing sits at mid-height on the side of a half body of revolution
    /// ([`Fuselage`]) and `aspect_ratio` is the exposed semispan over chord.
    pub body_diameter_ratio: f64,
    /// Shape of the fuselage and the wing's place on it (used when D > 0).
    pub fuselage: Fuselage,
    /// Thickness over chord of the NACA 00xx section (0.12 for NACA 0012).
    pub thickness_ratio: f64,
    /// Wing panels per surface: a preset or explicit counts.
    pub mesh: MeshSpec,
    /// Spanwise placement of the strip edges.
    pub spanwise_spacing: SpanwiseSpacing,
    /// Wake length in chords (paper: 10).
    pub wake_length: f64,
    /// Wake rows along the stream (paper: 40, so δ = c/4).
    pub wake_rows: usize,
    /// Length of the first wake row as a fraction of δ, for the constant wake model
    /// (DESIGN.md §2: 0.25; the paper: 1).
    pub wake_first_row: f64,
    /// How the wake values are spread along a strip: `"linear"` between nodes δ apart
    /// (default), or `"constant"` rows with a short first row (DESIGN.md §2; with
    /// `wake_first_row = 1` the paper's wake). The constant wake's unsteady lift depends
    /// on the first-row length even as δ → 0 once the trailing-edge panels are smaller
    /// than δ; the linear one converges (README, "Unsteady validation").
    pub wake_model: WakeModel,
    /// Aerodynamic modes n_a kept in the reduced-order model (paper: 20); a complex pair
    /// split by the cut is kept whole, so one more may be kept.
    pub aero_modes: usize,
    /// What the unsteady pressure is linearised about (DESIGN.md §3.6).
    pub pressure_linearisation: Linearisation,
    /// Structural modes n_q (paper: 4).
    pub struct_modes: usize,
    /// Finite elements of the beam.
    pub beam_elements: usize,
    /// Modal critical-damping ratio γ of every structural mode (Eq. 2).
    pub structural_damping: f64,
    /// The speeds U/(bω_θ) of the sweep.
    pub speeds: SpeedRange,
}

/// The fuselage: a body of revolution of diameter D = `body_diameter_ratio`·c with an
/// ellipsoidal nose, a cylindrical middle that carries the whole root chord, and an
/// ellipsoidal tail. Lengths in chords, measured from the nose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Fuselage {
    /// Overall length L/c (default 6).
    pub length: f64,
    /// Distance of the wing's root leading edge behind the nose, x_LE/c (default 2.5).
    pub wing_position: f64,
    /// Length of the ellipsoidal nose, l_n/c (default 1); the cylinder starts there.
    pub nose_length: f64,
    /// Length of the ellipsoidal tail, l_t/c (default 1.5); the cylinder ends there.
    pub tail_length: f64,
}

impl Default for Fuselage {
    fn default() -> Self {
        Fuselage { length: 6.0, wing_position: 2.5, nose_length: 1.0, tail_length: 1.5 }
    }
}

impl Fuselage {
    /// Checks the lengths: the root chord must lie on the cylinder, between the nose and
    /// the tail.
    pub fn validate(&self) -> Result<()> {
        check_range("fuselage.length", self.length, 0.0, 100.0, true, false)?;
        check_range("fuselage.nose_length", self.nose_length, 0.0, self.length, true, true)?;
        check_range("fuselage.tail_length", self.tail_length, 0.0, self.length - self.nose_length, true, true)?;
        let lo = self.nose_length;
        let hi = self.length - self.tail_length - 1.0;
        // 1e-9 chords of slack: a cylinder exactly one chord long is meant to fit.
        let slack = 1e-9;
        if !(self.wing_position.is_finite() && self.wing_position >= lo - slack && self.wing_position <= hi + slack) {
            return Err(Error::invalid(
                "fuselage.wing_position",
                self.wing_position,
                if hi + slack >= lo {
                    format!(
                        "a position in [{lo}, {hi}] chords: the root chord must lie on the cylinder, behind the nose and ahead of the tail"
                    )
                } else {
                    format!(
                        "a fuselage whose cylinder can carry the root chord: length − nose_length − tail_length is {:.4} chords here, less than 1",
                        self.length - self.nose_length - self.tail_length
                    )
                },
            ));
        }
        Ok(())
    }
}

/// Evenly spaced speeds of the stability sweep, U/(bω_θ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedRange {
    /// Lowest speed (> 0).
    pub min: f64,
    /// Highest speed (> min).
    pub max: f64,
    /// Number of speeds (≥ 2).
    pub count: usize,
}

impl SpeedRange {
    /// The speeds.
    pub fn values(&self) -> Vec<f64> {
        let n = self.count.max(2);
        (0..n).map(|i| self.min + (self.max - self.min) * i as f64 / (n - 1) as f64).collect()
    }

    /// Parses `MIN:MAX:N`.
    pub fn parse(text: &str) -> Result<Self> {
        let parts: Vec<&str> = text.split(':').collect();
        let bad = || Error::invalid("speeds", format!("{text:?}"), "MIN:MAX:N, e.g. 0.5:5:60");
        if parts.len() != 3 {
            return Err(bad());
        }
        let min = parts[0].trim().parse::<f64>().map_err(|_| bad())?;
        let max = parts[1].trim().parse::<f64>().map_err(|_| bad())?;
        let count = parts[2].trim().parse::<usize>().map_err(|_| bad())?;
        Ok(SpeedRange { min, max, count })
    }
}

/// The flow the unsteady pressure C_p = −(2/U²)(U O μ + μ̇) is linearised about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Linearisation {
    /// O = (V_s/U)·∇_s with the local steady surface velocity V_s (DESIGN.md §3.6).
    Steady,
    /// O = x̂·∇_s, the paper's choice: loses ~13 % of a 12 % thick section's lift.
    Freestream,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            sigma: 0.4,
            a: -0.2,
            x_alpha: 0.1,
            mass_ratio: 20.0,
            r_alpha: 0.5,
            aspect_ratio: 2.0,
            body_diameter_ratio: 0.0,
            fuselage: Fuselage::default(),
            thickness_ratio: 0.12,
            mesh: MeshSpec::Preset(MeshPreset::Coarse),
            spanwise_spacing: SpanwiseSpacing::TipCosine,
            wake_length: 10.0,
            wake_rows: 40,
            wake_first_row: 0.25,
            wake_model: WakeModel::Linear,
            aero_modes: 20,
            pressure_linearisation: Linearisation::Steady,
            struct_modes: 4,
            beam_elements: 50,
            structural_damping: 0.0,
            speeds: SpeedRange { min: 0.1, max: 5.0, count: 50 },
        }
    }
}

/// Checks that `value` is finite and lies in `[lo, hi]` (or the open ends asked for).
fn check_range(name: &'static str, value: f64, lo: f64, hi: f64, open_lo: bool, open_hi: bool) -> Result<()> {
    let lo_ok = if open_lo { value > lo } else { value >= lo };
    let hi_ok = if open_hi { value < hi } else { value <= hi };
    if value.is_finite() && lo_ok && hi_ok {
        Ok(())
    } else {
        let expected = format!(
            "a finite number in {}{lo}, {hi}{}",
            if open_lo { "(" } else { "[" },
            if open_hi { ")" } else { "]" }
        );
        Err(Error::invalid(name, value, expected))
    }
}

fn check_count(name: &'static str, value: usize, lo: usize, hi: usize) -> Result<()> {
    if (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(Error::invalid(name, value, format!("an integer in [{lo}, {hi}]")))
    }
}

impl Config {
    /// Parses a JSON configuration; absent fields take their defaults.
    pub fn from_json(text: &str) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| Error::Parse { message: e.to_string() })
    }

    /// The configuration as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a Config always serialises")
    }

    /// Chordwise panels per surface and spanwise strips.
    pub fn panels(&self) -> (usize, usize) {
        self.mesh.panels()
    }

    /// Checks every field; the error names the first field out of range.
    pub fn validate(&self) -> Result<()> {
        check_range("sigma", self.sigma, 0.0, 5.0, true, false)?;
        check_range("a", self.a, -1.0, 1.0, true, true)?;
        check_range("x_alpha", self.x_alpha, -1.0, 1.0, true, true)?;
        check_range("mass_ratio", self.mass_ratio, 0.0, 1.0e5, true, false)?;
        check_range("r_alpha", self.r_alpha, 0.0, 2.0, true, false)?;
        if self.r_alpha * self.r_alpha <= self.x_alpha * self.x_alpha {
            return Err(Error::invalid(
                "r_alpha",
                self.r_alpha,
                format!(
                    "r_alpha > |x_alpha| = {} (a section's inertia about its c.g. is positive)",
                    self.x_alpha.abs()
                ),
            ));
        }
        check_range("aspect_ratio", self.aspect_ratio, 0.1, 200.0, false, false)?;
        check_range("body_diameter_ratio", self.body_diameter_ratio, 0.0, 2.0, false, false)?;
        check_range("thickness_ratio", self.thickness_ratio, 0.01, 0.4, false, false)?;
        if self.body_diameter_ratio > 0.0 {
            self.check_body()?;
        }
        let (nc, ns) = self.panels();
        check_count("mesh.chordwise", nc, 2, 200)?;
        check_count("mesh.spanwise", ns, 1, 500)?;
        check_range("wake_length", self.wake_length, 0.0, 5000.0, true, false)?;
        check_count("wake_rows", self.wake_rows, 1, 2000)?;
        check_range("wake_first_row", self.wake_first_row, 0.0, 1.0, true, false)?;
        // The mesh's own limit (one mode per wake panel, less the z = 0 ones) is checked
        // where the modes are computed.
        check_count("aero_modes", self.aero_modes, 1, 4000)?;
        check_count("beam_elements", self.beam_elements, 2, 1000)?;
        check_count("struct_modes", self.struct_modes, 1, (3 * self.beam_elements).min(50))?;
        check_range("structural_damping", self.structural_damping, 0.0, 1.0, false, true)?;
        check_range("speeds.min", self.speeds.min, 0.0, 1e3, true, false)?;
        if !(self.speeds.max.is_finite() && self.speeds.max > self.speeds.min && self.speeds.max <= 1e3) {
            return Err(Error::invalid(
                "speeds.max",
                self.speeds.max,
                format!("a finite speed in ({}, 1000]: the range must increase", self.speeds.min),
            ));
        }
        check_count("speeds.count", self.speeds.count, 2, 5000)?;
        check_memory(self.body_panels(), self.wake_panels())
    }

    /// The wing-body geometry: the fuselage's lengths, a body that the root section
    /// fits on and that is not wider than the wing.
    fn check_body(&self) -> Result<()> {
        self.fuselage.validate()?;
        // The root section meets the cylinder at ψ = asin(z/R); beyond ~50° the junction
        // panels degenerate, so t/2 ≤ 0.8·R, i.e. D/c ≥ 1.25·t/c.
        let min_d = 1.25 * self.thickness_ratio;
        if self.body_diameter_ratio < min_d {
            return Err(Error::invalid(
                "body_diameter_ratio",
                self.body_diameter_ratio,
                format!(
                    "0 (wing alone) or a diameter in [{min_d}, {}]: the root section (t/c = {}) must fit on the body's side with room to spare",
                    (2.0 * self.aspect_ratio).min(2.0),
                    self.thickness_ratio
                ),
            ));
        }
        // A body wider than the span of the exposed wings is a body with fins, not a wing-body.
        if self.body_diameter_ratio > 2.0 * self.aspect_ratio {
            return Err(Error::invalid(
                "body_diameter_ratio",
                self.body_diameter_ratio,
                format!(
                    "at most 2 × aspect_ratio = {}: the body may not be wider than the two exposed wings together",
                    2.0 * self.aspect_ratio
                ),
            ));
        }
        Ok(())
    }

    /// Body panels: upper and lower wing surfaces, the tip cap and, with a body, the
    /// fuselage panels.
    pub fn body_panels(&self) -> usize {
        let (nc, ns) = self.panels();
        let fuselage = if self.body_diameter_ratio > 0.0 {
            crate::geometry::fuselage::FuselageSpec::from_config(self).panel_count()
        } else {
            0
        };
        2 * nc * ns + nc + fuselage
    }

    /// Wake panels: one strip per spanwise wing strip, `wake_rows` rows.
    pub fn wake_panels(&self) -> usize {
        self.panels().1 * self.wake_rows
    }
}

/// Bytes the dense influence matrices take for a mesh: C and B_σ (n_B²), the factorised
/// copy (n_B²) and the wake influence D (n_B·n_W), all f64.
pub fn matrix_bytes(body_panels: usize, wake_panels: usize) -> u64 {
    let nb = body_panels as u64;
    8 * nb * (3 * nb + wake_panels as u64)
}

/// Refuses a mesh whose dense matrices exceed [`MATRIX_MEMORY_LIMIT`].
pub fn check_memory(body_panels: usize, wake_panels: usize) -> Result<()> {
    let bytes = matrix_bytes(body_panels, wake_panels);
    if bytes > MATRIX_MEMORY_LIMIT {
        return Err(Error::MeshTooLarge { body_panels, wake_panels, bytes, limit: MATRIX_MEMORY_LIMIT });
    }
    Ok(())
}

/// A structure given in physical units, converted to the dimensionless parameters of
/// Table 1 (DESIGN.md §2). SI units throughout.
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
    /// Chord c, m.
    pub chord: f64,
    /// Exposed semispan (beam length) L, m.
    pub semispan: f64,
    /// Air density ρ, kg/m³.
    pub density: f64,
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

impl Dimensional {
    /// The configuration with Table 1's parameters and the aspect ratio replaced by the
    /// ones of this structure, and the scales that convert results back to SI units:
    /// b = c/2, a = 2x_ea/c − 1, x_α = (x_cg − x_ea)/b, μ̃ = m/(πρb²), r_α = √(I_α/(m b²)),
    /// ω_θ = (π/2L)√(GJ/I_α), ω_h = (1.875104/L)²√(EI/m), σ = ω_h/ω_θ, AR = L/c.
    pub fn apply(&self, base: &Config) -> Result<(Config, Scales)> {
        for (name, v) in [
            ("structure.ei", self.ei),
            ("structure.gj", self.gj),
            ("structure.mass", self.mass),
            ("structure.inertia", self.inertia),
            ("structure.chord", self.chord),
            ("structure.semispan", self.semispan),
            ("structure.density", self.density),
        ] {
            check_range(name, v, 0.0, f64::MAX, true, false)?;
        }
        check_range("structure.elastic_axis", self.elastic_axis, 0.0, 1.0, true, true)?;
        check_range("structure.centre_of_gravity", self.centre_of_gravity, 0.0, 1.0, true, true)?;
        let b = 0.5 * self.chord;
        let l = self.semispan;
        let omega_theta = std::f64::consts::PI / (2.0 * l) * (self.gj / self.inertia).sqrt();
        let omega_h = (crate::beam::BETA1 / l).powi(2) * (self.ei / self.mass).sqrt();
        let cfg = Config {
            sigma: omega_h / omega_theta,
            a: 2.0 * self.elastic_axis - 1.0,
            x_alpha: (self.centre_of_gravity - self.elastic_axis) * self.chord / b,
            mass_ratio: self.mass / (std::f64::consts::PI * self.density * b * b),
            r_alpha: (self.inertia / (self.mass * b * b)).sqrt(),
            aspect_ratio: l / self.chord,
            ..base.clone()
        };
        cfg.validate()?;
        Ok((cfg, Scales { semichord: b, omega_theta, speed: b * omega_theta }))
    }

    /// The inverse of [`Dimensional::apply`] for a configuration and chosen chord, ω_θ
    /// and density: the physical structure whose dimensionless parameters are `cfg`'s.
    pub fn from_config(cfg: &Config, chord: f64, omega_theta: f64, density: f64) -> Self {
        let b = 0.5 * chord;
        let l = cfg.aspect_ratio * chord;
        let mass = cfg.mass_ratio * std::f64::consts::PI * density * b * b;
        let inertia = mass * (cfg.r_alpha * b).powi(2);
        let ea = 0.5 * (1.0 + cfg.a);
        Dimensional {
            ei: mass * (cfg.sigma * omega_theta * l * l / (crate::beam::BETA1 * crate::beam::BETA1)).powi(2),
            gj: inertia * (2.0 * l * omega_theta / std::f64::consts::PI).powi(2),
            mass,
            inertia,
            elastic_axis: ea,
            centre_of_gravity: ea + cfg.x_alpha * b / chord,
            chord,
            semispan: l,
            density,
        }
    }
}
