//! Aerodynamic eigenmodes (docs/method.md §3.3, Eq. 8).
//!
//! The eigenvalues z of the wake matrix G ([`crate::aero::wake_pencil`]) are the nonzero
//! eigenvalues of A X Z + B X = 0. For a small wake they come from the outer path
//! ([`outer_modes`]: the eigenvalues outside the radius below which no mode can be well
//! conditioned, counted by `aero::contour` and found by an unshifted Arnoldi
//! process) or, when it cannot confirm its set, from a dense eigensolver; for a large one,
//! shift-invert Arnoldi about z = 1 finds the wanted ones (the largest |1/(z − 1)|) with
//! O(R n_s²) solves. Either way each kept eigenvalue is then refined by
//! two-sided inverse iteration, which also gives its right eigenvector γ (the wake part
//! of x) and left eigenvector u of G, normalised so that uᵀγ = 1 (this is Yᵀ A X = I).
//!
//! Selection: the n_a eigenvalues with the smallest |ln z| (≈ |1 − z|), both members of every
//! complex-conjugate pair, none of the z = 0 modes.

use faer::{c64, Mat};

use crate::aero::wake_pencil::WakePencil;
use crate::error::{Error, Result};

/// Largest wake (n_W) for which the eigenvalues come from the dense solver by default
/// (beyond it the dense solver is still used when the Krylov space would be over half
/// of n_W). Shift-invert Arnoldi would be cheaper for the coarse default (n_W = 400),
/// but its Krylov space of 8(n_a + 2) vectors does not reach all the well-conditioned
/// modes there (13 of the 21 at aspect ratio 1, U_F +0.5 %).
pub const DENSE_LIMIT: usize = 1500;

/// How the eigenvalues are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EigenMethod {
    /// Dense eigenvalues of G (O(n_W³)).
    Dense,
    /// Shift-invert Arnoldi about z = 1.
    Arnoldi,
    /// Dense up to [`DENSE_LIMIT`] (or when the Krylov space would exceed n_W/2), Arnoldi beyond.
    Auto,
}

/// One aerodynamic eigenmode of the wake.
#[derive(Debug, Clone)]
pub struct WakeMode {
    /// Eigenvalue z (per time step Δt = δ/U).
    pub z: c64,
    /// Right eigenvector γ of G (wake potentials), ‖γ‖ = 1.
    pub right: Vec<c64>,
    /// Left eigenvector u of G, uᵀγ = 1.
    pub left: Vec<c64>,
    /// ‖Gγ − zγ‖ / ‖γ‖.
    pub residual: f64,
}

/// The selection's distance of a mode from steady flow: |ln z| = |λ| Δt, the mode's
/// continuous-time eigenvalue in units of 1/Δt. Near z = 1 it is the paper's |1 − z|
/// (docs/method.md §3.3); farther out it ranks a strongly damped mode (the cluster of nearly
/// defective modes at |z| ≈ 0.4, ln z ≈ −0.9) behind a weakly damped oscillating one of
/// the same |1 − z|, which is what a response at moderate k needs.
fn distance(z: &c64) -> f64 {
    if z.norm() == 0.0 {
        f64::INFINITY
    } else {
        z.ln().norm()
    }
}

/// All eigenvalues of G by the dense solver.
///
/// G's last block column is zero, G = [[A, 0], [B, 0]] with A the leading
/// (n_W − n_s) × (n_W − n_s) block, so det(G − zI) = (−z)^{n_s} det(A − zI): the eigenvalues
/// are A's and n_s exact zeros. The dense solver runs on A ([`WakePencil::dense_leading`]),
/// (1 − n_s/n_W)³ of the work (7 % less for 40 rows); the zeros are appended.
pub fn dense_eigenvalues(pencil: &WakePencil) -> Result<Vec<c64>> {
    let mut z =
        if pencil.rows() > 1 { crate::linalg::roots::eigenvalues(&pencil.dense_leading())? } else { Vec::new() };
    z.resize(pencil.dim(), c64::new(0.0, 0.0));
    Ok(z)
}

