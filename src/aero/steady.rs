//! The steady problem (docs/method.md §3.2, Eq. 10).
//!
//! In steady flow every wake row of strip j carries the Kutta jump of that strip, so the
//! wake's influence folds into the trailing-edge columns: with D_Σ (n_B × n_s) the sum of
//! the wake columns of each strip over its rows,
//!
//!   (C + D_Σ K) φ_s = B_σ σ,   σ = ∂φ/∂n = −V∞·n   (a body at rest).
//!
//! The factorised matrix also gives T = (C + D_Σ K)⁻¹ B_σ of the unsteady model.
//!
//! The steady wake of infinite length. D_Σ is the truncated wake's, whose end leaves a
//! starting vortex of each strip's circulation, and its upwash is a steady lift loss
//! (2.7 % at aspect ratio 20 for a 10-chord wake). The steady answers (the lift, the
//! divergence speed) add the sheet's tail to infinity, D_tail (`InfluenceMatrices::tail`):
//! (C + (D_Σ + D_tail) K)⁻¹ = (I − Y_t S_t⁻¹ K) (C + D_Σ K)⁻¹, Y_t = (C + D_Σ K)⁻¹ D_tail,
//! S_t = I + K Y_t, a rank-n_s correction of any solution ([`SteadySolver::infinite_wake`]).
//! The unsteady model keeps the truncated wake: at a flutter frequency the far wake's
//! vorticity alternates in sign along it and its influence cancels (docs/method.md §2).
//!
//! Only C is factorised (the unsteady model needs C⁻¹ anyway): D_Σ K has rank n_s, so
//! (C + D_Σ K)⁻¹ = C⁻¹ − Y S⁻¹ K C⁻¹ with Y = C⁻¹ D_Σ and the n_s × n_s capacitance
//! S = I + K Y (Sherman–Morrison–Woodbury). That halves the cost of the largest dense
//! stage after the influence matrices (one O(n_B³) LU instead of two).

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;

use crate::aero::influence::InfluenceMatrices;
use crate::aero::kutta::KuttaJump;
use crate::aero::reflected_lu::{OddBlock, ReflectedLu};
use crate::error::{Error, Result};
use crate::geometry::{Mesh, Vec3};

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

/// K X: the trailing-edge jumps of the columns of X (n_s × m).
fn kutta_rows(kutta: &KuttaJump, x: &Mat<f64>) -> Mat<f64> {
    let e = kutta.edges();
    Mat::from_fn(e.len(), x.ncols(), |j, k| x[(e[j].upper, k)] - x[(e[j].lower, k)])
}

/// The steady system, factorised once.
pub struct SteadySolver {
    /// LU of C (split by the z-reflection when the mesh has it).
    lu_c: ReflectedLu,
    kutta: KuttaJump,
    /// D_Σ (n_B × n_s).
    d_sum: Mat<f64>,
    /// Y = C⁻¹ D_Σ (n_B × n_s).
    y: Mat<f64>,
    /// C⁻ᵀ Kᵀ (n_B × n_s), for the transposed solves.
    y_t: Mat<f64>,
    /// LU of the capacitance S = I + K Y (n_s × n_s).
    capacitance: PartialPivLu<f64>,
    /// B_σ's odd block when C has the reflection, for the odd downwash of the lifting
    /// problem ([`SteadySolver::apply_t_odd`]).
    source_odd: Option<OddBlock>,
    /// Y_t = (C + D_Σ K)⁻¹ D_tail (n_B × n_s) and the LU of S_t = I + K Y_t (module docs).
    tail_y: Mat<f64>,
    tail_capacitance: PartialPivLu<f64>,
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
    /// Factorises C and the capacitance S = I + K C⁻¹ D_Σ.
    pub fn new(mesh: &Mesh, matrices: &InfluenceMatrices) -> Result<Self> {
        let kutta = KuttaJump::new(&mesh.trailing_edges, mesh.body_panels());
        let ns = kutta.strips();
        let lu_c = ReflectedLu::new(matrices.doublet.as_ref(), matrices.z_partners.as_deref());
        let d_sum = if ns > 0 { wake_sum(mesh, &matrices.wake) } else { Mat::zeros(mesh.body_panels(), 0) };
        // D_Σ and Kᵀ are odd (D_{īw} = −D_iw; a trailing edge's upper and lower panels
        // are partners): the odd block's solves alone (reflected_lu's module docs).
        let y = lu_c.solve_odd(&d_sum);
        let y_t = lu_c.solve_odd_transpose(&kutta.to_dense().transpose().to_owned());
        let mut s = kutta_rows(&kutta, &y);
        for j in 0..ns {
            s[(j, j)] += 1.0;
        }
        let capacitance = s.partial_piv_lu();
        let source_odd = lu_c.odd_block_of(matrices.source.as_ref());
        let mut solver = SteadySolver {
            lu_c,
            kutta,
            d_sum,
            y,
            y_t,
            capacitance,
            source_odd,
            tail_y: Mat::zeros(mesh.body_panels(), 0),
            tail_capacitance: Mat::<f64>::identity(0, 0).partial_piv_lu(),
        };
        if ns > 0 {
            // D_tail is odd, as D_Σ is.
            let tail_y = solver.solve_a_odd(&matrices.tail);
            let mut st = kutta_rows(&solver.kutta, &tail_y);
            for j in 0..ns {
                st[(j, j)] += 1.0;
            }
            solver.tail_capacitance = st.partial_piv_lu();
            solver.tail_y = tail_y;
        }
        Ok(solver)
    }

