"""The ``sensitivity`` step's summary entry (:mod:`workflows.steps.sensitivity`), also what ``study
sensitivity`` stores under ``sensitivity.<method>``: Sobol' indices on a surrogate (Saltelli sampling,
SALib) or Morris elementary effects on the simulator."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from workflows.steps.results.base import StepSummary
from workflows.steps.results.codec import omitted_if_none


@dataclass(frozen=True)
class SobolIndex:
    """First-order and total Sobol' indices of one variable for one output, with the half-widths of
    their bootstrap confidence intervals."""

    S1: float
    S1_conf: float
    ST: float
    ST_conf: float


@dataclass(frozen=True)
class MorrisIndex:
    """Morris statistics of one variable for one output, in the output's units per unit of the
    variable's range: mean effect ``mu``, mean absolute effect ``mu_star`` (with the half-width of its
    bootstrap interval) and the effects' standard deviation ``sigma``."""

    mu: float
    mu_star: float
    mu_star_conf: float
    sigma: float


@dataclass(frozen=True)
class EvaluationCounts:
    """Evaluations a step asked for, taken from the store (``cached``) and by status."""

    requested: int
    cached: int
    ok: int
    infeasible: int
    failed: int


@dataclass(frozen=True, kw_only=True)
class SensitivityResult(StepSummary):
    """Indices per output and variable. Sobol' (``method: sobol``): ``indices[output][variable]`` is a
    :class:`SobolIndex`; base sample N, evaluations of the surfaces, confidence level, the surrogate.
    Morris: ``indices[output]`` holds ``trajectories_used`` (an integer) and a :class:`MorrisIndex` per
    variable; trajectories, levels, the simulator evaluations."""

    kind: ClassVar[str] = "sensitivity"

    artifact_hash: str
    method: str
    variables: list[str]
    seed: int
    indices: dict[str, dict[str, SobolIndex | MorrisIndex | int]]
    outputs: list[str]
    csv: str
    n_base: int | None = omitted_if_none()
    n_evaluations: int | None = omitted_if_none()
    conf_level: float | None = omitted_if_none()
    surrogate: str | None = omitted_if_none()
    trajectories: int | None = omitted_if_none()
    num_levels: int | None = omitted_if_none()
    evaluations: EvaluationCounts | None = omitted_if_none()
