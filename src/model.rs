//! The model handle: build once, ask many questions.
//!
//! A [`Model`] holds everything a flutter analysis builds: the aerodynamic ROM of the
//! geometry ([`AeroModel`], the costly part), the beam's modes, their coupling to the
//! panels and the aeroelastic state space. Then [`Model::analyze`] runs the sweep,
//! [`Model::root`] gives the motion and pressure of any root at any speed, and
//! [`Model::time_response`] the free response at a speed. [`Model::update`] takes a
//! changed case and redoes only what the change needs
//! ([`crate::config::schema::Rebuilds`]): a Table 1 parameter keeps the aerodynamics.
//! It takes a [`Case`], checked once where it was made, and checks nothing again.
//!
//! ```
//! use bemrom::{Case, Config, Model, MeshSpec};
//! let cfg = Config { mesh: MeshSpec::Custom { chordwise: 8, spanwise: 4 }, ..Config::default() };
//! let mut model = Model::build(&Case::new(cfg.clone()).unwrap(), &mut |_| {}).unwrap();
//! let before = model.analyze(false, &mut |_| {}).unwrap().sweep.flutter.unwrap().speed;
//! // Move the c.g. aft: the structure is rebuilt, the aerodynamic ROM kept.
//! let aft = Case::new(Config { x_alpha: 0.3, ..cfg }).unwrap();
//! let ran = model.update(&aft, &mut |_| {}).unwrap();
//! assert_eq!(ran, ["structure", "coupling"]);
//! let after = model.analyze(false, &mut |_| {}).unwrap().sweep.flutter.unwrap().speed;
//! assert!(after < before);
//! ```

use faer::c64;

use crate::aero::model::{AeroModel, AeroOptions};
use crate::aeroelastic::coupling::Coupling;
use crate::aeroelastic::mode_shape::{root_mode, RootContext, RootMode};
use crate::aeroelastic::state_space::{AeroelasticModel, PanelLoads, SteadyLoads, StructuralFeedback};
use crate::aeroelastic::time_response::{free_response, TimeResponse, TimeResponseSpec};
use crate::case::Case;
use crate::config::schema::{rebuilds_between, Rebuilds};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::structure::beam::StructuralModes;

/// Everything a flutter analysis produces.
#[derive(Debug, Clone)]
pub struct FlutterResult {
    /// In-vacuo frequencies ω_i/ω_θ.
    pub frequencies: Vec<f64>,
    /// Each mode's shares of the mass in plunge and in pitch
    /// ([`crate::structure::beam::StructuralModes::mass_shares`]).
    pub mass_shares: Vec<[f64; 2]>,
    /// The sweep: branches, flutter point, crossings.
    pub sweep: crate::aeroelastic::flutter::Sweep,
    /// Divergence speed, if the static stiffness vanishes at some speed.
    pub divergence: Option<f64>,
    /// Body and wake panels.
    pub panels: (usize, usize),
    /// Aerodynamic states n_a.
    pub aero_states: usize,
    /// A free flap's derivatives and branch.
    pub flap: Option<crate::aeroelastic::control::FlapSummary>,
    /// With a feedback law closed through the flap: the open loop's flutter point and
    /// divergence speed (the sweep and `divergence` above are the closed loop's).
    pub open_loop: Option<OpenLoop>,
}

/// The open loop's results beside a closed loop's.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OpenLoop {
    /// The open loop's flutter point (full order where Newton converges), if any in the
    /// sweep's range.
    pub flutter: Option<crate::aeroelastic::FlutterPoint>,
    /// The open loop's divergence speed.
    pub divergence: Option<f64>,
    /// The open loop's structural branches (U-g and U-ω data), to draw beside the
    /// closed loop's.
    #[serde(default)]
    pub branches: Vec<crate::aeroelastic::Branch>,
}

/// The beam's n_q lowest modes of a case.
fn beam_modes(case: &Case) -> Result<StructuralModes> {
    case.beam().modes(case.config().structural_modes())
}

