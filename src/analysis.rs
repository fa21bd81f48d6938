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

/// Options of the unsteady aerodynamic model beyond the configuration.
#[derive(Debug, Clone, Copy)]
pub struct AeroOptions {
    /// How the wake eigenvalues are found.
    pub method: crate::aero_modes::EigenMethod,
    /// Largest condition number ‖u‖‖γ‖ of a kept mode ([`crate::aero_modes::compute_modes_conditioned`]).
    pub max_condition: f64,
}

/// Default largest condition number of a kept aerodynamic mode.
pub const MAX_MODE_CONDITION: f64 = 1e6;

impl Default for AeroOptions {
    fn default() -> Self {
        AeroOptions { method: crate::aero_modes::EigenMethod::Auto, max_condition: MAX_MODE_CONDITION }
    }
}

/// Everything of the aerodynamics that does not depend on the speed: the mesh, the
/// influence matrices, the steady operator T, the wake pencil, the kept modes, the ROM
/// and the pressure operator O.
pub struct AeroModel {
    /// The configuration it was built from.
    pub config: Config,
    /// The mesh.
    pub mesh: Mesh,
    /// C, B_σ, D.
    pub matrices: InfluenceMatrices,
    /// The steady solver: LU of C and the Kutta capacitance (applies T and C⁻¹).
    pub steady: SteadySolver,
    /// The block-companion wake matrix.
    pub pencil: crate::wake_pencil::WakePencil,
    /// The kept modes (complex).
    pub modes: Vec<crate::aero_modes::WakeMode>,
    /// The reduced-order model.
    pub rom: crate::rom::Rom,
    /// Surface gradient.
    pub gradient: SurfaceGradient,
    /// Steady surface velocity per unit U at α = 0.
    pub steady_velocity: Vec<Vec3>,
    /// The pressure operator O.
    pub pressure: crate::unsteady_loads::PressureOperator,
    /// Wake row length δ in semichords.
    pub delta: f64,
}

/// The stages of the aerodynamic model, in order.
pub const AERO_STAGES: [&str; 5] = ["mesh", "influence", "factorise", "eigenanalysis", "rom"];

impl AeroModel {
    /// Builds the model of `cfg`, announcing each stage.
    pub fn build(cfg: &Config, options: AeroOptions, on_stage: &mut dyn FnMut(&str)) -> Result<Self> {
        on_stage("mesh");
        let spec = WingSpec::from_config(cfg)?;
        let mesh = spec.mesh();
        let max_modes = mesh.wake_panels() - mesh.strips();
        if cfg.aero_modes > max_modes {
            return Err(crate::Error::invalid(
                "aero_modes",
                cfg.aero_modes,
                format!(
                    "at most {max_modes} for this wake ({} rows × {} strips, less one z = 0 mode a strip)",
                    mesh.wake_rows,
                    mesh.strips()
                ),
            ));
        }
        on_stage("influence");
        let matrices = assemble(&mesh);
        on_stage("factorise");
        let steady = SteadySolver::new(&mesh, &matrices)?;
        let lu_c = steady.lu_c();
        on_stage("eigenanalysis");
        let pencil = crate::wake_pencil::WakePencil::new(&steady, &matrices.wake, mesh.wake_rows);
        let modes = crate::aero_modes::compute_modes_conditioned(
            &pencil,
            cfg.aero_modes,
            options.method,
            options.max_condition,
        )?;
        on_stage("rom");
        let delta = spec.wake_layout().delta;
        let rom = crate::rom::Rom::new(&mesh, &matrices, lu_c, &steady, &modes, delta);
        let gradient = SurfaceGradient::new(&mesh);
        let sol = steady.solve(&mesh, &matrices, &[Vec3::x()])?.remove(0);
        let steady_velocity = surface_velocity(&mesh, &gradient, &sol);
        let pressure =
            crate::unsteady_loads::PressureOperator::new(&gradient, &steady_velocity, cfg.pressure_linearisation);
        Ok(AeroModel {
            config: cfg.clone(),
            mesh,
            matrices,
            steady,
            pencil,
            modes,
            rom,
            gradient,
            steady_velocity,
            pressure,
            delta,
        })
    }
}

