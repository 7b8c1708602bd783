"""The least-change term of a lexicographic trust-region step (:mod:`workflows.search.proximal`):
among the box's designs that the surfaces cannot tell apart, the step takes the one nearest the
centre (the minimum-norm step of a rank-deficient model, Dennis & Schnabel 1983, section 6.5).

Reference (analytic, six variables in [0, 1], exact "surfaces"): objective f = (x1 - 0.3)^2 + 0.05 x2,
tie-break g = 1 - x2; x3..x6 enter neither. From the centre c = (0.3, 0.2, 0.5, 0.5, 0.5, 0.5) with
the limit f(c) + 0.005, the lexicographic step in the box of half-width 0.2 is x2 = 0.3 (f on the
limit), x1 = 0.3, and every x3..x6 anywhere: a global search of the box (SAE) leaves them at random
values; the least-change step keeps them at the centre's."""

from __future__ import annotations

import numpy as np
import pytest

from tests.exact_surfaces import ExactSet
from workflows.search.lexicographic_trust import LexicographicGoal
from workflows.search.problem import Problem
from workflows.search.proximal import Proximal, box_half_width, with_proximal
from workflows.search.tie_break import TieBreak


def f_of(X):
    return (X[:, 0] - 0.3) ** 2 + 0.05 * X[:, 1]


def g_of(X):
    return 1.0 - X[:, 1]


def test_the_least_change_step_keeps_the_flat_variables_at_the_centre():
    s = ExactSet(6, f=f_of, g=g_of)
    c = np.array([0.3, 0.2, 0.5, 0.5, 0.5, 0.5])
    sim = {"f": float(f_of(c[None])[0]), "g": float(g_of(c[None])[0])}
    goal = LexicographicGoal("f", "minimise", TieBreak(("g",), ("minimise",)), (), sim["f"] + 0.005,
                             (float(np.ptp(s.surfaces_["g"].y_)),), agreement_pct=0.5, tolerance=0.005)
    box = (np.clip(c - 0.2, 0, 1), np.clip(c + 0.2, 0, 1))
    _, x = goal.search(s, box, {"simulated": sim}, c, least_change=True)
    assert x[1] == pytest.approx(0.3, abs=2e-3)                 # on the limit: f(c) + 0.005
    assert x[0] == pytest.approx(0.3, abs=1e-2)
    assert np.max(np.abs(x[2:] - 0.5)) < 1e-3                   # the flat variables stay


def test_the_proximal_column_and_its_gradient():
    """``with_proximal`` appends w sum ((x - c) / h)^2 and its exact Jacobian row; the half-width of
    a box clipped on one side is its longer side."""
    lo, hi = np.zeros(2), np.ones(2)
    base = Problem(lo, hi, lambda X: X[:, :1] * 2.0, gradients=lambda X: (
        np.tile([[[2.0, 0.0]]], (len(X), 1, 1)), np.zeros((len(X), 0, 2))))
    h = box_half_width(np.array([0.0, 0.3]), np.array([0.3, 0.7]), np.array([0.1, 0.5]))
    assert h == pytest.approx([0.2, 0.2])
    p = with_proximal(base, Proximal(np.array([0.1, 0.5]), h, 0.01))
    X = np.array([[0.3, 0.5], [0.1, 0.3]])
    f, _ = p.evaluate(X)
    assert f[:, 1] == pytest.approx([0.01, 0.01])              # one half-width away: the weight
    df, _ = p.jacobians(X)
    assert df[0, 1] == pytest.approx([2 * 0.01 * 0.2 / 0.04, 0.0])
    assert df[1, 1] == pytest.approx([0.0, -2 * 0.01 * 0.2 / 0.04])
