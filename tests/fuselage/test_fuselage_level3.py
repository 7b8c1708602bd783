"""The fuselage interference on the level-3 Bo105-like trim follows the thesis' findings (Goulos 2012
sec. 5.3.2 and 5.4, Figs. 5.9-5.11): main-rotor power and collective "relatively unaffected"; the cosine
cyclic theta_1c (the thesis' longitudinal cyclic; our ``cyclic_lateral_rad``, azimuth from the tail) is
"the only trim parameter influenced significantly", increased, more in high-speed flight; the sine
cyclic theta_1s "affected only very slightly"; the pitch attitude change "negligible". A coarse panel mesh
and march (10 stations, 48 steps per revolution) keep this to a few level-3 trims."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import Level3Options, load_aircraft
from simulators.rotorcraft.model_selection import ModelChoice, select_models
from simulators.rotorcraft.rotor.level3.direct_trims import level3_trim_conditions

ROOT = Path(__file__).resolve().parents[2]
MU = np.array([0.1, 0.3])


@pytest.fixture(scope="module")
def trims(small_geometry_file):
    geometry = small_geometry_file
    base = dataclasses.replace(load_aircraft(ROOT / "studies/aircraft/bo105.yaml"),
                               rotor_level3=Level3Options(flap_modes=0, radial_stations=10, steps_per_rev=48))
    off = select_models(base, ModelChoice(rotor_model="level3"))
    on = select_models(off, ModelChoice(fuselage_interference=True, fuselage_geometry_file=geometry))
    n = MU.size
    zero = np.zeros(n)
    speed = MU * base.main_rotor.tip_speed_m_s
    args = (np.full(n, 2200.0), speed, zero, zero, zero, zero, np.full(n, np.inf))
    return level3_trim_conditions(off, *args), level3_trim_conditions(on, *args)


def test_power_and_collective_nearly_unchanged(trims):
    off, on = trims
    assert off["feasible"].all() and on["feasible"].all()
    assert np.all(np.abs(on["power_required_W"] / off["power_required_W"] - 1) < 0.02)
    assert np.all(np.abs(np.degrees(on["collective_rad"] - off["collective_rad"])) < 0.2)


def test_cosine_cyclic_increased_most_and_more_at_high_speed(trims):
    off, on = trims
    d_1c = np.degrees(on["cyclic_lateral_rad"] - off["cyclic_lateral_rad"])
    d_1s = np.degrees(on["cyclic_longitudinal_rad"] - off["cyclic_longitudinal_rad"])
    d_pitch = np.degrees(on["pitch_rad"] - off["pitch_rad"])
    assert np.all(d_1c > 0.05) and d_1c[1] > d_1c[0]          # increased, more at high speed
    assert np.all(np.abs(d_1s) < 0.3 * d_1c)                  # theta_1s only very slightly
    assert np.all(np.abs(d_pitch) < 0.3 * d_1c)               # pitch attitude: negligible
    # theta_1c is the trim output changed most, relative to its own value
    relative = {k: np.abs(on[k] / off[k] - 1) for k in (
        "cyclic_lateral_rad", "cyclic_longitudinal_rad", "collective_rad", "power_required_W")}
    theta_1c = relative.pop("cyclic_lateral_rad")
    assert all(theta_1c[1] > v[1] for v in relative.values())
