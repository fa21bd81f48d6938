//! The flutter point of the full-order aerodynamics (docs/method.md §3.11).
//!
//! The ROM keeps n_a of the wake's eigenmodes, and its flutter speed moves with n_a
//! (docs/validation.md, mode count). At a flutter point the motion is harmonic,
//! q = q̂ e^{iωt} with ω real, and there the full-order discrete-time model answers
//! exactly, with z = e^{ikδ} (k = ωb/U, b = 1):
//!
//!   T(k) = (C + D(z) K)⁻¹ B_σ,   D(z) = Σ_r z^{−r} D_r   ([`crate::aero::discrete`]).
//!
//! D(z) − D_Σ has rank n_s, so about the steady operator T = (C + D_Σ K)⁻¹ B_σ
//! (Sherman–Morrison–Woodbury, as [`crate::aero::steady`] does for D_Σ itself)
//!
//!   T(k) X = T X − Y (I + K Y)⁻¹ K T X,   Y = (C + D_Σ K)⁻¹ ΔD,   ΔD = Σ_r (z^{−r} − 1) D_r:
//!
//! and no new factorisation. The loads need Y only through [S; S O; K] Y, and
//! [S; S O; K] (C + D_Σ K)⁻¹ D_r is computed once (the K rows an aerodynamic model, the
//! 2n_q others a structure: transposed solves and a product with D), so a frequency
//! costs a weighted sum of its row blocks,
//! O(R n_s (2n_q + n_s)). With T(k) in place of the ROM's T w + X̄ c, Eq. 29's loads give
//! the flutter matrix
//!
//!   F(U, ω) = K_s − ω² (M_s + ρ A_M) + iω (C_s + ρU (A_C − S Q_m)) + ρU² (A_K − S P_m),
//!   A_M = S T(k) F,   A_C = S O T(k) F + S T(k) E,   A_K = S O T(k) E,
//!
//! (docs/method.md §3.6–§3.7 with the ROM's terms replaced), singular at a flutter
//! point. Newton's method on det F = 0 in the two real unknowns (U, k), from the ROM's
//! crossing, finds the flutter point of the full-order model: independent of n_a.
//!
//! Contract: [`full_order_flutter`] takes a crossing (U₀, ω₀) with U₀, ω₀ > 0 and the
//! sweep's speed range, and returns the full-order point (U, ω), the last Newton step
//! below 10⁻⁷ of U and of k (the convergence is quadratic: the error after it is of order
//! 10⁻¹³), or `None` when Newton does not converge within 30 steps, leaves ±25 % of the
//! start (another crossing, or none near) or converges outside the range (the sweep's
//! flutter point is within it): the ROM's value then stands.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};

use crate::aero::model::AeroModel;
use crate::aeroelastic::coupling::Coupling;
use crate::aeroelastic::state_space::{AeroelasticMatrices, PanelLoads, StructuralFeedback};

/// The speed-independent parts of the full-order flutter matrix of one model.
pub struct HarmonicFlutter {
    /// Wake rows R and their spacing δ (the time step's UΔt).
    rows: usize,
    delta: f64,
    /// K [T E, T F] (n_s × 2n_q).
    kt: Mat<f64>,
    /// [S; S O; K] (C + D_Σ K)⁻¹ D ((2n_q + n_s) × n_W): every frequency's
    /// [S; S O; K] Y is a weighted sum of its row blocks (module docs).
    projected: Mat<f64>,
    /// S T E, S T F, S O T E, S O T F (n_q × n_q each).
    ste: Mat<f64>,
    stf: Mat<f64>,
    sote: Mat<f64>,
    sotf: Mat<f64>,
    /// S P_m, S Q_m.
    spm: Mat<f64>,
    sqm: Mat<f64>,
    ms: Vec<f64>,
    cs: Vec<f64>,
    ks: Vec<f64>,
    /// A closed loop's K_fb and C_fb (docs/method.md §3.10).
    feedback: Option<StructuralFeedback>,
    rho: f64,
    /// A gust's normal-wash and the rows that take its loads, where built
    /// ([`HarmonicFlutter::with_outputs`]).
    gust: Option<GustRows>,
}

