//! The widest vector instructions the running CPU has, for the crate's own arithmetic
//! loops (docs/performance.md, "AVX2 chosen at run time").
//!
//! The release build targets the architecture's baseline (SSE2 on x86-64) so that one
//! binary runs on any machine of it; faer's kernels choose AVX2 or AVX-512 at run time
//! themselves, ours did not. [`widest`] runs a closure compiled a second time with AVX2
//! enabled when the CPU reports it (std's feature detection, cached), the baseline code
//! otherwise; on other targets (wasm32: simd128 is a build flag,
//! `.cargo/config.toml`) it just runs the closure. The dispatch is pulp's (faer's own,
//! `pulp::Arch`, a dependency on x86-64 only): its x86-64-v3 level is AVX2 with FMA, BMI
//! and the rest of that level, and the crate keeps `unsafe_code = "forbid"`.
//!
//! Contract: the results are the same doubles either way. AVX2 widens the lanes of the
//! same IEEE operations (add, multiply, divide, square root, compares, bit operations);
//! the level enables fused multiply–add too, but none is formed (Rust never contracts
//! a·b + c into one unless `mul_add` is called, and the widened code does not call it).
//! The test below, `src/aero/influence/tests.rs` (the batched kernels against the point-by-point
//! ones) and `linalg::roots`' tests (the Schur forms) compare the two paths bit for bit.
//!
//! What the closure reaches is compiled for AVX2 only where it is inlined into it: the
//! closure is `#[inline(always)]` at the call site and so is every function on its hot
//! path (the lane arithmetic of `aero::influence::lanes` is, by design). The larger
//! ones are so natively only (`#[cfg_attr(not(target_arch = "wasm32"), inline(always))]`):
//! in wasm there is one instruction set, so nothing to gain, and V8 runs the forced
//! inlining slower (docs/performance.md), so there the compiler decides.

/// Runs `f`, compiled for AVX2 when the CPU has it (x86-64), else as built. `f` should be
/// `#[inline(always)]` (and what it calls inlined), or only the call is widened.
#[inline(always)]
pub(crate) fn widest<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    return pulp::Arch::new().dispatch(f);
    #[cfg(not(target_arch = "x86_64"))]
    f()
}

/// Runs `f` as built, never widened: the reference [`widest`] is tested against.
#[cfg(test)]
pub(crate) fn baseline<R>(f: impl FnOnce() -> R) -> R {
    f()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lane loop of divisions, square roots and sums gives the same doubles widened and
    /// not (on a CPU without AVX2 both are the baseline: the test then checks nothing
    /// more than that [`widest`] runs the closure).
    #[test]
    fn widened_loops_give_the_same_doubles() {
        let x: Vec<f64> = (1..=4099).map(|i| (i as f64 * 0.7316).sin() * 1e3).collect();
        // v · v + 1 is what a fused multiply–add would contract, were it formed.
        #[inline(always)]
        fn work(x: &[f64]) -> Vec<f64> {
            x.iter().map(|v| (v * v + 1.0).sqrt() / (v + 2e3) - v * 1e-3).collect()
        }
        let wide = widest(
            #[inline(always)]
            || work(&x),
        );
        let base = baseline(|| work(&x));
        assert!(wide.iter().zip(&base).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