/// The `count` eigenvalues of G nearest z = 1 by shift-invert Arnoldi with a Krylov
/// space of dimension `krylov`.
pub fn arnoldi_eigenvalues(pencil: &WakePencil, count: usize, krylov: usize) -> Result<Vec<c64>> {
    let n = pencil.dim();
    let m = krylov.min(n);
    let solver = pencil.shifted(c64::new(1.0, 0.0));
    let op = |x: &[f64]| -> Vec<f64> {
        let xc: Vec<c64> = x.iter().map(|&v| c64::new(v, 0.0)).collect();
        solver.solve(&xc).into_iter().map(|v| v.re).collect()
    };
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(m + 1);
    let mut h = Mat::<f64>::zeros(m + 1, m);
    let mut v = crate::seeded::uniform(n, 0x9E37_79B9_7F4A_7C15);
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.iter_mut().for_each(|x| *x /= norm);
    basis.push(v);
    let mut dim = m;
    for j in 0..m {
        let mut w = op(&basis[j]);
        // Modified Gram–Schmidt, twice (re-orthogonalisation keeps the basis orthonormal).
        for _ in 0..2 {
            for (i, b) in basis.iter().enumerate() {
                let c: f64 = w.iter().zip(b).map(|(a, b)| a * b).sum();
                h[(i, j)] += c;
                w.iter_mut().zip(b).for_each(|(a, b)| *a -= c * b);
            }
        }
        let beta = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        h[(j + 1, j)] = beta;
        if beta < 1e-14 {
            dim = j + 1; // invariant subspace found
            break;
        }
        w.iter_mut().for_each(|x| *x /= beta);
        basis.push(w);
    }
    let hm = h.submatrix(0, 0, dim, dim).to_owned();
    let theta = crate::linalg::roots::eigenvalues(&hm)?;
    let mut z: Vec<c64> =
        theta.iter().filter(|t| t.norm() > 1e-300).map(|t| c64::new(1.0, 0.0) + c64::new(1.0, 0.0) / t).collect();
    z.sort_by(|a, b| distance(a).total_cmp(&distance(b)));
    z.truncate(count.min(z.len()));
    Ok(z)
}

/// The Ritz values of G's leading block (its last block row and column removed, as in
/// [`dense_eigenvalues`]) from an unshifted Arnoldi process of `krylov` steps started
/// from a seeded vector filtered by G^`filter` ([`start_filter`]; 0: unfiltered), each with
/// its residual estimate |h_{m+1,m}| |y_m| / ‖y‖ (‖G Q y − θ Q y‖ for the Ritz vector Q y).
/// The outer eigenvalues (largest |z|) converge first: the well-conditioned modes.
pub fn outer_ritz(pencil: &WakePencil, krylov: usize, filter: usize) -> Result<Vec<(c64, f64)>> {
    let mut arnoldi = OuterArnoldi::new(pencil, filter, krylov);
    arnoldi.run_to(krylov);
    let (hm, beta) = arnoldi.hessenberg(krylov);
    ritz_pairs(&hm, beta)
}

/// How far below the unit circle's the start vector may push the components of the
/// wanted eigenvectors ([`start_filter`]): 10⁻¹², four digits above round-off.
const START_FILTER_FLOOR: f64 = 1e-12;

/// The power p of the start vector's filter G^p for an annulus of inner radius `inner`
/// with `rows` wake rows: the largest that keeps every eigenvalue of the annulus
/// (|z| > inner) at `START_FILTER_FLOOR` or more of the unit circle's weight,
/// p = ⌊ln 10⁻¹² / ln r_in⌋, and at most 2R. Every eigenvalue inside the inner circle is
/// damped by (|z|/r_in)^p against the annulus's weakest: the cluster of nearly defective
/// modes at |z| ≈ 0.4 by 10⁻⁸ for the default (r_in = 0.58, p = 50), and the z = 0
/// modes (G's nilpotent shift of the wake rows) vanish once p ≥ R. So the Krylov space
/// spends its vectors on the wanted eigenvalues: measured over the default's
/// neighbours (AR 0.5–3, t/c 0.04, the body, sweep, taper, 20 and 60 rows), it reaches
/// the count's eigenvalues with 15–45 vectors beyond the count, against 25–120 from the
/// unfiltered vector; a stronger filter (p = 2R) starves the eigenvalues near the inner
/// circle below round-off and needs more vectors whenever the annulus holds three rings.
pub(crate) fn start_filter(inner: f64, rows: usize) -> usize {
    let p = (START_FILTER_FLOOR.ln() / inner.ln()).floor();
    // inner in (0, 1) gives a positive p; NaN or anything else none.
    if p.is_finite() && p > 0.0 {
        (p as usize).min(2 * rows)
    } else {
        0
    }
}

/// w = A x for the leading block A of G (the wake without its last row): the first block
/// row [F₀ … F_{R−2}] times x, then every row of x moved one row downstream.
fn leading_times(first: &Mat<f64>, x: faer::ColRef<'_, f64>) -> Mat<f64> {
    let (ns, n) = (first.nrows(), x.nrows());
    let mut w = Mat::<f64>::zeros(n, 1);
    let y0 = first * x.as_mat();
    w.subrows_mut(0, ns).copy_from(&y0);
    for i in ns..n {
        w[(i, 0)] = x[i - ns];
    }
    w
}

