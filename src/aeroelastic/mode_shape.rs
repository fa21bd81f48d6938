//! The motion and the pressure of one root of the aeroelastic system: what the mode
//! view animates (docs/method.md §3.9).
//!
//! An eigenvalue λ of A(U) with eigenvector q̄ = [q̇; q; c] (q̇ = λq) is the motion
//! Re(q̄ e^{λt}). Its structural part moves every point of the wing with its beam section
//! ([`crate::aeroelastic::coupling::point_motion`], Eq. 21): the panel corners move by
//! Σᵢ qᵢ e_r,i. Its pressure is Eq. 25 with the body potential of Eq. 23,
//! μ̄ = U T E q + T F q̇ + X̄ c, and μ̄̇ = λ μ̄:
//!
//!   ΔC_p = −(2/U²)(U O + λ) μ̄ + 2 P_m q + (2/U) Q_m q̇,
//!
//! the same terms the generalised loads of [`crate::aeroelastic::state_space`] integrate.
//! The mode is scaled so that the largest corner displacement is 1 b, with the tip
//! plunge real and positive (the tip twist when the tip does not plunge): ΔC_p is then
//! per semichord of the largest displacement.

use faer::c64;
use serde::{Deserialize, Serialize};

use crate::aero::model::AeroModel;
use crate::aeroelastic::coupling::{point_motion, Coupling};
use crate::aeroelastic::state_space::PanelLoads;
use crate::geometry::Component;
use crate::structure::beam::StructuralModes;

/// Plunge and twist of one wing section in a mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionMode {
    /// Span station y from the wing root, in b.
    pub station: f64,
    /// Plunge w of the elastic axis (up), complex amplitude in b.
    pub plunge: [f64; 2],
    /// Twist θ (nose-up), complex amplitude in rad.
    pub twist: [f64; 2],
    /// Phase of the twist relative to the plunge, degrees in (−180, 180]: positive when
    /// the twist leads.
    pub phase_deg: f64,
}

/// One root of the aeroelastic system at one speed: its eigenvalue, the motion of the
/// wing and the unsteady pressure. (Read back without its arrays, they are empty: the JS
/// API passes them as typed arrays beside the rest.)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RootMode {
    /// U/(bω_θ); 0 for an in-vacuo mode.
    pub speed: f64,
    /// The branch (its in-vacuo mode, 1 = the lowest).
    pub branch: usize,
    /// λ/ω_θ as (re, im): the U-g graph's damping and the U-ω graph's frequency.
    pub eigenvalue: [f64; 2],
    /// The generalised coordinates q (complex), scaled as in the module docs.
    pub q: Vec<[f64; 2]>,
    /// The tip section.
    pub tip: SectionMode,
    /// The section at the asked span station (the tip by default).
    pub section: SectionMode,
    /// Largest corner displacement before scaling is 1 b: the scale of `q` to the
    /// eigenvector the solver returned (for tests).
    #[serde(skip)]
    pub scale: c64,
    /// Complex displacement of each body panel's corners: panel p, corner c, coordinate
    /// k at `12p + 3c + k` (re), in b. The fuselage does not move.
    #[serde(default)]
    pub displacement_re: Vec<f64>,
    /// The imaginary parts, laid out as `displacement_re`.
    #[serde(default)]
    pub displacement_im: Vec<f64>,
    /// ΔC_p on each body panel (re), per b of the largest displacement; zero in vacuo.
    #[serde(default)]
    pub cp_re: Vec<f64>,
    /// Its imaginary parts.
    #[serde(default)]
    pub cp_im: Vec<f64>,
}

