"""The mission adapter's noise-source database under data-file parameters: a parameter the database does
not read (transmission efficiency) reuses the file's database; the flat-plate area is interpolated
between the node databases 1.2 (1 + k 0.2) m^2 with the linear weights (here 1.3 m^2: 1.2 and 1.44 with
weights 7/12 and 5/12). A small source grid keeps the database builds to seconds."""

from __future__ import annotations

import numpy as np
import pytest

from simulators.rotorcraft.noise.rotor_source import source_database
from tests.sensitivity.police_adapter import police_adapter

AREA, ETA = "aircraft:fuselage.flat_plate_area_m2", "aircraft:powerplant.transmission_efficiency"


@pytest.fixture(scope="module")
def adapter():
    noise = {"areas": [{"name": "boo", "lat_deg": 59.313, "lon_deg": 18.27, "radius_m": 2000}],
             "source": {"airspeeds_kt": [60, 100], "flight_path_angles_deg": [0]}}
    return police_adapter(noise=noise)


def test_parameter_databases_are_reused_or_interpolated(adapter):
    source = adapter._noise_settings.source
    plain = source_database(adapter._aircraft, source)
    assert adapter._noise_database({}) is None                       # the set-up model: its own database
    same = adapter._noise_database({ETA: 0.95})
    np.testing.assert_array_equal(same.spl_db, plain.spl_db)
    assert "interpolated" not in same.source
    blended = adapter._noise_database({AREA: 1.3, ETA: 0.95})
    low = source_database(adapter._aircraft_with({"fuselage.flat_plate_area_m2": 1.2}), source)
    high = source_database(adapter._aircraft_with({"fuselage.flat_plate_area_m2": 1.2 + 0.24}), source)
    np.testing.assert_allclose(blended.spl_db, 7 / 12 * low.spl_db + 5 / 12 * high.spl_db, rtol=0, atol=1e-9)
    assert "interpolated in fuselage.flat_plate_area_m2" in blended.source
    assert not np.array_equal(high.spl_db, low.spl_db)               # the area does change the source
    assert adapter.evaluate({AREA: 1.3}).outputs["epnl_db"] > 0