/// Which aerodynamic model answers a harmonic-response question.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroSolver {
    /// The full-order discrete-time model (the reference).
    FullOrder,
    /// The continuous-time ROM (Eq. 14), as the flutter model uses it.
    Rom,
    /// The ROM in its exact discrete-time form.
    RomDiscrete,
}

/// Harmonic loads per unit modal amplitude (U = 1, b = 1).
#[derive(Debug, Clone)]
pub struct HarmonicLoads {
    /// Reduced frequency k = ωb/U.
    pub k: f64,
    /// Wing lift coefficient (reference area of the half wing).
    pub cl: faer::c64,
    /// Wing pitching-moment coefficient about the reference axis, nose-up.
    pub cm: faer::c64,
    /// Lift coefficient of each spanwise strip (its own chord × width).
    pub section_cl: Vec<faer::c64>,
    /// Pitching moment of each strip about the reference axis.
    pub section_cm: Vec<faer::c64>,
    /// Ĉ_p on the body panels.
    pub cp: Vec<faer::c64>,
}

impl AeroModel {
    /// Loads of a harmonic motion q = e^{ikt} (per unit amplitude) at reduced frequency
    /// k, moments about x = `x_ref` (mesh units: the leading edge is x = 0, the chord 2).
    pub fn harmonic_response(
        &self,
        motion: &crate::motion::Motion,
        x_ref: f64,
        k: f64,
        solver: AeroSolver,
    ) -> HarmonicLoads {
        use faer::c64;
        let (e, f) = crate::motion::downwash(&self.mesh, motion);
        // ŵ/U = E q̂ + i k F q̂ (Eq. 22 with b = 1).
        let w: Vec<c64> = e.iter().zip(&f).map(|(e, f)| c64::new(*e, k * f)).collect();
        let mu = match solver {
            AeroSolver::FullOrder => {
                let z0 = c64::new(0.0, k * self.delta).exp();
                crate::discrete::DiscreteModel::new(&self.mesh, &self.matrices).harmonic(z0, &w)
            }
            AeroSolver::Rom => self.rom.harmonic_potential(&self.matrices, &self.steady, &w, k, false),
            AeroSolver::RomDiscrete => self.rom.harmonic_potential(&self.matrices, &self.steady, &w, k, true),
        };
        let mut cp = crate::unsteady_loads::harmonic_cp(&self.pressure, &mu, k);
        let dcp = crate::unsteady_loads::motion_cp(
            &self.steady_velocity,
            &motion.displacement,
            &motion.rotation,
            k,
            self.config.pressure_linearisation,
        );
        cp.iter_mut().zip(&dcp).for_each(|(a, b)| *a += b);
        let (cl, cm) = crate::unsteady_loads::lift_and_moment(&self.mesh, &cp, None, self.mesh.reference_area, x_ref);
        let (section_cl, section_cm) = crate::unsteady_loads::strip_loads(&self.mesh, &cp, x_ref).into_iter().unzip();
        HarmonicLoads { k, cl, cm, section_cl, section_cm, cp }
    }
}

