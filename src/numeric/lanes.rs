//! Numbers the right-hand side is written over: one `f64`, or [`Lanes`] of
//! them, one per trajectory, so that a batch advances several trajectories
//! with each instruction (SIMD).
//!
//! Every operation on [`Lanes`] is the same IEEE operation, lane by lane, as
//! on `f64`; code written once over [`Arith`] therefore gives in each lane
//! exactly, bit for bit, what it gives for that lane's numbers alone.
//!
//! On `x86_64`, 2, 4 and 8 lanes are written as vector instructions ([`x86`]:
//! SSE2, AVX and AVX-512F), on `aarch64` 2 lanes ([`neon`]), so that each operation
//! is one instruction however large the function it is inlined into; other
//! widths are loops the compiler vectorizes. An operation meant for
//! vectors therefore belongs here, as a method of [`Arith`], not in a loop
//! over a lane's numbers elsewhere.

use std::ops::{Add, Div, Mul, Neg, Sub};

use nalgebra::SVector;

use crate::numeric::mul_add::MulAdd;

#[cfg(target_arch = "aarch64")]
mod neon;
#[cfg(target_arch = "x86_64")]
mod x86;

/// `return`s the lane-wise operation written in vector instructions where
/// the target has them at this width ([`x86`]'s `avx512` for 8 lanes,
/// `avx` for 4 and `sse` for 2, [`neon`]'s for 2); nothing elsewhere, where
/// the generic loop after it runs.
macro_rules! vector {
    (
        $l:expr, fused = $fused:expr, |$($a:ident),+|
        avx: $avx:expr, avx512: $avx512:expr $(, sse: $sse:expr)? $(, neon: $neon:expr)?
    ) => {
        #[cfg(target_arch = "x86_64")]
        x86::vector!($l, fused = $fused, |$($a),+| avx: $avx, avx512: $avx512 $(, sse: $sse)?);
        #[cfg(target_arch = "aarch64")]
        neon::vector!($l, |$($a),+| $($neon)?);
    };
}

/// `Self` of `$op` on the `[f64; $l]` operands `$a, ..` loaded by `$load`
/// (unaligned) into registers, stored back by `$store`: unsafe, the
/// caller's width and processor being those of the instructions (which
/// the caller brings into scope).
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
macro_rules! in_registers {
    ($l:expr, $load:ident, $store:ident, |$($a:ident),+| $op:expr) => {{
        #[allow(unused_unsafe)]
        Self(unsafe {
            $(let $a = $load($a.as_ptr());)+
            let mut out = [0.0; $l];
            $store(out.as_mut_ptr(), $op);
            out
        })
    }};
}
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
pub(crate) use in_registers;

/// The arithmetic the right-hand side needs of its numbers, one `f64` or
/// [`Lanes`] of them; with `sin` and `cos` ([`SinCos`](super::trig::SinCos))
/// it makes a [`Real`](super::Real).
pub(crate) trait Arith:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// `|x|`.
    fn abs(self) -> Self;
    /// `self b + c`, evaluated by `A`.
    fn mul_add<A: MulAdd>(self, b: Self, c: Self) -> Self;
    /// `f` of each lane: for what has no lane-wise instruction (a choice
    /// among constants by comparisons, bits made into a number); written
    /// without branches, the compiler vectorizes it.
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
    /// Whether `self cmp bound` fails in any lane (a NaN fails every
    /// comparison): a fast path's test, one branch for all lanes.
    fn any_fails(self, cmp: Compare, bound: Self) -> bool;
    /// `bound` where `self > bound`, `self` elsewhere (NaN included).
    fn at_most(self, bound: f64) -> Self;
    /// `|self|` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// `sqrt self`, correctly rounded (IEEE 754).
    fn sqrt(self) -> Self;
    /// `a` where `self > 0`, `b` elsewhere (NaN included), lane by lane:
    /// a coefficient chosen by a sign.
    fn where_positive(self, a: Self, b: Self) -> Self;
    /// The row of `rows` (pairs of a lower bound, ascending, and a row of
    /// constants) whose interval holds `self`, lane by lane: the row of
    /// the last bound `<= self`, `below` under the first bound (NaN
    /// included). A choice among constants by comparisons, without
    /// branches over lanes.
    fn by_interval<const B: usize, const R: usize>(
        self,
        below: [f64; R],
        rows: &[(f64, [f64; R]); B],
    ) -> [Self; R];
}

