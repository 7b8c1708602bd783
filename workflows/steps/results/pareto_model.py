"""The ``pareto_model`` step's summary entry (:mod:`workflows.steps.pareto_model`): the Pareto model
(thesis section 7.5.4) of a two-objective front, as a function of the trade parameter s in [0, 1]."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.steps.results.base import StepSummary


@dataclass(frozen=True)
class Extremes:
    """The model's objectives at s = 0 and s = 1."""

    s0: dict[str, float]
    s1: dict[str, float]


@dataclass(frozen=True)
class Consistency:
    """RMS and largest relative difference (percent) of the model against the surfaces midway between
    front points (None: undefined everywhere)."""

    rms_pct: float
    max_pct: float | None


@dataclass(frozen=True, kw_only=True)
class ParetoModelResult(StepSummary):
    """The model of front ``pareto``: what it is fitted on (simulations, surfaces, or surfaces
    untrusted) and the front points used, objectives and outputs, the trade parameter of each point,
    the extremes and the consistency with the surfaces per output."""

    kind: ClassVar[str] = "pareto_model"

    pareto: str
    fitted_on: str
    front_points_used: list[int]
    objectives: list[str]
    outputs: list[str]
    n_points: int
    trade_parameter: list[float]
    extremes: Extremes
    consistency_with_surfaces_pct: dict[str, Consistency]
    artifact_hash: str
