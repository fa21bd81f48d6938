//! The aeroelastic state space (docs/method.md §3.6–§3.7, Eqs. 28–33).
//!
//! Generalised loads Ξ = q∞ S C_p with C_p = −(2/U²)(U O μ̄ + μ̄̇) + ΔC_p, the body
//! potentials μ̄ = T w + X̄ c (Eq. 23) and w = U w₀ + U E q + F q̇ (Eq. 22):
//!
//!   Ξ = −ρ [M_a q̈ + U C_a q̇ + C̄_a ċ + U² K_a q + U K̄_a c + U² f]
//!
//! with (Eq. 29's labels corrected) M_a = S T F, C_a = S O T F + S T E − S Q_m,
//! C̄_a = S X̄, K_a = S O T E − S P_m, K̄_a = S O X̄, f = S O T w₀. P_m and Q_m are the
//! section-motion pressure of [`crate::aero::unsteady_loads::motion_cp`]:
//! ΔC_p = 2 V̂_s·(e_θ × x̂) q + (2/U)(V̂_s − x̂)·e_r q̇, so Ξ gains ρU² S P_m q + ρU S Q_m q̇.
//! The ROM (Eq. 30): M̂ q̈ + U Ĉ q̇ + ċ + U K̂ c = 0 with M̂ = −ŶB̂T̂ F, Ĉ = −ŶB̂T̂ E.
//! With q̄ = [q̇; q; c], P q̄̇ + R q̄ = Q (Eq. 33):
//!
//! ```text
//! P = [[M_s + ρM_a, C_s + ρU C_a, ρC̄_a], [M̂, UĈ, I], [0, I, 0]]
//! R = [[0, K_s + ρU²K_a, ρU K̄_a], [0, 0, U K̂], [−I, 0, 0]]
//! ```
//!
//! All real (the ROM is in real form). Stability: the eigenvalues of −P⁻¹R.

use faer::linalg::solvers::Solve;
use faer::Mat;

use crate::aero::model::AeroModel;
use crate::aeroelastic::coupling::Coupling;
use crate::config::Linearisation;
use crate::geometry::Vec3;
use crate::structure::beam::StructuralModes;

/// The body potentials and the section-motion pressure of the structural modes, per
/// unit modal coordinate, on every body panel: what Eq. 29's loads are built from, and
/// what the pressure of any root's motion is ([`crate::aeroelastic::mode_shape`]).
#[derive(Debug, Clone)]
pub struct PanelLoads {
    /// T F (n_B × n_q): body potential per unit q̇ (Eq. 23 with w = F q̇).
    pub tf: Mat<f64>,
    /// T E (n_B × n_q): body potential per unit U q.
    pub te: Mat<f64>,
    /// P_m (n_B × n_q): the section-motion pressure V̂_s·(e_θ × x̂) per unit q, ΔC_p = 2 P_m q.
    pub pm: Mat<f64>,
    /// Q_m (n_B × n_q): (V̂_s − x̂)·e_r per unit q̇, ΔC_p = (2/U) Q_m q̇.
    pub qm: Mat<f64>,
}

impl PanelLoads {
    /// The potentials and the section-motion pressure of the coupled modes; P_m and Q_m
    /// are zero with the freestream linearisation.
    pub fn new(aero: &AeroModel, coupling: &Coupling) -> Self {
        let nq = coupling.motions.len();
        let nb = aero.mesh.body_panels();
        // F and E are odd under the z-reflection (a symmetric wing's modal downwash,
        // crate::aero::reflected_lu): one odd apply of T to both, F's columns first.
        let fe = Mat::from_fn(nb, 2 * nq, |i, j| if j < nq { coupling.f[(i, j)] } else { coupling.e[(i, j - nq)] });
        let t = aero.steady.apply_t_odd(&aero.matrices, &fe);
        let tf = t.subcols(0, nq).to_owned();
        let te = t.subcols(nq, nq).to_owned();
        let mut pm = Mat::<f64>::zeros(nb, nq);
        let mut qm = Mat::<f64>::zeros(nb, nq);
        if aero.config.pressure_linearisation == Linearisation::Steady {
            for (j, m) in coupling.motions.iter().enumerate() {
                for i in 0..nb {
                    let v = aero.steady_velocity[i];
                    pm[(i, j)] = v.dot(&m.rotation[i].cross(&Vec3::x()));
                    qm[(i, j)] = (v - Vec3::x()).dot(&m.displacement[i]);
                }
            }
        }
        PanelLoads { tf, te, pm, qm }
    }
}