/// A comparison of two numbers `a cmp b`, false where either is NaN.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Compare {
    /// `a < b`.
    Less,
    /// `a <= b`.
    AtMost,
    /// `a >= b`.
    AtLeast,
}

impl Compare {
    /// `a cmp b`.
    #[inline(always)]
    fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Compare::Less => a < b,
            Compare::AtMost => a <= b,
            Compare::AtLeast => a >= b,
        }
    }
}

/// A state vector the Runge-Kutta stage sums are written over: one state
/// (`SVector<f64, N>`) or one per lane (`[Lanes<L>; N]`).
pub(crate) trait StateVector: Copy {
    /// A step size: one `f64`, or one per lane ([`Lanes`]).
    type Step: Copy;
    /// `y + a x`, component by component.
    fn axpy<A: MulAdd>(a: f64, x: &Self, y: &Self) -> Self;
    /// `w x`, component by component.
    fn scaled(&self, w: f64) -> Self;
    /// `y + h x` with the step size `h` (per lane for lanes).
    fn axpy_step<A: MulAdd>(h: Self::Step, x: &Self, y: &Self) -> Self;
    /// `h x` with the step size `h` (per lane for lanes).
    fn scaled_step(&self, h: Self::Step) -> Self;
    /// `x` as a step size or a time (in every lane for lanes).
    fn step_of(x: f64) -> Self::Step;
}

