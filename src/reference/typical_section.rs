//! The 2-D plunge–pitch typical section: a flutter reference for teaching and for testing
//! the sweep machinery (docs/method.md §7).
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
//!   sections up to U = 5.
//! * `Jones`: R.T. Jones' two-lag C(k) ([`crate::reference::theodorsen::JONES`]) as two aerodynamic
//!   states ẋᵢ = Q − bᵢ(U/b)xᵢ, circulatory lift 2πρUb[(1 − A₁ − A₂)Q + Σ Aᵢbᵢ(U/b)xᵢ], the
//!   non-circulatory terms in the mass, damping and stiffness: a real state space
//!   ẋ = A(U)x of size 6 and the P-method (true damping).
//! * `Steady`: L = 2πρU²bα, M_ea = (½ + a)bL and nothing else (no apparent mass, no
//!   aerodynamic damping): a 4-state P-method.
//!
//! The structural branches start at the 2-DOF natural frequencies at U = 0: in vacuo for
//! `Steady`, with the fluid's apparent mass πρb²[[1, −ba], [−ba, b²(⅛ + a²)]] for
//! `Theodorsen` and `Jones` (still air still loads the section: for Table 1 the
//! frequencies are 2.4 % and 1.3 % below the in-vacuo ones). They are followed in U from 0 through the given speeds by eigenvalue
//! (and for the P-method eigenvector) continuity, halving a step wherever the match is
//! not clear (a match is clear when the best assignment of the two branches to distinct
//! roots costs less than half the second best; cost = |Δλ| + 1 − |cos∠(v, v′)|), never by
//! sorting. Branch 0 is the bending-like one (ω ≈ σ at U = 0), branch 1
//! the torsion-like one (ω ≈ 1).
//!
//! Flutter is the lowest speed, from U = 0 up to the last given speed, where the damping of
//! a branch crosses zero upward while its frequency is nonzero; the crossing is bracketed
//! on the followed path (0, then the given speeds; a crossing and recrossing between two
//! given speeds is not seen) and refined by bisection in U to 1e-10·max(1, U). A root is
//! unstable when Re λ > 1e-12|λ|, for the undamped steady model Re λ > 1e-7|λ| (its
//! damping leaves zero only at a coalescence, as √(U − U_F), where round-off alone gives
//! the two close roots real parts of 1e-12; the larger threshold moves U_F by ~1e-14 and
//! keeps ω_F from being read off one of the two not yet merged roots). Divergence
//! is the static loss of pitch stiffness, K_α − (½ + a)·2πρU²b² = 0, i.e.
//! U_D = r_α √(μ̃/(1 + 2a)) in these units; it is the same for all three models (C(0) = 1)
//! and is reported whatever the speed range, or `None` when 1 + 2a ≤ 0 (elastic axis at or
//! ahead of the quarter chord).

use faer::{c64, Mat};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::aeroelastic::flutter::{Branch, FlutterPoint};
use crate::case::Case;
use crate::config::Config;
use crate::error::{Error, Result};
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
    /// numbered as [`SectionResult::branches`]' modes (1 bending-like, 2 torsion-like).
    pub flutter: Option<FlutterPoint>,
    /// Divergence speed U_D/(bω_θ), or `None` when 1 + 2a ≤ 0.
    pub divergence: Option<f64>,
    /// The two structural branches: bending-like (mode 1), then torsion-like (mode 2), by
    /// their U = 0 start, at the given speeds. For p-k (Theodorsen) `converged` flags the
    /// speeds where the p-k equations have a solution near the branch; elsewhere the
    /// values are the frozen-C root at the last frequency, one p-k pass, and only
    /// indicative. For the P-method every flag is true.
    pub branches: Vec<Branch>,
}

/// Flutter, divergence and the U-g/U-ω branches of the typical section with the
/// structure of `case` (`sigma`, `a`, `x_alpha`, `mass_ratio`, `r_alpha`; checked where
/// the case was made) at the given `speeds` U/(bω_θ), which must be finite, positive and
/// strictly increasing.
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

    let mut branches: Vec<Branch> = (0..2)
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
        let crossing = (0..2).any(|b| {
            let (r0, r1) = (roots_prev[b].lambda, roots[b].lambda);
            !model.fluttering(r0) && model.fluttering(r1) && roots_prev[b].converged && roots[b].converged
        });
        if flutter.is_none() && crossing && !roots_prev.iter().any(|r| model.fluttering(r.lambda)) {
            flutter = Some(model.refine_flutter(u_prev, &roots_prev, u, &roots)?);
        }
        if index + 1 >= substeps {
            for b in 0..2 {
                branches[b].damping.push(roots[b].lambda.re);
                branches[b].frequency.push(roots[b].lambda.im);
                branches[b].converged.push(roots[b].converged);
            }
        }
        u_prev = u;
        roots_prev = roots;
    }
    Ok(SectionResult { flutter, divergence: section.divergence(), branches })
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
    m: f64,
    s: f64,
    i: f64,
    kh: f64,
    ka: f64,
    a: f64,
}

