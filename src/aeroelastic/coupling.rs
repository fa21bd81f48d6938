//! Coupling of the structural modes and the panels (docs/method.md §3.1, §3.5–§3.6,
//! Eqs. 20–27).
//!
//! Interpolation G (Eq. 21, docs/method.md §2.2): a collocation point r on the wing
//! moves rigidly with the beam section through it. The beam's axis runs from the root
//! point r₀ = (x_ea, y_root, 0) along ê_s = (sin Λ_ea, cos Λ_ea, 0); ê_n = (cos Λ_ea,
//! −sin Λ_ea, 0) is normal to it in the wing plane (aft). The point's station is its
//! projection s = (r − r₀)·ê_s, clamped to the beam [0, L] (the clamped root holds what
//! lies inboard of it; outboard of the tip a point moves with the tip section); the
//! section's motion comes from the element shape functions at s: bending slope w′ about
//! ê_n and twist θ about ê_s, so the rotation is e_θ = w′ ê_n + θ ê_s, and
//! e_r = w ẑ + e_θ × (r − r_b), r_b = r₀ + s_c ê_s the section's point on the axis. For
//! Λ_ea = 0 this is e_θ = (w′, θ, 0), e_r = (θΔz, −w′Δz, w − θΔx), Δx = x − x_ea,
//! Δz = z, exactly (in floating point) as for the straight wing. With a spanwise table's
//! `ea_shift` the section's axis (w and θ are its) lies d(s) aft of the straight one,
//! r_b = r₀ + s_c ê_s + d(s_c) ê_n: the point's arm is n − d (the beam itself stays
//! straight along ê_s; docs/method.md §3.1). A point on a free
//! flap turns by the mode's β about the hinge line as well (docs/method.md §2.3). Body
//! panels (fuselage) do not move.
//!
//! Per mode this gives the downwash columns of Eq. 22, E = −x̂·(e_θ × n₀) and
//! F = n₀·e_r ([`crate::aero::motion::downwash`]), and the load integration of Eq. 27,
//! S_ij = −s_j n₀_j·Δ_ij: the generalised force of mode i is Ξ_i = q∞ Σ_j S_ij C_p,j.

use faer::Mat;

use crate::aero::motion::{downwash, Motion};
use crate::geometry::{Component, Mesh, Vec3};
use crate::structure::beam::StructuralModes;

/// The modal coupling matrices of one mesh and one set of structural modes.
#[derive(Debug, Clone)]
pub struct Coupling {
    /// Motion of every collocation point in each mode.
    pub motions: Vec<Motion>,
    /// E (n_B × n_q).
    pub e: Mat<f64>,
    /// F (n_B × n_q).
    pub f: Mat<f64>,
    /// S (n_q × n_B).
    pub s: Mat<f64>,
    /// w₀ = −x̂·n₀ (n_B).
    pub w0: Vec<f64>,
}

/// The beam station s of a point r (its projection on the straight axis from the root
/// point (x_ea, y_root, 0)), and its arm from the section's axis: the components along
/// ê_n (n − d(s), d the local axis's shift, [`crate::structure::beam::Beam::axis_shift`])
/// and ê_s (nonzero only beyond the beam's ends, where s is clamped to [0, L]).
pub fn beam_station(modes: &StructuralModes, x_ea: f64, r: &Vec3) -> (f64, f64, f64) {
    let b = &modes.beam;
    let (es, en) = b.axes();
    let (dx, dy) = (r.x - x_ea, r.y - b.root);
    let s = dx * es[0] + dy * es[1];
    let n = dx * en[0] + dy * en[1];
    let clamped = s.clamp(0.0, b.length);
    (clamped, n - b.axis_shift(clamped), s - clamped)
}

