//! The vessel: a rigid body, its added mass and the forces on it, with the
//! equations of motion in body axes and in inertial coordinates, and the
//! invariants that hold them to account.
//!
//! Body axes (Kirchhoff; Fossen's form), docs/src/physics.md, "Equations of motion":
//!
//! ```text
//! M nudot + C(nu) nu = tau,   M = M_RB + M_A,   p = M nu = (p_x, p_y, h)
//! C(nu) nu = (-r p_y,  r p_x,  u p_y - v p_x)
//! ```
//!
//! Inertial coordinates (Lagrange, with `T = 1/2 qdot^T M_q(phi) qdot`):
//!
//! ```text
//! M_q qddot + G(phi, qdot) = Q,   M_q = B M B^T,   Q = B tau
//! G = phidot (dM_q/dphi) qdot - 1/2 (qdot^T (dM_q/dphi) qdot) e_phi
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::body::added_mass::{min_eigenvalue, AddedMass};
use crate::body::frame::{body_to_inertial, kinematics, rotation};
use crate::body::state::State;
use crate::body::RigidBody;
use crate::environment::current::Current;
use crate::error::{finite_entries, Error, Result};
use crate::forces::{Force, ForceModel};
use crate::numeric::mul_add::{MulAdd, Separate};
pub(crate) use coefficients::Coefficients;
use coefficients::{momentum_cross, top_rows};

mod coefficients;
pub mod reference;
pub mod trajectory;

/// Which added-mass inertial terms `C_A(nu) nu` a vessel's equations carry
/// (`M_A` itself is always in the inertia). For `M_A = diag(m_x, m_y, J_z)`,
/// `C_A(nu) nu = (-m_y v r, m_x u r, (m_y - m_x) u v)`, the last entry the
/// Munk moment. A model's hydrodynamic coefficients are only valid in the
/// convention they were fitted in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddedMassTerms {
    /// All of `C_A(nu) nu` (Kirchhoff): potential-flow coefficients, ROVs,
    /// AUVs, Fossen's models.
    #[default]
    Full,
    /// The surge and sway entries (`-m_y v r`, `m_x u r` for a diagonal
    /// `M_A`) but no yaw entry, no Munk moment: it is inside the fitted
    /// `N'_v` (MMG standard method, Yasukawa & Yoshimura 2015, eq. 4).
    Mmg,
    /// No `C_A` at all, `C_RB(nu) nu` kept: every hydrodynamic term,
    /// the added mass's inertial terms among them, is in the fitted
    /// force model.
    None,
    /// No `C(nu) nu` at all, the rigid body's terms included: `M nudot =
    /// tau`. The convention of Abkowitz / Taylor-series models (Abkowitz
    /// 1964; the Mariner of Chislett & Strom-Tejsen 1965), whose
    /// expansions carry the rigid body's inertial terms in their
    /// coefficients (tabulated as `X'_vr + m'`, `Y'_r - m' u'`, `N'_r - m'
    /// x'_G u'`). In a current the whole equation takes the motion through
    /// the water, `M nudot_r = tau(nu_r)` (see
    /// [`Vessel::with_current`]). With `None` it is the only convention
    /// that accepts a non-symmetric mass matrix
    /// ([`AddedMass::fitted`]); such a model has no energy invariant.
    Taylor,
}

impl AddedMassTerms {
    /// The convention named `name`: `"full"`, `"mmg"`, `"none"` or
    /// `"taylor"` (any case).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `added_mass_terms` for any other name.
    pub fn from_name(name: &str) -> Result<Self> {
        match name.to_ascii_lowercase().as_str() {
            "full" => Ok(Self::Full),
            "mmg" => Ok(Self::Mmg),
            "none" => Ok(Self::None),
            "taylor" => Ok(Self::Taylor),
            _ => Err(Error::InvalidArgument {
                field: "added_mass_terms".into(),
                reason: format!("{name:?}: expected \"full\", \"mmg\", \"none\" or \"taylor\""),
            }),
        }
    }

    /// The name `from_name` reads.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Full => "full",
            Self::Mmg => "mmg",
            Self::None => "none",
            Self::Taylor => "taylor",
        }
    }

    /// Whether the added mass's inertial terms `C_A` are (partly) in the
    /// equations: then `M_A` must be symmetric.
    #[must_use]
    pub fn has_c_a(self) -> bool {
        matches!(self, Self::Full | Self::Mmg)
    }
}

/// A rigid body with added mass and force models: the system the integrators
/// advance.
///
/// The total mass matrix `M = M_RB + M_A` is formed once and factored once
/// (Cholesky; LU for the non-symmetric matrix of a fitted model) when the
/// vessel is built; the right-hand side then costs a matrix-vector
/// product, with no solve and no allocation.
///
/// By default all the added-mass Coriolis and centripetal terms `C_A(nu) nu`
/// (the Munk moment among them) are in the equations. A model whose
/// hydrodynamic coefficients were fitted with some of them inside chooses
/// its convention with [`Vessel::with_added_mass_terms`] (see
/// [`AddedMassTerms`]: MMG keeps the surge and sway terms and drops only the
/// Munk moment); `M_A` always stays in the inertia.
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use hydrobody::{AddedMass, RigidBody, State, Vessel};
/// use hydrobody::forces::LinearDamping;
/// let vessel = Vessel::new(
///     RigidBody::new(1000.0, 0.0, 0.0, 500.0)?,
///     AddedMass::symmetric_body(100.0, 800.0, 0.0, 200.0)?,
/// )?
/// .with_force(LinearDamping::diagonal(50.0, 400.0, 100.0)?);
/// // Pure surge: the damping decelerates it at D11 u / (m + m11).
/// let d = vessel.derivative(0.0, &State::from([0.0, 0.0, 0.0, 2.0, 0.0, 0.0]));
/// assert_relative_eq!(d[3], -50.0 * 2.0 / 1100.0);
/// # Ok::<(), hydrobody::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Vessel {
    body: RigidBody,
    added_mass: AddedMass,
    forces: Vec<Force>,
    added_mass_terms: AddedMassTerms,
    /// `M = M_RB + M_A`.
    m: Matrix3<f64>,
    /// `M^-1`.
    m_inv: Matrix3<f64>,
    /// `M_RB` and `M_A` apart: the right-hand side in a current reads them.
    m_rb: Matrix3<f64>,
    m_a: Matrix3<f64>,
    /// The water's motion, if any.
    current: Option<Current>,
    /// The models other than the built-ins, evaluated one by one.
    others: Vec<Force>,
    /// What the right-hand side reads: the built-in forces summed (linear
    /// damping matrices, quadratic coefficients, constant body forces), the
    /// matrix whose momentum enters `C(nu) nu` (`M`, or `M_RB` without
    /// `C_A`) and `M^-1` (from the Cholesky factor).
    coef: Coefficients<f64>,
}