/// ARPACK's re-orthogonalisation threshold (dnaitr: 0.717 ≈ 1/√2, Daniel, Gragg, Kaufman
/// and Stewart's test).
const DGKS: f64 = 0.717;

/// The unshifted Arnoldi process of [`outer_ritz`] from the seeded vector filtered by
/// G^`filter` ([`start_filter`]), one step at a time. Each step depends only on the
/// steps before it, so the first m are the same doubles however far the process goes:
/// the outer path's retry extends it rather than starting again, and its first steps can
/// run on another core while the count decides how many are needed ([`outer_modes`]).
pub(crate) struct OuterArnoldi {
    /// The first block row [F₀ … F_{R−2}] of G's leading block, n_s × n.
    first: Mat<f64>,
    /// The orthonormal basis, n × (capacity + 1); columns 0..=steps are set.
    q: Mat<f64>,
    /// The Hessenberg matrix, (capacity + 1) × capacity; columns 0..steps are set.
    h: Mat<f64>,
    steps: usize,
    /// An invariant subspace was found (β < 10⁻¹⁴): no further step.
    invariant: bool,
    filter: usize,
}

impl OuterArnoldi {
    /// The start vector, room for `capacity` steps (at most n).
    pub(crate) fn new(pencil: &WakePencil, filter: usize, capacity: usize) -> Self {
        let ns = pencil.strips();
        let n = pencil.dim() - ns;
        let mut first = Mat::<f64>::zeros(ns, n);
        for r in 0..pencil.rows() - 1 {
            if let Some(fr) = pencil.f(r) {
                first.subcols_mut(r * ns, ns).copy_from(fr);
            }
        }
        let capacity = capacity.min(n);
        let mut q = Mat::<f64>::zeros(n, capacity + 1);
        let seed = crate::seeded::uniform(n, 0x9E37_79B9_7F4A_7C15);
        let mut v = Mat::<f64>::from_fn(n, 1, |i, _| seed[i]);
        // Normalised at every step: G^p's norm can under- or overflow for large p.
        for _ in 0..filter {
            v = leading_times(&first, v.col(0));
            let norm = v.norm_l2();
            v /= faer::Scale(norm);
        }
        let norm = v.norm_l2();
        for i in 0..n {
            q[(i, 0)] = v[(i, 0)] / norm;
        }
        let h = Mat::<f64>::zeros(capacity + 1, capacity);
        OuterArnoldi { first, q, h, steps: 0, invariant: false, filter }
    }

    /// Steps taken.
    pub(crate) fn steps(&self) -> usize {
        self.steps
    }

    /// One more step, its room doubled when full (`reserve`); false (and nothing done)
    /// when the process cannot go on: an invariant subspace found, or n steps taken.
    pub(crate) fn step(&mut self) -> bool {
        let j = self.steps;
        let n = self.q.nrows();
        if self.invariant || j >= n {
            return false;
        }
        if j == self.h.ncols() {
            self.reserve(2 * j.max(1));
        }
        let (q, h) = (&mut self.q, &mut self.h);
        // w = G q_j (its leading block's rows: G's last block column is zero).
        let mut w = leading_times(&self.first, q.col(j));
        // Classical Gram–Schmidt with the DGKS test (ARPACK's dnaitr): a second pass only
        // when the first removed more than 1 − 0.717 of w's norm, where cancellation can
        // leave w visibly non-orthogonal to Q; otherwise one pass is as orthogonal as two.
        let mut before = w.norm_l2();
        let mut passes = 0;
        let beta = loop {
            let basis = q.subcols(0, j + 1);
            let c = basis.transpose() * &w;
            w -= basis * &c;
            for i in 0..=j {
                h[(i, j)] += c[(i, 0)];
            }
            let after = w.norm_l2();
            passes += 1;
            if after > DGKS * before || passes == 2 {
                break after;
            }
            before = after;
        };
        h[(j + 1, j)] = beta;
        self.steps += 1;
        if beta < 1e-14 {
            self.invariant = true;
            return true;
        }
        for i in 0..n {
            q[(i, j + 1)] = w[(i, 0)] / beta;
        }
        true
    }

