"""The noise-source database of changed aircraft parameters, interpolated between node databases
(simulators/rotorcraft/noise/parameter_source.py): the nodes are p0 (1 + k s); a database linear in the
parameter is reproduced exactly; a parameter the database does not depend on is not interpolated."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from simulators.rotorcraft.noise.hemisphere import HemisphereDatabase
from simulators.rotorcraft.noise.parameter_source import interpolated_database, nodes

AREA, ETA = "fuselage.flat_plate_area_m2", "powerplant.transmission_efficiency"


def test_nodes_bracket_the_value_on_the_relative_grid():
    assert nodes(1.2, 1.2, 0.1) == ((1.2, 1.0),)
    (a, wa), (b, wb) = nodes(1.2, 1.26, 0.1)
    assert (a, b) == pytest.approx((1.2, 1.32)) and (wa, wb) == pytest.approx((0.5, 0.5))
    (a, wa), (b, wb) = nodes(1.2, 1.0, 0.1)          # below the file value: 0.96 and 1.08
    assert (a, b) == pytest.approx((0.96, 1.08)) and wb == pytest.approx(0.04 / 0.12)
    assert nodes(1.2, 1.3, 0.0) == ((1.3, 1.0),)     # step 0: the value itself
    assert nodes(0.0, 0.3, 0.1) == ((0.3, 1.0),)     # file value 0: no relative grid


def _database(area: float) -> HemisphereDatabase:
    spl = np.full((2, 2, 3, 4, 24), 60.0 + 10.0 * area)
    return HemisphereDatabase(np.array([0.0, 40.0]), np.array([-0.1, 0.0]), np.radians([0.0, 30.0, 60.0]),
                              np.radians([0.0, 90.0, 180.0, 270.0]), spl, np.full((2, 2), 2e4 * area),
                              np.full((2, 2, 24), 5.0), 60.0, "test")


def test_linear_database_is_reproduced_and_only_relevant_parameters_interpolate(bo105):
    built = []

    def aircraft_at(values):
        fus = dataclasses.replace(bo105.fuselage, flat_plate_area_m2=values.get(AREA, 1.2))
        return dataclasses.replace(bo105, fuselage=fus,
                                   transmission_efficiency=values.get(ETA, bo105.transmission_efficiency))

    def database(aircraft):
        built.append(round(aircraft.fuselage.flat_plate_area_m2, 12))
        return _database(aircraft.fuselage.flat_plate_area_m2)

    file_values = {AREA: 1.2, ETA: 0.97}
    db = interpolated_database(aircraft_at, file_values, {AREA: 1.1, ETA: 0.95}, database, 0.1)
    assert sorted(built) == pytest.approx([1.08, 1.2])                  # the nodes, not 1.1
    np.testing.assert_allclose(db.spl_db, 60.0 + 11.0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(db.thrust_N, 2e4 * 1.1, rtol=1e-12)
    assert "interpolated in fuselage.flat_plate_area_m2" in db.source
    built.clear()
    db = interpolated_database(aircraft_at, file_values, {ETA: 0.95}, database, 0.1)
    assert built == [1.2] and db.source == "test"                      # no interpolation: no effect


def test_a_node_outside_the_loaders_range_is_not_used(bo105):
    """tip-loss factor 0.97 in the file, loader range [0.85, 1]: at 0.99 with s = 0.2 the upper node
    0.97 x 1.2 = 1.164 is no aircraft the loader accepts, so the database is built at 0.99 itself."""
    from simulators.errors import InputError

    tip = "main_rotor.tip_loss_factor"
    built = []

    def aircraft_at(values):
        value = values.get(tip, 0.97)
        if not 0.85 <= value <= 1.0:
            raise InputError("bo105.yaml", tip, "a number in [0.85, 1]", got=value)
        fus = dataclasses.replace(bo105.fuselage, flat_plate_area_m2=value)  # the database reads it
        return dataclasses.replace(bo105, fuselage=fus)

    def database(aircraft):
        built.append(round(aircraft.fuselage.flat_plate_area_m2, 12))
        return _database(aircraft.fuselage.flat_plate_area_m2)

    db = interpolated_database(aircraft_at, {tip: 0.97}, {tip: 0.99}, database, 0.2)
    assert built == [0.99] and db.source == "test"                      # built, not interpolated
    np.testing.assert_allclose(db.spl_db, 60.0 + 9.9, rtol=0, atol=1e-9)
    built.clear()
    interpolated_database(aircraft_at, {tip: 0.97}, {tip: 0.95}, database, 0.2)   # nodes 0.776, 0.97
    assert built == [0.95]
