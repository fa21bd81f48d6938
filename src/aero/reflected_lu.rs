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
//!
//! **Odd right-hand sides.** Every modal downwash of a symmetric wing is odd (a plunge or
//! a twist moves the upper and the lower surface alike while their normals' z flip, so
//! n₀·e_r and x̂·(e_θ × n₀) change sign), and so are the wake's columns (D_{īw} = −D_iw),
//! the Kutta rows (upper minus lower) and everything built from them: the lifting
//! problem lives in the odd half. [`ReflectedLu::solve_odd`] solves only O for such b
//! (a quarter of a whole solve's work, half of [`ReflectedLu::solve`]'s), and
//! [`OddBlock`] multiplies an odd b by a matrix with the same reflection through its
//! odd block alone (n²/4 multiply–adds instead of n², e.g. B_σ w for the coupling's
//! downwash, [`crate::aero::steady::SteadySolver::apply_t_odd`]). Their results are
//! exactly odd (x_k̄ = −x_k, zero at the fixed points); what b has of an even part, the
//! round-off of a mesh mirrored to a few ulps, is dropped.

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, MatRef};

/// A⁻¹ b, or A⁻ᵀ b when `transpose`, from A's LU.
fn lu_solve(lu: &PartialPivLu<f64>, b: &Mat<f64>, transpose: bool) -> Mat<f64> {
    if transpose {
        lu.solve_transpose(b)
    } else {
        lu.solve(b)
    }
}

/// The pairs (k, k̄), k < k̄, and the fixed points (p[f] = f) of a reflection p.
#[derive(Debug, Clone)]
struct Reflection {
    pairs: Vec<(usize, usize)>,
    fixed: Vec<usize>,
}

impl Reflection {
    fn of(p: &[usize]) -> Self {
        let n = p.len();
        Reflection {
            pairs: (0..n).filter(|&k| k < p[k]).map(|k| (k, p[k])).collect(),
            fixed: (0..n).filter(|&k| k == p[k]).collect(),
        }
    }

    fn len(&self) -> usize {
        2 * self.pairs.len() + self.fixed.len()
    }

    /// The odd block of a matrix A with this reflection (A[p i, p k] = A[i, k]):
    /// O[r, s] = A[k_r, l_s] − A[k_r, l̄_s] (module docs).
    fn odd_block(&self, a: MatRef<'_, f64>) -> Mat<f64> {
        let np = self.pairs.len();
        Mat::from_fn(np, np, |r, s| {
            let (k, (l, lbar)) = (self.pairs[r].0, self.pairs[s]);
            a[(k, l)] - a[(k, lbar)]
        })
    }

    /// The odd part of the columns of b on the pairs, ½(b_k − b_k̄) (n_p × m); for an odd
    /// b (checked in debug builds, to a margin over a mirrored mesh's round-off) it is
    /// b_k exactly.
    fn odd_half(&self, b: &Mat<f64>) -> Mat<f64> {
        assert_eq!(b.nrows(), self.len(), "right-hand sides of the wrong length");
        debug_assert!(self.is_odd(b), "an odd right-hand side");
        self.half_difference(b)
    }

    /// ½(b_k − b_k̄) on the pairs (n_p × m), for any b: its odd part.
    fn half_difference(&self, b: &Mat<f64>) -> Mat<f64> {
        Mat::from_fn(self.pairs.len(), b.ncols(), |r, j| {
            let (k, kbar) = self.pairs[r];
            0.5 * (b[(k, j)] - b[(kbar, j)])
        })
    }

    /// b_k̄ = −b_k and b_f = 0 to 1e-9 of b's largest entry.
    fn is_odd(&self, b: &Mat<f64>) -> bool {
        let scale = (0..b.ncols())
            .flat_map(|j| (0..b.nrows()).map(move |i| (i, j)))
            .map(|(i, j)| b[(i, j)].abs())
            .fold(0.0, f64::max);
        let tol = 1e-9 * scale;
        (0..b.ncols()).all(|j| {
            self.pairs.iter().all(|&(k, kbar)| (b[(k, j)] + b[(kbar, j)]).abs() <= tol)
                && self.fixed.iter().all(|&f| b[(f, j)].abs() <= tol)
        })
    }