/// The parts of Eq. 29 that do not depend on the structure: O X̄ (for K̄_a = S O X̄) and
/// O T w₀ (for f = S O T w₀, w₀ = −x̂·n₀ the freestream's downwash), and the Kutta rows of
/// the full-order flutter point's projections. T w₀ is a solve with the LU of C, the
/// costliest term of a structural change's state space: built once a geometry.
#[derive(Debug, Clone)]
pub struct SteadyLoads {
    /// O X̄ (n_B × n_a).
    pub o_xbar: Mat<f64>,
    /// O T w₀ (n_B × 1).
    pub o_tw0: Mat<f64>,
    /// K (C + D_Σ K)⁻¹ D (n_s × n_W): the full-order flutter point's Kutta rows
    /// (`SteadySolver::kutta_projection`).
    pub kutta_wake: Mat<f64>,
}

impl SteadyLoads {
    /// The terms of `aero`.
    pub fn new(aero: &AeroModel) -> Self {
        let w0 = crate::aero::motion::freestream_downwash(&aero.mesh);
        let w0 = Mat::from_fn(aero.mesh.body_panels(), 1, |i, _| w0[i]);
        let tw0 = aero.steady.apply_t(&aero.matrices, &w0);
        SteadyLoads {
            o_xbar: aero.pressure.apply_columns(&aero.rom.x_bar),
            o_tw0: aero.pressure.apply_columns(&tw0),
            kutta_wake: aero.steady.kutta_projection(&aero.matrices),
        }
    }
}

/// The speed-independent matrices of the aeroelastic model, read through
/// [`AeroelasticModel`] (which derefs to them: `model.ka`). They are not writable
/// there: its state matrix A(U) is computed from them once ([`StatePolynomial`]), and a
/// changed field would leave it stale.
#[derive(Debug, Clone)]
pub struct AeroelasticMatrices {
    /// Air density ρ.
    pub rho: f64,
    /// Diagonal M_s, C_s, K_s (Eq. 2).
    pub ms: Vec<f64>,
    /// C_s diagonal.
    pub cs: Vec<f64>,
    /// K_s diagonal.
    pub ks: Vec<f64>,
    /// M_a (n_q × n_q).
    pub ma: Mat<f64>,
    /// C_a.
    pub ca: Mat<f64>,
    /// C̄_a (n_q × n_a).
    pub cbar: Mat<f64>,
    /// K_a.
    pub ka: Mat<f64>,
    /// K̄_a (n_q × n_a).
    pub kbar: Mat<f64>,
    /// K_a of the steady wake of infinite length (`SteadySolver::infinite_wake`): the
    /// static problem's, for the divergence speed.
    pub ka_steady: Mat<f64>,
    /// f (n_q).
    pub f: Vec<f64>,
    /// M̂ (n_a × n_q).
    pub m_hat: Mat<f64>,
    /// Ĉ (n_a × n_q).
    pub c_hat: Mat<f64>,
    /// K̂ (n_a × n_a), real form.
    pub k_hat: Mat<f64>,
    /// In-vacuo frequencies ω_i.
    pub frequencies: Vec<f64>,
    /// A closed feedback loop's structural terms (`None`: open loop).
    pub feedback: Option<StructuralFeedback>,
}

