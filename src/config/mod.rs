//! The one configuration shared by the CLI, the web page and the JS API.
//!
//! It is plain data (serde, JSON) with documented fields and the paper's defaults
//! (Table 1, docs/method.md §2 and §6). Each field's name, symbol, unit and valid range
//! are written once, in the parameter table of [`schema`]; [`Config::field_errors`]
//! checks them all. The full check, with the size of the mesh, is
//! [`Config::validate_all`], and a [`crate::case::Case`] is the checked configuration the
//! pipeline takes (both in [`crate::case`], above the geometry).
//!
//! Units: the structure is dimensionless as in Table 1 (semichord b = 1, ρ = 1,
//! ω_θ = 1); lengths of the geometry are in chords, so the chord is c = 2b = 2.
//!
//! This module is at the bottom of the module graph: it imports nothing but the error
//! type.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

mod auto_mesh;
pub mod beam_table;
mod json;
pub mod modal_damping;
pub mod point_masses;
pub mod schema;
pub mod table;
pub mod tables;

pub use auto_mesh::{auto_panels, coarse_mesh_warning};
pub use json::{field_name, keys_hint, read_file, strip_bom, unrepresentable, FILE_LIMIT};

/// How the wake values are spread along a strip (docs/method.md §3.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WakeModel {
    /// Constant-strength rows with a short first row.
    Constant,
    /// Piecewise-linear Δφ between nodes δ apart.
    Linear,
}

/// A named mesh resolution (panels per surface, chordwise × spanwise).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshPreset {
    /// The default: panel counts chosen from the thickness ratio and the aspect ratio,
    /// the cheapest we found that keep U_F within 1.5 % of the mesh-converged value
    /// ([`auto_panels`]).
    Auto,
    /// 16 × 10 per surface: the earlier default, the fastest. U_F is 1.2–2 % high on it
    /// (docs/validation.md, mesh accuracy).
    Coarse,
    /// 16 × 24 per surface.
    Medium,
    /// 16 × 50 per surface: the paper's mesh (§V).
    Paper,
}

impl MeshPreset {
    /// Panels per surface (chordwise, spanwise) of a fixed preset; `None` for
    /// [`MeshPreset::Auto`], whose counts depend on the configuration
    /// ([`Config::panels`]).
    pub fn panels(self) -> Option<(usize, usize)> {
        match self {
            MeshPreset::Auto => None,
            MeshPreset::Coarse => Some((16, 10)),
            MeshPreset::Medium => Some((16, 24)),
            MeshPreset::Paper => Some((16, 50)),
        }
    }

    /// Its name in the configuration.
    pub fn name(self) -> &'static str {
        match self {
            MeshPreset::Auto => "auto",
            MeshPreset::Coarse => "coarse",
            MeshPreset::Medium => "medium",
            MeshPreset::Paper => "paper",
        }
    }

    /// Parses `auto`, `coarse`, `medium` or `paper`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "auto" => Ok(MeshPreset::Auto),
            "coarse" => Ok(MeshPreset::Coarse),
            "medium" => Ok(MeshPreset::Medium),
            "paper" => Ok(MeshPreset::Paper),
            other => Err(Error::invalid(
                "mesh",
                crate::error::quoted(other),
                "one of \"auto\", \"coarse\", \"medium\", \"paper\"",
            )),
        }
    }
}

/// The wing mesh: a preset name, or explicit panel counts per surface. Read by hand
/// ([`MeshSpec`]'s `Deserialize`), not as an untagged enum, so that an unknown key in
/// the counts is refused by name.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MeshSpec {
    /// `"auto"`, `"coarse"`, `"medium"` or `"paper"`.
    Preset(MeshPreset),
    /// `{"chordwise": 16, "spanwise": 50}`: panels on each of the upper and lower surfaces.
    Custom {
        /// Chordwise panels on each surface (full-cosine spacing).
        chordwise: usize,
        /// Spanwise panels (strips) from root to tip.
        spanwise: usize,
    },
}

