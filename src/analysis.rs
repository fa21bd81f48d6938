//! The pipelines, stage by stage, for the CLI, the page and the tests.
//!
//! The core keeps no clock (`std::time::Instant` panics in wasm): a caller that wants
//! timings passes an `on_stage` callback, called as each stage starts.

use crate::aero::influence::{assemble, InfluenceMatrices};
use crate::aero::pressure::{
    force_coefficient, lift_direction, lift_slope, pressure_coefficient, surface_velocity, LiftSlope,
};
use crate::aero::steady::SteadySolver;
use crate::aero::surface_gradient::SurfaceGradient;
use crate::case::Case;
use crate::error::Result;
use crate::geometry::{Mesh, Vec3};

pub use crate::aero::model::{step_response, AeroModel, AeroOptions, AeroSolver, HarmonicLoads, AERO_STAGES};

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

/// The check of a steady analysis's angle of attack, before any work.
pub fn check_alpha(alpha_deg: f64) -> Result<()> {
    if !(alpha_deg.is_finite() && alpha_deg.abs() <= 30.0) {
        return Err(crate::error::Error::invalid("alpha_deg", alpha_deg, "a finite angle in [-30, 30] degrees"));
    }
    Ok(())
}

/// Meshes the wing of `case`, solves the steady problem at α = 0 (x̂ and ẑ freestreams)
/// and reports C_L at `alpha_deg` and the lift slopes.
pub fn steady_wing(case: &Case, alpha_deg: f64, on_stage: &mut dyn FnMut(&str)) -> Result<SteadyResult> {
    check_alpha(alpha_deg)?;
    on_stage("mesh");
    let mesh = case.wing().mesh();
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

/// The stages of the flutter pipeline, in order.
pub const FLUTTER_STAGES: [&str; 8] =
    ["mesh", "influence", "factorise", "eigenanalysis", "rom", "structure", "coupling", "sweep"];

pub use crate::model::{aeroelastic_model, beam_of, FlutterResult};

/// [`flutter`], and the estimated discretisation error of its flutter speed from two
/// more analyses on the refined meshes of [`Case::refined`], stored in
/// `sweep.flutter.speed_error`. Natively the three run on threads; `on_stage` reports
/// the first run's stages. The refined runs must fit the limits too, and the three
/// together ([`crate::resources::check_together`]): an error there names the mesh.
pub fn flutter_with_error(case: &Case, keep_roots: bool, on_stage: &mut dyn FnMut(&str)) -> Result<FlutterResult> {
    let fine = case.refined()?;
    let (base, refined) = run_refined(case, &fine, keep_roots, on_stage);
    let mut base = base?;
    let speeds: Vec<Option<f64>> =
        refined.into_iter().map(|r| r.map(|r| r.sweep.flutter.map(|f| f.speed))).collect::<Result<_>>()?;
    if let (Some(f), [Some(c), Some(s)]) = (base.sweep.flutter.as_mut(), speeds.as_slice()) {
        f.speed_error = Some(crate::mesh_error::speed_error(f.speed, [*c, *s]));
    }
    Ok(base)
}

/// The analyses of `cfg` and the refined configurations, side by side where there are
/// threads (natively; one after the other in wasm).
fn run_refined(
    case: &Case,
    fine: &[Case; 2],
    keep_roots: bool,
    on_stage: &mut dyn FnMut(&str),
) -> (Result<FlutterResult>, Vec<Result<FlutterResult>>) {
    // The base run on the caller's thread (its stages are announced), the refined two on
    // threads of their own (crate::parallel).
    let refined = |f: &Case| flutter(f, false, &mut |_| {});
    let (base, (first, second)) = crate::parallel::join(
        || flutter(case, keep_roots, on_stage),
        || crate::parallel::join(|| refined(&fine[0]), || refined(&fine[1])),
    );
    (base, vec![first, second])
}

/// The whole analysis: aerodynamic ROM, beam, coupling and the stability sweep; a
/// [`crate::model::Model`] built and analysed once.
pub fn flutter(case: &Case, keep_roots: bool, on_stage: &mut dyn FnMut(&str)) -> Result<FlutterResult> {
    crate::model::Model::build(case, on_stage)?.analyze(keep_roots, on_stage)
}

/// The aeroelastic system of `case` at `speed` (U/(bω_θ)) as a state space with named
/// states, inputs and outputs ([`crate::aeroelastic::export`]) of its [`crate::model::Model`];
/// without a speed, at the ROM's flutter crossing of the case's sweep (an error of `speed` when
/// it has none). The speed is checked before any work.
pub fn state_space(
    case: &Case,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> Result<crate::aeroelastic::export::StateSpace> {
    if let Some(u) = speed {
        crate::aeroelastic::export::check_speed(u)?;
    }
    state_space_of(&crate::model::Model::build(case, on_stage)?, speed, on_stage)
}

/// [`state_space`] of a model already built (the page's worker holds one).
pub fn state_space_of(
    model: &crate::model::Model,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> Result<crate::aeroelastic::export::StateSpace> {
    let cfg = model.config();
    let u = match speed {
        Some(u) => {
            crate::aeroelastic::export::check_speed(u)?;
            u
        }
        // The ROM's crossing, where the exported system is neutrally stable (U_F is the
        // full-order model's, docs/method.md §3.11).
        None => {
            model.analyze(false, on_stage)?.sweep.flutter.map(|f| f.rom_speed.unwrap_or(f.speed)).ok_or_else(|| {
                crate::error::Error::invalid(
                    "speed",
                    "none given",
                    format!(
                        "a speed in (0, 1000] bω_θ: the sweep {} … {} has no flutter point to default to",
                        crate::error::short(cfg.speeds.min),
                        crate::error::short(cfg.speeds.max)
                    ),
                )
            })?
        }
    };
    Ok(crate::aeroelastic::export::state_space(model.plant(), model.modes(), u)?.with_feedback(&cfg.feedback))
}

/// [`state_space_of`] with a vertical gust as two more inputs and the states of its
/// delay chain ([`crate::aeroelastic::export::StateSpace::with_gust`]).
pub fn gust_state_space(
    model: &crate::model::Model,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> Result<crate::aeroelastic::export::StateSpace> {
    let plant = model.plant();
    state_space_of(model, speed, on_stage)?.with_gust(model.gust_input(), plant.rho, plant.nq(), plant.na())
}

/// What a frequency response asks for ([`frequency_response`]): checked by field before
/// any work.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FrfSpec {
    /// The input (`gust` or `flap_command`).
    pub input: crate::aeroelastic::response::ResponseInput,
    /// U/(bω_θ); `None`: 0.8 U_F of the sweep, or the sweep's last speed without a
    /// flutter point.
    pub speed: Option<f64>,
    /// The lowest reduced frequency k = ωb/U (the range is log-spaced).
    pub k_min: f64,
    /// The highest.
    pub k_max: f64,
    /// The number of frequencies.
    pub points: usize,
    /// The structure held (the input's loads alone).
    pub held: bool,
}

impl Default for FrfSpec {
    fn default() -> Self {
        FrfSpec {
            input: crate::aeroelastic::response::ResponseInput::Gust,
            speed: None,
            k_min: 0.01,
            k_max: 2.0,
            points: 60,
            held: false,
        }
    }
}

/// The most frequencies a response computes.
pub const MAX_FRF_POINTS: usize = 2000;

impl FrfSpec {
    /// Every field's error: a speed outside (0, 1000], a k range outside
    /// [10⁻⁴, 10] or not increasing, a point count outside [1, 2000].
    pub fn check(&self) -> std::result::Result<(), Vec<crate::error::Error>> {
        use crate::error::{short, Error};
        let mut errors = Vec::new();
        if let Some(u) = self.speed {
            if let Err(e) = crate::aeroelastic::export::check_speed(u) {
                errors.push(e);
            }
        }
        let k_ok = |k: f64| k.is_finite() && (1e-4..=10.0).contains(&k);
        if !k_ok(self.k_min) {
            errors.push(Error::invalid("k_min", short(self.k_min), "a reduced frequency in [1e-4, 10]"));
        }
        if !k_ok(self.k_max) || (k_ok(self.k_min) && self.k_max < self.k_min) {
            errors.push(Error::invalid("k_max", short(self.k_max), "a reduced frequency in [k_min, 10]"));
        }
        if !(1..=MAX_FRF_POINTS).contains(&self.points) {
            errors.push(Error::invalid(
                "points",
                self.points,
                format!("a number of frequencies in [1, {MAX_FRF_POINTS}]"),
            ));
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// The reduced frequencies, log-spaced from k_min to k_max.
    pub fn frequencies(&self) -> Vec<f64> {
        if self.points == 1 {
            return vec![self.k_min];
        }
        let (a, b) = (self.k_min.ln(), self.k_max.ln());
        (0..self.points).map(|i| (a + (b - a) * i as f64 / (self.points - 1) as f64).exp()).collect()
    }
}

/// The frequency response of `model` ([`crate::aeroelastic::response`]) to `spec`'s
/// input: full order, the closed loop's where there is one. Without a speed, at 0.8 U_F
/// (or the sweep's last speed where it has no flutter point).
pub fn frequency_response(
    model: &crate::model::Model,
    spec: &FrfSpec,
    on_stage: &mut dyn FnMut(&str),
) -> std::result::Result<crate::aeroelastic::response::FrequencyResponse, Vec<crate::error::Error>> {
    spec.check()?;
    let responses = model.response_model();
    if !responses.has(spec.input) {
        return Err(vec![crate::error::Error::invalid(
            "input",
            spec.input.name(),
            "gust, or flap_command on a wing with a free flap (flap.chord_fraction > 0)",
        )]);
    }
    let u = response_speed(model, spec.speed, on_stage)?;
    on_stage("response");
    let r = responses.response(spec.input, u, &spec.frequencies(), spec.held);
    Ok(match model.case().si() {
        Some(reference) => r.with_si(&responses.outputs(), reference),
        None => r,
    })
}

/// A discrete gust's time histories on `model` at `speed` ([`crate::aeroelastic::gust`]):
/// without a speed, 0.8 U_F as [`frequency_response`]. The record's settling time comes
/// from the least-damped structural root at the speed (the sweep's). A rule's gust
/// (`spec.design`) takes its velocity from the case's SI reference.
pub fn gust(
    model: &crate::model::Model,
    spec: &crate::aeroelastic::gust::GustSpec,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> std::result::Result<crate::aeroelastic::gust::GustResponse, Vec<crate::error::Error>> {
    checked(spec.check().err().unwrap_or_default(), speed)?;
    let u = response_speed(model, speed, on_stage)?;
    let spec = spec.resolved(&wing_scales(model, u)).map_err(|e| vec![e])?;
    let decay = gust_decay(model, &spec, u)?;
    on_stage("response");
    let wake = crate::geometry::CHORD * model.config().wake_length;
    let responses = model.response_model();
    let r = crate::aeroelastic::gust::gust_response(responses, &spec, u, decay, wake).map_err(|e| vec![e])?;
    Ok(match model.case().si() {
        Some(reference) => r.with_si(&responses.outputs(), reference),
        None => r,
    })
}

/// The peaks of a gust's outputs over a sweep of its length ([`crate::aeroelastic::gust::tuned_gust`]),
/// at `speed` as [`gust`]; a rule's velocity at each length.
pub fn tuned_gust(
    model: &crate::model::Model,
    spec: &crate::aeroelastic::gust::TunedSpec,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> std::result::Result<crate::aeroelastic::gust::TunedGust, Vec<crate::error::Error>> {
    checked(spec.check().err().unwrap_or_default(), speed)?;
    let u = response_speed(model, speed, on_stage)?;
    let scales = wing_scales(model, u);
    let shortest = 2.0 * model.response_model().time_step(u) * u; // 2δ
    let lengths = spec.lengths(scales.reference.as_ref().map(|r| r.semichord), shortest);
    let gusts = lengths
        .iter()
        .map(|&length| {
            // A rule's velocity at each length swept (CS-23's prescribed length aside).
            let g = crate::aeroelastic::gust::GustSpec { length, length_m: None, ..spec.gust.clone() };
            g.resolved(&scales).map(|r| crate::aeroelastic::gust::GustSpec { length, ..r })
        })
        .collect::<Result<Vec<_>>>()
        .map_err(|e| vec![e])?;
    let decay = gust_decay(model, &spec.gust, u)?;
    on_stage("response");
    let wake = crate::geometry::CHORD * model.config().wake_length;
    let responses = model.response_model();
    let r = crate::aeroelastic::gust::tuned_gust(responses, &gusts, u, decay, wake).map_err(|e| vec![e])?;
    Ok(match model.case().si() {
        Some(reference) => r.with_si(&responses.outputs(), reference),
        None => r,
    })
}

/// What a rule's gust needs of `model` at speed `u`: the SI reference, c̄ and the lift
/// slope, C_L per unit w_g/U of the held wing's static response.
fn wing_scales(model: &crate::model::Model, u: f64) -> crate::aeroelastic::gust::WingScales {
    let responses = model.response_model();
    let cl = responses.at(crate::aeroelastic::response::ResponseInput::Gust, u, 0.0, true)[0];
    crate::aeroelastic::gust::WingScales {
        reference: model.case().si().cloned(),
        mean_chord: responses.mean_chord(),
        lift_slope: cl.re * u,
    }
}

/// The least-damped root's decay rate at `u` (`None` with the structure held).
fn gust_decay(
    model: &crate::model::Model,
    spec: &crate::aeroelastic::gust::GustSpec,
    u: f64,
) -> std::result::Result<Option<f64>, Vec<crate::error::Error>> {
    if spec.held {
        return Ok(None);
    }
    let roots = model.branch_roots(u).map_err(|e| vec![e])?;
    Ok(Some(-roots.iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)))
}

/// Continuous turbulence on `model` at `speed` ([`crate::aeroelastic::turbulence`]):
/// without a speed, 0.8 U_F as [`frequency_response`]; a speed at or above the
/// flutter speed is refused (the response of an unstable wing is not stationary). A
/// wing in SI units has its SI scales, as a gust's record does.
pub fn turbulence(
    model: &crate::model::Model,
    spec: &crate::aeroelastic::turbulence::TurbulenceSpec,
    speed: Option<f64>,
    held: bool,
    on_stage: &mut dyn FnMut(&str),
) -> std::result::Result<crate::aeroelastic::turbulence::TurbulenceResponse, Vec<crate::error::Error>> {
    checked(spec.check().err().unwrap_or_default(), speed)?;
    let u = response_speed(model, speed, on_stage)?;
    if !held {
        let roots = model.branch_roots(u).map_err(|e| vec![e])?;
        if roots.iter().any(|l| l.re >= 0.0) {
            return Err(vec![crate::error::Error::invalid(
                "speed",
                crate::error::short(u),
                "a speed below the flutter speed: an unstable wing's response to turbulence is not stationary",
            )]);
        }
    }
    on_stage("response");
    let responses = model.response_model();
    let r = crate::aeroelastic::turbulence::turbulence(responses, spec, u, held);
    Ok(match model.case().si() {
        Some(reference) => r.with_si(&responses.outputs(), reference),
        None => r,
    })
}

/// `errors` with `speed`'s own (outside (0, 1000]), all at once: a response's inputs
/// checked before any work.
fn checked(
    mut errors: Vec<crate::error::Error>,
    speed: Option<f64>,
) -> std::result::Result<(), Vec<crate::error::Error>> {
    if let Some(e) = speed.and_then(|u| crate::aeroelastic::export::check_speed(u).err()) {
        errors.push(e);
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}

/// The speed a response is at: `speed`, or 0.8 U_F of the model's sweep (its last speed
/// where it has no flutter point).
fn response_speed(
    model: &crate::model::Model,
    speed: Option<f64>,
    on_stage: &mut dyn FnMut(&str),
) -> std::result::Result<f64, Vec<crate::error::Error>> {
    match speed {
        Some(u) => Ok(u),
        None => {
            let r = model.analyze(false, on_stage).map_err(|e| vec![e])?;
            Ok(r.sweep.flutter.map(|f| 0.8 * f.speed).unwrap_or(model.config().speeds.max))
        }
    }
}