/// A static output-feedback law closed through a flap's actuator (docs/method.md §3.10):
/// the command β_c = g_pᵀ q + g_rᵀ q̇ drives the actuator, whose output β_a is the
/// reference of the hinge spring, so that β_a loads the modes with f β_a, f = K_β φ_β.
/// With an ideal actuator (β_a = β_c) the loop is a stiffness and a damping moved to the
/// left, K_s + K_fb and C_s + C_fb with K_fb = −f g_pᵀ and C_fb = −f g_rᵀ (n_q × n_q,
/// not symmetric); a lagged one adds its states to the state vector, after the
/// aerodynamic ones. A plant with a lagged actuator and no law has g_p = g_r = 0.
#[derive(Debug, Clone)]
pub struct StructuralFeedback {
    /// f = K_β φ_β: the modal forces of a unit reference β_a.
    pub force: Vec<f64>,
    /// g_p: the command per unit q_j, g_w w_j(L) + g_θ θ_j(L).
    pub position: Vec<f64>,
    /// g_r: the command per unit q̇_j.
    pub rate: Vec<f64>,
    /// The actuator from β_c to β_a.
    pub actuator: crate::config::Actuator,
}

impl StructuralFeedback {
    /// K_fb,ij = −f_i g_p,j: the ideal loop's stiffness, and every loop's at rest
    /// (a(0) = 1).
    pub fn stiffness(&self, i: usize, j: usize) -> f64 {
        -self.force[i] * self.position[j]
    }

    /// C_fb,ij = −f_i g_r,j: the ideal loop's damping.
    pub fn damping(&self, i: usize, j: usize) -> f64 {
        -self.force[i] * self.rate[j]
    }

    /// The actuator's states in the state vector (0 for an ideal one).
    pub fn states(&self) -> usize {
        self.actuator.states()
    }

    /// Whether it commands anything (a nonzero gain).
    pub fn is_active(&self) -> bool {
        self.position.iter().chain(&self.rate).any(|g| *g != 0.0)
    }
}

impl AeroelasticMatrices {
    /// Structural modes n_q.
    pub fn nq(&self) -> usize {
        self.ms.len()
    }

    /// Aerodynamic states n_a.
    pub fn na(&self) -> usize {
        self.k_hat.nrows()
    }

    /// The actuator's states n_x of a loop with a lagged actuator (0 otherwise): the
    /// state vector is [q̇, q, c, x_a], 2n_q + n_a + n_x long.
    pub fn nx(&self) -> usize {
        self.feedback.as_ref().map_or(0, |f| f.states())
    }

    /// The state vector's length, 2n_q + n_a + n_x.
    pub fn states(&self) -> usize {
        2 * self.nq() + self.na() + self.nx()
    }
}

/// The aeroelastic model: its matrices ([`AeroelasticMatrices`], read-only through
/// `Deref`) and the state matrix A(U) = A₀ + U A₁ + U² A₂ formed from them once. A
/// matrix cannot be changed under the state matrix:
///
/// ```compile_fail
/// fn stiffen(model: &mut bemrom::aeroelastic::AeroelasticModel) {
///     model.rho = 2.0; // error: AeroelasticModel has no DerefMut
/// }
/// ```
#[derive(Debug, Clone)]
pub struct AeroelasticModel {
    matrices: AeroelasticMatrices,
    polynomial: StatePolynomial,
}

impl std::ops::Deref for AeroelasticModel {
    type Target = AeroelasticMatrices;
    fn deref(&self) -> &AeroelasticMatrices {
        &self.matrices
    }
}