/// What a vertical gust w_g(t − (x − x₀)/U) needs at each frequency (docs/method.md
/// §3.12): its normal-wash per unit w_g, G_j = −ẑ·n_j e^{−ik(x_j − x₀)}, the direct
/// pressure of the gust's velocity in the steady flow, ½ΔC_p,j = −(V̂_s·ẑ)_j e^{−ik(x_j − x₀)}
/// per unit w_g/U (zero with the freestream linearisation), and the load rows R
/// (n_r × n_B: the modes' S, then the outputs') through the steady operator.
struct GustRows {
    /// x_j − x₀ of every body panel's collocation point.
    x: Vec<f64>,
    /// −ẑ·n_j.
    nz: Vec<f64>,
    /// −(V̂_s·ẑ)_j.
    direct: Vec<f64>,
    /// [R T; R O T; K T] ((2n_r + n_s) × n_B).
    rt: Mat<f64>,
    /// R (n_r × n_B).
    r: Mat<f64>,
}

/// The generalised aerodynamic matrices at one reduced frequency: n_r rows (the modes',
/// then any outputs'), n_q columns.
pub(crate) struct Generalised {
    pub(crate) am: Mat<c64>,
    pub(crate) ac: Mat<c64>,
    pub(crate) ak: Mat<c64>,
    /// R ½C_p of a unit gust angle w_g/U on each row (with a gust).
    pub(crate) gust: Option<Vec<c64>>,
}

fn complex(m: &Mat<f64>) -> Mat<c64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| c64::new(m[(i, j)], 0.0))
}

impl HarmonicFlutter {
    /// The parts of `system`'s model: its aerodynamics, with their Kutta rows `kutta`
    /// (`SteadySolver::kutta_projection`, kept by the model's steady loads), its coupling
    /// and panel loads.
    pub fn new(
        aero: &AeroModel,
        kutta: &Mat<f64>,
        coupling: &Coupling,
        loads: &PanelLoads,
        system: &AeroelasticMatrices,
    ) -> Self {
        Self::build(aero, kutta, loads, system, &coupling.s, None)
    }

    /// [`HarmonicFlutter::new`] with the load rows of `outputs` (n_o × n_B, as S's:
    /// the work-conjugates of motions, [`Coupling::of_motions`]) after the modes', and a
    /// vertical gust referred to x = `x0` (its front at x₀ at t = 0): what the
    /// frequency responses need ([`crate::aeroelastic::response`]).
    pub fn with_outputs(
        aero: &AeroModel,
        kutta: &Mat<f64>,
        coupling: &Coupling,
        loads: &PanelLoads,
        system: &AeroelasticMatrices,
        outputs: &Mat<f64>,
        x0: f64,
    ) -> Self {
        let nb = aero.mesh.body_panels();
        let (nq, no) = (coupling.s.nrows(), outputs.nrows());
        let r = Mat::from_fn(nq + no, nb, |i, j| if i < nq { coupling.s[(i, j)] } else { outputs[(i - nq, j)] });
        Self::build(aero, kutta, loads, system, &r, Some(x0))
    }

