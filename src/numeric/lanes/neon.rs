//! [`Lanes`](super::Lanes) of 2 as `aarch64` NEON registers (`float64x2_t`):
//! their lane-wise operations written as NEON instructions, not left to
//! the compiler's vectorizer, as [`x86`](super)'s are on `x86_64` (its
//! module docs say why).
//!
//! Each intrinsic is the IEEE operation of the scalar code, lane by lane
//! (`fadd`, `fmul`, `fdiv`, `fsqrt`, `frintm` for `floor`, `fmla` for
//! `f64::mul_add`; `fneg` and `fabs` act on the sign bit as `f64`'s
//! negation and `abs` do; comparisons are the ordered ones, false for NaN;
//! `min` is not used, since NEON's `fmin` returns NaN where either operand
//! is one and the scalar's choice does not), so the lanes keep their
//! bit-for-bit agreement with the scalar code. NEON, FMA included, is part
//! of every `aarch64` processor: these run anywhere the crate does there.

pub(super) use std::arch::aarch64::*;

use super::{Compare, Lanes};

/// The lane-wise operation `$neon` of the `[f64; L]` operands `$a, ..`,
/// returned as `Self` from the enclosing function where `L` is 2; nothing
/// at another width (or without `$neon`), whose generic loop follows.
macro_rules! vector {
    ($l:expr, |$($a:ident),+| $neon:expr) => {{
        if $l == 2 {
            use $crate::numeric::lanes::neon::*;
            // SAFETY: `[f64; L]` is `[f64; 2]` here; NEON is part of
            // aarch64.
            return $crate::numeric::lanes::in_registers!($l, vld1q_f64, vst1q_f64, |$($a),+| $neon);
        }
    }};
    ($l:expr, |$($a:ident),+|) => {};
}
pub(super) use vector;

/// [`Real::any_fails`](super::Real::any_fails) of 2 lanes: whether `cmp`
/// fails in a lane of `a` against `bound` (ordered comparisons: it fails
/// where either is NaN); `None` at another width.
#[inline(always)]
pub(super) fn any_fails<const L: usize>(
    a: &[f64; L],
    cmp: Compare,
    bound: &[f64; L],
) -> Option<bool> {
    if L != 2 {
        return None;
    }
    // SAFETY: `[f64; L]` is `[f64; 2]` here; NEON is part of aarch64.
    #[allow(unused_unsafe)]
    let held = unsafe {
        let (a, b) = (vld1q_f64(a.as_ptr()), vld1q_f64(bound.as_ptr()));
        let holds = match cmp {
            Compare::Less => vcltq_f64(a, b),
            Compare::AtMost => vcleq_f64(a, b),
            Compare::AtLeast => vcgeq_f64(a, b),
        };
        // All ones in both lanes where both hold.
        vminvq_u32(vreinterpretq_u32_u64(holds))
    };
    Some(held != u32::MAX)
}

/// [`Real::by_interval`](super::Real::by_interval) of 2 lanes: each bound
/// compared once, each constant a selection; `None` at another width.
#[inline(always)]
pub(super) fn by_interval<const L: usize, const B: usize, const R: usize>(
    x: &[f64; L],
    below: &[f64; R],
    rows: &[(f64, [f64; R]); B],
) -> Option<[Lanes<L>; R]> {
    if L != 2 {
        return None;
    }
    // SAFETY: `[f64; L]` is `[f64; 2]` here, read and written unaligned;
    // NEON is part of aarch64. (Plain loops, not `array::map`, which is not
    // always inlined.)
    #[allow(unused_unsafe)]
    unsafe {
        let x = vld1q_f64(x.as_ptr());
        let mut chosen = [vdupq_n_f64(0.0); R];
        for (c, &v) in chosen.iter_mut().zip(below) {
            *c = vdupq_n_f64(v);
        }
        for (bound, row) in rows {
            // `x >= bound`, ordered: false for NaN.
            let above = vcgeq_f64(x, vdupq_n_f64(*bound));
            for (c, &v) in chosen.iter_mut().zip(row) {
                *c = vbslq_f64(above, vdupq_n_f64(v), *c);
            }
        }
        let mut out = [Lanes([0.0; L]); R];
        for (o, c) in out.iter_mut().zip(chosen) {
            vst1q_f64(o.0.as_mut_ptr(), c);
        }
        Some(out)
    }
}
