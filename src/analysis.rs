//! The pipelines, stage by stage, for the CLI, the page and the tests.
//!
//! The core keeps no clock (`std::time::Instant` panics in wasm): a caller that wants
//! timings passes an `on_stage` callback, called as each stage starts.

use crate::config::Config;
use crate::error::Result;
use crate::geometry::wing::WingSpec;
use crate::geometry::{Mesh, Vec3};
use crate::influence::{assemble, InfluenceMatrices};
use crate::pressure::{
    force_coefficient, lift_direction, lift_slope, pressure_coefficient, surface_velocity, LiftSlope,
};
use crate::steady::SteadySolver;
use crate::surface_gradient::SurfaceGradient;

/// The stages of the steady pipeline, in order.
pub const STEADY_STAGES: [&str; 4] = ["mesh", "influence", "factorise", "solve"];

/// Result of a steady wing analysis.
#[derive(Debug, Clone)]
pub struct SteadyResult {
    /// The mesh analysed.
    pub mesh: Mesh,
    /// Angle of attack, degrees.
    pub alpha_deg: f64,
    /// C_L at α with full Bernoulli.
    pub cl: f64,
    /// Lift-curve slopes at α = 0.
    pub slope: LiftSlope,
    /// C_p at α on each body panel.
    pub cp: Vec<f64>,
    /// C_p at α = 0 on each body panel.
    pub cp0: Vec<f64>,
    /// Kernel evaluations in the influence matrices.
    pub evaluations: u64,
}

/// Meshes the wing of `cfg`, solves the steady problem at α = 0 (x̂ and ẑ freestreams)
/// and reports C_L at `alpha_deg` and the lift slopes.
pub fn steady_wing(cfg: &Config, alpha_deg: f64, on_stage: &mut dyn FnMut(&str)) -> Result<SteadyResult> {
    if !(alpha_deg.is_finite() && alpha_deg.abs() <= 30.0) {
        return Err(crate::Error::invalid("alpha_deg", alpha_deg, "a finite angle in [-30, 30] degrees"));
    }
    on_stage("mesh");
    let mesh = WingSpec::from_config(cfg)?.mesh();
    on_stage("influence");
    let matrices = assemble(&mesh);
    steady_on_mesh(mesh, &matrices, alpha_deg, on_stage)
}

/// The steady analysis on a mesh whose influence matrices are assembled.
pub fn steady_on_mesh(
    mesh: Mesh,
    matrices: &InfluenceMatrices,
    alpha_deg: f64,
    on_stage: &mut dyn FnMut(&str),
) -> Result<SteadyResult> {
    on_stage("factorise");
    let solver = SteadySolver::new(&mesh, matrices)?;
    on_stage("solve");
    let sols = solver.solve(&mesh, matrices, &[Vec3::x(), Vec3::z()])?;
    let grad = SurfaceGradient::new(&mesh);
    let vx = surface_velocity(&mesh, &grad, &sols[0]);
    let vz = surface_velocity(&mesh, &grad, &sols[1]);
    let slope = lift_slope(&mesh, &vx, &vz, &sols[0], &sols[1]);
    let alpha = alpha_deg.to_radians();
    let (ca, sa) = (alpha.cos(), alpha.sin());
    let v: Vec<Vec3> = vx.iter().zip(&vz).map(|(a, b)| a * ca + b * sa).collect();
    let freestream = Vec3::new(ca, 0.0, sa);
    let cp = pressure_coefficient(&v, &freestream);
    let cp0 = pressure_coefficient(&vx, &Vec3::x());
    let cl = force_coefficient(&mesh, &cp, None, mesh.reference_area).dot(&lift_direction(alpha));
    Ok(SteadyResult { alpha_deg, cl, slope, cp, cp0, evaluations: matrices.evaluations, mesh })
}