impl Section {
    fn new(c: &Config) -> Self {
        let m = c.mass_ratio * PI;
        let i = m * c.r_alpha * c.r_alpha;
        Section { m, s: m * c.x_alpha, i, kh: m * c.sigma * c.sigma, ka: i, a: c.a }
    }

    /// Mass matrix, with the apparent mass of the fluid if asked.
    fn mass(&self, apparent: bool) -> [[f64; 2]; 2] {
        let f = if apparent { PI } else { 0.0 };
        let a = self.a;
        [[self.m + f, self.s - f * a], [self.s - f * a, self.i + f * (0.125 + a * a)]]
    }

    /// Static divergence speed, K_α = (½ + a)·2πU².
    fn divergence(&self) -> Option<f64> {
        let arm = 0.5 + self.a;
        (arm > 0.0).then(|| (self.ka / (2.0 * PI * arm)).sqrt())
    }

    /// Row weights of a lift L in the equations [h; α] written as M q̈ + … = [−L; M_ea]
    /// and moved to the left: +L in the plunge row, −(½ + a)L in the pitch row.
    fn lift_rows(&self) -> [f64; 2] {
        [1.0, -(0.5 + self.a)]
    }

    /// Q = ḣ + Uα + (½ − a)α̇: weights on q̇ and on q.
    fn downwash(&self, u: f64) -> ([f64; 2], [f64; 2]) {
        ([1.0, 0.5 - self.a], [0.0, u])
    }
}

/// A 2 × 2 complex matrix.
type Mat2c = [[c64; 2]; 2];

