//! The 2-D plunge–pitch typical section, and with a free trailing-edge flap the
//! plunge–pitch–flap section: a flutter reference for teaching and for testing the sweep
//! machinery (docs/method.md §7).
//!
//! # Model
//!
//! Dimensionless as in Table 1 (docs/method.md §2): semichord b = 1, air density ρ = 1, first
//! uncoupled torsion frequency ω_θ = 1. From a [`Config`]: mass per length m = μ̃π
//! (μ̃ = `mass_ratio`), I_α = m r_α² about the elastic axis, S_α = m x_α (c.g. aft of the
//! elastic axis for x_α > 0), K_h = m σ², K_α = I_α; the elastic axis lies a semichords
//! aft of mid-chord. Plunge h is positive down, pitch α positive nose-up:
//!
//! ```text
//! m ḧ + S_α α̈ + K_h h = −L,      S_α ḧ + I_α α̈ + K_α α = M_ea,
//! L    = πρb²(ḧ + Uα̇ − baα̈) + 2πρUb C(k) Q,
//! M_ea = πρb²[ba ḧ − Ub(½ − a)α̇ − b²(⅛ + a²)α̈] + 2πρUb²(a + ½) C(k) Q,
//! Q    = ḣ + Uα + b(½ − a)α̇   (U times the angle of attack at the three-quarter chord),
//! ```
//!
//! Theodorsen's loads (Bisplinghoff, Ashley & Halfman eq. 5-308; Hodges & Pierce §5.5 with
//! their moment about the elastic axis): L up, M_ea nose-up. The signs are fixed by the
//! quasi-steady limit C = 1, ω → 0: L = 2πρU²bα (lift up for nose-up pitch) and
//! M_ea = (½ + a)bL (the lift acts at the quarter chord, (½ + a)b ahead of the elastic
//! axis), which the steady model below uses alone and which gives the divergence speed.
//!
//! # The free flap
//!
//! With `flap.is_free()` (c_f > 0, hinge `spring`) the flap angle β (trailing edge down,
//! relative to the chord) is a third degree of freedom, Theodorsen's section of NACA
//! Rep. 496: hinge at c = 1 − 2c_f, S_β = m x_β and I_β = m r_β² about it (m the whole
//! section's mass; I_α and S_α stay the whole section's), K_β = I_β ω_β². The kinetic
//! energy T = ½[m ḣ² + 2S_α ḣα̇ + I_α α̇² + 2S_β ḣβ̇ + 2(I_β + b(c − a)S_β)α̇β̇ + I_β β̇²]
//! gives the mass matrix, and L, M_ea and the hinge moment M_β are Theodorsen's with his
//! T-functions ([`crate::reference::flap_theory`], whose module doc has them in full):
//! the plunge and pitch rows gain the flap's terms, Q gains (T₁₀/π)Uβ + (T₁₁/2π)bβ̇, and
//! the β row is I_β β̈ + S_β ḧ + (I_β + b(c − a)S_β)α̈ + K_β β = M_β. A locked or absent
//! flap leaves the plunge–pitch section, bit for bit.
//!
//! The aerodynamic models ([`SectionAero`]):
//!
//! * `Theodorsen`: exact C(k) ([`crate::reference::theodorsen::theodorsen`]). Branches by the p-k
//!   method: for each speed U, motion e^{pt} and C evaluated at k = Im p · b/U; the p-k
//!   equations det(p²M + pB(C) + K(C)) = 0 are solved to |Δp| ≤ 1e-13 by Newton's method
//!   in (Re p, Im p) from the previous speed's root (the classic iteration — solve with C
//!   frozen, update k, repeat — converges to the same p but cycles between two close
//!   roots). Re p is the p-k damping estimate (only its zero is exact); the flutter
//!   point, where it vanishes, is exactly Theodorsen's flutter determinant at p = iω (the
//!   V-g/U-g solution at g = 0). An aperiodic root (Im p = 0, C = 1) is the real root of
//!   the steady equations. Where a heavily damped branch has no p-k solution (past a fold
//!   of the p-k equations) the frozen-C root at its last frequency is shown and flagged in
//!   [`Branch::converged`]; no such point was met on Table 1 or on 300 random
//!   sections up to U = 5; with a free flap, on 8 of 292 random sections, never at the
//!   flutter crossing. Past such a fold Newton's method can find a neighbouring
//!   branch's root; two branches are never left on one root (the one that jumped takes
//!   its frozen-C root, flagged).
//! * `Jones`: R.T. Jones' two-lag C(k) ([`crate::reference::theodorsen::JONES`]) as two aerodynamic
//!   states ẋᵢ = Q − bᵢ(U/b)xᵢ, circulatory lift 2πρUb[(1 − A₁ − A₂)Q + Σ Aᵢbᵢ(U/b)xᵢ], the
//!   non-circulatory terms in the mass, damping and stiffness: a real state space
//!   ẋ = A(U)x of size 6 (8 with the flap, whose downwash terms in Q drive the same two
//!   lag states) and the P-method (true damping).
//! * `Steady`: L = 2πρU²bα, M_ea = (½ + a)bL and nothing else (no apparent mass, no
//!   aerodynamic damping): a 4-state P-method. With the flap, the quasi-steady loads of α
//!   and β: L = 2πρU²b(α + (T₁₀/π)β), its moments about the elastic axis and the hinge,
//!   and the flap's steady moments −ρU²b²(T₄ + T₁₀)β and −ρU²b²(T₅ − T₄T₁₀)β/π (6 states).
//!
//! The structural branches start at the natural frequencies at U = 0: in vacuo for
//! `Steady`, with the fluid's apparent mass πρb²[[1, −ba], [−ba, b²(⅛ + a²)]] (with the
//! flap's, flap_theory's) for `Theodorsen` and `Jones` (still air still loads the
//! section: for Table 1 the frequencies are 2.4 % and 1.3 % below the in-vacuo ones).
//! They are followed in U from 0 through the given speeds by eigenvalue (and for the
//! P-method eigenvector) continuity, halving a step wherever the match is not clear (a
//! match is clear when the best assignment of the branches to distinct roots, over
//! every ordering of every choice of roots, costs less than half the second best;
//! cost = |Δλ| + 1 − |cos∠(v, v′)|), never by sorting. Branch 0 is the bending-like one
//! (ω ≈ σ at U = 0), branch 1 the torsion-like one (ω ≈ 1); with the flap, branch 2 is
//! the flap-like one, the mode with the largest share of its strain energy in the hinge
//! spring (K_β|β|² over Σ K_j|q_j|²), and branches 0 and 1 the other two by frequency.
//! The flap's mode starts above ω_β when the wing's motion lightens it (the inertia
//! coupling: 2.18 for Table 1 with the default flap, ω_β = 1.5).
//!
//! Flutter is the lowest speed, from U = 0 up to the last given speed, where the damping of
//! a branch crosses zero upward while its frequency is nonzero; the crossing is bracketed
//! on the followed path (0, then the given speeds; a crossing and recrossing between two
//! given speeds is not seen) and refined by bisection in U to 1e-10·max(1, U). A root is
//! unstable when Re λ > 1e-12|λ|, for the undamped steady model Re λ > 1e-7|λ| (its
//! damping leaves zero only at a coalescence, as √(U − U_F), where round-off alone gives
//! the two close roots real parts of 1e-12; the larger threshold moves U_F by ~1e-14 and
//! keeps ω_F from being read off one of the two not yet merged roots; where a branch's
//! damping leaves zero very slowly the 1e-12 moves U_F by 1e-12|λ|/(dRe λ/dU): a free
//! flap can make a branch neutral at U ≈ 0.01, with dRe λ/dU ~ 1e-5, and there U_F came
//! out 7e-6 and 1.6e-3 of itself high on the two such sections seen). On 392 random flap
//! sections U_F (Theodorsen and Jones) agrees with a V-g solution to 1e-6 but for one of
//! those. Divergence
//! is the static loss of pitch stiffness, K_α − (½ + a)·2πρU²b² = 0, i.e.
//! U_D = r_α √(μ̃/(1 + 2a)) in these units; it is the same for all three models (C(0) = 1)
//! and is reported whatever the speed range, or `None` when 1 + 2a ≤ 0 (elastic axis at or
//! ahead of the quarter chord). With the free flap h drops out of the static problem and
//! the static stiffness in (α, β) is diag(K_α, K_β) + U²A, A the steady loads moved to the
//! left (A_αα = −2π(½ + a), A_αβ = T₄ + T₁₀ − (1 + 2a)T₁₀, A_βα = T₁₂,
//! A_ββ = (T₅ − T₄T₁₀ + T₁₂T₁₀)/π): U_D is the square root of the smallest positive root
//! q of det = K_αK_β + q(K_αA_ββ + K_βA_αα) + q²(A_ααA_ββ − A_αβA_βα) = 0, or `None`
//! without one (for Table 1 with the default flap 2.8115, the floating flap's nose-up
//! moment taking 2.6 % off 2.8868).

