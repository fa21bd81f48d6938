//! The aeroelastic ROM as a linear time-invariant system at one speed, for control and
//! aeroservoelastic work (docs/method.md §3.10):
//!
//! ```text
//! q̄̇ = A q̄ + B u,   y = C q̄ + D u,   q̄ = [q̇; q; c]
//! ```
//!
//! * A = −P⁻¹R (Eq. 33), the very matrix the sweep takes the roots of
//!   ([`AeroelasticModel::state_matrix`]);
//! * the inputs u are modal forces: a generalised force u_i on mode i enters the
//!   structural equations as M_s q̈ + C_s q̇ + K_s q = Ξ + u, so that with the rows of P
//!   in their order [structure; aerodynamics; q̇ = q̇], P q̄̇ + R q̄ = E u with
//!   E = [I; 0; 0] (n × n_q) and B = P⁻¹E;
//! * with a free flap one more input, the flap command β_c: the hinge spring K_β holds
//!   the flap toward β_c (the actuator as a servo of stiffness K_β, ω_β its bandwidth),
//!   so β_c loads mode i with K_β φ_β,i β_c, a column of E ([`flap_input`]);
//! * the outputs are the tip deflection w(L) and twist θ(L) (from the beam's mode
//!   shapes at the tip, [`StructuralModes::at`]) and the generalised coordinates q:
//!   C = [[0, w_i(L), 0], [0, θ_i(L), 0], [0, I, 0]], D = 0; with a free flap also its
//!   angle β = φ_β q and its hinge moment K_β(β_c − β), the one entry of D.
//!
//! The speed-dependent form: P(U) = P₀ + U P₁ and R(U) = R₀ + U R₁ + U² R₂ (the blocks
//! of Eq. 33 are polynomial in U), so A(U) = −(P₀ + U P₁)⁻¹(R₀ + U R₁ + U² R₂) and
//! B(U) = (P₀ + U P₁)⁻¹E rebuild the system at any speed from seven constant matrices.
//!
//! Units are the model's (b = 1, ρ = 1, ω_θ = 1, docs/method.md §2): time in 1/ω_θ,
//! U in bω_θ, w in b, θ in rad; q are the coordinates of the mass-normalised modes
//! (M_s = I) and u their generalised forces. The steady load U²f of a cambered or
//! inclined wing (Eq. 33's Q) is a constant input, not part of the system.

use faer::linalg::solvers::Solve;
use faer::Mat;
use serde::{Deserialize, Serialize};

use crate::aeroelastic::state_space::AeroelasticModel;
use crate::error::{short, Error, Result};
use crate::structure::beam::StructuralModes;

/// The highest speed exported, bω_θ: the sweep's range ([`crate::config::SpeedRange`]).
pub const MAX_SPEED: f64 = 1000.0;

/// The seven constant matrices of the speed-dependent form (rows of arrays, row order
/// [structure; aerodynamics; q̇ = q̇], columns the states).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedForm {
    /// P₀: P = P₀ + U P₁.
    #[serde(rename = "P0")]
    pub p0: Vec<Vec<f64>>,
    /// P₁.
    #[serde(rename = "P1")]
    pub p1: Vec<Vec<f64>>,
    /// R₀: R = R₀ + U R₁ + U² R₂.
    #[serde(rename = "R0")]
    pub r0: Vec<Vec<f64>>,
    /// R₁.
    #[serde(rename = "R1")]
    pub r1: Vec<Vec<f64>>,
    /// R₂.
    #[serde(rename = "R2")]
    pub r2: Vec<Vec<f64>>,
    /// E = [I; 0; 0] (and a free flap's command column): where the inputs enter,
    /// P q̄̇ + R q̄ = E u.
    #[serde(rename = "E")]
    pub e: Vec<Vec<f64>>,
    /// E₁ with a gust input: where the inputs enter is then E + U E₁ (the gust's
    /// stiffness and its delay chain scale with U). Absent without a gust.
    #[serde(rename = "E1", default, skip_serializing_if = "Option::is_none")]
    pub e1: Option<Vec<Vec<f64>>>,
}

