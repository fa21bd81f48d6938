//! One report of a flutter analysis: the serialisable result that the CLI's JSON and
//! CSV and the JS API's `analyze` all give, so that every front end shows the same
//! fields, numbered the same way (branches and crossings by in-vacuo mode, 1 = the
//! lowest) in the same units (dimensionless as in Table 1; timings in milliseconds).
//!
//! ```
//! use bemrom::{analysis, Case, Config, MeshSpec, Report};
//! let cfg = Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 4 }, ..Config::default() };
//! let case = Case::new(cfg).unwrap();
//! let result = analysis::flutter(&case, false, &mut |_| {}).unwrap();
//! let report = Report::new(result, &case, Vec::new());
//! let flutter = report.flutter.as_ref().unwrap();
//! // Numbered by in-vacuo mode from 1, and the JSON carries the same numbers.
//! assert!(flutter.branch >= 1 && flutter.branch <= report.frequencies.len());
//! let back: Report = serde_json::from_str(&report.to_json()).unwrap();
//! assert_eq!(back, report);
//! assert_eq!(report.mesh.chordwise, 8);
//! ```

use serde::{Deserialize, Serialize};

use crate::aeroelastic::flutter::{Branch, FlutterPoint};
use crate::analysis::FlutterResult;
use crate::config::Config;
use crate::structure::air::{SiReference, SiSpeed};

/// The mesh an analysis ran on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeshSummary {
    /// Body panels (surface unknowns): wing, tip cap and fuselage.
    pub body: usize,
    /// Wake panels.
    pub wake: usize,
    /// Chordwise panels a wing surface.
    pub chordwise: usize,
    /// Spanwise strips.
    pub spanwise: usize,
}

/// One stage's wall time.
pub type Timing = (String, f64);

/// A mode's modal effective mass over the wing's, in plunge and in pitch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MassShare {
    /// (rᵀMφ)²/(rᵀMr) for the rigid translation.
    pub plunge: f64,
    /// The same for the rigid twist about the elastic axis.
    pub pitch: f64,
}

/// Everything a flutter analysis reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// The flutter point of the sweep: in the swept range, or `None` (no crossing, or a
    /// branch already unstable at the first speed, which a warning reports).
    pub flutter: Option<FlutterPoint>,
    /// Divergence speed U_D/(bω_θ), if the static stiffness vanishes in the sweep's range.
    pub divergence: Option<f64>,
    /// In-vacuo frequencies ω_i/ω_θ of the structural modes.
    pub frequencies: Vec<f64>,
    /// Each mode's share of the wing's mass in plunge and of its pitch inertia
    /// ([`crate::structure::beam::StructuralModes::mass_shares`]): which mode a store
    /// has changed.
    #[serde(default)]
    pub mass_shares: Vec<MassShare>,
    /// The structural branches (U-g and U-ω data).
    pub branches: Vec<Branch>,
    /// Every upward crossing of the imaginary axis, by speed.
    pub crossings: Vec<FlutterPoint>,
    /// Every root at every speed (re, im), when asked for (CLI `--all-roots`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roots: Option<Vec<Vec<[f64; 2]>>>,
    /// The mesh.
    pub mesh: MeshSummary,
    /// Aerodynamic states n_a of the ROM.
    pub aero_states: usize,
    /// `[stage, milliseconds]` in the order the stages ran.
    pub timings: Vec<Timing>,
    /// What the user should know about the result: a mesh coarser than the auto mesh,
    /// fewer aerodynamic modes kept than asked for, branches already unstable at the
    /// first speed.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// The flutter margin against the design dive speed, when one is given
    /// (`design_dive_speed` > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margin: Option<Margin>,
    /// The results in SI units, when the analysis has a dimensional reference (a
    /// structure in SI units and its air: [`Report::with_si`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<SiResults>,
    /// A free flap's steady derivatives and which branch is its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap: Option<crate::aeroelastic::control::FlapSummary>,
    /// With a free flap: the 2-D typical section in plunge, pitch and flap with
    /// Theodorsen's flap theory (docs/method.md §7), the 3-D wing's strip-limit reference.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub section: Option<SectionSummary>,
    /// With a feedback law: the open loop's flutter point and divergence speed (the rest
    /// of the report is the closed loop's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub open_loop: Option<crate::model::OpenLoop>,
    /// The configuration analysed, completed with the defaults.
    pub config: Config,
}

/// The 2-D section's flutter point with a free flap ([`Report::section`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionSummary {
    /// Its flutter point (Theodorsen, p-k), if any up to the sweep's last speed.
    pub flutter: Option<FlutterPoint>,
    /// What its flutter branch is like: "bending", "torsion" or "flap".
    pub label: Option<String>,
    /// Its divergence speed.
    pub divergence: Option<f64>,
}