impl<const N: usize> StateVector for SVector<f64, N> {
    type Step = f64;
    #[inline(always)]
    fn axpy_step<A: MulAdd>(h: f64, x: &Self, y: &Self) -> Self {
        <Self as StateVector>::axpy::<A>(h, x, y)
    }
    #[inline(always)]
    fn scaled_step(&self, h: f64) -> Self {
        self * h
    }
    #[inline(always)]
    fn step_of(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn axpy<A: MulAdd>(a: f64, x: &Self, y: &Self) -> Self {
        crate::numeric::mul_add::axpy::<A, N>(a, x, y)
    }
    #[inline(always)]
    fn scaled(&self, w: f64) -> Self {
        self * w
    }
}

impl<const L: usize, const N: usize> StateVector for [Lanes<L>; N] {
    type Step = Lanes<L>;
    #[inline(always)]
    fn axpy<A: MulAdd>(a: f64, x: &Self, y: &Self) -> Self {
        Self::axpy_step::<A>(Lanes::splat(a), x, y)
    }
    #[inline(always)]
    fn scaled_step(&self, h: Lanes<L>) -> Self {
        let mut out = *self;
        for o in &mut out {
            *o = *o * h;
        }
        out
    }
    #[inline(always)]
    fn axpy_step<A: MulAdd>(a: Lanes<L>, x: &Self, y: &Self) -> Self {
        let mut out = *y;
        for (o, xi) in out.iter_mut().zip(x) {
            *o = xi.mul_add::<A>(a, *o);
        }
        out
    }
    #[inline(always)]
    fn scaled(&self, w: f64) -> Self {
        self.scaled_step(Lanes::splat(w))
    }
    #[inline(always)]
    fn step_of(x: f64) -> Lanes<L> {
        Lanes::splat(x)
    }
}

impl Arith for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn mul_add<A: MulAdd>(self, b: Self, c: Self) -> Self {
        A::mul_add(self, b, c)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
    #[inline(always)]
    fn any_fails(self, cmp: Compare, bound: Self) -> bool {
        !cmp.holds(self, bound)
    }
    #[inline(always)]
    fn at_most(self, bound: f64) -> Self {
        if self > bound {
            bound
        } else {
            self
        }
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn where_positive(self, a: Self, b: Self) -> Self {
        if self > 0.0 {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn by_interval<const B: usize, const R: usize>(
        self,
        below: [f64; R],
        rows: &[(f64, [f64; R]); B],
    ) -> [Self; R] {
        // From the top bound down, as an `if .. else if` chain: branches,
        // which one number's predictor follows, rather than selections
        // that would lengthen the chain of dependent operations.
        for (bound, row) in rows.iter().rev() {
            if self >= *bound {
                return *row;
            }
        }
        below
    }
}

/// `L` numbers, one per trajectory, operated on lane by lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> Lanes<L> {
    /// `Lanes([f(0), .., f(L - 1)])`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        // A plain loop (not `std::array::from_fn`), which the compiler
        // inlines and vectorizes.
        let mut out = [0.0; L];
        for (i, x) in out.iter_mut().enumerate() {
            *x = f(i);
        }
        Self(out)
    }

    /// `floor`, lane by lane, exact (for lanes only: the scalar code has
    /// its own branches).
    #[inline(always)]
    pub fn floor(self) -> Self {
        let a = self.0;
        // (SSE2 has no rounding instruction: 2 lanes on x86_64 take the
        // loop.)
        vector!(L, fused = false, |a|
            avx: _mm256_floor_pd(a),
            // Round toward -inf (1), exceptions suppressed (8): floor.
            avx512: _mm512_roundscale_pd::<0x09>(a),
            neon: vrndmq_f64(a));
        Self::from_fn(|i| a[i].floor())
    }
}

macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt, $avx:ident, $avx512:ident, $sse:ident, $neon:ident) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                let (a, b) = (self.0, rhs.0);
                vector!(L, fused = false, |a, b|
                    avx: $avx(a, b), avx512: $avx512(a, b), sse: $sse(a, b), neon: $neon(a, b));
                let mut out = a;
                for (o, b) in out.iter_mut().zip(b) {
                    *o $op b;
                }
                Self(out)
            }
        }
    };
}
lanewise!(Add, add, +=, _mm256_add_pd, _mm512_add_pd, _mm_add_pd, vaddq_f64);
lanewise!(Sub, sub, -=, _mm256_sub_pd, _mm512_sub_pd, _mm_sub_pd, vsubq_f64);
lanewise!(Mul, mul, *=, _mm256_mul_pd, _mm512_mul_pd, _mm_mul_pd, vmulq_f64);
lanewise!(Div, div, /=, _mm256_div_pd, _mm512_div_pd, _mm_div_pd, vdivq_f64);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let a = self.0;
        vector!(L, fused = false, |a|
            avx: _mm256_xor_pd(a, _mm256_set1_pd(-0.0)),
            // (AVX-512F has no floating-point xor: the bits', the same.)
            avx512: _mm512_castsi512_pd(_mm512_xor_si512(
                _mm512_castpd_si512(a),
                _mm512_set1_epi64(i64::MIN)
            )),
            sse: _mm_xor_pd(a, _mm_set1_pd(-0.0)),
            neon: vnegq_f64(a));
        let mut out = a;
        for o in &mut out {
            *o = -*o;
        }
        Self(out)
    }
}

