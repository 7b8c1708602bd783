"""``study fuselage AIRCRAFT --wake``: the level-1 trim with the rotor wake on the body at its fixed
point, then the disc field of that condition with the wake; the physical sign of the wake's effect and
the bad combinations (one line, exit 2)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.fuselage.wake_fixed_point import TOLERANCE

ROOT = Path(__file__).resolve().parents[2]
BO105 = ROOT / "studies/aircraft/bo105.yaml"
GEOMETRY = ROOT / "studies/aircraft/bo105-fuselage.yaml"


def study(*args):
    return subprocess.run([sys.executable, "-m", "workflows", "fuselage", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def low_speed():
    """20 kt level flight: the wake column still reaches the body (docs/fuselage.md)."""
    run = study(BO105, "--fuselage-geometry", GEOMETRY, "--wake", "momentum", "--airspeed-kt", 20, "--json")
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def test_json_names_the_wake_model_and_the_fixed_point_passes(low_speed):
    wake = low_speed["wake"]
    assert wake["model"] == "momentum" and wake["inflow"] == "uniform"
    assert wake["converged"] and wake["passes"] == len(wake["changes"]) >= 2
    assert wake["changes"][-1] < TOLERANCE
    c = low_speed["condition"]
    assert c["panels_under_wake"] > 0 and c["downwash_m_s"] == pytest.approx(
        wake["trim"]["induced_velocity_m_s"])
    # the disc lies in the shaft plane: disc incidence = fuselage incidence - shaft tilt (3 deg)
    assert c["disc_incidence_deg"] == pytest.approx(c["incidence_deg"] - 3.0)


def test_the_wake_blocked_by_the_body_gives_up_wash_over_it(low_speed):
    """A body in a stream from above deflects it: above the body the perturbation is upward (a sphere
    in a downward stream U has +U a^3 / r^3 of up-wash on its axis above it), so the field with the
    wake has more up-wash (w_bar, positive up) over the fuselage than the free stream alone at the
    same attitude."""
    c = low_speed["condition"]
    run = study(GEOMETRY, "--airspeed-kt", 20, "--incidence-deg", c["incidence_deg"], "--sideslip-deg",
                c["sideslip_deg"], "--disc-incidence-deg", c["disc_incidence_deg"], "--json")
    assert run.returncode == 0, run.stderr
    without = json.loads(run.stdout)
    assert without["wake"] is None
    x = np.array(low_speed["longitudinal"]["x_over_R"])
    over_body = np.abs(x) <= 0.3             # the pylon and cabin lie under the hub
    extra = np.array(low_speed["longitudinal"]["w_bar"]) - np.array(without["longitudinal"]["w_bar"])
    assert np.all(extra[over_body] > 0.0)
    # and the up-wash is of the order of the induced velocity over the flight speed, not a rounding
    assert extra[over_body].max() > 0.1 * c["downwash_m_s"] / c["airspeed_m_s"]


@pytest.mark.parametrize("extra, key", [
    (["--wake", "--incidence-deg", 2.0], "--incidence-deg"),
    (["--wake", "--downwash-m-s", 5.0], "--downwash-m-s"),
    (["--wake", "swirl"], "--wake"),
    (["--incidence-deg", 2.0, "--mass-kg", 2000], "--mass-kg"),
    ([], "--incidence-deg"),
])
def test_bad_combinations_are_one_line(extra, key):
    run = study(BO105, "--fuselage-geometry", GEOMETRY, "--airspeed-kt", 20, *extra) if "--wake" in extra \
        else study(GEOMETRY, "--airspeed-kt", 20, *extra)
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 2 and len(lines) == 1 and key in lines[0], run.stderr


def test_wake_from_a_file_whose_rotor_wake_is_off_is_refused():
    run = study(BO105, "--fuselage-geometry", GEOMETRY, "--wake", "--airspeed-kt", 20)
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 2 and len(lines) == 1 and "rotor_wake" in lines[0], run.stderr
