//! Dense influence matrices of a mesh (docs/method.md §3.2, §4).
//!
//! Row i is the Dirichlet condition at collocation point x_i, taken just inside the
//! body, where the perturbation potential is zero (Morino's formulation; Katz & Plotkin
//! ch. 13). Green's third identity (Eq. 4) then reads, per unit 4π,
//!
//!   Σ_k C_ik φ_k + Σ_w D_iw Δφ_w = Σ_k B_ik σ_k,      σ_k = (∂φ/∂n)_k,
//!
//! with C_ik and D_iw the doublet coefficients of [`super::kernels`] (self term −½: the
//! interior side of the panel's own doublet) and B_ik the source coefficients. For a half
//! model every coefficient is the panel's plus its mirror image's; the image of panel k
//! seen from x_i is panel k seen from the mirror point of x_i.
//!
//! A mesh symmetric about z = 0 (a symmetric section, a mid-wing body, the flat wake in
//! z = 0) has each body panel k paired with its reflection k̄ (the tip cap's panels and
//! any panel crossing the plane are their own). Reflecting the whole configuration leaves
//! every coefficient unchanged and flips the sign of a wake panel's (its normal, ±z, is
//! reflected), so
//!
//!   C_{īk̄} = C_ik,   B_{īk̄} = B_ik,   D_{īw} = −D_iw:
//!
//! half the body columns and half the wake rows are computed, the rest copied
//! ([`z_partners`] finds the pairs and refuses a mesh that is not exactly symmetric). The
//! copies equal the computed values to round-off (the reflected panel's frame is built
//! from its own corners).

use faer::{Mat, MatMut};

use super::kernels::{panel_doublets, panel_influences, Targets};
use crate::geometry::{mirror, Mesh, Vec3};

/// The influence matrices of Eq. 5.
#[derive(Debug, Clone)]
pub struct InfluenceMatrices {
    /// C (n_B × n_B): body doublets on body collocation points.
    pub doublet: Mat<f64>,
    /// B_σ (n_B × n_B): body sources on body collocation points.
    pub source: Mat<f64>,
    /// D (n_B × n_W): wake doublets on body collocation points.
    pub wake: Mat<f64>,
    /// D_tail (n_B × n_s): the steady wake's tail of each strip at unit circulation
    /// ([`crate::geometry::wake::tail_elements`]).
    pub tail: Mat<f64>,
    /// Panel–point kernel evaluations made (mirror images included).
    pub evaluations: u64,
    /// The z-reflection partner k̄ of every body panel when the matrices were assembled
    /// with it ([`z_partners`]): then C_{īk̄} = C_ik holds exactly, which the reflected
    /// factorisation of C relies on ([`crate::aero::reflected_lu`]).
    pub z_partners: Option<Vec<usize>>,
}

/// Fills an n_rows × n_cols matrix (and a second one beside it when `two`) column by
/// column, `f(column, its slice, the second's slice)`, on all cores natively and on one
/// in wasm (which has no threads here): the columns are handed out [`CHUNK`] at a time
/// (`crate::parallel::for_each`), so that a core slowed by other work fills fewer. The
/// matrices are zeroed before (written, so that each page is the process's own before a
/// thread adds into it: a page first read as the kernel's shared zero page is replaced at
/// the first write with a TLB flush on every core).
fn fill_columns<F>(n_rows: usize, n_cols: usize, two: bool, f: F) -> (Mat<f64>, Mat<f64>)
where
    F: Fn(usize, &mut [f64], &mut [f64]) + Sync,
{
    let mut a = Mat::zeros(n_rows, n_cols);
    let mut b = if two { Mat::zeros(n_rows, n_cols) } else { Mat::zeros(0, 0) };
    if n_rows == 0 || n_cols == 0 {
        return (a, b);
    }
    let fill = |first: usize, mut ca: MatMut<'_, f64>, mut cb: MatMut<'_, f64>| {
        for m in 0..ca.ncols() {
            let cbm: &mut [f64] = if two { column(cb.as_mut(), m) } else { &mut [] };
            f(first + m, column(ca.as_mut(), m), cbm);
        }
    };
    if crate::parallel::threads() < 2 {
        // Called directly where there is one thread (wasm): V8 optimises the fill less
        // well through `for_each`'s loop (docs/performance.md).
        fill(0, a.as_mut(), b.as_mut());
        return (a, b);
    }
    let mut chunks = Vec::with_capacity(n_cols.div_ceil(CHUNK));
    let (mut rest_a, mut rest_b) = (a.as_mut(), b.as_mut());
    let mut first = 0;
    while first < n_cols {
        let cols = CHUNK.min(n_cols - first);
        let (ca, ra) = rest_a.split_at_col_mut(cols);
        let (cb, rb) = rest_b.split_at_col_mut(if two { cols } else { 0 });
        (rest_a, rest_b) = (ra, rb);
        chunks.push((first, ca, cb));
        first += cols;
    }
    crate::parallel::for_each(chunks, |(first, ca, cb)| fill(first, ca, cb));
    (a, b)
}

