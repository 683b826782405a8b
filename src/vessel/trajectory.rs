//! A vessel through an integrator: the trajectory, and the energy balance
//! along it.

use crate::body::state::State;
use crate::error::Result;
use crate::ode::{borrow_all, integrate_rhs, DenseOutput, Event, Options, Solution};
use crate::vessel::Vessel;

/// A trajectory of a vessel: times (s), states `(x, y, phi, u, v, r)`, status,
/// counts, events, dense output.
pub type Trajectory = Solution<6>;

/// Simulates `vessel` from `state0` over `t_span` (s) with `options`,
/// locating the roots of `events`.
///
/// The same run as [`integrate`](crate::ode::integrate) of the
/// vessel, but where the processor has fused multiply-add the vessel's
/// right-hand side uses it too (results then differ from `integrate`'s in
/// the last bits, and are as reproducible).
///
/// # Errors
/// A non-finite `state0` (named `state0[i]`) or invalid options.
///
/// # Example
/// ```
/// use hydrobody::{simulate, AddedMass, Options, RigidBody, State, Vessel};
/// use hydrobody::forces::LinearDamping;
/// let vessel = Vessel::new(
///     RigidBody::new(1000.0, 0.0, 0.0, 500.0)?,
///     AddedMass::symmetric_body(100.0, 800.0, 0.0, 200.0)?,
/// )?
/// .with_force(LinearDamping::diagonal(110.0, 400.0, 100.0)?);
/// // Pure surge decays as exp(-t D11 / (m + m11)) = exp(-t / 10).
/// let run = simulate(&vessel, State::from([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]), (0.0, 10.0),
///                    &Options::rk45(1e-10, 1e-12), &[])?;
/// assert!((run.last().unwrap()[3] - (-1.0f64).exp()).abs() < 1e-9);
/// # Ok::<(), hydrobody::Error>(())
/// ```
pub fn simulate(
    vessel: &Vessel,
    state0: State,
    t_span: (f64, f64),
    options: &Options,
    events: &[Event<'_, 6>],
) -> Result<Trajectory> {
    integrate_rhs(vessel, (t_span, state0), options, borrow_all(events))
}

/// The total energy `E = 1/2 nu^T M nu + V(q)` (J) at each output state.
#[must_use]
pub fn energy_along(vessel: &Vessel, trajectory: &Trajectory) -> Vec<f64> {
    trajectory.y.iter().map(|s| vessel.energy(s)).collect()
}

/// Gauss-Legendre nodes on [0, 1] and weights (5 points, exact for degree 9):
/// nodes `(1 +- x)/2` with `x = 0`, `sqrt(5 -+ 2 sqrt(10/7))/3`, weights
/// `128/450` and `(322 +- 13 sqrt 70)/1800`.
fn gauss5() -> [(f64, f64); 5] {
    let a = (5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let b = (5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let wa = (322.0 + 13.0 * 70.0f64.sqrt()) / 1800.0;
    let wb = (322.0 - 13.0 * 70.0f64.sqrt()) / 1800.0;
    [
        ((1.0 - b) / 2.0, wb),
        ((1.0 - a) / 2.0, wa),
        (0.5, 128.0 / 450.0),
        ((1.0 + a) / 2.0, wa),
        ((1.0 + b) / 2.0, wb),
    ]
}

/// The work (J) of the non-conservative forces over the run,
/// `W = integral of nu^T tau^nc dt`, by 5-point Gauss-Legendre quadrature of
/// the power on each step's continuous extension. With the energy at both
/// ends, `E(t_end) - E(t0) - W` is the energy-balance residual (docs/src/physics.md,
/// "Invariants": `dE/dt = nu^T tau^nc`).
#[must_use]
pub fn work_of_forces(vessel: &Vessel, dense: &DenseOutput<6>) -> f64 {
    let gauss = gauss5();
    dense
        .segments
        .iter()
        .map(|seg| {
            let (a, b) = (seg.t_old(), seg.t_new());
            let h = b - a;
            gauss
                .iter()
                .map(|&(x, w)| {
                    let t = a + x * h;
                    w * vessel.power(t, &seg.eval(t))
                })
                .sum::<f64>()
                * h
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_weights_integrate_polynomials_exactly() {
        let g = gauss5();
        assert!((g.iter().map(|g| g.1).sum::<f64>() - 1.0).abs() < 1e-15);
        // integral of x^9 on [0, 1] = 1/10.
        let i9: f64 = g.iter().map(|&(x, w)| w * x.powi(9)).sum();
        assert!((i9 - 0.1).abs() < 1e-15);
    }
}