/// The beam of a configuration: clamped at the wing root (y = 0 for the wing alone, the
/// fuselage side y = R = D/2 on a body), along the exposed semispan, elastic axis at
/// x = (1 + a) b. A [`Case`] holds its own ([`Case::beam`]).
pub fn beam_of(cfg: &Config) -> crate::structure::beam::Beam {
    crate::structure::beam::Beam::of_config(cfg, crate::geometry::CHORD)
}

/// The aeroelastic model of a case on an aerodynamic model built for it.
pub fn aeroelastic_model(
    case: &Case,
    aero: &AeroModel,
    on_stage: &mut dyn FnMut(&str),
) -> Result<(StructuralModes, AeroelasticModel)> {
    let s = Structure::new(aero, &SteadyLoads::new(aero), case, on_stage)?;
    Ok((s.modes, s.system))
}

/// The structural half of a model: what a Table 1 change rebuilds.
struct Structure {
    modes: StructuralModes,
    coupling: Coupling,
    loads: PanelLoads,
    system: AeroelasticModel,
    /// The system with the configuration's feedback law closed through its flap (`None`
    /// without one): what the sweep and the flutter point are of; `system` stays the
    /// open-loop plant (the export's, the open-loop flutter point's).
    closed: Option<AeroelasticModel>,
    /// The plant with a lagged actuator's states, the command's path (`None`: the
    /// actuator is ideal and `system` is the plant).
    plant: Option<AeroelasticModel>,
    /// The full-order flutter matrix's parts, formed the first time a sweep of this
    /// structure has a flutter point, then kept (a change of the speeds alone reuses them);
    /// the open loop's and, with feedback, the closed loop's.
    harmonic: std::sync::OnceLock<crate::aeroelastic::harmonic::HarmonicFlutter>,
    harmonic_closed: std::sync::OnceLock<crate::aeroelastic::harmonic::HarmonicFlutter>,
    /// The frequency responses' parts, formed the first time one is asked for.
    response: std::sync::OnceLock<crate::aeroelastic::response::ResponseModel>,
    /// The exported system's gust rows, formed the first time one is asked for.
    gust_input: std::sync::OnceLock<crate::aeroelastic::gust_input::GustInput>,
}

impl Structure {
    /// The beam's modes of `case` coupled to the aerodynamics (stages `structure`,
    /// `coupling`).
    fn new(aero: &AeroModel, steady: &SteadyLoads, case: &Case, on_stage: &mut dyn FnMut(&str)) -> Result<Self> {
        on_stage("structure");
        Self::coupled(aero, steady, case.config(), beam_modes(case), on_stage)
    }

    /// [`Structure::new`] with the beam's modes already computed (beside the
    /// aerodynamics, [`Model::build`]), after the `structure` stage was announced.
    fn coupled(
        aero: &AeroModel,
        steady: &SteadyLoads,
        cfg: &Config,
        modes: Result<StructuralModes>,
        on_stage: &mut dyn FnMut(&str),
    ) -> Result<Self> {
        let modes = modes?;
        on_stage("coupling");
        let x_ea = 1.0 + cfg.a;
        let coupling = Coupling::new(&aero.mesh, &modes, x_ea);
        let loads = PanelLoads::new(aero, &coupling);
        let damping = crate::config::modal_damping::of_modes(&cfg.modal_damping, cfg.structural_damping, modes.count());
        let system = AeroelasticModel::with_parts(aero, steady, &modes, &coupling, &loads, &damping, 1.0);
        let law = crate::aeroelastic::control::feedback(&modes, &cfg.feedback, &cfg.actuator);
        // A lagged actuator's states belong to the plant (the flap command's path), the
        // law's gains to the closed loop.
        let plant = law.as_ref().filter(|f| f.states() > 0).map(|f| {
            let zero = vec![0.0; f.position.len()];
            system.closed(StructuralFeedback { position: zero.clone(), rate: zero, ..f.clone() })
        });
        let closed = law.filter(|f| f.is_active()).map(|fb| system.closed(fb));
        Ok(Structure {
            modes,
            coupling,
            loads,
            system,
            plant,
            closed,
            harmonic: std::sync::OnceLock::new(),
            harmonic_closed: std::sync::OnceLock::new(),
            response: std::sync::OnceLock::new(),
            gust_input: std::sync::OnceLock::new(),
        })
    }
}

