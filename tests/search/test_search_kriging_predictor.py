"""The batch Kriging / KPLS predictor (surrogates.kriging_predictor) is SMT's predictor: the surface's
predictions and gradients equal SMT's ``predict_values`` and ``predict_derivatives`` of the same trained
model on random data to 1e-10 relative (the two evaluation orders of the same sums) for conditioned
surfaces (``max_condition`` 1e8, as the shipped studies), and within SMT's own round-off (its
one-design against its batch predictions) for an ill-conditioned one."""

from __future__ import annotations

import numpy as np
import pytest

from surrogates.kriging import KrigingSurface


def _data(d: int, n: int, seed: int):
    rng = np.random.default_rng(seed)
    lower, upper = -1.0 - rng.random(d), 1.0 + 3.0 * rng.random(d)
    X = lower + rng.random((n, d)) * (upper - lower)
    u = (X - lower) / (upper - lower)
    y = 300.0 + 40.0 * np.sin(3.0 * u[:, 0]) + 15.0 * u[:, 1] ** 2 + 8.0 * u[:, 2] * u[:, -1] + u.sum(axis=1)
    probe = lower + rng.random((257, d)) * (upper - lower)
    return X, y, lower, upper, probe


def _relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize(
    ("kind", "poly", "d"), [("KRG", "constant", 5), ("KRG", "linear", 4), ("KPLS", "constant", 8),
                            ("KPLS", "linear", 6)]
)
def test_batch_predictions_and_gradients_are_smts(kind, poly, d):
    X, y, lower, upper, probe = _data(d, 90, seed=d)
    surface = KrigingSurface(kind=kind, poly=poly, n_start=2, max_condition=1e8, lower=lower,
                             upper=upper).fit(X, y)
    assert surface.predictors_[0] is not None  # squared-exponential: the batch predictor is used
    model = surface.models_[0]
    u = (probe - lower) / (upper - lower)
    smt = model.predict_values(u).ravel()
    assert np.ptp(smt) > 1.0  # not a flat surface
    assert _relative(surface.predict(probe), smt) <= 1e-10
    # one design at a time and the whole batch: the same predictor
    single = np.array([surface.predict(probe[i : i + 1])[0] for i in range(5)])
    assert _relative(single, smt[:5]) <= 1e-10
    du = np.column_stack([model.predict_derivatives(u, k).ravel() for k in range(d)])
    gradient = surface.predict_gradient(probe)
    assert np.abs(du).max() > 1.0
    assert _relative(gradient * (upper - lower), du) <= 1e-10


def test_gradient_is_the_derivative_of_the_prediction():
    """Independent of SMT's derivative: central differences of the predictions (step 1e-5 of the
    box, truncation error ~1e-10 of a smooth mean)."""
    X, y, lower, upper, probe = _data(3, 60, seed=11)
    surface = KrigingSurface(kind="KRG", n_start=2, max_condition=1e8, lower=lower, upper=upper).fit(X, y)
    h = 1e-5 * (upper - lower)
    x = probe[:7]
    fd = np.column_stack([
        (surface.predict(x + h[k] * np.eye(3)[k]) - surface.predict(x - h[k] * np.eye(3)[k])) / (2 * h[k])
        for k in range(3)
    ])
    np.testing.assert_allclose(surface.predict_gradient(x), fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())


def test_multi_output_and_reloaded_surfaces_use_the_same_predictor():
    from surrogates.surface import Surface

    X, y, lower, upper, probe = _data(4, 70, seed=3)
    Y = np.column_stack([y, 2.0 * y - X[:, 1]])
    surface = KrigingSurface(kind="KPLS", n_comp=2, n_start=2, max_condition=1e8, lower=lower,
                             upper=upper).fit(X, Y)
    u = (probe - lower) / (upper - lower)
    smt = np.column_stack([m.predict_values(u).ravel() for m in surface.models_])
    assert surface.predict(probe).shape == (257, 2)
    assert _relative(surface.predict(probe), smt) <= 1e-10
    again: Surface = KrigingSurface.from_data(surface.to_data())
    assert np.array_equal(again.predict(probe), surface.predict(probe))


def test_other_correlations_are_predicted_by_smt():
    X, y, lower, upper, probe = _data(3, 50, seed=5)
    surface = KrigingSurface(corr="matern52", n_start=1, lower=lower, upper=upper).fit(X, y)
    assert surface.predictors_ == [None]
    u = (probe - lower) / (upper - lower)
    assert np.array_equal(surface.predict(probe), surface.models_[0].predict_values(u).ravel())


def test_ill_conditioned_surface_agrees_within_smts_own_round_off():
    """Unconditioned (condition number ~1e13, weights gamma ~1e7 that cancel): SMT's predictions of one
    design at a time and of the batch differ at ~1e-9; the batch predictor stays within that."""
    from surrogates.kriging import correlation_condition

    X, y, lower, upper, probe = _data(5, 90, seed=5)
    surface = KrigingSurface(kind="KRG", n_start=2, lower=lower, upper=upper).fit(X, y)
    model = surface.models_[0]
    assert correlation_condition(model) > 1e11  # the case is ill-conditioned
    u = (probe - lower) / (upper - lower)
    batch = model.predict_values(u).ravel()
    single = np.array([model.predict_values(u[i : i + 1])[0, 0] for i in range(len(u))])
    own = np.max(np.abs(single - batch))
    bound = max(2.0 * own, 1e-9 * np.abs(batch).max())  # ~1e-9 relative here (SMT's own, machine-dependent)
    assert np.max(np.abs(surface.predict(probe) - batch)) <= bound
