"""Refitted surfaces made when first read, and the refit's duplicate-design scan (issue 16, session 9).

A search reads a few surfaces of each refitted set (police: 3 of 8); :meth:`SurfaceSet.refit` now
refits each surface when it is first read (:class:`surrogates.lazy_surfaces.LazySurfaces`). The
reference is the eager refit, written out here (each surface's own ``refit`` on the same data, a
refitted set's surfaces refitted again in turn): what is read must equal it to the bit, and what is
never read must never be refitted. :func:`workflows.steps.refit.distinct_designs` finds near
duplicates by one sort: against the scan of every earlier kept design it replaced (written out here).
"""

import pickle

import numpy as np

from surrogates.lazy_surfaces import LazySurfaces
from surrogates.surface_set import SurfaceSet
from workflows.steps.refit import distinct_designs


def _data(n, seed):
    rng = np.random.default_rng(seed)
    lower, upper = np.array([0.0, -3.0, 100.0]), np.array([4.0, 3.0, 104.0])
    X = lower + rng.random((n, 3)) * (upper - lower)
    u = (X - lower) / (upper - lower)
    Y = {"a": 10 + np.sin(3 * u[:, 0]) * np.cos(2 * u[:, 1]) + u[:, 2] ** 2,
         "b": 5 + (u**2).sum(1) + 0.3 * u[:, 0] * u[:, 2],
         "c": np.exp(u[:, 1]) - u[:, 0]}
    return X, Y, lower, upper


def _fitted():
    X, Y, lower, upper = _data(50, 3)
    one_start = {"n_start": 1}
    s = SurfaceSet(methods={"a": "kriging", "b": "kpls", "c": "rbf"},
                   options={"kriging": one_start, "kpls": one_start}, lower=lower, upper=upper)
    return s.fit(X, Y), X, Y


def _grown(X, Y, k, seed):
    X2, Y2, _, _ = _data(k, seed)
    return np.vstack([X, X2]), {n: np.concatenate([Y[n], Y2[n]]) for n in Y}


def test_a_surface_read_is_the_eager_refit_and_an_unread_one_is_never_refitted():
    base, X, Y = _fitted()
    X1, Y1 = _grown(X, Y, 4, 7)
    floors = {"a": 1e-6}
    lazy = base.refit(X1, Y1, min_nugget=floors)
    assert isinstance(lazy.surfaces_, LazySurfaces) and lazy.surfaces_.existing() == ()
    assert set(lazy.nugget_floors(1e-5)) == {"a"} and lazy.surfaces_.existing() == ()  # no refit for it
    probe = _data(30, 11)[0]
    eager_a = base.surfaces_["a"].refit(X1, Y1["a"], keep_hyperparameters=True, min_nugget=1e-6)
    np.testing.assert_array_equal(lazy.predict_matrix(probe, ["a"])[:, 0], eager_a.predict(probe))
    assert lazy.surfaces_.existing() == ("a",)
    assert lazy.surfaces_["a"].hyperparameters() == eager_a.hyperparameters()
    # a set refitted from the lazy one: its "b" applies both refits in turn, "b" of the middle set unread
    X2, Y2 = _grown(X1, Y1, 3, 8)
    again = lazy.refit(X2, Y2)
    eager_b = base.surfaces_["b"].refit(X1, Y1["b"], keep_hyperparameters=True, min_nugget=None).refit(
        X2, Y2["b"], keep_hyperparameters=True, min_nugget=None)
    np.testing.assert_array_equal(again.surfaces_["b"].predict(probe), eager_b.predict(probe))
    assert lazy.surfaces_.existing() == ("a",) and again.surfaces_.existing() == ("b",)
    # every output, read all at once, equals its eager chain of two refits
    eager = {n: base.surfaces_[n].refit(X1, Y1[n], keep_hyperparameters=True, min_nugget=floors.get(n))
             .refit(X2, Y2[n], keep_hyperparameters=True, min_nugget=None) for n in "abc"}
    everything = again.predict(probe)
    for n in "abc":
        np.testing.assert_array_equal(everything[n], eager[n].predict(probe))


def test_pickling_and_added_surfaces():
    base, X, Y = _fitted()
    X1, Y1 = _grown(X, Y, 4, 9)
    lazy = base.refit(X1, Y1)
    lazy.add("feasible", base.surfaces_["c"])
    assert list(lazy.surfaces_) == ["a", "b", "c", "feasible"] and "feasible" in lazy.surfaces_
    assert lazy.surfaces_["feasible"] is base.surfaces_["c"]
    copy = pickle.loads(pickle.dumps(lazy.surfaces_))
    assert isinstance(copy, dict) and list(copy) == ["a", "b", "c", "feasible"]
    probe = _data(10, 12)[0]
    for n in "abc":
        np.testing.assert_array_equal(copy[n].predict(probe), lazy.surfaces_[n].predict(probe))
    # a refit of a set with an added surface refits only the set's outputs (as the eager refit did)
    assert list(lazy.refit(X1, Y1).surfaces_) == ["a", "b", "c"]


def _scan(X, lower, upper, tol=1e-9):
    """The replaced scan: keep a design unless an earlier kept one is within tol in every coordinate."""
    U = (np.asarray(X, dtype=float) - lower) / (upper - lower)
    keep = []
    for i, u in enumerate(U):
        if not keep or np.min(np.max(np.abs(U[keep] - u), axis=1)) > tol:
            keep.append(i)
    return np.array(keep, dtype=int)


def test_distinct_designs_equals_the_scan_on_near_duplicates_and_chains():
    rng = np.random.default_rng(5)
    lower, upper = np.zeros(4), np.array([1.0, 2.0, 4.0, 8.0])
    for trial in range(40):
        U = rng.random((rng.integers(2, 120), 4))
        k = len(U)
        picks = rng.integers(0, k, size=rng.integers(1, 15))
        offsets = rng.choice([0.0, 3e-10, 9e-10, 1e-9, 1.1e-9, 2e-9, 5e-9], size=(len(picks), 4))
        signs = rng.choice([-1.0, 1.0], size=offsets.shape)
        near = U[picks] + signs * offsets
        # a chain: a, a + 0.6 tol, a + 1.2 tol in the first coordinate (the third is kept iff the second
        # was dropped)
        chain = U[:1] + np.outer([0.0, 6e-10, 1.2e-9], [1, 0, 0, 0])
        U = rng.permutation(np.vstack([U, near, chain]))
        X = lower + U * (upper - lower)
        np.testing.assert_array_equal(distinct_designs(X, lower, upper), _scan(X, lower, upper),
                                      err_msg=f"trial {trial}")
    assert distinct_designs(np.zeros((0, 4)), lower, upper).size == 0
    assert distinct_designs(np.ones((1, 4)), lower, upper).tolist() == [0]
    # a design repeated exactly, and one 2e-10 away in every coordinate: both dropped
    X = np.array([[0.5, 1.0, 2.0, 4.0], [0.5, 1.0, 2.0, 4.0], [0.5 + 2e-10, 1.0, 2.0, 4.0], [0.1, 1, 1, 1]])
    assert distinct_designs(X, lower, upper).tolist() == [0, 3]
