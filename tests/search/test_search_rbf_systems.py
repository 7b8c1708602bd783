"""RBF fits sharing one LU factorisation (surrogates.rbf_systems) are scipy's RBFInterpolator to the
bit: coefficients, attributes and predictions of every output of a set refitted together equal those
of each output fitted alone by scipy, at the police size (650 x 14, cubic with a linear tail), for
several-column outputs and other options, and fits on other designs are not confused with them."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import RBFInterpolator

from surrogates import rbf_systems
from surrogates.rbf_systems import interpolator, shared_rbf_systems
from surrogates.surface_set import SurfaceSet
from surrogates.threads import training_threads


def _same(a: RBFInterpolator, b: RBFInterpolator, x: np.ndarray) -> None:
    for name in ("y", "d", "smoothing", "powers", "_shift", "_scale", "_coeffs"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.kernel, a.epsilon, a.d_shape, a.neighbors) == (b.kernel, b.epsilon, b.d_shape, b.neighbors)
    assert np.array_equal(a(x), b(x))


def test_shared_factorisation_equals_scipy_at_the_police_size():
    rng = np.random.default_rng(8)
    y = rng.random((650, 14))
    other = rng.random((650, 14))
    values = [np.sin(y @ rng.normal(size=14)) * 100.0 + k for k in range(4)]
    two = np.column_stack([values[0], values[1] ** 2])
    x = rng.random((40, 14))
    with training_threads():
        alone = [RBFInterpolator(y, v, kernel="cubic", degree=1) for v in values]
        alone_two = RBFInterpolator(y, two, kernel="cubic", degree=1)
        alone_other = RBFInterpolator(other, values[2], kernel="cubic", degree=1)
        alone_tps = RBFInterpolator(y, values[3], kernel="thin_plate_spline", smoothing=1e-3)
        with shared_rbf_systems():
            shared = [interpolator(y, v, kernel="cubic", epsilon=1.0, degree=1, smoothing=0.0)
                      for v in values]
            shared_two = interpolator(y, two, kernel="cubic", epsilon=1.0, degree=1, smoothing=0.0)
            shared_other = [interpolator(other, v, kernel="cubic", epsilon=1.0, degree=1, smoothing=0.0)
                            for v in (values[0], values[2])]
            shared_tps = [interpolator(y, v, kernel="thin_plate_spline", epsilon=1.0, degree=1,
                                       smoothing=1e-3) for v in (values[0], values[3])]
    for a, b in zip(shared, alone, strict=True):
        _same(a, b, x)
    _same(shared_two, alone_two, x)
    _same(shared_other[1], alone_other, x)
    _same(shared_tps[1], alone_tps, x)


def test_set_refit_equals_each_surface_refitted_alone(monkeypatch):
    rng = np.random.default_rng(9)
    lower, upper = np.zeros(5), np.arange(1.0, 6.0)
    X = lower + rng.random((90, 5)) * (upper - lower)
    Y = {name: np.cos(X @ rng.normal(size=5)) + k for k, name in enumerate("abc")}
    surfaces = SurfaceSet(methods={n: "rbf" for n in Y}, lower=lower, upper=upper).fit(X, Y)
    X2 = np.vstack([X, lower + rng.random((4, 5)) * (upper - lower)])
    Y2 = {n: np.append(v, rng.random(4)) for n, v in Y.items()}
    solves = []
    original = rbf_systems._solved
    monkeypatch.setattr(rbf_systems, "_solved", lambda system, d: solves.append(1) or original(system, d))
    together = surfaces.refit(X2, Y2)
    assert len(solves) == 2  # the first output fitted by scipy, the two others with its factors
    probe = lower + rng.random((50, 5)) * (upper - lower)
    for name, surface in surfaces.surfaces_.items():
        alone = surface.refit(X2, Y2[name])
        _same(together.surfaces_[name].model_, alone.model_, (probe - lower) / (upper - lower))
