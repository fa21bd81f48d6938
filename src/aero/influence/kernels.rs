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
//!
//! Every form is written once, on [`LANES`] points at a time (`super::lanes`): the
//! assembly's [`panel_influences`] and [`panel_doublets`] fill the lanes with different
//! points, and the one-point functions ([`panel_influence`], [`near_field`], …) put their
//! point in every lane and read the first, so both give the same doubles.

use std::f64::consts::PI;
use std::ops::Range;

use super::lanes::{self, select, F, LANES};
use crate::geometry::{Panel, Piece, Vec3};

/// Distance, in panel diameters (largest corner-to-corner distance), beyond which the
/// far-field forms (to the quadrupole) replace the exact ones. Their relative error falls
/// as (diameter/distance)³ (as its fourth power for a centrally symmetric panel); at 6
/// diameters it is below 2e-4 in every direction (src/aero/influence/tests.rs). The point forms
/// alone need 12 diameters for 1e-3 (their error falls as the square): with the
/// quadrupole from 6 diameters U_F is nearer the all-exact coefficients' than with them
/// (docs/method.md §3.2) and a third fewer pairs are exact.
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
    far_forms(panel, p).unwrap_or_else(|| near_field(panel, p))
}

/// The far-field forms at `p` when they apply: [`far_field`] beyond [`FAR_FIELD_FACTOR`]
/// diameters, else [`pieces_far_field`]; `None` where only the exact forms will do.
#[inline]
fn far_forms(panel: &Panel, p: &Vec3) -> Option<Influence> {
    let r = p - panel.centroid;
    let limit = FAR_FIELD_FACTOR * panel.diameter;
    if r.norm_squared() > limit * limit {
        Some(far_field(panel, p))
    } else {
        pieces_far_field(panel, p)
    }
}

/// The points at which [`panel_influences`] and [`panel_doublets`] evaluate, each with
/// a slot (what the sink is told), held as coordinate arrays padded to whole lanes so
/// that the far-field test and forms run [`LANES`] points at a time.
#[derive(Debug, Clone)]
pub struct Targets {
    slots: Vec<usize>,
    xyz: [Vec<f64>; 3],
}

impl Targets {
    /// The points `(slot, point)`, in this order.
    pub fn new(points: impl IntoIterator<Item = (usize, Vec3)>) -> Self {
        let (mut slots, mut xyz) = (Vec::new(), [Vec::new(), Vec::new(), Vec::new()]);
        for (slot, p) in points {
            slots.push(slot);
            for c in 0..3 {
                xyz[c].push(p[c]);
            }
        }
        // Padding repeats the first point: valid arguments whose results are dropped.
        let padded = slots.len().next_multiple_of(LANES);
        for v in &mut xyz {
            let first = v.first().copied().unwrap_or(0.0);
            v.resize(padded, first);
        }
        Targets { slots, xyz }
    }

    /// How many points.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// Point `i`.
    fn point(&self, i: usize) -> Vec3 {
        Vec3::new(self.xyz[0][i], self.xyz[1][i], self.xyz[2][i])
    }

    /// Points `first..first + LANES` as lanes.
    #[inline(always)]
    fn lanes(&self, first: usize) -> [F; 3] {
        self.xyz.each_ref().map(|v| F(v[first..first + LANES].try_into().expect("padded to whole lanes")))
    }
}

/// [`panel_influence`] at every target: `sink(slot, coefficients)` for each, not in
/// order. The far-field test and forms run [`LANES`] targets at a time; the targets that
/// need the pieces' far fields or the exact forms wait in queues of [`LANES`], so that
/// those forms run in lanes too ([`lanes`]: the compiler's SIMD arithmetic). Every value
/// is the one [`panel_influence`] gives at that point, to the last bit but for the sign
/// of a zero (the lanes' dot products add their first term to nothing, nalgebra's to
/// zero).
pub fn panel_influences(panel: &Panel, targets: &Targets, sink: impl FnMut(usize, Influence)) {
    crate::simd::widest(
        #[inline(always)]
        || batched::<true>(panel, targets, sink),
    );
}