/// The state matrix as a quadratic in the speed, A(U) = −P⁻¹R = A₀ + U A₁ + U² A₂
/// (docs/method.md §3.7): P's last two block rows are identities in q̇ and ċ, so
/// eliminating them leaves one n_q × n_q matrix, the speed-independent
///
///   M̃ = M_s + ρM_a − ρC̄_a M̂,
///
/// and with q̈ = M̃⁻¹ [(−C_s + ρU(C̄_a Ĉ − C_a)) q̇ − (K_s + ρU²K_a) q + ρU(C̄_a K̂ − K̄_a) c],
/// d/dt q = q̇ and ċ = −M̂ q̈ − UĈ q̇ − UK̂ c, every block is a polynomial of degree two in
/// U. The sweep asks for A at about 57 speeds per structural change: three scaled sums
/// instead of an LU of the (2n_q + n_a)² matrix P and its solve with R at each.
#[derive(Debug, Clone)]
struct StatePolynomial {
    a: [Mat<f64>; 3],
}

impl StatePolynomial {
    /// A₀, A₁, A₂ of the matrices `m`.
    fn of(m: &AeroelasticMatrices) -> Self {
        let (nq, na) = (m.nq(), m.na());
        let n = m.states();
        let (vel, pos, aer, act) = (0, nq, 2 * nq, 2 * nq + na); // first rows and columns: q̇, q, c, x_a
        let rho = m.rho;
        let cm = &m.cbar * &m.m_hat; // C̄_a M̂ (n_q × n_q)
        let mut mt = Mat::from_fn(nq, nq, |i, j| rho * (m.ma[(i, j)] - cm[(i, j)]));
        for i in 0..nq {
            mt[(i, i)] += m.ms[i];
        }
        let cc = &m.cbar * &m.c_hat; // C̄_a Ĉ (n_q × n_q), and C̄_a K̂ (n_q × n_a):
        let ck = &m.cbar * &m.k_hat;
        // The right-hand sides of M̃ q̈ by power of U, in the state's columns.
        let mut rhs = [Mat::<f64>::zeros(nq, n), Mat::<f64>::zeros(nq, n), Mat::<f64>::zeros(nq, n)];
        for i in 0..nq {
            rhs[0][(i, vel + i)] = -m.cs[i];
            rhs[0][(i, pos + i)] = -m.ks[i];
            match &m.feedback {
                Some(fb) if fb.states() == 0 => {
                    for j in 0..nq {
                        rhs[0][(i, vel + j)] -= fb.damping(i, j);
                        rhs[0][(i, pos + j)] -= fb.stiffness(i, j);
                    }
                }
                Some(fb) => {
                    // The servo's reference β_a = c_a x_a loads the modes with f β_a.
                    let (_, _, c) = fb.actuator.realisation();
                    for (k, ck) in c.iter().enumerate() {
                        rhs[0][(i, act + k)] = fb.force[i] * ck;
                    }
                }
                None => {}
            }
            for j in 0..nq {
                rhs[1][(i, vel + j)] = rho * (cc[(i, j)] - m.ca[(i, j)]);
                rhs[2][(i, pos + j)] = -rho * m.ka[(i, j)];
            }
            for j in 0..na {
                rhs[1][(i, aer + j)] = rho * (ck[(i, j)] - m.kbar[(i, j)]);
            }
        }
        let lu = mt.partial_piv_lu();
        let a = rhs.map(|r| {
            let acc = lu.solve(&r); // the q̈ rows of this power of U
            let ca = -(&m.m_hat * &acc); // ċ's part through M̂ q̈
            let mut a = Mat::<f64>::zeros(n, n);
            for j in 0..n {
                for i in 0..nq {
                    a[(vel + i, j)] = acc[(i, j)];
                }
                for r in 0..na {
                    a[(aer + r, j)] = ca[(r, j)];
                }
            }
            a
        });
        let [mut a0, mut a1, a2] = a;
        for i in 0..nq {
            a0[(pos + i, vel + i)] = 1.0; // d/dt q = q̇
        }
        if let Some(fb) = m.feedback.as_ref().filter(|f| f.states() > 0) {
            // ẋ_a = A_a x_a + b_a (g_pᵀ q + g_rᵀ q̇): speed-independent.
            let (aa, b, _) = fb.actuator.realisation();
            for (k, bk) in b.iter().enumerate() {
                for (l, akl) in aa[k].iter().enumerate() {
                    a0[(act + k, act + l)] = *akl;
                }
                for j in 0..nq {
                    a0[(act + k, pos + j)] = bk * fb.position[j];
                    a0[(act + k, vel + j)] = bk * fb.rate[j];
                }
            }
        }
        for r in 0..na {
            for j in 0..nq {
                a1[(aer + r, vel + j)] -= m.c_hat[(r, j)];
            }
            for j in 0..na {
                a1[(aer + r, aer + j)] -= m.k_hat[(r, j)];
            }
        }
        StatePolynomial { a: [a0, a1, a2] }
    }

