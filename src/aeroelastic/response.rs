//! Frequency responses of the wing to a vertical gust and to its flap's command, from
//! the full-order aerodynamics (docs/method.md §3.12).
//!
//! A harmonic input at ω = kU (b = 1) moves the structure by F(U, ω) q̂ = Ξ̂, F the
//! full-order flutter matrix of [`crate::aeroelastic::harmonic`] (with a closed loop's
//! a(iω)(K_fb + iω C_fb), §3.10) and Ξ̂ the input's generalised force:
//!
//! - a gust w_g(t − (x − x₀)/U) ẑ, its front at x₀ (the root's leading edge) at t = 0:
//!   Ξ̂ = ρU² R ½C_p,g ŵ_g/U with ½C_p,g = −(O + ik) T(k) G + ½ΔC_p,g, the normal-wash
//!   G_j = −ẑ·n_j e^{−ik(x_j − x₀)} and ½ΔC_p,g = −(V̂_s·ẑ) e^{−ik(x_j − x₀)} (exact in the
//!   convection: every panel's delay is its phase);
//! - the flap command β̂_c: Ξ̂ = K_β φ_β a(iω) β̂_c.
//!
//! Each output is then a sum over q̂ and the input: the tip's deflection, twist and
//! acceleration from the mode shapes; the wing's C_L and C_m from load rows (the
//! work-conjugates of a rigid plunge and pitch); the root's shear, bending moment and
//! torque by force summation, the air's load on the wing's panels (rows of the rigid
//! motions of the clamped root section) plus the structure's inertia, ω² rᵀMΦ q̂
//! ([`StructuralModes::rigid_participation`]); and with a free flap its angle and the
//! hinge moment the actuator holds, K_β(β_a − β).
//!
//! Contract: [`ResponseModel::at`] takes U > 0 and k ≥ 0 (finite; k = 0 is the static response) and returns every
//! output of [`ResponseModel::outputs`] per unit input (w_g in bω_θ, β_c in rad); near a
//! flutter point F is nearly singular and the gains grow without bound, as they should.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use serde::{Deserialize, Serialize};

use crate::aero::model::AeroModel;
use crate::aero::motion::Motion;
use crate::aeroelastic::coupling::Coupling;
use crate::aeroelastic::harmonic::HarmonicFlutter;
use crate::aeroelastic::state_space::{AeroelasticMatrices, PanelLoads};
use crate::geometry::{Component, Vec3, CHORD};
use crate::structure::beam::StructuralModes;

/// What drives the wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ResponseInput {
    /// A vertical gust, w_g in bω_θ (up).
    Gust,
    /// The flap's command β_c in rad (trailing edge down).
    FlapCommand,
}

impl ResponseInput {
    /// Its name in the outputs and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ResponseInput::Gust => "gust",
            ResponseInput::FlapCommand => "flap_command",
        }
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            ResponseInput::Gust => "b*omega_theta",
            ResponseInput::FlapCommand => "rad",
        }
    }
}

/// An output's kind of unit: Table 1's (b = ρ = ω_θ = 1) and the SI one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// A coefficient or an angle: the same in both.
    Plain(&'static str),
    /// A force, ρb⁴ω_θ² (N).
    Force,
    /// A moment, ρb⁵ω_θ² (N·m).
    Moment,
    /// A length, b (m).
    Length,
    /// An acceleration, bω_θ² (m/s²).
    Acceleration,
}

impl Unit {
    /// The Table 1 unit.
    pub fn name(self) -> &'static str {
        match self {
            Unit::Plain(u) => u,
            Unit::Force => "rho*b^4*omega_theta^2",
            Unit::Moment => "rho*b^5*omega_theta^2",
            Unit::Length => "b",
            Unit::Acceleration => "b*omega_theta^2",
        }
    }

    /// The SI unit and the factor from Table 1's unit to it for the reference `r`.
    pub fn si(self, r: &crate::structure::air::SiReference) -> (&'static str, f64) {
        let (b, w, rho) = (r.semichord, r.omega_theta, r.density);
        match self {
            Unit::Plain(u) => (u, 1.0),
            Unit::Force => ("N", rho * b.powi(4) * w * w),
            Unit::Moment => ("N*m", rho * b.powi(5) * w * w),
            Unit::Length => ("m", b),
            Unit::Acceleration => ("m/s^2", b * w * w),
        }
    }
}

