//! Deterministic pseudo-random numbers for the iterative solvers' start vectors
//! (xorshift64, Marsaglia 2003): the same iterates, hence the same results, on every run
//! and in every build.

/// `n` numbers in [−0.5, 0.5) from `seed` (a zero seed is taken as 1: zero is xorshift's
/// fixed point).
pub(crate) fn uniform(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.max(1);
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}