use faer::{c64, Mat, Side};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::aeroelastic::flutter::{Branch, FlutterPoint};
use crate::case::Case;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::reference::flap_theory::{FlapFunctions, SectionLoads};
use crate::reference::theodorsen::{theodorsen, JONES};

/// The aerodynamic model of the typical section.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SectionAero {
    /// Exact Theodorsen C(k), p-k branches, exact flutter point.
    Theodorsen,
    /// R.T. Jones' two-lag approximation of C(k), P-method.
    Jones,
    /// Quasi-steady lift L = 2πρU²bα at the quarter chord, P-method.
    Steady,
}

impl SectionAero {
    /// Parses `theodorsen`, `jones` or `steady`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "theodorsen" => Ok(SectionAero::Theodorsen),
            "jones" => Ok(SectionAero::Jones),
            "steady" => Ok(SectionAero::Steady),
            other => {
                Err(Error::invalid("aero", crate::error::quoted(other), "one of \"theodorsen\", \"jones\", \"steady\""))
            }
        }
    }
}

/// Result of [`analyze`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionResult {
    /// The lowest flutter point up to the last given speed, if any; its branch is
    /// numbered as [`SectionResult::branches`]' modes (1 bending-like, 2 torsion-like,
    /// 3 flap-like).
    pub flutter: Option<FlutterPoint>,
    /// Divergence speed U_D/(bω_θ), or `None` when there is none (without a free flap:
    /// 1 + 2a ≤ 0).
    pub divergence: Option<f64>,
    /// The structural branches: bending-like (mode 1), torsion-like (mode 2) and, with a
    /// free flap, flap-like (mode 3), by their U = 0 start, at the given speeds. For p-k
    /// (Theodorsen) `converged` flags the speeds where the p-k equations have a solution
    /// near the branch; elsewhere the values are the frozen-C root at the last frequency,
    /// one p-k pass, and only indicative. For the P-method every flag is true.
    pub branches: Vec<Branch>,
    /// The mode number of the flap-like branch (3) when the flap is free; `None` for the
    /// plunge–pitch section.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flap_branch: Option<usize>,
}

impl SectionResult {
    /// What the branch of mode number `mode` is like: "bending", "torsion" or "flap".
    pub fn label(&self, mode: usize) -> &'static str {
        match mode {
            1 => "bending",
            2 => "torsion",
            _ if self.flap_branch == Some(mode) => "flap",
            _ => "other",
        }
    }
}