impl<const L: usize> Arith for Lanes<L> {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; L])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        let a = self.0;
        vector!(L, fused = false, |a|
            avx: _mm256_andnot_pd(_mm256_set1_pd(-0.0), a),
            avx512: _mm512_abs_pd(a),
            sse: _mm_andnot_pd(_mm_set1_pd(-0.0), a),
            neon: vabsq_f64(a));
        let mut out = a;
        for o in &mut out {
            *o = o.abs();
        }
        Self(out)
    }
    #[inline(always)]
    fn mul_add<A: MulAdd>(self, b: Self, c: Self) -> Self {
        let (x, y, z) = (self.0, b.0, c.0);
        if A::FUSED {
            vector!(L, fused = true, |x, y, z|
                avx: _mm256_fmadd_pd(x, y, z),
                avx512: _mm512_fmadd_pd(x, y, z),
                neon: vfmaq_f64(z, x, y));
        } else {
            vector!(L, fused = false, |x, y, z|
                avx: _mm256_add_pd(_mm256_mul_pd(x, y), z),
                avx512: _mm512_add_pd(_mm512_mul_pd(x, y), z),
                sse: _mm_add_pd(_mm_mul_pd(x, y), z),
                neon: vaddq_f64(vmulq_f64(x, y), z));
        }
        let mut out = z;
        for ((o, a), b) in out.iter_mut().zip(x).zip(y) {
            *o = A::mul_add(a, b, *o);
        }
        Self(out)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self::from_fn(|i| f(self.0[i]))
    }
    #[inline(always)]
    fn any_fails(self, cmp: Compare, bound: Self) -> bool {
        // The negated comparisons, unordered: true where either is NaN.
        #[cfg(target_arch = "x86_64")]
        {
            use x86::*;
            let (a, b) = (self.0, bound.0);
            if L == 8 {
                check_avx512();
                // SAFETY: `[f64; L]` is `[f64; 8]` here; the processor has
                // AVX-512F (see `x86`'s docs).
                let failed = unsafe {
                    let (a, b) = (_mm512_loadu_pd(a.as_ptr()), _mm512_loadu_pd(b.as_ptr()));
                    match cmp {
                        Compare::Less => _mm512_cmp_pd_mask::<_CMP_NLT_UQ>(a, b),
                        Compare::AtMost => _mm512_cmp_pd_mask::<_CMP_NLE_UQ>(a, b),
                        Compare::AtLeast => _mm512_cmp_pd_mask::<_CMP_NGE_UQ>(a, b),
                    }
                };
                return failed != 0;
            }
            if L == 4 {
                check_avx(false);
                // SAFETY: `[f64; L]` is `[f64; 4]` here; the processor has
                // AVX (see `x86`'s docs).
                let failed = unsafe {
                    let (a, b) = (_mm256_loadu_pd(a.as_ptr()), _mm256_loadu_pd(b.as_ptr()));
                    _mm256_movemask_pd(match cmp {
                        Compare::Less => _mm256_cmp_pd::<_CMP_NLT_UQ>(a, b),
                        Compare::AtMost => _mm256_cmp_pd::<_CMP_NLE_UQ>(a, b),
                        Compare::AtLeast => _mm256_cmp_pd::<_CMP_NGE_UQ>(a, b),
                    })
                };
                return failed != 0;
            }
            if L == 2 {
                // SAFETY: `[f64; L]` is `[f64; 2]` here; SSE2 is part of
                // x86_64.
                let failed = unsafe {
                    let (a, b) = (_mm_loadu_pd(a.as_ptr()), _mm_loadu_pd(b.as_ptr()));
                    _mm_movemask_pd(match cmp {
                        Compare::Less => _mm_cmpnlt_pd(a, b),
                        Compare::AtMost => _mm_cmpnle_pd(a, b),
                        Compare::AtLeast => _mm_cmpnge_pd(a, b),
                    })
                };
                return failed != 0;
            }
        }
        #[cfg(target_arch = "aarch64")]
        if let Some(failed) = neon::any_fails(&self.0, cmp, &bound.0) {
            return failed;
        }
        // `|`, not a short-circuit: no branch a lane.
        (0..L).fold(false, |acc, i| acc | !cmp.holds(self.0[i], bound.0[i]))
    }
    #[inline(always)]
    fn at_most(self, bound: f64) -> Self {
        let a = self.0;
        // `min(bound, a)` is its second operand where either is NaN, and
        // `bound` only where `bound < a`: the scalar's choice, lane by lane.
        vector!(L, fused = false, |a|
            avx: _mm256_min_pd(_mm256_set1_pd(bound), a),
            avx512: _mm512_min_pd(_mm512_set1_pd(bound), a),
            sse: _mm_min_pd(_mm_set1_pd(bound), a),
            // (NEON's `fmin` is NaN where either is: `a > bound`, ordered,
            // selects instead.)
            neon: vbslq_f64(vcgtq_f64(a, vdupq_n_f64(bound)), vdupq_n_f64(bound), a));
        Self::from_fn(|i| Arith::at_most(a[i], bound))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        let (a, s) = (self.0, sign.0);
        vector!(L, fused = false, |a, s|
        avx: _mm256_or_pd(
            _mm256_andnot_pd(_mm256_set1_pd(-0.0), a),
            _mm256_and_pd(_mm256_set1_pd(-0.0), s)
        ),
        avx512: {
            let sign = _mm512_set1_epi64(i64::MIN);
            _mm512_castsi512_pd(_mm512_or_si512(
                _mm512_andnot_si512(sign, _mm512_castpd_si512(a)),
                _mm512_and_si512(sign, _mm512_castpd_si512(s))
            ))
        },
        sse: _mm_or_pd(
            _mm_andnot_pd(_mm_set1_pd(-0.0), a),
            _mm_and_pd(_mm_set1_pd(-0.0), s)
        ),
        // The sign bit from `s`, the others from `a`.
        neon: vbslq_f64(vdupq_n_u64(1 << 63), s, a));
        Self::from_fn(|i| a[i].copysign(s[i]))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let a = self.0;
        vector!(L, fused = false, |a|
            avx: _mm256_sqrt_pd(a),
            avx512: _mm512_sqrt_pd(a),
            sse: _mm_sqrt_pd(a),
            neon: vsqrtq_f64(a));
        Self::from_fn(|i| a[i].sqrt())
    }
    #[inline(always)]
    fn where_positive(self, a: Self, b: Self) -> Self {
        let (x, a, b) = (self.0, a.0, b.0);
        // `x > 0`, ordered: false for NaN, as the scalar's comparison.
        vector!(L, fused = false, |x, a, b|
        avx: _mm256_blendv_pd(b, a, _mm256_cmp_pd::<_CMP_GT_OQ>(x, _mm256_setzero_pd())),
        avx512: _mm512_mask_blend_pd(_mm512_cmp_pd_mask::<_CMP_GT_OQ>(x, _mm512_setzero_pd()), b, a),
        sse: {
            let positive = _mm_cmpgt_pd(x, _mm_setzero_pd());
            _mm_or_pd(_mm_and_pd(positive, a), _mm_andnot_pd(positive, b))
        },
        neon: vbslq_f64(vcgtq_f64(x, vdupq_n_f64(0.0)), a, b));
        Self::from_fn(|i| if x[i] > 0.0 { a[i] } else { b[i] })
    }
    #[inline(always)]
    fn by_interval<const B: usize, const R: usize>(
        self,
        below: [f64; R],
        rows: &[(f64, [f64; R]); B],
    ) -> [Self; R] {
        // Each bound compared once, each constant a selection: no branch
        // a lane (the scalar's chosen row, lane by lane).
        // The rows chosen in registers of `$l` lanes: `$ge` compares, `$pick`
        // takes the row's constant where the comparison holds.
        #[cfg(target_arch = "x86_64")]
        macro_rules! in_registers {
            ($l:expr, $load:ident, $set1:ident, $store:ident,
             |$x:ident, $bound:ident, $above:ident, $c:ident, $v:ident|
             ge: $ge:expr, pick: $pick:expr) => {
                if L == $l {
                    use x86::*;
                    // SAFETY: `[f64; L]` is `[f64; $l]` here, read and
                    // written unaligned; the processor has the registers'
                    // instructions (checked before, see `x86`'s docs).
                    // (Plain loops, not `array::map`, which is not always
                    // inlined.)
                    unsafe {
                        let $x = $load(self.0.as_ptr());
                        let mut chosen = [$set1(0.0); R];
                        for (c, &v) in chosen.iter_mut().zip(&below) {
                            *c = $set1(v);
                        }
                        for ($bound, row) in rows {
                            // `x >= bound`, ordered: false for NaN.
                            let $above = $ge;
                            for ($c, &$v) in chosen.iter_mut().zip(row) {
                                *$c = $pick;
                            }
                        }
                        let mut out = [Self::splat(0.0); R];
                        for (o, c) in out.iter_mut().zip(chosen) {
                            $store(o.0.as_mut_ptr(), c);
                        }
                        return out;
                    }
                }
            };
        }
        #[cfg(target_arch = "x86_64")]
        {
            if L == 8 {
                x86::check_avx512();
            }
            in_registers!(8, _mm512_loadu_pd, _mm512_set1_pd, _mm512_storeu_pd,
                |x, bound, above, c, v|
                ge: _mm512_cmp_pd_mask::<_CMP_GE_OQ>(x, _mm512_set1_pd(*bound)),
                pick: _mm512_mask_blend_pd(above, *c, _mm512_set1_pd(v)));
            if L == 4 {
                x86::check_avx(false);
            }
            in_registers!(4, _mm256_loadu_pd, _mm256_set1_pd, _mm256_storeu_pd,
                |x, bound, above, c, v|
                ge: _mm256_cmp_pd::<_CMP_GE_OQ>(x, _mm256_set1_pd(*bound)),
                pick: _mm256_blendv_pd(*c, _mm256_set1_pd(v), above));
        }
        #[cfg(target_arch = "aarch64")]
        if let Some(out) = neon::by_interval(&self.0, &below, rows) {
            return out;
        }
        let mut out = below.map(Self::splat);
        for (bound, row) in rows {
            let above = self.0.map(|x| x >= *bound);
            for (o, &v) in out.iter_mut().zip(row) {
                for (x, &a) in o.0.iter_mut().zip(&above) {
                    *x = if a { v } else { *x };
                }
            }
        }
        out
    }
}

