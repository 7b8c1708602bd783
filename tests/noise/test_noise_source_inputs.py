"""The noise-source database is keyed only by what it depends on: the fields
:func:`source_aircraft` neutralises are not read by the source model (a database built from the
neutralised aircraft equals the one built from the aircraft, and is finite: a NaN field that the model
read would show), and changing one of them keeps the database's key."""

from __future__ import annotations

import dataclasses

import numpy as np

from simulators.rotorcraft.noise.rotor_source import build_database
from simulators.rotorcraft.noise.source_inputs import NOT_READ, source_aircraft


def test_neutralised_fields_are_not_read_by_the_source_model(bo105):
    grid = ([80.0], [-6.0, 0.0])
    plain = build_database(bo105, *grid).to_arrays()
    neutral = build_database(source_aircraft(bo105), *grid).to_arrays()
    for key in ("spl_db", "thrust_N", "thrust_slope_db"):
        assert np.all(np.isfinite(neutral[key])), key
        np.testing.assert_array_equal(neutral[key], plain[key], err_msg=key)


def test_key_ignores_transmission_efficiency_but_not_the_drag_area(bo105):
    base = source_aircraft(bo105).definition()
    other_gearbox = dataclasses.replace(bo105, transmission_efficiency=0.9, accessory_power_W=9e3)
    assert source_aircraft(other_gearbox).definition() == base
    fuselage = dataclasses.replace(bo105.fuselage, flat_plate_area_m2=1.5)
    more_drag = dataclasses.replace(bo105, fuselage=fuselage)
    assert source_aircraft(more_drag).definition() != base
    assert set(NOT_READ) <= set(base)