/// One output: its name and unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Output {
    /// The name.
    pub name: &'static str,
    /// The unit.
    pub unit: Unit,
}

/// The outputs of every wing, in order; a free flap adds [`FLAP_OUTPUTS`].
pub const OUTPUTS: [Output; 8] = [
    Output { name: "lift_coefficient", unit: Unit::Plain("-") },
    Output { name: "moment_coefficient", unit: Unit::Plain("-") },
    Output { name: "root_shear", unit: Unit::Force },
    Output { name: "root_bending_moment", unit: Unit::Moment },
    Output { name: "root_torque", unit: Unit::Moment },
    Output { name: "tip_deflection", unit: Unit::Length },
    Output { name: "tip_twist", unit: Unit::Plain("rad") },
    Output { name: "tip_acceleration", unit: Unit::Acceleration },
];

/// A free flap's outputs.
pub const FLAP_OUTPUTS: [Output; 2] =
    [Output { name: "flap_angle", unit: Unit::Plain("rad") }, Output { name: "hinge_moment", unit: Unit::Moment }];

/// An output's SI unit and the factor that takes its values there (a response per unit
/// input: per m/s of gust, per rad of command).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SiScale {
    /// The SI unit.
    pub unit: String,
    /// The factor.
    pub factor: f64,
}

/// Each output's SI unit and factor for the reference `r`: what a gust's record, a tuned
/// sweep and turbulence's statistics carry beside their outputs.
pub fn si_scales(outputs: &[Output], r: &crate::structure::air::SiReference) -> Vec<SiScale> {
    outputs
        .iter()
        .map(|o| {
            let (unit, factor) = o.unit.si(r);
            SiScale { unit: unit.to_string(), factor }
        })
        .collect()
}

/// The time scale 1/ω_θ in s and the speed scale bω_θ in m/s of the reference `r`.
pub fn record_scales(r: &crate::structure::air::SiReference) -> [f64; 2] {
    [1.0 / r.omega_theta, r.speed_scale()]
}

/// The load rows after the modes': C_L's plunge, C_m's pitch, and the root's shear,
/// bending and torque.
const LOAD_ROWS: usize = 5;

/// The frequency responses of one model (module docs): built once, asked at any (U, k).
pub struct ResponseModel {
    harmonic: HarmonicFlutter,
    /// w(L), θ(L) of every mode.
    tip: Vec<(f64, f64)>,
    /// rᵀ M φ_i: [shear, bending, torque] of every mode.
    inertia: Vec<[f64; 3]>,
    /// K_β φ_β,i of every mode (empty without a free flap), and K_β.
    flap_force: Vec<f64>,
    flap_rotation: Vec<f64>,
    hinge_stiffness: f64,
    /// The closed loop's law, for the command it adds and the actuator.
    feedback: Option<crate::aeroelastic::state_space::StructuralFeedback>,
    /// S_ref of the coefficients.
    area: f64,
    /// The beam's (exposed semispan's) length, b.
    semispan: f64,
    /// The highest in-vacuo frequency, ω/ω_θ.
    top: f64,
    /// The wake rows' length δ = UΔt of the discrete-time wake (b).
    delta: f64,
}

