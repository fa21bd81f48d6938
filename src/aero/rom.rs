//! The continuous-time reduced-order aerodynamic model (docs/method.md §3.4, Eqs. 9–15).
//!
//! With μ = μ_s + X c (Eq. 9), μ_s the quasi-static (steady) potentials of the current
//! downwash (Eq. 10) and X the kept aerodynamic modes, the corrected Eq. 12 is
//! (c^{n+1} − c^n) + (I − Z) c^n = Ŷ B̂ T̂ (w^{n+1} − w^n); divided by Δt = δ/U it gives
//!
//!   ċ + U K̂ c = Ŷ B̂ T̂ ẇ,   K̂ = δ⁻¹ (I − Z)   (Eqs. 14–15, the paper's form).
//!
//! We use instead the continuous system whose samples reproduce the discrete one exactly
//! for a downwash linear over each step: K̂ = −δ⁻¹ ln Z and the input H Ŷ B̂ T̂ with
//! H = ln Z (Z − I)⁻¹, per mode ([`continuous_rate`], docs/method.md §3.4);
//! and the body potentials μ̄ = T w + X̄ c (Eq. 23). Here Ŷ B̂ T̂ = −Z Vᵀ T̂ with V the
//! left eigenvectors of G, and T̂ has every wake row equal to K T, so row i is
//! −z_i (Σ_r u_{i,r})ᵀ K T, computed as a transposed solve with the steady matrix; the
//! body parts x̄_i = −C⁻¹ D γ_i. At k = 0 the response is exactly the steady one (the
//! static correction).
//!
//! The real form: each conjugate pair (c, c̄) becomes (Re c, Im c), so K̂ has 2 × 2
//! blocks [[κ_r, −κ_i], [κ_i, κ_r]], the input rows are (Re q, Im q) and the output
//! columns (2 Re x̄, −2 Im x̄).

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};

use crate::aero::influence::InfluenceMatrices;
use crate::aero::kutta::KuttaJump;
use crate::aero::modes::WakeMode;
use crate::aero::steady::SteadySolver;
use crate::geometry::Mesh;

/// The reduced-order model in real form.
#[derive(Debug, Clone)]
pub struct Rom {
    /// Wake row length δ (time step Δt = δ/U), in semichords.
    pub delta: f64,
    /// Discrete-time eigenvalues of the kept modes.
    pub z: Vec<c64>,
    /// K̂ in real form (n_a × n_a).
    pub k_hat: Mat<f64>,
    /// The continuous-time input H Ŷ B̂ T̂ in real form (n_a × n_B), H the hold factors of
    /// [`continuous_rate`].
    pub input: Mat<f64>,
    /// Ŷ B̂ T̂ in real form (n_a × n_B): the input of the discrete-time form.
    pub discrete_input: Mat<f64>,
    /// X̄ in real form (n_B × n_a).
    pub x_bar: Mat<f64>,
    /// Discrete-time Z in real form (I − δ K̂).
    pub z_real: Mat<f64>,
}

/// Rescales each mode's coordinate (a conjugate pair's two coordinates alike, so that
/// the 2 × 2 blocks of K̂ are unchanged) so that its input row and output column have
/// equal norms. An eigenvector's scale is free, and the normalisation uᵀγ = 1 leaves the
/// modes whose wake pattern barely reaches the wing (high spanwise wavenumber, far rows)
/// with input rows ~10¹⁰ and output columns ~10⁻¹⁰; balanced, the state matrix of the
/// flutter problem has entries of one scale and its eigenvalues are accurate.
fn balance(input: &mut Mat<f64>, x_bar: &mut Mat<f64>, z: &[c64]) {
    let (na, nb) = (input.nrows(), input.ncols());
    let mut col = 0;
    while col < na {
        let width = if z[col].im != 0.0 { 2 } else { 1 };
        let mut row_n = 0.0;
        let mut col_n = 0.0;
        for c in col..col + width {
            for k in 0..nb {
                row_n += input[(c, k)].powi(2);
                col_n += x_bar[(k, c)].powi(2);
            }
        }
        if row_n > 0.0 && col_n > 0.0 {
            let s = (row_n.sqrt() / col_n.sqrt()).sqrt();
            for c in col..col + width {
                for k in 0..nb {
                    input[(c, k)] /= s;
                    x_bar[(k, c)] *= s;
                }
            }
        }
        col += width;
    }
}

