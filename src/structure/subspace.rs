//! The lowest eigenpairs of a banded symmetric-definite pencil K v = λ M v by subspace
//! iteration (Bathe & Wilson 1972; Bathe, *Finite Element Procedures*, §11.6), for the
//! beam's modes (docs/method.md §3.1).
//!
//! Contract: given symmetric K (positive definite) and M (positive definite), both with
//! half-bandwidth w ≪ n, [`lowest`] returns the `count` smallest eigenvalues in
//! ascending order and their eigenvectors normalised to vᵀ M v = 1, each with a relative
//! residual ‖K v − λ M v‖ / (λ ‖M v‖) below [`TOLERANCE`]; or `None` when the iteration
//! does not get there (K not definite, too many wanted for the size, or no convergence
//! within [`MAX_ITERATIONS`]), and the caller uses the dense solver.
//!
//! Why: the beam's 3 n_e = 150 degrees of freedom by default would need a dense
//! reduction L⁻¹ K L⁻ᵀ and a full symmetric eigendecomposition (O(n³)) for
//! the four modes the model keeps. Here each step is one banded solve K Y = M X
//! (O(n w p)) and a Rayleigh–Ritz projection onto the p = max(2 count, count + 8)
//! columns; the i-th vector converges by the factor λ_i/λ_{p+1} a step, which for a
//! beam's quadratically spreading bending frequencies is small.

use faer::{Mat, Side};

/// Largest backward error of an accepted eigenpair (about 100 ε).
pub const TOLERANCE: f64 = 2e-14;
/// Relative change of a wanted Ritz value between two steps below which it stands still.
/// Once converged the values jitter by round-off of the Rayleigh–Ritz step: up to 300 ε
/// for the default beam's second mode at x_α = 0.11, whose backward errors are 1e-17
/// from the 7th step on while a 16 ε test would wait until the 43rd: a live step's time
/// spent on steps that change nothing.
pub const STILL: f64 = 1024.0 * f64::EPSILON;
/// Most subspace steps before giving up to the dense solver.
pub const MAX_ITERATIONS: usize = 200;

/// A symmetric band matrix: row i holds the entries j ∈ [i − w, i + w] (zero-padded
/// outside the matrix), contiguous, so the products below read memory in order.
struct Band {
    n: usize,
    w: usize,
    rows: Vec<f64>,
}

impl Band {
    /// The band of `a` if its half-bandwidth is at most `max_w`.
    fn of(a: &Mat<f64>, max_w: usize) -> Option<Band> {
        let n = a.nrows();
        let w = (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .filter(|&(i, j)| a[(i, j)] != 0.0)
            .map(|(i, j)| i.abs_diff(j))
            .max()
            .unwrap_or(0);
        if w > max_w {
            return None;
        }
        let width = 2 * w + 1;
        let mut rows = vec![0.0; n * width];
        for i in 0..n {
            for j in i.saturating_sub(w)..(i + w + 1).min(n) {
                rows[i * width + j + w - i] = 0.5 * (a[(i, j)] + a[(j, i)]);
            }
        }
        Some(Band { n, w, rows })
    }

    fn get(&self, i: usize, j: usize) -> f64 {
        self.rows[i * (2 * self.w + 1) + j + self.w - i]
    }

    /// y = A x.
    fn mul(&self, x: &[f64], y: &mut [f64]) {
        let (n, w) = (self.n, self.w);
        for i in 0..n {
            let lo = i.saturating_sub(w);
            let row = &self.rows[i * (2 * w + 1) + lo + w - i..];
            y[i] = x[lo..(i + w + 1).min(n)].iter().zip(row).map(|(a, b)| a * b).sum();
        }
    }

    /// The largest row sum of |A| (the ∞-norm).
    fn norm(&self) -> f64 {
        self.rows.chunks(2 * self.w + 1).map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max)
    }
}

/// The lower Cholesky factor of a positive-definite band matrix: row i holds
/// L_ik for k ∈ [i − w, i].
struct BandCholesky {
    n: usize,
    w: usize,
    rows: Vec<f64>,
}

impl BandCholesky {
    /// `None` if a pivot is not positive (A not definite).
    fn new(a: &Band) -> Option<Self> {
        let (n, w) = (a.n, a.w);
        let mut rows = vec![0.0; n * (w + 1)];
        let at = |rows: &[f64], i: usize, k: usize| rows[i * (w + 1) + k + w - i];
        for i in 0..n {
            let lo = i.saturating_sub(w);
            for j in lo..=i {
                let s: f64 = (lo.max(j.saturating_sub(w))..j).map(|k| at(&rows, i, k) * at(&rows, j, k)).sum();
                let v = a.get(i, j) - s;
                let value = if j == i {
                    if !(v > 0.0 && v.is_finite()) {
                        return None;
                    }
                    v.sqrt()
                } else {
                    v / at(&rows, j, j)
                };
                rows[i * (w + 1) + j + w - i] = value;
            }
        }
        Some(BandCholesky { n, w, rows })
    }