impl Vessel {
    /// A vessel with no forces, `C_A` included.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] when `M = M_RB + M_A` has no Cholesky
    /// factor; [`Error::InvalidArgument`] for a non-symmetric (fitted) added
    /// mass, which needs [`Vessel::with_terms`] and a convention without `C_A`.
    pub fn new(body: RigidBody, added_mass: AddedMass) -> Result<Self> {
        Self::with_terms(body, added_mass, AddedMassTerms::Full)
    }

    /// A vessel with no forces and the added-mass terms `terms`.
    ///
    /// A symmetric `M = M_RB + M_A` must be positive definite (Cholesky).
    /// A fitted model's non-symmetric one ([`AddedMass::fitted`]) is taken
    /// as it is, with [`AddedMassTerms::Taylor`] or
    /// [`AddedMassTerms::None`] only, and must be invertible (LU; its
    /// smallest singular value above `1e-12` times its largest). Such a
    /// vessel has no energy invariant: [`kinetic_energy`](Self::kinetic_energy)
    /// then reads only `M`'s symmetric part and nothing conserves it.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] (symmetric `M`);
    /// [`Error::InvalidArgument`] naming `added_mass_terms` for a
    /// non-symmetric `M_A` with `C_A` terms, or `mass matrix` for a
    /// singular one.
    pub fn with_terms(
        body: RigidBody,
        added_mass: AddedMass,
        terms: AddedMassTerms,
    ) -> Result<Self> {
        let m = body.mass_matrix() + added_mass.matrix();
        let m_inv = if added_mass.is_symmetric() {
            m.cholesky()
                .ok_or(Error::NotPositiveDefinite {
                    matrix: "total mass matrix M = M_RB + M_A",
                    rule: "positive definite",
                    min_eigenvalue: min_eigenvalue(&m),
                })?
                .inverse()
        } else {
            check_terms_for_asymmetry(&added_mass, terms)?;
            general_inverse(&m)?
        };
        let vessel = Self {
            body,
            added_mass,
            forces: Vec::new(),
            added_mass_terms: AddedMassTerms::Full,
            m,
            m_inv,
            m_rb: body.mass_matrix(),
            m_a: added_mass.matrix(),
            current: None,
            others: Vec::new(),
            coef: Coefficients::new(&m, &m_inv),
        };
        Ok(vessel.set_terms(terms))
    }

    /// The right-hand side's numbers, for batches that gather several
    /// vessels: the built-in forces, and one MMG model if that is the only
    /// other force (none for a vessel whose right-hand side needs more:
    /// other force models, a current).
    pub(crate) fn coefficients(&self) -> Option<&Coefficients<f64>> {
        let whole = self.others.is_empty() || self.coef.has_mmg();
        (whole && self.current.is_none()).then_some(&self.coef)
    }

    /// The same vessel in a uniform current. Its hydrodynamic forces (see
    /// [`ForceModel::sees_water`]) are given the velocity relative to the
    /// water, `nu_r = nu - nu_c`, and its added-mass terms take `nu_r` and
    /// `nudot_r` (Fossen 2021, ch. 10.3; manoeuvring.md section 5):
    ///
    /// ```text
    /// M_RB nudot + C_RB(nu) nu + M_A nudot_r + C_A(nu_r) nu_r = tau(nu_r)
    /// nu_c = (B^T V_c, 0),  nudot_c = (r v_c, -r u_c, 0) + (B^T Vdot_c, 0)
    /// ```
    ///
    /// with `C_A` as the vessel's [`AddedMassTerms`] keep it
    /// ([`AddedMassTerms::Taylor`]: `M nudot_r = tau(nu_r)`, the identity
    /// below with no `C` at all). A current that
    /// changes in time also pushes the body with the pressure gradient that
    /// accelerates the water, `tau_FK = M_RB (B^T Vdot_c, 0)` (Froude-Krylov,
    /// the displaced water's mass taken as the body's: a floating or
    /// neutrally buoyant body), so that a body moving with the water stays
    /// with it. (Together the two make the equation one of the motion
    /// through the water alone: `M nudot_r + C(nu_r) nu_r = tau(nu_r)`,
    /// Fossen's Property 10.1 extended to a changing current.) The state
    /// stays the motion over ground (`x, y` of the track, `nu` over ground);
    /// [`water_velocity`](Self::water_velocity) gives `nu_r`. The energy and
    /// impulse functions are those of the motion over ground.
    #[must_use]
    pub fn with_current(mut self, current: Current) -> Self {
        self.current = Some(current);
        self
    }

    /// The current the vessel is in, if any.
    #[must_use]
    pub fn current(&self) -> Option<&Current> {
        self.current.as_ref()
    }

    /// The velocity through the water, `nu_r = nu - nu_c` (m/s, m/s,
    /// rad/s): `nu` itself with no current.
    #[must_use]
    pub fn water_velocity(&self, t: f64, state: &State) -> Vector3<f64> {
        let nu = Vector3::new(state[3], state[4], state[5]);
        match &self.current {
            None => nu,
            Some(c) => nu - c.in_body_axes(t, state[2], state[5]).0,
        }
    }

    /// `state` with the velocity through the water in place of the
    /// velocity over ground: what the hydrodynamic forces see.
    #[inline]
    pub(crate) fn water_state(&self, t: f64, state: &State) -> State {
        if self.current.is_none() {
            return *state;
        }
        let nu_r = self.water_velocity(t, state);
        State::from([state[0], state[1], state[2], nu_r.x, nu_r.y, nu_r.z])
    }

