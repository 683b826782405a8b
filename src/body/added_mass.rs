//! Added mass: the constant, symmetric, positive semi-definite 3x3 matrix
//! `M_A` of the fluid's inertia, in body axes about the reference point A
//! (or, opted into with [`AddedMass::fitted`], the acceleration derivatives
//! of a fitted model as they were fitted, symmetric or not).
//!
//! The fluid's kinetic energy is `T_f = 1/2 nu^T M_A nu` (docs/src/physics.md,
//! "Parameters"). Constructors cover the six entries, the four of
//! a port-starboard symmetric body, hydrodynamic derivatives, and the
//! potential-flow shapes with known answers (ellipse, circle, flat plate,
//! prolate spheroid).

use std::f64::consts::PI;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::body::frame::shift_mass_matrix;
use crate::error::{finite, non_negative, positive, Error, Result};

/// Relative tolerance (times the largest entry) under which the mirrored
/// entries of a matrix count as equal and a negative eigenvalue counts as
/// rounding: a few units of rounding, no more.
const ROUNDING: f64 = 8.0 * f64::EPSILON;

/// The added-mass matrix `M_A` (kg, kg m, kg m^2), body axes, about A.
///
/// ```text
/// M_A = [[m11, m12, m13],
///        [m12, m22, m23],
///        [m13, m23, m33]]
/// ```
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use hydrobody::AddedMass;
/// // An ellipse 2 m long and 1 m wide, 1 m of span, in fresh water.
/// let ma = AddedMass::ellipse(1.0, 0.5, 1000.0, 1.0)?;
/// assert_relative_eq!(ma.m11(), 1000.0 * std::f64::consts::PI * 0.25);
/// # Ok::<(), hydrobody::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "[[f64; 3]; 3]", into = "[[f64; 3]; 3]")]
pub struct AddedMass {
    m: Matrix3<f64>,
}

/// Hydrodynamic derivatives of the added mass (SNAME notation), as used by
/// manoeuvring models: `X_udot` is the derivative of the surge force `X` with
/// respect to `udot`, and so on. Units: kg for force/acceleration pairs, kg m
/// for the cross terms, kg m^2 for `N_rdot`. Entries left out are zero.
///
/// Sign convention: the derivatives of a physical body are negative on the
/// diagonal (`X_udot < 0`), and [`AddedMass::from_derivatives`] forms
/// `M_A = -[[X_udot, X_vdot, X_rdot], [Y_udot, Y_vdot, Y_rdot], [N_udot, N_vdot, N_rdot]]`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
#[allow(missing_docs)]
pub struct HydroDerivatives {
    pub x_udot: f64,
    pub x_vdot: f64,
    pub x_rdot: f64,
    pub y_udot: f64,
    pub y_vdot: f64,
    pub y_rdot: f64,
    pub n_udot: f64,
    pub n_vdot: f64,
    pub n_rdot: f64,
}

impl HydroDerivatives {
    /// The derivatives of the added-mass matrix `m`: `-m`, entry by entry
    /// (`X_udot = -m11`, `Y_rdot = -m23`, `N_vdot = -m32`, ...).
    #[must_use]
    pub fn of_matrix(m: &Matrix3<f64>) -> Self {
        let d = |i: usize, j: usize| 0.0 - m[(i, j)];
        Self {
            x_udot: d(0, 0),
            x_vdot: d(0, 1),
            x_rdot: d(0, 2),
            y_udot: d(1, 0),
            y_vdot: d(1, 1),
            y_rdot: d(1, 2),
            n_udot: d(2, 0),
            n_vdot: d(2, 1),
            n_rdot: d(2, 2),
        }
    }
}

/// The accessors of `M_A`'s upper triangle, one `name (row, column): doc`
/// each.
macro_rules! entries {
    ($($name:ident ($i:literal, $j:literal): $doc:literal),* $(,)?) => {$(
        #[doc = $doc]
        #[must_use]
        pub fn $name(&self) -> f64 {
            self.m[($i, $j)]
        }
    )*};
}

impl AddedMass {
    /// No added mass (a body in a fluid of negligible density).
    #[must_use]
    pub fn zero() -> Self {
        Self {
            m: Matrix3::zeros(),
        }
    }

