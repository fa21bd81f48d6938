//! The full-order discrete-time aerodynamic model (docs/method.md §3.2, Eq. 6).
//!
//! A μ^{n+1} + B μ^n = [B_σ w^{n+1}; 0] with μ = [φ; Δφ]: the body rows are Green's
//! identity, the first wake row is the Kutta jump Δφ₀ = K φ, and every further row holds
//! the row ahead of it one step earlier (Kelvin), Δφ_r^{n+1} = Δφ_{r−1}^n; the last
//! row's value leaves the wake. Time is convective, Δt = δ/U.
//!
//! Time marching: with D_r the wake influence of row r,
//! (C + D₀ K) φ^{n+1} = B_σ w^{n+1} − Σ_{r≥1} D_r Δφ_{r−1}^n, one LU for all steps.
//! Harmonic response at z₀ = e^{iωΔt}: Δφ̂_r = z₀^{−r} K φ̂, so
//! (C + Σ_r z₀^{−r} D_r K) φ̂ = B_σ ŵ, one complex LU per frequency. This model is the
//! reference the reduced-order model is checked against.

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{c64, Mat};

use crate::aero::influence::InfluenceMatrices;
use crate::aero::kutta::KuttaJump;
use crate::geometry::Mesh;

/// The full-order model of one mesh.
pub struct DiscreteModel<'a> {
    mesh: &'a Mesh,
    matrices: &'a InfluenceMatrices,
    kutta: KuttaJump,
    march: PartialPivLu<f64>,
}

/// State of the time march: body potentials and the wake's jumps.
#[derive(Debug, Clone)]
pub struct DiscreteState {
    /// φ at the body panels.
    pub phi: Vec<f64>,
    /// Δφ at the wake panels (row-major).
    pub wake: Vec<f64>,
}

impl<'a> DiscreteModel<'a> {
    /// Factorises C + D₀ K for the time march.
    pub fn new(mesh: &'a Mesh, matrices: &'a InfluenceMatrices) -> Self {
        let kutta = KuttaJump::new(&mesh.trailing_edges, mesh.body_panels());
        let ns = kutta.strips();
        let mut a = matrices.doublet.clone();
        kutta.fold_into(&mut a, &matrices.wake.subcols(0, ns).to_owned());
        DiscreteModel { mesh, matrices, kutta, march: a.partial_piv_lu() }
    }

    /// The rest state.
    pub fn zero_state(&self) -> DiscreteState {
        DiscreteState { phi: vec![0.0; self.mesh.body_panels()], wake: vec![0.0; self.mesh.wake_panels()] }
    }

    /// One step: the state at n+1 from the state at n and the downwash w^{n+1}.
    pub fn step(&self, state: &DiscreteState, w_next: &[f64]) -> DiscreteState {
        let nb = self.mesh.body_panels();
        let ns = self.kutta.strips();
        let nw = self.mesh.wake_panels();
        // Convect: rows 1.. take the row ahead; row 0 is set by the Kutta condition.
        let mut wake = vec![0.0; nw];
        wake[ns..].copy_from_slice(&state.wake[..nw - ns]);
        let wv = Mat::from_fn(nb, 1, |i, _| w_next[i]);
        let shed = Mat::from_fn(nw - ns, 1, |i, _| wake[ns + i]);
        let b = &self.matrices.source * &wv - self.matrices.wake.subcols(ns, nw - ns) * &shed;
        let x = self.march.solve(&b);
        let phi: Vec<f64> = (0..nb).map(|i| x[(i, 0)]).collect();
        let jump = self.kutta.apply(&phi);
        wake[..ns].copy_from_slice(&jump);
        DiscreteState { phi, wake }
    }

    /// Harmonic response φ̂ to a downwash amplitude ŵ at z₀ = e^{iωΔt}.
    pub fn harmonic(&self, z0: c64, w: &[c64]) -> Vec<c64> {
        let nb = self.mesh.body_panels();
        let ns = self.kutta.strips();
        let rows = self.mesh.wake_rows;
        // D(z₀) = Σ_r z₀^{−r} D_r (n_B × n_s).
        let zinv = c64::new(1.0, 0.0) / z0;
        let mut dz = Mat::<c64>::zeros(nb, ns);
        let mut pow = c64::new(1.0, 0.0);
        for r in 0..rows {
            for j in 0..ns {
                for i in 0..nb {
                    dz[(i, j)] += pow * self.matrices.wake[(i, r * ns + j)];
                }
            }
            pow *= zinv;
        }
        let mut a = Mat::<c64>::from_fn(nb, nb, |i, k| c64::new(self.matrices.doublet[(i, k)], 0.0));
        for (j, e) in self.kutta.edges().iter().enumerate() {
            for i in 0..nb {
                a[(i, e.upper)] += dz[(i, j)];
                a[(i, e.lower)] -= dz[(i, j)];
            }
        }
        let wr = Mat::from_fn(nb, 2, |i, c| if c == 0 { w[i].re } else { w[i].im });
        let bw = &self.matrices.source * &wr;
        let rhs = Mat::from_fn(nb, 1, |i, _| c64::new(bw[(i, 0)], bw[(i, 1)]));
        let x = a.partial_piv_lu().solve(&rhs);
        (0..nb).map(|i| x[(i, 0)]).collect()
    }
}
