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

/// The chordwise stations of a wing: [`cosine_stations`], or with a flap's hinge at
/// x/c = `hinge` the same map stretched so that a station lies on it
/// ([`stretched_stations`]).
pub fn chord_stations(n: usize, hinge: Option<f64>) -> Vec<f64> {
    match hinge {
        None => cosine_stations(n),
        Some(x) => stretched_stations(
            n,
            &[x],
            |xi| 0.5 * (1.0 - (PI * xi).cos()),
            |x| (1.0 - 2.0 * x).clamp(-1.0, 1.0).acos() / PI,
        ),
    }
}

/// n + 1 stations of the monotone map g: [0, 1] → [0, 1] (with g(0) = 0, g(1) = 1 and
/// its inverse `inverse`) with a station exactly on each of `breaks` (increasing, inside
/// (0, 1)): break i takes the index k_i = round(n g⁻¹(v_i)), kept distinct and inside
/// [1, n − 1], and between two breaks the index runs linearly in g⁻¹, so the spacing is
/// the map's stretched by at most half an interval at each break. Needs n > breaks.len().
pub fn stretched_stations(n: usize, breaks: &[f64], map: fn(f64) -> f64, inverse: fn(f64) -> f64) -> Vec<f64> {
    // (index, ξ) of the ends and the breaks.
    let mut knots: Vec<(usize, f64)> = vec![(0, 0.0)];
    for (i, &v) in breaks.iter().enumerate() {
        let xi = inverse(v);
        let lo = knots.last().map_or(0, |k| k.0) + 1;
        let hi = n - (breaks.len() - i);
        knots.push((((xi * n as f64).round() as usize).clamp(lo, hi.max(lo)), xi));
    }
    knots.push((n, 1.0));
    let mut out = Vec::with_capacity(n + 1);
    for w in knots.windows(2) {
        let ((k0, x0), (k1, x1)) = (w[0], w[1]);
        for k in k0..k1 {
            out.push(map(x0 + (x1 - x0) * (k - k0) as f64 / (k1 - k0) as f64));
        }
    }
    out.push(1.0);
    for (k, v) in knots[1..knots.len() - 1].iter().zip(breaks) {
        out[k.0] = *v;
    }
    out[0] = 0.0;
    out
}

/// The closed section contour as (x, z) in units of the chord, 2n + 1 points: from the
/// trailing edge along the lower surface to the leading edge and back along the upper
/// surface; the first and last points are the same trailing-edge point.
pub fn section_contour(n: usize, t: f64) -> Vec<[f64; 2]> {
    section_contour_at(&cosine_stations(n), t)
}

/// [`section_contour`] on the stations `xs` (n + 1 of them, 0 to 1).
pub fn section_contour_at(xs: &[f64], t: f64) -> Vec<[f64; 2]> {
    let n = xs.len() - 1;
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