/// Flutter, divergence and the U-g/U-ω branches of the typical section with the
/// structure of `case` (`sigma`, `a`, `x_alpha`, `mass_ratio`, `r_alpha`, and the flap's
/// fields when it is free; checked where the case was made) at the given `speeds`
/// U/(bω_θ), which must be finite, positive and strictly increasing.
pub fn analyze(case: &Case, aero: SectionAero, speeds: &[f64]) -> Result<SectionResult> {
    let config = case.config();
    check_speeds(speeds)?;
    let section = Section::new(config);
    let model = Model { section, aero };

    // The path: U = 0 (the known start), substeps up to the first speed, then the speeds.
    let start = model.start()?;
    let substeps = 32;
    let mut path: Vec<f64> = (1..substeps).map(|i| speeds[0] * i as f64 / substeps as f64).collect();
    path.extend_from_slice(speeds);

    let n = section.n;
    let mut branches: Vec<Branch> = (0..n)
        .map(|b| Branch {
            mode: b + 1,
            speed: speeds.to_vec(),
            damping: Vec::with_capacity(speeds.len()),
            frequency: Vec::with_capacity(speeds.len()),
            converged: Vec::with_capacity(speeds.len()),
        })
        .collect();
    let mut flutter: Option<FlutterPoint> = None;
    let mut u_prev = 0.0;
    let mut roots_prev = start;
    for (index, &u) in path.iter().enumerate() {
        let roots = model.follow(u_prev, &roots_prev, u)?;
        let crossing = (0..n).any(|b| {
            let (r0, r1) = (roots_prev[b].lambda, roots[b].lambda);
            !model.fluttering(r0) && model.fluttering(r1) && roots_prev[b].converged && roots[b].converged
        });
        if flutter.is_none() && crossing && !roots_prev.iter().any(|r| model.flutters(r)) {
            flutter = Some(model.refine_flutter(u_prev, &roots_prev, u, &roots)?);
        }
        if index + 1 >= substeps {
            for b in 0..n {
                branches[b].damping.push(roots[b].lambda.re);
                branches[b].frequency.push(roots[b].lambda.im);
                branches[b].converged.push(roots[b].converged);
            }
        }
        u_prev = u;
        roots_prev = roots;
    }
    let flap_branch = section.flap.is_some().then_some(3);
    Ok(SectionResult { flutter, divergence: section.divergence(), branches, flap_branch })
}

/// Refuses an empty, non-finite, non-positive or not strictly increasing speed list.
fn check_speeds(speeds: &[f64]) -> Result<()> {
    if speeds.is_empty() {
        return Err(Error::invalid("speeds", "[]", "at least one speed"));
    }
    for (i, &u) in speeds.iter().enumerate() {
        if !(u.is_finite() && u > 0.0) {
            return Err(Error::invalid("speeds", format!("{u} at index {i}"), "finite positive speeds U/(b ω_θ)"));
        }
        if i > 0 && u <= speeds[i - 1] {
            return Err(Error::invalid(
                "speeds",
                format!("{u} at index {i} after {}", speeds[i - 1]),
                "strictly increasing speeds",
            ));
        }
    }
    Ok(())
}

/// The dimensionless section (b = ρ = ω_θ = 1).
#[derive(Debug, Clone, Copy)]
struct Section {
    /// Degrees of freedom: 2 (h, α) or, with a free flap, 3 (h, α, β).
    n: usize,
    m: f64,
    s: f64,
    i: f64,
    kh: f64,
    ka: f64,
    a: f64,
    flap: Option<FlapSection>,
}

/// The free flap: its inertia about the hinge, its spring, and Theodorsen's loads.
#[derive(Debug, Clone, Copy)]
struct FlapSection {
    /// S_β = m x_β.
    s: f64,
    /// I_β = m r_β².
    i: f64,
    /// K_β = I_β ω_β².
    k: f64,
    /// The hinge c = 1 − 2c_f.
    c: f64,
    loads: SectionLoads,
}

impl Section {
    fn new(c: &Config) -> Self {
        let m = c.mass_ratio * PI;
        let i = m * c.r_alpha * c.r_alpha;
        let flap = c.flap.is_free().then(|| {
            let f = &c.flap;
            let (s, i) = (m * f.unbalance, m * f.gyration * f.gyration);
            let hinge = f.hinge_position();
            let w = f.frequency_ratio;
            FlapSection { s, i, k: i * w * w, c: hinge, loads: FlapFunctions::new(hinge, c.a).loads() }
        });
        let n = if flap.is_some() { 3 } else { 2 };
        Section { n, m, s: m * c.x_alpha, i, kh: m * c.sigma * c.sigma, ka: i, a: c.a, flap }
    }

    /// Mass matrix, with the apparent mass of the fluid if asked (the first n × n).
    fn mass(&self, apparent: bool) -> Mat3 {
        let f = if apparent { PI } else { 0.0 };
        let a = self.a;
        let mut m = [[0.0; 3]; 3];
        m[0][0] = self.m + f;
        m[0][1] = self.s - f * a;
        m[1][0] = self.s - f * a;
        m[1][1] = self.i + f * (0.125 + a * a);
        if let Some(fl) = &self.flap {
            // T = ½[m ḣ² + 2S_α ḣα̇ + I_α α̇² + 2S_β ḣβ̇ + 2(I_β + (c − a)S_β)α̇β̇ + I_β β̇²].
            let cross = fl.i + (fl.c - a) * fl.s;
            let structure = [[0.0, 0.0, fl.s], [0.0, 0.0, cross], [fl.s, cross, fl.i]];
            for (r, row) in structure.iter().enumerate() {
                for col in 0..3 {
                    if r == 2 || col == 2 {
                        m[r][col] = row[col] + if apparent { fl.loads.mass[r][col] } else { 0.0 };
                    }
                }
            }
        }
        m
    }

    /// The springs K_h, K_α (and K_β).
    fn stiffness(&self) -> [f64; 3] {
        [self.kh, self.ka, self.flap.map_or(0.0, |f| f.k)]
    }