    /// A(U).
    fn at(&self, u: f64) -> Mat<f64> {
        let [a0, a1, a2] = &self.a;
        let u2 = u * u;
        Mat::from_fn(a0.nrows(), a0.ncols(), |i, j| a0[(i, j)] + u * a1[(i, j)] + u2 * a2[(i, j)])
    }
}

impl AeroelasticModel {
    /// Assembles the model from the aerodynamics, the structural modes (with modal
    /// damping ratios γ_i) and their coupling.
    pub fn new(aero: &AeroModel, modes: &StructuralModes, coupling: &Coupling, damping: &[f64], rho: f64) -> Self {
        Self::with_loads(aero, modes, coupling, &PanelLoads::new(aero, coupling), damping, rho)
    }

    /// [`AeroelasticModel::new`] with the modes' panel loads already computed.
    pub fn with_loads(
        aero: &AeroModel,
        modes: &StructuralModes,
        coupling: &Coupling,
        loads: &PanelLoads,
        damping: &[f64],
        rho: f64,
    ) -> Self {
        Self::with_parts(aero, &SteadyLoads::new(aero), modes, coupling, loads, damping, rho)
    }

    /// [`AeroelasticModel::with_loads`] with the structure-independent terms too (what a
    /// model handle keeps across structural changes).
    pub fn with_parts(
        aero: &AeroModel,
        steady: &SteadyLoads,
        modes: &StructuralModes,
        coupling: &Coupling,
        loads: &PanelLoads,
        damping: &[f64],
        rho: f64,
    ) -> Self {
        let nq = modes.count();
        let s = &coupling.s;
        let PanelLoads { tf, te, pm, qm } = loads;
        let o = &aero.pressure;
        let ma = s * tf;
        let ca = s * &o.apply_columns(tf) + s * te - s * qm;
        let ka = s * &o.apply_columns(te) - s * pm;
        let ka_steady = s * &o.apply_columns(&aero.steady.infinite_wake(te.clone())) - s * pm;
        let cbar = s * &aero.rom.x_bar;
        let kbar = s * &steady.o_xbar;
        let fv = s * &steady.o_tw0;
        let m_hat = -(&aero.rom.input * &coupling.f);
        let c_hat = -(&aero.rom.input * &coupling.e);
        let w = &modes.frequencies;
        let matrices = AeroelasticMatrices {
            rho,
            ms: modes.modal_mass.clone(),
            cs: (0..nq).map(|i| 2.0 * damping.get(i).copied().unwrap_or(0.0) * w[i] * modes.modal_mass[i]).collect(),
            ks: (0..nq).map(|i| modes.modal_mass[i] * w[i] * w[i]).collect(),
            ma,
            ca,
            cbar,
            ka,
            kbar,
            ka_steady,
            f: (0..nq).map(|i| fv[(i, 0)]).collect(),
            m_hat,
            c_hat,
            k_hat: aero.rom.k_hat.clone(),
            frequencies: w.clone(),
            feedback: None,
        };
        let polynomial = StatePolynomial::of(&matrices);
        AeroelasticModel { matrices, polynomial }
    }

