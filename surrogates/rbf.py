"""Radial-basis-function interpolation response surface (the thesis' RSM, section 7.5.1).

A thin estimator around :class:`scipy.interpolate.RBFInterpolator` with scikit-learn conventions
(keyword constructor arguments, ``fit`` returns ``self``, learned attributes end in ``_``). Inputs are
scaled to the unit cube (:mod:`surrogates.scaling`). The leave-one-out residuals of the interpolant
come in closed form (Rippa, "An algorithm for selecting a good value for the parameter c in radial
basis function interpolation", Adv. Comput. Math. 11, 1999): with the augmented interpolation system
``A [w; c] = [y; 0]`` the residual at a left-out point ``i`` is ``w_i / (A^-1)_ii``.
"""

from __future__ import annotations

from itertools import combinations_with_replacement

import numpy as np
from scipy.spatial.distance import cdist

from surrogates import rbf_predictor
from surrogates.rbf_gradient import gradient_available, rbf_gradient
from surrogates.rbf_systems import interpolator
from surrogates.scaling import to_unit
from surrogates.surface import Surface
from surrogates.threads import training_threads
from surrogates.validation import loo_by_refit

#: kernels of scipy's RBFInterpolator, as functions of r = epsilon * distance (scipy's definitions)
KERNELS = {
    "linear": lambda r: -r,
    "thin_plate_spline": lambda r: np.where(r > 0, r**2 * np.log(np.where(r > 0, r, 1.0)), 0.0),
    "cubic": lambda r: r**3,
    "quintic": lambda r: -(r**5),
    "multiquadric": lambda r: -np.sqrt(r**2 + 1.0),
    "inverse_multiquadric": lambda r: 1.0 / np.sqrt(r**2 + 1.0),
    "inverse_quadratic": lambda r: 1.0 / (r**2 + 1.0),
    "gaussian": lambda r: np.exp(-(r**2)),
}
#: kernels whose shape does not depend on epsilon (scipy then ignores it)
SCALE_INVARIANT = {"linear", "thin_plate_spline", "cubic", "quintic"}


def _monomials(u: np.ndarray, degree: int) -> np.ndarray:
    """All monomials of the columns of ``u`` up to total ``degree`` (none when degree < 0)."""
    n, d = u.shape
    cols = [np.ones(n)] if degree >= 0 else []
    for k in range(1, degree + 1):
        for combo in combinations_with_replacement(range(d), k):
            cols.append(np.prod(u[:, combo], axis=1))
    return np.column_stack(cols) if cols else np.zeros((n, 0))