    /// Adds a force model.
    #[must_use]
    pub fn with_force(mut self, force: impl Into<Force>) -> Self {
        let force = force.into();
        match &force {
            Force::LinearDamping(d) => self.coef.add_damping(&d.matrix()),
            Force::QuadraticDamping(q) => self.coef.add_quadratic(&q.coefficients()),
            Force::BodyForce(b) => self.coef.add_body_force(&b.tau()),
            other => self.others.push(other.clone()),
        }
        self.coef.set_mmg(match self.others.as_slice() {
            [Force::Mmg(m)] => Some(*m.terms()),
            _ => None,
        });
        self.forces.push(force);
        self
    }

    /// The same vessel (body, added mass, added-mass terms, current) with
    /// `forces` in place of its own.
    #[must_use]
    pub fn with_forces_replaced(&self, forces: impl IntoIterator<Item = Force>) -> Self {
        let bare = Self {
            forces: Vec::new(),
            others: Vec::new(),
            coef: Coefficients::new(&self.m, &self.m_inv),
            ..self.clone()
        };
        bare.set_terms(self.added_mass_terms).with_forces(forces)
    }

    /// Adds several force models.
    #[must_use]
    pub fn with_forces(self, forces: impl IntoIterator<Item = Force>) -> Self {
        forces.into_iter().fold(self, Self::with_force)
    }

    /// The same vessel with the inertial terms of `C(nu) nu` that `terms`
    /// keeps (default [`AddedMassTerms::Full`]).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `added_mass_terms`: `C_A` terms
    /// (full, MMG) for a vessel whose added mass is not symmetric.
    pub fn with_added_mass_terms(self, terms: AddedMassTerms) -> Result<Self> {
        check_terms_for_asymmetry(&self.added_mass, terms)?;
        Ok(self.set_terms(terms))
    }

    /// Sets the terms (checked by the caller).
    fn set_terms(mut self, terms: AddedMassTerms) -> Self {
        self.added_mass_terms = terms;
        let m_rb = self.m_rb;
        let (k, k_n) = match terms {
            AddedMassTerms::Full => (self.m, self.m),
            AddedMassTerms::Mmg => (self.m, m_rb),
            AddedMassTerms::None => (m_rb, m_rb),
            AddedMassTerms::Taylor => (Matrix3::zeros(), Matrix3::zeros()),
        };
        self.coef.set_coriolis_matrices(&k, &k_n);
        self
    }

    /// The rigid body.
    #[must_use]
    pub fn body(&self) -> &RigidBody {
        &self.body
    }
    /// The added mass.
    #[must_use]
    pub fn added_mass(&self) -> &AddedMass {
        &self.added_mass
    }
    /// The force models, in the order they were added.
    #[must_use]
    pub fn forces(&self) -> &[Force] {
        &self.forces
    }
    /// Which added-mass terms of `C(nu) nu` are in the equations.
    #[must_use]
    pub fn added_mass_terms(&self) -> AddedMassTerms {
        self.added_mass_terms
    }