impl<'de> Deserialize<'de> for MeshSpec {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> std::result::Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = MeshSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a mesh: \"auto\", \"coarse\", \"medium\", \"paper\" or {\"chordwise\": n, \"spanwise\": n}",
                )
            }
            fn visit_str<E: serde::de::Error>(self, name: &str) -> std::result::Result<MeshSpec, E> {
                MeshPreset::parse(name).map(MeshSpec::Preset).map_err(E::custom)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> std::result::Result<MeshSpec, A::Error> {
                use serde::de::Error as _;
                let (mut chordwise, mut spanwise) = (None, None);
                while let Some(key) = map.next_key::<String>()? {
                    let slot = match key.as_str() {
                        "chordwise" => &mut chordwise,
                        "spanwise" => &mut spanwise,
                        other => {
                            return Err(A::Error::custom(format!(
                                "unknown key {other:?} in `mesh`: only chordwise and spanwise"
                            )))
                        }
                    };
                    if slot.is_some() {
                        return Err(A::Error::custom(format!("`mesh.{key}` given twice")));
                    }
                    *slot = Some(map.next_value::<usize>()?);
                }
                match (chordwise, spanwise) {
                    (Some(chordwise), Some(spanwise)) => Ok(MeshSpec::Custom { chordwise, spanwise }),
                    (None, _) => Err(A::Error::missing_field("chordwise")),
                    (_, None) => Err(A::Error::missing_field("spanwise")),
                }
            }
        }
        deserializer.deserialize_any(Visitor)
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
    /// half wing (docs/method.md §2). The mirrored full wing has aspect ratio 2·AR.
    pub aspect_ratio: f64,
    /// Taper ratio λ = c_tip/c_root (1: rectangular); the chord varies linearly along the
    /// span (docs/method.md §2.1).
    pub taper_ratio: f64,
    /// Sweep Λ of the quarter-chord line in degrees, aft positive (0: unswept); the
    /// leading and trailing edges and the elastic axis follow from it and the local chord.
    pub sweep_deg: f64,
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
    /// (docs/method.md §2: 0.25; the paper: 1).
    pub wake_first_row: f64,
    /// How the wake values are spread along a strip: `"linear"` between nodes δ apart
    /// (default), or `"constant"` rows with a short first row (docs/method.md §2; with
    /// `wake_first_row = 1` the paper's wake). The constant wake's unsteady lift depends
    /// on the first-row length even as δ → 0 once the trailing-edge panels are smaller
    /// than δ; the linear one converges (docs/method.md §2, the linear wake).
    pub wake_model: WakeModel,
    /// Aerodynamic modes n_a kept in the reduced-order model (paper: 20); a complex pair
    /// split by the cut is kept whole, so one more may be kept.
    pub aero_modes: usize,
    /// What the unsteady pressure is linearised about (docs/method.md §3.6).
    pub pressure_linearisation: Linearisation,
    /// Structural modes n_q (paper: 4).
    pub struct_modes: usize,
    /// Finite elements of the beam.
    pub beam_elements: usize,
    /// Modal critical-damping ratio γ of every structural mode (Eq. 2).
    pub structural_damping: f64,
    /// The beam's section properties at the tip over those at the root (1: uniform);
    /// linear in between (docs/method.md §2.2).
    pub beam_taper: BeamTaper,
    /// The speeds U/(bω_θ) of the sweep.
    pub speeds: SpeedRange,
    /// The design dive speed V_D/(bω_θ) the flutter margin is measured against
    /// (U_F/V_D, and whether U_F ≥ 1.2 V_D: [`crate::report::Margin`]); 0 = none.
    pub design_dive_speed: f64,
    /// A trailing-edge control surface (none by default: `chord_fraction` 0).
    pub flap: Flap,
    /// A static output-feedback law commanding a free flap (all gains 0: none).
    pub feedback: Feedback,
    /// The flap's actuator: how its servo's reference follows the command.
    pub actuator: Actuator,
    /// The beam's properties at stations along the span ([`beam_table`]; none: linear
    /// from the root to `beam_taper`'s tip).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub beam_table: Vec<beam_table::BeamStation>,
    /// Concentrated masses on the beam ([`point_masses`]; none by default).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub point_masses: Vec<point_masses::PointMass>,
    /// Structural damping by mode ([`modal_damping`]; none: `structural_damping` for
    /// every mode).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub modal_damping: Vec<modal_damping::ModeDamping>,
}

