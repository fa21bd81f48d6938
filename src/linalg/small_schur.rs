//! The real Schur form of a small dense matrix, with only chosen rows of its Schur
//! vectors (docs/method.md §3.8).
//!
//! Contract: for a real n × n matrix A and row indices `rows`, [`real_schur`] returns a
//! quasi-upper-triangular T (1 × 1 and 2 × 2 diagonal blocks; a 2 × 2 block's
//! subdiagonal entry nonzero, every other entry below the diagonal exactly zero) and the
//! rows `rows` of an orthogonal Z with A = Z T Zᵀ, to the round-off of a backward-stable
//! QR algorithm; `None` when the iteration does not converge within its budget.
//!
//! The algorithm is LAPACK's for small matrices: Householder reduction to Hessenberg form
//! (`dgehd2`), then Francis double-shift QR steps with the Ahues–Tisseur deflation test
//! and exceptional shifts (`dlahqr`; Golub & Van Loan, *Matrix Computations*, Alg.
//! 7.5.2), T updated in full. Why not a library's: the sweep needs the Schur form of a
//! 28 × 28 state matrix at every speed, and only the structural rows of its Schur
//! vectors (8 of 28) for the eigenvectors it compares; forming only those rows of Z
//! saves most of Z's updates, and a flat column-major array avoids a generic matrix's
//! overhead. A converged 2 × 2 block is left as the iteration leaves it (not put in
//! LAPACK's standard form): its eigenvalues and null vectors are the caller's
//! ([`crate::linalg::roots`]), from the block itself.

/// Largest number of QR steps per active row before giving up (`dlahqr`'s 30, with at
/// least 10 rows' worth).
const ITERATIONS_PER_ROW: usize = 30;
/// Exceptional shifts every this many steps without a deflation (`dlahqr`'s KEXSH).
const EXCEPTIONAL: usize = 10;

/// A = Z T Zᵀ: T and chosen rows of Z.
#[derive(Debug, Clone)]
pub(crate) struct SmallSchur {
    n: usize,
    /// T, column-major.
    t: Vec<f64>,
    /// Row i of this is row `rows[i]` of Z (row-major, n entries each).
    z: Vec<f64>,
}

impl SmallSchur {
    /// The dimension n.
    pub(crate) fn dim(&self) -> usize {
        self.n
    }

    /// How many rows of Z are kept.
    pub(crate) fn rows(&self) -> usize {
        self.z.len().checked_div(self.n).unwrap_or(0)
    }

    /// T_ij.
    #[inline]
    pub(crate) fn t(&self, i: usize, j: usize) -> f64 {
        self.t[j * self.n + i]
    }

    /// Z_{rows[i], j}.
    #[inline]
    pub(crate) fn z(&self, i: usize, j: usize) -> f64 {
        self.z[i * self.n + j]
    }

    /// ‖T‖_F (A's to round-off: Z is orthogonal), a scale for pivot guards.
    pub(crate) fn frobenius(&self) -> f64 {
        self.t.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// Column-major square matrix helper for the in-place steps.
struct Work<'a> {
    n: usize,
    h: &'a mut [f64],
    /// The kept rows of Z, row-major (n entries each).
    z: &'a mut [f64],
}

impl Work<'_> {
    #[inline]
    fn at(&self, i: usize, j: usize) -> f64 {
        self.h[j * self.n + i]
    }
    #[inline]
    fn set(&mut self, i: usize, j: usize, v: f64) {
        self.h[j * self.n + i] = v;
    }

    /// H ← (I − τ v vᵀ) H on rows k.., columns `cols`; v = [1, v1, v2][..len].
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn reflect_rows(&mut self, k: usize, v: [f64; 3], len: usize, tau: f64, cols: std::ops::Range<usize>) {
        let n = self.n;
        let (t1, t2, t3) = (tau, tau * v[1], tau * v[2]);
        if len == 3 {
            for j in cols {
                let c: &mut [f64; 3] = (&mut self.h[j * n + k..j * n + k + 3]).try_into().expect("three rows");
                let s = c[0] + v[1] * c[1] + v[2] * c[2];
                c[0] -= s * t1;
                c[1] -= s * t2;
                c[2] -= s * t3;
            }
        } else {
            for j in cols {
                let c: &mut [f64; 2] = (&mut self.h[j * n + k..j * n + k + 2]).try_into().expect("two rows");
                let s = c[0] + v[1] * c[1];
                c[0] -= s * t1;
                c[1] -= s * t2;
            }
        }
    }

