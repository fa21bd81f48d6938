//! The unsteady aerodynamic model of a configuration: everything that does not depend
//! on the speed (mesh, influence matrices, steady operator, wake pencil, kept modes,
//! ROM, pressure operator), and its harmonic and step responses. The aeroelastic model
//! ([`crate::aeroelastic::state_space`]) and the pipelines ([`crate::analysis`]) are built on it.

use crate::aero::influence::{assemble, InfluenceMatrices};
use crate::aero::pressure::surface_velocity;
use crate::aero::steady::SteadySolver;
use crate::aero::surface_gradient::SurfaceGradient;
use crate::config::Config;
use crate::error::Result;
use crate::geometry::wing::WingSpec;
use crate::geometry::{Mesh, Vec3};

/// Options of the unsteady aerodynamic model beyond the configuration.
#[derive(Debug, Clone, Copy)]
pub struct AeroOptions {
    /// How the wake eigenvalues are found.
    pub method: crate::aero::modes::EigenMethod,
    /// Largest condition number ‖u‖‖γ‖ of a kept mode ([`crate::aero::modes::compute_modes_conditioned`]).
    pub max_condition: f64,
}

/// Default largest condition number of a kept aerodynamic mode.
pub const MAX_MODE_CONDITION: f64 = 1e6;

