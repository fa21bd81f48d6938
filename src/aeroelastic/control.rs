//! A trailing-edge flap's steady aerodynamic derivatives (docs/method.md §2.3) and a
//! feedback law closed through it (§3.10).
//!
//! Contract: for a model whose beam carries a free flap ([`BeamFlap`]), [`derivatives`]
//! returns dC_L/dβ and dC_L/dα of the wing and the flap's hinge-moment derivatives
//! dC_h/dβ and dC_h/dα, per radian, of the steady flow with the infinite wake (the
//! k → 0 limit of the unsteady loads, the same limit divergence uses). β and the rigid
//! pitch α are motions like any mode's: their downwash E (Eq. 22), the potential
//! T∞ E of the steady operator with the wake's tail to infinity (§2), the pressure
//! O T∞ E and the own-motion term P_m (§3.6), so the steady lift of a motion q is
//! L = −ρU² (S_L O T∞ E − S_L P_m) q with the plunge's load row S_L, and the hinge moment
//! the same with the flap's row. C_L is on the half wing's planform area, C_h on the
//! flap's area times its mean chord, positive trailing edge down (the sense of β).

use faer::{c64, Mat};
use serde::{Deserialize, Serialize};

use crate::aero::motion::{pitch, plunge, Motion};
use crate::aero::AeroModel;
use crate::aeroelastic::coupling::Coupling;
use crate::aeroelastic::state_space::{AeroelasticModel, PanelLoads, StructuralFeedback};
use crate::config::{Actuator, Feedback};
use crate::geometry::{Component, Mesh, Vec3};
use crate::structure::beam::{BeamFlap, StructuralModes};

/// Steady derivatives of a flap, per radian.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlapDerivatives {
    /// dC_L/dβ: the wing's lift per flap angle (the flap's effectiveness).
    pub lift: f64,
    /// dC_L/dα of the wing, for comparison (a rigid pitch about the root's elastic axis).
    pub lift_alpha: f64,
    /// dC_h/dβ: the hinge moment per flap angle (negative: the air holds the flap back).
    pub hinge: f64,
    /// dC_h/dα: the hinge moment per angle of attack.
    pub hinge_alpha: f64,
    /// The flap's planform area S_f of C_h, in b².
    pub area: f64,
    /// The flap's mean chord c̄_f of C_h, in b.
    pub chord: f64,
}

/// The feedback law β_c = g_w w(L) + g_θ θ(L) + g_ẇ ẇ(L) + g_θ̇ θ̇(L) through the free
/// flap of `modes` and its `actuator` (docs/method.md §3.10): the actuator's output loads
/// mode i with K_β φ_β,i β_a, and the command reads g_p,j = g_w w_j(L) + g_θ θ_j(L) and
/// g_r,j the same with the rate gains. `None` without a free flap, or with every gain 0
/// and an ideal actuator (a lagged one with no law is the plant's: its input's path).
pub fn feedback(modes: &StructuralModes, law: &Feedback, actuator: &Actuator) -> Option<StructuralFeedback> {
    modes.beam.flap.as_ref()?;
    if !law.is_active() && actuator.states() == 0 {
        return None;
    }
    let nq = modes.count();
    let kb = modes.beam.hinge_stiffness();
    let tip: Vec<_> = (0..nq).map(|j| modes.at(j, modes.beam.length)).collect();
    let ([gw, gt], [gwr, gtr]) = law.gains();
    Some(StructuralFeedback {
        force: (0..nq).map(|i| kb * modes.flap_rotation(i)).collect(),
        position: tip.iter().map(|s| gw * s.w + gt * s.theta).collect(),
        rate: tip.iter().map(|s| gwr * s.w + gtr * s.theta).collect(),
        actuator: *actuator,
    })
}

/// What a flutter analysis reports of a free flap.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlapSummary {
    /// Its steady derivatives.
    pub derivatives: FlapDerivatives,
    /// The branch (mode number, from 1) that is the flap's: the in-vacuo mode whose
    /// kinetic energy is most in β (φ_β² M_ββ of the unit-mass modes).
    pub branch: usize,
    /// That mode's share of its kinetic energy in β, φ_β² M_ββ (0 to 1 for a mode whose
    /// β and beam parts do not cancel).
    pub share: f64,
    /// How well the flap's command reaches each branch of the open-loop plant at its
    /// flutter crossing ([`reach`]), in mode order; empty without a crossing.
    #[serde(default)]
    pub reach: Vec<f64>,
    /// The speed `reach` is at: the open loop's flutter crossing (the ROM's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach_speed: Option<f64>,
}

impl FlapSummary {
    /// The summary of `modes`' flap with its steady `derivatives` ([`derivatives`]: they
    /// depend on the aerodynamics and the elastic axis alone, so a model keeps them
    /// across structural changes); `None` without a free flap.
    pub fn of(derivatives: FlapDerivatives, modes: &StructuralModes) -> Option<Self> {
        modes.beam.flap.as_ref()?;
        let inertia = modes.beam.flap_inertia();
        let (branch, share) = (0..modes.count())
            .map(|i| (i, modes.flap_rotation(i).powi(2) * inertia))
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        Some(FlapSummary { derivatives, branch: branch + 1, share, reach: Vec::new(), reach_speed: None })
    }
}

