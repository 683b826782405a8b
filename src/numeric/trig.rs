//! `sin` and `cos` of the heading together, for the right-hand side's hot
//! path, and `atan`, for the MMG model's drift angle: each written once for
//! one number and for lanes of them.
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
//!
//! [`atan`] is fdlibm's too: `|x|` is mapped into `[0, 7/16)` by one of
//! five reductions chosen by its interval, `x' = (a |x| + b) / (c |x| + d)`
//! with `atan |x| = atan_hi + atan_lo + atan x'` (`atan` of 0, 1/2, 1, 3/2
//! or infinity), and an odd minimax polynomial of degree 23 takes `x'`. The
//! five reductions are fdlibm's operations with their constants chosen lane
//! by lane (`0 |x| + b` and `|x| + 0` are exact), so one path without
//! branches serves all lanes and gives libm's bits (tested).

use crate::numeric::lanes::{Arith, Compare, Lanes};
use crate::numeric::mul_add::{MulAdd, Separate};

/// `(sin x, cos x)` of one number or of lanes of them, within 1 ulp
/// (fdlibm's kernels, `a b + c` evaluated by `A`).
pub(crate) trait SinCos: Sized {
    /// `(sin self, cos self)`.
    fn sin_cos<A: MulAdd>(self) -> (Self, Self);
}

impl SinCos for f64 {
    #[inline(always)]
    fn sin_cos<A: MulAdd>(self) -> (Self, Self) {
        sin_cos_with::<A>(self)
    }
}

impl<const L: usize> SinCos for Lanes<L> {
    #[inline(always)]
    fn sin_cos<A: MulAdd>(self) -> (Self, Self) {
        sin_cos_lanes::<A, L>(self)
    }
}

