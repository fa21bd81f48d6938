//! Work on the machine's cores natively and one after the other in wasm (which has no
//! threads here). [`threads`] is the one count of them: the assembly's columns
//! ([`for_each`]) and the study's pool of points size their threads by it; the error
//! estimate's three runs (`crate::analysis`), the reflected LU's two blocks, the beam's
//! modes beside the aerodynamics (`crate::model`), the steady surface flow beside the
//! wake's eigenanalysis (`crate::aero::model`) and the outer path's Arnoldi steps beside
//! its count (`crate::aero::modes`) go through [`join`].
//!
//! Contract: the results are what the sequential calls would give, to the bit: each is
//! computed by the same code whichever thread runs it, and nothing is reduced across
//! threads. A panic on a thread is resumed on the caller's.
//!
//! Why work is handed out rather than split in fixed shares: a core may be shared with
//! another program, invisibly (on a virtual machine the load does not show in `vmstat`).
//! With fixed halves the faster thread waits for the slower, and a core running at half
//! speed makes two cores slower than one (docs/performance.md); handed out piece by
//! piece, the free core takes what the busy one has not reached, and [`join`]'s caller
//! runs the other half itself when its thread has not yet begun it.

use std::sync::{Mutex, PoisonError};

/// How many threads natively (`available_parallelism`, which respects the process's
/// CPU affinity), 1 in wasm.
pub(crate) fn threads() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    return std::thread::available_parallelism().map_or(1, |n| n.get());
    #[cfg(target_arch = "wasm32")]
    1
}

/// The value of a `Mutex` whose holder panicked is still the value: every holder here
/// only takes an item out, so a panic elsewhere leaves nothing half-written.
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

/// `a()` and `b()`, `b` on a thread of its own natively (so only `b` need be `Send`:
/// `a` runs on the caller's), one after the other in wasm and on one core. When `a` is
/// done before `b`'s thread has begun it (its core busy), the caller runs `b` too.
pub(crate) fn join<A, B: Send>(a: impl FnOnce() -> A, b: impl FnOnce() -> B + Send) -> (A, B) {
    if threads() < 2 {
        return (a(), b());
    }
    let slot = Mutex::new(Some(b));
    let take = || lock(&slot).take();
    std::thread::scope(|s| {
        let other = s.spawn(|| take().map(|b| b()));
        let first = a();
        let second = match take() {
            Some(b) => b(),
            // Taken by its thread, which returns it (or its panic).
            None => match other.join() {
                Ok(Some(second)) => second,
                Ok(None) => unreachable!("b is taken once, by its thread here"),
                Err(panic) => std::panic::resume_unwind(panic),
            },
        };
        (first, second)
    })
}

/// `f(item)` for every item: natively on up to [`threads`] threads (the caller's among
/// them), each taking the next item when it is free of the last; in order on the caller
/// in wasm and on one core.
pub(crate) fn for_each<T: Send>(items: Vec<T>, f: impl Fn(T) + Sync) {
    let threads = threads().min(items.len());
    if threads < 2 {
        items.into_iter().for_each(f);
        return;
    }
    let queue = Mutex::new(items.into_iter());
    // The guard is dropped before `f` runs: the others take items meanwhile.
    let next = || lock(&queue).next();
    let work = || {
        while let Some(item) = next() {
            f(item);
        }
    };
    std::thread::scope(|s| {
        let others: Vec<_> = (1..threads).map(|_| s.spawn(work)).collect();
        work();
        for other in others {
            if let Err(panic) = other.join() {
                std::panic::resume_unwind(panic);
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// Both halves of a join run and come back in their places; a panic on the other
    /// thread reaches the caller.
    #[test]
    fn join_runs_both_and_resumes_a_panic() {
        assert_eq!(join(|| 2 + 2, || "b"), (4, "b"));
        let panicked = std::panic::catch_unwind(|| join(|| 1, || -> u8 { panic!("the other half") }));
        assert!(panicked.is_err());
    }

    /// Each item is visited exactly once, whichever thread takes it; a panic reaches
    /// the caller.
    #[test]
    fn for_each_visits_every_item_once_and_resumes_a_panic() {
        let seen: Vec<AtomicUsize> = (0..1000).map(|_| AtomicUsize::new(0)).collect();
        for_each((0..1000).collect(), |i: usize| {
            seen[i].fetch_add(1, Ordering::Relaxed);
        });
        assert!(seen.iter().all(|s| s.load(Ordering::Relaxed) == 1));
        let panicked = std::panic::catch_unwind(|| {
            for_each((0..64).collect(), |i: usize| assert!(i != 40, "item 40"));
        });
        assert!(panicked.is_err());
    }
}
