//! [`Lanes`](super::Lanes) of 2, 4 and 8 as `x86_64` vector registers:
//! their lane-wise operations written as SSE2 (`xmm`, 2 lanes), AVX
//! (`ymm`, 4 lanes) and AVX-512F (`zmm`, 8 lanes) instructions, not left to
//! the compiler's vectorizer.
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
//! 2026-12-25), most of the first `pip install`.
//!
//! SSE2 is part of `x86_64`, so the 2-lane forms run anywhere. The 8-lane
//! forms need AVX-512F: the crate runs `Lanes<8>` only in the copy compiled
//! for it, after the processor was found to have it, and its tests only
//! there. The 4-lane forms need AVX (and FMA for [`Fused`](crate::numeric::mul_add::Fused)): the crate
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
        "Lanes<4> run on a processor without AVX and FMA"
    );
}

/// Whether this processor runs the 8-lane forms (AVX-512F): checked in
/// debug builds before each of them.
#[inline(always)]
pub(super) fn check_avx512() {
    debug_assert!(
        std::arch::is_x86_feature_detected!("avx512f"),
        "Lanes<8> run on a processor without AVX-512F"
    );
}

/// The lane-wise operation `$avx512` (8 lanes), `$avx` (4 lanes) or `$sse`
/// (2 lanes, where given) of the `[f64; L]` operands `$a, ..`, returned as
/// `Self` from the enclosing function where `L` is one of those widths;
/// nothing at another width, whose generic loop follows. `$fused` says the
/// 4-lane form uses FMA (the 8-lane one has it with AVX-512F).
macro_rules! vector {
    ($l:expr, fused = $fused:expr, |$($a:ident),+| avx: $avx:expr, avx512: $avx512:expr, sse: $sse:expr) => {{
        $crate::numeric::lanes::x86::vector!($l, fused = $fused, |$($a),+| avx: $avx, avx512: $avx512);
        if $l == 2 {
            use $crate::numeric::lanes::x86::*;
            // SAFETY: `[f64; L]` is `[f64; 2]` here; SSE2 is part of x86_64.
            return $crate::numeric::lanes::in_registers!(
                $l, _mm_loadu_pd, _mm_storeu_pd, |$($a),+| $sse
            );
        }
    }};
    ($l:expr, fused = $fused:expr, |$($a:ident),+| avx: $avx:expr, avx512: $avx512:expr) => {{
        if $l == 8 {
            use $crate::numeric::lanes::x86::*;
            check_avx512();
            // SAFETY: `[f64; L]` is `[f64; 8]` here; the processor has
            // AVX-512F, as the module docs say.
            return $crate::numeric::lanes::in_registers!(
                $l, _mm512_loadu_pd, _mm512_storeu_pd, |$($a),+| $avx512
            );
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