    /// H ← H (I − τ v vᵀ) on columns k.., rows `rows`, and the kept rows of Z alike.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn reflect_cols(&mut self, k: usize, v: [f64; 3], len: usize, tau: f64, rows: std::ops::Range<usize>) {
        let n = self.n;
        let (t1, t2, t3) = (tau, tau * v[1], tau * v[2]);
        // Columns k, k + 1 (and k + 2) as separate slices: the row loop runs down them.
        let (_, rest) = self.h.split_at_mut(k * n);
        let (c0, rest) = rest.split_at_mut(n);
        let (c1, rest) = rest.split_at_mut(n);
        if len == 3 {
            let c2 = &mut rest[..n];
            for ((a, b), c) in c0[rows.clone()].iter_mut().zip(&mut c1[rows.clone()]).zip(&mut c2[rows]) {
                let s = *a + v[1] * *b + v[2] * *c;
                *a -= s * t1;
                *b -= s * t2;
                *c -= s * t3;
            }
            for zr in self.z.chunks_exact_mut(n) {
                let z: &mut [f64; 3] = (&mut zr[k..k + 3]).try_into().expect("three columns");
                let s = z[0] + v[1] * z[1] + v[2] * z[2];
                z[0] -= s * t1;
                z[1] -= s * t2;
                z[2] -= s * t3;
            }
        } else {
            for (a, b) in c0[rows.clone()].iter_mut().zip(&mut c1[rows]) {
                let s = *a + v[1] * *b;
                *a -= s * t1;
                *b -= s * t2;
            }
            for zr in self.z.chunks_exact_mut(n) {
                let z: &mut [f64; 2] = (&mut zr[k..k + 2]).try_into().expect("two columns");
                let s = z[0] + v[1] * z[1];
                z[0] -= s * t1;
                z[1] -= s * t2;
            }
        }
    }
}

/// The Householder reflector I − τ v vᵀ (v₀ = 1) with (I − τ v vᵀ) x = β e₀ for x of
/// length 1 to 3 (`dlarfg`): returns (v, τ, β); τ = 0 when x's tail is zero.
#[inline]
fn householder(x: [f64; 3], len: usize) -> ([f64; 3], f64, f64) {
    let alpha = x[0];
    let tail2 = (1..len).map(|r| x[r] * x[r]).sum::<f64>();
    if tail2 == 0.0 {
        return ([1.0, 0.0, 0.0], 0.0, alpha);
    }
    let (tau, beta, scale) = reflector(alpha, tail2);
    let mut v = [1.0, 0.0, 0.0];
    for r in 1..len {
        v[r] = x[r] * scale;
    }
    (v, tau, beta)
}

/// The reflector of x = (α, tail) with ‖tail‖² = `tail2` > 0 (`dlarfg`): (τ, β, s) with
/// β = −sign(α) ‖x‖, τ = (β − α)/β and v = (1, s·tail), s = 1/(α − β).
#[inline]
fn reflector(alpha: f64, tail2: f64) -> (f64, f64, f64) {
    let beta = -alpha.signum() * norm2(alpha, tail2);
    ((beta - alpha) / beta, beta, 1.0 / (alpha - beta))
}

/// √(α² + τ²) from α and τ² (`dlapy2`'s value): the plain square root where the squares
/// neither overflow nor underflow, which is every state matrix's case, `hypot` otherwise
/// (`hypot`'s guard against overflow is costly, and only needed there).
#[inline]
fn norm2(alpha: f64, tail2: f64) -> f64 {
    let sum = alpha * alpha + tail2;
    if sum.is_finite() && sum > f64::MIN_POSITIVE / f64::EPSILON {
        sum.sqrt()
    } else {
        alpha.hypot(tail2.sqrt())
    }
}

/// The Schur form of the column-major n × n `a` (module docs), with the rows `rows` of Z.
/// Inlined with all it calls, so that it runs on the caller's instruction set
/// ([`crate::linalg::roots`] widens it: `crate::simd`).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(crate) fn real_schur(a: &[f64], n: usize, rows: &[usize]) -> Option<SmallSchur> {
    assert_eq!(a.len(), n * n, "a square matrix");
    let mut h = a.to_vec();
    let mut z = vec![0.0; rows.len() * n];
    for (i, &r) in rows.iter().enumerate() {
        z[i * n + r] = 1.0;
    }
    let mut w = Work { n, h: &mut h, z: &mut z };
    hessenberg(&mut w);
    if !francis(&mut w, true) {
        return None;
    }
    Some(SmallSchur { n, t: h, z })
}

