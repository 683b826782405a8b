//! `sin` and `cos` of the heading together, for the right-hand side's hot
//! path.
//!
//! The algorithm is fdlibm's (as in musl and the `libm` crate): the argument
//! is reduced by `pi/2` in Cody and Waite's form, `x = n pi/2 + y0 + y1` with
//! `|y0 + y1| <= pi/4`, and the minimax kernels take `y0 + y1`. The hot path
//! keeps only fdlibm's first reduction stage, which is exact for `n = 0`
//! (`|x| <= pi/4`) and accurate to `|n| 1.4e-26` otherwise, and one branch
//! guards it: arguments that are not finite, are `2^19 pi/2` or larger, or
//! lie so close to a multiple of `pi/2` that the first stage would leave the
//! reduced argument with a relative error above `2^-60`
//! (`|y0| < 2^-24 |n|`) go to `libm::sincos`. It is inlined into the
//! right-hand side; the tests hold it to `libm::sincos` within 1 ulp.

use crate::lanes::{Lanes, Real};
use crate::mul_add::{MulAdd, Separate};

const TO_INT: f64 = 1.5 / f64::EPSILON;
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of `pi/2`, so that `n PIO2_1` is exact for `|n| < 2^20`.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
/// `pi/2 - PIO2_1`.
const PIO2_1T: f64 = 6.077_100_506_506_192e-11;

const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;

const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// Below this (`2^19 pi/2`, fdlibm's bound), `n PIO2_1` is exact.
const MEDIUM: f64 = 823_549.6;
/// The fast path needs `|y0| >= LOSS |n|`: the first stage's error, at most
/// `|n| 1.4e-26`, is then below `2^-60 |y0|`.
const LOSS: f64 = 5.960_464_477_539_063e-8; // 2^-24