/// A static output-feedback law for a free flap (docs/method.md §3.10): the flap command
/// β_c = g_w w + g_θ θ + g_ẇ ẇ + g_θ̇ θ̇ from the tip's deflection w (b, up) and twist θ
/// (rad, nose-up) and their rates (per 1/ω_θ), β_c in rad trailing edge down.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Feedback {
    /// g_w: rad of command per b of tip deflection.
    pub tip_deflection: f64,
    /// g_θ: rad of command per rad of tip twist.
    pub tip_twist: f64,
    /// g_ẇ: rad of command per b ω_θ of tip deflection rate.
    pub tip_deflection_rate: f64,
    /// g_θ̇: rad of command per rad ω_θ of tip twist rate.
    pub tip_twist_rate: f64,
}

impl Feedback {
    /// The gains on [w, θ] and on [ẇ, θ̇].
    pub fn gains(&self) -> ([f64; 2], [f64; 2]) {
        ([self.tip_deflection, self.tip_twist], [self.tip_deflection_rate, self.tip_twist_rate])
    }

    /// Whether any gain is nonzero.
    pub fn is_active(&self) -> bool {
        let (p, r) = self.gains();
        p.iter().chain(&r).any(|g| *g != 0.0)
    }
}

/// The dynamics of the flap's actuator (docs/method.md §3.10): how the reference β_a of
/// the servo that holds the flap (the hinge spring K_β, moment K_β(β_a − β)) follows the
/// command β_c.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ActuatorModel {
    /// β_a = β_c.
    Ideal,
    /// β̇_a = ω_a (β_c − β_a).
    FirstOrder,
    /// β̈_a + 2ζ_a ω_a β̇_a + ω_a² β_a = ω_a² β_c.
    SecondOrder,
}

/// The flap's actuator: its model, bandwidth ω_a/ω_θ and damping ratio ζ_a (second
/// order only).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Actuator {
    /// The dynamics.
    pub model: ActuatorModel,
    /// ω_a/ω_θ: the corner (first order) or natural (second order) frequency.
    pub bandwidth: f64,
    /// ζ_a, of the second order.
    pub damping: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Actuator { model: ActuatorModel::Ideal, bandwidth: 10.0, damping: 0.7 }
    }
}

impl Actuator {
    /// Its states: 0, 1 (β_a) or 2 (β_a, β̇_a).
    pub fn states(&self) -> usize {
        match self.model {
            ActuatorModel::Ideal => 0,
            ActuatorModel::FirstOrder => 1,
            ActuatorModel::SecondOrder => 2,
        }
    }

    /// The realisation ẋ_a = A_a x_a + b_a β_c, β_a = c_a x_a: (A_a by rows, b_a, c_a),
    /// each of [`Actuator::states`] entries.
    pub fn realisation(&self) -> (Vec<Vec<f64>>, Vec<f64>, Vec<f64>) {
        let (w, z) = (self.bandwidth, self.damping);
        match self.model {
            ActuatorModel::Ideal => (Vec::new(), Vec::new(), Vec::new()),
            ActuatorModel::FirstOrder => (vec![vec![-w]], vec![w], vec![1.0]),
            ActuatorModel::SecondOrder => {
                (vec![vec![0.0, 1.0], vec![-w * w, -2.0 * z * w]], vec![0.0, w * w], vec![1.0, 0.0])
            }
        }
    }

    /// The transfer function a(p) = β_a/β_c at the Laplace variable p (per ω_θ): 1,
    /// ω_a/(p + ω_a) or ω_a²/(p² + 2ζ_a ω_a p + ω_a²); a(0) = 1.
    pub fn response(&self, p: faer::c64) -> faer::c64 {
        let (w, z) = (self.bandwidth, self.damping);
        let one = faer::c64::new(1.0, 0.0);
        match self.model {
            ActuatorModel::Ideal => one,
            ActuatorModel::FirstOrder => one * w / (p + w),
            ActuatorModel::SecondOrder => one * (w * w) / (p * p + p * (2.0 * z * w) + w * w),
        }
    }
}

