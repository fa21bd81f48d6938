//! How many eigenvalues of the wake matrix G lie in an annulus, by the argument principle
//! (docs/method.md §3.3, "The outer path").
//!
//! With x_r = z^{−r} x₀ (every wake row carries row 0's potentials one row downstream
//! a step), G x = z x becomes the n_s × n_s nonlinear eigenproblem
//!
//! ```text
//! T(z) x₀ = 0,    T(z) = z I − Σ_{r=0}^{R−2} F_r z^{−r},
//! ```
//!
//! and for z ≠ 0, det(G − zI) = ± z^{n_W − n_s} det T(z) (the block elimination of
//! [`crate::aero::wake_pencil::ShiftedSolver::solve`]), so G's nonzero eigenvalues are the
//! zeros of det T with their multiplicities. det T is analytic for z ≠ 0, its only pole is
//! at 0, so the number of eigenvalues with r_in < |z| < r_out is the difference of the
//! winding numbers of det T along the two circles. det T(z̄) is the conjugate of det T(z)
//! (the F_r are real): the upper half circle gives half the winding.
//!
//! The winding number is (1/2πi)∮ tr(T⁻¹T′) dz by the trapezoid rule; its even nodes give
//! a second value, and a count is trusted only when both agree with an integer: a circle
//! too near an eigenvalue is refused, not guessed. Cost: N/2 + 1 evaluations of T, T′
//! (O(R n_s²), Horner in 1/z) and n_s × n_s solves a circle, not the dense O((R n_s)³).

use faer::c64;

use crate::aero::wake_pencil::WakePencil;

/// T(z) and T′(z) (row-major, n_s × n_s) in q = 1/z: P(q) = Σ_r F_r q^r and
/// P′(q) = Σ_r r F_r q^{r−1}, so T = z I − P and T′ = I + q² P′ (d/dz = −q² d/dq). The
/// F_r are real, so each term is a real matrix times the complex scalars q^r and
/// r q^{r−1}: four real products an entry, where Horner's rule in complex arithmetic
/// takes sixteen operations, in loops that vectorise.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn t_and_derivative(f: &[Vec<f64>], ns: usize, z: c64) -> (Vec<c64>, Vec<c64>) {
    let q = c64::new(1.0, 0.0) / z;
    let nn = ns * ns;
    let (mut p_re, mut p_im, mut d_re, mut d_im) = (vec![0.0; nn], vec![0.0; nn], vec![0.0; nn], vec![0.0; nn]);
    // q^r and r q^{r−1} at the r-th block.
    let (mut power, mut slope) = (c64::new(1.0, 0.0), c64::new(0.0, 0.0));
    for (r, fr) in f.iter().enumerate() {
        let (a, b, c, d) = (power.re, power.im, slope.re, slope.im);
        let sums = p_re.iter_mut().zip(&mut p_im).zip(d_re.iter_mut().zip(&mut d_im));
        for (((pr, pi), (dr, di)), &v) in sums.zip(fr) {
            *pr += v * a;
            *pi += v * b;
            *dr += v * c;
            *di += v * d;
        }
        slope = power * (r + 1) as f64;
        power *= q;
    }
    let q2 = q * q;
    let mut p = Vec::with_capacity(nn);
    let mut dp = Vec::with_capacity(nn);
    for k in 0..nn {
        let diagonal = k % (ns + 1) == 0;
        p.push(if diagonal { z } else { c64::new(0.0, 0.0) } - c64::new(p_re[k], p_im[k]));
        dp.push(q2 * c64::new(d_re[k], d_im[k]) + if diagonal { 1.0 } else { 0.0 });
    }
    (p, dp)
}

