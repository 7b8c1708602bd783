"""A Kriging surface conditioned by its nugget (Ranjan, Haynes & Karsten, Technometrics 53, 2011;
:mod:`surrogates.kriging`): on smooth data with many samples the fitted correlation lengths are long,
the correlation matrix is numerically singular and finite differences of the surface are round-off;
with ``max_condition`` the condition number is bounded and the differences are the function's."""

from __future__ import annotations

import numpy as np
import pytest

from surrogates.kriging import KrigingSurface, correlation_condition


def _smooth(n: int = 400, d: int = 6, seed: int = 3):
    """A gently curved function of 6 variables (the shape of a mission's fuel in its design
    variables: nearly linear, one dominant variable) on a Latin-hypercube-like random sample."""
    rng = np.random.default_rng(seed)
    X = rng.random((n, d))
    slope = np.array([400.0, 12.0, 8.0, 5.0, 3.0, 1.0])

    def f(Z):
        return 200.0 + (Z - 0.5) @ slope * -1.0 + 60.0 * (Z[:, 0] - 0.5) ** 2

    def grad(z):
        g = -slope.copy()
        g[0] += 120.0 * (z[0] - 0.5)
        return g

    return X, f(X), grad


def _differences(surface, u: np.ndarray, h: float) -> np.ndarray:
    U = np.vstack([u, u + h * np.eye(u.size)])
    values = np.ravel(surface.predict(U))
    return (values[1:] - values[0]) / h


@pytest.fixture(scope="module")
def fits():
    X, y, grad = _smooth()
    options = dict(kind="KPLS", n_comp=2, lower=np.zeros(6), upper=np.ones(6))
    raw = KrigingSurface(**options).fit(X, y)
    conditioned = KrigingSurface(**options, max_condition=1e8).fit(X, y)
    return X, y, grad, raw, conditioned


def test_the_unconditioned_fit_is_numerically_singular(fits):
    """The case the option exists for: without it the matrix is beyond 1e8 (else this test's data
    would not exercise the conditioning at all)."""
    *_, raw, _ = fits
    assert correlation_condition(raw.models_[0]) > 1e10


def test_conditioning_bounds_the_condition_number_and_gives_true_gradients(fits):
    X, y, grad, raw, conditioned = fits
    kappa = correlation_condition(conditioned.models_[0])
    assert kappa <= 1e8 * 1.05
    assert conditioned.nugget_[0] > raw.nugget_[0]
    u = np.full(6, 0.4)
    exact = grad(u)
    fd = _differences(conditioned, u, 1e-7)                 # the searches' step (workflows/search/sqp.py)
    # the dominant derivative within 2 %, the small ones within 2 % of the dominant one
    assert abs(fd[0] - exact[0]) <= 0.02 * abs(exact[0])
    assert np.abs(fd[1:] - exact[1:]).max() <= 0.02 * abs(exact[0])
    # the fit still reproduces its data to a small fraction of their range
    assert np.abs(np.ravel(conditioned.predict(X)) - y).max() <= 1e-2 * np.ptp(y)


def test_a_refit_keeping_the_hyperparameters_keeps_the_conditioning_nugget(fits):
    X, y, _, _, conditioned = fits
    again = conditioned.refit(X[:-5], y[:-5], keep_hyperparameters=True)
    assert again.nugget_[0] == pytest.approx(conditioned.nugget_[0], rel=1e-12)
    assert again.theta_ == conditioned.theta_