/// The system at one speed, with named states, inputs and outputs (matrices as arrays
/// of rows).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateSpace {
    /// U/(bω_θ).
    pub speed: f64,
    /// What the numbers are in, in words.
    pub units: String,
    /// State names: `qdot_i`, `q_i` (i = 1…n_q, the in-vacuo modes from the lowest),
    /// `c_j` (j = 1…n_a, the aerodynamic states in the ROM's real form).
    pub states: Vec<String>,
    /// Input names: `Q_i`, the generalised force on mode i; `flap_command` with a free flap.
    pub inputs: Vec<String>,
    /// Output names: `tip_deflection` (b, up), `tip_twist` (rad, nose-up), `q_i`; with a
    /// free flap `flap_angle` (rad, trailing edge down) and `hinge_moment`.
    pub outputs: Vec<String>,
    /// A = −P⁻¹R.
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    /// B = P⁻¹E.
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    /// C: the outputs from the states.
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    /// D: zero but for the hinge moment's K_β on the flap command.
    #[serde(rename = "D")]
    pub d: Vec<Vec<f64>>,
    /// The form that rebuilds A and B at any speed.
    pub speed_form: SpeedForm,
    /// A feedback law's gains over the outputs, β_c = K y (`feedback`'s): the closed
    /// loop is A + b K C with b the flap command's column of B (D is zero on the outputs
    /// it reads). Absent without a free flap or with every gain 0.
    #[serde(rename = "K", default, skip_serializing_if = "Option::is_none")]
    pub feedback: Option<Vec<f64>>,
}

/// The error of an exported speed outside (0, [`MAX_SPEED`]].
pub fn check_speed(speed: f64) -> Result<()> {
    if speed.is_finite() && speed > 0.0 && speed <= MAX_SPEED {
        Ok(())
    } else {
        Err(Error::invalid("speed", short(speed), "a finite speed U/(bω_θ) in (0, 1000]"))
    }
}

