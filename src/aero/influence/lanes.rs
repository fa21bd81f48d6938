//! [`LANES`] doubles at once ([`F`]), with the natural logarithm and atan2 in
//! branch-free arithmetic, so that the exact panel kernels ([`super::kernels`]) compile
//! to SIMD instructions (SSE2 natively, simd128 in wasm): they spend most of their time
//! in the four edge logarithms and the atan2 of each pair, and a call into libm cannot be
//! vectorised. Every operation is a loop over the lanes of a fixed-size array, which
//! LLVM turns into vector instructions; a test is a [`Mask`] and a choice a
//! [`select`], never a branch.
//!
//! Contract: for positive normal values, [`ln`] is FreeBSD's `e_log.c` (musl's `log`,
//! which Rust's wasm target uses), error below 1 ulp; for finite `y`, `x`, not both
//! zero, [`atan2`] is FreeBSD's `e_atan2.c` over `s_atan.c` (musl's), error below 1 ulp,
//! with the same signs of zero and the same quadrants. The tests find both equal to the
//! `libm` crate's (musl's) bit for bit, and within 1 ulp of the platform's `std`, over
//! wide ranges; so the wasm build's coefficients are those that calls into its std
//! would give, and the native build's differ from those of glibc's calls only through
//! glibc's last bit. No special values (zero, subnormal,
//! infinity, NaN) are handled: the kernels never pass them where the result is used
//! (their logarithms' arguments are ratios of distances ≥ 1, and the solid angle's
//! complex product is non-zero off the panel plane).

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Sub};

/// Values evaluated together: 4 (two 128-bit registers natively and in wasm).
pub(crate) const LANES: usize = 4;

/// [`LANES`] doubles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct F(pub(crate) [f64; LANES]);

/// [`LANES`] truth values as all-ones or all-zeros bit patterns (as SIMD compares give).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mask([u64; LANES]);

impl Mask {
    /// Lane `l`'s truth.
    #[inline(always)]
    pub(crate) fn lane(self, l: usize) -> bool {
        self.0[l] != 0
    }
}

