"""A set of response surfaces, one per output, each with its own method (RBF or Kriging).

The study's ``surrogate`` step fits one :class:`SurfaceSet` on the DOE: ``method: rbf`` for every
output, ``per_output: {nox_kg: kriging}`` where another method suits an output better (the thesis
suggests Kriging for NOx, section 7.5.2). Every surface sees the same unit-cube scaling (the design
space's bounds)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from surrogates.kriging import KrigingSurface
from surrogates.rbf import RBFSurface
from surrogates.validation import ValidationReport, leave_one_out

#: method name -> estimator class (``kpls`` is Kriging with ``kind='KPLS'``)
METHODS = {"rbf": RBFSurface, "kriging": KrigingSurface, "kpls": KrigingSurface}


def make_surface(method: str, options: Mapping[str, Any] | None, lower: np.ndarray, upper: np.ndarray):
    """A fresh, unfitted estimator for ``method`` with ``options`` and the scaling box."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    opts = dict(options or {})
    if method == "kpls":
        opts.setdefault("kind", "KPLS")
    return METHODS[method](**opts, lower=lower, upper=upper)


class SurfaceSet:
    """One fitted surface per output name.

    ``methods``: output -> method name; ``options``: method name -> estimator keyword options
    (e.g. ``{'rbf': {'kernel': 'thin_plate_spline'}}``); ``lower``/``upper``: the scaling box."""

    def __init__(
        self,
        *,
        methods: Mapping[str, str],
        options: Mapping[str, Mapping[str, Any]] | None = None,
        lower: np.ndarray | None = None,
        upper: np.ndarray | None = None,
    ) -> None:
        self.methods = methods
        self.options = options
        self.lower = lower
        self.upper = upper

    def fit(
        self,
        X: np.ndarray,
        Y: Mapping[str, np.ndarray],
        *,
        hyperparameters: Mapping[str, list[float]] | None = None,
    ) -> SurfaceSet:
        """Fit every output of ``methods`` on designs ``X`` (n, d) and outputs ``Y[name]`` (n,).
        ``hyperparameters``: output -> Kriging correlation parameters to keep (no new search)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        self.outputs_ = tuple(self.methods)
        self.surfaces_ = {}
        opts = self.options or {}
        for name in self.outputs_:
            method = self.methods[name]
            method_opts = dict(opts.get(method) or {})
            if hyperparameters and name in hyperparameters and METHODS.get(method) is KrigingSurface:
                method_opts.update(hyper_opt="NoOp", theta0=list(hyperparameters[name]))
            surface = make_surface(method, method_opts, self.lower, self.upper)
            self.surfaces_[name] = surface.fit(X, np.asarray(Y[name], dtype=float))
        self.n_features_in_ = X.shape[1]
        return self

    def predict(self, X: np.ndarray) -> dict[str, np.ndarray]:
        """Predictions at ``X`` (n, d): output name -> (n,)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        return {name: np.asarray(s.predict(X), dtype=float).ravel() for name, s in self.surfaces_.items()}

    def predict_matrix(self, X: np.ndarray, names: tuple[str, ...] | list[str]) -> np.ndarray:
        """Predictions of ``names`` at ``X`` as an (n, len(names)) array."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if not names:
            return np.zeros((X.shape[0], 0))
        return np.column_stack([np.asarray(self.surfaces_[n].predict(X), dtype=float).ravel() for n in names])

    def refit(
        self,
        X: np.ndarray,
        Y: Mapping[str, np.ndarray],
        *,
        keep_hyperparameters: bool = True,
        min_nugget: Mapping[str, float] | None = None,
    ) -> SurfaceSet:
        """A new set fitted on new data with the same methods and options. With
        ``keep_hyperparameters``, Kriging surfaces keep their trained correlation parameters
        (``hyper_opt='NoOp'``): a few added points barely move them, and the COBYLA search on 600 x 14
        data takes minutes. ``min_nugget``: per output, the smallest nugget (added to the diagonal of
        the correlation matrix) its Kriging surface is refitted with: points added close together
        (along a Pareto front) can make the matrix of long-range correlations near singular, and the
        interpolant then oscillates between them."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        new = SurfaceSet(methods=self.methods, options=self.options, lower=self.lower, upper=self.upper)
        new.outputs_ = tuple(self.methods)
        new.surfaces_ = {}
        for name in new.outputs_:
            old = self.surfaces_[name]
            params = old.get_params()
            if keep_hyperparameters and isinstance(old, KrigingSurface):
                params.update(hyper_opt="NoOp", theta0=list(old.theta_[0]))
            if min_nugget and name in min_nugget and isinstance(old, KrigingSurface):
                params["nugget"] = max(min_nugget[name], params.get("nugget") or 0.0)
            new.surfaces_[name] = type(old)(**params).fit(X, np.asarray(Y[name], dtype=float))
        new.n_features_in_ = X.shape[1]
        return new

    def validate(self, *, kriging_max_points: int | None = 100) -> dict[str, ValidationReport]:
        """Leave-one-out report per output. Kriging LOO refits per point; ``kriging_max_points``
        limits it to a random subset of the training points."""
        out = {}
        for name, surface in self.surfaces_.items():
            kwargs = {"max_points": kriging_max_points} if isinstance(surface, KrigingSurface) else {}
            out[name] = leave_one_out(surface, **kwargs)
        return out