/// [`panel_doublet`] at every target, as [`panel_influences`] does it: `sink(slot,
/// doublet)`, not in order.
pub fn panel_doublets(panel: &Panel, targets: &Targets, mut sink: impl FnMut(usize, f64)) {
    crate::simd::widest(
        #[inline(always)]
        || batched::<false>(panel, targets, |slot, inf| sink(slot, inf.doublet)),
    );
}

/// [`LANES`] doubles.
type Lanes = [f64; LANES];

/// Points waiting for one form, up to [`LANES`]: their slots and, for each of up to
/// `P` areas (the whole panel, or a cut's pieces), the point's coordinates in the panel's
/// frame about that area's centroid.
struct Queue<const P: usize> {
    slots: [usize; LANES],
    at: [[Lanes; 3]; P],
    len: usize,
}

impl<const P: usize> Queue<P> {
    fn new() -> Self {
        Queue { slots: [0; LANES], at: [[[0.0; LANES]; 3]; P], len: 0 }
    }

    /// Adds a point; true when the queue is full.
    #[inline(always)]
    fn push(&mut self, slot: usize, at: [[f64; 3]; P]) -> bool {
        let l = self.len;
        self.slots[l] = slot;
        for (j, a) in at.iter().enumerate() {
            for c in 0..3 {
                self.at[j][c][l] = a[c];
            }
        }
        self.len += 1;
        self.len == LANES
    }

    /// The coordinates of area `j` as lanes, the unused ones repeating the first point
    /// (valid arguments whose results are discarded).
    #[inline(always)]
    fn lanes(&self, j: usize) -> [F; 3] {
        let mut at = self.at[j];
        for c in &mut at {
            for l in self.len..LANES {
                c[l] = c[0];
            }
        }
        at.map(F)
    }

    /// The far field of `pieces` (a cut of `P` pieces) at the queued points.
    #[inline(always)]
    fn far_field_of(&self, pieces: &[Piece]) -> (F, F) {
        pieces_multipole(
            pieces,
            #[inline(always)]
            |j| self.lanes(j),
        )
    }

    /// Passes the lanes' results to `sink` and empties the queue.
    #[inline(always)]
    fn drain(&mut self, (source, doublet): (F, F), sink: &mut impl FnMut(usize, Influence)) {
        for l in 0..self.len {
            sink(self.slots[l], Influence { source: source.0[l], doublet: doublet.0[l] });
        }
        self.len = 0;
    }
}

/// The cut of [`Panel::pieces`] (its range there) whose pieces all lie beyond
/// [`PIECE_FACTOR`] of their diameters from `p`, trying the halves first; `None` when
/// neither. A cut whose pieces are not small enough to reach nearer than the whole
/// panel's far field (a panel less elongated than about 2.4 : 1 for halves, 1.6 : 1 for
/// thirds, with these factors) is not tried: `cuts` says which are ([`useful_cuts`]).
#[inline(always)]
fn far_cut(panel: &Panel, p: &Vec3, cuts: [bool; 2]) -> Option<Range<usize>> {
    // Plain loops, not iterator adaptors: these are inlined into the assembly's loop and
    // so compiled with its instruction set (crate::simd), which an adaptor's closures
    // were not.
    for (range, useful) in CUTS.into_iter().zip(cuts) {
        if !useful {
            continue;
        }
        let mut all_far = true;
        for q in &panel.pieces[range.clone()] {
            let limit = PIECE_FACTOR * q.diameter;
            all_far &= (p - q.centroid).norm_squared() > limit * limit;
        }
        if all_far {
            return Some(range);
        }
    }
    None
}