impl Default for AeroOptions {
    fn default() -> Self {
        AeroOptions { method: crate::aero::modes::EigenMethod::Auto, max_condition: MAX_MODE_CONDITION }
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
    pub pencil: crate::aero::wake_pencil::WakePencil,
    /// The kept modes (complex).
    pub modes: Vec<crate::aero::modes::WakeMode>,
    /// The reduced-order model.
    pub rom: crate::aero::rom::Rom,
    /// Surface gradient.
    pub gradient: SurfaceGradient,
    /// Steady surface velocity per unit U at α = 0.
    pub steady_velocity: Vec<Vec3>,
    /// The pressure operator O.
    pub pressure: crate::aero::unsteady_loads::PressureOperator,
    /// Wake row length δ in semichords.
    pub delta: f64,
}

/// The stages of the aerodynamic model, in order.
pub const AERO_STAGES: [&str; 5] = ["mesh", "influence", "factorise", "eigenanalysis", "rom"];

impl AeroModel {
    /// Builds the model of the wing `spec` of `cfg`, announcing each stage.
    ///
    /// Contract: `cfg` is a checked case's and `spec` its wing, with the wake's rules of
    /// the modes ([`crate::config::schema::modes_errors`]): a [`crate::case::Case`] for
    /// anything but the steady lift alone gives both ([`crate::case::Case::wing`],
    /// [`crate::case::Case::config`]). Nothing is checked again here.
    pub fn build(spec: &WingSpec, cfg: &Config, options: AeroOptions, on_stage: &mut dyn FnMut(&str)) -> Result<Self> {
        on_stage("mesh");
        let mesh = spec.mesh();
        debug_assert!(cfg.aero_modes <= mesh.wake_panels() - mesh.strips());
        on_stage("influence");
        let matrices = assemble(&mesh);
        on_stage("factorise");
        let steady = SteadySolver::new(&mesh, &matrices)?;
        let lu_c = steady.lu_c();
        on_stage("eigenanalysis");
        let pencil = crate::aero::wake_pencil::WakePencil::new(&steady, &matrices.wake, mesh.wake_rows);
        // The steady surface flow and its pressure operator need no wake mode: on another
        // core meanwhile.
        let (modes, flow) = crate::parallel::join(
            || {
                crate::aero::modes::compute_modes_conditioned(
                    &pencil,
                    cfg.aero_modes,
                    options.method,
                    options.max_condition,
                )
            },
            || -> Result<_> {
                let gradient = SurfaceGradient::new(&mesh);
                let sol = steady.solve(&mesh, &matrices, &[Vec3::x()])?.remove(0);
                let steady_velocity = surface_velocity(&mesh, &gradient, &sol);
                let pressure = crate::aero::unsteady_loads::PressureOperator::new(
                    &gradient,
                    &steady_velocity,
                    cfg.pressure_linearisation,
                );
                Ok((gradient, steady_velocity, pressure))
            },
        );
        let modes = modes.map_err(|e| match e {
            // The wake's eigenproblem failed (no well-conditioned mode, no convergence).
            // The ranges of the wake's fields are chosen so that this does not happen;
            // should it, the wake is what to change.
            crate::error::Error::Numerical { what } => crate::error::Error::invalid(
                "wake_length",
                crate::error::short(cfg.wake_length),
                format!(
                    "a wake nearer the paper's (10 chords in 40 rows): {what}, for a wake of {} chords in {} rows",
                    crate::error::short(cfg.wake_length),
                    cfg.wake_rows
                ),
            ),
            e => e,
        })?;
        on_stage("rom");
        let delta = spec.wake_layout().delta;
        let rom = crate::aero::rom::Rom::new(&mesh, &matrices, lu_c, &steady, &modes, delta);
        let (gradient, steady_velocity, pressure) = flow?;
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
        motion: &crate::aero::motion::Motion,
        x_ref: f64,
        k: f64,
        solver: AeroSolver,
    ) -> HarmonicLoads {
        use faer::c64;
        let (e, f) = crate::aero::motion::downwash(&self.mesh, motion);
        // ŵ/U = E q̂ + i k F q̂ (Eq. 22 with b = 1).
        let w: Vec<c64> = e.iter().zip(&f).map(|(e, f)| c64::new(*e, k * f)).collect();
        let mu = match solver {
            AeroSolver::FullOrder => {
                let z0 = c64::new(0.0, k * self.delta).exp();
                crate::aero::discrete::DiscreteModel::new(&self.mesh, &self.matrices).harmonic(z0, &w)
            }
            AeroSolver::Rom => self.rom.harmonic_potential(&self.matrices, &self.steady, &w, k, false),
            AeroSolver::RomDiscrete => self.rom.harmonic_potential(&self.matrices, &self.steady, &w, k, true),
        };
        let mut cp = crate::aero::unsteady_loads::harmonic_cp(&self.pressure, &mu, k);
        let dcp = crate::aero::unsteady_loads::motion_cp(
            &self.steady_velocity,
            &motion.displacement,
            &motion.rotation,
            k,
            self.config.pressure_linearisation,
        );
        cp.iter_mut().zip(&dcp).for_each(|(a, b)| *a += b);
        let (cl, cm) =
            crate::aero::unsteady_loads::lift_and_moment(&self.mesh, &cp, None, self.mesh.reference_area, x_ref);
        let (section_cl, section_cm) =
            crate::aero::unsteady_loads::strip_loads(&self.mesh, &cp, x_ref).into_iter().unzip();
        HarmonicLoads { k, cl, cm, section_cl, section_cm, cp }
    }
}

/// Section and wing lift after a unit step of a motion at s = 0 (from rest), marched
/// with the full-order discrete-time model: s = Ut/b at each step, C_L of the wing and
/// of each strip. The pressure's time derivative is the backward difference, so the
/// impulsive apparent-mass spike of the step itself (at s = 0) is not represented.
pub fn step_response(
    model: &AeroModel,
    motion: &crate::aero::motion::Motion,
    steps: usize,
) -> Vec<(f64, f64, Vec<f64>)> {
    let mesh = &model.mesh;
    let disc = crate::aero::discrete::DiscreteModel::new(mesh, &model.matrices);
    let (e, _) = crate::aero::motion::downwash(mesh, motion);
    // A step in the amplitude: w = U E q (q̇ = 0 after the step), U = 1.
    let dcp = crate::aero::unsteady_loads::motion_cp(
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
        let cp = crate::aero::unsteady_loads::marched_cp(&model.pressure, &next.phi, &state.phi, dt, &dcp);
        let (cl, _) = crate::aero::unsteady_loads::lift_and_moment(mesh, &cp, None, mesh.reference_area, 0.0);
        let sections = crate::aero::unsteady_loads::strip_loads(mesh, &cp, 0.0).iter().map(|l| l.0.re).collect();
        out.push(((n + 1) as f64 * dt, cl.re, sections));
        state = next;
    }
    out
}