/// The aerodynamics, their steady loads and the coupled structure of `case`. The beam
/// knows nothing of the air: its modes on another core meanwhile (the aerodynamics'
/// error, if any, still comes first).
fn build_all(case: &Case, on_stage: &mut dyn FnMut(&str)) -> Result<(AeroModel, SteadyLoads, Structure)> {
    let (aero, modes) = crate::parallel::join(
        || AeroModel::build(case.wing(), case.config(), AeroOptions::default(), on_stage),
        || beam_modes(case),
    );
    let aero = aero?;
    let steady = SteadyLoads::new(&aero);
    on_stage("structure");
    let structure = Structure::coupled(&aero, &steady, case.config(), modes, on_stage)?;
    Ok((aero, steady, structure))
}

/// `on_stage` that also writes down the stages announced (for [`Model::stages_run`]).
fn recording<'a>(ran: &'a mut Vec<String>, on_stage: &'a mut dyn FnMut(&str)) -> impl FnMut(&str) + 'a {
    move |s: &str| {
        ran.push(s.to_string());
        on_stage(s);
    }
}

/// A built aeroelastic model of one configuration (module docs).
pub struct Model {
    case: Case,
    aero: AeroModel,
    steady: SteadyLoads,
    structure: Structure,
    ran: Vec<String>,
    /// A free flap's steady derivatives, once asked for ([`Model::flap_derivatives`]).
    flap_steady: std::sync::OnceLock<Option<crate::aeroelastic::control::FlapDerivatives>>,
}

impl Model {
    /// Builds the model of a case, announcing the stages mesh … coupling of
    /// [`crate::analysis::FLUTTER_STAGES`].
    pub fn build(case: &Case, on_stage: &mut dyn FnMut(&str)) -> Result<Self> {
        let mut ran = Vec::new();
        let mut stage = recording(&mut ran, on_stage);
        let (aero, steady, structure) = build_all(case, &mut stage)?;
        drop(stage);
        Ok(Model { case: case.clone(), aero, steady, structure, ran, flap_steady: std::sync::OnceLock::new() })
    }

    /// Makes this the model of `case`, redoing only what the changed fields need: the
    /// geometry and the aerodynamic numerics rebuild everything, the structure (Table 1,
    /// n_q, n_e) the beam and the coupling, the speeds nothing before the sweep. Returns
    /// the stages that ran (empty when only the speeds changed, or nothing). On an error
    /// the model is unchanged.
    pub fn update(&mut self, case: &Case, on_stage: &mut dyn FnMut(&str)) -> Result<Vec<String>> {
        let mut ran = Vec::new();
        let mut stage = recording(&mut ran, on_stage);
        match rebuilds_between(self.case.config(), case.config()) {
            Some(Rebuilds::Aerodynamics) => {
                let (aero, steady, structure) = build_all(case, &mut stage)?;
                self.aero = aero;
                self.steady = steady;
                self.structure = structure;
                self.flap_steady = std::sync::OnceLock::new();
            }
            Some(Rebuilds::Structure) => {
                self.structure = Structure::new(&self.aero, &self.steady, case, &mut stage)?;
                let (old, new) = (self.case.config(), case.config());
                if old.a != new.a || old.flap.is_free() != new.flap.is_free() {
                    self.flap_steady = std::sync::OnceLock::new();
                }
            }
            Some(Rebuilds::Sweep) | None => {}
        }
        drop(stage);
        self.case = case.clone();
        self.ran = ran.clone();
        Ok(ran)
    }

    /// The case the model is of.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The configuration the model is of.
    pub fn config(&self) -> &Config {
        self.case.config()
    }

    /// The stages the last [`Model::build`] or [`Model::update`] ran.
    pub fn stages_run(&self) -> &[String] {
        &self.ran
    }

    /// The aerodynamic model.
    pub fn aero(&self) -> &AeroModel {
        &self.aero
    }

    /// The structural modes.
    pub fn modes(&self) -> &StructuralModes {
        &self.structure.modes
    }

    /// The aeroelastic state space: the open-loop plant (with a feedback law,
    /// [`Model::closed_loop`] is the closed one).
    pub fn system(&self) -> &AeroelasticModel {
        &self.structure.system
    }

