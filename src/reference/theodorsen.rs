//! Theodorsen's function C(k), R.T. Jones' two-lag approximation of it, and the Bessel
//! functions J₀, J₁, Y₀, Y₁ it is built from.
//!
//! # Contract
//!
//! * [`theodorsen`]`(k)` = C(k) = F(k) + iG(k) = H₁⁽²⁾(k) / (H₁⁽²⁾(k) + i H₀⁽²⁾(k)) with the
//!   Hankel functions of the second kind H_n⁽²⁾ = J_n − iY_n, for the reduced frequency
//!   k = ωb/U ≥ 0. This is the lift-deficiency function of harmonic motion e^{iωt}
//!   (Theodorsen 1935; Bisplinghoff, Ashley & Halfman §5-6): C(0) = 1 exactly (the steady
//!   limit), C(k) → ½ as k → ∞, G(k) < 0 for k > 0. A negative k gives C(|k|)* (the
//!   value for e^{−i|ω|t}, so that a real motion gets a real load); NaN gives NaN.
//!   Accuracy: a few 1e-16 against 40-digit values for k from 1e-6 to 1e4.
//! * [`bessel_j0`], [`bessel_j1`], [`bessel_y0`], [`bessel_y1`]: the Bessel functions of
//!   the first and second kind of orders 0 and 1 for real x (Y only for x > 0; Y_n(0) =
//!   −∞, NaN for x < 0; J_n is extended to x < 0 by parity). Methods: the ascending power
//!   series (with the logarithmic terms for Y) for |x| < 4; Miller's backward recurrence
//!   for J, normalised by J₀ + 2ΣJ₂ₖ = 1, and Neumann's series for Y (Abramowitz & Stegun
//!   9.1.88–89) for 4 ≤ |x| < 25, where the power series would cancel digits (1e-13 at
//!   x = 8);
//!   Hankel's asymptotic expansion for |x| ≥ 25, whose smallest term there is ~e^{−2x}.
//!   Checked against 40-digit values at 400 points in (0, 40] and at 50 … 12 345: the
//!   error is below 3e-15 · min(1, √(2/(πx))), i.e. about 1e-14 relative away from a zero
//!   of the function (near a zero only the absolute error is small).
//! * [`jones`]`(k)` = 1 − Σᵢ Aᵢ ik/(ik + bᵢ) with [`JONES`] = [(Aᵢ, bᵢ)] =
//!   [(0.165, 0.0455), (0.335, 0.3)]: R.T. Jones' rational approximation, exact at k = 0
//!   and k → ∞ (C = 1 − A₁ − A₂ = ½); |C_Jones − C|/|C| is at most 2.3 % (at k ≈ 0.56). In the time
//!   domain it is two aerodynamic lag states ẋᵢ = Q − bᵢ(U/b)xᵢ driven by the
//!   three-quarter-chord downwash Q, with circulatory lift
//!   2πρUb[(1 − A₁ − A₂)Q + Σᵢ Aᵢbᵢ(U/b)xᵢ] (see [`crate::reference::typical_section`]).

use faer::c64;
use std::f64::consts::{FRAC_2_PI, PI};

/// R.T. Jones' two-lag approximation of C(k): (Aᵢ, bᵢ) with C(k) ≈ 1 − Σ Aᵢ ik/(ik + bᵢ).
pub const JONES: [(f64, f64); 2] = [(0.165, 0.0455), (0.335, 0.3)];

/// Euler–Mascheroni constant γ.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Below this |x| the ascending series is used.
const SERIES_LIMIT: f64 = 4.0;
/// From this |x| on Hankel's asymptotic expansion is used.
const ASYMPTOTIC_LIMIT: f64 = 25.0;

/// Theodorsen's function C(k) = H₁⁽²⁾(k) / (H₁⁽²⁾(k) + i H₀⁽²⁾(k)) at reduced frequency
/// k = ωb/U ≥ 0 (C(0) = 1, C(∞) = ½). A negative k gives the complex conjugate of C(|k|).
pub fn theodorsen(k: f64) -> c64 {
    if k.is_nan() {
        return c64::new(f64::NAN, f64::NAN);
    }
    if k < 0.0 {
        return theodorsen(-k).conj();
    }
    if k == 0.0 {
        return c64::new(1.0, 0.0);
    }
    if k.is_infinite() {
        return c64::new(0.5, 0.0);
    }
    // The four functions at once: Miller's recurrence gives them together (one run
    // instead of four: the page computes a typical section at every live step).
    let b = bessel01(k);
    let h0 = c64::new(b.j0, -b.y0);
    let h1 = c64::new(b.j1, -b.y1);
    // C = 1 / (1 + i H₀/H₁): no overflow of the ratio for small k.
    let c = c64::new(1.0, 0.0) / (c64::new(1.0, 0.0) + c64::new(0.0, 1.0) * (h0 / h1));
    if c.re.is_finite() && c.im.is_finite() {
        c
    } else {
        // Y₁ overflows only for k below ~1e-308, where C = 1 to double precision.
        c64::new(1.0, 0.0)
    }
}