    /// The parts with the load rows `s` (the modes' first); with a gust at `x0`.
    fn build(
        aero: &AeroModel,
        kutta: &Mat<f64>,
        loads: &PanelLoads,
        system: &AeroelasticMatrices,
        s: &Mat<f64>,
        x0: Option<f64>,
    ) -> Self {
        let nq = loads.te.ncols();
        let nr = s.nrows();
        let nb = aero.mesh.body_panels();
        let t = Mat::from_fn(nb, 2 * nq, |i, j| if j < nq { loads.te[(i, j)] } else { loads.tf[(i, j - nq)] });
        let edges = aero.steady.kutta().edges();
        let kt = Mat::from_fn(edges.len(), 2 * nq, |r, j| t[(edges[r].upper, j)] - t[(edges[r].lower, j)]);
        let o = &aero.pressure;
        // The rows [S; S O], odd under the z-reflection as D's columns are, through the
        // steady operator's transposed solve, then against D; K's rows are the
        // aerodynamics' own.
        let so = o.left_apply(s);
        let lt = Mat::from_fn(nb, 2 * nr, |i, c| if c < nr { s[(c, i)] } else { so[(c - nr, i)] });
        let loads_rows = aero.steady.solve_transpose_odd(&lt).transpose() * &aero.matrices.wake;
        let nw = kutta.ncols();
        let projected = Mat::from_fn(2 * nr + kutta.nrows(), nw, |i, j| {
            if i < 2 * nr {
                loads_rows[(i, j)]
            } else {
                kutta[(i - 2 * nr, j)]
            }
        });
        let gust = x0.map(|x0| {
            // [R; R O; K] T as rows (the gust's normal-wash is odd, as the modes' is).
            let ns = edges.len();
            let l = Mat::from_fn(2 * nr + ns, nb, |i, j| {
                if i < nr {
                    s[(i, j)]
                } else if i < 2 * nr {
                    so[(i - nr, j)]
                } else {
                    let e = &edges[i - 2 * nr];
                    f64::from(u8::from(j == e.upper)) - f64::from(u8::from(j == e.lower))
                }
            });
            let steady = aero.config.pressure_linearisation == crate::config::Linearisation::Steady;
            let panels = &aero.mesh.panels[..nb];
            GustRows {
                x: panels.iter().map(|p| p.centroid.x - x0).collect(),
                nz: panels.iter().map(|p| -p.normal.z).collect(),
                direct: (0..nb).map(|j| if steady { -aero.steady_velocity[j].z } else { 0.0 }).collect(),
                rt: aero.steady.left_apply_t_odd(&aero.matrices, &l),
                r: s.clone(),
            }
        });
        HarmonicFlutter {
            projected,
            rows: aero.mesh.wake_rows,
            delta: aero.delta,
            ste: s * &loads.te,
            stf: s * &loads.tf,
            sote: s * &o.apply_columns(&loads.te),
            sotf: s * &o.apply_columns(&loads.tf),
            spm: s * &loads.pm,
            sqm: s * &loads.qm,
            kt,
            ms: system.ms.clone(),
            cs: system.cs.clone(),
            ks: system.ks.clone(),
            feedback: system.feedback.clone(),
            rho: system.rho,
            gust,
        }
    }

    /// A_M, A_C, A_K at reduced frequency k (module docs), on every load row; with a
    /// gust, its R ½C_p = −R (O + ik) T(k) G + R ½ΔC_p,g per unit w_g/U (b = 1).
    pub(crate) fn generalised(&self, k: f64) -> Generalised {
        let nq = self.ms.len();
        let nr = self.ste.nrows();
        let ns = self.kt.nrows();
        let rows = self.rows;
        // [S; S O; K] Y = Σ_r (z^{−r} − 1) [S; S O; K] (C + D_Σ K)⁻¹ D_r: the rows M_r.
        let zinv = c64::new(0.0, -k * self.delta).exp();
        let mut p = Mat::<c64>::zeros(self.projected.nrows(), ns);
        let mut pow = c64::new(1.0, 0.0);
        for r in 0..rows {
            let w = pow - c64::new(1.0, 0.0);
            pow *= zinv;
            if r == 0 {
                continue;
            }
            for j in 0..ns {
                let col = self.projected.col(r * ns + j);
                for i in 0..p.nrows() {
                    p[(i, j)] += w * col[i];
                }
            }
        }
        let sy = p.subrows(0, nr).to_owned();
        let soy = p.subrows(nr, nr).to_owned();
        let mut cap = p.subrows(2 * nr, ns).to_owned(); // I + K Y
        for j in 0..ns {
            cap[(j, j)] += c64::new(1.0, 0.0);
        }
        let lu = cap.partial_piv_lu();
        let g = lu.solve(&complex(&self.kt)); // n_s × 2n_q
        let ge = g.subcols(0, nq).to_owned();
        let gf = g.subcols(nq, nq).to_owned();
        let stke = complex(&self.ste) - &sy * &ge;
        let stkf = complex(&self.stf) - &sy * &gf;
        let sotke = complex(&self.sote) - &soy * &ge;
        let sotkf = complex(&self.sotf) - &soy * &gf;
        let gust = self.gust.as_ref().map(|gr| {
            // T(k) G = T G − Y (I + K Y)⁻¹ K T G on the rows: [R; R O; K] T G first.
            let phase: Vec<c64> = gr.x.iter().map(|x| c64::new(0.0, -k * x).exp()).collect();
            let g: Vec<c64> = phase.iter().zip(&gr.nz).map(|(e, n)| e * n).collect();
            let rows =
                |m: &Mat<f64>, i: usize, v: &[c64]| -> c64 { v.iter().enumerate().map(|(j, x)| x * m[(i, j)]).sum() };
            let ktg = Mat::from_fn(ns, 1, |j, _| rows(&gr.rt, 2 * nr + j, &g));
            let y = lu.solve(&ktg);
            let ik = c64::new(0.0, k);
            (0..nr)
                .map(|i| {
                    let rtg = rows(&gr.rt, i, &g) - (0..ns).map(|j| sy[(i, j)] * y[(j, 0)]).sum::<c64>();
                    let rotg = rows(&gr.rt, nr + i, &g) - (0..ns).map(|j| soy[(i, j)] * y[(j, 0)]).sum::<c64>();
                    let direct: c64 = (0..gr.x.len()).map(|j| phase[j] * (gr.direct[j] * gr.r[(i, j)])).sum();
                    -(rotg + ik * rtg) + direct
                })
                .collect()
        });
        Generalised { am: stkf, ac: sotkf + stke, ak: sotke, gust }
    }