    /// Room for `capacity` steps (at most n): the basis and H copied into larger
    /// matrices (the same column layout, so the same doubles in the steps after).
    pub(crate) fn reserve(&mut self, capacity: usize) {
        let capacity = capacity.min(self.q.nrows());
        if capacity <= self.h.ncols() {
            return;
        }
        let mut q = Mat::<f64>::zeros(self.q.nrows(), capacity + 1);
        q.subcols_mut(0, self.steps + 1).copy_from(self.q.subcols(0, self.steps + 1));
        let mut h = Mat::<f64>::zeros(capacity + 1, capacity);
        h.submatrix_mut(0, 0, self.steps + 1, self.steps).copy_from(self.h.submatrix(0, 0, self.steps + 1, self.steps));
        (self.q, self.h) = (q, h);
    }

    /// Steps until there are `m` (or the process stops).
    pub(crate) fn run_to(&mut self, m: usize) {
        self.reserve(m);
        while self.steps < m && self.step() {}
    }

    /// The square Hessenberg matrix of the first min(m, steps) steps and its last
    /// subdiagonal entry β.
    pub(crate) fn hessenberg(&self, m: usize) -> (Mat<f64>, f64) {
        let d = m.min(self.steps);
        (self.h.submatrix(0, 0, d, d).to_owned(), self.h[(d, d - 1)])
    }
}

/// The eigenvalues θ of the Arnoldi process's Hessenberg `hm` with their residual
/// estimates β |y_m| / ‖y‖: only the last entry of each Ritz vector y is needed, so the
/// Schur form forms one row of its Schur vectors ([`crate::linalg::roots`]), where faer's
/// eigensolver would form every vector.
pub(crate) fn ritz_pairs(hm: &Mat<f64>, beta: f64) -> Result<Vec<(c64, f64)>> {
    let dim = hm.nrows();
    let roots = crate::linalg::roots::upper_roots(hm, &[dim - 1])?;
    let mut out = Vec::with_capacity(dim);
    for r in roots {
        let res = beta * r.entries[0].norm(); // the vector is of unit norm
        out.push((r.lambda, res));
        // The partner upper_roots left out (a pair within round-off of the real axis
        // comes as both members).
        if crate::linalg::roots::is_lower(r.lambda.conj()) {
            out.push((r.lambda.conj(), res));
        }
    }
    Ok(out)
}

/// The least c in cond(z) ≥ c |z|^{−(R−2)} over every computed wake mode, with a margin
/// (measured 0.08 to 0.4 for the default case, docs/method.md §3.3): below the radius
/// where c |z|^{−(R−2)} exceeds the largest accepted condition number no mode is kept.
pub const CONDITION_FLOOR: f64 = 1e-3;

/// Largest Ritz residual estimate of a candidate of the outer path (‖G‖ ≥ 1).
const RITZ_TOLERANCE: f64 = 1e-8;