    /// The open-loop plant as exported: [`Model::system`] with a lagged actuator's
    /// states, through which the flap command acts (the system itself where the
    /// actuator is ideal, or there is no free flap).
    pub fn plant(&self) -> &AeroelasticModel {
        self.structure.plant.as_ref().unwrap_or(&self.structure.system)
    }

    /// The system with the configuration's feedback law closed through its flap: what
    /// the sweep is of, where there is one ([`Model::system`] is then the open-loop plant).
    pub fn closed_loop(&self) -> Option<&AeroelasticModel> {
        self.structure.closed.as_ref()
    }

    /// The stability sweep over the configuration's speeds (stage `sweep`): the same
    /// result as [`crate::analysis::flutter`]. The flutter point is the full-order
    /// model's, found from the ROM's crossing ([`Model::full_order_flutter`]; the
    /// crossing is kept in its `rom_speed`), where Newton's method converges.
    pub fn analyze(&self, keep_roots: bool, on_stage: &mut dyn FnMut(&str)) -> Result<FlutterResult> {
        on_stage("sweep");
        let s = &self.structure;
        let speeds = self.case.config().speeds.values();
        // With a feedback law the sweep is the closed loop's, and the open loop's flutter
        // point and divergence are reported beside it.
        let (system, loop_closed) = match &s.closed {
            Some(closed) => (closed, true),
            None => (&s.system, false),
        };
        let mut sweep = crate::aeroelastic::flutter::sweep(system, &speeds, keep_roots)?;
        if let Some(f) = sweep.flutter.as_mut() {
            self.refine(f, loop_closed);
        }
        let open_loop = match loop_closed {
            true => {
                let open = crate::aeroelastic::flutter::sweep(&s.system, &speeds, false)?;
                let mut flutter = open.flutter;
                if let Some(f) = flutter.as_mut() {
                    self.refine(f, false);
                }
                Some(OpenLoop { flutter, divergence: s.system.divergence_speed(), branches: open.branches })
            }
            false => None,
        };
        let mut flap = self.flap_derivatives().and_then(|d| crate::aeroelastic::control::FlapSummary::of(d, &s.modes));
        // The flap's reach into the open-loop plant's branches at its flutter crossing.
        let plant_flutter = match &open_loop {
            Some(o) => o.flutter.as_ref(),
            None => sweep.flutter.as_ref(),
        };
        if let (Some(summary), Some(f)) = (flap.as_mut(), plant_flutter) {
            let u = f.rom_speed.unwrap_or(f.speed);
            let roots = crate::aeroelastic::flutter::branch_roots_at(&s.system, &speeds, u)?;
            if let Some(reach) = crate::aeroelastic::control::reach(&s.system, &s.modes, u, &roots) {
                (summary.reach, summary.reach_speed) = (reach, Some(u));
            }
        }
        Ok(FlutterResult {
            frequencies: self.structure.modes.frequencies.clone(),
            mass_shares: self.structure.modes.mass_shares(),
            sweep,
            open_loop,
            divergence: system.divergence_speed(),
            panels: (self.aero.mesh.body_panels(), self.aero.mesh.wake_panels()),
            aero_states: system.na(),
            flap,
        })
    }

    /// A free flap's steady derivatives ([`crate::aeroelastic::control::derivatives`]),
    /// computed the first time they are asked for and kept until the aerodynamics, the
    /// elastic axis or the flap's freedom change.
    fn flap_derivatives(&self) -> Option<crate::aeroelastic::control::FlapDerivatives> {
        *self.flap_steady.get_or_init(|| {
            let flap = self.structure.modes.beam.flap.as_ref()?;
            Some(crate::aeroelastic::control::derivatives(&self.aero, flap, 1.0 + self.case.config().a))
        })
    }

    /// The frequency responses of the swept system (the closed loop's where there is
    /// one, [`crate::aeroelastic::response`]): built the first time, then kept until the
    /// structure changes.
    pub fn response_model(&self) -> &crate::aeroelastic::response::ResponseModel {
        let s = &self.structure;
        s.response.get_or_init(|| {
            crate::aeroelastic::response::ResponseModel::new(
                &self.aero,
                &self.steady.kutta_wake,
                &s.coupling,
                &s.loads,
                self.swept(),
                &s.modes,
                1.0 + self.case.config().a,
            )
        })
    }