    /// The modes' and the outputs' rows: n_q + n_o.
    pub(crate) fn load_rows(&self) -> usize {
        self.ste.nrows()
    }

    /// The aerodynamic and section-motion load on row i of a harmonic motion q̂ at
    /// (U, ω = kU), per unit dynamic pressure... in full: Ξ_i = −ρ[−ω² A_M + iωU(A_C −
    /// R Q_m) + U²(A_K − R P_m)]_i q̂ (Eq. 29 with T(k)).
    pub(crate) fn motion_load(&self, g: &Generalised, u: f64, k: f64, i: usize, q: &[c64]) -> c64 {
        let omega = k * u;
        let rho = self.rho;
        (0..q.len())
            .map(|j| {
                let a = -omega * omega * rho * g.am[(i, j)]
                    + c64::new(0.0, omega) * rho * u * (g.ac[(i, j)] - c64::new(self.sqm[(i, j)], 0.0))
                    + rho * u * u * (g.ak[(i, j)] - c64::new(self.spm[(i, j)], 0.0));
                -a * q[j]
            })
            .sum()
    }

    /// The flutter matrix F(U, ω = kU) undivided, n_q × n_q: what a harmonic response
    /// solves, F q̂ = Ξ̂ (module docs).
    pub(crate) fn flutter_matrix(&self, g: &Generalised, u: f64, k: f64) -> Mat<c64> {
        let nq = self.ms.len();
        Mat::from_fn(nq, nq, |i, j| self.entry(g, u, k, i, j))
    }

    /// ρ.
    pub(crate) fn rho(&self) -> f64 {
        self.rho
    }

    /// The flutter matrix F(U, ω = kU) (module docs) with the generalised matrices `g`
    /// of k, divided row by row by K_s.
    fn matrix(&self, g: &Generalised, u: f64, k: f64) -> Mat<c64> {
        let nq = self.ms.len();
        Mat::from_fn(nq, nq, |i, j| self.entry(g, u, k, i, j) / self.ks[i])
    }

    /// F(U, ω)'s entry (i, j), undivided: a mode without stiffness (a rigid-body
    /// motion, K_s = 0) has a response at ω > 0 too.
    fn entry(&self, g: &Generalised, u: f64, k: f64, i: usize, j: usize) -> c64 {
        let omega = k * u;
        let i_omega = c64::new(0.0, omega);
        let rho = self.rho;
        let mut v = -omega * omega * rho * g.am[(i, j)]
            + i_omega * rho * u * (g.ac[(i, j)] - c64::new(self.sqm[(i, j)], 0.0))
            + rho * u * u * (g.ak[(i, j)] - c64::new(self.spm[(i, j)], 0.0));
        if i == j {
            v += c64::new(self.ks[i] - omega * omega * self.ms[i], omega * self.cs[i]);
        }
        if let Some(fb) = &self.feedback {
            // The loop at p = iω: a(iω)(K_fb + iω C_fb) (docs/method.md §3.10).
            let a = fb.actuator.response(i_omega);
            v += a * c64::new(fb.stiffness(i, j), omega * fb.damping(i, j));
        }
        v
    }

