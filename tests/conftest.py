"""Shared fixtures: vessels used across the Python tests."""

import numpy as np
import pytest

import hydrobody as hb


@pytest.fixture
def coupled_vessel() -> hb.Vessel:
    """A body with everything coupled: CG off A both ways, a full added mass, damping."""
    return hb.Vessel(
        body=hb.RigidBody(mass=5.0e3, j_g=8.0e3, x_g=1.2, y_g=-0.3),
        added_mass=hb.AddedMass(m11=900.0, m12=120.0, m13=-300.0, m22=4.0e3, m23=1.5e3, m33=6.0e3),
        forces=[
            hb.LinearDamping([[50.0, 5.0, 0.0], [5.0, 400.0, 30.0], [0.0, 30.0, 900.0]]),
            hb.QuadraticDamping(d_u=20.0, d_v=80.0),
            hb.BodyForce(x=300.0, y=10.0, n=50.0),
            hb.InertialForce(f_x=40.0, f_y=-25.0, x_p=3.0, y_p=0.5),
            hb.Spring(point=(2.0, 0.0), anchor=(30.0, 5.0), stiffness=40.0, rest_length=10.0),
        ],
    )


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261213)
