//! `exp`, written once for one number and for lanes of them, so that a
//! lane of a batch gets bit for bit what its solo run gets (the MMG
//! model's wake fraction `1 - w_P` has an `exp`).
//!
//! The algorithm is fdlibm's (as in musl and the `libm` crate): `x = k ln2
//! + r` with `|r| <= ln2 / 2`, `r = hi - lo` (`k ln2_hi` exact), and
//! `exp(r) = 1 + (r c / (2 - c) - lo + hi)` with `c = r - z (P1 + z P2 + ..
//! + z^4 P5)`, `z = r^2` (a minimax fit of `r (e^r + 1) / (e^r - 1)`,
//! error below `2^-59`), scaled by `2^k`. It takes `k` as `x / ln2` rounded
//! to nearest (adding and subtracting `1.5 2^52`), where fdlibm branches
//! between `k = 0`, `k = +-1` and the general case: the same operations
//! in all three, so one path without branches serves every lane. `2^k` is
//! made from `k`'s bits. Arguments with `|x| > 708` (where `2^k` or the
//! result would leave the normal numbers) and NaN go to `libm::exp`, lane
//! by lane. The tests hold it to `libm::exp` within 1 ulp.

use crate::numeric::lanes::{Arith, Compare};
use crate::numeric::trig::TO_INT;

const INVLN2: f64 = std::f64::consts::LOG2_E;
/// `ln 2` to 32 bits, so that `k LN2HI` is exact for `|k| < 2^20`.
const LN2HI: f64 = 6.931_471_803_691_238e-1;
/// `ln 2 - LN2HI`.
const LN2LO: f64 = 1.908_214_929_270_587_7e-10;
const P1: f64 = 1.666_666_666_666_660_2e-1;
const P2: f64 = -2.777_777_777_701_559_3e-3;
const P3: f64 = 6.613_756_321_437_934e-5;
const P4: f64 = -1.653_390_220_546_525_2e-6;
const P5: f64 = 4.138_136_797_057_238_5e-8;
/// The fast path's bound on `|x|`: within it `|k| <= 1021`, so `2^k` and
/// `e^x` are normal numbers.
const FAST: f64 = 708.0;

/// `e^x`, lane by lane, within 1 ulp of `libm::exp` (see the module docs).
#[inline(always)]
pub(crate) fn exp<T: Arith>(x: T) -> T {
    if x.abs().any_fails(Compare::AtMost, T::splat(FAST)) {
        return x.map(exp_careful);
    }
    let k = T::splat;
    let shifted = x * k(INVLN2) + k(TO_INT);
    let f_k = shifted - k(TO_INT);
    let hi = x - f_k * k(LN2HI);
    let lo = f_k * k(LN2LO);
    let r = hi - lo;
    let z = r * r;
    let c = r - z * (k(P1) + z * (k(P2) + z * (k(P3) + z * (k(P4) + z * k(P5)))));
    let y = k(1.0) + ((r * c / (k(2.0) - c) - lo) + hi);
    // 2^k: the low 12 bits of `shifted`'s are those of 2^51 + k, so
    // (bits + 1023) << 52 is k + 1023 in the exponent field.
    y * shifted.map(|s| f64::from_bits(s.to_bits().wrapping_add(1023) << 52))
}

/// `e^x` for one number: the fast path where it holds, `libm::exp`
/// elsewhere (out of line: it is rare).
#[cold]
#[inline(never)]
fn exp_careful(x: f64) -> f64 {
    if x.abs() <= FAST {
        exp(x)
    } else {
        libm::exp(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::lanes::testing::{each_lane_is_the_scalar, ulps, uniform};
    use crate::numeric::lanes::Lanes;

    #[test]
    fn agrees_with_libm_and_the_platform_within_one_ulp() {
        let mut next = uniform(7);
        for i in 0..400_000 {
            let u = next();
            let x = match i % 4 {
                0 => (u - 0.5) * 2.0,
                1 => (u - 0.5) * 60.0,
                2 => (u - 0.5) * 2.0 * FAST,
                // Near the multiples of ln2 / 2 where k changes.
                _ => {
                    (f64::from(i % 2000) - 1000.0 + 0.5) * std::f64::consts::LN_2
                        + (u - 0.5) * 1e-12
                }
            };
            let e = exp(x);
            let d = ulps(e, libm::exp(x)).max(ulps(e, x.exp()));
            assert!(
                d <= 1,
                "exp({x:e}) = {e:e}: libm {:e}, std {:e}",
                libm::exp(x),
                x.exp()
            );
        }
    }

    #[test]
    fn special_and_edge_values() {
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-0.0), 1.0);
        // e itself: fdlibm's (and libm's) value is 1 ulp above the nearest.
        assert_eq!(exp(1.0).to_bits(), libm::exp(1.0).to_bits());
        assert!(ulps(exp(1.0), std::f64::consts::E) <= 1);
        assert!(exp(f64::NAN).is_nan());
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp(710.0), f64::INFINITY);
        assert_eq!(exp(-746.0), 0.0);
        // Just outside the fast path: libm's subnormal result and its
        // largest finite ones.
        for x in [-740.0, -FAST.next_up(), FAST.next_up(), 709.78] {
            assert_eq!(exp(x).to_bits(), libm::exp(x).to_bits(), "exp({x})");
        }
        // At the fast path's edges, 2^k is still normal.
        for x in [-FAST, FAST] {
            assert!(ulps(exp(x), libm::exp(x)) <= 1, "exp({x})");
        }
        // Tiny arguments: 1 + x rounded.
        assert_eq!(exp(1e-300), 1.0);
        assert_eq!(exp(-3e-17), 1.0);
        assert_eq!(exp(2.0 * f64::EPSILON), 1.0 + 2.0 * f64::EPSILON);
    }

    /// Lanes of each width the batches use give each lane bit for bit its
    /// scalar value, with lanes off the fast path (NaN, infinities, beyond
    /// `FAST`) mixed into groups of fast ones.
    #[test]
    fn lanes_of_each_width_equal_the_scalar() {
        each_lane_is_the_scalar!(exp, |u| match (u * 16.0) as u32 {
            0 => f64::NAN,
            1 => (u - 0.03) * 3e4,
            2 => f64::NEG_INFINITY,
            _ => (u - 0.5) * 30.0,
        });
        // A lane on the fast path's bound, in a group sent lane by lane to
        // the careful function by another.
        let xs = Lanes([f64::NAN, FAST, -FAST, 0.5]);
        for (g, &x) in exp(xs).0.iter().zip(&xs.0).skip(1) {
            assert_eq!(g.to_bits(), exp(x).to_bits(), "exp({x})");
        }
    }
}
