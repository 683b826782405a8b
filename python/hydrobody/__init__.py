"""hydrobody: planar motion of a rigid body in a fluid whose inertia matters.

Surge, sway and yaw of ships, boats and underwater vehicles, with added mass,
the Munk moment, force models and fast validated integrators, computed by a
compiled Rust kernel.

Conventions: the state is ``(x, y, phi, u, v, r)``: position of the
reference point A in the inertial frame (m), heading (rad, counter-clockwise,
not wrapped), surge and sway (m/s, body axes) and yaw rate (rad/s). Forces
``(X, Y, N)`` are in body axes, ``N`` about A. SI units throughout.

Example::

    import hydrobody as hb
    vessel = hb.reference_v1()
    run = hb.simulate(vessel, [0, 0, 0, 2.0, 0, 0], (0.0, 600.0), rtol=1e-8, atol=1e-8)
    run.x[-1], run.y[-1]
"""

from hydrobody import _hydrobody, results
from hydrobody._hydrobody import *  # noqa: F403 (the compiled core's __all__)
from hydrobody._hydrobody import __version__
from hydrobody.bem import AsymmetricAddedMassWarning, added_mass_from_capytaine
from hydrobody.errors import HydrobodyError, InvalidInputError, ScenarioError
from hydrobody.results import *  # noqa: F403 (the trials' records, results.__all__)

# The curated API: the compiled core's public names (its stub lists them),
# the trials' records, the errors and the version.
__all__ = [
    *(name for name in _hydrobody.__all__ if not name.startswith("_")),
    "AsymmetricAddedMassWarning",
    "added_mass_from_capytaine",
    "HydrobodyError",
    "InvalidInputError",
    "ScenarioError",
    *results.__all__,
    "__version__",
]