/// R.T. Jones' approximation C(k) ≈ 1 − 0.165 ik/(ik + 0.0455) − 0.335 ik/(ik + 0.3).
pub fn jones(k: f64) -> c64 {
    let ik = c64::new(0.0, k);
    let mut c = c64::new(1.0, 0.0);
    for (a, b) in JONES {
        c -= ik * a / (ik + b);
    }
    c
}

/// Bessel function of the first kind J₀(x).
pub fn bessel_j0(x: f64) -> f64 {
    let ax = x.abs();
    if ax.is_nan() {
        f64::NAN
    } else if ax < SERIES_LIMIT {
        series_j(ax, 0)
    } else if ax < ASYMPTOTIC_LIMIT {
        miller(ax).j0
    } else {
        hankel_asymptotic(ax, 0).0
    }
}

/// Bessel function of the first kind J₁(x) (odd in x).
pub fn bessel_j1(x: f64) -> f64 {
    let ax = x.abs();
    let v = if ax.is_nan() {
        f64::NAN
    } else if ax < SERIES_LIMIT {
        series_j(ax, 1)
    } else if ax < ASYMPTOTIC_LIMIT {
        miller(ax).j1
    } else {
        hankel_asymptotic(ax, 1).0
    };
    if x < 0.0 {
        -v
    } else {
        v
    }
}

/// Bessel function of the second kind Y₀(x), x > 0 (−∞ at 0, NaN for x < 0).
pub fn bessel_y0(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        f64::NAN
    } else if x == 0.0 {
        f64::NEG_INFINITY
    } else if x < SERIES_LIMIT {
        series_y0(x)
    } else if x < ASYMPTOTIC_LIMIT {
        miller(x).y0
    } else {
        hankel_asymptotic(x, 0).1
    }
}

/// Bessel function of the second kind Y₁(x), x > 0 (−∞ at 0, NaN for x < 0).
pub fn bessel_y1(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        f64::NAN
    } else if x == 0.0 {
        f64::NEG_INFINITY
    } else if x < SERIES_LIMIT {
        series_y1(x)
    } else if x < ASYMPTOTIC_LIMIT {
        miller(x).y1
    } else {
        hankel_asymptotic(x, 1).1
    }
}

