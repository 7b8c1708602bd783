"""A mission flown with the rotor wake on the fuselage (the study's ``numerics.fuselage_wake``): a short
low-speed hop (40 kt at 300 ft) of the Bo105-like aircraft with the ROBIN body, direct trims at every
time step, without and with the wake at its fixed point. The wake lowers the fuel: at low speed the
column still reaches the body, whose blockage gives an up-wash at the disc over it, so the induced
power falls (tests/fuselage/test_fuselage_wake_fixed_point.py). The fuel flow being affine in the power
with a positive intercept (idle fuel flow), the relative fuel saving lies between zero and the relative
power saving of the mission's cruise condition (trimmed here directly at the same mass and speed)."""

import math
from pathlib import Path

import numpy as np
import pytest

from tests.hop_mission import hop_mission

ROOT = Path(__file__).resolve().parents[2]

MISSION = hop_mission(40.0, 300.0, 0.01)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hop")
    (folder / "hop.yaml").write_text(MISSION)
    text = (ROOT / "studies/aircraft/bo105-fuselage.yaml").read_text()
    (folder / "body.yaml").write_text(text.replace("panels_along: 40", "panels_along: 24").replace(
        "panels_around: 32", "panels_around: 20"))
    return folder


def _fly(files, wake):
    from simulators.rotorcraft.mission_adapter import MissionAdapter

    numerics = {"decks": False, "fuselage_interference": True, "time_step_s": 10, "dynamic_time_step_s": 2}
    if wake:
        numerics["fuselage_wake"] = wake
    adapter = MissionAdapter({"aircraft": str(ROOT / "studies/aircraft/bo105.yaml"),
                              "mission": str(files / "hop.yaml"), "numerics": numerics,
                              "fuselage_geometry": str(files / "body.yaml")},
                             base_dir=files, source="study.yaml")
    return adapter, adapter.evaluate({})


@pytest.mark.slow  # two missions of direct trims: about 10 s of CPU
def test_a_mission_with_the_wake_burns_less_fuel_by_at_most_the_cruise_power_saving(files):
    from simulators.rotorcraft.rotor.level1.trim import trim_conditions

    free_adapter, free = _fly(files, None)
    wake_adapter, wake = _fly(files, "momentum")
    assert free.outputs["feasible"] == 1.0 and wake.outputs["feasible"] == 1.0
    assert wake_adapter._load_aircraft().fuselage_geometry.rotor_wake == "momentum"
    assert free_adapter.fingerprint() != wake_adapter.fingerprint()      # its own campaign results
    saving = 1.0 - wake.outputs["fuel_kg"] / free.outputs["fuel_kg"]
    # the cruise condition (40 kt, 300 ft, the take-off mass) trimmed without and with the wake
    mass = 2000.0 + free.outputs["fuel_kg"]
    one = [np.array([x]) for x in (mass, 40 * 0.514444, 0.0, 300 * 0.3048, 0.0, 0.0, math.inf)]
    power = [trim_conditions(a._load_aircraft(), *one)["power_required_W"][0]
             for a in (free_adapter, wake_adapter)]
    power_saving = 1.0 - power[1] / power[0]
    assert 0.0 < saving < power_saving < 0.03
