"""The one interface of every response surface (SMT's train/predict, scikit-learn's estimators).

- keyword constructor arguments, stored as given, no logic in ``__init__``; :meth:`get_params`;
- ``fit(X, y)`` on designs ``X`` (n, d) in design units and outputs ``y`` (n,) or (n, m); returns self;
- learned attributes end in ``_``: ``lower_``/``upper_`` (the unit-cube scaling box), ``X_unit_``,
  ``y_``, ``n_features_in_``, ``warnings_`` (per output column, ``None`` or a note on the fit);
- ``predict(X)``; ``predict_gradient(X)`` where ``gradient_available`` (the analytic gradient of the
  mean, single output); ``loo_predictions(max_points=, seed=)``: leave-one-out predictions at the training
  points (NaN where not computed); ``hyperparameters()``: the learned hyper-parameters (empty for a
  method that learns none); ``refit(X, y)``: a new surface on other data with those hyper-parameters
  kept; ``to_data()`` / ``from_data(data)``: the fitted surface as data (training data, options and
  learned hyper-parameters, see :mod:`surrogates.codec`) and back, predicting exactly as before.
"""

from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
from collections.abc import Mapping
from typing import Any, Self

import numpy as np

from surrogates.scaling import to_unit, unit_bounds


class Surface(ABC):
    """Base class of the response surfaces; subclasses implement the abstract methods and
    ``_build`` (the fitted model from the learned attributes)."""

    @classmethod
    def _param_names(cls) -> tuple[str, ...]:
        params = inspect.signature(cls.__init__).parameters.values()
        return tuple(p.name for p in params if p.kind is inspect.Parameter.KEYWORD_ONLY)

    def get_params(self) -> dict[str, Any]:
        """The constructor arguments (scikit-learn's ``get_params``)."""
        return {name: getattr(self, name) for name in self._param_names()}

    def _set_training_data(self, X: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Scale and store the training data (learned attributes common to every surface)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        y = np.asarray(y, dtype=float)
        self.lower_, self.upper_ = unit_bounds(X, getattr(self, "lower", None), getattr(self, "upper", None))
        self.X_unit_ = to_unit(X, self.lower_, self.upper_)
        self.y_ = y
        self.n_features_in_ = X.shape[1]
        return X, y

    def training_X(self) -> np.ndarray:
        """The training designs, back in design units."""
        return self.lower_ + self.X_unit_ * (self.upper_ - self.lower_)

    @abstractmethod
    def fit(self, X: np.ndarray, y: np.ndarray) -> Self:
        """Fit on designs ``X`` (n, d) and outputs ``y`` (n,) or (n, m)."""

    @abstractmethod
    def predict(self, X: np.ndarray) -> np.ndarray:
        """Predicted outputs at designs ``X`` (n, d): shape (n,) or (n, m) like the training ``y``."""

    @property
    def gradient_available(self) -> bool:
        """Whether :meth:`predict_gradient` gives the analytic gradient of the mean (a method that has
        none leaves this False, and its searches take differences of :meth:`predict`)."""
        return False

    def predict_gradient(self, X: np.ndarray) -> np.ndarray:
        """d mean / d design (n, d) at designs ``X`` (n, d) of a single-output surface."""
        raise NotImplementedError(f"{type(self).__name__} has no analytic gradient")

    @abstractmethod
    def loo_predictions(self, *, max_points: int | None = None, seed: int = 0) -> np.ndarray:
        """Leave-one-out predictions at the training points; ``max_points`` bounds the number of
        refits (a method with a closed form computes every point)."""

    @abstractmethod
    def hyperparameters(self) -> dict[str, Any]:
        """The learned hyper-parameters (empty when the method learns none)."""

    @abstractmethod
    def refit(
        self,
        X: np.ndarray,
        y: np.ndarray,
        *,
        keep_hyperparameters: bool = True,
        min_nugget: float | None = None,
    ) -> Surface:
        """A new surface of the same options fitted on ``X``, ``y``; with ``keep_hyperparameters`` the
        learned hyper-parameters are kept (no new search). ``min_nugget``: the smallest nugget of a
        method that has one (methods without a nugget ignore it)."""

    @abstractmethod
    def _build(self) -> None:
        """Build the fitted model from the learned attributes (after :meth:`fit` or :meth:`from_data`)."""

    # -- as data --------------------------------------------------------------------------------------
    _LEARNED: tuple[str, ...] = ("lower_", "upper_", "X_unit_", "y_", "n_features_in_", "warnings_")

    def to_data(self) -> dict[str, Any]:
        """The fitted surface as data: constructor arguments and learned attributes (training data,
        scaling, learned hyper-parameters); no fitted model object."""
        return {"params": self.get_params(), "learned": {k: getattr(self, k) for k in self._LEARNED}}

    @classmethod
    def from_data(cls, data: Mapping[str, Any]) -> Self:
        """The surface :meth:`to_data` described, its model rebuilt from the stored training data and
        hyper-parameters (the same computations as :meth:`fit`, so predictions are the same)."""
        params, learned = dict(data["params"]), dict(data["learned"])
        unknown = set(params) - set(cls._param_names())
        if unknown:
            raise ValueError(f"{cls.__name__}: unknown parameters {sorted(unknown)}")
        if set(learned) != set(cls._LEARNED):
            raise ValueError(f"{cls.__name__}: learned attributes {sorted(learned)}, expected {cls._LEARNED}")
        surface = cls(**params)
        for key, value in learned.items():
            setattr(surface, key, value)
        surface.n_features_in_ = int(surface.n_features_in_)
        for key in ("lower_", "upper_", "X_unit_", "y_"):
            setattr(surface, key, np.asarray(getattr(surface, key), dtype=float))
        surface._build()
        return surface