/// The kept modes from the outer eigenvalues alone, or None when any check fails (the
/// caller then takes the dense path). The eigenvalues that can be well-conditioned lie
/// in the annulus r_in < |z| < 1 with r_in^{−(R−2)} [`CONDITION_FLOOR`] ≥ the largest
/// accepted condition; the argument principle counts them (`aero::contour`),
/// an unshifted Arnoldi process finds them, and the selection and refinement are the
/// dense path's (`pick_modes`). Accepted only when the converged Ritz values in the
/// annulus are at least as many as the count, and every kept mode refined onto its own
/// candidate.
pub fn outer_modes(pencil: &WakePencil, n_a: usize, max_condition: f64) -> Option<Vec<WakeMode>> {
    let rows = pencil.rows();
    let n = pencil.dim() - pencil.strips();
    if rows < 4 || !max_condition.is_finite() {
        return None;
    }
    let r_b = (max_condition / CONDITION_FLOOR).powf(-1.0 / (rows - 2) as f64);
    // The inner circle: the first radius at or below r_b that the count trusts.
    let inners: Vec<f64> = (0..10).map(|j| r_b * 0.98f64.powi(j)).collect();
    // The Ritz problem is dense, O(krylov³): beyond about 2n/3 vectors the dense path
    // (eigenvalues only) is as fast (docs/performance.md). From the filtered start
    // vector (`start_filter`): a ring's worth of vectors (R − 1 eigenvalues lie on each
    // ring) and ten beyond the count, where 15–45 were needed in the measured cases
    // (docs/method.md §3.3).
    let limit = 2 * n / 3;
    let krylov_for = |count: usize| (count + rows + 10).min(limit);
    // With a second core the Arnoldi process runs ahead from the first radius's filter
    // while the count decides how many steps it needs; the count stops it there (or at
    // once, should it trust another radius, whose filter may differ).
    let count = || crate::aero::contour::count_in_annulus(pencil, &inners, 1.0);
    let (counted, ahead) = if crate::parallel::threads() > 1 {
        let target = std::sync::atomic::AtomicUsize::new(usize::MAX);
        let target = &target;
        let (counted, ahead) = crate::parallel::join(
            || {
                let counted = count();
                let steps = counted.map_or(0, |(inner, count)| if inner == inners[0] { krylov_for(count) } else { 0 });
                target.store(steps, std::sync::atomic::Ordering::Release);
                counted
            },
            || {
                // Room for four rings at first (the default needs 128 steps); never
                // beyond the limit, whatever the count says.
                let mut arnoldi = OuterArnoldi::new(pencil, start_filter(inners[0], rows), limit.min(4 * rows));
                while arnoldi.steps() < target.load(std::sync::atomic::Ordering::Acquire).min(limit) && arnoldi.step() {
                }
                arnoldi
            },
        );
        (counted, Some(ahead))
    } else {
        (count(), None)
    };
    let (inner, count) = counted?;
    let mut krylov = krylov_for(count);
    if krylov < count + 10 {
        return None;
    }
    let filter = start_filter(inner, rows);
    let mut arnoldi = match ahead {
        Some(ahead) if ahead.filter == filter => ahead,
        _ => OuterArnoldi::new(pencil, filter, krylov),
    };
    let candidates = loop {
        arnoldi.run_to(krylov);
        let (hm, beta) = arnoldi.hessenberg(krylov);
        let ritz = ritz_pairs(&hm, beta).ok()?;
        let found: Vec<c64> =
            ritz.iter().filter(|(z, res)| z.norm() > inner && *res <= RITZ_TOLERANCE).map(|(z, _)| *z).collect();
        // More than the count: an ill-conditioned eigenvalue near the inner circle whose
        // Ritz value lies on the other side of it, or a second Ritz value of one; both
        // harmless (refinement drops a duplicate, the condition number the rest).
        if found.len() >= count {
            break found;
        }
        if krylov >= limit {
            return None;
        }
        krylov = (3 * krylov / 2).min(limit);
    };
    let modes = pick_modes(pencil, &candidates, n_a, max_condition);
    if modes.len() < n_a {
        return None;
    }
    // Every kept mode refined onto a candidate of its own.
    let mut used = vec![false; candidates.len()];
    for m in &modes {
        let (k, d) =
            candidates.iter().enumerate().map(|(k, c)| (k, (c - m.z).norm())).min_by(|a, b| a.1.total_cmp(&b.1))?;
        let on_it = d <= 1e-6 * m.z.norm(); // false for NaN
        if used[k] || !on_it {
            return None;
        }
        used[k] = true;
    }
    Some(modes)
}

/// Picks the n_a eigenvalues nearest z = 1 (by |ln z|), completing conjugate pairs,
/// dropping z = 0. Returns them sorted, each pair as (Im > 0, Im < 0).
pub fn select(eigenvalues: &[c64], n_a: usize) -> Vec<c64> {
    let tol = 1e-9;
    let mut z: Vec<c64> = eigenvalues.iter().copied().filter(|z| z.norm() > 1e-8).collect();
    z.sort_by(|a, b| distance(a).total_cmp(&distance(b)));
    let mut out: Vec<c64> = Vec::new();
    for v in z {
        if out.len() >= n_a {
            break;
        }
        if v.im.abs() <= tol * v.norm().max(1.0) {
            out.push(c64::new(v.re, 0.0));
        } else if v.im > 0.0 {
            out.push(v);
            out.push(v.conj());
        }
        // Members with Im < 0 come in with their partner.
    }
    out
}

fn norm(v: &[c64]) -> f64 {
    v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt()
}

fn dot(a: &[c64], b: &[c64]) -> c64 {
    a.iter().zip(b).fold(c64::new(0.0, 0.0), |s, (x, y)| s + x * y)
}

