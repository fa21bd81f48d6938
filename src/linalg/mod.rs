//! Small dense eigenproblems that the library's solvers are not shaped for
//! (docs/method.md §3.3, §3.8).
//!
//! * [`roots`]: the eigenvalues of a small real matrix with chosen entries of their
//!   eigenvectors (the sweep's state matrices, the outer path's Ritz problem);
//! * `small_schur`: the real Schur form with chosen rows of its Schur vectors (for `roots`);
//! * [`fft`]: the radix-2 discrete Fourier transform (the gust's time histories).
//!
//! faer does the rest (LU, the dense and general eigensolvers): these exist because the
//! callers need only a few rows of the Schur vectors, which a library forms in full.

pub mod fft;
pub mod roots;
pub(crate) mod small_schur;

/// |re z| + |im z|, LAPACK's `cabs1`: a complex number's size for pivoting and tiny-pivot
/// tests (within √2 of |z|, as `izamax` pivots by), without the `hypot` of |z|.
#[inline(always)]
pub(crate) fn cabs1(z: faer::c64) -> f64 {
    z.re.abs() + z.im.abs()
}