    /// Static divergence speed. Without a flap K_α = (½ + a)·2πU². With a free flap h
    /// drops out of the static problem and U_D is the lowest U where the 2 × 2 static
    /// stiffness in (α, β), diag(K_α, K_β) + U²A with A the steady (C = 1) aerodynamic
    /// stiffness, is singular: the smallest positive root q = U² of
    /// det = K_αK_β + q(K_αA_ββ + K_βA_αα) + q²(A_ααA_ββ − A_αβA_βα).
    fn divergence(&self) -> Option<f64> {
        let Some(fl) = &self.flap else {
            let arm = 0.5 + self.a;
            return (arm > 0.0).then(|| (self.ka / (2.0 * PI * arm)).sqrt());
        };
        let l = &fl.loads;
        let static_aero = |r: usize, col: usize| l.stiffness[r][col] + 2.0 * PI * l.rows[r] * l.angle[col];
        let (aaa, aab, aba, abb) = (static_aero(1, 1), static_aero(1, 2), static_aero(2, 1), static_aero(2, 2));
        let c2 = aaa * abb - aab * aba;
        let c1 = self.ka * abb + fl.k * aaa;
        let c0 = self.ka * fl.k;
        smallest_positive_root(c2, c1, c0).map(f64::sqrt)
    }

    /// Row weights of a lift L in the equations [h; α; β] written as M q̈ + … = [−L; M_ea;
    /// M_β] and moved to the left: +L in the plunge row, −(½ + a)L in the pitch row,
    /// T₁₂/2π times the circulatory L in the flap row.
    fn lift_rows(&self) -> [f64; 3] {
        [1.0, -(0.5 + self.a), self.flap.map_or(0.0, |f| f.loads.rows[2])]
    }

    /// Q = ḣ + Uα + (½ − a)α̇ (+ (T₁₀/π)Uβ + (T₁₁/2π)β̇): weights on q̇ and on q.
    fn downwash(&self, u: f64) -> ([f64; 3], [f64; 3]) {
        match &self.flap {
            None => ([1.0, 0.5 - self.a, 0.0], [0.0, u, 0.0]),
            Some(f) => ([1.0, 0.5 - self.a, f.loads.rate[2]], [0.0, u, u * f.loads.angle[2]]),
        }
    }

    /// Adds the flap's non-circulatory damping and stiffness (its row and column) at speed
    /// u: those of h and α are the plunge–pitch section's, added where they are.
    fn add_flap_terms<T: From<f64> + std::ops::AddAssign>(
        &self,
        u: f64,
        damp: &mut [[T; 3]; 3],
        stiff: &mut [[T; 3]; 3],
    ) {
        let Some(fl) = &self.flap else { return };
        for r in 0..3 {
            for col in 0..3 {
                if r == 2 || col == 2 {
                    damp[r][col] += T::from(u * fl.loads.damping[r][col]);
                    stiff[r][col] += T::from(u * u * fl.loads.stiffness[r][col]);
                }
            }
        }
    }
}

/// The smallest positive root of c₂x² + c₁x + c₀ (c₀ > 0), if any.
fn smallest_positive_root(c2: f64, c1: f64, c0: f64) -> Option<f64> {
    let roots: Vec<f64> = if c2.abs() <= 1e-14 * (c1.abs() + c0.abs()) {
        vec![-c0 / c1]
    } else {
        let disc = c1 * c1 - 4.0 * c2 * c0;
        if disc < 0.0 {
            return None;
        }
        // Stable form: t = −½(c₁ + sgn(c₁)√disc), roots t/c₂ and c₀/t.
        let t = -0.5 * (c1 + c1.signum() * disc.sqrt());
        vec![t / c2, c0 / t]
    };
    roots.into_iter().filter(|x| x.is_finite() && *x > 0.0).min_by(f64::total_cmp)
}

/// A 3 × 3 real matrix (the first n × n used).
type Mat3 = [[f64; 3]; 3];

/// A 3 × 3 complex matrix (the first n × n used).
type Mat3c = [[c64; 3]; 3];

/// Inverse of the first n × n (n = 2 or 3) of a real matrix.
fn inverse(m: Mat3, n: usize) -> Mat3 {
    if n == 2 {
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let mut out = [[0.0; 3]; 3];
        out[0][0] = m[1][1] / det;
        out[0][1] = -m[0][1] / det;
        out[1][0] = -m[1][0] / det;
        out[1][1] = m[0][0] / det;
        return out;
    }
    let det = det3(&m);
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (col, v) in row.iter_mut().enumerate() {
            // The adjugate: the cofactor of (col, r).
            let (r0, r1) = ((col + 1) % 3, (col + 2) % 3);
            let (c0, c1) = ((r + 1) % 3, (r + 2) % 3);
            *v = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
        }
    }
    out
}

