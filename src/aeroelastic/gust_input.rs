//! The gust as an input of the exported state space (docs/method.md §3.12): the
//! convection delay of every panel by a chain of first-order Padé stages.
//!
//! A gust w_g(t − (x − x_r)/U) reaches panel j after τ_j = (x_j − x_r)/U. In the ROM's
//! time domain its normal-wash w_j = −(ẑ·n_j) w_g(t − τ_j) enters as a motion's does
//! (Eq. 22, §3.6): the loads Ξ_g = −ρ R T W ġ − ρU (R O T W − R D) g and the ROM's drive
//! ċ + U K̂ c = Ŷ B̂ T̂ W ġ, W = diag(−ẑ·n_j), D = diag(−(V̂_s·ẑ)_j) the direct pressure (zero
//! with the freestream linearisation), g_j = w_g(t − τ_j). The delays are no state space's,
//! so g is approximated:
//!
//! - **taps**: z_m ≈ w_g(t − mΔx/U) at x_m = x_r + mΔx, m = 0 … M, Δx the spacing, M Δx
//!   the wing's length in x; each panel's g_j is the linear interpolation of its two taps,
//!   g ≈ L z;
//! - **the chain**: z₀ = w_g and z_m = P(s) z_{m−1}, P = (1 − sΔx/2U)/(1 + sΔx/2U) the
//!   first-order Padé delay, realised as ẋ_m = (2U/Δx)(z_{m−1} − x_m), z_m = 2x_m − z_{m−1}:
//!   M states, z = Λx + λw_g, ż = Λẋ + λẇ_g.
//!
//! The stages are all-pass, so the error is in the phase alone: a stage lags by
//! 2 atan(kΔx/2) instead of kΔx (b = 1), (kΔx)³/12 short, and the M-th tap by M times that;
//! the interpolation errs by at most (kΔx)²/8 of a unit harmonic. So at reduced frequency
//! k the delayed gust errs by at most
//!
//!   e(k) = (kΔx)² (1/8 + kX/12),   X = M Δx,
//!
//! and Δx is chosen for e(k_e) = 0.5 % at k_e = 1. The system's inputs are w_g and ẇ_g at
//! x_r (ẇ_g enters through the gust's apparent mass and the ROM's drive, as q̈ does
//! through M_a and M̂), x_r the most upstream collocation point or the root's leading
//! edge, whichever is further forward.
//!
//! Contract: [`GustInput::new`] takes a built aerodynamic model and the modes' coupling
//! and returns the generalised rows on the taps; [`GustInput::bound`] is e(k).

use faer::Mat;

use crate::aero::model::AeroModel;
use crate::aeroelastic::coupling::Coupling;

/// The reduced frequency the spacing is chosen at.
pub const ERROR_FREQUENCY: f64 = 1.0;
/// The delayed gust's error there.
pub const ERROR_TARGET: f64 = 5e-3;
/// The most stages.
pub const MAX_STAGES: usize = 400;

/// A gust's rows on the delay chain's taps.
#[derive(Debug, Clone)]
pub struct GustInput {
    /// x_r, the reference point of the input w_g (b).
    pub origin: f64,
    /// Δx (b).
    pub spacing: f64,
    /// M, the chain's stages (M + 1 taps).
    pub stages: usize,
    /// R T W L (n_q × (M + 1)): Ξ_g = −ρ (this) ż − ρU [`GustInput::stiffness`] z.
    pub mass: Mat<f64>,
    /// R (O T W − D) L (n_q × (M + 1)).
    pub stiffness: Mat<f64>,
    /// Ŷ B̂ T̂ W L (n_a × (M + 1)): ċ + U K̂ c = (this) ż.
    pub drive: Mat<f64>,
}

