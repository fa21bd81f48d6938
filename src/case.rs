//! The case: one analysis's input, checked and resolved once.
//!
//! A [`Case`] is made from what a face collects from its user ([`Sources`]: a
//! configuration — the defaults or a file's —, field assignments as text, the sweep's
//! speeds, a structure in SI units in its air) by [`Case::from_sources`], or from a
//! configuration alone by [`Case::new`]. Either returns every error at once, each
//! naming the user's field. A `Case` is valid by construction — every field in its
//! range and rule ([`crate::config::schema`]), a beam whose properties are finite and
//! positive, and a run within the limits of [`crate::resources`] — and it holds what the
//! stages resolve from the configuration: the panel counts, the wing and its fuselage
//! ([`WingSpec`]), the beam, and the SI reference of a dimensional structure. The stages
//! take it and never check again.
//!
//! Contract:
//! * precondition: none; any configuration may be given;
//! * postcondition of `Ok`: [`Config::validate_all`] of [`Case::config`] is empty, the
//!   wake's rules for the aerodynamic modes hold ([`crate::config::schema::modes_errors`])
//!   unless the case is for a steady analysis alone ([`Purpose::Steady`]), and the
//!   resolved parts are those of that configuration;
//! * `Err` is never empty, in the parameter table's order.
//!
//! ```
//! use bemrom::{Case, Config};
//! let case = Case::new(Config { aspect_ratio: 4.0, ..Config::default() }).unwrap();
//! assert_eq!(case.panels(), case.config().panels());
//! assert_eq!(case.describe(), "NACA 0012 wing");
//! let errors = Case::new(Config { sigma: -1.0, r_alpha: 9.0, ..Config::default() }).unwrap_err();
//! assert_eq!(errors.iter().map(|e| e.parameter()).collect::<Vec<_>>(), [Some("sigma"), Some("r_alpha")]);
//! ```

use crate::config::schema;
use crate::config::{Config, MeshSpec, SpeedRange};
use crate::error::{rounded, short, Error, Result};
use crate::geometry::fuselage::FuselageSpec;
use crate::geometry::wing::WingSpec;
use crate::geometry::{Component, CHORD};
use crate::resources::Scope;
use crate::structure::air::SiReference;
use crate::structure::atmosphere::Atmosphere;
use crate::structure::beam::Beam;
use crate::structure::dimensional::Dimensional;

/// What a case is for: which rules and which stages' resource limits it is checked
/// against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Purpose {
    /// The whole flutter analysis (the default).
    #[default]
    Flutter,
    /// The aerodynamic model alone (its modes and responses): held to the estimate of the
    /// stages up to the ROM, so that a model of more aerodynamic modes than a sweep could
    /// take still builds.
    Aero,
    /// The steady lift alone: any wake (the wake's rules are those of the modes).
    Steady,
}

/// A structure in SI units in its air, as a face read it: the case replaces the
/// configuration's Table 1 parameters, beam taper and aspect ratio with its own
/// ([`Dimensional::convert`]) and keeps the reference that turns results into SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct SiStructure {
    /// The structure, its density the air's.
    pub structure: Dimensional,
    /// The standard atmosphere, when the air is an altitude's.
    pub atmosphere: Option<Atmosphere>,
    /// The design dive speed V_D as an equivalent airspeed in m/s (sets
    /// `design_dive_speed`).
    pub dive_speed_eas: Option<f64>,
}

/// Everything a face collects to make a [`Case`], applied in this order: the
/// configuration, the field assignments, the speeds, the SI structure.
#[derive(Debug, Clone, Default)]
pub struct Sources {
    /// The configuration to start from: the defaults, or a file's.
    pub config: Config,
    /// Fields as text, `(key, value)` ([`schema::set`]): the CLI's field flags.
    pub fields: Vec<(String, String)>,
    /// Fields as `KEY=VALUE` text ([`schema::set_pair`]): the CLI's `--set`.
    pub pairs: Vec<String>,
    /// The sweep's speeds as `MIN:MAX:N` ([`SpeedRange::parse`]).
    pub speeds: Option<String>,
    /// A structure in SI units and its air.
    pub structure: Option<SiStructure>,
    /// What the case is for.
    pub purpose: Purpose,
}

