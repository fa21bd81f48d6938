//! Potentials of a flat constant-strength source and doublet panel.
//!
//! Contract, for a panel S with unit normal n (into the fluid) and a point P:
//!
//! * source coefficient  b(P) = (1/4π) ∫_S 1/|P − Q| dS,
//! * doublet coefficient c(P) = (1/4π) ∫_S n·(P − Q)/|P − Q|³ dS = Ω(P)/4π,
//!
//! where Ω is the solid angle the panel subtends at P, positive on the side the normal
//! points to. A unit doublet sheet so defined makes the potential jump by +1 from the
//! back of the panel to its front; the potential of a source sheet σ is −σ b. These are
//! the α and β of Eq. 5 up to the factor 4π and the signs fixed in docs/method.md §3.2.
//!
//! Near field: closed forms of Hess & Smith and Newman (1986) in the panel's local frame
//! (x, y in the plane, z along n):
//!
//! * Ω from the two triangles (1,2,3) and (1,3,4) by van Oosterom & Strackee's formula
//!   tan(Ω/2) = R₁·(R₂×R₃) / (r₁r₂r₃ + (R₁·R₂)r₃ + (R₁·R₃)r₂ + (R₂·R₃)r₁), Rₖ = P − Qₖ,
//!   evaluated with atan2 so that there are no ±π branch jumps off the panel plane;
//! * ∫ 1/r dS = Σ_edges h_e ln((r_a + r_b + d_e)/(r_a + r_b − d_e)) − z Ω, with h_e the
//!   signed in-plane distance of P's projection from edge e (positive inside) and z
//!   signed: z Ω = |z| |Ω| is the right sign on both sides.
//!
//! In the panel plane (|z| below a round-off threshold) Ω is its principal value 0; the
//! self-influence limit (±½) is the assembler's business. Beyond [`FAR_FIELD_FACTOR`]
//! panel diameters the point-source and point-doublet forms are used.

use std::f64::consts::PI;

use crate::geometry::{Panel, Vec3};

/// Distance, in panel diameters (largest corner-to-corner distance), beyond which the
/// far-field forms replace the exact ones. The relative error of the point forms falls as
/// (diameter/distance)²; at 12 diameters it is below 1e-3 in every direction (tested).
pub const FAR_FIELD_FACTOR: f64 = 12.0;

const INV_4PI: f64 = 1.0 / (4.0 * PI);

/// Source and doublet coefficients of one panel at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Influence {
    /// (1/4π) ∫ 1/r dS.
    pub source: f64,
    /// (1/4π) ∫ n·(P − Q)/r³ dS = Ω/4π.
    pub doublet: f64,
}

impl std::ops::AddAssign for Influence {
    fn add_assign(&mut self, rhs: Self) {
        self.source += rhs.source;
        self.doublet += rhs.doublet;
    }
}

/// Coefficients at `p`, exact near the panel and in far-field form beyond
/// [`FAR_FIELD_FACTOR`] diameters.
#[inline]
pub fn panel_influence(panel: &Panel, p: &Vec3) -> Influence {
    let r = p - panel.centroid;
    let limit = FAR_FIELD_FACTOR * panel.diameter;
    if r.norm_squared() > limit * limit {
        far_field(panel, p)
    } else {
        near_field(panel, p)
    }
}

/// Point source and point doublet of the panel's area at its centroid.
#[inline]
pub fn far_field(panel: &Panel, p: &Vec3) -> Influence {
    let r = p - panel.centroid;
    let d2 = r.norm_squared();
    let d = d2.sqrt();
    let z = r.dot(&panel.normal);
    Influence { source: panel.area * INV_4PI / d, doublet: panel.area * INV_4PI * z / (d2 * d) }
}

/// Solid angle of triangle (a, b, c) at the origin, given the vectors from the corners
/// to the point (R = P − Q): van Oosterom & Strackee (1983).
#[inline]
fn triangle_solid_angle(r1: &[f64; 3], r2: &[f64; 3], r3: &[f64; 3], n1: f64, n2: f64, n3: f64) -> f64 {
    let triple = r1[0] * (r2[1] * r3[2] - r2[2] * r3[1]) - r1[1] * (r2[0] * r3[2] - r2[2] * r3[0])
        + r1[2] * (r2[0] * r3[1] - r2[1] * r3[0]);
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let denom = n1 * n2 * n3 + dot(r1, r2) * n3 + dot(r1, r3) * n2 + dot(r2, r3) * n1;
    2.0 * triple.atan2(denom)
}

/// Exact coefficients of the flat panel (its corners projected on its mean plane).
pub fn near_field(panel: &Panel, p: &Vec3) -> Influence {
    let rel = p - panel.centroid;
    let (x, y, z) = (rel.dot(&panel.l), rel.dot(&panel.m), rel.dot(&panel.normal));
    let c = &panel.local;
    // Vectors from the corners to P and their lengths.
    let mut rv = [[0.0; 3]; 4];
    let mut rn = [0.0; 4];
    for k in 0..4 {
        rv[k] = [x - c[k][0], y - c[k][1], z];
        rn[k] = (rv[k][0] * rv[k][0] + rv[k][1] * rv[k][1] + z * z).sqrt();
    }
    let tiny = 1e-12 * panel.diameter;
    let omega = if z.abs() <= tiny {
        0.0 // in the panel plane: the principal value
    } else {
        triangle_solid_angle(&rv[0], &rv[1], &rv[2], rn[0], rn[1], rn[2])
            + triangle_solid_angle(&rv[0], &rv[2], &rv[3], rn[0], rn[2], rn[3])
    };
    let mut edges = 0.0;
    for k in 0..4 {
        let k1 = (k + 1) % 4;
        let (dx, dy) = (c[k1][0] - c[k][0], c[k1][1] - c[k][1]);
        let d = (dx * dx + dy * dy).sqrt();
        if d <= tiny {
            continue; // the repeated corner of a triangle
        }
        // Signed distance from the edge line, positive on the panel's side (left of a
        // counter-clockwise edge).
        let h = (dx * (y - c[k][1]) - dy * (x - c[k][0])) / d;
        let sum = rn[k] + rn[k1];
        let gap = sum - d;
        if h.abs() > tiny && gap > 0.0 {
            edges += h * ((sum + d) / gap).ln();
        }
    }
    Influence { source: (edges - z * omega) * INV_4PI, doublet: omega * INV_4PI }
}
