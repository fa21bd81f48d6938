//! The discrete Fourier transform of a power-of-two length, radix 2 (docs/method.md
//! §3.12: the gust's time histories from the exact frequency response).
//!
//! Contract: [`fft`] replaces x (length n = 2^m, m ≥ 0) by X_k = Σ_j x_j e^{∓2πi jk/n}
//! (− forward, + inverse, the inverse not divided by n); other lengths are refused with
//! `false` and x left as it was. Round-off grows as log₂ n.

use faer::c64;

/// The transform in place; `inverse` chooses the sign of the exponent (no 1/n).
pub fn fft(x: &mut [c64], inverse: bool) -> bool {
    let n = x.len();
    if n == 0 || !n.is_power_of_two() {
        return false;
    }
    // Bit-reversed order, then the butterflies of doubling span.
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = if bits == 0 { 0 } else { i.reverse_bits() >> (usize::BITS - bits) };
        if j > i {
            x.swap(i, j);
        }
    }
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut span = 1;
    while span < n {
        let angle = sign * std::f64::consts::PI / span as f64;
        for start in (0..n).step_by(2 * span) {
            for k in 0..span {
                // The twiddle from its angle directly (not by repeated products): no drift.
                let w = c64::new(0.0, angle * k as f64).exp();
                let (a, b) = (x[start + k], x[start + k + span] * w);
                x[start + k] = a + b;
                x[start + k + span] = a - b;
            }
        }
        span *= 2;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transform_is_the_direct_sum_and_the_inverse_undoes_it() {
        // A fixed pseudo-random signal: the O(n²) definition against the radix-2 form,
        // to round-off (1e-12 of the largest term), and back to within 1e-13.
        for n in [1usize, 2, 8, 64, 256] {
            let mut state = 12345u64;
            let mut next = || {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let x: Vec<c64> = (0..n).map(|_| c64::new(next(), next())).collect();
            let direct: Vec<c64> = (0..n)
                .map(|k| {
                    (0..n)
                        .map(|j| x[j] * c64::new(0.0, -2.0 * std::f64::consts::PI * (j * k) as f64 / n as f64).exp())
                        .sum()
                })
                .collect();
            let mut y = x.clone();
            assert!(fft(&mut y, false));
            let scale = n as f64;
            for (a, b) in y.iter().zip(&direct) {
                assert!((a - b).norm() < 1e-12 * scale, "n {n}: {a} against {b}");
            }
            assert!(fft(&mut y, true));
            for (a, b) in y.iter().zip(&x) {
                assert!((a / scale - b).norm() < 1e-13 * scale.max(1.0), "n {n}");
            }
        }
        let mut odd = vec![c64::new(1.0, 0.0); 6];
        assert!(!fft(&mut odd, false));
        assert_eq!(odd, vec![c64::new(1.0, 0.0); 6]);
    }
}
