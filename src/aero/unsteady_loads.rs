//! Linearised unsteady pressure and the loads it integrates to (docs/method.md §3.6, Eq. 25).
//!
//! C_p = −(2/U²)(U O μ̄ + μ̄̇), with the factor 2 on both terms (Eq. 25 drops it), and
//! O φ′ = (V_s/U)·∇_s φ′: the surface derivative of the perturbation potential along the
//! local steady surface velocity V_s (or along x̂ when linearised about the freestream,
//! the paper's choice). In the frequency domain with U = 1 and b = 1 the potentials are
//! per unit U and μ̄̇ = i k μ̄, so Ĉ_p = −2 (O μ̂ + i k μ̂).

use faer::c64;

use crate::aero::surface_gradient::SurfaceGradient;
use crate::config::Linearisation;
use crate::geometry::{Mesh, Vec3};

/// The pressure operator O as a sparse n_B × n_B matrix.
#[derive(Debug, Clone)]
pub struct PressureOperator {
    rows: Vec<Vec<(usize, f64)>>,
}

impl PressureOperator {
    /// O from the surface gradient and the steady surface velocity per unit U at α = 0
    /// (`steady_velocity`, used for [`Linearisation::Steady`]).
    pub fn new(gradient: &SurfaceGradient, steady_velocity: &[Vec3], linearisation: Linearisation) -> Self {
        let rows = (0..steady_velocity.len())
            .map(|i| {
                let v = match linearisation {
                    Linearisation::Steady => steady_velocity[i],
                    Linearisation::Freestream => Vec3::x(),
                };
                gradient.row(i).iter().map(|(k, w)| (*k, v.dot(w))).collect()
            })
            .collect();
        PressureOperator { rows }
    }

    /// O μ for a real vector.
    pub fn apply(&self, mu: &[f64]) -> Vec<f64> {
        self.rows.iter().map(|r| r.iter().map(|&(k, w)| w * mu[k]).sum()).collect()
    }

    /// O X for every column of X (n_B × m).
    pub fn apply_columns(&self, x: &faer::Mat<f64>) -> faer::Mat<f64> {
        let mut out = faer::Mat::zeros(x.nrows(), x.ncols());
        for (i, row) in self.rows.iter().enumerate() {
            for c in 0..x.ncols() {
                out[(i, c)] = row.iter().map(|&(k, w)| w * x[(k, c)]).sum();
            }
        }
        out
    }

    /// L O for the rows of L (m × n_B).
    pub fn left_apply(&self, l: &faer::Mat<f64>) -> faer::Mat<f64> {
        let mut out = faer::Mat::zeros(l.nrows(), l.ncols());
        for (i, row) in self.rows.iter().enumerate() {
            for &(k, w) in row {
                for q in 0..l.nrows() {
                    out[(q, k)] += l[(q, i)] * w;
                }
            }
        }
        out
    }

    /// O μ for a complex vector.
    pub fn apply_complex(&self, mu: &[c64]) -> Vec<c64> {
        self.rows.iter().map(|r| r.iter().fold(c64::new(0.0, 0.0), |s, &(k, w)| s + mu[k] * w)).collect()
    }

    /// The rows of O: (column, weight).
    pub fn rows(&self) -> &[Vec<(usize, f64)>] {
        &self.rows
    }
}

/// Ĉ_p = −2 (O μ̂ + i k μ̂) for harmonic potentials per unit U (U = 1, b = 1).
pub fn harmonic_cp(o: &PressureOperator, mu: &[c64], k: f64) -> Vec<c64> {
    let om = o.apply_complex(mu);
    om.iter().zip(mu).map(|(a, m)| (a + m * c64::new(0.0, k)) * -2.0).collect()
}