/// Inverse of a 2 × 2 real matrix.
fn inverse2(m: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    [[m[1][1] / det, -m[0][1] / det], [-m[1][0] / det, m[0][0] / det]]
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

    /// The two structural roots at U = 0, bending-like first.
    fn start(&self) -> Result<Vec<Root>> {
        match self.aero {
            SectionAero::Theodorsen => {
                let w = natural_frequencies(self.section.mass(true), self.section.kh, self.section.ka);
                Ok(w.iter().map(|&w| Root { lambda: c64::new(0.0, w), vector: Vec::new(), converged: true }).collect())
            }
            _ => {
                let mut roots: Vec<Root> =
                    self.p_method_roots(0.0)?.into_iter().filter(|r| r.lambda.im > 1e-9).collect();
                if roots.len() != 2 {
                    return Err(Error::Numerical {
                        what: format!("typical section: {} oscillatory roots at U = 0, expected 2", roots.len()),
                    });
                }
                roots.sort_by(|x, y| x.lambda.im.total_cmp(&y.lambda.im));
                Ok(roots)
            }
        }
    }

    /// The real state matrix of the P-method models at speed u: x = [h, α, ḣ, α̇, x₁, x₂]
    /// (the lag states only for Jones).
    fn state_matrix(&self, u: f64) -> Mat<f64> {
        let sec = &self.section;
        let lags = if self.aero == SectionAero::Jones { 2 } else { 0 };
        let n = 4 + lags;
        let minv = inverse2(sec.mass(self.apparent_mass()));
        let rows = sec.lift_rows();
        let (wd, ws) = sec.downwash(u);
        let mut damp = [[0.0; 2]; 2];
        let mut stiff = [[sec.kh, 0.0], [0.0, sec.ka]];
        let mut lag = [[0.0; 2]; 2];
        match self.aero {
            SectionAero::Steady => {
                // L = 2πU²α.
                for r in 0..2 {
                    stiff[r][1] += rows[r] * 2.0 * PI * u * u;
                }
            }
            _ => {
                // Non-circulatory damping: πUα̇ in L, −πU(½ − a)α̇ in M_ea.
                damp[0][1] += PI * u;
                damp[1][1] += PI * u * (0.5 - sec.a);
                let direct = 1.0 - JONES[0].0 - JONES[1].0;
                for r in 0..2 {
                    for c in 0..2 {
                        damp[r][c] += rows[r] * 2.0 * PI * u * direct * wd[c];
                        stiff[r][c] += rows[r] * 2.0 * PI * u * direct * ws[c];
                    }
                    for (l, &(ai, bi)) in JONES.iter().enumerate() {
                        lag[r][l] = rows[r] * 2.0 * PI * u * ai * bi * u;
                    }
                }
            }
        }
        let mut a = Mat::<f64>::zeros(n, n);
        for r in 0..2 {
            a[(r, 2 + r)] = 1.0;
            for c in 0..2 {
                for k in 0..2 {
                    a[(2 + r, c)] -= minv[r][k] * stiff[k][c];
                    a[(2 + r, 2 + c)] -= minv[r][k] * damp[k][c];
                }
                if lags > 0 {
                    for k in 0..2 {
                        a[(2 + r, 4 + c)] -= minv[r][k] * lag[k][c];
                    }
                }
            }
        }
        for l in 0..lags {
            let row = 4 + l;
            for c in 0..2 {
                a[(row, 2 + c)] = wd[c];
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
    /// (p²M + pB + K)[h; α] = 0 for motion e^{pt}.
    fn pk_matrices(&self, u: f64, c: c64) -> ([[f64; 2]; 2], Mat2c, Mat2c) {
        let sec = &self.section;
        let rows = sec.lift_rows();
        let (wd, ws) = sec.downwash(u);
        let zero = c64::new(0.0, 0.0);
        let mut damp = [[zero; 2]; 2];
        let mut stiff = [[c64::new(sec.kh, 0.0), zero], [zero, c64::new(sec.ka, 0.0)]];
        // Non-circulatory damping: πUα̇ in L, −πU(½ − a)α̇ in M_ea.
        damp[0][1] += PI * u;
        damp[1][1] += PI * u * (0.5 - sec.a);
        for r in 0..2 {
            for col in 0..2 {
                damp[r][col] += c * (rows[r] * 2.0 * PI * u * wd[col]);
                stiff[r][col] += c * (rows[r] * 2.0 * PI * u * ws[col]);
            }
        }
        (sec.mass(true), damp, stiff)
    }

    /// The four roots p of det(p²M + pB + K) = 0 with C frozen.
    fn pk_roots(&self, u: f64, c: c64) -> Result<Vec<c64>> {
        let (mass, damp, stiff) = self.pk_matrices(u, c);
        let minv = inverse2(mass);
        let mut a = Mat::<c64>::zeros(4, 4);
        for r in 0..2 {
            a[(r, 2 + r)] = c64::new(1.0, 0.0);
            for col in 0..2 {
                for k in 0..2 {
                    a[(2 + r, col)] -= stiff[k][col] * minv[r][k];
                    a[(2 + r, 2 + col)] -= damp[k][col] * minv[r][k];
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
        let det_m = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
        (d(0, 0) * d(1, 1) - d(0, 1) * d(1, 0)) / det_m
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
            let nearest = *roots.iter().min_by(|x, y| (**x - p).norm().total_cmp(&(**y - p).norm())).expect("4 roots");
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
                            .expect("4 roots");
                        out.push(Root { lambda: nearest, vector: Vec::new(), converged: false });
                        continue;
                    };
                    // The converged root among the frozen-C roots, and the nearest other one.
                    let own = (0..roots.len())
                        .min_by(|&i, &j| (roots[i] - p).norm().total_cmp(&(roots[j] - p).norm()))
                        .expect("4 roots");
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
                let separated = (out[0].lambda - out[1].lambda).norm() > 1e-8;
                Ok((separated || force).then_some(out))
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
                // The best and second-best assignments of the two branches to distinct roots.
                let mut best = (f64::INFINITY, 0, 0);
                let mut second = f64::INFINITY;
                for j0 in 0..cand.len() {
                    for j1 in 0..cand.len() {
                        if j0 == j1 {
                            continue;
                        }
                        let total = cost[0][j0] + cost[1][j1];
                        if total < best.0 {
                            second = best.0;
                            best = (total, j0, j1);
                        } else if total < second {
                            second = total;
                        }
                    }
                }
                if !force && best.0 > 0.5 * second {
                    return Ok(None);
                }
                Ok(Some(vec![cand[best.1].clone(), cand[best.2].clone()]))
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
    /// arbitrary.
    fn refine_flutter(&self, u_lo: f64, lo: &[Root], u_hi: f64, hi: &[Root]) -> Result<FlutterPoint> {
        let (mut u_lo, mut u_hi) = (u_lo, u_hi);
        let mut lo = lo.to_vec();
        let mut hi = hi.to_vec();
        while u_hi - u_lo > 1e-10 * u_hi.max(1.0) {
            let mid = 0.5 * (u_lo + u_hi);
            let r = self.follow(u_lo, &lo, mid)?;
            if r.iter().any(|x| self.fluttering(x.lambda)) {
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
            .filter(|&i| self.fluttering(hi[i].lambda))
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
}

/// Natural frequencies of det(K − ω²M) = 0 with K = diag(kh, ka), ascending.
fn natural_frequencies(m: [[f64; 2]; 2], kh: f64, ka: f64) -> [f64; 2] {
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
