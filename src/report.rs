//! One report of a flutter analysis: the serialisable result that the CLI's JSON and
//! CSV and the JS API's `analyze` all give, so that every front end shows the same
//! fields, numbered the same way (branches and crossings by in-vacuo mode, 1 = the
//! lowest) in the same units (dimensionless as in Table 1; timings in milliseconds).

use serde::{Deserialize, Serialize};

use crate::aeroelastic::flutter::{Branch, FlutterPoint};
use crate::analysis::FlutterResult;
use crate::config::Config;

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
    /// The configuration analysed, completed with the defaults.
    pub config: Config,
}

impl Report {
    /// The report of a flutter result for `config`, with stage timings in ms.
    pub fn new(result: FlutterResult, config: &Config, timings: Vec<Timing>) -> Self {
        let (chordwise, spanwise) = config.panels();
        let warnings = warnings(&result.sweep, result.aero_states, config);
        Report {
            flutter: result.sweep.flutter,
            divergence: result.divergence,
            frequencies: result.frequencies,
            branches: result.sweep.branches,
            crossings: result.sweep.crossings,
            roots: result.sweep.roots,
            mesh: MeshSummary { body: result.panels.0, wake: result.panels.1, chordwise, spanwise },
            aero_states: result.aero_states,
            timings,
            warnings,
            config: config.clone(),
        }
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