impl SectionSummary {
    /// The section of `case` where its flap is free (`None` otherwise, or where the
    /// section's analysis fails: the 3-D result stands without it).
    pub fn of(case: &crate::case::Case) -> Option<Self> {
        use crate::reference::typical_section::{analyze, SectionAero};
        if !case.config().flap.is_free() {
            return None;
        }
        let r = analyze(case, SectionAero::Theodorsen, &case.config().speeds.values()).ok()?;
        let label = r.flutter.as_ref().map(|f| r.label(f.branch).to_string());
        Some(SectionSummary { flutter: r.flutter, label, divergence: r.divergence })
    }
}

/// The factor on V_D up to which an analysis must show freedom from flutter and
/// divergence: 1.2 in 14 CFR 23.629(c) (the FAR 23 before amendment 23-64, and CS-23
/// before amendment 5) and CAR 4b.308(a). FAR/CS 25.629(b)(1) asks for 15 % in EAS
/// beyond the V_D/M_D envelope instead: [`Margin::ratio`] gives what it needs.
pub const MARGIN_FACTOR: f64 = 1.2;

/// The flutter margin: U_F against the design dive speed V_D.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Margin {
    /// V_D/(bω_θ).
    pub design_dive_speed: f64,
    /// 1.2 V_D/(bω_θ), the speed to clear.
    pub required: f64,
    /// U_F/V_D; `None` without a flutter point in the sweep.
    pub ratio: Option<f64>,
    /// U_D/V_D, when the static stiffness vanishes at some speed.
    pub divergence_ratio: Option<f64>,
    /// Whether the wing is free of flutter and divergence up to 1.2 V_D: `None` when
    /// the sweep cannot tell (it ends below 1.2 V_D without a crossing, or starts above
    /// it with a branch already unstable).
    pub clears: Option<bool>,
    /// The verdict in words.
    pub verdict: String,
}

impl Margin {
    /// The margin of a sweep's result (`flutter`, the branches `unstable_at_start`) and
    /// divergence speed for `config`, or `None` without a design dive speed.
    pub fn of(
        flutter: Option<&FlutterPoint>,
        unstable_at_start: bool,
        divergence: Option<f64>,
        config: &Config,
    ) -> Option<Margin> {
        let vd = config.design_dive_speed;
        if vd.is_nan() || vd <= 0.0 {
            return None;
        }
        let required = MARGIN_FACTOR * vd;
        let s = |v: f64| format!("{v:.4}");
        let diverges = divergence.filter(|u| *u < required);
        let (clears, verdict) = match (flutter, diverges) {
            (_, Some(ud)) => (Some(false), format!("divergence at U_D = {} < 1.2 V_D = {}", s(ud), s(required))),
            (Some(f), None) if f.speed >= required => {
                (Some(true), format!("U_F = {} = {:.3} V_D clears 1.2 V_D", s(f.speed), f.speed / vd))
            }
            (Some(f), None) => (
                Some(false),
                format!("U_F = {} = {:.3} V_D is below 1.2 V_D = {}", s(f.speed), f.speed / vd, s(required)),
            ),
            (None, None) if unstable_at_start && config.speeds.min <= required => (
                Some(false),
                format!("flutter below the first speed U = {} ≤ 1.2 V_D", crate::error::short(config.speeds.min)),
            ),
            (None, None) if unstable_at_start => (
                None,
                format!(
                    "flutter below the first speed U = {}, which is above 1.2 V_D = {}: lower speeds.min",
                    crate::error::short(config.speeds.min),
                    s(required)
                ),
            ),
            (None, None) if config.speeds.max >= required => {
                (Some(true), format!("no flutter up to U = {} ≥ 1.2 V_D", crate::error::short(config.speeds.max)))
            }
            (None, None) => (
                None,
                format!(
                    "no flutter up to U = {}, but 1.2 V_D = {} lies beyond: raise speeds.max",
                    crate::error::short(config.speeds.max),
                    s(required)
                ),
            ),
        };
        Some(Margin {
            design_dive_speed: vd,
            required,
            ratio: flutter.map(|f| f.speed / vd),
            divergence_ratio: divergence.map(|u| u / vd),
            clears,
            verdict,
        })
    }

    /// [`Margin::clears`] in words: "clears", "does not clear" or "cannot tell".
    pub fn outcome(&self) -> &'static str {
        match self.clears {
            Some(true) => "clears",
            Some(false) => "does not clear",
            None => "cannot tell",
        }
    }

    /// The outcome and the verdict, as the CLI's margin line ends and the page shows it:
    /// "clears (U_F = 3.0000 = 1.250 V_D clears 1.2 V_D)".
    pub fn summary(&self) -> String {
        format!("{} ({})", self.outcome(), self.verdict)
    }
}