    /// The same model with a feedback loop closed through its structure (`feedback`'s
    /// matrices n_q × n_q).
    pub fn closed(&self, feedback: StructuralFeedback) -> Self {
        let mut matrices = self.matrices.clone();
        matrices.feedback = Some(feedback);
        let polynomial = StatePolynomial::of(&matrices);
        AeroelasticModel { matrices, polynomial }
    }

    /// P and R of Eq. 33 at speed U.
    pub fn p_r(&self, u: f64) -> (Mat<f64>, Mat<f64>) {
        let (nq, na) = (self.nq(), self.na());
        let n = self.states();
        let act = 2 * nq + na;
        let rho = self.rho;
        let mut p = Mat::<f64>::zeros(n, n);
        let mut r = Mat::<f64>::zeros(n, n);
        for i in 0..nq {
            for j in 0..nq {
                let d = if i == j { 1.0 } else { 0.0 };
                p[(i, j)] = d * self.ms[i] + rho * self.ma[(i, j)];
                p[(i, nq + j)] = d * self.cs[i] + rho * u * self.ca[(i, j)];
                r[(i, nq + j)] = d * self.ks[i] + rho * u * u * self.ka[(i, j)];
                if let Some(fb) = self.feedback.as_ref().filter(|f| f.states() == 0) {
                    p[(i, nq + j)] += fb.damping(i, j);
                    r[(i, nq + j)] += fb.stiffness(i, j);
                }
            }
            for j in 0..na {
                p[(i, 2 * nq + j)] = rho * self.cbar[(i, j)];
                r[(i, 2 * nq + j)] = rho * u * self.kbar[(i, j)];
            }
            // Third block row: q̇ = q̇.
            p[(nq + i, nq + i)] = 1.0;
            r[(nq + i, i)] = -1.0;
        }
        for a in 0..na {
            for j in 0..nq {
                p[(2 * nq + a, j)] = self.m_hat[(a, j)];
                p[(2 * nq + a, nq + j)] = u * self.c_hat[(a, j)];
            }
            p[(2 * nq + a, 2 * nq + a)] = 1.0;
            for b in 0..na {
                r[(2 * nq + a, 2 * nq + b)] = u * self.k_hat[(a, b)];
            }
        }
        if let Some(fb) = self.feedback.as_ref().filter(|f| f.states() > 0) {
            // f β_a on the structure's right-hand side; ẋ_a − A_a x_a − b_a β_c = 0.
            let (aa, b, c) = fb.actuator.realisation();
            for i in 0..nq {
                for (k, ck) in c.iter().enumerate() {
                    r[(i, act + k)] = -fb.force[i] * ck;
                }
            }
            for (k, bk) in b.iter().enumerate() {
                p[(act + k, act + k)] = 1.0;
                for (l, akl) in aa[k].iter().enumerate() {
                    r[(act + k, act + l)] = -akl;
                }
                for j in 0..nq {
                    r[(act + k, nq + j)] = -bk * fb.position[j];
                    r[(act + k, j)] = -bk * fb.rate[j];
                }
            }
        }
        // Reorder the rows so that block row 2 (aerodynamics) follows the structure and
        // the identity row comes next, as in Eq. 33, the actuator's rows last: rows are
        // [struct; aero; q̇ = q̇; actuator].
        let mut perm: Vec<usize> = (0..nq).collect();
        perm.extend(2 * nq..act);
        perm.extend(nq..2 * nq);
        perm.extend(act..n);
        let pp = Mat::from_fn(n, n, |i, j| p[(perm[i], j)]);
        let rr = Mat::from_fn(n, n, |i, j| r[(perm[i], j)]);
        (pp, rr)
    }

    /// The state matrix A(U) = −P⁻¹R, so that q̄̇ = A q̄ (by [`StatePolynomial`]).
    pub fn state_matrix(&self, u: f64) -> Mat<f64> {
        self.polynomial.at(u)
    }