    /// From the six independent entries of the symmetric matrix (kg, kg m, kg m^2).
    ///
    /// # Errors
    /// An entry is not finite ([`Error::InvalidParameter`]), or the matrix is not
    /// positive semi-definite ([`Error::NotPositiveDefinite`]), with a tolerance
    /// of a few roundings relative to its largest entry.
    pub fn new(m11: f64, m12: f64, m13: f64, m22: f64, m23: f64, m33: f64) -> Result<Self> {
        for (name, v) in [
            ("m11", m11),
            ("m12", m12),
            ("m13", m13),
            ("m22", m22),
            ("m23", m23),
            ("m33", m33),
        ] {
            finite(name, v)?;
        }
        Self::checked(Matrix3::new(m11, m12, m13, m12, m22, m23, m13, m23, m33))
    }

    /// A body symmetric about its x axis (port-starboard symmetry;
    /// docs/src/physics.md, "Parameters"): `m12 = m13 = 0`.
    ///
    /// # Errors
    /// As [`AddedMass::new`].
    pub fn symmetric_body(m11: f64, m22: f64, m23: f64, m33: f64) -> Result<Self> {
        Self::new(m11, 0.0, 0.0, m22, m23, m33)
    }

    /// From a full 3x3 matrix, which must be symmetric: entries `(i, j)` and
    /// `(j, i)` may differ by rounding only (a few ulp of the largest entry),
    /// in which case their mean is kept.
    ///
    /// # Errors
    /// [`Error::NotSymmetric`] naming both entries, plus the errors of [`AddedMass::new`].
    pub fn from_matrix(m: &Matrix3<f64>) -> Result<Self> {
        let names = |i: usize, j: usize| format!("m[{i}][{j}]");
        Self::symmetrised(m, 1.0, "added mass", names)
    }

    /// From hydrodynamic derivatives: `M_A = -[derivatives]` (see
    /// [`HydroDerivatives`] for the sign convention). The set must be
    /// symmetric (`X_vdot = Y_udot`, `X_rdot = N_udot`, `Y_rdot = N_vdot`) up to
    /// rounding; a set that is not is rejected naming the two values, never
    /// silently symmetrised.
    ///
    /// # Errors
    /// [`Error::NotSymmetric`] naming the two derivatives, plus the errors of [`AddedMass::new`].
    pub fn from_derivatives(d: &HydroDerivatives) -> Result<Self> {
        const NAMES: [[&str; 3]; 3] = [
            ["X_udot", "X_vdot", "X_rdot"],
            ["Y_udot", "Y_vdot", "Y_rdot"],
            ["N_udot", "N_vdot", "N_rdot"],
        ];
        let m = -Matrix3::new(
            d.x_udot, d.x_vdot, d.x_rdot, d.y_udot, d.y_vdot, d.y_rdot, d.n_udot, d.n_vdot,
            d.n_rdot,
        );
        Self::symmetrised(&m, -1.0, "added mass from derivatives", |i, j| {
            NAMES[i][j].to_string()
        })
    }

    /// From the acceleration derivatives of a *fitted* model (Abkowitz /
    /// Taylor-series models, system identification), kept exactly as they
    /// were fitted: `M_A = -[derivatives]`, symmetric or not (the Mariner's
    /// `Y_rdot != N_vdot`). Only finiteness is checked: such a matrix need
    /// not be the inertia of any fluid, has no kinetic energy, and is never
    /// symmetrised. A [`Vessel`](crate::Vessel) takes a non-symmetric one
    /// only with added-mass terms that have no `C_A`
    /// ([`AddedMassTerms::Taylor`](crate::vessel::AddedMassTerms::Taylor)
    /// or [`None`](crate::vessel::AddedMassTerms::None)), through
    /// [`Vessel::with_terms`](crate::Vessel::with_terms).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first derivative that is not finite.
    pub fn fitted(d: &HydroDerivatives) -> Result<Self> {
        let named = [
            ("X_udot", d.x_udot),
            ("X_vdot", d.x_vdot),
            ("X_rdot", d.x_rdot),
            ("Y_udot", d.y_udot),
            ("Y_vdot", d.y_vdot),
            ("Y_rdot", d.y_rdot),
            ("N_udot", d.n_udot),
            ("N_vdot", d.n_vdot),
            ("N_rdot", d.n_rdot),
        ];
        for (name, v) in named {
            finite(name, v)?;
        }
        Ok(Self {
            // `0 - v`, not `-v`: a zero derivative is a zero entry, not -0.
            m: Matrix3::from_row_slice(&named.map(|(_, v)| 0.0 - v)),
        })
    }

