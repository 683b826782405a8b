//! Numbers the right-hand side is written over: one `f64`, or [`Lanes`] of
//! them, one per trajectory, so that a batch advances several trajectories
//! with each instruction (SIMD).
//!
//! Every operation on [`Lanes`] is the same IEEE operation, lane by lane, as
//! on `f64`; code written once over [`Real`] therefore gives in each lane
//! exactly, bit for bit, what it gives for that lane's numbers alone.

use std::ops::{Add, Div, Mul, Neg, Sub};

use nalgebra::SVector;

use crate::mul_add::MulAdd;

/// What the right-hand side needs of its numbers.
pub(crate) trait Real:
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
    /// `(sin self, cos self)` within 1 ulp (fdlibm's kernels, `a b + c` by `A`).
    fn sin_cos<A: MulAdd>(self) -> (Self, Self);
    /// `f` of each lane: for what has no lane-wise instruction (a choice
    /// among constants by comparisons, bits made into a number); written
    /// without branches, the compiler vectorizes it.
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
    /// Whether `f` holds for any lane.
    fn any(self, f: impl Fn(f64) -> bool) -> bool;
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
        crate::mul_add::axpy::<A, N>(a, x, y)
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

impl Real for f64 {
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
    fn sin_cos<A: MulAdd>(self) -> (Self, Self) {
        crate::trig::sin_cos_with::<A>(self)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
    #[inline(always)]
    fn any(self, f: impl Fn(f64) -> bool) -> bool {
        f(self)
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
}

macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                let mut out = self.0;
                for (o, b) in out.iter_mut().zip(rhs.0) {
                    *o $op b;
                }
                Self(out)
            }
        }
    };
}
lanewise!(Add, add, +=);
lanewise!(Sub, sub, -=);
lanewise!(Mul, mul, *=);
lanewise!(Div, div, /=);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let mut out = self.0;
        for o in &mut out {
            *o = -*o;
        }
        Self(out)
    }
}

impl<const L: usize> Real for Lanes<L> {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; L])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        let mut out = self.0;
        for o in &mut out {
            *o = o.abs();
        }
        Self(out)
    }
    #[inline(always)]
    fn mul_add<A: MulAdd>(self, b: Self, c: Self) -> Self {
        let mut out = c.0;
        for ((o, a), b) in out.iter_mut().zip(self.0).zip(b.0) {
            *o = A::mul_add(a, b, *o);
        }
        Self(out)
    }
    #[inline(always)]
    fn sin_cos<A: MulAdd>(self) -> (Self, Self) {
        crate::trig::sin_cos_lanes::<A, L>(self)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self::from_fn(|i| f(self.0[i]))
    }
    #[inline(always)]
    fn any(self, f: impl Fn(f64) -> bool) -> bool {
        // `|`, not a short-circuit: no branch a lane.
        self.0.iter().fold(false, |acc, &x| acc | f(x))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        Self::from_fn(|i| self.0[i].copysign(sign.0[i]))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Self::from_fn(|i| self.0[i].sqrt())
    }
    #[inline(always)]
    fn where_positive(self, a: Self, b: Self) -> Self {
        Self::from_fn(|i| if self.0[i] > 0.0 { a.0[i] } else { b.0[i] })
    }
    #[inline(always)]
    fn by_interval<const B: usize, const R: usize>(
        self,
        below: [f64; R],
        rows: &[(f64, [f64; R]); B],
    ) -> [Self; R] {
        // Each bound compared once, each constant a selection: no branch
        // a lane (the scalar's chosen row, lane by lane).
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

/// What the tests of functions written over [`Real`] share.
#[cfg(test)]
pub(crate) mod testing {
    use super::{Lanes, Real};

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

    /// A function written once over [`Real`].
    pub trait OverReal {
        fn of<T: Real>(x: T) -> T;
    }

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
        check::<F, 8>(3, &draw);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mul_add::{Fused, Separate};

    #[test]
    fn each_lane_computes_what_its_scalar_computes() {
        let (a, b, c) = (0.1, 3.0_f64.sqrt(), -7.25);
        let (la, lb, lc) = (Lanes([a, -b]), Lanes([b, c]), Lanes([c, a]));
        let got = (la * lb - lc).mul_add::<Fused>(la + lb, -lc).abs();
        let lane0 = Real::mul_add::<Fused>(a * b - c, a + b, -c).abs();
        let lane1 = Real::mul_add::<Fused>(-b * c - a, -b + c, -a).abs();
        assert_eq!(got.0, [lane0, lane1]);
        assert_eq!(Lanes::<3>::splat(2.5).0, [2.5; 3]);
        assert_eq!(la.mul_add::<Separate>(lb, lc).0, [a * b + c, -b * c + a]);
        assert_eq!((la / lb).0, [a / b, -b / c]);
        assert_eq!(la.map(|x| x * x + 1.0).0, [a * a + 1.0, b * b + 1.0]);
        assert_eq!(la.copysign(lc).0, [-a, b]);
        assert!(la.any(|x| x < 0.0) && !la.any(|x| x > 2.0));
        assert!(Real::any(-1.0, |x| x < 0.0) && !Real::any(1.0, |x| x < 0.0));
        assert_eq!(Real::copysign(2.0, -0.0), -2.0);
        assert_eq!(Real::map(3.0, |x| x - 1.0), 2.0);
        assert_eq!(lb.sqrt().0[0], b.sqrt());
        assert!(lb.sqrt().0[1].is_nan());
        assert_eq!(Real::sqrt(6.25), 2.5);
        let s = Lanes([0.5, 0.0, -0.5, f64::NAN]);
        let (p, q) = (Lanes([1.0, 2.0, 3.0, 4.0]), Lanes([-1.0, -2.0, -3.0, -4.0]));
        assert_eq!(s.where_positive(p, q).0, [1.0, -2.0, -3.0, -4.0]);
        assert_eq!(Real::where_positive(1e-300, 1.0, 2.0), 1.0);
        assert_eq!(Real::where_positive(0.0, 1.0, 2.0), 2.0);
        assert_eq!(Real::where_positive(f64::NAN, 1.0, 2.0), 2.0);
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
            assert_eq!(Real::by_interval(x, below, &rows), want, "scalar at {x}");
            assert_eq!([lanes[0].0[l], lanes[1].0[l]], want, "lane {l} at {x}");
        }
    }
}