    /// det F(U, ω) / Π K_s.
    pub fn determinant(&self, u: f64, omega: f64) -> c64 {
        let k = omega / u;
        determinant(self.matrix(&self.generalised(k), u, k))
    }

    /// The generalised aerodynamic force matrix Q(k) = −(A_K + ik A_C − k² A_M) per
    /// unit dynamic pressure ρU² (the structure's modal loads, Ξ = ρU² Q q̂, before the
    /// section-motion terms), for checks against the ROM's and the brute-force model's.
    pub fn aerodynamic_matrix(&self, k: f64) -> Mat<c64> {
        let g = self.generalised(k);
        let nq = self.ms.len();
        Mat::from_fn(nq, nq, |i, j| -(g.ak[(i, j)] + c64::new(0.0, k) * g.ac[(i, j)] - k * k * g.am[(i, j)]))
    }
}

/// det of a small complex matrix by Gaussian elimination with partial pivoting.
fn determinant(mut a: Mat<c64>) -> c64 {
    let n = a.nrows();
    let mut det = c64::new(1.0, 0.0);
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[(i, c)].norm().total_cmp(&a[(j, c)].norm())).unwrap_or(c);
        if a[(p, c)].norm() == 0.0 {
            return c64::new(0.0, 0.0);
        }
        if p != c {
            for j in 0..n {
                let t = a[(c, j)];
                a[(c, j)] = a[(p, j)];
                a[(p, j)] = t;
            }
            det = -det;
        }
        let piv = a[(c, c)];
        det *= piv;
        for i in c + 1..n {
            let f = a[(i, c)] / piv;
            for j in c..n {
                let v = a[(c, j)];
                a[(i, j)] -= f * v;
            }
        }
    }
    det
}