/// The arguments the fast path leaves, kept out of line so that the common
/// path stays small enough to inline.
#[cold]
#[inline(never)]
fn sin_cos_careful(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// The first stage of the reduction, `x = n pi/2 + (r - w)`: the shifted
/// value (whose low mantissa bits hold `n`), `n` as a float, `r` and `w`,
/// and `y0 = r - w` rounded.
#[inline(always)]
fn reduce<T: Real>(x: T) -> (T, T, T, T, T) {
    let shifted = x * T::splat(INV_PIO2) + T::splat(TO_INT);
    let f_n = shifted - T::splat(TO_INT);
    // Exact: n PIO2_1 is, and x lies within pi/4 of it.
    let r = x - f_n * T::splat(PIO2_1);
    let w = f_n * T::splat(PIO2_1T);
    (shifted, f_n, r, w, r - w)
}

/// Whether the fast path holds for `x` (see the module docs).
#[inline(always)]
fn fast(x: f64, f_n: f64, y0: f64) -> bool {
    // `&`, not `&&`: no branch, so that lanes of it vectorize.
    (x.abs() < MEDIUM) & (y0.abs() >= LOSS * f_n.abs())
}

/// fdlibm's kernels: `(sin, cos)` of `y0 + y1`, `|y0 + y1| <= pi/4`, by
/// Horner: `rs = S2 + z S3 + .. + z^4 S6`, `rc = z (C1 + z C2 + .. + z^5 C6)`.
#[inline(always)]
fn kernels<A: MulAdd, T: Real>(y0: T, y1: T) -> (T, T) {
    let k = T::splat;
    // A function, not a closure: a closure left out of line loses the FMA
    // of the copy that calls it.
    #[inline(always)]
    fn ma<A: MulAdd, T: Real>(a: T, b: T, c: T) -> T {
        a.mul_add::<A>(b, c)
    }
    let ma = ma::<A, T>;
    let z = y0 * y0;
    let rs = ma(z, ma(z, ma(z, ma(z, k(S6), k(S5)), k(S4)), k(S3)), k(S2));
    let rc = z * ma(
        z,
        ma(z, ma(z, ma(z, ma(z, k(C6), k(C5)), k(C4)), k(C3)), k(C2)),
        k(C1),
    );
    let v = z * y0;
    let s = y0 - (ma(z, ma(-v, rs, k(0.5) * y1), -y1) - v * k(S1));
    let hz = k(0.5) * z;
    let one_hz = k(1.0) - hz;
    let c = one_hz + (((k(1.0) - one_hz) - hz) + ma(z, rc, -(y0 * y1)));
    (s, c)
}

/// `(sin x, cos x)` from the kernels' values on the reduced argument and the
/// quadrant `n mod 4`.
#[inline(always)]
fn quadrant(n: u32, s: f64, c: f64) -> (f64, f64) {
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `(sin x, cos x)`, with `a b + c` evaluated by `A` in the kernels.
#[inline(always)]
pub(crate) fn sin_cos_with<A: MulAdd>(x: f64) -> (f64, f64) {
    let (shifted, f_n, r, w, y0) = reduce(x);
    if !fast(x, f_n, y0) {
        return sin_cos_careful(x);
    }
    let (s, c) = kernels::<A, f64>(y0, (r - y0) - w);
    quadrant(shifted.to_bits() as u32, s, c)
}

/// [`sin_cos_with`] lane by lane: the same operations, so each lane gets
/// exactly what the scalar function gives for it. Without branches while
/// every lane takes the fast path: the quadrant `n mod 4` is taken from `n`
/// as a float, and the swap and signs are selections.
#[inline(always)]
pub(crate) fn sin_cos_lanes<A: MulAdd, const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
    let (_, f_n, r, w, y0) = reduce(x);
    let (s, c) = kernels::<A, Lanes<L>>(y0, (r - y0) - w);
    if any_slow(x, f_n, y0) {
        let (mut sin, mut cos) = (s, c);
        for i in 0..L {
            (sin.0[i], cos.0[i]) = sin_cos_with::<A>(x.0[i]);
        }
        return (sin, cos);
    }
    let (mut sin, mut cos) = (s, c);
    for i in 0..L {
        let q = f_n.0[i] - 4.0 * (f_n.0[i] * 0.25).floor();
        let odd = (q == 1.0) | (q == 3.0);
        let (vs, vc) = if odd {
            (c.0[i], s.0[i])
        } else {
            (s.0[i], c.0[i])
        };
        sin.0[i] = if q >= 2.0 { -vs } else { vs };
        cos.0[i] = if (q == 1.0) | (q == 2.0) { -vc } else { vc };
    }
    (sin, cos)
}

/// Whether any lane leaves the fast path ([`fast`], lane by lane, without
/// branches).
#[inline(always)]
fn any_slow<const L: usize>(x: Lanes<L>, f_n: Lanes<L>, y0: Lanes<L>) -> bool {
    let (ax, ay, af) = (x.abs(), y0.abs(), f_n.abs() * Lanes::splat(LOSS));
    let mut slow = 0u32;
    for i in 0..L {
        slow |= u32::from(!((ax.0[i] < MEDIUM) & (ay.0[i] >= af.0[i])));
    }
    slow != 0
}

/// `(sin x, cos x)`, separate multiply and add.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    sin_cos_with::<Separate>(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let (a, b) = (a.to_bits() as i64, b.to_bits() as i64);
        a.abs_diff(b)
    }

    /// The worst distance to `libm::sincos`, in ulps, over a spread of
    /// magnitudes and signs and of points near multiples of `pi/2`, on both
    /// sides of the fast path's bound.
    fn worst_ulps<A: MulAdd>() -> u64 {
        let mut x: f64 = 0.123_456_789;
        let mut worst = 0;
        for i in 0..400_000 {
            x = (x * 1_103_515.245 + 0.123_45).rem_euclid(2.0);
            let arg = match i % 5 {
                0 => x - 1.0,
                1 => (x - 1.0) * 60.0,
                2 => (x - 1.0) * MEDIUM,
                3 => (i as f64 / 8.0).round() * std::f64::consts::FRAC_PI_2 + (x - 1.0) * 1e-9,
                _ => f64::from(i % 1000) * std::f64::consts::FRAC_PI_2 + (x - 1.0) * 1e-5,
            };
            let (s, c) = sin_cos_with::<A>(arg);
            let (ls, lc) = libm::sincos(arg);
            let e = ulps(s, ls).max(ulps(c, lc));
            assert!(e <= 1, "x = {arg:e}: ({s}, {c}) vs ({ls}, {lc})");
            worst = worst.max(e);
        }
        worst
    }

    #[test]
    fn agrees_with_libm_within_one_ulp() {
        assert!(worst_ulps::<Separate>() <= 1);
        // Fused is exact in any build (a library call without FMA).
        assert!(worst_ulps::<crate::mul_add::Fused>() <= 1);
    }

    /// A group whose other lanes are fast and one lane sits at a bound of the
    /// fast path: that lane still gets its scalar value.
    #[test]
    fn one_lane_at_the_fast_paths_bound_gets_its_scalar_value() {
        use crate::mul_add::Fused;
        for edge in [MEDIUM, -MEDIUM, MEDIUM.next_down(), 2.0 * PIO2_1] {
            let (s, c) = sin_cos_lanes::<Fused, 2>(Lanes([0.3, edge]));
            let (se, ce) = sin_cos_with::<Fused>(edge);
            assert_eq!(
                (s.0[1].to_bits(), c.0[1].to_bits()),
                (se.to_bits(), ce.to_bits())
            );
            assert_eq!((s.0[0], c.0[0]), sin_cos_with::<Fused>(0.3));
        }
    }

    #[test]
    fn lanes_give_each_lane_its_scalar_value() {
        use crate::mul_add::Fused;
        let xs = [
            0.3,
            -2.0,
            1e7,
            f64::NAN,
            7.0 * std::f64::consts::FRAC_PI_2,
            19.68,
            -0.0,
            std::f64::consts::FRAC_PI_4,
        ];
        let (s, c) = sin_cos_lanes::<Fused, 8>(Lanes(xs));
        for (i, &x) in xs.iter().enumerate() {
            let (si, ci) = sin_cos_with::<Fused>(x);
            assert_eq!(s.0[i].to_bits(), si.to_bits(), "sin {x}");
            assert_eq!(c.0[i].to_bits(), ci.to_bits(), "cos {x}");
        }
    }

    /// Lanes of every width the batches use give each lane bit for bit its
    /// scalar value (so within 1 ulp of libm, above), over random arguments
    /// mixing fast and careful lanes in one group.
    #[test]
    fn lanes_of_each_width_equal_the_scalar_over_random_arguments() {
        fn check<const L: usize>(seed: u64) {
            use crate::mul_add::Fused;
            let mut state = seed;
            let mut next = || {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1);
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            for _ in 0..20_000 {
                let xs = Lanes::<L>::from_fn(|_| {
                    let u = next();
                    match (u * 4.0) as u32 {
                        0 => (u - 0.1) * 8.0,
                        1 => (u - 0.4) * 2e3,
                        2 => (u * 1e3).round() * std::f64::consts::FRAC_PI_2 + (u - 0.6) * 1e-7,
                        _ => (u - 0.9) * 4e6,
                    }
                });
                let (s, c) = sin_cos_lanes::<Fused, L>(xs);
                for (i, &x) in xs.0.iter().enumerate() {
                    let (si, ci) = sin_cos_with::<Fused>(x);
                    assert_eq!(
                        (s.0[i].to_bits(), c.0[i].to_bits()),
                        (si.to_bits(), ci.to_bits())
                    );
                }
            }
        }
        check::<2>(1);
        check::<4>(2);
        check::<8>(3);
    }

    #[test]
    fn special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        assert!(sin_cos(f64::INFINITY).0.is_nan());
        assert_eq!(sin_cos(1e7), libm::sincos(1e7));
        assert!(sin_cos(-0.0).0 == 0.0);
    }
}
