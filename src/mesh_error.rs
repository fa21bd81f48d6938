//! The discretisation-error estimate of the flutter speed (docs/validation.md, "Mesh
//! accuracy").
//!
//! Method: two more analyses, one with the chordwise panels and one with the spanwise
//! strips refined by r = [`REFINEMENT`] ([`refined`]), and Richardson's estimate of each
//! direction's error, added without their signs:
//!
//!   |U − U*| ≲ (|U − U_c| + |U − U_s|) · r^p / (r^p − 1),
//!
//! with the order p = [`ORDER`], below the lowest the convergence study fitted (0.86–1.7
//! in the chordwise count); a lower p gives a larger, safer estimate: with p = 0.75 and
//! r = 1.5 it is 3.8 (|U − U_c| + |U − U_s|). The margin is for the spanwise error, which
//! at 10 strips barely moves from 10 to 15 strips on the auto mesh's chord but is larger
//! on finer chords (the two directions' errors interact): with p = 1 the converged value
//! of one case of the grid (t/c 0.08, AR 2) lay 1.23 estimates away. Why the directions apart: refined together they cancel
//! (the chordwise error is positive, the spanwise one of either sign), and a single run
//! on a 1.5× mesh gave ±0.0003 where the error is 0.012. The study
//! (`src/reference/converged.json`) and `tests/accuracy.rs` check that the converged value
//! lies within U ± estimate on the auto mesh over its whole grid.
//!
//! The estimate covers the panel mesh (chordwise panels and spanwise strips). The flutter
//! speed does not depend on the ROM's modes (it is the full-order model's,
//! [`crate::aeroelastic::harmonic`]), and the wake's length and rows are held: their
//! effects, measured below 0.05 % and 0.1 % (docs/validation.md), are left out.

/// Refinement ratio of the second mesh, in both directions.
pub const REFINEMENT: f64 = 1.5;

/// The assumed order of convergence of U_F in the mesh size (module docs: below the
/// lowest fitted).
pub const ORDER: f64 = 0.75;

/// The panel counts (chordwise, spanwise) of the two extra runs: the same with the
/// chordwise panels, and with the spanwise strips, refined by [`REFINEMENT`] (rounded
/// up). [`crate::case::Case::refined`] makes their cases.
pub fn refined_counts((chordwise, spanwise): (usize, usize)) -> [(usize, usize); 2] {
    let up = |n: usize| (n as f64 * REFINEMENT).ceil() as usize;
    [(up(chordwise), spanwise), (chordwise, up(spanwise))]
}

/// The estimated error of `speed` (absolute, in the speeds' unit) from the flutter
/// speeds of the chordwise- and the spanwise-refined runs.
pub fn speed_error(speed: f64, refined_speeds: [f64; 2]) -> f64 {
    let gain = REFINEMENT.powf(ORDER);
    refined_speeds.iter().map(|u| (speed - u).abs()).sum::<f64>() * gain / (gain - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_is_exact_for_an_error_of_its_order() {
        // U(h) = 2 + 0.3 h^p with h = 1/n: the estimate recovers the error 0.3/n^p exactly.
        let u = |n: f64| 2.0 + 0.3 / n.powf(ORDER);
        let n = 16.0;
        let e = speed_error(u(n), [u(n * REFINEMENT), u(n)]);
        assert!((e - 0.3 / n.powf(ORDER)).abs() < 1e-12, "{e}");
    }

    #[test]
    fn opposite_errors_do_not_cancel() {
        // Chordwise +0.02, spanwise −0.02 after refinement: the estimate adds them.
        let gain = REFINEMENT.powf(ORDER);
        assert!((speed_error(2.0, [1.98, 2.02]) - 0.04 * gain / (gain - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn refining_rounds_the_counts_up() {
        assert_eq!(refined_counts((17, 10)), [(26, 10), (17, 15)]);
    }
}