/// The flutter point in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SiFlutter {
    /// U_F.
    pub speed: SiSpeed,
    /// f_F = ω_F/(2π), Hz.
    pub frequency_hz: f64,
}

/// A report's speeds and frequencies in SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SiResults {
    /// b, ω_θ, ρ and the atmosphere.
    pub reference: SiReference,
    /// bω_θ, m/s.
    pub speed_scale: f64,
    /// The flutter point.
    pub flutter: Option<SiFlutter>,
    /// U_D.
    pub divergence: Option<SiSpeed>,
    /// V_D and 1.2 V_D, with a design dive speed.
    pub design_dive_speed: Option<SiSpeed>,
    /// 1.2 V_D.
    pub required: Option<SiSpeed>,
    /// The in-vacuo frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
}

impl SiResults {
    /// The SI form of a report's results.
    pub fn of(report: &Report, reference: &SiReference) -> Self {
        let margin = report.margin.as_ref();
        SiResults {
            reference: *reference,
            speed_scale: reference.speed_scale(),
            flutter: report
                .flutter
                .map(|f| SiFlutter { speed: reference.speed(f.speed), frequency_hz: reference.hertz(f.frequency) }),
            divergence: report.divergence.map(|u| reference.speed(u)),
            design_dive_speed: margin.map(|m| reference.speed(m.design_dive_speed)),
            required: margin.map(|m| reference.speed(m.required)),
            frequencies_hz: report.frequencies.iter().map(|w| reference.hertz(*w)).collect(),
        }
    }
}

impl Report {
    /// The report of a flutter result for `case`, with stage timings in ms; with its
    /// results also in SI units when the case is of a structure in SI units.
    pub fn new(result: FlutterResult, case: &crate::case::Case, timings: Vec<Timing>) -> Self {
        let config = case.config();
        let (chordwise, spanwise) = case.panels();
        let warnings = warnings(&result.sweep, result.aero_states, config);
        let margin = Margin::of(
            result.sweep.flutter.as_ref(),
            !result.sweep.unstable_at_start.is_empty(),
            result.divergence,
            config,
        );
        let mut report = Report {
            flutter: result.sweep.flutter,
            divergence: result.divergence,
            frequencies: result.frequencies,
            mass_shares: result.mass_shares.iter().map(|&[plunge, pitch]| MassShare { plunge, pitch }).collect(),
            branches: result.sweep.branches,
            crossings: result.sweep.crossings,
            roots: result.sweep.roots,
            mesh: MeshSummary { body: result.panels.0, wake: result.panels.1, chordwise, spanwise },
            aero_states: result.aero_states,
            timings,
            warnings,
            margin,
            si: None,
            flap: result.flap,
            section: SectionSummary::of(case),
            open_loop: result.open_loop,
            config: config.clone(),
        };
        report.si = case.si().map(|reference| SiResults::of(&report, reference));
        report
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a Report always serialises")
    }

    /// The branches as CSV, one row a branch and speed: `branch,speed,damping,frequency`
    /// (branch = its in-vacuo mode; speed U/(bω_θ); damping Re λ/ω_θ; frequency Im λ/ω_θ).
    pub fn csv(&self) -> String {
        branches_csv(&self.branches)
    }
}

/// What the user should know about a result: a mesh coarser than the auto mesh, fewer
/// aerodynamic modes kept than asked for (only the well-conditioned ones are kept,
/// docs/method.md §3.3), branches already unstable at the first speed.
fn warnings(sweep: &crate::aeroelastic::flutter::Sweep, aero_states: usize, config: &Config) -> Vec<String> {
    let mut out: Vec<String> = crate::config::coarse_mesh_warning(config).into_iter().collect();
    if aero_states < config.aero_modes {
        out.push(format!(
            "aero_modes = {} asked, {aero_states} kept: the wake has no more well-conditioned modes \
             (the rest would add round-off, not accuracy); the result is that of {aero_states}",
            config.aero_modes
        ));
    }
    if !sweep.unstable_at_start.is_empty() {
        let list: Vec<String> = sweep.unstable_at_start.iter().map(|b| b.to_string()).collect();
        out.push(format!(
            "branch {} already unstable at the first speed U = {}: it crossed below the swept range \
             (not searched), so the flutter speed is below U = {}; lower speeds.min to find it",
            list.join(", "),
            crate::error::short(config.speeds.min),
            crate::error::short(config.speeds.min)
        ));
        let (_, rates) = config.feedback.gains();
        if config.flap.is_free() && rates.iter().any(|g| *g != 0.0) {
            // A rate law through the servo spring is a non-symmetric damping −f g_rᵀ: it
            // feeds some modes at rest, so without structural damping they start
            // unstable (docs/method.md §3.10).
            out.push(
                "a rate gain (feedback.tip_deflection_rate, feedback.tip_twist_rate) through the hinge spring \
                 is a non-symmetric damping that feeds some modes whatever its sign, and without structural \
                 damping they start unstable in still air: give structural_damping (0.05 steadies the \
                 default wing under g_θ̇ = 1)"
                    .to_string(),
            );
        }
    }
    out
}

