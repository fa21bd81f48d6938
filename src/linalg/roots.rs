//! The eigenvalues of a small real matrix and chosen entries of their eigenvectors,
//! through the real Schur form (docs/method.md §3.3, §3.8): the sweep's state matrix
//! A(U) (the structural entries of each root's vector) and the outer path's Ritz problem
//! (the last entry of each Ritz vector, for its residual estimate).
//!
//! Contract: for a real n × n matrix A, [`upper_roots`] returns every eigenvalue λ with
//! Im λ ≥ 0 (one of each complex-conjugate pair, every real one) and, for each, the
//! entries `entries` of a right eigenvector v, A v = λ v (v of unit norm over all n
//! entries, its phase arbitrary). The sweep compares eigenvectors by the modal assurance
//! criterion only, which ignores scale and phase.
//!
//! Why not faer's `eigen`: the sweep decomposes a 28 × 28 matrix at every speed and
//! needs a few entries of each eigenvector, where faer's general eigensolver (Hessenberg,
//! `lahqr`) forms every eigenvector in full. [`crate::linalg::small_schur`]'s real Schur
//! form A = Q T Qᵀ forms only the rows of Q the caller's entries need; after it an
//! eigenvector is one back substitution in the quasi-triangular T (O(n²), as LAPACK's
//! `trevc`) and the wanted entries of Q x (O(n × entries)). The Ritz problem (176 × 176
//! for the default wing, already Hessenberg) needs one entry of each vector, so it gains
//! the same way (docs/performance.md has the figures). Should the Schur iteration not
//! converge within its budget, faer's solver is used instead, so the answer never
//! depends on the fast path's luck.

use faer::{c64, Mat};

use crate::error::{Error, Result};
use crate::linalg::small_schur::{real_schur, schur_blocks, SmallSchur};

/// An eigenvalue and the chosen entries of its eigenvector.
#[derive(Debug, Clone)]
pub struct UpperRoot {
    /// λ, Im λ ≥ 0.
    pub lambda: c64,
    /// v at the chosen entries (v of unit norm).
    pub entries: Vec<c64>,
}

/// The eigenvalues of `a` in the closed upper half plane, each with the entries
/// `entries` of its eigenvector (module docs).
pub fn upper_roots(a: &Mat<f64>, entries: &[usize]) -> Result<Vec<UpperRoot>> {
    let n = a.nrows();
    let cols = finite_columns(a)?;
    // The Schur form and the back substitutions compiled for the CPU's widest lanes
    // (crate::simd: the same doubles).
    let roots = crate::simd::widest(
        #[inline(always)]
        // `?`, not Option::map: map's closure is not inlined here, so the back
        // substitutions would run in the baseline instruction set.
        || {
            let schur = real_schur(&cols, n, entries)?;
            Some(from_schur(&schur))
        },
    );
    match roots {
        Some(roots) => Ok(roots),
        None => dense_fallback(a, entries),
    }
}

/// Every eigenvalue of `a` (both members of each complex-conjugate pair, in the Schur
/// form's order) from the diagonal blocks of an eigenvalues-only Schur form
/// ([`crate::linalg::small_schur::schur_blocks`]); faer's eigenvalues should it not
/// converge.
pub fn eigenvalues(a: &Mat<f64>) -> Result<Vec<c64>> {
    let n = a.nrows();
    let cols = finite_columns(a)?;
    let Some(s) = crate::simd::widest(
        #[inline(always)]
        || schur_blocks(&cols, n),
    ) else {
        return a.eigenvalues().map_err(|e| Error::Numerical { what: format!("eigenvalues: {e:?}") });
    };
    Ok(blocks(&s).into_iter().flat_map(|(start, size)| block_lambdas(&s, start, size)).collect())
}

/// The square `a` column-major, or an error if any entry is not finite (the Schur
/// iteration would not converge on it).
fn finite_columns(a: &Mat<f64>) -> Result<Vec<f64>> {
    let n = a.nrows();
    if (0..n).any(|j| (0..n).any(|i| !a[(i, j)].is_finite())) {
        return Err(Error::Numerical { what: "the matrix is not finite".into() });
    }
    Ok((0..n).flat_map(|j| (0..n).map(move |i| a[(i, j)])).collect())
}

