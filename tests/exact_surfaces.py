"""Analytic 'surfaces' for the search tests: the functions themselves behind the surface-set interface
the searches read (``surfaces_``, ``predict``, ``predict_matrix``), so a test sees what a search does on
perfect surfaces."""

from __future__ import annotations

import numpy as np


class Exact:
    """One analytic surface; ``y_`` its values at the set's sample designs."""

    def __init__(self, fn, X):
        self.fn, self.y_ = fn, fn(X)

    def predict(self, X):
        return self.fn(np.atleast_2d(X))


class ExactSet:
    """Analytic surfaces by output name, on ``n_dim`` variables in [0, 1]."""

    def __init__(self, n_dim: int = 2, **fns):
        X = np.random.default_rng(0).random((64, n_dim))
        self.surfaces_ = {k: Exact(fn, X) for k, fn in fns.items()}

    def predict_matrix(self, X, names):
        return np.column_stack([self.surfaces_[n].predict(X) for n in names])