class RBFSurface(Surface):
    """RBF interpolation of one or several outputs over scaled inputs.

    ``kernel``: one of :data:`KERNELS` (default ``cubic``, with a linear tail ``degree=1``);
    ``epsilon``: shape parameter for the non-scale-invariant kernels (gaussian, multiquadric, ...),
    applied in unit-cube coordinates; ``smoothing``: 0 interpolates; ``lower``/``upper``: the scaling
    box (default: the training data's range)."""

    def __init__(
        self,
        *,
        kernel: str = "cubic",
        epsilon: float | None = None,
        degree: int = 1,
        smoothing: float = 0.0,
        lower: np.ndarray | None = None,
        upper: np.ndarray | None = None,
    ) -> None:
        self.kernel = kernel
        self.epsilon = epsilon
        self.degree = degree
        self.smoothing = smoothing
        self.lower = lower
        self.upper = upper

    def _epsilon(self) -> float:
        if self.epsilon is not None:
            return float(self.epsilon)
        if self.kernel in SCALE_INVARIANT:
            return 1.0
        raise ValueError(f"kernel {self.kernel!r} needs a shape parameter epsilon")

    def fit(self, X: np.ndarray, y: np.ndarray) -> RBFSurface:
        """Fit on designs ``X`` (n, d) in design units and outputs ``y`` (n,) or (n, m)."""
        if self.kernel not in KERNELS:
            raise ValueError(f"kernel must be one of {sorted(KERNELS)}, got {self.kernel!r}")
        y = self._set_training_data(X, y)[1]
        self.warnings_ = [None] * (1 if y.ndim == 1 else y.shape[1])
        self._build()
        return self

    def _build(self) -> None:
        with training_threads():  # the same computation wherever it runs (surrogates.threads)
            self._interpolate()

    def _interpolate(self) -> None:
        self.model_ = interpolator(  # scipy's RBFInterpolator (surrogates.rbf_systems)
            self.X_unit_, self.y_, kernel=self.kernel, epsilon=self._epsilon(), degree=self.degree,
            smoothing=self.smoothing,
        )

    def hyperparameters(self) -> dict:
        """None are learned: the kernel, shape parameter and smoothing are options."""
        return {}

    def refit(
        self, X, y, *, keep_hyperparameters: bool = True, min_nugget: float | None = None
    ) -> RBFSurface:
        """The same options fitted on ``X``, ``y`` (an RBF learns no hyper-parameter and has no nugget)."""
        return type(self)(**self.get_params()).fit(X, y)

    def predict(self, X: np.ndarray) -> np.ndarray:
        """Predicted outputs at designs ``X`` (n, d): shape (n,) or (n, m) like the training ``y``
        (scipy's interpolant, evaluated by :mod:`surrogates.rbf_predictor`: the same to the bit)."""
        u = to_unit(X, self.lower_, self.upper_)
        return rbf_predictor.predict(self.model_, u)

    @property
    def predicts_without_gil(self) -> bool:
        """Whether ``predict`` is numpy and cdist arithmetic only (:mod:`surrogates.rbf_predictor`),
        worth a thread of its own beside another surface (:mod:`surrogates.parallel_predict`)."""
        return rbf_predictor.exact(self.model_)

    @property
    def gradient_available(self) -> bool:
        """A single-output interpolant without neighbour restriction (:mod:`surrogates.rbf_gradient`)."""
        return self.y_.ndim == 1 and gradient_available(getattr(self, "model_", None))

    def predict_gradient(self, X: np.ndarray) -> np.ndarray:
        """d prediction / d design (n, d) at designs ``X`` (n, d) (:mod:`surrogates.rbf_gradient`)."""
        if not self.gradient_available:
            raise ValueError("predict_gradient needs a single-output RBF without neighbours")
        u = to_unit(X, self.lower_, self.upper_)
        return rbf_gradient(self.model_, u) / (self.upper_ - self.lower_)

    def loo_predictions(self, *, max_points: int | None = None, seed: int = 0) -> np.ndarray:
        """Leave-one-out predictions at the training points: closed form (Rippa 1999) for ``smoothing
        == 0``, every point whatever ``max_points``; by refitting every point otherwise."""
        if self.smoothing != 0.0:
            fresh = type(self)(**{**self.get_params(), "lower": self.lower_, "upper": self.upper_})
            return loo_by_refit(fresh, self.training_X(), self.y_)
        u = self.X_unit_
        n = u.shape[0]
        a_inv = _system_inverse(self.kernel, self._epsilon(), self.degree, u)
        q = a_inv.shape[0] - n
        y2 = self.y_.reshape(n, -1)
        rhs = np.vstack([y2, np.zeros((q, y2.shape[1]))])
        w = (a_inv @ rhs)[:n]
        residual = w / np.diag(a_inv)[:n, None]
        out = y2 - residual
        return out.reshape(self.y_.shape)


_LAST_INVERSE: list[tuple[tuple[str, float, int], np.ndarray, np.ndarray]] = []


def _system_inverse(kernel: str, epsilon: float, degree: int, u: np.ndarray) -> np.ndarray:
    """The inverse of the interpolation system [[Phi, P], [P^T, 0]] (Rippa 1999's LOO). The outputs of a
    surface set fitted on the same designs with the same kernel share it: the last one is kept and
    reused when kernel, epsilon, degree and the (unit) designs are equal, the same numbers as computed
    anew (the same operations on the same arrays)."""
    key = (kernel, float(epsilon), int(degree))
    if _LAST_INVERSE and _LAST_INVERSE[0][0] == key and np.array_equal(_LAST_INVERSE[0][1], u):
        return _LAST_INVERSE[0][2]
    n = u.shape[0]
    p = _monomials(u, degree)
    q = p.shape[1]
    a = np.zeros((n + q, n + q))
    a[:n, :n] = KERNELS[kernel](epsilon * cdist(u, u))
    a[:n, n:] = p
    a[n:, :n] = p.T
    a_inv = np.linalg.inv(a)
    a_inv.flags.writeable = False
    _LAST_INVERSE[:] = [(key, u.copy(), a_inv)]
    return a_inv