    /// The odd vectors with the values `o` (n_p × m) on the pairs' first members.
    fn odd_full(&self, o: &Mat<f64>) -> Mat<f64> {
        let mut x = Mat::zeros(self.len(), o.ncols());
        for j in 0..o.ncols() {
            for (r, &(k, kbar)) in self.pairs.iter().enumerate() {
                x[(k, j)] = o[(r, j)];
                x[(kbar, j)] = -o[(r, j)];
            }
        }
        x
    }
}

/// A b and Aᵀ b for odd b (module docs), A a matrix with the z-reflection of a
/// [`ReflectedLu`], through its odd block alone.
#[derive(Debug)]
pub struct OddBlock {
    reflection: Reflection,
    /// The odd block O (n_p × n_p).
    block: Mat<f64>,
}

impl OddBlock {
    /// A b for the odd columns of b (n × m): exactly odd.
    pub fn mul(&self, b: &Mat<f64>) -> Mat<f64> {
        let r = &self.reflection;
        r.odd_full(&(&self.block * r.odd_half(b)))
    }

    /// Aᵀ b for the odd columns of b: (Aᵀ b)_l = Σ_k (A[k, l] − A[k̄, l]) b_k over the
    /// pairs, and A[k̄, l] = A[k, l̄]: Oᵀ on the pairs.
    pub fn mul_transpose(&self, b: &Mat<f64>) -> Mat<f64> {
        let r = &self.reflection;
        r.odd_full(&(self.block.transpose() * r.odd_half(b)))
    }
}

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
    /// The reflection's pairs and fixed points, and the LUs of the even block E (the
    /// pairs' unknowns first, then the fixed points') and of the odd block O (`None`
    /// without pairs).
    Reflected { reflection: Reflection, even: PartialPivLu<f64>, odd: Option<PartialPivLu<f64>> },
}

impl ReflectedLu {
    /// Factorises `c`; `partners` is the reflection p (its symmetry is the caller's
    /// promise, checked in debug builds), `None` for none.
    pub fn new(c: MatRef<'_, f64>, partners: Option<&[usize]>) -> Self {
        let n = c.nrows();
        let Some(p) = partners.filter(|p| p.len() == n && n > 0) else {
            return ReflectedLu { n, split: Split::Whole(c.partial_piv_lu()) };
        };
        debug_assert!((0..n).all(|k| p[p[k]] == k));
        let reflection = Reflection::of(p);
        let (pairs, fixed) = (&reflection.pairs, &reflection.fixed);
        debug_assert!((0..n).all(|i| (0..n).all(|k| c[(p[i], p[k])] == c[(i, k)])));
        let (np, nf) = (pairs.len(), fixed.len());
        // Row (or column) r of the even block: pair r, or fixed point r − n_p.
        let rep = |r: usize| if r < np { pairs[r].0 } else { fixed[r - np] };
        let even = || {
            Mat::from_fn(np + nf, np + nf, |r, s| {
                let i = rep(r);
                if s < np {
                    let (l, lbar) = pairs[s];
                    c[(i, l)] + c[(i, lbar)]
                } else {
                    c[(i, fixed[s - np])]
                }
            })
            .partial_piv_lu()
        };
        let odd = || (np > 0).then(|| reflection.odd_block(c).partial_piv_lu());
        // The two blocks are independent: on two cores where there are threads.
        let (even, odd) = crate::parallel::join(even, odd);
        ReflectedLu { n, split: Split::Reflected { even, odd, reflection } }
    }

    /// The odd block of `a`, a matrix with C's reflection (A[p i, p k] = A[i, k]), for
    /// products with odd vectors; `None` when C has no reflection.
    pub fn odd_block_of(&self, a: MatRef<'_, f64>) -> Option<OddBlock> {
        match &self.split {
            Split::Whole(_) => None,
            Split::Reflected { reflection, .. } => {
                Some(OddBlock { block: reflection.odd_block(a), reflection: reflection.clone() })
            }
        }
    }

    /// C⁻¹ B for odd columns of B (module docs): the odd block's solve alone; exactly odd.
    pub fn solve_odd(&self, b: &Mat<f64>) -> Mat<f64> {
        self.apply_odd(b, false)
    }

    /// C⁻ᵀ B for odd columns of B (Cᵀ's odd block is Oᵀ).
    pub fn solve_odd_transpose(&self, b: &Mat<f64>) -> Mat<f64> {
        self.apply_odd(b, true)
    }

