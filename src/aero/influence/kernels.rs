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
//! panel diameters the multipole forms to the quadrupole are used ([`far_field`]), and
//! nearer, an elongated panel's halves or thirds in the same forms beyond
//! [`PIECE_FACTOR`] of their own diameters ([`pieces_far_field`]).

use std::f64::consts::PI;

use crate::geometry::{Panel, Vec3};

/// Distance, in panel diameters (largest corner-to-corner distance), beyond which the
/// far-field forms (to the quadrupole) replace the exact ones. Their relative error falls
/// as (diameter/distance)³ (as its fourth power for a centrally symmetric panel); at 6
/// diameters it is below 2e-4 in every direction (tests/kernels.rs). The point forms
/// alone, which this replaced, needed 12 diameters for 1e-3 (their error falls as the
/// square): with the quadrupole from 6 diameters U_F is nearer the all-exact
/// coefficients' than it was (docs/method.md §3.2) and a third fewer pairs are exact.
pub const FAR_FIELD_FACTOR: f64 = 6.0;

/// Distance, in a piece's own diameters, beyond which the far-field forms of a panel's
/// halves or thirds ([`pieces_far_field`]) replace the exact ones. Their error bound is a
/// whole panel's at the same ratio (below 2e-4 of the coefficient at 6, (6/10)³ of that
/// here); with 10 rather than 6 the flutter speeds stay as near the all-exact
/// coefficients' as with the whole panels' far field alone (docs/method.md §3.2: 6.1e-7
/// against 5.3e-7 for the default wing, where 6 piece diameters gave 2.2e-6).
pub const PIECE_FACTOR: f64 = 10.0;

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
/// [`FAR_FIELD_FACTOR`] diameters: of the whole panel, or else of its halves or thirds
/// ([`pieces_far_field`]) when `p` lies that far from each piece.
#[inline]
pub fn panel_influence(panel: &Panel, p: &Vec3) -> Influence {
    let r = p - panel.centroid;
    let limit = FAR_FIELD_FACTOR * panel.diameter;
    if r.norm_squared() > limit * limit {
        far_field(panel, p)
    } else if let Some(inf) = pieces_far_field(panel, p) {
        inf
    } else {
        near_field(panel, p)
    }
}

/// The far field of the panel as the sum of its pieces' ([`Panel::pieces`]): the halves
/// when `p` lies beyond [`PIECE_FACTOR`] diameters of each half, else the thirds when it
/// lies that far from each third; `None` when neither. The pieces partition the panel,
/// so the sum is the panel's coefficient with each piece's far-field error (the same
/// bound relative to the piece as a whole panel's; every piece's source is positive and
/// every piece's doublet has the sign of z, so the bound holds for the sum). An
/// elongated panel (a spanwise strip several chordwise panels wide) is nearer to most
/// points than its diameter admits for its own far field: the default wing's body pairs
/// within 6 diameters are 43 % of them and the pieces take 39 % of those (the wake's,
/// 14 % and 47 %).
#[inline]
pub fn pieces_far_field(panel: &Panel, p: &Vec3) -> Option<Influence> {
    let far = |q: &crate::geometry::Piece| {
        let limit = PIECE_FACTOR * q.diameter;
        (p - q.centroid).norm_squared() > limit * limit
    };
    // A cut whose pieces are not small enough to reach nearer than the whole panel's far
    // field (a panel less elongated than about 2.4 : 1 for halves, 1.6 : 1 for thirds,
    // with these factors) is not tried: its points go to the exact forms at once.
    let reach = FAR_FIELD_FACTOR * panel.diameter;
    let pieces = [&panel.pieces[..2], &panel.pieces[2..]]
        .into_iter()
        .filter(|pieces| pieces.iter().all(|q| PIECE_FACTOR * q.diameter < reach))
        .find(|pieces| pieces.iter().all(far))?;
    let mut sum = Influence::default();
    for q in pieces {
        sum += multipole(panel, &q.centroid, q.area, &q.moments, p);
    }
    Some(sum)
}

/// The far field of the panel about its centroid to the quadrupole: with P − c = (x, y, z)
/// in the panel's frame, S = ∫x² x² + 2∫xy xy + ∫y² y² and T = ∫x² + ∫y² (the second
/// moments), 1/|P − Q| = 1/r + r·q/r³ + (3(r·q)² − r²q²)/(2r⁵) + O(q³/r⁴) integrated
/// (∫q = 0 about the centroid) gives the source (A/r + (3S − r²T)/(2r⁵))/4π, and the
/// doublet, −∂/∂z of it, z (A/r³ + T/r⁵ + 5(3S − r²T)/(2r⁷))/4π.
#[inline]
pub fn far_field(panel: &Panel, p: &Vec3) -> Influence {
    multipole(panel, &panel.centroid, panel.area, &panel.moments, p)
}

/// [`far_field`]'s forms for an area `area` of the panel's plane with centroid `c` and
/// second moments `moments` about it (in the panel's frame): the whole panel or a piece.
#[inline]
fn multipole(panel: &Panel, c: &Vec3, area: f64, moments: &[f64; 3], p: &Vec3) -> Influence {
    let r = p - c;
    let (x, y, z) = (r.dot(&panel.l), r.dot(&panel.m), r.dot(&panel.normal));
    let r2 = x * x + y * y + z * z;
    let inv = 1.0 / r2.sqrt();
    let inv2 = inv * inv;
    let inv3 = inv * inv2;
    let inv5 = inv3 * inv2;
    let [ixx, ixy, iyy] = *moments;
    let t = ixx + iyy;
    let q = 3.0 * (ixx * x * x + 2.0 * ixy * x * y + iyy * y * y) - r2 * t;
    Influence {
        source: INV_4PI * (area * inv + 0.5 * q * inv5),
        doublet: INV_4PI * z * (area * inv3 + t * inv5 + 2.5 * q * inv5 * inv2),
    }
}