    /// The solutions x = (C + D_Σ K)⁻¹ b of the truncated wake made the steady wake's of
    /// infinite length, (C + (D_Σ + D_tail) K)⁻¹ b = x − Y_t S_t⁻¹ K x (module docs).
    pub fn infinite_wake(&self, mut x: Mat<f64>) -> Mat<f64> {
        if self.kutta.strips() > 0 {
            let t = self.tail_capacitance.solve(&kutta_rows(&self.kutta, &x));
            x -= &self.tail_y * &t;
        }
        x
    }

    /// (C + D_Σ K)⁻¹ b for the columns of b.
    fn solve_a(&self, b: &Mat<f64>) -> Mat<f64> {
        self.correct(self.lu_c.solve(b))
    }

    /// [`SteadySolver::solve_a`] for odd b: Y is odd, so the result is.
    fn solve_a_odd(&self, b: &Mat<f64>) -> Mat<f64> {
        self.correct(self.lu_c.solve_odd(b))
    }

    /// x − Y S⁻¹ K x (x = C⁻¹ b): the Kutta condition's rank-n_s correction.
    fn correct(&self, mut x: Mat<f64>) -> Mat<f64> {
        if self.kutta.strips() > 0 {
            let t = self.capacitance.solve(&kutta_rows(&self.kutta, &x));
            x -= &self.y * &t;
        }
        x
    }

    /// (C + D_Σ K)⁻ᵀ b for odd columns b: the modal loads' and the Kutta jumps' rows are
    /// ([`crate::aeroelastic::harmonic`] projects the wake's columns on them).
    pub(crate) fn solve_transpose_odd(&self, b: &Mat<f64>) -> Mat<f64> {
        self.solve_a_transpose_odd(b)
    }

    /// (C + D_Σ K)⁻ᵀ b = z − C⁻ᵀKᵀ S⁻ᵀ D_Σᵀ z with z = C⁻ᵀ b.
    fn solve_a_transpose(&self, b: &Mat<f64>) -> Mat<f64> {
        self.correct_transpose(self.lu_c.solve_transpose(b))
    }

    /// [`SteadySolver::solve_a_transpose`] for odd b (C⁻ᵀKᵀ is odd).
    fn solve_a_transpose_odd(&self, b: &Mat<f64>) -> Mat<f64> {
        self.correct_transpose(self.lu_c.solve_odd_transpose(b))
    }

    /// z − C⁻ᵀKᵀ S⁻ᵀ D_Σᵀ z (z = C⁻ᵀ b).
    fn correct_transpose(&self, mut z: Mat<f64>) -> Mat<f64> {
        if self.kutta.strips() > 0 {
            let t = self.capacitance.solve_transpose(&(self.d_sum.transpose() * &z));
            z -= &self.y_t * &t;
        }
        z
    }

    /// W = C⁻ᵀ Kᵀ (n_B × n_s): the rows of K C⁻¹, which the wake pencil's H = K C⁻¹ D
    /// is built from.
    pub fn c_inverse_transpose_kutta(&self) -> &Mat<f64> {
        &self.y_t
    }

    /// The LU factorisation of C (the unsteady model's C⁻¹).
    pub fn lu_c(&self) -> &ReflectedLu {
        &self.lu_c
    }

    /// Solves the steady problem of the infinite wake, (C + (D_Σ + D_tail) K) φ = B_σ σ,
    /// for each freestream.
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
        let phi = self.infinite_wake(self.solve_a(&rhs));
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
        self.solve_a(&(&matrices.source * w))
    }

    /// T w for odd columns w: every modal downwash of a symmetric wing
    /// ([`crate::aero::reflected_lu`]'s module docs, checked in debug builds): B_σ's odd
    /// block and C's odd LU only, a third of [`SteadySolver::apply_t`]'s work. Without
    /// the reflection it is [`SteadySolver::apply_t`].
    pub fn apply_t_odd(&self, matrices: &InfluenceMatrices, w: &Mat<f64>) -> Mat<f64> {
        match &self.source_odd {
            Some(source) => self.solve_a_odd(&source.mul(w)),
            None => self.apply_t(matrices, w),
        }
    }

    /// L T = (B_σᵀ (C + D_Σ K)⁻ᵀ Lᵀ)ᵀ for the rows of L (m × n_B), without forming T.
    pub fn left_apply_t(&self, matrices: &InfluenceMatrices, l: &Mat<f64>) -> Mat<f64> {
        let v = self.solve_a_transpose(&l.transpose().to_owned());
        (matrices.source.transpose() * &v).transpose().to_owned()
    }

    /// L T for rows of L that are odd (the Kutta jumps' combinations), as
    /// [`SteadySolver::apply_t_odd`].
    pub fn left_apply_t_odd(&self, matrices: &InfluenceMatrices, l: &Mat<f64>) -> Mat<f64> {
        match &self.source_odd {
            Some(source) => {
                let v = self.solve_a_transpose_odd(&l.transpose().to_owned());
                source.mul_transpose(&v).transpose().to_owned()
            }
            None => self.left_apply_t(matrices, l),
        }
    }

    /// K (C + D_Σ K)⁻¹ D (n_s × n_W): the Kutta jumps of the steady operator's response to
    /// each wake value's influence, the Kutta rows of the full-order flutter point's
    /// projections ([`crate::aeroelastic::harmonic`]); they do not depend on the structure.
    pub fn kutta_projection(&self, matrices: &InfluenceMatrices) -> Mat<f64> {
        let k = self.kutta.to_dense().transpose().to_owned();
        self.solve_a_transpose_odd(&k).transpose() * &matrices.wake
    }

    /// The Kutta jump operator used.
    pub fn kutta(&self) -> &KuttaJump {
        &self.kutta
    }
}