    /// The total mass matrix in body axes, `M = M_RB + M_A` (kg, kg m, kg m^2).
    #[must_use]
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        self.m
    }

    /// The mass matrix in inertial coordinates, `M_q(phi) = B M B^T`.
    #[must_use]
    pub fn inertial_mass_matrix(&self, phi: f64) -> Matrix3<f64> {
        crate::body::frame::matrix_to_inertial(phi, &self.m)
    }

    /// The Coriolis and centripetal term `C(nu) nu = (-r p_y, r p_x, u p_y - v p_x)`
    /// with `p = M nu` (or `p = M_RB nu` without `C_A`) (N, N, N m).
    #[inline(always)]
    #[must_use]
    pub fn coriolis(&self, nu: &Vector3<f64>) -> Vector3<f64> {
        Vector3::from(self.coef.coriolis::<Separate>([nu.x, nu.y, nu.z]))
    }

    /// The sum of the generalized forces `tau = (X, Y, N)` of all models, body
    /// axes: the built-ins summed, `tau_0 - D nu - q o |nu| o nu`, plus each
    /// other model.
    #[inline(always)]
    #[must_use]
    pub fn generalized_force(&self, t: f64, state: &State) -> Vector3<f64> {
        match &self.current {
            None => Vector3::from(self.tau::<Separate>(t, state)),
            Some(_) => self.tau_in_current(t, state, &self.water_state(t, state)),
        }
    }

    /// The body accelerations `nudot = M^-1 (tau - C(nu) nu)` (m/s^2, rad/s^2).
    #[inline(always)]
    #[must_use]
    pub fn body_acceleration(&self, t: f64, state: &State) -> Vector3<f64> {
        let d = self.rhs::<Separate>(t, state);
        Vector3::new(d[3], d[4], d[5])
    }

    /// The time derivative of the state `(x, y, phi, u, v, r)`, body form:
    /// `(B(phi) nu, M^-1 (tau - C(nu) nu))`. Allocation-free.
    #[inline(always)]
    #[must_use]
    pub fn derivative(&self, t: f64, state: &State) -> State {
        self.rhs::<Separate>(t, state)
    }

    /// The one right-hand side, with `a b + c` evaluated by `A`: the
    /// derivative of the built-ins' coefficients for the total force.
    #[inline(always)]
    fn rhs<A: MulAdd>(&self, t: f64, state: &State) -> State {
        if let Some(c) = &self.current {
            return self.rhs_in_current(c, t, state, &Vector3::zeros());
        }
        let y = [state[0], state[1], state[2], state[3], state[4], state[5]];
        State::from(self.coef.derivative::<A>(&y, self.tau::<A>(t, state)))
    }

    /// The derivative with the force `extra` (body axes) added to the
    /// models' own: how a [`Ship`](crate::marine::ship::Ship) adds the MMG force
    /// at its actuators' states.
    #[inline(always)]
    pub(crate) fn derivative_with<A: MulAdd>(
        &self,
        t: f64,
        state: &State,
        extra: &Vector3<f64>,
    ) -> State {
        if let Some(c) = &self.current {
            return self.rhs_in_current(c, t, state, extra);
        }
        let y = [state[0], state[1], state[2], state[3], state[4], state[5]];
        let tau = self.tau::<A>(t, state);
        let tau = [tau[0] + extra.x, tau[1] + extra.y, tau[2] + extra.z];
        State::from(self.coef.derivative::<A>(&y, tau))
    }

    /// The derivative in `current`, `extra` added to the force (see
    /// [`with_current`](Self::with_current)):
    /// `nudot = M^-1 (tau(nu_r) + extra + tau_FK - C_RB(nu) nu - C_A(nu_r) nu_r + M_A nudot_c)`.
    #[inline(never)]
    fn rhs_in_current(
        &self,
        current: &Current,
        t: f64,
        state: &State,
        extra: &Vector3<f64>,
    ) -> State {
        let (phi, r) = (state[2], state[5]);
        let nu = Vector3::new(state[3], state[4], r);
        let (nu_c, nudot_c) = current.in_body_axes(t, phi, r);
        let nu_r = nu - nu_c;
        let water = State::from([state[0], state[1], phi, nu_r.x, nu_r.y, r]);
        let (m_rb, m_a) = (&self.m_rb, &self.m_a);
        let qdot = body_to_inertial(phi, &nu);
        if self.added_mass_terms == AddedMassTerms::Taylor {
            let nudot = self.m_inv * (self.tau_in_current(t, state, &water) + extra) + nudot_c;
            return State::from([qdot.x, qdot.y, r, nudot.x, nudot.y, nudot.z]);
        }
        let tau =
            self.tau_in_current(t, state, &water) + extra + froude_krylov(current, t, phi, m_rb);
        let c_rb = momentum_cross_of(&(m_rb * nu), &nu);
        let c_a = match self.added_mass_terms {
            AddedMassTerms::Full => momentum_cross_of(&(m_a * nu_r), &nu_r),
            AddedMassTerms::Mmg => {
                let c = momentum_cross_of(&(m_a * nu_r), &nu_r);
                Vector3::new(c.x, c.y, 0.0)
            }
            AddedMassTerms::None | AddedMassTerms::Taylor => Vector3::zeros(),
        };
        let nudot = self.m_inv * (tau - c_rb - c_a + m_a * nudot_c);
        State::from([qdot.x, qdot.y, r, nudot.x, nudot.y, nudot.z])
    }

    /// The force in a current: the built-ins and each hydrodynamic model at
    /// the state through the water `water`, the others at `state`.
    fn tau_in_current(&self, t: f64, state: &State, water: &State) -> Vector3<f64> {
        let tau = Vector3::from(self.coef.tau::<Separate>([water[3], water[4], water[5]]));
        let at = |f: &Force| if f.sees_water() { water } else { state };
        let sum = self
            .others
            .iter()
            .fold(tau, |acc, f| acc + f.force(t, at(f)));
        if !(sum.x + sum.y + sum.z).is_finite() {
            self.note_non_finite(t, at);
        }
        sum
    }

    /// `tau`, with `a b + c` evaluated by `A` in the built-ins.
    #[inline(always)]
    fn tau<A: MulAdd>(&self, t: f64, state: &State) -> [f64; 3] {
        let tau = self.coef.tau::<A>([state[3], state[4], state[5]]);
        if self.others.is_empty() {
            tau
        } else {
            let o = self.other_forces(t, *state);
            [tau[0] + o.x, tau[1] + o.y, tau[2] + o.z]
        }
    }

    /// The forces other than the built-ins, one by one.
    #[inline(never)]
    fn other_forces(&self, t: f64, state: State) -> Vector3<f64> {
        let sum = self
            .others
            .iter()
            .fold(Vector3::zeros(), |acc, f| acc + f.force(t, &state));
        // One test of the sum (a NaN or an infinity in any term makes it
        // non-finite); the walk that finds the model only on a failure.
        if !(sum.x + sum.y + sum.z).is_finite() {
            self.note_non_finite(t, |_| &state);
        }
        sum
    }

    /// Notes, for the run's message, the first of the other forces that is
    /// not finite at `t` (each at the state `at` gives it): the integrator
    /// sees only the state component the force entered.
    #[cold]
    #[inline(never)]
    fn note_non_finite<'s>(&self, t: f64, at: impl Fn(&Force) -> &'s State) {
        for f in &self.others {
            crate::forces::note_non_finite(f, t, &f.force(t, at(f)));
        }
    }

    /// The inertial accelerations `qddot = (xddot, yddot, phiddot)` from
    /// Lagrange's equations in inertial coordinates, given the state in body
    /// form `(x, y, phi, u, v, r)`.
    ///
    /// Written independently of the body form: `M_q(phi) qddot = B tau - G` with
    /// `G = phidot M_q' qdot - 1/2 (qdot^T M_q' qdot) e_phi`, where
    /// `M_q' = dM_q/dphi = B' M B^T + B M B'^T`, solved by a Cholesky factor of
    /// `M_q`. The added-mass terms a convention leaves out are taken out
    /// explicitly: `G -= B (C_A(nu) nu - kept)`. In a current the fluid's
    /// kinetic energy takes the velocity through the water, `w = qdot -
    /// (V_c, 0)`: `G = phidot (M_q,RB' qdot + M_q,A' w) - 1/2 (qdot^T
    /// M_q,RB' qdot + w^T M_q,A' w) e_phi - M_q,A (Vdot_c, 0)`, with `nu_r`
    /// in `C_A`, and the Froude-Krylov force of a changing current in `Q`.
    /// [`AddedMassTerms::Taylor`] leaves out `C(nu_r) nu_r`, the rigid
    /// body's part too (by Fossen's Property 10.1 the equation through the
    /// water is then `M nudot_r = tau`).
    ///
    /// A non-symmetric mass matrix (a fitted model) has no kinetic energy
    /// and so no Lagrange form: its inertial accelerations come from the
    /// kinematics instead, `nudot_r = B^T wdot + phidot B'^T w`, so that
    /// `M_q wdot = B tau - phidot B M B'^T w` ([`AddedMassTerms::Taylor`];
    /// [`AddedMassTerms::None`] keeps `C_RB(nu) nu` over ground and `M_A`
    /// through the water), solved by LU, `qddot = wdot + (Vdot_c, 0)`.
    /// Meant for verification and
    /// for users who want inertial quantities; the integrators use
    /// [`Vessel::derivative`].
    #[must_use]
    pub fn inertial_acceleration(&self, t: f64, state: &State) -> Vector3<f64> {
        if !self.added_mass.is_symmetric() {
            return self.inertial_acceleration_fitted(t, state);
        }
        // In a current the fluid's part of T takes the velocity through the
        // water, w = qdot - (V_c, 0): T = 1/2 qdot^T M_q,RB qdot + 1/2 w^T M_q,A w.
        let InertialMotion {
            phi,
            qdot,
            w,
            vdot_c,
            b,
            db,
            ..
        } = self.inertial_motion(t, state);
        let in_q = |m: &Matrix3<f64>| {
            (
                b * m * b.transpose(),
                db * m * b.transpose() + b * m * db.transpose(),
            )
        };
        let (mq_rb, dmq_rb) = in_q(&self.body.mass_matrix());
        let (mq_a, dmq_a) = in_q(&self.added_mass.matrix());
        let mut g = (dmq_rb * qdot + dmq_a * w) * qdot.z;
        g.z -= 0.5 * (qdot.dot(&(dmq_rb * qdot)) + w.dot(&(dmq_a * w)));
        g -= mq_a * vdot_c;
        let nu_r = crate::body::frame::inertial_to_body(phi, &w);
        let ma = top_rows(&self.added_mass.matrix());
        let ca = Vector3::from(momentum_cross::<Separate, f64>(
            &ma,
            None,
            [nu_r.x, nu_r.y, nu_r.z],
        ));
        let left_out = match self.added_mass_terms {
            AddedMassTerms::Full => Vector3::zeros(),
            AddedMassTerms::Mmg => Vector3::new(0.0, 0.0, ca.z),
            AddedMassTerms::None => ca,
            AddedMassTerms::Taylor => {
                let rb = top_rows(&self.body.mass_matrix());
                ca + Vector3::from(momentum_cross::<Separate, f64>(
                    &rb,
                    None,
                    [nu_r.x, nu_r.y, nu_r.z],
                ))
            }
        };
        g -= b * left_out;
        let fk = self
            .current
            .as_ref()
            .map_or(Vector3::zeros(), |c| froude_krylov(c, t, phi, &self.m_rb));
        let q = b * (self.generalized_force(t, state) + fk);
        match (mq_rb + mq_a).cholesky() {
            Some(ch) => ch.solve(&(q - g)),
            None => Vector3::repeat(f64::NAN),
        }
    }

    /// The motion of `state` in inertial terms, and the current's.
    fn inertial_motion(&self, t: f64, state: &State) -> InertialMotion {
        let phi = state[2];
        let nu = Vector3::new(state[3], state[4], state[5]);
        let qdot = body_to_inertial(phi, &nu);
        let ([vcx, vcy], [acx, acy]) = self
            .current
            .as_ref()
            .map_or(([0.0; 2], [0.0; 2]), |c| c.at(t));
        let (s, c) = crate::body::frame::sin_cos(phi);
        InertialMotion {
            phi,
            nu,
            qdot,
            w: qdot - Vector3::new(vcx, vcy, 0.0),
            vdot_c: Vector3::new(acx, acy, 0.0),
            b: rotation(phi),
            db: Matrix3::new(-s, -c, 0.0, c, -s, 0.0, 0.0, 0.0, 0.0),
        }
    }

    /// [`inertial_acceleration`](Self::inertial_acceleration) of a
    /// non-symmetric mass matrix, from the kinematics.
    fn inertial_acceleration_fitted(&self, t: f64, state: &State) -> Vector3<f64> {
        let InertialMotion {
            phi,
            nu,
            qdot,
            w,
            vdot_c,
            b,
            db,
        } = self.inertial_motion(t, state);
        let db_t = db.transpose();
        let tau = self.generalized_force(t, state);
        let (m_rb, m_a) = (&self.m_rb, &self.m_a);
        // The body-axis balance with the accelerations written as
        // B^T (inertial acceleration) + phidot B'^T (inertial velocity),
        // solved for wdot; Taylor: all of M on the motion through the water.
        let (lhs, rhs) = match self.added_mass_terms {
            AddedMassTerms::Taylor => (self.m * b.transpose(), tau - self.m * db_t * w * qdot.z),
            _ => {
                // None: M_RB (B^T qddot + phidot B'^T qdot) + C_RB(nu) nu
                //   + M_A (B^T wdot + phidot B'^T w) = tau + tau_FK,
                // qddot = wdot + Vdot_c.
                let fk = self
                    .current
                    .as_ref()
                    .map_or(Vector3::zeros(), |cur| froude_krylov(cur, t, phi, m_rb));
                let c_rb = momentum_cross_of(&(m_rb * nu), &nu);
                let bt_vdot = b.transpose() * vdot_c;
                (
                    self.m * b.transpose(),
                    tau + fk
                        - c_rb
                        - m_rb * (bt_vdot + db_t * qdot * qdot.z)
                        - m_a * db_t * w * qdot.z,
                )
            }
        };
        match (b * lhs).lu().solve(&(b * rhs)) {
            Some(wdot) => wdot + vdot_c,
            None => Vector3::repeat(f64::NAN),
        }
    }

    /// Kinetic energy of body and fluid, `T = 1/2 nu^T M nu` (J).
    #[must_use]
    pub fn kinetic_energy(&self, state: &State) -> f64 {
        let nu = Vector3::new(state[3], state[4], state[5]);
        0.5 * nu.dot(&(self.m * nu))
    }

    /// Potential energy `V(q)`: the sum over the conservative models (J).
    #[must_use]
    pub fn potential_energy(&self, state: &State) -> f64 {
        self.forces.iter().filter_map(|f| f.potential(state)).sum()
    }

    /// Total energy `E = 1/2 nu^T M nu + V(q)` (J).
    #[must_use]
    pub fn energy(&self, state: &State) -> f64 {
        self.kinetic_energy(state) + self.potential_energy(state)
    }

    /// Power of the non-conservative forces, `nu^T tau^nc` (W): with the state
    /// derivative, `dE/dt` equals it (docs/src/physics.md, "Invariants").
    #[must_use]
    pub fn power(&self, t: f64, state: &State) -> f64 {
        let nu = Vector3::new(state[3], state[4], state[5]);
        self.forces
            .iter()
            .filter(|f| !f.is_conservative())
            .map(|f| nu.dot(&f.force(t, state)))
            .sum()
    }

    /// The inertial linear impulse `(P_X, P_Y)`: the first two entries of `B p`,
    /// `p = M nu` (kg m/s). Constant with no forces (and `C_A` in).
    #[must_use]
    pub fn linear_impulse(&self, state: &State) -> (f64, f64) {
        let p = self.m * Vector3::new(state[3], state[4], state[5]);
        let pi = body_to_inertial(state[2], &p);
        (pi.x, pi.y)
    }

    /// The angular impulse about O, `H_O = h + x P_Y - y P_X` (kg m^2/s).
    /// Constant with no forces (and `C_A` in).
    #[must_use]
    pub fn angular_impulse(&self, state: &State) -> f64 {
        let h = (self.m * Vector3::new(state[3], state[4], state[5])).z;
        let (px, py) = self.linear_impulse(state);
        h + state[0] * py - state[1] * px
    }

    /// Inertial velocities `qdot = B(phi) nu` of a state (m/s, m/s, rad/s).
    #[must_use]
    pub fn inertial_velocity(state: &State) -> Vector3<f64> {
        kinematics(state[2], &Vector3::new(state[3], state[4], state[5]))
    }

    /// The generalized force in inertial coordinates, `Q = B(phi) tau`.
    #[must_use]
    pub fn inertial_generalized_force(&self, t: f64, state: &State) -> Vector3<f64> {
        body_to_inertial(state[2], &self.generalized_force(t, state))
    }

    /// Checks that a state has six finite components, naming the first that is not.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `state[i]`.
    pub fn check_state(state: &State) -> Result<()> {
        finite_entries("state", state.as_slice())
    }
}