    /// An added mass computed by a potential-flow (BEM) code such as
    /// Capytaine: its surge, sway and yaw block `m` (kg, kg m, kg m^2;
    /// entry `(i, j)` the force on `i` of an acceleration of `j`) about the
    /// code's rotation centre C, in its axes: x forward, y to port, z up.
    /// Converted to `axes` ([`BemAxes::ZDown`], the marine layer's x
    /// forward, y to starboard, z down: `M' = T M T`, `T = diag(1, -1, -1)`,
    /// which flips the sign of the sway-surge and yaw-surge couplings; or
    /// kept, [`BemAxes::ZUp`]) and moved from C to the reference point A
    /// (`H^T M H`, see [`shifted`](Self::shifted)), both points given in
    /// the code's axes (m). A BEM matrix is symmetric only to its
    /// discretisation: an asymmetry up to `rtol` times its largest entry is
    /// averaged out; beyond it the matrix is kept as computed, non-symmetric
    /// ([`fitted`](Self::fitted)), and [`BemAddedMass::asymmetry`] says how
    /// far off it is, for the caller to warn (never silently fixed).
    ///
    /// # Errors
    /// An entry or a point not finite; `rtol` not finite and >= 0; a
    /// symmetric result that is not positive semi-definite.
    pub fn from_bem(
        m: &Matrix3<f64>,
        rotation_centre: (f64, f64),
        reference_point: (f64, f64),
        axes: BemAxes,
        rtol: f64,
    ) -> Result<BemAddedMass> {
        for i in 0..3 {
            for j in 0..3 {
                finite(&format!("added_mass[{i}][{j}]"), m[(i, j)])?;
            }
        }
        for (name, v) in [
            ("rotation_centre.x", rotation_centre.0),
            ("rotation_centre.y", rotation_centre.1),
            ("reference_point.x", reference_point.0),
            ("reference_point.y", reference_point.1),
        ] {
            finite(name, v)?;
        }
        let rtol = non_negative("rtol", rtol)?;
        let scale = m.amax();
        let asymmetry = if scale > 0.0 {
            (m - m.transpose()).amax() / scale
        } else {
            0.0
        };
        // C relative to A, in the code's axes.
        let (x_c, mut y_c) = (
            rotation_centre.0 - reference_point.0,
            rotation_centre.1 - reference_point.1,
        );
        let mut m = *m;
        if axes == BemAxes::ZDown {
            let t = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, -1.0, -1.0));
            m = t * m * t;
            y_c = -y_c;
        }
        let moved = shift_mass_matrix(&m, x_c, y_c);
        let added_mass = if asymmetry <= rtol {
            Self::checked((moved + moved.transpose()) * 0.5)?
        } else {
            Self { m: moved }
        };
        Ok(BemAddedMass {
            added_mass,
            asymmetry,
        })
    }

    /// Whether `M_A` is exactly symmetric (always, but for a
    /// [`fitted`](Self::fitted) one).
    #[must_use]
    pub fn is_symmetric(&self) -> bool {
        self.m == self.m.transpose()
    }

    /// The hydrodynamic derivatives of this matrix: the inverse of
    /// [`AddedMass::from_derivatives`] and of [`AddedMass::fitted`].
    #[must_use]
    pub fn derivatives(&self) -> HydroDerivatives {
        HydroDerivatives::of_matrix(&self.m)
    }

    /// 2D potential flow about an ellipse with semi-axes `a` along x and `b`
    /// along y (m), about its centre, in fluid of density `rho` (kg/m^3), times
    /// a `span` (m) (docs/src/physics.md, "Reference results"):
    /// `m11 = rho pi b^2`, `m22 = rho pi a^2`, `m33 = rho pi (a^2 - b^2)^2 / 8`,
    /// each per unit length, times `span`.
    ///
    /// # Errors
    /// `a`, `rho`, `span` not finite and > 0, or `b` not finite and >= 0.
    pub fn ellipse(a: f64, b: f64, rho: f64, span: f64) -> Result<Self> {
        positive("a", a)?;
        non_negative("b", b)?;
        positive("rho", rho)?;
        positive("span", span)?;
        let k = rho * PI * span;
        let d = a * a - b * b;
        Self::symmetric_body(k * b * b, k * a * a, 0.0, k * d * d / 8.0)
    }

    /// 2D potential flow about a circle of `radius` (m): `m11 = m22 = rho pi R^2`,
    /// `m33 = 0`, per unit length, times `span` (m).
    ///
    /// # Errors
    /// `radius`, `rho`, `span` not finite and > 0.
    pub fn circle(radius: f64, rho: f64, span: f64) -> Result<Self> {
        positive("radius", radius)?;
        Self::ellipse(radius, radius, rho, span)
    }

    /// 2D potential flow about a flat plate of chord `2 half_chord` (m) along x:
    /// `m11 = 0`, `m22 = rho pi a^2`, `m33 = rho pi a^4 / 8`, per unit length,
    /// times `span` (m).
    ///
    /// # Errors
    /// `half_chord`, `rho`, `span` not finite and > 0.
    pub fn flat_plate(half_chord: f64, rho: f64, span: f64) -> Result<Self> {
        positive("half_chord", half_chord)?;
        Self::ellipse(half_chord, 0.0, rho, span)
    }

    /// A prolate spheroid with semi-axes `a` (along x) > `b` (m), moving in its
    /// horizontal plane, in fluid of density `rho` (kg/m^3), from Lamb's
    /// k-factors (Lamb, *Hydrodynamics*, 6th ed., art. 373):
    ///
    /// ```text
    /// e = sqrt(1 - b^2/a^2),  L = ln((1+e)/(1-e))
    /// alpha0 = 2 (1-e^2)/e^3 (L/2 - e),   beta0 = 1/e^2 - (1-e^2)/(2 e^3) L
    /// k1 = alpha0/(2-alpha0),  k2 = beta0/(2-beta0)
    /// k' = e^4 (beta0-alpha0) / ((2-e^2) (2 e^2 - (2-e^2)(beta0-alpha0)))
    /// m11 = k1 m_f,  m22 = k2 m_f,  m33 = k' I_f
    /// m_f = rho 4/3 pi a b^2,  I_f = m_f (a^2 + b^2)/5
    /// ```
    ///
    /// # Errors
    /// `a`, `b`, `rho` not finite and > 0, or `a <= b`.
    pub fn prolate_spheroid(a: f64, b: f64, rho: f64) -> Result<Self> {
        let k = SpheroidFactors::new(a, b)?;
        positive("rho", rho)?;
        let m_f = rho * 4.0 / 3.0 * PI * a * b * b;
        let i_f = m_f * (a * a + b * b) / 5.0;
        Self::symmetric_body(k.k1 * m_f, k.k2 * m_f, 0.0, k.k_prime * i_f)
    }

    /// This matrix, known about a point C at body coordinates `(x_c, y_c)` (m),
    /// moved to the reference point A: `H^T M_A H` (docs/src/physics.md, "Moving the
    /// reference point").
    ///
    /// # Errors
    /// `x_c` or `y_c` not finite.
    pub fn shifted(&self, x_c: f64, y_c: f64) -> Result<Self> {
        finite("x_c", x_c)?;
        finite("y_c", y_c)?;
        let m = shift_mass_matrix(&self.m, x_c, y_c);
        if self.is_symmetric() {
            Self::checked(m)
        } else {
            Ok(Self { m })
        }
    }

    /// The matrix `M_A`.
    #[must_use]
    pub fn matrix(&self) -> Matrix3<f64> {
        self.m
    }

    entries! {
        m11 (0, 0): "`m11` (kg): surge.",
        m12 (0, 1): "`m12` (kg): surge-sway coupling.",
        m13 (0, 2): "`m13` (kg m): surge-yaw coupling.",
        m22 (1, 1): "`m22` (kg): sway.",
        m23 (1, 2): "`m23` (kg m): sway-yaw coupling.",
        m33 (2, 2): "`m33` (kg m^2): yaw.",
    }

    /// `m` made symmetric; errors name the entries as `names` gives them,
    /// with their values as the user wrote them (`shown` times `m`'s: the
    /// derivatives are `-M_A`).
    fn symmetrised(
        m: &Matrix3<f64>,
        shown: f64,
        matrix: &'static str,
        names: impl Fn(usize, usize) -> String,
    ) -> Result<Self> {
        for i in 0..3 {
            for j in 0..3 {
                finite(&names(i, j), shown * m[(i, j)])?;
            }
        }
        let tol = ROUNDING * m.amax();
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            // `!(.. <= ..)` so that a NaN difference fails too.
            if !((m[(i, j)] - m[(j, i)]).abs() <= tol) {
                return Err(Error::NotSymmetric {
                    matrix,
                    upper: names(i, j),
                    upper_value: shown * m[(i, j)],
                    lower: names(j, i),
                    lower_value: shown * m[(j, i)],
                });
            }
        }
        Self::checked((m + m.transpose()) * 0.5)
    }

    /// Checks positive semi-definiteness of a finite symmetric matrix.
    fn checked(m: Matrix3<f64>) -> Result<Self> {
        let min = min_eigenvalue(&m);
        if !(min >= -ROUNDING * m.amax()) {
            return Err(Error::NotPositiveDefinite {
                matrix: "added mass M_A",
                rule: "positive semi-definite",
                min_eigenvalue: min,
            });
        }
        Ok(Self { m })
    }
}

