"""A set's refit computes SMT's training distances once for its Kriging / KPLS surfaces on the same
designs (issue 16, :mod:`surrogates.kriging_distances`); the reference is each surface refitted on its
own, outside the block, through SMT's own ``_compute_training_distances``: every model must be the
same to the bit (correlation factor, GLS weights, predictions), with SMT's own method back in place."""

import pickle
import warnings

import numpy as np
import pytest

from surrogates.kriging import KrigingSurface
from surrogates.kriging_distances import REPEATED, distances_of, shared_distances
from surrogates.surface_set import SurfaceSet

LOWER, UPPER = np.zeros(4), np.array([1.0, 2.0, 3.0, 4.0])


def data(n: int, seed: int = 3):
    rng = np.random.default_rng(seed)
    X = LOWER + rng.random((n, 4)) * (UPPER - LOWER)
    u = X / UPPER
    Y = {"a": np.sin(3 * u[:, 0]) + u[:, 1] ** 2, "b": u[:, 2] * u[:, 3] + np.cos(u[:, 0]),
         "c": np.exp(-u[:, 1]) + u[:, 3], "d": u.sum(axis=1)}
    return X, Y


@pytest.fixture(scope="module")
def fitted() -> SurfaceSet:
    X, Y = data(30)
    methods = {"a": "kriging", "b": "kpls", "c": "kpls", "d": "rbf"}
    options = {"kriging": {"n_start": 1}, "kpls": {"n_start": 1, "n_comp": 2}, "rbf": {}}
    return SurfaceSet(methods=methods, options=options, lower=LOWER, upper=UPPER).fit(X, Y)


def same_models(a: KrigingSurface, b: KrigingSurface) -> None:
    for ma, mb in zip(a.models_, b.models_, strict=True):
        for key in ("C", "gamma", "beta", "sigma2"):
            np.testing.assert_array_equal(np.asarray(ma.optimal_par[key]), np.asarray(mb.optimal_par[key]))
        np.testing.assert_array_equal(ma.D, mb.D)
        np.testing.assert_array_equal(ma.ij, mb.ij)
        assert "_compute_training_distances" not in vars(mb)   # SMT's own method again
        pickle.loads(pickle.dumps(mb))


@pytest.mark.parametrize("added", [0, 5])
def test_set_refit_equals_each_surface_refitted_alone(fitted, added):
    X, Y = data(30 + added)
    refitted = fitted.refit(X, Y)
    probe = data(200, seed=9)[0]
    for name, surface in fitted.surfaces_.items():
        alone = surface.refit(X, Y[name])    # outside any block: SMT's own distances
        np.testing.assert_array_equal(refitted.surfaces_[name].predict(probe), alone.predict(probe))
        if isinstance(alone, KrigingSurface):
            same_models(alone, refitted.surfaces_[name])


def test_hyperparameter_search_in_a_block_equals_the_one_outside():
    X, Y = data(25)
    alone = KrigingSurface(kind="KPLS", n_comp=2, n_start=2, lower=LOWER, upper=UPPER).fit(X, Y["b"])
    X2, Y2 = data(25, seed=4)       # other designs of the same shape: the cache must not hand X's over
    other = KrigingSurface(kind="KRG", n_start=1, lower=LOWER, upper=UPPER).fit(X2, Y2["a"])
    with shared_distances():
        KrigingSurface(kind="KRG", n_start=1, lower=LOWER, upper=UPPER).fit(X, Y["a"])  # fills it
        inside = KrigingSurface(kind="KPLS", n_comp=2, n_start=2, lower=LOWER, upper=UPPER).fit(X, Y["b"])
        other_inside = KrigingSurface(kind="KRG", n_start=1, lower=LOWER, upper=UPPER).fit(X2, Y2["a"])
    same_models(alone, inside)
    same_models(other, other_inside)


def test_shared_arrays_are_read_only_and_a_repeated_design_still_warns():
    X, Y = data(12)
    X[5] = X[2]
    model = KrigingSurface(kind="KRG", hyper_opt="NoOp", theta0=[0.5] * 4, nugget=1e-6,
                           lower=LOWER, upper=UPPER)._model([0.5] * 4, "NoOp", 1e-6)
    model.set_training_values(X / UPPER, Y["a"])
    with shared_distances(), distances_of(model), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model.train()
    assert any(REPEATED in str(w.message) for w in caught)
    assert not model.ij.flags.writeable
    with pytest.raises(ValueError):
        model.ij[0, 0] = 1          # an in-place write would raise, not change the next model