/// The roots through faer's general eigensolver.
fn dense_fallback(a: &Mat<f64>, entries: &[usize]) -> Result<Vec<UpperRoot>> {
    let e = a.eigen().map_err(|e| Error::Numerical { what: format!("eigenvalues: {e:?}") })?;
    let s = e.S().column_vector();
    let v = e.U();
    Ok((0..a.nrows())
        .filter(|&j| !is_lower(s[j]))
        .map(|j| UpperRoot { lambda: s[j], entries: entries.iter().map(|&i| v[(i, j)]).collect() })
        .collect())
}

/// The conjugate of an upper-half-plane root (round-off from the real axis excepted):
/// what [`upper_roots`] leaves out.
pub(crate) fn is_lower(lambda: c64) -> bool {
    lambda.im < -1e-12 * lambda.norm().max(1.0)
}

/// The diagonal blocks of a quasi-triangular T: (start, size 1 or 2).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn blocks(s: &SmallSchur) -> Vec<(usize, usize)> {
    let n = s.dim();
    let mut out = Vec::with_capacity(n);
    let mut i = 0;
    while i < n {
        if i + 1 < n && s.t(i + 1, i) != 0.0 {
            out.push((i, 2));
            i += 2;
        } else {
            out.push((i, 1));
            i += 1;
        }
    }
    out
}

/// The eigenvalues of the 2 × 2 block [[a, b], [c, d]], the one with Im ≥ 0 first.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn block_eigenvalues(a: f64, b: f64, c: f64, d: f64) -> [c64; 2] {
    let mean = 0.5 * (a + d);
    let half = 0.5 * (a - d);
    let disc = half * half + b * c;
    if disc >= 0.0 {
        let r = disc.sqrt();
        [c64::new(mean + r, 0.0), c64::new(mean - r, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [c64::new(mean, r), c64::new(mean, -r)]
    }
}

/// Both eigenvalues of the diagonal block of T at `start` (of `size` 1 or 2; a pair's
/// member with Im ≥ 0 first).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn block_lambdas(s: &SmallSchur, start: usize, size: usize) -> Vec<c64> {
    if size == 1 {
        vec![c64::new(s.t(start, start), 0.0)]
    } else {
        let (a, b, c, d) = (s.t(start, start), s.t(start, start + 1), s.t(start + 1, start), s.t(start + 1, start + 1));
        block_eigenvalues(a, b, c, d).to_vec()
    }
}

/// The upper roots from A = Q T Qᵀ (the chosen rows of Q).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn from_schur(s: &SmallSchur) -> Vec<UpperRoot> {
    let bl = blocks(s);
    // Below this a pivot is perturbed (LAPACK's smlnum-like guard against division by
    // zero for repeated eigenvalues).
    let small = f64::EPSILON * s.frobenius().max(f64::MIN_POSITIVE);
    let mut out = Vec::with_capacity(s.dim());
    for (k, &(start, size)) in bl.iter().enumerate() {
        for lambda in block_lambdas(s, start, size).into_iter().filter(|l| !is_lower(*l)) {
            let x = quasi_triangular_vector(s, &bl, k, lambda, small);
            out.push(UpperRoot { lambda, entries: rows_of_product(s, &x) });
        }
    }
    out
}

