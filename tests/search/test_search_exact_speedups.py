"""Speedups of the searches' inner arithmetic that must not change a bit (issue 16, session 9).

The SAE offspring's centres (:func:`workflows.search.sae._centres`) against numpy's mean over the picks
as the search computed it before; the Kriging batch predictor's exponents with the factor 2 folded
into the training inputs against the product then doubled (the predictor before), both on the same
trained SMT models; and that predictor against SMT's own ``predict_values`` (the independent reference)."""

import numpy as np
import pytest

from surrogates.kriging import KrigingSurface
from workflows.search.sae import _centres


@pytest.mark.parametrize("lam,mu,n", [(75, 18, 14), (150, 37, 14), (300, 75, 14), (600, 150, 14),
                                      (20, 2, 3), (9, 1, 5), (64, 60, 2), (300, 75, 1)])
def test_sae_centres_equal_numpys_mean_to_the_bit(lam, mu, n):
    rng = np.random.default_rng(lam * 1000 + mu)
    for _ in range(20):
        parents = rng.random((mu, n)) * rng.choice([1e-6, 1.0, 1e3])
        picks = rng.integers(0, mu, size=(lam, mu))
        np.testing.assert_array_equal(_centres(parents, picks), parents[picks].mean(axis=1))


def _doubled_after(p, xs):
    """The predictor's correlations as computed before (product, then doubled)."""
    z = (xs - p.centre) * p.root
    e = z @ (p.train_twice / 2.0).T
    e *= 2.0
    e -= np.einsum("ij,ij->i", z, z)[:, None]
    e -= p.train_sq[None, :]
    np.minimum(e, 0.0, out=e)
    return np.exp(e)


@pytest.mark.parametrize("kind", ["KRG", "KPLS"])
def test_predictor_exponents_with_the_factor_folded_in_are_the_same_bits(kind):
    rng = np.random.default_rng(3)
    lower, upper = np.zeros(6), np.arange(1.0, 7.0)
    X = lower + rng.random((120, 6)) * (upper - lower)
    y = np.sin(X @ np.linspace(0.2, 1.0, 6)) + 0.1 * (X**2).sum(axis=1)
    s = KrigingSurface(kind=kind, n_start=1, max_condition=1e8, lower=lower, upper=upper).fit(X, y)
    p = s.predictors_[0]
    probe = lower + rng.random((300, 6)) * (upper - lower)
    xs = p._standard((probe - lower) / (upper - lower))
    np.testing.assert_array_equal(p._correlations(xs), _doubled_after(p, xs))
    smt = s.models_[0].predict_values((probe - lower) / (upper - lower)).ravel()
    np.testing.assert_allclose(s.predict(probe), smt, rtol=1e-10, atol=0)


def test_nested_prediction_blocks_hold_one_blas_thread_and_restore_the_count():
    from threadpoolctl import threadpool_info, threadpool_limits

    from surrogates.threads import prediction_threads

    def counts():
        return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]

    with threadpool_limits(limits=2, user_api="blas"):
        outside = counts()
        with prediction_threads():
            assert all(n == 1 for n in counts())
            with prediction_threads():
                assert all(n == 1 for n in counts())
            assert all(n == 1 for n in counts())  # the inner block left the outer one's setting
        assert counts() == outside