/// The full-order flutter point (U, ω) nearest the crossing (U₀, ω₀) within `speeds`
/// (the sweep's first and last): Newton's method on det F(U, ω) = 0 (module docs, and
/// its contract).
pub fn full_order_flutter(h: &HarmonicFlutter, u0: f64, omega0: f64, speeds: [f64; 2]) -> Option<(f64, f64)> {
    if !(u0 > 0.0 && omega0 > 0.0) {
        return None;
    }
    // Newton in (U, k): the generalised matrices depend on k alone, so the U-derivative
    // needs no new solve; two frequencies a step.
    let (mut u, mut k) = (u0, omega0 / u0);
    for _ in 0..30 {
        let g = h.generalised(k);
        let f = determinant(h.matrix(&g, u, k));
        let (hu, hk) = (1e-7 * u, 1e-7 * k);
        let fu = (determinant(h.matrix(&g, u + hu, k)) - f) / hu;
        let fk = (determinant(h.matrix(&h.generalised(k + hk), u, k + hk)) - f) / hk;
        // [Re f_U Re f_k; Im f_U Im f_k] (ΔU, Δk) = −(Re f, Im f).
        let det = fu.re * fk.im - fk.re * fu.im;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let du = (-f.re * fk.im + fk.re * f.im) / det;
        let dk = (-fu.re * f.im + fu.im * f.re) / det;
        u += du;
        k += dk;
        let w = k * u;
        if !(u > 0.75 * u0 && u < 1.25 * u0 && w > 0.75 * omega0 && w < 1.25 * omega0) {
            return None;
        }
        if du.abs() <= 1e-7 * u && dk.abs() <= 1e-7 * k {
            return (speeds[0]..=speeds[1]).contains(&u).then_some((u, w));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::discrete::DiscreteModel;
    use crate::case::Case;
    use crate::config::{Config, MeshSpec};
    use crate::model::Model;

    /// A small wing: 12 × 4 panels a surface, a 3-chord wake in 12 rows.
    fn small() -> Model {
        let cfg = Config {
            mesh: MeshSpec::Custom { chordwise: 12, spanwise: 4 },
            wake_length: 3.0,
            wake_rows: 12,
            ..Config::default()
        };
        Model::build(&Case::new(cfg).unwrap(), &mut |_| {}).unwrap()
    }

    #[test]
    fn the_woodbury_form_is_the_brute_force_discrete_model() {
        // A_M, A_C, A_K from T(k) about the steady operator against the full-order
        // model's own harmonic solve (one complex LU of C + D(z)K a frequency,
        // crate::aero::discrete): the same linear system by two factorisations, so they
        // agree to round-off times the condition number (1e-9 leaves 3 orders).
        let m = small();
        let aero = m.aero();
        let coupling = Coupling::new(&aero.mesh, m.modes(), 1.0 + m.config().a);
        let loads = PanelLoads::new(aero, &coupling);
        let h =
            HarmonicFlutter::new(aero, &aero.steady.kutta_projection(&aero.matrices), &coupling, &loads, m.system());
        let disc = DiscreteModel::new(&aero.mesh, &aero.matrices);
        let nq = m.modes().count();
        for k in [0.0, 0.1, 0.3, 1.2] {
            let g = h.generalised(k);
            let z0 = c64::new(0.0, k * aero.delta).exp();
            let potential = |w: &Mat<f64>, j: usize| -> Vec<c64> {
                disc.harmonic(z0, &(0..w.nrows()).map(|i| c64::new(w[(i, j)], 0.0)).collect::<Vec<_>>())
            };
            let s = |v: &[c64], i: usize| -> c64 { (0..v.len()).map(|p| v[p] * coupling.s[(i, p)]).sum() };
            let mut worst: f64 = 0.0;
            for j in 0..nq {
                let (te, tf) = (potential(&coupling.e, j), potential(&coupling.f, j));
                let (ote, otf) = (aero.pressure.apply_complex(&te), aero.pressure.apply_complex(&tf));
                for i in 0..nq {
                    let want = [s(&tf, i), s(&otf, i) + s(&te, i), s(&ote, i)];
                    let got = [g.am[(i, j)], g.ac[(i, j)], g.ak[(i, j)]];
                    for (a, b) in got.iter().zip(&want) {
                        worst = worst.max((a - b).norm() / g.ak.norm_l2().max(g.am.norm_l2()));
                    }
                }
            }
            assert!(worst < 1e-9, "k = {k}: {worst:e}");
        }
    }

    #[test]
    fn the_flutter_point_is_a_root_of_the_full_order_determinant_and_not_the_roms() {
        let m = small();
        let r = m.analyze(false, &mut |_| {}).unwrap();
        let f = r.sweep.flutter.unwrap();
        let (rom_u, rom_w) = (f.rom_speed.unwrap(), f.rom_frequency.unwrap());
        let aero = m.aero();
        let coupling = Coupling::new(&aero.mesh, m.modes(), 1.0 + m.config().a);
        let loads = PanelLoads::new(aero, &coupling);
        let h =
            HarmonicFlutter::new(aero, &aero.steady.kutta_projection(&aero.matrices), &coupling, &loads, m.system());
        // |det F| at the point against its size at the ROM's crossing: the relative
        // step of 1e-7 leaves it near 1e-13 (quadratic convergence), the bound 1e-9.
        let at = h.determinant(f.speed, f.frequency).norm();
        let off = h.determinant(rom_u, rom_w).norm();
        assert!(at < 1e-9 * off, "|det| {at:e} at the point, {off:e} at the ROM's crossing");
        assert!((f.speed - rom_u).abs() > 1e-4 * f.speed, "the ROM's crossing is not the full-order point");
    }

    #[test]
    fn the_determinant_is_the_product_of_the_pivots() {
        // A fixed complex 3 × 3 matrix whose determinant is known: upper triangular
        // times a permutation (one swap, det −1).
        let a = Mat::from_fn(3, 3, |i, j| {
            let u = [
                [c64::new(2.0, 1.0), c64::new(1.0, 0.0), c64::new(0.0, 3.0)],
                [c64::new(0.0, 0.0), c64::new(0.5, -1.0), c64::new(4.0, 0.0)],
                [c64::new(0.0, 0.0), c64::new(0.0, 0.0), c64::new(-1.0, 2.0)],
            ];
            u[[1, 0, 2][i]][j]
        });
        let want = -(c64::new(2.0, 1.0) * c64::new(0.5, -1.0) * c64::new(-1.0, 2.0));
        assert!((determinant(a) - want).norm() < 1e-14 * want.norm());
    }
}
