"""The warm start of the rotor-wake fixed point (wake_fixed_point.py ``initial_term``, wake_trims.py
``WarmStart`` / ``predicted_term``, rotor/level3/direct_trims.py ``trim_nodes``, performance_deck.py
``node_lines``): a deck node's wake iteration starts from its neighbour's converged term, controls and
periodic march state. The references are the fixed point's own definition: a contraction G with
factor c has one fixed point T*, and any T with |G(T) - T| < tol lies within tol / (1 - c) of it, so a
warm and a cold answer differ by less than 2 tol / (1 - c) whatever the path; the closed-form fixed
point of a linear contraction; and the grid's combinatorics (every node in exactly one line, ordered
along the advance ratio)."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from simulators.rotorcraft.fuselage.wake_fixed_point import TOLERANCE, WakeState, iterate_wake

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("offset", [0.0, 1e-6, 3e-3])
def test_a_warm_start_reaches_the_same_fixed_point_and_never_accepts_its_first_pass(offset):
    # G(T) = a + b T per cell: T* = a / (1 - b); a warm start at T* + offset
    a, b, tol = 0.02 * np.linspace(0.5, 1.5, 12).reshape(3, 4), 0.05, 1e-8
    exact = a / (1.0 - b)
    seen = []

    def trim_pass(term):
        seen.append(term)
        used = np.zeros_like(a) if term is None else term
        return WakeState({"x": used.copy()}, a + b * used)

    cold = iterate_wake(trim_pass, tolerance=tol)
    n_cold, seen[:] = len(seen), []
    warm = iterate_wake(trim_pass, tolerance=tol, initial_term=exact + offset)
    assert seen[0] is not None and np.allclose(seen[0], exact + offset)      # the warm term is trimmed first
    assert cold.converged and warm.converged and warm.passes == len(seen) >= 2   # first pass never the answer
    for fixed in (cold, warm):
        assert np.max(np.abs(fixed.wake_term - exact)) < tol / (1.0 - b)
    assert np.max(np.abs(warm.wake_term - cold.wake_term)) < 2 * tol / (1.0 - b)
    # |T_k - T*| = |offset| b^k against |T*| b^k from 0 (|T*| ~ 0.03): never more passes, fewer when
    # the offset is orders of magnitude below |T*|
    assert warm.passes <= n_cold
    if offset <= 1e-6:
        assert warm.passes < n_cold


def test_node_lines_cover_the_grid_once_along_the_advance_ratio():
    from simulators.rotorcraft.rotor.level3.performance_deck import node_lines

    shape = (3, 11, 6, 1)                                  # the default CORRECTION_NODES grid
    lines = node_lines(shape, 2)
    flat = np.concatenate(lines)
    assert np.array_equal(np.sort(flat), np.arange(np.prod(shape)))         # every node exactly once
    assert len(lines) == 3 * 6
    for line in lines:
        cw, mu, lc, mt = np.unravel_index(line, shape)
        assert np.all(np.diff(mu) == 1) and len({*cw}) == len({*lc}) == len({*mt}) == 1
    small = node_lines((1, 3, 1, 1), 2)                    # one line: split so both processes work
    assert len(small) >= 2 and np.array_equal(np.sort(np.concatenate(small)), np.arange(3))


@pytest.fixture(scope="module")
def cheap(small_geometry_file):
    from simulators.rotorcraft.aircraft import Level3Options, load_aircraft
    from simulators.rotorcraft.model_selection import ModelChoice, select_models
    from simulators.rotorcraft.rotor.level3.aircraft_rotor import aircraft_rotor

    base = dataclasses.replace(load_aircraft(ROOT / "studies/aircraft/bo105.yaml"),
                               rotor_level3=Level3Options(flap_modes=0, radial_stations=10, steps_per_rev=48))
    aircraft = select_models(base, ModelChoice(rotor_model="level3", fuselage_interference=True,
                                               fuselage_geometry_file=small_geometry_file,
                                               fuselage_wake="momentum", prefix="--"))
    return aircraft, aircraft_rotor(aircraft)


def _conditions(aircraft, mu):
    from simulators.rotorcraft.rotor.level1 import trim as level1

    n = len(mu)
    speed = np.asarray(mu, float) * aircraft.main_rotor.tip_speed_m_s
    args = [np.full(n, 2200.0), speed, np.zeros(n), np.full(n, 500.0), np.zeros(n), np.zeros(n),
            np.full(n, np.inf)]
    c, _ = level1.physical_condition(aircraft, *args)
    return c


@pytest.mark.slow  # six level-3 trims of the cheap rotor (about 10 s of CPU)
def test_level3_warm_start_is_the_cold_fixed_point_within_its_tolerance(cheap):
    from simulators.rotorcraft.fuselage.wake_trims import WarmStart, level3_wake_trim, predicted_term
    from simulators.rotorcraft.rotor.level3.free_flight_trim import trim_physical
    from simulators.rotorcraft.rotor.level3.trim_outputs import level1_style_raw

    aircraft, rotor = cheap
    c = _conditions(aircraft, [0.03, 0.05])
    first = level3_wake_trim(aircraft, rotor, c.take(np.array([0])), trim_physical, level1_style_raw)
    node = c.take(np.array([1]))
    cold = level3_wake_trim(aircraft, rotor, node, trim_physical, level1_style_raw)
    warm_start = predicted_term([(float(c.airspeed[0]), first)], float(node.airspeed[0]))
    assert isinstance(warm_start, WarmStart) and warm_start.neighbour is first
    assert np.array_equal(warm_start.term, first.wake_term)          # one neighbour: its term unchanged
    warm = level3_wake_trim(aircraft, rotor, node, trim_physical, level1_style_raw, warm_start)
    assert first.converged and cold.converged and warm.converged
    # the contraction factor from the cold iteration's changes; the answers within 2 tol / (1 - c)
    ratios = np.array(cold.changes[1:]) / np.array(cold.changes[:-1])
    factor = float(ratios.max())
    assert 0.0 < factor < 0.5
    assert np.max(np.abs(warm.wake_term - cold.wake_term)) < 2 * TOLERANCE / (1.0 - factor)
    # a term 2 tol / (1 - c) apart is < 1e-3 of the induced inflow ratio (~0.05): power within 1e-3
    for key in ("main_rotor_power_W", "collective_rad"):
        assert warm.raw[key][0] == pytest.approx(cold.raw[key][0], rel=1e-3)
    assert warm.changes[0] < cold.changes[0]                          # the warm start begins nearer T*
    assert warm.passes <= cold.passes


def test_predicted_term_extrapolates_along_a_line_only_forward():
    from simulators.rotorcraft.fuselage.wake_fixed_point import WakeFixedPoint
    from simulators.rotorcraft.fuselage.wake_trims import predicted_term

    def point(value):
        return WakeFixedPoint({}, np.full((2, 3), value), 3, (1.0,), True)

    line = [(10.0, point(1.0)), (20.0, point(3.0))]
    assert predicted_term([], 5.0) is None
    np.testing.assert_allclose(predicted_term(line, 30.0).term, 5.0)        # linear: 1, 3 -> 5
    np.testing.assert_allclose(predicted_term(line, 25.0).term, 4.0)
    np.testing.assert_allclose(predicted_term(line, 15.0).term, 3.0)        # backwards: the last term
    np.testing.assert_allclose(predicted_term(line, 60.0).term, 3.0)        # too far ahead: the last term
    assert predicted_term(line, 30.0).neighbour is line[-1][1]