/// A state's motion in inertial terms (see [`Vessel::inertial_motion`]).
struct InertialMotion {
    /// Heading (rad).
    phi: f64,
    /// `nu = (u, v, r)`.
    nu: Vector3<f64>,
    /// `qdot = B nu`.
    qdot: Vector3<f64>,
    /// The velocity through the water, `qdot - (V_c, 0)`.
    w: Vector3<f64>,
    /// The current's acceleration, `(Vdot_c, 0)`.
    vdot_c: Vector3<f64>,
    /// `B(phi)`.
    b: Matrix3<f64>,
    /// `dB/dphi`.
    db: Matrix3<f64>,
}

/// Refuses `C_A` terms (full, MMG) for a non-symmetric added mass: its
/// `C_A` would not come from any kinetic energy.
fn check_terms_for_asymmetry(added_mass: &AddedMass, terms: AddedMassTerms) -> Result<()> {
    if terms.has_c_a() && !added_mass.is_symmetric() {
        let m = added_mass.matrix();
        let differ: Vec<String> = [(0, 1), (0, 2), (1, 2)]
            .iter()
            .filter(|&&(i, j)| m[(i, j)] != m[(j, i)])
            .map(|&(i, j)| {
                format!(
                    "m{}{} = {}, m{}{} = {}",
                    i + 1,
                    j + 1,
                    m[(i, j)],
                    j + 1,
                    i + 1,
                    m[(j, i)]
                )
            })
            .collect();
        return Err(Error::InvalidArgument {
            field: "added_mass_terms".into(),
            reason: format!(
                "{:?} keeps C_A terms, which a non-symmetric (fitted) added mass does not have \
                 ({}): use \"taylor\" (no C(nu) nu at all, as Abkowitz models are fitted) \
                 or \"none\"",
                terms.name(),
                differ.join("; "),
            ),
        });
    }
    Ok(())
}

