//! NACA four-digit symmetric sections (00xx) with a closed trailing edge.

use std::f64::consts::PI;

/// Half thickness z_t/c of a NACA 00xx section at x/c = `x`, thickness ratio `t`
/// (docs/method.md §2): z_t = 5t(0.2969√x − 0.1260x − 0.3516x² + 0.2843x³ − 0.1036x⁴).
/// The last coefficient (−0.1036 instead of the original −0.1015) closes the trailing
/// edge: z_t(1) = 0 exactly.
pub fn half_thickness(x: f64, t: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    5.0 * t * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x)
}

/// Full-cosine stations x_k/c = ½(1 − cos(πk/n)), k = 0..=n: fine at both the leading
/// and the trailing edge.
pub fn cosine_stations(n: usize) -> Vec<f64> {
    (0..=n).map(|k| 0.5 * (1.0 - (PI * k as f64 / n as f64).cos())).collect()
}

/// The closed section contour as (x, z) in units of the chord, 2n + 1 points: from the
/// trailing edge along the lower surface to the leading edge and back along the upper
/// surface; the first and last points are the same trailing-edge point.
pub fn section_contour(n: usize, t: f64) -> Vec<[f64; 2]> {
    let xs = cosine_stations(n);
    let mut pts = Vec::with_capacity(2 * n + 1);
    for k in (0..=n).rev() {
        let x = xs[k];
        pts.push([x, -half_thickness(x, t)]);
    }
    for &x in xs.iter().skip(1) {
        pts.push([x, half_thickness(x, t)]);
    }
    // Force exact closure at the trailing edge and the leading edge on the chord line.
    pts[0][1] = 0.0;
    pts[2 * n][1] = 0.0;
    pts[n][1] = 0.0;
    pts
}
