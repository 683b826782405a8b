//! Butcher tableaux, as documented data.

/// The classic 4-stage Runge-Kutta method (Kutta 1901): nodes `c`, weights `b`
/// (the matrix `a` is the sub-diagonal `(1/2, 1/2, 1)`).
pub mod rk4 {
    /// Nodes `c_i`.
    pub const C: [f64; 4] = [0.0, 0.5, 0.5, 1.0];
    /// Weights `b_i`.
    pub const B: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
}

/// Dormand-Prince 5(4), the method `RK5(4)7M` of J. R. Dormand and P. J. Prince,
/// "A family of embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980)
/// 19-26, with the coefficients as in E. Hairer, S. P. Norsett, G. Wanner,
/// *Solving Ordinary Differential Equations I*, 2nd ed., Springer 1993,
/// Table II.5.2, and in Hairer's `DOPRI5` (subroutine `CDOPRI`).
///
/// The 7th stage is evaluated at the new point with the 5th-order solution
/// (FSAL: first same as last), so an accepted step costs 6 evaluations.
pub mod dopri5 {
    /// Nodes `c_2 .. c_5` (`c_1 = 0`, `c_6 = c_7 = 1`).
    pub const C2: f64 = 0.2;
    /// See [`C2`].
    pub const C3: f64 = 0.3;
    /// See [`C2`].
    pub const C4: f64 = 0.8;
    /// See [`C2`].
    pub const C5: f64 = 8.0 / 9.0;

    /// Row 2 of `a`.
    pub const A21: f64 = 0.2;
    /// Row 3 of `a`.
    pub const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
    /// Row 4 of `a`.
    pub const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
    /// Row 5 of `a`.
    pub const A5: [f64; 4] = [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ];
    /// Row 6 of `a`.
    pub const A6: [f64; 5] = [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ];
    /// Row 7 of `a` = the 5th-order weights `b` (stage 2 has weight 0):
    /// entries for stages 1, 3, 4, 5, 6.
    pub const A7: [f64; 5] = [
        35.0 / 384.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ];
    /// Error weights `e = b - b_hat` for stages 1, 3, 4, 5, 6, 7.
    pub const E: [f64; 6] = [
        71.0 / 57600.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ];
    /// Dense output of Shampine (1986), as in `DOPRI5`: weights of stages
    /// 1, 3, 4, 5, 6, 7 in the 5th coefficient of the continuous extension.
    pub const D: [f64; 6] = [
        -12715105075.0 / 11282082432.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ];
}

#[cfg(test)]
mod tests {
    use super::dopri5::*;

    #[test]
    fn rows_sum_to_their_nodes_and_weights_to_one() {
        assert!((A21 - C2).abs() < 1e-15);
        assert!((A3.iter().sum::<f64>() - C3).abs() < 1e-15);
        assert!((A4.iter().sum::<f64>() - C4).abs() < 1e-15);
        assert!((A5.iter().sum::<f64>() - C5).abs() < 1e-14);
        assert!((A6.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!((A7.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        // b - b_hat sums to 0: both are consistent.
        assert!(E.iter().sum::<f64>().abs() < 1e-16);
        assert!((super::rk4::B.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
}