/// The axes a BEM added mass is converted to by [`AddedMass::from_bem`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BemAxes {
    /// x forward, y to starboard, z down: the marine layer's (MMG,
    /// Abkowitz, Fossen's models).
    ZDown,
    /// x forward, y to port, z up: the BEM code's own, kept.
    ZUp,
}

/// An imported BEM added mass and how far from symmetric it was.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BemAddedMass {
    /// The added mass about the reference point, in the axes asked for:
    /// symmetric (averaged) if the asymmetry was within tolerance, as
    /// computed otherwise.
    pub added_mass: AddedMass,
    /// `max |m_ij - m_ji| / max |m_ij|` of the matrix as computed.
    pub asymmetry: f64,
}

/// The smallest eigenvalue of a symmetric 3x3 matrix (NaN if any entry is NaN).
pub(crate) fn min_eigenvalue(m: &Matrix3<f64>) -> f64 {
    if m.iter().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    m.symmetric_eigenvalues().min()
}

impl TryFrom<[[f64; 3]; 3]> for AddedMass {
    type Error = Error;
    /// Rows of the matrix.
    fn try_from(rows: [[f64; 3]; 3]) -> Result<Self> {
        Self::from_matrix(&Matrix3::from_fn(|i, j| rows[i][j]))
    }
}