/// The diagonal blocks of a Schur form of the column-major n × n `a` and nothing else
/// (`dlahqr` without wantt: each QR step updates only the active block, about half
/// the work): a [`SmallSchur`] whose T is right on its 1 × 1 and 2 × 2 diagonal blocks
/// and in the subdiagonal that delimits them, and arbitrary above them; no rows of Z.
/// Inlined as [`real_schur`] is.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(crate) fn schur_blocks(a: &[f64], n: usize) -> Option<SmallSchur> {
    assert_eq!(a.len(), n * n, "a square matrix");
    let mut h = a.to_vec();
    let mut w = Work { n, h: &mut h, z: &mut [] };
    hessenberg(&mut w);
    if !francis(&mut w, false) {
        return None;
    }
    Some(SmallSchur { n, t: h, z: Vec::new() })
}

/// Householder reduction to upper Hessenberg form, H = Pᵀ A P, Z ← Z P (`dgehd2`).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn hessenberg(w: &mut Work<'_>) {
    let n = w.n;
    // The reflector's vector and H v, allocated once (a sweep reduces 57 matrices).
    let mut buf = vec![0.0; n];
    let mut hv = vec![0.0; n];
    for k in 0..n.saturating_sub(2) {
        // The reflector of column k below the subdiagonal, applied as a sequence of
        // full-length reflections: x = H[k+1.., k].
        let len = n - k - 1;
        let tail2 = (k + 2..n).map(|i| w.at(i, k) * w.at(i, k)).sum::<f64>();
        if tail2 == 0.0 {
            continue;
        }
        let alpha = w.at(k + 1, k);
        let (tau, beta, scale) = reflector(alpha, tail2);
        let v = &mut buf[..len];
        v[0] = 1.0;
        for (r, vr) in v.iter_mut().enumerate().skip(1) {
            *vr = w.at(k + 1 + r, k) * scale;
        }
        let v = &*v;
        // Left: rows k+1.., columns k+1.. (column k becomes β e₀).
        for j in k + 1..n {
            let col = &mut w.h[j * n + k + 1..j * n + n];
            let s = tau * col.iter().zip(v).map(|(c, v)| c * v).sum::<f64>();
            col.iter_mut().zip(v).for_each(|(c, v)| *c -= s * v);
        }
        w.set(k + 1, k, beta);
        for i in k + 2..n {
            w.set(i, k, 0.0);
        }
        // Right: every row, columns k+1.. (H v by columns, then the rank-one update); and
        // the kept rows of Z.
        let right = &mut w.h[(k + 1) * n..];
        hv.fill(0.0);
        for (col, vr) in right.chunks_exact(n).zip(v) {
            hv.iter_mut().zip(col).for_each(|(a, c)| *a += vr * c);
        }
        for (col, vr) in right.chunks_exact_mut(n).zip(v) {
            let f = tau * vr;
            col.iter_mut().zip(&hv).for_each(|(c, a)| *c -= f * a);
        }
        for zr in w.z.chunks_exact_mut(n) {
            let zr = &mut zr[k + 1..];
            let s = tau * zr.iter().zip(v).map(|(z, v)| z * v).sum::<f64>();
            zr.iter_mut().zip(v).for_each(|(z, v)| *z -= s * v);
        }
    }
}