/// Columns handed out at a time by [`fill_columns`]: 84 pieces of the default wing's 672
/// body columns (half of them copies, skipped) and 77 of its 610 wake elements', 50–150 µs
/// of work each, against a lock's fraction of a microsecond.
const CHUNK: usize = 8;

/// Column `j` of `m` as a slice (a faer matrix's columns are contiguous).
fn column<'a>(m: MatMut<'a, f64>, j: usize) -> &'a mut [f64] {
    m.col_mut(j).try_as_col_major_mut().expect("faer's columns are contiguous").as_slice_mut()
}

/// The reflection partner k̄ of every body panel in z = 0, if the mesh is symmetric: each
/// panel's corners reflected (z → −z) are, as a set, another panel's corners or its own,
/// to a few ulps of the coordinates ([`SAME_POINT`]: the body's rings come from sines and
/// cosines, whose values at reflected angles can differ in the last bit), and every wake
/// element lies in z = 0. `None` otherwise (a cambered or inclined section, a high or
/// low wing on the body).
pub fn z_partners(mesh: &Mesh) -> Option<Vec<usize>> {
    if mesh.wake_elements.iter().any(|e| e.panel.corners.iter().any(|c| c.z != 0.0)) {
        return None;
    }
    let nb = mesh.body_panels();
    let panels = &mesh.panels[..nb];
    let near = |a: f64, b: f64| (a - b).abs() <= SAME_POINT * a.abs().max(b.abs()).max(1.0);
    let reflects = |k: usize, j: usize| {
        panels[k]
            .corners
            .iter()
            .all(|c| panels[j].corners.iter().any(|d| near(c.x, d.x) && near(c.y, d.y) && near(-c.z, d.z)))
    };
    // Candidates by the centroid's x (reflection keeps it): a window of the sorted order.
    let mut order: Vec<usize> = (0..nb).collect();
    order.sort_by(|&a, &b| panels[a].centroid.x.total_cmp(&panels[b].centroid.x));
    let xs: Vec<f64> = order.iter().map(|&k| panels[k].centroid.x).collect();
    let mut partners = Vec::with_capacity(nb);
    for k in 0..nb {
        let x = panels[k].centroid.x;
        // The centroid's x is a weighted mean of the corners': it moves by a few ulps
        // of the panel's size at most.
        let slack = 1e3 * SAME_POINT * (x.abs() + panels[k].diameter).max(1.0);
        let lo = xs.partition_point(|&v| v < x - slack);
        let hi = xs.partition_point(|&v| v <= x + slack);
        let mut found = order[lo..hi].iter().copied().filter(|&j| reflects(k, j));
        match (found.next(), found.next()) {
            (Some(j), None) => partners.push(j),
            _ => return None, // no reflection, or two (coincident panels)
        }
    }
    // An involution by construction (reflection is); checked, as the copy relies on it.
    partners.iter().enumerate().all(|(k, &j)| partners[j] == k).then_some(partners)
}

/// Relative distance within which two coordinates are one point for [`z_partners`]:
/// 16 ulps, far below any panel's size.
const SAME_POINT: f64 = 16.0 * f64::EPSILON;

/// Assembles C, B_σ and D for a mesh.
pub fn assemble(mesh: &Mesh) -> InfluenceMatrices {
    assemble_with(mesh, z_partners(mesh).as_deref())
}

