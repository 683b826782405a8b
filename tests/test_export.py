"""Trajectories into pandas and xarray: the same numbers, named columns,
the time as index or dimension, units in the attributes."""

import numpy as np
import pytest

import hydrobody as hb

pd = pytest.importorskip("pandas")
xr = pytest.importorskip("xarray")


def test_a_trajectory_is_the_same_numbers_in_pandas_and_xarray():
    run = hb.Scenario.default().run()
    df = run.to_dataframe()
    assert list(df.columns) == ["x", "y", "heading", "u", "v", "r"]
    assert df.index.name == "time"
    np.testing.assert_array_equal(df.index.to_numpy(), run.t)
    np.testing.assert_array_equal(df.to_numpy(), run.state)
    ds = run.to_xarray()
    assert ds["u"].attrs["units"] == "m/s" and ds["time"].attrs["units"] == "s"
    np.testing.assert_array_equal(ds["heading"].to_numpy(), run.heading)
    assert ds.attrs["status"] == run.status


def test_a_ships_trajectory_carries_its_actuator_columns():
    gear = hb.Actuator.steering_gear(35.0, 2.32)
    ship = hb.Ship(hb.kvlcc2(), gear, hb.Actuator.shaft(40.0, 1.0), rudder=0.3)
    run = hb.simulate_ship(ship, ship.state([0, 0, 0, hb.kvlcc2_service_speed(), 0, 0]), (0, 30))
    df = run.to_dataframe()
    assert list(df.columns)[-3:] == ["delta", "n", "z"]
    np.testing.assert_array_equal(df["delta"].to_numpy(), run.delta)
    assert run.to_xarray()["n"].attrs["units"] == "1/s"