/// Determinant of a 3 × 3 matrix.
fn det3<T: Copy + std::ops::Mul<Output = T> + std::ops::Sub<Output = T> + std::ops::Add<Output = T>>(
    m: &[[T; 3]; 3],
) -> T {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// A followed root: eigenvalue and (P-method) unit eigenvector.
#[derive(Debug, Clone)]
struct Root {
    lambda: c64,
    vector: Vec<c64>,
    /// False for a p-k branch where the p-k equations have no solution near it.
    converged: bool,
}

struct Model {
    section: Section,
    aero: SectionAero,
}

/// Smallest step, as a fraction of the interval, the branch following halves down to.
const MIN_STEP_FRACTION: f64 = 1.0 / 16384.0;

impl Model {
    fn apparent_mass(&self) -> bool {
        self.aero != SectionAero::Steady
    }

    /// The structural roots at U = 0: bending-like, torsion-like, then (with a free flap)
    /// flap-like.
    fn start(&self) -> Result<Vec<Root>> {
        let sec = &self.section;
        let n = sec.n;
        match self.aero {
            SectionAero::Theodorsen if n == 2 => {
                let w = natural_frequencies(sec.mass(true), sec.kh, sec.ka);
                Ok(w.iter().map(|&w| Root { lambda: c64::new(0.0, w), vector: Vec::new(), converged: true }).collect())
            }
            SectionAero::Theodorsen => {
                let modes = natural_modes3(sec.mass(true), sec.stiffness())?;
                let order = flap_last(&modes);
                Ok(order
                    .iter()
                    .map(|&j| Root { lambda: c64::new(0.0, modes[j].0), vector: Vec::new(), converged: true })
                    .collect())
            }
            _ => {
                let mut roots: Vec<Root> =
                    self.p_method_roots(0.0)?.into_iter().filter(|r| r.lambda.im > 1e-9).collect();
                if roots.len() != n {
                    return Err(Error::Numerical {
                        what: format!("typical section: {} oscillatory roots at U = 0, expected {n}", roots.len()),
                    });
                }
                roots.sort_by(|x, y| x.lambda.im.total_cmp(&y.lambda.im));
                if n == 2 {
                    return Ok(roots);
                }
                // The flap-like root: the largest share of the strain energy in the hinge
                // spring, K_jj|q_j|² over its sum, of the displacement part of the vector.
                let k = sec.stiffness();
                let modes: Vec<(f64, f64)> = roots
                    .iter()
                    .map(|r| {
                        let energy: Vec<f64> = (0..n).map(|j| k[j] * r.vector[j].norm_sqr()).collect();
                        (r.lambda.im, energy[2] / energy.iter().sum::<f64>())
                    })
                    .collect();
                Ok(flap_last(&modes).into_iter().map(|j| roots[j].clone()).collect())
            }
        }
    }

    /// The real state matrix of the P-method models at speed u: x = [q, q̇, x₁, x₂] with
    /// q = [h, α] or [h, α, β] (the lag states only for Jones).
    fn state_matrix(&self, u: f64) -> Mat<f64> {
        let sec = &self.section;
        let n = sec.n;
        let lags = if self.aero == SectionAero::Jones { 2 } else { 0 };
        let size = 2 * n + lags;
        let minv = inverse(sec.mass(self.apparent_mass()), n);
        let rows = sec.lift_rows();
        let (wd, ws) = sec.downwash(u);
        let springs = sec.stiffness();
        let mut damp = [[0.0; 3]; 3];
        let mut stiff = [[0.0; 3]; 3];
        for (j, &k) in springs.iter().enumerate().take(n) {
            stiff[j][j] = k;
        }
        let mut lag = [[0.0; 2]; 3];
        match self.aero {
            SectionAero::Steady => {
                // L = 2πU²(α + (T₁₀/π)β), its moments, and the flap's steady
                // non-circulatory moments.
                for r in 0..n {
                    for col in 1..n {
                        stiff[r][col] += rows[r] * 2.0 * PI * u * ws[col];
                    }
                }
                if let Some(fl) = &sec.flap {
                    for r in 1..3 {
                        stiff[r][2] += u * u * fl.loads.stiffness[r][2];
                    }
                }
            }
            _ => {
                // Non-circulatory damping: πUα̇ in L, −πU(½ − a)α̇ in M_ea.
                damp[0][1] += PI * u;
                damp[1][1] += PI * u * (0.5 - sec.a);
                sec.add_flap_terms(u, &mut damp, &mut stiff);
                let direct = 1.0 - JONES[0].0 - JONES[1].0;
                for r in 0..n {
                    for c in 0..n {
                        damp[r][c] += rows[r] * 2.0 * PI * u * direct * wd[c];
                        stiff[r][c] += rows[r] * 2.0 * PI * u * direct * ws[c];
                    }
                    for (l, &(ai, bi)) in JONES.iter().enumerate() {
                        lag[r][l] = rows[r] * 2.0 * PI * u * ai * bi * u;
                    }
                }
            }
        }
        let mut a = Mat::<f64>::zeros(size, size);
        for r in 0..n {
            a[(r, n + r)] = 1.0;
            for c in 0..n {
                for k in 0..n {
                    a[(n + r, c)] -= minv[r][k] * stiff[k][c];
                    a[(n + r, n + c)] -= minv[r][k] * damp[k][c];
                }
            }
            for l in 0..lags {
                for k in 0..n {
                    a[(n + r, 2 * n + l)] -= minv[r][k] * lag[k][l];
                }
            }
        }
        for l in 0..lags {
            let row = 2 * n + l;
            for c in 0..n {
                a[(row, n + c)] = wd[c];
                a[(row, c)] = ws[c];
            }
            a[(row, row)] = -JONES[l].1 * u;
        }
        a
    }

    /// Eigenvalues with Im λ ≥ 0 and unit eigenvectors of the P-method state matrix.
    fn p_method_roots(&self, u: f64) -> Result<Vec<Root>> {
        let a = self.state_matrix(u);
        let evd = a.eigen().map_err(|e| Error::Numerical { what: format!("typical section eigenvalues: {e:?}") })?;
        let s = evd.S();
        let v = evd.U();
        let mut roots = Vec::new();
        for j in 0..a.nrows() {
            let lambda = s[j];
            if !(lambda.re.is_finite() && lambda.im.is_finite()) {
                return Err(Error::Numerical { what: format!("typical section: eigenvalue {lambda} at U = {u}") });
            }
            if lambda.im < 0.0 {
                continue;
            }
            let col: Vec<c64> = (0..a.nrows()).map(|i| v[(i, j)]).collect();
            let norm = col.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            roots.push(Root { lambda, vector: col.iter().map(|z| *z / norm).collect(), converged: true });
        }
        Ok(roots)
    }

    /// Mass, damping and stiffness of the Theodorsen model with C given: the equations
    /// (p²M + pB + K)q = 0 for motion e^{pt} (the first n × n).
    fn pk_matrices(&self, u: f64, c: c64) -> (Mat3, Mat3c, Mat3c) {
        let sec = &self.section;
        let n = sec.n;
        let rows = sec.lift_rows();
        let (wd, ws) = sec.downwash(u);
        let zero = c64::new(0.0, 0.0);
        let mut damp = [[zero; 3]; 3];
        let mut stiff = [[zero; 3]; 3];
        for (j, &k) in sec.stiffness().iter().enumerate().take(n) {
            stiff[j][j] = c64::new(k, 0.0);
        }
        // Non-circulatory damping: πUα̇ in L, −πU(½ − a)α̇ in M_ea.
        damp[0][1] += PI * u;
        damp[1][1] += PI * u * (0.5 - sec.a);
        sec.add_flap_terms(u, &mut damp, &mut stiff);
        for r in 0..n {
            for col in 0..n {
                damp[r][col] += c * (rows[r] * 2.0 * PI * u * wd[col]);
                stiff[r][col] += c * (rows[r] * 2.0 * PI * u * ws[col]);
            }
        }
        (sec.mass(true), damp, stiff)
    }

    /// The 2n roots p of det(p²M + pB + K) = 0 with C frozen.
    fn pk_roots(&self, u: f64, c: c64) -> Result<Vec<c64>> {
        let n = self.section.n;
        let (mass, damp, stiff) = self.pk_matrices(u, c);
        let minv = inverse(mass, n);
        let mut a = Mat::<c64>::zeros(2 * n, 2 * n);
        for r in 0..n {
            a[(r, n + r)] = c64::new(1.0, 0.0);
            for col in 0..n {
                for k in 0..n {
                    a[(n + r, col)] -= stiff[k][col] * minv[r][k];
                    a[(n + r, n + col)] -= damp[k][col] * minv[r][k];
                }
            }
        }
        let roots = a
            .eigenvalues()
            .map_err(|e| Error::Numerical { what: format!("typical section p-k eigenvalues: {e:?}") })?;
        if roots.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(Error::Numerical { what: format!("typical section: p-k eigenvalue not finite at U = {u}") });
        }
        Ok(roots)
    }

    /// The p-k residual det(p²M + pB(C) + K(C)) / det M with C = C(Im p · b/U).
    fn pk_residual(&self, u: f64, p: c64) -> c64 {
        self.pk_residual_with(u, p, theodorsen(p.im / u))
    }

    /// [`Model::pk_residual`] with C given: for a p whose Im p is the one C was
    /// evaluated at (Newton's real-direction differences), the same double.
    fn pk_residual_with(&self, u: f64, p: c64, c: c64) -> c64 {
        let (mass, damp, stiff) = self.pk_matrices(u, c);
        let d = |r: usize, col: usize| p * p * mass[r][col] + p * damp[r][col] + stiff[r][col];
        if self.section.n == 2 {
            let det_m = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
            return (d(0, 0) * d(1, 1) - d(0, 1) * d(1, 0)) / det_m;
        }
        let dm: Mat3c = std::array::from_fn(|r| std::array::from_fn(|col| d(r, col)));
        det3(&dm) / det3(&mass)
    }

    /// The p-k solution at speed u nearest the estimate p0: p = σ + iω with
    /// det(p²M + pB + K) = 0 and C evaluated at k = ωb/U. Solved by Newton's method in
    /// (σ, ω) (central differences), which converges where the classic fixed-point
    /// iteration (solve with C frozen, update k, repeat) cycles between two close roots.
    /// Returns p and the frozen-C roots at the solution (p is one of them), or `None` when
    /// Newton's method does not converge: the estimate was poor, or past a fold of the p-k
    /// equations a heavily damped branch has no p-k solution at all.
    fn pk_solve(&self, u: f64, p0: c64) -> Result<Option<(c64, Vec<c64>)>> {
        let mut p = p0;
        let mut converged = false;
        for _ in 0..40 {
            // C(k) once for p and its real-direction neighbours (the same Im p, so the
            // same k: two of the five Theodorsen evaluations of a Newton step saved).
            let c = theodorsen(p.im / u);
            let f = self.pk_residual_with(u, p, c);
            let h = 1e-6 * p.norm().max(1.0);
            let hr = c64::new(h, 0.0);
            let hi = c64::new(0.0, h);
            let fs = (self.pk_residual_with(u, p + hr, c) - self.pk_residual_with(u, p - hr, c)) / (2.0 * h);
            let fw = (self.pk_residual(u, p + hi) - self.pk_residual(u, p - hi)) / (2.0 * h);
            // [Re fs, Re fw; Im fs, Im fw] (dσ, dω) = −(Re f, Im f)
            let det = fs.re * fw.im - fw.re * fs.im;
            if !(det.is_finite() && det != 0.0) {
                return Ok(None);
            }
            let ds = (-f.re * fw.im + fw.re * f.im) / det;
            let dw = (-fs.re * f.im + fs.im * f.re) / det;
            let mut dp = c64::new(ds, dw);
            // A trust region keeps a poor first step from jumping to another root.
            let limit = 0.25 * p.norm().max(0.1);
            if dp.norm() > limit {
                dp *= limit / dp.norm();
            }
            p += dp;
            if !(p.re.is_finite() && p.im.is_finite()) {
                return Ok(None);
            }
            if dp.norm() <= 1e-13 * p.norm().max(1.0) {
                converged = true;
                break;
            }
        }
        if !converged && p.im.abs() < 1e-6 * p.norm().max(1.0) {
            // An aperiodic root: Newton oscillates about Im p = 0, where C(k) = 1 + O(k ln k)
            // has an infinite slope. The solution is the real root of the steady (C = 1)
            // equations nearest p.
            let roots = self.pk_roots(u, c64::new(1.0, 0.0))?;
            let nearest = *roots.iter().min_by(|x, y| (**x - p).norm().total_cmp(&(**y - p).norm())).expect("2n roots");
            if nearest.im.abs() <= 1e-8 * nearest.norm().max(1.0) && (nearest - p).norm() < 1e-6 * p.norm().max(1.0) {
                return Ok(Some((c64::new(nearest.re, 0.0), roots)));
            }
        }
        let roots = self.pk_roots(u, theodorsen(p.im / u))?;
        let gap = roots.iter().map(|z| (*z - p).norm()).fold(f64::INFINITY, f64::min);
        if !converged && gap > 1e-10 * p.norm().max(1.0) {
            return Ok(None);
        }
        Ok(Some((p, roots)))
    }

    /// The followed roots at u1 from those at u0, or `None` when the match is not clear
    /// (unless `force`).
    fn step(&self, u1: f64, prev: &[Root], force: bool) -> Result<Option<Vec<Root>>> {
        match self.aero {
            SectionAero::Theodorsen => {
                let mut out = Vec::with_capacity(prev.len());
                for r in prev {
                    let Some((p, roots)) = self.pk_solve(u1, r.lambda)? else {
                        // No p-k solution from this estimate: first suspect the step, then
                        // take the frozen-C root at the last frequency (one p-k pass).
                        if !force && r.converged {
                            return Ok(None);
                        }
                        let roots = self.pk_roots(u1, theodorsen(r.lambda.im / u1))?;
                        let nearest = *roots
                            .iter()
                            .min_by(|x, y| (**x - r.lambda).norm().total_cmp(&(**y - r.lambda).norm()))
                            .expect("2n roots");
                        out.push(Root { lambda: nearest, vector: Vec::new(), converged: false });
                        continue;
                    };
                    // The converged root among the frozen-C roots, and the nearest other one.
                    let own = (0..roots.len())
                        .min_by(|&i, &j| (roots[i] - p).norm().total_cmp(&(roots[j] - p).norm()))
                        .expect("2n roots");
                    let d = (p - r.lambda).norm();
                    let other = (0..roots.len())
                        .filter(|&j| j != own)
                        .map(|j| (roots[j] - r.lambda).norm())
                        .fold(f64::INFINITY, f64::min);
                    if !force && d > 0.5 * other {
                        return Ok(None);
                    }
                    out.push(Root { lambda: p, vector: Vec::new(), converged: true });
                }
                // Two branches on one root: past a fold of the p-k equations a heavily damped
                // branch has no solution of its own and Newton's method finds its
                // neighbour's. First suspect the step; at the smallest step, or when the
                // branch had no solution already, it has none: the frozen-C root at its last
                // frequency (one p-k pass), not its neighbour's.
                while let Some((i, j)) = (0..out.len())
                    .flat_map(|i| (i + 1..out.len()).map(move |j| (i, j)))
                    .find(|&(i, j)| (out[i].lambda - out[j].lambda).norm() <= 1e-8)
                {
                    let moved = |b: usize| (out[b].lambda - prev[b].lambda).norm();
                    let jumper = match (prev[i].converged, prev[j].converged) {
                        (true, false) => j,
                        (false, true) => i,
                        _ if moved(j) >= moved(i) => j,
                        _ => i,
                    };
                    if !force && prev[jumper].converged {
                        return Ok(None);
                    }
                    let taken: Vec<c64> = (0..out.len()).filter(|&b| b != jumper).map(|b| out[b].lambda).collect();
                    let last = prev[jumper].lambda;
                    let roots = self.pk_roots(u1, theodorsen(last.im / u1))?;
                    let Some(own) = roots
                        .iter()
                        .filter(|z| taken.iter().all(|t| (**z - *t).norm() > 1e-8))
                        .min_by(|x, y| (**x - last).norm().total_cmp(&(**y - last).norm()))
                    else {
                        return Ok(force.then_some(out));
                    };
                    out[jumper] = Root { lambda: *own, vector: Vec::new(), converged: false };
                }
                Ok(Some(out))
            }
            _ => {
                let cand = self.p_method_roots(u1)?;
                if cand.len() < prev.len() {
                    return Err(Error::Numerical {
                        what: format!("typical section: {} roots with Im λ ≥ 0 at U = {u1}", cand.len()),
                    });
                }
                // cost[i][j]: eigenvalue distance plus eigenvector misalignment.
                let cost: Vec<Vec<f64>> = prev
                    .iter()
                    .map(|r| {
                        cand.iter()
                            .map(|c| {
                                let dot: c64 = r.vector.iter().zip(&c.vector).map(|(x, y)| x.conj() * *y).sum();
                                (c.lambda - r.lambda).norm() + (1.0 - dot.norm()).max(0.0)
                            })
                            .collect()
                    })
                    .collect();
                // The best and second-best assignments of the branches to distinct roots
                // (every one of the n! orderings of every choice of n roots).
                let (best_cost, best, second) = best_assignment(&cost);
                if !force && best_cost > 0.5 * second {
                    return Ok(None);
                }
                Ok(Some(best.iter().map(|&j| cand[j].clone()).collect()))
            }
        }
    }

    /// Follows the roots from u0 to u1, halving the step where the match is not clear
    /// (down to 2⁻¹⁴ of the interval, where the best match is taken) and growing it again.
    fn follow(&self, u0: f64, prev: &[Root], u1: f64) -> Result<Vec<Root>> {
        let full = u1 - u0;
        let min_step = full * MIN_STEP_FRACTION;
        let mut u = u0;
        let mut roots = prev.to_vec();
        let mut h = full;
        while u < u1 {
            let target = if u + h >= u1 - 1e-3 * min_step { u1 } else { u + h };
            match self.step(target, &roots, h <= min_step)? {
                Some(r) => {
                    roots = r;
                    u = target;
                    h = (2.0 * h).min(full);
                }
                None => h *= 0.5,
            }
        }
        Ok(roots)
    }

    /// Bisection in U of an upward damping crossing between u_lo (no branch fluttering,
    /// roots `lo`) and u_hi. A point is unstable when any followed branch flutters: past a
    /// coalescence (the steady model) which of the two split roots a branch follows is
    /// arbitrary. A p-k branch without a p-k solution (its frozen-C root, only indicative)
    /// is not evidence either way.
    fn refine_flutter(&self, u_lo: f64, lo: &[Root], u_hi: f64, hi: &[Root]) -> Result<FlutterPoint> {
        let (mut u_lo, mut u_hi) = (u_lo, u_hi);
        let mut lo = lo.to_vec();
        let mut hi = hi.to_vec();
        while u_hi - u_lo > 1e-10 * u_hi.max(1.0) {
            let mid = 0.5 * (u_lo + u_hi);
            let r = self.follow(u_lo, &lo, mid)?;
            if r.iter().any(|x| self.flutters(x)) {
                u_hi = mid;
                hi = r;
            } else {
                u_lo = mid;
                lo = r;
            }
        }
        // The unstable branch at the upper end; its frequency (at a coalescence the roots
        // below U_F are ω ± c√(U_F − U) apart, above it they share ω).
        let b = (0..hi.len())
            .filter(|&i| self.flutters(&hi[i]))
            .max_by(|&i, &j| hi[i].lambda.re.total_cmp(&hi[j].lambda.re))
            .ok_or_else(|| Error::Numerical {
                what: "typical section: flutter bracket lost its unstable root".into(),
            })?;
        let (l0, l1) = (lo[b].lambda, hi[b].lambda);
        // Linear interpolation to Re λ = 0 inside the final bracket (a crossing through a
        // coalescence, Re λ ∝ √(U − U_F), has l0.re = 0: t = 0).
        let t = if l0.re < 0.0 && l1.re > l0.re { (-l0.re / (l1.re - l0.re)).clamp(0.0, 1.0) } else { 0.0 };
        let speed = u_lo + t * (u_hi - u_lo);
        let frequency = l1.im;
        Ok(FlutterPoint::crossing(speed, frequency, b + 1))
    }
}