    /// Divergence speed: the lowest U with K_s + ρU²K_a singular (the static problem;
    /// at rest the aerodynamic states vanish, c = 0), K_a that of the steady wake of
    /// infinite length, or `None`. (The state matrix's real root crosses zero where
    /// K_s + ρU²K_a of the truncated wake is singular, slightly above:
    /// [`AeroelasticMatrices::state_divergence_speed`].)
    pub fn divergence_speed(&self) -> Option<f64> {
        self.divergence_with(&self.ka_steady)
    }

    /// The divergence speed of the truncated wake's K_a: where the state matrix's real
    /// root crosses zero (the ROM's static problem).
    pub fn state_divergence_speed(&self) -> Option<f64> {
        self.divergence_with(&self.ka)
    }

    /// The lowest U with K_s + ρU²K singular.
    fn divergence_with(&self, ka: &Mat<f64>) -> Option<f64> {
        let nq = self.nq();
        // K_s⁻¹ K_a μ: K_s + ρU²K_a singular ⇔ μ = −1/(ρU²) is an eigenvalue (with a
        // closed loop K_s + K_fb in place of K_s).
        let a = match &self.feedback {
            None => Mat::from_fn(nq, nq, |i, j| ka[(i, j)] / self.ks[i]),
            Some(fb) => {
                use faer::linalg::solvers::Solve;
                let k = Mat::from_fn(nq, nq, |i, j| fb.stiffness(i, j) + if i == j { self.ks[i] } else { 0.0 });
                k.partial_piv_lu().solve(ka)
            }
        };
        let ev = a.eigenvalues().ok()?;
        ev.iter()
            .filter(|m| m.im.abs() <= 1e-9 * m.norm().max(1e-300) && m.re < 0.0)
            .map(|m| (-1.0 / (self.rho * m.re)).sqrt())
            .min_by(|a, b| a.total_cmp(b))
    }
}