    /// Solves L Lᵀ x = b in place.
    fn solve(&self, b: &mut [f64]) {
        let (n, w) = (self.n, self.w);
        let at = |i: usize, k: usize| self.rows[i * (w + 1) + k + w - i];
        for i in 0..n {
            let s: f64 = (i.saturating_sub(w)..i).map(|k| at(i, k) * b[k]).sum();
            b[i] = (b[i] - s) / at(i, i);
        }
        for i in (0..n).rev() {
            let s: f64 = (i + 1..(i + w + 1).min(n)).map(|k| at(k, i) * b[k]).sum();
            b[i] = (b[i] - s) / at(i, i);
        }
    }
}

/// Deterministic start vectors in [−0.5, 0.5) (xorshift, fixed seed): the same modes on
/// every run and in every build. Column c is `x[c]`.
fn start(n: usize, p: usize) -> Vec<Vec<f64>> {
    crate::seeded::uniform(n * p, 0x9E37_79B9_7F4A_7C15).chunks(n).map(<[f64]>::to_vec).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The Ritz pairs of (K, M) on the columns of Y = K⁻¹ M X: ascending values, vectors
/// Y Φ with Φᵀ (Yᵀ M Y) Φ = I. The projected stiffness is Yᵀ K Y = Yᵀ (M X), never a
/// product with K: that keeps the small eigenvalues accurate relative to themselves
/// (K Y would carry a round-off of ε ‖K‖, which is 1e-8 of the first beam mode).
/// `None` if Yᵀ M Y is not definite (the columns lost independence).
fn rayleigh_ritz(m: &Band, y: &[Vec<f64>], mx: &[Vec<f64>]) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
    let (n, p) = (m.n, y.len());
    let mut my = vec![0.0; n];
    let mut kr = Mat::<f64>::zeros(p, p);
    let mut mr = Mat::<f64>::zeros(p, p);
    for j in 0..p {
        m.mul(&y[j], &mut my);
        // Each pair once (i ≤ j), both triangles set: symmetric by construction.
        for i in 0..=j {
            let k_ij = 0.5 * (dot(&y[i], &mx[j]) + dot(&y[j], &mx[i]));
            let m_ij = dot(&y[i], &my);
            kr[(i, j)] = k_ij;
            kr[(j, i)] = k_ij;
            mr[(i, j)] = m_ij;
            mr[(j, i)] = m_ij;
        }
    }
    // Mr = R Rᵀ; (R⁻¹ Kr R⁻ᵀ) u = λ u; Φ = R⁻ᵀ u.
    let r = mr.llt(Side::Lower).ok()?.L().to_owned();
    let mut rinv = Mat::<f64>::identity(p, p);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(r.as_ref(), rinv.as_mut(), faer::Par::Seq);
    let a = &rinv * &kr * rinv.transpose();
    let a = Mat::from_fn(p, p, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eig = a.self_adjoint_eigen(Side::Lower).ok()?;
    let values: Vec<f64> = eig.S().column_vector().iter().copied().collect();
    let phi = rinv.transpose() * eig.U();
    // X = Y Φ, column by column as sums of Y's contiguous columns.
    let vectors = (0..p)
        .map(|c| {
            let mut x = vec![0.0; n];
            for (j, yj) in y.iter().enumerate() {
                let f = phi[(j, c)];
                x.iter_mut().zip(yj).for_each(|(xi, yi)| *xi += f * yi);
            }
            x
        })
        .collect();
    Some((values, vectors))
}

/// The `count` lowest eigenpairs of K v = λ M v (module docs): (values, vectors as the
/// columns of an n × count matrix), or `None` for the dense solver.
pub fn lowest(k: &Mat<f64>, m: &Mat<f64>, count: usize) -> Option<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let p = (2 * count).max(count + 8);
    // The subspace pays only when it is a small part of the space and the band narrow.
    if count == 0 || 4 * p > n {
        return None;
    }
    let (kb, mb) = (Band::of(k, n / 8)?, Band::of(m, n / 8)?);
    let l = BandCholesky::new(&kb)?;
    let mut x = start(n, p);
    let mut previous: Option<Vec<f64>> = None;
    for _ in 0..MAX_ITERATIONS {
        // Y = K⁻¹ M X, then the Ritz vectors of the pencil on Y.
        let mut mx = vec![vec![0.0; n]; p];
        let mut y = Vec::with_capacity(p);
        for c in 0..p {
            mb.mul(&x[c], &mut mx[c]);
            let mut col = mx[c].clone();
            l.solve(&mut col);
            y.push(col);
        }
        let (values, vectors) = rayleigh_ritz(&mb, &y, &mx)?;
        x = vectors;
        // Converged when the wanted Ritz values stand still (to round-off: they converge
        // from above, as the squares of the vectors' errors) and each pair's backward
        // error is round-off.
        let still = previous
            .as_ref()
            .is_some_and(|before| (0..count).all(|c| (before[c] - values[c]).abs() <= STILL * values[c].abs()));
        if still && (0..count).all(|c| backward_error(&kb, &mb, values[c], &x[c]) < TOLERANCE) {
            let out = Mat::from_fn(n, count, |i, c| x[c][i]);
            return Some((values[..count].to_vec(), out));
        }
        previous = Some(values);
    }
    None
}