/// Refines an eigenvalue by two-sided inverse iteration and returns the mode.
pub fn refine(pencil: &WakePencil, z0: c64) -> WakeMode {
    let n = pencil.dim();
    let start: Vec<c64> =
        crate::seeded::uniform(n, 0x2545_F491_4F6C_DD1D).into_iter().map(|v| c64::new(v, 0.0)).collect();
    let mut x = start.clone();
    let mut u = start;
    let mut z = z0;
    let residual_of = |x: &[c64], z: c64| {
        let gx = pencil.apply(x);
        norm(&gx.iter().zip(x).map(|(g, v)| g - z * v).collect::<Vec<_>>()) / norm(x)
    };
    let mut residual = f64::INFINITY;
    // Two-sided Rayleigh-quotient iteration converges cubically; stop when the
    // residual stops falling (a few steps from a good start).
    for it in 0..8 {
        // A shift a hair off the eigenvalue keeps the Schur complement invertible; a
        // real eigenvalue keeps a real shift, so that its vectors stay real.
        let s = if z.im == 0.0 { z * (1.0 + 1e-13) } else { z * c64::new(1.0 + 1e-13, 1e-13) };
        let solver = pencil.shifted(s);
        for _ in 0..if it == 0 { 2 } else { 1 } {
            x = solver.solve(&x);
            let nx = norm(&x);
            x.iter_mut().for_each(|v| *v /= nx);
            u = solver.solve_transpose(&u);
            let nu = norm(&u);
            u.iter_mut().for_each(|v| *v /= nu);
        }
        // Two-sided Rayleigh quotient uᵀ G x / uᵀ x.
        let gx = pencil.apply(&x);
        let z_new = dot(&u, &gx) / dot(&u, &x);
        let r = residual_of(&x, z_new);
        z = z_new;
        if it >= 2 && r >= 0.5 * residual {
            residual = residual.min(r);
            break;
        }
        residual = r;
    }
    let scale = dot(&u, &x);
    u.iter_mut().for_each(|v| *v /= scale);
    WakeMode { z, right: x, left: u, residual }
}

/// The kept aerodynamic modes: selection, then refinement. Conjugate partners get the
/// conjugate vectors (exactly, so that the real form is exact).
pub fn compute_modes(pencil: &WakePencil, n_a: usize, method: EigenMethod) -> Result<Vec<WakeMode>> {
    compute_modes_conditioned(pencil, n_a, method, f64::INFINITY)
}

/// The condition number of a mode, ‖u‖‖γ‖ with uᵀγ = 1: how much its eigenvalue and its
/// contribution to a response are amplified by round-off.
pub fn condition(mode: &WakeMode) -> f64 {
    norm(&mode.left) * norm(&mode.right)
}

/// Like [`compute_modes`], skipping modes whose condition number exceeds `max_condition`
/// and taking the next ones by |ln z| instead. With the Arnoldi path the candidates are
/// the Ritz values of one Krylov space of 8(n_a + 2) ≥ 200 vectors; when fewer than n_a
/// well-conditioned modes are among them, those found are kept (the count is reported).
///
/// Why: wake patterns that barely reach the wing (high spanwise wavenumber, far rows)
/// make G nearly nilpotent on them; their computed eigenvalues form clusters of nearly
/// defective modes with condition numbers up to 10¹¹, whose modal contributions cancel
/// only as a whole. Keeping part of a cluster adds error instead of removing it (the
/// generalised forces of the elastic modes got worse with n_a: 75 % at n_a = 20, 520 %
/// at n_a = 120 for the default case). Left out, their effect stays in the static
/// correction, exact at k = 0.
pub fn compute_modes_conditioned(
    pencil: &WakePencil,
    n_a: usize,
    method: EigenMethod,
    max_condition: f64,
) -> Result<Vec<WakeMode>> {
    let n = pencil.dim();
    let wanted = n_a + 2;
    let dense = match method {
        EigenMethod::Dense => true,
        EigenMethod::Arnoldi => false,
        EigenMethod::Auto => n <= DENSE_LIMIT || 16 * wanted >= n,
    };
    let modes = if dense {
        let outer = if method == EigenMethod::Auto { outer_modes(pencil, n_a, max_condition) } else { None };
        match outer {
            Some(modes) => modes,
            None => pick_modes(pencil, &dense_eigenvalues(pencil)?, n_a, max_condition),
        }
    } else {
        // The Ritz values of a Krylov space a few times larger than the count converge
        // first for the wanted (largest |1/(z−1)|) end of the spectrum. When the
        // ill-conditioned cluster crowds the well-conditioned modes out of it (long
        // wakes: 13 of 20 from 200 vectors for a 40-chord wake in 160 rows), the space
        // is doubled, up to [`KRYLOV_LIMIT`] vectors.
        let limit = n.min(KRYLOV_LIMIT.max(8 * wanted));
        let mut krylov = (8 * wanted).max(200).min(n);
        loop {
            let candidates = arnoldi_eigenvalues(pencil, (krylov / 2).max(4 * wanted), krylov)?;
            let modes = pick_modes(pencil, &candidates, n_a, max_condition);
            if modes.len() >= n_a || krylov >= limit {
                break modes;
            }
            krylov = (2 * krylov).min(limit);
        }
    };
    for m in &modes {
        let stable = m.z.norm() < 1.0; // false for NaN too
        if !stable || !m.residual.is_finite() {
            return Err(Error::Numerical { what: format!("aerodynamic mode z = {} is not stable", m.z) });
        }
    }
    if modes.is_empty() {
        return Err(Error::Numerical { what: "no well-conditioned aerodynamic mode was found".into() });
    }
    Ok(modes)
}