/// One analysis's input, valid by construction (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    config: Config,
    purpose: Purpose,
    wing: WingSpec,
    beam: Beam,
    si: Option<SiReference>,
}

impl Case {
    /// The case of a configuration for a flutter analysis, or every error of it.
    pub fn new(config: Config) -> std::result::Result<Case, Vec<Error>> {
        Self::checked(config, Purpose::Flutter, None)
    }

    /// [`Case::new`] with only the first error: for callers that report one.
    pub fn of(config: &Config) -> Result<Case> {
        Self::of_purpose(config, Purpose::Flutter)
    }

    /// [`Case::for_purpose`] with only the first error.
    pub fn of_purpose(config: &Config, purpose: Purpose) -> Result<Case> {
        Self::for_purpose(config.clone(), purpose).map_err(Error::first)
    }

    /// The case of a configuration for `purpose`, or every error of it.
    pub fn for_purpose(config: Config, purpose: Purpose) -> std::result::Result<Case, Vec<Error>> {
        Self::checked(config, purpose, None)
    }

    /// The case of a configuration checked as [`Case::for_purpose`] does but for the
    /// limits of [`crate::resources`]: for measuring what the resource model is asked
    /// about (examples/resources.rs). A run of it may take any memory and time.
    pub fn ignoring_limits(config: Config, purpose: Purpose) -> std::result::Result<Case, Vec<Error>> {
        match rule_errors(&config, purpose) {
            (errors, Some(beam)) if errors.is_empty() => Ok(Self::resolved(config, purpose, beam, None)),
            (mut errors, _) => {
                errors.truncate(1);
                Err(errors)
            }
        }
    }

    /// The case of a face's sources (applied in the order of [`Sources`]'s fields), or
    /// every error at once: each assignment that does not parse, then (when they all do)
    /// the SI structure's own fields, then every field of the resulting configuration
    /// out of its range or rule.
    pub fn from_sources(sources: &Sources) -> std::result::Result<Case, Vec<Error>> {
        let mut cfg = sources.config.clone();
        let mut errors = Vec::new();
        for (key, text) in &sources.fields {
            errors.extend(schema::set(&mut cfg, key, text).err());
        }
        for pair in &sources.pairs {
            errors.extend(schema::set_pair(&mut cfg, pair).err());
        }
        if let Some(text) = &sources.speeds {
            match SpeedRange::parse(text) {
                Ok(speeds) => cfg.speeds = speeds,
                Err(e) => errors.push(e),
            }
        }
        if !errors.is_empty() {
            return Err(errors);
        }
        let si = match &sources.structure {
            Some(s) => {
                let (with, reference) = in_si(&cfg, s).map_err(|e| vec![e])?;
                cfg = with;
                Some(reference)
            }
            None => None,
        };
        Self::checked(cfg, sources.purpose, si)
    }

    /// The case of a configuration and the reference of the SI structure it came from
    /// (the page's SI form, which converted it): every error of the configuration.
    pub fn with_reference(config: Config, reference: SiReference) -> std::result::Result<Case, Vec<Error>> {
        reference.validate().map_err(|e| vec![e])?;
        Self::checked(config, Purpose::Flutter, Some(reference))
    }

    /// The one check ([`Config::validate_all`] and, but for a steady case, the wake's
    /// rules of the modes), then the resolution.
    fn checked(config: Config, purpose: Purpose, si: Option<SiReference>) -> std::result::Result<Case, Vec<Error>> {
        let (mut errors, beam) = rule_errors(&config, purpose);
        if errors.is_empty() {
            let scope = if purpose == Purpose::Aero { Scope::Aero } else { Scope::Flutter };
            errors.extend(crate::resources::check(&config, scope).err());
        }
        match beam {
            Some(beam) if errors.is_empty() => Ok(Self::resolved(config, purpose, beam, si)),
            _ => Err(errors),
        }
    }

    fn resolved(config: Config, purpose: Purpose, beam: Beam, si: Option<SiReference>) -> Case {
        let wing = WingSpec::resolve(&config);
        Case { config, purpose, wing, beam, si }
    }