/// `m^-1` of a non-symmetric mass matrix by LU, refusing a singular one
/// (smallest singular value below `1e-12` times the largest).
fn general_inverse(m: &Matrix3<f64>) -> Result<Matrix3<f64>> {
    finite_entries("mass matrix", m.as_slice())?;
    let sv = m.singular_values();
    let (lo, hi) = (sv.min(), sv.max());
    match m.lu().try_inverse() {
        Some(inv) if lo > 1e-12 * hi => Ok(inv),
        _ => Err(Error::InvalidArgument {
            field: "mass matrix".into(),
            reason: format!(
                "M = M_RB + M_A is singular (singular values from {lo:e} to {hi:e}): \
                 it gives no accelerations"
            ),
        }),
    }
}

/// The force of the pressure gradient that accelerates the water (Froude
/// and Krylov): the displaced water's mass, taken as the body's (a floating
/// or neutrally buoyant body), times the water's acceleration, at the
/// centre of gravity: `M_RB (B^T Vdot_c, 0)`. Zero in a constant current.
fn froude_krylov(current: &Current, t: f64, phi: f64, m_rb: &Matrix3<f64>) -> Vector3<f64> {
    let (_, [ax, ay]) = current.at(t);
    if ax == 0.0 && ay == 0.0 {
        return Vector3::zeros();
    }
    m_rb * crate::body::frame::inertial_to_body(phi, &Vector3::new(ax, ay, 0.0))
}

/// `(-r p_y, r p_x, u p_y - v p_x)`: the cross term of the momentum `p` at
/// the velocity `nu = (u, v, r)`.
fn momentum_cross_of(p: &Vector3<f64>, nu: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-nu.z * p.y, nu.z * p.x, nu.x * p.y - nu.y * p.x)
}

impl crate::ode::OdeSystem<6> for Vessel {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &State) -> State {
        self.derivative(t, y)
    }

    fn component_name(&self, i: usize) -> Option<&'static str> {
        crate::body::state::STATE_NAMES.get(i).copied()
    }
}