impl F {
    /// Every lane `v`.
    #[inline(always)]
    pub(crate) fn splat(v: f64) -> F {
        F([v; LANES])
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> F {
        F(std::array::from_fn(|i| f(self.0[i])))
    }

    #[inline(always)]
    fn zip(self, o: F, f: impl Fn(f64, f64) -> f64) -> F {
        F(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }

    #[inline(always)]
    fn compare(self, o: F, f: impl Fn(f64, f64) -> bool) -> Mask {
        Mask(std::array::from_fn(|i| if f(self.0[i], o.0[i]) { u64::MAX } else { 0 }))
    }

    /// √x, correctly rounded (IEEE), lane by lane.
    #[inline(always)]
    pub(crate) fn sqrt(self) -> F {
        self.map(f64::sqrt)
    }

    /// |x|.
    #[inline(always)]
    pub(crate) fn abs(self) -> F {
        self.map(f64::abs)
    }

    /// |self| with the sign of `sign` (the sign bit, so −0 counts as negative).
    #[inline(always)]
    fn copysign(self, sign: F) -> F {
        self.zip(sign, f64::copysign)
    }

    /// self < o.
    #[inline(always)]
    pub(crate) fn lt(self, o: F) -> Mask {
        self.compare(o, |a, b| a < b)
    }

    /// self ≤ o.
    #[inline(always)]
    pub(crate) fn le(self, o: F) -> Mask {
        self.compare(o, |a, b| a <= b)
    }

    /// self > o.
    #[inline(always)]
    pub(crate) fn gt(self, o: F) -> Mask {
        self.compare(o, |a, b| a > b)
    }

    /// self ≥ o.
    #[inline(always)]
    pub(crate) fn ge(self, o: F) -> Mask {
        self.compare(o, |a, b| a >= b)
    }

    #[inline(always)]
    fn bits(self) -> [u64; LANES] {
        std::array::from_fn(|i| self.0[i].to_bits())
    }

    #[inline(always)]
    fn from_bits(b: [u64; LANES]) -> F {
        F(std::array::from_fn(|i| f64::from_bits(b[i])))
    }
}

/// `a` where `m` is set, else `b` (bitwise, so exactly one of the two values).
#[inline(always)]
pub(crate) fn select(m: Mask, a: F, b: F) -> F {
    let (a, b) = (a.bits(), b.bits());
    F::from_bits(std::array::from_fn(|i| (a[i] & m.0[i]) | (b[i] & !m.0[i])))
}

macro_rules! lane_op {
    ($trait:ident, $fn:ident, $op:tt) => {
        impl $trait for F {
            type Output = F;
            #[inline(always)]
            fn $fn(self, o: F) -> F {
                self.zip(o, |a, b| a $op b)
            }
        }
        impl $trait<f64> for F {
            type Output = F;
            #[inline(always)]
            fn $fn(self, o: f64) -> F {
                self.map(|a| a $op o)
            }
        }
        impl $trait<F> for f64 {
            type Output = F;
            #[inline(always)]
            fn $fn(self, o: F) -> F {
                o.map(|b| self $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl BitAnd for Mask {
    type Output = Mask;
    #[inline(always)]
    fn bitand(self, o: Mask) -> Mask {
        Mask(std::array::from_fn(|i| self.0[i] & o.0[i]))
    }
}

impl BitOr for Mask {
    type Output = Mask;
    #[inline(always)]
    fn bitor(self, o: Mask) -> Mask {
        Mask(std::array::from_fn(|i| self.0[i] | o.0[i]))
    }
}

// The constants are given by their bit patterns, as FreeBSD's e_log.c, s_atan.c and
// e_atan2.c give them.
const LN2_HI: f64 = f64::from_bits(0x3fe62e42_fee00000);
const LN2_LO: f64 = f64::from_bits(0x3dea39ef_35793c76);
const LG1: f64 = f64::from_bits(0x3fe55555_55555593);
const LG2: f64 = f64::from_bits(0x3fd99999_9997fa04);
const LG3: f64 = f64::from_bits(0x3fd24924_94229359);
const LG4: f64 = f64::from_bits(0x3fcc71c5_1d8e78af);
const LG5: f64 = f64::from_bits(0x3fc74664_96cb03de);
const LG6: f64 = f64::from_bits(0x3fc39a09_d078c69f);
const LG7: f64 = f64::from_bits(0x3fc2f112_df3e5244);

/// ln x for positive normal x (FreeBSD e_log.c without its special cases): x = 2^k m
/// with m in [√2/2, √2), f = m − 1, s = f/(2 + f), ln m = f − f²/2 + s (f²/2 + R(s²)).
#[inline(always)]
pub(crate) fn ln(x: F) -> F {
    let ix = x.bits();
    // The high word moved so that the exponent counts from √2/2 rather than 1.
    let hx: [u64; LANES] = std::array::from_fn(|i| (ix[i] >> 32) + (0x3ff0_0000 - 0x3fe6_a09e));
    // k + 1023 as a double without an integer conversion (SSE2 has none for 64 bits):
    // 2^52 + n has n in its mantissa.
    let dk = F::from_bits(std::array::from_fn(|i| 0x4330_0000_0000_0000 | (hx[i] >> 20)))
        - (4_503_599_627_370_496.0 + 1023.0);
    let m =
        F::from_bits(std::array::from_fn(|i| (((hx[i] & 0x000f_ffff) + 0x3fe6_a09e) << 32) | (ix[i] & 0xffff_ffff)));
    let f = m - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    s * (hfsq + r) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

const ATAN_HI: [f64; 4] = [
    f64::from_bits(0x3fddac67_0561bb4f), // atan(0.5)
    f64::from_bits(0x3fe921fb_54442d18), // atan(1.0)
    f64::from_bits(0x3fef730b_d281f69b), // atan(1.5)
    f64::from_bits(0x3ff921fb_54442d18), // atan(inf)
];
const ATAN_LO: [f64; 4] = [
    f64::from_bits(0x3c7a2b7f_222f65e2),
    f64::from_bits(0x3c81a626_33145c07),
    f64::from_bits(0x3c700788_7af0cbbd),
    f64::from_bits(0x3c91a626_33145c07),
];
const AT: [f64; 11] = [
    f64::from_bits(0x3fd55555_5555550d),
    f64::from_bits(0xbfc99999_9998ebc4),
    f64::from_bits(0x3fc24924_920083ff),
    f64::from_bits(0xbfbc71c6_fe231671),
    f64::from_bits(0x3fb745cd_c54c206e),
    f64::from_bits(0xbfb3b0f2_af749a6d),
    f64::from_bits(0x3fb10d66_a0d03d51),
    f64::from_bits(0xbfadde2d_52defd9a),
    f64::from_bits(0x3fa97b4b_24760deb),
    f64::from_bits(0xbfa2b444_2c6a6c2f),
    f64::from_bits(0x3f90ad3a_e322da11),
];
const PI: f64 = std::f64::consts::PI;
const TWO_TO_64: f64 = 18_446_744_073_709_551_616.0;
const PI_LO: f64 = f64::from_bits(0x3ca1a626_33145c07);

/// atan a for a ≥ 0 (FreeBSD s_atan.c without its special cases): the argument reduced
/// to |t| < 7/16 about 0, ½, 1, 3/2 or ∞ (the bounds 7/16, 11/16, 19/16, 39/16), each
/// reduction t = (α a − γ)/(γ a + α) with its table's atan chosen by selects.
#[inline(always)]
fn atan_nonnegative(a: F) -> F {
    let bounds = [0.4375, 0.6875, 1.1875, 2.4375];
    let at_least = bounds.map(|b| a.ge(F::splat(b)));
    // s_atan.c's reductions a; (2a − 1)/(2 + a); (a − 1)/(a + 1); (a − 1.5)/(1 + 1.5a);
    // −1/a are all (α a − γ)/(γ a + α).
    let pick = |v: [f64; 5]| {
        let mut r = F::splat(v[0]);
        for j in 0..4 {
            r = select(at_least[j], F::splat(v[j + 1]), r);
        }
        r
    };
    let (alpha, gamma) = (pick([1.0, 2.0, 1.0, 1.0, 0.0]), pick([0.0, 1.0, 1.0, 1.5, 1.0]));
    let hi = pick([0.0, ATAN_HI[0], ATAN_HI[1], ATAN_HI[2], ATAN_HI[3]]);
    let lo = pick([0.0, ATAN_LO[0], ATAN_LO[1], ATAN_LO[2], ATAN_LO[3]]);
    // Exact to s_atan.c's quotient: the products by 0, 1, 2 and the sums with 0 round
    // nothing (1 + 1.5a as 1.5a + 1, a − 1 as a + (−1): the same doubles).
    let t = (alpha * a - gamma) / (gamma * a + alpha);
    let z = t * t;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    // For the first interval (hi = lo = 0) this is t − t (s1 + s2), s_atan.c's own form.
    hi - ((t * (s1 + s2) - lo) - t)
}

/// atan2(y, x) for finite y, x not both zero (FreeBSD e_atan2.c's general case): atan |y/x|
/// carried to the quadrant of (x, y), with π's low part in the second and third.
#[inline(always)]
pub(crate) fn atan2(y: F, x: F) -> F {
    let ratio = (y / x).abs();
    let negative_x = x.lt(F::splat(0.0));
    // e_atan2.c's tests on the high words' exponents: |y/x| beyond about 2^64 is ±π/2
    // whatever x's sign; for x < 0 and |y/x| below about 2^-64 the magnitude is 0
    // before the quadrant's π. Otherwise atan of the ratio. Its test hx + (64 << 20) < hy
    // on the high words of |x|, |y| is, for normal values, the high word of 2^64 |x|
    // below |y|'s, and positive doubles order as their bits: a comparison of doubles
    // with their low words cleared (SIMD has no unsigned 64-bit comparison).
    let high = |v: F| F::from_bits(v.bits().map(|b| b & 0x7fff_ffff_0000_0000));
    let (ax, ay) = (x.abs(), y.abs());
    let huge = high(ax * TWO_TO_64).lt(high(ay));
    let tiny = negative_x & high(ay * TWO_TO_64).lt(high(ax));
    let z = select(tiny, F::splat(0.0), atan_nonnegative(ratio));
    select(huge, F::splat(0.5 * PI), select(negative_x, PI - (z - PI_LO), z)).copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} and {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// A fixed-seed xorshift stream of doubles in [0, 1).
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// ln agrees with the platform's to 1 ulp (each is within 1 ulp of the exact value,
    /// so 2 could occur; none did in these samples and a systematic error would show
    /// as many) over 1 ± 1e-12 (the kernels' far ratios), [1, 1e6] and 1e±300, 10⁵
    /// samples each, and is exact at powers of two.
    #[test]
    fn ln_is_within_an_ulp_of_std() {
        let mut u = uniform(0x5eed);
        let mut worst = 0;
        for _ in 0..100_000 {
            for x in [1.0 + 1e-12 * u(), 1.0 + 1e-6 * u(), 1e6f64.powf(u()), 1e300f64.powf(2.0 * u() - 1.0)] {
                worst = worst.max(ulps(ln(F::splat(x)).0[0], x.ln()));
            }
        }
        assert!(worst <= 1, "worst {worst} ulps");
        for k in -1000..1000 {
            let x = 2f64.powi(k);
            assert_eq!(ln(F::splat(x)).0[0], x.ln(), "2^{k}");
        }
        assert_eq!(ln(F::splat(1.0)).0[0], 0.0);
    }

    /// ln and atan2 are musl's (the `libm` crate's, FreeBSD's algorithms, which Rust's
    /// wasm32 std uses) bit for bit, over the samples of the two tests below: only
    /// their special cases are left out, and no sample needs them.
    #[test]
    fn ln_and_atan2_are_musls_to_the_bit() {
        let mut u = uniform(0x1b1a);
        for _ in 0..100_000 {
            for x in [1.0 + 1e-12 * u(), 1.0 + 1e-6 * u(), 1e6f64.powf(u()), 1e300f64.powf(2.0 * u() - 1.0)] {
                assert_eq!(ln(F::splat(x)).0[0].to_bits(), libm::log(x).to_bits(), "ln {x:e}");
            }
            let (r, t) = (1e20f64.powf(2.0 * u() - 1.0), u());
            let bounds = [0.4375, 0.6875, 1.1875, 2.4375][(4.0 * u()) as usize] * (1.0 + 1e-15 * (u() - 0.5));
            for (y, x) in [(r * t, t), (bounds, 1.0), (0.0, t), (t, 0.0)] {
                for (sy, sx) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let (y, x) = (sy * y, sx * x);
                    let ours = atan2(F::splat(y), F::splat(x)).0[0];
                    assert_eq!(ours.to_bits(), libm::atan2(y, x).to_bits(), "atan2({y:e}, {x:e})");
                }
            }
        }
    }

    /// atan2 agrees with the platform's to 1 ulp in all four quadrants and on the axes
    /// (signed zeros kept), over ratios 1e±20 and near the reduction's interval bounds.
    #[test]
    fn atan2_is_within_an_ulp_of_std() {
        let mut u = uniform(0xa7a2);
        let mut worst = 0;
        for _ in 0..100_000 {
            let (r, t) = (1e20f64.powf(2.0 * u() - 1.0), u());
            let bounds = [0.4375, 0.6875, 1.1875, 2.4375][(4.0 * u()) as usize] * (1.0 + 1e-15 * (u() - 0.5));
            for (y, x) in [(r * t, t), (bounds, 1.0)] {
                for (sy, sx) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let (y, x) = (sy * y, sx * x);
                    worst = worst.max(ulps(atan2(F::splat(y), F::splat(x)).0[0], y.atan2(x)));
                }
            }
        }
        assert!(worst <= 1, "worst {worst} ulps");
        for (y, x) in [(0.0, 1.0), (-0.0, 1.0), (0.0, -1.0), (-0.0, -1.0), (1.0, 0.0), (-1.0, 0.0), (1.0, -0.0)] {
            let (ours, theirs): (f64, f64) = (atan2(F::splat(y), F::splat(x)).0[0], f64::atan2(y, x));
            assert_eq!(ours.to_bits(), theirs.to_bits(), "atan2({y}, {x})");
        }
    }
}