impl RootMode {
    /// The names of the per-corner and per-panel arrays, which the JS API passes as typed
    /// arrays beside the rest.
    pub const ARRAYS: [&'static str; 4] = ["displacement_re", "displacement_im", "cp_re", "cp_im"];

    /// The arrays named by [`RootMode::ARRAYS`], in its order.
    pub fn arrays_mut(&mut self) -> [&mut Vec<f64>; 4] {
        [&mut self.displacement_re, &mut self.displacement_im, &mut self.cp_re, &mut self.cp_im]
    }
}

/// The plunge and twist of the beam section at `y` = y_root + s (s along the beam axis;
/// the span station when unswept) for generalised coordinates `q`.
pub fn section_mode(modes: &StructuralModes, q: &[c64], y: f64) -> SectionMode {
    let mut w = c64::new(0.0, 0.0);
    let mut theta = c64::new(0.0, 0.0);
    for (i, qi) in q.iter().enumerate() {
        let s = modes.at(i, y - modes.beam.root);
        w += qi * s.w;
        theta += qi * s.theta;
    }
    let phase = if w.norm() > 0.0 && theta.norm() > 0.0 { (theta / w).arg().to_degrees() } else { 0.0 };
    SectionMode { station: y, plunge: [w.re, w.im], twist: [theta.re, theta.im], phase_deg: phase }
}

/// The inputs of [`root_mode`]: the models a root belongs to.
pub struct RootContext<'a> {
    /// The aerodynamic model.
    pub aero: &'a AeroModel,
    /// The structural modes.
    pub modes: &'a StructuralModes,
    /// Their coupling to the panels.
    pub coupling: &'a Coupling,
    /// Their panel potentials and section-motion pressure.
    pub loads: &'a PanelLoads,
    /// The elastic axis, x in mesh units.
    pub x_ea: f64,
}

/// The root of eigenvalue `lambda` at speed `u` with eigenvector `x` = [q̇; q; c]
/// (any scale), seen at the span station `y` (b from the root). At `u` = 0 the
/// aerodynamic part is ignored (in vacuo: no pressure).
pub fn root_mode(ctx: &RootContext, u: f64, branch: usize, lambda: c64, x: &[c64], y: f64) -> RootMode {
    let nq = ctx.modes.count();
    let q_raw = &x[nq..2 * nq];
    let mesh = &ctx.aero.mesh;
    let corner_motion = |q: &[c64]| -> Vec<[c64; 3]> {
        let mut out = Vec::with_capacity(4 * mesh.body_panels());
        for (p, comp) in mesh.panels.iter().zip(&mesh.components) {
            for r in &p.corners {
                let mut d = [c64::new(0.0, 0.0); 3];
                if *comp != Component::Body {
                    for (i, qi) in q.iter().enumerate() {
                        let (e, _) = point_motion(ctx.modes, i, r, ctx.x_ea);
                        for k in 0..3 {
                            d[k] += qi * e[k];
                        }
                    }
                }
                out.push(d);
            }
        }
        out
    };
    let raw = corner_motion(q_raw);
    let largest = raw.iter().map(|d| (d[0].norm_sqr() + d[1].norm_sqr() + d[2].norm_sqr()).sqrt()).fold(0.0, f64::max);
    let tip_y = ctx.modes.beam.root + ctx.modes.beam.length;
    let tip_raw = section_mode(ctx.modes, q_raw, tip_y);
    let (w, t) = (c64::new(tip_raw.plunge[0], tip_raw.plunge[1]), c64::new(tip_raw.twist[0], tip_raw.twist[1]));
    // The phase reference: the tip plunge, or the twist of a tip that does not plunge.
    let reference = if w.norm() > 1e-9 * largest {
        w / w.norm()
    } else if t.norm() > 0.0 {
        t / t.norm()
    } else {
        c64::new(1.0, 0.0)
    };
    let scale = if largest > 0.0 { reference * largest } else { c64::new(1.0, 0.0) };
    let x: Vec<c64> = x.iter().map(|v| v / scale).collect();
    let q = &x[nq..2 * nq];
    let qdot = &x[..nq];
    let disp: Vec<[c64; 3]> = raw.iter().map(|d| [d[0] / scale, d[1] / scale, d[2] / scale]).collect();
    let cp = if u > 0.0 {
        panel_pressure(ctx, u, lambda, q, qdot, &x[2 * nq..])
    } else {
        vec![c64::new(0.0, 0.0); mesh.body_panels()]
    };
    let flat = |part: fn(&c64) -> f64| disp.iter().flat_map(|d| d.iter().map(part)).collect::<Vec<f64>>();
    RootMode {
        speed: u,
        branch,
        eigenvalue: [lambda.re, lambda.im],
        q: q.iter().map(|v| [v.re, v.im]).collect(),
        tip: section_mode(ctx.modes, q, tip_y),
        section: section_mode(ctx.modes, q, y),
        scale,
        displacement_re: flat(|v| v.re),
        displacement_im: flat(|v| v.im),
        cp_re: cp.iter().map(|v| v.re).collect(),
        cp_im: cp.iter().map(|v| v.im).collect(),
    }
}

