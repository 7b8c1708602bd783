"""Kriging leave-one-out in closed form (Dubrule 1983) against brute-force refits.

The reference refits SMT's KRG on the other n - 1 points with the hyper-parameters fixed
(``hyper_opt='NoOp'``) and predicts the point left out. SMT standardises its inputs by the training
data's mean and standard deviation, which move when a point is left out; the refit's correlation
parameters are rescaled by the ratio of the standard deviations so that it is the same correlation
function in design space (a KPLS model enters as the KRG of its equivalent per-variable parameters
``theta*_l = sum_k theta_k w_lk^2``, Bouhlel et al. 2016). Independent of the closed form's algebra:
each reference value is a separate SMT fit on n - 1 points.
"""

import numpy as np
import pytest
from smt.surrogate_models import KRG

from surrogates.kriging import KrigingSurface


def _data(n=40, seed=5):
    rng = np.random.default_rng(seed)
    lower, upper = np.array([0.0, -3.0, 100.0, 10.0]), np.array([4.0, 3.0, 104.0, 30.0])
    X = lower + rng.random((n, 4)) * (upper - lower)
    y = 10 + np.sin(X[:, 0]) * np.cos(0.5 * X[:, 1]) + 0.1 * (X[:, 2] - 102) ** 2 + 0.01 * X[:, 3]
    return X, y, lower, upper


def _brute_force(surface: KrigingSurface, power: float) -> np.ndarray:
    """LOO by n refits of SMT KRG with the correlation function of ``surface`` fixed (module docstring);
    ``power``: 2 for the squared exponential, 1 for the absolute exponential."""
    model = surface.models_[0]
    d = surface.X_unit_.shape[1]
    theta = np.asarray(model._componentwise_distance(np.eye(d)), dtype=float) @ np.ravel(model.optimal_theta)
    scale = np.ravel(model.X_scale)
    u, y = surface.X_unit_, surface.y_
    out = np.empty(len(y))
    for i in range(len(y)):
        keep = np.arange(len(y)) != i
        ratio = u[keep].std(axis=0, ddof=1) / scale
        refit = KRG(theta0=list(theta * ratio**power), hyper_opt="NoOp", corr=model.options["corr"],
                    poly=model.options["poly"], nugget=surface.nugget_[0], print_global=False,
                    theta_bounds=[1e-12, 1e12])
        refit.set_training_values(u[keep], y[keep])
        refit.train()
        out[i] = refit.predict_values(u[i : i + 1])[0, 0]
    return out


@pytest.mark.parametrize(
    "options, power",
    [
        ({}, 2),  # correlation parameters searched (COBYLA)
        ({"poly": "linear", "nugget": 1e-8, "hyper_opt": "NoOp", "theta0": [0.5, 2.0, 0.1, 1.0]}, 2),
        ({"corr": "abs_exp", "hyper_opt": "NoOp", "theta0": [0.3, 0.3, 1.0, 0.05]}, 1),
        ({"kind": "KPLS", "n_comp": 2, "hyper_opt": "NoOp", "theta0": [0.4, 1.5]}, 2),
    ],
)
def test_closed_form_loo_equals_brute_force_refits(options, power):
    X, y, lower, upper = _data()
    surface = KrigingSurface(lower=lower, upper=upper, **options).fit(X, y)
    loo = surface.loo_predictions()
    reference = _brute_force(surface, power)
    assert np.all(np.isfinite(loo))
    assert np.abs(loo - y).max() > 1e-4 * np.ptp(y)  # a real leave-one-out, not the interpolant
    np.testing.assert_allclose(loo, reference, rtol=0, atol=1e-8 * np.ptp(y))


def test_closed_form_loo_every_point_whatever_max_points_and_per_column():
    """No refits, so ``max_points`` does not thin it; a 2-column fit gives each column's own LOO."""
    X, y, lower, upper = _data()
    Y = np.column_stack([y, np.cos(X[:, 0]) * X[:, 3]])
    fixed = {"hyper_opt": "NoOp", "theta0": [0.5, 0.5, 1.0, 0.2]}
    both = KrigingSurface(lower=lower, upper=upper, **fixed).fit(X, Y)
    loo = both.loo_predictions(max_points=3)
    assert loo.shape == Y.shape and np.all(np.isfinite(loo))
    second = KrigingSurface(lower=lower, upper=upper, **fixed).fit(X, Y[:, 1])
    np.testing.assert_allclose(loo[:, 1], second.loo_predictions(), rtol=1e-12)
