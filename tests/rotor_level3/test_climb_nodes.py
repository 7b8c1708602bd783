"""The level-3 deck's climb-ratio increment nodes (rotor/level3/performance_deck.py
``climb_ratio_nodes``: dense from the lowest descent through level flight, then the top end) against
the rule before them (3 nodes spread over the axis' index range: -1500, +250, +2000 fpm) and against as
many nodes spread evenly. The reference correction is analytic: the departure of level 1's induced
inflow in descent (its empirical vortex-ring branch, blended with Glauert's momentum equation by the
in-plane speed) from pure momentum theory, the part of the level-1 model a wake model such as
Peters-He does not share; a kink at level flight, flat in climb. Interpolated by the deck's own
quadratic B-spline on the Bo105 level-1 axis; no trims."""

import numpy as np
import pytest

from simulators.rotorcraft.rotor.level1 import rotor_deck as level1_deck
from simulators.rotorcraft.rotor.level1.inflow import glauert_induced_ratio, induced_ratio
from simulators.rotorcraft.rotor.level3.performance_deck import (
    CORRECTION_NODES,
    climb_ratio_nodes,
    correction_indices,
    hover_inflow_ratio,
)
from tests.rotor_level3.bo105_rotor import AIRCRAFT

AXES = level1_deck.deck_axes(AIRCRAFT)
LC = AXES["lc"]
LAMBDA_H = hover_inflow_ratio(AXES["cw"])


def _descent_departure(lc, speed_over_vh):
    x = lc / LAMBDA_H
    y = np.full_like(x, speed_over_vh)
    return induced_ratio(x, y) - glauert_induced_ratio(x, y)


def _relative_error(speed_over_vh, indices):
    nodes = LC[indices]
    table = np.zeros((nodes.size, len(level1_deck.KEYS)))
    table[:, 0] = _descent_departure(nodes, speed_over_vh)
    table[:, level1_deck.KEYS.index("converged")] = 1.0
    fine = np.linspace(LC[0], LC[-1], 1401)
    out, inside = level1_deck._Table({"axis_lc": nodes, "table": table}).interpolate(lc=fine)
    assert inside.all()
    exact = _descent_departure(fine, speed_over_vh)
    return np.max(np.abs(out[:, 0] - exact)) / np.ptp(exact)


def _evenly(n):
    return np.unique(np.round(np.linspace(0, LC.size - 1, n)).astype(int))


@pytest.mark.parametrize("speed_over_vh", [0.0, 0.3, 0.6])
def test_descent_nodes_capture_the_vortex_ring_departure_better(speed_over_vh):
    n = CORRECTION_NODES["lc"]
    new = _relative_error(speed_over_vh, climb_ratio_nodes(LC, n))
    assert new < _relative_error(speed_over_vh, _evenly(3)) / 2.0
    assert new < _relative_error(speed_over_vh, _evenly(n)) / 1.5


def test_bo105_nodes_are_level_flight_and_500_fpm_steps_of_descent():
    idx = correction_indices(AXES)["lc"]
    assert np.array_equal(idx, climb_ratio_nodes(LC, CORRECTION_NODES["lc"]))
    fpm = LC[idx] / LC[-1] * level1_deck.CLIMB_RANGE_FPM[1]     # the axis is proportional to fpm
    assert np.allclose(fpm, [-1500, -1000, -500, 0, 500, 2000], atol=1e-6)


def test_an_axis_without_descent_is_spread_evenly():
    climb_only = np.linspace(0.0, 0.05, 9)
    assert np.array_equal(climb_ratio_nodes(climb_only, 3), [0, 4, 8])
