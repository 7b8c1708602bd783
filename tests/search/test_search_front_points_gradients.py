"""The per-point trust regions' local search (``workflows.search.front_points_refine``) on analytic
gradients: the epigraph SLSQP finds the minimax point of two paraboloids (reference: the minimum of
``max(|u - a|^2, |u - b|^2)`` is the midpoint of ``a`` and ``b``, value ``|a - b|^2 / 4``), with the
analytic Jacobian as with forward differences; the chain rule through the design box and the
objective senses agrees with central differences of the same functions; a sweep says which
gradients it used."""

from __future__ import annotations

import numpy as np
import pytest

from workflows.search.front_points_refine import (
    PointHooks,
    PointRefinement,
    _local_min,
    _Objectives,
    refine_points,
)

LOWER, UPPER = np.array([1.0, -2.0, 10.0]), np.array([3.0, 2.0, 11.0])


class Quadratics:
    """Stand-in surfaces: ``f1 = sum((x - 1.5)^2 w)``, ``f2 = -sum(x w')`` with their gradients."""

    w1, w2 = np.array([1.0, 0.5, 4.0]), np.array([0.3, -0.7, 2.0])

    def predict_matrix(self, X, names):
        X = np.atleast_2d(X)
        cols = {"f1": ((X - 1.5) ** 2 * self.w1).sum(axis=1), "f2": -(X * self.w2).sum(axis=1)}
        return np.column_stack([cols[n] for n in names])

    def predict(self, X):
        return {n: self.predict_matrix(X, [n])[:, 0] for n in ("f1", "f2")}

    def gradient_matrix(self, X, names):
        X = np.atleast_2d(X)
        g = {"f1": 2 * (X - 1.5) * self.w1, "f2": np.broadcast_to(-self.w2, X.shape)}
        return np.stack([g[n] for n in names], axis=1)


def hooks(gradients=True, log=None, simulate=None):
    s = Quadratics()
    return PointHooks(
        simulate=simulate or (lambda X: [{n: float(v[i]) for n, v in s.predict(X).items()}
                                         for i in range(len(X))]),
        refit=lambda: s, predict=lambda sur, X: sur.predict(X), error=lambda pred, sim, sur: 0.0,
        to_unit=lambda x: (np.asarray(x) - LOWER) / (UPPER - LOWER),
        from_unit=lambda u: LOWER + np.asarray(u) * (UPPER - LOWER),
        log=log or (lambda m: None),
        columns=lambda sur, X, names: sur.predict_matrix(X, names),
        gradients=(lambda sur, X, names: sur.gradient_matrix(X, names)) if gradients else None)


@pytest.mark.parametrize("analytic", [True, False])
def test_epigraph_slsqp_finds_the_minimax_point(analytic):
    a, b = np.array([0.2, 0.3, 0.5, 0.6]), np.array([0.8, 0.5, 0.1, 0.6])

    def fun(U):
        U = np.atleast_2d(U)
        return np.column_stack([((U - a) ** 2).sum(axis=1), ((U - b) ** 2).sum(axis=1)])

    def jac(u):
        return np.vstack([2 * (u - a), 2 * (u - b)])

    u = _local_min(fun, np.array([0.1, 0.9, 0.9, 0.1]), np.zeros(4), np.ones(4), jac if analytic else None)
    assert np.allclose(u, (a + b) / 2, atol=1e-5)
    assert np.max(fun(u)[0]) == pytest.approx(np.sum((a - b) ** 2) / 4, abs=1e-8)


def test_unit_jacobian_is_the_chain_rule_through_box_and_senses():
    signs = np.array([1.0, -1.0])            # f2 maximised
    obj = _Objectives(hooks(), Quadratics(), ["f1", "f2"], signs)
    u, h = np.array([0.3, 0.7, 0.45]), 1e-6
    J = obj.unit_jacobian(u)
    fd = np.column_stack([(obj.values(LOWER + (u + h * e) * (UPPER - LOWER))
                           - obj.values(LOWER + (u - h * e) * (UPPER - LOWER)))[0] / (2 * h)
                          for e in np.eye(3)])
    assert J.shape == (2, 3) and np.allclose(J, fd, rtol=1e-7, atol=1e-7)


@pytest.mark.parametrize("analytic", [True, False])
def test_a_sweep_moves_a_dominated_point_and_says_which_gradients(analytic):
    """A point at the box's upper corner is dominated (f1 and f2 both decrease as x2 falls from 2 to
    1.5): the sweep's candidate dominates it and is accepted."""
    messages: list[str] = []
    h = hooks(gradients=analytic, log=messages.append)
    x = np.array([3.0, 2.0, 11.0])
    sim = {n: float(v[0]) for n, v in Quadratics().predict(x[None]).items()}
    signs = np.array([1.0, 1.0])
    p = PointRefinement(0, x.copy(), dict(sim), dict(sim), 5.0, np.array([sim["f1"], sim["f2"]]))
    used = refine_points([p], ["f1", "f2"], signs, np.array([10.0, 10.0]), h, threshold_pct=0.5, sweeps=1)
    assert used == 1 and p.steps[0]["accepted"] and p.t < 0
    assert p.simulated["f1"] < sim["f1"] and p.simulated["f2"] < sim["f2"]
    assert ("analytic gradients" if analytic else "forward-difference gradients") in messages[-1]