/// tr(A⁻¹ B) for small complex matrices (row-major) by Gaussian elimination with partial
/// pivoting; None when A is singular to working precision. Sizes are `cabs1`
/// (|re| + |im|, what LAPACK's `izamax` pivots by): only comparisons need them, and a
/// `hypot` for each entry is slow in wasm (musl's).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn trace_of_solve(mut a: Vec<c64>, mut b: Vec<c64>, n: usize) -> Option<c64> {
    let size = crate::linalg::cabs1;
    let scale = a.iter().map(|&v| size(v)).fold(0.0, f64::max);
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| size(a[i * n + k]).total_cmp(&size(a[j * n + k])))?;
        // Written so that a NaN pivot counts as singular.
        let regular = size(a[p * n + k]) > 1e-14 * scale;
        if !regular {
            return None;
        }
        if p != k {
            for j in 0..n {
                a.swap(p * n + j, k * n + j);
                b.swap(p * n + j, k * n + j);
            }
        }
        let d = c64::new(1.0, 0.0) / a[k * n + k];
        for i in k + 1..n {
            let m = a[i * n + k] * d;
            for j in k + 1..n {
                let v = a[k * n + j];
                a[i * n + j] -= m * v;
            }
            for j in 0..n {
                let v = b[k * n + j];
                b[i * n + j] -= m * v;
            }
        }
    }
    // Back substitution for the diagonal entries X_jj only needs column j of X.
    let mut trace = c64::new(0.0, 0.0);
    let mut x = vec![c64::new(0.0, 0.0); n];
    for j in 0..n {
        for i in (0..n).rev() {
            let mut v = b[i * n + j];
            for k in i + 1..n {
                v -= a[i * n + k] * x[k];
            }
            x[i] = v / a[i * n + i];
        }
        trace += x[j];
    }
    trace.is_finite().then_some(trace)
}

/// The F_r of the pencil, row-major.
fn blocks(pencil: &WakePencil) -> Vec<Vec<f64>> {
    let ns = pencil.strips();
    (0..pencil.rows())
        .filter_map(|r| pencil.f(r))
        .map(|fr| {
            let mut v = vec![0.0; ns * ns];
            for i in 0..ns {
                for j in 0..ns {
                    v[i * ns + j] = fr[(i, j)];
                }
            }
            v
        })
        .collect()
}

/// Largest difference from an integer, and between the N- and N/2-node values, of a
/// winding number that is trusted.
const WINDING_TOLERANCE: f64 = 1e-3;

/// The winding number of det T along |z| = radius, (1/2πi) ∮ tr(T⁻¹ T′) dz by the
/// trapezoid rule on N nodes (geometric convergence, with the ratio of the radius to
/// the nearest eigenvalue's modulus); None when the N/2-node value disagrees or either
/// is not near an integer (an eigenvalue near the circle), or T is singular at a node.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn winding(f: &[Vec<f64>], ns: usize, radius: f64, nodes: usize) -> Option<i64> {
    let (mut full, mut half) = (0.0, 0.0);
    for j in 0..=nodes / 2 {
        let theta = 2.0 * std::f64::consts::PI * j as f64 / nodes as f64;
        let z = c64::from_polar(radius, theta);
        let (t, dt) = t_and_derivative(f, ns, z);
        // dz/(2πi) = z dθ/(2π); a node off the real axis stands for its conjugate too.
        let g = (trace_of_solve(t, dt, ns)? * z).re;
        let pair = if j == 0 || 2 * j == nodes { 1.0 } else { 2.0 };
        full += pair * g / nodes as f64;
        if j % 2 == 0 {
            half += 2.0 * pair * g / nodes as f64;
        }
    }
    let rounded = full.round();
    let trusted = (full - rounded).abs() < WINDING_TOLERANCE && (full - half).abs() < WINDING_TOLERANCE;
    trusted.then_some(rounded as i64)
}

/// Node counts tried on the outer circle, in turn, until its winding number is trusted.
const OUTER_NODES: [usize; 3] = [128, 256, 512];

/// Nodes on an inner circle: enough for a gap between rings of eigenvalues whose moduli
/// differ by 15 % (the default wing's: 0.561 and 0.646) with the circle anywhere in
/// the middle two thirds of it (an error ≈ 0.97^512 ≈ 1e-7 of the winding number).
const INNER_NODES: usize = 512;