impl crate::aeroelastic::flutter::StateSystem for AeroelasticModel {
    fn state_matrix(&self, u: f64) -> Mat<f64> {
        AeroelasticModel::state_matrix(self, u)
    }
    fn structural_entries(&self) -> Vec<usize> {
        (0..2 * self.nq()).collect()
    }
    fn vacuum_frequencies(&self) -> Vec<f64> {
        self.frequencies.clone()
    }
    fn shared(&self) -> Option<&(dyn crate::aeroelastic::flutter::StateSystem + Sync)> {
        Some(self)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::aero::model::AeroOptions;
    use crate::config::{Config, MeshSpec};

    /// The structural modes and the model of `cfg`, built from the stages (the pipelines
    /// sit above this module); for this module's tests and export's.
    pub(crate) fn model_of(cfg: &Config) -> (StructuralModes, AeroelasticModel) {
        let aero = crate::case::Case::of_purpose(cfg, crate::case::Purpose::Aero)
            .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
            .unwrap();
        let modes =
            crate::structure::beam::Beam::of_config(cfg, crate::geometry::CHORD).modes(cfg.struct_modes).unwrap();
        let coupling = Coupling::new(&aero.mesh, &modes, 1.0 + cfg.a);
        let damping = crate::config::modal_damping::of_modes(&cfg.modal_damping, cfg.structural_damping, modes.count());
        let model = AeroelasticModel::new(&aero, &modes, &coupling, &damping, 1.0);
        (modes, model)
    }

    /// A small wing's model with structural damping (C_s ≠ 0) and the steady-flow
    /// linearisation (P_m, Q_m ≠ 0), so that every block of P and R is filled.
    fn model() -> AeroelasticModel {
        let cfg = Config {
            mesh: MeshSpec::Custom { chordwise: 6, spanwise: 3 },
            wake_rows: 12,
            aero_modes: 8,
            structural_damping: 0.03,
            ..Config::default()
        };
        model_of(&cfg).1
    }

    fn max_abs(m: &Mat<f64>) -> f64 {
        (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)].abs())).fold(0.0, f64::max)
    }

    #[test]
    fn the_quadratic_state_matrix_is_minus_p_inverse_r() {
        // Against the LU of P itself (faer, partial pivoting) at speeds from U → 0 to the
        // range's top: the two differ by the round-off of two elimination orders, 1e-16
        // to 1.5e-15 of the largest entry of A here (the most at U = 1000), so 1e-13 has
        // a margin of 70; the residual P A + R is 1e-18 to 6e-16 of ‖P‖‖A‖.
        let m = model();
        assert!(m.cs.iter().all(|c| *c > 0.0), "structural damping on");
        for u in [0.0, 1e-3, 0.37, 1.0, 2.8267, 5.0, 40.0, 1000.0] {
            let (p, r) = m.p_r(u);
            let lu = -p.partial_piv_lu().solve(&r);
            let a = m.state_matrix(u);
            let d = max_abs(&(&a - &lu));
            assert!(d <= 1e-13 * max_abs(&lu), "U = {u}: |A − (−P⁻¹R)| = {d:e} of {:e}", max_abs(&lu));
            // P A = −R: the residual of the quadratic form itself.
            let res = max_abs(&(&p * &a + &r));
            assert!(res <= 1e-13 * max_abs(&p) * max_abs(&a), "U = {u}: residual {res:e}");
        }
    }

    /// The lifting problem is odd under the z-reflection (crate::aero::reflected_lu):
    /// the modal downwash F, E of a symmetric wing, unswept and swept and tapered, alone
    /// and on a body, changes sign between partners to round-off (1e-12 of its largest
    /// entry; measured at most 1.2e-15, the swept wing's: its mirrored corners agree to
    /// a few ulps), and T through the odd blocks alone equals T of the whole matrices
    /// (1e-12 of the largest entry; measured at most 4e-15: two orders of the same
    /// operations, condition O(10)).
    #[test]
    fn the_modal_downwash_is_odd_and_t_of_it_needs_the_odd_blocks_alone() {
        let mesh = MeshSpec::Custom { chordwise: 8, spanwise: 4 };
        for cfg in [
            Config { mesh, ..Config::default() },
            Config { mesh, sweep_deg: 30.0, taper_ratio: 0.5, ..Config::default() },
            Config { mesh, body_diameter_ratio: 0.4, ..Config::default() },
        ] {
            let aero = crate::case::Case::of_purpose(&cfg, crate::case::Purpose::Aero)
                .and_then(|case| AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {}))
                .unwrap();
            let p = aero.matrices.z_partners.as_deref().expect("a symmetric configuration");
            let modes =
                crate::structure::beam::Beam::of_config(&cfg, crate::geometry::CHORD).modes(cfg.struct_modes).unwrap();
            let coupling = Coupling::new(&aero.mesh, &modes, 1.0 + cfg.a);
            for (name, w) in [("F", &coupling.f), ("E", &coupling.e)] {
                let scale = max_abs(w);
                assert!(scale > 0.0, "{name} is not zero");
                let even = (0..w.nrows())
                    .flat_map(|i| (0..w.ncols()).map(move |j| (i, j)))
                    .map(|(i, j)| (w[(i, j)] + w[(p[i], j)]).abs())
                    .fold(0.0, f64::max);
                assert!(even <= 1e-12 * scale, "{name}: even part {:e} of {scale:e}", even);
                let whole = aero.steady.apply_t(&aero.matrices, w);
                let odd = aero.steady.apply_t_odd(&aero.matrices, w);
                let d = max_abs(&(&odd - &whole));
                assert!(d <= 1e-12 * max_abs(&whole), "T {name}: {d:e} of {:e}", max_abs(&whole));
            }
        }
    }
}
