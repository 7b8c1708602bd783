"""Continuation of the level-3 free-flight trim from a converged neighbour (:mod:`.trim_continuation`):
a continued trim is a full trim (same residual and periodicity tests), so where the direct trim also
converges both must be the same trim; the condition blend is linear in every field. Reduced
configuration (2 elastic flap modes, uniform inflow, Leishman-Beddoes NACA 0012 sections, 8 stations,
36 steps) so that each trim takes seconds."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.aircraft import load_aircraft
from simulators.rotorcraft.rotor.level1 import trim as level1
from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor
from simulators.rotorcraft.rotor.level3.free_flight_trim import trim_physical
from simulators.rotorcraft.rotor.level3.trim_continuation import blend, continued_trim

ROOT = Path(__file__).resolve().parents[2]
BASE = load_aircraft(ROOT / "studies" / "aircraft" / "bo105.yaml")
OPTIONS = dataclasses.replace(BASE.rotor_level3, flap_modes=2, lag_modes=0, inflow="uniform",
                              sections="leishman_beddoes", aerofoil="naca0012", radial_stations=8,
                              steps_per_rev=36)
AIRCRAFT = dataclasses.replace(BASE, rotor_model="level3", rotor_level3=OPTIONS)
ROTOR = aircraft_rotor(AIRCRAFT)


def _condition(mu: float):
    vt = AIRCRAFT.main_rotor.tip_speed_m_s
    args = [np.atleast_1d(float(v)) for v in (2300.0, mu * vt, 0.0, 0.0, 0.0, 0.0, 1e4)]
    c, _ = level1.physical_condition(AIRCRAFT, *args)
    return c


def test_blend_is_linear_in_every_field():
    a, b = _condition(0.1), _condition(0.3)
    half = blend(a, b, 0.5)
    assert half.airspeed[0] == pytest.approx(0.5 * (a.airspeed[0] + b.airspeed[0]), rel=1e-14)
    assert half.weight[0] == pytest.approx(a.weight[0], rel=1e-14)
    assert blend(a, b, 1.0).airspeed[0] == b.airspeed[0]


def test_continued_trim_is_the_direct_trim():
    """From the trim at mu = 0.22 to mu = 0.30 (2 steps of 0.04): the same controls and attitudes as the
    direct trim at 0.30 within 0.01 deg and power within 0.01 %, both balanced to the trim tolerance."""
    start = trim_physical(AIRCRAFT, ROTOR.model, _condition(0.22), ROTOR.grid, steps_per_rev=36)
    target = _condition(0.30)
    direct = trim_physical(AIRCRAFT, ROTOR.model, target, ROTOR.grid, steps_per_rev=36)
    continued = continued_trim(AIRCRAFT, ROTOR, _condition(0.22), start, target)
    for sol in (direct, continued):
        assert np.max(np.abs(sol.evaluation.residual)) < 2e-6
    assert np.max(np.abs(np.degrees(continued.x - direct.x))) < 0.01
    assert continued.evaluation.result.power_W == pytest.approx(direct.evaluation.result.power_W, rel=1e-4)