/// Complex lift and pitching-moment coefficients of a C_p distribution over `panels`
/// (all when `None`): C_L = Σ −C_p n_z A / S, C_M = Σ −C_p (Δz n_x − Δx n_z) A / (S c)
/// about x = `x_ref`, nose-up positive. S is `area`, c the mesh chord.
pub fn lift_and_moment(mesh: &Mesh, cp: &[c64], panels: Option<&[usize]>, area: f64, x_ref: f64) -> (c64, c64) {
    let mut cl = c64::new(0.0, 0.0);
    let mut cm = c64::new(0.0, 0.0);
    let mut add = |k: usize| {
        let p = &mesh.panels[k];
        let f = -cp[k] * p.area;
        cl += f * p.normal.z;
        cm += f * (p.centroid.z * p.normal.x - (p.centroid.x - x_ref) * p.normal.z);
    };
    match panels {
        Some(list) => list.iter().for_each(|&k| add(k)),
        None => (0..mesh.body_panels()).for_each(&mut add),
    }
    (cl / area, cm / (area * mesh.chord))
}

/// Lift and moment coefficients of each spanwise strip (its own mean chord × width, the
/// moment over the root chord), about x = `x_ref`.
pub fn strip_loads(mesh: &Mesh, cp: &[c64], x_ref: f64) -> Vec<(c64, c64)> {
    mesh.sections
        .iter()
        .enumerate()
        .map(|(j, list)| {
            let area = mesh.strip_chords[j] * (mesh.strip_edges[j + 1] - mesh.strip_edges[j]);
            lift_and_moment(mesh, cp, Some(list), area, x_ref)
        })
        .collect()
}

/// C_p of one step of a time march (U = 1, b = 1): −2 (O μⁿ + (μⁿ − μⁿ⁻¹)/Δt) plus the
/// section-motion pressure `motion` (real part: the motion is held after a step).
pub fn marched_cp(o: &PressureOperator, mu: &[f64], previous: &[f64], dt: f64, motion: &[c64]) -> Vec<c64> {
    let om = o.apply(mu);
    (0..mu.len()).map(|i| c64::new(-2.0 * (om[i] + (mu[i] - previous[i]) / dt) + motion[i].re, 0.0)).collect()
}

/// The pressure of the section's own motion through the steady flow, per unit modal
/// amplitude and U = 1, b = 1, at reduced frequency k:
///
///   ΔĈ_p = 2 V̂_s·(e_θ × x̂) + 2 i k (V̂_s − x̂)·e_r.
///
/// Why: the downwash of Eq. 22 (with V∞ in the normal-rotation term) is the boundary
/// condition of the perturbation seen from the moving section. The perturbation
/// potential of the fixed frame, whose boundary condition has V_s in place of V∞ and a
/// curvature term, differs from it, for a locally rigid motion, by the convected steady
/// perturbation φ_extra = −e_r·∇φ_s, which has no circulation and so no wake. Carried
/// into the pressure at the moving surface point, the quasi-steady part of that
/// difference (with the displacement term e_r·∇C_p,s) is −(2/U) V_s·(relative
/// freestream change) = 2 V̂_s·(e_θ × x̂), and its time derivative gives
/// −2 ∂φ_extra/∂t/U² = 2 ė_r·∇φ_s/U². Both vanish with the freestream linearisation
/// (V_s → U x̂), which is why Eq. 25 has no such term; linearised about the steady flow
/// of a thick section they are what makes a rigid pitch θ give the steady lift of
/// α = θ and a plunge velocity that of α = −ḣ/U (the paper's Eq. 25 omits them; docs/method.md
/// §3.6 gives the term and the evidence: without it rigid pitch gives 0.9 % more lift).
pub fn motion_cp(
    steady_velocity: &[Vec3],
    displacement: &[Vec3],
    rotation: &[Vec3],
    k: f64,
    linearisation: Linearisation,
) -> Vec<c64> {
    steady_velocity
        .iter()
        .zip(displacement.iter().zip(rotation))
        .map(|(v, (d, r))| {
            let v = match linearisation {
                Linearisation::Steady => *v,
                Linearisation::Freestream => Vec3::x(),
            };
            c64::new(2.0 * v.dot(&r.cross(&Vec3::x())), 2.0 * k * (v - Vec3::x()).dot(d))
        })
        .collect()
}