/// The continuous-time rate κ and input factor h of a discrete-time mode z
/// (docs/method.md §3.4): ċ = −Uκ c + h b ẇ is the system whose samples at t = nΔt
/// reproduce c^{n+1} = z c^n + b (w^{n+1} − w^n) exactly when w varies linearly over each
/// step: κ = −ln z / δ and h = ln z / (z − 1) (→ 1 as z → 1).
///
/// Why not the paper's κ = (1 − z)/δ, h = 1 (Eq. 14): that is the forward-Euler reading of
/// the step, exact only as z → 1. The kept modes reach |ln z| ≈ 0.5–1 per step, where it
/// slows their decay by up to 40 %; at aspect ratio 7, k = 0.2 and 160 modes it put the
/// out-of-phase lift of pitch 14 % away from the full-order model the ROM reduces, against
/// 0.3 % with this form.
pub fn continuous_rate(z: c64, delta: f64) -> (c64, c64) {
    let one = c64::new(1.0, 0.0);
    let log = z.ln();
    let hold = if (z - one).norm() < 1e-8 { one + (z - one) * -0.5 } else { log / (z - one) };
    (-log / delta, hold)
}

/// The block-diagonal real form of the per-mode values f(z) of the kept modes.
fn block_real(reps: &[usize], modes: &[WakeMode], na: usize, f: impl Fn(c64) -> c64) -> Mat<f64> {
    let mut m = Mat::<f64>::zeros(na, na);
    let mut col = 0;
    for &i in reps {
        let v = f(modes[i].z);
        m[(col, col)] = v.re;
        if modes[i].z.im == 0.0 {
            col += 1;
        } else {
            m[(col, col + 1)] = -v.im;
            m[(col + 1, col)] = v.im;
            m[(col + 1, col + 1)] = v.re;
            col += 2;
        }
    }
    m
}

impl Rom {
    /// Builds the ROM from the kept modes (ordered as [`crate::aero::modes::select`] gives
    /// them: real modes alone, conjugate pairs with Im z > 0 first).
    pub fn new(
        mesh: &Mesh,
        matrices: &InfluenceMatrices,
        lu_c: &crate::aero::reflected_lu::ReflectedLu,
        steady: &SteadySolver,
        modes: &[WakeMode],
        delta: f64,
    ) -> Self {
        let nb = mesh.body_panels();
        let ns = mesh.strips();
        let rows = mesh.wake_rows;
        let kutta = KuttaJump::new(&mesh.trailing_edges, nb);
        let na = modes.len();
        // Kept columns: for a pair, only the Im > 0 member carries the data.
        let reps: Vec<usize> = (0..na).filter(|&i| modes[i].z.im >= 0.0).collect();
        // Rows L_i = (Σ_r u_{i,r})ᵀ K as real and imaginary parts, then L T by one
        // transposed solve.
        let mut l = Mat::<f64>::zeros(2 * reps.len(), nb);
        for (q, &i) in reps.iter().enumerate() {
            for j in 0..ns {
                let mut ubar = c64::new(0.0, 0.0);
                for r in 0..rows {
                    ubar += modes[i].left[r * ns + j];
                }
                let e = kutta.edges()[j];
                l[(2 * q, e.upper)] += ubar.re;
                l[(2 * q, e.lower)] -= ubar.re;
                l[(2 * q + 1, e.upper)] += ubar.im;
                l[(2 * q + 1, e.lower)] -= ubar.im;
            }
        }
        // L's rows are odd (upper minus lower of each trailing edge), and so are the wake's
        // columns D γ: the odd halves of the solves alone (crate::aero::reflected_lu).
        let lt = steady.left_apply_t_odd(matrices, &l);
        // X̄ = −C⁻¹ D γ for the representatives, real and imaginary parts.
        let nw = mesh.wake_panels();
        let g = Mat::from_fn(nw, 2 * reps.len(), |w, c| {
            let v = modes[reps[c / 2]].right[w];
            if c % 2 == 0 {
                v.re
            } else {
                v.im
            }
        });
        let xb = -lu_c.solve_odd(&(&matrices.wake * &g));

        let mut input = Mat::<f64>::zeros(na, nb);
        let mut x_bar = Mat::<f64>::zeros(nb, na);
        let mut col = 0;
        for (q, &i) in reps.iter().enumerate() {
            let z = modes[i].z;
            // Row of Ŷ B̂ T̂: −z (L T).
            let row = |k: usize| -z * c64::new(lt[(2 * q, k)], lt[(2 * q + 1, k)]);
            let xv = |k: usize| c64::new(xb[(k, 2 * q)], xb[(k, 2 * q + 1)]);
            if z.im == 0.0 {
                for k in 0..nb {
                    input[(col, k)] = row(k).re;
                    x_bar[(k, col)] = xv(k).re;
                }
                col += 1;
            } else {
                for k in 0..nb {
                    let r = row(k);
                    input[(col, k)] = r.re;
                    input[(col + 1, k)] = r.im;
                    let x = xv(k);
                    x_bar[(k, col)] = 2.0 * x.re;
                    x_bar[(k, col + 1)] = -2.0 * x.im;
                }
                col += 2;
            }
        }
        balance(&mut input, &mut x_bar, &modes.iter().map(|m| m.z).collect::<Vec<_>>());
        // K̂, the discrete-time Z and the hold factors H in the same real form: blocks
        // [[Re v, −Im v], [Im v, Re v]] (a pair's balancing scale commutes with them).
        let k_hat = block_real(&reps, modes, na, |z| continuous_rate(z, delta).0);
        let z_real = block_real(&reps, modes, na, |z| z);
        let hold = block_real(&reps, modes, na, |z| continuous_rate(z, delta).1);
        let discrete_input = input.clone();
        let input = &hold * &input;
        Rom { delta, z: modes.iter().map(|m| m.z).collect(), k_hat, input, discrete_input, x_bar, z_real }
    }