    /// The configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// What the case was checked for.
    pub fn purpose(&self) -> Purpose {
        self.purpose
    }

    /// Chordwise panels per surface and spanwise strips ([`Config::panels`]).
    pub fn panels(&self) -> (usize, usize) {
        (self.wing.chordwise, self.wing.spanwise)
    }

    /// The wing, its planform, wake and fuselage.
    pub fn wing(&self) -> &WingSpec {
        &self.wing
    }

    /// The beam (before its modes).
    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// The SI reference of a case made from a structure in SI units.
    pub fn si(&self) -> Option<&SiReference> {
        self.si.as_ref()
    }

    /// The case of `config` with this case's purpose and SI reference: what a model's
    /// update takes (the page's worker, a study's points).
    pub fn with_config(&self, config: Config) -> std::result::Result<Case, Vec<Error>> {
        Self::checked(config, self.purpose, self.si)
    }

    /// The two cases of the error estimate ([`crate::mesh_error`]): this one with the
    /// chordwise panels, and with the spanwise strips, refined by
    /// [`crate::mesh_error::REFINEMENT`]. Each must fit the limits, and the three
    /// together ([`crate::resources::check_together`]): an error names the mesh.
    pub fn refined(&self) -> Result<[Case; 2]> {
        let [c, s] = crate::mesh_error::refined_counts(self.panels());
        let with = |(chordwise, spanwise)| {
            let cfg = Config { mesh: MeshSpec::Custom { chordwise, spanwise }, ..self.config.clone() };
            self.with_config(cfg).map_err(|mut e| {
                let e = e.swap_remove(0);
                Error::invalid(
                    "mesh",
                    format!("{chordwise} × {spanwise} (a refined mesh of the error estimate)"),
                    format!("a mesh whose 1.5× refinements fit ({e}); use fewer panels or no error estimate"),
                )
            })
        };
        let fine = [with(c)?, with(s)?];
        crate::resources::check_together(&self.config, &[fine[0].config.clone(), fine[1].config.clone()])?;
        Ok(fine)
    }

    /// ", λ 0.5, Λ 30°" for a tapered or swept planform, "" for the rectangular wing.
    pub fn planform_text(&self) -> String {
        planform_text(&self.config, "λ", "Λ")
    }

    /// "NACA 0012 wing", or "NACA 0012 wing on a D/c 0.4 body", with the planform's
    /// taper and sweep when it has them ("NACA 0012 wing, λ 0.5, Λ 30°").
    pub fn describe(&self) -> String {
        let cfg = &self.config;
        let wing = format!("NACA 00{:02.0} wing{}", 100.0 * cfg.thickness_ratio, self.planform_text());
        if cfg.body_diameter_ratio > 0.0 {
            format!("{wing} on a D/c {} body", rounded(cfg.body_diameter_ratio, 6))
        } else {
            wing
        }
    }

    /// The mesh view's caption: "wing alone: AR 2" or "wing-body: AR 2, λ 0.5, D/c 0.4".
    pub fn mesh_caption(&self) -> String {
        let cfg = &self.config;
        if cfg.body_diameter_ratio > 0.0 {
            let (ar, dc) = (rounded(cfg.aspect_ratio, 6), rounded(cfg.body_diameter_ratio, 6));
            format!("wing-body: AR {ar}{}, D/c {dc}", self.planform_text())
        } else {
            format!("wing alone: AR {}{}", rounded(cfg.aspect_ratio, 6), self.planform_text())
        }
    }

