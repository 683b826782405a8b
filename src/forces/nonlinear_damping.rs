//! Hydrodynamic forces as dimensional polynomials in `u`, `v`, `r` and their
//! moduli, in SNAME notation: the nonlinear damping `D(nu) nu` of Fossen's
//! and Skjetne's models written term by term.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::polynomial::{Polynomial, Powers};
use super::{described, ForceModel};
use crate::body::state::State;
use crate::error::{Error, Result};

/// The variables' letters.
const LETTERS: [char; 3] = ['u', 'v', 'r'];

macro_rules! doc_nonlinear_damping {
    () => {
        "Hydrodynamic forces written as their derivatives in SNAME notation,
dimensional: each of x, y, n is a table from a monomial in u, v, r (m/s,
m/s, rad/s; a letter alone, or between bars for its modulus, repeated for
its power: \"u\", \"|u|u\", \"uuu\", \"|r|v\"; \"0\" a constant) to its
coefficient, and

```text
X = sum_k X_k m_k(u, v, r)   (N),   Y likewise (N),   N likewise (N m)
```

With X_u < 0, Y_v < 0, ... it damps: it is the nonlinear damping D(nu) nu
of Fossen's models with its sign, `-D(nu) nu = (X_u u + X_|u|u |u| u + ...,
Y_v v + Y_|v|v |v| v + Y_|r|v |r| v + Y_r r + ..., ...)`. It sees the
motion through the water. At most 100 terms per table, each of degree at
most 7; a monomial may not be written twice.

Keys: x, y, n (tables of monomial = coefficient)."
    };
}

/// The parameters of a [`NonlinearDamping`] model.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NonlinearDampingParameters {
    /// `X` (N): monomial (letters `u`, `v`, `r`, `|u|`, ...; `"0"` the
    /// constant) to coefficient (SI units of `X` over the monomial's).
    #[serde(default)]
    pub x: BTreeMap<String, f64>,
    /// `Y` (N), as `x`.
    #[serde(default)]
    pub y: BTreeMap<String, f64>,
    /// `N` (N m), as `x`.
    #[serde(default)]
    pub n: BTreeMap<String, f64>,
}

#[doc = doc_nonlinear_damping!()]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    try_from = "NonlinearDampingParameters",
    into = "NonlinearDampingParameters"
)]
pub struct NonlinearDamping {
    p: NonlinearDampingParameters,
    terms: [Polynomial; 3],
}

impl TryFrom<NonlinearDampingParameters> for NonlinearDamping {
    type Error = Error;
    fn try_from(p: NonlinearDampingParameters) -> Result<Self> {
        let table = |name, t| Polynomial::parse(name, t, &LETTERS);
        let terms = [table("x", &p.x)?, table("y", &p.y)?, table("n", &p.n)?];
        Ok(Self { p, terms })
    }
}

described!(
    NonlinearDamping,
    NonlinearDampingParameters,
    doc_nonlinear_damping!(),
    held in p
);

impl ForceModel for NonlinearDamping {
    fn sees_water(&self) -> bool {
        true
    }
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let p = Powers::new(&[state[3], state[4], state[5]]);
        Vector3::new(
            self.terms[0].eval(&p),
            self.terms[1].eval(&p),
            self.terms[2].eval(&p),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_force_is_the_sum_of_its_derivatives_terms() {
        let t = |e: &[(&str, f64)]| e.iter().map(|(k, v)| ((*k).to_string(), *v)).collect();
        let d = NonlinearDamping::try_from(NonlinearDampingParameters {
            x: t(&[("u", -2.0), ("|u|u", -3.0), ("uuu", -0.5)]),
            y: t(&[("v", -4.0), ("|r|v", -1.5), ("r", 0.25)]),
            n: t(&[("|v|r", -0.75), ("0", 0.1)]),
        })
        .unwrap();
        let (u, v, r) = (-1.2, 0.4, -0.3);
        let f = d.force(0.0, &State::from([0.0, 0.0, 0.0, u, v, r]));
        let x = -2.0 * u - 3.0 * u * u.abs() - 0.5 * u * u * u;
        let y = -4.0 * v - 1.5 * r.abs() * v + 0.25 * r;
        let n = -0.75 * v.abs() * r + 0.1;
        assert!((f - Vector3::new(x, y, n)).amax() < 1e-15, "{f:?}");
        assert!(d.sees_water());
        let bad = NonlinearDamping::try_from(NonlinearDampingParameters {
            y: t(&[("d", 1.0)]),
            ..Default::default()
        })
        .unwrap_err();
        assert!(
            bad.to_string().starts_with("y.d: 'd' is not a variable"),
            "{bad}"
        );
    }
}
