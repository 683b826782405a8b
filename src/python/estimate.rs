//! The estimators from main particulars, from Python: numbers and arrays
//! in, the kernel's estimates out (no formula here).

use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::body::PyAddedMass;
use super::convert::floats;
use super::vessel::PyVessel;
use crate::marine::estimate::{self, Particulars, Station};

/// Söding's (1982) surge added mass ``A_11 = -X_udot = 2.7 rho nabla^(5/3)
/// / L^2`` (kg) of a ship of ``mass`` (kg) and length ``l`` (m), with
/// ``nabla = mass / rho``.
#[pyfunction]
#[pyo3(signature = (mass, l, rho = 1025.0))]
pub fn soding_surge_added_mass(mass: f64, l: f64, rho: f64) -> PyResult<f64> {
    Ok(estimate::soding_surge_added_mass(mass, l, rho)?)
}

/// The linear manoeuvring derivatives of Clarke, Gedling & Hine (1983,
/// Trans. RINA 125) from length ``l``, beam ``b``, draught ``t`` (m) and
/// block coefficient ``c_b``, non-dimensional (prime system: masses over
/// 1/2 rho L^3, damping over 1/2 rho L^2 U, times L for each yaw index):
/// a dict with ``y_vdot``, ``y_rdot``, ``n_vdot``, ``n_rdot``, ``y_v``,
/// ``y_r``, ``n_v``, ``n_r``. A regression on conventional merchant hulls
/// (L/B about 4 to 8, B/T 2 to 4, C_B 0.5 to 0.85): a first estimate.
#[pyfunction]
pub fn clarke_1983<'py>(
    py: Python<'py>,
    l: f64,
    b: f64,
    t: f64,
    c_b: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let c = estimate::clarke_1983(l, b, t, c_b)?;
    super::convert::record_to_dict(py, &c)
}

/// The slender-body (strip) estimate of the sway and yaw added mass from
/// section data: stations ``x`` (m, increasing, from the reference point,
/// forward positive), their draughts ``t`` (m) and optionally the sectional
/// coefficient ``c`` of each shape (default 1: elliptic sections, the
/// circle and the flat plate among them). Each section's sway added mass is
/// ``c rho pi t^2 / 2`` (its double body halved: the free surface a rigid
/// wall, the manoeuvring limit; ``submerged=True``: the whole, ``c rho pi
/// t^2``, t the half height), integrated along the hull with x and x^2 for
/// m23 and m33. Returns an AddedMass (no surge term: see
/// ``soding_surge_added_mass``).
#[pyfunction]
#[pyo3(signature = (x, t, c = None, *, rho = 1025.0, submerged = false))]
pub fn strip_added_mass(
    x: &Bound<'_, PyAny>,
    t: &Bound<'_, PyAny>,
    c: Option<&Bound<'_, PyAny>>,
    rho: f64,
    submerged: bool,
) -> PyResult<PyAddedMass> {
    let (x, t) = (floats(x, "x")?, floats(t, "t")?);
    let c = match c {
        Some(c) => floats(c, "c")?,
        None => vec![1.0; x.len()],
    };
    for (name, n) in [("t", t.len()), ("c", c.len())] {
        if n != x.len() {
            return Err(crate::error::Error::WrongLength {
                field: name.into(),
                expected: format!("{} entries, one per station of x", x.len()),
                got: n,
            }
            .into());
        }
    }
    let stations: Vec<Station> = x
        .iter()
        .zip(&t)
        .zip(&c)
        .map(|((&x, &t), &c)| Station { x, t, c })
        .collect();
    Ok(PyAddedMass(estimate::strip_added_mass(
        &stations, rho, submerged,
    )?))
}

/// A complete vessel from main particulars (about midship): length ``l``,
/// beam ``b``, draught ``t`` (m), block coefficient ``c_b`` and the
/// ``speed`` (m/s) it runs at; optionally ``mass`` (kg, default rho C_B L B
/// T), ``x_g`` (m, default 0), ``r_66`` (the yaw radius of gyration about
/// the CG, default 0.25 L), ``rho`` (default 1025) and the resistance's
/// ``form_factor`` k (default 0.1). Söding's surge added mass, Clarke's
/// (1983) sway-yaw added mass (fitted, non-symmetric) and linear damping at
/// ``speed`` with the ``"none"`` added-mass terms, the ITTC 1957 friction
/// on Mumford's wetted surface as quadratic surge resistance, and a
/// constant thrust that holds ``speed``. No rudder: add one. A first
/// estimate for conventional hulls.
#[pyfunction]
#[pyo3(signature = (*, l, b, t, c_b, speed, mass = None, x_g = None, r_66 = None, rho = None,
                    form_factor = None))]
#[allow(clippy::too_many_arguments)]
pub fn vessel_from_particulars(
    py: Python<'_>,
    l: f64,
    b: f64,
    t: f64,
    c_b: f64,
    speed: f64,
    mass: Option<f64>,
    x_g: Option<f64>,
    r_66: Option<f64>,
    rho: Option<f64>,
    form_factor: Option<f64>,
) -> PyResult<PyVessel> {
    let v = estimate::vessel_from_particulars(&Particulars {
        l,
        b,
        t,
        c_b,
        speed,
        mass,
        x_g,
        r_66,
        rho,
        form_factor,
    })?;
    super::scenario::vessel_to_py(py, &v)
}

/// The kernel's import of a BEM added mass (used by
/// ``hydrobody.added_mass_from_capytaine``, which reads the dataset): the
/// surge-sway-yaw block ``matrix`` (3, 3) about ``rotation_centre`` (x, y),
/// in the code's z-up axes, moved to ``reference_point`` and turned to
/// ``axes`` ("z_down" or "z_up"). Returns the AddedMass and the asymmetry
/// of the matrix as computed (max |m_ij - m_ji| / max |m_ij|).
#[pyfunction]
pub fn _added_mass_from_bem(
    matrix: &Bound<'_, PyAny>,
    rotation_centre: (f64, f64),
    reference_point: (f64, f64),
    axes: &str,
    rtol: f64,
) -> PyResult<(PyAddedMass, f64)> {
    let axes = match axes {
        "z_down" => crate::body::added_mass::BemAxes::ZDown,
        "z_up" => crate::body::added_mass::BemAxes::ZUp,
        other => {
            return Err(crate::error::Error::InvalidArgument {
                field: "axes".into(),
                reason: format!("{other:?}: expected \"z_down\" or \"z_up\""),
            }
            .into())
        }
    };
    let m = super::convert::matrix3(matrix, "added_mass")?;
    let r = crate::body::added_mass::AddedMass::from_bem(
        &m,
        rotation_centre,
        reference_point,
        axes,
        rtol,
    )?;
    Ok((PyAddedMass(r.added_mass), r.asymmetry))
}