/// Francis double-shift QR on the Hessenberg H until it is quasi-triangular (`dlahqr`
/// with wantz, and with wantt when `full`: T updated in full; otherwise only the active
/// block, which leaves the diagonal blocks right and the rest of T meaningless, so the
/// kept rows of Z must then be none); false when it does not converge.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn francis(w: &mut Work<'_>, full: bool) -> bool {
    debug_assert!(full || w.z.is_empty(), "Schur vectors need T in full");
    let n = w.n;
    if n == 0 {
        return true;
    }
    let ulp = f64::EPSILON;
    let smlnum = f64::MIN_POSITIVE * (n as f64 / ulp);
    let itmax = ITERATIONS_PER_ROW * n.max(10);
    let mut kdefl = 0;
    // The active block is rows and columns l..=i; below i everything has converged.
    let mut i = n as isize - 1;
    while i >= 0 {
        let iu = i as usize;
        let mut l = 0usize;
        let mut converged = false;
        for _ in 0..=itmax {
            // A negligible subdiagonal entry splits the block (Ahues & Tisseur's test).
            let mut k = iu;
            while k > l {
                let hkk1 = w.at(k, k - 1).abs();
                if hkk1 <= smlnum {
                    break;
                }
                let mut tst = w.at(k - 1, k - 1).abs() + w.at(k, k).abs();
                if tst == 0.0 {
                    if k >= 2 {
                        tst += w.at(k - 1, k - 2).abs();
                    }
                    if k + 1 < n {
                        tst += w.at(k + 1, k).abs();
                    }
                }
                if hkk1 <= ulp * tst {
                    let ab = hkk1.max(w.at(k - 1, k).abs());
                    let ba = hkk1.min(w.at(k - 1, k).abs());
                    let diff = (w.at(k - 1, k - 1) - w.at(k, k)).abs();
                    let aa = w.at(k, k).abs().max(diff);
                    let bb = w.at(k, k).abs().min(diff);
                    let s = aa + ab;
                    if ba * (ab / s) <= smlnum.max(ulp * (bb * (aa / s))) {
                        break;
                    }
                }
                k -= 1;
            }
            l = k;
            if l > 0 {
                w.set(l, l - 1, 0.0);
            }
            if l + 1 >= iu {
                converged = true; // one or two eigenvalues split off
                break;
            }
            kdefl += 1;
            // The shifts: the trailing 2 × 2 block's eigenvalues, or exceptional ones.
            let (h11, h12, h21, h22) = if kdefl % (2 * EXCEPTIONAL) == 0 {
                let s = w.at(iu, iu - 1).abs() + w.at(iu - 1, iu - 2).abs();
                let h = 0.75 * s + w.at(iu, iu);
                (h, -0.4375 * s, s, h)
            } else if kdefl % EXCEPTIONAL == 0 {
                let s = w.at(l + 1, l).abs() + w.at(l + 2, l + 1).abs();
                let h = 0.75 * s + w.at(l, l);
                (h, -0.4375 * s, s, h)
            } else {
                (w.at(iu - 1, iu - 1), w.at(iu - 1, iu), w.at(iu, iu - 1), w.at(iu, iu))
            };
            let s = h11.abs() + h12.abs() + h21.abs() + h22.abs();
            let (rt1r, rt1i, rt2r, rt2i) = if s == 0.0 {
                (0.0, 0.0, 0.0, 0.0)
            } else {
                let (h11, h12, h21, h22) = (h11 / s, h12 / s, h21 / s, h22 / s);
                let tr = 0.5 * (h11 + h22);
                let det = (h11 - tr) * (h22 - tr) - h12 * h21;
                let rtdisc = det.abs().sqrt();
                if det >= 0.0 {
                    (tr * s, rtdisc * s, tr * s, -rtdisc * s)
                } else {
                    // Two real shifts: both the one nearer h22 (a double real shift).
                    let (a, b) = (tr + rtdisc, tr - rtdisc);
                    let r = if (a - h22).abs() <= (b - h22).abs() { a * s } else { b * s };
                    (r, 0.0, r, 0.0)
                }
            };
            // The bulge's start m: two consecutive small subdiagonals, or l.
            let mut m = iu - 2;
            let mut v;
            loop {
                let h21s = w.at(m + 1, m);
                let s = (w.at(m, m) - rt2r).abs() + rt2i.abs() + h21s.abs();
                let h21s = h21s / s;
                v = [
                    h21s * w.at(m, m + 1) + (w.at(m, m) - rt1r) * ((w.at(m, m) - rt2r) / s) - rt1i * (rt2i / s),
                    h21s * (w.at(m, m) + w.at(m + 1, m + 1) - rt1r - rt2r),
                    h21s * w.at(m + 2, m + 1),
                ];
                let s = v[0].abs() + v[1].abs() + v[2].abs();
                v = [v[0] / s, v[1] / s, v[2] / s];
                if m == l {
                    break;
                }
                let h00 = w.at(m, m - 1).abs() * (v[1].abs() + v[2].abs());
                let h11 = v[0].abs() * (w.at(m - 1, m - 1).abs() + w.at(m, m).abs() + w.at(m + 1, m + 1).abs());
                if h00 <= ulp * h11 {
                    break;
                }
                m -= 1;
            }
            // The double-shift step: chase the bulge from m down to i.
            for k in m..iu {
                let nr = 3.min(iu - k + 1);
                let x = if k > m {
                    let mut x = [0.0; 3];
                    for (r, xr) in x.iter_mut().enumerate().take(nr) {
                        *xr = w.at(k + r, k - 1);
                    }
                    x
                } else {
                    v
                };
                let (vr, tau, beta) = householder(x, nr);
                if k > m {
                    w.set(k, k - 1, beta);
                    w.set(k + 1, k - 1, 0.0);
                    if k + 2 < iu + 1 && nr == 3 {
                        w.set(k + 2, k - 1, 0.0);
                    }
                } else if m > l {
                    // dlahqr's H(k, k−1) · (1 − τ) instead of −H(k, k−1): safe when the
                    // reflector's tail underflows.
                    let hk = w.at(k, k - 1);
                    w.set(k, k - 1, hk * (1.0 - tau));
                }
                if tau == 0.0 {
                    continue;
                }
                // T in full (wantt): the rows k.. to the last column, the columns k..
                // from the first row down to min(k + 3, i); else the active block's
                // columns up to i and rows from l.
                let (last_col, first_row) = if full { (n, 0) } else { (iu + 1, l) };
                w.reflect_rows(k, vr, nr, tau, k..last_col);
                w.reflect_cols(k, vr, nr, tau, first_row..(k + 4).min(iu + 1));
            }
        }
        if !converged {
            return false;
        }
        kdefl = 0;
        i = l as isize - 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A = Z T Zᵀ with Z orthogonal (all rows kept) and T quasi-triangular, to round-off,
    /// for random matrices of the sweep's sizes (fixed seeds), a zero matrix, one entry,
    /// and a matrix already triangular.
    #[test]
    fn reconstructs_and_is_quasi_triangular() {
        let cases: Vec<(usize, Vec<f64>)> = [(1, 3), (2, 4), (3, 5), (6, 6), (28, 7), (28, 8), (45, 9)]
            .into_iter()
            .map(|(n, seed)| (n, crate::seeded::uniform(n * n, seed).into_iter().map(|x| x - 0.5).collect()))
            .chain([
                (4, vec![0.0; 16]),
                (3, (0..9).map(|k| if k % 4 == 0 || k >= 6 { 1.0 + k as f64 } else { 0.0 }).collect()),
            ])
            .collect();
        for (n, a) in cases {
            let all: Vec<usize> = (0..n).collect();
            let s = real_schur(&a, n, &all).expect("converges");
            let norm = a.iter().map(|x| x.abs()).sum::<f64>().max(1.0);
            // Below the diagonal: only isolated subdiagonal entries (2 × 2 blocks).
            for j in 0..n {
                for i in j + 1..n {
                    if i > j + 1 {
                        assert_eq!(s.t(i, j), 0.0, "n {n}: T[{i},{j}]");
                    }
                }
                if j + 2 < n {
                    assert!(s.t(j + 1, j) == 0.0 || s.t(j + 2, j + 1) == 0.0, "n {n}: two subdiagonals at {j}");
                }
            }
            // Zᵀ Z = I and Z T Zᵀ = A, to n ε (backward stability), relative to ‖A‖.
            let mut worst_orth = 0.0f64;
            let mut worst_rec = 0.0f64;
            for i in 0..n {
                for j in 0..n {
                    let zz: f64 = (0..n).map(|k| s.z(k, i) * s.z(k, j)).sum();
                    worst_orth = worst_orth.max((zz - if i == j { 1.0 } else { 0.0 }).abs());
                    let ztz: f64 = (0..n)
                        .flat_map(|p| (0..n).map(move |q| (p, q)))
                        .map(|(p, q)| s.z(i, p) * s.t(p, q) * s.z(j, q))
                        .sum();
                    worst_rec = worst_rec.max((ztz - a[j * n + i]).abs() / norm);
                }
            }
            let tol = 50.0 * (n as f64) * f64::EPSILON;
            assert!(worst_orth < tol, "n {n}: ZᵀZ − I {worst_orth:e}");
            assert!(worst_rec < tol, "n {n}: Z T Zᵀ − A {worst_rec:e}");
        }
    }

    /// Chosen rows of Z are those rows of the full Z.
    #[test]
    fn chosen_rows_are_the_full_ones() {
        let n = 28;
        let a: Vec<f64> = crate::seeded::uniform(n * n, 10).into_iter().map(|x| x - 0.5).collect();
        let all: Vec<usize> = (0..n).collect();
        let full = real_schur(&a, n, &all).unwrap();
        let rows = [0, 3, 7, 27];
        let part = real_schur(&a, n, &rows).unwrap();
        for (k, &r) in rows.iter().enumerate() {
            for j in 0..n {
                assert_eq!(part.z(k, j), full.z(r, j));
            }
        }
        assert_eq!(part.t, full.t);
    }
}