/// What the tests of functions written over [`Arith`] share.
#[cfg(test)]
pub(crate) mod testing {
    use super::{Arith, Lanes};

    /// Whether `Lanes<8>` runs on this processor: on `x86_64` its forms are
    /// AVX-512F instructions, and a test of 8 lanes is skipped (saying so)
    /// on a processor without them; elsewhere they are loops, run anywhere.
    pub fn eight_lanes_run() -> bool {
        #[cfg(target_arch = "x86_64")]
        if !std::arch::is_x86_feature_detected!("avx512f") {
            eprintln!("8 lanes not tested: this processor has no AVX-512F");
            return false;
        }
        true
    }

    /// The distance of `a` from `b` in ulps (0 when equal, or both NaN).
    pub fn ulps(a: f64, b: f64) -> u64 {
        if a == b || (a.is_nan() && b.is_nan()) {
            return 0;
        }
        (a.to_bits() as i64).abs_diff(b.to_bits() as i64)
    }

    /// Pseudo-random numbers in [0, 1) (a 64-bit LCG's top 53 bits).
    pub fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// A function written once over [`Arith`].
    pub trait OverReal {
        fn of<T: Arith>(x: T) -> T;
    }

    /// [`lanes_equal_the_scalar`] for the function `f` (a path to one
    /// generic over [`Arith`]), with lanes drawn by `draw`.
    macro_rules! each_lane_is_the_scalar {
        ($f:path, $draw:expr) => {{
            struct F;
            impl $crate::numeric::lanes::testing::OverReal for F {
                fn of<T: $crate::numeric::lanes::Arith>(x: T) -> T {
                    $f(x)
                }
            }
            $crate::numeric::lanes::testing::lanes_equal_the_scalar::<F>($draw)
        }};
    }
    pub(crate) use each_lane_is_the_scalar;

