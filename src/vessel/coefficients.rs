//! The right-hand side of the built-in forces, written once over [`Real`]
//! numbers: one `f64` for a vessel, [`Lanes`] for several vessels advanced
//! together by a batch.
//!
//! ```text
//! tau_i = c_i - (d_i0 u + d_i1 v + d_i2 r) - q_i |nu_i| nu_i
//! nudot = M^-1 (tau - C(nu) nu),  C(nu) nu = (-r p_y, r p_x, u p_y - v p_x),  p = K nu
//! ```
//!
//! with `d` the summed linear damping, `q` the summed quadratic coefficients,
//! `c` the summed constant body forces and `K` the matrix whose momentum
//! enters `C(nu) nu` (`M`, or `M_RB` without `C_A`).

use nalgebra::{Matrix3, Vector3};

use crate::lanes::{Lanes, Real};
use crate::mul_add::MulAdd;

/// The numbers of the built-in right-hand side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Coefficients<T> {
    d: [[T; 3]; 3],
    q: [T; 3],
    c: [T; 3],
    /// Rows 0 and 1 of `K` (only `p_x` and `p_y` enter).
    k: [[T; 3]; 2],
    m_inv: [[T; 3]; 3],
}

impl Coefficients<f64> {
    /// From the summed forces and the matrices.
    pub(crate) fn new(
        d: &Matrix3<f64>,
        q: &Vector3<f64>,
        c: &Vector3<f64>,
        k: &Matrix3<f64>,
        m_inv: &Matrix3<f64>,
    ) -> Self {
        let rows = |m: &Matrix3<f64>| std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
        Self {
            d: rows(d),
            q: [q.x, q.y, q.z],
            c: [c.x, c.y, c.z],
            k: top_rows(k),
            m_inv: rows(m_inv),
        }
    }
}

impl<const L: usize> Coefficients<Lanes<L>> {
    /// Lane `l` holds `each[l]`'s numbers.
    pub(crate) fn gather(each: [&Coefficients<f64>; L]) -> Self {
        let v3 = |f: &dyn Fn(&Coefficients<f64>) -> [f64; 3]| -> [Lanes<L>; 3] {
            std::array::from_fn(|j| Lanes::from_fn(|l| f(each[l])[j]))
        };
        Self {
            d: std::array::from_fn(|i| v3(&|c| c.d[i])),
            q: v3(&|c| c.q),
            c: v3(&|c| c.c),
            k: std::array::from_fn(|i| v3(&|c| c.k[i])),
            m_inv: std::array::from_fn(|i| v3(&|c| c.m_inv[i])),
        }
    }
}

impl<T: Real> Coefficients<T> {
    /// The built-in forces `tau` (N, N, N m) at `nu = (u, v, r)`.
    #[inline(always)]
    pub(crate) fn tau<A: MulAdd>(&self, nu: [T; 3]) -> [T; 3] {
        let [u, v, r] = nu;
        let (d, q, c) = (&self.d, &self.q, &self.c);
        let row = |i: usize| {
            let dnu = d[i][2].mul_add::<A>(r, d[i][1].mul_add::<A>(v, d[i][0] * u));
            (-q[i] * nu[i].abs()).mul_add::<A>(nu[i], c[i] - dnu)
        };
        [row(0), row(1), row(2)]
    }

    /// `nudot = M^-1 (tau - C(nu) nu)` (m/s^2, rad/s^2) for the total force
    /// `tau`.
    #[inline(always)]
    pub(crate) fn acceleration<A: MulAdd>(&self, nu: [T; 3], tau: [T; 3]) -> [T; 3] {
        let cor = momentum_cross::<A, T>(&self.k, nu);
        let g = [tau[0] - cor[0], tau[1] - cor[1], tau[2] - cor[2]];
        let m = &self.m_inv;
        let row = |i: usize| m[i][2].mul_add::<A>(g[2], m[i][1].mul_add::<A>(g[1], m[i][0] * g[0]));
        [row(0), row(1), row(2)]
    }
}

/// `(-r p_y, r p_x, u p_y - v p_x)` with `p = K nu`, given rows 0 and 1 of
/// `K`: the Coriolis term of the kinetic energy `1/2 nu^T K nu` in body axes.
#[inline(always)]
pub(crate) fn momentum_cross<A: MulAdd, T: Real>(k: &[[T; 3]; 2], nu: [T; 3]) -> [T; 3] {
    let [u, v, r] = nu;
    let p = |k: &[T; 3]| k[2].mul_add::<A>(r, k[1].mul_add::<A>(v, k[0] * u));
    let (px, py) = (p(&k[0]), p(&k[1]));
    [-r * py, r * px, u.mul_add::<A>(py, -(v * px))]
}

/// Rows 0 and 1 of `k`.
pub(crate) fn top_rows(k: &Matrix3<f64>) -> [[f64; 3]; 2] {
    std::array::from_fn(|i| std::array::from_fn(|j| k[(i, j)]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mul_add::Fused;

    #[test]
    fn gathered_lanes_compute_each_vessels_numbers() {
        let m = |a: f64| Matrix3::new(7.0, a, -0.9, 0.4, 5.0, 1.3, -0.9, 1.3, 4.0 + a);
        let one = |a: f64| {
            Coefficients::new(
                &m(a),
                &Vector3::new(0.8, a, 0.3),
                &Vector3::new(1.5, -a, 0.9),
                &m(2.0 * a),
                &m(-a),
            )
        };
        let (c0, c1) = (one(0.25), one(-0.5));
        let lanes = Coefficients::<Lanes<2>>::gather([&c0, &c1]);
        let nu = [Lanes([1.2, -2.0]), Lanes([-0.4, 0.7]), Lanes([0.9, -0.3])];
        let tau = lanes.tau::<Fused>(nu);
        let acc = lanes.acceleration::<Fused>(nu, tau);
        for (l, c) in [c0, c1].iter().enumerate() {
            let nu_l = [nu[0].0[l], nu[1].0[l], nu[2].0[l]];
            let tau_l = c.tau::<Fused>(nu_l);
            assert_eq!(tau.map(|x| x.0[l]), tau_l);
            assert_eq!(acc.map(|x| x.0[l]), c.acceleration::<Fused>(nu_l, tau_l));
        }
    }
}