/// The backward error of v as an eigenvector: ‖K v − λ M v‖ / ((‖K‖ + |λ| ‖M‖) ‖v‖)
/// (∞-norms of the matrices). A backward-stable dense solver reaches a small multiple
/// of ε; so does the subspace iteration once converged.
fn backward_error(k: &Band, m: &Band, lambda: f64, v: &[f64]) -> f64 {
    let n = v.len();
    let (mut kv, mut mv) = (vec![0.0; n], vec![0.0; n]);
    k.mul(v, &mut kv);
    m.mul(v, &mut mv);
    let r: f64 = kv.iter().zip(&mv).map(|(a, b)| (a - lambda * b).powi(2)).sum::<f64>().sqrt();
    let nv = dot(v, v).sqrt();
    r / ((k.norm() + lambda.abs() * m.norm()) * nv).max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fixed–free string of n elements: K = tridiag(−1, 2, −1) with the last
    /// diagonal 1, M = I. Its eigenvalues are 4 sin²((2j − 1)π / (2(2n + 1)))
    /// exactly, j = 1 … n.
    #[test]
    fn a_string_gives_its_analytic_eigenvalues() {
        let n = 120;
        let k = Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
            0 if i == n - 1 => 1.0,
            0 => 2.0,
            1 => -1.0,
            _ => 0.0,
        });
        let m = Mat::<f64>::identity(n, n);
        let (values, vectors) = lowest(&k, &m, 5).expect("converges");
        for (j, v) in values.iter().enumerate() {
            let exact = 4.0 * ((2 * j + 1) as f64 * std::f64::consts::PI / (2.0 * (2 * n + 1) as f64)).sin().powi(2);
            // Round-off of the banded solves grows with the condition of K (~n²): 1e-11
            // relative is 100 times the observed error.
            assert!((v - exact).abs() < 1e-11 * exact, "λ_{j} = {v} against {exact}");
        }
        // M-orthonormal.
        let g = vectors.transpose() * &m * &vectors;
        for i in 0..5 {
            for j in 0..5 {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((g[(i, j)] - want).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn too_many_wanted_or_a_singular_k_goes_dense() {
        let n = 20;
        let k = Mat::from_fn(n, n, |i, j| {
            if i == j {
                2.0
            } else if i.abs_diff(j) == 1 {
                -1.0
            } else {
                0.0
            }
        });
        let m = Mat::<f64>::identity(n, n);
        assert!(lowest(&k, &m, 10).is_none());
        let zero = Mat::<f64>::zeros(80, 80);
        assert!(lowest(&zero, &Mat::<f64>::identity(80, 80), 2).is_none());
    }

    /// The beam's own matrices (the default wing's, and a tapered swept one with its
    /// beam taper): the same lowest modes as the dense solver, within the dense solver's
    /// own error. That solver is backward stable for L⁻¹ K L⁻ᵀ, so its ω²_c carries an
    /// error of order ε ω²_max (ω²_max the pencil's largest eigenvalue): relative
    /// ε ω²_max/ω²_c, about 1e-8 for the first mode of 50 elements. The shift-invert
    /// iteration is accurate relative to ω²_c itself, so the bound is the dense one's
    /// (with a factor 100 for the constants); shapes to the same relative bound over
    /// the gap to the nearest other mode.
    #[test]
    fn the_beam_modes_equal_the_dense_solver_s_within_its_error() {
        use crate::config::Config;
        let tapered = Config {
            taper_ratio: 0.5,
            sweep_deg: 30.0,
            beam_taper: crate::config::BeamTaper { ei: 0.3, gj: 0.4, mass: 0.5, inertia: 0.25 },
            ..Config::default()
        };
        for cfg in [Config::default(), tapered] {
            let beam = crate::structure::Beam::of_config(&cfg, crate::geometry::CHORD);
            let (m, k) = beam.matrices();
            let (n, count) = (m.nrows(), cfg.struct_modes);
            let (fast, x) = lowest(&k, &m, count).expect("converges");
            let (all, y) = crate::structure::beam::dense_modes(&m, &k, n).unwrap();
            let top = all[n - 1];
            for c in 0..count {
                let bound = 100.0 * f64::EPSILON * top;
                assert!((fast[c] - all[c]).abs() < bound, "ω²_{c}: {} against {} (bound {bound:e})", fast[c], all[c]);
                let gap = (0..n).filter(|&j| j != c).map(|j| (all[j] - all[c]).abs()).fold(f64::INFINITY, f64::min);
                let size = (0..n).map(|i| y[(i, c)].abs()).fold(0.0, f64::max);
                let sign = (0..n).map(|i| x[(i, c)] * y[(i, c)]).sum::<f64>().signum();
                let worst = (0..n).map(|i| (sign * x[(i, c)] - y[(i, c)]).abs()).fold(0.0, f64::max);
                assert!(worst < bound / gap * size, "mode {c}: shapes differ by {worst:e} of {size:e}");
            }
        }
    }
}