impl Model {
    /// Re λ above which a root counts as unstable. With damping (Theodorsen, Jones) the
    /// damping crosses zero linearly in U and 1e-12·|λ| is just above round-off: it shifts
    /// U_F by ~1e-12/(dRe λ/dU). The undamped steady model can only leave the imaginary
    /// axis through a coalescence of two frequencies, where round-off already splits the
    /// two close roots into ±1e-12 real parts (their frequencies still ~1e-5 apart); there
    /// Re λ ∝ √(U − U_F) and 1e-7·|λ| shifts U_F by only ~1e-14.
    fn unstable(&self, lambda: c64) -> bool {
        let tol = if self.aero == SectionAero::Steady { 1e-7 } else { 1e-12 };
        lambda.re > tol * lambda.norm().max(1.0)
    }

    /// An unstable oscillatory root (a real one, Im λ = 0, is divergence, not flutter).
    fn fluttering(&self, lambda: c64) -> bool {
        self.unstable(lambda) && lambda.im > 1e-9 * lambda.norm().max(1.0)
    }

    /// A followed root that flutters: a P-method root, or a p-k solution (not a branch's
    /// frozen-C stand-in where the p-k equations have none).
    fn flutters(&self, root: &Root) -> bool {
        root.converged && self.fluttering(root.lambda)
    }
}