/// Section and wing lift after a unit step of a motion at s = 0 (from rest), marched
/// with the full-order discrete-time model: s = Ut/b at each step, C_L of the wing and
/// of each strip. The pressure's time derivative is the backward difference, so the
/// impulsive apparent-mass spike of the step itself (at s = 0) is not represented.
pub fn step_response(model: &AeroModel, motion: &crate::motion::Motion, steps: usize) -> Vec<(f64, f64, Vec<f64>)> {
    let mesh = &model.mesh;
    let disc = crate::discrete::DiscreteModel::new(mesh, &model.matrices);
    let (e, _) = crate::motion::downwash(mesh, motion);
    // A step in the amplitude: w = U E q (q̇ = 0 after the step), U = 1.
    let dcp = crate::unsteady_loads::motion_cp(
        &model.steady_velocity,
        &motion.displacement,
        &motion.rotation,
        0.0,
        model.config.pressure_linearisation,
    );
    let mut state = disc.zero_state();
    let mut out = Vec::with_capacity(steps);
    let dt = model.delta;
    for n in 0..steps {
        let next = disc.step(&state, &e);
        let cp = crate::unsteady_loads::marched_cp(&model.pressure, &next.phi, &state.phi, dt, &dcp);
        let (cl, _) = crate::unsteady_loads::lift_and_moment(mesh, &cp, None, mesh.reference_area, 0.0);
        let sections = crate::unsteady_loads::strip_loads(mesh, &cp, 0.0).iter().map(|l| l.0.re).collect();
        out.push(((n + 1) as f64 * dt, cl.re, sections));
        state = next;
    }
    out
}

/// The stages of the flutter pipeline, in order.
pub const FLUTTER_STAGES: [&str; 8] =
    ["mesh", "influence", "factorise", "eigenanalysis", "rom", "structure", "coupling", "sweep"];

/// Everything a flutter analysis produces.
#[derive(Debug, Clone)]
pub struct FlutterResult {
    /// In-vacuo frequencies ω_i/ω_θ.
    pub frequencies: Vec<f64>,
    /// The sweep: branches, flutter point, crossings.
    pub sweep: crate::flutter::Sweep,
    /// Divergence speed, if the static stiffness vanishes at some speed.
    pub divergence: Option<f64>,
    /// Body and wake panels.
    pub panels: (usize, usize),
    /// Aerodynamic states n_a.
    pub aero_states: usize,
}

/// The beam of a configuration: clamped at the wing root (y = 0 for the wing alone, the
/// fuselage side y = R = D/2 on a body), along the exposed semispan, elastic axis at
/// x = (1 + a) b.
pub fn beam_of(cfg: &Config) -> crate::beam::Beam {
    let chord = crate::geometry::wing::CHORD;
    let length = cfg.aspect_ratio * chord;
    crate::beam::Beam {
        section: crate::beam::Section::from_table1(cfg, length),
        root: 0.5 * cfg.body_diameter_ratio * chord,
        length,
        elements: cfg.beam_elements,
    }
}

/// The aeroelastic model of a configuration on an aerodynamic model built for it.
pub fn aeroelastic_model(
    aero: &AeroModel,
    on_stage: &mut dyn FnMut(&str),
) -> Result<(crate::beam::StructuralModes, crate::aeroelastic::AeroelasticModel)> {
    let cfg = &aero.config;
    on_stage("structure");
    let modes = beam_of(cfg).modes(cfg.struct_modes)?;
    on_stage("coupling");
    let x_ea = 1.0 + cfg.a;
    let coupling = crate::coupling::Coupling::new(&aero.mesh, &modes, x_ea);
    let damping = vec![cfg.structural_damping; modes.count()];
    let model = crate::aeroelastic::AeroelasticModel::new(aero, &modes, &coupling, &damping, 1.0);
    Ok((modes, model))
}

/// The whole analysis: aerodynamic ROM, beam, coupling and the stability sweep.
pub fn flutter(cfg: &Config, keep_roots: bool, on_stage: &mut dyn FnMut(&str)) -> Result<FlutterResult> {
    let aero = AeroModel::build(cfg, AeroOptions::default(), on_stage)?;
    let (modes, model) = aeroelastic_model(&aero, on_stage)?;
    on_stage("sweep");
    let sweep = crate::flutter::sweep(&model, &cfg.speeds.values(), keep_roots)?;
    Ok(FlutterResult {
        frequencies: modes.frequencies.clone(),
        sweep,
        divergence: model.divergence_speed(),
        panels: (aero.mesh.body_panels(), aero.mesh.wake_panels()),
        aero_states: model.na(),
    })
}