/// The eigenvector x of T for the eigenvalue λ of block `k`: zero below the block, the
/// block's null vector in it, and back substitution (T_ii − λI) x_i = −Σ_j T_ij x_j for
/// the blocks above (the complex form of LAPACK's `dtrevc`).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn quasi_triangular_vector(s: &SmallSchur, bl: &[(usize, usize)], k: usize, lambda: c64, small: f64) -> Vec<c64> {
    let n = s.dim();
    let t = |i: usize, j: usize| s.t(i, j);
    let zero = c64::new(0.0, 0.0);
    let mut x = vec![zero; n];
    let (start, size) = bl[k];
    if size == 1 {
        x[start] = c64::new(1.0, 0.0);
    } else {
        let (a, b, c, d) = (t(start, start), t(start, start + 1), t(start + 1, start), t(start + 1, start + 1));
        // Either row of (T_kk − λI) y = 0 gives y; the larger is the better conditioned.
        let first = [c64::new(b, 0.0), lambda - a];
        let second = [lambda - d, c64::new(c, 0.0)];
        let norm = |y: &[c64; 2]| y[0].norm() + y[1].norm();
        let y = if norm(&first) >= norm(&second) { first } else { second };
        x[start] = y[0];
        x[start + 1] = y[1];
    }
    let end = start + size;
    for &(i, sz) in bl[..k].iter().rev() {
        // Plain loops, not iterator adaptors, here and in `rows_of_product`: a fold's
        // closure is not inlined into the widened Schur code (crate::simd), and every row
        // would call into the baseline instruction set (so would the sum below).
        let rhs = |r: usize| -> c64 {
            let mut acc = zero;
            for j in i + sz..end {
                acc += x[j] * t(r, j);
            }
            -acc
        };
        let guard = |p: c64| if crate::linalg::cabs1(p) < small { c64::new(small, 0.0) } else { p };
        if sz == 1 {
            x[i] = rhs(i) / guard(c64::new(t(i, i), 0.0) - lambda);
        } else {
            let (r0, r1) = (rhs(i), rhs(i + 1));
            let (a, b) = (c64::new(t(i, i), 0.0) - lambda, c64::new(t(i, i + 1), 0.0));
            let (c, d) = (c64::new(t(i + 1, i), 0.0), c64::new(t(i + 1, i + 1), 0.0) - lambda);
            let det = guard(a * d - b * c);
            x[i] = (r0 * d - b * r1) / det;
            x[i + 1] = (a * r1 - c * r0) / det;
        }
    }
    x
}