/// Which of the panel's two cuts (halves, thirds) can reach nearer than its own far
/// field: each piece's [`PIECE_FACTOR`] diameters below the panel's [`FAR_FIELD_FACTOR`].
#[inline(always)]
fn useful_cuts(panel: &Panel) -> [bool; 2] {
    let reach = FAR_FIELD_FACTOR * panel.diameter;
    CUTS.map(|range| panel.pieces[range].iter().all(|q| PIECE_FACTOR * q.diameter < reach))
}

/// The two cuts of [`Panel::pieces`], halves then thirds, as ranges of it.
const CUTS: [Range<usize>; 2] = [0..2, 2..5];

/// The sum of the far fields of `pieces` (a cut of the panel), piece by piece in order,
/// with `at(j)` the lanes' coordinates about piece j's centroid in the panel's frame:
/// the assembly's queues and [`pieces_far_field`]'s one point alike.
#[inline(always)]
fn pieces_multipole(pieces: &[Piece], at: impl Fn(usize) -> [F; 3]) -> (F, F) {
    let (mut source, mut doublet) = multipole(at(0), pieces[0].area, &pieces[0].moments);
    for (j, piece) in pieces.iter().enumerate().skip(1) {
        let (s, d) = multipole(at(j), piece.area, &piece.moments);
        (source, doublet) = (source + s, doublet + d);
    }
    (source, doublet)
}