    fn apply_odd(&self, b: &Mat<f64>, transpose: bool) -> Mat<f64> {
        match &self.split {
            Split::Whole(lu) => lu_solve(lu, b, transpose),
            Split::Reflected { reflection, odd: None, .. } => Mat::zeros(reflection.len(), b.ncols()),
            Split::Reflected { reflection, odd: Some(lu), .. } => {
                reflection.odd_full(&lu_solve(lu, &reflection.odd_half(b), transpose))
            }
        }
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
        let (reflection, even, odd) = match &self.split {
            Split::Whole(lu) => return lu_solve(lu, b, transpose),
            Split::Reflected { reflection, even, odd } => (reflection, even, odd),
        };
        let (pairs, fixed) = (&reflection.pairs, &reflection.fixed);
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
        let ae = lu_solve(even, &re, transpose);
        let ao = odd.as_ref().map(|lu| lu_solve(lu, &reflection.half_difference(b), transpose));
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

    /// Odd columns (b_k̄ = −b_k, zero at the fixed points) of n × m, from fixed seeds.
    fn odd(p: &[usize], m: usize, seed: u64) -> Mat<f64> {
        let r = crate::seeded::uniform(p.len() * m, seed);
        Mat::from_fn(p.len(), m, |i, j| match i.cmp(&p[i]) {
            std::cmp::Ordering::Less => r[i * m + j] - 0.5,
            std::cmp::Ordering::Greater => 0.5 - r[p[i] * m + j],
            std::cmp::Ordering::Equal => 0.0,
        })
    }

    /// For odd right-hand sides the odd block alone gives the whole answer: the odd
    /// solves equal the split's full solves, and the odd block's products A b and Aᵀ b
    /// the whole matrix's, to round-off (1e3 ε of the largest entry: the same
    /// operations in another order; fixed seeds), and every result is exactly odd.
    #[test]
    fn odd_right_hand_sides_need_the_odd_block_alone() {
        for (n, fixed) in [(61, 3), (40, 0), (7, 7)] {
            let p = involution(n, fixed);
            let c = reflected(&p, 3 + n as u64);
            let a = reflected(&p, 5 + n as u64);
            let b = odd(&p, 3, 13);
            let lu = ReflectedLu::new(c.as_ref(), Some(&p));
            let block = lu.odd_block_of(a.as_ref()).expect("a reflection");
            let cases = [
                ("solve", lu.solve_odd(&b), lu.solve(&b)),
                ("solve_transpose", lu.solve_odd_transpose(&b), lu.solve_transpose(&b)),
                ("mul", block.mul(&b), &a * &b),
                ("mul_transpose", block.mul_transpose(&b), a.transpose() * &b),
            ];
            for (what, x, whole) in cases {
                let diff = max_abs(&(&x - &whole)) / max_abs(&whole).max(f64::MIN_POSITIVE);
                assert!(diff < 1e3 * f64::EPSILON, "n {n} fixed {fixed} {what}: {diff:e}");
                let exactly_odd = (0..n).all(|i| (0..3).all(|j| x[(i, j)] == -x[(p[i], j)]));
                assert!(exactly_odd, "n {n} fixed {fixed} {what}: not exactly odd");
            }
        }
    }

    /// Without a reflection the odd paths are the whole matrix's.
    #[test]
    fn without_a_reflection_the_odd_paths_are_the_whole_ones() {
        let p = involution(20, 2);
        let c = reflected(&p, 17);
        let b = odd(&p, 2, 19);
        let lu = ReflectedLu::new(c.as_ref(), None);
        assert_eq!(lu.solve_odd(&b), lu.solve(&b));
        assert_eq!(lu.solve_odd_transpose(&b), lu.solve_transpose(&b));
        assert!(lu.odd_block_of(c.as_ref()).is_none());
    }

    /// The doublet matrix of a symmetric mesh: the split solves its steady problem to
    /// the whole LU's round-off.
    #[test]
    fn the_default_wings_doublet_matrix() {
        let cfg = crate::config::Config {
            mesh: crate::config::MeshSpec::Custom { chordwise: 8, spanwise: 4 },
            ..crate::config::Config::default()
        };
        let mesh = crate::case::Case::of(&cfg).map(|c| c.wing().clone()).expect("mesh").mesh();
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
