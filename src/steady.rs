//! The steady problem (DESIGN.md §3.2, Eq. 10).
//!
//! In steady flow every wake row of strip j carries the Kutta jump of that strip, so the
//! wake's influence folds into the trailing-edge columns: with D_Σ (n_B × n_s) the sum of
//! the wake columns of each strip over its rows,
//!
//!   (C + D_Σ K) φ_s = B_σ σ,   σ = ∂φ/∂n = −V∞·n   (a body at rest).
//!
//! The factorised matrix also gives T = (C + D_Σ K)⁻¹ B_σ of the unsteady model.

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;

use crate::error::{Error, Result};
use crate::geometry::{Mesh, Vec3};
use crate::influence::InfluenceMatrices;
use crate::kutta::KuttaJump;

/// D_Σ: the wake influence summed over the rows of each strip (n_B × n_s).
pub fn wake_sum(mesh: &Mesh, wake: &Mat<f64>) -> Mat<f64> {
    let ns = mesh.strips();
    let nb = mesh.body_panels();
    let mut sum = Mat::zeros(nb, ns);
    for r in 0..mesh.wake_rows {
        for j in 0..ns {
            let col = r * ns + j;
            for i in 0..nb {
                sum[(i, j)] += wake[(i, col)];
            }
        }
    }
    sum
}

/// The steady system, factorised once.
pub struct SteadySolver {
    lu: PartialPivLu<f64>,
    kutta: KuttaJump,
}

/// The steady potential for one freestream.
#[derive(Debug, Clone)]
pub struct SteadySolution {
    /// Freestream velocity V∞ (per unit speed when |V∞| = 1).
    pub freestream: Vec3,
    /// Perturbation potential φ at each body panel.
    pub phi: Vec<f64>,
    /// Source strength σ = −V∞·n at each body panel.
    pub sigma: Vec<f64>,
    /// Kutta jump Δφ of each wake strip: the strip's circulation Γ_j.
    pub circulation: Vec<f64>,
}

impl SteadySolver {
    /// Factorises C + D_Σ K.
    pub fn new(mesh: &Mesh, matrices: &InfluenceMatrices) -> Result<Self> {
        let kutta = KuttaJump::new(&mesh.trailing_edges, mesh.body_panels());
        let mut a = matrices.doublet.clone();
        if kutta.strips() > 0 {
            kutta.fold_into(&mut a, &wake_sum(mesh, &matrices.wake));
        }
        let lu = a.partial_piv_lu();
        Ok(SteadySolver { lu, kutta })
    }

    /// Solves (C + D_Σ K) φ = B_σ σ for each freestream.
    pub fn solve(
        &self,
        mesh: &Mesh,
        matrices: &InfluenceMatrices,
        freestreams: &[Vec3],
    ) -> Result<Vec<SteadySolution>> {
        let nb = mesh.body_panels();
        let sigmas: Vec<Vec<f64>> =
            freestreams.iter().map(|v| mesh.panels.iter().map(|p| -v.dot(&p.normal)).collect()).collect();
        let s = Mat::from_fn(nb, freestreams.len(), |i, k| sigmas[k][i]);
        let rhs = &matrices.source * &s;
        let phi = self.lu.solve(&rhs);
        let mut out = Vec::with_capacity(freestreams.len());
        for (k, v) in freestreams.iter().enumerate() {
            let phi: Vec<f64> = (0..nb).map(|i| phi[(i, k)]).collect();
            if phi.iter().any(|x| !x.is_finite()) {
                return Err(Error::Numerical { what: "the steady panel system is singular (check the mesh)".into() });
            }
            let circulation = self.kutta.apply(&phi);
            out.push(SteadySolution { freestream: *v, phi, sigma: sigmas[k].clone(), circulation });
        }
        Ok(out)
    }

    /// T w = (C + D_Σ K)⁻¹ B_σ w for the columns of w (n_B × m): the steady potentials of
    /// the downwash distributions w.
    pub fn apply_t(&self, matrices: &InfluenceMatrices, w: &Mat<f64>) -> Mat<f64> {
        self.lu.solve(&(&matrices.source * w))
    }

    /// L T = (B_σᵀ (C + D_Σ K)⁻ᵀ Lᵀ)ᵀ for the rows of L (m × n_B), without forming T.
    pub fn left_apply_t(&self, matrices: &InfluenceMatrices, l: &Mat<f64>) -> Mat<f64> {
        let v = self.lu.solve_transpose(&l.transpose().to_owned());
        (matrices.source.transpose() * &v).transpose().to_owned()
    }

    /// The Kutta jump operator used.
    pub fn kutta(&self) -> &KuttaJump {
        &self.kutta
    }
}
