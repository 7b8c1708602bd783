"""The fast surface means used for Sobol' samples reproduce the surfaces' own predictions (scipy's RBF
interpolant; Kriging / KPLS surfaces predict by batch themselves, tests/search/
test_search_kriging_predictor.py) to round-off; other kinds are evaluated by their own predict and
named."""

from __future__ import annotations

import numpy as np

from surrogates.batch_predict import BatchPredictor
from surrogates.surface_set import SurfaceSet


def test_fast_means_match_the_surfaces_and_others_fall_back_by_name():
    d = 5
    rng = np.random.default_rng(4)
    lower, upper = np.full(d, -2.0), np.full(d, 3.0)
    X = lower + rng.random((80, d)) * (upper - lower)
    y = np.sin(X[:, 0]) + X[:, 1] ** 2 + X[:, 2] * X[:, 3]
    methods = {"rbf": "rbf", "tps": "rbf", "krg": "kriging", "kpls": "kpls", "matern": "kriging"}
    surfaces = SurfaceSet(methods=methods, lower=lower, upper=upper,
                          options={"rbf": {}, "kriging": {"n_start": 1}, "kpls": {"n_start": 1}})
    surfaces.fit(X, {k: y for k in methods})
    surfaces.surfaces_["tps"] = type(surfaces.surfaces_["rbf"])(kernel="thin_plate_spline", lower=lower,
                                                                upper=upper).fit(X, y)
    matern = type(surfaces.surfaces_["krg"])(corr="matern52", n_start=1, lower=lower, upper=upper)
    surfaces.surfaces_["matern"] = matern.fit(X, y)
    predict = BatchPredictor(surfaces, lower, upper, chunk=97)
    assert predict.slow == ("matern",)
    P = lower + rng.random((500, d)) * (upper - lower)
    fast = predict(P)
    for name, surface in surfaces.surfaces_.items():
        # chunk by chunk as the batch predictor: SMT's matern52 mean varies with the batch (~1e-6)
        exact = np.concatenate([np.ravel(surface.predict(P[i : i + 97])) for i in range(0, 500, 97)])
        np.testing.assert_allclose(fast[name], exact, rtol=0, atol=1e-9 * np.ptp(exact), err_msg=name)


def test_round_off_rule_accepts_only_what_the_surface_itself_cannot_resolve():
    from surrogates.batch_predict import agrees

    assert agrees(1e-9, 0.0, 1.0)                 # exact to 1e-8 of the spread
    assert not agrees(1e-6, 0.0, 1.0)             # a well-conditioned surface: 1e-6 is a wrong mean
    assert agrees(1e-6, 1e-6, 1.0)                # within twice the surface's own round-off
    assert not agrees(3e-6, 1e-6, 1.0)
    assert not agrees(2e-3, 5e-3, 1.0)            # never beyond 1e-3 of the spread
