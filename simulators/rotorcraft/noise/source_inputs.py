"""What the physics noise-source database of an aircraft depends on, and only that.

The hemisphere database (:mod:`simulators.rotorcraft.noise.rotor_source`) trims the aircraft at 0.9 MTOW
on a grid of flight conditions and radiates the rotors' loads. It does not read the aircraft's empty
mass, fuel capacity, number of engines, transmission efficiency or accessory power (the trim uses the
last two for shaft power only, the database takes rotor states), nor its Vne and ceiling (the trim only
flags them; the database keeps the states of every condition). :func:`source_aircraft` replaces those
fields by NaN (``n_engines`` by 0): the database is built from, and cached under, that aircraft, so an
uncertainty sample of, e.g., the transmission efficiency reuses one database instead of rebuilding it
per parameter set (about 45 s CPU each for the Bo105), and a field the model does start to read would
make the database NaN, which ``tests/noise/test_noise_source_inputs.py`` checks, rather than keying it
wrongly.
"""

from __future__ import annotations

import dataclasses
import math

#: aircraft fields the source database does not depend on (set to NaN, or 0 for integers)
NOT_READ = ("oew_kg", "fuel_capacity_kg", "transmission_efficiency", "accessory_power_W", "vne_m_s",
            "ceiling_m")
NOT_READ_INT = ("n_engines",)


def source_aircraft(aircraft):
    """``aircraft`` with the fields the noise-source database does not read neutralised (NaN / 0)."""
    return dataclasses.replace(aircraft, **{k: math.nan for k in NOT_READ}, **{k: 0 for k in NOT_READ_INT})