/// Natural frequencies of det(K − ω²M) = 0 with K = diag(kh, ka), ascending (the first
/// 2 × 2 of `m`).
fn natural_frequencies(m: Mat3, kh: f64, ka: f64) -> [f64; 2] {
    let a = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let b = -(kh * m[1][1] + ka * m[0][0]);
    let c = kh * ka;
    let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
    // Stable quadratic roots (all coefficients' signs known: a, c > 0, b < 0).
    let q = -0.5 * (b - disc);
    let (l1, l2) = (c / q, q / a);
    let (lo, hi) = if l1 < l2 { (l1, l2) } else { (l2, l1) };
    [lo.sqrt(), hi.sqrt()]
}

/// The three natural modes of det(K − ω²M) = 0, K = diag(k): (ω, the share of the strain
/// energy in the hinge spring), ascending in ω. With y = K^{1/2}φ the problem is
/// K^{-1/2}MK^{-1/2} y = y/ω², and the spring's share of φᵀKφ is y_β² for a unit y.
fn natural_modes3(m: Mat3, k: [f64; 3]) -> Result<Vec<(f64, f64)>> {
    let scale: Vec<f64> = k.iter().map(|x| 1.0 / x.sqrt()).collect();
    let b = Mat::<f64>::from_fn(3, 3, |r, col| scale[r] * m[r][col] * scale[col]);
    let eig = b
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| Error::Numerical { what: format!("typical section natural modes: {e:?}") })?;
    let values = eig.S().column_vector();
    let vectors = eig.U();
    let mut modes: Vec<(f64, f64)> = (0..3)
        .map(|j| {
            let norm: f64 = (0..3).map(|r| vectors[(r, j)] * vectors[(r, j)]).sum();
            ((1.0 / values[j]).sqrt(), vectors[(2, j)] * vectors[(2, j)] / norm)
        })
        .collect();
    if modes.iter().any(|(w, share)| !(w.is_finite() && *w > 0.0 && share.is_finite())) {
        return Err(Error::Numerical { what: format!("typical section natural modes: {modes:?}") });
    }
    modes.sort_by(|x, y| x.0.total_cmp(&y.0));
    Ok(modes)
}

