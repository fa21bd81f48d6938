//! Rigid and modal motions of the wing and the downwash they induce (docs/method.md §3.5).
//!
//! A motion is given, per unit amplitude q, by the displacement e_r and the rotation e_θ
//! at each collocation point. The normal velocity the panels must see is
//! w = ∂φ/∂n = (ė_r − V∞)·n; linearised in the small motion (the normal turns by
//! e_θ × n₀) and with V∞ = U x̂:
//!
//!   w = −U x̂·n₀ − U x̂·(e_θ × n₀) + n₀·ė_r = U w₀ + U E q + F q̇    (Eq. 22)
//!
//! with w₀ = −x̂·n₀, E = −x̂·(e_θ × n₀) and F = n₀·e_r. Sign check (tested): a nose-up
//! pitch θ about y turns the upper-surface normal ẑ to (θ, 0, 1), so E = −θ there, the
//! same downwash as a freestream at α = θ; a plunge velocity ḣ ẑ gives w = ḣ n_z, the
//! same as a freestream at α = −ḣ/U.

use crate::geometry::{Mesh, Vec3};

/// Displacement and rotation fields of one motion, per unit amplitude, at the body
/// panels' collocation points.
#[derive(Debug, Clone)]
pub struct Motion {
    /// e_r at each collocation point.
    pub displacement: Vec<Vec3>,
    /// e_θ at each collocation point.
    pub rotation: Vec<Vec3>,
}

/// Rigid plunge: unit displacement +z (up).
pub fn plunge(mesh: &Mesh) -> Motion {
    let n = mesh.body_panels();
    Motion { displacement: vec![Vec3::z(); n], rotation: vec![Vec3::zeros(); n] }
}

/// Rigid nose-up pitch of unit angle about the spanwise axis through x = `x_axis`, z = 0:
/// e_θ = ŷ, e_r = ŷ × (r − r_axis) = (Δz, 0, −Δx).
pub fn pitch(mesh: &Mesh, x_axis: f64) -> Motion {
    let displacement = mesh.panels.iter().map(|p| Vec3::new(p.centroid.z, 0.0, -(p.centroid.x - x_axis))).collect();
    Motion { displacement, rotation: vec![Vec3::y(); mesh.body_panels()] }
}

/// Steady downwash of the freestream per unit U: w₀ = −x̂·n₀.
pub fn freestream_downwash(mesh: &Mesh) -> Vec<f64> {
    mesh.panels.iter().map(|p| -p.normal.x).collect()
}

/// The columns E and F of Eq. 22 for one motion: E = −x̂·(e_θ × n₀), F = n₀·e_r.
pub fn downwash(mesh: &Mesh, motion: &Motion) -> (Vec<f64>, Vec<f64>) {
    let e = mesh.panels.iter().zip(&motion.rotation).map(|(p, r)| -r.cross(&p.normal).x).collect();
    let f = mesh.panels.iter().zip(&motion.displacement).map(|(p, d)| p.normal.dot(d)).collect();
    (e, f)
}
