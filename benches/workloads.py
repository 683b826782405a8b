"""The benchmark workloads' vessels, shared by `compare.py` and `wheels.py`
(the workloads themselves are described in `benches/README.md`)."""

import math

import hydrobody as hb


def kvlcc2_turn() -> tuple[hb.Vessel, float]:
    """KVLCC2's 7 m model with its rudder held at 35 degrees and its
    propeller at its service speed's, as one vessel (no actuator states),
    and that service speed (m/s): the KVLCC2 turn of the benchmarks."""
    ship = hb.kvlcc2(1.0)
    mmg = ship.forces[0]
    turn = hb.Vessel(
        body=ship.body,
        added_mass=ship.added_mass,
        forces=[mmg.with_controls(math.radians(35.0), mmg.n)],
        added_mass_terms="mmg",
    )
    return turn, hb.kvlcc2_service_speed(1.0)