/// Assembles C, B_σ and D, computing only the panels' and points' representatives when
/// `partners` gives the z-reflection pairs (`None`: every coefficient; the reference the
/// symmetric assembly is tested against).
pub fn assemble_with(mesh: &Mesh, partners: Option<&[usize]>) -> InfluenceMatrices {
    let nb = mesh.body_panels();
    let nw = mesh.wake_panels();
    let points: Vec<Vec3> = mesh.panels.iter().map(|p| p.centroid).collect();
    let sym = mesh.symmetric;
    // Every row's collocation point and, for a half model, its mirror point (where the
    // panel's image is seen from): each coefficient is the sum over a row's targets.
    let targets_of = |rows: &mut dyn Iterator<Item = usize>| {
        Targets::new(rows.flat_map(|i| std::iter::once((i, points[i])).chain(sym.then(|| (i, mirror(&points[i]))))))
    };
    // A representative is the lower index of its pair (or a panel that is its own).
    let representative = |k: usize| partners.is_none_or(|p| k <= p[k]);

    let body_targets = targets_of(&mut (0..nb));
    let (mut c, mut b) = fill_columns(nb, nb, true, |k, col_c, col_b| {
        if !representative(k) {
            return; // copied from its partner's column below
        }
        // The column starts at zero, so a row's sum is its point's term plus its image's
        // in either order: the same double.
        panel_influences(&mesh.panels[k], &body_targets, |i, inf| {
            col_c[i] += inf.doublet;
            col_b[i] += inf.source;
        });
        // Interior limit of the panel's own doublet (its principal value is 0).
        col_c[k] -= 0.5;
    });
    let mut computed_columns = nb;
    if let Some(p) = partners {
        // C_{īk̄} = C_ik: column k̄ is column k with its rows permuted. A panel that is
        // its own (k̄ = k, the tip cap) has C_{īk} = C_ik within its column: the second
        // row of each pair is copied from the first, so that it holds to the bit there
        // too (computed, the two differ in the last bit).
        computed_columns = 0;
        for k in 0..nb {
            if p[k] == k {
                for i in (0..nb).filter(|&i| i < p[i]) {
                    c[(p[i], k)] = c[(i, k)];
                    b[(p[i], k)] = b[(i, k)];
                }
            }
            if representative(k) {
                computed_columns += 1;
                continue;
            }
            for i in 0..nb {
                c[(p[i], k)] = c[(i, p[k])];
                b[(p[i], k)] = b[(i, p[k])];
            }
        }
    }
    // Each wake element's doublet column, then D = Σ weight · column per wake unknown.
    // Doublets only: the wake has no sources, so its edge logarithms are not computed.
    let rows: Vec<usize> = (0..nb).filter(|&i| representative(i)).collect();
    let wake_targets = targets_of(&mut rows.iter().copied());
    let columns = |elements: &[crate::geometry::wake::WakeElement], width: usize| {
        let (de, _) = fill_columns(nb, elements.len(), false, |w, col_d, _| {
            panel_doublets(&elements[w].panel, &wake_targets, |i, d| col_d[i] += d);
            if let Some(p) = partners {
                for &i in &rows {
                    if p[i] != i {
                        col_d[p[i]] = -col_d[i]; // D_{īw} = −D_iw
                    }
                }
            }
        });
        let mut d = Mat::<f64>::zeros(nb, width);
        for (w, el) in elements.iter().enumerate() {
            let src = de.col_as_slice(w);
            for &(col, weight) in &el.weights {
                d.col_as_slice_mut(col).iter_mut().zip(src).for_each(|(a, b)| *a += weight * b);
            }
        }
        d
    };
    let ne = mesh.wake_elements.len() + mesh.wake_tail.len();
    let d = columns(&mesh.wake_elements, nw);
    let tail = columns(&mesh.wake_tail, mesh.trailing_edges.len());
    // The peak is 2 n_B² + n_B (n_W + n_e) (crate::resources): C, B_σ, the elements'
    // columns and D.
    let per_pair = if sym { 2 } else { 1 };
    InfluenceMatrices {
        doublet: c,
        source: b,
        wake: d,
        tail,
        evaluations: per_pair * (nb * computed_columns + rows.len() * ne) as u64,
        z_partners: partners.map(<[usize]>::to_vec),
    }
}