/// The fewest structural modes kept with a free flap ([`Config::structural_modes`]): on
/// the default wing with the default flap U_F is 2.4 % high with 4 modes, 0.4 % with 5,
/// 0.07 % with 6 and 0.02 % with 8 against 16 (docs/method.md §2.3).
pub const FLAP_STRUCT_MODES: usize = 8;

/// How the flap is held on its hinge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FlapHinge {
    /// Free on a hinge spring: a structural degree of freedom β with the uncoupled
    /// frequency `frequency_ratio`·ω_θ (docs/method.md §2.3).
    Spring,
    /// Locked to the wing: the flap is part of the wing and the results are the plain
    /// wing's, bit for bit (the mesh too).
    Locked,
}

/// A trailing-edge flap (docs/method.md §2.3), in Theodorsen's notation (NACA Rep. 496):
/// the hinge at c = 1 − 2 c_f semichords aft of mid-chord; x_β = S_β/(m b) and
/// r_β² = I_β/(m b²) per unit span of the flap, about the hinge, with m the whole
/// section's mass per length; β positive trailing edge down.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Flap {
    /// Flap chord over the local chord, c_f (0: no flap).
    pub chord_fraction: f64,
    /// Inboard end, as a fraction η of the exposed semispan from the root.
    pub span_start: f64,
    /// Outboard end, as a fraction η of the exposed semispan (1: the tip).
    pub span_end: f64,
    /// Free on its hinge spring or locked.
    pub hinge: FlapHinge,
    /// Uncoupled flap frequency ω_β/ω_θ: the flap on its spring, the wing held.
    pub frequency_ratio: f64,
    /// x_β: the flap's static unbalance about the hinge over m b (c.g. aft > 0).
    pub unbalance: f64,
    /// r_β: the flap's radius of gyration about the hinge, in b (r_β² = I_β/(m b²)).
    pub gyration: f64,
}

impl Default for Flap {
    fn default() -> Self {
        Flap {
            chord_fraction: 0.0,
            span_start: 0.5,
            span_end: 1.0,
            hinge: FlapHinge::Spring,
            frequency_ratio: 1.5,
            unbalance: 0.0125,
            gyration: 0.0346,
        }
    }
}

impl Flap {
    /// Whether the flap moves: it exists (c_f > 0) and is not locked. A locked or absent
    /// flap leaves the mesh, the structure and every result the plain wing's.
    pub fn is_free(&self) -> bool {
        self.chord_fraction > 0.0 && self.hinge != FlapHinge::Locked
    }

    /// The hinge's chordwise station x/c = 1 − c_f where the flap is free (a mesh line
    /// there); `None` where the flap is absent or locked.
    pub fn hinge_station(&self) -> Option<f64> {
        self.is_free().then_some(1.0 - self.chord_fraction)
    }

    /// The hinge in semichords aft of mid-chord, Theodorsen's c = 1 − 2 c_f.
    pub fn hinge_position(&self) -> f64 {
        1.0 - 2.0 * self.chord_fraction
    }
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

/// Tip-to-root ratios of the beam's section properties; each property varies linearly
/// along the beam between the root's (Table 1, for which σ and ω_θ are the uncoupled
/// frequencies of the uniform beam of the root's properties) and the tip's. The static
/// unbalance follows the mass (the c.g. stays x_α b from the elastic axis).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BeamTaper {
    /// EI_tip/EI_root.
    pub ei: f64,
    /// GJ_tip/GJ_root.
    pub gj: f64,
    /// m_tip/m_root (and S_α,tip/S_α,root).
    pub mass: f64,
    /// I_α,tip/I_α,root.
    pub inertia: f64,
}