/// ΔC_p of the motion (q, q̇, c) at speed U and rate λ (module docs).
fn panel_pressure(ctx: &RootContext, u: f64, lambda: c64, q: &[c64], qdot: &[c64], c: &[c64]) -> Vec<c64> {
    let nb = ctx.aero.mesh.body_panels();
    let loads = ctx.loads;
    let xbar = &ctx.aero.rom.x_bar;
    let mu: Vec<c64> = (0..nb)
        .map(|i| {
            let mut m = c64::new(0.0, 0.0);
            for j in 0..q.len() {
                m += q[j] * (u * loads.te[(i, j)]) + qdot[j] * loads.tf[(i, j)];
            }
            for (a, ca) in c.iter().enumerate() {
                m += ca * xbar[(i, a)];
            }
            m
        })
        .collect();
    let om = ctx.aero.pressure.apply_complex(&mu);
    (0..nb)
        .map(|i| {
            let mut cp = -(om[i] * u + mu[i] * lambda) * (2.0 / (u * u));
            for j in 0..q.len() {
                cp += q[j] * (2.0 * loads.pm[(i, j)]) + qdot[j] * (2.0 / u * loads.qm[(i, j)]);
            }
            cp
        })
        .collect()
}

/// The displacement of a point in the rigid section motion of a mode, for tests: the
/// same `point_motion` the corners use.
#[cfg(test)]
fn corner(modes: &StructuralModes, q: &[c64], r: &crate::geometry::Vec3, x_ea: f64) -> [c64; 3] {
    let mut d = [c64::new(0.0, 0.0); 3];
    for (i, qi) in q.iter().enumerate() {
        let (e, _) = point_motion(modes, i, r, x_ea);
        for k in 0..3 {
            d[k] += qi * e[k];
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::geometry::Vec3;

    #[test]
    fn a_nose_up_twist_moves_the_leading_edge_up_and_the_trailing_edge_down() {
        // Sign check of Eq. 21 at a corner: a nose-up twist θ about the elastic axis at
        // x_ea moves a point at x by w = −θ (x − x_ea): the leading edge (x = 0) up by
        // θ x_ea and the trailing edge down. A mode with θ only (x_α = 0 decouples).
        let cfg = Config { x_alpha: 0.0, ..Config::default() };
        let modes = crate::structure::beam::Beam::of_config(&cfg, crate::geometry::CHORD).modes(4).unwrap();
        let tip = modes.beam.root + modes.beam.length;
        let torsion = (0..4).find(|&i| modes.at(i, tip).theta.abs() > 1e-6).unwrap();
        let mut q = vec![c64::new(0.0, 0.0); 4];
        q[torsion] = c64::new(1.0, 0.0);
        let theta = modes.at(torsion, tip).theta;
        let x_ea = 1.0 + cfg.a;
        let le = corner(&modes, &q, &Vec3::new(0.0, tip, 0.0), x_ea);
        let te = corner(&modes, &q, &Vec3::new(2.0, tip, 0.0), x_ea);
        // The decoupled torsion mode's tip plunge is round-off (~1e-11 θ here).
        let w = modes.at(torsion, tip).w;
        assert!(w.abs() < 1e-9 * theta.abs());
        assert!((le[2].re - (w + theta * x_ea)).abs() < 1e-14);
        assert!((te[2].re - (w - theta * (2.0 - x_ea))).abs() < 1e-14);
        let s = section_mode(&modes, &q, tip);
        assert!((s.plunge[0] - w).abs() < 1e-15 && s.plunge[1] == 0.0);
        assert!((s.twist[0] - theta).abs() < 1e-15);
    }

    #[test]
    fn phase_is_that_of_twist_over_plunge() {
        let cfg = Config::default();
        let modes = crate::structure::beam::Beam::of_config(&cfg, crate::geometry::CHORD).modes(2).unwrap();
        let tip = modes.beam.root + modes.beam.length;
        // Mode 1 plunging and mode 2 a quarter period later: the phase is that of
        // θ/w, which the two mode shapes at the tip fix.
        let q = [c64::new(1.0, 0.0), c64::new(0.0, 1.0)];
        let s = section_mode(&modes, &q, tip);
        let w = c64::new(s.plunge[0], s.plunge[1]);
        let t = c64::new(s.twist[0], s.twist[1]);
        assert!((s.phase_deg - (t / w).arg().to_degrees()).abs() < 1e-12);
        assert!(s.phase_deg > -180.0 && s.phase_deg <= 180.0);
    }
}
