"""The refit's duplicate-design scan (issue 16, session 9): :func:`workflows.steps.refit.distinct_designs`
finds near duplicates by one sort (1.95 s of profiled CPU in 54 police refits before); the reference is
the scan of every earlier kept design per design that it replaced, written out here.
"""

import numpy as np

from workflows.steps.refit import distinct_designs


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