/// A rigid motion of the wing's panels (the body's held): e_θ = `rotation`,
/// e_r = `rotation` × (r − `about`) + `translation`.
fn rigid(aero: &AeroModel, rotation: Vec3, about: Vec3, translation: Vec3, body_too: bool) -> Motion {
    let mesh = &aero.mesh;
    let (displacement, rotations) = mesh.panels[..mesh.body_panels()]
        .iter()
        .zip(&mesh.components)
        .map(|(p, c)| {
            if *c == Component::Body && !body_too {
                (Vec3::zeros(), Vec3::zeros())
            } else {
                (rotation.cross(&(p.centroid - about)) + translation, rotation)
            }
        })
        .unzip();
    Motion { displacement, rotation: rotations }
}

impl ResponseModel {
    /// The responses of `system` (the swept one: a closed loop's where there is one)
    /// with its aerodynamics, Kutta rows, coupling, panel loads and modes; the elastic
    /// axis at x = `x_ea` at the root.
    pub fn new(
        aero: &AeroModel,
        kutta: &Mat<f64>,
        coupling: &Coupling,
        loads: &PanelLoads,
        system: &AeroelasticMatrices,
        modes: &StructuralModes,
        x_ea: f64,
    ) -> Self {
        let beam = &modes.beam;
        let (es, en) = beam.axes();
        let (es, en) = (Vec3::new(es[0], es[1], es[2]), Vec3::new(en[0], en[1], en[2]));
        let root = Vec3::new(x_ea, beam.root, 0.0);
        let zero = Vec3::zeros();
        let motions = vec![
            // C_L: the whole configuration's lift; C_m: its pitching moment about the root's
            // elastic axis, nose up.
            rigid(aero, zero, zero, Vec3::z(), true),
            rigid(aero, Vec3::y(), root, zero, true),
            // The root section's rigid motions: the wing's panels only.
            rigid(aero, zero, zero, Vec3::z(), false),
            rigid(aero, en, root, zero, false),
            rigid(aero, es, root, zero, false),
        ];
        let rows = Coupling::of_motions(&aero.mesh, motions).s;
        debug_assert_eq!(rows.nrows(), LOAD_ROWS);
        let harmonic = HarmonicFlutter::with_outputs(aero, kutta, coupling, loads, system, &rows, 0.0);
        let nq = modes.count();
        let flap = modes.beam.flap.is_some();
        ResponseModel {
            harmonic,
            tip: (0..nq).map(|i| modes.at(i, beam.length)).map(|s| (s.w, s.theta)).collect(),
            inertia: (0..nq).map(|i| modes.rigid_participation(i)).collect(),
            flap_force: crate::aeroelastic::export::flap_input(modes).unwrap_or_default(),
            flap_rotation: if flap { (0..nq).map(|i| modes.flap_rotation(i)).collect() } else { Vec::new() },
            hinge_stiffness: beam.hinge_stiffness(),
            feedback: system.feedback.clone(),
            area: aero.mesh.reference_area,
            semispan: beam.length,
            top: modes.frequencies.iter().copied().fold(0.0, f64::max),
            delta: aero.delta,
        }
    }

    /// The outputs, in the order [`ResponseModel::at`] gives them.
    pub fn outputs(&self) -> Vec<Output> {
        let mut out = OUTPUTS.to_vec();
        if !self.flap_rotation.is_empty() {
            out.extend(FLAP_OUTPUTS);
        }
        out
    }

    /// The wing's mean chord c̄ = S/s (b): its reference area over its exposed semispan.
    pub fn mean_chord(&self) -> f64 {
        self.area / self.semispan
    }

    /// The highest in-vacuo frequency ω/ω_θ of the modes kept: the highest the
    /// structure's response carries.
    pub fn highest_frequency(&self) -> f64 {
        self.top
    }

    /// The discrete-time wake's time step at speed U, δ/U: above its Nyquist frequency
    /// (k δ > π) the wake's response is an alias, so no history is sampled finer.
    pub fn time_step(&self, u: f64) -> f64 {
        self.delta / u
    }

    /// Whether `input` can drive this wing (a flap command needs a free flap).
    pub fn has(&self, input: ResponseInput) -> bool {
        input == ResponseInput::Gust || !self.flap_rotation.is_empty()
    }

