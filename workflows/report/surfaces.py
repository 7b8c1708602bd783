"""Fitted response surfaces of a campaign's ``surrogate`` steps, as predictors for contour plots.

A predictor maps an (n, d) array of designs (the study's variables, in their units) to
``{output: (n,) array}``. The surfaces are the artifacts that the surrogate steps saved with the
campaign; a step whose artifact cannot be loaded gets no predictor (and the report says so)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from workflows.steps.results import ResultError, read_entry

Predictor = Callable[[np.ndarray], Mapping[str, np.ndarray]]


def as_predictor(obj: Any) -> Predictor | None:
    """Wrap a saved surrogate artifact: the surrogate step saves ``{"surfaces": SurfaceSet, ...}``;
    a ``SurfaceSet`` has ``predict(X) -> {output: array}`` on designs in the variables' units."""
    if isinstance(obj, Mapping) and "surfaces" in obj:
        obj = obj["surfaces"]
    predict = getattr(obj, "predict", None)
    if not callable(predict):
        return None

    def run(x: np.ndarray) -> Mapping[str, np.ndarray]:
        value = predict(np.asarray(x, dtype=float))
        return {str(k): np.asarray(v, dtype=float).ravel() for k, v in dict(value).items()}

    return run


class ArtifactReader:
    """Read-only access to a campaign folder's step artifacts, for ``study report`` outside a run
    (the same files and inputs-hash check as :meth:`workflows.pipeline.Context.load_artifact`)."""

    def __init__(self, results_dir: Path) -> None:
        self.results_dir = Path(results_dir)

    def load_artifact(self, step_name: str, *, inputs_hash: str) -> Any | None:
        """The artifact, or ``None``; one line on stderr when it is refused (never unpickled)."""
        from workflows.steps.artifacts import ArtifactRefused, read_artifact

        try:
            return read_artifact(self.results_dir, step_name, inputs_hash)
        except ArtifactRefused as error:
            print(f"report: {error}; no surfaces of step {step_name}", file=sys.stderr)
            return None


def load_predictors(ctx: Any, summary: Mapping[str, Any]) -> dict[str, Predictor]:
    """Predictors of the surrogate steps that have run, by step name (``ctx`` has ``load_artifact``)."""
    out: dict[str, Predictor] = {}
    for name, entry in (summary.get("steps") or {}).items():
        if not isinstance(entry, Mapping) or entry.get("kind") != "surrogate" or ctx is None:
            continue
        try:
            inputs_hash = read_entry("surrogate", entry, path=f"steps.{name}").artifact_hash
        except ResultError:  # the report says so in its surfaces section; no contour plot
            continue
        try:
            obj = ctx.load_artifact(name, inputs_hash=inputs_hash)
        except Exception:  # noqa: BLE001 - an unreadable artifact only means no contour plot
            obj = None
        predictor = as_predictor(obj) if obj is not None else None
        if predictor is not None:
            out[name] = predictor
    return out
