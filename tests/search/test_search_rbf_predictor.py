"""The numpy RBF evaluation (surrogates.rbf_predictor) is scipy's RBFInterpolator to the bit: the same
predictions, every bit equal, for the kernels it takes over, one and several outputs, batches below and
above scipy's memory chunk, duplicate and training designs (distance 0), at the police size (650
points in 14 dimensions); other set-ups are left to scipy itself."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import RBFInterpolator

from surrogates import rbf_predictor
from surrogates.rbf import RBFSurface


def _data(n: int, d: int, seed: int, outputs: int = 1):
    rng = np.random.default_rng(seed)
    y = rng.random((n, d))
    w = rng.normal(size=(d, outputs))
    values = np.sin(3.0 * y @ w) + (y**2).sum(axis=1, keepdims=True)
    return y, values[:, 0] if outputs == 1 else values, rng


@pytest.mark.parametrize(("kernel", "degree"), [("linear", -1), ("linear", 0), ("linear", 1), ("cubic", 1),
                                               ("thin_plate_spline", 1)])
def test_predictions_equal_scipys_to_the_bit(kernel, degree):
    assert set(rbf_predictor.EXACT_KERNELS) == {"linear", "cubic", "thin_plate_spline"}  # all tested here
    y, v, rng = _data(120, 5, seed=3)
    model = RBFInterpolator(y, v, kernel=kernel, degree=degree)
    assert rbf_predictor.exact(model)
    x = np.vstack([rng.random((37, 5)), y[:3], 1.7 * rng.random((4, 5)) - 0.3])  # training designs: r = 0
    ours, scipys = rbf_predictor.predict(model, x), model(x)
    assert np.ptp(scipys) > 0.1
    assert ours.shape == scipys.shape and np.array_equal(ours, scipys)


def test_police_size_several_outputs_and_chunks_equal_scipys():
    """650 x 14 data, cubic with a linear tail (the police RBF surfaces); 2 outputs; a batch of 2000
    designs is evaluated in two chunks by scipy (budget 1e6 floats / 665 columns)."""
    y, v, rng = _data(650, 14, seed=5, outputs=2)
    model = RBFInterpolator(y, v, kernel="cubic", degree=1)
    for n in (1, 75, 300, 2000):
        x = rng.random((n, 14))
        assert np.array_equal(rbf_predictor.predict(model, x), model(x))


def test_surface_predictions_are_scipys_and_other_setups_fall_back():
    y, v, rng = _data(80, 4, seed=7)
    X = 10.0 + 5.0 * y
    surface = RBFSurface().fit(X, v)
    probe = 10.0 + 5.0 * rng.random((50, 4))
    assert np.array_equal(surface.predict(probe), surface.model_((probe - surface.lower_)
                                                                  / (surface.upper_ - surface.lower_)))
    for model in (RBFInterpolator(y, v, kernel="gaussian", epsilon=2.0),
                  RBFInterpolator(y, v, kernel="cubic", degree=2),
                  RBFInterpolator(y, v, kernel="cubic", neighbors=10)):
        assert not rbf_predictor.exact(model)
        x = rng.random((9, 4))
        assert np.array_equal(rbf_predictor.predict(model, x), model(x))