    /// Every output per unit `input` at speed `u` and reduced frequency `k`; with
    /// `held` the structure is held (q̂ = 0: the loads of the input alone).
    pub fn at(&self, input: ResponseInput, u: f64, k: f64, held: bool) -> Vec<c64> {
        let h = &self.harmonic;
        let nq = self.tip.len();
        let g = h.generalised(k);
        let omega = k * u;
        let p = c64::new(0.0, omega);
        let rho = h.rho();
        let zero = c64::new(0.0, 0.0);
        let lag = self.feedback.as_ref().map_or(c64::new(1.0, 0.0), |f| f.actuator.response(p));
        // The input's generalised force on every load row, and the command it is.
        let (input_rows, command): (Vec<c64>, c64) = match input {
            ResponseInput::Gust => {
                let gust = g.gust.as_ref().expect("a response model has its gust rows");
                (gust.iter().map(|v| v * (rho * u)).collect(), zero)
            }
            ResponseInput::FlapCommand => {
                let mut rows = vec![zero; h.load_rows()];
                for (i, f) in self.flap_force.iter().enumerate() {
                    rows[i] = lag * *f;
                }
                (rows, c64::new(1.0, 0.0))
            }
        };
        let q: Vec<c64> = if held {
            vec![zero; nq]
        } else {
            let f = h.flutter_matrix(&g, u, k);
            let rhs = Mat::from_fn(nq, 1, |i, _| input_rows[i]);
            let x = f.partial_piv_lu().solve(&rhs);
            (0..nq).map(|i| x[(i, 0)]).collect()
        };
        let load = |row: usize| input_rows[nq + row] + h.motion_load(&g, u, k, nq + row, &q);
        let dynamic = 0.5 * rho * u * u;
        let inertia = |part: usize| -> c64 { (0..nq).map(|i| q[i] * (omega * omega * self.inertia[i][part])).sum() };
        let tip = |f: &dyn Fn(&(f64, f64)) -> f64| -> c64 { (0..nq).map(|i| q[i] * f(&self.tip[i])).sum() };
        let deflection = tip(&|t| t.0);
        let mut out = vec![
            load(0) / (dynamic * self.area),
            load(1) / (dynamic * self.area * CHORD),
            load(2) + inertia(0),
            load(3) + inertia(1),
            load(4) + inertia(2),
            deflection,
            tip(&|t| t.1),
            -omega * omega * deflection,
        ];
        if !self.flap_rotation.is_empty() {
            let beta: c64 = (0..nq).map(|i| q[i] * self.flap_rotation[i]).sum();
            // The loop's own command: β_c = g_pᵀ q̂ + iω g_rᵀ q̂ with a law.
            let law: c64 = self
                .feedback
                .as_ref()
                .map_or(zero, |f| (0..nq).map(|j| q[j] * (c64::new(f.position[j], 0.0) + p * f.rate[j])).sum());
            out.push(beta);
            out.push((lag * (command + law) - beta) * self.hinge_stiffness);
        }
        out
    }
}

/// A frequency response as the faces give it: per output its complex value over k.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrequencyResponse {
    /// U/(bω_θ).
    pub speed: f64,
    /// The input's name (`gust`, `flap_command`).
    pub input: String,
    /// The input's unit.
    pub input_unit: String,
    /// Whether the structure was held (the input's loads alone).
    pub held: bool,
    /// The reduced frequencies k = ωb/U.
    pub k: Vec<f64>,
    /// ω/ω_θ = kU.
    pub omega: Vec<f64>,
    /// One per output.
    pub outputs: Vec<ResponseChannel>,
}

