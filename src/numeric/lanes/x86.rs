//! [`Lanes`](super::Lanes) of 2, 4 and 8 as `x86_64` vector registers:
//! their lane-wise operations written as SSE2 (`xmm`, 2 lanes) and AVX
//! (`ymm`, 4 lanes; 8 lanes as two of them) instructions, not left to the
//! compiler's vectorizer.
//!
//! Lane-wise code written as loops over `[f64; L]` depends on LLVM's SLP
//! vectorizer turning each unrolled loop back into one vector instruction,
//! and in a large function it does so for some expressions and not others:
//! in the ships' RK4 lanes a fat-LTO build left most of the MMG force
//! scalar, a default-profile build most of `exp`. Written as intrinsics,
//! every operation is one vector instruction whatever the function's size.
//!
//! Each intrinsic is the IEEE operation of the scalar code, lane by lane
//! (`vaddpd` is `addsd` in each lane, `vfmadd` is `f64::mul_add`, `vsqrtpd`
//! is `f64::sqrt`; negation, `abs` and `copysign` act on the sign bit as
//! `f64`'s do; comparisons are the ordered ones, false for NaN), so the
//! lanes keep their bit-for-bit agreement with the scalar code.
//!
//! Eight lanes were once loops for the vectorizer: in the AVX-512 copy of
//! the vessels' lane loops, LLVM's unrolling of them took 282 s of the 367 s
//! a release build of the crate spent optimising (`-Z llvm-time-trace`,
//! 2026-12-25), most of the first `pip install`. As two `ymm` halves they
//! are the 4-lane instructions twice, in two independent chains.
//!
//! SSE2 is part of `x86_64`, so the 2-lane forms run anywhere. The 4- and
//! 8-lane forms need AVX (and FMA for [`Fused`](crate::numeric::mul_add::Fused)): the crate
//! runs `Lanes<4>` only in code compiled for AVX and FMA after the
//! processor was found to have them (`batch::lanes`), and in its tests,
//! which therefore need an AVX and FMA processor (every `x86_64` one since
//! about 2013). Debug builds check it at every operation.

pub(super) use std::arch::x86_64::*;

/// Whether this processor runs the 4-lane forms: checked in debug builds
/// before each of them (see the module docs).
#[inline(always)]
pub(super) fn check_avx(fused: bool) {
    debug_assert!(
        std::arch::is_x86_feature_detected!("avx")
            && (!fused || std::arch::is_x86_feature_detected!("fma")),
        "Lanes<4> or Lanes<8> run on a processor without AVX and FMA"
    );
}

/// The lane-wise operation `$avx` (4 lanes) or `$sse` (2 lanes, where
/// given) of the `[f64; L]` operands `$a, ..`, returned as `Self` from the
/// enclosing function where `L` is one of those widths; nothing at another
/// width, whose generic loop follows. `$fused` says the 4-lane form uses
/// FMA.
macro_rules! vector {
    ($l:expr, fused = $fused:expr, |$($a:ident),+| avx: $avx:expr, sse: $sse:expr) => {{
        $crate::numeric::lanes::x86::vector!($l, fused = $fused, |$($a),+| avx: $avx);
        if $l == 2 {
            use $crate::numeric::lanes::x86::*;
            // SAFETY: `[f64; L]` is `[f64; 2]` here; SSE2 is part of x86_64.
            return $crate::numeric::lanes::in_registers!(
                $l, _mm_loadu_pd, _mm_storeu_pd, |$($a),+| $sse
            );
        }
    }};
    ($l:expr, fused = $fused:expr, |$($a:ident),+| avx: $avx:expr) => {{
        if $l == 8 {
            use $crate::numeric::lanes::x86::*;
            check_avx($fused);
            // SAFETY: `[f64; L]` is `[f64; 8]` here, its halves read and
            // written at offsets 0 and 4; the processor has AVX (and FMA
            // where `$fused`), as the module docs say.
            #[allow(unused_unsafe)]
            return Self(unsafe {
                let mut out = [0.0; $l];
                {
                    $(let $a = _mm256_loadu_pd($a.as_ptr());)+
                    _mm256_storeu_pd(out.as_mut_ptr(), $avx);
                }
                {
                    $(let $a = _mm256_loadu_pd($a.as_ptr().add(4));)+
                    _mm256_storeu_pd(out.as_mut_ptr().add(4), $avx);
                }
                out
            });
        }
        if $l == 4 {
            use $crate::numeric::lanes::x86::*;
            check_avx($fused);
            // SAFETY: `[f64; L]` is `[f64; 4]` here; the processor has AVX
            // (and FMA where `$fused`), as the module docs say.
            return $crate::numeric::lanes::in_registers!(
                $l, _mm256_loadu_pd, _mm256_storeu_pd, |$($a),+| $avx
            );
        }
    }};
}
pub(super) use vector;
