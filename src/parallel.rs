//! Work on the machine's cores natively and one after the other in wasm (which has no
//! threads here). [`threads`] is the one count of them: the assembly (columns filled in
//! place) and the study's pool of points size their own threads by it; the error
//! estimate's three runs (`crate::analysis`), the reflected LU's two blocks, the beam's
//! modes beside the aerodynamics (`crate::model`), the steady surface flow beside the
//! wake's eigenanalysis (`crate::aero::model`) and the outer path's Arnoldi steps beside
//! its count (`crate::aero::modes`) go through [`join`].
//!
//! Contract: the results are what the sequential calls would give, to the bit: each is
//! computed by the same code whichever thread runs it, and nothing is reduced across
//! threads. A panic on a thread is resumed on the caller's.

/// How many threads natively (`available_parallelism`, which respects the process's
/// CPU affinity), 1 in wasm.
pub(crate) fn threads() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    return std::thread::available_parallelism().map_or(1, |n| n.get());
    #[cfg(target_arch = "wasm32")]
    1
}

/// `a()` and `b()`, `b` on a thread of its own natively (so only `b` need be `Send`:
/// `a` runs on the caller's), one after the other in wasm and on one core.
pub(crate) fn join<A, B: Send>(a: impl FnOnce() -> A, b: impl FnOnce() -> B + Send) -> (A, B) {
    if threads() < 2 {
        return (a(), b());
    }
    std::thread::scope(|s| {
        let other = s.spawn(b);
        let first = a();
        (first, other.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both halves of a join run and come back in their places; a panic on the other
    /// thread reaches the caller.
    #[test]
    fn join_runs_both_and_resumes_a_panic() {
        assert_eq!(join(|| 2 + 2, || "b"), (4, "b"));
        let panicked = std::panic::catch_unwind(|| join(|| 1, || -> u8 { panic!("the other half") }));
        assert!(panicked.is_err());
    }
}