/// Displacement e_r and rotation e_θ of a point r of the wing in one structural mode:
/// it moves rigidly with the beam section through it (Eq. 21, the module's doc),
/// e_θ = w′ ê_n + θ ê_s, e_r = w ẑ + e_θ × (r − r_b); the elastic axis at x = `x_ea` at
/// the beam's root, z = 0 (mesh units), r_b on the section's own axis (d(s) aft of the
/// straight one with a table's `ea_shift`). Unswept: e_θ = (w′, θ, 0),
/// e_r = (0, 0, w) + e_θ × (r − r_ea).
pub fn point_motion(modes: &StructuralModes, mode: usize, r: &Vec3, x_ea: f64) -> (Vec3, Vec3) {
    let (es, en) = modes.beam.axes();
    let (es, en) = (Vec3::new(es[0], es[1], es[2]), Vec3::new(en[0], en[1], en[2]));
    let (station, n, beyond) = beam_station(modes, x_ea, r);
    let s = modes.at(mode, station);
    let e_theta = en * s.slope + es * s.theta;
    let arm = en * n + es * beyond + Vec3::new(0.0, 0.0, r.z);
    let (displacement, rotation) = (Vec3::new(0.0, 0.0, s.w) + e_theta.cross(&arm), e_theta);
    match &modes.beam.flap {
        // On the flap the rotation β about the hinge line ĥ adds to the section's:
        // e_θ += β ĥ, e_r += β ĥ × (r − r_h) (docs/method.md §2.3).
        Some(flap) if flap.contains(r.x, r.y) => {
            let beta = modes.flap_rotation(mode);
            let (axis, h0) = (flap.axis(), flap.hinge[0]);
            let axis = Vec3::new(axis[0], axis[1], axis[2]);
            let turn = axis * beta;
            (displacement + turn.cross(&(r - Vec3::new(h0[0], h0[1], h0[2]))), rotation + turn)
        }
        _ => (displacement, rotation),
    }
}

/// The motion of the mesh's collocation points in one structural mode (Eq. 21); `x_ea`
/// is the x of the elastic axis at the beam's root.
pub fn modal_motion(mesh: &Mesh, modes: &StructuralModes, mode: usize, x_ea: f64) -> Motion {
    let mut displacement = Vec::with_capacity(mesh.body_panels());
    let mut rotation = Vec::with_capacity(mesh.body_panels());
    for (p, c) in mesh.panels.iter().zip(&mesh.components) {
        if *c == Component::Body {
            displacement.push(Vec3::zeros());
            rotation.push(Vec3::zeros());
            continue;
        }
        let (d, r) = point_motion(modes, mode, &p.centroid, x_ea);
        displacement.push(d);
        rotation.push(r);
    }
    Motion { displacement, rotation }
}

impl Coupling {
    /// Builds G, E, F, S and w₀ for the elastic axis at x = `x_ea` (mesh units).
    pub fn new(mesh: &Mesh, modes: &StructuralModes, x_ea: f64) -> Self {
        Self::of_motions(mesh, (0..modes.count()).map(|i| modal_motion(mesh, modes, i, x_ea)).collect())
    }

    /// The same matrices for any motions of the collocation points (a rigid pitch, a
    /// flap's rotation alone: [`crate::aeroelastic::control`]).
    pub fn of_motions(mesh: &Mesh, motions: Vec<Motion>) -> Self {
        let nb = mesh.body_panels();
        let nq = motions.len();
        let mut e = Mat::zeros(nb, nq);
        let mut f = Mat::zeros(nb, nq);
        let mut s = Mat::zeros(nq, nb);
        for (i, m) in motions.iter().enumerate() {
            let (ei, fi) = downwash(mesh, m);
            for k in 0..nb {
                e[(k, i)] = ei[k];
                f[(k, i)] = fi[k];
                let p = &mesh.panels[k];
                s[(i, k)] = -p.area * p.normal.dot(&m.displacement[k]);
            }
        }
        let w0 = crate::aero::motion::freestream_downwash(mesh);
        Coupling { motions, e, f, s, w0 }
    }
}