/// Largest Krylov space of the Arnoldi path (its Ritz problem is dense, O(m³)).
pub const KRYLOV_LIMIT: usize = 800;

/// Refines the candidates in order of |ln z| and keeps the first n_a stable,
/// well-conditioned ones (conjugate partners with them); a candidate that refines onto
/// an eigenvalue already kept (two Ritz values of one mode) is dropped.
fn pick_modes(pencil: &WakePencil, candidates: &[c64], n_a: usize, max_condition: f64) -> Vec<WakeMode> {
    let ordered = select(candidates, candidates.len());
    let mut modes: Vec<WakeMode> = Vec::with_capacity(n_a + 1);
    let mut skip_partner = false;
    for z in ordered {
        if z.im < 0.0 {
            if skip_partner {
                skip_partner = false;
                continue;
            }
            let partner = modes.last().expect("a pair's first member precedes it");
            modes.push(WakeMode {
                z: partner.z.conj(),
                right: partner.right.iter().map(|v| v.conj()).collect(),
                left: partner.left.iter().map(|v| v.conj()).collect(),
                residual: partner.residual,
            });
            continue;
        }
        if modes.len() >= n_a {
            break;
        }
        let mut m = refine(pencil, z);
        if z.im == 0.0 {
            // A real eigenvalue has real eigenvectors: drop round-off imaginary parts.
            m.z = c64::new(m.z.re, 0.0);
            m.right.iter_mut().chain(m.left.iter_mut()).for_each(|v| v.im = 0.0);
        }
        let duplicate = modes.iter().any(|k| (k.z - m.z).norm() <= 1e-8 * m.z.norm());
        // Written so that a NaN condition number or eigenvalue counts as bad.
        let well_conditioned = condition(&m) <= max_condition;
        let stable = m.z.norm() < 1.0;
        if duplicate || !well_conditioned || !stable {
            skip_partner = z.im > 0.0;
            continue;
        }
        modes.push(m);
    }
    modes
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random unreduced upper Hessenberg matrix (fixed seed), as an Arnoldi process
    /// leaves it.
    fn hessenberg(n: usize, seed: u64) -> Mat<f64> {
        let v = crate::seeded::uniform(n * n, seed);
        Mat::from_fn(n, n, |i, j| if i <= j + 1 { v[j * n + i] + if i == j + 1 { 1.0 } else { 0.0 } } else { 0.0 })
    }

    #[test]
    fn a_pair_within_round_off_of_the_real_axis_is_counted_once() {
        // 1 ± 1e-14 i: upper_roots gives both members (neither is below its round-off
        // threshold), so no conjugate is added: two Ritz values, not three.
        let h = Mat::from_fn(2, 2, |i, j| [[1.0, 1e-14], [-1e-14, 1.0]][i][j]);
        let ours = ritz_pairs(&h, 0.5).unwrap();
        assert_eq!(ours.len(), 2, "{ours:?}");
        assert!(ours.iter().all(|(z, _)| (z - c64::new(1.0, 0.0)).norm() < 1e-13));
    }

    #[test]
    fn ritz_pairs_match_the_full_eigendecomposition() {
        // Every eigenvalue once (conjugates completed) and the residual estimate
        // β |y_m| / ‖y‖ of faer's eigenvectors. Random matrices have well-separated
        // eigenvalues (condition ≲ 1e3): both solvers are backward stable, so eigenvalues
        // agree to 1e-10 of ‖H‖, and a unit vector's last entry to ε·cond/gap ≲ 1e-11
        // absolute: the estimates to 1e-11 β plus 1e-8 relative (what the outer path
        // compares with its tolerance of 1e-8 is far coarser).
        for (n, seed) in [(3, 1), (20, 2), (60, 3), (176, 4)] {
            let h = hessenberg(n, seed);
            let beta = 0.37;
            let ours = ritz_pairs(&h, beta).unwrap();
            assert_eq!(ours.len(), n, "n = {n}");
            let e = h.eigen().unwrap();
            let scale = h.norm_l2();
            for i in 0..n {
                let z = e.S()[i];
                let y = e.U().col(i);
                let ny = (0..n).map(|k| y[k].norm_sqr()).sum::<f64>().sqrt();
                let res = beta * y[n - 1].norm() / ny;
                let (zo, ro) = ours.iter().min_by(|a, b| (a.0 - z).norm().total_cmp(&(b.0 - z).norm())).unwrap();
                assert!((zo - z).norm() <= 1e-10 * scale, "n = {n}: {zo} vs {z}");
                assert!((ro - res).abs() <= 1e-11 * beta + 1e-8 * res, "n = {n}: estimate {ro} vs {res} at {z}");
            }
        }
    }

    /// The default wing's aerodynamic model (its wake pencil for the outer path's tests).
    fn default_model() -> crate::aero::model::AeroModel {
        let cfg = crate::config::Config::default();
        crate::case::Case::of_purpose(&cfg, crate::case::Purpose::Aero)
            .and_then(|case| {
                crate::aero::model::AeroModel::build(
                    case.wing(),
                    case.config(),
                    crate::aero::model::AeroOptions::default(),
                    &mut |_| {},
                )
            })
            .expect("the default model")
    }

    /// The filter is what lets the outer path's Krylov space stop at the count plus a
    /// ring: on the default wing (78 eigenvalues in the annulus, 40 rows, 128 vectors)
    /// the filtered start converges every one of them (residual estimates ≤ 10⁻⁸), the
    /// unfiltered one, with the same number of vectors, fewer (measured: 39 at 120,
    /// 78 only from 158 on).
    #[test]
    fn the_filtered_start_vector_converges_the_annulus_with_a_ring_beyond_the_count() {
        let model = default_model();
        let pencil = &model.pencil;
        let rows = pencil.rows();
        let r_b = (crate::aero::model::MAX_MODE_CONDITION / CONDITION_FLOOR).powf(-1.0 / (rows - 2) as f64);
        let (inner, count) = crate::aero::contour::count_in_annulus(pencil, &[r_b], 1.0).expect("a trusted count");
        let krylov = count + rows + 10;
        let converged = |filter| {
            let ritz = outer_ritz(pencil, krylov, filter).expect("Ritz values");
            ritz.iter().filter(|(z, res)| z.norm() > inner && *res <= RITZ_TOLERANCE).count()
        };
        let filter = start_filter(inner, rows);
        assert!(filter > rows && filter <= 2 * rows, "p = {filter} for r_in = {inner}");
        assert!(converged(filter) >= count, "filtered: {} of {count}", converged(filter));
        assert!(converged(0) < count, "unfiltered: {} of {count}", converged(0));
    }

    #[test]
    fn the_filter_keeps_the_annulus_above_its_floor() {
        // r_in^p ≥ 10⁻¹² > r_in^(p+1) where the cap 2R does not bind; none for r ∉ (0, 1).
        for (inner, rows) in [(0.58, 40), (0.264, 20), (0.7, 60), (0.806, 120)] {
            let p = start_filter(inner, rows) as i32;
            assert!(inner.powi(p) >= START_FILTER_FLOOR * (1.0 - 1e-12), "{inner}: p = {p}");
            assert!(inner.powi(p + 1) < START_FILTER_FLOOR || p as usize == 2 * rows, "{inner}: p = {p}");
        }
        assert_eq!(start_filter(0.99, 40), 80, "capped at 2R");
        for bad in [0.0, 1.0, 1.5, f64::NAN] {
            assert_eq!(start_filter(bad, 40), 0, "{bad}");
        }
    }

    /// The process's steps are the same doubles however it gets there: a fresh run of 128
    /// steps, one of 50 extended (its room reserved) to 128, and one of 200 read at 50
    /// and 128 all give the same Hessenberg matrices and β, to the bit (what lets the
    /// count's thread run it ahead and the retry extend it).
    #[test]
    fn the_arnoldi_steps_are_the_same_stopped_extended_or_run_ahead() {
        let model = default_model();
        let pencil = &model.pencil;
        let filter = start_filter(0.58, pencil.rows());
        let run = |capacity: usize, m: usize| {
            let mut a = OuterArnoldi::new(pencil, filter, capacity);
            a.run_to(m);
            a
        };
        let fresh = run(128, 128);
        let mut extended = run(50, 50);
        extended.reserve(128);
        extended.run_to(128);
        let ahead = run(200, 200);
        let bits = |(h, beta): (Mat<f64>, f64)| {
            (
                h.col_iter().flat_map(|c| c.iter().map(|x| x.to_bits()).collect::<Vec<_>>()).collect::<Vec<_>>(),
                beta.to_bits(),
            )
        };
        assert_eq!(fresh.steps(), 128);
        assert_eq!(bits(extended.hessenberg(128)), bits(fresh.hessenberg(128)));
        assert_eq!(bits(ahead.hessenberg(128)), bits(fresh.hessenberg(128)));
        assert_eq!(bits(ahead.hessenberg(50)), bits(run(50, 50).hessenberg(50)));
    }
}