/// The two halves of the triangle solid angle of (a, b, c) at P, given the vectors from
/// the corners to the point (R = P − Q): van Oosterom & Strackee (1983),
/// tan(Ω/2) = triple / denom. Returned as (triple, denom), so that the panel's two
/// triangles need one atan2 between them ([`quad_solid_angle`]).
#[inline]
fn triangle_half_angle(r1: &[f64; 3], r2: &[f64; 3], r3: &[f64; 3], n1: f64, n2: f64, n3: f64) -> (f64, f64) {
    let triple = r1[0] * (r2[1] * r3[2] - r2[2] * r3[1]) - r1[1] * (r2[0] * r3[2] - r2[2] * r3[0])
        + r1[2] * (r2[0] * r3[1] - r2[1] * r3[0]);
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let denom = n1 * n2 * n3 + dot(r1, r2) * n3 + dot(r1, r3) * n2 + dot(r2, r3) * n1;
    (triple, denom)
}

/// Solid angle of the quadrilateral (1,2,3,4) as the triangles (1,2,3) and (1,3,4):
/// Ω = 2 (arg w₁ + arg w₂), w = denom + i·triple, computed as 2 arg(w₁ w₂) with one
/// atan2 instead of two (atan2 was a third of the kernel's time). Each arg lies in
/// (−π, π) (a triangle subtends less than 2π), so the sum lies in (−2π, 2π) and arg(w₁ w₂)
/// is it up to one turn: when both args have the same sign (the triple products' signs)
/// and the product's has the other, a turn is added back. The product has no
/// cancellation that the two atan2 would not have: its angle's absolute error is a few
/// ulps, and where Ω is small (far points) its imaginary part is a sum of like-signed terms.
#[inline]
fn quad_solid_angle(rv: &[[f64; 3]; 4], rn: &[f64; 4]) -> f64 {
    let (t1, d1) = triangle_half_angle(&rv[0], &rv[1], &rv[2], rn[0], rn[1], rn[2]);
    let (t2, d2) = triangle_half_angle(&rv[0], &rv[2], &rv[3], rn[0], rn[2], rn[3]);
    let re = d1 * d2 - t1 * t2;
    let im = d1 * t2 + t1 * d2;
    let mut half = im.atan2(re);
    if t1 >= 0.0 && t2 >= 0.0 && half < 0.0 {
        half += 2.0 * PI;
    } else if t1 <= 0.0 && t2 <= 0.0 && half > 0.0 {
        half -= 2.0 * PI;
    }
    2.0 * half
}

/// The panel-local coordinates of P, the vectors from the (projected) corners to P and
/// their lengths.
#[inline]
fn corner_vectors(panel: &Panel, p: &Vec3) -> (f64, f64, f64, [[f64; 3]; 4], [f64; 4]) {
    let rel = p - panel.centroid;
    let (x, y, z) = (rel.dot(&panel.l), rel.dot(&panel.m), rel.dot(&panel.normal));
    let c = &panel.local;
    let mut rv = [[0.0; 3]; 4];
    let mut rn = [0.0; 4];
    for k in 0..4 {
        rv[k] = [x - c[k][0], y - c[k][1], z];
        rn[k] = (rv[k][0] * rv[k][0] + rv[k][1] * rv[k][1] + z * z).sqrt();
    }
    (x, y, z, rv, rn)
}

/// The solid angle Ω of the flat panel at P (0 in its plane: the principal value).
#[inline]
fn solid_angle(panel: &Panel, z: f64, rv: &[[f64; 3]; 4], rn: &[f64; 4]) -> f64 {
    if z.abs() <= 1e-12 * panel.diameter {
        0.0 // in the panel plane: the principal value
    } else {
        quad_solid_angle(rv, rn)
    }
}

/// The doublet coefficient alone, exact near the panel and in far-field form beyond
/// [`FAR_FIELD_FACTOR`] diameters: what the wake's doublet sheets need (their source
/// coefficient, the edge logarithms, would be thrown away). Equal to
/// `panel_influence(panel, p).doublet`.
#[inline]
pub fn panel_doublet(panel: &Panel, p: &Vec3) -> f64 {
    let r = p - panel.centroid;
    let limit = FAR_FIELD_FACTOR * panel.diameter;
    if r.norm_squared() > limit * limit {
        far_field(panel, p).doublet
    } else if let Some(inf) = pieces_far_field(panel, p) {
        inf.doublet
    } else {
        let (_, _, z, rv, rn) = corner_vectors(panel, p);
        solid_angle(panel, z, &rv, &rn) * INV_4PI
    }
}

/// Exact coefficients of the flat panel (its corners projected on its mean plane).
pub fn near_field(panel: &Panel, p: &Vec3) -> Influence {
    let (x, y, z, rv, rn) = corner_vectors(panel, p);
    let c = &panel.local;
    let tiny = 1e-12 * panel.diameter;
    let omega = solid_angle(panel, z, &rv, &rn);
    let mut edges = 0.0;
    for k in 0..4 {
        let k1 = (k + 1) % 4;
        let [ux, uy, d] = panel.edges[k];
        if d == 0.0 {
            continue; // the repeated corner of a triangle
        }
        // Signed distance from the edge line, positive on the panel's side (left of a
        // counter-clockwise edge).
        let h = ux * (y - c[k][1]) - uy * (x - c[k][0]);
        let sum = rn[k] + rn[k1];
        let gap = sum - d;
        if h.abs() > tiny && gap > 0.0 {
            edges += h * ((sum + d) / gap).ln();
        }
    }
    Influence { source: (edges - z * omega) * INV_4PI, doublet: omega * INV_4PI }
}