    /// Lanes of widths 2, 4 and 8 (those the batches use), 20,000 groups
    /// each with lanes drawn by `draw` from uniform numbers, give each lane
    /// under `F` bit for bit its scalar value (a NaN for a NaN).
    pub fn lanes_equal_the_scalar<F: OverReal>(draw: impl Fn(f64) -> f64) {
        fn check<F: OverReal, const L: usize>(seed: u64, draw: &impl Fn(f64) -> f64) {
            let mut next = uniform(seed);
            for _ in 0..20_000 {
                let xs = Lanes::<L>::from_fn(|_| draw(next()));
                let got = F::of(xs);
                for (g, &x) in got.0.iter().zip(&xs.0) {
                    let want = F::of(x);
                    assert_eq!(ulps(*g, want), 0, "at {x:e}: lane {g:e}, scalar {want:e}");
                }
            }
        }
        check::<F, 2>(1, &draw);
        check::<F, 4>(2, &draw);
        if eight_lanes_run() {
            check::<F, 8>(3, &draw);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::mul_add::{Fused, Separate};

    #[test]
    fn each_lane_computes_what_its_scalar_computes() {
        let (a, b, c) = (0.1, 3.0_f64.sqrt(), -7.25);
        let (la, lb, lc) = (Lanes([a, -b]), Lanes([b, c]), Lanes([c, a]));
        let got = (la * lb - lc).mul_add::<Fused>(la + lb, -lc).abs();
        let lane0 = Arith::mul_add::<Fused>(a * b - c, a + b, -c).abs();
        let lane1 = Arith::mul_add::<Fused>(-b * c - a, -b + c, -a).abs();
        assert_eq!(got.0, [lane0, lane1]);
        assert_eq!(Lanes::<3>::splat(2.5).0, [2.5; 3]);
        assert_eq!(la.mul_add::<Separate>(lb, lc).0, [a * b + c, -b * c + a]);
        assert_eq!((la / lb).0, [a / b, -b / c]);
        assert_eq!(la.map(|x| x * x + 1.0).0, [a * a + 1.0, b * b + 1.0]);
        assert_eq!(la.copysign(lc).0, [-a, b]);
        assert!(la.any_fails(Compare::AtLeast, Lanes::splat(0.0)));
        assert!(!la.any_fails(Compare::AtMost, Lanes::splat(2.0)));
        assert!(Arith::any_fails(-1.0, Compare::AtLeast, 0.0));
        assert!(!Arith::any_fails(1.0, Compare::AtLeast, 0.0));
        assert_eq!(Arith::copysign(2.0, -0.0), -2.0);
        assert_eq!(Arith::map(3.0, |x| x - 1.0), 2.0);
        assert_eq!(lb.sqrt().0[0], b.sqrt());
        assert!(lb.sqrt().0[1].is_nan());
        assert_eq!(Arith::sqrt(6.25), 2.5);
        let s = Lanes([0.5, 0.0, -0.5, f64::NAN]);
        let (p, q) = (Lanes([1.0, 2.0, 3.0, 4.0]), Lanes([-1.0, -2.0, -3.0, -4.0]));
        assert_eq!(s.where_positive(p, q).0, [1.0, -2.0, -3.0, -4.0]);
        assert_eq!(Arith::where_positive(1e-300, 1.0, 2.0), 1.0);
        assert_eq!(Arith::where_positive(0.0, 1.0, 2.0), 2.0);
        assert_eq!(Arith::where_positive(f64::NAN, 1.0, 2.0), 2.0);
    }

    /// Numbers of every kind: signed zeros, infinities, NaNs, subnormals,
    /// and any bit pattern at all.
    fn any_f64() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            prop::sample::select(vec![
                0.0,
                -0.0,
                1.0,
                -1.0,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
                -f64::NAN,
                f64::MIN_POSITIVE / 3.0,
                f64::MAX,
            ]),
            any::<u64>().prop_map(f64::from_bits),
            -1e3..1e3f64,
        ]
    }