#[inline(always)]
fn batched<const SOURCE: bool>(panel: &Panel, targets: &Targets, mut sink: impl FnMut(usize, Influence)) {
    let cuts = useful_cuts(panel);
    let limit = FAR_FIELD_FACTOR * panel.diameter;
    let (mut exact, mut halves, mut thirds) = (Queue::<1>::new(), Queue::<2>::new(), Queue::<3>::new());
    let [halves_of, thirds_of] = CUTS.map(|range| &panel.pieces[range]);
    let c = panel.centroid;
    let frame = [panel.l, panel.m, panel.normal];
    for first in (0..targets.len()).step_by(LANES) {
        let [px, py, pz] = targets.lanes(first);
        let (rx, ry, rz) = (px - c.x, py - c.y, pz - c.z);
        // The far-field test and forms for all lanes (the panel's local coordinates as
        // `local_about` forms them); the lanes that are not far are then sorted.
        let far = (rx * rx + ry * ry + rz * rz).gt(F::splat(limit * limit));
        let at = frame.map(|e| rx * e.x + ry * e.y + rz * e.z);
        let (source, doublet) = multipole(at, panel.area, &panel.moments);
        for l in 0..LANES.min(targets.len() - first) {
            let slot = targets.slots[first + l];
            if far.lane(l) {
                sink(slot, Influence { source: source.0[l], doublet: doublet.0[l] });
                continue;
            }
            let p = targets.point(first + l);
            match far_cut(panel, &p, cuts) {
                Some(range) if range == CUTS[0] => {
                    if halves.push(slot, locals_about(panel, halves_of, &p)) {
                        halves.drain(halves.far_field_of(halves_of), &mut sink);
                    }
                }
                Some(_) => {
                    if thirds.push(slot, locals_about(panel, thirds_of, &p)) {
                        thirds.drain(thirds.far_field_of(thirds_of), &mut sink);
                    }
                }
                None => {
                    if exact.push(slot, [[at[0].0[l], at[1].0[l], at[2].0[l]]]) {
                        exact.drain(exact_lanes::<SOURCE>(panel, exact.lanes(0)), &mut sink);
                    }
                }
            }
        }
    }
    if halves.len > 0 {
        halves.drain(halves.far_field_of(halves_of), &mut sink);
    }
    if thirds.len > 0 {
        thirds.drain(thirds.far_field_of(thirds_of), &mut sink);
    }
    if exact.len > 0 {
        exact.drain(exact_lanes::<SOURCE>(panel, exact.lanes(0)), &mut sink);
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
    let pieces = &panel.pieces[far_cut(panel, p, useful_cuts(panel))?];
    let (s, d) = pieces_multipole(pieces, |j| local_about(panel, &pieces[j].centroid, p).map(F::splat));
    Some(Influence { source: s.0[0], doublet: d.0[0] })
}

/// The far field of the panel about its centroid to the quadrupole: with P − c = (x, y, z)
/// in the panel's frame, S = ∫x² x² + 2∫xy xy + ∫y² y² and T = ∫x² + ∫y² (the second
/// moments), 1/|P − Q| = 1/r + r·q/r³ + (3(r·q)² − r²q²)/(2r⁵) + O(q³/r⁴) integrated
/// (∫q = 0 about the centroid) gives the source (A/r + (3S − r²T)/(2r⁵))/4π, and the
/// doublet, −∂/∂z of it, z (A/r³ + T/r⁵ + 5(3S − r²T)/(2r⁷))/4π.
#[inline]
pub fn far_field(panel: &Panel, p: &Vec3) -> Influence {
    let (s, d) = multipole(local_about(panel, &panel.centroid, p).map(F::splat), panel.area, &panel.moments);
    Influence { source: s.0[0], doublet: d.0[0] }
}

/// [`far_field`]'s forms at [`LANES`] points (x, y, z) given in the panel's frame about
/// the centroid of an area `area` of its plane with second moments `moments` about that
/// centroid: the whole panel or a piece. Returns (source, doublet).
#[inline(always)]
fn multipole([x, y, z]: [F; 3], area: f64, moments: &[f64; 3]) -> (F, F) {
    let r2 = x * x + y * y + z * z;
    let inv = 1.0 / r2.sqrt();
    let inv2 = inv * inv;
    let inv3 = inv * inv2;
    let inv5 = inv3 * inv2;
    let [ixx, ixy, iyy] = *moments;
    let t = ixx + iyy;
    let q = 3.0 * (ixx * x * x + 2.0 * ixy * x * y + iyy * y * y) - r2 * t;
    (INV_4PI * (area * inv + 0.5 * q * inv5), INV_4PI * z * (area * inv3 + t * inv5 + 2.5 * q * inv5 * inv2))
}

/// [`local_about`] each of the `P` pieces' centroids. A plain loop, not `array::from_fn`:
/// the thirds' closure is not inlined into the assembly's loop, and each point would call
/// into the baseline instruction set (`crate::simd`).
#[inline(always)]
fn locals_about<const P: usize>(panel: &Panel, pieces: &[Piece], p: &Vec3) -> [[f64; 3]; P] {
    let mut at = [[0.0; 3]; P];
    for (a, piece) in at.iter_mut().zip(pieces) {
        *a = local_about(panel, &piece.centroid, p);
    }
    at
}

/// The coordinates of `p` in the panel's frame (l, m, n) about `c` (its centroid or a
/// piece's).
#[inline(always)]
fn local_about(panel: &Panel, c: &Vec3, p: &Vec3) -> [f64; 3] {
    let rel = p - c;
    [rel.dot(&panel.l), rel.dot(&panel.m), rel.dot(&panel.normal)]
}

/// The two halves of the triangle solid angle of (a, b, c) at P, given the vectors from
/// the corners to the point (R = P − Q): van Oosterom & Strackee (1983),
/// tan(Ω/2) = triple / denom. Returned as (triple, denom), so that the panel's two
/// triangles need one atan2 between them ([`quad_solid_angle`]).
#[inline(always)]
fn triangle_half_angle(r1: &[F; 3], r2: &[F; 3], r3: &[F; 3], n1: F, n2: F, n3: F) -> (F, F) {
    let triple = r1[0] * (r2[1] * r3[2] - r2[2] * r3[1]) - r1[1] * (r2[0] * r3[2] - r2[2] * r3[0])
        + r1[2] * (r2[0] * r3[1] - r2[1] * r3[0]);
    let dot = |a: &[F; 3], b: &[F; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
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
/// ulps, and where Ω is small (far points) its imaginary part is a sum of like-signed
/// terms. In the panel plane (where w₁ w₂ may be 0) the caller discards the value.
#[inline(always)]
fn quad_solid_angle(rv: &[[F; 3]; 4], rn: &[F; 4]) -> F {
    let (t1, d1) = triangle_half_angle(&rv[0], &rv[1], &rv[2], rn[0], rn[1], rn[2]);
    let (t2, d2) = triangle_half_angle(&rv[0], &rv[2], &rv[3], rn[0], rn[2], rn[3]);
    let re = d1 * d2 - t1 * t2;
    let im = d1 * t2 + t1 * d2;
    let half = lanes::atan2(im, re);
    let zero = F::splat(0.0);
    let up = t1.ge(zero) & t2.ge(zero) & half.lt(zero);
    let down = t1.le(zero) & t2.le(zero) & half.gt(zero);
    let half = select(up, half + 2.0 * PI, select(down, half - 2.0 * PI, half));
    2.0 * half
}

/// The doublet coefficient alone, exact near the panel and in far-field form beyond
/// [`FAR_FIELD_FACTOR`] diameters: what the wake's doublet sheets need (their source
/// coefficient, the edge logarithms, would be thrown away). Equal to
/// `panel_influence(panel, p).doublet`.
#[inline]
pub fn panel_doublet(panel: &Panel, p: &Vec3) -> f64 {
    match far_forms(panel, p) {
        Some(inf) => inf.doublet,
        None => near_field(panel, p).doublet,
    }
}

/// Exact coefficients of the flat panel (its corners projected on its mean plane): the
/// first lane of [`exact_lanes`] (one point in every lane).
pub fn near_field(panel: &Panel, p: &Vec3) -> Influence {
    let (source, doublet) = exact_lanes::<true>(panel, local_about(panel, &panel.centroid, p).map(F::splat));
    Influence { source: source.0[0], doublet: doublet.0[0] }
}

/// The exact (source, doublet) coefficients at [`LANES`] panel-local points (x, y, z),
/// the source only when `SOURCE` (else 0). Branch-free lane arithmetic ([`lanes`]): a
/// test is a mask and a choice a select. Natively inlined into the assembly's loop, so
/// that it is compiled with the loop's instruction set (`crate::simd`); in wasm, with one
/// instruction set, a call of its own, which V8 optimises better than the inlined loop
/// (docs/performance.md).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
#[cfg_attr(target_arch = "wasm32", inline(never))]
fn exact_lanes<const SOURCE: bool>(panel: &Panel, [x, y, z]: [F; 3]) -> (F, F) {
    let c = &panel.local;
    let rv: [[F; 3]; 4] = std::array::from_fn(|k| [x - c[k][0], y - c[k][1], z]);
    let rn: [F; 4] = std::array::from_fn(|k| (rv[k][0] * rv[k][0] + rv[k][1] * rv[k][1] + z * z).sqrt());
    let tiny = F::splat(1e-12 * panel.diameter);
    // In the panel plane Ω is its principal value 0.
    let omega = select(z.abs().le(tiny), F::splat(0.0), quad_solid_angle(&rv, &rn));
    let doublet = omega * INV_4PI;
    if !SOURCE {
        return (F::splat(0.0), doublet);
    }
    let mut edges = F::splat(0.0);
    for k in 0..4 {
        let k1 = (k + 1) % 4;
        // [0, 0, 0] for a triangle's repeated corner: h = 0, so the term is skipped.
        let [ux, uy, d] = panel.edges[k];
        // Signed distance from the edge line, positive on the panel's side (left of a
        // counter-clockwise edge).
        let h = ux * (y - c[k][1]) - uy * (x - c[k][0]);
        let sum = rn[k] + rn[k1];
        let gap = sum - d;
        let on_edge_line = h.abs().le(tiny) | gap.le(F::splat(0.0));
        let ratio = select(on_edge_line, F::splat(1.0), (sum + d) / gap);
        edges = edges + select(on_edge_line, F::splat(0.0), h * lanes::ln(ratio));
    }
    ((edges - z * omega) * INV_4PI, doublet)
}
