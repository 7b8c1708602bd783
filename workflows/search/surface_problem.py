"""Search problems on response surfaces: objectives (with their sense) and output constraints of a
study, evaluated on a fitted :class:`surrogates.surface_set.SurfaceSet`.

Constraints are written ``"epnl_db <= 70"`` or ``"fuel_kg >= 100"``; on the surfaces they become
``g = (prediction - limit) / scale <= 0`` (``scale``: ``|limit|``, or 1 when the limit is 0), so that
SLSQP's feasibility tolerance is relative. Where every surface has an analytic gradient the problem
carries the Jacobians (``Problem.gradients``, the same sign and scaling applied), so that SLSQP does
not difference predictions (a difference quotient of step 1e-7 magnifies round-off 1e7-fold)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from workflows.search.prediction_noise import noise_level, perturbed
from workflows.search.problem import Problem

_CONSTRAINT = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_.\-]*)\s*(<=|>=)\s*([-+0-9.eE]+)\s*$")


@dataclass(frozen=True)
class OutputConstraint:
    """``output op limit`` with ``op`` one of ``<=`` / ``>=``."""

    output: str
    op: str
    limit: float

    def text(self) -> str:
        return f"{self.output} {self.op} {self.limit:g}"


def parse_constraint(text: object) -> OutputConstraint | None:
    """``"epnl_db <= 70"`` -> :class:`OutputConstraint`; ``None`` if the text is not of that form."""
    if not isinstance(text, str):
        return None
    m = _CONSTRAINT.match(text)
    if not m:
        return None
    try:
        limit = float(m.group(3))
    except ValueError:
        return None
    return OutputConstraint(m.group(1), m.group(2), limit)


def surface_problem(
    surfaces,
    lower: np.ndarray,
    upper: np.ndarray,
    objectives: Sequence[str],
    senses: Sequence[str],
    constraints: Sequence[OutputConstraint] = (),
) -> Problem:
    """A (multi-)objective :class:`Problem` on ``surfaces``: every objective is minimised (maximised
    ones are negated), constraints ``g <= 0`` per :class:`OutputConstraint`."""
    sign = np.array([-1.0 if s == "maximise" else 1.0 for s in senses])
    names = list(objectives)
    cons_names = [c.output for c in constraints]
    last = LastBatch(surfaces, [*names, *(n for n in cons_names if n not in names)])

    def f(X):
        return last.columns(X, names) * sign

    limits = np.array([c.limit for c in constraints])
    direction = np.array([1.0 if c.op == "<=" else -1.0 for c in constraints])
    scale = np.where(limits != 0, np.abs(limits), 1.0)

    def g(X):
        return direction * (last.columns(X, cons_names) - limits) / scale

    def gradients(X):
        return (last.gradients(X, names) * sign[None, :, None],
                last.gradients(X, cons_names) * (direction / scale)[None, :, None])

    available = getattr(surfaces, "gradients_available", None)  # a stand-in set may have none
    analytic = bool(available is not None and available(last.names))
    return Problem(np.asarray(lower, float), np.asarray(upper, float), f,
                   g if constraints else None, len(constraints), tuple(names),
                   gradients if analytic else None)


class LastBatch:
    """The surfaces' predictions of ``names`` at the last batch of designs asked for: a search that
    asks twice for the same batch (the objective and the constraints of the lexicographic polish,
    each a function of the same predictions) gets the same predictions once. Each surface predicts the
    whole batch in one call, as before, so the values are the same to the bit."""

    def __init__(self, surfaces, names: Sequence[str]) -> None:
        self.surfaces, self.names = surfaces, list(names)
        self._X: np.ndarray | None = None
        self._values: np.ndarray | None = None
        self._gX: np.ndarray | None = None
        self._gradients: np.ndarray | None = None
        self.noise = noise_level()  # a diagnostic (workflows.search.prediction_noise), 0 normally

    def columns(self, X: np.ndarray, names: Sequence[str]) -> np.ndarray:
        """Predictions (n, len(names)) at ``X`` (n, d)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if not names:
            return np.zeros((X.shape[0], 0))
        if self._X is None or self._X.shape != X.shape or not np.array_equal(self._X, X):
            values = self.surfaces.predict_matrix(X, self.names)
            self._values = perturbed(values, X, self.noise)
            self._X = X.copy()
        return self._values[:, [self.names.index(n) for n in names]]

    def gradients(self, X: np.ndarray, names: Sequence[str]) -> np.ndarray:
        """Gradients (n, len(names), d) of the predictions at ``X`` (n, d), design units."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if not names:
            return np.zeros((X.shape[0], 0, X.shape[1]))
        if self._gX is None or self._gX.shape != X.shape or not np.array_equal(self._gX, X):
            values = self.surfaces.gradient_matrix(X, self.names)
            self._gradients = perturbed(values, X, self.noise, salt=0.5)
            self._gX = X.copy()
        return self._gradients[:, [self.names.index(n) for n in names]]