    /// The page's mesh-view caption of this case's mesh, whose panels' components are
    /// `components`: "Panel mesh: 672 surface panels (wing 640, tip cap 32), 32 chordwise
    /// × 10 spanwise a wing surface; wing alone on the reflection plane y = 0, exposed
    /// semispan 4.00 b (AR 2); the half model, mirrored in y = 0.", with a fuselage's
    /// diameter and the planform in words (", taper λ 0.5, quarter-chord sweep Λ 30°").
    pub fn mesh_view_caption(&self, components: &[Component]) -> String {
        let cfg = &self.config;
        let kinds = [(Component::Wing, "wing"), (Component::TipCap, "tip cap"), (Component::Body, "body")];
        let counts: Vec<String> = kinds
            .iter()
            .map(|(kind, name)| (name, components.iter().filter(|c| *c == kind).count()))
            .filter(|(_, n)| *n > 0)
            .map(|(name, n)| format!("{name} {n}"))
            .collect();
        let (nc, ns) = self.panels();
        let on = if cfg.body_diameter_ratio > 0.0 {
            format!("wing on a fuselage of diameter {} c", cfg.body_diameter_ratio)
        } else {
            "wing alone on the reflection plane y = 0".to_string()
        };
        format!(
            "Panel mesh: {} surface panels ({}), {nc} chordwise × {ns} spanwise a wing surface; {on}, exposed \
             semispan {:.2} b (AR {}){}; the half model, mirrored in y = 0.",
            components.len(),
            counts.join(", "),
            2.0 * cfg.aspect_ratio,
            cfg.aspect_ratio,
            planform_text(cfg, "taper λ", "quarter-chord sweep Λ"),
        )
    }
}

/// ", λ 0.5, Λ 30°" for a tapered or swept planform of `cfg` (the taper and the sweep
/// named `taper` and `sweep`), "" for the rectangular wing.
fn planform_text(cfg: &Config, taper: &str, sweep: &str) -> String {
    let mut s = String::new();
    if cfg.taper_ratio != 1.0 {
        s.push_str(&format!(", {taper} {}", rounded(cfg.taper_ratio, 6)));
    }
    if cfg.sweep_deg != 0.0 {
        s.push_str(&format!(", {sweep} {}°", rounded(cfg.sweep_deg, 6)));
    }
    s
}

/// `cfg` with the SI structure's parameters, and its reference (the conversion is done
/// here once: [`Dimensional::convert`], then V_D from its equivalent airspeed).
fn in_si(cfg: &Config, s: &SiStructure) -> Result<(Config, SiReference)> {
    let (mut with, scales) = s.structure.convert(cfg)?;
    let reference = SiReference::new(&scales, s.structure.density, s.atmosphere);
    if let Some(eas) = s.dive_speed_eas {
        if !(eas.is_finite() && eas > 0.0) {
            return Err(Error::invalid("dive_speed_eas", short(eas), "a finite speed > 0 in m/s"));
        }
        with.design_dive_speed = reference.from_eas(eas);
    }
    Ok((with, reference))
}

/// The fields' ranges and rules and the beam ([`Config::validate_all`] without the
/// limits), then the modes' wake rules unless the case is steady; with the beam once
/// the fields are valid (it is built once, for its check and for the case).
fn rule_errors(cfg: &Config, purpose: Purpose) -> (Vec<Error>, Option<Beam>) {
    crate::audit::validation();
    let mut errors = cfg.field_errors();
    if !errors.is_empty() {
        return (errors, None);
    }
    let beam = Beam::of_config(cfg, CHORD);
    errors.extend(beam_error(cfg, &beam));
    if errors.is_empty() && purpose != Purpose::Steady {
        errors.extend(schema::modes_errors(cfg));
    }
    (errors, Some(beam))
}

impl Config {
    /// Every error of the configuration at once: each field outside its range or
    /// breaking its rule, then (when the fields are valid) a beam property that is not a
    /// positive finite number, then a run whose estimated memory or time exceeds the
    /// limits of [`crate::resources`]. Empty when the configuration is valid. The wake's
    /// rules of the aerodynamic modes are checked by a [`Case`] that needs them.
    pub fn validate_all(&self) -> Vec<Error> {
        let (mut errors, _) = rule_errors(self, Purpose::Steady);
        if errors.is_empty() {
            errors.extend(crate::resources::check(self, Scope::Flutter).err());
        }
        errors
    }