/// One output's response.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResponseChannel {
    /// Its name.
    pub name: String,
    /// Its unit (per unit input).
    pub unit: String,
    /// With an SI reference: its SI unit per the input's, and the factor to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<SiScale>,
    /// The real part per unit input at each k.
    pub re: Vec<f64>,
    /// The imaginary part.
    pub im: Vec<f64>,
    /// |·|.
    pub gain: Vec<f64>,
    /// The phase, degrees in (−180, 180].
    pub phase: Vec<f64>,
}

impl FrequencyResponse {
    /// The same with each output's SI scale for the reference `r`: per m/s of gust
    /// (÷ bω_θ), per rad of command.
    pub fn with_si(mut self, outputs: &[Output], r: &crate::structure::air::SiReference) -> Self {
        let per = if self.input == ResponseInput::Gust.name() { r.speed_scale() } else { 1.0 };
        let input = if self.input == ResponseInput::Gust.name() { "m/s" } else { "rad" };
        for (c, o) in self.outputs.iter_mut().zip(outputs) {
            let (unit, factor) = o.unit.si(r);
            c.si = Some(SiScale { unit: format!("{unit} per {input}"), factor: factor / per });
        }
        self
    }
}

impl ResponseModel {
    /// The response to `input` at speed `u` over the reduced frequencies `ks`.
    pub fn response(&self, input: ResponseInput, u: f64, ks: &[f64], held: bool) -> FrequencyResponse {
        let values: Vec<Vec<c64>> = ks.iter().map(|&k| self.at(input, u, k, held)).collect();
        let outputs = self
            .outputs()
            .iter()
            .enumerate()
            .map(|(o, out)| {
                let z: Vec<c64> = values.iter().map(|v| v[o]).collect();
                ResponseChannel {
                    name: out.name.to_string(),
                    unit: out.unit.name().to_string(),
                    si: None,
                    re: z.iter().map(|v| v.re).collect(),
                    im: z.iter().map(|v| v.im).collect(),
                    gain: z.iter().map(|v| v.norm()).collect(),
                    phase: z.iter().map(|v| v.im.atan2(v.re).to_degrees()).collect(),
                }
            })
            .collect();
        FrequencyResponse {
            speed: u,
            input: input.name().to_string(),
            input_unit: input.unit().to_string(),
            held,
            k: ks.to_vec(),
            omega: ks.iter().map(|k| k * u).collect(),
            outputs,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_si_factors_are_table_1_s_units() {
        // b = 0.5 m, ω_θ = 20 rad/s, ρ = 0.9 kg/m³: a force unit ρb⁴ω_θ² = 22.5 N, a
        // moment 11.25 N·m, a length 0.5 m, an acceleration bω_θ² = 200 m/s².
        let r =
            crate::structure::air::SiReference { semichord: 0.5, omega_theta: 20.0, density: 0.9, atmosphere: None };
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12 * b;
        assert!(close(Unit::Force.si(&r).1, 22.5) && Unit::Force.si(&r).0 == "N");
        assert!(close(Unit::Moment.si(&r).1, 11.25));
        assert!(close(Unit::Length.si(&r).1, 0.5));
        assert!(close(Unit::Acceleration.si(&r).1, 200.0));
        assert_eq!(Unit::Plain("rad").si(&r), ("rad", 1.0));
        // A gust response per m/s: ÷ bω_θ = 10 m/s.
        let f = FrequencyResponse {
            speed: 1.0,
            input: "gust".into(),
            input_unit: "b*omega_theta".into(),
            held: true,
            k: vec![0.1],
            omega: vec![0.1],
            outputs: vec![ResponseChannel {
                name: "root_shear".into(),
                unit: "rho*b^4*omega_theta^2".into(),
                si: None,
                re: vec![1.0],
                im: vec![0.0],
                gain: vec![1.0],
                phase: vec![0.0],
            }],
        }
        .with_si(&[OUTPUTS[2]], &r);
        let si = f.outputs[0].si.as_ref().unwrap();
        assert!(close(si.factor, 2.25) && si.unit == "N per m/s", "{si:?}");
    }
}