/// The one CSV layout of U-g and U-ω data (also the typical section's).
pub fn branches_csv(branches: &[Branch]) -> String {
    let mut out = String::from("branch,speed,damping,frequency\n");
    for b in branches {
        for i in 0..b.speed.len() {
            out.push_str(&format!("{},{},{},{}\n", b.mode, b.speed[i], b.damping[i], b.frequency[i]));
        }
    }
    out
}

/// Stage durations from the times the stages started and the end time (any clock, in
/// ms): each stage lasts until the next one starts.
pub fn stage_durations(starts: &[(String, f64)], end: f64) -> Vec<Timing> {
    starts.iter().enumerate().map(|(i, (name, t))| (name.clone(), starts.get(i + 1).map_or(end, |m| m.1) - t)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(speed: f64) -> FlutterPoint {
        FlutterPoint {
            speed,
            frequency: 0.5,
            reduced_frequency: 0.5 / speed,
            branch: 2,
            speed_error: None,
            rom_speed: None,
            rom_frequency: None,
        }
    }

    #[test]
    fn the_margin_clears_1_2_v_d_or_says_why_not() {
        let cfg = |vd: f64, max: f64| Config {
            design_dive_speed: vd,
            speeds: crate::config::SpeedRange { min: 0.1, max, count: 50 },
            ..Config::default()
        };
        assert_eq!(Margin::of(Some(&point(3.0)), false, None, &cfg(0.0, 5.0)), None);
        // U_F = 3: V_D = 2.4 gives 1.25 V_D (clears), V_D = 2.6 gives 1.154 (does not).
        let m = Margin::of(Some(&point(3.0)), false, None, &cfg(2.4, 5.0)).unwrap();
        assert_eq!((m.ratio, m.clears), (Some(1.25), Some(true)));
        assert_eq!(m.summary(), "clears (U_F = 3.0000 = 1.250 V_D clears 1.2 V_D)");
        assert!((m.required - 2.88).abs() < 1e-15);
        let m = Margin::of(Some(&point(3.0)), false, None, &cfg(2.6, 5.0)).unwrap();
        assert_eq!(m.clears, Some(false));
        // Exactly 1.2 V_D clears (U_F ≥ 1.2 V_D).
        let m = Margin::of(Some(&point(1.2 * 2.5)), false, None, &cfg(2.5, 5.0)).unwrap();
        assert_eq!(m.clears, Some(true));
        // Divergence below 1.2 V_D fails whatever the flutter speed.
        let m = Margin::of(Some(&point(3.0)), false, Some(2.5), &cfg(2.4, 5.0)).unwrap();
        assert_eq!(m.clears, Some(false));
        assert!(m.verdict.contains("divergence"), "{}", m.verdict);
        assert!((m.divergence_ratio.unwrap() - 2.5 / 2.4).abs() < 1e-15);
        // No crossing: free up to speeds.max, which clears only if it reaches 1.2 V_D.
        assert_eq!(Margin::of(None, false, None, &cfg(4.0, 5.0)).unwrap().clears, Some(true));
        let m = Margin::of(None, false, None, &cfg(4.5, 5.0)).unwrap();
        assert_eq!((m.ratio, m.clears), (None, None));
        assert!(m.verdict.contains("raise speeds.max"), "{}", m.verdict);
        // Unstable at the first speed: flutter below U_min, under 1.2 V_D unless U_min is above it.
        assert_eq!(Margin::of(None, true, None, &cfg(2.0, 5.0)).unwrap().clears, Some(false));
        assert_eq!(Margin::of(None, true, None, &cfg(0.05, 5.0)).unwrap().clears, None);
    }

    #[test]
    fn durations_run_to_the_next_start() {
        let starts = vec![("mesh".to_string(), 10.0), ("sweep".to_string(), 12.5)];
        assert_eq!(stage_durations(&starts, 20.0), vec![("mesh".to_string(), 2.5), ("sweep".to_string(), 7.5)]);
    }

    #[test]
    fn csv_has_a_row_per_branch_and_speed() {
        let b = |mode| Branch {
            mode,
            speed: vec![1.0, 2.0],
            damping: vec![-0.1, 0.2],
            frequency: vec![0.4, 0.5],
            converged: Vec::new(),
        };
        let text = branches_csv(&[b(1), b(2)]);
        assert_eq!(text.lines().count(), 5);
        assert_eq!(text.lines().nth(3), Some("2,1,-0.1,0.4"));
    }
}