fn rows(m: &Mat<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

/// P₀, P₁, R₀, R₁, R₂ and E of the speed-dependent form, in the row order of
/// [`AeroelasticModel::p_r`]: structure (n_q rows), aerodynamics (n_a), q̇ = q̇ (n_q).
pub fn speed_form(model: &AeroelasticModel) -> [Mat<f64>; 6] {
    let (nq, na) = (model.nq(), model.na());
    let n = model.states();
    let (s, a, k, x) = (0, nq, nq + na, 2 * nq + na); // first rows of the block rows
    let (vel, pos, aer, act) = (0, nq, 2 * nq, 2 * nq + na); // first columns: q̇, q, c, x_a
    let rho = model.rho;
    let zero = || Mat::<f64>::zeros(n, n);
    let (mut p0, mut p1, mut r0, mut r1, mut r2) = (zero(), zero(), zero(), zero(), zero());
    let mut e = Mat::<f64>::zeros(n, nq);
    for i in 0..nq {
        for j in 0..nq {
            let d = if i == j { 1.0 } else { 0.0 };
            // (M_s + ρM_a) q̈ + (C_s + ρU C_a) q̇ + ρC̄_a ċ + (K_s + ρU²K_a) q + ρU K̄_a c = u
            p0[(s + i, vel + j)] = d * model.ms[i] + rho * model.ma[(i, j)];
            p0[(s + i, pos + j)] = d * model.cs[i];
            p1[(s + i, pos + j)] = rho * model.ca[(i, j)];
            r0[(s + i, pos + j)] = d * model.ks[i];
            if let Some(fb) = model.feedback.as_ref().filter(|f| f.states() == 0) {
                p0[(s + i, pos + j)] += fb.damping(i, j);
                r0[(s + i, pos + j)] += fb.stiffness(i, j);
            }
            r2[(s + i, pos + j)] = rho * model.ka[(i, j)];
        }
        for j in 0..na {
            p0[(s + i, aer + j)] = rho * model.cbar[(i, j)];
            r1[(s + i, aer + j)] = rho * model.kbar[(i, j)];
        }
        e[(s + i, i)] = 1.0;
        // q̇ = q̇: the derivative of q is the state q̇.
        p0[(k + i, pos + i)] = 1.0;
        r0[(k + i, vel + i)] = -1.0;
    }
    for r in 0..na {
        // M̂ q̈ + U Ĉ q̇ + ċ + U K̂ c = 0 (Eq. 30).
        for j in 0..nq {
            p0[(a + r, vel + j)] = model.m_hat[(r, j)];
            p1[(a + r, pos + j)] = model.c_hat[(r, j)];
        }
        p0[(a + r, aer + r)] = 1.0;
        for j in 0..na {
            r1[(a + r, aer + j)] = model.k_hat[(r, j)];
        }
    }
    if let Some(fb) = model.feedback.as_ref().filter(|f| f.states() > 0) {
        // The lagged actuator (AeroelasticModel::p_r): −f β_a on the structure's rows,
        // ẋ_a − A_a x_a − b_a (g_pᵀ q + g_rᵀ q̇) = 0 on its own.
        let (aa, b, c) = fb.actuator.realisation();
        for i in 0..nq {
            for (m, cm) in c.iter().enumerate() {
                r0[(s + i, act + m)] = -fb.force[i] * cm;
            }
        }
        for (m, bm) in b.iter().enumerate() {
            p0[(x + m, act + m)] = 1.0;
            for (l, aml) in aa[m].iter().enumerate() {
                r0[(x + m, act + l)] = -aml;
            }
            for j in 0..nq {
                r0[(x + m, pos + j)] = -bm * fb.position[j];
                r0[(x + m, vel + j)] = -bm * fb.rate[j];
            }
        }
    }
    [p0, p1, r0, r1, r2, e]
}

/// C: tip deflection, tip twist and the generalised coordinates from the states of
/// `model`, and with a free flap its angle β = Σ φ_β,i q_i, its hinge moment
/// K_β(β_a − β) (the hinge spring's: what the actuator holds; with an ideal actuator
/// β_a = β_c is in D, [`feedthrough`]; a lagged one's β_a = c_a x_a is a state) and the
/// tip's rates.
pub fn output_matrix(model: &AeroelasticModel, modes: &StructuralModes) -> Mat<f64> {
    let (nq, na) = (modes.count(), model.na());
    let tip = modes.beam.length; // the tip station along the beam
    let flap = modes.beam.flap.is_some();
    let mut c = Mat::<f64>::zeros(2 + nq + FLAP_OUTPUTS.len() * usize::from(flap), model.states());
    let kb = modes.beam.hinge_stiffness();
    for i in 0..nq {
        let s = modes.at(i, tip);
        c[(0, nq + i)] = s.w;
        c[(1, nq + i)] = s.theta;
        c[(2 + i, nq + i)] = 1.0;
        if flap {
            c[(2 + nq, nq + i)] = modes.flap_rotation(i);
            c[(3 + nq, nq + i)] = -kb * modes.flap_rotation(i);
            // The rates, from the q̇ columns: what a feedback law's rate gains see.
            c[(4 + nq, i)] = s.w;
            c[(5 + nq, i)] = s.theta;
        }
    }
    if let (true, Some(fb)) = (flap, model.feedback.as_ref()) {
        let (_, _, ca) = fb.actuator.realisation();
        for (m, cm) in ca.iter().enumerate() {
            c[(3 + nq, 2 * nq + na + m)] = kb * cm;
        }
    }
    c
}

/// The outputs a free flap adds, after `q_i`.
pub const FLAP_OUTPUTS: [&str; 4] = ["flap_angle", "hinge_moment", "tip_deflection_rate", "tip_twist_rate"];

/// D: zero but for the hinge moment's K_β β_c with a free flap and an ideal actuator.
pub fn feedthrough(model: &AeroelasticModel, modes: &StructuralModes) -> Mat<f64> {
    let nq = modes.count();
    let flap = usize::from(modes.beam.flap.is_some());
    let mut d = Mat::<f64>::zeros(2 + nq + FLAP_OUTPUTS.len() * flap, nq + flap);
    if flap == 1 && model.nx() == 0 {
        d[(3 + nq, nq)] = modes.beam.hinge_stiffness();
    }
    d
}

/// The flap command's modal forces through an ideal actuator: the hinge spring's
/// reference β_c loads mode i with K_β φ_β,i β_c (the generalised force of the moment
/// K_β β_c on the flap), `None` without a free flap.
pub fn flap_input(modes: &StructuralModes) -> Option<Vec<f64>> {
    let kb = modes.beam.hinge_stiffness();
    modes.beam.flap.as_ref().map(|_| (0..modes.count()).map(|i| kb * modes.flap_rotation(i)).collect())
}

/// The flap command's column of E in the rows of [`speed_form`]: [`flap_input`] on the
/// structure's rows with an ideal actuator, b_a on the actuator's rows with a lagged one.
pub fn flap_column(model: &AeroelasticModel, modes: &StructuralModes) -> Option<Vec<f64>> {
    let mut column = vec![0.0; model.states()];
    match model.feedback.as_ref().filter(|f| f.states() > 0) {
        Some(fb) => {
            modes.beam.flap.as_ref()?;
            let (_, b, _) = fb.actuator.realisation();
            let x = 2 * model.nq() + model.na(); // the actuator's rows come last
            column[x..x + b.len()].copy_from_slice(&b);
        }
        None => column[..model.nq()].copy_from_slice(&flap_input(modes)?),
    }
    Some(column)
}

/// The system of `model` (whose structural modes are `modes`) at speed `speed`
/// (U/(bω_θ), in (0, 1000]).
pub fn state_space(model: &AeroelasticModel, modes: &StructuralModes, speed: f64) -> Result<StateSpace> {
    check_speed(speed)?;
    let (nq, na) = (model.nq(), model.na());
    let a = model.state_matrix(speed);
    let (p, _) = model.p_r(speed);
    let [p0, p1, r0, r1, r2, mut e] = speed_form(model);
    if let Some(column) = flap_column(model, modes) {
        e = Mat::from_fn(e.nrows(), nq + 1, |i, j| if j < nq { e[(i, j)] } else { column[i] });
    }
    let b = p.partial_piv_lu().solve(&e);
    let c = output_matrix(model, modes);
    let d = feedthrough(model, modes);
    for (name, m) in [("A", &a), ("B", &b), ("C", &c)] {
        if !(0..m.nrows()).all(|i| (0..m.ncols()).all(|j| m[(i, j)].is_finite())) {
            return Err(Error::Numerical {
                what: format!("the state-space matrix {name} at U = {} is not finite", short(speed)),
            });
        }
    }
    let names = |prefix: &str, n: usize| (1..=n).map(|i| format!("{prefix}_{i}")).collect::<Vec<_>>();
    let mut states = names("qdot", nq);
    states.extend(names("q", nq));
    states.extend(names("c", na));
    states.extend(["flap_reference", "flap_reference_rate"].iter().take(model.nx()).map(|s| s.to_string()));
    let mut outputs = vec!["tip_deflection".to_string(), "tip_twist".to_string()];
    outputs.extend(names("q", nq));
    let mut inputs = names("Q", nq);
    if modes.beam.flap.is_some() {
        outputs.extend(FLAP_OUTPUTS.iter().map(|o| o.to_string()));
        inputs.push("flap_command".to_string());
    }
    Ok(StateSpace {
        speed,
        units: UNITS.to_string(),
        states,
        inputs,
        outputs,
        a: rows(&a),
        b: rows(&b),
        c: rows(&c),
        d: rows(&d),
        speed_form: SpeedForm {
            p0: rows(&p0),
            p1: rows(&p1),
            r0: rows(&r0),
            r1: rows(&r1),
            r2: rows(&r2),
            e: rows(&e),
            e1: None,
        },
        feedback: None,
    })
}

impl StateSpace {
    /// The system with `law`'s gains over its outputs ([`StateSpace::feedback`]), where
    /// it has a flap command and the law a nonzero gain.
    pub fn with_feedback(mut self, law: &crate::config::Feedback) -> Self {
        if self.inputs.iter().any(|i| i == "flap_command") && law.is_active() {
            let gain = |name: &str| match name {
                "tip_deflection" => law.tip_deflection,
                "tip_twist" => law.tip_twist,
                "tip_deflection_rate" => law.tip_deflection_rate,
                "tip_twist_rate" => law.tip_twist_rate,
                _ => 0.0,
            };
            self.feedback = Some(self.outputs.iter().map(|o| gain(o)).collect());
        }
        self
    }
}

fn mat(rows: &[Vec<f64>], ncols: usize) -> Mat<f64> {
    Mat::from_fn(rows.len(), ncols, |i, j| rows[i][j])
}

impl StateSpace {
    /// The system with a vertical gust as two more inputs, `gust_velocity` w_g and
    /// `gust_acceleration` ẇ_g at x_r, and the delay chain's states `gust_delay_m`
    /// ([`crate::aeroelastic::gust_input`]); `rho` the air's density, `nq` and `na` the
    /// modes and aerodynamic states. A and B are re-formed from the speed form.
    pub fn with_gust(
        mut self,
        gust: &crate::aeroelastic::gust_input::GustInput,
        rho: f64,
        nq: usize,
        na: usize,
    ) -> Result<Self> {
        let n0 = self.states.len();
        let m = gust.stages;
        let n = n0 + m;
        let ni0 = self.inputs.len();
        let (wv, wa) = (ni0, ni0 + 1); // the gust's input columns
        let f = &self.speed_form;
        let grow = |rows: &[Vec<f64>]| Mat::from_fn(n, n, |i, j| if i < n0 && j < n0 { rows[i][j] } else { 0.0 });
        let (mut p0, p1, r0, mut r1, r2) = (grow(&f.p0), grow(&f.p1), grow(&f.r0), grow(&f.r1), grow(&f.r2));
        let mut e = Mat::from_fn(n, ni0 + 2, |i, j| if i < n0 && j < ni0 { f.e[i][j] } else { 0.0 });
        let mut e1 = Mat::<f64>::zeros(n, ni0 + 2);
        let (lam, l) = gust.taps();
        let (s, a) = (0, nq); // the structure's and the ROM's first rows
                              // ρ R T W L ż + ρU R (O T W − D) L z on the structure's rows, −Ŷ B̂ T̂ W L ż on the
                              // ROM's: with z = Λx + λw_g, ż = Λẋ + λẇ_g (module docs of gust_input).
        let gm = &gust.mass * &lam;
        let gk = &gust.stiffness * &lam;
        let gc = &gust.drive * &lam;
        for i in 0..nq {
            for c in 0..m {
                p0[(s + i, n0 + c)] = rho * gm[(i, c)];
                r1[(s + i, n0 + c)] = rho * gk[(i, c)];
            }
            let (mass, stiffness): (f64, f64) =
                (0..=m).fold((0.0, 0.0), |(x, y), t| (x + gust.mass[(i, t)] * l[t], y + gust.stiffness[(i, t)] * l[t]));
            e[(s + i, wa)] = -rho * mass;
            e1[(s + i, wv)] = -rho * stiffness;
        }
        for r in 0..na {
            for c in 0..m {
                p0[(a + r, n0 + c)] = -gc[(r, c)];
            }
            e[(a + r, wa)] = (0..=m).map(|t| gust.drive[(r, t)] * l[t]).sum();
        }
        // ẋ_c − (2U/Δx)(z_{c−1} − x_c) = 0, z_{c−1} the tap before stage c.
        let rate = 2.0 / gust.spacing;
        for c in 0..m {
            p0[(n0 + c, n0 + c)] = 1.0;
            r1[(n0 + c, n0 + c)] = rate;
            for j in 0..m {
                r1[(n0 + c, n0 + j)] -= rate * lam[(c, j)];
            }
            e1[(n0 + c, wv)] = rate * l[c];
        }
        let u = self.speed;
        let p = &p0 + u * &p1;
        let r = &r0 + u * &r1 + (u * u) * &r2;
        let lu = p.partial_piv_lu();
        let a_u = -lu.solve(&r);
        let b_u = lu.solve(&(&e + u * &e1));
        for (name, x) in [("A", &a_u), ("B", &b_u)] {
            if !(0..x.nrows()).all(|i| (0..x.ncols()).all(|j| x[(i, j)].is_finite())) {
                return Err(Error::Numerical {
                    what: format!("the state-space matrix {name} with a gust at U = {} is not finite", short(u)),
                });
            }
        }
        let c = mat(&self.c, n0);
        let d = mat(&self.d, ni0);
        self.c = rows(&Mat::from_fn(c.nrows(), n, |i, j| if j < n0 { c[(i, j)] } else { 0.0 }));
        self.d = rows(&Mat::from_fn(d.nrows(), ni0 + 2, |i, j| if j < ni0 { d[(i, j)] } else { 0.0 }));
        self.a = rows(&a_u);
        self.b = rows(&b_u);
        self.states.extend((1..=m).map(|i| format!("gust_delay_{i}")));
        self.inputs.extend(["gust_velocity".to_string(), "gust_acceleration".to_string()]);
        self.units.push_str(&format!(
            "; gust_velocity w_g in b*omega_theta (up) at x = {} b, gust_acceleration its time derivative",
            short(gust.origin)
        ));
        self.speed_form = SpeedForm {
            p0: rows(&p0),
            p1: rows(&p1),
            r0: rows(&r0),
            r1: rows(&r1),
            r2: rows(&r2),
            e: rows(&e),
            e1: Some(rows(&e1)),
        };
        Ok(self)
    }
}

/// The units line of every export (ASCII, for the .m and .py comments).
const UNITS: &str = "dimensionless as in Table 1 (b = 1, rho = 1, omega_theta = 1): time in 1/omega_theta, \
                     speed U in b*omega_theta, tip deflection in b (up), tip twist in rad (nose-up), \
                     q the coordinates of the mass-normalised in-vacuo modes (M_s = I), Q their generalised forces; \
                     with a flap: flap_command and flap_angle in rad (trailing edge down), hinge_moment in rho*b^5*omega_theta^2";

/// The comment on a feedback law's gains in the MATLAB and Python files.
const FEEDBACK_COMMENT: &str = "feedback law's gains over the outputs, flap_command = K y; the closed loop:";

/// The matrices of an export in the order they are written, with their comments (E1
/// with a gust input).
fn matrices(s: &StateSpace) -> Vec<(&'static str, &'static str, &Vec<Vec<f64>>)> {
    let f = &s.speed_form;
    let mut out = vec![
        ("A", "state matrix, A = -inv(P) R at this speed", &s.a),
        (
            "B",
            "input matrix (modal forces Q, and a flap's command, a gust's velocity and acceleration), B = inv(P) E",
            &s.b,
        ),
        ("C", "output matrix: tip deflection, tip twist, q (and a flap's angle and hinge moment)", &s.c),
        ("D", "feedthrough (zero but for a flap's hinge moment)", &s.d),
        ("P0", "speed-dependent form: P(U) = P0 + U P1", &f.p0),
        ("P1", "", &f.p1),
        ("R0", "R(U) = R0 + U R1 + U^2 R2", &f.r0),
        ("R1", "", &f.r1),
        ("R2", "", &f.r2),
        ("E", "where the inputs enter: P qbar' + R qbar = E u (with a gust: (E + U E1) u)", &f.e),
    ];
    if let Some(e1) = &f.e1 {
        out.push(("E1", "the inputs' speed-proportional part (the gust's)", e1));
    }
    out
}

/// A number in its shortest round-trip form (`0.1`, `-3e-17`, `1.0`): MATLAB and
/// Python read it back to the same bits.
fn num(v: f64) -> String {
    format!("{v:?}")
}

fn quoted_list(names: &[String], quote: char) -> String {
    names.iter().map(|n| format!("{quote}{n}{quote}")).collect::<Vec<_>>().join(", ")
}

impl StateSpace {
    /// Pretty JSON: `speed`, `units`, `states`, `inputs`, `outputs`, `A`, `B`, `C`, `D`
    /// and `speed_form` (`P0`, `P1`, `R0`, `R1`, `R2`, `E`), every float round-trip.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a StateSpace always serialises")
    }

    /// A MATLAB/Octave script that defines the matrices and names; with the Control
    /// System Toolbox, `ss(A, B, C, D, ...)` as in its last comment.
    pub fn to_matlab(&self) -> String {
        let mut out = String::new();
        out.push_str(&format!(
            "% bemrom state-space export at U = {} (b*omega_theta)\n\
             % xdot = A x + B u, y = C x + D u, with x = [qdot; q; c] (and a lagged flap actuator's and a gust's delay states)\n\
             % Units: {}.\n\
             % Rebuild at another speed U:\n\
             %   A_U = -((P0 + U*P1) \\ (R0 + U*R1 + U^2*R2));  B_U = (P0 + U*P1) \\ E;  (with a gust: \\ (E + U*E1))\n\
             % With the Control System Toolbox:\n\
             %   sys = ss(A, B, C, D, 'StateName', states, 'InputName', inputs, 'OutputName', outputs);\n",
            num(self.speed),
            self.units
        ));
        out.push_str(&format!("speed = {};\n", num(self.speed)));
        out.push_str(&format!("states = {{{}}};\n", quoted_list(&self.states, '\'')));
        out.push_str(&format!("inputs = {{{}}};\n", quoted_list(&self.inputs, '\'')));
        out.push_str(&format!("outputs = {{{}}};\n", quoted_list(&self.outputs, '\'')));
        for (name, comment, m) in matrices(self) {
            if !comment.is_empty() {
                out.push_str(&format!("% {comment}\n"));
            }
            out.push_str(&format!("{name} = [\n"));
            for row in m {
                let cells: Vec<String> = row.iter().map(|v| num(*v)).collect();
                out.push_str(&format!("  {};\n", cells.join(", ")));
            }
            out.push_str("];\n");
        }
        if let Some(k) = &self.feedback {
            out.push_str(&format!("% {FEEDBACK_COMMENT}\n%   Acl = A + B(:, end) * K * C;\n"));
            out.push_str(&format!("K = [{}];\n", k.iter().map(|v| num(*v)).collect::<Vec<_>>().join(", ")));
        }
        out
    }

    /// A Python module with numpy arrays; run as a script, it prints the eigenvalues of
    /// A (real and imaginary parts, one per line, in Python's round-trip `repr`).
    pub fn to_python(&self) -> String {
        let mut out = String::new();
        out.push_str(&format!(
            "\"\"\"bemrom state-space export at U = {} (b*omega_theta).\n\n\
             xdot = A x + B u, y = C x + D u, with x = [qdot; q; c] (and a lagged flap actuator's and a gust's delay states).\n\
             Units: {}.\n\
             state_matrices(U) rebuilds A and B at another speed from the speed-dependent form.\n\
             \"\"\"\n\nimport numpy as np\n\n",
            num(self.speed),
            self.units
        ));
        out.push_str(&format!("speed = {}\n", num(self.speed)));
        out.push_str(&format!("states = [{}]\n", quoted_list(&self.states, '"')));
        out.push_str(&format!("inputs = [{}]\n", quoted_list(&self.inputs, '"')));
        out.push_str(&format!("outputs = [{}]\n", quoted_list(&self.outputs, '"')));
        for (name, comment, m) in matrices(self) {
            if !comment.is_empty() {
                out.push_str(&format!("\n# {comment}\n"));
            }
            out.push_str(&format!("{name} = np.array([\n"));
            for row in m {
                let cells: Vec<String> = row.iter().map(|v| num(*v)).collect();
                out.push_str(&format!("    [{}],\n", cells.join(", ")));
            }
            out.push_str("])\n");
        }
        if let Some(k) = &self.feedback {
            out.push_str(&format!("\n# {FEEDBACK_COMMENT}\n#   Acl = A + np.outer(B[:, -1], K @ C)\n"));
            out.push_str(&format!("K = np.array([{}])\n", k.iter().map(|v| num(*v)).collect::<Vec<_>>().join(", ")));
        }
        out.push_str(
            "\n\ndef state_matrices(U):\n    \
             \"\"\"A(U) = -(P0 + U P1)^-1 (R0 + U R1 + U^2 R2) and B(U) = (P0 + U P1)^-1 (E + U E1).\"\"\"\n    \
             P = P0 + U * P1\n    \
             R = R0 + U * R1 + U * U * R2\n    \
             E_U = E + U * E1 if \"E1\" in globals() else E\n    \
             return -np.linalg.solve(P, R), np.linalg.solve(P, E_U)\n\n\n\
             if __name__ == \"__main__\":\n    \
             for lam in np.linalg.eigvals(A):\n        \
             print(repr(float(lam.real)), repr(float(lam.imag)))\n",
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Config, MeshSpec};

    fn small() -> (StructuralModes, AeroelasticModel) {
        let cfg = Config {
            mesh: MeshSpec::Custom { chordwise: 4, spanwise: 2 },
            wake_rows: 10,
            aero_modes: 6,
            ..Config::default()
        };
        crate::aeroelastic::state_space::tests::model_of(&cfg)
    }

    fn max_abs(m: &Mat<f64>) -> f64 {
        (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)].abs())).fold(0.0, f64::max)
    }

    #[test]
    fn the_speed_form_is_eq_33_s_p_and_r_at_every_speed() {
        // P₀ + U P₁ and R₀ + U R₁ + U² R₂ against AeroelasticModel::p_r, built entry by
        // entry in another order: equal but for the rounding of a product (ρU·C_a against
        // U·(ρC_a)), 1e-15 relative to the largest entry.
        let (_, model) = small();
        let [p0, p1, r0, r1, r2, e] = speed_form(&model);
        for u in [0.0, 0.3, 1.0, 2.742, 17.0] {
            let (p, r) = model.p_r(u);
            let dp = &p0 + u * &p1 - &p;
            let dr = &r0 + u * &r1 + (u * u) * &r2 - &r;
            assert!(max_abs(&dp) <= 1e-15 * max_abs(&p), "P at U = {u}: {}", max_abs(&dp));
            assert!(max_abs(&dr) <= 1e-15 * max_abs(&r).max(1.0), "R at U = {u}: {}", max_abs(&dr));
        }
        // E is [I; 0; 0]: a unit force on mode i, in structural row i only.
        for i in 0..e.nrows() {
            for j in 0..e.ncols() {
                assert_eq!(e[(i, j)], if i == j { 1.0 } else { 0.0 });
            }
        }
    }

    #[test]
    fn b_is_the_response_of_the_state_derivative_to_a_modal_force() {
        // P q̄̇ + R q̄ = E u at q̄ = 0: q̄̇ = P⁻¹E u, so P·B = E (1e-12 relative: one LU).
        let (modes, model) = small();
        let s = state_space(&model, &modes, 2.0).unwrap();
        let n = s.states.len();
        let b = Mat::from_fn(n, s.inputs.len(), |i, j| s.b[i][j]);
        let (p, _) = model.p_r(2.0);
        let [_, _, _, _, _, e] = speed_form(&model);
        assert!(max_abs(&(&p * &b - &e)) <= 1e-12 * max_abs(&b));
        // The tip outputs are the mode shapes at the tip.
        let tip = modes.beam.length; // the tip station along the beam
        for i in 0..modes.count() {
            assert_eq!(s.c[0][modes.count() + i], modes.at(i, tip).w);
            assert_eq!(s.c[1][modes.count() + i], modes.at(i, tip).theta);
        }
    }

    #[test]
    fn speeds_outside_the_range_are_errors_of_speed() {
        let (modes, model) = small();
        for u in [0.0, -1.0, f64::NAN, f64::INFINITY, 1000.5] {
            assert_eq!(state_space(&model, &modes, u).unwrap_err().parameter(), Some("speed"), "{u}");
        }
    }

    #[test]
    fn the_files_carry_every_bit() {
        let (modes, model) = small();
        let s = state_space(&model, &modes, 1.5).unwrap();
        let back: StateSpace = serde_json::from_str(&s.to_json()).unwrap();
        assert_eq!(back, s);
        // Python's and MATLAB's float syntax: Rust's shortest round-trip `{:?}`.
        for v in [0.1, -3e-17, 1.0, 1e300, -0.0, 123456.789] {
            assert_eq!(num(v).parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
        let py = s.to_python();
        assert!(py.contains(&format!("    [{}],\n", s.a[0].iter().map(|v| num(*v)).collect::<Vec<_>>().join(", "))));
        assert!(py.is_ascii() && s.to_matlab().is_ascii());
    }
}
