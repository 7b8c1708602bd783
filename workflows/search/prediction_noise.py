"""A diagnostic: deterministic pseudo-noise of a given relative size on every surface prediction.

Two BLAS libraries (or two evaluation orders of the same sums) give predictions that differ in their
last bits, about 1e-11 relative on the police surfaces (docs/search.md). Whether a search's optimum
depends on those bits is measured by multiplying every prediction (and every gradient) by
``1 + a h``, ``h`` in [-1, 1) a hash of the design's bits and the output's column (the GLSL
``fract(sin(.) 43758.5453)`` hash): it changes with any change of the design, as round-off does.

``ROTORSTUDY_PREDICTION_NOISE`` (environment, a float ``a``; unset or 0: none) switches it on for
the search problems of :mod:`workflows.search.surface_problem`. It is a test and measurement hook,
not a study option."""

from __future__ import annotations

import os

import numpy as np

ENV = "ROTORSTUDY_PREDICTION_NOISE"


def noise_level() -> float:
    """The relative size ``a`` from :data:`ENV` (0 when unset)."""
    text = os.environ.get(ENV, "").strip()
    return float(text) if text else 0.0


def pseudo_noise(X: np.ndarray, k: int, salt: float = 0.0) -> np.ndarray:
    """``h`` (n, k) in [-1, 1): a deterministic hash of the rows of ``X`` (n, d) and of the column."""
    X = np.atleast_2d(np.asarray(X, dtype=float))
    weights = np.sqrt(np.arange(2, X.shape[1] + 2, dtype=float)) * 12.9898
    base = X @ weights + salt
    column = 78.233 * np.arange(1, k + 1, dtype=float)
    h = np.sin(base[:, None] * 1e3 + column[None, :]) * 43758.5453
    return 2.0 * (h - np.floor(h)) - 1.0


def perturbed(values: np.ndarray, X: np.ndarray, level: float, salt: float = 0.0) -> np.ndarray:
    """``values`` (n, k, ...) times ``1 + level h`` (one ``h`` per design and column)."""
    if level == 0.0:
        return values
    h = pseudo_noise(X, values.shape[1], salt)
    return values * (1.0 + level * h).reshape(h.shape + (1,) * (values.ndim - 2))