/// `1.5 2^52`: adding and subtracting it rounds to an integer, whose low
/// mantissa bits then hold it (here and in `exp`).
pub(crate) const TO_INT: f64 = 1.5 / f64::EPSILON;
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
fn reduce<T: Arith>(x: T) -> (T, T, T, T, T) {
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
fn kernels<A: MulAdd, T: Arith>(y0: T, y1: T) -> (T, T) {
    let k = T::splat;
    // A function, not a closure: a closure left out of line loses the FMA
    // of the copy that calls it.
    #[inline(always)]
    fn ma<A: MulAdd, T: Arith>(a: T, b: T, c: T) -> T {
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
    // The quadrant `q = n mod 4`, its half `h = floor(q / 2)` and `q - 2h`,
    // whether sin and cos swap: `quadrant`'s cases as arithmetic on small
    // integers, exact. Signs `1 - 2h` for sin, times `1 - 2 (q - 2h)` for
    // cos: (+, +), (+, -), (-, -), (-, +) in quadrants 0 to 3.
    let k = Lanes::<L>::splat;
    let q = f_n - k(4.0) * (f_n * k(0.25)).floor();
    let h = (q * k(0.5)).floor();
    let odd = q - k(2.0) * h;
    let sin_sign = k(1.0) - k(2.0) * h;
    let cos_sign = sin_sign * (k(1.0) - k(2.0) * odd);
    let (vs, vc) = (odd.where_positive(c, s), odd.where_positive(s, c));
    // Times 1 or -1: exact, the scalar's value or its negation (the fast
    // path has no NaN).
    (vs * sin_sign, vc * cos_sign)
}

/// Whether any lane leaves the fast path ([`fast`], lane by lane, without
/// branches).
#[inline(always)]
fn any_slow<const L: usize>(x: Lanes<L>, f_n: Lanes<L>, y0: Lanes<L>) -> bool {
    let (ax, ay, af) = (x.abs(), y0.abs(), f_n.abs() * Lanes::splat(LOSS));
    // `!(a & b)` in some lane is `!a` in some lane or `!b` in some lane.
    ax.any_fails(Compare::Less, Lanes::splat(MEDIUM)) | ay.any_fails(Compare::AtLeast, af)
}

/// `atan(0.5)`, `atan(1)`, `atan(1.5)` and `atan(inf)` as `hi + lo`.
const ATAN_HI: [f64; 4] = [
    4.636_476_090_008_061e-1,
    std::f64::consts::FRAC_PI_4,
    9.827_937_232_473_29e-1,
    std::f64::consts::FRAC_PI_2,
];
const ATAN_LO: [f64; 4] = [
    2.269_877_745_296_168_7e-17,
    3.061_616_997_868_383e-17,
    1.390_331_103_123_099_8e-17,
    6.123_233_995_736_766e-17,
];
/// fdlibm's `aT`: `atan x = x - x (aT0 x^2 + aT1 x^4 + .. + aT10 x^22)`.
const AT: [f64; 11] = [
    3.333_333_333_333_293e-1,
    -1.999_999_999_987_648_3e-1,
    1.428_571_427_250_346_6e-1,
    -1.111_111_040_546_235_6e-1,
    9.090_887_133_436_507e-2,
    -7.691_876_205_044_83e-2,
    6.661_073_137_387_531e-2,
    -5.833_570_133_790_573_5e-2,
    4.976_877_994_615_932_4e-2,
    -3.653_157_274_421_691_6e-2,
    1.628_582_011_536_578_2e-2,
];
/// Beyond `2^66`, `atan` is `pi/2` rounded; the reduction `-1/x` is kept
/// finite there (so that infinity needs no branch).
const ATAN_HUGE: f64 = 7.378_697_629_483_821e19;

/// fdlibm's reduction for `|x|` in `[0, 7/16)` (and NaN), as a row `[a, b,
/// c, d, hi, lo]` of `x' = (a |x| + b) / (c |x| + d)` and `atan |x| = hi +
/// lo + atan x'`: here `x' = |x|`, `hi = lo = 0`.
const ATAN_SMALL: [f64; 6] = [1.0, 0.0, 0.0, 1.0, 0.0, 0.0];
/// fdlibm's other reductions, rows as in [`ATAN_SMALL`], each from its
/// interval's lower bound ([`Real::by_interval`]): `[7/16, 11/16)` takes
/// `x' = (2|x| - 1) / (2 + |x|)`, `[11/16, 19/16)` `(|x| - 1) / (|x| + 1)`,
/// `[19/16, 39/16)` `(|x| - 1.5) / (1 + 1.5 |x|)`, and beyond `-1 / |x|`
/// (`hi + lo` is `atan` of 1/2, 1, 3/2 and infinity).
const ATAN_REDUCTIONS: [(f64, [f64; 6]); 4] = [
    (0.4375, [2.0, -1.0, 1.0, 2.0, ATAN_HI[0], ATAN_LO[0]]),
    (0.6875, [1.0, -1.0, 1.0, 1.0, ATAN_HI[1], ATAN_LO[1]]),
    (1.1875, [1.0, -1.5, 1.5, 1.0, ATAN_HI[2], ATAN_LO[2]]),
    (2.4375, [0.0, -1.0, 1.0, 0.0, ATAN_HI[3], ATAN_LO[3]]),
];

/// `atan x` (rad, in `[-pi/2, pi/2]`), lane by lane, equal to `libm::atan`
/// (see the module docs).
#[inline(always)]
pub(crate) fn atan<T: Arith>(x: T) -> T {
    // |x|, held below 2^66 (NaN stays NaN: the comparison is false).
    let ax = x.abs().at_most(ATAN_HUGE);
    let [a, b, c, d, hi, lo] = ax.by_interval(ATAN_SMALL, &ATAN_REDUCTIONS);
    let y = (a * ax + b) / (c * ax + d);
    let k = T::splat;
    let z = y * y;
    let w = z * z;
    let s1 = z
        * (k(AT[0])
            + w * (k(AT[2]) + w * (k(AT[4]) + w * (k(AT[6]) + w * (k(AT[8]) + w * k(AT[10]))))));
    let s2 = w * (k(AT[1]) + w * (k(AT[3]) + w * (k(AT[5]) + w * (k(AT[7]) + w * k(AT[9])))));
    // fdlibm's `hi - ((y s - lo) - y)`; with hi = lo = 0 it is `y - y s`
    // to the bit (`0 - v = -v` and `u - v = -(v - u)` are exact).
    let magnitude = hi - ((y * (s1 + s2) - lo) - y);
    magnitude.copysign(x)
}

/// `(sin x, cos x)`, separate multiply and add.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    sin_cos_with::<Separate>(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::lanes::testing::{each_lane_is_the_scalar, ulps, uniform};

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
        assert!(worst_ulps::<crate::numeric::mul_add::Fused>() <= 1);
    }

    /// A group whose other lanes are fast and one lane sits at a bound of the
    /// fast path: that lane still gets its scalar value.
    #[test]
    fn one_lane_at_the_fast_paths_bound_gets_its_scalar_value() {
        use crate::numeric::mul_add::Fused;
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
        use crate::numeric::mul_add::Fused;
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
        if !crate::numeric::lanes::testing::eight_lanes_run() {
            return;
        }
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
            use crate::numeric::mul_add::Fused;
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
        if crate::numeric::lanes::testing::eight_lanes_run() {
            check::<8>(3);
        }
    }

    /// `atan` gives `libm::atan`'s bits over every interval of the
    /// reduction, both sides of each bound, tiny, huge and special values;
    /// and the platform's `atan` within 1 ulp.
    #[test]
    fn atan_is_libms_to_the_bit() {
        let mut next = uniform(11);
        let bounds = [0.4375, 0.6875, 1.1875, 2.4375, ATAN_HUGE];
        for i in 0..400_000 {
            let u = next();
            let x = match i % 5 {
                0 => (u - 0.5) * 6.0,
                1 => (u - 0.5) * 1e3,
                2 => (u - 0.5) * 1e-7,
                3 => bounds[i % 5] * (1.0 + (u - 0.5) * 1e-14),
                _ => (u - 0.5) * 1e22,
            };
            let got = atan(x);
            assert_eq!(got.to_bits(), libm::atan(x).to_bits(), "atan({x:e})");
            assert!(ulps(got, x.atan()) <= 1, "atan({x:e}) vs std");
        }
        for x in [
            0.0,
            -0.0,
            1e-300,
            -5e-324,
            2.0f64.powi(-27),
            // The bounds of the reduction's intervals, and just below them.
            0.4375,
            0.4375f64.next_down(),
            0.6875,
            0.6875f64.next_down(),
            1.1875,
            1.1875f64.next_down(),
            -2.4375,
            2.4375f64.next_down(),
            ATAN_HUGE,
            ATAN_HUGE.next_up(),
            1.0,
            -1.0,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert_eq!(atan(x).to_bits(), libm::atan(x).to_bits(), "atan({x:e})");
        }
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(f64::INFINITY), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(1.0), std::f64::consts::FRAC_PI_4);
    }

    /// Lanes of each width give each lane its scalar `atan` bit for bit.
    #[test]
    fn atan_lanes_of_each_width_equal_the_scalar() {
        each_lane_is_the_scalar!(atan, |u| match (u * 16.0) as u32 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => (u - 0.15) * 1e30,
            _ => (u - 0.5) * 8.0,
        });
    }

    /// `a + b` as a double-double `(hi, lo)`, exactly (Knuth's two-sum).
    fn two_sum(a: f64, b: f64) -> (f64, f64) {
        let s = a + b;
        let bb = s - a;
        (s, (a - (s - bb)) + (b - bb))
    }

    fn dd_add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let (s, e) = two_sum(a.0, b.0);
        two_sum(s, e + a.1 + b.1)
    }

    /// The product's rounding error comes exact from a fused multiply-add.
    fn dd_mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let p = a.0 * b.0;
        two_sum(p, a.0.mul_add(b.0, -p) + (a.0 * b.1 + a.1 * b.0))
    }

    fn dd_div(a: (f64, f64), d: f64) -> (f64, f64) {
        let q = a.0 / d;
        let r = dd_add(a, dd_mul((q, 0.0), (-d, 0.0)));
        two_sum(q, r.0 / d)
    }

    /// `(sin x, cos x)` to about 1e-30, independent of the code under test:
    /// `x` reduced by `pi/2` held in three doubles, then the Taylor series
    /// (20 terms, where 14 reach 1e-32 at `pi/4`) in double-double.
    fn exact_sin_cos(x: f64) -> ((f64, f64), (f64, f64)) {
        const PIO2: [f64; 3] = [
            std::f64::consts::FRAC_PI_2,
            6.123_233_995_736_766e-17,
            -1.497_384_904_859_169_8e-33,
        ];
        let n = (x / std::f64::consts::FRAC_PI_2).round();
        let n_pio2 = dd_add(dd_mul((n, 0.0), (PIO2[0], PIO2[1])), (n * PIO2[2], 0.0));
        let r = dd_add((x, 0.0), (-n_pio2.0, -n_pio2.1));
        let r2 = dd_mul(r, r);
        let (mut s, mut c, mut ts, mut tc) = (r, (1.0, 0.0), r, (1.0, 0.0));
        for k in 1..=20 {
            let k = f64::from(k);
            tc = dd_div(dd_mul(tc, r2), -(2.0 * k - 1.0) * (2.0 * k));
            ts = dd_div(dd_mul(ts, r2), -(2.0 * k) * (2.0 * k + 1.0));
            c = dd_add(c, tc);
            s = dd_add(s, ts);
        }
        let neg = |a: (f64, f64)| (-a.0, -a.1);
        match (n as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, neg(s)),
            2 => (neg(s), neg(c)),
            _ => (neg(c), s),
        }
    }

    /// The distance from `got` to the exact value `(hi, lo)`, in ulps of it.
    fn error_ulps(got: f64, (hi, lo): (f64, f64)) -> f64 {
        ((got - hi) - lo).abs() / (hi.abs().next_up() - hi.abs())
    }

    /// fdlibm's bound, held against the exact value rather than another
    /// library: less than 1 ulp, over |x| <= 60 (quadrants up to 38). (Seen:
    /// at most 0.78 ulp. A kernel that drops a compensation term, such as
    /// cos's `(1 - (1 - z/2)) - z/2` or its `-y0 y1`, reaches 1.4.)
    #[test]
    fn is_within_one_ulp_of_the_exact_value() {
        fn worst<A: MulAdd>() -> f64 {
            let mut next = uniform(5);
            let mut worst = 0.0f64;
            for _ in 0..60_000 {
                let x = (next() - 0.5) * 120.0;
                let (s, c) = sin_cos_with::<A>(x);
                let (es, ec) = exact_sin_cos(x);
                worst = worst.max(error_ulps(s, es)).max(error_ulps(c, ec));
            }
            worst
        }
        let (separate, fused) = (
            worst::<Separate>(),
            worst::<crate::numeric::mul_add::Fused>(),
        );
        assert!(separate < 1.0 && fused < 1.0, "{separate} {fused}");
        // The reference is itself checked: exact at 0; and at x = pi/3 + e
        // (the double nearest pi/3, e = 1.0720817664510910e-16 above it),
        // cos x = 1/2 - (sqrt 3 / 2) e to 1e-32 (the next term is e^2 / 4).
        assert_eq!(exact_sin_cos(0.0), ((0.0, 0.0), (1.0, 0.0)));
        let (hi, lo) = exact_sin_cos(std::f64::consts::FRAC_PI_3).1;
        let e = 1.072_081_766_451_091e-16;
        assert!(
            ((hi - 0.5) + lo + 0.75f64.sqrt() * e).abs() < 1e-31,
            "{hi} {lo}"
        );
    }

    #[test]
    fn special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        assert!(sin_cos(f64::INFINITY).0.is_nan());
        assert_eq!(sin_cos(1e7), libm::sincos(1e7));
        for x in [MEDIUM, -MEDIUM] {
            assert_eq!(sin_cos(x), libm::sincos(x), "x = {x}");
        }
        assert!(sin_cos(-0.0).0 == 0.0);
    }
}
