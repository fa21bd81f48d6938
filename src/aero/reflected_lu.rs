//! The LU factorisation of the body's doublet matrix C, split by the z-reflection
//! (docs/method.md §4, "The reflected factorisation").
//!
//! Contract: for a real n × n matrix C and an involution p of 0..n (p[p[k]] = k) with
//! C[p[i], p[k]] = C[i, k] exactly (the z-symmetric assembly,
//! [`crate::aero::influence::assembly`], copies the coefficients so that it holds to the
//! last bit), [`ReflectedLu::solve`] and [`ReflectedLu::solve_transpose`] return C⁻¹ B
//! and C⁻ᵀ B to the round-off of a partial-pivoting LU. Without an involution (`None`)
//! it is faer's LU of the whole matrix.
//!
//! Why: with P the permutation matrix of p, P C P = C, so C maps vectors even under P
//! (x_k̄ = x_k) to even vectors and odd ones (x_k̄ = −x_k) to odd ones. In the basis of
//! the pairs (k < k̄) and the fixed points f (p[f] = f: the tip cap's panels) C is block
//! diagonal:
//!
//! ```text
//!   even, unknowns a_l (x_l = x_l̄ = a_l) and c_g (x_g):   rows k and f,
//!       E[k, l] = C[k, l] + C[k, l̄]     E[k, g] = C[k, g]
//!       E[f, l] = C[f, l] + C[f, l̄]     E[f, g] = C[f, g]
//!   odd, unknowns a_l (x_l = −x_l̄ = a_l):                 rows k,
//!       O[k, l] = C[k, l] − C[k, l̄]     (the fixed rows vanish: C[f, l̄] = C[f, l])
//! ```
//!
//! and C x = b splits into E (a, c) = (½(b_k + b_k̄), b_f) and O a = ½(b_k − b_k̄).
//! Two LUs of about n/2 cost a quarter of one of n (2/3 n³ flops), and the solves half.
//! The basis is not orthonormal (a pair's vector has norm √2), so Cᵀ's even block is
//! D⁻¹ Eᵀ D with D = diag(2 for a pair, 1 for a fixed point): the transposed solve is
//! a = D⁻¹ E⁻ᵀ (D r). The odd block has D = 2I, so Cᵀ's is Oᵀ.

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, MatRef};

/// C⁻¹ and C⁻ᵀ of a doublet matrix, split by its reflection when it has one (module docs).
#[derive(Debug)]
pub struct ReflectedLu {
    n: usize,
    split: Split,
}

#[derive(Debug)]
enum Split {
    /// No reflection: the LU of C.
    Whole(PartialPivLu<f64>),
    /// The pairs (k, k̄), k < k̄, the fixed points, and the LUs of the even block E (the
    /// pairs' unknowns first, then the fixed points') and of the odd block O (`None`
    /// without pairs).
    Reflected { pairs: Vec<(usize, usize)>, fixed: Vec<usize>, even: PartialPivLu<f64>, odd: Option<PartialPivLu<f64>> },
}

impl ReflectedLu {
    /// Factorises `c`; `partners` is the reflection p (its symmetry is the caller's
    /// promise, checked in debug builds), `None` for none.
    pub fn new(c: MatRef<'_, f64>, partners: Option<&[usize]>) -> Self {
        let n = c.nrows();
        let Some(p) = partners.filter(|p| p.len() == n && n > 0) else {
            return ReflectedLu { n, split: Split::Whole(c.partial_piv_lu()) };
        };
        let pairs: Vec<(usize, usize)> = (0..n).filter(|&k| k < p[k]).map(|k| (k, p[k])).collect();
        let fixed: Vec<usize> = (0..n).filter(|&k| k == p[k]).collect();
        debug_assert!((0..n).all(|k| p[p[k]] == k));
        debug_assert!((0..n).all(|i| (0..n).all(|k| c[(p[i], p[k])] == c[(i, k)])));
        let (np, nf) = (pairs.len(), fixed.len());
        // Row (or column) r of the even block: pair r, or fixed point r − n_p.
        let rep = |r: usize| if r < np { pairs[r].0 } else { fixed[r - np] };
        let even = Mat::from_fn(np + nf, np + nf, |r, s| {
            let i = rep(r);
            if s < np {
                let (l, lbar) = pairs[s];
                c[(i, l)] + c[(i, lbar)]
            } else {
                c[(i, fixed[s - np])]
            }
        });
        let odd = (np > 0).then(|| {
            Mat::from_fn(np, np, |r, s| {
                let (k, (l, lbar)) = (pairs[r].0, pairs[s]);
                c[(k, l)] - c[(k, lbar)]
            })
            .partial_piv_lu()
        });
        ReflectedLu { n, split: Split::Reflected { pairs, fixed, even: even.partial_piv_lu(), odd } }
    }

