//! `sin` and `cos` of the heading together, for the right-hand side's hot
//! path.
//!
//! The algorithm is fdlibm's (as in musl and the `libm` crate): arguments
//! within `pi/4` go straight to the minimax kernels; others are reduced by
//! `pi/2` in Cody and Waite's three-part form first. It drops `libm::sincos`'s
//! case analysis for small multiples of `pi/2`, taking the medium reduction
//! for every `pi/4 < |x| < 2^19 pi/2`, and is inlined into the right-hand
//! side (which made W1 about 15 % faster than calling `libm::sincos`). Larger
//! and non-finite arguments go to `libm::sincos`. The tests hold it to
//! `libm::sincos` within 1 ulp.

const TO_INT: f64 = 1.5 / f64::EPSILON;
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_1T: f64 = 6.077_100_506_506_192e-11;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_6e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
const PIO2_3T: f64 = 8.478_427_660_368_9e-32;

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

/// Below this, the medium reduction is exact enough (fdlibm's bound).
const MEDIUM: f64 = 823_549.6;

#[inline(always)]
fn exponent(x: f64) -> i32 {
    ((x.to_bits() >> 52) & 0x7ff) as i32
}

/// Large and non-finite arguments, kept out of line so that the common path
/// stays small enough to inline.
#[cold]
#[inline(never)]
fn sin_cos_large(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `x = n pi/2 + y0 + y1` with `|y0 + y1| <= pi/4` (fdlibm's medium case).
#[inline(always)]
fn reduce(x: f64) -> (u32, f64, f64) {
    let shifted = x * INV_PIO2 + TO_INT;
    let f_n = shifted - TO_INT;
    // The quadrant sits in the low bits of the shifted value's mantissa.
    let n = shifted.to_bits() as u32;
    let mut r = x - f_n * PIO2_1;
    let mut w = f_n * PIO2_1T;
    let mut y0 = r - w;
    let ex = exponent(x);
    if ex - exponent(y0) > 16 {
        let t = r;
        w = f_n * PIO2_2;
        r = t - w;
        w = f_n * PIO2_2T - ((t - r) - w);
        y0 = r - w;
        if ex - exponent(y0) > 49 {
            let t = r;
            w = f_n * PIO2_3;
            r = t - w;
            w = f_n * PIO2_3T - ((t - r) - w);
            y0 = r - w;
        }
    }
    let y1 = (r - y0) - w;
    (n, y0, y1)
}

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < MEDIUM) {
        return sin_cos_large(x);
    }
    let (n, y0, y1) = if x.abs() <= std::f64::consts::FRAC_PI_4 {
        // Already reduced (fdlibm's first case).
        (0, x, 0.0)
    } else {
        reduce(x)
    };
    // Kernels on the reduced argument y0 + y1, |y0 + y1| <= pi/4.
    let z = y0 * y0;
    let zz = z * z;
    let rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
    let v = z * y0;
    let s = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1);
    let rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_hz = 1.0 - hz;
    let c = one_hz + (((1.0 - one_hz) - hz) + (z * rc - y0 * y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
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

    #[test]
    fn agrees_with_libm_within_one_ulp() {
        let mut x: f64 = 0.123_456_789;
        let mut worst = 0;
        for i in 0..400_000 {
            // A spread of magnitudes, signs, and points near multiples of pi/2.
            x = (x * 1_103_515.245 + 0.123_45).rem_euclid(2.0);
            let arg = match i % 4 {
                0 => x - 1.0,
                1 => (x - 1.0) * 60.0,
                2 => (x - 1.0) * MEDIUM,
                _ => (i as f64 / 8.0).round() * std::f64::consts::FRAC_PI_2 + (x - 1.0) * 1e-9,
            };
            let (s, c) = sin_cos(arg);
            let (ls, lc) = libm::sincos(arg);
            worst = worst.max(ulps(s, ls)).max(ulps(c, lc));
            assert!(
                ulps(s, ls) <= 1 && ulps(c, lc) <= 1,
                "x = {arg:e}: ({s}, {c}) vs ({ls}, {lc})"
            );
        }
        assert!(worst <= 1);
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