    /// The first error of [`Config::validate_all`].
    pub fn validate(&self) -> Result<()> {
        match self.validate_all().into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Body panels: upper and lower wing surfaces, the tip cap and, with a body, the
    /// fuselage panels.
    pub fn body_panels(&self) -> usize {
        let (nc, ns) = self.panels();
        let fuselage = if self.body_diameter_ratio > 0.0 { FuselageSpec::from_config(self).panel_count() } else { 0 };
        2 * nc * ns + nc + fuselage
    }

    /// Wake panels: one strip per spanwise wing strip, `wake_rows` rows.
    pub fn wake_panels(&self) -> usize {
        self.panels().1 * self.wake_rows
    }
}

/// The beam of a configuration whose fields all lie in their ranges can still have a
/// property that is not a positive finite number: an extreme value's square underflows
/// (EI = m(σL²/β₁²)² is 0 for σ = 1e-308; m I_α − S_α² is 0 for μ̃ = 1e-308). The
/// beam's check names its own quantities (`beam.ei`); this names the configuration
/// field behind each.
fn beam_error(cfg: &Config, beam: &Beam) -> Option<Error> {
    let e = beam.validate().err()?;
    let Error::InvalidParameter { name, .. } = &e else { return Some(e) };
    let (field, v, what) = match *name {
        "beam.mass" => ("mass_ratio", cfg.mass_ratio, "the mass per length m = μ̃π"),
        "beam.inertia" => ("r_alpha", cfg.r_alpha, "the inertia about the elastic axis I_α = m r_α²"),
        "beam.gj" => ("r_alpha", cfg.r_alpha, "the torsional stiffness GJ = I_α (2L/π)²"),
        "beam.ei" => ("sigma", cfg.sigma, "the bending stiffness EI = m (σ L²/β₁²)²"),
        "beam.unbalance" => ("mass_ratio", cfg.mass_ratio, "the inertia about the c.g. m I_α − S_α², S_α = m x_α,"),
        "beam.length" => ("aspect_ratio", cfg.aspect_ratio, "the beam's length L = AR·c"),
        _ => return Some(e),
    };
    Some(Error::invalid(
        field,
        short(v),
        format!("a less extreme value: {what} is not a positive finite number in floating point here"),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_apply_in_order_and_report_every_error() {
        let sources = Sources {
            fields: vec![("aspect_ratio".into(), "3".into()), ("sigma".into(), "x".into())],
            pairs: vec!["aspect_ratio=4".into(), "nonsense".into()],
            speeds: Some("1:2".into()),
            ..Sources::default()
        };
        let errors = Case::from_sources(&sources).unwrap_err();
        let names: Vec<_> = errors.iter().map(|e| e.parameter()).collect();
        assert_eq!(names, [Some("sigma"), Some("set"), Some("speeds")]);
        let ok = Sources {
            fields: vec![("aspect_ratio".into(), "3".into())],
            pairs: vec!["aspect_ratio=4".into()],
            ..Sources::default()
        };
        assert_eq!(Case::from_sources(&ok).unwrap().config().aspect_ratio, 4.0);
    }

    #[test]
    fn the_wake_rules_of_the_modes_hold_but_for_a_steady_case() {
        let cfg = Config { wake_rows: 1, aero_modes: 1, ..Config::default() };
        assert!(cfg.validate_all().is_empty());
        assert_eq!(Case::new(cfg.clone()).unwrap_err()[0].parameter(), Some("wake_rows"));
        assert!(Case::for_purpose(cfg, Purpose::Steady).is_ok());
    }

    #[test]
    fn the_resolved_parts_are_the_configurations() {
        let cfg = Config { body_diameter_ratio: 0.4, taper_ratio: 0.5, ..Config::default() };
        let case = Case::new(cfg.clone()).unwrap();
        assert_eq!(case.panels(), cfg.panels());
        assert_eq!(case.beam(), &Beam::of_config(&cfg, CHORD));
        assert_eq!(case.wing().root_y(), 0.4);
        assert_eq!(case.describe(), "NACA 0012 wing, λ 0.5 on a D/c 0.4 body");
        assert_eq!(case.mesh_caption(), "wing-body: AR 2, λ 0.5, D/c 0.4");
        let caption = case.mesh_view_caption(&case.wing().mesh().components);
        assert!(caption.starts_with("Panel mesh: ") && caption.contains("(wing "), "{caption}");
        assert!(caption.contains("wing on a fuselage of diameter 0.4 c, exposed semispan 4.00 b (AR 2), taper λ 0.5;"));
    }
}