/// The order of three modes (ω, the flap's share), ascending in ω: the two with the
/// smaller shares (bending-like, torsion-like) in their order, then the flap-like one.
fn flap_last(modes: &[(f64, f64)]) -> Vec<usize> {
    let flap = (0..modes.len()).max_by(|&i, &j| modes[i].1.total_cmp(&modes[j].1)).expect("three modes");
    let mut order: Vec<usize> = (0..modes.len()).filter(|&j| j != flap).collect();
    order.push(flap);
    order
}

/// The cheapest assignment of the branches (rows of `cost`) to distinct candidates
/// (columns), by enumeration in lexicographic order: (its cost, the candidate of each
/// branch, the second-lowest cost).
fn best_assignment(cost: &[Vec<f64>]) -> (f64, Vec<usize>, f64) {
    fn visit(cost: &[Vec<f64>], chosen: &mut Vec<usize>, partial: f64, best: &mut (f64, Vec<usize>), second: &mut f64) {
        let b = chosen.len();
        if b == cost.len() {
            if partial < best.0 {
                *second = best.0;
                *best = (partial, chosen.clone());
            } else if partial < *second {
                *second = partial;
            }
            return;
        }
        for j in 0..cost[b].len() {
            if chosen.contains(&j) {
                continue;
            }
            chosen.push(j);
            visit(cost, chosen, partial + cost[b][j], best, second);
            chosen.pop();
        }
    }
    let mut best = (f64::INFINITY, Vec::new());
    let mut second = f64::INFINITY;
    visit(cost, &mut Vec::with_capacity(cost.len()), 0.0, &mut best, &mut second);
    (best.0, best.1, second)
}
