//! Numbers, below everything else: the [`Real`] trait over one
//! `f64` and over [`Lanes`](lanes::Lanes) of them (SSE2, AVX and NEON
//! intrinsics), fused multiply-add chosen at run time ([`mul_add`]), and
//! `sin`/`cos`, `atan` and `exp` written once for both ([`trig`], [`exp`]);
//! and a function of time given by points ([`schedule`]).
//!
//! Nothing here imports a module above it.

pub(crate) mod exp;
pub(crate) mod lanes;
pub(crate) mod mul_add;
pub(crate) mod schedule;
pub(crate) mod trig;

/// A number the right-hand side computes with, one `f64` or lanes of them:
/// the arithmetic of [`lanes`] and the `sin`/`cos` of [`trig`]. Layered so
/// that `lanes` knows nothing of `trig`, which builds on it.
pub(crate) trait Real: lanes::Arith + trig::SinCos {}

impl<T: lanes::Arith + trig::SinCos> Real for T {}