    /// Each lane of an operation at widths 2, 4 and 8 (the vector
    /// instructions of `x86` or `neon`, and the generic loop) is what the
    /// scalar operation gives for that lane's numbers, bit for bit (a NaN
    /// for a NaN), for both ways of `a b + c`.
    fn check_lanes<const L: usize>(x: [f64; L], y: [f64; L], z: [f64; L]) {
        /// An operation's name, its lanes, and its scalar of three numbers.
        type Op<'a, const L: usize> = (&'a str, Lanes<L>, &'a dyn Fn(f64, f64, f64) -> f64);
        let (a, b, c) = (Lanes(x), Lanes(y), Lanes(z));
        let ops: [Op<L>; 15] = [
            ("add", a + b, &|x, y, _| x + y),
            ("sub", a - b, &|x, y, _| x - y),
            ("mul", a * b, &|x, y, _| x * y),
            ("div", a / b, &|x, y, _| x / y),
            ("neg", -a, &|x, _, _| -x),
            ("abs", a.abs(), &|x, _, _| x.abs()),
            ("sqrt", a.sqrt(), &|x, _, _| x.sqrt()),
            ("copysign", a.copysign(b), &|x, y, _| x.copysign(y)),
            ("fused", a.mul_add::<Fused>(b, c), &|x, y, z| {
                x.mul_add(y, z)
            }),
            ("separate", a.mul_add::<Separate>(b, c), &|x, y, z| {
                x * y + z
            }),
            ("where_positive", a.where_positive(b, c), &|x, y, z| {
                Arith::where_positive(x, y, z)
            }),
            (
                "by_interval",
                a.by_interval([z[0]], &[(y[0], [x[0]])])[0],
                &|x0, _, _| Arith::by_interval(x0, [z[0]], &[(y[0], [x[0]])])[0],
            ),
            ("splat", Lanes::splat(x[0]), &|_, _, _| x[0]),
            ("floor", a.floor(), &|x, _, _| x.floor()),
            ("at_most", a.at_most(y[0]), &|x, _, _| {
                Arith::at_most(x, y[0])
            }),
        ];
        for cmp in [Compare::Less, Compare::AtMost, Compare::AtLeast] {
            let holds = |p: f64, q: f64| match cmp {
                Compare::Less => p < q,
                Compare::AtMost => p <= q,
                Compare::AtLeast => p >= q,
            };
            let want = (0..L).any(|l| !holds(x[l], y[l]));
            assert_eq!(Arith::any_fails(x[0], cmp, y[0]), !holds(x[0], y[0]));
            assert_eq!(a.any_fails(cmp, b), want, "any_fails {cmp:?} of {L}");
        }
        for (name, got, f) in ops {
            for l in 0..L {
                let want = f(x[l], y[l], z[l]);
                let lane = got.0[l];
                let same = lane.to_bits() == want.to_bits() || (lane.is_nan() && want.is_nan());
                assert!(same, "{name} lane {l} of {L}: {lane:e}, scalar {want:e}");
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn every_operation_is_the_scalar_one_in_each_lane(
            x in proptest::array::uniform8(any_f64()),
            y in proptest::array::uniform8(any_f64()),
            z in proptest::array::uniform8(any_f64()),
        ) {
            // Lanes n..n + 4 of the eight.
            let part = |v: [f64; 8], n: usize| -> [f64; 4] {
                std::array::from_fn(|i| v[n + i])
            };
            if testing::eight_lanes_run() {
                check_lanes::<8>(x, y, z);
            }
            check_lanes::<4>(part(x, 0), part(y, 0), part(z, 0));
            check_lanes::<4>(part(x, 4), part(y, 4), part(z, 4));
            check_lanes::<2>([x[0], x[1]], [y[0], y[1]], [z[0], z[1]]);
        }
    }

    /// `by_interval` picks the row of the interval each number lies in
    /// (its lower bound included), `below` under the first bound and for
    /// NaN, lanes and scalar alike.
    #[test]
    fn by_interval_picks_each_numbers_row() {
        let below = [0.0, -1.0];
        let rows = [(1.0, [1.0, -2.0]), (2.0, [2.0, -3.0]), (4.0, [4.0, -5.0])];
        let cases = [
            (f64::NEG_INFINITY, below),
            (0.5, below),
            (1.0f64.next_down(), below),
            (1.0, rows[0].1),
            (1.5, rows[0].1),
            (2.0, rows[1].1),
            (4.0f64.next_down(), rows[1].1),
            (4.0, rows[2].1),
            (f64::INFINITY, rows[2].1),
            (f64::NAN, below),
        ];
        let lanes = Lanes::<10>(cases.map(|(x, _)| x)).by_interval(below, &rows);
        for (l, (x, want)) in cases.into_iter().enumerate() {
            assert_eq!(Arith::by_interval(x, below, &rows), want, "scalar at {x}");
            assert_eq!([lanes[0].0[l], lanes[1].0[l]], want, "lane {l} at {x}");
        }
    }
}