/// The chosen entries of Q x, scaled so that ‖Q x‖ = ‖x‖ = 1 (Q is orthogonal).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn rows_of_product(s: &SmallSchur, x: &[c64]) -> Vec<c64> {
    let mut norm2 = 0.0;
    for v in x {
        norm2 += v.norm_sqr();
    }
    let norm = norm2.sqrt();
    let scale = if norm > 0.0 { 1.0 / norm } else { 1.0 };
    let mut out = Vec::with_capacity(s.rows());
    for r in 0..s.rows() {
        let mut acc = c64::new(0.0, 0.0);
        for (j, v) in x.iter().enumerate() {
            acc += *v * s.z(r, j);
        }
        out.push(acc * scale);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic pseudo-random entries in [−0.5, 0.5), column by column.
    fn random(n: usize, seed: u64) -> Mat<f64> {
        let v = crate::seeded::uniform(n * n, seed);
        Mat::from_fn(n, n, |i, j| v[j * n + i])
    }

    /// ‖A v − λ v‖ / (‖A‖ ‖v‖) for the full eigenvector of each root.
    fn residuals(a: &Mat<f64>) -> (Vec<UpperRoot>, f64) {
        let n = a.nrows();
        let all: Vec<usize> = (0..n).collect();
        let roots = upper_roots(a, &all).unwrap();
        let norm_a = a.norm_l2();
        let mut worst = 0.0f64;
        for r in &roots {
            let v = &r.entries;
            let res: f64 = (0..n)
                .map(|i| ((0..n).fold(c64::new(0.0, 0.0), |s, j| s + v[j] * a[(i, j)]) - r.lambda * v[i]).norm_sqr())
                .sum::<f64>()
                .sqrt();
            let nv = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
            worst = worst.max(res / (norm_a * nv));
        }
        (roots, worst)
    }

    #[test]
    fn residuals_are_round_off_and_eigenvalues_match_faer() {
        // Backward-stable: the residual is a small multiple of ε ‖A‖ for well-separated
        // eigenvalues (random matrices; 1e-12 leaves a factor 4000 over ε·n for n ≤ 40).
        for (n, seed) in [(1, 1), (2, 2), (5, 3), (28, 4), (28, 5), (40, 6)] {
            let a = random(n, seed);
            let (roots, worst) = residuals(&a);
            assert!(worst < 1e-12, "n = {n}: residual {worst:e}");
            // The same eigenvalues as faer's (each upper one within 1e-10 ‖A‖ of one).
            let reference = a.eigenvalues().unwrap();
            let upper: Vec<c64> = reference.into_iter().filter(|l| !is_lower(*l)).collect();
            assert_eq!(roots.len(), upper.len(), "n = {n}");
            for r in &roots {
                let d = upper.iter().map(|l| (*l - r.lambda).norm()).fold(f64::INFINITY, f64::min);
                assert!(d < 1e-10 * a.norm_l2().max(1.0), "n = {n}: {:?} off by {d:e}", r.lambda);
            }
        }
    }

    #[test]
    fn eigenvalues_alone_are_the_full_schur_forms() {
        // The eigenvalues-only Schur form against faer's eigenvalues (a one-to-one match,
        // each within 1e-10 ‖A‖: both backward stable, random matrices' eigenvalues well
        // conditioned) and against the full form's roots (the same shifts on the same
        // active blocks: within 1e-12 ‖A‖), up to the wake's Ritz sizes.
        for (n, seed) in [(1, 11), (2, 12), (7, 13), (28, 14), (100, 15), (200, 16)] {
            let a = random(n, seed);
            let ours = eigenvalues(&a).unwrap();
            let mut reference = a.eigenvalues().unwrap();
            assert_eq!(ours.len(), n, "n = {n}");
            let scale = a.norm_l2().max(1.0);
            for z in &ours {
                let (k, d) = reference
                    .iter()
                    .enumerate()
                    .map(|(k, l)| (k, (*l - z).norm()))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .expect("one left");
                assert!(d < 1e-10 * scale, "n = {n}: {z} off by {d:e}");
                reference.swap_remove(k);
            }
            let full = upper_roots(&a, &[]).unwrap();
            for r in &full {
                let d = ours.iter().map(|z| (*z - r.lambda).norm()).fold(f64::INFINITY, f64::min);
                assert!(d < 1e-12 * scale, "n = {n}: {} off by {d:e}", r.lambda);
            }
        }
    }

    /// The widened path (`crate::simd`: AVX2 where the CPU has it) gives the same doubles
    /// as the same functions compiled for the baseline (called here directly, outside
    /// any widened closure): every eigenvalue and entry bit for bit, for the sweep's size
    /// and the Ritz problem's, a random matrix and an upper Hessenberg one (as Arnoldi's).
    #[test]
    fn the_widened_schur_forms_are_the_baselines() {
        let bits = |z: c64| (z.re.to_bits(), z.im.to_bits());
        for (n, seed, hessenberg) in [(28, 21, false), (176, 22, true), (176, 23, false)] {
            let mut a = random(n, seed);
            if hessenberg {
                for j in 0..n {
                    for i in j + 2..n {
                        a[(i, j)] = 0.0;
                    }
                }
            }
            let entries = [0, n / 2, n - 1];
            let cols = finite_columns(&a).unwrap();
            let base = crate::simd::baseline(|| from_schur(&real_schur(&cols, n, &entries).unwrap()));
            let wide = upper_roots(&a, &entries).unwrap();
            assert_eq!(wide.len(), base.len(), "n = {n}");
            for (w, b) in wide.iter().zip(&base) {
                assert_eq!(bits(w.lambda), bits(b.lambda), "n = {n}");
                assert!(w.entries.iter().zip(&b.entries).all(|(x, y)| bits(*x) == bits(*y)), "n = {n}");
            }
            let s = crate::simd::baseline(|| schur_blocks(&cols, n).unwrap());
            let base: Vec<c64> =
                blocks(&s).into_iter().flat_map(|(start, size)| block_lambdas(&s, start, size)).collect();
            let wide = eigenvalues(&a).unwrap();
            assert!(wide.iter().zip(&base).all(|(x, y)| bits(*x) == bits(*y)) && wide.len() == n, "n = {n}");
        }
    }

    #[test]
    fn a_rotation_and_a_repeated_eigenvalue() {
        // [[0, −2], [2, 0]] has ±2i; the identity repeated 1 (eigenvectors any basis).
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, -2.0], [2.0, 0.0]][i][j]);
        let (roots, worst) = residuals(&a);
        assert_eq!(roots.len(), 1);
        assert!((roots[0].lambda - c64::new(0.0, 2.0)).norm() < 1e-15);
        assert!(worst < 1e-15);
        let (roots, worst) = residuals(&Mat::<f64>::identity(3, 3));
        assert_eq!(roots.len(), 3);
        assert!(worst < 1e-15 && roots.iter().all(|r| (r.lambda - c64::new(1.0, 0.0)).norm() < 1e-15));
    }

    #[test]
    fn not_finite_is_an_error() {
        let mut a = Mat::<f64>::identity(3, 3);
        a[(1, 2)] = f64::NAN;
        assert!(upper_roots(&a, &[0]).is_err());
        assert!(eigenvalues(&a).is_err());
    }
}