    /// C⁻¹ B for the columns of B (n × m).
    pub fn solve(&self, b: &Mat<f64>) -> Mat<f64> {
        self.apply(b, false)
    }

    /// C⁻ᵀ B for the columns of B (n × m).
    pub fn solve_transpose(&self, b: &Mat<f64>) -> Mat<f64> {
        self.apply(b, true)
    }

    fn apply(&self, b: &Mat<f64>, transpose: bool) -> Mat<f64> {
        assert_eq!(b.nrows(), self.n, "right-hand sides of the wrong length");
        let (pairs, fixed, even, odd) = match &self.split {
            Split::Whole(lu) => return if transpose { lu.solve_transpose(b) } else { lu.solve(b) },
            Split::Reflected { pairs, fixed, even, odd } => (pairs, fixed, even, odd),
        };
        let (np, nf, m) = (pairs.len(), fixed.len(), b.ncols());
        // The even and odd parts of the right-hand sides (the even one scaled by D for
        // the transposed solve: a pair's row by 2, so its half-sum becomes the sum).
        let d = if transpose { 2.0 } else { 1.0 };
        let re = Mat::from_fn(np + nf, m, |r, j| {
            if r < np {
                let (k, kbar) = pairs[r];
                0.5 * d * (b[(k, j)] + b[(kbar, j)])
            } else {
                b[(fixed[r - np], j)]
            }
        });
        let ae = if transpose { even.solve_transpose(&re) } else { even.solve(&re) };
        let ao = odd.as_ref().map(|lu| {
            let ro = Mat::from_fn(np, m, |r, j| {
                let (k, kbar) = pairs[r];
                0.5 * (b[(k, j)] - b[(kbar, j)])
            });
            if transpose {
                lu.solve_transpose(&ro)
            } else {
                lu.solve(&ro)
            }
        });
        let mut x = Mat::zeros(self.n, m);
        for j in 0..m {
            for (r, &(k, kbar)) in pairs.iter().enumerate() {
                // D⁻¹ on a pair's even unknown for the transposed solve.
                let e = ae[(r, j)] / d;
                let o = ao.as_ref().map_or(0.0, |ao| ao[(r, j)]);
                x[(k, j)] = e + o;
                x[(kbar, j)] = e - o;
            }
            for (r, &f) in fixed.iter().enumerate() {
                x[(f, j)] = ae[(np + r, j)];
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A matrix with P C P = C for the involution `p`: random entries, symmetrised.
    fn reflected(p: &[usize], seed: u64) -> Mat<f64> {
        let n = p.len();
        let r = crate::seeded::uniform(n * n, seed);
        // Diagonally weighted so that it is comfortably nonsingular, like C (−½ + …).
        let base = Mat::from_fn(n, n, |i, k| r[i * n + k] - 0.5 + if i == k { n as f64 * 0.3 } else { 0.0 });
        // A pair's second row is the first's reflected; a fixed point's row is even.
        Mat::from_fn(n, n, |i, k| match i.cmp(&p[i]) {
            std::cmp::Ordering::Less => base[(i, k)],
            std::cmp::Ordering::Greater => base[(p[i], p[k])],
            std::cmp::Ordering::Equal => base[(i, k.min(p[k]))],
        })
    }

    /// A reflection of n unknowns with `fixed` fixed points, its pairs interleaved as
    /// the mesh's are (not k ↔ k + n/2).
    fn involution(n: usize, fixed: usize) -> Vec<usize> {
        let mut p: Vec<usize> = (0..n).collect();
        let movable: Vec<usize> = (0..n).filter(|k| k % 5 != 4 || *k >= 5 * fixed).collect();
        for pair in movable.chunks(2) {
            if let [a, b] = *pair {
                p[a] = b;
                p[b] = a;
            }
        }
        p
    }

    fn max_abs(m: &Mat<f64>) -> f64 {
        (0..m.ncols())
            .flat_map(|j| (0..m.nrows()).map(move |i| (i, j)))
            .map(|(i, j)| m[(i, j)].abs())
            .fold(0.0, f64::max)
    }

    /// The residuals ‖C X − B‖ and ‖Cᵀ Y − B‖ are round-off (n = 61 with fixed points,
    /// fixed seeds), and X agrees with the whole LU's to round-off: the split changes
    /// only the order of the operations.
    #[test]
    fn residuals_are_round_off_and_the_whole_lu_agrees() {
        for (n, fixed) in [(61, 3), (40, 0), (7, 7)] {
            let p = involution(n, fixed);
            assert!(p.iter().enumerate().all(|(k, &j)| p[j] == k));
            let c = reflected(&p, 7 + n as u64);
            let r = crate::seeded::uniform(n * 3, 11);
            let b = Mat::from_fn(n, 3, |i, j| r[i * 3 + j] - 0.5);
            let lu = ReflectedLu::new(c.as_ref(), Some(&p));
            let whole = ReflectedLu::new(c.as_ref(), None);
            let scale = max_abs(&c) * max_abs(&b);
            for transpose in [false, true] {
                let (x, xw) = if transpose {
                    (lu.solve_transpose(&b), whole.solve_transpose(&b))
                } else {
                    (lu.solve(&b), whole.solve(&b))
                };
                let cx = if transpose { c.transpose() * &x } else { &c * &x };
                let res = max_abs(&(&cx - &b)) / scale;
                // 100 n ε: a backward-stable LU's residual grows like n ε ‖C‖‖x‖.
                assert!(
                    res < 100.0 * n as f64 * f64::EPSILON,
                    "n {n} fixed {fixed} transpose {transpose}: residual {res:e}"
                );
                let diff = max_abs(&(&x - &xw)) / max_abs(&xw);
                assert!(
                    diff < 1e3 * f64::EPSILON,
                    "n {n} fixed {fixed} transpose {transpose}: against the whole LU {diff:e}"
                );
            }
        }
    }

    /// The doublet matrix of a symmetric mesh: the split solves its steady problem to
    /// the whole LU's round-off.
    #[test]
    fn the_default_wings_doublet_matrix() {
        let cfg = crate::Config {
            mesh: crate::config::MeshSpec::Custom { chordwise: 8, spanwise: 4 },
            ..crate::Config::default()
        };
        let mesh = crate::geometry::wing::WingSpec::from_config(&cfg).expect("mesh").mesh();
        let m = crate::aero::influence::assemble(&mesh);
        let p = m.z_partners.as_deref().expect("the default wing is symmetric about z = 0");
        assert!(p.iter().enumerate().any(|(k, &j)| j == k), "the tip cap's panels are fixed points");
        let b = Mat::from_fn(mesh.body_panels(), 2, |i, j| if j == 0 { m.source[(i, 0)] } else { (i as f64).sin() });
        let split = ReflectedLu::new(m.doublet.as_ref(), Some(p));
        let whole = ReflectedLu::new(m.doublet.as_ref(), None);
        for transpose in [false, true] {
            let (x, xw) = if transpose {
                (split.solve_transpose(&b), whole.solve_transpose(&b))
            } else {
                (split.solve(&b), whole.solve(&b))
            };
            let diff = max_abs(&(&x - &xw)) / max_abs(&xw);
            // The doublet matrix's condition number is O(10): round-off of the two LUs.
            assert!(diff < 1e-13, "transpose {transpose}: {diff:e}");
        }
    }
}