    /// The modes' coupling to the panels.
    pub fn coupling(&self) -> &Coupling {
        &self.structure.coupling
    }

    /// The gust's rows on the exported system's delay chain
    /// ([`crate::aeroelastic::gust_input`]): built the first time, then kept until the
    /// structure changes.
    pub fn gust_input(&self) -> &crate::aeroelastic::gust_input::GustInput {
        let s = &self.structure;
        s.gust_input.get_or_init(|| crate::aeroelastic::gust_input::GustInput::new(&self.aero, &s.coupling, None))
    }

    /// The full-order model's flutter point nearest the ROM's crossing `point`
    /// ([`crate::aeroelastic::harmonic`]): its speed and frequency, `None` where Newton's
    /// method does not converge near it.
    pub fn full_order_flutter(&self, point: &crate::aeroelastic::FlutterPoint) -> Option<(f64, f64)> {
        self.full_order_of(point, self.structure.closed.is_some())
    }

    /// A crossing's full-order flutter point in place (the crossing kept in its
    /// `rom_speed`), where Newton's method converges near it.
    fn refine(&self, f: &mut crate::aeroelastic::FlutterPoint, loop_closed: bool) {
        if let Some((speed, frequency)) = self.full_order_of(f, loop_closed) {
            (f.rom_speed, f.rom_frequency) = (Some(f.speed), Some(f.frequency));
            (f.speed, f.frequency, f.reduced_frequency) = (speed, frequency, frequency / speed);
        }
    }

    /// [`Model::full_order_flutter`] of the closed loop or of the open one.
    fn full_order_of(&self, point: &crate::aeroelastic::FlutterPoint, loop_closed: bool) -> Option<(f64, f64)> {
        let s = &self.structure;
        let (cache, system) = match (&s.closed, loop_closed) {
            (Some(closed), true) => (&s.harmonic_closed, closed),
            _ => (&s.harmonic, &s.system),
        };
        let h = cache.get_or_init(|| {
            crate::aeroelastic::harmonic::HarmonicFlutter::new(
                &self.aero,
                &self.steady.kutta_wake,
                &s.coupling,
                &s.loads,
                system,
            )
        });
        let speeds = &self.case.config().speeds;
        crate::aeroelastic::harmonic::full_order_flutter(h, point.speed, point.frequency, [speeds.min, speeds.max])
    }

    /// The branches' roots at speed `u` > 0, followed from U ≈ 0 over the
    /// configuration's speeds as the sweep follows them (λ/ω_θ; entry b is mode b + 1).
    pub fn branch_roots(&self, u: f64) -> Result<Vec<c64>> {
        crate::aeroelastic::flutter::branch_roots_at(self.swept(), &self.case.config().speeds.values(), u)
    }

    /// The system the sweep is of: the closed loop where there is one, else the plant.
    fn swept(&self) -> &AeroelasticModel {
        self.structure.closed.as_ref().unwrap_or(&self.structure.system)
    }