impl Default for BeamTaper {
    fn default() -> Self {
        BeamTaper { ei: 1.0, gj: 1.0, mass: 1.0, inertia: 1.0 }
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

    /// Parses `MIN:MAX:N`; a part that is not a number is an error of its field
    /// (`speeds.count`).
    pub fn parse(text: &str) -> Result<Self> {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 {
            return Err(Error::invalid("speeds", crate::error::quoted(text), "MIN:MAX:N, e.g. 0.5:5:60"));
        }
        let mut cfg = Config::default();
        for (key, part) in ["speeds.min", "speeds.max", "speeds.count"].into_iter().zip(parts) {
            schema::set(&mut cfg, key, part)?;
        }
        Ok(cfg.speeds)
    }
}

/// The flow the unsteady pressure C_p = −(2/U²)(U O μ + μ̇) is linearised about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Linearisation {
    /// O = (V_s/U)·∇_s with the local steady surface velocity V_s (docs/method.md §3.6).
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
            taper_ratio: 1.0,
            sweep_deg: 0.0,
            body_diameter_ratio: 0.0,
            fuselage: Fuselage::default(),
            thickness_ratio: 0.12,
            mesh: MeshSpec::Preset(MeshPreset::Auto),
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
            beam_taper: BeamTaper::default(),
            speeds: SpeedRange { min: 0.1, max: 5.0, count: 50 },
            design_dive_speed: 0.0,
            flap: Flap::default(),
            feedback: Feedback::default(),
            actuator: Actuator::default(),
            beam_table: Vec::new(),
            point_masses: Vec::new(),
            modal_damping: Vec::new(),
        }
    }
}

impl Config {
    /// Parses a JSON configuration; absent fields take their defaults. Strict: the text
    /// must be an object whose keys are the parameter table's, each of the right type
    /// (the first error of [`Config::from_json_all`]). A leading byte order mark is
    /// skipped.
    pub fn from_json(text: &str) -> Result<Self> {
        Self::from_json_all(text).map_err(|mut errors| errors.swap_remove(0))
    }

    /// [`Config::from_json`] with every error of the text: each unknown key and each
    /// value of the wrong type, named by its dotted key (`mesh.chordwise`); a syntax
    /// error alone. Never empty on failure.
    pub fn from_json_all(text: &str) -> std::result::Result<Self, Vec<Error>> {
        json::parse(text)
    }

    /// The configuration as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a Config always serialises")
    }

    /// Chordwise panels per surface and spanwise strips: a fixed preset's, the auto
    /// mesh's for this wing ([`auto_panels`]), or the custom counts.
    pub fn panels(&self) -> (usize, usize) {
        match self.mesh {
            MeshSpec::Preset(MeshPreset::Auto) => auto_panels(self.thickness_ratio, self.aspect_ratio),
            MeshSpec::Preset(p) => p.panels().expect("a fixed preset has counts"),
            MeshSpec::Custom { chordwise, spanwise } => (chordwise, spanwise),
        }
    }

    /// The structural modes the model keeps: `struct_modes`, and with a free flap at
    /// least [`FLAP_STRUCT_MODES`] (or the degrees of freedom, if fewer; docs/method.md
    /// §2.3: the hinge's concentrated load
    /// needs the beam's higher modes).
    pub fn structural_modes(&self) -> usize {
        if self.flap.is_free() {
            // No more than the beam's and the flap's degrees of freedom.
            self.struct_modes.max(FLAP_STRUCT_MODES.min(3 * self.beam_elements + 1))
        } else {
            self.struct_modes
        }
    }

    /// Every field outside its range or breaking a rule of the parameter table
    /// ([`schema::PARAMS`]), in the table's order: ranges first, then the rules that tie
    /// fields together. Fields the configuration does not use (the fuselage's for the
    /// wing alone) are checked too, against their ranges' fixed ends
    /// ([`schema::Param::unused_error`]), not their rules. The mesh's size is checked by
    /// [`Config::validate_all`].
    pub fn field_errors(&self) -> Vec<Error> {
        let active = || schema::PARAMS.iter().filter(|p| p.is_active(self));
        let mut errors: Vec<Error> = schema::PARAMS
            .iter()
            .filter_map(|p| if p.is_active(self) { p.range_error(self) } else { p.unused_error(self) })
            .collect();
        let bad: Vec<&str> = errors.iter().filter_map(|e| e.parameter()).collect();
        // A rule is only checked where the field's own range passed.
        let rules: Vec<Error> = active().filter(|p| !bad.contains(&p.key)).filter_map(|p| p.rule_error(self)).collect();
        errors.extend(rules);
        errors.extend(tables::TABLES.iter().flat_map(|t| t.check(self)));
        errors
    }
}