impl GustInput {
    /// The gust rows of `aero` on the modes' rows of `coupling`, the taps `spacing` b
    /// apart (`None`: the spacing of the module docs' error target).
    pub fn new(aero: &AeroModel, coupling: &Coupling, spacing: Option<f64>) -> Self {
        let nb = aero.mesh.body_panels();
        let panels = &aero.mesh.panels[..nb];
        let lo = panels.iter().map(|p| p.centroid.x).fold(0.0, f64::min);
        let hi = panels.iter().map(|p| p.centroid.x).fold(lo, f64::max);
        let length = (hi - lo).max(1e-9);
        let spacing = spacing.unwrap_or_else(|| Self::spacing_for(length)).max(length / MAX_STAGES as f64);
        let stages = ((length / spacing).ceil() as usize).max(1);
        let taps = stages + 1;
        // W L: the normal-wash of each tap's hat function.
        let mut wl = Mat::<f64>::zeros(nb, taps);
        let steady = aero.config.pressure_linearisation == crate::config::Linearisation::Steady;
        let mut dl = Mat::<f64>::zeros(nb, taps);
        for (j, p) in panels.iter().enumerate() {
            let t = (p.centroid.x - lo) / spacing;
            let m = (t.floor() as usize).min(stages - 1);
            let f = t - m as f64;
            let direct = if steady { -aero.steady_velocity[j].z } else { 0.0 };
            for (col, w) in [(m, 1.0 - f), (m + 1, f)] {
                wl[(j, col)] += -p.normal.z * w;
                dl[(j, col)] += direct * w;
            }
        }
        let t = aero.steady.apply_t_odd(&aero.matrices, &wl);
        let s = &coupling.s;
        GustInput {
            origin: lo,
            spacing,
            stages,
            mass: s * &t,
            stiffness: s * &aero.pressure.apply_columns(&t) - s * &dl,
            drive: &aero.rom.input * &wl,
        }
    }

    /// The spacing whose e(k_e) is the target for a wing `length` b long in x.
    fn spacing_for(length: f64) -> f64 {
        let k = ERROR_FREQUENCY;
        (ERROR_TARGET / (k * k * (0.125 + k * length / 12.0))).sqrt()
    }

    /// e(k), the delayed gust's error bound at reduced frequency `k` (module docs).
    pub fn bound(&self, k: f64) -> f64 {
        let x = self.stages as f64 * self.spacing;
        (k * self.spacing).powi(2) * (0.125 + k * x / 12.0)
    }

    /// Λ ((M + 1) × M) and λ (M + 1) of the taps z = Λx + λw_g (module docs).
    pub fn taps(&self) -> (Mat<f64>, Vec<f64>) {
        let m = self.stages;
        let mut lam = Mat::<f64>::zeros(m + 1, m);
        let mut l = vec![0.0; m + 1];
        l[0] = 1.0;
        for i in 1..=m {
            for c in 0..m {
                lam[(i, c)] = -lam[(i - 1, c)];
            }
            lam[(i, i - 1)] += 2.0;
            l[i] = -l[i - 1];
        }
        (lam, l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::c64;

    #[test]
    fn each_tap_is_the_pade_chain_s_delay_within_its_bound() {
        // The chain alone, from its realisation: z_m(iω)/w_g against e^{−iωmΔx/U}, each
        // within m (kΔx)³/12 (the per-stage phase error; the all-pass keeps |z_m| = 1).
        use faer::linalg::solvers::Solve;
        let g = GustInput {
            origin: 0.0,
            spacing: 0.125,
            stages: 16,
            mass: Mat::zeros(0, 17),
            stiffness: Mat::zeros(0, 17),
            drive: Mat::zeros(0, 17),
        };
        let (lam, l) = g.taps();
        let (u, m) = (2.0, g.stages);
        for k in [0.1, 0.5, 1.0] {
            let w = k * u;
            // (iω + 2U/Δx) x_i = (2U/Δx) z_{i−1} = (2U/Δx)(Λ_{i−1} x + λ_{i−1})
            let r = 2.0 * u / g.spacing;
            let a = Mat::from_fn(m, m, |i, j| {
                let d = if i == j { c64::new(r, w) } else { c64::new(0.0, 0.0) };
                d - c64::new(r * lam[(i, j)], 0.0)
            });
            let x = a.partial_piv_lu().solve(&Mat::from_fn(m, 1, |i, _| c64::new(r * l[i], 0.0)));
            for t in 0..=m {
                let z: c64 = (0..m).map(|j| x[(j, 0)] * lam[(t, j)]).sum::<c64>() + l[t];
                let exact = c64::new(0.0, -k * t as f64 * g.spacing).exp();
                let bound = t as f64 * (k * g.spacing).powi(3) / 12.0 * 1.001 + 1e-12;
                assert!((z - exact).norm() <= bound, "k {k} tap {t}: {z} vs {exact}, bound {bound}");
                assert!((z.norm() - 1.0).abs() < 1e-12, "all-pass: |z| = {}", z.norm());
            }
        }
    }

    #[test]
    fn the_spacing_meets_the_target() {
        for length in [2.0, 6.0, 20.0] {
            let dx = GustInput::spacing_for(length);
            let e = (ERROR_FREQUENCY * dx).powi(2) * (0.125 + ERROR_FREQUENCY * length / 12.0);
            assert!((e - ERROR_TARGET).abs() < 1e-15, "{length}: {e}");
        }
    }
}