/// J_n(x) = Σₘ (−1)ᵐ (x/2)^{2m+n} / (m!(m+n)!), n = 0 or 1, 0 ≤ x < 4.
fn series_j(x: f64, n: u32) -> f64 {
    let q = 0.25 * x * x;
    let mut term = if n == 0 { 1.0 } else { 0.5 * x };
    let mut sum = term;
    for m in 1..200 {
        let mf = m as f64;
        term *= -q / (mf * (mf + n as f64));
        sum += term;
        if term.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    sum
}

/// Y₀(x) = (2/π)[(ln(x/2) + γ)J₀(x) + Σₘ≥₁ (−1)^{m+1} Hₘ (x²/4)ᵐ/(m!)²], Hₘ = 1 + … + 1/m.
fn series_y0(x: f64) -> f64 {
    let q = 0.25 * x * x;
    let mut term = 1.0; // (−1)^m q^m/(m!)² at m = 0
    let mut harmonic = 0.0;
    let mut sum = 0.0;
    for m in 1..200 {
        let mf = m as f64;
        term *= -q / (mf * mf);
        harmonic += 1.0 / mf;
        let t = -harmonic * term;
        sum += t;
        if t.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    FRAC_2_PI * (((0.5 * x).ln() + EULER_GAMMA) * series_j(x, 0) + sum)
}

/// Y₁(x) = (2/π)(ln(x/2) + γ)J₁(x) − 2/(πx)
///         − (1/π) Σₘ≥₀ (−1)ᵐ (Hₘ + Hₘ₊₁)(x/2)^{2m+1}/(m!(m+1)!).
fn series_y1(x: f64) -> f64 {
    let q = 0.25 * x * x;
    let mut term = 0.5 * x; // (−1)^m (x/2)^{2m+1}/(m!(m+1)!) at m = 0
    let mut h_m = 0.0;
    let mut h_m1 = 1.0;
    let mut sum = term * (h_m + h_m1);
    for m in 1..200 {
        let mf = m as f64;
        term *= -q / (mf * (mf + 1.0));
        h_m += 1.0 / mf;
        h_m1 += 1.0 / (mf + 1.0);
        let t = term * (h_m + h_m1);
        sum += t;
        if t.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    FRAC_2_PI * ((0.5 * x).ln() + EULER_GAMMA) * series_j(x, 1) - FRAC_2_PI / x - sum / PI
}

/// J₀, J₁, Y₀, Y₁ at one x > 0, each by its own function's method (so the same values).
fn bessel01(x: f64) -> Bessel01 {
    if x < SERIES_LIMIT {
        Bessel01 { j0: series_j(x, 0), j1: series_j(x, 1), y0: series_y0(x), y1: series_y1(x) }
    } else if x < ASYMPTOTIC_LIMIT {
        miller(x)
    } else {
        let ((j0, y0), (j1, y1)) = (hankel_asymptotic(x, 0), hankel_asymptotic(x, 1));
        Bessel01 { j0, j1, y0, y1 }
    }
}

/// J₀, J₁, Y₀, Y₁ at one x.
struct Bessel01 {
    j0: f64,
    j1: f64,
    y0: f64,
    y1: f64,
}

/// Miller's backward recurrence J_{n−1} = (2n/x)J_n − J_{n+1} from a large even N,
/// normalised by J₀ + 2Σₖ J₂ₖ = 1, then Neumann's series (A&S 9.1.88 and 9.1.89):
/// (π/2)Y₀ = (ln(x/2) + γ)J₀ − 2Σₖ≥₁ (−1)ᵏ J₂ₖ/k,
/// (π/2)Y₁ = −J₀/x + (ln(x/2) + γ − 1)J₁ − Σₖ≥₁ (−1)ᵏ (2k + 1) J₂ₖ₊₁/(k(k + 1)).
fn miller(x: f64) -> Bessel01 {
    // J_n(x) ≈ (ex/2n)ⁿ/√(2πn) is below 1e-20 of J₀ well before n = x + 45 for x < 25.
    let n_start = 2 * (((x + 45.0) as usize) / 2);
    // On the stack: x < ASYMPTOTIC_LIMIT = 25 keeps n_start + 2 ≤ 72.
    let mut buf = [0.0; 72];
    let j = &mut buf[..n_start + 2];
    j[n_start] = 1e-30;
    let two_over_x = 2.0 / x;
    for n in (1..=n_start).rev() {
        j[n - 1] = n as f64 * two_over_x * j[n] - j[n + 1];
        if j[n - 1].abs() > 1e250 {
            for v in j.iter_mut().skip(n - 1) {
                *v *= 1e-250;
            }
        }
    }
    let mut norm = j[0];
    for k in (2..=n_start).step_by(2) {
        norm += 2.0 * j[k];
    }
    for v in j.iter_mut() {
        *v /= norm;
    }
    let log_term = (0.5 * x).ln() + EULER_GAMMA;
    let mut s0 = 0.0;
    let mut s1 = 0.0;
    let mut sign = -1.0; // (−1)^k at k = 1
    let mut k = 1;
    while 2 * k < n_start {
        let kf = k as f64;
        s0 += sign * j[2 * k] / kf;
        s1 += sign * (2.0 * kf + 1.0) * j[2 * k + 1] / (kf * (kf + 1.0));
        sign = -sign;
        k += 1;
    }
    let y0 = FRAC_2_PI * (log_term * j[0] - 2.0 * s0);
    let y1 = FRAC_2_PI * (-j[0] / x + (log_term - 1.0) * j[1] - s1);
    Bessel01 { j0: j[0], j1: j[1], y0, y1 }
}

/// Hankel's asymptotic expansion for x ≥ 25: (J_n, Y_n) = √(2/(πx)) (P cos χ − Q sin χ,
/// P sin χ + Q cos χ), χ = x − (n/2 + ¼)π, with P − iQ = Σₖ (−i)ᵏ aₖ/xᵏ,
/// aₖ = (μ − 1)(μ − 9)…(μ − (2k − 1)²)/(k! 8ᵏ), μ = 4n².
fn hankel_asymptotic(x: f64, n: u32) -> (f64, f64) {
    let mu = 4.0 * (n * n) as f64;
    let mut p = 1.0;
    let mut q = 0.0;
    let mut term = 1.0;
    let mut last = f64::INFINITY;
    for k in 1..60 {
        let kf = k as f64;
        let odd = 2.0 * kf - 1.0;
        term *= (mu - odd * odd) / (kf * 8.0 * x);
        if term.abs() >= last || term == 0.0 {
            break; // the asymptotic series has reached its smallest term
        }
        last = term.abs();
        match k % 4 {
            1 => q += term,
            2 => p -= term,
            3 => q -= term,
            _ => p += term,
        }
        if term.abs() < 1e-17 {
            break;
        }
    }
    // cos and sin of χ from those of x, so that no large argument is shifted by hand.
    let (s, c) = x.sin_cos();
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let (cos_chi, sin_chi) = if n == 0 {
        // χ = x − π/4
        (r * (c + s), r * (s - c))
    } else {
        // χ = x − 3π/4
        (r * (s - c), -r * (s + c))
    };
    let amp = (2.0 / (PI * x)).sqrt();
    (amp * (p * cos_chi - q * sin_chi), amp * (p * sin_chi + q * cos_chi))
}
