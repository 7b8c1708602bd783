"""The problem a search sees: box bounds, vectorised objective(s) and inequality constraints.

Following pymoo's Problem (Blank & Deb, "pymoo: Multi-objective optimization in Python", IEEE Access
8, 2020): every function takes a batch ``X`` of shape (n, n_var) and returns one row per design.
Constraints are ``g(X) <= 0`` (feasible), one column per constraint. ``gradients(X)``, where the
functions have analytic derivatives (surfaces whose :meth:`predict_gradient` exists): the Jacobians
``(df (n, n_obj, n_var), dg (n, n_constr, n_var))`` in design units; a problem built from another
(a scalarisation) composes them by the chain rule or leaves them ``None`` (the gradient searches then
take differences)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

BatchFunction = Callable[[np.ndarray], np.ndarray]
GradientFunction = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class Problem:
    """``objectives(X) -> (n, n_obj)`` (or (n,) for one), ``constraints(X) -> (n, n_constr)``."""

    lower: np.ndarray
    upper: np.ndarray
    objectives: BatchFunction
    constraints: BatchFunction | None = None
    n_constr: int = 0
    names: tuple[str, ...] = ()
    gradients: GradientFunction | None = None

    @property
    def n_var(self) -> int:
        return int(np.asarray(self.lower).size)

    def to_unit(self, x: np.ndarray) -> np.ndarray:
        return (np.asarray(x, dtype=float) - self.lower) / (self.upper - self.lower)

    def from_unit(self, u: np.ndarray) -> np.ndarray:
        return self.lower + np.asarray(u, dtype=float) * (self.upper - self.lower)

    def evaluate(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Objectives (n, n_obj) and constraints (n, n_constr) at designs ``X`` (n, n_var)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        f = np.asarray(self.objectives(X), dtype=float).reshape(X.shape[0], -1)
        if self.constraints is None or self.n_constr == 0:
            g = np.zeros((X.shape[0], 0))
        else:
            g = np.asarray(self.constraints(X), dtype=float).reshape(X.shape[0], -1)
        return f, g

    def jacobians(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(df (n, n_obj, n_var), dg (n, n_constr, n_var))`` at designs ``X`` (n, n_var), design units."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if self.gradients is None:
            raise ValueError("this problem has no analytic gradients")
        df, dg = self.gradients(X)
        n, d = X.shape
        return (np.asarray(df, dtype=float).reshape(n, -1, d),
                np.asarray(dg, dtype=float).reshape(n, self.n_constr if self.constraints else 0, d))

    def single(self, index: int) -> Problem:
        """The same problem with only objective ``index``."""
        def grad(X):
            df, dg = self.jacobians(X)
            return df[:, index : index + 1], dg

        return Problem(self.lower, self.upper, lambda X: self.objectives(X)[:, index], self.constraints,
                       self.n_constr, self.names[index : index + 1] if self.names else (),
                       grad if self.gradients is not None else None)


def violation(g: np.ndarray) -> np.ndarray:
    """Total constraint violation per design: sum of the positive parts of ``g``."""
    g = np.asarray(g, dtype=float)
    if g.ndim == 1:
        g = g[:, None]
    return np.clip(g, 0.0, None).sum(axis=1) if g.shape[1] else np.zeros(g.shape[0])