    /// The root of `branch` (its in-vacuo mode, 1 = the lowest) at speed `u`: its
    /// eigenvalue, the motion of the wing and the unsteady pressure
    /// ([`crate::aeroelastic::mode_shape`]); at `u` = 0 the in-vacuo mode. `station`
    /// is the span station of the section reported beside the tip, as a fraction of
    /// the beam from root (0) to tip (1, the default).
    pub fn root(&self, u: f64, branch: usize, station: Option<f64>) -> Result<RootMode> {
        let s = &self.structure;
        let (nq, na) = (s.modes.count(), s.system.na());
        if branch < 1 || branch > nq {
            return Err(Error::invalid("branch", branch, format!("a branch in [1, {nq}] (struct_modes)")));
        }
        let eta = station.unwrap_or(1.0);
        if !(eta.is_finite() && (0.0..=1.0).contains(&eta)) {
            return Err(Error::invalid("station", crate::error::short(eta), "a fraction of the span in [0, 1]"));
        }
        if !(u.is_finite() && (0.0..=1000.0).contains(&u)) {
            return Err(Error::invalid("speed", crate::error::short(u), "a speed U/(bω_θ) in [0, 1000]"));
        }
        let (lambda, x) = if u == 0.0 {
            // In vacuo: q = e_b, q̇ = iω_b q, no aerodynamic state.
            let w = s.modes.frequencies[branch - 1];
            let lambda = c64::new(0.0, w);
            let mut x = vec![c64::new(0.0, 0.0); 2 * nq + na];
            x[branch - 1] = lambda;
            x[nq + branch - 1] = c64::new(1.0, 0.0);
            (lambda, x)
        } else {
            let tracked = self.branch_roots(u)?[branch - 1];
            let a = self.swept().state_matrix(u);
            let e = a.eigen().map_err(|e| Error::Numerical { what: format!("eigenvalues at U = {u}: {e:?}") })?;
            let vals = e.S().column_vector();
            let j = (0..a.nrows())
                .min_by(|&i, &k| (vals[i] - tracked).norm().total_cmp(&(vals[k] - tracked).norm()))
                .ok_or_else(|| Error::Numerical { what: "no eigenvalues".into() })?;
            // [q̇, q, c]: an actuator's states, last, are not the wing's motion.
            (vals[j], (0..2 * nq + na).map(|i| e.U()[(i, j)]).collect())
        };
        let beam = &s.modes.beam;
        let ctx = RootContext {
            aero: &self.aero,
            modes: &s.modes,
            coupling: &s.coupling,
            loads: &s.loads,
            x_ea: 1.0 + self.case.config().a,
        };
        Ok(root_mode(&ctx, u, branch, lambda, &x, beam.root + eta * beam.length))
    }

    /// The free response at a speed from a disturbance of the wing
    /// ([`crate::aeroelastic::time_response`]): exact samples of e^{At} q̄(0).
    pub fn time_response(&self, spec: &TimeResponseSpec) -> std::result::Result<TimeResponse, Vec<Error>> {
        let initial = spec.check()?;
        let s = &self.structure;
        let nq = s.modes.count();
        let q0 = initial.coordinates(&s.modes, &s.system.ks, spec.amplitude).map_err(|e| vec![e])?;
        let system = self.swept();
        let mut x0 = vec![0.0; system.states()];
        x0[nq..2 * nq].copy_from_slice(&q0);
        let a = system.state_matrix(spec.speed);
        let dt = 2.0 * std::f64::consts::PI / spec.samples_per_period as f64;
        let xs = free_response(&a, &x0, dt, spec.steps()).map_err(|e| vec![e])?;
        let shapes: Vec<_> = (0..nq).map(|i| s.modes.at(i, s.modes.beam.length)).collect();
        let coordinates: Vec<Vec<f64>> = xs.iter().map(|x| x[nq..2 * nq].to_vec()).collect();
        let along = |f: &dyn Fn(usize) -> f64| -> Vec<f64> {
            coordinates.iter().map(|q| q.iter().enumerate().map(|(i, qi)| qi * f(i)).sum()).collect()
        };
        let tip_deflection = along(&|i| shapes[i].w);
        let tip_twist = along(&|i| shapes[i].theta);
        if tip_deflection.iter().chain(&tip_twist).any(|v| !v.is_finite()) {
            return Err(vec![Error::invalid(
                "duration",
                crate::error::short(spec.duration),
                "a shorter response: this one grows past floating point",
            )]);
        }
        let roots = self.branch_roots(spec.speed).map_err(|e| vec![e])?;
        let (b, lambda) = roots
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.re.total_cmp(&b.1.re))
            .map(|(b, l)| (b + 1, *l))
            .ok_or_else(|| vec![Error::Numerical { what: "no structural branch".into() }])?;
        Ok(TimeResponse {
            speed: spec.speed,
            initial: initial.name(),
            amplitude: spec.amplitude,
            time: (0..xs.len()).map(|k| k as f64 / spec.samples_per_period as f64).collect(),
            tip_deflection,
            tip_twist,
            coordinates,
            eigenvalue: [lambda.re, lambda.im],
            branch: b,
        })
    }
}