    /// Number of aerodynamic states n_a.
    pub fn states(&self) -> usize {
        self.k_hat.nrows()
    }

    /// Harmonic aerodynamic states for a downwash amplitude ŵ (per unit U) at reduced
    /// frequency k = ωb/U, b = 1: (i k I + K̂) ĉ = i k Ŷ B̂ T̂ ŵ. `discrete` uses the
    /// exact discrete-time relation (z₀ I − Z) ĉ = (z₀ − 1) Ŷ B̂ T̂ ŵ, z₀ = e^{i k δ}.
    pub fn harmonic_states(&self, w: &[c64], k: f64, discrete: bool) -> Vec<c64> {
        let na = self.states();
        let nb = w.len();
        let wr = Mat::from_fn(nb, 2, |i, c| if c == 0 { w[i].re } else { w[i].im });
        let qw = if discrete { &self.discrete_input * &wr } else { &self.input * &wr };
        let (scale, a) = if discrete {
            let z0 = c64::new(0.0, k * self.delta).exp();
            let a = Mat::<c64>::from_fn(na, na, |i, j| {
                let d = if i == j { z0 } else { c64::new(0.0, 0.0) };
                d - c64::new(self.z_real[(i, j)], 0.0)
            });
            (z0 - 1.0, a)
        } else {
            let ik = c64::new(0.0, k);
            let a = Mat::<c64>::from_fn(na, na, |i, j| {
                let d = if i == j { ik } else { c64::new(0.0, 0.0) };
                d + c64::new(self.k_hat[(i, j)], 0.0)
            });
            (ik, a)
        };
        let rhs = Mat::from_fn(na, 1, |i, _| scale * c64::new(qw[(i, 0)], qw[(i, 1)]));
        let c = a.partial_piv_lu().solve(&rhs);
        (0..na).map(|i| c[(i, 0)]).collect()
    }

    /// μ̄ = T ŵ + X̄ ĉ for a harmonic downwash.
    pub fn harmonic_potential(
        &self,
        matrices: &InfluenceMatrices,
        steady: &SteadySolver,
        w: &[c64],
        k: f64,
        discrete: bool,
    ) -> Vec<c64> {
        let nb = w.len();
        let c = self.harmonic_states(w, k, discrete);
        let wr = Mat::from_fn(nb, 2, |i, col| if col == 0 { w[i].re } else { w[i].im });
        let tw = steady.apply_t(matrices, &wr);
        let na = self.states();
        (0..nb)
            .map(|i| {
                let mut v = c64::new(tw[(i, 0)], tw[(i, 1)]);
                for j in 0..na {
                    v += c[j] * self.x_bar[(i, j)];
                }
                v
            })
            .collect()
    }
}

impl Rom {
    /// Time response of the ROM in its discrete-time form, c^{n+1} = Z c^n +
    /// ŶB̂T̂ (w^{n+1} − w^n) (the corrected Eq. 12), from rest (w⁰ = 0, c⁰ = 0): the body
    /// potentials μ̄^n = T w^n + X̄ c^n at each step n = 1, 2, … for the downwash
    /// sequence `w` (per unit U, one vector per step, Δt = δ/U).
    pub fn march(&self, matrices: &InfluenceMatrices, steady: &SteadySolver, w: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let na = self.states();
        let Some(first) = w.first() else { return Vec::new() };
        let nb = first.len();
        let wm = Mat::from_fn(nb, w.len(), |i, n| w[n][i]);
        let tw = steady.apply_t(matrices, &wm);
        let qw = &self.discrete_input * &wm; // n_a × steps
        let mut c = vec![0.0; na];
        let mut prev_q = vec![0.0; na];
        let mut out = Vec::with_capacity(w.len());
        for n in 0..w.len() {
            let mut next = vec![0.0; na];
            for i in 0..na {
                let mut s = qw[(i, n)] - prev_q[i];
                for j in 0..na {
                    s += self.z_real[(i, j)] * c[j];
                }
                next[i] = s;
            }
            for i in 0..na {
                prev_q[i] = qw[(i, n)];
            }
            c = next;
            out.push((0..nb).map(|k| tw[(k, n)] + (0..na).map(|j| self.x_bar[(k, j)] * c[j]).sum::<f64>()).collect());
        }
        out
    }
}