/// How well a flap command reaches each of the given roots `lambdas` of `system` at
/// speed `u` (docs/method.md §3.10): with A = V Λ V⁻¹ and b the command's column of
/// B = P⁻¹E, the command drives root j by (V⁻¹ b)_j, so r_j = |(V⁻¹ b)_j| ‖v_j‖ / ‖b‖ is
/// the size of root j's part of the command's response relative to the command's (in
/// the state's norm; the parts of non-orthogonal eigenvectors may sum to more than 1):
/// the modal controllability, independent of the eigenvectors' scale. To first order a
/// gain g on an output c moves root j by g (V⁻¹ b)_j (c v_j), so a root the flap barely
/// reaches (r ≪ the others') is one a law through the flap can barely move. `None` without a free flap or where the eigenproblem fails.
pub fn reach(system: &AeroelasticModel, modes: &StructuralModes, u: f64, lambdas: &[c64]) -> Option<Vec<f64>> {
    use faer::linalg::solvers::Solve;
    let column = crate::aeroelastic::export::flap_input(modes)?;
    let (p, _) = system.p_r(u);
    let n = p.nrows();
    let e = Mat::from_fn(n, 1, |i, _| column.get(i).copied().unwrap_or(0.0)); // structural rows first
    let b = p.partial_piv_lu().solve(&e);
    let evd = system.state_matrix(u).eigen().ok()?;
    let (values, vectors) = (evd.S(), evd.U());
    let bc = Mat::from_fn(n, 1, |i, _| c64::new(b[(i, 0)], 0.0));
    let x = vectors.partial_piv_lu().solve(&bc);
    let bnorm = (0..n).map(|i| b[(i, 0)] * b[(i, 0)]).sum::<f64>().sqrt();
    let out = lambdas
        .iter()
        .map(|l| {
            let j = (0..n).min_by(|&i, &k| (values[i] - l).norm().total_cmp(&(values[k] - l).norm())).unwrap_or(0);
            let vnorm = (0..n).map(|i| vectors[(i, j)].norm_sqr()).sum::<f64>().sqrt();
            x[(j, 0)].norm() * vnorm / bnorm
        })
        .collect::<Vec<f64>>();
    out.iter().all(|r| r.is_finite()).then_some(out)
}

/// The flap's rotation alone, β = 1 about its hinge line ĥ: e_θ = ĥ, e_r = ĥ × (r − r_h)
/// on the flap's panels, nothing elsewhere.
pub fn flap_motion(mesh: &Mesh, flap: &BeamFlap) -> Motion {
    let a = flap.axis();
    let axis = Vec3::new(a[0], a[1], a[2]);
    let h = flap.hinge[0];
    let h0 = Vec3::new(h[0], h[1], h[2]);
    let (displacement, rotation) = mesh
        .panels
        .iter()
        .zip(&mesh.components)
        .map(|(p, c)| {
            if *c != Component::Body && flap.contains(p.centroid.x, p.centroid.y) {
                (axis.cross(&(p.centroid - h0)), axis)
            } else {
                (Vec3::zeros(), Vec3::zeros())
            }
        })
        .unzip();
    Motion { displacement, rotation }
}

/// The steady derivatives of `flap` on `aero`'s wing; the pitch of `lift_alpha` is about
/// the spanwise axis through x = `x_ea` (any axis gives the same lift slope: a rigid
/// pitch's downwash differs from the freestream's at α only by the own-motion terms,
/// which §3.6's correction matches to 0.02 %).
pub fn derivatives(aero: &AeroModel, flap: &BeamFlap, x_ea: f64) -> FlapDerivatives {
    let mesh = &aero.mesh;
    let columns = Coupling::of_motions(mesh, vec![pitch(mesh, x_ea), flap_motion(mesh, flap)]);
    let loads = PanelLoads::new(aero, &columns);
    // Steady pressure per unit motion, ½C_p = O T∞ E − P_m (Eqs. 25, 29 with the tail).
    let half_cp = aero.pressure.apply_columns(&aero.steady.infinite_wake(loads.te.clone())) - &loads.pm;
    let rows = Coupling::of_motions(mesh, vec![plunge(mesh), flap_motion(mesh, flap)]);
    let k = &rows.s * &half_cp;
    // Ξ = −ρU² K q = q∞ S C: the coefficient of row i per unit column j is −2 K_ij / S.
    let (area, chord) = flap_planform(flap, aero);
    let lift_area = mesh.reference_area;
    FlapDerivatives {
        lift: -2.0 * k[(0, 1)] / lift_area,
        lift_alpha: -2.0 * k[(0, 0)] / lift_area,
        hinge: -2.0 * k[(1, 1)] / (area * chord),
        hinge_alpha: -2.0 * k[(1, 0)] / (area * chord),
        area,
        chord,
    }
}

/// The flap's planform area and mean chord: the trapezoid between its ends, each end's
/// flap chord c_f c(y).
fn flap_planform(flap: &BeamFlap, aero: &AeroModel) -> (f64, f64) {
    let c = &aero.config;
    let [h0, h1] = flap.hinge;
    let plan = crate::geometry::wing::WingSpec::resolve(c).planform();
    let cf = c.flap.chord_fraction;
    let (c0, c1) = (cf * plan.chord(h0[1]), cf * plan.chord(h1[1]));
    let span = h1[1] - h0[1];
    let area = 0.5 * (c0 + c1) * span;
    (area, area / span)
}