/// What [`simulate`](crate::simulate()) and the batches integrate: the same
/// right-hand side, fused where the processor has FMA.
impl crate::ode::Rhs<6> for Vessel {
    #[inline(always)]
    fn eval<A: MulAdd>(&self, t: f64, y: &State) -> State {
        self.rhs::<A>(t, y)
    }

    fn name(&self, i: usize) -> Option<&'static str> {
        crate::body::state::STATE_NAMES.get(i).copied()
    }

    fn validity_note(&self) -> String {
        crate::forces::validity_note()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn v1_like() -> Vessel {
        Vessel::new(
            RigidBody::new(6.0e6, 1.5, 0.2, 2.166e9).unwrap(),
            AddedMass::symmetric_body(3.0e5, 4.8e6, 9.12e6, 1.386e9).unwrap(),
        )
        .unwrap()
    }

    #[test]
    fn added_mass_terms_are_read_by_name_in_any_case() {
        use AddedMassTerms::{Full, Mmg, None, Taylor};
        for (name, terms, c_a) in [
            ("full", Full, true),
            ("MMG", Mmg, true),
            ("None", None, false),
            ("taylor", Taylor, false),
        ] {
            assert_eq!(AddedMassTerms::from_name(name).unwrap(), terms);
            assert_eq!(terms.name(), name.to_ascii_lowercase());
            assert_eq!(terms.has_c_a(), c_a, "{name}");
        }
        let e = AddedMassTerms::from_name("fossen").unwrap_err();
        assert!(
            e.to_string().starts_with("added_mass_terms: \"fossen\""),
            "{e}"
        );
    }

    /// Through the water: `nu_r = nu - (B^T V_c, 0)`. Heading 90 deg in a
    /// current of 1 m/s toward +x (north): the current is 1 m/s to port,
    /// `v_c = -1`.
    #[test]
    fn the_velocity_through_the_water_is_the_velocity_less_the_current() {
        let state = State::from([0.0, 0.0, std::f64::consts::FRAC_PI_2, 3.0, 0.5, 0.01]);
        assert_eq!(
            v1_like().water_velocity(0.0, &state),
            Vector3::new(3.0, 0.5, 0.01)
        );
        let moving = v1_like().with_current(Current::velocity(1.0, 0.0).unwrap());
        let nu_r = moving.water_velocity(0.0, &state);
        assert_relative_eq!(nu_r, Vector3::new(3.0, 1.5, 0.01), epsilon = 1e-15);
    }

    /// Replacing the forces keeps the body, the added mass, its terms and the
    /// current, and holds only the new forces (the built-in damping's
    /// coefficients included).
    #[test]
    fn forces_replaced_keep_everything_else() {
        let damped = v1_like()
            .with_added_mass_terms(AddedMassTerms::Mmg)
            .unwrap()
            .with_current(Current::velocity(0.3, 0.0).unwrap())
            .with_force(crate::forces::LinearDamping::diagonal(1e5, 1e6, 1e8).unwrap());
        let thrust = crate::forces::BodyForce::new(2e5, 0.0, 0.0).unwrap();
        let replaced = damped.with_forces_replaced([Force::from(thrust)]);
        let built = v1_like()
            .with_added_mass_terms(AddedMassTerms::Mmg)
            .unwrap()
            .with_current(Current::velocity(0.3, 0.0).unwrap())
            .with_force(thrust);
        assert_eq!(replaced, built);
        let state = State::from([0.0, 0.0, 0.4, 2.0, 0.1, 0.01]);
        assert_eq!(
            replaced.derivative(0.0, &state),
            built.derivative(0.0, &state)
        );
    }

    /// The batch lanes take a vessel's numbers only when they are its whole
    /// right-hand side: built-in forces, or those and one MMG model, in
    /// still water.
    #[test]
    fn coefficients_are_given_only_for_a_whole_right_hand_side() {
        let damping = crate::forces::LinearDamping::diagonal(1e5, 1e6, 1e8).unwrap();
        let plain = v1_like().with_force(damping);
        assert!(plain.coefficients().is_some());
        let spring = crate::forces::Spring::new((1.0, 0.0), (0.0, 0.0), 1e3, 0.0).unwrap();
        assert!(plain.clone().with_force(spring).coefficients().is_none());
        let current = Current::velocity(0.3, 0.0).unwrap();
        assert!(plain.clone().with_current(current).coefficients().is_none());
        let mmg =
            crate::forces::Mmg::try_from(crate::marine::presets::kvlcc2_mmg_model_scale()).unwrap();
        assert!(plain.clone().with_force(mmg).coefficients().is_some());
        let both = plain.with_force(mmg).with_force(spring);
        assert!(
            both.coefficients().is_none(),
            "an MMG model beside another force"
        );
    }

    #[test]
    fn added_mass_coriolis_matches_the_closed_form_of_physics_md() {
        // docs/src/physics.md: the added-mass part of C(nu) nu for the symmetric M_A is
        // (-(m22 v + m23 r) r, m11 u r, (m22 - m11) u v + m23 u r).
        let v = v1_like();
        let nu = Vector3::new(2.0, -0.3, 0.02);
        let (m11, m22, m23) = (3.0e5, 4.8e6, 9.12e6);
        let expected_a = Vector3::new(
            -(m22 * nu.y + m23 * nu.z) * nu.z,
            m11 * nu.x * nu.z,
            (m22 - m11) * nu.x * nu.y + m23 * nu.x * nu.z,
        );
        let rb = v
            .clone()
            .with_added_mass_terms(AddedMassTerms::None)
            .unwrap()
            .coriolis(&nu);
        assert_relative_eq!(v.coriolis(&nu) - rb, expected_a, max_relative = 1e-12);
    }

    #[test]
    fn mmg_terms_are_yasukawa_and_yoshimura_eq_4() {
        // MMG (Yasukawa & Yoshimura 2015, eq. 4), about midship, CG at x_G:
        //   (m + m_x) udot - (m + m_y) v r - x_G m r^2      = X
        //   (m + m_y) vdot + (m + m_x) u r + x_G m rdot      = Y
        //   (I_zG + x_G^2 m + J_z) rdot + x_G m (vdot + u r) = N
        // written out here and solved for the accelerations, against the
        // kernel's body form with the MMG terms, on pseudo-random states.
        let (m, x_g, i_zg) = (3.27 * 1025.0, 0.25, 3.27 * 1025.0 * (0.25f64 * 7.0).powi(2));
        let (mx, my, jz) = (
            0.022 * 0.5 * 1025.0 * 49.0 * 0.46,
            0.223 * 0.5 * 1025.0 * 49.0 * 0.46,
            0.011 * 0.5 * 1025.0 * 2401.0 * 0.46,
        );
        let body = RigidBody::new(m, x_g, 0.0, i_zg).unwrap();
        let added = AddedMass::symmetric_body(mx, my, 0.0, jz).unwrap();
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..50 {
            let tau = Vector3::new(100.0 * next(), 300.0 * next(), 500.0 * next());
            let v = Vessel::new(body, added)
                .unwrap()
                .with_added_mass_terms(AddedMassTerms::Mmg)
                .unwrap()
                .with_force(crate::forces::BodyForce::new(tau.x, tau.y, tau.z).unwrap());
            let s = State::from([
                0.0,
                0.0,
                3.0 * next(),
                1.2 * next(),
                0.3 * next(),
                0.2 * next(),
            ]);
            let (u, vv, r) = (s[3], s[4], s[5]);
            let udot = (tau.x + (m + my) * vv * r + x_g * m * r * r) / (m + mx);
            let (a, b, c) = (m + my, x_g * m, i_zg + x_g * x_g * m + jz);
            let (f, g) = (tau.y - (m + mx) * u * r, tau.z - x_g * m * u * r);
            let det = a * c - b * b;
            let (vdot, rdot) = ((c * f - b * g) / det, (a * g - b * f) / det);
            let d = v.derivative(0.0, &s);
            let want = Vector3::new(udot, vdot, rdot);
            let got = Vector3::new(d[3], d[4], d[5]);
            assert_relative_eq!(got, want, max_relative = 1e-12, epsilon = 1e-12);
            // And the inertial (Lagrange) form takes the same terms out.
            let qdd = v.inertial_acceleration(0.0, &s);
            let (sn, cs) = s[2].sin_cos();
            let xdd = cs * (udot - vv * r) - sn * (vdot + u * r);
            assert_relative_eq!(qdd.x, xdd, max_relative = 1e-9, epsilon = 1e-9);
            assert_relative_eq!(qdd.z, rdot, max_relative = 1e-9, epsilon = 1e-9);
        }
        // Switching all of C_A off is not MMG: the surge and sway terms go too.
        let s = State::from([0.0, 0.0, 0.0, 1.0, 0.2, 0.1]);
        let none = Vessel::new(body, added)
            .unwrap()
            .with_added_mass_terms(AddedMassTerms::None)
            .unwrap();
        let mmg = Vessel::new(body, added)
            .unwrap()
            .with_added_mass_terms(AddedMassTerms::Mmg)
            .unwrap();
        assert!((none.derivative(0.0, &s)[3] - mmg.derivative(0.0, &s)[3]).abs() > 1e-6);
    }

    #[test]
    fn rigid_part_matches_seed_eq_76_corrected() {
        // docs/src/physics.md: with a_x = udot - v r, a_y = vdot + u r,
        //   m a_x - m y_G rdot - m x_G r^2 = X
        //   m a_y + m x_G rdot - m y_G r^2 = Y
        //   J_A rdot + m x_G a_y - m y_G a_x = N
        let body = RigidBody::new(5.0, 0.7, -0.3, 2.0).unwrap();
        let v = Vessel::new(body, AddedMass::zero())
            .unwrap()
            .with_force(crate::forces::BodyForce::new(1.0, -2.0, 0.5).unwrap());
        let s = State::from([0.0, 0.0, 0.3, 1.2, -0.4, 0.9]);
        let d = v.derivative(0.0, &s);
        let (u, vv, r) = (s[3], s[4], s[5]);
        let (ud, vd, rd) = (d[3], d[4], d[5]);
        let (m, xg, yg, ja) = (5.0, 0.7, -0.3, body.j_a());
        let (ax, ay) = (ud - vv * r, vd + u * r);
        assert_relative_eq!(m * ax - m * yg * rd - m * xg * r * r, 1.0, epsilon = 1e-12);
        assert_relative_eq!(m * ay + m * xg * rd - m * yg * r * r, -2.0, epsilon = 1e-12);
        assert_relative_eq!(ja * rd + m * xg * ay - m * yg * ax, 0.5, epsilon = 1e-12);
    }

    #[test]
    fn rigid_inertial_g_matches_seed_eq_63() {
        // docs/src/physics.md: for the rigid body alone G = -m r^2 (x_G c - y_G s, x_G s + y_G c, 0);
        // with no forces M_q qddot = -G.
        let (m, xg, yg) = (5.0, 0.7, -0.3);
        let v = Vessel::new(RigidBody::new(m, xg, yg, 2.0).unwrap(), AddedMass::zero()).unwrap();
        let s = State::from([1.0, 2.0, 0.4, 1.2, -0.4, 0.9]);
        let qdd = v.inertial_acceleration(0.0, &s);
        let (sn, c) = s[2].sin_cos();
        let r = s[5];
        let g = Vector3::new(
            -m * r * r * (xg * c - yg * sn),
            -m * r * r * (xg * sn + yg * c),
            0.0,
        );
        assert_relative_eq!(v.inertial_mass_matrix(s[2]) * qdd, -g, epsilon = 1e-12);
    }

    #[test]
    fn total_mass_matrix_must_be_positive_definite() {
        // An added mass whose negative eigenvalue passes as rounding relative to
        // its huge scale, on a light body: M = M_RB + M_A is not positive definite.
        let ma = AddedMass::symmetric_body(1e20, 1e20, 0.0, -1e5).unwrap();
        let body = RigidBody::new(1.0, 0.0, 0.0, 1.0).unwrap();
        let e = Vessel::new(body, ma).unwrap_err();
        assert!(matches!(e, Error::NotPositiveDefinite { .. }));
        assert!(e.to_string().starts_with("total mass matrix"), "{e}");
    }
}