impl From<AddedMass> for [[f64; 3]; 3] {
    fn from(a: AddedMass) -> Self {
        std::array::from_fn(|i| std::array::from_fn(|j| a.m[(i, j)]))
    }
}

/// Lamb's k-factors of a prolate spheroid (dimensionless): the added mass in
/// surge `k1`, in sway `k2`, and in yaw `k_prime`, as fractions of the
/// displaced fluid's mass and of its moment of inertia. See
/// [`AddedMass::prolate_spheroid`] for the formulas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpheroidFactors {
    /// Surge factor `k1 = alpha0 / (2 - alpha0)`.
    pub k1: f64,
    /// Sway factor `k2 = beta0 / (2 - beta0)`.
    pub k2: f64,
    /// Yaw factor `k'`.
    pub k_prime: f64,
}

impl SpheroidFactors {
    /// The factors for semi-axes `a > b > 0` (m).
    ///
    /// # Errors
    /// `a` or `b` not finite and > 0, or `a <= b` (the body must be prolate).
    pub fn new(a: f64, b: f64) -> Result<Self> {
        positive("a", a)?;
        positive("b", b)?;
        if !(a > b) {
            return Err(Error::InvalidParameter {
                field: "b".into(),
                value: b,
                rule: "must be < a (a prolate spheroid has its long semi-axis a along x)",
            });
        }
        let e2 = 1.0 - (b / a).powi(2);
        let e = e2.sqrt();
        let l = ((1.0 + e) / (1.0 - e)).ln();
        let e3 = e2 * e;
        let alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * l - e);
        let beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * l;
        let d = beta0 - alpha0;
        Ok(Self {
            k1: alpha0 / (2.0 - alpha0),
            k2: beta0 / (2.0 - beta0),
            k_prime: e2 * e2 * d / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * d)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_prolate_spheroids_added_mass_is_its_k_factors_times_the_displaced_fluid() {
        // a/b = 2 with b != 1, so that every factor of m_f = rho 4/3 pi a b^2
        // and I_f = m_f (a^2 + b^2) / 5 shows.
        let (a, b, rho) = (3.0, 1.5, 1025.0);
        let k = SpheroidFactors::new(a, b).unwrap();
        let m_f = rho * 4.0 / 3.0 * PI * a * b * b;
        let s = AddedMass::prolate_spheroid(a, b, rho).unwrap();
        assert!((s.m11() - k.k1 * m_f).abs() < 1e-12 * m_f);
        assert!((s.m22() - k.k2 * m_f).abs() < 1e-12 * m_f);
        let i_f = m_f * (a * a + b * b) / 5.0;
        assert!((s.m33() - k.k_prime * i_f).abs() < 1e-12 * i_f);
    }

    #[test]
    fn a_derivative_is_reported_as_the_user_wrote_it() {
        // M_A = -derivatives: an X_udot of +inf is named with +inf, not -inf.
        let d = HydroDerivatives {
            x_udot: f64::INFINITY,
            ..HydroDerivatives::default()
        };
        match AddedMass::from_derivatives(&d).unwrap_err() {
            Error::InvalidParameter { field, value, .. } => {
                assert_eq!((field.as_str(), value), ("X_udot", f64::INFINITY));
            }
            other => panic!("{other}"),
        }
    }

    #[test]
    fn a_bem_matrix_is_moved_to_the_reference_point_and_turned_to_z_down() {
        // Known about A: diagonal with a sway-yaw coupling. Computed by a BEM
        // code about C = A + (0.5, 0.2): H(-c)^T M_A H(-c).
        let m_a = Matrix3::new(180.0, 0.0, 0.0, 0.0, 1900.0, 40.0, 0.0, 40.0, 1100.0);
        let (a, c) = ((1.0, -2.0), (1.5, -1.8));
        let m_c = shift_mass_matrix(&m_a, -(c.0 - a.0), -(c.1 - a.1));
        let back = AddedMass::from_bem(&m_c, c, a, BemAxes::ZUp, 1e-9).unwrap();
        assert!(
            (back.added_mass.matrix() - m_a).amax() < 1e-9,
            "{:?}",
            back.added_mass
        );
        assert!(back.asymmetry < 1e-15 && back.added_mass.is_symmetric());
        // z down: y and z reversed, the sway-yaw coupling kept, the surge
        // couplings' signs changed.
        let m = Matrix3::new(10.0, 1.0, 2.0, 1.0, 20.0, 3.0, 2.0, 3.0, 30.0);
        let down = AddedMass::from_bem(&m, (0.0, 0.0), (0.0, 0.0), BemAxes::ZDown, 0.0)
            .unwrap()
            .added_mass;
        assert_eq!(
            down.matrix(),
            Matrix3::new(10.0, -1.0, -2.0, -1.0, 20.0, 3.0, -2.0, 3.0, 30.0)
        );
        // And an offset across the centre line changes side with it: the
        // yaw-surge coupling about A of a matrix about C = A + (0, y) is
        // -y m11 in z-up axes, +y m11 read in z-down axes.
        let lateral = AddedMass::from_bem(
            &Matrix3::from_diagonal(&nalgebra::Vector3::new(100.0, 200.0, 300.0)),
            (0.0, 0.5),
            (0.0, 0.0),
            BemAxes::ZUp,
            0.0,
        )
        .unwrap()
        .added_mass;
        let lateral_down = AddedMass::from_bem(
            &Matrix3::from_diagonal(&nalgebra::Vector3::new(100.0, 200.0, 300.0)),
            (0.0, 0.5),
            (0.0, 0.0),
            BemAxes::ZDown,
            0.0,
        )
        .unwrap()
        .added_mass;
        assert_eq!(lateral.m13(), -0.5 * 100.0);
        assert_eq!(lateral_down.m13(), 0.5 * 100.0);
    }

    #[test]
    fn a_bem_asymmetry_is_averaged_within_tolerance_and_kept_beyond() {
        let m = Matrix3::new(100.0, 0.0, 0.0, 0.0, 200.0, 5.0, 0.0, 5.01, 300.0);
        let within = AddedMass::from_bem(&m, (0.0, 0.0), (0.0, 0.0), BemAxes::ZUp, 1e-3).unwrap();
        assert!((within.asymmetry - 0.01 / 300.0).abs() < 1e-12);
        assert!(within.added_mass.is_symmetric());
        assert!((within.added_mass.m23() - 5.005).abs() < 1e-12);
        let beyond = AddedMass::from_bem(&m, (0.0, 0.0), (0.0, 0.0), BemAxes::ZUp, 1e-6).unwrap();
        assert!(!beyond.added_mass.is_symmetric());
        assert_eq!(beyond.added_mass.matrix(), m);
        // No added mass at all: symmetric, asymmetry 0 (not 0/0).
        let zero = AddedMass::from_bem(
            &Matrix3::zeros(),
            (1.0, 2.0),
            (0.0, 0.0),
            BemAxes::ZDown,
            0.0,
        )
        .unwrap();
        assert_eq!(zero.asymmetry, 0.0);
        assert_eq!(zero.added_mass, AddedMass::zero());
        let e =
            AddedMass::from_bem(&m, (f64::NAN, 0.0), (0.0, 0.0), BemAxes::ZUp, 1e-3).unwrap_err();
        assert!(e.to_string().starts_with("rotation_centre.x = NaN"), "{e}");
    }

    #[test]
    fn asymmetry_at_rounding_level_is_accepted_relative_to_the_entries() {
        // Entries of 1e6 kg: an asymmetry of 1e-9 kg is rounding, 1 kg is not.
        let m = |e: f64| {
            [
                [1.0e6, 2.0e5 + e, 0.0],
                [2.0e5, 3.0e6, 0.0],
                [0.0, 0.0, 4.0e6],
            ]
        };
        assert!(AddedMass::try_from(m(1.0e-9)).is_ok());
        assert!(matches!(
            AddedMass::try_from(m(1.0)),
            Err(Error::NotSymmetric { .. })
        ));
    }

    #[test]
    fn an_added_mass_converts_to_rows_and_back() {
        let a = AddedMass::symmetric_body(1.0, 2.0, 0.5, 3.0).unwrap();
        let rows: [[f64; 3]; 3] = a.into();
        assert_eq!(rows[1][2], a.m23());
        assert_eq!(rows[2][1], a.m23());
        assert_eq!(rows[0][0], 1.0);
        assert_eq!(AddedMass::try_from(rows).unwrap(), a);
    }
    use approx::assert_relative_eq;

    #[test]
    fn ellipse_matches_published_values() {
        // rho = 1000, a = 1, b = 0.5, per metre (issue: 785.398, 3141.593, 220.893).
        let ma = AddedMass::ellipse(1.0, 0.5, 1000.0, 1.0).unwrap();
        assert!((ma.m11() - 785.398).abs() < 5e-4);
        assert!((ma.m22() - 3141.593).abs() < 5e-4);
        assert!((ma.m33() - 220.893).abs() < 5e-4);
        assert_eq!((ma.m12(), ma.m13(), ma.m23()), (0.0, 0.0, 0.0));
    }

    #[test]
    fn circle_and_plate_are_the_limits_of_the_ellipse() {
        let c = AddedMass::circle(2.0, 1025.0, 3.0).unwrap();
        assert_relative_eq!(c.m11(), 1025.0 * PI * 4.0 * 3.0);
        assert_relative_eq!(c.m22(), c.m11());
        assert_eq!(c.m33(), 0.0);
        let p = AddedMass::flat_plate(2.0, 1000.0, 1.0).unwrap();
        assert_eq!(p.m11(), 0.0);
        assert_relative_eq!(p.m22(), 1000.0 * PI * 4.0);
        assert_relative_eq!(p.m33(), 1000.0 * PI * 16.0 / 8.0);
    }

    #[test]
    fn spheroid_factors_match_lamb() {
        // Published k-factors (issue 2, test 3; Lamb's table) at a/b = 2, 5, 10.
        let table = [
            (2.0, 0.21002, 0.70421, 0.23942),
            (5.0, 0.05912, 0.89426, 0.69985),
            (10.0, 0.02071, 0.96023, 0.88354),
        ];
        for (ratio, k1, k2, kp) in table {
            let k = SpheroidFactors::new(ratio, 1.0).unwrap();
            assert!((k.k1 - k1).abs() < 5e-6, "a/b={ratio} k1={}", k.k1);
            assert!((k.k2 - k2).abs() < 5e-6, "a/b={ratio} k2={}", k.k2);
            assert!(
                (k.k_prime - kp).abs() < 5e-6,
                "a/b={ratio} k'={}",
                k.k_prime
            );
        }
    }

    #[test]
    fn spheroid_added_mass_scales_displaced_fluid() {
        let (a, b, rho) = (5.0, 1.0, 1025.0);
        let ma = AddedMass::prolate_spheroid(a, b, rho).unwrap();
        let k = SpheroidFactors::new(a, b).unwrap();
        let m_f = rho * 4.0 / 3.0 * PI * a * b * b;
        assert_relative_eq!(ma.m11(), k.k1 * m_f);
        assert_relative_eq!(ma.m22(), k.k2 * m_f);
        assert_relative_eq!(ma.m33(), k.k_prime * m_f * (a * a + b * b) / 5.0);
        let e = AddedMass::prolate_spheroid(1.0, 1.0, rho).unwrap_err();
        assert!(e.to_string().starts_with("b = 1"), "{e}");
    }

    #[test]
    fn shifting_an_ellipse_off_its_centre_matches_hand_calculation() {
        // Ellipse about its centre C, with A at C - (2, 0): C is at x_c = 2, y_c = 0.
        // By hand: H^T diag(m11, m22, m33) H with H = [[1,0,0],[0,1,2],[0,0,1]]
        // = [[m11, 0, 0], [0, m22, 2 m22], [0, 2 m22, m33 + 4 m22]].
        let c = AddedMass::ellipse(1.0, 0.5, 1000.0, 1.0).unwrap();
        let s = c.shifted(2.0, 0.0).unwrap();
        assert_relative_eq!(s.m11(), c.m11());
        assert_relative_eq!(s.m22(), c.m22());
        assert_relative_eq!(s.m23(), 2.0 * c.m22());
        assert_relative_eq!(s.m33(), c.m33() + 4.0 * c.m22());
        assert_eq!(s.m12(), 0.0);
        assert_eq!(s.m13(), 0.0);
        // And off-centre in y as well: y_c = 0.5 gives m13 = -0.5 m11, m33 += 0.25 m11.
        let t = c.shifted(0.0, 0.5).unwrap();
        assert_relative_eq!(t.m13(), -0.5 * c.m11());
        assert_relative_eq!(t.m33(), c.m33() + 0.25 * c.m11());
    }

    #[test]
    fn derivatives_round_trip_and_sign_convention() {
        let d = HydroDerivatives {
            x_udot: -3.0e5,
            y_vdot: -4.8e6,
            y_rdot: -9.12e6,
            n_vdot: -9.12e6,
            n_rdot: -1.386e9,
            ..Default::default()
        };
        let ma = AddedMass::from_derivatives(&d).unwrap();
        assert_eq!(ma.m11(), 3.0e5);
        assert_eq!(ma.m23(), 9.12e6);
        assert_eq!(ma.derivatives(), d);
    }

    #[test]
    fn non_symmetric_derivatives_are_rejected_naming_both() {
        let d = HydroDerivatives {
            x_udot: -1.0,
            y_vdot: -2.0,
            y_rdot: -0.5,
            n_vdot: -0.4,
            n_rdot: -3.0,
            ..Default::default()
        };
        let e = AddedMass::from_derivatives(&d).unwrap_err();
        let msg = e.to_string();
        assert!(
            // The values as the user wrote them, signs included.
            msg.contains("Y_rdot = -0.5") && msg.contains("N_vdot = -0.4"),
            "{msg}"
        );
        let m = Matrix3::new(1.0, 0.2, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 1.0);
        let e = AddedMass::from_matrix(&m).unwrap_err();
        assert!(e.to_string().contains("m[0][1] = 0.2"), "{e}");
    }

    #[test]
    fn indefinite_and_non_finite_are_rejected() {
        let e = AddedMass::new(1.0, 0.0, 0.0, -1.0, 0.0, 1.0).unwrap_err();
        assert!(matches!(e, Error::NotPositiveDefinite { .. }), "{e}");
        assert!(e.to_string().contains("positive semi-definite"));
        // Positive diagonal but indefinite through coupling.
        assert!(AddedMass::symmetric_body(1.0, 1.0, 2.0, 1.0).is_err());
        let e = AddedMass::new(1.0, 0.0, f64::NAN, 1.0, 0.0, 1.0).unwrap_err();
        assert!(e.to_string().starts_with("m13 = NaN"), "{e}");
        assert!(AddedMass::ellipse(-1.0, 0.5, 1000.0, 1.0).is_err());
        assert!(AddedMass::ellipse(1.0, 0.5, 0.0, 1.0)
            .unwrap_err()
            .to_string()
            .starts_with("rho"));
        assert!(AddedMass::ellipse(1.0, 0.5, 1000.0, f64::NAN)
            .unwrap_err()
            .to_string()
            .starts_with("span"));
        assert!(AddedMass::circle(0.0, 1000.0, 1.0)
            .unwrap_err()
            .to_string()
            .starts_with("radius"));
        assert!(AddedMass::flat_plate(-1.0, 1000.0, 1.0)
            .unwrap_err()
            .to_string()
            .starts_with("half_chord"));
        assert!(c_shift_rejects_nan());
    }

    fn c_shift_rejects_nan() -> bool {
        let c = AddedMass::circle(1.0, 1000.0, 1.0).unwrap();
        c.shifted(f64::NAN, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("x_c")
            && c.shifted(0.0, f64::INFINITY)
                .unwrap_err()
                .to_string()
                .starts_with("y_c")
    }
}