/// The number of eigenvalues of G (with multiplicity) with |z| between the first of
/// `inners` whose circle the count trusts and `outer`, with that radius; None when the
/// outer circle or every inner one passes too near an eigenvalue.
pub(crate) fn count_in_annulus(pencil: &WakePencil, inners: &[f64], outer: f64) -> Option<(f64, usize)> {
    let f = blocks(pencil);
    let ns = pencil.strips();
    // The nodes' loops compiled for the CPU's widest lanes (crate::simd: the same doubles).
    crate::simd::widest(
        #[inline(always)]
        || {
            // Plain loops: an adaptor's closure would not be inlined into the widened code.
            let mut out = None;
            for &nodes in &OUTER_NODES {
                out = winding(&f, ns, outer, nodes);
                if out.is_some() {
                    break;
                }
            }
            let out = out?;
            for &r in inners {
                if let Some(inside) = winding(&f, ns, r, INNER_NODES) {
                    if let Ok(c) = usize::try_from(out - inside) {
                        return Some((r, c));
                    }
                }
            }
            None
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// T and T′ against Horner's rule in complex arithmetic (an
    /// independent evaluation order), for 40 blocks of 3 × 3 with fixed pseudo-random
    /// entries in [−1, 1], at |z| 0.44 (the smallest inner circle: terms up to 1e14
    /// times T's, so the scale is the largest term's), 0.8 and 1: relative to that
    /// scale, 1e-14 for T and 40 times that for T′ (each sum of 40 terms rounds at about
    /// 40 ulps, T′'s terms carry r ≤ 40 too; measured 1.3e-16 and 2.1e-15).
    #[test]
    fn t_and_its_derivative_are_horners() {
        let (ns, rows) = (3, 40usize);
        let mut seed = 0x7a11_u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let f: Vec<Vec<f64>> = (0..rows).map(|_| (0..ns * ns).map(|_| next()).collect()).collect();
        for z in [c64::from_polar(0.44, 0.3), c64::from_polar(0.8, 2.0), c64::new(1.0, 0.0)] {
            let q = c64::new(1.0, 0.0) / z;
            let (mut p, mut dp) = (vec![c64::new(0.0, 0.0); ns * ns], vec![c64::new(0.0, 0.0); ns * ns]);
            for fr in f.iter().rev() {
                for k in 0..ns * ns {
                    dp[k] = dp[k] * q + p[k];
                    p[k] = p[k] * q + fr[k];
                }
            }
            let scale = q.norm().powi(rows as i32) * rows as f64;
            let (t, dt) = t_and_derivative(&f, ns, z);
            let mut worst = (0.0f64, 0.0f64);
            for k in 0..ns * ns {
                let diagonal = if k % (ns + 1) == 0 { 1.0 } else { 0.0 };
                let (t_ref, dt_ref) = (z * diagonal - p[k], q * q * dp[k] + diagonal);
                worst = (worst.0.max((t[k] - t_ref).norm() / scale), worst.1.max((dt[k] - dt_ref).norm() / scale));
                assert!((t[k] - t_ref).norm() <= 1e-14 * scale, "T at {z}: {} vs {t_ref}", t[k]);
                assert!((dt[k] - dt_ref).norm() <= 1e-14 * scale * rows as f64, "T′ at {z}");
            }
            println!("T, T′ at {z}: {:.1e}, {:.1e} of the scale", worst.0, worst.1);
        }
    }

    #[test]
    fn trace_of_solve_of_a_known_pair() {
        // A = [[1, 2i], [3, 4]], A⁻¹ = [[4, −2i], [−3, 1]]/(4 − 6i); B = [[1, 1], [0, 2]]:
        // tr(A⁻¹B) = (4 − 1)/(4 − 6i).
        let a = vec![c64::new(1.0, 0.0), c64::new(0.0, 2.0), c64::new(3.0, 0.0), c64::new(4.0, 0.0)];
        let b = vec![c64::new(1.0, 0.0), c64::new(1.0, 0.0), c64::new(0.0, 0.0), c64::new(2.0, 0.0)];
        let tr = trace_of_solve(a, b, 2).unwrap();
        let expected = c64::new(3.0, 0.0) / c64::new(4.0, -6.0);
        assert!((tr - expected).norm() < 1e-14, "{tr}");
    }

    #[test]
    fn the_count_is_the_dense_solvers() {
        // The default wing: the annulus counts against the dense eigenvalues' moduli, for
        // inner circles in the gaps between the rings of eigenvalues (0.62 and 0.58 between
        // the second ring, |z| ≥ 0.646, and the third, ≤ 0.561; 0.44 above the cluster at
        // 0.40) and one (0.55) that passes through the third ring, which must be refused
        // or right.
        let case =
            crate::case::Case::of_purpose(&crate::config::Config::default(), crate::case::Purpose::Aero).unwrap();
        let mesh = case.wing().mesh();
        let m = crate::aero::influence::assemble(&mesh);
        let st = crate::aero::steady::SteadySolver::new(&mesh, &m).unwrap();
        let p = WakePencil::new(&st, &m.wake, mesh.wake_rows);
        let dense = crate::aero::modes::dense_eigenvalues(&p).unwrap();
        for inner in [0.62, 0.58, 0.55, 0.44] {
            let expected = dense.iter().filter(|v| v.norm() > inner).count();
            match count_in_annulus(&p, &[inner], 1.0) {
                Some((_, c)) => assert_eq!(c, expected, "inner {inner}"),
                None => assert_eq!(inner, 0.55, "a count refused for a circle in a gap"),
            }
        }
    }
}
